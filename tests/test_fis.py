"""MATLAB ``.fis``: write -> read round trips over every shape and method the format has, each
refusal of the writer and of the reader with its message, and the dialect features read.

The round trip is exact: the writer prints every number with ``repr`` (integers without a
decimal point), so the system read back evaluates bit for bit as the one written.
"""

from __future__ import annotations

import re

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from fuzzyslide import InputVariable, MamdaniSystem, OutputVariable
from fuzzyslide.errors import FuzzySlideError, RuleBaseError
from fuzzyslide.fis import FIS_NAME_RULE, dumps_fis, loads_fis
from fuzzyslide.membership import (
    Bell,
    DifferenceOfSigmoids,
    Gaussian,
    MembershipFunction,
    PiShape,
    ProductOfSigmoids,
    Ramp,
    Rectangle,
    Sigmoid,
    Singleton,
    SShape,
    Trapezoid,
    Triangle,
    TwoSidedGaussian,
    ZShape,
)
from tests.strategies import MATLAB_METHODS, MATLAB_SHAPES, matlab_systems

POINTS = np.random.default_rng(7).uniform(-1.2, 1.2, (300, 2))
"""Random points, some outside [-1, 1] (the reader's inputs clip, as the strategy's do)."""


def _same_outputs(a: MamdaniSystem, b: MamdaniSystem) -> None:
    """Every output of ``b`` equals ``a``'s bit for bit (nan where ``a`` gives nan)."""
    points = POINTS[:, : len(a.input_names)]
    for name in a.output_names:
        np.testing.assert_array_equal(a.evaluate(points)[name], b.evaluate(points)[name])


@given(matlab_systems())
@pytest.mark.slow
def test_write_read_gives_the_same_system(system: MamdaniSystem) -> None:
    text = dumps_fis(system)
    back = loads_fis(text, integration="linspace:101")
    _same_outputs(system, back)
    assert dumps_fis(back) == text  # and writing it again gives the same file
    assert back.settings == system.settings


def test_the_strategy_draws_every_shape_and_method() -> None:
    """The round trip covers the format: every MATLAB type and every method has a strategy."""
    from fuzzyslide.fis.sections import _AGG, _AND, _DEFUZZ, _IMP, _OR, _READERS

    read = {type(build([0.1, 0.5, 0.7, 0.9][:n])).__name__ for n, build in _READERS.values()}
    assert set(MATLAB_SHAPES) == read
    tables = {"conjunction": _AND, "disjunction": _OR, "implication": _IMP, "aggregation": _AGG, "defuzzifier": _DEFUZZ}
    assert {role: set(values) for role, values in MATLAB_METHODS.items()} == {
        role: set(table.values()) for role, table in tables.items()
    }


@given(st.data())
def test_each_shape_strategy_draws_its_class(data: st.DataObject) -> None:
    for name, shapes in MATLAB_SHAPES.items():
        assert type(data.draw(shapes)).__name__ == name


def test_ramps_are_written_as_linsmf_and_linzmf() -> None:
    system = MamdaniSystem(
        [InputVariable("x", 0, 1, {"up": Ramp(0.2, 0.8), "down": Ramp(0.9, 0.1)})],
        [OutputVariable("y", 0, 1, {"a": Triangle(0, 0.5, 1)})],
        ["if x is up then y is a", "if x is not down then y is a with 0.5"],
    )
    text = dumps_fis(system)
    assert "MF1='up':'linsmf',[0.2 0.8]" in text and "MF2='down':'linzmf',[0.1 0.9]" in text
    assert "1 0, 1 (1) : 1" not in text and "1, 1 (1) : 1" in text and "-2, 1 (0.5) : 1" in text
    _same_outputs(system, loads_fis(text))


# ---- what the writer refuses, with its message


