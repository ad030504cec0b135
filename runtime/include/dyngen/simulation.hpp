// Simulation over any Model (dyngen/model.hpp): integration of the forward dynamics
//   qdd = f(q, qd, tau(t, q, qd)) = B^-1 (tau - C qd - F_v qd - f_s(qd) - g)
// (Siciliano et al., *Robotics*, Sec. 7.6: given q(t_k), qd(t_k), tau(t_k), compute qdd(t_k),
// then integrate numerically with step Delta t), with the state x = (q, qd).
//
// Two integrators:
//  * semi-implicit (symplectic) Euler: qd_{k+1} = qd_k + h f(t_k, q_k, qd_k), then
//    q_{k+1} = q_k + h qd_{k+1}. First order, one evaluation of f per step. With a constant B it is
//    the symplectic Euler method, whose energy error stays bounded (it oscillates, O(h)) instead of
//    drifting as explicit Euler's does. With a configuration-dependent B(q) (a non-separable
//    Hamiltonian) it is not exactly symplectic: for motions about an equilibrium the error still
//    stays bounded, for large chaotic motions it creeps up slowly (measured on planar2 in the
//    tests), much slower than explicit Euler's. Use RK4 where energy accuracy matters.
//  * classical Runge-Kutta 4: fourth order, four evaluations of f per step. The torque callback
//    is evaluated at each stage (t_k, t_k + h/2, t_k + h/2, t_k + h), so a feedback law sees the
//    stage state. Coulomb friction's sgn(qd) is discontinuous: near a velocity reversal the order
//    drops (any fixed-step method).
//
// An external wrench h_e at the tool enters through the torque callback: the book's model has
// tau - J^T h_e on the right (energy balance, Sec. 7.2.1), so a
// callback returning tau - J^T(q) h_e(t) simulates the robot pushing with h_e on the environment.
//
// For a generated model (fixed kDof) a step allocates nothing; `simulate` allocates only what the
// std::ostream does.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <ios>
#include <ostream>
#include <stdexcept>
#include <string>
#include <utility>

#include "dyngen/forward_dynamics.hpp"
#include "dyngen/model.hpp"

