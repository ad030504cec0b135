#include "emit/header_emitter.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

#include "emit/function_table.hpp"
#include "emit/function_writer.hpp"
#include "emit/template_renderer.hpp"
#include "model/chain_assembly.hpp"
#include "model/exact_number.hpp"
#include "symbolic/common_products.hpp"
#include "symbolic/loop_constraints.hpp"

namespace dyngen::emit {

using GiNaC::ex;
using symbolic::StraightLineProgram;

namespace {

std::string double_array(const std::vector<double>& values) {
  std::string s;
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) s += ", ";
    const double v = values[i];
    s += std::isinf(v) ? (v < 0 ? "-HUGE_VAL" : "HUGE_VAL") : CppPrinter::number(v);
  }
  return s;
}

/// A coupled robot's tree of all its joints and the couplings (nothing when none is coupled).
std::string coupling_text(const model::RobotModel& robot,
                          const symbolic::CoupledCoordinates& coupling) {
  if (!robot.is_coupled()) return "";
  std::string names, parents, offsets;
  std::vector<double> a;
  for (int j = 0; j < robot.dof(); ++j) {
    const model::Joint& joint = robot.joints[static_cast<size_t>(j)];
    names += fmt::format("{}\"{}\"", j ? ", " : "", joint.name);
    parents += fmt::format("{}{}", j ? ", " : "", robot.parent(j));
    offsets += fmt::format(
        "{}{}", j ? ", " : "",
        CppPrinter::number(joint.coupling ? model::to_double(joint.coupling->offset) : 0.0));
    for (int i = 0; i < coupling.reduced().dof(); ++i)
      a.push_back(model::to_double(coupling.a(j, i)));
  }
  return fmt::format(
      "\n/// Coupled joints (robot file `coupling:`, URDF <mimic>): the model is the tree of all\n"
      "/// kNumTreeJoints joints reduced to the kDof independent ones (Siciliano et al., Sec.\n"
      "/// 7.3.3): q_tree = kCoupling q + kCouplingOffset (kCoupling kNumTreeJoints x kDof\n"
      "/// row-major, = dq_tree/dq), and B = A^T B_tree A, tau = A^T tau_tree with A = kCoupling.\n"
      "/// kTreeParent: as kParent, over the tree's joints.\n"
      "constexpr int kNumTreeJoints = {};\n"
      "constexpr const char* kTreeJointNames[kNumTreeJoints] = {{{}}};\n"
      "constexpr int kTreeParent[kNumTreeJoints] = {{{}}};\n"
      "constexpr double kCoupling[kNumTreeJoints * kDof] = {{{}}};\n"
      "constexpr double kCouplingOffset[kNumTreeJoints] = {{{}}};\n",
      robot.dof(), names, parents, double_array(a), offsets);
}

/// The nearest ancestor of joint i that is independent, as its index among them (-1: the base).
int independent_parent(const model::RobotModel& robot, const std::vector<int>& independent, int i) {
  for (int k = robot.parent(i); k >= 0; k = robot.parent(k))
    for (size_t a = 0; a < independent.size(); ++a)
      if (independent[a] == k) return static_cast<int>(a);
  return -1;
}