def _system(**changes: object) -> MamdaniSystem:
    """x (terms a, b, c) -> y (terms a, b); ``changes`` override the terms, rules and options."""
    options: dict[str, object] = {
        "inputs": {"a": Triangle(-1, -0.5, 0), "b": Triangle(-0.5, 0, 0.5), "c": Triangle(0, 0.5, 1)},
        "outputs": {"a": Triangle(-1, -0.5, 0), "b": Triangle(0, 0.5, 1)},
        "rules": ["if x is a then y is a"],
        **changes,
    }
    inputs, outputs, rules = options.pop("inputs"), options.pop("outputs"), options.pop("rules")
    return MamdaniSystem(
        [InputVariable("x", -1, 1, inputs)],  # type: ignore[arg-type]
        [OutputVariable("y", -1, 1, outputs)],  # type: ignore[arg-type]
        rules,  # type: ignore[arg-type]
        **options,  # type: ignore[arg-type]
    )


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"name": "it's"}, f'cannot write .fis: the system name "it\'s" breaks the rule: {FIS_NAME_RULE}'),
        ({"conjunction": "einstein_product"}, "conjunction 'einstein_product' has no MATLAB equivalent"),
        ({"disjunction": "bounded_sum"}, "disjunction 'bounded_sum' has no MATLAB equivalent"),
        ({"implication": "drastic_product"}, "implication 'drastic_product' has no MATLAB equivalent"),
        ({"aggregation": "hamacher_sum"}, "aggregation 'hamacher_sum' has no MATLAB equivalent"),
        ({"defuzzifier": "weighted_average"}, "defuzzifier 'weighted_average' has no MATLAB equivalent"),
        (
            {"outputs": {"a": Triangle(-1, -0.5, 0, height=0.5), "b": Triangle(0, 0.5, 1)}},
            "term 'a' of 'y': heights have no MATLAB equivalent",
        ),
        (
            {"inputs": {"a": Rectangle(-1, 0), "b": Triangle(-1, 0, 1), "c": Triangle(0, 1, 2)}},
            "Rectangle has no MATLAB membership-function type",
        ),
        (
            {"inputs": {"a": Singleton(0.0), "b": Triangle(-1, 0, 1), "c": Triangle(0, 1, 2)}},
            "Singleton has no MATLAB membership-function type",
        ),
        (
            {"rules": ["if not (x is a or x is b) then y is a"]},
            "rule 'if not (x is a or x is b) then y is a': only flat and/or of propositions can be written to .fis",
        ),
        (
            {"rules": ["if (x is a or x is b) and x is c then y is a"]},
            "rule 'if (x is a or x is b) and x is c then y is a': only flat and/or of propositions can be written",
        ),
        (
            {"rules": ["if x is very a then y is a"]},
            "rule 'if x is very a then y is a': hedges other than one 'not' cannot be written to .fis",
        ),
        (
            {"rules": ["if x is not not a then y is a"]},
            "rule 'if x is not not a then y is a': hedges other than one 'not' cannot be written to .fis",
        ),
        (
            {"rules": ["if x is a and x is b then y is a"]},
            "rule 'if x is a and x is b then y is a': an input used twice cannot be written to .fis",
        ),
    ],
)
def test_the_writer_refuses_what_matlab_cannot_express(changes: dict[str, object], message: str) -> None:
    with pytest.raises(FuzzySlideError, match="^" + re.escape(message)):
        dumps_fis(_system(**changes))


