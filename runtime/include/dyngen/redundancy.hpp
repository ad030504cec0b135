// Redundancy resolution, damped least squares and singularity analysis over a Model
// (dyngen/model.hpp). Header-only: templates over the Jacobian's Eigen type and over the model.
//
// Following Siciliano et al., *Robotics*: redundancy (Sec. 3.4), kinematic singularities
// (Sec. 3.3), manipulability ellipsoids (Sec. 3.9), redundant manipulators (Sec. 3.5.1) and the
// inversion near singularities (Sec. 3.5.2):
//   - minimum-norm solution of v = J qd:   qd = J^+ v,  J^+ = J^T (J J^T)^-1   (right
//   pseudo-inverse)
//   - weighted (min 1/2 qd^T W qd):         qd = W^-1 J^T (J W^-1 J^T)^-1 v
//   - null-space motions:                   qd = J^+ v + (I - J^+ J) qd_a,  qd_a = k_a (dw/dq)^T
//     with w the manipulability sqrt(det(J J^T)), the joint-limit distance
//     -1/(2n) sum ((q_i - qbar_i) / (q_iM - q_im))^2 or an obstacle distance min |p(q) - o|
//   - damped least squares:                 J* = J^T (J J^T + k^2 I)^-1
//     (qd minimises |v - J qd|^2 + k^2 |qd|^2)
//   - singularities: rank J < min(m, n); the lost task directions are the left singular vectors
//     u_i of J whose singular values vanish (Sec. 3.9: x = U Sigma V^T qd).
//
// The task is the full 6-D twist [v; omega] (rows 0-2 linear velocity of the tool origin, 3-5
// angular velocity, base frame: the models' Jacobian) or a subset of its rows: the model-level
// functions take the compile-time TaskRows<M> of task_jacobian.hpp (kFullTask, kPositionTask,
// kOrientationTask, kPlanarPositionTask, or any TaskRows<M>{{...}}), e.g. position only (3 x n)
// for a redundant use of a 6-joint arm, or x-y for a planar arm; the matrix-level functions take
// any m x n J. RowMask is the run-time counterpart, for options structs (inverse_kinematics.hpp).
//
// Sizes: everything is fixed-size (or bounded by 6 rows) for a generated model, so nothing here
// touches the heap; SingularityAnalysis is the exception (dynamic sizes, it is a diagnostic).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dyngen/manipulability.hpp"
#include "dyngen/model.hpp"
#include "dyngen/task_jacobian.hpp"

