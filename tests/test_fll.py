"""fuzzylite FLL: write -> read round trips over every shape, operator, defuzzifier and hedge the
format has, each refusal of the writer and of the reader with its message, and the dialect
features read.

The round trip is exact: the writer prints every number with ``repr``, so the system read
back evaluates bit for bit as the one written.
"""

from __future__ import annotations

import re

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from fuzzyslide import InputVariable, MamdaniSystem, OutputVariable
from fuzzyslide.errors import FuzzySlideError, RuleBaseError
from fuzzyslide.fll import FLL_NAME_RULE, FLL_TEXT_RULE, dumps_fll, loads_fll
from fuzzyslide.membership import (
    Bell,
    Concave,
    Cosine,
    DifferenceOfSigmoids,
    Gaussian,
    MembershipFunction,
    PiecewiseLinear,
    PiShape,
    ProductOfSigmoids,
    Ramp,
    Rectangle,
    Sigmoid,
    Singleton,
    Spike,
    SShape,
    Trapezoid,
    Triangle,
    TwoSidedGaussian,
    ZShape,
)
from tests.strategies import FLL_SHAPES, fll_systems

POINTS = np.random.default_rng(11).uniform(-1.2, 1.2, (300, 2))
"""Random points, some outside [-1, 1]: clipped or not as each input's lock-range says."""


def _same_outputs(a: MamdaniSystem, b: MamdaniSystem) -> None:
    """Every output of ``b`` equals ``a``'s bit for bit (nan where ``a`` gives nan)."""
    points = POINTS[:, : len(a.input_names)]
    for name in a.output_names:
        np.testing.assert_array_equal(a.evaluate(points)[name], b.evaluate(points)[name])


@given(fll_systems())
@pytest.mark.slow
def test_write_read_gives_the_same_system(system: MamdaniSystem) -> None:
    text = dumps_fll(system)
    back = loads_fll(text, integration=str(system.integration))
    _same_outputs(system, back)
    assert dumps_fll(back) == text  # and writing it again gives the same file
    assert [(v.out_of_range, v.terms) for v in back.inputs] == [(v.out_of_range, v.terms) for v in system.inputs]


def test_the_strategy_draws_every_shape() -> None:
    """The round trip covers the format: every FLL class (and Discrete) has a strategy."""
    from fuzzyslide.fll.sections import _TERMS

    assert set(FLL_SHAPES) == {cls.__name__ for cls, _ in _TERMS.values()} | {"PiecewiseLinear"}


@given(st.data())
@pytest.mark.slow
def test_each_shape_strategy_draws_its_class(data: st.DataObject) -> None:
    for name, shapes in FLL_SHAPES.items():
        assert type(data.draw(shapes)).__name__ == name


# ---- what the reader refuses: each with the exact message (source "f.fll")

BASE = """Engine: base
  description: a base
InputVariable: x
  enabled: true
  range: 0.000 1.000
  lock-range: false
  term: lo Triangle -1 0 1
  term: hi Triangle 0 1 2
InputVariable: v
  range: 0 1
  term: lo Triangle -1 0 1
  term: hi Triangle 0 1 2
OutputVariable: y
  enabled: true
  range: 0 1
  lock-range: false
  aggregation: Maximum
  defuzzifier: Centroid 100
  default: nan
  lock-previous: false
  term: lo Triangle -1 0 1
  term: hi Triangle 0 1 2
RuleBlock: rules
  enabled: true
  conjunction: Minimum
  disjunction: Maximum
  implication: Minimum
  activation: General
  rule: if x is lo and v is lo then y is lo
  rule: if x is hi or v is not hi then y is hi with 0.5
"""
"""Two inputs, one output, two rules (one with a negated input, weighted, OR): valid."""


def test_the_base_file_reads() -> None:
    system = loads_fll(BASE)
    assert [str(r) for r in system.rules] == [
        "if x is lo and v is lo then y is lo",
        "if x is hi or v is not hi then y is hi with 0.5",
    ]
    assert (system.name, system.description, system.inputs[0].out_of_range) == ("base", "a base", "none")


