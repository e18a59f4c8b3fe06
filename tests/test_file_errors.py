"""Issue 13, messages and silent acceptance in files: what a malformed file says, and what is no longer read silently.

Each case goes through the command line, as a user meets it: exit status 2, one message on
stderr naming the file and the line (``.fll``, ``.fis``, CSV) or key path (``.toml``, JSON) of
every problem, all of a file's problems at once, none that only repeats another, and no
traceback.  The cases:

* text that is not UTF-8 names the line, column and byte; a UTF-8 byte order mark is read;
* every stage of a file reports its problems (a wrong ``schema_version`` does not hide a
  misspelt operator), rules with their key path or line; a broken variable is reported once,
  not again by every rule that uses it;
* refused instead of read silently: a rule table crossing an input with itself, ``.fis``
  counts that disagree with the file, ``.fis`` rule indices that are not integers (hedges
  encoded in the decimals), a CSV column given twice, ``compile --breakpoints-*`` outside
  the input's range or not increasing, JSON ``null`` (and booleans, strings) and empty CSV
  cells in lookups.
"""

from __future__ import annotations

import codecs
import json
import re
from pathlib import Path

import numpy as np
import pytest

from fuzzyslide.cli import main
from fuzzyslide.errors import ParameterError, RuleBaseError
from fuzzyslide.fll import loads_fll
from fuzzyslide.lookup import LookupTable, compile_lookup, read_lookup, write_lookup
from fuzzyslide.paper import paper_system
from fuzzyslide.rulebase import loads
from fuzzyslide.rules import RuleTable

ROOT = Path(__file__).resolve().parents[1]
TABLE1 = ROOT / "rulebases" / "hdfsmc-table1.toml"
TIPPER = Path(__file__).parent / "data" / "tipper.fis"

PD = """schema_version = 1
name = "pd"

[operators]
conjunction = "minimum"

[[inputs]]
name = "e"
range = [-1.0, 1.0]
terms = [
    { name = "N", shape = "triangle", parameters = [-2.0, -1.0, 1.0] },
    { name = "P", shape = "triangle", parameters = [-1.0, 1.0, 2.0] },
]

[[inputs]]
name = "de"
range = [-1.0, 1.0]
terms = [
    { name = "N", shape = "triangle", parameters = [-2.0, -1.0, 1.0] },
    { name = "P", shape = "triangle", parameters = [-1.0, 1.0, 2.0] },
]

[[outputs]]
name = "u"
range = [-1.0, 1.0]
terms = [
    { name = "N", shape = "triangle", parameters = [-2.0, -1.0, 0.0] },
    { name = "Z", shape = "triangle", parameters = [-1.0, 0.0, 1.0] },
    { name = "P", shape = "triangle", parameters = [0.0, 1.0, 2.0] },
]

[[tables]]
rows = "e"
columns = "de"
output = "u"
row_labels = ["N", "P"]
column_labels = ["N", "P"]
cells = [["N", "Z"], ["Z", "P"]]

[rules]
statements = [
    "if e is N then u is N",
    "if de is P then u is P",
]
"""
"""A valid two-input rule base: a 2 x 2 table and two statements."""

PD_FLL = """Engine: pd
InputVariable: e
  enabled: true
  range: -1 1
  lock-range: true
  term: N Triangle -2 -1 1
  term: P Triangle -1 1 2
InputVariable: de
  enabled: true
  range: -1 1
  lock-range: true
  term: N Triangle -2 -1 1
  term: P Triangle -1 1 2
OutputVariable: u
  enabled: true
  range: -1 1
  lock-range: false
  aggregation: Maximum
  defuzzifier: Centroid 100
  default: nan
  lock-previous: false
  term: N Triangle -2 -1 0
  term: Z Triangle -1 0 1
  term: P Triangle 0 1 2
RuleBlock: rules
  enabled: true
  conjunction: Minimum
  disjunction: Maximum
  implication: Minimum
  activation: General
  rule: if e is N and de is N then u is N
  rule: if e is P and de is P then u is P
  rule: if e is N and de is P then u is Z
"""
"""The same kind of system in fuzzylite's language (rules on lines 31-33)."""


