"""Linear pieces of piecewise-linear output terms, and the interval sweeps the exact planners use.

:func:`term_segments` cuts a term's vertices into :class:`Segment` objects within the
universe; the private helpers find overlapping pieces (a sweep, not all pairs), the
largest number of supports over one point, and where two lines cross.
"""

from __future__ import annotations

import heapq
from collections.abc import Sequence
from dataclasses import dataclass

from .._typing import FloatArray

__all__ = ["Segment", "term_segments"]


@dataclass(frozen=True)
class Segment:
    """A linear piece of an output term from ``(x0, y0)`` to ``(x1, y1)``, ``x0 < x1``.

    Parameters
    ----------
    term : int
        Index of the output term the piece belongs to.
    x0 : float
        Left end.
    y0 : float
        Degree at ``x0``.
    x1 : float
        Right end.
    y1 : float
        Degree at ``x1``.

    Examples
    --------
    >>> from fuzzyslide.integration.segments import Segment
    >>> Segment(0, 0.0, 0.0, 2.0, 1.0).at(0.5)
    0.25
    """

    term: int
    x0: float
    y0: float
    x1: float
    y1: float

    def at(self, x: float) -> float:
        """The line's value at ``x`` (interpolation between the ends: stable for steep pieces).

        Parameters
        ----------
        x : float
            Where to evaluate the line (outside ``[x0, x1]`` it is extrapolated).

        Returns
        -------
        float
            ``y0 + (x - x0) / (x1 - x0) * (y1 - y0)``.
        """
        return self.y0 + (x - self.x0) / (self.x1 - self.x0) * (self.y1 - self.y0)


def term_segments(xs: FloatArray, ys: FloatArray, low: float, high: float, term: int) -> list[Segment]:
    """Linear pieces of a piecewise-linear function restricted to ``[low, high]``.

    Pieces where the function is 0 throughout are dropped.

    Parameters
    ----------
    xs : ndarray, shape (V,)
        Abscissae of the vertices, non-decreasing (a repeated ``x`` is a jump).
    ys : ndarray, shape (V,)
        Degrees at the vertices; the end values continue outside.
    low : float
        Lower end of the universe.
    high : float
        Upper end of the universe.
    term : int
        Index of the term, stored in every piece.

    Returns
    -------
    list of Segment
        The pieces, left to right.

    Examples
    --------
    A triangle on [0, 2] seen on the universe [0, 1.5]:

    >>> from fuzzyslide.integration.segments import term_segments
    >>> from fuzzyslide.membership import Triangle
    >>> for s in term_segments(*Triangle(0, 1, 2).vertices(), 0.0, 1.5, 0):
    ...     print(s.x0, s.y0, s.x1, s.y1)
    0.0 0.0 1.0 1.0
    1.0 1.0 1.5 0.5
    """
    px = [min(low, float(xs[0])), *xs.tolist(), max(high, float(xs[-1]))]
    py = [float(ys[0]), *ys.tolist(), float(ys[-1])]
    pieces: list[Segment] = []
    for x0, y0, x1, y1 in zip(px[:-1], py[:-1], px[1:], py[1:], strict=True):
        if not x1 > x0:
            continue
        whole = Segment(term, x0, y0, x1, y1)
        a, b = max(x0, low), min(x1, high)
        if not b > a:
            continue
        ya, yb = whole.at(a), whole.at(b)
        if ya == 0.0 and yb == 0.0:
            continue
        pieces.append(Segment(term, a, ya, b, yb))
    return pieces


def _support(segments: list[Segment]) -> tuple[float, float]:
    return min(s.x0 for s in segments), max(s.x1 for s in segments)


def _overlapping_pairs(
    first: Sequence[tuple[float, float]], second: Sequence[tuple[float, float]] | None = None
) -> list[tuple[int, int]]:
    """Index pairs of intervals ``(lo, hi)`` that overlap, ``max(lo) < min(hi)``, sorted.

    With ``second`` None, the pairs ``(i, j)``, ``i < j``, of intervals of ``first``;
    otherwise the pairs ``(i, j)`` of an interval ``i`` of ``first`` and ``j`` of ``second``.
    A sweep over the lower ends with a heap of the open intervals: ``O(n log n)`` and the
    number of pairs (a partition's terms overlap their neighbours only), not all pairs.
    """
    sets = (first,) if second is None else (first, second)
    events = sorted((lo, side, k) for side, intervals in enumerate(sets) for k, (lo, _) in enumerate(intervals))
    open_: tuple[list[tuple[float, int]], ...] = tuple([] for _ in sets)
    pairs: list[tuple[int, int]] = []
    for lo, side, k in events:
        hi = sets[side][k][1]
        for heap in open_:
            while heap and heap[0][0] <= lo:
                heapq.heappop(heap)
        if not hi > lo:
            continue  # empty: overlaps nothing
        if second is None:
            pairs.extend((m, k) if m < k else (k, m) for _, m in open_[0])
        elif side == 0:
            pairs.extend((k, m) for _, m in open_[1])
        else:
            pairs.extend((m, k) for _, m in open_[0])
        heapq.heappush(open_[side], (hi, k))
    pairs.sort()
    return pairs


def _linear_root(lo: float, hi: float, d_lo: float, d_hi: float) -> float | None:
    """Root in (lo, hi) of the line through (lo, d_lo) and (hi, d_hi), if it crosses zero."""
    if (d_lo < 0.0 < d_hi) or (d_hi < 0.0 < d_lo):
        return lo + (hi - lo) * d_lo / (d_lo - d_hi)
    return None


def _max_overlap(intervals: list[tuple[float, float]]) -> int:
    events = sorted([(lo, 1) for lo, _ in intervals] + [(hi, -1) for _, hi in intervals], key=lambda e: (e[0], e[1]))
    best = current = 0
    for _, step in events:
        current += step
        best = max(best, current)
    return max(best, 1)
