// The Newton-Euler checker on random spatial chains (general joints, prismatic joints, motors
// with off-axis rotors) against an independent derivation: the Lagrange equations
// (Siciliano et al., *Robotics*, Sec. 7.1)
//   tau_i = d/dt (dT/dqd_i) - dT/dq_i + dU/dq_i
// evaluated by finite differences of kinetic_energy() and potential_energy(), which are computed
// body by body from link and rotor velocities, not from B(q).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <functional>

#include "dyngen/kinematics.hpp"
#include "dyngen/rnea.hpp"
#include "runtime_test_chains.hpp"

namespace dyngen::test {
namespace {

/// Joint patterns of the random chains: both kinds, prismatic first, last and in a row.
const char* const kPatterns[] = {"RRRRRR", "PRRPRR", "RPRPRP", "PPRRRP", "RRPPP", "PRP", "P", "R"};

/// Fourth-order central difference of f at 0: (f(-2h) - 8 f(-h) + 8 f(h) - f(2h)) / (12 h).
double derivative(const std::function<double(double)>& f, double h) {
  return (f(-2 * h) - 8 * f(-h) + 8 * f(h) - f(2 * h)) / (12 * h);
}

/// The Lagrange equations by finite differences along the trajectory
/// q(t) = q + t qd + t^2/2 qdd, qd(t) = qd + t qdd through (q, qd, qdd) at t = 0.
Eigen::VectorXd lagrange_torques(const Chain& chain, const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  const int n = chain.dof();
  constexpr double kStep = 1e-3;
  Eigen::VectorXd tau(n);
  for (int i = 0; i < n; ++i) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, i);
    // dT/dqd_i: T is quadratic in qd, so a central difference is exact for any step.
    const auto dT_dqd = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd& vv) {
      return (kinetic_energy(chain, qq, vv + e) - kinetic_energy(chain, qq, vv - e)) / 2.0;
    };
    const double ddt_dT_dqd = derivative(
        [&](double t) { return dT_dqd(q + t * qd + 0.5 * t * t * qdd, qd + t * qdd); }, kStep);
    const double dT_dq =
        derivative([&](double t) { return kinetic_energy(chain, q + t * e, qd); }, kStep);
    const double dU_dq =
        derivative([&](double t) { return potential_energy(chain, q + t * e); }, kStep);
    tau[i] = ddt_dT_dqd - dT_dq + dU_dq;
  }
  return tau;
}

InverseDynamicsOptions without_friction() {
  InverseDynamicsOptions options;
  options.include_friction = false;
  return options;
}

TEST(RuntimeLagrange, InverseDynamicsMatchesLagrangeByFiniteDifferences) {
  Random rng(11);
  for (const char* pattern : kPatterns) {
    for (int k = 0; k < 6; ++k) {
      const Chain chain = random_chain(rng, pattern);
      const Eigen::VectorXd q = random_q(chain, rng), qd = rng.vector(chain.dof(), 2.0),
                            qdd = rng.vector(chain.dof(), 3.0);
      SCOPED_TRACE(::testing::Message() << pattern << " #" << k);
      EXPECT_TRUE(near_relative(inverse_dynamics(chain, q, qd, qdd, without_friction()),
                                lagrange_torques(chain, q, qd, qdd), 1e-9));
    }
  }
}

TEST(RuntimeLagrange, ReframedChainsAreStillLagrangian) {
  // Re-framing changes every pre/post/axis/COM; the energies and the torques must not change.
  Random rng(12);
  for (const char* pattern : kPatterns) {
    const Chain chain = random_chain(rng, pattern);
    for (const bool urdf : {false, true}) {
      const Chain other = reframe(chain, rng, urdf);
      const Eigen::VectorXd q = random_q(chain, rng), qd = rng.vector(chain.dof(), 2.0),
                            qdd = rng.vector(chain.dof(), 3.0);
      SCOPED_TRACE(::testing::Message() << pattern << (urdf ? " urdf" : " general"));
      EXPECT_TRUE(near_relative(kinetic_energy(other, q, qd), kinetic_energy(chain, q, qd), 1e-12));
      // U is defined up to a constant, which moving the base origin changes.
      const Eigen::VectorXd q2 = random_q(chain, rng);
      EXPECT_TRUE(near_relative(potential_energy(other, q) - potential_energy(other, q2),
                                potential_energy(chain, q) - potential_energy(chain, q2), 1e-11,
                                1.0));
      EXPECT_TRUE(near_relative(inverse_dynamics(other, q, qd, qdd),
                                inverse_dynamics(chain, q, qd, qdd), 1e-12));
      EXPECT_TRUE(near_relative(mass_matrix(other, q), mass_matrix(chain, q), 1e-12));
    }
  }
}

