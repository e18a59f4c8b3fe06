"""The nonlinear position controller (eqs. 10-13): its Lyapunov function, its float and array paths."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fuzzyslide.ddmr.npc import (
    position_error_components,
    position_errors,
    reference_velocities,
    velocity_command_components,
    velocity_commands,
)
from fuzzyslide.simulate import simulate


@pytest.mark.slow
def test_npc_with_a_perfect_velocity_loop_decreases_the_lyapunov_function() -> None:
    """Kinematics driven by v_c, ω_c themselves: V1 = (e1² + e2²)/2 + 1 - cos e3 never increases (A1)."""

    def kinematic(t, x, u, p):  # type: ignore[no-untyped-def]
        theta_r = math.pi / 3 + 0.8 * math.sin(t)
        errors = position_errors(np.array([x[3], x[4], theta_r]), x[:3])
        v, w = velocity_commands(errors, 0.8, 0.8 * math.cos(t), (2.0, 10.0))
        return np.array([v * math.cos(x[2]), v * math.sin(x[2]), w, 0.8 * math.cos(theta_r), 0.8 * math.sin(theta_r)])

    x0 = np.array([-1.0, -2.0, 0.0, 0.5, -2.5])
    result = simulate(kinematic, x0, lambda t, x: np.zeros(1), duration=15.0, sample_time=1e-2, substeps=4)
    theta_r = math.pi / 3 + 0.8 * np.sin(result.t)
    e = position_errors(np.stack([result.x[:, 3], result.x[:, 4], theta_r], axis=1), result.x[:, :3])
    lyapunov = 0.5 * (e[:, 0] ** 2 + e[:, 1] ** 2) + 1 - np.cos(e[:, 2])
    assert np.all(np.diff(lyapunov) <= 1e-9)  # RK4 rounding only
    assert lyapunov[-1] < 0.05 * lyapunov[0]


@pytest.mark.parametrize("law", ["printed", "kanayama"])
def test_the_components_are_the_array_functions_on_floats(law: str) -> None:
    """The control law's float path gives what the documented array functions give."""
    rng = np.random.default_rng(11)
    for reference, pose in zip(rng.normal(size=(5, 3)), rng.normal(size=(5, 3)), strict=True):
        errors = position_error_components(*reference.tolist(), *pose.tolist(), math.sin, math.cos)
        np.testing.assert_allclose(errors, position_errors(reference, pose), rtol=1e-15, atol=1e-15)
        v_r, w_r = reference_velocities(0.4)
        commands = velocity_command_components(*errors, v_r, w_r, (2.0, 10.0), law, math.sin, math.cos)
        expected = velocity_commands(np.array(errors), v_r, w_r, (2.0, 10.0), law=law)  # type: ignore[arg-type]
        np.testing.assert_allclose(commands, expected, rtol=1e-15, atol=1e-15)


def test_the_two_omega_laws_differ_by_the_e2_factor() -> None:
    """ω_c: γ2 e2² sin e3 (printed) against γ2 sin e3 (Kanayama); v_c is the same."""
    errors = np.array([0.3, 0.5, 0.2])
    printed = velocity_commands(errors, 0.8, 0.1, (2.0, 10.0))
    kanayama = velocity_commands(errors, 0.8, 0.1, (2.0, 10.0), law="kanayama")
    assert float(printed[0]) == float(kanayama[0]) == pytest.approx(0.8 * math.cos(0.2) + 2.0 * 0.3)
    assert float(kanayama[1]) - float(printed[1]) == pytest.approx(10.0 * math.sin(0.2) * (1 - 0.25))
    with pytest.raises(ValueError, match="law must be 'printed' or 'kanayama', but got 'pid'"):
        velocity_commands(errors, 0.8, 0.1, (2.0, 10.0), law="pid")  # type: ignore[arg-type]
