#include "symbolic/modular_echelon.hpp"

#include <cstdint>

namespace dyngen::symbolic {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

using Word = std::uint64_t;

Word multiply_mod(Word a, Word b, Word p) {
  return static_cast<Word>(static_cast<unsigned __int128>(a) * b % p);
}

Word power_mod(Word base, Word exponent, Word p) {
  Word result = 1;
  for (base %= p; exponent > 0; exponent >>= 1) {
    if (exponent & 1) result = multiply_mod(result, base, p);
    base = multiply_mod(base, base, p);
  }
  return result;
}

Word inverse_mod(Word a, Word p) { return power_mod(a, p - 2, p); }  // p prime, a != 0

/// Miller-Rabin with the first twelve primes as bases: exact below 3.3e24, so for every Word.
bool is_prime(Word n) {
  if (n < 2) return false;
  const Word bases[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37};
  for (Word b : bases)
    if (n % b == 0) return n == b;
  Word d = n - 1;
  int s = 0;
  for (; d % 2 == 0; d /= 2) ++s;
  for (Word b : bases) {
    Word x = power_mod(b, d, n);
    if (x == 1 || x == n - 1) continue;
    bool composite = true;
    for (int r = 1; r < s && composite; ++r) {
      x = multiply_mod(x, x, n);
      composite = x != n - 1;
    }
    if (composite) return false;
  }
  return true;
}

/// The primes below 2^62, largest first (deterministic: the result never depends on which).
class Primes {
 public:
  Word next() {
    do next_ -= 2;
    while (!is_prime(next_));
    return next_;
  }

 private:
  Word next_ = (Word{1} << 62) + 1;
};

/// A rational as its numerator and denominator, split once.
struct Fraction {
  numeric numerator, denominator;
  explicit Fraction(const numeric& value) : numerator(value.numer()), denominator(value.denom()) {}
};

/// `value` modulo p; nullopt when p divides its denominator.
std::optional<Word> residue(const Fraction& value, Word p) {
  if (value.numerator.is_zero()) return Word{0};
  const numeric modulus(static_cast<long>(p));
  const Word numerator = static_cast<Word>(GiNaC::mod(value.numerator, modulus).to_long());
  const Word denominator = static_cast<Word>(GiNaC::mod(value.denominator, modulus).to_long());
  if (denominator == 0) return std::nullopt;
  return multiply_mod(numerator, inverse_mod(denominator, p), p);
}

/// The reduced form modulo one prime: the pivot columns and the reduced rows.
struct ModularForm {
  std::vector<std::size_t> pivots;
  std::vector<std::vector<Word>> rows;
};

std::optional<ModularForm> reduce_modulo(const std::vector<std::vector<Fraction>>& rows,
                                         std::size_t columns, Word p) {
  std::vector<std::vector<Word>> a(rows.size(), std::vector<Word>(columns));
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < columns; ++c) {
      const std::optional<Word> v = residue(rows[r][c], p);
      if (!v) return std::nullopt;  // an unlucky prime
      a[r][c] = *v;
    }
  ModularForm form;
  std::size_t top = 0;
  for (std::size_t c = 0; c < columns && top < a.size(); ++c) {
    std::size_t pivot = top;
    while (pivot < a.size() && a[pivot][c] == 0) ++pivot;
    if (pivot == a.size()) continue;
    std::swap(a[top], a[pivot]);
    const Word inverse = inverse_mod(a[top][c], p);
    for (std::size_t k = c; k < columns; ++k) a[top][k] = multiply_mod(a[top][k], inverse, p);
    for (std::size_t r = 0; r < a.size(); ++r) {
      if (r == top || a[r][c] == 0) continue;
      const Word factor = a[r][c];
      for (std::size_t k = c; k < columns; ++k)
        if (a[top][k] != 0) a[r][k] = (a[r][k] + p - multiply_mod(factor, a[top][k], p)) % p;
    }
    form.pivots.push_back(c);
    ++top;
  }
  a.resize(top);
  form.rows = std::move(a);
  return form;
}

/// Whether the rank profile `a` is that of the rational matrix rather than `b`: a prime that
/// divides a minor loses rank or moves a pivot right, never the other way.
bool better_profile(const std::vector<std::size_t>& a, const std::vector<std::size_t>& b) {
  if (a.size() != b.size()) return a.size() > b.size();
  return a < b;
}

