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
//
// The call is compiled once per module, not once per function: a function is data (its shapes
// and a pointer to the kernel that calls the generated code), and pybind11 sees one callable type
// per number of inputs. A module of 60 bindings compiles in a fraction of the time one template
// instance per binding took; the kernel's indirect call costs a few ns against the 100 ns and more
// of the generated function.
#pragma once

#include <pybind11/pybind11.h>

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dyngen/python/arrays.hpp"

namespace dyngen::python {

/// Calls the generated function on one state: pointers to its inputs and to its outputs, in the
/// order of the C++ signature.
using Kernel = void (*)(const double* const* in, double* const* out);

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

/// What a call needs of a bound function, whatever its arity.
struct BoundFunction {
  const char* name;
  std::vector<ArrayShape> inputs, outputs;
  Kernel kernel;
};

/// The most inputs or outputs of one function (the generated ones have at most 6 of a kind).
inline constexpr std::size_t kMaxArguments = 8;

/// Releasing and retaking the GIL costs about as much as a few states of the smallest function.
inline constexpr npy_intp kReleaseGilFrom = 64;

/// The number of states of the call: -1 when every input is one state, else the N all stacked
/// inputs share (a ValueError naming two that disagree).
inline npy_intp common_states(const BoundFunction& f, const InputArray* inputs) {
  npy_intp states = -1;
  std::size_t first = 0;
  for (std::size_t i = 0; i < f.inputs.size(); ++i) {
    if (inputs[i].states() < 0) continue;
    if (states < 0) {
      states = inputs[i].states();
      first = i;
    } else if (inputs[i].states() != states) {
      throw py::value_error(std::string(f.name) + "(): the stacked inputs disagree on N: " +
                            f.inputs[first].name + " has " + std::to_string(states) + " states, " +
                            f.inputs[i].name + " has " + std::to_string(inputs[i].states()));
    }
  }
  return states;
}

/// Evaluates `f` for every state of `args` (one handle per input) and returns its output (one
/// array, or a tuple of them in the signature's order; a scalar output of one state as a NumPy
/// float).
inline py::object evaluate(const BoundFunction& f, const py::handle* args) {
  const std::size_t n_in = f.inputs.size(), n_out = f.outputs.size();
  std::array<InputArray, kMaxArguments> inputs;  // on the stack: no allocation per call
  for (std::size_t i = 0; i < n_in; ++i) inputs[i].read(f.name, f.inputs[i], args[i], true);
  const npy_intp states = common_states(f, inputs.data());

  std::array<py::object, kMaxArguments> outputs;
  std::array<double*, kMaxArguments> out{};
  for (std::size_t o = 0; o < n_out; ++o) {
    outputs[o] = new_array(f.outputs[o], states);
    out[o] = array_data(outputs[o]);
  }
  std::array<const double*, kMaxArguments> in{};
  std::array<npy_intp, kMaxArguments> in_step{}, out_step{};
  for (std::size_t i = 0; i < n_in; ++i) {
    in[i] = inputs[i].data();
    in_step[i] = inputs[i].states() < 0 ? 0 : f.inputs[i].size();
  }
  for (std::size_t o = 0; o < n_out; ++o) out_step[o] = f.outputs[o].size();
  if (states < 0) {
    f.kernel(in.data(), out.data());
  } else {
    std::optional<py::gil_scoped_release> released;
    if (states >= kReleaseGilFrom) released.emplace();
    for (npy_intp k = 0; k < states; ++k) {
      f.kernel(in.data(), out.data());
      for (std::size_t i = 0; i < n_in; ++i) in[i] += in_step[i];
      for (std::size_t o = 0; o < n_out; ++o) out[o] += out_step[o];
    }
  }
  for (std::size_t o = 0; o < n_out; ++o)  // a 0-d array (one state's scalar) becomes a float
    outputs[o] = py::reinterpret_steal<py::object>(
        PyArray_Return(reinterpret_cast<PyArrayObject*>(outputs[o].release().ptr())));
  if (n_out == 1) return std::move(outputs[0]);
  py::tuple result(n_out);
  for (std::size_t o = 0; o < n_out; ++o) result[o] = std::move(outputs[o]);
  return std::move(result);
}

/// An argument as given (any object: InputArray::read checks it), and a result, under the
/// names pybind11 prints in its message for a call with the wrong arguments ("q: array_like").
struct ArrayLike {
  py::handle value;
};
struct Arrays {
  py::object value;
};

namespace detail {

template <std::size_t>
struct AnyObject {
  using type = ArrayLike;
};

/// The callable pybind11 binds: one type per number of inputs, holding the function it calls.
template <class Indices>
struct Binding;
template <std::size_t... I>
struct Binding<std::index_sequence<I...>> {
  std::shared_ptr<const BoundFunction> f;
  Arrays operator()(typename AnyObject<I>::type... args) const {
    const py::handle handles[] = {args.value..., py::handle()};  // (no zero-length array)
    return {evaluate(*f, handles)};
  }
};

/// The module's dict `function_shapes` gets the overload's arguments.
inline void record_shapes(py::module_& module, const BoundFunction& f) {
  if (!py::hasattr(module, "function_shapes")) module.attr("function_shapes") = py::dict();
  py::dict all = module.attr("function_shapes");
  if (!all.contains(f.name)) all[f.name] = py::list();
  const auto described = [](const std::vector<ArrayShape>& shapes) {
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

template <std::size_t Inputs, std::size_t... I>
void define(py::module_& module, const char* doc, std::shared_ptr<const BoundFunction> f,
            std::index_sequence<I...> indices) {
  module.def(f->name, Binding<decltype(indices)>{f}, py::arg(f->inputs[I].name)..., doc);
}

}  // namespace detail

/// Adds `f` to `module` as a Python function of its inputs, named as in C++ (a second define()
/// with the same name adds an overload: the one taking `params` first), with the docstring
/// f.doc; `kernel` calls the generated function. It also records the overload's arguments in the
/// module's dict `function_shapes`: {"inverse_dynamics": [(inputs, outputs), ...]}, each a tuple
/// of (name, shape) pairs in the C++ signature's order.
template <std::size_t Inputs, std::size_t Outputs>
void define(py::module_& module, const FunctionShape<Inputs, Outputs>& f, Kernel kernel) {
  static_assert(Inputs <= kMaxArguments && Outputs <= kMaxArguments,
                "evaluate() handles up to kMaxArguments arguments of a kind");
  const auto bound = std::make_shared<const BoundFunction>(BoundFunction{
      f.name, {f.inputs.begin(), f.inputs.end()}, {f.outputs.begin(), f.outputs.end()}, kernel});
  detail::record_shapes(module, *bound);
  detail::define<Inputs>(module, f.doc, bound, std::make_index_sequence<Inputs>{});
}

}  // namespace dyngen::python

namespace pybind11::detail {

/// Any object loads as an ArrayLike (the binding reads it); an Arrays is returned as it is.
template <>
struct type_caster<dyngen::python::ArrayLike> {
  PYBIND11_TYPE_CASTER(dyngen::python::ArrayLike, const_name("array_like"));
  bool load(handle source, bool) {
    value.value = source;
    return true;
  }
  static handle cast(const dyngen::python::ArrayLike& a, return_value_policy, handle) {
    return a.value.inc_ref();
  }
};

template <>
struct type_caster<dyngen::python::Arrays> {
  PYBIND11_TYPE_CASTER(dyngen::python::Arrays, const_name("ndarray | tuple[ndarray, ...]"));
  bool load(handle, bool) { return false; }  // a result only
  static handle cast(const dyngen::python::Arrays& a, return_value_policy, handle) {
    return a.value.inc_ref();
  }
};

}  // namespace pybind11::detail
