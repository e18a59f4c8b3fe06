"""MATLAB Fuzzy Logic Toolbox ``.fis`` files (version 2 text format): import and export.

A ``.fis`` file has ``[System]``, ``[InputN]``, ``[OutputN]`` and ``[Rules]`` sections.
Membership functions are ``MFk='name':'type',[params]`` with MATLAB's parameter
orders (``gaussmf [sigma c]``, ``gbellmf [a b c]``, ``sigmf [a c]``, ...).  A rule line
``1 -2, 3 (0.5) : 1`` gives one term index per input (0: not used, negative: NOT),
one per output, the weight and the connection (1: and, 2: or).

MATLAB evaluates with ``NumSamplePoints = 101``: import with
``integration="linspace:101"`` to reproduce ``evalfis``; the default is ``exact``.
"""

from __future__ import annotations

import math
import os
import re
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from ._io import atomic_write_text, read_input_text
from .engine import MamdaniSystem
from .errors import BuildError, FuzzySlideError, RuleBaseError
from .membership import (
    Bell,
    DifferenceOfSigmoids,
    Gaussian,
    MembershipFunction,
    PiShape,
    ProductOfSigmoids,
    Ramp,
    Sigmoid,
    SShape,
    Trapezoid,
    Triangle,
    TwoSidedGaussian,
    ZShape,
)
from .rules import Connective, Expression, Proposition, Rule, collapse_similar, locate_build_problems, merge_repeated
from .variable import InputVariable, OutputVariable, universe_problem

__all__ = ["read_fis", "write_fis"]

# MATLAB type -> (parameter count, constructor from MATLAB's parameter order).
_READERS: dict[str, tuple[int, Callable[[list[float]], MembershipFunction]]] = {
    "trimf": (3, lambda p: Triangle(p[0], p[1], p[2])),
    "trapmf": (4, lambda p: Trapezoid(p[0], p[1], p[2], p[3])),
    "gaussmf": (2, lambda p: Gaussian(mean=p[1], sigma=p[0])),
    "gauss2mf": (4, lambda p: TwoSidedGaussian(p[1], p[0], p[3], p[2])),
    "gbellmf": (3, lambda p: Bell(center=p[2], width=p[0], slope=p[1])),
    "sigmf": (2, lambda p: Sigmoid(inflection=p[1], slope=p[0])),
    "dsigmf": (4, lambda p: DifferenceOfSigmoids(p[1], p[0], p[3], p[2])),
    "psigmf": (4, lambda p: ProductOfSigmoids(p[1], p[0], p[3], p[2])),
    "smf": (2, lambda p: SShape(p[0], p[1])),
    "zmf": (2, lambda p: ZShape(p[0], p[1])),
    "pimf": (4, lambda p: PiShape(p[0], p[1], p[2], p[3])),
    "linsmf": (2, lambda p: Ramp(p[0], p[1])),
    "linzmf": (2, lambda p: Ramp(p[1], p[0])),
}


def _writer(mf: MembershipFunction) -> tuple[str, list[float]]:
    if isinstance(mf, Triangle):
        return "trimf", [mf.left, mf.peak, mf.right]
    if isinstance(mf, Trapezoid):
        return "trapmf", [mf.left, mf.left_top, mf.right_top, mf.right]
    if isinstance(mf, Gaussian):
        return "gaussmf", [mf.sigma, mf.mean]
    if isinstance(mf, TwoSidedGaussian):
        return "gauss2mf", [mf.left_sigma, mf.left_mean, mf.right_sigma, mf.right_mean]
    if isinstance(mf, Bell):
        return "gbellmf", [mf.width, mf.slope, mf.center]
    if isinstance(mf, Sigmoid):
        return "sigmf", [mf.slope, mf.inflection]
    if isinstance(mf, DifferenceOfSigmoids):
        return "dsigmf", [mf.rising, mf.left, mf.falling, mf.right]
    if isinstance(mf, ProductOfSigmoids):
        return "psigmf", [mf.rising, mf.left, mf.falling, mf.right]
    if isinstance(mf, SShape):
        return "smf", [mf.start, mf.end]
    if isinstance(mf, ZShape):
        return "zmf", [mf.start, mf.end]
    if isinstance(mf, PiShape):
        return "pimf", [mf.left, mf.left_top, mf.right_top, mf.right]
    if isinstance(mf, Ramp):
        return ("linsmf", [mf.start, mf.end]) if mf.start < mf.end else ("linzmf", [mf.end, mf.start])
    raise FuzzySlideError(f"{type(mf).__name__} has no MATLAB membership-function type")


