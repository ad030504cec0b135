// The runtime's numeric recursive Newton-Euler algorithm with motor rotors (Eigen only, no GiNaC).
//
// It is the reference against which the generated closed-form models are checked, so it follows
// the recursive algorithm of Siciliano et al., *Robotics*, Sec. 7.5.2, eqs. (7.107)-(7.114) (all
// vectors in the current link frame), generalised from standard DH to any joint of the form
//   A_i(q_i) = pre_i * Motion(axis_i, q_i) * post_i            (see dyngen/chain.hpp)
// and from a serial chain to a tree: the forward recursion starts each link from its parent's
// velocities and accelerations (the base's, at rest, for a joint on the base), the backward one
// adds each link's force and moment into its parent's (the book's recursion is the case
// parent(i) = i - 1). The joint model is
//   tau = B(q) qdd + C(q, qd) qd + F_v qd + f_s(qd) + g(q) + J^T(q) h_e + sum_f J_f^T(q) h_f
// (the joint space dynamic model, Sec. 7.1.3, with a wrench h_f at each frame f), where tau_i is
// N m for a revolute joint and N for a prismatic one, and q, qd, qdd are in rad, rad/s, rad/s^2
// or m, m/s, m/s^2.
//
// Bodies (Sec. 7.2.2, link i together with the rotors it carries: rotor i+1 for a serial chain):
// the rotor of the motor of joint j is mounted on link parent(j); its mass and its full inertia
// tensor I_t (1 - z z^T) + I_m z z^T are lumped into that link's body (Steiner), and its spin
// k_r qd_j relative to that link contributes the gyroscopic terms of (7.111), (7.113) and (7.114).
// This is exact because the rotor is symmetric about its spin axis, so its tensor, seen from the
// link, does not change as it spins. The rotor of a joint on the base (joint 1 of a serial chain)
// contributes only its spin term to its own joint's torque.
//
// Gravity and wrench components are in the world frame (Chain::gravity, WrenchFrame::kWorld); the
// recursion itself runs in the link frames, from the base frame, where gravity is
// R_base^T Chain::gravity.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "dyngen/chain.hpp"

