// SPDX-License-Identifier: BSD-3-Clause
//
// NumPy arrays in and out of a generated model's Python module (dyngen --python): each argument
// of a generated function has a shape for one state, (7,), (7, 7), (4, 4) or () for a scalar,
// and a call takes either that shape or a stack of N states, (N, 7), ...
//
// An input is used in place when it already is what the generated code reads (float64, aligned,
// C-contiguous, native byte order); anything else that NumPy casts to float64 safely (integers,
// float32, lists, tuples, strided views; integers beyond 2^53 round as NumPy rounds them) is
// copied once into such an array. What NumPy cannot cast safely (complex, strings, objects,
// None), booleans and masked arrays (whose mask the generated code would ignore) are a
// TypeError, a wrong shape a ValueError; both name the function, the argument, the shape
// expected and what was given. Outputs are new float64 arrays.
//
// This header uses NumPy's C API: include it from exactly one translation unit per module (the
// generated <name>_python.cpp) and call import_numpy() first in PYBIND11_MODULE.
#pragma once

#include <pybind11/pybind11.h>

#ifndef NPY_NO_DEPRECATED_API
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#endif
#include <numpy/arrayobject.h>

#include <array>
#include <cstddef>
#include <string>

namespace dyngen::python {

namespace py = pybind11;

/// Loads NumPy's C API into this module (raises ImportError without NumPy).
inline void import_numpy() {
  if (_import_array() < 0) throw py::error_already_set();
}

/// An argument's shape for one state: rank 0 (a scalar) to 3. An extent of kAnyExtent accepts
/// any length (the rows of a stacked regressor).
inline constexpr int kMaxRank = 3;
inline constexpr npy_intp kAnyExtent = -1;

struct ArrayShape {
  const char* name = "";
  int rank = 0;
  npy_intp dims[kMaxRank] = {0, 0, 0};

