// Reading a URDF (the format most robots arrive in) into the exact model: the serial chain from a
// root link to a tip link, revolute, continuous and prismatic joints, fixed joints merged into
// the link before them (their bodies combined exactly) or into the tool frame after the last
// moving joint, link inertials with rotated frames, limits.
//
// Numbers: every decimal string stays exact. Angles within 1e-9 rad of a multiple of pi/12 are
// taken as that multiple (URDF writers print pi/2 as 1.5707963267948966 or 1.57079632679, which
// is what they mean, and only then do the rotations have the exact zeros the derivation relies
// on); any other angle's rotation uses its correctly rounded double cosines and sines, as exact
// rationals. The topology is checked by urdfdom (the reference parser); the numbers and the line
// numbers of messages come from reading the XML directly (TinyXML, which urdfdom uses too).
#pragma once

#include <string>

#include "model/robot_model.hpp"
#include "model/yaml_loader.hpp"

namespace dyngen::model {

struct UrdfOptions {
  std::string root;  ///< first link of the chain (default: the tree's root)
  std::string tip;   ///< last link (default: the only leaf; an error lists them if several)
  /// Gravity in the root frame (URDF has none).
  ExVec3 gravity{0, 0, GiNaC::numeric(-981, 100)};
};

RobotModel load_robot_urdf(const std::string& path, const UrdfOptions& options = {});
RobotModel parse_robot_urdf(const std::string& text, const std::string& display_name,
                            const UrdfOptions& options = {});

/// By extension: .urdf (and .xml) through load_robot_urdf, anything else through load_robot_yaml.
RobotModel load_robot(const std::string& path, const LoadOptions& options = {},
                      const UrdfOptions& urdf = {});

}  // namespace dyngen::model
