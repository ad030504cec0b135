// SPDX-License-Identifier: BSD-3-Clause
//
// simulate() in a generated model's Python module: RK4 or semi-implicit Euler over the generated
// forward dynamics (the runtime's simulation.hpp steps), the whole trajectory returned as arrays.
#pragma once

#include <pybind11/pybind11.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "dyngen/python/arrays.hpp"
#include "dyngen/python/eigen_arrays.hpp"
#include "dyngen/simulation.hpp"

namespace dyngen::python {

/// A simulated trajectory: K + 1 samples at t_k, the state, the torque applied over step k and
/// the total energy (kinetic + potential) at each.
struct Trajectory {
  py::object t, q, qd, tau, energy;
};

/// The joint torques of a simulation at (t, q, qd): zero (None), a constant (n,) array, or a
/// Python callable torque(t, q, qd) -> (n,).
template <class Model>
class TorqueInput {
 public:
  explicit TorqueInput(py::handle torque) : callable_(PyCallable_Check(torque.ptr()) != 0) {
    if (callable_)
      function_ = py::reinterpret_borrow<py::object>(torque);
    else if (torque.is_none())
      constant_.setZero();
    else
      constant_ = joint_vector<Model>("simulate", "torque", torque);
  }

  JointVector<Model> operator()(double t, const JointVector<Model>& q,
                                const JointVector<Model>& qd) const {
    if (!callable_) return constant_;
    return joint_vector<Model>("simulate", "torque(t, q, qd)'s result",
                               function_(t, to_array(q), to_array(qd)));
  }

 private:
  bool callable_;
  py::object function_;
  JointVector<Model> constant_;
};

/// simulate(q0, qd0, duration, step, torque, integrator): samples k = 0..K at t_k = k duration/K,
/// K = ceil(duration / step) (dyngen::simulation_steps), as dyngen::simulate() takes them.
template <class Model>
Trajectory simulate_trajectory(py::handle q0, py::handle qd0, double duration, double step,
                               py::handle torque, const std::string& integrator) {
  const Model model;
  if (!(std::isfinite(duration) && duration > 0) || !(std::isfinite(step) && step > 0))
    throw py::value_error("simulate(): needs a finite duration > 0 and step > 0, got duration " +
                          std::to_string(duration) + ", step " + std::to_string(step));
  if (integrator != "rk4" && integrator != "euler")
    throw py::value_error("simulate(): integrator: expected \"rk4\" or \"euler\", got \"" +
                          integrator + "\"");
  const Integrator method =
      integrator == "rk4" ? Integrator::kRungeKutta4 : Integrator::kSemiImplicitEuler;
  const State<Model> initial{joint_vector<Model>("simulate", "q0", q0),
                             joint_vector<Model>("simulate", "qd0", qd0)};
  const TorqueInput<Model> torque_at(torque);
  long steps = 0;
  try {
    steps = simulation_steps(0.0, duration, step);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(std::string("simulate(): ") + e.what());
  }
  const npy_intp samples = steps + 1, n = Model::kDof;
  Trajectory out{new_array(vector("", samples)), new_array(matrix("", samples, n)),
                 new_array(matrix("", samples, n)), new_array(matrix("", samples, n)),
                 new_array(vector("", samples))};
  double *t_out = array_data(out.t), *q_out = array_data(out.q), *qd_out = array_data(out.qd),
         *tau_out = array_data(out.tau), *energy_out = array_data(out.energy);
  simulate_samples(
      model, initial, 0.0, duration, step, torque_at,
      [&](long k, double t, const State<Model>& s, const JointVector<Model>& tau) {
        t_out[k] = t;
        energy_out[k] = total_energy(model, s.q, s.qd);
        Eigen::Map<JointVector<Model>>(q_out + k * n) = s.q;
        Eigen::Map<JointVector<Model>>(qd_out + k * n) = s.qd;
        Eigen::Map<JointVector<Model>>(tau_out + k * n) = tau;
      },
      method);
  return out;
}

template <class Model>
void add_simulation(py::module_& m) {
  py::class_<Trajectory>(m, "Trajectory", py::module_local(),
                         "A simulated trajectory (simulate()): K + 1 samples.")
      .def_readonly("t", &Trajectory::t, "(K + 1,) sample times, s")
      .def_readonly("q", &Trajectory::q, "(K + 1, n) joint positions")
      .def_readonly("qd", &Trajectory::qd, "(K + 1, n) joint velocities")
      .def_readonly("tau", &Trajectory::tau,
                    "(K + 1, n) torques: row k is applied over step k (the last: at the end)")
      .def_readonly("energy", &Trajectory::energy, "(K + 1,) kinetic + potential energy, J");
  m.def("simulate", &simulate_trajectory<Model>, py::arg("q0"), py::arg("qd0"), py::arg("duration"),
        py::arg("step"), py::arg("torque") = py::none(), py::arg("integrator") = "rk4",
        "simulate(q0, qd0, duration, step, torque=None, integrator='rk4') -> Trajectory\n\n"
        "Integrates the forward dynamics qdd = B^-1 (tau - C qd - F_v qd - f_s(qd) - g)\n"
        "(Siciliano et al., Sec. 7.6) from (q0, qd0) at t = 0 to t = duration in K =\n"
        "ceil(duration / step) uniform steps. torque: None (zero), a constant (n,) array, or\n"
        "a callable torque(t, q, qd) -> (n,), called once per sample and, for 'rk4', at the\n"
        "three inner stages. integrator: 'rk4' (classical Runge-Kutta) or 'euler'\n"
        "(semi-implicit Euler). The loop runs in C++ (a callable torque is called from it).");
}

}  // namespace dyngen::python
