// Forward dynamics and simulation over a model (dyngen/forward_dynamics.hpp,
// dyngen/simulation.hpp): round trips through inverse dynamics, energy conservation and the
// energy balance of Siciliano et al., *Robotics*, Sec. 7.2.1, the integrators' orders, the CSV
// simulate() writes, and no heap allocation per step for a generated model.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "dyngen/forward_dynamics.hpp"
#include "dyngen/model.hpp"
#include "dyngen/rnea.hpp"
#include "dyngen/simulation.hpp"
#include "generated/panda.hpp"
#include "generated/planar2.hpp"
#include "generated/puma560.hpp"
#include "unit/runtime_test_chains.hpp"

// ---- Counting heap allocations (glibc): malloc is interposed in this executable only ---------

#if defined(__GLIBC__)
#define DYNGEN_TEST_COUNTS_MALLOC 1
namespace {
std::atomic<bool> g_count_mallocs{false};
std::atomic<long> g_mallocs{0};
}  // namespace
extern "C" void* __libc_malloc(size_t size);
// Every heap allocation of the process goes through malloc (operator new and Eigen's aligned
// allocator both call it), so counting here sees all of them.
extern "C" void* malloc(size_t size) {
  if (g_count_mallocs.load(std::memory_order_relaxed))
    g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
#endif

namespace {

using dyngen::JointVector;
using dyngen::State;
using dyngen::Vector6;
using dyngen::test::near_relative;
using dyngen::test::Random;
using Panda = dyngen_models::panda::Model;
using Puma = dyngen_models::puma560::Model;
using Planar2 = dyngen_models::planar2::Model;

template <class Model>
JointVector<Model> random_vector(const Model& model, Random& rng, double half_width) {
  JointVector<Model> v = dyngen::zero_joint_vector(model);
  for (int i = 0; i < model.dof(); ++i) v[i] = rng.uniform(-half_width, half_width);
  return v;
}

/// q within the joint limits (those of a generated header are finite for panda and puma560).
template <class Model>
JointVector<Model> random_q(const Model& model, Random& rng) {
  JointVector<Model> q = dyngen::zero_joint_vector(model);
  for (int i = 0; i < model.dof(); ++i) {
    const double lo = std::max(model.position_lower(i), -dyngen::test::kPi);
    const double hi = std::min(model.position_upper(i), dyngen::test::kPi);
    q[i] = rng.uniform(lo, hi);
  }
  return q;
}

Vector6 random_wrench(Random& rng) {
  Vector6 w;
  for (int i = 0; i < 3; ++i) w[i] = rng.uniform(-50, 50);  // N
  for (int i = 3; i < 6; ++i) w[i] = rng.uniform(-10, 10);  // N m
  return w;
}

// ---- (a) forward then inverse dynamics ------------------------------------------------------

/// tau -> qdd -> tau and qdd -> tau -> qdd, with and without a wrench, at random states.
template <class Model>
void expect_round_trips(const Model& model, unsigned seed) {
  Random rng(seed);
  for (int trial = 0; trial < 50; ++trial) {
    const JointVector<Model> q = random_q(model, rng);
    const JointVector<Model> qd = random_vector(model, rng, 2.0);
    const Vector6 wrench = trial % 2 == 0 ? Vector6::Zero() : random_wrench(rng);

    const JointVector<Model> tau = random_vector(model, rng, 50.0);
    const JointVector<Model> qdd = dyngen::forward_dynamics(model, q, qd, tau, wrench);
    EXPECT_TRUE(near_relative(dyngen::inverse_dynamics(model, q, qd, qdd, wrench), tau, 1e-10))
        << "trial " << trial;

    const JointVector<Model> qdd2 = random_vector(model, rng, 5.0);
    const JointVector<Model> tau2 = dyngen::inverse_dynamics(model, q, qd, qdd2, wrench);
    EXPECT_TRUE(near_relative(dyngen::forward_dynamics(model, q, qd, tau2, wrench), qdd2, 1e-10))
        << "trial " << trial;
  }
}

TEST(ForwardDynamics, RoundTripPanda) { expect_round_trips(Panda{}, 1); }
TEST(ForwardDynamics, RoundTripPuma560) { expect_round_trips(Puma{}, 2); }

/// The wrench convention against the runtime's Newton-Euler, which applies h_e as the terminal
/// condition of the backward recursion (Sec. 7.5.2, terminal conditions), not through J^T: a
/// wrong sign or frame of J^T h_e in forward_dynamics fails here.
void expect_chain_round_trip(const dyngen::Chain& chain, unsigned seed) {
  const dyngen::ChainModel model(chain);
  Random rng(seed);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = dyngen::test::random_q(chain, rng);
    const Eigen::VectorXd qd = rng.vector(chain.dof(), 2.0);
    const Eigen::VectorXd tau = rng.vector(chain.dof(), 50.0);
    dyngen::InverseDynamicsOptions options;
    options.tool_wrench = trial == 0 ? Vector6::Zero() : random_wrench(rng);
    const Eigen::VectorXd qdd = dyngen::forward_dynamics(model, q, qd, tau, options.tool_wrench);
    EXPECT_TRUE(near_relative(dyngen::inverse_dynamics(chain, q, qd, qdd, options), tau, 1e-10))
        << "trial " << trial;
  }
}

TEST(ForwardDynamics, RoundTripChainModelWithWrenchAgainstNewtonEuler) {
  Random rng(3);
  dyngen::test::PlanarArm arm = dyngen::test::PlanarArm::random(rng);
  dyngen::Chain planar = dyngen::test::planar_arm_standard_dh(arm, &rng);  // with friction
  planar.tool = dyngen::test::translation(0.1, 0.2, 0.05);
  expect_chain_round_trip(planar, 4);
  expect_chain_round_trip(dyngen::test::random_chain(rng, "RRPRRR"), 5);
}

/// A pure force along the tool's linear velocity direction with qd = 0: the book's B qdd =
/// -J^T h_e (everything else zero without gravity and friction) gives qdd = -B^-1 J^T h_e.
/// Independently of J^T h_e's sign, pushing *on* the environment accelerates the tool *away* from
/// the push: (J qdd)^T f < 0.
TEST(ForwardDynamics, PushingOnTheEnvironmentAcceleratesTheToolBack) {
  const Panda model;
  Random rng(6);
  for (int trial = 0; trial < 10; ++trial) {
    const JointVector<Panda> q = random_q(model, rng);
    const JointVector<Panda> qd = JointVector<Panda>::Zero();
    const Vector6 wrench = (Vector6() << rng.vector(10.0), Eigen::Vector3d::Zero()).finished();
    // tau = g: the wrench is the only unbalanced load (panda has no friction, qd = 0).
    const JointVector<Panda> qdd =
        dyngen::forward_dynamics(model, q, qd, dyngen::gravity(model, q), wrench);
    const Vector6 tool_acceleration = dyngen::jacobian(model, q) * qdd;  // Jdot qd = 0 at rest
    EXPECT_LT(tool_acceleration.head<3>().dot(wrench.head<3>()), 0.0) << "trial " << trial;
  }
}

// ---- (b) energy conservation with tau = 0 and no friction -------------------------------------

const auto kZeroTorque = [](double, const auto& q, const auto&) {
  return std::decay_t<decltype(q)>::Zero().eval();
};

/// max_k |E(t_k) - E(0)| over [0, duration] with tau = 0.
template <class Model>
double max_energy_error(const Model& model, const State<Model>& initial, double duration, double h,
                        dyngen::Integrator integrator) {
  const double e0 = dyngen::total_energy(model, initial.q, initial.qd);
  const long steps = dyngen::simulation_steps(0.0, duration, h);
  State<Model> s = initial;
  double worst = 0.0;
  for (long k = 0; k < steps; ++k) {
    s = dyngen::integrate_step(model, integrator, s, k * h, h, kZeroTorque);
    worst = std::max(worst, std::abs(dyngen::total_energy(model, s.q, s.qd) - e0));
  }
  return worst;
}

TEST(Simulation, Rk4ConservesEnergyOfFrictionlessPandaToFourthOrder) {
  const Panda model;
  Random rng(7);
  // Precondition: panda's kParams have no friction (else energy is not conserved).
  for (int trial = 0; trial < 5; ++trial)
    ASSERT_EQ(dyngen::friction(model, random_vector(model, rng, 3.0)).norm(), 0.0);
  const State<Panda> initial{random_q(model, rng), random_vector(model, rng, 1.0)};
  const double e0 = dyngen::total_energy(model, initial.q, initial.qd);
  const double kinetic0 = model.kinetic_energy(initial.q.data(), initial.qd.data());

  const double error_h =
      max_energy_error(model, initial, 1.0, 2e-3, dyngen::Integrator::kRungeKutta4);
  const double error_h2 =
      max_energy_error(model, initial, 1.0, 1e-3, dyngen::Integrator::kRungeKutta4);
  std::printf(
      "panda, 1 s, tau = 0: E0 = %.6g J (T0 = %.3g J); RK4 max |E - E0| = %.3e J (h = 2 "
      "ms), %.3e J (h = 1 ms), ratio %.1f\n",
      e0, kinetic0, error_h, error_h2, error_h / error_h2);
  // Accuracy: well below a millionth of the energy exchanged (the robot falls under gravity).
  EXPECT_LT(error_h2, 1e-6 * std::max(std::abs(e0), 1.0));
  // Fourth order: halving h divides the error by ~16 (an exact 16 needs the asymptotic regime;
  // a first- or second-order error would give 2 or 4).
  EXPECT_GT(error_h / error_h2, 10.0);
  EXPECT_LT(error_h / error_h2, 24.0);
}

// ---- (c) the book's energy balance with torque, friction and a wrench -------------------------

/// d(T + U)/dt = qd^T (tau - F_v qd - f_s(qd) - J^T h_e)   (Sec. 7.2.1, with dU/dt = qd^T g),
/// along a simulated puma560 trajectory: a motor torque, the robot file's (asymmetric Coulomb +
/// viscous) friction, and a constant wrench the tool exerts on the environment. The wrench enters
/// as the callback's tau - J^T h_e.
TEST(Simulation, EnergyBalanceAlongPuma560Trajectory) {
  const Puma model;
  Random rng(8);
  ASSERT_GT(dyngen::friction(model, random_vector(model, rng, 1.0)).norm(), 0.0);  // has friction
  const Vector6 wrench = random_wrench(rng);
  // Gravity compensation plus a sinusoid of 3x each joint's Coulomb level: the joints keep
  // reversing without sticking (a joint whose net torque is below the Coulomb level when its
  // velocity reaches zero sticks, where the sgn model is ill-posed and any fixed-step integrator
  // chatters).
  const JointVector<Puma> coulomb_up = dyngen::friction(model, JointVector<Puma>::Constant(1e-12));
  const JointVector<Puma> coulomb_down =
      dyngen::friction(model, JointVector<Puma>::Constant(-1e-12));
  JointVector<Puma> amplitude, frequency;
  for (int i = 0; i < 6; ++i) {
    amplitude[i] = 3.0 * std::max(std::abs(coulomb_up[i]), std::abs(coulomb_down[i]));
    frequency[i] = rng.uniform(2.0, 8.0);
  }
  const auto motor = [&](double t, const JointVector<Puma>& q) {
    JointVector<Puma> tau = dyngen::gravity(model, q);
    for (int i = 0; i < 6; ++i) tau[i] += amplitude[i] * std::sin(frequency[i] * t + i);
    return tau;
  };
  const auto torque = [&](double t, const JointVector<Puma>& q, const JointVector<Puma>&) {
    return (motor(t, q) - dyngen::jacobian(model, q).transpose() * wrench).eval();
  };
  const auto energy = [&](const State<Puma>& s) { return dyngen::total_energy(model, s.q, s.qd); };

  const double h = 1e-4;
  std::vector<State<Puma>> states{{random_q(model, rng), random_vector(model, rng, 1.0)}};
  for (int k = 0; k < 5000; ++k)
    states.push_back(dyngen::rk4_step(model, states.back(), k * h, h, torque));

  double worst = 0.0, power_scale = 0.0;
  int checked = 0;
  for (size_t k = 1; k + 1 < states.size(); ++k) {
    // Skip samples near a velocity reversal (|qd_i| < 0.01 rad/s within 5 steps): f_s jumps
    // there, inside an RK4 step the order drops, and the central difference does not resolve the
    // kink of the power.
    if (k < 5 || k + 5 >= states.size()) continue;
    bool reversal = false;
    for (size_t j = k - 5; j <= k + 5; ++j)
      for (int i = 0; i < 6; ++i) reversal = reversal || std::abs(states[j].qd[i]) < 1e-2;
    if (reversal) continue;
    const State<Puma>& s = states[k];
    const double t = static_cast<double>(k) * h;
    const double power = s.qd.dot(motor(t, s.q) - dyngen::friction(model, s.qd) -
                                  dyngen::jacobian(model, s.q).transpose() * wrench);
    const double dEdt = (energy(states[k + 1]) - energy(states[k - 1])) / (2 * h);
    worst = std::max(worst, std::abs(dEdt - power));
    power_scale = std::max(power_scale, std::abs(power));
    ++checked;
  }
  std::printf(
      "puma560 energy balance, 0.5 s, h = 0.1 ms: max |dE/dt - power| = %.3e W over %d "
      "samples, max |power| = %.3g W\n",
      worst, checked, power_scale);
  ASSERT_GT(checked, 3000);
  // Central difference O(h^2) plus RK4's O(h^4): far below the power; leaving out friction or
  // the wrench (or getting a sign wrong) makes the mismatch a sizeable fraction of it.
  EXPECT_LT(worst, 1e-5 * power_scale);
}

// ---- (d) semi-implicit Euler -----------------------------------------------------------------

/// Error of the state at time 0.5 s against RK4 with a tiny step.
template <class Model>
double euler_state_error(const Model& model, const State<Model>& initial, double h,
                         const State<Model>& reference) {
  const State<Model> s = dyngen::simulate(model, initial, 0.0, 0.5, h, kZeroTorque,
                                          dyngen::Integrator::kSemiImplicitEuler);
  return std::max((s.q - reference.q).template lpNorm<Eigen::Infinity>(),
                  (s.qd - reference.qd).template lpNorm<Eigen::Infinity>());
}

TEST(Simulation, SemiImplicitEulerIsFirstOrder) {
  const Panda model;
  Random rng(9);
  const State<Panda> initial{random_q(model, rng), random_vector(model, rng, 1.0)};
  const State<Panda> reference = dyngen::simulate(model, initial, 0.0, 0.5, 1e-4, kZeroTorque);
  const double e1 = euler_state_error(model, initial, 1e-3, reference);
  const double e2 = euler_state_error(model, initial, 5e-4, reference);
  std::printf(
      "semi-implicit Euler, panda, 0.5 s: state error %.3e (h = 1 ms), %.3e (h = 0.5 ms), "
      "ratio %.2f\n",
      e1, e2, e1 / e2);
  EXPECT_GT(e1 / e2, 1.7);
  EXPECT_LT(e1 / e2, 2.3);
}

/// Energy error bounded: over 20 s of the frictionless double pendulum (planar2, gravity along -y
/// of the base, hanging at q = (-pi/2, 0)) swinging about its hanging equilibrium, the error of
/// semi-implicit Euler oscillates at O(h) without growing, while explicit Euler's (same f, same h;
/// q advanced with the *old* velocity) grows steadily. Measured (h = 1 ms): 5.5e-2 J in every 2.5 s
/// window. (Started near the horizontal, the motion is chaotic and the error creeps up, 1.4 J ->
/// 3.6 J over 20 s: with B(q) the method is not exactly symplectic; see simulation.hpp.)
TEST(Simulation, SemiImplicitEulerEnergyErrorStaysBoundedAndIsFirstOrder) {
  const Planar2 model;
  ASSERT_EQ(dyngen::friction(model, JointVector<Planar2>(1.0, -2.0)).norm(), 0.0);
  const State<Planar2> initial{JointVector<Planar2>(-1.3, 0.2), JointVector<Planar2>(0.0, 0.0)};
  const double e0 = dyngen::total_energy(model, initial.q, initial.qd);
  double semi_first[2] = {0, 0}, semi_last[2] = {0, 0}, explicit_last = 0;
  for (int refinement = 0; refinement < 2; ++refinement) {
    const double h = refinement == 0 ? 1e-3 : 5e-4;
    const int steps = static_cast<int>(std::lround(20.0 / h));
    State<Planar2> semi = initial, explicit_euler = initial;
    for (int k = 0; k < steps; ++k) {
      semi = dyngen::semi_implicit_euler_step(model, semi, k * h, h, kZeroTorque);
      const double semi_error = std::abs(dyngen::total_energy(model, semi.q, semi.qd) - e0);
      if (k < steps / 4) semi_first[refinement] = std::max(semi_first[refinement], semi_error);
      if (k >= 3 * steps / 4) semi_last[refinement] = std::max(semi_last[refinement], semi_error);
      if (refinement == 0) {
        const JointVector<Planar2> qdd = dyngen::forward_dynamics(
            model, explicit_euler.q, explicit_euler.qd, JointVector<Planar2>::Zero());
        explicit_euler.q += h * explicit_euler.qd;
        explicit_euler.qd += h * qdd;
        if (k >= 3 * steps / 4)
          explicit_last = std::max(
              explicit_last,
              std::abs(dyngen::total_energy(model, explicit_euler.q, explicit_euler.qd) - e0));
      }
    }
  }
  std::printf(
      "planar2, 20 s: semi-implicit Euler max |E - E0| = %.3e J (first 5 s), %.3e J (last "
      "5 s) at h = 1 ms; %.3e J (last 5 s) at h = 0.5 ms; explicit Euler %.3e J (last 5 s, "
      "h = 1 ms); |E0| = %.4g J\n",
      semi_first[0], semi_last[0], semi_last[1], explicit_last, std::abs(e0));
  EXPECT_LT(semi_last[0], 1.2 * semi_first[0]);  // no secular growth
  EXPECT_LT(semi_last[0], 0.1 * explicit_last);
  // First order: the error amplitude halves with h.
  EXPECT_NEAR(semi_last[0] / semi_last[1], 2.0, 0.3);
}

// ---- simulate()'s CSV ---------------------------------------------------------------------------

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  for (std::string field; std::getline(stream, field, ',');) fields.push_back(field);
  return fields;
}

