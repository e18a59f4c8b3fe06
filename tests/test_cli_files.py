"""The rule-base commands, as a user runs them: show, check, eval, convert, generate, plot; bad input."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from fuzzyslide.cli import main
from fuzzyslide.files import load
from fuzzyslide.paper import PAPER_PROFILE, PAPER_TERMS, paper_system

ROOT = Path(__file__).resolve().parents[1]
TABLE1 = ROOT / "rulebases" / "hdfsmc-table1.toml"

SMALL = """schema_version = 1
name = "small"
[[inputs]]
name = "a"
range = [0.0, 1.0]
terms = [
    { name = "lo", shape = "triangle", parameters = [-1.0, 0.0, 1.0] },
    { name = "hi", shape = "triangle", parameters = [0.0, 1.0, 2.0] },
]
[[inputs]]
name = "b"
range = [0.0, 1.0]
terms = [
    { name = "lo", shape = "triangle", parameters = [-1.0, 0.0, 1.0] },
    { name = "hi", shape = "triangle", parameters = [0.0, 1.0, 2.0] },
]
[[outputs]]
name = "y"
range = [0.0, 1.0]
terms = [
    { name = "lo", shape = "triangle", parameters = [-1.0, 0.0, 1.0] },
    { name = "hi", shape = "triangle", parameters = [0.0, 1.0, 2.0] },
]
[[tables]]
rows = "a"
columns = "b"
output = "y"
row_labels = ["lo", "hi"]
column_labels = ["lo", "hi"]
cells = [
    ["lo", "lo"],
    ["lo", "hi"],
]
"""


def _write(folder: Path, name: str, text: str) -> Path:
    path = folder / name
    path.write_text(text, encoding="utf-8")
    return path


def test_generate_writes_exactly_the_paper_table(tmp_path: Path) -> None:
    out = tmp_path / "t1.toml"
    args = ["generate", "skew", "--terms", ",".join(PAPER_TERMS), "--profile", ",".join(PAPER_PROFILE), "-o", str(out)]
    assert main(args) == 0
    generated, paper = load(out), paper_system()
    assert generated.rule_tables[0].cells == paper.rule_tables[0].cells
    points = np.random.default_rng(0).uniform(-1, 1, (300, 2))
    np.testing.assert_allclose(generated.evaluate(points)["u"], paper.evaluate(points)["u"], atol=1e-12)


def test_show_prints_the_matrix_as_the_paper(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["show", str(TABLE1)]) == 0
    out = capsys.readouterr().out
    assert "s\\ds  PH  PB  PM  PS  PI  ZE  NI  NS  NM  NB  NH" in out
    assert "NH    ZE  NI  NS  NM  NM  NB  NB  NB  NH  NH  NH" in out
    assert "triangle(-1.2, -1, -0.8)" in out


@pytest.mark.slow
def test_edit_a_cell_check_show_eval_convert_and_back(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """The new user's path of the issue: edit a cell, check, show, plot, eval, convert to .fis and back."""
    text = TABLE1.read_text().replace('["ZE", "NI", "NS", "NM", "NM", "NB"', '["ZE", "ZE", "NS", "NM", "NM", "NB"', 1)
    edited = _write(tmp_path, "edited.toml", text)
    assert main(["check", str(edited)]) == 0
    assert "not skew-symmetric" in capsys.readouterr().out
    assert main(["show", str(edited)]) == 0
    assert "NH    ZE  ZE  NS" in capsys.readouterr().out
    assert main(["plot", str(edited), "--kind", "table", "-o", str(tmp_path / "t.png")]) == 0
    assert main(["eval", str(edited), "--input", "s=-1", "--input", "ds=0.8"]) == 0
    value = float(capsys.readouterr().out.strip().rsplit("u = ", 1)[1])
    assert value == pytest.approx(0.0, abs=1e-12)  # the edited cell (NH, PB) now says ZE: its centroid
    assert main(["convert", str(edited), str(tmp_path / "e.fis")]) == 0
    assert main(["convert", str(tmp_path / "e.fis"), str(tmp_path / "back.toml")]) == 0
    points = np.random.default_rng(2).uniform(-1, 1, (200, 2))
    np.testing.assert_allclose(
        load(tmp_path / "back.toml").evaluate(points)["u"], load(edited).evaluate(points)["u"], atol=1e-12
    )


