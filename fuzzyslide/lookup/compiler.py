"""Compiling a two-input fuzzy map onto a lookup table's grid, and measuring the interpolation error.

:func:`compile_lookup` evaluates any :class:`~fuzzyslide.maps.FuzzyMap` of two inputs at the
nodes of a grid (exact there), then on the grid refined :data:`REFINEMENT` times between the
nodes, where it measures how far bilinear interpolation strays from the map.  The grid is
explicit, uniform over the inputs' ranges, the smallest uniform grid that reaches a tolerance
(:data:`TOLERANCE_GRIDS`), or by default: the peaks of the input variables' terms for a map that
has them (a :class:`~fuzzyslide.engine.MamdaniSystem`), :data:`DEFAULT_GRID` uniform points over
each of its ``input_ranges`` for any other (a :class:`~fuzzyslide.lookup.LookupTable` being
resampled, a map of your own).

Grids are evaluated chunk by chunk (:data:`GRID_CHUNK_POINTS` points at a time,
:func:`evaluate_grid`), so that the working memory does not grow with the grid.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Iterator
from typing import Any, NamedTuple

import numpy as np

from .._typing import ArrayLike, FloatArray
from ..engine import MamdaniSystem
from ..errors import ParameterError
from ..maps import FuzzyMap
from ..variable import InputVariable
from .integrity import sha256_of, system_sha256
from .table import LookupTable

__all__ = [
    "DEFAULT_GRID",
    "GRID_CHUNK_POINTS",
    "REFINEMENT",
    "TOLERANCE_GRIDS",
    "Progress",
    "compile_lookup",
    "default_breakpoints",
    "evaluate_grid",
]

REFINEMENT = 8
"""The interpolation error is measured on a grid refined this many times between nodes."""
GRID_CHUNK_POINTS = 1 << 18
"""Points evaluated at once on a grid (the nodes, the refined grid of the error measurement,
``compare``, the surface plot): 262,144.  One point costs about 130 bytes of temporaries
(its coordinates, the engine's inputs, cell codes and sort order, the interpolation's corners
and fractions; measured with ``tracemalloc`` on Table 1), so a chunk needs about 35 MB
whatever the grid, besides the engine's own chunks (``engine.MEMORY_BUDGET``); beyond it only
the results are kept (8 bytes a node; the measurement keeps only its running maximum).
Unchunked, ``compile --grid 1001`` (64 million refined points) took 6.7 GB.  Larger chunks
are no faster (the engine chunks internally anyway)."""
TOLERANCE_GRIDS = (3, 5, 9, 17, 33, 65, 129, 257)
"""Uniform grid sizes tried by ``tolerance`` (nested: each halves the previous spacing)."""
DEFAULT_GRID = 11
"""Points per input of the default grid of a map without input variables (uniform over its
``input_ranges``): the size of the paper's Table 2, and of Table 1's default grid (its eleven peaks)."""


def default_breakpoints(system: FuzzyMap, index: int) -> FloatArray:
    """An input's default breakpoints: its terms' peaks if the map has input variables, else uniform.

    For a map with input variables (a :class:`~fuzzyslide.engine.MamdaniSystem`): the peaks
    (core centres) of the input's terms inside its universe, with the universe's ends.  For
    any other map (a :class:`~fuzzyslide.lookup.LookupTable`, a map of your own), which has no
    terms: :data:`DEFAULT_GRID` equally spaced points from the low to the high end of its
    ``input_ranges[index]`` (both ends included).

    Parameters
    ----------
    system : FuzzyMap
        The map.
    index
        Which input (0-based).

    Returns
    -------
    ndarray, shape (B,)
        Sorted, without duplicates.

    Examples
    --------
    >>> from fuzzyslide.lookup import LookupTable
    >>> from fuzzyslide.paper import paper_system
    >>> default_breakpoints(paper_system(), 0).round(12).tolist()  # the eleven peaks
    [-1.0, -0.8, -0.6, -0.4, -0.2, 0.0, 0.2, 0.4, 0.6, 0.8, 1.0]
    >>> table = LookupTable("e", "de", "u", [-5.0, 5.0], [-1.0, 1.0], [[0.0, 0.0], [0.0, 0.0]])
    >>> default_breakpoints(table, 0).tolist()  # no terms: uniform over the input's range
    [-5.0, -4.0, -3.0, -2.0, -1.0, 0.0, 1.0, 2.0, 3.0, 4.0, 5.0]
    """
    variables = _input_variables(system)
    if variables is None:
        low, high = system.input_ranges[index]
        return np.linspace(low, high, DEFAULT_GRID)
    v = variables[index]
    points = {v.low, v.high, *(mf.core_center() for _, mf in v.terms)}
    return np.array(sorted(p for p in points if v.low <= p <= v.high))


def _input_variables(fuzzy_map: FuzzyMap) -> tuple[InputVariable, ...] | None:
    """The map's input variables (with their terms), if it has them: a rule base does, a table does not."""
    inputs = getattr(fuzzy_map, "inputs", None)
    if isinstance(inputs, tuple) and all(isinstance(v, InputVariable) for v in inputs):
        return inputs
    return None


