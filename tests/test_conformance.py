"""One conformance walk over every form of every system in fuzzylite's examples (.fll, .fis, .fcl, original/).

Each file either loads, or is refused with a FuzzySlideError whose message names what is not supported;
a loaded Mamdani system is evaluated on the inputs of its .fld table (the one fuzzylite computed for it,
or for its twin of the same name when the file is one of the originals under original/) and must give
the table's outputs to FLD_TOLERANCE of each output's range.  Anything else fails: another exception,
a refusal that names no feature, and above all a loaded system that answers differently (a silent
wrong answer).  The walk prints a table of counts per format; docs/user-guide/conformance.md records it.

The FCL-only walk in tests/test_fcl.py is the template; its helpers are reused from there.
"""

from __future__ import annotations

import functools
import re
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from fuzzyslide import MamdaniSystem
from fuzzyslide.errors import FuzzySlideError, RuleBaseError
from fuzzyslide.files import load
from tests.test_fcl import EXAMPLES, FLD_TOLERANCE, _conformance, _fld, _fuzzylite6, _off, _resolutions

SUFFIXES = (".fll", ".fis", ".fcl")
FORMS = (".fll", ".fis", ".fcl", "original .fll", "original .fis")
"""The table's rows: fuzzylite's exports by extension, then the MATLAB/Octave/fuzzylite originals."""

THRESHOLD_SYSTEMS = frozenset({"tank", "tipper1", "tanksg"})
"""The only systems allowed to match under fuzzylite 6's activation threshold.  Their .fld tables were
computed by fuzzylite 6.0 (the files say so), whose Rule::trigger fires a rule only when
Op::isGt(activation, 0.0), a comparison to within fuzzylite's precision of 1e-6: a rule activated below
1e-6 contributes nothing there, and a little in fuzzyslide (and in pyfuzzylite 8).  The rows where that
differs are not dropped: they are recomputed without those rules (tests.test_fcl._fuzzylite6) and must
then match to FLD_TOLERANCE like every other row."""

REASONS: tuple[tuple[str, str], ...] = (
    # (group, pattern on one problem of the refusal), most fundamental first: a file is counted under
    # the first group any of its problems matches.
    ("hybrid system", r"Type is 'hybrid'"),
    ("Tsukamoto", r"Tsukamoto|Type is 'tsukamoto'"),
    ("Takagi-Sugeno", r"Takagi-Sugeno terms|unknown term class '(Constant|Linear)'|Type is 'sugeno'"),
    ("aggregation 'none' (fuzzylite's Takagi-Sugeno and Tsukamoto outputs)", r"unknown aggregation 'none'"),
    ("chained rules", r"chained rules|in the condition is an output variable"),
    # fuzzylite exports a rule whose condition is on an output (chained) to .fis as all-zero input indices.
    ("rules without conditions (fuzzylite's .fis of a chained rule)", r"needs at least one input and one output index"),
    ("counts that disagree with the file", r"Num(Rules|MFs|Inputs|Outputs)=\d+, but"),
    ("hedge", r"hedges"),
    ("function terms", r"function terms|expected numbers after 'Function'"),
    ("state (lock-previous, DEFAULT := NC)", r"lock-previous|DEFAULT := NC"),
    ("term shape (unknown, or MATLAB's extra parameters)", r"unknown membership type|expects \d+ parameters, but"),
    ("variable without terms", r"has no (TERM|term|MF lines)"),
    ("empty output range", r"finite (with )?low < high"),
    ("names that are not identifiers", r"expected an identifier, but found"),
    ("keys fuzzylite adds to .fis (Default, Lock...)", r"unknown key '"),
    ("operators outside MATLAB's (fuzzylite's names, empty)", r"(And|Or|Imp|Agg)Method: expected one of"),
)


@dataclass(frozen=True)
class Outcome:
    """What the walk found for one file."""

    name: str  # relative to EXAMPLES
    form: str  # one of FORMS
    status: str  # matched, matched under threshold, refused, mismatched, loaded (no table), crashed
    reason: str = ""  # the refusal's group, or what did not match
    detail: str = ""  # the first line of the message, the largest deviation


def _form(path: Path) -> str:
    relative = path.relative_to(EXAMPLES)
    return f"original {path.suffix}" if relative.parts[0] == "original" else path.suffix


def _twin(path: Path, suffix: str) -> Path:
    """The file of fuzzylite's export that goes with ``path`` (itself for an export)."""
    relative = path.relative_to(EXAMPLES)
    if relative.parts[0] == "original":
        relative = Path(*relative.parts[1:])
    return (EXAMPLES / relative).with_suffix(suffix)


