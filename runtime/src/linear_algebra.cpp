// The one instantiation of every decomposition the runtime's algorithms use, on the bounded
// linalg::Matrix (dyngen/linear_algebra.hpp): JacobiSVD, LDLT, LLT and FullPivLU of at most
// kMaxJoints x kMaxJoints, stored in place. Each function copies its Eigen::Ref arguments into
// bounded matrices first, so that no decomposition is instantiated on another type and nothing
// touches the heap (except analyze_singularity's dynamic result).
#include "dyngen/linear_algebra.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace dyngen::linalg {

namespace {

using Svd = Eigen::JacobiSVD<Matrix>;

Matrix identity(Eigen::Index n) { return Matrix::Identity(n, n); }

/// The bounded copy of an argument, its size checked.
Matrix copy_of(const MatrixRef& a, const char* what) {
  check_bounds(a.rows(), a.cols(), what);
  return Matrix(a);
}

Vector copy_of(const VectorRef& v, const char* what) {
  check_bounds(v.size(), 1, what);
  return Vector(v);
}

/// The bounded copy of a matrix to decompose by SVD: JacobiSVD stops at a non-finite entry and
/// leaves its singular values unset, so a NaN or infinity is refused here instead.
Matrix svd_input(const MatrixRef& a, const char* what) {
  if (!a.allFinite())
    throw std::domain_error(std::string("dyngen: ") + what +
                            " has a non-finite entry (NaN or infinity)");
  return copy_of(a, what);
}

/// The norm of a transmission-ratio direction, which must be a nonzero finite vector.
double direction_norm(const VectorRef& u) {
  const double norm = u.norm();
  if (!(norm > 0.0) || !std::isfinite(norm))
    throw std::invalid_argument("transmission ratio: the direction u must be a nonzero vector");
  return norm;
}

}  // namespace

void check_bounds(Eigen::Index rows, Eigen::Index cols, const char* what) {
  if (rows > kMaxJoints || cols > kMaxJoints)
    throw std::length_error(std::string("dyngen: ") + what + " of " + std::to_string(rows) + " x " +
                            std::to_string(cols) + " exceeds the runtime's bound of kMaxJoints = " +
                            std::to_string(kMaxJoints) + " rows and columns");
}

// ---- Inverses ---------------------------------------------------------------------------------

Matrix right_pseudo_inverse(const MatrixRef& J_in) {
  const Matrix J = copy_of(J_in, "the Jacobian");
  // (J J^T) is symmetric, so J^+ = ((J J^T)^-1 J)^T: one LDLT solve, no explicit inverse.
  const Matrix JJt = J * J.transpose();
  return JJt.ldlt().solve(J).transpose();
}

Matrix weighted_right_pseudo_inverse(const MatrixRef& J_in, const MatrixRef& W_in) {
  const Matrix J = copy_of(J_in, "the Jacobian");
  const Matrix W = copy_of(W_in, "the weight matrix");
  if (W.rows() != J.cols() || W.cols() != J.cols())
    throw std::invalid_argument("weighted_right_pseudo_inverse: W must be n x n for an m x n J");
  const Matrix Winv_Jt = W.ldlt().solve(J.transpose());
  const Matrix M = J * Winv_Jt;  // J W^-1 J^T, symmetric
  return M.ldlt().solve(Winv_Jt.transpose()).transpose();
}

Matrix damped_least_squares_inverse(const MatrixRef& J_in, double k2) {
  const Matrix J = copy_of(J_in, "the Jacobian");
  if (J.rows() <= J.cols()) {
    Matrix A = J * J.transpose();
    A.diagonal().array() += k2;
    return A.ldlt().solve(J).transpose();
  }
  // m > n: the identical (J^T J + k^2 I)^-1 J^T, the least-squares left inverse at k = 0.
  Matrix A = J.transpose() * J;
  A.diagonal().array() += k2;
  return A.ldlt().solve(J.transpose());
}

Matrix svd_pseudo_inverse(const MatrixRef& J_in, double tolerance) {
  const Svd svd(svd_input(J_in, "the Jacobian"), Eigen::ComputeThinU | Eigen::ComputeThinV);
  Vector inv = svd.singularValues();
  for (Eigen::Index i = 0; i < inv.size(); ++i) inv(i) = inv(i) > tolerance ? 1.0 / inv(i) : 0.0;
  return svd.matrixV() * inv.asDiagonal() * svd.matrixU().transpose();
}

