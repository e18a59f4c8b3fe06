"""The ``fuzzyslide ddmr`` command: the paper's simulations from the command line.

Registered with the library's command line (:func:`fuzzyslide.cli.registry.register_command`)
when imported; :data:`fuzzyslide.cli.registry.APPLICATIONS` names this module.  The simulation
modules are imported when the command runs, not when the parser is built.
"""

from __future__ import annotations

import argparse
import sys
from typing import Any, Literal

from ..cli.arguments import NO_VERIFY_HELP, load_map, load_rule_base, number_type, progress_bar
from ..cli.registry import EXIT_OK, register_command
from ..errors import ParameterError

__all__ = ["MAX_ROBOT_SAMPLES", "MAX_SAMPLES", "MAX_SUBSTEPS"]

MAX_SAMPLES = 10_000_000
"""Controller samples in one ddmr run (duration / ts): the logs of 1e7 samples take about 1 GB."""
MAX_SUBSTEPS = 10_000
"""RK4 steps per controller sample in ddmr."""
MAX_ROBOT_SAMPLES = 50_000_000
"""Robots x samples of one --monte-carlo study: each robot-sample logs a few floats (about 2 GB here)."""

_positive_seconds = number_type(float, low=0.0, low_inclusive=False)
_substeps = number_type(int, low=1, low_inclusive=True, high=MAX_SUBSTEPS)
_robots = number_type(int, low=1, low_inclusive=True)
_seed = number_type(int, low=0, low_inclusive=True)


def _add_arguments(ddmr: argparse.ArgumentParser) -> None:
    ddmr.add_argument(
        "--scenario", default="nominal", choices=("nominal", "uncertain", "saturated", "disturbed", "all")
    )
    ddmr.add_argument(
        "--mode",
        choices=("inference", "lookup"),
        help="fuzzy map: live inference on Table 1, or a lookup (default: the paper's Table 2)",
    )
    ddmr.add_argument("--lookup", metavar="FILE", help="a compiled lookup file to use as the map")
    ddmr.add_argument("--no-verify", action="store_true", help="with --lookup: " + NO_VERIFY_HELP)
    ddmr.add_argument("--rulebase", metavar="FILE", help="a rule base to use as the map")
    ddmr.add_argument(
        "--mapping",
        choices=("sign", "decoupled", "literal"),
        help="eq. (18): abs(u) sgn(b~), decoupled, or literal (documented as failing); default: the tuning's (sign)",
    )
    ddmr.add_argument("--g2", default="matrix", choices=("matrix", "elementwise"), help="form of ΔG2 in eq. (23)")
    ddmr.add_argument("--npc", default="printed", choices=("printed", "kanayama"), help="ω law of the NPC")
    ddmr.add_argument("--ts", type=_positive_seconds, default=1e-3, help="controller sample time (s), default 1 ms")
    ddmr.add_argument("--substeps", type=_substeps, default=10, help="RK4 steps per sample, default 10")
    ddmr.add_argument("--duration", type=_positive_seconds, default=20.0, help="horizon (s), default 20")
    ddmr.add_argument("--out", default="ddmr-out", metavar="DIR", help="folder for metrics.json, CSV and PNG")
    ddmr.add_argument(
        "--tuning",
        default="paper",
        choices=("paper", "smooth"),  # = scenarios.TUNINGS (a test checks), not imported when the parser is built
        help="gain preset: the paper's Table 5 (default), or 'smooth', which removes the chattering",
    )
    ddmr.add_argument("--monte-carlo", type=_robots, metavar="N", help="simulate N (>= 1) perturbed robots together")
    ddmr.add_argument(
        "--compare",
        action="store_true",
        help="run HDFSMC, a PI velocity loop and a boundary-layer SMC; one table, paths plotted together",
    )
    ddmr.add_argument("--seed", type=_seed, default=0, help="random seed of --monte-carlo (an integer >= 0)")
    ddmr.add_argument(
        "--workers",
        type=int,
        metavar="P",
        help="processes sharing the --monte-carlo robots (default: one per core, at least 250 robots each)",
    )


def _check_horizon(args: argparse.Namespace) -> None:
    """Refuse a ddmr run whose sample count would exhaust memory, before anything is allocated."""
    samples = round(args.duration / args.ts)
    if samples < 1:
        raise ParameterError(f"--duration {args.duration:g} is shorter than one sample (--ts {args.ts:g})")
    if samples > MAX_SAMPLES:
        raise ParameterError(
            f"--duration / --ts is {samples:.3g} samples, but at most {MAX_SAMPLES:.0e} are allowed "
            "(a shorter horizon or a larger --ts)"
        )
    robots = args.monte_carlo or 1
    if robots * samples > MAX_ROBOT_SAMPLES:
        raise ParameterError(
            f"--monte-carlo {robots} robots x {samples} samples is {robots * samples:.3g} robot-samples, "
            f"but at most {MAX_ROBOT_SAMPLES:.0e} are allowed (fewer robots, a shorter horizon or a larger --ts)"
        )


def _options(args: argparse.Namespace, fuzzy_map: Any, mode: Literal["inference", "lookup"]) -> dict[str, Any]:
    """The keyword options of a DDMR run, from the command line."""
    return {
        "fuzzy_map": fuzzy_map,
        "mode": mode,
        "mapping": args.mapping,
        "g2_form": args.g2,
        "npc_law": args.npc,
        "sample_time": args.ts,
        "substeps": args.substeps,
        "duration": args.duration,
        "tuning": args.tuning,
    }


