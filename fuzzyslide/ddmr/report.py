"""Outputs of a DDMR run: metrics table, metrics.json, time-series CSV, figures laid out like the paper's."""

from __future__ import annotations

import csv
import io
import json
import os
from pathlib import Path
from typing import Any

import numpy as np

from .._io import atomic_write_text
from .._typing import FloatArray
from ..plotting import save_figure
from .metrics import DIVERGENCE_DISTANCE, METRICS_FROM, window_suffix
from .model import RobotParameters
from .montecarlo import TRACKING_THRESHOLD, MonteCarloResult
from .scenarios import ScenarioResult

__all__ = ["compare_figure", "format_table", "monte_carlo_figure", "scenario_figure", "write_outputs"]

COLUMNS = [
    ("rms_position_error", True, "RMS e_pos (m)", "", "{:.4f}"),
    ("final_position_error", False, "e_pos (m)", "at the end", "{:.4f}"),
    ("max_heading_error", True, "max |e_θ| (rad)", "", "{:.4f}"),
    ("rms_v_error", True, "RMS e_v (m/s)", "", "{:.4f}"),
    ("rms_w_error", True, "RMS e_ω (rad/s)", "", "{:.4f}"),
    ("max_torque_commanded", False, "max |τ| (N m)", "commanded", "{:.2f}"),
    ("max_torque_applied", False, "max |τ| (N m)", "applied", "{:.2f}"),
    ("torque_total_variation", False, "TV(τ)/T (N m/s)", "commanded", "{:.0f}"),
]
"""The table's metric columns: the metric's key (without the window's suffix), whether it is
measured after the window's start (then its second header line says "after 5 s"), the two
header lines (quantity and unit; when), the number format."""
NOT_MEASURED = "–"
"""The cell of a metric that was not measured (a diverged run's, or an empty window's)."""


def _window(metrics: dict[str, Any]) -> float:
    return float(metrics["measured_from_s"])


def format_table(results: list[ScenarioResult]) -> str:
    """A fixed-width table of the metrics, one row per run, with notes below it.

    Two header lines per column: the quantity with its unit, and when it is measured (the
    error metrics "after 5 s", or after half the run for a run shorter than 10 s: see
    :func:`~fuzzyslide.ddmr.metrics.measurement_start`).  A diverged run shows
    "diverged at t = ... s" and no metric (:data:`NOT_MEASURED`).

    Parameters
    ----------
    results
        The runs (their ``metrics`` as :func:`~fuzzyslide.ddmr.scenarios.run_scenario` sets them).

    Examples
    --------
    >>> from fuzzyslide.ddmr.scenarios import run_scenario
    >>> print(format_table([run_scenario("nominal", duration=0.01)]).splitlines()[1].split()[:2])
    ['after', '0.005']
    """
    starts = sorted({_window(r.metrics) for r in results})
    window = f"after {starts[0]:g} s" if len(starts) == 1 else "after t_m (notes)"
    head = [("scenario", ""), ("map", "")]
    head += [(label, window if windowed else when) for _, windowed, label, when, _ in COLUMNS]
    head.append(("divergence", ""))
    rows, notes = [], []
    for r in results:
        m = r.metrics
        suffix = window_suffix(_window(m))
        cells = [r.name, str(m["map"])]
        for key, windowed, _, _, fmt in COLUMNS:
            value = m[key + suffix] if windowed else m[key]
            cells.append(NOT_MEASURED if value is None else fmt.format(value))
        cells.append(f"diverged at t = {m['diverged_at']:.3f} s" if m["diverged"] else "none")
        rows.append(cells)
        if m.get("not_measured") and not m["diverged"]:
            notes.append(f"{NOT_MEASURED} in '{r.name}' ({m['map']}): not measured: {m['not_measured']}.")
    titles, whens = [h[0] for h in head], [h[1] for h in head]
    widths = [max(len(cell) for cell in column) for column in zip(titles, whens, *rows, strict=True)]

    def line(cells: list[str]) -> str:
        last = len(cells) - 1  # the names and the divergence left-aligned, the numbers right-aligned
        pairs = enumerate(zip(cells, widths, strict=True))
        return "  ".join(f"{c:<{w}}" if k < 2 or k == last else f"{c:>{w}}" for k, (c, w) in pairs).rstrip()

    lines = [line(titles), line(whens), *(line(cells) for cells in rows)]
    for start in starts:
        if start < METRICS_FROM:
            notes.append(
                f"'after {start:g} s': a run of {2 * start:g} s is shorter than {2 * METRICS_FROM:g} s, so its error "
                f"metrics are taken over its second half (from {start:g} s), not after {METRICS_FROM:g} s."
            )
        if len(starts) > 1:
            names = ", ".join(f"'{r.name}'" for r in results if _window(r.metrics) == start)
            notes.append(f"t_m = {start:g} s for {names}.")
    if any(r.metrics["diverged"] for r in results):
        notes.append(
            f"{NOT_MEASURED}: a diverged run reports no metric; diverged = position error above "
            f"{DIVERGENCE_DISTANCE:g} m in the metrics window, or a non-finite state."
        )
    return "\n".join([*lines, *(f"  note: {n}" for n in notes)])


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


