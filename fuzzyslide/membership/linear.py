"""Piecewise-linear membership functions, and the fast stacked evaluation of triangles and trapezoids.

:class:`Triangle`, :class:`Trapezoid`, :class:`PiecewiseLinear`, :class:`Ramp` and
:class:`Rectangle` report their :meth:`~fuzzyslide.membership.MembershipFunction.vertices`,
which lets the engine integrate them exactly; :class:`Singleton` is a single point of
degree 1 (no area).  Triangles and trapezoids without vertical sides stack into
``min(rise (x - left), fall (right - x))`` clipped to [0, 1], the engine's batch hot path.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from .._typing import ArrayLike, FloatArray
from ..errors import ParameterError
from .base import MAX_MAGNITUDE, MembershipFunction, _finite, _ordered

__all__ = ["PiecewiseLinear", "Ramp", "Rectangle", "Singleton", "Trapezoid", "Triangle"]


def _ramp_up(x: FloatArray, start: FloatArray, end: FloatArray) -> FloatArray:
    """0 up to ``start``, 1 from ``end`` on, linear between; a step at ``start`` when equal."""
    width = end - start
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        linear = np.clip((x - start) / np.where(width > 0, width, 1.0), 0.0, 1.0)
    return np.where(width > 0, linear, (x >= start).astype(np.float64))


def _ramp_down(x: FloatArray, start: FloatArray, end: FloatArray) -> FloatArray:
    """1 up to ``start``, 0 from ``end`` on, linear between; a step at ``end`` when equal."""
    width = end - start
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        linear = np.clip((end - x) / np.where(width > 0, width, 1.0), 0.0, 1.0)
    return np.where(width > 0, linear, (x <= end).astype(np.float64))


def _stack_linear(
    left: FloatArray, left_top: FloatArray, right_top: FloatArray, right: FloatArray
) -> Callable[[FloatArray], FloatArray] | None:
    """Fast evaluation of trapezoids (triangles when the tops coincide) without vertical sides.

    ``min(rise (x - left), fall (right - x))`` clipped to [0, 1]; for triangles the
    two lines meet at 1, so only the clip at 0 is needed.
    """
    if not (np.all(left_top > left) and np.all(right > right_top)):
        return None
    with np.errstate(over="ignore", divide="ignore"):
        rise = 1.0 / (left_top - left)
        fall = 1.0 / (right - right_top)
    if not (np.all(np.isfinite(rise)) and np.all(np.isfinite(fall))):
        return None  # widths below the float range: the careful kernel handles them
    triangles = bool(np.all(left_top == right_top))

    def evaluate(x: FloatArray) -> FloatArray:
        up = x - left
        up *= rise
        down = right - x
        down *= fall
        np.minimum(up, down, out=up)
        np.maximum(up, 0.0, out=up)
        if not triangles:
            np.minimum(up, 1.0, out=up)
        return up

    def unclipped(x: FloatArray) -> FloatArray:
        """``min(up, down)`` before the clip to [0, 1] (for callers that clip later)."""
        up = x - left
        up *= rise
        down = right - x
        down *= fall
        np.minimum(up, down, out=up)
        return up

    if max(float(rise.max()), float(fall.max())) * _SPAN > _OVERFLOW:
        # A side so steep that (x - left) * rise can overflow inside the universe: ±inf is the right
        # value (the clips map it to 0 or 1), so the warning is silenced, for these stacks only (it
        # costs a microsecond per call).
        def guarded(x: FloatArray) -> FloatArray:
            with np.errstate(over="ignore"):
                return evaluate(x)

        def guarded_unclipped(x: FloatArray) -> FloatArray:
            with np.errstate(over="ignore"):
                return unclipped(x)

        guarded.unclipped = guarded_unclipped  # type: ignore[attr-defined]
        return guarded
    evaluate.unclipped = unclipped  # type: ignore[attr-defined]
    return evaluate


_SPAN = 4.0 * MAX_MAGNITUDE
"""The largest ``|x - left|`` inside a universe (bounds and parameters are at most MAX_MAGNITUDE)."""
_OVERFLOW = 1e300
"""A product above this is too close to the float range (1.8e308) for comfort."""


@dataclass(frozen=True)
class Triangle(MembershipFunction):
    """Triangle rising from ``left`` to 1 at ``peak``, falling to 0 at ``right``.

    ``left == peak`` or ``peak == right`` gives a vertical side (a left or right
    shoulder within a universe that starts or ends there).  Matches MATLAB's
    ``trimf [a b c]`` and fuzzylite's ``Triangle``.

    Parameters
    ----------
    left : float
        Left foot.
    peak : float
        Where the degree is 1; ``left <= peak <= right``.
    right : float
        Right foot; ``left < right``.
    height : float, default 1.0
        Height of the whole function, in (0, 1]; keyword-only.

    Raises
    ------
    ParameterError
        If a parameter is not finite, the parameters are out of order,
        ``left == right``, or ``height`` is outside (0, 1].

    Examples
    --------
    >>> from fuzzyslide.membership import Triangle
    >>> tri = Triangle(0.0, 1.0, 3.0)
    >>> float(tri(1.0))
    1.0
    >>> tri([0.5, 2.0, 4.0]).tolist()
    [0.5, 0.5, 0.0]
    >>> Triangle(0.0, 1.0, 3.0, height=0.5)([1.0]).tolist()
    [0.5]
    """

    left: float
    peak: float
    right: float

    key: ClassVar[str] = "triangle"
    parameter_names: ClassVar[tuple[str, ...]] = ("left", "peak", "right")
    is_piecewise_linear: ClassVar[bool] = True

    def _validate(self) -> None:
        _ordered("Triangle", self.parameter_names, self.parameters)
        if self.left == self.right:
            raise ParameterError(f"Triangle: expected left < right, but got left = right = {self.left}")

    @staticmethod
    def kernel(x: FloatArray, *parameters: FloatArray) -> FloatArray:
        left, peak, right = parameters
        return np.minimum(_ramp_up(x, left, peak), _ramp_down(x, peak, right))

    @classmethod
    def stack(cls, parameters: tuple[FloatArray, ...]) -> Callable[[FloatArray], FloatArray]:
        left, peak, right = parameters
        return _stack_linear(left, peak, peak, right) or super().stack(parameters)

    def core_center(self) -> float:
        return self.peak

    def characteristic_points(self) -> tuple[float, ...]:
        return self.parameters

    def vertices(self) -> tuple[FloatArray, FloatArray]:
        xs = np.array([self.left, self.peak, self.right])
        ys = np.array([0.0, 1.0, 0.0]) * self.height
        if self.left == self.peak:
            xs, ys = np.insert(xs, 0, self.left), np.insert(ys, 0, 0.0)
        if self.peak == self.right:
            xs, ys = np.append(xs, self.right), np.append(ys, 0.0)
        return xs, ys


@dataclass(frozen=True)
class Trapezoid(MembershipFunction):
    """Trapezoid: 0 at ``left``, 1 on ``[left_top, right_top]``, 0 at ``right``.

    MATLAB's ``trapmf [a b c d]``; fuzzylite's ``Trapezoid``.  Equal neighbouring
    parameters give a vertical side.

    Parameters
    ----------
    left : float
        Left foot.
    left_top : float
        Start of the top (degree 1).
    right_top : float
        End of the top.
    right : float
        Right foot; ``left <= left_top <= right_top <= right`` and ``left < right``.
    height : float, default 1.0
        Height of the whole function, in (0, 1]; keyword-only.

    Raises
    ------
    ParameterError
        If a parameter is not finite, the parameters are out of order,
        ``left == right``, or ``height`` is outside (0, 1].

    Examples
    --------
    >>> from fuzzyslide.membership import Trapezoid
    >>> trap = Trapezoid(0.0, 1.0, 2.0, 4.0)
    >>> trap([0.5, 1.5, 3.0]).tolist()
    [0.5, 1.0, 0.5]
    >>> trap.core_center()
    1.5
    """

    left: float
    left_top: float
    right_top: float
    right: float

    key: ClassVar[str] = "trapezoid"
    parameter_names: ClassVar[tuple[str, ...]] = ("left", "left_top", "right_top", "right")
    is_piecewise_linear: ClassVar[bool] = True

    def _validate(self) -> None:
        _ordered("Trapezoid", self.parameter_names, self.parameters)
        if self.left == self.right:
            raise ParameterError(f"Trapezoid: expected left < right, but got left = right = {self.left}")

    @staticmethod
    def kernel(x: FloatArray, *parameters: FloatArray) -> FloatArray:
        left, left_top, right_top, right = parameters
        return np.minimum(_ramp_up(x, left, left_top), _ramp_down(x, right_top, right))

    @classmethod
    def stack(cls, parameters: tuple[FloatArray, ...]) -> Callable[[FloatArray], FloatArray]:
        return _stack_linear(*parameters) or super().stack(parameters)

    def core_center(self) -> float:
        return 0.5 * (self.left_top + self.right_top)

    def characteristic_points(self) -> tuple[float, ...]:
        return self.parameters

    def vertices(self) -> tuple[FloatArray, FloatArray]:
        xs = [self.left, self.left_top, self.right_top, self.right]
        ys = [0.0, 1.0, 1.0, 0.0]
        if self.left == self.left_top:
            xs.insert(0, self.left)
            ys.insert(0, 0.0)
        if self.right_top == self.right:
            xs.append(self.right)
            ys.append(0.0)
        return np.array(xs), np.array(ys) * self.height


@dataclass(frozen=True)
class PiecewiseLinear(MembershipFunction):
    """Linear interpolation between points ``(x, y)``; the end values continue outside.

    Parameters
    ----------
    points : sequence of (float, float)
        Sequence of ``(x, y)`` pairs with non-decreasing ``x`` and ``y`` in [0, 1];
        a repeated ``x`` is a jump.  At least two points, spanning a non-empty
        interval.
    height : float, default 1.0
        Scales every ``y``, in (0, 1]; keyword-only.

    Raises
    ------
    ParameterError
        If the points are not pairs of finite numbers, fewer than two, out of order,
        span no interval, have a ``y`` outside [0, 1], or ``height`` is outside (0, 1].

    Examples
    --------
    >>> from fuzzyslide.membership import PiecewiseLinear
    >>> f = PiecewiseLinear([(0, 0), (1, 1), (2, 0.5)])
    >>> f([0.5, 1.0, 1.5, 3.0]).tolist()
    [0.5, 1.0, 0.75, 0.5]
    >>> f.points
    ((0.0, 0.0), (1.0, 1.0), (2.0, 0.5))
    """

    points: tuple[tuple[float, float], ...]

    key: ClassVar[str] = "piecewise_linear"
    parameter_names: ClassVar[tuple[str, ...]] = ()
    is_piecewise_linear: ClassVar[bool] = True
    stackable: ClassVar[bool] = False

    def __post_init__(self) -> None:
        raw = self.points
        try:
            pairs = tuple((float(x), float(y)) for x, y in raw)
        except (TypeError, ValueError):
            raise ParameterError(
                f"PiecewiseLinear: 'points' must be (x, y) pairs of numbers, but got {raw!r}"
            ) from None
        object.__setattr__(self, "points", pairs)
        super().__post_init__()

    def _validate(self) -> None:
        if len(self.points) < 2:
            raise ParameterError(f"PiecewiseLinear: expected at least 2 points, but got {len(self.points)}")
        for i, (x, y) in enumerate(self.points):
            _finite("PiecewiseLinear", f"points[{i}].x", x)
            _finite("PiecewiseLinear", f"points[{i}].y", y)
            if not 0.0 <= y <= 1.0:
                raise ParameterError(f"PiecewiseLinear: points[{i}].y must be in [0, 1], but got {y}")
            if i and x < self.points[i - 1][0]:
                raise ParameterError(
                    f"PiecewiseLinear: x must be non-decreasing, but points[{i}].x = {x} "
                    f"< points[{i - 1}].x = {self.points[i - 1][0]}"
                )
        if self.points[0][0] == self.points[-1][0]:
            raise ParameterError("PiecewiseLinear: the points must span a non-empty interval")

    @property
    def parameters(self) -> tuple[float, ...]:
        return tuple(v for pair in self.points for v in pair)

    @staticmethod
    def kernel(x: FloatArray, *parameters: FloatArray) -> FloatArray:
        flat = np.asarray(parameters, dtype=np.float64).reshape(-1, 2)
        xs, ys = flat[:, 0], flat[:, 1]
        # np.interp takes the right-most y at a repeated x; that is a right-continuous jump.
        return np.interp(x, xs, ys)

    def __call__(self, x: ArrayLike) -> FloatArray:
        values = np.asarray(x, dtype=np.float64)
        xs, ys = self.vertices()
        return np.where(np.isnan(values), np.nan, np.interp(values, xs, ys))

    def core_center(self) -> float:
        xs, ys = self.vertices()
        top = xs[ys == ys.max()]
        return float(0.5 * (top.min() + top.max()))

    def characteristic_points(self) -> tuple[float, ...]:
        return tuple(x for x, _ in self.points)

    def vertices(self) -> tuple[FloatArray, FloatArray]:
        arr = np.array(self.points)
        return arr[:, 0].copy(), arr[:, 1] * self.height

    def to_dict(self) -> dict[str, Any]:
        out = super().to_dict()
        out["parameters"] = [list(p) for p in self.points]
        return out


@dataclass(frozen=True)
class Singleton(MembershipFunction):
    """Degree 1 at ``value`` and 0 elsewhere (fuzzylite's ``Spike`` of zero width).

    It has no area, so centroid and bisector of a singleton output are undefined;
    use it with the ``weighted_average`` defuzzifier.

    Parameters
    ----------
    value : float
        The only point where the degree is non-zero.
    height : float, default 1.0
        The degree at ``value``, in (0, 1]; keyword-only.

    Raises
    ------
    ParameterError
        If a parameter is not finite or ``height`` is outside (0, 1].

    Examples
    --------
    >>> from fuzzyslide.membership import Singleton
    >>> Singleton(2.0)([1.0, 2.0, 3.0]).tolist()
    [0.0, 1.0, 0.0]
    """

    value: float

    key: ClassVar[str] = "singleton"
    parameter_names: ClassVar[tuple[str, ...]] = ("value",)

    @staticmethod
    def kernel(x: FloatArray, *parameters: FloatArray) -> FloatArray:
        (value,) = parameters
        result: FloatArray = (x == value).astype(np.float64)
        return result

    def core_center(self) -> float:
        return self.value


@dataclass(frozen=True)
class Ramp(MembershipFunction):
    """Linear ramp from 0 at ``start`` to 1 at ``end``, constant beyond.

    Rising if ``start < end``, falling if ``start > end``.  fuzzylite's ``Ramp``.

    Parameters
    ----------
    start : float
        Where the degree is 0.
    end : float
        Where the degree is 1; ``start != end``.
    height : float, default 1.0
        Height of the whole function, in (0, 1]; keyword-only.

    Raises
    ------
    ParameterError
        If a parameter is not finite, ``start == end``, or ``height`` is outside (0, 1].

    Examples
    --------
    >>> from fuzzyslide.membership import Ramp
    >>> Ramp(0.0, 2.0)([-1.0, 1.0, 3.0]).tolist()
    [0.0, 0.5, 1.0]
    >>> Ramp(2.0, 0.0)([-1.0, 1.0, 3.0]).tolist()
    [1.0, 0.5, 0.0]
    """

    start: float
    end: float

    key: ClassVar[str] = "ramp"
    parameter_names: ClassVar[tuple[str, ...]] = ("start", "end")
    is_piecewise_linear: ClassVar[bool] = True

    def _validate(self) -> None:
        if self.start == self.end:
            raise ParameterError(f"Ramp: expected start != end, but got start = end = {self.start}")

    @staticmethod
    def kernel(x: FloatArray, *parameters: FloatArray) -> FloatArray:
        start, end = parameters
        with np.errstate(divide="ignore", invalid="ignore"):
            result: FloatArray = np.clip((x - start) / (end - start), 0.0, 1.0)
        return result

    def core_center(self) -> float:
        return self.end

    def characteristic_points(self) -> tuple[float, ...]:
        return (self.start, self.end)

    def vertices(self) -> tuple[FloatArray, FloatArray]:
        if self.start < self.end:
            return np.array([self.start, self.end]), np.array([0.0, self.height])
        return np.array([self.end, self.start]), np.array([self.height, 0.0])


@dataclass(frozen=True)
class Rectangle(MembershipFunction):
    """Rectangle: 1 on ``[start, end]``, 0 elsewhere.

    fuzzylite's ``Rectangle``.

    Parameters
    ----------
    start : float
        Left edge (included).
    end : float
        Right edge (included); ``start < end``.
    height : float, default 1.0
        Height of the whole function, in (0, 1]; keyword-only.

    Raises
    ------
    ParameterError
        If a parameter is not finite, ``start >= end``, or ``height`` is outside (0, 1].

    Examples
    --------
    >>> from fuzzyslide.membership import Rectangle
    >>> Rectangle(0.0, 1.0)([-0.5, 0.0, 1.0, 1.5]).tolist()
    [0.0, 1.0, 1.0, 0.0]
    """

    start: float
    end: float

    key: ClassVar[str] = "rectangle"
    parameter_names: ClassVar[tuple[str, ...]] = ("start", "end")
    is_piecewise_linear: ClassVar[bool] = True

    def _validate(self) -> None:
        _ordered("Rectangle", self.parameter_names, self.parameters)
        if self.start == self.end:
            raise ParameterError(f"Rectangle: expected start < end, but got start = end = {self.start}")

    @staticmethod
    def kernel(x: FloatArray, *parameters: FloatArray) -> FloatArray:
        start, end = parameters
        result: FloatArray = ((x >= start) & (x <= end)).astype(np.float64)
        return result

    def core_center(self) -> float:
        return 0.5 * (self.start + self.end)

    def characteristic_points(self) -> tuple[float, ...]:
        return (self.start, self.end)

    def vertices(self) -> tuple[FloatArray, FloatArray]:
        h = self.height
        return np.array([self.start, self.start, self.end, self.end]), np.array([0.0, h, h, 0.0])
