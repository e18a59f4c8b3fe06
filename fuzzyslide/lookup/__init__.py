"""Lookup tables: a two-input system compiled onto a grid, interpolated, saved, exported to C.

A fuzzy PD or sliding-mode controller usually runs as a 2-D table (the paper's Table 2).
:func:`compile_lookup` evaluates a fuzzy map on a grid (exact at the nodes) and measures
how far bilinear interpolation strays from live inference between them;
:class:`LookupTable` interpolates vectorized, clamps outside the grid (saturation),
and offers the same ``evaluate`` interface as :class:`~fuzzyslide.engine.MamdaniSystem`
(the :class:`~fuzzyslide.maps.FuzzyMap` protocol), so a controller can take either.

Files are self-describing: CSV with a commented header (readable in a spreadsheet), or
JSON.  Both record which axis is which, the breakpoints, the interpolation method, what
happens outside the grid, a digest of all these (:attr:`LookupTable.values_sha256`,
checked when the file is read), the source rule base (path relative to the lookup file,
and a digest of the system it defines, :func:`system_sha256`), the engine settings, the
fuzzyslide version and the measured maximum interpolation error.

Compiling evaluates the system chunk by chunk (:data:`GRID_CHUNK_POINTS` points at a
time), so that its working memory does not grow with the grid.

The package's modules, one concept each:

- :mod:`fuzzyslide.lookup.table`: :class:`LookupTable`, its interpolation (vectorized and
  one point at a time);
- :mod:`fuzzyslide.lookup.compiler`: :func:`compile_lookup`, :func:`default_breakpoints`,
  :func:`evaluate_grid`;
- :mod:`fuzzyslide.lookup.formats`: the CSV and JSON files, :func:`read_lookup`,
  :func:`write_lookup`, :func:`parse_csv`;
- :mod:`fuzzyslide.lookup.writers`: the text of the files and of the C99 header;
- :mod:`fuzzyslide.lookup.integrity`: the digests (:func:`sha256_of`, :func:`system_sha256`,
  :func:`~fuzzyslide.lookup.integrity.values_sha256`) and :func:`check_lookup`.
"""

from __future__ import annotations

# Also importable from here, as before the split: the names the package used to define
# besides those of __all__ ("X as X": an explicit re-export, for mypy's strict mode).
from .compiler import DEFAULT_GRID as DEFAULT_GRID
from .compiler import GRID_CHUNK_POINTS as GRID_CHUNK_POINTS
from .compiler import REFINEMENT as REFINEMENT
from .compiler import TOLERANCE_GRIDS as TOLERANCE_GRIDS
from .compiler import Progress as Progress
from .compiler import compile_lookup, default_breakpoints, evaluate_grid
from .formats import MAX_LISTED_PROBLEMS as MAX_LISTED_PROBLEMS
from .formats import parse_csv as parse_csv
from .formats import read_lookup, write_lookup
from .integrity import VALUES_DIGEST_TAG as VALUES_DIGEST_TAG
from .integrity import LookupCheck, check_lookup, sha256_of, system_sha256
from .integrity import values_sha256 as values_sha256
from .table import UNIFORM_TOLERANCE as UNIFORM_TOLERANCE
from .table import LookupTable
from .table import Method as Method
from .writers import FORMAT_VERSION as FORMAT_VERSION

__all__ = [
    "DEFAULT_GRID",
    "GRID_CHUNK_POINTS",
    "REFINEMENT",
    "TOLERANCE_GRIDS",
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
