# The runtime's algorithms in the modules: simulation, identification, manipulability.
import numpy as np
import pytest

READY = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])


def test_simulation_samples_and_torque_forms(panda):
    constant = np.linspace(-1.0, 1.0, 7)
    a = panda.simulate(READY, np.zeros(7), 0.05, 0.01, torque=constant)
    b = panda.simulate(READY, np.zeros(7), 0.05, 0.01, torque=lambda t, q, qd: constant)
    assert a.t.shape == (6,) and a.q.shape == a.qd.shape == a.tau.shape == (6, 7)
    np.testing.assert_allclose(a.t, np.linspace(0.0, 0.05, 6), rtol=0, atol=1e-15)
    assert np.array_equal(a.q, b.q) and np.array_equal(a.tau, np.tile(constant, (6, 1)))
    # The first step by hand: RK4 over the generated forward dynamics.
    h = 0.01

    def f(q, qd):
        return qd, panda.forward_dynamics(q, qd, constant)

    q0, v0 = READY, np.zeros(7)
    k1 = f(q0, v0)
    k2 = f(q0 + h / 2 * k1[0], v0 + h / 2 * k1[1])
    k3 = f(q0 + h / 2 * k2[0], v0 + h / 2 * k2[1])
    k4 = f(q0 + h * k3[0], v0 + h * k3[1])
    q1 = q0 + h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
    np.testing.assert_allclose(a.q[1], q1, rtol=1e-12, atol=1e-14)


def test_free_motion_conserves_energy(panda):
    free = panda.simulate(READY + 0.3, np.zeros(7), 0.3, 1e-3)
    assert np.abs(free.energy - free.energy[0]).max() < 1e-6 * np.abs(free.energy[0])
    kinetic = panda.kinetic_energy(free.q, free.qd)
    potential = panda.potential_energy(free.q)
    np.testing.assert_allclose(kinetic + potential, free.energy, rtol=1e-14, atol=1e-12)


def test_euler_and_bad_simulation_arguments(panda):
    euler = panda.simulate(READY, np.zeros(7), 0.01, 0.01, integrator="euler")
    qd1 = panda.forward_dynamics(READY, np.zeros(7), np.zeros(7)) * 0.01
    np.testing.assert_allclose(euler.qd[1], qd1, rtol=1e-14, atol=1e-16)
    with pytest.raises(ValueError, match="integrator: expected"):
        panda.simulate(READY, np.zeros(7), 1.0, 0.1, integrator="rk45")
    with pytest.raises(ValueError, match="duration > 0 and step > 0"):
        panda.simulate(READY, np.zeros(7), 1.0, -0.1)
    with pytest.raises(ValueError, match=r"simulate\(\): torque: expected shape \(7,\)"):
        panda.simulate(READY, np.zeros(7), 1.0, 0.1, torque=np.zeros(3))
    with pytest.raises(ValueError, match=r"torque\(t, q, qd\)'s result: expected shape \(7,\)"):
        panda.simulate(READY, np.zeros(7), 1.0, 0.1, torque=lambda t, q, qd: np.zeros(2))
    with pytest.raises(ValueError, match=r"steps: expected at most 2\^53"):
        panda.simulate(READY, np.zeros(7), 1e10, 1e-10)
    with pytest.raises(ZeroDivisionError):  # the callable's own exception comes through
        panda.simulate(READY, np.zeros(7), 1.0, 0.1, torque=lambda t, q, qd: 1 / 0)


def test_identification_recovers_exact_base_parameters(panda):
    trajectory = panda.optimize_excitation(iterations=5, seed=3)
    t = np.linspace(0, trajectory.period, 150, endpoint=False)
    q, qd, qdd = trajectory.evaluate(t)
    assert q.shape == (150, 7)
    assert np.all(q >= panda.position_lower) and np.all(q <= panda.position_upper)
    assert np.all(np.abs(qd) <= panda.velocity_limit)
    W = panda.base_regressor(q, qd, qdd).reshape(-1, panda.num_base_params)
    tau = panda.inverse_dynamics(q, qd, qdd).reshape(-1)
    result = panda.identify(W, tau)
    true = panda.base_parameters(panda.params)
    np.testing.assert_allclose(result.parameters, true, rtol=0, atol=1e-8 * np.abs(true).max())
    assert result.sigma < 1e-9 and result.condition_number == pytest.approx(
        panda.condition_number(W), rel=1e-12)
    assert result.standard_deviation.shape == (panda.num_base_params,)