_AND = {"min": "minimum", "prod": "product"}
_OR = {"max": "maximum", "probor": "probabilistic_sum"}
_IMP = {"min": "minimum", "prod": "product"}
_AGG = {"max": "maximum", "sum": "sum", "probor": "probabilistic_sum"}
_DEFUZZ = {
    "centroid": "centroid",
    "bisector": "bisector",
    "mom": "mean_of_maximum",
    "som": "smallest_of_maximum",
    "lom": "largest_of_maximum",
}
FIS_NAME_RULE = "a .fis name is written between single quotes: one printable line without a single quote (')"
"""The rule system, variable and term names follow to be written to ``.fis`` and read back the same."""

MAX_FIS_VARIABLES = 1024
"""Largest ``NumInputs`` / ``NumOutputs`` accepted.  Each variable needs its own section, so a
real file is bounded by its size; the limit stops a small file from claiming 1e9 variables and
making the reader loop (and collect one message) per claimed variable.  MATLAB systems have a
handful of inputs (a rule line holds one index per variable); 1024 is far beyond any real one."""

_MF_LINE = re.compile(r"^MF(\d+)\s*=\s*'([^']*)'\s*:\s*'([^']*)'\s*,\s*\[([^\]]*)\]\s*$")
_RULE_LINE = re.compile(r"^([-\d\s.]+),([-\d\s.]+)\(\s*([-+\d.eE]+)\s*\)\s*:\s*(\d)\s*$")


def _unquote(value: str) -> str:
    value = value.strip()
    return value[1:-1] if len(value) >= 2 and value[0] == value[-1] == "'" else value


@dataclass
class _FisVariable:
    """An ``[InputN]``/``[OutputN]`` section as read: terms in MF order, None for one with a problem."""

    name: str
    low: float
    high: float
    terms: list[tuple[str, MembershipFunction | None]]
    broken: bool
    """Something of it has a problem (reported): the system is not built, and the rules
    that use it are checked for problems of their own only."""


def _count_agrees(entry: tuple[int, str] | None, found: int) -> bool:
    """Whether a count such as ``NumMFs=3`` (absent: nothing to check) says ``found``."""
    if entry is None:
        return True
    try:
        return int(_unquote(entry[1])) == found
    except ValueError:
        return False


def _fis_term(
    number: int, text: str, position: int, problems: list[tuple[str, str]]
) -> tuple[str, MembershipFunction | None]:
    """The term of the ``position``-th MF line (line ``number``): its name, and its function or None."""
    match = _MF_LINE.match(text)
    if not match:
        problems.append((f"line {number}", f"expected MFk='name':'type',[params], but found {text!r}"))
        return "", None
    index, term_name, mf_type, params_text = match.groups()
    if int(index) != position:  # a rule's index k means the k-th MF: MFk must be the k-th line
        problems.append(
            (f"line {number}", f"MF{index} is MF line {position} of its section; expected MF{position} here")
        )
    if mf_type not in _READERS:
        problems.append(
            (f"line {number}", f"unknown membership type '{mf_type}'; expected one of: {', '.join(_READERS)}")
        )
        return term_name, None
    try:
        params = [float(v) for v in params_text.replace(",", " ").split()]
    except ValueError:
        problems.append((f"line {number}", f"expected numbers in [{params_text}]"))
        return term_name, None
    expected, build = _READERS[mf_type]
    if len(params) != expected:
        problems.append(
            (f"line {number}", f"{mf_type} expects {expected} parameters, but found {len(params)}: {params}")
        )
        return term_name, None
    try:
        return term_name, build(params)
    except FuzzySlideError as exc:
        problems.append((f"line {number}", f"{term_name}: {exc}"))
        return term_name, None


