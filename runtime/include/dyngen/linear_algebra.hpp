// The model-independent numerics of the runtime's algorithms, compiled once in dyngen_runtime
// (runtime/src/linear_algebra.cpp): pseudo-inverses, damped least squares, null-space projectors,
// the SVD-based manipulability measures, the operational-space terms and the mass-matrix solve.
//
// Why compiled: the algorithms are templates over a Model (fixed kDof for a generated model) and
// over a task dimension, so as header templates every (model, task) pair of every translation
// unit instantiated its own JacobiSVD, FullPivLU, LLT and LDLT - minutes of compile time per file.
// Here every decomposition exists once, on one bounded-size type: linalg::Matrix holds at most
// kMaxJoints x kMaxJoints entries in place (no heap). The templates (manipulability.hpp,
// redundancy.hpp, operational_space.hpp, forward_dynamics.hpp, inverse_kinematics.hpp) only call
// the model into buffers, call these functions and copy the results into their public types.
//
// Sizes. Every matrix here has at most kMaxJoints rows and columns: a task Jacobian is m x n with
// m <= 6 rows of the twist (or any m <= kMaxJoints) and n joints. A fixed-size model or matrix
// beyond the bound is a compile-time error in the templates; a run-time size beyond it (a
// ChainModel or an Eigen::MatrixXd with more than kMaxJoints joints) throws std::length_error.
// 16 covers every serial arm in robots/ (at most 7 joints) with room for a 7-joint arm on a
// linear axis and a mobile base, and keeps a bounded matrix at 2 KiB of stack.
//
// Inputs are Eigen::Ref to column-major matrices, so that a linalg::Matrix, a fixed-size
// column-major matrix or an Eigen::MatrixXd binds without a copy (a row-major argument or an
// expression is first copied into a temporary Eigen::MatrixXd, on the heap: the templates pass
// linalg::bounded() copies).
#pragma once

#include <Eigen/Core>

