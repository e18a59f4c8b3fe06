"""Rule conditions: propositions (``x is [hedges] term``) joined by ``and``, ``or`` and ``not``."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from typing import Literal, TypeAlias

from ..errors import ParameterError

__all__ = ["Connective", "Expression", "Negation", "Proposition", "propositions"]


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
    """``variable is [hedges...] term``, e.g. ``Proposition("ds", "PS", ("not",))``.

    Propositions combine with ``&`` (and), ``|`` (or) and ``~`` (not: on a
    proposition it prepends the ``not`` hedge).

    Parameters
    ----------
    variable : str
        Variable name.
    term : str
        Term label of that variable.
    hedges : tuple of str, default ()
        Hedges applied to the term's degree, outermost first (keys of
        :data:`~fuzzyslide.hedges.HEDGES`).

    Examples
    --------
    >>> from fuzzyslide.rules import Proposition
    >>> p = Proposition("ds", "PS", ("very",))
    >>> str(p)
    'ds is very PS'
    >>> str(~p)
    'ds is not very PS'
    >>> str(Proposition("s", "NB") & p)
    's is NB and ds is very PS'
    """

    variable: str
    term: str
    hedges: tuple[str, ...] = ()

    def __invert__(self) -> Proposition:
        return Proposition(self.variable, self.term, ("not", *self.hedges))

    def __str__(self) -> str:
        return " ".join([self.variable, "is", *self.hedges, self.term])


@dataclass(frozen=True)
class Negation(_ExpressionOps):
    """``not (operand)``: the complement of a compound expression.

    ``~expression`` builds one.

    Parameters
    ----------
    operand : Proposition, Negation or Connective
        The negated expression.

    Examples
    --------
    >>> from fuzzyslide.rules import Negation, Proposition
    >>> both = Proposition("s", "NB") & Proposition("ds", "PS")
    >>> str(Negation(both))
    'not (s is NB and ds is PS)'
    >>> ~both == Negation(both)
    True
    """

    operand: Expression

    def __str__(self) -> str:
        return f"not ({self.operand})"


@dataclass(frozen=True)
class Connective(_ExpressionOps):
    """Operands joined by ``and`` (the system's t-norm) or ``or`` (its s-norm).

    Nested connectives of the same operator are flattened:
    ``(a and b) and c`` has the three operands ``a, b, c``.

    Parameters
    ----------
    operator : {"and", "or"}
        The connective.
    operands : tuple of expressions
        At least two :class:`Proposition`, :class:`Negation` or
        :class:`Connective` objects.

    Raises
    ------
    ParameterError
        If ``operator`` is not ``"and"`` or ``"or"``, or there are fewer than two
        operands.

    Examples
    --------
    >>> from fuzzyslide.rules import Connective, Proposition
    >>> a, b, c = Proposition("x", "A"), Proposition("y", "B"), Proposition("z", "C")
    >>> len(Connective("and", (a & b, c)).operands)
    3
    >>> str((a & b) | c)
    '(x is A and y is B) or z is C'
    """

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
    """All propositions of an expression, left to right.

    Parameters
    ----------
    expression : Proposition, Negation or Connective
        A rule's condition.

    Yields
    ------
    Proposition
        Each ``variable is [hedges] term``, as often as it appears.

    Examples
    --------
    >>> condition = Proposition("s", "NB") & ~(Proposition("ds", "PS") | Proposition("s", "Z"))
    >>> [str(p) for p in propositions(condition)]
    ['s is NB', 'ds is PS', 's is Z']
    """
    if isinstance(expression, Proposition):
        yield expression
    elif isinstance(expression, Negation):
        yield from propositions(expression.operand)
    else:
        for operand in expression.operands:
            yield from propositions(operand)
