// Orientation errors (dyngen/orientation.hpp) and closed-loop inverse kinematics
// (dyngen/inverse_kinematics.hpp) on the generated PUMA 560 and Panda. Siciliano et al.,
// *Robotics*: inverse kinematics algorithms (Sec. 3.7) and the orientation error (Sec. 3.7.3).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "dyngen/inverse_kinematics.hpp"
#include "dyngen/model.hpp"
#include "dyngen/orientation.hpp"
#include "generated/panda.hpp"
#include "generated/puma560.hpp"
#include "unit/runtime_test_chains.hpp"

namespace {

using dyngen::JointVector;
using dyngen::OrientationError;
using dyngen::Vector6;
using Panda = dyngen_models::panda::Model;
using Puma = dyngen_models::puma560::Model;
using dyngen::test::Random;

template <class Model>
JointVector<Model> random_configuration(const Model& model, Random& rng, double margin = 0.05) {
  JointVector<Model> q = dyngen::zero_joint_vector(model);
  for (int i = 0; i < model.dof(); ++i) {
    const double lo = model.position_lower(i), hi = model.position_upper(i);
    const double pad = margin * (hi - lo);
    q(i) = rng.uniform(lo + pad, hi - pad);
  }
  return q;
}

template <class Model>
bool within_limits(const Model& model, const JointVector<Model>& q) {
  for (int i = 0; i < model.dof(); ++i)
    if (q(i) < model.position_lower(i) || q(i) > model.position_upper(i)) return false;
  return true;
}

const char* name_of(OrientationError e) {
  switch (e) {
    case OrientationError::kEulerZyz:
      return "ZYZ";
    case OrientationError::kAngleAxis:
      return "angle-axis";
    case OrientationError::kQuaternion:
      return "quaternion";
  }
  return "?";
}

Eigen::Matrix3d exp_so3(const Eigen::Vector3d& w) {
  const double a = w.norm();
  if (a == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(a, w / a).toRotationMatrix();
}

Eigen::Vector3d vee(const Eigen::Matrix3d& S) { return {S(2, 1), S(0, 2), S(1, 0)}; }

// ---- Orientation errors -----------------------------------------------------------------------

// ZYZ: the Atan2 formulas of Sec. 2.4.1 invert R = Rz(phi) Ry(theta) Rz(psi) for theta in (0, pi);
// omega = T(phi) phidot (from S(omega) = Rdot R^T by central differences); J_A = T_A^-1 J is the
// derivative of [p; phi(q)] (checked on the PUMA by differences of forward kinematics).
TEST(Orientation, EulerZyzInverseRateMatrixAndAnalyticalJacobian) {
  Random rng(1);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d phi(rng.uniform(-3, 3), rng.uniform(0.05, M_PI - 0.05),
                              rng.uniform(-3, 3));
    const Eigen::Matrix3d R = dyngen::rotation_from_euler_zyz(phi);
    EXPECT_LT((dyngen::euler_zyz_from_rotation(R) - phi).norm(), 1e-12);
    const Eigen::Vector3d rate = rng.vector(1.0), h = 1e-6 * rate;
    const Eigen::Matrix3d Rdot =
        (dyngen::rotation_from_euler_zyz(phi + h) - dyngen::rotation_from_euler_zyz(phi - h)) /
        2e-6;
    const Eigen::Vector3d omega = vee(Rdot * R.transpose());
    EXPECT_LT((omega - dyngen::euler_zyz_rate_matrix(phi) * rate).norm(), 1e-8);
  }
  // theta = 0: R = Rz(phi + psi), all of it reported in phi.
  const Eigen::Vector3d deg = dyngen::euler_zyz_from_rotation(
      dyngen::rotation_from_euler_zyz(Eigen::Vector3d(0.4, 0.0, 0.3)));
  EXPECT_NEAR(deg(0), 0.7, 1e-12);
  EXPECT_NEAR(deg(2), 0.0, 0.0);

  const Puma puma;
  for (int trial = 0; trial < 10; ++trial) {
    const JointVector<Puma> q = random_configuration(puma, rng);
    const JointVector<Puma> qd = rng.vector(6, 1.0);
    const Eigen::Matrix3d R = dyngen::tool_pose(puma, q).linear();
    const Eigen::Vector3d phi = dyngen::euler_zyz_from_rotation(R);
    if (std::sin(phi(1)) < 0.1) continue;  // near the representation singularity
    const auto JA = dyngen::analytical_jacobian_zyz(dyngen::jacobian(puma, q), phi);
    const double h = 1e-6;
    const Eigen::Vector3d phi_p = dyngen::euler_zyz_from_rotation(
        dyngen::tool_pose(puma, JointVector<Puma>(q + h * qd)).linear());
    const Eigen::Vector3d phi_m = dyngen::euler_zyz_from_rotation(
        dyngen::tool_pose(puma, JointVector<Puma>(q - h * qd)).linear());
    EXPECT_LT(((phi_p - phi_m) / (2 * h) - (JA * qd).tail<3>()).norm(), 1e-7);
  }
}

// Angle-axis: with R_d = R(theta, r) R the book's e_O = 1/2 (n x n_d + s x s_d + a x a_d) is
// r sin(theta); edot_O = L^T omega_d - L omega with the book's L (central differences).
// Quaternion: e_O = r sin(theta / 2), the same for Q and -Q; both vanish at R = R_d.
TEST(Orientation, AngleAxisAndQuaternionErrors) {
  Random rng(2);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Matrix3d R = rng.rotation();
    const Eigen::Vector3d r = rng.unit_vector();
    const double theta = rng.uniform(0.01, M_PI - 0.01);
    const Eigen::Matrix3d Rd = Eigen::AngleAxisd(theta, r).toRotationMatrix() * R;
    EXPECT_LT((dyngen::angle_axis_error(R, Rd) - r * std::sin(theta)).norm(), 1e-12);
    EXPECT_LT((dyngen::quaternion_error(R, Rd) - r * std::sin(theta / 2)).norm(), 1e-12);
    EXPECT_LT(dyngen::angle_axis_error(R, R).norm(), 1e-15);
    EXPECT_LT(dyngen::quaternion_error(R, R).norm(), 1e-15);
    EXPECT_NEAR(dyngen::rotation_angle_between(R, Rd), theta, 1e-10);

    const Eigen::Vector3d w = rng.vector(1.0), wd = rng.vector(1.0);
    const double h = 1e-6;
    auto e_at = [&](double t) {
      return dyngen::angle_axis_error(exp_so3(w * t) * R, exp_so3(wd * t) * Rd);
    };
    const Eigen::Vector3d edot = (e_at(h) - e_at(-h)) / (2 * h);
    const Eigen::Matrix3d L = dyngen::angle_axis_error_matrix(R, Rd);
    EXPECT_LT((edot - (L.transpose() * wd - L * w)).norm(), 1e-8);
    // The quaternion error's exact dynamics edot_O = L_Q^T omega_d - L_Q omega.
    auto eq_at = [&](double t) {
      return dyngen::quaternion_error(exp_so3(w * t) * R, exp_so3(wd * t) * Rd);
    };
    const Eigen::Vector3d eqdot = (eq_at(h) - eq_at(-h)) / (2 * h);
    const Eigen::Matrix3d LQ = dyngen::quaternion_error_matrix(R, Rd);
    EXPECT_LT((eqdot - (LQ.transpose() * wd - LQ * w)).norm(), 1e-8);
  }
  EXPECT_LT(
      (dyngen::angle_axis_error_matrix(Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity()) -
       Eigen::Matrix3d::Identity())
          .norm(),
      1e-15);
}

