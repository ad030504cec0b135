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
  frames.link.push_back(robot.base);
  for (int i = 0; i < robot.dof(); ++i) {
    const model::Joint& joint = robot.joints[static_cast<size_t>(i)];
    const model::JointGeometry g = model::joint_geometry(joint);
    const ExactTransform& parent = frames.link[static_cast<size_t>(robot.parent(i) + 1)];
    const ExactTransform joint_frame = model::compose(parent, g.pre);
    frames.joint_axis.push_back(
        define_vector(model::multiply(joint_frame.rotation, g.axis), program));
    frames.joint_point.push_back(define_vector(joint_frame.translation, program));
    const ExactTransform a = link_transform(joint, symbols.joint(i));
    frames.link.push_back(define_transform(model::compose(parent, a), program));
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

std::vector<ex> point_jacobian(const model::RobotModel& robot, const ChainFrames& frames, int link,
                               const model::ExVec3& point) {
  const int n = robot.dof();
  std::vector<ex> jac(static_cast<size_t>(6 * n), 0);
  for (int i = 0; i < n; ++i) {
    if (link < 0 || !robot.moves(i, link)) continue;  // another branch: the column is zero
    const ExVec3& z = frames.joint_axis[static_cast<size_t>(i)];
    ExVec3 linear = z, angular{0, 0, 0};
    if (robot.joints[static_cast<size_t>(i)].type == model::JointType::kRevolute) {
      linear = cross(z, sub(point, frames.joint_point[static_cast<size_t>(i)]));
      angular = z;
    }
    for (int r = 0; r < 3; ++r) {
      jac[static_cast<size_t>(r * n + i)] = linear[r];
      jac[static_cast<size_t>((r + 3) * n + i)] = angular[r];
    }
  }
  return jac;
}

StraightLineProgram jacobian_program(const model::RobotModel& robot, const SymbolTable& symbols) {
  StraightLineProgram program;
  const ChainFrames frames = chain_frames(robot, symbols, program);
  program.set_outputs(point_jacobian(robot, frames, robot.dof() - 1, frames.tool.translation));
  return program;
}

namespace {

/// world <- the named frame, named in `program`.
ExactTransform named_frame_pose(const ChainFrames& frames, const model::NamedFrame& frame,
                                StraightLineProgram& program) {
  return define_transform(
      model::compose(frames.link[static_cast<size_t>(frame.link + 1)], frame.placement), program);
}

/// d/dt along qd of every entry of `entries` (functions of q named in `program`), the
/// derivatives of the temporaries named in `program`.
std::vector<ex> time_derivatives(StraightLineProgram& program, const std::vector<ex>& entries,
                                 const SymbolTable& symbols) {
  ProgramDifferentiator time(program, time_seeds(symbols));
  std::vector<ex> out;
  out.reserve(entries.size());
  for (const ex& entry : entries) out.push_back(time.derivative(entry));
  return out;
}

/// `jac` (rows x n, row-major, functions of q named in `program`) differentiated along qd and
/// contracted with qd: row r of Jdot qd is sum_c d(jac_{r c})/dt qd_c.
std::vector<ex> time_derivative_times_qd(StraightLineProgram& program, const std::vector<ex>& jac,
                                         const SymbolTable& symbols, int n) {
  const std::vector<ex> jdot = time_derivatives(program, jac, symbols);
  const size_t rows = jac.size() / static_cast<size_t>(n);
  std::vector<ex> out(rows, 0);
  for (size_t r = 0; r < rows; ++r) {
    ex sum = 0;
    for (int c = 0; c < n; ++c)
      sum += jdot[r * static_cast<size_t>(n) + static_cast<size_t>(c)] * symbols.joint(c).qd;
    out[r] = sum.expand();
  }
  return out;
}

}  // namespace

StraightLineProgram frame_poses_program(const model::RobotModel& robot, const SymbolTable& symbols,
                                        const std::vector<int>& chosen) {
  StraightLineProgram program;
  const ChainFrames frames = chain_frames(robot, symbols, program);
  std::vector<ex> poses;
  for (int f : chosen) {
    const ExactTransform pose =
        named_frame_pose(frames, robot.frames[static_cast<size_t>(f)], program);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) poses.push_back(pose.rotation[i][j]);
      poses.push_back(pose.translation[i]);
    }
    for (int j = 0; j < 4; ++j) poses.push_back(j == 3 ? 1 : 0);
  }
  program.set_outputs(poses);
  return program;
}

