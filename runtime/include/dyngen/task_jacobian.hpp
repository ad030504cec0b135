// Task Jacobians: chosen rows of a model's 6 x n geometric Jacobian, shared by the operational
// space model (operational_space.hpp) and the manipulability ellipsoids (manipulability.hpp).
//
// Why rows: Siciliano et al., *Robotics*, write both topics for "the" Jacobian of the task, whose
// dimension m is that of the operational space. A spatial arm positioning its tool uses rows 0-2
// (m = 3); a planar arm moving in the base x-y plane uses rows 0-1 (m = 2) - over all 6 rows its
// J J^T is singular at every configuration (for the two-link planar arm, Sec. 3.9 computes
// w = |det(J)| on the 2 x 2 positional Jacobian). The book's operational space model (Sec. 7.8)
// uses the analytical Jacobian J_A; every function that takes a task takes
// either rows of the geometric Jacobian (identical to J_A for the position rows) or J itself, so
// that an analytical Jacobian can be passed.
#pragma once

#include <Eigen/Core>
#include <array>

#include "dyngen/model.hpp"

namespace dyngen {

/// Throws the std::invalid_argument of checked_task_row for the row r.
[[noreturn]] void throw_not_a_task_row(int r);

/// The rows of the 6 x n geometric Jacobian (0-2: linear velocity of the tool origin, 3-5:
/// angular velocity, base frame) that define an m-dimensional task, in the task's order.
template <int M>
struct TaskRows {
  std::array<int, M> index;
};

/// All six rows: tool linear and angular velocity (m = 6).
inline constexpr TaskRows<6> kFullTask{{0, 1, 2, 3, 4, 5}};
/// Tool-origin position (m = 3).
inline constexpr TaskRows<3> kPositionTask{{0, 1, 2}};
/// Tool orientation, angular velocity (m = 3).
inline constexpr TaskRows<3> kOrientationTask{{3, 4, 5}};
/// Tool-origin position in the base x-y plane, for planar arms (m = 2).
inline constexpr TaskRows<2> kPlanarPositionTask{{0, 1}};

/// m x n task Jacobian of a model (column-major: it is only read by the algorithms).
template <class Model, int M>
using TaskJacobian = Eigen::Matrix<double, M, Model::kDof>;
template <int M>
using TaskVector = Eigen::Matrix<double, M, 1>;
template <int M>
using TaskMatrix = Eigen::Matrix<double, M, M>;

/// r if it is a row of the 6 x n Jacobian (0-5); throws std::invalid_argument otherwise. Inline
/// and called where a task row is used, so that the compiler sees the bound on the access path.
inline int checked_task_row(int r) {
  if (r < 0 || r > 5) throw_not_a_task_row(r);
  return r;
}

/// The rows `rows` of the geometric Jacobian at q. Throws std::invalid_argument for a row outside
/// 0-5.
template <class Model, int M>
TaskJacobian<Model, M> task_jacobian(const Model& model, const JointVector<Model>& q,
                                     const TaskRows<M>& rows) {
  const Jacobian<Model> full = jacobian(model, q);
  TaskJacobian<Model, M> J(M, model.dof());
  for (int i = 0; i < M; ++i)
    J.row(i) = full.row(checked_task_row(rows.index[static_cast<size_t>(i)]));
  return J;
}

/// The same rows of Jdot qd (the task acceleration at qdd = 0).
template <class Model, int M>
TaskVector<M> task_jacobian_dot_qd(const Model& model, const JointVector<Model>& q,
                                   const JointVector<Model>& qd, const TaskRows<M>& rows) {
  const Vector6 full = jacobian_dot_qd(model, q, qd);
  TaskVector<M> a;
  for (int i = 0; i < M; ++i) a[i] = full[checked_task_row(rows.index[static_cast<size_t>(i)])];
  return a;
}

}  // namespace dyngen