@pytest.mark.parametrize("role", ["defuzzifier", "aggregation"])
def test_the_writer_refuses_outputs_with_different_settings(role: str) -> None:
    values = {"defuzzifier": ("centroid", "bisector"), "aggregation": ("maximum", "sum")}[role]
    terms = {"a": Triangle(-1, -0.5, 0), "b": Triangle(0, 0.5, 1)}
    system = MamdaniSystem(
        [InputVariable("x", -1, 1, terms)],
        [
            OutputVariable("y", -1, 1, terms, **{role: values[0]}),
            OutputVariable("w", -1, 1, terms, **{role: values[1]}),
        ],
        ["if x is a then y is a and w is b"],
    )
    expected = f"outputs use different {role}s {sorted(values)}; MATLAB has one per system"
    with pytest.raises(FuzzySlideError, match="^" + re.escape(expected) + "$"):
        dumps_fis(system)
    # one output given the system's setting explicitly is no difference
    same = MamdaniSystem(system.inputs, [system.outputs[0]], ["if x is a then y is a"], **{role: values[0]})
    assert f"'{'centroid' if role == 'defuzzifier' else 'max'}'" in dumps_fis(same)


# ---- what the reader refuses: each with the exact message (source "f.fis"), all at once

BASE = """[System]
Name='base'
Type='mamdani'
NumInputs=2
NumOutputs=1
NumRules=2
AndMethod='min'
OrMethod='max'
ImpMethod='min'
AggMethod='max'
DefuzzMethod='centroid'

[Input1]
Name='x'
Range=[0 1]
NumMFs=2
MF1='lo':'trimf',[-1 0 1]
MF2='hi':'trimf',[0 1 2]

[Input2]
Name='v'
Range=[0 1]
NumMFs=2
MF1='lo':'trimf',[-1 0 1]
MF2='hi':'trimf',[0 1 2]

[Output1]
Name='y'
Range=[0 1]
NumMFs=2
MF1='lo':'trimf',[-1 0 1]
MF2='hi':'trimf',[0 1 2]

[Rules]
1 1, 1 (1) : 1
2 -2, 2 (0.5) : 2
"""
"""Two inputs, one output, two rules (one with a negated input, weighted, OR): valid."""


def test_the_base_file_reads() -> None:
    system = loads_fis(BASE)
    assert [str(r) for r in system.rules] == [
        "if x is lo and v is lo then y is lo",
        "if x is hi or v is not hi then y is hi with 0.5",
    ]


