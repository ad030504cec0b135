#include "model/chain_assembly.hpp"

#include "model/input_error.hpp"
#include "model/joint_geometry.hpp"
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

/// Whether joint i moves anything: a link from i on, the rotor it spins, or a rotor carried by
/// a link from i on (Siciliano et al., Sec. 7.1.1: rotor i+1 rides on link i).
bool moves_something(const std::vector<Joint>& joints, size_t i) {
  if (const auto& m = joints[i].motor;
      m && !(m->inertia.is_zero() && m->transverse_inertia.is_zero()))
    return true;
  for (size_t k = i; k < joints.size(); ++k) {
    if (has_mass_or_inertia(joints[k].link)) return true;
    if (const auto& m = joints[k].motor;
        k > i && m &&
        !(m->mass.is_zero() && m->inertia.is_zero() && m->transverse_inertia.is_zero()))
      return true;
  }
  return false;
}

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
  robot.lengths = description.lengths;

  ExactTransform pending;  // from the last moving link's frame (or the base) to the current one
  std::vector<const ChainJoint*> moving;
  for (const ChainJoint& element : description.joints) {
    const LinkInertial body = element.body ? in_parent_frame(*element.body) : LinkInertial{};
    if (element.fixed) {
      pending = compose(pending, from_origin(element.joint.origin));
      if (!robot.joints.empty())
        robot.joints.back().link = combined(robot.joints.back().link, moved(body, pending));
      continue;
    }
    if (element.missing_inertial) robot.missing_inertials.push_back(*element.missing_inertial);
    Joint joint = element.joint;
    joint.placement = compose(pending, joint.placement);
    joint.link = body;
    robot.joints.push_back(joint);
    moving.push_back(&element);
    pending = ExactTransform{};
  }
  if (robot.joints.empty())
    throw InputError({description.source_file, 1, 1}, "", "the chain has no moving joint");

  const ExactTransform tool =
      description.tool ? compose(pending, from_origin(*description.tool)) : pending;
  if (description.payload)
    robot.joints.back().link =
        combined(robot.joints.back().link, moved(in_parent_frame(*description.payload), tool));
  if (!is_identity(tool)) robot.tool = tool;

  for (size_t i = 0; i < robot.joints.size() && !robot.kinematics_only(); ++i)
    if (!moves_something(robot.joints, i))
      throw InputError(robot.joints[i].location, moving[i]->path,
                       "joint \"" + robot.joints[i].name +
                           "\" moves no mass and no inertia: its link and every link after it "
                           "are massless, so B(q) would be singular; give a link after it mass "
                           "properties (or a rotor inertia to the joint's motor)");
  return robot;
}

}  // namespace dyngen::model
