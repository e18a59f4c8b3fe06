"""Hostile inputs (issue 13, first part): each case here once gave a traceback, a hang, a
memory blow-up, injected code or an unsafe file; each must now give exit status 2 with a
one-line message naming the file (and the line or key), or be written and read back intact.

Time and memory are bounded so that a regression fails instead of hanging the suite or
eating the machine: every test runs under an alarm (:data:`HOSTILE_SECONDS`), and the
cases that once allocated gigabytes or read endless devices (``test_bounded_*``) run again
in a child pytest limited to :data:`BOUNDED_ADDRESS_SPACE` bytes by ``RLIMIT_AS``.
"""

from __future__ import annotations

import errno
import json
import math
import os
import re
import resource
import shlex
import shutil
import signal
import stat
import subprocess
import sys
import textwrap
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from fuzzyslide import InputVariable, MamdaniSystem, OutputVariable, Triangle
from fuzzyslide._io import MAX_RULEBASE_BYTES, atomic_output, atomic_write_text, read_input_bytes
from fuzzyslide.cli import main
from fuzzyslide.errors import FileError, FuzzySlideError
from fuzzyslide.files import load, save
from fuzzyslide.fis import FIS_NAME_RULE
from fuzzyslide.fll import FLL_NAME_RULE, FLL_TEXT_RULE
from fuzzyslide.lookup import LookupTable, compile_lookup, read_lookup, write_lookup
from fuzzyslide.paper import paper_system
from fuzzyslide.rulebase import dumps, loads
from fuzzyslide.rules import MAX_RULE_NESTING, STATEMENT_WORD_RULE, Proposition, Rule, RuleSyntaxError, RuleTable

REPO = Path(__file__).resolve().parent.parent
RULEBASES = REPO / "rulebases"
TABLE1 = RULEBASES / "hdfsmc-table1.toml"
TIPPER = Path(__file__).parent / "data" / "tipper.fis"

HOSTILE_SECONDS = 5.0
"""Alarm per test: each case takes well under a second; a hang or an endless read fails at
this time instead of stalling the suite (generous, for a machine shared by several jobs)."""

BOUNDED_ADDRESS_SPACE = 2 << 30
"""RLIMIT_AS of the child pytest that runs ``test_bounded_*``: 2 GiB.  pytest with numpy and
matplotlib maps about 200 MB; the regressions guarded against asked for 8 GB and 22 GiB."""

BOUNDED_PROCESS_SECONDS = 120.0
"""Wall-clock limit of that child process (its own tests are under the alarm too)."""

INSIDE_BOUNDED = os.environ.get("FUZZYSLIDE_HOSTILE_BOUNDED") == "1"

C_FLAGS = ("-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic")
"""The header must compile warning-free under these (issue 13)."""

C_AGREEMENT = 1e-12
"""|C - Python| allowed: the C code does interpolate's operations in its order, but finds the
cell by bisection where Python computes it on uniform axes, so at a node the two may use
neighbouring cells, which agree to rounding (values here are O(1))."""

needs_cc = pytest.mark.skipif(shutil.which("cc") is None, reason="no C compiler (cc) on this machine")
bounded = pytest.mark.skipif(
    not INSIDE_BOUNDED, reason="memory-hungry if it regresses: run by test_memory_hungry_cases_in_a_bounded_process"
)


class HostileTimeout(Exception):
    """A hostile test ran over :data:`HOSTILE_SECONDS` (a hang or an endless loop)."""


