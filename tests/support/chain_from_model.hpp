// Test helper: the runtime's numeric Chain for an exact RobotModel.
#pragma once

#include "dyngen/chain.hpp"
#include "model/robot_model.hpp"

namespace dyngen {

/// The numeric chain of `model`: every exact constant rounded to the nearest double
/// (model::to_double), the frame convention mapped to pre/axis/post by model::joint_geometry, the
/// motor defaults (rotor at the joint origin, spinning about the joint axis) applied by
/// model::motor_position_in_parent / motor_axis_in_parent. A joint without a motor gets a zero
/// rotor; no tool gives the identity. The tree (each joint's parent, resolved by
/// RobotModel::parent), the base placement, the named frames and the world-frame gravity map one
/// to one. Throws std::invalid_argument if a value is not a real constant.
Chain chain_from_model(const model::RobotModel& model);

}  // namespace dyngen
