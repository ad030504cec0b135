// Closed-loop inverse kinematics (CLIK) over a Model, and a position-level solver built on it.
// Eigen only.
//
// Siciliano et al., *Robotics*, Sec. 3.5 (inverse differential kinematics) and Sec. 3.7 (inverse
// kinematics algorithms): open-loop integration of qdot = J^-1 v drifts, so the operational-space
// error e = x_d - x is fed back:
//   Jacobian (pseudo-)inverse (Newton-Raphson):  qdot = J_A^+ (xdot_d + K e) [+ (I - J_A^+ J_A)
//   qdot_a]
//       => edot + K e = 0 (exponential convergence, linearised error dynamics)
//   Jacobian transpose (gradient method):        qdot = J_A^T K e
//       => Vdot = -e^T K J_A J_A^T K e <= 0 for V = 1/2 e^T K e and xdot_d = 0; with
//          xdot_d != 0 the error stays bounded and shrinks as K grows (Sec. 3.7.2)
// integrated with Euler's rule q(t_{k+1}) = q(t_k) + qdot(t_k) dt (Sec. 3.5).
// "J_A, xdot_d, e" are those of the chosen orientation error
// (orientation.hpp: E J, xdot_e, e): ZYZ Euler angles (analytical Jacobian), angle-axis (L) or
// unit quaternion. Near singularities the pseudo-inverse is replaced by the damped least-squares
// inverse with variable damping (redundancy.hpp; Sec. 3.5.2).
//
// The position-level solver (solve_inverse_kinematics) is the same scheme with dt K = 1 for the
// pseudo-inverse, i.e. Newton-Raphson on the pose error, iterated to |e| < tolerance.
//
// Both are compiled once in the runtime library (runtime/src/inverse_kinematics.cpp) on the
// model's KinematicsView (model.hpp): the templates below only build the view and copy the
// results into the model's types. No heap for a generated model (at most kMaxJoints joints).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "dyngen/linear_algebra.hpp"
#include "dyngen/model.hpp"
#include "dyngen/orientation.hpp"
#include "dyngen/redundancy.hpp"

