"""Hypothesis strategies for fuzzyslide objects."""

from __future__ import annotations

from hypothesis import strategies as st

from fuzzyslide import (
    InputVariable,
    MamdaniSystem,
    OutputVariable,
    Trapezoid,
    Triangle,
)
from fuzzyslide.membership import MembershipFunction

finite = st.floats(min_value=-100.0, max_value=100.0, allow_nan=False, allow_infinity=False)
degree = st.floats(min_value=0.0, max_value=1.0, allow_nan=False)


@st.composite
def triangles(draw: st.DrawFn, low: float = -1.0, high: float = 1.0) -> Triangle:
    """Triangles whose support overlaps [low, high], vertical sides allowed."""
    span = high - low
    points = sorted(draw(st.lists(st.floats(low - 0.3 * span, high + 0.3 * span), min_size=3, max_size=3)))
    if points[2] - points[0] < 1e-3 * span:
        points[2] = points[0] + 0.1 * span
    return Triangle(*points)


@st.composite
def trapezoids(draw: st.DrawFn, low: float = -1.0, high: float = 1.0) -> Trapezoid:
    span = high - low
    points = sorted(draw(st.lists(st.floats(low - 0.3 * span, high + 0.3 * span), min_size=4, max_size=4)))
    if points[3] - points[0] < 1e-3 * span:
        points[3] = points[0] + 0.1 * span
    return Trapezoid(*points)


def piecewise_terms(low: float = -1.0, high: float = 1.0) -> st.SearchStrategy[MembershipFunction]:
    return st.one_of(triangles(low, high), trapezoids(low, high))


@st.composite
def two_input_systems(
    draw: st.DrawFn,
    *,
    implication: str | None = None,
    aggregation: str | None = None,
    defuzzifier: str = "centroid",
) -> MamdaniSystem:
    """Random two-input, one-output systems with piecewise-linear terms on [-1, 1]."""
    n_in = draw(st.integers(2, 4))
    n_out = draw(st.integers(2, 5))
    in_terms = {f"A{i}": draw(piecewise_terms()) for i in range(n_in)}
    in_terms2 = {f"B{i}": draw(piecewise_terms()) for i in range(n_in)}
    out_terms = {f"C{i}": draw(piecewise_terms()) for i in range(n_out)}
    rules = []
    for a in in_terms:
        for b in in_terms2:
            if draw(st.booleans()):
                c = draw(st.sampled_from(sorted(out_terms)))
                op = draw(st.sampled_from(["and", "or"]))
                rules.append(f"if x is {a} {op} y is {b} then z is {c}")
    if not rules:
        rules.append(f"if x is A0 and y is B0 then z is {sorted(out_terms)[0]}")
    return MamdaniSystem(
        [InputVariable("x", -1, 1, in_terms), InputVariable("y", -1, 1, in_terms2)],
        [OutputVariable("z", -1, 1, out_terms)],
        rules,
        implication=implication or draw(st.sampled_from(["minimum", "product"])),
        aggregation=aggregation or draw(st.sampled_from(["maximum", "sum"])),
        defuzzifier=defuzzifier,
    )


@st.composite
def strict_triangles(draw: st.DrawFn, low: float = -1.0, high: float = 1.0) -> Triangle:
    """Triangles with strictly increasing vertices (no vertical side), vertices on a 1e-12 grid
    (sub-normal vertices would give sub-normal degrees, which carry too few bits for 1e-12)."""
    span = high - low
    a = round(draw(st.floats(low - 0.3 * span, high)), 12)
    widths = draw(st.lists(st.floats(1e-3 * span, 0.8 * span), min_size=2, max_size=2))
    return Triangle(a, round(a + widths[0], 12), round(a + widths[0] + widths[1], 12))


@st.composite
def conjunctive_systems(draw: st.DrawFn) -> MamdaniSystem:
    """Systems of the scalar fast path: AND rules (some naming one input only, some weighted),
    input terms without vertical sides, max aggregation, exact centroid."""
    n_in = draw(st.integers(2, 5))
    n_out = draw(st.integers(2, 5))
    in_terms = {f"A{i}": draw(strict_triangles()) for i in range(n_in)}
    in_terms2 = {f"B{i}": draw(strict_triangles()) for i in range(n_in)}
    out_terms = {f"C{i}": draw(piecewise_terms()) for i in range(n_out)}
    rules = []
    for a in in_terms:
        for b in in_terms2:
            if draw(st.booleans()):
                c = draw(st.sampled_from(sorted(out_terms)))
                weight = draw(st.sampled_from(["", " with 0.5", " with 0.9"]))
                rules.append(f"if x is {a} and y is {b} then z is {c}{weight}")
    if draw(st.booleans()):
        rules.append(f"if y is B0 then z is {sorted(out_terms)[-1]}")
    if not rules:
        rules.append(f"if x is A0 and y is B0 then z is {sorted(out_terms)[0]}")
    return MamdaniSystem(
        [InputVariable("x", -1, 1, in_terms), InputVariable("y", -1, 1, in_terms2)],
        [OutputVariable("z", -1, 1, out_terms, default=draw(st.sampled_from([float("nan"), 0.0])))],
        rules,
        conjunction=draw(st.sampled_from(["minimum", "product"])),
        implication=draw(st.sampled_from(["minimum", "product"])),
    )
