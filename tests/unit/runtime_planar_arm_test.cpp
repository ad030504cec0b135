// The Newton-Euler checker against the closed-form two-link models of Siciliano et al.,
// *Robotics* (planar arm, Sec. 7.3.2; Cartesian arm, Sec. 7.3.1), and the same
// planar arm written in the other frame conventions.
#include <gtest/gtest.h>

#include "dyngen/kinematics.hpp"
#include "dyngen/rnea.hpp"
#include "runtime_test_chains.hpp"

namespace dyngen::test {
namespace {

constexpr int kStates = 200;
constexpr double kTol = 1e-12;

struct State {
  Eigen::Vector2d q, qd, qdd;
};

State random_state(Random& rng) {
  return {Eigen::Vector2d(rng.uniform(-kPi, kPi), rng.uniform(-kPi, kPi)),
          Eigen::Vector2d(rng.uniform(-3, 3), rng.uniform(-3, 3)),
          Eigen::Vector2d(rng.uniform(-5, 5), rng.uniform(-5, 5))};
}

/// Every Newton-Euler quantity of `chain` against the closed form of `p` at `states` states.
void expect_matches_closed_form(const Chain& chain, const PlanarArm& p, Random& rng, int states) {
  for (int k = 0; k < states; ++k) {
    const State s = random_state(rng);
    SCOPED_TRACE(::testing::Message() << "q = " << s.q.transpose() << ", qd = " << s.qd.transpose()
                                      << ", qdd = " << s.qdd.transpose());
    const Eigen::VectorXd tau = inverse_dynamics(chain, s.q, s.qd, s.qdd);
    EXPECT_TRUE(near_relative(tau, p.tau(s.q, s.qd, s.qdd), kTol));
    EXPECT_TRUE(
        near_relative(tau, p.B(s.q) * s.qdd + p.C(s.q, s.qd) * s.qd + p.gravity(s.q), kTol));
    EXPECT_TRUE(near_relative(mass_matrix(chain, s.q), p.B(s.q), kTol));
    EXPECT_TRUE(near_relative(nonlinear_effects(chain, s.q, s.qd),
                              p.C(s.q, s.qd) * s.qd + p.gravity(s.q), kTol));
    EXPECT_TRUE(near_relative(gravity_torque(chain, s.q), p.gravity(s.q), kTol));
  }
}

TEST(RuntimePlanarArm, SeedNumbersMatchLagrangeClosedForm) {
  const PlanarArm p;  // a = 1, l = 0.5, m_l = 50, I_l = 10, k_r = 100, m_m = 5, I_m = 0.01
  Random rng(1);
  expect_matches_closed_form(planar_arm_standard_dh(p), p, rng, kStates);
}

TEST(RuntimePlanarArm, SeedNumbersMatchNewtonEulerWorkedExample) {
  const PlanarArm p;
  const Chain chain = planar_arm_standard_dh(p);
  Random rng(2);
  for (int k = 0; k < kStates; ++k) {
    const State s = random_state(rng);
    EXPECT_TRUE(near_relative(inverse_dynamics(chain, s.q, s.qd, s.qdd),
                              p.tau_newton_euler_example(s.q, s.qd, s.qdd), kTol));
  }
}

TEST(RuntimePlanarArm, SeedClosedFormAtKnownStates) {
  // A few hand-picked states, to pin the conventions (signs of gravity and of h).
  const PlanarArm p;
  const Chain chain = planar_arm_standard_dh(p);
  // At rest, arm stretched along x_0: g1 = (50*0.5 + 5*1 + 50*1 + 50*0.5) g, g2 = 25 g.
  EXPECT_TRUE(near_relative(gravity_torque(chain, Eigen::Vector2d(0, 0)),
                            Eigen::Vector2d(105 * 9.81, 25 * 9.81), kTol));
  // Pointing up (q1 = pi/2): no gravity torque.
  EXPECT_LT(gravity_torque(chain, Eigen::Vector2d(kPi / 2, 0)).norm(), 1e-12);
  // q2 = pi/2, qd = (1, 0): tau_2 = m_l2 a1 l2 s2 qd1^2 = 25 (centrifugal), tau_1 = g-free part 0.
  Chain no_gravity = chain;
  no_gravity.gravity.setZero();
  EXPECT_TRUE(near_relative(inverse_dynamics(no_gravity, Eigen::Vector2d(0, kPi / 2),
                                             Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 0)),
                            Eigen::Vector2d(0, 25), kTol, 1.0));
  // b22 = 10 + 50 * 0.25 + 100^2 * 0.01 = 122.5.
  EXPECT_NEAR(mass_matrix(chain, Eigen::Vector2d(0.3, -1.1))(1, 1), 122.5, 1e-12);
}

TEST(RuntimePlanarArm, RandomParametersMatchLagrangeClosedForm) {
  Random rng(3);
  for (int set = 0; set < 25; ++set) {
    const PlanarArm p = PlanarArm::random(rng);
    SCOPED_TRACE(::testing::Message() << "parameter set " << set);
    expect_matches_closed_form(planar_arm_standard_dh(p), p, rng, 8);
    // Quantities the planar dynamics cannot see must not change anything.
    expect_matches_closed_form(planar_arm_standard_dh(p, &rng), p, rng, 8);
    EXPECT_TRUE(near_relative(
        inverse_dynamics(planar_arm_standard_dh(p), Eigen::Vector2d(0.4, 1.2),
                         Eigen::Vector2d(-0.7, 2.1), Eigen::Vector2d(1.5, -0.3)),
        p.tau_newton_euler_example(Eigen::Vector2d(0.4, 1.2), Eigen::Vector2d(-0.7, 2.1),
                                   Eigen::Vector2d(1.5, -0.3)),
        kTol));
  }
}

TEST(RuntimePlanarArm, ModifiedDhGivesTheSameTorques) {
  Random rng(4);
  const PlanarArm seed;
  expect_matches_closed_form(planar_arm_modified_dh(seed), seed, rng, kStates);
  for (int set = 0; set < 25; ++set) {
    const PlanarArm p = PlanarArm::random(rng);
    expect_matches_closed_form(planar_arm_modified_dh(p), p, rng, 8);
  }
}

TEST(RuntimePlanarArm, UrdfStyleJointsGiveTheSameTorques) {
  Random rng(5);
  const PlanarArm seed;
  expect_matches_closed_form(planar_arm_urdf(seed), seed, rng, kStates);
  for (int set = 0; set < 25; ++set) {
    const PlanarArm p = PlanarArm::random(rng);
    expect_matches_closed_form(planar_arm_urdf(p), p, rng, 8);
  }
}

TEST(RuntimePlanarArm, ConventionsAgreeOnKinematics) {
  const PlanarArm p;
  const Chain dh = planar_arm_standard_dh(p);
  const Chain mdh = planar_arm_modified_dh(p);
  const Chain urdf = planar_arm_urdf(p);
  Random rng(6);
  for (int k = 0; k < 20; ++k) {
    const Eigen::Vector2d q(rng.uniform(-kPi, kPi), rng.uniform(-kPi, kPi));
    const Eigen::Vector3d tip(std::cos(q[0]) + std::cos(q[0] + q[1]),
                              std::sin(q[0]) + std::sin(q[0] + q[1]), 0);
    EXPECT_TRUE(near_relative(forward_kinematics(dh, q).translation(), tip, kTol, 1.0));
    EXPECT_TRUE(near_relative(forward_kinematics(mdh, q).translation(), tip, kTol, 1.0));
    EXPECT_TRUE(near_relative(Eigen::Vector2d(forward_kinematics(urdf, q).translation().head<2>()),
                              Eigen::Vector2d(tip.head<2>()), kTol, 1.0));
    EXPECT_TRUE(near_relative(geometric_jacobian(mdh, q), geometric_jacobian(dh, q), kTol));
    EXPECT_TRUE(near_relative(geometric_jacobian(urdf, q), geometric_jacobian(dh, q), kTol));
  }
}

TEST(RuntimePlanarArm, RandomReframingsGiveTheSameTorques) {
  // Link frames anywhere (origins off the joint axes, post != I and pre != I together), and
  // URDF-style frames (post = I) with arbitrary joint-frame orientations.
  Random rng(7);
  for (int set = 0; set < 25; ++set) {
    const PlanarArm p = PlanarArm::random(rng);
    const Chain dh = planar_arm_standard_dh(p);
    const Chain general = reframe(dh, rng, false);
    const Chain urdf = reframe(planar_arm_modified_dh(p), rng, true);
    expect_matches_closed_form(general, p, rng, 8);
    expect_matches_closed_form(urdf, p, rng, 8);
    expect_matches_closed_form(reframe(general, rng, true), p, rng, 8);
  }
}

TEST(RuntimeCartesianArm, MatchesClosedForm) {
  Random rng(8);
  for (int set = 0; set < 25; ++set) {
    const CartesianArm p = set == 0 ? CartesianArm{} : CartesianArm::random(rng);
    const Chain chain = cartesian_arm(p, rng);
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector2d q = rng.vector(2, 1.0), qd = rng.vector(2, 2.0),
                            qdd = rng.vector(2, 4.0);
      EXPECT_TRUE(near_relative(mass_matrix(chain, q), p.B(), kTol));
      EXPECT_TRUE(near_relative(gravity_torque(chain, q), p.gravity(), kTol));
      // No rotation anywhere: C = 0, tau = B qdd + g (Sec. 7.3.1).
      EXPECT_TRUE(
          near_relative(inverse_dynamics(chain, q, qd, qdd), p.B() * qdd + p.gravity(), kTol));
      const Eigen::Vector3d tip = forward_kinematics(chain, q).translation();
      EXPECT_TRUE(near_relative(tip, Eigen::Vector3d(q[1], 0, q[0]), kTol, 1.0));
    }
  }
}

}  // namespace
}  // namespace dyngen::test
