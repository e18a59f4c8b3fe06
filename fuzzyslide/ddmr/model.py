"""The robot: parameters (Table 5), dynamics (2)-(8) and the uncertainties of eq. (23).

State ``X = [x, y, θ, Ω_R, Ω_L]`` (docs/paper.md); input ``U = [τ_R, τ_L]``.  All functions
work on any leading batch axes (``X`` of shape (..., 5)).
"""

from __future__ import annotations

import contextlib
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Literal, NamedTuple

import numpy as np

from .._typing import FloatArray
from .npc import REFERENCE_SPEED, REFERENCE_START

__all__ = [
    "RobotParameters",
    "RobotPlant",
    "dynamics",
    "measurement_noise",
    "measurement_noise_components",
    "time_terms",
]


@dataclass(frozen=True)
class RobotParameters:
    """Table 5 of the paper (SI units).

    The fields may also be arrays of shape (N,): N robots, simulated together (Monte-Carlo).

    Parameters
    ----------
    mass
        M, the robot's mass (kg).
    inertia
        I_cg, its moment of inertia about the centre of gravity (kg m²).
    track
        L, the distance between the wheels (m).
    wheel_radius
        r (m).
    wheel_inertia
        I_0, a wheel's moment of inertia (kg m²).
    friction
        K_f, the viscous friction of a wheel (N m s / rad).

    Examples
    --------
    >>> p = RobotParameters()
    >>> round(p.a, 12), round(p.b, 12)  # A = M r²/4 + I_cg r²/L² + I_0, B = M r²/4 - I_cg r²/L²
    (0.0140625, -0.0069375)
    >>> [v.round(12).tolist() for v in p.body_velocities(np.array([[10.0, 10.0], [10.0, -10.0]]))]
    [[0.35, 0.0], [0.0, 2.0]]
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
        """``coupling[j, i]``: coefficient of ``s_j`` in b̃_i (under eq. 18; docs/paper.md).

        Parameters
        ----------
        kp
            The surface gains ``kp`` of the (v, ω) channels.

        Returns
        -------
        ndarray, shape (2, 2)
            The argument of :func:`~fuzzyslide.fsmc.sign_of_b_tilde`.

        Examples
        --------
        >>> RobotParameters().b_tilde_coupling((100.0, 100.0)).round(6).tolist()
        [[245.614035, 245.614035], [476.190476, -476.190476]]
        """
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
        """v = r (Ω_R + Ω_L) / 2 and ω = r (Ω_R - Ω_L) / L (eqs. 4-5).

        Parameters
        ----------
        wheels : ndarray, shape (..., 2)
            Wheel speeds ``(Ω_R, Ω_L)`` (rad/s).

        Returns
        -------
        v, ω : ndarray, shape (...)
            Linear (m/s) and angular (rad/s) velocity of the robot.

        Examples
        --------
        >>> v, w = RobotParameters().body_velocities(np.array([10.0, -10.0]))  # turning on the spot
        >>> round(float(v), 12), round(float(w), 12)
        (0.0, 2.0)
        """
        right, left = wheels[..., 0], wheels[..., 1]
        return self.wheel_radius * (right + left) / 2, self.wheel_radius * (right - left) / self.track


_sin, _cos = math.sin, math.cos

TimeTerms = tuple[float, ...]
"""The factors of eq. (23) and of the reference robot that depend on time alone (see :func:`time_terms`)."""


def time_terms(t: float, *, uncertain: bool = True) -> TimeTerms:
    """The factors that depend on time alone, shared by every robot and RK4 stage at that time.

    They are computed once per time point.

    Parameters
    ----------
    t
        The time (s).
    uncertain
        Whether the factors of eq. (23) follow the reference's velocity.

    Returns
    -------
    tuple of float
        ``(v_r cos θ_r, v_r sin θ_r)``, followed with ``uncertain`` by, in the notation of
        eq. (23): ``50 t, 5 t, 0.02 cos 10t, 1 + 0.5 sin 100t, 0.04 sin 2t, 0.04 sin 0.1t,
        0.02 sin t, 1 - 0.4 cos 80t, 1 + 0.02 sin 100t`` (eleven in all).

    Examples
    --------
    At ``t = 0`` the reference heads at θ_r = π/3 with v_r = 0.8 m/s:

    >>> [round(v, 12) for v in time_terms(0.0, uncertain=False)]  # 0.8 cos(π/3), 0.8 sin(π/3)
    [0.4, 0.692820323028]
    >>> len(time_terms(0.0))
    11
    """
    sin, cos = _sin, _cos  # local names: ten calls per RK4 stage time
    theta_r = REFERENCE_START[2] + 0.8 * sin(t)  # θ_r(t) = π/3 + 0.8 sin t
    reference = (REFERENCE_SPEED * cos(theta_r), REFERENCE_SPEED * sin(theta_r))
    if not uncertain:
        return reference
    sin100 = sin(100 * t)
    return (
        *reference,
        50 * t,
        5 * t,
        0.02 * cos(10 * t),
        1 + 0.5 * sin100,
        0.04 * sin(2 * t),
        0.04 * sin(0.1 * t),
        0.02 * sin(t),
        1 - 0.4 * cos(80 * t),
        1 + 0.02 * sin100,
    )


class _Constants(NamedTuple):
    """The model's coefficients (floats, or arrays of shape (N,) for N robots)."""

    f_own: Any  # -A K_f / det: a wheel's friction on its own acceleration
    f_other: Any  # B K_f / det: on the other wheel's
    g00: Any
    g01: Any
    g10: Any
    g11: Any
    half_r: Any  # r / 2
    r_over_l: Any  # r / L


