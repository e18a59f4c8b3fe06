"""A plant-agnostic fuzzy sliding-mode controller (FSMC), after the HDFSMC paper (eqs. 14-18).

Per sample, with tracking error ``e``::

    I  <- I + Ts e                       (integral, rectangle rule)
    s   = kp e + ki I                    (PI sliding surface, eqs. 14-15)
    ds  = (s - s_prev) / Ts              (Remark 2), or that difference low-pass filtered
    s̄   = clip(gs s, universe),  ds̄ = clip(gds ds, universe)
    ū   = F(s̄, ds̄)                       (a fuzzy map: a rule base, a lookup table, ...)
    u   = clip(gu ū, ±saturation)

One controller object steps one instance (scalars) or ``N`` independent instances
at once (arrays of shape ``(N,)``), with no Python loop over instances.  Its parameters
are checked when it is built; at each sample, ``Ts`` must be finite and > 0, and a
non-finite error is held by default (``on_nonfinite``: the last output again, the state
untouched), instance by instance.  A controller built with ``sample_time=Ts`` refuses
any other ``dt`` (None, the default: variable steps, ``dt`` given at every sample).
Its memory is a state vector (:attr:`FuzzySlidingModeController.state`,
:meth:`~FuzzySlidingModeController.set_state`), and
:meth:`~FuzzySlidingModeController.equivalent_pid` gives its small-signal PID gains
around the origin, from the map's slopes there.
:class:`DecentralizedFSMC` runs several channels and combines their outputs into
actuator commands with a mapping (eq. 18); :func:`sign_of_b_tilde`,
:func:`decoupled` and :func:`literal_eq18` are the mappings discussed in the documentation's page
on the paper.

The pieces, one concept a module: :mod:`~fuzzyslide.fsmc.surface` (the sliding surface),
:mod:`~fuzzyslide.fsmc.controller` (one channel: construction, ``step``, state),
:mod:`~fuzzyslide.fsmc.batch` (its N-instance step), :mod:`~fuzzyslide.fsmc.design`
(the equivalent PID and ``describe``), :mod:`~fuzzyslide.fsmc.decentralized` (several
channels and the eq. (18) mappings), :mod:`~fuzzyslide.fsmc.parameters` (the parameter
checks and the non-finite policy), :mod:`~fuzzyslide.fsmc.memory` (the state vector) and
:mod:`~fuzzyslide.fsmc.config` (the controller file).  Every name is importable from :mod:`fuzzyslide.fsmc` itself.
"""

from __future__ import annotations

# Names importable from here as before the split but not in __all__ (not on this page) are
# re-exported explicitly ("X as X").
from .controller import FuzzySlidingModeController
from .controller import _point_function as _point_function
from .decentralized import DecentralizedFSMC, decoupled, literal_eq18, sign_of_b_tilde
from .decentralized import Mapping as Mapping
from .design import EquivalentPID
from .parameters import SAMPLE_TIME_RTOL as SAMPLE_TIME_RTOL
from .parameters import Derivative as Derivative
from .parameters import NonFinitePolicy as NonFinitePolicy
from .surface import SlidingSurface

__all__ = [
    "SAMPLE_TIME_RTOL",
    "DecentralizedFSMC",
    "EquivalentPID",
    "FuzzySlidingModeController",
    "SlidingSurface",
    "decoupled",
    "literal_eq18",
    "sign_of_b_tilde",
]

