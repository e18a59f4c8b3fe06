"""Linguistic variables (fuzzyslide.variable): construction checks, term look-up, fuzzification,
the input range policies, universe limits and the triangular partition.

Oracles: scikit-fuzzy's ``trimf``/``trapmf``/``gaussmf`` for the degrees of a variable's terms, the
documented messages for every refusal, ``numpy.clip`` for the ``clip`` policy, and closed forms for
the partition (peaks ``low + k (high - low) / (n - 1)``, degrees summing to 1 inside the range).
"""

from __future__ import annotations

import dataclasses
import math
import pickle

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from fuzzyslide.errors import EvaluationError, ParameterError, UnknownNameError
from fuzzyslide.membership import Gaussian, Trapezoid, Triangle
from fuzzyslide.variable import (
    MIN_UNIVERSE_WIDTH,
    InputVariable,
    LinguisticVariable,
    OutputVariable,
    triangular_partition,
    universe_problem,
)

from .strategies import strict_triangles

PEER = 1e-12
"""scikit-fuzzy evaluates the same piecewise-linear and Gaussian formulas: agreement to round-off."""

PARTITION = 1e-14
"""Relative rounding of a partition's vertices (15 significant digits: at most 5e-15, doubled for the
sum of two ramps); a degree moves by that times the vertex's magnitude over the spacing."""


def _error() -> InputVariable:
    return InputVariable("e", -1, 1, triangular_partition(["N", "Z", "P"], -1, 1))


# ------------------------------------------------------------------------- construction


@pytest.mark.parametrize("name", ["", "2x", "x y", "x-y", None, 3])
def test_a_variable_name_must_be_an_identifier(name: object) -> None:
    with pytest.raises(ParameterError) as info:
        LinguisticVariable(name, 0, 1)  # type: ignore[arg-type]
    assert str(info.value) == f"a variable name must be an identifier, but got {name!r}"


@pytest.mark.parametrize(
    ("low", "high", "message"),
    [
        ("a", 1, "variable 'x': 'low' must be a number, but got 'a'"),
        (0, None, "variable 'x': 'high' must be a number, but got None"),
        (-math.inf, 1, "variable 'x': 'low' must be finite, but got -inf"),
        (0, math.nan, "variable 'x': 'high' must be finite, but got nan"),
        (1, 1, "variable 'x': expected low < high, but got low=1.0, high=1.0"),
        (2, -1, "variable 'x': expected low < high, but got low=2.0, high=-1.0"),
        (
            0,
            1e101,
            "variable 'x': expected bounds of magnitude at most 1e+100 (MAX_MAGNITUDE), but found [0.0, 1e+101]",
        ),
    ],
)
def test_the_bounds_must_be_a_finite_valid_universe(low: object, high: object, message: str) -> None:
    with pytest.raises(ParameterError) as info:
        LinguisticVariable("x", low, high)  # type: ignore[arg-type]
    assert str(info.value) == message


def test_bounds_are_stored_as_floats() -> None:
    v = LinguisticVariable("x", np.int64(-2), 3)
    assert (v.low, v.high) == (-2.0, 3.0) and type(v.low) is float and type(v.high) is float


@pytest.mark.parametrize(
    ("terms", "message"),
    [
        ([("", Triangle(0, 0.5, 1))], "variable 'x': a term name must be a non-empty string, but got ''"),
        ([(3, Triangle(0, 0.5, 1))], "variable 'x': a term name must be a non-empty string, but got 3"),
        ([("a", Triangle(0, 0.5, 1)), ("a", Triangle(0, 1, 1))], "variable 'x': duplicate term 'a'"),
        ([("a", (0, 0.5, 1))], "variable 'x': term 'a' must be a MembershipFunction, but got tuple"),
        ({"a": lambda x: x}, "variable 'x': term 'a' must be a MembershipFunction, but got function"),
    ],
)
def test_terms_need_distinct_names_and_membership_functions(terms: object, message: str) -> None:
    with pytest.raises(ParameterError) as info:
        LinguisticVariable("x", 0, 1, terms)  # type: ignore[arg-type]
    assert str(info.value) == message


def test_terms_from_a_mapping_or_pairs_keep_their_order() -> None:
    pairs = [("b", Triangle(0, 0.2, 0.4)), ("a", Triangle(0.2, 0.4, 0.6))]
    assert LinguisticVariable("x", 0, 1, dict(pairs)).terms == LinguisticVariable("x", 0, 1, iter(pairs)).terms
    assert LinguisticVariable("x", 0, 1, pairs).term_names == ("b", "a")
    assert LinguisticVariable("x", 0, 1).terms == ()


