// The C++ side of the Python benchmark (run_python_bench.sh): the generated Panda functions
// called in a plain loop, the reference the Python module's calls are measured against.
//   cpp_loop <states.bin> <N> <out.bin>
// reads N states (q, qd, qdd: 21 doubles each, as python_bench.py writes them), and prints, as
// JSON, the best of several repetitions of
//   - one state evaluated over and over (ns per call), for inverse_dynamics and mass_matrix;
//   - inverse_dynamics over the N states into an (N, 7) array (ms for the whole loop),
// writing that array to out.bin, which python_bench.py compares with the module's.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "panda.hpp"

namespace panda = dyngen_models::panda;

namespace {

constexpr int kRepetitions = 15;

/// Keeps the compiler from hoisting a call whose result is unused out of the timing loop.
void clobber(double* p) { asm volatile("" : : "r"(p) : "memory"); }

template <class Body>
double best_seconds(Body body) {
  double best = 1e30;
  for (int r = 0; r < kRepetitions; ++r) {
    const auto start = std::chrono::steady_clock::now();
    body();
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (s < best) best = s;
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: cpp_loop <states.bin> <N> <out.bin>\n");
    return 2;
  }
  const long n = std::atol(argv[2]);
  const int dof = panda::kDof;
  std::vector<double> states(static_cast<size_t>(n) * 3 * dof);
  std::FILE* in = std::fopen(argv[1], "rb");
  if (!in || std::fread(states.data(), sizeof(double), states.size(), in) != states.size()) {
    std::fprintf(stderr, "cpp_loop: cannot read %ld states from %s\n", n, argv[1]);
    return 1;
  }
  std::fclose(in);
  // Stored as python_bench.py stacks them: q (N, 7), then qd (N, 7), then qdd (N, 7).
  const double* q = states.data();
  const double* qd = q + n * dof;
  const double* qdd = qd + n * dof;
  std::vector<double> tau(static_cast<size_t>(n) * dof);

  constexpr long kCalls = 200000;
  double out[panda::kDof * panda::kDof];
  const double single_id = best_seconds([&] {
                             for (long k = 0; k < kCalls; ++k) {
                               panda::inverse_dynamics(q, qd, qdd, out);
                               clobber(out);
                             }
                           }) /
                           kCalls;
  const double single_b = best_seconds([&] {
                            for (long k = 0; k < kCalls; ++k) {
                              panda::mass_matrix(q, out);
                              clobber(out);
                            }
                          }) /
                          kCalls;
  const double loop = best_seconds([&] {
    for (long k = 0; k < n; ++k)
      panda::inverse_dynamics(q + k * dof, qd + k * dof, qdd + k * dof, tau.data() + k * dof);
    clobber(tau.data());
  });
  std::FILE* o = std::fopen(argv[3], "wb");
  if (!o || std::fwrite(tau.data(), sizeof(double), tau.size(), o) != tau.size()) return 1;
  std::fclose(o);
  std::printf("{\"inverse_dynamics_ns\": %.2f, \"mass_matrix_ns\": %.2f, \"loop_ms\": %.4f}\n",
              single_id * 1e9, single_b * 1e9, loop * 1e3);
  return 0;
}
