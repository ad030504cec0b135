#include "emit/header_emitter.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include "emit/template_renderer.hpp"
#include "model/chain_assembly.hpp"
#include "model/exact_number.hpp"
#include "symbolic/base_parameters.hpp"
#include "symbolic/common_products.hpp"
#include "symbolic/dynamic_parameters.hpp"
#include "symbolic/dynamics.hpp"
#include "symbolic/kinematics.hpp"
#include "symbolic/recursive_dynamics.hpp"
#include "symbolic/regressor.hpp"

namespace dyngen::emit {

using GiNaC::ex;
using symbolic::StraightLineProgram;

namespace {

void collect_symbol_names(const ex& e, std::set<std::string>& names) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    names.insert(GiNaC::ex_to<GiNaC::symbol>(e).get_name());
    return;
  }
  for (size_t i = 0; i < e.nops(); ++i) collect_symbol_names(e.op(i), names);
}

/// Everything one generated function needs to know about the robot's symbols.
class FunctionWriter {
 public:
  FunctionWriter(const symbolic::SymbolTable& symbols,
                 const symbolic::DynamicParameters& parameters)
      : symbols_(symbols), parameters_(parameters), printer_(symbol_names(symbols, parameters)) {}

  std::string print(const ex& e) const { return printer_.print(e); }

  /// The operations `program` costs as emitted (live intermediates, computed outputs, trig).
  OpCount cost(const StraightLineProgram& original, int symmetric_n = 0) const {
    const StraightLineProgram program = symbolic::share_common_products(original);
    std::set<std::string> used;
    const std::vector<bool> live = live_assignments(program, symmetric_n, used);
    OpCount ops;
    trig_preamble(used, ops);
    for (size_t a = 0; a < live.size(); ++a)
      if (live[a]) ops += CppPrinter::count(program.assignments()[a].value);
    for (size_t k = 0; k < program.outputs().size(); ++k)
      if (!is_lower(k, symmetric_n)) ops += CppPrinter::count(program.outputs()[k]);
    return ops;
  }

  /// The body of a function computing `program`'s outputs into `out` (row-major). With
  /// `symmetric_n` > 0 the outputs are an n x n symmetric matrix: only the upper triangle is
  /// computed, the lower one is copied. `parameters` not read get a (void) cast.
  std::string body(const StraightLineProgram& program, const std::string& out,
                   const std::vector<std::string>& parameters, OpCount& ops,
                   int symmetric_n = 0) const {
    return body(program, {{out, program.outputs().size()}}, parameters, ops, symmetric_n);
  }

  /// The same for outputs written to several arrays in turn: `outs` lists each array's name and
  /// its number of outputs (`symmetric_n` applies to the first).
  std::string body(const StraightLineProgram& original,
                   const std::vector<std::pair<std::string, size_t>>& outs,
                   const std::vector<std::string>& parameters, OpCount& ops,
                   int symmetric_n = 0) const {
    const StraightLineProgram program = symbolic::share_common_products(original);
    const std::vector<ex>& outputs = program.outputs();
    std::set<std::string> used;
    const std::vector<bool> live = live_assignments(program, symmetric_n, used);
    const auto& assignments = program.assignments();

    std::string code;
    code += trig_preamble(used, ops);
    for (const std::string& p : parameters)
      if (!parameter_used(p, used)) code += fmt::format("  (void){};\n", p);
    std::string statements;
    for (size_t a = 0; a < assignments.size(); ++a) {
      if (!live[a]) continue;
      ops += CppPrinter::count(assignments[a].value);
      statements += fmt::format("  const T {} = {};\n", assignments[a].name.get_name(),
                                printer_.print(assignments[a].value));
    }
    size_t k = 0;
    for (const auto& [out, count] : outs)
      for (size_t local = 0; local < count; ++local, ++k) {
        if (is_lower(k, symmetric_n)) {
          const size_t n = static_cast<size_t>(symmetric_n);
          statements +=
              fmt::format("  {}[{}] = {}[{}];\n", out, local, out, (local % n) * n + local / n);
          continue;
        }
        ops += CppPrinter::count(outputs[k]);
        statements += fmt::format("  {}[{}] = {};\n", out, local, printer_.print(outputs[k]));
      }
    return code + ops_comment(ops) + statements;
  }

  static std::string ops_comment(const OpCount& ops) {
    return fmt::format("  // Total ops: {} ({} mul, {} add, {} div, {} trig)\n", ops.total(),
                       ops.multiplications, ops.additions, ops.divisions, ops.trig);
  }

 private:
  /// Which intermediates the outputs need; `used` receives every symbol read.
  static std::vector<bool> live_assignments(const StraightLineProgram& program, int symmetric_n,
                                            std::set<std::string>& used) {
    const std::vector<ex>& outputs = program.outputs();
    for (size_t k = 0; k < outputs.size(); ++k)
      if (!is_lower(k, symmetric_n)) collect_symbol_names(outputs[k], used);
    const auto& assignments = program.assignments();
    std::vector<bool> live(assignments.size(), false);
    for (size_t a = assignments.size(); a-- > 0;) {
      if (!used.count(assignments[a].name.get_name())) continue;
      live[a] = true;
      collect_symbol_names(assignments[a].value, used);
    }
    return live;
  }

  static bool is_lower(size_t k, int n) {
    if (n <= 0 || k >= static_cast<size_t>(n) * static_cast<size_t>(n)) return false;
    return k / static_cast<size_t>(n) > k % static_cast<size_t>(n);
  }

