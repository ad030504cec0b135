#include "symbolic/common_products.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>
#include <unordered_map>
#include <unordered_set>

#include "symbolic/symbol_names.hpp"

namespace dyngen::symbolic {

using GiNaC::ex;

namespace {

bool has_symbol(const ex& e) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) return true;
  for (size_t i = 0; i < e.nops(); ++i)
    if (has_symbol(e.op(i))) return true;
  return false;
}

/// coefficient * product of factors (factor ids, sorted, repeated for powers).
struct Term {
  ex coefficient;
  std::vector<int> factors;
};

/// An assignment's value or an output, as terms when it is a sum of monomials.
struct Expression {
  ex original;
  std::optional<std::vector<Term>> terms;
};

class Factors {
 public:
  int id(const GiNaC::symbol& s, int slot) {
    const auto found = ids_.find(s.get_name());
    if (found != ids_.end()) return found->second;
    return add(s, slot);
  }
  int add(const GiNaC::symbol& s, int slot) {
    ids_.emplace(s.get_name(), static_cast<int>(symbols_.size()));
    symbols_.push_back(s);
    slots_.push_back(slot);
    return static_cast<int>(symbols_.size()) - 1;
  }
  const GiNaC::symbol& symbol(int id) const { return symbols_[static_cast<size_t>(id)]; }

  template <class Expressions>
  void renumber_canonically(Expressions& expressions) {
    std::vector<int> order(symbols_.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    std::sort(order.begin(), order.end(), [&](int x, int y) {
      const int sx = slot(x), sy = slot(y);
      if (sx != sy) return sx < sy;
      return symbol(x).get_name() < symbol(y).get_name();
    });
    std::vector<int> new_id(order.size());
    std::vector<GiNaC::symbol> symbols;
    std::vector<int> slots;
    for (size_t k = 0; k < order.size(); ++k) {
      new_id[static_cast<size_t>(order[k])] = static_cast<int>(k);
      symbols.push_back(symbol(order[k]));
      slots.push_back(slot(order[k]));
    }
    symbols_ = std::move(symbols);
    slots_ = std::move(slots);
    ids_.clear();
    for (size_t k = 0; k < symbols_.size(); ++k)
      ids_.emplace(symbols_[k].get_name(), static_cast<int>(k));
    for (auto& e : expressions) {
      if (!e.terms) continue;
      for (auto& t : *e.terms) {
        for (int& f : t.factors) f = new_id[static_cast<size_t>(f)];
        std::sort(t.factors.begin(), t.factors.end());
      }
    }
  }
  int slot(int id) const { return slots_[static_cast<size_t>(id)]; }

 private:
  std::map<std::string, int> ids_;
  std::vector<GiNaC::symbol> symbols_;
  std::vector<int> slots_;  // index of the defining assignment; -1 for inputs
};

/// The monomial `e` as a term, or nullopt.
std::optional<Term> monomial(const ex& e, Factors& factors,
                             const std::map<std::string, int>& temporaries) {
  Term t{1, {}};
  const auto factor = [&](const ex& f) -> bool {
    if (!has_symbol(f)) {
      t.coefficient *= f;
      return true;
    }
    ex base = f;
    long repeat = 1;
    if (GiNaC::is_a<GiNaC::power>(f)) {
      const ex exponent = f.op(1);
      if (!GiNaC::is_a<GiNaC::numeric>(exponent) ||
          !GiNaC::ex_to<GiNaC::numeric>(exponent).is_pos_integer() ||
          GiNaC::ex_to<GiNaC::numeric>(exponent).to_long() > 8)
        return false;
      base = f.op(0);
      repeat = GiNaC::ex_to<GiNaC::numeric>(exponent).to_long();
    }
    if (!GiNaC::is_a<GiNaC::symbol>(base)) return false;
    const GiNaC::symbol& s = GiNaC::ex_to<GiNaC::symbol>(base);
    const auto temporary = temporaries.find(s.get_name());
    const int id = factors.id(s, temporary == temporaries.end() ? -1 : temporary->second);
    for (long k = 0; k < repeat; ++k) t.factors.push_back(id);
    return true;
  };
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    for (size_t i = 0; i < e.nops(); ++i)
      if (!factor(e.op(i))) return std::nullopt;
  } else if (!factor(e)) {
    return std::nullopt;
  }
  std::sort(t.factors.begin(), t.factors.end());
  return t;
}

std::optional<std::vector<Term>> decompose(const ex& e, Factors& factors,
                                           const std::map<std::string, int>& temporaries) {
  std::vector<Term> terms;
  if (GiNaC::is_a<GiNaC::add>(e)) {
    for (size_t i = 0; i < e.nops(); ++i) {
      std::optional<Term> t = monomial(e.op(i), factors, temporaries);
      if (!t) return std::nullopt;
      terms.push_back(std::move(*t));
    }
  } else {
    std::optional<Term> t = monomial(e, factors, temporaries);
    if (!t) return std::nullopt;
    terms.push_back(std::move(*t));
  }
  return terms;
}

