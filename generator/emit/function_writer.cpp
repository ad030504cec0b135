#include "emit/function_writer.hpp"

#include <fmt/format.h>

#include <cmath>
#include <tuple>

#include "emit/smooth_friction.hpp"
#include "model/exact_number.hpp"
#include "symbolic/common_products.hpp"

namespace dyngen::emit {

using GiNaC::ex;
using symbolic::StraightLineProgram;

namespace {

void collect_symbol_names(const ex& e, std::set<std::string>& names) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    names.insert(GiNaC::ex_to<GiNaC::symbol>(e).get_name());
    return;
  }
  for (size_t i = 0; i < e.nops(); ++i) collect_symbol_names(e.op(i), names);
}

}  // namespace

FunctionWriter::FunctionWriter(const symbolic::SymbolTable& symbols,
                               const symbolic::DynamicParameters& parameters)
    : symbols_(symbols), parameters_(parameters), printer_(symbol_names(symbols, parameters)) {}

OpCount FunctionWriter::cost(const StraightLineProgram& original, int symmetric_n) const {
  const StraightLineProgram program = symbolic::share_common_products(original);
  std::set<std::string> used;
  const std::vector<bool> live = live_assignments(program, symmetric_n, used);
  OpCount ops;
  trig_preamble(used, ops);
  for (size_t a = 0; a < live.size(); ++a)
    if (live[a]) ops += CppPrinter::count(program.assignments()[a].value);
  for (size_t k = 0; k < program.outputs().size(); ++k)
    if (!is_lower(k, symmetric_n)) ops += CppPrinter::count(program.outputs()[k]);
  return ops;
}

std::string FunctionWriter::body(const StraightLineProgram& original,
                                 const std::vector<OutputArray>& outs,
                                 const std::vector<std::string>& inputs, OpCount& ops,
                                 int symmetric_n) const {
  const StraightLineProgram program = symbolic::share_common_products(original);
  std::set<std::string> used;
  const std::vector<bool> live = live_assignments(program, symmetric_n, used);
  std::string code;
  code += trig_preamble(used, ops);
  code += smooth_friction_preamble(used);
  for (const std::string& input : inputs)
    if (!input_used(input, used)) code += fmt::format("  (void){};\n", input);
  const std::string computed = statements(program, outs, live, ops, symmetric_n);
  return code + ops_comment(ops) + computed;
}

SuppliedTrigBody FunctionWriter::body_with_supplied_trig(const StraightLineProgram& original,
                                                         const std::vector<OutputArray>& outs,
                                                         const std::vector<std::string>& inputs,
                                                         OpCount& ops, int symmetric_n) const {
  const StraightLineProgram program = symbolic::share_common_products(original);
  std::set<std::string> used;
  const std::vector<bool> live = live_assignments(program, symmetric_n, used);
  SuppliedTrigBody result;
  std::string reads;
  std::tie(result.fill, reads) = supplied_trig(used, ops);
  reads += smooth_friction_preamble(used);
  for (const std::string& input : inputs)
    if (!input_used(input, used))
      reads += fmt::format("  (void){};\n", input == "q" ? "trig" : input);
  const std::string computed = statements(program, outs, live, ops, symmetric_n);
  result.body = reads + ops_comment(ops) + computed;
  return result;
}

std::string FunctionWriter::statements(const StraightLineProgram& program,
                                       const std::vector<OutputArray>& outs,
                                       const std::vector<bool>& live, OpCount& ops,
                                       int symmetric_n) const {
  const std::vector<ex>& outputs = program.outputs();
  const auto& assignments = program.assignments();
  std::string text;
  for (size_t a = 0; a < assignments.size(); ++a) {
    if (!live[a]) continue;
    ops += CppPrinter::count(assignments[a].value);
    text += fmt::format("  const T {} = {};\n", assignments[a].name.get_name(),
                        printer_.print(assignments[a].value));
  }
  size_t k = 0;
  for (const OutputArray& out : outs)
    for (size_t local = 0; local < out.size; ++local, ++k) {
      if (is_lower(k, symmetric_n)) {
        const size_t n = static_cast<size_t>(symmetric_n);
        text += fmt::format("  {}[{}] = {}[{}];\n", out.name, local, out.name,
                            (local % n) * n + local / n);
        continue;
      }
      ops += CppPrinter::count(outputs[k]);
      text += fmt::format("  {}[{}] = {};\n", out.name, local, printer_.print(outputs[k]));
    }
  return text;
}

std::string FunctionWriter::ops_comment(const OpCount& ops) {
  return fmt::format("  // Total ops: {} ({} mul, {} add, {} div, {} trig)\n", ops.total(),
                     ops.multiplications, ops.additions, ops.divisions, ops.trig);
}

