// Shared pieces of the peer benchmark (peer_bench.cpp): the random states, one timed
// implementation of one quantity (a Kernel), and the registry of robots the per-robot
// translation units (generated_kernels.cpp, compiled once per generated header) fill.
#pragma once

#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace bench {

/// Pre-generated states, cycled through by every kernel so that branch predictors and caches see
/// the variety of a real trajectory rather than one state over and over. Contiguous, dyngen's
/// joint order.
struct States {
  int dof = 0;
  int count = 0;
  std::vector<double> q, qd, qdd;  // count x dof, row s is state s

  const double* q_at(int s) const { return q.data() + s * dof; }
  const double* qd_at(int s) const { return qd.data() + s * dof; }
  const double* qdd_at(int s) const { return qdd.data() + s * dof; }
};

/// One implementation of one quantity. `sweep` makes one call at each state in turn (the timed
/// unit: count calls); `value` computes the quantity at state s through the same code and returns
/// it in dyngen's layout and joint order, for the agreement check.
struct Kernel {
  std::string robot, quantity, impl;
  std::function<void()> sweep;
  std::function<Eigen::MatrixXd(int)> value;
};

/// Keeps the compiler from dropping or merging calls whose output is never read: the output
/// escapes, and memory is treated as read and written, after every call.
inline void escape(const void* output) {
  benchmark::DoNotOptimize(output);
  benchmark::ClobberMemory();
}

/// A kernel from a per-state call and a reader of its result. The call is a template argument,
/// so sweep's loop inlines it: no indirect call per state, only one per sweep. The reader takes
/// no argument, or the state s when the conversion to dyngen's quantity needs the state (a peer
/// whose timed torque lacks the URDF's joint damping adds it there, outside the timed code).
template <class Call, class Read>
Kernel make_kernel(std::string robot, std::string quantity, std::string impl,
                   std::shared_ptr<const States> states, Call call, Read read) {
  Kernel k{std::move(robot), std::move(quantity), std::move(impl), {}, {}};
  k.sweep = [states, call]() mutable {
    for (int s = 0; s < states->count; ++s) call(s);
  };
  k.value = [call, read](int s) mutable {
    call(s);
    if constexpr (std::is_invocable_v<Read&, int>)
      return Eigen::MatrixXd(read(s));
    else
      return Eigen::MatrixXd(read());
  };
  return k;
}

/// What a per-robot translation unit knows: the generated header's metadata and its functions.
struct RobotEntry {
  std::string name;
  std::string urdf_path;
  std::vector<std::string> joint_names;
  std::vector<double> position_lower, position_upper;
  std::vector<double> standard_params;  ///< kParams: Y(q, qd, qdd) * these = inverse dynamics
  std::function<std::vector<Kernel>(std::shared_ptr<const States>)> generated_kernels;
  /// Empty for a serial robot (the quantities of generated_kernels.cpp, the tool frame's pose and
  /// Jacobian). For a kinematic tree (tree_kernels.cpp): the named frame (a URDF link) whose pose
  /// and Jacobian are timed as frame_pose and frame_jacobian, next to the tree's
  /// inverse_dynamics, mass_matrix and gravity; the peers then time these five only.
  std::string frame;

  bool is_tree() const { return !frame.empty(); }
};

/// Every robot, filled before main by the per-robot translation units.
std::vector<RobotEntry>& robot_registry();

/// The runtime's Newton-Euler (and kinematics) and the three peer libraries on one robot.
std::vector<Kernel> runtime_kernels(const RobotEntry& robot, std::shared_ptr<const States> states);
std::vector<Kernel> kdl_kernels(const RobotEntry& robot, std::shared_ptr<const States> states);
std::vector<Kernel> dart_kernels(const RobotEntry& robot, std::shared_ptr<const States> states);
std::vector<Kernel> mujoco_kernels(const RobotEntry& robot, std::shared_ptr<const States> states);

}  // namespace bench