def _write(folder: Path, name: str, content: str | bytes) -> Path:
    path = folder / name
    if isinstance(content, bytes):
        path.write_bytes(content)
    else:
        path.write_text(content, encoding="utf-8")
    return path


def _fails(capsys: pytest.CaptureFixture[str], argv: list[str], *named: str) -> list[str]:
    """``main(argv)`` exits 2 with a message naming each of ``named`` and no traceback; the message's lines."""
    status = main(argv)
    captured = capsys.readouterr()
    err = captured.err
    assert status == 2, (status, err, captured.out)
    assert "Traceback" not in err
    assert err.startswith(f"fuzzyslide {argv[0]}: error: "), err
    for text in named:
        assert text in err, (text, err)
    return err.splitlines()


def _line_of(text: str, fragment: str) -> int:
    """The 1-based number of the first line of ``text`` containing ``fragment``."""
    return next(k for k, line in enumerate(text.splitlines(), start=1) if fragment in line)


# --------------------------------------------------------------------------------------
# Encoding: not UTF-8 names the place; a byte order mark is read
# --------------------------------------------------------------------------------------


def _points(tmp_path: Path) -> str:
    return _write(tmp_path, "points.csv", "s,ds\n0,0\n0.5,-0.25\n").read_text()


def _encoded_files(tmp_path: Path) -> dict[str, tuple[str, list[str]]]:
    """``suffix: (text, argv with {} for the file)`` of a valid file of each kind read from disk."""
    lookup = compile_lookup(paper_system(), grid=3)
    return {
        "toml": (TABLE1.read_text(encoding="utf-8"), ["show", "{}"]),
        "fll": (PD_FLL, ["show", "{}"]),
        "fis": (TIPPER.read_text(encoding="utf-8"), ["show", "{}"]),
        "csv": (lookup.to_csv(), ["eval", "{}", "--input", "s=0.2", "--input", "ds=0.1"]),
        "json": (lookup.to_json(), ["eval", "{}", "--input", "s=0.2", "--input", "ds=0.1"]),
        "points": (_points(tmp_path), ["eval", str(TABLE1), "--csv", "{}"]),
    }


KINDS = ["toml", "fll", "fis", "csv", "json", "points"]


def _argv(template: list[str], path: Path) -> list[str]:
    return [str(path) if item == "{}" else item for item in template]


@pytest.mark.parametrize("kind", KINDS)
def test_text_that_is_not_utf8_names_the_line_column_and_byte(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], kind: str
) -> None:
    text, template = _encoded_files(tmp_path)[kind]
    lines = text.encode("utf-8").split(b"\n")
    target = 2 if kind != "json" else 1  # the second line (JSON: the first, "{" alone on its line)
    lines[target - 1] += b" \xe9"  # Latin-1 "e acute" appended: not UTF-8
    offset = sum(len(line) + 1 for line in lines[: target - 1]) + len(lines[target - 1]) - 1
    column = len(lines[target - 1].decode("utf-8", errors="replace"))
    path = _write(tmp_path, f"latin1.{'csv' if kind == 'points' else kind}", b"\n".join(lines))
    messages = _fails(
        capsys,
        _argv(template, path),
        str(path),
        f"line {target}, column {column} (byte {offset})",
        "not UTF-8 text: byte 0xe9 cannot be decoded",
    )
    assert len(messages) == 1


@pytest.mark.parametrize("kind", KINDS)
def test_a_utf8_byte_order_mark_is_read(tmp_path: Path, capsys: pytest.CaptureFixture[str], kind: str) -> None:
    text, template = _encoded_files(tmp_path)[kind]
    suffix = "csv" if kind == "points" else kind
    plain = _write(tmp_path, f"plain.{suffix}", text)
    marked = _write(tmp_path, f"marked.{suffix}", codecs.BOM_UTF8 + text.encode("utf-8"))
    assert main(_argv(template, plain)) == 0
    expected = capsys.readouterr().out
    assert main(_argv(template, marked)) == 0
    captured = capsys.readouterr()
    assert captured.err == ""
    assert captured.out == expected.replace(str(plain), str(marked))


