#include "emit/function_table.hpp"

#include <fmt/format.h>

#include <cmath>

#include "emit/function_spec_builders.hpp"
#include "emit/smooth_friction.hpp"
#include "model/exact_number.hpp"
#include "symbolic/common_products.hpp"

namespace dyngen::emit {

using GiNaC::ex;
using symbolic::Derivation;
using symbolic::JointMotion;
using symbolic::NewtonEulerForm;
using symbolic::StraightLineProgram;

namespace {

using namespace entries;  // NOLINT(build/namespaces): the table's own vocabulary

/// The size budget of an expanded closed-form candidate, in terms per operation of the recursive
/// formulation it competes with (JointSpaceDynamics::derive_inertia); the Panda's expanded B
/// holds 9 200 terms against 454 recursive operations (20 per operation).
constexpr long kExpandedTermsPerRecursiveOp = 25;

/// Past this many joints the expanded closed form of B is not derived: it cannot compete (YuMi's
/// two arms, 18 joints: 28 966 operations against the recursion's 1 478, and 4 s of the
/// generation). The 7-joint arms' (within the budget) stay candidates.
constexpr int kExpandedInertiaMaxJoints = 12;

/// The fully expanded closed forms of C (and of tau through it) grow like n^5: they are only
/// considered where they can compete with the recursive formulations.
/// Counted on the tree of all joints: a coupled robot's closed forms are derived on it and then
/// reduced, so their cost is the tree's (a 6-joint tree with 3 coordinates is a 6-joint
/// derivation).
bool expanded_coriolis(const Derivation& d) { return d.robot().dof() <= 4; }

std::vector<ex> joint_rates(const Derivation& d) {
  std::vector<ex> qd;
  for (int i = 0; i < d.dof(); ++i) qd.push_back(d.symbols().joint(i).qd);
  return qd;
}

/// h = (g +) C qd from the closed forms.
std::vector<ex> expanded_velocity_terms(Derivation& d, bool with_gravity) {
  const symbolic::JointSpaceDynamics& dynamics = d.closed_forms();
  const std::vector<ex> qd = joint_rates(d);
  std::vector<ex> h;
  for (int i = 0; i < d.dof(); ++i) {
    ex t = with_gravity ? dynamics.gravity(i) : ex(0);
    for (int j = 0; j < d.dof(); ++j) t += dynamics.coriolis(i, j) * qd[static_cast<size_t>(j)];
    h.push_back(t.expand());
  }
  return h;
}

Formulations mass_matrix(EmitContext& c) {
  Derivation& d = c.derivation;
  const int n = d.dof();
  Formulations f{{{"composite-rigid-body recursion", d.composite_rigid_body()}}, true, ""};
  // The size budget of the expanded candidate: every term of an expanded entry costs at least
  // an addition, so one with many times the recursive form's operations in terms cannot win,
  // and deriving it would take minutes past 10 joints (the 7-joint arms' are within it). The
  // small arms' expanded C and tau need the closed-form B whatever it costs (it is small).
  // Shared here once: cost() and choose() then find it shared.
  StraightLineProgram& crba = f.candidates.front().program;
  crba = symbolic::share_common_products(crba);
  const long recursive_cost = c.writer.cost(crba, n).total();
  const std::size_t budget =
      static_cast<std::size_t>(kExpandedTermsPerRecursiveOp * recursive_cost);
  if (d.robot().dof() > kExpandedInertiaMaxJoints) {
    f.note = fmt::format(" (expanded closed form not derived past {} joints)",
                         kExpandedInertiaMaxJoints);
    return f;
  }
  const symbolic::JointSpaceDynamics& dynamics = d.closed_forms();
  if (expanded_coriolis(d) ? d.closed_form_inertia() : d.closed_form_inertia(budget)) {
    std::vector<ex> b;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) b.push_back(dynamics.inertia(i, j));
    f.candidates.push_back({"expanded closed form", closed_form(std::move(b))});
  } else {
    f.note = fmt::format(" (expanded closed form abandoned past {} terms)", budget);
  }
  return f;
}

Formulations coriolis_matrix(EmitContext& c) {
  Derivation& d = c.derivation;
  const std::vector<ex>& gamma = d.christoffel_symbols().outputs();
  Formulations f{
      {{"1/2 (Bdot + M - M^T), M = d(B qd)/dq, on the CRBA program", d.christoffel_coriolis()}},
      true,
      ""};
  StraightLineProgram contracted = d.christoffel_symbols();
  std::vector<ex> entries;
  const size_t n = static_cast<size_t>(d.dof());
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) {
      ex cij = 0;
      for (size_t k = 0; k < n; ++k)
        cij += gamma[(i * n + j) * n + k] * d.symbols().joint(static_cast<int>(k)).qd;
      entries.push_back(cij.expand());
    }
  contracted.set_outputs(entries);
  f.candidates.push_back(
      {"sum_k c_ijk qd_k, c_ijk from dB/dq of the CRBA program", std::move(contracted)});
  if (expanded_coriolis(d))
    f.candidates.push_back({"expanded Christoffel symbols", d.closed_forms().coriolis_program()});
  return f;
}