namespace dyngen {

/// The largest number of joints (and of task rows) the runtime's algorithms take (see above).
inline constexpr int kMaxJoints = 16;

/// What the SVD of a task Jacobian says about a configuration (dynamic sizes: a diagnostic).
struct SingularityAnalysis {
  Eigen::VectorXd singular_values;  ///< the min(m, n) singular values, decreasing
  double sigma_min = 0.0;           ///< the smallest of them
  int rank = 0;                     ///< number of singular values above the threshold
  bool singular = false;            ///< rank < min(m, n)
  /// m x k: unit task-space directions (left singular vectors) that the end effector cannot move
  /// along: those with sigma_i <= threshold, plus, when m > n, the m - n directions outside
  /// R(J) altogether. Orthonormal; J^T u ~ 0 for each (Siciliano et al., *Robotics*, Sec. 3.8.1:
  /// N(J^T), the wrenches the structure absorbs, is the orthogonal complement of R(J)).
  Eigen::MatrixXd lost_directions;
};

namespace linalg {

/// At most kMaxJoints x kMaxJoints, stored in place (no heap), column-major.
using Matrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxJoints, kMaxJoints>;
/// At most kMaxJoints entries, stored in place.
using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxJoints, 1>;
/// A column-major matrix or vector argument, bound without a copy (see the top of this file).
using MatrixRef = Eigen::Ref<const Eigen::MatrixXd>;
using VectorRef = Eigen::Ref<const Eigen::VectorXd>;

/// Throws std::length_error naming `what` unless rows and cols are at most kMaxJoints.
void check_bounds(Eigen::Index rows, Eigen::Index cols, const char* what);

/// A bounded column-major copy of a (fixed-size, bounded or dynamic) matrix or expression.
/// Throws std::length_error if it has more than kMaxJoints rows or columns.
template <class Derived>
Matrix bounded(const Eigen::MatrixBase<Derived>& a) {
  static_assert((Derived::MaxRowsAtCompileTime == Eigen::Dynamic ||
                 Derived::MaxRowsAtCompileTime <= kMaxJoints) &&
                    (Derived::MaxColsAtCompileTime == Eigen::Dynamic ||
                     Derived::MaxColsAtCompileTime <= kMaxJoints),
                "dyngen: the runtime's algorithms take at most kMaxJoints joints");
  check_bounds(a.rows(), a.cols(), "a matrix");
  return Matrix(a);
}

/// The same for a vector.
template <class Derived>
Vector bounded_vector(const Eigen::MatrixBase<Derived>& v) {
  static_assert(Derived::MaxSizeAtCompileTime == Eigen::Dynamic ||
                    Derived::MaxSizeAtCompileTime <= kMaxJoints,
                "dyngen: the runtime's algorithms take at most kMaxJoints joints");
  check_bounds(v.size(), 1, "a vector");
  return Vector(v);
}

// ---- Inverses of an m x n task Jacobian (Siciliano et al., *Robotics*, Sec. 3.5) --------------

/// J^+ = J^T (J J^T)^-1 (n x m), as ((J J^T)^-1 J)^T by one LDLT solve (J J^T is symmetric).
Matrix right_pseudo_inverse(const MatrixRef& J);
/// W^-1 J^T (J W^-1 J^T)^-1 (n x m) for an n x n symmetric positive definite W, by two LDLT
/// solves.
Matrix weighted_right_pseudo_inverse(const MatrixRef& J, const MatrixRef& W);
/// J^T (J J^T + k2 I)^-1 for m <= n, (J^T J + k2 I)^-1 J^T for m > n (n x m, LDLT).
Matrix damped_least_squares_inverse(const MatrixRef& J, double k2);
/// V Sigma^+ U^T from the thin SVD, 1/sigma_i only for sigma_i > tolerance.
Matrix svd_pseudo_inverse(const MatrixRef& J, double tolerance);
/// I - J_inv J (n x n) for a generalised inverse J_inv (n x m) of J (m x n).
Matrix null_space_projector(const MatrixRef& J, const MatrixRef& J_inv);

// ---- Singular values (Sec. 3.3, 3.9) --------------------------------------------------------

/// The smallest of the min(m, n) singular values of J.
double smallest_singular_value(const MatrixRef& J);
/// The full left singular vectors U (m x m) of J and its m singular values, descending, padded
/// with zeros when m > n.
void left_singular(const MatrixRef& J, Matrix& U, Vector& sigma);
/// sqrt(det(J J^T)) as the product of the singular values; exactly 0 when m > n.
double manipulability(const MatrixRef& J);
/// (u^T (J J^T)^-1 u)^(-1/2) for the direction u (normalised here); 0 along a lost direction.
/// Throws std::invalid_argument for u = 0 (or not finite).
double velocity_transmission_ratio(const MatrixRef& J, const VectorRef& u);
/// 1 / |J^T u| for the direction u (normalised here); +infinity along a lost direction. Throws
/// std::invalid_argument for u = 0.
double force_transmission_ratio(const MatrixRef& J, const VectorRef& u);
/// Rank (singular values above `threshold`), smallest singular value and lost directions of J.
SingularityAnalysis analyze_singularity(const MatrixRef& J, double threshold);

/// The dynamic manipulability ellipsoid (Sec. 7.9) of an m x n task Jacobian J (m <= n) with the
/// mass matrix B and the gravity torques g: (vdot - centre)^T shape (vdot - centre) = 1, with
/// axes (columns) and semi-axes (ascending) from the SVD of B J^+.
struct DynamicEllipsoidTerms {
  Vector centre;     ///< -J B^-1 g (m)
  Matrix shape;      ///< (B J^+)^T (B J^+) (m x m)
  Matrix axes;       ///< right singular vectors of B J^+ (m x m)
  Vector semi_axes;  ///< 1 / singular values of B J^+ (m)
};
/// Throws std::invalid_argument unless J is m x n with m <= n and g has n entries,
/// std::domain_error if B is not positive definite or J is rank deficient.
DynamicEllipsoidTerms dynamic_manipulability_ellipsoid(const MatrixRef& J, const MatrixRef& B,
                                                       const VectorRef& g);

// ---- Dynamics (Sec. 7.6, 7.8) ---------------------------------------------------------------

/// x = B^-1 rhs by Cholesky (B symmetric positive definite), falling back to the pivoting LDL^T
/// if B is not numerically positive definite (physically inconsistent parameters).
Vector solve_mass_matrix(const MatrixRef& B, const VectorRef& rhs);

/// The operational-space terms of operational_space.hpp for the task Jacobian J (m x n), the
/// mass matrix B, the gravity torques g, the velocity torques h - g and Jdot qd (m).
struct OperationalSpaceTerms {
  Matrix B_A;   ///< (J B^-1 J^T)^-1, symmetrised (m x m)
  Vector mu;    ///< Jbar^T (h - g) - B_A Jdot qd (m)
  Vector g_A;   ///< Jbar^T g (m)
  Matrix Jbar;  ///< B^-1 J^T B_A (n x m)
  Matrix N;     ///< I - J^T Jbar^T (n x n)
};
/// Throws std::invalid_argument on size mismatch or m > n, std::domain_error if B is not
/// positive definite or J B^-1 J^T is singular.
OperationalSpaceTerms operational_space(const MatrixRef& J, const MatrixRef& B, const VectorRef& g,
                                        const VectorRef& velocity_torques,
                                        const VectorRef& Jdot_qd);

}  // namespace linalg
}  // namespace dyngen
