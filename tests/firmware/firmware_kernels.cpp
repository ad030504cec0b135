// The definitions behind firmware_kernels.hpp: one wrapper per generated function, nothing else,
// so that the object compiled for the Cortex-M4 holds exactly the generated code.
#include "firmware_kernels.hpp"

#include DYNGEN_MODEL_HEADER

namespace model = dyngen_models::DYNGEN_MODEL_NAMESPACE;

// flatten inlines the template instantiation (and what it calls: inverse_dynamics calls friction)
// into the wrapper. Without it -Os may keep a wrapper as a tail call to a weak template symbol,
// and the wrapper's size and stack line would measure the call, not the function.
#define DYNGEN_FW_KERNEL __attribute__((flatten))

typedef dyngen_fw_scalar S;

extern "C" {
DYNGEN_FW_KERNEL void dyngen_fw_forward_kinematics(const S* q, S* pose) {
  model::forward_kinematics(q, pose);
}
DYNGEN_FW_KERNEL void dyngen_fw_jacobian(const S* q, S* J) { model::jacobian(q, J); }
DYNGEN_FW_KERNEL void dyngen_fw_jacobian_dot_qd(const S* q, const S* qd, S* out) {
  model::jacobian_dot_qd(q, qd, out);
}
DYNGEN_FW_KERNEL void dyngen_fw_mass_matrix(const S* q, S* B) { model::mass_matrix(q, B); }
DYNGEN_FW_KERNEL void dyngen_fw_coriolis_matrix(const S* q, const S* qd, S* C) {
  model::coriolis_matrix(q, qd, C);
}
DYNGEN_FW_KERNEL void dyngen_fw_gravity(const S* q, S* g) { model::gravity(q, g); }
DYNGEN_FW_KERNEL void dyngen_fw_friction(const S* qd, S* tau_f) { model::friction(qd, tau_f); }
DYNGEN_FW_KERNEL void dyngen_fw_inverse_dynamics(const S* q, const S* qd, const S* qdd, S* tau) {
  model::inverse_dynamics(q, qd, qdd, tau);
}
DYNGEN_FW_KERNEL void dyngen_fw_coriolis_vector(const S* q, const S* qd, S* c) {
  model::coriolis_vector(q, qd, c);
}
DYNGEN_FW_KERNEL void dyngen_fw_nonlinear_effects(const S* q, const S* qd, S* h) {
  model::nonlinear_effects(q, qd, h);
}
DYNGEN_FW_KERNEL void dyngen_fw_mass_matrix_and_nonlinear_effects(const S* q, const S* qd, S* B,
                                                                  S* h) {
  model::mass_matrix_and_nonlinear_effects(q, qd, B, h);
}
DYNGEN_FW_KERNEL void dyngen_fw_regressor(const S* q, const S* qd, const S* qdd, S* Y) {
  model::regressor(q, qd, qdd, Y);
}
DYNGEN_FW_KERNEL void dyngen_fw_base_regressor(const S* q, const S* qd, const S* qdd, S* Yb) {
  model::base_regressor(q, qd, qdd, Yb);
}
DYNGEN_FW_KERNEL void dyngen_fw_base_parameters(const S* params, S* base) {
  model::base_parameters(params, base);
}
DYNGEN_FW_KERNEL S dyngen_fw_kinetic_energy(const S* q, const S* qd) {
  return model::kinetic_energy(q, qd);
}
DYNGEN_FW_KERNEL S dyngen_fw_potential_energy(const S* q) { return model::potential_energy(q); }
DYNGEN_FW_KERNEL void dyngen_fw_forward_dynamics(const S* q, const S* qd, const S* tau, S* qdd) {
  model::forward_dynamics(q, qd, tau, qdd);
}
DYNGEN_FW_KERNEL void dyngen_fw_inverse_mass_matrix(const S* q, S* Binv) {
  model::inverse_mass_matrix(q, Binv);
}
DYNGEN_FW_KERNEL void dyngen_fw_mass_matrix_factor(const S* q, S* L, S* D) {
  model::mass_matrix_factor(q, L, D);
}
DYNGEN_FW_KERNEL void dyngen_fw_mass_matrix_solve(const S* L, const S* D, const S* b, S* x) {
  model::mass_matrix_solve(L, D, b, x);
}
DYNGEN_FW_KERNEL void dyngen_fw_inverse_dynamics_derivatives(const S* q, const S* qd, const S* qdd,
                                                             S* dtau_dq, S* dtau_dqd) {
  model::inverse_dynamics_derivatives(q, qd, qdd, dtau_dq, dtau_dqd);
}
DYNGEN_FW_KERNEL void dyngen_fw_forward_dynamics_derivatives(const S* q, const S* qd, const S* tau,
                                                             S* dqdd_dq, S* dqdd_dqd,
                                                             S* dqdd_dtau) {
  model::forward_dynamics_derivatives(q, qd, tau, dqdd_dq, dqdd_dqd, dqdd_dtau);
}
DYNGEN_FW_KERNEL void dyngen_fw_controller_terms(const S* q, const S* qd, S* pose, S* J, S* B,
                                                 S* h) {
  model::controller_terms(q, qd, pose, J, B, h);
}
DYNGEN_FW_KERNEL void dyngen_fw_operational_space_terms(const S* q, const S* qd, S* pose, S* J,
                                                        S* Binv, S* h) {
  model::operational_space_terms(q, qd, pose, J, Binv, h);
}
DYNGEN_FW_KERNEL void dyngen_fw_jacobian_dot(const S* q, const S* qd, S* Jdot) {
  model::jacobian_dot(q, qd, Jdot);
}
DYNGEN_FW_KERNEL void dyngen_fw_trig_cycle(const S* q, const S* qd, const S* qdd, S* J, S* tau) {
  model::JointTrig<S> trig;
  model::joint_trig(q, trig);
  model::jacobian(trig, J);
  model::inverse_dynamics(trig, qd, qdd, tau);
}
}
