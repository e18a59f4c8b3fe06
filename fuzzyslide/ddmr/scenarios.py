"""The paper's four simulations (Figs. 6-9): HDFSMC = NPC (upper level) + DFSMC (lower level).

Timing of NOTES.md: controller sampled at Ts = 1 ms (zero-order hold), plant integrated by RK4
at 0.1 ms, 20 s.  The state is augmented with the reference robot's position (integrated with
it), so that the reference and the robot share one integrator.
"""

from __future__ import annotations

import contextlib
import math
import multiprocessing
import os
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import numpy as np

from .._typing import FloatArray
from ..engine import MamdaniSystem
from ..files import load
from ..fsmc import DecentralizedFSMC, FuzzySlidingModeController, decoupled, literal_eq18, sign_of_b_tilde
from ..lookup import LookupTable
from ..simulate import simulate
from .baselines import BoundaryLayerSMC, PIVelocityLoop
from .model import RobotParameters, RobotPlant, _noise
from .npc import REFERENCE_START, ROBOT_START, _commands, _errors, reference_velocities

__all__ = [
    "PAPER_GAINS",
    "SCENARIOS",
    "TUNINGS",
    "MonteCarloResult",
    "Scenario",
    "ScenarioResult",
    "monte_carlo",
    "run_scenario",
]

RULEBASES = Path(__file__).resolve().parents[2] / "rulebases"
DIVERGENCE_DISTANCE = 5.0
"""A run whose position error exceeds this (m) after t = 5 s is flagged as diverged."""
METRICS_FROM = 5.0
"""Metrics are taken on the true state after this time (s), as in NOTES.md."""


@dataclass(frozen=True)
class Scenario:
    """What a run includes (Figs. 6-9)."""

    uncertain: bool = False
    saturation: float | None = None
    disturbance: float = 0.0


SCENARIOS: dict[str, Scenario] = {
    "nominal": Scenario(),
    "uncertain": Scenario(uncertain=True),
    "saturated": Scenario(uncertain=True, saturation=5.0),
    "disturbed": Scenario(uncertain=True, saturation=5.0, disturbance=3.0),
}
"""(a) nominal; (b) eq. (23); (c) as (b) with ±5 N m; (d) as (c) plus 3 N m on both wheels in
[3, 3.5) and [8, 8.5) s, added after the clip."""

PAPER_GAINS: dict[str, Any] = {
    "npc": (2.0, 10.0),  # γ1, γ2
    "kp": (100.0, 100.0),
    "ki": (2.1, 10.2),
    "gs": (0.001, 0.001),
    "gds": (0.02, 0.02),
    "gu": (20.0, 20.0),
}
"""Table 5's control parameters."""

TUNINGS: dict[str, dict[str, Any]] = {
    "paper": {},
    "smooth": {
        "mapping": "decoupled",
        "gs": (0.02, 0.02),
        "gds": (0.0001, 0.0001),
        "derivative": "filtered",
        "time_constant": 0.01,
    },
}
"""Options that differ from the paper's controller (Table 5 gains, eq. (18) read as
``|ū| sgn b̃``, ṡ by the plain difference), by preset name.  Keys: ``kp``, ``ki``, ``gs``,
``gds``, ``gu`` (pairs, one per channel), ``derivative``, ``time_constant``, ``error_filter``
and ``mapping``.

``smooth`` removes the chattering; each change is needed (README, "Chattering, measured and
cured", has the measurements):

- ``mapping="decoupled"``: ``|ū_i| sgn(b̃_i)`` flips a wheel's torque whenever b̃_i crosses
  zero, which the measurement noise makes it do every few samples: a sign function, so it
  switches by construction.  Mixing the channels linearly (τ_R, τ_L = (u_v ± u_ω)/2) is
  continuous.  With the sign mapping kept, no setting of the gains below cut the total
  variation more than 2x.
- ``gds`` 0.02 -> 0.0001 and ``derivative="filtered"`` with a 10 ms low-pass: with the paper's
  gds the ṡ̄ input sits at ±1 (the derivative path's gain per sample is far above 1), so the
  fuzzy map is driven as a relay.  Here ṡ̄ stays in the map's linear range.  Unfiltered, the
  same small gds still chatters (the difference quotient of noisy s).
- ``gs`` 0.001 -> 0.02: gives back the proportional action that the derivative path carried,
  so that the tracking error stays within the paper run's (the surface gains kp, ki and the
  output gain gu are the paper's).
"""


