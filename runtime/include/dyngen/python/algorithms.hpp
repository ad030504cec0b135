// SPDX-License-Identifier: BSD-3-Clause
//
// The runtime's algorithms in a generated model's Python module, for what Python users do with a
// model: simulate it (RK4 or semi-implicit Euler over the generated forward dynamics, the whole
// trajectory returned as arrays), identify its base parameters (least squares with the
// estimate's statistics, exciting Fourier trajectories) and measure its manipulability. The
// C++ algorithms are the runtime's own (simulation.hpp, identification.hpp, manipulability.hpp);
// this file converts their arguments and results. Classes are module_local, so two models'
// modules load side by side.
#pragma once

#include <pybind11/functional.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "dyngen/identification.hpp"
#include "dyngen/manipulability.hpp"
#include "dyngen/python/arrays.hpp"
#include "dyngen/simulation.hpp"

namespace dyngen::python {

template <class Model>
JointVector<Model> joint_vector(const char* function, const char* name, py::handle value) {
  InputArray array;
  array.read(function, vector(name, Model::kDof), value, false);
  return Eigen::Map<const JointVector<Model>>(array.data());
}

/// An (n,) array holding v.
template <class Derived>
py::object to_array(const Eigen::MatrixBase<Derived>& v) {
  py::object array = new_array(vector("", static_cast<npy_intp>(v.size())));
  Eigen::Map<Eigen::VectorXd>(array_data(array), v.size()) = v;
  return array;
}

/// An (rows, cols) array holding m (stored row-major, as NumPy's default).
template <class Derived>
py::object to_array_2d(const Eigen::MatrixBase<Derived>& m) {
  py::object array = new_array(matrix("", m.rows(), m.cols()));
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      array_data(array), m.rows(), m.cols()) = m;
  return array;
}

// ---- simulation ----------------------------------------------------------------------------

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
  State<Model> s{joint_vector<Model>("simulate", "q0", q0),
                 joint_vector<Model>("simulate", "qd0", qd0)};
  const TorqueInput<Model> torque_at(torque);
  const long steps = simulation_steps(0.0, duration, step);
  const double h = duration / static_cast<double>(steps);
  const npy_intp samples = steps + 1, n = Model::kDof;
  Trajectory out{new_array(vector("", samples)), new_array(matrix("", samples, n)),
                 new_array(matrix("", samples, n)), new_array(matrix("", samples, n)),
                 new_array(vector("", samples))};
  double *t_out = array_data(out.t), *q_out = array_data(out.q), *qd_out = array_data(out.qd),
         *tau_out = array_data(out.tau), *energy_out = array_data(out.energy);
  for (long k = 0;; ++k) {
    const double t = k == steps ? duration : static_cast<double>(k) * h;
    const JointVector<Model> tau = torque_at(t, s.q, s.qd);
    t_out[k] = t;
    energy_out[k] = total_energy(model, s.q, s.qd);
    Eigen::Map<JointVector<Model>>(q_out + k * n) = s.q;
    Eigen::Map<JointVector<Model>>(qd_out + k * n) = s.qd;
    Eigen::Map<JointVector<Model>>(tau_out + k * n) = tau;
    if (k == steps) break;
    s = method == Integrator::kRungeKutta4 ? detail::rk4_step(model, s, t, h, tau, torque_at)
                                           : detail::semi_implicit_euler_step(model, s, h, tau);
  }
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

// ---- identification ------------------------------------------------------------------------

/// A matrix argument of any size, copied into Eigen.
inline Eigen::MatrixXd any_matrix(const char* function, const char* name, py::handle value) {
  InputArray array;
  array.read(function, matrix(name, kAnyExtent, kAnyExtent), value, false);
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      array.data(), array.dim(0), array.dim(1));
}

inline Eigen::VectorXd any_vector(const char* function, const char* name, py::handle value) {
  InputArray array;
  array.read(function, vector(name, kAnyExtent), value, false);
  return Eigen::Map<const Eigen::VectorXd>(array.data(), array.dim(0));
}

