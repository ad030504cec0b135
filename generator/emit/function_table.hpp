// The functions a generated header can contain, as data: one FunctionSpec per function, in the
// order they are emitted (name, documentation, typed signature, which parameters it reads, and
// the formulations of it that compete). generate_header (header_emitter.cpp) runs one loop over
// this table; adding a function to every header is adding an entry here.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "emit/cpp_printer.hpp"
#include "emit/function_writer.hpp"
#include "emit/signature.hpp"
#include "symbolic/derivation.hpp"
#include "symbolic/straight_line_program.hpp"

namespace dyngen::emit {

/// Which dynamic parameters a function reads, and so whether it takes `params` first (with an
/// overload that passes the robot file's values) under --symbolic-params.
enum class ParameterUse {
  kLengths,   ///< only the lengths the robot file marks as symbols (kinematics, regressors)
  kDynamic,   ///< the dynamic parameters: `params` whenever they are symbols
  kArgument,  ///< the standard parameter vector is its own argument, in every mode
  kNone,      ///< none (mass_matrix_solve works on another function's results)
};

/// One way of computing a function, as a program whose outputs fill its output arrays in turn.
struct Formulation {
  std::string name;
  symbolic::StraightLineProgram program;
};

/// What a function can be computed from.
struct Formulations {
  std::vector<Formulation> candidates;
  /// Costed: the cheapest candidate is emitted and the choice recorded in the header, the CLI's
  /// summary and the report (also when only one is left, as `note` then says why).
  bool costed = false;
  std::string note;
};

/// What a function's entry is given to build its formulations or its body.
struct EmitContext {
  symbolic::Derivation& derivation;
  const FunctionWriter& writer;
};

struct FunctionSpec {
  std::string name;
  std::string doc;  ///< "/// ...\n" lines
  Signature signature;
  ParameterUse parameters = ParameterUse::kDynamic;
  /// Needs masses and inertias (a kinematics-only robot file cannot give the function).
  bool needs_mass_properties = true;
  /// About the chosen named frames (Derivation::chosen_frames): emitted only when there are some.
  bool needs_frames = false;
  /// Only for a robot with loop closures (model::RobotModel::loops).
  bool needs_loops = false;
  /// Emitted only when asked for by name or by its option (christoffel_symbols: --christoffel).
  bool on_request_only = false;
  /// Adds friction(qd) to its last output (the friction entry must come before it).
  bool adds_friction = false;
  /// Calls friction(qd) first, into a local tau_f that its program reads as the symbols
  /// tau_f[i] (forward dynamics subtracts it from tau).
  bool reads_friction = false;
  /// The inputs its program reads; one the chosen program does not read gets a (void) cast.
  std::vector<std::string> program_inputs;
  /// Its formulations; or, for a function that is not a program (friction, base_parameters),
  /// `custom_body` prints the whole body and adds its cost to the OpCount.
  std::function<Formulations(EmitContext&)> formulations;
  std::function<std::string(EmitContext&, OpCount&)> custom_body;
};

/// The function that the entries with `adds_friction` call (emitted whenever one of them is).
inline constexpr const char* kFrictionFunction = "friction";

/// Every function the generator can emit, in the order it emits them.
const std::vector<FunctionSpec>& function_table();

}  // namespace dyngen::emit
