// modular_reduced_echelon_form against an exact Gauss-Jordan elimination, on matrices with the
// features of sampled regressors: dependent rows and columns, zero columns, and fractions far
// wider than one prime (the exact rationals of doubles, multiplied together).
#include <gtest/gtest.h>

#include <random>

#include "symbolic/modular_echelon.hpp"

namespace {

using GiNaC::ex;
using GiNaC::numeric;
using Matrix = std::vector<std::vector<ex>>;

/// The reference: reduced row echelon form by exact rational Gauss-Jordan, nonzero rows only.
Matrix exact_reduced_form(Matrix a, size_t columns) {
  size_t top = 0;
  for (size_t c = 0; c < columns && top < a.size(); ++c) {
    size_t pivot = top;
    while (pivot < a.size() && a[pivot][c].is_zero()) ++pivot;
    if (pivot == a.size()) continue;
    std::swap(a[top], a[pivot]);
    const ex inverse = 1 / a[top][c];
    for (ex& e : a[top]) e = (e * inverse).expand();
    for (size_t r = 0; r < a.size(); ++r) {
      if (r == top || a[r][c].is_zero()) continue;
      const ex factor = a[r][c];
      for (size_t k = 0; k < columns; ++k) a[r][k] = (a[r][k] - factor * a[top][k]).expand();
    }
    ++top;
  }
  a.resize(top);
  return a;
}

/// A rank-`rank` matrix rows x columns: combinations of `rank` random rows with entries that are
/// products of `width` 53-bit fractions (as a general rotation's cosines give), one zero column.
Matrix structured(size_t rows, size_t columns, size_t rank, int width, unsigned seed) {
  std::mt19937_64 rng(seed);
  const auto fraction = [&] {
    numeric v = 1;
    for (int k = 0; k < width; ++k)
      v *= numeric(static_cast<long>(rng() >> 11) - (1L << 52)) / numeric(1L << 52);
    return v;
  };
  Matrix basis(rank, std::vector<ex>(columns));
  for (auto& row : basis)
    for (size_t c = 0; c < columns; ++c) row[c] = c == 2 ? numeric(0) : fraction();
  Matrix a(rows, std::vector<ex>(columns, ex(0)));
  for (auto& row : a)
    for (const auto& b : basis) {
      const numeric weight(static_cast<long>(rng() % 7) - 3);
      for (size_t c = 0; c < columns; ++c) row[c] = (row[c] + weight * b[c]).expand();
    }
  return a;
}

void expect_equal(const Matrix& expected, const Matrix& actual) {
  ASSERT_EQ(expected.size(), actual.size());
  for (size_t r = 0; r < expected.size(); ++r)
    for (size_t c = 0; c < expected[r].size(); ++c)
      EXPECT_TRUE((expected[r][c] - actual[r][c]).is_zero()) << "entry " << r << ", " << c;
}

TEST(ModularEchelon, EqualsTheExactFormOfRankDeficientMatricesWithWideFractions) {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const Matrix a = structured(14, 9, 5, 3, seed);
    const std::optional<Matrix> modular = dyngen::symbolic::modular_reduced_echelon_form(a, 9);
    ASSERT_TRUE(modular.has_value());
    expect_equal(exact_reduced_form(a, 9), *modular);
  }
}

TEST(ModularEchelon, FullRankAndZeroMatrices) {
  const Matrix full = structured(6, 6, 6, 1, 7);
  expect_equal(exact_reduced_form(full, 6),
               *dyngen::symbolic::modular_reduced_echelon_form(full, 6));
  const Matrix zero(3, std::vector<ex>(4, ex(0)));
  EXPECT_TRUE(dyngen::symbolic::modular_reduced_echelon_form(zero, 4)->empty());
}

TEST(ModularEchelon, DeclinesIrrationalEntries) {
  const Matrix a{{ex(1), GiNaC::sqrt(ex(2))}, {ex(2), ex(3)}};
  EXPECT_FALSE(dyngen::symbolic::modular_reduced_echelon_form(a, 2).has_value());
}

}  // namespace