def test_check_finds_problems(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    text = SMALL.replace('["lo", "hi"],\n]', '["lo", ""],\n]').replace(
        '[-1.0, 0.0, 1.0] },\n    { name = "hi", shape = "triangle", parameters = [0.0, 1.0, 2.0] },\n]\n[[inputs]]',
        '[-1.0, 0.0, 0.3] },\n    { name = "hi", shape = "triangle", parameters = [0.6, 1.0, 2.0] },\n]\n[[inputs]]',
    )
    text += '[rules]\nstatements = ["if a is lo and b is lo then y is lo", "if a is lo and b is lo then y is hi"]\n'
    path = _write(tmp_path, "bad.toml", text)
    assert main(["check", str(path)]) == 1
    out = capsys.readouterr().out
    assert "cell (a is hi, b is hi) is empty" in out
    assert "duplicates rule 1" in out
    assert "contradicts rule 1" in out
    assert "input 'a': no term is active on [0.3" in out


def test_eval_csv(tmp_path: Path) -> None:
    source = _write(tmp_path, "in.csv", "s,ds\n-1,-1\n0.3,-0.2\n")
    out = tmp_path / "out.csv"
    assert main(["eval", str(TABLE1), "--csv", str(source), "-o", str(out)]) == 0
    lines = out.read_text().splitlines()
    assert lines[0] == "s,ds,u"
    assert float(lines[1].split(",")[2]) == pytest.approx(-14 / 15, abs=1e-12)
    assert float(lines[2].split(",")[2]) == pytest.approx(float(paper_system().evaluate({"s": 0.3, "ds": -0.2})["u"]))


@pytest.mark.parametrize("kind", ["terms", "surface", "table"])
@pytest.mark.slow
def test_plot_kinds(tmp_path: Path, kind: str) -> None:
    target = tmp_path / f"{kind}.png"
    assert main(["plot", str(TABLE1), "--kind", kind, "--grid", "21", "-o", str(target)]) == 0
    assert target.read_bytes()[:4] == b"\x89PNG"


def test_help_lists_every_command(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["--help"]) == 0
    out = capsys.readouterr().out
    for command in ("demo", "show", "check", "eval", "convert", "generate", "plot"):
        assert command in out
    for command in ("show", "check", "eval", "convert", "plot"):
        assert main([command, "--help"]) == 0
    assert main(["generate", "skew", "--help"]) == 0


TIPPER_RULES = "[Rules]\n1 1, 1 (1) : 2\n"
MALFORMED: list[tuple[str, str, str, list[str]]] = [
    ("syntax", "bad.toml", "schema_version = 1\n[[inputs]\n", ["not valid TOML", "line 2"]),
    ("no-version", "v.toml", SMALL.replace("schema_version = 1\n", ""), ["schema_version: missing key"]),
    ("version", "v2.toml", SMALL.replace("schema_version = 1", "schema_version = 2"), ["expected 1, but found 2"]),
    (
        "no-range",
        "r.toml",
        SMALL.replace('name = "a"\nrange = [0.0, 1.0]\n', 'name = "a"\n', 1),
        ["inputs[0].range: missing key 'range'"],
    ),
    (
        "range-type",
        "rt.toml",
        SMALL.replace("range = [0.0, 1.0]", 'range = "0..1"', 1),
        ["inputs[0].range: expected an array, but found a string"],
    ),
    (
        "shape",
        "s.toml",
        SMALL.replace('shape = "triangle"', 'shape = "triangel"', 1),
        ["inputs[0].terms[0].shape: unknown shape 'triangel'; expected one of"],
    ),
    (
        "count",
        "c.toml",
        SMALL.replace("[-1.0, 0.0, 1.0]", "[-1.0, 0.0]", 1),
        ["inputs[0].terms[0].parameters", "expected 3 parameters (left, peak, right), but got 2"],
    ),
    (
        "value",
        "p.toml",
        SMALL.replace("[-1.0, 0.0, 1.0]", "[-1.0, 2.0, 1.0]", 1),
        ["inputs[0].terms[0].parameters", "expected peak <= right"],
    ),
    (
        "undefined-label",
        "u.toml",
        SMALL + '[rules]\nstatements = ["if a is mid then y is lo"]\n',
        ["variable 'a' has no term 'mid'; its terms are: lo, hi"],
    ),
    (
        "cells",
        "m.toml",
        SMALL.replace('["lo", "lo"],\n    ["lo", "hi"],', '["lo"],\n    ["lo", "QQ", "hi"],'),
        [
            "tables[0].cells[0]: row lo: expected 2 cells",
            "tables[0].cells[1]: row hi: expected 2 cells",
            "tables[0].cells[1][1]: 'QQ' is not a term of output 'y'",
        ],
    ),
    (
        "row-count",
        "rc.toml",
        SMALL.replace('    ["lo", "hi"],\n]', "]"),
        ["expected 2 rows (one per row label), but found 1"],
    ),
    (
        "statement",
        "st.toml",
        SMALL + '[rules]\nstatements = ["if a lo then y is hi"]\n',
        ["rules.statements[0]", "expected 'is', but found 'lo'"],
    ),
    (
        "operator",
        "op.toml",
        SMALL.replace('name = "small"', 'name = "small"\n[operators]\nconjunction = "mean"'),
        ["conjunction: unknown t-norm 'mean'"],
    ),
    (
        "unknown-key",
        "k.toml",
        SMALL.replace('shape = "triangle",', 'shape = "triangle", colour = "red",', 1),
        ["inputs[0].terms[0].colour: unknown key"],
    ),
    (
        "fis-index",
        "i.fis",
        "[System]\nName='x'\nNumInputs=1\nNumOutputs=1\n[Input1]\nName='a'\nRange=[0 1]\n"
        "MF1='lo':'trimf',[-1 0 1]\n[Output1]\nName='y'\nRange=[0 1]\nMF1='lo':'trimf',[-1 0 1]\n"
        "[Rules]\n3, 1 (1) : 1\n",
        ["line 14", "input 1 ('a') index 3 is out of range (it has 1 terms)"],
    ),
    (
        "fis-type",
        "t.fis",
        "[System]\nName='x'\nNumInputs=1\nNumOutputs=1\n[Input1]\nName='a'\nRange=[0 1]\n"
        "MF1='lo':'trianglemf',[-1 0 1]\n[Output1]\nName='y'\nRange=[0 1]\nMF1='lo':'trimf',[-1 0 1]\n" + TIPPER_RULES,
        ["line 8", "unknown membership type 'trianglemf'"],
    ),
    (
        "fll-class",
        "c.fll",
        "Engine: x\nInputVariable: a\n  range: 0 1\n  term: lo Triangel 0 0.5 1\n"
        "OutputVariable: y\n  range: 0 1\n  term: lo Triangle 0 0.5 1\nRuleBlock:\n  rule: if a is lo then y is lo\n",
        ["line 4", "unknown term class 'Triangel'"],
    ),
    (
        "fll-count",
        "n.fll",
        "Engine: x\nInputVariable: a\n  range: 0 1\n  term: lo Triangle 0 0.5\n",
        ["line 4", "Triangle expects 3 parameters"],
    ),
    ("extension", "x.yaml", "{}", ["cannot tell the format from the extension '.yaml'"]),
]


@pytest.mark.parametrize(("case", "name", "text", "fragments"), MALFORMED, ids=[m[0] for m in MALFORMED])
@pytest.mark.slow
def test_malformed_files_give_one_clear_message(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], case: str, name: str, text: str, fragments: list[str]
) -> None:
    path = _write(tmp_path, name, text)
    for command in (["show", str(path)], ["check", str(path)], ["eval", str(path), "--input", "a=0.5"]):
        assert main(command) == 2, case
        err = capsys.readouterr().err
        assert "Traceback" not in err
        assert str(path) in err, err
        for fragment in fragments:
            assert fragment in err, f"{case}: {fragment!r} not in {err!r}"


