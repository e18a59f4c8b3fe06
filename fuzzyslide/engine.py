"""The Mamdani inference engine.

One evaluation, as data (``n`` points, all at once, in chunks of bounded memory)::

    inputs (n, n_inputs)
      -> fuzzify every input term with one kernel call per membership class  (n, n_terms)
      -> hedges and complements of the propositions the rules use            (n, n_atoms)
      -> firing strength of every rule, folded with the t-norm / s-norm      (n, n_rules)
      -> activation of every consequent (firing x weight)                    (n, n_consequents)
      -> per output: aggregated set, integrated and defuzzified              (n,)

Everything that does not depend on the inputs (term stacks, rule index arrays,
breakpoint plans of the exact integration) is compiled once, when the system is
built.  An unknown variable or term is reported then, naming the rule.

    >>> from fuzzyslide import MamdaniSystem, InputVariable, OutputVariable, Triangle
    >>> x = InputVariable("x", 0, 1, {"low": Triangle(-1, 0, 1), "high": Triangle(0, 1, 2)})
    >>> y = OutputVariable("y", 0, 1, {"low": Triangle(-1, 0, 1), "high": Triangle(0, 1, 2)})
    >>> system = MamdaniSystem([x], [y], ["if x is low then y is low", "if x is high then y is high"])
    >>> round(float(system.evaluate({"x": 0.0})["y"]), 12)  # only 'low' fires: centroid of the half triangle
    0.333333333333
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ._inputs import real_array
from ._typing import ArrayLike, BoolArray, FloatArray, IntArray
from .cells import Cell, CellIndex
from .defuzzify import Defuzzifier, WeightedAverage, lookup_defuzzifier
from .errors import BuildError, EvaluationError, FuzzySlideError
from .hedges import HEDGES
from .integration import (
    AdaptivePieces,
    AggregatedFunction,
    ExactPlan,
    Integration,
    SmoothPlan,
    StaircasePlan,
    integrate_adaptive,
    integrate_exact,
    parse_integration,
    plan_exact,
    plan_smooth,
    plan_staircase,
    smooth_breaks,
    staircase_totals,
    term_segments,
)
from .membership import MembershipFunction, Singleton
from .norms import Operator, lookup
from .rules import Connective, Expression, Negation, Proposition, Rule, RuleTable
from .scalar import plan_scalar
from .variable import InputVariable, OutputVariable

__all__ = ["InferenceResult", "MamdaniSystem"]

MEMORY_BUDGET = 1 << 21
"""Elements (float64) of the largest intermediate array of one chunk: 16 MiB."""

_EXACT_AGGREGATIONS = ("maximum", "sum", "probabilistic_sum")
_EXACT_IMPLICATIONS = ("minimum", "product")


class _StackedMembership:
    """Evaluate a list of membership functions, grouped by class, with one kernel call per class.

    With ``axis=-1``, ``__call__(x)`` takes ``x`` of shape ``(..., K)`` (or
    ``(..., 1)``) and returns the degree of function ``k`` at ``x[..., k]``.  With
    ``axis=-2`` it takes ``x`` of shape ``(..., 1, M)`` and returns ``(..., K, M)``:
    every function at every point, the points on the contiguous last axis.
    """

    def __init__(self, functions: Sequence[MembershipFunction], *, axis: int = -1) -> None:
        self.size = len(functions)
        self.axis = axis
        groups: dict[type[MembershipFunction], list[int]] = {}
        singles: list[int] = []
        for k, mf in enumerate(functions):
            if type(mf).stackable:
                groups.setdefault(type(mf), []).append(k)
            else:
                singles.append(k)
        shape = (-1,) if axis == -1 else (-1, 1)
        self.groups: list[tuple[Callable[[FloatArray], FloatArray], IntArray, FloatArray | None]] = []
        for cls, members in groups.items():
            params = tuple(
                np.array([functions[k].parameters[p] for k in members]).reshape(shape)
                for p in range(len(cls.parameter_names))
            )
            heights = np.array([functions[k].height for k in members]).reshape(shape)
            self.groups.append(
                (
                    cls.stack(params),
                    np.array(members, dtype=np.intp),
                    None if np.all(heights == 1.0) else heights,
                )
            )
        self.singles = [(k, functions[k]) for k in singles]
        only = len(self.groups) == 1 and not self.singles
        self.direct = only and bool(np.array_equal(self.groups[0][1], np.arange(self.size)))

    def unclipped_linear(self) -> Callable[[FloatArray], FloatArray] | None:
        """For one stack of trapezoids/triangles of unit height: ``min(up, down)`` unclipped, else None."""
        if not self.direct or self.groups[0][2] is not None:
            return None
        return getattr(self.groups[0][0], "unclipped", None)

    def __call__(self, x: FloatArray) -> FloatArray:
        if self.direct:
            evaluate, _, heights = self.groups[0]
            out = evaluate(x)
            return out if heights is None else out * heights
        if self.axis == -1:
            shape = np.broadcast_shapes((*x.shape[:-1], self.size), x.shape)
            wide = x.shape[-1] == self.size
        else:
            shape = (*x.shape[:-2], self.size, x.shape[-1])
            wide = False
        result = np.empty(shape)
        for evaluate, members, heights in self.groups:
            values = evaluate(x[..., members] if wide else x)
            if heights is not None:
                values = values * heights
            if self.axis == -1:
                result[..., members] = values
            else:
                result[..., members, :] = values
        for k, mf in self.singles:
            if self.axis == -1:
                result[..., k] = mf(x[..., k] if wide else x[..., 0])
            else:
                result[..., k, :] = mf(x[..., 0, :])
        return result


@dataclass(frozen=True)
class InferenceResult:
    """Everything one evaluation computed.

    Returned by :meth:`MamdaniSystem.inference`; the fields below are its
    attributes.  NaN inputs give NaN firing strengths and activations there, and
    ``no_fire`` False.

    Parameters
    ----------
    outputs : dict of str to ndarray, each of shape S
        Crisp outputs, ``S`` the broadcast shape of the inputs.
    firing : ndarray, shape S + (n_rules,)
        Firing strength of each rule (before its weight), in the order of
        :attr:`MamdaniSystem.rules`.
    activation : dict of str to ndarray, each of shape S + (n_terms,)
        Per output, the largest activation (firing x weight) of each of its terms.
    no_fire : dict of str to ndarray of bool, each of shape S
        Per output, where no rule concluding on it fired (the output there is the
        variable's ``default``).

    Examples
    --------
    >>> from fuzzyslide import InputVariable, MamdaniSystem, OutputVariable, Triangle
    >>> terms = {"low": Triangle(-1, 0, 1), "high": Triangle(0, 1, 2)}
    >>> system = MamdaniSystem(
    ...     [InputVariable("x", 0, 1, terms)],
    ...     [OutputVariable("y", 0, 1, terms)],
    ...     ["if x is low then y is low", "if x is high then y is high"],
    ... )
    >>> result = system.inference({"x": [0.25, 1.0]})
    >>> result.firing.tolist()
    [[0.75, 0.25], [0.0, 1.0]]
    >>> result.activation["y"].tolist()
    [[0.75, 0.25], [0.0, 1.0]]
    >>> result.no_fire["y"].tolist()
    [False, False]
    """

    outputs: dict[str, FloatArray]
    firing: FloatArray
    activation: dict[str, FloatArray]
    no_fire: dict[str, BoolArray]


@dataclass
class _OutputPlan:
    variable: OutputVariable
    defuzzifier: Defuzzifier
    integration: Integration
    implication: Operator
    aggregation: Operator
    consequent_rule: IntArray
    consequent_term: IntArray
    consequent_weight: FloatArray | None
    merge_starts: IntArray | None
    contribution_terms: IntArray
    terms: _StackedMembership
    centers: FloatArray
    exact: ExactPlan | None = None
    staircase: StaircasePlan | None = None
    smooth: SmoothPlan | None = None
    smooth_functions: list[MembershipFunction] = field(default_factory=list)
    nodes: FloatArray | None = None
    node_degrees: FloatArray | None = None
    per_point_cost: int = 1
    consequents: list[tuple[int, int, float]] = field(default_factory=list)
    """(rule, term, weight) of every consequent on this output, as given to the plan."""
    subplans: dict[int, _OutputPlan] = field(default_factory=dict)
    """Plans restricted to a subset of the contributions (bit mask), built on demand."""
    positions_of_term: dict[int, list[int]] = field(default_factory=dict)
    """Output term -> the positions of its consequents in ``consequents``, built on demand."""
    function: AggregatedFunction = field(init=False)

    def __post_init__(self) -> None:
        terms = self.terms
        implication = self.implication.function
        aggregation = self.aggregation
        # contribution c uses used-term position contribution_terms[c]
        gather = None if np.array_equal(self.contribution_terms, np.arange(terms.size)) else self.contribution_terms

        # Terms on axis 1, points on the contiguous last axis: (n, C, m).
        fused = terms.unclipped_linear()
        if implication is np.minimum and aggregation.key == "maximum" and fused is not None and gather is None:
            # max_t min(h_t, max(0, min(up_t, down_t))) = max(0, max_t min(h_t, up_t, down_t)) for h >= 0:
            # the clips at 0 and 1 move out of the (n, C, m) arrays onto the (n, m) result.
            def function(x: FloatArray, levels: FloatArray) -> FloatArray:
                mu = fused(x[:, None, :])
                np.minimum(mu, levels[:, :, None], out=mu)
                result: FloatArray = mu.max(axis=1)
                np.maximum(result, 0.0, out=result)
                return result

        elif implication is np.minimum and aggregation.key == "maximum":

            def function(x: FloatArray, levels: FloatArray) -> FloatArray:
                mu = terms(x[:, None, :])
                if gather is not None:
                    mu = mu[:, gather, :]
                np.minimum(mu, levels[:, :, None], out=mu)
                result: FloatArray = mu.max(axis=1)
                return result

        else:

            def function(x: FloatArray, levels: FloatArray) -> FloatArray:
                mu = terms(x[:, None, :])
                if gather is not None:
                    mu = mu[:, gather, :]
                return aggregation.reduce(implication(levels[:, :, None], mu), axis=1)

        self.function = function


CELL_MIN_POINTS = 4096
"""Batches of this many points or more are grouped by input cell (:mod:`.cells`) when the
rules allow it: below, sorting the points costs more than evaluating every rule."""
CELL_MIN_GROUP = 32
"""... unless the cells average fewer points than this."""
CELL_MAX_CACHED = 4096
"""Cells kept per system (each is small; past this they are rebuilt when needed)."""
STAIRCASE_COST = 8
"""Floats held per point and entry of a :class:`StaircasePlan` (for the chunk size)."""
SPARSE_MIN_POINTS = 512
"""Exact defuzzification groups the points by their active terms from this many points on."""
SPARSE_MIN_TERMS = 4
"""... for outputs with more contributions than this (fewer gain nothing)."""
SPARSE_MIN_GROUP = 16
"""... unless the groups average fewer points than this (then one dense pass is cheaper)."""
SPARSE_MAX_PLANS = 1024
"""Restricted plans kept per output (each is small; past this they are rebuilt when needed)."""


class MamdaniSystem:
    """A Mamdani fuzzy inference system.

    Parameters
    ----------
    inputs : sequence of InputVariable
        The input variables, in order.
    outputs : sequence of OutputVariable
        The output variables, in order.  All variable names must be distinct.
    rules : sequence of Rule, RuleTable or str
        :class:`~fuzzyslide.rules.Rule` objects, rule statements (``str``) and
        :class:`~fuzzyslide.rules.RuleTable` objects, in any mix.
    name : str, default ""
        Free text; keyword-only.
    description : str, default ""
        Free text; keyword-only.
    conjunction : str, default "minimum"
        T-norm for ``and`` (a registry key of :mod:`fuzzyslide.norms`);
        keyword-only.
    disjunction : str, default "maximum"
        S-norm for ``or``; keyword-only.
    implication : str, default "minimum"
        Any t-norm: ``minimum`` clips, ``product`` scales (these two integrate in
        closed form on piecewise-linear terms; others by adaptive quadrature);
        keyword-only.
    aggregation : str, default "maximum"
        Default aggregation of the outputs: any s-norm or ``sum``; keyword-only.
    defuzzifier : str, default "centroid"
        Default defuzzifier of the outputs (:mod:`fuzzyslide.defuzzify`);
        keyword-only.
    integration : str or Integration, default "exact"
        ``"exact"``, ``"linspace:N"`` or ``"midpoint:N"``; keyword-only.

    Raises
    ------
    BuildError
        Listing every problem: unknown variables, terms, hedges or operators in the
        rules (naming each rule), duplicate names, unsupported combinations, no
        inputs, outputs or rules, a variable without terms.

    Examples
    --------
    Two rules on partitions of [0, 1]; at ``x = 0.5`` both fire at 0.5 and the
    aggregated set is symmetric about 0.5, so its centroid is 0.5:

    >>> import numpy as np
    >>> from fuzzyslide import InputVariable, MamdaniSystem, OutputVariable, Triangle
    >>> terms = {"low": Triangle(-1, 0, 1), "high": Triangle(0, 1, 2)}
    >>> system = MamdaniSystem(
    ...     [InputVariable("x", 0, 1, terms)],
    ...     [OutputVariable("y", 0, 1, terms)],
    ...     ["if x is low then y is low", "if x is high then y is high"],
    ... )
    >>> system
    MamdaniSystem(name='', inputs=['x'], outputs=['y'], rules=2, integration='exact')
    >>> print(np.round(system.evaluate({"x": [0.0, 0.5, 1.0]})["y"], 6))
    [0.333333 0.5      0.666667]
    """

    def __init__(
        self,
        inputs: Sequence[InputVariable],
        outputs: Sequence[OutputVariable],
        rules: Sequence[Rule | RuleTable | str],
        *,
        name: str = "",
        description: str = "",
        conjunction: str = "minimum",
        disjunction: str = "maximum",
        implication: str = "minimum",
        aggregation: str = "maximum",
        defuzzifier: str = "centroid",
        integration: str | Integration = "exact",
    ) -> None:
        self.name = name
        self.description = description
        self._definition = tuple(rules)
        self.inputs: tuple[InputVariable, ...] = tuple(inputs)
        self.outputs: tuple[OutputVariable, ...] = tuple(outputs)
        problems: list[str] = []
        names = [v.name for v in (*self.inputs, *self.outputs)]
        for duplicate in sorted({n for n in names if names.count(n) > 1}):
            problems.append(f"variable name '{duplicate}' is used more than once")
        for role, given, cls in (("input", self.inputs, InputVariable), ("output", self.outputs, OutputVariable)):
            for variable in given:
                if not isinstance(variable, cls):
                    problems.append(f"{role} '{getattr(variable, 'name', variable)}' must be an {cls.__name__}")
                elif not variable.terms:  # it could not be fuzzified, nor a rule name a term of it
                    problems.append(f"{role} '{variable.name}' has no terms; a variable needs at least one")
        if not self.inputs:
            problems.append("a system needs at least one input variable")
        if not self.outputs:
            problems.append("a system needs at least one output variable")

        self.rule_tables: tuple[RuleTable, ...] = tuple(r for r in rules if isinstance(r, RuleTable))
        expanded: list[Rule] = []
        statements: list[Rule] = []
        for r in rules:
            if isinstance(r, RuleTable):
                expanded.extend(r.rules())
            elif isinstance(r, str):
                try:
                    statements.append(Rule.parse(r))
                    expanded.append(statements[-1])
                except FuzzySlideError as exc:
                    problems.append(str(exc))
            elif isinstance(r, Rule):
                statements.append(r)
                expanded.append(r)
            else:  # callers without type checking
                problems.append(  # type: ignore[unreachable]
                    f"a rule must be a Rule, a statement or a RuleTable, but got {type(r).__name__}"
                )
        if not expanded and all(isinstance(r, RuleTable) for r in rules):  # (a statement not parsed is reported)
            empty = " (every cell of its rule tables is empty)" if self.rule_tables else ""
            problems.append(f"a system needs at least one rule, but it has none{empty}")
        self.rules: tuple[Rule, ...] = tuple(expanded)
        """Every rule, tables expanded row by row, in the order given."""
        self.statements: tuple[Rule, ...] = tuple(statements)
        """The rules given one by one (not from a table)."""

        operators: dict[str, Operator] = {}
        for family, label, key in (
            ("t-norm", "conjunction", conjunction),
            ("s-norm", "disjunction", disjunction),
            ("implication", "implication", implication),
            ("aggregation", "aggregation", aggregation),
        ):
            try:
                operators[label] = lookup(family, key)
            except FuzzySlideError as exc:
                problems.append(f"{label}: {exc}")
        try:
            self._defuzzifier = lookup_defuzzifier(defuzzifier)
        except FuzzySlideError as exc:
            problems.append(f"defuzzifier: {exc}")
        try:
            self.integration = parse_integration(integration)
        except FuzzySlideError as exc:
            problems.append(str(exc))
        if problems:
            raise BuildError(problems)
        self.conjunction = operators["conjunction"]
        self.disjunction = operators["disjunction"]
        self.implication = operators["implication"]
        self.aggregation = operators["aggregation"]
        self._compile_antecedents(problems)
        self._compile_consequents(problems)
        if problems:
            raise BuildError(problems)
        self._input_names = self.input_names
        self._lows = np.array([v.low for v in self.inputs])
        self._highs = np.array([v.high for v in self.inputs])
        self._all_clip = all(v.out_of_range == "clip" for v in self.inputs)
        self._plans: dict[str, list[_OutputPlan]] = {}
        self._default_plans = self._plans[str(self.integration)] = self._plan_outputs(self.integration)
        self._cost = max(p.per_point_cost for p in self._default_plans)
        self._scalar = plan_scalar(self)
        sparse_rules = self._identity_order and not self._needs_atoms and self._and_rules.size > 0
        self._cells = CellIndex.build([[f for _, f in v.terms] for v in self.inputs]) if sparse_rules else None

    # ------------------------------------------------------------------ compilation

    @property
    def input_names(self) -> tuple[str, ...]:
        """Names of the inputs, in order."""
        return tuple(v.name for v in self.inputs)

    @property
    def output_names(self) -> tuple[str, ...]:
        """Names of the outputs, in order."""
        return tuple(v.name for v in self.outputs)

    @property
    def input_ranges(self) -> tuple[tuple[float, float], ...]:
        """``(low, high)`` of each input's universe, in order (see :class:`~fuzzyslide.maps.FuzzyMap`)."""
        return tuple((float(v.low), float(v.high)) for v in self.inputs)

    def point_function(self, output: str | None = None) -> Callable[..., float]:
        """``f(x1, ..., xn) -> float``: one output at one point, in plain floats.

        The one-point path of :meth:`evaluate` without its dictionaries and 0-d arrays: the
        same arithmetic, so the same value to the last bit.  A system outside the one-point
        path's common case gets a function that calls :meth:`evaluate`.

        Parameters
        ----------
        output : str, optional
            The output to compute; the only output if omitted.

        Returns
        -------
        callable
            One float per input, in :attr:`input_names` order, to the output as a float.

        Raises
        ------
        EvaluationError
            If ``output`` is not an output of the system, or is omitted for a system with
            several outputs.

        Examples
        --------
        >>> from fuzzyslide import InputVariable, MamdaniSystem, OutputVariable, Triangle
        >>> terms = {"low": Triangle(-1, 0, 1), "high": Triangle(0, 1, 2)}
        >>> system = MamdaniSystem(
        ...     [InputVariable("x", 0, 1, terms)],
        ...     [OutputVariable("y", 0, 1, terms)],
        ...     ["if x is low then y is low", "if x is high then y is high"],
        ... )
        >>> f = system.point_function("y")
        >>> f(0.5), f(0.5) == float(system.evaluate({"x": 0.5})["y"])
        (0.5, True)
        """
        name = _chosen_output(self.output_names, output)
        plan = self._scalar
        names = self._input_names
        if plan is not None:
            evaluate = plan.evaluate
            if len(names) == 2:
                return lambda a, b: evaluate([a, b])[name]
            return lambda *point: evaluate(list(point))[name]

        def through_evaluate(*point: float) -> float:
            return float(self.evaluate(dict(zip(names, point, strict=True)))[name])

        return through_evaluate

    @property
    def settings(self) -> dict[str, str]:
        """The operator and defuzzification settings, by role."""
        return {
            "conjunction": self.conjunction.key,
            "disjunction": self.disjunction.key,
            "implication": self.implication.key,
            "aggregation": self.aggregation.key,
            "defuzzifier": self._defuzzifier.key,
            "integration": str(self.integration),
        }

    def _describe(self, index: int) -> str:
        return f"rule {index + 1} ('{self.rules[index]}')"

    def _compile_antecedents(self, problems: list[str]) -> None:
        input_index = {v.name: i for i, v in enumerate(self.inputs)}
        output_names = {v.name for v in self.outputs}
        columns: list[tuple[int, int]] = []
        offset = {}
        for i, v in enumerate(self.inputs):
            offset[v.name] = len(columns)
            columns.extend((i, t) for t in range(len(v.terms)))
        self._input_terms = _StackedMembership([self.inputs[i].terms[t][1] for i, t in columns])
        self._input_sources = np.array([i for i, _ in columns], dtype=np.intp)
        self._n_columns = len(columns)

        atoms: dict[tuple[int, tuple[str, ...]], int] = {}
        seen: dict[tuple[str, str, tuple[str, ...]], int] = {}  # the atom of each valid proposition

        def atom(rule_index: int, p: Proposition) -> int:
            name = (p.variable, p.term, p.hedges)
            known = seen.get(name)
            if known is not None:
                return known
            if p.variable not in input_index:
                where = "an output variable" if p.variable in output_names else "not a variable of this system"
                problems.append(
                    f"{self._describe(rule_index)}: '{p.variable}' in the condition is {where}; "
                    f"inputs are: {', '.join(input_index)}"
                )
                return 0
            variable = self.inputs[input_index[p.variable]]
            if p.term not in variable.term_names:
                problems.append(
                    f"{self._describe(rule_index)}: variable '{p.variable}' has no term '{p.term}'; "
                    f"its terms are: {', '.join(variable.term_names)}"
                )
                return 0
            for hedge in p.hedges:
                if hedge not in HEDGES:
                    problems.append(
                        f"{self._describe(rule_index)}: unknown hedge '{hedge}'; expected one of: {', '.join(HEDGES)}"
                    )
                    return 0
            key = (offset[p.variable] + variable.index(p.term), p.hedges)
            seen[name] = atoms.setdefault(key, len(atoms))
            return seen[name]

        flat_and: list[tuple[int, list[int]]] = []
        flat_or: list[tuple[int, list[int]]] = []
        trees: list[tuple[int, Expression]] = []
        for r, rule in enumerate(self.rules):
            a = rule.antecedent
            if isinstance(a, Proposition):
                flat_and.append((r, [atom(r, a)]))
            elif isinstance(a, Connective) and all(isinstance(o, Proposition) for o in a.operands):
                target = flat_and if a.operator == "and" else flat_or
                target.append((r, [atom(r, o) for o in a.operands]))  # type: ignore[arg-type]
            else:
                self._register_tree_atoms(r, a, atom)
                trees.append((r, a))
        self._atom_keys = list(atoms)
        self._atom_index = atoms
        self._needs_atoms = any(h for _, h in atoms)
        n_atoms = len(atoms) if self._needs_atoms else self._n_columns
        self._one, self._zero = n_atoms, n_atoms + 1

        def pack(group: list[tuple[int, list[int]]], pad: int) -> tuple[IntArray, IntArray]:
            if not group or problems:  # with problems the build fails: their placeholder atoms may not exist
                return np.zeros(0, dtype=np.intp), np.zeros((0, 0), dtype=np.intp)
            arity = max(len(ix) for _, ix in group)
            # Atom ids, padded with one past the last; then their columns (the pad's is ``pad``).
            blank = len(atoms)
            ids = np.array([ix + [blank] * (arity - len(ix)) for _, ix in group], dtype=np.intp)
            lookup = np.array([*(self._atom_column(i) for i in range(blank)), pad], dtype=np.intp)
            return np.array([r for r, _ in group], dtype=np.intp), lookup[ids]

        and_rules, and_atoms = pack(flat_and, self._one)
        or_rules, or_atoms = pack(flat_or, self._zero)
        self._trees = trees
        self._pads = bool((and_atoms == self._one).any() or (or_atoms == self._zero).any())
        # Stored transposed and contiguous: one index array per operand position.
        self._and_rules, self._and_atoms = and_rules, np.ascontiguousarray(and_atoms.T)
        self._or_rules, self._or_atoms = or_rules, np.ascontiguousarray(or_atoms.T)
        self._identity_order = not flat_or and not trees and np.array_equal(self._and_rules, np.arange(len(self.rules)))

    def _atom_column(self, atom_id: int) -> int:
        return atom_id if self._needs_atoms else self._atom_keys[atom_id][0]

    def _register_tree_atoms(self, r: int, expression: Expression, atom: Any) -> None:
        if isinstance(expression, Proposition):
            atom(r, expression)
        elif isinstance(expression, Negation):
            self._register_tree_atoms(r, expression.operand, atom)
        else:
            for operand in expression.operands:
                self._register_tree_atoms(r, operand, atom)

    def _compile_consequents(self, problems: list[str]) -> None:
        output_index = {v.name: i for i, v in enumerate(self.outputs)}
        per_output: list[list[tuple[int, int, float]]] = [[] for _ in self.outputs]
        seen: dict[tuple[str, str, tuple[str, ...]], tuple[int, int]] = {}  # (output, term) of each valid one
        for r, rule in enumerate(self.rules):
            for c in rule.consequents:
                known = seen.get((c.variable, c.term, c.hedges))
                if known is not None:
                    per_output[known[0]].append((r, known[1], rule.weight))
                    continue
                if c.variable not in output_index:
                    problems.append(
                        f"{self._describe(r)}: '{c.variable}' after 'then' is not an output variable; "
                        f"outputs are: {', '.join(output_index)}"
                    )
                    continue
                variable = self.outputs[output_index[c.variable]]
                if c.term not in variable.term_names:
                    problems.append(
                        f"{self._describe(r)}: variable '{c.variable}' has no term '{c.term}'; "
                        f"its terms are: {', '.join(variable.term_names)}"
                    )
                    continue
                if c.hedges:
                    problems.append(f"{self._describe(r)}: hedges on a consequent ('{c}') are not supported")
                    continue
                known = seen[c.variable, c.term, c.hedges] = (output_index[c.variable], variable.index(c.term))
                per_output[known[0]].append((r, known[1], rule.weight))
        self._consequents = per_output

    def _plan_outputs(self, integration: Integration) -> list[_OutputPlan]:
        problems: list[str] = []
        plans = []
        for variable, consequents in zip(self.outputs, self._consequents, strict=True):
            try:
                plans.append(self._plan_output(variable, consequents, integration))
            except BuildError as exc:
                problems.extend(exc.problems)
        if problems:
            raise BuildError(problems)
        return plans

    def _plan_output(
        self,
        variable: OutputVariable,
        consequents: list[tuple[int, int, float]],
        integration: Integration,
    ) -> _OutputPlan:
        try:
            defuzzifier = lookup_defuzzifier(variable.defuzzifier) if variable.defuzzifier else self._defuzzifier
            aggregation = lookup("aggregation", variable.aggregation) if variable.aggregation else self.aggregation
        except FuzzySlideError as exc:
            raise BuildError(f"output '{variable.name}': {exc}") from None
        rule_idx = np.array([r for r, _, _ in consequents], dtype=np.intp)
        term_idx = np.array([t for _, t, _ in consequents], dtype=np.intp)
        weights = np.array([w for _, _, w in consequents])
        used = sorted(set(term_idx.tolist()))
        position = {t: k for k, t in enumerate(used)}
        used_functions = [variable.terms[t][1] for t in used]
        merge_starts = None
        if aggregation.key == "maximum" and consequents:
            # Max aggregation of clipped (or scaled) copies of one term is that term clipped at
            # the largest activation, so the consequents of a term merge into one contribution.
            order = np.argsort(term_idx, kind="stable")
            rule_idx, term_idx, weights = rule_idx[order], term_idx[order], weights[order]
            merge_starts = np.flatnonzero(np.r_[True, term_idx[1:] != term_idx[:-1]])
            contribution_terms = np.arange(len(used), dtype=np.intp)
        else:
            contribution_terms = np.array([position[t] for t in term_idx.tolist()], dtype=np.intp)
        plan = _OutputPlan(
            consequents=list(consequents),
            variable=variable,
            defuzzifier=defuzzifier,
            integration=integration,
            implication=self.implication,
            aggregation=aggregation,
            consequent_rule=rule_idx,
            consequent_term=term_idx,
            consequent_weight=None if np.all(weights == 1.0) else weights,
            merge_starts=merge_starts,
            contribution_terms=contribution_terms,
            terms=_StackedMembership(used_functions, axis=-2),
            smooth_functions=list(used_functions),
            centers=np.array([variable.terms[t][1].core_center() for t in term_idx.tolist()]),
        )
        where = f"output '{variable.name}'"
        n_contrib = max(1, contribution_terms.size)
        if not defuzzifier.integrates or not consequents:
            plan.per_point_cost = n_contrib
            return plan
        singletons = [variable.terms[t][0] for t in used if isinstance(variable.terms[t][1], Singleton)]
        if singletons:
            raise BuildError(
                f"{where}: singleton terms {singletons} have no area, so '{defuzzifier.key}' is undefined; "
                "use defuzzifier='weighted_average'"
            )
        if integration.kind != "exact":
            plan.nodes = integration.nodes(variable.low, variable.high)
            degrees = plan.terms(plan.nodes[None, None, :])[0]
            plan.node_degrees = degrees[contribution_terms][None, :, :]
            plan.per_point_cost = plan.nodes.size * n_contrib
            return plan
        piecewise = all(f.is_piecewise_linear for f in used_functions)
        if piecewise and self.implication.key in _EXACT_IMPLICATIONS and aggregation.key in _EXACT_AGGREGATIONS:
            segments = {}
            vertices = {}
            for k, f in enumerate(used_functions):
                xs, ys = f.vertices()
                segments[k] = term_segments(xs, ys, variable.low, variable.high, k)
                vertices[k] = (xs, ys)
            plan.exact = plan_exact(
                contribution_terms.tolist(),
                segments,
                vertices,
                variable.low,
                variable.high,
                implication=self.implication.key,
                aggregation=aggregation.key,
            )
            if plan.exact.degree > 1 and not defuzzifier.supports_polynomial:
                raise BuildError(
                    f"{where}: exact '{defuzzifier.key}' is not available with '{aggregation.key}' "
                    "aggregation; use a sampled integration such as 'midpoint:1000'"
                )
            if self.implication.key == "minimum" and aggregation.key == "maximum" and defuzzifier.key == "centroid":
                # The common case has a sort-free closed form (see StaircasePlan).
                plan.staircase = plan_staircase(contribution_terms.tolist(), segments, plan.exact.fixed)
                plan.per_point_cost = STAIRCASE_COST * plan.staircase.entries
                return plan
            breaks = plan.exact.fixed.size + plan.exact.level_contribution.size + plan.exact.cross_contribution[0].size
            plan.per_point_cost = (
                breaks * (plan.exact.gauss_nodes.size if plan.exact.jumps or plan.exact.degree > 1 else 1) * n_contrib
            )
            return plan
        if not defuzzifier.supports_adaptive:
            raise BuildError(
                f"{where}: exact '{defuzzifier.key}' needs piecewise-linear output terms with min or product "
                "implication and max, sum or probabilistic_sum aggregation; "
                "use a sampled integration such as 'midpoint:1000'"
            )
        plan.smooth = plan_smooth(
            contribution_terms.tolist(),
            list(used_functions),
            [f.characteristic_points() for f in used_functions],
            variable.low,
            variable.high,
            aggregation=aggregation.key,
        )
        plan.per_point_cost = (plan.smooth.fixed.size + plan.smooth.pair_piece.size) * 64 * n_contrib
        return plan

    # ------------------------------------------------------------------ evaluation

    def _input_matrix(self, inputs: Mapping[str, ArrayLike] | ArrayLike) -> tuple[FloatArray, tuple[int, ...]]:
        names = self._input_names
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

    def _plans_for(self, integration: str | Integration | None) -> list[_OutputPlan]:
        if integration is None:
            return self._default_plans
        scheme = parse_integration(integration)
        key = str(scheme)
        if key not in self._plans:
            self._plans[key] = self._plan_outputs(scheme)
        return self._plans[key]

    def _fire(self, x: FloatArray) -> FloatArray:
        mu = self._input_terms(x.take(self._input_sources, axis=1))
        if self._needs_atoms:
            columns = []
            for column, hedges in self._atom_keys:
                value = mu[:, column]
                for hedge in reversed(hedges):
                    value = HEDGES[hedge](value)
                columns.append(value)
            atoms = np.stack(columns, axis=1)
        else:
            atoms = mu
        if self._pads or self._trees:
            n = atoms.shape[0]
            atoms = np.concatenate([atoms, np.ones((n, 1)), np.zeros((n, 1))], axis=1)
        results = []
        for rules, matrix, op in (
            (self._and_rules, self._and_atoms, self.conjunction),
            (self._or_rules, self._or_atoms, self.disjunction),
        ):
            if not rules.size:
                continue
            value = atoms.take(matrix[0], axis=1)
            for column in matrix[1:]:
                value = op.function(value, atoms.take(column, axis=1))
            results.append((rules, value))
        if self._identity_order:
            return results[0][1]
        firing = np.empty((x.shape[0], len(self.rules)))
        for rules, value in results:
            firing[:, rules] = value
        for r, expression in self._trees:
            firing[:, r] = self._tree(expression, atoms)
        return firing

    def _tree(self, expression: Expression, atoms: FloatArray) -> FloatArray:
        if isinstance(expression, Proposition):
            key = (self._proposition_column(expression), expression.hedges)
            return atoms[:, self._atom_column(self._atom_index[key])]
        if isinstance(expression, Negation):
            return 1.0 - self._tree(expression.operand, atoms)
        op = self.conjunction if expression.operator == "and" else self.disjunction
        values = [self._tree(o, atoms) for o in expression.operands]
        result = values[0]
        for v in values[1:]:
            result = op.function(result, v)
        return result

    def _proposition_column(self, p: Proposition) -> int:
        column = 0
        for v in self.inputs:
            if v.name == p.variable:
                return column + v.index(p.term)
            column += len(v.terms)
        raise AssertionError("unreachable: propositions are checked at build time")  # pragma: no cover

    def _defuzzify(self, plan: _OutputPlan, firing: FloatArray, details: bool) -> tuple[FloatArray, FloatArray | None]:
        """Crisp values (n,) and, with ``details``, the consequent activations (n, Q)."""
        n = firing.shape[0]
        variable = plan.variable
        if not plan.consequent_rule.size:
            return np.full(n, variable.default), np.zeros((n, 0))
        act = firing.take(plan.consequent_rule, axis=1)
        if plan.consequent_weight is not None:
            act *= plan.consequent_weight
        if plan.merge_starts is not None:
            levels = np.maximum.reduceat(act, plan.merge_starts, axis=1)
        else:
            levels = act
        defuzzifier = plan.defuzzifier
        if not defuzzifier.integrates:
            value = WeightedAverage.from_activations(act, plan.centers)
        elif plan.exact is not None:
            value = self._exact(plan, firing, levels)
        elif plan.nodes is not None and plan.node_degrees is not None:
            # Sampled: the term degrees at the fixed nodes were computed when the plan was made.
            implied = plan.implication.function(levels[:, :, None], plan.node_degrees)
            y = plan.aggregation.reduce(implied, axis=1)
            value = defuzzifier.sampled(plan.nodes, y, plan.integration.kind)
        else:
            assert plan.smooth is not None
            breaks = smooth_breaks(plan.smooth, levels, plan.smooth_functions)
            pieces: AdaptivePieces = integrate_adaptive(levels, plan.function, breaks, variable.low, variable.high)
            value = defuzzifier.adaptive(pieces)
        # Defuzzifiers give NaN for an empty set; where no rule fired the set is empty.
        if not math.isnan(variable.default):
            value = np.where(np.isnan(value), variable.default, value)
        return value, (act if details else None)

    def _exact(self, plan: _OutputPlan, firing: FloatArray, levels: FloatArray) -> FloatArray:
        """Exact defuzzification; many points with few active terms each go by groups.

        Under max aggregation a contribution at level 0 adds nothing, so the points whose active
        contributions are the same subset can be integrated with a plan of that subset alone:
        far fewer breakpoints (a partition activates two or three of its terms).
        """
        n, width = levels.shape
        if plan.merge_starts is None or n < SPARSE_MIN_POINTS or not SPARSE_MIN_TERMS < width <= 62:
            return self._integrate_exact(plan, levels)
        signature = (levels > 0.0) @ (np.int64(1) << np.arange(width, dtype=np.int64))
        groups, inverse, counts = np.unique(signature, return_inverse=True, return_counts=True)
        if groups.size > n // SPARSE_MIN_GROUP:  # too scattered: one dense pass is cheaper
            return self._integrate_exact(plan, levels)
        value = np.full(n, math.nan)
        order = np.argsort(inverse, kind="stable")
        ends = np.cumsum(counts)
        for mask, stop, count in zip(groups.tolist(), ends.tolist(), counts.tolist(), strict=True):
            if mask == 0:  # no rule fired: the caller puts the default there
                continue
            rows = order[stop - count : stop]
            # The subset's contributions are its terms in increasing order, as the parent's are.
            columns = [k for k in range(width) if mask >> k & 1]
            sub_levels = levels[np.ix_(rows, np.array(columns, dtype=np.intp))]
            value[rows] = self._integrate_exact(self._subplan(plan, mask), sub_levels)
        return value

    def _subplan(self, plan: _OutputPlan, mask: int) -> _OutputPlan:
        """The plan of ``plan``'s contributions in the bit mask (max aggregation), cached."""
        sub = plan.subplans.get(mask)
        if sub is None:
            assert plan.merge_starts is not None  # contributions are terms only under max aggregation
            terms = plan.consequent_term[plan.merge_starts]
            if not plan.positions_of_term:
                for k, (_, term, _) in enumerate(plan.consequents):
                    plan.positions_of_term.setdefault(term, []).append(k)
            # The consequents of the chosen terms, in their order (a subset of a big table's).
            chosen: list[int] = []
            bits = mask
            while bits:
                low = bits & -bits
                chosen += plan.positions_of_term.get(int(terms[low.bit_length() - 1]), [])
                bits ^= low
            consequents = [plan.consequents[k] for k in sorted(chosen)]
            sub = self._plan_output(plan.variable, consequents, plan.integration)
            if len(plan.subplans) < SPARSE_MAX_PLANS:
                plan.subplans[mask] = sub
        return sub

    def _cell(self, code: int) -> Cell:
        """The rules and output terms that can be active in one cell (see :mod:`.cells`), cached."""
        assert self._cells is not None
        cell = self._cells.cache.get(code)
        if cell is not None:
            return cell
        active = np.r_[self._cells.active_columns(code, self._n_columns), True, False]  # + the pads' 1 and 0
        rules = np.flatnonzero(active[self._and_atoms].all(axis=0))
        outputs = []
        for plan in self._default_plans:  # the consequents are the same under every integration
            selected = np.flatnonzero(np.isin(plan.consequent_rule, rules))
            terms = plan.consequent_term[selected]
            starts = np.flatnonzero(np.r_[True, terms[1:] != terms[:-1]]) if terms.size else selected
            mask = 0
            if terms.size and plan.merge_starts is not None:
                contributions = np.searchsorted(plan.consequent_term[plan.merge_starts], terms[starts])
                mask = sum(1 << int(c) for c in contributions)
            weights = None if plan.consequent_weight is None else plan.consequent_weight[selected]
            outputs.append((mask, np.searchsorted(rules, plan.consequent_rule[selected]), starts, weights))
        cell = Cell(rules, self._and_atoms[:, rules], outputs)
        if len(self._cells.cache) < CELL_MAX_CACHED:
            self._cells.cache[code] = cell
        return cell

    def _by_cells(self, x: FloatArray, plans: list[_OutputPlan]) -> dict[str, FloatArray] | None:
        """Crisp outputs (n,) of clipped inputs ``x`` (n, n_inputs), grouped by input cell; None
        if the points are too scattered over the cells for groups to pay."""
        assert self._cells is not None
        n = x.shape[0]
        codes = self._cells.locate(x)
        order = np.argsort(codes, kind="stable")
        ordered = codes[order]
        starts = np.flatnonzero(np.r_[True, ordered[1:] != ordered[:-1]])
        if starts.size * CELL_MIN_GROUP > n:
            return None
        stops = np.r_[starts[1:], n]
        out = {p.variable.name: np.full(n, math.nan) for p in plans}
        for code, start, stop in zip(ordered[starts].tolist(), starts.tolist(), stops.tolist(), strict=True):
            cell = self._cell(code)
            if not cell.rules.size:
                continue  # no rule can fire: the default
            cost = self._n_columns + cell.rules.size
            for plan, (mask, _, _, _) in zip(plans, cell.outputs, strict=True):
                cost += self._subplan(plan, mask).per_point_cost if mask else 0
            step = max(1, MEMORY_BUDGET // cost)
            group = order[start:stop]
            for first in range(0, group.size, step):
                rows = group[first : first + step]
                mu = self._input_terms(x[rows].take(self._input_sources, axis=1))
                if self._pads:
                    mu = np.concatenate([mu, np.ones((rows.size, 1)), np.zeros((rows.size, 1))], axis=1)
                firing = mu.take(cell.atoms[0], axis=1)
                for column in cell.atoms[1:]:
                    firing = self.conjunction.function(firing, mu.take(column, axis=1))
                for plan, (mask, positions, term_starts, weights) in zip(plans, cell.outputs, strict=True):
                    if not mask:
                        continue
                    act = firing.take(positions, axis=1)
                    if weights is not None:
                        act *= weights
                    levels = np.maximum.reduceat(act, term_starts, axis=1) if term_starts.size < act.shape[1] else act
                    out[plan.variable.name][rows] = self._integrate_exact(self._subplan(plan, mask), levels)
        for plan in plans:
            default = plan.variable.default
            if not math.isnan(default):
                value = out[plan.variable.name]
                value[np.isnan(value)] = default
        return out

    @staticmethod
    def _integrate_exact(plan: _OutputPlan, levels: FloatArray) -> FloatArray:
        """The exact defuzzified values (n,) at the levels (n, C) of an exact plan's contributions."""
        if plan.staircase is not None:
            area, moment = staircase_totals(plan.staircase, levels)
            empty = area <= 0.0
            area[empty] = np.nan
            moment /= area
            return moment
        assert plan.exact is not None  # only exact plans come here
        return plan.defuzzifier.exact(integrate_exact(plan.exact, levels, plan.function))

    @staticmethod
    def _term_activation(plan: _OutputPlan, act: FloatArray) -> FloatArray:
        n_terms = len(plan.variable.terms)
        out = np.zeros((act.shape[0], n_terms))
        if act.shape[1]:
            np.maximum.at(out.T, plan.consequent_term, act.T)
        return out

    def inference(
        self, inputs: Mapping[str, ArrayLike] | ArrayLike, *, integration: str | None = None
    ) -> InferenceResult:
        """Evaluate and return outputs, firing strengths, term activations and no-fire masks.

        Parameters
        ----------
        inputs : mapping of str to array_like, or array_like
            Mapping input name -> scalar or array (broadcast together to shape ``S``), an
            array of shape ``(N, n_inputs)`` (``S = (N,)``), or one point of shape
            ``(n_inputs,)`` (``S = ()``).
        integration : str, optional
            Override the system's integration scheme for this call; keyword-only.

        Returns
        -------
        InferenceResult
            Outputs of shape ``S``, firing strengths ``S + (n_rules,)``, term
            activations ``S + (n_terms,)`` and no-fire masks ``S``.

        Raises
        ------
        EvaluationError
            As :meth:`evaluate`.

        Examples
        --------
        >>> from fuzzyslide import InputVariable, MamdaniSystem, OutputVariable, Triangle
        >>> terms = {"low": Triangle(-1, 0, 1), "high": Triangle(0, 1, 2)}
        >>> system = MamdaniSystem(
        ...     [InputVariable("x", 0, 1, terms)],
        ...     [OutputVariable("y", 0, 1, terms)],
        ...     ["if x is low then y is low", "if x is high then y is high"],
        ... )
        >>> system.inference({"x": 0.25}).firing.tolist()
        [0.75, 0.25]
        """
        return self._run(inputs, integration, details=True)  # type: ignore[return-value]

    def evaluate(
        self, inputs: Mapping[str, ArrayLike] | ArrayLike, *, integration: str | None = None
    ) -> dict[str, FloatArray]:
        """Crisp outputs for many input points at once.

        Parameters
        ----------
        inputs : mapping of str to array_like, or array_like
            Mapping input name -> scalar or array (broadcast together to shape ``S``), an
            array of shape ``(N, n_inputs)`` (``S = (N,)``), or one point of shape
            ``(n_inputs,)`` (``S = ()``).
        integration : str, optional
            Override the system's integration scheme for this call; keyword-only.

        Returns
        -------
        dict of str to ndarray of shape S
            One entry per output.  NaN where an input is NaN; the output's ``default``
            where no rule fired.

        Raises
        ------
        EvaluationError
            Wrong input names or shapes, a value out of range for an input whose
            policy is ``raise``, or values that are not real numbers: complex numbers
            (even with a zero imaginary part), ``None``, strings, booleans and masked
            values are refused, naming the input, not converted (NaN is a real number:
            NaN in gives NaN out).

        Examples
        --------
        >>> import numpy as np
        >>> from fuzzyslide import InputVariable, MamdaniSystem, OutputVariable, Triangle
        >>> terms = {"low": Triangle(-1, 0, 1), "high": Triangle(0, 1, 2)}
        >>> system = MamdaniSystem(
        ...     [InputVariable("x", 0, 1, terms)],
        ...     [OutputVariable("y", 0, 1, terms)],
        ...     ["if x is low then y is low", "if x is high then y is high"],
        ... )
        >>> float(system.evaluate({"x": 0.5})["y"])
        0.5
        >>> system.evaluate(np.array([[0.5], [np.nan]]))["y"].tolist()
        [0.5, nan]
        >>> system.evaluate({"x": [0.0, 1.0]}, integration="linspace:101")["y"].round(2).tolist()
        [0.33, 0.67]
        """
        return self._run(inputs, integration, details=False)  # type: ignore[return-value]

    def _run(
        self, inputs: Mapping[str, ArrayLike] | ArrayLike, integration: str | None, *, details: bool
    ) -> dict[str, FloatArray] | InferenceResult:
        if self._scalar is not None and not details and integration is None and type(inputs) is dict:
            point = [inputs.get(n) for n in self._input_names]
            if len(inputs) == len(point) and all(type(v) is float for v in point):
                return {k: np.asarray(v) for k, v in self._scalar.evaluate(point).items()}  # type: ignore[arg-type]
        plans = self._plans_for(integration)
        raw, shape = self._input_matrix(inputs)
        if self._all_clip:
            x = np.maximum(raw, self._lows)
            np.minimum(x, self._highs, out=x)
        else:
            x = np.stack([v.prepare(raw[:, i]) for i, v in enumerate(self.inputs)], axis=1)
        with np.errstate(over="ignore", invalid="ignore"):  # huge inputs (out_of_range "none") sum to ±inf or NaN
            has_nan = math.isnan(float(x.sum()))  # (a false alarm only costs the check below)
        nan_rows = np.isnan(x).any(axis=1) if has_nan else None
        if has_nan:
            x = np.where(np.isnan(x), self._lows, x)
        n = x.shape[0]
        if (
            not details
            and self._cells is not None
            and n >= CELL_MIN_POINTS
            and all(p.exact is not None and p.merge_starts is not None for p in plans)
        ):
            by_cells = self._by_cells(x, plans)
            if by_cells is not None:
                for name, value in by_cells.items():
                    if nan_rows is not None:
                        value[nan_rows] = math.nan
                    by_cells[name] = value.reshape(shape)
                return by_cells
        cost = self._cost if plans is self._default_plans else max(p.per_point_cost for p in plans)
        chunk = max(1, MEMORY_BUDGET // max(cost, 1))
        if n <= chunk and not details and nan_rows is None:
            # One chunk: no preallocation and copying.
            firing = self._fire(x)
            return {p.variable.name: self._defuzzify(p, firing, False)[0].reshape(shape) for p in plans}
        outputs = {p.variable.name: np.empty(n) for p in plans}
        activation = {p.variable.name: np.zeros((n, len(p.variable.terms))) for p in plans} if details else {}
        no_fire = {p.variable.name: np.ones(n, dtype=bool) for p in plans} if details else {}
        firing_all = np.empty((n, len(self.rules))) if details else None
        for start in range(0, n, chunk):
            stop = min(n, start + chunk)
            firing = self._fire(x[start:stop])
            if firing_all is not None:
                firing_all[start:stop] = firing
            for p in plans:
                value, act = self._defuzzify(p, firing, details)
                name = p.variable.name
                outputs[name][start:stop] = value
                if act is not None:
                    terms = self._term_activation(p, act)
                    activation[name][start:stop] = terms
                    no_fire[name][start:stop] = ~(terms > 0.0).any(axis=1)
        for name in outputs:
            if nan_rows is not None:
                outputs[name][nan_rows] = math.nan
            outputs[name] = outputs[name].reshape(shape)
        if not details:
            return outputs
        assert firing_all is not None
        if nan_rows is not None:
            # A NaN input has no firing strengths; it is not a "no rule fired" point either.
            firing_all[nan_rows] = math.nan
            for name in activation:
                activation[name][nan_rows] = math.nan
                no_fire[name][nan_rows] = False
        return InferenceResult(
            outputs=outputs,
            firing=firing_all.reshape((*shape, len(self.rules))),
            activation={k: v.reshape((*shape, v.shape[1])) for k, v in activation.items()},
            no_fire={k: v.reshape(shape) for k, v in no_fire.items()},
        )

    def __reduce__(self) -> tuple[Any, ...]:
        """Pickled by definition and rebuilt (recompiled) on loading, e.g. in another process."""
        options = {"name": self.name, "description": self.description, **self.settings}
        return (_rebuild, (self.inputs, self.outputs, self._definition, options))

    def __repr__(self) -> str:
        return (
            f"MamdaniSystem(name={self.name!r}, inputs={list(self.input_names)}, "
            f"outputs={list(self.output_names)}, rules={len(self.rules)}, "
            f"integration='{self.integration}')"
        )


def _chosen_output(names: tuple[str, ...], output: str | None) -> str:
    """``output`` checked against ``names``, or the only output if it is None."""
    if output is None:
        if len(names) != 1:
            raise EvaluationError(f"the map has {len(names)} outputs ({', '.join(names)}): name the one to compute")
        return names[0]
    if output not in names:
        raise EvaluationError(f"'{output}' is not an output of the map; its outputs are {', '.join(names)}")
    return output


def _rebuild(
    inputs: Sequence[InputVariable],
    outputs: Sequence[OutputVariable],
    rules: Sequence[Rule | RuleTable | str],
    options: dict[str, Any],
) -> MamdaniSystem:
    """Unpickle a :class:`MamdaniSystem` (see its ``__reduce__``)."""
    return MamdaniSystem(inputs, outputs, rules, **options)
