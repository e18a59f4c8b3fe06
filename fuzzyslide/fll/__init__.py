"""fuzzylite's FLL format: import and export (Mamdani engines).

FLL is line-based: ``Engine:``, ``InputVariable:``, ``OutputVariable:`` and
``RuleBlock:`` sections, each followed by indented ``key: value`` lines.  Terms are
``term: NAME Class p1 p2 ... [height]``.  Class names, parameter orders and operator
names follow fuzzylite's; they are mapped onto fuzzyslide's registries here.

Not supported (an error names the line): Takagi-Sugeno terms (``Constant``,
``Linear``, ``Function``), ``Binary``, ``Arc``, ``SemiEllipse``, activation methods
other than ``General``, disabled variables or blocks, ``lock-previous: true`` and hedges
on consequents.  As fuzzylite's importer does, a key a section does not have (a typo
such as ``lock-rnage``) and a boolean other than ``true``/``false`` are refused.  Every
problem of the file is reported at once, each with its line; a variable with a problem
stays known by name, so the rules that use it report only problems of their own.
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Any

from ._io import atomic_write_text, read_input_text
from .engine import MamdaniSystem
from .errors import BuildError, FuzzySlideError, RuleBaseError
from .membership import (
    Bell,
    Concave,
    Cosine,
    DifferenceOfSigmoids,
    Gaussian,
    MembershipFunction,
    PiecewiseLinear,
    PiShape,
    ProductOfSigmoids,
    Ramp,
    Rectangle,
    Sigmoid,
    Spike,
    SShape,
    Trapezoid,
    Triangle,
    TwoSidedGaussian,
    ZShape,
)
from .norms import lookup
from .rules import (
    Rule,
    collapse_similar,
    locate_build_problems,
    merge_repeated,
    propositions,
    rule_problems,
    statement_word_problem,
)
from .variable import InputVariable, OutputVariable, universe_problem

__all__ = ["read_fll", "write_fll"]

# FLL class -> (fuzzyslide class, order of FLL parameters as fuzzyslide field names).
_TERMS: dict[str, tuple[type[MembershipFunction], tuple[str, ...]]] = {
    "Triangle": (Triangle, ("left", "peak", "right")),
    "Trapezoid": (Trapezoid, ("left", "left_top", "right_top", "right")),
    "Gaussian": (Gaussian, ("mean", "sigma")),
    "GaussianProduct": (TwoSidedGaussian, ("left_mean", "left_sigma", "right_mean", "right_sigma")),
    "Bell": (Bell, ("center", "width", "slope")),
    "Sigmoid": (Sigmoid, ("inflection", "slope")),
    "SigmoidDifference": (DifferenceOfSigmoids, ("left", "rising", "falling", "right")),
    "SigmoidProduct": (ProductOfSigmoids, ("left", "rising", "falling", "right")),
    "SShape": (SShape, ("start", "end")),
    "ZShape": (ZShape, ("start", "end")),
    "PiShape": (PiShape, ("left", "left_top", "right_top", "right")),
    "Ramp": (Ramp, ("start", "end")),
    "Rectangle": (Rectangle, ("start", "end")),
    "Spike": (Spike, ("center", "width")),
    "Cosine": (Cosine, ("center", "width")),
    "Concave": (Concave, ("inflection", "end")),
}
_CLASS_OF = {cls: (name, order) for name, (cls, order) in _TERMS.items()}

_NORMS = {
    "Minimum": "minimum",
    "AlgebraicProduct": "product",
    "BoundedDifference": "bounded_difference",
    "DrasticProduct": "drastic_product",
    "EinsteinProduct": "einstein_product",
    "HamacherProduct": "hamacher_product",
    "NilpotentMinimum": "nilpotent_minimum",
    "Maximum": "maximum",
    "AlgebraicSum": "probabilistic_sum",
    "BoundedSum": "bounded_sum",
    "DrasticSum": "drastic_sum",
    "EinsteinSum": "einstein_sum",
    "HamacherSum": "hamacher_sum",
    "NilpotentMaximum": "nilpotent_maximum",
    "UnboundedSum": "sum",
}
_NORM_NAMES = {v: k for k, v in _NORMS.items()}
_DEFUZZIFIERS = {
    "Centroid": "centroid",
    "Bisector": "bisector",
    "MeanOfMaximum": "mean_of_maximum",
    "SmallestOfMaximum": "smallest_of_maximum",
    "LargestOfMaximum": "largest_of_maximum",
    "WeightedAverage": "weighted_average",
}
_DEFUZZIFIER_NAMES = {v: k for k, v in _DEFUZZIFIERS.items()}
_SECTION_KEYS = {
    "Engine": ("description",),
    "InputVariable": ("description", "enabled", "range", "lock-range", "term"),
    "OutputVariable": (
        "description",
        "enabled",
        "range",
        "lock-range",
        "aggregation",
        "defuzzifier",
        "default",
        "lock-previous",
        "term",
    ),
    "RuleBlock": ("description", "enabled", "conjunction", "disjunction", "implication", "activation", "rule"),
}
"""The keys fuzzylite's FLL importer accepts in each section; it refuses any other (so do we)."""
_ALL_KEYS = {*_SECTION_KEYS, *(key for keys in _SECTION_KEYS.values() for key in keys)}


