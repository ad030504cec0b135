#include "model/chain_assembly.hpp"

#include <algorithm>

#include "model/inertia_check.hpp"
#include "model/input_error.hpp"
#include "model/joint_couplings.hpp"
#include "model/joint_geometry.hpp"
#include "model/loop_closures.hpp"
#include "model/vector_algebra.hpp"

namespace dyngen::model {

using GiNaC::ex;

namespace {

/// `body` (in a frame F) expressed in the frame where F sits at `t`.
LinkInertial moved(const LinkInertial& body, const ExactTransform& t) {
  LinkInertial r;
  r.mass = body.mass;
  const ExVec3 c = multiply(t.rotation, body.com);
  for (int i = 0; i < 3; ++i) r.com[i] = (c[i] + t.translation[i]).expand();
  // R I R^T: the tensor's axes turn with the frame.
  const ExMat3 ri = multiply(t.rotation, body.inertia);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      ex v = 0;
      for (int k = 0; k < 3; ++k) v += ri[i][k] * t.rotation[j][k];
      r.inertia[i][j] = v.expand();
    }
  return r;
}

/// Two rigid bodies in one frame as one (parallel axes about the common centre of mass).
LinkInertial combined(const LinkInertial& a, const LinkInertial& b) {
  LinkInertial r;
  r.mass = (a.mass + b.mass).expand();
  if (r.mass.is_zero()) {
    r.inertia = add(a.inertia, b.inertia);
    return r;
  }
  for (int i = 0; i < 3; ++i)
    r.com[i] = ((a.mass * a.com[i] + b.mass * b.com[i]) / r.mass).expand();
  const ExMat3 sa = steiner(sub(a.com, r.com));
  const ExMat3 sb = steiner(sub(b.com, r.com));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r.inertia[i][j] =
          (a.inertia[i][j] + a.mass * sa[i][j] + b.inertia[i][j] + b.mass * sb[i][j]).expand();
  return r;
}

bool is_identity(const ExactTransform& t) {
  for (int i = 0; i < 3; ++i) {
    if (!t.translation[i].is_zero()) return false;
    for (int k = 0; k < 3; ++k)
      if (!(t.rotation[i][k] - (i == k ? 1 : 0)).is_zero()) return false;
  }
  return true;
}

bool has_mass_or_inertia(const LinkInertial& link) {
  if (!link.mass.is_zero()) return true;
  for (const ExVec3& row : link.inertia)
    for (const ex& entry : row)
      if (!entry.is_zero()) return true;
  return false;
}

/// Whether joint i moves anything: a link it moves, the rotor it spins, or a rotor carried by a
/// link it moves (Siciliano et al., Sec. 7.1.1: the rotor of joint k rides on k's parent link).
bool moves_something(const RobotModel& robot, int i) {
  if (const auto& m = robot.joints[static_cast<size_t>(i)].motor;
      m && !(m->inertia.is_zero() && m->transverse_inertia.is_zero()))
    return true;
  for (int k = i; k < robot.dof(); ++k) {
    if (!robot.moves(i, k)) continue;
    const Joint& joint = robot.joints[static_cast<size_t>(k)];
    if (has_mass_or_inertia(joint.link)) return true;
    if (const auto& m = joint.motor;
        k > i && m &&
        !(m->mass.is_zero() && m->inertia.is_zero() && m->transverse_inertia.is_zero()))
      return true;
  }
  return false;
}

/// Fails at `merged` when the link it has just been merged into (`link`, both checked) belongs to
/// no rigid body: a massless body may break the triangle inequality alone (a lumped inertia), not
/// once it is part of a body with mass.
void check_merged(const LinkInertial& link, const InertialDescription& merged,
                  const std::string& opt_out) {
  if (const std::optional<std::string> problem =
          inertia_problem(link.inertia, !link.mass.is_zero()))
    throw InputError(merged.location, merged.path,
                     "merged with the link it is fixed to, the body is not physical: " + *problem +
                         " (" + opt_out + " accepts a published set as written)");
}

/// A merged link that a body kept as written is part of: when it is not physical, the warning
/// and the banner say so (as for a body that is not physical alone).
void note_merged(const LinkInertial& link, const InertialDescription& merged,
                 const std::string& opt_out, RobotModel& robot) {
  const std::optional<std::string> problem = inertia_problem(link.inertia, !link.mass.is_zero());
  if (!problem) return;
  const InputWarning warning{merged.location, merged.path,
                             opt_out +
                                 ": merged with the link it is fixed to, kept as written although "
                                 "not physical: " +
                                 *problem};
  robot.warnings.push_back(warning.text());
  if (std::find(robot.unchecked_bodies.begin(), robot.unchecked_bodies.end(), merged.path) ==
      robot.unchecked_bodies.end())
    robot.unchecked_bodies.push_back(merged.path);
}

/// Where the frame after an element of the description sits: in the link of a moving joint (its
/// index in RobotModel::joints) or the base, at `offset` from that link's frame.
struct Attachment {
  int link = kBaseLink;
  ExactTransform offset;
};

}  // namespace

LinkInertial in_parent_frame(const InertialDescription& inertial) {
  LinkInertial about_com;
  about_com.mass = inertial.mass;
  about_com.inertia = inertial.inertia;
  return moved(about_com, from_origin(inertial.frame));
}