def _reason(error: FuzzySlideError) -> str | None:
    """The refusal's group: the first of REASONS that one of its problems matches (None: names none)."""
    problems = [m for _, m in error.problems] if isinstance(error, RuleBaseError) else [str(error)]
    for group, pattern in REASONS:
        if any(re.search(pattern, problem) for problem in problems):
            return group
    return None


def _system_for(path: Path, system: MamdaniSystem, resolution: int | None) -> MamdaniSystem:
    """The system at the resolution fuzzylite used: the file's own where the reader honours it."""
    wanted = f"midpoint:{resolution}" if resolution else None
    if wanted is None or system.settings.get("integration") == wanted:
        return system
    loaded = load(path, integration=wanted)
    assert isinstance(loaded, MamdaniSystem)
    return loaded


def _compare(path: Path, system: MamdaniSystem) -> Outcome:
    name, form = str(path.relative_to(EXAMPLES)), _form(path)
    table = _twin(path, ".fld")
    if not table.is_file():
        return Outcome(name, form, "loaded (no table)", detail=f"no {table.relative_to(EXAMPLES)}")
    header, rows = _fld(table)
    if header[: len(system.inputs)] != list(system.input_names) or not set(system.output_names) <= set(header):
        return Outcome(name, form, "mismatched", "variables", f"{system.input_names} {system.output_names} {header}")
    points = rows[:, : len(system.inputs)]
    resolutions = _resolutions(_twin(path, ".fll"))
    status, passed = "matched", set()
    for output in system.output_names:
        sampled = _system_for(path, system, resolutions.get(output))
        if sampled is not system:
            passed.add(resolutions[output])
        expected = rows[:, header.index(output)]
        off = _off(sampled, output, sampled.evaluate(points)[output], expected)
        if off <= FLD_TOLERANCE:
            continue
        if path.stem in THRESHOLD_SYSTEMS:
            off6 = _off(sampled, output, _fuzzylite6(sampled, points, output), expected)
            if off6 <= FLD_TOLERANCE:
                status = "matched under fuzzylite 6's threshold"
                continue
        return Outcome(name, form, "mismatched", output, f"{off:.3e} of the range")  # the first output off
    how = f"resolution {', '.join(map(str, sorted(passed)))} passed by the test" if passed else ""
    return Outcome(name, form, status, detail=how)


def _walk_one(path: Path) -> Outcome:
    name, form = str(path.relative_to(EXAMPLES)), _form(path)
    try:
        system = load(path)
    except FuzzySlideError as error:
        first = str(error).splitlines()[0]
        reason = _reason(error)
        return Outcome(name, form, "refused", reason, first) if reason else Outcome(name, form, "crashed", "", first)
    except Exception as error:  # the walk records it (and fails) rather than stopping at the first one
        return Outcome(name, form, "crashed", type(error).__name__, str(error).splitlines()[0] if str(error) else "")
    if not isinstance(system, MamdaniSystem):
        return Outcome(name, form, "crashed", "not a rule base", type(system).__name__)
    return _compare(path, system)


def _files() -> list[Path]:
    return sorted(p for p in _conformance().rglob("*") if p.suffix in SUFFIXES and p.is_file())


@functools.cache
def _walk() -> tuple[Outcome, ...]:
    return tuple(_walk_one(path) for path in _files())


XFAIL: dict[str, str] = {}
"""File -> the precise reason it does not match yet (strict: a file that starts matching must leave)."""


def _table(outcomes: tuple[Outcome, ...]) -> str:
    lines = [f"{'format':14} {'files':>5} {'loaded':>6} {'matched':>7} {'refused':>7} {'mismatched':>10}"]
    for form in FORMS:
        mine = [o for o in outcomes if o.form == form]
        loaded = [o for o in mine if o.status not in ("refused", "crashed")]
        matched = [o for o in mine if o.status.startswith("matched")]
        refused = [o for o in mine if o.status == "refused"]
        mismatched = [o for o in mine if o.status == "mismatched"]
        lines.append(
            f"{form:14} {len(mine):5d} {len(loaded):6d} {len(matched):7d} {len(refused):7d} {len(mismatched):10d}"
        )
    for form in FORMS:
        reasons = Counter(o.reason for o in outcomes if o.form == form and o.status == "refused")
        if reasons:
            lines.append(f"refused {form}: " + "; ".join(f"{n} {r}" for r, n in sorted(reasons.items())))
    for form in FORMS:
        passed = [o for o in outcomes if o.form == form and "passed by the test" in o.detail]
        if passed:
            lines.append(f"resolution not read from the {form} files, passed by the test: {len(passed)}")
    for o in outcomes:
        if o.status not in ("matched", "refused"):
            lines.append(f"  {o.status}: {o.name} {o.reason} {o.detail}".rstrip())
    return "\n".join(lines)


