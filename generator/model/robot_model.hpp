// The exact, validated description of a serial manipulator, as read from a robot file.
//
// Every number here is an exact GiNaC constant: a rational (decimal strings such as "0.0825"
// become 33/400), or a rational multiple of pi for angles.  Floating point never enters the
// model; the symbolic derivation relies on that (cos(pi/2) must be 0, not 6e-17).
#pragma once

#include <ginac/ginac.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace dyngen::model {

/// Where a value came from in the robot file (1-based line and column; 0 when unknown).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
};

using ExVec3 = std::array<GiNaC::ex, 3>;
using ExMat3 = std::array<ExVec3, 3>;  // row-major: m[row][col]

enum class JointType { kRevolute, kPrismatic };

/// How the joint's frame is given in the file.
enum class FrameConvention {
  kStandardDH,  ///< A_i = Rz(theta_i + q_i) Tz(d_i) Tx(a_i) Rx(alpha_i)   (Siciliano et al.)
  kModifiedDH,  ///< A_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i + q_i) Tz(d_i)   (Craig)
  kGeneral,     ///< A_i = Trans(xyz) RPY(rpy) Motion(axis, q_i)   (URDF style)
};

/// Denavit-Hartenberg numbers of one joint. For modified DH, `a` and `alpha` are a_{i-1},
/// alpha_{i-1}. `theta` is the offset added to q_i for a revolute joint (the constant angle for a
/// prismatic one); `d` is the constant offset (added to q_i for a prismatic joint).
struct DhParameters {
  GiNaC::ex a = 0, alpha = 0, d = 0, theta = 0;
};

/// A fixed transform given as a translation and roll-pitch-yaw angles (R = Rz(yaw) Ry(pitch)
/// Rx(roll)).
struct OriginXyzRpy {
  ExVec3 xyz{0, 0, 0};
  ExVec3 rpy{0, 0, 0};
};

/// A rigid transform with exact entries: x_parent = rotation * x_child + translation.
struct ExactTransform {
  ExMat3 rotation{ExVec3{1, 0, 0}, ExVec3{0, 1, 0}, ExVec3{0, 0, 1}};
  ExVec3 translation{0, 0, 0};
};

/// Mass properties of one link, in its link frame (frame i).
struct LinkInertial {
  GiNaC::ex mass = 0;   ///< kg, > 0
  ExVec3 com{0, 0, 0};  ///< m, centre of mass in the link frame
  ExMat3 inertia{};  ///< kg m^2, tensor about the COM with link-frame axes (symmetric, realizable)
};

/// How a rotor enters the dynamics (robot.yaml `rotor_model`).
enum class RotorModel {
  /// Siciliano et al., Sec. 7.1.1: a rigid body on link i-1 spinning at k_r qd_i about z_m:
  /// k_r^2 I_m on b_ii, the coupling k_r I_m z_m with the joints below, its mass and inertia
  /// carried by link i-1.
  kFull,
  /// The reflected inertia k_r^2 I_m on b_ii alone (the "armature" of toolboxes and simulators).
  kReflected,
};

/// The motor driving a joint, mounted on the previous link (Siciliano et al., *Robotics*,
/// Sec. 7.1.1, the rotor of motor i): omega_m = omega_{i-1} + k_r qd_i z_m.
struct Motor {
  GiNaC::ex gear_ratio = 0;          ///< k_r (sign kept: it matters for the rotor/link coupling)
  GiNaC::ex inertia = 0;             ///< I_m, kg m^2, rotor inertia about its spin axis
  GiNaC::ex mass = 0;                ///< m_m, kg
  GiNaC::ex transverse_inertia = 0;  ///< rotor inertia about an axis orthogonal to the spin axis
  std::optional<ExVec3>
      position;                ///< rotor centre in the parent link frame; default: the joint origin
  std::optional<ExVec3> axis;  ///< unit spin axis in the parent link frame; default: the joint axis
  /// kReflected: only gear_ratio and inertia enter (mass, transverse_inertia, position and axis
  /// are zero or unset).
  RotorModel model = RotorModel::kFull;
};

/// A smooth Coulomb friction torque, in place of the discontinuous one:
///   sigmoid  amplitude / (1 + exp(-slope (qd + shift))) - amplitude / (1 + exp(-slope shift))
///            (Gaz et al., RA-L 2019, identified for the Panda: phi1, phi2, phi3; zero at qd = 0)
///   tanh     amplitude tanh(slope qd)
/// The amplitude enters the torque linearly (a regressor column); slope and shift do not.
struct SmoothCoulomb {
  enum class Form { kSigmoid, kTanh };
  Form form = Form::kTanh;
  GiNaC::ex amplitude = 0;  ///< N m (N), >= 0
  GiNaC::ex slope = 0;      ///< s/rad (s/m), > 0
  GiNaC::ex shift = 0;      ///< rad/s (m/s); sigmoid only
};

