"""The registry of the command line's commands, and the exit statuses a command returns.

A command is a name, a one-line summary, a function that adds its options to its
:mod:`argparse` sub-parser and a function ``run(args) -> int`` (``run(args, extra)`` for a
command that parses some of its options itself) returning an exit status.  The library's
commands register themselves in :mod:`~fuzzyslide.cli.commands` and
:mod:`~fuzzyslide.cli.lookups`; an application of fuzzyslide (the DDMR simulation) registers
its own from a module named in :data:`APPLICATIONS`, which :func:`load_applications` imports
when the parser is built, so that the library's command line holds no code of any application.
"""

from __future__ import annotations

import argparse
import importlib
from collections.abc import Callable
from dataclasses import dataclass

__all__ = [
    "APPLICATIONS",
    "COMMANDS",
    "EXIT_BROKEN_PIPE",
    "EXIT_INTERNAL",
    "EXIT_INTERRUPTED",
    "EXIT_OK",
    "EXIT_PROBLEMS",
    "EXIT_USAGE",
    "Command",
    "load_applications",
    "register_command",
]

EXIT_OK = 0
EXIT_PROBLEMS = 1
EXIT_USAGE = 2
EXIT_INTERRUPTED = 130  # 128 + SIGINT: what a shell reports for a tool stopped by Ctrl-C
EXIT_BROKEN_PIPE = 141  # 128 + SIGPIPE: what a tool killed by a closed pipe reports (`set -o pipefail`)
EXIT_INTERNAL = 70  # EX_SOFTWARE (sysexits.h): a bug of ours, reported in one line; FUZZYSLIDE_TRACEBACK=1 shows it

APPLICATIONS: tuple[str, ...] = ("fuzzyslide.ddmr.command",)
"""Modules of applications built on fuzzyslide that add commands (each calls :func:`register_command`
when imported); :func:`load_applications` imports them, in this order, after the library's commands."""


@dataclass(frozen=True)
class Command:
    """One sub-command of ``fuzzyslide``.

    Parameters
    ----------
    name
        The sub-command's name (``fuzzyslide NAME ...``).
    help
        Its one-line summary in ``fuzzyslide --help``.
    add_arguments
        Adds the command's options to its sub-parser.
    run
        ``run(args)`` (``run(args, extra)`` with ``takes_extra``): does the work, returns the
        exit status (:data:`EXIT_OK`, :data:`EXIT_PROBLEMS`, ...); a
        :class:`~fuzzyslide.errors.FuzzySlideError` it raises becomes one message and
        :data:`EXIT_USAGE`.
    description
        The heading of ``fuzzyslide NAME --help``; None: ``help``, capitalized, with a full stop.
    takes_extra
        The command parses the options argparse does not know itself (``compile``'s
        ``--breakpoints-<input>``): ``run`` gets them as a second argument.

    Examples
    --------
    >>> command = Command("hello", "say hello", lambda parser: None, lambda args: EXIT_OK)
    >>> command.heading
    'Say hello.'
    """

    name: str
    help: str
    add_arguments: Callable[[argparse.ArgumentParser], None]
    run: Callable[..., int]
    description: str | None = None
    takes_extra: bool = False

    @property
    def heading(self) -> str:
        """The description of the command's sub-parser."""
        return self.description or self.help[0].upper() + self.help[1:] + "."


COMMANDS: dict[str, Command] = {}
"""The registered commands by name, in the order of ``fuzzyslide --help``."""


def register_command(
    name: str,
    add_arguments: Callable[[argparse.ArgumentParser], None],
    run: Callable[..., int],
    *,
    help: str,
    description: str | None = None,
    takes_extra: bool = False,
) -> Command:
    """Add a sub-command to ``fuzzyslide`` (see :class:`Command` for the parameters).

    Parameters
    ----------
    name
        The sub-command's name; each name is registered once.
    add_arguments
        Adds the command's options to its sub-parser.
    run
        Does the work and returns the exit status.
    help
        The one-line summary.
    description
        The heading of the command's ``--help``; None: from ``help``.
    takes_extra
        ``run`` also gets the options argparse does not know.

    Returns
    -------
    Command
        What was registered.

    Raises
    ------
    ValueError
        If ``name`` is registered already.

    Examples
    --------
    >>> register_command("demo", lambda parser: None, lambda args: EXIT_OK, help="again")
    Traceback (most recent call last):
    ...
    ValueError: command 'demo' is registered already
    """
    if name in COMMANDS:
        raise ValueError(f"command {name!r} is registered already")
    command = Command(name, help, add_arguments, run, description=description, takes_extra=takes_extra)
    COMMANDS[name] = command
    return command


def load_applications() -> None:
    """Import the modules of :data:`APPLICATIONS` (once), so that their commands are registered.

    Examples
    --------
    >>> load_applications()
    >>> "ddmr" in COMMANDS
    True
    """
    for module in APPLICATIONS:
        importlib.import_module(module)
