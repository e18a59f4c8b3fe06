"""Shared test configuration: Hypothesis profiles, headless matplotlib, registry hygiene."""

from __future__ import annotations

import os
from collections.abc import Iterator

import matplotlib
import pytest
from hypothesis import HealthCheck, settings

matplotlib.use("Agg")

settings.register_profile(
    "ci", max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow], derandomize=True
)
settings.register_profile("dev", max_examples=30, deadline=None)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci" if os.environ.get("CI") else "dev"))


@pytest.fixture(autouse=True)
def _registries_unchanged() -> Iterator[None]:
    """Fail a test that leaves a global registry changed (python-control's config-leak guard)."""
    from fuzzyslide import defuzzify, hedges, membership, norms

    registries = [
        membership.MEMBERSHIP_FUNCTIONS,
        norms.T_NORMS,
        norms.S_NORMS,
        norms.IMPLICATIONS,
        norms.AGGREGATIONS,
        defuzzify.DEFUZZIFIERS,
        hedges.HEDGES,
    ]
    before = [dict(r) for r in registries]
    yield
    leaked = [i for i, (r, b) in enumerate(zip(registries, before, strict=True)) if dict(r) != b]
    for i in leaked:
        registries[i].clear()
        registries[i].update(before[i])
    assert not leaked, "a test left a registry modified"
