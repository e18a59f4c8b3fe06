"""The data of a fit: target points from arrays or mappings, and :func:`read_data` for a CSV file."""

from __future__ import annotations

import csv
import io
import math
import os
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

import numpy as np

from .._typing import ArrayLike, FloatArray
from ..engine import MamdaniSystem
from ..errors import ParameterError

if TYPE_CHECKING:
    from _csv import Reader as _CsvReader

__all__ = ["read_data"]


def _columns(
    given: Mapping[str, ArrayLike] | ArrayLike, names: Sequence[str], what: str, source: str
) -> tuple[FloatArray, ...]:
    """One float array per name, from a mapping or an (N, len(names)) array; finite, same length."""
    if isinstance(given, Mapping):
        missing = [n for n in names if n not in given]
        extra = [str(k) for k in given if k not in names]
        if missing or extra:
            parts = ([f"missing {', '.join(missing)}"] if missing else []) + (
                [f"unknown {', '.join(extra)}"] if extra else []
            )
            raise ParameterError(f"{source}: {what} must be exactly {', '.join(names)}; {'; '.join(parts)}")
        try:
            arrays = [np.asarray(given[n], dtype=np.float64).reshape(-1) for n in names]
        except (TypeError, ValueError) as exc:
            raise ParameterError(f"{source}: {what} must be arrays of numbers: {exc}") from None
    else:
        try:
            matrix = np.asarray(given, dtype=np.float64)
        except (TypeError, ValueError) as exc:
            raise ParameterError(f"{source}: {what} must be a mapping or an array of numbers: {exc}") from None
        if matrix.ndim == 1 and len(names) == 1:
            matrix = matrix.reshape(-1, 1)
        if matrix.ndim != 2 or matrix.shape[1] != len(names):
            raise ParameterError(
                f"{source}: {what} must have shape (N, {len(names)}) (columns {', '.join(names)}), "
                f"but got shape {matrix.shape}"
            )
        arrays = [matrix[:, k] for k in range(len(names))]
    lengths = {a.size for a in arrays}
    if len(lengths) > 1:
        sizes = ", ".join(f"{n}: {a.size}" for n, a in zip(names, arrays, strict=True))
        raise ParameterError(f"{source}: {what} must all have the same number of points, but got {sizes}")
    for name, array in zip(names, arrays, strict=True):
        bad = ~np.isfinite(array)
        if bad.any():
            first = int(np.flatnonzero(bad)[0])
            raise ParameterError(
                f"{source}: {what[:-1]} '{name}' must be finite, but point {first} is {array[first]} "
                f"({int(bad.sum())} non-finite values)"
            )
    return tuple(arrays)


def read_data(
    path: str | os.PathLike[str], system: MamdaniSystem
) -> tuple[dict[str, FloatArray], dict[str, FloatArray]]:
    """Read a CSV of data points for :func:`fit`: a header row, then one row of numbers per point.

    The header must name every input and every output of ``system`` exactly once, in any order,
    and nothing else.  Blank lines are skipped.

    Parameters
    ----------
    path : str or os.PathLike
        The CSV file (a regular file, at most 256 MiB).
    system : MamdaniSystem
        The system to be fitted: its input and output names are the expected columns.

    Returns
    -------
    inputs : dict of str to ndarray, shape (N,)
        One column per input.
    targets : dict of str to ndarray, shape (N,)
        One column per output.

    Raises
    ------
    ParameterError
        Naming the file, the line and the column: an empty file, a missing, unknown or repeated
        column, a row of the wrong length, a field that is not a finite number, no data rows.
    OSError
        If the file cannot be read.

    Examples
    --------
    >>> import os, tempfile
    >>> from fuzzyslide.paper import paper_system
    >>> path = os.path.join(tempfile.mkdtemp(), "data.csv")
    >>> with open(path, "w") as handle:
    ...     _ = handle.write("u,s,ds\\n0.5,0.1,0.2\\n-0.5,-0.1,-0.2\\n")
    >>> inputs, targets = read_data(path, paper_system())
    >>> inputs["ds"].tolist(), targets["u"].tolist()
    ([0.2, -0.2], [0.5, -0.5])
    >>> with open(path, "w") as handle:
    ...     _ = handle.write("s,ds,u,u\\n0,0,0,0\\n")
    >>> try:
    ...     read_data(path, paper_system())
    ... except ValueError as exc:  # a ParameterError
    ...     print(str(exc).replace(path, "data.csv"))
    data.csv: line 1: column 'u' appears more than once
    """
    from .._io import MAX_DATA_FILE_BYTES, read_input_text

    where = os.fspath(path)
    text = read_input_text(path, limit=MAX_DATA_FILE_BYTES)
    inputs, outputs = list(system.input_names), list(system.output_names)
    with io.StringIO(text, newline="") as handle:
        reader = csv.reader(handle)
        columns = _read_header(reader, where, inputs, outputs)
        rows = _read_rows(reader, where, columns)
    if not rows:
        raise ParameterError(f"{where}: no data rows after the header; expected one row per data point")
    data = np.array(rows, dtype=np.float64)
    return (
        {n: data[:, columns.index(n)].copy() for n in inputs},
        {n: data[:, columns.index(n)].copy() for n in outputs},
    )


def _read_header(reader: _CsvReader, where: str, inputs: Sequence[str], outputs: Sequence[str]) -> list[str]:
    """The column names of the first non-blank row: every input and output once, and nothing else."""
    expected = f"the inputs {', '.join(inputs)} and the outputs {', '.join(outputs)}"
    header = next(reader, None)
    while header is not None and not any(h.strip() for h in header):
        header = next(reader, None)
    if header is None:
        raise ParameterError(f"{where}: empty file; expected a header row naming {expected}")
    header_line = reader.line_num
    columns = [h.strip() for h in header]
    for name in dict.fromkeys(columns):
        if columns.count(name) > 1:
            raise ParameterError(f"{where}: line {header_line}: column '{name}' appears more than once")
    missing = [n for n in (*inputs, *outputs) if n not in columns]
    unknown = [c for c in columns if c not in inputs and c not in outputs]
    if missing or unknown:
        parts = []
        if missing:
            roles = [f"'{n}' ({'input' if n in inputs else 'output'})" for n in missing]
            parts.append(f"missing column{'s' if len(missing) > 1 else ''} {', '.join(roles)}")
        if unknown:
            parts.append(f"unknown column{'s' if len(unknown) > 1 else ''} {', '.join(repr(c) for c in unknown)}")
        raise ParameterError(
            f"{where}: line {header_line}: {'; '.join(parts)}; expected a column for each of {expected}"
        )
    return columns


def _read_rows(reader: _CsvReader, where: str, columns: Sequence[str]) -> list[list[float]]:
    """The remaining non-blank rows as finite numbers, one per column."""
    rows: list[list[float]] = []
    for row in reader:
        if not any(field.strip() for field in row):
            continue
        line = reader.line_num
        if len(row) != len(columns):
            raise ParameterError(f"{where}: line {line}: expected {len(columns)} fields, found {len(row)}")
        values = []
        for name, text_value in zip(columns, row, strict=True):
            try:
                value = float(text_value)
            except ValueError:
                raise ParameterError(
                    f"{where}: line {line}, column '{name}': expected a number, found {text_value.strip()!r}"
                ) from None
            if not math.isfinite(value):
                raise ParameterError(
                    f"{where}: line {line}, column '{name}': expected a finite number, found {text_value.strip()}"
                )
            values.append(value)
        rows.append(values)
    return rows
