// Turns a robot model into the generated header: derives every quantity symbolically, prints it
// as straight-line C++ and fills templates/model.hpp.in.
#pragma once

#include <functional>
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
};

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

struct GeneratedHeader {
  std::string file_name;  ///< <robot name>.hpp
  std::string text;
  std::vector<FunctionSummary> functions;
  symbolic::BaseParameters base_parameters;  ///< for the report
};

/// Called once per finished stage with its name and wall-clock seconds.
using StageObserver = std::function<void(const std::string& stage, double seconds)>;

GeneratedHeader generate_header(const model::RobotModel& robot, const EmitOptions& options,
                                const StageObserver& on_stage);

}  // namespace dyngen::emit