Formulations gravity(EmitContext& c) {
  Derivation& d = c.derivation;
  // Derived in this order (the candidates are listed cheapest-first as measured on the arms).
  const StraightLineProgram& link_frame =
      d.newton_euler(NewtonEulerForm::kLinkFrame, JointMotion::kAtRest, true);
  const StraightLineProgram& spatial =
      d.newton_euler(NewtonEulerForm::kSpatial, JointMotion::kAtRest, true);
  const StraightLineProgram& composite = d.composite_gravity();
  std::vector<ex> g;
  for (int i = 0; i < d.dof(); ++i) g.push_back(d.closed_forms().gravity(i));
  return {{{"composite first moments", composite},
           {"link-frame Newton-Euler with qd = qdd = 0", link_frame},
           {"Newton-Euler with qd = qdd = 0", spatial},
           {"expanded closed form", closed_form(std::move(g))}},
          true,
          ""};
}

/// qd of tree joint j in the model's coordinates: qd[i], or a coupled joint's combination.
std::string joint_velocity_text(const symbolic::CoupledCoordinates& coupling, int j) {
  std::vector<model::SignedTerm> terms;
  for (int i = 0; i < coupling.reduced().dof(); ++i) {
    const ex& a = coupling.a(j, i);
    if (!a.is_zero())
      terms.push_back(CppPrinter::scaled(model::to_double(a), fmt::format("qd[{}]", i)));
  }
  if (terms.empty()) return "T(0)";
  const std::string sum = model::signed_sum(terms);
  return terms.size() == 1 && !terms[0].negative ? sum : "(" + sum + ")";
}

/// How many of the model's coordinates move tree joint j (1 for an independent joint).
int coordinates_moving(const symbolic::CoupledCoordinates& coupling, int j) {
  int count = 0;
  for (int i = 0; i < coupling.reduced().dof(); ++i)
    if (!coupling.a(j, i).is_zero()) ++count;
  return count;
}

