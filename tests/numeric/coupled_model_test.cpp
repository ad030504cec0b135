// A robot with coupled joints (robot.yaml `coupling:`, URDF <mimic>): every generated function of
// the reduced model against the runtime's numeric model of the open tree with the coupling
// imposed (Siciliano et al., *Robotics*, Sec. 7.3.3): with q_tree = A q + b and A constant,
//   B = A^T B_tree A, h = A^T h_tree(A qd), tau = A^T tau_tree(A qdd), J = J_tree A,
// and the properties the reduced model must keep (Y pi = tau, Bdot - 2C skew-symmetric).
// A robot file's frames named closure_on_* (the parallelogram's two sides of the closure point)
// must coincide at every state: the couplings do close the loop.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <random>
#include <string>

#include "dyngen/closed_chain.hpp"
#include "dyngen/kinematics.hpp"
#include "dyngen/model.hpp"
#include "dyngen/rnea.hpp"
#include "model/exact_number.hpp"
#include "model/robot_loader.hpp"
#include "support/chain_from_model.hpp"
#include "support/model_under_test.hpp"

namespace {

const dyngen_test::ModelUnderTest& model() { return dyngen_test::model_under_test(); }

using Vector = Eigen::VectorXd;
using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

constexpr int kStates = 50;

template <class A, class B>
::testing::AssertionResult close(const A& actual, const B& expected, double tol = 1e-10) {
  const double scale = expected.cwiseAbs().maxCoeff();
  const double error = (actual - expected).cwiseAbs().maxCoeff();
  if (error <= tol * scale || error <= 1e-12) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "max error " << error << " vs scale " << scale << "\nactual:\n"
         << actual << "\nexpected:\n"
         << expected;
}

dyngen::model::UrdfOptions urdf_options() {
  dyngen::model::UrdfOptions options;
  options.gravity = {0, 0, GiNaC::numeric(-981, 100)};
  return options;
}

class CoupledModel : public ::testing::Test {
 protected:
  CoupledModel()
      : robot_(dyngen::model::load_robot(model().robot_file, {}, urdf_options())),
        chain_(dyngen::chain_from_model(robot_)),
        n_(model().dof),
        a_(Matrix::Zero(robot_.dof(), model().dof)),
        b_(Vector::Zero(robot_.dof())) {
    const std::vector<int> independent = robot_.independent_joints();
    for (int i = 0; i < n_; ++i) a_(independent[static_cast<size_t>(i)], i) = 1;
    for (int j = 0; j < robot_.dof(); ++j)
      if (const auto& coupling = robot_.joints[static_cast<size_t>(j)].coupling) {
        for (const auto& term : coupling->terms) {
          int i = 0;
          while (independent[static_cast<size_t>(i)] != term.joint) ++i;
          a_(j, i) = dyngen::model::to_double(term.coefficient);
        }
        b_(j) = dyngen::model::to_double(coupling->offset);
      }
  }

  void random_state(Vector& q, Vector& qd, Vector& qdd) {
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    q.resize(n_), qd.resize(n_), qdd.resize(n_);
    for (int i = 0; i < n_; ++i) {
      const double lo = model().position_lower[i], hi = model().position_upper[i];
      q(i) = std::isfinite(lo) && std::isfinite(hi) ? lo + (hi - lo) * (unit(rng_) + 1) / 2
                                                    : 2 * unit(rng_);
      qd(i) = 1.5 * unit(rng_);
      qdd(i) = 2 * unit(rng_);
    }
  }
  /// The chain's frames named closure_on_* (the parallelogram's two sides of its closure point).
  std::vector<int> closure_frames() const {
    std::vector<int> frames;
    for (size_t f = 0; f < chain_.frames.size(); ++f)
      if (chain_.frames[f].name.rfind("closure_on_", 0) == 0) frames.push_back(static_cast<int>(f));
    return frames;
  }

