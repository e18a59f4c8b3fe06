"""A plant-agnostic fuzzy sliding-mode controller (FSMC), after the HDFSMC paper (eqs. 14-18).

Per sample, with tracking error ``e``::

    I  <- I + Ts e                       (integral, rectangle rule)
    s   = kp e + ki I                    (PI sliding surface, eqs. 14-15)
    ds  = (s - s_prev) / Ts              (Remark 2), or that difference low-pass filtered
    s̄   = clip(gs s, universe),  ds̄ = clip(gds ds, universe)
    ū   = F(s̄, ds̄)                       (a fuzzy system or a lookup table)
    u   = clip(gu ū, ±saturation)

One controller object steps one instance (scalars) or ``N`` independent instances
at once (arrays of shape ``(N,)``), with no Python loop over instances.  Its parameters
are checked when it is built; at each sample, ``Ts`` must be finite and > 0, and a
non-finite error is held by default (``on_nonfinite``: the last output again, the state
untouched), instance by instance.  A controller built with ``sample_time=Ts`` refuses
any other ``dt`` (None, the default: variable steps, ``dt`` given at every sample).
Its memory is a state vector (:attr:`FuzzySlidingModeController.state`,
:meth:`~FuzzySlidingModeController.set_state`), and
:meth:`~FuzzySlidingModeController.equivalent_pid` gives its small-signal PID gains
around the origin, from the map's slopes there.
:class:`DecentralizedFSMC` runs several channels and combines their outputs into
actuator commands with a mapping (eq. 18); :func:`sign_of_b_tilde`,
:func:`decoupled` and :func:`literal_eq18` are the mappings discussed in the documentation's page
on the paper.
"""

from __future__ import annotations

import math
import numbers
import os
import tomllib
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np

from ._io import read_input_text
from ._typing import ArrayLike, FloatArray
from .engine import MamdaniSystem
from .errors import EvaluationError, FuzzySlideError, ParameterError, RuleBaseError
from .lookup import LookupTable, compile_lookup
from .maps import FuzzyMap

__all__ = [
    "DecentralizedFSMC",
    "EquivalentPID",
    "FuzzySlidingModeController",
    "SlidingSurface",
    "decoupled",
    "literal_eq18",
    "sign_of_b_tilde",
]

Derivative = Literal["difference", "filtered"]
NonFinitePolicy = Literal["hold", "raise", "propagate"]
"""What a controller does with a non-finite error sample (or output); see :class:`FuzzySlidingModeController`."""

_POLICIES = ("hold", "raise", "propagate")
_INF = math.inf


def _number_problem(name: str, value: object, condition: str = "finite") -> str | None:
    """None if ``value`` is a real number meeting ``condition`` (``"finite"``, ``"> 0"`` or
    ``">= 0"``, finite in every case), else what was expected and what was found."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        return f"expected {name} a real number, but got {name}={value!r} ({type(value).__name__})"
    number: Any = value  # a numbers.Real, which mypy cannot compare
    try:
        x = float(number)
    except OverflowError:  # an integer beyond the floats
        x = math.inf if number > 0 else -math.inf
    if math.isfinite(x) and (condition == "finite" or (x > 0.0 if condition == "> 0" else x >= 0.0)):
        return None
    wanted = "finite" if condition == "finite" else f"{condition} (finite)"
    return f"expected {name} {wanted}, but got {name}={x!r}"


def _raise_problems(owner: str, problems: list[str | None]) -> None:
    """One :class:`ParameterError` listing every problem found (None entries are no problem)."""
    found = [p for p in problems if p is not None]
    if found:
        raise ParameterError(f"{owner}: " + "; ".join(found))


def _surface_problems(
    kp: object,
    ki: object,
    derivative: object,
    time_constant: object,
    error_filter: object,
    size: object,
    on_nonfinite: object,
) -> list[str | None]:
    """The problems of :class:`SlidingSurface`'s parameters (shared with the controller)."""
    problems = [_number_problem("kp", kp), _number_problem("ki", ki)]
    if problems == [None, None]:
        kp_, ki_ = float(kp), float(ki)  # type: ignore[arg-type]  # checked: real numbers
        if kp_ * ki_ < 0.0:
            problems.append(
                f"expected kp and ki of the same sign (s = 0 is then the stable error dynamics "
                f"kp de/dt + ki e = 0), but got kp={kp_!r}, ki={ki_!r}"
            )
        elif kp_ == 0.0 and ki_ == 0.0:
            problems.append("expected kp or ki nonzero (else s = 0 always), but got kp=0.0, ki=0.0")
    if derivative not in ("difference", "filtered"):
        problems.append(f"expected derivative 'difference' or 'filtered', but got derivative={derivative!r}")
    elif derivative == "filtered":
        problem = _number_problem("time_constant", time_constant, "> 0")
        problems.append(
            None if problem is None else problem.replace(" (finite)", " (finite) with derivative='filtered'")
        )
    elif time_constant != 0:
        problems.append(
            f"expected time_constant = 0 with derivative='difference' (it is the time constant of a "
            f"'filtered' derivative), but got time_constant={time_constant!r}"
        )
    problems.append(_number_problem("error_filter", error_filter, ">= 0"))
    if size is not None and (isinstance(size, bool) or not isinstance(size, numbers.Integral) or size < 1):
        problems.append(f"expected size None (one instance) or an integer >= 1, but got size={size!r}")
    problems.append(_policy_problem(on_nonfinite))
    return problems


def _policy_problem(on_nonfinite: object) -> str | None:
    if on_nonfinite in _POLICIES:
        return None
    return f"expected on_nonfinite one of 'hold', 'raise', 'propagate', but got on_nonfinite={on_nonfinite!r}"


def _grid_problem(grid: object) -> str | None:
    """None if ``grid`` is an integer >= 2 or a pair of them (a list, as TOML gives it, too)."""

    def count(n: object) -> bool:
        return type(n) is not bool and isinstance(n, numbers.Integral) and int(n) >= 2

    if count(grid) or (isinstance(grid, list | tuple) and len(grid) == 2 and all(count(n) for n in grid)):
        return None
    return f"expected lookup_grid an integer >= 2 or a pair (rows, columns) of them, but got lookup_grid={grid!r}"


def _table_problem(table: LookupTable, *, compiled: bool = False) -> str | None:
    """None if the table's values are finite, else where the first non-finite one is."""
    values = table.values
    bad = ~np.isfinite(values)
    if not bad.any():
        return None
    i, j = (int(k) for k in np.argwhere(bad)[0])
    what = "the lookup table compiled from fuzzy_map" if compiled else "fuzzy_map"
    return (
        f"expected finite values in {what}, but it has {int(bad.sum())} non-finite, the first "
        f"{float(values[i, j])!r} at {table.row_input}={float(table.row_breakpoints[i])!r}, "
        f"{table.column_input}={float(table.column_breakpoints[j])!r} (NaN: no rule of the rule base fires there?)"
    )


def _dt_error(dt: object) -> ParameterError:
    """The error for a ``dt`` that is not ``0 < dt < inf`` (the per-sample check is the caller's)."""
    shown = repr(float(dt)) if isinstance(dt, float) else repr(dt)  # np.float64(0.0) shown as 0.0
    return ParameterError(f"expected dt > 0 (finite, the sample time in s), but got dt={shown}")


def _not_finite_error(what: str, sample: int, values: Any) -> EvaluationError:
    """``what`` is not finite at ``sample`` (1-based since the reset): its value, or for arrays
    the instances (0-based) and their values."""
    if isinstance(values, np.ndarray):
        where = np.flatnonzero(~np.isfinite(values)).tolist()
        shown = ", ".join(f"instance {i} ({float(values[i])!r})" for i in where[:5])
        more = f" and {len(where) - 5} more" if len(where) > 5 else ""
        return EvaluationError(f"{what} at sample {sample} is not finite for {shown}{more} (on_nonfinite='raise')")
    return EvaluationError(f"{what} at sample {sample} is not finite: {float(values)!r} (on_nonfinite='raise')")


