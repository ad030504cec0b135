#include "symbolic/base_parameters.hpp"

#include <algorithm>
#include <optional>
#include <random>
#include <stdexcept>
#include <unordered_map>

#include "symbolic/modular_echelon.hpp"

namespace dyngen::symbolic {

using GiNaC::ex;

namespace {

/// Exact value of a program's outputs at one state: every input symbol given a number, every
/// temporary evaluated once, in order. Values are GiNaC expressions so that irrational constants
/// of the geometry (sqrt(2)/2 from a 45-degree frame) stay exact; they are numbers otherwise.
class ProgramEvaluator {
 public:
  explicit ProgramEvaluator(const StraightLineProgram& program) : program_(program) {}

  std::vector<ex> outputs(const std::unordered_map<std::string, ex>& inputs) {
    values_ = inputs;
    // Only the temporaries the outputs read (in order, so every operand is ready).
    std::unordered_map<std::string, bool> needed;
    std::vector<const Assignment*> live;
    auto mark = [&](const ex& e) {
      for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
        if (GiNaC::is_a<GiNaC::symbol>(*it))
          needed[GiNaC::ex_to<GiNaC::symbol>(*it).get_name()] = true;
    };
    for (const ex& o : program_.outputs()) mark(o);
    const auto& assignments = program_.assignments();
    std::vector<bool> use(assignments.size(), false);
    for (size_t a = assignments.size(); a-- > 0;) {
      if (!needed.count(assignments[a].name.get_name())) continue;
      use[a] = true;
      mark(assignments[a].value);
    }
    for (size_t a = 0; a < assignments.size(); ++a)
      if (use[a]) values_[assignments[a].name.get_name()] = value(assignments[a].value);
    std::vector<ex> result;
    for (const ex& o : program_.outputs()) result.push_back(value(o));
    return result;
  }

 private:
  ex value(const ex& e) const {
    if (GiNaC::is_a<GiNaC::numeric>(e)) return e;
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
      const auto found = values_.find(GiNaC::ex_to<GiNaC::symbol>(e).get_name());
      if (found == values_.end())
        throw std::logic_error("base parameters: no value for " +
                               GiNaC::ex_to<GiNaC::symbol>(e).get_name());
      return found->second;
    }
    if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
      const bool sum = GiNaC::is_a<GiNaC::add>(e);
      ex r = sum ? 0 : 1;
      for (size_t i = 0; i < e.nops(); ++i) r = sum ? r + value(e.op(i)) : r * value(e.op(i));
      return GiNaC::is_a<GiNaC::numeric>(r) ? r : r.expand();
    }
    if (GiNaC::is_a<GiNaC::power>(e)) {
      const ex r = GiNaC::pow(value(e.op(0)), e.op(1));
      return GiNaC::is_a<GiNaC::numeric>(r) ? r : r.expand();
    }
    return e;  // a constant such as sqrt(2)
  }

  const StraightLineProgram& program_;
  std::unordered_map<std::string, ex> values_;
};

/// Thrown by the elimination over the marked lengths when an entry outgrows kMaxFormulaTerms.
struct FormulasTooLarge {};

/// e in normal form; over the marked lengths, within the budget (FormulasTooLarge otherwise).
ex simplified(const ex& e) {
  if (GiNaC::is_a<GiNaC::numeric>(e)) return e;
  const ex normal = e.normal();
  const ex numerator = normal.numer();
  if (GiNaC::is_a<GiNaC::add>(numerator) && numerator.nops() > kMaxFormulaTerms)
    throw FormulasTooLarge{};
  return normal;
}

/// Random states with rational sines and cosines, reproducible across runs and platforms (the
/// raw mt19937 sequence is standardized; its distributions are not).
class ExactStates {
 public:
  /// `rests`: every third state has every joint at rest (qd = 0), where the Coulomb torques
  /// vanish and a friction offset does not: without such states the two Coulomb columns add up to
  /// the offset's column and the offset would be regrouped into them (wrong at rest).
  ExactStates(const SymbolTable& symbols, std::unordered_map<std::string, ex> constants, bool rests)
      : symbols_(symbols), constants_(std::move(constants)), rests_(rests) {}