REFERENCE_STYLE: dict[str, Any] = {"ls": "--", "lw": 1.8, "alpha": 0.9, "zorder": 2}
"""A reference or a command: dashed and wide, under its measured signal, in the same colour."""
MEASURED_STYLE: dict[str, Any] = {"ls": "-", "lw": 0.9, "zorder": 3}
"""A measured signal: solid and thin, over its reference, so that both show where they coincide."""
DIVERGED_STYLE: dict[str, Any] = {"color": "red", "ls": ":", "lw": 1.2, "zorder": 4}
"""The vertical line at the time a run diverged."""
ZOOM_START, ZOOM_LENGTH = 10.0, 0.05
"""Panel (h): the applied torques over 50 ms from t = 10 s (the last 50 ms of a shorter run)."""
MEAN_WINDOW = 0.05
"""Panel (g): the torques' moving mean over 50 ms, drawn over the chattering raw signals."""


def pyplot() -> Any:
    from ..plotting import pyplot

    return pyplot()


def _legend(ax: Any, **options: Any) -> None:
    """A legend outside the axes, on their right, so that it covers no data; its keys opaque."""
    legend = ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0, fontsize="small", **options)
    for handle in legend.legend_handles:  # a faint raw trace still gets a key that shows its colour
        handle.set_alpha(1.0)
        if hasattr(handle, "get_linewidth") and handle.get_linewidth() < 1.0:
            handle.set_linewidth(1.5)


def _kept(r: ScenarioResult) -> int:
    """How many samples to plot: all of a run, or a diverged run's up to its divergence time."""
    at = r.metrics.get("diverged_at")
    return len(r.t) if not r.metrics.get("diverged") or at is None else int(np.searchsorted(r.t, at, side="right"))


def _path_limits(ax: Any, reference: FloatArray, paths: list[FloatArray], capped: bool) -> None:
    """Limits of an x-y panel: the reference and the plotted paths, plus 5%; equal scales.

    ``capped`` (some run diverged): never beyond :data:`DIVERGENCE_DISTANCE` around the
    reference's extent, whatever the plotted part of a diverged path holds.
    """
    for k, set_limits in enumerate((ax.set_xlim, ax.set_ylim)):
        values = np.concatenate([reference[:, k], *(p[:, k] for p in paths)])
        values = values[np.isfinite(values)]
        low, high = float(values.min()), float(values.max())
        if capped:
            low = max(low, float(np.nanmin(reference[:, k])) - DIVERGENCE_DISTANCE)
            high = min(high, float(np.nanmax(reference[:, k])) + DIVERGENCE_DISTANCE)
        pad = 0.05 * max(high - low, 1e-9)
        set_limits(low - pad, high + pad)
    ax.set_aspect("equal", adjustable="box")


