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

}  // namespace

ReadableTrig::ReadableTrig(const SymbolTable& symbols) : symbols_(symbols) {}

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

std::string ReadableTrig::angle_of(const std::string& name, bool& is_cosine) const {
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
// of the rest of its terms. K c_A c_B - K s_A s_B (times any common factor) becomes K c_{A+B},
// K s_A c_B + K c_A s_B becomes K s_{A+B}; K is made of the terms present in both groups.
ex ReadableTrig::fold(const ex& e, const AngleSum& a, const AngleSum& b) const {
  using Key = std::array<int, 4>;
  const std::array<GiNaC::symbol, 4> base = {a.cos, a.sin, b.cos, b.sin};
  const AngleSum& sum = atom(a.first, b.last);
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
  auto pass = [&](bool cosine) {
    std::vector<Key> keys;
    for (const auto& entry : groups) keys.push_back(entry.first);
    for (const Key& k : keys) {
      Key partner = k, rest = k;
      if (cosine) {  // c_A c_B with s_A s_B
        if (k[0] < 1 || k[2] < 1) continue;
        partner = {k[0] - 1, k[1] + 1, k[2] - 1, k[3] + 1};
        rest = {k[0] - 1, k[1], k[2] - 1, k[3]};
      } else {  // s_A c_B with c_A s_B
        if (k[1] < 1 || k[2] < 1) continue;
        partner = {k[0] + 1, k[1] - 1, k[2] - 1, k[3] + 1};
        rest = {k[0], k[1] - 1, k[2] - 1, k[3]};
      }
      const auto other = groups.find(partner);
      if (other == groups.end()) continue;
      const ex shared = common(groups[k], other->second, cosine ? -1 : 1);
      if (shared.is_zero()) continue;
      groups[k] = (groups[k] - shared).expand();
      other->second = (other->second - (cosine ? -shared : shared)).expand();
      folded += shared * monomial(rest) * (cosine ? sum.cos : sum.sin);
    }
  };
  pass(true);
  pass(false);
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
          const ex candidate = fold(best, a, b);
          if (term_count(candidate) < term_count(best)) {
            best = candidate;
            changed = true;
          }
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
  return trig_reduce(display.subs(expansion), symbols_);
}

}  // namespace dyngen::symbolic
