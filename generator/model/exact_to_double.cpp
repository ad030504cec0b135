#include <cmath>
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

GiNaC::ex exact_from_double(double value) {
  if (value == 0) return 0;
  int exponent = 0;
  const double mantissa = std::frexp(value, &exponent);  // value = mantissa * 2^exponent
  const long long scaled = static_cast<long long>(std::ldexp(mantissa, 53));
  return GiNaC::numeric(scaled) * GiNaC::pow(GiNaC::numeric(2), exponent - 53);
}

}  // namespace dyngen::model
