#include "emit/python_module_emitter.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <utility>
#include <vector>

#include "emit/function_table.hpp"
#include "emit/template_renderer.hpp"

namespace dyngen::emit {

namespace {

/// One extent of an argument as NumPy sees it: its length as a C++ expression of the binding
/// (a constant of the header) and its value in this header (for the docstrings).
struct PythonExtent {
  std::string expression;
  std::size_t value;
};

PythonExtent python_extent(Extent extent, const ExtentSizes& sizes) {
  const std::size_t value = extent_value(extent, sizes);
  switch (extent) {
    case Extent::kOne:
    case Extent::kFour:
    case Extent::kSix:
      return {std::to_string(value), value};
    default:
      return {"model::" + extent_text(extent), value};
  }
}

/// The NumPy shape of an argument: the header's flat arrays given the axes they stack, so that
/// the frames' poses are (F, 4, 4), their Jacobians (F, 6, n), the Christoffel symbols (n, n, n).
std::vector<PythonExtent> python_shape(const Shape& shape, const ExtentSizes& sizes) {
  const PythonExtent frames{"model::kNumFrames", sizes.frames};
  std::vector<PythonExtent> extents;
  switch (shape.rows) {
    case Extent::kDofCubed:
      extents.assign(3, python_extent(Extent::kDof, sizes));
      break;
    case Extent::kFramePoseRows:
      extents = {frames, python_extent(Extent::kFour, sizes)};
      break;
    case Extent::kFrameTwistRows:
      extents = {frames, python_extent(Extent::kSix, sizes)};
      break;
    default:
      extents = {python_extent(shape.rows, sizes)};
  }
  if (shape.cols != Extent::kOne) extents.push_back(python_extent(shape.cols, sizes));
  return extents;
}

/// `dp::vector("q", model::kDof)`: the ArrayShape of one argument in the binding.
std::string shape_expression(const std::string& name, const std::vector<PythonExtent>& extents) {
  static const char* const kBuilders[] = {"scalar", "vector", "matrix", "array3"};
  std::string text = fmt::format("dp::{}(\"{}\"", kBuilders[extents.size()], name);
  for (const PythonExtent& e : extents) text += ", " + e.expression;
  return text + ")";
}

/// "(7,)", "(4, 4)", "()".
std::string shape_doc(const std::vector<PythonExtent>& extents) {
  std::string text = "(";
  for (size_t k = 0; k < extents.size(); ++k)
    text += (k ? ", " : "") + std::to_string(extents[k].value);
  return text + (extents.size() == 1 ? ",)" : ")");
}

/// The header's constants as the module's attributes name them, longest first (kNumParams
/// before kParams).
const std::vector<std::pair<std::string, std::string>>& python_names() {
  static const std::vector<std::pair<std::string, std::string>> kNames = {
      {"kNumStandardParams", "num_standard_params"},
      {"kNumBaseParams", "num_base_params"},
      {"kBaseParamNames", "base_param_names"},
      {"kNumParams", "num_params"},
      {"kParamNames", "param_names"},
      {"kParams", "params"}};
  return kNames;
}

/// The function table's documentation of `name` without its comment markers, the header's
/// constants named as the module's attributes.
std::string table_doc(const std::string& name) {
  for (const FunctionSpec& spec : function_table()) {
    if (spec.name != name) continue;
    std::string doc = spec.doc;
    for (size_t at = 0; (at = doc.find("/// ", at)) != std::string::npos;) doc.erase(at, 4);
    for (const auto& [cpp, python] : python_names())
      for (size_t at = 0; (at = doc.find(cpp, at)) != std::string::npos; at += python.size())
        doc.replace(at, cpp.size(), python);
    while (!doc.empty() && doc.back() == '\n') doc.pop_back();
    return doc;
  }
  return "";
}

/// One overload of a function as the module binds it: what the binding and the stub print.
struct PythonOverload {
  std::string name;
  std::vector<std::string> inputs, outputs;              ///< argument names, C++ order
  std::vector<std::string> input_shapes, output_shapes;  ///< dp::vector("q", model::kDof), ...
  std::string kernel_call;  ///< the statement that calls the header (`in[0]`, `out[0]`, ...)
  std::string doc;
  bool scalar_result = false;
};

PythonOverload python_overload(const FunctionSummary& f, const Signature& signature,
                               const ExtentSizes& sizes) {
  PythonOverload o;
  o.name = f.name;
  std::vector<std::string> call;
  std::string shapes_doc;
  int in = 0, out = 0;
  for (const Argument& a : signature.arguments) {
    const std::vector<PythonExtent> extents = python_shape(a.shape, sizes);
    const bool is_input = a.direction == Direction::kIn;
    (is_input ? o.input_shapes : o.output_shapes).push_back(shape_expression(a.name, extents));
    (is_input ? o.inputs : o.outputs).push_back(a.name);
    call.push_back(is_input ? fmt::format("in[{}]", in++) : fmt::format("out[{}]", out++));
    shapes_doc +=
        fmt::format("{}{} {}", shapes_doc.empty() ? "" : ", ", a.name, shape_doc(extents));
  }
  o.kernel_call = fmt::format("model::{}({})", f.name, fmt::join(call, ", "));
  if (!signature.scalar_result.empty()) {
    o.scalar_result = true;
    o.output_shapes.push_back(shape_expression(signature.scalar_result, {}));
    o.outputs.push_back(signature.scalar_result);
    shapes_doc += fmt::format(", {} () (a float)", signature.scalar_result);
    o.kernel_call = fmt::format("out[{}][0] = {}", out, o.kernel_call);
  }
  const std::string result =
      o.outputs.size() == 1 ? o.outputs.front() : fmt::format("({})", fmt::join(o.outputs, ", "));
  o.doc = fmt::format("{}({}) -> {}\n\n{}\n\nShapes for one state: {}.", f.name,
                      fmt::join(o.inputs, ", "), result, table_doc(f.name), shapes_doc);
  if (signature.arguments.front().name == "params")
    o.doc += "\nparams: the parameter vector (param_names; params holds the robot file's values).";
  o.doc +=
      "\nAny input may be a stack of N states, (N, ...), the others shared by all of them;\n"
      "the outputs are then stacked too.";
  return o;
}

/// The overload's define() call in PYBIND11_MODULE.
std::string define_call(const PythonOverload& o) {
  return fmt::format(
      "  dp::define(m,\n"
      "             dp::FunctionShape<{}, {}>{{\"{}\", R\"doc({}\n)doc\",\n"
      "                                  dp::shapes({}),\n"
      "                                  dp::shapes({})}},\n"
      "             [](const double* const* in, double* const* out) {{ {}; }});\n",
      o.inputs.size(), o.outputs.size(), o.name, o.doc, fmt::join(o.input_shapes, ", "),
      fmt::join(o.output_shapes, ", "), o.kernel_call);  // (the doc's last \n: a blank line
                                                         // between overloads in help())
}

/// The overload's `def` in the stub (with @overload where the function has two).
std::string stub_definition(const PythonOverload& o, bool overloaded) {
  std::vector<std::string> parameters;
  for (const std::string& input : o.inputs) parameters.push_back(input + ": _ArrayLike");
  std::string result = "_NDArray";
  if (o.scalar_result) result = "Union[np.float64, _NDArray]";  // one state, or a stack
  if (o.outputs.size() > 1)
    result =
        "Tuple[" +
        fmt::format("{}", fmt::join(std::vector<std::string>(o.outputs.size(), "_NDArray"), ", ")) +
        "]";
  std::string doc;
  for (size_t at = 0, next; at < o.doc.size(); at = next + 1) {
    next = o.doc.find('\n', at);
    if (next == std::string::npos) next = o.doc.size();
    const std::string line = o.doc.substr(at, next - at);
    doc += (line.empty() ? "" : "    " + line) + "\n";
  }
  return fmt::format("{}def {}({}) -> {}:\n    r\"\"\"\n{}    \"\"\"\n\n",
                     overloaded ? "@overload\n" : "", o.name, fmt::join(parameters, ", "), result,
                     doc);
}

/// The header's optional constants: their module attributes, and their stub declarations.
struct OptionalMetadata {
  std::string binding, stub;
};

OptionalMetadata optional_metadata(const model::RobotModel& robot, const GeneratedHeader& header) {
  OptionalMetadata m;
  if (header.has_base_parameters) {
    m.binding +=
        "  m.attr(\"num_base_params\") = model::kNumBaseParams;\n"
        "  m.attr(\"base_param_names\") = dp::names(model::kBaseParamNames, "
        "model::kNumBaseParams);\n";
    m.stub += "num_base_params: int\nbase_param_names: Tuple[str, ...]\n";
  }
  // kBaseParametersFollowLengths: with marked lengths (parameters past the standard ones).
  if (header.has_base_parameters && header.sizes.params > header.sizes.standard_params) {
    m.binding +=
        "  m.attr(\"base_parameters_follow_lengths\") = "
        "py::bool_(model::kBaseParametersFollowLengths);\n";
    m.stub += "base_parameters_follow_lengths: bool\n";
  }
  if (header.sizes.frames > 0) {
    m.binding +=
        "  m.attr(\"frame_names\") = dp::names(model::kFrameNames, model::kNumFrames);\n"
        "  m.attr(\"frame_link\") = dp::integers(model::kFrameLink, model::kNumFrames);\n";
    m.stub += "frame_names: Tuple[str, ...]\nframe_link: Tuple[int, ...]\n";
  }
  if (!robot.loops.empty()) {
    m.binding +=
        "  m.attr(\"loop_names\") = dp::names(model::kLoopNames, model::kNumLoops);\n"
        "  m.attr(\"loop_row_counts\") = dp::integers(model::kLoopRowCounts, model::kNumLoops);\n"
        "  m.attr(\"actuated\") = dp::integers(model::kActuated, model::kNumActuated);\n";
    m.stub +=
        "loop_names: Tuple[str, ...]\nloop_row_counts: Tuple[int, ...]\n"
        "actuated: Tuple[int, ...]\n";
  }
  if (robot.is_coupled()) {
    m.binding +=
        "  m.attr(\"tree_joint_names\") = dp::names(model::kTreeJointNames, "
        "model::kNumTreeJoints);\n"
        "  m.attr(\"tree_parent\") = dp::integers(model::kTreeParent, model::kNumTreeJoints);\n"
        "  m.attr(\"coupling\") = dp::constant_array(model::kCoupling, model::kNumTreeJoints * "
        "model::kDof).attr(\"reshape\")(model::kNumTreeJoints, model::kDof);\n"
        "  m.attr(\"coupling_offset\") = dp::constant_array(model::kCouplingOffset, "
        "model::kNumTreeJoints);\n";
    m.stub +=
        "tree_joint_names: Tuple[str, ...]\ntree_parent: Tuple[int, ...]\ncoupling: NDArray\n"
        "coupling_offset: _NDArray\n";
  }
  return m;
}

/// The runtime's algorithms the header's functions support (each needs some of them).
struct ModuleAlgorithms {
  bool simulation = false, identification = false, manipulability = false,
       dynamic_manipulability = false;
};

ModuleAlgorithms module_algorithms(const model::RobotModel& robot, const GeneratedHeader& header) {
  const auto has = [&](const char* name) {
    return std::any_of(header.functions.begin(), header.functions.end(),
                       [&](const FunctionSummary& f) { return f.name == name; });
  };
  ModuleAlgorithms a;
  // The unconstrained forward dynamics of a robot with loop closures is its open tree's.
  a.simulation = has("mass_matrix") && has("nonlinear_effects") && has("jacobian") &&
                 has("kinetic_energy") && has("potential_energy") && robot.loops.empty();
  a.identification = has("base_regressor");
  a.manipulability = has("jacobian");
  a.dynamic_manipulability = a.manipulability && has("mass_matrix") && has("gravity");
  return a;
}

/// The calls in PYBIND11_MODULE that add them (dyngen/python/simulation.hpp, ...).
std::string algorithm_bindings(const ModuleAlgorithms& a) {
  std::string text;
  if (a.simulation) text += "  dp::add_simulation<model::Model>(m);\n";
  if (a.identification)
    text +=
        "  dp::add_identification(\n"
        "      m,\n"
        "      [](const double* q, const double* qd, const double* qdd, double* Yb) {\n"
        "        model::base_regressor(q, qd, qdd, Yb);\n"
        "      },\n"
        "      model::kNumBaseParams, dp::joint_range<model::Model>());\n";
  if (a.manipulability)
    text += fmt::format("  dp::add_manipulability<model::Model, {}>(m);\n",
                        a.dynamic_manipulability ? "true" : "false");
  return text.empty() ? "  // (no runtime algorithms: the header has none of the functions they "
                        "need)\n"
                      : text;
}

/// A stub class of read-only attributes (pybind11's def_readonly and def_property_readonly):
/// `members` as "name: type" pairs, then any methods' text.
std::string stub_class(const std::string& name, const std::string& doc,
                       const std::vector<std::pair<std::string, std::string>>& members,
                       const std::string& methods = "") {
  std::string text = fmt::format("class {}:\n    \"\"\"{}\"\"\"\n", name, doc);
  for (const auto& [member, type] : members)
    text += fmt::format("    @property\n    def {}(self) -> {}: ...\n", member, type);
  return text + methods + "\n";
}

/// Their declarations in the stub, as those files define them (python/test_stubs.py checks
/// that the names and parameters agree with the module).
std::string algorithm_stubs(const ModuleAlgorithms& a) {
  std::string text;
  if (a.simulation)
    text += stub_class("Trajectory", "A simulated trajectory (simulate()): K + 1 samples.",
                       {{"t", "_NDArray"},
                        {"q", "_NDArray"},
                        {"qd", "_NDArray"},
                        {"tau", "_NDArray"},
                        {"energy", "_NDArray"}}) +
            "def simulate(q0: _ArrayLike, qd0: _ArrayLike, duration: float, step: float,\n"
            "             torque: Union[None, _ArrayLike,\n"
            "                           Callable[[float, _NDArray, _NDArray], _ArrayLike]] = "
            "None,\n"
            "             integrator: str = \"rk4\") -> Trajectory:\n"
            "    \"\"\"RK4 or semi-implicit Euler over the forward dynamics "
            "(help(simulate)).\"\"\"\n\n";
  if (a.identification)
    text +=
        stub_class("IdentificationResult",
                   "The least-squares estimate of identify() and its statistics.",
                   {{"parameters", "_NDArray"},
                    {"standard_deviation", "_NDArray"},
                    {"condition_number", "float"},
                    {"residual_norm", "float"},
                    {"sigma", "float"}}) +
        "def identify(W: _ArrayLike, tau: _ArrayLike) -> IdentificationResult:\n"
        "    \"\"\"Least squares W pi = tau by a rank-revealing QR (help(identify)).\"\"\"\n\n"
        "def condition_number(W: _ArrayLike) -> float:\n"
        "    \"\"\"sigma_max / sigma_min of W.\"\"\"\n\n" +
        stub_class("FourierTrajectory", "A finite Fourier series per joint (Swevers et al., 1997).",
                   {{"base_frequency", "float"},
                    {"offset", "_NDArray"},
                    {"a", "_NDArray"},
                    {"b", "_NDArray"},
                    {"period", "float"}},
                   "    def __init__(self, base_frequency: float, offset: _ArrayLike,\n"
                   "                 a: _ArrayLike, b: _ArrayLike) -> None: ...\n"
                   "    def evaluate(self, t: _ArrayLike) -> Tuple[_NDArray, _NDArray, "
                   "_NDArray]: ...\n") +
        "def optimize_excitation(harmonics: int = 5, base_frequency: float = 0.5,\n"
        "                        samples: int = 200, iterations: int = 200, seed: int = 1,\n"
        "                        margin: float = 0.05) -> FourierTrajectory:\n"
        "    \"\"\"An exciting trajectory inside the limits (help(optimize_excitation)).\"\"\"\n\n";
  if (a.manipulability) {
    text +=
        stub_class("Ellipsoid", "centre + sum_i s_i semi_axes[i] axes[:, i] with sum_i s_i^2 = 1.",
                   {{"centre", "_NDArray"},
                    {"axes", "_NDArray"},
                    {"semi_axes", "_NDArray"},
                    {"shape", "Optional[_NDArray]"}}) +
        "def manipulability(q: _ArrayLike, task: str = \"full\") -> Union[float, _NDArray]:\n"
        "    \"\"\"sqrt(det(J J^T)) of the task's rows of J, one state or a stack.\"\"\"\n\n"
        "def velocity_ellipsoid(q: _ArrayLike, task: str = \"position\") -> Ellipsoid:\n"
        "    \"\"\"The task velocities of unit joint-velocity norm.\"\"\"\n\n"
        "def force_ellipsoid(q: _ArrayLike, task: str = \"position\") -> Ellipsoid:\n"
        "    \"\"\"The task forces of unit joint-torque norm.\"\"\"\n\n";
    if (a.dynamic_manipulability)
      text +=
          "def dynamic_manipulability_ellipsoid(q: _ArrayLike,\n"
          "                                     task: str = \"position\") -> Ellipsoid:\n"
          "    \"\"\"The task accelerations reachable with unit-norm torques at qd = 0.\"\"\"\n\n";
  }
  return text;
}

/// The `from typing import ...` line of a stub: the names its text uses.
std::string typing_imports(const std::string& text) {
  std::vector<std::string> used;
  for (const char* name : {"Callable", "Dict", "List", "Optional", "Tuple", "Union"})
    if (text.find(std::string(name) + "[") != std::string::npos) used.emplace_back(name);
  if (text.find("@overload") != std::string::npos) used.emplace_back("overload");
  return fmt::format("from typing import {}\n", fmt::join(used, ", "));
}

/// Every overload of every function of the header, in the header's order.
std::vector<std::pair<PythonOverload, bool>> python_overloads(const GeneratedHeader& header) {
  std::vector<std::pair<PythonOverload, bool>> overloads;
  for (const FunctionSummary& f : header.functions) {
    const std::vector<Signature> signatures = overload_signatures(f);
    for (const Signature& signature : signatures)
      overloads.emplace_back(python_overload(f, signature, header.sizes), signatures.size() > 1);
  }
  return overloads;
}

}  // namespace

std::string python_module_file_name(const model::RobotModel& robot) {
  return robot.name + "_python.cpp";
}

std::string python_stub_file_name(const model::RobotModel& robot) { return robot.name + ".pyi"; }

std::string generate_python_module(const model::RobotModel& robot, const EmitOptions& options,
                                   const GeneratedHeader& header) {
  std::string functions;
  for (const auto& [overload, overloaded] : python_overloads(header))
    functions += define_call(overload);
  std::map<std::string, std::string> values = companion_file_values(robot, header);
  values.insert({
      {"namespace", qualified_namespace(robot, options)},
      {"symbolic_params", options.symbolic_parameters ? "true" : "false"},
      {"metadata", optional_metadata(robot, header).binding},
      {"functions", functions},
      {"algorithms", algorithm_bindings(module_algorithms(robot, header))},
  });
  return render_template(options.template_directory, "model_python.cpp.in", values);
}

std::string generate_python_stub(const model::RobotModel& robot, const EmitOptions& options,
                                 const GeneratedHeader& header) {
  std::string functions;
  for (const auto& [overload, overloaded] : python_overloads(header))
    functions += stub_definition(overload, overloaded);
  const std::string metadata = optional_metadata(robot, header).stub;
  const std::string algorithms = algorithm_stubs(module_algorithms(robot, header));
  std::map<std::string, std::string> values = companion_file_values(robot, header);
  values.insert({
      // Dict, List and Tuple: the template's own declarations (function_shapes).
      {"typing_imports", typing_imports("Dict[ List[ Tuple[ " + metadata + functions + algorithms)},
      {"metadata", metadata},
      {"functions", functions},
      {"algorithms", algorithms},
  });
  return render_template(options.template_directory, "model_python.pyi.in", values);
}

}  // namespace dyngen::emit