std::string traits_text(const model::RobotModel& robot,
                        const symbolic::CoupledCoordinates& coupling) {
  const std::vector<int> independent = robot.independent_joints();
  const int n = static_cast<int>(independent.size());
  std::vector<double> lower, upper, velocity, effort;
  std::string names, joint_types, parents;
  for (const int i : independent) {
    const model::Joint& j = robot.joints[static_cast<size_t>(i)];
    const auto value = [](const std::optional<ex>& v, double fallback) {
      return v ? model::to_double(*v) : fallback;
    };
    lower.push_back(value(j.limits.lower, -HUGE_VAL));
    upper.push_back(value(j.limits.upper, HUGE_VAL));
    velocity.push_back(value(j.limits.velocity, HUGE_VAL));
    effort.push_back(value(j.limits.effort, HUGE_VAL));
    names += (names.empty() ? "\"" : ", \"") + j.name + "\"";
    joint_types += std::string(joint_types.empty() ? "" : ", ") +
                   (j.type == model::JointType::kRevolute ? "'R'" : "'P'");
    parents +=
        fmt::format("{}{}", parents.empty() ? "" : ", ", independent_parent(robot, independent, i));
  }
  return fmt::format(
             "/// Joint metadata (HUGE_VAL where the robot file gives no limit).\n"
             "constexpr int kDof = {0};\n"
             "constexpr const char* kRobotName = \"{1}\";\n"
             "constexpr const char* kJointNames[kDof] = {{{2}}};\n"
             "constexpr char kJointTypes[kDof] = {{{3}}};  // 'R' revolute, 'P' prismatic\n"
             "/// The joint whose link carries joint i (-1: the base); parents come first, so a "
             "serial\n"
             "/// chain has kParent[i] = i - 1.\n"
             "constexpr int kParent[kDof] = {{{8}}};\n"
             "constexpr double kPositionLower[kDof] = {{{4}}};\n"
             "constexpr double kPositionUpper[kDof] = {{{5}}};\n"
             "constexpr double kVelocityLimit[kDof] = {{{6}}};\n"
             "constexpr double kEffortLimit[kDof] = {{{7}}};\n\n"
             "/// Sizes for generic code: Traits::kDof.\n"
             "struct Traits {{\n"
             "  static constexpr int kDof = {0};\n"
             "}};\n",
             n, robot.name, names, joint_types, double_array(lower), double_array(upper),
             double_array(velocity), double_array(effort), parents) +
         coupling_text(robot, coupling);
}

/// The chosen named frames: their number, names, links and indices (nothing when none).
std::string frames_text(const model::RobotModel& robot, const std::vector<int>& chosen) {
  if (chosen.empty()) return "";
  std::string names, links, indices;
  for (size_t k = 0; k < chosen.size(); ++k) {
    const model::NamedFrame& frame = robot.frames[static_cast<size_t>(chosen[k])];
    names += fmt::format("{}\"{}\"", k ? ", " : "", frame.name);
    links += fmt::format("{}{}", k ? ", " : "", frame.link);
    indices += fmt::format("constexpr int {} = {};\n", frame.name, k);
  }
  return fmt::format(
      "/// The named frames the frame_* functions cover, in this order; kFrameLink[f]: the joint\n"
      "/// whose link carries frame f (-1: the base{}).\n"
      "constexpr int kNumFrames = {};\n"
      "constexpr const char* kFrameNames[kNumFrames] = {{{}}};\n"
      "constexpr int kFrameLink[kNumFrames] = {{{}}};\n"
      "/// Each frame's index: poses + 16 * frames::<name>.\n"
      "namespace frames {{\n{}}}  // namespace frames\n\n",
      robot.is_coupled() ? "; an index in kTreeJointNames" : "", chosen.size(), names, links,
      indices);
}

/// The banner's line on the rotor model where some rotor is reflected-only (or nothing).
std::string rotor_model_note(const model::RobotModel& robot) {
  std::vector<std::string> reflected;
  bool all = true;
  for (const model::Joint& joint : robot.joints) {
    if (!joint.motor) continue;
    if (joint.motor->model == model::RotorModel::kReflected)
      reflected.push_back(joint.name);
    else
      all = false;
  }
  if (reflected.empty()) return "";
  std::string which;
  if (!all) {  // an overlay's reflected motors next to full ones
    which = " of";
    for (size_t k = 0; k < reflected.size(); ++k) which += (k ? ", " : " ") + reflected[k];
  }
  return "//   Rotors" + which +
         " (rotor_model: reflected): k_r^2 I_m on the diagonal of B alone,\n"
         "//      no rotor-link coupling and no rotor body on the previous link.\n";
}

