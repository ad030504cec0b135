// Closed-loop inverse kinematics (Siciliano et al., *Robotics*, Sec. 3.5 and 3.7) on a
// KinematicsView: the bodies of clik_velocity and solve_inverse_kinematics
// (dyngen/inverse_kinematics.hpp), compiled once for every Model. Every matrix is a bounded
// linalg::Matrix or a fixed-size one: nothing here touches the heap.
#include "dyngen/inverse_kinematics.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <random>

namespace dyngen {

namespace {

/// The 6 x n geometric Jacobian, bounded.
using FullJacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxJoints>;

Eigen::Isometry3d tool_pose(const KinematicsView& model, const linalg::Vector& q) {
  Eigen::Matrix<double, 4, 4, Eigen::RowMajor> pose;
  model.forward_kinematics(model.model, q.data(), pose.data());
  Eigen::Isometry3d T;
  T.matrix() = pose;
  return T;
}

FullJacobian jacobian(const KinematicsView& model, const linalg::Vector& q) {
  std::array<double, 6 * kMaxJoints> buffer;  // row-major, as the models fill it
  model.jacobian(model.model, q.data(), buffer.data());
  return Eigen::Map<const Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::RowMajor>>(buffer.data(),
                                                                                     6, model.dof);
}

/// q in [position_lower, position_upper], joint by joint.
void clamp_into_limits(const KinematicsView& model, linalg::Vector& q) {
  for (int i = 0; i < model.dof; ++i)
    q(i) = std::min(std::max(q(i), model.position_lower(model.model, i)),
                    model.position_upper(model.model, i));
}

/// The task-row matrices of one CLIK evaluation: J_t = rows of E J, the feed-forward xdot_e and
/// K e over the same rows.
struct TaskTerms {
  linalg::Matrix Jt;
  SelectedRowsVector ff, Ke;
};

/// How the joint velocity is computed from the task terms.
struct SolveSettings {
  ClikMethod method = ClikMethod::kPseudoInverse;
  bool damped = true;
  DampingOptions damping;
  double joint_limit_gain = 0.0;
  /// Upper bound on k^2 (the position-level solver caps it by |e|^2).
  double k2_cap = HUGE_VAL;
};

/// qdot = J_t^T K e (transpose method) or J* (xdot_e + K e) [+ (I - J* J_t) k_a (dw/dq)^T], J*
/// the damped least-squares inverse with the variable damping (Sec. 3.5.2; J^+ when undamped).
/// `k2_out` receives k^2 (0 for the transpose method).
linalg::Vector clik_solve(const KinematicsView& model, const linalg::Vector& q,
                          const TaskTerms& task, const SolveSettings& settings, double& k2_out) {
  k2_out = 0.0;
  if (settings.method == ClikMethod::kTranspose) return task.Jt.transpose() * task.Ke;
  const double k2 =
      settings.damped
          ? std::min(damping_factor(linalg::smallest_singular_value(task.Jt), settings.damping),
                     settings.k2_cap)
          : 0.0;
  k2_out = k2;
  const linalg::Matrix J_inv = linalg::damped_least_squares_inverse(task.Jt, k2);
  linalg::Vector qd = J_inv * (task.ff + task.Ke);
  if (settings.joint_limit_gain != 0.0)
    qd += linalg::null_space_projector(task.Jt, J_inv) *
          (settings.joint_limit_gain * joint_limit_gradient(model, q));
  return qd;
}

Vector6 gain_times(const Vector6& e, double kp, double ko) {
  Vector6 Ke;
  Ke << kp * e.head<3>(), ko * e.tail<3>();
  return Ke;
}

/// The variant-free error over the task rows (see IkOptions::tolerance).
double ik_error(const Eigen::Isometry3d& pose, const Eigen::Isometry3d& target, RowMask rows) {
  Vector6 e;
  e << target.translation() - pose.translation(),
      rotation_vector_error(pose.linear(), target.linear());
  return select_rows(e, rows).norm();
}

/// One start of the position-level solver and what it reached.
struct Start : IkSummary {
  linalg::Vector q;
};

/// One start of solve_inverse_kinematics: iterates from start.q (already in the limits) for at
/// most `budget` steps, until converged or stalled.
void ik_attempt(const KinematicsView& model, const Eigen::Isometry3d& target,
                const IkOptions& options, int budget, Start& start) {
  const int n = model.dof;
  const Vector6 zero_twist = Vector6::Zero();
  linalg::Vector& q = start.q;
  SolveSettings settings;
  settings.method = options.method;
  settings.damped = options.damped;
  settings.damping = options.damping;
  settings.joint_limit_gain = options.joint_limit_gain;
  double window_start_error = HUGE_VAL;
  for (int it = 0;; ++it) {
    const Eigen::Isometry3d pose = tool_pose(model, q);
    start.error = ik_error(pose, target, options.rows);
    start.position_error = (target.translation() - pose.translation()).norm();
    start.orientation_error = rotation_angle_between(pose.linear(), target.linear());
    start.iterations = it;
    if (start.error < options.tolerance) {
      start.converged = true;
      return;
    }
    if (it >= budget || !std::isfinite(start.error)) return;
    if (it % options.stall_iterations == 0) {
      if (!(start.error < 0.5 * window_start_error)) {
        if (it > 0) return;  // stalled
      }
      window_start_error = start.error;
    }

    // The angle-axis error r sin(theta) is a local one: it vanishes again at theta = pi and L is
    // singular from theta = pi/2 on (Sec. 3.7.3), so that Newton's iteration
    // from a large rotation heads for theta = pi. Beyond pi/2 the quaternion error, valid up to
    // pi, takes over until the angle-axis error is meaningful.
    OrientationError variant = options.orientation;
    if (variant == OrientationError::kAngleAxis && start.orientation_error > 0.5 * kPi)
      variant = OrientationError::kQuaternion;
    const ErrorKinematics ek = error_kinematics(pose, target, zero_twist, variant);
    const SelectedRowsVector e = select_rows(ek.error, options.rows);
    TaskTerms task;
    task.Jt = select_rows(ek.jacobian_map * jacobian(model, q), options.rows);
    task.Ke = options.gain * e;
    task.ff = SelectedRowsVector::Zero(e.size());
    // Damping capped by |e|^2 (residual-scaled, as in Sugihara's Levenberg-Marquardt IK,
    // IEEE T-RO 27(5), 2011): far from the target the variable damping keeps the steps
    // bounded near singularities; close to it the steps are small anyway and the cap restores
    // Newton's convergence even when the solution itself is near-singular.
    settings.k2_cap = e.squaredNorm();
    // Active set of frozen joints (at a limit, pushed outwards): at most n passes. A fixed-size
    // array: the header promises no heap.
    linalg::Vector dq = linalg::Vector::Zero(n);
    std::array<bool, kMaxJoints> frozen{};
    double k2 = 0.0;
    for (int pass = 0; pass <= n; ++pass) {
      dq = clik_solve(model, q, task, settings, k2);
      bool changed = false;
      for (int i = 0; i < n; ++i) {
        if (frozen[static_cast<size_t>(i)]) {
          dq(i) = 0.0;
          continue;
        }
        if (!options.respect_limits) continue;
        const bool out_low = q(i) <= model.position_lower(model.model, i) && dq(i) < 0.0;
        const bool out_high = q(i) >= model.position_upper(model.model, i) && dq(i) > 0.0;
        if (out_low || out_high) {
          frozen[static_cast<size_t>(i)] = true;
          task.Jt.col(i).setZero();
          changed = true;
        }
      }
      if (!changed) break;
    }
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > options.max_step) dq *= options.max_step / largest;
    q += dq;
    if (options.respect_limits) clamp_into_limits(model, q);
  }
}

}  // namespace