// ---- Position-level solver --------------------------------------------------------------------

struct SolveStats {
  int solved = 0, attempts = 0, max_iterations = 0, total_iterations = 0, restarts = 0;
  double worst_position = 0, worst_orientation = 0;
};

template <class Model>
SolveStats solve_random(const Model& model, OrientationError orientation, unsigned seed, int trials,
                        const dyngen::IkOptions& base = {}) {
  Random rng(seed);
  SolveStats s;
  dyngen::IkOptions options = base;
  options.orientation = orientation;
  for (int trial = 0; trial < trials; ++trial) {
    const JointVector<Model> q_target = random_configuration(model, rng);
    const JointVector<Model> q0 = random_configuration(model, rng, 0.0);
    const Eigen::Isometry3d target = dyngen::tool_pose(model, q_target);
    const auto result = dyngen::solve_inverse_kinematics(model, target, q0, options);
    ++s.attempts;
    EXPECT_TRUE(within_limits(model, result.q)) << "trial " << trial;
    if (!result.converged) {
      ADD_FAILURE() << name_of(orientation) << " trial " << trial << ": no convergence, |e| "
                    << result.error << " after " << result.iterations << " iterations";
      continue;
    }
    ++s.solved;
    // Independent measures of the final error, not the variant's own e.
    const Eigen::Isometry3d pose = dyngen::tool_pose(model, result.q);
    const double dp = (pose.translation() - target.translation()).norm();
    const double dr = dyngen::rotation_angle_between(pose.linear(), target.linear());
    EXPECT_LT(dp, 1e-10);
    EXPECT_LT(dr, 1e-10);
    s.worst_position = std::max(s.worst_position, dp);
    s.worst_orientation = std::max(s.worst_orientation, dr);
    s.max_iterations = std::max(s.max_iterations, result.iterations);
    s.total_iterations += result.iterations;
    s.restarts += result.restarts;
  }
  return s;
}

