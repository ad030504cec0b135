// Redundancy resolution, damped least squares and singularity analysis (dyngen/redundancy.hpp)
// on the generated Panda (7 joints, redundant for the 6-D task), PUMA 560 and planar two-link
// arm, and on a ChainModel (dynamic size). Siciliano et al., *Robotics*: redundant manipulators
// (Sec. 3.5.1), kinematic singularities (Sec. 3.3), damped least squares (Sec. 3.5.2).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

#include "dyngen/model.hpp"
#include "dyngen/redundancy.hpp"
#include "generated/panda.hpp"
#include "generated/planar2.hpp"
#include "generated/puma560.hpp"
#include "unit/runtime_test_chains.hpp"

namespace {

using dyngen::JointVector;
using Panda = dyngen_models::panda::Model;
using Puma = dyngen_models::puma560::Model;
using Planar2 = dyngen_models::planar2::Model;
using dyngen::test::Random;

/// Uniform in the joint limits, `margin` (fraction of the range) away from them; [-pi, pi] for
/// joints without limits.
template <class Model>
JointVector<Model> random_configuration(const Model& model, Random& rng, double margin = 0.05) {
  JointVector<Model> q = dyngen::zero_joint_vector(model);
  for (int i = 0; i < model.dof(); ++i) {
    double lo = model.position_lower(i), hi = model.position_upper(i);
    if (!std::isfinite(lo) || !std::isfinite(hi)) lo = -M_PI, hi = M_PI;
    const double pad = margin * (hi - lo);
    q(i) = rng.uniform(lo + pad, hi - pad);
  }
  return q;
}

double rotation_angle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

// J J^+ = I, and I - J^+ J is the orthogonal projector onto N(J): P^2 = P = P^T, J P = 0,
// trace P = n - m; for the full twist and for the position rows (Sec. 3.5.1: J^+ = J^T (J J^T)^-1).
TEST(Redundancy, PseudoInverseIsRightInverseAndNullSpaceProjector) {
  const Panda panda;
  Random rng(11);
  double worst_identity = 0, worst_idempotent = 0, worst_annihilate = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const JointVector<Panda> q = random_configuration(panda, rng);
    auto check = [&](const auto& rows) {
      const auto J = dyngen::task_jacobian(panda, q, rows);
      const int m = static_cast<int>(rows.index.size());
      ASSERT_EQ(J.rows(), m);
      const auto J_pinv = dyngen::right_pseudo_inverse(J);
      const auto P = dyngen::null_space_projector(J);
      const double e1 = (J * J_pinv - Eigen::MatrixXd::Identity(m, m)).norm();
      const double e2 = (P * P - P).norm() + (P - P.transpose()).norm();
      const double e3 = (J * P).norm();
      EXPECT_LT(e1, 1e-12);
      EXPECT_LT(e2, 1e-12);
      EXPECT_LT(e3, 1e-12);
      EXPECT_NEAR(P.trace(), 7 - m, 1e-12);
      // The SVD form V Sigma^+ U^T is the same matrix away from singularities.
      EXPECT_LT((dyngen::svd_pseudo_inverse(J) - J_pinv).norm(), 1e-10);
      worst_identity = std::max(worst_identity, e1);
      worst_idempotent = std::max(worst_idempotent, e2);
      worst_annihilate = std::max(worst_annihilate, e3);
    };
    check(dyngen::kFullTask);
    check(dyngen::kPositionTask);
    check(dyngen::TaskRows<3>{{0, 2, 5}});
  }
  std::printf("[measured] |J J+ - I| <= %.2e, |P^2 - P| + |P - P^T| <= %.2e, |J P| <= %.2e\n",
              worst_identity, worst_idempotent, worst_annihilate);
}

