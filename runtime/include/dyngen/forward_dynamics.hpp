// Forward dynamics over any Model (dyngen/model.hpp): the joint accelerations the torques produce.
//
// Direct dynamics from the Lagrange model (Siciliano et al., *Robotics*, Sec. 7.6):
//   qdd = B^-1(q) (tau - tau'),
//   tau'(q, qd) = C(q, qd) qd + F_v qd + f_s(qd) + g(q) + J^T(q) h_e
// The model's nonlinear_effects() is exactly C qd + F_v qd + f_s(qd) + g, so only J^T h_e is added
// here, and only when h_e != 0 (the Jacobian costs about as much as B for a generated model).
// Wrenches at other frames than the tool enter as their joint-space image tau_external =
// sum_f J_f^T h_f, which the caller computes (for a Chain: external_wrench_torques(), rnea.hpp;
// for a generated model from its frame Jacobians), with the same convention as J^T h_e.
//
// B is symmetric positive definite for any physical parameter set (it is the kinetic-energy
// metric, Sec. 7.1.1: T = 1/2 qd^T B qd > 0 for qd != 0), so it is factored
// by Cholesky (LLT), never inverted: the solve is O(n^3/6) and backward stable. Parameters that
// are not physically consistent (e.g. identified ones) can make B indefinite; LLT then reports
// failure and the pivoting LDL^T is used instead, which still solves any non-singular B.
//
// The factorisation is linalg::solve_mass_matrix (linear_algebra.hpp), compiled once in the runtime
// library. For a generated model (fixed kDof) every temporary is a fixed-size or bounded Eigen
// object on the stack: no heap allocation per call. ChainModel (kDof = Eigen::Dynamic) allocates.
#pragma once

#include <Eigen/Core>
#include <type_traits>
#include <utility>

#include "dyngen/linear_algebra.hpp"
#include "dyngen/model.hpp"

namespace dyngen {

namespace detail {

/// Whether Model has the generated headers' fused mass_matrix_and_nonlinear_effects(q, qd, B, h),
/// which shares the common subexpressions of B and h (ChainModel does not have it).
template <class Model, class = void>
struct HasFusedMassMatrixAndNonlinearEffects : std::false_type {};
template <class Model>
struct HasFusedMassMatrixAndNonlinearEffects<
    Model, std::void_t<decltype(std::declval<const Model&>().mass_matrix_and_nonlinear_effects(
               std::declval<const double*>(), std::declval<const double*>(),
               std::declval<double*>(), std::declval<double*>()))>> : std::true_type {};

/// B(q) and h = C qd + F_v qd + f_s(qd) + g into B and h (already sized n x n and n).
template <class Model>
void mass_matrix_and_nonlinear_effects(const Model& model, const JointVector<Model>& q,
                                       const JointVector<Model>& qd, JointMatrix<Model>& B,
                                       JointVector<Model>& h) {
  if constexpr (HasFusedMassMatrixAndNonlinearEffects<Model>::value) {
    model.mass_matrix_and_nonlinear_effects(q.data(), qd.data(), B.data(), h.data());
  } else {
    model.mass_matrix(q.data(), B.data());
    model.nonlinear_effects(q.data(), qd.data(), h.data());
  }
}

}  // namespace detail

/// Joint accelerations qdd (rad/s^2 or m/s^2) for the torques/forces tau at the state (q, qd):
///   qdd = B^-1 (tau - C qd - F_v qd - f_s(qd) - g - J^T h_e)          (Sec. 7.6)
/// `tool_wrench` h_e = [f; mu]: force (N) then moment (N m, about the tool-frame origin),
/// base-frame components, exerted *by the tool on the environment*
/// (InverseDynamicsOptions::tool_wrench's convention, so forward_dynamics inverts inverse_dynamics
/// with the same wrench). No heap for a fixed-size model.
template <class Model>
JointVector<Model> forward_dynamics(const Model& model, const JointVector<Model>& q,
                                    const JointVector<Model>& qd, const JointVector<Model>& tau,
                                    const Vector6& tool_wrench = Vector6::Zero()) {
  const int n = model.dof();
  JointMatrix<Model> B(n, n);
  JointVector<Model> h(n);
  detail::mass_matrix_and_nonlinear_effects(model, q, qd, B, h);
  JointVector<Model> rhs = tau - h;
  // Exact zero test: a wrench that is not applied costs nothing; any non-zero one is applied.
  if (!tool_wrench.isZero(0.0)) rhs.noalias() -= jacobian(model, q).transpose() * tool_wrench;
  return linalg::solve_mass_matrix(linalg::bounded(B), rhs);
}

/// forward_dynamics() with, besides the tool wrench, the joint-space image tau_external (n, N m or
/// N per joint) of wrenches the robot exerts on its environment elsewhere:
///   qdd = B^-1 (tau - C qd - F_v qd - f_s(qd) - g - J^T h_e - tau_external),
/// tau_external = sum_f J_f^T h_f with h_f = [f; mu] exerted *by the robot* at frame f, J_f that
/// frame's world-aligned geometric Jacobian (for a Chain: external_wrench_torques(), rnea.hpp).
/// So it inverts inverse_dynamics() with the same wrenches (InverseDynamicsOptions::frame_wrenches
/// for a Chain, or the overload below). No heap for a fixed-size model.
template <class Model>
JointVector<Model> forward_dynamics(const Model& model, const JointVector<Model>& q,
                                    const JointVector<Model>& qd, const JointVector<Model>& tau,
                                    const Vector6& tool_wrench,
                                    const JointVector<Model>& tau_external) {
  return forward_dynamics(model, q, qd, JointVector<Model>(tau - tau_external), tool_wrench);
}

/// The torques/forces the joints need for the motion (q, qd, qdd) against the wrench h_e (same
/// convention as forward_dynamics): tau = B qdd + C qd + F_v qd + f_s(qd) + g + J^T h_e, the
/// inverse of forward_dynamics. Without a wrench it is model.inverse_dynamics().
template <class Model>
JointVector<Model> inverse_dynamics(const Model& model, const JointVector<Model>& q,
                                    const JointVector<Model>& qd, const JointVector<Model>& qdd,
                                    const Vector6& tool_wrench) {
  JointVector<Model> tau = inverse_dynamics(model, q, qd, qdd);
  if (!tool_wrench.isZero(0.0)) tau.noalias() += jacobian(model, q).transpose() * tool_wrench;
  return tau;
}

/// inverse_dynamics() with the tool wrench and the joint-space image tau_external of other
/// wrenches (forward_dynamics()'s convention): ... + J^T h_e + tau_external, the inverse of the
/// forward_dynamics() above.
template <class Model>
JointVector<Model> inverse_dynamics(const Model& model, const JointVector<Model>& q,
                                    const JointVector<Model>& qd, const JointVector<Model>& qdd,
                                    const Vector6& tool_wrench,
                                    const JointVector<Model>& tau_external) {
  JointVector<Model> tau = inverse_dynamics(model, q, qd, qdd, tool_wrench);
  tau += tau_external;
  return tau;
}

}  // namespace dyngen
