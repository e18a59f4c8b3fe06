"""Input points: a call's mapping or array of inputs as one matrix of points.

Every path but the one-point path starts from the ``(n, n_inputs)`` float matrix made here;
inputs that are not real numbers are refused, naming the input (:mod:`fuzzyslide._inputs`).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from .._inputs import real_array
from .._typing import ArrayLike, FloatArray
from ..errors import EvaluationError

__all__: list[str] = []


def _input_matrix(
    names: tuple[str, ...], inputs: Mapping[str, ArrayLike] | ArrayLike
) -> tuple[FloatArray, tuple[int, ...]]:
    """The points ``(n, n_inputs)`` of a call's inputs, in ``names`` order, and the shape ``S`` of its outputs."""
    if type(inputs) is dict or isinstance(inputs, Mapping):
        if len(inputs) == len(names):
            try:
                point = [inputs[n] for n in names]
            except KeyError:
                point = []
            if point and all(isinstance(v, float | int) and not isinstance(v, bool) for v in point):
                try:
                    return np.array([point], dtype=np.float64), ()
                except OverflowError:
                    pass  # an int too large for a float: real_array says so
        missing = [n for n in names if n not in inputs]
        extra = [str(k) for k in inputs if k not in names]
        if missing or extra:
            parts = []
            if missing:
                parts.append(f"missing {', '.join(missing)}")
            if extra:
                parts.append(f"unknown {', '.join(extra)}")
            raise EvaluationError(f"inputs must be exactly {', '.join(names)}; {'; '.join(parts)}")
        values = [real_array(inputs[n], f"input '{n}'") for n in names]
        try:
            arrays = np.broadcast_arrays(*values)
        except ValueError as exc:
            raise EvaluationError(f"input arrays do not broadcast to one shape: {exc}") from None
        shape = arrays[0].shape
        return np.stack([a.reshape(-1) for a in arrays], axis=1), shape
    matrix = real_array(inputs, "the input array", names)
    if matrix.ndim == 1 and matrix.size == len(names):
        return matrix.reshape(1, -1), ()
    if matrix.ndim == 2 and matrix.shape[1] == len(names):
        return matrix, (matrix.shape[0],)
    raise EvaluationError(
        f"an input array must have shape (N, {len(names)}) or ({len(names)},), but got shape {matrix.shape}"
    )