/// Tree joint j's friction torque at velocity `v` (empty when it has none).
std::string joint_friction_text(EmitContext& c, int j, const std::string& v, OpCount& ops) {
  const symbolic::JointFriction& f = c.derivation.parameters().friction(j);
  // A joint following several coordinates has no Coulomb term: the sign of a combination of
  // velocities is not a function of the coordinates' own indicators, so the regressor gives its
  // Coulomb parameters zero columns (symbolic/coupled_coordinates.cpp) and so does this.
  const bool coulomb = coordinates_moving(c.derivation.coupling(), j) <= 1;
  std::string term;
  if (!f.viscous.is_zero()) {
    term = fmt::format("{}*{}", c.writer.print(f.viscous), v);
    ++ops.multiplications;
  }
  if (f.smooth && !f.coulomb_positive.is_zero()) {  // amplitude sigma(v)
    if (!term.empty()) {
      term += " + ";
      ++ops.additions;
    }
    term += fmt::format("{}*{}", c.writer.print(f.coulomb_positive),
                        smooth_coulomb_shape(*f.smooth, v));
    ++ops.multiplications;
    ++ops.trig;  // the exp or tanh
  } else if (coulomb && (!f.coulomb_positive.is_zero() || !f.coulomb_negative.is_zero())) {
    if (!term.empty()) {
      term += " + ";
      ++ops.additions;
    }
    term += fmt::format("({0} > T(0) ? {1} : ({0} < T(0) ? {2} : T(0)))", v,
                        c.writer.print(f.coulomb_positive), c.writer.print(f.coulomb_negative));
  }
  if (!f.offset.is_zero()) {  // the constant friction torque F_o
    const bool negative =
        GiNaC::is_a<GiNaC::numeric>(f.offset) && GiNaC::ex_to<GiNaC::numeric>(f.offset) < 0;
    if (!term.empty()) {
      term += negative ? " - " : " + ";
      ++ops.additions;
    } else if (negative) {
      term = "-";
    }
    term += c.writer.print(negative ? ex(-f.offset) : f.offset);
  }
  return term;
}

std::string friction_body(EmitContext& c, OpCount& ops) {
  const symbolic::DynamicParameters& parameters = c.derivation.parameters();
  const symbolic::CoupledCoordinates& coupling = c.derivation.coupling();
  std::vector<std::string> tree_terms;
  for (int j = 0; j < coupling.tree().dof(); ++j)
    tree_terms.push_back(joint_friction_text(c, j, joint_velocity_text(coupling, j), ops));
  // tau_f = A^T tau_f,tree(A qd): each tree joint's friction torque on the coordinates moving it.
  std::string body;
  bool any = false;
  for (int i = 0; i < c.derivation.dof(); ++i) {
    std::string term;
    std::vector<model::SignedTerm> terms;
    for (int j = 0; j < coupling.tree().dof(); ++j) {
      const ex& a = coupling.a(j, i);
      if (a.is_zero() || tree_terms[static_cast<size_t>(j)].empty()) continue;
      const std::string& t = tree_terms[static_cast<size_t>(j)];
      if (coupling.trivial()) {
        term = t;
        continue;
      }
      const double k = model::to_double(a);
      terms.push_back(CppPrinter::scaled(k, "(" + t + ")"));
      if (terms.size() > 1) ++ops.additions;
      if (std::fabs(k) != 1.0) ++ops.multiplications;
    }
    if (!terms.empty()) term = model::signed_sum(terms);
    if (term.empty())
      term = "T(0)";
    else
      any = true;
    body += fmt::format("  tau_f[{}] = {};\n", i, term);
  }
  // Offsets alone read no rate.
  std::string unused = body.find("qd[") != std::string::npos ? "" : "  (void)qd;\n";
  // exp and tanh found unqualified (autodiff types), as sin and cos elsewhere.
  for (int j = 0; j < coupling.tree().dof(); ++j)
    if (const auto& smooth = parameters.friction(j).smooth;
        smooth && unused.find(smooth_coulomb_usings(*smooth)) == std::string::npos)
      unused = smooth_coulomb_usings(*smooth) + unused;
  if (parameters.is_symbolic() && !any) unused += "  (void)params;\n";
  return unused + FunctionWriter::ops_comment(ops) + body;
}

