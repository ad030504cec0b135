// The runtime's numeric recursive Newton-Euler algorithm with motor rotors (Eigen only, no GiNaC).
//
// It is the reference against which the generated closed-form models are checked, so it follows
// the recursive algorithm of Siciliano et al., *Robotics*, Sec. 7.5.2, eqs. (7.107)-(7.114) (all
// vectors in the current link frame), generalised from standard DH to any joint of the form
//   A_i(q_i) = pre_i * Motion(axis_i, q_i) * post_i            (see dyngen/chain.hpp)
// The joint model is
//   tau = B(q) qdd + C(q, qd) qd + F_v qd + f_s(qd) + g(q) + J^T(q) h_e
// (the joint space dynamic model, Sec. 7.1.3), where tau_i is N m for a revolute joint
// and N for a prismatic one, and q, qd, qdd are in rad, rad/s, rad/s^2 or m, m/s, m/s^2.
//
// Bodies (Sec. 7.2.2, link i together with rotor i+1): the rotor of the motor of joint i+1 is
// mounted on link i; its mass and its full inertia tensor I_t (1 - z z^T) + I_m z z^T are lumped
// into link i's body (Steiner), and its spin k_r qd_{i+1} relative to link i contributes the
// gyroscopic terms of (7.111), (7.113) and (7.114). This is exact because the rotor is symmetric
// about its spin axis, so its tensor, seen from link i, does not change as it spins. The rotor of
// joint 1 sits on the base and contributes only its spin term to tau_1.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "dyngen/chain.hpp"

namespace dyngen {

/// Frame in which InverseDynamicsOptions::tool_wrench is expressed.
enum class WrenchFrame {
  kBase,  ///< base-frame components
  kTool,  ///< tool-frame components (the frame Chain::tool fixes in link n)
};

struct InverseDynamicsOptions {
  /// Add g(q): the base accelerates at -Chain::gravity (Sec. 7.5.2, initial condition pdd_0 - g_0).
  bool include_gravity = true;
  /// Add F_v qd + f_s(qd), see friction_torque().
  bool include_friction = true;
  /// h_e = [f; mu]: force (N, rows 0-2) and moment (N m, rows 3-5, about the tool-frame origin)
  /// exerted *by the tool on the environment*; it adds J^T(q) h_e to tau, J the geometric
  /// Jacobian of the tool frame (kinematics.hpp). Zero by default.
  Eigen::Matrix<double, 6, 1> tool_wrench = Eigen::Matrix<double, 6, 1>::Zero();
  /// Components of tool_wrench: base frame (as J^T h_e expects) or tool frame.
  WrenchFrame wrench_frame = WrenchFrame::kBase;
};

/// Joint torques/forces tau (n) for the motion (q, qd, qdd), each of size n:
///   tau = B qdd + C qd + [F_v qd + f_s(qd)] + [g] + [J^T h_e]   (bracketed terms per `options`).
/// Throws std::invalid_argument if a vector's size is not chain.dof().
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

/// Joint friction (n): tau_f,i = F_v,i qd_i + (qd_i > 0 ? coulomb_positive_i
///                                            : qd_i < 0 ? coulomb_negative_i : 0).
/// Joint side; N m (N) per joint. qd = 0 exactly gives no Coulomb term.
Eigen::VectorXd friction_torque(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& qd);

namespace detail {

/// What the forward recursion leaves for the backward one, for link i (all in frame i).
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

/// Forward recursion (velocities and accelerations), base to tip. `base_acceleration` is
/// pdd_0 - g_0 in the base frame (m/s^2), the base being otherwise at rest (omega_0 = omegadot_0
/// = 0). Resizes `links` to n; q, qd, qdd must have size n (not checked).
void newton_euler_forward(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                          const Eigen::Ref<const Eigen::VectorXd>& qd,
                          const Eigen::Ref<const Eigen::VectorXd>& qdd,
                          const Eigen::Vector3d& base_acceleration,
                          std::vector<NewtonEulerLink>& links);

/// Backward recursion (forces and moments), tip to base, writing tau (size n, no friction).
/// The terminal condition [f_{n+1}; mu_{n+1}] is the wrench link n exerts on the environment, in
/// frame n, with the moment about o_n (Sec. 7.5.2, terminal conditions).
void newton_euler_backward(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& qd,
                           const Eigen::Ref<const Eigen::VectorXd>& qdd,
                           const std::vector<NewtonEulerLink>& links,
                           const Eigen::Vector3d& terminal_force,
                           const Eigen::Vector3d& terminal_moment, Eigen::Ref<Eigen::VectorXd> tau);

/// tau += friction_torque(chain, qd), in place (sizes not checked).
void add_friction(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& qd,
                  Eigen::Ref<Eigen::VectorXd> tau);

}  // namespace detail

}  // namespace dyngen