def _rule_index(text: str, rule: int, role: str, k: int, variables: list[_FisVariable | None]) -> int | str:
    """The term index ``text`` of a rule line, or the problem with it (a message)."""
    try:
        return int(text)
    except ValueError:
        pass
    variable = variables[k] if k < len(variables) else None
    named = f"{role} {k + 1}" + (f" ('{variable.name}')" if variable is not None else "")
    try:
        value = float(text)
    except ValueError:  # "1.2.3", "-", "." (the line's pattern allows digits, points and minus signs only)
        return f"rule {rule}: {named} index {text!r} is not a number"
    if value.is_integer():  # "2.0", "-1.": the integer written with a decimal point
        return int(value)
    if not math.isfinite(value):
        return f"rule {rule}: {named} index {text} is not a term index"
    return (
        f"rule {rule}: {named} index {text} is not an integer "
        "(hedges encoded in the decimals, as fuzzylite and Octave write them, are not supported yet)"
    )


def loads_fis(text: str, *, source: str = "<string>", integration: str | None = None) -> MamdaniSystem:
    """Read a Mamdani system from ``.fis`` text.

    Parameters
    ----------
    text
        The file's content.
    source
        Name used in error messages (the file path).
    integration
        Override the integration scheme (default ``exact``; ``"linspace:101"``
        reproduces MATLAB's ``evalfis``).

    Returns
    -------
    MamdaniSystem
        Its inputs clip values outside their range (as MATLAB does).

    Raises
    ------
    RuleBaseError
        Naming the line of every problem (unknown types, wrong parameter counts,
        rule indices out of range, ...).

    Examples
    --------
    One input, one output, two rules; at ``x = 0`` only ``low`` fires, and the
    centroid of the half triangle ``low`` on [0, 1] is 1/3:

    >>> system = loads_fis('''
    ... [System]
    ... Name='tiny'
    ... NumInputs=1
    ... NumOutputs=1
    ... [Input1]
    ... Name='x'
    ... Range=[0 1]
    ... MF1='low':'trimf',[-1 0 1]
    ... MF2='high':'trimf',[0 1 2]
    ... [Output1]
    ... Name='y'
    ... Range=[0 1]
    ... MF1='low':'trimf',[-1 0 1]
    ... MF2='high':'trimf',[0 1 2]
    ... [Rules]
    ... 1, 1 (1) : 1
    ... 2, 2 (1) : 1
    ... ''')
    >>> [str(rule) for rule in system.rules]
    ['if x is low then y is low', 'if x is high then y is high']
    >>> round(float(system.evaluate({"x": 0.0})["y"]), 12)
    0.333333333333
    """
    problems: list[tuple[str, str]] = []
    sections: dict[str, dict[str, tuple[int, str]]] = {}
    mfs: dict[str, list[tuple[int, str]]] = {}
    rule_lines: list[tuple[int, str]] = []
    headers: dict[str, int] = {}  # the line of each section's (first) header
    current = ""
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        if not line or line.startswith("%"):
            continue
        if line.startswith("[") and line.endswith("]"):
            current = line[1:-1]
            sections.setdefault(current, {})
            headers.setdefault(current, number)
            continue
        if current == "Rules":
            rule_lines.append((number, line))
        elif line.startswith("MF") and "=" in line:
            mfs.setdefault(current, []).append((number, line))
        elif "=" in line:
            key, _, value = line.partition("=")
            sections.setdefault(current, {})[key.strip()] = (number, value.strip())
        else:
            hint = " (a rule line, outside [Rules])" if _RULE_LINE.match(line) else ""
            problems.append((f"line {number}", f"expected 'Key=value', but found {line!r}{hint}"))
    system = sections.get("System")
    if system is None:
        raise RuleBaseError(source, [("", "missing [System] section")])

    def field(section: str, key: str, default: str | None = None) -> tuple[int, str]:
        """The line and value of ``key=``; if it is missing, line 0 and the default (none: a problem
        at the section's header, and an empty value, which the caller must not report again)."""
        entry = sections.get(section, {}).get(key)
        if entry is None:
            if default is None:
                problems.append((_header(section), f"[{section}]: missing '{key}'"))
                return 0, ""
            return 0, default
        return entry[0], _unquote(entry[1])

    def _header(section: str) -> str:
        return f"line {headers[section]}" if section in headers else f"[{section}]"

    kind = field("System", "Type", "mamdani")
    if kind[1].lower() != "mamdani":
        problems.append((f"line {kind[0]}", f"only Mamdani systems are supported, but Type is '{kind[1]}'"))
    options: dict[str, str] = {}
    for key, table, target in (
        ("AndMethod", _AND, "conjunction"),
        ("OrMethod", _OR, "disjunction"),
        ("ImpMethod", _IMP, "implication"),
        ("AggMethod", _AGG, "aggregation"),
        ("DefuzzMethod", _DEFUZZ, "defuzzifier"),
    ):
        at, value = field("System", key, next(iter(table)))
        if value not in table:
            problems.append((f"line {at}", f"{key}: expected one of {', '.join(table)}, but found '{value}'"))
        else:
            options[target] = table[value]

    def variables(prefix: str, count_key: str) -> list[_FisVariable | None]:
        """The ``[prefixK]`` variables, one per ``count_key``; None for a missing one (reported)."""
        present = sorted(int(name[len(prefix) :]) for name in sections if re.fullmatch(rf"{prefix}\d+", name))
        entry = sections["System"].get(count_key)
        if entry is None:
            problems.append(("[System]", f"missing '{count_key}' (the file has {len(present)} [{prefix}N] sections)"))
            counts_known[0] = False
            return []
        line, count_text = entry[0], _unquote(entry[1])
        try:
            claimed = float(count_text)
        except ValueError:
            claimed = math.nan
        if not (claimed.is_integer() and 0 <= claimed <= MAX_FIS_VARIABLES):
            problems.append(
                (
                    f"line {line}",
                    f"{count_key}: expected an integer from 0 to {MAX_FIS_VARIABLES} (MAX_FIS_VARIABLES), "
                    f"but found '{count_text}'",
                )
            )
            counts_known[0] = False
            return []
        count = int(claimed)
        if count == 0:
            kind = "input" if prefix == "Input" else "output"
            problems.append((f"line {line}", f"{count_key}=0, but a system needs at least one {kind} variable"))
        beyond = [f"[{prefix}{k}]" for k in present if not 1 <= k <= count]
        if beyond:
            shown = ", ".join(beyond[:3]) + (", ..." if len(beyond) > 3 else "")
            problems.append(
                (
                    f"line {line}",
                    f"{count_key}={count_text}, but the file has {len(present)} [{prefix}N] sections "
                    f"({shown} beyond it)",
                )
            )
            counts_known[0] = False  # the rule lines cannot be checked against a count in doubt
        out: list[_FisVariable | None] = []
        missing = [f"[{prefix}{k}]" for k in range(1, count + 1) if f"{prefix}{k}" not in sections]
        if missing:  # one message, however many: NumInputs=1000 is one slip
            shown = ", ".join(missing[:3]) + (f" and {len(missing) - 3} more" if len(missing) > 3 else "")
            what = "section" if len(missing) == 1 else "sections"
            problems.append((f"line {line}", f"{count_key}={count_text}, but there is no {shown} {what}"))
            counts_known[0] = False
        for k in range(1, count + 1):
            section = f"{prefix}{k}"
            if section not in sections:
                out.append(None)
                continue
            variable_where.setdefault(field(section, "Name", "")[1], f"[{section}]")
            name_line, name = field(section, "Name")
            broken = not name.isidentifier()
            if name_line and broken:  # (a missing Name is reported by field)
                problems.append((f"line {name_line}", f"Name: expected an identifier, but found '{name}'"))
            range_line, bounds = field(section, "Range")
            low = high = math.nan
            try:
                low, high = (float(v) for v in bounds.strip("[]").split())
            except ValueError:
                if range_line:  # (a missing Range is reported by field)
                    problems.append((f"line {range_line}", f"Range: expected [low high], but found '{bounds}'"))
                broken = True
            else:
                if not (math.isfinite(low) and math.isfinite(high) and low < high):
                    problems.append((f"line {range_line}", f"Range: expected finite low < high, but found '{bounds}'"))
                    broken = True
                elif universe_problem(low, high) is not None:
                    problems.append((f"line {range_line}", f"Range: {universe_problem(low, high)}"))
                    broken = True
            lines = mfs.get(section, [])
            if not _count_agrees(sections[section].get("NumMFs"), len(lines)):
                at, text = sections[section]["NumMFs"]
                problems.append((f"line {at}", f"NumMFs={text}, but [{section}] has {len(lines)} MF lines"))
            if not lines:
                problems.append((_header(section), f"[{section}] has no MF lines; a variable needs at least one term"))
                broken = True
            terms: list[tuple[str, MembershipFunction | None]] = []
            seen_terms: dict[str, int] = {}
            for position, (number, text_line) in enumerate(lines, start=1):
                term = _fis_term(number, text_line, position, problems)
                if term[0] in seen_terms:
                    problems.append((f"line {number}", f"duplicate term '{term[0]}' (also line {seen_terms[term[0]]})"))
                    term = (term[0], None)
                elif term[0]:
                    seen_terms[term[0]] = number
                broken = broken or term[1] is None
                terms.append(term)
            out.append(_FisVariable(name, low, high, terms, broken))
        return out

    counts_known = [True]  # False: a count is unusable, so rule lines cannot be checked against it
    variable_where: dict[str, str] = {}
    rule_where: list[str] = []
    raw_inputs = variables("Input", "NumInputs")
    raw_outputs = variables("Output", "NumOutputs")
    if not _count_agrees(system.get("NumRules"), len(rule_lines)):
        at, text = system["NumRules"]
        problems.append((f"line {at}", f"NumRules={text}, but [Rules] has {len(rule_lines)} rule lines"))
    elif not rule_lines:
        where, found = (
            (_header("Rules"), "[Rules] has no rule lines") if "Rules" in sections else ("", "the file has no [Rules]")
        )
        problems.append((where, f"a system needs at least one rule, but {found}"))
    before_rules = len(problems)
    rules: list[Rule] = []
    n_in, n_out = len(raw_inputs), len(raw_outputs)
    for ordinal, (number, line) in enumerate(rule_lines if counts_known[0] else (), start=1):
        match = _RULE_LINE.match(line)
        if not match:
            problems.append(
                (f"line {number}", f"expected 'i1 i2 ..., o1 ... (weight) : connection', but found {line!r}")
            )
            continue
        left, right, weight_text, connection = match.groups()
        ins = [_rule_index(v, ordinal, "input", k, raw_inputs) for k, v in enumerate(left.split())]
        outs = [_rule_index(v, ordinal, "output", k, raw_outputs) for k, v in enumerate(right.split())]
        if len(ins) != n_in or len(outs) != n_out:
            problems.append(
                (
                    f"line {number}",
                    f"expected {n_in} input and {n_out} output indices, but found {len(ins)} and {len(outs)}",
                )
            )
            continue
        bad = False
        for index in (*ins, *outs):
            if isinstance(index, str):
                problems.append((f"line {number}", index))
                bad = True
        propositions: list[Expression] = []
        consequents = []
        for k, index in enumerate(ins):
            variable = raw_inputs[k]
            if isinstance(index, str) or variable is None or not index or not variable.terms:  # (reported)
                continue
            if abs(index) > len(variable.terms):
                problems.append(
                    (
                        f"line {number}",
                        f"input {k + 1} ('{variable.name}') index {index} is out of range "
                        f"(it has {len(variable.terms)} terms)",
                    )
                )
                bad = True
            else:
                label = variable.terms[abs(index) - 1][0]
                propositions.append(Proposition(variable.name, label, ("not",) if index < 0 else ()))
        for k, index in enumerate(outs):
            variable = raw_outputs[k]
            if isinstance(index, str) or variable is None or not index or not variable.terms:  # (reported)
                continue
            if abs(index) > len(variable.terms) or index < 0:
                problems.append(
                    (
                        f"line {number}",
                        f"output {k + 1} ('{variable.name}') index {index} is out of range "
                        f"(expected 0..{len(variable.terms)}; negated outputs are not supported)",
                    )
                )
                bad = True
            else:
                consequents.append(Proposition(variable.name, variable.terms[index - 1][0]))
        if connection not in ("1", "2"):
            problems.append((f"line {number}", f"connection must be 1 (and) or 2 (or), but found {connection}"))
            bad = True
        if bad or None in (*raw_inputs, *raw_outputs) or any(v.broken for v in (*raw_inputs, *raw_outputs) if v):
            continue  # a broken variable is reported once, not in every rule that uses it
        if not propositions or not consequents:
            problems.append((f"line {number}", "a rule needs at least one input and one output index"))
            continue
        antecedent: Expression = (
            propositions[0]
            if len(propositions) == 1
            else Connective("and" if connection == "1" else "or", tuple(propositions))
        )
        try:
            rules.append(Rule(antecedent, tuple(consequents), float(weight_text)))
            rule_where.append(f"line {number}")
        except (FuzzySlideError, ValueError) as exc:
            problems.append((f"line {number}", str(exc)))
    # One cause (an MF line lost, a count wrong) failing many rule lines the same way: said once.
    problems[before_rules:] = merge_repeated([(where, "", message) for where, message in problems[before_rules:]])
    if problems:
        raise RuleBaseError(source, collapse_similar(sorted(problems, key=_line_order)))
    if integration is not None:
        options["integration"] = integration
    try:
        return MamdaniSystem(
            [InputVariable(v.name, v.low, v.high, _built(v), out_of_range="clip") for v in raw_inputs if v],
            [OutputVariable(v.name, v.low, v.high, _built(v)) for v in raw_outputs if v],
            rules,
            name=field("System", "Name", "")[1],
            **options,
        )
    except BuildError as exc:
        raise RuleBaseError(source, locate_build_problems(exc.problems, rule_where, variable_where)) from None
    except FuzzySlideError as exc:
        raise RuleBaseError(source, [("", str(exc))]) from None


