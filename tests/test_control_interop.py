"""The FSMC in the control ecosystem (issue 17): python-control systems, the equivalent PID, the sample time.

- :mod:`fuzzyslide.control_interop`: the controller as a discrete ``NonlinearIOSystem`` is the
  controller (bit for bit, every option); the same closed loop simulated by python-control and
  by :func:`fuzzyslide.simulate.simulate` agrees to 1e-9 on the DC motor (linear, sampled
  exactly with ``c2d``) and on an inverted pendulum (nonlinear, sampled by python-control's own
  integration; fuzzyslide's side integrates independently with RK4); plants the other way.
- :meth:`FuzzySlidingModeController.equivalent_pid`: its gains agree with finite differences of
  the closed-loop control law around the origin to 1e-6, for lookup tables and for a Mamdani
  rule base whose first-order behaviour at the origin is linear (product/product/sum); for the
  min/max Mamdani rule base of the paper, which is not differentiable at the origin, along the
  axes, where its slopes are defined, and the reported nonlinearity is its 1/3.  fuzzyslide has
  no Takagi-Sugeno systems yet, so there is no Sugeno map to test.
- ``sample_time``: :meth:`~FuzzySlidingModeController.step`, ``simulate`` and ``to_nlsys`` refuse
  a sample time that is not the controller's, naming both.
"""

from __future__ import annotations

import contextlib
import copy
import io
import re
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import fuzzyslide
from fuzzyslide.control_interop import (
    IOSystemPlant,
    discretize,
    equivalent_pid_tf,
    map_to_nlsys,
    plant_from_iosys,
    to_nlsys,
)
from fuzzyslide.engine import MamdaniSystem
from fuzzyslide.errors import ParameterError
from fuzzyslide.fsmc import DecentralizedFSMC, FuzzySlidingModeController, decoupled
from fuzzyslide.simulate import simulate

control = pytest.importorskip("control")

AGREEMENT = 1e-9  # the bar for the two simulations of one loop
PID_AGREEMENT = 1e-6  # the bar for the equivalent PID against finite differences


def _table1() -> MamdaniSystem:
    system = fuzzyslide.load_shipped("hdfsmc-table1")
    assert isinstance(system, MamdaniSystem)
    return system


def _additive() -> MamdaniSystem:
    """Table 1's rules with product conjunction and implication and sum aggregation: a Mamdani
    map whose first-order behaviour at the origin is linear (min/max's is not)."""
    table1 = _table1()
    return MamdaniSystem(
        table1.inputs,
        table1.outputs,
        table1.rules,
        conjunction="product",
        implication="product",
        aggregation="sum",
        name="table1-additive",
    )


def _controller(fuzzy_map: Any = None, **options: Any) -> FuzzySlidingModeController:
    settings: dict[str, Any] = {
        "kp": 10.0,
        "ki": 15.0,
        "gs": 0.1,
        "gds": 0.01,
        "gu": 24.0,
        "saturation": 24.0,
        "derivative": "filtered",
        "time_constant": 0.01,
    }
    settings.update(options)
    return FuzzySlidingModeController(fuzzy_map if fuzzy_map is not None else _table1(), **settings)


# ------------------------------------------------------------------------------ without python-control


