// SPDX-License-Identifier: BSD-3-Clause
//
// Eigen vectors and matrices to and from NumPy arrays, for the algorithms the Python modules
// bind (simulation.hpp, identification.hpp, manipulability.hpp in this folder). Arguments go
// through arrays.hpp's reading and its messages.
#pragma once

#include <pybind11/pybind11.h>

#include <Eigen/Core>

#include "dyngen/model.hpp"
#include "dyngen/python/arrays.hpp"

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

}  // namespace dyngen::python
