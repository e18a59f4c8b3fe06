"""The controller's memory as a vector: what :attr:`FuzzySlidingModeController.state
<fuzzyslide.fsmc.FuzzySlidingModeController.state>` gives and ``set_state`` puts back.

The state is what the next sample depends on besides its error, in the order of
``FuzzySlidingModeController.STATE_NAMES``: the surface's integral, previous value and
derivative, the error filter's output, whether a first sample was taken, and the last
output.  It makes the controller a pure function ``(state, error) -> (state, u)``, which
is how :func:`~fuzzyslide.control_interop.to_nlsys` steps it.  The controller's methods
are the API (they carry the documentation); these are their bodies.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from .._typing import ArrayLike, FloatArray
from ..errors import ParameterError

if TYPE_CHECKING:
    from .controller import FuzzySlidingModeController

__all__: list[str] = []


def _state_of(controller: FuzzySlidingModeController) -> FloatArray:
    """:attr:`FuzzySlidingModeController.state`: a copy, shape (6,) or (N, 6)."""
    surface = controller.surface
    if controller.size is None:
        started = 1.0 if surface._started else 0.0
        return np.array([surface.integral, surface.s, surface.ds, surface.filtered_error, started, controller.u])
    begun = surface._begun
    columns = [surface.integral, surface.s, surface.ds, surface.filtered_error]
    columns.append(np.ones(controller.size) if begun is None else begun.astype(np.float64))
    columns.append(controller.u)
    return np.stack([np.broadcast_to(np.asarray(c, dtype=np.float64), (controller.size,)) for c in columns], axis=-1)


def _set_state(controller: FuzzySlidingModeController, state: ArrayLike) -> None:
    """:meth:`FuzzySlidingModeController.set_state`, ``state`` checked."""
    count = len(controller.STATE_NAMES)
    expected = (count,) if controller.size is None else (controller.size, count)
    x = np.asarray(state)
    if x.dtype.kind not in "fiu" or x.shape != expected:
        raise ParameterError(
            f"FuzzySlidingModeController.set_state: expected a real state of shape {expected} "
            f"({', '.join(controller.STATE_NAMES)}), but got shape {x.shape} (dtype {x.dtype})"
        )
    x = x.astype(np.float64)
    surface = controller.surface
    if controller.size is None:
        values: list[Any] = [float(v) for v in x]  # plain floats: the scalar step's fast path
        integral, s, ds, filtered, started, u = values
        surface.integral, surface.s, surface.ds, surface.filtered_error = integral, s, ds, filtered
        surface._started = started != 0.0
        controller.s, controller.ds, controller.u = s, ds, u
        return
    columns = x.T.copy()
    surface.integral, surface.s, surface.ds, surface.filtered_error = columns[0], columns[1], columns[2], columns[3]
    begun = columns[4] != 0.0
    surface._begun = None if begun.all() else begun
    controller.s, controller.ds, controller.u = columns[1].copy(), columns[2].copy(), columns[5]
