// Every generated function of one robot (the header named by DYNGEN_MODEL_HEADER, namespace
// dyngen_models::DYNGEN_MODEL_NAMESPACE) behind a C symbol of its own, instantiated for one scalar:
// DYNGEN_FW_SCALAR, float on the ARM targets (the default) and double for the host reference.
// C linkage gives each function one plain name in `nm` and one line in the -fstack-usage report,
// and lets the accuracy program call the same object code that the Cortex-M4 check measures.
#pragma once

#ifndef DYNGEN_FW_SCALAR
#define DYNGEN_FW_SCALAR float
#endif

typedef DYNGEN_FW_SCALAR dyngen_fw_scalar;

extern "C" {
void dyngen_fw_forward_kinematics(const dyngen_fw_scalar* q, dyngen_fw_scalar* pose);
void dyngen_fw_jacobian(const dyngen_fw_scalar* q, dyngen_fw_scalar* J);
void dyngen_fw_jacobian_dot_qd(const dyngen_fw_scalar* q, const dyngen_fw_scalar* qd,
                               dyngen_fw_scalar* out);
void dyngen_fw_mass_matrix(const dyngen_fw_scalar* q, dyngen_fw_scalar* B);
void dyngen_fw_coriolis_matrix(const dyngen_fw_scalar* q, const dyngen_fw_scalar* qd,
                               dyngen_fw_scalar* C);
void dyngen_fw_gravity(const dyngen_fw_scalar* q, dyngen_fw_scalar* g);
void dyngen_fw_friction(const dyngen_fw_scalar* qd, dyngen_fw_scalar* tau_f);
void dyngen_fw_inverse_dynamics(const dyngen_fw_scalar* q, const dyngen_fw_scalar* qd,
                                const dyngen_fw_scalar* qdd, dyngen_fw_scalar* tau);
void dyngen_fw_coriolis_vector(const dyngen_fw_scalar* q, const dyngen_fw_scalar* qd,
                               dyngen_fw_scalar* c);
void dyngen_fw_nonlinear_effects(const dyngen_fw_scalar* q, const dyngen_fw_scalar* qd,
                                 dyngen_fw_scalar* h);
void dyngen_fw_mass_matrix_and_nonlinear_effects(const dyngen_fw_scalar* q,
                                                 const dyngen_fw_scalar* qd, dyngen_fw_scalar* B,
                                                 dyngen_fw_scalar* h);
void dyngen_fw_regressor(const dyngen_fw_scalar* q, const dyngen_fw_scalar* qd,
                         const dyngen_fw_scalar* qdd, dyngen_fw_scalar* Y);
void dyngen_fw_base_regressor(const dyngen_fw_scalar* q, const dyngen_fw_scalar* qd,
                              const dyngen_fw_scalar* qdd, dyngen_fw_scalar* Yb);
void dyngen_fw_base_parameters(const dyngen_fw_scalar* params, dyngen_fw_scalar* base);
dyngen_fw_scalar dyngen_fw_kinetic_energy(const dyngen_fw_scalar* q, const dyngen_fw_scalar* qd);
dyngen_fw_scalar dyngen_fw_potential_energy(const dyngen_fw_scalar* q);
void dyngen_fw_forward_dynamics(const dyngen_fw_scalar* q, const dyngen_fw_scalar* qd,
                                const dyngen_fw_scalar* tau, dyngen_fw_scalar* qdd);
void dyngen_fw_inverse_mass_matrix(const dyngen_fw_scalar* q, dyngen_fw_scalar* Binv);
void dyngen_fw_mass_matrix_factor(const dyngen_fw_scalar* q, dyngen_fw_scalar* L,
                                  dyngen_fw_scalar* D);
void dyngen_fw_mass_matrix_solve(const dyngen_fw_scalar* L, const dyngen_fw_scalar* D,
                                 const dyngen_fw_scalar* b, dyngen_fw_scalar* x);
void dyngen_fw_inverse_dynamics_derivatives(const dyngen_fw_scalar* q, const dyngen_fw_scalar* qd,
                                            const dyngen_fw_scalar* qdd, dyngen_fw_scalar* dtau_dq,
                                            dyngen_fw_scalar* dtau_dqd);
void dyngen_fw_forward_dynamics_derivatives(const dyngen_fw_scalar* q, const dyngen_fw_scalar* qd,
                                            const dyngen_fw_scalar* tau, dyngen_fw_scalar* dqdd_dq,
                                            dyngen_fw_scalar* dqdd_dqd,
                                            dyngen_fw_scalar* dqdd_dtau);
void dyngen_fw_controller_terms(const dyngen_fw_scalar* q, const dyngen_fw_scalar* qd,
                                dyngen_fw_scalar* pose, dyngen_fw_scalar* J, dyngen_fw_scalar* B,
                                dyngen_fw_scalar* h);
void dyngen_fw_operational_space_terms(const dyngen_fw_scalar* q, const dyngen_fw_scalar* qd,
                                       dyngen_fw_scalar* pose, dyngen_fw_scalar* J,
                                       dyngen_fw_scalar* Binv, dyngen_fw_scalar* h);
void dyngen_fw_jacobian_dot(const dyngen_fw_scalar* q, const dyngen_fw_scalar* qd,
                            dyngen_fw_scalar* Jdot);
/// joint_trig(q) once, then the JointTrig overloads of jacobian and inverse_dynamics on it (a
/// control cycle's shape).
void dyngen_fw_trig_cycle(const dyngen_fw_scalar* q, const dyngen_fw_scalar* qd,
                          const dyngen_fw_scalar* qdd, dyngen_fw_scalar* J, dyngen_fw_scalar* tau);
}
