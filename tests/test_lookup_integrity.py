"""Issue 13: a lookup carries a digest of its own grid and values (an edited or corrupted file is
refused, and ``compile --check`` says "edited"); the source digest is of the *system* (a
comment-only edit is not stale); compile, compare and plot evaluate grids in bounded memory."""

from __future__ import annotations

import hashlib
import json
import os
import resource
import shutil
import struct
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from fuzzyslide import load
from fuzzyslide.cli import main
from fuzzyslide.engine import MamdaniSystem
from fuzzyslide.errors import FuzzySlideError, RuleBaseError
from fuzzyslide.lookup import (
    FORMAT_VERSION,
    LookupTable,
    check_lookup,
    compile_lookup,
    evaluate_grid,
    read_lookup,
    sha256_of,
    system_sha256,
    write_lookup,
)
from fuzzyslide.membership import Triangle
from fuzzyslide.paper import paper_system
from fuzzyslide.rules import Proposition, Rule
from fuzzyslide.variable import InputVariable, OutputVariable

REPO = Path(__file__).resolve().parent.parent
RULEBASES = REPO / "rulebases"
TABLE1 = RULEBASES / "hdfsmc-table1.toml"
SEVEN = RULEBASES / "hdfsmc-table1-7terms.toml"
CELL = '["PM", "PM", "PS", "PI", "ZE", "NI", "NS"'
"""A row of Table 1's cells as the shipped file writes it (s is NI), to edit one cell."""

BOUNDED_GRID = 201
"""compile --grid of the memory regression (of the 7-term rule base): 1601 x 1601 = 2.6 million
refined points, a few seconds."""
BOUNDED_ADDRESS_SPACE = 320 << 20
"""RLIMIT_AS of that compile: 320 MiB.  Chunked, it needs under 200 MiB of address space (Python
and numpy map about 150 MiB; 83 MB of RSS); unchunked, the same compile needs more than 400 MiB
and fails here (the test checks that too, so that the limit keeps meaning something)."""


def _compiled(tmp_path: Path, suffix: str = ".csv", source: Path = TABLE1) -> tuple[Path, Path]:
    """A copy of ``source`` and a lookup compiled from it (3 x 3: fast) by the CLI."""
    copy = tmp_path / source.name
    shutil.copy(source, copy)
    lookup = tmp_path / f"t{suffix}"
    assert main(["compile", str(copy), "--grid", "3", "-o", str(lookup)]) == 0
    return copy, lookup


def _edit_value(lookup: Path, new: str = "0.123") -> None:
    """Replace the value of the CSV's centre node (s = 0, ds = 0: the last field of its line is not it)."""
    lines = lookup.read_text().splitlines()
    k = next(i for i, line in enumerate(lines) if line.startswith("0.0,"))
    fields = lines[k].split(",")
    fields[2] = new
    lines[k] = ",".join(fields)
    lookup.write_text("\n".join(lines) + "\n")


def _check(capsys: pytest.CaptureFixture[str], lookup: Path) -> tuple[int, str]:
    capsys.readouterr()
    status = main(["compile", "--check", str(lookup)])
    captured = capsys.readouterr()
    assert "Traceback" not in captured.err
    return status, captured.out + captured.err


# --------------------------------------------------------------------------------------
# The values' digest
# --------------------------------------------------------------------------------------


def test_the_values_digest_is_the_documented_canonical_form() -> None:
    rows, cols = np.array([-1.0, 0.5]), np.array([0.0, 1.0, 2.0])
    values = np.array([[0.0, -0.0, np.inf], [1.5, 2.0, 3.0]])
    table = LookupTable("s", "ds é", "u", rows, cols, values, "nearest")
    head = json.dumps(
        ["fuzzyslide-lookup-values-v1", "s", "ds é", "u", "nearest", "clamp", 2, 3], separators=(",", ":")
    )
    numbers = [*rows.tolist(), *cols.tolist(), *values.reshape(-1).tolist()]
    expected = hashlib.sha256(head.encode("ascii") + b"\n" + struct.pack(f"<{len(numbers)}d", *numbers)).hexdigest()
    assert table.values_sha256 == expected
    assert "\\u00e9" in head  # non-ASCII as escapes: the text hashed is ASCII


