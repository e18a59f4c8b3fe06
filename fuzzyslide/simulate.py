"""A fixed-step simulator for sampled controllers: RK4 plant, zero-order hold.

The plant is a callback ``f(t, x, u, params) -> dx`` (python-control's convention),
vectorized over any leading batch axes of ``x`` and ``u``.  The controller is a
callback ``controller(t, x) -> u`` or ``-> (u, signals)`` called once per sample;
``u`` is held constant over the sample (zero-order hold) while RK4 integrates the
plant with ``substeps`` steps.  Every signal is logged into arrays.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from ._typing import ArrayLike, FloatArray
from .errors import FuzzySlideError

__all__ = ["SimulationError", "SimulationResult", "metrics", "simulate"]

Plant = Callable[[float, FloatArray, FloatArray, Any], FloatArray]
Propagator = Callable[[float, FloatArray, FloatArray, float], FloatArray]
Controller = Callable[[float, FloatArray], Any]


class SimulationError(FuzzySlideError, ArithmeticError):
    """The state became non-finite; the message gives the time and the state."""


@dataclass(frozen=True)
class SimulationResult:
    """Logged signals.

    Attributes
    ----------
    t : ndarray, shape (K + 1,)
        Sample times ``0, Ts, ..., K Ts``.
    x : ndarray, shape (K + 1, ...) + state shape
        State at each sample time.
    u : ndarray, shape (K, ...) + input shape
        Input held over each sample.
    signals : dict of str to ndarray, each of shape (K, ...)
        What the controller returned besides ``u``, per sample.
    """

    t: FloatArray
    x: FloatArray
    u: FloatArray
    signals: dict[str, FloatArray]
    stopped_at: float | None = None
    """With ``on_nonfinite="stop"``: the time the state became non-finite (the logs end before it)."""


def _rk4(f: Plant, t: float, x: FloatArray, u: FloatArray, params: Any, h: float) -> FloatArray:
    k1 = f(t, x, u, params)
    k2 = f(t + 0.5 * h, x + 0.5 * h * k1, u, params)
    k3 = f(t + 0.5 * h, x + 0.5 * h * k2, u, params)
    k4 = f(t + h, x + h * k3, u, params)
    result: FloatArray = x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    return result


SMALL_STATE = 16
"""States of at most this many components are checked for finiteness in plain floats (a numpy
call costs about 2 µs, more than the rest of a sample's bookkeeping)."""


def _all_finite(x: FloatArray) -> bool:
    if x.size <= SMALL_STATE:
        return all(map(math.isfinite, x.ravel().tolist()))
    return bool(np.isfinite(x).all())


def simulate(
    plant: Plant | None,
    x0: ArrayLike,
    controller: Controller,
    *,
    duration: float,
    sample_time: float,
    substeps: int = 10,
    params: Any = None,
    input_disturbance: Callable[[float], ArrayLike] | None = None,
    progress: Callable[[int, int], None] | None = None,
    on_nonfinite: Literal["raise", "stop", "continue"] = "raise",
    propagate: Propagator | None = None,
) -> SimulationResult:
    """Simulate a sampled closed loop.

    Parameters
    ----------
    plant
        ``f(t, x, u, params) -> dx``; may be None when ``propagate`` is given.
    x0 : array_like, shape (..., n)
        Initial state (leading axes: independent plants simulated together).
    controller
        Called at each sample time with ``(t, x)``; returns ``u`` or ``(u, signals)``
        where ``signals`` maps names to values to log.
    duration, sample_time
        Horizon and controller period ``Ts``; ``round(duration / Ts)`` samples.
    substeps
        RK4 steps per sample.
    input_disturbance
        ``d(t)`` added to ``u`` inside the plant, evaluated at each RK4 step's start
        time (after the controller, e.g. after its saturation).
    progress
        Called as ``progress(k, K)`` every 1% of the samples.
    on_nonfinite
        ``"raise"`` (default): a non-finite state raises :class:`SimulationError`.
        ``"stop"``: the run ends there and the result says when (``stopped_at``), for studies
        that count divergence instead of failing on it.  ``"continue"``: for batches of
        independent plants, whose non-finite rows stay confined to themselves; the caller
        must check the logged states (they hold the NaN rows).
    propagate
        ``propagate(t, x, u, Ts) -> x(t + Ts)`` with ``u`` held: a plant-specific integrator
        used instead of the built-in RK4 substeps (for example one written for plain floats,
        which for a single small plant is many times faster than numpy).  ``plant``,
        ``substeps`` and ``input_disturbance`` are then the propagator's business, and so
        are numpy's floating-point warnings (a non-finite result is still checked here).

    Raises
    ------
    SimulationError
        If the state becomes NaN or infinite, naming the time.
    ValueError
        For a non-positive duration, sample time or substep count, or no way to advance the plant.
    """
    if propagate is None and plant is None:
        raise ValueError("simulate needs a plant callback or a propagate function")
    if propagate is not None and input_disturbance is not None:
        raise ValueError("with propagate, the propagator applies any input disturbance itself")
    if not (duration > 0 and sample_time > 0 and substeps >= 1):
        raise ValueError(
            f"expected duration > 0, sample_time > 0, substeps >= 1, but got {duration}, {sample_time}, {substeps}"
        )
    steps = round(duration / sample_time)
    h = sample_time / substeps
    x = np.array(x0, dtype=np.float64)
    xs = np.empty((steps + 1, *x.shape))
    xs[0] = x
    us: FloatArray | None = None
    logged: dict[str, FloatArray] = {}
    every = max(1, steps // 100)
    for k in range(steps):
        t = k * sample_time
        out = controller(t, x)
        u, signals = out if isinstance(out, tuple) else (out, {})
        u = np.asarray(u, dtype=np.float64)
        if us is None:
            us = np.empty((steps, *u.shape))
        us[k] = u
        for name, value in (signals or {}).items():
            value = np.asarray(value, dtype=np.float64)
            if name not in logged:
                logged[name] = np.empty((steps, *value.shape))
            logged[name][k] = value
        if propagate is not None:  # floating-point errors are the propagator's to silence
            x = np.asarray(propagate(t, x, u, sample_time), dtype=np.float64)
        else:
            assert plant is not None  # checked on entry
            with np.errstate(over="ignore", invalid="ignore"):  # checked just below, with the time
                for j in range(substeps):
                    tj = t + j * h
                    applied = u
                    if input_disturbance is not None:
                        applied = u + np.asarray(input_disturbance(tj), dtype=np.float64)
                    x = _rk4(plant, tj, x, applied, params, h)
        if on_nonfinite != "continue" and not _all_finite(x):
            if on_nonfinite == "stop":
                assert us is not None
                logs = {name: value[:k] for name, value in logged.items()}
                return SimulationResult(np.arange(k + 1) * sample_time, xs[: k + 1], us[:k], logs, t + sample_time)
            raise SimulationError(
                f"the state became non-finite at t = {t + sample_time:.6g} s (sample {k + 1} of {steps}): {x!r}"
            )
        xs[k + 1] = x
        if progress is not None and (k + 1) % every == 0:
            progress(k + 1, steps)
    assert us is not None
    return SimulationResult(np.arange(steps + 1) * sample_time, xs, us, logged)


def metrics(
    t: FloatArray, y: FloatArray, reference: float, u: FloatArray, *, band: float = 0.02
) -> Mapping[str, float]:
    """IAE, overshoot (relative to the step), settling time (into ±band of the step) and
    total variation of the control signal, for a step response ``y(t)`` towards ``reference``.

    Parameters
    ----------
    t : ndarray, shape (K + 1,)
    y : ndarray, shape (K + 1,)
    u : ndarray, shape (K,)
    """
    dt = float(t[1] - t[0])
    step = reference - float(y[0])
    error = reference - y
    iae = float(np.sum(np.abs(error[:-1])) * dt)
    overshoot = float(max(0.0, np.max((y - reference) * np.sign(step))) / abs(step)) if step else 0.0
    outside = np.flatnonzero(np.abs(error) > band * abs(step))
    settling = (
        float(t[outside[-1] + 1])
        if outside.size and outside[-1] + 1 < t.size
        else (0.0 if not outside.size else np.inf)
    )
    variation = float(np.sum(np.abs(np.diff(u, axis=0))))
    return {"iae": iae, "overshoot": overshoot, "settling_time": settling, "control_total_variation": variation}
