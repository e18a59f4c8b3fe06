"""Interoperability with python-control: the FSMC and the fuzzy maps as I/O systems, plants back.

python-control (``control``, version 0.10 or later) is an optional dependency: install it
with ``pip install "fuzzyslide[control]"``.  This module imports without it; each function
imports it when called, and says how to install it if it is missing.

- :func:`to_nlsys`: a :class:`~fuzzyslide.fsmc.FuzzySlidingModeController` as a
  discrete-time ``control.NonlinearIOSystem``, input the error (or the reference and the
  measurement), output the control, states the controller's memory
  (:attr:`~fuzzyslide.fsmc.FuzzySlidingModeController.state`; the zero state is a freshly
  reset controller);
- :func:`map_to_nlsys`: a fuzzy map (any :class:`~fuzzyslide.maps.FuzzyMap`: a rule base, a
  lookup table, a map of one's own) as a static system;
- :func:`plant_from_iosys`: a continuous python-control system (``StateSpace``,
  ``TransferFunction``, ``NonlinearIOSystem``) as the plant callback ``f(t, x, u, params)``
  of :func:`fuzzyslide.simulate.simulate`;
- :func:`discretize`: a continuous plant as a discrete-time system over one sample with
  the input held (zero-order hold), so that it can be interconnected with the discrete
  controller;
- :func:`equivalent_pid_tf`: the controller's small-signal equivalent PID as a
  discrete-time transfer function.

The pieces: :mod:`~fuzzyslide.control_interop.systems` (fuzzyslide to python-control),
:mod:`~fuzzyslide.control_interop.plants` (python-control to fuzzyslide) and
:mod:`~fuzzyslide.control_interop.support` (the on-demand import and the shared checks);
every name is importable from :mod:`fuzzyslide.control_interop` itself.

**Mixing a discrete controller with a continuous plant.**  python-control's
``interconnect`` refuses systems of different timebases (a discrete controller and a
continuous plant have "incompatible timebases"), so the plant is sampled first, with the
controller's output held over each sample, as in :func:`fuzzyslide.simulate.simulate`:
:func:`discretize` does it exactly for a linear plant (``control.c2d(sys, dt, "zoh")``,
the matrix exponential) and, for a nonlinear one, by integrating the continuous plant over
each sample with python-control's own ``input_output_response`` (``scipy``'s ``DOP853``,
relative tolerance 1e-12 by default).  The loop is then discrete and
``control.input_output_response`` steps it sample by sample.  The same loop simulated by
:func:`fuzzyslide.simulate.simulate` with an accurate integrator
(``method="scipy:DOP853", rtol=1e-12, atol=1e-14``, or RK4 with many substeps) gives the
same trajectories to better than 1e-9 (``tests/test_control_interop.py`` measures it on a
DC motor and an inverted pendulum).

The error is ``e = r - y`` (reference minus measurement); see
:meth:`~fuzzyslide.fsmc.FuzzySlidingModeController.describe` for the sign convention.
python-control settles an interconnection's signals by iterating until they stop
changing; a NaN never compares equal to itself, so a NaN signal inside an interconnection
is reported by python-control as an algebraic loop.  The controller's ``on_nonfinite``
policy still applies to the system on its own, to the inputs it is given: note that
``input_output_response`` reads its input array by linear interpolation, also at the
sample times, where ``0 × NaN`` makes a NaN sample spread to the next one.

Examples
--------
A first-order plant ``dy/dt = -y + u`` under an FSMC that knows its sample time, the
plant sampled with the controller's output held, the loop closed by signal names
(``r`` in; the controller's ``y`` is the plant's output ``y``, the plant's ``u`` the
controller's output ``u``):

>>> import control
>>> import numpy as np
>>> from fuzzyslide import load_shipped
>>> from fuzzyslide.fsmc import FuzzySlidingModeController
>>> controller = FuzzySlidingModeController(load_shipped("hdfsmc-table1"), kp=1.0, ki=2.0, gs=0.5, gds=0.05,
...                                         gu=4.0, sample_time=0.05)
>>> fsmc = to_nlsys(controller, inputs=("r", "y"))  # e = r - y; output "u"
>>> plant = discretize(control.ss(-1.0, 1.0, 1.0, 0.0, inputs="u", outputs="y", name="plant"), 0.05)
>>> loop = control.interconnect([fsmc, plant], inputs="r", outputs=["y", "u"])
>>> T = np.arange(201) * 0.05
>>> response = control.input_output_response(loop, T, np.ones_like(T))
>>> round(float(response.outputs[0, -1]), 6)  # y(10 s): the integral has removed the error
1.0
"""

from __future__ import annotations

# INSTALL_HINT is importable from here as before the split, though not in __all__.
from .plants import IOSystemPlant, discretize, plant_from_iosys
from .support import INSTALL_HINT as INSTALL_HINT
from .systems import equivalent_pid_tf, map_to_nlsys, to_nlsys

__all__ = [
    "IOSystemPlant",
    "discretize",
    "equivalent_pid_tf",
    "map_to_nlsys",
    "plant_from_iosys",
    "to_nlsys",
]
