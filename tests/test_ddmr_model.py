"""The DDMR robot model: physical sanity of the dynamics, the plant's propagator, the measurement noise."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fuzzyslide.ddmr.model import RobotParameters, dynamics, measurement_noise, measurement_noise_components
from fuzzyslide.simulate import simulate

FRICTIONLESS = RobotParameters(friction=0.0)
RK4 = 1e-9
"""RK4 at 1 ms on these smooth, slow motions over a few seconds."""


def _roll(parameters: RobotParameters, wheels: tuple[float, float], torque=(0.0, 0.0), duration=2.0):  # type: ignore[no-untyped-def]
    x0 = np.array([0.0, 0.0, 0.3, *wheels])
    return simulate(
        lambda t, x, u, p: dynamics(t, x, u, p),
        x0,
        lambda t, x: np.array(torque),
        duration=duration,
        sample_time=1e-3,
        substeps=1,
        params=parameters,
    )


PROPAGATOR = 1e-12
"""The plant's own propagator against generic RK4 on :func:`dynamics`: the same arithmetic up to
the order of additions (rounding, amplified over 200 steps of a stiff-ish wheel model)."""


@pytest.mark.parametrize("robots", [None, 3])
@pytest.mark.slow
def test_robot_plant_propagator_equals_generic_rk4_on_the_dynamics(robots) -> None:  # type: ignore[no-untyped-def]
    """The float (one robot) and array (N robots) propagators against simulate's RK4 on the
    public dynamics, with eq. (23), the ΔG2 option and a torque pulse; the reference position
    against its quadrature."""
    from scipy.integrate import quad

    from fuzzyslide.ddmr.model import RobotPlant

    rng = np.random.default_rng(3)
    shape = () if robots is None else (robots,)
    p = RobotParameters(mass=10.0 * (1 + 0.1 * rng.uniform(-1, 1, shape))) if robots else RobotParameters()
    x0 = np.concatenate([rng.normal(size=(*shape, 5)), np.broadcast_to([0.5, -2.5], (*shape, 2))], axis=-1)
    torques = rng.uniform(-3, 3, (20, *shape, 2))

    def pulse(t: float) -> float:
        return 2.0 if 0.005 <= t < 0.012 else 0.0

    def controller(t, x):  # type: ignore[no-untyped-def]
        return torques[round(t / 1e-3)]

    for form in ("matrix", "elementwise"):
        plant = RobotPlant(p, uncertain=True, g2_form=form, disturbance=pulse, substeps=10)  # type: ignore[arg-type]
        fast = simulate(None, x0, controller, duration=0.02, sample_time=1e-3, propagate=plant.propagate)

        def generic(t, x, u, _, form=form):  # type: ignore[no-untyped-def]
            theta_r = math.pi / 3 + 0.8 * math.sin(t)
            ref = np.broadcast_to([0.8 * math.cos(theta_r), 0.8 * math.sin(theta_r)], (*x.shape[:-1], 2))
            return np.concatenate([dynamics(t, x[..., :5], u, p, uncertain=True, g2_form=form), ref], axis=-1)

        slow = simulate(
            generic, x0, controller, duration=0.02, sample_time=1e-3, substeps=10,
            input_disturbance=lambda t: np.array([pulse(t), pulse(t)]),
        )  # fmt: skip
        np.testing.assert_allclose(fast.x, slow.x, rtol=PROPAGATOR, atol=PROPAGATOR)
    x_r = 0.5 + quad(lambda t: 0.8 * math.cos(math.pi / 3 + 0.8 * math.sin(t)), 0.0, 0.02)[0]
    np.testing.assert_allclose(fast.x[-1, ..., 5], x_r, atol=PROPAGATOR)


def test_equal_wheel_speeds_keep_the_heading() -> None:
    result = _roll(FRICTIONLESS, (2.0, 2.0))
    state = result.x
    np.testing.assert_allclose(state[:, 2], 0.3, atol=RK4)
    v = FRICTIONLESS.wheel_radius * 2.0
    np.testing.assert_allclose(state[-1, :2], [v * 2.0 * math.cos(0.3), v * 2.0 * math.sin(0.3)], atol=RK4)


@pytest.mark.slow
def test_opposite_wheel_speeds_turn_on_the_spot() -> None:
    result = _roll(FRICTIONLESS, (1.5, -1.5))
    np.testing.assert_allclose(result.x[:, :2], 0.0, atol=RK4)
    rate = FRICTIONLESS.wheel_radius * 3.0 / FRICTIONLESS.track
    np.testing.assert_allclose(result.x[-1, 2], 0.3 + rate * 2.0, atol=RK4)


@pytest.mark.slow
def test_friction_alone_dissipates_energy() -> None:
    p = RobotParameters()
    result = _roll(p, (3.0, 1.0), duration=5.0)
    wheels = result.x[:, 3:5]
    mass = np.array([[p.a, p.b], [p.b, p.a]])  # kinetic energy = Ω^T M Ω / 2 (eqs. 2-3)
    energy = 0.5 * np.einsum("ki,ij,kj->k", wheels, mass, wheels)
    assert np.all(np.diff(energy) < 0)
    # With no torque the wheel speeds decay as exp(-Kf M^-1 t): check one point in closed form.
    from scipy.linalg import expm

    np.testing.assert_allclose(wheels[-1], expm(-p.friction * np.linalg.inv(mass) * 5.0) @ [3.0, 1.0], atol=1e-8)


def test_the_noise_components_are_the_noise_on_floats_and_on_arrays() -> None:
    """The control law's float path (math on scalars) and batch path (numpy on rows) give eq. (23)'s noise."""
    rng = np.random.default_rng(7)
    states = rng.normal(size=(4, 5))
    for t in (0.0, 0.37, 3.2):
        for state in states:
            floats = measurement_noise_components(t, *state[1:5].tolist(), math.sin, math.cos)
            np.testing.assert_allclose(floats, measurement_noise(t, state), rtol=1e-15, atol=1e-17)
        rows = measurement_noise_components(t, *(states[:, k] for k in range(1, 5)), np.sin, np.cos)
        np.testing.assert_array_equal(np.stack(np.broadcast_arrays(*rows), axis=-1), measurement_noise(t, states))
