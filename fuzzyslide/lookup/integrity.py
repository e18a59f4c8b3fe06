"""Lookup integrity: digests of files, systems and table values, and whether a lookup is still fresh.

Three SHA-256 digests, each of a canonical form: :func:`sha256_of` (a file's bytes),
:func:`system_sha256` (the system a rule base defines, whatever its comments and spelling) and
:func:`values_sha256` (what a table computes: its names, grid, values, method and outside
policy).  A lookup file records the digest of its values and of its source; :func:`check_lookup`
(``compile --check``) tells whether its values were *edited* since it was written and whether
its rule base is *stale* (defines another system than the one compiled).
"""

from __future__ import annotations

import hashlib
import json
import os
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .._io import read_input_bytes
from ..engine import MamdaniSystem
from ..errors import FuzzySlideError, ParameterError

if TYPE_CHECKING:  # pragma: no cover - the table imports this module
    from .table import LookupTable

__all__ = ["VALUES_DIGEST_TAG", "LookupCheck", "check_lookup", "sha256_of", "system_sha256", "values_sha256"]

VALUES_DIGEST_TAG = "fuzzyslide-lookup-values-v1"
"""First item of the canonical form digested by :attr:`LookupTable.values_sha256`."""
_CANONICAL_NAN = 0x7FF8000000000000
"""The bits every NaN is digested as (the quiet NaN that ``float('nan')`` gives)."""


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
    from ..rulebase import dumps

    try:
        text = dumps(system)
    except (FuzzySlideError, TypeError):
        return None
    return hashlib.sha256(text.encode("utf-8", "surrogatepass")).hexdigest()


def values_sha256(table: LookupTable) -> str:
    """SHA-256 of what a table computes, hex: its :attr:`~fuzzyslide.lookup.LookupTable.values_sha256`.

    The canonical form is described there: the names, method and outside policy as a line of
    JSON, then the breakpoints and values as little-endian float64 (every NaN alike).

    Parameters
    ----------
    table : LookupTable
        The table.

    Returns
    -------
    str
        64 lowercase hexadecimal digits.

    Examples
    --------
    >>> import numpy as np
    >>> from fuzzyslide.lookup import LookupTable
    >>> table = LookupTable("e", "de", "u", np.array([0.0, 1.0]), np.array([0.0, 2.0]),
    ...                     np.array([[0.0, 2.0], [1.0, 3.0]]))
    >>> values_sha256(table)[:16]
    '1eb440b05fd6bcac'
    """
    rows, cols = table.values.shape
    names = [VALUES_DIGEST_TAG, table.row_input, table.column_input, table.output, table.method, "clamp", rows, cols]
    digest = hashlib.sha256(json.dumps(names, separators=(",", ":")).encode("ascii") + b"\n")
    for array in (table.row_breakpoints, table.column_breakpoints, table.values):
        data = np.ascontiguousarray(array, dtype="<f8")
        nan = np.isnan(data)
        if nan.any():
            data = data.copy()
            data.view("<u8")[nan] = _CANONICAL_NAN
        digest.update(data.data)  # the bytes, without a copy (C-contiguous)
    return digest.hexdigest()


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
    >>> from fuzzyslide.lookup import compile_lookup, write_lookup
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
    from ..files import load
    from .formats import read_lookup  # not at the top: formats -> table -> this module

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
