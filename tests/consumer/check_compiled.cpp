// The SCALAR library (arm_compiled_instances.hpp: three functions compiled once for float and
// double) against the runtime's Newton-Euler; float within float accuracy of double.
#include <cstdio>
#include <dyngen/rnea.hpp>
#include <random>

#include "arm_chain.hpp"
#include "arm_compiled_instances.hpp"

int main() {
  namespace model = dyngen_models::arm_compiled;
  const dyngen::Chain chain = consumer::arm_chain();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-3.1, 3.1), rate(-2, 2);
  double worst_double = 0, worst_float = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::Vector3d q, qd, qdd;
    for (int i = 0; i < 3; ++i) q[i] = angle(rng), qd[i] = rate(rng), qdd[i] = rate(rng);
    const Eigen::Vector3f qf = q.cast<float>(), qdf = qd.cast<float>(), qddf = qdd.cast<float>();
    double tau[3];
    float tau_float[3];
    model::inverse_dynamics(q.data(), qd.data(), qdd.data(), tau);
    model::inverse_dynamics(qf.data(), qdf.data(), qddf.data(), tau_float);
    const Eigen::VectorXd expected = dyngen::inverse_dynamics(chain, q, qd, qdd);
    worst_double = std::max(worst_double,
                            consumer::relative_error(Eigen::Map<Eigen::Vector3d>(tau), expected));
    worst_float = std::max(
        worst_float,
        consumer::relative_error(Eigen::Map<Eigen::Vector3f>(tau_float).cast<double>(), expected));
  }
  std::printf("check_compiled: worst relative error %.3g (double), %.3g (float)\n", worst_double,
              worst_float);
  // float: the states themselves are rounded to float (2^-24 relative), amplified by the
  // torques' sensitivity to q; 1e-4 is far above what this arm shows and far below a wrong model.
  if (!(worst_double < 1e-10) || !(worst_float < 1e-4)) {
    std::fprintf(stderr, "check_compiled: the compiled model disagrees with Newton-Euler\n");
    return 1;
  }
  return 0;
}
