// Forward dynamics with a contact wrench: the Panda holds its pose against gravity while its
// tool pushes 10 N down on a table (docs/guide.md, "Forward dynamics").
#include "dyngen/forward_dynamics.hpp"

#include <iostream>

#include "generated/panda.hpp"

int main() {
  using Panda = dyngen_models::panda::Model;
  const Panda panda;
  dyngen::JointVector<Panda> q, qd = dyngen::JointVector<Panda>::Zero();
  q << 0, -0.5, 0, -2.0, 0, 1.6, 0.8;
  // The wrench the tool exerts on the environment: force then moment, base frame.
  dyngen::Vector6 h_e;
  h_e << 0, 0, -10, 0, 0, 0;
  const auto qdd = dyngen::forward_dynamics(panda, q, qd, dyngen::gravity(panda, q), h_e);
  std::cout << "qdd with gravity compensation only = " << qdd.transpose() << "\n";
  const dyngen::JointVector<Panda> zero = dyngen::JointVector<Panda>::Zero();
  std::cout << "tau to hold and push = "
            << dyngen::inverse_dynamics(panda, q, qd, zero, h_e).transpose() << "\n";
}
