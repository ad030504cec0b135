// SPDX-License-Identifier: BSD-3-Clause
//
// A generated function as a Python function over one state or a stack of states: define()
// registers it with its argument names and docstring; a call reads the inputs (arrays.hpp),
// allocates the outputs and runs the generated code in a C++ loop over the states.
//
// Stacks broadcast along one leading axis: every input is either one state, shared by all, or a
// stack of N states, and the outputs are stacks of N when any input is (a parameter vector of
// shape (p,) with q of shape (N, n) evaluates N states with the same parameters). The loop runs
// without the GIL from kReleaseGilFrom states on.
#pragma once

#include <pybind11/pybind11.h>

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>

#include "dyngen/python/arrays.hpp"

namespace dyngen::python {

/// A generated function's name, docstring and argument shapes for one state.
template <std::size_t Inputs, std::size_t Outputs>
struct FunctionShape {
  const char* name;
  const char* doc;
  std::array<ArrayShape, Inputs> inputs;
  std::array<ArrayShape, Outputs> outputs;
};

template <class... Shapes>
std::array<ArrayShape, sizeof...(Shapes)> shapes(Shapes... s) {
  return {{s...}};
}

/// Releasing and retaking the GIL costs about as much as a few states of the smallest function.
inline constexpr npy_intp kReleaseGilFrom = 64;

/// The number of states of the call: -1 when every input is one state, else the N all stacked
/// inputs share (a ValueError naming two that disagree).
template <std::size_t Inputs>
npy_intp common_states(const char* function, const std::array<ArrayShape, Inputs>& shapes,
                       const std::array<InputArray, Inputs>& inputs) {
  npy_intp states = -1;
  std::size_t first = 0;
  for (std::size_t i = 0; i < Inputs; ++i) {
    if (inputs[i].states() < 0) continue;
    if (states < 0) {
      states = inputs[i].states();
      first = i;
    } else if (inputs[i].states() != states) {
      throw py::value_error(std::string(function) + "(): the stacked inputs disagree on N: " +
                            shapes[first].name + " has " + std::to_string(states) + " states, " +
                            shapes[i].name + " has " + std::to_string(inputs[i].states()));
    }
  }
  return states;
}

/// Evaluates `kernel(in, out)` (pointers to one state's inputs and outputs) for every state of
/// `args` and returns the output (one array, or a tuple of them in the signature's order; a
/// scalar output of one state as a float).
template <std::size_t Inputs, std::size_t Outputs, class Kernel>
py::object evaluate(const FunctionShape<Inputs, Outputs>& f,
                    const std::array<py::handle, Inputs>& args, const Kernel& kernel) {
  std::array<InputArray, Inputs> inputs;
  for (std::size_t i = 0; i < Inputs; ++i) inputs[i].read(f.name, f.inputs[i], args[i], true);
  const npy_intp states = common_states(f.name, f.inputs, inputs);

  std::array<py::object, Outputs> outputs;
  std::array<double*, Outputs> out;
  for (std::size_t o = 0; o < Outputs; ++o) {
    outputs[o] = new_array(f.outputs[o], states);
    out[o] = array_data(outputs[o]);
  }
  std::array<const double*, Inputs> in;
  std::array<npy_intp, Inputs> in_step;
  for (std::size_t i = 0; i < Inputs; ++i) {
    in[i] = inputs[i].data();
    in_step[i] = inputs[i].states() < 0 ? 0 : f.inputs[i].size();
  }
  if (states < 0) {
    kernel(in.data(), out.data());
  } else {
    std::optional<py::gil_scoped_release> released;
    if (states >= kReleaseGilFrom) released.emplace();
    for (npy_intp k = 0; k < states; ++k) {
      kernel(in.data(), out.data());
      for (std::size_t i = 0; i < Inputs; ++i) in[i] += in_step[i];
      for (std::size_t o = 0; o < Outputs; ++o) out[o] += f.outputs[o].size();
    }
  }
  for (py::object& o : outputs)  // a 0-d array (one state's scalar) becomes a NumPy float
    o = py::reinterpret_steal<py::object>(
        PyArray_Return(reinterpret_cast<PyArrayObject*>(o.release().ptr())));
  if constexpr (Outputs == 1) {
    return std::move(outputs[0]);
  } else {
    py::tuple result(Outputs);
    for (std::size_t o = 0; o < Outputs; ++o) result[o] = std::move(outputs[o]);
    return std::move(result);
  }
}

namespace detail {

template <std::size_t>
struct AnyObject {
  using type = py::handle;
};

template <std::size_t Inputs, std::size_t Outputs, class Kernel, std::size_t... I>
void define(py::module_& module, const FunctionShape<Inputs, Outputs>& f, Kernel kernel,
            std::index_sequence<I...>) {
  module.def(
      f.name,
      [f, kernel](typename AnyObject<I>::type... args) {
        return evaluate(f, std::array<py::handle, Inputs>{{args...}}, kernel);
      },
      py::arg(f.inputs[I].name)..., f.doc);
}

}  // namespace detail

/// Adds `f` to `module` as a Python function of its inputs, named as in C++ (a second define()
/// with the same name adds an overload: the one taking `params` first). The docstring is
/// f.doc; `kernel(const double* const* in, double* const* out)` calls the generated function.
/// It also records the overload's arguments in the module's dict `function_shapes`:
/// {"inverse_dynamics": [(inputs, outputs), ...]}, each a tuple of (name, shape) pairs in the
/// C++ signature's order.
template <std::size_t Inputs, std::size_t Outputs, class Kernel>
void define(py::module_& module, const FunctionShape<Inputs, Outputs>& f, Kernel kernel) {
  detail::define(module, f, std::move(kernel), std::make_index_sequence<Inputs>{});
  if (!py::hasattr(module, "function_shapes")) module.attr("function_shapes") = py::dict();
  py::dict all = module.attr("function_shapes");
  if (!all.contains(f.name)) all[f.name] = py::list();
  const auto described = [](const auto& shapes) {
    py::list list;
    for (const ArrayShape& shape : shapes) {
      py::tuple dims(static_cast<std::size_t>(shape.rank));
      for (int k = 0; k < shape.rank; ++k) dims[static_cast<std::size_t>(k)] = shape.dims[k];
      list.append(py::make_tuple(shape.name, dims));
    }
    return py::tuple(list);
  };
  py::list(all[f.name]).append(py::make_tuple(described(f.inputs), described(f.outputs)));
}

}  // namespace dyngen::python
