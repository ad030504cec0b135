// SPDX-License-Identifier: BSD-3-Clause
//
// Manipulability in a generated model's Python module: manipulability() over one state or a
// stack, and the velocity, force and dynamic manipulability ellipsoids (the runtime's
// manipulability.hpp).
#pragma once

#include <pybind11/pybind11.h>

#include <stdexcept>
#include <string>

#include "dyngen/manipulability.hpp"
#include "dyngen/python/arrays.hpp"
#include "dyngen/python/eigen_arrays.hpp"

namespace dyngen::python {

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

/// manipulability(), velocity_ellipsoid() and force_ellipsoid(), and with Dynamic (the model has
/// mass_matrix and gravity) dynamic_manipulability_ellipsoid().
template <class Model, bool Dynamic>
void add_manipulability(py::module_& m) {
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
  if constexpr (Dynamic) {  // not compiled for a model without mass_matrix and gravity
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
}

}  // namespace dyngen::python
