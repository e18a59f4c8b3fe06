"""The words of FCL: shape, operator and method names of each dialect, block and statement keywords.

Explicit registries, one a dictionary: what the reader accepts and the writer writes is what
they list (see :mod:`fuzzyslide.fcl` for the dialects).
"""

from __future__ import annotations

import re

from ..membership import (
    Bell,
    Concave,
    Cosine,
    DifferenceOfSigmoids,
    Gaussian,
    MembershipFunction,
    PiShape,
    ProductOfSigmoids,
    Ramp,
    Rectangle,
    Sigmoid,
    Spike,
    SShape,
    Trapezoid,
    Triangle,
    TwoSidedGaussian,
    ZShape,
)

__all__ = [
    "BLOCKS",
    "DUAL",
    "ENDS",
    "FCL_NAME_RULE",
    "FUZZYLITE_CLASS",
    "FUZZYLITE_TERMS",
    "IDENTIFIER",
    "ITEMS",
    "JFUZZYLOGIC_DUAL",
    "JFUZZYLOGIC_TERMS",
    "METHODS",
    "METHOD_REFUSED",
    "RESERVED",
    "RULE_WORDS",
    "STATEMENT_WORDS",
    "S_CLASSES",
    "S_CODES",
    "T_CLASSES",
    "T_CODES",
    "WRITE_METHOD",
    "WRITE_S",
    "WRITE_T",
]

FUZZYLITE_TERMS: dict[str, tuple[type[MembershipFunction], tuple[str, ...]]] = {
    "Triangle": (Triangle, ("left", "peak", "right")),
    "Trapezoid": (Trapezoid, ("left", "left_top", "right_top", "right")),
    "Gaussian": (Gaussian, ("mean", "sigma")),
    "GaussianProduct": (TwoSidedGaussian, ("left_mean", "left_sigma", "right_mean", "right_sigma")),
    "Bell": (Bell, ("center", "width", "slope")),
    "Sigmoid": (Sigmoid, ("inflection", "slope")),
    "SigmoidDifference": (DifferenceOfSigmoids, ("left", "rising", "falling", "right")),
    "SigmoidProduct": (ProductOfSigmoids, ("left", "rising", "falling", "right")),
    "SShape": (SShape, ("start", "end")),
    "ZShape": (ZShape, ("start", "end")),
    "PiShape": (PiShape, ("left", "left_top", "right_top", "right")),
    "Ramp": (Ramp, ("start", "end")),
    "Rectangle": (Rectangle, ("start", "end")),
    "Spike": (Spike, ("center", "width")),
    "Cosine": (Cosine, ("center", "width")),
    "Concave": (Concave, ("inflection", "end")),
}
"""fuzzylite class -> (fuzzyslide class, fuzzylite's parameter order as fuzzyslide field names)."""

FUZZYLITE_CLASS = {cls: (name, order) for name, (cls, order) in FUZZYLITE_TERMS.items()}

JFUZZYLOGIC_TERMS: dict[str, tuple[int, str]] = {
    "TRIAN": (3, "a b c"),
    "TRAPE": (4, "a b c d"),
    "GAUSS": (2, "mean sigma"),
    "GAUSS2": (4, "mean1 sigma1 mean2 sigma2"),
    "GBELL": (3, "a b mean"),
    "SIGM": (2, "gain centre"),
    "DSIGM": (4, "a1 c1 a2 c2"),
    "COSINE": (2, "half_width centre"),
}
"""jFuzzyLogic's shape keywords: parameter count and order."""

