"""The DDMR outputs a control engineer reads: the metrics table, metrics.json, the figures.

A diverged run is flagged with its time in all of them and rescales none; the "after 5 s" metrics
say so and stay defined (or say why not) for short runs; every figure is labelled with units, its
legends cover no data.
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from fuzzyslide._typing import FloatArray
from fuzzyslide.cli import main
from fuzzyslide.ddmr.metrics import (
    DIVERGENCE_DISTANCE,
    METRICS_FROM,
    WINDOWED_METRICS,
    measurement_start,
    run_metrics,
    window_suffix,
)
from fuzzyslide.ddmr.model import RobotParameters
from fuzzyslide.ddmr.montecarlo import MonteCarloResult
from fuzzyslide.ddmr.report import (
    compare_figure,
    format_table,
    monte_carlo_figure,
    scenario_figure,
    write_outputs,
)
from fuzzyslide.ddmr.scenarios import ScenarioResult, run_scenario
from tests.figures import readability_problems

P = RobotParameters()
SMC_HORIZON = 12.0
"""The boundary-layer SMC in the disturbed scenario diverges at t = 11.345 s (measured): a 12 s
run is the shortest real divergence at hand (metrics after 5 s, as in a 20 s run)."""
SMC_DIVERGED_AT = 11.345
DIVERGED_AT_TOLERANCE = 0.01
"""Ten samples of 1 ms: the divergence of a chaotic run may move by a few samples with the
platform's rounding, not by more."""
PATH_MARGIN = 1.5 * DIVERGENCE_DISTANCE
"""An x-y axis of a diverged run goes at most the divergence distance beyond the reference's
extent, plus the 5% padding of the drawn span (reference about 12 m, plus 2 x 5 m: 1.1 m)."""
SANE_LIMIT = 1e3
"""No axis of a diverged run's figure reaches this (before: ±4·10¹⁰ m); the largest clipped
range is the NPC's own ω_c command at divergence, about 400 rad/s."""
HUGE = 1e3
"""No number in a diverged run's JSON or table row reaches this (before: 3·10⁹ m, 10²⁰ rad/s)."""


def _close(figure: Any) -> None:
    import matplotlib.pyplot as plt

    plt.close(figure)


@pytest.fixture(scope="module")
def smc() -> ScenarioResult:
    return run_scenario("disturbed", controller="smc", duration=SMC_HORIZON)


def _synthetic_divergence(at: float = 0.25, duration: float = 0.4) -> ScenarioResult:
    """A short real run whose robot is sent to 10¹⁰ m from ``at`` on (fast; the same arrays)."""
    r = run_scenario("nominal", duration=duration)
    gone = r.t >= at
    r.state[gone, 0] = 1e10 * (1 + r.t[gone])
    r.state[gone, 3:5] = 1e9
    r.metrics = run_metrics(r, P, duration)
    return r


def _numbers(text: str) -> list[float]:
    return [float(x) for x in re.findall(r"-?\d+(?:\.\d+)?(?:e[+-]?\d+)?", text)]


def _assert_within_reference(ax: Any, reference: FloatArray) -> None:
    for k, limits in enumerate((ax.get_xlim(), ax.get_ylim())):
        low, high = np.nanmin(reference[:, k]), np.nanmax(reference[:, k])
        assert low - PATH_MARGIN <= min(limits) and max(limits) <= high + PATH_MARGIN, (k, limits)


@pytest.mark.slow
def test_a_diverged_run_is_flagged_with_its_time_and_reports_no_metric(smc: ScenarioResult) -> None:
    m = smc.metrics
    assert m["diverged"] is True
    assert m["diverged_at"] == pytest.approx(SMC_DIVERGED_AT, abs=DIVERGED_AT_TOLERANCE)
    suffix = window_suffix(METRICS_FROM)
    for key in [k + suffix for k in WINDOWED_METRICS] + ["final_position_error", "max_torque_commanded"]:
        assert m[key] is None
    assert m["not_measured"] == f"diverged at t = {m['diverged_at']:.3f} s"


@pytest.mark.slow
def test_a_diverged_run_in_the_table_and_the_json(smc: ScenarioResult, tmp_path: Path) -> None:
    hdfsmc = run_scenario("disturbed", duration=0.2)
    text = format_table([hdfsmc, smc])
    (row,) = [line for line in text.splitlines() if "SMC, boundary layer" in line]
    assert f"diverged at t = {smc.metrics['diverged_at']:.3f} s" in row
    assert all(abs(x) < HUGE for x in _numbers(row))
    assert "a diverged run reports no metric" in text
    write_outputs([smc], tmp_path, P)
    written = json.loads((tmp_path / "metrics.json").read_text(), parse_constant=lambda c: pytest.fail(c))
    assert written["diverged"] is True and written["diverged_at"] == smc.metrics["diverged_at"]
    assert all(abs(v) < HUGE for v in written.values() if isinstance(v, float))


