"""What a DDMR run is measured by: the window, divergence, one robot and a batch."""

from __future__ import annotations

import numpy as np
import pytest

from fuzzyslide.ddmr.metrics import WINDOWED_METRICS, measurement_start, run_metrics, window_suffix
from fuzzyslide.ddmr.model import RobotParameters
from fuzzyslide.ddmr.scenarios import run_scenario

P = RobotParameters()


@pytest.mark.parametrize(("duration", "start"), [(20.0, 5.0), (10.0, 5.0), (8.0, 4.0), (5.0, 2.5), (0.3, 0.15)])
def test_the_metrics_window_is_five_seconds_or_the_second_half(duration: float, start: float) -> None:
    assert measurement_start(duration) == start
    assert window_suffix(start) == f"_after_{start:g}s"


def test_a_non_finite_state_is_a_divergence_at_its_time() -> None:
    r = run_scenario("nominal", duration=0.2)
    metrics = run_metrics(r, P, 20.0, stopped_at=0.2)  # as if the 20 s run had stopped there
    assert metrics["diverged"] and metrics["diverged_at"] == 0.2 and metrics["rms_position_error_after_5s"] is None


def test_the_metrics_are_measured_on_the_run_s_series() -> None:
    """The RMS position error after the window's start and the final error, by hand from the arrays."""
    r = run_scenario("uncertain", duration=0.4)
    metrics = run_metrics(r, P, 0.4)
    assert metrics == r.metrics
    position = np.hypot(*(r.reference[:, :2] - r.state[:, :2]).T)
    late = position[r.t >= 0.2]
    assert metrics["rms_position_error_after_0.2s"] == pytest.approx(np.sqrt(np.mean(late**2)), rel=1e-14)
    assert metrics["final_position_error"] == pytest.approx(position[-1], rel=1e-14)
    assert {key + "_after_0.2s" for key in WINDOWED_METRICS} <= set(metrics)


@pytest.mark.slow
def test_a_batch_reports_arrays_and_nan_for_its_diverged_robots() -> None:
    r = run_scenario("nominal", duration=0.2, initial_poses=np.array([[-1.0, -2.0, 0.0], [-1.0, -2.0, 0.5]]))
    r.state[r.t >= 0.15, 1, 0] = 1e10  # the second robot sent away in the window
    metrics = run_metrics(r, P, 0.2)
    assert metrics["diverged"].tolist() == [False, True]
    assert metrics["diverged_at"][1] == pytest.approx(0.15, abs=1e-12) and np.isnan(metrics["diverged_at"][0])
    assert np.isfinite(metrics["final_position_error"][0]) and np.isnan(metrics["final_position_error"][1])
    assert "not_measured" not in metrics
