"""tune_controller: differential evolution over named parameters, one call of the vectorized cost a generation."""

from __future__ import annotations

import numpy as np
import pytest

from fuzzyslide.errors import ParameterError
from fuzzyslide.tune import TuningResult, tune_controller

BOUNDS = {"a": (-5.0, 5.0), "b": (-5.0, 5.0)}


def bowl(p: np.ndarray) -> np.ndarray:
    return (p[0] - 1.0) ** 2 + (p[1] + 2.0) ** 2


def test_finds_the_bowls_minimum_and_reports_each_generation() -> None:
    seen: list[tuple[int, float]] = []
    shapes: list[tuple[int, ...]] = []

    def cost(p: np.ndarray) -> np.ndarray:
        shapes.append(p.shape)
        return bowl(p)

    result = tune_controller(cost, BOUNDS, seed=3, maxiter=60, popsize=6, progress=lambda g, c: seen.append((g, c)))
    assert isinstance(result, TuningResult)
    assert abs(result.parameters["a"] - 1.0) < 1e-3 and abs(result.parameters["b"] + 2.0) < 1e-3
    assert [g for g, _ in seen] == list(range(1, result.generations + 1))
    assert [c for _, c in seen] == list(result.history)
    assert all(later <= earlier for earlier, later in zip(result.history, result.history[1:], strict=False))
    # vectorized, deferred: every call is the whole population of 12 (no one-candidate calls without polish)
    assert set(shapes) == {(2, 12)} and result.evaluations == 12 * len(shapes)
    assert result.settings["population"] == 12 and result.settings["polish"] is False


def test_the_seed_makes_it_reproducible_and_polish_refines() -> None:
    first = tune_controller(bowl, BOUNDS, seed=7, maxiter=5, popsize=4)
    again = tune_controller(bowl, BOUNDS, seed=7, maxiter=5, popsize=4)
    assert first == again
    polished = tune_controller(bowl, BOUNDS, seed=7, maxiter=5, popsize=4, polish=True)
    assert polished.cost <= first.cost and polished.cost < 1e-10


def test_x0_is_in_the_first_population() -> None:
    result = tune_controller(bowl, BOUNDS, seed=0, maxiter=1, popsize=3, x0={"a": 1.0, "b": -2.0})
    # scipy scales x0 into the unit cube and back: within a rounding of it
    assert result.cost < 1e-30 and result.settings["x0"] == {"a": 1.0, "b": -2.0}


@pytest.mark.parametrize(
    ("options", "message"),
    [
        ({"bounds": {}}, "expected one or more named parameters"),
        ({"bounds": {"a": (1.0, 1.0)}}, r"expected bounds\['a'\] finite with low < high, but got \(1.0, 1.0\)"),
        ({"bounds": {"a": 3}}, r"expected bounds\['a'\] a pair \(low, high\), but got 3"),
        ({"x0": {"a": 0.0}}, r"x0: expected the names \['a', 'b'\]"),
        ({"x0": {"a": 9.0, "b": 0.0}}, r"inside the bounds, but \['a'\] are not"),
        ({"maxiter": 0}, "expected maxiter an integer >= 1, but got maxiter=0"),
        ({"popsize": 1.5}, "expected popsize an integer >= 1, but got popsize=1.5"),
    ],
)
def test_wrong_options_are_named(options: dict, message: str) -> None:  # type: ignore[type-arg]
    bounds = options.pop("bounds", BOUNDS)
    with pytest.raises(ParameterError, match=message):
        tune_controller(bowl, bounds, **options)


def test_a_cost_of_the_wrong_shape_or_not_finite_is_refused() -> None:
    with pytest.raises(ParameterError, match=r"expected the cost finite, of shape \(10,\), but got shape \(1,\)"):
        tune_controller(lambda p: np.zeros(1), BOUNDS, maxiter=1, popsize=5)
    with pytest.raises(ParameterError, match="with 10 non-finite"):
        tune_controller(lambda p: np.full(p.shape[1], np.nan), BOUNDS, maxiter=1, popsize=5)


def test_what_the_cost_raises_reaches_the_caller() -> None:
    def failing(p: np.ndarray) -> np.ndarray:
        raise ValueError("the plant exploded")

    with pytest.raises(ValueError, match="the plant exploded"):
        tune_controller(failing, BOUNDS, maxiter=1, popsize=5)