Formulations inverse_dynamics(EmitContext& c) {
  Derivation& d = c.derivation;
  Formulations f{{{"recursive Newton-Euler, link-frame form (Siciliano et al., eqs. 7.107-7.114)",
                   d.newton_euler(NewtonEulerForm::kLinkFrame, JointMotion::kGeneral, true)},
                  {"recursive Newton-Euler, spatial form",
                   d.newton_euler(NewtonEulerForm::kSpatial, JointMotion::kGeneral, true)},
                  {"link-frame Newton-Euler without gravity + composite first moments",
                   d.newton_euler_with_composite_gravity(JointMotion::kGeneral)}},
                 true,
                 ""};
  if (expanded_coriolis(d)) {
    const symbolic::JointSpaceDynamics& dynamics = d.closed_forms();
    std::vector<ex> tau;
    for (int i = 0; i < d.dof(); ++i) {
      ex t = dynamics.gravity(i);
      for (int j = 0; j < d.dof(); ++j)
        t += dynamics.inertia(i, j) * d.symbols().joint(j).qdd +
             dynamics.coriolis(i, j) * d.symbols().joint(j).qd;
      tau.push_back(t.expand());
    }
    f.candidates.push_back({"expanded closed form", closed_form(std::move(tau))});
  }
  return f;
}

Formulations coriolis_vector(EmitContext& c) {
  Derivation& d = c.derivation;
  Formulations f{{{"link-frame Newton-Euler with qdd = 0",
                   d.newton_euler(NewtonEulerForm::kLinkFrame, JointMotion::kVelocity, false)},
                  {"spatial Newton-Euler with qdd = 0",
                   d.newton_euler(NewtonEulerForm::kSpatial, JointMotion::kVelocity, false)}},
                 true,
                 ""};
  if (expanded_coriolis(d))
    f.candidates.push_back({"expanded C qd", closed_form(expanded_velocity_terms(d, false))});
  return f;
}

Formulations nonlinear_effects(EmitContext& c) {
  Derivation& d = c.derivation;
  Formulations f{{{"link-frame Newton-Euler with qdd = 0",
                   d.newton_euler(NewtonEulerForm::kLinkFrame, JointMotion::kVelocity, true)},
                  {"spatial Newton-Euler with qdd = 0",
                   d.newton_euler(NewtonEulerForm::kSpatial, JointMotion::kVelocity, true)},
                  {"link-frame Newton-Euler with qdd = 0, no gravity, + composite first moments",
                   d.newton_euler_with_composite_gravity(JointMotion::kVelocity)}},
                 true,
                 ""};
  if (expanded_coriolis(d))
    f.candidates.push_back({"expanded C qd", closed_form(expanded_velocity_terms(d, true))});
  return f;
}

Formulations mass_matrix_and_nonlinear_effects(EmitContext& c) {
  using symbolic::VelocityTerms;
  Derivation& d = c.derivation;
  const std::string crba = "composite-rigid-body recursion and ";
  Formulations f{
      {{crba + "link-frame Newton-Euler with qdd = 0",
        d.mass_matrix_and_velocity_terms(VelocityTerms::kLinkFrame)},
       {crba + "spatial Newton-Euler with qdd = 0",
        d.mass_matrix_and_velocity_terms(VelocityTerms::kSpatial)},
       {crba + "link-frame Newton-Euler with qdd = 0, no gravity, + composite first moments",
        d.mass_matrix_and_velocity_terms(VelocityTerms::kLinkFrameAndCompositeFirstMoments)}},
      true,
      ""};
  if (expanded_coriolis(d)) {
    // Small arms: both closed forms, as for mass_matrix and nonlinear_effects alone.
    std::vector<ex> outputs;
    for (int i = 0; i < d.dof(); ++i)
      for (int j = 0; j < d.dof(); ++j) outputs.push_back(d.closed_forms().inertia(i, j));
    const std::vector<ex> h = expanded_velocity_terms(d, true);
    outputs.insert(outputs.end(), h.begin(), h.end());
    f.candidates.push_back({"expanded B and expanded C qd", closed_form(std::move(outputs))});
  }
  return f;
}