std::vector<ex> frame_jacobian(const model::RobotModel& robot, const ChainFrames& frames,
                               const model::NamedFrame& frame, FrameAxes axes,
                               StraightLineProgram& program) {
  const ExactTransform pose = named_frame_pose(frames, frame, program);
  std::vector<ex> jac = point_jacobian(robot, frames, frame.link, pose.translation);
  if (axes == FrameAxes::kWorldAligned) return jac;
  // The same twist in the frame's own axes: R^T times each 3-row block, column by column.
  const size_t n = static_cast<size_t>(robot.dof());
  std::vector<ex> local(jac.size(), 0);
  for (size_t block = 0; block < 2; ++block)
    for (size_t c = 0; c < n; ++c)
      for (size_t r = 0; r < 3; ++r) {
        ex sum = 0;
        for (size_t k = 0; k < 3; ++k) sum += pose.rotation[k][r] * jac[(3 * block + k) * n + c];
        local[(3 * block + r) * n + c] = program.define(sum.expand());
      }
  return local;
}

StraightLineProgram frame_jacobians_program(const model::RobotModel& robot,
                                            const SymbolTable& symbols,
                                            const std::vector<int>& chosen, FrameAxes axes) {
  StraightLineProgram program;
  const ChainFrames frames = chain_frames(robot, symbols, program);
  std::vector<ex> stacked;
  for (int f : chosen) {
    const std::vector<ex> jac =
        frame_jacobian(robot, frames, robot.frames[static_cast<size_t>(f)], axes, program);
    stacked.insert(stacked.end(), jac.begin(), jac.end());
  }
  program.set_outputs(stacked);
  return program;
}

std::vector<ex> frame_wrench_torques(const model::RobotModel& robot, const SymbolTable& symbols,
                                     const std::vector<int>& chosen,
                                     const std::vector<GiNaC::symbol>& wrenches,
                                     StraightLineProgram& program) {
  const ChainFrames frames = chain_frames(robot, symbols, program);
  const size_t n = static_cast<size_t>(robot.dof());
  std::vector<ex> tau(n, 0);
  for (size_t f = 0; f < chosen.size(); ++f) {
    const std::vector<ex> jac =
        frame_jacobian(robot, frames, robot.frames[static_cast<size_t>(chosen[f])],
                       FrameAxes::kWorldAligned, program);
    for (size_t i = 0; i < n; ++i)
      for (size_t r = 0; r < 6; ++r) tau[i] += jac[r * n + i] * wrenches[6 * f + r];
  }
  return tau;
}

StraightLineProgram frame_jacobians_dot_qd_program(const model::RobotModel& robot,
                                                   const SymbolTable& symbols,
                                                   const std::vector<int>& chosen) {
  StraightLineProgram program =
      frame_jacobians_program(robot, symbols, chosen, FrameAxes::kWorldAligned);
  const std::vector<ex> jac = program.outputs();
  program.set_outputs(time_derivative_times_qd(program, jac, symbols, robot.dof()));
  return program;
}

StraightLineProgram jacobian_dot_qd_program(const model::RobotModel& robot,
                                            const SymbolTable& symbols) {
  StraightLineProgram program = jacobian_program(robot, symbols);
  const std::vector<ex> jac = program.outputs();
  program.set_outputs(time_derivative_times_qd(program, jac, symbols, robot.dof()));
  return program;
}

StraightLineProgram jacobian_dot_program(const model::RobotModel& robot,
                                         const SymbolTable& symbols) {
  StraightLineProgram program = jacobian_program(robot, symbols);
  const std::vector<ex> jac = program.outputs();
  program.set_outputs(time_derivatives(program, jac, symbols));
  return program;
}

}  // namespace dyngen::symbolic