namespace dyngen {

// ---- Run-time row masks -------------------------------------------------------------------------

/// A subset of the 6 rows of the twist [v_x v_y v_z omega_x omega_y omega_z] chosen at run time,
/// as a bit mask (bit i = row i); the compile-time TaskRows<M> (task_jacobian.hpp) is what the
/// model-level functions here take.
using RowMask = unsigned;
constexpr RowMask row_bit(int i) { return 1u << i; }
constexpr RowMask kAllRows = 0x3fu;          ///< position and orientation (6 rows)
constexpr RowMask kPositionRows = 0x07u;     ///< linear velocity of the tool origin (3 rows)
constexpr RowMask kOrientationRows = 0x38u;  ///< angular velocity (3 rows)

/// Number of rows in `rows`.
inline int mask_dimension(RowMask rows) {
  int m = 0;
  for (int i = 0; i < 6; ++i) m += (rows >> i) & 1u;
  return m;
}

namespace detail {

// Eigen requires row-major storage for compile-time row vectors and column-major for column
// vectors; everything else is column-major here.
template <int Rows, int Cols, int MaxRows = Rows, int MaxCols = Cols>
using Mat =
    Eigen::Matrix<double, Rows, Cols, (Rows == 1 && Cols != 1) ? Eigen::RowMajor : Eigen::ColMajor,
                  MaxRows, MaxCols>;

// Shapes derived from a task Jacobian J (m x n): J^T (n x m), m x m, n x n, m-vector, n-vector.
template <class D>
using TransposeOf = Mat<D::ColsAtCompileTime, D::RowsAtCompileTime, D::MaxColsAtCompileTime,
                        D::MaxRowsAtCompileTime>;
template <class D>
using TaskSquareOf = Mat<D::RowsAtCompileTime, D::RowsAtCompileTime, D::MaxRowsAtCompileTime,
                         D::MaxRowsAtCompileTime>;
template <class D>
using JointSquareOf = Mat<D::ColsAtCompileTime, D::ColsAtCompileTime, D::MaxColsAtCompileTime,
                          D::MaxColsAtCompileTime>;
template <class D>
using JointVectorOf = Mat<D::ColsAtCompileTime, 1, D::MaxColsAtCompileTime, 1>;
template <class D>
using RowsOf = Mat<Eigen::Dynamic, D::ColsAtCompileTime, 6, D::MaxColsAtCompileTime>;
/// A task-space vector of up to 6 entries (run-time size).
using RowsVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 6, 1>;

inline void check_rows(RowMask rows) {
  if (rows == 0 || (rows & ~kAllRows) != 0)
    throw std::invalid_argument(
        "dyngen: a row mask must be a non-empty subset of the 6 twist rows");
}

}  // namespace detail

/// The rows of a 6-row matrix or vector (a Jacobian, a twist) selected by `rows`, in order.
template <class Derived>
detail::RowsOf<Derived> select_rows(const Eigen::MatrixBase<Derived>& M, RowMask rows) {
  static_assert(Derived::RowsAtCompileTime == 6 || Derived::RowsAtCompileTime == Eigen::Dynamic,
                "select_rows expects a 6-row matrix");
  detail::check_rows(rows);
  detail::RowsOf<Derived> out(mask_dimension(rows), M.cols());
  int k = 0;
  for (int i = 0; i < 6; ++i)
    if ((rows >> i) & 1u) out.row(k++) = M.row(i);
  return out;
}

// ---- Inverses of a task Jacobian (m x n) ------------------------------------------------------

/// Right pseudo-inverse J^+ = J^T (J J^T)^-1 (Sec. 3.5.1, W = I): the
/// minimum-norm qd with J qd = v. Requires m <= n and J of full row rank; near a singularity its
/// entries grow like 1/sigma_min (see damped_least_squares_inverse).
template <class Derived>
detail::TransposeOf<Derived> right_pseudo_inverse(const Eigen::MatrixBase<Derived>& J) {
  // (J J^T) is symmetric, so J^+ = ((J J^T)^-1 J)^T: one LDLT solve, no explicit inverse.
  const detail::TaskSquareOf<Derived> JJt = J * J.transpose();
  return JJt.ldlt().solve(J.derived()).transpose();
}

/// Weighted right pseudo-inverse W^-1 J^T (J W^-1 J^T)^-1 (Sec. 3.5.1,
/// Lagrange multipliers): qd = J^#_W v minimises 1/2 qd^T W qd subject to J qd = v.
/// W: n x n symmetric positive definite (e.g. the mass matrix, or per-joint costs).
template <class Derived, class WDerived>
detail::TransposeOf<Derived> weighted_right_pseudo_inverse(const Eigen::MatrixBase<Derived>& J,
                                                           const Eigen::MatrixBase<WDerived>& W) {
  const detail::JointSquareOf<Derived> Wd = W;
  const detail::TransposeOf<Derived> Winv_Jt = Wd.ldlt().solve(J.transpose());
  const detail::TaskSquareOf<Derived> M = J * Winv_Jt;  // J W^-1 J^T, symmetric
  return M.ldlt().solve(Winv_Jt.transpose()).transpose();
}

/// Damped least-squares inverse J* = J^T (J J^T + k^2 I)^-1 (Sec. 3.5.2): qd = J* v minimises
/// |v - J qd|^2 + k^2 |qd|^2. For k > 0 it exists at every
/// configuration and |J* v| <= |v| / (2k). For m > n the identical (J^T J + k^2 I)^-1 J^T is used
/// (it is the least-squares left inverse at k = 0).
template <class Derived>
detail::TransposeOf<Derived> damped_least_squares_inverse(const Eigen::MatrixBase<Derived>& J,
                                                          double k2) {
  if (J.rows() <= J.cols()) {
    detail::TaskSquareOf<Derived> A = J * J.transpose();
    A.diagonal().array() += k2;
    return A.ldlt().solve(J.derived()).transpose();
  }
  detail::JointSquareOf<Derived> A = J.transpose() * J;
  A.diagonal().array() += k2;
  return A.ldlt().solve(J.transpose());
}

/// Pseudo-inverse from the SVD, V Sigma^+ U^T with 1/sigma_i only for sigma_i > tolerance
/// (Sec. 3.5: the general form, defined at singularities too, where it
/// drops the lost directions instead of blowing up).
template <class Derived>
detail::TransposeOf<Derived> svd_pseudo_inverse(const Eigen::MatrixBase<Derived>& J,
                                                double tolerance = 1e-12) {
  using Plain = typename Derived::PlainObject;
  const Eigen::JacobiSVD<Plain> svd(J.derived(), Eigen::ComputeThinU | Eigen::ComputeThinV);
  auto inv = svd.singularValues().eval();
  for (Eigen::Index i = 0; i < inv.size(); ++i) inv(i) = inv(i) > tolerance ? 1.0 / inv(i) : 0.0;
  return svd.matrixV() * inv.asDiagonal() * svd.matrixU().transpose();
}

/// Null-space projector I - J_inv J for a generalised inverse J_inv of J (J^+ or J^#_W): it maps
/// any qd_a into N(J), so that J (I - J_inv J) qd_a = 0 (Sec. 3.5.1).
template <class Derived, class InvDerived>
detail::JointSquareOf<Derived> null_space_projector(const Eigen::MatrixBase<Derived>& J,
                                                    const Eigen::MatrixBase<InvDerived>& J_inv) {
  detail::JointSquareOf<Derived> P = -(J_inv * J);
  P.diagonal().array() += 1.0;
  return P;
}

/// I - J^+ J with the right pseudo-inverse: the orthogonal projector onto N(J).
template <class Derived>
detail::JointSquareOf<Derived> null_space_projector(const Eigen::MatrixBase<Derived>& J) {
  return null_space_projector(J, right_pseudo_inverse(J));
}

// ---- Singularities and damping ----------------------------------------------------------------

/// Smallest singular value of J among its min(m, n) ones (0 at a singularity, Sec. 3.3:
/// rank J < min(m, n)).
template <class Derived>
double smallest_singular_value(const Eigen::MatrixBase<Derived>& J) {
  using Plain = typename Derived::PlainObject;
  const Eigen::JacobiSVD<Plain> svd(J.derived());
  // JacobiSVD returns exactly min(m, n) values, sorted in decreasing order.
  const auto& sigma = svd.singularValues();
  return sigma(sigma.size() - 1);
}

/// Variable damping near singularities (Nakamura & Hanafusa 1986; Maciejewski & Klein 1988):
/// k^2 = k0^2 (1 - (sigma_min / epsilon)^2) inside the singular region sigma_min < epsilon, 0
/// outside, so that away from singularities J* is exactly J^+ (no tracking error is traded for
/// nothing) and the damping grows continuously to k0^2 at the singularity.
struct DampingOptions {
  double epsilon = 0.04;      ///< size of the singular region, in singular-value units (m/rad)
  double max_damping = 0.04;  ///< k0 (same units); |qd| <= |v| / (2 k0) at the singularity
};

/// k^2 for the smallest singular value sigma_min (see DampingOptions).
inline double damping_factor(double sigma_min, const DampingOptions& options) {
  if (!(sigma_min < options.epsilon)) return 0.0;
  const double r = sigma_min / options.epsilon;
  return options.max_damping * options.max_damping * (1.0 - r * r);
}

/// J* with the variable damping of DampingOptions; `k2_out` (optional) receives k^2.
template <class Derived>
detail::TransposeOf<Derived> adaptive_damped_inverse(const Eigen::MatrixBase<Derived>& J,
                                                     const DampingOptions& options = {},
                                                     double* k2_out = nullptr) {
  const double k2 = damping_factor(smallest_singular_value(J), options);
  if (k2_out != nullptr) *k2_out = k2;
  return damped_least_squares_inverse(J, k2);
}

/// What the SVD of a task Jacobian says about a configuration (dynamic sizes: a diagnostic).
struct SingularityAnalysis {
  Eigen::VectorXd singular_values;  ///< the min(m, n) singular values, decreasing
  double sigma_min = 0.0;           ///< the smallest of them
  int rank = 0;                     ///< number of singular values above the threshold
  bool singular = false;            ///< rank < min(m, n)
  /// m x k: unit task-space directions (left singular vectors) that the end effector cannot move
  /// along: those with sigma_i <= threshold, plus, when m > n, the m - n directions outside
  /// R(J) altogether. Orthonormal; J^T u ~ 0 for each (Sec. 3.8.1: N(J^T), the wrenches the
  /// structure absorbs, is the orthogonal complement of R(J)).
  Eigen::MatrixXd lost_directions;
};

/// Rank, smallest singular value and lost directions of J; `threshold` (same units as the
/// singular values) decides what counts as zero.
template <class Derived>
SingularityAnalysis analyze_singularity(const Eigen::MatrixBase<Derived>& J,
                                        double threshold = 1e-6) {
  const Eigen::MatrixXd Jd = J;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Jd, Eigen::ComputeFullU);
  SingularityAnalysis out;
  out.singular_values = svd.singularValues();
  out.sigma_min = out.singular_values(out.singular_values.size() - 1);  // sorted, decreasing
  const int p = static_cast<int>(out.singular_values.size());
  const int m = static_cast<int>(Jd.rows());
  out.rank = 0;
  for (int i = 0; i < p; ++i) out.rank += out.singular_values(i) > threshold ? 1 : 0;
  out.singular = out.rank < p;
  // Singular values are sorted, so the lost directions are the trailing columns of U.
  out.lost_directions = svd.matrixU().rightCols(m - out.rank);
  return out;
}

