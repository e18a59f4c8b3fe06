"""How :func:`~fuzzyslide.tune.fit` parametrizes one term: its location (the peak) and widths in spans.

A triangle is its peak and its left and right widths, a trapezoid the centre and half-width of its
top and its two slope widths, a Gaussian its mean and sigma; widths are in units of the variable's
span (``high - low``).  Each supported membership class has one :class:`_Shape` in the explicit
registry ``_SHAPES``, which also says how a term mirrors about the centre of its range and how a
term that is its own mirror image is parametrized.  Private to :mod:`fuzzyslide.tune`.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from ..errors import ParameterError
from ..membership import Gaussian, MembershipFunction, Trapezoid, Triangle
from ..variable import LinguisticVariable

__all__: list[str] = []


@dataclass(frozen=True)
class _Shape:
    """How one membership class is parametrized: a location (the peak) and widths in spans."""

    names: tuple[str, ...]
    """Names of the shape parameters (after the location)."""
    can_be_zero: tuple[bool, ...]
    """Whether a shape parameter's lower bound is 0 rather than ``min_width``."""
    split: Callable[[Any, float], tuple[float, tuple[float, ...]]]
    """``(term, span) -> (location, shape values in spans)``."""
    make: Callable[[float, Sequence[float], float, float], MembershipFunction]
    """``(location, shape values, span, height) -> term``."""
    mirror: Callable[[Sequence[float]], tuple[float, ...]]
    """Shape values of the mirror image."""
    middle_names: tuple[str, ...]
    """Shape parameters of a term that is its own mirror image."""
    middle_reduce: Callable[[Sequence[float]], tuple[float, ...]]
    """Full shape values -> the symmetric term's (averaging the two sides)."""
    middle_expand: Callable[[Sequence[float]], tuple[float, ...]]
    """The symmetric term's shape values -> full shape values."""


def _split_triangle(mf: Triangle, span: float) -> tuple[float, tuple[float, ...]]:
    return mf.peak, ((mf.peak - mf.left) / span, (mf.right - mf.peak) / span)


def _make_triangle(location: float, shape: Sequence[float], span: float, height: float) -> MembershipFunction:
    return Triangle(location - shape[0] * span, location, location + shape[1] * span, height=height)


def _split_trapezoid(mf: Trapezoid, span: float) -> tuple[float, tuple[float, ...]]:
    centre = 0.5 * (mf.left_top + mf.right_top)
    return centre, (
        0.5 * (mf.right_top - mf.left_top) / span,
        (mf.left_top - mf.left) / span,
        (mf.right - mf.right_top) / span,
    )


def _make_trapezoid(location: float, shape: Sequence[float], span: float, height: float) -> MembershipFunction:
    left_top, right_top = location - shape[0] * span, location + shape[0] * span
    return Trapezoid(left_top - shape[1] * span, left_top, right_top, right_top + shape[2] * span, height=height)


def _split_gaussian(mf: Gaussian, span: float) -> tuple[float, tuple[float, ...]]:
    return mf.mean, (mf.sigma / span,)


def _make_gaussian(location: float, shape: Sequence[float], span: float, height: float) -> MembershipFunction:
    return Gaussian(location, shape[0] * span, height=height)


_SHAPES: dict[type[MembershipFunction], _Shape] = {
    Triangle: _Shape(
        names=("left_width", "right_width"),
        can_be_zero=(False, False),
        split=_split_triangle,
        make=_make_triangle,
        mirror=lambda v: (v[1], v[0]),
        middle_names=("width",),
        middle_reduce=lambda v: (0.5 * (v[0] + v[1]),),
        middle_expand=lambda v: (v[0], v[0]),
    ),
    Trapezoid: _Shape(
        names=("top_half_width", "left_width", "right_width"),
        can_be_zero=(True, False, False),
        split=_split_trapezoid,
        make=_make_trapezoid,
        mirror=lambda v: (v[0], v[2], v[1]),
        middle_names=("top_half_width", "width"),
        middle_reduce=lambda v: (v[0], 0.5 * (v[1] + v[2])),
        middle_expand=lambda v: (v[0], v[1], v[1]),
    ),
    Gaussian: _Shape(
        names=("sigma",),
        can_be_zero=(False,),
        split=_split_gaussian,
        make=_make_gaussian,
        mirror=lambda v: (v[0],),
        middle_names=("sigma",),
        middle_reduce=lambda v: (v[0],),
        middle_expand=lambda v: (v[0],),
    ),
}


def _shape_of(variable: LinguisticVariable, name: str, mf: MembershipFunction) -> _Shape:
    shape = _SHAPES.get(type(mf))
    if shape is None:
        raise ParameterError(
            f"fit: term '{name}' of '{variable.name}' is a {mf.key}; fit tunes triangle, trapezoid and "
            "gaussian terms only (leave this variable out of the tuned groups)"
        )
    return shape