/// The model's joint limits as the range an exciting trajectory must stay in.
template <class Model>
JointRange joint_range() {
  JointRange range;
  for (int i = 0; i < Model::kDof; ++i) {
    range.lower.push_back(Model::position_lower(i));
    range.upper.push_back(Model::position_upper(i));
    range.velocity.push_back(Model::velocity_limit(i));
  }
  return range;
}

/// (q, qd, qdd) of `trajectory` at t: a number gives (n,) arrays, an array of K times (K, n).
inline py::tuple evaluate_trajectory(const FourierTrajectory& trajectory, py::handle t) {
  const npy_intp n = trajectory.dof();
  const bool one = PyFloat_Check(t.ptr()) || PyLong_Check(t.ptr());
  const Eigen::VectorXd times =
      one ? Eigen::VectorXd::Constant(1, t.cast<double>()) : any_vector("evaluate", "t", t);
  const npy_intp samples = one ? -1 : times.size();
  py::object q = new_array(vector("", n), samples), qd = new_array(vector("", n), samples),
             qdd = new_array(vector("", n), samples);
  for (Eigen::Index k = 0; k < times.size(); ++k)
    trajectory.evaluate(times[k], array_data(q) + k * n, array_data(qd) + k * n,
                        array_data(qdd) + k * n);
  return py::make_tuple(q, qd, qdd);
}

