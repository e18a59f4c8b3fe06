"""fuzzyslide as python-control systems: the controller, a fuzzy map, the equivalent PID.

:func:`to_nlsys` makes a :class:`~fuzzyslide.fsmc.FuzzySlidingModeController` a
discrete-time ``control.NonlinearIOSystem`` whose state is the controller's memory;
:func:`map_to_nlsys` makes any :class:`~fuzzyslide.maps.FuzzyMap` a static one;
:func:`equivalent_pid_tf` gives the controller's small-signal PID as a discrete transfer
function.
"""

from __future__ import annotations

import copy
from collections.abc import Sequence
from typing import Any

import numpy as np

from .._typing import FloatArray
from ..errors import ParameterError
from ..fsmc import FuzzySlidingModeController
from ..maps import FuzzyMap
from .support import _control, _controller_dt, _names

__all__ = ["equivalent_pid_tf", "map_to_nlsys", "to_nlsys"]


def to_nlsys(
    controller: FuzzySlidingModeController,
    *,
    dt: float | None = None,
    name: str = "fsmc",
    inputs: Sequence[str] = ("e",),
    output: str = "u",
) -> Any:
    """A controller as a discrete-time ``control.NonlinearIOSystem``.

    The system's state is the controller's memory, in the order of
    :attr:`~fuzzyslide.fsmc.FuzzySlidingModeController.STATE_NAMES` (the integral, the
    previous surface value and derivative, the error filter, whether a first sample was
    taken, the last output): the zero state is a freshly reset controller.  Its update
    and output functions step a private copy of the controller from the given state
    (:meth:`~fuzzyslide.fsmc.FuzzySlidingModeController.set_state`, then
    :meth:`~fuzzyslide.fsmc.FuzzySlidingModeController.step`), so the system and
    ``controller.step`` cannot disagree: the same surface, derivative (difference or
    filtered), error filter, scalings, map, saturation and ``on_nonfinite`` policy.  The
    output has direct feedthrough (``u[k]`` depends on the error at ``k``), as the
    controller's has.  The controller given is not modified.

    Parameters
    ----------
    controller
        A one-instance controller (``size=None``).
    dt
        The sample time (s); None (default): the controller's ``sample_time``.  Given
        with a controller that has one, the two must agree.
    name
        The system's name (its signals are ``name.e``, ``name.u``, ...).
    inputs
        One name: the input is the error ``e``.  Two names: the reference and the
        measurement, ``e = r - y`` (for example ``("r", "omega")`` to connect to a plant
        output ``omega`` by name).
    output
        The name of the output, the control.

    Returns
    -------
    control.NonlinearIOSystem
        Discrete time, ``dt`` the sample time, 6 states, 1 or 2 inputs, 1 output.

    Raises
    ------
    ParameterError
        If the controller is not a one-instance :class:`~fuzzyslide.fsmc.FuzzySlidingModeController`,
        ``dt`` is missing, not > 0 or not the controller's ``sample_time``, or the names
        are not as above.
    ImportError
        If python-control (>= 0.10) is not installed.

    Examples
    --------
    A step of the error through the system is the controller's own step:

    >>> from fuzzyslide.fsmc import FuzzySlidingModeController
    >>> from fuzzyslide.lookup import LookupTable
    >>> import control
    >>> identity = LookupTable("s", "ds", "u", np.array([-1.0, 1.0]), np.array([-1.0, 1.0]),
    ...                        np.array([[-1.0, -1.0], [1.0, 1.0]]))
    >>> controller = FuzzySlidingModeController(identity, kp=2.0, ki=10.0, gs=0.1, gds=0.0, gu=5.0)
    >>> system = to_nlsys(controller, dt=0.01)
    >>> system.nstates, system.input_labels, system.output_labels, system.dt
    (6, ['e'], ['u'], 0.01)
    >>> response = control.input_output_response(system, np.arange(3) * 0.01, np.ones(3))
    >>> response.outputs.round(12).tolist()  # 5 (0.1 (2 + 10 (0.01 k)))
    [1.05, 1.1, 1.15]
    >>> [round(controller.step(1.0, dt=0.01), 12) for _ in range(3)]
    [1.05, 1.1, 1.15]
    """
    owner = "to_nlsys"
    control = _control()
    if not isinstance(controller, FuzzySlidingModeController):
        raise ParameterError(
            f"{owner}: expected a FuzzySlidingModeController, but got {type(controller).__name__}"
        )
    if controller.size is not None:
        raise ParameterError(
            f"{owner}: expected a one-instance controller (size=None), but got size={controller.size}"
        )
    sample_time = _controller_dt(controller, dt, owner)
    input_names = _names(inputs, "inputs", owner)
    if len(input_names) not in (1, 2):
        raise ParameterError(
            f"{owner}: expected inputs one name (the error) or two (the reference, the measurement), "
            f"but got {input_names!r}"
        )
    (output_name,) = _names(output, "output", owner) if isinstance(output, str) else [None]
    if output_name is None or output_name in input_names:
        raise ParameterError(f"{owner}: expected output a signal name not among the inputs, but got {output!r}")
    inner = copy.deepcopy(controller)
    inner.reset()
    two = len(input_names) == 2
    last: list[Any] = [None, None]  # (key, (state, output)): the update and output functions share a sample

    def evaluate(x: FloatArray, u: FloatArray) -> tuple[FloatArray, FloatArray]:
        x = np.asarray(x, dtype=np.float64)
        u = np.asarray(u, dtype=np.float64)
        key = (x.tobytes(), u.tobytes())
        if last[0] == key:
            result: tuple[FloatArray, FloatArray] = last[1]
            return result
        inner.set_state(x)
        error = float(u[0]) - float(u[1]) if two else float(u[0])
        out = inner.step(error, dt=sample_time)
        result = (inner.state, np.array([out], dtype=np.float64))
        last[0], last[1] = key, result
        return result

    def update(t: float, x: FloatArray, u: FloatArray, params: Any) -> FloatArray:
        return evaluate(x, u)[0]

    def outfcn(t: float, x: FloatArray, u: FloatArray, params: Any) -> FloatArray:
        return evaluate(x, u)[1]

    return control.nlsys(
        update,
        outfcn,
        inputs=input_names,
        outputs=[output_name],
        states=list(controller.STATE_NAMES),
        dt=sample_time,
        name=name,
    )