@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        (
            "RuleBlock: rules\n",
            "",
            "f.fll: line 24: OutputVariable 'y' has no keys conjunction, disjunction, implication, activation, "
            "rule (2 lines): these 6 lines, to line 29, are those of a RuleBlock; is the 'RuleBlock:' line missing "
            "before line 24?",
        ),
        (
            "  term: hi Triangle 0 1 2\nInputVariable: v",
            "  term: hi\nInputVariable: v",
            "f.fll: line 8: expected 'term: NAME Class parameters...', but found 'hi'",
        ),
        (
            "  term: hi Triangle 0 1 2\nInputVariable: v",
            "  term: hi Triangle 0 1 x\nInputVariable: v",
            "f.fll: line 8: term 'hi': expected numbers after 'Triangle', but found '0 1 x'",
        ),
        (
            "  term: hi Triangle 0 1 2\nInputVariable: v",
            "  term: hi Triangle 2 1 0\nInputVariable: v",
            "f.fll: line 8: term 'hi': Triangle: expected left <= peak, but got left=2.0 > peak=1.0",
        ),
        (
            "  term: hi Triangle 0 1 2\nInputVariable: v",
            "  term: hi Triangle 0 1\nInputVariable: v",
            "f.fll: line 8: term 'hi': Triangle expects 3 parameters (left, peak, right) and an optional height, "
            "but found 2",
        ),
        (
            "  term: hi Triangle 0 1 2\nInputVariable: v",
            "  term: hi Arc 0 1\nInputVariable: v",
            "f.fll: line 8: term 'hi': unknown term class 'Arc'; expected one of: Bell, Concave, Cosine, Discrete, "
            "Gaussian, GaussianProduct, PiShape, Ramp, Rectangle, SShape, Sigmoid, SigmoidDifference, "
            "SigmoidProduct, Spike, Trapezoid, Triangle, ZShape",
        ),
        (
            "  term: hi Triangle 0 1 2\nInputVariable: v",
            "  term: hi Discrete 0 1 0.5\nInputVariable: v",
            "f.fll: line 8: term 'hi': PiecewiseLinear: expected at least 2 points, but got 1",
        ),
        (
            "  term: hi Triangle 0 1 2\nInputVariable: v",
            "  term: hi Discrete 0 0 1 2\nInputVariable: v",
            "f.fll: line 8: term 'hi': PiecewiseLinear: points[1].y must be in [0, 1], but got 2.0",
        ),
        (
            "  lock-range: false\n  term: lo",
            "  lock-range: false\n  garbage\n  term: lo",
            "f.fll: line 7: expected 'key: value', but found 'garbage'",
        ),
        (
            "Engine: base\n",
            "description: early\nEngine: base\n",
            "f.fll: line 1: 'description' outside a section (Engine, InputVariable, ...)",
        ),
        (
            "  enabled: true\n  range: 0.000",
            "  enabled: false\n  range: 0.000",
            "f.fll: line 4: InputVariable 'x' is disabled; fuzzyslide imports enabled parts only",
        ),
        (
            "  enabled: true\n  range: 0.000",
            "  enabled: yes\n  range: 0.000",
            "f.fll: line 4: enabled: expected true or false, but found 'yes'",
        ),
        (
            "  range: 0 1\n  term: lo Triangle -1 0 1\n  term: hi Triangle 0 1 2\nOutputVariable",
            "  range: 0 1\nOutputVariable",
            "f.fll: line 9: InputVariable 'v' has no term: lines; a variable needs at least one",
        ),
        (
            "  range: 0.000 1.000",
            "  range: 0 one",
            "f.fll: line 5: InputVariable 'x': expected 'range: low high', but found '0 one'",
        ),
        ("  range: 0.000 1.000\n", "", "f.fll: line 3: InputVariable 'x': expected 'range: low high', but found ''"),
        (
            "  range: 0.000 1.000",
            "  range: 1 0",
            "f.fll: line 5: InputVariable 'x': expected 'range: low high', finite with low < high, but found '1 0'",
        ),
        (
            "  range: 0.000 1.000",
            "  range: 0 1e200",
            "f.fll: line 5: InputVariable 'x': range: expected bounds of magnitude at most 1e+100 (MAX_MAGNITUDE), "
            "but found [0.0, 1e+200]",
        ),
        ("  default: nan", "  default: none", "f.fll: line 19: default: expected a number or nan, but found 'none'"),
        (
            "  default: nan",
            "  default: -inf",
            "f.fll: line 19: default: expected a finite number or nan, but found '-inf'",
        ),
        (
            "  defuzzifier: Centroid 100",
            "  defuzzifier: Smallest",
            "f.fll: line 18: unknown defuzzifier 'Smallest'; expected one of: Centroid, Bisector, MeanOfMaximum, "
            "SmallestOfMaximum, LargestOfMaximum, WeightedAverage",
        ),
        (
            "  aggregation: Maximum",
            "  aggregation: Minimum",
            "f.fll: line 17: unknown aggregation 'Minimum'; expected one of: Maximum, AlgebraicSum, BoundedSum, "
            "DrasticSum, EinsteinSum, HamacherSum, NilpotentMaximum, UnboundedSum",
        ),
        (
            "  activation: General",
            "  activation: Highest 2",
            "f.fll: line 28: activation: expected General, but found 'Highest 2'",
        ),
        (
            "  conjunction: Minimum",
            "  conjunction: Maximum",
            "f.fll: line 25: conjunction: unknown t-norm 'Maximum'; expected one of: Minimum, AlgebraicProduct, "
            "BoundedDifference, DrasticProduct, EinsteinProduct, HamacherProduct, NilpotentMinimum",
        ),
        (
            "  implication: Minimum",
            "  implication: Nonsense",
            "f.fll: line 27: implication: unknown implication 'Nonsense'; expected one of: Minimum, "
            "AlgebraicProduct, BoundedDifference, DrasticProduct, EinsteinProduct, HamacherProduct, "
            "NilpotentMinimum",
        ),
        (
            "  lock-previous: false",
            "  lock-previous: true",
            "f.fll: line 20: lock-previous: true (keep the previous output where no rule fires) is not supported; "
            "fuzzyslide gives the default value there",
        ),
        (
            "  rule: if x is lo and v is lo then y is lo",
            "  rule: if x lo then y is lo",
            "f.fll: line 29: in rule 'if x lo then y is lo': expected 'is', but found 'lo' at column 6",
        ),
        (
            "  rule: if x is lo and v is lo then y is lo",
            "  rule: if x is lo and v is lo then y is very lo",
            "f.fll: line 29: in rule 'if x is lo and v is lo then y is very lo': hedges on a consequent ('y is "
            "very lo') are not supported",
        ),
        (
            "  aggregation: Maximum\n  defuzzifier: Centroid 100",
            "  aggregation: AlgebraicSum\n  defuzzifier: MeanOfMaximum",
            "f.fll: line 13: output 'y': exact 'mean_of_maximum' is not available with 'probabilistic_sum' "
            "aggregation; use a sampled integration such as 'midpoint:1000'",
        ),
        (
            "  lock-range: false\n  term: lo",
            "  lock-rnage: true\n  term: lo",
            "f.fll: line 6: 'lock-rnage' is not a key of InputVariable (expected one of: description, enabled, "
            "range, lock-range, term)",
        ),
    ],
)
def test_the_reader_refuses_with_the_line(old: str, new: str, message: str) -> None:
    assert old in BASE
    with pytest.raises(RuleBaseError) as caught:
        loads_fll(BASE.replace(old, new, 1), source="f.fll")
    assert str(caught.value) == message


