// A five-bar parallel robot as an opened tree plus a loop closure (Siciliano et al., *Robotics*,
// Sec. 7.3.3): free motion for 5 s, the torques of the two base motors for a driven motion, and
// the type-2 singularity where the two distal links align (docs/guide.md, "Closed chains").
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
  // Motors on the base at O1 = (0, 0) and O2 = (0.2, 0) m drive 0.3 m proximal links; 0.25 m
  // distal links meet at the end effector P, where the loop is cut.
  dyngen::Chain chain;
  chain.gravity = Eigen::Vector3d(0, -9.81, 0);
  chain.joints = {
      rod("left_motor", dyngen::kBaseLink, 0.0, 0.3, 0.6), rod("left_elbow", 0, 0.3, 0.25, 0.4),
      rod("right_motor", dyngen::kBaseLink, 0.2, 0.3, 0.6), rod("right_elbow", 2, 0.3, 0.25, 0.4)};
  chain.frames = {{"left_tip", 1, along_x(0.25)}, {"right_tip", 3, along_x(0.25)}};
  const dyngen::ClosedChain five_bar(chain, {{0, 1, dyngen::LoopConstraint::kPlanarPoint}}, {},
                                     {0, 2});

  // Assemble with P below the base, start the motors at 2 and -1 rad/s, let it swing for 5 s.
  const Eigen::VectorXd q0 = dyngen::close_loops(five_bar, Eigen::Vector4d(-1.9, 1.2, -1.24, -1.2));
  const Eigen::VectorXd qd0 = dyngen::complete_velocity(five_bar, q0, Eigen::Vector2d(2.0, -1.0));
  const auto no_torque = [](double, const Eigen::VectorXd&, const Eigen::VectorXd&) {
    return Eigen::VectorXd::Zero(4).eval();
  };
  const auto motion = dyngen::simulate_closed(five_bar, q0, qd0, 0.0, 5.0, 1e-3, no_torque);
  const auto energy = [&](const dyngen::ClosedChainSample& s) {
    return dyngen::kinetic_energy(chain, s.q, s.qd) + dyngen::potential_energy(chain, s.q);
  };
  double drift = 0, energy_error = 0, kinetic = 0, sigma = HUGE_VAL;
  for (const dyngen::ClosedChainSample& s : motion) {
    drift = std::max(drift, five_bar.residual(s.q).lpNorm<Eigen::Infinity>());
    energy_error = std::max(energy_error, std::abs(energy(s) - energy(motion.front())));
    kinetic = std::max(kinetic, dyngen::kinetic_energy(chain, s.q, s.qd));
    sigma = std::min(sigma, dyngen::analyze_closed_chain_singularity(five_bar, s.q).sigma_passive);
  }
  std::cout << "closure drift over 5 s: " << drift << " m\n"
            << "energy error: " << energy_error << " J (kinetic energy up to " << kinetic
            << " J)\n";
  // As P falls the distal links stretch out: the motion passes close to the singularity below,
  // which does not trouble the forward dynamics on the opened tree (it needs only J_c to keep its
  // rank), where a model in the motor angles alone would break down.
  std::cout << "smallest sigma_min(J_p) along the motion: " << sigma << "\n";

  // Driven by the two motors: the inverse dynamics returns their torques.
  const Eigen::Vector2d tau_motors(0.4, -0.2);  // N m
  const dyngen::ClosedChainSample& s = motion.back();
  const dyngen::ConstrainedDynamics fd =
      dyngen::constrained_forward_dynamics(five_bar, s.q, s.qd, five_bar.actuation(tau_motors));
  const dyngen::ActuatedInverseDynamics id =
      dyngen::actuated_inverse_dynamics(five_bar, s.q, s.qd, fd.qdd);
  const double id_error = (id.tau - tau_motors).lpNorm<Eigen::Infinity>();
  std::cout << "motor torques from the inverse dynamics: " << id.tau.transpose() << " N m (error "
            << id_error << ")\n";

  // At motor angles 120 and 60 degrees the distal links lie on one line through P: the motors no
  // longer determine P (nor resist a force along that line), a type-2 singularity.
  const double pi = std::acos(-1.0);
  const Eigen::Vector4d aligned(2 * pi / 3, -2 * pi / 3, pi / 3, 2 * pi / 3);
  const auto regular = dyngen::analyze_closed_chain_singularity(five_bar, s.q);
  const auto singular = dyngen::analyze_closed_chain_singularity(five_bar, aligned);
  std::cout << "sigma_min(J_p) " << regular.sigma_passive << " at the end of the motion, "
            << singular.sigma_passive << " with the distal links aligned\n";
  const bool classified = regular.kind == dyngen::ClosedChainSingularity::kRegular &&
                          singular.kind == dyngen::ClosedChainSingularity::kPassiveSingular;
  return drift < 1e-8 && energy_error < 1e-6 * kinetic && id_error < 1e-9 && classified ? 0 : 1;
}