@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        ("[System]\n", "", "f.fis: missing [System] section"),
        (
            "Type='mamdani'\n",
            "Type='mamdani'\n1 1, 1 (1) : 1\n",
            "f.fis: line 4: expected 'Key=value', but found '1 1, 1 (1) : 1' (a rule line, outside [Rules])",
        ),
        ("Type='mamdani'\n", "Type='mamdani'\nnonsense\n", "f.fis: line 4: expected 'Key=value', but found 'nonsense'"),
        (
            "NumMFs=2\nMF1='lo':'trimf',[-1 0 1]\nMF2='hi':'trimf',[0 1 2]\n\n[Input2]",
            "NumMFs='two'\nMF1='lo':'trimf',[-1 0 1]\nMF2='hi':'trimf',[0 1 2]\n\n[Input2]",
            "f.fis: line 16: NumMFs='two', but [Input1] has 2 MF lines",
        ),
        (
            "MF1='lo':'trimf',[-1 0 1]\nMF2='hi':'trimf',[0 1 2]\n\n[Input2]",
            "MF1='lo':trimf,[-1 0 1]\nMF2='hi':'trimf',[0 1 2]\n\n[Input2]",
            "f.fis: line 17: expected MFk='name':'type',[params], but found \"MF1='lo':trimf,[-1 0 1]\"",
        ),
        (
            "MF2='hi':'trimf',[0 1 2]\n\n[Input2]",
            "MF2='hi':'trimf',[0 1 x]\n\n[Input2]",
            "f.fis: line 18: expected numbers in [0 1 x]",
        ),
        (
            "MF2='hi':'trimf',[0 1 2]\n\n[Input2]",
            "MF2='hi':'trimf',[0 1]\n\n[Input2]",
            "f.fis: line 18: trimf expects 3 parameters, but found 2: [0.0, 1.0]",
        ),
        (
            "MF2='hi':'trimf',[0 1 2]\n\n[Input2]",
            "MF2='hi':'trimf',[2 1 0]\n\n[Input2]",
            "f.fis: line 18: hi: Triangle: expected left <= peak, but got left=2.0 > peak=1.0",
        ),
        (
            "MF2='hi':'trimf',[0 1 2]\n\n[Input2]",
            "MF2='lo':'trimf',[0 1 2]\n\n[Input2]",
            "f.fis: line 18: duplicate term 'lo' (also line 17)",
        ),
        (
            "2 -2, 2 (0.5) : 2",
            "1.2.3 -2, 2 (0.5) : 2",
            "f.fis: line 36: rule 2: input 1 ('x') index '1.2.3' is not a number",
        ),
        ("Name='x'\n", "", "f.fis: line 13: [Input1]: missing 'Name'"),
        ("Name='x'\n", "Name='x y'\n", "f.fis: line 14: Name: expected an identifier, but found 'x y'"),
        ("Type='mamdani'", "Type='sugeno'", "f.fis: line 3: only Mamdani systems are supported, but Type is 'sugeno'"),
        (
            "AndMethod='min'",
            "AndMethod='einstein'",
            "f.fis: line 7: AndMethod: expected one of min, prod, but found 'einstein'",
        ),
        ("NumInputs=2\n", "", "f.fis: [System]: missing 'NumInputs' (the file has 2 [InputN] sections)"),
        (
            "NumInputs=2\n",
            "NumInputs=two\n",
            "f.fis: line 4: NumInputs: expected an integer from 0 to 1024 (MAX_FIS_VARIABLES), but found 'two'",
        ),
        ("Name='x'\nRange=[0 1]\n", "Name='x'\n", "f.fis: line 13: [Input1]: missing 'Range'"),
        (
            "Name='x'\nRange=[0 1]\n",
            "Name='x'\nRange=[0 1 2]\n",
            "f.fis: line 15: Range: expected [low high], but found '[0 1 2]'",
        ),
        (
            "Name='x'\nRange=[0 1]\n",
            "Name='x'\nRange=[1 0]\n",
            "f.fis: line 15: Range: expected finite low < high, but found '[1 0]'",
        ),
        (
            "Name='x'\nRange=[0 1]\n",
            "Name='x'\nRange=[0 1e200]\n",
            "f.fis: line 15: Range: expected bounds of magnitude at most 1e+100 (MAX_MAGNITUDE), "
            "but found [0.0, 1e+200]",
        ),
        (
            "NumMFs=2\nMF1='lo':'trimf',[-1 0 1]\nMF2='hi':'trimf',[0 1 2]\n\n[Rules]",
            "NumMFs=2\n\n[Rules]",
            "f.fis: line 27: [Output1] has no MF lines; a variable needs at least one term\n"
            "f.fis: line 30: NumMFs=2, but [Output1] has 0 MF lines",
        ),
        (
            "2 -2, 2 (0.5) : 2",
            "2 -2 2 (0.5) : 2",
            "f.fis: line 36: expected 'i1 i2 ..., o1 ... (weight) : connection', but found '2 -2 2 (0.5) : 2'",
        ),
        (
            "2 -2, 2 (0.5) : 2",
            "2 -2, 3 (0.5) : 2",
            "f.fis: line 36: output 1 ('y') index 3 is out of range (expected 0..2; negated outputs are not supported)",
        ),
        (
            "2 -2, 2 (0.5) : 2",
            "2 -2, -1 (0.5) : 2",
            "f.fis: line 36: output 1 ('y') index -1 is out of range "
            "(expected 0..2; negated outputs are not supported)",
        ),
        ("2 -2, 2 (0.5) : 2", "2 -2, 2 (0.5) : 3", "f.fis: line 36: connection must be 1 (and) or 2 (or), but found 3"),
        (
            "2 -2, 2 (0.5) : 2",
            "0 0, 2 (0.5) : 2",
            "f.fis: line 36: a rule needs at least one input and one output index",
        ),
        (
            "2 -2, 2 (0.5) : 2",
            "2 -2, 0 (0.5) : 2",
            "f.fis: line 36: a rule needs at least one input and one output index",
        ),
        ("2 -2, 2 (0.5) : 2", "2 -2, 2 (2) : 2", "f.fis: line 36: rule weight must be in [0, 1], but got 2.0"),
        ("2 -2, 2 (0.5) : 2", "2 -2, 2 (1e) : 2", "f.fis: line 36: could not convert string to float: '1e'"),
        ("Name='v'", "Name='x'", "f.fis: [Input1]: variable name 'x' is used more than once"),
        ("Name='y'", "Name='x'", "f.fis: [Input1]: variable name 'x' is used more than once"),
    ],
)
def test_the_reader_refuses_with_the_line(old: str, new: str, message: str) -> None:
    assert old in BASE
    with pytest.raises(RuleBaseError) as caught:
        loads_fis(BASE.replace(old, new, 1), source="f.fis")
    assert str(caught.value) == message


