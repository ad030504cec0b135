// The generated derivatives (inverse_dynamics_derivatives, forward_dynamics_derivatives,
// jacobian_dot) against the generated functions themselves: forward-mode dual
// numbers through the scalar-templated header (exact to rounding: relative 1e-10) and central
// finite differences (relative 1e-7). Only generated functions are involved, so the same checks
// run on the coupled robots' reduced models (linked into both kinds of executables).
#include <gtest/gtest.h>

#include "generated_model_fixture.hpp"

namespace {

using namespace dyngen_test_checks;  // NOLINT(build/namespaces)

constexpr double kDualTolerance = 1e-10;
constexpr double kDifferenceTolerance = 1e-7;
// Five-point central differences, (8 (f(x + h) - f(x - h)) - (f(x + 2h) - f(x - 2h))) / 12h:
// truncation ~ h^4 |f^(5)| / 30, rounding ~ eps |f| / h. With h = 1e-3 both stay far below the
// tolerance, also for the forward dynamics, whose rounding B's condition number (up to 1e5 on the
// sample arms) multiplies.
constexpr double kStep = 1e-3;

/// d f(x + t e) / dt at t = 0 by the five-point stencil.
template <class F>
Vector difference(const F& f, const Vector& e) {
  const Vector h = kStep * e;
  return (8 * (f(h) - f(-h)) - (f(2 * h) - f(-2 * h))) / (12 * kStep);
}

constexpr int kDerivativeStates = 20;

class Derivatives : public GeneratedModelAlone {
 protected:
  /// A random state whose joint rates keep 0.1 rad/s (or m/s) from zero, where the Coulomb torque
  /// jumps: the differences' steps never cross it.
  void random_state(Vector& q, Vector& qd, Vector& qdd) {
    GeneratedModelAlone::random_state(q, qd, qdd);
    for (int i = 0; i < n_; ++i)
      if (std::abs(qd[i]) < 0.1) qd[i] = qd[i] < 0 ? -0.1 : 0.1;
  }
  Vector unit(int j) const { return Vector::Unit(n_, j); }
  Vector zero() const { return Vector::Zero(n_); }
  /// Column j of d tau/dq (angle) or d tau/dqd (rate) through dual numbers.
  Vector dual_torque_column(const Vector& q, const Vector& qd, const Vector& qdd, bool angle,
                            int j) const {
    Vector tau = vector(), dtau = vector();
    const Vector dq = angle ? unit(j) : zero(), dqd = angle ? zero() : unit(j);
    model().inverse_dynamics_dual(q.data(), qd.data(), qdd.data(), dq.data(), dqd.data(),
                                  tau.data(), dtau.data());
    return dtau;
  }
  Vector torque(const Vector& q, const Vector& qd, const Vector& qdd) const {
    Vector tau = vector();
    model().inverse_dynamics(q.data(), qd.data(), qdd.data(), tau.data());
    return tau;
  }
  Vector acceleration(const Vector& q, const Vector& qd, const Vector& tau) const {
    Vector qdd = vector();
    model().forward_dynamics(q.data(), qd.data(), tau.data(), qdd.data());
    return qdd;
  }
  /// Column j of dqdd/dx, x = q, qd or tau (which = 0, 1, 2), through dual numbers.
  Vector dual_acceleration_column(const Vector& q, const Vector& qd, const Vector& tau, int which,
                                  int j) const {
    Vector qdd = vector(), dqdd = vector();
    const Vector dq = which == 0 ? unit(j) : zero(), dqd = which == 1 ? unit(j) : zero(),
                 dtau = which == 2 ? unit(j) : zero();
    model().forward_dynamics_dual(q.data(), qd.data(), tau.data(), dq.data(), dqd.data(),
                                  dtau.data(), qdd.data(), dqdd.data());
    return dqdd;
  }
};

TEST_F_IF(model().inverse_dynamics_derivatives != nullptr, Derivatives,
          InverseDynamicsDerivativesMatchDualNumbersAndDifferences) {
  for (int s = 0; s < kDerivativeStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    Matrix by_angle = matrix(), by_rate = matrix();
    model().inverse_dynamics_derivatives(q.data(), qd.data(), qdd.data(), by_angle.data(),
                                         by_rate.data());
    Matrix dual_angle = matrix(), dual_rate = matrix(), fd_angle = matrix(), fd_rate = matrix();
    for (int j = 0; j < n_; ++j) {
      dual_angle.col(j) = dual_torque_column(q, qd, qdd, true, j);
      dual_rate.col(j) = dual_torque_column(q, qd, qdd, false, j);
      fd_angle.col(j) =
          difference([&](const Vector& h) { return torque(q + h, qd, qdd); }, unit(j));
      fd_rate.col(j) = difference([&](const Vector& h) { return torque(q, qd + h, qdd); }, unit(j));
    }
    EXPECT_TRUE(close(by_angle, dual_angle, kDualTolerance)) << "dtau/dq, state " << s;
    EXPECT_TRUE(close(by_rate, dual_rate, kDualTolerance)) << "dtau/dqd, state " << s;
    EXPECT_TRUE(close(by_angle, fd_angle, kDifferenceTolerance)) << "dtau/dq, state " << s;
    EXPECT_TRUE(close(by_rate, fd_rate, kDifferenceTolerance)) << "dtau/dqd, state " << s;
  }
}

TEST_F_IF(model().forward_dynamics_derivatives != nullptr && model().forward_dynamics_dual,
          Derivatives, ForwardDynamicsDerivativesMatchDualNumbersAndDifferences) {
  for (int s = 0; s < kDerivativeStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    const Vector tau = random_torques();
    Matrix by_angle = matrix(), by_rate = matrix(), by_torque = matrix();
    model().forward_dynamics_derivatives(q.data(), qd.data(), tau.data(), by_angle.data(),
                                         by_rate.data(), by_torque.data());
    Matrix dual[3] = {matrix(), matrix(), matrix()}, fd[3] = {matrix(), matrix(), matrix()};
    for (int j = 0; j < n_; ++j) {
      for (int which = 0; which < 3; ++which)
        dual[which].col(j) = dual_acceleration_column(q, qd, tau, which, j);
      fd[0].col(j) =
          difference([&](const Vector& h) { return acceleration(q + h, qd, tau); }, unit(j));
      fd[1].col(j) =
          difference([&](const Vector& h) { return acceleration(q, qd + h, tau); }, unit(j));
      fd[2].col(j) =
          difference([&](const Vector& h) { return acceleration(q, qd, tau + h); }, unit(j));
    }
    const Matrix* generated[3] = {&by_angle, &by_rate, &by_torque};
    for (int which = 0; which < 3; ++which) {
      EXPECT_TRUE(close(*generated[which], dual[which], kDualTolerance)) << "dqdd/d"
                                                                         << (which == 0   ? "q"
                                                                             : which == 1 ? "qd"
                                                                                          : "tau")
                                                                         << ", state " << s;
      EXPECT_TRUE(close(*generated[which], fd[which], kDifferenceTolerance))
          << "dqdd/d"
          << (which == 0   ? "q"
              : which == 1 ? "qd"
                           : "tau")
          << ", state " << s;
    }
    if (model().inverse_mass_matrix) {  // dqdd/dtau = B^-1
      Matrix binv = matrix();
      model().inverse_mass_matrix(q.data(), binv.data());
      EXPECT_TRUE(close(by_torque, binv)) << "state " << s;
    }
  }
}

TEST_F_IF(model().jacobian_dot != nullptr, Derivatives,
          JacobianDotIsTheDerivativeOfTheJacobianAlongAnyVector) {
  for (int s = 0; s < kDerivativeStates; ++s) {
    Vector q, v, unused;
    random_state(q, v, unused);  // v: any direction, not only a joint velocity
    Jacobian generated(6, n_), jacobian(6, n_), dual(6, n_);
    model().jacobian_dot(q.data(), v.data(), generated.data());
    model().jacobian_dual(q.data(), v.data(), jacobian.data(), dual.data());
    const auto flat = [&](const Vector& h) {
      Jacobian j(6, n_);
      const Vector at = q + h;
      model().jacobian(at.data(), j.data());
      return Vector(Eigen::Map<const Vector>(j.data(), 6 * n_));
    };
    const Vector fd = difference(flat, v);
    EXPECT_TRUE(close(generated, dual, kDualTolerance)) << "state " << s;
    EXPECT_TRUE(close(Eigen::Map<const Vector>(generated.data(), 6 * n_), fd, kDifferenceTolerance))
        << "state " << s;
    // Jdot qd with qd = v: jacobian_dot_qd.
    Vector jdot_qd(6);
    model().jacobian_dot_qd(q.data(), v.data(), jdot_qd.data());
    EXPECT_TRUE(close(Vector(generated * v), jdot_qd)) << "state " << s;
  }
}

}  // namespace
