// The dynamic parameters the equations of motion are linear in (Siciliano et al., *Robotics*,
// Sec. 7.2.2), either as the robot file's exact values or as symbols that the generated
// code reads from a parameter array (--symbolic-params).
//
// The standard parameter vector, P = 14 n entries (15 n with friction offsets):
//   per link i (1..n), 11 entries about the origin of link frame i, link-frame axes:
//     m_i, mx_i, my_i, mz_i, Ixx_i, Ixy_i, Ixz_i, Iyy_i, Iyz_i, Izz_i, Im_i
//   where (m, m l_C, I) are those of link i together with the rotor of joint i+1 that it carries
//   (as in Sec. 7.2.2), I is the inertia *matrix* about the frame origin (so
//   Ixy = I[0][1] = -sum m x y, the sign convention of the tensor, not of the product of inertia),
//   and Im_i is the spin inertia of the rotor that drives joint i (before the gear ratio);
//   then per joint i, 3 entries: Fv_i (viscous), Fcp_i and Fcn_i (Coulomb torque for qd > 0 and
//   for qd < 0; Fcn = -Fcp for symmetric friction), or for a joint with a smooth Coulomb
//   friction Fv_i, Fs_i (its amplitude) and an unused Fcn_i (zero: the torque Fs_i sigma(qd_i)
//   has one linear coefficient; sigma's slope and shift are constants, not parameters);
//   then, when the robot file gives some joint a friction offset, per joint i Fo_i (the
//   constant friction torque; zero where the file gives none).
// With --symbolic-params, the lengths the robot file marks as symbols follow (the dynamics are
// linear in the standard entries, not in these).
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <vector>

#include "model/robot_model.hpp"
#include "symbolic/spatial_algebra.hpp"

namespace dyngen::symbolic {

/// Mass properties of a rigid body in one frame: mass, first moment m c, and the inertia tensor
/// about the frame's origin.
using RigidBodyInertia = SpatialInertia;

/// tau_f,i = F_v qd + (qd > 0 ? coulomb_positive : qd < 0 ? coulomb_negative : 0), or with
/// `smooth` F_v qd + coulomb_positive sigma(qd): coulomb_positive is then the smooth model's
/// amplitude (a parameter), `smooth` gives sigma's constants, and coulomb_negative is zero.
struct JointFriction {
  GiNaC::ex viscous, coulomb_positive, coulomb_negative;
  std::optional<model::SmoothCoulomb> smooth;
  GiNaC::ex offset = 0;  ///< F_o, added to the torque
};

class DynamicParameters {
 public:
  static constexpr int kPerLink = 11;
  static constexpr int kPerJoint = 3;

  /// The parameters as the model gives them (exact numbers, or whatever symbols it holds).
  static DynamicParameters from_model(const model::RobotModel& robot);
  /// Every standard parameter a symbol, named as in the header comment, then the model's marked
  /// lengths (robot.lengths); values() holds the model's numbers.
  /// Without `with_lengths` the marked lengths are left out (the model's fields hold values).
  static DynamicParameters symbolic(const model::RobotModel& robot, bool with_lengths = true);

  /// Link i with the rotor of joint i+1, in frame i (index 0..n-1).
  const RigidBodyInertia& carried_body(int i) const { return bodies_.at(static_cast<size_t>(i)); }
  /// Im of the rotor driving joint i (0 without a motor).
  const GiNaC::ex& rotor_inertia(int i) const { return rotors_.at(static_cast<size_t>(i)); }
  const JointFriction& friction(int i) const { return friction_.at(static_cast<size_t>(i)); }

  bool is_symbolic() const { return !symbols_.empty(); }
  /// The parameter symbols in vector order (empty unless symbolic()).
  const std::vector<GiNaC::symbol>& symbols() const { return symbols_; }
  /// Names and exact values of the standard vector, in order (always available).
  const std::vector<std::string>& names() const { return names_; }
  const std::vector<GiNaC::ex>& values() const { return values_; }
  int size() const { return static_cast<int>(values_.size()); }
  /// The links (of the tree: a coupled robot's are more than its coordinates).
  int links() const { return static_cast<int>(bodies_.size()); }
  /// Whether the vector has the friction offsets Fo_i (some joint of the file has an offset).
  bool has_friction_offsets() const { return has_offsets_; }
  /// The index of Fo_i in the vector (has_friction_offsets() only).
  int friction_offset_index(int i) const { return links() * (kPerLink + kPerJoint) + i; }
  /// The standard entries only (14 n, and n offsets where there are), without marked lengths.
  int standard_size() const {
    return links() * (kPerLink + kPerJoint) + (has_offsets_ ? links() : 0);
  }
  /// True when a marked length is a parameter: then the kinematics read `params` too.
  bool has_lengths() const { return size() > standard_size(); }

 private:
  std::vector<RigidBodyInertia> bodies_;
  std::vector<GiNaC::ex> rotors_;
  std::vector<JointFriction> friction_;
  bool has_offsets_ = false;
  std::vector<GiNaC::symbol> symbols_;
  std::vector<std::string> names_;
  std::vector<GiNaC::ex> values_;
};

}  // namespace dyngen::symbolic
