// Exact numbers from text: "3", "-0.0825", "3.3e-05", "1/3", "pi", "-pi/2", "3*pi/4", "0.5*pi".
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <string>

namespace dyngen::model {

/// The exact value of `text`, or nullopt if it is not a number in one of the accepted forms.
/// Decimal strings become exact rationals ("0.0825" -> 33/400); multiples of pi keep GiNaC's Pi.
/// NaN and infinities are never accepted.
std::optional<GiNaC::ex> parse_exact_number(const std::string& text);

/// The double nearest to an exact constant (rationals, Pi, sqrt(2), cos(1/3), ...), evaluated
/// with 50 significant digits before rounding. Throws std::invalid_argument if `value` is not a
/// real constant (contains symbols). Defined in exact_to_double.cpp.
double to_double(const GiNaC::ex& value);

/// The exact rational a double is (every finite double is one). Defined in exact_to_double.cpp.
GiNaC::ex exact_from_double(double value);

}  // namespace dyngen::model