def _cap(ax: Any, low: float, high: float) -> None:
    """Narrow the y axis to at most [low, high] (a diverged run's signals would rescale it); say so."""
    current = ax.get_ylim()
    capped = (max(current[0], low), min(current[1], high))
    if capped != current:
        ax.set_ylim(*capped)
        ax.set_title(ax.get_title() + "\n(axis clipped: the diverging signal leaves it)", fontsize="medium")


def _around(values: FloatArray, floor: float) -> tuple[float, float]:
    """The range of a reference or command signal, widened by half its span (at least ``floor``)."""
    finite = values[np.isfinite(values)]
    low, high = (float(finite.min()), float(finite.max())) if finite.size else (-floor, floor)
    margin = max(0.5 * (high - low), floor)
    return low - margin, high + margin


def _draw_path(xy: Any, r: ScenarioResult, s: FloatArray, diverged_at: float | None) -> None:
    """Panel (a) of :func:`scenario_figure`: the path against the reference's."""
    xy.plot(r.reference[:, 0], r.reference[:, 1], color="C0", label="reference", **REFERENCE_STYLE)
    xy.plot(s[:, 0], s[:, 1], color="C0", label="robot", **MEASURED_STYLE)
    xy.plot(*r.reference[0, :2], "o", color="C0", mfc="none", label="reference start")
    xy.plot(*s[0, :2], "o", color="C0", label="robot start")
    if diverged_at is not None:
        xy.plot(*s[-1, :2], "X", color="red", ms=9, zorder=5, label=f"diverged at t = {diverged_at:.3f} s")
    _path_limits(xy, r.reference, [s[:, :2]], capped=diverged_at is not None)
    xy.set(xlabel="x (m)", ylabel="y (m)", title="(a) path")


def _draw_torques(torque: Any, zoom: Any, r: ScenarioResult, tu: FloatArray, applied: FloatArray) -> None:
    """Panels (g) and (h) of :func:`scenario_figure`: the applied torques, their mean, a zoom."""
    width = max(1, round(MEAN_WINDOW / (r.t[1] - r.t[0]))) if len(r.t) > 1 else 1
    for k, (name, colour, mean_width) in enumerate((("τ_R", "C0", 2.6), ("τ_L", "C1", 1.0))):
        torque.plot(tu, applied[:, k], color=colour, lw=0.4, alpha=0.3, label=f"{name} (applied)")
        if len(tu) >= width:  # the mean over the chattering: τ_R wide under τ_L thin, both show
            mean = np.convolve(applied[:, k], np.ones(width) / width, mode="valid")
            torque.plot(tu[width - 1 :] - (width - 1) / 2 * (r.t[1] - r.t[0]), mean, color=colour, lw=mean_width,
                        alpha=0.8, zorder=3 + k, label=f"{name}, {1000 * MEAN_WINDOW:g} ms mean")  # fmt: skip
    torque.set(title="(g) applied torques", ylabel="torque (N m)")
    last = float(tu[-1]) if len(tu) else 0.0
    z0 = ZOOM_START if last >= ZOOM_START + ZOOM_LENGTH else max(0.0, last - ZOOM_LENGTH)
    inside = (tu >= z0 - 1e-9) & (tu <= z0 + ZOOM_LENGTH + 1e-9)
    zoom.step(tu[inside], applied[inside, 0], where="post", color="C0", lw=2.2, alpha=0.6, label="τ_R (applied)")
    zoom.step(tu[inside], applied[inside, 1], where="post", color="C1", lw=1.0, label="τ_L (applied)")
    zoom.set(title=f"(h) applied torques, zoom: {1000 * ZOOM_LENGTH:g} ms from t = {z0:g} s (held over each sample)",
             ylabel="torque (N m)", xlabel="t (s)")  # fmt: skip


def _cap_diverged(panels: dict[str, Any], r: ScenarioResult, ref: FloatArray, commanded: FloatArray) -> None:
    """A diverged run's panels cover its references and commands with a margin, not its blow-up."""
    lows, highs = np.nanmin(r.reference[:, :2]), np.nanmax(r.reference[:, :2])
    _cap(panels["b"], lows - DIVERGENCE_DISTANCE, highs + DIVERGENCE_DISTANCE)
    _cap(panels["c"], float(np.nanmin(ref[:, 2])) - np.pi, float(np.nanmax(ref[:, 2])) + np.pi)
    _cap(panels["d"], -1.1 * DIVERGENCE_DISTANCE, 1.1 * DIVERGENCE_DISTANCE)
    _cap(panels["e"], *_around(commanded[:, 0], 0.5))
    _cap(panels["f"], *_around(commanded[:, 1], 0.5))


