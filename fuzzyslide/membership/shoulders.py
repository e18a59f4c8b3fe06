"""Smooth shoulders (S- and Z-curves) and the bumps built from two of them.

Sigmoids (:class:`Sigmoid`, and their difference and product), MATLAB's quadratic
splines (:class:`SShape`, :class:`ZShape` and :class:`PiShape`, an S-curve up and a
Z-curve down) and fuzzylite's rational :class:`Concave` shoulder.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from .._typing import FloatArray
from ..errors import ParameterError
from .base import MembershipFunction, _ordered

__all__ = ["Concave", "DifferenceOfSigmoids", "PiShape", "ProductOfSigmoids", "SShape", "Sigmoid", "ZShape"]


def _sigmoid(x: FloatArray, inflection: FloatArray, slope: FloatArray) -> FloatArray:
    with np.errstate(over="ignore"):
        result: FloatArray = 1.0 / (1.0 + np.exp(-slope * (x - inflection)))
    return result


@dataclass(frozen=True)
class Sigmoid(MembershipFunction):
    """Sigmoid ``1 / (1 + exp(-slope (x - inflection)))``.

    MATLAB ``sigmf [a c]`` = ``Sigmoid(c, a)``.

    Parameters
    ----------
    inflection : float
        Where the degree is 0.5.
    slope : float
        Steepness at the inflection, non-zero: rising if positive, falling if negative.
    height : float, default 1.0
        Height of the whole function, in (0, 1]; keyword-only.

    Raises
    ------
    ParameterError
        If a parameter is not finite, ``slope == 0``, or ``height`` is outside (0, 1].

    Examples
    --------
    >>> from fuzzyslide.membership import Sigmoid
    >>> s = Sigmoid(1.0, 2.0)
    >>> float(s(1.0))
    0.5
    >>> round(float(s(2.0)), 6)
    0.880797
    """

    inflection: float
    slope: float

    key: ClassVar[str] = "sigmoid"
    parameter_names: ClassVar[tuple[str, ...]] = ("inflection", "slope")

    def _validate(self) -> None:
        if self.slope == 0:
            raise ParameterError("Sigmoid: expected slope != 0, but got slope=0")

    @staticmethod
    def kernel(x: FloatArray, *parameters: FloatArray) -> FloatArray:
        inflection, slope = parameters
        return _sigmoid(x, inflection, slope)

    def core_center(self) -> float:
        return self.inflection

    def characteristic_points(self) -> tuple[float, ...]:
        spread = 4.0 / abs(self.slope)
        return (self.inflection - spread, self.inflection, self.inflection + spread)


@dataclass(frozen=True)
class DifferenceOfSigmoids(MembershipFunction):
    """Difference of two sigmoids, ``|sigmoid(left, rising) - sigmoid(right, falling)|``.

    MATLAB ``dsigmf [a1 c1 a2 c2]`` = ``DifferenceOfSigmoids(c1, a1, c2, a2)``;
    fuzzylite ``SigmoidDifference(left, rising, falling, right)``.

    Parameters
    ----------
    left : float
        Inflection of the first sigmoid.
    rising : float
        Slope of the first sigmoid.
    right : float
        Inflection of the second sigmoid.
    falling : float
        Slope of the second sigmoid (positive for a bump: it is subtracted).
    height : float, default 1.0
        Height of the whole function, in (0, 1]; keyword-only.

    Raises
    ------
    ParameterError
        If a parameter is not finite or ``height`` is outside (0, 1].

    Examples
    --------
    >>> import numpy as np
    >>> from fuzzyslide.membership import DifferenceOfSigmoids
    >>> bump = DifferenceOfSigmoids(-2.0, 5.0, 2.0, 5.0)
    >>> print(np.round(bump([-2.0, 0.0, 2.0]), 3))
    [0.5 1.  0.5]
    """

    left: float
    rising: float
    right: float
    falling: float

    key: ClassVar[str] = "difference_of_sigmoids"
    parameter_names: ClassVar[tuple[str, ...]] = ("left", "rising", "right", "falling")

    @staticmethod
    def kernel(x: FloatArray, *parameters: FloatArray) -> FloatArray:
        left, rising, right, falling = parameters
        result: FloatArray = np.abs(_sigmoid(x, left, rising) - _sigmoid(x, right, falling))
        return result

    def core_center(self) -> float:
        return 0.5 * (self.left + self.right)

    def characteristic_points(self) -> tuple[float, ...]:
        return (self.left, self.core_center(), self.right)


@dataclass(frozen=True)
class ProductOfSigmoids(MembershipFunction):
    """Product of two sigmoids, ``sigmoid(left, rising) * sigmoid(right, falling)``.

    MATLAB ``psigmf [a1 c1 a2 c2]`` = ``ProductOfSigmoids(c1, a1, c2, a2)``.

    Parameters
    ----------
    left : float
        Inflection of the first sigmoid.
    rising : float
        Slope of the first sigmoid.
    right : float
        Inflection of the second sigmoid.
    falling : float
        Slope of the second sigmoid (negative for a bump).
    height : float, default 1.0
        Height of the whole function, in (0, 1]; keyword-only.

    Raises
    ------
    ParameterError
        If a parameter is not finite or ``height`` is outside (0, 1].

    Examples
    --------
    >>> import numpy as np
    >>> from fuzzyslide.membership import ProductOfSigmoids
    >>> bump = ProductOfSigmoids(-2.0, 5.0, 2.0, -5.0)
    >>> print(np.round(bump([-2.0, 0.0, 2.0]), 3))
    [0.5 1.  0.5]
    """

    left: float
    rising: float
    right: float
    falling: float

    key: ClassVar[str] = "product_of_sigmoids"
    parameter_names: ClassVar[tuple[str, ...]] = ("left", "rising", "right", "falling")

    @staticmethod
    def kernel(x: FloatArray, *parameters: FloatArray) -> FloatArray:
        left, rising, right, falling = parameters
        result: FloatArray = _sigmoid(x, left, rising) * _sigmoid(x, right, falling)
        return result

    def core_center(self) -> float:
        return 0.5 * (self.left + self.right)

    def characteristic_points(self) -> tuple[float, ...]:
        return (self.left, self.core_center(), self.right)


def _s_curve(x: FloatArray, start: FloatArray, end: FloatArray) -> FloatArray:
    """MATLAB's ``smf``: 0 before ``start``, 1 after ``end``, two quadratic halves."""
    width = np.where(end > start, end - start, 1.0)
    with np.errstate(over="ignore"):  # beyond a tiny width: t = ±inf, clipped to its limit
        t = np.clip((x - start) / width, 0.0, 1.0)
    smooth = np.where(t <= 0.5, 2.0 * t**2, 1.0 - 2.0 * (1.0 - t) ** 2)
    return np.where(end > start, smooth, (x >= start).astype(np.float64))


