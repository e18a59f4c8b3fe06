"""The ``fuzzyslide`` command line.

Every command is a function ``(args) -> int`` registered with
:func:`~fuzzyslide.cli.registry.register_command`; :func:`main` parses, dispatches and
turns every fuzzyslide error into one clear message on stderr and a non-zero exit
status (2 for bad input), never a traceback.

- :mod:`~fuzzyslide.cli.registry` -- the commands' registry and exit statuses; the
  applications (the DDMR simulation, :mod:`fuzzyslide.ddmr.command`) that add commands;
- :mod:`~fuzzyslide.cli.arguments` -- checked argparse types, file loaders, the progress bar;
- :mod:`~fuzzyslide.cli.commands` -- demo, rulebase, show, check, eval, convert, generate, fit, plot;
- :mod:`~fuzzyslide.cli.lookups` -- compile and compare;
- :mod:`~fuzzyslide.cli.main` -- the parser and the dispatch.
"""

from __future__ import annotations

from typing import Any

# Re-exported (`X as X`): the names `fuzzyslide.cli` had before it became a package.
from .arguments import COMPILE_PROGRESS_POINTS as COMPILE_PROGRESS_POINTS
from .arguments import MAX_GRID as MAX_GRID
from .arguments import NO_VERIFY_HELP as NO_VERIFY_HELP
from .main import build_parser, main
from .registry import EXIT_BROKEN_PIPE as EXIT_BROKEN_PIPE
from .registry import EXIT_INTERNAL as EXIT_INTERNAL
from .registry import EXIT_INTERRUPTED as EXIT_INTERRUPTED
from .registry import EXIT_OK as EXIT_OK
from .registry import EXIT_PROBLEMS as EXIT_PROBLEMS
from .registry import EXIT_USAGE as EXIT_USAGE
from .registry import register_command as register_command

__all__ = ["build_parser", "main"]

_MOVED = {"MAX_SAMPLES", "MAX_SUBSTEPS", "MAX_ROBOT_SAMPLES"}
"""The ddmr command's limits, importable from here as before they moved to :mod:`fuzzyslide.ddmr.command`."""


def __getattr__(name: str) -> Any:
    if name in _MOVED:  # imported on demand: the library's command line does not import the application
        from ..ddmr import command

        return getattr(command, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
