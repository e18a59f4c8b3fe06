"""Operators: hand-computed values and the axioms of t-norms and s-norms."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from fuzzyslide.errors import ParameterError, UnknownNameError
from fuzzyslide.hedges import HEDGES, register_hedge
from fuzzyslide.norms import AGGREGATIONS, IMPLICATIONS, S_NORMS, T_NORMS, Operator, lookup, register_operator

EXACT = 1e-15
"""Hand-computed values of rational expressions: agreement to rounding."""

degree = st.floats(0.0, 1.0)


@pytest.mark.parametrize(
    ("key", "a", "b", "expected"),
    [
        ("minimum", 0.3, 0.7, 0.3),
        ("product", 0.5, 0.4, 0.2),
        ("bounded_difference", 0.7, 0.6, 0.3),
        ("bounded_difference", 0.2, 0.3, 0.0),
        ("drastic_product", 0.5, 1.0, 0.5),
        ("drastic_product", 0.5, 0.9, 0.0),
        ("einstein_product", 0.5, 0.5, 0.25 / 1.25),
        ("hamacher_product", 0.5, 0.5, 0.25 / 0.75),
        ("hamacher_product", 0.0, 0.0, 0.0),
        ("nilpotent_minimum", 0.6, 0.5, 0.5),
        ("nilpotent_minimum", 0.4, 0.5, 0.0),
    ],
)
def test_t_norm_values(key: str, a: float, b: float, expected: float) -> None:
    assert float(T_NORMS[key](a, b)) == pytest.approx(expected, abs=EXACT)


@pytest.mark.parametrize(
    ("key", "a", "b", "expected"),
    [
        ("maximum", 0.3, 0.7, 0.7),
        ("probabilistic_sum", 0.5, 0.5, 0.75),
        ("bounded_sum", 0.7, 0.6, 1.0),
        ("bounded_sum", 0.2, 0.3, 0.5),
        ("drastic_sum", 0.5, 0.0, 0.5),
        ("drastic_sum", 0.5, 0.1, 1.0),
        ("einstein_sum", 0.5, 0.5, 1.0 / 1.25),
        ("hamacher_sum", 0.5, 0.5, 0.5 / 0.75),
        ("hamacher_sum", 1.0, 1.0, 1.0),
        ("nilpotent_maximum", 0.3, 0.4, 0.4),
        ("nilpotent_maximum", 0.6, 0.5, 1.0),
    ],
)
def test_s_norm_values(key: str, a: float, b: float, expected: float) -> None:
    assert float(S_NORMS[key](a, b)) == pytest.approx(expected, abs=EXACT)


@pytest.mark.parametrize("key", sorted(T_NORMS))
@given(a=degree, b=degree, c=degree)
def test_t_norm_axioms(key: str, a: float, b: float, c: float) -> None:
    t = T_NORMS[key]
    assert float(t(a, 1.0)) == pytest.approx(a, abs=1e-12)  # identity
    assert float(t(a, 0.0)) == pytest.approx(0.0, abs=1e-12)
    assert float(t(a, b)) == pytest.approx(float(t(b, a)), abs=1e-12)  # commutative
    low, high = sorted((b, c))
    assert float(t(a, low)) <= float(t(a, high)) + 1e-12  # monotone
    assert 0.0 <= float(t(a, b)) <= min(a, b) + 1e-12


@pytest.mark.parametrize("key", sorted(S_NORMS))
@given(a=degree, b=degree, c=degree)
def test_s_norm_axioms(key: str, a: float, b: float, c: float) -> None:
    s = S_NORMS[key]
    assert float(s(a, 0.0)) == pytest.approx(a, abs=1e-12)
    assert float(s(a, 1.0)) == pytest.approx(1.0, abs=1e-12)
    assert float(s(a, b)) == pytest.approx(float(s(b, a)), abs=1e-12)
    low, high = sorted((b, c))
    assert float(s(a, low)) <= float(s(a, high)) + 1e-12
    assert max(a, b) - 1e-12 <= float(s(a, b)) <= 1.0 + 1e-12


def test_reduce_folds_along_any_axis() -> None:
    values = np.array([[0.2, 0.5, 0.9], [0.6, 0.1, 0.3]])
    for key, op in T_NORMS.items():
        folded = op(op(values[:, 0], values[:, 1]), values[:, 2])
        np.testing.assert_allclose(op.reduce(values, axis=1), folded, atol=EXACT, err_msg=key)
        np.testing.assert_allclose(op.reduce(values.T, axis=0), folded, atol=EXACT, err_msg=key)
    assert AGGREGATIONS["sum"].reduce(values, axis=1).tolist() == pytest.approx([1.6, 1.0])
    np.testing.assert_array_equal(S_NORMS["maximum"].reduce(np.zeros((2, 0)), axis=1), [0.0, 0.0])


def test_registries_and_lookup() -> None:
    assert set(IMPLICATIONS) == set(T_NORMS)
    assert {"maximum", "sum", "probabilistic_sum"} <= set(AGGREGATIONS)
    assert lookup("t-norm", "min") is T_NORMS["minimum"]
    assert lookup("aggregation", "probor") is AGGREGATIONS["probabilistic_sum"]
    with pytest.raises(UnknownNameError, match="unknown t-norm 'mean'; expected one of"):
        lookup("t-norm", "mean")
    op = Operator("half_test", lambda a, b: 0.5 * (a + b), 0.0)
    try:
        register_operator("s-norm", op)
        assert lookup("s-norm", "half_test") is op
        with pytest.raises(ParameterError, match="already registered"):
            register_operator("s-norm", op)
    finally:
        S_NORMS.pop("half_test")
    with pytest.raises(ParameterError, match="unknown operator family"):
        register_operator("x-norm", op)


@pytest.mark.parametrize(
    ("key", "x", "expected"),
    [
        ("not", 0.3, 0.7),
        ("very", 0.5, 0.25),
        ("somewhat", 0.25, 0.5),
        ("extremely", 0.25, 0.125),
        ("extremely", 0.75, 1 - 2 * 0.25**2),
        ("seldom", 0.5, 0.5),
        ("seldom", 0.08, 0.2),
        ("any", 0.1, 1.0),
    ],
)
def test_hedges(key: str, x: float, expected: float) -> None:
    assert float(HEDGES[key](np.float64(x))) == pytest.approx(expected, abs=EXACT)


def test_register_hedge_validates() -> None:
    with pytest.raises(ParameterError, match="lower-case word"):
        register_hedge("Very Much", lambda v: v)
    with pytest.raises(ParameterError, match="already registered"):
        register_hedge("very", lambda v: v)