void require_mass_properties(const RobotModel& robot, const std::string& needed_by) {
  if (!robot.kinematics_only()) return;
  const MissingInertial& missing = robot.missing_inertials.front();
  throw InputError(missing.location, "link[" + missing.link + "]",
                   "missing <inertial>: " + needed_by +
                       " needs the mass properties of every moving link; add them (dyngen "
                       "convert writes a robot.yaml with the fields to fill in), or generate "
                       "the kinematic functions only: --functions "
                       "forward_kinematics,jacobian,jacobian_dot_qd");
}

RobotModel assemble_robot(const RobotDescription& description) {
  RobotModel robot;
  robot.name = description.name;
  robot.source_file = description.source_file;
  robot.source_sha256 = description.source_sha256;
  robot.gravity = description.gravity;
  if (description.base) robot.base = from_origin(*description.base);
  robot.lengths = description.lengths;

  std::vector<Attachment> after(description.joints.size());
  // The attachment of the frame an element (or a named frame) with parent `parent` starts from.
  const auto start_of = [&](int parent, int index, const std::string& path) -> Attachment {
    if (parent == kPreviousJoint) parent = index - 1;
    if (parent < 0) return {};  // kBaseLink, or the first element's previous one
    if (parent >= index)
      throw InputError({description.source_file, 1, 1}, path,
                       "the parent is not written before the joint (parents come first)");
    return after[static_cast<size_t>(parent)];
  };
  std::vector<const ChainJoint*> moving;
  std::vector<int> moving_index(description.joints.size(), -1);  // element -> moving joint
  std::vector<bool> link_checked;  // per moving joint: every body merged into its link is checked
  const auto note_unchecked = [&](const std::optional<InertialDescription>& body) {
    if (body && body->accepted_unphysical) robot.unchecked_bodies.push_back(body->path);
  };
  for (size_t k = 0; k < description.joints.size(); ++k) {
    const ChainJoint& element = description.joints[k];
    const Attachment start = start_of(element.parent, static_cast<int>(k), element.path);
    const LinkInertial body = element.body ? in_parent_frame(*element.body) : LinkInertial{};
    const bool body_checked = !element.body || element.body->consistency_checked;
    note_unchecked(element.body);
    if (element.fixed) {
      after[k] = {start.link, compose(start.offset, from_origin(element.joint.origin))};
      if (start.link != kBaseLink) {
        const size_t target = static_cast<size_t>(start.link);
        LinkInertial& link = robot.joints[target].link;
        link = combined(link, moved(body, after[k].offset));
        link_checked[target] = link_checked[target] && body_checked;
        if (element.body && link_checked[target])
          check_merged(link, *element.body, description.unphysical_opt_out);
        else if (element.body)
          note_merged(link, *element.body, description.unphysical_opt_out, robot);
      }
      continue;
    }
    if (element.missing_inertial) robot.missing_inertials.push_back(*element.missing_inertial);
    Joint joint = element.joint;
    joint.placement = compose(start.offset, joint.placement);
    joint.parent = start.link;
    joint.link = body;
    after[k] = {robot.dof(), ExactTransform{}};
    moving_index[k] = robot.dof();
    robot.joints.push_back(joint);
    moving.push_back(&element);
    link_checked.push_back(body_checked);
  }
  if (robot.joints.empty())
    throw InputError({description.source_file, 1, 1}, "", "the chain has no moving joint");

  // The tool sits after the last element, which must be on the last moving joint's link.
  const Attachment end = after.back();
  const int last = robot.dof() - 1;
  if (end.link != last && (description.tool || description.payload))
    throw InputError(robot.joints.back().location, moving.back()->path,
                     "the tool (or payload) follows a fixed joint that is not on the link of the "
                     "last moving joint \"" +
                         robot.joints.back().name +
                         "\"; name a frame for it instead (frames:, docs/robot-format.md)");
  const ExactTransform trailing = end.link == last ? end.offset : ExactTransform{};
  const ExactTransform tool =
      description.tool ? compose(trailing, from_origin(*description.tool)) : trailing;
  if (description.payload) {
    LinkInertial& link = robot.joints.back().link;
    link = combined(link, moved(in_parent_frame(*description.payload), tool));
    note_unchecked(description.payload);
    if (link_checked.back() && description.payload->consistency_checked)
      check_merged(link, *description.payload, description.unphysical_opt_out);
    else
      note_merged(link, *description.payload, description.unphysical_opt_out, robot);
  }
  if (!is_identity(tool)) robot.tool = tool;

  for (const FrameDescription& frame : description.frames) {
    const Attachment start =
        start_of(frame.parent, static_cast<int>(description.joints.size()), frame.path);
    robot.frames.push_back(
        {frame.name, start.link, compose(start.offset, from_origin(frame.origin)), frame.location});
  }

  resolve_couplings(description, moving_index, robot);
  resolve_loops(description, robot);

  for (int i = 0; i < robot.dof() && !robot.kinematics_only(); ++i)
    if (!moves_something(robot, i))
      throw InputError(robot.joints[static_cast<size_t>(i)].location,
                       moving[static_cast<size_t>(i)]->path,
                       "joint \"" + robot.joints[static_cast<size_t>(i)].name +
                           "\" moves no mass and no inertia: its link and every link it carries "
                           "are massless, so B(q) would be singular; give one of them mass "
                           "properties (or a rotor inertia to the joint's motor)");
  return robot;
}

}  // namespace dyngen::model
