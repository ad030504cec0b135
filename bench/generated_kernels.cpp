// dyngen's generated functions for one robot, T = double. Compiled once per generated header
// (DYNGEN_MODEL_HEADER, DYNGEN_MODEL_NAMESPACE, DYNGEN_URDF_FILE, as in tests/peers), each
// translation unit registering its robot before main.
#include <Eigen/Cholesky>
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

/// Five-point central differences of f along each of n unit directions, the columns of an
/// n x n block: what differentiating dyngen's own functions numerically costs (4n calls).
template <class F>
void differences(const F& f, const double* x, double* block) {
  constexpr double h = 1e-4;
  std::array<double, kDof> shifted, plus2, plus1, minus1, minus2;
  for (int j = 0; j < kDof; ++j) {
    const double offsets[4] = {2 * h, h, -h, -2 * h};
    std::array<double, kDof>* outs[4] = {&plus2, &plus1, &minus1, &minus2};
    for (int k = 0; k < 4; ++k) {
      std::copy(x, x + kDof, shifted.begin());
      shifted[j] += offsets[k];
      f(shifted.data(), outs[k]->data());
    }
    for (int i = 0; i < kDof; ++i)
      block[i * kDof + j] = (8 * (plus1[i] - minus1[i]) - (plus2[i] - minus2[i])) / (12 * h);
  }
}

/// An n x (blocks n) row-major array as one matrix (the derivative blocks side by side).
template <int Blocks>
Eigen::MatrixXd blocks(const std::array<double, Blocks * kDof * kDof>& a) {
  Eigen::MatrixXd m(kDof, Blocks * kDof);
  for (int b = 0; b < Blocks; ++b)
    m.middleCols(b * kDof, kDof) =
        Eigen::Map<const RowMajor<kDof, kDof>>(a.data() + b * kDof * kDof);
  return m;
}