// The templates also take a ChainModel (kDof = Eigen::Dynamic): a planar three-link arm built by
// hand, x-y rows, where the pseudo-inverse solution must match the J_P of the three-link planar
// arm (Sec. 3.2.1).
TEST(Redundancy, DynamicSizeChainModel) {
  dyngen::test::PlanarArm arm;
  dyngen::Chain chain = dyngen::test::planar_arm_standard_dh(arm);
  chain.joints.push_back(chain.joints.back());  // a third identical link: a1 = a2 = a3 = 1
  const dyngen::ChainModel model(chain);
  ASSERT_EQ(model.dof(), 3);
  const Eigen::VectorXd q = (Eigen::VectorXd(3) << 0.3, -0.7, 1.1).finished();
  const auto xy = dyngen::kPlanarPositionTask;
  const auto J = dyngen::task_jacobian(model, q, xy);
  const double s1 = std::sin(q(0)), s12 = std::sin(q(0) + q(1)), s123 = std::sin(q.sum());
  const double c1 = std::cos(q(0)), c12 = std::cos(q(0) + q(1)), c123 = std::cos(q.sum());
  Eigen::Matrix<double, 2, 3> JP;
  JP << -s1 - s12 - s123, -s12 - s123, -s123, c1 + c12 + c123, c12 + c123, c123;
  EXPECT_LT((J - JP).norm(), 1e-12);
  const Eigen::Vector2d v(0.2, -0.1);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(3);
  const Eigen::VectorXd qd = dyngen::resolve_redundancy(model, q, v, zero, xy);
  EXPECT_LT((JP * qd - v).norm(), 1e-12);
  EXPECT_LT((qd - JP.transpose() * (JP * JP.transpose()).inverse() * v).norm(), 1e-12);
}

// A null-space motion qdot = (I - J^+ J) k_a (dw/dq)^T with w the manipulability does not move
// the tool (J qdot = 0; integrated with RK4, the tool pose stays put to 1e-9) while w increases
// monotonically (Sec. 3.5.1).
TEST(Redundancy, NullSpaceMotionKeepsToolPoseAndIncreasesManipulability) {
  const Panda panda;
  Random rng(5);
  const JointVector<Panda> q0 = random_configuration(panda, rng, 0.2);
  const double k_a = 100.0;
  auto field = [&](const JointVector<Panda>& q) {
    const JointVector<Panda> zero = JointVector<Panda>::Zero();
    const Eigen::Matrix<double, 6, 1> v = Eigen::Matrix<double, 6, 1>::Zero();
    return dyngen::resolve_redundancy(
        panda, q, v, JointVector<Panda>(k_a * dyngen::manipulability_gradient(panda, q) + zero));
  };
  // The gradient by central differences agrees with a coarser one (sanity of the step).
  const JointVector<Panda> g = dyngen::manipulability_gradient(panda, q0);
  const JointVector<Panda> g_coarse =
      dyngen::manipulability_gradient(panda, q0, dyngen::kFullTask, 1e-4);
  EXPECT_LT((g - g_coarse).norm(), 1e-7 * g.norm());
  const JointVector<Panda> qd0 = field(q0);
  ASSERT_GT(qd0.norm(), 1e-3);  // a real motion
  EXPECT_LT((dyngen::jacobian(panda, q0) * qd0).norm(), 1e-13 * (1 + qd0.norm()));

  const Eigen::Isometry3d T0 = dyngen::tool_pose(panda, q0);
  const double w0 = dyngen::manipulability_objective(panda, q0);
  JointVector<Panda> q = q0;
  double w_prev = w0, joint_travel = 0;
  const double dt = 0.01;
  for (int step = 0; step < 100; ++step) {
    const JointVector<Panda> k1 = field(q), k2 = field(q + 0.5 * dt * k1),
                             k3 = field(q + 0.5 * dt * k2), k4 = field(q + dt * k3);
    const JointVector<Panda> dq = dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    q += dq;
    joint_travel += dq.norm();
    const double w = dyngen::manipulability_objective(panda, q);
    EXPECT_GT(w, w_prev) << "step " << step;
    w_prev = w;
  }
  const Eigen::Isometry3d T = dyngen::tool_pose(panda, q);
  const double dp = (T.translation() - T0.translation()).norm();
  const double dr = rotation_angle(T.linear(), T0.linear());
  EXPECT_LT(dp, 1e-9);
  EXPECT_LT(dr, 1e-9);
  EXPECT_GT(w_prev, 1.02 * w0);
  EXPECT_GT(joint_travel, 0.2);
  std::printf(
      "[measured] null-space motion, Panda: joint travel %.3f rad, w %.5f -> %.5f, tool moved "
      "%.2e m / %.2e rad\n",
      joint_travel, w0, w_prev, dp, dr);
}

