// Reading a URDF (the format most robots arrive in): the whole tree below the root link (every
// joint, depth first, the joints leaving a link in file order), or with --tip the chain from the
// root to the tip; revolute, continuous, prismatic and fixed joints, link inertials with their
// frames, limits, and SimpleTransmissions (gear ratio, rotor inertia). Every link becomes a named
// frame. assemble_robot() then merges the fixed joints into the links that carry them (bodies
// combined exactly).
//
// Numbers: every decimal string stays exact. Angles near a multiple of pi/12 are taken as that
// multiple (model/angle_snap.hpp: silently within 1e-9 rad, printing noise; with a warning within
// the snap tolerance, rounded values such as 1.5708); joint_geometry.hpp's rotations give other
// angles the double values of their cosines and sines, as exact rationals. The topology is checked
// by urdfdom (the reference parser); the numbers and the line numbers of messages come from reading
// the XML directly (TinyXML, which urdfdom uses too).
#pragma once

#include <string>

#include "model/angle_snap.hpp"
#include "model/chain_assembly.hpp"
#include "model/robot_model.hpp"

namespace dyngen::model {

struct UrdfOptions {
  std::string root;  ///< first link of the chain (default: the tree's root)
  std::string tip;   ///< last link of a chain (default: none, the whole tree below the root)
  /// Rounded angles within this many rad of a multiple of pi/12 are snapped to it, with a
  /// warning (model/angle_snap.hpp; 0: only printing noise below 1e-9 rad).
  double snap_tolerance = kDefaultSnapTolerance;
  /// Each <mimic> makes its joint follow the one it names (a coupling: q = multiplier q_joint +
  /// offset, model/joint_couplings.hpp); false reads mimic joints as independent ones.
  bool mimic = true;
  /// false keeps every <inertial> as written, warning where one is not physical (a vendor's
  /// file with a published tensor that breaks the triangle inequality).
  bool physical_consistency = true;
  /// Gravity in the root frame (URDF has none).
  ExVec3 gravity{0, 0, GiNaC::numeric(-981, 100)};
};

RobotModel load_robot_urdf(const std::string& path, const UrdfOptions& options = {});
RobotModel parse_robot_urdf(const std::string& text, const std::string& display_name,
                            const UrdfOptions& options = {});

/// The chain as the file writes it (fixed joints not merged yet), for conversion to YAML.
RobotDescription parse_urdf_description(const std::string& text, const std::string& display_name,
                                        const UrdfOptions& options = {});

}  // namespace dyngen::model
