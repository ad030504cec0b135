// What the three fuzz targets share (tests/fuzz/*_reader_fuzzer.cpp): the input bound, and the
// rule that InputError is the expected outcome of bad input while anything else is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "model/chain_assembly.hpp"
#include "model/input_error.hpp"
#include "model/robot_model.hpp"

namespace dyngen::fuzz {

/// Larger inputs are not tried (the largest vendor URDF we know is 31 kB): they only make the
/// runs slow. The readers' own limit (4 MiB, model/source_file.hpp) is checked by the command
/// line when it reads a file, not by the parse functions fuzzed here.
constexpr std::size_t kMaxInputBytes = 64 * 1024;

/// Aborts (a finding for libFuzzer and for the regression runner) when a model that
/// assemble_robot() returned breaks its contract: at least one moving joint, and names.
inline void check_model(const model::RobotModel& robot) {
  if (robot.joints.empty()) std::abort();
  for (const model::Joint& joint : robot.joints)
    if (joint.name.empty()) std::abort();
}

/// Runs `read(text)` on the input. model::InputError is the reader rejecting bad input, as it
/// must; it is caught. Everything else (another exception, a crash, a sanitizer report, a hang)
/// escapes and is reported by the fuzzer. Returns -1 (libFuzzer: do not add to the corpus) for
/// inputs over kMaxInputBytes, 0 otherwise.
template <typename Read>
int run_reader(const std::uint8_t* data, std::size_t size, Read&& read) {
  if (size > kMaxInputBytes) return -1;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    read(text);
  } catch (const model::InputError&) {
    // Rejected with a located message: the expected outcome for most inputs.
  }
  return 0;
}

}  // namespace dyngen::fuzz
