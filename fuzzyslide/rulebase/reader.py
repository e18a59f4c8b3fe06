"""Reading the native TOML format: :func:`loads` and :func:`read_rulebase`, stage by stage.

Every stage runs whatever the problems of the others: each problem is reported with its key
path, all at once.  A variable with problems stays known by name (see
:func:`~fuzzyslide.rulebase.variables.read_variable`), so the tables and rules using it report
their own problems only.
"""

from __future__ import annotations

import os
import tomllib
from typing import Any

from .._io import NESTING_REPORTED, nesting_line, read_input_text
from ..defuzzify import lookup_defuzzifier
from ..engine import MamdaniSystem
from ..errors import BuildError, FuzzySlideError, RuleBaseError
from ..integration import parse_integration
from ..norms import lookup
from ..rules import Rule, RuleTable, locate_build_problems, merge_repeated, rule_problems
from ..variable import InputVariable, OutputVariable
from .schema import OPERATOR_KEYS, SCHEMA_VERSION, TOP_KEYS, Checker, type_name
from .tables import read_table
from .variables import read_variable

__all__ = ["loads", "read_rulebase"]

_OPERATOR_FAMILIES = {"conjunction": "t-norm", "disjunction": "s-norm", "implication": "implication"}


def loads(text: str, *, source: str = "<string>", integration: str | None = None) -> MamdaniSystem:
    """Read a system from native TOML text.

    Parameters
    ----------
    text
        The file's content.
    source
        Name used in error messages (the file path).
    integration
        Override the file's integration scheme.

    Returns
    -------
    MamdaniSystem

    Raises
    ------
    RuleBaseError
        With every problem found, each naming the key path.

    Examples
    --------
    In the dark the power is high: only ``dark`` fires at ``ambient = 0``, and the
    centroid of ``high`` clipped to [0, 1] is 2/3.

    >>> system = loads('''
    ... schema_version = 1
    ... name = "dimmer"
    ...
    ... [[inputs]]
    ... name = "ambient"
    ... range = [0.0, 1.0]
    ... terms = [
    ...     { name = "dark", shape = "triangle", parameters = [-1.0, 0.0, 1.0] },
    ...     { name = "bright", shape = "triangle", parameters = [0.0, 1.0, 2.0] },
    ... ]
    ...
    ... [[outputs]]
    ... name = "power"
    ... range = [0.0, 1.0]
    ... terms = [
    ...     { name = "low", shape = "triangle", parameters = [-1.0, 0.0, 1.0] },
    ...     { name = "high", shape = "triangle", parameters = [0.0, 1.0, 2.0] },
    ... ]
    ...
    ... [rules]
    ... statements = ["if ambient is dark then power is high", "if ambient is bright then power is low"]
    ... ''')
    >>> round(float(system.evaluate({"ambient": 0.0})["power"]), 12)
    0.666666666667
    """
    data = _parse_toml(text, source)
    checker = Checker(source)
    name, description = _top_level(checker, data)
    options = _operators(checker, data, integration)
    inputs, outputs = _variables(checker, data)
    rules: list[Rule | RuleTable | str] = []
    rule_where: list[str] = []  # the key path of each rule, tables expanded (as the engine numbers them)
    _tables(checker, data, rules, rule_where)
    section = checker.get(data, "rules", "", dict, required=False, default={})
    _statements(checker, section, rules, rule_where)
    _some_rule(checker, data, section, rules, rule_where)
    if checker.problems or any(v is None for v in (*inputs, *outputs)):
        raise RuleBaseError(source, checker.problems)
    try:
        return MamdaniSystem(
            [v for v in inputs if isinstance(v, InputVariable)],
            [v for v in outputs if isinstance(v, OutputVariable)],
            rules,
            name=name,
            description=description,
            **options,
        )
    except BuildError as exc:
        raise RuleBaseError(source, locate_build_problems(exc.problems, rule_where, checker.defined)) from None
    except FuzzySlideError as exc:
        raise RuleBaseError(source, [("", str(exc))]) from None


def _parse_toml(text: str, source: str) -> dict[str, Any]:
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise RuleBaseError(source, [("", f"not valid TOML: {exc}")]) from None
    except RecursionError:  # tomllib recurses once per level of nested arrays or inline tables
        deep = nesting_line(text, toml=True)
        raise RuleBaseError(
            source,
            [
                (
                    f"line {deep}" if deep else "",
                    "expected arrays and inline tables nested a few levels, but found them nested too deeply"
                    + (f" (deeper than {NESTING_REPORTED} levels from here)" if deep else ""),
                )
            ],
        ) from None


def _top_level(checker: Checker, data: dict[str, Any]) -> tuple[str, str]:
    """``schema_version``, unknown keys, ``name`` and ``description``."""
    version = checker.get(data, "schema_version", "", int)
    if version is not None and version != SCHEMA_VERSION:
        checker.problem("schema_version", f"expected {SCHEMA_VERSION}, but found {version}")
    for extra in sorted(set(data) - TOP_KEYS):
        checker.problem(extra, f"unknown key (expected one of: {', '.join(sorted(TOP_KEYS))})")
    name = checker.get(data, "name", "", str, required=False, default="")
    description = checker.get(data, "description", "", str, required=False, default="")
    return name, description