def test_every_nan_is_digested_alike_and_each_part_counts() -> None:
    rows = np.array([0.0, 1.0])
    plain = LookupTable("e", "de", "u", rows, rows, np.array([[0.0, np.nan], [1.0, 2.0]]))
    negative = np.array([[0.0, 0.0], [1.0, 2.0]])
    negative.view(np.uint64)[0, 1] = 0xFFF8000000000001  # a NaN with its sign and a payload
    assert np.isnan(negative[0, 1])
    assert LookupTable("e", "de", "u", rows, rows, negative).values_sha256 == plain.values_sha256
    variants = [
        LookupTable("e", "de", "u", rows, rows, np.array([[0.0, 0.0], [1.0, 2.0]])),  # NaN -> 0
        LookupTable("e", "de", "u", rows, rows, plain.values, "nearest"),
        LookupTable("de", "e", "u", rows, rows, plain.values),
        LookupTable("e", "de", "v", rows, rows, plain.values),
        LookupTable("e", "de", "u", rows, np.array([0.0, 2.0]), plain.values),
    ]
    assert len({plain.values_sha256, *(v.values_sha256 for v in variants)}) == 1 + len(variants)
    # The provenance is not part of it.
    assert LookupTable("e", "de", "u", rows, rows, plain.values, provenance={"x": 1}).values_sha256 == (
        plain.values_sha256
    )


@pytest.mark.parametrize("suffix", [".csv", ".json"])
def test_files_record_the_digest_and_read_back_verified(tmp_path: Path, suffix: str) -> None:
    table = compile_lookup(paper_system(), grid=(5, 4))
    path = write_lookup(table, tmp_path / f"t{suffix}")
    text = path.read_text()
    recorded = json.loads(text)["values_sha256"] if suffix == ".json" else None
    if suffix == ".csv":
        assert f'# values_sha256: "{table.values_sha256}"' in text.splitlines()
        assert f"# format_version: {FORMAT_VERSION}" in text.splitlines()
    else:
        assert recorded == table.values_sha256
    back = read_lookup(path)
    assert back.values_sha256 == table.values_sha256
    assert back.provenance["_values_sha256"] == table.values_sha256
    # Written again, the digest is the table's, not a copy of an old record.
    again = write_lookup(back, tmp_path / f"again{suffix}")
    assert read_lookup(again).values_sha256 == table.values_sha256
    assert "_values_sha256" not in again.read_text()
    assert table.values_sha256 in write_lookup(table, tmp_path / "t.h").read_text()  # the C comment too


@pytest.mark.parametrize("new", ["0.123", "nan", "-1e300"])
def test_an_edited_csv_is_refused_unless_told(tmp_path: Path, new: str) -> None:
    table = compile_lookup(paper_system(), grid=3)
    path = write_lookup(table, tmp_path / "edited.csv")
    _edit_value(path, new)
    with pytest.raises(RuleBaseError) as caught:
        read_lookup(path)
    message = str(caught.value)
    assert message.startswith(f"{path}: values_sha256: ")
    assert "do not match their digest" in message and "edited or corrupted" in message
    assert "verify=False" in message and "--no-verify" in message
    with pytest.raises(RuleBaseError, match="do not match their digest"):
        load(path)
    for loaded in (read_lookup(path, verify=False), load(path, verify=False)):
        assert isinstance(loaded, LookupTable)
        value = float(loaded.evaluate({"s": 0.0, "ds": 0.0})["u"])
        assert value == float(new) or (np.isnan(value) and new == "nan")


def test_an_edited_json_is_refused(tmp_path: Path) -> None:
    path = write_lookup(compile_lookup(paper_system(), grid=3), tmp_path / "edited.json")
    data = json.loads(path.read_text())
    data["values"][1][1] = 0.5
    path.write_text(json.dumps(data))
    with pytest.raises(RuleBaseError, match=r"edited.json: values_sha256: .*edited or corrupted"):
        read_lookup(path)
    assert float(read_lookup(path, verify=False).evaluate({"s": 0.0, "ds": 0.0})["u"]) == 0.5


