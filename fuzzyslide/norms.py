"""T-norms, s-norms, implication and aggregation operators.

Every operator is a binary function on arrays, registered explicitly by its key
(the name used in rule-base files).  Operators work element-wise with numpy
broadcasting; :meth:`Operator.reduce` folds one along an axis.

    >>> from fuzzyslide.norms import T_NORMS
    >>> float(T_NORMS["product"](0.5, 0.4))
    0.2
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ._typing import ArrayLike, FloatArray
from .errors import ParameterError, UnknownNameError

__all__ = [
    "AGGREGATIONS",
    "IMPLICATIONS",
    "S_NORMS",
    "T_NORMS",
    "Operator",
    "lookup",
    "register_operator",
]

BinaryFunction = Callable[[FloatArray, FloatArray], FloatArray]


@dataclass(frozen=True)
class Operator:
    """A named binary operator on membership degrees.

    Attributes
    ----------
    key
        Registry key.
    function
        ``function(a, b)`` element-wise on broadcastable arrays.
    identity
        The neutral element (1 for t-norms, 0 for s-norms); used to pad.
    """

    key: str
    function: BinaryFunction
    identity: float

    def __call__(self, a: ArrayLike, b: ArrayLike) -> FloatArray:
        return self.function(np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64))

    def reduce(self, values: FloatArray, axis: int = -1) -> FloatArray:
        """Fold the operator along ``axis``; the identity for an empty axis.

        Parameters
        ----------
        values : ndarray, shape (..., K, ...)
        axis
            Axis of length ``K`` to fold.

        Returns
        -------
        ndarray
            ``values`` with ``axis`` removed.
        """
        if values.shape[axis] == 0:
            return np.full(np.delete(values.shape, axis), self.identity)
        reduced: FloatArray
        if self.function is np.minimum:
            reduced = np.min(values, axis=axis)
            return reduced
        if self.function is np.maximum:
            reduced = np.max(values, axis=axis)
            return reduced
        if self.key == "sum":
            reduced = np.sum(values, axis=axis)
            return reduced
        moved = np.moveaxis(values, axis, 0)
        result: FloatArray = moved[0]
        for k in range(1, moved.shape[0]):
            result = self.function(result, moved[k])
        return result


def _product(a: FloatArray, b: FloatArray) -> FloatArray:
    return a * b


def _bounded_difference(a: FloatArray, b: FloatArray) -> FloatArray:
    return np.maximum(0.0, a + b - 1.0)


def _drastic_product(a: FloatArray, b: FloatArray) -> FloatArray:
    return np.where(a == 1.0, b, np.where(b == 1.0, a, 0.0))


def _einstein_product(a: FloatArray, b: FloatArray) -> FloatArray:
    result: FloatArray = (a * b) / (2.0 - (a + b - a * b))
    return result


def _hamacher_product(a: FloatArray, b: FloatArray) -> FloatArray:
    denominator = a + b - a * b
    with np.errstate(invalid="ignore", divide="ignore"):
        ratio = (a * b) / np.where(denominator == 0.0, 1.0, denominator)
    return np.where(denominator == 0.0, 0.0, ratio)


def _nilpotent_minimum(a: FloatArray, b: FloatArray) -> FloatArray:
    return np.where(a + b > 1.0, np.minimum(a, b), 0.0)


def _probabilistic_sum(a: FloatArray, b: FloatArray) -> FloatArray:
    return a + b - a * b


def _bounded_sum(a: FloatArray, b: FloatArray) -> FloatArray:
    return np.minimum(1.0, a + b)


def _unbounded_sum(a: FloatArray, b: FloatArray) -> FloatArray:
    return a + b


def _drastic_sum(a: FloatArray, b: FloatArray) -> FloatArray:
    return np.where(a == 0.0, b, np.where(b == 0.0, a, 1.0))


def _einstein_sum(a: FloatArray, b: FloatArray) -> FloatArray:
    result: FloatArray = (a + b) / (1.0 + a * b)
    return result


def _hamacher_sum(a: FloatArray, b: FloatArray) -> FloatArray:
    # (a + b - 2ab) / (1 - ab), written as 1 - (1 - a)(1 - b) / (1 - ab) to avoid cancellation near 1.
    denominator = 1.0 - a * b
    with np.errstate(invalid="ignore", divide="ignore"):
        ratio = (1.0 - a) * (1.0 - b) / np.where(denominator == 0.0, 1.0, denominator)
    return np.where(denominator == 0.0, 1.0, np.clip(1.0 - ratio, 0.0, 1.0))


def _nilpotent_maximum(a: FloatArray, b: FloatArray) -> FloatArray:
    return np.where(a + b < 1.0, np.maximum(a, b), 1.0)


def _registry(*operators: Operator) -> dict[str, Operator]:
    return {op.key: op for op in operators}


T_NORMS: dict[str, Operator] = _registry(
    Operator("minimum", np.minimum, 1.0),
    Operator("product", _product, 1.0),
    Operator("bounded_difference", _bounded_difference, 1.0),
    Operator("drastic_product", _drastic_product, 1.0),
    Operator("einstein_product", _einstein_product, 1.0),
    Operator("hamacher_product", _hamacher_product, 1.0),
    Operator("nilpotent_minimum", _nilpotent_minimum, 1.0),
)
"""T-norms (conjunction ``and``)."""

S_NORMS: dict[str, Operator] = _registry(
    Operator("maximum", np.maximum, 0.0),
    Operator("probabilistic_sum", _probabilistic_sum, 0.0),
    Operator("bounded_sum", _bounded_sum, 0.0),
    Operator("drastic_sum", _drastic_sum, 0.0),
    Operator("einstein_sum", _einstein_sum, 0.0),
    Operator("hamacher_sum", _hamacher_sum, 0.0),
    Operator("nilpotent_maximum", _nilpotent_maximum, 0.0),
)
"""S-norms (disjunction ``or``)."""

IMPLICATIONS: dict[str, Operator] = dict(T_NORMS)
"""Implication: how a rule's activation shapes its consequent term: any t-norm (``minimum``
clips, ``product`` scales; those two integrate exactly on piecewise-linear terms)."""

AGGREGATIONS: dict[str, Operator] = {
    **S_NORMS,
    "sum": Operator("sum", _unbounded_sum, 0.0),
}
"""Aggregation of the implied consequents: any s-norm, or the unbounded ``sum`` (MATLAB's)."""

_FAMILIES: dict[str, dict[str, Operator]] = {
    "t-norm": T_NORMS,
    "s-norm": S_NORMS,
    "implication": IMPLICATIONS,
    "aggregation": AGGREGATIONS,
}

_ALIASES: dict[str, str] = {
    "min": "minimum",
    "max": "maximum",
    "prod": "product",
    "probor": "probabilistic_sum",
}


def lookup(family: str, key: str | Operator) -> Operator:
    """Find an operator of ``family`` (``"t-norm"``, ``"s-norm"``, ``"implication"``,
    ``"aggregation"``) by key; ``min``, ``max``, ``prod`` and ``probor`` are accepted aliases.

    Raises
    ------
    UnknownNameError
        If the key is not registered in that family.
    """
    if isinstance(key, Operator):
        return key
    registry = _FAMILIES[family]
    op = registry.get(_ALIASES.get(key, key))
    if op is None:
        known = ", ".join(sorted(registry))
        raise UnknownNameError(f"unknown {family} '{key}'; expected one of: {known}")
    return op


def register_operator(family: str, operator: Operator) -> Operator:
    """Register a user operator in ``family``.

    Raises
    ------
    ParameterError
        If the family is unknown or the key already taken.
    """
    registry = _FAMILIES.get(family)
    if registry is None:
        raise ParameterError(f"unknown operator family '{family}'; expected one of {list(_FAMILIES)}")
    if operator.key in registry:
        raise ParameterError(f"{family} '{operator.key}' is already registered")
    registry[operator.key] = operator
    return operator
