// A four-bar linkage as an opened tree plus a loop closure (Siciliano et al., *Robotics*,
// Sec. 7.3.3): free motion under gravity for 5 s, then the crank torque of a driven motion
// (docs/guide.md, "Closed chains").
#include <algorithm>
#include <cmath>
#include <iostream>

#include "dyngen/closed_chain.hpp"
#include "dyngen/kinematics.hpp"

namespace {

Eigen::Isometry3d along_x(double x) { return Eigen::Isometry3d(Eigen::Translation3d(x, 0, 0)); }

// A uniform rod of the given length and mass turning about z at (pivot, 0) of its parent's frame.
dyngen::ChainJoint rod(const char* name, int parent, double pivot, double length, double mass) {
  dyngen::ChainJoint joint;
  joint.name = name;
  joint.parent = parent;
  joint.pre = along_x(pivot);
  joint.mass = mass;
  joint.com = Eigen::Vector3d(length / 2, 0, 0);
  const double inertia = mass * length * length / 12;
  joint.inertia = Eigen::Vector3d(1e-6, inertia, inertia).asDiagonal();
  return joint;
}

}  // namespace

int main() {
  // Crank on the base at O, coupler on the crank, rocker on the base at D = (0.3, 0) m. The
  // loop is cut at the coupler-rocker pin: the two halves of the pin are frames on either side.
  dyngen::Chain chain;
  chain.gravity = Eigen::Vector3d(0, -9.81, 0);  // in the plane of the mechanism
  chain.joints = {rod("crank", dyngen::kBaseLink, 0.0, 0.1, 0.5), rod("coupler", 0, 0.1, 0.35, 1.0),
                  rod("rocker", dyngen::kBaseLink, 0.3, 0.3, 0.8)};
  chain.frames = {{"coupler_tip", 1, along_x(0.35)}, {"rocker_tip", 2, along_x(0.3)}};
  const dyngen::ClosedChain four_bar(chain, {{0, 1, dyngen::LoopConstraint::kPlanarPoint}}, {},
                                     {0});  // the crank is the actuated joint

  // Assemble at crank angle 0.3 rad with the crank at 6 rad/s, and let it move for 5 s.
  const Eigen::VectorXd q0 = dyngen::close_loops(four_bar, Eigen::Vector3d(0.3, 1.2, 1.9));
  const Eigen::VectorXd qd0 =
      dyngen::complete_velocity(four_bar, q0, Eigen::VectorXd::Constant(1, 6.0));
  const auto no_torque = [](double, const Eigen::VectorXd&, const Eigen::VectorXd&) {
    return Eigen::VectorXd::Zero(3).eval();
  };
  const auto motion = dyngen::simulate_closed(four_bar, q0, qd0, 0.0, 5.0, 1e-3, no_torque);
  const auto energy = [&](const dyngen::ClosedChainSample& s) {
    return dyngen::kinetic_energy(chain, s.q, s.qd) + dyngen::potential_energy(chain, s.q);
  };
  double drift = 0, energy_error = 0, kinetic = 0;
  for (const dyngen::ClosedChainSample& s : motion) {
    drift = std::max(drift, four_bar.residual(s.q).lpNorm<Eigen::Infinity>());
    energy_error = std::max(energy_error, std::abs(energy(s) - energy(motion.front())));
    kinetic = std::max(kinetic, dyngen::kinetic_energy(chain, s.q, s.qd));
  }
  std::cout << "closure drift over 5 s: " << drift << " m\n"
            << "energy error: " << energy_error << " J (kinetic energy up to " << kinetic
            << " J)\n";

  // Driven by 0.5 N m at the crank: the inverse dynamics of the resulting motion gives it back.
  const dyngen::ClosedChainSample& s = motion.back();
  const Eigen::VectorXd tau = four_bar.actuation(Eigen::VectorXd::Constant(1, 0.5));
  const dyngen::ConstrainedDynamics fd =
      dyngen::constrained_forward_dynamics(four_bar, s.q, s.qd, tau);
  const dyngen::ActuatedInverseDynamics id =
      dyngen::actuated_inverse_dynamics(four_bar, s.q, s.qd, fd.qdd);
  const double id_error = std::abs(id.tau[0] - 0.5);
  std::cout << "crank torque from the inverse dynamics: " << id.tau[0] << " N m (error " << id_error
            << "); pin force on the coupler " << fd.lambda.transpose() << " N\n";
  const auto singularity = dyngen::analyze_closed_chain_singularity(four_bar, s.q);
  std::cout << "smallest singular value of J_p: " << singularity.sigma_passive
            << (singularity.kind == dyngen::ClosedChainSingularity::kRegular ? " (regular)\n"
                                                                             : " (singular)\n");
  return drift < 1e-8 && energy_error < 1e-6 * kinetic && id_error < 1e-9 ? 0 : 1;
}