@pytest.fixture(autouse=True)
def _alarm(request: pytest.FixtureRequest) -> Iterator[None]:
    if request.node.name.startswith("test_memory_hungry_cases"):  # waits for its child, with its own limit
        yield
        return

    def expire(signum: int, frame: object) -> None:
        raise HostileTimeout(f"{request.node.name} ran over {HOSTILE_SECONDS} s")

    previous = signal.signal(signal.SIGALRM, expire)
    signal.setitimer(signal.ITIMER_REAL, HOSTILE_SECONDS)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def fails_cleanly(capsys: pytest.CaptureFixture[str], argv: list[str], *named: str) -> str:
    """``main(argv)`` exits 2 with a message naming ``named``, and no traceback."""
    status = main(argv)
    err = capsys.readouterr().err
    assert status == 2, err
    assert "Traceback" not in err
    assert err.startswith(f"fuzzyslide {argv[0]}: error: "), err
    for text in named:
        assert text in err, (text, err)
    return err


# --------------------------------------------------------------------------------------
# 3. Limits on what a file can make us allocate, and only regular files are read
# --------------------------------------------------------------------------------------


@pytest.mark.skipif(INSIDE_BOUNDED, reason="this is the bounded process")
@pytest.mark.slow
def test_memory_hungry_cases_in_a_bounded_process() -> None:
    def limit() -> None:
        resource.setrlimit(resource.RLIMIT_AS, (BOUNDED_ADDRESS_SPACE, BOUNDED_ADDRESS_SPACE))

    env = {**os.environ, "FUZZYSLIDE_HOSTILE_BOUNDED": "1", "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"}
    result = subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", __file__, "-k", "test_bounded_"],
        cwd=REPO,
        env=env,
        preexec_fn=limit,
        stdin=subprocess.DEVNULL,
        capture_output=True,
        text=True,
        timeout=BOUNDED_PROCESS_SECONDS,
        check=False,
    )
    assert result.returncode == 0, result.stdout[-4000:] + result.stderr[-2000:]
    assert " passed" in result.stdout and "skipped" not in result.stdout, result.stdout[-2000:]


@bounded
@pytest.mark.parametrize(
    ("line", "value"),
    [("NumInputs=2", "NumInputs=1e9"), ("NumInputs=2", "NumInputs=inf"), ("NumOutputs=1", "NumOutputs=1e9")],
)
def test_bounded_fis_counts(tmp_path: Path, capsys: pytest.CaptureFixture[str], line: str, value: str) -> None:
    path = tmp_path / "counts.fis"
    path.write_text(TIPPER.read_text().replace(line, value))
    err = fails_cleanly(capsys, ["show", str(path)], str(path), "line ", "MAX_FIS_VARIABLES", value.split("=")[1])
    assert len(err.splitlines()) == 1  # no follow-on noise about the rule lines


@bounded
@pytest.mark.parametrize("scheme", ["linspace:1000000000", "linspace:99999999999999999999", "midpoint:" + "9" * 5000])
def test_bounded_integration_sample_counts(tmp_path: Path, capsys: pytest.CaptureFixture[str], scheme: str) -> None:
    path = tmp_path / "samples.toml"
    path.write_text(TABLE1.read_text().replace('integration = "exact"', f'integration = "{scheme}"'))
    fails_cleanly(capsys, ["show", str(path)], str(path), "operators.integration", "MAX_INTEGRATION_SAMPLES")
    fails_cleanly(capsys, ["eval", str(TABLE1), "--integration", scheme, "--input", "s=0", "--input", "ds=0"])


def _lookup_recording(tmp_path: Path, source_path: Any) -> Path:
    table = compile_lookup(paper_system(), grid=3, source_path=TABLE1)
    path = tmp_path / "table.json"
    write_lookup(table, path)
    data = json.loads(path.read_text())
    data["source_path"] = source_path
    path.write_text(json.dumps(data))
    return path


@bounded
@pytest.mark.parametrize("device", ["/dev/zero", "/dev/stdin"])
def test_bounded_lookup_source_is_a_device(tmp_path: Path, capsys: pytest.CaptureFixture[str], device: str) -> None:
    path = _lookup_recording(tmp_path, device)
    reading, writing = os.pipe()  # /dev/stdin: a pipe that never ends (reading it would block)
    saved = os.dup(0)
    os.dup2(reading, 0)
    try:
        fails_cleanly(capsys, ["compile", "--check", str(path)], str(path), "source_path", "expected a regular file")
    finally:
        os.dup2(saved, 0)
        for descriptor in (saved, reading, writing):
            os.close(descriptor)


