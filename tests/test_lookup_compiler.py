"""The compiler takes any two-input FuzzyMap: a rule base, a lookup table being resampled, a map of one's own."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fuzzyslide._typing import ArrayLike, FloatArray
from fuzzyslide.errors import ParameterError
from fuzzyslide.lookup import (
    LookupTable,
    check_lookup,
    compile_lookup,
    default_breakpoints,
    evaluate_grid,
    read_lookup,
    sha256_of,
    write_lookup,
)
from fuzzyslide.lookup.compiler import DEFAULT_GRID
from fuzzyslide.maps import FuzzyMap, PointFunction
from fuzzyslide.paper import paper_system

A, B = 0.75, -1.5
"""The plane ``u = A * e + B * de`` (dyadic: products and sums of dyadic grids are exact)."""
E_AXIS = np.array([-2.0, -1.0, 1.0, 3.0])
DE_AXIS = np.array([-1.0, 0.0, 1.0, 1.5])
"""Non-uniform breakpoints with power-of-two spacings (fractions through a cell are exact), and
ranges whose 11 uniform points are dyadic too."""


def plane(e: ArrayLike, de: ArrayLike) -> FloatArray:
    result: FloatArray = A * np.asarray(e, dtype=np.float64) + B * np.asarray(de, dtype=np.float64)
    return result


def plane_table() -> LookupTable:
    e, de = np.meshgrid(E_AXIS, DE_AXIS, indexing="ij")
    return LookupTable("e", "de", "u", E_AXIS, DE_AXIS, plane(e, de), provenance={"source_name": "plane"})


def assert_the_plane(table: LookupTable, atol: float) -> None:
    e, de = np.meshgrid(table.row_breakpoints, table.column_breakpoints, indexing="ij")
    np.testing.assert_allclose(table.values, plane(e, de), rtol=0, atol=atol)
    assert table.provenance["max_interpolation_error"] <= atol


def test_a_resampled_plane_is_the_plane_on_dyadic_grids() -> None:
    # Bilinear interpolation reproduces a plane; on these grids every operation is exact.
    source = plane_table()
    for grid in (None, 5, (3, 11), (21, 21)):
        table = compile_lookup(source, grid=grid)
        assert_the_plane(table, atol=0.0)
    default = compile_lookup(source)
    assert default.values.shape == (DEFAULT_GRID, DEFAULT_GRID)
    np.testing.assert_array_equal(default.row_breakpoints, np.linspace(-2.0, 3.0, DEFAULT_GRID))
    np.testing.assert_array_equal(default.column_breakpoints, np.linspace(-1.0, 1.5, DEFAULT_GRID))


axes = st.lists(st.floats(0.0, 1.0), min_size=2, max_size=12, unique=True).map(sorted)


@settings(max_examples=40, deadline=None)
@given(rows=axes, columns=axes)
def test_a_resampled_plane_is_the_plane_on_any_grid(rows: list[float], columns: list[float]) -> None:
    low_e, high_e = E_AXIS[0], E_AXIS[-1]
    low_de, high_de = DE_AXIS[0], DE_AXIS[-1]
    r = low_e + (high_e - low_e) * np.array(rows)
    c = low_de + (high_de - low_de) * np.array(columns)
    if np.any(np.diff(r) <= 0) or np.any(np.diff(c) <= 0):  # two fractions that round to one breakpoint
        return
    table = compile_lookup(plane_table(), row_breakpoints=r, column_breakpoints=c, refinement=3)
    assert_the_plane(table, atol=1e-14)


def test_uniform_grids_come_from_input_ranges() -> None:
    table = compile_lookup(plane_table(), grid=(4, 6), refinement=2)
    np.testing.assert_array_equal(table.row_breakpoints, np.linspace(-2.0, 3.0, 4))
    np.testing.assert_array_equal(table.column_breakpoints, np.linspace(-1.0, 1.5, 6))
    tuned = compile_lookup(plane_table(), tolerance=1e-9, refinement=2)  # a plane: the first grid
    assert tuned.values.shape == (3, 3)


def test_a_rule_base_keeps_its_term_peaks_and_a_table_gets_uniform_defaults() -> None:
    system = paper_system()
    peaks = default_breakpoints(system, 1)
    np.testing.assert_array_equal(compile_lookup(system).column_breakpoints, peaks)
    assert peaks.size == 11
    np.testing.assert_array_equal(default_breakpoints(plane_table(), 1), np.linspace(-1.0, 1.5, DEFAULT_GRID))


def test_the_provenance_of_a_resampled_table(tmp_path: Path) -> None:
    source = write_lookup(plane_table(), tmp_path / "plane.csv")
    table = compile_lookup(read_lookup(source), grid=5, source_path=source)
    provenance = table.provenance
    assert provenance["source_name"] == "plane"
    assert "engine" not in provenance  # a table has no engine settings
    assert "source_system_sha256" not in provenance  # not a rule base: the system digest is not recorded
    assert provenance["source_sha256"] == sha256_of(source)
    provenance["source_path"] = "plane.csv"
    lookup = write_lookup(table, tmp_path / "resampled.csv")
    assert check_lookup(lookup).fresh
    source.write_text(source.read_text() + "\n")
    with pytest.raises(ParameterError, match="is a lookup table, not a rule base"):
        check_lookup(lookup)


class Saddle:
    """A map of one's own: the protocol's members only (its evaluate takes no engine scheme)."""

    input_names = ("x", "y")
    output_names = ("z",)
    input_ranges = ((0.0, 2.0), (-1.0, 1.0))

    def evaluate(self, inputs: Mapping[str, ArrayLike] | ArrayLike) -> dict[str, FloatArray]:
        assert isinstance(inputs, Mapping)
        x, y = np.broadcast_arrays(np.asarray(inputs["x"], dtype=float), np.asarray(inputs["y"], dtype=float))
        return {"z": x * y}

    def point_function(self, output: str | None = None) -> PointFunction:
        return lambda x, y: float(x * y)


def test_a_map_of_ones_own() -> None:
    saddle: FuzzyMap = Saddle()
    table = compile_lookup(saddle, grid=3, refinement=2)
    np.testing.assert_array_equal(table.values, np.outer([0.0, 1.0, 2.0], [-1.0, 0.0, 1.0]))
    assert table.provenance["max_interpolation_error"] == 0.0  # bilinear is exact on x * y
    assert table.provenance["source_name"] == ""
    np.testing.assert_array_equal(evaluate_grid(saddle, [1.0], [0.5, 1.0]), [[0.5, 1.0]])
    with pytest.raises(ParameterError, match="unknown output 'u'; outputs are: z"):
        compile_lookup(saddle, output="u")