def test_missing_file_and_bad_arguments(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["show", str(tmp_path / "nowhere.toml")]) == 2
    assert "No such file" in capsys.readouterr().err
    assert main(["eval", str(TABLE1), "--input", "s"]) == 2
    assert "--input expects NAME=VALUE, but got 's'" in capsys.readouterr().err
    assert main(["eval", str(TABLE1), "--input", "s=1", "--input", "x=2"]) == 2
    assert "missing ds; unknown x" in capsys.readouterr().err
    csv = _write(tmp_path, "c.csv", "s\n1\n")
    assert main(["eval", str(TABLE1), "--csv", str(csv)]) == 2
    assert "line 1: missing input columns ds" in capsys.readouterr().err


def test_a_failed_command_leaves_the_old_output_untouched(tmp_path: Path) -> None:
    target = _write(tmp_path, "keep.fis", "old content\n")
    broken = _write(tmp_path, "broken.toml", "schema_version = 1\n[[inputs]\n")
    assert main(["convert", str(broken), str(target)]) == 2
    assert target.read_text() == "old content\n"
    # Also when the failure happens while writing: a system MATLAB cannot express (its som is by magnitude).
    source = _write(
        tmp_path,
        "prod.toml",
        SMALL.replace('name = "small"', 'name = "small"\n[operators]\ndefuzzifier = "smallest_of_maximum"'),
    )
    assert main(["convert", str(source), str(target)]) == 2
    assert target.read_text() == "old content\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["broken.toml", "keep.fis", "prod.toml"]