/// identify(), condition_number(), FourierTrajectory and optimize_excitation() over
/// `regressor` (the model's base regressor, `columns` wide) inside `range`.
inline void add_identification(py::module_& m, const RegressorFunction& regressor, int columns,
                               const JointRange& model_range) {
  py::class_<IdentificationResult>(m, "IdentificationResult", py::module_local(),
                                   "The least-squares estimate of identify() and its statistics.")
      .def_property_readonly(
          "parameters", [](const IdentificationResult& r) { return to_array(r.parameters); },
          "(p,) the estimate pi_hat = argmin |W pi - tau|")
      .def_property_readonly(
          "standard_deviation",
          [](const IdentificationResult& r) { return to_array(r.standard_deviation); },
          "(p,) per parameter, from sigma^2 (W^T W)^-1")
      .def_readonly("condition_number", &IdentificationResult::condition_number, "cond(W)")
      .def_readonly("residual_norm", &IdentificationResult::residual_norm, "|W pi_hat - tau|")
      .def_readonly("sigma", &IdentificationResult::sigma,
                    "residual standard deviation |r| / sqrt(m - p)");
  m.def(
      "identify",
      [](py::handle w, py::handle tau) {
        const Eigen::MatrixXd W = any_matrix("identify", "W", w);
        const Eigen::VectorXd t = any_vector("identify", "tau", tau);
        if (t.size() != W.rows())
          throw py::value_error("identify(): tau has " + std::to_string(t.size()) +
                                " entries, W has " + std::to_string(W.rows()) +
                                " rows (stack the samples' torques as W stacks their rows: "
                                "tau.reshape(-1))");
        try {
          return identify(W, t);
        } catch (const std::invalid_argument& e) {
          throw py::value_error(std::string("identify(): ") + e.what());
        }
      },
      py::arg("W"), py::arg("tau"),
      "identify(W, tau) -> IdentificationResult\n\n"
      "The least-squares estimate of pi in W pi = tau (Siciliano et al., Sec. 7.4) by a\n"
      "rank-revealing QR of W (m, p), never the normal equations; tau: (m,). With the base\n"
      "regressor of N samples, W = base_regressor(q, qd, qdd).reshape(-1, num_base_params)\n"
      "and tau = measured.reshape(-1). A ValueError for fewer rows than columns or a rank-\n"
      "deficient W.");
  m.def(
      "condition_number", [](py::handle w) { return condition_number(any_matrix("cond", "W", w)); },
      py::arg("W"), "condition_number(W) -> float: sigma_max / sigma_min (inf if rank deficient)");

  py::class_<FourierTrajectory>(
      m, "FourierTrajectory", py::module_local(),
      "q_i(t) = q0_i + sum_l (a_il / (l wf)) sin(l wf t) - (b_il / (l wf)) cos(l wf t)\n"
      "(Swevers et al., IEEE T-RA 13(5), 1997), period 2 pi / wf.")
      .def(py::init([](double base_frequency, py::handle offset, py::handle a, py::handle b) {
             FourierTrajectory trajectory;
             trajectory.base_frequency = base_frequency;
             trajectory.offset = any_vector("FourierTrajectory", "offset", offset);
             trajectory.a = any_matrix("FourierTrajectory", "a", a);
             trajectory.b = any_matrix("FourierTrajectory", "b", b);
             const Eigen::Index n = trajectory.offset.size();
             if (trajectory.a.rows() != n || trajectory.b.rows() != n ||
                 trajectory.a.cols() != trajectory.b.cols())
               throw py::value_error(
                   "FourierTrajectory(): a and b must both be (n, harmonics) with n = " +
                   std::to_string(n) + " (the length of offset)");
             return trajectory;
           }),
           py::arg("base_frequency"), py::arg("offset"), py::arg("a"), py::arg("b"))
      .def_readonly("base_frequency", &FourierTrajectory::base_frequency, "wf, rad/s")
      .def_property_readonly(
          "offset", [](const FourierTrajectory& f) { return to_array(f.offset); }, "(n,) q0")
      .def_property_readonly(
          "a", [](const FourierTrajectory& f) { return to_array_2d(f.a); }, "(n, harmonics)")
      .def_property_readonly(
          "b", [](const FourierTrajectory& f) { return to_array_2d(f.b); }, "(n, harmonics)")
      .def_property_readonly(
          "period", [](const FourierTrajectory& f) { return 2 * M_PI / f.base_frequency; }, "s")
      .def("evaluate", &evaluate_trajectory, py::arg("t"),
           "evaluate(t) -> (q, qd, qdd): (n,) each at a time t, (K, n) at K times");

  m.def(
      "optimize_excitation",
      [regressor, columns, model_range](int harmonics, double base_frequency, int samples,
                                        int iterations, unsigned seed, double margin) {
        ExcitationOptions options;
        options.harmonics = harmonics;
        options.base_frequency = base_frequency;
        options.samples = samples;
        options.iterations = iterations;
        options.seed = seed;
        JointRange range = model_range;
        range.margin = margin;
        try {
          return optimize_excitation(regressor, columns, range, options);
        } catch (const std::invalid_argument& e) {
          throw py::value_error(std::string("optimize_excitation(): ") + e.what());
        }
      },
      py::arg("harmonics") = 5, py::arg("base_frequency") = 0.5, py::arg("samples") = 200,
      py::arg("iterations") = 200, py::arg("seed") = 1, py::arg("margin") = 0.05,
      "optimize_excitation(harmonics=5, base_frequency=0.5, samples=200, iterations=200,\n"
      "                    seed=1, margin=0.05) -> FourierTrajectory\n\n"
      "An exciting trajectory for identification: a Fourier series per joint inside the\n"
      "model's position limits (less margin, rad or m) and velocity limits, whose base\n"
      "regressor stacked over `samples` instants of a period has a low condition number\n"
      "(random search, deterministic for a seed).");
}

// ---- manipulability ------------------------------------------------------------------------

/// An ellipsoid of manipulability.hpp: centre (m,), axes (m, m) (column i: principal axis i),
/// semi_axes (m,), and for the dynamic one its shape matrix Q (m, m).
struct PyEllipsoid {
  py::object centre, axes, semi_axes, shape;
};

template <int M>
PyEllipsoid to_python(const Ellipsoid<M>& e) {
  return {to_array(e.centre), to_array_2d(e.axes), to_array(e.semi_axes), py::none()};
}

/// Calls `body(rows)` with the TaskRows the name stands for.
template <class Body>
auto with_task(const char* function, const std::string& task, Body body) {
  if (task == "full") return body(kFullTask);
  if (task == "position") return body(kPositionTask);
  if (task == "orientation") return body(kOrientationTask);
  if (task == "planar") return body(kPlanarPositionTask);
  throw py::value_error(std::string(function) + "(): task: expected \"full\", \"position\", " +
                        "\"orientation\" or \"planar\", got \"" + task + "\"");
}

