// Operational-space control quantities of the redundant Panda for a tool-position task, and the
// torque that gives a commanded tool acceleration while a posture torque acts only in the null
// space (docs/guide.md, "Operational space").
#include "dyngen/operational_space.hpp"

#include <iostream>

#include "generated/panda.hpp"

int main() {
  using Panda = dyngen_models::panda::Model;
  const Panda panda;
  dyngen::JointVector<Panda> q, q_rest, qd = dyngen::JointVector<Panda>::Zero();
  q << 0, -0.3, 0, -2.2, 0, 2.0, 0.8;
  q_rest << 0, -0.8, 0, -2.4, 0, 1.6, 0.8;
  // Tool-position task (rows 0-2 of the geometric Jacobian): B_A, mu, g_A, Jbar, N.
  const auto os = dyngen::operational_space(panda, q, qd, dyngen::kPositionTask);
  const Eigen::Vector3d xdd_d(0.5, 0.0, -0.2);                   // tool acceleration, m/s^2
  const dyngen::JointVector<Panda> tau_0 = 10.0 * (q_rest - q);  // posture, projected by N
  const dyngen::JointVector<Panda> tau = dyngen::task_space_inverse_dynamics(os, xdd_d, tau_0);
  std::cout << "B_A =\n" << os.B_A << "\ntau = " << tau.transpose() << "\n";
}