class SlidingSurface:
    """PI sliding surface ``s = kp e + ki ∫e`` and its sampled derivative.

    Parameters
    ----------
    kp, ki
        Gains (eqs. 14-15): finite, not both zero and not of opposite signs (``s = 0`` is
        then the stable error dynamics ``kp ė + ki e = 0``).  The paper's are positive; a
        negative pair reverses the surface, for a plant whose input gain is negative.
    derivative
        ``"difference"``: ``(s_k - s_{k-1}) / Ts`` (Remark 2; 0 at the first sample).
        ``"filtered"``: that difference through a first-order low-pass with
        ``time_constant`` (backward Euler), the usual cure for chattering.
    time_constant
        Filter time constant (s): finite and > 0 with ``"filtered"``; 0 (the default) with
        ``"difference"``, which has no filter.
    error_filter
        Time constant (s, finite, >= 0) of a first-order low-pass (backward Euler) on the
        error before it enters the surface; 0 (default): none.  It keeps sample-rate
        measurement noise out of ``s`` and hence out of the control, at the price of that
        much lag.  The filter starts at the first error (no start-up transient).
    size
        ``None`` for one surface (scalars), an integer ``N >= 1`` for N independent
        surfaces (arrays of shape (N,)).
    on_nonfinite : {"hold", "raise", "propagate"}
        What a non-finite error sample (NaN, ±inf) does, per instance for arrays.
        ``"hold"`` (default): nothing moves (the integral, the previous surface value,
        the derivative and the filters stay as they were) and :meth:`update` returns the
        previous ``(s, ds)`` (0 before any); :attr:`held` says so.  ``"raise"``: an
        :class:`~fuzzyslide.errors.EvaluationError` naming the sample (and the
        instances), the state untouched.  ``"propagate"``: the sample enters the
        recurrences, so ``s`` is NaN from then on (the integral keeps it) until
        :meth:`reset`.

    Attributes
    ----------
    integral, s, ds, filtered_error
        The state: ``∫e``, the latest surface value and derivative, the filtered error.
    held : bool or ndarray of bool, shape (N,)
        Whether the latest sample was held (its error not finite, under ``"hold"``).
    held_count : int or ndarray of int, shape (N,)
        Samples held since the last :meth:`reset`.
    samples : int
        Samples taken since the last :meth:`reset` (held ones included).

    Raises
    ------
    ParameterError
        Listing every parameter that is not as described above (its name, what was
        expected and what was found).

    Examples
    --------
    With ``kp = 2``, ``ki = 1`` and ``Ts = 0.1``, a constant error of 0.5 gives
    ``s = 2 (0.5) + 0.05 = 1.05`` at the first sample (derivative 0), then
    ``s = 1.1`` and ``ds = (1.1 - 1.05) / 0.1 = 0.5``:

    >>> surface = SlidingSurface(2.0, 1.0)
    >>> surface.update(0.5, 0.1)
    (1.05, 0.0)
    >>> [round(v, 12) for v in surface.update(0.5, 0.1)]
    [1.1, 0.5]

    A NaN error is held (the default): the state stays, the previous values come back:

    >>> [round(v, 12) for v in surface.update(float("nan"), 0.1)], surface.held, surface.held_count
    ([1.1, 0.5], True, 1)
    >>> SlidingSurface(float("nan"), 1.0)
    Traceback (most recent call last):
        ...
    fuzzyslide.errors.ParameterError: SlidingSurface: expected kp finite, but got kp=nan
    """

    def __init__(
        self,
        kp: float,
        ki: float,
        *,
        derivative: Derivative = "difference",
        time_constant: float = 0.0,
        error_filter: float = 0.0,
        size: int | None = None,
        on_nonfinite: NonFinitePolicy = "hold",
    ) -> None:
        problems = _surface_problems(kp, ki, derivative, time_constant, error_filter, size, on_nonfinite)
        _raise_problems("SlidingSurface", problems)
        self.kp, self.ki = float(kp), float(ki)
        self.derivative = derivative
        self.time_constant = float(time_constant)
        self.error_filter = float(error_filter)
        self.size = None if size is None else int(size)
        self._policy: NonFinitePolicy = on_nonfinite
        if self.size is not None:
            self._not_held = np.zeros(self.size, dtype=bool)
            self._not_held.setflags(write=False)  # shared by every sample that holds nothing
        self.reset()

    @property
    def on_nonfinite(self) -> NonFinitePolicy:
        """The non-finite policy (settable; see the class's ``on_nonfinite``)."""
        return self._policy

    @on_nonfinite.setter
    def on_nonfinite(self, value: NonFinitePolicy) -> None:
        _raise_problems("SlidingSurface", [_policy_problem(value)])
        self._policy = value

    def _zeros(self) -> Any:
        return 0.0 if self.size is None else np.zeros(self.size)

    def reset(self) -> None:
        """Zero the integral, the previous surface value, the filter state and the hold counts.

        Examples
        --------
        >>> surface = SlidingSurface(2.0, 1.0)
        >>> _ = surface.update(0.5, 0.1)
        >>> surface.reset()
        >>> surface.integral, surface.s, surface.samples
        (0.0, 0.0, 0)
        """
        self.integral = self._zeros()
        self.s = self._zeros()
        self.ds = self._zeros()
        self.filtered_error = self._zeros()
        self.samples = 0
        self._started = False  # scalars: a first sample was taken
        if self.size is None:
            self.held: Any = False
            self.held_count: Any = 0
        else:
            self.held = self._not_held
            self.held_count = np.zeros(self.size, dtype=np.int64)
            self._begun: Any = np.zeros(self.size, dtype=bool)  # arrays: None once every instance has begun

    def update(self, error: ArrayLike, dt: float) -> tuple[Any, Any]:
        """Advance one sample; returns ``(s, ds)``: floats for a scalar error, else arrays.

        Parameters
        ----------
        error : float or array_like, shape (N,)
            The tracking error(s) at this sample: a real scalar for ``size=None``; shape
            (N,), or a scalar for all N, for ``size=N``.
        dt
            The sample time ``Ts`` (s): finite and > 0.

        Returns
        -------
        s, ds : float or ndarray, shape (N,)
            The surface and its sampled derivative (for a held instance, the previous ones).

        Raises
        ------
        ParameterError
            If ``dt`` is not finite and > 0 (checked at every sample).
        EvaluationError
            If the error has the wrong shape or is not real, or, under
            ``on_nonfinite="raise"``, is not finite (the message names the sample and the
            instances); the state is then untouched.

        Examples
        --------
        >>> surface = SlidingSurface(2.0, 1.0, size=2)
        >>> [a.tolist() for a in surface.update([0.5, -1.0], 0.1)]
        [[1.05, -2.1], [0.0, 0.0]]
        >>> [a.round(12).tolist() for a in surface.update([np.nan, -1.0], 0.1)], surface.held.tolist()  # one held
        ([[1.05, -2.2], [0.0, -1.0]], [True, False])
        >>> surface.update([0.5, -1.0], 0.0)
        Traceback (most recent call last):
            ...
        fuzzyslide.errors.ParameterError: expected dt > 0 (finite, the sample time in s), but got dt=0.0
        """
        try:
            valid = 0.0 < dt < _INF  # NaN fails both; one chained test in plain floats
        except TypeError:
            valid = False
        if not valid:
            raise _dt_error(dt)
        e: Any = error
        if type(e) is not float or self.size is not None:
            e = self._error(e)
        if type(e) is not float:
            return self._update_arrays(e, dt)
        if e - e != 0.0:  # NaN or ±inf (inf - inf is NaN)
            if self._policy == "hold":
                self.samples += 1
                self.held = True
                self.held_count += 1
                return self.s, self.ds
            if self._policy == "raise":
                raise _not_finite_error("the error", self.samples + 1, e)
        self.samples += 1
        self.held = False
        if self.error_filter > 0:
            if self._started:
                e = self.filtered_error + (dt / (self.error_filter + dt)) * (e - self.filtered_error)
            self.filtered_error = e
        self.integral = self.integral + dt * e
        s = self.kp * e + self.ki * self.integral
        raw = (s - self.s) / dt if self._started else 0.0
        if self.derivative == "filtered" and self._started:
            alpha = dt / (self.time_constant + dt)
            ds = self.ds + alpha * (raw - self.ds)
        else:
            ds = raw
        self.s, self.ds, self._started = s, ds, True
        return s, ds

    def _error(self, error: ArrayLike) -> Any:
        """The error as a float (``size=None``) or an array of shape (N,), checked."""
        given: object = error
        if self.size is None and isinstance(given, float):  # np.float64, say: a float already
            return float(given)
        e = np.asarray(error)
        if e.dtype.kind not in "fiu":
            raise EvaluationError(f"expected a real error, but got {error!r} (dtype {e.dtype})")
        e = e.astype(np.float64, copy=False)
        if self.size is None:
            if e.ndim != 0:
                raise EvaluationError(f"expected a scalar error (size=None: one instance), but got shape {e.shape}")
            return float(e)
        if e.shape == (self.size,):
            return e
        if e.ndim == 0:
            return np.full(self.size, float(e))
        raise EvaluationError(
            f"expected an error of shape ({self.size},) or a scalar (size={self.size}), but got shape {e.shape}"
        )

    def _update_arrays(self, e: FloatArray, dt: float) -> tuple[FloatArray, FloatArray]:
        """:meth:`update` for N instances: the non-finite ones are held (or raise) one by one."""
        bad: Any = None
        if self._policy != "propagate":
            finite = np.isfinite(e)
            if not finite.all():
                if self._policy == "raise":
                    raise _not_finite_error("the error", self.samples + 1, e)
                bad = ~finite
                e = np.where(finite, e, 0.0)  # a stand-in: the held instances' state is put back below
        self.samples += 1
        before = (self.integral, self.s, self.ds, self.filtered_error)
        begun = self._begun
        if self._policy == "propagate":
            with np.errstate(all="ignore"):  # ±inf gives inf - inf = NaN: as documented, and as floats do, silently
                s, ds = self._advance(e, dt, begun)
        else:  # finite errors only (the others stood in for): no errstate's 2 µs a sample
            s, ds = self._advance(e, dt, begun)
        if bad is None:
            self.held = self._not_held
            self._begun = None
            return s, ds
        integral, s_before, ds_before, filtered_before = before
        self.integral = np.where(bad, integral, self.integral)
        self.s = s = np.where(bad, s_before, s)
        self.ds = ds = np.where(bad, ds_before, ds)
        self.filtered_error = np.where(bad, filtered_before, self.filtered_error)
        self.held = bad
        self.held_count = self.held_count + bad
        if begun is not None:
            begun = begun | ~bad
            self._begun = None if begun.all() else begun
        return s, ds

    def _advance(self, e: FloatArray, dt: float, begun: Any) -> tuple[FloatArray, FloatArray]:
        """The recurrences for arrays; ``begun``: None once every instance has taken a sample,
        else which have (the others start here: the filter at ``e``, the derivative at 0)."""
        if self.error_filter > 0:
            step = self.filtered_error + (dt / (self.error_filter + dt)) * (e - self.filtered_error)
            e = step if begun is None else np.where(begun, step, e)
            self.filtered_error = e
        self.integral = self.integral + dt * e
        s = self.kp * e + self.ki * self.integral
        raw = (s - self.s) / dt
        if begun is not None:
            raw = np.where(begun, raw, 0.0)
        if self.derivative == "filtered":
            ds = self.ds + (dt / (self.time_constant + dt)) * (raw - self.ds)
            if begun is not None:
                ds = np.where(begun, ds, raw)
        else:
            ds = raw
        self.s, self.ds = s, ds
        return s, ds


