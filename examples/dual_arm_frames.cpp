// A tree with named frames: the two-armed torso of robots/dual_arm_torso.yaml holds a box
// between its tools (docs/guide.md, "Trees, frames and wrenches").
#include <cmath>
#include <iostream>

#include "dyngen/forward_dynamics.hpp"
#include "generated/dual_arm_torso.hpp"

namespace robot = dyngen_models::dual_arm_torso;

int main() {
  using Torso = robot::Model;
  const Torso torso;
  dyngen::JointVector<Torso> q, qd = dyngen::JointVector<Torso>::Zero();
  q << 0.3, 0.4, 0.8, -0.4, -0.8;  // torso, left shoulder and elbow, right shoulder and elbow

  // Every chosen frame in one call each: poses (world frame) and world-aligned Jacobians.
  double poses[16 * robot::kNumFrames], J[6 * robot::kNumFrames * robot::kDof];
  robot::frame_poses(q.data(), poses);
  robot::frame_jacobians(q.data(), J);
  const double* left = poses + 16 * robot::frames::left_tool;
  std::cout << "left tool at (" << left[3] << ", " << left[7] << ", " << left[11] << ") m\n";

  // Each tool pushes 20 N on the box, towards the other tool: the wrench each tool exerts on
  // its environment (force, then moment about the frame origin, world axes).
  double wrenches[6 * robot::kNumFrames] = {};
  const double* right = poses + 16 * robot::frames::right_tool;
  const double dx = right[3] - left[3], dy = right[7] - left[7], dz = right[11] - left[11];
  const double distance = std::sqrt(dx * dx + dy * dy + dz * dz);
  for (int k = 0; k < 3; ++k) {
    const double towards_right = (k == 0 ? dx : k == 1 ? dy : dz) / distance;
    wrenches[6 * robot::frames::left_tool + k] = 20 * towards_right;
    wrenches[6 * robot::frames::right_tool + k] = -20 * towards_right;
  }
  // The torques that hold the pose while squeezing: tau = g + sum_f J_f^T h_f.
  dyngen::JointVector<Torso> tau, zero = dyngen::JointVector<Torso>::Zero();
  robot::inverse_dynamics_with_wrenches(q.data(), qd.data(), zero.data(), wrenches, tau.data());
  std::cout << "tau to hold and squeeze = " << tau.transpose() << "\n";

  // The same wrenches' joint-space image, J^T h, for the runtime's forward dynamics: with these
  // torques the arms stay at rest.
  dyngen::JointVector<Torso> tau_external = zero;
  for (int f = 0; f < robot::kNumFrames; ++f)
    for (int i = 0; i < robot::kDof; ++i)
      for (int r = 0; r < 6; ++r)
        tau_external[i] += J[(6 * f + r) * robot::kDof + i] * wrenches[6 * f + r];
  const auto qdd =
      dyngen::forward_dynamics(torso, q, qd, tau, dyngen::Vector6::Zero(), tau_external);
  std::cout << "qdd = " << qdd.transpose() << "\n";
  // The squeeze is internal (the tools push on each other through the box, along the line
  // between them), so the torso joint needs no torque for it: tau[0] is zero.
  return qdd.norm() < 1e-9 ? 0 : 1;
}