def _line_order(problem: tuple[str, str]) -> int:
    """Problems in the order of the file: by line ("line 12"), those of no line first."""
    where = problem[0]
    return int(where[5:]) if where.startswith("line ") and where[5:].isdigit() else 0


def _misplaced_keys(kind: str, label: str, fields: dict[str, list[tuple[int, str]]]) -> list[tuple[str, str]]:
    """The keys of a section that it does not have, as problems: one per key, however many lines.

    When they are all keys of another kind of section (the ``conjunction:``, ``rule:``, ...
    lines of a rule block after an output variable), that section's header line was most
    likely lost: one problem says so.
    """
    allowed = _SECTION_KEYS[kind]
    lines = {key: [number for number, _ in entries] for key, entries in fields.items() if key not in allowed}
    if not lines:
        return []
    numbers = sorted(number for found in lines.values() for number in found)
    homes = [home for home, keys in _SECTION_KEYS.items() if home != kind and all(key in keys for key in lines)]
    if homes and len(numbers) > 1:
        keys = ", ".join(key if len(found) == 1 else f"{key} ({len(found)} lines)" for key, found in lines.items())
        return [
            (
                f"line {numbers[0]}",
                f"{kind} '{label}' has no keys {keys}: these {len(numbers)} lines, to line {numbers[-1]}, are "
                f"those of a {' or '.join(homes)}; is the '{homes[0]}:' line missing before line {numbers[0]}?",
            )
        ]
    problems = []
    for key, found in lines.items():
        home = next((f"; it is a key of {h}" for h, keys in _SECTION_KEYS.items() if key in keys), "")
        also = "" if len(found) == 1 else f" (also on {len(found) - 1} more lines, to line {found[-1]})"
        message = f"'{key}' is not a key of {kind} (expected one of: {', '.join(allowed)}){home}{also}"
        problems.append((f"line {found[0]}", message))
    return problems


def _operator_ok(family: str, key: str) -> bool:
    """Whether fuzzyslide's ``key`` is an operator of ``family`` (a t-norm as conjunction, ...)."""
    try:
        lookup(family, key)
    except FuzzySlideError:
        return False
    return True


def _term(text: str, where: str, problems: list[tuple[str, str]]) -> tuple[str, MembershipFunction] | None:
    words = text.split()
    if len(words) < 2:
        problems.append((where, f"expected 'term: NAME Class parameters...', but found {text!r}"))
        return None
    name, kind, raw = words[0], words[1], words[2:]
    try:
        numbers = [float(w) for w in raw]
    except ValueError:
        problems.append((where, f"term '{name}': expected numbers after '{kind}', but found {' '.join(raw)!r}"))
        return None
    try:
        if kind == "Discrete":
            height = numbers.pop() if len(numbers) % 2 else 1.0
            pairs = tuple(zip(numbers[::2], numbers[1::2], strict=True))
            return name, PiecewiseLinear(pairs, height=height)
        if kind not in _TERMS:
            known = ", ".join(sorted([*_TERMS, "Discrete"]))
            problems.append((where, f"term '{name}': unknown term class '{kind}'; expected one of: {known}"))
            return None
        cls, order = _TERMS[kind]
        if len(numbers) not in (len(order), len(order) + 1):
            problems.append(
                (
                    where,
                    f"term '{name}': {kind} expects {len(order)} parameters "
                    f"({', '.join(order)}) and an optional height, but found {len(numbers)}",
                )
            )
            return None
        height = numbers[len(order)] if len(numbers) > len(order) else 1.0
        values = dict(zip(order, numbers, strict=False))
        return name, cls(**values, height=height)
    except FuzzySlideError as exc:
        problems.append((where, f"term '{name}': {exc}"))
        return None