@dataclass(frozen=True)
class EquivalentPID:
    """The small-signal PID of a :class:`FuzzySlidingModeController` around the origin.

    Built by :meth:`FuzzySlidingModeController.equivalent_pid`.  With the map's slopes at
    the origin ``F_s = ∂ū/∂s̄`` and ``F_ds = ∂ū/∂ds̄``, the controller's law
    ``u = gu F(gs s, gds ds)``, ``s = kp e + ki ∫e``, linearized, is exactly::

        u = gu (F_s gs + F_ds gds p / (τ p + 1)) (kp + ki / p) e
          = (kp_eq + ki_eq / p + kd_eq p / (τ p + 1)) e

    with ``p`` the derivative (in discrete time the backward difference
    ``(1 - z⁻¹) / Ts``, which is what the controller uses, so the identity holds sample by
    sample from a state at rest), ``τ`` the derivative's filter (0 for
    ``derivative="difference"``) and, with an error filter ``τ_e``, all of it times
    ``1 / (τ_e p + 1)``.  Sign convention: ``e = r - y``.

    Parameters
    ----------
    kp_eq
        ``gu (F_s gs kp + F_ds gds ki)``: the proportional gain (units of u per unit of e).
    ki_eq
        ``gu F_s gs ki``: the integral gain (u per unit of ``∫e``, that is per e·s).
    kd_eq
        ``gu F_ds gds (kp - ki τ)``: the derivative gain (u per unit of ``ė``); the ``- ki τ``
        is the filter's shift of the ``ki e`` that the derivative of ``s`` carries.
    derivative_time_constant
        ``τ`` (s): the time constant of the derivative's first-order filter, 0 for none.
    error_filter
        ``τ_e`` (s): the time constant of the filter on the error, 0 for none.
    slope_s, slope_ds : (float, float)
        The map's one-sided slopes ``(left, right)`` at the origin along ``s̄`` (at
        ``ds̄ = 0``) and along ``ds̄`` (at ``s̄ = 0``); the gains use their means
        (:attr:`f_s`, :attr:`f_ds`).  Unequal sides: the map has a kink there, and the
        linearization holds for each sign of the input separately.
    nonlinearity
        How far the map is from differentiable at the origin: the largest departure, over
        the directions of the (s̄, ds̄) plane (72, in units of each input's half-width), of
        the map's directional slope there from the linear ``F_s s̄ + F_ds ds̄``, relative to
        the largest value of the latter.  0 for a map whose first-order behaviour at the
        origin is linear (a bilinear table without kinks there; a rule base with product
        conjunction and implication and sum aggregation): the PID is then its
        linearization in every direction.  A min/max rule base such as the paper's Table 1
        is not differentiable at the origin (0.33 for it: along ``s̄ = ds̄`` its slope is
        4/3 of the linear one): the PID then holds exactly along the axes (``ds̄ = 0`` or
        ``s̄ = 0``) and is a linear stand-in between them.
    map_range : (float, float)
        The smallest and largest values of the map ``ū`` over its universe (a table's
        nodes; for a rule base, a 201 × 201 grid).
    u_min, u_max
        The control's saturation levels: ``gu`` times ``map_range``, clipped to
        ``±saturation``.
    s_limits, ds_limits : (float, float)
        The range of ``s`` (of ``ds``) outside which ``s̄`` (``ds̄``) is clipped to the map's
        universe: the linear range of the scaling (infinite for ``gds = 0``).
    offset
        ``gu F(0, 0)``: the output at the origin (0 for the usual odd-symmetric maps).
    sample_time
        The controller's ``sample_time`` (None: variable steps).
    method
        How the slopes were obtained.

    Examples
    --------
    The map ``ū = s̄ + ds̄/2`` (a table, exact): ``F_s = 1``, ``F_ds = 0.5``:

    >>> from fuzzyslide.lookup import LookupTable
    >>> plane = LookupTable("s", "ds", "u", np.array([-1.0, 1.0]), np.array([-1.0, 1.0]),
    ...                     np.array([[-1.5, -0.5], [0.5, 1.5]]))
    >>> controller = FuzzySlidingModeController(plane, kp=2.0, ki=4.0, gs=0.5, gds=0.1, gu=3.0)
    >>> pid = controller.equivalent_pid()
    >>> round(pid.kp_eq, 12), round(pid.ki_eq, 12), round(pid.kd_eq, 12)  # 3 (1 + 0.2), 3 (2), 3 (0.1)
    (3.6, 6.0, 0.3)
    >>> pid.f_s, pid.f_ds, pid.u_min, pid.u_max
    (1.0, 0.5, -4.5, 4.5)
    """

    kp_eq: float
    ki_eq: float
    kd_eq: float
    derivative_time_constant: float
    error_filter: float
    slope_s: tuple[float, float]
    slope_ds: tuple[float, float]
    nonlinearity: float
    map_range: tuple[float, float]
    u_min: float
    u_max: float
    s_limits: tuple[float, float]
    ds_limits: tuple[float, float]
    offset: float
    sample_time: float | None
    method: str

    @property
    def f_s(self) -> float:
        """``∂ū/∂s̄`` at the origin: the mean of the two one-sided slopes."""
        return 0.5 * (self.slope_s[0] + self.slope_s[1])

    @property
    def f_ds(self) -> float:
        """``∂ū/∂ds̄`` at the origin: the mean of the two one-sided slopes."""
        return 0.5 * (self.slope_ds[0] + self.slope_ds[1])


