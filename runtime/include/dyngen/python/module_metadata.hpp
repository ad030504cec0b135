// SPDX-License-Identifier: BSD-3-Clause
//
// A generated model's constants as module attributes (the generated <name>_python.cpp sets
// them): names and integers as tuples, limits and parameters as read-only arrays.
#pragma once

#include <pybind11/pybind11.h>

#include <algorithm>
#include <cstddef>

#include "dyngen/python/arrays.hpp"

namespace dyngen::python {

/// A read-only float64 array holding a copy of `values` (a model's limits and parameters:
/// module constants that must not be changed through a view).
inline py::object constant_array(const double* values, npy_intp n) {
  py::object array = new_array(vector("", n));
  std::copy(values, values + n, array_data(array));
  PyArray_CLEARFLAGS(reinterpret_cast<PyArrayObject*>(array.ptr()), NPY_ARRAY_WRITEABLE);
  // A view of it: an array that owns its data may be made writeable again, a view of a
  // read-only array may not.
  return array.attr("view")();
}

/// A tuple of the `n` strings (a model's joint, parameter and frame names).
inline py::tuple names(const char* const* values, std::size_t n) {
  py::tuple tuple(n);
  for (std::size_t k = 0; k < n; ++k) tuple[k] = py::str(values[k]);
  return tuple;
}

/// A tuple of the `n` integers (parents, actuated joints).
inline py::tuple integers(const int* values, std::size_t n) {
  py::tuple tuple(n);
  for (std::size_t k = 0; k < n; ++k) tuple[k] = py::int_(values[k]);
  return tuple;
}

}  // namespace dyngen::python