def test_a_reformatted_value_is_not_an_edit(tmp_path: Path) -> None:
    table = compile_lookup(paper_system(), grid=3)
    path = write_lookup(table, tmp_path / "t.csv")
    text = path.read_text()
    path.write_text(text.replace("\n0.0,", "\n0.00e0,", 1).replace(",0.0,", ",0.000,", 1))
    assert path.read_text() != text
    assert read_lookup(path).values_sha256 == table.values_sha256


def test_a_digest_lost_from_a_version_2_file_is_refused_older_files_are_read(tmp_path: Path) -> None:
    path = write_lookup(compile_lookup(paper_system(), grid=3), tmp_path / "t.csv")
    lines = path.read_text().splitlines()
    without = [line for line in lines if not line.startswith("# values_sha256:")]
    path.write_text("\n".join(without) + "\n")
    with pytest.raises(RuleBaseError, match="format_version 2, but its digest is missing"):
        read_lookup(path)
    assert read_lookup(path, verify=False).provenance["_values_sha256"] == ""
    # A file written before the digest (format_version 1), or by hand without a version: no check.
    old = [line.replace("# format_version: 2", "# format_version: 1") for line in without]
    path.write_text("\n".join(old) + "\n")
    _edit_value(path)
    table = read_lookup(path)
    assert "_values_sha256" not in table.provenance
    assert float(table.evaluate({"s": 0.0, "ds": 0.0})["u"]) == 0.123
    path.write_text("\n".join(line for line in old if not line.startswith("# format_version")) + "\n")
    assert isinstance(read_lookup(path), LookupTable)


