"""Integration of the aggregated output set: schemes by name, linear pieces, exact pieces, the
sort-free staircase and the adaptive quadrature.

The oracles are closed forms: the area and moment of a polygon in exact rationals
(:class:`fractions.Fraction`), the Gaussian's integral through :func:`math.erf`, and
:func:`scipy.integrate.quad` where the integrand has no short closed form.
"""

from __future__ import annotations

import bisect
import itertools
import math
from collections.abc import Callable, Sequence
from fractions import Fraction

import numpy as np
import pytest

from fuzzyslide import InputVariable, MamdaniSystem, OutputVariable
from fuzzyslide.defuzzify import Centroid
from fuzzyslide.errors import ParameterError
from fuzzyslide.integration import (
    MAX_INTEGRATION_SAMPLES,
    AggregatedFunction,
    Integration,
    Segment,
    gauss_integral,
    integrate_adaptive,
    integrate_exact,
    parse_integration,
    plan_exact,
    plan_smooth,
    plan_staircase,
    smooth_breaks,
    staircase_totals,
    term_segments,
)
from fuzzyslide.integration.segments import _linear_root, _max_overlap, _overlapping_pairs
from fuzzyslide.membership import Gaussian, MembershipFunction, PiecewiseLinear, Trapezoid, Triangle

EXACT = 1e-14
"""Exact schemes against a rational closed form, relative: the schemes are exact but for the
rounding of a few dozen float operations on numbers of order 1 (about 1e-16 each)."""

QUAD = 1e-12
"""Against :func:`scipy.integrate.quad`, absolute on a universe of width 2 and degrees in [0, 1]:
quad is told every kink, so its 21-point Gauss-Kronrod rule is exact on each polynomial piece
and what remains is rounding (1e-16 per operation) and quad's own request (1e-13); 1e-12 leaves
room for the kinks being found in floats (a clip point off by an ulp moves a sliver of 1e-16)."""

ADAPTIVE = 1e-10
"""The adaptive quadrature against the erf closed form, relative: each panel converges to
QUADRATURE_RELATIVE_TOLERANCE (1e-12 of the area per unit of the universe) and the level
crossings are located by 64 bisections, which documents centroids to about 1e-11 of the range."""

Point = tuple[float | Fraction, float | Fraction]


# --------------------------------------------------------------------------------------
# Oracles and helpers
# --------------------------------------------------------------------------------------


def polygon_totals(points: Sequence[Point]) -> tuple[float, float]:
    """Exact ``(∫ f, ∫ x f)`` of the piecewise-linear ``f`` through ``points`` (in rationals)."""
    area = moment = Fraction(0)
    for (x0, y0), (x1, y1) in itertools.pairwise([(Fraction(x), Fraction(y)) for x, y in points]):
        width = x1 - x0
        area += width * (y0 + y1) / 2
        moment += width * (y0 * (2 * x0 + x1) + y1 * (x0 + 2 * x1)) / 6
    return float(area), float(moment)


def clipped_triangle(a: float, b: float, c: float, h: float) -> list[Point]:
    """The polygon of ``min(h, Triangle(a, b, c))``."""
    fa, fb, fc, fh = (Fraction(v) for v in (a, b, c, h))
    return [(a, 0.0), (float(fa + fh * (fb - fa)), h), (float(fc - fh * (fc - fb)), h), (c, 0.0)]


def aggregated(terms: Sequence[MembershipFunction], implication: str, aggregation: str) -> AggregatedFunction:
    """``f(x, levels) = AGG_c IMP(h_c, T_c(x))``, evaluated by each term's own ``__call__``."""

    def f(x: np.ndarray, levels: np.ndarray) -> np.ndarray:
        degrees = np.stack([t(x) for t in terms], axis=-1)  # (n, m, C)
        h = levels[:, None, :]
        implied = np.minimum(h, degrees) if implication == "minimum" else h * degrees
        if aggregation == "maximum":
            return np.asarray(implied.max(axis=-1))
        if aggregation == "sum":
            return np.asarray(implied.sum(axis=-1))
        return np.asarray(1.0 - np.prod(1.0 - implied, axis=-1))

    return f


