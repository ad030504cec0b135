// dyngen's generated code against dyngen's runtime Newton-Euler, Orocos KDL, DART and MuJoCo, on
// the four serial URDF robots and the two kinematic trees of robots/urdf/trees/ (tree_kernels.cpp:
// inverse dynamics, mass matrix, gravity and one named frame's pose and Jacobian): time per call
// at random states (Google Benchmark), after checking that every implementation agrees with
// dyngen. See bench/run_peer_bench.sh, which runs it all.
//
//   peer_bench [--check-only] [Google Benchmark flags]
//   peer_bench --callgrind IMPL ROBOT QUANTITY CALLS     (each of the first three "all", a name
//                                                        or a comma-separated list of names)
//
// The callgrind mode is for `valgrind --tool=callgrind --instr-atstart=no`: after the setup and
// the agreement check it switches instrumentation on and, for every selected kernel, warms it up,
// zeroes the counters, makes CALLS calls (rounded up to whole sweeps over the states) and dumps
// the counts under the name "robot/quantity/impl calls=N": instructions per call are the dump's
// total over N.
#include "peer_bench.hpp"

#include <valgrind/callgrind.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <random>
#include <string>
#include <vector>

namespace bench {

std::vector<RobotEntry>& robot_registry() {
  static std::vector<RobotEntry> robots;
  return robots;
}

namespace {

constexpr int kStates = 256;
constexpr int kCheckStates = 16;
constexpr double kRelativeTolerance = 1e-9;  // as in tests/peers

/// The distribution of tests/peers (q uniform within the joint limits clipped to [-pi, pi], qd
/// and qdd uniform in [-2, 2]), with a seed of its own.
std::shared_ptr<const States> make_states(const RobotEntry& robot) {
  auto st = std::make_shared<States>();
  st->dof = static_cast<int>(robot.joint_names.size());
  st->count = kStates;
  std::mt19937 rng(20261214);
  for (int s = 0; s < kStates; ++s)
    for (int i = 0; i < st->dof; ++i) {
      const double lo = std::max(robot.position_lower[i], -M_PI);
      const double hi = std::min(robot.position_upper[i], M_PI);
      st->q.push_back(std::uniform_real_distribution<double>(lo, hi)(rng));
      st->qd.push_back(std::uniform_real_distribution<double>(-2.0, 2.0)(rng));
      st->qdd.push_back(std::uniform_real_distribution<double>(-2.0, 2.0)(rng));
    }
  return st;
}

std::string name_of(const Kernel& k) { return k.robot + "/" + k.quantity + "/" + k.impl; }

struct Robot {
  const RobotEntry* entry;
  std::shared_ptr<const States> states;
  std::vector<Kernel> kernels;

  const Kernel* find(const std::string& quantity, const std::string& impl) const {
    for (const Kernel& k : kernels)
      if (k.quantity == quantity && k.impl == impl) return &k;
    return nullptr;
  }
  /// The value every other implementation must match: dyngen's generated function, or the
  /// runtime's where the header has none (functions newer than the header's dyngen).
  const Kernel* reference(const std::string& quantity) const {
    const Kernel* generated = find(quantity, "dyngen");
    return generated ? generated : find(quantity, "runtime_NE");
  }
};

std::vector<Robot> load_robots() {
  std::vector<RobotEntry>& entries = robot_registry();
  std::sort(entries.begin(), entries.end(),
            [](const RobotEntry& a, const RobotEntry& b) { return a.name < b.name; });
  std::vector<Robot> robots;
  for (const RobotEntry& entry : entries) {
    Robot robot{&entry, make_states(entry), {}};
    for (auto make : {&runtime_kernels, &kdl_kernels, &dart_kernels, &mujoco_kernels}) {
      std::vector<Kernel> k = make(entry, robot.states);
      robot.kernels.insert(robot.kernels.end(), k.begin(), k.end());
    }
    std::vector<Kernel> generated = entry.generated_kernels(robot.states);
    robot.kernels.insert(robot.kernels.begin(), generated.begin(), generated.end());
    robots.push_back(std::move(robot));
  }
  return robots;
}

/// ||a - b|| / max(1, ||b||), Frobenius, as tests/peers. (Plain loops: Eigen's AVX-512 norm
/// draws a false -Wmaybe-uninitialized from GCC 12.)
double relative_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return INFINITY;
  double difference = 0.0, reference = 0.0;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    difference += (a.data()[i] - b.data()[i]) * (a.data()[i] - b.data()[i]);
    reference += b.data()[i] * b.data()[i];
  }
  return std::sqrt(difference) / std::max(1.0, std::sqrt(reference));
}

