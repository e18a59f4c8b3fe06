"""Rule tables: the matrix form of a rule base over two inputs, and the skew-symmetric generator."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

from ..errors import ParameterError
from .expressions import Connective, Proposition
from .rule import Rule

__all__ = ["RuleTable", "skew_symmetric_table"]


@dataclass(frozen=True)
class RuleTable:
    """A 2-D rule matrix: one output label per (row term, column term) cell.

    ``cells[i][j]`` is the output label for row term ``row_labels[i]`` and column
    term ``column_labels[j]``; ``None`` (or ``""``) leaves a cell empty.  Each
    non-empty cell is the rule ``if row_variable is row_labels[i] and
    column_variable is column_labels[j] then output_variable is cells[i][j]``.

    Parameters
    ----------
    row_variable : str
        Input variable of the rows.
    column_variable : str
        Input variable of the columns.
    output_variable : str
        Output variable of the cells.
    row_labels : tuple of str
        Term names in the order of the rows (any order).
    column_labels : tuple of str
        Term names in the order of the columns (any order, e.g. the paper prints
        its columns from PH down to NH).
    cells : tuple of tuple of (str or None)
        ``len(row_labels)`` rows of ``len(column_labels)`` labels.
    weights : tuple of tuple of float, optional
        Matrix of rule weights of the same shape; default 1.

    Raises
    ------
    ParameterError
        If the shape of ``cells`` or ``weights`` does not match the labels, a label
        is repeated, or the rows and the columns are the same variable.

    Examples
    --------
    >>> from fuzzyslide.rules import RuleTable
    >>> table = RuleTable("s", "ds", "u", ("N", "P"), ("N", "P"), (("N", "Z"), ("Z", None)))
    >>> table.shape
    (2, 2)
    >>> [str(rule) for rule in table.rules()]  # doctest: +NORMALIZE_WHITESPACE
    ['if s is N and ds is N then u is N', 'if s is N and ds is P then u is Z',
     'if s is P and ds is N then u is Z']
    >>> try:
    ...     RuleTable("s", "s", "u", ("N",), ("P",), (("Z",),))
    ... except ValueError as exc:
    ...     print(str(exc).split(" (")[0])
    rule table: the rows and the columns are the same input 's'
    """

    row_variable: str
    column_variable: str
    output_variable: str
    row_labels: tuple[str, ...]
    column_labels: tuple[str, ...]
    cells: tuple[tuple[str | None, ...], ...]
    weights: tuple[tuple[float, ...], ...] | None = field(default=None)

    def __post_init__(self) -> None:
        object.__setattr__(self, "row_labels", tuple(self.row_labels))
        object.__setattr__(self, "column_labels", tuple(self.column_labels))
        cells = tuple(tuple(c if c else None for c in row) for row in self.cells)
        object.__setattr__(self, "cells", cells)
        problems = []
        if len(cells) != len(self.row_labels):
            problems.append(f"expected {len(self.row_labels)} rows (one per row label), but got {len(cells)}")
        for i, row in enumerate(cells):
            if len(row) != len(self.column_labels):
                label = self.row_labels[i] if i < len(self.row_labels) else f"#{i + 1}"
                problems.append(f"row {i + 1} ({label}): expected {len(self.column_labels)} cells, but got {len(row)}")
        if self.weights is not None:
            weights = tuple(tuple(float(w) for w in row) for row in self.weights)
            object.__setattr__(self, "weights", weights)
            if [len(r) for r in weights] != [len(r) for r in cells]:
                problems.append("weights must have the same shape as cells")
        for name, labels in (("row", self.row_labels), ("column", self.column_labels)):
            if len(set(labels)) != len(labels):
                problems.append(f"duplicate {name} labels: {list(labels)}")
        if self.row_variable == self.column_variable:
            same = self.row_variable
            problems.append(
                f"the rows and the columns are the same input '{same}' (a cell would read "
                f"'if {same} is A and {same} is B'); a rule table crosses two different inputs"
            )
        if problems:
            raise ParameterError("rule table: " + "; ".join(problems))

    @property
    def shape(self) -> tuple[int, int]:
        """``(n_rows, n_columns)``."""
        return len(self.row_labels), len(self.column_labels)

    def rules(self) -> list[Rule]:
        """One rule per non-empty cell, row by row.

        Returns
        -------
        list of Rule
            ``if row is a and column is b then output is cell``, with the cell's weight.
        """
        out = []
        # The propositions are immutable: one object per label, shared by the rules (a
        # 1000 x 1000 table makes a million rules, not three million propositions).
        columns = [Proposition(self.column_variable, label) for label in self.column_labels]
        conclusions: dict[str, tuple[Proposition, ...]] = {}
        for i, row_label in enumerate(self.row_labels):
            row = Proposition(self.row_variable, row_label)
            for j, column in enumerate(columns):
                label = self.cells[i][j]
                if label is None:
                    continue
                weight = 1.0 if self.weights is None else self.weights[i][j]
                consequents = conclusions.get(label)
                if consequents is None:
                    consequents = conclusions[label] = (Proposition(self.output_variable, label),)
                out.append(Rule(Connective("and", (row, column)), consequents, weight))
        return out

    def format(self) -> str:
        """The matrix as aligned text, row labels down the left (as the paper prints it).

        Empty cells show as ``-``.

        Returns
        -------
        str
            One line of column labels, then one line per row.

        Examples
        --------
        >>> from fuzzyslide.rules import RuleTable
        >>> table = RuleTable("s", "ds", "u", ("N", "P"), ("N", "P"), (("N", "Z"), ("Z", None)))
        >>> print(table.format())
        s\\ds   N   P
        N      N   Z
        P      Z   -
        """
        corner = f"{self.row_variable}\\{self.column_variable}"
        width = max(len(corner), *(len(x) for x in self.row_labels))
        cell_width = max(
            3,
            *(len(x) for x in self.column_labels),
            *(len(c or "-") for row in self.cells for c in row),
        )
        lines = [corner.ljust(width) + " " + " ".join(c.rjust(cell_width) for c in self.column_labels)]
        for label, row in zip(self.row_labels, self.cells, strict=True):
            lines.append(label.ljust(width) + " " + " ".join((c or "-").rjust(cell_width) for c in row))
        return "\n".join(lines)


def skew_symmetric_table(
    terms: Sequence[str],
    profile: Sequence[str],
    *,
    row_variable: str = "s",
    column_variable: str = "ds",
    output_variable: str = "u",
    output_terms: Sequence[str] | None = None,
    columns_descending: bool = True,
) -> RuleTable:
    """Generate a skew-symmetric rule table.

    With centred indices ``idx(terms[i]) = i - (n - 1) / 2``, the cell of row term
    ``a`` and column term ``b`` gets ``profile[k]`` for ``k = idx(a) + idx(b) >= 0``,
    and for ``k < 0`` the mirror image of ``profile[-k]`` in ``output_terms`` (the
    label at the opposite position, e.g. ``PS`` -> ``NS``).

    Parameters
    ----------
    terms : sequence of str, length n (odd)
        Input term labels in ascending order (used for both inputs).
    profile : sequence of str, length n
        Output labels for index sums ``0, 1, ..., n - 1``; ``profile[0]`` must be the
        middle output term (its own mirror image).
    row_variable : str, default "s"
        Input variable of the rows; keyword-only.
    column_variable : str, default "ds"
        Input variable of the columns; keyword-only.
    output_variable : str, default "u"
        Output variable of the cells; keyword-only.
    output_terms : sequence of str, optional
        Output labels in ascending order, an odd number of them; default ``terms``.
    columns_descending : bool, default True
        Order the columns from the largest term down, as the paper prints Table 1.

    Returns
    -------
    RuleTable
        ``n`` rows (``terms`` ascending) of ``n`` columns.

    Raises
    ------
    ParameterError
        If the number of terms is even or they repeat, the profile has the wrong
        length or labels that are not output terms, or ``profile[0]`` is not the
        middle output term.

    Examples
    --------
    >>> t = skew_symmetric_table(["N", "Z", "P"], ["Z", "P", "P"])
    >>> t.cells
    (('Z', 'N', 'N'), ('P', 'Z', 'N'), ('P', 'P', 'Z'))
    """
    terms = list(terms)
    outputs = list(output_terms) if output_terms is not None else terms
    n = len(terms)
    if n % 2 == 0 or n < 1:
        raise ParameterError(f"skew table: expected an odd number of terms, but got {n}")
    if len(set(terms)) != n:
        raise ParameterError(f"skew table: duplicate terms in {terms}")
    if len(profile) != n:
        raise ParameterError(
            f"skew table: expected a profile of {n} labels (index sums 0..{n - 1}), but got {len(profile)}"
        )
    if len(outputs) % 2 == 0:
        raise ParameterError(f"skew table: expected an odd number of output terms, but got {len(outputs)}")
    unknown = [label for label in profile if label not in outputs]
    if unknown:
        raise ParameterError(f"skew table: profile labels {unknown} are not output terms {outputs}")
    middle = outputs[len(outputs) // 2]
    if profile[0] != middle:
        raise ParameterError(
            f"skew table: profile[0] must be the middle output term '{middle}' (its own mirror), but got '{profile[0]}'"
        )
    half = (n - 1) // 2

    def label(k: int) -> str:
        base = profile[abs(k)]
        return base if k >= 0 else outputs[len(outputs) - 1 - outputs.index(base)]

    columns = terms[::-1] if columns_descending else terms
    cells = tuple(tuple(label((i - half) + (terms.index(c) - half)) for c in columns) for i in range(n))
    return RuleTable(row_variable, column_variable, output_variable, tuple(terms), tuple(columns), cells)
