#include "model/input_error.hpp"

namespace dyngen::model {

namespace {

std::string format_message(const SourceLocation& where, const std::string& severity,
                           const std::string& field, const std::string& message) {
  std::string out = where.file;
  if (where.line > 0) {
    out += ":" + std::to_string(where.line);
    if (where.column > 0) out += ":" + std::to_string(where.column);
  }
  out += ": " + severity + ": ";
  if (!field.empty()) out += field + ": ";
  out += message;
  return out;
}

}  // namespace

InputError::InputError(SourceLocation location, std::string field, std::string message)
    : std::runtime_error(format_message(location, "error", field, message)),
      location_(std::move(location)),
      field_(std::move(field)),
      message_(std::move(message)) {}

std::string InputWarning::text() const {
  return format_message(location, "warning", field, message);
}

}  // namespace dyngen::model
