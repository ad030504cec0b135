// Simulating the Panda under a PD + gravity controller with RK4, logging to CSV
// (docs/guide.md, "Simulation").
#include "dyngen/simulation.hpp"

#include <fstream>
#include <iostream>

#include "generated/panda.hpp"

int main() {
  using Panda = dyngen_models::panda::Model;
  using Vec = dyngen::JointVector<Panda>;
  const Panda panda;
  dyngen::State<Panda> start{Vec::Zero(), Vec::Zero()};
  start.q << 0, -0.5, 0, -2.0, 0, 1.6, 0.8;
  const Vec q_goal = start.q + Vec::Constant(0.2);
  const auto controller = [&](double /*t*/, const Vec& q, const Vec& qd) {
    return (dyngen::gravity(panda, q) + 50.0 * (q_goal - q) - 5.0 * qd).eval();
  };
  std::ofstream csv("panda_pd.csv");  // t, q1..q7, qd1..qd7, tau1..tau7, energy
  const dyngen::State<Panda> end = dyngen::simulate(panda, start, 0.0, 2.0, 1e-3, controller, csv);
  const double error = (q_goal - end.q).norm();
  std::cout << "final error " << error << " rad\n";
  return error < 0.05 ? 0 : 1;
}