def test_the_library_imports_without_python_control_and_the_interop_says_how_to_install_it(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """The module imports python-control only when a function is called (the import above did not)."""
    monkeypatch.setitem(sys.modules, "control", None)  # `import control` now raises ImportError
    with pytest.raises(ImportError, match=r'pip install "fuzzyslide\[control\]"'):
        to_nlsys(_controller(), dt=1e-3)
    with pytest.raises(ImportError, match=r"python-control >= 0\.10"):
        plant_from_iosys(object())


# ------------------------------------------------------------------------------ the controller as a system


CONFIGURATIONS = [
    pytest.param({}, id="filtered"),
    pytest.param({"derivative": "difference", "time_constant": 0.0}, id="difference"),
    pytest.param({"error_filter": 0.004}, id="error-filter"),
    pytest.param({"mode": "lookup"}, id="compiled-lookup"),
    pytest.param({"saturation": None, "gu": 60.0}, id="no-saturation"),
]


@pytest.mark.parametrize("options", CONFIGURATIONS)
@pytest.mark.slow
def test_the_system_is_the_controller_bit_for_bit(options: dict[str, Any]) -> None:
    """Its outputs are the controller's steps and its states the controller's state, from a reset."""
    ts = 1e-3
    controller = _controller(**options)
    system = to_nlsys(controller, dt=ts)
    errors = np.random.default_rng(7).uniform(-3.0, 3.0, 60) * np.linspace(1.0, 0.01, 60)
    response = control.input_output_response(system, np.arange(errors.size) * ts, errors)
    controller.reset()
    states, outputs = [], []
    for e in errors:
        states.append(controller.state)
        outputs.append(controller.step(float(e), dt=ts))
    np.testing.assert_array_equal(response.outputs, np.array(outputs))
    np.testing.assert_array_equal(response.states.T, np.array(states))
    assert response.states[:, 0].tolist() == [0.0] * 6  # the zero state is a freshly reset controller


def test_the_system_holds_a_nan_error_as_the_controller_does() -> None:
    ts = 1e-3
    errors = np.array([1.0, 0.5, np.nan, np.nan, 0.25, 0.0])
    system = to_nlsys(_controller(), dt=ts)
    response = control.input_output_response(system, np.arange(errors.size) * ts, errors)
    # python-control reads the inputs by linear interpolation, 0 x NaN included: the NaN spreads to
    # the next sample (inputs [1, 0.5, nan, nan, nan, 0]); the system holds what it was given.
    applied = np.asarray(response.inputs)
    assert np.isnan(applied[2:5]).all()
    controller = _controller()
    expected = [controller.step(float(e), dt=ts) for e in applied]
    np.testing.assert_array_equal(response.outputs, expected)
    assert response.outputs[2] == response.outputs[3] == response.outputs[4] == response.outputs[1]  # held


def test_two_inputs_are_the_reference_and_the_measurement() -> None:
    ts = 1e-3
    system = to_nlsys(_controller(), dt=ts, inputs=("r", "omega"), output="V", name="k")
    assert system.input_labels == ["r", "omega"] and system.output_labels == ["V"] and system.name == "k"
    assert system.state_labels == list(FuzzySlidingModeController.STATE_NAMES)
    r, y = np.full(20, 1.0), np.linspace(0.0, 0.9, 20)
    both = control.input_output_response(system, np.arange(20) * ts, [r, y]).outputs
    error = control.input_output_response(to_nlsys(_controller(), dt=ts), np.arange(20) * ts, r - y).outputs
    np.testing.assert_array_equal(np.ravel(both), np.ravel(error))


def test_to_nlsys_leaves_the_controller_alone_and_checks_its_arguments() -> None:
    controller = _controller(sample_time=1e-3)
    controller.step(0.5)
    before = controller.state
    system = to_nlsys(controller)  # dt: the controller's
    assert system.dt == 1e-3 and system.isdtime(strict=True)
    control.input_output_response(system, np.arange(5) * 1e-3, np.ones(5))
    np.testing.assert_array_equal(controller.state, before)
    with pytest.raises(ParameterError, match=r"sample_time=0\.001 s, but got dt=0\.002"):
        to_nlsys(controller, dt=2e-3)
    with pytest.raises(ParameterError, match="expected dt"):
        to_nlsys(_controller())
    with pytest.raises(ParameterError, match="size=None"):
        to_nlsys(_controller(size=2), dt=1e-3)
    with pytest.raises(ParameterError, match="one name"):
        to_nlsys(_controller(), dt=1e-3, inputs=("r", "y", "z"))
    with pytest.raises(ParameterError, match="not among the inputs"):
        to_nlsys(_controller(), dt=1e-3, inputs=("e",), output="e")


# ------------------------------------------------------------------------------ maps and plants


@pytest.mark.parametrize("name", ["hdfsmc-table1", "paper-table2"])
def test_a_map_as_a_static_system_is_the_map(name: str) -> None:
    fuzzy_map = fuzzyslide.load_shipped(name)
    system = map_to_nlsys(fuzzy_map, name="F", inputs=["a", "b"])
    assert system.nstates == 0 and system.dt is None and system.input_labels == ["a", "b"]
    points = np.random.default_rng(3).uniform(-1.2, 1.2, (25, 2))
    inputs = fuzzy_map.input_names
    for a, b in points:
        expected = fuzzy_map.evaluate({inputs[0]: a, inputs[1]: b})[fuzzy_map.output_names[0]]
        assert system.output(0.0, [], [a, b])[0] == pytest.approx(float(expected), abs=1e-15)
    with pytest.raises(ParameterError, match="input and 1 output names"):
        map_to_nlsys(fuzzy_map, inputs=["a"])


class _Product:
    """``y = a b`` on [-2, 2]², and its two halves: a FuzzyMap of one's own (two outputs), neither a
    rule base nor a table."""

    input_names = ("a", "b")
    output_names = ("y", "half")
    input_ranges = ((-2.0, 2.0), (-2.0, 2.0))

    def evaluate(self, inputs: Any) -> dict[str, Any]:
        a, b = np.broadcast_arrays(np.asarray(inputs["a"], float), np.asarray(inputs["b"], float))
        return {"y": a * b, "half": 0.5 * a * b}

    def point_function(self, output: str | None = None) -> Any:
        factor = 0.5 if output == "half" else 1.0
        return lambda a, b: factor * a * b


def test_a_map_of_ones_own_as_a_static_system_and_in_a_controller() -> None:
    product = _Product()
    system = map_to_nlsys(product, name="P")
    assert system.input_labels == ["a", "b"] and system.output_labels == ["y", "half"]
    assert system.output(0.0, [], [1.5, -0.5]).tolist() == [-0.75, -0.375]
    with pytest.raises(ParameterError, match=re.escape("map_to_nlsys: expected a FuzzyMap (a MamdaniSystem")):
        map_to_nlsys({"a": 1.0})  # type: ignore[arg-type]
    with pytest.raises(ParameterError, match=re.escape("one output (ū), but it has 2: y, half")):
        FuzzySlidingModeController(product, kp=1.0, ki=0.0, gs=1.0, gds=0.0, gu=1.0)

    class Plane(_Product):  # one output: u = s̄ + ds̄ / 2
        output_names = ("u",)

        def point_function(self, output: str | None = None) -> Any:
            return lambda s, ds: s + 0.5 * ds

        def evaluate(self, inputs: Any) -> dict[str, Any]:
            s, ds = np.broadcast_arrays(np.asarray(inputs["a"], float), np.asarray(inputs["b"], float))
            return {"u": s + 0.5 * ds}

    controller = FuzzySlidingModeController(Plane(), kp=2.0, ki=10.0, gs=0.1, gds=0.01, gu=5.0, sample_time=0.01)
    fsmc = to_nlsys(controller)
    response = control.input_output_response(fsmc, np.arange(4) * 0.01, np.ones(4))
    assert response.outputs.tolist() == pytest.approx([controller.step(1.0) for _ in range(4)], abs=1e-15)


def test_plants_from_python_control_systems() -> None:
    a, b, c = np.array([[0.0, 1.0], [-4.0, -0.4]]), np.array([[0.0], [1.0]]), np.array([[1.0, 0.0]])
    linear = plant_from_iosys(control.ss(a, b, c, 0.0, states=["x", "v"], inputs="F", outputs="x"))
    assert isinstance(linear, IOSystemPlant) and linear.state_labels == ["x", "v"]
    x = np.array([[1.0, 2.0], [-1.0, 0.5]])
    np.testing.assert_allclose(linear(0.0, x, np.array([3.0, 0.0])), x @ a.T + np.array([[3.0], [0.0]]) @ b.T)
    nonlinear = plant_from_iosys(
        control.nlsys(lambda t, x, u, p: a @ x + b @ u, lambda t, x, u, p: c @ x, states=2, inputs=1, outputs=1)
    )
    np.testing.assert_allclose(nonlinear(0.0, x, np.array([3.0, 0.0])), linear(0.0, x, np.array([3.0, 0.0])))
    np.testing.assert_allclose(nonlinear.output(0.0, x), linear.output(0.0, x))
    transfer = plant_from_iosys(control.tf([1.0], [1.0, 0.4, 4.0]))  # the same dynamics, another realization
    result = simulate(transfer, [0.0, 0.0], lambda t, x: 1.0, duration=20.0, sample_time=0.05, substeps=4)
    assert float(transfer.output(20.0, result.x[-1])[0]) == pytest.approx(0.25, abs=5e-3)  # the DC gain 1/4
    with pytest.raises(ParameterError, match="continuous-time"):
        plant_from_iosys(control.ss(a, b, c, 0.0, dt=0.1))
    with pytest.raises(ParameterError, match="StateSpace, TransferFunction or NonlinearIOSystem"):
        plant_from_iosys("plant")


def test_discretize_samples_exactly_or_with_python_controls_integration() -> None:
    a, b = np.array([[0.0, 1.0], [-4.0, -0.4]]), np.array([[0.0], [1.0]])
    linear = control.ss(a, b, np.eye(2), 0.0)
    exact = discretize(linear, 0.1)
    assert exact.dt == 0.1 and discretize(exact, 0.1) is exact
    sampled = discretize(control.nlsys(lambda t, x, u, p: a @ x + b @ u, None, states=2, inputs=1), 0.1)
    x0 = np.array([1.0, -0.5])
    np.testing.assert_allclose(sampled.dynamics(0.0, x0, [2.0]), exact.A @ x0 + exact.B[:, 0] * 2.0, atol=1e-12)
    with pytest.raises(ParameterError, match=r"sampled at dt=0\.2"):
        discretize(exact, 0.2)
    with pytest.raises(ParameterError, match="expected dt > 0"):
        discretize(linear, 0.0)


# ------------------------------------------------------------------------------ the same loop both ways


MOTOR = {"J": 0.01, "b": 0.1, "K": 0.01, "R": 1.0, "L": 0.5}  # examples/dc_motor.py's motor
LOAD_TIME, LOAD = 2.0, 0.01


def _motor() -> Any:
    """The DC motor of examples/dc_motor.py as a python-control system: inputs V and the load torque."""
    j, b, k, r, inductance = (MOTOR[n] for n in ("J", "b", "K", "R", "L"))
    a = [[-b / j, k / j], [-k / inductance, -r / inductance]]
    inputs = [[0.0, -1.0 / j], [1.0 / inductance, 0.0]]
    return control.ss(
        a, inputs, [[1.0, 0.0]], 0.0, inputs=["V", "load"], outputs=["omega"], states=["omega", "i"], name="motor"
    )


def _both_ways_motor(mode: str, duration: float) -> tuple[Any, Any]:
    ts = 1e-3
    controller = _controller(mode=mode, sample_time=ts)
    loop = control.interconnect(
        [to_nlsys(controller, inputs=("r", "omega"), output="V"), discretize(_motor(), ts)],
        inputs=["r", "load"],
        outputs=["omega", "V"],
    )
    t = np.arange(round(duration / ts) + 1) * ts
    response = control.input_output_response(loop, t, [np.ones_like(t), np.where(t >= LOAD_TIME, LOAD, 0.0)])
    plant = plant_from_iosys(_motor())
    own = copy.deepcopy(controller)
    own.reset()

    def law(time: float, x: np.ndarray) -> np.ndarray:
        return np.array([own.step(1.0 - x[0]), LOAD if time >= LOAD_TIME else 0.0])

    result = simulate(
        plant,
        [0.0, 0.0],
        law,
        duration=duration,
        sample_time=ts,
        method="scipy:DOP853",
        rtol=1e-12,
        atol=1e-14,
        controllers=[own],
    )
    return response, result


@pytest.mark.slow
@pytest.mark.parametrize("mode", ["lookup", "inference"])
def test_the_dc_motor_loop_simulated_both_ways_agrees_to_1e_9(mode: str) -> None:
    response, result = _both_ways_motor(mode, 3.0)
    speed_gap = np.abs(response.states[6:].T - result.x).max()
    voltage_gap = np.abs(response.outputs[1, :-1] - result.u[:, 0]).max()
    assert speed_gap < AGREEMENT and voltage_gap < AGREEMENT, (speed_gap, voltage_gap)
    assert abs(result.x[-1, 0] - 1.0) < 0.01  # and the loop does something: it holds the speed after the load


PENDULUM = {"M": 1.0, "m": 0.1, "l": 0.5, "b": 0.1, "g": 9.81}  # kg, kg, m, N s/m, m/s²


def _pendulum_rhs(t: float, x: np.ndarray, u: np.ndarray, p: dict[str, float]) -> np.ndarray:
    """A pendulum (point mass m at l) on a cart (mass M, viscous friction b); θ from upright."""
    velocity, theta, omega = x[..., 1], x[..., 2], x[..., 3]
    force = np.asarray(u)[..., 0]
    s, c = np.sin(theta), np.cos(theta)
    den = p["M"] + p["m"] * s * s
    push = force - p["b"] * velocity + p["m"] * p["l"] * s * omega * omega
    acceleration = (push - p["m"] * p["g"] * s * c) / den
    angular = (-c * push + (p["M"] + p["m"]) * p["g"] * s) / (p["l"] * den)
    return np.stack([velocity, acceleration, omega, angular], axis=-1)


def _pendulum() -> Any:
    return control.nlsys(
        _pendulum_rhs,
        lambda t, x, u, p: x,
        inputs=["F"],
        outputs=["p", "v", "theta", "omega"],
        states=["p", "v", "theta", "omega"],
        params=dict(PENDULUM),
        name="pendulum",
    )


@pytest.mark.slow
@pytest.mark.parametrize("mode", ["inference", "lookup"])
def test_the_pendulum_loop_simulated_both_ways_agrees_to_1e_9(mode: str) -> None:
    """Nonlinear: python-control samples the plant with its own integration (solve_ivp's DOP853 to
    rtol 1e-12, atol 1e-14, per sample); fuzzyslide integrates with 100 fixed RK4 steps per
    10 ms sample (h = 1e-4 s, a global error of order h⁴ times the plant's fifth derivatives:
    about 1e-14 here), an independent integrator.  Both are far inside 1e-9 of the exact
    sampled trajectory, so their difference is too; measured: about 1e-13."""
    ts, duration = 0.01, 2.0
    controller = _controller(
        mode=mode, kp=-5.0, ki=-2.0, gs=0.5, gds=0.02, gu=20.0, saturation=20.0, time_constant=0.02, sample_time=ts
    )
    loop = control.interconnect(
        [to_nlsys(controller, inputs=("r", "theta"), output="F"), discretize(_pendulum(), ts)],
        inputs=["r"],
        outputs=["p", "v", "theta", "omega", "F"],
    )
    t = np.arange(round(duration / ts) + 1) * ts
    x0 = [0.0, 0.0, 0.2, 0.0]
    response = control.input_output_response(loop, t, 0.0, initial_state=[0.0] * 6 + x0)
    plant = plant_from_iosys(_pendulum())
    own = copy.deepcopy(controller)
    own.reset()
    result = simulate(
        plant, x0, lambda time, x: own.step(0.0 - x[2]), duration=duration, sample_time=ts, substeps=100,
        controllers=[own],
    )  # fmt: skip
    state_gap = np.abs(response.outputs[:4].T - result.x).max()
    force_gap = np.abs(response.outputs[4, :-1] - result.u).max()
    assert state_gap < AGREEMENT and force_gap < AGREEMENT, (state_gap, force_gap)
    assert abs(result.x[-1, 2]) < 0.01 < abs(result.x[0, 2])  # the angle was brought back upright


# ------------------------------------------------------------------------------ the equivalent PID


START = np.array([0.0, 0.0, 0.0, 0.0, 1.0, 0.0])  # at rest at the origin, past the first sample


def _pid_response(pid: Any, errors: np.ndarray, ts: float) -> np.ndarray:
    """A discrete PID from rest: backward-Euler integral, filtered backward difference, error filter."""
    integral = derivative = previous = filtered = 0.0
    outputs = []
    for e in errors:
        if pid.error_filter > 0:
            filtered += ts / (pid.error_filter + ts) * (e - filtered)
            e = filtered
        integral += ts * e
        raw = (e - previous) / ts
        previous = e
        tau = pid.derivative_time_constant
        derivative = derivative + ts / (tau + ts) * (raw - derivative) if tau > 0 else raw
        outputs.append(pid.kp_eq * e + pid.ki_eq * integral + pid.kd_eq * derivative)
    return np.array(outputs)


def _law(controller: FuzzySlidingModeController, errors: np.ndarray, ts: float) -> np.ndarray:
    controller.reset()
    controller.set_state(START)
    return np.array([controller.step(float(e), dt=ts) for e in errors])


def _finite_difference(controller: FuzzySlidingModeController, errors: np.ndarray, ts: float, eps: float) -> Any:
    """d u / d ε of the law's response to ε·errors at ε = 0 (central differences)."""
    return (_law(controller, eps * errors, ts) - _law(controller, -eps * errors, ts)) / (2.0 * eps)


DERIVATIVES = [
    pytest.param({"derivative": "difference", "time_constant": 0.0}, id="difference"),
    pytest.param({}, id="filtered"),
    pytest.param({"error_filter": 0.005}, id="filtered+error-filter"),
    pytest.param({"kp": -4.0, "ki": -30.0, "gds": 0.05}, id="negative-gains"),
]
MAPS = [
    pytest.param("paper-table2", "lookup", id="lookup"),
    pytest.param("hdfsmc-table1", "lookup", id="compiled-lookup"),
    pytest.param("additive", "inference", id="mamdani-product-sum"),
]


@pytest.mark.parametrize(("map_name", "mode"), MAPS)
@pytest.mark.parametrize("options", DERIVATIVES)
@pytest.mark.slow
def test_the_equivalent_pid_is_the_laws_finite_differences(
    map_name: str, mode: str, options: dict[str, Any]
) -> None:
    """The law's response to small random errors, by central differences, is the PID's: every gain,
    the derivative filter and the error filter, sample by sample."""
    ts = 1e-3
    fuzzy_map = _additive() if map_name == "additive" else fuzzyslide.load_shipped(map_name)
    controller = _controller(fuzzy_map, mode=mode, **options)
    pid = controller.equivalent_pid()
    assert pid.nonlinearity < 1e-9
    errors = np.random.default_rng(11).uniform(-1.0, 1.0, 40)
    expected = _pid_response(pid, errors, ts)
    measured = _finite_difference(controller, errors, ts, 1e-8)
    gap = np.abs(measured - expected).max() / np.abs(expected).max()
    assert gap < PID_AGREEMENT, gap


def test_the_min_max_rule_base_is_its_pid_along_the_axes_only() -> None:
    """Table 1 (minimum, maximum, centroid) is not differentiable at the origin: the slopes along
    s̄ and along ds̄ exist and are the PID's, between the axes the map is 4/3 steeper."""
    ts = 1e-3
    errors = np.random.default_rng(5).uniform(-1.0, 1.0, 40)
    # gds = 0: ds̄ = 0 throughout, the law moves along the s̄ axis: a PI controller.
    pi = _controller(gds=0.0)
    pid = pi.equivalent_pid()
    assert pid.kd_eq == 0.0 and pid.f_s == pytest.approx(1.5, abs=1e-9)
    measured = _finite_difference(pi, errors, ts, 1e-8)
    expected = _pid_response(pid, errors, ts)
    assert np.abs(measured - expected).max() / np.abs(expected).max() < PID_AGREEMENT
    # the previous surface value moves ds̄ alone: du/ds_prev = -gu gds F_ds α / Ts
    controller = _controller()
    pid = controller.equivalent_pid()
    alpha = ts / (0.01 + ts)
    derivatives = []
    for sign in (1.0, -1.0):
        controller.set_state(START + sign * 1e-7 * np.eye(6)[1])
        derivatives.append(controller.step(0.0, dt=ts))
    slope = (derivatives[0] - derivatives[1]) / 2e-7
    assert slope == pytest.approx(-24.0 * 0.01 * pid.f_ds * alpha / ts, rel=PID_AGREEMENT)
    assert pid.nonlinearity == pytest.approx(1.0 / 3.0, abs=1e-6)
    assert "not differentiable at the origin" in controller.describe()


def test_the_equivalent_pid_transfer_function_is_the_small_signal_system() -> None:
    """python-control's view: the nonlinear system driven by a small input, divided by its size, is
    the equivalent PID's transfer function's response."""
    ts = 1e-3
    controller = _controller(fuzzyslide.load_shipped("paper-table2"), error_filter=0.003, sample_time=ts)
    t = np.arange(50) * ts
    errors = np.sin(40.0 * t) + 0.3
    eps = 1e-7
    response = control.input_output_response(to_nlsys(controller), t, eps * errors, initial_state=START)
    linear = control.forced_response(equivalent_pid_tf(controller), t, errors)
    np.testing.assert_allclose(response.outputs / eps, linear.outputs, rtol=0, atol=1e-6 * np.abs(linear.outputs).max())


def test_a_lookup_tables_slopes_are_exact_and_a_kink_is_reported() -> None:
    rows = np.array([-1.0, 0.0, 0.5, 1.0])
    values = np.outer([-1.0, 0.0, 1.0, 1.2], [1.0, 1.0])  # slope 1 on the left, 2 on the right
    table = fuzzyslide.LookupTable("s", "ds", "u", rows, np.array([-1.0, 1.0]), values)
    controller = FuzzySlidingModeController(table, kp=1.0, ki=0.0, gs=1.0, gds=1.0, gu=2.0)
    pid = controller.equivalent_pid()
    assert pid.slope_s == (1.0, 2.0) and pid.slope_ds == (0.0, 0.0) and pid.f_s == 1.5
    assert pid.kp_eq == 3.0 and pid.map_range == (-1.0, 1.2) and (pid.u_min, pid.u_max) == (-2.0, 2.4)
    assert pid.nonlinearity == pytest.approx(1.0 / 3.0)
    assert "a kink along s̄: slope 1 on the left, 2 on the right" in controller.describe()
    with pytest.raises(ParameterError, match=r"step < 0\.1"):
        controller.equivalent_pid(step=0.5)


# ------------------------------------------------------------------------------ the sample time


def test_a_controller_that_knows_its_sample_time_refuses_another() -> None:
    controller = _controller(sample_time=1e-3)
    assert controller.sample_time == 1e-3
    first = controller.step(0.5)
    controller.reset()
    assert controller.step(0.5, dt=1e-3) == first
    assert controller.step(0.5, dt=1e-3 * (1 + 1e-12)) is not None  # equal within 1e-9
    with pytest.raises(ParameterError, match=r"sample_time=0\.001 s, but got dt=0\.002"):
        controller.step(0.5, dt=2e-3)
    with pytest.raises(ParameterError, match="expected dt"):
        _controller().step(0.5)  # variable steps: dt at every sample
    assert _controller().step(0.5, dt=1e-3) == first  # the default: variable steps, as before
    with pytest.raises(ParameterError, match=r"expected sample_time > 0 \(finite, s\) or None"):
        _controller(sample_time=0.0)
    with pytest.raises(ParameterError, match="one sample_time"):
        DecentralizedFSMC([_controller(sample_time=1e-3), _controller()], decoupled(np.eye(2)))
    pair = DecentralizedFSMC([_controller(sample_time=1e-3), _controller(sample_time=1e-3)], decoupled(np.eye(2)))
    assert pair.sample_time == 1e-3 and pair.step([0.5, 0.5]).shape == (2,)


def test_simulate_checks_the_controllers_sample_time() -> None:
    controller = _controller(sample_time=1e-3)

    def plant(t: float, x: np.ndarray, u: np.ndarray, p: Any) -> np.ndarray:
        return -x + u

    def law(t: float, x: np.ndarray) -> float:
        return float(controller.step(1.0 - x[0]))

    simulate(plant, [0.0], law, duration=0.01, sample_time=1e-3, controllers=[controller])
    with pytest.raises(ParameterError, match=r"sample_time=0\.01 s, but controller 1 .* sample_time=0\.001 s"):
        simulate(plant, [0.0], law, duration=0.1, sample_time=1e-2, controllers=[controller])
    law.sample_time = 1e-3  # type: ignore[attr-defined]  # a law that says its sample time
    with pytest.raises(ParameterError, match=r"but the law has sample_time=0\.001 s"):
        simulate(plant, [0.0], law, duration=0.1, sample_time=1e-2)
    with pytest.raises(ParameterError, match="has none"):
        simulate(plant, [0.0], law, duration=0.1, sample_time=1e-3, controllers=[object()])
    variable = _controller()  # sample_time None: nothing to check
    simulate(plant, [0.0], lambda t, x: variable.step(1.0 - x[0], dt=1e-2), duration=0.1, sample_time=1e-2,
             controllers=[variable])  # fmt: skip


def test_the_controller_file_takes_a_sample_time(tmp_path: Any) -> None:
    fuzzyslide.save(_table1(), tmp_path / "table1.toml")
    lines = ['rulebase = "table1.toml"', "kp = 10.0", "ki = 15.0", "gs = 0.1", "gds = 0.01", "gu = 24.0"]
    (tmp_path / "c.toml").write_text("\n".join([*lines, "sample_time = 0.001"]) + "\n")
    assert FuzzySlidingModeController.from_file(tmp_path / "c.toml").sample_time == 0.001


def test_the_state_of_a_batch_round_trips() -> None:
    controller = _controller(size=3, error_filter=0.002)
    controller.step(np.array([1.0, np.nan, -1.0]), dt=1e-3)  # the second instance has not begun
    saved = controller.state
    assert saved.shape == (3, 6) and saved[:, 4].tolist() == [1.0, 0.0, 1.0]
    first = controller.step(np.array([0.5, 0.2, 0.1]), dt=1e-3)
    controller.set_state(saved)
    np.testing.assert_array_equal(controller.step(np.array([0.5, 0.2, 0.1]), dt=1e-3), first)
    with pytest.raises(ParameterError, match=r"shape \(3, 6\)"):
        controller.set_state(np.zeros(6))


# ------------------------------------------------------------------------------ the design guide


@pytest.mark.slow
def test_the_design_guides_numbers_are_what_its_code_prints() -> None:
    """docs/user-guide/design-guide.md: each python block, run in order in one namespace, prints
    the text block that follows it."""
    page = (Path(__file__).resolve().parents[1] / "docs" / "user-guide" / "design-guide.md").read_text()
    pairs = re.findall(r"```python\n(.*?)```\n\n```text\n(.*?)```", page, flags=re.DOTALL)
    assert len(pairs) == 5
    namespace: dict[str, Any] = {}
    for code, shown in pairs:
        printed = io.StringIO()
        with contextlib.redirect_stdout(printed):
            exec(compile(code, "design-guide.md", "exec"), namespace)
        assert printed.getvalue().rstrip("\n") == shown.rstrip("\n")
