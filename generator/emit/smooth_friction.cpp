#include "emit/smooth_friction.hpp"

#include <fmt/format.h>

#include <cmath>

#include "emit/cpp_printer.hpp"
#include "model/exact_number.hpp"

namespace dyngen::emit {

namespace {

using Form = model::SmoothCoulomb::Form;

/// 1 / (1 + exp(-slope (v + shift))): the logistic part of the sigmoid.
std::string logistic(const model::SmoothCoulomb& m, const std::string& v) {
  const double shift = model::to_double(m.shift);
  const std::string argument = shift == 0 ? v
                                          : fmt::format("({} {} {})", v, shift < 0 ? "-" : "+",
                                                        CppPrinter::literal(std::fabs(shift)));
  return fmt::format("T(1)/(T(1) + exp(-{}*{}))", CppPrinter::literal(model::to_double(m.slope)),
                     argument);
}

/// 1 / (1 + exp(-slope shift)): the logistic at rest, so that sigma(0) = 0.
std::string logistic_at_rest(const model::SmoothCoulomb& m) {
  const double at_rest =
      1.0 / (1.0 + std::exp(-model::to_double(m.slope) * model::to_double(m.shift)));
  return CppPrinter::literal(at_rest);
}

}  // namespace

std::string smooth_coulomb_usings(const model::SmoothCoulomb& m) {
  return m.form == Form::kTanh ? "  using std::tanh;\n" : "  using std::exp;\n";
}

std::string smooth_coulomb_shape(const model::SmoothCoulomb& m, const std::string& v) {
  if (m.form == Form::kTanh)
    return fmt::format("tanh({}*{})", CppPrinter::literal(model::to_double(m.slope)), v);
  return fmt::format("({} - {})", logistic(m, v), logistic_at_rest(m));
}

std::string smooth_coulomb_locals(const model::SmoothCoulomb& m, const std::string& v,
                                  const std::string& shape, const std::string& rate) {
  const std::string slope = CppPrinter::literal(model::to_double(m.slope));
  // The one transcendental call, under a name of its own: whichever of the two is asked for
  // reads it, and no local is left unused.
  const std::string base = (shape.empty() ? rate : shape) + "_base";
  std::string text;
  if (m.form == Form::kTanh) {
    text = fmt::format("  const T {} = tanh({}*{});\n", base, slope, v);
    if (!shape.empty()) text += fmt::format("  const T {} = {};\n", shape, base);
    // d tanh(b v)/dv = b (1 - tanh^2(b v))
    if (!rate.empty())
      text += fmt::format("  const T {} = {}*(T(1) - {}*{});\n", rate, slope, base, base);
    return text;
  }
  // sigma = l - l(0) with l the logistic; dl/dv = b l (1 - l).
  text = fmt::format("  const T {} = {};\n", base, logistic(m, v));
  if (!shape.empty())
    text += fmt::format("  const T {} = {} - {};\n", shape, base, logistic_at_rest(m));
  if (!rate.empty())
    text += fmt::format("  const T {} = {}*{}*(T(1) - {});\n", rate, slope, base, base);
  return text;
}

}  // namespace dyngen::emit
