// The one error type for bad input: it carries everything a user needs to fix the file.
#pragma once

#include <stdexcept>
#include <string>

#include "model/robot_model.hpp"

namespace dyngen::model {

/// Thrown for any malformed or physically impossible robot description.
/// what() is the complete one-line message:
///   "<file>:<line>:<column>: error: <field>: <message>"
/// (line/column omitted when unknown, field omitted when the error concerns the whole file).
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation location, std::string field, std::string message);

  const SourceLocation& location() const { return location_; }
  const std::string& field() const { return field_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation location_;
  std::string field_;
  std::string message_;
};

/// Something in the robot file that dyngen accepts but the user should know about (an angle
/// snapped to pi/2, an element read differently than a reader might assume). Printed as
/// "<file>:<line>:<column>: warning: <field>: <message>".
struct InputWarning {
  SourceLocation location;
  std::string field;
  std::string message;

  std::string text() const;
};

}  // namespace dyngen::model
