// The base (identifiable) parameters (Siciliano et al., *Robotics*, Sec. 7.4; Gautier's numerical
// method made exact): the columns of the regressor Y that are linearly independent, scanned in the
// order of the standard vector, and, for every other column, its exact combination of them. A
// later parameter is thereby regrouped into the earlier ones it cannot be told apart from
// (e.g. Izz1R = Izz1 + a1^2 m2 + ... for a planar arm), as in Khalil's grouping.
//
// Method: Y is evaluated exactly, in rational arithmetic, at random states whose sines and
// cosines are rational (s = 2t/(1+t^2), c = (1-t^2)/(1+t^2) for rational t); the stacked samples
// are brought to reduced row echelon form exactly. Pivot columns are the base set; a non-pivot
// column's entries in the pivot rows are its exact combination. Fresh exact samples then confirm
// every combination (Y_dependent = Y_base K) before it is used.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "symbolic/dynamic_parameters.hpp"
#include "symbolic/joint_symbols.hpp"
#include "symbolic/straight_line_program.hpp"

namespace dyngen::symbolic {

struct BaseParameters {
  /// Standard indices of the base set, ascending.
  std::vector<int> independent;
  /// base[b] = sum over (index, coefficient) of coefficient * pi[index]; the first term is
  /// (independent[b], 1).
  std::vector<std::vector<std::pair<int, GiNaC::ex>>> combination;
  /// "Izz1" when nothing is regrouped into it, "Izz1R" when something is.
  std::vector<std::string> names;
  /// Per entry of Y (n x P row-major): zero at every exact sample, i.e. identically zero although
  /// its expression does not simplify to 0 (numerically it would be round-off noise).
  std::vector<bool> zero_entries;
  /// With marked lengths among the parameters (--symbolic-params): true when the coefficients are
  /// exact formulas in them; false when they are at the robot file's lengths, because the
  /// formulas outgrew kMaxFormulaTerms during the elimination.
  bool formulas_in_lengths = false;
};

/// The largest number of terms an entry of the elimination over the marked lengths may reach
/// before the base parameters are taken at the robot file's lengths instead (a deterministic
/// budget: the planar and anthropomorphic arms stay far below it, the PUMA 560 with four marked
/// lengths does not, and would take many minutes).
constexpr size_t kMaxFormulaTerms = 40;

/// The base parameters of the regressor program (outputs n x P row-major, P = standard
/// parameters). Throws std::runtime_error if the verification of a combination fails.
BaseParameters base_parameters(const StraightLineProgram& regressor, const SymbolTable& symbols,
                               const DynamicParameters& parameters);

}  // namespace dyngen::symbolic