void print(const char* robot, OrientationError o, const SolveStats& s) {
  std::printf(
      "[measured] %s %-10s: %d/%d converged, iterations mean %.1f max %d, restarts %d, worst "
      "|dp| %.1e m, angle %.1e rad\n",
      robot, name_of(o), s.solved, s.attempts,
      s.solved ? double(s.total_iterations) / s.solved : 0.0, s.max_iterations, s.restarts,
      s.worst_position, s.worst_orientation);
}

// 20 random starts per robot and orientation error, targets from forward kinematics of random q
// in the limits: converged to 1e-10 m and 1e-10 rad, within the joint limits.
TEST(InverseKinematics, ConvergesFromRandomStartsPuma) {
  const Puma puma;
  for (OrientationError o :
       {OrientationError::kQuaternion, OrientationError::kAngleAxis, OrientationError::kEulerZyz}) {
    const SolveStats s = solve_random(puma, o, 100, 20);
    print("PUMA ", o, s);
    EXPECT_EQ(s.solved, 20);
  }
}

TEST(InverseKinematics, ConvergesFromRandomStartsPanda) {
  const Panda panda;
  for (OrientationError o :
       {OrientationError::kQuaternion, OrientationError::kAngleAxis, OrientationError::kEulerZyz}) {
    const SolveStats s = solve_random(panda, o, 200, 20);
    print("Panda", o, s);
    EXPECT_EQ(s.solved, 20);
  }
}

// Null-space joint-limit avoidance on the redundant Panda: same convergence, and the solution
// sits further from the limits (higher joint_limit_objective) than without it.
TEST(InverseKinematics, PandaNullSpaceJointLimitAvoidance) {
  const Panda panda;
  Random rng(7);
  dyngen::IkOptions with;
  with.joint_limit_gain = 20.0;
  with.max_iterations = 400;
  double mean_with = 0, mean_without = 0;
  const int trials = 10;
  for (int trial = 0; trial < trials; ++trial) {
    const JointVector<Panda> q_target = random_configuration(panda, rng);
    const JointVector<Panda> q0 = random_configuration(panda, rng, 0.0);
    const Eigen::Isometry3d target = dyngen::tool_pose(panda, q_target);
    const auto a = dyngen::solve_inverse_kinematics(panda, target, q0, with);
    const auto b = dyngen::solve_inverse_kinematics(panda, target, q0);
    ASSERT_TRUE(a.converged) << trial;
    ASSERT_TRUE(b.converged) << trial;
    EXPECT_TRUE(within_limits(panda, a.q));
    mean_with += dyngen::joint_limit_objective(panda, a.q) / trials;
    mean_without += dyngen::joint_limit_objective(panda, b.q) / trials;
  }
  EXPECT_GT(mean_with, mean_without);
  std::printf(
      "[measured] Panda joint-limit measure at the solution: %.4f with null-space "
      "avoidance, %.4f without\n",
      mean_with, mean_without);
}

// A position-only task (3 rows) on the PUMA: redundant for the task, converges to 1e-10 m.
TEST(InverseKinematics, PositionOnlyTask) {
  const Puma puma;
  Random rng(9);
  dyngen::IkOptions options;
  options.rows = dyngen::kPositionRows;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Isometry3d target = dyngen::tool_pose(puma, random_configuration(puma, rng));
    const auto r = dyngen::solve_inverse_kinematics(puma, target,
                                                    random_configuration(puma, rng, 0.0), options);
    ASSERT_TRUE(r.converged) << trial;
    EXPECT_LT(r.position_error, 1e-10);
    EXPECT_TRUE(within_limits(puma, r.q));
  }
}

