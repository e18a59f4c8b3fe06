"""The defuzzifier base class (:class:`Defuzzifier`) and the helpers every defuzzifier shares.

A defuzzifier turns each row's aggregated set, in one of the three representations of
:mod:`fuzzyslide.integration` (samples, exact pieces, adaptive panels), into a crisp value;
:mod:`fuzzyslide.defuzzify` registers the library's.
"""

from __future__ import annotations

import warnings
from abc import ABC, abstractmethod
from typing import ClassVar

import numpy as np

from .._typing import FloatArray
from ..integration import AdaptivePieces, ExactPieces

__all__ = ["Defuzzifier"]


def _nan_reduce(function: str, values: FloatArray) -> FloatArray:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        result: FloatArray = getattr(np, function)(values, axis=1)
    return result


class Defuzzifier(ABC):
    """Base class: implement :meth:`sampled`, :meth:`exact` and (optionally) :meth:`adaptive`.

    A defuzzifier is stateless; the registered instances live in
    :data:`DEFUZZIFIERS`.  Subclasses take no constructor arguments.

    Examples
    --------
    >>> import numpy as np
    >>> from fuzzyslide.defuzzify import DEFUZZIFIERS, Defuzzifier
    >>> {"centroid", "bisector", "mean_of_maximum", "weighted_average"} <= set(DEFUZZIFIERS)
    True
    >>> all(isinstance(d, Defuzzifier) for d in DEFUZZIFIERS.values())
    True

    A triangle peaked at 1, clipped at 0.5, sampled on [0, 2]:

    >>> x = np.linspace(0.0, 2.0, 201)
    >>> y = np.minimum(1.0 - np.abs(x - 1.0), 0.5)[None, :]
    >>> round(float(DEFUZZIFIERS["centroid"].sampled(x, y, "linspace")[0]), 12)
    1.0
    """

    key: ClassVar[str] = ""
    integrates: ClassVar[bool] = True
    """False for defuzzifiers computed from rule activations alone."""
    supports_adaptive: ClassVar[bool] = True
    """Whether :meth:`adaptive` is implemented (terms that are not piecewise linear)."""
    supports_polynomial: ClassVar[bool] = True
    """Whether :meth:`exact` handles pieces of degree above 1 (probabilistic-sum aggregation)."""

    @abstractmethod
    def sampled(self, x: FloatArray, y: FloatArray, scheme: str) -> FloatArray:
        """Defuzzify sampled sets.

        Parameters
        ----------
        x : ndarray, shape (M,)
            Sample points.
        y : ndarray, shape (n, M)
            Aggregated degrees.
        scheme : str
            ``"linspace"`` or ``"midpoint"``.

        Returns
        -------
        ndarray, shape (n,)
            The crisp value of each row; NaN where the set is empty.
        """

    @abstractmethod
    def exact(self, pieces: ExactPieces) -> FloatArray:
        """Defuzzify exactly integrated sets.

        Parameters
        ----------
        pieces : ExactPieces
            The aggregated set of each of ``n`` rows, cut into polynomial pieces.

        Returns
        -------
        ndarray, shape (n,)
            The crisp value of each row; NaN where the set is empty.
        """

    def adaptive(self, pieces: AdaptivePieces) -> FloatArray:
        """Defuzzify sets integrated by adaptive quadrature.

        Parameters
        ----------
        pieces : AdaptivePieces
            Converged quadrature panels of ``n`` rows.

        Returns
        -------
        ndarray, shape (n,)
            The crisp value of each row; NaN where the set is empty.

        Raises
        ------
        NotImplementedError
            If the defuzzifier does not support adaptive quadrature
            (``supports_adaptive`` is false).
        """
        raise NotImplementedError(self.key)


def _divide(numerator: FloatArray, denominator: FloatArray) -> FloatArray:
    """``numerator / denominator`` where the denominator is positive, NaN elsewhere."""
    out = np.full(np.shape(numerator), np.nan)
    np.divide(numerator, denominator, out=out, where=denominator > 0.0)
    return out