TEST(RuntimeLagrange, MassMatrixIsTheKineticEnergyForm) {
  // T = 1/2 qd^T B(q) qd, with T from link and rotor velocities (Sec. 7.1.1):
  // checks every entry of B, including the rotor couplings.
  Random rng(13);
  for (const char* pattern : kPatterns) {
    for (int k = 0; k < 10; ++k) {
      const Chain chain = random_chain(rng, pattern);
      const Eigen::VectorXd q = random_q(chain, rng);
      const Eigen::MatrixXd b = mass_matrix(chain, q);
      for (int r = 0; r < 3; ++r) {
        const Eigen::VectorXd qd = rng.vector(chain.dof(), 2.0);
        EXPECT_TRUE(near_relative(0.5 * qd.dot(b * qd), kinetic_energy(chain, q, qd), 1e-12));
      }
    }
  }
}

TEST(RuntimeLagrange, MassMatrixIsSymmetricPositiveDefinite) {
  Random rng(14);
  for (const char* pattern : kPatterns) {
    for (int k = 0; k < 10; ++k) {
      const Chain chain = random_chain(rng, pattern);
      const Eigen::MatrixXd b = mass_matrix(chain, random_q(chain, rng));
      EXPECT_TRUE(near_relative(b, Eigen::MatrixXd(b.transpose()), 1e-13));
      const Eigen::MatrixXd sym = 0.5 * (b + b.transpose());
      EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(sym).info(), Eigen::Success);
      EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(sym).eigenvalues().minCoeff(), 0.0);
    }
  }
}

TEST(RuntimeLagrange, GravityIsThePotentialGradient) {
  // g(q) = (dU/dq)^T (Secs. 7.1.2, 7.1.3: U -> g_i).
  Random rng(15);
  for (const char* pattern : kPatterns) {
    const Chain chain = random_chain(rng, pattern);
    const Eigen::VectorXd q = random_q(chain, rng);
    Eigen::VectorXd gradient(chain.dof());
    for (int i = 0; i < chain.dof(); ++i) {
      const Eigen::VectorXd e = Eigen::VectorXd::Unit(chain.dof(), i);
      gradient[i] = derivative([&](double t) { return potential_energy(chain, q + t * e); }, 1e-3);
    }
    EXPECT_TRUE(near_relative(gravity_torque(chain, q), gradient, 1e-9));
  }
}

TEST(RuntimeLagrange, DecompositionIsConsistent) {
  // tau = B qdd + n(q, qd) + tau_f; n(q, 0) = g(q); without gravity n(q, qd) is the pure
  // velocity term, quadratic in qd.
  Random rng(16);
  for (const char* pattern : kPatterns) {
    const Chain chain = random_chain(rng, pattern);
    const int n = chain.dof();
    const Eigen::VectorXd q = random_q(chain, rng), qd = rng.vector(n, 2.0),
                          qdd = rng.vector(n, 3.0);
    const Eigen::VectorXd full = inverse_dynamics(chain, q, qd, qdd);
    const Eigen::VectorXd nle = nonlinear_effects(chain, q, qd);
    EXPECT_TRUE(
        near_relative(full, mass_matrix(chain, q) * qdd + nle + friction_torque(chain, qd), 1e-12));
    EXPECT_TRUE(near_relative(nonlinear_effects(chain, q, Eigen::VectorXd::Zero(n)),
                              gravity_torque(chain, q), 1e-12, 1.0));
    EXPECT_TRUE(near_relative(full - friction_torque(chain, qd),
                              inverse_dynamics(chain, q, qd, qdd, without_friction()), 1e-12));
    InverseDynamicsOptions no_gravity = without_friction();
    no_gravity.include_gravity = false;
    const Eigen::VectorXd velocity_term = nle - gravity_torque(chain, q);
    EXPECT_TRUE(near_relative(inverse_dynamics(chain, q, qd, Eigen::VectorXd::Zero(n), no_gravity),
                              velocity_term, 1e-10, 1.0));
    EXPECT_TRUE(
        near_relative(inverse_dynamics(chain, q, 2.0 * qd, Eigen::VectorXd::Zero(n), no_gravity),
                      4.0 * velocity_term, 1e-10, 1.0));
  }
}

TEST(RuntimeLagrange, ToolWrenchAddsJacobianTranspose) {
  // tau(h_e) - tau(0) = J^T(q) h_e, J the geometric Jacobian (kinematics.cpp, an independent code
  // path), h_e = [f; mu] exerted by the tool on the environment, mu about the tool origin.
  Random rng(17);
  for (const char* pattern : kPatterns) {
    const Chain chain = random_chain(rng, pattern);
    const int n = chain.dof();
    const Eigen::VectorXd q = random_q(chain, rng), qd = rng.vector(n, 2.0),
                          qdd = rng.vector(n, 3.0);
    Eigen::Matrix<double, 6, 1> h;
    h << rng.vector(20.0), rng.vector(5.0);
    const Eigen::VectorXd free = inverse_dynamics(chain, q, qd, qdd);
    const Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian = geometric_jacobian(chain, q);

    InverseDynamicsOptions base;
    base.tool_wrench = h;
    base.wrench_frame = WrenchFrame::kBase;
    EXPECT_TRUE(near_relative(inverse_dynamics(chain, q, qd, qdd, base) - free,
                              jacobian.transpose() * h, 1e-11));

    InverseDynamicsOptions tool;
    tool.tool_wrench = h;
    tool.wrench_frame = WrenchFrame::kTool;
    const Eigen::Matrix3d r = forward_kinematics(chain, q).linear();
    Eigen::Matrix<double, 6, 1> h_base;
    h_base << r * h.head<3>(), r * h.tail<3>();
    EXPECT_TRUE(near_relative(inverse_dynamics(chain, q, qd, qdd, tool) - free,
                              jacobian.transpose() * h_base, 1e-11));
  }
}

