#include "symbolic/readable_trig.hpp"

#include <algorithm>
#include <array>

#include "symbolic/trig_reduce.hpp"

namespace dyngen::symbolic {

using GiNaC::ex;

size_t term_count(const ex& e) {
  if (e.is_zero()) return 0;
  return GiNaC::is_a<GiNaC::add>(e) ? e.nops() : 1;
}

namespace {

std::vector<ex> terms_of(const ex& e) {
  std::vector<ex> terms;
  if (e.is_zero()) return terms;
  if (GiNaC::is_a<GiNaC::add>(e))
    for (size_t i = 0; i < e.nops(); ++i) terms.push_back(e.op(i));
  else
    terms.push_back(e);
  return terms;
}

std::string joint_digits(int first, int last) {
  std::string digits;
  const bool wide = last >= 9;  // joints 10 and up need separators
  for (int j = first; j <= last; ++j)
    digits += (wide && j > first ? "," : "") + std::to_string(j + 1);
  return digits;
}

/// "2-1" for q_2 - q_1 (0-based joints in, 1-based out).
std::string difference_digits(int later, int earlier) {
  return std::to_string(later + 1) + "-" + std::to_string(earlier + 1);
}

}  // namespace

ReadableTrig::ReadableTrig(const SymbolTable& symbols, std::vector<std::pair<int, int>> differences)
    : symbols_(symbols), allowed_differences_(std::move(differences)) {}

const ReadableTrig::AngleSum& ReadableTrig::atom(int first, int last) const {
  const auto key = std::make_pair(first, last);
  auto found = atoms_.find(key);
  if (found != atoms_.end()) return found->second;
  AngleSum a{first, last, GiNaC::symbol(), GiNaC::symbol()};
  if (first == last) {
    a.sin = symbols_.joint(first).s;
    a.cos = symbols_.joint(first).c;
  } else {
    a.sin = GiNaC::symbol("sum_s_" + joint_digits(first, last));
    a.cos = GiNaC::symbol("sum_c_" + joint_digits(first, last));
  }
  return atoms_.emplace(key, a).first->second;
}

const ReadableTrig::AngleSum& ReadableTrig::atom_difference(int later, int earlier) const {
  const auto key = std::make_pair(later, earlier);
  auto found = differences_.find(key);
  if (found != differences_.end()) return found->second;
  const std::string digits = difference_digits(later, earlier);
  AngleSum a{later, earlier, GiNaC::symbol("difference_s_" + digits),
             GiNaC::symbol("difference_c_" + digits)};
  return differences_.emplace(key, a).first->second;
}

std::string ReadableTrig::angle_of(const std::string& name, bool& is_cosine) const {
  for (const auto& [key, a] : differences_)
    if (name == a.sin.get_name() || name == a.cos.get_name()) {
      is_cosine = name == a.cos.get_name();
      return difference_digits(a.first, a.last);
    }
  for (const auto& [key, a] : atoms_) {
    if (name == a.sin.get_name() || name == a.cos.get_name()) {
      is_cosine = name == a.cos.get_name();
      return joint_digits(a.first, a.last);
    }
  }
  for (int i = 0; i < symbols_.dof(); ++i) {
    const JointSymbols& js = symbols_.joint(i);
    if (!js.revolute) continue;
    if (name == js.s.get_name() || name == js.c.get_name()) {
      is_cosine = name == js.c.get_name();
      return joint_digits(i, i);
    }
  }
  return "";
}

// Groups the terms by their exponents of (c_A, s_A, c_B, s_B); a group's coefficient is the sum
// of the rest of its terms. A sum: K c_A c_B - K s_A s_B (times any common factor) becomes
// K c_{A+B}, K s_A c_B + K c_A s_B becomes K s_{A+B}. A difference (A and B single joints):
// K c_A c_B + K s_A s_B becomes K c_{B-A}, K c_A s_B - K s_A c_B becomes K s_{B-A}. K is made of
// the terms present in both groups.
ex ReadableTrig::fold(const ex& e, const AngleSum& a, const AngleSum& b, bool difference) const {
  using Key = std::array<int, 4>;
  const std::array<GiNaC::symbol, 4> base = {a.cos, a.sin, b.cos, b.sin};
  const std::pair<GiNaC::symbol, GiNaC::symbol> target =
      difference ? std::make_pair(atom_difference(b.first, a.first).cos,
                                  atom_difference(b.first, a.first).sin)
                 : std::make_pair(atom(a.first, b.last).cos, atom(a.first, b.last).sin);
  auto monomial = [&](const Key& k) {
    ex m = 1;
    for (size_t i = 0; i < 4; ++i) m *= GiNaC::pow(base[i], k[i]);
    return m;
  };
  std::map<Key, ex> groups;
  for (const ex& t : terms_of(e)) {
    Key k;
    for (size_t i = 0; i < 4; ++i) k[i] = t.degree(base[i]);
    groups[k] += t / monomial(k);
  }
  ex folded = 0;
  // Terms present in both coefficient sums, `sign` relating them (+1 equal, -1 opposite).
  auto common = [](const ex& x, const ex& y, int sign) {
    GiNaC::exset in_y;
    for (const ex& t : terms_of(y.expand())) in_y.insert(t);
    ex k = 0;
    for (const ex& t : terms_of(x.expand()))
      if (in_y.count((sign * t).expand())) k += t;
    return k;
  };
  // One pattern: the factors the group's key needs (`first`, `second`: indices in `base`), the
  // partner's key (the key moved by `shift`), the sign between the two coefficients and the
  // folded symbol.
  auto pass = [&](size_t first, size_t second, const Key& shift, int sign, const ex& folded_as) {
    std::vector<Key> keys;
    for (const auto& entry : groups) keys.push_back(entry.first);
    for (const Key& k : keys) {
      if (k[first] < 1 || k[second] < 1) continue;
      Key partner = k, rest = k;
      for (size_t i = 0; i < 4; ++i) partner[i] += shift[i];
      --rest[first];
      --rest[second];
      const auto other = groups.find(partner);
      if (other == groups.end()) continue;
      const ex shared = common(groups[k], other->second, sign);
      if (shared.is_zero()) continue;
      groups[k] = (groups[k] - shared).expand();
      other->second = (other->second - sign * shared).expand();
      folded += shared * monomial(rest) * folded_as;
    }
  };
  if (difference) {
    pass(0, 2, {-1, 1, -1, 1}, 1, target.first);    // c_A c_B with s_A s_B
    pass(0, 3, {-1, 1, 1, -1}, -1, target.second);  // c_A s_B with s_A c_B
  } else {
    pass(0, 2, {-1, 1, -1, 1}, -1, target.first);  // c_A c_B with s_A s_B
    pass(1, 2, {1, -1, -1, 1}, 1, target.second);  // s_A c_B with c_A s_B
  }
  ex result = folded;
  for (const auto& [k, coefficient] : groups) result += coefficient * monomial(k);
  return result.expand();
}

ex ReadableTrig::shorter_squares(const ex& e) const {
  ex best = e;
  for (const auto& [s, c] : symbols_.sin_cos_pairs()) {
    const int degree = best.degree(s);
    if (degree < 2) continue;
    ex candidate = 0;
    for (int k = 0; k <= degree; ++k)
      candidate += best.coeff(s, k) * GiNaC::pow(s, k % 2) * GiNaC::pow(1 - c * c, k / 2);
    candidate = candidate.expand();
    if (term_count(candidate) < term_count(best)) best = candidate;
  }
  return best;
}

ex ReadableTrig::rewrite(const ex& e) const {
  ex best = shorter_squares(e.expand());
  const int n = symbols_.dof();
  auto revolute_run = [&](int first, int last) {
    for (int j = first; j <= last; ++j)
      if (!symbols_.joint(j).revolute) return false;
    return true;
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (int first = 0; first < n; ++first)
      for (int last = first + 1; last < n; ++last) {
        if (!revolute_run(first, last)) continue;
        for (int mid = first; mid < last; ++mid) {
          const AngleSum& a = atom(first, mid);
          const AngleSum& b = atom(mid + 1, last);
          if (!best.has(a.cos) && !best.has(a.sin)) continue;
          if (!best.has(b.cos) && !best.has(b.sin)) continue;
          const ex candidate = fold(best, a, b, false);
          if (term_count(candidate) < term_count(best)) {
            best = candidate;
            changed = true;
          }
        }
      }
    // Differences of two joints (cos(q_2 - q_1), as couplings such as the parallelogram's make
    // them), where no sum shortens the entry further.
    for (const auto& [earlier, later] : allowed_differences_) {
      if (changed) break;
      if (!revolute_run(earlier, earlier) || !revolute_run(later, later)) continue;
      const AngleSum& a = atom(earlier, earlier);
      const AngleSum& b = atom(later, later);
      if (!best.has(a.cos) && !best.has(a.sin)) continue;
      if (!best.has(b.cos) && !best.has(b.sin)) continue;
      const ex candidate = fold(best, a, b, true);
      if (term_count(candidate) < term_count(best)) {
        best = candidate;
        changed = true;
      }
    }
  }
  return best;
}

ex ReadableTrig::normal_form(const ex& display) const {
  // Shorter sums first: c_{i..k} = c_i c_{i+1..k} - s_i s_{i+1..k}, s_{i..k} = s_i c_{i+1..k} +
  // c_i s_{i+1..k}, each in terms of single joints already.
  std::vector<std::pair<std::pair<int, int>, AngleSum>> sums(atoms_.begin(), atoms_.end());
  std::stable_sort(sums.begin(), sums.end(), [](const auto& a, const auto& b) {
    return a.first.second - a.first.first < b.first.second - b.first.first;
  });
  GiNaC::exmap expansion;
  for (const auto& [range, a] : sums) {
    if (range.first == range.second) continue;
    const JointSymbols& j = symbols_.joint(range.first);
    const AngleSum& rest = atom(range.first + 1, range.second);
    const ex cos_rest = ex(rest.cos).subs(expansion), sin_rest = ex(rest.sin).subs(expansion);
    expansion[a.cos] = (j.c * cos_rest - j.s * sin_rest).expand();
    expansion[a.sin] = (j.s * cos_rest + j.c * sin_rest).expand();
  }
  for (const auto& [key, a] : differences_) {
    const JointSymbols& later = symbols_.joint(key.first);
    const JointSymbols& earlier = symbols_.joint(key.second);
    expansion[a.cos] = (later.c * earlier.c + later.s * earlier.s).expand();
    expansion[a.sin] = (later.s * earlier.c - later.c * earlier.s).expand();
  }
  return trig_reduce(display.subs(expansion), symbols_);
}

}  // namespace dyngen::symbolic