Matrix null_space_projector(const MatrixRef& J_in, const MatrixRef& J_inv_in) {
  const Matrix J = copy_of(J_in, "the Jacobian");
  const Matrix J_inv = copy_of(J_inv_in, "the inverse");
  if (J_inv.rows() != J.cols() || J_inv.cols() != J.rows())
    throw std::invalid_argument("null_space_projector: J_inv must be n x m for an m x n J");
  Matrix P = -(J_inv * J);
  P.diagonal().array() += 1.0;
  return P;
}

// ---- Singular values --------------------------------------------------------------------------

double smallest_singular_value(const MatrixRef& J) {
  const Svd svd(svd_input(J, "the Jacobian"));
  // JacobiSVD returns exactly min(m, n) values, sorted in decreasing order.
  const auto& sigma = svd.singularValues();
  return sigma(sigma.size() - 1);
}

void left_singular(const MatrixRef& J, Matrix& U, Vector& sigma) {
  const Svd svd(svd_input(J, "the Jacobian"), Eigen::ComputeFullU);
  U = svd.matrixU();
  sigma.setZero(J.rows());
  sigma.head(svd.singularValues().size()) = svd.singularValues();
}

double manipulability(const MatrixRef& J) {
  if (J.rows() > J.cols()) return 0.0;
  Matrix U;
  Vector sigma;
  left_singular(J, U, sigma);
  double w = 1.0;
  for (Eigen::Index i = 0; i < sigma.size(); ++i) w *= sigma(i);
  return w;
}

double velocity_transmission_ratio(const MatrixRef& J, const VectorRef& u_in) {
  const double norm = direction_norm(u_in);
  const Vector u = copy_of(u_in, "the direction");
  if (u.size() != J.rows())
    throw std::invalid_argument("transmission ratio: u must have the task's dimension");
  Matrix U;
  Vector sigma;
  left_singular(J, U, sigma);
  const Vector c = U.transpose() * (u / norm);
  // (sum_i (u_i^T u)^2 / sigma_i^2)^(-1/2): no rank tolerance (see manipulability.hpp).
  double sum = 0.0;
  for (Eigen::Index i = 0; i < c.size(); ++i) {
    if (c[i] == 0.0) continue;
    if (sigma[i] == 0.0) return 0.0;
    sum += (c[i] / sigma[i]) * (c[i] / sigma[i]);
  }
  return 1.0 / std::sqrt(sum);
}

double force_transmission_ratio(const MatrixRef& J_in, const VectorRef& u_in) {
  const double norm = direction_norm(u_in);
  const Matrix J = copy_of(J_in, "the Jacobian");
  const Vector u = copy_of(u_in, "the direction");
  if (u.size() != J.rows())
    throw std::invalid_argument("transmission ratio: u must have the task's dimension");
  const double t = (J.transpose() * (u / norm)).norm();
  return t > 0.0 ? 1.0 / t : std::numeric_limits<double>::infinity();
}

SingularityAnalysis analyze_singularity(const MatrixRef& J, double threshold) {
  const Svd svd(svd_input(J, "the Jacobian"), Eigen::ComputeFullU);
  SingularityAnalysis out;
  out.singular_values = svd.singularValues();
  out.sigma_min = out.singular_values(out.singular_values.size() - 1);  // sorted, decreasing
  const int p = static_cast<int>(out.singular_values.size());
  const int m = static_cast<int>(J.rows());
  out.rank = 0;
  for (int i = 0; i < p; ++i) out.rank += out.singular_values(i) > threshold ? 1 : 0;
  out.singular = out.rank < p;
  // Singular values are sorted, so the lost directions are the trailing columns of U.
  out.lost_directions = svd.matrixU().rightCols(m - out.rank);
  return out;
}

