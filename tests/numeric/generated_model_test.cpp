// Every generated function of one robot against the runtime's numeric Newton-Euler checker, plus
// the structural properties of the model. Compiled once per robot in robots/ (see CMakeLists.txt).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <Eigen/SVD>
#include <random>

#include DYNGEN_MODEL_HEADER
#ifdef DYNGEN_EIGEN_HEADER
#include DYNGEN_EIGEN_HEADER
#endif
#include "dyngen/kinematics.hpp"
#include "dyngen/model.hpp"
#include "dyngen/parameters.hpp"
#include "dyngen/rnea.hpp"
#include "model/robot_loader.hpp"
#include "support/chain_from_model.hpp"

#ifndef DYNGEN_OVERLAY_FILE
#define DYNGEN_OVERLAY_FILE ""  // the robot file alone
#endif

namespace model = dyngen_models::DYNGEN_MODEL_NAMESPACE;

namespace {

constexpr int kDof = model::Traits::kDof;
constexpr int kStates = 100;
constexpr double kRelativeTolerance = 1e-10;

using Vector = Eigen::Matrix<double, kDof, 1>;
using Matrix = Eigen::Matrix<double, kDof, kDof, Eigen::RowMajor>;
using Jacobian = Eigen::Matrix<double, 6, kDof, Eigen::RowMajor>;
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

class GeneratedModel : public ::testing::Test {
 protected:
  GeneratedModel()
      : chain_(dyngen::chain_from_model(
            dyngen::model::load_robot(DYNGEN_ROBOT_FILE, {}, {}, DYNGEN_OVERLAY_FILE))) {}

  /// A random state inside the position limits where they exist.
  void random_state(Vector& q, Vector& qd, Vector& qdd) {
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int i = 0; i < kDof; ++i) {
      const bool revolute = model::kJointTypes[i] == 'R';
      double lo = revolute ? -3.1 : -0.5, hi = revolute ? 3.1 : 0.5;
      if (model::kPositionLower[i] > lo) lo = model::kPositionLower[i];
      if (model::kPositionUpper[i] < hi) hi = model::kPositionUpper[i];
      q[i] = lo + (hi - lo) * (0.5 + 0.5 * unit(rng_));
      qd[i] = 2.0 * unit(rng_);
      qdd[i] = 5.0 * unit(rng_);
    }
  }

  static Matrix mass_matrix(const Vector& q) {
    Matrix b;
    model::mass_matrix(q.data(), b.data());
    return b;
  }

  static Pose pose(const Vector& q) {
    Pose p;
    model::forward_kinematics(q.data(), p.data());
    return p;
  }

  dyngen::Chain chain_;
  std::mt19937 rng_{20261213};
};

TEST_F(GeneratedModel, InverseDynamicsMatchesNewtonEuler) {
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd, tau;
    random_state(q, qd, qdd);
    model::inverse_dynamics(q.data(), qd.data(), qdd.data(), tau.data());
    EXPECT_TRUE(close(tau, dyngen::inverse_dynamics(chain_, q, qd, qdd))) << "state " << s;
  }
}

TEST_F(GeneratedModel, MassMatrixMatchesNewtonEulerColumns) {
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    const Eigen::MatrixXd expected = dyngen::mass_matrix(chain_, q);
    EXPECT_TRUE(close(mass_matrix(q), expected)) << "state " << s;
  }
}

TEST_F(GeneratedModel, CoriolisAndGravityMatchNewtonEulerWithZeroAcceleration) {
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd, g;
    random_state(q, qd, qdd);
    Matrix c;
    model::coriolis_matrix(q.data(), qd.data(), c.data());
    model::gravity(q.data(), g.data());
    const Vector cqd_g = c * qd + g;
    EXPECT_TRUE(close(cqd_g, dyngen::nonlinear_effects(chain_, q, qd))) << "state " << s;
    EXPECT_TRUE(close(g, dyngen::gravity_torque(chain_, q))) << "state " << s;
  }
}

