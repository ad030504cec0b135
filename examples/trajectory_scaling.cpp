// Dynamic trajectory scaling: how much must a 0.5 s rest-to-rest motion of the Panda be slowed
// down to stay within its joint torque limits? (docs/guide.md, "Trajectory scaling")
#include "dyngen/trajectory_scaling.hpp"

#include <iostream>

#include "generated/panda.hpp"

int main() {
  using Panda = dyngen_models::panda::Model;
  using Vec = dyngen::JointVector<Panda>;
  const Panda panda;
  Vec q0, q1;
  q0 << -1.5, -0.8, 0.5, -2.4, -1.0, 0.8, -1.2;
  q1 << 1.6, 0.9, -0.7, -0.6, 1.4, 2.9, 1.5;
  const double T = 0.5;  // nominal duration (s) of a rest-to-rest cubic
  const auto cubic = [&](double r, Vec& q, Vec& qd, Vec& qdd) {
    const double s = r / T;
    q = q0 + (3 * s * s - 2 * s * s * s) * (q1 - q0);
    qd = (6 * s - 6 * s * s) / T * (q1 - q0);
    qdd = (6 - 12 * s) / (T * T) * (q1 - q0);
  };
  const auto samples = dyngen::sample_trajectory(panda, cubic, T, 1001);
  // Against the robot file's effort limits (kEffortLimit).
  const dyngen::TrajectoryScaling r = dyngen::scale_trajectory(panda, samples, T);
  if (!r.feasible) return 1;  // e.g. gravity beyond a limit: r.gravity_joint, r.gravity_sample
  std::cout << "c = " << r.c << ", shortest duration " << r.min_duration << " s (joint "
            << r.limiting_joint + 1 << " at its limit)\n";
  return r.c < 1 ? 0 : 1;
}
