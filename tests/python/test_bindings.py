# Every binding of the generated modules against the C++ function it wraps, bitwise; stacks of
# states against single calls; what a wrong argument gets.
import numpy as np
import pytest

from conftest import random_inputs


def bits(a):
    """The bit patterns of a float64 array (or NumPy float): equal iff the values are identical."""
    return np.asarray(a, dtype=np.float64).view(np.uint64)


def overloads(module):
    for name, shapes in sorted(module.function_shapes.items()):
        for inputs, outputs in shapes:
            yield name, inputs, outputs


def as_list(result):
    return list(result) if isinstance(result, tuple) else [result]


def test_every_cpp_function_is_bound(module, references):
    cpp = references[module.__name__]
    bound = {name: sorted(len(inputs) for inputs, _ in shapes)
             for name, shapes in module.function_shapes.items()}
    expected = {name: sorted(f.inputs for f in functions) for name, functions in cpp.items()}
    # default_parameters(params) fills an array with kParams: the module's `params` is that.
    expected.pop("default_parameters", None)
    assert bound == expected


def expected_shapes(m, function):
    """The shape of each argument of `function`, from the module's constants alone (an
    independent statement of what function_shapes must say)."""
    n = m.dof
    frames = len(getattr(m, "frame_names", ()))
    rows = sum(getattr(m, "loop_row_counts", ()))
    shapes = {"q": (n,), "qd": (n,), "qdd": (n,), "tau": (n,), "g": (n,), "tau_f": (n,),
              "c": (n,), "h": (n,), "D": (n,), "b": (n,), "x": (n,), "B": (n, n), "C": (n, n),
              "Binv": (n, n), "L": (n, n), "dtau_dq": (n, n), "dtau_dqd": (n, n),
              "dqdd_dq": (n, n), "dqdd_dqd": (n, n), "dqdd_dtau": (n, n), "J": (6, n),
              "Jdot": (6, n), "pose": (4, 4), "out": (6,), "Gamma": (n, n, n), "energy": (),
              "Y": (n, m.num_standard_params), "params": (m.num_params,)}
    if hasattr(m, "num_base_params"):
        shapes.update(Yb=(n, m.num_base_params), base=(m.num_base_params,))
    if function == "forward_dynamics":
        shapes["qdd"] = (n,)
    if function.startswith("frame_") or function == "inverse_dynamics_with_wrenches":
        shapes.update(poses=(frames, 4, 4), J=(frames, 6, n), out=(frames, 6),
                      wrenches=(frames, 6))
    if function.startswith("loop_"):
        shapes.update(phi=(rows,), Jc=(rows, n), out=(rows,))
    return shapes


def test_shapes_follow_the_header_constants(module):
    for name, inputs, outputs in overloads(module):
        shapes = expected_shapes(module, name)
        for argument, shape in inputs + outputs:
            assert tuple(shape) == shapes[argument], (name, argument)


def test_bindings_equal_the_cpp_functions_bitwise(module, references):
    rng = np.random.default_rng(20261222)
    checked = 0
    for name, inputs, outputs in overloads(module):
        [cpp] = [f for f in references[module.__name__][name] if f.inputs == len(inputs)]
        for _ in range(3):
            arguments = random_inputs(module, inputs, rng)
            expected = cpp(arguments, [shape for _, shape in outputs])
            got = as_list(getattr(module, name)(*arguments))
            assert len(got) == len(expected), name
            for g, e, (output, shape) in zip(got, expected, outputs):
                assert np.shape(g) == tuple(shape), (name, output)
                assert np.array_equal(bits(g), bits(e)), (name, output)
            checked += 1
    assert checked == 3 * sum(len(shapes) for shapes in module.function_shapes.values()) >= 21


