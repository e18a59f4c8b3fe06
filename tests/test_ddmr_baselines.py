"""The baseline lower-level controllers: their laws, saturation, anti-windup, N robots at once."""

from __future__ import annotations

import numpy as np
import pytest

from fuzzyslide.ddmr.baselines import MIXING, BoundaryLayerSMC, PIVelocityLoop


def test_the_pi_loop_is_proportional_plus_integral_mixed_into_wheel_torques() -> None:
    loop = PIVelocityLoop(kp=(3.0, 5.0), ki=(10.0, 20.0))
    errors = np.array([0.4, -0.2])
    first = loop.step(errors, dt=0.01)
    second = loop.step(errors, dt=0.01)
    u = np.array([3.0, 5.0]) * errors + np.array([10.0, 20.0]) * (2 * 0.01 * errors)
    np.testing.assert_allclose(second, u @ MIXING.T, rtol=1e-15)
    np.testing.assert_allclose(loop.integral, 2 * 0.01 * errors, rtol=1e-15)
    assert not np.array_equal(first, second)  # the integral acts


def test_the_pi_loop_stops_integrating_while_it_saturates() -> None:
    loop = PIVelocityLoop(saturation=1.0)
    for _ in range(100):
        torques = loop.step([5.0, 0.0], dt=0.01)
        assert np.all(np.abs(torques) <= 1.0)
    np.testing.assert_array_equal(loop.integral, [0.0, 0.0])  # no wind-up: it recovers at once
    loop.step([0.01, 0.0], dt=0.01)
    np.testing.assert_allclose(loop.integral, [1e-4, 0.0], rtol=1e-15)


def test_the_smc_is_linear_inside_its_boundary_layer_and_bounded_outside() -> None:
    smc = BoundaryLayerSMC(gain=(4.0, 4.0), slope=(0.0, 0.0), layer=(0.1, 0.2))
    inside = smc.step([0.05, -0.1], dt=0.01)  # s / φ = (0.5, -0.5): u = K s / φ
    np.testing.assert_allclose(inside, np.array([2.0, -2.0]) @ MIXING.T, rtol=1e-15)
    outside = BoundaryLayerSMC(slope=(0.0, 0.0)).step([10.0, -10.0], dt=0.01)  # sat(s / φ) = (1, -1)
    np.testing.assert_allclose(outside, np.array([4.0, -4.0]) @ MIXING.T, rtol=1e-15)
    clipped = BoundaryLayerSMC(slope=(0.0, 0.0), saturation=1.5).step([10.0, -10.0], dt=0.01)
    assert np.max(np.abs(clipped)) == 1.5


@pytest.mark.parametrize("controller", [PIVelocityLoop, BoundaryLayerSMC])
def test_n_robots_at_once_are_each_robot_alone(controller: type) -> None:
    """The vectorized baselines (errors of shape (N, 2)) step each robot as its own controller would."""
    rng = np.random.default_rng(5)
    errors = rng.normal(size=(20, 3, 2))
    batch = controller(saturation=2.0, size=3)
    alone = [controller(saturation=2.0) for _ in range(3)]
    for sample in errors:
        together = batch.step(sample, dt=1e-3)
        for k in range(3):
            np.testing.assert_array_equal(together[k], alone[k].step(sample[k], dt=1e-3))
