"""Smooth bumps around a centre: Gaussian, two-sided Gaussian, generalized bell, spike, raised cosine.

Each has a centre of degree 1 and a width scale (a sigma, a half-width); far out in
units of a tiny width a degree is its limit, 0, computed quietly.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from .._typing import FloatArray
from ..errors import ParameterError
from .base import MembershipFunction

__all__ = ["Bell", "Cosine", "Gaussian", "Spike", "TwoSidedGaussian"]


@dataclass(frozen=True)
class Gaussian(MembershipFunction):
    """Gaussian ``exp(-(x - mean)^2 / (2 sigma^2))``.

    MATLAB ``gaussmf [sigma c]`` = ``Gaussian(c, sigma)``.

    Parameters
    ----------
    mean : float
        Centre, where the degree is 1.
    sigma : float
        Standard deviation, ``sigma > 0``.
    height : float, default 1.0
        Height of the whole function, in (0, 1]; keyword-only.

    Raises
    ------
    ParameterError
        If a parameter is not finite, ``sigma <= 0``, or ``height`` is outside (0, 1].

    Examples
    --------
    >>> import math
    >>> from fuzzyslide.membership import Gaussian
    >>> g = Gaussian(0.0, 1.0)
    >>> float(g(0.0))
    1.0
    >>> math.isclose(float(g(1.0)), math.exp(-0.5))
    True
    """

    mean: float
    sigma: float

    key: ClassVar[str] = "gaussian"
    parameter_names: ClassVar[tuple[str, ...]] = ("mean", "sigma")

    def _validate(self) -> None:
        if self.sigma <= 0:
            raise ParameterError(f"Gaussian: expected sigma > 0, but got sigma={self.sigma}")

    @staticmethod
    def kernel(x: FloatArray, *parameters: FloatArray) -> FloatArray:
        mean, sigma = parameters
        with np.errstate(over="ignore"):  # far out in units of a tiny sigma: exp(-inf) = 0, the limit
            result: FloatArray = np.exp(-0.5 * ((x - mean) / sigma) ** 2)
        return result

    def core_center(self) -> float:
        return self.mean

    def characteristic_points(self) -> tuple[float, ...]:
        return (self.mean - self.sigma, self.mean, self.mean + self.sigma)


@dataclass(frozen=True)
class TwoSidedGaussian(MembershipFunction):
    """Two Gaussian flanks with a flat top of 1 between their means.

    The flank ``(left_mean, left_sigma)`` applies left of ``left_mean``, 1 between
    the means, the flank ``(right_mean, right_sigma)`` right of ``right_mean``.
    MATLAB ``gauss2mf [sig1 c1 sig2 c2]``; fuzzylite ``GaussianProduct``.  If
    ``left_mean > right_mean`` the top is below 1, as in both peers.

    Parameters
    ----------
    left_mean : float
        Centre of the left flank.
    left_sigma : float
        Standard deviation of the left flank, ``> 0``.
    right_mean : float
        Centre of the right flank.
    right_sigma : float
        Standard deviation of the right flank, ``> 0``.
    height : float, default 1.0
        Height of the whole function, in (0, 1]; keyword-only.

    Raises
    ------
    ParameterError
        If a parameter is not finite, a sigma is not positive, or ``height`` is
        outside (0, 1].

    Examples
    --------
    >>> import numpy as np
    >>> from fuzzyslide.membership import TwoSidedGaussian
    >>> g = TwoSidedGaussian(0.0, 1.0, 2.0, 1.0)
    >>> print(np.round(g([-1.0, 0.0, 1.0, 2.0, 3.0]), 6))
    [0.606531 1.       1.       1.       0.606531]
    """

    left_mean: float
    left_sigma: float
    right_mean: float
    right_sigma: float

    key: ClassVar[str] = "two_sided_gaussian"
    parameter_names: ClassVar[tuple[str, ...]] = (
        "left_mean",
        "left_sigma",
        "right_mean",
        "right_sigma",
    )

    def _validate(self) -> None:
        for name in ("left_sigma", "right_sigma"):
            if getattr(self, name) <= 0:
                raise ParameterError(f"TwoSidedGaussian: expected {name} > 0, but got {getattr(self, name)}")

    @staticmethod
    def kernel(x: FloatArray, *parameters: FloatArray) -> FloatArray:
        left_mean, left_sigma, right_mean, right_sigma = parameters
        with np.errstate(over="ignore"):  # exp(-inf) = 0, as for Gaussian
            left = np.where(x < left_mean, np.exp(-0.5 * ((x - left_mean) / left_sigma) ** 2), 1.0)
            right = np.where(x > right_mean, np.exp(-0.5 * ((x - right_mean) / right_sigma) ** 2), 1.0)
        result: FloatArray = left * right
        return result

    def core_center(self) -> float:
        return 0.5 * (self.left_mean + self.right_mean)

    def characteristic_points(self) -> tuple[float, ...]:
        return (
            self.left_mean - self.left_sigma,
            self.left_mean,
            self.right_mean,
            self.right_mean + self.right_sigma,
        )


@dataclass(frozen=True)
class Bell(MembershipFunction):
    """Generalized bell ``1 / (1 + |(x - center) / width|^(2 slope))``.

    MATLAB ``gbellmf [a b c]`` = ``Bell(center=c, width=a, slope=b)``.

    Parameters
    ----------
    center : float
        Centre, where the degree is 1.
    width : float
        Half-width at degree 0.5, ``> 0``.
    slope : float
        Steepness of the sides, ``> 0``.
    height : float, default 1.0
        Height of the whole function, in (0, 1]; keyword-only.

    Raises
    ------
    ParameterError
        If a parameter is not finite, ``width`` or ``slope`` is not positive, or
        ``height`` is outside (0, 1].

    Examples
    --------
    >>> from fuzzyslide.membership import Bell
    >>> Bell(center=0.0, width=2.0, slope=1.0)([0.0, 2.0, 4.0]).tolist()
    [1.0, 0.5, 0.2]
    """

    center: float
    width: float
    slope: float

    key: ClassVar[str] = "bell"
    parameter_names: ClassVar[tuple[str, ...]] = ("center", "width", "slope")

    def _validate(self) -> None:
        if self.width <= 0:
            raise ParameterError(f"Bell: expected width > 0, but got width={self.width}")
        if self.slope <= 0:
            raise ParameterError(f"Bell: expected slope > 0, but got slope={self.slope}")

    @staticmethod
    def kernel(x: FloatArray, *parameters: FloatArray) -> FloatArray:
        center, width, slope = parameters
        with np.errstate(over="ignore"):  # far out in units of a tiny width: 1 / (1 + inf) = 0, the limit
            result: FloatArray = 1.0 / (1.0 + np.abs((x - center) / width) ** (2.0 * slope))
        return result

    def core_center(self) -> float:
        return self.center

    def characteristic_points(self) -> tuple[float, ...]:
        return (self.center - self.width, self.center, self.center + self.width)


@dataclass(frozen=True)
class Spike(MembershipFunction):
    """Spike ``exp(-|10 (x - center) / width|)``.

    fuzzylite's ``Spike``.

    Parameters
    ----------
    center : float
        Where the degree is 1.
    width : float
        Width scale, ``> 0``: the degree is ``exp(-1)`` at ``center ± width / 10``.
    height : float, default 1.0
        Height of the whole function, in (0, 1]; keyword-only.

    Raises
    ------
    ParameterError
        If a parameter is not finite, ``width <= 0``, or ``height`` is outside (0, 1].

    Examples
    --------
    >>> import math
    >>> from fuzzyslide.membership import Spike
    >>> spike = Spike(0.0, 10.0)
    >>> float(spike(0.0))
    1.0
    >>> math.isclose(float(spike(1.0)), math.exp(-1.0))
    True
    """

    center: float
    width: float

    key: ClassVar[str] = "spike"
    parameter_names: ClassVar[tuple[str, ...]] = ("center", "width")

    def _validate(self) -> None:
        if self.width <= 0:
            raise ParameterError(f"Spike: expected width > 0, but got width={self.width}")

    @staticmethod
    def kernel(x: FloatArray, *parameters: FloatArray) -> FloatArray:
        center, width = parameters
        with np.errstate(over="ignore"):  # far out in units of a tiny width: exp(-inf) = 0 (never inf * 0)
            result: FloatArray = np.exp(-(np.abs(x - center) / width) * 10.0)
        return result

    def core_center(self) -> float:
        return self.center

    def characteristic_points(self) -> tuple[float, ...]:
        return (self.center - self.width, self.center, self.center + self.width)


@dataclass(frozen=True)
class Cosine(MembershipFunction):
    """Raised cosine ``(1 + cos(2 pi (x - center) / width)) / 2``, 0 outside one period.

    Non-zero on ``[center - width/2, center + width/2]``.  fuzzylite's ``Cosine``.

    Parameters
    ----------
    center : float
        Where the degree is 1.
    width : float
        Width of the support, ``> 0``.
    height : float, default 1.0
        Height of the whole function, in (0, 1]; keyword-only.

    Raises
    ------
    ParameterError
        If a parameter is not finite, ``width <= 0``, or ``height`` is outside (0, 1].

    Examples
    --------
    >>> import numpy as np
    >>> from fuzzyslide.membership import Cosine
    >>> print(np.round(Cosine(0.0, 2.0)([0.0, 0.5, 1.0, 2.0]), 12))
    [1.  0.5 0.  0. ]
    """

    center: float
    width: float

    key: ClassVar[str] = "cosine"
    parameter_names: ClassVar[tuple[str, ...]] = ("center", "width")

    def _validate(self) -> None:
        if self.width <= 0:
            raise ParameterError(f"Cosine: expected width > 0, but got width={self.width}")

    @staticmethod
    def kernel(x: FloatArray, *parameters: FloatArray) -> FloatArray:
        center, width = parameters
        inside = np.abs(x - center) <= 0.5 * width
        with np.errstate(over="ignore", invalid="ignore"):  # outside a tiny width: cos(inf), not used
            result: FloatArray = np.where(inside, 0.5 * (1.0 + np.cos(2.0 * np.pi * ((x - center) / width))), 0.0)
        return result

    def core_center(self) -> float:
        return self.center

    def characteristic_points(self) -> tuple[float, ...]:
        return (self.center - 0.5 * self.width, self.center, self.center + 0.5 * self.width)
