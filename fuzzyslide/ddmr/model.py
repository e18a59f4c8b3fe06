"""The robot: parameters (Table 5), dynamics (2)-(8) and the uncertainties of eq. (23).

State ``X = [x, y, θ, Ω_R, Ω_L]`` (NOTES.md); input ``U = [τ_R, τ_L]``.  All functions
work on any leading batch axes (``X`` of shape (..., 5)).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from .._typing import FloatArray

__all__ = ["RobotParameters", "dynamics", "measurement_noise"]


@dataclass(frozen=True)
class RobotParameters:
    """Table 5 of the paper (SI units).

    The fields may also be arrays of shape (N,): N robots, simulated together (Monte-Carlo).
    """

    mass: float = 10.0  # M, kg
    inertia: float = 1.0  # I_cg, kg m²
    track: float = 0.35  # L, m (wheel to wheel)
    wheel_radius: float = 0.035  # r, m
    wheel_inertia: float = 0.001  # I_0, kg m²
    friction: float = 0.0072  # K_f, N m s / rad

    @property
    def a(self) -> float:
        """A = M r²/4 + I_cg r²/L² + I_0."""
        r, big_l = self.wheel_radius, self.track
        return self.mass * r**2 / 4 + self.inertia * r**2 / big_l**2 + self.wheel_inertia

    @property
    def b(self) -> float:
        """B = M r²/4 - I_cg r²/L² (negative for Table 5)."""
        r, big_l = self.wheel_radius, self.track
        return self.mass * r**2 / 4 - self.inertia * r**2 / big_l**2

    @property
    def g2(self) -> FloatArray:
        """Ḡ2 = [[A, -B], [-B, A]] / (A² - B²) (eq. 7b): wheel accelerations per torque."""
        a, b = self.a, self.b
        return np.array([[a, -b], [-b, a]]) / (a * a - b * b)

    def b_tilde_coupling(self, kp: tuple[float, float]) -> FloatArray:
        """``coupling[j, i]``: coefficient of ``s_j`` in b̃_i (under eq. 18; NOTES.md)."""
        g = self.g2
        b41, b42, b51, b52 = g[0, 0], g[0, 1], g[1, 0], g[1, 1]
        r, big_l = self.wheel_radius, self.track
        return np.array(
            [
                [kp[0] * r * (b41 + b51) / 2, kp[0] * r * (b42 + b52) / 2],
                [kp[1] * r * (b41 - b51) / big_l, kp[1] * r * (b42 - b52) / big_l],
            ]
        )

    def body_velocities(self, wheels: FloatArray) -> tuple[FloatArray, FloatArray]:
        """v = r (Ω_R + Ω_L) / 2 and ω = r (Ω_R - Ω_L) / L (eqs. 4-5)."""
        right, left = wheels[..., 0], wheels[..., 1]
        return self.wheel_radius * (right + left) / 2, self.wheel_radius * (right - left) / self.track


def dynamics(
    t: float,
    state: FloatArray,
    torque: FloatArray,
    parameters: RobotParameters,
    *,
    uncertain: bool = False,
    g2_form: Literal["matrix", "elementwise"] = "matrix",
) -> FloatArray:
    """dX/dt of the robot, optionally with the uncertainties ΔF, ΔG1, ΔG2 of eq. (23).

    ``g2_form``: ΔG2 = Ḡ2 · diag(d1, d2) (``matrix``, the default of NOTES.md) or Ḡ2 ∘ D
    element by element (``elementwise``).
    """
    x1, x2, x3, x4, x5 = (state[..., k] for k in range(5))
    p = parameters
    a, b, kf = p.a, p.b, p.friction
    det = a * a - b * b
    f1 = (-a * kf * x4 + b * kf * x5) / det
    f2 = (b * kf * x4 - a * kf * x5) / det
    g2 = p.g2
    tau_r, tau_l = torque[..., 0], torque[..., 1]
    v, w = p.body_velocities(state[..., 3:5])
    cos, sin = np.cos(x3), np.sin(x3)
    if uncertain:
        f1 = f1 * (1 + 0.02 * np.cos(10 * t) * np.sin(4 * x1) - 0.06 * np.sin(20 * x2) + 0.5 * np.sin(100 * t))
        f2 = f2 * (1 - 0.04 * x2 * np.sin(2 * t) + 0.3 * np.sin(50 * t * x4))
        d1 = 0.02 * np.cos(10 * t) - 0.06 * np.sin(20 * x3) + 0.5 * np.sin(100 * t)
        d2 = -0.04 * x4 * np.sin(0.1 * t) + 0.3 * np.cos(50 * t * x5)
        if g2_form == "matrix":  # Ḡ2 (I + diag(d1, d2)): each wheel's torque column scaled
            acc_r = g2[0, 0] * (1 + d1) * tau_r + g2[0, 1] * (1 + d2) * tau_l
            acc_l = g2[1, 0] * (1 + d1) * tau_r + g2[1, 1] * (1 + d2) * tau_l
        else:  # element by element: only the diagonal entries perturbed
            acc_r = g2[0, 0] * (1 + d1) * tau_r + g2[0, 1] * tau_l
            acc_l = g2[1, 0] * tau_r + g2[1, 1] * (1 + d2) * tau_l
        # ΔG1 multiplies Ḡ1 element by element (NOTES.md).
        dx = v * cos * (1 + 0.02 * x3 * np.sin(t) - 0.4 * np.cos(80 * t))
        dy = v * sin * (1 - 0.2 * np.cos(5 * t * x2))
        dtheta = w * (1 + 0.02 * np.sin(100 * t))
    else:
        acc_r = g2[0, 0] * tau_r + g2[0, 1] * tau_l
        acc_l = g2[1, 0] * tau_r + g2[1, 1] * tau_l
        dx, dy, dtheta = v * cos, v * sin, w
    return np.stack([dx, dy, dtheta, f1 + acc_r, f2 + acc_l], axis=-1)


def measurement_noise(t: float, state: FloatArray) -> FloatArray:
    """ΔX1, ΔX2 of eq. (23): added to the state to give what the controller measures."""
    x2, x3, x4, x5 = (state[..., k] for k in (1, 2, 3, 4))
    return np.stack(
        [
            0.08 * np.cos(5 * x3) * np.sin(20 * t),
            0.04 * np.cos(5 * x2) * np.sin(10 * x5),
            -0.04 * np.cos(5 * x2) * np.sin(80 * t),
            0.1 * np.cos(10 * t * x5) * np.sin(5 * x4),
            -0.06 * np.sin(5 * t) * np.cos(10 * x5),
        ],
        axis=-1,
    )
