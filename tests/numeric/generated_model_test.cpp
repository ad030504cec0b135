// Every generated function of one robot against the runtime's numeric Newton-Euler checker
// (GeneratedModel), plus the structural properties of the model and the identities between its
// functions (GeneratedModelAlone, which needs no runtime). Compiled once, against the
// model-independent description of support/model_under_test.hpp; each robot variant links it with
// its own model_under_test.cpp (see CMakeLists.txt). The checks of functions only some variants
// have (--symbolic-params, --christoffel, --eigen, named frames, a --functions subset) are
// registered only for those variants.
#include <gtest/gtest.h>

#include "generated_model_fixture.hpp"

namespace {

using namespace dyngen_test_checks;  // NOLINT(build/namespaces)

TEST_F(GeneratedModel, InverseDynamicsMatchesNewtonEuler) {
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    const Vector tau = inverse_dynamics(q, qd, qdd);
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

TEST_F_IF(model().coriolis_matrix != nullptr, GeneratedModel,
          CoriolisAndGravityMatchNewtonEulerWithZeroAcceleration) {
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    const Matrix c = coriolis_matrix(q, qd);
    const Vector g = gravity(q);
    const Vector cqd_g = c * qd + g;
    EXPECT_TRUE(close(cqd_g, dyngen::nonlinear_effects(chain_, q, qd))) << "state " << s;
    EXPECT_TRUE(close(g, dyngen::gravity_torque(chain_, q))) << "state " << s;
  }
}

// The controller-loop functions: C qd without forming C, h = C qd + friction + g, and B with h
// in one pass (where the header has it), against Newton-Euler and the friction of the chain.
TEST_F(GeneratedModel, CoriolisVectorAndNonlinearEffectsMatchNewtonEuler) {
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    Vector c = vector(), h = vector(), h_fused = vector();
    model().coriolis_vector(q.data(), qd.data(), c.data());
    const Vector g = gravity(q);
    EXPECT_TRUE(close(Vector(c + g), dyngen::nonlinear_effects(chain_, q, qd))) << "state " << s;
    const Vector expected_h =
        dyngen::nonlinear_effects(chain_, q, qd) + dyngen::friction_torque(chain_, qd);
    model().nonlinear_effects(q.data(), qd.data(), h.data());
    EXPECT_TRUE(close(h, expected_h)) << "state " << s;
    if (!model().mass_matrix_and_nonlinear_effects) continue;
    Matrix b = matrix();
    model().mass_matrix_and_nonlinear_effects(q.data(), qd.data(), b.data(), h_fused.data());
    EXPECT_TRUE(close(b, dyngen::mass_matrix(chain_, q))) << "state " << s;
    EXPECT_TRUE(close(h_fused, expected_h)) << "state " << s;
    // tau = B qdd + h is inverse_dynamics.
    const Vector tau = inverse_dynamics(q, qd, qdd);
    EXPECT_TRUE(close(Vector(b * qdd + h_fused), tau)) << "state " << s;
  }
}