// The controller-loop functions: C qd without forming C, h = C qd + friction + g, and B with h
// in one pass, against Newton-Euler and the friction of the chain.
TEST_F(GeneratedModel, CoriolisVectorAndNonlinearEffectsMatchNewtonEuler) {
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd, c, g, h, h_fused;
    random_state(q, qd, qdd);
    model::coriolis_vector(q.data(), qd.data(), c.data());
    model::gravity(q.data(), g.data());
    EXPECT_TRUE(close(Vector(c + g), dyngen::nonlinear_effects(chain_, q, qd))) << "state " << s;
    const Vector expected_h =
        dyngen::nonlinear_effects(chain_, q, qd) + dyngen::friction_torque(chain_, qd);
    model::nonlinear_effects(q.data(), qd.data(), h.data());
    EXPECT_TRUE(close(h, expected_h)) << "state " << s;
    Matrix b;
    model::mass_matrix_and_nonlinear_effects(q.data(), qd.data(), b.data(), h_fused.data());
    EXPECT_TRUE(close(b, dyngen::mass_matrix(chain_, q))) << "state " << s;
    EXPECT_TRUE(close(h_fused, expected_h)) << "state " << s;
    // tau = B qdd + h is inverse_dynamics.
    Vector tau;
    model::inverse_dynamics(q.data(), qd.data(), qdd.data(), tau.data());
    EXPECT_TRUE(close(Vector(b * qdd + h_fused), tau)) << "state " << s;
  }
}

// The header's struct Model and the runtime's ChainModel give the runtime's generic algorithms
// (dyngen/model.hpp) the same model: one through the closed forms, one through Newton-Euler.
TEST_F(GeneratedModel, ModelStructAgreesWithChainModel) {
  const model::Model generated;
  const dyngen::ChainModel numeric(chain_);
  static_assert(model::Model::kDof == kDof, "Model::kDof is the robot's");
  ASSERT_EQ(numeric.dof(), kDof);
  for (int i = 0; i < kDof; ++i) {
    EXPECT_EQ(generated.is_prismatic(i), numeric.is_prismatic(i));
    EXPECT_EQ(generated.position_lower(i), model::kPositionLower[i]);
    EXPECT_EQ(generated.effort_limit(i), model::kEffortLimit[i]);
  }
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    const Eigen::VectorXd qx = q, qdx = qd, qddx = qdd;
    EXPECT_TRUE(close(dyngen::mass_matrix(generated, q), dyngen::mass_matrix(numeric, qx)));
    EXPECT_TRUE(close(dyngen::nonlinear_effects(generated, q, qd),
                      dyngen::nonlinear_effects(numeric, qx, qdx)));
    EXPECT_TRUE(close(dyngen::coriolis_vector(generated, q, qd),
                      dyngen::coriolis_vector(numeric, qx, qdx)));
    EXPECT_TRUE(close(dyngen::gravity(generated, q), dyngen::gravity(numeric, qx)));
    EXPECT_TRUE(close(dyngen::friction(generated, qd), dyngen::friction(numeric, qdx)));
    EXPECT_TRUE(close(dyngen::inverse_dynamics(generated, q, qd, qdd),
                      dyngen::inverse_dynamics(numeric, qx, qdx, qddx)));
    EXPECT_TRUE(close(dyngen::jacobian(generated, q), dyngen::jacobian(numeric, qx)));
    // ChainModel's Jdot qd comes from the Newton-Euler forward recursion, exactly.
    EXPECT_TRUE(close(dyngen::jacobian_dot_qd(generated, q, qd),
                      dyngen::jacobian_dot_qd(numeric, qx, qdx)));
    EXPECT_TRUE(
        close(dyngen::tool_pose(generated, q).matrix(), dyngen::tool_pose(numeric, qx).matrix()));
    const Eigen::Matrix<double, 1, 1> energy{dyngen::total_energy(generated, q, qd)},
        expected_energy{dyngen::total_energy(numeric, qx, qdx)};
    EXPECT_TRUE(close(energy, expected_energy));
  }
}