def test_variables_are_frozen_values_that_pickle() -> None:
    e = _error()
    assert e.term_names == ("N", "Z", "P")  # caches the name index
    with pytest.raises(dataclasses.FrozenInstanceError):
        e.low = 0.0  # type: ignore[misc]
    copy = pickle.loads(pickle.dumps(e))
    assert copy == e and copy.term_names == ("N", "Z", "P") and copy.index("P") == 2
    u = OutputVariable("u", 0, 1, {"a": Triangle(0, 0.5, 1)}, default=0.5, defuzzifier="bisector")
    assert pickle.loads(pickle.dumps(u)) == u


# ------------------------------------------------------------------------- term look-up


def test_terms_are_found_by_name_and_position() -> None:
    e = _error()
    assert [e.index(n) for n in e.term_names] == [0, 1, 2]
    assert e.term("Z") is e.terms[1][1]
    assert "Z" in e.term_names and "z" not in e.term_names and 1 not in e.term_names
    assert e.term_names.index("P") == 2 and e.term_names.index("P", 1, 3) == 2  # tuple semantics kept
    with pytest.raises(ValueError, match="not in tuple"):
        e.term_names.index("N", 1)


@pytest.mark.parametrize("method", ["term", "index"])
def test_an_unknown_term_is_an_unknown_name_error_listing_the_terms(method: str) -> None:
    with pytest.raises(UnknownNameError) as info:
        getattr(_error(), method)("ZE")
    assert isinstance(info.value, KeyError)
    assert str(info.value) == "variable 'e' has no term 'ZE'; its terms are: N, Z, P"


# ------------------------------------------------------------------------- fuzzification


@given(terms=st.lists(strict_triangles(), min_size=1, max_size=4), x=st.lists(st.floats(-1.5, 1.5), max_size=6))
def test_fuzzify_matches_scikit_fuzzy_trimf(terms: list[Triangle], x: list[float]) -> None:
    import skfuzzy

    v = LinguisticVariable("x", -1, 1, {f"t{k}": t for k, t in enumerate(terms)})
    values = np.array(x, dtype=np.float64)
    degrees = v.fuzzify(values)
    assert degrees.shape == (len(x), len(terms))
    for k, t in enumerate(terms):
        expected = skfuzzy.trimf(values, [t.left, t.peak, t.right])
        np.testing.assert_allclose(degrees[:, k], expected, rtol=0, atol=PEER)


def test_fuzzify_matches_scikit_fuzzy_trapmf_and_gaussmf_in_any_shape() -> None:
    import skfuzzy

    v = LinguisticVariable("x", 0, 10, {"t": Trapezoid(1, 3, 4, 8), "g": Gaussian(5, 1.5)})
    grid = np.linspace(-1, 11, 240).reshape(3, 80)
    degrees = v.fuzzify(grid)
    assert degrees.shape == (3, 80, 2)
    np.testing.assert_allclose(degrees[..., 0], skfuzzy.trapmf(grid.ravel(), [1, 3, 4, 8]).reshape(3, 80), atol=PEER)
    np.testing.assert_allclose(degrees[..., 1], skfuzzy.gaussmf(grid, 5, 1.5), atol=PEER)
    assert v.fuzzify(2.0).shape == (2,)


# ------------------------------------------------------------------------- range policies


@given(x=st.lists(st.floats(allow_nan=False, allow_infinity=True), min_size=1, max_size=8))
def test_clip_is_numpy_clip_to_the_universe(x: list[float]) -> None:
    values = np.array(x)
    np.testing.assert_array_equal(_error().prepare(values), np.clip(values, -1.0, 1.0))


def test_clip_and_none_pass_nan_through_and_none_changes_nothing() -> None:
    values = np.array([-3.0, np.nan, 0.25, 7.0])
    clipped = _error().prepare(values)
    assert np.isnan(clipped[1]) and clipped[[0, 2, 3]].tolist() == [-1.0, 0.25, 1.0]
    raw = dataclasses.replace(_error(), out_of_range="none")
    assert raw.prepare(values) is values
    # Outside the universe the terms are evaluated at the raw value: P's ramp continues down.
    assert raw.fuzzify(raw.prepare(np.array([1.5])))[0].tolist() == [0.0, 0.0, 0.5]


