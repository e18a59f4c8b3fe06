"""The parameter vector of a fit and the terms it stands for: bounds, order and symmetry by construction.

Each tuned variable has a :class:`_Layout`: the names, start values and box bounds of its
parameters and the decoding of a parameter vector into its terms.  A term's location is a
stick-breaking fraction ``t`` in [0, 1] of the room between its anchor (the previous term in its
chain, or the start of the region) and an end of the range, so that any vector within the bounds
gives peaks in range and, with ``keep_order``, in order; with ``keep_symmetry`` only the upper half
of the terms are parameters and the lower half are their mirror images (the module docstring of
:mod:`fuzzyslide.tune` has the details).  Widths are in spans, bounded by ``min_width`` and
:data:`MAX_WIDTH`.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from .._typing import FloatArray
from ..errors import ParameterError
from ..membership import MembershipFunction
from ..variable import LinguisticVariable
from .shapes import _SHAPES, _shape_of

__all__ = ["MAX_WIDTH"]

MAX_WIDTH = 2.0
"""Largest width of a term side (a Gaussian's sigma), in spans of its variable (or the starting width, if larger).

Two spans, not one: a partition's terms often start one span wide, and an optimum exactly on a
bound converges slowly under ``trf``'s interior scaling."""


@dataclass
class _Layout:
    """The parameters of one variable's terms: their names, start values, bounds, and the decoding."""

    variable: LinguisticVariable
    role: str
    symmetric: bool
    ordered: bool
    names: list[str] = field(default_factory=list)
    start: list[float] = field(default_factory=list)
    lower: list[float] = field(default_factory=list)
    upper: list[float] = field(default_factory=list)
    offset: int = 0
    free: list[int] = field(default_factory=list)
    """Term indices whose location and shape are parameters, in term order."""
    position_index: dict[int, int] = field(default_factory=dict)
    shape_index: dict[int, list[int]] = field(default_factory=dict)
    middle: int | None = None

    @property
    def size(self) -> int:
        return len(self.names)

    @property
    def span(self) -> float:
        return self.variable.high - self.variable.low

    @property
    def centre(self) -> float:
        return 0.5 * (self.variable.low + self.variable.high)

    @property
    def region_start(self) -> float:
        """Where the chains of locations start: the range's low end, or its centre when mirrored and ordered."""
        return self.centre if self.symmetric and self.ordered else self.variable.low

    def chains(self) -> list[tuple[int, int | None, int]]:
        """``(term, anchor, direction)`` of each free term, in the order the locations are decoded.

        A term without an anchor is placed in ``[region_start, high]``; one with an anchor between
        the anchor's location and ``high`` (direction +1) or ``low`` (direction -1).  Ordered,
        without symmetry, the chains start at the middle term and run out to both ends, so that the
        end terms (often at the ends of the range, on a bound) close their chains.
        """
        if not self.ordered:
            return [(k, None, 1) for k in self.free]
        if self.symmetric:
            return [(k, self.free[i - 1] if i else None, 1) for i, k in enumerate(self.free)]
        n = len(self.free)
        root = n // 2
        plan: list[tuple[int, int | None, int]] = [(root, None, 1)]
        plan += [(k, k - 1, 1) for k in range(root + 1, n)]
        plan += [(k, k + 1, -1) for k in range(root - 1, -1, -1)]
        return plan

    def place(self, t: float, base: float | None, direction: int) -> float:
        """The location at fraction ``t`` of the room from ``base`` (None: ``region_start``) towards an end."""
        low, high = self.variable.low, self.variable.high
        if base is None:
            base = self.region_start
        if direction > 0:
            return min(base + t * (high - base), high)
        return max(base - t * (base - low), low)

    def fraction(self, location: float, base: float | None, direction: int) -> float:
        """The inverse of :meth:`place`: ``t`` in [0, 1] (0 when there is no room)."""
        low, high = self.variable.low, self.variable.high
        if base is None:
            base = self.region_start
        room = high - base if direction > 0 else base - low
        if room <= 0:
            return 0.0
        return min(max((location - base if direction > 0 else base - location) / room, 0.0), 1.0)

    def add(self, name: str, value: float, low: float, high: float) -> int:
        self.names.append(name)
        self.start.append(value)
        self.lower.append(low)
        self.upper.append(high)
        return len(self.names) - 1

    def decode(self, theta: FloatArray) -> tuple[tuple[str, MembershipFunction], ...]:
        """The variable's terms for the parameter vector ``theta`` (the whole vector)."""
        variable = self.variable
        n = len(variable.terms)
        values = theta[self.offset : self.offset + self.size]
        span = self.span
        locations: dict[int, float] = {}
        for k, anchor, direction in self.chains():
            t = float(values[self.position_index[k]])
            locations[k] = self.place(t, None if anchor is None else locations[anchor], direction)
        terms: list[MembershipFunction | None] = [None] * n
        for k in self.free:
            mf = variable.terms[k][1]
            shape = _SHAPES[type(mf)]
            widths = [float(values[i]) for i in self.shape_index[k]]
            terms[k] = shape.make(locations[k], widths, span, mf.height)
            if self.symmetric:
                mirror_location = 2.0 * self.centre - locations[k]
                mirror_mf = variable.terms[n - 1 - k][1]
                terms[n - 1 - k] = shape.make(mirror_location, shape.mirror(widths), span, mirror_mf.height)
        if self.middle is not None:
            mf = variable.terms[self.middle][1]
            shape = _SHAPES[type(mf)]
            widths = [float(values[i]) for i in self.shape_index[self.middle]]
            terms[self.middle] = shape.make(self.centre, shape.middle_expand(widths), span, mf.height)
        return tuple((variable.terms[k][0], mf) for k, mf in enumerate(terms) if mf is not None)


def _width_bounds(values: Sequence[float], can_be_zero: Sequence[bool], min_width: float) -> list[tuple[float, float]]:
    """Bounds of one term's widths: a valid shape for any values within them (not all widths 0)."""
    lows = [0.0 if zero else min(value, min_width) for value, zero in zip(values, can_be_zero, strict=True)]
    if not any(lows):  # e.g. a trapezoid with vertical sides: its top may not shrink to nothing
        lows = [min(value, min_width) if value > 0 else 0.0 for value in values]
    return [(low, max(value, MAX_WIDTH)) for low, value in zip(lows, values, strict=True)]


def _layout(variable: LinguisticVariable, role: str, *, symmetric: bool, ordered: bool, min_width: float) -> _Layout:
    """Parameters of ``variable``'s terms, checked: shapes supported, peaks in range and in order."""
    layout = _Layout(variable, role, symmetric, ordered)
    where = f"{role} '{variable.name}'"
    split = _split_terms(variable, where, layout.span)
    locations = [location for location, _ in split]
    widths = [list(w) for _, w in split]
    if symmetric:
        layout.free = _symmetric_start(layout, where, locations, widths)
    else:
        layout.free = list(range(len(variable.terms)))
    if ordered:
        _check_order(layout, where, locations)
    _add_parameters(layout, widths, min_width)
    placed: dict[int, float] = {}
    for k, anchor, direction in layout.chains():
        base = None if anchor is None else placed[anchor]
        t = layout.fraction(locations[k], base, direction)
        layout.start[layout.position_index[k]] = t
        placed[k] = layout.place(t, base, direction)
    return layout


def _split_terms(variable: LinguisticVariable, where: str, span: float) -> list[tuple[float, tuple[float, ...]]]:
    """Each term's ``(location, widths in spans)``, checked: a supported shape, the peak in range."""
    terms = variable.terms
    split = []
    for name, mf in terms:
        shape = _shape_of(variable, name, mf)
        split.append(shape.split(mf, span))
    for (name, _), (location, _) in zip(terms, split, strict=True):
        if not variable.low <= location <= variable.high:
            raise ParameterError(
                f"fit: term '{name}' of {where} has its peak at {location:g}, outside the range "
                f"[{variable.low:g}, {variable.high:g}]; fit keeps every peak inside its variable's range "
                "(widen the range or move the term)"
            )
    return split


def _symmetric_start(layout: _Layout, where: str, locations: list[float], widths: list[list[float]]) -> list[int]:
    """Average each upper term with its partner's mirror image (in place); the free terms, the middle set."""
    terms = layout.variable.terms
    n = len(terms)
    centre = layout.centre
    for k in range(n // 2):
        j = n - 1 - k
        (name_k, mf_k), (name_j, mf_j) = terms[k], terms[j]
        if type(mf_k) is not type(mf_j) or mf_k.height != mf_j.height:
            raise ParameterError(
                f"fit: keep_symmetry: terms '{name_k}' and '{name_j}' of {where} are mirror partners but "
                f"differ in shape or height ({mf_k.key} and {mf_j.key})"
            )
        shape = _SHAPES[type(mf_j)]
        mirrored = shape.mirror(widths[k])
        locations[j] = 0.5 * (locations[j] + 2.0 * centre - locations[k])
        widths[j] = [0.5 * (a + b) for a, b in zip(widths[j], mirrored, strict=True)]
    if n % 2:
        layout.middle = n // 2
        locations[n // 2] = centre
    return list(range((n + 1) // 2, n))


def _check_order(layout: _Layout, where: str, locations: Sequence[float]) -> None:
    """Raise unless the parametrized peaks ascend (and, mirrored, the upper half is above the centre)."""
    terms, free, centre = layout.variable.terms, layout.free, layout.centre
    considered = ([layout.middle] if layout.middle is not None else []) + free
    if layout.symmetric and len(terms) % 2 == 0 and free and locations[free[0]] < centre:
        raise ParameterError(
            f"fit: keep_symmetry: the upper half of the terms of {where} must have their peaks at or above "
            f"the centre {centre:g} of the range, but '{terms[free[0]][0]}' is at {locations[free[0]]:g}"
        )
    for a, b in itertools.pairwise(considered):
        if locations[a] > locations[b]:
            raise ParameterError(
                f"fit: the terms of {where} are not in ascending order of their peaks ('{terms[a][0]}' at "
                f"{locations[a]:g} before '{terms[b][0]}' at {locations[b]:g}); order them, or fit without "
                "the ordering constraint (keep_order=False, --unordered)"
            )


def _add_parameters(layout: _Layout, widths: Sequence[Sequence[float]], min_width: float) -> None:
    """The middle term's widths, then each free term's position (start 0, set later) and widths."""
    variable, terms = layout.variable, layout.variable.terms
    if layout.middle is not None:
        shape = _SHAPES[type(terms[layout.middle][1])]
        reduced = shape.middle_reduce(widths[layout.middle])
        zero = dict(zip(shape.names, shape.can_be_zero, strict=True))
        bounds = _width_bounds(reduced, [zero.get(n, False) for n in shape.middle_names], min_width)
        indices = []
        for shape_name, value, (low, high) in zip(shape.middle_names, reduced, bounds, strict=True):
            indices.append(layout.add(f"{variable.name}.{terms[layout.middle][0]}.{shape_name}", value, low, high))
        layout.shape_index[layout.middle] = indices
    for k in layout.free:
        name, mf = terms[k]
        shape = _SHAPES[type(mf)]
        layout.position_index[k] = layout.add(f"{variable.name}.{name}.position", 0.0, 0.0, 1.0)
        bounds = _width_bounds(widths[k], shape.can_be_zero, min_width)
        indices = []
        for shape_name, value, (low, high) in zip(shape.names, widths[k], bounds, strict=True):
            indices.append(layout.add(f"{variable.name}.{name}.{shape_name}", value, low, high))
        layout.shape_index[k] = indices


def _layouts(
    tuned: Sequence[tuple[str, LinguisticVariable]], *, symmetric: bool, ordered: bool, min_width: float
) -> list[_Layout]:
    """One layout per ``(role, variable)``, placed one after another in the parameter vector."""
    layouts = [_layout(v, role, symmetric=symmetric, ordered=ordered, min_width=min_width) for role, v in tuned]
    offset = 0
    for layout in layouts:
        layout.offset = offset
        offset += layout.size
    return layouts


def _vectors(layouts: Sequence[_Layout]) -> tuple[FloatArray, FloatArray, FloatArray]:
    """The whole parameter vector's start values, lower and upper bounds."""
    theta0 = np.array([value for layout in layouts for value in layout.start], dtype=np.float64)
    lower = np.array([value for layout in layouts for value in layout.lower], dtype=np.float64)
    upper = np.array([value for layout in layouts for value in layout.upper], dtype=np.float64)
    return theta0, lower, upper
