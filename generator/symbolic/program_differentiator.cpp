#include "symbolic/program_differentiator.hpp"

#include <map>
#include <string>

namespace dyngen::symbolic {

using GiNaC::ex;

ProgramDifferentiator::ProgramDifferentiator(StraightLineProgram& program, GiNaC::exmap seeds)
    : program_(program), seeds_(std::move(seeds)) {}

ex ProgramDifferentiator::temporary_derivative(const GiNaC::symbol& temp) {
  const auto found = temp_derivatives_.find(temp);
  if (found != temp_derivatives_.end()) return found->second;
  // Copy the definition: differentiating it appends to the program, which may move its storage.
  const ex* definition = program_.definition(temp);
  const ex value = definition != nullptr ? *definition : ex(0);
  const ex d = definition != nullptr ? program_.define(derivative(value)) : ex(0);
  temp_derivatives_.emplace(temp, d);
  return d;
}

ex ProgramDifferentiator::derivative(const ex& expr) {
  // Chain rule over the symbols of expr: inputs by their seeds, temporaries recursively.
  // Symbols in name order, so that new intermediates are numbered the same in every run
  // (GiNaC's own ordering follows hash values).
  std::map<std::string, ex> symbols;
  for (GiNaC::const_preorder_iterator it = expr.preorder_begin(); it != expr.preorder_end(); ++it)
    if (GiNaC::is_a<GiNaC::symbol>(*it))
      symbols.emplace(GiNaC::ex_to<GiNaC::symbol>(*it).get_name(), *it);
  ex d = 0;
  for (const auto& [name, s] : symbols) {
    const auto seed = seeds_.find(s);
    const ex ds =
        seed != seeds_.end() ? seed->second : temporary_derivative(GiNaC::ex_to<GiNaC::symbol>(s));
    if (!ds.is_zero()) d += expr.diff(GiNaC::ex_to<GiNaC::symbol>(s)) * ds;
  }
  return d.expand();
}

GiNaC::exmap partial_seeds(const SymbolTable& symbols, int joint) {
  const JointSymbols& js = symbols.joint(joint);
  if (js.revolute) return {{js.s, js.c}, {js.c, -js.s}};
  return {{js.q, 1}};
}

GiNaC::exmap time_seeds(const SymbolTable& symbols) {
  GiNaC::exmap seeds;
  for (int i = 0; i < symbols.dof(); ++i) {
    const JointSymbols& js = symbols.joint(i);
    if (js.revolute) {
      seeds[js.s] = js.c * js.qd;
      seeds[js.c] = -js.s * js.qd;
    } else {
      seeds[js.q] = js.qd;
    }
  }
  return seeds;
}

}  // namespace dyngen::symbolic