  std::unordered_map<std::string, ex> next() {
    std::unordered_map<std::string, ex> in = constants_;
    const bool at_rest = rests_ && count_++ % 3 == 2;
    for (int i = 0; i < symbols_.dof(); ++i) {
      const JointSymbols& js = symbols_.joint(i);
      const GiNaC::numeric t(small(9), 1 + static_cast<long>(rng_() % 9));
      if (js.revolute) {
        in[js.s.get_name()] = 2 * t / (1 + t * t);
        in[js.c.get_name()] = (1 - t * t) / (1 + t * t);
      } else {
        in[js.q.get_name()] = t;
      }
      long rate = small(3);
      if (rate == 0) rate = 1;  // the Coulomb columns need a direction
      if (at_rest) rate = 0;
      in[js.qd.get_name()] = rate;
      in[js.qdd.get_name()] = small(3);
      in[js.moving_positive.get_name()] = rate > 0 ? 1 : 0;
      in[js.moving_negative.get_name()] = rate < 0 ? 1 : 0;
      // A smooth Coulomb shape: a value of its own, as generic as the others (it is a
      // transcendental function of the rate, independent of every other column).
      if (js.smooth_coulomb)
        in[js.smooth_coulomb->get_name()] = at_rest ? ex(0) : ex(GiNaC::numeric(small(9), 10));
    }
    // An angle follower's sine and cosine: a point of the unit circle of their own (the same
    // rational parametrisation), as generic as the joints'.
    for (const AngleFollower& f : symbols_.followers()) {
      const GiNaC::numeric t(small(9), 1 + static_cast<long>(rng_() % 9));
      in[f.s.get_name()] = 2 * t / (1 + t * t);
      in[f.c.get_name()] = (1 - t * t) / (1 + t * t);
    }
    return in;
  }

 private:
  long small(long bound) {
    return static_cast<long>(rng_() % static_cast<unsigned long>(2 * bound + 1)) - bound;
  }
  const SymbolTable& symbols_;
  std::unordered_map<std::string, ex> constants_;
  std::mt19937 rng_{20261213u};
  bool rests_;
  unsigned count_ = 0;
};

/// Reduced row echelon form, built one row at a time.
class EchelonForm {
 public:
  explicit EchelonForm(size_t columns) : columns_(columns) {}

  void add(std::vector<ex> row) {
    for (size_t k = 0; k < pivots_.size(); ++k) {
      const ex& factor = row[pivots_[k]];
      if (factor.is_zero()) continue;
      const ex f = factor;
      for (size_t c = 0; c < columns_; ++c)
        if (!rows_[k][c].is_zero()) row[c] = simplified(row[c] - f * rows_[k][c]);
    }
    size_t pivot = 0;
    while (pivot < columns_ && row[pivot].is_zero()) ++pivot;
    if (pivot == columns_) return;  // dependent on the rows so far
    const ex inverse = simplified(1 / row[pivot]);
    for (size_t c = pivot; c < columns_; ++c)
      if (!row[c].is_zero()) row[c] = simplified(row[c] * inverse);
    for (auto& other : rows_) {  // keep the form reduced
      const ex f = other[pivot];
      if (f.is_zero()) continue;
      for (size_t c = pivot; c < columns_; ++c)
        if (!row[c].is_zero()) other[c] = simplified(other[c] - f * row[c]);
    }
    // Keep the rows ordered by pivot column.
    size_t at = 0;
    while (at < pivots_.size() && pivots_[at] < pivot) ++at;
    pivots_.insert(pivots_.begin() + static_cast<long>(at), pivot);
    rows_.insert(rows_.begin() + static_cast<long>(at), std::move(row));
  }

  /// The form of rows already reduced (modular_reduced_echelon_form's, in pivot order).
  static EchelonForm from_reduced(size_t columns, std::vector<std::vector<ex>> rows) {
    EchelonForm form(columns);
    for (std::vector<ex>& row : rows) {
      size_t pivot = 0;
      while (pivot < columns && row[pivot].is_zero()) ++pivot;
      form.pivots_.push_back(pivot);
      form.rows_.push_back(std::move(row));
    }
    return form;
  }

