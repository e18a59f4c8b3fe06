"""Lookup tables: a two-input system compiled onto a grid, interpolated, saved, exported to C.

A fuzzy PD or sliding-mode controller usually runs as a 2-D table (the paper's Table 2).
:func:`compile_lookup` evaluates a system on a grid (exact at the nodes) and measures
how far bilinear interpolation strays from live inference between them;
:class:`LookupTable` interpolates vectorized, clamps outside the grid (saturation),
and offers the same ``evaluate`` interface as :class:`~fuzzyslide.engine.MamdaniSystem`,
so a controller can take either.

Files are self-describing: CSV with a commented header (readable in a spreadsheet), or
JSON.  Both record which axis is which, the breakpoints, the interpolation method, what
happens outside the grid, a digest of all these (:attr:`LookupTable.values_sha256`,
checked when the file is read), the source rule base (path relative to the lookup file,
and a digest of the system it defines, :func:`system_sha256`), the engine settings, the
fuzzyslide version and the measured maximum interpolation error.

Compiling evaluates the system chunk by chunk (:data:`GRID_CHUNK_POINTS` points at a
time), so that its working memory does not grow with the grid.
"""

from __future__ import annotations

import bisect
import csv
import hashlib
import io
import json
import math
import os
import re
import reprlib
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any, Literal

import numpy as np

from ._inputs import real_array
from ._io import (
    MAX_DATA_FILE_BYTES,
    NESTING_REPORTED,
    atomic_write_text,
    nesting_line,
    read_input_bytes,
    read_input_text,
)
from ._typing import ArrayLike, FloatArray, IntArray
from .engine import MamdaniSystem
from .errors import EvaluationError, FuzzySlideError, ParameterError, RuleBaseError

