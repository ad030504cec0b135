// Inverse kinematics of the PUMA 560: a pose target solved to 1e-10 by the closed-loop
// (Newton) algorithm, then one CLIK step tracking a moving target (docs/guide.md, "Inverse
// kinematics").
#include "dyngen/inverse_kinematics.hpp"

#include <iostream>

#include "generated/puma560.hpp"

int main() {
  using Puma = dyngen_models::puma560::Model;
  const Puma puma;
  dyngen::JointVector<Puma> q_goal, q0 = dyngen::JointVector<Puma>::Zero();
  q_goal << 0.3, -0.6, 0.5, 0.8, 0.9, -0.4;
  const Eigen::Isometry3d target = dyngen::tool_pose(puma, q_goal);
  dyngen::IkOptions options;                                   // Newton CLIK, DLS, limits respected
  options.orientation = dyngen::OrientationError::kAngleAxis;  // or kQuaternion, kEulerZyz
  const auto r = dyngen::solve_inverse_kinematics(puma, target, q0, options);
  std::cout << (r.converged ? "converged" : "did not converge") << " in " << r.iterations
            << " iterations: position error " << r.position_error << " m, orientation error "
            << r.orientation_error << " rad\n";
  dyngen::Vector6 twist = dyngen::Vector6::Zero();
  twist(1) = 0.05;  // feed-forward: the target moves along y at 5 cm/s
  const dyngen::JointVector<Puma> q_next = dyngen::clik_step(puma, r.q, target, twist, 1e-3);
  std::cout << "next q = " << q_next.transpose() << "\n";
  return r.converged && r.position_error < 1e-10 ? 0 : 1;
}