@pytest.mark.parametrize("value", [3, 1.5, ["a.toml"], {"path": "a.toml"}, True])
def test_lookup_source_path_of_the_wrong_type(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], value: object
) -> None:
    path = _lookup_recording(tmp_path, value)
    fails_cleanly(capsys, ["compile", "--check", str(path)], str(path), "source_path: expected a string, but found")


@pytest.mark.parametrize("suffix", [".toml", ".fll", ".fis", ".csv", ".json"])
def test_a_fifo_is_refused_without_blocking(tmp_path: Path, capsys: pytest.CaptureFixture[str], suffix: str) -> None:
    fifo = tmp_path / f"pipe{suffix}"
    os.mkfifo(fifo)  # no writer: opening it for reading without O_NONBLOCK would block forever
    argv = ["show", str(fifo)] if suffix in (".toml", ".fll", ".fis") else ["eval", str(fifo), "--input", "s=0"]
    fails_cleanly(capsys, argv, str(fifo), "expected a regular file, but found a FIFO")


def test_a_fifo_of_points_and_a_directory_are_refused(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    fifo = tmp_path / "points.csv"
    os.mkfifo(fifo)
    fails_cleanly(capsys, ["eval", str(TABLE1), "--csv", str(fifo)], str(fifo), "found a FIFO")
    folder = tmp_path / "folder.toml"
    folder.mkdir()
    fails_cleanly(capsys, ["show", str(folder)], str(folder), "found a directory")


def test_files_over_the_size_limit_are_refused(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    huge = tmp_path / "huge.toml"
    with huge.open("wb") as handle:  # sparse: no disk used, no bytes read
        handle.truncate(MAX_RULEBASE_BYTES + 1)
    fails_cleanly(capsys, ["show", str(huge)], str(huge), f"expected at most {MAX_RULEBASE_BYTES} bytes")
    small = tmp_path / "small.toml"
    small.write_bytes(b"x" * 11)
    with pytest.raises(FileError, match="expected at most 10 bytes"):
        read_input_bytes(small, limit=10)
    assert read_input_bytes(small, limit=11) == b"x" * 11


# --------------------------------------------------------------------------------------
# 4. Tracebacks that are now messages
# --------------------------------------------------------------------------------------


def _fll_text() -> str:
    from fuzzyslide.fll import dumps_fll

    return dumps_fll(paper_system())


def test_fll_empty_activation_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    text = _fll_text()
    assert "  activation: General\n" in text
    path = tmp_path / "empty.fll"
    path.write_text(text.replace("  activation: General\n", "  activation:\n"))
    number = text.splitlines().index("  activation: General") + 1
    fails_cleanly(capsys, ["show", str(path)], str(path), f"line {number}", "activation: expected General")


DEEP = 400
"""Parentheses of the deeply nested rule (about 1200 parser calls: a RecursionError before)."""


def _deep_rule() -> str:
    return "if " + "(" * DEEP + "s is NB" + ")" * DEEP + " then u is ZE"


def test_deeply_nested_rules(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(RuleSyntaxError, match=f"nested at most {MAX_RULE_NESTING} deep"):
        Rule.parse(_deep_rule())
    nested = "if " + "not (" * MAX_RULE_NESTING + "s is NB" + ")" * MAX_RULE_NESTING + " then u is ZE"
    assert str(Rule.parse(nested)).count("not (") == MAX_RULE_NESTING  # the limit itself is fine
    toml = tmp_path / "deep.toml"
    toml.write_text(TABLE1.read_text() + f"\n[rules]\nstatements = [{json.dumps(_deep_rule())}]\n")
    fails_cleanly(capsys, ["show", str(toml)], str(toml), "rules.statements[0]", "MAX_RULE_NESTING")
    fll = tmp_path / "deep.fll"
    text = _fll_text() + f"  rule: {_deep_rule()}\n"
    fll.write_text(text)
    fails_cleanly(capsys, ["show", str(fll)], str(fll), f"line {len(text.splitlines())}", "MAX_RULE_NESTING")


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("[1, 2, 3]", "expected a JSON object of the lookup's keys, but found an array"),
        ('"a lookup"', "expected a JSON object of the lookup's keys, but found a string"),
        ("3", "expected a JSON object of the lookup's keys, but found a number"),
        ("[" * 100_000 + "]" * 100_000, "nested"),
        ('{"values": ' + "[" * 100_000 + "]" * 100_000 + "}", "nested"),
    ],
    ids=["list", "string", "number", "deep", "deep-values"],
)
def test_json_lookups_that_are_not_objects(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], text: str, expected: str
) -> None:
    path = tmp_path / "table.json"
    path.write_text(text)
    fails_cleanly(capsys, ["eval", str(path), "--input", "s=0", "--input", "ds=0"], str(path), expected)