TEST(RuntimeLagrange, RotorOnTheBaseOnlySpins) {
  // A single revolute joint about the vertical with its rotor on the base, anywhere and about the
  // joint axis: tau = (I_zz about the axis + k_r^2 I_m) qdd (the introductory example of
  // Sec. 7.1, (I + I_m k_r^2) thetadd, no gravity torque about a vertical axis).
  Chain chain;
  chain.gravity = Eigen::Vector3d(0, 0, -9.81);
  ChainJoint j;
  j.mass = 2.0;
  j.com = Eigen::Vector3d(0.3, 0, 0.1);
  j.inertia = Eigen::Vector3d(0.01, 0.02, 0.03).asDiagonal();
  j.rotor.gear_ratio = -40;
  j.rotor.inertia = 2e-3;
  j.rotor.mass = 7;
  j.rotor.transverse_inertia = 0.5;
  j.rotor.position = Eigen::Vector3d(1, 2, 3);
  chain.joints.push_back(j);
  const double inertia = 0.03 + 2.0 * 0.3 * 0.3 + 40.0 * 40.0 * 2e-3;
  for (const double qdd : {-2.0, 0.5, 3.0}) {
    const Eigen::VectorXd tau =
        inverse_dynamics(chain, Eigen::VectorXd::Constant(1, 0.7),
                         Eigen::VectorXd::Constant(1, 1.3), Eigen::VectorXd::Constant(1, qdd));
    EXPECT_NEAR(tau[0], inertia * qdd, 1e-12);
  }
}

TEST(RuntimeLagrange, TiltedRotorClosedForm) {
  // Link 1 turns about z_0; the rotor of joint 2 sits on link 1 at (r, 0, h), spinning about
  // u = (0, sin b, cos b) (frame 1), tilted by b from the link's rotation axis; link 2 is massless.
  // With I_rotor = I_t (1 - u u^T) + I_m u u^T and omega_m2 = qd_1 z + k_r2 qd_2 u:
  //   b11 = I_1zz + m_1 c^2 + k_r1^2 I_m1 + m_m2 r^2 + I_t2 sin^2 b + I_m2 cos^2 b,
  //   b12 = k_r2 I_m2 cos b,  b22 = k_r2^2 I_m2.
  const double c = 0.4, r = 0.7, h = 0.2, b = 0.6, m1 = 3, i1 = 0.2, kr1 = 30, im1 = 1e-3,
               kr2 = -45, im2 = 2e-3, it2 = 0.05, mm2 = 1.5;
  Chain chain;
  chain.gravity.setZero();
  ChainJoint j1;
  j1.mass = m1;
  j1.com = Eigen::Vector3d(c, 0, 0);
  j1.inertia = Eigen::Vector3d(0.1, 0.15, i1).asDiagonal();
  j1.rotor.gear_ratio = kr1;
  j1.rotor.inertia = im1;
  j1.rotor.transverse_inertia = 0.3;  // on the base, about z_0: invisible
  j1.rotor.mass = 2;
  chain.joints.push_back(j1);
  ChainJoint j2;
  j2.pre = translation(r, 0, h) *
           rotation(Eigen::AngleAxisd(-b, Eigen::Vector3d::UnitX()).toRotationMatrix());
  j2.mass = 0;
  j2.rotor.gear_ratio = kr2;
  j2.rotor.inertia = im2;
  j2.rotor.transverse_inertia = it2;
  j2.rotor.mass = mm2;
  j2.rotor.position = Eigen::Vector3d(r, 0, h);
  j2.rotor.axis = Eigen::Vector3d(0, std::sin(b), std::cos(b));
  chain.joints.push_back(j2);

  Eigen::Matrix2d expected;
  expected(0, 0) = i1 + m1 * c * c + kr1 * kr1 * im1 + mm2 * r * r +
                   it2 * std::sin(b) * std::sin(b) + im2 * std::cos(b) * std::cos(b);
  expected(0, 1) = expected(1, 0) = kr2 * im2 * std::cos(b);
  expected(1, 1) = kr2 * kr2 * im2;
  Random rng(18);
  for (int k = 0; k < 10; ++k) {
    const Eigen::VectorXd q = rng.vector(2, kPi), qd = rng.vector(2, 2.0);
    EXPECT_TRUE(near_relative(mass_matrix(chain, q), expected, 1e-13));
    EXPECT_TRUE(near_relative(kinetic_energy(chain, q, qd), 0.5 * qd.dot(expected * qd), 1e-13));
    // Constant B and no gravity: tau = B qdd, whatever qd.
    const Eigen::VectorXd qdd = rng.vector(2, 3.0);
    EXPECT_TRUE(near_relative(inverse_dynamics(chain, q, qd, qdd), expected * qdd, 1e-12));
  }
}

}  // namespace
}  // namespace dyngen::test