/// Whether `e` holds a symbol (a marked length), not only numbers and constants such as sqrt(2).
bool depends_on_symbols(const ex& e) {
  for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (GiNaC::is_a<GiNaC::symbol>(*it)) return true;
  return false;
}

std::string base_parameters_body(EmitContext& c, OpCount& ops) {
  const symbolic::BaseParameters& base = c.derivation.base_parameters();
  std::string combine;
  if (c.derivation.parameters().has_lengths())
    combine = base.formulas_in_lengths
                  ? "  // The coefficients are exact formulas in the marked lengths.\n"
                  : "  // The coefficients are at the robot file's lengths (the formulas in the "
                    "marked lengths\n  // outgrew the elimination's budget): pass those lengths "
                    "in params.\n";
  for (size_t b = 0; b < base.combination.size(); ++b) {
    std::string sum;
    for (const auto& [index, coefficient] : base.combination[b]) {
      const std::string term = fmt::format("params[{}]", index);
      if (sum.empty()) {
        sum = term;
        continue;
      }
      if (depends_on_symbols(coefficient)) {  // a formula in the marked lengths (params[...])
        sum += fmt::format(" + ({})*{}", c.writer.print(coefficient), term);
        ops += CppPrinter::count(coefficient);
        ++ops.additions;
        ++ops.multiplications;
        continue;
      }
      const double k = model::to_double(coefficient);
      const bool unit = std::fabs(k) == 1.0;
      sum += fmt::format(" {} {}{}", k < 0 ? "-" : "+",
                         unit ? "" : CppPrinter::literal(std::fabs(k)) + "*", term);
      ++ops.additions;
      if (!unit) ++ops.multiplications;
    }
    combine += fmt::format("  base[{}] = {};  // {}\n", b, sum, base.names[b]);
  }
  return FunctionWriter::ops_comment(ops) + combine;
}

Formulations potential_energy(EmitContext& c) {
  return single(closed_form({c.derivation.closed_forms().potential_energy()}));
}

/// The kinematic functions of the tool (Sec. 3.1.3, 3.1.4).
void add_kinematics(std::vector<FunctionSpec>& t) {
  const JointInputs inputs;
  const Argument &q = inputs.q, &qd = inputs.qd;
  t.push_back(kinematic(function(
      "forward_kinematics", "/// Tool frame in the base frame: pose (4x4 row-major) from q (n).\n",
      {{q, out("pose", {Extent::kFour, Extent::kFour})}}, {"q"},
      derived<&Derivation::forward_kinematics>)));
  t.push_back(kinematic(function(
      "jacobian",
      "/// Geometric Jacobian of the tool frame, J (6 x n row-major): rows 0-2 linear, 3-5\n"
      "/// angular velocity, base-frame components.\n",
      {{q, out("J", {Extent::kSix, Extent::kDof})}}, {"q"}, derived<&Derivation::jacobian>)));
  t.push_back(kinematic(function(
      "jacobian_dot_qd",
      "/// Jdot(q, qd) qd (6): the velocity-product term of the tool frame's acceleration,\n"
      "/// xdd = J qdd + Jdot qd (rows 0-2 linear, 3-5 angular, base frame).\n",
      {{q, qd, out("out", {Extent::kSix})}}, {"q", "qd"}, derived<&Derivation::jacobian_dot_qd>)));
}