def loads_fll(text: str, *, source: str = "<string>", integration: str | None = None) -> MamdaniSystem:
    """Read a Mamdani engine from FLL text.

    Input ``lock-range: false`` (fuzzylite's default) becomes ``out_of_range="none"``,
    ``true`` becomes ``"clip"``.  The integration is fuzzyslide's ``exact`` unless
    ``integration`` says otherwise (``"midpoint:1000"`` reproduces fuzzylite).

    Parameters
    ----------
    text
        The file's content.
    source
        Name used in error messages (the file path).
    integration
        Override the integration scheme.

    Returns
    -------
    MamdaniSystem

    Raises
    ------
    RuleBaseError
        Naming the line of every problem.

    Examples
    --------
    At ``x = 0`` only ``low`` fires: the centroid of the half triangle on [0, 1] is 1/3.

    >>> system = loads_fll('''
    ... Engine: tiny
    ... InputVariable: x
    ...   range: 0 1
    ...   lock-range: true
    ...   term: low Triangle -1 0 1
    ...   term: high Triangle 0 1 2
    ... OutputVariable: y
    ...   range: 0 1
    ...   term: low Triangle -1 0 1
    ...   term: high Triangle 0 1 2
    ... RuleBlock: rules
    ...   rule: if x is low then y is low
    ...   rule: if x is high then y is high
    ... ''')
    >>> system.name, system.inputs[0].out_of_range
    ('tiny', 'clip')
    >>> round(float(system.evaluate({"x": 0.0})["y"]), 12)
    0.333333333333
    """
    problems: list[tuple[str, str]] = []
    name = description = ""
    sections: list[tuple[str, str, int, dict[str, list[tuple[int, str]]]]] = []
    headless = False  # a line at the margin that is no key: a section header mistyped, its variable unknown
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.split("#", 1)[0].rstrip()
        if not line.strip():
            continue
        key, sep, value = line.strip().partition(":")
        value = value.strip()
        if not raw[:1].isspace() and (not sep or key not in _ALL_KEYS):
            headless = True
        if not sep:
            problems.append((f"line {number}", f"expected 'key: value', but found {line.strip()!r}"))
            continue
        if not raw[:1].isspace() and key in ("Engine", "InputVariable", "OutputVariable", "RuleBlock"):
            if key == "Engine":
                name = value
            sections.append((key, value, number, {}))
            continue
        if not sections:
            problems.append((f"line {number}", f"'{key}' outside a section (Engine, InputVariable, ...)"))
            continue
        sections[-1][3].setdefault(key, []).append((number, value))
    inputs: list[InputVariable] = []
    outputs: list[OutputVariable] = []
    rules: list[Rule] = []
    blocks: list[list[tuple[int, str]]] = []  # the rule lines of each rule block
    operators: dict[str, str] = {}

    def single(fields: dict[str, list[tuple[int, str]]], key: str, default: str = "") -> tuple[int, str]:
        values = fields.get(key)
        return values[-1] if values else (0, default)

    def norm(fields: dict[str, list[tuple[int, str]]], key: str, target: str) -> None:
        at, value = single(fields, key, "none")
        if value in ("", "none"):
            return
        mapped = _NORMS.get(value)
        family = {"conjunction": "t-norm", "disjunction": "s-norm"}.get(key, "implication")
        if mapped is None or not _operator_ok(family, mapped):
            known = ", ".join(name for name, k in _NORMS.items() if _operator_ok(family, k))
            problems.append((f"line {at}", f"{key}: unknown {family} '{value}'; expected one of: {known}"))
        else:
            operators[target] = mapped

    known_inputs: dict[str, tuple[str, ...] | None] = {}  # by name: term names, or None if unknown (broken)
    known_outputs: dict[str, tuple[str, ...] | None] = {}
    variable_where: dict[str, str] = {}
    rule_where: list[str] = []
    for kind, label, start, fields in sections:
        allowed = _SECTION_KEYS[kind]
        problems += _misplaced_keys(kind, label, fields)
        for key in ("enabled", "lock-range", "lock-previous"):
            at, flag = single(fields, key, "false")
            if key in allowed and flag not in ("true", "false"):
                problems.append((f"line {at}", f"{key}: expected true or false, but found {flag!r}"))
        if kind == "Engine":
            description = single(fields, "description")[1]
            continue
        at, enabled = single(fields, "enabled", "true")
        if enabled == "false":
            problems.append((f"line {at}", f"{kind} '{label}' is disabled; fuzzyslide imports enabled parts only"))
        if kind in ("InputVariable", "OutputVariable"):
            before = len(problems)
            at, bounds = single(fields, "range")
            low = high = math.nan
            parsed = False
            try:
                low, high = (float(v) for v in bounds.split())
                parsed = True
            except ValueError:
                problems.append(
                    (f"line {at or start}", f"{kind} '{label}': expected 'range: low high', but found {bounds!r}")
                )
            if parsed and not (math.isfinite(low) and math.isfinite(high) and low < high):
                message = f"{kind} '{label}': expected 'range: low high', finite with low < high, but found {bounds!r}"
                problems.append((f"line {at}", message))
            elif parsed and universe_problem(low, high) is not None:
                problems.append((f"line {at}", f"{kind} '{label}': range: {universe_problem(low, high)}"))
            term_lines = fields.get("term", [])
            if not term_lines:
                problems.append(
                    (f"line {start}", f"{kind} '{label}' has no term: lines; a variable needs at least one")
                )
            terms = [_term(v, f"line {n}", problems) for n, v in term_lines]
            names = [v.split()[0] if v.split() else None for _, v in term_lines]
            locked = single(fields, "lock-range", "false")[1] == "true"
            options: dict[str, Any] = {}
            if kind == "InputVariable":
                options["out_of_range"] = "clip" if locked else "none"
            else:
                at, previous = single(fields, "lock-previous", "false")
                if previous == "true":
                    problems.append(
                        (
                            f"line {at}",
                            "lock-previous: true (keep the previous output where no rule fires) is not supported; "
                            "fuzzyslide gives the default value there",
                        )
                    )
                at, default = single(fields, "default", "nan")
                try:
                    options["default"] = float(default)
                except ValueError:
                    problems.append((f"line {at}", f"default: expected a number or nan, but found {default!r}"))
                else:
                    if math.isinf(options["default"]):
                        problems.append(
                            (f"line {at}", f"default: expected a finite number or nan, but found {default!r}")
                        )
                defuzz_line, defuzz = single(fields, "defuzzifier", "Centroid")
                defuzz_name = defuzz.split()[0] if defuzz.split() else "Centroid"
                if defuzz_name not in _DEFUZZIFIERS:
                    problems.append(
                        (
                            f"line {defuzz_line}",
                            f"unknown defuzzifier '{defuzz_name}'; expected one of: {', '.join(_DEFUZZIFIERS)}",
                        )
                    )
                else:
                    options["defuzzifier"] = _DEFUZZIFIERS[defuzz_name]
                agg_line, aggregation = single(fields, "aggregation", "Maximum")
                if aggregation not in _NORMS or not _operator_ok("aggregation", _NORMS[aggregation]):
                    known = ", ".join(name for name, k in _NORMS.items() if _operator_ok("aggregation", k))
                    message = f"unknown aggregation '{aggregation}'; expected one of: {known}"
                    problems.append((f"line {agg_line}", message))
                else:
                    options["aggregation"] = _NORMS[aggregation]
            registry = known_inputs if kind == "InputVariable" else known_outputs
            variable_where.setdefault(label, f"line {start}")
            # its term names; None (unknown: the rules are not checked against them) if one is unreadable or none given
            registry[label] = tuple(n for n in names if n is not None) if names and None not in names else None
            if len(problems) > before:
                continue  # known by name, broken: the rules using it are checked for their own problems only
            pairs = [t for t in terms if t is not None]
            try:
                if kind == "InputVariable":
                    inputs.append(InputVariable(label, low, high, pairs, **options))
                else:
                    outputs.append(OutputVariable(label, low, high, pairs, **options))
            except (FuzzySlideError, ValueError) as exc:
                problems.append((f"line {start}", f"{kind} '{label}': {exc}"))
        else:
            norm(fields, "conjunction", "conjunction")
            norm(fields, "disjunction", "disjunction")
            norm(fields, "implication", "implication")
            at, activation = single(fields, "activation", "General")
            if activation.split()[:1] != ["General"]:
                problems.append((f"line {at}", f"activation: expected General, but found {activation!r}"))
            blocks.append(fields.get("rule", []))
    found: list[tuple[str, str, str]] = []
    for number, statement in (entry for block in blocks for entry in block):  # after every variable is known
        try:
            rule = Rule.parse(statement)
        except FuzzySlideError as exc:
            problems.append((f"line {number}", str(exc)))
            continue
        found += [
            (f"line {number}", f"in rule {statement!r}: ", problem)
            for problem in rule_problems(rule, known_inputs, known_outputs, all_named=not headless)
        ]
        rules.append(rule)
        rule_where.append(f"line {number}")
    problems += merge_repeated(found)  # one cause failing many rules the same way: said once
    # What the file lacks, said unless something given for it is broken (and reported): at the
    # header of the section that should hold it (the rule block, or the engine), or nowhere.
    starts = {kind: start for kind, _, start, _ in reversed(sections)}
    engine = f"line {starts['Engine']}" if "Engine" in starts else ""
    for role, registry in (("InputVariable", known_inputs), ("OutputVariable", known_outputs)):
        if not registry and not headless:
            problems.append((engine, f"a system needs at least one {role}, but the file has none"))
    if not any(blocks) and not any("rule" in fields for *_, fields in sections):
        found_here = "its RuleBlock has no rule: lines" if blocks else "the file has no RuleBlock"
        where = f"line {starts['RuleBlock']}" if "RuleBlock" in starts else engine
        problems.append((where, f"a system needs at least one rule, but {found_here}"))
    if problems:  # in the order of the file, each kind of problem found on many lines said once
        raise RuleBaseError(source, collapse_similar(sorted(problems, key=_line_order)))
    if integration is not None:
        operators["integration"] = integration
    try:
        return MamdaniSystem(inputs, outputs, rules, name=name, description=description, **operators)
    except BuildError as exc:
        raise RuleBaseError(source, locate_build_problems(exc.problems, rule_where, variable_where)) from None