def _line_order(problem: tuple[str, str]) -> int:
    """Problems in the order of the file: by line ("line 12"), those of no line first."""
    where = problem[0]
    return int(where[5:]) if where.startswith("line ") and where[5:].isdigit() else 0


def _built(variable: _FisVariable) -> list[tuple[str, MembershipFunction]]:
    """The terms of a variable without problems."""
    return [(name, mf) for name, mf in variable.terms if mf is not None]


def read_fis(path: str | os.PathLike[str], *, integration: str | None = None) -> MamdaniSystem:
    """Read a MATLAB ``.fis`` file (see :func:`loads_fis`).

    Parameters
    ----------
    path
        The file.
    integration
        Override the integration scheme (``"linspace:101"`` reproduces ``evalfis``).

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
    >>> path = write_fis(paper_system(), os.path.join(tempfile.mkdtemp(), "table1.fis"))
    >>> system = read_fis(path)
    >>> system.name, len(system.rules), round(float(system.evaluate({"s": -1.0, "ds": -1.0})["u"]), 12)
    ('hdfsmc-table1', 121, -0.933333333333)
    """
    return loads_fis(read_input_text(path), source=str(path), integration=integration)


def _number(value: float) -> str:
    return repr(float(value)) if not float(value).is_integer() else str(int(value))