def test_csv_lookups_with_a_quoted_field_spanning_lines(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    lines = (RULEBASES / "hdfsmc-table1.lookup.csv").read_text().splitlines()
    first = next(k for k, line in enumerate(lines) if not line.startswith("#")) + 1  # the first row of values
    lines[first] = '"' + lines[first]
    path = tmp_path / "quoted.csv"
    path.write_text("\n".join(lines) + "\n")
    fails_cleanly(capsys, ["eval", str(path), "--input", "s=0", "--input", "ds=0"], str(path), f"line {first + 1}")
    lines[first] = lines[first][1:]
    lines.insert(0, "# source_name: " + "[" * 100_000)
    path.write_text("\n".join(lines) + "\n")
    fails_cleanly(capsys, ["eval", str(path), "--input", "s=0", "--input", "ds=0"], str(path), "line 1", "nested")


def test_ctrl_c_ends_with_130_and_one_line(monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    def interrupted(*args: object, **kwargs: object) -> None:
        raise KeyboardInterrupt

    monkeypatch.setattr("fuzzyslide.files.load", interrupted)
    assert main(["show", str(TABLE1)]) == 130
    err = capsys.readouterr().err
    assert err == "fuzzyslide show: interrupted\n"


@pytest.mark.slow
def test_a_broken_pipe_is_quiet(tmp_path: Path) -> None:
    command = [sys.executable, "-m", "fuzzyslide", "show", str(TABLE1)]
    child = subprocess.Popen(command, cwd=REPO, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    assert child.stdout is not None and child.stderr is not None
    child.stdout.close()  # the reader is gone before the first write: EPIPE, deterministically
    err = child.stderr.read()
    child.stderr.close()
    assert child.wait(timeout=30) == 141, err  # 128 + SIGPIPE, as `yes | head -1` reports
    assert err == b""
    shell = subprocess.run(
        ["bash", "-c", f"set -o pipefail; {shlex.join(command)} | head -1"],
        cwd=REPO,
        capture_output=True,
        timeout=30,
        check=False,
    )
    assert shell.stderr == b"" and shell.stdout.startswith(b"hdfsmc-table1:") and shell.returncode in (0, 141)


# --------------------------------------------------------------------------------------
# 2. Atomic writes
# --------------------------------------------------------------------------------------


def _write_figure(path: Path) -> None:
    import matplotlib.pyplot as plt

    from fuzzyslide.plotting import save_figure

    figure, _ = plt.subplots(figsize=(1, 1))
    save_figure(figure, path)


WRITERS: dict[str, Callable[[Path], object]] = {
    "text": lambda path: atomic_write_text(path, "new\n"),
    "figure": _write_figure,
}


def _leftovers(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if p.name.endswith(".tmp"))


@pytest.mark.parametrize("writer", WRITERS)
@pytest.mark.parametrize("umask", [0o022, 0o027, 0o077])
def test_new_files_get_the_umask_mode(tmp_path: Path, writer: str, umask: int) -> None:
    path = tmp_path / "new.out"
    previous = os.umask(umask)  # process-wide: restored at once, nothing else runs meanwhile
    try:
        WRITERS[writer](path)
    finally:
        os.umask(previous)
    assert stat.S_IMODE(path.stat().st_mode) == 0o666 & ~umask
    assert _leftovers(tmp_path) == []


@pytest.mark.parametrize("writer", WRITERS)
def test_a_replaced_file_keeps_its_mode_and_a_symlink_is_written_through(tmp_path: Path, writer: str) -> None:
    target = tmp_path / "real.out"
    target.write_text("old\n")
    target.chmod(0o640)
    WRITERS[writer](target)
    assert stat.S_IMODE(target.stat().st_mode) == 0o640 and target.read_bytes() != b"old\n"
    target.write_text("old\n")
    target.chmod(0o604)
    (tmp_path / "sub").mkdir()
    link = tmp_path / "sub" / "link.out"
    link.symlink_to(Path("..") / "real.out")  # relative, from another folder
    WRITERS[writer](link)
    assert link.is_symlink() and os.readlink(link) == str(Path("..") / "real.out")
    assert target.read_bytes() != b"old\n" and stat.S_IMODE(target.stat().st_mode) == 0o604
    dangling = tmp_path / "dangling.out"
    dangling.symlink_to("created.out")
    WRITERS[writer](dangling)
    assert dangling.is_symlink() and (tmp_path / "created.out").is_file()
    assert _leftovers(tmp_path) == [] and _leftovers(tmp_path / "sub") == []


def test_only_regular_files_are_written_over(tmp_path: Path) -> None:
    fifo = tmp_path / "pipe.csv"
    os.mkfifo(fifo)
    with pytest.raises(FileError, match="expected a regular file to replace, but found a FIFO"):
        atomic_write_text(fifo, "x")
    assert stat.S_ISFIFO(os.stat(fifo).st_mode) and _leftovers(tmp_path) == []


def test_errors_name_the_users_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "no" / "such" / "dir" / "out.csv"
    err = fails_cleanly(capsys, ["compile", str(TABLE1), "-o", str(out)], str(out), "No such file or directory")
    assert ".tmp" not in err
    target = tmp_path / "full.csv"
    target.write_text("old\n")

    def fill_the_disk() -> None:
        with atomic_output(target) as stream:
            stream.write(b"partial")
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))  # what a full disk makes write() raise

    with pytest.raises(OSError, match="No space left on device") as caught:
        fill_the_disk()
    assert caught.value.filename == str(target) and caught.value.errno == errno.ENOSPC
    assert target.read_text() == "old\n" and _leftovers(tmp_path) == []


@pytest.mark.slow
def test_a_file_too_large_for_the_disk_quota_names_the_file(tmp_path: Path) -> None:
    """A real write error from the kernel (EFBIG under RLIMIT_FSIZE, as ENOSPC on a full disk)."""
    out = tmp_path / "out.csv"
    script = textwrap.dedent(
        f"""
        import resource, signal, sys
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # write() fails with EFBIG instead of a kill
        resource.setrlimit(resource.RLIMIT_FSIZE, (4096, 4096))
        from fuzzyslide.cli import main
        sys.exit(main(["compile", {str(TABLE1)!r}, "-o", {str(out)!r}, "--grid", "41"]))
        """
    )
    result = subprocess.run(
        [sys.executable, "-c", script], cwd=REPO, capture_output=True, text=True, timeout=60, check=False
    )
    assert result.returncode == 2, result.stderr
    assert result.stderr.strip() == f"fuzzyslide compile: error: File too large: {out}"
    assert not out.exists() and _leftovers(tmp_path) == []


@pytest.mark.slow
def test_sigterm_during_a_write_removes_the_temporary_file(tmp_path: Path) -> None:
    target = tmp_path / "out.csv"
    target.write_text("old\n")
    script = textwrap.dedent(
        f"""
        import sys, time
        from fuzzyslide._io import atomic_output
        with atomic_output({str(target)!r}) as stream:
            stream.write(b"partial")
            stream.flush()
            print("writing", flush=True)
            time.sleep(60)  # a writer that blocks
        """
    )
    child = subprocess.Popen([sys.executable, "-c", script], cwd=REPO, stdout=subprocess.PIPE, text=True)
    assert child.stdout is not None
    try:
        assert child.stdout.readline() == "writing\n"
        assert len(_leftovers(tmp_path)) == 1  # the temporary file exists while it writes
        child.send_signal(signal.SIGTERM)
        assert child.wait(timeout=30) == -signal.SIGTERM  # re-raised: the process ends by the signal
    finally:
        if child.poll() is None:
            child.kill()
        child.stdout.close()
    assert _leftovers(tmp_path) == [] and target.read_text() == "old\n"


# --------------------------------------------------------------------------------------
# 1. The C header: warning-free where unused, no injection, valid identifiers
# --------------------------------------------------------------------------------------

INJECTION = "x */ int injected = 1; /*"


def _cc(folder: Path, *args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(["cc", *C_FLAGS, *args], cwd=folder, capture_output=True, text=True, timeout=60, check=False)


def _comment_values(header: str) -> dict[str, Any]:
    """The provenance lines ``* "key": json`` of a header's comment, decoded."""
    values = {}
    for line in header.split("*/", 1)[0].splitlines():
        match = re.match(r'^ \* ("(?:[^"\\]|\\.)*"): (.*)$', line)
        if match:
            values[json.loads(match.group(1))] = json.loads(match.group(2))
    return values


@needs_cc
def test_c_header_included_but_not_called_compiles_warning_free(tmp_path: Path) -> None:
    header = tmp_path / "table.h"
    rulebase = tmp_path / "named.toml"
    rulebase.write_text(TABLE1.read_text().replace('name = "hdfsmc-table1"', f"name = {json.dumps(INJECTION)}"))
    assert main(["compile", str(rulebase), "-o", str(header), "--format", "c", "--grid", "5"]) == 0
    text = header.read_text()
    assert _comment_values(text)["source_name"] == INJECTION  # escaped, and readable back
    unit = tmp_path / "unit.c"
    unit.write_text('#include "table.h"\n#include "table.h"\nint unrelated(void);\nint unrelated(void) { return 0; }\n')
    result = _cc(tmp_path, "-c", "unit.c", "-o", "unit.o")
    assert result.returncode == 0, result.stderr
    probe = tmp_path / "probe.c"
    probe.write_text('#include "table.h"\nint probe(void);\nint probe(void) { return injected; }\n')
    result = _cc(tmp_path, "-c", "probe.c", "-o", "probe.o")
    assert result.returncode != 0 and "injected" in result.stderr  # the header defines no `injected`


HOSTILE_TABLES = [
    ("s", "ds", "u", "u_lookup", "s_value", "ds_value"),
    (INJECTION, "int", INJECTION, "x_int_injected_1_lookup", "x_int_injected_1_value", "column_int_value"),
    ("9 lives", "é\n\x00*/", "double", "lookup_double_lookup", "row_9_lives_value", "column_value"),
    ("s-1", "s_1", "__out__", "out_lookup", "s_1_row_value", "s_1_column_value"),
    ("a??/", "b\\", "??=", "lookup_lookup", "a_value", "b_value"),
]


@needs_cc
@pytest.mark.parametrize("method", ["bilinear", "nearest"])
@pytest.mark.parametrize(("row", "column", "output", "function", "x", "y"), HOSTILE_TABLES)
@pytest.mark.slow
def test_c_header_with_hostile_names_compiles_and_agrees_with_evaluate(
    tmp_path: Path, method: str, row: str, column: str, output: str, function: str, x: str, y: str
) -> None:
    rng = np.random.default_rng(13)
    values = rng.uniform(-1.0, 1.0, (4, 5))
    values[2, 3] = np.nan  # where no rule fires
    table = LookupTable(
        row,
        column,
        output,
        np.array([-1.0, -0.25, 0.5, 1.0]),  # not uniform: bisection and search agree
        np.linspace(-2.0, 2.0, 5),  # uniform: Python computes the cell
        values,
        method,  # type: ignore[arg-type]
        provenance={"source_name": INJECTION + "\n#define x 1 ??/", "source_path": "../a */ b.toml"},
    )
    header = tmp_path / "table.h"
    write_lookup(table, header, format="c")
    text = header.read_text()
    assert f"static inline double {function}(double {x}, double {y})" in text
    recorded = _comment_values(text)  # the names, escaped, read back from the comment
    assert (recorded["row_input"], recorded["column_input"], recorded["output"]) == (row, column, output)
    assert (recorded["source_name"], recorded["source_path"]) == (INJECTION + "\n#define x 1 ??/", "../a */ b.toml")
    assert all(ord(c) < 128 and (c.isprintable() or c == "\n") for c in text)
    points = [(a, b) for a in (-1.5, -1.0, -0.6, -0.25, 0.1, 0.5, 0.77, 1.0, 3.0) for b in (-9.0, -1.3, 0.0, 0.4, 2.0)]
    points += [(math.nan, 0.0), (0.0, math.nan)]
    literal = ", ".join(f"{{{_c_number(a)}, {_c_number(b)}}}" for a, b in points)
    program = tmp_path / "main.c"
    program.write_text(
        f'#include <math.h>\n#include <stdio.h>\n#include "table.h"\n'
        f"static const double points[][2] = {{{literal}}};\n"
        "int main(void)\n{\n    unsigned k;\n"
        "    for (k = 0; k < sizeof points / sizeof points[0]; k++)\n"
        f'        printf("%.17g\\n", {function}(points[k][0], points[k][1]));\n'
        "    return 0;\n}\n"
    )
    result = _cc(tmp_path, "main.c", "-o", "main", "-lm")
    assert result.returncode == 0, result.stderr
    run = subprocess.run([str(tmp_path / "main")], capture_output=True, text=True, timeout=30, check=True)
    ours = np.array([float(v) for v in run.stdout.split()])
    expected = table.evaluate(np.array(points))[output]
    np.testing.assert_allclose(ours, expected, rtol=0, atol=C_AGREEMENT, equal_nan=True)
    assert np.isnan(ours[-2:]).all()


def _c_number(value: float) -> str:
    return "NAN" if math.isnan(value) else repr(value)


# --------------------------------------------------------------------------------------
# 1. Names reaching FIS, FLL and TOML text: read back the same, or refused by the format's rule
# --------------------------------------------------------------------------------------

HOSTILE_NAMES = [
    "a\nb",
    "it's",
    'say "hi"',
    "x]",
    "[Input1]",
    "#x",
    "%x",
    "a b",
    " padded ",
    "(x)",
    "a=b",
    "x */ y",
    "tab\there",
    "nul\x00",
    "esc\x1b[0m",
    "del\x7f",
    "line\u2028sep",
    "é",
    "if",
    "with",
    "back\\slash",
    "",
]
VARIABLE_NAMES = ["if", "is", "then", "with", "and", "or", "not", "é", "int"]  # variable names are identifiers
RULES = {"toml": (STATEMENT_WORD_RULE,), "fll": (FLL_NAME_RULE, FLL_TEXT_RULE), "fis": (FIS_NAME_RULE,)}


def _named_system(where: str, name: str) -> MamdaniSystem:
    variable = name if where == "variable" else "s"
    term = name if where == "term" else "lo"
    low, high = Triangle(-1.0, 0.0, 1.0), Triangle(0.0, 1.0, 2.0)
    source = InputVariable(variable, 0.0, 1.0, {term: low, "hi": high}, out_of_range="clip")
    target = OutputVariable("u", 0.0, 1.0, {"lo": low, "hi": high})
    rules = [
        Rule(Proposition(variable, term), (Proposition("u", "lo"),)),
        Rule(Proposition(variable, "hi"), (Proposition("u", "hi"),), 0.5),
    ]
    return MamdaniSystem([source], [target], rules, name=name if where == "system" else "hostile")


CASES = [
    (fmt, where, name)
    for fmt in RULES
    for where in ("system", "variable", "term")
    for name in (VARIABLE_NAMES if where == "variable" else HOSTILE_NAMES)
    if not (where == "term" and name == "")  # a term name must be non-empty (refused when built)
]


@pytest.mark.parametrize(("fmt", "where", "name"), CASES, ids=[f"{f}-{w}-{n!r}" for f, w, n in CASES])
@pytest.mark.slow
def test_written_names_read_back_the_same_or_are_refused(tmp_path: Path, fmt: str, where: str, name: str) -> None:
    system = _named_system(where, name)
    path = tmp_path / f"hostile.{fmt}"
    try:
        save(system, path)
    except FuzzySlideError as exc:
        message = str(exc)
        assert repr(name) in message and any(rule in message for rule in RULES[fmt]), message
        assert not path.exists() and _leftovers(tmp_path) == []
        assert not (fmt == "toml" and where == "system")  # TOML strings hold any name
        return
    back = load(path)
    assert isinstance(back, MamdaniSystem)
    # An unnamed system is written as 'fuzzyslide' to FLL and FIS (both formats want a name).
    assert back.name == (system.name or ("fuzzyslide" if fmt != "toml" else ""))
    assert [(v.name, v.term_names) for v in (*back.inputs, *back.outputs)] == [
        (v.name, v.term_names) for v in (*system.inputs, *system.outputs)
    ]
    assert [str(r) for r in back.rules] == [str(r) for r in system.rules]
    grid = {system.input_names[0]: np.linspace(0.0, 1.0, 11)}
    np.testing.assert_array_equal(back.evaluate(grid)["u"], system.evaluate(grid)["u"])


def test_toml_keeps_any_string_outside_rule_statements(tmp_path: Path) -> None:
    terms = [name for name in HOSTILE_NAMES if name]
    low = Triangle(-1.0, 0.0, 1.0)
    source = InputVariable("s", 0.0, 1.0, dict.fromkeys(terms, low), out_of_range="clip")
    other = InputVariable("ds", 0.0, 1.0, {"z": low}, out_of_range="clip")
    target = OutputVariable("u", 0.0, 1.0, dict.fromkeys(terms, low))
    table = RuleTable("s", "ds", "u", tuple(terms), ("z",), tuple((t,) for t in reversed(terms)))
    hostile = "".join(HOSTILE_NAMES)
    system = MamdaniSystem([source, other], [target], [table], name=hostile, description=hostile)
    text = dumps(system, header=f"from {hostile}\nsecond line\x00\x1b")
    back = loads(text)
    assert (back.name, back.description) == (hostile, hostile)
    assert back.inputs[0].term_names == tuple(terms) and back.outputs[0].term_names == tuple(terms)
    assert back.rule_tables[0].cells == table.cells
    lookup = tmp_path / "hostile.csv"
    write_lookup(compile_lookup(system, grid=3), lookup)  # the names reach the CSV header too
    assert read_lookup(lookup).provenance["source_name"] == hostile
