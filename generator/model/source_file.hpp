// Reading a robot file: its bytes (with a clear error for a missing, unreadable or directory
// path), a check that they are UTF-8 text, and their SHA-256 for the generated banners.
#pragma once

#include <cstddef>
#include <string>

#include "model/input_error.hpp"

namespace dyngen::model {

/// The largest robot file, overlay or URDF read (the largest vendor URDF we know is 31 kB);
/// docs/robot-format.md, "Input limits".
constexpr std::size_t kMaxSourceBytes = 4u << 20;

/// The bytes of `path`; throws InputError naming the file, `role` ("robot file", "overlay") saying
/// which input it is, for a missing or unreadable path, a directory or more than kMaxSourceBytes.
std::string read_source_file(const std::string& path, const std::string& role = "robot file");

/// Throws InputError at the first NUL byte or invalid UTF-8 sequence; `kind` ("YAML", "URDF
/// XML") says what was expected.
void check_is_text(const std::string& bytes, const std::string& file, const std::string& kind);

/// SHA-256 (FIPS 180-4) of `bytes`, lowercase hex.
std::string sha256_hex(const std::string& bytes);

}  // namespace dyngen::model
