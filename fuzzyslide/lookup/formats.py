"""Lookup files: reading and writing the CSV and JSON formats (and writing C), every problem named by its place.

Both formats are self-describing (see :func:`~fuzzyslide.lookup.writers.header`): CSV with
``# key: json`` header lines and the grid below (readable in a spreadsheet), or one JSON
object.  Reading checks everything a table needs -- the keys, that the grid is a grid of finite
numbers (NaN allowed among the values), strictly increasing breakpoints -- and lists every
problem at once, by line and column (CSV) or key path (JSON), at most
:data:`MAX_LISTED_PROBLEMS` of them; then it checks the values against the digest the file
records (:func:`~fuzzyslide.lookup.integrity.values_sha256`).
"""

from __future__ import annotations

import csv
import json
import math
import os
import reprlib
from collections.abc import Mapping
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np

from .._io import MAX_DATA_FILE_BYTES, NESTING_REPORTED, atomic_write_text, nesting_line, read_input_text
from ..errors import FuzzySlideError, ParameterError, RuleBaseError
from .table import LookupTable

__all__ = ["MAX_LISTED_PROBLEMS", "parse_csv", "read_lookup", "write_lookup"]

MAX_LISTED_PROBLEMS = 20
"""Problems of a lookup's grid listed one by one (the others are counted): a grid of a
million empty cells gives one screen of messages, not a million lines."""


def _listed(problems: list[tuple[str, str]]) -> list[tuple[str, str]]:
    """The first :data:`MAX_LISTED_PROBLEMS` problems, and how many more there are."""
    if len(problems) <= MAX_LISTED_PROBLEMS:
        return problems
    return [*problems[:MAX_LISTED_PROBLEMS], ("", f"... and {len(problems) - MAX_LISTED_PROBLEMS} more such problems")]


def _json_kind(value: Any) -> str:
    """``a number 3``, ``an array``, ... for messages (short, whatever the value's size)."""
    if value is None:
        return "null"
    kind = {dict: "an object", list: "an array", str: "a string", bool: "a boolean"}.get(type(value), "a number")
    shown = reprlib.repr(value)  # bounded: a few items of a long array, a few levels of nesting
    return f"{kind} {shown}"