// Jacobian transpose (gradient method): V = 1/2 |e|^2 never increases (Sec. 3.7.2: Vdot =
// -e^T K J J^T K e <= 0 for a fixed target) and the error keeps shrinking, but only linearly,
// slowest along the directions of small singular values: after 20000 steps of dt K = 0.5 it is
// at least 100 times smaller (the Newton iteration above reaches 1e-10 in tens of steps).
TEST(InverseKinematics, JacobianTransposeConverges) {
  const Puma puma;
  Random rng(4);
  for (int trial = 0; trial < 5; ++trial) {
    const JointVector<Puma> q_target = random_configuration(puma, rng, 0.1);
    const JointVector<Puma> q0 = q_target + rng.vector(6, 0.3);
    const Eigen::Isometry3d target = dyngen::tool_pose(puma, q_target);
    dyngen::ClikOptions clik;
    clik.method = dyngen::ClikMethod::kTranspose;
    clik.position_gain = clik.orientation_gain = 1.0;
    JointVector<Puma> q = q0;
    double V_prev = HUGE_VAL, e0 = 0;
    dyngen::ClikStatus status;
    for (int steps = 0; steps <= 20000; ++steps) {
      const JointVector<Puma> next =
          dyngen::clik_step(puma, q, target, Vector6::Zero(), 0.5, clik, &status);
      if (steps == 0) e0 = status.task_error;
      const double V = 0.5 * status.task_error * status.task_error;
      ASSERT_LE(V, V_prev * (1 + 1e-12)) << "trial " << trial << " step " << steps;
      V_prev = V;
      q = next;
    }
    EXPECT_LT(status.task_error, 1e-2 * e0) << trial;
    std::printf("[measured] transpose method, PUMA trial %d: |e| %.2e -> %.2e in 20000 steps\n",
                trial, e0, status.task_error);
  }
}

// ---- Tracking (velocity-level CLIK) ----------------------------------------------------------

struct TrackingResult {
  double max_error = 0;  ///< max over t >= 0.5 s of |p_d - p| + angle(R, R_d)
  double max_qd = 0;     ///< max |qdot|_inf
  double final_error = 0;
};

// The Panda's tool origin on a circle (radius 0.1 m, 2 s period) at constant orientation,
// Euler-integrated CLIK with dt = 1 ms from the exact initial configuration.
TrackingResult track_circle(const dyngen::ClikOptions& options) {
  const Panda panda;
  JointVector<Panda> q;
  q << 0.0, -0.3, 0.0, -2.0, 0.0, 1.8, 0.8;
  const Eigen::Isometry3d start = dyngen::tool_pose(panda, q);
  const Eigen::Vector3d centre = start.translation() - Eigen::Vector3d(0.1, 0, 0);
  const double radius = 0.1, omega = M_PI, dt = 1e-3;
  TrackingResult out;
  for (int k = 0; k <= 2000; ++k) {
    const double t = k * dt;
    Eigen::Isometry3d desired = start;
    desired.translation() =
        centre + radius * Eigen::Vector3d(std::cos(omega * t), 0.0, std::sin(omega * t));
    Vector6 twist = Vector6::Zero();
    twist.head<3>() =
        radius * omega * Eigen::Vector3d(-std::sin(omega * t), 0, std::cos(omega * t));
    const Eigen::Isometry3d pose = dyngen::tool_pose(panda, q);
    const double err = (pose.translation() - desired.translation()).norm() +
                       dyngen::rotation_angle_between(pose.linear(), desired.linear());
    if (t >= 0.5) out.max_error = std::max(out.max_error, err);
    out.final_error = err;
    const JointVector<Panda> qd = dyngen::clik_velocity(panda, q, desired, twist, options);
    out.max_qd = std::max(out.max_qd, qd.cwiseAbs().maxCoeff());
    q += dt * qd;
  }
  return out;
}

// Pseudo-inverse CLIK with each orientation error: bounded error that decreases as K grows
// (discrete Euler loop: e ~ dt |xddot_d| / K per step balance).
TEST(Clik, CircleTrackingPseudoInverseErrorDecreasesWithGain) {
  for (OrientationError o :
       {OrientationError::kQuaternion, OrientationError::kAngleAxis, OrientationError::kEulerZyz}) {
    double previous = HUGE_VAL;
    for (double K : {10.0, 50.0, 250.0}) {
      dyngen::ClikOptions options;
      options.orientation = o;
      options.position_gain = options.orientation_gain = K;
      const TrackingResult r = track_circle(options);
      std::printf("[measured] circle, pseudo-inverse, %-10s K = %5.0f: max error %.2e\n",
                  name_of(o), K, r.max_error);
      EXPECT_LT(r.max_error, 1e-3);
      EXPECT_LT(r.max_error, 0.5 * previous);
      previous = r.max_error;
    }
  }
}