def _evaluate(fuzzy_map: FuzzyMap, inputs: dict[str, FloatArray], integration: str | None) -> dict[str, FloatArray]:
    """``fuzzy_map.evaluate(inputs)``, with the engine scheme ``integration`` if one is given."""
    if integration is None:
        return fuzzy_map.evaluate(inputs)
    # Not in the protocol: the maps with an engine scheme (MamdaniSystem; LookupTable ignores it) take it.
    return fuzzy_map.evaluate(inputs, integration=integration)  # type: ignore[call-arg]


Progress = Callable[[int, int], None]
"""A progress callback ``(points done, points in all)``."""


class _GridChunk(NamedTuple):
    """Consecutive nodes of a grid, in row-major order."""

    start: int
    """The index of the first."""
    rows: FloatArray
    """Their row coordinates."""
    columns: FloatArray
    """Their column coordinates."""


def _grid_chunks(rows: FloatArray, columns: FloatArray, chunk_points: int) -> Iterator[_GridChunk]:
    """The nodes of the grid ``rows x columns`` in row-major order, ``chunk_points`` at a time."""
    if chunk_points < 1:
        raise ParameterError(f"chunk_points must be at least 1, but got {chunk_points}")
    total = rows.size * columns.size
    for start in range(0, total, chunk_points):
        i, j = np.divmod(np.arange(start, min(total, start + chunk_points)), columns.size)
        yield _GridChunk(start, rows[i], columns[j])


def evaluate_grid(
    system: FuzzyMap,
    rows: ArrayLike,
    columns: ArrayLike,
    *,
    names: tuple[str, str] | None = None,
    output: str | None = None,
    integration: str | None = None,
    chunk_points: int = GRID_CHUNK_POINTS,
    progress: Progress | None = None,
) -> FloatArray:
    """A two-input map's output at every node of a grid, evaluated chunk by chunk (bounded memory).

    Parameters
    ----------
    system : FuzzyMap
        The map (a :class:`~fuzzyslide.engine.MamdaniSystem`, a
        :class:`~fuzzyslide.lookup.LookupTable`, ...).
    rows, columns : array_like, shapes (R,) and (C,)
        The grid's coordinates along the first and the second input.
    names
        The inputs along the rows and the columns (default ``system.input_names``).
    output
        Which output (default the first).
    integration
        Engine scheme (default the system's), for a map whose ``evaluate`` takes one.
    chunk_points
        Nodes evaluated at once (:data:`GRID_CHUNK_POINTS`): the working memory is that
        many points' temporaries, whatever the grid.
    progress
        Called with ``(nodes done, R * C)`` after each chunk.

    Returns
    -------
    ndarray, shape (R, C)
        ``value[i, j]`` at ``(rows[i], columns[j])``: the same as one call of ``evaluate``
        on the whole meshgrid, up to the engine's rounding (a batch's sums may round in the
        last bit differently from another batch's).

    Examples
    --------
    >>> from fuzzyslide.paper import paper_system
    >>> values = evaluate_grid(paper_system(), [-1.0, 0.0, 1.0], [-1.0, 1.0], chunk_points=4)
    >>> values.round(12).tolist()
    [[-0.933333333333, 0.0], [-0.8, 0.8], [0.0, 0.933333333333]]
    """
    r, c = np.asarray(rows, dtype=np.float64).reshape(-1), np.asarray(columns, dtype=np.float64).reshape(-1)
    first, second = names or tuple(system.input_names)
    name = output or system.output_names[0]
    out = np.empty(r.size * c.size)
    for start, x, y in _grid_chunks(r, c, chunk_points):
        out[start : start + x.size] = _evaluate(system, {first: x, second: y}, integration)[name]
        if progress is not None:
            progress(start + x.size, out.size)
    result: FloatArray = out.reshape(r.size, c.size)
    return result


