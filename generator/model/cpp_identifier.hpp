// C++ identifiers: robot, joint and parameter names become C++ names in the generated code, so
// they are checked where they are read (robot.yaml) and where the command line sets them.
#pragma once

#include <string>

namespace dyngen::model {

/// A C++ (C++20) keyword or alternative token: never a valid name.
bool is_cpp_keyword(const std::string& word);

/// [A-Za-z_][A-Za-z0-9_]*, keywords not excluded.
bool is_identifier(const std::string& word);

/// `name` made an identifier that is not a keyword, as `dyngen convert` and the URDF reader name
/// things: every other character becomes '_' ("my-ur5" -> "my_ur5"), a leading digit gets a '_'
/// before it, and a keyword a '_' after it.
std::string to_identifier(const std::string& name);

/// A namespace such as `acme::arm` (identifiers that are not keywords, joined by `::`).
bool is_qualified_name(const std::string& name);

}  // namespace dyngen::model