// The other two objectives of Sec. 3.5.1: the joint-limit distance (exact gradient) and the
// distance of the tool origin from a point obstacle (exact gradient J_P^T (p - o) / |p - o|),
// checked against central differences; and a null-space motion that keeps the tool orientation
// (task = angular rows) while moving the tool away from the obstacle.
TEST(Redundancy, JointLimitAndObstacleObjectives) {
  const Panda panda;
  Random rng(8);
  const Eigen::Vector3d obstacle(0.4, 0.1, 0.5);
  for (int trial = 0; trial < 10; ++trial) {
    const JointVector<Panda> q = random_configuration(panda, rng);
    const auto wl = [&](const JointVector<Panda>& x) {
      return dyngen::joint_limit_objective(panda, x);
    };
    const auto wo = [&](const JointVector<Panda>& x) {
      return dyngen::obstacle_distance_objective(panda, x, obstacle);
    };
    EXPECT_LT(
        (dyngen::joint_limit_gradient(panda, q) - dyngen::numerical_gradient(panda, q, wl)).norm(),
        1e-9);
    EXPECT_LT((dyngen::obstacle_distance_gradient(panda, q, obstacle) -
               dyngen::numerical_gradient(panda, q, wo))
                  .norm(),
              1e-8);
    EXPECT_LE(wl(q), 0.0);
  }
  // At the middle of every range the joint-limit measure is 0, its maximum.
  JointVector<Panda> mid;
  for (int i = 0; i < 7; ++i) mid(i) = 0.5 * (panda.position_lower(i) + panda.position_upper(i));
  EXPECT_NEAR(dyngen::joint_limit_objective(panda, mid), 0.0, 1e-15);

  // Orientation-only task: null-space motions along the obstacle gradient.
  JointVector<Panda> q = random_configuration(panda, rng, 0.2);
  const Eigen::Matrix3d R0 = dyngen::tool_pose(panda, q).linear();
  const double d0 = dyngen::obstacle_distance_objective(panda, q, obstacle);
  const Eigen::Vector3d no_rotation = Eigen::Vector3d::Zero();
  for (int step = 0; step < 200; ++step) {
    const JointVector<Panda> qd_a = 0.5 * dyngen::obstacle_distance_gradient(panda, q, obstacle);
    q += 0.01 * dyngen::resolve_redundancy(panda, q, no_rotation, qd_a, dyngen::kOrientationTask);
  }
  const double d1 = dyngen::obstacle_distance_objective(panda, q, obstacle);
  const double drot = rotation_angle(dyngen::tool_pose(panda, q).linear(), R0);
  EXPECT_GT(d1, d0 + 0.05);
  EXPECT_LT(drot, 1e-3);  // Euler integration, no feedback: O(dt) drift only
  std::printf(
      "[measured] obstacle avoidance (orientation task): distance %.4f -> %.4f m, "
      "orientation drift %.1e rad\n",
      d0, d1, drot);
}

// The weighted solution W^-1 J^T (J W^-1 J^T)^-1 v solves J qd = v and has the least
// qd^T W qd among all solutions qd + N z (z random); the unweighted J^+ v has the least |qd|.
TEST(Redundancy, WeightedPseudoInverseMinimisesWeightedNorm) {
  const Panda panda;
  Random rng(21);
  for (int trial = 0; trial < 10; ++trial) {
    const JointVector<Panda> q = random_configuration(panda, rng);
    Eigen::Matrix<double, 7, 7> W = Eigen::Matrix<double, 7, 7>::Zero();
    for (int i = 0; i < 7; ++i) W(i, i) = rng.uniform(0.1, 10.0);
    if (trial % 2 == 1) W = dyngen::mass_matrix(panda, q);  // kinetic-energy weighting
    const Eigen::Matrix<double, 6, 1> v = rng.vector(6, 1.0);
    const JointVector<Panda> qd_w = dyngen::weighted_minimum_norm_velocity(panda, q, v, W);
    const JointVector<Panda> zero = JointVector<Panda>::Zero();
    const JointVector<Panda> qd_0 = dyngen::resolve_redundancy(panda, q, v, zero);
    const auto J = dyngen::jacobian(panda, q);
    EXPECT_LT((J * qd_w - v).norm(), 1e-12);
    EXPECT_LT((J * qd_0 - v).norm(), 1e-12);
    const auto P = dyngen::null_space_projector(J);
    const double cost_w = qd_w.dot(W * qd_w);
    for (int k = 0; k < 20; ++k) {
      const JointVector<Panda> z = rng.vector(7, 0.1);
      const JointVector<Panda> other = qd_w + P * z;
      ASSERT_LT((J * other - v).norm(), 1e-12);
      EXPECT_GT(other.dot(W * other), cost_w);
      const JointVector<Panda> other0 = qd_0 + P * z;
      EXPECT_GT(other0.norm(), qd_0.norm());
    }
    EXPECT_GT(qd_0.dot(W * qd_0), cost_w);
    EXPECT_GT(qd_w.norm(), qd_0.norm());
  }
}

