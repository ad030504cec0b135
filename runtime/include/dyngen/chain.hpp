// A numeric kinematic tree: the runtime's own, GiNaC-free view of a robot, used by the recursive
// Newton-Euler checker and the other runtime algorithms. A serial chain is the special case
// where every joint is carried by the link of the joint before it.
//
// Each joint i moves link i relative to its parent link, the link of joint parent(i) or the base
// (for a serial chain, link i-1; link 0 is the base):
//   A_i(q_i) = pre_i * Motion(axis_i, q_i) * post_i
// with pre/post fixed transforms and Motion a rotation about / translation along `axis`
// (unit, in the joint frame = the frame after `pre`). Standard DH, modified DH and URDF-style
// joints all map to this form (see generator/model/joint_geometry.hpp).
//
// The base frame stands in the world at Chain::base; every pose, Jacobian and wrench the runtime
// reports or takes is in the world frame unless stated (the two coincide by default).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace dyngen {

using Vector6 = Eigen::Matrix<double, 6, 1>;

/// ChainJoint::parent (and Frame::link) of something carried by the base.
constexpr int kBaseLink = -1;
/// ChainJoint::parent of a joint carried by the link of the joint before it (a serial chain), the
/// default, so that a hand-built serial chain needs no parents.
constexpr int kPreviousJoint = -2;

enum class JointKind { kRevolute, kPrismatic };

/// Rotor of the motor that drives a joint; it is mounted on the parent link (Siciliano et al.,
/// *Robotics*, Sec. 7.1.1), the base for a joint carried by the base.
struct RotorParameters {
  double gear_ratio = 0.0;          ///< k_r (signed)
  double inertia = 0.0;             ///< I_m about the spin axis, kg m^2
  double mass = 0.0;                ///< m_m, kg
  double transverse_inertia = 0.0;  ///< about any axis orthogonal to the spin axis, kg m^2
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< rotor centre, parent link frame, m
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();     ///< unit spin axis, parent link frame
  /// The reflected-inertia model (robot.yaml rotor_model: reflected): the rotor is k_r^2 I_m on
  /// b_ii alone, with no mass, no coupling and nothing on the parent link.
  bool reflected_only = false;
};

/// A smooth Coulomb friction torque in place of the discontinuous one (robot.yaml
/// friction.smooth): sigmoid (Gaz et al., RA-L 2019, for the Panda)
///   amplitude / (1 + exp(-slope (qd + shift))) - amplitude / (1 + exp(-slope shift)),
/// or tanh: amplitude tanh(slope qd).
struct SmoothCoulombFriction {
  enum class Form { kSigmoid, kTanh };
  Form form = Form::kTanh;
  double amplitude = 0.0;  ///< N m (N)
  double slope = 0.0;      ///< s/rad (s/m)
  double shift = 0.0;      ///< rad/s (m/s), sigmoid only
  /// The shape the amplitude multiplies at joint rate `qd`.
  double shape(double qd) const {
    if (form == Form::kTanh) return std::tanh(slope * qd);
    return 1.0 / (1.0 + std::exp(-slope * (qd + shift))) - 1.0 / (1.0 + std::exp(-slope * shift));
  }
};

struct ChainJoint {
  std::string name;
  /// The joint whose link carries this one (an index smaller than this joint's), kBaseLink, or
  /// kPreviousJoint (the default: the joint before it). Read it through Chain::parent().
  int parent = kPreviousJoint;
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
  /// Replaces the two Coulomb torques above (then zero) where set.
  std::optional<SmoothCoulombFriction> smooth_coulomb;
  double friction_offset = 0.0;  ///< F_o, a constant friction torque
};

/// A frame fixed in a link (a sensor, a contact point, a second tool): frame_pose() and
/// frame_jacobian() (kinematics.hpp) and the frame wrenches of inverse_dynamics() (rnea.hpp)
/// refer to it by its index in Chain::frames.
struct Frame {
  std::string name;
  int link = kBaseLink;  ///< the joint whose link carries it, or kBaseLink
  Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();  ///< link frame <- this frame
};

struct Chain {
  /// In topological order: parent(i) < i for every joint (checked where the algorithms start).
  std::vector<ChainJoint> joints;
  std::vector<Frame> frames;
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();  ///< world <- base frame
  Eigen::Vector3d gravity = Eigen::Vector3d(0, 0, -9.81);  ///< world frame, m/s^2
  /// Fixed in the link of the last joint (the base for a chain without joints): link frame <-
  /// tool frame.
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  /// Whether the standard parameter vector has the friction offsets Fo_i (parameters.hpp): the
  /// robot file gives some joint an offset.
  bool has_friction_offsets = false;

  int dof() const { return static_cast<int>(joints.size()); }
  /// The joint whose link carries joint i (kPreviousJoint resolved to i - 1), or kBaseLink.
  int parent(int i) const {
    const int p = joints[static_cast<size_t>(i)].parent;
    return p == kPreviousJoint ? i - 1 : p;
  }
};

}  // namespace dyngen
