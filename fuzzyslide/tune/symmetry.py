"""Mirror symmetry for :func:`~fuzzyslide.tune.fit` with ``keep_symmetry``: of the rules and of untuned variables.

A fit that keeps each tuned variable's terms mirror images of one another gives a mirror-symmetric
system only if the rules are mirror images of one another (every term replaced by its partner,
term ``k`` of ``n`` by term ``n-1-k``) and the variables it does not tune are mirror-symmetric
already.  These checks refuse a fit that could not keep its promise.  Private to
:mod:`fuzzyslide.tune`.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence

from ..engine import MamdaniSystem
from ..errors import ParameterError
from ..rules import Connective, Expression, Negation, Proposition, Rule
from ..variable import InputVariable, LinguisticVariable
from .shapes import _SHAPES

__all__: list[str] = []


def _mirror_names(variables: Sequence[LinguisticVariable]) -> dict[str, dict[str, str]]:
    return {v.name: dict(zip(v.term_names, reversed(v.term_names), strict=True)) for v in variables}


def _mirror_expression(expression: Expression, names: Mapping[str, Mapping[str, str]]) -> Expression:
    if isinstance(expression, Proposition):
        return dataclasses.replace(expression, term=names[expression.variable][expression.term])
    if isinstance(expression, Negation):
        return Negation(_mirror_expression(expression.operand, names))
    return Connective(expression.operator, tuple(_mirror_expression(o, names) for o in expression.operands))


def _check_mirror_rules(system: MamdaniSystem) -> None:
    """Raise unless every rule's mirror image (every term replaced by its partner) is a rule too."""
    names = _mirror_names([*system.inputs, *system.outputs])
    rules = set(system.rules)
    for rule in system.rules:
        image = Rule(
            _mirror_expression(rule.antecedent, names),
            tuple(_mirror_expression(c, names) for c in rule.consequents),  # type: ignore[misc]
            rule.weight,
        )
        if image not in rules:
            raise ParameterError(
                f"fit: keep_symmetry needs rules that are mirror images of one another (a skew-symmetric "
                f"table), but the mirror image of '{rule}' ('{image}') is not a rule of the system"
            )


def _is_mirror_symmetric(variable: LinguisticVariable) -> bool:
    terms = variable.terms
    n = len(terms)
    centre, span = 0.5 * (variable.low + variable.high), variable.high - variable.low
    for k in range(n):
        mf, partner = terms[k][1], terms[n - 1 - k][1]
        shape = _SHAPES.get(type(mf))
        if shape is None or type(partner) is not type(mf) or mf.height != partner.height:
            return False
        location, widths = shape.split(mf, span)
        other_location, other_widths = shape.split(partner, span)
        if abs(location - (2.0 * centre - other_location)) > 1e-9 * span:
            return False
        if any(abs(a - b) > 1e-9 for a, b in zip(widths, shape.mirror(other_widths), strict=True)):
            return False
    return True


def _check_symmetric_untuned(system: MamdaniSystem, tuned: Sequence[LinguisticVariable]) -> None:
    """Raise unless every variable of ``system`` that is not in ``tuned`` is mirror-symmetric."""
    names = {v.name for v in tuned}
    for v in (*system.inputs, *system.outputs):
        if v.name not in names and not _is_mirror_symmetric(v):
            role = "input" if isinstance(v, InputVariable) else "output"
            raise ParameterError(
                f"fit: keep_symmetry: {role} '{v.name}' is not tuned and its terms are not mirror images of "
                "one another about the centre of its range, so the fitted system could not be symmetric"
            )