def test_stacked_states_equal_single_calls(module):
    rng = np.random.default_rng(7)
    states = 70  # past kReleaseGilFrom = 64: the loop without the GIL
    for name, inputs, outputs in overloads(module):
        stacked = random_inputs(module, inputs, rng, states)
        got = as_list(getattr(module, name)(*stacked))
        for k in range(states):
            single = as_list(getattr(module, name)(*[a[k] for a in stacked]))
            for g, s in zip(got, single):
                assert np.array_equal(bits(g[k]), bits(s)), name
        # One stacked input, the others shared by every state.
        shared = [stacked[0]] + [a[0] for a in stacked[1:]]
        got = as_list(getattr(module, name)(*shared))
        for k in range(states):
            single = as_list(getattr(module, name)(stacked[0][k], *[a[0] for a in stacked[1:]]))
            for g, s in zip(got, single):
                assert np.shape(g)[0] == states
                assert np.array_equal(bits(g[k]), bits(s)), name


def test_empty_stack_gives_empty_outputs(panda):
    tau = panda.inverse_dynamics(np.zeros((0, 7)), np.zeros(7), np.zeros(7))
    assert tau.shape == (0, 7)


def test_params_overload_at_the_file_values_equals_the_plain_call(planar2_params):
    m = planar2_params
    rng = np.random.default_rng(3)
    q, qd, qdd = rng.uniform(-1, 1, (3, m.dof))
    assert m.symbolic_params
    np.testing.assert_allclose(m.inverse_dynamics(m.params, q, qd, qdd),
                               m.inverse_dynamics(q, qd, qdd), rtol=1e-14, atol=1e-14)
    # One parameter vector per state, q shared: B is linear in the standard parameters (the
    # marked lengths after them stay).
    doubled = m.params.copy()
    doubled[:m.num_standard_params] *= 2
    params = np.stack([m.params, doubled])
    B = m.mass_matrix(params, q)
    assert B.shape == (2, m.dof, m.dof)
    np.testing.assert_allclose(B[1], 2 * B[0], rtol=1e-14, atol=1e-14)


def test_inputs_numpy_converts_exactly_are_accepted(panda):
    rng = np.random.default_rng(1)
    q = rng.uniform(-1, 1, 7)
    g = panda.gravity(q)
    assert np.array_equal(panda.gravity(list(q)), g)
    assert np.array_equal(panda.gravity(tuple(q)), g)
    as_float32 = q.astype(np.float32)
    assert np.array_equal(panda.gravity(as_float32), panda.gravity(as_float32.astype(np.float64)))
    assert np.array_equal(panda.gravity(np.arange(7)), panda.gravity(np.arange(7.0)))
    strided = np.repeat(q, 2)[::2]  # a view with a stride of 2 elements
    assert np.array_equal(panda.gravity(strided), g)
    swapped = q.astype(">f8")  # big-endian
    assert np.array_equal(panda.gravity(swapped), g)
    L = np.tril(rng.uniform(-1, 1, (7, 7)), -1) + np.eye(7)
    D, b = rng.uniform(1, 2, 7), rng.uniform(-1, 1, 7)
    assert np.array_equal(panda.mass_matrix_solve(np.asfortranarray(L), D, b),
                          panda.mass_matrix_solve(L, D, b))


@pytest.mark.parametrize("value, message", [
    (np.zeros(6), r"gravity\(\): q: expected shape \(7,\) or \(N, 7\), got \(6,\)"),
    (np.zeros((2, 3, 7)), r"q: expected shape \(7,\) or \(N, 7\), got \(2, 3, 7\)"),
    (np.zeros((7, 1)), r"got \(7, 1\)"),
    (np.float64(1.0), r"got \(\)"),
])
def test_wrong_shapes_are_value_errors(panda, value, message):
    with pytest.raises(ValueError, match=message):
        panda.gravity(value)