def test_an_index_too_long_for_a_float_is_no_term_index() -> None:
    digits = "1" * 400 + ".5"  # the pattern admits digits and points only, but float() overflows to inf
    with pytest.raises(RuleBaseError) as caught:
        loads_fis(BASE.replace("2 -2, 2 (0.5) : 2", f"{digits} -2, 2 (0.5) : 2"), source="f.fis")
    assert str(caught.value) == f"f.fis: line 36: rule 2: input 1 ('x') index {digits} is not a term index"


def test_an_unknown_integration_is_refused_at_no_line() -> None:
    with pytest.raises(RuleBaseError) as caught:
        loads_fis(BASE, source="f.fis", integration="nonsense")
    assert str(caught.value) == "f.fis: integration must be 'exact', 'linspace:N' or 'midpoint:N', but got 'nonsense'"


# ---- dialect features read: MATLAB's parameter orders, and what its files (and Octave's) vary in


@pytest.mark.parametrize(
    ("line", "expected"),
    [
        ("'trimf',[0.1 0.5 0.9]", Triangle(0.1, 0.5, 0.9)),
        ("'trapmf',[0.1 0.3 0.6 0.9]", Trapezoid(0.1, 0.3, 0.6, 0.9)),
        ("'gaussmf',[0.2 0.5]", Gaussian(mean=0.5, sigma=0.2)),  # [sigma c]
        ("'gauss2mf',[0.1 0.3 0.2 0.7]", TwoSidedGaussian(0.3, 0.1, 0.7, 0.2)),  # [sigma1 c1 sigma2 c2]
        ("'gbellmf',[0.2 3 0.5]", Bell(center=0.5, width=0.2, slope=3.0)),  # [a b c]
        ("'sigmf',[8 0.5]", Sigmoid(inflection=0.5, slope=8.0)),  # [a c]
        ("'dsigmf',[8 0.3 5 0.7]", DifferenceOfSigmoids(0.3, 8.0, 0.7, 5.0)),  # [a1 c1 a2 c2]
        ("'psigmf',[8 0.3 -5 0.7]", ProductOfSigmoids(0.3, 8.0, 0.7, -5.0)),
        ("'smf',[0.2 0.8]", SShape(0.2, 0.8)),
        ("'zmf',[0.2 0.8]", ZShape(0.2, 0.8)),
        ("'pimf',[0.1 0.3 0.6 0.9]", PiShape(0.1, 0.3, 0.6, 0.9)),
        ("'linsmf',[0.2 0.8]", Ramp(0.2, 0.8)),  # rising from a to b
        ("'linzmf',[0.2 0.8]", Ramp(0.8, 0.2)),  # falling from a to b
        ("'trimf',[0.1, 0.5, 0.9]", Triangle(0.1, 0.5, 0.9)),  # commas between the parameters
        ("'trimf',[ 0.1  0.5 ,0.9 ]", Triangle(0.1, 0.5, 0.9)),
    ],
)
def test_every_matlab_type_is_read_in_matlab_parameter_order(line: str, expected: MembershipFunction) -> None:
    system = loads_fis(BASE.replace("MF1='lo':'trimf',[-1 0 1]", f"MF1='lo':{line}", 1))
    assert system.inputs[0].terms[0] == ("lo", expected)


