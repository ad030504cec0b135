#include "emit/eigen_adaptor.hpp"

#include <fmt/format.h>

#include <map>
#include <vector>

#include "emit/template_renderer.hpp"

namespace dyngen::emit {

namespace {

std::string matrix_type(const Shape& shape) {
  return fmt::format("Matrix<T, {}, {}>", extent_text(shape.rows), extent_text(shape.cols));
}

/// One wrapper of `f` with `signature` (its own, or the one with `params` first).
std::string wrapper(const FunctionSummary& f, const Signature& signature,
                    const std::string& qualified_namespace) {
  std::vector<const Argument*> outputs;
  for (const Argument& a : signature.arguments)
    if (a.direction == Direction::kOut) outputs.push_back(&a);
  const bool returns_output = signature.scalar_result.empty() && outputs.size() == 1;
  std::string parameters, call;
  for (const Argument& a : signature.arguments) {
    call += (call.empty() ? "" : ", ") + a.name + ".data()";
    if (a.direction == Direction::kIn)
      parameters += fmt::format("{}const {}& {}", parameters.empty() ? "" : ", ",
                                matrix_type(a.shape), a.name);
    else if (!returns_output)
      parameters +=
          fmt::format("{}{}& {}", parameters.empty() ? "" : ", ", matrix_type(a.shape), a.name);
  }
  const std::string target = fmt::format("::{}::{}({})", qualified_namespace, f.name, call);
  if (returns_output) {
    const std::string type = matrix_type(outputs.front()->shape);
    return fmt::format(
        "/// {0}() with Eigen types.\ntemplate <class T>\n{1} {0}({2}) {{\n  {1} {3};\n  {4};\n"
        "  return {3};\n}}\n\n",
        f.name, type, parameters, outputs.front()->name, target);
  }
  return fmt::format(
      "/// {0}() with Eigen types.\ntemplate <class T>\n{1} {0}({2}) {{\n  {3}{4};\n}}\n\n", f.name,
      result_type(signature), parameters, signature.scalar_result.empty() ? "" : "return ", target);
}

}  // namespace

std::string eigen_adaptor_file_name(const model::RobotModel& robot) {
  return robot.name + "_eigen.hpp";
}

std::string generate_eigen_adaptor(const model::RobotModel& robot, const EmitOptions& options,
                                   const GeneratedHeader& header) {
  const std::string qualified = qualified_namespace(robot, options);
  std::string functions;
  for (const FunctionSummary& f : header.functions)
    for (const Signature& signature : overload_signatures(f))
      functions += wrapper(f, signature, qualified);
  std::map<std::string, std::string> values = companion_file_values(robot, header);
  values.insert({
      {"namespace_open", namespace_lines(qualified).first},
      {"namespace_close", namespace_lines(qualified).second},
      {"functions", functions},
  });
  return render_template(options.template_directory, "model_eigen.hpp.in", values);
}

}  // namespace dyngen::emit