class FuzzySlidingModeController:
    """Fuzzy sliding-mode controller for one channel (or N independent instances of it).

    Parameters
    ----------
    fuzzy_map
        A :class:`~fuzzyslide.engine.MamdaniSystem` with two inputs (s̄ first, ds̄
        second) and one output, or a :class:`~fuzzyslide.lookup.LookupTable` (its
        values finite: a NaN node, such as a hole of the rule base it was compiled
        from, is refused, and so is one in the table compiled with ``mode="lookup"``).
    kp, ki
        Surface gains: finite, not both zero and not of opposite signs (see
        :class:`SlidingSurface`).
    gs, gds, gu
        Input scaling of s and ds, output scaling; finite, with ``gs > 0``,
        ``gds >= 0`` (0: the derivative is not used) and ``gu > 0`` (for a plant whose
        input gain is negative, make ``kp`` and ``ki`` negative).
    mode
        ``"inference"`` (evaluate the system live) or ``"lookup"`` (a table: the given
        one, or compiled on demand from the system with ``lookup_grid``).
        Default: ``"lookup"`` for a table, ``"inference"`` for a system.
    lookup_grid : int or (int, int), optional
        With ``mode="lookup"`` and a system: the uniform grid it is compiled on (see
        :func:`~fuzzyslide.lookup.compile_lookup`), at least 2 points per axis; None:
        the terms' peaks.  Refused in any other case, where it would mean nothing.
    saturation
        Clip the output to ``±saturation``: finite and > 0, or None (no clip).
    derivative, time_constant, error_filter
        See :class:`SlidingSurface` (``time_constant > 0`` with ``"filtered"``, 0 with
        ``"difference"``; ``error_filter >= 0``).
    size
        None for one instance, an integer N >= 1 for N instances stepped together.
    sample_time : float, optional
        The sample time ``Ts`` (s, finite and > 0) the controller is designed for: then
        :meth:`step` may omit ``dt``, refuses any other ``dt`` (a
        :class:`~fuzzyslide.errors.ParameterError` naming both; equal to a relative
        1e-9 counts as equal), and :func:`~fuzzyslide.simulate.simulate` and
        :func:`~fuzzyslide.control_interop.to_nlsys` check it against theirs.  None (the
        default): variable steps, ``dt`` given at every sample and not checked against
        anything (the behaviour of controllers built before this option existed).
    on_nonfinite : {"hold", "raise", "propagate"}
        What a sample does whose error is not finite (NaN, ±inf), or whose output
        would not be (the map is NaN where no rule fires), per instance for arrays:

        - ``"hold"`` (the default): the output is the last finite output (0 before
          any) and :attr:`held` is True for that sample (:attr:`held_count` counts
          them).  A non-finite error changes nothing (the integral, the previous
          surface value, the derivative's filter and the error filter stay as they
          were), so the samples after it are those of a controller that never saw it.
          A non-finite output from a finite error keeps the state of its sample.
        - ``"raise"``: an :class:`~fuzzyslide.errors.EvaluationError` naming the sample
          (1-based since the reset), the instances and the values; a non-finite error
          leaves the state untouched.
        - ``"propagate"``: no check, NaN in and NaN out; a NaN error stays in the
          integral, so the output is NaN from then on, until :meth:`reset`.

        Settable later as the attribute of the same name.

    Attributes
    ----------
    s, ds, s_bar, ds_bar, u_bar, u
        The latest values (for logging); for a held sample, the previous ones, except
        ``u_bar`` when the map gave NaN.
    held : bool or ndarray of bool, shape (N,)
        Whether the latest sample was held (``"hold"``).
    held_count : int or ndarray of int, shape (N,)
        Samples held since the last :meth:`reset`.
    surface : SlidingSurface
        The surface, which shares the controller's ``on_nonfinite``.
    STATE_NAMES : tuple of str
        The components of :attr:`state`, in order.

    Raises
    ------
    ParameterError
        Listing every parameter that is not as described above, each with its name, what
        was expected and what was found: when the controller is built, never at a
        sample.  (At a sample, :meth:`step` checks only ``dt`` and the error.)

    Examples
    --------
    With the paper's rule base and gains, an error of -10 at the first sample gives
    ``s = 100 (-10) + 2.1 (0.001) (-10) = -1000.021``, scaled and clipped to
    ``s̄ = -1``, and ``ds̄ = 0``: only the rule (NH, ZE) -> NB fires, ``ū = -0.8``
    (NB's peak) and ``u = 20 ū = -16``:

    >>> from fuzzyslide.paper import paper_system
    >>> controller = FuzzySlidingModeController(paper_system(), kp=100.0, ki=2.1, gs=0.001, gds=0.02, gu=20.0)
    >>> round(controller.step(-10.0, dt=1e-3), 12)
    -16.0
    >>> round(controller.s, 12), controller.s_bar
    (-1000.021, -1.0)

    Three instances at once, saturated at ±5:

    >>> batch = FuzzySlidingModeController(paper_system(), kp=100.0, ki=2.1, gs=0.001, gds=0.02, gu=20.0,
    ...                                    saturation=5.0, size=3)
    >>> batch.step(np.array([-10.0, 0.0, 10.0]), dt=1e-3).tolist()
    [-5.0, 0.0, 5.0]

    A sensor's NaN on the second instance: it is held at its last output, the others go on:

    >>> batch.step(np.array([-10.0, np.nan, 10.0]), dt=1e-3).tolist(), batch.held.tolist()
    ([-5.0, 0.0, 5.0], [False, True, False])

    Every wrong parameter is named when the controller is built:

    >>> try:
    ...     FuzzySlidingModeController(paper_system(), kp=100.0, ki=2.1, gs=float("nan"), gds=0.02, gu=-20.0)
    ... except ParameterError as error:
    ...     print(*str(error).split("; "), sep="\\n")
    FuzzySlidingModeController: expected gs > 0 (finite), but got gs=nan
    expected gu > 0 (finite), but got gu=-20.0
    """

    def __init__(
        self,
        fuzzy_map: MamdaniSystem | LookupTable,
        *,
        kp: float,
        ki: float,
        gs: float,
        gds: float,
        gu: float,
        mode: Literal["inference", "lookup"] | None = None,
        lookup_grid: int | tuple[int, int] | None = None,
        saturation: float | None = None,
        derivative: Derivative = "difference",
        time_constant: float = 0.0,
        error_filter: float = 0.0,
        size: int | None = None,
        sample_time: float | None = None,
        on_nonfinite: NonFinitePolicy = "hold",
    ) -> None:
        owner = "FuzzySlidingModeController"
        if not isinstance(fuzzy_map, MamdaniSystem | LookupTable):
            raise ParameterError(
                f"{owner}: expected fuzzy_map a MamdaniSystem or a LookupTable, "
                f"but got fuzzy_map of type {type(fuzzy_map).__name__}"
            )
        is_table = isinstance(fuzzy_map, LookupTable)
        problems: list[str | None] = []
        inputs, outputs = fuzzy_map.input_names, fuzzy_map.output_names
        if len(inputs) != 2:
            problems.append(
                f"expected fuzzy_map with two inputs (s̄, then ds̄), but it has {len(inputs)}: {', '.join(inputs)}"
            )
        if len(outputs) != 1:
            problems.append(f"expected fuzzy_map with one output (ū), but it has {len(outputs)}: {', '.join(outputs)}")
        mode = mode or ("lookup" if is_table else "inference")
        if mode not in ("inference", "lookup"):
            problems.append(f"expected mode 'inference' or 'lookup', but got mode={mode!r}")
        elif mode == "inference" and is_table:
            problems.append("mode='inference' needs a rule base (evaluated live), but fuzzy_map is a lookup table")
        if lookup_grid is not None:
            if mode != "lookup" or is_table:
                problems.append(
                    "expected lookup_grid None: it is the grid a rule base is compiled on with mode='lookup', "
                    f"but got lookup_grid={lookup_grid!r} with mode={mode!r} and a "
                    f"{'lookup table' if is_table else 'rule base'}"
                )
            else:
                problems.append(_grid_problem(lookup_grid))
        problems += [_number_problem("gs", gs, "> 0"), _number_problem("gds", gds, ">= 0")]
        problems.append(_number_problem("gu", gu, "> 0"))
        if saturation is not None:
            problem = _number_problem("saturation", saturation, "> 0")
            problems.append(None if problem is None else problem.replace(" (finite)", " (finite) or None (no clip)"))
        problems += _surface_problems(kp, ki, derivative, time_constant, error_filter, size, on_nonfinite)
        if sample_time is not None:
            problem = _number_problem("sample_time", sample_time, "> 0")
            problems.append(
                None if problem is None else problem.replace(" (finite)", " (finite, s) or None (variable steps)")
            )
        if is_table:
            problems.append(_table_problem(fuzzy_map))  # type: ignore[arg-type]  # a LookupTable
        _raise_problems(owner, problems)
        self.system = fuzzy_map if isinstance(fuzzy_map, MamdaniSystem) else None
        if mode == "lookup" and isinstance(fuzzy_map, MamdaniSystem):
            grid = tuple(lookup_grid) if isinstance(lookup_grid, list | tuple) else lookup_grid
            self.map: MamdaniSystem | LookupTable = compile_lookup(fuzzy_map, grid=grid)  # type: ignore[arg-type]
            _raise_problems(owner, [_table_problem(self.map, compiled=True)])
        else:
            self.map = fuzzy_map
        self.mode = mode
        self.s_name, self.ds_name = self.map.input_names
        self.output = self.map.output_names[0]
        if isinstance(self.map, LookupTable):
            self.s_range = (float(self.map.row_breakpoints[0]), float(self.map.row_breakpoints[-1]))
            self.ds_range = (float(self.map.column_breakpoints[0]), float(self.map.column_breakpoints[-1]))
        else:
            (a, b) = self.map.inputs
            self.s_range, self.ds_range = (a.low, a.high), (b.low, b.high)
        self.gs, self.gds, self.gu = float(gs), float(gds), float(gu)
        self.saturation = None if saturation is None else float(saturation)
        self.surface = SlidingSurface(
            kp,
            ki,
            derivative=derivative,
            time_constant=time_constant,
            error_filter=error_filter,
            size=size,
            on_nonfinite=on_nonfinite,
        )
        self.size = self.surface.size
        self._sample_time = None if sample_time is None else float(sample_time)
        self._policy: NonFinitePolicy = on_nonfinite
        self._point_map: object = self.map
        self._point: Callable[[float, float], float] = _point_function(self.map, self.output)
        self.reset()

    @property
    def on_nonfinite(self) -> NonFinitePolicy:
        """The non-finite policy, the surface's too (settable; see the class's ``on_nonfinite``)."""
        return self._policy

    @on_nonfinite.setter
    def on_nonfinite(self, value: NonFinitePolicy) -> None:
        _raise_problems("FuzzySlidingModeController", [_policy_problem(value)])
        self._policy = self.surface.on_nonfinite = value

    STATE_NAMES: tuple[str, ...] = ("integral", "s", "ds", "filtered_error", "started", "u")

    @property
    def sample_time(self) -> float | None:
        """The sample time (s) the controller was built for; None: variable steps (read-only)."""
        return self._sample_time

    def _checked_dt(self, dt: float | None) -> float:
        """The sample time of a :meth:`step` given ``dt`` (None: the controller's)."""
        sample_time = self._sample_time
        if sample_time is None:
            if dt is None:
                raise ParameterError(
                    f"{_dt_error(None)}: the controller was built without sample_time (variable steps), so every "
                    "step must give it"
                )
            return dt
        if dt is None:
            return sample_time
        try:
            same = math.isclose(dt, sample_time, rel_tol=SAMPLE_TIME_RTOL, abs_tol=0.0)
        except TypeError:
            raise _dt_error(dt) from None
        if not same:
            given: object = dt  # typed a float, but given by the caller
            shown = repr(float(given)) if isinstance(given, numbers.Real) else repr(given)
            raise ParameterError(
                f"FuzzySlidingModeController.step: expected dt equal to the controller's sample_time="
                f"{sample_time!r} s, but got dt={shown} (build the controller with sample_time=None for "
                "variable steps)"
            )
        return sample_time

    @property
    def state(self) -> FloatArray:
        """The controller's memory: what the next sample depends on besides its error.

        A copy, shape (6,) (or (N, 6) for ``size=N``), in the order of
        :attr:`STATE_NAMES`: the integral of the error, the previous surface value ``s``
        and derivative ``ds``, the error filter's output, whether a first sample was
        taken (1.0, else 0.0: the derivative starts at 0 and the error filter at the
        first error) and the last output ``u`` (what a held sample gives again).  A
        freshly reset controller's state is all zeros.  The hold counters, the sample
        count and the logged ``s_bar``, ``ds_bar``, ``u_bar`` are not state: the outputs
        do not depend on them.  :meth:`set_state` puts a state back.

        Examples
        --------
        >>> from fuzzyslide.paper import paper_system
        >>> controller = FuzzySlidingModeController(paper_system(), kp=100.0, ki=2.1, gs=0.001, gds=0.02, gu=20.0)
        >>> controller.state.tolist()
        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
        >>> _ = controller.step(-10.0, dt=1e-3)
        >>> dict(zip(controller.STATE_NAMES, controller.state.round(12).tolist()))
        {'integral': -0.01, 's': -1000.021, 'ds': 0.0, 'filtered_error': 0.0, 'started': 1.0, 'u': -16.0}
        """
        surface = self.surface
        if self.size is None:
            started = 1.0 if surface._started else 0.0
            return np.array([surface.integral, surface.s, surface.ds, surface.filtered_error, started, self.u])
        begun = surface._begun
        columns = [surface.integral, surface.s, surface.ds, surface.filtered_error]
        columns.append(np.ones(self.size) if begun is None else begun.astype(np.float64))
        columns.append(self.u)
        return np.stack([np.broadcast_to(np.asarray(c, dtype=np.float64), (self.size,)) for c in columns], axis=-1)

    def set_state(self, state: ArrayLike) -> None:
        """Put back a state returned by :attr:`state`: the next :meth:`step` continues from it.

        ``set_state(c.state)`` after any sample changes nothing that a later output depends
        on, so a controller can be saved and restored, or stepped as a pure function
        ``(state, error) -> (state, u)`` (what :func:`~fuzzyslide.control_interop.to_nlsys`
        does).  The hold counters and the sample count are left as they are.

        Parameters
        ----------
        state : array_like, shape (6,) or (N, 6)
            In the order of :attr:`STATE_NAMES`; shape (N, 6) for ``size=N``.  ``started``
            is true where nonzero.  Not checked for finiteness (under ``"propagate"`` a
            NaN state is a state).

        Raises
        ------
        ParameterError
            If ``state`` is not real or does not have the shape above.

        Examples
        --------
        >>> from fuzzyslide.paper import paper_system
        >>> controller = FuzzySlidingModeController(paper_system(), kp=100.0, ki=2.1, gs=0.001, gds=0.02, gu=20.0)
        >>> _ = controller.step(-10.0, dt=1e-3)
        >>> saved = controller.state
        >>> first = controller.step(-5.0, dt=1e-3)
        >>> controller.set_state(saved)
        >>> controller.step(-5.0, dt=1e-3) == first
        True
        """
        expected = (len(self.STATE_NAMES),) if self.size is None else (self.size, len(self.STATE_NAMES))
        x = np.asarray(state)
        if x.dtype.kind not in "fiu" or x.shape != expected:
            raise ParameterError(
                f"FuzzySlidingModeController.set_state: expected a real state of shape {expected} "
                f"({', '.join(self.STATE_NAMES)}), but got shape {x.shape} (dtype {x.dtype})"
            )
        x = x.astype(np.float64)
        surface = self.surface
        if self.size is None:
            values: list[Any] = [float(v) for v in x]  # plain floats: the scalar step's fast path
            integral, s, ds, filtered, started, u = values
            surface.integral, surface.s, surface.ds, surface.filtered_error = integral, s, ds, filtered
            surface._started = started != 0.0
            self.s, self.ds, self.u = s, ds, u
            return
        columns = x.T.copy()
        surface.integral, surface.s, surface.ds, surface.filtered_error = columns[0], columns[1], columns[2], columns[3]
        begun = columns[4] != 0.0
        surface._begun = None if begun.all() else begun
        self.s, self.ds, self.u = columns[1].copy(), columns[2].copy(), columns[5]

    def reset(self) -> None:
        """Reset the surface, the logged values, the last output (to 0) and the hold counts.

        Examples
        --------
        >>> from fuzzyslide.paper import paper_system
        >>> controller = FuzzySlidingModeController(paper_system(), kp=100.0, ki=2.1, gs=0.001, gds=0.02, gu=20.0)
        >>> _ = controller.step(float("nan"), dt=1e-3)
        >>> controller.held_count
        1
        >>> controller.reset()
        >>> controller.held_count, controller.u
        (0, 0.0)
        """
        self.surface.reset()
        zero = self.surface._zeros()
        self.s = self.ds = self.s_bar = self.ds_bar = self.u_bar = self.u = zero
        self.held: Any = self.surface.held  # False, or the surface's read-only array of False
        self.held_count: Any = 0 if self.size is None else np.zeros(self.size, dtype=np.int64)

    def fuzzy(self, s_bar: ArrayLike, ds_bar: ArrayLike) -> FloatArray:
        """The fuzzy map ū(s̄, ds̄), vectorized.

        Parameters
        ----------
        s_bar, ds_bar : array_like
            Scaled surface and derivative, broadcastable to one shape S.

        Returns
        -------
        ndarray, shape S

        Examples
        --------
        >>> from fuzzyslide.paper import paper_system
        >>> controller = FuzzySlidingModeController(paper_system(), kp=1.0, ki=0.0, gs=1.0, gds=1.0, gu=1.0)
        >>> controller.fuzzy([-1.0, 0.0], 0.0).round(12).tolist()
        [-0.8, 0.0]
        """
        return self.map.evaluate({self.s_name: s_bar, self.ds_name: ds_bar})[self.output]

    def equivalent_pid(self, *, step: float = 1e-4) -> EquivalentPID:
        """The small-signal PID gains around the origin, from the map's slopes there.

        The slopes ``F_s = ∂ū/∂s̄`` (at ``ds̄ = 0``) and ``F_ds = ∂ū/∂ds̄`` (at ``s̄ = 0``) are
        those of the map the controller evaluates: exactly from the cells of a lookup table
        (bilinear: linear along each axis inside a cell; nearest: 0), or, for a rule base,
        by one-sided differences at ``±h``, ``±h/2`` and ``±h/4`` extrapolated twice to zero
        step (Richardson: error of order ``h³``, where a central difference has order ``h``
        at the kink in the curvature that a triangular term peaked at 0 puts there), each
        side separately; the gains use the mean of the two sides.  They are then chained with
        the scalings (see :class:`EquivalentPID` for the formulas).  The saturation levels
        are ``gu`` times the map's extremes (a table's nodes; for a rule base, a 201 × 201
        grid over its universe), clipped to ``±saturation``.

        Parameters
        ----------
        step
            ``h`` for a rule base, as a fraction of each input's half-width (default 1e-4:
            an extrapolated slope within about 1e-10 of the limit of the differences for
            the shipped rule bases); finite, > 0 and < 0.1.  Ignored for a table.

        Returns
        -------
        EquivalentPID

        Raises
        ------
        ParameterError
            If ``step`` is not as above, the origin is not inside the map's universe, or a
            nearest-node table jumps there (no slope).

        Examples
        --------
        The DC motor's controller of the documentation's design guide: the paper's Table 1
        rule base has slope 1.5 along both inputs at the origin:

        >>> from fuzzyslide import load_shipped
        >>> controller = FuzzySlidingModeController(load_shipped("hdfsmc-table1"), kp=10.0, ki=15.0, gs=0.1,
        ...                                         gds=0.01, gu=24.0, derivative="filtered", time_constant=0.01)
        >>> pid = controller.equivalent_pid()
        >>> round(pid.f_s, 6), round(pid.f_ds, 6), round(pid.nonlinearity, 6)  # min/max: not differentiable
        (1.5, 1.5, 0.333333)
        >>> round(pid.kp_eq, 6), round(pid.ki_eq, 6), round(pid.kd_eq, 6)  # 24 (1.725), 24 (2.25), 24 (0.14775)
        (41.4, 54.0, 3.546)
        >>> round(pid.u_min, 6), round(pid.u_max, 6)  # 24 (±0.933333): the centroids at the corners
        (-22.4, 22.4)
        """
        problem = _number_problem("step", step, "> 0")
        if problem is None and not step < 0.1:
            problem = f"expected step < 0.1 (a fraction of the inputs' half-widths), but got step={float(step)!r}"
        _raise_problems("FuzzySlidingModeController.equivalent_pid", [problem])
        (s_lo, s_hi), (d_lo, d_hi) = self.s_range, self.ds_range
        if not (s_lo < 0.0 < s_hi and d_lo < 0.0 < d_hi):
            raise ParameterError(
                f"FuzzySlidingModeController.equivalent_pid: expected the origin inside the map's universe, but "
                f"{self.s_name} spans [{s_lo!r}, {s_hi!r}] and {self.ds_name} [{d_lo!r}, {d_hi!r}]"
            )
        point = _point_function(self.map, self.output)
        f0 = point(0.0, 0.0)

        def along_s(x: float) -> float:
            return point(x, 0.0)

        def along_ds(x: float) -> float:
            return point(0.0, x)

        if isinstance(self.map, LookupTable):
            table = self.map
            slope_s = _table_slopes(table, along_s, table.row_breakpoints, f0, self.s_name)
            slope_ds = _table_slopes(table, along_ds, table.column_breakpoints, f0, self.ds_name)
            directional = None  # a table's directional slopes follow from its sides (below)
            low, high = float(np.min(table.values)), float(np.max(table.values))
            method = f"exact, from the lookup table's {table.method} cells"
        else:
            slope_s = _richardson_slopes(along_s, step * 0.5 * (s_hi - s_lo), f0)
            slope_ds = _richardson_slopes(along_ds, step * 0.5 * (d_hi - d_lo), f0)
            directional = self._directional_slopes(step, f0)
            rows, columns = np.meshgrid(np.linspace(s_lo, s_hi, 201), np.linspace(d_lo, d_hi, 201), indexing="ij")
            with np.errstate(invalid="ignore"):
                values = self.fuzzy(rows, columns)
            finite = values[np.isfinite(values)]
            low, high = (float(finite.min()), float(finite.max())) if finite.size else (math.nan, math.nan)
            method = f"one-sided differences at ±h, ±h/2, ±h/4, h = {step:g} half-width, Richardson-extrapolated"
        f_s, f_ds = 0.5 * (slope_s[0] + slope_s[1]), 0.5 * (slope_ds[0] + slope_ds[1])
        half_s, half_ds = 0.5 * (s_hi - s_lo), 0.5 * (d_hi - d_lo)
        cos, sin = np.cos(_DIRECTIONS), np.sin(_DIRECTIONS)
        if directional is None:  # bilinear cells: in each quadrant, that quadrant's two edge slopes
            directional = half_s * cos * np.where(cos > 0, slope_s[1], slope_s[0]) + half_ds * sin * np.where(
                sin > 0, slope_ds[1], slope_ds[0]
            )
        linear = half_s * f_s * cos + half_ds * f_ds * sin
        scale = float(np.max(np.abs(linear)))
        nonlinearity = float(np.max(np.abs(directional - linear))) / scale if scale > 0 else 0.0
        kp, ki = self.surface.kp, self.surface.ki
        gs, gds, gu = self.gs, self.gds, self.gu
        tau = self.surface.time_constant if self.surface.derivative == "filtered" else 0.0
        u_min, u_max = gu * low, gu * high
        if self.saturation is not None:
            u_min, u_max = (min(max(v, -self.saturation), self.saturation) for v in (u_min, u_max))
        return EquivalentPID(
            kp_eq=gu * (f_s * gs * kp + f_ds * gds * ki),
            ki_eq=gu * f_s * gs * ki,
            kd_eq=gu * f_ds * gds * (kp - ki * tau),
            derivative_time_constant=tau,
            error_filter=self.surface.error_filter,
            slope_s=slope_s,
            slope_ds=slope_ds,
            nonlinearity=nonlinearity,
            map_range=(low, high),
            u_min=u_min,
            u_max=u_max,
            s_limits=(s_lo / gs, s_hi / gs),
            ds_limits=(d_lo / gds, d_hi / gds) if gds > 0 else (-math.inf, math.inf),
            offset=gu * f0,
            sample_time=self._sample_time,
            method=method,
        )

    def _directional_slopes(self, step: float, f0: float) -> FloatArray:
        """A rule base's slopes at the origin along :data:`_DIRECTIONS` (per unit of the inputs'
        half-widths), Richardson-extrapolated as :func:`_richardson_slopes` does along the axes."""
        (s_lo, s_hi), (d_lo, d_hi) = self.s_range, self.ds_range
        cos, sin = np.cos(_DIRECTIONS), np.sin(_DIRECTIONS)
        d = [
            (self.fuzzy(0.5 * (s_hi - s_lo) * step / k * cos, 0.5 * (d_hi - d_lo) * step / k * sin) - f0) / (step / k)
            for k in (1.0, 2.0, 4.0)
        ]
        coarse, fine = 2.0 * d[1] - d[0], 2.0 * d[2] - d[1]
        result: FloatArray = (4.0 * fine - coarse) / 3.0
        return result

    def describe(self) -> str:
        """The controller in words: sign convention, surface, map slopes, equivalent PID, limits.

        The numbers are :meth:`equivalent_pid`'s; print the text.

        Returns
        -------
        str
            Several lines, one fact each.

        Examples
        --------
        >>> from fuzzyslide import load_shipped
        >>> controller = FuzzySlidingModeController(load_shipped("hdfsmc-table1"), kp=10.0, ki=15.0, gs=0.1,
        ...                                         gds=0.01, gu=24.0, saturation=24.0, derivative="filtered",
        ...                                         time_constant=0.01, sample_time=1e-3)
        >>> print(controller.describe())
        FuzzySlidingModeController: map 'hdfsmc-table1' (rule base, live inference), sample time 0.001 s
        sign convention: e = r - y (reference minus measurement); s = kp e + ki ∫e; positive s gives positive u
          (the map rises with s̄): the plant must answer a positive u with a rising y (else make kp, ki negative)
        surface: kp = 10, ki = 15; on s = 0 the error decays with time constant kp/ki = 0.666667 s
        map slopes at the origin: ∂ū/∂s̄ = 1.5, ∂ū/∂ds̄ = 1.5
          (one-sided differences at ±h, ±h/2, ±h/4, h = 0.0001 half-width, Richardson-extrapolated)
          not differentiable at the origin: between the axes the map's slope departs from F_s s̄ + F_ds ds̄
          by up to 0.333 of it (the PID below is exact along the axes)
        equivalent PID (small signals, e = r - y): u = K_P e + K_I ∫e + K_D ė/(τ p + 1), τ = 0.01 s
          K_P = gu (F_s gs kp + F_ds gds ki) = 41.4
          K_I = gu F_s gs ki = 54
          K_D = gu F_ds gds (kp - ki τ) = 3.546
          zeros: -1.5 rad/s (-ki/kp, the surface), -9.09091 rad/s (-F_s gs/(F_s gs τ + F_ds gds), the map)
        linear range: s̄ clips outside s in [-10, 10], ds̄ outside ds in [-100, 100]
        control saturation: u in [-22.4, 22.4] (gu times the map's range [-0.933333, 0.933333], then ±24)
        """
        pid = self.equivalent_pid()
        kp, ki, gs, gds = self.surface.kp, self.surface.ki, self.gs, self.gds
        tau, f_s, f_ds = pid.derivative_time_constant, pid.f_s, pid.f_ds
        name = getattr(self.map, "name", "") or "(unnamed)"
        kind = "lookup table" if isinstance(self.map, LookupTable) else "rule base"
        how = "live inference" if self.mode == "inference" else "lookup"
        if self.system is not None and self.mode == "lookup":
            kind, how = "rule base", "compiled to a lookup table"
        timing = "variable steps" if self._sample_time is None else f"sample time {self._sample_time:g} s"
        if f_s > 0:
            sign = (
                "positive s gives positive u\n  (the map rises with s̄): the plant must answer a positive u with a "
                "rising y (else make kp, ki negative)"
            )
        elif f_s < 0:
            sign = "positive s gives negative u\n  (the map falls with s̄ at the origin)"
        else:
            sign = "the map is flat in s̄ at the origin\n  (no small-signal gain)"
        if kp != 0.0 and ki != 0.0:
            decay = f"; on s = 0 the error decays with time constant kp/ki = {kp / ki:g} s"
        elif ki == 0.0:
            decay = "; s = 0 is e = 0 (no integral)"
        else:
            decay = "; s = ki ∫e (no proportional part)"
        lines = [
            f"FuzzySlidingModeController: map '{name}' ({kind}, {how}), {timing}",
            f"sign convention: e = r - y (reference minus measurement); s = kp e + ki ∫e; {sign}",
            f"surface: kp = {kp:g}, ki = {ki:g}{decay}",
            f"map slopes at the origin: ∂ū/∂s̄ = {f_s:.6g}, ∂ū/∂ds̄ = {f_ds:.6g}",
            f"  ({pid.method})",
        ]
        for axis, (left, right) in (("s̄", pid.slope_s), ("ds̄", pid.slope_ds)):
            if abs(left - right) > 1e-6 * max(abs(left), abs(right)):
                lines.append(f"  a kink along {axis}: slope {left:.6g} on the left, {right:.6g} on the right")
        if pid.nonlinearity > 1e-6:
            lines.append(
                f"  not differentiable at the origin: between the axes the map's slope departs from "
                f"F_s s̄ + F_ds ds̄\n  by up to {pid.nonlinearity:.3g} of it (the PID below is exact along the axes)"
            )
        derivative = f"K_D ė/(τ p + 1), τ = {tau:g} s" if tau > 0 else "K_D ė"
        lines += [
            f"equivalent PID (small signals, e = r - y): u = K_P e + K_I ∫e + {derivative}",
            f"  K_P = gu (F_s gs kp + F_ds gds ki) = {pid.kp_eq:.6g}",
            f"  K_I = gu F_s gs ki = {pid.ki_eq:.6g}",
            f"  K_D = gu F_ds gds (kp - ki τ) = {pid.kd_eq:.6g}"
            if tau > 0
            else f"  K_D = gu F_ds gds kp = {pid.kd_eq:.6g}",
        ]
        zeros = []
        if kp != 0.0 and ki != 0.0:
            zeros.append(f"{-ki / kp:.6g} rad/s (-ki/kp, the surface)")
        if f_ds * gds != 0.0:
            formula = "-F_s gs/(F_s gs τ + F_ds gds)" if tau > 0 else "-F_s gs/(F_ds gds)"
            zeros.append(f"{-f_s * gs / (f_s * gs * tau + f_ds * gds):.6g} rad/s ({formula}, the map)")
        if zeros:
            lines.append(f"  zeros: {', '.join(zeros)}")
        if pid.error_filter > 0:
            lines.append(f"  all of it after the error filter 1/(τ_e p + 1), τ_e = {pid.error_filter:g} s")
        if pid.offset != 0.0:
            lines.append(f"  offset: u = {pid.offset:.6g} at the origin (the map is not 0 there)")
        (s_low, s_high), (d_low, d_high) = pid.s_limits, pid.ds_limits
        lines.append(
            f"linear range: s̄ clips outside s in [{s_low:.6g}, {s_high:.6g}], ds̄ outside ds in "
            f"[{d_low:.6g}, {d_high:.6g}]"
        )
        saturation = "" if self.saturation is None else f", then ±{self.saturation:g}"
        low, high = pid.u_min, pid.u_max
        map_low, map_high = pid.map_range
        lines.append(
            f"control saturation: u in [{low:.6g}, {high:.6g}] (gu times the map's range "
            f"[{map_low:.6g}, {map_high:.6g}]{saturation})"
        )
        return "\n".join(lines)

    def step(self, error: ArrayLike, *, dt: float | None = None) -> Any:
        """One sample: tracking error(s) in, control(s) out (a float, or shape (N,)).

        Parameters
        ----------
        error : float or array_like, shape (N,)
            The tracking error(s) ``e = r - y`` (reference minus measurement): a real
            scalar for ``size=None``; shape (N,), or a scalar for all N, for ``size=N``.
            Non-finite values follow ``on_nonfinite``.
        dt
            The sample time ``Ts`` (s): finite and > 0.  Optional for a controller built
            with ``sample_time`` (which it then is; another value is an error); required
            for one built without (variable steps).

        Returns
        -------
        float or ndarray, shape (N,)
            ``u = clip(gu ū, ±saturation)``; for a held instance, its last finite output.

        Raises
        ------
        ParameterError
            If ``dt`` is not finite and > 0 (whatever the policy), is missing without a
            ``sample_time``, or differs from the ``sample_time`` (naming both).
        EvaluationError
            If the error has the wrong shape or is not real, or under
            ``on_nonfinite="raise"``, naming the sample and the instances.

        Examples
        --------
        A map ``ū = s̄`` (a table, exact): ``s = 2 (1) + 10 (0.01) (1) = 2.1``,
        ``s̄ = 0.1 s = 0.21`` and ``u = 5 ū = 1.05``:

        >>> from fuzzyslide.lookup import LookupTable
        >>> identity = LookupTable("s", "ds", "u", np.array([-1.0, 1.0]), np.array([-1.0, 1.0]),
        ...                        np.array([[-1.0, -1.0], [1.0, 1.0]]))
        >>> controller = FuzzySlidingModeController(identity, kp=2.0, ki=10.0, gs=0.1, gds=0.0, gu=5.0)
        >>> round(controller.step(1.0, dt=0.01), 12)
        1.05

        A NaN error is held: the same output, and the integral did not move:

        >>> round(controller.step(float("nan"), dt=0.01), 12), controller.held, round(controller.surface.integral, 12)
        (1.05, True, 0.01)
        >>> controller.on_nonfinite = "raise"
        >>> controller.step(float("nan"), dt=0.01)
        Traceback (most recent call last):
            ...
        fuzzyslide.errors.EvaluationError: the error at sample 3 is not finite: nan (on_nonfinite='raise')

        A controller that knows its sample time needs no ``dt``, and refuses another:

        >>> fixed = FuzzySlidingModeController(identity, kp=2.0, ki=10.0, gs=0.1, gds=0.0, gu=5.0, sample_time=0.01)
        >>> round(fixed.step(1.0), 12)
        1.05
        >>> try:
        ...     fixed.step(1.0, dt=0.02)
        ... except ParameterError as error:
        ...     print(*str(error).split(", but "), sep="\\n")
        FuzzySlidingModeController.step: expected dt equal to the controller's sample_time=0.01 s
        got dt=0.02 (build the controller with sample_time=None for variable steps)
        """
        if dt is None or self._sample_time is not None:
            dt = self._checked_dt(dt)
        surface = self.surface
        s, ds = surface.update(error, dt)
        self.s, self.ds = s, ds
        if type(s) is float:  # plain floats: a scalar step costs microseconds, not tens of them
            if surface.held:  # a non-finite error, held: nothing moved, the last output again
                self.held = True
                self.held_count += 1
                return self.u
            lo, hi = self.s_range
            self.s_bar = s_bar = min(max(self.gs * s, lo), hi)
            lo, hi = self.ds_range
            self.ds_bar = ds_bar = min(max(self.gds * ds, lo), hi)
            if self._point_map is not self.map:  # (re)bind the map's plain-float evaluation
                self._point_map, self._point = self.map, _point_function(self.map, self.output)
            self.u_bar = self._point(s_bar, ds_bar)
            u_scalar = self.gu * self.u_bar
            if self.saturation is not None:
                u_scalar = min(max(u_scalar, -self.saturation), self.saturation)
            if u_scalar - u_scalar != 0.0 and self._policy != "propagate":  # NaN or ±inf out
                if self._policy == "raise":
                    raise self._output_error(u_scalar)
                self.held = True
                self.held_count += 1
                return self.u
            self.held = False
            self.u = u_scalar
            return u_scalar
        s_bar = np.clip(self.gs * s, *self.s_range)
        ds_bar = np.clip(self.gds * ds, *self.ds_range)
        u_bar = self.fuzzy(s_bar, ds_bar)
        u = self.gu * u_bar
        if self.saturation is not None:
            u = np.clip(u, -self.saturation, self.saturation)
        self.s_bar, self.ds_bar, held = s_bar, ds_bar, surface.held
        if self._policy != "propagate":
            finite = np.isfinite(u)
            all_finite = bool(finite.all())
            if not all_finite and self._policy == "raise":
                self.u_bar = u_bar
                raise self._output_error(u)
            if not all_finite or held is not surface._not_held:  # some instance holds
                if held is not surface._not_held:  # its error was not finite: its ū stays too
                    u_bar = np.where(held, self.u_bar, u_bar)
                held = held | ~finite
                u = np.where(held, self.u, u)
                self.held_count = self.held_count + held
        self.held = held
        self.u_bar = u_bar
        self.u = u
        return u

    def _output_error(self, u: Any) -> EvaluationError:
        """Under ``"raise"``: the output is not finite (the map's ū at s̄, ds̄ is NaN, say)."""
        error = _not_finite_error("the output", self.surface.samples, u)
        if isinstance(u, np.ndarray):
            first = int(np.flatnonzero(~np.isfinite(u))[0])
            s_bar, ds_bar, u_bar = (float(np.asarray(v)[first]) for v in (self.s_bar, self.ds_bar, self.u_bar))
        else:
            s_bar, ds_bar, u_bar = self.s_bar, self.ds_bar, self.u_bar
        where = f"ū({self.s_name}={s_bar!r}, {self.ds_name}={ds_bar!r}) = {u_bar!r}"
        return EvaluationError(f"{error}; {where}{' (no rule fires there?)' if u_bar != u_bar else ''}")

    @property
    def signals(self) -> dict[str, FloatArray]:
        """The latest s, ds, s̄, ds̄, ū, u by name, and ``held`` (the sample was held)."""
        return {
            "s": self.s,
            "ds": self.ds,
            "s_bar": self.s_bar,
            "ds_bar": self.ds_bar,
            "u_bar": self.u_bar,
            "u": self.u,
            "held": self.held,
        }

    @classmethod
    def from_file(cls, path: str | os.PathLike[str], *, size: int | None = None) -> FuzzySlidingModeController:
        """Build from a controller TOML file.

        The file gives the map and the keyword arguments of the constructor::

            rulebase = "hdfsmc-table1.toml"   # relative to this file; or a lookup .csv/.json
            mode = "lookup"                   # optional
            kp = 100.0
            ki = 2.1
            gs = 0.001
            gds = 0.02
            gu = 20.0
            saturation = 5.0                  # optional
            derivative = "filtered"           # optional, with time_constant
            error_filter = 0.01               # optional (s)
            sample_time = 0.001               # optional (s); omitted: variable steps
            on_nonfinite = "hold"             # optional: "hold" (default), "raise" or "propagate"

        Parameters
        ----------
        path
            The controller file.
        size
            None for one instance, N for N instances stepped together.

        Returns
        -------
        FuzzySlidingModeController

        Raises
        ------
        RuleBaseError
            Naming the key that is missing or wrong.

        Examples
        --------
        >>> import os, tempfile
        >>> from fuzzyslide.files import save
        >>> from fuzzyslide.paper import paper_system
        >>> folder = tempfile.mkdtemp()
        >>> _ = save(paper_system(), os.path.join(folder, "table1.toml"))
        >>> with open(os.path.join(folder, "controller.toml"), "w") as handle:
        ...     for line in ['rulebase = "table1.toml"', "kp = 100.0", "ki = 2.1", "gs = 0.001",
        ...                  "gds = 0.02", "gu = 20.0"]:
        ...         print(line, file=handle)
        >>> controller = FuzzySlidingModeController.from_file(os.path.join(folder, "controller.toml"))
        >>> round(controller.step(-10.0, dt=1e-3), 12)  # as the class's example
        -16.0
        """
        from .files import load

        source = Path(path)
        try:
            data = tomllib.loads(read_input_text(source))
        except tomllib.TOMLDecodeError as exc:
            raise RuleBaseError(str(path), [("", f"not valid TOML: {exc}")]) from None
        problems = []
        for key in ("rulebase", "kp", "ki", "gs", "gds", "gu"):
            if key not in data:
                problems.append((key, f"missing key '{key}'"))
        allowed = {
            "rulebase",
            "mode",
            "kp",
            "ki",
            "gs",
            "gds",
            "gu",
            "saturation",
            "derivative",
            "time_constant",
            "error_filter",
            "lookup_grid",
            "sample_time",
            "on_nonfinite",
        }
        problems += [
            (k, f"unknown key (expected one of: {', '.join(sorted(allowed))})") for k in data if k not in allowed
        ]
        if problems:
            raise RuleBaseError(str(path), problems)
        fuzzy_map = load(source.parent / str(data.pop("rulebase")))
        try:
            return cls(fuzzy_map, size=size, **data)
        except (FuzzySlideError, TypeError) as exc:
            raise RuleBaseError(str(path), [("", str(exc))]) from None


