#include "symbolic/dynamics_derivatives.hpp"

#include <vector>

#include "symbolic/program_differentiator.hpp"

namespace dyngen::symbolic {

using GiNaC::ex;

void differentiate_torques(StraightLineProgram& program, const SymbolTable& symbols) {
  const int n = symbols.dof();
  const std::vector<ex> tau = program.outputs();
  std::vector<ex> by_angle(static_cast<size_t>(n) * static_cast<size_t>(n), ex(0));
  std::vector<ex> by_rate(by_angle.size(), ex(0));
  const auto column = [&](GiNaC::exmap seeds, std::vector<ex>& block, int j) {
    ProgramDifferentiator d(program, std::move(seeds));
    for (int i = 0; i < n; ++i)
      block[static_cast<size_t>(i * n + j)] = d.derivative(tau[static_cast<size_t>(i)]);
  };
  for (int j = 0; j < n; ++j) column(partial_seeds(symbols, j), by_angle, j);
  for (int j = 0; j < n; ++j) column({{symbols.joint(j).qd, 1}}, by_rate, j);
  std::vector<ex> outputs = by_angle;
  outputs.insert(outputs.end(), by_rate.begin(), by_rate.end());
  program.set_outputs(std::move(outputs));
}

}  // namespace dyngen::symbolic
