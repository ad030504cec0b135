// A numeric serial chain: the runtime's own, GiNaC-free view of a robot, used by the recursive
// Newton-Euler checker and the other runtime algorithms.
//
// Each joint i moves link i relative to link i-1 (link 0 is the base):
//   A_i(q_i) = pre_i * Motion(axis_i, q_i) * post_i
// with pre/post fixed transforms and Motion a rotation about / translation along `axis`
// (unit, in the joint frame = the frame after `pre`). Standard DH, modified DH and URDF-style
// joints all map to this form (see generator/model/joint_geometry.hpp).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace dyngen {

enum class JointKind { kRevolute, kPrismatic };

/// Rotor of the motor that drives a joint; it is mounted on the parent link (Siciliano et al.,
/// *Robotics*, Sec. 7.1.1).
struct RotorParameters {
  double gear_ratio = 0.0;          ///< k_r (signed)
  double inertia = 0.0;             ///< I_m about the spin axis, kg m^2
  double mass = 0.0;                ///< m_m, kg
  double transverse_inertia = 0.0;  ///< about any axis orthogonal to the spin axis, kg m^2
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< rotor centre, parent link frame, m
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();     ///< unit spin axis, parent link frame
};

struct ChainJoint {
  std::string name;
  JointKind kind = JointKind::kRevolute;
  Eigen::Isometry3d pre = Eigen::Isometry3d::Identity();   ///< parent link frame <- joint frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();         ///< unit, joint frame
  Eigen::Isometry3d post = Eigen::Isometry3d::Identity();  ///< moved joint frame <- link frame

  double mass = 0.0;                                  ///< link mass, kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      ///< link COM, link frame, m
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the COM, link-frame axes

  RotorParameters rotor;

  double viscous = 0.0;           ///< F_v
  double coulomb_positive = 0.0;  ///< friction torque when qd > 0
  double coulomb_negative = 0.0;  ///< friction torque when qd < 0 (= -F_s if symmetric)
};

struct Chain {
  std::vector<ChainJoint> joints;
  Eigen::Vector3d gravity = Eigen::Vector3d(0, 0, -9.81);  ///< base frame, m/s^2
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();  ///< last link frame <- tool frame

  int dof() const { return static_cast<int>(joints.size()); }
};

}  // namespace dyngen
