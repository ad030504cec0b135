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

#include <Eigen/Core>
#include <limits>
#include <stdexcept>

#include "dyngen/linear_algebra.hpp"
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

// The SVDs are linalg:: functions compiled once in the runtime library (linear_algebra.hpp):
// the templates here only copy J into a bounded matrix and the results into the task's types.

/// Velocity manipulability ellipsoid of J: centre 0, axes u_i, semi-axes sigma_i (descending).
template <class DerivedJ>
Ellipsoid<DerivedJ::RowsAtCompileTime> velocity_ellipsoid(const Eigen::MatrixBase<DerivedJ>& J) {
  linalg::Matrix U;
  linalg::Vector sigma;
  linalg::left_singular(linalg::bounded(J), U, sigma);
  Ellipsoid<DerivedJ::RowsAtCompileTime> e;
  e.axes = U;
  e.semi_axes = sigma;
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
  return linalg::manipulability(linalg::bounded(J));
}

/// Velocity transmission ratio along the direction u (normalised here):
/// (u^T (J J^T)^-1 u)^(-1/2) = (sum_i (u_i^T u)^2 / sigma_i^2)^(-1/2); 0 when u has a component
/// along a direction lost at a singularity. No rank tolerance: exactly at a singularity a u in the
/// remaining span has a rounding-size component along the lost direction, so the value there is
/// not meaningful (force_transmission_ratio is). Throws std::invalid_argument for u = 0.
template <class DerivedJ, class DerivedU>
double velocity_transmission_ratio(const Eigen::MatrixBase<DerivedJ>& J,
                                   const Eigen::MatrixBase<DerivedU>& u) {
  return linalg::velocity_transmission_ratio(linalg::bounded(J), linalg::bounded_vector(u));
}

/// Force transmission ratio along the direction u (normalised here): (u^T J J^T u)^(-1/2) =
/// 1 / |J^T u|; +infinity along a direction lost at a singularity. Throws std::invalid_argument
/// for u = 0.
template <class DerivedJ, class DerivedU>
double force_transmission_ratio(const Eigen::MatrixBase<DerivedJ>& J,
                                const Eigen::MatrixBase<DerivedU>& u) {
  return linalg::force_transmission_ratio(linalg::bounded(J), linalg::bounded_vector(u));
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
  const int n = model.dof();
  if (J.cols() != n || J.rows() > n)
    throw std::invalid_argument(
        "dynamic_manipulability_ellipsoid: J must be m x n with m <= n (J J^T invertible)");
  const linalg::DynamicEllipsoidTerms terms = linalg::dynamic_manipulability_ellipsoid(
      linalg::bounded(J), linalg::bounded(mass_matrix(model, q)),
      linalg::bounded_vector(gravity(model, q)));
  DynamicManipulabilityEllipsoid<DerivedJ::RowsAtCompileTime> e;
  e.centre = terms.centre;
  e.shape = terms.shape;
  e.axes = terms.axes;
  e.semi_axes = terms.semi_axes;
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