// The header's struct Model and the runtime's ChainModel give the runtime's generic algorithms
// (dyngen/model.hpp) the same model: one through the closed forms, one through Newton-Euler.
// model_under_test.cpp instantiates the generic helpers over the struct at its fixed size (and
// asserts Model::kDof); here are their results.
TEST_F(GeneratedModel, ModelStructAgreesWithChainModel) {
  const dyngen_test::ModelStruct& generated = model().model_struct;
  const dyngen::ChainModel numeric(chain_);
  ASSERT_EQ(numeric.dof(), n_);
  for (int i = 0; i < n_; ++i) {
    EXPECT_EQ(generated.is_prismatic(i), numeric.is_prismatic(i));
    EXPECT_EQ(generated.position_lower(i), model().position_lower[i]);
    EXPECT_EQ(generated.effort_limit(i), model().effort_limit[i]);
  }
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    const Eigen::VectorXd qx = q, qdx = qd, qddx = qdd;
    Matrix b = matrix();
    generated.mass_matrix(q.data(), b.data());
    EXPECT_TRUE(close(b, dyngen::mass_matrix(numeric, qx)));
    Vector h = vector(), c = vector(), g = vector(), f = vector(), tau = vector();
    generated.nonlinear_effects(q.data(), qd.data(), h.data());
    EXPECT_TRUE(close(h, dyngen::nonlinear_effects(numeric, qx, qdx)));
    generated.coriolis_vector(q.data(), qd.data(), c.data());
    EXPECT_TRUE(close(c, dyngen::coriolis_vector(numeric, qx, qdx)));
    generated.gravity(q.data(), g.data());
    EXPECT_TRUE(close(g, dyngen::gravity(numeric, qx)));
    generated.friction(qd.data(), f.data());
    EXPECT_TRUE(close(f, dyngen::friction(numeric, qdx)));
    generated.inverse_dynamics(q.data(), qd.data(), qdd.data(), tau.data());
    EXPECT_TRUE(close(tau, dyngen::inverse_dynamics(numeric, qx, qdx, qddx)));
    Jacobian j = jacobian_matrix();
    generated.jacobian(q.data(), j.data());
    EXPECT_TRUE(close(j, dyngen::jacobian(numeric, qx)));
    // ChainModel's Jdot qd comes from the Newton-Euler forward recursion, exactly.
    Eigen::Matrix<double, 6, 1> jdot_qd;
    generated.jacobian_dot_qd(q.data(), qd.data(), jdot_qd.data());
    EXPECT_TRUE(close(jdot_qd, dyngen::jacobian_dot_qd(numeric, qx, qdx)));
    Pose tool;
    generated.tool_pose(q.data(), tool.data());
    EXPECT_TRUE(close(tool, dyngen::tool_pose(numeric, qx).matrix()));
    const Eigen::Matrix<double, 1, 1> energy{generated.total_energy(q.data(), qd.data())},
        expected_energy{dyngen::total_energy(numeric, qx, qdx)};
    EXPECT_TRUE(close(energy, expected_energy));
  }
}

// The Eigen adaptor returns exactly what the array functions write (same code, no copy in
// between), in fixed-size types (their sizes are asserted in model_under_test.cpp). Both call the
// one instantiation of each function (header_compile_check.cpp), so equality is exact.
TEST_F_IF(model().eigen != nullptr, GeneratedModel, EigenAdaptorMatchesArrayFunctions) {
  const dyngen_test::EigenAdaptor& eigen = *model().eigen;
  for (int s = 0; s < 10; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    Vector tau = vector(), c = vector(), h = vector(), g = vector(), out = vector();
    model().inverse_dynamics(q.data(), qd.data(), qdd.data(), tau.data());
    eigen.inverse_dynamics(q.data(), qd.data(), qdd.data(), out.data());
    EXPECT_EQ(out, tau);
    model().coriolis_vector(q.data(), qd.data(), c.data());
    eigen.coriolis_vector(q.data(), qd.data(), out.data());
    EXPECT_EQ(out, c);
    model().gravity(q.data(), g.data());
    eigen.gravity(q.data(), out.data());
    EXPECT_EQ(out, g);
    Matrix b = matrix();
    eigen.mass_matrix(q.data(), b.data());
    EXPECT_EQ(b, mass_matrix(q));
    Matrix b2 = matrix(), b3 = matrix();
    Vector h2 = vector();
    eigen.mass_matrix_and_nonlinear_effects(q.data(), qd.data(), b2.data(), h2.data());
    model().mass_matrix_and_nonlinear_effects(q.data(), qd.data(), b3.data(), h.data());
    EXPECT_EQ(b2, b3);
    EXPECT_EQ(h2, h);
    Pose p;
    eigen.forward_kinematics(q.data(), p.data());
    EXPECT_EQ(p, pose(q));
    Jacobian j = jacobian_matrix();
    eigen.jacobian(q.data(), j.data());
    EXPECT_EQ(j, jacobian(q));
    EXPECT_EQ(eigen.kinetic_energy(q.data(), qd.data()),
              model().kinetic_energy(q.data(), qd.data()));
    Matrix y(n_, model().num_standard_params);
    eigen.regressor(q.data(), qd.data(), qdd.data(), y.data());
    const Eigen::Map<const Eigen::VectorXd> standard(model().params, model().num_standard_params);
    EXPECT_TRUE(close(Vector(y * standard), tau));
    if (eigen.inverse_dynamics_with_parameters) {  // --symbolic-params
      eigen.inverse_dynamics_with_parameters(model().params, q.data(), qd.data(), qdd.data(),
                                             out.data());
      EXPECT_EQ(out, tau);
    }
  }
}