def _refined(axis: FloatArray, refinement: int) -> FloatArray:
    """``axis`` with ``refinement - 1`` equally spaced points added in each interval."""
    steps = np.linspace(0.0, 1.0, refinement + 1)[:-1]
    inner = (axis[:-1, None] + np.diff(axis)[:, None] * steps).reshape(-1)
    return np.append(inner, axis[-1])


def _refined_points(table: LookupTable, refinement: int) -> int:
    """Points of the grid on which :func:`_measure` measures ``table``."""
    return (refinement * (table.row_breakpoints.size - 1) + 1) * (refinement * (table.column_breakpoints.size - 1) + 1)


class _Measured(NamedTuple):
    """The largest interpolation error measured, and where."""

    error: float
    """``max |table - map|`` on the refined grid; NaN if it is NaN everywhere."""
    where: list[float]
    """``[row, column]`` of the first such point in row-major order (NaNs if none)."""


def _measure(
    fuzzy_map: FuzzyMap,
    table: LookupTable,
    integration: str | None,
    refinement: int,
    chunk_points: int = GRID_CHUNK_POINTS,
    progress: Progress | None = None,
) -> _Measured:
    """The largest ``|table - fuzzy_map|`` on the refined grid, and where.  Chunk by chunk: the error
    of one chunk at a time, keeping the running maximum (a later chunk replaces it only if strictly
    larger, so the point is the one a single ``nanargmax`` over the whole grid would find)."""
    rows, cols = _refined(table.row_breakpoints, refinement), _refined(table.column_breakpoints, refinement)
    best, where = math.nan, [math.nan, math.nan]
    total = rows.size * cols.size
    for start, x, y in _grid_chunks(rows, cols, chunk_points):
        live = _evaluate(fuzzy_map, {table.row_input: x, table.column_input: y}, integration)[table.output]
        error = np.abs(table.interpolate(x, y) - live)
        if progress is not None:
            progress(start + x.size, total)
        if np.all(np.isnan(error)):
            continue
        k = int(np.nanargmax(error))
        if not error[k] <= best:  # the first chunk with a number (best is NaN), or strictly larger
            best, where = float(error[k]), [float(x[k]), float(y[k])]
    return _Measured(best, where)


class _Compiled(NamedTuple):
    """A table compiled at some grid, with its measured interpolation error."""

    table: LookupTable
    error: float
    """See :class:`_Measured`."""
    where: list[float]
    """See :class:`_Measured`."""


class _Compiler:
    """Compiles one output of a map at the grids asked for, reporting progress over all of them.

    ``total`` is the points of every grid that may be built (set before building); ``done``
    the points of the grids built so far.
    """

    def __init__(
        self,
        fuzzy_map: FuzzyMap,
        output: str,
        integration: str | None,
        refinement: int,
        chunk_points: int,
        progress: Progress | None,
    ) -> None:
        self.fuzzy_map, self.output, self.integration = fuzzy_map, output, integration
        self.refinement, self.chunk_points, self.progress = refinement, chunk_points, progress
        self.done, self.total = 0, 0

    def report(self, points: int, _: int) -> None:
        """The progress of a grid being built, as progress over all."""
        if self.progress is not None:
            self.progress(self.done + points, self.total)

    def build(self, rows: FloatArray, cols: FloatArray) -> _Compiled:
        """The table on the grid ``rows x cols``, and its interpolation error."""
        values = evaluate_grid(
            self.fuzzy_map,
            rows,
            cols,
            output=self.output,
            integration=self.integration,
            chunk_points=self.chunk_points,
            progress=self.report,
        )
        row, column = self.fuzzy_map.input_names
        table = LookupTable(row, column, self.output, rows, cols, values)
        self.done += values.size
        measured = _measure(self.fuzzy_map, table, self.integration, self.refinement, self.chunk_points, self.report)
        self.done += _refined_points(table, self.refinement)
        return _Compiled(table, *measured)


