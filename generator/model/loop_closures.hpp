// Loop closures as written (frames and joints by name) to the model's (indices), with the checks
// that a closed mechanism must pass before anything is derived for it.
#pragma once

#include "model/chain_assembly.hpp"
#include "model/robot_model.hpp"

namespace dyngen::model {

/// Sets robot.loops and robot.actuated from `description` (robot.frames and the couplings
/// already assembled). Throws InputError, located at the loop (or the actuated list), for an
/// unknown frame, a loop between two frames of one link (no joint moves one without the other:
/// it closes nothing), two loops of one name, more loop equations than the model has coordinates,
/// actuated joints that are unknown, coupled, repeated or given without loops, loops without
/// actuated joints, and an actuated count that is not the mechanism's mobility (coordinates minus
/// loop equations: the loop would be over- or under-actuated).
void resolve_loops(const RobotDescription& description, RobotModel& robot);

}  // namespace dyngen::model