TEST_F(GeneratedModel, FrictionMatchesChain) {
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd, f = vector();
    random_state(q, qd, qdd);
    if (s == 0) qd.setZero();  // Coulomb friction vanishes at rest
    model().friction(qd.data(), f.data());
    EXPECT_TRUE(close(f, dyngen::friction_torque(chain_, qd))) << "state " << s;
  }
}

TEST_F(GeneratedModel, ForwardKinematicsAndJacobianMatchChain) {
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    const Pose expected = dyngen::forward_kinematics(chain_, q).matrix();
    EXPECT_TRUE(close(pose(q), expected)) << "state " << s;
    const Eigen::MatrixXd expected_j = dyngen::geometric_jacobian(chain_, q);
    EXPECT_TRUE(close(jacobian(q), expected_j)) << "state " << s;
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
TEST_F_IF(model().coriolis_matrix != nullptr, GeneratedModel, BdotMinusTwoCIsSkewSymmetric) {
  const double h = 1e-6;
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    const Matrix bdot = (mass_matrix(q + h * qd) - mass_matrix(q - h * qd)) / (2 * h);
    const Matrix c = coriolis_matrix(q, qd);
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
    const Jacobian j = jacobian(q);
    const Pose p = pose(q);
    Jacobian numeric = jacobian_matrix();
    for (int k = 0; k < n_; ++k) {
      Vector dq = Vector::Zero(n_);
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
    const double t = model().kinetic_energy(q.data(), qd.data());
    const double u = model().potential_energy(q.data());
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
    const Vector qp = q + h * qd, qm = q - h * qd;
    const Jacobian plus = jacobian(qp), minus = jacobian(qm);
    const Eigen::Matrix<double, 6, 1> expected = (plus - minus) / (2 * h) * qd;
    Eigen::Matrix<double, 6, 1> jdot_qd;
    model().jacobian_dot_qd(q.data(), qd.data(), jdot_qd.data());
    EXPECT_TRUE(close(jdot_qd, expected, 1e-7)) << "state " << s;
  }
}

// The contract: the same template instantiates for float without double arithmetic (the float
// instantiation is header_compile_check.cpp's, compiled with the contract's strict flags).
TEST_F_IF(model().inverse_dynamics_float != nullptr, GeneratedModel,
          FloatInstantiationAgreesWithDouble) {
  Vector q, qd, qdd;
  random_state(q, qd, qdd);
  const Vector tau = inverse_dynamics(q, qd, qdd);
  const Eigen::VectorXf qf = q.cast<float>(), qdf = qd.cast<float>(), qddf = qdd.cast<float>();
  Eigen::VectorXf tauf(n_);
  model().inverse_dynamics_float(qf.data(), qdf.data(), qddf.data(), tauf.data());
  EXPECT_TRUE(close(tauf.cast<double>(), tau, 1e-3));
}

// Linearity in the parameters (Sec. 7.2.2): Y kParams = tau, with friction.
TEST_F_IF(model().regressor != nullptr, GeneratedModel, RegressorTimesParametersIsInverseDynamics) {
  const int p = model().num_standard_params;
  const Eigen::Map<const Eigen::VectorXd> params(model().params, p);
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    Matrix y(n_, p);
    model().regressor(q.data(), qd.data(), qdd.data(), y.data());
    const Vector tau = inverse_dynamics(q, qd, qdd);
    EXPECT_TRUE(close(Vector(y * params), tau)) << "state " << s;
  }
}

