#include "symbolic/trig_reduce.hpp"

namespace dyngen::symbolic {

GiNaC::ex trig_reduce(const GiNaC::ex& expr, const SymbolTable& symbols) {
  GiNaC::ex e = expr.expand();
  for (const auto& [s, c] : symbols.sin_cos_pairs()) {
    const int degree = e.degree(c);
    if (degree < 2) continue;
    GiNaC::ex reduced = 0;
    const GiNaC::ex one_minus_s2 = 1 - s * s;
    for (int k = 0; k <= degree; ++k) {
      const GiNaC::ex coefficient = e.coeff(c, k);
      if (coefficient.is_zero()) continue;
      reduced += coefficient * GiNaC::pow(c, k % 2) * GiNaC::pow(one_minus_s2, k / 2);
    }
    e = reduced.expand();
  }
  return e;
}

}  // namespace dyngen::symbolic
