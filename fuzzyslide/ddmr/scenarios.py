"""The paper's four simulations (Figs. 6-9): HDFSMC = NPC (upper level) + DFSMC (lower level).

Timing of NOTES.md: controller sampled at Ts = 1 ms (zero-order hold), plant integrated by RK4
at 0.1 ms, 20 s.  The state is augmented with the reference robot's position (integrated with
it), so that the reference and the robot share one integrator.
"""

from __future__ import annotations

import math
from collections.abc import Callable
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
from .model import RobotParameters, dynamics, measurement_noise
from .npc import REFERENCE_START, ROBOT_START, position_errors, reference_velocities, velocity_commands

__all__ = ["PAPER_GAINS", "SCENARIOS", "Scenario", "ScenarioResult", "run_scenario"]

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


def _disturbance(scenario: Scenario) -> Callable[[float], FloatArray]:
    def d(t: float) -> FloatArray:
        on = scenario.disturbance if (3.0 <= t < 3.5 or 8.0 <= t < 8.5) else 0.0
        return np.array([on, on])

    return d


def run_scenario(
    name: str,
    *,
    fuzzy_map: MamdaniSystem | LookupTable | None = None,
    mode: Literal["inference", "lookup"] = "lookup",
    mapping: Literal["sign", "decoupled", "literal"] = "sign",
    g2_form: Literal["matrix", "elementwise"] = "matrix",
    npc_law: Literal["printed", "kanayama"] = "printed",
    sample_time: float = 1e-3,
    substeps: int = 10,
    duration: float = 20.0,
    parameters: RobotParameters | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> ScenarioResult:
    """Run one of :data:`SCENARIOS`.

    Parameters
    ----------
    fuzzy_map
        The DFSMC's map; default: the paper's Table 2 (``mode="lookup"``) or the Table 1
        rule base (``mode="inference"``).
    mapping
        Eq. (18): ``sign`` (|ū| sgn b̃, the default), ``decoupled``, ``literal`` (fails).
    """
    scenario = SCENARIOS[name]
    p = parameters or RobotParameters()
    if fuzzy_map is None:
        fuzzy_map = load(RULEBASES / ("paper-table2.csv" if mode == "lookup" else "hdfsmc-table1.toml"))
    description = f"{mode}: {getattr(fuzzy_map, 'name', '') or 'fuzzy map'}"
    channels = [
        FuzzySlidingModeController(
            fuzzy_map,
            mode=mode,
            kp=PAPER_GAINS["kp"][k],
            ki=PAPER_GAINS["ki"][k],
            gs=PAPER_GAINS["gs"][k],
            gds=PAPER_GAINS["gds"][k],
            gu=PAPER_GAINS["gu"][k],
        )
        for k in range(2)
    ]
    coupling = p.b_tilde_coupling(PAPER_GAINS["kp"])
    combine = {
        "sign": sign_of_b_tilde(coupling),
        "literal": literal_eq18(coupling),
        "decoupled": decoupled([[0.5, 0.5], [0.5, -0.5]]),
    }[mapping]
    dfsmc = DecentralizedFSMC(channels, combine, saturation=scenario.saturation)
    disturbance = _disturbance(scenario)
    commanded: list[tuple[float, float]] = []
    applied: list[FloatArray] = []

    def plant(t: float, x: FloatArray, u: FloatArray, _: Any) -> FloatArray:
        robot = dynamics(t, x[:5], u, p, uncertain=scenario.uncertain, g2_form=g2_form)
        v_r = 0.8
        theta_r = REFERENCE_START[2] + 0.8 * math.sin(t)
        return np.concatenate([robot, [v_r * math.cos(theta_r), v_r * math.sin(theta_r)]])

    def controller(t: float, x: FloatArray) -> tuple[FloatArray, dict[str, float]]:
        measured = x[:5] + (measurement_noise(t, x[:5]) if scenario.uncertain else 0.0)
        reference = np.array([x[5], x[6], REFERENCE_START[2] + 0.8 * math.sin(t)])
        v_r, w_r = reference_velocities(t)
        errors = position_errors(reference, measured[:3])
        v_c, w_c = velocity_commands(errors, v_r, w_r, PAPER_GAINS["npc"], law=npc_law)
        v_m, w_m = p.body_velocities(measured[3:5])
        torque = dfsmc.step(np.array([float(v_c) - float(v_m), float(w_c) - float(w_m)]), dt=sample_time)
        commanded.append((float(v_c), float(w_c)))
        applied.append(torque + disturbance(t))
        return torque, {}

    x0 = np.array([*ROBOT_START, 0.0, 0.0, REFERENCE_START[0], REFERENCE_START[1]])
    result = simulate(
        plant,
        x0,
        controller,
        duration=duration,
        sample_time=sample_time,
        substeps=substeps,
        input_disturbance=disturbance,
        progress=progress,
    )
    t = result.t
    reference = np.stack([result.x[:, 5], result.x[:, 6], REFERENCE_START[2] + 0.8 * np.sin(t)], axis=1)
    out = ScenarioResult(
        name=name,
        map_description=description,
        t=t,
        state=result.x[:, :5],
        reference=reference,
        commanded_velocity=np.array(commanded),
        torque_commanded=result.u,
        torque_applied=np.array(applied),
    )
    out.metrics = _metrics(out, p)
    return out


def _metrics(r: ScenarioResult, p: RobotParameters) -> dict[str, Any]:
    after = r.t >= METRICS_FROM
    position = np.hypot(r.reference[:, 0] - r.state[:, 0], r.reference[:, 1] - r.state[:, 1])
    heading = np.angle(np.exp(1j * (r.reference[:, 2] - r.state[:, 2])))
    v, w = p.body_velocities(r.state[:-1, 3:5])
    after_u = r.t[:-1] >= METRICS_FROM
    duration = float(r.t[-1] - r.t[0])
    variation = float(np.sum(np.abs(np.diff(r.torque_commanded, axis=0)))) / duration
    diverged = bool(not np.all(np.isfinite(position)) or position[after].max(initial=0.0) > DIVERGENCE_DISTANCE)
    return {
        "map": r.map_description,
        "rms_position_error": float(np.sqrt(np.mean(position[after] ** 2))) if after.any() else math.nan,
        "final_position_error": float(position[-1]),
        "max_heading_error": float(np.abs(heading[after]).max()) if after.any() else math.nan,
        "rms_v_error": float(np.sqrt(np.mean((r.commanded_velocity[after_u, 0] - v[after_u]) ** 2)))
        if after_u.any()
        else math.nan,
        "rms_w_error": float(np.sqrt(np.mean((r.commanded_velocity[after_u, 1] - w[after_u]) ** 2)))
        if after_u.any()
        else math.nan,
        "max_torque_commanded": float(np.abs(r.torque_commanded).max()),
        "max_torque_applied": float(np.abs(r.torque_applied).max()),
        "torque_total_variation": variation,
        "diverged": diverged,
    }