DynamicEllipsoidTerms dynamic_manipulability_ellipsoid(const MatrixRef& J_in, const MatrixRef& B_in,
                                                       const VectorRef& g_in) {
  const Eigen::Index m = J_in.rows(), n = B_in.rows();
  if (J_in.cols() != n || m > n || B_in.cols() != n || g_in.size() != n)
    throw std::invalid_argument(
        "dynamic_manipulability_ellipsoid: J must be m x n with m <= n (J J^T invertible)");
  const Matrix J = copy_of(J_in, "the Jacobian");
  const Matrix B = copy_of(B_in, "the mass matrix");
  const Vector g = copy_of(g_in, "the gravity torques");
  const Eigen::LLT<Matrix> B_llt(B);
  if (B_llt.info() != Eigen::Success)
    throw std::domain_error(
        "dynamic_manipulability_ellipsoid: the mass matrix is not positive "
        "definite");

  // B J^+ (n x m), by solving: B J^-1 = (J^-T B^T)^T, or B J^T (J J^T)^-1 = ((J J^T)^-1 J B^T)^T.
  Matrix BJp(n, m);
  if (m == n) {
    const Eigen::FullPivLU<Matrix> lu(J.transpose());
    if (!lu.isInvertible())
      throw std::domain_error("dynamic_manipulability_ellipsoid: J is singular");
    BJp = lu.solve(B.transpose()).transpose();
  } else {
    const Eigen::LLT<Matrix> JJt_llt(J * J.transpose());
    if (JJt_llt.info() != Eigen::Success)
      throw std::domain_error("dynamic_manipulability_ellipsoid: J J^T is singular");
    BJp = JJt_llt.solve(J * B.transpose()).transpose();
  }

  DynamicEllipsoidTerms e;
  e.centre = -(J * B_llt.solve(g));
  e.shape = BJp.transpose() * BJp;
  const Svd svd(svd_input(BJp, "B J^+"), Eigen::ComputeFullV);
  e.axes = svd.matrixV();
  e.semi_axes.resize(m);
  for (Eigen::Index i = 0; i < m; ++i) e.semi_axes[i] = 1.0 / svd.singularValues()[i];
  return e;
}

// ---- Dynamics ---------------------------------------------------------------------------------

Vector solve_mass_matrix(const MatrixRef& B_in, const VectorRef& rhs_in) {
  const Matrix B = copy_of(B_in, "the mass matrix");
  const Vector rhs = copy_of(rhs_in, "the right-hand side");
  if (B.rows() != B.cols() || rhs.size() != B.rows())
    throw std::invalid_argument("solve_mass_matrix: B must be n x n and rhs of size n");
  const Eigen::LLT<Matrix> llt(B);
  if (llt.info() == Eigen::Success) return llt.solve(rhs);
  return Eigen::LDLT<Matrix>(B).solve(rhs);
}

OperationalSpaceTerms operational_space(const MatrixRef& J_in, const MatrixRef& B_in,
                                        const VectorRef& g_in, const VectorRef& velocity_torques_in,
                                        const VectorRef& Jdot_qd_in) {
  const Eigen::Index m = J_in.rows(), n = B_in.rows();
  if (J_in.cols() != n || Jdot_qd_in.size() != m || B_in.cols() != n || g_in.size() != n ||
      velocity_torques_in.size() != n)
    throw std::invalid_argument("operational_space: J must be m x n and Jdot qd of size m");
  if (m > n)
    throw std::invalid_argument(
        "operational_space: the task has more dimensions than the arm has joints (J J^T and "
        "J B^-1 J^T are singular)");
  const Matrix J = copy_of(J_in, "the Jacobian");
  const Matrix B = copy_of(B_in, "the mass matrix");
  const Vector g = copy_of(g_in, "the gravity torques");
  const Vector velocity_torques = copy_of(velocity_torques_in, "the velocity torques");
  const Vector Jdot_qd = copy_of(Jdot_qd_in, "Jdot qd");

  const Eigen::LLT<Matrix> B_llt(B);
  if (B_llt.info() != Eigen::Success)
    throw std::domain_error("operational_space: the mass matrix is not positive definite");
  // B^-1 J^T by solving, then Lambda^-1 = J B^-1 J^T (m x m, SPD for a full-rank J).
  const Matrix Binv_JT = B_llt.solve(J.transpose());
  const Matrix Lambda_inverse = J * Binv_JT;
  const Eigen::LLT<Matrix> Lambda_llt(Lambda_inverse);
  if (Lambda_llt.info() != Eigen::Success)
    throw std::domain_error(
        "operational_space: J B^-1 J^T is singular (the task Jacobian is rank deficient: a "
        "singular configuration for this task)");
  OperationalSpaceTerms os;
  os.B_A = Lambda_llt.solve(identity(m));
  os.B_A = (0.5 * (os.B_A + os.B_A.transpose())).eval();  // symmetric to the last bit
  os.Jbar = Binv_JT * os.B_A;
  os.g_A = os.Jbar.transpose() * g;
  os.mu = os.Jbar.transpose() * velocity_torques - os.B_A * Jdot_qd;
  os.N = identity(n) - J.transpose() * os.Jbar.transpose();
  return os;
}

}  // namespace dyngen::linalg
