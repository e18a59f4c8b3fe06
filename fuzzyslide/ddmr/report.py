"""Outputs of a DDMR run: metrics table, metrics.json, time-series CSV, figures laid out like the paper's."""

from __future__ import annotations

import csv
import io
import json
import os
from pathlib import Path

import numpy as np

from .._io import atomic_write_text
from .model import RobotParameters
from .scenarios import ScenarioResult

__all__ = ["format_table", "write_outputs"]

COLUMNS = [
    ("rms_position_error", "RMS pos m", "{:.4f}"),
    ("final_position_error", "final pos m", "{:.4f}"),
    ("max_heading_error", "max |θ err|", "{:.4f}"),
    ("rms_v_error", "RMS v err", "{:.4f}"),
    ("rms_w_error", "RMS ω err", "{:.4f}"),
    ("max_torque_commanded", "max|τ| cmd", "{:.2f}"),
    ("max_torque_applied", "max|τ| appl", "{:.2f}"),
    ("torque_total_variation", "TV(τ) Nm/s", "{:.0f}"),
    ("diverged", "diverged", "{}"),
]


def format_table(results: list[ScenarioResult]) -> str:
    """A fixed-width table of the metrics, one row per scenario (metrics after t = 5 s)."""
    width = max([len("map"), *(len(str(r.metrics["map"])) for r in results)])
    header = f"{'scenario':<10} {'map':<{width}} " + " ".join(f"{label:>12}" for _, label, _ in COLUMNS)
    rows = [header]
    for r in results:
        cells = " ".join(f"{fmt.format(r.metrics[key]):>12}" for key, _, fmt in COLUMNS)
        rows.append(f"{r.name:<10} {r.metrics['map']:<{width}} {cells}")
    return "\n".join(rows)


def _csv(r: ScenarioResult, p: RobotParameters) -> str:
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(
        [
            "t",
            "x",
            "y",
            "theta",
            "omega_R",
            "omega_L",
            "x_r",
            "y_r",
            "theta_r",
            "v",
            "w",
            "v_c",
            "w_c",
            "tau_R_cmd",
            "tau_L_cmd",
            "tau_R_applied",
            "tau_L_applied",
        ]
    )
    v, w = p.body_velocities(r.state[:, 3:5])
    n = len(r.t) - 1
    for k in range(n):
        writer.writerow(
            [
                f"{r.t[k]:.6g}",
                *(f"{a:.9g}" for a in r.state[k]),
                *(f"{a:.9g}" for a in r.reference[k]),
                f"{v[k]:.9g}",
                f"{w[k]:.9g}",
                *(f"{a:.9g}" for a in r.commanded_velocity[k]),
                *(f"{a:.9g}" for a in r.torque_commanded[k]),
                *(f"{a:.9g}" for a in r.torque_applied[k]),
            ]
        )
    return buffer.getvalue()


def _figure(r: ScenarioResult, p: RobotParameters, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    from ..plotting import save_figure

    t, s, ref = r.t, r.state, r.reference
    v, w = p.body_velocities(s[:, 3:5])
    figure, axes = plt.subplots(3, 2, figsize=(12, 11))
    (xy, pose), (err, vel), (rate, torque) = axes
    xy.plot(ref[:, 0], ref[:, 1], "--", label="reference")
    xy.plot(s[:, 0], s[:, 1], label="robot")
    xy.set_aspect("equal", adjustable="datalim")
    xy.set_xlabel("x (m)")
    xy.set_ylabel("y (m)")
    xy.set_title("(a) path")
    xy.legend()
    for k, name in enumerate(("x", "y", "θ")):
        pose.plot(t, ref[:, k], "--", lw=0.8)
        pose.plot(t, s[:, k], label=name)
    pose.set_title("(b) x, y, θ against the reference (dashed)")
    pose.legend()
    err.plot(t, ref[:, 0] - s[:, 0], label="e_x")
    err.plot(t, ref[:, 1] - s[:, 1], label="e_y")
    err.plot(t, np.angle(np.exp(1j * (ref[:, 2] - s[:, 2]))), label="e_θ")
    err.set_title("(c) tracking errors")
    err.legend()
    vel.plot(t[:-1], r.commanded_velocity[:, 0], "--", label="v_c")
    vel.plot(t, v, label="v")
    vel.set_title("(d) v against v_c (m/s)")
    vel.legend()
    rate.plot(t[:-1], r.commanded_velocity[:, 1], "--", label="ω_c")
    rate.plot(t, w, label="ω")
    rate.set_title("(e) ω against ω_c (rad/s)")
    rate.legend()
    torque.plot(t[:-1], r.torque_applied[:, 0], lw=0.5, label="τ_R")
    torque.plot(t[:-1], r.torque_applied[:, 1], lw=0.5, label="τ_L")
    torque.set_title("(f) applied torques (N m)")
    torque.set_xlabel("t (s)")
    torque.legend(loc="upper right")
    inset = torque.inset_axes([0.55, 0.08, 0.4, 0.35])
    zoom = (t[:-1] >= 10.0) & (t[:-1] < 10.05) if t[-1] > 10.05 else slice(0, min(50, len(t) - 1))
    inset.plot(t[:-1][zoom], r.torque_applied[zoom, 0], lw=0.8)
    inset.plot(t[:-1][zoom], r.torque_applied[zoom, 1], lw=0.8)
    inset.set_title("zoom: 50 ms", fontsize=7)
    inset.tick_params(labelsize=6)
    figure.suptitle(f"HDFSMC, scenario '{r.name}' ({r.metrics['map']})")
    figure.tight_layout()
    save_figure(figure, path)


def write_outputs(results: list[ScenarioResult], folder: str | os.PathLike[str], p: RobotParameters) -> list[Path]:
    """metrics.json (one object, or one per scenario name), ``<name>.csv`` and ``<name>.png`` per scenario."""
    out = Path(folder)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    metrics = results[0].metrics if len(results) == 1 else {r.name: r.metrics for r in results}
    written.append(atomic_write_text(out / "metrics.json", json.dumps(metrics, indent=2) + "\n"))
    for r in results:
        written.append(atomic_write_text(out / f"{r.name}.csv", _csv(r, p)))
        _figure(r, p, out / f"{r.name}.png")
        written.append(out / f"{r.name}.png")
    return written
