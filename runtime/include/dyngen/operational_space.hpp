// The dynamic model in the operational space (Siciliano et al., *Robotics*, Sec. 7.8), for any
// Model of dyngen/model.hpp and any m x n task Jacobian J (m <= n, full row rank):
//
//   B_A(q)       = (J B^-1 J^T)^-1
//   mu(q, qd)    = B_A (J B^-1 (C qd + tau_f) - Jdot qd)       (the book's C_A xd, see below)
//   g_A(q)       = Jbar^T g = B_A J B^-1 g
//   Jbar(q)      = B^-1 J^T B_A    the dynamically consistent pseudo-inverse: the right inverse of
//                                  J weighted by B (the book's Jbar_A, whose transpose is
//                                  written there as Jbar^T = B_A J B^-1)
//   N(q)         = I - J^T Jbar^T  the null-space torque projector
//
// and the task-space inverse dynamics of the redundant case (redundancy resolved at the dynamic
// level, with h_A = 0):
//
//   tau = J^T (B_A xdd_d + mu + g_A) + N tau_0 = J^T gamma + N tau_0.
//
// The velocity term. The book's C_A xd = B_A J B^-1 C qd - B_A Jdot qd has only the Coriolis and
// centrifugal torques, because its joint-space model has no friction. The models here include
// friction in their dynamics (nonlinear_effects = C qd + F_v qd + f_s(qd) + g), so mu carries the
// friction torques through the same map: mu = Jbar^T (h - g) - B_A Jdot qd. With it the task-space
// inverse dynamics reproduces the model's inverse_dynamics exactly (non-redundant arm; redundant
// arm with tau_0 = the joint torque), and for a friction-free model mu is the book's C_A xd.
//
// The Jacobian. The book uses the analytical Jacobian J_A (derivatives of a minimal orientation
// representation). The overloads taking TaskRows use rows of the geometric Jacobian instead: for
// the position rows they coincide; with angular rows the task "acceleration" is the angular
// acceleration omega_dot, and B_A, mu, g_A are those of the geometric description. Pass J and
// Jdot qd to the general overload to use J_A.
//
// Numerics: B is factored once (LLT: it is symmetric positive definite) and only solved with;
// B_A is the solution of (J B^-1 J^T) B_A = I by LLT of that small m x m SPD matrix. Nothing is
// regularised: near a singularity of the task B_A grows without bound, and at a singularity
// (J B^-1 J^T not positive definite to working precision) std::domain_error is thrown. The
// factorisations are linalg::operational_space (linear_algebra.hpp), compiled once in the runtime
// library; the templates here evaluate the model and copy the terms into the task's types.
#pragma once

#include <Eigen/Core>
#include <stdexcept>

#include "dyngen/linear_algebra.hpp"
#include "dyngen/model.hpp"
#include "dyngen/task_jacobian.hpp"

namespace dyngen {

/// Operational-space quantities of one state (q, qd) for an m-dimensional task (see above).
template <class Model, int M>
struct OperationalSpaceModel {
  TaskJacobian<Model, M> J;                    ///< the task Jacobian used, m x n
  TaskMatrix<M> B_A;                           ///< (J B^-1 J^T)^-1, m x m, symmetric
  TaskVector<M> mu;                            ///< B_A (J B^-1 (C qd + tau_f) - Jdot qd)
  TaskVector<M> g_A;                           ///< Jbar^T g = B_A J B^-1 g
  Eigen::Matrix<double, Model::kDof, M> Jbar;  ///< B^-1 J^T B_A, n x m
  JointMatrix<Model> N;                        ///< I - J^T Jbar^T, n x n