def _judge(outcomes: list[Outcome] | tuple[Outcome, ...]) -> list[str]:
    """Every outcome that fails the walk, as a line."""
    bad = []
    for o in outcomes:
        if o.status == "crashed":
            bad.append(f"{o.name}: refused or raised without naming an unsupported feature: {o.reason} {o.detail}")
        elif o.status == "mismatched" and o.name not in XFAIL:
            bad.append(f"{o.name}: loads but answers differently from the .fld ({o.reason}: {o.detail})")
        elif o.name in XFAIL and o.status != "mismatched":
            bad.append(f"{o.name}: listed in XFAIL but now {o.status}: remove it from XFAIL")
    return bad


@pytest.mark.slow
def test_conformance_walk(capsys: pytest.CaptureFixture[str]) -> None:
    """Every form of every example: loads and matches its .fld, or is refused naming the feature."""
    outcomes = _walk()
    with capsys.disabled():
        print(f"\nfuzzylite conformance ({len(outcomes)} files):\n{_table(outcomes)}")
    assert len(outcomes) == len(_files()) and {o.form for o in outcomes} == set(FORMS)
    bad = _judge(outcomes)
    assert not bad, "\n".join(bad)


@pytest.mark.slow
@pytest.mark.parametrize(
    "name",
    [pytest.param(n, marks=pytest.mark.xfail(strict=True, reason=r)) for n, r in XFAIL.items()]
    or [pytest.param("", marks=pytest.mark.skip(reason="no known mismatches: XFAIL is empty"))],
)
def test_known_mismatches(name: str) -> None:
    """Each XFAIL entry on its own, so that pytest reports it (strictly: one that passes fails)."""
    outcome = _walk_one(EXAMPLES / name)
    assert outcome.status.startswith("matched"), outcome


SAMPLE = (
    "mamdani/matlab/tipper.fll",  # Centroid 200: the resolution matters at 1e-6
    "mamdani/matlab/tipper.fcl",
    "original/mamdani/matlab/tipper.fis",  # MATLAB's own file against fuzzylite's table of its twin
    "mamdani/matlab/tank.fll",  # rows where fuzzylite 6 ignored activations below 1e-6
    "takagi-sugeno/matlab/tanksg.fcl",  # zero-order Takagi-Sugeno: constant consequents, weighted average
    "takagi-sugeno/matlab/sugeno1.fll",  # refused: Linear consequents
    "mamdani/Laundry.fcl",  # refused: chained rules
)


@pytest.mark.parametrize("name", SAMPLE)
def test_conformance_sample(name: str) -> None:
    """A few files of the walk, fast: the same verdict as the whole walk gives them."""
    outcome = _walk_one(_conformance() / name)
    assert not _judge([outcome]), outcome
    assert outcome.status != "loaded (no table)", outcome


def test_refusal_groups_name_the_feature() -> None:
    """The grouping reads the feature from the message; a message naming none is not a refusal."""
    linear = "term 'a': Takagi-Sugeno terms ('Linear') are not supported"
    assert _reason(RuleBaseError("x.fll", [("line 3", linear)])) == "Takagi-Sugeno"
    assert _reason(RuleBaseError("x.fis", [("line 2", "expected 'Key=value', but found 'oops'")])) is None
    assert _reason(FuzzySlideError("hedges on a consequent ('very') are not supported")) == "hedge"
    outcomes = [Outcome("a.fll", ".fll", "mismatched", "y", "1e-3"), Outcome("b.fll", ".fll", "crashed")]
    assert len(_judge(outcomes)) == 2
    assert np.isclose(FLD_TOLERANCE, 1e-6)


def test_the_comparison_has_teeth() -> None:
    """At fuzzyslide's exact centroid instead of fuzzylite's 200 samples, tipper is off by more than the
    tolerance: the walk does see a wrong answer, and the resolution it passes matters."""
    path = _conformance() / "mamdani/matlab/tipper.fll"
    system = load(path, integration="exact")
    assert isinstance(system, MamdaniSystem)
    header, rows = _fld(path.with_suffix(".fld"))
    values = system.evaluate(rows[:, :2])["tip"]
    assert _off(system, "tip", values, rows[:, header.index("tip")]) > 10 * FLD_TOLERANCE
    assert _compare(path, system).status == "matched"  # _compare passes Centroid 200 where the reader does not
