#include "symbolic/kinematics.hpp"

#include "symbolic/program_differentiator.hpp"
#include "symbolic/vector_algebra.hpp"

namespace dyngen::symbolic {

using GiNaC::ex;
using model::ExMat3;
using model::ExVec3;

ExMat3 axis_rotation(const ExVec3& a, const ex& s, const ex& c) {
  ExMat3 r;
  const ExMat3 skew{ExVec3{0, -a[2], a[1]}, ExVec3{a[2], 0, -a[0]}, ExVec3{-a[1], a[0], 0}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r[i][j] = ((i == j ? c : ex(0)) + s * skew[i][j] + (1 - c) * a[i] * a[j]).expand();
  return r;
}

ExactTransform link_transform(const model::Joint& joint, const JointSymbols& symbols) {
  const model::JointGeometry g = model::joint_geometry(joint);
  ExactTransform motion;
  if (symbols.revolute)
    motion.rotation = axis_rotation(g.axis, symbols.s, symbols.c);
  else
    motion.translation = scale(symbols.q, g.axis);
  return model::compose(model::compose(g.pre, motion), g.post);
}

MotionAxis motion_axis_in_link(const model::Joint& joint) {
  const model::JointGeometry g = model::joint_geometry(joint);
  // The axis does not move under its own motion, so in the link frame it is Post^T axis; the
  // joint-frame origin (on the axis) sits at -Post^T p_post, hence the origin of link frame i
  // moves with omega x (Post^T p_post).
  const ExMat3 post_t = transpose(g.post.rotation);
  const ExVec3 axis = model::multiply(post_t, g.axis);
  MotionAxis m;
  if (joint.type == model::JointType::kRevolute) {
    m.angular = axis;
    m.linear = cross(axis, model::multiply(post_t, g.post.translation));
  } else {
    m.angular = {0, 0, 0};
    m.linear = axis;
  }
  return m;
}

namespace {

ExactTransform define_transform(const ExactTransform& t, StraightLineProgram& program) {
  ExactTransform named;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) named.rotation[i][j] = program.define(t.rotation[i][j]);
    named.translation[i] = program.define(t.translation[i]);
  }
  return named;
}

ExVec3 define_vector(const ExVec3& v, StraightLineProgram& program) {
  return {program.define(v[0]), program.define(v[1]), program.define(v[2])};
}

}  // namespace

ChainFrames chain_frames(const model::RobotModel& robot, const SymbolTable& symbols,
                         StraightLineProgram& program) {
  ChainFrames frames;
  frames.link.push_back(ExactTransform{});
  for (int i = 0; i < robot.dof(); ++i) {
    const model::Joint& joint = robot.joints[static_cast<size_t>(i)];
    const model::JointGeometry g = model::joint_geometry(joint);
    const ExactTransform joint_frame = model::compose(frames.link.back(), g.pre);
    frames.joint_axis.push_back(
        define_vector(model::multiply(joint_frame.rotation, g.axis), program));
    frames.joint_point.push_back(define_vector(joint_frame.translation, program));
    const ExactTransform a = link_transform(joint, symbols.joint(i));
    frames.link.push_back(define_transform(model::compose(frames.link.back(), a), program));
  }
  const ExactTransform tool = robot.tool ? *robot.tool : ExactTransform{};
  frames.tool = define_transform(model::compose(frames.link.back(), tool), program);
  return frames;
}

StraightLineProgram forward_kinematics_program(const model::RobotModel& robot,
                                               const SymbolTable& symbols) {
  StraightLineProgram program;
  const ChainFrames frames = chain_frames(robot, symbols, program);
  std::vector<ex> pose;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) pose.push_back(frames.tool.rotation[i][j]);
    pose.push_back(frames.tool.translation[i]);
  }
  for (int j = 0; j < 4; ++j) pose.push_back(j == 3 ? 1 : 0);
  program.set_outputs(pose);
  return program;
}

StraightLineProgram jacobian_program(const model::RobotModel& robot, const SymbolTable& symbols) {
  StraightLineProgram program;
  const ChainFrames frames = chain_frames(robot, symbols, program);
  const int n = robot.dof();
  std::vector<ex> jac(static_cast<size_t>(6 * n), 0);
  for (int i = 0; i < n; ++i) {
    const ExVec3& z = frames.joint_axis[static_cast<size_t>(i)];
    ExVec3 linear = z, angular{0, 0, 0};
    if (robot.joints[static_cast<size_t>(i)].type == model::JointType::kRevolute) {
      linear = cross(z, sub(frames.tool.translation, frames.joint_point[static_cast<size_t>(i)]));
      angular = z;
    }
    for (int r = 0; r < 3; ++r) {
      jac[static_cast<size_t>(r * n + i)] = linear[r];
      jac[static_cast<size_t>((r + 3) * n + i)] = angular[r];
    }
  }
  program.set_outputs(jac);
  return program;
}

StraightLineProgram jacobian_dot_qd_program(const model::RobotModel& robot,
                                            const SymbolTable& symbols) {
  StraightLineProgram program = jacobian_program(robot, symbols);
  const std::vector<ex> jac = program.outputs();
  ProgramDifferentiator time(program, time_seeds(symbols));
  const int n = robot.dof();
  std::vector<ex> out(6, 0);
  for (int r = 0; r < 6; ++r) {
    ex sum = 0;
    for (int c = 0; c < n; ++c)
      sum += time.derivative(jac[static_cast<size_t>(r * n + c)]) * symbols.joint(c).qd;
    out[static_cast<size_t>(r)] = sum.expand();
  }
  program.set_outputs(out);
  return program;
}

}  // namespace dyngen::symbolic
