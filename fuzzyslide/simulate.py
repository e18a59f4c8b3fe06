"""A fixed-step simulator for sampled controllers: RK4 plant, zero-order hold.

The plant is a callback ``f(t, x, u, params) -> dx`` (python-control's convention),
vectorized over any leading batch axes of ``x`` and ``u``.  The controller is a
callback ``controller(t, x) -> u`` or ``-> (u, signals)`` called once per sample;
``u`` is held constant over the sample (zero-order hold) while RK4 integrates the
plant with ``substeps`` steps.  Every signal is logged into arrays.  A controller that
knows its sample time (``FuzzySlidingModeController(..., sample_time=Ts)``), named in
``controllers=`` or being the law itself, is checked against the simulation's.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from ._typing import ArrayLike, FloatArray
from .errors import FuzzySlideError, ParameterError

__all__ = ["SimulationError", "SimulationResult", "metrics", "simulate"]

Plant = Callable[[float, FloatArray, FloatArray, Any], FloatArray]
Propagator = Callable[[float, FloatArray, FloatArray, float], FloatArray]
Controller = Callable[[float, FloatArray], Any]


class SimulationError(FuzzySlideError, ArithmeticError):
    """The state became non-finite; the message gives the time and the state.

    Also an :class:`ArithmeticError` (and a :class:`~fuzzyslide.errors.FuzzySlideError`).

    Examples
    --------
    ``dx/dt = x²`` from ``x(0) = 1`` has the solution ``1 / (1 - t)``, which blows up at
    ``t = 1``:

    >>> try:
    ...     simulate(lambda t, x, u, p: x * x, [1.0], lambda t, x: 0.0, duration=2.0, sample_time=0.1)
    ... except SimulationError as error:
    ...     print(str(error).split(":")[0])
    the state became non-finite at t = 1.1 s (sample 11 of 20)
    """


@dataclass(frozen=True)
class SimulationResult:
    """Logged signals of a run of :func:`simulate` (which builds it).

    Parameters
    ----------
    t : ndarray, shape (K + 1,)
        Sample times ``0, Ts, ..., K Ts``.
    x : ndarray, shape (K + 1, ...) + state shape
        State at each sample time.
    u : ndarray, shape (K, ...) + input shape
        Input held over each sample.
    signals : dict of str to ndarray, each of shape (K, ...)
        What the controller returned besides ``u``, per sample.
    stopped_at : float, optional
        With ``on_nonfinite="stop"``: the time the state became non-finite (the logs
        end before it); None when the run went to the end.

    Examples
    --------
    >>> result = simulate(lambda t, x, u, p: -x + u, [0.0], lambda t, x: (1.0, {"e": 1.0 - x[0]}),
    ...                   duration=1.0, sample_time=0.1)
    >>> result.t.shape, result.x.shape, result.u.shape, result.signals["e"].shape
    ((11,), (11, 1), (10,), (10,))
    >>> print(result.stopped_at)
    None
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
    method: str = "rk4",
    rtol: float = 1e-9,
    atol: float = 1e-12,
    controllers: Sequence[Any] = (),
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
    params
        Passed to ``plant`` unchanged (python-control's ``params``).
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
    method
        How the plant is integrated between samples: ``"rk4"`` (default), ``substeps`` fixed
        RK4 steps per sample; or ``"scipy:NAME"`` with ``NAME`` any method of
        :func:`scipy.integrate.solve_ivp` (``RK45``, ``DOP853``, ``Radau``, ``BDF``, ``LSODA``),
        adaptive steps to ``rtol``/``atol`` over each sample with ``u`` held.  The implicit
        methods (``Radau``, ``BDF``) are the right tool for stiff plants, for which fixed RK4
        steps would need a very large ``substeps``.  With a scipy method ``substeps`` is
        ignored and ``input_disturbance`` is evaluated wherever the solver evaluates the plant.
    rtol, atol
        Relative and absolute tolerances of a ``scipy:`` method (ignored by ``rk4``).
    controllers
        The controllers that ``controller`` steps (the law is usually a closure, which
        ``simulate`` cannot see into): each must have a ``sample_time`` attribute, as
        :class:`~fuzzyslide.fsmc.FuzzySlidingModeController` and
        :class:`~fuzzyslide.fsmc.DecentralizedFSMC` have, and where it is not None it
        must equal ``sample_time`` (to a relative 1e-9).  The law itself is checked too
        when it has a ``sample_time`` attribute (a callable object, say).  Checked before
        the first sample.

    Returns
    -------
    SimulationResult
        ``t`` of shape (K + 1,), ``x`` of shape (K + 1,) + ``x0``'s shape, ``u`` of shape
        (K,) + the controller's output shape, each logged signal of shape (K,) + its shape.

    Raises
    ------
    SimulationError
        If the state becomes NaN or infinite, naming the time.
    ValueError
        For a non-positive duration, sample time or substep count, or no way to advance the plant.
    ParameterError
        (A :class:`ValueError`.)  If a controller's ``sample_time`` is not ``sample_time``,
        naming both, or an entry of ``controllers`` has no ``sample_time``.

    Examples
    --------
    ``dx/dt = -x + u`` from ``x(0) = 0`` with ``u = 1`` is ``x(t) = 1 - exp(-t)``; RK4
    with 10 substeps of 0.01 s per 0.1 s sample matches it to about 3e-11:

    >>> import math
    >>> result = simulate(lambda t, x, u, p: -x + u, [0.0], lambda t, x: 1.0, duration=1.0, sample_time=0.1)
    >>> round(float(result.x[-1, 0]), 9), round(1 - math.exp(-1.0), 9)
    (0.632120559, 0.632120559)

    Two plants at once (leading axis), with a proportional controller ``u = 1 - x``
    (so ``dx/dt = 1 - 2x``) and a logged signal:

    >>> result = simulate(lambda t, x, u, p: -x + u, [[0.0], [2.0]], lambda t, x: (1.0 - x, {"x": x[:, 0]}),
    ...                   duration=1.0, sample_time=0.1)
    >>> result.x.shape, result.u.shape, result.signals["x"].shape
    ((11, 2, 1), (10, 2, 1), (10, 2))

    A controller built for another sample time is refused before the first sample:

    >>> from fuzzyslide.lookup import LookupTable
    >>> from fuzzyslide.fsmc import FuzzySlidingModeController
    >>> identity = LookupTable("s", "ds", "u", np.array([-1.0, 1.0]), np.array([-1.0, 1.0]),
    ...                        np.array([[-1.0, -1.0], [1.0, 1.0]]))
    >>> fsmc = FuzzySlidingModeController(identity, kp=1.0, ki=0.0, gs=1.0, gds=0.0, gu=1.0, sample_time=0.01)
    >>> try:
    ...     simulate(lambda t, x, u, p: -x + u, [0.0], lambda t, x: fsmc.step(1.0 - x[0]), duration=1.0,
    ...              sample_time=0.1, controllers=[fsmc])
    ... except ValueError as error:
    ...     print(error)
    simulate: expected every controller's sample_time equal to sample_time=0.1 s, but controller 1 \
(FuzzySlidingModeController) has sample_time=0.01 s
    """
    solver = _checked_solver(plant, propagate, input_disturbance, method, rtol, atol, duration, sample_time, substeps)
    _check_sample_times(controller, controllers, sample_time)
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
        elif solver is not None:
            assert plant is not None  # checked on entry
            x = solver(plant, t, x, u, params, sample_time, input_disturbance)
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
                times = np.asarray(np.arange(k + 1) * sample_time, dtype=np.float64)
                return SimulationResult(times, xs[: k + 1], us[:k], logs, t + sample_time)
            raise SimulationError(
                f"the state became non-finite at t = {t + sample_time:.6g} s (sample {k + 1} of {steps}): {x!r}"
            )
        xs[k + 1] = x
        if progress is not None and (k + 1) % every == 0:
            progress(k + 1, steps)
    assert us is not None
    return SimulationResult(np.asarray(np.arange(steps + 1) * sample_time, dtype=np.float64), xs, us, logged)


def _checked_solver(
    plant: Plant | None,
    propagate: Propagator | None,
    input_disturbance: Callable[[float], ArrayLike] | None,
    method: str,
    rtol: float,
    atol: float,
    duration: float,
    sample_time: float,
    substeps: int,
) -> _Solver | None:
    """:func:`simulate`'s arguments checked, in this order; the scipy solver of ``method`` (None: RK4)."""
    if propagate is None and plant is None:
        raise ValueError("simulate needs a plant callback or a propagate function")
    if propagate is not None and input_disturbance is not None:
        raise ValueError("with propagate, the propagator applies any input disturbance itself")
    solver = _scipy_solver(method, rtol, atol) if method != "rk4" else None
    if solver is not None and propagate is not None:
        raise ValueError(f"method={method!r} integrates the plant callback; it cannot be combined with propagate")
    if not (duration > 0 and sample_time > 0 and substeps >= 1):
        raise ValueError(
            f"expected duration > 0, sample_time > 0, substeps >= 1, but got {duration}, {sample_time}, {substeps}"
        )
    return solver


def _check_sample_times(law: Controller, controllers: Sequence[Any], sample_time: float) -> None:
    """Every controller's ``sample_time`` (where not None) is ``sample_time``; the law's too, if it has one."""
    from .fsmc import SAMPLE_TIME_RTOL

    named: list[tuple[str, Any]] = []
    own = getattr(law, "sample_time", None)
    if isinstance(own, int | float) and not isinstance(own, bool):
        named.append(("the law", own))
    for k, c in enumerate(controllers):
        if not hasattr(c, "sample_time"):
            raise ParameterError(
                f"simulate: expected controllers with a sample_time attribute (None: variable steps), but "
                f"controller {k + 1} ({type(c).__name__}) has none"
            )
        if c.sample_time is not None:
            named.append((f"controller {k + 1} ({type(c).__name__})", c.sample_time))
    for who, value in named:
        if not math.isclose(float(value), sample_time, rel_tol=SAMPLE_TIME_RTOL, abs_tol=0.0):
            raise ParameterError(
                f"simulate: expected every controller's sample_time equal to sample_time={sample_time!r} s, "
                f"but {who} has sample_time={float(value)!r} s"
            )


SCIPY_METHODS = ("RK45", "RK23", "DOP853", "Radau", "BDF", "LSODA")
"""The :func:`scipy.integrate.solve_ivp` methods accepted as ``method="scipy:NAME"``."""

Disturbance = Callable[[float], ArrayLike]
_Solver = Callable[[Plant, float, FloatArray, FloatArray, Any, float, Disturbance | None], FloatArray]


def _scipy_solver(method: str, rtol: float, atol: float) -> _Solver:
    """One sample of a held input, integrated by ``scipy.integrate.solve_ivp``; checked up front."""
    prefix, _, name = method.partition(":")
    if prefix != "scipy" or name not in SCIPY_METHODS:
        raise ValueError(
            f"expected method 'rk4' or 'scipy:NAME' with NAME one of {', '.join(SCIPY_METHODS)}, but got {method!r}"
        )
    if not (rtol > 0 and atol > 0):
        raise ValueError(f"expected rtol > 0 and atol > 0, but got {rtol}, {atol}")
    from scipy.integrate import solve_ivp

    def advance(
        plant: Plant,
        t: float,
        x: FloatArray,
        u: FloatArray,
        params: Any,
        sample_time: float,
        disturbance: Disturbance | None,
    ) -> FloatArray:
        shape = x.shape

        def rhs(time: float, flat: FloatArray) -> FloatArray:
            applied = u if disturbance is None else u + np.asarray(disturbance(time), dtype=np.float64)
            return np.asarray(plant(time, flat.reshape(shape), applied, params), dtype=np.float64).ravel()

        with np.errstate(over="ignore", invalid="ignore"):  # a non-finite state is reported by the caller
            solution = solve_ivp(rhs, (t, t + sample_time), x.ravel(), method=name, rtol=rtol, atol=atol)
        if not solution.success:
            raise SimulationError(
                f"scipy's {name} failed between t = {t:.6g} s and {t + sample_time:.6g} s: {solution.message}"
            )
        end: FloatArray = solution.y[:, -1].reshape(shape)
        return end

    return advance


def metrics(
    t: FloatArray, y: FloatArray, reference: float, u: FloatArray, *, band: float = 0.02
) -> Mapping[str, float]:
    """IAE, overshoot (relative to the step), settling time (into ±band of the step) and
    total variation of the control signal, for a step response ``y(t)`` towards ``reference``.

    Parameters
    ----------
    t : ndarray, shape (K + 1,)
        Sample times, uniformly spaced.
    y : ndarray, shape (K + 1,)
        The response; the step is ``reference - y[0]``.
    reference
        The value the response steps towards.
    u : ndarray, shape (K,) or (K, ...)
        The control signal.
    band
        Settling band, relative to the step (default 2%).

    Returns
    -------
    dict of str to float
        ``iae`` (rectangle rule), ``overshoot`` (a fraction of the step),
        ``settling_time`` (the first sample time from which ``y`` stays in the band; inf
        if it leaves it at the last sample) and ``control_total_variation``.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.array([0.0, 1.0, 2.0, 3.0])
    >>> values = metrics(t, np.array([0.0, 0.5, 1.25, 1.0]), 1.0, np.array([1.0, 1.0, 0.0]))
    >>> {name: round(value, 12) for name, value in values.items()}
    {'iae': 1.75, 'overshoot': 0.25, 'settling_time': 3.0, 'control_total_variation': 1.0}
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
