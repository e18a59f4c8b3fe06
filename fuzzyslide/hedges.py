"""Hedges: modifiers of a proposition's degree (``x is very A``, ``x is not A``).

Registered by key, as written in rule statements.  ``not`` is the complement.
Definitions follow fuzzylite's (Zadeh's concentration and dilation, and the
contrast operators for ``extremely`` and ``seldom``).

``cubed`` (μ³) is Octave's ``extremely``: Octave's fuzzy-logic-toolkit raises the degree to
a power for each hedge (somewhat μ^0.5, very μ², extremely μ³, very very μ⁴), so its
``extremely`` is not fuzzylite's contrast intensifier; :func:`fuzzyslide.fis.loads_fis`
reads an Octave file's ``extremely`` as ``cubed`` (and Octave's ``very very`` as
``very very``: μ⁴ = (μ²)²).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ._typing import FloatArray
from .errors import ParameterError

__all__ = ["HEDGES", "register_hedge"]

Hedge = Callable[[FloatArray], FloatArray]


def _not(x: FloatArray) -> FloatArray:
    return 1.0 - x


def _very(x: FloatArray) -> FloatArray:
    return x * x


def _somewhat(x: FloatArray) -> FloatArray:
    result: FloatArray = np.sqrt(x)
    return result


def _extremely(x: FloatArray) -> FloatArray:
    return np.where(x <= 0.5, 2.0 * x * x, 1.0 - 2.0 * (1.0 - x) ** 2)


def _seldom(x: FloatArray) -> FloatArray:
    return np.where(x <= 0.5, np.sqrt(0.5 * x), 1.0 - np.sqrt(0.5 * (1.0 - x)))


def _cubed(x: FloatArray) -> FloatArray:
    return x * x * x


def _any(x: FloatArray) -> FloatArray:
    return np.ones_like(x)


HEDGES: dict[str, Hedge] = {
    "not": _not,
    "very": _very,
    "somewhat": _somewhat,
    "extremely": _extremely,
    "seldom": _seldom,
    "any": _any,
    "cubed": _cubed,
}
"""Hedges by key; each maps degrees to degrees element-wise."""


def register_hedge(key: str, hedge: Hedge) -> None:
    """Register a user hedge under ``key`` (a lower-case word).

    Parameters
    ----------
    key : str
        The word used in rule statements: a lower-case identifier.
    hedge : callable
        Maps an array of degrees to an array of degrees of the same shape,
        element-wise.

    Raises
    ------
    ParameterError
        If the key is taken or not a word.

    Examples
    --------
    >>> import numpy as np
    >>> from fuzzyslide.hedges import HEDGES, register_hedge
    >>> HEDGES["very"](np.array([0.5, 1.0])).tolist()
    [0.25, 1.0]
    >>> register_hedge("doc_half", lambda x: 0.5 * x)
    >>> HEDGES["doc_half"](np.array([0.5, 1.0])).tolist()
    [0.25, 0.5]
    >>> del HEDGES["doc_half"]  # leave the registry as it was
    """
    if not key.isidentifier() or key != key.lower():
        raise ParameterError(f"a hedge key must be a lower-case word, but got {key!r}")
    if key in HEDGES:
        raise ParameterError(f"hedge '{key}' is already registered")
    HEDGES[key] = hedge