def exact_totals(
    terms: Sequence[MembershipFunction],
    levels: Sequence[Sequence[float]],
    low: float,
    high: float,
    *,
    implication: str = "minimum",
    aggregation: str = "maximum",
) -> tuple[np.ndarray, np.ndarray]:
    """``(∫ f, ∫ x f)`` per row through :func:`plan_exact` and :func:`integrate_exact`."""
    segments = {k: term_segments(*t.vertices(), low, high, k) for k, t in enumerate(terms)}
    vertices = {k: t.vertices() for k, t in enumerate(terms)}
    plan = plan_exact(
        list(range(len(terms))), segments, vertices, low, high, implication=implication, aggregation=aggregation
    )
    function = aggregated(terms, implication, aggregation)
    return integrate_exact(plan, np.asarray(levels, dtype=float), function).totals()


def staircase(
    terms: Sequence[MembershipFunction], levels: Sequence[Sequence[float]], low: float, high: float
) -> tuple[np.ndarray, np.ndarray]:
    """``(∫ f, ∫ x f)`` per row through :func:`plan_staircase` (min implication, max aggregation)."""
    segments = {k: term_segments(*t.vertices(), low, high, k) for k, t in enumerate(terms)}
    vertices = {k: t.vertices() for k, t in enumerate(terms)}
    contributions = list(range(len(terms)))
    fixed = plan_exact(contributions, segments, vertices, low, high, implication="minimum", aggregation="maximum").fixed
    return staircase_totals(plan_staircase(contributions, segments, fixed), np.asarray(levels, dtype=float))


def assert_totals(got: tuple[np.ndarray, np.ndarray], expected: tuple[float, float], tolerance: float) -> None:
    """The first row's ``(∫ f, ∫ x f)`` equals ``expected`` to ``tolerance``, relative (absolute near 0)."""
    assert float(got[0][0]) == pytest.approx(expected[0], rel=tolerance, abs=tolerance)
    assert float(got[1][0]) == pytest.approx(expected[1], rel=tolerance, abs=tolerance)


# --------------------------------------------------------------------------------------
# Schemes by name
# --------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "kind", "samples"),
    [
        ("exact", "exact", 0),
        ("  EXACT ", "exact", 0),
        ("linspace:101", "linspace", 101),
        ("Linspace: 2", "linspace", 2),
        ("midpoint:1000", "midpoint", 1000),
        ("midpoint:1", "midpoint", 1),
        (f"midpoint:{MAX_INTEGRATION_SAMPLES}", "midpoint", MAX_INTEGRATION_SAMPLES),
        ("linspace:0007", "linspace", 7),
    ],
)
def test_parse_integration_reads_every_scheme(text: str, kind: str, samples: int) -> None:
    scheme = parse_integration(text)
    assert (scheme.kind, scheme.samples) == (kind, samples)
    assert parse_integration(str(scheme)) == scheme  # str() gives the scheme's text back
    assert parse_integration(scheme) is scheme


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("linspace:1", "integration 'linspace:1': expected at least 2 samples, but got 1"),
        ("midpoint:0", "integration 'midpoint:0': expected at least 1 samples, but got 0"),
        (
            f"linspace:{MAX_INTEGRATION_SAMPLES + 1}",
            f"integration 'linspace:{MAX_INTEGRATION_SAMPLES + 1}': expected at most {MAX_INTEGRATION_SAMPLES} "
            "samples (MAX_INTEGRATION_SAMPLES; use 'exact' for more accuracy), but got 1000001",
        ),
        (
            "midpoint:" + "9" * 40,
            "integration 'midpoint:999999999999...(40 digits)': expected at most 1000000 samples "
            "(MAX_INTEGRATION_SAMPLES; use 'exact' for more accuracy), but got 999999999999...(40 digits)",
        ),
        ("gauss:5", "integration must be 'exact', 'linspace:N' or 'midpoint:N', but got 'gauss:5'"),
        ("linspace", "integration must be 'exact', 'linspace:N' or 'midpoint:N', but got 'linspace'"),
        ("linspace:-3", "integration must be 'exact', 'linspace:N' or 'midpoint:N', but got 'linspace:-3'"),
        ("midpoint:1.5", "integration must be 'exact', 'linspace:N' or 'midpoint:N', but got 'midpoint:1.5'"),
        ("midpoint:\u0663", "integration must be 'exact', 'linspace:N' or 'midpoint:N', but got 'midpoint:\u0663'"),
        ("exact:3", "integration must be 'exact', 'linspace:N' or 'midpoint:N', but got 'exact:3'"),
    ],
)
def test_parse_integration_errors_name_the_scheme(text: str, message: str) -> None:
    with pytest.raises(ParameterError) as info:
        parse_integration(text)
    assert str(info.value) == message


