"""Rules, rule statements and rule tables.

A rule is an antecedent expression (propositions joined by ``and``, ``or`` and
``not``), one or more consequents and a weight.  Rules can be written as
statements::

    >>> from fuzzyslide.rules import Rule
    >>> rule = Rule.parse("if s is NB and ds is not PS then u is NM with 0.5")
    >>> str(rule)
    'if s is NB and ds is not PS then u is NM with 0.5'

or built from :class:`Proposition` objects with ``&``, ``|`` and ``~``.

A :class:`RuleTable` is the matrix form used for fuzzy PD and sliding-mode
controllers: one output label per (row term, column term) cell.
:func:`skew_symmetric_table` generates the paper's Table 1 from a profile.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from typing import Literal, TypeAlias

from .errors import ParameterError
from .hedges import HEDGES

__all__ = [
    "Connective",
    "Expression",
    "Negation",
    "Proposition",
    "Rule",
    "RuleSyntaxError",
    "RuleTable",
    "skew_symmetric_table",
]


class RuleSyntaxError(ParameterError):
    """A rule statement cannot be parsed; the message shows where."""


@dataclass(frozen=True)
class _ExpressionOps:
    def __and__(self, other: Expression) -> Connective:
        return Connective("and", (self, other))  # type: ignore[arg-type]

    def __or__(self, other: Expression) -> Connective:
        return Connective("or", (self, other))  # type: ignore[arg-type]

    def __invert__(self) -> Expression:
        return Negation(self)  # type: ignore[arg-type]


@dataclass(frozen=True)
class Proposition(_ExpressionOps):
    """``variable is [hedges...] term``, e.g. ``Proposition("ds", "PS", ("not",))``."""

    variable: str
    term: str
    hedges: tuple[str, ...] = ()

    def __invert__(self) -> Proposition:
        return Proposition(self.variable, self.term, ("not", *self.hedges))

    def __str__(self) -> str:
        return " ".join([self.variable, "is", *self.hedges, self.term])


@dataclass(frozen=True)
class Negation(_ExpressionOps):
    """``not (operand)``: the complement of a compound expression."""

    operand: Expression

    def __str__(self) -> str:
        return f"not ({self.operand})"


@dataclass(frozen=True)
class Connective(_ExpressionOps):
    """Operands joined by ``and`` (the system's t-norm) or ``or`` (its s-norm)."""

    operator: Literal["and", "or"]
    operands: tuple[Expression, ...]

    def __post_init__(self) -> None:
        if self.operator not in ("and", "or"):
            raise ParameterError(f"a connective is 'and' or 'or', but got {self.operator!r}")
        if len(self.operands) < 2:
            raise ParameterError(f"'{self.operator}' needs at least two operands")
        # Flatten nested connectives of the same operator: (a and b) and c == a and b and c.
        flat: list[Expression] = []
        for operand in self.operands:
            if isinstance(operand, Connective) and operand.operator == self.operator:
                flat.extend(operand.operands)
            else:
                flat.append(operand)
        object.__setattr__(self, "operands", tuple(flat))

    def __str__(self) -> str:
        parts = []
        for operand in self.operands:
            text = str(operand)
            if isinstance(operand, Connective):
                text = f"({text})"
            parts.append(text)
        return f" {self.operator} ".join(parts)


Expression: TypeAlias = Proposition | Negation | Connective


def propositions(expression: Expression) -> Iterator[Proposition]:
    """All propositions of an expression, left to right."""
    if isinstance(expression, Proposition):
        yield expression
    elif isinstance(expression, Negation):
        yield from propositions(expression.operand)
    else:
        for operand in expression.operands:
            yield from propositions(operand)


def _format_number(value: float) -> str:
    return repr(float(value)) if not float(value).is_integer() else f"{float(value):.1f}"


@dataclass(frozen=True)
class Rule:
    """A rule: ``if antecedent then consequents [with weight]``.

    Parameters
    ----------
    antecedent
        The condition.
    consequents
        One or more ``variable is term`` conclusions (on output variables).
    weight
        In [0, 1]; multiplies the rule's firing strength.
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

        Raises
        ------
        RuleSyntaxError
            With the position and what was expected.
        """
        return _Parser(text).rule()


_TOKEN = re.compile(r"\s*(\(|\)|[^\s()]+)")
_KEYWORDS = {"if", "then", "and", "or", "is", "with"}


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
        if token == "not" and self.index + 1 < len(self.tokens) and self.tokens[self.index + 1][0] == "(":
            self.take("not")
            self.take("(")
            inner = self.expression()
            self.take(")", "')'")
            return Negation(inner)
        if token == "(":
            self.take("(")
            inner = self.expression()
            self.take(")", "')'")
            return inner
        return self.proposition()

    def proposition(self) -> Proposition:
        variable = self.name("a variable name")
        self.take("is", "'is'")
        words = [self.name("a term label")]
        # Words before the label are hedges: keep reading while the last word read is one.
        while words[-1] in HEDGES and self.peek() is not None and self.peek() not in _KEYWORDS | {"(", ")"}:
            words.append(self.take())
        return Proposition(variable, words[-1], tuple(words[:-1]))


@dataclass(frozen=True)
class RuleTable:
    """A 2-D rule matrix: ``cells[i][j]`` is the output label for row term ``row_labels[i]``
    and column term ``column_labels[j]``; ``None`` (or ``""``) leaves a cell empty.

    Parameters
    ----------
    row_variable, column_variable, output_variable
        Variable names.
    row_labels, column_labels
        Term names in the order of the rows and columns (any order, e.g. the
        paper prints its columns from PH down to NH).
    cells
        ``len(row_labels)`` rows of ``len(column_labels)`` labels.
    weights
        Optional matrix of the same shape; default 1.
    """

    row_variable: str
    column_variable: str
    output_variable: str
    row_labels: tuple[str, ...]
    column_labels: tuple[str, ...]
    cells: tuple[tuple[str | None, ...], ...]
    weights: tuple[tuple[float, ...], ...] | None = field(default=None)

    def __post_init__(self) -> None:
        object.__setattr__(self, "row_labels", tuple(self.row_labels))
        object.__setattr__(self, "column_labels", tuple(self.column_labels))
        cells = tuple(tuple(c if c else None for c in row) for row in self.cells)
        object.__setattr__(self, "cells", cells)
        problems = []
        if len(cells) != len(self.row_labels):
            problems.append(f"expected {len(self.row_labels)} rows (one per row label), but got {len(cells)}")
        for i, row in enumerate(cells):
            if len(row) != len(self.column_labels):
                label = self.row_labels[i] if i < len(self.row_labels) else f"#{i + 1}"
                problems.append(f"row {i + 1} ({label}): expected {len(self.column_labels)} cells, but got {len(row)}")
        if self.weights is not None:
            weights = tuple(tuple(float(w) for w in row) for row in self.weights)
            object.__setattr__(self, "weights", weights)
            if [len(r) for r in weights] != [len(r) for r in cells]:
                problems.append("weights must have the same shape as cells")
        for name, labels in (("row", self.row_labels), ("column", self.column_labels)):
            if len(set(labels)) != len(labels):
                problems.append(f"duplicate {name} labels: {list(labels)}")
        if problems:
            raise ParameterError("rule table: " + "; ".join(problems))

    @property
    def shape(self) -> tuple[int, int]:
        """``(n_rows, n_columns)``."""
        return len(self.row_labels), len(self.column_labels)

    def rules(self) -> list[Rule]:
        """One rule per non-empty cell, row by row."""
        out = []
        for i, row_label in enumerate(self.row_labels):
            for j, column_label in enumerate(self.column_labels):
                label = self.cells[i][j]
                if label is None:
                    continue
                weight = 1.0 if self.weights is None else self.weights[i][j]
                antecedent = Connective(
                    "and",
                    (
                        Proposition(self.row_variable, row_label),
                        Proposition(self.column_variable, column_label),
                    ),
                )
                out.append(Rule(antecedent, (Proposition(self.output_variable, label),), weight))
        return out

    def format(self) -> str:
        """The matrix as aligned text, row labels down the left (as the paper prints it)."""
        corner = f"{self.row_variable}\\{self.column_variable}"
        width = max(len(corner), *(len(x) for x in self.row_labels))
        cell_width = max(
            3,
            *(len(x) for x in self.column_labels),
            *(len(c or "-") for row in self.cells for c in row),
        )
        lines = [corner.ljust(width) + " " + " ".join(c.rjust(cell_width) for c in self.column_labels)]
        for label, row in zip(self.row_labels, self.cells, strict=True):
            lines.append(label.ljust(width) + " " + " ".join((c or "-").rjust(cell_width) for c in row))
        return "\n".join(lines)


def skew_symmetric_table(
    terms: Sequence[str],
    profile: Sequence[str],
    *,
    row_variable: str = "s",
    column_variable: str = "ds",
    output_variable: str = "u",
    output_terms: Sequence[str] | None = None,
    columns_descending: bool = True,
) -> RuleTable:
    """Generate a skew-symmetric rule table.

    With centred indices ``idx(terms[i]) = i - (n - 1) / 2``, the cell of row term
    ``a`` and column term ``b`` gets ``profile[k]`` for ``k = idx(a) + idx(b) >= 0``,
    and for ``k < 0`` the mirror image of ``profile[-k]`` in ``output_terms`` (the
    label at the opposite position, e.g. ``PS`` -> ``NS``).

    Parameters
    ----------
    terms : sequence of str, length n (odd)
        Input term labels in ascending order (used for both inputs).
    profile : sequence of str, length n
        Output labels for index sums ``0, 1, ..., n - 1``; ``profile[0]`` must be the
        middle output term (its own mirror image).
    output_terms : sequence of str, optional
        Output labels in ascending order; default ``terms``.
    columns_descending
        Order the columns from the largest term down, as the paper prints Table 1.

    Returns
    -------
    RuleTable

    Examples
    --------
    >>> t = skew_symmetric_table(["N", "Z", "P"], ["Z", "P", "P"])
    >>> t.cells
    (('Z', 'N', 'N'), ('P', 'Z', 'N'), ('P', 'P', 'Z'))
    """
    terms = list(terms)
    outputs = list(output_terms) if output_terms is not None else terms
    n = len(terms)
    if n % 2 == 0 or n < 1:
        raise ParameterError(f"skew table: expected an odd number of terms, but got {n}")
    if len(set(terms)) != n:
        raise ParameterError(f"skew table: duplicate terms in {terms}")
    if len(profile) != n:
        raise ParameterError(
            f"skew table: expected a profile of {n} labels (index sums 0..{n - 1}), but got {len(profile)}"
        )
    if len(outputs) % 2 == 0:
        raise ParameterError(f"skew table: expected an odd number of output terms, but got {len(outputs)}")
    unknown = [label for label in profile if label not in outputs]
    if unknown:
        raise ParameterError(f"skew table: profile labels {unknown} are not output terms {outputs}")
    middle = outputs[len(outputs) // 2]
    if profile[0] != middle:
        raise ParameterError(
            f"skew table: profile[0] must be the middle output term '{middle}' (its own mirror), but got '{profile[0]}'"
        )
    half = (n - 1) // 2

    def label(k: int) -> str:
        base = profile[abs(k)]
        return base if k >= 0 else outputs[len(outputs) - 1 - outputs.index(base)]

    columns = terms[::-1] if columns_descending else terms
    cells = tuple(tuple(label((i - half) + (terms.index(c) - half)) for c in columns) for i in range(n))
    return RuleTable(row_variable, column_variable, output_variable, tuple(terms), tuple(columns), cells)