/// Every kernel against its quantity's reference at the first kCheckStates states, through the
/// very code that is timed. The generated-only quantities are checked through identities:
/// C(q, qd) qd against the Coriolis vector, Y(q, qd, qdd) * kParams against the inverse dynamics.
/// Returns false, having printed every failure, if any error exceeds the tolerance.
bool check_agreement(const std::vector<Robot>& robots) {
  bool ok = true;
  std::fprintf(stderr, "Agreement with dyngen (worst relative error over %d states):\n",
               kCheckStates);
  for (const Robot& robot : robots)
    for (const Kernel& k : robot.kernels) {
      const std::string* against = &k.quantity;
      static const std::string kCoriolis = "coriolis_vector", kInverse = "inverse_dynamics";
      if (k.quantity == "coriolis_matrix") against = &kCoriolis;
      if (k.quantity == "regressor") against = &kInverse;
      const Kernel* ref = robot.reference(*against);
      if (!ref || (ref == &k)) continue;
      if (k.value(0).size() == 0) {  // timing only: a peer's nearest equivalent, or differences
        std::fprintf(stderr, "  %-50s timing only (not the same quantity, or approximate)\n",
                     name_of(k).c_str());
        continue;
      }
      const std::vector<double>& p = robot.entry->standard_params;
      double worst = 0.0;
      for (int s = 0; s < kCheckStates; ++s) {
        Eigen::MatrixXd value = k.value(s);
        const int n = robot.states->dof;
        if (k.quantity == "coriolis_matrix")
          value = value * Eigen::Map<const Eigen::VectorXd>(robot.states->qd_at(s), n);
        if (k.quantity == "regressor") {
          if (value.cols() != static_cast<int>(p.size())) continue;
          value = value * Eigen::Map<const Eigen::VectorXd>(p.data(), p.size());
        }
        const double error = relative_error(value, ref->value(s));
        if (!(error <= worst)) worst = error;  // NaN counts as the worst
      }
      const bool agrees = worst <= kRelativeTolerance;
      ok = ok && agrees;
      std::fprintf(stderr, "  %-50s vs %-10s %.1e%s\n", name_of(k).c_str(), ref->impl.c_str(),
                   worst, agrees ? "" : "   <-- DISAGREES");
    }
  if (!ok)
    std::fprintf(stderr,
                 "peer_bench: some implementations disagree with dyngen beyond %.0e relative "
                 "(marked above); not timing numbers that may be of different quantities.\n",
                 kRelativeTolerance);
  return ok;
}

int run_callgrind(const std::vector<Robot>& robots, const std::string& impl,
                  const std::string& robot_name, const std::string& quantity, long calls) {
  // "all", one name, or a comma-separated list of names.
  const auto matches = [](const std::string& pattern, const std::string& s) {
    if (pattern == "all") return true;
    std::size_t begin = 0;
    while (begin <= pattern.size()) {
      const std::size_t end = std::min(pattern.find(',', begin), pattern.size());
      if (pattern.compare(begin, end - begin, s) == 0) return true;
      begin = end + 1;
    }
    return false;
  };
  const long sweeps = std::max(1L, (calls + kStates - 1) / kStates);
  int selected = 0;
  CALLGRIND_START_INSTRUMENTATION;
  for (const Robot& robot : robots)
    for (const Kernel& k : robot.kernels) {
      if (!matches(impl, k.impl) || !matches(robot_name, k.robot) || !matches(quantity, k.quantity))
        continue;
      k.sweep();  // first calls resolve symbols, fill caches and lazily built tables
      CALLGRIND_ZERO_STATS;
      for (long i = 0; i < sweeps; ++i) k.sweep();
      const std::string dump = name_of(k) + " calls=" + std::to_string(sweeps * kStates);
      CALLGRIND_DUMP_STATS_AT(dump.c_str());
      ++selected;
    }
  CALLGRIND_STOP_INSTRUMENTATION;
  if (selected == 0) {
    std::fprintf(stderr, "peer_bench: no kernel matches %s %s %s\n", impl.c_str(),
                 robot_name.c_str(), quantity.c_str());
    return 2;
  }
  if (!RUNNING_ON_VALGRIND)
    std::fprintf(stderr, "peer_bench: not running under callgrind, nothing was counted\n");
  return 0;
}

int run(int argc, char** argv) {
  const std::vector<Robot> robots = load_robots();
  if (robots.empty()) {
    std::fprintf(stderr, "peer_bench: no robot registered\n");
    return 2;
  }
  if (!check_agreement(robots)) return 1;

  if (argc >= 2 && std::string(argv[1]) == "--check-only") return 0;
  if (argc >= 2 && std::string(argv[1]) == "--callgrind") {
    if (argc != 6) {
      std::fprintf(stderr, "usage: %s --callgrind IMPL ROBOT QUANTITY CALLS\n", argv[0]);
      return 2;
    }
    return run_callgrind(robots, argv[2], argv[3], argv[4], std::atol(argv[5]));
  }

  for (const Robot& robot : robots)
    for (const Kernel& k : robot.kernels)
      // One iteration is one call: a batch is a sweep over the states.
      benchmark::RegisterBenchmark(name_of(k).c_str(), [&k](benchmark::State& state) {
        while (state.KeepRunningBatch(kStates)) k.sweep();
      });
  // The named frame of each tree's frame_pose and frame_jacobian, for peer_report.py.
  for (const Robot& robot : robots)
    if (robot.entry->is_tree())
      benchmark::AddCustomContext("frame_" + robot.entry->name, robot.entry->frame);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace

}  // namespace bench

int main(int argc, char** argv) {
  try {
    return bench::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "peer_bench: %s\n", e.what());
    return 1;
  }
}