  static std::map<std::string, std::string> symbol_names(
      const symbolic::SymbolTable& symbols, const symbolic::DynamicParameters& parameters) {
    std::map<std::string, std::string> names;
    for (size_t k = 0; k < parameters.symbols().size(); ++k)
      names[parameters.symbols()[k].get_name()] = fmt::format("params[{}]", k);
    for (int i = 0; i < symbols.dof(); ++i) {
      const symbolic::JointSymbols& js = symbols.joint(i);
      names[js.q.get_name()] = fmt::format("q[{}]", i);
      names[js.qd.get_name()] = fmt::format("qd[{}]", i);
      names[js.qdd.get_name()] = fmt::format("qdd[{}]", i);
      names[js.moving_positive.get_name()] = fmt::format("(qd[{}] > T(0) ? T(1) : T(0))", i);
      names[js.moving_negative.get_name()] = fmt::format("(qd[{}] < T(0) ? T(1) : T(0))", i);
    }
    return names;
  }

  bool parameter_used(const std::string& parameter, const std::set<std::string>& used) const {
    if (parameter == "params") {
      for (const GiNaC::symbol& p : parameters_.symbols())
        if (used.count(p.get_name())) return true;
      return false;
    }
    for (int i = 0; i < symbols_.dof(); ++i) {
      const symbolic::JointSymbols& js = symbols_.joint(i);
      if (parameter == "q" && (used.count(js.q.get_name()) || used.count(js.s.get_name()) ||
                               used.count(js.c.get_name())))
        return true;
      if (parameter == "qd" &&
          (used.count(js.qd.get_name()) || used.count(js.moving_positive.get_name()) ||
           used.count(js.moving_negative.get_name())))
        return true;
      if (parameter == "qdd" && used.count(js.qdd.get_name())) return true;
    }
    return false;
  }

  // sin and cos of each joint angle are computed once, and only where used.
  std::string trig_preamble(const std::set<std::string>& used, OpCount& ops) const {
    std::string decl;
    for (int i = 0; i < symbols_.dof(); ++i) {
      const symbolic::JointSymbols& js = symbols_.joint(i);
      if (!js.revolute) continue;
      if (used.count(js.s.get_name())) {
        decl += fmt::format("  const T {} = sin(q[{}]);\n", js.s.get_name(), i);
        ++ops.trig;
      }
      if (used.count(js.c.get_name())) {
        decl += fmt::format("  const T {} = cos(q[{}]);\n", js.c.get_name(), i);
        ++ops.trig;
      }
    }
    if (decl.empty()) return decl;
    return "  using std::cos;\n  using std::sin;\n" + decl;
  }

  const symbolic::SymbolTable& symbols_;
  const symbolic::DynamicParameters& parameters_;
  CppPrinter printer_;
};

std::string double_array(const std::vector<double>& values) {
  std::string s;
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) s += ", ";
    const double v = values[i];
    s += std::isinf(v) ? (v < 0 ? "-HUGE_VAL" : "HUGE_VAL") : CppPrinter::number(v);
  }
  return s;
}

std::string traits_text(const model::RobotModel& robot) {
  const int n = robot.dof();
  std::vector<double> lower, upper, velocity, effort;
  std::string names;
  for (const model::Joint& j : robot.joints) {
    const auto value = [](const std::optional<ex>& v, double fallback) {
      return v ? model::to_double(*v) : fallback;
    };
    lower.push_back(value(j.limits.lower, -HUGE_VAL));
    upper.push_back(value(j.limits.upper, HUGE_VAL));
    velocity.push_back(value(j.limits.velocity, HUGE_VAL));
    effort.push_back(value(j.limits.effort, HUGE_VAL));
    names += (names.empty() ? "\"" : ", \"") + j.name + "\"";
  }
  std::string joint_types;
  for (const model::Joint& j : robot.joints)
    joint_types += std::string(joint_types.empty() ? "" : ", ") +
                   (j.type == model::JointType::kRevolute ? "'R'" : "'P'");
  return fmt::format(
      "/// Joint metadata (HUGE_VAL where the robot file gives no limit).\n"
      "constexpr int kDof = {0};\n"
      "constexpr const char* kRobotName = \"{1}\";\n"
      "constexpr const char* kJointNames[kDof] = {{{2}}};\n"
      "constexpr char kJointTypes[kDof] = {{{3}}};  // 'R' revolute, 'P' prismatic\n"
      "constexpr double kPositionLower[kDof] = {{{4}}};\n"
      "constexpr double kPositionUpper[kDof] = {{{5}}};\n"
      "constexpr double kVelocityLimit[kDof] = {{{6}}};\n"
      "constexpr double kEffortLimit[kDof] = {{{7}}};\n\n"
      "/// Sizes for generic code: Traits::kDof.\n"
      "struct Traits {{\n"
      "  static constexpr int kDof = {0};\n"
      "}};\n",
      n, robot.name, names, joint_types, double_array(lower), double_array(upper),
      double_array(velocity), double_array(effort));
}

std::string friction_body(const symbolic::DynamicParameters& parameters, int n,
                          const FunctionWriter& writer, OpCount& ops) {
  std::string body;
  bool any = false;
  for (int i = 0; i < n; ++i) {
    const symbolic::JointFriction& f = parameters.friction(i);
    std::string term;
    if (!f.viscous.is_zero()) {
      term = fmt::format("{}*qd[{}]", writer.print(f.viscous), i);
      ++ops.multiplications;
    }
    if (!f.coulomb_positive.is_zero() || !f.coulomb_negative.is_zero()) {
      if (!term.empty()) {
        term += " + ";
        ++ops.additions;
      }
      term += fmt::format("(qd[{0}] > T(0) ? {1} : (qd[{0}] < T(0) ? {2} : T(0)))", i,
                          writer.print(f.coulomb_positive), writer.print(f.coulomb_negative));
    }
    if (term.empty())
      term = "T(0)";
    else
      any = true;
    body += fmt::format("  tau_f[{}] = {};\n", i, term);
  }
  std::string unused = any ? "" : "  (void)qd;\n";
  if (parameters.is_symbolic() && !any) unused += "  (void)params;\n";
  return unused + FunctionWriter::ops_comment(ops) + body;
}