/// tau_f = F_v qd + (qd > 0 ? coulomb_positive : qd < 0 ? coulomb_negative : 0) + F_o, or
/// F_v qd + smooth(qd) + F_o when `smooth` is set (the Coulomb fields are then zero).
/// A symmetric Coulomb friction F_s sgn(qd) has coulomb_negative = -coulomb_positive.
struct Friction {
  GiNaC::ex viscous = 0;
  GiNaC::ex coulomb_positive = 0;
  GiNaC::ex coulomb_negative = 0;
  std::optional<SmoothCoulomb> smooth;
  /// F_o, a constant torque (N m or N, any sign: an identified bias); written or not, since a
  /// file that gives one for some joint gets an offset parameter for every joint.
  std::optional<GiNaC::ex> offset;
};

struct Limits {
  std::optional<GiNaC::ex> lower, upper;  ///< rad or m
  std::optional<GiNaC::ex> velocity;      ///< rad/s or m/s, > 0
  std::optional<GiNaC::ex> effort;        ///< N m or N, > 0
};

/// Joint::parent of a joint carried by the base.
constexpr int kBaseLink = -1;
/// Joint::parent of a joint carried by the link of the joint before it (a serial chain), the
/// default so that a hand-built chain needs no parents.
constexpr int kPreviousJoint = -2;

/// One term of a JointCoupling: coefficient * q_joint.
struct CouplingTerm {
  int joint = 0;  ///< an independent joint (index in RobotModel::joints)
  GiNaC::ex coefficient = 1;
};

/// A joint whose coordinate is an exact affine function of independent joints' coordinates, as
/// the parallelogram arm's closure makes theta_2' = theta_1'' - theta_1' (Siciliano et al.,
/// *Robotics*, Sec. 7.3.3), or a URDF <mimic>: q_j = sum_k coefficient_k q_{joint_k} + offset.
/// The model is then reduced to the independent coordinates (B_a = A^T B A, A = dq/dq_a).
struct JointCoupling {
  /// Independent joints only (couplings that name coupled joints are resolved on assembly), each
  /// once, in index order; no term: the joint is held at `offset`.
  std::vector<CouplingTerm> terms;
  GiNaC::ex offset = 0;  ///< rad or m, exact
  SourceLocation location;
};

struct Joint {
  std::string name;
  /// The joint whose link carries this one (its index in RobotModel::joints, always smaller than
  /// this joint's), kBaseLink, or kPreviousJoint. Read it through RobotModel::parent().
  int parent = kPreviousJoint;
  JointType type = JointType::kRevolute;
  FrameConvention convention = FrameConvention::kStandardDH;
  DhParameters dh;      ///< used by kStandardDH and kModifiedDH
  OriginXyzRpy origin;  ///< used by kGeneral
  /// A fixed transform before the joint's own frame (any convention): the fixed joints before it,
  /// merged by assemble_robot(); identity when there are none.
  ExactTransform placement;
  ExVec3 axis{0, 0, 1};  ///< used by kGeneral: unit axis in the joint frame
  LinkInertial link;     ///< the link this joint moves
  std::optional<Motor> motor;
  Friction friction;
  Limits limits;
  /// Set for a dependent joint: its coordinate follows the independent joints'.
  std::optional<JointCoupling> coupling;
  SourceLocation location;  ///< where the joint entry starts
};

/// A length the robot file marks as a parameter ({value: 0.4318, symbol: a2}): with
/// --symbolic-params the generated code reads it from the parameter array instead of folding it.
struct LengthParameter {
  GiNaC::symbol symbol;
  GiNaC::ex value;  ///< exact
  SourceLocation location;
  /// Where its `symbol:` is written, and that field's path (for the symbolic layer's check of
  /// the name, symbolic/symbol_names.hpp).
  SourceLocation symbol_location;
  std::string symbol_field;
};

/// A link of the chain whose file gives no mass properties (a URDF link without <inertial>, as
/// in most kinematics-only support packages): the kinematic functions can be generated, the
/// dynamic ones cannot.
struct MissingInertial {
  std::string link;         ///< the link's name
  SourceLocation location;  ///< where the link is written
};

/// A frame fixed in a link (robot.yaml `frames:`, a URDF link): a sensor, a tool, a collision
/// body. Its pose and Jacobians can be generated (`--frames`).
struct NamedFrame {
  std::string name;          ///< unique among the frames; a C++ identifier
  int link = kBaseLink;      ///< the joint whose link carries it, or kBaseLink
  ExactTransform placement;  ///< link frame <- named frame
  SourceLocation location;
};

