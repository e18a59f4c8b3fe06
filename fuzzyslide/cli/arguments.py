"""What the commands share: argparse types that check numbers, the file loaders, the progress bar.

Applications that register commands (:mod:`~fuzzyslide.cli.registry`) use these too, so that their
options are checked and their files read as the library's commands do.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable
from typing import Any

import numpy as np

from ..engine import MamdaniSystem
from ..errors import ParameterError

__all__ = [
    "COMPILE_PROGRESS_POINTS",
    "MAX_GRID",
    "NO_VERIFY_HELP",
    "RULE_BASE_HELP",
    "grid_points",
    "load_map",
    "load_rule_base",
    "number_type",
    "positive_number",
    "progress_bar",
    "split_list",
]

MAX_GRID = 4001
"""Grid points per axis of compile, compare and plot: a 4001 x 4001 grid is 1.6e7 nodes, 128 MB of
values, the largest anyone compiles a two-input table to (a larger request is almost certainly a typo)."""
COMPILE_PROGRESS_POINTS = 1 << 22
"""compile draws a progress bar when it evaluates this many points or more (nodes and the grid refined
x8 of the error measurement): 4.2 million points, a few seconds; a 257 x 257 grid and larger."""
NO_VERIFY_HELP = "read a lookup whose values do not match their recorded digest (edited by hand) as it is"
"""The help of ``--no-verify``, on every command that reads lookups."""
RULE_BASE_HELP = "a rule base: .toml (native), .fll (fuzzylite), .fis (MATLAB) or .fcl (IEC 61131-7)"
"""The help of a command's rule-base argument."""


def number_type(kind: type, *, low: float, low_inclusive: bool, high: float | None = None) -> Callable[[str], Any]:
    """An argparse ``type`` accepting a finite ``kind`` in [low, high] (or (low, high]), with a clear message.

    Parameters
    ----------
    kind
        ``int`` or ``float``.
    low
        The smallest value (excluded unless ``low_inclusive``).
    low_inclusive
        Whether ``low`` itself is accepted.
    high
        The largest value (included); None: no bound.

    Returns
    -------
    Callable[[str], Any]
        Parses one option value; raises :class:`argparse.ArgumentTypeError` (which argparse
        reports as ``--option: message``, exit 2) for anything else.

    Examples
    --------
    >>> substeps = number_type(int, low=1, low_inclusive=True, high=100)
    >>> substeps("10")
    10
    >>> substeps("0")
    Traceback (most recent call last):
    ...
    argparse.ArgumentTypeError: expected an integer >= 1 and <= 100, but got '0'
    """
    bound = f"{'>=' if low_inclusive else '>'} {low:g}" + (f" and <= {high:g}" if high is not None else "")
    noun = "an integer" if kind is int else "a finite number"

    def parse(text: str) -> Any:
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {noun} {bound}, but got {text!r}") from None
        finite = np.isfinite(value)
        in_range = (value >= low if low_inclusive else value > low) and (high is None or value <= high)
        if not (finite and in_range):
            raise argparse.ArgumentTypeError(f"expected {noun} {bound}, but got {text!r}")
        return value

    return parse


_POSITIVE = number_type(float, low=0.0, low_inclusive=False)
_GRID_POINTS = number_type(int, low=2, low_inclusive=True, high=MAX_GRID)


def positive_number(text: str) -> float:
    """An argparse ``type``: a finite number > 0 (a time, a tolerance).

    Parameters
    ----------
    text
        The option's value.

    Returns
    -------
    float

    Examples
    --------
    >>> positive_number("1e-3")
    0.001
    """
    value: float = _POSITIVE(text)
    return value


def grid_points(text: str) -> int:
    """An argparse ``type``: grid points per axis, 2 to :data:`MAX_GRID`.

    Parameters
    ----------
    text
        The option's value.

    Returns
    -------
    int

    Examples
    --------
    >>> grid_points("101")
    101
    """
    value: int = _GRID_POINTS(text)
    return value


def split_list(text: str, what: str) -> list[str]:
    """The items of a comma-separated option value, stripped; at least one.

    Parameters
    ----------
    text
        The option's value.
    what
        The option, for the message (``--terms``).

    Returns
    -------
    list of str

    Raises
    ------
    ParameterError
        If there is no item.

    Examples
    --------
    >>> split_list("NB, ZE ,PB,", "--terms")
    ['NB', 'ZE', 'PB']
    """
    items = [t.strip() for t in text.split(",") if t.strip()]
    if not items:
        raise ParameterError(f"{what}: expected a comma-separated list, but got {text!r}")
    return items


def load_rule_base(path: str, integration: str | None = None) -> MamdaniSystem:
    """The rule base in ``path`` (.toml, .fll, .fis, .fcl); a lookup file is refused.

    Parameters
    ----------
    path
        The file.
    integration
        The defuzzification's integration scheme; None: the file's (or exact).

    Returns
    -------
    MamdaniSystem

    Raises
    ------
    ParameterError
        If ``path`` holds a lookup table.

    Examples
    --------
    >>> import tempfile
    >>> from fuzzyslide.shipped import copy_shipped
    >>> len(load_rule_base(str(copy_shipped("hdfsmc-table1", tempfile.mkdtemp()))).rules)
    121
    """
    from ..files import load

    system = load(path, integration=integration)
    if not isinstance(system, MamdaniSystem):
        raise ParameterError(f"{path}: a lookup table; this command needs a rule base (.toml, .fll, .fis, .fcl)")
    return system


def load_map(path: str, integration: str | None = None, *, verify: bool = True) -> Any:
    """A rule base or a lookup file (``.csv``/``.json`` are lookups).

    Parameters
    ----------
    path
        The file.
    integration
        With a rule base: its integration scheme (see :func:`load_rule_base`).
    verify
        With a lookup: refuse one whose values do not match their recorded digest.

    Returns
    -------
    MamdaniSystem or LookupTable

    Examples
    --------
    >>> import tempfile
    >>> from fuzzyslide.shipped import copy_shipped
    >>> load_map(str(copy_shipped("paper-table2", tempfile.mkdtemp()))).input_names
    ('s', 'ds')
    """
    if path.endswith((".csv", ".json")):
        from ..lookup import read_lookup

        return read_lookup(path, verify=verify)
    return load_rule_base(path, integration)


def progress_bar(label: str) -> Callable[[int, int], None]:
    """A progress callback drawing ``label [####   ]  42%`` on stderr.

    Parameters
    ----------
    label
        What is in progress.

    Returns
    -------
    Callable[[int, int], None]
        Called as ``progress(done, total)``; redraws the line (the caller ends it).

    Examples
    --------
    >>> progress = progress_bar("compiling")
    >>> progress(5, 10)  # on stderr: "compiling [###############               ]  50%"
    """

    def progress(done: int, total: int) -> None:
        bar = "#" * int(30 * done / total)
        print(f"\r{label} [{bar:<30}] {100 * done / total:3.0f}%", end="", file=sys.stderr)

    return progress