namespace dyngen {

/// Axes in which a wrench's components are given (InverseDynamicsOptions::tool_wrench,
/// FrameWrench::wrench).
enum class WrenchFrame {
  /// World-frame axes, the axes of every pose and Jacobian: J^T h expects these.
  kWorld,
  /// The former name of kWorld (from when the world frame was the base frame, as it still is
  /// when Chain::base is the identity).
  kBase = kWorld,
  /// The axes of the frame the wrench acts at: the tool frame for tool_wrench,
  /// chain.frames[frame] for a FrameWrench.
  kLocal,
  /// tool_wrench's name for kLocal: tool-frame axes (the frame Chain::tool fixes in the last link).
  kTool = kLocal,
};

/// A wrench at a named frame, with tool_wrench's convention (the book's h_e, Sec. 7.1.3): force f
/// (N, rows 0-2) and moment mu (N m, rows 3-5, about the origin of chain.frames[frame]) exerted
/// *by the robot on the environment* there; it adds J_f^T(q) h to tau, J_f the world-aligned
/// frame_jacobian() of the frame (kinematics.hpp), h in world axes. A wrench on a frame of the base
/// adds nothing.
struct FrameWrench {
  int frame = 0;  ///< index into Chain::frames
  Vector6 wrench = Vector6::Zero();
  WrenchFrame components = WrenchFrame::kWorld;  ///< world axes, or the frame's own (kLocal)
};

struct InverseDynamicsOptions {
  /// Add g(q): the base accelerates at -Chain::gravity (Sec. 7.5.2, initial condition pdd_0 - g_0).
  bool include_gravity = true;
  /// Add F_v qd + f_s(qd), see friction_torque().
  bool include_friction = true;
  /// h_e = [f; mu]: force (N, rows 0-2) and moment (N m, rows 3-5, about the tool-frame origin)
  /// exerted *by the tool on the environment*; it adds J^T(q) h_e to tau, J the geometric
  /// Jacobian of the tool frame (kinematics.hpp). Zero by default.
  Vector6 tool_wrench = Vector6::Zero();
  /// Components of tool_wrench: world frame (kWorld = kBase, as J^T h_e expects) or tool frame
  /// (kTool = kLocal).
  WrenchFrame wrench_frame = WrenchFrame::kWorld;
  /// Wrenches at named frames (FrameWrench), applied in the backward recursion to the links that
  /// carry the frames; together with tool_wrench. Empty by default.
  std::vector<FrameWrench> frame_wrenches;
};

/// Joint torques/forces tau (n) for the motion (q, qd, qdd), each of size n:
///   tau = B qdd + C qd + [F_v qd + f_s(qd)] + [g] + [J^T h_e] + [sum_f J_f^T h_f]
/// (bracketed terms per `options`). Throws std::invalid_argument if a vector's size is not
/// chain.dof() or the joints are not in topological order (detail::check_tree), and as
/// frame_pose() (kinematics.hpp) for a frame wrench's frame.
Eigen::VectorXd inverse_dynamics(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& qd,
                                 const Eigen::Ref<const Eigen::VectorXd>& qdd,
                                 const InverseDynamicsOptions& options = {});

/// Inertia matrix B(q), n x n (kg m^2, kg, or kg m in the mixed entries), column i computed by
/// Newton-Euler with g_0 = 0, qd = 0, qdd = e_i and no friction (direct dynamics by Newton-Euler,
/// Sec. 7.6). Symmetric to rounding; not symmetrised.
Eigen::MatrixXd mass_matrix(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q);

/// n(q, qd) = C(q, qd) qd + g(q) (n), by Newton-Euler with qdd = 0, no friction, no wrench
/// (the tau' of Sec. 7.6, without F_v qd + f_s).
Eigen::VectorXd nonlinear_effects(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                                  const Eigen::Ref<const Eigen::VectorXd>& qd);

/// g(q) = (dU/dq)^T (n), by Newton-Euler with qd = qdd = 0.
Eigen::VectorXd gravity_torque(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q);

/// sum_f J_f^T(q) h_f (n): the joint torques/forces the frame wrenches demand, J_f the
/// frame_jacobian() of each wrench's frame in the wrench's axes (kLocalWorldAligned for kWorld,
/// kLocal for kLocal: J_local^T h_local = J_wa^T h_world). It is what the frame wrenches add to
/// inverse_dynamics(), computed from the Jacobians instead of inside the recursion; pass it as
/// forward_dynamics()'s tau_external (forward_dynamics.hpp) to invert inverse_dynamics() with the
/// same frame wrenches. Throws as frame_jacobian().
Eigen::VectorXd external_wrench_torques(const Chain& chain,
                                        const Eigen::Ref<const Eigen::VectorXd>& q,
                                        const std::vector<FrameWrench>& frame_wrenches);

/// Joint friction (n): tau_f,i = F_v,i qd_i + (qd_i > 0 ? coulomb_positive_i
///                                            : qd_i < 0 ? coulomb_negative_i : 0),
/// or F_v,i qd_i + the smooth Coulomb torque where the joint has one (chain.hpp); plus F_o,i.
/// Joint side; N m (N) per joint. qd = 0 exactly gives no Coulomb term.
Eigen::VectorXd friction_torque(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& qd);

namespace detail {

/// What the forward recursion leaves for the backward one, for link i (all in frame i; "i-1" is
/// the parent link, link parent(i), or the base).
struct NewtonEulerLink {
  Eigen::Matrix3d rotation;        ///< R_i^{i-1}: frame i axes in frame i-1
  Eigen::Vector3d omega;           ///< omega_i^i, rad/s                          (7.107)
  Eigen::Vector3d omega_dot;       ///< omegadot_i^i, rad/s^2                     (7.108)
  Eigen::Vector3d acceleration;    ///< pdd_i^i - g_0^i: origin o_i, m/s^2       (7.109)
  Eigen::Vector3d r_parent;        ///< r_{i-1,i}^i: o_{i-1} -> o_i, m
  Eigen::Vector3d r_joint_origin;  ///< o_{i-1} -> joint-frame origin (on the axis), m
  Eigen::Vector3d axis;            ///< joint axis in frame i (R_i^{i-1T} z_{i-1}), unit
  double rotor_torque = 0.0;       ///< k_ri I_mi omegadot_mi^T z_mi              (7.111, 7.114)
};

/// Forward recursion (velocities and accelerations), base to tips, each link from its parent's.
/// `base_acceleration` is pdd_0 - g_0 in the base frame (m/s^2), the base being otherwise at rest
/// (omega_0 = omegadot_0 = 0). Resizes `links` to n; q, qd, qdd must have size n and the joints
/// be in topological order (neither checked).
void newton_euler_forward(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                          const Eigen::Ref<const Eigen::VectorXd>& qd,
                          const Eigen::Ref<const Eigen::VectorXd>& qdd,
                          const Eigen::Vector3d& base_acceleration,
                          std::vector<NewtonEulerLink>& links);

/// A wrench a link exerts on the environment: in its own frame, the moment about its origin.
struct LinkWrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< N
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  ///< N m, about o_i
};

/// Backward recursion (forces and moments), tips to base, writing tau (size n, no friction): each
/// link's force and moment are added into its parent's. `external` is empty (no wrench) or has n
/// entries, the wrench each link exerts on the environment: the terminal condition
/// [f_{n+1}; mu_{n+1}] of Sec. 7.5.2 for link n of a serial chain, given for every link.
void newton_euler_backward(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& qd,
                           const Eigen::Ref<const Eigen::VectorXd>& qdd,
                           const std::vector<NewtonEulerLink>& links,
                           const std::vector<LinkWrench>& external,
                           Eigen::Ref<Eigen::VectorXd> tau);

/// tau += friction_torque(chain, qd), in place (sizes not checked).
void add_friction(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& qd,
                  Eigen::Ref<Eigen::VectorXd> tau);

}  // namespace detail

}  // namespace dyngen