// The base parameters: Yb base_parameters(kParams) = tau; Yb has full column rank over stacked
// random states; kNumBaseParams is the numeric rank of the stacked full regressor.
TEST_F_IF(model().regressor&& model().base_regressor&& model().base_parameters, GeneratedModel,
          BaseRegressorIsFullRankAndReproducesTorques) {
  const int p = model().num_standard_params, b = model().num_base_params;
  Eigen::VectorXd base(b);
  model().base_parameters(model().params, base.data());
  const int samples = 3 * p / n_ + 10;
  Eigen::MatrixXd stacked_y(samples * n_, p), stacked_yb(samples * n_, b);
  for (int s = 0; s < samples; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    Matrix y(n_, p), yb(n_, b);
    model().regressor(q.data(), qd.data(), qdd.data(), y.data());
    model().base_regressor(q.data(), qd.data(), qdd.data(), yb.data());
    const Vector tau = inverse_dynamics(q, qd, qdd);
    EXPECT_TRUE(close(Vector(yb * base), tau)) << "state " << s;
    stacked_y.middleRows(s * n_, n_) = y;
    stacked_yb.middleRows(s * n_, n_) = yb;
    // And at rest, where the Coulomb torques vanish but not a friction offset.
    const Vector rest = Vector::Zero(n_);
    Matrix yb_rest(n_, b);
    model().base_regressor(q.data(), rest.data(), qdd.data(), yb_rest.data());
    EXPECT_TRUE(close(Vector(yb_rest * base), inverse_dynamics(q, rest, qdd)))
        << "at rest, state " << s;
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

// With the marked lengths among the parameters and the regrouping as formulas in them
// (kBaseParametersFollowLengths): Yb(params) base_parameters(params) = tau(params) at other
// lengths too, every length scaled by its own factor in [0.7, 1.3].
TEST_F_IF(model()
              .base_parameters_follow_lengths&& model()
              .with_parameters&& model()
              .with_parameters->base_regressor&& model()
              .base_parameters,
          GeneratedModel, BaseParametersHoldAtOtherLengths) {
  const dyngen_test::WithParameters& with = *model().with_parameters;
  std::uniform_real_distribution<double> factor(0.7, 1.3);
  Eigen::VectorXd params = Eigen::Map<const Eigen::VectorXd>(model().params, model().num_params);
  for (int k = model().num_standard_params; k < model().num_params; ++k) params[k] *= factor(rng_);
  const int b = model().num_base_params;
  Eigen::VectorXd base(b);
  model().base_parameters(params.data(), base.data());
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd, tau = vector();
    random_state(q, qd, qdd);
    Matrix yb(n_, b);
    with.base_regressor(params.data(), q.data(), qd.data(), qdd.data(), yb.data());
    with.inverse_dynamics(params.data(), q.data(), qd.data(), qdd.data(), tau.data());
    EXPECT_TRUE(close(Vector(yb * base), tau)) << "state " << s;
  }
}

// kParams is the robot file's standard parameter vector, as the runtime computes it from the chain.
TEST_F(GeneratedModel, ParameterVectorMatchesChain) {
  const Eigen::VectorXd expected = dyngen::standard_parameters(chain_);
  ASSERT_GE(model().num_params, expected.size());  // marked lengths follow with --symbolic-params
  const Eigen::Map<const Eigen::VectorXd> actual(model().params, expected.size());
  EXPECT_TRUE(close(actual, expected, 1e-15));
}

// With --symbolic-params one header serves any parameter values: a chain with every mass, first
// moment, inertia, rotor inertia and friction coefficient changed must still agree with the
// runtime's Newton-Euler when its parameter vector is passed.
TEST_F_IF(model().with_parameters != nullptr, GeneratedModel,
          OtherParametersMatchNewtonEulerOfTheChangedChain) {
  const dyngen_test::WithParameters& with = *model().with_parameters;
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
  Eigen::VectorXd params(model().num_params);
  params << standard, Eigen::Map<const Eigen::VectorXd>(model().params + standard.size(),
                                                        model().num_params - standard.size());
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd, tau = vector(), g = vector(), f = vector();
    random_state(q, qd, qdd);
    with.inverse_dynamics(params.data(), q.data(), qd.data(), qdd.data(), tau.data());
    EXPECT_TRUE(close(tau, dyngen::inverse_dynamics(changed, q, qd, qdd))) << "state " << s;
    Matrix b = matrix(), c = matrix();
    with.mass_matrix(params.data(), q.data(), b.data());
    EXPECT_TRUE(close(b, Eigen::MatrixXd(dyngen::mass_matrix(changed, q)))) << "state " << s;
    with.coriolis_matrix(params.data(), q.data(), qd.data(), c.data());
    with.gravity(params.data(), q.data(), g.data());
    EXPECT_TRUE(close(Vector(c * qd + g), dyngen::nonlinear_effects(changed, q, qd)))
        << "state " << s;
    with.friction(params.data(), qd.data(), f.data());
    EXPECT_TRUE(close(f, dyngen::friction_torque(changed, qd))) << "state " << s;
    Vector cv = vector(), h = vector();
    with.coriolis_vector(params.data(), q.data(), qd.data(), cv.data());
    EXPECT_TRUE(close(Vector(cv + g), dyngen::nonlinear_effects(changed, q, qd))) << "state " << s;
    with.mass_matrix_and_nonlinear_effects(params.data(), q.data(), qd.data(), b.data(), h.data());
    EXPECT_TRUE(close(Vector(b * qdd + h), dyngen::inverse_dynamics(changed, q, qd, qdd)))
        << "state " << s;
    const double t = with.kinetic_energy(params.data(), q.data(), qd.data());
    const double t_ref = dyngen::kinetic_energy(changed, q, qd);
    EXPECT_NEAR(t, t_ref, kRelativeTolerance * (std::abs(t_ref) + 1.0)) << "state " << s;
  }
}