std::vector<bool> FunctionWriter::live_assignments(const StraightLineProgram& program,
                                                   int symmetric_n, std::set<std::string>& used) {
  const std::vector<ex>& outputs = program.outputs();
  for (size_t k = 0; k < outputs.size(); ++k)
    if (!is_lower(k, symmetric_n)) collect_symbol_names(outputs[k], used);
  const auto& assignments = program.assignments();
  std::vector<bool> live(assignments.size(), false);
  for (size_t a = assignments.size(); a-- > 0;) {
    if (!used.count(assignments[a].name.get_name())) continue;
    live[a] = true;
    collect_symbol_names(assignments[a].value, used);
  }
  return live;
}

bool FunctionWriter::is_lower(size_t k, int n) {
  if (n <= 0 || k >= static_cast<size_t>(n) * static_cast<size_t>(n)) return false;
  return k / static_cast<size_t>(n) > k % static_cast<size_t>(n);
}

std::map<std::string, std::string> FunctionWriter::symbol_names(
    const symbolic::SymbolTable& symbols, const symbolic::DynamicParameters& parameters) {
  std::map<std::string, std::string> names;
  for (size_t k = 0; k < parameters.symbols().size(); ++k)
    names[parameters.symbols()[k].get_name()] = fmt::format("params[{}]", k);
  for (int i = 0; i < symbols.dof(); ++i) {
    const symbolic::JointSymbols& js = symbols.joint(i);
    names[js.q.get_name()] = fmt::format("q[{}]", i);
    names[js.qd.get_name()] = fmt::format("qd[{}]", i);
    names[js.qdd.get_name()] = fmt::format("qdd[{}]", i);
    names[js.moving_positive.get_name()] = fmt::format("(qd[{}] > T(0) ? T(1) : T(0))", i);
    names[js.moving_negative.get_name()] = fmt::format("(qd[{}] < T(0) ? T(1) : T(0))", i);
  }
  return names;
}

bool FunctionWriter::input_used(const std::string& input, const std::set<std::string>& used) const {
  if (input == "params") {
    for (const GiNaC::symbol& p : parameters_.symbols())
      if (used.count(p.get_name())) return true;
    return false;
  }
  if (input != "q" && input != "qd" && input != "qdd") {
    // An array input whose symbols are named as its entries, e.g. wrenches[3].
    const auto first = used.lower_bound(input + "[");
    return first != used.end() && first->compare(0, input.size() + 1, input + "[") == 0;
  }
  if (input == "q")
    for (const symbolic::AngleFollower& f : symbols_.followers())
      if (used.count(f.s.get_name()) || used.count(f.c.get_name())) return true;
  for (int i = 0; i < symbols_.dof(); ++i) {
    const symbolic::JointSymbols& js = symbols_.joint(i);
    if (input == "q" &&
        (used.count(js.q.get_name()) || used.count(js.s.get_name()) || used.count(js.c.get_name())))
      return true;
    if (input == "qd" &&
        (used.count(js.qd.get_name()) || used.count(js.moving_positive.get_name()) ||
         used.count(js.moving_negative.get_name()) ||
         (js.smooth_coulomb && (used.count(js.smooth_coulomb->get_name()) ||
                                used.count(js.smooth_coulomb_rate->get_name())))))
      return true;
    if (input == "qdd" && used.count(js.qdd.get_name())) return true;
  }
  return false;
}

// The smooth Coulomb shapes and rates a body reads, each computed once from qd.
std::string FunctionWriter::smooth_friction_preamble(const std::set<std::string>& used) const {
  std::string decl, usings;
  for (int i = 0; i < symbols_.dof(); ++i) {
    const symbolic::JointSymbols& js = symbols_.joint(i);
    if (!js.smooth_coulomb) continue;
    const bool shape = used.count(js.smooth_coulomb->get_name()) > 0;
    const bool rate = used.count(js.smooth_coulomb_rate->get_name()) > 0;
    if (!shape && !rate) continue;
    const model::SmoothCoulomb& model = *parameters_.friction(i).smooth;
    const std::string these = smooth_coulomb_usings(model);
    if (usings.find(these) == std::string::npos) usings += these;
    decl += smooth_coulomb_locals(model, fmt::format("qd[{}]", i),
                                  shape ? js.smooth_coulomb->get_name() : "",
                                  rate ? js.smooth_coulomb_rate->get_name() : "");
  }
  return usings + decl;
}

// sin and cos of each joint angle are computed once, and only where used.
std::string FunctionWriter::trig_preamble(const std::set<std::string>& used, OpCount& ops) const {
  std::string decl;
  for (int i = 0; i < symbols_.dof(); ++i) {
    const symbolic::JointSymbols& js = symbols_.joint(i);
    if (!js.revolute) continue;
    if (used.count(js.s.get_name())) {
      decl += fmt::format("  const T {} = sin(q[{}]);\n", js.s.get_name(), i);
      ++ops.trig;
    }
    if (used.count(js.c.get_name())) {
      decl += fmt::format("  const T {} = cos(q[{}]);\n", js.c.get_name(), i);
      ++ops.trig;
    }
  }
  for (const symbolic::AngleFollower& f : symbols_.followers()) {
    const bool sine = used.count(f.s.get_name()) > 0, cosine = used.count(f.c.get_name()) > 0;
    if (!sine && !cosine) continue;
    const std::string angle = follower_angle(f, ops);
    if (sine) decl += fmt::format("  const T {} = sin({});\n", f.s.get_name(), angle);
    if (cosine) decl += fmt::format("  const T {} = cos({});\n", f.c.get_name(), angle);
    ops.trig += (sine ? 1 : 0) + (cosine ? 1 : 0);
  }
  if (decl.empty()) return decl;
  return "  using std::cos;\n  using std::sin;\n" + decl;
}