def scenario_figure(r: ScenarioResult, p: RobotParameters) -> Any:
    """The figure of one run, laid out like the paper's Figs. 6-9 (panels a-h).

    (a) the path; (b) x, y against x_r, y_r; (c) θ against θ_r, and e_θ; (d) the position
    errors, with the metrics window shaded; (e) v against v_c; (f) ω against ω_c; (g) the
    applied torques with their 50 ms mean; (h) a 50 ms zoom of them (steps: the torque is held
    over each sample).  A reference is dashed in its signal's colour.  A diverged run is drawn
    up to its divergence time, marked in every panel; its axes cover that part, and no more than
    its references and commands with a margin (the x-y path and the positions: the reference's
    extent and :data:`DIVERGENCE_DISTANCE`; the heading: θ_r and π), the title saying so.

    Parameters
    ----------
    r
        The run.
    p
        The robot's parameters (for v and ω from the wheel speeds).

    Returns
    -------
    matplotlib.figure.Figure
        The figure (not saved; :func:`~fuzzyslide.plotting.save_figure` saves and closes it).

    Examples
    --------
    >>> from fuzzyslide.ddmr.scenarios import run_scenario
    >>> figure = scenario_figure(run_scenario("nominal", duration=0.1), RobotParameters())
    >>> figure.axes[0].get_xlabel(), figure.axes[0].get_ylabel()
    ('x (m)', 'y (m)')
    """
    plt = pyplot()
    n = _kept(r)
    t, s, ref = r.t[:n], r.state[:n], r.reference[:n]
    u = min(n, len(r.t) - 1)  # samples of the inputs (one fewer than of the state)
    tu, applied, commanded = r.t[:u], r.torque_applied[:u], r.commanded_velocity[:u]
    v, w = p.body_velocities(s[:, 3:5])
    m = r.metrics
    diverged_at = m.get("diverged_at") if m.get("diverged") else None
    end = float(m.get("duration_s", r.t[-1]))
    start = float(m.get("measured_from_s", 0.0))
    figure = plt.figure(figsize=(13, 17), layout="constrained")
    panels = figure.subplot_mosaic([["a", "b"], ["a", "c"], ["d", "e"], ["f", "g"], ["h", "h"]])
    _draw_path(panels["a"], r, s, diverged_at)
    heading_error = np.angle(np.exp(1j * (ref[:, 2] - s[:, 2])))
    series = {
        "b": ("(b) position against the reference", "position (m)", [(0, "x", "x_r", "C0"), (1, "y", "y_r", "C1")]),
        "c": ("(c) heading against the reference, heading error", "heading (rad)", [(2, "θ", "θ_r", "C2")]),
    }
    for key, (title, ylabel, signals) in series.items():
        ax = panels[key]
        for k, name, ref_name, colour in signals:
            ax.plot(t, ref[:, k], color=colour, label=ref_name, **REFERENCE_STYLE)
            ax.plot(t, s[:, k], color=colour, label=name, **MEASURED_STYLE)
        ax.set(title=title, ylabel=ylabel)
    panels["c"].plot(t, heading_error, color="C4", lw=0.9, label="e_θ = θ_r - θ")
    err = panels["d"]
    err.axvspan(start, end, color="0.92", zorder=0, label=f"metrics window (after {start:g} s)")
    err.plot(t, ref[:, 0] - s[:, 0], color="C0", lw=0.9, label="e_x = x_r - x")
    err.plot(t, ref[:, 1] - s[:, 1], color="C1", lw=0.9, label="e_y = y_r - y")
    err.set(title="(d) position errors", ylabel="position error (m)")
    for key, k, title, ylabel, name, ref_name, measured in (
        ("e", 0, "(e) linear velocity against its command", "v (m/s)", "v", "v_c (NPC)", v),
        ("f", 1, "(f) angular velocity against its command", "ω (rad/s)", "ω", "ω_c (NPC)", w),
    ):
        ax = panels[key]
        ax.plot(tu, commanded[:, k], color="C0", label=ref_name, **REFERENCE_STYLE)
        ax.plot(t, measured, color="C0", label=name, **MEASURED_STYLE)
        ax.set(title=title, ylabel=ylabel)
    _draw_torques(panels["g"], panels["h"], r, tu, applied)
    for key in "bcdefg":
        ax = panels[key]
        ax.set_xlim(0.0, end)
        ax.set_xlabel("t (s)")
        if diverged_at is not None:
            ax.axvline(diverged_at, label=f"diverged at t = {diverged_at:.3f} s", **DIVERGED_STYLE)
    if diverged_at is not None:
        _cap_diverged(panels, r, ref, commanded)
    for ax in panels.values():
        _legend(ax)
    title = f"HDFSMC, scenario '{r.name}' ({m['map']})"
    if diverged_at is not None:
        title += f": diverged at t = {diverged_at:.3f} s (drawn up to then)"
    figure.suptitle(title)
    return figure