// christoffel_symbols: c_ijk = 1/2 (db_ij/dq_k + db_ik/dq_j - db_jk/dq_i) against central
// differences of the generated B, symmetric in j, k, and C_ij = sum_k c_ijk qd_k.
TEST_F_IF(model().christoffel_symbols != nullptr, GeneratedModel,
          ChristoffelSymbolsMatchDerivativesOfB) {
  const double h = 1e-6;
  const int n = n_;
  for (int s = 0; s < kStates / 10; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    std::vector<double> gamma(static_cast<size_t>(n * n * n));
    model().christoffel_symbols(q.data(), gamma.data());
    std::vector<Matrix> db(static_cast<size_t>(n));  // db[k] = dB/dq_k
    for (int k = 0; k < n; ++k) {
      Vector dq = Vector::Zero(n);
      dq[k] = h;
      db[static_cast<size_t>(k)] = (mass_matrix(q + dq) - mass_matrix(q - dq)) / (2 * h);
    }
    const Matrix c = coriolis_matrix(q, qd);
    Matrix c_from_gamma = Matrix::Zero(n, n);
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

// ---- Trees and named frames --------------------------------------------------------------------

/// The axial vector of the skew part of dR R^T: the angular velocity whose rotation rate is dR.
Eigen::Vector3d angular_rate(const Eigen::Matrix3d& dr, const Eigen::Matrix3d& r) {
  const Eigen::Matrix3d w = dr * r.transpose();
  return Eigen::Vector3d(w(2, 1), w(0, 2), w(1, 0));
}

// kParent describes a tree with parents first, and what the functions compute follows it exactly:
// B couples no two joints on different branches (neither on the other's path to the base), a
// Jacobian column is zero for a joint off its frame's path, and a frame's pose does not depend on
// such a joint at all. The generated code has literal zeros there and never reads those joints, so
// every comparison is exact. (A serial chain has no such pairs: only kParent is checked there.)
TEST_F(GeneratedModelAlone, EntriesAcrossBranchesAreExactZeros) {
  // on_path[j][i]: joint j moves the link of joint i (j is i or one of its ancestors).
  std::vector<std::vector<bool>> on_path(n_, std::vector<bool>(n_, false));
  for (int i = 0; i < n_; ++i) {
    ASSERT_GE(model().parent[i], -1);
    ASSERT_LT(model().parent[i], i) << "parents come first";
    for (int k = i; k >= 0; k = model().parent[k]) on_path[k][i] = true;
  }
  const auto moves = [&](int joint, int link) { return link >= 0 && on_path[joint][link]; };
  for (int s = 0; s < 10; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    const Matrix b = mass_matrix(q);
    for (int i = 0; i < n_; ++i)
      for (int j = 0; j < n_; ++j)
        if (!moves(i, j) && !moves(j, i)) {
          EXPECT_EQ(b(i, j), 0.0) << "B(" << i << ", " << j << ")";
        }
    const Jacobian j_tool = jacobian(q);  // the tool is on the last joint's link
    for (int j = 0; j < n_; ++j)
      if (!moves(j, n_ - 1)) {
        EXPECT_TRUE(j_tool.col(j).isZero(0.0)) << "J column " << j;
      }
    if (!model().frame_poses || !model().frame_jacobians) continue;
    const Matrix poses = frame_poses(q), jf = frame_jacobians(q);
    for (int f = 0; f < frames(); ++f) {
      const int link = model().frame_link[f];
      // Every joint off the frame's path moved at once: the pose must not change by a bit.
      Vector moved = q;
      for (int j = 0; j < n_; ++j)
        if (!moves(j, link)) moved[j] += 0.1 * (j + 1);
      EXPECT_EQ(Matrix(frame_poses(moved).middleRows(4 * f, 4)), Matrix(poses.middleRows(4 * f, 4)))
          << model().frame_names[f];
      for (int j = 0; j < n_; ++j) {
        if (!moves(j, link)) {
          EXPECT_TRUE(jf.block(6 * f, j, 6, 1).isZero(0.0))
              << model().frame_names[f] << ", column " << j;
        }
      }
    }
  }
}

// Each frame's Jacobian against central differences of frame_poses: linear rows dp/dq, angular
// rows the axial vector of dR/dq R^T (as the tool's Jacobian above).
TEST_F_IF(model().frame_poses&& model().frame_jacobians, GeneratedModelAlone,
          FrameJacobiansMatchFiniteDifferencesOfFramePoses) {
  const double h = 1e-6;
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    const Matrix p = frame_poses(q);
    Matrix numeric(6 * frames(), n_);
    for (int k = 0; k < n_; ++k) {
      Vector dq = Vector::Zero(n_);
      dq[k] = h;
      const Matrix dp = (frame_poses(q + dq) - frame_poses(q - dq)) / (2 * h);
      for (int f = 0; f < frames(); ++f) {
        numeric.block<3, 1>(6 * f, k) = dp.block<3, 1>(4 * f, 3);
        numeric.block<3, 1>(6 * f + 3, k) =
            angular_rate(dp.block<3, 3>(4 * f, 0), p.block<3, 3>(4 * f, 0));
      }
    }
    EXPECT_TRUE(close(frame_jacobians(q), numeric, 1e-7)) << "state " << s;
  }
}

// Pinocchio's LOCAL: block f is diag(R_f^T, R_f^T) times the world-aligned block, R_f from
// frame_poses.
TEST_F_IF(model().frame_poses&& model().frame_jacobians&& model().frame_jacobians_local,
          GeneratedModelAlone, LocalFrameJacobiansAreWorldAlignedOnesInFrameAxes) {
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    const Matrix p = frame_poses(q), world = frame_jacobians(q);
    Matrix expected(6 * frames(), n_);
    for (int f = 0; f < frames(); ++f) {
      const Eigen::Matrix3d rt = p.block<3, 3>(4 * f, 0).transpose();
      expected.middleRows(6 * f, 3) = rt * world.middleRows(6 * f, 3);
      expected.middleRows(6 * f + 3, 3) = rt * world.middleRows(6 * f + 3, 3);
    }
    EXPECT_TRUE(close(frame_jacobians_local(q), expected)) << "state " << s;
  }
}