@dataclass
class ScenarioResult:
    """Time series and metrics of one run."""

    name: str
    map_description: str
    t: FloatArray
    state: FloatArray
    reference: FloatArray
    commanded_velocity: FloatArray
    torque_commanded: FloatArray
    torque_applied: FloatArray
    metrics: dict[str, Any] = field(default_factory=dict)


def _disturbance(scenario: Scenario) -> Callable[[float], float]:
    """The torque pulse added to both wheels (N m) at time t."""

    def d(t: float) -> float:
        return scenario.disturbance if (3.0 <= t < 3.5 or 8.0 <= t < 8.5) else 0.0

    return d


def run_scenario(
    name: str,
    *,
    fuzzy_map: MamdaniSystem | LookupTable | None = None,
    mode: Literal["inference", "lookup"] = "lookup",
    mapping: Literal["sign", "decoupled", "literal"] | None = None,
    g2_form: Literal["matrix", "elementwise"] = "matrix",
    npc_law: Literal["printed", "kanayama"] = "printed",
    tuning: str = "paper",
    controller: Literal["hdfsmc", "pi", "smc"] = "hdfsmc",
    sample_time: float = 1e-3,
    substeps: int = 10,
    duration: float = 20.0,
    parameters: RobotParameters | None = None,
    initial_poses: FloatArray | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> ScenarioResult:
    """Run one of :data:`SCENARIOS`.

    Parameters
    ----------
    fuzzy_map
        The DFSMC's map; default: the paper's Table 2 (``mode="lookup"``) or the Table 1
        rule base (``mode="inference"``).
    mapping
        Eq. (18): ``sign`` (|ū| sgn b̃), ``decoupled``, ``literal`` (fails); None: the
        tuning's (``sign`` for ``paper``).
    parameters, initial_poses
        The true robot(s): parameters may hold arrays of shape (N,) with ``initial_poses``
        of shape (N, 3), to simulate N robots together (the controller keeps the nominal model).
    """
    scenario = SCENARIOS[name]
    nominal = RobotParameters()
    p = parameters or nominal
    if fuzzy_map is None:
        fuzzy_map = load(RULEBASES / ("paper-table2.csv" if mode == "lookup" else "hdfsmc-table1.toml"))
    description = f"{mode}: {getattr(fuzzy_map, 'name', '') or 'fuzzy map'}"
    if tuning not in TUNINGS:
        raise ValueError(f"unknown tuning '{tuning}'; expected one of: {', '.join(TUNINGS)}")
    overrides = TUNINGS[tuning]
    size = None if initial_poses is None or np.ndim(initial_poses) == 1 else int(np.shape(initial_poses)[0])
    gains = {key: overrides.get(key, PAPER_GAINS[key]) for key in ("kp", "ki", "gs", "gds", "gu")}
    channels = [
        FuzzySlidingModeController(
            fuzzy_map,
            mode=mode,
            kp=gains["kp"][k],
            ki=gains["ki"][k],
            gs=gains["gs"][k],
            gds=gains["gds"][k],
            gu=gains["gu"][k],
            derivative=overrides.get("derivative", "difference"),
            time_constant=overrides.get("time_constant", 0.0),
            error_filter=overrides.get("error_filter", 0.0),
            size=size,
        )
        for k in range(2)
    ]
    if tuning != "paper":
        description += f", tuning {tuning}"
    # The controller knows the nominal robot (b̃ and the measured velocities use it).
    coupling = nominal.b_tilde_coupling(gains["kp"])
    mappings = {
        "sign": sign_of_b_tilde(coupling),
        "literal": literal_eq18(coupling),
        "decoupled": decoupled([[0.5, 0.5], [0.5, -0.5]]),
    }
    chosen = mapping or overrides.get("mapping", "sign")
    if chosen not in mappings:
        raise ValueError(f"mapping must be one of {', '.join(mappings)}, but got {chosen!r}")
    combine = mappings[chosen]
    lower: Any
    if controller == "hdfsmc":
        lower = DecentralizedFSMC(channels, combine, saturation=scenario.saturation)
    elif controller == "pi":
        lower = PIVelocityLoop(saturation=scenario.saturation, size=size)
        description = "PI velocity loop"
    elif controller == "smc":
        lower = BoundaryLayerSMC(saturation=scenario.saturation, size=size)
        description = "SMC, boundary layer"
    else:
        raise ValueError(f"controller must be 'hdfsmc', 'pi' or 'smc', but got {controller!r}")
    disturbance = _disturbance(scenario)
    plant = RobotPlant(
        p,
        uncertain=scenario.uncertain,
        g2_form=g2_form,
        disturbance=disturbance if scenario.disturbance else None,  # none: no call per RK4 step
        substeps=substeps,
    )
    commanded: list[Any] = []
    applied: list[Any] = []
    gains_npc = PAPER_GAINS["npc"]
    half_r, r_over_l = nominal.wheel_radius / 2, nominal.wheel_radius / nominal.track

    def control_law(t: float, x: FloatArray) -> FloatArray:
        # Component by component: plain floats for one robot, arrays of shape (N,) for N.
        if size is None:
            x1, x2, x3, x4, x5, x_r, y_r = x.tolist()
            sin: Callable[[Any], Any] = math.sin
            cos: Callable[[Any], Any] = math.cos
        else:
            x1, x2, x3, x4, x5, x_r, y_r = (x[..., k] for k in range(7))
            sin, cos = np.sin, np.cos
        if scenario.uncertain:  # the controller sees the measured state
            n1, n2, n3, n4, n5 = _noise(t, x2, x3, x4, x5, sin, cos)
            x1, x2, x3, x4, x5 = x1 + n1, x2 + n2, x3 + n3, x4 + n4, x5 + n5
        v_r, w_r = reference_velocities(t)
        e1, e2, e3 = _errors(x_r, y_r, REFERENCE_START[2] + 0.8 * math.sin(t), x1, x2, x3, sin, cos)
        v_c, w_c = _commands(e1, e2, e3, v_r, w_r, gains_npc, npc_law, sin, cos)
        e_v, e_w = v_c - half_r * (x4 + x5), w_c - r_over_l * (x4 - x5)
        errors = np.array([e_v, e_w]) if size is None else np.stack([e_v, e_w], axis=-1)
        torque: FloatArray = lower.step(errors, dt=sample_time)
        commanded.append((v_c, w_c))
        applied.append(torque + disturbance(t) if scenario.disturbance else torque)
        return torque

    poses = np.asarray(ROBOT_START if initial_poses is None else initial_poses, dtype=np.float64)
    x0 = np.concatenate(
        [poses, np.zeros((*poses.shape[:-1], 2)), np.broadcast_to(REFERENCE_START[:2], (*poses.shape[:-1], 2))],
        axis=-1,
    )

    # N robots: the diverged ones are flagged by the metrics; numpy's overflow warnings on their
    # rows would say nothing more.
    def quiet() -> contextlib.AbstractContextManager[Any]:
        return contextlib.nullcontext() if size is None else np.errstate(over="ignore", invalid="ignore")

    with quiet():
        result = simulate(
            None,
            x0,
            control_law,
            duration=duration,
            sample_time=sample_time,
            progress=progress,
            propagate=plant.propagate,
            # One robot: a non-finite state ends the run (flagged below). N robots: the diverged ones
            # carry NaN in their own rows and are flagged by the metrics; the others go on.
            on_nonfinite="stop" if size is None else "continue",
        )
    kept = result.u.shape[0]
    t = result.t
    theta_r = REFERENCE_START[2] + 0.8 * np.sin(t)
    reference = np.stack(
        [
            result.x[..., 5],
            result.x[..., 6],
            np.broadcast_to(theta_r.reshape(-1, *([1] * (poses.ndim - 1))), result.x.shape[:-1]),
        ],
        axis=-1,
    )
    out = ScenarioResult(
        name=name,
        map_description=description,
        t=t,
        state=result.x[..., :5],
        reference=reference,
        commanded_velocity=np.moveaxis(np.array(commanded[:kept], dtype=np.float64), 1, -1),
        torque_commanded=result.u,
        torque_applied=np.array(applied[:kept]),
    )
    with quiet():
        out.metrics = _metrics(out, p)
    if result.stopped_at is not None:  # the state became non-finite: that is divergence
        out.metrics["diverged"] = (
            True if np.ndim(out.metrics["diverged"]) == 0 else np.ones_like(out.metrics["diverged"])
        )
        out.metrics["stopped_at"] = result.stopped_at
    return out


def _metrics(r: ScenarioResult, p: RobotParameters) -> dict[str, Any]:
    """Metrics on the true state after :data:`METRICS_FROM`; arrays of shape (N,) for N robots."""
    after = r.t >= METRICS_FROM
    position = np.hypot(r.reference[..., 0] - r.state[..., 0], r.reference[..., 1] - r.state[..., 1])
    heading = np.angle(np.exp(1j * (r.reference[..., 2] - r.state[..., 2])))
    v, w = p.body_velocities(r.state[:-1, ..., 3:5])
    after_u = r.t[:-1] >= METRICS_FROM
    duration = float(r.t[-1] - r.t[0])

    def rms(values: FloatArray) -> Any:
        return np.sqrt(np.mean(values**2, axis=0)) if values.shape[0] else np.nan * np.ones(values.shape[1:])

    late = position[after]
    diverged = ~np.all(np.isfinite(position), axis=0) | (
        np.max(late, axis=0, initial=0.0) > DIVERGENCE_DISTANCE if late.shape[0] else False
    )
    metrics = {
        "rms_position_error": rms(late),
        "final_position_error": position[-1],
        "max_heading_error": np.max(np.abs(heading[after]), axis=0) if after.any() else np.nan * position[-1],
        "rms_v_error": rms(r.commanded_velocity[after_u, ..., 0] - v[after_u]),
        "rms_w_error": rms(r.commanded_velocity[after_u, ..., 1] - w[after_u]),
        "max_torque_commanded": np.max(np.abs(r.torque_commanded), axis=(0, -1)),
        "max_torque_applied": np.max(np.abs(r.torque_applied), axis=(0, -1)),
        "torque_total_variation": np.sum(np.abs(np.diff(r.torque_commanded, axis=0)), axis=(0, -1)) / duration,
        "diverged": diverged,
    }
    if np.ndim(metrics["final_position_error"]) == 0:
        metrics = {k: (bool(v) if k == "diverged" else float(v)) for k, v in metrics.items()}
    return {"map": r.map_description, **metrics}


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
    """Per-robot metrics of a Monte-Carlo study, and what was drawn."""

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
        """Tracking fraction and percentiles (5, 25, 50, 75, 95) of the final and RMS errors."""
        out: dict[str, Any] = {
            "robots": int(self.initial_poses.shape[0]),
            "seed": self.seed,
            "tracking_fraction": self.tracking_fraction,
            "tracking_threshold_m": TRACKING_THRESHOLD,
        }
        for key in ("final_position_error", "rms_position_error"):
            values = np.asarray(self.metrics[key], dtype=float)
            if np.all(np.isnan(values)):  # a horizon shorter than METRICS_FROM has no RMS
                out[key + "_percentiles"] = dict.fromkeys(("p5", "p25", "p50", "p75", "p95"), float("nan"))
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
    :func:`run_scenario`.  The default scenario is the command line's (``nominal``: the
    perturbed parameters are the uncertainty); any of :data:`SCENARIOS` may be given.

    Parameters
    ----------
    workers
        Processes to share the robots among: each simulates its share as one batch, this
        process the first (and reports ``progress`` for it).  None: one per available core
        (at most :data:`MAX_WORKERS`) when there are at least :data:`ROBOTS_PER_WORKER` robots
        per process, else 1.  Each robot's result is the same whatever the split.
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
    for key in parts[0]:
        if key != "map":
            metrics[key] = np.concatenate([np.atleast_1d(part[key]) for part in parts])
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
    result = run_scenario(
        scenario, parameters=RobotParameters(**parameters), initial_poses=poses, progress=progress, **options
    )
    return result.metrics
