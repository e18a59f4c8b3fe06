"""Hedges (fuzzyslide.hedges): the registry's closed forms, their algebra, their use in rules, registration.

Oracles: the closed forms of the module docstring (Zadeh's concentration ``very = μ²`` and dilation
``somewhat = √μ``, fuzzylite's contrast intensifier ``extremely`` and its inverse ``seldom``, the
complement ``not``); identities between them that do not use the implementation (``seldom`` undoes
``extremely``, ``very`` undoes ``somewhat``, the contrast operators are odd about ½); and, in the
peers environment, pyfuzzylite's hedges.  (``extremely`` is not ``μ³``: fuzzylite's definition,
followed here, is the contrast intensifier; ``cubed``, μ³, is Octave's ``extremely``.)
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from fuzzyslide import InputVariable, MamdaniSystem, OutputVariable, Triangle
from fuzzyslide.errors import BuildError, ParameterError
from fuzzyslide.hedges import HEDGES, register_hedge

from .peers import require_peer

BUILT_IN = ("not", "very", "somewhat", "extremely", "seldom", "any", "cubed")

CLOSE = 1e-15
"""Round-off of one or two float operations on a degree in [0, 1] (a few ulps of 1)."""

degrees = hnp.arrays(
    np.float64,
    hnp.array_shapes(min_dims=0, max_dims=3, max_side=5),
    elements=st.floats(0.0, 1.0, allow_nan=False),
)


def _extremely(mu: float) -> float:
    return 2.0 * mu**2 if mu <= 0.5 else 1.0 - 2.0 * (1.0 - mu) ** 2


def _seldom(mu: float) -> float:
    return math.sqrt(mu / 2.0) if mu <= 0.5 else 1.0 - math.sqrt((1.0 - mu) / 2.0)


CLOSED_FORMS = {
    "not": lambda mu: 1.0 - mu,
    "very": lambda mu: mu**2,
    "somewhat": math.sqrt,
    "extremely": _extremely,
    "seldom": _seldom,
    "any": lambda mu: 1.0,
    "cubed": lambda mu: mu**3,
}


def test_the_registry_holds_the_documented_hedges_in_order() -> None:
    assert tuple(HEDGES) == BUILT_IN


@pytest.mark.parametrize("key", BUILT_IN)
@given(mu=degrees)
@pytest.mark.slow
def test_each_hedge_is_its_closed_form_element_wise_in_the_input_shape(key: str, mu: np.ndarray) -> None:
    result = np.asarray(HEDGES[key](mu))
    assert result.shape == mu.shape
    expected = np.array([CLOSED_FORMS[key](float(m)) for m in mu.reshape(-1)]).reshape(mu.shape)
    np.testing.assert_allclose(result, expected, rtol=0, atol=CLOSE)
    assert ((result >= 0.0) & (result <= 1.0)).all()


@given(mu=degrees)
def test_very_and_somewhat_are_exactly_the_square_and_the_square_root(mu: np.ndarray) -> None:
    np.testing.assert_array_equal(HEDGES["very"](mu), mu * mu)
    np.testing.assert_array_equal(HEDGES["somewhat"](mu), np.sqrt(mu))


@given(k=st.integers(0, 2**20))
def test_the_hedges_invert_and_mirror_one_another(k: int) -> None:
    mu = k / 2**20  # dyadic: 1 - mu is exact, so the mirror identity is not lost in round-off near 0
    x = np.float64(mu)
    assert float(HEDGES["not"](HEDGES["not"](x))) == pytest.approx(mu, abs=CLOSE)
    assert float(HEDGES["very"](HEDGES["somewhat"](x))) == pytest.approx(mu, abs=4 * CLOSE)
    assert float(HEDGES["seldom"](HEDGES["extremely"](x))) == pytest.approx(mu, abs=4 * CLOSE)
    # The contrast operators are odd about the crossover 1/2: h(1 - μ) = 1 - h(μ).
    for key in ("extremely", "seldom"):
        assert float(HEDGES[key](1.0 - x)) == pytest.approx(1.0 - float(HEDGES[key](x)), abs=4 * CLOSE)


@pytest.mark.parametrize(
    ("key", "below_under_half", "below_over_half"),
    [
        ("very", True, True),  # concentration: below the identity everywhere
        ("somewhat", False, False),  # dilation: above it
        ("extremely", True, False),  # contrast: away from 1/2 on both sides
        ("seldom", False, True),  # its inverse: towards 1/2
        ("cubed", True, True),  # Octave's extremely: a stronger concentration
    ],
)
def test_the_modifiers_fix_zero_and_one_keep_order_and_move_the_documented_way(
    key: str, below_under_half: bool, below_over_half: bool
) -> None:
    grid = np.linspace(0.0, 1.0, 1001)
    values = HEDGES[key](grid)
    assert values[0] == 0.0 and values[-1] == 1.0
    assert (np.diff(values) >= 0).all()
    for part, below in ((grid <= 0.5, below_under_half), (grid >= 0.5, below_over_half)):
        difference = values[part] - grid[part]
        assert (difference <= CLOSE).all() if below else (difference >= -CLOSE).all()


def _one_input(rule: str) -> MamdaniSystem:
    x = InputVariable("x", 0, 1, {"low": Triangle(-1, 0, 1), "high": Triangle(0, 1, 2)})
    y = OutputVariable("y", 0, 1, {"low": Triangle(-1, 0, 1), "high": Triangle(0, 1, 2)})
    return MamdaniSystem([x], [y], [rule, "if x is high then y is high"])


@pytest.mark.parametrize(
    ("words", "oracle"),
    [
        ("very", lambda low: low**2),
        ("not", lambda low: 1.0 - low),
        ("very not", lambda low: (1.0 - low) ** 2),  # the hedge nearest the term applies first
        ("not very", lambda low: 1.0 - low**2),
        ("somewhat very", lambda low: low),
        ("any", lambda low: np.ones_like(low)),
    ],
)
def test_a_rule_fires_at_the_hedged_degree_of_its_term(words: str, oracle: object) -> None:
    system = _one_input(f"if x is {words} low then y is low")
    x = np.linspace(0.0, 1.0, 11)
    low = 1.0 - x  # Triangle(-1, 0, 1) on [0, 1]
    firing = system.inference({"x": x}).firing[:, 0]
    np.testing.assert_allclose(firing, oracle(low), rtol=0, atol=CLOSE)  # type: ignore[operator]


def test_a_registered_hedge_is_usable_in_rules_until_removed() -> None:
    register_hedge("doubly", lambda mu: mu**4)
    try:
        assert "doubly" in HEDGES
        system = _one_input("if x is doubly low then y is low")
        x = np.array([0.0, 0.25, 0.5])
        np.testing.assert_allclose(system.inference({"x": x}).firing[:, 0], (1.0 - x) ** 4, rtol=0, atol=CLOSE)
    finally:
        del HEDGES["doubly"]
    # Removed, the word is no hedge: it reads as the term, and the real term is out of place.
    with pytest.raises(BuildError, match="expected 'and', 'or' or 'then', but found 'low' at column 16"):
        _one_input("if x is doubly low then y is low")


@pytest.mark.parametrize(
    "key",
    ["Strongly", "very much", "", "2x", "very-much", "Ä"],
)
def test_register_hedge_refuses_a_key_that_is_not_a_lower_case_word(key: str) -> None:
    with pytest.raises(ParameterError) as info:
        register_hedge(key, lambda mu: mu)
    assert str(info.value) == f"a hedge key must be a lower-case word, but got {key!r}"
    assert key not in HEDGES


@pytest.mark.parametrize("key", BUILT_IN)
def test_register_hedge_refuses_a_taken_key_and_keeps_the_old_hedge(key: str) -> None:
    before = HEDGES[key]
    with pytest.raises(ParameterError, match=f"^hedge '{key}' is already registered$"):
        register_hedge(key, lambda mu: mu)
    assert HEDGES[key] is before


@pytest.mark.peer
def test_hedges_agree_with_pyfuzzylite() -> None:
    fl = require_peer("fuzzylite")
    peers = {
        "not": fl.Not(),
        "very": fl.Very(),
        "somewhat": fl.Somewhat(),
        "extremely": fl.Extremely(),
        "seldom": fl.Seldom(),
        "any": fl.Any(),
    }
    grid = np.linspace(0.0, 1.0, 101)
    for key, peer in peers.items():
        theirs = np.array([float(peer.hedge(float(mu))) for mu in grid])
        np.testing.assert_allclose(HEDGES[key](grid), theirs, rtol=0, atol=CLOSE, err_msg=key)