def map_to_nlsys(
    fuzzy_map: FuzzyMap,
    *,
    name: str | None = None,
    inputs: Sequence[str] | None = None,
    outputs: Sequence[str] | None = None,
) -> Any:
    """A fuzzy map as a static ``control.NonlinearIOSystem`` (no state, any timebase).

    Parameters
    ----------
    fuzzy_map : FuzzyMap
        Any :class:`~fuzzyslide.maps.FuzzyMap`: a rule base (any number of inputs and
        outputs), a lookup table (two inputs, one output) or a map of one's own.
        Evaluated as its ``evaluate`` does (a table clamps outside its grid; a rule
        base's inputs are clipped to their universes by the engine as usual).
    name
        The system's name; None: the map's name (``"fuzzy_map"`` if it has none).
    inputs, outputs
        Signal names; None: the map's own input and output names.

    Returns
    -------
    control.NonlinearIOSystem
        0 states, ``dt=None`` (connects to continuous and discrete systems alike).

    Raises
    ------
    ParameterError
        If ``fuzzy_map`` is not a :class:`~fuzzyslide.maps.FuzzyMap`, or the names do
        not match its inputs and outputs in number.
    ImportError
        If python-control (>= 0.10) is not installed.

    Examples
    --------
    >>> from fuzzyslide import load_shipped
    >>> system = map_to_nlsys(load_shipped("paper-table2"))
    >>> system.nstates, system.input_labels, system.output_labels
    (0, ['s', 'ds'], ['u'])
    >>> system.output(0.0, [], [0.2, 0.0]).round(12).tolist()  # the table's node
    [0.05]
    """
    owner = "map_to_nlsys"
    control = _control()
    if not isinstance(fuzzy_map, FuzzyMap):
        raise ParameterError(
            f"{owner}: expected a FuzzyMap (a MamdaniSystem, a LookupTable or a map of one's own with input_names, "
            f"output_names, input_ranges, evaluate and point_function), but got {type(fuzzy_map).__name__}"
        )
    own_inputs, own_outputs = list(fuzzy_map.input_names), list(fuzzy_map.output_names)
    input_names = own_inputs if inputs is None else _names(inputs, "inputs", owner)
    output_names = own_outputs if outputs is None else _names(outputs, "outputs", owner)
    if len(input_names) != len(own_inputs) or len(output_names) != len(own_outputs):
        raise ParameterError(
            f"{owner}: expected {len(own_inputs)} input and {len(own_outputs)} output names (the map's "
            f"{own_inputs} -> {own_outputs}), but got {input_names} -> {output_names}"
        )

    def outfcn(t: float, x: FloatArray, u: FloatArray, params: Any) -> FloatArray:
        values = np.asarray(u, dtype=np.float64).reshape(-1)
        result = fuzzy_map.evaluate(dict(zip(own_inputs, values.tolist(), strict=True)))
        return np.array([float(result[o]) for o in own_outputs], dtype=np.float64)

    label = name if name is not None else (getattr(fuzzy_map, "name", "") or "fuzzy_map")
    return control.nlsys(None, outfcn, inputs=input_names, outputs=output_names, dt=None, name=label)