/// The rational a/b with |a|, |b| <= sqrt(m / 2) congruent to x modulo m, if there is one.
std::optional<numeric> reconstruct(const numeric& x, const numeric& m) {
  const numeric bound = GiNaC::isqrt(GiNaC::iquo(m, numeric(2)));
  numeric r0 = m, r1 = x, s0 = 0, s1 = 1;
  while (r1 > bound) {
    const numeric q = GiNaC::iquo(r0, r1);
    const numeric r2 = r0 - q * r1, s2 = s0 - q * s1;
    r0 = r1;
    r1 = r2;
    s0 = s1;
    s1 = s2;
  }
  if (s1.is_zero() || GiNaC::abs(s1) > bound || !GiNaC::gcd(r1, s1).is_equal(1))
    return std::nullopt;
  return r1 / s1;
}

}  // namespace

std::optional<std::vector<std::vector<ex>>> modular_reduced_echelon_form(
    const std::vector<std::vector<ex>>& rows, std::size_t columns) {
  std::vector<std::vector<Fraction>> values(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (const ex& e : rows[r]) {
      if (!GiNaC::is_a<numeric>(e) || !GiNaC::ex_to<numeric>(e).is_rational()) return std::nullopt;
      values[r].emplace_back(GiNaC::ex_to<numeric>(e));
    }
  // Residues combined by the Chinese remainder theorem, entry by entry; the pivot columns'
  // entries are 0 and 1 by construction and need none.
  Primes primes;
  std::vector<std::size_t> pivots;
  std::vector<bool> is_pivot;
  std::vector<std::vector<numeric>> combined;  // rank x columns, in [0, modulus)
  numeric modulus = 1;
  int used = 0;
  constexpr int kMaxPrimes = 96;  // 96 x 62 bits: fractions of up to about 2900 bits
  for (int attempt = 0; attempt < kMaxPrimes; ++attempt) {
    const Word p = primes.next();
    const std::optional<ModularForm> form = reduce_modulo(values, columns, p);
    if (!form) continue;
    if (used > 0 && form->pivots != pivots) {
      if (!better_profile(form->pivots, pivots)) continue;  // p divides a minor: unlucky
      used = 0;                                             // every prime so far was unlucky
    }
    if (used == 0) {
      pivots = form->pivots;
      is_pivot.assign(columns, false);
      for (std::size_t c : pivots) is_pivot[c] = true;
      combined.assign(pivots.size(), std::vector<numeric>(columns, numeric(0)));
      modulus = 1;
    }
    // Before combining: do the reconstructions from the primes so far already agree with p?
    if (used >= 2 && (used & (used - 1)) == 0) {  // tried at 2, 4, 8, ... primes
      std::vector<std::vector<ex>> result(pivots.size(), std::vector<ex>(columns, ex(0)));
      bool settled = true;
      for (std::size_t r = 0; r < pivots.size() && settled; ++r)
        for (std::size_t c = 0; c < columns && settled; ++c) {
          if (is_pivot[c]) {
            result[r][c] = pivots[r] == c ? 1 : 0;
            continue;
          }
          if (combined[r][c].is_zero() && form->rows[r][c] == 0) continue;
          const std::optional<numeric> q = reconstruct(combined[r][c], modulus);
          settled = q && residue(Fraction(*q), p) == form->rows[r][c];
          if (settled) result[r][c] = *q;
        }
      if (settled) return result;
    }
    const numeric prime(static_cast<long>(p));
    const numeric step =
        modulus * numeric(static_cast<long>(
                      inverse_mod(static_cast<Word>(GiNaC::mod(modulus, prime).to_long()), p)));
    for (std::size_t r = 0; r < pivots.size(); ++r)
      for (std::size_t c = 0; c < columns; ++c) {
        numeric& x = combined[r][c];
        if (is_pivot[c] || (x.is_zero() && form->rows[r][c] == 0)) continue;
        const numeric target(static_cast<long>(form->rows[r][c]));
        // x' = x + M (t - x) M^-1 mod p: x' = x (mod M), x' = t (mod p).
        x = GiNaC::mod(x + step * (target - x), modulus * prime);
      }
    modulus *= prime;
    ++used;
  }
  return std::nullopt;
}

}  // namespace dyngen::symbolic
