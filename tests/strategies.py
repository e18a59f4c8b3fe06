"""Hypothesis strategies for fuzzyslide objects."""

from __future__ import annotations

from collections.abc import Callable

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


Terms = dict[str, MembershipFunction]


def _rule_table(
    draw: st.DrawFn,
    max_terms: int,
    input_terms: st.SearchStrategy[MembershipFunction],
    rule: Callable[[str, str, str], str],
    *,
    extra: Callable[[list[str]], list[str]] = lambda out: [],
) -> tuple[Terms, Terms, Terms, list[str]]:
    """Input terms A0.. and B0.. (2 to ``max_terms`` each), output terms C0.. (2 to 5), and a
    random subset of the A x B table as rules (``rule(a, b, c)`` writes one), never empty."""
    n_in = draw(st.integers(2, max_terms))
    n_out = draw(st.integers(2, 5))
    in_terms = {f"A{i}": draw(input_terms) for i in range(n_in)}
    in_terms2 = {f"B{i}": draw(input_terms) for i in range(n_in)}
    out_terms: Terms = {f"C{i}": draw(piecewise_terms()) for i in range(n_out)}
    rules = []
    for a in in_terms:
        for b in in_terms2:
            if draw(st.booleans()):
                rules.append(rule(a, b, draw(st.sampled_from(sorted(out_terms)))))
    rules += extra(sorted(out_terms))
    if not rules:
        rules.append(f"if x is A0 and y is B0 then z is {sorted(out_terms)[0]}")
    return in_terms, in_terms2, out_terms, rules


@st.composite
def two_input_systems(
    draw: st.DrawFn,
    *,
    implication: str | None = None,
    aggregation: str | None = None,
    defuzzifier: str = "centroid",
) -> MamdaniSystem:
    """Random two-input, one-output systems with piecewise-linear terms on [-1, 1]."""
    in_terms, in_terms2, out_terms, rules = _rule_table(
        draw,
        4,
        piecewise_terms(),
        lambda a, b, c: f"if x is {a} {draw(st.sampled_from(['and', 'or']))} y is {b} then z is {c}",
    )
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
    in_terms, in_terms2, out_terms, rules = _rule_table(
        draw,
        5,
        strict_triangles(),
        lambda a, b, c: (
            f"if x is {a} and y is {b} then z is {c}{draw(st.sampled_from(['', ' with 0.5', ' with 0.9']))}"
        ),
        extra=lambda out: [f"if y is B0 then z is {out[-1]}"] if draw(st.booleans()) else [],
    )
    return MamdaniSystem(
        [InputVariable("x", -1, 1, in_terms), InputVariable("y", -1, 1, in_terms2)],
        [OutputVariable("z", -1, 1, out_terms, default=draw(st.sampled_from([float("nan"), 0.0])))],
        rules,
        conjunction=draw(st.sampled_from(["minimum", "product"])),
        implication=draw(st.sampled_from(["minimum", "product"])),
    )