# --------------------------------------------------------------------------------------
# All problems at once, across stages, each with its key path or line
# --------------------------------------------------------------------------------------


def test_a_wrong_schema_version_does_not_hide_the_other_stages(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    text = (
        PD.replace("schema_version = 1", "schema_version = 2")
        .replace('conjunction = "minimum"', 'conjunction = "minimun"\ndefuzzifier = "cog"')
        .replace('cells = [["N", "Z"], ["Z", "P"]]', 'cells = [["N", "Z"], ["Z", "Q"]]')
        .replace('"if de is P then u is P"', '"if de is X then u is P", "if e is N then u is very P"')
    )
    path = _write(tmp_path, "all.toml", text)
    messages = _fails(
        capsys,
        ["show", str(path)],
        f"{path}: schema_version: expected 1, but found 2",
        f"{path}: operators.conjunction: unknown t-norm 'minimun'",
        f"{path}: operators.defuzzifier: unknown defuzzifier 'cog'",
        f"{path}: tables[0].cells[1][1]: 'Q' is not a term of output 'u'",
        f"{path}: rules.statements[1]: in rule 'if de is X then u is P': variable 'de' has no term 'X'",
        f"{path}: rules.statements[2]: in rule 'if e is N then u is very P': hedges on a consequent",
    )
    assert len(messages) == 6


def test_toml_rule_problems_carry_their_key_path(tmp_path: Path) -> None:
    text = PD.replace('"if de is P then u is P"', '"if de is P then u is P", "if x is N then e is N"')
    with pytest.raises(RuleBaseError) as caught:
        loads(text.replace('output = "u"', 'output = "e"'), source="pd.toml")
    assert caught.value.problems == [
        ("tables[0].output", "'e' is an input variable; outputs: u"),
        (
            "rules.statements[2]",
            "in rule 'if x is N then e is N': 'x' in the condition is not a variable of this file; inputs are: e, de",
        ),
        (
            "rules.statements[2]",
            "in rule 'if x is N then e is N': 'e' after 'then' is an input variable, not an output; outputs are: u",
        ),
    ]


def test_toml_variable_problems_are_all_reported(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    text = (
        PD.replace('name = "de"\nrange = [-1.0, 1.0]', 'name = "e"\nrange = [-1.0, inf]\nout_of_range = "clamp"')
        .replace('{ name = "Z", shape', '{ name = "N", shape')
        .replace('name = "u"\nrange = [-1.0, 1.0]', 'name = "u"\nrange = [-1.0, 1.0]\naggregation = "mean"')
    )
    path = _write(tmp_path, "vars.toml", text)
    _fails(
        capsys,
        ["show", str(path)],
        "inputs[1].name: variable name 'e' is used more than once (also inputs[0])",
        "inputs[1].range: expected finite numbers [low, high], but found [-1.0, inf]",
        "inputs[1].out_of_range: expected one of: clip, raise, none, but found 'clamp'",
        "outputs[0].terms[1].name: duplicate term 'N' (also terms[0])",
        "outputs[0].aggregation: unknown aggregation 'mean'",
    )


def test_toml_table_weights_are_numbers_in_0_1(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    cells = 'cells = [["N", "Z"], ["Z", "P"]]'
    path = _write(tmp_path, "weights.toml", PD.replace(cells, cells + '\nweights = [[1.0, "0.5"], [2.0, nan]]'))
    messages = _fails(
        capsys,
        ["show", str(path)],
        f"{path}: tables[0].weights[0][1]: expected a rule weight, a number in [0, 1], but found '0.5'",
        f"{path}: tables[0].weights[1][0]: expected a rule weight, a number in [0, 1], but found 2.0",
        f"{path}: tables[0].weights[1][1]: expected a rule weight, a number in [0, 1], but found nan",
    )
    assert len(messages) == 3
    system = loads(PD.replace(cells, cells + "\nweights = [[1.0, 0.5], [0.25, 1]]"))
    assert [rule.weight for rule in system.rule_tables[0].rules()] == [1.0, 0.5, 0.25, 1.0]


def test_an_infinite_output_default_is_refused(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    toml = _write(tmp_path, "inf.toml", PD.replace('name = "u"\n', 'name = "u"\ndefault = inf\n'))
    _fails(capsys, ["show", str(toml)], f"{toml}: outputs[0].default: expected a finite number or nan, but found inf")
    fll = _write(tmp_path, "inf.fll", PD_FLL.replace("default: nan", "default: -inf"))
    _fails(capsys, ["show", str(fll)], f"{fll}: line 20: default: expected a finite number or nan, but found '-inf'")


def test_fll_problems_of_every_stage_with_their_lines(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    text = (
        PD_FLL.replace("lock-range: true", "lock-rnage: true", 1)
        .replace("lock-range: true", "lock-range: yes", 1)
        .replace("conjunction: Minimum", "conjunction: Maximum")
        .replace("rule: if e is P and de is P then u is P", "rule: if e is P and de is Q then u is P")
        .replace("lock-previous: false", "lock-previous: true")
    )
    path = _write(tmp_path, "all.fll", text)
    messages = _fails(
        capsys,
        ["show", str(path)],
        f"{path}: line 5: 'lock-rnage' is not a key of InputVariable",
        f"{path}: line 11: lock-range: expected true or false, but found 'yes'",
        f"{path}: line 21: lock-previous: true (keep the previous output where no rule fires) is not supported",
        f"{path}: line 27: conjunction: unknown t-norm 'Maximum'",
        f"{path}: line 32: in rule 'if e is P and de is Q then u is P': variable 'de' has no term 'Q'",
    )
    assert len(messages) == 5
    assert [int(re.search(r": line (\d+): ", m).group(1)) for m in messages] == [5, 11, 21, 27, 32]  # type: ignore[union-attr]


def test_fll_rule_problems_name_their_line() -> None:
    with pytest.raises(RuleBaseError) as caught:
        loads_fll(PD_FLL.replace("then u is Z", "then de is Z"), source="pd.fll")
    assert caught.value.problems == [
        (
            "line 33",
            "in rule 'if e is N and de is P then de is Z': 'de' after 'then' is an input variable, not an output; "
            "outputs are: u",
        )
    ]


# --------------------------------------------------------------------------------------
# No follow-on noise: a broken variable is reported once
# --------------------------------------------------------------------------------------


def test_a_bad_range_is_not_repeated_by_the_rules_using_the_variable(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    text = PD.replace('name = "e"\nrange = [-1.0, 1.0]', 'name = "e"\nrange = [1.0, -1.0]').replace(
        '"if e is N then u is N"', '"if e is N then u is N", "if e is N and de is X then u is Z"'
    )
    path = _write(tmp_path, "range.toml", text)
    messages = _fails(
        capsys,
        ["show", str(path)],
        f"{path}: inputs[0].range: expected low < high, but found [1.0, -1.0]",
        f"{path}: rules.statements[1]: in rule 'if e is N and de is X then u is Z': variable 'de' has no term 'X'",
    )
    assert len(messages) == 2  # not "'e' is not a variable" for the table and each rule


def test_a_broken_term_keeps_its_name_and_an_unnamed_variable_mutes_unknown_names(tmp_path: Path) -> None:
    broken_term = PD.replace("[-1.0, 1.0, 2.0] },\n]\n\n[[inputs]]", "[2.0, 1.0, -1.0] },\n]\n\n[[inputs]]", 1)
    with pytest.raises(RuleBaseError) as caught:
        loads(broken_term)
    assert [where for where, _ in caught.value.problems] == ["inputs[0].terms[1].parameters"]  # 'P' is still known
    unnamed = PD.replace('name = "de"\n', "", 1)
    with pytest.raises(RuleBaseError) as caught:
        loads(unnamed)
    assert caught.value.problems == [("inputs[1].name", "missing key 'name'")]  # 'de' may be that input


def test_fll_and_fis_broken_variables_are_reported_once(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    fll = _write(tmp_path, "range.fll", PD_FLL.replace("range: -1 1", "range: 1 -1", 1))
    assert len(_fails(capsys, ["show", str(fll)], f"{fll}: line 4: InputVariable 'e': expected 'range: low high'")) == 1
    fis_text = TIPPER.read_text().replace("Range=[0 10]", "Range=[0 ten]", 1)
    fis_text = fis_text.replace("'trapmf',[0 0 1 3]", "'trapmff',[0 0 1 3]")
    fis = _write(tmp_path, "broken.fis", fis_text)
    messages = _fails(
        capsys,
        ["show", str(fis)],
        f"{fis}: line {_line_of(fis_text, 'Range=[0 ten]')}: Range: expected [low high], but found '[0 ten]'",
        f"{fis}: line {_line_of(fis_text, 'trapmff')}: unknown membership type 'trapmff'",
    )
    assert len(messages) == 2  # the rules using service and rancid are not reported again


def test_one_cause_failing_many_rules_is_said_once(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    fll = tmp_path / "table1.fll"
    assert main(["convert", str(TABLE1), str(fll)]) == 0
    text = fll.read_text()
    first = _line_of(text, "rule: if s is")
    misspelt = _write(tmp_path, "misspelt.fll", text.replace("rule: if s is", "rule: if z is"))
    capsys.readouterr()
    messages = _fails(
        capsys,
        ["show", str(misspelt)],
        f"{misspelt}: line {first}: in rule 'if z is NH and ds is PH then u is ZE': 'z' in the condition is not a "
        f"variable of this file; inputs are: s, ds (the same at line {first + 1}, line {first + 2}, line {first + 3} "
        "and 117 more)",
    )
    assert len(messages) == 1
    header = _write(tmp_path, "header.fll", text.replace("InputVariable: ds", "InputVarable: ds"))
    messages = _fails(
        capsys,
        ["show", str(header)],
        f"{header}: line {_line_of(text, 'InputVariable: ds')}: 'InputVarable' is not a key of InputVariable",
    )
    assert not [m for m in messages if "in rule" in m]  # ds is unknown because its header is mistyped
    renamed = TABLE1.read_text().replace(
        '{ name = "PH", shape = "triangle", parameters = [0.8, 1.0, 1.2] },',
        '{ name = "PX", shape = "triangle", parameters = [0.8, 1.0, 1.2] },',
    )
    path = _write(tmp_path, "renamed.toml", renamed)
    messages = _fails(
        capsys,
        ["show", str(path)],
        f"{path}: tables[0].row_labels[10]: 'PH' is not a term of 's'",
        f"{path}: tables[0].column_labels[0]: 'PH' is not a term of 'ds'",
        f"{path}: tables[0].cells[8][0]: 'PH' is not a term of output 'u'; its terms: NH, NB, NM, NS, NI, ZE, PI, PS, "
        "PM, PB, PX (the same at tables[0].cells[9][0], tables[0].cells[9][1], tables[0].cells[10][0] and 2 more)",
    )
    assert len(messages) == 3


# --------------------------------------------------------------------------------------
# Silent acceptance, now refused
# --------------------------------------------------------------------------------------


def test_a_rule_table_crossing_an_input_with_itself_is_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = _write(tmp_path, "self.toml", PD.replace('columns = "de"', 'columns = "e"'))
    _fails(capsys, ["check", str(path)], f"{path}: tables[0].columns: the rows and the columns are the same input 'e'")
    with pytest.raises(ParameterError, match="the rows and the columns are the same input 's'"):
        RuleTable("s", "s", "u", ("N", "P"), ("N", "P"), (("N", "Z"), ("Z", "P")))
    _fails(
        capsys,
        [
            "generate",
            "skew",
            "--terms",
            "N,Z,P",
            "--profile",
            "Z,P,P",
            "--inputs",
            "s,s",
            "-o",
            str(tmp_path / "g.toml"),
        ],
        "the rows and the columns are the same input 's'",
    )
    assert not (tmp_path / "g.toml").exists()


@pytest.mark.parametrize(
    ("old", "new", "fragment"),
    [
        ("NumRules=3", "NumRules=4", "NumRules=4, but [Rules] has 3 rule lines"),
        ("NumMFs=2", "NumMFs=3", "NumMFs=3, but [Input2] has 2 MF lines"),
        ("NumInputs=2", "NumInputs=1", "NumInputs=1, but the file has 2 [InputN] sections ([Input2] beyond it)"),
        ("NumInputs=2", "NumInputs=3", "NumInputs=3, but there is no [Input3] section"),
        ("NumOutputs=1", "NumOutputs=2", "NumOutputs=2, but there is no [Output2] section"),
        ("MF2='good'", "MF3='good'", "MF3 is MF line 2 of its section; expected MF2 here"),
    ],
)
def test_fis_counts_that_disagree_with_the_file_are_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], old: str, new: str, fragment: str
) -> None:
    text = TIPPER.read_text().replace(old, new, 1)
    path = _write(tmp_path, "counts.fis", text)
    line = _line_of(TIPPER.read_text(), old)
    messages = _fails(capsys, ["show", str(path)], f"{path}: line {line}: {fragment}")
    assert len(messages) == 1  # and no message per rule line about the count in doubt


def test_fis_count_slips_give_one_line_and_build_problems_one_line_each(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    text = TIPPER.read_text()
    many = _write(tmp_path, "many.fis", text.replace("NumInputs=2", "NumInputs=1000"))
    line = _line_of(text, "NumInputs=2")
    messages = _fails(
        capsys,
        ["show", str(many)],
        f"{many}: line {line}: NumInputs=1000, but there is no [Input3], [Input4], [Input5] and 995 more sections",
    )
    assert len(messages) == 1
    empty = _write(tmp_path, "empty.fis", "[System]\nName='x'\nNumInputs=0\nNumOutputs=0\n")
    messages = _fails(capsys, ["show", str(empty)])
    assert messages == [  # each line names the file, and where
        f"fuzzyslide show: error: {empty}: a system needs at least one rule, but the file has no [Rules]",
        f"{empty}: line 3: NumInputs=0, but a system needs at least one input variable",
        f"{empty}: line 4: NumOutputs=0, but a system needs at least one output variable",
    ]


def test_fis_rule_index_decimals_that_encode_no_hedge_are_refused_naming_the_encoding(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    text = TIPPER.read_text().replace("2 0, 2 (1) : 1", "1.9 0, 2 (1) : 1")
    path = _write(tmp_path, "hedge.fis", text)
    _fails(
        capsys,
        ["show", str(path)],
        f"{path}: line {_line_of(text, '1.9 0, 2')}: rule 2: input 1 ('service') index 1.9: the decimals .9 "
        "encode no fuzzylite hedge (expected .05 somewhat, .2 very",
    )


@pytest.mark.parametrize(
    ("index", "condition"),
    [("-2.3", "service is not extremely good"), ("1.05", "service is somewhat poor"), ("2.2", "service is very good")],
)
def test_fis_rule_index_decimals_read_as_the_hedges_they_encode(index: str, condition: str) -> None:
    """The hedge in the decimals gives the system whose rule says it in words (parsed by the rule grammar)."""
    from fuzzyslide import MamdaniSystem
    from fuzzyslide.fis import loads_fis

    plain = loads_fis(TIPPER.read_text())
    hedged = loads_fis(TIPPER.read_text().replace("2 0, 2 (1) : 1", f"{index} 0, 2 (1) : 1"))
    rules = [str(r) for r in plain.rules]
    rules[1] = rules[1].replace("service is good", condition)
    assert rules[1] != str(plain.rules[1])
    words = MamdaniSystem(plain.inputs, plain.outputs, rules, **plain.settings)
    points = {"service": np.linspace(0.0, 10.0, 41), "food": np.linspace(10.0, 0.0, 41)}
    assert hedged.evaluate(points)["tip"].tolist() == words.evaluate(points)["tip"].tolist()


def test_fis_rule_indices_that_are_integers_written_with_a_point_read_as_integers(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    integral = _write(tmp_path, "integral.fis", TIPPER.read_text().replace("2 0, 2 (1) : 1", "2.0 0, 2. (1) : 1"))
    assert main(["eval", str(integral), "--input", "service=2", "--input", "food=1"]) == 0  # 2.0 is the integer 2
    assert main(["eval", str(TIPPER), "--input", "service=2", "--input", "food=1"]) == 0
    first, second = capsys.readouterr().out.splitlines()
    assert first == second


def test_a_csv_of_points_with_a_column_given_twice_is_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = _write(tmp_path, "twice.csv", "s,ds,s\n0,0,0.5\n")
    _fails(
        capsys, ["eval", str(TABLE1), "--csv", str(path)], f"{path}: line 1: column 's' appears twice (columns 1 and 3)"
    )


@pytest.mark.parametrize(
    ("row", "fragment"),
    [
        ("0,", "line 2: column 'ds': expected a number (or nan), but found an empty cell"),
        ("None,0", "line 2: column 's': expected a number (or nan), but found 'None'"),
        ("1+2j,0", "line 2: column 's': expected a number (or nan), but found '1+2j'"),
    ],
)
def test_a_csv_of_points_with_an_empty_or_non_numeric_cell_is_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], row: str, fragment: str
) -> None:
    path = _write(tmp_path, "cells.csv", f"s,ds\n{row}\n")
    _fails(capsys, ["eval", str(TABLE1), "--csv", str(path)], f"{path}: {fragment}")


def test_nan_in_a_csv_of_points_gives_nan_out(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = _write(tmp_path, "nan.csv", "s,ds\nnan,0\n0,0\n")
    assert main(["eval", str(TABLE1), "--csv", str(path)]) == 0
    assert capsys.readouterr().out.splitlines() == ["s,ds,u", "nan,0.0,nan", "0.0,0.0,0.0"]


def _csv_lookup(tmp_path: Path) -> tuple[Path, list[str], int]:
    """A CSV lookup written by fuzzyslide, its lines, and the index of its grid's header row."""
    path = write_lookup(compile_lookup(paper_system(), grid=3), tmp_path / "table.csv")
    lines = path.read_text().splitlines()
    return path, lines, next(k for k, line in enumerate(lines) if not line.startswith("#"))


def test_a_csv_lookup_with_a_breakpoint_or_key_given_twice_is_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path, lines, grid = _csv_lookup(tmp_path)
    assert lines[grid] == "s\\ds,-1.0,0.0,1.0"
    argv = ["eval", str(path), "--input", "s=0", "--input", "ds=0", "--no-verify"]
    path.write_text("\n".join([*lines[:grid], "s\\ds,-1.0,-1.0,1.0", *lines[grid + 1 :]]) + "\n")
    _fails(capsys, argv, f"{path}: line {grid + 1}, column 3: column breakpoint -1.0 appears twice (also column 2)")
    rows = lines.copy()
    rows[grid + 2] = "-1.0" + rows[grid + 2][rows[grid + 2].index(",") :]
    path.write_text("\n".join(rows) + "\n")
    _fails(capsys, argv, f"{path}: line {grid + 3}, column 1: row breakpoint -1.0 appears twice (also line {grid + 2})")
    path.write_text("\n".join(['# output: "v"', *lines]) + "\n")
    output = next(k for k, line in enumerate(lines, start=2) if line.startswith("# output:"))
    _fails(capsys, argv, f"{path}: line {output}: '# output:' is given twice")


@pytest.mark.parametrize(
    ("cell", "found"),
    [
        ("", "a number (or nan), but found an empty cell"),
        ("None", "a number (or nan), but found 'None'"),
        ("0.5+1j", "a number (or nan), but found '0.5+1j'"),
        ("-1e309", "a finite number (or nan), but found '-1e309'"),
        ("inf", "a finite number (or nan), but found 'inf'"),
    ],
)
def test_a_csv_lookup_with_an_empty_or_non_numeric_cell_is_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], cell: str, found: str
) -> None:
    path, lines, grid = _csv_lookup(tmp_path)
    fields = lines[grid + 2].split(",")
    fields[2] = cell
    lines[grid + 2] = ",".join(fields)
    path.write_text("\n".join(lines) + "\n")
    argv = ["eval", str(path), "--input", "s=0", "--input", "ds=0", "--no-verify"]
    _fails(capsys, argv, f"{path}: line {grid + 3}, column 3: expected {found}")


@pytest.mark.parametrize(
    ("key", "index", "value", "found"),
    [
        ("values", (1, 2), None, "null"),
        ("values", (0, 0), True, "a boolean True"),
        ("values", (2, 1), "0.5", "a string '0.5'"),
        ("row_breakpoints", (0,), None, "null"),
        ("column_breakpoints", (2,), "1", "a string '1'"),
        ("values", (1, 1), float("inf"), None),
    ],
)
def test_a_json_lookup_with_null_or_a_non_number_names_its_position(
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    key: str,
    index: tuple[int, ...],
    value: object,
    found: str | None,
) -> None:
    path = write_lookup(compile_lookup(paper_system(), grid=3), tmp_path / "table.json")
    data = json.loads(path.read_text())
    target = data[key]
    for k in index[:-1]:
        target = target[k]
    target[index[-1]] = value
    path.write_text(json.dumps(data))
    where = key + "".join(f"[{k}]" for k in index)
    argv = ["eval", str(path), "--input", "s=0", "--input", "ds=0", "--no-verify"]
    expected = f"a number, but found {found}" if found else "a finite number (or NaN), but found inf"
    _fails(capsys, argv, f"{path}: {where}: expected {expected}")


def test_nan_values_of_a_lookup_read_back_from_csv_and_json(tmp_path: Path) -> None:
    values = np.array([[0.0, np.nan], [1.0, 3.0]])
    table = LookupTable("e", "de", "u", np.array([0.0, 1.0]), np.array([0.0, 2.0]), values)
    for name in ("nan.csv", "nan.json"):
        back = read_lookup(write_lookup(table, tmp_path / name))
        np.testing.assert_array_equal(back.values, values)


@pytest.mark.parametrize(
    ("given", "fragment"),
    [
        ("-1,0,1.5", "--breakpoints-s: 1.5 is outside the range [-1, 1] of input 's'"),
        ("-2,0,1", "--breakpoints-s: -2 is outside the range [-1, 1] of input 's'"),
        ("-1,0.5,0,1", "--breakpoints-s: 0 comes after 0.5; expected strictly increasing breakpoints"),
        ("-1,0,0,1", "--breakpoints-s: 0 is given twice; expected strictly increasing breakpoints"),
        ("-1,nan,1", "--breakpoints-s: expected finite numbers, but got nan"),
        ("0", "--breakpoints-s: expected at least 2 breakpoints, but got 1"),
    ],
)
@pytest.mark.slow
def test_compile_breakpoints_outside_the_range_or_not_increasing_are_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], given: str, fragment: str
) -> None:
    target = tmp_path / "out.csv"
    _fails(capsys, ["compile", str(TABLE1), "-o", str(target), f"--breakpoints-s={given}"], fragment)
    assert not target.exists()


def test_compile_breakpoints_given_twice_are_refused_and_good_ones_used(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    target = tmp_path / "out.csv"
    argv = ["compile", str(TABLE1), "-o", str(target), "--breakpoints-s", "-1,1"]
    _fails(capsys, [*argv, "--breakpoints-s=-1,0,1"], "--breakpoints-s is given twice")
    assert main([*argv, "--breakpoints-ds=-1,-0.5,0,0.5,1"]) == 0
    table = read_lookup(target)
    assert table.row_breakpoints.tolist() == [-1.0, 1.0]
    assert table.column_breakpoints.tolist() == [-1.0, -0.5, 0.0, 0.5, 1.0]
