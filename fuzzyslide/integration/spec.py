"""Integration schemes by name: ``"exact"``, ``"linspace:N"``, ``"midpoint:N"``.

:func:`parse_integration` reads a scheme's text (as written in a rule-base file or passed
to the engine) into an :class:`Integration`, whose :meth:`~Integration.nodes` are the
sample points of the sampled schemes.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from .._typing import FloatArray
from ..errors import ParameterError

__all__ = ["MAX_INTEGRATION_SAMPLES", "Integration", "parse_integration"]


MAX_INTEGRATION_SAMPLES = 1_000_000
"""Largest ``N`` of ``linspace:N`` and ``midpoint:N`` (a file's ``integration`` could otherwise
ask for gigabytes).  A thousand times fuzzylite's default (1000) and ten times the finest
the test suite uses: the sampling error falls as 1/N**2, so at this N it is about 1e-12 of
the output range, where ``exact`` is the right scheme.  One output's table of node degrees
is then 8 MB per term, and the engine's chunking keeps one evaluation to a few of those."""


@dataclass(frozen=True)
class Integration:
    """A parsed integration scheme.

    Made by :func:`parse_integration`; ``str()`` gives the scheme's text back.

    Parameters
    ----------
    kind : {"exact", "linspace", "midpoint"}
        The scheme.
    samples : int, default 0
        Number of samples of a sampled scheme (0 for ``exact``).

    Examples
    --------
    >>> from fuzzyslide.integration import Integration
    >>> scheme = Integration("linspace", 5)
    >>> str(scheme)
    'linspace:5'
    >>> scheme.nodes(0.0, 1.0).tolist()
    [0.0, 0.25, 0.5, 0.75, 1.0]
    """

    kind: Literal["exact", "linspace", "midpoint"]
    samples: int = 0

    def __str__(self) -> str:
        return self.kind if self.kind == "exact" else f"{self.kind}:{self.samples}"

    def nodes(self, low: float, high: float) -> FloatArray:
        """Sample points of a sampled scheme on ``[low, high]``, shape ``(samples,)``.

        Parameters
        ----------
        low : float
            Lower end of the universe.
        high : float
            Upper end of the universe.

        Returns
        -------
        ndarray, shape (samples,)
            ``linspace``: both ends included; ``midpoint``: the midpoints of
            ``samples`` equal divisions.

        Raises
        ------
        ValueError
            For the ``exact`` scheme, which has no fixed nodes.

        Examples
        --------
        >>> from fuzzyslide.integration import Integration
        >>> Integration("midpoint", 4).nodes(0.0, 1.0).tolist()
        [0.125, 0.375, 0.625, 0.875]
        """
        if self.kind == "linspace":
            return np.linspace(low, high, self.samples)
        if self.kind == "midpoint":
            dx = (high - low) / self.samples
            return np.asarray(low + (np.arange(self.samples) + 0.5) * dx, dtype=np.float64)
        raise ValueError("the exact scheme has no fixed nodes")


def parse_integration(text: str | Integration) -> Integration:
    """Parse ``"exact"``, ``"linspace:N"`` or ``"midpoint:N"``.

    Case and surrounding spaces are ignored.

    Parameters
    ----------
    text : str or Integration
        The scheme; an :class:`Integration` is returned as it is.

    Returns
    -------
    Integration
        The parsed scheme.

    Raises
    ------
    ParameterError
        On anything else, or a sample count that is too small (``linspace`` needs
        at least 2, ``midpoint`` at least 1) or above
        :data:`MAX_INTEGRATION_SAMPLES`.

    Examples
    --------
    >>> from fuzzyslide.integration import parse_integration
    >>> parse_integration("midpoint:1000")
    Integration(kind='midpoint', samples=1000)
    >>> str(parse_integration(" Exact "))
    'exact'
    >>> try:
    ...     parse_integration("linspace:1")
    ... except ValueError as exc:  # ParameterError
    ...     print(exc)
    integration 'linspace:1': expected at least 2 samples, but got 1
    """
    if isinstance(text, Integration):
        return text
    spec = str(text).strip().lower()
    if spec == "exact":
        return Integration("exact")
    kind, _, count = spec.partition(":")
    digits = count.strip()
    if kind in ("linspace", "midpoint") and digits.isascii() and digits.isdigit():
        minimum = 2 if kind == "linspace" else 1
        # Compared as text first: int() of thousands of digits is slow, then refused by Python.
        if len(digits.lstrip("0")) > len(str(MAX_INTEGRATION_SAMPLES)) or int(digits) > MAX_INTEGRATION_SAMPLES:
            shown = digits if len(digits) <= 30 else f"{digits[:12]}...({len(digits)} digits)"
            raise ParameterError(
                f"integration '{kind}:{shown}': expected at most {MAX_INTEGRATION_SAMPLES} samples "
                f"(MAX_INTEGRATION_SAMPLES; use 'exact' for more accuracy), but got {shown}"
            )
        samples = int(digits)
        if samples < minimum:
            raise ParameterError(f"integration '{text}': expected at least {minimum} samples, but got {samples}")
        return Integration(kind, samples)  # type: ignore[arg-type]
    raise ParameterError(f"integration must be 'exact', 'linspace:N' or 'midpoint:N', but got {text!r}")
