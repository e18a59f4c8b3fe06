"""The command line: exit codes, messages, files."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from fuzzyslide import __version__
from fuzzyslide.cli import main


def test_demo_prints_the_node_table(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["demo"]) == 0
    out = capsys.readouterr().out
    assert "121 rules, integration exact" in out
    assert "-0.933" in out and " 0.933" in out
    assert "odd symmetry" in out


@pytest.mark.slow
def test_demo_writes_a_png(tmp_path: Path) -> None:
    target = tmp_path / "surface.png"
    assert main(["demo", "-o", str(target)]) == 0
    assert target.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # no temporary left behind


def test_bad_option_values_are_clear_errors(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["demo", "--integration", "simpson"]) == 2
    err = capsys.readouterr().err
    assert "fuzzyslide demo: error: integration must be 'exact', 'linspace:N' or 'midpoint:N', but got 'simpson'" in err
    assert "Traceback" not in err


def test_unwritable_output_is_a_clear_error(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["demo", "-o", str(tmp_path / "missing" / "s.png")]) == 2
    err = capsys.readouterr().err
    assert "fuzzyslide demo: error:" in err and "missing" in err


def test_usage_errors_and_help(capsys: pytest.CaptureFixture[str]) -> None:
    assert main([]) == 2
    assert main(["frobnicate"]) == 2
    assert main(["--help"]) == 0
    assert "demo" in capsys.readouterr().out


@pytest.mark.slow
def test_module_entry_point() -> None:
    result = subprocess.run(
        [sys.executable, "-m", "fuzzyslide", "--version"], capture_output=True, text=True, check=False
    )
    assert result.returncode == 0
    assert result.stdout.strip() == f"fuzzyslide {__version__}"


def test_the_commands_come_from_the_registry_in_the_order_of_help() -> None:
    from fuzzyslide.cli import build_parser
    from fuzzyslide.cli.registry import COMMANDS

    parser = build_parser()
    choices = parser._subparsers._group_actions[0].choices  # type: ignore[union-attr]
    expected = ["demo", "rulebase", "show", "check", "eval", "convert", "generate", "fit", "plot", "compile", "compare"]
    assert list(choices) == list(COMMANDS) == [*expected, "ddmr"]
    assert choices["show"].description == "Print variables, terms, operators and the rule matrix."


def test_a_command_name_is_registered_once() -> None:
    from fuzzyslide.cli.registry import COMMANDS, register_command

    before = dict(COMMANDS)
    with pytest.raises(ValueError, match="command 'show' is registered already"):
        register_command("show", lambda parser: None, lambda args: 0, help="again")
    assert before == COMMANDS


def test_a_registered_command_runs_through_main(capsys: pytest.CaptureFixture[str]) -> None:
    """An application's command gets the library's dispatch: its errors become one message and exit 2."""
    from fuzzyslide.cli.registry import COMMANDS, register_command
    from fuzzyslide.errors import ParameterError

    def run(args: object) -> int:
        raise ParameterError("no greeting given")

    register_command("hello", lambda parser: parser.add_argument("--name"), run, help="say hello")
    try:
        assert main(["hello", "--name", "x"]) == 2
        assert capsys.readouterr().err == "fuzzyslide hello: error: no greeting given\n"
    finally:
        del COMMANDS["hello"]
