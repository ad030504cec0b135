// The one entry point for robot files: YAML or URDF by extension, optionally with an overlay
// (motors, friction, limits, payload, gravity added without editing the robot file).
#pragma once

#include <string>

#include "model/chain_assembly.hpp"
#include "model/robot_model.hpp"
#include "model/urdf_loader.hpp"
#include "model/yaml_loader.hpp"

namespace dyngen::model {

/// .urdf and .xml are URDF; anything else is robot.yaml.
bool is_urdf_file(const std::string& path);

/// The file as written, with the overlay (empty: none) applied.
RobotDescription load_robot_description(const std::string& path, const LoadOptions& options = {},
                                        const UrdfOptions& urdf = {},
                                        const std::string& overlay = "");

/// The validated model (assemble_robot() of the above).
RobotModel load_robot(const std::string& path, const LoadOptions& options = {},
                      const UrdfOptions& urdf = {}, const std::string& overlay = "");

}  // namespace dyngen::model