#ifdef DYNGEN_EIGEN_HEADER
// The Eigen adaptor returns exactly what the array functions write (same code, no copy in
// between), in fixed-size types.
TEST_F(GeneratedModel, EigenAdaptorMatchesArrayFunctions) {
  namespace eigen = model::eigen;
  for (int s = 0; s < 10; ++s) {
    eigen::JointVector<double> q, qd, qdd;
    Vector vq, vqd, vqdd;
    random_state(vq, vqd, vqdd);
    q = vq;
    qd = vqd;
    qdd = vqdd;
    Vector tau, c, h, g;
    model::inverse_dynamics(q.data(), qd.data(), qdd.data(), tau.data());
    EXPECT_EQ(eigen::inverse_dynamics(q, qd, qdd), tau);
    model::coriolis_vector(q.data(), qd.data(), c.data());
    EXPECT_EQ(eigen::coriolis_vector(q, qd), c);
    model::gravity(q.data(), g.data());
    EXPECT_EQ(eigen::gravity(q), g);
    const eigen::Matrix<double, kDof, kDof> b = eigen::mass_matrix(q);
    EXPECT_EQ(Matrix(b), mass_matrix(vq));
    eigen::Matrix<double, kDof, kDof> b2;
    eigen::JointVector<double> h2;
    eigen::mass_matrix_and_nonlinear_effects(q, qd, b2, h2);
    Matrix b3;
    model::mass_matrix_and_nonlinear_effects(q.data(), qd.data(), b3.data(), h.data());
    EXPECT_EQ(Matrix(b2), b3);
    EXPECT_EQ(h2, h);
    EXPECT_EQ(Pose(eigen::forward_kinematics(q)), pose(vq));
    Eigen::Matrix<double, 6, kDof, Eigen::RowMajor> j;
    model::jacobian(q.data(), j.data());
    EXPECT_EQ(eigen::jacobian(q), j);
    EXPECT_EQ(eigen::kinetic_energy(q, qd), model::kinetic_energy(q.data(), qd.data()));
    const auto y = eigen::regressor(q, qd, qdd);
    static_assert(decltype(y)::RowsAtCompileTime == kDof, "n rows");
    static_assert(decltype(y)::ColsAtCompileTime == model::kNumStandardParams, "one per parameter");
    const Eigen::Map<const Eigen::Matrix<double, model::kNumStandardParams, 1>> standard(
        model::kParams);
    EXPECT_TRUE(close(Vector(y * standard), tau));
#ifdef DYNGEN_SYMBOLIC_PARAMS
    const Eigen::Map<const Eigen::Matrix<double, model::kNumParams, 1>> params(model::kParams);
    EXPECT_EQ(
        eigen::inverse_dynamics(eigen::Matrix<double, model::kNumParams, 1>(params), q, qd, qdd),
        tau);
#endif
  }
}
#endif

TEST_F(GeneratedModel, FrictionMatchesChain) {
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd, f;
    random_state(q, qd, qdd);
    if (s == 0) qd.setZero();  // Coulomb friction vanishes at rest
    model::friction(qd.data(), f.data());
    EXPECT_TRUE(close(f, dyngen::friction_torque(chain_, qd))) << "state " << s;
  }
}

TEST_F(GeneratedModel, ForwardKinematicsAndJacobianMatchChain) {
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    const Pose expected = dyngen::forward_kinematics(chain_, q).matrix();
    EXPECT_TRUE(close(pose(q), expected)) << "state " << s;
    Jacobian j;
    model::jacobian(q.data(), j.data());
    const Eigen::MatrixXd expected_j = dyngen::geometric_jacobian(chain_, q);
    EXPECT_TRUE(close(j, expected_j)) << "state " << s;
  }
}

TEST_F(GeneratedModel, MassMatrixIsSymmetricPositiveDefinite) {
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    const Matrix b = mass_matrix(q);
    EXPECT_TRUE(close(b, Matrix(b.transpose()), 0.0)) << "B must be exactly symmetric";
    Eigen::LLT<Eigen::MatrixXd> llt(b);
    EXPECT_EQ(llt.info(), Eigen::Success) << "B not positive definite at state " << s << "\n" << b;
  }
}

