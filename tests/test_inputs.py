"""Real-number inputs (fuzzyslide._inputs.real_array), called directly.

The contract is the module docstring's: real numbers of every Python and numpy kind become float64
with the values ``float()`` gives them (NaN and infinities included: the range policy decides about
those later); complex numbers, ``None``, strings, bytes, booleans, masked values and other objects
are refused with an :class:`~fuzzyslide.errors.EvaluationError` that names the input.  Through
``MamdaniSystem.evaluate`` the same refusals are checked in tests/test_engine.py.
"""

from __future__ import annotations

import math
from decimal import Decimal
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from fuzzyslide._inputs import real_array
from fuzzyslide.errors import EvaluationError

WHAT = "input 's'"


def _refusal(value: object, columns: tuple[str, ...] = ()) -> str:
    with pytest.raises(EvaluationError) as info:
        real_array(value, WHAT, columns)
    assert isinstance(info.value, ValueError)
    return str(info.value)


reals = st.one_of(
    st.integers(-(2**70), 2**70),
    st.floats(allow_nan=True, allow_infinity=True),
    st.fractions(max_denominator=1000),
    st.decimals(allow_nan=False, places=6, min_value=-1e6, max_value=1e6),
)


@given(values=st.lists(reals, max_size=8))
def test_real_numbers_of_mixed_kinds_become_their_float_values(values: list[object]) -> None:
    result = real_array(values, WHAT)
    assert result.dtype == np.float64 and result.shape == (len(values),)
    expected = np.array([float(v) for v in values], dtype=np.float64)  # type: ignore[arg-type]
    np.testing.assert_array_equal(result, expected)  # NaN equals NaN here


@pytest.mark.parametrize(
    "value",
    [
        3,
        np.int8(-3),
        np.uint64(2**64 - 1),
        np.float32(0.1),
        np.float16(0.5),
        math.nan,
        -math.inf,
        Fraction(1, 3),
        Decimal("0.1"),
        [[1, 2], [3, 4]],
        np.arange(6, dtype=np.int64).reshape(2, 3),
    ],
    ids=lambda v: type(v).__name__,
)
def test_numbers_keep_their_shape_and_float_value(value: object) -> None:
    result = real_array(value, WHAT)
    assert result.dtype == np.float64 and result.shape == np.shape(value)
    np.testing.assert_array_equal(result, np.asarray(value).astype(np.float64))


def test_a_float64_array_is_returned_itself_and_nan_is_kept() -> None:
    values = np.array([0.5, np.nan, np.inf])
    assert real_array(values, WHAT) is values
    assert np.isnan(real_array(np.nan, WHAT)) and real_array(np.nan, WHAT).shape == ()


def test_integers_beyond_float64_precision_round_as_float_does() -> None:
    big = 2**53 + 1
    assert real_array([big], WHAT)[0] == float(big) == 2.0**53


def test_a_masked_array_without_masked_values_is_accepted() -> None:
    data = np.ma.masked_array([0.1, 0.2], mask=[False, False])
    np.testing.assert_array_equal(real_array(data, WHAT), [0.1, 0.2])


@pytest.mark.parametrize(
    ("value", "message"),
    [
        (
            np.array([0.3 + 0j]),
            "expected real numbers, but got complex128 (complex numbers are refused even "
            "with a zero imaginary part: pass x.real)",
        ),
        (
            np.complex64(1),
            "expected real numbers, but got complex64 (complex numbers are refused even with a "
            "zero imaginary part: pass x.real)",
        ),
        (None, "expected real numbers, but got None"),
        ([None], "expected real numbers, but got None (at index 0); a missing value is NaN"),
        ("0.5", "expected real numbers, but got str '0.5'"),
        (b"0.5", "expected real numbers, but got bytes b'0.5'"),
        (["a", "b"], "expected real numbers, but got strings"),
        ([b"a"], "expected real numbers, but got bytes"),
        (True, "expected real numbers, but got a boolean (True)"),
        (np.bool_(False), "expected real numbers, but got a boolean (False)"),
        (np.array([True]), "expected real numbers, but got booleans"),
        (
            [0.5, [True]],
            "expected a number or an array of numbers (of one shape), but numpy cannot make an array of it",
        ),
        ([[0.5], [True]], "expected real numbers, but got booleans among them"),
        ((1, np.bool_(True)), "expected real numbers, but got booleans among them"),
        (np.array([1.0, False], dtype=object), "expected real numbers, but got a boolean (False) (at index 1)"),
        (np.array([[1.0, "x"]], dtype=object), "expected real numbers, but got str 'x' (at index (0, 1))"),
        ([1.0, 1j], "expected real numbers, but got complex128"),
        (np.array([1, object()], dtype=object), "expected real numbers, but got object (at index 1)"),
        (np.array(["2024-01-01"], dtype="datetime64[D]"), "expected real numbers, but got datetime64[D]"),
        (
            np.ma.masked_array([0.1, 0.2, 0.3], mask=[True, False, True]),
            "expected real numbers, but got a masked array with 2 masked values; fill them first (x.filled(np.nan))",
        ),
    ],
    ids=repr,
)
def test_what_is_not_a_real_number_is_refused_naming_the_input(value: object, message: str) -> None:
    assert _refusal(value).startswith(f"{WHAT}: {message}")


def test_a_huge_integer_or_fraction_that_does_not_fit_a_float_is_refused() -> None:
    assert _refusal([10**400]).startswith(f"{WHAT}: expected real numbers that fit in a float, but got ")
    assert _refusal([Fraction(10**400, 3)]).startswith(f"{WHAT}: expected real numbers that fit in a float")


def test_the_column_of_an_array_of_points_is_named() -> None:
    points = np.array([[0.1, 0.2], [0.3, None]], dtype=object)
    assert _refusal(points, ("s", "ds")) == (
        "input 'ds': expected real numbers, but got None (in row 1 of the input array); a missing value is NaN"
    )
    assert _refusal(np.array([0.1, "0.2"], dtype=object), ("s", "ds")) == (
        "input 'ds': expected real numbers, but got str '0.2'"
    )
    # Columns that do not match the array's last axis are not guessed at.
    assert _refusal(np.array([0.1, 0.2, None], dtype=object), ("s", "ds")).startswith(
        f"{WHAT}: expected real numbers, but got None (at index 2)"
    )
