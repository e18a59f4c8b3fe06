"""The upper level: the reference robot and the nonlinear position controller (eqs. 10-13)."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any, Literal

import numpy as np

from .._typing import FloatArray

__all__ = [
    "REFERENCE_SPEED",
    "REFERENCE_START",
    "ROBOT_START",
    "position_error_components",
    "position_errors",
    "reference_velocities",
    "velocity_command_components",
    "velocity_commands",
]

REFERENCE_START = (0.5, -2.5, np.pi / 3)
"""Initial pose of the virtual reference robot (x, y, θ)."""
REFERENCE_SPEED = 0.8
"""v_r (m/s); the reference's turn rate is ω_r = 0.8 cos t."""
ROBOT_START = (-1.0, -2.0, 0.0)
"""Initial pose of the robot; its wheels start at rest."""


def reference_velocities(t: float) -> tuple[float, float]:
    """v_r = 0.8 m/s and ω_r = 0.8 cos t (so θ_r = π/3 + 0.8 sin t).

    Parameters
    ----------
    t
        The time (s).

    Returns
    -------
    v_r, ω_r : float
        The reference robot's linear (m/s) and angular (rad/s) velocity.

    Examples
    --------
    >>> reference_velocities(0.0)
    (0.8, 0.8)
    """
    return REFERENCE_SPEED, 0.8 * math.cos(t)


def position_errors(reference: FloatArray, pose: FloatArray) -> FloatArray:
    """E_p = T_p(θ) (x_r - x, y_r - y, θ_r - θ) of eq. (10); ``pose`` is the measured one. Shapes (..., 3).

    Parameters
    ----------
    reference : ndarray, shape (..., 3)
        The reference pose ``(x_r, y_r, θ_r)``.
    pose : ndarray, shape (..., 3)
        The robot's (measured) pose ``(x, y, θ)``.

    Returns
    -------
    ndarray, shape (..., 3)
        ``(e1, e2, e3)``: the position error in the robot's frame (ahead, to the left)
        and the heading error.

    Examples
    --------
    The reference 1 m along x and 2 m along y of a robot at the origin heading along y
    (θ = π/2) is 2 m ahead of it and 1 m to its right:

    >>> position_errors(np.array([1.0, 2.0, 0.5]), np.array([0.0, 0.0, np.pi / 2])).round(12).tolist()
    [2.0, -1.0, -1.070796326795]
    """
    r, q = np.asarray(reference, dtype=np.float64), np.asarray(pose, dtype=np.float64)
    errors = position_error_components(r[..., 0], r[..., 1], r[..., 2], q[..., 0], q[..., 1], q[..., 2], np.sin, np.cos)
    return np.stack(np.broadcast_arrays(*errors), axis=-1)


def position_error_components(
    x_r: Any, y_r: Any, theta_r: Any, x: Any, y: Any, theta: Any, sin: Callable[[Any], Any], cos: Callable[[Any], Any]
) -> tuple[Any, Any, Any]:
    """Eq. (10) component by component: :func:`position_errors` on floats (with ``math``) or arrays (``numpy``).

    The simulation's control law calls this at every sample with plain floats for one robot
    (much faster than numpy on scalars), with arrays of shape (N,) for N robots.

    Parameters
    ----------
    x_r, y_r, theta_r
        The reference pose.
    x, y, theta
        The robot's (measured) pose.
    sin, cos
        :func:`math.sin` and :func:`math.cos` for floats, :func:`numpy.sin` and
        :func:`numpy.cos` for arrays.

    Returns
    -------
    e1, e2, e3
        The position error in the robot's frame (ahead, to the left) and the heading error.

    Examples
    --------
    As in :func:`position_errors`: the reference at (1, 2) of a robot at the origin heading along y:

    >>> e1, e2, e3 = position_error_components(1.0, 2.0, 0.5, 0.0, 0.0, math.pi / 2, math.sin, math.cos)
    >>> round(e1, 12), round(e2, 12), round(e3, 12)
    (2.0, -1.0, -1.070796326795)
    """
    dx, dy = x_r - x, y_r - y
    c, s = cos(theta), sin(theta)
    return c * dx + s * dy, -s * dx + c * dy, theta_r - theta


