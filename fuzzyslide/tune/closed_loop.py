"""Tune a controller in closed loop: differential evolution over named parameters, a generation at a time.

:func:`tune_controller` knows nothing of the plant: the caller names the parameters, bounds them,
and gives a *vectorized* cost, which receives a whole population of candidates at once (one
column each) and returns one cost per candidate.  A closed-loop cost can then simulate the
population as one batch (N plants, N controllers, each with its own parameters) instead of one
run per candidate: :mod:`fuzzyslide.ddmr.tuning` does so for the DDMR robot.  The optimizer is
:func:`scipy.optimize.differential_evolution` with ``vectorized=True`` and
``updating="deferred"`` (the population is replaced once a generation, so that each generation
is one call of the cost).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from .._typing import FloatArray
from ..errors import ParameterError

__all__ = ["PopulationCost", "TuningResult", "tune_controller"]


class PopulationCost(Protocol):
    """A vectorized cost: ``cost(parameters)`` with ``parameters`` of shape (n_params, population).

    Row ``i`` holds parameter ``i`` (in the order of the bounds given to :func:`tune_controller`)
    of every candidate; the result, shape (population,), is each candidate's cost (finite: a
    candidate that fails should get a large finite cost, not NaN or inf).

    Examples
    --------
    >>> import numpy as np
    >>> def bowl(parameters: np.ndarray) -> np.ndarray:
    ...     return np.sum(parameters**2, axis=0)
    >>> bowl(np.array([[1.0, 0.0], [2.0, 0.0]])).tolist()  # two candidates, two parameters
    [5.0, 0.0]
    """

    def __call__(self, parameters: FloatArray, /) -> FloatArray: ...


@dataclass(frozen=True)
class TuningResult:
    """What :func:`tune_controller` found, and how.

    Parameters
    ----------
    parameters
        The best candidate's parameters, by name (in the order of the bounds).
    cost
        Its cost.
    history
        The best cost after each generation (non-increasing; with ``polish``, the polished
        cost is :attr:`cost`, not in the history).
    evaluations
        Candidates evaluated (the population times the calls of the cost, plus the polish's).
    settings
        The optimizer's settings: ``seed``, ``maxiter``, ``popsize``, ``population``,
        ``polish``, ``tol``, ``mutation``, ``recombination``, ``bounds`` and ``x0``.
    message
        The optimizer's reason for stopping.

    Examples
    --------
    >>> result = TuningResult({"a": 1.0}, 0.5, (1.0, 0.5), 20, {"seed": 0}, "done")
    >>> result.parameters["a"], result.generations
    (1.0, 2)
    """

    parameters: dict[str, float]
    cost: float
    history: tuple[float, ...]
    evaluations: int
    settings: dict[str, Any] = field(default_factory=dict)
    message: str = ""

    @property
    def generations(self) -> int:
        """The generations run (the length of :attr:`history`)."""
        return len(self.history)


def _checked_bounds(bounds: Mapping[str, tuple[float, float]]) -> dict[str, tuple[float, float]]:
    """The bounds as floats, each ``low < high`` and finite; else a ParameterError naming them."""
    if not bounds:
        raise ParameterError("tune_controller: bounds: expected one or more named parameters, but got none")
    checked, problems = {}, []
    for name, pair in bounds.items():
        try:
            low, high = (float(v) for v in pair)
        except (TypeError, ValueError):
            problems.append(f"expected bounds[{name!r}] a pair (low, high), but got {pair!r}")
            continue
        if not (math.isfinite(low) and math.isfinite(high) and low < high):
            problems.append(f"expected bounds[{name!r}] finite with low < high, but got ({low!r}, {high!r})")
        checked[str(name)] = (low, high)
    if problems:
        raise ParameterError("tune_controller: " + "; ".join(problems))
    return checked


def _checked_x0(x0: Mapping[str, float] | None, bounds: dict[str, tuple[float, float]]) -> FloatArray | None:
    """The initial guess as a vector in the order of ``bounds`` (every name, inside its bounds)."""
    if x0 is None:
        return None
    if set(x0) != set(bounds):
        raise ParameterError(f"tune_controller: x0: expected the names {list(bounds)}, but got {list(x0)}")
    vector = np.array([float(x0[name]) for name in bounds])
    outside = [n for n, v in zip(bounds, vector, strict=True) if not bounds[n][0] <= v <= bounds[n][1]]
    if outside:
        raise ParameterError(f"tune_controller: x0: expected values inside the bounds, but {outside} are not")
    return vector


# tune_controller's length is its numpydoc docstring (every option documented, with an example).
def tune_controller(
    cost: PopulationCost | Callable[[FloatArray], FloatArray],
    bounds: Mapping[str, tuple[float, float]],
    *,
    seed: int = 0,
    maxiter: int = 20,
    popsize: int = 8,
    polish: bool = False,
    tol: float = 0.0,
    mutation: float | tuple[float, float] = (0.5, 1.0),
    recombination: float = 0.7,
    x0: Mapping[str, float] | None = None,
    progress: Callable[[int, float], None] | None = None,
) -> TuningResult:
    """Minimise a vectorized cost over bounded, named parameters by differential evolution.

    Runs :func:`scipy.optimize.differential_evolution` with ``vectorized=True`` and
    ``updating="deferred"``: each generation calls ``cost`` once, with the whole population
    (``popsize`` times the number of parameters, at least 5 candidates), so that a closed-loop
    cost can simulate all the candidates as one batch.  The initial population is a Latin
    hypercube of the bounds (with ``x0`` as its first member, if given).

    Parameters
    ----------
    cost : PopulationCost
        ``cost(parameters) -> costs``: ``parameters`` of shape (n_params, population), one
        row per parameter in the order of ``bounds``; returns shape (population,), finite.
    bounds
        ``{name: (low, high)}``, finite with ``low < high``; the order is the rows' order.
    seed
        The random seed (the same seed, bounds and cost give the same result).
    maxiter
        The budget: at most this many generations (>= 1).
    popsize
        The population is ``popsize`` times the number of parameters (>= 1).
    polish
        Finish with :func:`scipy.optimize.minimize` (L-BFGS-B) from the best candidate,
        calling ``cost`` with one candidate at a time (shape (n_params, 1)).  Off by
        default: a closed-loop cost is rarely smooth enough to gain from it.
    tol
        Stop early when the population's cost spread falls below ``tol`` times its mean
        (scipy's relative tolerance; 0: run the whole budget).
    mutation, recombination
        Differential evolution's settings (see scipy; the defaults are scipy's, with
        dithering of the mutation in [0.5, 1)).
    x0
        An initial guess by name (every parameter, inside its bounds): a preset known to be
        good, which the result is then no worse than.  None: none.
    progress
        Called as ``progress(generation, best_cost)`` after each generation (1-based).

    Returns
    -------
    TuningResult
        The best parameters by name, their cost, the best cost per generation, the count of
        evaluations and the settings.

    Raises
    ------
    ParameterError
        If the bounds, ``x0``, ``maxiter`` or ``popsize`` are not as described, or the cost
        returns an array of the wrong shape or a non-finite value.
    Exception
        Whatever the cost raises, as it raised it.

    Examples
    --------
    A quadratic bowl with its minimum at ``(a, b) = (1, -2)``, vectorized over the population:

    >>> import numpy as np
    >>> def bowl(p: np.ndarray) -> np.ndarray:
    ...     return (p[0] - 1.0) ** 2 + (p[1] + 2.0) ** 2
    >>> result = tune_controller(bowl, {"a": (-5.0, 5.0), "b": (-5.0, 5.0)}, seed=1, maxiter=200, polish=True)
    >>> {name: round(value, 6) for name, value in result.parameters.items()}
    {'a': 1.0, 'b': -2.0}
    >>> result.cost < 1e-12, result.settings["population"]
    (True, 16)
    >>> all(later <= earlier for earlier, later in zip(result.history, result.history[1:]))
    True
    """
    from scipy.optimize import differential_evolution

    checked = _checked_bounds(bounds)
    start = _checked_x0(x0, checked)
    if isinstance(maxiter, bool) or not isinstance(maxiter, int) or maxiter < 1:
        raise ParameterError(f"tune_controller: expected maxiter an integer >= 1, but got maxiter={maxiter!r}")
    if isinstance(popsize, bool) or not isinstance(popsize, int) or popsize < 1:
        raise ParameterError(f"tune_controller: expected popsize an integer >= 1, but got popsize={popsize!r}")
    n_params = len(checked)
    history: list[float] = []
    calls = {"candidates": 0}

    raised: list[Exception] = []

    def population_cost(x: FloatArray) -> Any:
        columns = x.reshape(n_params, -1)  # polish sends one candidate, shape (n_params,)
        try:
            values = np.asarray(cost(columns), dtype=np.float64)
            if values.shape != (columns.shape[1],) or not np.all(np.isfinite(values)):
                raise ParameterError(
                    f"tune_controller: expected the cost finite, of shape ({columns.shape[1]},), "
                    f"but got shape {values.shape} with {int(np.sum(~np.isfinite(values)))} non-finite"
                )
        except Exception as exc:  # scipy wraps it in a RuntimeError of its own: the caller's is raised instead
            raised.append(exc)
            raise
        calls["candidates"] += columns.shape[1]
        return values if x.ndim == 2 else float(values[0])

    def callback(intermediate_result: Any) -> None:
        history.append(float(intermediate_result.fun))
        if progress is not None:
            progress(len(history), history[-1])

    try:
        found = differential_evolution(
            population_cost,
            list(checked.values()),
            seed=seed,
            maxiter=maxiter,
            popsize=popsize,
            polish=polish,
            tol=tol,
            mutation=mutation,
            recombination=recombination,
            x0=start,
            init="latinhypercube",
            vectorized=True,
            updating="deferred",
            callback=callback,
        )
    except RuntimeError:
        if raised:
            raise raised[-1] from None
        raise
    settings: dict[str, Any] = {
        "seed": seed,
        "maxiter": maxiter,
        "popsize": popsize,
        "population": max(5, popsize * n_params),
        "polish": polish,
        "tol": tol,
        "mutation": mutation,
        "recombination": recombination,
        "bounds": checked,
        "x0": None if x0 is None else {name: float(x0[name]) for name in checked},
    }
    best = {name: float(v) for name, v in zip(checked, found.x, strict=True)}
    return TuningResult(best, float(found.fun), tuple(history), calls["candidates"], settings, str(found.message))