def test_a_rule_block_without_rules_is_placed_at_its_header() -> None:
    text = BASE.replace(
        "  rule: if x is lo and v is lo then y is lo\n  rule: if x is hi or v is not hi then y is hi with 0.5\n", ""
    )
    with pytest.raises(RuleBaseError) as caught:
        loads_fll(text, source="f.fll")
    assert str(caught.value) == "f.fll: line 23: a system needs at least one rule, but its RuleBlock has no rule: lines"


# ---- dialect features read: fuzzylite's parameter orders, heights, comments, defaults


@pytest.mark.parametrize(
    ("term", "expected"),
    [
        ("Triangle 0.1 0.5 0.9", Triangle(0.1, 0.5, 0.9)),
        ("Trapezoid 0.1 0.3 0.6 0.9", Trapezoid(0.1, 0.3, 0.6, 0.9)),
        ("Gaussian 0.5 0.2", Gaussian(mean=0.5, sigma=0.2)),  # mean, standard deviation
        ("GaussianProduct 0.3 0.1 0.7 0.2", TwoSidedGaussian(0.3, 0.1, 0.7, 0.2)),
        ("Bell 0.5 0.2 3", Bell(center=0.5, width=0.2, slope=3.0)),  # center, width, slope
        ("Sigmoid 0.5 8", Sigmoid(inflection=0.5, slope=8.0)),  # inflection, slope
        ("SigmoidDifference 0.3 8 5 0.7", DifferenceOfSigmoids(0.3, 8.0, 0.7, 5.0)),  # left, rising, falling, right
        ("SigmoidProduct 0.3 8 -5 0.7", ProductOfSigmoids(0.3, 8.0, 0.7, -5.0)),
        ("SShape 0.2 0.8", SShape(0.2, 0.8)),
        ("ZShape 0.2 0.8", ZShape(0.2, 0.8)),
        ("PiShape 0.1 0.3 0.6 0.9", PiShape(0.1, 0.3, 0.6, 0.9)),
        ("Ramp 0.8 0.2", Ramp(0.8, 0.2)),  # start, end: falling
        ("Rectangle 0.2 0.8", Rectangle(0.2, 0.8)),
        ("Spike 0.5 0.4", Spike(0.5, 0.4)),  # center, width
        ("Cosine 0.5 0.4", Cosine(0.5, 0.4)),
        ("Concave 0.5 0.8", Concave(0.5, 0.8)),  # inflection, end
        ("Discrete 0 0 0.5 1 1 0", PiecewiseLinear(((0.0, 0.0), (0.5, 1.0), (1.0, 0.0)))),  # x y pairs
        ("Triangle 0.1 0.5 0.9 0.75", Triangle(0.1, 0.5, 0.9, height=0.75)),  # a last number: the height
        ("Discrete 0 0 0.5 1 1 0 0.5", PiecewiseLinear(((0.0, 0.0), (0.5, 1.0), (1.0, 0.0)), height=0.5)),
    ],
)
def test_every_fuzzylite_class_is_read_in_fuzzylite_parameter_order(term: str, expected: MembershipFunction) -> None:
    system = loads_fll(BASE.replace("  term: lo Triangle -1 0 1", f"  term: lo {term}", 1))
    assert system.inputs[0].terms[0] == ("lo", expected)


