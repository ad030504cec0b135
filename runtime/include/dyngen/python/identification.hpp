// SPDX-License-Identifier: BSD-3-Clause
//
// Identification in a generated model's Python module: identify() (least squares with the
// estimate's statistics), condition_number(), FourierTrajectory and optimize_excitation() over
// the model's base regressor (the runtime's identification.hpp). Classes are module_local, so
// two models' modules load side by side.
#pragma once

#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <cmath>
#include <stdexcept>
#include <string>

#include "dyngen/identification.hpp"
#include "dyngen/python/arrays.hpp"
#include "dyngen/python/eigen_arrays.hpp"

namespace dyngen::python {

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
  // One time (a number, a 0-d array) or a stack of them, read as every array argument is.
  InputArray times;
  times.read("evaluate", scalar("t"), t, true);
  const npy_intp samples = times.states();
  py::object q = new_array(vector("", n), samples), qd = new_array(vector("", n), samples),
             qdd = new_array(vector("", n), samples);
  for (npy_intp k = 0; k < (samples < 0 ? 1 : samples); ++k)
    trajectory.evaluate(times.data()[k], array_data(q) + k * n, array_data(qd) + k * n,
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
        if (W.cols() == 0)
          throw py::value_error("identify(): W has no columns (no parameters to estimate)");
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
      "condition_number",
      [](py::handle w) { return condition_number(any_matrix("condition_number", "W", w)); },
      py::arg("W"), "condition_number(W) -> float: sigma_max / sigma_min (inf if rank deficient)");

  py::class_<FourierTrajectory>(
      m, "FourierTrajectory", py::module_local(),
      "q_i(t) = q0_i + sum_l (a_il / (l wf)) sin(l wf t) - (b_il / (l wf)) cos(l wf t)\n"
      "(Swevers et al., IEEE T-RA 13(5), 1997), period 2 pi / wf.")
      .def(py::init([](double base_frequency, py::handle offset, py::handle a, py::handle b) {
             if (!(std::isfinite(base_frequency) && base_frequency > 0))
               throw py::value_error(
                   "FourierTrajectory(): base_frequency: expected a finite number > 0 (rad/s), "
                   "got " +
                   std::to_string(base_frequency));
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

}  // namespace dyngen::python
