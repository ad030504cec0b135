// Straight-line code as exact expressions: named intermediates t0, t1, ... (each defined once,
// in order, over the inputs and earlier intermediates) and numbered outputs. Naming a quantity
// instead of expanding it is what keeps chained products (forward kinematics, Jacobians, the
// Christoffel sums) from swelling.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <vector>

#include "symbolic/symbol_names.hpp"

namespace dyngen::symbolic {

struct Assignment {
  GiNaC::symbol name;
  GiNaC::ex value;
};

class StraightLineProgram {
 public:
  explicit StraightLineProgram(std::string temp_prefix = symbol_names::kTemporary)
      : prefix_(std::move(temp_prefix)) {}

  /// Returns `value` itself when it is a number or a symbol; otherwise a temporary defined as
  /// `value` (the same expression defined twice gives the same temporary).
  GiNaC::ex define(const GiNaC::ex& value);

  void set_outputs(std::vector<GiNaC::ex> outputs) { outputs_ = std::move(outputs); }

  /// Appends `name = value` as given (for passes that rewrite a program, keeping its names).
  void append(const GiNaC::symbol& name, const GiNaC::ex& value);

  /// Set by share_common_products(), which then has nothing left to do on this program.
  bool products_shared = false;

  const std::vector<Assignment>& assignments() const { return assignments_; }
  const std::vector<GiNaC::ex>& outputs() const { return outputs_; }

  /// The definition of a temporary, or nullptr if `name` is not one of this program's.
  const GiNaC::ex* definition(const GiNaC::symbol& name) const;

  /// The closed form of `expr` with every temporary replaced by its definition (expanded).
  GiNaC::ex inline_temporaries(const GiNaC::ex& expr) const;

 private:
  std::string prefix_;
  std::vector<Assignment> assignments_;
  GiNaC::exmap defined_;                 // value -> temporary
  std::map<std::string, size_t> index_;  // temporary's name -> its assignment
  std::vector<GiNaC::ex> outputs_;
};

}  // namespace dyngen::symbolic