def test_fuzzylite_variations_are_read() -> None:
    """Comments (whole line and trailing), blank lines, a defuzzifier's resolution, keys left to their
    defaults (enabled, lock-range, aggregation, defuzzifier, default, activation, operators) read as
    the plain file does; lock-range: true clips the input."""
    varied = (
        BASE.replace("Engine: base\n", "# fuzzylite 6\n\nEngine: base  # the engine\n")
        .replace("  defuzzifier: Centroid 100\n", "  defuzzifier: Centroid 500\n")
        .replace("  aggregation: Maximum\n", "")
        .replace("  activation: General\n", "")
        .replace("  conjunction: Minimum\n  disjunction: Maximum\n", "  disjunction: none\n")
    )
    plain, read = loads_fll(BASE), loads_fll(varied)
    assert read.settings == plain.settings and [str(r) for r in read.rules] == [str(r) for r in plain.rules]
    _same_outputs(plain, read)
    locked = loads_fll(BASE.replace("  lock-range: false\n  term: lo", "  lock-range: true\n  term: lo", 1))
    assert locked.inputs[0].out_of_range == "clip"


# ---- what the writer refuses, with its message


def _system(**changes: object) -> MamdaniSystem:
    """x (terms a, b) -> y (terms a, b); ``changes`` override the terms, input and output options, rules, options."""
    options: dict[str, object] = {
        "inputs": {"a": Triangle(-1, -0.5, 0), "b": Triangle(0, 0.5, 1)},
        "outputs": {"a": Triangle(-1, -0.5, 0), "b": Triangle(0, 0.5, 1)},
        "rules": ["if x is a then y is a"],
        "input_options": {},
        "output_options": {},
        **changes,
    }
    inputs, outputs, rules = options.pop("inputs"), options.pop("outputs"), options.pop("rules")
    input_options, output_options = options.pop("input_options"), options.pop("output_options")
    return MamdaniSystem(
        [InputVariable("x", -1, 1, inputs, **input_options)],  # type: ignore[arg-type]
        [OutputVariable("y", -1, 1, outputs, **output_options)],  # type: ignore[arg-type]
        rules,  # type: ignore[arg-type]
        **options,  # type: ignore[arg-type]
    )


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"name": "a#b"}, f"cannot write FLL: the engine name 'a#b' breaks the rule: {FLL_TEXT_RULE}"),
        ({"description": " padded"}, f"cannot write FLL: the description ' padded' breaks the rule: {FLL_TEXT_RULE}"),
        (
            {"inputs": {"a#1": Triangle(-1, -0.5, 0), "a": Triangle(0, 0.5, 1)}},
            f"cannot write FLL: the term of 'x' 'a#1' contains '#'; {FLL_NAME_RULE}",
        ),
        (
            {"inputs": {"if": Triangle(-1, -0.5, 0), "a": Triangle(0, 0.5, 1)}},
            f"cannot write FLL: the term of 'x' 'if' is a keyword; {FLL_NAME_RULE}",
        ),
        (
            {"inputs": {"a": Singleton(0.0), "b": Triangle(0, 0.5, 1)}},
            "term 'a': Singleton has no fuzzylite equivalent",
        ),
        ({"input_options": {"out_of_range": "raise"}}, "input 'x': out_of_range 'raise' has no fuzzylite equivalent"),
    ],
)
def test_the_writer_refuses_what_fuzzylite_cannot_express(changes: dict[str, object], message: str) -> None:
    with pytest.raises(FuzzySlideError, match="^" + re.escape(message)):
        dumps_fll(_system(**changes))