def test_fourier_trajectory_derivatives(panda):
    rng = np.random.default_rng(2)
    f = panda.FourierTrajectory(0.7, rng.uniform(-1, 1, 7), rng.uniform(-1, 1, (7, 3)),
                                rng.uniform(-1, 1, (7, 3)))
    h = 1e-5
    q_minus, _, _ = f.evaluate(1.0 - h)
    q_plus, _, _ = f.evaluate(1.0 + h)
    _, qd, _ = f.evaluate(1.0)
    np.testing.assert_allclose((q_plus - q_minus) / (2 * h), qd, rtol=1e-8, atol=1e-8)
    with pytest.raises(ValueError, match="a and b must both be"):
        panda.FourierTrajectory(0.7, np.zeros(7), np.zeros((7, 3)), np.zeros((6, 3)))


def test_degenerate_identification_arguments_are_value_errors(panda):
    with pytest.raises(ValueError, match="W has no columns"):
        panda.identify(np.zeros((3, 0)), np.zeros(3))
    with pytest.raises(ValueError, match="need more samples"):
        panda.identify(np.zeros((0, 3)), np.zeros(0))
    assert panda.condition_number(np.zeros((0, 3))) == np.inf
    for options in [dict(samples=0), dict(harmonics=0), dict(iterations=-1),
                    dict(base_frequency=0.0), dict(base_frequency=float("nan"))]:
        with pytest.raises(ValueError, match="optimize_excitation: needs harmonics >= 1"):
            panda.optimize_excitation(**options)
    with pytest.raises(ValueError, match="base_frequency: expected a finite number > 0"):
        panda.FourierTrajectory(0.0, np.zeros(7), np.zeros((7, 1)), np.zeros((7, 1)))


def test_non_finite_states_are_refused_by_the_decompositions(panda):
    with pytest.raises(ValueError, match="non-finite entry"):
        panda.velocity_ellipsoid(np.full(7, np.nan))
    with pytest.raises(ValueError, match="non-finite entry"):
        panda.manipulability(np.full(7, np.inf))
    assert np.isnan(panda.condition_number(np.array([[1.0, np.nan], [0.0, 1.0]])))


def test_trajectory_times_follow_the_array_rules(panda):
    f = panda.FourierTrajectory(0.5, np.zeros(7), np.ones((7, 2)), np.ones((7, 2)))
    for t in [True, np.complex128(1 + 2j), np.array("1.5"), "1.5", None]:
        with pytest.raises(TypeError, match=r"evaluate\(\): t: expected real numbers"):
            f.evaluate(t)
    with pytest.raises(ValueError, match=r"t: expected shape \(\) or \(N\)"):
        f.evaluate(np.zeros((2, 2)))


def test_trajectory_times_as_numpy_numbers(panda):
    f = panda.FourierTrajectory(0.5, np.zeros(7), np.ones((7, 2)), np.ones((7, 2)))
    reference = f.evaluate(0.5)[0]
    for t in [np.float32(0.5), np.float64(0.5), np.array(0.5)]:
        assert f.evaluate(t)[0].shape == (7,)
        np.testing.assert_array_equal(f.evaluate(t)[0], reference)
    assert f.evaluate(np.array([0.5, 1.0]))[0].shape == (2, 7)


def test_identify_refuses_mismatched_and_rank_deficient_systems(panda):
    with pytest.raises(ValueError, match="tau has 3 entries, W has 4 rows"):
        panda.identify(np.eye(4, 2), np.zeros(3))
    with pytest.raises(ValueError, match=r"identify\(\): "):
        panda.identify(np.zeros((4, 2)), np.zeros(4))


def test_manipulability(panda):
    rng = np.random.default_rng(9)
    q = rng.uniform(-1, 1, (4, 7))
    J = panda.jacobian(q)
    w = panda.manipulability(q)
    assert w.shape == (4,)
    np.testing.assert_allclose(w, np.sqrt(np.linalg.det(J @ J.transpose(0, 2, 1))), rtol=1e-10)
    assert panda.manipulability(q[0], "position") == pytest.approx(
        np.sqrt(np.linalg.det(J[0, :3] @ J[0, :3].T)), rel=1e-10)
    e = panda.velocity_ellipsoid(q[0])
    np.testing.assert_allclose(np.sort(e.semi_axes), np.sort(np.linalg.svd(J[0, :3])[1]),
                               rtol=1e-10)
    d = panda.dynamic_manipulability_ellipsoid(q[0])
    assert d.shape.shape == (3, 3) and e.shape is None
    with pytest.raises(ValueError, match="task: expected"):
        panda.manipulability(q[0], "elbow")


def test_two_models_load_side_by_side(panda, planar2_params):
    assert panda.Trajectory is not planar2_params.Trajectory
    assert planar2_params.simulate(np.zeros(2), np.zeros(2), 0.01, 0.01).q.shape == (2, 2)
