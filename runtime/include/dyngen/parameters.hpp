// The standard dynamic parameters of a chain (Siciliano et al., *Robotics*, Sec. 7.2.2), in
// the order of a generated model's kParams / kParamNames:
//   per link i: [m, mx, my, mz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz, Im]
//     link i with the rotors of the joints it carries (joint i+1 for a serial chain; over a tree
//     every joint whose parent is i), first moments m l_C and the inertia matrix
//     about the origin of link frame i (Ixy = I(0,1) = -sum m x y), Im the spin inertia of the
//     rotor that drives joint i;
//   then per joint i: [Fv, Fcp, Fcn] (viscous; Coulomb torque for qd > 0 and for qd < 0), or
//   [Fv, Fs, 0] for a joint with a smooth Coulomb friction (Fs its amplitude); then, where
//   Chain::has_friction_offsets, per joint i Fo_i (the constant friction torque).
// A generated model built with --symbolic-params takes this vector as its `params` argument.
#pragma once

#include <Eigen/Core>

#include "dyngen/chain.hpp"

namespace dyngen {

constexpr int kParametersPerLink = 11;
constexpr int kParametersPerJoint = 3;

/// Mass properties of the body moved by joint i: link i plus the rotors mounted on it, those of
/// the joints it carries (Sec. 7.2.2, link i together with rotor i+1: m_i = m_li + m_m(i+1), for
/// a serial chain; over a tree every joint j with Chain::parent(j) = i), as mass,
/// first moment m_i r_{i,Ci} and inertia about o_i (the book's hat I_i), all in frame i, so that
/// a massless body needs no division by m_i.
struct BodyInertia {
  double mass = 0.0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();    ///< m_i r_{i,Ci}^i, kg m
  Eigen::Matrix3d inertia_origin = Eigen::Matrix3d::Zero();  ///< hat I_i, kg m^2
};

/// The body moved by joint i (0-based).
BodyInertia carried_body(const Chain& chain, int i);

/// S^T(r) S(r) = (r^T r) 1 - r r^T: the Steiner term m S^T(r) S(r) moves an inertia tensor from
/// the centre of mass to a point at -r from it (Steiner's theorem, Sec. 7.2.2).
Eigen::Matrix3d steiner(const Eigen::Vector3d& r);

/// The standard parameter vector (14 n entries, and n friction offsets where
/// Chain::has_friction_offsets) of `chain`.
Eigen::VectorXd standard_parameters(const Chain& chain);

}  // namespace dyngen