/// The standard parameter vector's names and the robot file's values (dynamic_parameters.hpp).
std::string parameters_text(const symbolic::DynamicParameters& parameters) {
  std::string names;
  std::vector<double> values;
  for (int k = 0; k < parameters.size(); ++k) {
    names += fmt::format("{}\"{}\"", k ? ", " : "", parameters.names()[static_cast<size_t>(k)]);
    values.push_back(model::to_double(parameters.values()[static_cast<size_t>(k)]));
  }
  return fmt::format(
      "/// The standard dynamic parameters: per link i [m, mx, my, mz, Ixx, Ixy, Ixz, Iyy, Iyz,\n"
      "/// Izz, Im] (link i with the rotor of joint i+1 it carries; first moments m*l_C and the\n"
      "/// inertia matrix about the origin of link frame i, so Ixy = -sum m x y; Im the spin\n"
      "/// inertia of the rotor driving joint i), then per joint [Fv, Fcp, Fcn] (viscous, Coulomb\n"
      "/// torque for qd > 0 and for qd < 0){}. kParams: the robot file's values.\n"
      "constexpr int kNumStandardParams = {};  // the regressor's columns\n"
      "constexpr int kNumParams = {};\n"
      "constexpr const char* kParamNames[kNumParams] = {{{}}};\n"
      "constexpr double kParams[kNumParams] = {{{}}};\n",
      parameters.has_lengths() ? ",\n/// then the lengths the robot file marks as symbols" : "",
      parameters.standard_size(), parameters.size(), names, double_array(values));
}

std::string base_parameters_text(const symbolic::BaseParameters& base) {
  std::string names;
  for (size_t b = 0; b < base.names.size(); ++b)
    names += fmt::format("{}\"{}\"", b ? ", " : "", base.names[b]);
  return fmt::format(
      "/// The base (identifiable) parameters: \"R\" marks one that absorbs others (see\n"
      "/// base_parameters()).\n"
      "constexpr int kNumBaseParams = {};\n"
      "constexpr const char* kBaseParamNames[kNumBaseParams] = {{{}}};\n",
      base.names.size(), names);
}

class StageClock {
 public:
  explicit StageClock(const StageObserver& observer) : observer_(observer) {}
  void done(const std::string& stage) {
    const auto now = std::chrono::steady_clock::now();
    if (observer_) observer_(stage, std::chrono::duration<double>(now - start_).count());
    start_ = now;
  }

 private:
  const StageObserver& observer_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

/// The size budget of an expanded closed-form candidate, in terms per operation of the recursive
/// formulation it competes with (JointSpaceDynamics::derive_inertia); the Panda's
/// expanded B holds 9 200 terms against 454 recursive operations (20 per operation)..
constexpr long kExpandedTermsPerRecursiveOp = 25;

/// One way of computing a quantity, with the op count it would be emitted with.
struct Formulation {
  std::string name;
  StraightLineProgram program;
};

/// The cheaper of the candidates (the first on a tie), and a comment recording the choice.
/// The last choice made, for the function summary (moved into it by `add`).
struct Choice {
  std::string formulation;
  std::vector<std::pair<std::string, long>> alternatives;
};

const Formulation& choose(std::vector<Formulation>& candidates, const FunctionWriter& writer,
                          int symmetric_n, std::string& comment, Choice& choice) {
  size_t best = 0;
  std::vector<long> costs;
  // Compared as emitted, with common products shared (done once: body() reuses it).
  for (Formulation& f : candidates) {
    f.program = symbolic::share_common_products(f.program);
    costs.push_back(writer.cost(f.program, symmetric_n).total());
  }
  for (size_t i = 1; i < candidates.size(); ++i)
    if (costs[i] < costs[best]) best = i;
  comment = "  // Formulation: " + candidates[best].name;
  choice = {candidates[best].name, {}};
  for (size_t i = 0; i < candidates.size(); ++i)
    if (i != best) {
      comment += fmt::format(" (chosen over {}: {} ops)", candidates[i].name, costs[i]);
      choice.alternatives.emplace_back(candidates[i].name, costs[i]);
    }
  comment += "\n";
  return candidates[best];
}

/// "q, qd, B" from the parameter list "const T* q, const T* qd, T* B".
std::string argument_names(const std::string& arguments) {
  std::string names;
  for (size_t start = 0; start < arguments.size();) {
    const size_t comma = std::min(arguments.find(',', start), arguments.size());
    const std::string argument = arguments.substr(start, comma - start);
    names += (names.empty() ? "" : ", ") + argument.substr(argument.rfind(' ') + 1);
    start = comma + 1;
  }
  return names;
}

/// `struct Model`: the namespace's functions and metadata as static members of one type, so that
/// generic code (the runtime's algorithms, dyngen/model.hpp) takes a model as a template
/// argument. Emitted after the functions, which its members call by qualified name.
std::string model_struct(const std::vector<FunctionSummary>& functions,
                         const std::string& qualified_namespace, int dof) {
  std::string members;
  for (const FunctionSummary& f : functions) {
    for (const std::string& arguments : overload_arguments(f))
      members += fmt::format(
          "  template <class T>\n  static {0} {1}({2}) {{\n    {3}::{4}::{1}({5});\n  }}\n",
          f.result, f.name, arguments, f.result == "void" ? "" : "return ", qualified_namespace,
          argument_names(arguments));
  }
  return fmt::format(
      "/// The model as a type, for generic code (dyngen's runtime algorithms take it as a\n"
      "/// template argument): the functions above as static members, Model::mass_matrix(q, B).\n"
      "struct Model {{\n"
      "  static constexpr int kDof = {0};\n"
      "  static int dof() {{ return kDof; }}\n"
      "  static const char* name() {{ return kRobotName; }}\n"
      "  static const char* joint_name(int i) {{ return kJointNames[i]; }}\n"
      "  static bool is_prismatic(int i) {{ return kJointTypes[i] == 'P'; }}\n"
      "  static double position_lower(int i) {{ return kPositionLower[i]; }}\n"
      "  static double position_upper(int i) {{ return kPositionUpper[i]; }}\n"
      "  static double velocity_limit(int i) {{ return kVelocityLimit[i]; }}\n"
      "  static double effort_limit(int i) {{ return kEffortLimit[i]; }}\n"
      "{1}}};\n\n",
      dof, members);
}

std::vector<ex> joint_symbol_vector(const symbolic::SymbolTable& symbols, bool acceleration) {
  std::vector<ex> v;
  for (int i = 0; i < symbols.dof(); ++i)
    v.push_back(acceleration ? ex(symbols.joint(i).qdd) : ex(symbols.joint(i).qd));
  return v;
}

}  // namespace

