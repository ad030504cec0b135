// The controller functions of one generated model (emit/controller_functions.cpp): forward
// dynamics, B^-1, the factor B = L^T D L and its solve, against the runtime's Newton-Euler of the
// robot file (GeneratedModel) and against the model's own B and h through Eigen's Cholesky
// factorisation (the runtime's forward dynamics before these were generated).
#include <gtest/gtest.h>

#include "dyngen/forward_dynamics.hpp"
#include "generated_model_fixture.hpp"

namespace {

using namespace dyngen_test_checks;  // NOLINT(build/namespaces)

Vector forward_dynamics(const Vector& q, const Vector& qd, const Vector& tau) {
  Vector qdd(q.size());
  model().forward_dynamics(q.data(), qd.data(), tau.data(), qdd.data());
  return qdd;
}

// forward_dynamics inverts the runtime's Newton-Euler: FD(q, qd, ID(q, qd, qdd)) = qdd, friction
// and rotors included.
TEST_F_IF(model().forward_dynamics != nullptr, GeneratedModel, ForwardDynamicsInvertsNewtonEuler) {
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    const Vector tau = dyngen::inverse_dynamics(chain_, q, qd, qdd);
    EXPECT_TRUE(close(forward_dynamics(q, qd, tau), qdd, 1e-9)) << "state " << s;
  }
}

// ... and equals the LLT path on the generated B and h: B^-1 (tau - h), at random torques.
TEST_F_IF(model().forward_dynamics != nullptr, GeneratedModelAlone,
          ForwardDynamicsIsTheCholeskySolveOnBAndH) {
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    const Vector tau = random_torques();
    Vector h = vector();
    model().nonlinear_effects(q.data(), qd.data(), h.data());
    const Vector expected = Eigen::MatrixXd(mass_matrix(q)).llt().solve(tau - h);
    EXPECT_TRUE(close(forward_dynamics(q, qd, tau), expected)) << "state " << s;
  }
}

TEST_F_IF(model().inverse_mass_matrix != nullptr, GeneratedModelAlone,
          InverseMassMatrixTimesMassMatrixIsIdentity) {
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    Matrix binv = matrix();
    model().inverse_mass_matrix(q.data(), binv.data());
    const Matrix b = mass_matrix(q);
    EXPECT_TRUE(close(Matrix(b * binv), Matrix(Matrix::Identity(n_, n_)))) << "state " << s;
    EXPECT_TRUE(close(Matrix(binv.transpose()), binv, 1e-14)) << "state " << s;
  }
}

// B = L^T D L with L unit lower triangular, zero where joint j does not move joint i's link (no
// fill-in on a tree), D > 0; mass_matrix_solve(L, D, b) = B^-1 b.
TEST_F_IF(model().mass_matrix_factor != nullptr, GeneratedModelAlone,
          MassMatrixFactorIsLTransposeDLWithTheTreesZeros) {
  const auto moves = [](int j, int i) {  // joint j is i or one of its ancestors
    for (int k = i; k >= 0; k = model().parent[k])
      if (k == j) return true;
    return false;
  };
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    Matrix l = matrix();
    Vector d = vector();
    model().mass_matrix_factor(q.data(), l.data(), d.data());
    const Matrix b = mass_matrix(q);
    EXPECT_TRUE(close(Matrix(l.transpose() * d.asDiagonal() * l), b)) << "state " << s;
    EXPECT_GT(d.minCoeff(), 0.0) << "state " << s;
    for (int i = 0; i < n_; ++i)
      for (int j = 0; j < n_; ++j) {
        if (i == j) {
          EXPECT_EQ(l(i, j), 1.0);
        }
        if (j > i || !moves(j, i)) {
          EXPECT_EQ(l(i, j), 0.0) << "L(" << i << ", " << j << ")";
        }
      }
    if (model().mass_matrix_solve == nullptr) continue;
    const Vector rhs = random_torques();
    Vector x = vector();
    model().mass_matrix_solve(l.data(), d.data(), rhs.data(), x.data());
    EXPECT_TRUE(close(Vector(b * x), rhs)) << "state " << s;
    Vector in_place = rhs;  // x may be b
    model().mass_matrix_solve(l.data(), d.data(), in_place.data(), in_place.data());
    EXPECT_TRUE(close(in_place, x, 1e-15)) << "state " << s;
  }
}

}  // namespace