def _to_tolerance(compiler: _Compiler, tolerance: float) -> _Compiled:
    """The table on the smallest grid of :data:`TOLERANCE_GRIDS` whose measured error is within ``tolerance``."""
    if not tolerance > 0:
        raise ParameterError(f"tolerance must be positive, but got {tolerance}")
    (row_low, row_high), (column_low, column_high) = compiler.fuzzy_map.input_ranges
    refinement = compiler.refinement
    compiler.total = sum(n * n + (refinement * (n - 1) + 1) ** 2 for n in TOLERANCE_GRIDS)
    for n in TOLERANCE_GRIDS:  # read at each call, from this module (tests patch it here)
        candidate = compiler.build(np.linspace(row_low, row_high, n), np.linspace(column_low, column_high, n))
        if candidate.error <= tolerance:
            compiler.report(compiler.total - compiler.done, compiler.total)
            return candidate
    raise ParameterError(
        f"no uniform grid up to {TOLERANCE_GRIDS[-1]}x{TOLERANCE_GRIDS[-1]} reaches tolerance {tolerance}: "
        f"the finest measured {candidate.error:.3g}"
    )


def _axes(
    fuzzy_map: FuzzyMap,
    row_breakpoints: ArrayLike | None,
    column_breakpoints: ArrayLike | None,
    grid: int | tuple[int, int] | None,
) -> tuple[FloatArray, FloatArray]:
    """The row and column breakpoints: explicit, else uniform (``grid``), else the defaults."""
    if grid is not None:
        n, m = (grid, grid) if isinstance(grid, int) else grid
        if n < 2 or m < 2:
            raise ParameterError(f"a grid needs at least 2 points per axis, but got {n}x{m}")

    def axis(given: ArrayLike | None, index: int, count: int) -> FloatArray:
        if given is not None:
            return np.asarray(given, dtype=np.float64)
        if grid is None:
            return default_breakpoints(fuzzy_map, index)
        low, high = fuzzy_map.input_ranges[index]
        return np.linspace(low, high, count)

    n, m = (0, 0) if grid is None else ((grid, grid) if isinstance(grid, int) else grid)
    return axis(row_breakpoints, 0, n), axis(column_breakpoints, 1, m)


def _provenance(
    fuzzy_map: FuzzyMap,
    integration: str | None,
    refinement: int,
    compiled: _Compiled,
    source_path: str | os.PathLike[str] | None,
) -> dict[str, Any]:
    """What a compiled table records of its source: the map, engine, version, error and file."""
    from .. import __version__

    system = fuzzy_map if isinstance(fuzzy_map, MamdaniSystem) else None
    provenance: dict[str, Any] = {"source_name": str(getattr(fuzzy_map, "name", ""))}
    if system is not None:  # another map has no engine settings
        provenance["engine"] = {**system.settings, **({"integration": integration} if integration else {})}
    provenance.update(
        {
            "fuzzyslide_version": __version__,
            "max_interpolation_error": compiled.error,
            "max_interpolation_error_at": compiled.where,
            "error_measured_on": f"grid refined x{refinement} between nodes",
        }
    )
    if source_path is not None:
        digest = None if system is None else system_sha256(system)
        if digest is None:  # not recorded (not a rule base, or not expressible as native TOML): the file's bytes
            provenance["source_sha256"] = sha256_of(source_path)
        else:
            provenance["source_system_sha256"] = digest
        provenance["source_path"] = str(source_path)
    return provenance