def equivalent_pid_tf(
    controller: FuzzySlidingModeController,
    *,
    dt: float | None = None,
    name: str = "pid",
    input: str = "e",
    output: str = "u",
) -> Any:
    """The controller's small-signal equivalent PID as a discrete-time transfer function.

    From :meth:`~fuzzyslide.fsmc.FuzzySlidingModeController.equivalent_pid`, with the
    controller's own discretization (backward differences, ``p = (1 - z⁻¹) / Ts``)::

        C(z) = K_P + K_I Ts z / (z - 1) + K_D (z - 1) / ((τ + Ts) z - τ)

    times ``Ts z / ((τ_e + Ts) z - τ_e)`` with an error filter.  For small signals from a
    state at rest (a controller that has taken samples at the origin) the controller's
    response is this transfer function's; away from the origin they part where the map
    bends or saturates, which is the point of comparing them.

    Parameters
    ----------
    controller
        The controller.
    dt
        The sample time (s); None: the controller's ``sample_time``.
    name
        The system's name.
    input, output
        The names of the input (the error) and the output.

    Returns
    -------
    control.TransferFunction
        Discrete time, sample time ``dt``.

    Raises
    ------
    ParameterError
        If ``dt`` is missing, not > 0 or not the controller's ``sample_time``.
    ImportError
        If python-control (>= 0.10) is not installed.

    Examples
    --------
    A map ``ū = s̄`` with ``kp = 2``, ``ki = 10``, ``gs = 0.1``, ``gu = 5``: ``K_P = 1``,
    ``K_I = 5``, no derivative, so ``C(z) = 1 + 0.05 z / (z - 1)``:

    >>> from fuzzyslide.fsmc import FuzzySlidingModeController
    >>> from fuzzyslide.lookup import LookupTable
    >>> identity = LookupTable("s", "ds", "u", np.array([-1.0, 1.0]), np.array([-1.0, 1.0]),
    ...                        np.array([[-1.0, -1.0], [1.0, 1.0]]))
    >>> pid = equivalent_pid_tf(FuzzySlidingModeController(identity, kp=2.0, ki=10.0, gs=0.1, gds=0.0, gu=5.0),
    ...                         dt=0.01)
    >>> round(float(pid(1.0 + 1e-9).real) * 1e-9, 6)  # the integrator's pole at z = 1: K_I Ts / (z - 1)
    0.05
    >>> round(float(pid(-1.0).real), 12)  # 1 + 0.05 (-1) / (-2)
    1.025
    """
    control = _control()
    owner = "equivalent_pid_tf"
    if not isinstance(controller, FuzzySlidingModeController):
        raise ParameterError(
            f"{owner}: expected a FuzzySlidingModeController, but got {type(controller).__name__}"
        )
    ts = _controller_dt(controller, dt, owner)
    pid = controller.equivalent_pid()
    tau, tau_e = pid.derivative_time_constant, pid.error_filter
    total = control.tf([pid.kp_eq], [1.0], ts)
    if pid.ki_eq != 0.0:
        total = total + control.tf([pid.ki_eq * ts, 0.0], [1.0, -1.0], ts)
    if pid.kd_eq != 0.0:
        total = total + control.tf([pid.kd_eq, -pid.kd_eq], [tau + ts, -tau], ts)
    if tau_e > 0.0:
        total = total * control.tf([ts, 0.0], [tau_e + ts, -tau_e], ts)
    return control.tf(total.num[0][0], total.den[0][0], ts, inputs=[input], outputs=[output], name=name)
