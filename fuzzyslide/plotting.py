"""Plots (matplotlib, imported only when a plot is made; the Agg backend, files only)."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

from ._typing import FloatArray
from .engine import MamdaniSystem

__all__ = ["plot_difference", "plot_surface", "plot_table", "plot_terms", "save_figure"]


def _pyplot() -> Any:
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    return plt


def save_figure(figure: Any, path: str | os.PathLike[str]) -> Path:
    """Save a figure as PNG atomically (a temporary file in the same folder, then a rename)."""
    target = Path(path)
    handle, temporary = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".png", dir=target.parent or ".")
    os.close(handle)
    try:
        figure.savefig(temporary, dpi=120, format="png")
        os.replace(temporary, target)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise
    finally:
        _pyplot().close(figure)
    return target


def plot_terms(system: MamdaniSystem, path: str | os.PathLike[str], *, samples: int = 801) -> Path:
    """Membership functions of every variable, one panel per variable, as a PNG."""
    plt = _pyplot()
    variables = [*system.inputs, *system.outputs]
    figure, axes = plt.subplots(len(variables), 1, figsize=(7, 2.2 * len(variables)), squeeze=False)
    for ax, v in zip(axes[:, 0], variables, strict=True):
        x = np.linspace(v.low, v.high, samples)
        for name, mf in v.terms:
            ax.plot(x, mf(x), label=name)
        ax.set_title(v.name)
        ax.set_ylim(-0.02, 1.05)
        ax.legend(ncol=min(len(v.terms), 6), fontsize="small", loc="upper right")
    figure.tight_layout()
    return save_figure(figure, path)


def plot_surface(
    system: Any,
    path: str | os.PathLike[str],
    *,
    output: str | None = None,
    grid: int = 101,
    integration: str | None = None,
) -> Path:
    """Control surface of a two-input system: 3-D view and heat map with contour lines.

    Raises
    ------
    ValueError
        If the system does not have exactly two inputs.
    """
    if len(system.input_names) != 2:
        raise ValueError(f"a control surface needs exactly two inputs, but the system has {len(system.input_names)}")
    plt = _pyplot()
    name = output or system.output_names[0]
    row_name, column_name = system.input_names
    if hasattr(system, "row_breakpoints"):  # a lookup table
        (row_low, row_high) = (float(system.row_breakpoints[0]), float(system.row_breakpoints[-1]))
        (column_low, column_high) = (float(system.column_breakpoints[0]), float(system.column_breakpoints[-1]))
    else:
        row_low, row_high = system.inputs[0].low, system.inputs[0].high
        column_low, column_high = system.inputs[1].low, system.inputs[1].high
    xs = np.linspace(row_low, row_high, grid)
    ys = np.linspace(column_low, column_high, grid)
    grid_x, grid_y = np.meshgrid(xs, ys, indexing="ij")
    values = system.evaluate({row_name: grid_x, column_name: grid_y}, integration=integration)[name]
    figure = plt.figure(figsize=(12, 5))
    ax3 = figure.add_subplot(1, 2, 1, projection="3d")
    ax3.plot_surface(grid_x, grid_y, values, cmap="viridis", linewidth=0)
    ax3.set_xlabel(row_name)
    ax3.set_ylabel(column_name)
    ax3.set_zlabel(name)
    ax = figure.add_subplot(1, 2, 2)
    mesh = ax.pcolormesh(grid_x, grid_y, values, cmap="viridis", shading="auto")
    ax.contour(grid_x, grid_y, values, levels=15, colors="k", linewidths=0.5)
    ax.set_xlabel(row_name)
    ax.set_ylabel(column_name)
    figure.colorbar(mesh, ax=ax, label=name)
    figure.suptitle(f"{system.name or 'system'}: {name}({row_name}, {column_name})")
    figure.tight_layout()
    return save_figure(figure, path)


def plot_table(system: MamdaniSystem, path: str | os.PathLike[str], *, table: int = 0) -> Path:
    """A rule table as a coloured matrix (colour: position of the output label), labels in the cells.

    Raises
    ------
    ValueError
        If the system has no rule table.
    """
    if not system.rule_tables:
        raise ValueError("the system has no rule table to plot (its rules are statements)")
    plt = _pyplot()
    rules = system.rule_tables[table]
    output = next(v for v in system.outputs if v.name == rules.output_variable)
    order = {name: k for k, name in enumerate(output.term_names)}
    centre = (len(order) - 1) / 2
    values = np.array([[order[c] - centre if c else np.nan for c in row] for row in rules.cells], dtype=float)
    figure, ax = plt.subplots(figsize=(1 + 0.55 * len(rules.column_labels), 1 + 0.45 * len(rules.row_labels)))
    ax.imshow(values, cmap="coolwarm", vmin=-centre, vmax=centre)
    for i, row in enumerate(rules.cells):
        for j, cell in enumerate(row):
            ax.text(j, i, cell or "", ha="center", va="center", fontsize=8)
    ax.set_xticks(range(len(rules.column_labels)), rules.column_labels)
    ax.set_yticks(range(len(rules.row_labels)), rules.row_labels)
    ax.set_xlabel(rules.column_variable)
    ax.set_ylabel(rules.row_variable)
    ax.xaxis.set_label_position("top")
    ax.xaxis.tick_top()
    ax.set_title(f"{rules.output_variable} ({system.name or 'rule table'})", pad=30)
    figure.tight_layout()
    return save_figure(figure, path)


def plot_difference(
    axes: list[FloatArray], difference: FloatArray, names: list[str], path: str | os.PathLike[str], *, title: str
) -> Path:
    """Heat map of ``|A - B|`` on a grid (rows: ``names[0]``)."""
    plt = _pyplot()
    figure, ax = plt.subplots(figsize=(6.5, 5))
    grid_x, grid_y = np.meshgrid(axes[0], axes[1], indexing="ij")
    mesh = ax.pcolormesh(grid_x, grid_y, difference, cmap="magma", shading="auto")
    figure.colorbar(mesh, ax=ax, label="|difference|")
    ax.set_xlabel(names[0])
    ax.set_ylabel(names[1])
    ax.set_title(title, fontsize=9)
    figure.tight_layout()
    return save_figure(figure, path)
