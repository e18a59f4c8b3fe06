"""Branch coverage floors, read from the JSON report of CI's test run (``coverage.json``).

The file formats are where a silent misread costs a user a different controller, so their
modules must keep at least :data:`FLOOR` of their branches and lines covered; the rest of the
package is reported, not gated.  A group is a module or a package (all its files together).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

FLOOR = 95.0
"""Percent of statements and branches covered (coverage.py's combined figure)."""

FORMAT_MODULES = ("fuzzyslide/fis", "fuzzyslide/fll", "fuzzyslide/fcl", "fuzzyslide/rulebase")
"""The file-format readers and writers: MATLAB .fis, fuzzylite .fll, IEC 61131-7 FCL, native TOML."""


def main(report: str = "coverage.json") -> int:
    files = json.loads(Path(report).read_text(encoding="utf-8"))["files"]
    failed = False
    print(f"{'format module':<24} {'covered':>8}  (floor {FLOOR:g}%)")
    for group in FORMAT_MODULES:
        members = [s["summary"] for name, s in files.items() if name == f"{group}.py" or name.startswith(f"{group}/")]
        if not members:
            print(f"{group:<24} {'missing':>8}  no file of this group is in the report")
            failed = True
            continue
        covered = sum(m["covered_lines"] + m.get("covered_branches", 0) for m in members)
        total = sum(m["num_statements"] + m.get("num_branches", 0) for m in members)
        percent = 100.0 * covered / total if total else 100.0
        verdict = "ok" if percent >= FLOOR else "BELOW THE FLOOR"
        failed |= percent < FLOOR
        print(f"{group:<24} {percent:>7.1f}%  {verdict}")
    return 1 if failed else 0


if __name__ == "__main__":
    raise SystemExit(main(*sys.argv[1:]))