// Bdot - 2C skew-symmetric (Siciliano et al., *Robotics*, Sec. 7.2.1), with
// Bdot = sum_k dB/dq_k qd_k by central differences of the generated B along qd.
TEST_F(GeneratedModel, BdotMinusTwoCIsSkewSymmetric) {
  const double h = 1e-6;
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    const Matrix bdot = (mass_matrix(q + h * qd) - mass_matrix(q - h * qd)) / (2 * h);
    Matrix c;
    model::coriolis_matrix(q.data(), qd.data(), c.data());
    const Matrix n = bdot - 2 * c;
    const double scale = bdot.cwiseAbs().maxCoeff() + c.cwiseAbs().maxCoeff() + 1.0;
    EXPECT_LE((n + n.transpose()).cwiseAbs().maxCoeff(), 1e-7 * scale) << "state " << s;
  }
}

// The Jacobian against central differences of forward_kinematics: linear rows are dp/dq,
// angular rows the axial vector of dR/dq R^T.
TEST_F(GeneratedModel, JacobianMatchesFiniteDifferencesOfForwardKinematics) {
  const double h = 1e-6;
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    Jacobian j;
    model::jacobian(q.data(), j.data());
    const Pose p = pose(q);
    Jacobian numeric;
    for (int k = 0; k < kDof; ++k) {
      Vector dq = Vector::Zero();
      dq[k] = h;
      const Pose dp = (pose(q + dq) - pose(q - dq)) / (2 * h);
      const Eigen::Matrix3d w = dp.block<3, 3>(0, 0) * p.block<3, 3>(0, 0).transpose();
      numeric.block<3, 1>(0, k) = dp.block<3, 1>(0, 3);
      numeric.block<3, 1>(3, k) = Eigen::Vector3d(w(2, 1), w(0, 2), w(1, 0));
    }
    EXPECT_TRUE(close(j, numeric, 1e-7)) << "state " << s;
  }
}

TEST_F(GeneratedModel, EnergiesMatchChain) {
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    const double t = model::kinetic_energy(q.data(), qd.data());
    const double u = model::potential_energy(q.data());
    const double t_ref = dyngen::kinetic_energy(chain_, q, qd);
    const double u_ref = dyngen::potential_energy(chain_, q);
    EXPECT_NEAR(t, t_ref, kRelativeTolerance * (std::abs(t_ref) + 1.0)) << "state " << s;
    EXPECT_NEAR(u, u_ref, kRelativeTolerance * (std::abs(u_ref) + 1.0)) << "state " << s;
  }
}

// Jdot qd against central differences of the generated J along qd: Jdot = dJ/dq qd.
TEST_F(GeneratedModel, JacobianDotQdMatchesFiniteDifferences) {
  const double h = 1e-6;
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    Jacobian plus, minus;
    const Vector qp = q + h * qd, qm = q - h * qd;
    model::jacobian(qp.data(), plus.data());
    model::jacobian(qm.data(), minus.data());
    const Eigen::Matrix<double, 6, 1> expected = (plus - minus) / (2 * h) * qd;
    Eigen::Matrix<double, 6, 1> jdot_qd;
    model::jacobian_dot_qd(q.data(), qd.data(), jdot_qd.data());
    EXPECT_TRUE(close(jdot_qd, expected, 1e-7)) << "state " << s;
  }
}

// The contract: the same template instantiates for float without double arithmetic.
TEST_F(GeneratedModel, FloatInstantiationAgreesWithDouble) {
  Vector q, qd, qdd, tau;
  random_state(q, qd, qdd);
  model::inverse_dynamics(q.data(), qd.data(), qdd.data(), tau.data());
  const Eigen::Matrix<float, kDof, 1> qf = q.cast<float>(), qdf = qd.cast<float>(),
                                      qddf = qdd.cast<float>();
  Eigen::Matrix<float, kDof, 1> tauf;
  model::inverse_dynamics(qf.data(), qdf.data(), qddf.data(), tauf.data());
  EXPECT_TRUE(close(tauf.cast<double>(), tau, 1e-3));
}

