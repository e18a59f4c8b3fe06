"""The upper level: the reference robot and the nonlinear position controller (eqs. 10-13)."""

from __future__ import annotations

from typing import Literal

import numpy as np

from .._typing import FloatArray

__all__ = ["REFERENCE_START", "ROBOT_START", "position_errors", "reference_velocities", "velocity_commands"]

REFERENCE_START = (0.5, -2.5, np.pi / 3)
"""Initial pose of the virtual reference robot (x, y, θ)."""
ROBOT_START = (-1.0, -2.0, 0.0)
"""Initial pose of the robot; its wheels start at rest."""


def reference_velocities(t: float) -> tuple[float, float]:
    """v_r = 0.8 m/s and ω_r = 0.8 cos t (so θ_r = π/3 + 0.8 sin t)."""
    return 0.8, 0.8 * float(np.cos(t))


def position_errors(reference: FloatArray, pose: FloatArray) -> FloatArray:
    """E_p = T_p(θ) (x_r - x, y_r - y, θ_r - θ) of eq. (10); ``pose`` is the measured one. Shapes (..., 3)."""
    dx, dy = reference[..., 0] - pose[..., 0], reference[..., 1] - pose[..., 1]
    dtheta = reference[..., 2] - pose[..., 2]
    cos, sin = np.cos(pose[..., 2]), np.sin(pose[..., 2])
    return np.stack([cos * dx + sin * dy, -sin * dx + cos * dy, dtheta], axis=-1)


def velocity_commands(
    errors: FloatArray,
    v_r: float,
    w_r: float,
    gains: tuple[float, float],
    *,
    law: Literal["printed", "kanayama"] = "printed",
) -> tuple[FloatArray, FloatArray]:
    """v_c = v_r cos e3 + γ1 e1 (12); ω_c = ω_r + v_r e2 + γ2 e2² sin e3 (13, ``printed``)
    or ω_r + v_r e2 + γ2 sin e3 (``kanayama``)."""
    e1, e2, e3 = errors[..., 0], errors[..., 1], errors[..., 2]
    g1, g2 = gains
    v_c = v_r * np.cos(e3) + g1 * e1
    if law == "printed":
        w_c = w_r + v_r * e2 + g2 * e2**2 * np.sin(e3)
    elif law == "kanayama":
        w_c = w_r + v_r * e2 + g2 * np.sin(e3)
    else:
        raise ValueError(f"law must be 'printed' or 'kanayama', but got {law!r}")
    return v_c, w_c