def test_leading_zeros_do_not_count_against_the_limit() -> None:
    assert parse_integration("linspace:" + "0" * 50 + "5").samples == 5


def test_sampled_nodes_closed_forms() -> None:
    assert Integration("linspace", 5).nodes(-1.0, 1.0).tolist() == [-1.0, -0.5, 0.0, 0.5, 1.0]
    assert Integration("midpoint", 4).nodes(0.0, 2.0).tolist() == [0.25, 0.75, 1.25, 1.75]
    with pytest.raises(ValueError, match="the exact scheme has no fixed nodes"):
        Integration("exact").nodes(0.0, 1.0)


# --------------------------------------------------------------------------------------
# Linear pieces and interval sweeps
# --------------------------------------------------------------------------------------


def _ends(pieces: list[Segment]) -> list[tuple[float, float, float, float]]:
    return [(s.x0, s.y0, s.x1, s.y1) for s in pieces]


def test_term_segments_drop_zero_pieces_and_keep_end_values_outside() -> None:
    assert _ends(term_segments(*Triangle(0, 1, 2).vertices(), -1.0, 3.0, 0)) == [(0, 0, 1, 1), (1, 1, 2, 0)]
    # Cut by the universe: the ends are interpolated.
    assert _ends(term_segments(*Triangle(0, 1, 2).vertices(), 0.5, 1.5, 0)) == [(0.5, 0.5, 1, 1), (1, 1, 1.5, 0.5)]
    # A vertical side is a zero-width piece: dropped.
    assert _ends(term_segments(*Trapezoid(0, 0, 1, 2).vertices(), -1.0, 2.0, 0)) == [(0, 1, 1, 1), (1, 1, 2, 0)]
    # End values continue outside the vertices.
    shoulder = PiecewiseLinear([(0, 0.5), (1, 1)])
    assert _ends(term_segments(*shoulder.vertices(), -1.0, 2.0, 3)) == [
        (-1, 0.5, 0, 0.5),
        (0, 0.5, 1, 1),
        (1, 1, 2, 1),
    ]
    assert {s.term for s in term_segments(*shoulder.vertices(), -1.0, 2.0, 3)} == {3}


def test_overlapping_pairs_equal_all_pairs() -> None:
    rng = np.random.default_rng(7)
    for _ in range(50):
        first = [tuple(sorted(rng.integers(0, 12, 2).tolist())) for _ in range(rng.integers(0, 9))]
        second = [tuple(sorted(rng.integers(0, 12, 2).tolist())) for _ in range(rng.integers(0, 9))]

        def overlap(u: tuple[int, int], v: tuple[int, int]) -> bool:
            return max(u[0], v[0]) < min(u[1], v[1])

        within = [(i, j) for i, j in itertools.combinations(range(len(first)), 2) if overlap(first[i], first[j])]
        across = [(i, j) for i in range(len(first)) for j in range(len(second)) if overlap(first[i], second[j])]
        assert _overlapping_pairs(first) == within
        assert _overlapping_pairs(first, second) == across


