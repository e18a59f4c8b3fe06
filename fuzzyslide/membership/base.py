"""The base class of membership functions and the checks of their parameters.

:class:`MembershipFunction` is a frozen dataclass whose fields are its parameters; it
checks them (finite, at most :data:`MAX_MAGNITUDE`, ``height`` in (0, 1]) when an
instance is made, and evaluates them through a vectorized :meth:`~MembershipFunction.kernel`
that the engine calls once for every stack of terms of one class.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np

from .._typing import ArrayLike, FloatArray
from ..errors import ParameterError

__all__ = ["MAX_MAGNITUDE", "MembershipFunction"]


MAX_MAGNITUDE = 1e100
"""Largest magnitude of a membership parameter (and of a variable's bounds).

Differences and products of such numbers, and the moments of degree three that exact
defuzzification integrates, stay within the float range (``(2e100)^3 = 8e300``); far beyond
any physical quantity, it only refuses numbers such as ``1e308``, whose arithmetic would
overflow to infinity and give wrong degrees and NaN centroids."""


def _finite(cls_name: str, name: str, value: float) -> float:
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise ParameterError(f"{cls_name}: parameter '{name}' must be a real number, but got {value!r}") from None
    except OverflowError:  # an int beyond the float range
        raise ParameterError(f"{cls_name}: parameter '{name}' must be finite, but got {value!r}") from None
    if not math.isfinite(number):
        raise ParameterError(f"{cls_name}: parameter '{name}' must be finite, but got {number}")
    if abs(number) > MAX_MAGNITUDE:
        raise ParameterError(
            f"{cls_name}: parameter '{name}' must be at most {MAX_MAGNITUDE:g} in magnitude (MAX_MAGNITUDE), "
            f"but got {number}"
        )
    return number


def _ordered(cls_name: str, names: tuple[str, ...], values: tuple[float, ...]) -> None:
    for (name_a, a), (name_b, b) in zip(
        zip(names, values, strict=True), zip(names[1:], values[1:], strict=False), strict=False
    ):
        if a > b:
            raise ParameterError(f"{cls_name}: expected {name_a} <= {name_b}, but got {name_a}={a} > {name_b}={b}")


@dataclass(frozen=True)
class MembershipFunction(ABC):
    """Base class of membership functions.

    Subclasses declare their parameters as dataclass fields (in the order of
    :attr:`parameter_names`) and implement :meth:`kernel` and :meth:`core_center`.
    ``height`` scales the whole function (fuzzylite's term height); it is
    keyword-only.

    Parameters
    ----------
    height : float, default 1.0
        Height of the whole function, in (0, 1]; keyword-only.

    Raises
    ------
    ParameterError
        If a parameter is not a finite number or ``height`` is outside (0, 1].

    Examples
    --------
    A subclass needs only its fields, ``key``, ``parameter_names``, ``kernel`` and
    ``core_center``:

    >>> from dataclasses import dataclass
    >>> from typing import ClassVar
    >>> import numpy as np
    >>> from fuzzyslide.membership import MembershipFunction
    >>> @dataclass(frozen=True)
    ... class Step(MembershipFunction):
    ...     at: float
    ...     key: ClassVar[str] = "step"
    ...     parameter_names: ClassVar[tuple[str, ...]] = ("at",)
    ...     @staticmethod
    ...     def kernel(x, *parameters):
    ...         (at,) = parameters
    ...         return (x >= at).astype(np.float64)
    ...     def core_center(self):
    ...         return self.at
    >>> Step(1.0, height=0.5)([0.0, 2.0]).tolist()
    [0.0, 0.5]
    """

    height: float = field(default=1.0, kw_only=True)

    key: ClassVar[str] = ""
    """Registry key, as written in rule-base files."""
    parameter_names: ClassVar[tuple[str, ...]] = ()
    """Names of the positional parameters, in order."""
    is_piecewise_linear: ClassVar[bool] = False
    """Whether the function is piecewise linear (its centroid can then be computed exactly)."""
    stackable: ClassVar[bool] = True
    """Whether instances can be evaluated together by stacking their parameters."""

    def __post_init__(self) -> None:
        name = type(self).__name__
        for parameter in (*self.parameter_names, "height"):
            value = getattr(self, parameter)
            object.__setattr__(self, parameter, _finite(name, parameter, value))
        if not 0.0 < self.height <= 1.0:
            raise ParameterError(f"{name}: 'height' must be in (0, 1], but got {self.height}")
        self._validate()

    def _validate(self) -> None:  # noqa: B027 - optional hook, most classes need no extra check
        """Check relations between parameters; raise :class:`ParameterError` if violated."""

    @property
    def parameters(self) -> tuple[float, ...]:
        """The positional parameters, in the order of :attr:`parameter_names`."""
        return tuple(float(getattr(self, name)) for name in self.parameter_names)

    @staticmethod
    @abstractmethod
    def kernel(x: FloatArray, *parameters: FloatArray) -> FloatArray:
        """Evaluate the function with unit height.

        Parameters
        ----------
        x : ndarray, shape (...)
            Points; broadcast against ``parameters``.
        *parameters : ndarray
            One array per entry of :attr:`parameter_names`, broadcastable to ``x``.

        Returns
        -------
        ndarray, shape (...)
            Membership degrees in [0, 1].
        """

    @classmethod
    def stack(cls, parameters: tuple[FloatArray, ...]) -> Callable[[FloatArray], FloatArray]:
        """A function evaluating many instances of this class at once.

        Parameters
        ----------
        parameters : tuple of ndarray
            One array of shape (K,) per entry of :attr:`parameter_names`.

        Returns
        -------
        callable
            ``f(x)`` with ``x`` of shape (..., K) or (..., 1), returning (..., K): the
            degree of instance ``k`` at ``x[..., k]`` (unit height).
        """
        kernel = cls.kernel

        def evaluate(x: FloatArray) -> FloatArray:
            return kernel(x, *parameters)

        return evaluate

    def __call__(self, x: ArrayLike) -> FloatArray:
        """Membership degree of each element of ``x``.

        Parameters
        ----------
        x : array_like, shape (...)
            Points at which to evaluate the function.

        Returns
        -------
        ndarray, shape (...)
            Degrees in [0, height], the shape of ``x``.  NaN where ``x`` is NaN.
        """
        values = np.asarray(x, dtype=np.float64)
        params = [np.asarray(p, dtype=np.float64) for p in self.parameters]
        degrees = self.kernel(values, *params)
        if self.height != 1.0:
            degrees = degrees * self.height
        return np.where(np.isnan(values), np.nan, degrees)

    @abstractmethod
    def core_center(self) -> float:
        """A representative centre: the middle of the core (where the degree is largest).

        Used by the weighted-average (centre-average) defuzzifier.

        Returns
        -------
        float
            The centre.
        """

    def characteristic_points(self) -> tuple[float, ...]:
        """Points where the shape changes character (vertices, centres, crossovers).

        The adaptive quadrature splits its initial panels there.

        Returns
        -------
        tuple of float
            The points (by default, only :meth:`core_center`).
        """
        return (self.core_center(),)

    def vertices(self) -> tuple[FloatArray, FloatArray]:
        """Vertices ``(xs, ys)`` of a piecewise-linear function.

        ``xs`` is non-decreasing; a repeated ``x`` is a jump.  Beyond the first and
        last vertex the function keeps the end values (which are 0 for triangles and
        trapezoids).

        Returns
        -------
        xs : ndarray, shape (V,)
            Abscissae of the vertices.
        ys : ndarray, shape (V,)
            Degrees at the vertices (scaled by ``height``).

        Raises
        ------
        TypeError
            If the function is not piecewise linear.
        """
        raise TypeError(f"{type(self).__name__} is not piecewise linear")

    def to_dict(self) -> dict[str, Any]:
        """The function as ``{"shape": key, "parameters": [...], "height": h}``.

        ``height`` is left out when it is 1.

        Returns
        -------
        dict
            The registry key, the positional parameters and the height.
        """
        out: dict[str, Any] = {"shape": self.key, "parameters": list(self.parameters)}
        if self.height != 1.0:
            out["height"] = self.height
        return out
