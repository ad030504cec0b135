// dyngen's generated functions for one kinematic tree (robots/urdf/trees/), T = double: the
// tree's inverse dynamics, mass matrix and gravity, and the pose and Jacobian of one named frame.
// Compiled once per generated header, as generated_kernels.cpp is for the serial robots
// (DYNGEN_MODEL_HEADER, DYNGEN_MODEL_NAMESPACE, DYNGEN_URDF_FILE), registering its robot before
// main. The header is generated with exactly these functions and --frames the one frame (see
// bench/CMakeLists.txt), so frame_poses and frame_jacobians compute that frame alone, as each
// peer's call computes one frame.
#include <array>
#include <memory>

#include DYNGEN_MODEL_HEADER
#include "peer_bench.hpp"

namespace {

namespace model = dyngen_models::DYNGEN_MODEL_NAMESPACE;
using bench::escape;
using bench::Kernel;
using bench::States;

constexpr int kDof = model::kDof;
static_assert(model::kNumFrames == 1, "the bench header has the one benchmarked frame");

template <int Rows, int Cols>
using RowMajor = Eigen::Matrix<double, Rows, Cols, Cols == 1 ? Eigen::ColMajor : Eigen::RowMajor>;

template <int Rows, int Cols>
Eigen::MatrixXd read(const std::array<double, Rows * Cols>& a) {
  return Eigen::Map<const RowMajor<Rows, Cols>>(a.data());
}

std::vector<Kernel> tree_kernels(std::shared_ptr<const States> st) {
  std::vector<Kernel> out;
  const auto add = [&](const char* quantity, auto call, auto read) {
    out.push_back(bench::make_kernel(model::kRobotName, quantity, "dyngen", st, call, read));
  };
  {
    // tau = B qdd + C qd + g + F_v qd: the URDF's <dynamics damping> is dyngen's viscous
    // friction, inside the timed function (kDof mul + kDof add). The peers time the rigid-body
    // torque and add their own reading of the damping for the agreement check (peer_kernels.cpp).
    auto tau = std::make_shared<std::array<double, kDof>>();
    add(
        "inverse_dynamics",
        [st, tau](int s) {
          model::inverse_dynamics(st->q_at(s), st->qd_at(s), st->qdd_at(s), tau->data());
          escape(tau->data());
        },
        [tau] { return read<kDof, 1>(*tau); });
  }
  {
    auto b = std::make_shared<std::array<double, kDof * kDof>>();
    add(
        "mass_matrix",
        [st, b](int s) {
          model::mass_matrix(st->q_at(s), b->data());
          escape(b->data());
        },
        [b] { return read<kDof, kDof>(*b); });
  }
  {
    auto g = std::make_shared<std::array<double, kDof>>();
    add(
        "gravity",
        [st, g](int s) {
          model::gravity(st->q_at(s), g->data());
          escape(g->data());
        },
        [g] { return read<kDof, 1>(*g); });
  }
  {
    auto pose = std::make_shared<std::array<double, 16>>();
    add(
        "frame_pose",
        [st, pose](int s) {
          model::frame_poses(st->q_at(s), pose->data());
          escape(pose->data());
        },
        [pose] { return read<4, 4>(*pose); });
  }
  {
    auto j = std::make_shared<std::array<double, 6 * kDof>>();
    add(
        "frame_jacobian",
        [st, j](int s) {
          model::frame_jacobians(st->q_at(s), j->data());
          escape(j->data());
        },
        [j] { return read<6, kDof>(*j); });
  }
  return out;
}

[[maybe_unused]] const bool registered = [] {
  bench::robot_registry().push_back(
      {model::kRobotName, DYNGEN_URDF_FILE,
       std::vector<std::string>(model::kJointNames, model::kJointNames + kDof),
       std::vector<double>(model::kPositionLower, model::kPositionLower + kDof),
       std::vector<double>(model::kPositionUpper, model::kPositionUpper + kDof),
       std::vector<double>(model::kParams, model::kParams + model::kNumParams), tree_kernels,
       model::kFrameNames[0]});
  return true;
}();

}  // namespace