def test_max_overlap_and_linear_root() -> None:
    assert _max_overlap([]) == 1
    assert _max_overlap([(0, 2), (1, 3), (2, 4)]) == 2  # touching ends do not overlap
    assert _max_overlap([(0, 4), (1, 3), (2, 4)]) == 3
    assert _linear_root(0.0, 2.0, -1.0, 3.0) == 0.5
    assert _linear_root(0.0, 2.0, 1.0, 3.0) is None
    assert _linear_root(0.0, 2.0, 0.0, 3.0) is None  # touching zero at an end is not a crossing


# --------------------------------------------------------------------------------------
# Exact plans and pieces against polygons
# --------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("a", "b", "c", "h"),
    [
        (0.0, 1.0, 3.0, 0.5),
        (-1.0, 0.25, 0.5, 0.25),
        (0.0, 0.0, 2.0, 0.75),
        (-0.5, 1.0, 1.0, 1.0),
        (0.0, 1.0, 2.0, 1e-9),
    ],
)
def test_one_clipped_triangle_against_its_polygon(a: float, b: float, c: float, h: float) -> None:
    expected = polygon_totals(clipped_triangle(a, b, c, h))
    terms = [Triangle(a, b, c)]
    for aggregation in ("maximum", "sum", "probabilistic_sum"):
        assert_totals(exact_totals(terms, [[h]], -1.0, 3.0, aggregation=aggregation), expected, EXACT)
    assert_totals(staircase(terms, [[h]], -1.0, 3.0), expected, EXACT)


def test_product_implication_scales_a_triangle() -> None:
    area, moment = polygon_totals([(0, 0), (1, 1), (3, 0)])
    got = exact_totals([Triangle(0, 1, 3)], [[0.375]], -1.0, 3.0, implication="product")
    assert_totals(got, (0.375 * area, 0.375 * moment), EXACT)


UNIONS = [
    pytest.param(
        [Triangle(0, 1, 2), Triangle(1, 2, 3)],
        [0.5, 1.0],
        [(0, 0), (0.5, 0.5), (1.5, 0.5), (2, 1), (3, 0)],
        id="triangles",
    ),
    pytest.param(
        [Trapezoid(-1, 0, 0.5, 1.5), Triangle(0.5, 1.5, 2)],
        [0.75, 0.375],
        [(-1, 0), (-0.25, 0.75), (0.75, 0.75), (1.125, 0.375), (1.8125, 0.375), (2, 0)],
        id="trapezoid-and-triangle",
    ),
    pytest.param(
        [Triangle(-1, -1, 0.5), Triangle(0, 1, 1)],
        [0.25, 0.5],
        [(-1, 0), (-1, 0.25), (0.125, 0.25), (Fraction(1, 5), Fraction(1, 5)), (0.5, 0.5), (1, 0.5), (1, 0)],
        id="shoulders-with-vertical-sides",
    ),
]


@pytest.mark.parametrize(("terms", "levels", "polygon"), UNIONS)
def test_clipped_union_under_max_against_its_polygon(
    terms: list[MembershipFunction], levels: list[float], polygon: list[Point]
) -> None:
    expected = polygon_totals(polygon)
    assert_totals(exact_totals(terms, [levels], -1.0, 3.0), expected, EXACT)
    assert_totals(staircase(terms, [levels], -1.0, 3.0), expected, EXACT)


def test_clipped_sum_is_the_sum_of_the_clipped_terms() -> None:
    a = polygon_totals(clipped_triangle(0, 1, 2, 0.5))
    b = polygon_totals(clipped_triangle(0.5, 1.5, 3, 0.75))
    got = exact_totals([Triangle(0, 1, 2), Triangle(0.5, 1.5, 3)], [[0.5, 0.75]], -1.0, 3.0, aggregation="sum")
    assert_totals(got, (a[0] + b[0], a[1] + b[1]), EXACT)


def test_scaled_union_crosses_where_the_levels_put_it() -> None:
    """Product implication, max aggregation: h1 (2 - x) = h2 (x - 1) at x = (2 h1 + h2) / (h1 + h2)."""
    h1, h2 = 0.75, 0.5
    cross = (2 * h1 + h2) / (h1 + h2)  # 1.6
    polygon = [(0, 0), (1, h1), (cross, h1 * (2 - cross)), (2, h2), (3, 0)]
    got = exact_totals([Triangle(0, 1, 2), Triangle(1, 2, 3)], [[h1, h2]], -1.0, 3.0, implication="product")
    assert_totals(got, polygon_totals(polygon), EXACT)