def test_matlab_and_octave_variations_are_read() -> None:
    """Comments, a capitalised Type, quoted counts, no NumMFs/NumRules/methods (MATLAB's defaults),
    and integer indices written with a decimal point all read as the plain file does."""
    varied = (
        BASE.replace("Type='mamdani'", "% a comment line\nType='Mamdani'")
        .replace("NumInputs=2", "NumInputs='2'")
        .replace("NumRules=2\n", "")
        .replace("NumMFs=2\n", "")
        .replace("AndMethod='min'\nOrMethod='max'\nImpMethod='min'\nAggMethod='max'\nDefuzzMethod='centroid'\n", "")
        .replace("2 -2, 2 (0.5) : 2", "2.0 -2., 2 (0.5) : 2")
    )
    plain, read = loads_fis(BASE), loads_fis(varied)
    assert read.settings == plain.settings and [str(r) for r in read.rules] == [str(r) for r in plain.rules]
    _same_outputs(plain, read)


@pytest.mark.parametrize(
    ("methods", "expected"),
    [
        (("prod", "probor", "prod", "sum", "bisector"), ("product", "probabilistic_sum", "product", "sum", "bisector")),
        (
            ("min", "max", "min", "probor", "mom"),
            ("minimum", "maximum", "minimum", "probabilistic_sum", "mean_of_maximum"),
        ),
        (("min", "max", "min", "max", "som"), ("minimum", "maximum", "minimum", "maximum", "smallest_of_maximum")),
        (("min", "max", "min", "max", "lom"), ("minimum", "maximum", "minimum", "maximum", "largest_of_maximum")),
    ],
)
def test_every_matlab_method_is_read(methods: tuple[str, ...], expected: tuple[str, ...]) -> None:
    keys = ("AndMethod", "OrMethod", "ImpMethod", "AggMethod", "DefuzzMethod")
    defaults = ("min", "max", "min", "max", "centroid")
    text = BASE
    for key, default, method in zip(keys, defaults, methods, strict=True):
        text = text.replace(f"{key}='{default}'", f"{key}='{method}'")
    roles = ("conjunction", "disjunction", "implication", "aggregation", "defuzzifier")
    assert tuple(loads_fis(text, integration="linspace:101").settings[role] for role in roles) == expected


def test_a_problem_found_when_building_is_placed_at_its_section() -> None:
    text = BASE.replace("AggMethod='max'", "AggMethod='probor'").replace(
        "DefuzzMethod='centroid'", "DefuzzMethod='mom'"
    )
    with pytest.raises(RuleBaseError) as caught:
        loads_fis(text, source="f.fis")  # (exact integration: mom needs max or sum there)
    assert str(caught.value) == (
        "f.fis: [Output1]: output 'y': exact 'mean_of_maximum' is not available with 'probabilistic_sum' "
        "aggregation; use a sampled integration such as 'midpoint:1000'"
    )


def test_a_problem_found_when_building_a_variable_is_reported_at_no_line() -> None:
    """An empty term name passes the MF line's pattern; the variable refuses it (there is no line to name)."""
    with pytest.raises(RuleBaseError) as caught:
        loads_fis(BASE.replace("MF1='lo':'trimf',[-1 0 1]", "MF1='':'trimf',[-1 0 1]", 1), source="f.fis")
    assert str(caught.value) == "f.fis: variable 'x': a term name must be a non-empty string, but got ''"
