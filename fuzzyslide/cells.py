"""Sparse batch evaluation: input points grouped by the cells of the input terms' supports.

A rule table of ``T x T`` rules on partitions of the inputs fires at most four rules at any
point, yet a dense batch evaluates all of them at every point.  The ends of the input
terms' supports cut each input's range into cells ``(b_{k-1}, b_k]``.  Within one cell the
same terms can be non-zero (a term that starts at ``b_k`` is 0 there unless it jumps), so the
same rules can fire and the same output terms can be active.  Points are grouped by their cell (one
sort of integer codes), and each group evaluates only its cell's rules and integrates only
its cell's output terms with a plan restricted to them (see :mod:`fuzzyslide.engine.grouped`).

Degrees, firing strengths and levels are computed with the same kernels as the dense path,
so the result is the dense path's to rounding (a test compares the two).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from ._typing import BoolArray, FloatArray, IntArray
from .membership import MembershipFunction

__all__ = ["Cell", "CellIndex", "support"]


def support(function: MembershipFunction) -> tuple[float, float]:
    """Closed interval outside which ``function`` is 0: ``(-inf, inf)`` unless piecewise linear.

    An end where a piecewise-linear function keeps a non-zero value (a shoulder)
    is infinite too.

    Parameters
    ----------
    function : MembershipFunction
        The function.

    Returns
    -------
    low : float
        Lower end of the support, or ``-inf``.
    high : float
        Upper end of the support, or ``inf``.

    Examples
    --------
    >>> from fuzzyslide.cells import support
    >>> from fuzzyslide.membership import Gaussian, Ramp, Triangle
    >>> support(Triangle(0, 1, 2))
    (0.0, 2.0)
    >>> support(Ramp(0, 1))
    (0.0, inf)
    >>> support(Gaussian(0, 1))
    (-inf, inf)
    """
    if not function.is_piecewise_linear:
        return -math.inf, math.inf
    xs, ys = function.vertices()
    low = float(xs[0]) if ys[0] == 0.0 else -math.inf
    high = float(xs[-1]) if ys[-1] == 0.0 else math.inf
    return low, high


def _starts_with_a_jump(function: MembershipFunction, low: float) -> bool:
    """Whether the function is non-zero at its support's low end (a vertical left side)."""
    return math.isfinite(low) and bool(function(np.array([low]))[0] > 0.0)


@dataclass
class Cell:
    """What the points of one cell evaluate.

    Built (and cached) by the engine for each cell that points fall in; the fields
    below are its attributes.

    Parameters
    ----------
    rules : ndarray of int, shape (r,)
        The rules that can fire in the cell, increasing.
    atoms : ndarray of int, shape (P, r)
        Their atom columns, one row per operand position (as the engine's compiled conjunctions).
    outputs : list of (int, ndarray of int, ndarray of int, ndarray or None)
        Per output plan: the bit mask of its contributions that can be active here, the
        positions (into ``rules``) of the consequents on them sorted by term, where each
        term's consequents start, and their weights (None if all 1).

    Examples
    --------
    A cell where rules 0 and 3 can fire, each the conjunction of two atom columns
    (rule 0 of columns 0 and 2, rule 3 of columns 1 and 3), and conclude on the
    contributions 0 and 1 of the only output:

    >>> import numpy as np
    >>> from fuzzyslide.cells import Cell
    >>> cell = Cell(
    ...     rules=np.array([0, 3]),
    ...     atoms=np.array([[0, 1], [2, 3]]),
    ...     outputs=[(0b11, np.array([0, 1]), np.array([0, 1]), None)],
    ... )
    >>> cell.atoms[:, 1].tolist()  # the atom columns of rule 3
    [1, 3]
    """

    rules: IntArray
    atoms: IntArray
    outputs: list[tuple[int, IntArray, IntArray, FloatArray | None]]