def compare_figure(runs: list[ScenarioResult]) -> Any:
    """Paths and position errors of several controllers on one scenario, in one figure.

    A diverged run is drawn up to its divergence time, marked ``X``; the x-y axes never go
    beyond :data:`DIVERGENCE_DISTANCE` around the reference's extent.  The position error is
    on a log scale, so that errors of centimetres and metres both show.

    Parameters
    ----------
    runs
        The runs, on the same scenario (the first one's reference is drawn).

    Returns
    -------
    matplotlib.figure.Figure
        The figure (not saved).

    Examples
    --------
    >>> from fuzzyslide.ddmr.scenarios import run_scenario
    >>> figure = compare_figure([run_scenario("nominal", controller="pi", duration=0.1)])
    >>> [ax.get_ylabel() for ax in figure.axes]
    ['y (m)', 'position error (m)']
    """
    plt = pyplot()
    figure, (path, error) = plt.subplots(1, 2, figsize=(13, 6.5), layout="constrained", width_ratios=(1, 1.4))
    reference = runs[0].reference
    path.plot(reference[:, 0], reference[:, 1], color="k", label="reference", **REFERENCE_STYLE)
    path.plot(*reference[0, :2], "o", color="k", mfc="none", label="reference start")
    drawn, diverged = [], False
    start = float(runs[0].metrics.get("measured_from_s", 0.0))
    end = max(float(r.metrics.get("duration_s", r.t[-1])) for r in runs)
    error.axvspan(start, end, color="0.92", zorder=0, label=f"metrics window (after {start:g} s)")
    error.axhline(DIVERGENCE_DISTANCE, color="red", ls="--", lw=0.8, label=f"divergence: {DIVERGENCE_DISTANCE:g} m")
    for k, r in enumerate(runs):
        n, colour = _kept(r), f"C{k}"
        label = str(r.metrics["map"])
        label = f"HDFSMC ({label})" if label.startswith(("lookup", "inference")) else label
        s = r.state[:n]
        distance = np.hypot(r.reference[:n, 0] - s[:, 0], r.reference[:n, 1] - s[:, 1])
        if r.metrics.get("diverged"):
            diverged = True
            label += f": diverged at t = {r.metrics['diverged_at']:.3f} s"
            path.plot(*s[-1, :2], "X", color=colour, ms=10, zorder=5)
            error.plot(r.t[n - 1], distance[-1], "X", color=colour, ms=10, zorder=5)
        path.plot(s[:, 0], s[:, 1], color=colour, lw=1.1, label=label)
        error.plot(r.t[:n], distance, color=colour, lw=1.0, label=label)
        drawn.append(s[:, :2])
    _path_limits(path, reference, drawn, capped=diverged)
    path.set(xlabel="x (m)", ylabel="y (m)", title="(a) paths")
    error.set(xlabel="t (s)", ylabel="position error (m)", yscale="log", xlim=(0.0, end), title="(b) position error")
    handles: dict[str, Any] = {}  # one legend for both panels, below them: it covers no data
    for ax in (path, error):
        for handle, label in zip(*ax.get_legend_handles_labels(), strict=True):
            handles.setdefault(label, handle)
    figure.legend(handles.values(), handles.keys(), loc="outside lower center", ncol=3, fontsize="small")
    figure.suptitle(f"Controllers compared, scenario '{runs[0].name}'")
    return figure


