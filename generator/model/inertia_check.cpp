#include "model/inertia_check.hpp"

#include <algorithm>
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

std::string to_text(const ex& value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string joined(const std::vector<std::string>& words, const std::string& separator) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) out += (i ? separator : "") + words[i];
  return out;
}

const char* const kAxisNames[3] = {"x", "y", "z"};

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

std::string describe_minor(const std::vector<int>& indices, const ex& value) {
  std::vector<std::string> names;
  for (const int i : indices) names.push_back(std::string(kAxisNames[i]) + kAxisNames[i]);
  std::string out = "the principal minor over {" + joined(names, ", ") + "} is " + to_text(value);
  if (!(GiNaC::is_a<GiNaC::numeric>(value) && GiNaC::ex_to<GiNaC::numeric>(value).is_integer())) {
    std::ostringstream approx;
    approx << to_double(value);
    out += " (about " + approx.str() + ")";
  }
  return out;
}

}  // namespace

std::optional<std::string> inertia_problem(const ExMat3& m, bool check_triangle_inequality) {
  if (const auto minor = negative_principal_minor(m))
    return "expected a positive semi-definite tensor, but " +
           describe_minor(minor->first, minor->second);
  if (!check_triangle_inequality) return std::nullopt;
  // A tensor is the inertia of some mass distribution iff its second moment
  // Sigma = tr(I)/2 * E - I is positive semi-definite; for the principal moments this is
  // I1 + I2 >= I3 for every ordering.
  const ex half_trace = ((m[0][0] + m[1][1] + m[2][2]) / 2).expand();
  ExMat3 second_moment;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      second_moment[i][j] = ((i == j ? half_trace : 0) - m[i][j]).expand();
  if (const auto minor = negative_principal_minor(second_moment)) {
    std::string detail;
    const bool diagonal = m[0][1].is_zero() && m[0][2].is_zero() && m[1][2].is_zero();
    if (diagonal && minor->first.size() == 1) {
      const int k = minor->first[0], a = (k + 1) % 3, b = (k + 2) % 3;
      const auto name = [](int i) { return std::string(kAxisNames[i]) + kAxisNames[i]; };
      detail = name(std::min(a, b)) + " + " + name(std::max(a, b)) + " >= " + name(k) +
               " fails: " + to_text(m[std::min(a, b)][std::min(a, b)]) + " + " +
               to_text(m[std::max(a, b)][std::max(a, b)]) + " < " + to_text(m[k][k]);
    } else {
      detail = "tr(I)/2 * E - I is not positive semi-definite: " +
               describe_minor(minor->first, minor->second);
    }
    return "expected principal moments satisfying the triangle inequality I1 + I2 >= I3 "
           "(no mass distribution has this inertia), but " +
           detail;
  }
  return std::nullopt;
}

}  // namespace dyngen::model