std::pair<std::string, std::string> FunctionWriter::supplied_trig(const std::set<std::string>& used,
                                                                  OpCount& ops) const {
  std::string fill, reads;
  const auto entry = [&](const GiNaC::symbol& symbol, const char* array, int index,
                         const std::string& value) {
    if (!used.count(symbol.get_name())) return;
    fill += fmt::format("  trig.{}[{}] = {};\n", array, index, value);
    reads += fmt::format("  const T {} = trig.{}[{}];\n", symbol.get_name(), array, index);
    ++ops.trig;
  };
  bool reads_q = false;
  for (int i = 0; i < symbols_.dof(); ++i) {
    const symbolic::JointSymbols& js = symbols_.joint(i);
    reads_q = reads_q || used.count(js.q.get_name()) > 0;
    if (!js.revolute) continue;
    entry(js.s, "s", i, fmt::format("sin(q[{}])", i));
    entry(js.c, "c", i, fmt::format("cos(q[{}])", i));
  }
  const std::vector<symbolic::AngleFollower>& followers = symbols_.followers();
  for (size_t k = 0; k < followers.size(); ++k) {
    const symbolic::AngleFollower& f = followers[k];
    if (!used.count(f.s.get_name()) && !used.count(f.c.get_name())) continue;
    const std::string angle = follower_angle(f, ops);
    const int index = symbols_.dof() + static_cast<int>(k);
    entry(f.s, "s", index, fmt::format("sin({})", angle));
    entry(f.c, "c", index, fmt::format("cos({})", angle));
  }
  if (!fill.empty()) fill = "  using std::cos;\n  using std::sin;\n" + fill;
  if (reads_q) {  // a prismatic joint's position, as q[i] in the body
    for (int i = 0; i < symbols_.dof(); ++i)
      if (used.count(symbols_.joint(i).q.get_name()))
        fill += fmt::format("  trig.q[{0}] = q[{0}];\n", i);
    reads += "  const T* q = trig.q;\n";
  }
  // A body that reads no joint position (a Cartesian robot's Jacobian) is still passed a
  // JointTrig: value-initialised, since GCC warns about an uninitialised one passed by reference.
  if (fill.empty()) fill = "  (void)q;\n  trig = JointTrig<T>();\n";
  return {fill, reads};
}

int FunctionWriter::revolute_angles() const {
  int count = 2 * static_cast<int>(symbols_.followers().size());
  for (int i = 0; i < symbols_.dof(); ++i) count += symbols_.joint(i).revolute ? 2 : 0;
  return count;
}

int FunctionWriter::trig_angles() const {
  return symbols_.dof() + static_cast<int>(symbols_.followers().size());
}

std::string FunctionWriter::joint_trig_body() const {
  std::string text = "  using std::cos;\n  using std::sin;\n";
  for (int i = 0; i < symbols_.dof(); ++i) {
    text += fmt::format("  trig.q[{0}] = q[{0}];\n", i);
    if (symbols_.joint(i).revolute)
      text += fmt::format("  trig.s[{0}] = sin(q[{0}]);\n  trig.c[{0}] = cos(q[{0}]);\n", i);
    else
      text += fmt::format("  trig.s[{0}] = T(0);\n  trig.c[{0}] = T(1);\n", i);
  }
  OpCount unused;
  const std::vector<symbolic::AngleFollower>& followers = symbols_.followers();
  for (size_t k = 0; k < followers.size(); ++k) {
    const std::string angle = follower_angle(followers[k], unused);
    text += fmt::format("  trig.s[{0}] = sin({1});\n  trig.c[{0}] = cos({1});\n",
                        symbols_.dof() + static_cast<int>(k), angle);
  }
  return text;
}

// sum_k a_k q[k] + offset, as C++ (counted once per function even if both sin and cos use it).
std::string FunctionWriter::follower_angle(const symbolic::AngleFollower& f, OpCount& ops) {
  std::vector<model::SignedTerm> terms;
  for (const auto& [joint, coefficient] : f.terms) {
    const double k = model::to_double(coefficient);
    terms.push_back(CppPrinter::scaled(k, fmt::format("q[{}]", joint)));
    if (std::fabs(k) != 1.0) ++ops.multiplications;
  }
  if (!f.offset.is_zero()) {
    const double b = model::to_double(f.offset);
    terms.push_back({b < 0, CppPrinter::literal(std::fabs(b))});
  }
  ops.additions += static_cast<int>(terms.size()) - 1;
  return model::signed_sum(terms);
}

}  // namespace dyngen::emit