// Linearity in the parameters (Sec. 7.2.2): Y kParams = tau, with friction.
TEST_F(GeneratedModel, RegressorTimesParametersIsInverseDynamics) {
  constexpr int p = model::kNumStandardParams;
  const Eigen::Map<const Eigen::Matrix<double, p, 1>> params(model::kParams);
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd, tau;
    random_state(q, qd, qdd);
    Eigen::Matrix<double, kDof, p, Eigen::RowMajor> y;
    model::regressor(q.data(), qd.data(), qdd.data(), y.data());
    model::inverse_dynamics(q.data(), qd.data(), qdd.data(), tau.data());
    EXPECT_TRUE(close(Vector(y * params), tau)) << "state " << s;
  }
}

// The base parameters: Yb base_parameters(kParams) = tau; Yb has full column rank over stacked
// random states; kNumBaseParams is the numeric rank of the stacked full regressor.
TEST_F(GeneratedModel, BaseRegressorIsFullRankAndReproducesTorques) {
  constexpr int p = model::kNumStandardParams, b = model::kNumBaseParams;
  Eigen::Matrix<double, b, 1> base;
  model::base_parameters(model::kParams, base.data());
  const int samples = 3 * p / kDof + 10;
  Eigen::MatrixXd stacked_y(samples * kDof, p), stacked_yb(samples * kDof, b);
  for (int s = 0; s < samples; ++s) {
    Vector q, qd, qdd, tau;
    random_state(q, qd, qdd);
    Eigen::Matrix<double, kDof, p, Eigen::RowMajor> y;
    Eigen::Matrix<double, kDof, b, Eigen::RowMajor> yb;
    model::regressor(q.data(), qd.data(), qdd.data(), y.data());
    model::base_regressor(q.data(), qd.data(), qdd.data(), yb.data());
    model::inverse_dynamics(q.data(), qd.data(), qdd.data(), tau.data());
    EXPECT_TRUE(close(Vector(yb * base), tau)) << "state " << s;
    stacked_y.middleRows(s * kDof, kDof) = y;
    stacked_yb.middleRows(s * kDof, kDof) = yb;
  }
  // Column scaling first, so that the rank does not depend on the units of the parameters.
  auto rank = [](Eigen::MatrixXd m) {
    for (int c = 0; c < m.cols(); ++c)
      if (m.col(c).norm() > 0) m.col(c) /= m.col(c).norm();
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(m);
    svd.setThreshold(1e-9);
    return static_cast<int>(svd.rank());
  };
  EXPECT_EQ(rank(stacked_yb), b) << "the base regressor must have full column rank";
  EXPECT_EQ(rank(stacked_y), b) << "the base set must be as large as the rank of Y";
}

// kParams is the robot file's standard parameter vector, as the runtime computes it from the chain.
TEST_F(GeneratedModel, ParameterVectorMatchesChain) {
  const Eigen::VectorXd expected = dyngen::standard_parameters(chain_);
  ASSERT_GE(model::kNumParams, expected.size());  // marked lengths follow with --symbolic-params
  const Eigen::Map<const Eigen::VectorXd> actual(model::kParams, expected.size());
  EXPECT_TRUE(close(actual, expected, 1e-15));
}