// Jacobian transpose: no feed-forward, so the error is larger, but bounded and shrinking as K
// grows (Sec. 3.7.2).
TEST(Clik, CircleTrackingTransposeErrorDecreasesWithGain) {
  for (OrientationError o : {OrientationError::kQuaternion, OrientationError::kAngleAxis}) {
    double previous = HUGE_VAL;
    for (double K : {25.0, 100.0, 400.0}) {
      dyngen::ClikOptions options;
      options.method = dyngen::ClikMethod::kTranspose;
      options.orientation = o;
      options.position_gain = options.orientation_gain = K;
      const TrackingResult r = track_circle(options);
      std::printf("[measured] circle, transpose,      %-10s K = %5.0f: max error %.2e\n",
                  name_of(o), K, r.max_error);
      EXPECT_LT(r.max_error, 0.3);
      EXPECT_LT(r.max_error, 0.7 * previous);
      previous = r.max_error;
    }
  }
}

// A straight line at constant orientation passing 2 mm from the pose of a q5 = 0 configuration
// of the PUMA (wrist singularity) at t = 1 s. Undamped, the pseudo-inverse tracks it exactly by
// flipping the wrist (q4 and q6 turn by ~pi within milliseconds: huge joint velocities); with the
// variable-damping DLS the joint velocities stay bounded and the tracking error stays below a
// millimetre/milliradian while sigma_min < epsilon.
TEST(Clik, DampedLeastSquaresBoundedThroughWristSingularity) {
  const Puma puma;
  JointVector<Puma> q_s;
  q_s << 0.3, -0.6, 0.5, 0.8, 0.0, -0.4;
  const Eigen::Isometry3d T_s = dyngen::tool_pose(puma, q_s);
  const Eigen::Vector3d velocity(0.0, 0.1, 0.05);  // m/s
  const Eigen::Vector3d offset = 0.002 * velocity.cross(Eigen::Vector3d::UnitX()).normalized();
  auto desired_at = [&](double t) {
    Eigen::Isometry3d d = T_s;
    d.translation() += (t - 1.0) * velocity + offset;
    return d;
  };
  // Initial configuration on the path, on the q5 > 0 branch.
  JointVector<Puma> guess = q_s;
  guess(4) = 0.3;
  const auto start = dyngen::solve_inverse_kinematics(puma, desired_at(0.0), guess);
  ASSERT_TRUE(start.converged);
  Vector6 twist = Vector6::Zero();
  twist.head<3>() = velocity;
  auto run = [&](bool damped, double* max_error, double* final_error, double* min_sigma) {
    dyngen::ClikOptions options;
    options.damped = damped;
    options.position_gain = options.orientation_gain = 50.0;
    JointVector<Puma> q = start.q;
    double max_qd = 0;
    *max_error = 0;
    *min_sigma = HUGE_VAL;
    const double dt = 1e-3;
    dyngen::ClikStatus status;
    for (int k = 0; k <= 2000; ++k) {
      const JointVector<Puma> qd =
          dyngen::clik_velocity(puma, q, desired_at(k * dt), twist, options, &status);
      if (!qd.allFinite()) return HUGE_VAL;
      max_qd = std::max(max_qd, qd.cwiseAbs().maxCoeff());
      *max_error = std::max(*max_error, status.error.norm());
      *final_error = status.error.norm();
      *min_sigma = std::min(*min_sigma, dyngen::smallest_singular_value(dyngen::jacobian(puma, q)));
      q += dt * qd;
    }
    return max_qd;
  };
  double err_dls = 0, final_dls = 0, sigma_dls = 0, err_pinv = 0, final_pinv = 0, sigma_pinv = 0;
  const double qd_dls = run(true, &err_dls, &final_dls, &sigma_dls);
  const double qd_pinv = run(false, &err_pinv, &final_pinv, &sigma_pinv);
  std::printf(
      "[measured] PUMA line through the wrist singularity: max |qd| DLS %.2f rad/s "
      "(max |e| %.1e, final %.1e, min sigma %.1e), pseudo-inverse %.2e rad/s (min sigma "
      "%.1e)\n",
      qd_dls, err_dls, final_dls, sigma_dls, qd_pinv, sigma_pinv);
  EXPECT_LT(sigma_dls, 1e-3);  // the path really comes close to the singularity
  EXPECT_LT(qd_dls, 1.0);
  EXPECT_GT(qd_pinv, 100 * qd_dls);
  EXPECT_LT(err_dls, 1e-3);
  EXPECT_LT(err_pinv, 1e-4);  // the undamped one tracks, at the price of the velocities
}

}  // namespace
