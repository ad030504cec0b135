// The fixtures of the checks of one generated model (generated_model_test.cpp,
// controller_functions_test.cpp): random states inside the limits, the generated functions with
// Eigen results of the model's size, the runtime's Chain of the robot file, the relative
// comparison, and TEST_F_IF for the checks of functions only some variants have.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <Eigen/SVD>
#include <random>
#include <vector>

#include "dyngen/closed_chain.hpp"
#include "dyngen/kinematics.hpp"
#include "dyngen/model.hpp"
#include "dyngen/parameters.hpp"
#include "dyngen/rnea.hpp"
#include "model/robot_loader.hpp"
#include "support/chain_from_model.hpp"
#include "support/model_under_test.hpp"

namespace dyngen_test_checks {

inline const dyngen_test::ModelUnderTest& model() { return dyngen_test::model_under_test(); }

constexpr int kStates = 100;
constexpr double kRelativeTolerance = 1e-10;

// Runtime-sized, in the layouts of the generated arrays (row-major matrices).
using Vector = Eigen::VectorXd;
using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::RowMajor>;
using Pose = Eigen::Matrix<double, 4, 4, Eigen::RowMajor>;

/// |a - b| <= tol * |b| in the max norm over the whole quantity (absolute 1e-12 when b is 0).
template <class A, class B>
::testing::AssertionResult close(const A& actual, const B& expected,
                                 double tol = kRelativeTolerance) {
  const double scale = expected.cwiseAbs().maxCoeff();
  const double error = (actual - expected).cwiseAbs().maxCoeff();
  if (error <= tol * scale || error <= 1e-12) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "max error " << error << " vs scale " << scale << "\nactual:\n"
         << actual << "\nexpected:\n"
         << expected;
}

/// The generated functions alone: the checks of them against each other (finite differences,
/// identities, structure), which need nothing of the runtime.
class GeneratedModelAlone : public ::testing::Test {
 protected:
  GeneratedModelAlone() : n_(model().dof) {}

  /// A random state inside the position limits where they exist.
  void random_state(Vector& q, Vector& qd, Vector& qdd) {
    q.resize(n_);
    qd.resize(n_);
    qdd.resize(n_);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int i = 0; i < n_; ++i) {
      const bool revolute = model().joint_types[i] == 'R';
      double lo = revolute ? -3.1 : -0.5, hi = revolute ? 3.1 : 0.5;
      if (model().position_lower[i] > lo) lo = model().position_lower[i];
      if (model().position_upper[i] < hi) hi = model().position_upper[i];
      q[i] = lo + (hi - lo) * (0.5 + 0.5 * unit(rng_));
      qd[i] = 2.0 * unit(rng_);
      qdd[i] = 5.0 * unit(rng_);
    }
  }

  /// Random joint torques of the order of the model's own (|tau_i| <= 10 N m or N).
  Vector random_torques() {
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    Vector tau(n_);
    for (int i = 0; i < n_; ++i) tau[i] = 10.0 * unit(rng_);
    return tau;
  }

  // The generated functions with Eigen results of the model's size.
  Vector vector() const { return Vector(n_); }
  Matrix matrix() const { return Matrix(n_, n_); }
  Jacobian jacobian_matrix() const { return Jacobian(6, n_); }

  Matrix mass_matrix(const Vector& q) const {
    Matrix b = matrix();
    model().mass_matrix(q.data(), b.data());
    return b;
  }

  static Pose pose(const Vector& q) {
    Pose p;
    model().forward_kinematics(q.data(), p.data());
    return p;
  }

  Jacobian jacobian(const Vector& q) const {
    Jacobian j = jacobian_matrix();
    model().jacobian(q.data(), j.data());
    return j;
  }

  Matrix coriolis_matrix(const Vector& q, const Vector& qd) const {
    Matrix c = matrix();
    model().coriolis_matrix(q.data(), qd.data(), c.data());
    return c;
  }

  Vector gravity(const Vector& q) const {
    Vector g = vector();
    model().gravity(q.data(), g.data());
    return g;
  }

  Vector inverse_dynamics(const Vector& q, const Vector& qd, const Vector& qdd) const {
    Vector tau = vector();
    model().inverse_dynamics(q.data(), qd.data(), qdd.data(), tau.data());
    return tau;
  }

  // The frame functions: kNumFrames blocks of 4 (poses) or 6 (Jacobians, Jdot qd) rows.
  static int frames() { return model().num_frames; }

  static Matrix frame_poses(const Vector& q) {
    Matrix p(4 * frames(), 4);
    model().frame_poses(q.data(), p.data());
    return p;
  }

  Matrix frame_jacobians(const Vector& q) const {
    Matrix j(6 * frames(), n_);
    model().frame_jacobians(q.data(), j.data());
    return j;
  }

  Matrix frame_jacobians_local(const Vector& q) const {
    Matrix j(6 * frames(), n_);
    model().frame_jacobians_local(q.data(), j.data());
    return j;
  }

  static Vector frame_jacobians_dot_qd(const Vector& q, const Vector& qd) {
    Vector a(6 * frames());
    model().frame_jacobians_dot_qd(q.data(), qd.data(), a.data());
    return a;
  }

  /// Random wrenches at every frame (forces in [-20, 20] N, moments in [-2, 2] N m), kNumFrames
  /// rows of 6 (the layout of inverse_dynamics_with_wrenches).
  Matrix random_wrenches() {
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    Matrix h(frames(), 6);
    for (int f = 0; f < frames(); ++f)
      for (int k = 0; k < 6; ++k) h(f, k) = (k < 3 ? 20.0 : 2.0) * unit(rng_);
    return h;
  }

  const int n_;
  std::mt19937 rng_{20261213};
};

/// The generated functions against the runtime's numeric model of the robot file (Newton-Euler,
/// kinematics, energies over the Chain that tests/support/chain_from_model builds).
class GeneratedModel : public GeneratedModelAlone {
 protected:
  GeneratedModel()
      : chain_(dyngen::chain_from_model(
            dyngen::model::load_robot(model().robot_file, {}, {}, model().overlay_file))) {}

  /// The index in chain_.frames of the header's frame f (the header names a subset, --frames).
  int chain_frame(int f) const {
    for (std::size_t k = 0; k < chain_.frames.size(); ++k)
      if (chain_.frames[k].name == model().frame_names[f]) return static_cast<int>(k);
    ADD_FAILURE() << "the chain has no frame " << model().frame_names[f];
    return 0;
  }

  dyngen::Chain chain_;
};

/// Registers Fixture.<name> (a subclass with the test's body) where `available`: the checks of
/// the functions a variant's header has, the set each variant's own copy of this file compiled
/// with #ifdef before it was compiled once.
template <class Fixture, class Test>
bool register_if(bool available, const char* fixture, const char* name, int line) {
  if (available)
    ::testing::RegisterTest(fixture, name, nullptr, nullptr, __FILE__, line,
                            []() -> Fixture* { return new Test; });
  return available;
}

/// TEST_F(Fixture, Name), registered only where `available`.
#define TEST_F_IF(available, Fixture, Name)                                           \
  class Fixture##_##Name : public Fixture {                                           \
    void TestBody() override;                                                         \
  };                                                                                  \
  const bool k##Fixture##_##Name =                                                    \
      register_if<Fixture, Fixture##_##Name>((available), #Fixture, #Name, __LINE__); \
  void Fixture##_##Name::TestBody()

}  // namespace dyngen_test_checks