@dataclass
class CellIndex:
    """The cells of each input and the cache of :class:`Cell` by code.

    Made by :meth:`build`; the fields below are its attributes.

    Parameters
    ----------
    bounds : list of ndarray, shape (B_i,)
        Per input, the sorted finite ends of its terms' supports.
    supports : list of list of (float, float, bool)
        Per input, per term (in column order), the closed support and whether the term is
        non-zero at its low end.
    offsets : list of int
        Per input, the atom column of its first term.
    strides : list of int
        Per input, the weight of its cell code (0 ... B_i) in the combined code.
    cache : dict of int to Cell, optional
        Cells already built, by combined code (empty by default).

    Examples
    --------
    Two inputs: a partition with support ends -1, 0, 1, 2, and one triangle on [0, 2]:

    >>> import numpy as np
    >>> from fuzzyslide.cells import CellIndex
    >>> from fuzzyslide.membership import Triangle
    >>> index = CellIndex.build([[Triangle(-1, 0, 1), Triangle(0, 1, 2)], [Triangle(0, 1, 2)]])
    >>> [b.tolist() for b in index.bounds], index.strides
    ([[-1.0, 0.0, 1.0, 2.0], [0.0, 2.0]], [1, 5])
    >>> index.locate(np.array([[0.5, 0.5], [1.5, 3.0]])).tolist()
    [7, 13]
    """

    bounds: list[FloatArray]
    supports: list[list[tuple[float, float, bool]]]
    offsets: list[int]
    strides: list[int]
    cache: dict[int, Cell] = field(default_factory=dict)

    @classmethod
    def build(cls, terms: Sequence[Sequence[MembershipFunction]]) -> CellIndex | None:
        """The index of inputs whose terms are ``terms[i]``, or None.

        None if some term is not piecewise linear (its support is the whole line: no
        sparsity) or the codes would not fit in 63 bits.

        Parameters
        ----------
        terms : sequence of sequence of MembershipFunction
            Per input, its terms in column order.

        Returns
        -------
        CellIndex or None
            The index, with an empty cache.

        Examples
        --------
        >>> from fuzzyslide.cells import CellIndex
        >>> from fuzzyslide.membership import Gaussian, Triangle
        >>> CellIndex.build([[Triangle(0, 1, 2)]]).bounds[0].tolist()
        [0.0, 2.0]
        >>> CellIndex.build([[Gaussian(0, 1)]]) is None
        True
        """
        if not all(f.is_piecewise_linear for functions in terms for f in functions):
            return None
        bounds, supports, offsets, strides = [], [], [], []
        column, stride = 0, 1
        for functions in terms:
            spans = [support(f) for f in functions]
            ends = sorted({e for span in spans for e in span if math.isfinite(e)})
            bounds.append(np.array(ends, dtype=np.float64))
            supports.append(
                [(lo, hi, _starts_with_a_jump(f, lo)) for (lo, hi), f in zip(spans, functions, strict=True)]
            )
            offsets.append(column)
            strides.append(stride)
            column += len(functions)
            stride *= len(ends) + 1
            if stride >= 1 << 62:
                return None
        return cls(bounds, supports, offsets, strides)

    def locate(self, x: FloatArray) -> IntArray:
        """Combined cell code of each point, shape (n,), for inputs ``x`` of shape (n, n_inputs).

        Per input, ``k`` is the cell ``(b_{k-1}, b_k]`` of the ends ``b`` (``b_{-1} = -inf``,
        ``b_B = inf``).

        Parameters
        ----------
        x : ndarray, shape (n, n_inputs)
            Input points.

        Returns
        -------
        ndarray of int64, shape (n,)
            ``sum_i k_i * strides[i]``.
        """
        code = np.zeros(x.shape[0], dtype=np.int64)
        for i, (ends, stride) in enumerate(zip(self.bounds, self.strides, strict=True)):
            if not ends.size:
                continue
            part = np.searchsorted(ends, x[:, i], side="left")
            if stride != 1:
                part *= stride
            code += part
        return code

    def active_columns(self, code: int, n_columns: int) -> BoolArray:
        """Boolean mask (n_columns,) of the input-term columns that can be non-zero in a cell.

        Parameters
        ----------
        code : int
            Combined cell code, as from :meth:`locate`.
        n_columns : int
            Number of input-term columns (all terms of all inputs).

        Returns
        -------
        ndarray of bool, shape (n_columns,)
            Whether each term can be non-zero somewhere in the cell.

        Examples
        --------
        >>> import numpy as np
        >>> from fuzzyslide.cells import CellIndex
        >>> from fuzzyslide.membership import Triangle
        >>> index = CellIndex.build([[Triangle(-1, 0, 1), Triangle(0, 1, 2)]])
        >>> code = int(index.locate(np.array([[1.5]]))[0])  # the cell (1, 2]
        >>> index.active_columns(code, 2).tolist()
        [False, True]
        """
        active = np.zeros(n_columns, dtype=bool)
        for ends, spans, offset, stride in zip(self.bounds, self.supports, self.offsets, self.strides, strict=True):
            k = (code // stride) % (ends.size + 1)
            left = float(ends[k - 1]) if k > 0 else -math.inf
            right = float(ends[k]) if k < ends.size else math.inf
            for t, (lo, hi, jump) in enumerate(spans):
                # Non-zero somewhere in (left, right]: at its own low end only if it jumps there.
                active[offset + t] = hi > left and (lo < right or (lo == right and jump))
        return active