/// The banner's notes on choices the robot file made that change what the model means (comment
/// lines, or nothing): the rotor model, the bodies kept as written although they are not physical.
std::string model_notes_text(const model::RobotModel& robot) {
  if (robot.unchecked_bodies.empty()) return rotor_model_note(robot);
  constexpr std::size_t kWidth = 100;
  std::string text, line =
                        "//   Mass properties kept as written although not physical (the "
                        "physical checks off):";
  for (size_t k = 0; k < robot.unchecked_bodies.size(); ++k) {
    const std::string item =
        " " + robot.unchecked_bodies[k] + (k + 1 < robot.unchecked_bodies.size() ? "," : ".");
    if (line.size() + item.size() > kWidth) {
      text += line + "\n";
      line = "//  ";
    }
    line += item;
  }
  return rotor_model_note(robot) + text + line + "\n";
}

/// The loop closures and the actuated joints (nothing for a robot without loops).
std::string loops_text(const model::RobotModel& robot) {
  if (robot.loops.empty()) return "";
  const std::vector<int> independent = robot.independent_joints();
  std::string names, rows, actuated;
  for (size_t l = 0; l < robot.loops.size(); ++l) {
    names += fmt::format("{}\"{}\"", l ? ", " : "", robot.loops[l].name);
    rows += fmt::format("{}{}", l ? ", " : "", robot.loops[l].rows());
  }
  for (size_t k = 0; k < robot.actuated.size(); ++k) {
    const auto at = std::find(independent.begin(), independent.end(), robot.actuated[k]);
    actuated += fmt::format("{}{}", k ? ", " : "", at - independent.begin());
  }
  return fmt::format(
      "/// The loop closures (loop_residual, loop_jacobian, loop_jacobian_dot_qd): the robot is\n"
      "/// its open tree plus phi(q) = 0, kLoopRowCounts[l] equations per loop, stacked in this\n"
      "/// order; kActuated: the joints with a motor (the others are passive).\n"
      "constexpr int kNumLoops = {};\n"
      "constexpr const char* kLoopNames[kNumLoops] = {{{}}};\n"
      "constexpr int kLoopRowCounts[kNumLoops] = {{{}}};\n"
      "constexpr int kNumLoopRows = {};\n"
      "constexpr int kNumActuated = {};\n"
      "constexpr int kActuated[kNumActuated] = {{{}}};\n\n",
      robot.loops.size(), names, rows, symbolic::loop_rows(robot), robot.actuated.size(), actuated);
}

/// The standard parameter vector's names and the robot file's values (dynamic_parameters.hpp).
/// For the parameter comment: where a joint has a smooth Coulomb friction, its Fs (nothing else).
std::string smooth_friction_note(const symbolic::DynamicParameters& parameters) {
  for (int i = 0; i < parameters.links(); ++i)
    if (parameters.friction(i).smooth)
      return ";\n/// a joint with a smooth Coulomb friction has [Fv, Fs, Fcn]: Fs its amplitude "
             "(the shape's\n"
             "/// slope and shift are constants of the code, not parameters), Fcn unused";
  return "";
}

std::string parameters_text(const symbolic::DynamicParameters& parameters, bool tree) {
  std::string names;
  std::vector<double> values;
  for (int k = 0; k < parameters.size(); ++k) {
    names += fmt::format("{}\"{}\"", k ? ", " : "", parameters.names()[static_cast<size_t>(k)]);
    values.push_back(model::to_double(parameters.values()[static_cast<size_t>(k)]));
  }
  return fmt::format(
      "/// The standard dynamic parameters: per link i [m, mx, my, mz, Ixx, Ixy, Ixz, Iyy, Iyz,\n"
      "/// Izz, Im] (link i with the {}; first moments m*l_C and the\n"
      "/// inertia matrix about the origin of link frame i, so Ixy = -sum m x y; Im the spin\n"
      "/// inertia of the rotor driving joint i), then per joint [Fv, Fcp, Fcn] (viscous, Coulomb\n"
      "/// torque for qd > 0 and for qd < 0){}{}. kParams: the robot file's values.\n"
      "constexpr int kNumStandardParams = {};  // the regressor's columns\n"
      "constexpr int kNumParams = {};\n"
      "constexpr const char* kParamNames[kNumParams] = {{{}}};\n"
      "constexpr double kParams[kNumParams] = {{{}}};\n",
      tree ? "rotors of the joints it carries" : "rotor of joint i+1 it carries",
      smooth_friction_note(parameters),
      std::string(parameters.has_friction_offsets()
                      ? ",\n/// then per joint Fo (the constant friction torque)"
                      : "") +
          (parameters.has_lengths() ? ",\n/// then the lengths the robot file marks as symbols"
                                    : ""),
      parameters.standard_size(), parameters.size(), names, double_array(values));
}