constexpr const char* kTaskDoc =
    "task: the rows of the geometric Jacobian, 'full' (6), 'position' (3: the tool origin's\n"
    "velocity), 'orientation' (3) or 'planar' (2: x and y, for planar arms).";

template <class Model>
void add_manipulability(py::module_& m, bool dynamic) {
  py::class_<PyEllipsoid>(m, "Ellipsoid", py::module_local(),
                          "centre + sum_i s_i semi_axes[i] axes[:, i] with sum_i s_i^2 = 1")
      .def_readonly("centre", &PyEllipsoid::centre, "(m,)")
      .def_readonly("axes", &PyEllipsoid::axes, "(m, m), column i: unit principal axis i")
      .def_readonly("semi_axes", &PyEllipsoid::semi_axes, "(m,)")
      .def_readonly("shape", &PyEllipsoid::shape,
                    "(m, m) Q of (x - centre)^T Q (x - centre) = 1 (dynamic ellipsoid; else None)");
  m.def(
      "manipulability",
      [](py::handle q, const std::string& task) {
        InputArray array;
        array.read("manipulability", vector("q", Model::kDof), q, true);
        const npy_intp states = array.states();
        py::object out = new_array(scalar(""), states);
        double* w = array_data(out);
        with_task("manipulability", task, [&](const auto& rows) {
          const Model model;
          for (npy_intp k = 0; k < (states < 0 ? 1 : states); ++k)
            w[k] = manipulability(
                model, Eigen::Map<const JointVector<Model>>(array.data() + k * Model::kDof), rows);
          return 0;
        });
        return py::reinterpret_steal<py::object>(
            PyArray_Return(reinterpret_cast<PyArrayObject*>(out.release().ptr())));
      },
      py::arg("q"), py::arg("task") = "full",
      (std::string("manipulability(q, task='full') -> float, or (N,) for q of shape (N, n)\n\n"
                   "w = sqrt(det(J J^T)) (Siciliano et al., Sec. 3.9) of the task's rows of J.\n") +
       kTaskDoc)
          .c_str());
  const auto ellipsoid = [&m](const char* name, const char* doc, auto compute) {
    m.def(
        name,
        [name, compute](py::handle q, const std::string& task) {
          const JointVector<Model> joints = joint_vector<Model>(name, "q", q);
          return with_task(name, task, [&](const auto& rows) { return compute(joints, rows); });
        },
        py::arg("q"), py::arg("task") = "position", (std::string(doc) + kTaskDoc).c_str());
  };
  ellipsoid("velocity_ellipsoid",
            "velocity_ellipsoid(q, task='position') -> Ellipsoid\n\nThe task velocities of unit "
            "joint-velocity norm (Sec. 3.9): semi-axes the singular values of J.\n",
            [](const JointVector<Model>& q, const auto& rows) {
              return to_python(velocity_ellipsoid(Model(), q, rows));
            });
  ellipsoid("force_ellipsoid",
            "force_ellipsoid(q, task='position') -> Ellipsoid\n\nThe task forces of unit "
            "joint-torque norm (Sec. 3.9): semi-axes the reciprocals of J's singular values.\n",
            [](const JointVector<Model>& q, const auto& rows) {
              return to_python(force_ellipsoid(Model(), q, rows));
            });
  if (!dynamic) return;
  ellipsoid(
      "dynamic_manipulability_ellipsoid",
      "dynamic_manipulability_ellipsoid(q, task='position') -> Ellipsoid\n\nThe task "
      "accelerations reachable at qd = 0 with unit-norm torques (Sec. 7.9); gravity "
      "moves its centre.\n",
      [](const JointVector<Model>& q, const auto& rows) {
        try {
          const auto e = dynamic_manipulability_ellipsoid(Model(), q, rows);
          PyEllipsoid out = to_python(e);
          out.shape = to_array_2d(e.shape);
          return out;
        } catch (const std::exception& e) {
          throw py::value_error(std::string("dynamic_manipulability_ellipsoid(): ") + e.what());
        }
      });
}

}  // namespace dyngen::python