ClikSolution clik_velocity(const KinematicsView& model, const linalg::VectorRef& q_in,
                           const Eigen::Isometry3d& desired, const Vector6& desired_twist,
                           const ClikOptions& options) {
  linalg::check_bounds(model.dof, 1, "the joint vector");
  const linalg::Vector q = q_in;
  const ErrorKinematics ek =
      error_kinematics(tool_pose(model, q), desired, desired_twist, options.orientation);
  TaskTerms task;
  task.Jt = select_rows(ek.jacobian_map * jacobian(model, q), options.rows);
  task.Ke = select_rows(gain_times(ek.error, options.position_gain, options.orientation_gain),
                        options.rows);
  task.ff = select_rows(ek.feedforward, options.rows);
  SolveSettings settings;
  settings.method = options.method;
  settings.damped = options.damped;
  settings.damping = options.damping;
  settings.joint_limit_gain = options.joint_limit_gain;
  ClikSolution solution;
  solution.qd = clik_solve(model, q, task, settings, solution.status.damping);
  solution.status.error = ek.error;
  solution.status.task_error = select_rows(ek.error, options.rows).norm();
  return solution;
}

IkSummary solve_inverse_kinematics(const KinematicsView& model, const Eigen::Isometry3d& target,
                                   linalg::Vector& q, const IkOptions& options) {
  const int n = model.dof;
  linalg::check_bounds(n, 1, "the joint vector");
  std::mt19937 rng(options.restart_seed);
  Start best;
  best.error = HUGE_VAL;
  linalg::Vector start = q;
  int used = 0;
  for (int attempt = 0; attempt <= options.max_restarts; ++attempt) {
    Start r;
    r.q = start;
    if (options.respect_limits) clamp_into_limits(model, r.q);
    ik_attempt(model, target, options, options.max_iterations - used, r);
    used += r.iterations;
    if (attempt == 0 || r.error < best.error || !std::isfinite(best.error)) best = r;
    best.iterations = used;
    best.restarts = attempt;
    if (r.converged || used >= options.max_iterations) break;
    for (int i = 0; i < n; ++i) {
      double lo = model.position_lower(model.model, i), hi = model.position_upper(model.model, i);
      if (!std::isfinite(lo) || !std::isfinite(hi)) lo = -kPi, hi = kPi;
      start(i) = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
  }
  q = best.q;
  return best;
}

}  // namespace dyngen
