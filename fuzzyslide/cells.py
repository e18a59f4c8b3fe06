"""Sparse batch evaluation: input points grouped by the cells of the input terms' supports.

A rule table of ``T x T`` rules on partitions of the inputs fires at most four rules at any
point, yet a dense batch evaluates all of them at every point.  The ends of the input
terms' supports cut each input's range into cells ``(b_{k-1}, b_k]``.  Within one cell the
same terms can be non-zero (a term that starts at ``b_k`` is 0 there unless it jumps), so the
same rules can fire and the same output terms can be active.  Points are grouped by their cell (one
sort of integer codes), and each group evaluates only its cell's rules and integrates only
its cell's output terms with a plan restricted to them (see ``MamdaniSystem._by_cells``).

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
    """Closed interval outside which ``function`` is 0: ``(-inf, inf)`` unless piecewise linear."""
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

    Attributes
    ----------
    rules : ndarray of int, shape (r,)
        The rules that can fire in the cell, increasing.
    atoms : ndarray of int, shape (P, r)
        Their atom columns, one row per operand position (as ``MamdaniSystem._and_atoms``).
    outputs : list of (int, ndarray of int, ndarray of int, ndarray or None)
        Per output plan: the bit mask of its contributions that can be active here, the
        positions (into ``rules``) of the consequents on them sorted by term, where each
        term's consequents start, and their weights (None if all 1).
    """

    rules: IntArray
    atoms: IntArray
    outputs: list[tuple[int, IntArray, IntArray, FloatArray | None]]


@dataclass
class CellIndex:
    """The cells of each input and the cache of :class:`Cell` by code.

    Attributes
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
    """

    bounds: list[FloatArray]
    supports: list[list[tuple[float, float, bool]]]
    offsets: list[int]
    strides: list[int]
    cache: dict[int, Cell] = field(default_factory=dict)

    @classmethod
    def build(cls, terms: Sequence[Sequence[MembershipFunction]]) -> CellIndex | None:
        """The index of inputs whose terms are ``terms[i]``; None if some term is not
        piecewise linear (its support is the whole line: no sparsity) or the codes would
        not fit in 63 bits."""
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
        """Boolean mask (n_columns,) of the input-term columns that can be non-zero in a cell."""
        active = np.zeros(n_columns, dtype=bool)
        for ends, spans, offset, stride in zip(self.bounds, self.supports, self.offsets, self.strides, strict=True):
            k = (code // stride) % (ends.size + 1)
            left = float(ends[k - 1]) if k > 0 else -math.inf
            right = float(ends[k]) if k < ends.size else math.inf
            for t, (lo, hi, jump) in enumerate(spans):
                # Non-zero somewhere in (left, right]: at its own low end only if it jumps there.
                active[offset + t] = hi > left and (lo < right or (lo == right and jump))
        return active