  size_t rank() const { return pivots_.size(); }
  const std::vector<size_t>& pivots() const { return pivots_; }
  const ex& entry(size_t row, size_t column) const { return rows_[row][column]; }

 private:
  size_t columns_;
  std::vector<size_t> pivots_;
  std::vector<std::vector<ex>> rows_;
};

/// The reduced row echelon form of the sampled rows, computed separately on each block of the
/// regressor: rows (joints) and columns (parameters) linked by an entry that is not zero at every
/// sample. Joints on different branches from the base (two arms of a dual-arm robot on a fixed
/// body) share no column, so each block is reduced alone: the result is the one elimination of
/// all rows gives, at a fraction of the cost (it grows like the cube of the size).
class SplitEchelonForm {
 public:
  /// `rows`: the samples' rows in `order` (row k is joint k % n); `nonzero`: per entry of Y
  /// (joint-major, standard column order), whether it was nonzero at some sample.
  /// `modular`: each block by modular_reduced_echelon_form where its entries are rational
  /// (the same form, without the exact elimination's growing fractions), exactly otherwise.
  SplitEchelonForm(const std::vector<std::vector<ex>>& rows, size_t n,
                   const std::vector<bool>& nonzero, const std::vector<size_t>& order,
                   bool modular) {
    const size_t columns = order.size();
    // Union-find over n joints and `columns` positions.
    std::vector<size_t> up(n + columns);
    for (size_t k = 0; k < up.size(); ++k) up[k] = k;
    const auto find = [&](size_t k) {
      while (up[k] != k) k = up[k] = up[up[k]];
      return k;
    };
    for (size_t i = 0; i < n; ++i)
      for (size_t c = 0; c < columns; ++c)
        if (nonzero[i * columns + order[c]]) up[find(i)] = find(n + c);
    std::vector<size_t> block_of_root(up.size(), columns + n);
    block_.assign(columns, 0);
    local_.assign(columns, 0);
    for (size_t c = 0; c < columns; ++c) {
      size_t& block = block_of_root[find(n + c)];
      if (block == columns + n) {
        block = positions_.size();
        positions_.emplace_back();
      }
      block_[c] = block;
      local_[c] = positions_[block].size();
      positions_[block].push_back(c);
    }
    std::vector<std::vector<std::vector<ex>>> block_rows(positions_.size());
    for (size_t r = 0; r < rows.size(); ++r) {
      const size_t joint = r % n;
      const size_t root = find(joint);
      if (root == joint && block_of_root[root] == columns + n) continue;  // a joint with no column
      const size_t block = block_of_root[root];
      std::vector<ex> local(positions_[block].size());
      for (size_t k = 0; k < local.size(); ++k) local[k] = rows[r][positions_[block][k]];
      block_rows[block].push_back(std::move(local));
    }
    for (size_t block = 0; block < positions_.size(); ++block) {
      const size_t width = positions_[block].size();
      if (modular)
        if (std::optional<std::vector<std::vector<ex>>> reduced =
                modular_reduced_echelon_form(block_rows[block], width)) {
          forms_.push_back(EchelonForm::from_reduced(width, std::move(*reduced)));
          continue;
        }
      forms_.emplace_back(width);
      for (std::vector<ex>& row : block_rows[block]) forms_.back().add(std::move(row));
    }
    for (size_t block = 0; block < forms_.size(); ++block)
      for (size_t row = 0; row < forms_[block].rank(); ++row)
        pivots_.push_back({positions_[block][forms_[block].pivots()[row]], block, row});
    std::sort(pivots_.begin(), pivots_.end(),
              [](const Pivot& a, const Pivot& b) { return a.position < b.position; });
  }

  /// The pivot columns' positions in `order`, ascending.
  std::vector<size_t> pivots() const {
    std::vector<size_t> p;
    for (const Pivot& pivot : pivots_) p.push_back(pivot.position);
    return p;
  }
  /// Entry of the b-th pivot row (as pivots() lists them) in the column at position d.
  ex entry(size_t b, size_t d) const {
    const Pivot& pivot = pivots_[b];
    if (block_[d] != pivot.block) return 0;
    return forms_[pivot.block].entry(pivot.row, local_[d]);
  }