// The loop closures: J_c is phi's derivative and Jdot_c qd the rate of J_c along qd (central
// differences; the robots' loops are point loops, for which d phi/dt = J_c qd everywhere), and
// phi is the difference of the runtime's frame positions.
TEST_F_IF(model().loop_residual != nullptr, GeneratedModel, LoopFunctionsMatchFiniteDifferences) {
  const int rows = model().num_loop_rows;
  const auto phi = [&](const Vector& q) {
    Vector out(rows);
    model().loop_residual(q.data(), out.data());
    return out;
  };
  const auto jc = [&](const Vector& q) {
    Matrix out(rows, n_);
    model().loop_jacobian(q.data(), out.data());
    return out;
  };
  const double h = 1e-6;
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    Matrix numeric(rows, n_);
    for (int k = 0; k < n_; ++k) {
      Vector dq = Vector::Zero(n_);
      dq[k] = h;
      numeric.col(k) = (phi(q + dq) - phi(q - dq)) / (2 * h);
    }
    EXPECT_TRUE(close(jc(q), numeric, 1e-7)) << "state " << s;
    Vector jdot_qd(rows);
    model().loop_jacobian_dot_qd(q.data(), qd.data(), jdot_qd.data());
    const Vector expected = (jc(q + h * qd) - jc(q - h * qd)) / (2 * h) * qd;
    EXPECT_TRUE(close(jdot_qd, expected, 1e-7)) << "state " << s;
  }
}

