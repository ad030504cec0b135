// The regressor of the dynamics (Siciliano et al., *Robotics*, Sec. 7.2.2):
// tau = Y(q, qd, qdd) pi, with pi the standard parameter vector of dynamic_parameters.hpp
// (14 n entries, 15 n with friction offsets). Derived exactly from the link-frame Newton-Euler
// program with every standard parameter a symbol: tau is linear in pi, so column p of Y is d tau /
// d pi_p, obtained by forward differentiation of the program (it reuses the program's kinematic
// intermediates). Friction columns: qd_i, and the indicator symbols up_i (qd_i > 0) and down_i
// (qd_i < 0).
#pragma once

#include "model/robot_model.hpp"
#include "symbolic/dynamic_parameters.hpp"
#include "symbolic/joint_symbols.hpp"
#include "symbolic/straight_line_program.hpp"

namespace dyngen::symbolic {

/// The program whose outputs are Y, n x P row-major (P = standard_size()). `parameters` must be
/// symbolic (the standard entries are differentiated; marked lengths, if any, stay in the entries).
StraightLineProgram regressor_program(const model::RobotModel& robot, const SymbolTable& symbols,
                                      const DynamicParameters& parameters);

}  // namespace dyngen::symbolic
