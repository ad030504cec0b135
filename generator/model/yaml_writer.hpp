// Writing a robot description as robot.yaml (docs/robot-format.md): what `dyngen convert` does
// with a URDF, so a user can start from the URDF and edit. Every number is written exactly (a
// terminating decimal, a fraction, or a multiple of pi), so reading the file back gives the same
// description and assemble_robot() the same model.
#pragma once

#include <string>

#include "model/chain_assembly.hpp"

namespace dyngen::model {

/// The YAML text. Names that are not C++ identifiers (robot.yaml requires them) are rewritten
/// with '_' for each other character; throws InputError if two names then collide.
std::string write_robot_yaml(const RobotDescription& robot);

/// An exact constant as robot.yaml writes it: "0.0825", "1/3", "-pi/2", "3*pi/4". Throws
/// std::invalid_argument for anything else (sqrt(2), cos(1/3)).
std::string exact_number_text(const GiNaC::ex& value);

}  // namespace dyngen::model
