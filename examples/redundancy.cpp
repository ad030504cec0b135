// Redundancy resolution on the 7-joint Panda: the minimum-norm joint velocity for a tool twist
// plus a null-space motion that increases manipulability, damped least squares for the position
// task, and the distance to a singularity (docs/guide.md, "Redundancy and singularities").
#include "dyngen/redundancy.hpp"

#include <iostream>

#include "generated/panda.hpp"

int main() {
  using Panda = dyngen_models::panda::Model;
  const Panda panda;
  dyngen::JointVector<Panda> q;
  q << 0.0, -0.3, 0.0, -2.0, 0.0, 1.8, 0.8;
  dyngen::Vector6 v;  // desired tool twist [v; omega], base frame
  v << 0.1, 0.0, 0.0, 0.0, 0.0, 0.2;
  // Minimum-norm solution plus a null-space motion along the manipulability gradient.
  const dyngen::JointVector<Panda> qd_a = 2.0 * dyngen::manipulability_gradient(panda, q);
  const dyngen::JointVector<Panda> qd = dyngen::resolve_redundancy(panda, q, v, qd_a);
  // Damped least squares (damping only where sigma_min < epsilon), position task only.
  const Eigen::Vector3d v_p = v.head<3>();
  const auto qd_dls = dyngen::damped_velocity(panda, q, v_p, {}, dyngen::kPositionTask);
  const auto s = dyngen::analyze_singularity(panda, q);
  const double twist_error = (dyngen::jacobian(panda, q) * qd - v).norm();
  std::cout << "qd = " << qd.transpose() << " (twist error " << twist_error << ")\n"
            << "qd_dls = " << qd_dls.transpose() << "\n"
            << "smallest singular value " << s.sigma_min << (s.singular ? " (singular)" : "")
            << "\n";
  return twist_error < 1e-9 ? 0 : 1;
}