def _table_slopes(
    table: LookupTable, along: Callable[[float], float], axis: FloatArray, f0: float, name: str
) -> tuple[float, float]:
    """A table's exact one-sided slopes at the origin along one axis: bilinear interpolation is
    linear along an axis inside a cell, so the secant to the nearest breakpoint is the slope."""
    left, right = float(axis[axis < 0.0][-1]), float(axis[axis > 0.0][0])
    if table.method == "nearest":
        tiny = 1e-9 * (right - left)
        if not along(-tiny) == f0 == along(tiny):
            raise ParameterError(
                f"FuzzySlidingModeController.equivalent_pid: expected a map with a slope at the origin, but the "
                f"nearest-node table jumps there along {name}"
            )
        return (0.0, 0.0)
    return ((f0 - along(left)) / -left, (along(right) - f0) / right)


def _richardson_slopes(along: Callable[[float], float], h: float, f0: float) -> tuple[float, float]:
    """One-sided slopes ``(left, right)`` at 0: the differences ``D`` at ``h``, ``h/2`` and ``h/4``
    extrapolated twice to zero step (Richardson), error of order ``h³`` on each smooth side."""
    slopes = []
    for sign in (-1.0, 1.0):
        d1, d2, d4 = ((along(sign * h / k) - f0) / (sign * h / k) for k in (1.0, 2.0, 4.0))
        coarse, fine = 2.0 * d2 - d1, 2.0 * d4 - d2  # first order out: errors c h² / 2 and c h² / 8
        slopes.append((4.0 * fine - coarse) / 3.0)  # second order out
    return (slopes[0], slopes[1])


