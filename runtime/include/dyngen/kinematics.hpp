// Numeric kinematics and energies of a Chain, a serial chain or a tree (Eigen only, no GiNaC).
//
// Frames: the world frame, in which the base frame stands at Chain::base; link frame 0 is the
// base frame; link frame i is attached to the link of joint i - 1 (0-based joints), i = 1..n, so
// that link frame i is link i of the book's serial chain. The tool frame is fixed in the link of
// the last joint (Chain::tool); the named frames (Chain::frames) in any link. All results are in
// world-frame components unless stated.
//
// Over a tree every quantity of a link follows its parent path (the joints that move it: the
// joint of the link, its parent, the parent's parent, ... up to the base); a serial chain is the
// special case where the path of link i is joints 1..i.
//
// The energy functions are deliberately *not* derived from the mass matrix: they evaluate the
// book's definitions (Siciliano et al., *Robotics*, Secs. 7.1.1, 7.1.2) body by body, from the
// velocities of the link and rotor centres, so that they can cross-check the Newton-Euler
// recursion (rnea.hpp) through the Lagrange equations.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "dyngen/chain.hpp"

namespace dyngen {

/// The axes in which a frame's Jacobian (and Jdot qd) reports the twist [v; omega] of the frame
/// (v: the velocity of the frame origin, omega: the angular velocity). Named after Pinocchio's
/// ReferenceFrame.
enum class JacobianFrame {
  /// Pinocchio's LOCAL_WORLD_ALIGNED: world-frame axes; the book's geometric Jacobian
  /// (Siciliano et al., *Robotics*, Sec. 3.1.3) of the frame.
  kLocalWorldAligned,
  /// Pinocchio's LOCAL: the same twist in the frame's own axes, [R^T v; R^T omega] with R the
  /// frame's orientation in the world (J_local = diag(R^T, R^T) J_world_aligned).
  kLocal,
};

/// A_i(q_i) = pre_i * Motion(axis_i, q_i) * post_i: the pose of the link frame of joint i in its
/// parent's link frame for the joint value q_i (rad for a revolute joint, m for a prismatic one).
Eigen::Isometry3d joint_transform(const ChainJoint& joint, double q);

/// Pose of link frame i in the world frame, for 0 <= i <= n: Chain::base times the joint
/// transforms along the parent path of link i; for a serial chain Chain::base A_1(q_1) ...
/// A_i(q_i), the book's T_0^i with the base placed. i = 0 gives Chain::base; link frame i is the
/// link of the 0-based joint i - 1. q: n joint values. Throws std::invalid_argument if
/// q.size() != n or the joints are not in topological order (detail::check_tree), and
/// std::out_of_range if i is outside [0, n].
Eigen::Isometry3d link_pose(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q, int i);

/// Pose of the tool frame in the world frame: link_pose(n) * Chain::tool. Positions in m.
Eigen::Isometry3d forward_kinematics(const Chain& chain,
                                     const Eigen::Ref<const Eigen::VectorXd>& q);

/// Geometric Jacobian of the tool frame, 6 x n, world-frame components (Sec. 3.1.3: columns
/// [z_{i-1} x (p - p_{i-1}); z_{i-1}] for a revolute joint and
/// [z_{i-1}; 0] for a prismatic one). Rows 0-2: linear velocity of the tool-frame origin, m/s per
/// unit joint velocity; rows 3-5: angular velocity, rad/s per unit joint velocity.
/// Generalisation: z_{i-1} is the joint axis R_0^{i-1} R_pre axis, and p_{i-1} is replaced by the
/// joint-frame origin (a point on the joint axis, fixed in the parent link); the two coincide for
/// standard DH, where pre = I. Over a tree only the joints on the parent path of the tool's link
/// have a column; the others' are zero.
Eigen::Matrix<double, 6, Eigen::Dynamic> geometric_jacobian(
    const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q);

/// Pose of chain.frames[frame] in the world frame: link_pose(link + 1) * placement.
/// Throws std::out_of_range if `frame` is not an index of chain.frames, std::invalid_argument if
/// its link is not a joint of the chain or kBaseLink (and as link_pose).
Eigen::Isometry3d frame_pose(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                             int frame);

/// Jacobian of chain.frames[frame], 6 x n: rows 0-2 the velocity of the frame origin, rows 3-5
/// the angular velocity, in world axes (kLocalWorldAligned: the geometric Jacobian of Sec. 3.1.3,
/// as geometric_jacobian() for the tool) or in the frame's own axes (kLocal). Zero columns for
/// the joints off the frame's parent path (all zero for a frame on the base). Throws as
/// frame_pose().
Eigen::Matrix<double, 6, Eigen::Dynamic> frame_jacobian(
    const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q, int frame,
    JacobianFrame axes = JacobianFrame::kLocalWorldAligned);

/// d/dt(J) qd for the frame_jacobian() J of chain.frames[frame] in the same axes, at (q, qd), so
/// that the frame's acceleration is J qdd + Jdot qd (Sec. 3.1.3 differentiated; the base at
/// rest):
///  * kLocalWorldAligned: the classical acceleration of the frame origin (m/s^2, rows 0-2) and
///    the angular acceleration (rad/s^2, rows 3-5) for qdd = 0, world axes;
///  * kLocal: the derivative of the LOCAL Jacobian, d/dt(diag(R^T, R^T) J_wa) qd, which is per
///    3-block R^T (Jdot_wa qd) - omega_local x (R^T J_wa qd) (from d/dt R^T = -[omega_local]x R^T,
///    omega_local = R^T omega); for the angular block the second term vanishes.
/// Throws as frame_pose(), and std::invalid_argument if qd.size() != n.
Vector6 frame_jacobian_dot_qd(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                              const Eigen::Ref<const Eigen::VectorXd>& qd, int frame,
                              JacobianFrame axes = JacobianFrame::kLocalWorldAligned);

/// Kinetic energy T(q, qd), J, of the links and the motor rotors (Sec. 7.1.1):
///   T = sum_i 1/2 m_li |v_Ci|^2 + 1/2 omega_i^T R_i I_li R_i^T omega_i            (link i)
///         + 1/2 m_mi |v_mi|^2 + 1/2 omega_mi^T R_p I_mi R_p^T omega_mi          (rotor i)
/// with p = parent(i) the link carrying rotor i (i - 1 for a serial chain; the base, at rest,
/// for kBaseLink), omega_mi = omega_p + k_ri qd_i z_mi and the full rotor tensor
/// I_mi = I_t (1 - z z^T) + I_m z z^T about the rotor centre. Velocities come from the Jacobian
/// columns of each body point; O(n^2), meant for checks. qd in rad/s or m/s.
double kinetic_energy(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& qd);

/// Potential energy U(q), J (Sec. 7.1.2):
///   U = -sum_i (m_li g0^T p_li + m_mi g0^T p_mi), g0 = Chain::gravity, p the world-frame
/// positions (world frame, m/s^2 and m). Includes the (constant) term of a rotor mounted on the
/// base.
double potential_energy(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q);

namespace detail {

/// Throws std::invalid_argument naming `what` unless v.size() == chain.dof().
void check_size(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& v, const char* what);

/// Throws std::invalid_argument, naming the joint, unless every joint's parent (resolved by
/// Chain::parent) is kBaseLink or a joint before it: the topological order every algorithm
/// relies on. O(n).
void check_tree(const Chain& chain);

/// chain.frames[frame]; throws std::out_of_range unless `frame` is an index of chain.frames and
/// std::invalid_argument, naming the frame, unless its link is kBaseLink or a joint of the chain.
const Frame& checked_frame(const Chain& chain, int frame);

/// The parent path of link frame `link` (0 = base, i = the link of joint i - 1): the joints that
/// move it, root first (ascending indices); empty for the base. Not checked.
std::vector<int> parent_path(const Chain& chain, int link);

/// Rotor inertia tensor about its centre, parent-link axes: I_t (1 - z z^T) + I_m z z^T.
Eigen::Matrix3d rotor_inertia(const RotorParameters& rotor);

}  // namespace detail

}  // namespace dyngen