/// The model-level analysis of the task rows at q.
template <class Model, int M = 6>
SingularityAnalysis analyze_singularity(const Model& model, const JointVector<Model>& q,
                                        const TaskRows<M>& rows = kFullTask,
                                        double threshold = 1e-6) {
  return analyze_singularity(task_jacobian(model, q, rows), threshold);
}

// ---- Secondary objectives w(q) for null-space motions (Sec. 3.5.1) ----------------------------

/// Central-difference gradient (dw/dq)^T of a scalar function of q; step h (rad or m). Error
/// O(h^2) from truncation plus O(eps/h) from rounding: h = 1e-6 gives ~1e-10 relative.
template <class Model, class F>
JointVector<Model> numerical_gradient(const Model& model, const JointVector<Model>& q, F&& f,
                                      double h = 1e-6) {
  JointVector<Model> grad = zero_joint_vector(model);
  JointVector<Model> qp = q;
  for (int i = 0; i < model.dof(); ++i) {
    qp(i) = q(i) + h;
    const double fp = f(qp);
    qp(i) = q(i) - h;
    const double fm = f(qp);
    qp(i) = q(i);
    grad(i) = (fp - fm) / (2.0 * h);
  }
  return grad;
}

/// w(q) = sqrt(det(J J^T)) of the task rows of the model at q (Sec. 3.9: proportional to the
/// volume of the velocity ellipsoid; manipulability.hpp).
template <class Model, int M = 6>
double manipulability_objective(const Model& model, const JointVector<Model>& q,
                                const TaskRows<M>& rows = kFullTask) {
  return manipulability(task_jacobian(model, q, rows));
}