// The generated loop functions are the runtime's closed chain's (dyngen/closed_chain.hpp) on the
// robot file's tree and loops: phi, J_c and Jdot_c qd at random states.
TEST_F_IF(model().loop_residual != nullptr, GeneratedModel,
          LoopFunctionsMatchTheRuntimeClosedChain) {
  const dyngen::model::RobotModel robot = dyngen::model::load_robot(model().robot_file);
  std::vector<dyngen::LoopClosure> loops;
  for (const dyngen::model::LoopClosure& loop : robot.loops) {
    const dyngen::LoopConstraint kind =
        loop.constraint == dyngen::model::LoopConstraint::kPlanarPoint
            ? dyngen::LoopConstraint::kPlanarPoint
        : loop.constraint == dyngen::model::LoopConstraint::kPoint ? dyngen::LoopConstraint::kPoint
                                                                   : dyngen::LoopConstraint::kFrame;
    loops.push_back({loop.frame_a, loop.frame_b, kind, loop.normal_axis});
  }
  const dyngen::ClosedChain closed(chain_, loops, {}, robot.actuated);
  const int rows = model().num_loop_rows;
  ASSERT_EQ(closed.rows(), rows);
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    Vector phi(rows), jdot_qd(rows);
    Matrix jc(rows, n_);
    model().loop_residual(q.data(), phi.data());
    model().loop_jacobian(q.data(), jc.data());
    model().loop_jacobian_dot_qd(q.data(), qd.data(), jdot_qd.data());
    EXPECT_TRUE(close(phi, closed.residual(q))) << "state " << s;
    EXPECT_TRUE(close(jc, Matrix(closed.constraint_jacobian(q)))) << "state " << s;
    EXPECT_TRUE(close(jdot_qd, closed.constraint_jacobian_dot_qd(q, qd))) << "state " << s;
  }
}