/// B, C, g, friction, the inverse dynamics and the controller-loop terms (Sec. 7.1, 7.5).
void add_joint_space_dynamics(std::vector<FunctionSpec>& t) {
  const JointInputs inputs;
  const Argument &q = inputs.q, &qd = inputs.qd, &qdd = inputs.qdd;
  t.push_back(function("mass_matrix",
                       "/// Inertia matrix B(q) (n x n row-major), motor rotors included.\n",
                       {{q, out("B", kJointMatrix, true)}}, {"q"}, mass_matrix));
  t.push_back(function(
      "coriolis_matrix",
      "/// C(q, qd) (n x n row-major): c_ij = sum_k c_ijk qd_k with the Christoffel symbols\n"
      "/// c_ijk = 1/2 (db_ij/dq_k + db_ik/dq_j - db_jk/dq_i), so that Bdot - 2C is skew.\n",
      {{q, qd, out("C", kJointMatrix)}}, {"q", "qd"}, coriolis_matrix));
  FunctionSpec christoffel = function(
      "christoffel_symbols",
      "/// Christoffel symbols of the first kind, Gamma (n^3): Gamma[(i*n + j)*n + k] = c_ijk =\n"
      "/// 1/2 (db_ij/dq_k + db_ik/dq_j - db_jk/dq_i); c_ikj = c_ijk; C_ij = sum_k c_ijk qd_k.\n",
      {{q, out("Gamma", {Extent::kDofCubed})}}, {"q"}, derived<&Derivation::christoffel_symbols>);
  christoffel.on_request_only = true;
  t.push_back(christoffel);
  t.push_back(function("gravity", "/// Gravity torques g(q) = dU/dq (n).\n",
                       {{q, out("g", kJointVector)}}, {"q"}, gravity));
  t.push_back(custom(
      function(kFrictionFunction,
               "/// Joint friction tau_f(qd) = F_v qd + Coulomb term (n); zero Coulomb torque at "
               "qd = 0.\n",
               {{qd, out("tau_f", kJointVector)}}, {}, {}),
      friction_body));
  // friction() reads qd for the three that add it: their programs need not.
  t.push_back(with_friction(function(
      "inverse_dynamics", "/// tau = B(q) qdd + C(q, qd) qd + F_v qd + f_s(qd) + g(q) (n).\n",
      {{q, qd, qdd, out("tau", kJointVector)}}, {"q", "qdd"}, inverse_dynamics)));
  t.push_back(
      function("coriolis_vector",
               "/// C(q, qd) qd (n): the Coriolis and centrifugal torques, without forming C.\n",
               {{q, qd, out("c", kJointVector)}}, {"q", "qd"}, coriolis_vector));
  t.push_back(with_friction(function(
      "nonlinear_effects",
      "/// h(q, qd) = C(q, qd) qd + F_v qd + f_s(qd) + g(q) (n): inverse_dynamics at qdd = 0, "
      "so\n/// that tau = B(q) qdd + h(q, qd).\n",
      {{q, qd, out("h", kJointVector)}}, {"q", "qd"}, nonlinear_effects)));
  t.push_back(with_friction(function(
      "mass_matrix_and_nonlinear_effects",
      "/// mass_matrix and nonlinear_effects together, sharing their intermediates: B (n x n\n"
      "/// row-major) and h = C qd + F_v qd + f_s(qd) + g (n), so that tau = B qdd + h.\n",
      {{q, qd, out("B", kJointMatrix, true), out("h", kJointVector)}}, {"q", "qd"},
      mass_matrix_and_nonlinear_effects)));
}

