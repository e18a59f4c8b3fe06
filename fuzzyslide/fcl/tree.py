"""FCL's parse tree: the blocks of a function block as the reader found them, each with its line.

The reader (:mod:`~fuzzyslide.fcl.reader`) fills it statement by statement; the assembler
(:mod:`~fuzzyslide.fcl.assembler`) checks it across blocks and builds the system.  Every value
keeps the line it was read at, so that a problem found later is reported there.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import NamedTuple

from ..membership import MembershipFunction
from ..rules import Rule

__all__ = [
    "Code",
    "Default",
    "DsigmParameters",
    "Range",
    "RuleBlock",
    "Section",
    "Setting",
    "Term",
    "Variable",
    "WrittenRule",
]


class Range(NamedTuple):
    """``RANGE := (low .. high);`` and its line.

    Examples
    --------
    >>> Range(0.0, 1.0, 4).high
    1.0
    """

    low: float
    high: float
    line: int


class Setting(NamedTuple):
    """A code of a ``DEFUZZIFY`` block (``METHOD``, ``ACCU``) and its line.

    Examples
    --------
    >>> Setting("COG", 12)
    Setting(value='COG', line=12)
    """

    value: str
    line: int


class Default(NamedTuple):
    """``DEFAULT := value;`` and its line.

    Examples
    --------
    >>> Default(float("nan"), 13).line
    13
    """

    value: float
    line: int


class Code(NamedTuple):
    """An operator of a ``RULEBLOCK`` (``AND``, ``OR``, ``ACT``, ``ACCU``): as written, fuzzyslide's key, line.

    Examples
    --------
    >>> Code("MIN", "minimum", 20).key
    'minimum'
    """

    written: str
    key: str
    line: int


class WrittenRule(NamedTuple):
    """A ``RULE label : ...`` as read: its line, its label and the rule.

    Examples
    --------
    >>> from fuzzyslide.rules import Rule
    >>> WrittenRule(21, "1", Rule.parse("if x is a then y is b")).label
    '1'
    """

    line: int
    label: str
    rule: Rule


class DsigmParameters(NamedTuple):
    """jFuzzyLogic's ``DSIGM a1 c1 a2 c2``, kept to check where it agrees with fuzzyslide's curve.

    Examples
    --------
    >>> DsigmParameters(2.0, 1.0, 2.0, 3.0).c2
    3.0
    """

    a1: float
    c1: float
    a2: float
    c2: float


@dataclass
class Term:
    """A ``TERM name := shape;`` of a ``FUZZIFY`` or ``DEFUZZIFY`` block.

    Parameters
    ----------
    name : str
        The term's name.
    line : int
        Where it is defined.
    function : MembershipFunction
        Its curve.
    dsigm : DsigmParameters or None
        jFuzzyLogic's parameters when the term is a ``DSIGM``.

    Examples
    --------
    >>> from fuzzyslide.membership import Triangle
    >>> Term("low", 5, Triangle(0.0, 0.5, 1.0)).name
    'low'
    """

    name: str
    line: int
    function: MembershipFunction
    dsigm: DsigmParameters | None = None


@dataclass
class Variable:
    """A ``name : REAL;`` of ``VAR_INPUT`` or ``VAR_OUTPUT``.

    Parameters
    ----------
    name : str
        The variable's name.
    line : int
        Where it is declared.
    role : {"input", "output"}
        The block it is declared in.
    range : Range or None
        jFuzzyLogic's ``RANGE`` after the declaration.

    Examples
    --------
    >>> Variable("x", 2, "input").range is None
    True
    """

    name: str
    line: int
    role: str
    range: Range | None = None


@dataclass
class Section:
    """A ``FUZZIFY`` or ``DEFUZZIFY`` block.

    Parameters
    ----------
    name : str
        The variable it defines.
    line : int
        Where the block starts.
    output : bool
        A ``DEFUZZIFY`` block.
    terms : list of Term
        Its terms, in order.
    range : Range or None
        Its ``RANGE``.
    method : Setting or None
        ``METHOD`` (the code in upper case).
    accu : Setting or None
        ``ACCU`` (fuzzylite writes it here).
    default : Default or None
        ``DEFAULT`` (a number).
    lock_range : int or None
        The line of ``LOCK : RANGE``.

    Examples
    --------
    >>> Section("y", 7, True).terms
    []
    """

    name: str
    line: int
    output: bool
    terms: list[Term] = field(default_factory=list)
    range: Range | None = None
    method: Setting | None = None
    accu: Setting | None = None
    default: Default | None = None
    lock_range: int | None = None


@dataclass
class RuleBlock:
    """A ``RULEBLOCK``.

    Parameters
    ----------
    name : str
        Its name (may be empty).
    line : int
        Where it starts.
    codes : dict of str to Code
        ``AND``, ``OR``, ``ACT`` and ``ACCU``, those it gives.
    rules : list of WrittenRule
        Its rules, in order.

    Examples
    --------
    >>> RuleBlock("rules", 18).codes
    {}
    """

    name: str
    line: int
    codes: dict[str, Code] = field(default_factory=dict)
    rules: list[WrittenRule] = field(default_factory=list)
