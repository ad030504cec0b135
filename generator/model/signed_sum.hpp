// A sum of signed terms as text, "a - 2*b + 0.5", for every writer of a linear combination
// (robot.yaml couplings, the generated code's joint angles and rates, the report's LaTeX): the
// sign is written once, as a leading "-" or as the operator, never as "+ -" (which the coupling
// grammar of model/coupling_expression.hpp refuses, as two signs in a row).
#pragma once

#include <string>
#include <vector>

namespace dyngen::model {

struct SignedTerm {
  bool negative;          ///< the term is subtracted
  std::string magnitude;  ///< the text of its absolute value ("2*q[1]", "q_{2}")
};

/// The terms joined with their signs: "-a + b - c"; "" for no terms.
std::string signed_sum(const std::vector<SignedTerm>& terms);

}  // namespace dyngen::model