@dataclass(frozen=True)
class SShape(MembershipFunction):
    """Spline S-curve from 0 at ``start`` to 1 at ``end``.

    Two quadratic halves meeting at 0.5 midway.  MATLAB ``smf [a b]``;
    ``start == end`` is a step.

    Parameters
    ----------
    start : float
        Where the curve leaves 0.
    end : float
        Where it reaches 1; ``start <= end``.
    height : float, default 1.0
        Height of the whole function, in (0, 1]; keyword-only.

    Raises
    ------
    ParameterError
        If a parameter is not finite, ``start > end``, or ``height`` is outside (0, 1].

    Examples
    --------
    >>> from fuzzyslide.membership import SShape
    >>> SShape(0.0, 2.0)([0.0, 0.5, 1.0, 2.0]).tolist()
    [0.0, 0.125, 0.5, 1.0]
    """

    start: float
    end: float

    key: ClassVar[str] = "s_shape"
    parameter_names: ClassVar[tuple[str, ...]] = ("start", "end")

    def _validate(self) -> None:
        _ordered("SShape", self.parameter_names, self.parameters)

    @staticmethod
    def kernel(x: FloatArray, *parameters: FloatArray) -> FloatArray:
        start, end = parameters
        return _s_curve(x, start, end)

    def core_center(self) -> float:
        return self.end

    def characteristic_points(self) -> tuple[float, ...]:
        return (self.start, 0.5 * (self.start + self.end), self.end)


@dataclass(frozen=True)
class ZShape(MembershipFunction):
    """Spline Z-curve from 1 at ``start`` to 0 at ``end``.

    The mirror image of :class:`SShape`: ``1 - SShape(start, end)``.  MATLAB
    ``zmf [a b]``.

    Parameters
    ----------
    start : float
        Where the curve leaves 1.
    end : float
        Where it reaches 0; ``start <= end``.
    height : float, default 1.0
        Height of the whole function, in (0, 1]; keyword-only.

    Raises
    ------
    ParameterError
        If a parameter is not finite, ``start > end``, or ``height`` is outside (0, 1].

    Examples
    --------
    >>> from fuzzyslide.membership import ZShape
    >>> ZShape(0.0, 2.0)([0.0, 0.5, 1.0, 2.0]).tolist()
    [1.0, 0.875, 0.5, 0.0]
    """

    start: float
    end: float

    key: ClassVar[str] = "z_shape"
    parameter_names: ClassVar[tuple[str, ...]] = ("start", "end")

    def _validate(self) -> None:
        _ordered("ZShape", self.parameter_names, self.parameters)

    @staticmethod
    def kernel(x: FloatArray, *parameters: FloatArray) -> FloatArray:
        start, end = parameters
        return 1.0 - _s_curve(x, start, end)

    def core_center(self) -> float:
        return self.start

    def characteristic_points(self) -> tuple[float, ...]:
        return (self.start, 0.5 * (self.start + self.end), self.end)


