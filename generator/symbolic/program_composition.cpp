#include "symbolic/program_composition.hpp"

namespace dyngen::symbolic {

std::vector<GiNaC::ex> append_program(StraightLineProgram& into, const StraightLineProgram& from,
                                      const GiNaC::exmap& inputs) {
  GiNaC::exmap renamed = inputs;
  for (const Assignment& a : from.assignments())
    renamed[a.name] = into.define(a.value.subs(renamed));
  std::vector<GiNaC::ex> outputs;
  for (const GiNaC::ex& output : from.outputs()) outputs.push_back(output.subs(renamed));
  return outputs;
}

}  // namespace dyngen::symbolic
