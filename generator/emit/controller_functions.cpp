// The functions a controller or an optimiser calls every cycle: forward dynamics, the inverse
// inertia matrix and its factor (symbolic/mass_matrix_factor.hpp). Each is a program that
// computes B (and h) and then factors B as L^T D L in straight-line code, so that a tree's zeros
// of B cost nothing and the whole function is one body the compiler schedules at once.
#include <fmt/format.h>

#include <algorithm>
#include <cstddef>

#include "emit/function_spec_builders.hpp"
#include "symbolic/mass_matrix_factor.hpp"
#include "symbolic/program_composition.hpp"

namespace dyngen::emit::entries {

using GiNaC::ex;
using symbolic::Derivation;
using symbolic::NewtonEulerForm;
using symbolic::StraightLineProgram;
using symbolic::VelocityTerms;

namespace {

/// Symbols printed as the entries of an array argument (or local) of the generated function:
/// name[0] .. name[n - 1].
std::vector<ex> array_symbols(const std::string& name, int n) {
  std::vector<ex> entries;
  for (int i = 0; i < n; ++i) entries.push_back(GiNaC::symbol(fmt::format("{}[{}]", name, i)));
  return entries;
}

/// The outputs of a program that computes B (n x n) and then h (n, or none): the two split.
struct MassAndVelocityTerms {
  std::vector<ex> b, h;
};

MassAndVelocityTerms split_outputs(const StraightLineProgram& program, int n) {
  const std::vector<ex>& outputs = program.outputs();
  const auto end_of_b = outputs.begin() + static_cast<std::ptrdiff_t>(n) * n;
  return {std::vector<ex>(outputs.begin(), end_of_b), std::vector<ex>(end_of_b, outputs.end())};
}

/// B (the first n x n outputs of `program`) factored, in `program`.
symbolic::MassMatrixFactor factored(StraightLineProgram& program, int n) {
  return symbolic::factor_mass_matrix(program, split_outputs(program, n).b, n);
}

/// qdd = B^-1 (tau - tau_f - h) on one of the programs that compute B and h together: the
/// program, B's factor in it, and qdd.
struct ForwardDynamicsProgram {
  StraightLineProgram program;
  symbolic::MassMatrixFactor factor;
  std::vector<ex> qdd;
};

ForwardDynamicsProgram forward_dynamics_program(Derivation& d, VelocityTerms velocity) {
  const int n = d.dof();
  ForwardDynamicsProgram fd{d.mass_matrix_and_velocity_terms(velocity), {}, {}};
  const std::vector<ex> h = split_outputs(fd.program, n).h;
  const std::vector<ex> tau = array_symbols("tau", n), friction = array_symbols("tau_f", n);
  std::vector<ex> rhs;
  for (size_t i = 0; i < static_cast<size_t>(n); ++i)
    rhs.push_back(fd.program.define(tau[i] - friction[i] - h[i]));
  fd.factor = factored(fd.program, n);
  fd.qdd = symbolic::solve_with_factor(fd.program, fd.factor, rhs);
  return fd;
}

Formulation forward_dynamics_on(Derivation& d, VelocityTerms velocity, const std::string& name) {
  ForwardDynamicsProgram fd = forward_dynamics_program(d, velocity);
  fd.program.set_outputs(fd.qdd);
  return {name + ", then B = L^T D L and two triangular solves", std::move(fd.program)};
}

Formulations forward_dynamics(EmitContext& c) {
  Derivation& d = c.derivation;
  const std::string crba = "composite-rigid-body recursion and ";
  return {
      {forward_dynamics_on(d, VelocityTerms::kLinkFrame,
                           crba + "link-frame Newton-Euler with qdd = 0"),
       forward_dynamics_on(d, VelocityTerms::kSpatial, crba + "spatial Newton-Euler with qdd = 0"),
       forward_dynamics_on(d, VelocityTerms::kLinkFrameAndCompositeFirstMoments,
                           crba + "link-frame Newton-Euler with qdd = 0, no gravity, + "
                                  "composite first moments")},
      true,
      ""};
}

Formulations inverse_mass_matrix(EmitContext& c) {
  StraightLineProgram program = c.derivation.composite_rigid_body();
  const symbolic::MassMatrixFactor factor = factored(program, c.derivation.dof());
  program.set_outputs(symbolic::inverse_from_factor(program, factor));
  return single(program);
}

Formulations mass_matrix_factor(EmitContext& c) {
  StraightLineProgram program = c.derivation.composite_rigid_body();
  const symbolic::MassMatrixFactor factor = factored(program, c.derivation.dof());
  std::vector<ex> outputs = factor.l;
  outputs.insert(outputs.end(), factor.d.begin(), factor.d.end());
  program.set_outputs(std::move(outputs));
  return single(program);
}

/// x = B^-1 b from mass_matrix_factor's L and D: loops, the same for every robot.
std::string mass_matrix_solve_body(EmitContext& c, OpCount& ops) {
  const int n = c.derivation.dof();
  // Two triangular solves with a unit diagonal, n divisions: as the loops execute them.
  ops.multiplications += n * (n - 1);
  ops.additions += n * (n - 1);
  ops.divisions += n;
  return FunctionWriter::ops_comment(ops) +
         "  for (int i = 0; i < kDof; ++i) x[i] = b[i];\n"
         "  for (int k = kDof - 1; k >= 0; --k)  // L^T y = b\n"
         "    for (int i = k + 1; i < kDof; ++i) x[k] -= L[i * kDof + k] * x[i];\n"
         "  for (int i = 0; i < kDof; ++i) {  // L x = D^-1 y\n"
         "    x[i] /= D[i];\n"
         "    for (int j = 0; j < i; ++j) x[i] -= L[i * kDof + j] * x[j];\n"
         "  }\n";
}

/// d tau_f / d qd = A^T diag(F_v + F_s sigma') A: the viscous friction (and the smooth Coulomb
/// friction's rate) of every tree joint on the coordinates moving it (the discontinuous Coulomb
/// torque is constant away from qd = 0, and its derivative zero).
std::vector<ex> viscous_friction_derivative(Derivation& d) {
  const symbolic::CoupledCoordinates& coupling = d.coupling();
  const int n = d.dof();
  std::vector<ex> derivative(static_cast<size_t>(n) * static_cast<size_t>(n), ex(0));
  for (int k = 0; k < coupling.tree().dof(); ++k) {
    const symbolic::JointFriction& friction = d.parameters().friction(k);
    ex viscous = friction.viscous;
    if (friction.smooth)
      viscous += friction.coulomb_positive * *coupling.tree().joint(k).smooth_coulomb_rate;
    if (viscous.is_zero()) continue;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        derivative[static_cast<size_t>(i * n + j)] += coupling.a(k, i) * viscous * coupling.a(k, j);
  }
  return derivative;
}

/// dtau/dq and dtau/dqd (friction included) on one Newton-Euler form.
Formulation torque_derivatives_on(Derivation& d, NewtonEulerForm form, const std::string& name) {
  StraightLineProgram program = d.inverse_dynamics_derivatives(form);
  std::vector<ex> outputs = program.outputs();
  const std::vector<ex> friction = viscous_friction_derivative(d);
  for (size_t k = 0; k < friction.size(); ++k) outputs[friction.size() + k] += friction[k];
  program.set_outputs(std::move(outputs));
  return {"forward-mode derivatives of the " + name, std::move(program)};
}

Formulations inverse_dynamics_derivatives(EmitContext& c) {
  Derivation& d = c.derivation;
  return {{torque_derivatives_on(d, NewtonEulerForm::kLinkFrame, "link-frame Newton-Euler"),
           torque_derivatives_on(d, NewtonEulerForm::kSpatial, "spatial Newton-Euler")},
          true,
          ""};
}

/// qdd = FD(q, qd, tau) on `velocity`, then the torque derivatives of `form` at that qdd, then
/// dqdd/dx = -B^-1 dtau/dx for x = q, qd and dqdd/dtau = B^-1 (the derivative of B qdd + h = tau).
Formulation forward_dynamics_derivatives_on(Derivation& d, VelocityTerms velocity,
                                            NewtonEulerForm form, const std::string& name) {
  const int n = d.dof();
  const size_t nn = static_cast<size_t>(n) * static_cast<size_t>(n);
  ForwardDynamicsProgram fd = forward_dynamics_program(d, velocity);
  StraightLineProgram& program = fd.program;
  const symbolic::MassMatrixFactor& factor = fd.factor;
  const std::vector<ex>& qdd = fd.qdd;
  // Every factor of the products below named: a product of two unnamed sums would be printed
  // with its signs distributed as GiNaC's hash order (which varies from run to run) leaves them.
  std::vector<ex> inverse = symbolic::inverse_from_factor(program, factor);
  for (ex& entry : inverse) entry = program.define(entry);
  GiNaC::exmap at_qdd;
  for (int i = 0; i < n; ++i) at_qdd[d.symbols().joint(i).qdd] = qdd[static_cast<size_t>(i)];
  std::vector<ex> dtau =
      symbolic::append_program(program, torque_derivatives_on(d, form, "").program, at_qdd);
  for (ex& entry : dtau) entry = program.define(entry);
  std::vector<ex> outputs(3 * nn, ex(0));
  for (size_t block = 0; block < 2; ++block)
    for (size_t i = 0; i < static_cast<size_t>(n); ++i)
      for (size_t j = 0; j < static_cast<size_t>(n); ++j) {
        ex sum = 0;
        for (size_t k = 0; k < static_cast<size_t>(n); ++k)
          sum -= inverse[i * n + k] * dtau[block * nn + k * n + j];
        outputs[block * nn + i * n + j] = sum;
      }
  std::copy(inverse.begin(), inverse.end(), outputs.begin() + static_cast<std::ptrdiff_t>(2 * nn));
  program.set_outputs(std::move(outputs));
  return {name, std::move(program)};
}

Formulations forward_dynamics_derivatives(EmitContext& c) {
  // One formulation: the spatial Newton-Euler's derivatives cost a third more than the
  // link-frame ones on every sample arm (inverse_dynamics_derivatives' candidates), and the
  // products with B^-1 make each candidate the slowest function to emit.
  return single(forward_dynamics_derivatives_on(
                    c.derivation, VelocityTerms::kLinkFrame, NewtonEulerForm::kLinkFrame,
                    "forward dynamics (CRBA, link-frame Newton-Euler, L^T D L), B^-1 and the "
                    "forward-mode derivatives of the link-frame Newton-Euler at its qdd")
                    .program);
}

/// The tool's pose and Jacobian, then B or B^-1, then h, in one program on `velocity`'s B and h:
/// the link rotations and positions the four share are computed once (append_program).
Formulation controller_terms_on(Derivation& d, VelocityTerms velocity, bool inverse,
                                const std::string& name) {
  const int n = d.dof();
  StraightLineProgram program = d.mass_matrix_and_velocity_terms(velocity);
  const MassAndVelocityTerms terms = split_outputs(program, n);
  const std::vector<ex>& h = terms.h;
  std::vector<ex> matrix = terms.b;
  if (inverse) matrix = symbolic::inverse_from_factor(program, factored(program, n));
  // Symmetric: each entry computed once, the other triangle a copy.
  for (size_t i = 0; i < static_cast<size_t>(n); ++i)
    for (size_t j = i; j < static_cast<size_t>(n); ++j)
      matrix[j * n + i] = matrix[i * n + j] = program.define(matrix[i * n + j]);
  std::vector<ex> outputs = symbolic::append_program(program, d.forward_kinematics());
  const std::vector<ex> jacobian = symbolic::append_program(program, d.jacobian());
  outputs.insert(outputs.end(), jacobian.begin(), jacobian.end());
  outputs.insert(outputs.end(), matrix.begin(), matrix.end());
  outputs.insert(outputs.end(), h.begin(), h.end());
  program.set_outputs(std::move(outputs));
  return {name, std::move(program)};
}

template <bool Inverse>
Formulations controller_terms(EmitContext& c) {
  Derivation& d = c.derivation;
  const std::string crba = "kinematics, composite-rigid-body recursion and ";
  const std::string tail = Inverse ? ", B = L^T D L and its inverse" : "";
  return {{controller_terms_on(d, VelocityTerms::kLinkFrame, Inverse,
                               crba + "link-frame Newton-Euler with qdd = 0" + tail),
           controller_terms_on(d, VelocityTerms::kSpatial, Inverse,
                               crba + "spatial Newton-Euler with qdd = 0" + tail),
           controller_terms_on(d, VelocityTerms::kLinkFrameAndCompositeFirstMoments, Inverse,
                               crba +
                                   "link-frame Newton-Euler with qdd = 0, no gravity, + "
                                   "composite first moments" +
                                   tail)},
          true,
          ""};
}

}  // namespace

void add_controller_functions(std::vector<FunctionSpec>& t) {
  const JointInputs inputs;
  const Argument &q = inputs.q, &qd = inputs.qd;
  FunctionSpec fd = function(
      "forward_dynamics",
      "/// qdd = B(q)^-1 (tau - h(q, qd)) (n): the joint accelerations the torques tau (n) "
      "produce,\n"
      "/// friction and rotors included (h as nonlinear_effects); exact, B factored as L^T D L.\n",
      {{q, qd, in("tau", kJointVector), out("qdd", kJointVector)}}, {"q", "tau"}, forward_dynamics);
  fd.reads_friction = true;
  t.push_back(fd);
  t.push_back(function("inverse_mass_matrix",
                       "/// B(q)^-1 (n x n row-major, symmetric), motor rotors included.\n",
                       {{q, out("Binv", kJointMatrix, true)}}, {"q"}, inverse_mass_matrix));
  t.push_back(function(
      "mass_matrix_factor",
      "/// B(q) = L^T D L (Featherstone's LTDL): L (n x n row-major, unit lower triangular; L_ij\n"
      "/// is zero unless joint j moves joint i's link) and D (n). For several right-hand sides:\n"
      "/// mass_matrix_solve(L, D, b, x) gives x = B^-1 b in 2 n^2 operations.\n",
      {{q, out("L", kJointMatrix), out("D", kJointVector)}}, {"q"}, mass_matrix_factor));
  FunctionSpec solve =
      custom(function("mass_matrix_solve",
                      "/// x = B^-1 b (n) from mass_matrix_factor's L and D; x may be b.\n",
                      {{in("L", kJointMatrix), in("D", kJointVector), in("b", kJointVector),
                        out("x", kJointVector)}},
                      {}, {}),
             mass_matrix_solve_body);
  solve.parameters = ParameterUse::kNone;
  t.push_back(solve);
  const Argument& qdd = inputs.qdd;
  t.push_back(function(
      "inverse_dynamics_derivatives",
      "/// The partial derivatives of inverse_dynamics (n x n row-major each, [i n + j] =\n"
      "/// dtau_i/dx_j): dtau_dq and dtau_dqd, viscous friction included (the Coulomb torque's\n"
      "/// derivative is zero away from qd = 0); dtau/dqdd is B (mass_matrix).\n",
      {{q, qd, qdd, out("dtau_dq", kJointMatrix), out("dtau_dqd", kJointMatrix)}},
      {"q", "qd", "qdd"}, inverse_dynamics_derivatives));
  FunctionSpec fd_derivatives = function(
      "forward_dynamics_derivatives",
      "/// The partial derivatives of forward_dynamics (n x n row-major each, [i n + j] =\n"
      "/// dqdd_i/dx_j): dqdd_dq, dqdd_dqd = -B^-1 dtau/dx at qdd = forward_dynamics(q, qd, tau),\n"
      "/// and dqdd_dtau = B^-1; viscous friction included, Coulomb's derivative zero.\n",
      {{q, qd, in("tau", kJointVector), out("dqdd_dq", kJointMatrix), out("dqdd_dqd", kJointMatrix),
        out("dqdd_dtau", kJointMatrix)}},
      {"q", "qd", "tau"}, forward_dynamics_derivatives);
  fd_derivatives.reads_friction = true;
  t.push_back(fd_derivatives);
  const Argument pose = out("pose", {Extent::kFour, Extent::kFour}),
                 jacobian = out("J", {Extent::kSix, Extent::kDof});
  FunctionSpec terms = function(
      "controller_terms",
      "/// What a controller reads at one state, in one body that computes what they share once:\n"
      "/// the tool's pose (forward_kinematics), its Jacobian J (jacobian), B (mass_matrix) and\n"
      "/// h = C qd + F_v qd + f_s(qd) + g (nonlinear_effects).\n",
      {{q, qd, pose, jacobian, out("B", kJointMatrix), out("h", kJointVector)}}, {"q", "qd"},
      controller_terms<false>);
  terms.adds_friction = true;
  t.push_back(terms);
  FunctionSpec operational = function(
      "operational_space_terms",
      "/// controller_terms with B^-1 in place of B (the operational-space inertia is\n"
      "/// (J B^-1 J^T)^-1, Siciliano et al., Sec. 7.8): pose, J, Binv and h in one body.\n",
      {{q, qd, pose, jacobian, out("Binv", kJointMatrix), out("h", kJointVector)}}, {"q", "qd"},
      controller_terms<true>);
  operational.adds_friction = true;
  t.push_back(operational);
  t.push_back(kinematic(function(
      "jacobian_dot",
      "/// Jdot (6 x n row-major) = sum_k dJ/dq_k qd_k, the time derivative of jacobian (rows\n"
      "/// 0-2 linear, 3-5 angular, base frame). Linear in qd: with any vector v in qd's place it\n"
      "/// is dJ/dq times v, the derivative of J along v (Jdot qd is jacobian_dot_qd).\n",
      {{q, qd, out("Jdot", {Extent::kSix, Extent::kDof})}}, {"q", "qd"},
      derived<&Derivation::jacobian_dot>)));
}

}  // namespace dyngen::emit::entries