@dataclass(frozen=True)
class PiShape(MembershipFunction):
    """Pi-shaped curve: an S-curve up, a top of 1, a Z-curve down.

    The S-curve rises from ``left`` to ``left_top``, the Z-curve falls from
    ``right_top`` to ``right``.  MATLAB ``pimf [a b c d]``.

    Parameters
    ----------
    left : float
        Where the rise starts.
    left_top : float
        Start of the top (degree 1).
    right_top : float
        End of the top.
    right : float
        Where the fall ends; ``left <= left_top <= right_top <= right``.
    height : float, default 1.0
        Height of the whole function, in (0, 1]; keyword-only.

    Raises
    ------
    ParameterError
        If a parameter is not finite, the parameters are out of order, or ``height``
        is outside (0, 1].

    Examples
    --------
    >>> from fuzzyslide.membership import PiShape
    >>> PiShape(0.0, 1.0, 2.0, 4.0)([0.5, 1.5, 3.0]).tolist()
    [0.5, 1.0, 0.5]
    """

    left: float
    left_top: float
    right_top: float
    right: float

    key: ClassVar[str] = "pi_shape"
    parameter_names: ClassVar[tuple[str, ...]] = ("left", "left_top", "right_top", "right")

    def _validate(self) -> None:
        _ordered("PiShape", self.parameter_names, self.parameters)

    @staticmethod
    def kernel(x: FloatArray, *parameters: FloatArray) -> FloatArray:
        left, left_top, right_top, right = parameters
        return np.minimum(_s_curve(x, left, left_top), 1.0 - _s_curve(x, right_top, right))

    def core_center(self) -> float:
        return 0.5 * (self.left_top + self.right_top)

    def characteristic_points(self) -> tuple[float, ...]:
        return self.parameters


@dataclass(frozen=True)
class Concave(MembershipFunction):
    """Concave shoulder reaching 0.5 at ``inflection`` and 1 at ``end``.

    ``(end - inflection) / (2 end - inflection - x)`` before ``end`` when rising
    (``inflection < end``), mirrored when falling; 1 beyond ``end``.  fuzzylite's
    ``Concave``.

    Parameters
    ----------
    inflection : float
        Where the degree is 0.5.
    end : float
        Where the degree reaches 1; ``inflection != end``.
    height : float, default 1.0
        Height of the whole function, in (0, 1]; keyword-only.

    Raises
    ------
    ParameterError
        If a parameter is not finite, ``inflection == end``, or ``height`` is outside
        (0, 1].

    Examples
    --------
    >>> from fuzzyslide.membership import Concave
    >>> Concave(1.0, 2.0)([1.0, 2.0, 3.0]).tolist()
    [0.5, 1.0, 1.0]
    >>> Concave(2.0, 1.0)([0.0, 1.0, 2.0]).tolist()
    [1.0, 1.0, 0.5]
    """

    inflection: float
    end: float

    key: ClassVar[str] = "concave"
    parameter_names: ClassVar[tuple[str, ...]] = ("inflection", "end")

    def _validate(self) -> None:
        if self.inflection == self.end:
            raise ParameterError(f"Concave: expected inflection != end, but got both {self.end}")

    @staticmethod
    def kernel(x: FloatArray, *parameters: FloatArray) -> FloatArray:
        inflection, end = parameters
        rising = inflection < end
        with np.errstate(divide="ignore", invalid="ignore"):
            up = (end - inflection) / (2.0 * end - inflection - x)
            down = (inflection - end) / (inflection - 2.0 * end + x)
        result: FloatArray = np.where(rising, np.where(x < end, up, 1.0), np.where(x > end, down, 1.0))
        return np.clip(result, 0.0, 1.0)

    def core_center(self) -> float:
        return self.end

    def characteristic_points(self) -> tuple[float, ...]:
        return (self.inflection, self.end)
