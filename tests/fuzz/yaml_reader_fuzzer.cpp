// libFuzzer target: robot.yaml text -> parse_robot_description_yaml() -> assemble_robot(), with
// lengths kept as numbers and, separately, as symbols (LoadOptions::length_symbols), the two
// paths the command line takes. Run with scripts/fuzz.sh; tests/fuzz/README in docs.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_target.hpp"
#include "model/yaml_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  int result = 0;
  for (const bool length_symbols : {false, true}) {
    result = dyngen::fuzz::run_reader(data, size, [&](const std::string& text) {
      dyngen::model::LoadOptions options;
      options.length_symbols = length_symbols;
      const dyngen::model::RobotDescription description =
          dyngen::model::parse_robot_description_yaml(text, "fuzz.yaml", options);
      dyngen::fuzz::check_model(dyngen::model::assemble_robot(description));
    });
  }
  return result;
}
