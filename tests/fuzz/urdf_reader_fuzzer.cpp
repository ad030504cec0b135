// libFuzzer target: URDF text -> parse_urdf_description() -> assemble_robot(), with the default
// options (the tree's root, its only leaf as the tip). Run with scripts/fuzz.sh.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_target.hpp"
#include "model/urdf_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return dyngen::fuzz::run_reader(data, size, [](const std::string& text) {
    const dyngen::model::RobotDescription description =
        dyngen::model::parse_urdf_description(text, "fuzz.urdf");
    dyngen::fuzz::check_model(dyngen::model::assemble_robot(description));
  });
}
