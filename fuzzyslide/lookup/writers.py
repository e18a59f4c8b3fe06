"""Writing a lookup table as text: the JSON and CSV files' header and grid, and a C99 header.

What :meth:`LookupTable.to_json <fuzzyslide.lookup.LookupTable.to_json>`,
:meth:`~fuzzyslide.lookup.LookupTable.to_csv` and :meth:`~fuzzyslide.lookup.LookupTable.to_c`
write.  Every file starts with the same header keys (:func:`header`): which axis is which, the
interpolation method, the outside policy, :data:`FORMAT_VERSION`, the digest of the values and the
table's provenance.  The C header is self-contained (no fuzzyslide at run time) and repeats
:meth:`~fuzzyslide.lookup.LookupTable.interpolate`'s operations in its order; every name that comes
from the table is sanitized for C identifiers and comments.
"""

from __future__ import annotations

import csv
import io
import json
import math
import re
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # pragma: no cover - the table imports this module
    from .table import LookupTable

__all__ = ["FORMAT_VERSION", "header"]

FORMAT_VERSION = 2
"""``format_version`` of the lookup files written: 2 records ``values_sha256`` (1, before, did
not).  A file of version 2 or later without it lost it (edited or corrupted); a file of
version 1, or without a version, is read without a check of its values."""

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


def header(table: LookupTable) -> dict[str, Any]:
    """The header keys every lookup file starts with, in order: format, axes, method, digest, provenance.

    Parameters
    ----------
    table : LookupTable
        The table.

    Returns
    -------
    dict of str to object
        JSON-compatible values; the provenance keys after the format's own (the recorded
        ``values_sha256`` and ``_values_sha256`` excepted: the table's own digest is written).

    Examples
    --------
    >>> import numpy as np
    >>> from fuzzyslide.lookup import LookupTable
    >>> table = LookupTable("e", "de", "u", np.array([0.0, 1.0]), np.array([0.0, 2.0]),
    ...                     np.array([[0.0, 2.0], [1.0, 3.0]]), provenance={"source_name": "demo"})
    >>> list(header(table))[:3], header(table)["source_name"]
    (['format', 'format_version', 'row_input'], 'demo')
    """
    return {
        "format": "fuzzyslide-lookup",
        "format_version": FORMAT_VERSION,
        "row_input": table.row_input,
        "column_input": table.column_input,
        "output": table.output,
        "axes": "values[i][j] is at row_input = row_breakpoints[i], column_input = column_breakpoints[j]",
        "method": table.method,
        "outside": "clamp",
        "values_sha256": table.values_sha256,
        **{k: v for k, v in table.provenance.items() if k not in ("values_sha256", "_values_sha256")},
    }


def _json_text(table: LookupTable) -> str:
    """:meth:`LookupTable.to_json`."""
    data = {
        **header(table),
        "row_breakpoints": table.row_breakpoints.tolist(),
        "column_breakpoints": table.column_breakpoints.tolist(),
        "values": table.values.tolist(),
    }
    return json.dumps(data, indent=1, allow_nan=True) + "\n"


def _csv_text(table: LookupTable) -> str:
    """:meth:`LookupTable.to_csv`."""
    buffer = io.StringIO()
    for key, value in header(table).items():
        buffer.write(f"# {key}: {json.dumps(value)}\n")
    writer = csv.writer(buffer, lineterminator="\n")
    # The corner is for spreadsheets (the header lines hold the names): one printable line.
    corner = f"{_printable(table.row_input)}\\{_printable(table.column_input)}"
    writer.writerow([corner, *(repr(c) for c in table.column_breakpoints.tolist())])
    for r, row in zip(table.row_breakpoints.tolist(), table.values, strict=True):  # a row at a time: bounded
        writer.writerow([repr(r), *(repr(v) for v in row.tolist())])
    return buffer.getvalue()


def _c_text(table: LookupTable, prefix: str | None) -> str:
    """:meth:`LookupTable.to_c`."""
    base = _c_identifier(prefix or table.output, "lookup")
    guard = f"FUZZYSLIDE_{base.upper()}_H"
    rows, cols, vals = table.row_breakpoints, table.column_breakpoints, table.values
    row_id, column_id = _c_identifier(table.row_input, "row"), _c_identifier(table.column_input, "column")
    if row_id == column_id:  # two names that sanitize alike, e.g. "s-1" and "s_1"
        row_id, column_id = f"{row_id}_row", f"{column_id}_column"
    x, y = f"{row_id}_value", f"{column_id}_value"
    size = f"{base.upper()}_COLUMNS"

    def array(values: Sequence[float]) -> str:
        return ",\n    ".join(", ".join(_c_double(v) for v in values[k : k + 6]) for k in range(0, len(values), 6))

    numbers = [*rows.tolist(), *cols.tolist(), *vals.reshape(-1).tolist()]
    include = "#include <math.h> /* NAN, INFINITY */\n" if not all(map(math.isfinite, numbers)) else ""
    provenance = "\n".join(f" * {_c_comment(k)}: {_c_comment(v)}" for k, v in header(table).items())
    output, row_name, column_name = (_c_comment(n) for n in (table.output, table.row_input, table.column_input))
    if table.method == "nearest":
        result = f"return v[(t >= 0.5 ? {size} : 0) + (u >= 0.5 ? 1 : 0)];"
    else:  # the operations of LookupTable.interpolate, in its order
        result = (
            f"double a = v[0] + (v[1] - v[0]) * u;\n"
            f"    double b = v[{size}] + (v[{size} + 1] - v[{size}]) * u;\n"
            "    return a + (b - a) * t;"
        )
    return f"""/* Generated by fuzzyslide: a lookup table of {output} over
 * {row_name} (rows) and {column_name} (columns), {table.method}, clamped outside the grid.
 * Names here are JSON strings (a slash next to a star, and a ? before a ?, written as \\u escapes).
 * C names: prefix {base}, from {_c_comment(prefix or table.output)};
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