def test_plan_exact_names_its_breakpoints() -> None:
    terms = [Triangle(0, 1, 2), Triangle(1, 2, 3)]
    segments = {k: term_segments(*t.vertices(), -1.0, 3.0, k) for k, t in enumerate(terms)}
    vertices = {k: t.vertices() for k, t in enumerate(terms)}
    minimum = plan_exact([0, 1], segments, vertices, -1.0, 3.0, implication="minimum", aggregation="maximum")
    assert minimum.fixed.tolist() == [-1.0, 0.0, 1.0, 1.5, 2.0, 3.0]  # ends, vertices, the lines' crossing
    assert (minimum.degree, minimum.jumps, minimum.cross_lo.size) == (1, False, 0)
    # Each of the four sloped pieces meets its own level and, where the supports overlap, the other's.
    own = minimum.level_contribution[minimum.level_clips]
    assert sorted(own.tolist()) == [0, 0, 1, 1]
    product = plan_exact([0, 1], segments, vertices, -1.0, 3.0, implication="product", aggregation="maximum")
    assert product.fixed.tolist() == [-1.0, 0.0, 1.0, 2.0, 3.0] and product.level_contribution.size == 0
    assert (product.cross_lo.tolist(), product.cross_hi.tolist()) == ([1.0], [2.0])
    assert [v.tolist() for v in product.cross_values] == [[1.0], [0.0], [0.0], [1.0]]
    assert [c.tolist() for c in product.cross_contribution] == [[0], [1]]
    both = plan_exact([0, 1], segments, vertices, -1.0, 3.0, implication="product", aggregation="probabilistic_sum")
    assert both.degree == 2 and both.gauss_nodes.size == 2  # x f of degree 3: two Gauss points


def test_a_vertical_side_inside_the_universe_is_a_jump() -> None:
    term = Trapezoid(0, 0, 1, 2)
    for low, jumps in ((-1.0, True), (0.0, False)):
        segments = {0: term_segments(*term.vertices(), low, 2.0, 0)}
        plan = plan_exact([0], segments, {0: term.vertices()}, low, 2.0, implication="minimum", aggregation="sum")
        assert plan.jumps is jumps
        assert_totals(
            exact_totals([term], [[0.5]], low, 2.0, aggregation="sum"),
            polygon_totals([(0, 0), (0, 0.5), (1.5, 0.5), (2, 0)]),
            EXACT,
        )


def scalar_set(
    terms: Sequence[MembershipFunction], implication: str, aggregation: str, h: Sequence[float]
) -> Callable[[float], float]:
    """The aggregated set as a plain-Python function of one point (fast enough for quad's thousands of calls)."""
    tables = [(t.vertices()[0].tolist(), t.vertices()[1].tolist()) for t in terms]

    def degree(xs: list[float], ys: list[float], x: float) -> float:
        if x <= xs[0]:
            return ys[0]
        if x >= xs[-1]:
            return ys[-1]
        k = bisect.bisect_right(xs, x)
        x0, x1, y0, y1 = xs[k - 1], xs[k], ys[k - 1], ys[k]
        return y0 + (x - x0) / (x1 - x0) * (y1 - y0)

    def f(x: float) -> float:
        values = [degree(xs, ys, x) for xs, ys in tables]
        implied = [min(a, v) if implication == "minimum" else a * v for a, v in zip(h, values, strict=True)]
        if aggregation == "maximum":
            return max(implied)
        return 1.0 - math.prod(1.0 - v for v in implied)

    return f


