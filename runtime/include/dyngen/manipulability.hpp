// Manipulability ellipsoids and measures (Siciliano et al., *Robotics*, Sec. 3.9), and the
// dynamic manipulability ellipsoid (Sec. 7.9), for an
// m x n task Jacobian J: rows of a model's geometric Jacobian (task_jacobian.hpp: kPositionTask
// for a spatial arm, kPlanarPositionTask for a planar one) or any J.
//
// With the singular value decomposition J = U Sigma V^T (sigma_1 >= ... >= sigma_m, sigma_i = 0
// for i > n or past the rank):
//   velocity ellipsoid  v^T (J J^T)^-1 v = 1       (image of qd^T qd = 1 through qd = J^+ v)
//                       axes u_i (columns of U, the eigenvectors of J J^T), semi-axes sigma_i;
//   force ellipsoid     gamma^T (J J^T) gamma = 1  (image of tau^T tau = 1 through tau = J^T gamma)
//                       the same axes, semi-axes 1/sigma_i (kineto-static duality: a
//                       direction of high velocity manipulability is one of low force
//                       manipulability, and vice versa);
//   measure             w = sqrt(det(J J^T)) = sigma_1 ... sigma_m (proportional to the volume
//                       of the velocity ellipsoid; = |det J| for a square J, a1 a2 |s2| for the
//                       planar two-link arm);
//   transmission ratios along a unit direction u (the manipulator as a mechanical transformer):
//     velocity          (u^T (J J^T)^-1 u)^(-1/2): the distance from the centre to the velocity
//                       ellipsoid along u, i.e. the task speed along u per unit joint speed;
//     force             (u^T (J J^T) u)^(-1/2) = 1 / |J^T u|: the same for the force ellipsoid.
//   Naming: the book calls the force ratio alpha = (u^T J J^T u)^(-1/2) and the velocity ratio
//   beta = (u^T (J J^T)^-1 u)^(-1/2); the functions here are named by what they measure to avoid
//   the ambiguity.
//
// Everything goes through the SVD of J itself rather than the eigenvalues of J J^T, so that a small
// sigma keeps its relative accuracy near a singularity (eigenvalues of J J^T would square the
// condition number), and so that a singular J (w = 0) gives exact zeros / infinities instead of
// a failed inverse.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "dyngen/model.hpp"
#include "dyngen/task_jacobian.hpp"

