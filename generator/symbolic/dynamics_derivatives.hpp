// Exact partial derivatives of the joint torques tau(q, qd, qdd) of a straight-line program, by
// forward-mode differentiation of the program itself (program_differentiator.hpp): one pass per
// joint angle and one per joint rate, each naming only the derivatives its seed reaches (a link's
// kinematics does not depend on the joints after it), all sharing the program's intermediates.
// dtau/dqdd is B and is not formed.
#pragma once

#include "symbolic/joint_symbols.hpp"
#include "symbolic/straight_line_program.hpp"

namespace dyngen::symbolic {

/// `program`, whose outputs are n joint torques, with the derivatives appended and made its
/// outputs: dtau/dq then dtau/dqd, two n x n row-major blocks ([i n + j] = dtau_i / dx_j).
void differentiate_torques(StraightLineProgram& program, const SymbolTable& symbols);

}  // namespace dyngen::symbolic