TEST(Simulation, CsvHasHeaderOneRowPerSampleAndEndsAtTheReturnedState) {
  const Panda model;
  Random rng(10);
  const State<Panda> initial{random_q(model, rng), random_vector(model, rng, 1.0)};
  // A state feedback, so that the tau columns depend on the state written next to them.
  const auto torque = [&](double t, const JointVector<Panda>& q, const JointVector<Panda>& qd) {
    return (dyngen::gravity(model, q) - 0.02 * qd + JointVector<Panda>::Constant(0.1 * std::sin(t)))
        .eval();
  };
  std::ostringstream out;
  out.precision(3);  // restored by simulate, and not used by it
  const State<Panda> final_state = dyngen::simulate(model, initial, 0.0, 0.1, 0.01, torque, out);
  EXPECT_EQ(out.precision(), 3);

  std::istringstream in(out.str());
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  const std::vector<std::string> header = split(line);
  ASSERT_EQ(header.size(), 1u + 3 * 7 + 1);
  EXPECT_EQ(header.front(), "t");
  EXPECT_EQ(header[1], "q1");
  EXPECT_EQ(header[7], "q7");
  EXPECT_EQ(header[8], "qd1");
  EXPECT_EQ(header[15], "tau1");
  EXPECT_EQ(header[21], "tau7");
  EXPECT_EQ(header.back(), "energy");

  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (const std::string& field : split(line)) row.push_back(std::stod(field));
    ASSERT_EQ(row.size(), header.size());
    rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), 11u);  // t = 0, 0.01, ..., 0.1
  for (size_t k = 0; k < rows.size(); ++k) EXPECT_DOUBLE_EQ(rows[k][0], 0.01 * k);
  EXPECT_EQ(rows.back()[0], 0.1);

  // 17 significant digits: the last row is the returned state exactly, the first the initial one.
  const auto row_state = [](const std::vector<double>& row) {
    State<Panda> s;
    for (int i = 0; i < 7; ++i) {
      s.q[i] = row[1 + i];
      s.qd[i] = row[8 + i];
    }
    return s;
  };
  const State<Panda> first = row_state(rows.front()), last = row_state(rows.back());
  EXPECT_EQ(first.q, initial.q);
  EXPECT_EQ(first.qd, initial.qd);
  EXPECT_EQ(last.q, final_state.q);
  EXPECT_EQ(last.qd, final_state.qd);
  for (const std::vector<double>& row : rows) {
    const State<Panda> s = row_state(row);
    const JointVector<Panda> tau = torque(row[0], s.q, s.qd);
    for (int i = 0; i < 7; ++i) EXPECT_EQ(row[15 + i], tau[i]);
    EXPECT_EQ(row.back(), dyngen::total_energy(model, s.q, s.qd));
  }
  // The same integration without the CSV.
  const State<Panda> again = dyngen::simulate(model, initial, 0.0, 0.1, 0.01, torque);
  EXPECT_EQ(again.q, final_state.q);
  EXPECT_EQ(again.qd, final_state.qd);
}

