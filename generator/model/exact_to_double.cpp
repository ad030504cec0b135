#include <stdexcept>

#include "model/exact_number.hpp"

namespace dyngen::model {

double to_double(const GiNaC::ex& value) {
  // Rationals convert directly (CLN rounds correctly); everything else is evaluated with enough
  // guard digits that the final rounding to double is the only one that matters.
  if (GiNaC::is_a<GiNaC::numeric>(value) && GiNaC::ex_to<GiNaC::numeric>(value).is_rational())
    return GiNaC::ex_to<GiNaC::numeric>(value).to_double();
  const long saved = GiNaC::Digits;
  GiNaC::Digits = 50;
  const GiNaC::ex approx = GiNaC::evalf(value);
  GiNaC::Digits = saved;
  if (!GiNaC::is_a<GiNaC::numeric>(approx) || !GiNaC::ex_to<GiNaC::numeric>(approx).is_real())
    throw std::invalid_argument("not a real constant");
  return GiNaC::ex_to<GiNaC::numeric>(approx).to_double();
}

}  // namespace dyngen::model
