// Reading a robot file: its bytes (with a clear error for a missing, unreadable or directory
// path), a check that they are UTF-8 text, and their SHA-256 for the generated banners.
#pragma once

#include <string>

#include "model/input_error.hpp"

namespace dyngen::model {

/// The bytes of `path`; throws InputError naming the file.
std::string read_source_file(const std::string& path);

/// Throws InputError at the first NUL byte or invalid UTF-8 sequence; `kind` ("YAML", "URDF
/// XML") says what was expected.
void check_is_text(const std::string& bytes, const std::string& file, const std::string& kind);

/// SHA-256 (FIPS 180-4) of `bytes`, lowercase hex.
std::string sha256_hex(const std::string& bytes);

}  // namespace dyngen::model
