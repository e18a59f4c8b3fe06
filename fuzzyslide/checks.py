"""Static checks of a rule base: what ``fuzzyslide check`` reports."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .engine import MamdaniSystem
from .rules import RuleTable

__all__ = ["Finding", "check_system", "is_skew_symmetric"]

GAP_SAMPLES = 20001
"""Samples of each input universe scanned for gaps where no term is active."""


@dataclass(frozen=True)
class Finding:
    """One result of a check; ``problem`` is False for information only."""

    where: str
    message: str
    problem: bool = True

    def __str__(self) -> str:
        return f"{'problem' if self.problem else 'note'}: {self.where}: {self.message}"


def is_skew_symmetric(table: RuleTable, system: MamdaniSystem) -> bool:
    """Whether mirroring the row and column terms mirrors the output label (Table 1's property)."""
    rows = system.inputs[system.input_names.index(table.row_variable)].term_names
    cols = system.inputs[system.input_names.index(table.column_variable)].term_names
    outs = system.outputs[system.output_names.index(table.output_variable)].term_names
    cell = {
        (r, c): table.cells[i][j] for i, r in enumerate(table.row_labels) for j, c in enumerate(table.column_labels)
    }
    for (r, c), label in cell.items():
        mirror = cell.get((rows[len(rows) - 1 - rows.index(r)], cols[len(cols) - 1 - cols.index(c)]))
        if label is None or mirror is None or outs.index(mirror) != len(outs) - 1 - outs.index(label):
            return False
    return True


def check_system(system: MamdaniSystem) -> list[Finding]:
    """Empty table cells, duplicate and contradictory rules, input gaps, unused terms, skew symmetry."""
    findings: list[Finding] = []
    for k, table in enumerate(system.rule_tables, start=1):
        for i, row in enumerate(table.cells):
            for j, cell in enumerate(row):
                if cell is None:
                    findings.append(
                        Finding(
                            f"table {k}",
                            f"cell ({table.row_variable} is {table.row_labels[i]}, "
                            f"{table.column_variable} is {table.column_labels[j]}) is empty",
                        )
                    )
        skew = is_skew_symmetric(table, system)
        findings.append(Finding(f"table {k}", "skew-symmetric" if skew else "not skew-symmetric", problem=False))
    seen: dict[str, tuple[int, set[str]]] = {}
    for r, rule in enumerate(system.rules, start=1):
        key = str(rule.antecedent)
        conclusions = {str(c) for c in rule.consequents}
        if key in seen:
            first, before = seen[key]
            if conclusions == before:
                findings.append(Finding(f"rule {r}", f"duplicates rule {first} ('{rule}')"))
            else:
                findings.append(
                    Finding(
                        f"rule {r}",
                        f"contradicts rule {first}: same condition '{key}', "
                        f"conclusions {sorted(before)} vs {sorted(conclusions)}",
                    )
                )
        else:
            seen[key] = (r, conclusions)
    for v in system.inputs:
        x = np.linspace(v.low, v.high, GAP_SAMPLES)
        covered = v.fuzzify(x).max(axis=1) > 0
        if not covered.all():
            edges = np.flatnonzero(np.diff(np.r_[0, (~covered).astype(int), 0]))
            for a, b in zip(edges[::2], edges[1::2], strict=True):
                findings.append(
                    Finding(
                        f"input '{v.name}'",
                        f"no term is active on [{x[a]:.6g}, {x[b - 1]:.6g}]: no rule can fire there",
                    )
                )
    used = {(p.variable, p.term) for rule in system.rules for p in (*_props(rule.antecedent), *rule.consequents)}
    for variable in (*system.inputs, *system.outputs):
        unused = [t for t in variable.term_names if (variable.name, t) not in used]
        if unused:
            findings.append(
                Finding(
                    f"variable '{variable.name}'", f"terms not used by any rule: {', '.join(unused)}", problem=False
                )
            )
    return findings


def _props(expression: object) -> list:  # type: ignore[type-arg]
    from .rules import propositions

    return list(propositions(expression))  # type: ignore[arg-type]
