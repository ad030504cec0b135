// Manipulability ellipsoids and measures (dyngen/manipulability.hpp) against Siciliano et al.,
// *Robotics*, Sec. 3.9 (two-link planar arm: w = a1 a2 |s2|, maximum at theta2 = +-pi/2 and, for
// a given reach a1 + a2, at a1 = a2; kineto-static duality; transmission ratios), and the dynamic
// manipulability ellipsoid against Sec. 7.9 (the images of unit joint torques lie on it).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include "dyngen/manipulability.hpp"
#include "generated/panda.hpp"
#include "generated/planar2.hpp"
#include "generated/puma560.hpp"
#include "unit/runtime_test_chains.hpp"

namespace dyngen::test {
namespace {

using Panda = dyngen_models::panda::Model;
using Puma = dyngen_models::puma560::Model;
using Planar2 = dyngen_models::planar2::Model;

constexpr int kStates = 50;

/// The book's planar two-link arm with other link lengths (a1 = 0.7, a2 = 1.3), as a ChainModel.
ChainModel planar_arm(double a1, double a2) {
  PlanarArm p;
  p.a1 = a1;
  p.a2 = a2;
  return ChainModel(planar_arm_standard_dh(p));
}

Eigen::VectorXd planar_q(double q1, double q2) { return Eigen::Vector2d(q1, q2); }

template <class Model>
JointVector<Model> random_q(const Model& model, Random& rng) {
  JointVector<Model> q = zero_joint_vector(model);
  for (int i = 0; i < model.dof(); ++i)
    q[i] = rng.uniform(std::max(model.position_lower(i), -kPi),
                       std::min(model.position_upper(i), kPi));
  return q;
}

// The reference solves and SVDs of the checks below, on dynamic-size matrices. The SVD is the one
// compiled once in the runtime library (linear_algebra.hpp), the solves are instantiated once in
// this file: not one instantiation per model and task dimension (compile time).
Eigen::MatrixXd llt_solve(const Eigen::MatrixXd& A, const Eigen::MatrixXd& b) {
  return A.llt().solve(b);
}

Eigen::MatrixXd lu_solve(const Eigen::MatrixXd& A, const Eigen::MatrixXd& b) {
  return A.partialPivLu().solve(b);
}

/// sigma_min / sigma_max of J.
double inverse_condition(const Eigen::MatrixXd& J) {
  const Eigen::VectorXd s = linalg::analyze_singularity(J, 0.0).singular_values;
  return s[s.size() - 1] / s[0];
}

/// near_relative on dynamic-size copies: its comparison and failure printing are instantiated once
/// in this file rather than once per pair of argument types (compile time).
::testing::AssertionResult near(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& expected,
                                double tol) {
  return near_relative(actual, expected, tol);
}

struct Worst {
  const char* what;
  double value = 0.0;
  void see(double error) { value = std::max(value, error); }
  ~Worst() { std::cout << "[ measured ] " << what << ": " << value << "\n"; }
};

// ---- measure w ---------------------------------------------------------------------------------

template <class Model>
void expect_w_is_a1_a2_s2(const Model& model, double a1, double a2, unsigned seed,
                          const char* name) {
  Random rng(seed);
  Worst worst{name};
  for (int k = 0; k < kStates; ++k) {
    JointVector<Model> q = zero_joint_vector(model);
    q[0] = rng.uniform(-kPi, kPi);
    q[1] = rng.uniform(-kPi, kPi);
    const double expected = a1 * a2 * std::abs(std::sin(q[1]));
    const double w = manipulability(model, q, kPlanarPositionTask);
    EXPECT_NEAR(w, expected, 1e-12) << "q = " << q.transpose();
    // The definition, sqrt(det(J J^T)), directly.
    const auto J = task_jacobian(model, q, kPlanarPositionTask);
    EXPECT_NEAR(w, std::sqrt((J * J.transpose()).determinant()), 1e-12);
    worst.see(std::abs(w - expected));
  }
}

TEST(Manipulability, PlanarTwoLinkMeasureIsA1A2AbsS2) {
  expect_w_is_a1_a2_s2(Planar2{}, 1.0, 1.0, 1, "planar2 (a1 = a2 = 1): |w - a1 a2 |s2||");
  expect_w_is_a1_a2_s2(planar_arm(0.7, 1.3), 0.7, 1.3, 2,
                       "chain a1 = 0.7, a2 = 1.3: |w - a1 a2 |s2||");
}

/// argmax of w over a grid of theta2 in [-pi, pi]: the book's maximum at +-pi/2.
template <class Model>
void expect_maximum_at_right_angle(const Model& model, double a1, double a2) {
  constexpr int kSteps = 1440;  // 0.25 degree
  const double step = 2 * kPi / kSteps;
  double best_positive = -1, best_negative = -1, at_positive = 0, at_negative = 0;
  for (int k = 0; k <= kSteps; ++k) {
    const double q2 = -kPi + k * step;
    JointVector<Model> q = zero_joint_vector(model);
    q[0] = 0.3;
    q[1] = q2;
    const double w = manipulability(model, q, kPlanarPositionTask);
    double& best = q2 >= 0 ? best_positive : best_negative;
    double& at = q2 >= 0 ? at_positive : at_negative;
    if (w > best) {
      best = w;
      at = q2;
    }
  }
  EXPECT_NEAR(at_positive, kPi / 2, step);
  EXPECT_NEAR(at_negative, -kPi / 2, step);
  EXPECT_NEAR(best_positive, a1 * a2, 1e-12);
  std::cout << "[ measured ] argmax w = " << at_negative << ", " << at_positive
            << " (pi/2 = " << kPi / 2 << ", grid step " << step << "), max w = " << best_positive
            << "\n";
}

TEST(Manipulability, PlanarTwoLinkMaximumAtRightAngle) {
  expect_maximum_at_right_angle(Planar2{}, 1.0, 1.0);
  expect_maximum_at_right_angle(planar_arm(0.7, 1.3), 0.7, 1.3);
}

TEST(Manipulability, PlanarTwoLinkMaximumAtEqualLinksForGivenReach) {
  // Sec. 3.9: the maximum is at a1 = a2 for a given reach a1 + a2.
  double best = -1, at = 0;
  for (int k = 1; k < 40; ++k) {
    const double a1 = 0.05 * k;  // a1 + a2 = 2
    const double w =
        manipulability(planar_arm(a1, 2 - a1), planar_q(0.2, kPi / 2), kPlanarPositionTask);
    if (w > best) {
      best = w;
      at = a1;
    }
  }
  EXPECT_NEAR(at, 1.0, 1e-12);
}

TEST(Manipulability, SingularWhenStretched) {
  // q2 = 0: w = 0, the radial direction (c1, s1) is lost: no tool speed along it (velocity ratio
  // 0), any force along it is held by the structure (force ratio infinite).
  for (const double q1 : {0.0, 0.4, -2.0}) {
    const auto J = task_jacobian(Planar2{}, JointVector<Planar2>(q1, 0.0), kPlanarPositionTask);
    const Eigen::Vector2d radial(std::cos(q1), std::sin(q1)),
        tangential(-std::sin(q1), std::cos(q1));
    EXPECT_LT(manipulability(J), 1e-15);
    EXPECT_LT(velocity_transmission_ratio(J, radial), 1e-12);
    EXPECT_GT(force_transmission_ratio(J, radial), 1e12);
    EXPECT_NEAR(force_transmission_ratio(J, tangential), 1 / std::sqrt(5.0), 1e-12);  // |(2, 1)|
    const auto e = velocity_ellipsoid(J);
    EXPECT_NEAR(std::abs(e.axes.col(1).dot(radial)), 1.0, 1e-12);  // the flat axis is radial
    std::cout << "[ measured ] q2 = 0, q1 = " << q1 << ": w = " << manipulability(J)
              << ", velocity ratio radial = " << velocity_transmission_ratio(J, radial)
              << ", force ratio radial = " << force_transmission_ratio(J, radial) << "\n";
  }
  // Over all six rows J J^T is singular for any planar arm (w = 0).
  EXPECT_EQ(manipulability(Planar2{}, JointVector<Planar2>(0.3, 1.0), kFullTask), 0.0);
  // Approaching the singularity, the velocity ratio along the radial direction vanishes like s2.
  const auto J = task_jacobian(Planar2{}, JointVector<Planar2>(0.0, 1e-6), kPlanarPositionTask);
  EXPECT_LT(velocity_transmission_ratio(J, Eigen::Vector2d(1, 0)), 1e-5);
}

// ---- ellipsoids, duality, transmission ratios ----------------------------------------------

/// For a task Jacobian J (m x n, full row rank): the velocity ellipsoid is the image of unit joint
/// velocities in the row space of J, the force ellipsoid the set of task forces balanced by unit
/// joint torques; they share axes with reciprocal semi-axes; the ratios along the axes are sigma
/// and 1/sigma, and along any u they reach the ellipsoids' surfaces.
template <class DerivedJ>
void expect_ellipsoid_properties(const Eigen::MatrixBase<DerivedJ>& J, Random& rng, Worst& worst) {
  constexpr int M = DerivedJ::RowsAtCompileTime;
  const int n = static_cast<int>(J.cols());
  const Ellipsoid<M> v = velocity_ellipsoid(J), f = force_ellipsoid(J);
  // Duality: same axes, reciprocal semi-axes.
  EXPECT_TRUE(near(f.axes, v.axes, 0.0));
  for (int i = 0; i < M; ++i) {
    EXPECT_NEAR(v.semi_axes[i] * f.semi_axes[i], 1.0, 1e-12);
    worst.see(std::abs(v.semi_axes[i] * f.semi_axes[i] - 1.0));
  }
  EXPECT_TRUE(
      near(Eigen::MatrixXd(v.axes.transpose() * v.axes), Eigen::MatrixXd::Identity(M, M), 1e-12));
  // The axes are eigenvectors of J J^T with eigenvalues sigma_i^2 (Sec. 3.9:
  // sigma_i = sqrt(lambda_i(J J^T))).
  const TaskMatrix<M> JJt = J * J.transpose();
  for (int i = 0; i < M; ++i)
    EXPECT_TRUE(near(TaskVector<M>(JJt * v.axes.col(i)),
                     TaskVector<M>(v.semi_axes[i] * v.semi_axes[i] * v.axes.col(i)), 1e-12));

  for (int k = 0; k < 20; ++k) {
    // qd in the row space of J with |qd| = 1 (qd = J^+ v): v = J qd is on the velocity ellipsoid.
    const Eigen::VectorXd y = rng.vector(M, 1.0);
    const Eigen::VectorXd qd = (J.transpose() * y).normalized();
    const double level_v = ellipsoid_level(v, J * qd);
    EXPECT_NEAR(level_v, 1.0, 1e-12);
    worst.see(std::abs(level_v - 1.0));
    // tau = J^T gamma with |tau| = 1: gamma is on the force ellipsoid.
    const TaskVector<M> gamma = y / (J.transpose() * y).norm();
    EXPECT_NEAR(ellipsoid_level(f, gamma), 1.0, 1e-12);
    // A general unit qd gives a point inside or on the velocity ellipsoid.
    if (n > M) {
      EXPECT_LE(ellipsoid_level(v, J * rng.vector(n, 1.0).normalized()), 1.0 + 1e-12);
    }
    // Transmission ratios along any u: the distance to the surfaces, and the book's formulas.
    const TaskVector<M> u = rng.vector(M, 1.0).normalized();
    const double r_v = velocity_transmission_ratio(J, u), r_f = force_transmission_ratio(J, u);
    EXPECT_NEAR(ellipsoid_level(v, r_v * u), 1.0, 1e-12);
    EXPECT_NEAR(ellipsoid_level(f, r_f * u), 1.0, 1e-12);
    EXPECT_NEAR(r_v, 1.0 / std::sqrt(u.dot(llt_solve(JJt, u).col(0))), 1e-12 * r_v);
    EXPECT_NEAR(r_f, 1.0 / std::sqrt(u.dot(JJt * u)), 1e-12 * r_f);
  }
  for (int i = 0; i < M; ++i) {
    EXPECT_NEAR(velocity_transmission_ratio(J, v.axes.col(i)), v.semi_axes[i],
                1e-12 * v.semi_axes[i]);
    EXPECT_NEAR(force_transmission_ratio(J, v.axes.col(i)), 1.0 / v.semi_axes[i],
                1e-12 / v.semi_axes[i]);
    worst.see(std::abs(velocity_transmission_ratio(J, v.axes.col(i)) / v.semi_axes[i] - 1.0));
  }
  // w is the product of the velocity semi-axes (volume of the ellipsoid).
  EXPECT_NEAR(manipulability(J), v.semi_axes.prod(), 1e-12 * v.semi_axes.prod());
}

TEST(Manipulability, EllipsoidsDualityAndTransmissionRatios) {
  Random rng(7);
  Worst worst{"ellipsoids: worst |sigma (1/sigma) - 1|, |level - 1|, |ratio/sigma - 1|"};
  for (int k = 0; k < 10; ++k) {
    JointVector<Planar2> q(rng.uniform(-kPi, kPi), rng.uniform(0.2, 2.9));
    expect_ellipsoid_properties(task_jacobian(Planar2{}, q, kPlanarPositionTask), rng, worst);
    expect_ellipsoid_properties(
        task_jacobian(planar_arm(0.7, 1.3), Eigen::VectorXd(q), kPlanarPositionTask), rng, worst);
    expect_ellipsoid_properties(task_jacobian(Panda{}, random_q(Panda{}, rng), kPositionTask), rng,
                                worst);
    expect_ellipsoid_properties(task_jacobian(Puma{}, random_q(Puma{}, rng), kPositionTask), rng,
                                worst);
  }
}

TEST(Manipulability, PlanarTwoLinkSingularValuesInClosedForm) {
  // The 2 x 2 J J^T of the two-link arm: sigma_1 sigma_2 = a1 a2 |s2| and
  // sigma_1^2 + sigma_2^2 = tr(J J^T) = a1^2 + 2 a2^2 + 2 a1 a2 c2 (independent of q1).
  const double a1 = 0.7, a2 = 1.3;
  for (const double q2 : {0.3, 1.0, kPi / 2, 2.5, -1.2}) {
    const auto e = velocity_ellipsoid(planar_arm(a1, a2), planar_q(0.9, q2), kPlanarPositionTask);
    EXPECT_NEAR(e.semi_axes[0] * e.semi_axes[1], a1 * a2 * std::abs(std::sin(q2)), 1e-12);
    EXPECT_NEAR(e.semi_axes.squaredNorm(), a1 * a1 + 2 * a2 * a2 + 2 * a1 * a2 * std::cos(q2),
                1e-12);
    EXPECT_GE(e.semi_axes[0], e.semi_axes[1]);
  }
}

TEST(Manipulability, RejectsZeroDirection) {
  const auto J = task_jacobian(Planar2{}, JointVector<Planar2>(0.1, 1.0), kPlanarPositionTask);
  EXPECT_THROW(velocity_transmission_ratio(J, Eigen::Vector2d::Zero()), std::invalid_argument);
  EXPECT_THROW(force_transmission_ratio(J, Eigen::Vector2d::Zero()), std::invalid_argument);
}

// ---- dynamic manipulability ellipsoid ------------------------------------------------------

/// For a square J: every unit joint torque tau gives, at qd = 0, the task acceleration
/// vdot = J B^-1 (tau - g) on the ellipsoid; centre -J B^-1 g; Q = J^-T B^T B J^-1.
template <class Model, int M>
void expect_dynamic_ellipsoid_square(const Model& model, const TaskRows<M>& rows, unsigned seed,
                                     const char* name) {
  Random rng(seed);
  Worst worst{name};
  int checked = 0;
  for (int k = 0; k < kStates; ++k) {
    const JointVector<Model> q = random_q(model, rng);
    const TaskMatrix<M> J = task_jacobian(model, q, rows);
    if (inverse_condition(J) < 1e-2) continue;
    ++checked;
    const auto e = dynamic_manipulability_ellipsoid(model, q, rows);
    const TaskMatrix<M> B = mass_matrix(model, q);
    const JointVector<Model> g = gravity(model, q);
    EXPECT_TRUE(near(e.centre, TaskVector<M>(-J * llt_solve(B, g)), 1e-10));
    const TaskMatrix<M> BJinv = lu_solve(J.transpose(), B).transpose();  // B J^-1
    EXPECT_TRUE(near(e.shape, TaskMatrix<M>(BJinv.transpose() * BJinv), 1e-9));
    for (int s = 0; s < 20; ++s) {
      JointVector<Model> tau = zero_joint_vector(model);
      for (int i = 0; i < M; ++i) tau[i] = rng.uniform(-1, 1);
      tau.normalize();
      const TaskVector<M> vdot = J * llt_solve(B, tau - g);
      const double level = ellipsoid_level(e, vdot);
      const TaskVector<M> d = vdot - e.centre;
      const double level_q = d.dot(e.shape * d);  // the book's quadratic form itself
      EXPECT_NEAR(level, 1.0, 1e-9);
      EXPECT_NEAR(level_q, 1.0, 1e-9);
      worst.see(std::max(std::abs(level - 1.0), std::abs(level_q - 1.0)));
    }
  }
  EXPECT_GT(checked, kStates / 2);
}

TEST(Manipulability, DynamicEllipsoidPumaUnitTorquesLieOnIt) {
  expect_dynamic_ellipsoid_square(Puma{}, kFullTask, 41, "PUMA 6x6 dynamic ellipsoid |level - 1|");
}

TEST(Manipulability, DynamicEllipsoidPlanar2UnitTorquesLieOnIt) {
  expect_dynamic_ellipsoid_square(Planar2{}, kPlanarPositionTask, 42,
                                  "planar2 2x2 dynamic ellipsoid |level - 1|");
}

TEST(Manipulability, DynamicEllipsoidRedundantPanda) {
  // Redundant arm: the book's construction (qdd = J^+ vdot) puts on the ellipsoid the unit torques
  // with B^-1 tau in the range of J^T, i.e. tau proportional to B J^T y.
  Random rng(43);
  Worst worst{"Panda 3x7 dynamic ellipsoid |level - 1|"};
  const Panda model;
  for (int k = 0; k < 20; ++k) {
    const JointVector<Panda> q = random_q(model, rng);
    const auto J = task_jacobian(model, q, kPositionTask);
    const auto e = dynamic_manipulability_ellipsoid(model, q, kPositionTask);
    const JointMatrix<Panda> B = mass_matrix(model, q);
    const JointVector<Panda> g = gravity(model, q);
    for (int s = 0; s < 20; ++s) {
      const JointVector<Panda> tau = (B * J.transpose() * rng.vector(3, 1.0)).normalized();
      const Eigen::Vector3d vdot = J * llt_solve(B, tau - g);
      const double level = ellipsoid_level(e, vdot);
      EXPECT_NEAR(level, 1.0, 1e-9);
      worst.see(std::abs(level - 1.0));
    }
  }
}

}  // namespace
}  // namespace dyngen::test
