// Redundancy resolution, damped least squares and singularity analysis over a Model
// (dyngen/model.hpp): thin templates over the Jacobian's Eigen type and over the model, on top of
// the compiled linalg:: functions (linear_algebra.hpp).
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
// touches the heap; SingularityAnalysis is the exception (dynamic sizes, it is a diagnostic). The
// decompositions are the linalg:: functions compiled once in the runtime library
// (linear_algebra.hpp, at most kMaxJoints joints); the templates copy J into a bounded matrix and
// the result into the types below.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "dyngen/linear_algebra.hpp"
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

/// Throws std::invalid_argument unless `rows` is a non-empty subset of the 6 twist rows.
void check_row_mask(RowMask rows);

// ---- Result types -------------------------------------------------------------------------------

/// A plain matrix, column-major (Eigen requires row-major storage for compile-time row vectors).
template <int Rows, int Cols, int MaxRows = Rows, int MaxCols = Cols>
using PlainMatrix =
    Eigen::Matrix<double, Rows, Cols, (Rows == 1 && Cols != 1) ? Eigen::RowMajor : Eigen::ColMajor,
                  MaxRows, MaxCols>;

// Shapes derived from a task Jacobian J (m x n): J^T (n x m), m x m, n x n, n-vector, and the
// rows of a 6-row matrix selected by a RowMask. Fixed-size where J is.
template <class D>
using TransposeOf = PlainMatrix<D::ColsAtCompileTime, D::RowsAtCompileTime, D::MaxColsAtCompileTime,
                                D::MaxRowsAtCompileTime>;
template <class D>
using TaskSquareOf = PlainMatrix<D::RowsAtCompileTime, D::RowsAtCompileTime,
                                 D::MaxRowsAtCompileTime, D::MaxRowsAtCompileTime>;
template <class D>
using JointSquareOf = PlainMatrix<D::ColsAtCompileTime, D::ColsAtCompileTime,
                                  D::MaxColsAtCompileTime, D::MaxColsAtCompileTime>;
template <class D>
using JointVectorOf = PlainMatrix<D::ColsAtCompileTime, 1, D::MaxColsAtCompileTime, 1>;
template <class D>
using SelectedRowsOf =
    PlainMatrix<Eigen::Dynamic, D::ColsAtCompileTime, 6, D::MaxColsAtCompileTime>;
/// A task-space vector of up to 6 entries (run-time size).
using SelectedRowsVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 6, 1>;