_DIRECTIONS = np.linspace(0.0, 2.0 * np.pi, 72, endpoint=False)
"""The directions of the (s̄, ds̄) plane along which :meth:`FuzzySlidingModeController.equivalent_pid`
measures the map's nonlinearity at the origin."""

SAMPLE_TIME_RTOL = 1e-9
"""Two sample times closer than this (relative) are the same: :meth:`FuzzySlidingModeController.step`,
:func:`~fuzzyslide.simulate.simulate` and :func:`~fuzzyslide.control_interop.to_nlsys` compare with it."""


def _point_function(fuzzy_map: FuzzyMap, output: str) -> Callable[[float, float], float]:
    """``f(s̄, ds̄) -> ū`` in plain floats (see :meth:`~fuzzyslide.maps.FuzzyMap.point_function`)."""
    return fuzzy_map.point_function(output)


Mapping = Callable[[FloatArray, FloatArray], FloatArray]
"""``mapping(u, s) -> commands``: channel outputs ``g_u ū_i`` and surfaces ``s_i``, both (..., m), to commands."""


def sign_of_b_tilde(coupling: ArrayLike) -> Mapping:
    """Eq. (18) as the proof needs it: command ``i`` is ``|u_i| sgn(b̃_i)`` with ``b̃ = s @ coupling``.

    ``coupling[j, i]`` is the coefficient of ``s_j`` in ``b̃_i`` (for the DDMR:
    ``b̃_1 = s1 kp1 r (b41 + b51) / 2 + s2 kp2 r (b41 - b51) / L``, see docs/paper.md).
    Then ``b̃_i u_i >= 0``, which appendix B1 of the paper uses.  The default of the
    DDMR application.

    Parameters
    ----------
    coupling : array_like, shape (m, m)
        ``coupling[j, i]``: the coefficient of ``s_j`` in ``b̃_i``.

    Returns
    -------
    callable
        ``mapping(u, s) -> commands``, ``u`` and ``s`` of shape (..., m), commands of
        shape (..., m).

    Examples
    --------
    >>> mapping = sign_of_b_tilde(np.eye(2))  # b̃ = s
    >>> mapping(np.array([2.0, -3.0]), np.array([-1.0, 1.0])).tolist()
    [-2.0, 3.0]
    """
    matrix = np.asarray(coupling, dtype=np.float64)
    columns = matrix.T.tolist()

    def mapping(u: FloatArray, s: FloatArray) -> FloatArray:
        result: FloatArray = np.abs(u) * np.sign(s @ matrix)
        return result

    def scalar(u: list[float], s: list[float]) -> list[float]:
        return [abs(ui) * _sign(_dot(s, column)) for ui, column in zip(u, columns, strict=True)]

    mapping.scalar = scalar  # type: ignore[attr-defined]
    return mapping