@pytest.mark.parametrize(
    ("family", "role", "message"),
    [
        ("t-norm", "conjunction", "conjunction 'custom' has no fuzzylite equivalent"),
        ("s-norm", "disjunction", "disjunction 'custom' has no fuzzylite equivalent"),
        ("implication", "implication", "implication 'custom' has no fuzzylite equivalent"),
        ("aggregation", "aggregation", "output 'y': 'custom' / 'centroid' have no fuzzylite equivalent"),
    ],
)
def test_the_writer_refuses_a_user_operator(
    monkeypatch: pytest.MonkeyPatch, family: str, role: str, message: str
) -> None:
    """fuzzylite names only its own operators: one registered by the user has no FLL name."""
    from fuzzyslide import norms

    registry = {"t-norm": norms.T_NORMS, "s-norm": norms.S_NORMS}.get(family) or getattr(norms, family.upper() + "S")
    monkeypatch.setitem(registry, "custom", norms.Operator("custom", np.minimum, 1.0))  # (restored after the test)
    system = _system(**{role: "custom", "integration": "midpoint:100"})
    with pytest.raises(FuzzySlideError, match="^" + re.escape(message) + "$"):
        dumps_fll(system)


def test_the_writer_refuses_a_user_defuzzifier(monkeypatch: pytest.MonkeyPatch) -> None:
    from fuzzyslide import defuzzify

    class Middle(defuzzify.MeanOfMaximum):
        key = "middle"

    monkeypatch.setitem(defuzzify.DEFUZZIFIERS, "middle", Middle())
    system = _system(output_options={"defuzzifier": "middle"}, integration="midpoint:100")
    with pytest.raises(FuzzySlideError, match="^" + re.escape("output 'y': 'maximum' / 'middle' have no fuzzylite")):
        dumps_fll(system)