/// (dw/dq)^T of the manipulability by central differences of the model's Jacobian (the generated
/// headers have no Jacobian derivative with respect to q; 2n Jacobian evaluations, ~1e-10
/// relative accuracy with the default step).
template <class Model, int M = 6>
JointVector<Model> manipulability_gradient(const Model& model, const JointVector<Model>& q,
                                           const TaskRows<M>& rows = kFullTask, double h = 1e-6) {
  return numerical_gradient(
      model, q,
      [&](const JointVector<Model>& x) { return manipulability_objective(model, x, rows); }, h);
}

/// Joint-limit distance w(q) = -1/(2n) sum_i ((q_i - qbar_i) / (q_iM - q_im))^2, qbar_i the
/// middle of the range (Sec. 3.5.1): 0 at the middle of every range, decreasing towards the
/// limits. Joints without limits (HUGE_VAL) contribute nothing; n stays the number of joints.
template <class Model>
double joint_limit_objective(const Model& model, const JointVector<Model>& q) {
  const int n = model.dof();
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double lo = model.position_lower(i), hi = model.position_upper(i);
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo)) continue;
    const double r = (q(i) - 0.5 * (lo + hi)) / (hi - lo);
    sum += r * r;
  }
  return -sum / (2.0 * n);
}

/// Exact (dw/dq)^T of joint_limit_objective: -(q_i - qbar_i) / (n (q_iM - q_im)^2).
template <class Model>
JointVector<Model> joint_limit_gradient(const Model& model, const JointVector<Model>& q) {
  const int n = model.dof();
  JointVector<Model> grad = zero_joint_vector(model);
  for (int i = 0; i < n; ++i) {
    const double lo = model.position_lower(i), hi = model.position_upper(i);
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo)) continue;
    grad(i) = -(q(i) - 0.5 * (lo + hi)) / (n * (hi - lo) * (hi - lo));
  }
  return grad;
}

