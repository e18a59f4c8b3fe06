"""Monte-Carlo studies: many robots with perturbed parameters and initial poses, simulated together.

The N robots and their N controllers step as one vectorized simulation
(:func:`~fuzzyslide.ddmr.scenarios.run_scenario` with arrays of parameters), shared among
processes for large N; each robot's result is the same whatever the split.
"""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from typing import Any

import numpy as np

from .._typing import FloatArray
from .metrics import window_suffix
from .model import RobotParameters
from .npc import ROBOT_START

__all__ = [
    "MAX_WORKERS",
    "MONTE_CARLO_RANGES",
    "POSE_RANGES",
    "ROBOTS_PER_WORKER",
    "TRACKING_THRESHOLD",
    "MonteCarloResult",
    "monte_carlo",
]

MONTE_CARLO_RANGES: dict[str, float] = {
    "mass": 0.2,
    "inertia": 0.2,
    "wheel_inertia": 0.2,
    "friction": 0.5,
    "wheel_radius": 0.05,
}
"""Relative half-widths of the uniform perturbations of each parameter (±20% mass, ...)."""
POSE_RANGES = (0.5, 0.5, 0.5)
"""Half-widths of the uniform perturbation of the initial pose: x, y (m), θ (rad)."""
TRACKING_THRESHOLD = 0.25
"""A robot tracks if its final position error is below this (m)."""


@dataclass
class MonteCarloResult:
    """Per-robot metrics of a Monte-Carlo study, and what was drawn.

    Parameters
    ----------
    scenario
        The scenario's name in :data:`~fuzzyslide.ddmr.scenarios.SCENARIOS`.
    seed
        The seed of the draws.
    parameters : dict of str to ndarray, each of shape (N,)
        The drawn :class:`~fuzzyslide.ddmr.model.RobotParameters` fields that were
        perturbed (:data:`MONTE_CARLO_RANGES`).
    initial_poses : ndarray, shape (N, 3)
        The drawn initial poses ``(x, y, θ)``.
    metrics
        The metrics of :func:`~fuzzyslide.ddmr.scenarios.run_scenario`, each an array of shape (N,) (the map's
        description, the duration and the window shared).

    Examples
    --------
    >>> import numpy as np
    >>> result = monte_carlo(3, seed=1, duration=0.01)
    >>> result.initial_poses.shape, result.parameters["mass"].shape
    ((3, 3), (3,))
    >>> bool(np.all(np.abs(result.parameters["mass"] / 10.0 - 1.0) <= 0.2))  # ±20% of 10 kg
    True
    """

    scenario: str
    seed: int
    parameters: dict[str, FloatArray]
    initial_poses: FloatArray
    metrics: dict[str, Any]

    @property
    def tracking_fraction(self) -> float:
        """Fraction of robots whose final position error is below :data:`TRACKING_THRESHOLD`."""
        final = np.asarray(self.metrics["final_position_error"])
        return float(np.mean(np.isfinite(final) & (final < TRACKING_THRESHOLD)))

    def summary(self) -> dict[str, Any]:
        """Tracking fraction and percentiles (5, 25, 50, 75, 95) of the final and RMS errors.

        Returns
        -------
        dict of str to Any
            Plain Python values (written to ``monte-carlo.json`` by the command line).

        Examples
        --------
        After 10 ms no robot is near the reference yet (they start about 1.6 m from it):

        >>> summary = monte_carlo(3, duration=0.01).summary()
        >>> summary["robots"], summary["tracking_fraction"]
        (3, 0.0)
        """
        out: dict[str, Any] = {
            "robots": int(self.initial_poses.shape[0]),
            "seed": self.seed,
            "tracking_fraction": self.tracking_fraction,
            "tracking_threshold_m": TRACKING_THRESHOLD,
        }
        # The diverged robots are counted, not measured: the percentiles are the others' (None if
        # every robot diverged), so that one robot gone to 10^10 m rescales nothing.
        diverged = np.asarray(self.metrics["diverged"], dtype=bool)
        times = np.asarray(self.metrics["diverged_at"], dtype=float)[diverged]
        out["duration_s"] = self.metrics["duration_s"]
        out["measured_from_s"] = self.metrics["measured_from_s"]
        out["diverged_robots"] = int(diverged.sum())
        out["first_diverged_at"] = float(times.min()) if times.size else None
        for key in ("final_position_error", "rms_position_error" + window_suffix(self.metrics["measured_from_s"])):
            values = np.asarray(self.metrics[key], dtype=float)
            if np.all(np.isnan(values)):  # every robot diverged
                out[key + "_percentiles"] = dict.fromkeys(("p5", "p25", "p50", "p75", "p95"))
                continue
            out[key + "_percentiles"] = dict(
                zip(
                    ("p5", "p25", "p50", "p75", "p95"),
                    np.nanpercentile(values, [5, 25, 50, 75, 95]).tolist(),
                    strict=True,
                )
            )
        return out


