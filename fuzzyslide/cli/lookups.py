"""The lookup commands: compile (a rule base to a lookup table, or check one) and compare (two maps).

Registered after the commands of :mod:`~fuzzyslide.cli.commands`, in the order of ``fuzzyslide --help``.
"""

from __future__ import annotations

import argparse
import os
import sys
from typing import Any

import numpy as np

from ..errors import ParameterError
from ..variable import InputVariable
from .arguments import (
    COMPILE_PROGRESS_POINTS,
    MAX_GRID,
    NO_VERIFY_HELP,
    RULE_BASE_HELP,
    grid_points,
    load_map,
    load_rule_base,
    positive_number,
    progress_bar,
    split_list,
)
from .registry import EXIT_OK, EXIT_PROBLEMS, register_command

__all__: list[str] = []


def _grid(text: str) -> int | tuple[int, int]:
    rows, sep, cols = text.lower().partition("x")
    try:
        sizes = (int(rows), int(cols)) if sep else (int(rows),)
    except ValueError:
        raise ParameterError(f"--grid: expected N or NxM, but got {text!r}") from None
    if not all(2 <= n <= MAX_GRID for n in sizes):
        raise ParameterError(f"--grid: expected 2 to {MAX_GRID} points per axis, but got {text!r}")
    return (sizes[0], sizes[1]) if len(sizes) == 2 else sizes[0]


def _numbers(text: str, what: str) -> list[float]:
    try:
        return [float(v) for v in split_list(text, what)]
    except ValueError:
        raise ParameterError(f"{what}: expected comma-separated numbers, but got {text!r}") from None


def _breakpoints(values: list[float], variable: InputVariable, what: str) -> list[float]:
    """``values`` if they are a lookup axis of ``variable``: at least two, strictly increasing, in its range."""
    if len(values) < 2:
        raise ParameterError(f"{what}: expected at least 2 breakpoints, but got {len(values)}")
    for value in values:
        if not np.isfinite(value):
            raise ParameterError(f"{what}: expected finite numbers, but got {value:g}")
        if not variable.low <= value <= variable.high:
            raise ParameterError(
                f"{what}: {value:g} is outside the range [{variable.low:g}, {variable.high:g}] of input "
                f"'{variable.name}'; a lookup's breakpoints lie in its inputs' ranges (it clamps beyond its ends)"
            )
    from itertools import pairwise

    for before, value in pairwise(values):
        if value == before:
            raise ParameterError(f"{what}: {value:g} is given twice; expected strictly increasing breakpoints")
        if value < before:
            raise ParameterError(f"{what}: {value:g} comes after {before:g}; expected strictly increasing breakpoints")
    return values


def _explicit_breakpoints(system: Any, extra: list[str]) -> dict[str, list[float]]:
    """The ``--breakpoints-<input> v1,v2,...`` options of compile (argparse leaves them in ``extra``)."""
    breakpoints: dict[str, list[float]] = {}
    k = 0
    while k < len(extra):
        item = extra[k]
        if not item.startswith("--breakpoints-"):
            raise ParameterError(f"unknown option {item!r}")
        name, sep, value = item[len("--breakpoints-") :].partition("=")
        if not sep:
            if k + 1 >= len(extra):
                raise ParameterError(f"{item}: expected a comma-separated list of numbers")
            value = extra[k + 1]
            k += 1
        if name not in system.input_names:
            raise ParameterError(
                f"--breakpoints-{name}: '{name}' is not an input; inputs: {', '.join(system.input_names)}"
            )
        if name in breakpoints:
            raise ParameterError(f"--breakpoints-{name} is given twice; give each input's breakpoints once")
        variable = system.inputs[system.input_names.index(name)]
        breakpoints[name] = _breakpoints(_numbers(value, f"--breakpoints-{name}"), variable, f"--breakpoints-{name}")
        k += 1
    return breakpoints


def _check_fresh(args: argparse.Namespace) -> int:
    """compile --check: fresh 0; stale or edited 1 (each reported); no or no readable rule base 2."""
    from ..lookup import check_lookup

    status = check_lookup(args.rulebase)
    lookup, source = status.lookup, status.source
    if status.stale:
        print(f"{lookup}: stale: {source} changed since it was compiled; run fuzzyslide compile again")
    if status.edited:
        print(
            f"{lookup}: edited: its grid or values do not match their digest (values_sha256): changed by hand "
            f"or corrupted since it was written; compile it again from {source}"
        )
    if not status.fresh:
        return EXIT_PROBLEMS
    unchecked = (
        "; its values are not checked: it records no values_sha256 (written by an older fuzzyslide; "
        "compile it again to record one)"
    )
    print(f"{lookup}: fresh ({source} unchanged{unchecked if status.edited is None else ''})")
    return EXIT_OK