def read_fll(path: str | os.PathLike[str], *, integration: str | None = None) -> MamdaniSystem:
    """Read a fuzzylite ``.fll`` file (see :func:`loads_fll`).

    Parameters
    ----------
    path
        The file.
    integration
        Override the integration scheme (``"midpoint:1000"`` reproduces fuzzylite).

    Returns
    -------
    MamdaniSystem

    Raises
    ------
    RuleBaseError
        If the file is malformed, naming the line of every problem.
    OSError
        If it cannot be read.

    Examples
    --------
    >>> import os, tempfile
    >>> from fuzzyslide.paper import paper_system
    >>> path = write_fll(paper_system(), os.path.join(tempfile.mkdtemp(), "table1.fll"))
    >>> system = read_fll(path)
    >>> system.name, len(system.rules), round(float(system.evaluate({"s": -1.0, "ds": -1.0})["u"]), 12)
    ('hdfsmc-table1', 121, -0.933333333333)
    """
    return loads_fll(read_input_text(path), source=str(path), integration=integration)


def _number(value: float) -> str:
    return "nan" if math.isnan(value) else repr(float(value))


def _term_text(name: str, mf: MembershipFunction) -> str:
    if isinstance(mf, PiecewiseLinear):
        numbers = [v for point in mf.points for v in point]
        kind = "Discrete"
    elif type(mf) in _CLASS_OF:
        kind, order = _CLASS_OF[type(mf)]
        numbers = [getattr(mf, field) for field in order]
    else:
        raise FuzzySlideError(f"term '{name}': {type(mf).__name__} has no fuzzylite equivalent")
    if mf.height != 1.0:
        numbers.append(mf.height)
    return f"  term: {name} {kind} " + " ".join(_number(v) for v in numbers)