  /// Elements per state (an extent of kAnyExtent counts as 1: only fixed shapes are batched).
  npy_intp size() const {
    npy_intp n = 1;
    for (int k = 0; k < rank; ++k) n *= dims[k] == kAnyExtent ? 1 : dims[k];
    return n;
  }
};

inline ArrayShape scalar(const char* name) { return {name, 0, {0, 0, 0}}; }
inline ArrayShape vector(const char* name, npy_intp n) { return {name, 1, {n, 0, 0}}; }
inline ArrayShape matrix(const char* name, npy_intp rows, npy_intp cols) {
  return {name, 2, {rows, cols, 0}};
}
inline ArrayShape array3(const char* name, npy_intp a, npy_intp b, npy_intp c) {
  return {name, 3, {a, b, c}};
}

/// "(7,)", "(4, 4)", "()"; with `batched`, "(N, 7)". A kAnyExtent prints as a letter of its
/// own ("(m, p)").
inline std::string shape_text(const ArrayShape& shape, bool batched = false) {
  static const char* const kAnyNames[kMaxRank] = {"m", "p", "k"};
  std::string text = batched ? "(N" : "(";
  for (int k = 0; k < shape.rank; ++k) {
    if (batched || k) text += ", ";
    text += shape.dims[k] == kAnyExtent ? std::string(kAnyNames[k]) : std::to_string(shape.dims[k]);
  }
  return text + (shape.rank == 1 && !batched ? ",)" : ")");
}

/// "(7,) or (N, 7)": what an input of `shape` accepts.
inline std::string accepted_shapes(const ArrayShape& shape, bool batch) {
  return shape_text(shape) + (batch ? " or " + shape_text(shape, true) : std::string());
}

/// The shape of an ndarray as text, "(3, 7)".
inline std::string shape_text(PyArrayObject* array) {
  const int rank = PyArray_NDIM(array);
  std::string text = "(";
  for (int k = 0; k < rank; ++k)
    text += (k ? ", " : "") + std::to_string(static_cast<long long>(PyArray_DIM(array, k)));
  return text + (rank == 1 ? ",)" : ")");
}

/// What a Python value is, for a message: "an array of complex128", "str", "None".
inline std::string describe(py::handle value) {
  if (PyArray_Check(value.ptr())) {
    PyArray_Descr* descr = PyArray_DESCR(reinterpret_cast<PyArrayObject*>(value.ptr()));
    return std::string(py::hasattr(value, "mask") ? "a masked array" : "an array") + " of " +
           py::str(reinterpret_cast<PyObject*>(descr)).cast<std::string>();
  }
  if (value.is_none()) return "None";
  return "a " + py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>();
}

/// Whether `array` can be read in place: float64, aligned, C-contiguous, native byte order.
inline bool is_readable_in_place(PyArrayObject* array) {
  return PyArray_TYPE(array) == NPY_DOUBLE && PyArray_ISCARRAY_RO(array);
}

/// One input, read: float64 data laid out as the generated code reads it, and how many states
/// it stacks (-1: one state, shaped as the ArrayShape says).
class InputArray {
 public:
  /// Reads `value` as `shape` or (with `batch`) a stack (N, ...) of it; `function` names the
  /// call in the messages.
  void read(const char* function, const ArrayShape& shape, py::handle value, bool batch) {
    PyObject* object = value.ptr();
    // Exactly an ndarray: a subclass (a masked array) goes through the checks below.
    if (PyArray_CheckExact(object) &&
        is_readable_in_place(reinterpret_cast<PyArrayObject*>(object))) {
      owner_ = py::reinterpret_borrow<py::object>(value);
    } else {
      // None would convert to NaN and a str to its number: neither passes for an array. A
      // masked array's mask would be dropped by the conversion.
      if (value.is_none() || PyUnicode_Check(object) || PyBytes_Check(object) ||
          (PyArray_Check(object) && py::hasattr(value, "mask")))
        throw_type_error(function, shape, value, batch);
      // As an array of its own type first (lists, tuples, scalars), then cast to float64 only
      // where NumPy calls the cast safe: never from complex, strings or objects.
      py::object given = py::reinterpret_borrow<py::object>(value);
      if (!PyArray_Check(object)) {
        PyObject* as_array = PyArray_FromAny(object, nullptr, 0, 0, 0, nullptr);
        if (!as_array) {
          // What NumPy says of a value it cannot read as an array (a ragged list) becomes our
          // message; anything else (MemoryError, KeyboardInterrupt) goes on as it is.
          if (!PyErr_ExceptionMatches(PyExc_TypeError) && !PyErr_ExceptionMatches(PyExc_ValueError))
            throw py::error_already_set();
          PyErr_Clear();
          throw_type_error(function, shape, value, batch);
        }
        given = py::reinterpret_steal<py::object>(as_array);
      }
      // Booleans cast safely, but a truth value given for a joint value is a mistake.
      const int type = PyArray_TYPE(reinterpret_cast<PyArrayObject*>(given.ptr()));
      if (type == NPY_BOOL || !PyArray_CanCastSafely(type, NPY_DOUBLE))
        throw_type_error(function, shape, value, batch);
      // PyArray_FromAny steals the descriptor.
      PyObject* converted = PyArray_FromAny(given.ptr(), PyArray_DescrFromType(NPY_DOUBLE), 0, 0,
                                            NPY_ARRAY_CARRAY_RO, nullptr);
      if (!converted) throw py::error_already_set();
      owner_ = py::reinterpret_steal<py::object>(converted);
    }
    PyArrayObject* array = reinterpret_cast<PyArrayObject*>(owner_.ptr());
    const int rank = PyArray_NDIM(array);
    const bool batched = batch && rank == shape.rank + 1;
    const int first = batched ? 1 : 0;
    bool matches = rank == shape.rank + first;
    for (int k = 0; matches && k < shape.rank; ++k)
      matches = shape.dims[k] == kAnyExtent || PyArray_DIM(array, first + k) == shape.dims[k];
    if (!matches)
      throw py::value_error(std::string(function) + "(): " + shape.name + ": expected shape " +
                            accepted_shapes(shape, batch) + ", got " + shape_text(array));
    states_ = batched ? PyArray_DIM(array, 0) : -1;
    data_ = static_cast<const double*>(PyArray_DATA(array));
    for (int k = 0; k < rank; ++k) dims_[k] = PyArray_DIM(array, k);
  }

  const double* data() const { return data_; }
  /// The number of states stacked (-1: a single state).
  npy_intp states() const { return states_; }
  /// Its extent k as given (for kAnyExtent extents: the length the caller chose).
  npy_intp dim(int k) const { return dims_[k]; }

 private:
  [[noreturn]] static void throw_type_error(const char* function, const ArrayShape& shape,
                                            py::handle value, bool batch) {
    throw py::type_error(std::string(function) + "(): " + shape.name +
                         ": expected real numbers (float64, or a type NumPy casts to it "
                         "safely) of shape " +
                         accepted_shapes(shape, batch) + ", got " + describe(value));
  }

  py::object owner_;
  const double* data_ = nullptr;
  npy_intp states_ = -1;
  npy_intp dims_[kMaxRank + 1] = {0, 0, 0, 0};
};

/// A new float64 array of `shape`, or of (states, shape...) when states >= 0.
inline py::object new_array(const ArrayShape& shape, npy_intp states = -1) {
  npy_intp dims[kMaxRank + 1];
  int rank = 0;
  if (states >= 0) dims[rank++] = states;
  for (int k = 0; k < shape.rank; ++k) dims[rank++] = shape.dims[k];
  PyObject* array = PyArray_SimpleNew(rank, dims, NPY_DOUBLE);
  if (!array) throw py::error_already_set();
  return py::reinterpret_steal<py::object>(array);
}

inline double* array_data(const py::object& array) {
  return static_cast<double*>(PyArray_DATA(reinterpret_cast<PyArrayObject*>(array.ptr())));
}

}  // namespace dyngen::python
