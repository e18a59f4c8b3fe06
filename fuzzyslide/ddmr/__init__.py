"""The HDFSMC of a differential-drive mobile robot (the paper's application), built on fuzzyslide.

This subpackage imports the library; the library never imports it (its command line
imports :mod:`~fuzzyslide.ddmr.command`, by name, from
:data:`fuzzyslide.cli.registry.APPLICATIONS`).

- :mod:`~fuzzyslide.ddmr.model` -- robot parameters (Table 5), the dynamic model (2)-(8),
  the uncertainties of eq. (23);
- :mod:`~fuzzyslide.ddmr.npc` -- the nonlinear position controller (10)-(13);
- :mod:`~fuzzyslide.ddmr.baselines` -- a PI velocity loop and a boundary-layer SMC to compare with;
- :mod:`~fuzzyslide.ddmr.scenarios` -- the paper's four simulations;
- :mod:`~fuzzyslide.ddmr.metrics` -- what a run is measured by;
- :mod:`~fuzzyslide.ddmr.montecarlo` -- many perturbed robots at once;
- :mod:`~fuzzyslide.ddmr.report` -- the metrics table, CSV, JSON and figures;
- :mod:`~fuzzyslide.ddmr.command` -- the ``fuzzyslide ddmr`` command.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from .model import RobotParameters
    from .scenarios import SCENARIOS, ScenarioResult, run_scenario

__all__ = ["SCENARIOS", "RobotParameters", "ScenarioResult", "run_scenario"]

_HOMES = {
    "SCENARIOS": "scenarios",
    "RobotParameters": "model",
    "ScenarioResult": "scenarios",
    "run_scenario": "scenarios",
}
"""Where the re-exported names live: imported on first use, so that building the command line's
parser (which imports :mod:`~fuzzyslide.ddmr.command`) does not import the simulation."""


def __getattr__(name: str) -> Any:
    if name in _HOMES:
        return getattr(importlib.import_module(f".{_HOMES[name]}", __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted({*globals(), *__all__})