__all__ = [
    "LookupCheck",
    "LookupTable",
    "check_lookup",
    "compile_lookup",
    "default_breakpoints",
    "evaluate_grid",
    "read_lookup",
    "sha256_of",
    "system_sha256",
    "write_lookup",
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
FORMAT_VERSION = 2
"""``format_version`` of the lookup files written: 2 records ``values_sha256`` (1, before, did
not).  A file of version 2 or later without it lost it (edited or corrupted); a file of
version 1, or without a version, is read without a check of its values."""
VALUES_DIGEST_TAG = "fuzzyslide-lookup-values-v1"
"""First item of the canonical form digested by :attr:`LookupTable.values_sha256`."""
_CANONICAL_NAN = 0x7FF8000000000000
"""The bits every NaN is digested as (the quiet NaN that ``float('nan')`` gives)."""
TOLERANCE_GRIDS = (3, 5, 9, 17, 33, 65, 129, 257)
"""Uniform grid sizes tried by ``tolerance`` (nested: each halves the previous spacing)."""
UNIFORM_TOLERANCE = 1e-12
"""Breakpoints whose spacings agree to this (relative) are uniform: the index is then computed, not searched."""

Method = Literal["bilinear", "nearest"]


def _axis_plan(axis: FloatArray) -> tuple[bool, float]:
    """Whether the breakpoints are uniform (to :data:`UNIFORM_TOLERANCE`) and 1 / first spacing."""
    steps = np.diff(axis)
    return bool(np.all(np.abs(steps - steps[0]) <= UNIFORM_TOLERANCE * steps[0])), 1.0 / float(steps[0])


_C_KEYWORDS = frozenset(
    {
        "auto",
        "break",
        "case",
        "char",
        "const",
        "continue",
        "default",
        "do",
        "double",
        "else",
        "enum",
        "extern",
        "float",
        "for",
        "goto",
        "if",
        "inline",
        "int",
        "long",
        "register",
        "restrict",
        "return",
        "short",
        "signed",
        "sizeof",
        "static",
        "struct",
        "switch",
        "typedef",
        "union",
        "unsigned",
        "void",
        "volatile",
        "while",
        "alignas",
        "alignof",
        "bool",
        "constexpr",
        "false",
        "nullptr",
        "static_assert",
        "thread_local",
        "true",
        "typeof",
        "typeof_unqual",
    }
)
"""C99 and C23 keywords (C11's ``_Keywords`` start with ``_``, which :func:`_c_identifier` never does)."""


def _c_identifier(name: str, fallback: str) -> str:
    """``name`` as a C identifier ``[A-Za-z_][A-Za-z0-9_]*``.

    Each run of other characters becomes one ``_``; no leading or trailing ``_`` (names
    beginning with ``_`` are reserved); a name beginning with a digit or a keyword gets
    ``fallback_`` before it; ``fallback`` if nothing is left.
    """
    text = re.sub(r"[^A-Za-z0-9]+", "_", name).strip("_") or fallback
    return f"{fallback}_{text}" if text[0].isdigit() or text in _C_KEYWORDS else text


def _c_comment(value: Any) -> str:
    """``value`` as JSON that is safe inside a C block comment.

    JSON escapes line breaks, control and non-ASCII characters; a ``/`` next to a ``*``
    becomes ``\\u002f`` (no ``*/`` or ``/*`` can form), a ``?`` before a ``?`` becomes
    ``\\u003f`` (no trigraph) and DEL ``\\u007f``.  The result is still valid JSON, for the
    same value (these characters only occur inside JSON strings).
    """
    text = re.sub(r"/(?=\*)|(?<=\*)/", r"\\u002f", json.dumps(value))
    return re.sub(r"\?(?=\?)", r"\\u003f", text).replace("\x7f", "\\u007f")


def _c_double(value: float) -> str:
    """A C99 double constant (``NAN`` and ``INFINITY`` from ``<math.h>`` for the non-finite)."""
    if math.isnan(value):
        return "NAN"
    if math.isinf(value):
        return "INFINITY" if value > 0 else "-INFINITY"
    return repr(float(value))


def _printable(name: str) -> str:
    """``name`` with its non-printable characters (line breaks, controls) as Python escapes."""
    return name if name.isprintable() else "".join(c if c.isprintable() else repr(c)[1:-1] for c in name)


def _locate_scalar(axis: list[float], x: float, uniform: bool, inverse_step: float) -> tuple[int, float]:
    """:meth:`LookupTable._locate` for one float, operation for operation."""
    n = len(axis)
    clamped = min(max(x, axis[0]), axis[-1])
    if uniform:
        index = min(int(min(max((x - axis[0]) * inverse_step, 0.0), n - 1)), n - 2)
    else:
        index = min(max(bisect.bisect_right(axis, clamped) - 1, 0), n - 2)
    low = axis[index]
    return index, (clamped - low) / (axis[index + 1] - low)


def sha256_of(path: str | os.PathLike[str]) -> str:
    """SHA-256 of a file's bytes, hex.

    Parameters
    ----------
    path
        The file.

    Returns
    -------
    str
        64 lowercase hexadecimal digits.

    Raises
    ------
    OSError
        If the file cannot be read.

    Examples
    --------
    >>> import os, tempfile
    >>> path = os.path.join(tempfile.mkdtemp(), "empty.toml")
    >>> open(path, "w").close()
    >>> sha256_of(path)  # of no bytes at all
    'e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855'
    """
    return hashlib.sha256(read_input_bytes(path)).hexdigest()


def system_sha256(system: MamdaniSystem) -> str | None:
    """SHA-256 of the system a rule base defines, hex: what a lookup records as ``source_system_sha256``.

    The canonical form is the native TOML text :func:`fuzzyslide.rulebase.dumps` writes
    for the system, without header comments, encoded as UTF-8: it is deterministic (a
    fixed order of keys and sections, every number by ``repr``), so the comments, the
    whitespace, the key order and the number spelling (``1`` or ``1.0``) of the file do not
    count, and every change of a variable, range, term, rule, weight, operator, name or
    description does.

    Parameters
    ----------
    system
        The system.

    Returns
    -------
    str or None
        64 lowercase hexadecimal digits; None if the system cannot be written as native
        TOML (a name that cannot appear in a rule statement), in which case a lookup
        records the SHA-256 of the file's bytes instead (``source_sha256``).

    Examples
    --------
    >>> from fuzzyslide.paper import paper_system
    >>> from fuzzyslide.rulebase import dumps, loads
    >>> text = dumps(paper_system())
    >>> commented = "# my notes\\n" + text.replace("[operators]", "[operators]  # min-max")
    >>> system_sha256(loads(commented)) == system_sha256(loads(text))
    True
    """
    from .rulebase import dumps

    try:
        text = dumps(system)
    except (FuzzySlideError, TypeError):
        return None
    return hashlib.sha256(text.encode("utf-8", "surrogatepass")).hexdigest()


@dataclass(frozen=True)
class LookupTable:
    """A 2-D table ``values[i, j]`` at ``(row_breakpoints[i], column_breakpoints[j])``.

    Parameters
    ----------
    row_input, column_input
        Names of the inputs along the rows (first axis) and the columns.
    output
        Name of the output.
    row_breakpoints : ndarray, shape (R,)
    column_breakpoints : ndarray, shape (C,)
        Strictly increasing, at least two each.
    values : ndarray, shape (R, C)
    method
        ``"bilinear"`` (default) or ``"nearest"``.
    provenance
        Free-form record of where the table comes from (written to its file).

    Raises
    ------
    ParameterError
        If an axis has fewer than two values or is not strictly increasing, ``values``
        does not have shape (R, C), ``method`` is unknown or the two inputs share a name.

    Examples
    --------
    A table of ``u = e + de`` (bilinear interpolation reproduces it exactly), clamped
    outside the grid:

    >>> import numpy as np
    >>> table = LookupTable("e", "de", "u", np.array([0.0, 1.0]), np.array([0.0, 2.0]),
    ...                     np.array([[0.0, 2.0], [1.0, 3.0]]))
    >>> float(table.evaluate({"e": 0.5, "de": 1.0})["u"])
    1.5
    >>> table.evaluate(np.array([[1.0, 2.0], [5.0, 5.0]]))["u"].tolist()  # a node, then clamped
    [3.0, 3.0]
    """

    row_input: str
    column_input: str
    output: str
    row_breakpoints: FloatArray
    column_breakpoints: FloatArray
    values: FloatArray
    method: Method = "bilinear"
    provenance: dict[str, Any] = field(default_factory=dict, compare=False)

    def __post_init__(self) -> None:
        rows = np.asarray(self.row_breakpoints, dtype=np.float64)
        cols = np.asarray(self.column_breakpoints, dtype=np.float64)
        values = np.asarray(self.values, dtype=np.float64)
        problems = []
        for name, axis in (("row_breakpoints", rows), ("column_breakpoints", cols)):
            if axis.ndim != 1 or axis.size < 2:
                problems.append(f"{name}: expected at least 2 values, but got shape {axis.shape}")
            elif not np.all(np.isfinite(axis)) or not np.all(np.diff(axis) > 0):
                problems.append(f"{name}: expected finite, strictly increasing values, but got {axis.tolist()}")
        if values.shape != (rows.size, cols.size):
            problems.append(f"values: expected shape ({rows.size}, {cols.size}), but got {values.shape}")
        if self.method not in ("bilinear", "nearest"):
            problems.append(f"method: expected 'bilinear' or 'nearest', but got {self.method!r}")
        if self.row_input == self.column_input:
            problems.append(f"the two inputs must differ, but both are '{self.row_input}'")
        if problems:
            raise ParameterError("lookup table: " + "; ".join(problems))
        for name, array in (("row_breakpoints", rows), ("column_breakpoints", cols), ("values", values)):
            array.setflags(write=False)
            object.__setattr__(self, name, array)
        object.__setattr__(self, "_rows_list", rows.tolist())
        object.__setattr__(self, "_cols_list", cols.tolist())
        object.__setattr__(self, "_row_plan", _axis_plan(rows))
        object.__setattr__(self, "_column_plan", _axis_plan(cols))

    @cached_property
    def _values_list(self) -> list[list[float]]:
        """The values as Python floats for :meth:`_scalar`: made at its first call (32 bytes a
        value, four times the array: not for a table that is only compiled and written)."""
        values: list[list[float]] = self.values.tolist()
        return values

    @cached_property
    def values_sha256(self) -> str:
        """SHA-256 of what the table computes, hex: written to its files, checked when they are read.

        The canonical form digested is, in this order:

        1. the JSON text ``["fuzzyslide-lookup-values-v1", row_input, column_input, output,
           method, "clamp", R, C]`` (Python's ``json.dumps`` with ``separators=(",", ":")``:
           ASCII, non-ASCII characters as ``\\u`` escapes), then a line feed, as ASCII bytes;
        2. the R row breakpoints, the C column breakpoints, then the R x C values row by row
           (``values[0][0], values[0][1], ...``), each as an IEEE 754 float64, little-endian;
           every NaN as the bits ``0x7ff8000000000000`` (whatever its sign and payload).

        So the names, the grid, every value, the method and the outside policy count (a
        value written ``0.5`` or ``0.50`` is the same value); the provenance (source,
        engine settings, measured error) does not.

        Examples
        --------
        >>> import numpy as np
        >>> table = LookupTable("e", "de", "u", np.array([0.0, 1.0]), np.array([0.0, 2.0]),
        ...                     np.array([[0.0, 2.0], [1.0, 3.0]]))
        >>> table.values_sha256[:16]
        '1eb440b05fd6bcac'
        >>> edited = LookupTable("e", "de", "u", table.row_breakpoints, table.column_breakpoints,
        ...                      np.array([[0.0, 2.0], [1.0, 3.5]]))
        >>> edited.values_sha256 == table.values_sha256
        False
        """
        rows, cols = self.values.shape
        names = [VALUES_DIGEST_TAG, self.row_input, self.column_input, self.output, self.method, "clamp", rows, cols]
        digest = hashlib.sha256(json.dumps(names, separators=(",", ":")).encode("ascii") + b"\n")
        for array in (self.row_breakpoints, self.column_breakpoints, self.values):
            data = np.ascontiguousarray(array, dtype="<f8")
            nan = np.isnan(data)
            if nan.any():
                data = data.copy()
                data.view("<u8")[nan] = _CANONICAL_NAN
            digest.update(data.data)  # the bytes, without a copy (C-contiguous)
        return digest.hexdigest()

    # --- the system-like interface

    @property
    def input_names(self) -> tuple[str, str]:
        """``(row_input, column_input)``."""
        return (self.row_input, self.column_input)

    @property
    def output_names(self) -> tuple[str]:
        """``(output,)``."""
        return (self.output,)

    @property
    def input_ranges(self) -> tuple[tuple[float, float], tuple[float, float]]:
        """``(low, high)`` of the row and column breakpoints (outside, the table clamps)."""
        rows, columns = self.row_breakpoints, self.column_breakpoints
        return ((float(rows[0]), float(rows[-1])), (float(columns[0]), float(columns[-1])))

    def point_function(self, output: str | None = None) -> Callable[[float, float], float]:
        """``f(row, column) -> float``: the table at one point, in plain floats.

        The same operations in the same order as :meth:`interpolate`, so that a point and a
        batch agree bit for bit, without numpy's per-call cost.

        Parameters
        ----------
        output : str, optional
            The table's output (its only one); checked if given.

        Returns
        -------
        callable
            ``f(row_value, column_value) -> float``.

        Raises
        ------
        EvaluationError
            If ``output`` is not the table's output.

        Examples
        --------
        >>> import numpy as np
        >>> table = LookupTable("e", "de", "u", np.array([0.0, 1.0]), np.array([0.0, 2.0]),
        ...                     np.array([[0.0, 2.0], [1.0, 3.0]]))
        >>> table.point_function()(0.5, 2.0)
        2.5
        """
        if output is not None and output != self.output:
            raise EvaluationError(f"'{output}' is not an output of the map; its output is {self.output}")
        return self._scalar

    @property
    def name(self) -> str:
        """The source system's name, if recorded."""
        return str(self.provenance.get("source_name", ""))

    def evaluate(
        self, inputs: Mapping[str, ArrayLike] | ArrayLike, *, integration: str | None = None
    ) -> dict[str, FloatArray]:
        """Interpolate at many points at once; outside the grid the nearest edge is used (clamping).

        Parameters
        ----------
        inputs
            Mapping of the two input names to scalars or arrays (broadcast to shape S),
            or an array of shape (N, 2) (row input first).
        integration
            Ignored (accepted for interface compatibility with systems).

        Returns
        -------
        dict of str to ndarray of shape S
            ``{output: values}``; NaN where an input is NaN.

        Raises
        ------
        EvaluationError
            If the mapping's names are not exactly the two inputs, its arrays do not
            broadcast, or an array does not have shape (N, 2) or (2,).

        Examples
        --------
        >>> import numpy as np
        >>> table = LookupTable("e", "de", "u", np.array([0.0, 1.0]), np.array([0.0, 2.0]),
        ...                     np.array([[0.0, 2.0], [1.0, 3.0]]))
        >>> table.evaluate({"e": [0.0, 0.5], "de": 2.0})["u"].tolist()
        [2.0, 2.5]
        """
        if type(inputs) is dict and len(inputs) == 2:
            x, y = inputs.get(self.row_input), inputs.get(self.column_input)
            if type(x) is float and type(y) is float:
                return {self.output: np.asarray(self._scalar(x, y))}
        rows, cols = self._arrays(inputs)
        return {self.output: self.interpolate(rows, cols)}

    def _arrays(self, inputs: Mapping[str, ArrayLike] | ArrayLike) -> tuple[FloatArray, FloatArray]:
        if isinstance(inputs, Mapping):
            names = set(self.input_names)
            if set(inputs) != names:
                missing = sorted(names - set(inputs))
                extra = sorted(str(k) for k in set(inputs) - names)
                raise EvaluationError(
                    f"inputs must be exactly {self.row_input}, {self.column_input}; missing {missing}, unknown {extra}"
                )
            row = real_array(inputs[self.row_input], f"input '{self.row_input}'")
            column = real_array(inputs[self.column_input], f"input '{self.column_input}'")
            try:
                x, y = np.broadcast_arrays(row, column)
            except ValueError as exc:
                raise EvaluationError(f"input arrays do not broadcast to one shape: {exc}") from None
            return x, y
        matrix = real_array(inputs, "the input array", self.input_names)
        if matrix.ndim == 2 and matrix.shape[1] == 2:
            return matrix[:, 0], matrix[:, 1]
        if matrix.shape == (2,):
            return matrix[0], matrix[1]
        raise EvaluationError(f"an input array must have shape (N, 2) or (2,), but got {matrix.shape}")

    def _scalar(self, x: float, y: float) -> float:
        """One point in plain Python (no array overhead), with the same operations in the same
        order as :meth:`interpolate`, so that a scalar call and a batch agree bit for bit."""
        if math.isnan(x) or math.isnan(y):
            return math.nan
        v = self._values_list
        i, t = _locate_scalar(self._rows_list, x, *self._row_plan)  # type: ignore[attr-defined]
        j, u = _locate_scalar(self._cols_list, y, *self._column_plan)  # type: ignore[attr-defined]
        if self.method == "nearest":
            return float(v[i + (t >= 0.5)][j + (u >= 0.5)])
        low, high = v[i], v[i + 1]
        a = low[j] + (low[j + 1] - low[j]) * u
        b = high[j] + (high[j + 1] - high[j]) * u
        return float(a + (b - a) * t)

    @staticmethod
    def _locate(axis: FloatArray, x: FloatArray, uniform: bool, inverse_step: float) -> tuple[IntArray, FloatArray]:
        """Cell index (clamped to the grid) and the fraction of the way through the cell."""
        clamped = np.clip(x, axis[0], axis[-1])
        if uniform:
            # The index is arithmetic; the fraction is measured from the true breakpoint,
            # so it is exactly 0 or 1 at the nodes.
            position = x - axis[0]
            position *= inverse_step
            np.clip(position, 0.0, axis.size - 1, out=position)
            index = position.astype(np.intp)
            np.minimum(index, axis.size - 2, out=index)
        else:
            index = np.searchsorted(axis, clamped, side="right") - 1
            np.clip(index, 0, axis.size - 2, out=index)
        low = axis[index]
        clamped -= low
        clamped /= axis[index + 1] - low
        return index, clamped

    def interpolate(self, rows: ArrayLike, columns: ArrayLike) -> FloatArray:
        """Interpolated values at ``(rows[k], columns[k])``, any broadcastable shapes.

        Exact at the nodes; clamped outside the grid; NaN where an input is NaN.

        Parameters
        ----------
        rows : array_like
            Values of the row input.
        columns : array_like
            Values of the column input, broadcastable with ``rows`` to a shape S.

        Returns
        -------
        ndarray, shape S

        Examples
        --------
        >>> import numpy as np
        >>> table = LookupTable("e", "de", "u", np.array([0.0, 1.0]), np.array([0.0, 2.0]),
        ...                     np.array([[0.0, 2.0], [1.0, 3.0]]))
        >>> table.interpolate([0.0, 0.5, 9.0, np.nan], [2.0, 1.0, 9.0, 0.0]).tolist()
        [2.0, 1.5, 3.0, nan]
        """
        x, y = np.broadcast_arrays(np.asarray(rows, dtype=np.float64), np.asarray(columns, dtype=np.float64))
        shape = x.shape
        x, y = x.reshape(-1), y.reshape(-1)
        nan = np.isnan(x) | np.isnan(y)
        if nan.any():
            x, y = np.where(nan, self.row_breakpoints[0], x), np.where(nan, self.column_breakpoints[0], y)
        i, t = self._locate(self.row_breakpoints, x, *self._row_plan)  # type: ignore[attr-defined]
        j, u = self._locate(self.column_breakpoints, y, *self._column_plan)  # type: ignore[attr-defined]
        v = self.values
        if self.method == "nearest":
            out = v[i + (t >= 0.5), j + (u >= 0.5)]
        else:
            flat = v.reshape(-1)
            base = i * v.shape[1]
            base += j
            v00 = flat.take(base)
            v01 = flat.take(base + 1)
            base += v.shape[1]
            v10 = flat.take(base)
            v11 = flat.take(base + 1)
            # Interpolate along the columns, then the rows: a + u (b - a) form, exact at the nodes.
            v01 -= v00
            v01 *= u
            v00 += v01
            v11 -= v10
            v11 *= u
            v10 += v11
            v10 -= v00
            v10 *= t
            v00 += v10
            out = v00
        if nan.any():
            out[nan] = np.nan
        result: FloatArray = out.reshape(shape)
        return result

    # --- files

    def _header(self) -> dict[str, Any]:
        return {
            "format": "fuzzyslide-lookup",
            "format_version": FORMAT_VERSION,
            "row_input": self.row_input,
            "column_input": self.column_input,
            "output": self.output,
            "axes": "values[i][j] is at row_input = row_breakpoints[i], column_input = column_breakpoints[j]",
            "method": self.method,
            "outside": "clamp",
            "values_sha256": self.values_sha256,
            **{k: v for k, v in self.provenance.items() if k not in ("values_sha256", "_values_sha256")},
        }

    def to_json(self) -> str:
        """The table as JSON text (every number exactly, by repr).

        Returns
        -------
        str
            A JSON object: the header keys (axes, method, provenance), then
            ``row_breakpoints``, ``column_breakpoints`` and ``values``.

        Examples
        --------
        >>> import json
        >>> import numpy as np
        >>> table = LookupTable("e", "de", "u", np.array([0.0, 1.0]), np.array([0.0, 2.0]),
        ...                     np.array([[0.0, 2.0], [1.0, 3.0]]))
        >>> json.loads(table.to_json())["values"]
        [[0.0, 2.0], [1.0, 3.0]]
        """
        data = {
            **self._header(),
            "row_breakpoints": self.row_breakpoints.tolist(),
            "column_breakpoints": self.column_breakpoints.tolist(),
            "values": self.values.tolist(),
        }
        return json.dumps(data, indent=1, allow_nan=True) + "\n"

    def to_csv(self) -> str:
        """The table as CSV: ``# key: json`` header lines, then the grid with breakpoints as headers.

        Returns
        -------
        str
            The header lines, a row ``row_input\\column_input, column breakpoints...``,
            then one row per row breakpoint: the breakpoint, then its values.

        Examples
        --------
        >>> import numpy as np
        >>> table = LookupTable("e", "de", "u", np.array([0.0, 1.0]), np.array([0.0, 2.0]),
        ...                     np.array([[0.0, 2.0], [1.0, 3.0]]))
        >>> table.to_csv().splitlines()[-2:]
        ['0.0,0.0,2.0', '1.0,1.0,3.0']
        """
        buffer = io.StringIO()
        for key, value in self._header().items():
            buffer.write(f"# {key}: {json.dumps(value)}\n")
        writer = csv.writer(buffer, lineterminator="\n")
        # The corner is for spreadsheets (the header lines hold the names): one printable line.
        corner = f"{_printable(self.row_input)}\\{_printable(self.column_input)}"
        writer.writerow([corner, *(repr(c) for c in self.column_breakpoints.tolist())])
        for r, row in zip(self.row_breakpoints.tolist(), self.values, strict=True):  # a row at a time: bounded
            writer.writerow([repr(r), *(repr(v) for v in row.tolist())])
        return buffer.getvalue()

    def to_c(self, *, prefix: str | None = None) -> str:
        """A self-contained C99 header: breakpoints and values, clamp-and-bilinear, provenance.

        Parameters
        ----------
        prefix
            Prefix of the C identifiers (non-alphanumeric characters become ``_``);
            default the output's name.

        Returns
        -------
        str
            The header, defining ``<prefix>_lookup(row_value, column_value)``.

        Examples
        --------
        >>> import numpy as np
        >>> table = LookupTable("e", "de", "u", np.array([0.0, 1.0]), np.array([0.0, 2.0]),
        ...                     np.array([[0.0, 2.0], [1.0, 3.0]]))
        >>> "static inline double demo_lookup(double e_value, double de_value)" in table.to_c(prefix="demo")
        True
        """
        base = _c_identifier(prefix or self.output, "lookup")
        guard = f"FUZZYSLIDE_{base.upper()}_H"
        rows, cols, vals = self.row_breakpoints, self.column_breakpoints, self.values
        row_id, column_id = _c_identifier(self.row_input, "row"), _c_identifier(self.column_input, "column")
        if row_id == column_id:  # two names that sanitize alike, e.g. "s-1" and "s_1"
            row_id, column_id = f"{row_id}_row", f"{column_id}_column"
        x, y = f"{row_id}_value", f"{column_id}_value"
        size = f"{base.upper()}_COLUMNS"

        def array(values: Sequence[float]) -> str:
            return ",\n    ".join(", ".join(_c_double(v) for v in values[k : k + 6]) for k in range(0, len(values), 6))

        numbers = [*rows.tolist(), *cols.tolist(), *vals.reshape(-1).tolist()]
        include = "#include <math.h> /* NAN, INFINITY */\n" if not all(map(math.isfinite, numbers)) else ""
        provenance = "\n".join(f" * {_c_comment(k)}: {_c_comment(v)}" for k, v in self._header().items())
        output, row_name, column_name = (_c_comment(n) for n in (self.output, self.row_input, self.column_input))
        if self.method == "nearest":
            result = f"return v[(t >= 0.5 ? {size} : 0) + (u >= 0.5 ? 1 : 0)];"
        else:  # the operations of LookupTable.interpolate, in its order
            result = (
                f"double a = v[0] + (v[1] - v[0]) * u;\n"
                f"    double b = v[{size}] + (v[{size} + 1] - v[{size}]) * u;\n"
                "    return a + (b - a) * t;"
            )
        return f"""/* Generated by fuzzyslide: a lookup table of {output} over
 * {row_name} (rows) and {column_name} (columns), {self.method}, clamped outside the grid.
 * Names here are JSON strings (a slash next to a star, and a ? before a ?, written as \\u escapes).
 * C names: prefix {base}, from {_c_comment(prefix or self.output)};
 * arguments {x}, from input {row_name}, and {y}, from input {column_name}.
{provenance}
 */
#ifndef {guard}
#define {guard}
{include}
#define {base.upper()}_ROWS {rows.size}
#define {size} {cols.size}

static const double {base}_row_breakpoints[{rows.size}] = {{
    {array(rows.tolist())}
}};
static const double {base}_column_breakpoints[{cols.size}] = {{
    {array(cols.tolist())}
}};
static const double {base}_values[{rows.size * cols.size}] = {{
    {array(vals.reshape(-1).tolist())}
}};

/* static inline: a unit that includes this header and does not call it compiles warning-free. */
static inline int {base}_locate(const double *axis, int n, double x, double *fraction)
{{
    int low = 0, high = n - 1;
    if (x <= axis[0]) {{ *fraction = 0.0; return 0; }}
    if (x >= axis[n - 1]) {{ *fraction = 1.0; return n - 2; }}
    while (high - low > 1) {{
        int mid = (low + high) / 2;
        if (axis[mid] <= x) low = mid; else high = mid;
    }}
    *fraction = (x - axis[low]) / (axis[low + 1] - axis[low]);
    return low;
}}

/* {output} at ({row_name}, {column_name}); inputs outside the grid are clamped; NaN in, NaN out. */
static inline double {base}_lookup(double {x}, double {y})
{{
    double t, u;
    const double *v;
    if ({x} != {x} || {y} != {y}) return {x} + {y};
    v = {base}_values + {base}_locate({base}_row_breakpoints, {rows.size}, {x}, &t) * {size}
        + {base}_locate({base}_column_breakpoints, {size}, {y}, &u);
    {result}
}}

#endif /* {guard} */
"""


def _json_kind(value: Any) -> str:
    """``a number 3``, ``an array``, ... for messages (short, whatever the value's size)."""
    if value is None:
        return "null"
    kind = {dict: "an object", list: "an array", str: "a string", bool: "a boolean"}.get(type(value), "a number")
    shown = reprlib.repr(value)  # bounded: a few items of a long array, a few levels of nesting
    return f"{kind} {shown}"


def _from_mapping(
    data: Mapping[str, Any], source: str, verify: bool = True, places: Mapping[str, str] | None = None
) -> LookupTable:
    """The table of a lookup file's keys; ``places``: the line of each key (a CSV file's header)."""
    problems = []

    def problem(key: str, message: str) -> None:
        where = (places or {}).get(key)
        problems.append((where, f"{key}: {message}") if where else (key, message))

    for key in ("row_input", "column_input", "output", "row_breakpoints", "column_breakpoints", "values"):
        if key not in data:
            problems.append((key, f"missing key '{key}'"))
    if data.get("format", "fuzzyslide-lookup") != "fuzzyslide-lookup":
        problem("format", f"expected 'fuzzyslide-lookup', but found {data.get('format')!r}")
    for key in ("source_path", "source_sha256", "source_system_sha256", "values_sha256"):  # read by `--check`
        if key in data and not isinstance(data[key], str):
            problem(key, f"expected a string, but found {_json_kind(data[key])}")
    if data.get("method", "bilinear") not in ("bilinear", "nearest"):
        problem("method", f"expected 'bilinear' or 'nearest', but found {_json_kind(data.get('method'))}")
    if "row_input" in data and data.get("row_input") == data.get("column_input"):
        problem("column_input", f"the two inputs must differ, but both are {_json_kind(data.get('row_input'))}")
    if problems:
        raise RuleBaseError(source, problems)
    reserved = {
        "format",
        "format_version",
        "row_input",
        "column_input",
        "output",
        "axes",
        "method",
        "outside",
        "row_breakpoints",
        "column_breakpoints",
        "values",
        "values_sha256",
    }
    provenance = {k: v for k, v in data.items() if k not in reserved}
    recorded = data.get("values_sha256")
    version = data.get("format_version")
    if recorded is None and isinstance(version, int | float) and not isinstance(version, bool) and version >= 2:
        recorded = ""  # written with a digest (FORMAT_VERSION), and it was lost: no table matches it
    if recorded is not None:
        provenance["_values_sha256"] = recorded
    try:
        table = LookupTable(
            str(data["row_input"]),
            str(data["column_input"]),
            str(data["output"]),
            np.asarray(data["row_breakpoints"], dtype=np.float64),
            np.asarray(data["column_breakpoints"], dtype=np.float64),
            np.asarray(data["values"], dtype=np.float64),
            method=data.get("method", "bilinear"),
            provenance=provenance,
        )
    except (FuzzySlideError, TypeError, ValueError) as exc:
        raise RuleBaseError(source, [("", str(exc))]) from None
    if verify and recorded is not None and recorded != table.values_sha256:
        found = (
            "the grid and values do not match their digest"
            if recorded
            else f"the file has format_version {version}, but its digest is missing"
        )
        raise RuleBaseError(
            source,
            [
                (
                    "values_sha256",
                    f"{found}: the file was edited or corrupted after it was written; compile it again, or, to "
                    "use it as it is, read it with verify=False (the command line: --no-verify)",
                )
            ],
        )
    return table


MAX_LISTED_PROBLEMS = 20
"""Problems of a lookup's grid listed one by one (the others are counted): a grid of a
million empty cells gives one screen of messages, not a million lines."""


def _listed(problems: list[tuple[str, str]]) -> list[tuple[str, str]]:
    """The first :data:`MAX_LISTED_PROBLEMS` problems, and how many more there are."""
    if len(problems) <= MAX_LISTED_PROBLEMS:
        return problems
    return [*problems[:MAX_LISTED_PROBLEMS], ("", f"... and {len(problems) - MAX_LISTED_PROBLEMS} more such problems")]


def _json_grid_problems(data: Mapping[str, Any]) -> list[tuple[str, str]]:
    """Where the breakpoints and values of a JSON lookup are not a grid of numbers (with their key path).

    A value is a finite JSON number, or ``NaN`` (a node where no rule fires, as
    :meth:`LookupTable.to_json` writes it); ``null``, a boolean or a string (which numpy would read
    as NaN, 1.0 or the number it spells) and ``Infinity`` are refused, naming their position.  The
    breakpoints are finite and strictly increasing, at least two on each axis; ``values`` has one
    row per row breakpoint and, in each, one number per column breakpoint.
    """
    problems: list[tuple[str, str]] = []

    def numbers(items: Any, where: str, *, nan: bool) -> bool:
        """Whether ``items`` is an array of numbers (each problem reported)."""
        if not isinstance(items, list):
            problems.append((where, f"expected an array of numbers, but found {_json_kind(items)}"))
            return False
        before = len(problems)
        for k, item in enumerate(items):
            if isinstance(item, bool) or not isinstance(item, int | float):
                problems.append((f"{where}[{k}]", f"expected a number, but found {_json_kind(item)}"))
            elif math.isinf(item) or (not nan and math.isnan(item)):  # Infinity, or a literal too large (1e309)
                problems.append(
                    (f"{where}[{k}]", f"expected a finite number{' (or NaN)' if nan else ''}, but found {item}")
                )
        return len(problems) == before

    sizes: dict[str, int] = {}
    for key in ("row_breakpoints", "column_breakpoints"):
        if key not in data or not numbers(data[key], key, nan=False):
            continue
        axis = data[key]
        sizes[key] = len(axis)
        if len(axis) < 2:
            problems.append((key, f"expected at least 2 breakpoints, but found {len(axis)}"))
        for k in range(1, len(axis)):
            if not axis[k] > axis[k - 1]:
                problems.append(
                    (
                        f"{key}[{k}]",
                        f"expected strictly increasing breakpoints, but {axis[k]!r} follows {axis[k - 1]!r}",
                    )
                )
    values = data.get("values", [])
    if not isinstance(values, list):
        problems.append(("values", f"expected an array of rows of numbers, but found {_json_kind(values)}"))
        return _listed(problems)
    rows, columns = sizes.get("row_breakpoints"), sizes.get("column_breakpoints")
    if rows is not None and len(values) != rows:
        problems.append(("values", f"expected {rows} rows (one per row breakpoint), but found {len(values)}"))
    for i, row in enumerate(values):
        if numbers(row, f"values[{i}]", nan=True) and columns is not None and len(row) != columns:
            problems.append(
                (f"values[{i}]", f"expected {columns} numbers (one per column breakpoint), but found {len(row)}")
            )
    return _listed(problems)


def _csv_grid(
    rows: list[list[str]], lines: list[int], source: str
) -> tuple[list[float], list[float], list[list[float]]]:
    """The column breakpoints (header row), row breakpoints (first column) and values of a CSV lookup.

    Every cell is a finite number; a value may be ``nan`` (as :meth:`LookupTable.to_csv` writes a
    node where no rule fires), an empty cell, ``inf`` (or ``1e309``) or other text may not.  A breakpoint given twice is
    refused with both places (which of the two columns or rows is meant cannot be told).
    """
    problems: list[tuple[str, str]] = []

    def number(text: str, line: int, column: int) -> float:
        try:
            value = float(text)
        except ValueError:
            found = "an empty cell" if not text.strip() else repr(text)
            problems.append((f"line {line}, column {column}", f"expected a number (or nan), but found {found}"))
            return math.nan
        if math.isinf(value):
            problems.append((f"line {line}, column {column}", f"expected a finite number (or nan), but found {text!r}"))
            return math.nan
        return value

    body = list(zip(lines[1:], rows[1:], strict=True))
    columns = [number(v, lines[0], j + 2) for j, v in enumerate(rows[0][1:])]
    row_breaks = [number(r[0], line, 1) for line, r in body]
    values = [[number(v, line, j + 2) for j, v in enumerate(r[1:])] for line, r in body]
    if len(columns) < 2:
        problems.append((f"line {lines[0]}", f"expected at least 2 column breakpoints, but found {len(columns)}"))
    seen: dict[float, str] = {}
    last = math.nan  # the breakpoint before (NaN: none yet)
    for j, value in enumerate(columns):
        where = f"line {lines[0]}, column {j + 2}"
        if value in seen:
            problems.append((where, f"column breakpoint {value!r} appears twice (also {seen[value]})"))
        elif value == value:  # not NaN (refused already)
            if value < last:
                problems.append(
                    (where, f"expected strictly increasing column breakpoints, but {value!r} follows {last!r}")
                )
            seen[value] = f"column {j + 2}"
            last = value
    seen.clear()
    last = math.nan
    for (line, _), value in zip(body, row_breaks, strict=True):
        if value in seen:
            problems.append((f"line {line}, column 1", f"row breakpoint {value!r} appears twice (also {seen[value]})"))
        elif value == value:
            if value < last:
                problems.append(
                    (
                        f"line {line}, column 1",
                        f"expected strictly increasing row breakpoints, but {value!r} follows {last!r}",
                    )
                )
            seen[value] = f"line {line}"
            last = value
    for (line, _), row in zip(body, values, strict=True):
        if len(row) != len(columns):
            problems.append(
                (f"line {line}", f"expected {len(columns)} values (one per column breakpoint), but found {len(row)}")
            )
    if problems:
        raise RuleBaseError(source, _listed(problems))
    return columns, row_breaks, values


def parse_csv(text: str, *, source: str = "<string>", verify: bool = True) -> LookupTable:
    """Read a lookup table from its CSV text (see :meth:`LookupTable.to_csv`).

    Parameters
    ----------
    text
        The CSV text.
    source
        Name used in error messages (the file path).
    verify
        Refuse values that do not match the digest the text records (see :func:`read_lookup`).

    Returns
    -------
    LookupTable

    Raises
    ------
    RuleBaseError
        If the text is malformed, naming the line, or (``verify``) its values do not match
        their digest.

    Examples
    --------
    >>> import numpy as np
    >>> table = LookupTable("e", "de", "u", np.array([0.0, 1.0]), np.array([0.0, 2.0]),
    ...                     np.array([[0.0, 2.0], [1.0, 3.0]]))
    >>> back = parse_csv(table.to_csv())
    >>> (back.row_input, back.column_input, back.output, back.values.tolist())
    ('e', 'de', 'u', [[0.0, 2.0], [1.0, 3.0]])
    """
    header: dict[str, Any] = {}
    places: dict[str, str] = {}  # the line of each key
    body = []
    for number, line in enumerate(text.splitlines(), start=1):
        if line.startswith("#"):
            key, sep, value = line[1:].partition(":")
            places.setdefault(key.strip(), f"line {number}")
            if not sep:
                raise RuleBaseError(source, [(f"line {number}", f"expected '# key: value', but found {line!r}")])
            if key.strip() in header:  # which of the two would be meant cannot be told
                raise RuleBaseError(source, [(f"line {number}", f"'# {key.strip()}:' is given twice; give it once")])
            try:
                header[key.strip()] = json.loads(value)
            except json.JSONDecodeError:
                header[key.strip()] = value.strip()
            except RecursionError:  # json recurses once per level of nesting
                raise RuleBaseError(
                    source, [(f"line {number}", "expected a JSON value nested a few levels, but found deeper nesting")]
                ) from None
        elif line.strip():
            body.append((number, line))
    rows = []
    for number, line in body:  # one row per line: a quoted field may not run on to the next line
        try:
            rows.append(next(csv.reader([line], strict=True)))
        except csv.Error as exc:
            raise RuleBaseError(
                source,
                [(f"line {number}", f"expected one CSV row on the line (quotes closed on it), but found: {exc}")],
            ) from None
    if len(rows) < 3:
        raise RuleBaseError(source, [("", "expected a header row and at least two rows of values")])
    columns, row_breaks, values = _csv_grid(rows, [number for number, _ in body], source)
    names = rows[0][0].split("\\")
    header.setdefault("row_input", names[0] if len(names) == 2 else "")
    header.setdefault("column_input", names[1] if len(names) == 2 else "")
    for key in ("row_input", "column_input", "row_breakpoints", "column_breakpoints", "values"):
        places.setdefault(key, f"line {body[0][0]}")  # the corner cell, the header row, the grid
    return _from_mapping(
        {**header, "row_breakpoints": row_breaks, "column_breakpoints": columns, "values": values},
        source,
        verify,
        places,
    )


def read_lookup(path: str | os.PathLike[str], *, verify: bool = True) -> LookupTable:
    """Read a lookup file (``.csv`` or ``.json``), checking its values against their digest.

    A file records :attr:`LookupTable.values_sha256` (key ``values_sha256``) when it is
    written.  A file whose names, grid, values or method no longer give that digest was
    edited by hand or corrupted (a value changed, NaN put in, a line lost), and is refused
    unless ``verify`` is false; so is a file of ``format_version`` 2 or later
    (:data:`FORMAT_VERSION`) without the key.  A file of version 1 or without a version
    (written before fuzzyslide recorded the digest, or by hand) is read without a check.

    Parameters
    ----------
    path
        The file; ``.json`` is read as JSON, anything else as CSV.
    verify
        Refuse a file whose values do not match their recorded digest (default); false
        reads it as it is (``compile --check`` then reports it as edited).

    Returns
    -------
    LookupTable
        Its ``provenance`` also records the file read (key ``_file``) and the digest the
        file records (key ``_values_sha256``: ``""`` if a file of ``format_version`` 2 or
        later lost it, absent for an older file); neither is written back.

    Raises
    ------
    RuleBaseError
        If it is malformed, or (``verify``) its values do not match their digest, naming
        the file and ``values_sha256``.
    OSError
        If it cannot be read.

    Examples
    --------
    >>> import os, tempfile
    >>> import numpy as np
    >>> table = LookupTable("e", "de", "u", np.array([0.0, 1.0]), np.array([0.0, 2.0]),
    ...                     np.array([[0.0, 2.0], [1.0, 3.0]]))
    >>> path = write_lookup(table, os.path.join(tempfile.mkdtemp(), "u.json"))
    >>> float(read_lookup(path).evaluate({"e": 1.0, "de": 2.0})["u"])  # a node
    3.0
    >>> with open(path) as handle:
    ...     text = handle.read()
    >>> with open(path, "w") as handle:  # edit one value by hand
    ...     _ = handle.write(text.replace("3.0", "3.5"))
    >>> read_lookup(path)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    fuzzyslide.errors.RuleBaseError: ...u.json: values_sha256: the grid and values do not match their digest: ...
    >>> float(read_lookup(path, verify=False).evaluate({"e": 1.0, "de": 2.0})["u"])
    3.5
    """
    text = read_input_text(path, limit=MAX_DATA_FILE_BYTES)
    if str(path).endswith(".json"):
        try:
            data = json.loads(text)
        except json.JSONDecodeError as exc:
            raise RuleBaseError(str(path), [(f"line {exc.lineno}", f"not valid JSON: {exc.msg}")]) from None
        except RecursionError:  # json recurses once per level of nesting
            deep = nesting_line(text)
            raise RuleBaseError(
                str(path),
                [
                    (
                        f"line {deep}" if deep else "",
                        "expected JSON nested a few levels (a lookup has two), but found deeper nesting"
                        + (f" (deeper than {NESTING_REPORTED} levels from here)" if deep else ""),
                    )
                ],
            ) from None
        if not isinstance(data, dict):
            raise RuleBaseError(
                str(path), [("", f"expected a JSON object of the lookup's keys, but found {_json_kind(data)}")]
            )
        grid_problems = _json_grid_problems(data)
        if grid_problems:
            raise RuleBaseError(str(path), grid_problems)
        table = _from_mapping(data, str(path), verify)
    else:
        table = parse_csv(text, source=str(path), verify=verify)
    object.__setattr__(table, "provenance", {**table.provenance, "_file": str(path)})
    return table


def write_lookup(table: LookupTable, path: str | os.PathLike[str], *, format: str | None = None) -> Path:
    """Write a lookup file atomically: ``csv``, ``json`` or ``c`` (a C99 header), by extension or ``format``.

    Parameters
    ----------
    table
        The table; provenance keys starting with ``_`` are not written.  The CSV and JSON
        files record its :attr:`~LookupTable.values_sha256` (a header line or a key), which
        :func:`read_lookup` checks; the C header records it in its comment.
    path
        The file to write.
    format
        ``"csv"``, ``"json"`` or ``"c"``; default from the extension (``.json``;
        ``.h`` or ``.c``; anything else is CSV).

    Returns
    -------
    pathlib.Path
        The file written.

    Raises
    ------
    ParameterError
        If ``format`` is not one of the three.
    OSError
        If the folder does not exist or is not writable.

    Examples
    --------
    >>> import os, tempfile
    >>> import numpy as np
    >>> table = LookupTable("e", "de", "u", np.array([0.0, 1.0]), np.array([0.0, 2.0]),
    ...                     np.array([[0.0, 2.0], [1.0, 3.0]]))
    >>> folder = tempfile.mkdtemp()
    >>> write_lookup(table, os.path.join(folder, "u.csv")).name
    'u.csv'
    >>> read_lookup(os.path.join(folder, "u.csv")).values.tolist()
    [[0.0, 2.0], [1.0, 3.0]]
    >>> write_lookup(table, os.path.join(folder, "u.h")).read_text().startswith("/* Generated by fuzzyslide")
    True
    """
    kind = format or {".json": "json", ".h": "c", ".c": "c"}.get(Path(path).suffix, "csv")
    saved = LookupTable(
        table.row_input,
        table.column_input,
        table.output,
        table.row_breakpoints,
        table.column_breakpoints,
        table.values,
        table.method,
        {k: v for k, v in table.provenance.items() if not k.startswith("_")},
    )
    text = {"json": saved.to_json, "csv": saved.to_csv}.get(kind)
    if kind == "c":
        return atomic_write_text(path, saved.to_c())
    if text is None:
        raise ParameterError(f"lookup format must be csv, json or c, but got {kind!r}")
    return atomic_write_text(path, text())


@dataclass(frozen=True)
class LookupCheck:
    """What :func:`check_lookup` found: whether a lookup still is what compiling its rule base gives.

    Parameters
    ----------
    lookup
        The lookup file.
    source
        Its rule base (``source_path``, relative to the lookup file).
    stale
        The rule base now defines another system than the one compiled.
    edited
        The lookup's grid or values no longer match their digest (``values_sha256``);
        None if the file records no digest (written before fuzzyslide recorded one).

    Examples
    --------
    >>> from pathlib import Path
    >>> found = LookupCheck(Path("t.csv"), Path("t.toml"), stale=False, edited=True)
    >>> found.fresh
    False
    """

    lookup: Path
    source: Path
    stale: bool
    edited: bool | None

    @property
    def fresh(self) -> bool:
        """Neither stale nor edited."""
        return not self.stale and not self.edited


def check_lookup(path: str | os.PathLike[str]) -> LookupCheck:
    """Whether a lookup file is still what compiling its rule base gives (``compile --check``).

    *Stale*: the rule base recorded (``source_path``, relative to the lookup) defines
    another system: its :func:`system_sha256` differs from the ``source_system_sha256``
    recorded.  A file that records the SHA-256 of the rule base's bytes instead
    (``source_sha256``: lookups compiled by earlier versions, or systems that native TOML
    cannot express) is fresh if either the bytes' or the system's digest matches it.
    A comment, whitespace or key-order edit of the rule base is not stale.

    *Edited*: the lookup's grid or values do not match the ``values_sha256`` it records.

    Parameters
    ----------
    path
        The lookup file (``.csv`` or ``.json``).

    Returns
    -------
    LookupCheck

    Raises
    ------
    ParameterError
        If the lookup records no rule base, the rule base does not exist, is not a regular
        file or is a lookup; the message also says whether the lookup's values were edited.
    RuleBaseError
        If the lookup, or the rule base, is malformed.

    Examples
    --------
    >>> import os, tempfile
    >>> from fuzzyslide.files import save
    >>> from fuzzyslide.paper import paper_system
    >>> folder = tempfile.mkdtemp()
    >>> source = save(paper_system(), os.path.join(folder, "t1.toml"))
    >>> table = compile_lookup(paper_system(), grid=3, source_path=source)
    >>> table.provenance["source_path"] = "t1.toml"  # relative to the lookup
    >>> lookup = write_lookup(table, os.path.join(folder, "t1.csv"))
    >>> check_lookup(lookup).fresh
    True
    >>> with open(source, "a") as handle:
    ...     _ = handle.write("# a comment\\n")
    >>> check_lookup(lookup).stale  # only a comment: the same system
    False
    """
    from .files import load

    lookup = Path(path)
    table = read_lookup(lookup, verify=False)
    values = table.provenance.get("_values_sha256")
    edited = None if values is None else values != table.values_sha256

    def refused(message: str) -> ParameterError:
        """Staleness cannot be checked: the error says why, and that the values were edited if they were."""
        if edited:
            message += (
                "; and it was edited: its grid or values do not match their digest (values_sha256), "
                "changed by hand or corrupted since it was written"
            )
        return ParameterError(f"{lookup}: {message}")

    recorded = table.provenance.get("source_path")
    digests = {table.provenance.get(k) for k in ("source_system_sha256", "source_sha256")} - {None}
    if not recorded or not digests:
        raise refused("records no source rule base (it was not compiled by fuzzyslide)")
    source = lookup.parent / recorded
    if not source.exists():
        raise refused(f"its rule base {source} does not exist")
    try:
        fresh = sha256_of(source) in digests  # the bytes (a regular file, bounded): the old record
    except FuzzySlideError as exc:  # not a regular file (/dev/zero, a FIFO), or too large
        raise refused(f"source_path: its rule base {exc}") from None
    if not fresh:
        system = load(source)
        if not isinstance(system, MamdaniSystem):
            raise refused(f"source_path: {source} is a lookup table, not a rule base")
        fresh = system_sha256(system) in digests
    return LookupCheck(lookup, source, not fresh, edited)


def default_breakpoints(system: MamdaniSystem, index: int) -> FloatArray:
    """The peaks (core centres) of an input's terms inside its universe, with the universe's ends.

    Parameters
    ----------
    system
        The system.
    index
        Which input (0-based).

    Returns
    -------
    ndarray, shape (B,)
        Sorted, without duplicates.

    Examples
    --------
    >>> from fuzzyslide.paper import paper_system
    >>> default_breakpoints(paper_system(), 0).round(12).tolist()  # the eleven peaks
    [-1.0, -0.8, -0.6, -0.4, -0.2, 0.0, 0.2, 0.4, 0.6, 0.8, 1.0]
    """
    v = system.inputs[index]
    points = {v.low, v.high, *(mf.core_center() for _, mf in v.terms)}
    return np.array(sorted(p for p in points if v.low <= p <= v.high))


Progress = Callable[[int, int], None]
"""A progress callback ``(points done, points in all)``."""


def _grid_chunks(
    rows: FloatArray, columns: FloatArray, chunk_points: int
) -> Iterator[tuple[int, FloatArray, FloatArray]]:
    """The nodes of the grid ``rows x columns`` in row-major order, ``chunk_points`` at a time:
    ``(index of the first, its row coordinates, its column coordinates)``."""
    if chunk_points < 1:
        raise ParameterError(f"chunk_points must be at least 1, but got {chunk_points}")
    total = rows.size * columns.size
    for start in range(0, total, chunk_points):
        i, j = np.divmod(np.arange(start, min(total, start + chunk_points)), columns.size)
        yield start, rows[i], columns[j]


def evaluate_grid(
    system: Any,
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
    system : MamdaniSystem or LookupTable
        Anything with ``evaluate``, ``input_names`` and ``output_names``.
    rows, columns : array_like, shapes (R,) and (C,)
        The grid's coordinates along the first and the second input.
    names
        The inputs along the rows and the columns (default ``system.input_names``).
    output
        Which output (default the first).
    integration
        Engine scheme (default the system's).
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
        out[start : start + x.size] = system.evaluate({first: x, second: y}, integration=integration)[name]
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


def _measure(
    system: MamdaniSystem,
    table: LookupTable,
    integration: str | None,
    refinement: int,
    chunk_points: int = GRID_CHUNK_POINTS,
    progress: Progress | None = None,
) -> tuple[float, list[float]]:
    """The largest ``|table - system|`` on the refined grid, and where (the first such point in
    row-major order); NaN if it is NaN everywhere.  Chunk by chunk: the error of one chunk at a
    time, keeping the running maximum (a later chunk replaces it only if strictly larger, so
    the point is the one a single ``nanargmax`` over the whole grid would find)."""
    rows, cols = _refined(table.row_breakpoints, refinement), _refined(table.column_breakpoints, refinement)
    best, where = math.nan, [math.nan, math.nan]
    total = rows.size * cols.size
    for start, x, y in _grid_chunks(rows, cols, chunk_points):
        live = system.evaluate({table.row_input: x, table.column_input: y}, integration=integration)[table.output]
        error = np.abs(table.interpolate(x, y) - live)
        if progress is not None:
            progress(start + x.size, total)
        if np.all(np.isnan(error)):
            continue
        k = int(np.nanargmax(error))
        if not error[k] <= best:  # the first chunk with a number (best is NaN), or strictly larger
            best, where = float(error[k]), [float(x[k]), float(y[k])]
    return best, where


def compile_lookup(
    system: MamdaniSystem,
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
    """Compile a two-input system onto a grid.

    The nodes, and the grid refined ``refinement`` times between them on which the
    interpolation error is measured, are evaluated ``chunk_points`` at a time
    (:data:`GRID_CHUNK_POINTS`, about 35 MB of temporaries): beyond the table itself
    (8 bytes a node) the memory does not grow with the grid.

    Parameters
    ----------
    system
        Exactly two inputs.
    output
        Which output (default the first).
    row_breakpoints, column_breakpoints : array_like, optional
        Explicit grids; otherwise ``grid`` (uniform ``N`` or ``(N, M)``), otherwise
        the terms' peaks (:func:`default_breakpoints`).
    grid : int or (int, int), optional
        A uniform grid over the universes: ``N`` points per axis, or ``(N, M)``
        (rows, columns); for an axis without explicit breakpoints.
    tolerance
        Instead: the smallest uniform grid of :data:`TOLERANCE_GRIDS` whose measured
        interpolation error is below ``tolerance``.
    integration
        Engine scheme used for the values (default the system's).
    source_path
        The rule-base file that defines ``system`` (loaded without overrides), recorded
        with the digest of that system (``source_system_sha256``, :func:`system_sha256`,
        which ``compile --check`` compares), or, for a system that native TOML cannot
        express, the SHA-256 of the file's bytes (``source_sha256``).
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
        Values of shape (R, C), equal to the system's at the nodes; its provenance
        records the engine settings and ``max_interpolation_error`` (and where).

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
    """
    if len(system.inputs) != 2:
        raise ParameterError(f"a lookup table needs a system with exactly two inputs, but it has {len(system.inputs)}")
    name = output or system.output_names[0]
    if name not in system.output_names:
        raise ParameterError(f"unknown output '{name}'; outputs are: {', '.join(system.output_names)}")
    (row, column) = system.inputs

    done, total = 0, 0

    def report(points: int, _: int) -> None:
        if progress is not None:
            progress(done + points, total)

    def build(rows: FloatArray, cols: FloatArray) -> tuple[LookupTable, float, list[float]]:
        nonlocal done
        values = evaluate_grid(
            system, rows, cols, output=name, integration=integration, chunk_points=chunk_points, progress=report
        )
        table = LookupTable(row.name, column.name, name, rows, cols, values)
        done += values.size
        measured = _measure(system, table, integration, refinement, chunk_points, report)
        done += _refined_points(table, refinement)
        return table, *measured

    if tolerance is not None:
        if not tolerance > 0:
            raise ParameterError(f"tolerance must be positive, but got {tolerance}")
        total = sum(n * n + (refinement * (n - 1) + 1) ** 2 for n in TOLERANCE_GRIDS)
        for n in TOLERANCE_GRIDS:
            candidate, error, where = build(np.linspace(row.low, row.high, n), np.linspace(column.low, column.high, n))
            if error <= tolerance:
                report(total - done, total)
                break
        else:
            raise ParameterError(
                f"no uniform grid up to {TOLERANCE_GRIDS[-1]}x{TOLERANCE_GRIDS[-1]} reaches tolerance {tolerance}: "
                f"the finest measured {error:.3g}"
            )
        table = candidate
    else:
        if grid is not None:
            n, m = (grid, grid) if isinstance(grid, int) else grid
            if n < 2 or m < 2:
                raise ParameterError(f"a grid needs at least 2 points per axis, but got {n}x{m}")

        def axis(given: ArrayLike | None, index: int, count: int) -> FloatArray:
            if given is not None:
                return np.asarray(given, dtype=np.float64)
            v = system.inputs[index]
            return np.linspace(v.low, v.high, count) if grid is not None else default_breakpoints(system, index)

        n, m = (0, 0) if grid is None else ((grid, grid) if isinstance(grid, int) else grid)
        rows, cols = axis(row_breakpoints, 0, n), axis(column_breakpoints, 1, m)
        total = rows.size * cols.size + (refinement * (rows.size - 1) + 1) * (refinement * (cols.size - 1) + 1)
        table, error, where = build(rows, cols)
    from . import __version__

    provenance: dict[str, Any] = {
        "source_name": system.name,
        "engine": {**system.settings, **({"integration": integration} if integration else {})},
        "fuzzyslide_version": __version__,
        "max_interpolation_error": error,
        "max_interpolation_error_at": where,
        "error_measured_on": f"grid refined x{refinement} between nodes",
    }
    if source_path is not None:
        digest = system_sha256(system)
        if digest is None:  # not expressible as native TOML: the file's bytes
            provenance["source_sha256"] = sha256_of(source_path)
        else:
            provenance["source_system_sha256"] = digest
        provenance["source_path"] = str(source_path)
    return LookupTable(
        table.row_input,
        table.column_input,
        name,
        table.row_breakpoints,
        table.column_breakpoints,
        table.values,
        provenance=provenance,
    )