def monte_carlo_figure(result: MonteCarloResult) -> Any:
    """Histogram of the final position errors of a Monte-Carlo study's robots that did not diverge.

    The diverged robots are counted in the title, not drawn (their errors would rescale the axis).

    Parameters
    ----------
    result
        The study.

    Returns
    -------
    matplotlib.figure.Figure
        The figure (not saved).

    Examples
    --------
    >>> from fuzzyslide.ddmr.scenarios import monte_carlo
    >>> figure = monte_carlo_figure(monte_carlo(3, duration=0.05, workers=1))
    >>> figure.axes[0].get_xlabel()
    'final position error (m)'
    """
    plt = pyplot()
    summary = result.summary()
    final = np.asarray(result.metrics["final_position_error"], dtype=float)
    diverged = np.asarray(result.metrics["diverged"], dtype=bool)
    kept = final[np.isfinite(final) & ~diverged]
    figure, ax = plt.subplots(figsize=(8, 4.5), layout="constrained")
    ax.hist(kept, bins=30, color="C0", label=f"{kept.size} robot{'s' * (kept.size != 1)} that did not diverge")
    from matplotlib.ticker import MaxNLocator

    ax.yaxis.set_major_locator(MaxNLocator(integer=True))  # counts
    ax.axvline(TRACKING_THRESHOLD, color="k", ls="--", lw=0.8, label=f"tracking threshold ({TRACKING_THRESHOLD:g} m)")
    ax.set(xlabel="final position error (m)", ylabel="robots (count)")
    count = int(diverged.sum())
    first = summary["first_diverged_at"]
    note = f"{count} diverged (not drawn; the first at t = {first:.3f} s)" if count else "none diverged"
    ax.set_title(
        f"Monte-Carlo: {summary['robots']} perturbed robots, scenario '{result.scenario}', "
        f"{summary['duration_s']:g} s\n"
        f"{100 * summary['tracking_fraction']:.1f}% track (final error < {TRACKING_THRESHOLD:g} m); {note}",
        fontsize="medium",
    )
    _legend(ax)
    return figure


def write_outputs(results: list[ScenarioResult], folder: str | os.PathLike[str], p: RobotParameters) -> list[Path]:
    """metrics.json (one object, or one per scenario name), ``<name>.csv`` and ``<name>.png`` per scenario.

    Parameters
    ----------
    results
        The runs (of distinct scenarios).
    folder
        Where to write (created if missing).
    p
        The nominal robot (its wheel speeds give the logged ``v`` and ``w``).

    Returns
    -------
    list of pathlib.Path
        The files written.

    Raises
    ------
    OSError
        If the folder cannot be created or written.

    Examples
    --------
    >>> import tempfile
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from fuzzyslide.ddmr.scenarios import run_scenario
    >>> paths = write_outputs([run_scenario("nominal", duration=0.01)], tempfile.mkdtemp(), RobotParameters())
    >>> [path.name for path in paths]
    ['metrics.json', 'nominal.csv', 'nominal.png']
    """
    out = Path(folder)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    metrics = results[0].metrics if len(results) == 1 else {r.name: r.metrics for r in results}
    written.append(atomic_write_text(out / "metrics.json", json.dumps(metrics, indent=2, allow_nan=False) + "\n"))
    for r in results:
        written.append(atomic_write_text(out / f"{r.name}.csv", _csv(r, p)))
        written.append(save_figure(scenario_figure(r, p), out / f"{r.name}.png"))
    return written
