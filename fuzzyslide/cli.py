"""The ``fuzzyslide`` command line.

Every command is a function ``(args) -> int``; :func:`main` parses, dispatches and
turns every fuzzyslide error into one clear message on stderr and a non-zero exit
status (2 for bad input), never a traceback.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Sequence

import numpy as np

from . import __version__
from .errors import FuzzySlideError

__all__ = ["main"]

EXIT_OK = 0
EXIT_PROBLEMS = 1
EXIT_USAGE = 2


def _demo(args: argparse.Namespace) -> int:
    from .paper import PAPER_TERMS, paper_system

    system = paper_system(integration=args.integration)
    nodes = np.linspace(-1.0, 1.0, len(PAPER_TERMS))
    columns = nodes[::-1]
    grid_s, grid_ds = np.meshgrid(nodes, columns, indexing="ij")
    values = system.evaluate({"s": grid_s, "ds": grid_ds})["u"]
    print(f"{system.name}: {len(system.rules)} rules, integration {system.integration}")
    print("u at the term peaks (rows s ascending, columns ds descending, as the paper's Table 2):")
    print("  s\\ds " + " ".join(f"{c:6.2f}" for c in columns))
    for s_value, row in zip(nodes, values, strict=True):
        print(f"{s_value:6.2f} " + " ".join(f"{v:6.3f}" for v in row))
    rng = np.random.default_rng(0)
    points = rng.uniform(-1.0, 1.0, size=(10_000, 2))
    odd = system.evaluate(points)["u"] + system.evaluate(-points)["u"]
    print(f"odd symmetry |u(s, ds) + u(-s, -ds)| over 10,000 random points: max {np.abs(odd).max():.2e}")
    if args.output:
        from .plotting import plot_surface

        path = plot_surface(system, args.output)
        print(f"wrote {path}")
    return EXIT_OK


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="fuzzyslide",
        description="Fuzzy-logic design: exact Mamdani inference, lookup tables, fuzzy sliding-mode control.",
    )
    parser.add_argument("--version", action="version", version=f"fuzzyslide {__version__}")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    demo = commands.add_parser(
        "demo",
        help="evaluate the paper's Table 1 rule base: node table, symmetry check, surface PNG",
        description="Build the HDFSMC paper's 121-rule Table 1 system in code and evaluate it.",
    )
    demo.add_argument("-o", "--output", metavar="PNG", help="write the control surface to this PNG file")
    demo.add_argument(
        "--integration", default="exact", metavar="SCHEME", help="exact (default), linspace:N or midpoint:N"
    )
    demo.set_defaults(handler=_demo)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit status.

    Parameters
    ----------
    argv
        Arguments without the program name; default ``sys.argv[1:]``.
    """
    parser = _parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # argparse exits on --help (0) and on usage errors (2)
        return int(exc.code or 0)
    handler: Callable[[argparse.Namespace], int] = args.handler
    try:
        return handler(args)
    except FuzzySlideError as exc:
        print(f"fuzzyslide {args.command}: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except OSError as exc:
        print(f"fuzzyslide {args.command}: error: {exc.strerror or exc}: {exc.filename or ''}", file=sys.stderr)
        return EXIT_USAGE
