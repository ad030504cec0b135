// The build-time generated model (arm.hpp, arm_eigen.hpp) against the runtime's Newton-Euler on
// the same arm, at random states. Exit status 0 only if every function agrees to 1e-10.
#include <cstdio>
#include <dyngen/rnea.hpp>
#include <random>

#include "arm.hpp"
#include "arm_chain.hpp"
#include "arm_eigen.hpp"

int main() {
  namespace model = consumer::arm;
  static_assert(model::kDof == 3, "robot/arm.yaml has three joints");
  const dyngen::Chain chain = consumer::arm_chain();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-3.1, 3.1), rate(-2, 2);
  double worst = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::Vector3d q, qd, qdd;
    for (int i = 0; i < 3; ++i) q[i] = angle(rng), qd[i] = rate(rng), qdd[i] = rate(rng);

    double tau[3], g[3], B[9];
    model::inverse_dynamics(q.data(), qd.data(), qdd.data(), tau);
    model::gravity(q.data(), g);
    model::mass_matrix(q.data(), B);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> B_map(B);
    worst = std::max(worst, consumer::relative_error(Eigen::Map<Eigen::Vector3d>(tau),
                                                     dyngen::inverse_dynamics(chain, q, qd, qdd)));
    worst = std::max(worst, consumer::relative_error(Eigen::Map<Eigen::Vector3d>(g),
                                                     dyngen::gravity_torque(chain, q)));
    worst = std::max(worst, consumer::relative_error(B_map, dyngen::mass_matrix(chain, q)));
    // The Eigen adaptor returns the same numbers.
    worst = std::max(worst, consumer::relative_error(model::eigen::mass_matrix<double>(q), B_map));
  }
  std::printf("check_model: worst relative error %.3g over 200 states\n", worst);
  if (!(worst < 1e-10)) {
    std::fprintf(stderr, "check_model: the generated model disagrees with Newton-Euler\n");
    return 1;
  }
  return 0;
}
