"""What a fit found: :class:`FitResult`, the parameters and the residuals before and after, and its summary."""

from __future__ import annotations

from dataclasses import dataclass

from .._typing import FloatArray
from ..engine import MamdaniSystem

__all__ = ["FitResult"]


@dataclass(frozen=True, eq=False)
class FitResult:
    """What :func:`fit` found, and how well the system matched the data before and after.

    Parameters
    ----------
    system : MamdaniSystem
        The fitted system: the starting system with the tuned terms replaced.
    initial : MamdaniSystem
        The starting system.
    tuned : tuple of str
        The tuned groups (of :data:`GROUPS`), in the order given.
    variables : tuple of str
        The variables whose terms were tuned.
    keep_symmetry : bool
        Whether mirror symmetry was kept.
    keep_order : bool
        Whether the peaks were kept in the term order.
    parameter_names : tuple of str
        One name per parameter: ``VARIABLE.TERM.position`` (the stick-breaking fraction ``t``
        of :mod:`fuzzyslide.tune`, in [0, 1]), ``VARIABLE.TERM.left_width`` and so on (in spans of
        the variable's range).
    initial_parameters : ndarray
        The starting parameter vector.
    parameters : ndarray
        The fitted parameter vector.
    lower_bounds : ndarray
        The parameters' lower bounds.
    upper_bounds : ndarray
        The parameters' upper bounds.
    points : int
        The number of data points.
    source : str
        What the data were (a file name, or a description).
    rms_before : dict of str to float
        Per output, the root-mean-square residual (system minus target) of the starting system.
    max_before : dict of str to float
        Per output, the largest absolute residual of the starting system.
    rms_after : dict of str to float
        The same for the fitted system.
    max_after : dict of str to float
        The same for the fitted system.
    evaluations : int
        Residual evaluations the optimizer used (the finite-difference Jacobians included).
    message : str
        The optimizer's stopping message.

    Examples
    --------
    >>> import numpy as np
    >>> from fuzzyslide import InputVariable, MamdaniSystem, OutputVariable, Triangle
    >>> from fuzzyslide.tune import fit
    >>> def system(peak):
    ...     x = InputVariable("x", 0, 1, {"low": Triangle(-1, 0, 1), "high": Triangle(0, 1, 2)})
    ...     y = OutputVariable("y", 0, 1, {"low": Triangle(-1, 0, 1), "high": Triangle(peak - 1, peak, peak + 1)})
    ...     return MamdaniSystem([x], [y], ["if x is low then y is low", "if x is high then y is high"])
    >>> x = np.linspace(0, 1, 11)
    >>> result = fit(system(1.0), {"x": x}, system(0.9).evaluate({"x": x}))
    >>> result.parameter_names[:3]
    ('y.low.position', 'y.low.left_width', 'y.low.right_width')
    >>> print(result.summary().splitlines()[0])
    fitted the output terms of y (6 parameters) to the data (11 points)
    >>> result.rms_after["y"] < result.rms_before["y"]
    True
    """

    system: MamdaniSystem
    initial: MamdaniSystem
    tuned: tuple[str, ...]
    variables: tuple[str, ...]
    keep_symmetry: bool
    keep_order: bool
    parameter_names: tuple[str, ...]
    initial_parameters: FloatArray
    parameters: FloatArray
    lower_bounds: FloatArray
    upper_bounds: FloatArray
    points: int
    source: str
    rms_before: dict[str, float]
    max_before: dict[str, float]
    rms_after: dict[str, float]
    max_after: dict[str, float]
    evaluations: int
    message: str

    def summary(self) -> str:
        """What was fitted to what, and the residuals before and after, in a few lines.

        Returns
        -------
        str
            One line on the fit, then one line per output with the RMS and maximum residual
            before and after.

        Examples
        --------
        >>> import numpy as np
        >>> from fuzzyslide import InputVariable, MamdaniSystem, OutputVariable, Triangle
        >>> from fuzzyslide.tune import fit
        >>> def system(peak):
        ...     x = InputVariable("x", 0, 1, {"low": Triangle(-1, 0, 1), "high": Triangle(0, 1, 2)})
        ...     y = OutputVariable("y", 0, 1, {"low": Triangle(-1, 0, 1), "high": Triangle(peak - 1, peak, peak + 1)})
        ...     return MamdaniSystem([x], [y], ["if x is low then y is low", "if x is high then y is high"])
        >>> x = np.linspace(0, 1, 11)
        >>> result = fit(system(1.0), {"x": x}, system(0.9).evaluate({"x": x}), source="shifted.csv")
        >>> first, second = result.summary().splitlines()
        >>> print(first)
        fitted the output terms of y (6 parameters) to shifted.csv (11 points)
        >>> print(second.split(" -> ")[0])
        y: RMS residual 0.0148893
        """
        groups = " and ".join(group.replace("-", " ") for group in self.tuned)
        extras = [text for flag, text in ((self.keep_symmetry, "mirror symmetry kept"),) if flag]
        if not self.keep_order:
            extras.append("order not kept")
        note = f", {', '.join(extras)}" if extras else ""
        lines = [
            f"fitted the {groups} of {', '.join(self.variables)} ({len(self.parameters)} parameters{note}) "
            f"to {self.source} ({self.points} points)"
        ]
        for name in self.rms_before:
            lines.append(
                f"{name}: RMS residual {self.rms_before[name]:.6g} -> {self.rms_after[name]:.6g}, "
                f"max residual {self.max_before[name]:.6g} -> {self.max_after[name]:.6g}"
            )
        return "\n".join(lines)
