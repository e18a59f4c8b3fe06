"""fuzzyslide against another checkout of itself, measured in one run: did a change cost speed?

A refactor must not make the library slower.  Timings taken at different times on a shared
machine differ by more than the effects we look for, so this script measures both source
trees in the same run, interleaved (round 1: base, current; round 2: base, current; ...),
each in a fresh subprocess that imports ``fuzzyslide`` from its tree, and reports medians and
the ratio current / base (above 1: the current tree is slower).

    git clone -q . /tmp/base && git -C /tmp/base checkout -q <commit>
    python benchmarks/revisions.py --base /tmp/base            # about two minutes
    python benchmarks/revisions.py --base /tmp/base --quick    # about half a minute
    python benchmarks/revisions.py --base /tmp/base --dry-run  # every code path, tiny sizes

What is measured uses only API that both trees have (``load_shipped``, ``evaluate``,
``compile_lookup``, the controller's ``step`` and ``run_scenario``):

- the one-point path: ``evaluate`` with a dictionary of two floats, on the shipped Table 1
  system (exact inference) and on its compiled lookup;
- the batch path: ``evaluate`` on 8 and on 100,000 random points;
- ``compile_lookup`` of Table 1 on a 101 x 101 grid;
- the controller's scalar ``step`` in inference and in lookup mode;
- the DDMR loop: ``run_scenario("nominal")``, 20 s of robot time, in both modes.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve().parent
CURRENT = HERE.parent


def _best_per_call(call: Callable[[], object], calls: int, passes: int = 5) -> float:
    """Seconds per call: the best of ``passes`` passes of ``calls`` calls (noise only adds time)."""
    best = float("inf")
    for _ in range(passes):
        start = time.perf_counter()
        for _ in range(calls):
            call()
        best = min(best, (time.perf_counter() - start) / calls)
    return best


def measure(size: str) -> dict[str, float]:
    """One round of every measurement in this process (the tree on ``sys.path`` is the one measured)."""
    import numpy as np

    import fuzzyslide
    from fuzzyslide.ddmr.scenarios import run_scenario

    scale = {"full": 1.0, "quick": 0.2, "dry": 0.002}[size]
    system = fuzzyslide.load_shipped("hdfsmc-table1")
    table = fuzzyslide.compile_lookup(system, grid=11 if size == "dry" else 101, refinement=1)
    rng = np.random.default_rng(7)
    few = rng.uniform(-1.0, 1.0, size=(8, 2))
    many = rng.uniform(-1.0, 1.0, size=(max(10, round(100_000 * scale)), 2))
    point = {"s": 0.1234, "ds": -0.4321}
    calls = max(5, round(20_000 * scale))
    results = {
        "scalar evaluate, inference [us]": 1e6 * _best_per_call(lambda: system.evaluate(point), calls),
        "scalar evaluate, lookup [us]": 1e6 * _best_per_call(lambda: table.evaluate(point), calls),
        "batch evaluate, 8 points [us]": 1e6 * _best_per_call(lambda: system.evaluate(few), calls // 4),
        f"batch evaluate, {len(many)} points [ms]": 1e3 * _best_per_call(lambda: system.evaluate(many), 3, 3),
    }
    start = time.perf_counter()
    fuzzyslide.compile_lookup(system, grid=11 if size == "dry" else 101, refinement=1)
    results["compile_lookup 101x101 [ms]"] = 1e3 * (time.perf_counter() - start)
    for mode in ("inference", "lookup"):
        controller = fuzzyslide.FuzzySlidingModeController(
            system, mode=mode, kp=2.0, ki=0.5, gs=0.05, gds=0.001, gu=1.0, sample_time=1e-3
        )
        errors = [0.01 * float(e) for e in rng.standard_normal(calls)]
        steps = iter(errors * 5)
        results[f"controller step, {mode} [us]"] = 1e6 * _best_per_call(
            lambda c=controller, s=steps: c.step(next(s)), calls
        )
    duration = {"full": 20.0, "quick": 5.0, "dry": 0.05}[size]
    for mode in ("inference", "lookup"):
        start = time.perf_counter()
        run_scenario("nominal", mode=mode, duration=duration)  # type: ignore[arg-type]
        results[f"DDMR nominal {duration:g} s, {mode} [s]"] = time.perf_counter() - start
    return results


def _worker(tree: Path, size: str) -> dict[str, float]:
    """One round in a fresh interpreter that imports fuzzyslide from ``tree``."""
    environment = {**os.environ, "PYTHONPATH": str(tree), "MPLBACKEND": "Agg"}
    command = [sys.executable, str(HERE / "revisions.py"), "--worker", size]
    output = subprocess.run(command, env=environment, capture_output=True, text=True, cwd=tree)
    if output.returncode != 0:
        raise SystemExit(f"the worker for {tree} failed:\n{output.stderr}")
    found = json.loads(output.stdout.strip().splitlines()[-1])
    if Path(found.pop("__file__")).resolve().parents[1] != tree.resolve():
        raise SystemExit(f"the worker imported fuzzyslide from outside {tree}")
    return found


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--base", type=Path, help="the other checkout (its root, holding fuzzyslide/)")
    parser.add_argument("--rounds", type=int, default=None, help="interleaved rounds (default 5; quick 3)")
    parser.add_argument("--quick", action="store_true", help="reduced sizes and rounds")
    parser.add_argument("--dry-run", action="store_true", help="tiny sizes, one round: checks every code path")
    parser.add_argument("--json", metavar="PATH", help="also write the medians as JSON")
    parser.add_argument("--worker", metavar="SIZE", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.worker:
        import fuzzyslide

        print(json.dumps({**measure(args.worker), "__file__": fuzzyslide.__file__}))
        return 0
    if args.base is None or not (args.base / "fuzzyslide" / "__init__.py").is_file():
        parser.error("--base must be a checkout of fuzzyslide (a folder holding fuzzyslide/__init__.py)")
    size = "dry" if args.dry_run else "quick" if args.quick else "full"
    rounds = args.rounds or (1 if args.dry_run else 3 if args.quick else 5)
    trees = {"base": args.base.resolve(), "current": CURRENT}
    samples: dict[str, dict[str, list[float]]] = {name: {} for name in trees}
    for r in range(rounds):
        for name, tree in trees.items():
            print(f"\r  round {r + 1}/{rounds}: {name:<7}", end="", file=sys.stderr, flush=True)
            for key, value in _worker(tree, size).items():
                samples[name].setdefault(key, []).append(value)
    print(file=sys.stderr)
    medians: dict[str, Any] = {name: {k: statistics.median(v) for k, v in s.items()} for name, s in samples.items()}
    width = max(len(k) for k in [*medians["current"], f"measurement (median of {rounds} rounds)"])
    title = f"measurement (median of {rounds} rounds)"
    print(f"{title:<{width}}  {'base':>10}  {'current':>10}  {'ratio':>6}")
    for key, now in medians["current"].items():
        before = medians["base"].get(key, float("nan"))
        print(f"{key:<{width}}  {before:>10.4g}  {now:>10.4g}  {now / before:>6.3f}")
    print(f"base: {trees['base']}\ncurrent: {trees['current']}\nratio above 1: the current tree is slower")
    if args.json:
        Path(args.json).write_text(json.dumps({"rounds": rounds, "size": size, **medians}, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
