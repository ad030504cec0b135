// Couplings as written (model::CouplingDescription, on the file's elements) to the model's
// (model::JointCoupling, on moving joints): every coupling expressed in independent joints only,
// checked for what the reduced model can represent exactly.
#pragma once

#include <vector>

#include "model/chain_assembly.hpp"
#include "model/robot_model.hpp"

namespace dyngen::model {

/// Sets Joint::coupling of each coupled moving joint of `robot` (assembled from `description`;
/// `moving_index[k]` is element k's moving joint, -1 for a fixed one). A coupling that names a
/// coupled joint is resolved through it. Throws InputError, located at the coupling, for a
/// coupling that names a fixed joint, couplings that depend on themselves (the cycle spelled
/// out), a non-rational coefficient, or a revolute joint coupled to a prismatic one.
void resolve_couplings(const RobotDescription& description, const std::vector<int>& moving_index,
                       RobotModel& robot);

}  // namespace dyngen::model