def test_raise_refuses_the_first_value_outside_and_counts_them() -> None:
    strict = InputVariable("e", -1, 1, triangular_partition(["N", "P"], -1, 1), out_of_range="raise")
    inside = np.array([-1.0, 0.0, 1.0])
    assert strict.prepare(inside) is inside  # the bounds themselves are inside
    with pytest.raises(EvaluationError) as info:
        strict.prepare(np.array([0.0, 1.0000001, -2.0, 0.5]))
    assert str(info.value) == "input 'e' must lie in [-1.0, 1.0], but got 1.0000001 (at index 1; 2 values out of range)"
    with pytest.raises(EvaluationError, match=r"but got nan \(at index 0; 1 values out of range\)"):
        strict.prepare(np.array([np.nan, 0.0]))


@pytest.mark.parametrize("policy", ["Clip", "saturate", None, ""])
def test_an_unknown_policy_is_refused(policy: object) -> None:
    with pytest.raises(ParameterError) as info:
        InputVariable("e", 0, 1, out_of_range=policy)  # type: ignore[arg-type]
    assert str(info.value) == f"variable 'e': out_of_range must be one of clip, raise, none, but got {policy!r}"


def test_output_variable_options() -> None:
    u = OutputVariable("u", 0, 1)
    assert math.isnan(u.default) and u.defuzzifier is None and u.aggregation is None
    assert OutputVariable("u", 0, 1, default=np.float32(0.5)).default == 0.5
    with pytest.raises(ParameterError, match=r"^variable 'u': 'default' must be a number or nan, but got 'zero'$"):
        OutputVariable("u", 0, 1, default="zero")  # type: ignore[arg-type]


# ------------------------------------------------------------------------- universe limits


@pytest.mark.parametrize(
    ("low", "high", "problem"),
    [
        (0.0, 1.0, None),
        (-1e100, 1e100, None),
        (0.0, MIN_UNIVERSE_WIDTH, None),
        (0.0, math.inf, "expected finite bounds, but found [0.0, inf]"),
        (math.nan, 1.0, "expected finite bounds, but found [nan, 1.0]"),
        (1.0, 1.0, "expected low < high, but found [1.0, 1.0]"),
        (-1e101, 0.0, "expected bounds of magnitude at most 1e+100 (MAX_MAGNITUDE), but found [-1e+101, 0.0]"),
        (
            0.0,
            5e-101,
            "expected a universe at least 1e-100 wide (MIN_UNIVERSE_WIDTH), but found [0.0, 5e-101], 5e-101 wide",
        ),
    ],
)
def test_universe_problem_names_the_first_rule_broken(low: float, high: float, problem: str | None) -> None:
    assert universe_problem(low, high) == problem


# ------------------------------------------------------------------------- triangular partition


@given(n=st.integers(2, 12), low=st.floats(-100, 100), width=st.floats(0.01, 100))
def test_the_partition_has_even_peaks_neighbour_feet_and_sums_to_one(n: int, low: float, width: float) -> None:
    high = low + width
    labels = [f"T{k}" for k in range(n)]
    terms = triangular_partition(labels, low, high)
    assert list(terms) == labels
    step = (high - low) / (n - 1)
    peaks = [t.peak for t in terms.values()]  # type: ignore[attr-defined]
    np.testing.assert_allclose(peaks, [low + k * step for k in range(n)], rtol=1e-14, atol=1e-14 * abs(high))
    for k, t in enumerate(terms.values()):
        assert t.left == pytest.approx(peaks[k] - step) and t.right == pytest.approx(peaks[k] + step)  # type: ignore[attr-defined]
    grid = np.linspace(low, high, 101)
    total = sum(t(grid) for t in terms.values())
    np.testing.assert_allclose(total, 1.0, rtol=0, atol=PARTITION * max(abs(low), abs(high), step) / step)


def test_the_partition_rounds_its_vertices_to_15_digits() -> None:
    terms = triangular_partition(["a", "b", "c", "d"], 0, 1)
    assert [t.peak for t in terms.values()] == [0.0, 0.333333333333333, 0.666666666666667, 1.0]  # type: ignore[attr-defined]
    assert terms["a"].left == -0.333333333333333  # type: ignore[attr-defined]


@pytest.mark.parametrize("labels", [[], ["only"]])
def test_the_partition_needs_two_labels(labels: list[str]) -> None:
    with pytest.raises(
        ParameterError, match=f"^a triangular partition needs at least 2 labels, but got {len(labels)}$"
    ):
        triangular_partition(labels, 0, 1)


@pytest.mark.parametrize(("low", "high"), [(1, 0), (1, 1)])
def test_the_partition_needs_low_below_high(low: float, high: float) -> None:
    with pytest.raises(ParameterError, match=r"^Triangle: expected left"):  # raised by the first triangle
        triangular_partition(["a", "b"], low, high)
