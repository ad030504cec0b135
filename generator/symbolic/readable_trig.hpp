// The display form of a closed-form entry, for the report: the same value, written the way the
// book writes it (Siciliano et al., *Robotics*). Two rewrites, each kept only where it makes the
// entry shorter:
//  * angle sums: c_i c_j - s_i s_j -> c_{ij} and s_i c_j + c_i s_j -> s_{ij}, for adjacent
//    joints and then for longer runs (c_{12} c_3 - s_{12} s_3 -> c_{123});
//  * differences of two joints the caller names, where no sum applies: c_i c_j + s_i s_j ->
//    c_{j-i} and c_i s_j - s_i c_j -> s_{j-i} (i < j; the parallelogram arm's
//    cos(theta_1'' - theta_1''));
//  * squares: the normal form writes c_i^2 as 1 - s_i^2; where c_i^2 is shorter it comes back.
// The result is for reading only: code generation keeps the normal form.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <vector>

#include "symbolic/joint_symbols.hpp"

namespace dyngen::symbolic {

class ReadableTrig {
 public:
  /// `differences`: the pairs of joints (0-based, earlier first) whose angle difference may be
  /// folded, e.g. the joints on two branches of a closed chain (the parallelogram's theta_1' and
  /// theta_1''); none by default: in a serial chain a difference of two angles means nothing.
  explicit ReadableTrig(const SymbolTable& symbols,
                        std::vector<std::pair<int, int>> differences = {});

  /// `e` (a polynomial in s_i, c_i, expanded) in display form.
  GiNaC::ex rewrite(const GiNaC::ex& e) const;

  /// The inverse: every angle-sum symbol expanded back, in the normal form (for checking).
  GiNaC::ex normal_form(const GiNaC::ex& display) const;

  /// Joint numbers (1-based) for a trig symbol of the display form ("12" for c_{12}), or "" if
  /// `name` is not one; `is_cosine` tells which.
  std::string angle_of(const std::string& name, bool& is_cosine) const;

 private:
  /// sin and cos of q_first + ... + q_last (0-based joints, all revolute).
  struct AngleSum {
    int first, last;
    GiNaC::symbol sin, cos;
  };
  const AngleSum& atom(int first, int last) const;
  /// sin and cos of q_later - q_earlier (0-based joints; `first` = later, `last` = earlier).
  const AngleSum& atom_difference(int later, int earlier) const;
  /// a + b, or with `difference` b - a (single joints).
  GiNaC::ex fold(const GiNaC::ex& e, const AngleSum& a, const AngleSum& b, bool difference) const;
  GiNaC::ex shorter_squares(const GiNaC::ex& e) const;

  const SymbolTable& symbols_;
  mutable std::map<std::pair<int, int>, AngleSum> atoms_;
  std::vector<std::pair<int, int>> allowed_differences_;
  mutable std::map<std::pair<int, int>, AngleSum> differences_;
};

/// Number of terms of an expanded sum (1 for a single term, 0 for zero).
size_t term_count(const GiNaC::ex& e);

}  // namespace dyngen::symbolic