def _operators(checker: Checker, data: dict[str, Any], integration: str | None) -> dict[str, str]:
    """The system's settings of ``[operators]``, those that name a known operator."""
    operators = checker.get(data, "operators", "", dict, required=False, default={})
    options: dict[str, str] = {}
    for key, value in operators.items():
        if key not in OPERATOR_KEYS:
            checker.problem(f"operators.{key}", f"unknown key (expected one of: {', '.join(OPERATOR_KEYS)})")
        elif not isinstance(value, str):
            checker.problem(f"operators.{key}", f"expected a string, but found {type_name(value)} {value!r}")
        elif key == "integration" and integration is None and not _integration_ok(checker, value):
            continue  # reported with its key path here (the engine's message would not name it)
        elif key != "integration" and not _operator_ok(checker, key, value):
            continue
        else:
            options[key] = value
    if integration is not None:
        options["integration"] = integration
    return options


def _operator_ok(checker: Checker, key: str, value: str) -> bool:
    """Whether ``operators.key = value`` names a known operator (a problem with its key path if not)."""
    try:
        if key == "defuzzifier":
            lookup_defuzzifier(value)
        else:
            lookup(_OPERATOR_FAMILIES.get(key, key), value)
    except FuzzySlideError as exc:
        checker.problem(f"operators.{key}", str(exc))
        return False
    return True


def _integration_ok(checker: Checker, value: str) -> bool:
    try:
        parse_integration(value)
    except FuzzySlideError as exc:
        checker.problem("operators.integration", str(exc))
        return False
    return True


def _variables(
    checker: Checker, data: dict[str, Any]
) -> tuple[list[InputVariable | OutputVariable | None], list[InputVariable | OutputVariable | None]]:
    """``[[inputs]]`` and ``[[outputs]]``, each variable None where it has a problem."""
    given_inputs = checker.get(data, "inputs", "", list, default=None)
    given_outputs = checker.get(data, "outputs", "", list, default=None)
    for key, given in (("inputs", given_inputs), ("outputs", given_outputs)):
        if given == []:
            checker.problem(key, f"a system needs at least one {key[:-1]} variable, but the array is empty")
        elif given is None:  # missing or not an array (reported): the names of its variables are unknown
            checker.all_named = False
    inputs = [read_variable(checker, v, f"inputs[{k}]", output=False) for k, v in enumerate(given_inputs or [])]
    outputs = [read_variable(checker, v, f"outputs[{k}]", output=True) for k, v in enumerate(given_outputs or [])]
    return inputs, outputs


def _tables(checker: Checker, data: dict[str, Any], rules: list[Rule | RuleTable | str], rule_where: list[str]) -> None:
    for k, item in enumerate(checker.get(data, "tables", "", list, required=False, default=[])):
        table = read_table(checker, item, f"tables[{k}]")
        if table is not None:
            rules.append(table)
            rule_where += [
                f"tables[{k}].cells[{i}][{j}]"
                for i, row in enumerate(table.cells)
                for j, cell in enumerate(row)
                if cell is not None
            ]


def _statements(
    checker: Checker, section: dict[str, Any], rules: list[Rule | RuleTable | str], rule_where: list[str]
) -> None:
    """``[rules] statements``, each checked against the variables."""
    for extra in sorted(set(section) - {"statements"}):
        checker.problem(f"rules.{extra}", "unknown key (expected statements)")
    rule_found: list[tuple[str, str, str]] = []
    for k, statement in enumerate(checker.get(section, "statements", "rules", list, required=False, default=[])):
        where = f"rules.statements[{k}]"
        if not isinstance(statement, str):
            checker.problem(where, f"expected a rule statement string, but found {statement!r}")
            continue
        try:
            rule = Rule.parse(statement)
        except FuzzySlideError as exc:
            checker.problem(where, str(exc))
            continue
        found = rule_problems(rule, checker.inputs, checker.outputs, all_named=checker.all_named)
        rule_found += [(where, f"in rule {statement!r}: ", problem) for problem in found]
        rules.append(rule)
        rule_where.append(where)
    checker.problems += merge_repeated(rule_found)  # one cause failing many rules the same way: said once


def _some_rule(
    checker: Checker,
    data: dict[str, Any],
    section: dict[str, Any],
    rules: list[Rule | RuleTable | str],
    rule_where: list[str],
) -> None:
    """A system needs a rule: said when the file gives none (not when the rules it gives are broken)."""
    given = [data.get("tables", []), section.get("statements", [])]
    if not rule_where and all(isinstance(g, list) for g in given) and len(rules) == sum(map(len, given)):
        # no rule, and none given that is broken (reported): the file has none, or only empty tables
        where = "rules.statements" if "statements" in section else "tables" if data.get("tables") else "rules"
        has = "only empty rule tables" if data.get("tables") else "none"
        checker.problem(where, f"a system needs at least one rule, but the file has {has}")


def read_rulebase(path: str | os.PathLike[str], *, integration: str | None = None) -> MamdaniSystem:
    """Read a native ``.toml`` rule base.

    Parameters
    ----------
    path
        The file.
    integration
        Override the file's integration scheme.

    Returns
    -------
    MamdaniSystem

    Raises
    ------
    RuleBaseError
        If the file is malformed (every problem, with key paths).
    OSError
        If it cannot be read.

    Examples
    --------
    >>> import os, tempfile
    >>> from fuzzyslide.paper import paper_system
    >>> from fuzzyslide.rulebase import write_rulebase
    >>> path = write_rulebase(paper_system(), os.path.join(tempfile.mkdtemp(), "table1.toml"))
    >>> system = read_rulebase(path, integration="linspace:101")
    >>> len(system.rules), system.settings["integration"]
    (121, 'linspace:101')
    """
    return loads(read_input_text(path), source=str(path), integration=integration)
