"""Type aliases shared by the package."""

from __future__ import annotations

from typing import Any, TypeAlias

import numpy as np
import numpy.typing as npt

FloatArray: TypeAlias = npt.NDArray[np.float64]
"""An array of ``float64`` of any shape."""

IntArray: TypeAlias = npt.NDArray[np.intp]
"""An array of indices."""

BoolArray: TypeAlias = npt.NDArray[np.bool_]
"""An array of booleans."""

ArrayLike: TypeAlias = npt.ArrayLike
"""Anything :func:`numpy.asarray` accepts."""

AnyArray: TypeAlias = npt.NDArray[Any]