namespace dyngen {

/// An ellipsoid in an m-dimensional task space: the points centre + sum_i s_i semi_axes[i]
/// axes.col(i) with sum_i s_i^2 = 1. axes is orthonormal. A semi-axis may be 0 (the ellipsoid is
/// flat along that axis) or +infinity (unbounded along it).
template <int M>
struct Ellipsoid {
  TaskVector<M> centre;
  TaskMatrix<M> axes;       ///< column i: unit direction of principal axis i
  TaskVector<M> semi_axes;  ///< semi_axes[i]: half-length along axes.col(i)
};

/// The dynamic manipulability ellipsoid (Sec. 7.9) with its shape matrix Q: the points vdot with
/// (vdot - centre)^T Q (vdot - centre) = 1.
template <int M>
struct DynamicManipulabilityEllipsoid : Ellipsoid<M> {
  TaskMatrix<M> shape;  ///< Q = (J^+)^T B^T B J^+  (J^-T B^T B J^-1 for a square J)
};

/// (x - c)^T Q (x - c) of an ellipsoid, from its axes and semi-axes: 1 on the surface, < 1
/// inside. Infinite off a flat ellipsoid's span; an infinite semi-axis contributes 0.
template <int M, class Derived>
double ellipsoid_level(const Ellipsoid<M>& e, const Eigen::MatrixBase<Derived>& x) {
  const TaskVector<M> y = e.axes.transpose() * (x - e.centre);
  double level = 0.0;
  for (int i = 0; i < y.size(); ++i) {
    if (y[i] == 0.0) continue;  // also when the semi-axis is 0: the point is in the span
    level += (y[i] / e.semi_axes[i]) * (y[i] / e.semi_axes[i]);
  }
  return level;
}

namespace detail {

/// Full left singular vectors of J and the m singular values, descending, padded with zeros when
/// m > n.
// GCC 12 reports the copy of Eigen's fixed-size JacobiSVD singular values as maybe-uninitialized
// (a known false positive: which sizes trigger it depends on inlining); silenced here only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
template <class DerivedJ>
void left_singular(const Eigen::MatrixBase<DerivedJ>& J, TaskMatrix<DerivedJ::RowsAtCompileTime>& U,
                   TaskVector<DerivedJ::RowsAtCompileTime>& sigma) {
  using Plain = Eigen::Matrix<double, DerivedJ::RowsAtCompileTime, DerivedJ::ColsAtCompileTime>;
  const Eigen::JacobiSVD<Plain> svd(Plain(J), Eigen::ComputeFullU);
  U = svd.matrixU();
  sigma.setZero(J.rows());
  sigma.head(svd.singularValues().size()) = svd.singularValues();
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

inline void check_direction(double norm) {
  if (!(norm > 0.0) || !std::isfinite(norm))
    throw std::invalid_argument("transmission ratio: the direction u must be a nonzero vector");
}

}  // namespace detail

/// Velocity manipulability ellipsoid of J: centre 0, axes u_i, semi-axes sigma_i (descending).
template <class DerivedJ>
Ellipsoid<DerivedJ::RowsAtCompileTime> velocity_ellipsoid(const Eigen::MatrixBase<DerivedJ>& J) {
  Ellipsoid<DerivedJ::RowsAtCompileTime> e;
  detail::left_singular(J, e.axes, e.semi_axes);
  e.centre.setZero(J.rows());
  return e;
}

/// Force manipulability ellipsoid of J: the velocity ellipsoid's axes in the same order, semi-axes
/// 1/sigma_i (ascending; +infinity along a direction lost at a singularity).
template <class DerivedJ>
Ellipsoid<DerivedJ::RowsAtCompileTime> force_ellipsoid(const Eigen::MatrixBase<DerivedJ>& J) {
  Ellipsoid<DerivedJ::RowsAtCompileTime> e = velocity_ellipsoid(J);
  for (int i = 0; i < e.semi_axes.size(); ++i)
    e.semi_axes[i] =
        e.semi_axes[i] > 0.0 ? 1.0 / e.semi_axes[i] : std::numeric_limits<double>::infinity();
  return e;
}

/// Manipulability measure w = sqrt(det(J J^T)), as the product of the singular values (exactly 0
/// when m > n).
template <class DerivedJ>
double manipulability(const Eigen::MatrixBase<DerivedJ>& J) {
  if (J.rows() > J.cols()) return 0.0;
  TaskMatrix<DerivedJ::RowsAtCompileTime> U;
  TaskVector<DerivedJ::RowsAtCompileTime> sigma;
  detail::left_singular(J, U, sigma);
  // An explicit loop: GCC 12 flags Eigen's vectorised prod() of a fixed-size singular-value
  // vector as maybe-uninitialized (a false positive).
  double w = 1.0;
  for (Eigen::Index i = 0; i < sigma.size(); ++i) w *= sigma(i);
  return w;
}

/// Velocity transmission ratio along the direction u (normalised here):
/// (u^T (J J^T)^-1 u)^(-1/2) = (sum_i (u_i^T u)^2 / sigma_i^2)^(-1/2); 0 when u has a component
/// along a direction lost at a singularity. No rank tolerance: exactly at a singularity a u in the
/// remaining span has a rounding-size component along the lost direction, so the value there is
/// not meaningful (force_transmission_ratio is). Throws std::invalid_argument for u = 0.
template <class DerivedJ, class DerivedU>
double velocity_transmission_ratio(const Eigen::MatrixBase<DerivedJ>& J,
                                   const Eigen::MatrixBase<DerivedU>& u) {
  const double norm = u.norm();
  detail::check_direction(norm);
  TaskMatrix<DerivedJ::RowsAtCompileTime> U;
  TaskVector<DerivedJ::RowsAtCompileTime> sigma;
  detail::left_singular(J, U, sigma);
  const TaskVector<DerivedJ::RowsAtCompileTime> c = U.transpose() * (u / norm);
  double sum = 0.0;
  for (int i = 0; i < c.size(); ++i) {
    if (c[i] == 0.0) continue;
    if (sigma[i] == 0.0) return 0.0;
    sum += (c[i] / sigma[i]) * (c[i] / sigma[i]);
  }
  return 1.0 / std::sqrt(sum);
}

/// Force transmission ratio along the direction u (normalised here): (u^T J J^T u)^(-1/2) =
/// 1 / |J^T u|; +infinity along a direction lost at a singularity. Throws std::invalid_argument
/// for u = 0.
template <class DerivedJ, class DerivedU>
double force_transmission_ratio(const Eigen::MatrixBase<DerivedJ>& J,
                                const Eigen::MatrixBase<DerivedU>& u) {
  const double norm = u.norm();
  detail::check_direction(norm);
  const double t = (J.transpose() * (u / norm)).norm();
  return t > 0.0 ? 1.0 / t : std::numeric_limits<double>::infinity();
}

// ---- the same for a model and a task -------------------------------------------------------

template <class Model, int M>
Ellipsoid<M> velocity_ellipsoid(const Model& model, const JointVector<Model>& q,
                                const TaskRows<M>& rows) {
  return velocity_ellipsoid(task_jacobian(model, q, rows));
}

template <class Model, int M>
Ellipsoid<M> force_ellipsoid(const Model& model, const JointVector<Model>& q,
                             const TaskRows<M>& rows) {
  return force_ellipsoid(task_jacobian(model, q, rows));
}

template <class Model, int M>
double manipulability(const Model& model, const JointVector<Model>& q, const TaskRows<M>& rows) {
  return manipulability(task_jacobian(model, q, rows));
}

/// The dynamic manipulability ellipsoid (Sec. 7.9): the
/// task accelerations vdot reachable at qd = 0, h = 0 with unit-norm joint torques tau^T tau = 1,
/// through the minimum-norm joint acceleration qdd = J^+ vdot, tau = B J^+ vdot + g:
///
///   (vdot + J B^-1 g)^T (J^+)^T B^T B J^+ (vdot + J B^-1 g) = 1
///
/// so centre = -J B^-1 g (gravity shifts the ellipsoid: the part of the torque that holds the arm
/// up produces no acceleration) and shape Q = (B J^+)^T (B J^+). J^+ = J^-1 for a square J (the
/// non-redundant case, solved by LU), J^T (J J^T)^-1 otherwise (solved by LLT). Semi-axes are the
/// reciprocals of the singular values of B J^+ (ascending), axes its right singular vectors.
/// For a square J every unit tau gives a point vdot = J B^-1 (tau - g) on the surface; for a
/// redundant arm only those with B^-1 tau in the range of J^T do (the book's construction goes
/// through qdd = J^+ vdot), and other torques may reach past it.
/// Throws std::invalid_argument unless J is m x n with m <= n, std::domain_error if B is not
/// positive definite or J is rank deficient.
template <class Model, class DerivedJ>
DynamicManipulabilityEllipsoid<DerivedJ::RowsAtCompileTime> dynamic_manipulability_ellipsoid(
    const Model& model, const JointVector<Model>& q, const Eigen::MatrixBase<DerivedJ>& J) {
  constexpr int M = DerivedJ::RowsAtCompileTime;
  using JointMatrixColMajor = Eigen::Matrix<double, Model::kDof, Model::kDof>;
  using Plain = Eigen::Matrix<double, M, Model::kDof>;
  const int n = model.dof();
  const int m = static_cast<int>(J.rows());
  if (J.cols() != n || m > n)
    throw std::invalid_argument(
        "dynamic_manipulability_ellipsoid: J must be m x n with m <= n (J J^T invertible)");
  const Plain Jp(J);
  const JointMatrixColMajor B = mass_matrix(model, q);
  const Eigen::LLT<JointMatrixColMajor> B_llt(B);
  if (B_llt.info() != Eigen::Success)
    throw std::domain_error(
        "dynamic_manipulability_ellipsoid: the mass matrix is not positive "
        "definite");

  // B J^+ (n x m), by solving: B J^-1 = (J^-T B^T)^T, or B J^T (J J^T)^-1 = ((J J^T)^-1 J B^T)^T.
  Eigen::Matrix<double, Model::kDof, M> BJp(n, m);
  if (m == n) {
    const Eigen::FullPivLU<Eigen::Matrix<double, Model::kDof, M>> lu(Jp.transpose());
    if (!lu.isInvertible())
      throw std::domain_error("dynamic_manipulability_ellipsoid: J is singular");
    BJp = lu.solve(B.transpose()).transpose();
  } else {
    const Eigen::LLT<TaskMatrix<M>> JJt_llt(Jp * Jp.transpose());
    if (JJt_llt.info() != Eigen::Success)
      throw std::domain_error("dynamic_manipulability_ellipsoid: J J^T is singular");
    BJp = JJt_llt.solve(Jp * B.transpose()).transpose();
  }

  DynamicManipulabilityEllipsoid<M> e;
  e.centre = -(Jp * B_llt.solve(gravity(model, q)));
  e.shape = BJp.transpose() * BJp;
  const Eigen::JacobiSVD<Eigen::Matrix<double, Model::kDof, M>> svd(BJp, Eigen::ComputeFullV);
  e.axes = svd.matrixV();
  e.semi_axes.resize(m);
  for (int i = 0; i < m; ++i) e.semi_axes[i] = 1.0 / svd.singularValues()[i];
  return e;
}

/// The dynamic manipulability ellipsoid for the rows `rows` of the geometric Jacobian.
template <class Model, int M>
DynamicManipulabilityEllipsoid<M> dynamic_manipulability_ellipsoid(const Model& model,
                                                                   const JointVector<Model>& q,
                                                                   const TaskRows<M>& rows) {
  return dynamic_manipulability_ellipsoid(model, q, task_jacobian(model, q, rows));
}

}  // namespace dyngen