def dumps_fis(system: MamdaniSystem) -> str:
    """The system as ``.fis`` text.

    Parameters
    ----------
    system
        The system to write.

    Returns
    -------
    str
        ``[System]``, ``[InputN]``, ``[OutputN]`` and ``[Rules]`` sections.

    Raises
    ------
    FuzzySlideError
        If it uses something MATLAB's format cannot express (other operators, hedges
        other than ``not``, mixed and/or, compound negations, per-output settings).

    Examples
    --------
    >>> from fuzzyslide.paper import paper_system
    >>> lines = dumps_fis(paper_system()).splitlines()
    >>> lines[:2], lines[-1]  # the last rule: s is PH (term 11) and ds is NH (term 1) -> u is ZE (term 6)
    (['[System]', "Name='hdfsmc-table1'"], '11 1, 6 (1) : 1')
    """
    variables = (*system.inputs, *system.outputs)
    names = [("system name", system.name), *(("variable", v.name) for v in variables)]
    names += [(f"term of {v.name!r}", t) for v in variables for t in v.term_names]
    for what, name in names:
        if "'" in name or not name.isprintable():
            raise FuzzySlideError(f"cannot write .fis: the {what} {name!r} breaks the rule: {FIS_NAME_RULE}")
    settings = dict(system.settings)
    for role in ("defuzzifier", "aggregation"):
        effective = {getattr(v, role) or settings[role] for v in system.outputs}
        if len(effective) > 1:
            raise FuzzySlideError(f"outputs use different {role}s {sorted(effective)}; MATLAB has one per system")
        settings[role] = effective.pop()
    reverse = {
        "conjunction": {v: k for k, v in _AND.items()},
        "disjunction": {v: k for k, v in _OR.items()},
        "implication": {v: k for k, v in _IMP.items()},
        "aggregation": {v: k for k, v in _AGG.items()},
        "defuzzifier": {v: k for k, v in _DEFUZZ.items()},
    }
    for role, table in reverse.items():
        if settings[role] not in table:
            raise FuzzySlideError(f"{role} '{settings[role]}' has no MATLAB equivalent")
    lines = [
        "[System]",
        f"Name='{system.name or 'fuzzyslide'}'",
        "Type='mamdani'",
        "Version=2.0",
        f"NumInputs={len(system.inputs)}",
        f"NumOutputs={len(system.outputs)}",
        f"NumRules={len(system.rules)}",
        f"AndMethod='{reverse['conjunction'][settings['conjunction']]}'",
        f"OrMethod='{reverse['disjunction'][settings['disjunction']]}'",
        f"ImpMethod='{reverse['implication'][settings['implication']]}'",
        f"AggMethod='{reverse['aggregation'][settings['aggregation']]}'",
        f"DefuzzMethod='{reverse['defuzzifier'][settings['defuzzifier']]}'",
        "",
    ]
    for prefix, variables in (("Input", system.inputs), ("Output", system.outputs)):
        for k, v in enumerate(variables, start=1):
            lines += [
                f"[{prefix}{k}]",
                f"Name='{v.name}'",
                f"Range=[{_number(v.low)} {_number(v.high)}]",
                f"NumMFs={len(v.terms)}",
            ]
            for j, (name, mf) in enumerate(v.terms, start=1):
                if mf.height != 1.0:
                    raise FuzzySlideError(f"term '{name}' of '{v.name}': heights have no MATLAB equivalent")
                kind, params = _writer(mf)
                lines.append(f"MF{j}='{name}':'{kind}',[{' '.join(_number(p) for p in params)}]")
            lines.append("")
    lines.append("[Rules]")
    for rule in system.rules:
        a = rule.antecedent
        operands = [a] if isinstance(a, Proposition) else list(getattr(a, "operands", []))
        if not isinstance(a, Proposition | Connective) or not all(isinstance(o, Proposition) for o in operands):
            raise FuzzySlideError(f"rule '{rule}': only flat and/or of propositions can be written to .fis")
        connection = "2" if isinstance(a, Connective) and a.operator == "or" else "1"
        ins = [0] * len(system.inputs)
        for p in operands:
            assert isinstance(p, Proposition)
            if any(h != "not" for h in p.hedges) or len(p.hedges) > 1:
                raise FuzzySlideError(f"rule '{rule}': hedges other than one 'not' cannot be written to .fis")
            k = system.input_names.index(p.variable)
            if ins[k]:
                raise FuzzySlideError(f"rule '{rule}': an input used twice cannot be written to .fis")
            index = system.inputs[k].index(p.term) + 1
            ins[k] = -index if p.hedges else index
        outs = [0] * len(system.outputs)
        for c in rule.consequents:
            k = system.output_names.index(c.variable)
            outs[k] = system.outputs[k].index(c.term) + 1
        weight = _number(rule.weight) if not math.isnan(rule.weight) else "1"
        lines.append(f"{' '.join(map(str, ins))}, {' '.join(map(str, outs))} ({weight}) : {connection}")
    return "\n".join(lines) + "\n"


def write_fis(system: MamdaniSystem, path: str | os.PathLike[str]) -> Path:
    """Write a MATLAB ``.fis`` file atomically.

    Parameters
    ----------
    system
        The system to write (see :func:`dumps_fis` for what MATLAB cannot express).
    path
        The file to write.

    Returns
    -------
    pathlib.Path
        The file written.

    Raises
    ------
    FuzzySlideError
        If the format cannot express the system.
    OSError
        If the folder does not exist or is not writable.

    Examples
    --------
    >>> import os, tempfile
    >>> from fuzzyslide.paper import paper_system
    >>> path = write_fis(paper_system(), os.path.join(tempfile.mkdtemp(), "table1.fis"))
    >>> path.read_text().splitlines()[:3]
    ['[System]', "Name='hdfsmc-table1'", "Type='mamdani'"]
    """
    return atomic_write_text(path, dumps_fis(system))
