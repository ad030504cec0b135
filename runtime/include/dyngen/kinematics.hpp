// Numeric kinematics and energies of a Chain (Eigen only, no GiNaC).
//
// Frames: link frame 0 is the base; link frame i is attached to link i, i = 1..n; the tool frame
// is fixed in link n (Chain::tool). All results are in base-frame components unless stated.
//
// The energy functions are deliberately *not* derived from the mass matrix: they evaluate the
// book's definitions (Siciliano et al., *Robotics*, Secs. 7.1.1, 7.1.2) body by body, from the
// velocities of the link and rotor centres, so that they can cross-check the Newton-Euler
// recursion (rnea.hpp) through the Lagrange equations.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "dyngen/chain.hpp"

namespace dyngen {

/// A_i(q_i) = pre_i * Motion(axis_i, q_i) * post_i: the pose of link frame i in link frame i-1
/// for the joint value q_i (rad for a revolute joint, m for a prismatic one).
Eigen::Isometry3d joint_transform(const ChainJoint& joint, double q);

/// Pose of link frame i in the base frame, T_0^i = A_1(q_1) ... A_i(q_i), for 0 <= i <= n
/// (i = 0 gives the identity). q: n joint values. Throws std::invalid_argument if q.size() != n
/// and std::out_of_range if i is outside [0, n].
Eigen::Isometry3d link_pose(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q, int i);

/// Pose of the tool frame in the base frame: T_0^n * Chain::tool. Positions in m.
Eigen::Isometry3d forward_kinematics(const Chain& chain,
                                     const Eigen::Ref<const Eigen::VectorXd>& q);

/// Geometric Jacobian of the tool frame, 6 x n, base-frame components (Sec. 3.1.3: columns
/// [z_{i-1} x (p - p_{i-1}); z_{i-1}] for a revolute joint and
/// [z_{i-1}; 0] for a prismatic one). Rows 0-2: linear velocity of the tool-frame origin, m/s per
/// unit joint velocity; rows 3-5: angular velocity, rad/s per unit joint velocity.
/// Generalisation: z_{i-1} is the joint axis R_0^{i-1} R_pre axis, and p_{i-1} is replaced by the
/// joint-frame origin (a point on the joint axis, fixed in link i-1); the two coincide for
/// standard DH, where pre = I.
Eigen::Matrix<double, 6, Eigen::Dynamic> geometric_jacobian(
    const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q);

/// Kinetic energy T(q, qd), J, of the links and the motor rotors (Sec. 7.1.1):
///   T = sum_i 1/2 m_li |v_Ci|^2 + 1/2 omega_i^T R_i I_li R_i^T omega_i            (link i)
///         + 1/2 m_mi |v_mi|^2 + 1/2 omega_mi^T R_{i-1} I_mi R_{i-1}^T omega_mi      (rotor i)
/// with omega_mi = omega_{i-1} + k_ri qd_i z_mi and the full rotor tensor
/// I_mi = I_t (1 - z z^T) + I_m z z^T about the rotor centre. Velocities come from the Jacobian
/// columns of each body point; O(n^2), meant for checks. qd in rad/s or m/s.
double kinetic_energy(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& qd);

/// Potential energy U(q), J (Sec. 7.1.2):
///   U = -sum_i (m_li g0^T p_li + m_mi g0^T p_mi), g0 = Chain::gravity (base frame, m/s^2).
/// Includes the (constant) term of a rotor mounted on the base.
double potential_energy(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q);

namespace detail {

/// Throws std::invalid_argument naming `what` unless v.size() == chain.dof().
void check_size(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& v, const char* what);

/// Rotor inertia tensor about its centre, parent-link axes: I_t (1 - z z^T) + I_m z z^T.
Eigen::Matrix3d rotor_inertia(const RotorParameters& rotor);

}  // namespace detail

}  // namespace dyngen
