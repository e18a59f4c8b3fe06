"""Regenerate the figures of the paper's four simulations (Figs. 6-9) into a folder.

Each scenario writes ``<scenario>.png`` (laid out like the paper's figures), ``<scenario>.csv``
and the combined ``metrics.json``; the metrics table is printed.

Run:  python examples/ddmr_paper_figures.py [--out paper-figures] [--mode lookup|inference]
                                            [--tuning paper|smooth] [--duration 20]
"""

from __future__ import annotations

import argparse
import sys

from fuzzyslide.ddmr.model import RobotParameters
from fuzzyslide.ddmr.report import format_table, write_outputs
from fuzzyslide.ddmr.scenarios import SCENARIOS, TUNINGS, ScenarioResult, run_scenario


def main(argv: list[str] | None = None) -> list[ScenarioResult]:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", default="paper-figures")
    parser.add_argument("--mode", choices=("lookup", "inference"), default="lookup")
    parser.add_argument("--tuning", choices=tuple(TUNINGS), default="paper", help="gain preset (smooth: no chattering)")
    parser.add_argument("--duration", type=float, default=20.0)
    args = parser.parse_args(argv)
    results = []
    for k, name in enumerate(SCENARIOS, start=1):
        print(f"[{k}/{len(SCENARIOS)}] {name} ...", file=sys.stderr, flush=True)
        results.append(run_scenario(name, mode=args.mode, tuning=args.tuning, duration=args.duration))
    print(format_table(results))
    for path in write_outputs(results, args.out, RobotParameters()):
        print(f"wrote {path}")
    return results


if __name__ == "__main__":
    main()
