// The parallelogram arm of Siciliano et al., *Robotics*, Sec. 7.3.3, generated from
// robots/parallelogram.yaml, whose closure is written as couplings: the header is the book's
// reduced model in q_a = (theta1', theta1''), an ordinary model of two coordinates for every
// algorithm of the runtime (docs/guide.md, "Closed chains").
#include "generated/parallelogram.hpp"

#include <cmath>
#include <iostream>

#include "dyngen/simulation.hpp"

int main() {
  namespace arm = dyngen_models::parallelogram;
  using Vec = dyngen::JointVector<arm::Model>;
  const arm::Model model;
  bool ok = true;

  // B_a: constant diagonal, b_a12 = (a1' m2' l2' + a1'' m3' (a1' - l3')) cos(theta1'' - theta1')
  // = 0.0375 cos(theta1'' - theta1') with the file's numbers.
  for (const double difference : {0.0, 1.2}) {
    const Vec q(0.3, 0.3 + difference);
    const auto b = dyngen::mass_matrix(model, q);
    std::cout << "theta1'' - theta1' = " << difference << ": B_a = [" << b(0, 0) << ", " << b(0, 1)
              << "; " << b(1, 0) << ", " << b(1, 1) << "]\n";
    ok = ok && std::abs(b(0, 1) - 0.0375 * std::cos(difference)) < 1e-12 &&
         std::abs(b(0, 0) - 0.6175) < 1e-12 && std::abs(b(1, 1) - 0.250375) < 1e-12;

    // The closure point seen from link 3' and from link 1'' is one point.
    double poses[16 * arm::kNumFrames];
    arm::frame_poses(q.data(), poses);
    double gap = 0;
    for (int k = 0; k < 3; ++k)
      gap += std::abs(poses[16 * arm::frames::closure_on_3p + 4 * k + 3] -
                      poses[16 * arm::frames::closure_on_1pp + 4 * k + 3]);
    std::cout << "  closure point gap " << gap << " m\n";
    ok = ok && gap < 1e-12;
  }

  // A free swing under gravity: RK4 on the reduced model conserves its energy.
  const dyngen::State<arm::Model> start{Vec(0.2, 1.6), Vec::Zero()};
  const auto no_torque = [](double, const Vec&, const Vec&) { return Vec::Zero().eval(); };
  const dyngen::State<arm::Model> end = dyngen::simulate(model, start, 0.0, 3.0, 1e-3, no_torque);
  const double e0 = dyngen::total_energy(model, start.q, start.qd);
  const double e1 = dyngen::total_energy(model, end.q, end.qd);
  std::cout << "energy after a 3 s swing: " << e1 << " J (started at " << e0 << " J)\n";
  ok = ok && std::abs(e1 - e0) < 1e-8 * (1 + std::abs(e0));
  return ok ? 0 : 1;
}