  void expect_constrained_dynamics_agree(const dyngen::ClosedChain& closed) {
    const std::vector<int> independent = robot_.independent_joints();
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int s = 0; s < kStates; ++s) {
      Vector q, qd, qdd;
      random_state(q, qd, qdd);
      Vector tau(n_);
      for (int i = 0; i < n_; ++i) tau(i) = 5 * unit(rng_);
      Matrix b = matrix(n_, n_);
      Vector h(n_);
      model().mass_matrix(q.data(), b.data());
      model().nonlinear_effects(q.data(), qd.data(), h.data());
      const Vector reduced = b.llt().solve(tau - h);
      if (model().forward_dynamics) {  // the generated B^-1 (tau - h), factored as L^T D L
        Vector generated(n_);
        model().forward_dynamics(q.data(), qd.data(), tau.data(), generated.data());
        EXPECT_TRUE(close(generated, reduced)) << "state " << s;
      }
      if (model().inverse_mass_matrix) {
        Matrix binv = matrix(n_, n_);
        model().inverse_mass_matrix(q.data(), binv.data());
        EXPECT_TRUE(close(Matrix(b * binv), Matrix(Matrix::Identity(n_, n_)))) << "state " << s;
      }
      Vector tau_tree = Vector::Zero(robot_.dof());
      for (int i = 0; i < n_; ++i) tau_tree(independent[static_cast<size_t>(i)]) = tau(i);
      const dyngen::ConstrainedDynamics constrained =
          dyngen::constrained_forward_dynamics(closed, tree(q), rates(qd), tau_tree);
      Vector independent_qdd(n_);
      for (int i = 0; i < n_; ++i)
        independent_qdd(i) = constrained.qdd(independent[static_cast<size_t>(i)]);
      EXPECT_TRUE(close(independent_qdd, reduced, 1e-9)) << "state " << s;
      EXPECT_TRUE(close(constrained.qdd, Vector(a_ * reduced), 1e-9)) << "state " << s;
    }
  }

  Vector tree(const Vector& q) const { return a_ * q + b_; }
  Vector rates(const Vector& qd) const { return a_ * qd; }
  Matrix matrix(int rows, int cols) const { return Matrix::Zero(rows, cols); }

  dyngen::model::RobotModel robot_;
  dyngen::Chain chain_;
  const int n_;
  Matrix a_;  // dq_tree / dq
  Vector b_;  // q_tree at q = 0
  std::mt19937 rng_{20261217};
};

TEST_F(CoupledModel, HasFewerCoordinatesThanJoints) {
  EXPECT_LT(n_, robot_.dof());
  EXPECT_EQ(n_, static_cast<int>(robot_.independent_joints().size()));
}

TEST_F(CoupledModel, DynamicsAreTheTreesProjected) {
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    const Vector qt = tree(q), qdt = rates(qd), qddt = rates(qdd);
    const Matrix at = a_.transpose();
    Matrix b = matrix(n_, n_);
    model().mass_matrix(q.data(), b.data());
    EXPECT_TRUE(close(b, Matrix(at * dyngen::mass_matrix(chain_, qt) * a_))) << "state " << s;
    Vector tau(n_), g(n_), h(n_), c(n_), f(n_);
    model().inverse_dynamics(q.data(), qd.data(), qdd.data(), tau.data());
    EXPECT_TRUE(close(tau, Vector(at * dyngen::inverse_dynamics(chain_, qt, qdt, qddt))));
    model().gravity(q.data(), g.data());
    EXPECT_TRUE(close(g, Vector(at * dyngen::gravity_torque(chain_, qt))));
    model().friction(qd.data(), f.data());
    EXPECT_TRUE(close(f, Vector(at * dyngen::friction_torque(chain_, qdt))));
    model().nonlinear_effects(q.data(), qd.data(), h.data());
    EXPECT_TRUE(close(h, Vector(at * (dyngen::nonlinear_effects(chain_, qt, qdt) +
                                      dyngen::friction_torque(chain_, qdt)))));
    model().coriolis_vector(q.data(), qd.data(), c.data());
    EXPECT_TRUE(close(Vector(c + g), Vector(at * dyngen::nonlinear_effects(chain_, qt, qdt))));
    const double t = model().kinetic_energy(q.data(), qd.data());
    EXPECT_NEAR(t, 0.5 * qd.dot(b * qd), 1e-10 * (1 + std::abs(t)));
  }
}

// The reduced model's forward dynamics, B^-1 (tau - h), is the runtime's constrained forward
// dynamics of the open tree with the couplings as constraints (KKT, dyngen/closed_chain.hpp),
// the torques on the independent joints, none on the coupled ones.
TEST_F(CoupledModel, ForwardDynamicsIsTheConstrainedTreesWithCouplings) {
  std::vector<dyngen::JointCoupling> couplings;
  for (int j = 0; j < robot_.dof(); ++j)
    if (const auto& coupling = robot_.joints[static_cast<size_t>(j)].coupling) {
      dyngen::JointCoupling c{j, {}, dyngen::model::to_double(coupling->offset)};
      for (const auto& term : coupling->terms)
        c.terms.emplace_back(term.joint, dyngen::model::to_double(term.coefficient));
      couplings.push_back(c);
    }
  const dyngen::ClosedChain closed(chain_, {}, couplings, robot_.independent_joints());
  expect_constrained_dynamics_agree(closed);
}

// The same with the parallelogram closed as an implicit loop instead (its two closure_on_*
// frames coincide in the plane), on the tree without couplings: the explicit reduction and the
// runtime's loop closure describe one mechanism.
TEST_F(CoupledModel, ForwardDynamicsIsTheConstrainedTreesWithTheClosureLoop) {
  const std::vector<int> closure = closure_frames();
  if (closure.size() != 2) GTEST_SKIP() << "no pair of closure_on_* frames";
  const dyngen::LoopClosure loop{closure[0], closure[1], dyngen::LoopConstraint::kPlanarPoint, 2};
  const dyngen::ClosedChain closed(chain_, {loop}, {}, robot_.independent_joints());
  expect_constrained_dynamics_agree(closed);
}

