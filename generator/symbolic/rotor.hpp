// The motor rotor of a joint, written once for every formulation (Siciliano et al., *Robotics*,
// Sec. 7.1.1 and 7.5.2): rotor i sits on link i-1, spins about z_m (frame i-1) at k_r qd_i
// relative to it, and has spin inertia I_m. Its mass and transverse inertia are part of the body
// of link i-1 (DynamicParameters::carried_body); what is left is the spin:
//   kinetic energy   1/2 k_r^2 I_m qd_i^2 + k_r I_m qd_i z_m^T omega_{i-1} (+ the carrier's terms)
//   so in B          k_r^2 I_m on b_ii (reflected inertia), and the spin coupling of joint i with
//                    each joint j < i through the momentum k_r I_m z_m per unit qd_i;
//   in Newton-Euler  k_r I_m z_m^T (omegadot_{i-1} + k_r qdd_i z_m) added to tau_i (eqs. 7.111,
//                    7.114), and k_r I_m (qdd_i z_m + qd_i omega_{i-1} x z_m) to the moment on
//                    link i-1 (eq. 7.113).
// With rotor_model: reflected only the first term stays: k_r^2 I_m on b_ii, k_r^2 I_m qdd_i in
// tau_i, no coupling, nothing on link i-1 (the toolboxes' and simulators' "armature").
#pragma once

#include <ginac/ginac.h>

#include <optional>

#include "model/robot_model.hpp"
#include "symbolic/dynamic_parameters.hpp"
#include "symbolic/vector_algebra.hpp"

namespace dyngen::symbolic {

struct Rotor {
  GiNaC::ex gear_ratio;         ///< k_r
  GiNaC::ex spin_inertia;       ///< I_m (a symbol with --symbolic-params)
  model::ExVec3 axis;           ///< z_m, unit, in frame i-1
  bool reflected_only = false;  ///< model::RotorModel::kReflected

  /// k_r^2 I_m, on b_ii.
  GiNaC::ex reflected_inertia() const;
  /// k_r I_m z_m: the rotor's spin momentum per unit qd_i (frame i-1).
  model::ExVec3 spin_momentum_per_rate() const;
  /// k_r I_m z_m^T (omegadot_{i-1} + k_r qdd_i z_m): its share of tau_i.
  GiNaC::ex joint_torque(const model::ExVec3& parent_angular_acceleration,
                         const GiNaC::ex& qdd) const;
  /// k_r I_m (qdd_i z_m + qd_i omega_{i-1} x z_m): the moment it needs from link i-1 (frame
  /// i-1), added to the moment link i-1 transmits.
  model::ExVec3 moment_on_carrier(const model::ExVec3& parent_angular_velocity, const GiNaC::ex& qd,
                                  const GiNaC::ex& qdd) const;
};

/// The rotor of joint i, or none for a joint without a motor.
std::optional<Rotor> rotor_of(const model::Joint& joint, const DynamicParameters& parameters,
                              int i);

}  // namespace dyngen::symbolic
