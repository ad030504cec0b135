#include "symbolic/loop_constraints.hpp"

#include "symbolic/kinematics.hpp"

namespace dyngen::symbolic {

using GiNaC::ex;

namespace {

/// The frames of every loop, a then b: the frame programs' frame list.
std::vector<int> loop_frames(const model::RobotModel& robot) {
  std::vector<int> frames;
  for (const model::LoopClosure& loop : robot.loops) {
    frames.push_back(loop.frame_a);
    frames.push_back(loop.frame_b);
  }
  return frames;
}

/// The components of a 3-vector a loop constrains: the in-plane ones of a planar loop.
std::vector<int> position_axes(const model::LoopClosure& loop) {
  if (loop.constraint != model::LoopConstraint::kPlanarPoint) return {0, 1, 2};
  std::vector<int> axes;
  for (int k = 0; k < 3; ++k)
    if (k != loop.normal_axis) axes.push_back(k);
  return axes;
}

/// Rows of (6-row block of frame a) - (block of frame b), for stacked blocks of `columns` each
/// (twists: the linear rows, then, for a frame loop, the angular ones).
std::vector<ex> twist_differences(const model::RobotModel& robot, const std::vector<ex>& stacked,
                                  size_t columns) {
  std::vector<ex> rows;
  for (size_t l = 0; l < robot.loops.size(); ++l) {
    const model::LoopClosure& loop = robot.loops[l];
    std::vector<int> kept = position_axes(loop);
    if (loop.constraint == model::LoopConstraint::kFrame) kept.insert(kept.end(), {3, 4, 5});
    const size_t a = 2 * l * 6, b = (2 * l + 1) * 6;
    for (const int r : kept)
      for (size_t c = 0; c < columns; ++c)
        rows.push_back((stacked[(a + static_cast<size_t>(r)) * columns + c] -
                        stacked[(b + static_cast<size_t>(r)) * columns + c])
                           .expand());
  }
  return rows;
}

}  // namespace

int loop_rows(const model::RobotModel& robot) {
  int rows = 0;
  for (const model::LoopClosure& loop : robot.loops) rows += loop.rows();
  return rows;
}

StraightLineProgram loop_residual_program(const model::RobotModel& robot,
                                          const SymbolTable& symbols) {
  StraightLineProgram program = frame_poses_program(robot, symbols, loop_frames(robot));
  const std::vector<ex> poses = program.outputs();  // 16 per frame, row-major
  const auto entry = [&](size_t frame, int row, int col) {
    return poses[16 * frame + 4 * static_cast<size_t>(row) + static_cast<size_t>(col)];
  };
  std::vector<ex> phi;
  for (size_t l = 0; l < robot.loops.size(); ++l) {
    const model::LoopClosure& loop = robot.loops[l];
    const size_t a = 2 * l, b = 2 * l + 1;
    for (const int k : position_axes(loop))
      phi.push_back((entry(a, k, 3) - entry(b, k, 3)).expand());
    if (loop.constraint != model::LoopConstraint::kFrame) continue;
    // M = R_a R_b^T; the residual is vee of its skew part.
    const auto m = [&](int i, int j) {
      ex sum = 0;
      for (int k = 0; k < 3; ++k) sum += entry(a, i, k) * entry(b, j, k);
      return program.define(sum.expand());
    };
    for (const auto& [i, j] : {std::pair{2, 1}, std::pair{0, 2}, std::pair{1, 0}})
      phi.push_back(((m(i, j) - m(j, i)) / 2).expand());
  }
  program.set_outputs(phi);
  return program;
}

StraightLineProgram loop_jacobian_program(const model::RobotModel& robot,
                                          const SymbolTable& symbols) {
  StraightLineProgram program =
      frame_jacobians_program(robot, symbols, loop_frames(robot), FrameAxes::kWorldAligned);
  program.set_outputs(
      twist_differences(robot, program.outputs(), static_cast<size_t>(symbols.dof())));
  return program;
}

StraightLineProgram loop_jacobian_dot_qd_program(const model::RobotModel& robot,
                                                 const SymbolTable& symbols) {
  StraightLineProgram program = frame_jacobians_dot_qd_program(robot, symbols, loop_frames(robot));
  program.set_outputs(twist_differences(robot, program.outputs(), 1));
  return program;
}

}  // namespace dyngen::symbolic
