// The JointTrig overloads (the joint sines and cosines supplied, computed once per state by
// joint_trig) and the fused controller calls (controller_terms, operational_space_terms) against
// the generated functions they stand for. Only generated functions are involved: linked into the
// coupled robots' executables too.
#include <gtest/gtest.h>

#include "generated_model_fixture.hpp"

namespace {

using namespace dyngen_test_checks;  // NOLINT(build/namespaces)

/// The same operations on the same values: the results are identical, not merely close.
template <class A, class B>
::testing::AssertionResult identical(const A& actual, const B& expected) {
  if ((actual.array() == expected.array()).all()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "max difference " << (actual - expected).cwiseAbs().maxCoeff();
}

TEST_F(GeneratedModelAlone, JointTrigOverloadsEqualTheArrayOverloads) {
  const struct {
    dyngen_test::ConfigurationFunction array, trig;
    int size;
  } functions[] = {{model().forward_kinematics, model().forward_kinematics_trig, 16},
                   {model().jacobian, model().jacobian_trig, 6 * n_},
                   {model().mass_matrix, model().mass_matrix_trig, n_ * n_},
                   {model().gravity, model().gravity_trig, n_}};
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    for (const auto& f : functions) {
      if (f.array == nullptr || f.trig == nullptr) continue;
      Vector array(f.size), trig(f.size);
      f.array(q.data(), array.data());
      f.trig(q.data(), trig.data());
      EXPECT_TRUE(identical(trig, array)) << "state " << s;
    }
    Vector tau = vector(), tau_trig = vector();
    model().inverse_dynamics(q.data(), qd.data(), qdd.data(), tau.data());
    model().inverse_dynamics_trig(q.data(), qd.data(), qdd.data(), tau_trig.data());
    EXPECT_TRUE(identical(tau_trig, tau)) << "state " << s;
  }
}

// controller_terms = forward_kinematics, jacobian, mass_matrix, nonlinear_effects; with B^-1,
// operational_space_terms. One body computes them in another order (shared intermediates), so
// the results agree to rounding.
TEST_F_IF(model().controller_terms != nullptr && model().operational_space_terms != nullptr,
          GeneratedModelAlone, ControllerTermsEqualTheSeparateFunctions) {
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    Pose pose, pose_fused;
    Jacobian jacobian = jacobian_matrix(), jacobian_fused = jacobian_matrix();
    Matrix b = matrix(), b_fused = matrix(), binv_fused = matrix();
    Vector h = vector(), h_fused = vector(), h_operational = vector();
    model().forward_kinematics(q.data(), pose.data());
    model().jacobian(q.data(), jacobian.data());
    model().mass_matrix(q.data(), b.data());
    model().nonlinear_effects(q.data(), qd.data(), h.data());
    model().controller_terms(q.data(), qd.data(), pose_fused.data(), jacobian_fused.data(),
                             b_fused.data(), h_fused.data());
    EXPECT_TRUE(close(pose_fused, pose)) << "state " << s;
    EXPECT_TRUE(close(jacobian_fused, jacobian)) << "state " << s;
    EXPECT_TRUE(close(b_fused, b)) << "state " << s;
    EXPECT_TRUE(close(h_fused, h)) << "state " << s;
    model().operational_space_terms(q.data(), qd.data(), pose_fused.data(), jacobian_fused.data(),
                                    binv_fused.data(), h_operational.data());
    EXPECT_TRUE(close(Matrix(b * binv_fused), Matrix(Matrix::Identity(n_, n_)))) << "state " << s;
    EXPECT_TRUE(close(h_operational, h)) << "state " << s;
    EXPECT_TRUE(close(jacobian_fused, jacobian)) << "state " << s;
  }
}

}  // namespace