/// The regressors and the base parameters (Sec. 7.2.2, 7.4).
void add_identification(std::vector<FunctionSpec>& t) {
  const JointInputs inputs;
  const Argument &q = inputs.q, &qd = inputs.qd, &qdd = inputs.qdd;
  // The regressors read the dynamic parameters only through symbolic lengths (their columns
  // are the parameters), but need the robot's mass properties to be a complete model.
  FunctionSpec regressor = kinematic(function(
      "regressor",
      "/// Y(q, qd, qdd) (n x kNumStandardParams row-major): tau = Y pi exactly, pi the "
      "standard\n/// parameters (kParamNames; Y * kParams = inverse_dynamics), friction columns "
      "included.\n",
      {{q, qd, qdd, out("Y", {Extent::kDof, Extent::kStandardParams})}}, {"q", "qd", "qdd"},
      derived<&Derivation::regressor>));
  regressor.needs_mass_properties = true;
  t.push_back(regressor);
  FunctionSpec base_regressor = kinematic(function(
      "base_regressor",
      "/// Yb(q, qd, qdd) (n x kNumBaseParams row-major): the regressor's independent columns,\n"
      "/// tau = Yb base with base = base_parameters(params).\n",
      {{q, qd, qdd, out("Yb", {Extent::kDof, Extent::kBaseParams})}}, {"q", "qd", "qdd"},
      derived<&Derivation::base_regressor>));
  base_regressor.needs_mass_properties = true;
  t.push_back(base_regressor);
  // The standard vector is the input in every mode: not an overload pair.
  FunctionSpec base_parameters = custom(
      function("base_parameters",
               "/// The base parameters (kNumBaseParams, kBaseParamNames) from the parameter "
               "vector\n/// (kNumParams entries, kParamNames: the standard vector, then any "
               "marked lengths):\n/// each base parameter is a standard one plus the exact "
               "multiples of those it cannot\n/// be told apart from (with marked lengths, "
               "formulas in them where the report says so).\n",
               {{in("params", {Extent::kParams}), out("base", {Extent::kBaseParams})}}, {}, {}),
      base_parameters_body);
  base_parameters.parameters = ParameterUse::kArgument;
  t.push_back(base_parameters);
}

/// The kinetic and potential energies.
void add_energies(std::vector<FunctionSpec>& t) {
  const JointInputs inputs;
  const Argument &q = inputs.q, &qd = inputs.qd;
  t.push_back(function("kinetic_energy", "/// T(q, qd) = 1/2 qd^T B(q) qd, links and rotors (J).\n",
                       {{q, qd}, "energy"}, {"q"}, derived<&Derivation::kinetic_energy>));
  t.push_back(function("potential_energy",
                       "/// U(q) = -sum m g0^T p_C over links and rotors (J), zero with every "
                       "mass at the base origin.\n",
                       {{q}, "energy"}, {"q"}, potential_energy));
}

/// The named frames' functions.
void add_frame_functions(std::vector<FunctionSpec>& t) {
  const JointInputs inputs;
  const Argument &q = inputs.q, &qd = inputs.qd, &qdd = inputs.qdd;
  // The named frames' functions come last: the temporaries they create would otherwise shift
  // the numbering (and GiNaC's term order) of every function after them.
  const Shape stacked_jacobians{Extent::kFrameTwistRows, Extent::kDof};
  FunctionSpec poses = kinematic(
      function("frame_poses",
               "/// The chosen frames' poses in the world (kNumFrames 4x4 row-major blocks, in the "
               "order of\n"
               "/// kFrameNames; frames::<name> is a frame's index): poses[16 f + 4 r + c].\n",
               {{q, out("poses", {Extent::kFramePoseRows, Extent::kFour})}}, {"q"},
               derived<&Derivation::frame_poses>));
  FunctionSpec jacobians = kinematic(function("frame_jacobians",
                                              "/// The chosen frames' geometric Jacobians, "
                                              "world-aligned (Pinocchio's LOCAL_WORLD_ALIGNED):\n"
                                              "/// block f (rows 6 f .. 6 f + 5 of 6 kNumFrames x "
                                              "n, row-major) maps qd to the velocity of\n"
                                              "/// the frame's origin (rows 0-2) and its angular "
                                              "velocity (rows 3-5), world axes; columns of\n"
                                              "/// joints that do not move the frame are zero.\n",
                                              {{q, out("J", stacked_jacobians)}}, {"q"},
                                              derived<&Derivation::frame_jacobians>));
  FunctionSpec local = kinematic(function(
      "frame_jacobians_local",
      "/// The same Jacobians in each frame's own axes (Pinocchio's LOCAL): block f is\n"
      "/// diag(R_f^T, R_f^T) times frame_jacobians' block f, R_f the frame's world orientation.\n",
      {{q, out("J", stacked_jacobians)}}, {"q"}, derived<&Derivation::frame_jacobians_local>));
  FunctionSpec dot = kinematic(function(
      "frame_jacobians_dot_qd",
      "/// Jdot(q, qd) qd per chosen frame (6 kNumFrames, world-aligned): the acceleration of the\n"
      "/// frame's origin (rows 0-2) and its angular acceleration (rows 3-5) at qdd = 0.\n",
      {{q, qd, out("out", {Extent::kFrameTwistRows})}}, {"q", "qd"},
      derived<&Derivation::frame_jacobians_dot_qd>));
  FunctionSpec wrenches = with_friction(function(
      "inverse_dynamics_with_wrenches",
      "/// tau = inverse_dynamics(q, qd, qdd) + sum_f J_f^T h_f (n): h_f = wrenches[6 f .. 6 f + "
      "5]\n"
      "/// is the wrench the robot exerts ON the environment at frame f (Siciliano et al.'s h_e:\n"
      "/// force, N, then moment about the frame's origin, N m, world axes; J_f from\n"
      "/// frame_jacobians). A wrench the environment applies to the robot (Pinocchio's fext,\n"
      "/// MuJoCo's xfrc_applied about the frame origin) is -h_f.\n",
      {{q, qd, qdd, in("wrenches", {Extent::kFrameTwistRows}), out("tau", kJointVector)}},
      {"q", "qdd", "wrenches"}, derived<&Derivation::inverse_dynamics_with_wrenches>));
  for (FunctionSpec* f : {&poses, &jacobians, &local, &dot, &wrenches}) {
    f->needs_frames = true;
    t.push_back(*f);
  }
}

