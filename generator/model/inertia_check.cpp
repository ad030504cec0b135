#include "model/inertia_check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

#include "model/exact_number.hpp"

namespace dyngen::model {

using GiNaC::ex;

/// Exact sign for rationals; anything else (multiples of pi, minors mixing them) is evaluated.
int sign_of(const ex& value) {
  if (GiNaC::is_a<GiNaC::numeric>(value) && GiNaC::ex_to<GiNaC::numeric>(value).is_rational())
    return GiNaC::ex_to<GiNaC::numeric>(value).csgn();
  const double approx = to_double(value);
  return (approx > 0) - (approx < 0);
}

namespace {

/// The principal minors of a symmetric 3x3 matrix, each with the index set it is taken over.
std::vector<std::pair<std::vector<int>, ex>> principal_minors(const ExMat3& m) {
  std::vector<std::pair<std::vector<int>, ex>> minors;
  for (int i = 0; i < 3; ++i) minors.push_back({{i}, m[i][i]});
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      minors.push_back({{i, j}, (m[i][i] * m[j][j] - m[i][j] * m[j][i]).expand()});
  const ex determinant = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  minors.push_back({{0, 1, 2}, determinant.expand()});
  return minors;
}

/// The first negative principal minor, if any (a symmetric matrix is positive semi-definite iff
/// all of its principal minors, not just the leading ones, are >= 0).
std::optional<std::pair<std::vector<int>, ex>> negative_principal_minor(const ExMat3& m) {
  for (const auto& minor : principal_minors(m))
    if (sign_of(minor.second) < 0) return minor;
  return std::nullopt;
}

/// The eigenvalues of a symmetric 3x3 matrix in double, ascending (the trigonometric closed form
/// of the characteristic cubic), for messages: the exact test is on the principal minors.
std::array<double, 3> symmetric_eigenvalues(const ExMat3& exact) {
  double a[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a[i][j] = to_double(exact[i][j]);
  const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
  std::array<double, 3> values;
  if (off == 0) {
    values = {a[0][0], a[1][1], a[2][2]};
  } else {
    const double mean = (a[0][0] + a[1][1] + a[2][2]) / 3;
    const double p =
        std::sqrt(((a[0][0] - mean) * (a[0][0] - mean) + (a[1][1] - mean) * (a[1][1] - mean) +
                   (a[2][2] - mean) * (a[2][2] - mean) + 2 * off) /
                  6);
    double b[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) b[i][j] = (a[i][j] - (i == j ? mean : 0)) / p;
    const double half_det = (b[0][0] * (b[1][1] * b[2][2] - b[1][2] * b[2][1]) -
                             b[0][1] * (b[1][0] * b[2][2] - b[1][2] * b[2][0]) +
                             b[0][2] * (b[1][0] * b[2][1] - b[1][1] * b[2][0])) /
                            2;
    const double phi = std::acos(std::clamp(half_det, -1.0, 1.0)) / 3;
    constexpr double kTwoThirdsPi = 2.0943951023931954923;
    values = {mean + 2 * p * std::cos(phi), mean + 2 * p * std::cos(phi + kTwoThirdsPi),
              mean + 2 * p * std::cos(phi + 2 * kTwoThirdsPi)};
  }
  std::sort(values.begin(), values.end());
  return values;
}

std::string short_number(double value) {
  std::ostringstream out;
  out.precision(3);
  out << value;
  return out.str();
}

/// "-9.9e-05 kg m^2 (0.4% of the largest principal moment, 0.0249)".
std::string relative_to_largest(double amount, double largest) {
  std::string out = short_number(amount) + " kg m^2";
  if (largest > 0)
    out += " (" + short_number(100 * std::abs(amount) / largest) +
           "% of the largest principal moment, " + short_number(largest) + ")";
  return out;
}

}  // namespace

std::optional<std::string> inertia_problem(const ExMat3& m, bool check_triangle_inequality) {
  if (negative_principal_minor(m)) {
    const std::array<double, 3> moments = symmetric_eigenvalues(m);
    return "expected a positive semi-definite tensor, but its smallest principal moment is " +
           relative_to_largest(moments[0], moments[2]);
  }
  if (!check_triangle_inequality) return std::nullopt;
  // A tensor is the inertia of some mass distribution iff its second moment
  // Sigma = tr(I)/2 * E - I is positive semi-definite; for the principal moments this is
  // I1 + I2 >= I3 for every ordering.
  const ex half_trace = ((m[0][0] + m[1][1] + m[2][2]) / 2).expand();
  ExMat3 second_moment;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      second_moment[i][j] = ((i == j ? half_trace : 0) - m[i][j]).expand();
  if (!negative_principal_minor(second_moment)) return std::nullopt;
  const std::array<double, 3> moments = symmetric_eigenvalues(m);  // I1 <= I2 <= I3
  return "expected principal moments satisfying the triangle inequality I1 + I2 >= I3 (no mass "
         "distribution has this inertia), but the principal moments are " +
         short_number(moments[0]) + ", " + short_number(moments[1]) + ", " +
         short_number(moments[2]) + ": I1 + I2 - I3 = " +
         relative_to_largest(moments[0] + moments[1] - moments[2], moments[2]);
}

}  // namespace dyngen::model