std::string base_parameters_text(const symbolic::BaseParameters& base, bool marked_lengths) {
  std::string names;
  for (size_t b = 0; b < base.names.size(); ++b)
    names += fmt::format("{}\"{}\"", b ? ", " : "", base.names[b]);
  // With marked lengths among the parameters: whether base_parameters() holds at any lengths.
  const std::string follows =
      !marked_lengths ? ""
                      : fmt::format(
                            "/// true: base_parameters() computes the regrouping from the lengths "
                            "in params (exact\n/// formulas); false: at the robot file's lengths "
                            "only (the formulas were too large).\n"
                            "constexpr bool kBaseParametersFollowLengths = {};\n",
                            base.formulas_in_lengths ? "true" : "false");
  return fmt::format(
      "/// The base (identifiable) parameters: \"R\" marks one that absorbs others (see\n"
      "/// base_parameters()).\n"
      "constexpr int kNumBaseParams = {};\n"
      "constexpr const char* kBaseParamNames[kNumBaseParams] = {{{}}};\n{}",
      base.names.size(), names, follows);
}

/// The formulation `choose` picked, with the comment that records it in the body.
struct Choice {
  std::size_t index = 0;
  std::string comment;
  std::vector<std::pair<std::string, long>> alternatives;
};

/// The cheaper of the candidates as emitted, common products shared (the first on a tie).
Choice choose(Formulations& formulations, const FunctionWriter& writer, int symmetric_n) {
  std::vector<Formulation>& candidates = formulations.candidates;
  std::vector<long> costs;
  // Shared once here: body() finds the candidate already shared.
  for (Formulation& f : candidates) {
    f.program = symbolic::share_common_products(f.program);
    costs.push_back(writer.cost(f.program, symmetric_n).total());
  }
  Choice choice;
  for (size_t i = 1; i < candidates.size(); ++i)
    if (costs[i] < costs[choice.index]) choice.index = i;
  choice.comment = "  // Formulation: " + candidates[choice.index].name + formulations.note;
  for (size_t i = 0; i < candidates.size(); ++i)
    if (i != choice.index) {
      choice.comment += fmt::format(" (chosen over {}: {} ops)", candidates[i].name, costs[i]);
      choice.alternatives.emplace_back(candidates[i].name, costs[i]);
    }
  choice.comment += "\n";
  return choice;
}