/// The controller functions (issue 18): forward dynamics (the states' qdd stand for the torques),
/// B^-1, the derivatives, the JointTrig overloads and the fused call, next to dyngen's own
/// alternatives: the runtime's path (Eigen's Cholesky on the generated B and h) and finite
/// differences of the generated functions. Those two are other implementations ("dyngen_LLT",
/// "dyngen_FD"); the differences are timing-only (their value is approximate by construction).
void add_controller_kernels(std::shared_ptr<const States> st, std::vector<Kernel>& out) {
  const auto add = [&](const char* quantity, const char* impl, auto call, auto read) {
    out.push_back(bench::make_kernel(model::kRobotName, quantity, impl, st, call, read));
  };
  using Matrix = Eigen::Matrix<double, kDof, kDof, Eigen::RowMajor>;
  using Vector = Eigen::Matrix<double, kDof, 1>;
  {
    auto qdd = std::make_shared<std::array<double, kDof>>();
    add(
        "forward_dynamics", "dyngen",
        [st, qdd](int s) {
          model::forward_dynamics(st->q_at(s), st->qd_at(s), st->qdd_at(s), qdd->data());
          escape(qdd->data());
        },
        [qdd] { return read<kDof, 1>(*qdd); });
  }
  {
    auto qdd = std::make_shared<Vector>();
    auto bh = std::make_shared<std::array<double, kDof*(kDof + 1)>>();
    add(
        "forward_dynamics", "dyngen_LLT",
        [st, qdd, bh](int s) {
          model::mass_matrix_and_nonlinear_effects(st->q_at(s), st->qd_at(s), bh->data(),
                                                   bh->data() + kDof * kDof);
          const Eigen::Map<const Matrix> b(bh->data());
          const Eigen::Map<const Vector> h(bh->data() + kDof * kDof), tau(st->qdd_at(s));
          *qdd = b.llt().solve(tau - h);
          escape(qdd->data());
        },
        [qdd] { return Eigen::MatrixXd(*qdd); });
  }
  {
    auto binv = std::make_shared<std::array<double, kDof * kDof>>();
    add(
        "inverse_mass_matrix", "dyngen",
        [st, binv](int s) {
          model::inverse_mass_matrix(st->q_at(s), binv->data());
          escape(binv->data());
        },
        [binv] { return read<kDof, kDof>(*binv); });
  }
  {
    auto binv = std::make_shared<Matrix>();
    auto b = std::make_shared<std::array<double, kDof * kDof>>();
    add(
        "inverse_mass_matrix", "dyngen_LLT",
        [st, binv, b](int s) {
          model::mass_matrix(st->q_at(s), b->data());
          *binv = Eigen::Map<const Matrix>(b->data()).llt().solve(Matrix::Identity());
          escape(binv->data());
        },
        [binv] { return Eigen::MatrixXd(*binv); });
  }
  {
    auto d = std::make_shared<std::array<double, 2 * kDof * kDof>>();
    add(
        "inverse_dynamics_derivatives", "dyngen",
        [st, d](int s) {
          model::inverse_dynamics_derivatives(st->q_at(s), st->qd_at(s), st->qdd_at(s), d->data(),
                                              d->data() + kDof * kDof);
          escape(d->data());
        },
        [d] { return blocks<2>(*d); });
    add(
        "inverse_dynamics_derivatives", "dyngen_FD",
        [st, d](int s) {
          const double *q = st->q_at(s), *qd = st->qd_at(s), *qdd = st->qdd_at(s);
          differences(
              [&](const double* x, double* tau) { model::inverse_dynamics(x, qd, qdd, tau); }, q,
              d->data());
          differences(
              [&](const double* x, double* tau) { model::inverse_dynamics(q, x, qdd, tau); }, qd,
              d->data() + kDof * kDof);
          escape(d->data());
        },
        [] { return Eigen::MatrixXd(); });
  }
  {
    auto d = std::make_shared<std::array<double, 3 * kDof * kDof>>();
    add(
        "forward_dynamics_derivatives", "dyngen",
        [st, d](int s) {
          model::forward_dynamics_derivatives(st->q_at(s), st->qd_at(s), st->qdd_at(s), d->data(),
                                              d->data() + kDof * kDof, d->data() + 2 * kDof * kDof);
          escape(d->data());
        },
        [d] { return blocks<3>(*d); });
    add(
        "forward_dynamics_derivatives", "dyngen_FD",
        [st, d](int s) {
          const double *q = st->q_at(s), *qd = st->qd_at(s), *tau = st->qdd_at(s);
          differences([&](const double* x, double* a) { model::forward_dynamics(x, qd, tau, a); },
                      q, d->data());
          differences([&](const double* x, double* a) { model::forward_dynamics(q, x, tau, a); },
                      qd, d->data() + kDof * kDof);
          differences([&](const double* x, double* a) { model::forward_dynamics(q, qd, x, a); },
                      tau, d->data() + 2 * kDof * kDof);
          escape(d->data());
        },
        [] { return Eigen::MatrixXd(); });
  }
  // The JointTrig overloads on sines and cosines computed beforehand (what a control cycle that
  // shares them pays per call), and joint_trig itself.
  auto trig = std::make_shared<std::vector<model::JointTrig<double>>>(st->count);
  for (int s = 0; s < st->count; ++s) model::joint_trig(st->q_at(s), (*trig)[s]);
  {
    auto t = std::make_shared<model::JointTrig<double>>();
    add(
        "joint_trig", "dyngen",
        [st, t](int s) {
          model::joint_trig(st->q_at(s), *t);
          escape(t.get());
        },
        [t] { return Eigen::MatrixXd(Eigen::Map<const Vector>(t->s)); });
  }
  {
    auto pose = std::make_shared<std::array<double, 16>>();
    add(
        "forward_kinematics_trig", "dyngen",
        [trig, pose](int s) {
          model::forward_kinematics((*trig)[s], pose->data());
          escape(pose->data());
        },
        [pose] { return read<4, 4>(*pose); });
  }
  {
    auto j = std::make_shared<std::array<double, 6 * kDof>>();
    add(
        "jacobian_trig", "dyngen",
        [trig, j](int s) {
          model::jacobian((*trig)[s], j->data());
          escape(j->data());
        },
        [j] { return read<6, kDof>(*j); });
  }
  // The fused call against the four separate ones it replaces (one quantity, two
  // implementations, so that the agreement check compares them).
  {
    auto all = std::make_shared<std::array<double, 16 + 6 * kDof + kDof * kDof + kDof>>();
    const auto value = [all] {
      return Eigen::MatrixXd(Eigen::Map<const Eigen::VectorXd>(all->data(), all->size()));
    };
    add(
        "controller_terms", "dyngen",
        [st, all](int s) {
          double* p = all->data();
          model::controller_terms(st->q_at(s), st->qd_at(s), p, p + 16, p + 16 + 6 * kDof,
                                  p + 16 + 6 * kDof + kDof * kDof);
          escape(p);
        },
        value);
    add(
        "controller_terms", "dyngen_separate",
        [st, all](int s) {
          double* p = all->data();
          model::forward_kinematics(st->q_at(s), p);
          model::jacobian(st->q_at(s), p + 16);
          model::mass_matrix_and_nonlinear_effects(st->q_at(s), st->qd_at(s), p + 16 + 6 * kDof,
                                                   p + 16 + 6 * kDof + kDof * kDof);
          escape(p);
        },
        value);
  }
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
  add_controller_kernels(st, out);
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
