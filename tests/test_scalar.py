"""The one-point path (fuzzyslide.scalar): the same values as the vectorized engine, for every
kind of real scalar, and only for the systems of its common case."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from fuzzyslide import EvaluationError, InputVariable, MamdaniSystem, OutputVariable, Triangle, load_shipped
from fuzzyslide.paper import paper_system
from tests.strategies import conjunctive_systems

ROUNDING = 1e-12
"""Two evaluations of the same exact arithmetic in different batch layouts."""

SCALAR_PATH = 1e-12
"""The plain-Python scalar path against the vectorized engine: the same exact centroid, computed
with a different order of operations (the output range is 2)."""


NORMAL_COORDINATE = st.floats(-1.3, 1.3).map(lambda v: 0.0 if abs(v) < 1e-300 else v) | st.just(float("nan"))
"""Inputs whose degrees are normal floats (or 0): a sub-normal degree has too few bits for 1e-12."""


@given(conjunctive_systems(), st.lists(st.tuples(NORMAL_COORDINATE, NORMAL_COORDINATE), min_size=1, max_size=20))
@pytest.mark.slow
def test_scalar_fast_path_equals_the_vectorized_engine(
    system: MamdaniSystem, points: list[tuple[float, float]]
) -> None:
    """Clipped, NaN and no-rule-fired points included; the fast path is taken (not a fallback)."""
    assert system.paths.scalar is not None
    assert system.explain({"x": 0.0, "y": 0.0}).strategy == "scalar"
    batch = system.evaluate(np.array(points), strategy="dense")["z"]
    loop = np.array([float(system.evaluate({"x": px, "y": py}, strategy="scalar")["z"]) for px, py in points])
    np.testing.assert_allclose(loop, batch, atol=SCALAR_PATH, equal_nan=True)
    plan = system.paths.scalar
    np.testing.assert_array_equal(loop, [plan.evaluate([px, py])["z"] for px, py in points])  # the path itself


def test_scalar_fast_path_is_taken_only_where_it_applies() -> None:
    assert paper_system().paths.scalar is not None
    assert paper_system().paths.scalar_obstacle == ""
    midpoint = paper_system(integration="midpoint:1000").paths
    assert midpoint.scalar is None
    assert midpoint.scalar_obstacle == (
        "the one-point path needs the exact centroid of max-aggregated sets, but output 'u' has no exact integration"
    )
    bisector = paper_system(defuzzifier="bisector").paths
    assert bisector.scalar is None and "but output 'u' has 'bisector'" in bisector.scalar_obstacle
    x = InputVariable("x", 0, 1, {"lo": Triangle(0, 0, 1), "hi": Triangle(0, 1, 1)})  # vertical sides
    y = OutputVariable("y", 0, 1, {"lo": Triangle(0, 0.2, 0.5), "hi": Triangle(0.5, 0.8, 1)})
    sides = MamdaniSystem([x], [y], ["if x is lo then y is lo", "if x is hi then y is hi"]).paths
    assert sides.scalar is None
    assert sides.scalar_obstacle == (
        "the one-point path needs input terms that are 0 at both ends, without vertical sides, but 'lo' of 'x' is not"
    )


def test_every_obstacle_of_the_one_point_path_is_named() -> None:
    terms = {"lo": Triangle(-1, 0, 1), "hi": Triangle(0, 1, 2)}
    x, y = InputVariable("x", 0, 1, terms), OutputVariable("y", 0, 1, terms)
    rules = ["if x is lo then y is lo", "if x is hi then y is hi"]
    cases = {
        "the one-point path needs min or product conjunction, but the system's is 'einstein_product'": MamdaniSystem(
            [x], [y], rules, conjunction="einstein_product"
        ),
        "the one-point path needs clipped inputs, but input 'x' has out_of_range='none'": MamdaniSystem(
            [InputVariable("x", 0, 1, terms, out_of_range="none")], [y], rules
        ),
        "the one-point path needs conjunctions of plain propositions, but rule 2 is not one": MamdaniSystem(
            [x], [y], ["if x is lo then y is lo", "if x is very hi then y is hi"]
        ),
        "the one-point path needs the exact centroid of max-aggregated sets, but output 'y' has 'sum' aggregation": (
            MamdaniSystem([x], [y], rules, aggregation="sum")
        ),
    }
    for message, system in cases.items():
        assert system.paths.scalar is None
        assert system.paths.scalar_obstacle == message
        with pytest.raises(EvaluationError) as info:
            system.evaluate({"x": 0.3}, strategy="scalar")
        assert str(info.value) == f"strategy='scalar' is not possible: {message}"


def test_a_degree_near_a_foot_keeps_its_relative_accuracy_on_the_scalar_path() -> None:
    """y = 0 is 3.6e-262 inside the foot of B: the degree is 3.6e-262 / (1 + 3.6e-262), not 0.
    Clipped that low, the left-shouldered output term is a slab of width 0.2 (centroid 0.1);
    the scalar path once measured the degree from the far vertex, got 0 and no rule fired."""
    foot = 3.6241915885520126e-262
    x = InputVariable("x", -1, 1, {"A": Triangle(-0.5, 0.0, 0.5)})
    y = InputVariable("y", -1, 1, {"B": Triangle(-1.5, -1.0, foot)})
    z = OutputVariable("z", -1, 1, {"C": Triangle(0.0, 0.0, 0.2)})
    system = MamdaniSystem([x, y], [z], ["if x is A and y is B then z is C"])
    assert system.paths.scalar is not None
    assert float(system.evaluate({"x": 0.0, "y": 0.0}, strategy="scalar")["z"]) == pytest.approx(0.1, abs=ROUNDING)
    assert system.evaluate(np.array([[0.0, 0.0]]))["z"][0] == pytest.approx(0.1, abs=ROUNDING)


# ---------------------------------------------------------------- which scalars take the path

_REAL_SCALARS = [
    pytest.param(lambda v: v, id="float"),
    pytest.param(np.float64, id="float64"),
    pytest.param(np.float32, id="float32"),
    pytest.param(np.float16, id="float16"),
    pytest.param(np.longdouble, id="longdouble"),
]


@pytest.mark.parametrize("kind", _REAL_SCALARS)
def test_numpy_scalars_take_the_one_point_path_with_its_values(kind: object) -> None:
    """The value is the one-point plan's at the scalar converted to float, to the last bit."""
    system = load_shipped("hdfsmc-table1")
    plan = system.paths.scalar
    assert plan is not None
    for s, ds in [(0.1, -0.2), (0.75, 0.5), (-3.0, 2.5), (0.0, 0.0)]:
        inputs = {"s": kind(s), "ds": kind(ds)}  # type: ignore[operator]
        assert system.explain(inputs).strategy == "scalar"
        got = system.evaluate(inputs)["u"]
        assert isinstance(got, np.ndarray) and got.shape == () and got.dtype == np.float64
        assert float(got) == plan.evaluate([float(inputs["s"]), float(inputs["ds"])])["u"]
        dense = system.evaluate({k: np.array([v]) for k, v in inputs.items()})["u"][0]
        assert float(got) == pytest.approx(dense, abs=SCALAR_PATH)


