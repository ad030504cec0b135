#include "emit/eigen_adaptor.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

#include "emit/template_renderer.hpp"

namespace dyngen::emit {

namespace {

struct Argument {
  bool input;
  std::string name;
};

std::vector<Argument> arguments_of(const std::string& list) {
  std::vector<Argument> out;
  for (size_t start = 0; start < list.size();) {
    const size_t comma = std::min(list.find(',', start), list.size());
    std::string a = list.substr(start, comma - start);
    a.erase(0, a.find_first_not_of(' '));
    out.push_back({a.rfind("const ", 0) == 0, a.substr(a.rfind(' ') + 1)});
    start = comma + 1;
  }
  return out;
}

/// The Eigen shape of each array the generated functions read or write (their contract).
std::pair<std::string, std::string> shape(const std::string& function, const std::string& array) {
  static const std::map<std::string, std::pair<std::string, std::string>> shapes = {
      {"q", {"kDof", "1"}},
      {"qd", {"kDof", "1"}},
      {"qdd", {"kDof", "1"}},
      {"params", {"kNumParams", "1"}},
      {"pose", {"4", "4"}},
      {"J", {"6", "kDof"}},
      {"out", {"6", "1"}},
      {"B", {"kDof", "kDof"}},
      {"C", {"kDof", "kDof"}},
      {"g", {"kDof", "1"}},
      {"tau_f", {"kDof", "1"}},
      {"tau", {"kDof", "1"}},
      {"c", {"kDof", "1"}},
      {"h", {"kDof", "1"}},
      {"Y", {"kDof", "kNumStandardParams"}},
      {"Yb", {"kDof", "kNumBaseParams"}},
      {"Gamma", {"kDof * kDof * kDof", "1"}},
      {"base", {"kNumBaseParams", "1"}},
  };
  // base_parameters maps the standard vector (no lengths) to the base one.
  if (function == "base_parameters" && array == "params") return {"kNumStandardParams", "1"};
  const auto found = shapes.find(array);
  if (found == shapes.end())
    throw std::logic_error("eigen adaptor: no shape for " + function + "(" + array + ")");
  return found->second;
}

std::string matrix_type(const std::pair<std::string, std::string>& s) {
  return fmt::format("Matrix<T, {}, {}>", s.first, s.second);
}

/// One wrapper of `f`, with `params` first when `with_parameters`.
std::string wrapper(const FunctionSummary& f, const std::string& qualified_namespace,
                    bool with_parameters) {
  std::vector<Argument> arguments = arguments_of(f.arguments);
  if (with_parameters) arguments.insert(arguments.begin(), {true, "params"});
  std::vector<const Argument*> outputs;
  for (const Argument& a : arguments)
    if (!a.input) outputs.push_back(&a);
  const bool returns_output = f.result == "void" && outputs.size() == 1;
  std::string parameters, call;
  for (const Argument& a : arguments) {
    call += (call.empty() ? "" : ", ") + a.name + ".data()";
    if (a.input)
      parameters += fmt::format("{}const {}& {}", parameters.empty() ? "" : ", ",
                                matrix_type(shape(f.name, a.name)), a.name);
    else if (!returns_output)
      parameters += fmt::format("{}{}& {}", parameters.empty() ? "" : ", ",
                                matrix_type(shape(f.name, a.name)), a.name);
  }
  const std::string target = fmt::format("::{}::{}({})", qualified_namespace, f.name, call);
  if (returns_output) {
    const std::string type = matrix_type(shape(f.name, outputs.front()->name));
    return fmt::format(
        "/// {0}() with Eigen types.\ntemplate <class T>\n{1} {0}({2}) {{\n  {1} {3};\n  {4};\n"
        "  return {3};\n}}\n\n",
        f.name, type, parameters, outputs.front()->name, target);
  }
  return fmt::format(
      "/// {0}() with Eigen types.\ntemplate <class T>\n{1} {0}({2}) {{\n  {3}{4};\n}}\n\n", f.name,
      f.result, parameters, f.result == "void" ? "" : "return ", target);
}

}  // namespace

std::string eigen_adaptor_file_name(const model::RobotModel& robot) {
  return robot.name + "_eigen.hpp";
}

std::string generate_eigen_adaptor(const model::RobotModel& robot, const EmitOptions& options,
                                   const GeneratedHeader& header) {
  const std::string qualified = qualified_namespace(robot, options);
  std::string functions;
  for (const FunctionSummary& f : header.functions) {
    functions += wrapper(f, qualified, false);
    if (f.takes_parameters) functions += wrapper(f, qualified, true);
  }
  const std::map<std::string, std::string> values{
      {"version", DYNGEN_VERSION},
      {"source", std::filesystem::path(robot.source_file).filename().string()},
      {"sha256", robot.source_sha256},
      {"name", robot.name},
      {"dof", std::to_string(robot.dof())},
      {"header", header.file_name},
      {"namespace_open", namespace_lines(qualified).first},
      {"namespace_close", namespace_lines(qualified).second},
      {"functions", functions},
  };
  return render_template(options.template_directory, "model_eigen.hpp.in", values);
}

}  // namespace dyngen::emit