  /// Jbar^T = B_A J B^-1, the operator that maps joint torques to task forces (Sec. 7.8:
  /// gamma_A - h_A = Jbar^T (tau - J^T h_A)).
  Eigen::Matrix<double, M, Model::kDof> Jbar_transpose() const { return Jbar.transpose(); }
};

/// The operational-space model for a given task Jacobian J (m x n) and Jdot qd (m) at (q, qd):
/// J may be rows of the geometric Jacobian or an analytical Jacobian. Throws
/// std::invalid_argument on size mismatch or m > n, std::domain_error if B is not positive
/// definite or J B^-1 J^T is singular (J rank deficient).
template <class Model, class DerivedJ, class DerivedA>
OperationalSpaceModel<Model, DerivedJ::RowsAtCompileTime> operational_space(
    const Model& model, const JointVector<Model>& q, const JointVector<Model>& qd,
    const Eigen::MatrixBase<DerivedJ>& J, const Eigen::MatrixBase<DerivedA>& Jdot_qd) {
  constexpr int M = DerivedJ::RowsAtCompileTime;
  const int n = model.dof();
  const int m = static_cast<int>(J.rows());
  if (J.cols() != n || Jdot_qd.size() != m)
    throw std::invalid_argument("operational_space: J must be m x n and Jdot qd of size m");
  if (m > n)
    throw std::invalid_argument(
        "operational_space: the task has more dimensions than the arm has joints (J J^T and "
        "J B^-1 J^T are singular)");

  OperationalSpaceModel<Model, M> os;
  os.J = J;
  const JointVector<Model> g = gravity(model, q);
  // h - g = C qd + F_v qd + f_s(qd): the velocity-dependent joint torques (see the header note).
  const JointVector<Model> velocity_torques = nonlinear_effects(model, q, qd) - g;
  const linalg::OperationalSpaceTerms terms =
      linalg::operational_space(linalg::bounded(os.J), linalg::bounded(mass_matrix(model, q)), g,
                                velocity_torques, linalg::bounded_vector(Jdot_qd));
  os.B_A = terms.B_A;
  os.mu = terms.mu;
  os.g_A = terms.g_A;
  os.Jbar = terms.Jbar;
  os.N = terms.N;
  return os;
}

/// The operational-space model for the task made of the rows `rows` of the geometric Jacobian
/// (e.g. kFullTask, kPositionTask, kPlanarPositionTask).
template <class Model, int M>
OperationalSpaceModel<Model, M> operational_space(const Model& model, const JointVector<Model>& q,
                                                  const JointVector<Model>& qd,
                                                  const TaskRows<M>& rows) {
  return operational_space(model, q, qd, task_jacobian(model, q, rows),
                           task_jacobian_dot_qd(model, q, qd, rows));
}

/// The task force gamma = B_A xdd_d + mu + g_A that produces the task acceleration xdd_d (Sec. 7.8:
/// B_A xdd + C_A xd + g_A = gamma_A - h_A, with h_A = 0).
template <class Model, int M, class Derived>
TaskVector<M> task_force(const OperationalSpaceModel<Model, M>& os,
                         const Eigen::MatrixBase<Derived>& xdd_d) {
  if (xdd_d.size() != os.B_A.rows())
    throw std::invalid_argument("task_force: xdd_d must have the task's dimension");
  return os.B_A * xdd_d + os.mu + os.g_A;
}

/// Task-space inverse dynamics tau = J^T (B_A xdd_d + mu + g_A) + N tau_0 (Sec. 7.8:
/// tau = J_A^T gamma_A + (I - J_A^T Jbar_A^T) tau_0). The torque tau_0 is projected so
/// that it changes no task acceleration: it shapes only the internal motions of a redundant arm
/// (for a non-redundant arm N = 0).
template <class Model, int M, class DerivedX, class DerivedT>
JointVector<Model> task_space_inverse_dynamics(const OperationalSpaceModel<Model, M>& os,
                                               const Eigen::MatrixBase<DerivedX>& xdd_d,
                                               const Eigen::MatrixBase<DerivedT>& tau_0) {
  if (tau_0.size() != os.N.rows())
    throw std::invalid_argument("task_space_inverse_dynamics: tau_0 must have n entries");
  return os.J.transpose() * task_force(os, xdd_d) + os.N * tau_0;
}

/// Task-space inverse dynamics with tau_0 = 0: tau = J^T (B_A xdd_d + mu + g_A).
template <class Model, int M, class DerivedX>
JointVector<Model> task_space_inverse_dynamics(const OperationalSpaceModel<Model, M>& os,
                                               const Eigen::MatrixBase<DerivedX>& xdd_d) {
  return os.J.transpose() * task_force(os, xdd_d);
}

}  // namespace dyngen