def compile_lookup(
    fuzzy_map: FuzzyMap,
    *,
    output: str | None = None,
    row_breakpoints: ArrayLike | None = None,
    column_breakpoints: ArrayLike | None = None,
    grid: int | tuple[int, int] | None = None,
    tolerance: float | None = None,
    integration: str | None = None,
    source_path: str | os.PathLike[str] | None = None,
    refinement: int = REFINEMENT,
    chunk_points: int = GRID_CHUNK_POINTS,
    progress: Progress | None = None,
) -> LookupTable:
    """Compile a two-input fuzzy map onto a grid.

    The nodes, and the grid refined ``refinement`` times between them on which the
    interpolation error is measured, are evaluated ``chunk_points`` at a time
    (:data:`GRID_CHUNK_POINTS`, about 35 MB of temporaries): beyond the table itself
    (8 bytes a node) the memory does not grow with the grid.

    Parameters
    ----------
    fuzzy_map : FuzzyMap
        Exactly two inputs: a :class:`~fuzzyslide.engine.MamdaniSystem`, a
        :class:`LookupTable` (resampled on another grid), or any other map of the
        :class:`~fuzzyslide.maps.FuzzyMap` protocol.
    output
        Which output (default the first).
    row_breakpoints, column_breakpoints : array_like, optional
        Explicit grids; otherwise ``grid`` (uniform ``N`` or ``(N, M)``), otherwise
        the defaults (:func:`default_breakpoints`): the terms' peaks of a map with input
        variables, :data:`DEFAULT_GRID` uniform points over ``input_ranges`` for another map.
    grid : int or (int, int), optional
        A uniform grid over the inputs' ranges (``input_ranges``, a rule base's universes):
        ``N`` points per axis, or ``(N, M)`` (rows, columns); for an axis without explicit
        breakpoints.
    tolerance
        Instead: the smallest uniform grid of :data:`TOLERANCE_GRIDS` whose measured
        interpolation error is below ``tolerance``.
    integration
        Engine scheme used for the values (default the system's), for a map whose
        ``evaluate`` takes one; recorded with the engine settings.
    source_path
        The file that defines ``fuzzy_map`` (loaded without overrides).  For a
        :class:`~fuzzyslide.engine.MamdaniSystem`, recorded with the digest of that system
        (``source_system_sha256``, :func:`system_sha256`, which ``compile --check``
        compares); the system digest is not recorded for a system that native TOML cannot
        express, nor for another map: the SHA-256 of the file's bytes is (``source_sha256``).
    refinement
        Refinement between nodes at which the interpolation error is measured.
    chunk_points
        Points evaluated at once (the working memory is proportional to it).
    progress
        Called with ``(points done, points in all)`` after each chunk of nodes or of the
        refined grid (with ``tolerance``: of every grid that may be tried).

    Returns
    -------
    LookupTable
        Values of shape (R, C), equal to the map's at the nodes; its provenance records
        the engine settings (of a :class:`~fuzzyslide.engine.MamdaniSystem`) and
        ``max_interpolation_error`` (and where).

    Raises
    ------
    ParameterError
        Not two inputs, an unknown output, bad grids, or an unreachable tolerance.

    Examples
    --------
    The paper's system on its term peaks, an 11 x 11 grid (its Table 2), exact at the nodes:

    >>> from fuzzyslide.paper import paper_system
    >>> system = paper_system()
    >>> table = compile_lookup(system)
    >>> table.values.shape
    (11, 11)
    >>> round(float(table.evaluate({"s": -1.0, "ds": -1.0})["u"]), 12)  # -14/15, as the system
    -0.933333333333
    >>> compile_lookup(system, grid=(3, 5)).values.shape
    (3, 5)

    A table resampled on a finer grid (a map without terms: the default is uniform):

    >>> compile_lookup(table, grid=21).values.shape, compile_lookup(table).values.shape
    ((21, 21), (11, 11))
    """
    if len(fuzzy_map.input_names) != 2:
        raise ParameterError(
            f"a lookup table needs a system with exactly two inputs, but it has {len(fuzzy_map.input_names)}"
        )
    name = output or fuzzy_map.output_names[0]
    if name not in fuzzy_map.output_names:
        raise ParameterError(f"unknown output '{name}'; outputs are: {', '.join(fuzzy_map.output_names)}")
    compiler = _Compiler(fuzzy_map, name, integration, refinement, chunk_points, progress)
    if tolerance is not None:
        compiled = _to_tolerance(compiler, tolerance)
    else:
        rows, cols = _axes(fuzzy_map, row_breakpoints, column_breakpoints, grid)
        compiler.total = rows.size * cols.size + (refinement * (rows.size - 1) + 1) * (refinement * (cols.size - 1) + 1)
        compiled = compiler.build(rows, cols)
    table = compiled.table
    return LookupTable(
        table.row_input,
        table.column_input,
        name,
        table.row_breakpoints,
        table.column_breakpoints,
        table.values,
        provenance=_provenance(fuzzy_map, integration, refinement, compiled, source_path),
    )
