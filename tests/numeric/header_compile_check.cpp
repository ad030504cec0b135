// Compiled for every sample robot with the contract's strictest host flags: C++11, -Wall -Wextra
// -Wpedantic -Wconversion -Werror. Instantiates every generated function for double (and, in each
// robot's default variant, the model functions for float too), so a warning or a C++14 construct
// in the emitted code fails the build.
//
// It is also the one translation unit that compiles the model for the tests: the explicit
// instantiations of <robot>_instances.cpp (dyngen --instantiate double) are defined here,
// and the tests (model_under_test.cpp, through the extern templates of <robot>_instances.hpp)
// link them instead of compiling the header again.
//
// DYNGEN_FUNCTION_SUBSET: a header generated with --functions (and instantiated for the types
// its variant lists): the explicit instantiations of <robot>_instances.cpp, which are every
// function the header has for every listed type, are the whole check; instantiate_all below
// calls the full set.
#include DYNGEN_MODEL_HEADER
#include DYNGEN_MODEL_INSTANCES_SOURCE

#ifndef DYNGEN_FUNCTION_SUBSET
namespace model = dyngen_models::DYNGEN_MODEL_NAMESPACE;

template <class T>
void instantiate_all() {
  T q[model::kDof] = {}, qd[model::kDof] = {}, qdd[model::kDof] = {}, out[6 + model::kDof] = {};
  T pose[16], jac[6 * model::kDof], matrix[model::kDof * model::kDof];
  model::forward_kinematics(q, pose);
  model::jacobian(q, jac);
  model::mass_matrix(q, matrix);
  model::coriolis_matrix(q, qd, matrix);
  model::gravity(q, out);
  model::friction(qd, out);
  model::inverse_dynamics(q, qd, qdd, out);
  model::coriolis_vector(q, qd, out);
  model::nonlinear_effects(q, qd, out);
  model::mass_matrix_and_nonlinear_effects(q, qd, matrix, out);
  model::jacobian_dot_qd(q, qd, out);
  out[0] = model::kinetic_energy(q, qd) + model::potential_energy(q);
  T y[model::kDof * model::kNumStandardParams], base[model::kNumBaseParams];
  model::regressor(q, qd, qdd, y);
  model::base_regressor(q, qd, qdd, y);
  T all_params[model::kNumParams] = {};  // the standard vector, then any marked lengths
  model::base_parameters(all_params, base);
#ifdef DYNGEN_SYMBOLIC_PARAMS
  T params[model::kNumParams];
  model::default_parameters(params);
  model::mass_matrix(params, q, matrix);
  model::coriolis_matrix(params, q, qd, matrix);
  model::gravity(params, q, out);
  model::friction(params, qd, out);
  model::inverse_dynamics(params, q, qd, qdd, out);
  model::coriolis_vector(params, q, qd, out);
  model::nonlinear_effects(params, q, qd, out);
  model::mass_matrix_and_nonlinear_effects(params, q, qd, matrix, out);
  out[0] = model::kinetic_energy(params, q, qd) + model::potential_energy(params, q);
#endif
#ifdef DYNGEN_CHRISTOFFEL
  T gamma[model::kDof * model::kDof * model::kDof];
  model::christoffel_symbols(q, gamma);
#endif
}

#ifndef DYNGEN_DOUBLE_ONLY  // float's strict warnings: each robot's default variant
template void instantiate_all<float>();
#endif
template void instantiate_all<double>();
#endif