def literal_eq18(coupling: ArrayLike) -> Mapping:
    """Eq. (18) as printed: ``u_i sgn(b̃_i)``.

    **Fails to track**: when one surface is near zero both signs follow the other, so
    one actuator can never reverse (docs/paper.md).  Kept so that the failure can be shown.

    Parameters
    ----------
    coupling : array_like, shape (m, m)
        ``coupling[j, i]``: the coefficient of ``s_j`` in ``b̃_i`` (as
        :func:`sign_of_b_tilde`).

    Returns
    -------
    callable
        ``mapping(u, s) -> commands``, ``u`` and ``s`` of shape (..., m), commands of
        shape (..., m).

    Examples
    --------
    Unlike :func:`sign_of_b_tilde`, the sign of ``u`` itself is kept:

    >>> mapping = literal_eq18(np.eye(2))  # b̃ = s
    >>> mapping(np.array([2.0, -3.0]), np.array([-1.0, 1.0])).tolist()
    [-2.0, -3.0]
    """
    matrix = np.asarray(coupling, dtype=np.float64)
    columns = matrix.T.tolist()

    def mapping(u: FloatArray, s: FloatArray) -> FloatArray:
        result: FloatArray = u * np.sign(s @ matrix)
        return result

    def scalar(u: list[float], s: list[float]) -> list[float]:
        return [ui * _sign(_dot(s, column)) for ui, column in zip(u, columns, strict=True)]

    mapping.scalar = scalar  # type: ignore[attr-defined]
    return mapping