T_CODES = {
    "MIN": "minimum",
    "PROD": "product",
    "BDIF": "bounded_difference",
    "DPROD": "drastic_product",
    "DMIN": "drastic_product",
    "EPROD": "einstein_product",
    "HPROD": "hamacher_product",
    "HAMACHER": "hamacher_product",
    "NMIN": "nilpotent_minimum",
    "NIPMIN": "nilpotent_minimum",
}
S_CODES = {
    "MAX": "maximum",
    "ASUM": "probabilistic_sum",
    "PROBOR": "probabilistic_sum",
    "BSUM": "bounded_sum",
    "DSUM": "drastic_sum",
    "DMAX": "drastic_sum",
    "ESUM": "einstein_sum",
    "EINSTEIN": "einstein_sum",
    "HSUM": "hamacher_sum",
    "NMAX": "nilpotent_maximum",
    "NIPMAX": "nilpotent_maximum",
}
T_CLASSES = {
    "Minimum": "minimum",
    "AlgebraicProduct": "product",
    "BoundedDifference": "bounded_difference",
    "DrasticProduct": "drastic_product",
    "EinsteinProduct": "einstein_product",
    "HamacherProduct": "hamacher_product",
    "NilpotentMinimum": "nilpotent_minimum",
}
S_CLASSES = {
    "Maximum": "maximum",
    "AlgebraicSum": "probabilistic_sum",
    "BoundedSum": "bounded_sum",
    "DrasticSum": "drastic_sum",
    "EinsteinSum": "einstein_sum",
    "HamacherSum": "hamacher_sum",
    "NilpotentMaximum": "nilpotent_maximum",
}
DUAL = {
    "minimum": "maximum",
    "product": "probabilistic_sum",
    "bounded_difference": "bounded_sum",
    "drastic_product": "drastic_sum",
    "einstein_product": "einstein_sum",
    "hamacher_product": "hamacher_sum",
    "nilpotent_minimum": "nilpotent_maximum",
}
DUAL.update({s: t for t, s in list(DUAL.items())})
JFUZZYLOGIC_DUAL = {"HAMACHER": "einstein_sum", "EINSTEIN": "hamacher_product"}
"""jFuzzyLogic pairs its HAMACHER product with the Einstein sum (not the Hamacher sum)."""

METHODS = {
    "COG": "centroid",
    "COGS": "weighted_average",
    "COA": "bisector",
    "LM": "smallest_of_maximum",
    "RM": "largest_of_maximum",
    "MM": "mean_of_maximum",
    "MOM": "mean_of_maximum",
}
METHOD_REFUSED = {
    "COGF": "COGF (jFuzzyLogic's centre of gravity of functions, a Takagi-Sugeno method)",
    "COGSS": "COGSS (fuzzylite's weighted sum)",
    "NONE": "NONE (no defuzzifier)",
}
WRITE_T = {
    "minimum": "MIN",
    "product": "PROD",
    "bounded_difference": "BDIF",
    "drastic_product": "DPROD",
    "einstein_product": "EPROD",
    "hamacher_product": "HPROD",
    "nilpotent_minimum": "NMIN",
}
WRITE_S = {
    "maximum": "MAX",
    "probabilistic_sum": "ASUM",
    "bounded_sum": "BSUM",
    "drastic_sum": "DSUM",
    "einstein_sum": "ESUM",
    "hamacher_sum": "HSUM",
    "nilpotent_maximum": "NMAX",
    "sum": "UnboundedSum",
}
WRITE_METHOD = {
    "centroid": "COG",
    "bisector": "COA",
    "smallest_of_maximum": "LM",
    "largest_of_maximum": "RM",
    "mean_of_maximum": "MM",
    "weighted_average": "COGS",
}

BLOCKS = {
    "FUNCTION_BLOCK": "END_FUNCTION_BLOCK",
    "VAR_INPUT": "END_VAR",
    "VAR_OUTPUT": "END_VAR",
    "VAR": "END_VAR",
    "FUZZIFY": "END_FUZZIFY",
    "DEFUZZIFY": "END_DEFUZZIFY",
    "RULEBLOCK": "END_RULEBLOCK",
    "OPTION": "END_OPTION",
}
ENDS = set(BLOCKS.values())
ITEMS = {"TERM", "RANGE", "METHOD", "DEFAULT", "ACCU", "ACT", "LOCK", "ENABLED", "RULE"}
STATEMENT_WORDS = set(BLOCKS) | ENDS | ITEMS
RULE_WORDS = {"IF", "THEN", "IS", "AND", "OR", "NOT", "WITH"}

FCL_NAME_RULE = (
    "an FCL name is an identifier (ASCII letters, digits and '_', not starting with a digit) and "
    "not an FCL keyword or hedge"
)
"""The rule variable and term names follow to be written to FCL and read back the same."""

IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")
RESERVED = (
    STATEMENT_WORDS
    | RULE_WORDS
    | set(T_CODES)
    | set(S_CODES)
    | set(METHODS)
    | set(JFUZZYLOGIC_TERMS)
    | {"REAL", "NC", "SUM", "NSUM", "TRUE", "FALSE", "SINGLETONS", "FUNCTION", "COGF", "COGSS", "NAN", "INF"}
)
