"""Baseline lower-level controllers for the same NPC, robot, reference and scenarios.

Both act on the velocity errors ``(e_v, e_ω)`` and produce a force-like ``u_v`` and a
torque-like ``u_ω``, mixed into wheel torques by τ_R = (u_v + u_ω)/2, τ_L = (u_v - u_ω)/2.
The gains below come from the nominal robot's input gains: v̇ ≈ 2.46 (τ_R + τ_L) and
ω̇ ≈ 4.76 (τ_R - τ_L) for Table 5 (from Ḡ2), set for about 10 rad/s of bandwidth.
"""

from __future__ import annotations

import numpy as np

from .._typing import ArrayLike, FloatArray

__all__ = ["BoundaryLayerSMC", "PIVelocityLoop"]

MIXING = np.array([[0.5, 0.5], [0.5, -0.5]])
"""(u_v, u_ω) -> (τ_R, τ_L)."""


class PIVelocityLoop:
    """u = kp e + ki ∫e per channel; with saturation the integral stops while the torques clip."""

    def __init__(
        self,
        *,
        kp: tuple[float, float] = (4.0, 4.0),
        ki: tuple[float, float] = (20.0, 20.0),
        saturation: float | None = None,
        size: int | None = None,
    ) -> None:
        self.kp, self.ki = np.array(kp), np.array(ki)
        self.saturation = saturation
        self.integral = np.zeros(2 if size is None else (size, 2))

    def step(self, errors: ArrayLike, *, dt: float) -> FloatArray:
        e = np.asarray(errors, dtype=np.float64)
        trial = self.integral + dt * e
        torques: FloatArray = (self.kp * e + self.ki * trial) @ MIXING.T
        if self.saturation is None:
            self.integral = trial
            return torques
        clipped: FloatArray = np.clip(torques, -self.saturation, self.saturation)
        free = np.all(clipped == torques, axis=-1, keepdims=True)  # anti-windup: integrate only unsaturated
        self.integral = np.where(free, trial, self.integral)
        return clipped


class BoundaryLayerSMC:
    """Classic sliding-mode control with a boundary layer: s = e + λ ∫e, u = K sat(s / φ)."""

    def __init__(
        self,
        *,
        gain: tuple[float, float] = (4.0, 4.0),
        slope: tuple[float, float] = (2.0, 10.0),
        layer: tuple[float, float] = (0.1, 0.2),
        saturation: float | None = None,
        size: int | None = None,
    ) -> None:
        self.gain, self.slope, self.layer = np.array(gain), np.array(slope), np.array(layer)
        self.saturation = saturation
        self.integral = np.zeros(2 if size is None else (size, 2))

    def step(self, errors: ArrayLike, *, dt: float) -> FloatArray:
        e = np.asarray(errors, dtype=np.float64)
        self.integral = self.integral + dt * e
        s = e + self.slope * self.integral
        torques: FloatArray = (self.gain * np.clip(s / self.layer, -1.0, 1.0)) @ MIXING.T
        if self.saturation is not None:
            torques = np.clip(torques, -self.saturation, self.saturation)
        return torques
