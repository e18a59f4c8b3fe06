"""The ``fuzzyslide ddmr`` command: registered by the application, its options, its output files."""

from __future__ import annotations

from pathlib import Path

import pytest

from fuzzyslide.cli import main

ROOT = Path(__file__).resolve().parents[1]


def test_cli_tuning_names_the_registered_presets() -> None:
    from fuzzyslide.cli import build_parser
    from fuzzyslide.ddmr.command import PRESET_NAMES
    from fuzzyslide.ddmr.scenarios import TUNINGS

    assert tuple(TUNINGS) == PRESET_NAMES
    ddmr = build_parser()._subparsers._group_actions[0].choices["ddmr"]  # type: ignore[union-attr]
    (action,) = [a for a in ddmr._actions if a.dest == "tuning"]
    assert action.metavar == "paper|smooth|FILE"


@pytest.mark.slow
def test_ddmr_cli_writes_its_outputs(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    import json

    assert main(["ddmr", "--scenario", "disturbed", "--duration", "0.5", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "disturbed" in out and "lookup: paper Table 2" in out
    metrics = json.loads((tmp_path / "metrics.json").read_text())
    assert {  # a 0.5 s run: measured over its second half, and its keys say so
        "rms_position_error_after_0.25s",
        "final_position_error",
        "max_heading_error_after_0.25s",
        "torque_total_variation",
        "diverged",
        "diverged_at",
    } <= set(metrics)
    assert metrics["measured_from_s"] == 0.25 and metrics["not_measured"] is None
    assert "after 0.25 s" in out and "second half" in out
    assert metrics["max_torque_commanded"] <= 5.0 and metrics["max_torque_applied"] <= 8.0
    assert (tmp_path / "disturbed.png").read_bytes()[:4] == b"\x89PNG"
    assert (tmp_path / "disturbed.csv").read_text().startswith("t,x,y,theta")


@pytest.mark.slow
def test_monte_carlo_cli(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    import json

    args = [
        "ddmr",
        "--scenario",
        "uncertain",
        "--monte-carlo",
        "4",
        "--seed",
        "2",
        "--duration",
        "0.3",
        "--workers",
        "2",
        "--out",
        str(tmp_path),
    ]
    assert main(args) == 0
    assert "4 robots (uncertain, seed 2)" in capsys.readouterr().out
    summary = json.loads((tmp_path / "monte-carlo.json").read_text())
    assert summary["robots"] == 4 and "p50" in summary["final_position_error_percentiles"]
    assert (tmp_path / "monte-carlo.png").exists()
    assert main(["ddmr", "--scenario", "all", "--monte-carlo", "2", "--out", str(tmp_path)]) == 2
    assert main(["ddmr", "--monte-carlo", "2", "--workers", "0", "--out", str(tmp_path)]) == 2
    assert "--workers must be at least 1, but got 0" in capsys.readouterr().err


@pytest.mark.slow
def test_compare_runs_every_controller(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    import json

    assert main(["ddmr", "--scenario", "saturated", "--compare", "--duration", "0.5", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    for label in ("lookup: paper Table 2", "PI velocity loop", "SMC, boundary layer"):
        assert label in out
    table = json.loads((tmp_path / "compare.json").read_text())
    assert set(table) == {"saturated/hdfsmc", "saturated/pi", "saturated/smc"}
    assert all(m["max_torque_commanded"] <= 5.0 + 1e-12 for m in table.values())  # the scenario's clip
    assert (tmp_path / "compare-saturated.png").exists()


def test_the_command_is_registered_by_the_application_not_the_library() -> None:
    """The library's command line names the application's module and holds none of its code."""
    from fuzzyslide.cli import build_parser
    from fuzzyslide.cli.registry import APPLICATIONS, COMMANDS

    build_parser()
    assert "fuzzyslide.ddmr.command" in APPLICATIONS
    assert COMMANDS["ddmr"].run.__module__ == "fuzzyslide.ddmr.command"
    assert list(COMMANDS)[-1] == "ddmr"  # after the library's commands in --help, as before
    for path in (ROOT / "fuzzyslide" / "cli").glob("*.py"):
        code = path.read_text(encoding="utf-8")
        assert "run_scenario" not in code and "monte_carlo" not in code, path.name


def test_the_moved_limits_are_importable_from_the_cli_as_before() -> None:
    import fuzzyslide.cli
    from fuzzyslide.ddmr import command

    for name in ("MAX_SAMPLES", "MAX_SUBSTEPS", "MAX_ROBOT_SAMPLES"):
        assert getattr(fuzzyslide.cli, name) == getattr(command, name)
    with pytest.raises(AttributeError, match="has no attribute 'MAX_ROBOTS'"):
        fuzzyslide.cli.MAX_ROBOTS  # noqa: B018


@pytest.mark.slow
def test_building_the_parser_does_not_import_the_simulation() -> None:
    """``fuzzyslide show`` starts as fast as before the registry: the ddmr modules load when ddmr runs."""
    import subprocess
    import sys

    code = (
        "import sys; from fuzzyslide.cli import build_parser; build_parser(); "
        "print(sorted(m for m in sys.modules if m.startswith('fuzzyslide.ddmr')))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "['fuzzyslide.ddmr', 'fuzzyslide.ddmr.command']"