// Damping factor: zero outside the singular region, k0^2 at the singularity, continuous.
TEST(Redundancy, VariableDampingFactor) {
  const dyngen::DampingOptions o{0.1, 0.05};
  EXPECT_EQ(dyngen::damping_factor(0.2, o), 0.0);
  EXPECT_EQ(dyngen::damping_factor(0.1, o), 0.0);
  EXPECT_DOUBLE_EQ(dyngen::damping_factor(0.0, o), 0.05 * 0.05);
  EXPECT_NEAR(dyngen::damping_factor(0.1 - 1e-9, o), 0.0, 1e-10);
  EXPECT_DOUBLE_EQ(dyngen::damping_factor(0.05, o), 0.05 * 0.05 * 0.75);
}

// PUMA 560 wrist singularity (q5 = 0: z3 parallel to z5, Sec. 3.3.2) and elbow singularity
// (wrist centre on the line of link 2: a3 s3 + d4 c3 = 0 with the RTB DH table, a3 = 0.0203,
// d4 = 0.4318; the book's anthropomorphic s3 = 0 (Sec. 3.3.3) shifted by the a3 offset). There
// J^+ v blows up as 1/sigma_min, the damped least-squares solution stays below |v| / (2 k0); away
// from singularities it is the pseudo-inverse exactly.
TEST(Redundancy, DampedLeastSquaresBoundedAtPumaSingularities) {
  const Puma puma;
  const dyngen::DampingOptions damping;  // epsilon = k0 = 0.04
  Random rng(3);
  const Eigen::Matrix<double, 6, 1> v = rng.vector(6, 1.0).normalized();
  const double elbow_q3 = std::atan2(-0.4318, 0.0203);
  struct Case {
    const char* name;
    JointVector<Puma> q;
  };
  JointVector<Puma> wrist, elbow;
  wrist << 0.3, -0.6, 0.5, 0.8, 1e-7, -0.4;
  elbow << 0.3, -0.6, elbow_q3 + 1e-7, 0.8, 0.9, -0.4;
  for (const Case& c : {Case{"wrist", wrist}, Case{"elbow", elbow}}) {
    const auto J = dyngen::jacobian(puma, c.q);
    const double sigma_min = dyngen::smallest_singular_value(J);
    EXPECT_LT(sigma_min, 1e-6) << c.name;
    const JointVector<Puma> qd_pinv = dyngen::right_pseudo_inverse(J) * v;
    double k2 = 0;
    const JointVector<Puma> qd_dls =
        dyngen::damped_velocity(puma, c.q, v, damping, dyngen::kFullTask, nullptr, &k2);
    EXPECT_GT(qd_pinv.norm(), 1e4) << c.name;
    EXPECT_LE(qd_dls.norm(), v.norm() / (2 * std::sqrt(k2)) * (1 + 1e-9)) << c.name;
    EXPECT_LT(qd_dls.norm(), 1.0 / (2 * damping.max_damping) * 1.001) << c.name;
    EXPECT_NEAR(k2, damping.max_damping * damping.max_damping, 1e-6) << c.name;
    // The damped solution still makes the motion along the directions that are not lost.
    const auto a = dyngen::analyze_singularity(J, 1e-4);
    ASSERT_EQ(a.rank, 5) << c.name;
    const Eigen::VectorXd u = a.lost_directions.col(0);
    const Eigen::Matrix<double, 6, 1> v_feasible = v - u * u.dot(v);
    EXPECT_LT((J * qd_dls - v_feasible).norm(), 0.05) << c.name;
    std::printf(
        "[measured] PUMA %s: sigma_min %.1e, |J+ v| %.2e, |J* v| %.2f (bound %.2f), "
        "feasible part tracked to %.1e\n",
        c.name, sigma_min, qd_pinv.norm(), qd_dls.norm(), 1.0 / (2 * std::sqrt(k2)),
        (J * qd_dls - v_feasible).norm());
  }
  // Away from singularities: no damping, J* = J^+.
  JointVector<Puma> regular;
  regular << 0.3, -0.6, 0.5, 0.8, 0.9, -0.4;
  double k2 = -1;
  const JointVector<Puma> qd =
      dyngen::damped_velocity(puma, regular, v, damping, dyngen::kFullTask, nullptr, &k2);
  EXPECT_EQ(k2, 0.0);
  EXPECT_LT((qd - dyngen::right_pseudo_inverse(dyngen::jacobian(puma, regular)) * v).norm(), 1e-12);
}