/// What a loop closure makes coincide (robot.yaml `loops:`).
enum class LoopConstraint {
  kPlanarPoint,  ///< the two frames' origins, in a world plane: 2 equations
  kPoint,        ///< the two frames' origins: 3 equations
  kFrame,        ///< the two frames, origin and axes: 6 equations
};

/// A closed kinematic loop, declared on the open tree as the coincidence of two named frames on
/// different branches (Siciliano et al., *Robotics*, Sec. 7.3.3, closed chains: the tree is the
/// loop cut open; phi(q) = 0 closes it again). The generated code gives phi, its Jacobian J_c and
/// Jdot_c qd; the runtime closes, projects and simulates.
struct LoopClosure {
  std::string name;  ///< unique among the loops; a C++ identifier
  int frame_a = 0;   ///< index in RobotModel::frames
  int frame_b = 0;   ///< index in RobotModel::frames
  LoopConstraint constraint = LoopConstraint::kPoint;
  /// kPlanarPoint: the world axis normal to the plane (0 x, 1 y, 2 z); the two others are the
  /// equations.
  int normal_axis = 2;
  SourceLocation location;

  int rows() const {
    return constraint == LoopConstraint::kPlanarPoint ? 2
           : constraint == LoopConstraint::kPoint     ? 3
                                                      : 6;
  }
};

struct RobotModel {
  std::string name;           ///< a C++ identifier; the stem of the file in robots/
  std::string source_file;    ///< as given on the command line (for messages)
  std::string source_sha256;  ///< of the file's bytes (for the generated banner)
  ExVec3 gravity{0, 0, 0};    ///< m/s^2, gravitational acceleration in the world frame
  /// world <- base: where the robot's base frame stands in the world (identity: they coincide).
  /// Poses and Jacobians are reported in the world frame.
  ExactTransform base;
  /// Joints in an order where every parent comes before its children (a depth-first order for a
  /// URDF); a serial chain has parent(i) = i - 1.
  std::vector<Joint> joints;
  /// Frames fixed in the links, in file order (a URDF: every link, in the joints' order).
  std::vector<NamedFrame> frames;
  /// The loop closures, in file order; empty for a tree.
  std::vector<LoopClosure> loops;
  /// The actuated joints of a robot with loops (indices in joints, independent ones), in file
  /// order; the others are passive.
  std::vector<int> actuated;
  std::optional<ExactTransform> tool;  ///< tool frame in the last link frame
  /// The marked lengths, in the order of first appearance. The fields that use one hold its
  /// symbol when the file was loaded with LoadOptions::length_symbols, its value otherwise.
  std::vector<LengthParameter> lengths;
  /// Moving links without mass properties, in chain order; empty for a complete model.
  std::vector<MissingInertial> missing_inertials;
  /// The bodies that are not physical and that the file keeps as written all the same
  /// (physical_consistency: false), by path (joints[2].link), in file order.
  std::vector<std::string> unchecked_bodies;
  /// What assembly found that the user should know about (a merged body that is not physical,
  /// kept because a part of it is kept as written), located ("file:line:column: warning: ..."),
  /// for the command line to print.
  std::vector<std::string> warnings;

  bool kinematics_only() const { return !missing_inertials.empty(); }
  int dof() const { return static_cast<int>(joints.size()); }
  /// The joint whose link carries joint i, or kBaseLink.
  int parent(int i) const {
    const int p = joints[static_cast<size_t>(i)].parent;
    return p == kPreviousJoint ? i - 1 : p;
  }
  /// Whether the robot file places the base away from the world frame (`base:`).
  bool base_is_placed() const {
    for (int i = 0; i < 3; ++i) {
      if (!base.translation[i].is_zero()) return true;
      for (int k = 0; k < 3; ++k)
        if (!(base.rotation[i][k] - (i == k ? 1 : 0)).is_zero()) return true;
    }
    return false;
  }
  /// Whether some joint's coordinate is coupled to others' (the model is reduced).
  bool is_coupled() const {
    for (const Joint& joint : joints)
      if (joint.coupling) return true;
    return false;
  }
  /// The joints whose coordinates are the model's (every joint when nothing is coupled).
  std::vector<int> independent_joints() const {
    std::vector<int> independent;
    for (int i = 0; i < dof(); ++i)
      if (!joints[static_cast<size_t>(i)].coupling) independent.push_back(i);
    return independent;
  }
  /// Whether some joint has a parent other than the joint before it.
  bool is_tree() const {
    for (int i = 0; i < dof(); ++i)
      if (parent(i) != i - 1) return true;
    return false;
  }
  /// Whether joint `ancestor` moves the link of joint i (i itself included).
  bool moves(int ancestor, int i) const {
    for (int k = i; k >= 0; k = parent(k))
      if (k == ancestor) return true;
    return false;
  }
};

}  // namespace dyngen::model