/// `struct Model`: the namespace's functions and metadata as static members of one type, so that
/// generic code (the runtime's algorithms, dyngen/model.hpp) takes a model as a template
/// argument. Emitted after the functions, which its members call by qualified name.
std::string model_struct(const std::vector<FunctionSummary>& functions,
                         const std::string& qualified_namespace, int dof) {
  std::string members;
  for (const FunctionSummary& f : functions) {
    for (const Signature& signature : all_overload_signatures(f))
      members += fmt::format(
          "  template <class T>\n  static {0} {1}({2}) {{\n    {3}::{4}::{1}({5});\n  }}\n",
          result_type(signature), f.name, parameter_list(signature),
          signature.scalar_result.empty() ? "" : "return ", qualified_namespace,
          call_list(signature));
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

/// Which of the table's functions `options` asks for: all but the on-request ones by default,
/// else those named; a function that another one calls (friction) comes with it.
std::vector<const FunctionSpec*> wanted_functions(const EmitOptions& options, bool frames_chosen,
                                                  bool has_loops) {
  const auto named = [&](const std::string& name) {
    return std::find(options.functions.begin(), options.functions.end(), name) !=
           options.functions.end();
  };
  const auto requested = [&](const FunctionSpec& spec) {
    if (spec.needs_frames && !frames_chosen) return false;
    if (spec.needs_loops && !has_loops) return false;
    if (spec.on_request_only) return options.christoffel || named(spec.name);
    return options.functions.empty() || named(spec.name);
  };
  bool friction_called = false;
  for (const FunctionSpec& spec : function_table())
    friction_called =
        friction_called || ((spec.adds_friction || spec.reads_friction) && requested(spec));
  std::vector<const FunctionSpec*> wanted;
  for (const FunctionSpec& spec : function_table())
    if (requested(spec) || (spec.name == kFrictionFunction && friction_called))
      wanted.push_back(&spec);
  return wanted;
}

/// The sizes of `signature`'s extents (the base parameters are derived only if it has them).
ExtentSizes extent_sizes(symbolic::Derivation& derivation, const Signature& signature) {
  ExtentSizes sizes;
  sizes.dof = static_cast<std::size_t>(derivation.dof());
  sizes.params = static_cast<std::size_t>(derivation.parameters().size());
  sizes.standard_params = static_cast<std::size_t>(derivation.parameters().standard_size());
  sizes.frames = derivation.chosen_frames().size();
  sizes.loop_rows = static_cast<std::size_t>(symbolic::loop_rows(derivation.robot()));
  for (const Argument& a : signature.arguments)
    if (a.shape.rows == Extent::kBaseParams || a.shape.cols == Extent::kBaseParams)
      sizes.base_params = derivation.base_parameters().names.size();
  return sizes;
}

/// One emitted function: its text (with the --symbolic-params overload) and its summary.
struct EmittedFunction {
  std::string text;
  FunctionSummary summary;
};

/// Whether `spec` takes `params` first in this header.
bool takes_parameters(const FunctionSpec& spec, const symbolic::DynamicParameters& parameters) {
  switch (spec.parameters) {
    case ParameterUse::kDynamic:
      return parameters.is_symbolic();
    case ParameterUse::kLengths:
      return parameters.is_symbolic() && parameters.has_lengths();
    case ParameterUse::kArgument:
    case ParameterUse::kNone:
      break;
  }
  return false;
}

/// A function's body, and where it reads q, the statements its array overload runs to fill the
/// JointTrig the body then reads (FunctionWriter::body_with_supplied_trig).
struct FunctionBodies {
  std::string body;
  std::optional<std::string> trig_fill;
};

/// The body of `spec`: the chosen formulation printed into the output arrays (or the scalar
/// result), then the friction call. `ops` starts at `friction_call` for a function that adds it.
FunctionBodies function_body(const FunctionSpec& spec, EmitContext& context, bool with_parameters,
                             const OpCount& friction_call, FunctionSummary& summary) {
  OpCount& ops = summary.ops;
  ops = spec.adds_friction ? friction_call : OpCount{};
  if (spec.reads_friction) {
    ops = friction_call;
    ops.additions -= context.derivation.dof();  // its program subtracts tau_f itself
  }
  if (spec.custom_body) return {spec.custom_body(context, ops), std::nullopt};
  Formulations formulations = spec.formulations(context);
  const Signature& signature = spec.signature;
  const ExtentSizes sizes = extent_sizes(context.derivation, signature);
  std::vector<OutputArray> outputs;
  int symmetric_n = 0;
  for (const Argument& a : signature.arguments) {
    if (a.direction != Direction::kOut) continue;
    if (a.symmetric && outputs.empty()) symmetric_n = context.derivation.dof();
    outputs.push_back(
        {a.name, extent_value(a.shape.rows, sizes) * extent_value(a.shape.cols, sizes)});
  }
  if (!signature.scalar_result.empty()) outputs.push_back({signature.scalar_result, 1});
  Choice choice;
  if (formulations.costed) {
    choice = choose(formulations, context.writer, symmetric_n);
    summary.formulation = formulations.candidates[choice.index].name;
    summary.alternatives = choice.alternatives;
  }
  std::vector<std::string> inputs = spec.program_inputs;
  if (with_parameters) inputs.push_back("params");
  FunctionBodies bodies;
  std::string& body = bodies.body;
  body = choice.comment;
  if (spec.reads_friction)
    body += fmt::format("  T tau_f[{}];\n  friction({}qd, tau_f);\n", context.derivation.dof(),
                        with_parameters ? "params, " : "");
  const symbolic::StraightLineProgram& program = formulations.candidates[choice.index].program;
  if (takes_joint_positions(signature)) {
    SuppliedTrigBody supplied =
        context.writer.body_with_supplied_trig(program, outputs, inputs, ops, symmetric_n);
    body += supplied.body;
    bodies.trig_fill = std::move(supplied.fill);
  } else {
    body += context.writer.body(program, outputs, inputs, ops, symmetric_n);
  }
  if (spec.adds_friction)
    body += fmt::format(
        "  T tau_f[{0}];\n"
        "  friction({1}qd, tau_f);\n"
        "  for (int i = 0; i < {0}; ++i) {2}[i] += tau_f[i];\n",
        context.derivation.dof(), with_parameters ? "params, " : "", outputs.back().name);
  if (!signature.scalar_result.empty())
    body = fmt::format("  T {0}[1];\n{1}  return {0}[0];\n", signature.scalar_result, body);
  return bodies;
}

/// `spec`'s documentation for `robot`: where the robot file places the base in the world, the
/// tool's pose and Jacobians are the world's (symbolic/kinematics.hpp), and the text says so.
std::string documentation(const FunctionSpec& spec, const model::RobotModel& robot) {
  std::string doc = spec.doc;
  if (!robot.base_is_placed()) return doc;
  for (const auto& [base, world] :
       {std::pair<std::string, std::string>{"base frame", "world frame"},
        {"base-frame", "world-frame"}})
    for (size_t at = doc.find(base); at != std::string::npos; at = doc.find(base, at))
      doc.replace(at, base.size(), world);
  return doc;
}

/// The overloads of a function of q: the body on a JointTrig, the array overload that fills one
/// with what the body reads, and under --symbolic-params the two that pass kParams.
std::string overloads_with_joint_trig(const FunctionSpec& spec, const std::string& doc,
                                      bool with_parameters, const FunctionBodies& bodies) {
  const Signature& signature = spec.signature;
  const Signature trig = with_joint_trig(signature);
  const Signature own = with_parameters ? with_parameter_argument(signature) : signature;
  const Signature own_trig = with_parameters ? with_parameter_argument(trig) : trig;
  const std::string result = result_type(signature);
  const std::string ret = signature.scalar_result.empty() ? "" : "return ";
  std::string text = fmt::format(
      "{0}{1}/// `trig`: joint_trig(q) (JointTrig), filled once per state and shared by several "
      "calls.\n"
      "template <class T>\n{2} {3}({4}) {{\n{5}}}\n\n"
      "/// {3} computing the joint sines and cosines it reads.\n"
      "template <class T>\n{2} {3}({6}) {{\n  JointTrig<T> trig;\n{7}  {8}{3}({9});\n}}\n\n",
      doc,
      with_parameters
          ? "/// `params`: the standard parameter vector (kNumParams, see kParamNames).\n"
          : "",
      result, spec.name, parameter_list(own_trig), bodies.body, parameter_list(own),
      *bodies.trig_fill, ret, call_list(own_trig));
  if (!with_parameters) return text;
  for (const Signature* plain : {&signature, &trig})
    text += fmt::format(
        "/// {0} with the robot file's parameters kParams.\n"
        "template <class T>\n{1} {0}({2}) {{\n"
        "  T params[kNumParams];\n  default_parameters(params);\n  {3}{0}(params, {4});\n}}\n\n",
        spec.name, result, parameter_list(*plain), ret, call_list(*plain));
  return text;
}

/// `spec` emitted: the function, and where it takes `params` first, the overload with the
/// original signature that passes the robot file's values.
EmittedFunction emit_function(const FunctionSpec& spec, EmitContext& context,
                              const OpCount& friction_call) {
  EmittedFunction f;
  f.summary.name = spec.name;
  f.summary.signature = spec.signature;
  f.summary.takes_parameters = takes_parameters(spec, context.derivation.parameters());
  const FunctionBodies bodies =
      function_body(spec, context, f.summary.takes_parameters, friction_call, f.summary);
  const std::string& body = bodies.body;
  const Signature& signature = spec.signature;
  const std::string result = result_type(signature);
  const std::string doc = documentation(spec, context.derivation.robot());
  if (bodies.trig_fill) {
    f.summary.takes_joint_trig = true;
    f.text = overloads_with_joint_trig(spec, doc, f.summary.takes_parameters, bodies);
    return f;
  }
  if (!f.summary.takes_parameters) {
    f.text = fmt::format("{}template <class T>\n{} {}({}) {{\n{}}}\n\n", doc, result, spec.name,
                         parameter_list(signature), body);
    return f;
  }
  f.text = fmt::format(
      "{0}/// `params`: the standard parameter vector (kNumParams, see kParamNames).\n"
      "template <class T>\n{1} {2}({3}) {{\n{4}}}\n\n"
      "/// {2} with the robot file's parameters kParams.\n"
      "template <class T>\n{1} {2}({5}) {{\n"
      "  T params[kNumParams];\n  default_parameters(params);\n  {6}{2}(params, {7});\n}}\n\n",
      doc, result, spec.name, parameter_list(with_parameter_argument(signature)), body,
      parameter_list(signature), signature.scalar_result.empty() ? "" : "return ",
      call_list(signature));
  return f;
}

/// JointTrig and joint_trig(q, trig): the sines and cosines every function of q reads, computed
/// once per state.
std::string joint_trig_text(const FunctionWriter& writer) {
  return fmt::format(
      "/// The joint sines and cosines, computed once per state by joint_trig(q, trig) and passed\n"
      "/// in place of q to the JointTrig overload of every function of q, so that a control "
      "cycle\n"
      "/// calling several of them evaluates each sin and cos once. s[i] = sin(q[i]) and c[i] =\n"
      "/// cos(q[i]) for a revolute joint i (0 and 1 for a prismatic one, whose q[i] is read from\n"
      "/// q); past kDof, the coupled joints' angles whose sines are not polynomials in them.\n"
      "constexpr int kNumTrigAngles = {0};\n"
      "template <class T>\nstruct JointTrig {{\n  T q[kDof];\n  T s[kNumTrigAngles];\n"
      "  T c[kNumTrigAngles];\n}};\n\n"
      "/// Fills `trig` at the joint positions q (n): {1} sin and cos calls.\n"
      "template <class T>\nvoid joint_trig(const T* q, JointTrig<T>& trig) {{\n{2}}}\n\n",
      writer.trig_angles(), writer.revolute_angles(), writer.joint_trig_body());
}

/// The functions' texts in table order, with the parameter defaults first under
/// --symbolic-params.
std::string emit_functions(const std::vector<const FunctionSpec*>& wanted, EmitContext& context,
                           const StageObserver& on_stage, GeneratedHeader& out) {
  std::string functions;
  if (context.derivation.parameters().is_symbolic())
    functions +=
        "/// The robot file's parameter values as T (for the overloads without `params`).\n"
        "template <class T>\nvoid default_parameters(T* params) {\n"
        "  for (int k = 0; k < kNumParams; ++k) params[k] = T(kParams[k]);\n}\n\n";
  // One definition of a function's cost, in its `// Total ops:`, the CLI's summary and the
  // report: every operation it executes, the friction() it calls and the n additions of its
  // result included. A function that adds friction starts its count with friction_call.
  OpCount friction_call;
  if (std::any_of(wanted.begin(), wanted.end(), [](const FunctionSpec* spec) {
        return !spec->custom_body && takes_joint_positions(spec->signature);
      }))
    functions += joint_trig_text(context.writer);
  for (const FunctionSpec* spec : wanted) {
    const double derived_before = context.derivation.seconds_derived();
    const auto start = std::chrono::steady_clock::now();
    EmittedFunction f = emit_function(*spec, context, friction_call);
    if (spec->name == kFrictionFunction) {
      friction_call = f.summary.ops;
      friction_call.additions += context.derivation.dof();
    }
    functions += f.text;
    out.functions.push_back(std::move(f.summary));
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() -
        (context.derivation.seconds_derived() - derived_before);
    if (on_stage) on_stage("emit " + spec->name, seconds);
  }
  return functions;
}

}  // namespace

std::vector<Signature> overload_signatures(const FunctionSummary& f) {
  std::vector<Signature> overloads{f.signature};
  if (f.takes_parameters) overloads.push_back(with_parameter_argument(f.signature));
  return overloads;
}

std::vector<Signature> all_overload_signatures(const FunctionSummary& f) {
  std::vector<Signature> overloads = overload_signatures(f);
  if (!f.takes_joint_trig) return overloads;
  for (size_t k = 0, n = overloads.size(); k < n; ++k)
    overloads.push_back(with_joint_trig(overloads[k]));
  return overloads;
}

std::map<std::string, std::string> companion_file_values(const model::RobotModel& robot,
                                                         const GeneratedHeader& header) {
  return {
      {"version", DYNGEN_VERSION},
      {"source", std::filesystem::path(robot.source_file).filename().string()},
      {"sha256", robot.source_sha256},
      {"name", robot.name},
      {"dof", std::to_string(header.dof)},
      {"header", header.file_name},
  };
}

const std::vector<std::string>& function_names() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> names;
    for (const FunctionSpec& spec : function_table()) names.push_back(spec.name);
    return names;
  }();
  return kNames;
}

