# Whatever a caller passes, a module's function returns its arrays or raises TypeError or
# ValueError: never a crash, never another exception. Random malformed arguments (shapes, dtypes,
# memory layouts, subclasses, objects that are not arrays) for every function of every module,
# deterministic for the seed.
import numpy as np
import pytest

from conftest import random_inputs

DTYPES = [np.bool_, np.int8, np.uint64, np.float16, np.float32, np.float64, np.complex64,
          object, "U3", "datetime64[s]", "timedelta64[s]", [("a", "f8"), ("b", "i4")]]


def hostile_values(rng, shape):
    """Values standing where an array of `shape` is expected."""
    good = rng.uniform(-1, 1, shape)
    rank = int(rng.integers(0, 5))
    dims = tuple(int(d) for d in rng.integers(0, 9, rank))
    yield np.zeros(dims)
    yield np.zeros(shape, dtype=DTYPES[int(rng.integers(len(DTYPES)))])
    yield good[..., ::-1] if good.ndim else good  # negative strides
    yield np.asfortranarray(np.stack([good, good]))  # a stack in Fortran order
    yield np.ma.masked_array(good)
    yield np.lib.stride_tricks.as_strided(good, shape=good.shape, strides=(0,) * good.ndim)
    frozen = good.copy()
    frozen.flags.writeable = False
    yield frozen
    yield good.tolist()
    yield [good.tolist(), [1.0]]  # ragged
    yield {"q": 1}
    yield {1.0, 2.0}
    yield (x for x in range(3))
    yield b"\x00" * 8 * int(np.prod(shape))
    yield memoryview(np.ascontiguousarray(good))
    yield np.float64(1.0)
    yield 3
    yield None
    yield float("nan")
    yield np.zeros((2**31, 0))  # a huge stack of empty rows
    yield np.broadcast_to(good, (5,) + tuple(shape))  # a stack of 0 strides


@pytest.mark.parametrize("name", ["panda", "planar2_params", "four_bar"])
def test_malformed_arguments_raise_type_or_value_errors(name):
    module = __import__(name)
    rng = np.random.default_rng(99)
    calls = 0
    for function, shapes in sorted(module.function_shapes.items()):
        for inputs, _ in shapes:
            valid = random_inputs(module, inputs, rng)
            for position, (_, shape) in enumerate(inputs):
                for value in hostile_values(rng, shape):
                    arguments = list(valid)
                    arguments[position] = value
                    try:
                        result = getattr(module, function)(*arguments)
                    except (TypeError, ValueError):
                        pass
                    else:  # accepted: then it was convertible, and the result is finite-shaped
                        for r in result if isinstance(result, tuple) else (result,):
                            assert np.asarray(r).dtype == np.float64
                    calls += 1
    assert calls > 100