 private:
  struct Pivot {
    size_t position, block, row;
  };
  std::vector<size_t> block_, local_;  ///< per position in `order`: its block and index there
  std::vector<std::vector<size_t>> positions_;  ///< per block: its positions, ascending
  std::vector<EchelonForm> forms_;
  std::vector<Pivot> pivots_;
};

/// The base parameters the reduced form gives: each pivot column's parameter plus the exact
/// multiples of the dependent columns it absorbs, listed in the standard order.
BaseParameters grouping(const SplitEchelonForm& echelon, const std::vector<size_t>& order,
                        const DynamicParameters& parameters) {
  const size_t columns = order.size();
  const std::vector<size_t> pivots = echelon.pivots();  // positions in `order`
  std::vector<bool> is_pivot(columns, false);
  for (size_t p : pivots) is_pivot[p] = true;
  std::vector<size_t> rows(pivots.size());
  for (size_t b = 0; b < rows.size(); ++b) rows[b] = b;
  std::sort(rows.begin(), rows.end(),
            [&](size_t a, size_t b) { return order[pivots[a]] < order[pivots[b]]; });
  BaseParameters base;
  for (const size_t b : rows) {
    const int index = static_cast<int>(order[pivots[b]]);
    base.independent.push_back(index);
    std::vector<std::pair<int, ex>> terms{{index, 1}};
    // Column d = sum_b entry(b, d) column(pivot b), so pi_d joins base b with that coefficient.
    std::vector<std::pair<int, ex>> joined;
    for (size_t d = pivots[b] + 1; d < columns; ++d)
      if (!is_pivot[d] && !echelon.entry(b, d).is_zero())
        joined.emplace_back(static_cast<int>(order[d]), echelon.entry(b, d));
    std::sort(joined.begin(), joined.end(),
              [](const auto& x, const auto& y) { return x.first < y.first; });
    terms.insert(terms.end(), joined.begin(), joined.end());
    const std::string& name = parameters.names()[static_cast<size_t>(index)];
    base.names.push_back(terms.size() > 1 ? name + "R" : name);
    base.combination.push_back(std::move(terms));
  }
  return base;
}

/// The first column (position in `order`) that is not its combination of the pivot columns in
/// one of `samples` (each the rows of a fresh sample, in `order`, `columns` wide), or none.
std::optional<size_t> failed_regrouping(const SplitEchelonForm& echelon, size_t columns,
                                        const std::vector<std::vector<std::vector<ex>>>& samples) {
  const std::vector<size_t> pivots = echelon.pivots();
  std::vector<bool> is_pivot(columns, false);
  for (size_t p : pivots) is_pivot[p] = true;
  for (const auto& rows : samples)
    for (const std::vector<ex>& row : rows) {
      for (size_t d = 0; d < columns; ++d) {
        if (is_pivot[d]) continue;
        ex combined = 0;
        for (size_t b = 0; b < pivots.size(); ++b) combined += echelon.entry(b, d) * row[pivots[b]];
        if (!simplified(combined - row[d]).is_zero()) return d;
      }
    }
  return std::nullopt;
}

}  // namespace

