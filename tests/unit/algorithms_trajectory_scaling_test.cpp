// Dynamic scaling of trajectories (dyngen/trajectory_scaling.hpp; Siciliano et al., *Robotics*,
// Sec. 7.7): the scaled trajectory's torques, recomputed by the model's inverse dynamics,
// meet the limits with one joint exactly at its limit; a feasible trajectory is sped up; the
// minimum duration does not depend on the nominal timing; gravity beyond a limit is reported.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "dyngen/model.hpp"
#include "dyngen/trajectory_scaling.hpp"
#include "generated/panda.hpp"
#include "generated/puma560.hpp"
#include "unit/runtime_test_chains.hpp"

namespace {

using dyngen::JointVector;
using dyngen::TrajectorySample;
using dyngen::TrajectoryScaling;
using dyngen::test::Random;
using Panda = dyngen_models::panda::Model;
using Puma = dyngen_models::puma560::Model;

/// Rest-to-rest quintic q0 -> q1 in `duration` for every joint, sampled at `num_samples` points.
template <class Model>
std::vector<TrajectorySample<Model>> quintic(const Model& model, const JointVector<Model>& q0,
                                             const JointVector<Model>& q1, double duration,
                                             int num_samples) {
  const JointVector<Model> delta = q1 - q0;
  const auto trajectory = [&](double r, JointVector<Model>& q, JointVector<Model>& qd,
                              JointVector<Model>& qdd) {
    const double s = r / duration;
    const double p = s * s * s * (10 - 15 * s + 6 * s * s);
    const double dp = 30 * s * s * (1 - 2 * s + s * s) / duration;
    const double ddp = 60 * s * (1 - 3 * s + 2 * s * s) / (duration * duration);
    q = q0 + p * delta;
    qd = dp * delta;
    qdd = ddp * delta;
  };
  return dyngen::sample_trajectory(model, trajectory, duration, num_samples);
}

/// max over samples and joints of |tau_i| / limit_i along the trajectory scaled by c, the torques
/// recomputed by the model's own inverse dynamics (closed form, friction included): independent
/// of how scale_trajectory splits tau into c^2, c and constant parts. Also where.
template <class Model>
double max_torque_ratio(const Model& model, const std::vector<TrajectorySample<Model>>& nominal,
                        const JointVector<Model>& limits, double c, int* joint = nullptr,
                        int* sample = nullptr, std::vector<double>* per_sample = nullptr) {
  double worst = 0.0;
  for (size_t k = 0; k < nominal.size(); ++k) {
    const TrajectorySample<Model> s = dyngen::scale_sample(nominal[k], c);
    const JointVector<Model> tau = dyngen::inverse_dynamics(model, s.q, s.qd, s.qdd);
    double sample_worst = 0.0;
    for (int i = 0; i < model.dof(); ++i) {
      const double ratio = std::abs(tau[i]) / limits[i];
      sample_worst = std::max(sample_worst, ratio);
      if (ratio > worst) {
        worst = ratio;
        if (joint) *joint = i;
        if (sample) *sample = static_cast<int>(k);
      }
    }
    if (per_sample) per_sample->push_back(sample_worst);
  }
  return worst;
}

JointVector<Panda> panda_q(double a1, double a2, double a3, double a4, double a5, double a6,
                           double a7) {
  JointVector<Panda> q;
  q << a1, a2, a3, a4, a5, a6, a7;
  return q;
}

TEST(TrajectoryScaling, TooFastTrajectoryIsSlowedWithOneJointAtItsLimit) {
  const Panda model;
  const JointVector<Panda> limits = dyngen::effort_limits(model);
  const JointVector<Panda> q0 = panda_q(-1.5, -0.8, 0.5, -2.4, -1.0, 0.8, -1.2);
  const JointVector<Panda> q1 = panda_q(1.6, 0.9, -0.7, -0.6, 1.4, 2.9, 1.5);
  const auto nominal = quintic(model, q0, q1, 0.5, 2001);  // far too fast for 0.5 s
  ASSERT_GT(max_torque_ratio(model, nominal, limits, 1.0), 1.0);

  const TrajectoryScaling scaling = dyngen::scale_trajectory(model, nominal, 0.5);
  ASSERT_TRUE(scaling.feasible);
  EXPECT_TRUE(scaling.gravity_within_limits);
  EXPECT_LT(scaling.c, 1.0);
  EXPECT_EQ(scaling.c_min, 0.0);
  EXPECT_DOUBLE_EQ(scaling.min_duration, 0.5 / scaling.c);

  int joint = -1, sample = -1;
  std::vector<double> per_sample;
  const double worst =
      max_torque_ratio(model, nominal, limits, scaling.c, &joint, &sample, &per_sample);
  std::printf(
      "panda quintic in 0.5 s: c = %.9f, min duration %.6f s, joint %d at its limit at "
      "sample %d (max |tau|/limit = 1 + %.2e)\n",
      scaling.c, scaling.min_duration, joint + 1, sample, worst - 1.0);
  EXPECT_NEAR(worst, 1.0, 1e-9);
  EXPECT_EQ(joint, scaling.limiting_joint);
  EXPECT_EQ(sample, scaling.limiting_sample);
  for (size_t k = 0; k < per_sample.size(); ++k) EXPECT_LE(per_sample[k], 1.0 + 1e-9) << k;
  // c is the fastest: a little faster breaks the limit, a little (or much) slower keeps it.
  EXPECT_GT(max_torque_ratio(model, nominal, limits, scaling.c * 1.001), 1.0);
  EXPECT_LT(max_torque_ratio(model, nominal, limits, scaling.c * 0.999), 1.0);
  EXPECT_LT(max_torque_ratio(model, nominal, limits, scaling.c * 0.1), 1.0);
}

TEST(TrajectoryScaling, FeasibleTrajectoryIsSpedUpToTheSameMinimumDuration) {
  const Panda model;
  const JointVector<Panda> limits = dyngen::effort_limits(model);
  const JointVector<Panda> q0 = panda_q(0.2, -0.3, 0.1, -2.0, 0.3, 1.5, 0.4);
  const JointVector<Panda> q1 = panda_q(0.9, 0.4, -0.5, -1.2, -0.4, 2.2, -0.6);
  // The same path in 10 s and in 4 s: the minimum duration is a property of the path.
  const auto slow = quintic(model, q0, q1, 10.0, 1001);
  const auto faster = quintic(model, q0, q1, 4.0, 1001);
  ASSERT_LT(max_torque_ratio(model, slow, limits, 1.0), 1.0);

  const TrajectoryScaling a = dyngen::scale_trajectory(model, slow, 10.0);
  const TrajectoryScaling b = dyngen::scale_trajectory(model, faster, 4.0);
  ASSERT_TRUE(a.feasible);
  ASSERT_TRUE(b.feasible);
  std::printf(
      "panda quintic: 10 s -> c = %.6f, 4 s -> c = %.6f; minimum durations %.9f s and "
      "%.9f s\n",
      a.c, b.c, a.min_duration, b.min_duration);
  EXPECT_GT(a.c, 1.0);  // speed up
  EXPECT_NEAR(a.min_duration, b.min_duration, 1e-9 * a.min_duration);
  EXPECT_NEAR(a.c / b.c, 10.0 / 4.0, 1e-9);
  EXPECT_NEAR(max_torque_ratio(model, slow, limits, a.c), 1.0, 1e-9);
  // The minimum-duration trajectory itself is feasible with c = 1.
  const auto fastest = quintic(model, q0, q1, a.min_duration, 1001);
  EXPECT_NEAR(max_torque_ratio(model, fastest, limits, 1.0), 1.0, 1e-9);
  EXPECT_NEAR(dyngen::scale_trajectory(model, fastest, a.min_duration).c, 1.0, 1e-9);
}

/// puma560 has viscous and asymmetric Coulomb friction: with include_friction (the default) the
/// limits bound the full torque of the model's inverse dynamics (viscous ~ c, Coulomb constant);
/// with include_friction = false the rigid-body torque only (the book's model, its formula).
TEST(TrajectoryScaling, FrictionIsPartOfTheLimitedTorque) {
  const Puma model;
  Random rng(3);
  JointVector<Puma> q0, q1, limits;
  for (int i = 0; i < 6; ++i) {
    q0[i] = rng.uniform(-1.0, 1.0);
    q1[i] = rng.uniform(-1.0, 1.0);
  }
  limits << 97.6, 186.4, 89.4, 24.2, 20.1, 21.3;  // commonly quoted PUMA 560 peak torques, N m
  const auto nominal = quintic(model, q0, q1, 0.3, 2001);
  const TrajectoryScaling with = dyngen::scale_trajectory(model, nominal, 0.3, limits);
  ASSERT_TRUE(with.feasible);
  std::printf("puma560 with friction: c = %.9f (joint %d), max |tau|/limit = 1 + %.2e\n", with.c,
              with.limiting_joint + 1, max_torque_ratio(model, nominal, limits, with.c) - 1.0);
  std::vector<double> per_sample;
  EXPECT_NEAR(max_torque_ratio(model, nominal, limits, with.c, nullptr, nullptr, &per_sample), 1.0,
              1e-9);
  for (double ratio : per_sample) EXPECT_LE(ratio, 1.0 + 1e-9);

  dyngen::TrajectoryScalingOptions frictionless;
  frictionless.include_friction = false;
  const TrajectoryScaling without =
      dyngen::scale_trajectory(model, nominal, 0.3, limits, frictionless);
  ASSERT_TRUE(without.feasible);
  EXPECT_NE(without.c, with.c);
  // The book's formula, |taubar_s,i| c^2 = |limit_i - g_i| at the limiting sample and joint.
  const TrajectorySample<Puma>& s = nominal[static_cast<size_t>(without.limiting_sample)];
  const int i = without.limiting_joint;
  const double g = dyngen::gravity(model, s.q)[i];
  const double taubar_s =
      (dyngen::mass_matrix(model, s.q) * s.qdd + dyngen::coriolis_vector(model, s.q, s.qd))[i];
  const double bound = taubar_s > 0 ? limits[i] - g : limits[i] + g;
  EXPECT_NEAR(std::abs(taubar_s) * without.c * without.c, bound, 1e-9 * limits[i]);
}

TEST(TrajectoryScaling, GravityBeyondALimitIsInfeasibleForAnyScaling) {
  const Panda model;
  const JointVector<Panda> q0 = panda_q(0.0, 0.8, 0.0, -1.0, 0.0, 1.8, 0.0);
  const JointVector<Panda> q1 = panda_q(0.5, 0.6, 0.2, -1.4, 0.3, 2.0, 0.4);
  const auto nominal = quintic(model, q0, q1, 2.0, 501);
  JointVector<Panda> limits = dyngen::effort_limits(model);
  const double g2 = std::abs(dyngen::gravity(model, q0)[1]);
  ASSERT_GT(g2, 1.0);
  limits[1] = 0.5 * g2;  // joint 2 cannot even hold the start pose

  const TrajectoryScaling scaling = dyngen::scale_trajectory(model, nominal, 2.0, limits);
  EXPECT_FALSE(scaling.feasible);
  EXPECT_FALSE(scaling.gravity_within_limits);
  EXPECT_EQ(scaling.gravity_joint, 1);
  EXPECT_EQ(scaling.c, 0.0);
  EXPECT_EQ(scaling.min_duration, 0.0);
  // Indeed no scaling works: the rest samples at both ends carry g alone.
  for (double c : {0.01, 0.1, 1.0, 10.0, 100.0})
    EXPECT_GT(max_torque_ratio(model, nominal, limits, c), 1.0) << c;
}

/// Gravity beyond a limit where the trajectory accelerates in the direction gravity pulls: only a
/// band [c_min, c] works, fast enough that the dynamic torque offsets gravity there, slow enough
/// for the limit elsewhere; slower scalings (c -> 0, gravity alone) fail. Joint 2 oscillates q2
/// = 1.6 - 0.2 cos(2 pi r): at r = 0 and 1 it is at q2 = 1.4, the arm about horizontal (|g_2|
/// largest), at rest but accelerating downwards (towards +q2).
TEST(TrajectoryScaling, GravityBeyondALimitWhileFallingLeavesABandOfScalings) {
  const Panda model;
  const double w = 2 * dyngen::test::kPi;
  const auto trajectory = [&](double r, JointVector<Panda>& q, JointVector<Panda>& qd,
                              JointVector<Panda>& qdd) {
    q = panda_q(0.0, 1.6 - 0.2 * std::cos(w * r), 0.0, -0.3, 0.0, 1.2, 0.0);
    qd = panda_q(0.0, 0.2 * w * std::sin(w * r), 0.0, 0.0, 0.0, 0.0, 0.0);
    qdd = panda_q(0.0, 0.2 * w * w * std::cos(w * r), 0.0, 0.0, 0.0, 0.0, 0.0);
  };
  const auto nominal = dyngen::sample_trajectory(model, trajectory, 1.0, 2001);
  double g_min = HUGE_VAL, g_max = 0.0;
  for (const auto& s : nominal) {
    const double g2 = std::abs(dyngen::gravity(model, s.q)[1]);
    g_min = std::min(g_min, g2);
    g_max = std::max(g_max, g2);
  }
  JointVector<Panda> limits = JointVector<Panda>::Constant(HUGE_VAL);  // joint 2 only
  // Cannot hold the arm at rest about horizontal; room above the rest (at q2 = 1.8, where the
  // acceleration points upwards) for slow enough scalings.
  limits[1] = g_max - 0.1 * (g_max - g_min);

  const TrajectoryScaling scaling = dyngen::scale_trajectory(model, nominal, 1.0, limits);
  std::printf(
      "panda joint 2 falling through the horizontal: |g2| in [%.3f, %.3f] N m, limit "
      "%.3f: feasible %d, c in [%.6f, %.6f]\n",
      g_min, g_max, limits[1], scaling.feasible, scaling.c_min, scaling.c);
  EXPECT_FALSE(scaling.gravity_within_limits);
  EXPECT_EQ(scaling.gravity_joint, 1);
  ASSERT_TRUE(scaling.feasible);
  EXPECT_GT(scaling.c_min, 0.0);
  EXPECT_LT(scaling.c_min, scaling.c);
  EXPECT_NEAR(max_torque_ratio(model, nominal, limits, scaling.c), 1.0, 1e-9);
  EXPECT_NEAR(max_torque_ratio(model, nominal, limits, scaling.c_min), 1.0, 1e-9);
  EXPECT_LE(max_torque_ratio(model, nominal, limits, std::sqrt(scaling.c * scaling.c_min)),
            1.0 + 1e-9);
  EXPECT_GT(max_torque_ratio(model, nominal, limits, scaling.c_min * 0.99), 1.0);
  EXPECT_GT(max_torque_ratio(model, nominal, limits, scaling.c * 1.01), 1.0);
}

TEST(TrajectoryScaling, StandingStillNeedsNoScalingAndBadInputsThrow) {
  const Panda model;
  const JointVector<Panda> q = panda_q(0.0, 0.3, 0.0, -1.5, 0.0, 1.8, 0.0);
  const auto still = quintic(model, q, q, 1.0, 11);
  const TrajectoryScaling scaling = dyngen::scale_trajectory(model, still, 1.0);
  EXPECT_TRUE(scaling.feasible);
  EXPECT_EQ(scaling.c, HUGE_VAL);
  EXPECT_EQ(scaling.min_duration, 0.0);

  EXPECT_THROW(dyngen::scale_trajectory(model, {}, 1.0), std::invalid_argument);
  EXPECT_THROW(dyngen::scale_trajectory(model, still, 0.0), std::invalid_argument);
  EXPECT_THROW(dyngen::scale_trajectory(model, still, 1.0, JointVector<Panda>::Zero()),
               std::invalid_argument);
}

}  // namespace