def velocity_commands(
    errors: FloatArray,
    v_r: float,
    w_r: float,
    gains: tuple[float, float],
    *,
    law: Literal["printed", "kanayama"] = "printed",
) -> tuple[FloatArray, FloatArray]:
    """The velocity commands of the nonlinear position controller, eqs. (12)-(13).

    v_c = v_r cos e3 + γ1 e1 (12); ω_c = ω_r + v_r e2 + γ2 e2² sin e3 (13, ``printed``)
    or ω_r + v_r e2 + γ2 sin e3 (``kanayama``).

    Parameters
    ----------
    errors : ndarray, shape (..., 3)
        ``(e1, e2, e3)`` of :func:`position_errors`.
    v_r, w_r
        The reference's linear (m/s) and angular (rad/s) velocity.
    gains
        ``(γ1, γ2)``.
    law
        ``"printed"`` (eq. (13) as printed) or ``"kanayama"`` (Kanayama's law).

    Returns
    -------
    v_c, ω_c : ndarray, shape (...)
        The commanded linear and angular velocity.

    Raises
    ------
    ValueError
        For an unknown ``law``.

    Examples
    --------
    A reference 1 m straight ahead: ``v_c = 0.8 + 2 (1) = 2.8``, ``ω_c = 0``:

    >>> v_c, w_c = velocity_commands(np.array([1.0, 0.0, 0.0]), 0.8, 0.0, (2.0, 10.0))
    >>> float(v_c), float(w_c)
    (2.8, 0.0)
    """
    e = np.asarray(errors, dtype=np.float64)
    return velocity_command_components(e[..., 0], e[..., 1], e[..., 2], v_r, w_r, gains, law, np.sin, np.cos)


def velocity_command_components(
    e1: Any,
    e2: Any,
    e3: Any,
    v_r: float,
    w_r: float,
    gains: tuple[float, float],
    law: str,
    sin: Callable[[Any], Any],
    cos: Callable[[Any], Any],
) -> tuple[Any, Any]:
    """Eqs. (12)-(13) component by component: :func:`velocity_commands` on floats (``math``) or arrays (``numpy``).

    The simulation's control law calls this at every sample with plain floats for one robot,
    with arrays of shape (N,) for N robots.

    Parameters
    ----------
    e1, e2, e3
        The errors of :func:`position_error_components`.
    v_r, w_r
        The reference's linear (m/s) and angular (rad/s) velocity.
    gains
        ``(γ1, γ2)``.
    law
        ``"printed"`` (eq. (13) as printed) or ``"kanayama"``.
    sin, cos
        :func:`math.sin` and :func:`math.cos` for floats, :func:`numpy.sin` and
        :func:`numpy.cos` for arrays.

    Returns
    -------
    v_c, ω_c
        The commanded linear and angular velocity.

    Raises
    ------
    ValueError
        For an unknown ``law``.

    Examples
    --------
    As in :func:`velocity_commands`: a reference 1 m straight ahead gives ``v_c = 0.8 + 2 (1)``:

    >>> velocity_command_components(1.0, 0.0, 0.0, 0.8, 0.0, (2.0, 10.0), "printed", math.sin, math.cos)
    (2.8, 0.0)
    """
    g1, g2 = gains
    v_c = v_r * cos(e3) + g1 * e1
    if law == "printed":
        w_c = w_r + v_r * e2 + g2 * e2 * e2 * sin(e3)
    elif law == "kanayama":
        w_c = w_r + v_r * e2 + g2 * sin(e3)
    else:
        raise ValueError(f"law must be 'printed' or 'kanayama', but got {law!r}")
    return v_c, w_c
