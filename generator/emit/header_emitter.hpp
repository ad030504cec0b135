// Turns a robot model into the generated header: derives every quantity symbolically, prints it
// as straight-line C++ and fills templates/model.hpp.in.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "emit/cpp_printer.hpp"
#include "model/robot_model.hpp"
#include "symbolic/base_parameters.hpp"

namespace dyngen::emit {

struct EmitOptions {
  std::string template_directory;
  /// Keep the standard dynamic parameters as symbols read from a `params` array argument (each
  /// function that depends on them also gets an overload that uses the robot file's kParams).
  bool symbolic_parameters = false;
  /// Also emit christoffel_symbols(q, Gamma).
  bool christoffel = false;
  /// The C++ namespace of the generated code, e.g. "acme::arm" (empty: dyngen_models::<name>).
  std::string cpp_namespace;
  /// Only these functions (names from function_names(); empty: all of them). Functions that a
  /// chosen one calls (friction) are emitted with it.
  std::vector<std::string> functions;
};

/// Every function the generator can emit, in the order it emits them.
const std::vector<std::string>& function_names();

/// The functions that need no mass properties (all a kinematics-only robot file can give).
bool is_kinematic_function(const std::string& name);

/// The namespace the generated code of `robot` lives in under `options`.
std::string qualified_namespace(const model::RobotModel& robot, const EmitOptions& options);

/// "namespace a {\nnamespace b {\n" and "}  // namespace b\n}  // namespace a\n" for "a::b"
/// (one namespace per line: the generated code is also C++11).
std::pair<std::string, std::string> namespace_lines(const std::string& qualified);

struct FunctionSummary {
  std::string name;
  OpCount ops;
  /// Where candidates competed: the chosen formulation and the others with their op counts.
  std::string formulation;
  std::vector<std::pair<std::string, long>> alternatives;
  /// The signature as emitted: "const T* q, T* B", the result type, and whether an overload
  /// taking `const T* params` first exists (--symbolic-params).
  std::string arguments;
  std::string result = "void";
  bool takes_parameters = false;
};

/// The parameter lists of `f` as emitted: its own, then "const T* params, ..." where the
/// --symbolic-params overload exists.
std::vector<std::string> overload_arguments(const FunctionSummary& f);

struct GeneratedHeader {
  std::string file_name;  ///< <robot name>.hpp
  std::string text;
  std::vector<FunctionSummary> functions;
  /// For the report; none when --functions left out the regressor family (not derived).
  std::optional<symbolic::BaseParameters> base_parameters;
};

/// Called once per finished stage with its name and wall-clock seconds.
using StageObserver = std::function<void(const std::string& stage, double seconds)>;

GeneratedHeader generate_header(const model::RobotModel& robot, const EmitOptions& options,
                                const StageObserver& on_stage);

}  // namespace dyngen::emit
