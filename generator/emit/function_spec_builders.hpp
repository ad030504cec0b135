// The small builders the function table's entries are written with (function_table.cpp and the
// files that add groups of entries to it): argument shapes, the defaults of an entry, and the
// formulations of a function computed by one derived program.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "emit/function_table.hpp"

namespace dyngen::emit::entries {

inline Argument in(const std::string& name, Shape shape) { return {name, Direction::kIn, shape}; }
inline Argument out(const std::string& name, Shape shape, bool symmetric = false) {
  return {name, Direction::kOut, shape, symmetric};
}
inline const Shape kJointVector{Extent::kDof};
inline const Shape kJointMatrix{Extent::kDof, Extent::kDof};

/// A program whose outputs are `outputs` (a closed form: no intermediates).
inline symbolic::StraightLineProgram closed_form(std::vector<GiNaC::ex> outputs) {
  symbolic::StraightLineProgram program;
  program.set_outputs(std::move(outputs));
  return program;
}

inline Formulations single(const symbolic::StraightLineProgram& program) {
  return {{{"", program}}, false, ""};
}

/// An entry with the defaults of a function of the dynamics (reads the dynamic parameters,
/// needs mass properties, computed from `formulations`); the table changes what differs.
inline FunctionSpec function(std::string name, std::string doc, Signature signature,
                             std::vector<std::string> program_inputs,
                             std::function<Formulations(EmitContext&)> formulations) {
  FunctionSpec f;
  f.name = std::move(name);
  f.doc = std::move(doc);
  f.signature = std::move(signature);
  f.program_inputs = std::move(program_inputs);
  f.formulations = std::move(formulations);
  return f;
}

/// A function of the kinematics: no mass properties, and `params` only for symbolic lengths.
inline FunctionSpec kinematic(FunctionSpec f) {
  f.parameters = ParameterUse::kLengths;
  f.needs_mass_properties = false;
  return f;
}

/// One that adds friction(qd) to its result.
inline FunctionSpec with_friction(FunctionSpec f) {
  f.adds_friction = true;
  return f;
}

/// A program-less function whose body `custom_body` prints.
inline FunctionSpec custom(FunctionSpec f,
                           std::function<std::string(EmitContext&, OpCount&)> body) {
  f.custom_body = std::move(body);
  return f;
}

template <const symbolic::StraightLineProgram& (symbolic::Derivation::*Program)()>
Formulations derived(EmitContext& c) {
  return single((c.derivation.*Program)());
}

/// q, qd and qdd: the joint-vector inputs of most functions.
struct JointInputs {
  Argument q = in("q", kJointVector), qd = in("qd", kJointVector), qdd = in("qdd", kJointVector);
};

/// The functions a controller or an optimiser calls every cycle (controller_functions.cpp):
/// forward dynamics, the inverse inertia matrix and its factor, the derivatives of the dynamics.
void add_controller_functions(std::vector<FunctionSpec>& table);

}  // namespace dyngen::emit::entries