def kinks(terms: Sequence[MembershipFunction], h: Sequence[float], low: float, high: float) -> list[float]:
    """Every point where ``max_c min(h_c, T_c)`` may bend: vertices, clip points at every level, line crossings."""
    segments = [s for k, t in enumerate(terms) for s in term_segments(*t.vertices(), low, high, k)]
    points = {s.x0 for s in segments} | {s.x1 for s in segments}
    for s in segments:
        for level in h:
            if min(s.y0, s.y1) < level < max(s.y0, s.y1):
                points.add(s.x0 + (level - s.y0) * (s.x1 - s.x0) / (s.y1 - s.y0))
    for s, t in itertools.combinations(segments, 2):
        lo, hi = max(s.x0, t.x0), min(s.x1, t.x1)
        root = _linear_root(lo, hi, s.at(lo) - t.at(lo), s.at(hi) - t.at(hi)) if lo < hi else None
        if root is not None:
            points.add(root)
    return sorted(p for p in points if low < p < high)


def quad_totals(g: Callable[[float], float], low: float, high: float, points: list[float]) -> tuple[float, float]:
    """``(∫ g, ∫ x g)`` by :func:`scipy.integrate.quad`, told every kink."""
    quad = pytest.importorskip("scipy.integrate").quad
    options = {"points": points or None, "epsabs": 1e-13, "epsrel": 0.0, "limit": 4 * len(points) + 50}
    return quad(g, low, high, **options)[0], quad(lambda x: x * g(x), low, high, **options)[0]


def test_probabilistic_sum_against_quad() -> None:
    """Degree-2 pieces (a + b - ab of two overlapping lines), integrated by an exact Gauss rule."""
    terms = [Triangle(-1, 0, 1), Trapezoid(-0.5, 0.25, 0.5, 1)]
    levels = [[0.75, 0.5], [1.0, 1.0], [0.125, 1e-3]]
    options = {"implication": "product", "aggregation": "probabilistic_sum"}
    area, moment = exact_totals(terms, levels, -1.0, 1.0, **options)
    for row, h in enumerate(levels):
        expected = quad_totals(scalar_set(terms, h=h, **options), -1.0, 1.0, [-0.5, 0.0, 0.25, 0.5])
        assert (area[row], moment[row]) == pytest.approx(expected, abs=QUAD)


# --------------------------------------------------------------------------------------
# The staircase (min implication, max aggregation) against quad
# --------------------------------------------------------------------------------------


def _random_terms(rng: np.random.Generator) -> list[MembershipFunction]:
    terms: list[MembershipFunction] = []
    for _ in range(int(rng.integers(1, 6))):
        if rng.random() < 0.5:
            a, b, c = np.sort(rng.uniform(-1.3, 1.3, 3)).tolist()
            terms.append(Triangle(a, b, max(c, a + 0.05)))
        else:
            a, b, c, d = np.sort(rng.uniform(-1.3, 1.3, 4)).tolist()
            terms.append(Trapezoid(a, b, c, max(d, a + 0.05)))
    return terms


@pytest.mark.slow
def test_staircase_totals_against_quad() -> None:
    rng = np.random.default_rng(2024)
    for _ in range(25):
        terms = _random_terms(rng)
        levels = rng.uniform(0.0, 1.0, (3, len(terms)))
        levels[0, 0] = 1.0
        levels[1, :] = 0.0  # nothing fires: zero area
        area, moment = staircase(terms, levels.tolist(), -1.0, 1.0)
        for row, h in enumerate(levels.tolist()):
            g = scalar_set(terms, "minimum", "maximum", h)
            expected = quad_totals(g, -1.0, 1.0, kinks(terms, h, -1.0, 1.0))
            assert (area[row], moment[row]) == pytest.approx(expected, abs=QUAD)
        assert area[1] == 0.0 and moment[1] == 0.0


def test_staircase_of_terms_outside_the_universe_is_empty() -> None:
    area, moment = staircase([Triangle(2, 3, 4)], [[1.0], [0.5]], -1.0, 1.0)
    assert area.tolist() == [0.0, 0.0] and moment.tolist() == [0.0, 0.0]


# --------------------------------------------------------------------------------------
# Adaptive quadrature against the Gaussian's closed form
# --------------------------------------------------------------------------------------


