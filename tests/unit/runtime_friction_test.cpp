// Friction (Siciliano et al., *Robotics*, Sec. 7.1.3: F_v qd + f_s(qd)), the options of
// inverse_dynamics, and argument checking.
#include <gtest/gtest.h>

#include <stdexcept>

#include "dyngen/rnea.hpp"
#include "runtime_test_chains.hpp"

namespace dyngen::test {
namespace {

Chain friction_chain() {
  Chain chain = planar_arm_standard_dh(PlanarArm{});
  chain.joints[0].viscous = 0.8;
  chain.joints[0].coulomb_positive = 0.395;
  chain.joints[0].coulomb_negative = -0.435;
  chain.joints[1].viscous = 0.0;
  chain.joints[1].coulomb_positive = 0.2;
  chain.joints[1].coulomb_negative = -0.2;
  return chain;
}

TEST(RuntimeFriction, SignCases) {
  const Chain chain = friction_chain();
  EXPECT_TRUE(near_relative(friction_torque(chain, Eigen::Vector2d(2.0, 3.0)),
                            Eigen::Vector2d(0.8 * 2.0 + 0.395, 0.2), 1e-15));
  EXPECT_TRUE(near_relative(friction_torque(chain, Eigen::Vector2d(-2.0, -3.0)),
                            Eigen::Vector2d(-0.8 * 2.0 - 0.435, -0.2), 1e-15));
  // qd = 0 exactly: no Coulomb term, whatever its sign convention.
  EXPECT_EQ(friction_torque(chain, Eigen::Vector2d(0.0, 0.0)), Eigen::Vector2d(0.0, 0.0));
  EXPECT_EQ(friction_torque(chain, Eigen::Vector2d(-0.0, 0.0)), Eigen::Vector2d(0.0, 0.0));
  // Mixed, tiny velocities: the Coulomb term switches by sign alone.
  EXPECT_TRUE(near_relative(friction_torque(chain, Eigen::Vector2d(1e-300, -1e-300)),
                            Eigen::Vector2d(0.395, -0.2), 1e-15));
}

TEST(RuntimeFriction, InverseDynamicsAddsFrictionOnlyWhenAsked) {
  const Chain chain = friction_chain();
  const PlanarArm p;
  Random rng(31);
  for (int k = 0; k < 20; ++k) {
    const Eigen::Vector2d q = rng.vector(2, kPi), qd = rng.vector(2, 2.0), qdd = rng.vector(2, 3.0);
    const Eigen::Vector2d rigid = p.tau(q, qd, qdd);
    EXPECT_TRUE(near_relative(inverse_dynamics(chain, q, qd, qdd),
                              rigid + friction_torque(chain, qd), 1e-12));
    InverseDynamicsOptions options;
    options.include_friction = false;
    EXPECT_TRUE(near_relative(inverse_dynamics(chain, q, qd, qdd, options), rigid, 1e-12));
    // Friction never enters B, n or g.
    EXPECT_TRUE(near_relative(mass_matrix(chain, q), p.B(q), 1e-12));
    EXPECT_TRUE(
        near_relative(nonlinear_effects(chain, q, qd), p.C(q, qd) * qd + p.gravity(q), 1e-12));
    // Without gravity: tau = B qdd + C qd.
    options.include_gravity = false;
    EXPECT_TRUE(near_relative(inverse_dynamics(chain, q, qd, qdd, options),
                              p.B(q) * qdd + p.C(q, qd) * qd, 1e-12));
  }
  // At rest: only gravity, no Coulomb torque.
  EXPECT_TRUE(near_relative(inverse_dynamics(chain, Eigen::Vector2d(0.3, 0.4),
                                             Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()),
                            p.gravity(Eigen::Vector2d(0.3, 0.4)), 1e-12));
}

TEST(RuntimeFriction, SizeMismatchesThrow) {
  const Chain chain = friction_chain();
  const Eigen::VectorXd two = Eigen::VectorXd::Zero(2), three = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(inverse_dynamics(chain, three, two, two), std::invalid_argument);
  EXPECT_THROW(inverse_dynamics(chain, two, three, two), std::invalid_argument);
  EXPECT_THROW(inverse_dynamics(chain, two, two, three), std::invalid_argument);
  EXPECT_THROW(mass_matrix(chain, three), std::invalid_argument);
  EXPECT_THROW(nonlinear_effects(chain, two, three), std::invalid_argument);
  EXPECT_THROW(gravity_torque(chain, three), std::invalid_argument);
  EXPECT_THROW(friction_torque(chain, three), std::invalid_argument);
}

TEST(RuntimeFriction, EmptyChain) {
  const Chain chain;
  const Eigen::VectorXd none(0);
  EXPECT_EQ(inverse_dynamics(chain, none, none, none).size(), 0);
  EXPECT_EQ(mass_matrix(chain, none).size(), 0);
}

}  // namespace
}  // namespace dyngen::test
