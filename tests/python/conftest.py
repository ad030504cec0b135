# Fixtures of the Python tests: the modules built by tests/python/CMakeLists.txt (on PYTHONPATH
# under CTest) and, for each, the shared library of the C++ functions its bindings must equal.
import ctypes
import os
import re
import subprocess

import numpy as np
import pytest

MODULE_DIR = os.environ.get("DYNGEN_PYTHON_MODULES", "")
SOURCE_DIR = os.environ.get("DYNGEN_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))


class CppFunction:
    """One C++ overload of a generated function, called through ctypes by its mangled name."""

    def __init__(self, function, inputs, outputs, returns_scalar):
        self.function = function
        self.inputs = inputs  # number of `double const*` arguments, first in the signature
        self.outputs = outputs  # number of `double*` arguments, after them
        self.returns_scalar = returns_scalar
        function.restype = ctypes.c_double if returns_scalar else None

    GUARD = 16  # elements past each output buffer that the function must leave alone

    def __call__(self, inputs, output_shapes):
        """The outputs of the C++ function for `inputs` (float64 arrays), as new arrays. Each
        output buffer has guard elements after it: a shape smaller than what the function
        writes (a wrong shape recorded by the module) fails here instead of passing unseen."""
        arrays = [np.ascontiguousarray(a, dtype=np.float64) for a in inputs]
        sizes = [int(np.prod(shape)) for shape in output_shapes]
        buffers = [np.full(size + self.GUARD, -7.25) for size in sizes]
        pointer = ctypes.POINTER(ctypes.c_double)
        arguments = [a.ctypes.data_as(pointer) for a in arrays + buffers]
        result = self.function(*arguments)
        for buffer, size in zip(buffers, sizes):
            assert np.all(buffer[size:] == -7.25), "the C++ function wrote past the shape"
        if self.returns_scalar:
            return [np.float64(result)]
        return [b[:size].reshape(shape) for b, size, shape in zip(buffers, sizes, output_shapes)]


def reference_functions(name):
    """{function name: [CppFunction, ...]} of lib<name>_reference.so (JointTrig overloads left out)."""
    path = os.path.join(MODULE_DIR, "lib%s_reference.so" % name)
    library = ctypes.CDLL(path)
    mangled = subprocess.run(["nm", "-D", "--defined-only", path], check=True, capture_output=True,
                             text=True).stdout.split("\n")
    symbols = [line.split()[-1] for line in mangled if line.strip()]
    demangled = subprocess.run(["c++filt"], input="\n".join(symbols), check=True,
                               capture_output=True, text=True).stdout.split("\n")
    pattern = re.compile(r"^(void|double) .*::%s::(\w+)<double>\((.*)\)$" % re.escape(name))
    functions = {}
    for symbol, text in zip(symbols, demangled):
        match = pattern.match(text)
        if not match or "JointTrig" in text:
            continue
        arguments = match.group(3).split(", ")
        inputs = arguments.count("double const*")
        outputs = arguments.count("double*")
        assert arguments == ["double const*"] * inputs + ["double*"] * outputs, text
        functions.setdefault(match.group(2), []).append(
            CppFunction(getattr(library, symbol), inputs, outputs, match.group(1) == "double"))
    return functions


@pytest.fixture(scope="session")
def panda():
    import panda
    return panda


@pytest.fixture(scope="session")
def four_bar():
    import four_bar
    return four_bar


@pytest.fixture(scope="session")
def planar2_params():
    import planar2_params
    return planar2_params


MODULE_NAMES = ["panda", "planar2_params", "four_bar"]


@pytest.fixture(scope="session", params=MODULE_NAMES)
def module(request):
    return __import__(request.param)


@pytest.fixture(scope="session")
def references():
    return {name: reference_functions(name) for name in MODULE_NAMES}


def random_inputs(module, inputs, rng, states=None):
    """Arrays for the (name, shape) inputs: joint values in [-1, 1], the parameter vector near
    the robot file's, D of a factor away from zero."""
    arrays = []
    for name, shape in inputs:
        full = shape if states is None else (states,) + tuple(shape)
        if name == "params":
            value = module.params * (1 + 0.1 * rng.uniform(-1, 1, full))
        elif name == "D":
            value = rng.uniform(0.5, 2.0, full)
        else:
            value = rng.uniform(-1, 1, full)
        arrays.append(value)
    return arrays
