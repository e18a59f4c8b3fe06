"""Reading and writing systems in any supported format, chosen by the file extension.

=========  ==========================================
``.toml``  fuzzyslide's native rule-base format
``.fll``   fuzzylite
``.fis``   MATLAB Fuzzy Logic Toolbox (version 2 text)
``.csv``   a lookup table (also ``.json``)
=========  ==========================================
"""

from __future__ import annotations

import os
from pathlib import Path

from .engine import MamdaniSystem
from .errors import FuzzySlideError
from .lookup import LookupTable

__all__ = ["FORMATS", "load", "save"]

FORMATS = ("toml", "fll", "fis", "csv", "json")


def _format(path: str | os.PathLike[str], given: str | None) -> str:
    kind = (given or Path(path).suffix.lstrip(".")).lower()
    if kind not in FORMATS:
        raise FuzzySlideError(
            f"{path}: cannot tell the format from the extension '{Path(path).suffix}'; "
            f"expected one of: {', '.join('.' + f for f in FORMATS)} (or give the format explicitly)"
        )
    return kind


def load(
    path: str | os.PathLike[str], *, format: str | None = None, integration: str | None = None
) -> MamdaniSystem | LookupTable:
    """Read a system from a ``.toml``, ``.fll`` or ``.fis`` file, or a lookup table from ``.csv``/``.json``.

    Both have the same ``evaluate`` interface.

    Parameters
    ----------
    path
        The file.
    format
        ``"toml"``, ``"fll"`` or ``"fis"``; default from the extension.
    integration
        Override the integration scheme (for example ``"midpoint:1000"`` to reproduce fuzzylite).

    Raises
    ------
    RuleBaseError
        If the file is malformed: every problem, with its line or key path.
    OSError
        If the file cannot be read.
    """
    kind = _format(path, format)
    if kind in ("csv", "json"):
        from .lookup import read_lookup

        return read_lookup(path)
    if kind == "toml":
        from .rulebase import read_rulebase

        return read_rulebase(path, integration=integration)
    if kind == "fll":
        from .fll import read_fll

        return read_fll(path, integration=integration)
    from .fis import read_fis

    return read_fis(path, integration=integration)


def save(
    system: MamdaniSystem | LookupTable, path: str | os.PathLike[str], *, format: str | None = None, header: str = ""
) -> Path:
    """Write a system (or a lookup table) atomically in the format of the extension (or ``format``).

    ``header`` becomes leading comment lines in the native format.
    """
    kind = _format(path, format)
    if isinstance(system, LookupTable) or kind in ("csv", "json"):
        from .lookup import write_lookup

        if not isinstance(system, LookupTable):
            raise FuzzySlideError(f"{path}: .csv/.json files hold lookup tables; compile the system first")
        return write_lookup(system, path, format=kind)
    if kind == "toml":
        from .rulebase import write_rulebase

        return write_rulebase(system, path, header=header)
    if kind == "fll":
        from .fll import write_fll

        return write_fll(system, path)
    from .fis import write_fis

    return write_fis(system, path)