#ifdef DYNGEN_SYMBOLIC_PARAMS
// With --symbolic-params one header serves any parameter values: a chain with every mass, first
// moment, inertia, rotor inertia and friction coefficient changed must still agree with the
// runtime's Newton-Euler when its parameter vector is passed.
TEST_F(GeneratedModel, OtherParametersMatchNewtonEulerOfTheChangedChain) {
  std::uniform_real_distribution<double> factor(0.5, 1.5), shift(-0.05, 0.05);
  dyngen::Chain changed = chain_;
  for (dyngen::ChainJoint& j : changed.joints) {
    j.mass *= factor(rng_);
    j.com += Eigen::Vector3d(shift(rng_), shift(rng_), shift(rng_));
    const Eigen::Matrix3d spread = Eigen::Matrix3d::Random() * 0.01;
    j.inertia = factor(rng_) * j.inertia + spread * spread.transpose();
    j.rotor.inertia *= factor(rng_);
    j.rotor.mass *= factor(rng_);
    j.viscous = factor(rng_);
    j.coulomb_positive = factor(rng_);
    j.coulomb_negative = -factor(rng_);
  }
  // Marked lengths follow the standard entries; they keep the robot file's values.
  const Eigen::VectorXd standard = dyngen::standard_parameters(changed);
  Eigen::VectorXd params(model::kNumParams);
  params << standard, Eigen::Map<const Eigen::VectorXd>(model::kParams + standard.size(),
                                                        model::kNumParams - standard.size());
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd, tau, g, f;
    random_state(q, qd, qdd);
    model::inverse_dynamics(params.data(), q.data(), qd.data(), qdd.data(), tau.data());
    EXPECT_TRUE(close(tau, dyngen::inverse_dynamics(changed, q, qd, qdd))) << "state " << s;
    Matrix b, c;
    model::mass_matrix(params.data(), q.data(), b.data());
    EXPECT_TRUE(close(b, Eigen::MatrixXd(dyngen::mass_matrix(changed, q)))) << "state " << s;
    model::coriolis_matrix(params.data(), q.data(), qd.data(), c.data());
    model::gravity(params.data(), q.data(), g.data());
    EXPECT_TRUE(close(Vector(c * qd + g), dyngen::nonlinear_effects(changed, q, qd)))
        << "state " << s;
    model::friction(params.data(), qd.data(), f.data());
    EXPECT_TRUE(close(f, dyngen::friction_torque(changed, qd))) << "state " << s;
    Vector cv, h;
    model::coriolis_vector(params.data(), q.data(), qd.data(), cv.data());
    EXPECT_TRUE(close(Vector(cv + g), dyngen::nonlinear_effects(changed, q, qd))) << "state " << s;
    model::mass_matrix_and_nonlinear_effects(params.data(), q.data(), qd.data(), b.data(),
                                             h.data());
    EXPECT_TRUE(close(Vector(b * qdd + h), dyngen::inverse_dynamics(changed, q, qd, qdd)))
        << "state " << s;
    const double t = model::kinetic_energy(params.data(), q.data(), qd.data());
    const double t_ref = dyngen::kinetic_energy(changed, q, qd);
    EXPECT_NEAR(t, t_ref, kRelativeTolerance * (std::abs(t_ref) + 1.0)) << "state " << s;
  }
}
#endif

#ifdef DYNGEN_CHRISTOFFEL
// christoffel_symbols: c_ijk = 1/2 (db_ij/dq_k + db_ik/dq_j - db_jk/dq_i) against central
// differences of the generated B, symmetric in j, k, and C_ij = sum_k c_ijk qd_k.
TEST_F(GeneratedModel, ChristoffelSymbolsMatchDerivativesOfB) {
  const double h = 1e-6;
  constexpr int n = kDof;
  for (int s = 0; s < kStates / 10; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    std::vector<double> gamma(n * n * n);
    model::christoffel_symbols(q.data(), gamma.data());
    std::vector<Matrix> db(n);  // db[k] = dB/dq_k
    for (int k = 0; k < n; ++k) {
      Vector dq = Vector::Zero();
      dq[k] = h;
      db[static_cast<size_t>(k)] = (mass_matrix(q + dq) - mass_matrix(q - dq)) / (2 * h);
    }
    Matrix c, c_from_gamma = Matrix::Zero();
    model::coriolis_matrix(q.data(), qd.data(), c.data());
    double scale = 1.0, error = 0.0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) {
          const double g = gamma[static_cast<size_t>((i * n + j) * n + k)];
          const double expected =
              0.5 * (db[static_cast<size_t>(k)](i, j) + db[static_cast<size_t>(j)](i, k) -
                     db[static_cast<size_t>(i)](j, k));
          scale = std::max(scale, std::abs(expected));
          error = std::max(error, std::abs(g - expected));
          EXPECT_EQ(g, gamma[static_cast<size_t>((i * n + k) * n + j)]);
          c_from_gamma(i, j) += g * qd[k];
        }
    EXPECT_LE(error, 1e-7 * scale) << "state " << s;
    EXPECT_TRUE(close(c_from_gamma, c)) << "state " << s;
  }
}
#endif

}  // namespace
