#include "model/loop_closures.hpp"

#include <string>
#include <vector>

#include "model/input_error.hpp"

namespace dyngen::model {

namespace {

std::string frame_list(const RobotModel& robot) {
  std::string list;
  for (const NamedFrame& f : robot.frames) list += (list.empty() ? "" : ", ") + f.name;
  return list.empty() ? "none" : list;
}

int frame_named(const RobotModel& robot, const LoopDescription& loop, const std::string& name) {
  for (size_t f = 0; f < robot.frames.size(); ++f)
    if (robot.frames[f].name == name) return static_cast<int>(f);
  throw InputError(loop.location, loop.path + ".frames",
                   "no frame named \"" + name + "\" (the frames: " + frame_list(robot) + ")");
}

/// The independent coordinates that move frame f, as a membership mask over the tree's joints: a
/// coupled joint moves the frame through the joints it follows, and a locked one (a coupling with
/// no terms) not at all.
std::vector<bool> movers(const RobotModel& robot, int f) {
  std::vector<bool> moving(static_cast<size_t>(robot.dof()), false);
  const int link = robot.frames[static_cast<size_t>(f)].link;
  for (int j = 0; j < robot.dof() && link >= 0; ++j) {
    if (!robot.moves(j, link)) continue;
    const std::optional<JointCoupling>& coupling = robot.joints[static_cast<size_t>(j)].coupling;
    if (!coupling) moving[static_cast<size_t>(j)] = true;
    for (const CouplingTerm& term : coupling ? coupling->terms : std::vector<CouplingTerm>{})
      moving[static_cast<size_t>(term.joint)] = true;
  }
  return moving;
}

LoopClosure resolved_loop(const RobotModel& robot, const LoopDescription& written) {
  for (const LoopClosure& earlier : robot.loops)
    if (earlier.name == written.name)
      throw InputError(written.location, written.path + ".name",
                       "duplicate loop name \"" + written.name + "\"");
  LoopClosure loop;
  loop.name = written.name;
  loop.frame_a = frame_named(robot, written, written.frame_a);
  loop.frame_b = frame_named(robot, written, written.frame_b);
  loop.constraint = written.constraint;
  loop.normal_axis = written.normal_axis;
  loop.location = written.location;
  if (movers(robot, loop.frame_a) == movers(robot, loop.frame_b))
    throw InputError(written.location, written.path + ".frames",
                     "frames \"" + written.frame_a + "\" and \"" + written.frame_b +
                         "\" move together (no independent joint moves one without the other: "
                         "they are on one link, or only locked joints separate them): the loop "
                         "closes nothing; name frames on the two branches it joins");
  return loop;
}

int actuated_joint(const RobotModel& robot, const RobotDescription& description,
                   const std::string& name) {
  for (int j = 0; j < robot.dof(); ++j) {
    const Joint& joint = robot.joints[static_cast<size_t>(j)];
    if (joint.name != name) continue;
    if (joint.coupling)
      throw InputError(description.actuated_location, "actuated",
                       "\"" + name +
                           "\" is coupled to other joints; an actuated joint is "
                           "independent");
    for (const int earlier : robot.actuated)
      if (earlier == j)
        throw InputError(description.actuated_location, "actuated",
                         "\"" + name + "\" is listed twice");
    return j;
  }
  throw InputError(description.actuated_location, "actuated",
                   "no moving joint named \"" + name + "\"");
}

void check_actuation(const RobotDescription& description, const RobotModel& robot) {
  if (robot.loops.empty() && !robot.actuated.empty())
    throw InputError(description.actuated_location, "actuated",
                     "the robot has no loops: every joint is actuated (leave actuated: out)");
  if (robot.loops.empty()) return;
  int equations = 0;
  for (const LoopClosure& loop : robot.loops) equations += loop.rows();
  const int coordinates = static_cast<int>(robot.independent_joints().size());
  const LoopDescription& last = description.loops.back();
  if (equations > coordinates)
    throw InputError(last.location, last.path,
                     "the loops have " + std::to_string(equations) + " equations, more than the " +
                         std::to_string(coordinates) +
                         " joints they constrain (use planar_point for a planar loop)");
  if (robot.actuated.empty())
    throw InputError(last.location, last.path,
                     "a robot with loops lists its actuated joints (actuated: [...]); the others "
                     "are passive");
  const int mobility = coordinates - equations;
  if (static_cast<int>(robot.actuated.size()) != mobility)
    throw InputError(
        description.actuated_location, "actuated",
        std::to_string(robot.actuated.size()) +
            " actuated joints for a mechanism "
            "with " +
            std::to_string(mobility) + " degrees of freedom (" + std::to_string(coordinates) +
            " joints, " + std::to_string(equations) + " loop equations): the loops would be " +
            (static_cast<int>(robot.actuated.size()) > mobility ? "over" : "under") + "-actuated");
}

}  // namespace

void resolve_loops(const RobotDescription& description, RobotModel& robot) {
  for (const LoopDescription& written : description.loops)
    robot.loops.push_back(resolved_loop(robot, written));
  for (const std::string& name : description.actuated)
    robot.actuated.push_back(actuated_joint(robot, description, name));
  check_actuation(description, robot);
}

}  // namespace dyngen::model
