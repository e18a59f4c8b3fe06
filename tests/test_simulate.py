"""The fixed-step simulator: RK4 against closed forms, zero-order hold, errors."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fuzzyslide.simulate import SimulationError, metrics, simulate

RK4 = 1e-10
"""RK4 with h = 1e-3 on dx/dt = -x over 1 s: global error about h^4 / 120."""


def test_rk4_and_zero_order_hold_against_closed_forms() -> None:
    # dx/dt = -x + u with u held at k-th sample value: x(t) solves exactly per sample.
    def plant(t, x, u, p):  # type: ignore[no-untyped-def]
        return -x + u

    def controller(t, x):  # type: ignore[no-untyped-def]
        return np.array([1.0 if t < 0.5 else 0.0]), {"t": t}

    result = simulate(plant, [0.0], controller, duration=1.0, sample_time=0.01, substeps=10)
    t = result.t
    expected = np.where(t <= 0.5, 1 - np.exp(-t), (1 - math.exp(-0.5)) * np.exp(-(t - 0.5)))
    np.testing.assert_allclose(result.x[:, 0], expected, atol=RK4)
    assert result.u.shape == (100, 1) and result.signals["t"][3] == pytest.approx(0.03)


def test_batch_of_plants_and_input_disturbance() -> None:
    def plant(t, x, u, p):  # type: ignore[no-untyped-def]
        return -p * x + u

    rates = np.array([[1.0], [2.0], [3.0]])
    result = simulate(
        plant,
        np.zeros((3, 1)),
        lambda t, x: np.zeros((3, 1)),
        duration=1.0,
        sample_time=0.01,
        params=rates,
        input_disturbance=lambda t: 1.0,
    )
    np.testing.assert_allclose(result.x[-1, :, 0], (1 - np.exp(-rates[:, 0])) / rates[:, 0], atol=RK4)


def test_propagate_hook_replaces_the_integrator() -> None:
    """An exact zero-order-hold propagator (dx/dt = -x + u) gives the closed form to rounding."""
    calls = []

    def exact(t, x, u, ts):  # type: ignore[no-untyped-def]
        calls.append(t)
        return math.exp(-ts) * x + (1 - math.exp(-ts)) * u

    result = simulate(
        None, [0.0], lambda t, x: np.array([1.0 if t < 0.5 else 0.0]), duration=1.0, sample_time=0.01, propagate=exact
    )
    t = result.t
    expected = np.where(t <= 0.5, 1 - np.exp(-t), (1 - math.exp(-0.5)) * np.exp(-(t - 0.5)))
    np.testing.assert_allclose(result.x[:, 0], expected, atol=1e-14)
    assert len(calls) == 100 and calls[1] == pytest.approx(0.01)
    with pytest.raises(ValueError, match="needs a plant callback or a propagate"):
        simulate(None, [0.0], lambda t, x: 0.0, duration=1.0, sample_time=0.01)
    with pytest.raises(ValueError, match="applies any input disturbance itself"):
        simulate(None, [0.0], lambda t, x: 0.0, duration=1.0, sample_time=0.01, propagate=exact,
                 input_disturbance=lambda t: 1.0)  # fmt: skip


def test_non_finite_state_is_an_error_with_the_time() -> None:
    def plant(t, x, u, p):  # type: ignore[no-untyped-def]
        return x * x  # blows up at t = 1 for x0 = 1

    with pytest.raises(SimulationError, match=r"non-finite at t = 1\.0\d*"):
        simulate(plant, [1.0], lambda t, x: 0.0, duration=2.0, sample_time=0.01, substeps=20)
    with pytest.raises(ValueError, match="sample_time > 0"):
        simulate(plant, [1.0], lambda t, x: 0.0, duration=1.0, sample_time=0.0)


def test_metrics_of_a_known_response() -> None:
    t = np.linspace(0, 10, 1001)
    y = 1 - np.exp(-t)
    m = metrics(t, y, 1.0, np.ones(1000))
    assert m["iae"] == pytest.approx(1 - math.exp(-10), abs=0.01)  # ∫ e^-t, rectangle rule with h = 0.01
    assert m["overshoot"] == 0.0
    assert m["settling_time"] == pytest.approx(-math.log(0.02), abs=0.011)
    assert m["control_total_variation"] == 0.0


def test_nonfinite_stop_and_continue_modes() -> None:
    def plant(t, x, u, p):  # type: ignore[no-untyped-def]
        return x * x * p  # the first row blows up at t = 1, the second never moves

    stopped = simulate(
        plant, [1.0], lambda t, x: 0.0, duration=2.0, sample_time=0.01, substeps=20, params=1.0, on_nonfinite="stop"
    )
    assert stopped.stopped_at == pytest.approx(1.0, abs=0.011)
    assert np.all(np.isfinite(stopped.x)) and stopped.u.shape[0] == stopped.x.shape[0] - 1
    both = simulate(
        plant,
        np.array([[1.0], [0.0]]),
        lambda t, x: np.zeros((2, 1)),
        duration=2.0,
        sample_time=0.01,
        substeps=20,
        params=1.0,
        on_nonfinite="continue",
    )
    assert not np.isfinite(both.x[-1, 0, 0]) and both.x[-1, 1, 0] == 0.0 and both.stopped_at is None


ADAPTIVE = 1e-8
"""scipy's solvers at rtol = 1e-10, atol = 1e-12 over 100 samples: errors accumulate to ~1e-9."""
STIFF_RATE = 1e5
"""1/s: with Ts = 1 ms and 10 RK4 substeps, h·λ = 10, far outside RK4's stability interval (2.78)."""


