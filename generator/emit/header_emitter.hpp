// Turns a robot's derivation into the generated header: emits the functions of the function
// table (function_table.hpp) as straight-line C++ and fills templates/model.hpp.in.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "emit/cpp_printer.hpp"
#include "emit/signature.hpp"
#include "model/robot_model.hpp"
#include "symbolic/derivation.hpp"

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
  /// The signature as emitted, and whether an overload taking `const T* params` first exists
  /// (--symbolic-params).
  Signature signature;
  bool takes_parameters = false;
  /// Whether it also has the overloads taking `const JointTrig<T>& trig` in place of q.
  bool takes_joint_trig = false;
};

/// The array signatures of `f` as emitted: its own, then the one with `params` first where the
/// --symbolic-params overload exists.
std::vector<Signature> overload_signatures(const FunctionSummary& f);
/// Those, then their JointTrig versions where `f` has them.
std::vector<Signature> all_overload_signatures(const FunctionSummary& f);

struct GeneratedHeader {
  std::string file_name;  ///< <robot name>.hpp
  std::string text;
  int dof = 0;  ///< kDof: the model's coordinates (a coupled robot's independent joints)
  std::vector<FunctionSummary> functions;
  /// The sizes its extents stand for (base_params 0 unless it has the base parameters).
  ExtentSizes sizes;
  /// Whether it declares kBaseParamNames (it has a function of the regressor family).
  bool has_base_parameters = false;
};

/// The template values that every file generated next to `header` (the Eigen adaptor, the
/// Python module) names its origin with: version, source, sha256, name, dof and header.
std::map<std::string, std::string> companion_file_values(const model::RobotModel& robot,
                                                         const GeneratedHeader& header);

/// Called once per finished stage with its name and wall-clock seconds.
using StageObserver = std::function<void(const std::string& stage, double seconds)>;

/// The header of `derivation`'s robot: every function of function_table() that `options` asks
/// for, each in its cheapest formulation. `on_stage` gets each function's emission time (the
/// derivations it triggers are reported by the derivation's own observer, not counted here).
GeneratedHeader generate_header(symbolic::Derivation& derivation, const EmitOptions& options,
                                const StageObserver& on_stage);

}  // namespace dyngen::emit
