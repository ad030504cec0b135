#include "symbolic/regressor.hpp"

#include <stdexcept>

#include "symbolic/program_differentiator.hpp"
#include "symbolic/recursive_dynamics.hpp"

namespace dyngen::symbolic {

using GiNaC::ex;

StraightLineProgram regressor_program(const model::RobotModel& robot, const SymbolTable& symbols,
                                      const DynamicParameters& parameters) {
  if (!parameters.is_symbolic())
    throw std::logic_error("regressor_program needs symbolic dynamic parameters");
  const size_t n = static_cast<size_t>(robot.dof());
  const size_t columns = static_cast<size_t>(parameters.standard_size());
  const size_t link_columns = n * DynamicParameters::kPerLink;
  std::vector<ex> qd, qdd;
  for (size_t i = 0; i < n; ++i) {
    qd.push_back(symbols.joint(static_cast<int>(i)).qd);
    qdd.push_back(symbols.joint(static_cast<int>(i)).qdd);
  }
  StraightLineProgram program;
  const std::vector<ex> tau =
      newton_euler_classical(program, robot, symbols, parameters, qd, qdd, true);
  std::vector<ex> y(n * columns, 0);
  for (size_t p = 0; p < link_columns; ++p) {
    ProgramDifferentiator column(program, {{parameters.symbols()[p], 1}});
    for (size_t i = 0; i < n; ++i) y[i * columns + p] = column.derivative(tau[i]);
  }
  // Friction: tau_f,i = Fv_i qd_i + Fcp_i [qd_i > 0] + Fcn_i [qd_i < 0], or with a smooth
  // Coulomb friction Fv_i qd_i + Fs_i sigma_i(qd_i) (Fcn_i unused).
  for (size_t i = 0; i < n; ++i) {
    const JointSymbols& js = symbols.joint(static_cast<int>(i));
    const size_t f = link_columns + i * DynamicParameters::kPerJoint;
    y[i * columns + f] = js.qd;
    // + Fo_i, the constant friction torque, where the vector has the offsets.
    if (parameters.has_friction_offsets())
      y[i * columns + static_cast<size_t>(parameters.friction_offset_index(static_cast<int>(i)))] =
          1;
    if (js.smooth_coulomb) {
      y[i * columns + f + 1] = *js.smooth_coulomb;
      continue;
    }
    y[i * columns + f + 1] = js.moving_positive;
    y[i * columns + f + 2] = js.moving_negative;
  }
  program.set_outputs(y);
  return program;
}

}  // namespace dyngen::symbolic
