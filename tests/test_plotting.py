"""The rule-base figures (terms, surface, table, difference) and the DC-motor example's: readable.

Each builder returns its Figure; :mod:`tests.figures` checks the labels and units, that no legend
covers data and that no tick labels collide.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest

from fuzzyslide import plotting
from fuzzyslide.engine import MamdaniSystem
from fuzzyslide.files import load
from fuzzyslide.lookup import read_lookup
from tests.figures import UNIT, readability_problems

ROOT = Path(__file__).resolve().parents[1]
TABLE1 = ROOT / "rulebases" / "hdfsmc-table1.toml"
TABLE2 = ROOT / "rulebases" / "paper-table2.csv"
SURFACE_GRID = 21
"""Points per axis of the test surfaces: the layout, not the values, is under test."""


def _table1() -> MamdaniSystem:
    system = load(TABLE1)
    assert isinstance(system, MamdaniSystem)
    return system


def _close(figure: Any) -> None:
    import matplotlib.pyplot as plt

    plt.close(figure)


@pytest.mark.parametrize(
    "build",
    [
        pytest.param(lambda: plotting.terms_figure(_table1(), samples=101), id="terms"),
        pytest.param(lambda: plotting.surface_figure(load(TABLE1), grid=SURFACE_GRID), id="surface"),
        pytest.param(lambda: plotting.surface_figure(read_lookup(TABLE2), grid=SURFACE_GRID), id="surface-lookup"),
        pytest.param(lambda: plotting.table_figure(_table1()), id="table"),
    ],
)
@pytest.mark.slow
def test_rule_base_figures_are_readable(build: Any) -> None:
    figure = build()
    try:
        assert readability_problems(figure) == []
    finally:
        _close(figure)


@pytest.mark.slow
def test_the_difference_map_is_readable_and_marks_its_maximum() -> None:
    x = np.linspace(-1.0, 1.0, 11)
    difference = np.abs(np.subtract.outer(x, x))
    figure = plotting.difference_figure([x, x], difference, ["s", "ds"], title="|s - ds|", value_label="|Δu| (–)")
    try:
        assert readability_problems(figure) == []
        assert "max 2 at s = -1, ds = 1" in figure.axes[0].get_title()
    finally:
        _close(figure)


def test_the_terms_are_named_on_their_curves_not_in_a_legend() -> None:
    system = _table1()
    figure = plotting.terms_figure(system, samples=101)
    try:
        for ax, variable in zip(figure.axes, [*system.inputs, *system.outputs], strict=True):
            assert ax.get_legend() is None
            assert [text.get_text() for text in ax.texts] == list(variable.term_names)
    finally:
        _close(figure)


def test_a_universe_other_than_the_normalized_one_is_in_rule_base_units() -> None:
    from fuzzyslide import InputVariable, triangular_partition

    variable = InputVariable("temperature", 0.0, 80.0, triangular_partition(["cold", "hot"], 0.0, 80.0))
    assert plotting.axis_label("temperature", variable) == "temperature (rule-base units)"
    assert plotting.axis_label("s", low=-1.0, high=1.0) == "s (normalized, –)"
    assert UNIT.search(plotting.axis_label("temperature", variable))


@pytest.mark.slow
def test_plot_commands_still_write_pngs(tmp_path: Path) -> None:
    for kind, write in (
        ("terms", lambda p: plotting.plot_terms(_table1(), p, samples=51)),
        ("surface", lambda p: plotting.plot_surface(load(TABLE1), p, grid=11)),
        ("table", lambda p: plotting.plot_table(_table1(), p)),
    ):
        path = write(tmp_path / f"{kind}.png")
        assert path.read_bytes()[:4] == b"\x89PNG"


@pytest.mark.slow
def test_the_dc_motor_example_figure_is_readable() -> None:
    from tests.test_examples import _example

    example = _example("dc_motor")  # type: ignore[no-untyped-call]
    runs = {"FSMC (lookup)": example.run(example.fsmc_controller("lookup"), 0.5), "PI": example.run(example.PI(), 0.5)}
    figure = example.figure(runs)
    try:
        assert readability_problems(figure) == []
    finally:
        _close(figure)