_RESERVED = frozenset(
    {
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
)
"""The keys of the format itself: every other key of a file is the table's provenance."""


def _key_problems(data: Mapping[str, Any], places: Mapping[str, str] | None) -> list[tuple[str, str]]:
    """What is wrong with a lookup file's keys (besides its grid); ``places``: the line of each key."""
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
    return problems


def _recorded_digest(data: Mapping[str, Any]) -> str | None:
    """The ``values_sha256`` a file records: ``""`` if a file of format_version 2 or later lost it, None if older."""
    recorded = data.get("values_sha256")
    version = data.get("format_version")
    if recorded is None and isinstance(version, int | float) and not isinstance(version, bool) and version >= 2:
        recorded = ""  # written with a digest (FORMAT_VERSION), and it was lost: no table matches it
    return recorded


def _verify(table: LookupTable, recorded: str, version: Any, source: str) -> None:
    """Refuse a table whose values do not give the digest its file records."""
    if recorded != table.values_sha256:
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


def _from_mapping(
    data: Mapping[str, Any], source: str, verify: bool = True, places: Mapping[str, str] | None = None
) -> LookupTable:
    """The table of a lookup file's keys; ``places``: the line of each key (a CSV file's header)."""
    problems = _key_problems(data, places)
    if problems:
        raise RuleBaseError(source, problems)
    provenance = {k: v for k, v in data.items() if k not in _RESERVED}
    recorded = _recorded_digest(data)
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
    if verify and recorded is not None:
        _verify(table, recorded, data.get("format_version"), source)
    return table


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


class _CsvGrid(NamedTuple):
    """The numbers of a CSV lookup's grid."""

    columns: list[float]
    """The column breakpoints (the header row)."""
    rows: list[float]
    """The row breakpoints (the first column)."""
    values: list[list[float]]
    """The values, a row per row breakpoint."""


def _csv_numbers(rows: list[list[str]], lines: list[int], problems: list[tuple[str, str]]) -> _CsvGrid:
    """Every cell of a CSV lookup's grid as a number; a cell that is not one is a problem (and NaN)."""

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
    return _CsvGrid(columns, row_breaks, values)


def _axis_problems(axis: str, breakpoints: list[float], places: list[str], names: list[str]) -> list[tuple[str, str]]:
    """Breakpoints given twice (with both places) or out of order; ``places[k]`` and ``names[k]``
    say where breakpoint ``k`` is, in a message and in the message of its repetition."""
    problems = []
    seen: dict[float, str] = {}
    last = math.nan  # the breakpoint before (NaN: none yet)
    for value, where, name in zip(breakpoints, places, names, strict=True):
        if value in seen:
            problems.append((where, f"{axis} breakpoint {value!r} appears twice (also {seen[value]})"))
        elif value == value:  # not NaN (refused already)
            if value < last:
                problems.append(
                    (where, f"expected strictly increasing {axis} breakpoints, but {value!r} follows {last!r}")
                )
            seen[value] = name
            last = value
    return problems


def _csv_grid(rows: list[list[str]], lines: list[int], source: str) -> _CsvGrid:
    """The column breakpoints (header row), row breakpoints (first column) and values of a CSV lookup.

    Every cell is a finite number; a value may be ``nan`` (as :meth:`LookupTable.to_csv` writes a
    node where no rule fires), an empty cell, ``inf`` (or ``1e309``) or other text may not.  A breakpoint given twice is
    refused with both places (which of the two columns or rows is meant cannot be told).
    """
    problems: list[tuple[str, str]] = []
    columns, row_breaks, values = grid = _csv_numbers(rows, lines, problems)
    if len(columns) < 2:
        problems.append((f"line {lines[0]}", f"expected at least 2 column breakpoints, but found {len(columns)}"))
    header = [f"column {j + 2}" for j in range(len(columns))]
    problems += _axis_problems("column", columns, [f"line {lines[0]}, {where}" for where in header], header)
    body = [f"line {line}" for line in lines[1:]]
    problems += _axis_problems("row", row_breaks, [f"{where}, column 1" for where in body], body)
    for line, row in zip(lines[1:], values, strict=True):
        if len(row) != len(columns):
            problems.append(
                (f"line {line}", f"expected {len(columns)} values (one per column breakpoint), but found {len(row)}")
            )
    if problems:
        raise RuleBaseError(source, _listed(problems))
    return grid


class _CsvLines(NamedTuple):
    """A CSV lookup's text, split into its header lines and its grid's lines."""

    header: dict[str, Any]
    """The ``# key: value`` lines: each value as JSON (or as text, if it is not JSON)."""
    places: dict[str, str]
    """The line of each header key (``"line 3"``)."""
    body: list[tuple[int, str]]
    """The grid's lines that are not blank, with their numbers."""


def _csv_lines(text: str, source: str) -> _CsvLines:
    """The header keys (each given once) and the grid's lines of a CSV lookup."""
    header: dict[str, Any] = {}
    places: dict[str, str] = {}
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
    return _CsvLines(header, places, body)


def _csv_rows(body: list[tuple[int, str]], source: str) -> list[list[str]]:
    """The cells of each line of the grid."""
    rows = []
    for number, line in body:  # one row per line: a quoted field may not run on to the next line
        try:
            rows.append(next(csv.reader([line], strict=True)))
        except csv.Error as exc:
            raise RuleBaseError(
                source,
                [(f"line {number}", f"expected one CSV row on the line (quotes closed on it), but found: {exc}")],
            ) from None
    return rows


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
    header, places, body = _csv_lines(text, source)
    rows = _csv_rows(body, source)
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


def _parse_json(text: str, source: str, verify: bool) -> LookupTable:
    """The table of a JSON lookup's text (see :func:`read_lookup`)."""
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise RuleBaseError(source, [(f"line {exc.lineno}", f"not valid JSON: {exc.msg}")]) from None
    except RecursionError:  # json recurses once per level of nesting
        deep = nesting_line(text)
        raise RuleBaseError(
            source,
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
            source, [("", f"expected a JSON object of the lookup's keys, but found {_json_kind(data)}")]
        )
    grid_problems = _json_grid_problems(data)
    if grid_problems:
        raise RuleBaseError(source, grid_problems)
    return _from_mapping(data, source, verify)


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
        table = _parse_json(text, str(path), verify)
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