std::vector<std::string> overload_arguments(const FunctionSummary& f) {
  std::vector<std::string> overloads{f.arguments};
  if (f.takes_parameters) overloads.push_back("const T* params, " + f.arguments);
  return overloads;
}

const std::vector<std::string>& function_names() {
  static const std::vector<std::string> kNames = {"forward_kinematics",
                                                  "jacobian",
                                                  "jacobian_dot_qd",
                                                  "mass_matrix",
                                                  "coriolis_matrix",
                                                  "christoffel_symbols",
                                                  "gravity",
                                                  "friction",
                                                  "inverse_dynamics",
                                                  "coriolis_vector",
                                                  "nonlinear_effects",
                                                  "mass_matrix_and_nonlinear_effects",
                                                  "regressor",
                                                  "base_regressor",
                                                  "base_parameters",
                                                  "kinetic_energy",
                                                  "potential_energy"};
  return kNames;
}

bool is_kinematic_function(const std::string& name) {
  return name == "forward_kinematics" || name == "jacobian" || name == "jacobian_dot_qd";
}

std::string qualified_namespace(const model::RobotModel& robot, const EmitOptions& options) {
  return options.cpp_namespace.empty() ? "dyngen_models::" + robot.name : options.cpp_namespace;
}

std::pair<std::string, std::string> namespace_lines(const std::string& qualified) {
  std::vector<std::string> parts;
  for (size_t start = 0;;) {
    const size_t end = qualified.find("::", start);
    parts.push_back(qualified.substr(start, end == std::string::npos ? end : end - start));
    if (end == std::string::npos) break;
    start = end + 2;
  }
  std::string open, close;
  for (const std::string& part : parts) open += "namespace " + part + " {\n";
  for (auto part = parts.rbegin(); part != parts.rend(); ++part)
    close += "}  // namespace " + *part + "\n";
  return {open, close};
}

