// Exact numbers from text: "3", "-0.0825", "3.3e-05", "1/3", "pi", "-pi/2", "3*pi/4", "0.5*pi".
#pragma once

#include <ginac/ginac.h>

#include <cstddef>
#include <optional>
#include <string>

namespace dyngen::model {

/// The exact value of `text`, or nullopt if it is not a number in one of the accepted forms.
/// Decimal strings become exact rationals ("0.0825" -> 33/400); multiples of pi keep GiNaC's Pi.
/// NaN and infinities are never accepted.
std::optional<GiNaC::ex> parse_exact_number(const std::string& text);

/// dyngen's limits on a number in a robot file (docs/robot-format.md, "Input limits"). No
/// physical quantity of a robot needs more; beyond them exact arithmetic would run on numbers of
/// thousands of digits (a million-digit coordinate never finishes deriving) and the generated
/// constants would overflow to inf in double or float.
constexpr std::size_t kMaxNumberCharacters = 64;
/// The largest magnitude of any number (kg, m, kg m^2, rad, N m, gear ratio, ...).
constexpr double kMaxMagnitude = 1e6;
/// Why `text` is refused although it may be a number: longer than kMaxNumberCharacters, or of a
/// magnitude above kMaxMagnitude; nullopt when within the limits (or when it is not a number at
/// all, which parse_exact_number reports). Tiny values stay: CAD exports write -4.9305E-36 for 0.
std::optional<std::string> number_limit_problem(const std::string& text);

/// The double nearest to an exact constant (rationals, Pi, sqrt(2), cos(1/3), ...), evaluated
/// with 50 significant digits before rounding. Throws std::invalid_argument if `value` is not a
/// real constant (contains symbols). Defined in exact_to_double.cpp.
double to_double(const GiNaC::ex& value);

/// The exact rational a double is (every finite double is one). Defined in exact_to_double.cpp.
GiNaC::ex exact_from_double(double value);

}  // namespace dyngen::model