bool is_kinematic_function(const std::string& name) {
  for (const FunctionSpec& spec : function_table())
    if (spec.name == name) return !spec.needs_mass_properties;
  return false;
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

GeneratedHeader generate_header(symbolic::Derivation& derivation, const EmitOptions& options,
                                const StageObserver& on_stage) {
  const model::RobotModel& robot = derivation.robot();
  const std::vector<const FunctionSpec*> wanted =
      wanted_functions(options, !derivation.chosen_frames().empty(), !robot.loops.empty());
  for (const FunctionSpec* spec : wanted)
    if (spec->needs_mass_properties) model::require_mass_properties(robot, spec->name);
  const FunctionWriter writer(derivation.symbols(), derivation.parameters());
  EmitContext context{derivation, writer};
  GeneratedHeader out;
  out.file_name = robot.name + ".hpp";
  out.dof = derivation.dof();
  std::string functions = emit_functions(wanted, context, on_stage, out);
  functions += model_struct(out.functions, qualified_namespace(robot, options), derivation.dof());
  // The base parameters' names come with any function of the regressor family.
  const bool base_parameters =
      std::any_of(wanted.begin(), wanted.end(), [](const FunctionSpec* spec) {
        return spec->name == "regressor" || spec->name == "base_regressor" ||
               spec->name == "base_parameters";
      });
  out.sizes = extent_sizes(derivation, {});
  if (base_parameters) out.sizes.base_params = derivation.base_parameters().names.size();
  out.has_base_parameters = base_parameters;
  const std::map<std::string, std::string> values{
      {"version", DYNGEN_VERSION},
      {"source", std::filesystem::path(robot.source_file).filename().string()},
      {"sha256", robot.source_sha256},
      {"name", robot.name},
      {"dof", std::to_string(derivation.dof())},
      {"traits",
       traits_text(robot, derivation.coupling()) + "\n" +
           frames_text(robot, derivation.chosen_frames()) + loops_text(robot) +
           parameters_text(derivation.parameters(), robot.is_tree()) +
           (base_parameters ? "\n" + base_parameters_text(derivation.base_parameters(),
                                                          derivation.parameters().has_lengths())
                            : "")},
      {"namespace_open", namespace_lines(qualified_namespace(robot, options)).first},
      {"namespace_close", namespace_lines(qualified_namespace(robot, options)).second},
      {"functions", functions},
      {"model_notes", model_notes_text(robot)},
  };
  const auto start = std::chrono::steady_clock::now();
  out.text = render_template(options.template_directory, "model.hpp.in", values);
  if (on_stage)
    on_stage("render",
             std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return out;
}

}  // namespace dyngen::emit