TEST(Simulation, StepCountLandsOnTheEndTime) {
  EXPECT_EQ(dyngen::simulation_steps(0.0, 1.0, 1e-3), 1000);
  EXPECT_EQ(dyngen::simulation_steps(0.0, 1.0, 0.3), 4);  // no step longer than h
  EXPECT_EQ(dyngen::simulation_steps(0.0, 1e-6, 1.0), 1);
  const Panda model;
  const State<Panda> s{JointVector<Panda>::Zero(), JointVector<Panda>::Zero()};
  std::ostringstream out;
  EXPECT_THROW(dyngen::simulate(model, s, 1.0, 1.0, 0.1, kZeroTorque, out), std::invalid_argument);
  EXPECT_THROW(dyngen::simulate(model, s, 0.0, 1.0, 0.0, kZeroTorque, out), std::invalid_argument);
}

// ---- no heap per step for a generated model ----------------------------------------------------

TEST(ForwardDynamics, NoHeapAllocationPerStepForAGeneratedModel) {
#if defined(DYNGEN_TEST_COUNTS_MALLOC)
  const Panda model;
  Random rng(11);
  State<Panda> s{random_q(model, rng), random_vector(model, rng, 1.0)};
  const Vector6 wrench = random_wrench(rng);
  const JointVector<Panda> tau = random_vector(model, rng, 10.0);
  // Sanity of the counter: a dynamic Eigen vector allocates.
  g_mallocs = 0;
  g_count_mallocs = true;
  {
    Eigen::VectorXd dynamic = Eigen::VectorXd::Constant(7, 1.0);
    double* volatile escape = dynamic.data();  // the allocation cannot be optimised away
    (void)escape;
  }
  g_count_mallocs = false;
  ASSERT_GT(g_mallocs.load(), 0);

  g_mallocs = 0;
  g_count_mallocs = true;
  JointVector<Panda> qdd = dyngen::forward_dynamics(model, s.q, s.qd, tau, wrench);
  for (int k = 0; k < 10; ++k) {
    s = dyngen::rk4_step(model, s, k * 1e-3, 1e-3, kZeroTorque);
    s = dyngen::semi_implicit_euler_step(model, s, k * 1e-3, 1e-3, kZeroTorque);
  }
  g_count_mallocs = false;
  EXPECT_EQ(g_mallocs.load(), 0);
  EXPECT_TRUE(qdd.allFinite());
  EXPECT_TRUE(s.q.allFinite());
#else
  GTEST_SKIP() << "malloc is counted on glibc only";
#endif
}

}  // namespace