/// The rows of a 6-row matrix or vector (a Jacobian, a twist) selected by `rows`, in order.
template <class Derived>
SelectedRowsOf<Derived> select_rows(const Eigen::MatrixBase<Derived>& M, RowMask rows) {
  static_assert(Derived::RowsAtCompileTime == 6 || Derived::RowsAtCompileTime == Eigen::Dynamic,
                "select_rows expects a 6-row matrix");
  check_row_mask(rows);
  SelectedRowsOf<Derived> out(mask_dimension(rows), M.cols());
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
TransposeOf<Derived> right_pseudo_inverse(const Eigen::MatrixBase<Derived>& J) {
  return linalg::right_pseudo_inverse(linalg::bounded(J));
}

/// Weighted right pseudo-inverse W^-1 J^T (J W^-1 J^T)^-1 (Sec. 3.5.1,
/// Lagrange multipliers): qd = J^#_W v minimises 1/2 qd^T W qd subject to J qd = v.
/// W: n x n symmetric positive definite (e.g. the mass matrix, or per-joint costs).
template <class Derived, class WDerived>
TransposeOf<Derived> weighted_right_pseudo_inverse(const Eigen::MatrixBase<Derived>& J,
                                                   const Eigen::MatrixBase<WDerived>& W) {
  return linalg::weighted_right_pseudo_inverse(linalg::bounded(J), linalg::bounded(W));
}

/// Damped least-squares inverse J* = J^T (J J^T + k^2 I)^-1 (Sec. 3.5.2): qd = J* v minimises
/// |v - J qd|^2 + k^2 |qd|^2. For k > 0 it exists at every
/// configuration and |J* v| <= |v| / (2k). For m > n the identical (J^T J + k^2 I)^-1 J^T is used
/// (it is the least-squares left inverse at k = 0).
template <class Derived>
TransposeOf<Derived> damped_least_squares_inverse(const Eigen::MatrixBase<Derived>& J, double k2) {
  return linalg::damped_least_squares_inverse(linalg::bounded(J), k2);
}

/// Pseudo-inverse from the SVD, V Sigma^+ U^T with 1/sigma_i only for sigma_i > tolerance
/// (Sec. 3.5: the general form, defined at singularities too, where it
/// drops the lost directions instead of blowing up).
template <class Derived>
TransposeOf<Derived> svd_pseudo_inverse(const Eigen::MatrixBase<Derived>& J,
                                        double tolerance = 1e-12) {
  return linalg::svd_pseudo_inverse(linalg::bounded(J), tolerance);
}

/// Null-space projector I - J_inv J for a generalised inverse J_inv of J (J^+ or J^#_W): it maps
/// any qd_a into N(J), so that J (I - J_inv J) qd_a = 0 (Sec. 3.5.1).
template <class Derived, class InvDerived>
JointSquareOf<Derived> null_space_projector(const Eigen::MatrixBase<Derived>& J,
                                            const Eigen::MatrixBase<InvDerived>& J_inv) {
  return linalg::null_space_projector(linalg::bounded(J), linalg::bounded(J_inv));
}

/// I - J^+ J with the right pseudo-inverse: the orthogonal projector onto N(J).
template <class Derived>
JointSquareOf<Derived> null_space_projector(const Eigen::MatrixBase<Derived>& J) {
  const linalg::Matrix Jb = linalg::bounded(J);
  return linalg::null_space_projector(Jb, linalg::right_pseudo_inverse(Jb));
}

// ---- Singularities and damping ----------------------------------------------------------------

/// Smallest singular value of J among its min(m, n) ones (0 at a singularity, Sec. 3.3:
/// rank J < min(m, n)).
template <class Derived>
double smallest_singular_value(const Eigen::MatrixBase<Derived>& J) {
  return linalg::smallest_singular_value(linalg::bounded(J));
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
TransposeOf<Derived> adaptive_damped_inverse(const Eigen::MatrixBase<Derived>& J,
                                             const DampingOptions& options = {},
                                             double* k2_out = nullptr) {
  const linalg::Matrix Jb = linalg::bounded(J);
  const double k2 = damping_factor(linalg::smallest_singular_value(Jb), options);
  if (k2_out != nullptr) *k2_out = k2;
  return linalg::damped_least_squares_inverse(Jb, k2);
}

/// Rank, smallest singular value and lost directions of J (SingularityAnalysis,
/// linear_algebra.hpp); `threshold` (same units as the singular values) decides what counts as
/// zero.
template <class Derived>
SingularityAnalysis analyze_singularity(const Eigen::MatrixBase<Derived>& J,
                                        double threshold = 1e-6) {
  return linalg::analyze_singularity(linalg::bounded(J), threshold);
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
/// Compiled in the runtime library on the model's KinematicsView (model.hpp).
double joint_limit_objective(const KinematicsView& model, const linalg::VectorRef& q);

/// Exact (dw/dq)^T of joint_limit_objective: -(q_i - qbar_i) / (n (q_iM - q_im)^2).
linalg::Vector joint_limit_gradient(const KinematicsView& model, const linalg::VectorRef& q);

template <class Model>
double joint_limit_objective(const Model& model, const JointVector<Model>& q) {
  return joint_limit_objective(kinematics_view(model), q);
}

template <class Model>
JointVector<Model> joint_limit_gradient(const Model& model, const JointVector<Model>& q) {
  return joint_limit_gradient(kinematics_view(model), q);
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