def _constants(p: RobotParameters) -> _Constants:
    a, b, kf = p.a, p.b, p.friction
    det = a * a - b * b
    return _Constants(
        -a * kf / det, b * kf / det, a / det, -b / det, -b / det, a / det, p.wheel_radius / 2, p.wheel_radius / p.track
    )


Rates = Callable[[TimeTerms, Any, Any, Any, Any, Any, Any, Any], tuple[Any, Any, Any, Any, Any]]
"""``rates(time_terms, x, y, θ, Ω_R, Ω_L, τ_R, τ_L) -> (ẋ, ẏ, θ̇, Ω̇_R, Ω̇_L)``."""


def _rates_function(
    c: _Constants, uncertain: bool, matrix_g2: bool, sin: Callable[[Any], Any], cos: Callable[[Any], Any]
) -> Rates:
    """The right-hand side, component by component: the same code for floats (``math``) and
    arrays (``numpy``).  The coefficients and options are bound once: an RK4 step calls it four
    times, and passing and unpacking them on every call cost a few percent of a run."""
    f_own, f_other, g00, g01, g10, g11, half_r, r_over_l = c

    def rates(
        tt: TimeTerms, x1: Any, x2: Any, x3: Any, x4: Any, x5: Any, tau_r: Any, tau_l: Any
    ) -> tuple[Any, Any, Any, Any, Any]:
        f1 = f_own * x4 + f_other * x5
        f2 = f_other * x4 + f_own * x5
        v = half_r * (x4 + x5)
        w = r_over_l * (x4 - x5)
        if not uncertain:
            return v * cos(x3), v * sin(x3), w, f1 + g00 * tau_r + g01 * tau_l, f2 + g10 * tau_r + g11 * tau_l
        _, _, t50, t5, a10, b100, a2, a01, a1, b80, c100 = tt
        f1 = f1 * (a10 * sin(4 * x1) - 0.06 * sin(20 * x2) + b100)
        f2 = f2 * (1 - a2 * x2 + 0.3 * sin(t50 * x4))
        d1 = a10 - 0.06 * sin(20 * x3) + b100
        d2 = 1 - a01 * x4 + 0.3 * cos(t50 * x5)
        if matrix_g2:  # Ḡ2 (I + diag(d1, d2)): each wheel's torque column scaled
            acc_r = g00 * d1 * tau_r + g01 * d2 * tau_l
            acc_l = g10 * d1 * tau_r + g11 * d2 * tau_l
        else:  # element by element: only the diagonal entries perturbed
            acc_r = g00 * d1 * tau_r + g01 * tau_l
            acc_l = g10 * tau_r + g11 * d2 * tau_l
        # ΔG1 multiplies Ḡ1 element by element (docs/paper.md).
        return (
            v * cos(x3) * (a1 * x3 + b80),
            v * sin(x3) * (1 - 0.2 * cos(t5 * x2)),
            w * c100,
            f1 + acc_r,
            f2 + acc_l,
        )

    return rates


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

    Parameters
    ----------
    t
        The time (s); only the uncertainties depend on it.
    state : ndarray, shape (..., 5)
        ``[x, y, θ, Ω_R, Ω_L]``.
    torque : ndarray, shape (..., 2)
        ``[τ_R, τ_L]`` (N m).
    parameters
        The robot(s).
    uncertain
        Include the uncertainties of eq. (23).
    g2_form
        ΔG2 = Ḡ2 · diag(d1, d2) (``matrix``, the default of docs/paper.md) or Ḡ2 ∘ D
        element by element (``elementwise``).

    Returns
    -------
    ndarray, shape (..., 5)

    Raises
    ------
    ValueError
        For an unknown ``g2_form``.

    Examples
    --------
    Both wheels at 10 rad/s and no torque: the robot moves ahead at ``v = r Ω = 0.35``
    m/s, and friction alone slows the wheels, ``Ω̇ = -K_f Ω / (A + B)``:

    >>> state = np.array([0.0, 0.0, 0.0, 10.0, 10.0])
    >>> dynamics(0.0, state, np.zeros(2), RobotParameters()).round(6).tolist()
    [0.35, 0.0, 0.0, -10.105263, -10.105263]
    >>> dynamics(0.0, state, np.zeros(2), RobotParameters(), uncertain=True).round(6).tolist()  # ΔG1: x 0.6
    [0.21, 0.0, 0.0, -10.105263, -10.105263]
    """
    _check_g2_form(g2_form)
    x = np.asarray(state, dtype=np.float64)
    u = np.asarray(torque, dtype=np.float64)
    rates = _rates_function(_constants(parameters), uncertain, g2_form == "matrix", np.sin, np.cos)(
        time_terms(t, uncertain=uncertain),
        x[..., 0],
        x[..., 1],
        x[..., 2],
        x[..., 3],
        x[..., 4],
        u[..., 0],
        u[..., 1],
    )
    return np.stack(np.broadcast_arrays(*rates), axis=-1)


def _check_g2_form(g2_form: str) -> None:
    if g2_form not in ("matrix", "elementwise"):
        raise ValueError(f"g2_form must be 'matrix' or 'elementwise', but got {g2_form!r}")


class RobotPlant:
    """The robot and the reference robot's position, advanced over one held sample by RK4.

    The state has seven components ``[x, y, θ, Ω_R, Ω_L, x_r, y_r]`` (shape (7,) for one robot,
    (N, 7) for N robots with array parameters).  One robot runs in plain Python floats, N robots
    as arrays of shape (N,) per component; both run the same right-hand side (:func:`dynamics`
    without the stacking), and the factors that depend on time alone are computed once per RK4
    stage time.  This is :func:`fuzzyslide.simulate.simulate`'s ``propagate`` hook.

    Parameters
    ----------
    parameters
        The true robot(s).
    uncertain, g2_form
        As :func:`dynamics`.
    disturbance
        ``d(t)``, added to both wheels' torques at each RK4 step's start time (after any
        saturation); None for none.
    substeps
        RK4 steps per sample.

    Raises
    ------
    ValueError
        For an unknown ``g2_form`` or fewer than one substep.

    Examples
    --------
    The robot at rest with no torque stays put, while the reference robot moves
    ahead at 0.8 m/s, heading π/3 (0.4 m/s along x):

    >>> plant = RobotPlant(RobotParameters())
    >>> start = np.array([-1.0, -2.0, 0.0, 0.0, 0.0, 0.5, -2.5])
    >>> plant.propagate(0.0, start, np.zeros(2), 1e-3).round(6).tolist()
    [-1.0, -2.0, 0.0, 0.0, 0.0, 0.5004, -2.499307]
    """

    def __init__(
        self,
        parameters: RobotParameters,
        *,
        uncertain: bool = False,
        g2_form: Literal["matrix", "elementwise"] = "matrix",
        disturbance: Callable[[float], float] | None = None,
        substeps: int = 10,
    ) -> None:
        _check_g2_form(g2_form)
        if substeps < 1:
            raise ValueError(f"substeps must be at least 1, but got {substeps}")
        self.parameters = parameters
        self.uncertain = uncertain
        self.matrix_g2 = g2_form == "matrix"
        self.disturbance = disturbance
        self.substeps = substeps
        constants = _constants(parameters)
        self._scalar_rates = _rates_function(constants, uncertain, self.matrix_g2, math.sin, math.cos)
        self._array_rates = _rates_function(constants, uncertain, self.matrix_g2, np.sin, np.cos)

    def propagate(self, t: float, state: FloatArray, torque: FloatArray, sample_time: float) -> FloatArray:
        """The state at ``t + sample_time`` with ``torque`` held; shapes (7,) or (N, 7), (2,) or (N, 2).

        Parameters
        ----------
        t
            The sample's start time (s).
        state : ndarray, shape (7,) or (N, 7)
            ``[x, y, θ, Ω_R, Ω_L, x_r, y_r]`` per robot.
        torque : ndarray, shape (2,) or (N, 2)
            ``[τ_R, τ_L]`` per robot, held over the sample.
        sample_time
            The sample's length (s), integrated in ``substeps`` RK4 steps.

        Returns
        -------
        ndarray, shape (7,) or (N, 7)
            One robot that diverges (a float overflows) gives all NaN.

        Examples
        --------
        >>> plant = RobotPlant(RobotParameters())
        >>> start = np.tile([-1.0, -2.0, 0.0, 0.0, 0.0, 0.5, -2.5], (3, 1))  # three robots
        >>> plant.propagate(0.0, start, np.zeros((3, 2)), 1e-3).shape
        (3, 7)
        """
        scalar = state.ndim == 1
        x1: Any
        tau_r: Any
        tau_l: Any
        if scalar:
            x1, x2, x3, x4, x5, xr, yr = state.tolist()
            tau_r, tau_l = torque.tolist()
            rates = self._scalar_rates
        else:
            x1, x2, x3, x4, x5, xr, yr = (state[..., k] for k in range(7))
            tau_r, tau_l = torque[..., 0], torque[..., 1]
            rates = self._array_rates
        h = sample_time / self.substeps
        half, sixth = 0.5 * h, h / 6.0
        uncertain, disturbance = self.uncertain, self.disturbance
        # Floats raise on overflow (caught below); arrays of robots carry NaN rows, quietly.
        with contextlib.nullcontext() if scalar else np.errstate(over="ignore", invalid="ignore"):
            try:
                start = time_terms(t, uncertain=uncertain)
                for j in range(self.substeps):
                    middle = time_terms(t + j * h + half, uncertain=uncertain)
                    end = time_terms(t + (j + 1) * h, uncertain=uncertain)
                    d = 0.0 if disturbance is None else disturbance(t + j * h)
                    ar, al = tau_r + d, tau_l + d
                    a1, a2, a3, a4, a5 = rates(start, x1, x2, x3, x4, x5, ar, al)
                    b1, b2, b3, b4, b5 = rates(
                        middle, x1 + half * a1, x2 + half * a2, x3 + half * a3, x4 + half * a4, x5 + half * a5, ar, al
                    )
                    c1, c2, c3, c4, c5 = rates(
                        middle, x1 + half * b1, x2 + half * b2, x3 + half * b3, x4 + half * b4, x5 + half * b5, ar, al
                    )
                    d1, d2, d3, d4, d5 = rates(
                        end, x1 + h * c1, x2 + h * c2, x3 + h * c3, x4 + h * c4, x5 + h * c5, ar, al
                    )
                    x1 = x1 + sixth * (a1 + 2.0 * (b1 + c1) + d1)
                    x2 = x2 + sixth * (a2 + 2.0 * (b2 + c2) + d2)
                    x3 = x3 + sixth * (a3 + 2.0 * (b3 + c3) + d3)
                    x4 = x4 + sixth * (a4 + 2.0 * (b4 + c4) + d4)
                    x5 = x5 + sixth * (a5 + 2.0 * (b5 + c5) + d5)
                    # The reference's rates depend on time alone: RK4 reduces to Simpson's rule.
                    xr = xr + sixth * (start[0] + 4.0 * middle[0] + end[0])
                    yr = yr + sixth * (start[1] + 4.0 * middle[1] + end[1])
                    start = end
            except (ValueError, OverflowError):  # math.sin(inf) and the like: the one robot diverged
                return np.full(7, math.nan)
        if scalar:
            return np.array([x1, x2, x3, x4, x5, xr, yr])
        return np.stack(np.broadcast_arrays(x1, x2, x3, x4, x5, xr, yr), axis=-1)


def measurement_noise(t: float, state: FloatArray) -> FloatArray:
    """ΔX1, ΔX2 of eq. (23): added to the state to give what the controller measures.

    Parameters
    ----------
    t
        The time (s).
    state : ndarray, shape (..., 5) (or more components; the first five are used)
        The true state ``[x, y, θ, Ω_R, Ω_L, ...]``.

    Returns
    -------
    ndarray, shape (..., 5)

    Examples
    --------
    At the origin at rest, at ``t = 0.1``:
    ``(0.08 sin 2, 0, -0.04 sin 8, 0, -0.06 sin 0.5)``:

    >>> measurement_noise(0.1, np.zeros(5)).round(6).tolist()
    [0.072744, 0.0, -0.039574, 0.0, -0.028766]
    """
    x = np.asarray(state, dtype=np.float64)
    return np.stack(
        measurement_noise_components(t, x[..., 1], x[..., 2], x[..., 3], x[..., 4], np.sin, np.cos), axis=-1
    )


def measurement_noise_components(
    t: float, x2: Any, x3: Any, x4: Any, x5: Any, sin: Callable[[Any], Any], cos: Callable[[Any], Any]
) -> tuple[Any, Any, Any, Any, Any]:
    """ΔX1, ΔX2 of eq. (23) component by component: :func:`measurement_noise` without arrays.

    The simulation's control law calls this at every sample with plain floats and
    :mod:`math` for one robot (much faster than numpy on scalars), with arrays of shape (N,)
    and numpy for N robots.

    Parameters
    ----------
    t
        The time (s).
    x2, x3, x4, x5
        The true state's y, θ, Ω_R and Ω_L (floats, or arrays of one shape); x does not enter.
    sin, cos
        :func:`math.sin` and :func:`math.cos` for floats, :func:`numpy.sin` and
        :func:`numpy.cos` for arrays.

    Returns
    -------
    tuple of five floats or arrays
        The noise on ``(x, y, θ, Ω_R, Ω_L)``.

    Examples
    --------
    The same numbers as :func:`measurement_noise`, at the origin at rest at ``t = 0.1``:

    >>> import math
    >>> [round(n, 6) for n in measurement_noise_components(0.1, 0.0, 0.0, 0.0, 0.0, math.sin, math.cos)]
    [0.072744, 0.0, -0.039574, 0.0, -0.028766]
    """
    return (
        0.08 * cos(5 * x3) * math.sin(20 * t),
        0.04 * cos(5 * x2) * sin(10 * x5),
        -0.04 * cos(5 * x2) * math.sin(80 * t),
        0.1 * cos(10 * t * x5) * sin(5 * x4),
        -0.06 * math.sin(5 * t) * cos(10 * x5),
    )