def monte_carlo(
    robots: int,
    *,
    seed: int = 0,
    scenario: str = "nominal",
    workers: int | None = None,
    **options: Any,
) -> MonteCarloResult:
    """Simulate ``robots`` robots with perturbed parameters and initial poses, all together.

    Parameters are drawn uniformly within :data:`MONTE_CARLO_RANGES` of Table 5's values,
    initial poses within :data:`POSE_RANGES` of the paper's start.  The N controllers step
    as one vectorized controller (no Python loop over robots).  ``options`` go to
    :func:`~fuzzyslide.ddmr.scenarios.run_scenario`.  The default scenario is the command
    line's (``nominal``: the perturbed parameters are the uncertainty); any of
    :data:`~fuzzyslide.ddmr.scenarios.SCENARIOS` may be given.

    Parameters
    ----------
    robots
        How many robots (N).
    seed
        Seed of the random draws (:func:`numpy.random.default_rng`).
    scenario
        The scenario's name in :data:`~fuzzyslide.ddmr.scenarios.SCENARIOS`.
    workers
        Processes to share the robots among: each simulates its share as one batch, this
        process the first (and reports ``progress`` for it).  None: one per available core
        (at most :data:`MAX_WORKERS`) when there are at least :data:`ROBOTS_PER_WORKER` robots
        per process, else 1.  Each robot's result is the same whatever the split.
    **options
        Passed to :func:`~fuzzyslide.ddmr.scenarios.run_scenario` (``duration``, ``fuzzy_map``,
        ``tuning``, ``progress``, ...).

    Returns
    -------
    MonteCarloResult
        Per-robot metrics, arrays of shape (N,).

    Raises
    ------
    ValueError
        If ``robots`` or ``workers`` is less than 1.

    Examples
    --------
    >>> result = monte_carlo(4, seed=0, duration=0.01)
    >>> result.metrics["final_position_error"].shape
    (4,)
    >>> bool((monte_carlo(4, seed=0, duration=0.01).initial_poses == result.initial_poses).all())  # reproducible
    True
    """
    if robots < 1:
        raise ValueError(f"robots must be at least 1, but got {robots}")
    rng = np.random.default_rng(seed)
    nominal = RobotParameters()
    drawn = {
        name: getattr(nominal, name) * (1 + rng.uniform(-half, half, robots))
        for name, half in MONTE_CARLO_RANGES.items()
    }
    poses = np.array(ROBOT_START) + rng.uniform(-1, 1, (robots, 3)) * np.array(POSE_RANGES)
    if workers is None:
        cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
        workers = max(1, min(cores, MAX_WORKERS, robots // ROBOTS_PER_WORKER))
    if workers < 1:
        raise ValueError(f"workers must be at least 1, but got {workers}")
    progress = options.pop("progress", None)
    shares = [k for k in np.array_split(np.arange(robots), workers) if k.size]
    jobs = [(scenario, {n: v[k] for n, v in drawn.items()}, poses[k], options) for k in shares]
    parts: list[dict[str, Any]] = []
    if len(jobs) == 1:
        parts.append(_simulate_share(*jobs[0], progress=progress))
    else:
        context = multiprocessing.get_context(
            "forkserver" if "forkserver" in multiprocessing.get_all_start_methods() else "spawn"
        )
        with ProcessPoolExecutor(max_workers=len(jobs) - 1, mp_context=context) as pool:
            futures = [pool.submit(_simulate_share, *job) for job in jobs[1:]]
            parts.append(_simulate_share(*jobs[0], progress=progress))
            parts += [future.result() for future in futures]
    metrics: dict[str, Any] = {"map": parts[0]["map"]}
    for key, value in parts[0].items():  # per-robot arrays joined; the map, duration and window shared
        if np.ndim(value) != 0:
            metrics[key] = np.concatenate([np.atleast_1d(part[key]) for part in parts])
        elif key != "map":
            metrics[key] = value
    return MonteCarloResult(scenario, seed, drawn, poses, metrics)


MAX_WORKERS = 8
"""At most this many processes for one Monte-Carlo study."""
ROBOTS_PER_WORKER = 250
"""A process is worth starting (about 0.5 s) for at least this many robots."""


def _simulate_share(
    scenario: str,
    parameters: dict[str, Any],
    poses: FloatArray,
    options: dict[str, Any],
    progress: Callable[[int, int], None] | None = None,
) -> dict[str, Any]:
    """One process's share of a Monte-Carlo study: its robots' metrics."""
    from .scenarios import run_scenario  # here: scenarios re-exports this module's names

    result = run_scenario(
        scenario, parameters=RobotParameters(**parameters), initial_poses=poses, progress=progress, **options
    )
    return result.metrics
