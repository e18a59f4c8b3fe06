"""The maximum family: defuzzifiers from where the aggregated set reaches its largest degree.

The mean (:class:`MeanOfMaximum`), the smallest and largest value (fuzzylite's
``SmallestOfMaximum``, ``LargestOfMaximum``) and the smallest and largest magnitude
(MATLAB's ``som``, ``lom``) of the points of maximum membership.  Each is computed on
samples (the samples of largest positive degree) and exactly on piecewise-linear pieces
(from the piece ends at the maximum); none on adaptive panels or polynomial pieces.
"""

from __future__ import annotations

from typing import ClassVar, NamedTuple

import numpy as np

from .._typing import BoolArray, FloatArray
from ..integration import ExactPieces
from .base import Defuzzifier, _divide, _nan_reduce

__all__ = [
    "MAGNITUDE_TIE_TOLERANCE",
    "MAXIMUM_TIE_TOLERANCE",
    "LargestMagnitudeOfMaximum",
    "LargestOfMaximum",
    "MeanOfMaximum",
    "SmallestMagnitudeOfMaximum",
    "SmallestOfMaximum",
]

MAXIMUM_TIE_TOLERANCE = 1e-12
"""Exact maximum family: degrees within this of the maximum count as maximal (the piece
lines are rebuilt from Gauss nodes, which costs a few ulps)."""

MAGNITUDE_TIE_TOLERANCE = 1e-12
"""Exact magnitude family: magnitudes within this fraction of each other are a tie (``-a``
and ``a``, whose piece ends are rebuilt a few ulps apart), resolved to the negative one."""


class _Maxima(NamedTuple):
    """Where each row's piecewise-linear set reaches its maximum (shapes ``(n,)`` and ``(n, pieces)``)."""

    smallest: FloatArray  # the smallest x of maximum degree
    largest: FloatArray  # the largest
    at_left: BoolArray  # whether the degree at a piece's left end is the maximum
    at_right: BoolArray  # ... at its right end (both: the piece is a plateau)
    left: FloatArray  # the pieces' ends
    right: FloatArray


class _MaximumFamily(Defuzzifier):
    supports_adaptive = False
    supports_polynomial = False
    reduce: ClassVar[str] = "nanmean"

    def sampled(self, x: FloatArray, y: FloatArray, scheme: str) -> FloatArray:
        top = (y > 0) & (y == y.max(axis=1, keepdims=True))
        return _nan_reduce(self.reduce, np.where(top, x, np.nan))

    def exact(self, pieces: ExactPieces) -> FloatArray:
        left, right = pieces.left, pieces.right
        if pieces.f_left is None or pieces.f_right is None:
            raise TypeError(f"{self.key} needs piecewise-linear pieces")
        valid = right > left
        fa = np.where(valid, pieces.f_left, -np.inf)
        fb = np.where(valid, pieces.f_right, -np.inf)
        top = np.maximum(fa.max(axis=1), fb.max(axis=1))[:, None]
        at_left = fa >= top - MAXIMUM_TIE_TOLERANCE
        at_right = fb >= top - MAXIMUM_TIE_TOLERANCE
        smallest = np.minimum(
            np.where(at_left, left, np.inf).min(axis=1), np.where(at_right, right, np.inf).min(axis=1)
        )
        largest = np.maximum(
            np.where(at_left, left, -np.inf).max(axis=1), np.where(at_right, right, -np.inf).max(axis=1)
        )
        empty = top[:, 0] <= 0
        maxima = _Maxima(smallest, largest, at_left, at_right, left, right)
        return np.where(empty, np.nan, self._combine(maxima))

    def _combine(self, maxima: _Maxima) -> FloatArray:
        raise NotImplementedError


class MeanOfMaximum(_MaximumFamily):
    """Mean of the set where f is largest.

    Measure-weighted over plateaus; the middle of the smallest and largest maximiser
    when the maximum is reached only at isolated points.

    Examples
    --------
    >>> import numpy as np
    >>> from fuzzyslide.defuzzify import MeanOfMaximum
    >>> x = np.linspace(0.0, 2.0, 201)
    >>> y = np.minimum(1.0 - np.abs(x - 1.0), 0.5)[None, :]  # plateau on [0.5, 1.5]
    >>> round(float(MeanOfMaximum().sampled(x, y, "linspace")[0]), 12)
    1.0
    """

    key = "mean_of_maximum"
    reduce = "nanmean"

    def _combine(self, maxima: _Maxima) -> FloatArray:
        smallest, largest, at_left, at_right, left, right = maxima
        width = np.where(at_left & at_right, right - left, 0.0)
        measure = width.sum(axis=1)
        centre = (width * 0.5 * (left + right)).sum(axis=1)
        result: FloatArray = np.where(measure > 0, _divide(centre, measure), 0.5 * (smallest + largest))
        return result


class SmallestOfMaximum(_MaximumFamily):
    """Smallest x where f is largest.

    Examples
    --------
    >>> import numpy as np
    >>> from fuzzyslide.defuzzify import SmallestOfMaximum
    >>> x = np.linspace(0.0, 2.0, 201)
    >>> y = np.minimum(1.0 - np.abs(x - 1.0), 0.5)[None, :]  # plateau on [0.5, 1.5]
    >>> round(float(SmallestOfMaximum().sampled(x, y, "linspace")[0]), 12)
    0.5
    """

    key = "smallest_of_maximum"
    reduce = "nanmin"

    def _combine(self, maxima: _Maxima) -> FloatArray:
        return maxima.smallest