namespace {

/// base_parameters() with the marked lengths as `lengths` gives them (their symbols, or values).
BaseParameters base_parameters_at(const StraightLineProgram& regressor, const SymbolTable& symbols,
                                  const DynamicParameters& parameters,
                                  const std::unordered_map<std::string, ex>& lengths) {
  const size_t n = static_cast<size_t>(symbols.dof());
  const size_t columns = static_cast<size_t>(parameters.standard_size());
  ProgramEvaluator evaluate(regressor);
  ExactStates states(symbols, lengths, parameters.has_friction_offsets());
  // The order in which columns are offered: per link the inertia entries with Iyy after Ixx and
  // Izz, then the first moments, then mz and m, then the rotor; friction last. Greedy in this
  // order keeps the parameters Khalil's grouping keeps (Izz1R = Izz1 + ..., XXR = Ixx - Iyy) and
  // regroups masses and Iyy into them.
  std::vector<size_t> order;
  const size_t per_link[DynamicParameters::kPerLink] = {4, 5, 6, 8, 9, 7, 1, 2, 3, 0, 10};
  // Every link of the tree (a coupled robot has more links than coordinates, n).
  const size_t links = static_cast<size_t>(parameters.links());
  for (size_t link = 0; link < links; ++link)
    for (const size_t k : per_link) order.push_back(link * DynamicParameters::kPerLink + k);
  for (size_t c = links * DynamicParameters::kPerLink; c < columns; ++c) order.push_back(c);

  auto sample = [&] { return evaluate.outputs(states.next()); };
  auto permuted_row = [&](const std::vector<ex>& y, size_t i) {
    std::vector<ex> row(columns);
    for (size_t c = 0; c < columns; ++c) row[c] = y[i * columns + order[c]];
    return row;
  };
  auto permuted_rows = [&](const std::vector<ex>& y) {
    std::vector<std::vector<ex>> rows;
    for (size_t i = 0; i < n; ++i) rows.push_back(permuted_row(y, i));
    return rows;
  };
  // Enough samples to reach the full rank with margin: the rank stops growing long before.
  const size_t samples = (columns + n - 1) / n + 4;
  std::vector<std::vector<ex>> sampled_rows;
  std::vector<bool> nonzero(n * columns, false);
  for (size_t s = 0; s < samples; ++s) {
    const std::vector<ex> y = sample();
    for (size_t k = 0; k < y.size(); ++k)
      if (!y[k].is_zero()) nonzero[k] = true;
    for (std::vector<ex>& row : permuted_rows(y)) sampled_rows.push_back(std::move(row));
  }
  const std::vector<ex> first_check = sample(), second_check = sample();
  for (const std::vector<ex>* y : {&first_check, &second_check})
    for (size_t k = 0; k < y->size(); ++k)
      if (!nonzero[k] && !(*y)[k].is_zero())
        throw std::runtime_error(
            "base parameters: an entry of Y zero at every sample is not zero "
            "at a fresh one (please report)");
  // Modular first (fast); if the grouping does not hold at the fresh samples (a reconstruction
  // that settled on a wrong fraction), reduced again exactly.
  for (const bool modular : {true, false}) {
    const SplitEchelonForm echelon(sampled_rows, n, nonzero, order, modular);
    BaseParameters base = grouping(echelon, order, parameters);
    for (size_t k = 0; k < nonzero.size(); ++k) base.zero_entries.push_back(!nonzero[k]);
    const std::optional<size_t> broken = failed_regrouping(
        echelon, columns, {permuted_rows(first_check), permuted_rows(second_check)});
    if (!broken) return base;
    if (!modular)
      throw std::runtime_error("base parameters: the regrouping of " +
                               parameters.names()[order[*broken]] +
                               " does not hold at a fresh sample (please report)");
  }
  throw std::logic_error("base parameters: unreachable");
}

}  // namespace

BaseParameters base_parameters(const StraightLineProgram& regressor, const SymbolTable& symbols,
                               const DynamicParameters& parameters) {
  // Marked lengths that are parameters (--symbolic-params) stay symbols where the budget allows:
  // the elimination then runs over the rational functions of them, and the regrouping
  // coefficients are exact formulas in the lengths (Izz1R = Izz1 + a1^2 m2 + ...), right for
  // every value the generated code is given. Otherwise, and beyond the budget, the robot file's
  // lengths.
  std::unordered_map<std::string, ex> symbolic_lengths, file_lengths;
  for (int k = parameters.standard_size(); k < parameters.size(); ++k) {
    const std::string& name = parameters.names()[static_cast<size_t>(k)];
    symbolic_lengths[name] = parameters.symbols()[static_cast<size_t>(k)];
    file_lengths[name] = parameters.values()[static_cast<size_t>(k)];
  }
  if (!symbolic_lengths.empty()) {
    try {
      BaseParameters base = base_parameters_at(regressor, symbols, parameters, symbolic_lengths);
      base.formulas_in_lengths = true;
      return base;
    } catch (const FormulasTooLarge&) {
    }
  }
  return base_parameters_at(regressor, symbols, parameters, file_lengths);
}

}  // namespace dyngen::symbolic
