// Identification end to end on one sample robot (Siciliano et al., *Robotics*, Sec. 7.4): torques
// simulated with the generated inverse dynamics along an optimized exciting trajectory are
// identified with the generated base regressor and the runtime's least squares, without and with
// noise; and a payload on the last link, simulated by the runtime's own Newton-Euler, is recovered
// as the change of the base parameters it causes. Compiled once, against the model-independent
// description of support/model_under_test.hpp (see generated_model_test.cpp).
#include "dyngen/identification.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "dyngen/parameters.hpp"
#include "dyngen/rnea.hpp"
#include "model/robot_loader.hpp"
#include "support/chain_from_model.hpp"
#include "support/model_under_test.hpp"

namespace {

const dyngen_test::ModelUnderTest& model() { return dyngen_test::model_under_test(); }

// The model's sizes (model_under_test() is ready at any time of static initialization).
const int kDof = model().dof;
const int kBase = model().num_base_params;
using Vector = Eigen::VectorXd;
using BaseVector = Eigen::VectorXd;

dyngen::JointRange joint_range() {
  dyngen::JointRange range;
  for (int i = 0; i < kDof; ++i) {
    range.lower.push_back(model().position_lower[i]);
    range.upper.push_back(model().position_upper[i]);
    range.velocity.push_back(model().velocity_limit[i]);
  }
  if (kDof > 0 && model().joint_types[0] == 'P') range.default_range = 0.5;
  return range;
}

const dyngen::RegressorFunction kBaseRegressor = model().base_regressor;

class Identification : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dyngen::ExcitationOptions options;
    options.samples = 100;
    options.iterations = 60;
    trajectory_ = dyngen::optimize_excitation(kBaseRegressor, kBase, joint_range(), options);
  }

  /// Stacked Yb and generated inverse-dynamics torques along the trajectory.
  static void simulate(int samples, Eigen::MatrixXd& w, Eigen::VectorXd& tau,
                       std::vector<Vector>* states = nullptr) {
    w = dyngen::stack_regressor(kBaseRegressor, kBase, trajectory_, samples);
    tau.resize(static_cast<Eigen::Index>(samples) * kDof);
    const double period = 2 * 3.14159265358979323846 / trajectory_.base_frequency;
    for (int s = 0; s < samples; ++s) {
      Vector q(kDof), qd(kDof), qdd(kDof), t(kDof);
      trajectory_.evaluate(period * s / samples, q.data(), qd.data(), qdd.data());
      model().inverse_dynamics(q.data(), qd.data(), qdd.data(), t.data());
      tau.segment(s * kDof, kDof) = t;
      if (states) {
        states->push_back(q);
        states->push_back(qd);
        states->push_back(qdd);
      }
    }
  }

  static BaseVector true_base() {
    BaseVector base(kBase);
    model().base_parameters(model().params, base.data());
    return base;
  }

  static dyngen::FourierTrajectory trajectory_;
};

dyngen::FourierTrajectory Identification::trajectory_;

TEST_F(Identification, ExcitationStaysInLimitsAndLowersTheConditionNumber) {
  dyngen::ExcitationOptions start;
  start.samples = 100;
  start.iterations = 0;
  const dyngen::FourierTrajectory initial =
      dyngen::optimize_excitation(kBaseRegressor, kBase, joint_range(), start);
  const double before =
      dyngen::condition_number(dyngen::stack_regressor(kBaseRegressor, kBase, initial, 100));
  const double after =
      dyngen::condition_number(dyngen::stack_regressor(kBaseRegressor, kBase, trajectory_, 100));
  EXPECT_LE(after, before);
  EXPECT_TRUE(std::isfinite(after));
  for (int k = 0; k < 500; ++k) {
    Vector q(kDof), qd(kDof), qdd(kDof);
    trajectory_.evaluate(0.037 * k, q.data(), qd.data(), qdd.data());
    for (int i = 0; i < kDof; ++i) {
      EXPECT_GE(q[i], model().position_lower[i]) << "joint " << i;
      EXPECT_LE(q[i], model().position_upper[i]) << "joint " << i;
      EXPECT_LE(std::abs(qd[i]), model().velocity_limit[i]) << "joint " << i;
    }
  }
}

TEST_F(Identification, RecoversTheBaseParametersExactlyWithoutNoise) {
  Eigen::MatrixXd w;
  Eigen::VectorXd tau;
  simulate(200, w, tau);
  const dyngen::IdentificationResult r = dyngen::identify(w, tau);
  const BaseVector expected = true_base();
  const double scale = expected.cwiseAbs().maxCoeff();
  EXPECT_LE((r.parameters - expected).cwiseAbs().maxCoeff(), 1e-8 * scale)
      << "cond(W) = " << r.condition_number;
  EXPECT_LE(r.residual_norm, 1e-9 * tau.norm());
}

TEST_F(Identification, RecoversTheBaseParametersWithinTheirStatisticalErrorWithNoise) {
  Eigen::MatrixXd w;
  Eigen::VectorXd tau;
  simulate(400, w, tau);
  const double noise = 0.01 * std::sqrt(tau.squaredNorm() / static_cast<double>(tau.size()));
  std::mt19937 rng(7);
  std::normal_distribution<double> gauss(0.0, noise);
  for (Eigen::Index k = 0; k < tau.size(); ++k) tau[k] += gauss(rng);
  const dyngen::IdentificationResult r = dyngen::identify(w, tau);
  const BaseVector expected = true_base();
  for (int k = 0; k < kBase; ++k)
    EXPECT_LE(std::abs(r.parameters[k] - expected[k]), 5 * r.standard_deviation[k] + 1e-12)
        << model().base_param_names[k];
  EXPECT_NEAR(r.sigma, noise, 0.15 * noise);
}

// A 1.5 kg payload on the last link: the torque change, from the runtime's Newton-Euler on the
// chain with the payload, is Yb times the change of the base parameters.
TEST_F(Identification, RecoversAPayloadOnTheLastLink) {
  const dyngen::Chain nominal = dyngen::chain_from_model(
      dyngen::model::load_robot(model().robot_file, {}, {}, model().overlay_file));
  dyngen::Chain loaded = nominal;
  dyngen::ChainJoint& last = loaded.joints.back();
  const double m = 1.5;
  const Eigen::Vector3d c(0.02, -0.01, 0.05);
  const Eigen::Matrix3d i_payload = Eigen::Vector3d(0.004, 0.005, 0.003).asDiagonal();
  const Eigen::Vector3d com = (last.mass * last.com + m * c) / (last.mass + m);
  last.inertia = last.inertia + last.mass * dyngen::steiner(last.com - com) + i_payload +
                 m * dyngen::steiner(c - com);
  last.com = com;
  last.mass += m;

  const int samples = 200;
  Eigen::MatrixXd w;
  Eigen::VectorXd tau, delta(samples * kDof);
  std::vector<Vector> states;
  simulate(samples, w, tau, &states);
  for (int s = 0; s < samples; ++s)
    delta.segment(s * kDof, kDof) =
        dyngen::inverse_dynamics(loaded, states[3 * s], states[3 * s + 1], states[3 * s + 2]) -
        tau.segment(s * kDof, kDof);
  const dyngen::IdentificationResult r = dyngen::identify(w, delta);
  const Eigen::VectorXd change =
      dyngen::standard_parameters(loaded) - dyngen::standard_parameters(nominal);
  BaseVector expected(kBase);
  model().base_parameters(change.data(), expected.data());
  EXPECT_LE((r.parameters - expected).cwiseAbs().maxCoeff(), 1e-8 * expected.cwiseAbs().maxCoeff());
}

}  // namespace
