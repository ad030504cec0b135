// The operational-space model (dyngen/operational_space.hpp) against its defining identities
// (Siciliano et al., *Robotics*, Sec. 7.8): on the redundant Panda (7 joints, 6- and
// 3-dimensional tasks), on the non-redundant PUMA 560 (square 6 x 6 J, where the book's
// non-redundant closed forms B_A = J^-T B J^-1, g_A = J^-T g must hold), and on the book's
// planar two-link arm.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <iostream>

#include "dyngen/operational_space.hpp"
#include "generated/panda.hpp"
#include "generated/planar2.hpp"
#include "generated/puma560.hpp"
#include "unit/runtime_test_chains.hpp"

namespace dyngen::test {
namespace {

using Panda = dyngen_models::panda::Model;
using Puma = dyngen_models::puma560::Model;
using Planar2 = dyngen_models::planar2::Model;

constexpr int kStates = 40;
constexpr double kTol = 1e-9;

/// A random joint vector inside the model's position limits (or [-pi, pi] without limits).
template <class Model>
JointVector<Model> random_q(const Model& model, Random& rng) {
  JointVector<Model> q = zero_joint_vector(model);
  for (int i = 0; i < model.dof(); ++i) {
    const double lo = std::max(model.position_lower(i), -kPi);
    const double hi = std::min(model.position_upper(i), kPi);
    q[i] = rng.uniform(lo, hi);
  }
  return q;
}

template <class Model>
JointVector<Model> random_vector(const Model& model, Random& rng, double half_width) {
  JointVector<Model> v = zero_joint_vector(model);
  for (int i = 0; i < model.dof(); ++i) v[i] = rng.uniform(-half_width, half_width);
  return v;
}

/// 1 / condition number of J (0 at a singularity).
double inverse_condition(const Eigen::MatrixXd& J) {
  const Eigen::VectorXd s = linalg::analyze_singularity(J, 0.0).singular_values;
  return s[s.size() - 1] / s[0];
}

// The reference factorisations of the checks below, on dynamic-size matrices. The SVD and the
// Cholesky solve are those compiled once in the runtime library (linear_algebra.hpp), the LU is
// instantiated once in this file: not one instantiation per model and task dimension (compile
// time).
Eigen::VectorXd llt_solve(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) {
  return linalg::solve_mass_matrix(A, b);
}

/// An orthonormal basis of the null space of a full-row-rank J (m x n): the trailing n - m right
/// singular vectors of J, i.e. left singular vectors of J^T.
Eigen::MatrixXd null_space_basis(const Eigen::MatrixXd& J) {
  linalg::Matrix V;
  linalg::Vector sigma;
  linalg::left_singular(J.transpose(), V, sigma);
  return V.rightCols(J.cols() - J.rows());
}

/// Sylvester's criterion: a symmetric A is positive definite iff its leading minors are positive.
bool is_positive_definite(const Eigen::MatrixXd& A) {
  for (Eigen::Index k = 1; k <= A.rows(); ++k)
    if (!(A.topLeftCorner(k, k).determinant() > 0.0)) return false;
  return true;
}

/// A square matrix's LU factorisation, for x = A^-1 b by solve().
struct Lu {
  explicit Lu(const Eigen::MatrixXd& A) : lu(A) {}
  Eigen::MatrixXd solve(const Eigen::MatrixXd& b) const { return lu.solve(b); }
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
};

/// Joint accelerations under tau (no contact): B qdd = tau - h, by LLT.
Eigen::VectorXd joint_acceleration(const Eigen::MatrixXd& B, const Eigen::VectorXd& h,
                                   const Eigen::VectorXd& tau) {
  return llt_solve(B, tau - h);
}

/// near_relative on dynamic-size copies: its comparison and failure printing are instantiated once
/// in this file rather than once per pair of argument types (compile time).
::testing::AssertionResult near(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& expected,
                                double tol) {
  return near_relative(actual, expected, tol);
}

/// Worst relative error seen by a test, printed at its end (the report's numbers).
struct Worst {
  const char* what;
  double value = 0.0;
  void see(double actual) { value = std::max(value, actual); }
  void see(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& expected) {
    const double scale = std::max(expected.lpNorm<Eigen::Infinity>(), 1e-300);
    see((actual - expected).lpNorm<Eigen::Infinity>() / scale);
  }
  ~Worst() { std::cout << "[ measured ] " << what << ": " << value << "\n"; }
};

// The checks below work on dynamic-size copies of the model's quantities (Eigen::MatrixXd,
// Eigen::VectorXd): each product and comparison is then instantiated once in this file instead of
// once per model and task dimension (compile time). Only the calls into the model and the
// library's templates depend on the model's types.

/// The identities every operational-space model satisfies, redundant or not, at random states.
template <class Model, int M>
void expect_operational_space_identities(const Model& model, const TaskRows<M>& rows, unsigned seed,
                                         const char* name) {
  Random rng(seed);
  const int n = model.dof();
  Worst consistency{name}, null_space{"  null-space torques change of J qdd + Jdot qd"},
      weighted{"  B-orthogonality of Jbar to null(J)"}, tracking{"  task-space ID tracking"},
      reproduce{"  task-space ID with tau_0 = joint torque"};
  for (int k = 0; k < kStates; ++k) {
    const JointVector<Model> q = random_q(model, rng), qd = random_vector(model, rng, 1.0);
    if (inverse_condition(task_jacobian(model, q, rows)) < 1e-3)
      continue;  // away from the task's singularities
    SCOPED_TRACE(::testing::Message() << "q = " << Eigen::VectorXd(q).transpose()
                                      << ", qd = " << Eigen::VectorXd(qd).transpose());
    const auto os = operational_space(model, q, qd, rows);
    const Eigen::MatrixXd J = os.J, Jbar = os.Jbar, N = os.N, B_A = os.B_A;
    const Eigen::MatrixXd I_m = Eigen::MatrixXd::Identity(M, M);

    // Jbar is a right inverse of J, and Jbar^T a generalised inverse of J^T (both Penrose
    // conditions that do not need symmetry): J^T Jbar^T J^T = J^T, Jbar^T J^T Jbar^T = Jbar^T.
    const Eigen::MatrixXd J_Jbar = J * Jbar;
    EXPECT_TRUE(near(J_Jbar, I_m, kTol));
    consistency.see(J_Jbar, I_m);
    const Eigen::MatrixXd JbarT = os.Jbar_transpose(), JT = J.transpose();
    EXPECT_TRUE(near(Eigen::MatrixXd(JT * JbarT * JT), JT, kTol));
    EXPECT_TRUE(near(Eigen::MatrixXd(JbarT * JT * JbarT), JbarT, kTol));
    // B_A is symmetric positive definite.
    EXPECT_TRUE(near(B_A, B_A.transpose(), 1e-14));
    EXPECT_TRUE(is_positive_definite(B_A));

    // Dynamically consistent: Jbar is the B-weighted right inverse, so Jbar x is B-orthogonal to
    // every joint velocity in null(J) (the weighted minimum-norm solution of Sec. 3.5.1
    // with W = B).
    const JointMatrix<Model> B_fixed = mass_matrix(model, q);
    const Eigen::MatrixXd B = B_fixed;
    const Eigen::VectorXd h = nonlinear_effects(model, q, qd);
    const Eigen::MatrixXd null_J = null_space_basis(J);
    for (int j = 0; j < n - M; ++j) {
      const Eigen::VectorXd z = null_J.col(j);  // J z = 0
      const double b_orthogonality =
          (z.transpose() * B_fixed * os.Jbar).template lpNorm<Eigen::Infinity>() / B.norm();
      EXPECT_LT(b_orthogonality, kTol);
      weighted.see(b_orthogonality);
    }

    // Null-space torques produce no task acceleration: J qdd + Jdot qd is the same with and
    // without N tau_0, while qdd itself changes (the internal motion is there).
    const Eigen::VectorXd tau = random_vector(model, rng, 50.0),
                          tau_0 = random_vector(model, rng, 50.0);
    const Eigen::VectorXd Jdot_qd = task_jacobian_dot_qd(model, q, qd, rows);
    const Eigen::VectorXd qdd = joint_acceleration(B, h, tau);
    // (These products in the model's fixed-size types: the reported errors are those of that
    // arithmetic.)
    const Eigen::VectorXd qdd_0 = joint_acceleration(
        B, h, JointVector<Model>(JointVector<Model>(tau) + os.N * JointVector<Model>(tau_0)));
    const TaskVector<M> Jdot_qd_fixed(Jdot_qd);
    const Eigen::VectorXd xdd = TaskVector<M>(os.J * JointVector<Model>(qdd) + Jdot_qd_fixed),
                          xdd_0 = TaskVector<M>(os.J * JointVector<Model>(qdd_0) + Jdot_qd_fixed);
    EXPECT_TRUE(near(xdd_0, xdd, kTol));
    null_space.see(xdd_0, xdd);
    if (n > M) {
      EXPECT_GT((qdd_0 - qdd).norm(), 1e-3 * qdd.norm());
    }

    // Task-space inverse dynamics tracks the commanded task acceleration, whatever tau_0.
    TaskVector<M> xdd_d(M);
    for (int i = 0; i < M; ++i) xdd_d[i] = rng.uniform(-3, 3);
    const Eigen::VectorXd tau_task =
        task_space_inverse_dynamics(os, xdd_d, JointVector<Model>(tau_0));
    const Eigen::VectorXd achieved = J * joint_acceleration(B, h, tau_task) + Jdot_qd;
    EXPECT_TRUE(near(achieved, xdd_d, kTol));
    tracking.see(achieved, xdd_d);

    // With tau_0 = the joint-space torque of any qdd, the task-space inverse dynamics for the
    // xdd it produces returns that torque exactly: J^T Jbar^T tau + N tau = tau (Sec. 7.8:
    // gamma_A = Jbar^T (B qdd + C qd + g)). This needs mu to carry the same velocity torques as
    // the model.
    const JointVector<Model> tau_joint = inverse_dynamics(model, q, qd, JointVector<Model>(qdd));
    const Eigen::VectorXd tau_back = task_space_inverse_dynamics(os, TaskVector<M>(xdd), tau_joint);
    EXPECT_TRUE(near(tau_back, tau_joint, kTol));
    reproduce.see(tau_back, tau_joint);
  }
}

TEST(OperationalSpace, PandaFullTaskIdentities) {
  expect_operational_space_identities(Panda{}, kFullTask, 11, "Panda 6x7: |J Jbar - I|");
}

TEST(OperationalSpace, PandaPositionTaskIdentities) {
  expect_operational_space_identities(Panda{}, kPositionTask, 12, "Panda 3x7: |J Jbar - I|");
}

TEST(OperationalSpace, PumaFullTaskIdentities) {
  expect_operational_space_identities(Puma{}, kFullTask, 13, "PUMA 6x6: |J Jbar - I|");
}

TEST(OperationalSpace, ChainModelPositionTaskIdentities) {
  // A spatial 5-joint random chain through ChainModel (kDof = Eigen::Dynamic): the templates work
  // for dynamic sizes too.
  Random rng(14);
  const ChainModel model(random_chain(rng, "RRPRR"));
  expect_operational_space_identities(model, kPositionTask, 15, "ChainModel 3x5: |J Jbar - I|");
}

/// The book's closed forms for a non-redundant arm, square J:
///   B_A = J^-T B J^-1,  C_A xd = J^-T C qd - B_A Jdot qd,  g_A = J^-T g,  N = 0,
/// and task-space inverse dynamics = joint-space inverse dynamics at qdd = J^-1 (xdd - Jdot qd).
template <class Model, int M>
void expect_non_redundant_closed_forms(const Model& model, const TaskRows<M>& rows, unsigned seed,
                                       const char* name) {
  static_assert(M == Model::kDof, "a square task Jacobian");
  Random rng(seed);
  Worst mass{name}, velocity{"  mu (C qd + tau_f term) vs J^-T (C qd + tau_f) - B_A Jdot qd"},
      grav{"  g_A vs J^-T g"}, id{"  task-space ID vs joint-space ID"};
  int checked = 0;
  for (int k = 0; k < kStates; ++k) {
    const JointVector<Model> q = random_q(model, rng), qd = random_vector(model, rng, 1.0);
    if (inverse_condition(task_jacobian(model, q, rows)) < 1e-3) continue;
    ++checked;
    SCOPED_TRACE(::testing::Message() << "q = " << Eigen::VectorXd(q).transpose()
                                      << ", qd = " << Eigen::VectorXd(qd).transpose());
    const auto os = operational_space(model, q, qd, rows);
    const Eigen::MatrixXd Jm = os.J, B_A = os.B_A;
    const Lu lu(Jm), luT(Jm.transpose());
    const JointMatrix<Model> B_fixed = mass_matrix(model, q);
    const Eigen::MatrixXd B = B_fixed;
    // J^-T B J^-1 = (J^-T (J^-T B)^T)^T ... written with solves only.
    const Eigen::MatrixXd JmT_B = luT.solve(B);                         // J^-T B
    const Eigen::MatrixXd expected_B_A = luT.solve(JmT_B.transpose());  // J^-T B J^-1
    EXPECT_TRUE(near(B_A, expected_B_A, kTol));
    mass.see(B_A, expected_B_A);

    const Eigen::VectorXd Jdot_qd = task_jacobian_dot_qd(model, q, qd, rows);
    const Eigen::VectorXd c = coriolis_vector(model, q, qd), tau_f = friction(model, qd);
    const Eigen::VectorXd mu = os.mu, g_A = os.g_A;
    const Eigen::VectorXd expected_mu = luT.solve(c + tau_f) - B_A * Jdot_qd;
    EXPECT_TRUE(near(mu, expected_mu, kTol));
    velocity.see(mu, expected_mu);
    // The book's own C_A xd (no friction) is mu without the friction torques' share.
    EXPECT_TRUE(near(mu - luT.solve(tau_f), luT.solve(c) - B_A * Jdot_qd, kTol));
    const Eigen::VectorXd expected_g_A = luT.solve(gravity(model, q));
    EXPECT_TRUE(near(g_A, expected_g_A, kTol));
    grav.see(g_A, expected_g_A);
    EXPECT_LT(Eigen::MatrixXd(os.N).lpNorm<Eigen::Infinity>(), kTol);
    EXPECT_TRUE(near(os.Jbar, lu.solve(Eigen::MatrixXd::Identity(M, M)), kTol));

    TaskVector<M> xdd;
    for (int i = 0; i < M; ++i) xdd[i] = rng.uniform(-3, 3);
    const JointVector<Model> qdd = lu.solve(Eigen::VectorXd(xdd) - Jdot_qd);
    const Eigen::VectorXd expected_tau = inverse_dynamics(model, q, qd, qdd);
    const Eigen::VectorXd tau = task_space_inverse_dynamics(os, xdd);
    EXPECT_TRUE(near(tau, expected_tau, kTol));
    id.see(tau, expected_tau);
  }
  EXPECT_GT(checked, kStates / 2);
}

TEST(OperationalSpace, PumaNonRedundantClosedForms) {
  expect_non_redundant_closed_forms(Puma{}, kFullTask, 21, "PUMA 6x6: B_A vs J^-T B J^-1");
}

TEST(OperationalSpace, Planar2NonRedundantClosedForms) {
  expect_non_redundant_closed_forms(Planar2{}, kPlanarPositionTask, 22,
                                    "planar2 2x2: B_A vs J^-T B J^-1");
}

TEST(OperationalSpace, ExplicitJacobianEqualsRows) {
  // The general overload with J and Jdot qd given (e.g. an analytical Jacobian) is the one the
  // TaskRows overload calls: same result for the same rows.
  const Panda model;
  Random rng(31);
  const JointVector<Panda> q = random_q(model, rng), qd = random_vector(model, rng, 1.0);
  const Jacobian<Panda> J = jacobian(model, q);
  const Vector6 a = jacobian_dot_qd(model, q, qd);
  const auto from_rows = operational_space(model, q, qd, kPositionTask);
  const auto given = operational_space(model, q, qd, J.topRows<3>(), a.head<3>());
  EXPECT_TRUE(near(given.B_A, from_rows.B_A, 1e-14));
  EXPECT_TRUE(near(given.mu, from_rows.mu, 1e-14));
  EXPECT_TRUE(near(given.N, from_rows.N, 1e-14));
}

TEST(OperationalSpace, RejectsImpossibleTasks) {
  const Planar2 model;
  const JointVector<Planar2> qd = JointVector<Planar2>::Zero();
  // Six task dimensions for two joints.
  EXPECT_THROW(operational_space(model, JointVector<Planar2>(0.1, 0.5), qd, kFullTask),
               std::invalid_argument);
  // Stretched arm (q2 = 0): J = [[0, 0], [2, 1]] loses the radial direction.
  EXPECT_THROW(operational_space(model, JointVector<Planar2>(0.0, 0.0), qd, kPlanarPositionTask),
               std::domain_error);
  EXPECT_THROW(task_jacobian(model, JointVector<Planar2>(0.0, 0.0), TaskRows<1>{{6}}),
               std::invalid_argument);
}

}  // namespace
}  // namespace dyngen::test