// Singularity detection on the planar two-link arm (x-y task): w = |det J| = a1 a2 |s2|
// (Sec. 3.9); at q2 = 0 the rank drops to 1 and the lost direction is
// along the stretched arm, (c1, s1); at q2 = pi too (folded arm).
TEST(Redundancy, SingularityDetectionPlanarArm) {
  const Planar2 arm;
  const auto xy = dyngen::kPlanarPositionTask;
  for (double q1 : {0.0, 0.7, -2.0}) {
    for (double q2 : {0.0, M_PI}) {
      const Eigen::Vector2d q(q1, q2);
      const auto a = dyngen::analyze_singularity(arm, q, xy);
      EXPECT_TRUE(a.singular);
      EXPECT_EQ(a.rank, 1);
      ASSERT_EQ(a.lost_directions.cols(), 1);
      const Eigen::Vector2d u = a.lost_directions.col(0);
      EXPECT_NEAR(std::abs(u.dot(Eigen::Vector2d(std::cos(q1), std::sin(q1)))), 1.0, 1e-12);
      EXPECT_LT(a.sigma_min, 1e-12);
    }
    for (double q2 : {0.3, -1.2, M_PI / 2}) {
      const Eigen::Vector2d q(q1, q2);
      const auto a = dyngen::analyze_singularity(arm, q, xy);
      EXPECT_FALSE(a.singular);
      EXPECT_EQ(a.rank, 2);
      EXPECT_EQ(a.lost_directions.cols(), 0);
      EXPECT_NEAR(dyngen::manipulability_objective(arm, q, xy), std::abs(std::sin(q2)), 1e-12);
    }
  }
  // Full 6-row task with 2 joints (m > n): 4 directions are lost everywhere.
  const auto a = dyngen::analyze_singularity(arm, Eigen::Vector2d(0.1, 0.5));
  EXPECT_EQ(a.rank, 2);
  EXPECT_FALSE(a.singular);
  EXPECT_EQ(a.lost_directions.cols(), 4);
}

// PUMA wrist singularity: detected at q5 = 0 (for any q4, q6) and not at q5 = 0.5; the lost
// direction u is a structural wrench direction (J^T u = 0) whose moment part is along the normal
// to z3 (= z5) and z4, the rotation the wrist cannot make.
TEST(Redundancy, SingularityDetectionPumaWrist) {
  const Puma puma;
  Random rng(17);
  for (int trial = 0; trial < 10; ++trial) {
    JointVector<Puma> q = random_configuration(puma, rng, 0.1);
    q(4) = 0.0;
    const auto J = dyngen::jacobian(puma, q);
    const auto a = dyngen::analyze_singularity(J, 1e-8);
    EXPECT_TRUE(a.singular);
    EXPECT_EQ(a.rank, 5);
    ASSERT_EQ(a.lost_directions.cols(), 1);
    const Eigen::Matrix<double, 6, 1> u = a.lost_directions.col(0);
    EXPECT_LT((J.transpose() * u).norm(), 1e-12);
    // Joint axes from the Jacobian's angular rows: column 4 is z3, column 5 is z4.
    const Eigen::Vector3d z3 = J.block<3, 1>(3, 3), z4 = J.block<3, 1>(3, 4);
    ASSERT_GT(u.tail<3>().norm(), 0.1);
    EXPECT_NEAR(std::abs(u.tail<3>().normalized().dot(z3.cross(z4).normalized())), 1.0, 1e-9);
    q(4) = 0.5;
    EXPECT_FALSE(dyngen::analyze_singularity(puma, q).singular);
  }
}

}  // namespace