@pytest.mark.parametrize("value, what", [
    (np.zeros(7, dtype=complex), "an array of complex128"),
    (np.zeros(7, dtype=bool), "an array of bool"),
    (np.ma.masked_array(np.zeros(7), mask=[True] + [False] * 6), "a masked array of float64"),
    (np.array(["a"] * 7), "an array of <U1"),
    (np.array([object()] * 7), "an array of object"),
    ("0123456", "a str"),
    (None, "None"),
    ([0.0] * 6 + ["x"], "a list"),
])
def test_values_that_are_not_real_numbers_are_type_errors(panda, value, what):
    with pytest.raises(TypeError, match=r"gravity\(\): q: expected real numbers .* of shape "
                                        r"\(7,\) or \(N, 7\), got " + what):
        panda.gravity(value)


def test_stacks_of_different_lengths_are_refused(panda):
    with pytest.raises(ValueError, match=r"inverse_dynamics\(\): the stacked inputs disagree on "
                                         r"N: q has 3 states, qdd has 4"):
        panda.inverse_dynamics(np.zeros((3, 7)), np.zeros(7), np.zeros((4, 7)))


def test_wrong_argument_counts_and_keywords(panda):
    with pytest.raises(TypeError):
        panda.inverse_dynamics(np.zeros(7), np.zeros(7))
    q = np.full(7, 0.3)
    assert np.array_equal(panda.inverse_dynamics(qdd=q, qd=q, q=q), panda.inverse_dynamics(q, q, q))


def test_metadata(panda):
    assert panda.name == "panda" and panda.dof == 7
    assert panda.joint_names == tuple("panda_joint%d" % i for i in range(1, 8))
    assert panda.joint_types == "RRRRRRR"
    assert panda.parent == (-1, 0, 1, 2, 3, 4, 5)
    assert panda.position_upper[3] == -0.0698 and panda.effort_limit[6] == 12
    assert len(panda.param_names) == panda.num_params == panda.params.shape[0] == 98
    assert panda.param_names[:3] == ("m1", "mx1", "my1") and panda.params[0] == 4.970684
    assert len(panda.base_param_names) == panda.num_base_params == 64
    assert not panda.symbolic_params
    with pytest.raises(ValueError):  # the module's constants are read-only
        panda.params[0] = 1.0
    with pytest.raises(ValueError):  # and stay so
        panda.params.flags.writeable = True
    assert "tau = B(q) qdd" in panda.inverse_dynamics.__doc__
    assert "Shapes for one state: q (7,), qd (7,), qdd (7,), tau (7,)" in \
        panda.inverse_dynamics.__doc__


def test_regressor_times_parameters_is_inverse_dynamics(panda):
    rng = np.random.default_rng(5)
    q, qd, qdd = rng.uniform(-1, 1, (3, 100, 7))
    Y = panda.regressor(q, qd, qdd)
    np.testing.assert_allclose(Y @ panda.params, panda.inverse_dynamics(q, qd, qdd),
                               rtol=1e-10, atol=1e-10)
    Yb = panda.base_regressor(q, qd, qdd)
    np.testing.assert_allclose(Yb @ panda.base_parameters(panda.params),
                               panda.inverse_dynamics(q, qd, qdd), rtol=1e-10, atol=1e-10)


def test_frames_and_loops_have_their_axes(four_bar):
    m = four_bar
    q = np.full(m.dof, 0.2)
    frames = len(m.frame_names)
    assert frames >= 2 and len(m.frame_link) == frames
    assert m.frame_poses(q).shape == (frames, 4, 4)
    assert m.frame_jacobians(q).shape == (frames, 6, m.dof)
    np.testing.assert_array_equal(m.frame_poses(q)[:, 3], np.tile([0, 0, 0, 1], (frames, 1)))
    rows = sum(m.loop_row_counts)
    assert m.loop_residual(q).shape == (rows,) and m.loop_jacobian(q).shape == (rows, m.dof)
    assert len(m.loop_names) == len(m.loop_row_counts) and len(m.actuated) >= 1
    assert not hasattr(m, "simulate")  # the open tree's dynamics is not the closed chain's
    assert hasattr(m, "manipulability")
