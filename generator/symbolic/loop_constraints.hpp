// The loop closures of a closed mechanism (model::LoopClosure; Siciliano et al., *Robotics*,
// Sec. 7.3.3: a closed chain is its open tree plus the constraints that close it), as programs on
// the tree's coordinates, stacked loop after loop (model::LoopClosure::rows() each):
//   phi(q)        point loops: p_a - p_b (world; a planar_point loop the two in-plane
//                 components); frame loops: p_a - p_b, then 1/2 vee(R_a R_b^T - R_b R_a^T),
//                 zero exactly at coincidence and whose rate there is omega_a - omega_b;
//   J_c(q)        the matching rows of J_a - J_b (world-aligned frame Jacobians), so that the
//                 velocity constraint is J_c qd = 0 (for the position rows, d phi / dt = J_c qd);
//   Jdot_c qd     the same rows of Jdot_a qd - Jdot_b qd: the acceleration constraint is
//                 J_c qdd + Jdot_c qd = 0.
#pragma once

#include <vector>

#include "model/robot_model.hpp"
#include "symbolic/joint_symbols.hpp"
#include "symbolic/straight_line_program.hpp"

namespace dyngen::symbolic {

/// The loops' rows in all (the sum of model::LoopClosure::rows()).
int loop_rows(const model::RobotModel& robot);
StraightLineProgram loop_residual_program(const model::RobotModel& robot,
                                          const SymbolTable& symbols);
/// Outputs J_c, loop_rows() x n row-major.
StraightLineProgram loop_jacobian_program(const model::RobotModel& robot,
                                          const SymbolTable& symbols);
StraightLineProgram loop_jacobian_dot_qd_program(const model::RobotModel& robot,
                                                 const SymbolTable& symbols);

}  // namespace dyngen::symbolic
