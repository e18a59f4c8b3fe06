"""Fit a rule base to data: its membership functions, by bounded nonlinear least squares.

:func:`fit` adjusts the parameters of the output terms, of the input terms, or of both, of a
:class:`~fuzzyslide.engine.MamdaniSystem`, so that its outputs match target values at given
input points.  It minimises the sum of squared residuals with
:func:`scipy.optimize.least_squares` (``method="trf"`` with bounds, ``tr_solver="lsmr"``,
which copes with the many directions that the data do not determine, such as the parts of a
term that no data point activates).  The rules, the operators, and the number, names, shapes
and heights of the terms stay as they are.

The parametrization keeps by construction what a designer relies on, with box bounds only
(no projection, no penalty):

- **Valid shapes.**  A triangle is its peak and its left and right widths, a trapezoid the
  centre and half-width of its top and its two slope widths, a Gaussian its mean and sigma.
  Widths are in units of the variable's span (``high - low``) and lie between ``min_width``
  (or the starting width, if that is smaller: a vertical side stays allowed) and
  :data:`MAX_WIDTH` spans (or the starting width, if larger).  Every combination inside the
  bounds is a valid term.
- **Peaks in range.**  Each term's peak (a trapezoid's top centre, a Gaussian's mean) stays
  in ``[low, high]``; its feet may lie outside, as the end terms of a partition usually do.
- **Order.**  The peaks stay non-decreasing in the term order (``keep_order``), by
  *stick-breaking* out from the middle term ``m = n // 2``: its peak is
  ``low + t[m] (high - low)``, each term above it ``p[k] = p[k-1] + t[k] (high - p[k-1])``
  and each term below it ``p[k] = p[k+1] - t[k] (p[k+1] - low)``, with every ``t[k]`` in
  [0, 1].  The ``t`` are the position parameters: any values within their bounds give ordered
  peaks inside the range, and no other constraint is needed.  (Without ``keep_order`` each
  peak is ``low + t[k] (high - low)`` on its own.)
- **Symmetry.**  With ``keep_symmetry``, term ``k`` is the mirror image of term ``n-1-k``
  about the centre ``c`` of the range (``x -> 2c - x``): a triangle ``(l, p, r)`` mirrors to
  ``(2c - r, 2c - p, 2c - l)``.  Only the upper half of the terms are parameters (their
  peaks stick-broken from ``c`` up to ``high``); the middle term of an odd count stays centred and
  symmetric.  For a rule base whose rules are mirror images of one another (a skew-symmetric
  table) and ranges centred on 0, the surface then stays odd: ``u(-s, -ds) = -u(s, ds)``.

A controller's gains are tuned in closed loop by :func:`tune_controller`
(:mod:`~fuzzyslide.tune.closed_loop`): differential evolution over named, bounded parameters with a
vectorized cost, one call (one batch simulation) per generation.

Takagi–Sugeno consequent coefficients are not fitted: fuzzyslide has no Takagi–Sugeno
systems yet, and ``tune="consequents"`` says so.

Examples
--------
One input with two terms; the data come from a system whose ``high`` output term is moved
from peak 1 to peak 0.8, and the fit finds it again:

>>> import numpy as np
>>> from fuzzyslide import InputVariable, MamdaniSystem, OutputVariable, Triangle
>>> from fuzzyslide.tune import fit
>>> def system(peak):
...     x = InputVariable("x", 0, 1, {"low": Triangle(-1, 0, 1), "high": Triangle(0, 1, 2)})
...     y = OutputVariable("y", 0, 1, {"low": Triangle(-1, 0, 1), "high": Triangle(peak - 1, peak, peak + 1)})
...     return MamdaniSystem([x], [y], ["if x is low then y is low", "if x is high then y is high"])
>>> x = np.linspace(0, 1, 21)
>>> result = fit(system(1.0), {"x": x}, system(0.8).evaluate({"x": x}))
>>> round(result.system.outputs[0].term("high").peak, 6)
0.8
>>> result.rms_after["y"] < 1e-9 < result.rms_before["y"]
True
"""

from __future__ import annotations

from .closed_loop import PopulationCost, TuningResult, tune_controller
from .data import read_data
from .fitting import GROUPS, fit
from .parameters import MAX_WIDTH
from .report import FitResult

__all__ = [
    "GROUPS",
    "MAX_WIDTH",
    "FitResult",
    "PopulationCost",
    "TuningResult",
    "fit",
    "read_data",
    "tune_controller",
]