@pytest.mark.slow
def test_a_diverged_run_rescales_no_figure_and_is_marked_on_it(smc: ScenarioResult) -> None:
    mark = f"diverged at t = {smc.metrics['diverged_at']:.3f} s"
    figure = scenario_figure(smc, P)
    try:
        _assert_within_reference(figure.axes[0], smc.reference)
        for ax in figure.axes:
            assert max(map(abs, (*ax.get_xlim(), *ax.get_ylim()))) < SANE_LIMIT, ax.get_title()
        legends = [[t.get_text() for t in ax.get_legend().get_texts()] for ax in figure.axes]
        assert all(mark in labels for labels in legends[:7])  # the path and every time panel but the zoom
        assert mark in figure.get_suptitle()
        assert readability_problems(figure) == []
    finally:
        _close(figure)
    figure = compare_figure([smc])
    try:
        _assert_within_reference(figure.axes[0], smc.reference)
        assert max(figure.axes[1].get_ylim()) < SANE_LIMIT
        assert any(mark in t.get_text() for t in figure.legends[0].get_texts())
        assert readability_problems(figure) == []
    finally:
        _close(figure)


def test_a_synthetic_divergence_to_ten_to_the_ten_metres() -> None:
    r = _synthetic_divergence(at=0.25, duration=0.4)
    assert measurement_start(0.4) == pytest.approx(0.2)
    assert r.metrics["diverged"] and r.metrics["diverged_at"] == pytest.approx(0.25, abs=1e-9)
    assert "diverged at t = 0.250 s" in format_table([r])
    figure = scenario_figure(r, P)
    try:
        _assert_within_reference(figure.axes[0], r.reference)
        assert all(max(map(abs, ax.get_ylim())) < SANE_LIMIT for ax in figure.axes)
    finally:
        _close(figure)


@pytest.mark.slow
def test_a_monte_carlo_study_counts_its_diverged_robots_and_leaves_them_out() -> None:
    finite = np.array([0.02, 0.05, 0.08])
    metrics = {
        "map": "synthetic",
        "duration_s": 20.0,
        "measured_from_s": 5.0,
        "final_position_error": np.array([*finite, np.nan]),
        "rms_position_error_after_5s": np.array([*finite, np.nan]),
        "diverged": np.array([False, False, False, True]),
        "diverged_at": np.array([np.nan, np.nan, np.nan, 9.87]),
    }
    study = MonteCarloResult("nominal", 0, {}, np.zeros((4, 3)), metrics)
    summary = study.summary()
    assert summary["diverged_robots"] == 1 and summary["first_diverged_at"] == 9.87
    assert summary["final_position_error_percentiles"]["p50"] == pytest.approx(0.05)
    json.dumps(summary, allow_nan=False)
    figure = monte_carlo_figure(study)
    try:
        assert "1 diverged" in figure.axes[0].get_title() and "9.870 s" in figure.axes[0].get_title()
        assert max(figure.axes[0].get_xlim()) < 1.0
        assert readability_problems(figure) == []
    finally:
        _close(figure)
    metrics["diverged"] = np.ones(4, dtype=bool)
    for key in ("final_position_error", "rms_position_error_after_5s"):
        metrics[key] = np.full(4, np.nan)
    summary = study.summary()
    assert summary["rms_position_error_after_5s_percentiles"] == dict.fromkeys(("p5", "p25", "p50", "p75", "p95"))


@pytest.mark.slow
def test_a_five_second_run_has_no_unexplained_nan(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["ddmr", "--duration", "5", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "nan" not in out.lower()
    assert "after 2.5 s" in out and "second half" in out
    metrics = json.loads((tmp_path / "metrics.json").read_text(), parse_constant=lambda c: pytest.fail(c))
    assert metrics["measured_from_s"] == 2.5 and metrics["not_measured"] is None
    for key in WINDOWED_METRICS:
        assert math.isfinite(metrics[key + "_after_2.5s"])


def test_a_run_of_one_sample_says_why_a_metric_is_missing() -> None:
    r = run_scenario("nominal", duration=0.001)
    missing = [k for k, v in r.metrics.items() if v is None and k not in ("diverged_at", "not_measured")]
    assert missing and r.metrics["not_measured"] == "no sample after 0.0005 s in a run of 0.001 s"
    text = format_table([r])
    assert "nan" not in text.lower() and "not measured: no sample after 0.0005 s" in text


@pytest.mark.slow
def test_the_scenario_figure_is_readable_and_pairs_references_by_colour() -> None:
    r = run_scenario("disturbed", duration=0.3)
    figure = scenario_figure(r, P)
    try:
        assert readability_problems(figure) == []
        position = figure.axes[1]
        lines = {line.get_label(): line for line in position.get_lines()}
        for measured, reference in (("x", "x_r"), ("y", "y_r")):
            assert lines[measured].get_color() == lines[reference].get_color()
            assert lines[reference].get_linestyle() == "--" and lines[measured].get_linestyle() == "-"
            assert lines[reference].get_linewidth() > lines[measured].get_linewidth()  # both show on overlap
    finally:
        _close(figure)


@pytest.mark.slow
def test_the_compare_and_monte_carlo_commands_write_valid_json(tmp_path: Path) -> None:
    assert main(["ddmr", "--scenario", "nominal", "--compare", "--duration", "0.2", "--out", str(tmp_path)]) == 0
    table = json.loads((tmp_path / "compare.json").read_text(), parse_constant=lambda c: pytest.fail(c))
    assert all("diverged_at" in m and "rms_position_error_after_0.1s" in m for m in table.values())
    args = ["ddmr", "--monte-carlo", "2", "--duration", "0.2", "--workers", "1", "--out", str(tmp_path)]
    assert main(args) == 0
    summary = json.loads((tmp_path / "monte-carlo.json").read_text(), parse_constant=lambda c: pytest.fail(c))
    assert {"diverged_robots", "first_diverged_at", "rms_position_error_after_0.1s_percentiles"} <= set(summary)
