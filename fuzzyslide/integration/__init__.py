"""Integration of the aggregated output fuzzy set.

Three schemes, chosen by a string:

``exact`` (default)
    For piecewise-linear output terms, min or product implication and max, sum or
    probabilistic-sum aggregation, the aggregated set is piecewise polynomial
    between breakpoints that can be listed in advance: term vertices, clip points
    (where a term reaches a rule's activation level) and crossings of two terms.
    The engine computes those breakpoints per input point, sorts them, and
    integrates each piece with a Gauss-Legendre rule of high enough degree to be
    exact.  No sampling: the centroid is right to rounding (about 1e-15).  The
    common case (min implication, max aggregation, centroid) needs no sorting: the
    maximum of clipped lines is a telescoping sum of clipped lines, each integrated
    in closed form (:class:`StaircasePlan`).
    Otherwise ``exact`` is a vectorized adaptive Gauss-Legendre quadrature whose
    tolerance gives centroids accurate to about 1e-11 of the output range.
``linspace:N``
    ``N`` samples including both ends, ``sum(mu x) / sum(mu)`` (MATLAB's
    ``evalfis`` uses ``N = 101``).
``midpoint:N``
    Midpoints of ``N`` equal divisions (fuzzylite's scheme, ``N = 1000``).

The pieces live in submodules: :mod:`~fuzzyslide.integration.spec` (the schemes by name),
:mod:`~fuzzyslide.integration.segments` (linear pieces of the terms),
:mod:`~fuzzyslide.integration.exact` (breakpoints and exact pieces),
:mod:`~fuzzyslide.integration.staircase` (the sort-free closed form) and
:mod:`~fuzzyslide.integration.quadrature` (Gauss rules and the adaptive quadrature); every
name is importable from ``fuzzyslide.integration`` itself.
"""

from __future__ import annotations

# Names outside __all__ (imported `as` themselves) are the module's internals before it was
# split, re-exported for the engine, the scalar path and code that reached into them.
from .exact import ExactPieces
from .exact import ExactPlan as ExactPlan
from .exact import integrate_exact as integrate_exact
from .exact import plan_exact as plan_exact
from .quadrature import _GAUSS_ORDER_ADAPTIVE as _GAUSS_ORDER_ADAPTIVE
from .quadrature import LEVEL_BISECTIONS as LEVEL_BISECTIONS
from .quadrature import QUADRATURE_MAX_LEVELS as QUADRATURE_MAX_LEVELS
from .quadrature import QUADRATURE_RELATIVE_TOLERANCE as QUADRATURE_RELATIVE_TOLERANCE
from .quadrature import QUADRATURE_ROUNDING as QUADRATURE_ROUNDING
from .quadrature import SMOOTH_SCAN_POINTS as SMOOTH_SCAN_POINTS
from .quadrature import AdaptivePieces
from .quadrature import AggregatedFunction as AggregatedFunction
from .quadrature import SmoothPlan as SmoothPlan
from .quadrature import _crossings as _crossings
from .quadrature import _leggauss as _leggauss
from .quadrature import _refine_extremum as _refine_extremum
from .quadrature import gauss_integral as gauss_integral
from .quadrature import integrate_adaptive as integrate_adaptive
from .quadrature import plan_smooth as plan_smooth
from .quadrature import smooth_breaks as smooth_breaks
from .segments import Segment as Segment
from .segments import _linear_root as _linear_root
from .segments import _max_overlap as _max_overlap
from .segments import _overlapping_pairs as _overlapping_pairs
from .segments import _support as _support
from .segments import term_segments as term_segments
from .spec import MAX_INTEGRATION_SAMPLES as MAX_INTEGRATION_SAMPLES
from .spec import Integration, parse_integration
from .staircase import StaircasePlan
from .staircase import plan_staircase as plan_staircase
from .staircase import staircase_totals as staircase_totals

__all__ = [
    "AdaptivePieces",
    "ExactPieces",
    "Integration",
    "StaircasePlan",
    "parse_integration",
]