def test_python_and_numpy_integers_take_the_one_point_path() -> None:
    system = load_shipped("hdfsmc-table1")
    plan = system.paths.scalar
    assert plan is not None
    for s, ds in [(1, 0), (np.int64(-1), np.int8(0)), (np.uint8(0), 1), (0, np.int32(-1))]:
        inputs = {"s": s, "ds": ds}
        assert system.explain(inputs).strategy == "scalar"
        assert float(system.evaluate(inputs)["u"]) == plan.evaluate([float(s), float(ds)])["u"]
    assert float(system.evaluate({"s": 1, "ds": 0})["u"]) == -float(system.evaluate({"s": -1, "ds": 0})["u"])


@pytest.mark.parametrize("flag", [True, False, np.True_, np.False_])
def test_booleans_are_refused_as_before(flag: object) -> None:
    system = load_shipped("hdfsmc-table1")
    with pytest.raises(EvaluationError, match=r"^input 's': expected .*a boolean") as info:
        system.evaluate({"s": flag, "ds": 0.0})
    with pytest.raises(EvaluationError) as forced:
        system.evaluate({"s": flag, "ds": 0.0}, strategy="scalar")
    assert str(forced.value) == str(info.value)  # the input's problem, not the path's


def test_an_integer_too_large_for_a_float_keeps_its_message() -> None:
    system = load_shipped("hdfsmc-table1")
    with pytest.raises(EvaluationError, match="fit in a float"):
        system.evaluate({"s": 10**400, "ds": 0.0})


def test_the_point_function_is_the_one_point_path() -> None:
    system = load_shipped("hdfsmc-table1")
    f = system.point_function("u")
    rng = np.random.default_rng(2)
    for s, ds in rng.uniform(-1.5, 1.5, (50, 2)).tolist():
        assert f(s, ds) == float(system.evaluate({"s": s, "ds": ds})["u"])
        assert f(np.float64(s), ds) == f(s, ds)
    assert math.isnan(f(math.nan, 0.0))
