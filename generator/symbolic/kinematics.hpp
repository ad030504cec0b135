// Symbolic kinematics: link transforms in s_i/c_i (or q_i), the forward-kinematics chain and the
// geometric Jacobian of the tool frame (Siciliano et al., *Robotics*, Sec. 3.1.3: column i is
// [z_{i-1} x (p_e - p_{i-1}); z_{i-1}] for a revolute joint and [z_{i-1}; 0] for a prismatic one,
// with z_{i-1}, p_{i-1} the joint axis and a point on it).
#pragma once

#include <vector>

#include "model/joint_geometry.hpp"
#include "symbolic/joint_symbols.hpp"
#include "symbolic/straight_line_program.hpp"

namespace dyngen::symbolic {

using model::ExactTransform;

/// A_i(q_i) = Pre_i Motion(axis_i, q_i) Post_i, polynomial in s_i, c_i (revolute) or q_i.
ExactTransform link_transform(const model::Joint& joint, const JointSymbols& symbols);

/// Rotation by q about a unit axis (Rodrigues): c 1 + s [a]x + (1 - c) a a^T.
model::ExMat3 axis_rotation(const model::ExVec3& axis, const GiNaC::ex& s, const GiNaC::ex& c);

/// The joint's motion subspace in its link frame i: the twist (angular; linear velocity of the
/// link-frame origin) produced by qd_i = 1. Constant: the axis is fixed in link i.
struct MotionAxis {
  model::ExVec3 angular;
  model::ExVec3 linear;
};
MotionAxis motion_axis_in_link(const model::Joint& joint);

/// Frames of the chain as named intermediates of `program`.
struct ChainFrames {
  std::vector<ExactTransform> link;        ///< base <- link i, i = 0..n (link[0] = identity)
  std::vector<model::ExVec3> joint_axis;   ///< axis of joint i, base frame
  std::vector<model::ExVec3> joint_point;  ///< a point on it (the joint-frame origin), base frame
  ExactTransform tool;                     ///< base <- tool
};
ChainFrames chain_frames(const model::RobotModel& robot, const SymbolTable& symbols,
                         StraightLineProgram& program);

/// Outputs: the 4x4 row-major pose of the tool frame in the base frame.
StraightLineProgram forward_kinematics_program(const model::RobotModel& robot,
                                               const SymbolTable& symbols);

/// Outputs: the 6 x n row-major geometric Jacobian (rows 0-2 linear, 3-5 angular, base frame).
StraightLineProgram jacobian_program(const model::RobotModel& robot, const SymbolTable& symbols);

/// The 6 x n world-aligned geometric Jacobian (row-major) of a point fixed in the link of joint
/// `link` (kBaseLink: all zero); the columns of joints that do not move that link are zero.
std::vector<GiNaC::ex> point_jacobian(const model::RobotModel& robot, const ChainFrames& frames,
                                      int link, const model::ExVec3& point);

/// The components of a frame's Jacobian, named as Pinocchio names them.
enum class FrameAxes {
  /// LOCAL_WORLD_ALIGNED: the velocity of the frame's origin and the angular velocity, world
  /// axes (the book's geometric Jacobian, Sec. 3.1.3).
  kWorldAligned,
  /// LOCAL: the same twist in the frame's own axes (R^T times each 3-row block).
  kLocal,
};

/// The 6 x n Jacobian (row-major) of a named frame with `axes`, its pose named in `program`.
std::vector<GiNaC::ex> frame_jacobian(const model::RobotModel& robot, const ChainFrames& frames,
                                      const model::NamedFrame& frame, FrameAxes axes,
                                      StraightLineProgram& program);

/// sum_f J_f^T h_f (n) over the `chosen` frames, J_f world-aligned and h_f = wrenches[6 f ..
/// 6 f + 5] (the wrench the robot exerts on the environment: force, then moment about the
/// frame's origin, world axes), every intermediate named in `program`.
std::vector<GiNaC::ex> frame_wrench_torques(const model::RobotModel& robot,
                                            const SymbolTable& symbols,
                                            const std::vector<int>& chosen,
                                            const std::vector<GiNaC::symbol>& wrenches,
                                            StraightLineProgram& program);

/// Outputs: for each of `chosen` (indices in robot.frames), its 4x4 row-major pose in the world.
StraightLineProgram frame_poses_program(const model::RobotModel& robot, const SymbolTable& symbols,
                                        const std::vector<int>& chosen);

/// Outputs: the chosen frames' 6 x n Jacobians stacked (6 F x n row-major).
StraightLineProgram frame_jacobians_program(const model::RobotModel& robot,
                                            const SymbolTable& symbols,
                                            const std::vector<int>& chosen, FrameAxes axes);

/// Outputs: Jdot qd (6 per frame, world-aligned): the frame origin's acceleration and the angular
/// acceleration at qdd = 0, by differentiating the Jacobians along qd.
StraightLineProgram frame_jacobians_dot_qd_program(const model::RobotModel& robot,
                                                   const SymbolTable& symbols,
                                                   const std::vector<int>& chosen);

/// Outputs: Jdot qd (6), by differentiating the Jacobian program along qd (d/dt).
StraightLineProgram jacobian_dot_qd_program(const model::RobotModel& robot,
                                            const SymbolTable& symbols);

/// Outputs: Jdot (6 x n row-major) = sum_k dJ/dq_k qd_k, the Jacobian program differentiated
/// along qd; linear in qd, so it is also dJ/dq times any vector put in qd's place.
StraightLineProgram jacobian_dot_program(const model::RobotModel& robot,
                                         const SymbolTable& symbols);

}  // namespace dyngen::symbolic