def _compile(args: argparse.Namespace, extra: list[str]) -> int:
    from pathlib import Path

    from ..lookup import compile_lookup, write_lookup

    if args.check:
        return _check_fresh(args)
    if not args.output:
        raise ParameterError("compile needs -o OUT (or --check LOOKUP)")
    system = load_rule_base(args.rulebase)
    breakpoints = _explicit_breakpoints(system, extra)
    names = system.input_names
    target = Path(args.output)
    relative = os.path.relpath(Path(args.rulebase).resolve(), target.resolve().parent)
    bar = progress_bar(f"compiling {args.rulebase}")
    shown = False

    def progress(done: int, total: int) -> None:  # only for compiles long enough to wait for
        nonlocal shown
        if total >= COMPILE_PROGRESS_POINTS:
            bar(done, total)
            shown = True

    table = compile_lookup(
        system,
        output=args.output_name,
        row_breakpoints=breakpoints.get(names[0]) if len(names) == 2 else None,
        column_breakpoints=breakpoints.get(names[1]) if len(names) == 2 else None,
        grid=_grid(args.grid) if args.grid else None,
        tolerance=args.tolerance,
        integration=args.integration,
        source_path=args.rulebase,
        progress=progress,
    )
    if shown:
        print(file=sys.stderr)
    table.provenance["source_path"] = relative
    write_lookup(table, target, format=args.format)
    error = table.provenance["max_interpolation_error"]
    print(
        f"wrote {target}: {table.values.shape[0]}x{table.values.shape[1]} table of {table.output}, "
        f"max interpolation error {error:.3g} (grid refined x8)"
    )
    return EXIT_OK


def _compare(args: argparse.Namespace) -> int:
    first, second = (load_map(path, verify=not args.no_verify) for path in (args.first, args.second))
    names = list(first.input_names)
    if sorted(names) != sorted(second.input_names) or len(names) != 2:
        raise ParameterError(
            f"compare needs two two-input maps with the same inputs, but got {names} and {list(second.input_names)}"
        )
    output = first.output_names[0]
    if output not in second.output_names:
        raise ParameterError(f"'{output}' is not an output of {args.second}")

    def span(thing: Any, k: int) -> tuple[float, float]:
        if hasattr(thing, "row_breakpoints"):
            axis = thing.row_breakpoints if thing.input_names[0] == names[k] else thing.column_breakpoints
            return float(axis[0]), float(axis[-1])
        v = thing.inputs[list(thing.input_names).index(names[k])]
        return v.low, v.high

    bounds = [
        (max(span(first, k)[0], span(second, k)[0]), min(span(first, k)[1], span(second, k)[1])) for k in range(2)
    ]
    axes = [np.linspace(lo, hi, args.grid) for lo, hi in bounds]
    from ..lookup import GRID_CHUNK_POINTS, evaluate_grid

    # A block of rows at a time: the memory is the difference (8 bytes a point) and one block's
    # temporaries (GRID_CHUNK_POINTS points), whatever the grid.
    difference = np.empty((axes[0].size, axes[1].size))
    step = max(1, GRID_CHUNK_POINTS // axes[1].size)
    for start in range(0, axes[0].size, step):
        rows = axes[0][start : start + step]
        block = evaluate_grid(first, rows, axes[1], names=(names[0], names[1]), output=output)
        block -= evaluate_grid(second, rows, axes[1], names=(names[0], names[1]), output=output)
        np.abs(block, out=difference[start : start + step])
    k = int(np.nanargmax(difference))
    i, j = np.unravel_index(k, difference.shape)
    print(f"{output}: {args.first} vs {args.second} on a {args.grid}x{args.grid} grid")
    print(f"  max |difference| {difference.max():.6g} at {names[0]}={axes[0][i]:.6g}, {names[1]}={axes[1][j]:.6g}")
    print(f"  mean |difference| {np.nanmean(difference):.6g}")
    if args.plot:
        from ..plotting import axis_label, difference_figure, save_figure

        variable = next((v for m in (first, second) for v in getattr(m, "outputs", ()) if v.name == output), None)
        unit = axis_label(output, variable).split(" ", 1)[1] if variable is not None else f"(unit of {output})"
        title = f"|{args.first} - {args.second}| ({output})"
        figure = difference_figure(axes, difference, names, title=title, value_label=f"|Δ{output}| {unit}")
        save_figure(figure, args.plot)
        print(f"wrote {args.plot}")
    return EXIT_OK


def _compile_arguments(comp: argparse.ArgumentParser) -> None:
    comp.add_argument("rulebase", help=RULE_BASE_HELP + " (with --check: the lookup file)")
    comp.add_argument("-o", "--output", metavar="OUT", help="lookup file: .csv, .json, or .h with --format c")
    comp.add_argument("--output-name", metavar="NAME", help="which output (default the first)")
    comp.add_argument("--grid", metavar="N|NxM", help="uniform grid (default: the input terms' peaks)")
    comp.add_argument(
        "--tolerance", type=positive_number, metavar="TOL", help="smallest uniform grid with error below TOL"
    )
    comp.add_argument("--integration", metavar="SCHEME", help="exact, linspace:N or midpoint:N")
    comp.add_argument("--format", choices=("csv", "json", "c"), help="default from the extension")
    comp.add_argument(
        "--check",
        action="store_true",
        help="exit 1 if the lookup is stale (its rule base changed since compiling) or edited (its values do not "
        "match their digest)",
    )
    comp.epilog = (
        "Explicit grids: --breakpoints-<input> v1,v2,... (once per input; at least two, strictly increasing, "
        "within the input's range)."
    )


def _compare_arguments(compare: argparse.ArgumentParser) -> None:
    compare.add_argument("first")
    compare.add_argument("second")
    compare.add_argument(
        "--grid", type=grid_points, default=201, help=f"evaluation grid per axis, 2 to {MAX_GRID} (default 201)"
    )
    compare.add_argument("--plot", metavar="PNG", help="heat map of the difference")
    compare.add_argument("--no-verify", action="store_true", help=NO_VERIFY_HELP)


register_command(
    "compile",
    _compile_arguments,
    _compile,
    help="compile a two-input rule base to a lookup table (CSV, JSON or a C header)",
    takes_extra=True,
)
register_command(
    "compare",
    _compare_arguments,
    _compare,
    help="compare two lookups or a lookup and a rule base: max/mean difference",
)
