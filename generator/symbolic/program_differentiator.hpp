// Exact forward-mode differentiation of straight-line programs (time derivatives, partial
// derivatives with respect to a joint), keeping the derivative structured like the program.
#pragma once

#include <ginac/ginac.h>

#include "symbolic/joint_symbols.hpp"
#include "symbolic/straight_line_program.hpp"

namespace dyngen::symbolic {

/// Forward-mode differentiation of a straight-line program: the derivative of an expression over
/// the program's inputs and temporaries, with given derivatives of the inputs (the "seeds", e.g.
/// ds_k = c_k qd_k for d/dt, or ds_j = c_j for d/dq_j). Derivatives of temporaries are named in
/// the same program, once each, and only where some seed reaches them.
class ProgramDifferentiator {
 public:
  ProgramDifferentiator(StraightLineProgram& program, GiNaC::exmap seeds);
  GiNaC::ex derivative(const GiNaC::ex& expr);

 private:
  GiNaC::ex temporary_derivative(const GiNaC::symbol& temp);

  StraightLineProgram& program_;
  GiNaC::exmap seeds_;
  GiNaC::exmap temp_derivatives_;  // temporary -> its derivative (possibly 0)
};

/// Seeds for d/dq_j (joint j's own variables) and for d/dt (every joint, along qd).
GiNaC::exmap partial_seeds(const SymbolTable& symbols, int joint);
GiNaC::exmap time_seeds(const SymbolTable& symbols);

}  // namespace dyngen::symbolic
