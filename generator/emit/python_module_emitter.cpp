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

/// One overload's define() call: its shapes, docstring and the kernel that calls the header.
std::string define_call(const FunctionSummary& f, const Signature& signature,
                        const ExtentSizes& sizes) {
  std::vector<std::string> inputs, outputs, input_names, output_names, call;
  std::string shapes_doc;
  int in = 0, out = 0;
  for (const Argument& a : signature.arguments) {
    const std::vector<PythonExtent> extents = python_shape(a.shape, sizes);
    const bool is_input = a.direction == Direction::kIn;
    (is_input ? inputs : outputs).push_back(shape_expression(a.name, extents));
    (is_input ? input_names : output_names).push_back(a.name);
    call.push_back(is_input ? fmt::format("in[{}]", in++) : fmt::format("out[{}]", out++));
    shapes_doc +=
        fmt::format("{}{} {}", shapes_doc.empty() ? "" : ", ", a.name, shape_doc(extents));
  }
  std::string kernel_call = fmt::format("model::{}({})", f.name, fmt::join(call, ", "));
  if (!signature.scalar_result.empty()) {
    outputs.push_back(shape_expression(signature.scalar_result, {}));
    output_names.push_back(signature.scalar_result);
    shapes_doc += fmt::format(", {} () (a float)", signature.scalar_result);
    kernel_call = fmt::format("out[{}][0] = {}", out, kernel_call);
  }
  const std::string result = output_names.size() == 1
                                 ? output_names.front()
                                 : fmt::format("({})", fmt::join(output_names, ", "));
  std::string doc =
      fmt::format("{}({}) -> {}\n\n{}\n\nShapes for one state: {}.", f.name,
                  fmt::join(input_names, ", "), result, table_doc(f.name), shapes_doc);
  if (signature.arguments.front().name == "params")
    doc += "\nparams: the parameter vector (param_names; params holds the robot file's values).";
  doc +=
      "\nAny input may be a stack of N states, (N, ...), the others shared by all of them;\n"
      "the outputs are then stacked too.\n";  // (a blank line between overloads)
  return fmt::format(
      "  dp::define(m,\n"
      "             dp::FunctionShape<{}, {}>{{\"{}\", R\"doc({})doc\",\n"
      "                                  dp::shapes({}),\n"
      "                                  dp::shapes({})}},\n"
      "             [](const double* const* in, double* const* out) {{ {}; }});\n",
      inputs.size(), outputs.size(), f.name, doc, fmt::join(inputs, ", "), fmt::join(outputs, ", "),
      kernel_call);
}

/// The module attributes of the header's optional constants.
std::string optional_metadata(const GeneratedHeader& header) {
  std::string text;
  if (header.has_base_parameters)
    text +=
        "  m.attr(\"num_base_params\") = model::kNumBaseParams;\n"
        "  m.attr(\"base_param_names\") = dp::names(model::kBaseParamNames, "
        "model::kNumBaseParams);\n";
  if (header.has_base_parameter_formulas)
    text +=
        "  m.attr(\"base_parameters_follow_lengths\") = "
        "py::bool_(model::kBaseParametersFollowLengths);\n";
  if (header.has_frames)
    text +=
        "  m.attr(\"frame_names\") = dp::names(model::kFrameNames, model::kNumFrames);\n"
        "  m.attr(\"frame_link\") = dp::integers(model::kFrameLink, model::kNumFrames);\n";
  if (header.has_loops)
    text +=
        "  m.attr(\"loop_names\") = dp::names(model::kLoopNames, model::kNumLoops);\n"
        "  m.attr(\"loop_row_counts\") = dp::integers(model::kLoopRowCounts, model::kNumLoops);\n"
        "  m.attr(\"actuated\") = dp::integers(model::kActuated, model::kNumActuated);\n";
  if (header.has_coupling)
    text +=
        "  m.attr(\"tree_joint_names\") = dp::names(model::kTreeJointNames, "
        "model::kNumTreeJoints);\n"
        "  m.attr(\"tree_parent\") = dp::integers(model::kTreeParent, model::kNumTreeJoints);\n"
        "  m.attr(\"coupling\") = dp::constant_array(model::kCoupling, model::kNumTreeJoints * "
        "model::kDof).attr(\"reshape\")(model::kNumTreeJoints, model::kDof);\n"
        "  m.attr(\"coupling_offset\") = dp::constant_array(model::kCouplingOffset, "
        "model::kNumTreeJoints);\n";
  return text;
}

/// The runtime's algorithms the header's functions support (each needs some of them).
std::string algorithms(const GeneratedHeader& header) {
  const auto has = [&](const char* name) {
    return std::any_of(header.functions.begin(), header.functions.end(),
                       [&](const FunctionSummary& f) { return f.name == name; });
  };
  std::string text;
  // The unconstrained forward dynamics of a robot with loop closures is its open tree's.
  if (has("mass_matrix") && has("nonlinear_effects") && has("jacobian") && has("kinetic_energy") &&
      has("potential_energy") && !header.has_loops)
    text += "  dp::add_simulation<model::Model>(m);\n";
  if (has("base_regressor"))
    text +=
        "  dp::add_identification(\n"
        "      m,\n"
        "      [](const double* q, const double* qd, const double* qdd, double* Yb) {\n"
        "        model::base_regressor(q, qd, qdd, Yb);\n"
        "      },\n"
        "      model::kNumBaseParams, dp::joint_range<model::Model>());\n";
  if (has("jacobian"))
    text += fmt::format("  dp::add_manipulability<model::Model, {}>(m);\n",
                        has("mass_matrix") && has("gravity") ? "true" : "false");
  return text.empty() ? "  // (no runtime algorithms: the header has none of the functions they "
                        "need)\n"
                      : text;
}

}  // namespace

std::string python_module_file_name(const model::RobotModel& robot) {
  return robot.name + "_python.cpp";
}

std::string generate_python_module(const model::RobotModel& robot, const EmitOptions& options,
                                   const GeneratedHeader& header) {
  std::string functions;
  for (const FunctionSummary& f : header.functions)
    for (const Signature& signature : overload_signatures(f))
      functions += define_call(f, signature, header.sizes);
  std::map<std::string, std::string> values = companion_file_values(robot, header);
  values.insert({
      {"namespace", qualified_namespace(robot, options)},
      {"symbolic_params", header.symbolic_parameters ? "true" : "false"},
      {"metadata", optional_metadata(header)},
      {"functions", functions},
      {"algorithms", algorithms(header)},
  });
  return render_template(options.template_directory, "model_python.cpp.in", values);
}

}  // namespace dyngen::emit