namespace dyngen {

enum class ClikMethod {
  kPseudoInverse,  ///< qdot = J_A^+ (xdot_d + K e) (damped near singularities)
  kTranspose       ///< qdot = J_A^T K e (no inversion, no feed-forward)
};

/// Options of the closed-loop (velocity-level) algorithm.
struct ClikOptions {
  ClikMethod method = ClikMethod::kPseudoInverse;
  OrientationError orientation = OrientationError::kQuaternion;
  double position_gain = 100.0;     ///< K_P (1/s), rows 0-2 of K
  double orientation_gain = 100.0;  ///< K_O (1/s), rows 3-5 of K
  RowMask rows = kAllRows;          ///< rows of e (and of E J) that make up the task
  bool damped = true;               ///< variable-damping DLS instead of J^+ (pseudo-inverse only)
  DampingOptions damping;
  /// k_a of a null-space joint-limit avoidance qdot_a = k_a (dw/dq)^T, w = joint_limit_objective
  /// (pseudo-inverse only; effective only where the task leaves joint space free, n > m).
  double joint_limit_gain = 0.0;
};

/// What clik_velocity saw.
struct ClikStatus {
  Vector6 error = Vector6::Zero();  ///< the full [e_P; e_O] of the chosen orientation error
  double task_error = 0.0;          ///< |e| over the task rows
  double damping = 0.0;             ///< k^2 used (0: undamped)
};

/// The joint velocity and status of clik_velocity for a KinematicsView.
struct ClikSolution {
  linalg::Vector qd;  ///< n
  ClikStatus status;
};

/// clik_velocity on a KinematicsView (compiled in the runtime library).
ClikSolution clik_velocity(const KinematicsView& model, const linalg::VectorRef& q,
                           const Eigen::Isometry3d& desired, const Vector6& desired_twist,
                           const ClikOptions& options);

/// The CLIK joint velocity at q for the desired tool pose and twist [pdot_d; omega_d] (base
/// frame): J_A^+ (xdot_d + K e) [+ null-space joint-limit term] or J_A^T K e.
template <class Model>
JointVector<Model> clik_velocity(const Model& model, const JointVector<Model>& q,
                                 const Eigen::Isometry3d& desired, const Vector6& desired_twist,
                                 const ClikOptions& options = {}, ClikStatus* status = nullptr) {
  const ClikSolution solution =
      clik_velocity(kinematics_view(model), q, desired, desired_twist, options);
  if (status != nullptr) *status = solution.status;
  return solution.qd;
}

/// One Euler step q + dt * clik_velocity(...) (Sec. 3.5: q(t_{k+1}) = q(t_k) + qdot(t_k) dt). The
/// discrete loop is stable for dt K < 2 (pseudo-inverse: e_{k+1} = (1 - dt K) e_k).
template <class Model>
JointVector<Model> clik_step(const Model& model, const JointVector<Model>& q,
                             const Eigen::Isometry3d& desired, const Vector6& desired_twist,
                             double dt, const ClikOptions& options = {},
                             ClikStatus* status = nullptr) {
  return q + dt * clik_velocity(model, q, desired, desired_twist, options, status);
}

// ---- Position-level solver --------------------------------------------------------------------

struct IkOptions {
  ClikMethod method = ClikMethod::kPseudoInverse;
  OrientationError orientation = OrientationError::kQuaternion;
  RowMask rows = kAllRows;  ///< rows of e (and of E J) that make up the task
  /// dt K per iteration: 1 makes the pseudo-inverse iteration Newton-Raphson (quadratic
  /// convergence: every variant's E J is the exact Jacobian of its e); the transpose method
  /// needs gain < 2 / sigma_max(E J)^2 and converges linearly.
  double gain = 1.0;
  /// Stop when |[p_d - p; theta r]| over the task rows is below this (m and rad): a measure
  /// independent of the orientation error used to iterate (theta r: rotation vector of
  /// R_d R^T), so that 1e-10 means 1e-10 m and 1e-10 rad for every variant.
  double tolerance = 1e-10;
  int max_iterations = 1000;  ///< in total, over all restarts
  /// Largest joint change per iteration (rad or m, infinity norm): far from the target a full
  /// Newton step is a linearisation extrapolated too far.
  double max_step = 0.5;
  bool damped = true;  ///< variable-damping DLS near singularities (see DampingOptions)
  DampingOptions damping;
  /// Keep q within [position_lower, position_upper]: after each step q is clamped, and a joint
  /// at a limit whose step points outwards is frozen (its column of E J zeroed) and the step
  /// recomputed, so the other joints take over the motion instead of pushing against the limit.
  bool respect_limits = true;
  /// k_a of the null-space joint-limit avoidance (pseudo-inverse, redundant task only; each
  /// iteration's dt is 1, so k_a is per iteration). 0: off.
  double joint_limit_gain = 0.0;
  /// A start is abandoned when |e| has not halved within this many iterations: a local minimum
  /// of the error on the joint-limit boundary (the branch reached from q0 has its solution
  /// outside the limits) or a stall at a singularity.
  int stall_iterations = 20;
  /// Further starts after a stall, drawn uniformly in the limits ([-pi, pi] for unlimited
  /// joints) by a generator seeded with restart_seed (deterministic). 0: q0 only.
  int max_restarts = 20;
  unsigned restart_seed = 1;
};

/// What solve_inverse_kinematics reports besides the configuration.
struct IkSummary {
  bool converged = false;
  int iterations = 0;              ///< steps taken, all starts together
  int restarts = 0;                ///< starts after q0 that were used
  double error = 0.0;              ///< final |[p_d - p; theta r]| over the task rows
  double position_error = 0.0;     ///< |p_d - p| (m)
  double orientation_error = 0.0;  ///< rotation angle between R and R_d (rad)
};

/// The result of solve_inverse_kinematics: the summary and the configuration.
template <class Model>
struct IkResult : IkSummary {
  JointVector<Model> q;  ///< the best configuration found (the solution if converged)
};

/// solve_inverse_kinematics on a KinematicsView (compiled in the runtime library): q holds q0
/// on entry and the best configuration found on return.
IkSummary solve_inverse_kinematics(const KinematicsView& model, const Eigen::Isometry3d& target,
                                   linalg::Vector& q, const IkOptions& options);

/// q with tool pose `target` (over the task rows) by the CLIK iteration (Sec. 3.7, with
/// dt K = gain) from q0, clamped into the limits first when
/// respect_limits is set: stops when the error is below `tolerance` (converged) or after
/// max_iterations steps. A start that stalls is replaced by a random one (max_restarts); the
/// result is the best configuration seen.
template <class Model>
IkResult<Model> solve_inverse_kinematics(const Model& model, const Eigen::Isometry3d& target,
                                         const JointVector<Model>& q0,
                                         const IkOptions& options = {}) {
  linalg::Vector q = linalg::bounded_vector(q0);
  const IkSummary summary = solve_inverse_kinematics(kinematics_view(model), target, q, options);
  IkResult<Model> result;
  static_cast<IkSummary&>(result) = summary;
  result.q = q;
  return result;
}

}  // namespace dyngen
