"""What both directions of the python-control interop share: python-control imported on demand, the checks.

python-control is an optional dependency (the ``control`` extra): :func:`_control` imports
it when a function of :mod:`fuzzyslide.control_interop` is called and says how to install it
(:data:`INSTALL_HINT`) if it is missing or older than 0.10.  The sample-time and
signal-name checks here word the errors of every function alike.

Examples
--------
>>> from fuzzyslide.control_interop.support import INSTALL_HINT
>>> print(INSTALL_HINT)
pip install "fuzzyslide[control]"
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from ..errors import ParameterError
from ..fsmc import SAMPLE_TIME_RTOL, FuzzySlidingModeController

__all__ = ["INSTALL_HINT"]

INSTALL_HINT = 'pip install "fuzzyslide[control]"'
"""How to install python-control for this module."""


def _control() -> Any:
    """python-control, imported on first use; an ImportError naming the extra if it is missing or old."""
    try:
        import control
    except ImportError as exc:
        raise ImportError(
            f"fuzzyslide.control_interop needs python-control >= 0.10, which is not installed: {INSTALL_HINT}"
        ) from exc
    major, minor = (int(part) for part in control.__version__.split(".")[:2])
    if (major, minor) < (0, 10):
        raise ImportError(
            f"fuzzyslide.control_interop needs python-control >= 0.10, but {control.__version__} is installed: "
            f"{INSTALL_HINT}"
        )
    return control


def _real_dt(dt: object, owner: str) -> float:
    """``dt`` checked: a real number, finite and > 0."""
    if isinstance(dt, bool) or not isinstance(dt, int | float | np.floating | np.integer):
        raise ParameterError(f"{owner}: expected dt a real number (the sample time in s), but got dt={dt!r}")
    value = float(dt)
    if not (math.isfinite(value) and value > 0.0):
        raise ParameterError(f"{owner}: expected dt > 0 (finite, the sample time in s), but got dt={value!r}")
    return value


def _controller_dt(controller: FuzzySlidingModeController, dt: float | None, owner: str) -> float:
    """The sample time: ``dt``, or the controller's; both given: they must agree."""
    own = controller.sample_time
    if dt is None:
        if own is None:
            raise ParameterError(
                f"{owner}: expected dt (the sample time in s): the controller was built without sample_time"
            )
        return own
    value = _real_dt(dt, owner)
    if own is not None and not math.isclose(value, own, rel_tol=SAMPLE_TIME_RTOL, abs_tol=0.0):
        raise ParameterError(
            f"{owner}: expected dt equal to the controller's sample_time={own!r} s, but got dt={value!r}"
        )
    return value if own is None else own


def _names(value: object, what: str, owner: str) -> list[str]:
    """A sequence of signal names (a single string is one name), checked."""
    names = [value] if isinstance(value, str) else value
    if not isinstance(names, Sequence) or not all(isinstance(n, str) and n for n in names):
        raise ParameterError(f"{owner}: expected {what} a sequence of non-empty signal names, but got {value!r}")
    if len(set(names)) != len(names):
        raise ParameterError(f"{owner}: expected distinct names in {what}, but got {list(names)!r}")
    return list(names)

def _same_timebase(system: Any, dt: float, owner: str) -> Any:
    """A discrete system of sample time ``dt`` as it is; another sample time is an error."""
    if system.dt is True or math.isclose(float(system.dt), dt, rel_tol=SAMPLE_TIME_RTOL, abs_tol=0.0):
        return system
    raise ParameterError(f"{owner}: expected a continuous system or one sampled at dt={dt!r}, but got dt={system.dt!r}")

