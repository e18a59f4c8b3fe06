"""Membership functions stacked by class: one kernel call per class for many terms at once.

The engine fuzzifies every input term (and evaluates every used output term on the
integration grid) through one :class:`_StackedMembership` each, so a rule base of many
triangles costs one vectorized call, not one per term.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from .._typing import FloatArray, IntArray
from ..membership import MembershipFunction

__all__: list[str] = []


class _StackedMembership:
    """Evaluate a list of membership functions, grouped by class, with one kernel call per class.

    With ``axis=-1``, ``__call__(x)`` takes ``x`` of shape ``(..., K)`` (or
    ``(..., 1)``) and returns the degree of function ``k`` at ``x[..., k]``.  With
    ``axis=-2`` it takes ``x`` of shape ``(..., 1, M)`` and returns ``(..., K, M)``:
    every function at every point, the points on the contiguous last axis.
    """

    def __init__(self, functions: Sequence[MembershipFunction], *, axis: int = -1) -> None:
        self.size = len(functions)
        self.axis = axis
        groups: dict[type[MembershipFunction], list[int]] = {}
        singles: list[int] = []
        for k, mf in enumerate(functions):
            if type(mf).stackable:
                groups.setdefault(type(mf), []).append(k)
            else:
                singles.append(k)
        shape = (-1,) if axis == -1 else (-1, 1)
        self.groups: list[tuple[Callable[[FloatArray], FloatArray], IntArray, FloatArray | None]] = []
        for cls, members in groups.items():
            params = tuple(
                np.array([functions[k].parameters[p] for k in members]).reshape(shape)
                for p in range(len(cls.parameter_names))
            )
            heights = np.array([functions[k].height for k in members]).reshape(shape)
            self.groups.append(
                (
                    cls.stack(params),
                    np.array(members, dtype=np.intp),
                    None if np.all(heights == 1.0) else heights,
                )
            )
        self.singles = [(k, functions[k]) for k in singles]
        only = len(self.groups) == 1 and not self.singles
        self.direct = only and bool(np.array_equal(self.groups[0][1], np.arange(self.size)))

    def unclipped_linear(self) -> Callable[[FloatArray], FloatArray] | None:
        """For one stack of trapezoids/triangles of unit height: ``min(up, down)`` unclipped, else None."""
        if not self.direct or self.groups[0][2] is not None:
            return None
        return getattr(self.groups[0][0], "unclipped", None)

    def __call__(self, x: FloatArray) -> FloatArray:
        if self.direct:
            evaluate, _, heights = self.groups[0]
            out = evaluate(x)
            return out if heights is None else out * heights
        if self.axis == -1:
            shape = np.broadcast_shapes((*x.shape[:-1], self.size), x.shape)
            wide = x.shape[-1] == self.size
        else:
            shape = (*x.shape[:-2], self.size, x.shape[-1])
            wide = False
        result = np.empty(shape)
        for evaluate, members, heights in self.groups:
            values = evaluate(x[..., members] if wide else x)
            if heights is not None:
                values = values * heights
            if self.axis == -1:
                result[..., members] = values
            else:
                result[..., members, :] = values
        for k, mf in self.singles:
            if self.axis == -1:
                result[..., k] = mf(x[..., k] if wide else x[..., 0])
            else:
                result[..., k, :] = mf(x[..., 0, :])
        return result