TEST_F(CoupledModel, KinematicsAreTheTreesProjected) {
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    const Vector qt = tree(q);
    Eigen::Matrix<double, 4, 4, Eigen::RowMajor> pose;
    model().forward_kinematics(q.data(), pose.data());
    EXPECT_TRUE(close(pose, dyngen::forward_kinematics(chain_, qt).matrix()));
    Matrix j = matrix(6, n_);
    model().jacobian(q.data(), j.data());
    EXPECT_TRUE(close(j, Matrix(dyngen::geometric_jacobian(chain_, qt) * a_)));
    Eigen::Matrix<double, 6, 1> jdot_qd;
    model().jacobian_dot_qd(q.data(), qd.data(), jdot_qd.data());
    const dyngen::ChainModel numeric(chain_);
    EXPECT_TRUE(close(jdot_qd, dyngen::jacobian_dot_qd(numeric, Eigen::VectorXd(qt),
                                                       Eigen::VectorXd(rates(qd)))));
  }
}

TEST_F(CoupledModel, ClosureFramesCoincide) {
  std::vector<int> closure;
  for (int f = 0; f < model().num_frames; ++f)
    if (std::string(model().frame_names[f]).rfind("closure_on_", 0) == 0) closure.push_back(f);
  if (closure.size() != 2) GTEST_SKIP() << "no pair of closure_on_* frames";
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    std::vector<double> poses(16 * static_cast<size_t>(model().num_frames));
    model().frame_poses(q.data(), poses.data());
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(poses[16 * static_cast<size_t>(closure[0]) + 4 * static_cast<size_t>(k) + 3],
                  poses[16 * static_cast<size_t>(closure[1]) + 4 * static_cast<size_t>(k) + 3],
                  1e-12);
  }
}

TEST_F(CoupledModel, RegressorTimesParametersIsInverseDynamics) {
  if (!model().regressor) GTEST_SKIP() << "no regressor in this variant";
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    Matrix y = matrix(n_, model().num_standard_params);
    model().regressor(q.data(), qd.data(), qdd.data(), y.data());
    Vector tau(n_);
    model().inverse_dynamics(q.data(), qd.data(), qdd.data(), tau.data());
    const Eigen::Map<const Vector> pi(model().params, model().num_standard_params);
    EXPECT_TRUE(close(Vector(y * pi), tau)) << "state " << s;
  }
}

// With --symbolic-params, Y params = tau at any parameter values, the Coulomb parameters of a joint
// that follows several coordinates included (both leave them out: docs/robot-format.md).
TEST_F(CoupledModel, RegressorTimesOtherParametersIsInverseDynamics) {
  if (!model().regressor || !model().with_parameters) GTEST_SKIP() << "no --symbolic-params";
  std::uniform_real_distribution<double> change(-1.0, 1.0);
  Vector params = Eigen::Map<const Vector>(model().params, model().num_params);
  for (int k = 0; k < model().num_standard_params; ++k) params(k) += change(rng_);  // lengths kept
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    Matrix y = matrix(n_, model().num_standard_params);
    model().regressor(q.data(), qd.data(), qdd.data(), y.data());
    Vector tau(n_);
    model().with_parameters->inverse_dynamics(params.data(), q.data(), qd.data(), qdd.data(),
                                              tau.data());
    EXPECT_TRUE(close(Vector(y * params.head(model().num_standard_params)), tau)) << "state " << s;
  }
}

// Bdot - 2C is skew-symmetric (Sec. 7.1.3) for the reduced C too; Bdot by central differences
// of the generated B along qd.
TEST_F(CoupledModel, BdotMinusTwoCIsSkewSymmetric) {
  if (!model().coriolis_matrix) GTEST_SKIP() << "no coriolis_matrix in this variant";
  for (int s = 0; s < kStates; ++s) {
    Vector q, qd, qdd;
    random_state(q, qd, qdd);
    const double h = 1e-6;
    Matrix bp = matrix(n_, n_), bm = matrix(n_, n_), c = matrix(n_, n_);
    const Vector qp = q + h * qd, qm = q - h * qd;
    model().mass_matrix(qp.data(), bp.data());
    model().mass_matrix(qm.data(), bm.data());
    model().coriolis_matrix(q.data(), qd.data(), c.data());
    const Matrix n = (bp - bm) / (2 * h) - 2 * c;
    EXPECT_LT((n + n.transpose()).cwiseAbs().maxCoeff(), 1e-7 * (1 + c.cwiseAbs().maxCoeff()));
  }
}

}  // namespace