/// Distance from the tool origin to a point obstacle o, w(q) = |p(q) - o| (m). The book's measure
/// is min over the points p of the manipulator; the Model interface exposes only the tool frame
/// (no link origins), so this is the tool-origin term of that minimum. For several point
/// obstacles, take the minimum of these and the gradient of the active one.
template <class Model>
double obstacle_distance_objective(const Model& model, const JointVector<Model>& q,
                                   const Eigen::Vector3d& obstacle) {
  return (tool_pose(model, q).translation() - obstacle).norm();
}

/// Exact (dw/dq)^T of obstacle_distance_objective: J_P^T (p - o) / |p - o| (the chain rule with
/// dp/dq = J_P, the position rows of the geometric Jacobian). Zero at p = o.
template <class Model>
JointVector<Model> obstacle_distance_gradient(const Model& model, const JointVector<Model>& q,
                                              const Eigen::Vector3d& obstacle) {
  const Eigen::Vector3d d = tool_pose(model, q).translation() - obstacle;
  const double r = d.norm();
  if (!(r > 0.0)) return zero_joint_vector(model);
  const Jacobian<Model> J = jacobian(model, q);
  return J.template topRows<3>().transpose() * (d / r);
}

// ---- Joint velocities for a task velocity -----------------------------------------------------

/// qd = J^+ v + (I - J^+ J) qd_a (Sec. 3.5.1: the qd with J qd = v
/// closest to qd_a). v: M entries (the rows of [v; omega] in `rows`). Use
/// qd_a = k_a * (one of the gradients above) for a null-space motion that increases w(q)
/// without moving the task (k_a > 0; k_a < 0 decreases it).
template <class Model, class VDerived, int M = 6>
JointVector<Model> resolve_redundancy(const Model& model, const JointVector<Model>& q,
                                      const Eigen::MatrixBase<VDerived>& v,
                                      const JointVector<Model>& qd_a,
                                      const TaskRows<M>& rows = kFullTask) {
  const TaskJacobian<Model, M> J = task_jacobian(model, q, rows);
  const auto J_pinv = right_pseudo_inverse(J);
  return J_pinv * v + null_space_projector(J, J_pinv) * qd_a;
}

/// qd = W^-1 J^T (J W^-1 J^T)^-1 v: the solution of J qd = v of least 1/2 qd^T W qd.
template <class Model, class VDerived, class WDerived, int M = 6>
JointVector<Model> weighted_minimum_norm_velocity(const Model& model, const JointVector<Model>& q,
                                                  const Eigen::MatrixBase<VDerived>& v,
                                                  const Eigen::MatrixBase<WDerived>& W,
                                                  const TaskRows<M>& rows = kFullTask) {
  return weighted_right_pseudo_inverse(task_jacobian(model, q, rows), W) * v;
}

/// qd = J* v with the variable damping (DampingOptions) plus (I - J* J) qd_a: the pseudo-inverse
/// solution away from singularities and a bounded one near them, where the task is no longer
/// tracked exactly along the lost directions. `k2_out` (optional) receives k^2 (0: undamped).
template <class Model, class VDerived, int M = 6>
JointVector<Model> damped_velocity(const Model& model, const JointVector<Model>& q,
                                   const Eigen::MatrixBase<VDerived>& v,
                                   const DampingOptions& options = {},
                                   const TaskRows<M>& rows = kFullTask,
                                   const JointVector<Model>* qd_a = nullptr,
                                   double* k2_out = nullptr) {
  const TaskJacobian<Model, M> J = task_jacobian(model, q, rows);
  const auto J_star = adaptive_damped_inverse(J, options, k2_out);
  JointVector<Model> qd = J_star * v;
  if (qd_a != nullptr) qd += null_space_projector(J, J_star) * (*qd_a);
  return qd;
}

}  // namespace dyngen
