#include "model/angle_snap.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "model/exact_number.hpp"

namespace dyngen::model {

namespace {

constexpr double kPi = 3.14159265358979323846;

bool is_rational_multiple_of_pi(const GiNaC::ex& angle) {
  const GiNaC::ex ratio = (angle / GiNaC::Pi).expand();
  return GiNaC::is_a<GiNaC::numeric>(ratio) && GiNaC::ex_to<GiNaC::numeric>(ratio).is_rational();
}

/// "pi/2", "-3*pi/4", "pi", "0" for twelfths / 12 * pi.
std::string multiple_of_pi_text(long twelfths) {
  if (twelfths == 0) return "0";
  const long divisor = std::gcd(std::labs(twelfths), 12L);
  const long numerator = twelfths / divisor, denominator = 12 / divisor;
  std::string text = numerator == 1    ? "pi"
                     : numerator == -1 ? "-pi"
                                       : fmt::format("{}*pi", numerator);
  return denominator == 1 ? text : fmt::format("{}/{}", text, denominator);
}

}  // namespace

SnappedAngle snap_angle(const GiNaC::ex& angle, const std::string& text, double tolerance) {
  if (is_rational_multiple_of_pi(angle)) return {angle, std::nullopt};  // 0, pi/2, 1/2*pi: exact
  const double value = to_double(angle);
  const double twelfths = std::round(value / (kPi / 12));
  const double distance = std::abs(value - twelfths * kPi / 12);
  if (distance < std::max(tolerance, kPrintingNoiseTolerance)) {
    const long multiple = static_cast<long>(twelfths);
    const GiNaC::ex snapped = GiNaC::numeric(multiple, 12) * GiNaC::Pi;
    if (distance < kPrintingNoiseTolerance) return {snapped, std::nullopt};
    return {snapped,
            fmt::format("angle {} taken as {} ({:.1e} rad away, within --snap-tolerance {:g}): "
                        "rounded angles make exact arithmetic slow; write {} to silence this, "
                        "or --snap-tolerance 0 to keep {} as written",
                        text, multiple_of_pi_text(multiple), distance, tolerance,
                        multiple_of_pi_text(multiple), text)};
  }
  return {angle, fmt::format("angle {} kept as written: it is not a multiple of pi/12, so its "
                             "cosine and sine are irrational and are used as the exact rationals "
                             "of their double values, which makes generation slower (write a "
                             "multiple of pi such as 3*pi/4 where one is meant)",
                             text)};
}

}  // namespace dyngen::model
