// Closed-loop inverse kinematics (CLIK) over a Model, and a position-level solver built on it.
// Header-only, Eigen only.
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
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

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

namespace detail {

/// qdot for the task-row matrices: J_t (E J, rows), ff (xdot_e, rows), Ke (K e, rows).
template <class Model, class JDerived>
JointVector<Model> clik_solve(const Model& model, const JointVector<Model>& q,
                              const Eigen::MatrixBase<JDerived>& Jt, const RowsVector& ff,
                              const RowsVector& Ke, ClikMethod method, bool damped,
                              const DampingOptions& damping, double joint_limit_gain,
                              double* k2_out, double k2_cap = HUGE_VAL) {
  if (k2_out != nullptr) *k2_out = 0.0;
  if (method == ClikMethod::kTranspose) return Jt.transpose() * Ke;
  const double k2 =
      damped ? std::min(damping_factor(smallest_singular_value(Jt), damping), k2_cap) : 0.0;
  if (k2_out != nullptr) *k2_out = k2;
  const auto J_inv = damped_least_squares_inverse(Jt, k2);
  JointVector<Model> qd = J_inv * (ff + Ke);
  if (joint_limit_gain != 0.0)
    qd += null_space_projector(Jt, J_inv) * (joint_limit_gain * joint_limit_gradient(model, q));
  return qd;
}

inline Vector6 gain_times(const Vector6& e, double kp, double ko) {
  Vector6 Ke;
  Ke << kp * e.head<3>(), ko * e.tail<3>();
  return Ke;
}

}  // namespace detail

/// The CLIK joint velocity at q for the desired tool pose and twist [pdot_d; omega_d] (base
/// frame): J_A^+ (xdot_d + K e) [+ null-space joint-limit term] or J_A^T K e.
template <class Model>
JointVector<Model> clik_velocity(const Model& model, const JointVector<Model>& q,
                                 const Eigen::Isometry3d& desired, const Vector6& desired_twist,
                                 const ClikOptions& options = {}, ClikStatus* status = nullptr) {
  const ErrorKinematics ek =
      error_kinematics(tool_pose(model, q), desired, desired_twist, options.orientation);
  const Jacobian<Model> Je = ek.jacobian_map * jacobian(model, q);
  const detail::RowsOf<Jacobian<Model>> Jt = select_rows(Je, options.rows);
  const detail::RowsVector Ke = select_rows(
      detail::gain_times(ek.error, options.position_gain, options.orientation_gain), options.rows);
  const detail::RowsVector ff = select_rows(ek.feedforward, options.rows);
  double k2 = 0.0;
  const JointVector<Model> qd =
      detail::clik_solve(model, q, Jt, ff, Ke, options.method, options.damped, options.damping,
                         options.joint_limit_gain, &k2);
  if (status != nullptr) {
    status->error = ek.error;
    status->task_error = select_rows(ek.error, options.rows).norm();
    status->damping = k2;
  }
  return qd;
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

template <class Model>
struct IkResult {
  JointVector<Model> q;  ///< the best configuration found (the solution if converged)
  bool converged = false;
  int iterations = 0;              ///< steps taken, all starts together
  int restarts = 0;                ///< starts after q0 that were used
  double error = 0.0;              ///< final |[p_d - p; theta r]| over the task rows
  double position_error = 0.0;     ///< |p_d - p| (m)
  double orientation_error = 0.0;  ///< rotation angle between R and R_d (rad)
};

namespace detail {

/// The variant-free error over the task rows (see IkOptions::tolerance).
inline double ik_error(const Eigen::Isometry3d& pose, const Eigen::Isometry3d& target,
                       RowMask rows) {
  Vector6 e;
  e << target.translation() - pose.translation(),
      rotation_vector_error(pose.linear(), target.linear());
  return select_rows(e, rows).norm();
}

/// One start of solve_inverse_kinematics: iterates from result.q (already in the limits) for at
/// most `budget` steps, until converged or stalled.
template <class Model>
void ik_attempt(const Model& model, const Eigen::Isometry3d& target, const IkOptions& options,
                int budget, IkResult<Model>& result) {
  const int n = model.dof();
  const Vector6 zero_twist = Vector6::Zero();
  JointVector<Model>& q = result.q;
  double window_start_error = HUGE_VAL;
  for (int it = 0;; ++it) {
    const Eigen::Isometry3d pose = tool_pose(model, q);
    result.error = ik_error(pose, target, options.rows);
    result.position_error = (target.translation() - pose.translation()).norm();
    result.orientation_error = rotation_angle_between(pose.linear(), target.linear());
    result.iterations = it;
    if (result.error < options.tolerance) {
      result.converged = true;
      return;
    }
    if (it >= budget || !std::isfinite(result.error)) return;
    if (it % options.stall_iterations == 0) {
      if (!(result.error < 0.5 * window_start_error)) {
        if (it > 0) return;  // stalled
      }
      window_start_error = result.error;
    }

    // The angle-axis error r sin(theta) is a local one: it vanishes again at theta = pi and L is
    // singular from theta = pi/2 on (Sec. 3.7.3), so that Newton's iteration
    // from a large rotation heads for theta = pi. Beyond pi/2 the quaternion error, valid up to
    // pi, takes over until the angle-axis error is meaningful.
    OrientationError variant = options.orientation;
    if (variant == OrientationError::kAngleAxis && result.orientation_error > 0.5 * M_PI)
      variant = OrientationError::kQuaternion;
    const ErrorKinematics ek = error_kinematics(pose, target, zero_twist, variant);
    const detail::RowsVector e = select_rows(ek.error, options.rows);
    detail::RowsOf<Jacobian<Model>> Jt =
        select_rows(ek.jacobian_map * jacobian(model, q), options.rows);
    const detail::RowsVector Ke = options.gain * e;
    const detail::RowsVector ff = detail::RowsVector::Zero(e.size());
    // Active set of frozen joints (at a limit, pushed outwards): at most n passes.
    JointVector<Model> dq = zero_joint_vector(model);
    std::vector<bool> frozen(static_cast<size_t>(n), false);
    for (int pass = 0; pass <= n; ++pass) {
      // Damping capped by |e|^2 (residual-scaled, as in Sugihara's Levenberg-Marquardt IK,
      // IEEE T-RO 27(5), 2011): far from the target the variable damping keeps the steps
      // bounded near singularities; close to it the steps are small anyway and the cap restores
      // Newton's convergence even when the solution itself is near-singular.
      dq = clik_solve(model, q, Jt, ff, Ke, options.method, options.damped, options.damping,
                      options.joint_limit_gain, nullptr, e.squaredNorm());
      bool changed = false;
      for (int i = 0; i < n; ++i) {
        if (frozen[static_cast<size_t>(i)]) {
          dq(i) = 0.0;
          continue;
        }
        if (!options.respect_limits) continue;
        const bool out_low = q(i) <= model.position_lower(i) && dq(i) < 0.0;
        const bool out_high = q(i) >= model.position_upper(i) && dq(i) > 0.0;
        if (out_low || out_high) {
          frozen[static_cast<size_t>(i)] = true;
          Jt.col(i).setZero();
          changed = true;
        }
      }
      if (!changed) break;
    }
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > options.max_step) dq *= options.max_step / largest;
    q += dq;
    if (options.respect_limits) {
      for (int i = 0; i < n; ++i)
        q(i) = std::min(std::max(q(i), model.position_lower(i)), model.position_upper(i));
    }
  }
}

}  // namespace detail

