"""FCL, the Fuzzy Control Language of IEC 61131-7: import and export (Mamdani systems).

FCL is the standard language for fuzzy controllers on PLCs, read by jFuzzyLogic, fuzzylite and
PLC tools.  A file holds one function block::

    FUNCTION_BLOCK tipper
    VAR_INPUT  service : REAL; END_VAR
    VAR_OUTPUT tip : REAL; END_VAR
    FUZZIFY service
      TERM poor := (0, 1) (4, 0);
      TERM good := (1, 0) (4, 1) (6, 1) (9, 0);
    END_FUZZIFY
    DEFUZZIFY tip
      RANGE := (0 .. 30);
      TERM cheap := (0, 0) (5, 1) (10, 0);
      TERM generous := (20, 0) (25, 1) (30, 0);
      METHOD : COG;
      ACCU : MAX;
      DEFAULT := 0;
    END_DEFUZZIFY
    RULEBLOCK rules
      AND : MIN;
      ACT : MIN;
      RULE 1 : IF service IS poor THEN tip IS cheap;
      RULE 2 : IF service IS good THEN tip IS generous WITH 0.8;
    END_RULEBLOCK
    END_FUNCTION_BLOCK

**Reading.** Keywords are case-insensitive (``IF``/``if``); variable and term names are
case-sensitive, as in fuzzylite and jFuzzyLogic.  Comments are ``(* ... *)`` (the standard's),
``/* ... */``, ``//`` and ``#`` to the end of the line, and lines starting with ``%``.  A
statement ends at ``;``; a rule (or a term) without one, as fuzzylite writes them, ends at the end
of its line.

- ``VAR_INPUT`` / ``VAR_OUTPUT``: ``name : REAL;``, optionally followed by jFuzzyLogic's
  ``RANGE := (low .. high);``.
- ``FUZZIFY`` / ``DEFUZZIFY``: ``TERM name := shape;`` where the shape is one of

  * the standard's point list ``(x1, y1) (x2, y2) ...`` (the end degrees continue outside it), or a
    number (a singleton);
  * fuzzylite's classes with fuzzylite's parameter orders and an optional height, spelled exactly
    as fuzzylite writes them: ``Triangle``, ``Trapezoid``, ``Gaussian``, ``GaussianProduct``,
    ``Bell``, ``Sigmoid``, ``SigmoidDifference``, ``SigmoidProduct``, ``SShape``, ``ZShape``,
    ``PiShape``, ``Ramp``, ``Rectangle``, ``Spike``, ``Cosine``, ``Concave``, ``Discrete``,
    ``Constant``;
  * jFuzzyLogic's keywords with jFuzzyLogic's parameter orders, in any case: ``TRIAN a b c``,
    ``TRAPE a b c d``, ``GAUSS mean sigma``, ``GAUSS2 mean1 sigma1 mean2 sigma2``,
    ``GBELL a b mean`` (width, slope, centre), ``SIGM gain centre``,
    ``DSIGM a1 c1 a2 c2`` and ``COSINE half_width centre``.

  ``RANGE := (low .. high);`` is the variable's range; without one, it is the span of the terms'
  points (jFuzzyLogic's rule).  ``DEFUZZIFY`` also takes ``METHOD : COG | COGS | COA | LM | RM | MM;``
  (centroid, weighted average of singletons, bisector, smallest, largest and mean of maximum;
  default ``COG``), ``ACCU : ...;`` (fuzzylite writes it here), ``DEFAULT := value;`` (or ``nan``),
  ``LOCK : RANGE;`` where it changes nothing, and ``ENABLED : TRUE;``.
- ``RULEBLOCK``: ``AND``, ``OR``, ``ACT`` and ``ACCU`` (``MIN``, ``PROD``, ``BDIF``, ``MAX``,
  ``ASUM``, ``BSUM``, ``SUM``, fuzzylite's ``DPROD``, ``EPROD``, ``HPROD``, ``NMIN``, ``DSUM``,
  ``ESUM``, ``HSUM``, ``NMAX`` and class names, jFuzzyLogic's ``PROBOR``, ``DMIN``, ``DMAX``,
  ``NIPMIN``, ``NIPMAX``, ``HAMACHER``, ``EINSTEIN``) and
  ``RULE n : IF condition THEN y IS t [, z IS u] [WITH w];``.  A condition is
  ``x IS [NOT] [hedges] t`` joined by ``AND``/``OR``, ``NOT`` and parentheses; the hedges are
  fuzzylite's (``very``, ``somewhat``, ``extremely``, ``seldom``, ``any``); conclusions may also be
  joined by ``and`` (fuzzylite's way).  Several rule blocks are one rule base when their operators
  agree for the rules that use them.

**Where the implementations disagree**, the standard is followed where it speaks, and the module
names the implementation it follows where it does not:

- **Shape names.** ``Cosine c w`` (fuzzylite's spelling: centre, support width) and
  ``COSINE t c`` (jFuzzyLogic's, any other case: half-width, centre) are the same curve with
  different parameters; each spelling is read with the meaning of the implementation that writes
  it.  jFuzzyLogic writes ``GBELL`` as ``mean a b`` but reads and documents ``a b mean``; the
  documented order is read.
- **DSIGM** (jFuzzyLogic) is ``max(s1 - s2, 0)``, fuzzylite's ``SigmoidDifference`` is
  ``|s1 - s2|``; a ``DSIGM`` is read where the two agree (equal slopes, or ``s1 >= s2`` over an
  output's range) and refused elsewhere.
- **AND and OR.** The standard uses them pairwise (De Morgan): a block that gives one gets the
  other's dual (``MIN``/``MAX``, ``PROD``/``ASUM``, ``BDIF``/``BSUM``, ...; jFuzzyLogic's
  ``HAMACHER``/``EINSTEIN`` as jFuzzyLogic pairs them).  A block that gives both gets both as
  written (fuzzylite's reading; jFuzzyLogic lets the later line set both).
- **Precedence.** fuzzylite binds ``AND`` before ``OR``, jFuzzyLogic reads them left to right: a
  condition that mixes them without parentheses is refused.
- **Defaults** (the standard makes them mandatory): ``ACT`` ``MIN`` and ``ACCU`` ``SUM``
  (jFuzzyLogic's; fuzzylite sums too for ``COGS``), ``METHOD`` ``COG``, ``DEFAULT`` NaN.
- **COGS** is the weighted average of singleton positions, activations of one singleton
  accumulated by ``ACCU``.  fuzzyslide's ``weighted_average`` adds them, so ``COGS`` reads where
  the two agree: ``ACCU : SUM``, or no singleton concluded by two rules.
- **Inputs** do not clip values outside their range (``out_of_range="none"``), as fuzzylite and
  jFuzzyLogic evaluate them.

Refused, with the feature named (each an error naming the line): chained rules (an output in a
condition), ``DEFAULT := NC`` and ``LOCK : PREVIOUS`` (they need state), Takagi-Sugeno and
function terms (``Linear``, ``Function``, ``FUNCTION``), ``SINGLETONS``, terms or weights given by
a variable, ``METHOD : COGF | COGSS``, ``ACCU : NSUM``, hedges after ``THEN``, a condition without
``IS``, disabled parts, ``VAR`` and ``OPTION`` blocks, several function blocks.

**Writing.** :func:`dumps_fcl` writes fuzzylite's dialect, which fuzzylite reads as written: fuzzylite's class
names, ``ACCU`` in ``DEFUZZIFY``, ``DEFAULT := nan``, ``UnboundedSum`` for a sum, conclusions
joined by ``and``.  jFuzzyLogic and the standard put ``ACCU`` in the rule block, so they refuse such
a file rather than misread it.  An input that clips (``out_of_range="clip"``, fuzzyslide's default)
is written exactly: a piecewise-linear term that clipping changes becomes the point list of its
clipped curve; a smooth one that it changes (its tails) cannot be written.
"""

from .load import loads_fcl, read_fcl
from .vocabulary import FCL_NAME_RULE as FCL_NAME_RULE  # importable here as before
from .writer import dumps_fcl, write_fcl

__all__ = ["dumps_fcl", "loads_fcl", "read_fcl", "write_fcl"]
