"""The registry of membership-function classes by key, as written in rule-base files.

:data:`MEMBERSHIP_FUNCTIONS` lists the built-in classes explicitly, in a fixed order
(file formats and the documentation list them so); :func:`register_membership` adds a
user class and :func:`membership_from_params` builds an instance from a key.
"""

from __future__ import annotations

from typing import Any, ClassVar  # noqa: F401 - ClassVar: see below

from ..errors import ParameterError, UnknownNameError
from .base import MembershipFunction
from .bumps import Bell, Cosine, Gaussian, Spike, TwoSidedGaussian
from .linear import PiecewiseLinear, Ramp, Rectangle, Singleton, Trapezoid, Triangle
from .shoulders import Concave, DifferenceOfSigmoids, PiShape, ProductOfSigmoids, Sigmoid, SShape, ZShape

# The doctest of register_membership defines a dataclass in this module's namespace under
# ``from __future__ import annotations``: dataclasses resolve its string annotation
# "ClassVar[...]" here, so the name must exist here (as it did in the one-file module).
__all__ = ["MEMBERSHIP_FUNCTIONS", "membership_from_params", "register_membership"]


MEMBERSHIP_FUNCTIONS: dict[str, type[MembershipFunction]] = {
    cls.key: cls
    for cls in (
        Triangle,
        Trapezoid,
        PiecewiseLinear,
        Singleton,
        Gaussian,
        TwoSidedGaussian,
        Bell,
        Sigmoid,
        DifferenceOfSigmoids,
        ProductOfSigmoids,
        SShape,
        ZShape,
        PiShape,
        Ramp,
        Rectangle,
        Spike,
        Cosine,
        Concave,
    )
}
"""Registry of membership-function classes by key, as written in rule-base files."""


def register_membership(cls: type[MembershipFunction]) -> type[MembershipFunction]:
    """Register a user membership-function class under ``cls.key``.

    Usable as a class decorator.  The class must be a frozen dataclass whose fields
    are its parameters, and define ``key``, ``parameter_names``, ``kernel`` and
    ``core_center``.  Registering the same class again does nothing.

    Parameters
    ----------
    cls : type
        A :class:`MembershipFunction` subclass.

    Returns
    -------
    type
        ``cls`` itself.

    Raises
    ------
    ParameterError
        If the key is empty or already taken by another class.

    Examples
    --------
    >>> from dataclasses import dataclass
    >>> from typing import ClassVar
    >>> from fuzzyslide.membership import (
    ...     MEMBERSHIP_FUNCTIONS, MembershipFunction, membership_from_params, register_membership)
    >>> @register_membership
    ... @dataclass(frozen=True)
    ... class Flat(MembershipFunction):
    ...     level: float
    ...     key: ClassVar[str] = "doc_flat"
    ...     parameter_names: ClassVar[tuple[str, ...]] = ("level",)
    ...     @staticmethod
    ...     def kernel(x, *parameters):
    ...         (level,) = parameters
    ...         return x * 0.0 + level
    ...     def core_center(self):
    ...         return 0.0
    >>> membership_from_params("doc_flat", [0.25])([1.0, 2.0]).tolist()
    [0.25, 0.25]
    >>> del MEMBERSHIP_FUNCTIONS["doc_flat"]  # leave the registry as it was
    """
    if not cls.key:
        raise ParameterError(f"{cls.__name__}: a registered membership function needs a 'key'")
    existing = MEMBERSHIP_FUNCTIONS.get(cls.key)
    if existing is not None and existing is not cls:
        raise ParameterError(f"membership key '{cls.key}' is already registered by {existing.__name__}")
    MEMBERSHIP_FUNCTIONS[cls.key] = cls
    return cls


def membership_from_params(
    shape: str, parameters: list[Any] | tuple[Any, ...], *, height: float = 1.0
) -> MembershipFunction:
    """Build a membership function from its registry key and positional parameters.

    Parameters
    ----------
    shape : str
        A key of :data:`MEMBERSHIP_FUNCTIONS`.
    parameters : list or tuple
        Positional parameters in the class's order; for ``piecewise_linear`` a list
        of ``[x, y]`` pairs.
    height : float, default 1.0
        Height of the function, in (0, 1]; keyword-only.

    Returns
    -------
    MembershipFunction
        An instance of the registered class.

    Raises
    ------
    UnknownNameError
        If ``shape`` is not registered.
    ParameterError
        If the parameter count or values are wrong.

    Examples
    --------
    >>> from fuzzyslide.membership import membership_from_params
    >>> membership_from_params("triangle", [0, 1, 2])
    Triangle(height=1.0, left=0.0, peak=1.0, right=2.0)
    >>> membership_from_params("piecewise_linear", [[0, 0], [1, 1]], height=0.5)([1.0]).tolist()
    [0.5]
    """
    cls = MEMBERSHIP_FUNCTIONS.get(shape)
    if cls is None:
        known = ", ".join(sorted(MEMBERSHIP_FUNCTIONS))
        raise UnknownNameError(f"unknown membership shape '{shape}'; expected one of: {known}")
    if cls is PiecewiseLinear:
        return PiecewiseLinear(tuple(tuple(p) for p in parameters), height=height)
    expected = len(cls.parameter_names)
    if len(parameters) != expected:
        names = ", ".join(cls.parameter_names)
        raise ParameterError(
            f"{cls.__name__}: expected {expected} parameters ({names}), but got {len(parameters)}: {list(parameters)}"
        )
    return cls(*parameters, height=height)
