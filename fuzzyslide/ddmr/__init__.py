"""The HDFSMC of a differential-drive mobile robot (the paper's application), built on fuzzyslide.

This subpackage imports the library; the library never imports it.

- :mod:`~fuzzyslide.ddmr.model` -- robot parameters (Table 5), the dynamic model (2)-(8),
  the uncertainties of eq. (23);
- :mod:`~fuzzyslide.ddmr.npc` -- the nonlinear position controller (10)-(13);
- :mod:`~fuzzyslide.ddmr.scenarios` -- the paper's four simulations and their metrics.
"""

from __future__ import annotations

from .model import RobotParameters
from .scenarios import SCENARIOS, ScenarioResult, run_scenario

__all__ = ["SCENARIOS", "RobotParameters", "ScenarioResult", "run_scenario"]