GeneratedHeader generate_header(const model::RobotModel& robot, const EmitOptions& options,
                                const StageObserver& on_stage) {
  // --functions: which to derive and emit. friction is called by the three functions that add it.
  const auto requested = [&](const std::string& name) {
    return options.functions.empty() ||
           std::find(options.functions.begin(), options.functions.end(), name) !=
               options.functions.end();
  };
  const auto wanted = [&](const std::string& name) {
    if (name == "christoffel_symbols")
      return options.christoffel ||
             (!options.functions.empty() && requested("christoffel_symbols"));
    if (name == "friction")
      return requested("friction") || requested("inverse_dynamics") ||
             requested("nonlinear_effects") || requested("mass_matrix_and_nonlinear_effects");
    return requested(name);
  };
  for (const std::string& name : function_names())
    if (wanted(name) && !is_kinematic_function(name)) model::require_mass_properties(robot, name);
  StageClock clock(on_stage);
  const symbolic::SymbolTable symbols(robot);
  const symbolic::DynamicParameters parameters =
      options.symbolic_parameters ? symbolic::DynamicParameters::symbolic(robot)
                                  : symbolic::DynamicParameters::from_model(robot);
  const bool symbolic_parameters = parameters.is_symbolic();
  const FunctionWriter writer(symbols, parameters);
  const int n = robot.dof();
  // The fully expanded closed forms of C (and of tau through it) grow like n^5: they are only
  // considered where they can compete with the recursive formulations.
  const bool expanded_coriolis = n <= 4;
  GeneratedHeader out;
  out.file_name = robot.name + ".hpp";
  std::string functions;
  if (symbolic_parameters)
    functions +=
        "/// The robot file's parameter values as T (for the overloads without `params`).\n"
        "template <class T>\nvoid default_parameters(T* params) {\n"
        "  for (int k = 0; k < kNumParams; ++k) params[k] = T(kParams[k]);\n}\n\n";
  // `arguments` is the C++ parameter list ("const T* q, T* B"). A function that depends on the
  // dynamic parameters takes `const T* params` first when they are symbolic, plus an overload
  // with the original signature that passes the robot file's values.
  Choice choice;  // of the function being added
  auto add = [&](const std::string& name, const std::string& doc, const std::string& arguments,
                 const std::string& body, const OpCount& ops, bool dynamic,
                 const std::string& result = "void") {
    if (!(dynamic && symbolic_parameters)) {
      functions += fmt::format("{}template <class T>\n{} {}({}) {{\n{}}}\n\n", doc, result, name,
                               arguments, body);
    } else {
      const std::string call = ", " + argument_names(arguments);
      functions += fmt::format(
          "{0}/// `params`: the standard parameter vector (kNumParams, see kParamNames).\n"
          "template <class T>\n{1} {2}(const T* params, {3}) {{\n{4}}}\n\n"
          "/// {2} with the robot file's parameters kParams.\n"
          "template <class T>\n{1} {2}({3}) {{\n"
          "  T params[kNumParams];\n  default_parameters(params);\n  {5}{2}(params{6});\n}}\n\n",
          doc, result, name, arguments, body, result == "void" ? "" : "return ", call);
    }
    out.functions.push_back({name, ops, std::move(choice.formulation),
                             std::move(choice.alternatives), arguments, result,
                             dynamic && symbolic_parameters});
    choice = {};
  };
  auto with = [&](std::vector<std::string> inputs) {
    if (symbolic_parameters) inputs.push_back("params");
    return inputs;
  };
  // Kinematics reads `params` only for lengths the robot file marks as symbols.
  const bool lengths = parameters.has_lengths();
  auto kinematic = [&](std::vector<std::string> inputs) {
    return lengths ? with(std::move(inputs)) : inputs;
  };
  std::string chosen;

  OpCount ops;
  if (wanted("forward_kinematics")) {
    const StraightLineProgram fk = symbolic::forward_kinematics_program(robot, symbols);
    add("forward_kinematics",
        "/// Tool frame in the base frame: pose (4x4 row-major) from q (n).\n",
        "const T* q, T* pose", writer.body(fk, "pose", kinematic({"q"}), ops = {}), ops, lengths);
  }
  if (wanted("jacobian")) {
    const StraightLineProgram jac = symbolic::jacobian_program(robot, symbols);
    add("jacobian",
        "/// Geometric Jacobian of the tool frame, J (6 x n row-major): rows 0-2 linear, 3-5\n"
        "/// angular velocity, base-frame components.\n",
        "const T* q, T* J", writer.body(jac, "J", kinematic({"q"}), ops = {}), ops, lengths);
  }
  if (wanted("jacobian_dot_qd"))
    add("jacobian_dot_qd",
        "/// Jdot(q, qd) qd (6): the velocity-product term of the tool frame's acceleration,\n"
        "/// xdd = J qdd + Jdot qd (rows 0-2 linear, 3-5 angular, base frame).\n",
        "const T* q, const T* qd, T* out",
        writer.body(symbolic::jacobian_dot_qd_program(robot, symbols), "out",
                    kinematic({"q", "qd"}), ops = {}),
        ops, lengths);
  clock.done("kinematics");

  symbolic::JointSpaceDynamics dynamics(robot, symbols, parameters);
  // The small arms' expanded C and tau need the closed-form B whatever it costs (it is small).
  if (expanded_coriolis) dynamics.derive_inertia();
  clock.done("closed forms (B, g)");

  if (wanted("mass_matrix")) {
    std::vector<Formulation> mass;
    StraightLineProgram crba;
    crba.set_outputs(symbolic::composite_rigid_body(crba, robot, symbols, parameters));
    mass.push_back({"composite-rigid-body recursion", std::move(crba)});
    // The size budget of the expanded candidate: every term of an expanded entry costs at least
    // an addition, so one with many times the recursive form's operations in terms cannot win,
    // and deriving it would take minutes past 10 joints (the 7-joint arms' are within it).
    const long recursive_cost =
        writer.cost(symbolic::share_common_products(mass.front().program), n).total();
    const std::size_t budget =
        static_cast<std::size_t>(kExpandedTermsPerRecursiveOp * recursive_cost);
    if (dynamics.derive_inertia(budget)) {
      StraightLineProgram expanded;
      std::vector<ex> b;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) b.push_back(dynamics.inertia(i, j));
      expanded.set_outputs(b);
      mass.push_back({"expanded closed form", std::move(expanded)});
    }
    const Formulation& mass_choice = choose(mass, writer, n, chosen, choice);
    if (!dynamics.has_inertia())
      chosen.insert(chosen.size() - 1,
                    fmt::format(" (expanded closed form abandoned past {} terms)", budget));
    add("mass_matrix", "/// Inertia matrix B(q) (n x n row-major), motor rotors included.\n",
        "const T* q, T* B",
        chosen + writer.body(mass_choice.program, "B", with({"q"}), ops = {}, n), ops, true);
  }

  // The Christoffel symbols, derived once: a candidate for C and, with --christoffel, a function.
  StraightLineProgram christoffel_program;
  if (wanted("coriolis_matrix") || wanted("christoffel_symbols")) {
    StraightLineProgram& program = christoffel_program;
    program.set_outputs(symbolic::christoffel_symbols(program, robot, symbols, parameters));
  }
  if (wanted("coriolis_matrix")) {
    std::vector<Formulation> coriolis;
    StraightLineProgram recursive;
    recursive.set_outputs(symbolic::christoffel_coriolis(recursive, robot, symbols, parameters));
    coriolis.push_back(
        {"1/2 (Bdot + M - M^T), M = d(B qd)/dq, on the CRBA program", std::move(recursive)});
    StraightLineProgram christoffel = christoffel_program;
    {
      const std::vector<ex>& gamma = christoffel_program.outputs();
      std::vector<ex> c;
      const size_t dof = static_cast<size_t>(n);
      for (size_t i = 0; i < dof; ++i)
        for (size_t j = 0; j < dof; ++j) {
          ex cij = 0;
          for (size_t k = 0; k < dof; ++k)
            cij += gamma[(i * dof + j) * dof + k] * symbols.joint(static_cast<int>(k)).qd;
          c.push_back(cij.expand());
        }
      christoffel.set_outputs(c);
    }
    coriolis.push_back(
        {"sum_k c_ijk qd_k, c_ijk from dB/dq of the CRBA program", std::move(christoffel)});
    if (expanded_coriolis)
      coriolis.push_back({"expanded Christoffel symbols", dynamics.coriolis_program()});
    add(
        "coriolis_matrix",
        "/// C(q, qd) (n x n row-major): c_ij = sum_k c_ijk qd_k with the Christoffel symbols\n"
        "/// c_ijk = 1/2 (db_ij/dq_k + db_ik/dq_j - db_jk/dq_i), so that Bdot - 2C is skew.\n",
        "const T* q, const T* qd, T* C",
        [&] {
          const Formulation& f = choose(coriolis, writer, 0, chosen, choice);
          return chosen + writer.body(f.program, "C", with({"q", "qd"}), ops = {});
        }(),
        ops, true);
  }

  if (wanted("christoffel_symbols")) {
    const StraightLineProgram& program = christoffel_program;
    add("christoffel_symbols",
        "/// Christoffel symbols of the first kind, Gamma (n^3): Gamma[(i*n + j)*n + k] = c_ijk =\n"
        "/// 1/2 (db_ij/dq_k + db_ik/dq_j - db_jk/dq_i); c_ikj = c_ijk; C_ij = sum_k c_ijk qd_k.\n",
        "const T* q, T* Gamma", writer.body(program, "Gamma", with({"q"}), ops = {}), ops, true);
  }

  if (wanted("gravity")) {
    std::vector<Formulation> gravity;
    const std::vector<ex> zero(static_cast<size_t>(n), ex(0));
    StraightLineProgram classical;
    classical.set_outputs(
        symbolic::newton_euler_classical(classical, robot, symbols, parameters, zero, zero, true));
    gravity.push_back({"link-frame Newton-Euler with qd = qdd = 0", std::move(classical)});
    StraightLineProgram recursive;
    recursive.set_outputs(
        symbolic::newton_euler(recursive, robot, symbols, parameters, zero, zero, true));
    gravity.push_back({"Newton-Euler with qd = qdd = 0", std::move(recursive)});
    StraightLineProgram composite;
    composite.set_outputs(symbolic::composite_gravity(composite, robot, symbols, parameters));
    gravity.insert(gravity.begin(), {"composite first moments", std::move(composite)});
    StraightLineProgram expanded;
    std::vector<ex> g;
    for (int i = 0; i < n; ++i) g.push_back(dynamics.gravity(i));
    expanded.set_outputs(g);
    gravity.push_back({"expanded closed form", std::move(expanded)});
    add(
        "gravity", "/// Gravity torques g(q) = dU/dq (n).\n", "const T* q, T* g",
        [&] {
          const Formulation& f = choose(gravity, writer, 0, chosen, choice);
          return chosen + writer.body(f.program, "g", with({"q"}), ops = {});
        }(),
        ops, true);
  }
  // One definition of a function's cost, in its `// Total ops:`, the CLI's summary and the
  // report: every operation it executes, the friction() it calls and the n additions of its
  // result included. A function that adds friction starts its count with this.
  OpCount friction_call;
  if (wanted("friction")) {
    add("friction",
        "/// Joint friction tau_f(qd) = F_v qd + Coulomb term (n); zero Coulomb torque at qd = "
        "0.\n",
        "const T* qd, T* tau_f", friction_body(parameters, n, writer, ops = {}), ops, true);
    friction_call = ops;
    friction_call.additions += n;
  }

  // The joint friction added to a torque vector `out` (its cost is in friction_call).
  auto add_friction = [&](const std::string& out) {
    return fmt::format(
        "  T tau_f[{0}];\n"
        "  friction({1}qd, tau_f);\n"
        "  for (int i = 0; i < {0}; ++i) {2}[i] += tau_f[i];\n",
        n, symbolic_parameters ? "params, " : "", out);
  };
  if (wanted("inverse_dynamics")) {
    std::vector<Formulation> inverse;
    const std::vector<ex> qd = joint_symbol_vector(symbols, false),
                          qdd = joint_symbol_vector(symbols, true);
    StraightLineProgram classical;
    classical.set_outputs(
        symbolic::newton_euler_classical(classical, robot, symbols, parameters, qd, qdd, true));
    inverse.push_back(
        {"recursive Newton-Euler, link-frame form (Siciliano et al., eqs. 7.107-7.114)",
         std::move(classical)});
    StraightLineProgram recursive;
    recursive.set_outputs(
        symbolic::newton_euler(recursive, robot, symbols, parameters, qd, qdd, true));
    inverse.push_back({"recursive Newton-Euler, spatial form", std::move(recursive)});
    // Gravity through the base acceleration costs a full set of acceleration terms in every link;
    // the composite first moments may do it cheaper.
    StraightLineProgram split;
    {
      const std::vector<ex> moving =
          symbolic::newton_euler_classical(split, robot, symbols, parameters, qd, qdd, false);
      const std::vector<ex> g = symbolic::composite_gravity(split, robot, symbols, parameters);
      std::vector<ex> tau;
      for (size_t i = 0; i < moving.size(); ++i) tau.push_back(split.define(moving[i] + g[i]));
      split.set_outputs(tau);
    }
    inverse.push_back(
        {"link-frame Newton-Euler without gravity + composite first moments", std::move(split)});
    if (expanded_coriolis) {
      StraightLineProgram expanded;
      std::vector<ex> tau;
      for (int i = 0; i < n; ++i) {
        ex t = dynamics.gravity(i);
        for (int j = 0; j < n; ++j)
          t += dynamics.inertia(i, j) * symbols.joint(j).qdd +
               dynamics.coriolis(i, j) * symbols.joint(j).qd;
        tau.push_back(t.expand());
      }
      expanded.set_outputs(tau);
      inverse.push_back({"expanded closed form", std::move(expanded)});
    }
    add(
        "inverse_dynamics", "/// tau = B(q) qdd + C(q, qd) qd + F_v qd + f_s(qd) + g(q) (n).\n",
        "const T* q, const T* qd, const T* qdd, T* tau",
        [&] {
          const Formulation& f = choose(inverse, writer, 0, chosen, choice);
          const std::string body =
              chosen + writer.body(f.program, "tau", with({"q", "qdd"}), ops = friction_call);
          return body + add_friction("tau");
        }(),
        ops, true);
  }

  // C(q, qd) qd (+ g(q)): the velocity terms by Newton-Euler with qdd = 0 cost about what
  // inverse_dynamics costs, far less than forming C. Each kind appends to `program`, so the
  // fused function below shares the kinematic intermediates with the CRBA.
  enum class Velocity { kLinkFrame, kSpatial, kSplitGravity, kExpanded };
  auto velocity_terms = [&](StraightLineProgram& program, Velocity kind, bool with_gravity) {
    const std::vector<ex> qd = joint_symbol_vector(symbols, false);
    const std::vector<ex> zero(static_cast<size_t>(n), ex(0));
    switch (kind) {
      case Velocity::kLinkFrame:
        return symbolic::newton_euler_classical(program, robot, symbols, parameters, qd, zero,
                                                with_gravity);
      case Velocity::kSpatial:
        return symbolic::newton_euler(program, robot, symbols, parameters, qd, zero, with_gravity);
      case Velocity::kSplitGravity: {
        const std::vector<ex> moving =
            symbolic::newton_euler_classical(program, robot, symbols, parameters, qd, zero, false);
        const std::vector<ex> g = symbolic::composite_gravity(program, robot, symbols, parameters);
        std::vector<ex> h;
        for (size_t i = 0; i < moving.size(); ++i) h.push_back(program.define(moving[i] + g[i]));
        return h;
      }
      case Velocity::kExpanded:
        break;
    }
    std::vector<ex> h;
    for (int i = 0; i < n; ++i) {
      ex t = with_gravity ? dynamics.gravity(i) : ex(0);
      for (int j = 0; j < n; ++j) t += dynamics.coriolis(i, j) * symbols.joint(j).qd;
      h.push_back(t.expand());
    }
    return h;
  };
  auto velocity_kinds = [&](bool with_gravity) {
    std::vector<std::pair<Velocity, std::string>> kinds = {
        {Velocity::kLinkFrame, "link-frame Newton-Euler with qdd = 0"},
        {Velocity::kSpatial, "spatial Newton-Euler with qdd = 0"}};
    if (with_gravity)
      kinds.push_back({Velocity::kSplitGravity,
                       "link-frame Newton-Euler with qdd = 0, no gravity, + composite first "
                       "moments"});
    if (expanded_coriolis) kinds.push_back({Velocity::kExpanded, "expanded C qd"});
    return kinds;
  };
  if (wanted("coriolis_vector")) {
    std::vector<Formulation> candidates;
    for (const auto& [kind, name] : velocity_kinds(false)) {
      StraightLineProgram program;
      program.set_outputs(velocity_terms(program, kind, false));
      candidates.push_back({name, std::move(program)});
    }
    const Formulation& f = choose(candidates, writer, 0, chosen, choice);
    add("coriolis_vector",
        "/// C(q, qd) qd (n): the Coriolis and centrifugal torques, without forming C.\n",
        "const T* q, const T* qd, T* c",
        chosen + writer.body(f.program, "c", with({"q", "qd"}), ops = {}), ops, true);
  }
  if (wanted("nonlinear_effects")) {
    std::vector<Formulation> candidates;
    for (const auto& [kind, name] : velocity_kinds(true)) {
      StraightLineProgram program;
      program.set_outputs(velocity_terms(program, kind, true));
      candidates.push_back({name, std::move(program)});
    }
    const Formulation& f = choose(candidates, writer, 0, chosen, choice);
    std::string body = chosen + writer.body(f.program, "h", with({"q", "qd"}), ops = friction_call);
    body += add_friction("h");
    add("nonlinear_effects",
        "/// h(q, qd) = C(q, qd) qd + F_v qd + f_s(qd) + g(q) (n): inverse_dynamics at qdd = 0, "
        "so\n"
        "/// that tau = B(q) qdd + h(q, qd).\n",
        "const T* q, const T* qd, T* h", body, ops, true);
  }
  if (wanted("mass_matrix_and_nonlinear_effects")) {
    // B and h in one pass: the link rotations, positions and velocities are computed once.
    std::vector<Formulation> candidates;
    for (const auto& [kind, name] : velocity_kinds(true)) {
      StraightLineProgram program;
      std::vector<ex> outputs;
      if (kind == Velocity::kExpanded) {
        // Small arms: both closed forms, as for mass_matrix and nonlinear_effects alone.
        for (int i = 0; i < n; ++i)
          for (int j = 0; j < n; ++j) outputs.push_back(dynamics.inertia(i, j));
      } else {
        outputs = symbolic::composite_rigid_body(program, robot, symbols, parameters);
      }
      const std::vector<ex> h = velocity_terms(program, kind, true);
      outputs.insert(outputs.end(), h.begin(), h.end());
      program.set_outputs(outputs);
      candidates.push_back({(kind == Velocity::kExpanded ? "expanded B and "
                                                         : "composite-rigid-body recursion and ") +
                                name,
                            std::move(program)});
    }
    const Formulation& f = choose(candidates, writer, n, chosen, choice);
    const size_t nn = static_cast<size_t>(n) * static_cast<size_t>(n);
    std::string body = chosen + writer.body(f.program, {{"B", nn}, {"h", static_cast<size_t>(n)}},
                                            with({"q", "qd"}), ops = friction_call, n);
    body += add_friction("h");
    add("mass_matrix_and_nonlinear_effects",
        "/// mass_matrix and nonlinear_effects together, sharing their intermediates: B (n x n\n"
        "/// row-major) and h = C qd + F_v qd + f_s(qd) + g (n), so that tau = B qdd + h.\n",
        "const T* q, const T* qd, T* B, T* h", body, ops, true);
  }

  clock.done("recursive forms + code generation");
  const bool regressor_family =
      wanted("regressor") || wanted("base_regressor") || wanted("base_parameters");
  if (regressor_family) {
    const symbolic::DynamicParameters symbols_for_regressor =
        symbolic_parameters ? parameters : symbolic::DynamicParameters::symbolic(robot, false);
    StraightLineProgram y = symbolic::regressor_program(robot, symbols, symbols_for_regressor);
    // The exact samples of the base-parameter search also tell which entries of Y are
    // identically zero without simplifying to 0 (differences of equal named quantities): they
    // are emitted as zeros instead of as round-off noise.
    const symbolic::BaseParameters base =
        symbolic::base_parameters(y, symbols, symbols_for_regressor);
    {
      std::vector<ex> outputs = y.outputs();
      for (size_t k = 0; k < outputs.size(); ++k)
        if (base.zero_entries[k]) outputs[k] = 0;
      y.set_outputs(outputs);
    }
    clock.done("regressor + base parameters");
    if (wanted("regressor"))
      add("regressor",
          "/// Y(q, qd, qdd) (n x kNumStandardParams row-major): tau = Y pi exactly, pi the "
          "standard\n"
          "/// parameters (kParamNames; Y * kParams = inverse_dynamics), friction columns "
          "included.\n",
          "const T* q, const T* qd, const T* qdd, T* Y",
          writer.body(y, "Y", kinematic({"q", "qd", "qdd"}), ops = {}), ops, lengths);
    out.base_parameters = base;
    const size_t columns = static_cast<size_t>(parameters.standard_size());
    StraightLineProgram yb = y;
    std::vector<ex> yb_outputs;
    for (int i = 0; i < n; ++i)
      for (const int b : base.independent)
        yb_outputs.push_back(
            y.outputs()[static_cast<size_t>(i) * columns + static_cast<size_t>(b)]);
    yb.set_outputs(yb_outputs);
    if (wanted("base_regressor"))
      add("base_regressor",
          "/// Yb(q, qd, qdd) (n x kNumBaseParams row-major): the regressor's independent "
          "columns,\n"
          "/// tau = Yb base with base = base_parameters(params).\n",
          "const T* q, const T* qd, const T* qdd, T* Yb",
          writer.body(yb, "Yb", kinematic({"q", "qd", "qdd"}), ops = {}), ops, lengths);
    std::string combine;
    OpCount combine_ops;
    for (size_t b = 0; b < base.combination.size(); ++b) {
      std::string sum;
      for (const auto& [index, coefficient] : base.combination[b]) {
        const double c = model::to_double(coefficient);
        const std::string term = fmt::format("params[{}]", index);
        if (sum.empty())
          sum = term;
        else {
          const bool unit = std::fabs(c) == 1.0;
          sum += fmt::format(" {} {}{}", c < 0 ? "-" : "+",
                             unit ? "" : CppPrinter::literal(std::fabs(c)) + "*", term);
          ++combine_ops.additions;
          if (!unit) ++combine_ops.multiplications;
        }
      }
      combine += fmt::format("  base[{}] = {};  // {}\n", b, sum, base.names[b]);
    }
    // Not an overload pair: the standard vector is the input here in every mode.
    if (wanted("base_parameters")) {
      functions += fmt::format(
          "/// The base parameters (kNumBaseParams, kBaseParamNames) from the standard vector\n"
          "/// (kNumStandardParams entries, kParamNames): each base parameter is a standard one "
          "plus\n"
          "/// the exact multiples of those it cannot be told apart from.\n"
          "template <class T>\nvoid base_parameters(const T* params, T* base) {{\n{}{}}}\n\n",
          FunctionWriter::ops_comment(combine_ops), combine);
      out.functions.push_back(
          {"base_parameters", combine_ops, {}, {}, "const T* params, T* base", "void", false});
    }
  }

  if (wanted("kinetic_energy")) {
    StraightLineProgram kinetic;
    const std::vector<ex> b = symbolic::composite_rigid_body(kinetic, robot, symbols, parameters);
    ex t = 0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        t += b[static_cast<size_t>(i * n + j)] * symbols.joint(i).qd * symbols.joint(j).qd;
    kinetic.set_outputs({(t / 2).expand()});
    add("kinetic_energy", "/// T(q, qd) = 1/2 qd^T B(q) qd, links and rotors (J).\n",
        "const T* q, const T* qd",
        "  T energy[1];\n" + writer.body(kinetic, "energy", with({"q"}), ops = {}) +
            "  return energy[0];\n",
        ops, true, "T");
  }
  if (wanted("potential_energy")) {
    StraightLineProgram potential;
    potential.set_outputs({dynamics.potential_energy()});
    add("potential_energy",
        "/// U(q) = -sum m g0^T p_C over links and rotors (J), zero with every mass at the base "
        "origin.\n",
        "const T* q",
        "  T energy[1];\n" + writer.body(potential, "energy", with({"q"}), ops = {}) +
            "  return energy[0];\n",
        ops, true, "T");
  }
  clock.done("energies");
  functions += model_struct(out.functions, qualified_namespace(robot, options), n);

  const std::map<std::string, std::string> values{
      {"version", DYNGEN_VERSION},
      {"source", std::filesystem::path(robot.source_file).filename().string()},
      {"sha256", robot.source_sha256},
      {"name", robot.name},
      {"dof", std::to_string(n)},
      {"traits",
       traits_text(robot) + "\n" + parameters_text(parameters) +
           (out.base_parameters ? "\n" + base_parameters_text(*out.base_parameters) : "")},
      {"namespace_open", namespace_lines(qualified_namespace(robot, options)).first},
      {"namespace_close", namespace_lines(qualified_namespace(robot, options)).second},
      {"functions", functions},
  };
  out.text = render_template(options.template_directory, "model.hpp.in", values);
  clock.done("render");
  return out;
}

}  // namespace dyngen::emit
