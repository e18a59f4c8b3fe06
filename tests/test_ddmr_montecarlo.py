"""Monte-Carlo studies: the vectorized batch and the processes give each robot's own run."""

from __future__ import annotations

import numpy as np
import pytest

from fuzzyslide.ddmr.model import RobotParameters
from fuzzyslide.ddmr.montecarlo import MONTE_CARLO_RANGES, POSE_RANGES, monte_carlo
from fuzzyslide.ddmr.npc import ROBOT_START
from fuzzyslide.ddmr.scenarios import run_scenario


@pytest.mark.slow
def test_monte_carlo_batch_equals_individual_runs() -> None:
    """N robots simulated together give each robot's own run (the vectorized controller is exact)."""
    mc = monte_carlo(3, seed=5, scenario="uncertain", duration=0.4)
    for i in range(3):
        alone = run_scenario(
            "uncertain",
            parameters=RobotParameters(**{k: float(v[i]) for k, v in mc.parameters.items()}),
            initial_poses=mc.initial_poses[i],
            duration=0.4,
        )
        assert float(mc.metrics["final_position_error"][i]) == pytest.approx(
            alone.metrics["final_position_error"], abs=1e-9
        )
    assert 0.0 <= mc.tracking_fraction <= 1.0 and set(mc.summary()) >= {"tracking_fraction", "robots"}


@pytest.mark.slow
def test_monte_carlo_shared_among_processes_gives_the_same_robots() -> None:
    """Two processes, each simulating its share as one batch, give every robot's one-process result;
    the inference map crosses the process boundary by pickling (rebuilt from its definition)."""
    one = monte_carlo(5, seed=2, scenario="disturbed", duration=0.3, workers=1, mode="inference")
    two = monte_carlo(5, seed=2, scenario="disturbed", duration=0.3, workers=2, mode="inference")
    assert set(one.metrics) == set(two.metrics)
    for key, value in one.metrics.items():
        if key == "map":
            assert value == two.metrics[key]
        else:
            np.testing.assert_array_equal(value, two.metrics[key])
    with pytest.raises(ValueError, match="workers must be at least 1"):
        monte_carlo(2, workers=0, duration=0.01)


def test_the_draws_are_within_their_ranges_and_reproducible() -> None:
    study = monte_carlo(6, seed=3, duration=0.01)
    nominal = RobotParameters()
    for name, half in MONTE_CARLO_RANGES.items():
        ratio = study.parameters[name] / getattr(nominal, name)
        assert np.all(np.abs(ratio - 1.0) <= half), name
    assert np.all(np.abs(study.initial_poses - np.array(ROBOT_START)) <= np.array(POSE_RANGES))
    again = monte_carlo(6, seed=3, duration=0.01)
    np.testing.assert_array_equal(study.initial_poses, again.initial_poses)
    assert not np.array_equal(monte_carlo(6, seed=4, duration=0.01).initial_poses, study.initial_poses)
    with pytest.raises(ValueError, match="robots must be at least 1, but got 0"):
        monte_carlo(0)