def _run(args: argparse.Namespace) -> int:
    from .model import RobotParameters
    from .report import format_table, write_outputs
    from .scenarios import SCENARIOS, run_scenario

    _check_horizon(args)
    names = list(SCENARIOS) if args.scenario == "all" else [args.scenario]
    mode: Literal["inference", "lookup"] = "inference" if args.mode == "inference" else "lookup"
    fuzzy_map = None
    if args.lookup:
        fuzzy_map, mode = load_map(args.lookup, verify=not args.no_verify), "lookup"
    elif args.rulebase:
        fuzzy_map = load_rule_base(args.rulebase)
    if args.monte_carlo:
        return _monte_carlo(args, fuzzy_map, mode)
    if args.compare:
        return _compare_controllers(args, names, fuzzy_map, mode)
    results = []
    for k, name in enumerate(names, start=1):
        label = f"[{k}/{len(names)}] {name:<10}"
        results.append(run_scenario(name, progress=progress_bar(label), **_options(args, fuzzy_map, mode)))
        print(file=sys.stderr)
    print(format_table(results))
    for path in write_outputs(results, args.out, RobotParameters()):
        print(f"wrote {path}")
    return EXIT_OK


def _compare_controllers(
    args: argparse.Namespace, names: list[str], fuzzy_map: Any, mode: Literal["inference", "lookup"]
) -> int:
    """Every controller (HDFSMC, PI velocity loop, boundary-layer SMC) on every chosen scenario."""
    import json
    from pathlib import Path

    from .._io import atomic_write_text
    from .report import format_table
    from .scenarios import run_scenario

    controllers: tuple[Literal["hdfsmc", "pi", "smc"], ...] = ("hdfsmc", "pi", "smc")
    runs = {}
    total = len(controllers) * len(names)
    for k, (name, kind) in enumerate(((n, c) for n in names for c in controllers), start=1):
        label = f"[{k}/{total}] {name:<10} {kind:<6}"
        runs[name, kind] = run_scenario(
            name, controller=kind, progress=progress_bar(label), **_options(args, fuzzy_map, mode)
        )
        print(file=sys.stderr)
    print(format_table(list(runs.values())))
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    table = {f"{name}/{kind}": r.metrics for (name, kind), r in runs.items()}
    atomic_write_text(out / "compare.json", json.dumps(table, indent=2, allow_nan=False) + "\n")
    from ..plotting import save_figure
    from .report import compare_figure

    for name in names:
        save_figure(compare_figure([runs[name, kind] for kind in controllers]), out / f"compare-{name}.png")
        print(f"wrote {out / f'compare-{name}.png'}")
    print(f"wrote {out / 'compare.json'}")
    return EXIT_OK


def _monte_carlo(args: argparse.Namespace, fuzzy_map: Any, mode: Literal["inference", "lookup"]) -> int:
    import json
    from pathlib import Path

    from .._io import atomic_write_text
    from .scenarios import SCENARIOS, TRACKING_THRESHOLD, monte_carlo, window_suffix

    scenario = args.scenario
    if scenario not in SCENARIOS:
        raise ParameterError(f"--monte-carlo runs one scenario, but got {args.scenario!r}")

    if args.workers is not None and args.workers < 1:
        raise ParameterError(f"--workers must be at least 1, but got {args.workers}")
    result = monte_carlo(
        args.monte_carlo,
        seed=args.seed,
        scenario=scenario,
        workers=args.workers,
        progress=progress_bar(f"{args.monte_carlo} robots, {scenario}"),
        **_options(args, fuzzy_map, mode),
    )
    print(file=sys.stderr)
    summary = result.summary()
    print(
        f"{summary['robots']} robots ({scenario}, seed {args.seed}): {100 * summary['tracking_fraction']:.1f}% track "
        f"(final position error < {TRACKING_THRESHOLD} m)"
    )
    if summary["diverged_robots"]:
        print(
            f"  {summary['diverged_robots']} diverged (the first at t = {summary['first_diverged_at']:.3f} s): "
            "not in the percentiles below"
        )
    start = summary["measured_from_s"]
    for key, what in (
        ("final_position_error", "final position error"),
        ("rms_position_error" + window_suffix(start), f"RMS position error after {start:g} s"),
    ):
        values = summary[key + "_percentiles"]
        if None in values.values():
            print(f"  {what}: not measured: every robot diverged")
        else:
            print(f"  {what}: " + ", ".join(f"{p} {v:.4f} m" for p, v in values.items()))
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(out / "monte-carlo.json", json.dumps(summary, indent=2, allow_nan=False) + "\n")
    from ..plotting import save_figure
    from .report import monte_carlo_figure

    save_figure(monte_carlo_figure(result), out / "monte-carlo.png")
    print(f"wrote {out / 'monte-carlo.json'}\nwrote {out / 'monte-carlo.png'}")
    return EXIT_OK


register_command(
    "ddmr",
    _add_arguments,
    _run,
    help="simulate the paper's HDFSMC of a differential-drive robot (Figs. 6-9)",
)