def test_the_documented_recipe_accepts_a_deliberate_edit(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """docs/user-guide/lookup-tables.md: write it again without its source record."""
    _, lookup = _compiled(tmp_path)
    _edit_value(lookup)
    table = read_lookup(lookup, verify=False)
    for key in ("source_path", "source_system_sha256", "source_sha256"):
        table.provenance.pop(key, None)
    write_lookup(table, lookup)
    assert float(read_lookup(lookup).evaluate({"s": 0.0, "ds": 0.0})["u"]) == 0.123
    status, out = _check(capsys, lookup)
    assert status == 2 and "records no source rule base" in out  # not called fresh


def test_the_digest_must_be_a_string(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = write_lookup(compile_lookup(paper_system(), grid=3), tmp_path / "t.json")
    data = json.loads(path.read_text())
    data["values_sha256"] = [1, 2]
    path.write_text(json.dumps(data))
    with pytest.raises(RuleBaseError, match="values_sha256: expected a string, but found an array"):
        read_lookup(path)
    assert main(["compile", "--check", str(path)]) == 2
    assert "Traceback" not in capsys.readouterr().err


def test_the_shipped_lookups_carry_their_digest() -> None:
    for name in ("paper-table2.csv", "paper-table2-printed-grid.csv", "hdfsmc-table1.lookup.csv"):
        table = read_lookup(RULEBASES / name)
        assert table.provenance["_values_sha256"] == table.values_sha256, name


# --------------------------------------------------------------------------------------
# The commands: --no-verify, and compile --check's four answers
# --------------------------------------------------------------------------------------


@pytest.mark.slow
def test_commands_refuse_an_edited_lookup_unless_no_verify(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    _, lookup = _compiled(tmp_path)
    _edit_value(lookup)
    point = ["--input", "s=0", "--input", "ds=0"]
    png = str(tmp_path / "s.png")
    refused = [
        ["eval", str(lookup), *point],
        ["compare", str(lookup), str(TABLE1), "--grid", "5"],
        ["plot", str(lookup), "--grid", "5", "-o", png],
    ]
    for argv in refused:
        capsys.readouterr()
        assert main(argv) == 2, argv
        err = capsys.readouterr().err
        assert err.startswith(f"fuzzyslide {argv[0]}: error: {lookup}: values_sha256: "), err
        assert "--no-verify" in err and "Traceback" not in err
    assert main(["eval", str(lookup), *point, "--no-verify"]) == 0
    assert "u = 0.123" in capsys.readouterr().out
    assert main(["compare", str(lookup), str(TABLE1), "--grid", "5", "--no-verify"]) == 0
    assert main(["plot", str(lookup), "--grid", "5", "-o", png, "--no-verify"]) == 0


def test_check_fresh(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    _, lookup = _compiled(tmp_path)
    status, out = _check(capsys, lookup)
    assert status == 0 and out.startswith(f"{lookup}: fresh (") and "not checked" not in out
    assert "source_system_sha256" in lookup.read_text() and "source_sha256" not in lookup.read_text()


def test_check_a_comment_whitespace_or_key_order_edit_is_fresh(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    source, lookup = _compiled(tmp_path)
    text = source.read_text()
    edits = [
        "# a note at the top\n" + text + "\n# and one at the end\n",
        text.replace(CELL, CELL + "   ", 1).replace("\n[", "\n\n\n[").replace(" = ", "=", 3),
        text.replace("# ", "#   ").replace("[operators]", "[operators]   # min/max, as the paper"),
    ]
    operators = text[text.index("[operators]") :].split("\n\n", 1)[0].splitlines()
    reordered = "\n".join([operators[0], *reversed(operators[1:])])  # the keys of [operators] in reverse
    edits.append(text.replace("\n".join(operators), reordered))
    for edited in edits:
        source.write_text(edited)
        assert sha256_of(source) != hashlib.sha256(text.encode()).hexdigest()
        status, out = _check(capsys, lookup)
        assert (status, out) == (0, f"{lookup}: fresh ({source} unchanged)\n"), out


def test_check_stale_after_one_cell(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    source, lookup = _compiled(tmp_path)
    source.write_text(source.read_text().replace(CELL, '["PM", "PM", "PS", "PI", "PH", "NI", "NS"', 1))
    status, out = _check(capsys, lookup)
    assert status == 1
    assert out == f"{lookup}: stale: {source} changed since it was compiled; run fuzzyslide compile again\n"


@pytest.mark.parametrize(
    ("before", "after"),
    [
        ('"maximum"', '"probabilistic_sum"'),  # an operator (the first: disjunction)
        ("range = [-1.0, 1.0]", "range = [-1.0, 1.5]"),  # a range
        ("parameters = [-1.2, -1.0, -0.8]", "parameters = [-1.2, -1.0, -0.7]"),  # a term
    ],
)
def test_check_stale_after_any_change_of_the_system(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], before: str, after: str
) -> None:
    source, lookup = _compiled(tmp_path)
    text = source.read_text()
    assert before in text
    source.write_text(text.replace(before, after, 1))
    assert _check(capsys, lookup)[0] == 1


@pytest.mark.parametrize("suffix", [".csv", ".json"])
@pytest.mark.parametrize("new", ["0.123", "nan"])
def test_check_edited(tmp_path: Path, capsys: pytest.CaptureFixture[str], suffix: str, new: str) -> None:
    source, lookup = _compiled(tmp_path, suffix)
    if suffix == ".csv":
        _edit_value(lookup, new)
    else:
        data = json.loads(lookup.read_text())
        data["values"][1][1] = float(new)
        lookup.write_text(json.dumps(data))
    status, out = _check(capsys, lookup)
    assert status == 1
    assert out.startswith(f"{lookup}: edited: its grid or values do not match their digest"), out
    assert "stale" not in out and len(out.splitlines()) == 1
    assert out.rstrip().endswith(f"compile it again from {source}")


def test_check_stale_and_edited_reports_both(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    source, lookup = _compiled(tmp_path)
    source.write_text(source.read_text().replace(CELL, '["PM", "PM", "PS", "PI", "PH", "NI", "NS"', 1))
    _edit_value(lookup)
    status, out = _check(capsys, lookup)
    assert status == 1
    assert [line.split(":")[1].strip() for line in out.splitlines()] == ["stale", "edited"]
    found = check_lookup(lookup)
    assert (found.stale, found.edited, found.fresh) == (True, True, False)


def test_check_errors_stay_exit_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    source, lookup = _compiled(tmp_path)
    source.unlink()
    status, out = _check(capsys, lookup)
    assert status == 2 and "does not exist" in out
    no_source = write_lookup(compile_lookup(paper_system(), grid=3), tmp_path / "plain.csv")
    status, out = _check(capsys, no_source)
    assert status == 2 and "records no source rule base" in out


def test_check_reads_old_lookups_that_record_the_bytes(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Lookups of fuzzyslide 0.1: ``source_sha256`` of the bytes, no values digest, format_version 1."""
    source, lookup = _compiled(tmp_path)
    system = load(source)
    assert isinstance(system, MamdaniSystem)
    system_digest = system_sha256(system)
    lines = [
        line
        for line in lookup.read_text().splitlines()
        if not line.startswith(("# values_sha256", "# source_system_sha256"))
    ]
    old = [line.replace("# format_version: 2", "# format_version: 1") for line in lines]
    lookup.write_text("\n".join([*old, f'# source_sha256: "{sha256_of(source)}"']) + "\n")
    status, out = _check(capsys, lookup)
    assert status == 0 and "fresh" in out and "values are not checked" in out
    source.write_text("# a comment\n" + source.read_text())  # the bytes changed: an old record cannot tell
    assert _check(capsys, lookup)[0] == 1
    # Either digest is accepted under the old key.
    lookup.write_text("\n".join([*old, f'# source_sha256: "{system_digest}"']) + "\n")
    assert _check(capsys, lookup)[0] == 0


def test_a_system_native_toml_cannot_write_records_the_bytes(tmp_path: Path) -> None:
    low, high = Triangle(-1.0, 0.0, 1.0), Triangle(0.0, 1.0, 2.0)
    inputs = [InputVariable(n, 0.0, 1.0, {"very low": low, "hi": high}) for n in ("a", "b")]
    output = OutputVariable("u", 0.0, 1.0, {"lo": low, "hi": high})
    rules = [
        Rule(Proposition("a", "very low"), (Proposition("u", "lo"),)),
        Rule(Proposition("b", "hi"), (Proposition("u", "hi"),)),
    ]
    system = MamdaniSystem(inputs, [output], rules)
    assert system_sha256(system) is None  # "very low" cannot be a word of a rule statement
    source = tmp_path / "source.bin"
    source.write_bytes(b"anything")
    table = compile_lookup(system, grid=3, source_path=source)
    assert table.provenance["source_sha256"] == sha256_of(source)
    assert "source_system_sha256" not in table.provenance


def test_system_digest_ignores_the_file_but_not_the_system() -> None:
    text = (TABLE1).read_text()
    from fuzzyslide.rulebase import dumps, loads

    system = loads(text)
    assert system_sha256(system) == hashlib.sha256(dumps(system).encode()).hexdigest()
    assert system_sha256(loads(dumps(system, header="another header"))) == system_sha256(system)
    assert system_sha256(loads(text.replace("-1.0, 1.0]", "-1, 1]"))) == system_sha256(system)  # spelling
    assert system_sha256(loads(text.replace(CELL, '["PM", "PM", "PS", "PI", "PH", "NI", "NS"', 1))) != (
        system_sha256(system)
    )


# --------------------------------------------------------------------------------------
# Bounded memory: chunked evaluation on grids
# --------------------------------------------------------------------------------------


@pytest.mark.parametrize("chunk", [3, 7, 500, 6561])
@pytest.mark.slow
def test_the_chunked_measurement_is_the_unchunked_one(chunk: int) -> None:
    # linspace integration: the engine's results do not depend on the batch, bit for bit, so
    # chunks must find the same maximum at the same point (the paper's map is odd: its maximum
    # is reached at two points, and both ways must report the first).
    system = paper_system(integration="linspace:101")
    reference = compile_lookup(system, grid=11, chunk_points=10**12)  # one chunk: the old code
    chunked = compile_lookup(system, grid=11, chunk_points=chunk)
    np.testing.assert_array_equal(chunked.values, reference.values)
    for key in ("max_interpolation_error", "max_interpolation_error_at"):
        assert chunked.provenance[key] == reference.provenance[key], key
    refined = np.linspace(-1.0, 1.0, 81)
    r, c = np.meshgrid(refined, refined, indexing="ij")
    error = np.abs(reference.interpolate(r, c) - system.evaluate({"s": r, "ds": c})["u"])
    k = int(np.nanargmax(error))
    assert reference.provenance["max_interpolation_error"] == error.reshape(-1)[k]
    assert reference.provenance["max_interpolation_error_at"] == [r.reshape(-1)[k], c.reshape(-1)[k]]
    assert np.count_nonzero(error == error.max()) >= 2  # a tie, resolved alike


def test_the_chunked_measurement_with_exact_integration() -> None:
    # The exact engine rounds a batch's sums in an order that depends on the batch: equal to 1e-15.
    system = paper_system()
    reference = compile_lookup(system, grid=9, chunk_points=10**12)
    chunked = compile_lookup(system, grid=9, chunk_points=101)
    assert chunked.provenance["max_interpolation_error"] == pytest.approx(
        reference.provenance["max_interpolation_error"], abs=1e-15
    )
    np.testing.assert_allclose(chunked.values, reference.values, rtol=0, atol=1e-15)


def test_evaluate_grid_is_the_meshgrid_evaluation() -> None:
    table = compile_lookup(paper_system(), grid=(7, 5))
    rows, cols = np.linspace(-1.2, 1.2, 13), np.linspace(-1.0, 0.7, 9)
    r, c = np.meshgrid(rows, cols, indexing="ij")
    whole = table.evaluate({"s": r, "ds": c})["u"]
    for chunk in (1, 10, 117, 10**6):
        np.testing.assert_array_equal(evaluate_grid(table, rows, cols, chunk_points=chunk), whole)
    swapped = evaluate_grid(table, cols, rows, names=("ds", "s"), chunk_points=5)  # the other axis along rows
    np.testing.assert_array_equal(swapped, whole.T)
    with pytest.raises(FuzzySlideError, match="chunk_points must be at least 1"):
        evaluate_grid(table, rows, cols, chunk_points=0)


def test_compile_reports_progress_to_the_end() -> None:
    calls: list[tuple[int, int]] = []
    compile_lookup(paper_system(), grid=21, chunk_points=5000, progress=lambda d, t: calls.append((d, t)))
    total = 21 * 21 + 161 * 161
    assert calls[-1] == (total, total) and all(t == total for _, t in calls)
    assert [d for d, _ in calls] == sorted(d for d, _ in calls) and len(calls) > 5
    calls.clear()
    compile_lookup(paper_system(), tolerance=0.1, chunk_points=50_000, progress=lambda d, t: calls.append((d, t)))
    assert calls[-1][0] == calls[-1][1] and [d for d, _ in calls] == sorted(d for d, _ in calls)


@pytest.mark.slow
def test_compile_of_a_large_grid_runs_in_bounded_memory(tmp_path: Path) -> None:
    """A regression (one evaluation of the whole refined grid) fails here instead of eating memory."""
    out = tmp_path / "big.csv"
    program = textwrap.dedent(
        f"""
        import resource, sys
        resource.setrlimit(resource.RLIMIT_AS, ({BOUNDED_ADDRESS_SPACE}, {BOUNDED_ADDRESS_SPACE}))
        from fuzzyslide.cli import main
        if sys.argv[1] == "unchunked":  # the limit is meaningful: one chunk of everything fails under it
            from fuzzyslide import load
            from fuzzyslide.lookup import compile_lookup
            try:
                compile_lookup(load({str(SEVEN)!r}), grid={BOUNDED_GRID}, chunk_points=10**12)
            except MemoryError:
                sys.exit(3)
            sys.exit(0)
        sys.exit(main(["compile", {str(SEVEN)!r}, "--grid", "{BOUNDED_GRID}", "-o", {str(out)!r}]))
        """
    )
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
    runs = {}
    for mode in ("chunked", "unchunked"):
        runs[mode] = subprocess.run(
            [sys.executable, "-c", program, mode], capture_output=True, text=True, env=env, timeout=300, check=False
        )
    chunked = runs["chunked"]
    assert chunked.returncode == 0, chunked.stderr[-3000:]
    assert "Traceback" not in chunked.stderr
    assert read_lookup(out).values.shape == (BOUNDED_GRID, BOUNDED_GRID)
    assert runs["unchunked"].returncode == 3, runs["unchunked"].stderr[-3000:]
    assert resource.getrlimit(resource.RLIMIT_AS)[0] != BOUNDED_ADDRESS_SPACE  # only the child was limited