/// The loop closures' functions.
void add_loop_functions(std::vector<FunctionSpec>& t) {
  const JointInputs inputs;
  const Argument &q = inputs.q, &qd = inputs.qd;
  // The loop closures' functions, last for the same reason.
  FunctionSpec residual = kinematic(
      function("loop_residual",
               "/// The loop closures' residual phi(q) (kNumLoopRows, kLoopNames in order): zero "
               "when every loop\n/// is closed. A point loop: p_a - p_b (world; planar: the two "
               "in-plane components);\n/// a frame loop: p_a - p_b, then 1/2 vee(R_a R_b^T - R_b "
               "R_a^T).\n",
               {{q, out("phi", {Extent::kLoopRows})}}, {"q"}, derived<&Derivation::loop_residual>));
  FunctionSpec constraint_jacobian = kinematic(
      function("loop_jacobian",
               "/// J_c(q) (kNumLoopRows x n row-major): the matching rows of J_a - J_b "
               "(world-aligned frame\n/// Jacobians), so that the loops stay closed when J_c qd "
               "= 0.\n",
               {{q, out("Jc", {Extent::kLoopRows, Extent::kDof})}}, {"q"},
               derived<&Derivation::loop_jacobian>));
  FunctionSpec constraint_dot = kinematic(function(
      "loop_jacobian_dot_qd",
      "/// Jdot_c(q, qd) qd (kNumLoopRows): the acceleration constraint is J_c qdd + Jdot_c qd = "
      "0.\n",
      {{q, qd, out("out", {Extent::kLoopRows})}}, {"q", "qd"},
      derived<&Derivation::loop_jacobian_dot_qd>));
  for (FunctionSpec* f : {&residual, &constraint_jacobian, &constraint_dot}) {
    f->needs_loops = true;
    t.push_back(*f);
  }
}

std::vector<FunctionSpec> make_table() {
  std::vector<FunctionSpec> t;
  add_kinematics(t);
  add_joint_space_dynamics(t);
  add_identification(t);
  add_energies(t);
  add_frame_functions(t);
  add_loop_functions(t);
  add_controller_functions(t);
  return t;
}

}  // namespace

const std::vector<FunctionSpec>& function_table() {
  static const std::vector<FunctionSpec> kTable = make_table();
  return kTable;
}

}  // namespace dyngen::emit
