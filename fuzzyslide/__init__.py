"""fuzzyslide: fuzzy-logic design with an exact, vectorized Mamdani engine.

The main entry points:

- :class:`MamdaniSystem` -- build a system from variables and rules, then
  ``evaluate`` it on many points at once;
- :mod:`fuzzyslide.membership` -- membership functions;
- :class:`InputVariable`, :class:`OutputVariable` -- linguistic variables;
- :class:`Rule`, :class:`RuleTable`, :func:`skew_symmetric_table` -- rules;
- :mod:`fuzzyslide.norms`, :mod:`fuzzyslide.defuzzify` -- operator registries;
- :func:`load`, :func:`save` -- rule-base files (``.toml``, ``.fll``, ``.fis``).
"""

from __future__ import annotations

from .defuzzify import DEFUZZIFIERS
from .engine import InferenceResult, MamdaniSystem
from .errors import BuildError, EvaluationError, FuzzySlideError, ParameterError, UnknownNameError
from .files import load, save
from .membership import (
    MEMBERSHIP_FUNCTIONS,
    Bell,
    DifferenceOfSigmoids,
    Gaussian,
    MembershipFunction,
    PiecewiseLinear,
    PiShape,
    ProductOfSigmoids,
    Sigmoid,
    Singleton,
    SShape,
    Trapezoid,
    Triangle,
    TwoSidedGaussian,
    ZShape,
)
from .rules import Proposition, Rule, RuleTable, skew_symmetric_table
from .variable import InputVariable, OutputVariable, triangular_partition

__version__ = "0.1.0"

__all__ = [
    "DEFUZZIFIERS",
    "MEMBERSHIP_FUNCTIONS",
    "Bell",
    "BuildError",
    "DifferenceOfSigmoids",
    "EvaluationError",
    "FuzzySlideError",
    "Gaussian",
    "InferenceResult",
    "InputVariable",
    "MamdaniSystem",
    "MembershipFunction",
    "OutputVariable",
    "ParameterError",
    "PiShape",
    "PiecewiseLinear",
    "ProductOfSigmoids",
    "Proposition",
    "Rule",
    "RuleTable",
    "SShape",
    "Sigmoid",
    "Singleton",
    "Trapezoid",
    "Triangle",
    "TwoSidedGaussian",
    "UnknownNameError",
    "ZShape",
    "__version__",
    "load",
    "save",
    "skew_symmetric_table",
    "triangular_partition",
]