namespace dyngen {

/// The state of the robot: joint positions (rad or m) and velocities (rad/s or m/s).
template <class Model>
struct State {
  JointVector<Model> q;
  JointVector<Model> qd;
};

enum class Integrator {
  kSemiImplicitEuler,  ///< first order, 1 f per step
  kRungeKutta4,        ///< fourth order, 4 f per step
};

namespace detail {

/// One semi-implicit Euler step from (t, s) with the torque tau0 = torque(t, s.q, s.qd) already
/// evaluated (simulate() writes it to the CSV, and a stateful callback must be called once).
template <class Model>
State<Model> semi_implicit_euler_step(const Model& model, const State<Model>& s, double h,
                                      const JointVector<Model>& tau0) {
  State<Model> next;
  next.qd = s.qd + h * forward_dynamics(model, s.q, s.qd, tau0);
  next.q = s.q + h * next.qd;  // the *new* velocity: what makes it symplectic for constant B
  return next;
}

/// One RK4 step from (t, s) with tau0 = torque(t, s.q, s.qd) already evaluated.
template <class Model, class TorqueFn>
State<Model> rk4_step(const Model& model, const State<Model>& s, double t, double h,
                      const JointVector<Model>& tau0, TorqueFn& torque) {
  // x' = (qd, f(t, q, qd)): k_i = (dq_i, dqd_i).
  const JointVector<Model> dq1 = s.qd;
  const JointVector<Model> dqd1 = forward_dynamics(model, s.q, s.qd, tau0);

  const double th = t + 0.5 * h;
  const JointVector<Model> q2 = s.q + 0.5 * h * dq1;
  const JointVector<Model> dq2 = s.qd + 0.5 * h * dqd1;
  const JointVector<Model> dqd2 = forward_dynamics(model, q2, dq2, torque(th, q2, dq2));

  const JointVector<Model> q3 = s.q + 0.5 * h * dq2;
  const JointVector<Model> dq3 = s.qd + 0.5 * h * dqd2;
  const JointVector<Model> dqd3 = forward_dynamics(model, q3, dq3, torque(th, q3, dq3));

  const JointVector<Model> q4 = s.q + h * dq3;
  const JointVector<Model> dq4 = s.qd + h * dqd3;
  const JointVector<Model> dqd4 = forward_dynamics(model, q4, dq4, torque(t + h, q4, dq4));

  State<Model> next;
  next.q = s.q + (h / 6.0) * (dq1 + 2.0 * dq2 + 2.0 * dq3 + dq4);
  next.qd = s.qd + (h / 6.0) * (dqd1 + 2.0 * dqd2 + 2.0 * dqd3 + dqd4);
  return next;
}

}  // namespace detail

/// One semi-implicit Euler step of length h from the state s at time t. `torque(t, q, qd)` returns
/// the joint torques/forces (JointVector<Model>); it is called once.
template <class Model, class TorqueFn>
State<Model> semi_implicit_euler_step(const Model& model, const State<Model>& s, double t, double h,
                                      TorqueFn&& torque) {
  const JointVector<Model> tau0 = torque(t, s.q, s.qd);
  return detail::semi_implicit_euler_step(model, s, h, tau0);
}

/// One classical Runge-Kutta 4 step of length h from the state s at time t; `torque` as above,
/// called four times (t, t + h/2, t + h/2, t + h).
template <class Model, class TorqueFn>
State<Model> rk4_step(const Model& model, const State<Model>& s, double t, double h,
                      TorqueFn&& torque) {
  const JointVector<Model> tau0 = torque(t, s.q, s.qd);
  return detail::rk4_step(model, s, t, h, tau0, torque);
}

/// One step of the chosen integrator.
template <class Model, class TorqueFn>
State<Model> integrate_step(const Model& model, Integrator integrator, const State<Model>& s,
                            double t, double h, TorqueFn&& torque) {
  return integrator == Integrator::kRungeKutta4 ? rk4_step(model, s, t, h, torque)
                                                : semi_implicit_euler_step(model, s, t, h, torque);
}

/// The number of steps simulate() takes: N = ceil((t1 - t0) / h) (a ratio within 1e-9 of an
/// integer counts as that integer, so 1.0 / 1e-3 is 1000 steps, not 1001), at least 1. Throws
/// std::invalid_argument when N is not finite or above 2^53 (a step count a double and a long
/// both hold exactly; no simulation that long can finish anyway).
inline long simulation_steps(double t0, double t1, double h) {
  const double ratio = (t1 - t0) / h;
  constexpr double kMaxSteps = 9007199254740992.0;  // 2^53
  if (!(ratio <= kMaxSteps))                        // also NaN
    throw std::invalid_argument("simulate: (t1 - t0) / h is " + std::to_string(ratio) +
                                " steps: expected at most 2^53");
  const double nearest = std::round(ratio);
  const double steps =
      std::abs(ratio - nearest) <= 1e-9 * std::max(1.0, nearest) ? nearest : std::ceil(ratio);
  return std::max(1L, static_cast<long>(steps));
}

/// simulation_steps(t0, t1, h) after checking the interval: throws std::invalid_argument unless
/// t1 > t0 and h > 0 (both finite), or for more than 2^53 steps.
inline long checked_simulation_steps(double t0, double t1, double h) {
  if (!(std::isfinite(t0) && std::isfinite(t1) && t1 > t0) || !(std::isfinite(h) && h > 0))
    throw std::invalid_argument("simulate: needs finite t0 < t1 and a step h > 0");
  return simulation_steps(t0, t1, h);
}

/// Integrates from `initial` at t0 to t1 and returns the state at t1, calling
/// `on_sample(k, t, state, tau)` at every sample k = 0..N. The steps are uniform, (t1 - t0) / N
/// with N = simulation_steps(t0, t1, h) (so no step exceeds h and the last one ends exactly at
/// t1); sample k is at t0 + k (t1 - t0) / N, computed from k (no accumulated rounding).
/// `torque(t, q, qd)` gives the joint torques/forces; it is called once per sample with the
/// sample's state (the value on_sample gets, applied over the step; at the last sample, the
/// torque at the final state), plus 3 times per RK4 step at the stages.
/// Throws std::invalid_argument unless t1 > t0 and h > 0 (both finite).
template <class Model, class TorqueFn, class SampleFn>
State<Model> simulate_samples(const Model& model, const State<Model>& initial, double t0, double t1,
                              double h, TorqueFn&& torque, SampleFn&& on_sample,
                              Integrator integrator = Integrator::kRungeKutta4) {
  const long steps = checked_simulation_steps(t0, t1, h);
  const double step = (t1 - t0) / static_cast<double>(steps);
  State<Model> s = initial;
  for (long k = 0;; ++k) {
    const double t = k == steps ? t1 : t0 + static_cast<double>(k) * step;
    const JointVector<Model> tau = torque(t, s.q, s.qd);
    on_sample(k, t, s, tau);
    if (k == steps) break;
    s = integrator == Integrator::kRungeKutta4
            ? detail::rk4_step(model, s, t, step, tau, torque)
            : detail::semi_implicit_euler_step(model, s, step, tau);
  }
  return s;
}

/// simulate_samples() writing to `csv` a header row "t,q1..qn,qd1..qdn,tau1..taun,energy" and
/// one row per sample k = 0..N, energy = kinetic + potential (J); tau of the last row is
/// torque(t1, q, qd), the torque at the final state. Numbers are written with 17 significant
/// digits (doubles round-trip), the stream's own formatting is restored afterwards.
template <class Model, class TorqueFn>
State<Model> simulate(const Model& model, const State<Model>& initial, double t0, double t1,
                      double h, TorqueFn&& torque, std::ostream& csv,
                      Integrator integrator = Integrator::kRungeKutta4) {
  checked_simulation_steps(t0, t1, h);  // a bad interval writes nothing
  const int n = model.dof();
  const std::ios_base::fmtflags flags = csv.flags();
  const std::streamsize precision = csv.precision();
  csv.unsetf(std::ios_base::floatfield);  // general format: shortest of fixed / scientific
  csv.precision(17);
  const auto restore = [&] {
    csv.flags(flags);
    csv.precision(precision);
  };
  csv << 't';
  for (const char* name : {"q", "qd", "tau"})
    for (int i = 1; i <= n; ++i) csv << ',' << name << i;
  csv << ",energy\n";
  try {
    const State<Model> last = simulate_samples(
        model, initial, t0, t1, h, torque,
        [&](long, double t, const State<Model>& s, const JointVector<Model>& tau) {
          csv << t;
          for (int i = 0; i < n; ++i) csv << ',' << s.q[i];
          for (int i = 0; i < n; ++i) csv << ',' << s.qd[i];
          for (int i = 0; i < n; ++i) csv << ',' << tau[i];
          csv << ',' << total_energy(model, s.q, s.qd) << '\n';
        },
        integrator);
    restore();
    return last;
  } catch (...) {  // a torque callback that throws: the stream's formatting is still restored
    restore();
    throw;
  }
}

/// As above without the CSV: integrates from t0 to t1 and returns the final state.
template <class Model, class TorqueFn>
State<Model> simulate(const Model& model, const State<Model>& initial, double t0, double t1,
                      double h, TorqueFn&& torque,
                      Integrator integrator = Integrator::kRungeKutta4) {
  const long steps = checked_simulation_steps(t0, t1, h);
  const double step = (t1 - t0) / static_cast<double>(steps);
  State<Model> s = initial;
  for (long k = 0; k < steps; ++k)
    s = integrate_step(model, integrator, s, t0 + static_cast<double>(k) * step, step, torque);
  return s;
}

}  // namespace dyngen
