#include "symbolic/mass_matrix_factor.hpp"

#include <cstddef>

namespace dyngen::symbolic {

using GiNaC::ex;

namespace {

size_t at(int row, int col, int n) {
  return static_cast<size_t>(row) * static_cast<size_t>(n) + static_cast<size_t>(col);
}

}  // namespace

MassMatrixFactor factor_mass_matrix(StraightLineProgram& program, const std::vector<ex>& b, int n) {
  // H holds the lower triangle as it is overwritten: L below the diagonal, D on it.
  std::vector<ex> h(static_cast<size_t>(n) * static_cast<size_t>(n), ex(0));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j) h[at(i, j, n)] = program.define(b[at(i, j, n)]);
  MassMatrixFactor f;
  f.n = n;
  f.d.assign(static_cast<size_t>(n), ex(0));
  f.inverse_d.assign(static_cast<size_t>(n), ex(0));
  for (int k = n - 1; k >= 0; --k) {
    f.d[static_cast<size_t>(k)] = h[at(k, k, n)];
    const ex inverse = program.define(GiNaC::pow(h[at(k, k, n)], -1));
    f.inverse_d[static_cast<size_t>(k)] = inverse;
    for (int i = k - 1; i >= 0; --i) {
      const ex h_ki = h[at(k, i, n)];
      if (h_ki.is_zero()) continue;  // no joint couples k and i: nothing to eliminate
      const ex a = program.define(h_ki * inverse);
      for (int j = i; j >= 0; --j) {
        const ex& h_kj = h[at(k, j, n)];
        if (!h_kj.is_zero()) h[at(i, j, n)] = program.define(h[at(i, j, n)] - a * h_kj);
      }
      h[at(k, i, n)] = a;
    }
  }
  f.l.assign(static_cast<size_t>(n) * static_cast<size_t>(n), ex(0));
  for (int i = 0; i < n; ++i) {
    f.l[at(i, i, n)] = 1;
    for (int j = 0; j < i; ++j) f.l[at(i, j, n)] = h[at(i, j, n)];
  }
  return f;
}

std::vector<ex> solve_with_factor(StraightLineProgram& program, const MassMatrixFactor& f,
                                  std::vector<ex> r) {
  const int n = f.n;
  // L^T y = r: L^T is unit upper triangular, so from the last row up (r becomes y).
  for (int k = n - 1; k >= 0; --k) {
    ex y = r[static_cast<size_t>(k)];
    for (int i = k + 1; i < n; ++i) y -= f.l[at(i, k, n)] * r[static_cast<size_t>(i)];
    r[static_cast<size_t>(k)] = program.define(y);
  }
  // L x = D^-1 y, from the first row down (r becomes x).
  for (int i = 0; i < n; ++i) {
    ex x = r[static_cast<size_t>(i)] * f.inverse_d[static_cast<size_t>(i)];
    for (int j = 0; j < i; ++j) x -= f.l[at(i, j, n)] * r[static_cast<size_t>(j)];
    r[static_cast<size_t>(i)] = program.define(x);
  }
  return r;
}

std::vector<ex> inverse_from_factor(StraightLineProgram& program, const MassMatrixFactor& f) {
  const int n = f.n;
  // M = L^-1, unit lower triangular: M_ik = -sum_{k <= m < i} L_im M_mk.
  std::vector<ex> m(static_cast<size_t>(n) * static_cast<size_t>(n), ex(0));
  for (int i = 0; i < n; ++i) {
    m[at(i, i, n)] = 1;
    for (int k = 0; k < i; ++k) {
      ex sum = 0;
      for (int j = k; j < i; ++j) sum -= f.l[at(i, j, n)] * m[at(j, k, n)];
      m[at(i, k, n)] = program.define(sum);
    }
  }
  // W = M D^-1, then B^-1 = M D^-1 M^T = W M^T: (B^-1)_ij = sum_{k <= min(i, j)} W_ik M_jk.
  std::vector<ex> w(m.size(), ex(0));
  for (int i = 0; i < n; ++i)
    for (int k = 0; k <= i; ++k)
      w[at(i, k, n)] = program.define(m[at(i, k, n)] * f.inverse_d[static_cast<size_t>(k)]);
  std::vector<ex> inverse(m.size(), ex(0));
  for (int i = 0; i < n; ++i)
    for (int j = i; j < n; ++j) {
      ex sum = 0;
      for (int k = 0; k <= i; ++k) sum += w[at(i, k, n)] * m[at(j, k, n)];
      inverse[at(i, j, n)] = inverse[at(j, i, n)] = sum;
    }
  return inverse;
}

}  // namespace dyngen::symbolic
