// dyngen's generated functions for one robot, T = double. Compiled once per generated header
// (DYNGEN_MODEL_HEADER, DYNGEN_MODEL_NAMESPACE, DYNGEN_URDF_FILE, as in tests/peers), each
// translation unit registering its robot before main.
#include <array>
#include <memory>
#include <type_traits>
#include <utility>

#include DYNGEN_MODEL_HEADER
#include "peer_bench.hpp"

namespace dyngen_models::DYNGEN_MODEL_NAMESPACE {

// Functions that headers from an older dyngen lack. A fallback taking a trailing pack loses
// overload resolution to a generated function of the same parameters (partial ordering prefers
// the template without the pack), so its return type tells whether the header has one; it is
// never defined, and only named in discarded `if constexpr` branches.
struct NotGenerated {};
template <class T, class... Unused>
NotGenerated coriolis_vector(const T*, const T*, T*, Unused...);
template <class T, class... Unused>
NotGenerated nonlinear_effects(const T*, const T*, T*, Unused...);
template <class T, class... Unused>
NotGenerated mass_matrix_and_nonlinear_effects(const T*, const T*, T*, T*, Unused...);

}  // namespace dyngen_models::DYNGEN_MODEL_NAMESPACE

namespace {

namespace model = dyngen_models::DYNGEN_MODEL_NAMESPACE;
using bench::escape;
using bench::Kernel;
using bench::States;

constexpr int kDof = model::kDof;
constexpr int kParams = model::kNumStandardParams;

// Only named in unevaluated decltype operands (hence maybe_unused: clang warns otherwise).
[[maybe_unused]] const double* const kIn = nullptr;
[[maybe_unused]] double* const kOut = nullptr;
constexpr bool kHasCoriolisVector =
    !std::is_same_v<decltype(model::coriolis_vector(kIn, kIn, kOut)), model::NotGenerated>;
constexpr bool kHasNonlinearEffects =
    !std::is_same_v<decltype(model::nonlinear_effects(kIn, kIn, kOut)), model::NotGenerated>;
constexpr bool kHasMassMatrixAndNonlinearEffects =
    !std::is_same_v<decltype(model::mass_matrix_and_nonlinear_effects(kIn, kIn, kOut, kOut)),
                    model::NotGenerated>;

// The generated arrays are row-major (Eigen wants a column vector column-major).
template <int Rows, int Cols>
using RowMajor = Eigen::Matrix<double, Rows, Cols, Cols == 1 ? Eigen::ColMajor : Eigen::RowMajor>;

template <int Rows, int Cols>
Eigen::MatrixXd read(const std::array<double, Rows * Cols>& a) {
  return Eigen::Map<const RowMajor<Rows, Cols>>(a.data());
}

std::vector<Kernel> generated_kernels(std::shared_ptr<const States> st) {
  std::vector<Kernel> out;
  const auto add = [&](const char* quantity, auto call, auto read) {
    out.push_back(bench::make_kernel(model::kRobotName, quantity, "dyngen", st, call, read));
  };
  // Each output buffer is shared by the kernel's call and its reader.
  {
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
    auto c = std::make_shared<std::array<double, kDof * kDof>>();
    add(
        "coriolis_matrix",
        [st, c](int s) {
          model::coriolis_matrix(st->q_at(s), st->qd_at(s), c->data());
          escape(c->data());
        },
        [c] { return read<kDof, kDof>(*c); });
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
    auto j = std::make_shared<std::array<double, 6 * kDof>>();
    add(
        "jacobian",
        [st, j](int s) {
          model::jacobian(st->q_at(s), j->data());
          escape(j->data());
        },
        [j] { return read<6, kDof>(*j); });
  }
  {
    auto pose = std::make_shared<std::array<double, 16>>();
    add(
        "forward_kinematics",
        [st, pose](int s) {
          model::forward_kinematics(st->q_at(s), pose->data());
          escape(pose->data());
        },
        [pose] { return read<4, 4>(*pose); });
  }
  {
    auto y = std::make_shared<std::array<double, kDof * kParams>>();
    add(
        "regressor",
        [st, y](int s) {
          model::regressor(st->q_at(s), st->qd_at(s), st->qdd_at(s), y->data());
          escape(y->data());
        },
        [y] { return read<kDof, kParams>(*y); });
  }
  if constexpr (kHasCoriolisVector) {
    auto c = std::make_shared<std::array<double, kDof>>();
    add(
        "coriolis_vector",
        [st, c](int s) {
          model::coriolis_vector(st->q_at(s), st->qd_at(s), c->data());
          escape(c->data());
        },
        [c] { return read<kDof, 1>(*c); });
  }
  if constexpr (kHasNonlinearEffects) {
    auto h = std::make_shared<std::array<double, kDof>>();
    add(
        "nonlinear_effects",
        [st, h](int s) {
          model::nonlinear_effects(st->q_at(s), st->qd_at(s), h->data());
          escape(h->data());
        },
        [h] { return read<kDof, 1>(*h); });
  }
  if constexpr (kHasMassMatrixAndNonlinearEffects) {
    // B and h side by side, n x (n + 1), as every implementation reports this quantity.
    auto bh = std::make_shared<std::array<double, kDof*(kDof + 1)>>();
    add(
        "mass_matrix_and_nonlinear_effects",
        [st, bh](int s) {
          model::mass_matrix_and_nonlinear_effects(st->q_at(s), st->qd_at(s), bh->data(),
                                                   bh->data() + kDof * kDof);
          escape(bh->data());
        },
        [bh] {
          Eigen::MatrixXd m(kDof, kDof + 1);
          m.leftCols(kDof) = Eigen::Map<const RowMajor<kDof, kDof>>(bh->data());
          m.col(kDof) = Eigen::Map<const Eigen::Matrix<double, kDof, 1>>(bh->data() + kDof * kDof);
          return m;
        });
  }
  return out;
}

[[maybe_unused]] const bool registered = [] {
  bench::robot_registry().push_back(
      {model::kRobotName, DYNGEN_URDF_FILE,
       std::vector<std::string>(model::kJointNames, model::kJointNames + kDof),
       std::vector<double>(model::kPositionLower, model::kPositionLower + kDof),
       std::vector<double>(model::kPositionUpper, model::kPositionUpper + kDof),
       std::vector<double>(model::kParams, model::kParams + model::kNumParams), generated_kernels,
       /*frame=*/""});
  return true;
}();

}  // namespace