// Jdot qd per frame against central differences of frame_jacobians along qd.
TEST_F_IF(model().frame_jacobians&& model().frame_jacobians_dot_qd, GeneratedModelAlone,
          FrameJacobiansDotQdMatchFiniteDifferences) {
  const double h = 1e-6;
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    const Vector expected =
        (frame_jacobians(q + h * qd) - frame_jacobians(q - h * qd)) / (2 * h) * qd;
    EXPECT_TRUE(close(frame_jacobians_dot_qd(q, qd), expected, 1e-7)) << "state " << s;
  }
}

// tau = inverse_dynamics + sum_f J_f^T h_f, J_f from frame_jacobians.
TEST_F_IF(model().frame_jacobians&& model().inverse_dynamics_with_wrenches, GeneratedModelAlone,
          InverseDynamicsWithWrenchesAddsJacobianTransposeWrenches) {
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    const Matrix h = random_wrenches();
    Vector tau = vector();
    model().inverse_dynamics_with_wrenches(q.data(), qd.data(), qdd.data(), h.data(), tau.data());
    const Matrix j = frame_jacobians(q);
    Vector expected = inverse_dynamics(q, qd, qdd);
    for (int f = 0; f < frames(); ++f)
      expected += j.middleRows(6 * f, 6).transpose() * h.row(f).transpose();
    EXPECT_TRUE(close(tau, expected)) << "state " << s;
  }
}

// The frame functions against the runtime's frame_pose, frame_jacobian (both axes) and
// frame_jacobian_dot_qd of the chain's frame of the same name.
TEST_F_IF(model().frame_poses != nullptr, GeneratedModel, FrameKinematicsMatchChain) {
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    const Matrix poses = frame_poses(q);
    const Matrix world = model().frame_jacobians ? frame_jacobians(q) : Matrix();
    const Matrix local = model().frame_jacobians_local ? frame_jacobians_local(q) : Matrix();
    const Vector jdot_qd =
        model().frame_jacobians_dot_qd ? frame_jacobians_dot_qd(q, qd) : Vector();
    for (int f = 0; f < frames(); ++f) {
      const int k = chain_frame(f);
      const char* name = model().frame_names[f];
      EXPECT_TRUE(
          close(Matrix(poses.middleRows(4 * f, 4)), dyngen::frame_pose(chain_, q, k).matrix()))
          << name << ", state " << s;
      if (model().frame_jacobians) {
        EXPECT_TRUE(close(Matrix(world.middleRows(6 * f, 6)), dyngen::frame_jacobian(chain_, q, k)))
            << name << ", state " << s;
      }
      if (model().frame_jacobians_local) {
        EXPECT_TRUE(close(Matrix(local.middleRows(6 * f, 6)),
                          dyngen::frame_jacobian(chain_, q, k, dyngen::JacobianFrame::kLocal)))
            << name << ", state " << s;
      }
      if (model().frame_jacobians_dot_qd) {
        EXPECT_TRUE(close(Vector(jdot_qd.segment(6 * f, 6)),
                          dyngen::frame_jacobian_dot_qd(chain_, q, qd, k)))
            << name << ", state " << s;
      }
    }
  }
}

// inverse_dynamics_with_wrenches against the runtime's Newton-Euler with the same wrenches at the
// chain's frames (applied inside its backward recursion, not through J^T).
TEST_F_IF(model().inverse_dynamics_with_wrenches != nullptr, GeneratedModel,
          InverseDynamicsWithWrenchesMatchesNewtonEuler) {
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    const Matrix h = random_wrenches();
    Vector tau = vector();
    model().inverse_dynamics_with_wrenches(q.data(), qd.data(), qdd.data(), h.data(), tau.data());
    dyngen::InverseDynamicsOptions options;
    for (int f = 0; f < frames(); ++f)
      options.frame_wrenches.push_back(
          {chain_frame(f), dyngen::Vector6(h.row(f).transpose()), dyngen::WrenchFrame::kWorld});
    EXPECT_TRUE(close(tau, dyngen::inverse_dynamics(chain_, q, qd, qdd, options))) << "state " << s;
  }
}

}  // namespace
