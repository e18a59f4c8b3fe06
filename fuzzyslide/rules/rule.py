"""A rule (``if condition then conclusions [with weight]``) and its statement syntax."""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from ..errors import ParameterError
from ..hedges import HEDGES
from .expressions import Connective, Expression, Negation, Proposition

__all__ = ["MAX_RULE_NESTING", "STATEMENT_WORD_RULE", "Rule", "RuleSyntaxError", "statement_word_problem"]


class RuleSyntaxError(ParameterError):
    """A rule statement cannot be parsed; the message shows where.

    A :class:`~fuzzyslide.errors.ParameterError` (and so a ``ValueError``),
    constructed from a message.

    Examples
    --------
    >>> from fuzzyslide.rules import Rule, RuleSyntaxError
    >>> try:
    ...     Rule.parse("if s is NB then")
    ... except RuleSyntaxError as exc:
    ...     print(exc)
    in rule 'if s is NB then': expected a variable name, but found the end of the statement
    """


def _format_number(value: float) -> str:
    return repr(float(value)) if not float(value).is_integer() else f"{float(value):.1f}"


@dataclass(frozen=True)
class Rule:
    """A rule: ``if antecedent then consequents [with weight]``.

    Parameters
    ----------
    antecedent : Proposition, Negation or Connective
        The condition.
    consequents : tuple of Proposition, or Proposition
        One or more ``variable is term`` conclusions (on output variables); a
        single proposition is wrapped in a tuple.
    weight : float, default 1.0
        In [0, 1]; multiplies the rule's firing strength.

    Raises
    ------
    ParameterError
        If there is no consequent or the weight is not a number in [0, 1].

    Examples
    --------
    >>> from fuzzyslide.rules import Proposition, Rule
    >>> rule = Rule(Proposition("s", "NB") & Proposition("ds", "PS"), Proposition("u", "NM"), 0.5)
    >>> str(rule)
    'if s is NB and ds is PS then u is NM with 0.5'
    >>> Rule.parse(str(rule)) == rule
    True
    """

    antecedent: Expression
    consequents: tuple[Proposition, ...]
    weight: float = 1.0

    def __post_init__(self) -> None:
        if isinstance(self.consequents, Proposition):
            object.__setattr__(self, "consequents", (self.consequents,))
        if not self.consequents:
            raise ParameterError("a rule needs at least one consequent")
        try:
            weight = float(self.weight)
        except (TypeError, ValueError):
            raise ParameterError(f"rule weight must be a number, but got {self.weight!r}") from None
        if not (math.isfinite(weight) and 0.0 <= weight <= 1.0):
            raise ParameterError(f"rule weight must be in [0, 1], but got {weight}")
        object.__setattr__(self, "weight", weight)

    def __str__(self) -> str:
        text = f"if {self.antecedent} then " + " and ".join(str(c) for c in self.consequents)
        if self.weight != 1.0:
            text += f" with {_format_number(self.weight)}"
        return text

    @classmethod
    def parse(cls, text: str) -> Rule:
        """Parse a rule statement.

        Grammar (keywords are lower case; ``and`` binds tighter than ``or``)::

            rule        := "if" expression "then" consequent ("and" consequent)* ["with" number]
            expression  := term ("or" term)*
            term        := factor ("and" factor)*
            factor      := "not" "(" expression ")" | "(" expression ")" | proposition
            proposition := variable "is" hedge* label

        Parameters
        ----------
        text : str
            The statement.

        Returns
        -------
        Rule
            The parsed rule.

        Raises
        ------
        RuleSyntaxError
            With the position and what was expected.

        Examples
        --------
        >>> from fuzzyslide.rules import Rule
        >>> rule = Rule.parse("if (s is NB or s is NS) and ds is very PS then u is NM and v is Z")
        >>> str(rule.antecedent)
        '(s is NB or s is NS) and ds is very PS'
        >>> [str(c) for c in rule.consequents]
        ['u is NM', 'v is Z']
        """
        return _Parser(text).rule()


_TOKEN = re.compile(r"\s*(\(|\)|[^\s()]+)")
_KEYWORDS = {"if", "then", "and", "or", "is", "with"}

STATEMENT_WORD_RULE = (
    "a name in a rule statement must be one word: printable, without whitespace or parentheses, "
    "and not a keyword (if, then, and, or, is, with)"
)
"""The rule a name must follow to be written into a rule statement and read back the same."""