FLL_NAME_RULE = (
    "an FLL name must be one word: printable, without whitespace, '#' (a comment) or parentheses, "
    "and not a rule keyword (if, then, and, or, is, with)"
)
"""The rule variable, term and hedge names follow to be written to FLL and read back the same."""

FLL_TEXT_RULE = "the engine's name and description must be one printable line without '#' or surrounding spaces"
"""The rule the engine's name and description follow to be written to FLL and read back the same."""


def _check_names(system: MamdaniSystem) -> None:
    """Refuse a name that FLL text cannot hold (it would read back as something else)."""
    for what, text in (("engine name", system.name), ("description", system.description)):
        if text and (not text.isprintable() or "#" in text or text != text.strip()):
            raise FuzzySlideError(f"cannot write FLL: the {what} {text!r} breaks the rule: {FLL_TEXT_RULE}")
    variables = (*system.inputs, *system.outputs)
    names = [("variable", v.name) for v in variables]
    names += [(f"term of {v.name!r}", t) for v in variables for t in v.term_names]
    names += [("hedge", h) for rule in system.rules for p in propositions(rule.antecedent) for h in p.hedges]
    for what, name in names:
        reason = "contains '#'" if "#" in name else statement_word_problem(name)
        if reason is not None:
            raise FuzzySlideError(f"cannot write FLL: the {what} {name!r} {reason}; {FLL_NAME_RULE}")


