"""Exact integration of an aggregated set of piecewise-linear terms, cut at its breakpoints.

:func:`plan_exact` lists, once per output, the breakpoints that do not depend on the inputs
and the segments whose clip points or crossings do; :func:`integrate_exact` places those per
row, sorts them and integrates each polynomial piece exactly, giving :class:`ExactPieces`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from .._typing import BoolArray, FloatArray, IntArray
from .quadrature import AggregatedFunction, _leggauss
from .segments import Segment, _linear_root, _max_overlap, _overlapping_pairs, _support

__all__ = ["ExactPieces"]


@dataclass
class ExactPlan:
    """Everything about the exact integration of one output that does not depend on the inputs.

    Built once per output by :func:`plan_exact`.  Breakpoints that depend on the
    activations are written in the endpoint form ``x0 + (h - y0) * ratio``, which stays
    accurate for pieces of any steepness.
    """

    low: float
    high: float
    fixed: FloatArray
    """(F,) breakpoints independent of the inputs (vertices, universe ends, line crossings)."""
    level_x0: FloatArray
    level_y0: FloatArray
    level_ratio: FloatArray
    level_low: FloatArray
    level_high: FloatArray
    level_clips: BoolArray
    """Whether the level is the segment's own contribution's (a clip point of that term, not
    another contribution's plateau that the segment may cross) on a segment wider than two ulps:
    there the set is at least the level."""
    level_x1: FloatArray
    level_y1: FloatArray
    """The segment's other end (clip points are measured from the end nearer in degree)."""
    inner_ends: FloatArray
    """One ulp inside ``low`` and ``high``: where the set's values at the ends are taken."""
    level_ylo: FloatArray
    level_yhi: FloatArray
    """The segment's degrees at its ends, smaller and larger: a level strictly between them clips it."""
    level_contribution: IntArray
    """(L,) a segment reaching the level of a contribution: x = x0 + (h - y0) (x1 - x0) / (y1 - y0),
    clamped to [x0 + ulp, x1 - ulp] (see :func:`integrate_exact`)."""
    cross_lo: FloatArray
    cross_hi: FloatArray
    cross_values: tuple[FloatArray, FloatArray, FloatArray, FloatArray]
    cross_contribution: tuple[IntArray, IntArray]
    """(P,) two scaled segments on a common [lo, hi] (product implication, max aggregation):
    values of segment a at lo and hi, of segment b at lo and hi."""
    gauss_nodes: FloatArray
    gauss_weights: FloatArray
    """Gauss-Legendre rule on [0, 1] exact for the pieces' polynomial degree."""
    degree: int
    """Polynomial degree of the aggregated set on each piece."""
    jumps: bool
    """Whether an output term has a vertical side inside the universe."""


class _LevelSegment(NamedTuple):
    """A sloped segment that the level of a contribution may clip (min implication)."""

    x0: float
    y0: float
    ratio: float
    """``(x1 - x0) / (y1 - y0)``: the clip point is ``x0 + (h - y0) * ratio``."""
    x1: float
    contribution: int
    own: bool
    """Whether the level is that of the segment's own contribution (a clip point of its term)."""
    y1: float


class _ScaledPair(NamedTuple):
    """Two segments of different contributions on a common ``[lo, hi]`` (product implication, max
    aggregation): their scaled values may cross there, at a point that depends on the levels."""

    lo: float
    hi: float
    a_lo: float
    a_hi: float
    b_lo: float
    b_hi: float
    a_contribution: int
    b_contribution: int


def _vertices_inside(
    contribution_terms: list[int], vertices_of_term: dict[int, tuple[FloatArray, FloatArray]], low: float, high: float
) -> tuple[list[float], bool]:
    """The universe's ends and every vertex inside it; whether a term jumps (vertical side) inside."""
    fixed: list[float] = [low, high]
    jumps = False
    for term in set(contribution_terms):
        xs, ys = vertices_of_term[term]
        fixed.extend(float(x) for x in xs if low <= x <= high)
        repeated = (xs[1:] == xs[:-1]) & (ys[1:] != ys[:-1]) & (xs[1:] > low) & (xs[1:] < high)
        jumps = jumps or bool(repeated.any())
    return fixed, jumps


def _level_segments(
    contribution_terms: list[int],
    all_segments: list[tuple[int, Segment]],
    supports: dict[int, tuple[float, float]],
    *,
    aggregation: str,
) -> list[_LevelSegment]:
    """Every sloped segment and the contributions whose level may clip it (min implication).

    Its own contribution's level always may; under max aggregation, so may the level of any
    contribution whose support overlaps it (that contribution's plateau crosses the segment).
    """
    level: list[_LevelSegment] = []
    reaching: dict[int, list[int]] = {}  # segment -> the contributions whose support overlaps it
    if aggregation == "maximum":
        listed = [c for c, t in enumerate(contribution_terms) if t in supports]
        spans = [supports[contribution_terms[c]] for c in listed]
        for i, j in _overlapping_pairs([(s.x0, s.x1) for _, s in all_segments], spans):
            reaching.setdefault(i, []).append(listed[j])
    for index, (own, seg) in enumerate(all_segments):
        if seg.y1 == seg.y0:
            continue
        others = reaching.get(index, []) if aggregation == "maximum" else [own]
        for c in others:
            t = contribution_terms[c]
            if t not in supports:
                continue
            s_lo, s_hi = supports[t]
            if max(seg.x0, s_lo) < min(seg.x1, s_hi):
                ratio = (seg.x1 - seg.x0) / (seg.y1 - seg.y0)
                level.append(_LevelSegment(seg.x0, seg.y0, ratio, seg.x1, c, c == own, seg.y1))
    return level


def _segment_crossings(
    all_segments: list[tuple[int, Segment]], *, implication: str
) -> tuple[list[float], list[_ScaledPair]]:
    """Crossings of two overlapping segments of different contributions (max aggregation).

    Min implication: the crossing of the lines themselves, a fixed breakpoint.  Product
    implication: the pair, whose scaled lines cross at a point that depends on the levels.
    """
    roots: list[float] = []
    cross: list[_ScaledPair] = []
    for i, j in _overlapping_pairs([(s.x0, s.x1) for _, s in all_segments]):
        (ca, sa), (cb, sb) = all_segments[i], all_segments[j]
        if ca != cb:
            lo, hi = max(sa.x0, sb.x0), min(sa.x1, sb.x1)
            if not lo < hi:
                continue
            a_lo, a_hi, b_lo, b_hi = sa.at(lo), sa.at(hi), sb.at(lo), sb.at(hi)
            if implication == "minimum":
                root = _linear_root(lo, hi, a_lo - b_lo, a_hi - b_hi)
                if root is not None:
                    roots.append(root)
            else:
                cross.append(_ScaledPair(lo, hi, a_lo, a_hi, b_lo, b_hi, ca, cb))
    return roots, cross


def _columns(
    low: float, high: float, fixed: list[float], level: list[_LevelSegment], cross: list[_ScaledPair]
) -> dict[str, FloatArray]:
    """The float columns of an :class:`ExactPlan` (its integer and boolean ones are set by the caller)."""

    def col(values: list[float]) -> FloatArray:
        return np.asarray(values, dtype=np.float64)

    return {
        "fixed": np.unique(np.clip(col(fixed), low, high)),
        "x0": col([v.x0 for v in level]),
        "y0": col([v.y0 for v in level]),
        "ratio": col([v.ratio for v in level]),
        "x1": col([v.x1 for v in level]),
        "y1": col([v.y1 for v in level]),
        "ylo": col([min(v.y0, v.y1) for v in level]),
        "yhi": col([max(v.y0, v.y1) for v in level]),
        "cross_lo": col([v.lo for v in cross]),
        "cross_hi": col([v.hi for v in cross]),
        "a_lo": col([v.a_lo for v in cross]),
        "a_hi": col([v.a_hi for v in cross]),
        "b_lo": col([v.b_lo for v in cross]),
        "b_hi": col([v.b_hi for v in cross]),
    }


def plan_exact(
    contribution_terms: list[int],
    segments_of_term: dict[int, list[Segment]],
    vertices_of_term: dict[int, tuple[FloatArray, FloatArray]],
    low: float,
    high: float,
    *,
    implication: str,
    aggregation: str,
) -> ExactPlan:
    """Plan the exact integration of ``AGG_c IMP(h_c, mu_{t_c}(x))`` over ``[low, high]``.

    Parameters
    ----------
    contribution_terms
        Output-term index of each contribution ``c`` (a rule, or a term whose rules
        were merged under max aggregation).
    segments_of_term, vertices_of_term
        Linear pieces and vertices of every output term used.
    low, high
        The universe.
    implication
        ``"minimum"`` or ``"product"``.
    aggregation
        ``"maximum"``, ``"sum"`` or ``"probabilistic_sum"``.
    """
    fixed, jumps = _vertices_inside(contribution_terms, vertices_of_term, low, high)
    all_segments = [(c, s) for c, t in enumerate(contribution_terms) for s in segments_of_term[t]]
    supports = {t: _support(segments_of_term[t]) for t in set(contribution_terms) if segments_of_term[t]}
    level: list[_LevelSegment] = []
    if implication == "minimum":
        level = _level_segments(contribution_terms, all_segments, supports, aggregation=aggregation)
    cross: list[_ScaledPair] = []
    if aggregation == "maximum":
        roots, cross = _segment_crossings(all_segments, implication=implication)
        fixed.extend(roots)

    if aggregation == "probabilistic_sum":
        degree = _max_overlap([supports[t] for t in contribution_terms if t in supports])
    else:
        degree = 1
    # x * f has degree degree + 1; an n-point Gauss rule is exact up to degree 2n - 1.
    order = max(2, math.ceil((degree + 2) / 2))
    g_nodes, g_weights = _leggauss(order)

    c = _columns(low, high, fixed, level, cross)
    level_low = np.nextafter(c["x0"], np.inf)
    level_high = np.nextafter(c["x1"], -np.inf)
    return ExactPlan(
        low=low,
        high=high,
        fixed=c["fixed"],
        level_x0=c["x0"],
        level_y0=c["y0"],
        level_ratio=c["ratio"],
        level_low=level_low,
        level_high=level_high,
        level_contribution=np.asarray([v.contribution for v in level], dtype=np.intp),
        # A floor needs the segment's own level and room for the clip point: a segment at most
        # two ulps wide rises by its whole height within one ulp.
        level_clips=np.asarray([v.own for v in level], dtype=bool) & (level_low < level_high),
        level_x1=c["x1"],
        level_y1=c["y1"],
        level_ylo=c["ylo"],
        level_yhi=c["yhi"],
        cross_lo=c["cross_lo"],
        cross_hi=c["cross_hi"],
        cross_values=(c["a_lo"], c["a_hi"], c["b_lo"], c["b_hi"]),
        cross_contribution=(
            np.asarray([v.a_contribution for v in cross], dtype=np.intp),
            np.asarray([v.b_contribution for v in cross], dtype=np.intp),
        ),
        gauss_nodes=(g_nodes + 1.0) / 2.0,
        gauss_weights=g_weights / 2.0,
        degree=degree,
        jumps=jumps,
        inner_ends=np.array([np.nextafter(low, np.inf), np.nextafter(high, -np.inf)]),
    )


@dataclass(slots=True)
class ExactPieces:
    """The aggregated set of each row, cut into pieces on which it is a polynomial.

    Made by :func:`integrate_exact`; the fields below are its attributes.

    Parameters
    ----------
    left : ndarray, shape (n, K)
        Left ends of the pieces, sorted; zero-width pieces are harmless.
    right : ndarray, shape (n, K)
        Right ends of the pieces.
    degree : int
        Polynomial degree of ``f`` on a piece.
    f_left : ndarray, shape (n, K), or None
        For ``degree == 1``: the limit of ``f`` at the left end of each piece (a
        jump has different limits on either side).  ``None`` for higher degrees.
    f_right : ndarray, shape (n, K), or None
        For ``degree == 1``: the limit of ``f`` at the right end of each piece.
    function : callable
        The aggregated set ``f(x, levels)``, for defuzzifiers that must integrate
        over part of a piece.
    levels : ndarray, shape (n, C)
        The activation level of each contribution, passed to ``function``.
    order : int
        Points of the Gauss-Legendre rule that is exact on the pieces.
    gauss_area : ndarray, shape (n, K), optional
        For higher degrees: the integral of ``f`` over each piece.
    gauss_moment : ndarray, shape (n, K), optional
        For higher degrees: the integral of ``x f`` over each piece.
    breaks : ndarray, shape (n, K + 1), optional
        For a continuous linear set: the sorted breakpoints.
    values : ndarray, shape (n, K + 1), optional
        ``f`` at ``breaks``.

    Examples
    --------
    A triangle peaked at 1 as two linear pieces; its centroid is the peak:

    >>> import numpy as np
    >>> from fuzzyslide.defuzzify import Centroid
    >>> from fuzzyslide.integration import ExactPieces
    >>> def f(x, levels):
    ...     return np.maximum(0.0, 1.0 - np.abs(x - 1.0))
    >>> pieces = ExactPieces(
    ...     left=np.array([[0.0, 1.0]]), right=np.array([[1.0, 2.0]]), degree=1,
    ...     f_left=np.array([[0.0, 1.0]]), f_right=np.array([[1.0, 0.0]]),
    ...     function=f, levels=np.ones((1, 1)), order=2,
    ... )
    >>> pieces.area.tolist()
    [[0.5, 0.5]]
    >>> [a.tolist() for a in pieces.totals()]
    [[1.0], [1.0]]
    >>> Centroid().exact(pieces).tolist()
    [1.0]
    """

    left: FloatArray
    right: FloatArray
    degree: int
    f_left: FloatArray | None
    f_right: FloatArray | None
    function: AggregatedFunction
    levels: FloatArray
    order: int
    gauss_area: FloatArray | None = None
    gauss_moment: FloatArray | None = None
    breaks: FloatArray | None = None
    values: FloatArray | None = None
    """For a continuous set: the sorted breakpoints (n, K + 1) and f there."""

    @property
    def area(self) -> FloatArray:
        """Integral of ``f`` over each piece, shape (n, K) (exact)."""
        if self.gauss_area is not None:
            return self.gauss_area
        assert self.f_left is not None and self.f_right is not None
        result: FloatArray = 0.5 * (self.right - self.left) * (self.f_left + self.f_right)
        return result

    @property
    def moment(self) -> FloatArray:
        """Integral of ``x f`` over each piece, shape (n, K) (exact)."""
        if self.gauss_moment is not None:
            return self.gauss_moment
        return self._moment_sixfold() / 6.0

    def _moment_sixfold(self) -> FloatArray:
        # ∫ x f over a linear piece = w/6 [f_l (2a + b) + f_r (a + 2b)] = w/6 [(f_l + f_r)(a + b) + f_l a + f_r b].
        assert self.f_left is not None and self.f_right is not None
        a, b = self.left, self.right
        moment = (self.f_left + self.f_right) * (a + b)
        moment += self.f_left * a
        moment += self.f_right * b
        moment *= b - a
        return moment

    def totals(self) -> tuple[FloatArray, FloatArray]:
        """``(∫ f, ∫ x f)`` per row, shape (n,) each, with as few operations as possible.

        Returns
        -------
        area : ndarray, shape (n,)
            ``∫ f`` of each row.
        moment : ndarray, shape (n,)
            ``∫ x f`` of each row.
        """
        if self.gauss_area is not None and self.gauss_moment is not None:
            return self.gauss_area.sum(axis=1), self.gauss_moment.sum(axis=1)
        if self.breaks is not None and self.values is not None:
            # Summed over the pieces, the trapezoid rule and the exact moment of linear pieces
            # weight each breakpoint value v_k by D_k / 2 and D_k S_k / 6, where
            # D_k = x_{k+1} - x_{k-1} and S_k = x_{k-1} + x_k + x_{k+1} (ends repeated).
            x = self.breaks
            padded = np.concatenate((x[:, :1], x, x[:, -1:]), axis=1)
            span = padded[:, 2:] - padded[:, :-2]
            weighted = self.values * span
            triple = padded[:, 2:] + padded[:, :-2]
            triple += x
            area: FloatArray = weighted.sum(axis=1)
            moment: FloatArray = (weighted * triple).sum(axis=1)
            area *= 0.5
            moment /= 6.0
            return area, moment
        assert self.f_left is not None and self.f_right is not None
        width = self.right - self.left
        piece_area: FloatArray = (width * (self.f_left + self.f_right)).sum(axis=1)
        piece_area *= 0.5
        piece_moment: FloatArray = self._moment_sixfold().sum(axis=1)
        piece_moment /= 6.0
        return piece_area, piece_moment


def _place_level_points(plan: ExactPlan, levels: FloatArray, breaks: FloatArray) -> FloatArray:
    """Write the clip points into their columns of ``breaks``; return the floors, shape of ``breaks``."""
    n_fixed = plan.fixed.size
    n_level = plan.level_contribution.size
    # A clip point outside its segment is moved to within one ulp of the segment's end (a
    # vertex already): the piece between them is linear and changes nothing.  A clip point
    # that rounds onto its vertex (a level within an ulp of the vertex's degree) is kept one
    # ulp inside: on the vertex it would leave a sub-ulp kink inside the next piece and the
    # trapezoid rule would miss up to half of a thin slab; one ulp in, the error is below
    # ulp x level.
    view = breaks[:, n_fixed : n_fixed + n_level]
    own_levels = levels.take(plan.level_contribution, axis=1)
    # Measured from the end whose degree is nearer the level: from the far end, x0 + (h - y0) r
    # cancels (a level of 1e-150 near a foot at 0 would land on 0, not at -1e-150).
    from_start = own_levels - plan.level_y0
    from_end = own_levels - plan.level_y1
    near_end = np.abs(from_end) < np.abs(from_start)
    np.multiply(np.where(near_end, from_end, from_start), plan.level_ratio, out=view)
    view += np.where(near_end, plan.level_x1, plan.level_x0)
    # At a clip point inside its segment the set is at least the level, exactly; the term's
    # value at the rounded point can fall short by slope x ulp, which for a tiny level is a
    # large part of it (and would tilt the whole plateau next to it), so it is kept as a floor.
    # Whether the level clips its own segment is decided on the degrees, not on the rounded
    # point (which may land on the vertex for a level within rounding of the vertex's degree).
    clips = plan.level_clips & (own_levels > plan.level_ylo) & (own_levels < plan.level_yhi)
    floors = np.zeros_like(breaks)
    floors[:, n_fixed : n_fixed + n_level] = np.where(clips, own_levels, 0.0)
    np.maximum(view, plan.level_low, out=view)
    np.minimum(view, plan.level_high, out=view)
    return floors


def _place_crossings(plan: ExactPlan, levels: FloatArray, breaks: FloatArray) -> None:
    """Write where two scaled segments cross (product implication) into the last columns of ``breaks``."""
    ha = levels[:, plan.cross_contribution[0]]
    hb = levels[:, plan.cross_contribution[1]]
    a_lo, a_hi, b_lo, b_hi = plan.cross_values
    d_lo = ha * a_lo - hb * b_lo
    d_hi = ha * a_hi - hb * b_hi
    # A strict sign change (not the product's sign: for tiny levels it underflows to 0).
    crosses = ((d_lo < 0.0) & (d_hi > 0.0)) | ((d_lo > 0.0) & (d_hi < 0.0))
    fraction = np.divide(d_lo, d_lo - d_hi, out=np.zeros_like(d_lo), where=crosses)
    x = plan.cross_lo + (plan.cross_hi - plan.cross_lo) * fraction
    # As for clip points: keep a crossing at least one ulp inside its range.
    breaks[:, plan.fixed.size + plan.level_contribution.size :] = np.clip(
        x, np.nextafter(plan.cross_lo, np.inf), np.nextafter(plan.cross_hi, -np.inf)
    )


def _breakpoints(plan: ExactPlan, levels: FloatArray) -> tuple[FloatArray, FloatArray | None]:
    """Each row's sorted breakpoints, shape (n, B), and their floors (None without clip points)."""
    n = levels.shape[0]
    n_fixed = plan.fixed.size
    n_level = plan.level_contribution.size
    n_cross = plan.cross_contribution[0].size
    breaks = np.empty((n, n_fixed + n_level + n_cross))
    breaks[:, :n_fixed] = plan.fixed
    floors = _place_level_points(plan, levels, breaks) if n_level else None
    if n_cross:
        _place_crossings(plan, levels, breaks)
    if floors is not None:
        # Clamping can put several breakpoints on one ulp: the floor of any of them holds at
        # both the first (the end of the piece before) and the last (the start of the piece
        # after), so the tied ones are ordered by floor both ways and the larger floor is kept.
        order = np.argsort(breaks, axis=1)
        breaks = np.take_along_axis(breaks, order, axis=1)
        floors = np.take_along_axis(floors, order, axis=1)
        tied = breaks[:, 1:] == breaks[:, :-1]
        if tied.any():  # a floor holds on all of its ulp: first forwards, then backwards
            for _ in range(2):
                np.maximum(floors[:, 1:], np.where(tied, floors[:, :-1], 0.0), out=floors[:, 1:])
                np.maximum(floors[:, :-1], np.where(tied, floors[:, 1:], 0.0), out=floors[:, :-1])
    elif n_cross:
        breaks.sort(axis=1)
    return breaks, floors


def _continuous_pieces(
    plan: ExactPlan, breaks: FloatArray, floors: FloatArray | None, levels: FloatArray, function: AggregatedFunction
) -> ExactPieces:
    """A continuous linear set: its values at the breakpoints are all it takes."""
    n = levels.shape[0]
    values = function(breaks, levels)
    # The universe's ends take the one-sided limits from inside: a term may jump there (a
    # vertical side on the edge), and its value on the edge itself has no area.
    inner = np.broadcast_to(plan.inner_ends, (n, 2))
    values[:, [0, -1]] = function(np.ascontiguousarray(inner), levels)
    if floors is not None:
        np.maximum(values, floors, out=values)
    return ExactPieces(
        breaks[:, :-1],
        breaks[:, 1:],
        1,
        values[:, :-1],
        values[:, 1:],
        function,
        levels,
        plan.gauss_nodes.size,
        breaks=breaks,
        values=values,
    )


def _jump_pieces(plan: ExactPlan, breaks: FloatArray, levels: FloatArray, function: AggregatedFunction) -> ExactPieces:
    """A linear set with jumps: the limits at the ends come from the line through two interior Gauss nodes."""
    n = levels.shape[0]
    left, right = breaks[:, :-1], breaks[:, 1:]
    width = right - left
    nodes = left[..., None] + width[..., None] * plan.gauss_nodes
    values = function(nodes.reshape(n, -1), levels).reshape(nodes.shape)
    x1, x2 = nodes[..., 0], nodes[..., 1]
    y1, y2 = values[..., 0], values[..., 1]
    positive = width > 0
    with np.errstate(over="ignore", divide="ignore", invalid="ignore"):
        slope = (y2 - y1) / (x2 - x1)
        f_left = y1 + slope * (left - x1)
        f_right = y1 + slope * (right - x1)
    # Pieces too narrow for a slope (sub-normal widths) are flat at their mean: their
    # area is below rounding either way.
    flat = ~(np.isfinite(f_left) & np.isfinite(f_right))
    if flat.any():
        mean = 0.5 * (y1 + y2)
        f_left = np.where(flat, mean, f_left)
        f_right = np.where(flat, mean, f_right)
    f_left = np.where(positive, f_left, 0.0)
    f_right = np.where(positive, f_right, 0.0)
    return ExactPieces(left, right, 1, f_left, f_right, function, levels, plan.gauss_nodes.size)


def _polynomial_pieces(
    plan: ExactPlan, breaks: FloatArray, levels: FloatArray, function: AggregatedFunction
) -> ExactPieces:
    """Pieces of a higher degree (probabilistic sum): integrated by the plan's exact Gauss rule."""
    n = levels.shape[0]
    left, right = breaks[:, :-1], breaks[:, 1:]
    width = right - left
    nodes = left[..., None] + width[..., None] * plan.gauss_nodes
    values = function(nodes.reshape(n, -1), levels).reshape(nodes.shape)
    weighted = values * plan.gauss_weights
    area = weighted.sum(axis=-1) * width
    moment = (weighted * nodes).sum(axis=-1) * width
    return ExactPieces(left, right, plan.degree, None, None, function, levels, plan.gauss_nodes.size, area, moment)


def integrate_exact(plan: ExactPlan, levels: FloatArray, function: AggregatedFunction) -> ExactPieces:
    """Cut each row's aggregated set at its breakpoints and integrate the pieces.

    Parameters
    ----------
    plan
        From :func:`plan_exact`.
    levels : ndarray, shape (n, C)
        Activation level of each contribution.
    function
        The aggregated set ``f(x, levels)``.
    """
    breaks, floors = _breakpoints(plan, levels)
    if plan.degree == 1 and not plan.jumps:
        return _continuous_pieces(plan, breaks, floors, levels, function)
    if plan.degree == 1:
        return _jump_pieces(plan, breaks, levels, function)
    return _polynomial_pieces(plan, breaks, levels, function)