std::uint64_t key(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

/// Replaces one a and one b of `t` by p (the caller checked both are there).
void replace_pair(Term& t, int a, int b, int p) {
  t.factors.erase(std::find(t.factors.begin(), t.factors.end(), a));
  t.factors.erase(std::find(t.factors.begin(), t.factors.end(), b));
  t.factors.insert(std::upper_bound(t.factors.begin(), t.factors.end(), p), p);
}

bool contains_pair(const Term& t, int a, int b) {
  if (a == b) return std::count(t.factors.begin(), t.factors.end(), a) >= 2;
  return std::binary_search(t.factors.begin(), t.factors.end(), a) &&
         std::binary_search(t.factors.begin(), t.factors.end(), b);
}

ex rebuild(const Expression& e, const Factors& factors) {
  if (!e.terms) return e.original;
  ex sum = 0;
  for (const Term& t : *e.terms) {
    ex product = t.coefficient;
    for (const int f : t.factors) product *= factors.symbol(f);
    sum += product;
  }
  return sum;
}

}  // namespace

StraightLineProgram share_common_products(const StraightLineProgram& program) {
  if (program.products_shared) return program;
  const std::vector<Assignment>& assignments = program.assignments();
  std::map<std::string, int> temporaries;  // name -> slot
  for (size_t a = 0; a < assignments.size(); ++a)
    temporaries.emplace(assignments[a].name.get_name(), static_cast<int>(a));

  Factors factors;
  std::vector<Expression> expressions;  // assignments, then outputs
  for (const Assignment& a : assignments)
    expressions.push_back({a.value, decompose(a.value, factors, temporaries)});
  for (const ex& o : program.outputs())
    expressions.push_back({o, decompose(o, factors, temporaries)});

  // GiNaC's order of the terms of a sum changes from run to run, and with it the order of first
  // appearance: number the factors canonically (inputs by name, then temporaries by slot) so
  // that ties between equally frequent pairs break the same way in every run.
  factors.renumber_canonically(expressions);

  struct Pair {
    int a, b, id;
  };
  // Occurrences of each pair (once per term), kept current as terms change.
  std::unordered_map<std::uint64_t, int> count;
  std::unordered_set<std::uint64_t> in_term;
  const auto tally = [&](const Term& t, int sign) {
    if (t.factors.size() < 2) return;
    in_term.clear();
    for (size_t i = 0; i < t.factors.size(); ++i)
      for (size_t j = i + 1; j < t.factors.size(); ++j)
        if (in_term.insert(key(t.factors[i], t.factors[j])).second)
          count[key(t.factors[i], t.factors[j])] += sign;
  };
  for (const Expression& e : expressions)
    if (e.terms)
      for (const Term& t : *e.terms) tally(t, +1);
  std::vector<Pair> pairs;
  for (;;) {
    std::uint64_t best = 0;
    int best_count = 1;
    for (const auto& [k, c] : count)
      if (c > best_count || (c == best_count && c > 1 && k < best)) {
        best = k;
        best_count = c;
      }
    if (best_count < 2) break;
    const int a = static_cast<int>(best >> 32), b = static_cast<int>(best & 0xffffffffu);
    const int p =
        factors.add(GiNaC::symbol(symbol_names::kSharedProduct + std::to_string(pairs.size())),
                    std::max(factors.slot(a), factors.slot(b)));
    pairs.push_back({a, b, p});
    for (Expression& e : expressions) {
      if (!e.terms) continue;
      for (Term& t : *e.terms)
        if (contains_pair(t, a, b)) {
          tally(t, -1);
          replace_pair(t, a, b, p);
          tally(t, +1);
        }
    }
  }

  // Each product right after the last of its factors (inputs: before everything).
  std::map<int, std::vector<const Pair*>> after;  // slot -> pairs, in creation order
  for (const Pair& pair : pairs) after[factors.slot(pair.id)].push_back(&pair);
  StraightLineProgram out;
  const auto emit_pairs = [&](int slot) {
    const auto found = after.find(slot);
    if (found == after.end()) return;
    for (const Pair* pair : found->second)
      out.append(factors.symbol(pair->id), factors.symbol(pair->a) * factors.symbol(pair->b));
  };
  emit_pairs(-1);
  for (size_t a = 0; a < assignments.size(); ++a) {
    out.append(assignments[a].name, rebuild(expressions[a], factors));
    emit_pairs(static_cast<int>(a));
  }
  std::vector<ex> outputs;
  for (size_t k = 0; k < program.outputs().size(); ++k)
    outputs.push_back(rebuild(expressions[assignments.size() + k], factors));
  out.set_outputs(outputs);
  out.products_shared = true;
  return out;
}

}  // namespace dyngen::symbolic
