"""Gauss-Legendre rules and the vectorized adaptive quadrature (output terms that are not piecewise linear).

:func:`plan_smooth` finds, once per output, the kinks of the aggregated set that do not
depend on the inputs; :func:`smooth_breaks` adds, per row, where a term reaches an
activation level; :func:`integrate_adaptive` bisects panels between them until the area and
moment converge, and returns :class:`AdaptivePieces`.  :func:`gauss_integral` integrates the
aggregated set over part of a piece (bisector, mean of maximum).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from .._typing import AnyArray, BoolArray, FloatArray, IntArray

__all__ = ["QUADRATURE_MAX_LEVELS", "QUADRATURE_RELATIVE_TOLERANCE", "QUADRATURE_ROUNDING", "AdaptivePieces"]


QUADRATURE_RELATIVE_TOLERANCE = 1e-12
"""Adaptive quadrature: accepted error of each area/moment integral, relative to the
total area, per unit of the (normalised) universe.  Gives centroids to ~1e-11 of the range."""

QUADRATURE_MAX_LEVELS = 48
"""Adaptive quadrature: bisections of one panel at most (2**-48 of the range is below rounding)."""

QUADRATURE_ROUNDING = 64 * 2.0**-52
"""Adaptive quadrature: a panel is also accepted when its two estimates agree to this times its
width (the rounding of degrees, which are at most 1), plus this relative to its own integrals (the
rounding of its sums) and 16 units in the last place of its ends relative to its width (the rounding
of its nodes): below that, bisecting changes nothing but the noise, and a term far narrower than the
universe would be bisected to the last level, its panels doubling at each."""

_GAUSS_ORDER_ADAPTIVE = 8
"""Adaptive quadrature: Gauss-Legendre points per panel (exact for degree-15 polynomials)."""


AggregatedFunction = Callable[[FloatArray, FloatArray], FloatArray]
"""``f(x, levels)``: x of shape (n, m), levels of shape (n, C) -> aggregated degrees (n, m)."""


def _leggauss(order: int) -> tuple[FloatArray, FloatArray]:
    """Gauss-Legendre nodes and weights on [-1, 1] (numpy's, typed)."""
    nodes, weights = np.polynomial.legendre.leggauss(order)  # type: ignore[no-untyped-call,unused-ignore]
    return np.asarray(nodes, dtype=np.float64), np.asarray(weights, dtype=np.float64)


@dataclass(frozen=True)
class AdaptivePieces:
    """Converged panels of the adaptive quadrature, all rows together.

    Made by :func:`integrate_adaptive`, sorted by row and then by left end; the
    fields below are its attributes.

    Parameters
    ----------
    row : ndarray of int, shape (P,)
        Row of each panel.
    left : ndarray, shape (P,)
        Left end of each panel.
    right : ndarray, shape (P,)
        Right end of each panel.
    area : ndarray, shape (P,)
        ``∫ f`` over each panel.
    moment : ndarray, shape (P,)
        ``∫ x f`` over each panel.
    n_rows : int
        Number of rows ``n`` (a row may have no panel).
    function : callable
        The aggregated set ``f(x, levels)``, for defuzzifiers that must integrate
        over part of a panel.
    levels : ndarray, shape (n, C)
        The activation level of each contribution, passed to ``function``.

    Examples
    --------
    A triangle peaked at 1 as two panels; its centroid and bisector are the peak:

    >>> import numpy as np
    >>> from fuzzyslide.defuzzify import Bisector, Centroid
    >>> from fuzzyslide.integration import AdaptivePieces
    >>> def f(x, levels):
    ...     return np.maximum(0.0, 1.0 - np.abs(x - 1.0))
    >>> pieces = AdaptivePieces(
    ...     row=np.array([0, 0]), left=np.array([0.0, 1.0]), right=np.array([1.0, 2.0]),
    ...     area=np.array([0.5, 0.5]), moment=np.array([1 / 3, 2 / 3]),
    ...     n_rows=1, function=f, levels=np.ones((1, 1)),
    ... )
    >>> Centroid().adaptive(pieces).tolist()
    [1.0]
    >>> np.round(Bisector().adaptive(pieces), 12).tolist()
    [1.0]
    """

    row: IntArray
    left: FloatArray
    right: FloatArray
    area: FloatArray
    moment: FloatArray
    n_rows: int
    function: AggregatedFunction
    levels: FloatArray


SMOOTH_SCAN_POINTS = 8193
"""Smooth terms: samples of the universe scanned for extrema and crossings when a system is built."""

LEVEL_BISECTIONS = 64
"""Smooth terms: bisection steps locating where a term reaches an activation level (below rounding)."""


@dataclass
class SmoothPlan:
    """Kinks of an aggregated set of smooth terms, for the adaptive quadrature.

    The aggregated set ``AGG_c IMP(h_c, mu_c(x))`` is smooth except where a term is
    not (its characteristic points), at crossings of two terms (fixed) and where a
    term reaches an activation level (per row).  Splitting at all of them first
    leaves only smooth panels to the adaptive rule, which then converges reliably.
    """

    low: float
    high: float
    fixed: FloatArray
    """(F,) universe ends, characteristic points, extrema of every term, term crossings."""
    piece_left: FloatArray
    piece_right: FloatArray
    piece_term: IntArray
    """(P,) monotone pieces of the contribution terms (term = contribution position)."""
    pair_piece: IntArray
    pair_contribution: IntArray
    """(Q,) a piece of a term meeting the level of a contribution."""


def _refine_extremum(f: Callable[[FloatArray], FloatArray], a: float, b: float, sign: float) -> float:
    """Golden-section search for a maximum (sign=1) or minimum (sign=-1) of f on [a, b]."""
    ratio = (math.sqrt(5.0) - 1.0) / 2.0
    for _ in range(80):
        c = b - ratio * (b - a)
        d = a + ratio * (b - a)
        if sign * float(f(np.array([c]))[0]) >= sign * float(f(np.array([d]))[0]):
            b = d
        else:
            a = c
    return 0.5 * (a + b)


def _crossings(g: Callable[[FloatArray], FloatArray], grid: FloatArray) -> list[float]:
    """Roots of g on the grid's sign changes, refined by bisection."""
    values = g(grid)
    roots = []
    for k in np.flatnonzero(np.sign(values[:-1]) * np.sign(values[1:]) < 0):
        a, b = float(grid[k]), float(grid[k + 1])
        ga = float(values[k])
        for _ in range(LEVEL_BISECTIONS):
            mid = 0.5 * (a + b)
            gm = float(g(np.array([mid]))[0])
            if (gm < 0) == (ga < 0):
                a, ga = mid, gm
            else:
                b = mid
        roots.append(0.5 * (a + b))
    return roots


def plan_smooth(
    contribution_terms: list[int],
    functions: Sequence[Callable[[FloatArray], FloatArray]],
    characteristic: list[tuple[float, ...]],
    low: float,
    high: float,
    *,
    aggregation: str,
) -> SmoothPlan:
    """Find, once, the kinks of an aggregated set of smooth terms that do not depend on the inputs.

    Parameters
    ----------
    contribution_terms
        Term position of each contribution.
    functions
        Membership function of each term position (vectorized).
    characteristic
        Characteristic points of each term position.
    """
    grid = np.linspace(low, high, SMOOTH_SCAN_POINTS)
    fixed: list[float] = [low, high]
    pieces: list[tuple[float, float, int]] = []
    for t, f in enumerate(functions):
        points = {low, high, *(p for p in characteristic[t] if low < p < high)}
        values = f(grid)
        slope = np.sign(np.diff(values))
        # Extrema: where the sampled slope changes sign (ignoring flat stretches).
        nonzero = np.flatnonzero(slope)
        for i, j in itertools.pairwise(nonzero):
            if slope[i] != slope[j]:
                points.add(_refine_extremum(f, float(grid[i]), float(grid[j + 1]), float(slope[i])))
        ordered = sorted(points)
        fixed.extend(ordered)
        pieces.extend((a, b, t) for a, b in itertools.pairwise(ordered) if b > a)
    if aggregation == "maximum":
        for t, f in enumerate(functions):
            for u in range(t + 1, len(functions)):

                def gap(
                    x: FloatArray,
                    f: Callable[[FloatArray], FloatArray] = f,
                    g: Callable[[FloatArray], FloatArray] = functions[u],
                ) -> FloatArray:
                    return f(x) - g(x)

                fixed.extend(_crossings(gap, grid))
    pairs = [
        (p, c)
        for p, (_, _, t) in enumerate(pieces)
        for c, ct in enumerate(contribution_terms)
        if aggregation == "maximum" or ct == t
    ]
    return SmoothPlan(
        low=low,
        high=high,
        fixed=np.unique(np.clip(np.asarray(fixed, dtype=np.float64), low, high)),
        piece_left=np.array([a for a, _, _ in pieces]),
        piece_right=np.array([b for _, b, _ in pieces]),
        piece_term=np.array([t for _, _, t in pieces], dtype=np.intp),
        pair_piece=np.array([p for p, _ in pairs], dtype=np.intp),
        pair_contribution=np.array([c for _, c in pairs], dtype=np.intp),
    )


def smooth_breaks(
    plan: SmoothPlan, levels: FloatArray, functions: Sequence[Callable[[FloatArray], FloatArray]]
) -> FloatArray:
    """Per-row kinks: the fixed ones and where each term reaches each activation level.

    Returns
    -------
    ndarray, shape (n, F + Q)
        Sorted; a pair without a crossing contributes its piece's left end (a duplicate).
    """
    n = levels.shape[0]
    out = np.empty((n, plan.fixed.size + plan.pair_piece.size))
    out[:, : plan.fixed.size] = plan.fixed
    terms = plan.piece_term[plan.pair_piece]
    for t, f in enumerate(functions):
        select = np.flatnonzero(terms == t)
        if not select.size:
            continue
        pieces = plan.pair_piece[select]
        a = np.broadcast_to(plan.piece_left[pieces], (n, select.size)).copy()
        b = np.broadcast_to(plan.piece_right[pieces], (n, select.size)).copy()
        h = levels[:, plan.pair_contribution[select]]
        fa, fb = f(a), f(b)
        inside = (np.minimum(fa, fb) < h) & (h < np.maximum(fa, fb))
        rising = fb > fa
        for _ in range(LEVEL_BISECTIONS):
            mid = 0.5 * (a + b)
            below = f(mid) < h
            go_right = below == rising
            a = np.where(go_right, mid, a)
            b = np.where(go_right, b, mid)
        out[:, plan.fixed.size + select] = np.where(inside, 0.5 * (a + b), plan.piece_left[pieces])
    out.sort(axis=1)
    return out


_Panel = Callable[[IntArray, FloatArray, FloatArray], tuple[FloatArray, FloatArray]]
"""``panel(rows, a, b)``: the Gauss estimates of ``∫ f`` and of the normalised ``∫ x f`` on each ``[a, b]``."""


def _converged(
    error: FloatArray,
    halves: tuple[FloatArray, FloatArray, FloatArray, FloatArray],
    left: FloatArray,
    right: FloatArray,
    scale: FloatArray,
    low: float,
    high: float,
) -> BoolArray:
    """Whether each panel's two estimates agree to the tolerance, or to rounding."""
    area_l, area_r, moment_l, moment_r = halves
    allowed = QUADRATURE_RELATIVE_TOLERANCE * scale * (right - left) / (high - low)
    # ... or to rounding: of the degrees themselves (in [0, 1], to a few units in the last place:
    # a difference of sigmoids near 1 is noise of 1e-16), of the panel's sums, and of its nodes to
    # the float grid (``ulps``, relative to its width).  A term much narrower than the universe has
    # a small total area, and its panels could never meet the first bound.
    ulps = np.spacing(np.maximum(np.abs(left), np.abs(right))) / (right - left)
    size = np.abs(area_l) + np.abs(area_r) + np.abs(moment_l) + np.abs(moment_r)
    rounding = QUADRATURE_ROUNDING * (right - left) + (QUADRATURE_ROUNDING + 16.0 * ulps) * size
    accepted: BoolArray = (error <= allowed) | (error <= rounding)
    return accepted


class _Accepted(NamedTuple):
    """The panels accepted at one level of bisection."""

    rows: IntArray
    left: FloatArray
    right: FloatArray
    area: FloatArray
    moment: FloatArray
    """Normalised: of ``(x - mid) / half``."""


def _bisect_panels(
    panel: _Panel,
    rows: IntArray,
    left: FloatArray,
    right: FloatArray,
    whole: tuple[FloatArray, FloatArray],
    scale: AnyArray,  # float (np.bincount with weights), though numpy types it as int
    universe: tuple[float, float],
) -> list[_Accepted]:
    """Bisect the panels, whose whole-panel estimates are ``whole``, until they converge."""
    low, high = universe
    whole_area, whole_moment = whole
    done: list[_Accepted] = []
    for level in range(QUADRATURE_MAX_LEVELS + 1):
        middle = 0.5 * (left + right)
        area_l, moment_l = panel(rows, left, middle)
        area_r, moment_r = panel(rows, middle, right)
        area2, moment2 = area_l + area_r, moment_l + moment_r
        error = np.maximum(np.abs(area2 - whole_area), np.abs(moment2 - whole_moment))
        accept = _converged(error, (area_l, area_r, moment_l, moment_r), left, right, scale[rows], low, high)
        if level == QUADRATURE_MAX_LEVELS:
            accept[:] = True
        done.append(_Accepted(rows[accept], left[accept], right[accept], area2[accept], moment2[accept]))
        go = ~accept
        if not go.any():
            break
        rows = np.concatenate([rows[go], rows[go]])
        left, right = np.concatenate([left[go], middle[go]]), np.concatenate([middle[go], right[go]])
        whole_area = np.concatenate([area_l[go], area_r[go]])
        whole_moment = np.concatenate([moment_l[go], moment_r[go]])
    return done


def integrate_adaptive(
    levels: FloatArray,
    function: AggregatedFunction,
    breaks: FloatArray,
    low: float,
    high: float,
) -> AdaptivePieces:
    """Integrate ``f`` and ``x f`` per row by vectorized adaptive Gauss-Legendre quadrature.

    Each panel is integrated once whole and once as two halves; a panel is accepted
    when the two agree within :data:`QUADRATURE_RELATIVE_TOLERANCE` (relative to the
    row's area, per unit of normalised width), otherwise both halves go on.  All
    panels of all rows are processed together in flat arrays.

    Parameters
    ----------
    levels : ndarray, shape (n, C)
    function
        ``f(x, levels)``.
    breaks : ndarray, shape (n, B)
        Sorted initial panel boundaries of each row (its kinks, see :func:`smooth_breaks`).
    low, high
        The universe.
    """
    n = levels.shape[0]
    g_nodes, g_weights = _leggauss(_GAUSS_ORDER_ADAPTIVE)
    g_nodes = (g_nodes + 1.0) / 2.0
    g_weights = g_weights / 2.0
    mid, half = 0.5 * (low + high), 0.5 * (high - low)
    # Each row's kinks plus a uniform grid, as panels; zero-width panels dropped.
    uniform = np.broadcast_to(np.linspace(low, high, 17), (n, 17))
    edges = np.sort(np.concatenate([breaks, uniform], axis=1), axis=1)
    keep = edges[:, 1:] > edges[:, :-1]
    rows = np.nonzero(keep)[0]
    left = edges[:, :-1][keep]
    right = edges[:, 1:][keep]

    def panel(r: IntArray, a: FloatArray, b: FloatArray) -> tuple[FloatArray, FloatArray]:
        x = a[:, None] + (b - a)[:, None] * g_nodes
        y = function(x, levels[r])
        w = y * g_weights
        return w.sum(axis=1) * (b - a), (w * ((x - mid) / half)).sum(axis=1) * (b - a)

    whole_area, whole_moment = panel(rows, left, right)
    scale = np.bincount(rows, weights=whole_area, minlength=n)
    done = _bisect_panels(panel, rows, left, right, (whole_area, whole_moment), scale, (low, high))
    row = np.concatenate([d.rows for d in done])
    a = np.concatenate([d.left for d in done])
    order = np.lexsort((a, row))
    area = np.concatenate([d.area for d in done])[order]
    moment_normalised = np.concatenate([d.moment for d in done])[order]
    return AdaptivePieces(
        row=row[order],
        left=a[order],
        right=np.concatenate([d.right for d in done])[order],
        area=area,
        moment=mid * area + half * moment_normalised,
        n_rows=n,
        function=function,
        levels=levels,
    )


def gauss_integral(
    function: AggregatedFunction, levels: FloatArray, a: FloatArray, b: FloatArray, order: int
) -> FloatArray:
    """Integral of ``f`` over ``[a, b]`` per row with an ``order``-point Gauss rule.

    Parameters
    ----------
    levels : ndarray, shape (n, C)
    a, b : ndarray, shape (n,)
    """
    g_nodes, g_weights = _leggauss(order)
    x = a[:, None] + (b - a)[:, None] * (g_nodes + 1.0) / 2.0
    y = function(x, levels)
    result: FloatArray = (y * g_weights / 2.0).sum(axis=1) * (b - a)
    return result
