"""The ``fuzzyslide`` parser and dispatch: :func:`build_parser` and :func:`main`.

The parser has one sub-command per registered command (:mod:`~fuzzyslide.cli.registry`);
:func:`main` parses, dispatches and turns every fuzzyslide error into one clear message on
stderr and a non-zero exit status (2 for bad input), never a traceback.
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Callable, Sequence

from .. import __version__
from ..errors import FuzzySlideError
from . import commands as _commands  # noqa: F401 -- registers the library's commands, in order
from . import lookups as _lookups  # noqa: F401 -- then the lookup commands
from .registry import (
    COMMANDS,
    EXIT_BROKEN_PIPE,
    EXIT_INTERNAL,
    EXIT_INTERRUPTED,
    EXIT_USAGE,
    load_applications,
)

__all__ = ["build_parser", "main"]


def build_parser() -> argparse.ArgumentParser:
    """The command line's argument parser (the CLI reference in the docs is generated from it).

    The library's commands and those of :data:`~fuzzyslide.cli.registry.APPLICATIONS`, in
    the order they were registered.

    Returns
    -------
    argparse.ArgumentParser
        The ``fuzzyslide`` parser with one sub-command per command.

    Examples
    --------
    >>> parser = build_parser()
    >>> parser.prog
    'fuzzyslide'
    """
    load_applications()
    parser = argparse.ArgumentParser(
        prog="fuzzyslide",
        description="Fuzzy-logic design: exact Mamdani inference, lookup tables, fuzzy sliding-mode control.",
    )
    parser.add_argument("--version", action="version", version=f"fuzzyslide {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for command in COMMANDS.values():
        sub = subparsers.add_parser(command.name, help=command.help, description=command.heading)
        command.add_arguments(sub)
        if command.takes_extra:
            sub.set_defaults(handler=command.run, takes_extra=True)
        else:
            sub.set_defaults(handler=command.run)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit status.

    Parameters
    ----------
    argv
        Arguments without the program name; default ``sys.argv[1:]``.

    Returns
    -------
    int
        0 for success, 1 when a check finds problems (``check``, ``compile --check``),
        2 for bad input (the message is printed on stderr, never a traceback), 130
        after Ctrl-C (one line on stderr) and 141 (128 + SIGPIPE, as a tool killed by
        a closed pipe reports) when stdout's or stderr's reader has gone, as in
        ``show x | head -1`` or ``show x 2>&1 | head -1`` (quietly).  An unexpected
        exception is a bug: it gives 70 (``EX_SOFTWARE``) and one line naming the
        command's files; set ``FUZZYSLIDE_TRACEBACK=1`` to see the traceback.

    Examples
    --------
    >>> import os, tempfile
    >>> from fuzzyslide.files import save
    >>> from fuzzyslide.paper import paper_system
    >>> folder = tempfile.mkdtemp()
    >>> path = str(save(paper_system(), os.path.join(folder, "table1.toml")))
    >>> main(["eval", path, "--input", "s=-1", "--input", "ds=-1"])
    u = -0.933333333333
    0
    >>> main(["show", os.path.join(folder, "missing.toml")])  # an error: a message on stderr
    2
    """
    try:
        return _main(argv)
    except BrokenPipeError:  # stderr's reader is gone too (`fuzzyslide ... 2>&1 | head -1`): nothing can be said
        _to_devnull(sys.stdout)
        _to_devnull(sys.stderr)
        return EXIT_BROKEN_PIPE


def _to_devnull(stream: object) -> None:
    """Point the descriptor of a stream whose reader is gone at /dev/null, so that its final flush is quiet."""
    import contextlib

    with contextlib.suppress(AttributeError, OSError, ValueError):  # no descriptor (captured), or closed
        os.dup2(os.open(os.devnull, os.O_WRONLY), stream.fileno())  # type: ignore[attr-defined]


def _main(argv: Sequence[str] | None) -> int:
    """:func:`main`, but for a broken pipe on stderr (which it cannot report)."""
    parser = build_parser()
    try:
        args, extra = parser.parse_known_args(argv)
        if extra and not getattr(args, "takes_extra", False):
            parser.parse_args(argv)  # reports the unknown arguments and exits 2
    except SystemExit as exc:  # argparse exits on --help (0) and on usage errors (2)
        return int(exc.code or 0)
    try:
        if getattr(args, "takes_extra", False):
            status = int(args.handler(args, extra))
        else:
            handler: Callable[[argparse.Namespace], int] = args.handler
            status = handler(args)
        sys.stdout.flush()  # a reader gone away (`| head -1`) shows here, not at interpreter exit
        return status
    except KeyboardInterrupt:
        print(f"fuzzyslide {args.command}: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except BrokenPipeError:  # Python's recipe: stdout to devnull, so that the final flush is quiet too
        _to_devnull(sys.stdout)
        return EXIT_BROKEN_PIPE
    except FuzzySlideError as exc:
        print(f"fuzzyslide {args.command}: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except OSError as exc:
        print(f"fuzzyslide {args.command}: error: {exc.strerror or exc}: {exc.filename or ''}", file=sys.stderr)
        return EXIT_USAGE
    except UnicodeDecodeError as exc:
        print(f"fuzzyslide {args.command}: error: not a text file: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except RecursionError:
        print(f"fuzzyslide {args.command}: error: {_inputs_of(args)}: nested too deeply to process", file=sys.stderr)
        return EXIT_USAGE
    except MemoryError:
        print(f"fuzzyslide {args.command}: error: {_inputs_of(args)}: not enough memory for this", file=sys.stderr)
        return EXIT_USAGE
    except Exception as exc:  # a bug of ours: one line for the user, the traceback on request
        if os.environ.get("FUZZYSLIDE_TRACEBACK"):
            raise
        print(
            f"fuzzyslide {args.command}: internal error while processing {_inputs_of(args)}: "
            f"{type(exc).__name__}: {exc} (a bug: please report it; FUZZYSLIDE_TRACEBACK=1 shows the traceback)",
            file=sys.stderr,
        )
        return EXIT_INTERNAL


def _inputs_of(args: argparse.Namespace) -> str:
    """The files a command was given, for messages that must say what was being processed."""
    names = ("file", "rulebase", "source", "first", "second", "lookup", "csv")
    given = [str(getattr(args, name)) for name in names if isinstance(getattr(args, name, None), str)]
    return ", ".join(given) or "the command line"
