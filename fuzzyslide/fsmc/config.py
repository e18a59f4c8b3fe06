"""The controller file: what :meth:`FuzzySlidingModeController.from_file
<fuzzyslide.fsmc.FuzzySlidingModeController.from_file>` reads.

A TOML file that names the fuzzy map (a rule-base or lookup file, relative to the
controller file) and gives the constructor's keyword arguments; every missing or unknown
key is reported at once, as a :class:`~fuzzyslide.errors.RuleBaseError` naming it.
"""

from __future__ import annotations

import os
import tomllib
from pathlib import Path
from typing import Any

from .._io import read_input_text
from ..errors import RuleBaseError
from ..maps import FuzzyMap

__all__: list[str] = []


def _read_controller_file(path: str | os.PathLike[str]) -> tuple[FuzzyMap, dict[str, Any]]:
    """``(fuzzy_map, keyword arguments)`` of a controller file, its keys checked (not their values:
    the constructor checks those)."""
    from ..files import load  # when called, as before the split: importing the controller loads no file reader

    source = Path(path)
    try:
        data = tomllib.loads(read_input_text(source))
    except tomllib.TOMLDecodeError as exc:
        raise RuleBaseError(str(path), [("", f"not valid TOML: {exc}")]) from None
    problems = []
    for key in ("rulebase", "kp", "ki", "gs", "gds", "gu"):
        if key not in data:
            problems.append((key, f"missing key '{key}'"))
    allowed = {
        "rulebase",
        "mode",
        "kp",
        "ki",
        "gs",
        "gds",
        "gu",
        "saturation",
        "derivative",
        "time_constant",
        "error_filter",
        "lookup_grid",
        "sample_time",
        "on_nonfinite",
    }
    problems += [
        (k, f"unknown key (expected one of: {', '.join(sorted(allowed))})") for k in data if k not in allowed
    ]
    if problems:
        raise RuleBaseError(str(path), problems)
    fuzzy_map = load(source.parent / str(data.pop("rulebase")))
    return fuzzy_map, data