class LargestOfMaximum(_MaximumFamily):
    """Largest x where f is largest.

    Examples
    --------
    >>> import numpy as np
    >>> from fuzzyslide.defuzzify import LargestOfMaximum
    >>> x = np.linspace(0.0, 2.0, 201)
    >>> y = np.minimum(1.0 - np.abs(x - 1.0), 0.5)[None, :]  # plateau on [0.5, 1.5]
    >>> round(float(LargestOfMaximum().sampled(x, y, "linspace")[0]), 12)
    1.5
    """

    key = "largest_of_maximum"
    reduce = "nanmax"

    def _combine(self, maxima: _Maxima) -> FloatArray:
        return maxima.largest


def _first_of_magnitude(
    x: FloatArray, candidate: BoolArray, magnitude: FloatArray, tolerance: float = 0.0
) -> FloatArray:
    """Per row, the smallest ``x`` among the candidates whose ``|x|`` is ``magnitude`` (to a relative
    ``tolerance``): of ``-a`` and ``a``, ``-a``."""
    target = magnitude[:, None]
    with np.errstate(invalid="ignore"):  # inf - inf in rows without candidates
        chosen = candidate & (np.abs(np.abs(x) - target) <= tolerance * target)
    result: FloatArray = np.where(chosen, x, np.inf).min(axis=1)
    return result


class SmallestMagnitudeOfMaximum(_MaximumFamily):
    """The x of smallest magnitude ``|x|`` where f is largest (MATLAB's ``som``).

    0 when the set of maximum degree contains 0; of two points of equal magnitude
    (``-a`` and ``a``), the negative one, as MATLAB's ``defuzz`` does.  For the value-wise
    smallest (fuzzylite's ``SmallestOfMaximum``) see :class:`SmallestOfMaximum`.

    Examples
    --------
    A plateau over [-8, -2] (MATLAB's documentation example): the smallest magnitude
    is at -2, where the smallest value is -8.

    >>> import numpy as np
    >>> from fuzzyslide.defuzzify import SmallestMagnitudeOfMaximum, SmallestOfMaximum
    >>> x = np.linspace(-10.0, 10.0, 201)
    >>> y = np.where((x >= -8.0) & (x <= -2.0), 1.0, 0.25)[None, :]
    >>> float(SmallestMagnitudeOfMaximum().sampled(x, y, "linspace")[0])
    -2.0
    >>> float(SmallestOfMaximum().sampled(x, y, "linspace")[0])
    -8.0
    """

    key = "smallest_magnitude_of_maximum"

    def sampled(self, x: FloatArray, y: FloatArray, scheme: str) -> FloatArray:
        top = (y > 0) & (y == y.max(axis=1, keepdims=True))
        points = np.broadcast_to(x, y.shape)
        magnitude = np.where(top, np.abs(points), np.inf).min(axis=1)
        return np.where(top.any(axis=1), _first_of_magnitude(points, top, magnitude), np.nan)

    def _combine(self, maxima: _Maxima) -> FloatArray:
        _, _, at_left, at_right, left, right = maxima
        # The minimum of |x| over a plateau is at one of its ends, unless the plateau holds 0.
        holds_zero = (at_left & at_right & (left <= 0.0) & (right >= 0.0)).any(axis=1)
        magnitude = np.minimum(
            np.where(at_left, np.abs(left), np.inf).min(axis=1), np.where(at_right, np.abs(right), np.inf).min(axis=1)
        )
        tie = MAGNITUDE_TIE_TOLERANCE
        nearest = np.minimum(
            _first_of_magnitude(left, at_left, magnitude, tie), _first_of_magnitude(right, at_right, magnitude, tie)
        )
        result: FloatArray = np.where(holds_zero, 0.0, nearest)
        return result


class LargestMagnitudeOfMaximum(_MaximumFamily):
    """The x of largest magnitude ``|x|`` where f is largest (MATLAB's ``lom``).

    It is the smallest or the largest value of maximum degree, whichever is farther
    from 0; of two at the same distance (``-a`` and ``a``), the negative one, as MATLAB's
    ``defuzz`` does.  For the value-wise largest (fuzzylite's ``LargestOfMaximum``) see
    :class:`LargestOfMaximum`.

    Examples
    --------
    A plateau over [-8, -2] (MATLAB's documentation example): the largest magnitude
    is at -8, where the largest value is -2.

    >>> import numpy as np
    >>> from fuzzyslide.defuzzify import LargestMagnitudeOfMaximum, LargestOfMaximum
    >>> x = np.linspace(-10.0, 10.0, 201)
    >>> y = np.where((x >= -8.0) & (x <= -2.0), 1.0, 0.25)[None, :]
    >>> float(LargestMagnitudeOfMaximum().sampled(x, y, "linspace")[0])
    -8.0
    >>> float(LargestOfMaximum().sampled(x, y, "linspace")[0])
    -2.0
    """

    key = "largest_magnitude_of_maximum"

    def sampled(self, x: FloatArray, y: FloatArray, scheme: str) -> FloatArray:
        top = (y > 0) & (y == y.max(axis=1, keepdims=True))
        points = np.broadcast_to(x, y.shape)
        magnitude = np.where(top, np.abs(points), -np.inf).max(axis=1)
        return np.where(top.any(axis=1), _first_of_magnitude(points, top, magnitude), np.nan)

    def _combine(self, maxima: _Maxima) -> FloatArray:
        smallest, largest = maxima.smallest, maxima.largest
        farther = np.abs(smallest) >= np.abs(largest) * (1.0 - MAGNITUDE_TIE_TOLERANCE)
        result: FloatArray = np.where(farther, smallest, largest)
        return result
