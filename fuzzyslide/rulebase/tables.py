"""The ``[[tables]]`` of a native TOML rule base: rule matrices over two inputs."""

from __future__ import annotations

from typing import Any

from ..errors import FuzzySlideError
from ..rules import RuleTable, merge_repeated
from .schema import Checker, type_name

__all__ = ["read_table"]


def read_table(checker: Checker, item: Any, where: str) -> RuleTable | None:
    """One ``[[tables]]`` item, checked against the variables read before it.

    Parameters
    ----------
    checker : Checker
        Collects the problems; knows the file's variables.
    item : object
        The parsed item.
    where : str
        Its key path (``tables[0]``).

    Returns
    -------
    RuleTable or None
        None with its problems reported.

    Examples
    --------
    >>> checker = Checker("<string>")
    >>> checker.register("e", "inputs[0]", ("N", "P"), output=False)
    >>> checker.register("de", "inputs[1]", ("N", "P"), output=False)
    >>> checker.register("u", "outputs[0]", ("N", "Z", "P"), output=True)
    >>> table = {"rows": "e", "columns": "de", "output": "u", "row_labels": ["N", "P"],
    ...          "column_labels": ["N", "P"], "cells": [["N", "Z"], ["Z", "-"]]}
    >>> read_table(checker, table, "tables[0]").cells
    (('N', 'Z'), ('Z', None))
    >>> read_table(checker, {**table, "cells": [["N", "Q"], ["Q", "P"]]}, "tables[1]")
    >>> for where, message in checker.problems:
    ...     print(where, message)
    tables[1].cells[0][1] 'Q' is not a term of output 'u'; its terms: N, Z, P (the same at tables[1].cells[1][0])
    """
    if not isinstance(item, dict):
        checker.problem(where, f"expected a table, but found {type_name(item)}")
        return None
    keys = {"rows", "columns", "output", "row_labels", "column_labels", "cells", "weights"}
    for extra in sorted(set(item) - keys):
        checker.problem(f"{where}.{extra}", f"unknown key (expected one of: {', '.join(sorted(keys))})")
    rows = checker.get(item, "rows", where, str)
    columns = checker.get(item, "columns", where, str)
    output = checker.get(item, "output", where, str)
    row_labels = checker.get(item, "row_labels", where, list)
    column_labels = checker.get(item, "column_labels", where, list)
    cells = checker.get(item, "cells", where, list)
    weights = checker.get(item, "weights", where, list, required=False)
    if None in (rows, columns, output, row_labels, column_labels, cells):
        return None
    before = len(checker.problems)
    if rows == columns:
        checker.problem(
            f"{where}.columns",
            f"the rows and the columns are the same input '{rows}' (a cell would read "
            f"'if {rows} is A and {rows} is B'); a rule table crosses two different inputs",
        )
    _table_variables(checker, where, rows, columns, output, row_labels, column_labels)
    if len(cells) != len(row_labels):
        checker.problem(
            f"{where}.cells", f"expected {len(row_labels)} rows (one per row label), but found {len(cells)}"
        )
    clean = _cells(checker, where, output, row_labels, column_labels, cells)
    _weights(checker, where, weights)
    if len(checker.problems) > before:
        return None
    try:
        return RuleTable(
            rows,
            columns,
            output,
            tuple(row_labels),
            tuple(column_labels),
            tuple(clean),
            None if weights is None else tuple(tuple(r) for r in weights),
        )
    except (FuzzySlideError, TypeError, ValueError) as exc:
        checker.problem(where, str(exc))
        return None


def _table_variables(
    checker: Checker, where: str, rows: str, columns: str, output: str, row_labels: list[Any], column_labels: list[Any]
) -> None:
    """The rows and columns are inputs with those labels as terms; the output is an output."""
    for role, variable, given in (("rows", rows, row_labels), ("columns", columns, column_labels)):
        if variable not in checker.inputs:
            if variable in checker.outputs:
                checker.problem(
                    f"{where}.{role}",
                    f"'{variable}' is an output variable; a table's {role} are an input: {', '.join(checker.inputs)}",
                )
            elif checker.all_named:
                checker.problem(
                    f"{where}.{role}",
                    f"'{variable}' is not an input variable of this file; inputs: {', '.join(checker.inputs)}",
                )
            continue
        terms = checker.inputs[variable]
        for k, label in enumerate(given):
            if terms is not None and label not in terms:
                checker.problem(
                    f"{where}.{role[:-1]}_labels[{k}]",
                    f"'{label}' is not a term of '{variable}'; its terms: {', '.join(terms)}",
                )
    if output not in checker.outputs:
        if output in checker.inputs:
            checker.problem(
                f"{where}.output", f"'{output}' is an input variable; outputs: {', '.join(checker.outputs)}"
            )
        elif checker.all_named:
            checker.problem(f"{where}.output", f"'{output}' is not an output variable of this file")


def _cells(
    checker: Checker, where: str, output: str, row_labels: list[Any], column_labels: list[Any], cells: list[Any]
) -> list[tuple[str | None, ...]]:
    """The cells' labels (None for an empty cell), each naming a term of the output."""
    out_terms = checker.outputs.get(output)
    unknown: list[tuple[str, str, str]] = []  # cells naming no term of the output, merged when repeated
    clean: list[tuple[str | None, ...]] = []
    for i, row in enumerate(cells):
        if not isinstance(row, list):
            checker.problem(f"{where}.cells[{i}]", f"expected an array of labels, but found {type_name(row)}")
            continue
        if len(row) != len(column_labels):
            label = row_labels[i] if i < len(row_labels) else f"#{i + 1}"
            checker.problem(
                f"{where}.cells[{i}]",
                f"row {label}: expected {len(column_labels)} cells (one per column label), but found {len(row)}",
            )
        values: list[str | None] = []
        for j, cell in enumerate(row):
            if not isinstance(cell, str):
                checker.problem(f"{where}.cells[{i}][{j}]", f"expected a label string, but found {cell!r}")
                values.append(None)
            elif cell in ("", "-"):
                values.append(None)
            else:
                if out_terms is not None and cell not in out_terms:
                    unknown.append(
                        (
                            f"{where}.cells[{i}][{j}]",
                            "",
                            f"'{cell}' is not a term of output '{output}'; its terms: {', '.join(out_terms)}",
                        )
                    )
                values.append(cell)
        clean.append(tuple(values))
    checker.problems += merge_repeated(unknown)
    return clean


def _weights(checker: Checker, where: str, weights: list[Any] | None) -> None:
    for i, row in enumerate(weights or ()):
        if not isinstance(row, list):
            checker.problem(f"{where}.weights[{i}]", f"expected an array of weights, but found {type_name(row)}")
            continue
        for j, weight in enumerate(row):
            number = isinstance(weight, int | float) and not isinstance(weight, bool)
            if not (number and 0.0 <= weight <= 1.0):
                checker.problem(
                    f"{where}.weights[{i}][{j}]",
                    f"expected a rule weight, a number in [0, 1], but found {weight!r}",
                )