/// q with tool pose `target` (over the task rows) by the CLIK iteration (Sec. 3.7, with
/// dt K = gain) from q0, clamped into the limits first when
/// respect_limits is set: stops when the error is below `tolerance` (converged) or after
/// max_iterations steps. A start that stalls is replaced by a random one (max_restarts); the
/// result is the best configuration seen.
template <class Model>
IkResult<Model> solve_inverse_kinematics(const Model& model, const Eigen::Isometry3d& target,
                                         const JointVector<Model>& q0,
                                         const IkOptions& options = {}) {
  const int n = model.dof();
  std::mt19937 rng(options.restart_seed);
  IkResult<Model> best;
  best.error = HUGE_VAL;
  JointVector<Model> start = q0;
  int used = 0;
  for (int attempt = 0; attempt <= options.max_restarts; ++attempt) {
    IkResult<Model> r;
    r.q = start;
    if (options.respect_limits) {
      for (int i = 0; i < n; ++i)
        r.q(i) = std::min(std::max(r.q(i), model.position_lower(i)), model.position_upper(i));
    }
    detail::ik_attempt(model, target, options, options.max_iterations - used, r);
    used += r.iterations;
    if (attempt == 0 || r.error < best.error || !std::isfinite(best.error)) best = r;
    best.iterations = used;
    best.restarts = attempt;
    if (r.converged || used >= options.max_iterations) break;
    for (int i = 0; i < n; ++i) {
      double lo = model.position_lower(i), hi = model.position_upper(i);
      if (!std::isfinite(lo) || !std::isfinite(hi)) lo = -M_PI, hi = M_PI;
      start(i) = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
  }
  return best;
}

}  // namespace dyngen