def dumps_fll(system: MamdaniSystem) -> str:
    """The system as FLL text.

    Parameters
    ----------
    system
        The system to write.

    Returns
    -------
    str
        ``Engine:``, ``InputVariable:``, ``OutputVariable:`` and ``RuleBlock:`` sections.

    Raises
    ------
    FuzzySlideError
        If a term or operator has no fuzzylite equivalent.

    Examples
    --------
    >>> from fuzzyslide.paper import paper_system
    >>> lines = dumps_fll(paper_system()).splitlines()
    >>> lines[0], lines[-1]
    ('Engine: hdfsmc-table1', '  rule: if s is PH and ds is NH then u is ZE')
    """
    _check_names(system)
    settings = system.settings
    lines = [f"Engine: {system.name or 'fuzzyslide'}"]
    if system.description:
        lines.append(f"  description: {system.description}")
    for v in system.inputs:
        if v.out_of_range == "raise":
            raise FuzzySlideError(f"input '{v.name}': out_of_range 'raise' has no fuzzylite equivalent")
        lines += [
            f"InputVariable: {v.name}",
            "  enabled: true",
            f"  range: {_number(v.low)} {_number(v.high)}",
            f"  lock-range: {'true' if v.out_of_range == 'clip' else 'false'}",
        ]
        lines += [_term_text(n, mf) for n, mf in v.terms]
    for out in system.outputs:
        aggregation = out.aggregation or settings["aggregation"]
        defuzzifier = out.defuzzifier or settings["defuzzifier"]
        if aggregation not in _NORM_NAMES or defuzzifier not in _DEFUZZIFIER_NAMES:
            raise FuzzySlideError(
                f"output '{out.name}': '{aggregation}' / '{defuzzifier}' have no fuzzylite equivalent"
            )
        lines += [
            f"OutputVariable: {out.name}",
            "  enabled: true",
            f"  range: {_number(out.low)} {_number(out.high)}",
            "  lock-range: false",
            f"  aggregation: {_NORM_NAMES[aggregation]}",
            f"  defuzzifier: {_DEFUZZIFIER_NAMES[defuzzifier]}",
            f"  default: {_number(out.default)}",
            "  lock-previous: false",
        ]
        lines += [_term_text(n, mf) for n, mf in out.terms]
    lines += ["RuleBlock: rules", "  enabled: true"]
    for key in ("conjunction", "disjunction", "implication"):
        if settings[key] not in _NORM_NAMES:
            raise FuzzySlideError(f"{key} '{settings[key]}' has no fuzzylite equivalent")
        lines.append(f"  {key}: {_NORM_NAMES[settings[key]]}")
    lines.append("  activation: General")
    lines += [f"  rule: {rule}" for rule in system.rules]
    return "\n".join(lines) + "\n"


def write_fll(system: MamdaniSystem, path: str | os.PathLike[str]) -> Path:
    """Write a fuzzylite ``.fll`` file atomically.

    Parameters
    ----------
    system
        The system to write (see :func:`dumps_fll` for what fuzzylite cannot express).
    path
        The file to write.

    Returns
    -------
    pathlib.Path
        The file written.

    Raises
    ------
    FuzzySlideError
        If a term or operator has no fuzzylite equivalent.
    OSError
        If the folder does not exist or is not writable.

    Examples
    --------
    >>> import os, tempfile
    >>> from fuzzyslide.paper import paper_system
    >>> path = write_fll(paper_system(), os.path.join(tempfile.mkdtemp(), "table1.fll"))
    >>> path.read_text().splitlines()[0]
    'Engine: hdfsmc-table1'
    """
    return atomic_write_text(path, dumps_fll(system))