def statement_word_problem(name: str) -> str | None:
    """Why ``name`` cannot be a word of a rule statement (see :data:`STATEMENT_WORD_RULE`), or ``None``.

    Parameters
    ----------
    name : str
        A variable, term or hedge name.

    Returns
    -------
    str or None
        The reason (``"is a keyword"``, ...), or ``None`` if the name can be written.

    Examples
    --------
    >>> statement_word_problem("NB") is None
    True
    >>> statement_word_problem("very big")
    'contains whitespace'
    """
    if not name:
        return "is empty"
    if name in _KEYWORDS:
        return "is a keyword"
    if any(ch.isspace() for ch in name):
        return "contains whitespace"
    if "(" in name or ")" in name:
        return "contains a parenthesis"
    if not name.isprintable():
        return "contains a non-printable character"
    return None


MAX_RULE_NESTING = 64
"""Deepest nesting of parentheses in a rule statement.  Real rules nest a few levels; the
parser recurses three calls a level, and printing or compiling the rule recurses again, so
64 keeps all of them far below Python's recursion limit (1000), even when called from deep
inside a program, instead of a RecursionError at ~330 levels."""


class _Parser:
    def __init__(self, text: str) -> None:
        self.text = text
        self.tokens: list[tuple[str, int]] = []
        position = 0
        stripped = text.rstrip()
        while position < len(stripped):
            match = _TOKEN.match(stripped, position)
            if match is None:  # pragma: no cover - the pattern matches any non-space run
                break
            self.tokens.append((match.group(1), match.start(1)))
            position = match.end()
        self.index = 0
        self.depth = 0

    def error(self, expected: str) -> RuleSyntaxError:
        if self.index < len(self.tokens):
            found, column = self.tokens[self.index]
            where = f"'{found}' at column {column + 1}"
        else:
            where = "the end of the statement"
        return RuleSyntaxError(f"in rule {self.text!r}: expected {expected}, but found {where}")

    def peek(self) -> str | None:
        return self.tokens[self.index][0] if self.index < len(self.tokens) else None

    def take(self, expected: str | None = None, what: str | None = None) -> str:
        token = self.peek()
        if token is None or (expected is not None and token != expected):
            raise self.error(what or f"'{expected}'")
        self.index += 1
        return token

    def name(self, what: str) -> str:
        token = self.peek()
        if token is None or token in _KEYWORDS or token in "()":
            raise self.error(what)
        self.index += 1
        return token

    def rule(self) -> Rule:
        self.take("if")
        antecedent = self.expression()
        self.take("then", "'and', 'or' or 'then'")
        consequents = [self.proposition()]
        while self.peek() == "and":
            self.take("and")
            consequents.append(self.proposition())
        weight = 1.0
        if self.peek() == "with":
            self.take("with")
            token = self.take(None, "a weight")
            try:
                weight = float(token)
            except ValueError:
                self.index -= 1
                raise self.error("a number for the weight") from None
        if self.peek() is not None:
            raise self.error("the end of the statement ('and' or 'with' may continue it)")
        try:
            return Rule(antecedent, tuple(consequents), weight)
        except ParameterError as exc:
            raise RuleSyntaxError(f"in rule {self.text!r}: {exc}") from None

    def expression(self) -> Expression:
        operands = [self.conjunction()]
        while self.peek() == "or":
            self.take("or")
            operands.append(self.conjunction())
        return operands[0] if len(operands) == 1 else Connective("or", tuple(operands))

    def conjunction(self) -> Expression:
        operands = [self.factor()]
        while self.peek() == "and":
            self.take("and")
            operands.append(self.factor())
        return operands[0] if len(operands) == 1 else Connective("and", tuple(operands))

    def factor(self) -> Expression:
        token = self.peek()
        negated = token == "not" and self.index + 1 < len(self.tokens) and self.tokens[self.index + 1][0] == "("
        if not negated and token != "(":
            return self.proposition()
        if negated:
            self.take("not")
        if self.depth >= MAX_RULE_NESTING:
            raise self.error(f"parentheses nested at most {MAX_RULE_NESTING} deep (MAX_RULE_NESTING)")
        self.take("(")
        self.depth += 1
        inner = self.expression()
        self.take(")", "')'")
        self.depth -= 1
        return Negation(inner) if negated else inner

    def proposition(self) -> Proposition:
        variable = self.name("a variable name")
        self.take("is", "'is'")
        words = [self.name("a term label")]
        # Words before the label are hedges: keep reading while the last word read is one.
        while words[-1] in HEDGES and self.peek() is not None and self.peek() not in _KEYWORDS | {"(", ")"}:
            words.append(self.take())
        return Proposition(variable, words[-1], tuple(words[:-1]))
