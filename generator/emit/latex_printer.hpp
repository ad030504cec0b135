// Closed-form entries as LaTeX for the Markdown report: deterministic term order (shorter terms
// first, then by text), parameters before trigonometric factors before velocities, the book's
// notation (s_{1}, c_{12}, \dot{q}_{2}, a_{1}, m_{x,2}), exact coefficients where short.
#pragma once

#include <ginac/ginac.h>

#include <string>

#include "model/signed_sum.hpp"
#include "symbolic/joint_symbols.hpp"
#include "symbolic/readable_trig.hpp"

namespace dyngen::emit {

class LatexPrinter {
 public:
  LatexPrinter(const symbolic::SymbolTable& symbols, const symbolic::ReadableTrig& trig)
      : symbols_(symbols), trig_(trig) {}

  /// `e` expanded, as a LaTeX sum; with `terms_per_line` > 0, an aligned body with a line break
  /// ("\\ &") after every that many terms.
  std::string print(const GiNaC::ex& e, int terms_per_line = 0) const;

  /// A rational as LaTeX: integers and short decimals exactly, small fractions as \frac, anything
  /// longer to 6 significant digits.
  static std::string number(const GiNaC::numeric& value);
  /// An exact constant: number() for a rational, GiNaC's LaTeX otherwise (\frac{\pi}{2}).
  static std::string exact(const GiNaC::ex& value);
  /// A constant as a term of model::signed_sum: its sign and exact() of its magnitude.
  static model::SignedTerm signed_constant(const GiNaC::ex& value);
  /// k name as a term of model::signed_sum: "name" for |k| = 1, else "<number |k|> name".
  static model::SignedTerm scaled(const GiNaC::ex& k, const std::string& name);

 private:
  struct Factor {
    int rank;  ///< 0 parameters and lengths, 1 trigonometric, 2 joint variables and rates
    std::string text;
  };
  Factor factor(const GiNaC::ex& e) const;
  std::string symbol(const std::string& name, int& rank) const;
  std::string follower_angle(const symbolic::AngleFollower& f) const;

  const symbolic::SymbolTable& symbols_;
  const symbolic::ReadableTrig& trig_;
};

}  // namespace dyngen::emit