@pytest.mark.parametrize("method", ["scipy:RK45", "scipy:DOP853", "scipy:Radau", "scipy:LSODA"])
@pytest.mark.slow
def test_scipy_methods_against_the_zero_order_hold_closed_form(method: str) -> None:
    # dx/dt = -a x + u under a proportional law u_k = K (1 - x_k): the exact sampled solution is
    # x_{k+1} = e^{-a T} x_k + (1 - e^{-a T}) u_k / a.
    a, gain, ts = 3.0, 2.0, 0.01

    def plant(t, x, u, p):  # type: ignore[no-untyped-def]
        return -a * x + u

    def controller(t, x):  # type: ignore[no-untyped-def]
        return gain * (1.0 - x)

    result = simulate(plant, [0.0], controller, duration=1.0, sample_time=ts, method=method, rtol=1e-10, atol=1e-12)
    decay = math.exp(-a * ts)
    expected = [0.0]
    for _ in range(100):
        expected.append(decay * expected[-1] + (1 - decay) * gain * (1.0 - expected[-1]) / a)
    np.testing.assert_allclose(result.x[:, 0], expected, rtol=0, atol=ADAPTIVE)


def test_an_implicit_scipy_method_integrates_a_stiff_plant_that_rk4_cannot() -> None:
    def plant(t, x, u, p):  # type: ignore[no-untyped-def]
        return -STIFF_RATE * (x - u)

    def controller(t, x):  # type: ignore[no-untyped-def]
        return np.array([1.0])

    with pytest.raises(SimulationError, match="non-finite"):
        simulate(plant, [0.0], controller, duration=0.5, sample_time=1e-3, substeps=10)
    result = simulate(plant, [0.0], controller, duration=0.05, sample_time=1e-3, method="scipy:Radau")
    # The fast pole settles within microseconds: x follows u = 1 at every sample after the first.
    np.testing.assert_allclose(result.x[1:, 0], 1.0, rtol=0, atol=ADAPTIVE)


def test_scipy_method_batches_keep_their_shape_and_bad_methods_are_refused() -> None:
    def plant(t, x, u, p):  # type: ignore[no-untyped-def]
        return -x + u[..., None]

    def controller(t, x):  # type: ignore[no-untyped-def]
        return np.ones(x.shape[0])

    result = simulate(plant, np.zeros((3, 2)), controller, duration=0.1, sample_time=0.01, method="scipy:RK45")
    assert result.x.shape == (11, 3, 2)
    np.testing.assert_allclose(result.x[-1], 1 - math.exp(-0.1), rtol=0, atol=ADAPTIVE)
    with pytest.raises(ValueError, match="scipy:NAME"):
        simulate(plant, np.zeros((3, 2)), controller, duration=0.1, sample_time=0.01, method="scipy:Euler")
    with pytest.raises(ValueError, match="rtol"):
        simulate(plant, np.zeros((3, 2)), controller, duration=0.1, sample_time=0.01, method="scipy:RK45", rtol=0)