def decoupled(mixing: ArrayLike) -> Mapping:
    """Channel outputs mixed linearly into commands: ``commands = u @ mixing.T``.

    For a differential drive with channels (v, ω) and commands (τ_R, τ_L):
    ``mixing = [[0.5, 0.5], [0.5, -0.5]]``.

    Parameters
    ----------
    mixing : array_like, shape (k, m)
        ``mixing[i, j]``: the weight of channel ``j`` in command ``i``.

    Returns
    -------
    callable
        ``mapping(u, s) -> commands``, ``u`` of shape (..., m) (``s`` is ignored),
        commands of shape (..., k).

    Examples
    --------
    >>> mapping = decoupled([[0.5, 0.5], [0.5, -0.5]])
    >>> mapping(np.array([2.0, 1.0]), np.zeros(2)).tolist()  # (u_v ± u_ω) / 2
    [1.5, 0.5]
    """
    matrix = np.asarray(mixing, dtype=np.float64)
    rows = matrix.tolist()

    def mapping(u: FloatArray, s: FloatArray) -> FloatArray:
        result: FloatArray = u @ matrix.T
        return result

    def scalar(u: list[float], s: list[float]) -> list[float]:
        return [_dot(u, row) for row in rows]

    mapping.scalar = scalar  # type: ignore[attr-defined]
    return mapping


def _dot(a: list[float], b: list[float]) -> float:
    """``a @ b`` for plain floats, summed in order."""
    total = 0.0
    for x, y in zip(a, b, strict=True):
        total += x * y
    return total


def _sign(x: float) -> float:
    """``np.sign`` for a float: -1, 0 or 1, NaN for NaN."""
    if x != x:
        return math.nan
    return float((x > 0.0) - (x < 0.0))


@dataclass
class DecentralizedFSMC:
    """Several FSMC channels combined into actuator commands by a mapping (eq. 18).

    Parameters
    ----------
    channels
        One controller per channel, at least one, all with the same ``size`` and the same
        ``sample_time``.
    mapping
        ``mapping(u, s) -> commands`` with ``u, s`` of shape (..., m).
    saturation
        Clip the commands to ``±saturation``: finite and > 0, or None (no clip).
    on_nonfinite : {"hold", "raise", "propagate"}, optional
        Given: set as every channel's policy (see
        :class:`FuzzySlidingModeController`); None (default): each channel keeps its own
        (``"hold"`` unless built otherwise).  Under ``"hold"`` a channel whose error is not
        finite gives its last finite output and keeps its surface, so the commands stay
        finite; under ``"raise"`` the error names the channel (1-based).

    Raises
    ------
    ParameterError
        If a parameter is not as described above.

    Examples
    --------
    Two channels with the map ``ū = s̄`` and unit gains (so ``u_i = e_i``), mixed into
    ``((u_1 + u_2) / 2, (u_1 - u_2) / 2)``:

    >>> from fuzzyslide.lookup import LookupTable
    >>> identity = LookupTable("s", "ds", "u", np.array([-1.0, 1.0]), np.array([-1.0, 1.0]),
    ...                        np.array([[-1.0, -1.0], [1.0, 1.0]]))
    >>> channels = [FuzzySlidingModeController(identity, kp=1.0, ki=0.0, gs=1.0, gds=0.0, gu=1.0)
    ...             for _ in range(2)]
    >>> controller = DecentralizedFSMC(channels, decoupled([[0.5, 0.5], [0.5, -0.5]]))
    >>> controller.step([0.5, 0.25], dt=0.01).tolist()
    [0.375, 0.125]
    >>> controller.step([0.5, float("nan")], dt=0.01).tolist(), controller.signals["held2"]  # channel 2 held
    ([0.375, 0.125], True)
    """

    channels: Sequence[FuzzySlidingModeController]
    mapping: Mapping
    saturation: float | None = None
    on_nonfinite: NonFinitePolicy | None = None

    def __post_init__(self) -> None:
        problems: list[str | None] = []
        channels = self.channels
        if not isinstance(channels, Sequence) or not channels:
            problems.append(f"expected channels a non-empty sequence of controllers, but got channels={channels!r}")
        else:
            wrong = [i + 1 for i, c in enumerate(channels) if not isinstance(c, FuzzySlidingModeController)]
            if wrong:
                problems.append(f"expected every channel a FuzzySlidingModeController, but channels {wrong} are not")
            else:
                sizes = [c.size for c in channels]
                if len(set(sizes)) > 1:
                    problems.append(f"expected channels of one size, but got sizes {sizes}")
                times = [c.sample_time for c in channels]
                if len(set(times)) > 1:
                    problems.append(f"expected channels of one sample_time, but got sample times {times}")
        mapping: object = self.mapping  # (typed as a callable, but given by the caller)
        if not callable(mapping):
            problems.append(f"expected mapping a callable mapping(u, s) -> commands, but got {mapping!r}")
        if self.saturation is not None:
            problem = _number_problem("saturation", self.saturation, "> 0")
            problems.append(None if problem is None else problem.replace(" (finite)", " (finite) or None (no clip)"))
        if self.on_nonfinite is not None:
            problems.append(_policy_problem(self.on_nonfinite))
        _raise_problems("DecentralizedFSMC", problems)
        if self.on_nonfinite is not None:
            for channel in self.channels:
                channel.on_nonfinite = self.on_nonfinite

    def reset(self) -> None:
        """Reset every channel."""
        for channel in self.channels:
            channel.reset()

    @property
    def sample_time(self) -> float | None:
        """The channels' common ``sample_time`` (s); None: variable steps."""
        return self.channels[0].sample_time

    def step(self, errors: ArrayLike, *, dt: float | None = None) -> FloatArray:
        """Errors of shape (..., m) in, commands of shape (..., m) out.

        Parameters
        ----------
        errors : array_like, shape (..., m)
            One tracking error per channel (leading axes: the channels' instances).
        dt
            The sample time ``Ts`` (s): finite and > 0; optional when the channels were
            built with a ``sample_time`` (see :meth:`FuzzySlidingModeController.step`).

        Returns
        -------
        ndarray, shape (..., k)
            The mapping's commands (k = m for the mappings of this module, except
            :func:`decoupled`, whose mixing matrix sets k), clipped to ``±saturation``.

        Raises
        ------
        ParameterError
            If ``dt`` is not finite and > 0, or is missing or not the channels'
            ``sample_time`` (when they have one).
        EvaluationError
            If the last axis of ``errors`` is not one per channel, or a channel raises
            one (``on_nonfinite="raise"``; the message starts with ``channel i:``).

        Examples
        --------
        >>> from fuzzyslide.lookup import LookupTable
        >>> identity = LookupTable("s", "ds", "u", np.array([-1.0, 1.0]), np.array([-1.0, 1.0]),
        ...                        np.array([[-1.0, -1.0], [1.0, 1.0]]))
        >>> channels = [FuzzySlidingModeController(identity, kp=1.0, ki=0.0, gs=1.0, gds=0.0, gu=1.0, size=2)
        ...             for _ in range(2)]
        >>> controller = DecentralizedFSMC(channels, decoupled([[0.5, 0.5], [0.5, -0.5]]), saturation=0.2)
        >>> controller.step([[0.5, 0.25], [0.0, -0.5]], dt=0.01).tolist()  # two instances
        [[0.2, 0.125], [-0.2, 0.2]]
        """
        e = np.asarray(errors, dtype=np.float64)
        channels = self.channels
        if e.shape[-1:] != (len(channels),):
            raise EvaluationError(
                f"expected errors of shape (..., {len(channels)}) (one per channel), but got shape {e.shape}"
            )
        if e.ndim == 1:  # one instance: the channels step in plain floats
            values = e.tolist()
            total = sum(values)
            if total - total != 0.0:  # some error is not finite (or the sum overflowed)
                self._refuse(values)
            outputs = []
            for k, c in enumerate(channels):
                try:
                    outputs.append(c.step(values[k], dt=dt))
                except EvaluationError as exc:  # on_nonfinite="raise": say which channel
                    raise EvaluationError(f"channel {k + 1}: {exc}") from None
            scalar = getattr(self.mapping, "scalar", None)  # the mappings above have a plain-float twin
            if scalar is not None and all(type(v) is float for v in outputs):
                commands_list = scalar(outputs, [c.s for c in self.channels])
                if self.saturation is not None:
                    limit = self.saturation
                    commands_list = [min(max(v, -limit), limit) for v in commands_list]
                return np.array(commands_list)
            u = np.array(outputs)
            s = np.array([c.s for c in self.channels])
        else:
            if not np.isfinite(e).all():
                self._refuse([e[..., k] for k in range(len(channels))])
            columns = []
            for k, c in enumerate(channels):
                try:
                    columns.append(c.step(e[..., k], dt=dt))
                except EvaluationError as exc:
                    raise EvaluationError(f"channel {k + 1}: {exc}") from None
            u = np.stack(columns, axis=-1)
            s = np.stack([c.s for c in self.channels], axis=-1)
        commands = self.mapping(u, s)
        if self.saturation is not None:
            commands = np.clip(commands, -self.saturation, self.saturation)
        return commands

    def _refuse(self, errors: list[Any]) -> None:
        """Before any channel steps: a non-finite error of a ``"raise"`` channel raises, so that
        no channel takes a sample that another refuses."""
        for k, (channel, error) in enumerate(zip(self.channels, errors, strict=True)):
            if channel.on_nonfinite == "raise" and not np.isfinite(error).all():
                raise EvaluationError(
                    f"channel {k + 1}: {_not_finite_error('the error', channel.surface.samples + 1, error)}"
                )

    @property
    def signals(self) -> dict[str, Any]:
        """Each channel's signals, names suffixed with the channel number (1-based)."""
        return {f"{k}{i + 1}": v for i, c in enumerate(self.channels) for k, v in c.signals.items()}