def gaussian_clipped(mean: float, sigma: float, h: float, low: float, high: float) -> tuple[float, float]:
    """``(∫ min(h, g), ∫ x min(h, g))`` on [low, high] for ``g = exp(-(x - mean)^2 / (2 sigma^2))``,
    with the plateau (where ``g > h``) inside the universe."""

    def g(x: float) -> float:
        return math.exp(-0.5 * ((x - mean) / sigma) ** 2)

    def tail(a: float, b: float) -> tuple[float, float]:  # ∫ g and ∫ x g = mean ∫ g + sigma^2 (g(a) - g(b))
        root2 = math.sqrt(2.0) * sigma
        area = sigma * math.sqrt(math.pi / 2.0) * (math.erf((b - mean) / root2) - math.erf((a - mean) / root2))
        return area, mean * area + sigma**2 * (g(a) - g(b))

    r = sigma * math.sqrt(-2.0 * math.log(h))
    left, right = tail(low, mean - r), tail(mean + r, high)
    return left[0] + right[0] + 2.0 * r * h, left[1] + right[1] + 2.0 * r * h * mean


def test_adaptive_quadrature_of_a_clipped_gaussian() -> None:
    term, low, high = Gaussian(0.2, 0.3), -1.0, 1.5
    levels = np.array([[1.0], [0.5], [0.125], [1e-3]])
    plan = plan_smooth([0], [term], [term.characteristic_points()], low, high, aggregation="maximum")
    f = aggregated([term], "minimum", "maximum")
    pieces = integrate_adaptive(levels, f, smooth_breaks(plan, levels, [term]), low, high)
    area = np.bincount(pieces.row, weights=pieces.area, minlength=4)
    moment = np.bincount(pieces.row, weights=pieces.moment, minlength=4)
    centroids = Centroid().adaptive(pieces)
    for row, (h,) in enumerate(levels.tolist()):
        expected_area, expected_moment = gaussian_clipped(0.2, 0.3, h, low, high)
        assert area[row] == pytest.approx(expected_area, rel=ADAPTIVE)
        assert moment[row] == pytest.approx(expected_moment, rel=ADAPTIVE)
        assert centroids[row] == pytest.approx(expected_moment / expected_area, abs=ADAPTIVE * (high - low))


def test_gauss_integral_is_exact_on_cubics() -> None:
    def cube(x: np.ndarray, levels: np.ndarray) -> np.ndarray:
        return np.asarray(x**3 * levels[:, :1])

    a, b = np.array([0.0, -1.0]), np.array([2.0, 3.0])
    got = gauss_integral(cube, np.array([[1.0], [0.5]]), a, b, 2)  # two points: exact to degree 3
    np.testing.assert_allclose(got, [(2.0**4) / 4, 0.5 * (3.0**4 - 1.0) / 4], rtol=EXACT)


# --------------------------------------------------------------------------------------
# Through the engine
# --------------------------------------------------------------------------------------


def test_engine_centroid_of_a_clipped_union_against_its_polygon() -> None:
    """x = 0.25 fires 'a' at 0.75 and 'b' at 0.25: the batch (staircase) and one-point paths give
    the centroid of the polygon of the clipped union."""
    x = InputVariable("x", 0, 1, {"a": Triangle(-1, 0, 1), "b": Triangle(0, 1, 2)})
    out = {"p": Trapezoid(-1, 0, 0.5, 1.5), "q": Triangle(0.5, 1.5, 2)}
    rules = ["if x is a then y is p", "if x is b then y is q"]
    polygon = [(-1, 0), (-0.25, 0.75), (0.75, 0.75), (1.25, 0.25), (1.875, 0.25), (2, 0)]
    area, moment = polygon_totals(polygon)
    system = MamdaniSystem([x], [OutputVariable("y", -1, 2, out)], rules)
    batch = system.evaluate(np.array([[0.25], [0.25]]))["y"]
    one = float(system.evaluate({"x": 0.25})["y"])
    assert batch.tolist() == pytest.approx([moment / area] * 2, abs=EXACT)
    assert one == pytest.approx(moment / area, abs=EXACT)
