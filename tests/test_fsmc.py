"""The sliding surface, the FSMC (scalar, batch, modes) and the eq. (18) mappings."""

from __future__ import annotations

import math
import re
from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from fuzzyslide.errors import EvaluationError, ParameterError
from fuzzyslide.fsmc import (
    DecentralizedFSMC,
    FuzzySlidingModeController,
    SlidingSurface,
    decoupled,
    literal_eq18,
    sign_of_b_tilde,
)
from fuzzyslide.lookup import LookupTable, compile_lookup
from fuzzyslide.paper import paper_system

TS = 1e-3
ROUNDING = 1e-12
"""Recurrences against their closed forms: a few ulps per step over tens of steps."""


def test_integral_and_difference_against_closed_forms() -> None:
    kp, ki, a = 3.0, 2.0, 0.7
    surface = SlidingSurface(kp, ki)
    for k in range(1, 50):
        e = a * k * TS  # a ramp error
        s, ds = surface.update(e, TS)
        integral = a * TS**2 * k * (k + 1) / 2  # rectangle rule: Ts * sum of e_j
        assert float(surface.integral) == pytest.approx(integral, abs=ROUNDING)
        assert float(s) == pytest.approx(kp * e + ki * integral, abs=ROUNDING)
        # (s_k - s_{k-1}) / Ts = kp a + ki a k Ts; 0 at the first sample (Remark 2, docs/paper.md).
        assert float(ds) == pytest.approx(0.0 if k == 1 else kp * a + ki * a * k * TS, abs=1e-9)


def test_filtered_derivative_is_a_first_order_lag() -> None:
    tau = 0.01
    surface = SlidingSurface(1.0, 0.0, derivative="filtered", time_constant=tau)
    surface.update(0.0, TS)
    rate = 2.0  # s rises at 2 per second: the raw difference is 2 from the second sample on
    pole = tau / (tau + TS)
    for k in range(1, 40):
        _, ds = surface.update(rate * k * TS, TS)
        assert float(ds) == pytest.approx(rate * (1.0 - pole**k), abs=1e-9)
    surface.reset()
    assert float(surface.integral) == 0.0 and float(surface.s) == 0.0
    with pytest.raises(ParameterError, match="time_constant > 0"):
        SlidingSurface(1.0, 1.0, derivative="filtered")


def test_scaling_and_clipping() -> None:
    controller = FuzzySlidingModeController(
        paper_system(), kp=100.0, ki=0.0, gs=0.001, gds=0.02, gu=20.0, saturation=5.0
    )
    controller.step(30.0, dt=TS)  # s = 3000: s̄ clipped to 1, ds̄ = 0 (first sample)
    assert float(controller.s_bar) == 1.0 and float(controller.ds_bar) == 0.0
    assert float(controller.u_bar) == pytest.approx(float(paper_system().evaluate({"s": 1.0, "ds": 0.0})["u"]))
    assert float(controller.u) == 5.0  # 20 * 0.8 saturated
    controller.step(-30.0, dt=TS)  # ds = (-3000 - 3000) / Ts: clipped to -1
    assert float(controller.ds_bar) == -1.0 and float(controller.s_bar) == -1.0


def test_inference_and_lookup_agree_at_the_nodes() -> None:
    system = paper_system()
    live = FuzzySlidingModeController(system, kp=1, ki=0, gs=1, gds=1, gu=1, mode="inference")
    table = FuzzySlidingModeController(system, kp=1, ki=0, gs=1, gds=1, gu=1, mode="lookup")
    assert table.mode == "lookup" and live.mode == "inference"
    nodes = np.linspace(-1, 1, 11)
    s, ds = np.meshgrid(nodes, nodes, indexing="ij")
    np.testing.assert_allclose(table.fuzzy(s, ds), live.fuzzy(s, ds), atol=1e-12)
    given_table = FuzzySlidingModeController(compile_lookup(system), kp=1, ki=0, gs=1, gds=1, gu=1)
    assert given_table.mode == "lookup"
    with pytest.raises(ParameterError, match="needs a rule base"):
        FuzzySlidingModeController(compile_lookup(system), kp=1, ki=0, gs=1, gds=1, gu=1, mode="inference")


@given(st.integers(2, 6), st.integers(0, 2**31 - 1), st.sampled_from(["inference", "lookup"]))
@pytest.mark.slow
def test_batch_equals_scalar_controllers(n: int, seed: int, mode: str) -> None:
    system = paper_system()
    options = {"kp": 50.0, "ki": 5.0, "gs": 0.01, "gds": 0.002, "gu": 10.0, "saturation": 8.0, "mode": mode}
    batch = FuzzySlidingModeController(system, size=n, **options)
    singles = [FuzzySlidingModeController(system, **options) for _ in range(n)]
    errors = np.random.default_rng(seed).normal(0, 1, (30, n))
    for row in errors:
        together = batch.step(row, dt=TS)
        apart = [float(c.step(float(e), dt=TS)) for c, e in zip(singles, row, strict=True)]
        np.testing.assert_allclose(together, apart, atol=1e-12)


def test_eq18_mappings() -> None:
    coupling = np.array([[2.0, 1.0], [1.0, -3.0]])
    u = np.array([[0.5, -0.25], [-1.0, 2.0]])
    s = np.array([[1.0, -1.0], [-0.5, 0.1]])
    b = s @ coupling
    np.testing.assert_array_equal(sign_of_b_tilde(coupling)(u, s), np.abs(u) * np.sign(b))
    assert np.all(b * sign_of_b_tilde(coupling)(u, s) >= 0)  # the proof's condition, b̃_i u_i >= 0
    np.testing.assert_array_equal(literal_eq18(coupling)(u, s), u * np.sign(b))
    mix = [[0.5, 0.5], [0.5, -0.5]]
    np.testing.assert_allclose(decoupled(mix)(u, s), u @ np.array(mix).T)


def test_decentralized_channels() -> None:
    system = paper_system()
    options = {"kp": 10.0, "ki": 1.0, "gs": 0.05, "gds": 0.001, "gu": 2.0}
    first, second = (FuzzySlidingModeController(system, **options) for _ in range(2))
    alone = [FuzzySlidingModeController(system, **options) for _ in range(2)]
    controller = DecentralizedFSMC([first, second], decoupled([[0.5, 0.5], [0.5, -0.5]]), saturation=1.0)
    for e in np.random.default_rng(0).normal(0, 1, (10, 2)):
        commands = controller.step(e, dt=TS)
        u = np.array([float(c.step(float(x), dt=TS)) for c, x in zip(alone, e, strict=True)])
        np.testing.assert_allclose(commands, np.clip([0.5 * (u[0] + u[1]), 0.5 * (u[0] - u[1])], -1, 1), atol=1e-12)
    assert set(controller.signals) >= {"s1", "s2", "u_bar1", "u_bar2"}


def test_controller_file(tmp_path) -> None:  # type: ignore[no-untyped-def]
    from pathlib import Path

    from fuzzyslide.errors import RuleBaseError

    root = Path(__file__).resolve().parents[1]
    path = tmp_path / "c.toml"
    path.write_text(
        f'rulebase = "{root / "rulebases" / "hdfsmc-table1.toml"}"\nmode = "lookup"\n'
        "kp = 100.0\nki = 2.1\ngs = 0.001\ngds = 0.02\ngu = 20.0\n"
    )
    controller = FuzzySlidingModeController.from_file(path)
    assert controller.mode == "lookup" and controller.gu == 20.0
    path.write_text('rulebase = "x.toml"\nkp = 1.0\ncolour = 1\n')
    with pytest.raises(RuleBaseError) as info:
        FuzzySlidingModeController.from_file(path)
    assert "ki: missing key 'ki'" in str(info.value) and "colour: unknown key" in str(info.value)


@given(
    st.lists(st.floats(-10, 10) | st.just(0.0) | st.just(math.nan), min_size=2, max_size=2),
    st.lists(st.floats(-10, 10) | st.just(0.0), min_size=2, max_size=2),
)
def test_plain_float_twins_of_the_mappings_equal_the_array_mappings(u: list[float], s: list[float]) -> None:
    """DecentralizedFSMC steps one instance in floats with each mapping's ``scalar`` twin."""
    from fuzzyslide.fsmc import decoupled, literal_eq18, sign_of_b_tilde

    coupling = [[0.7, -0.2], [0.3, 0.9]]
    for mapping in (sign_of_b_tilde(coupling), literal_eq18(coupling), decoupled([[0.5, 0.5], [0.5, -0.5]])):
        expected = mapping(np.array(u), np.array(s))
        np.testing.assert_array_equal(mapping.scalar(u, s), expected)  # type: ignore[attr-defined]


# --- Validation and the non-finite policy (issue 13, "The controller") ---------------------------

PLANE = LookupTable("s", "ds", "u", np.array([-1.0, 1.0]), np.array([-1.0, 1.0]), np.array([[-1.0, 0.0], [0.0, 1.0]]))
"""ū = (s̄ + ds̄) / 2 on [-1, 1]², exactly: bilinear interpolation of a bilinear function."""

SMALL: dict[str, Any] = {"kp": 2.0, "ki": 10.0, "gs": 0.1, "gds": 1e-4, "gu": 5.0}
"""Gains that keep s̄ and ds̄ inside [-1, 1] (no clipping) for errors in [-1, 1] at Ts = 1 ms."""

OPTIONS = [
    {},
    {"derivative": "filtered", "time_constant": 0.01},
    {"error_filter": 0.005},
    {"derivative": "filtered", "time_constant": 0.01, "error_filter": 0.005},
]
NONFINITE = [math.nan, math.inf, -math.inf]


def _plane(**options: Any) -> FuzzySlidingModeController:
    return FuzzySlidingModeController(PLANE, **{**SMALL, **options})


def test_hold_against_the_closed_form() -> None:
    """One NaN under "hold" (the default): the last output again, then the recurrences go on
    as if the sample had never been taken (rectangle rule and difference over the kept samples)."""
    errors = [0.5, -0.25, math.nan, 0.75, 0.1]
    expected, integral, s_prev = [], 0.0, None
    for e in [0.5, -0.25, 0.75, 0.1]:  # the kept samples
        integral += TS * e
        s = 2.0 * e + 10.0 * integral
        ds = 0.0 if s_prev is None else (s - s_prev) / TS
        expected.append(5.0 * (0.1 * s + 1e-4 * ds) / 2.0)
        s_prev = s
    controller = _plane()
    assert controller.on_nonfinite == "hold"
    outputs, held = [], []
    for e in errors:
        outputs.append(controller.step(e, dt=TS))
        held.append(controller.held)
    assert outputs == pytest.approx([expected[0], expected[1], expected[1], expected[2], expected[3]], abs=ROUNDING)
    assert outputs[2] == outputs[1] and held == [False, False, True, False, False]
    assert controller.held_count == 1 and controller.signals["held"] is False
    assert float(controller.surface.integral) == pytest.approx(TS * (0.5 - 0.25 + 0.75 + 0.1), abs=ROUNDING)


@given(
    st.lists(st.floats(-1, 1) | st.sampled_from(NONFINITE), min_size=1, max_size=25),
    st.sampled_from(OPTIONS),
)
def test_a_held_sample_is_a_sample_never_taken(errors: list[float], options: dict[str, Any]) -> None:
    """Against a second controller fed the same errors without the non-finite ones: equal, bit for bit."""
    held, clean = _plane(**options), _plane(**options)
    last = 0.0  # before any finite sample, the held output is 0
    for e in errors:
        u = held.step(e, dt=TS)
        if math.isfinite(e):
            assert u == clean.step(e, dt=TS) and not held.held
            last = u
        else:
            assert u == last and held.held
    assert held.held_count == sum(not math.isfinite(e) for e in errors)
    assert held.surface.integral == clean.surface.integral and held.surface.s == clean.surface.s


@given(
    st.lists(st.lists(st.floats(-1, 1) | st.sampled_from(NONFINITE), min_size=3, max_size=3), min_size=1, max_size=15),
    st.sampled_from(OPTIONS),
)
def test_arrays_hold_only_the_nonfinite_instances(rows: list[list[float]], options: dict[str, Any]) -> None:
    """One robot's NaN touches no other: each instance is the scalar controller fed its own kept errors."""
    batch = _plane(size=3, **options)
    singles = [_plane(**options) for _ in range(3)]
    last = np.zeros(3)
    for row in rows:
        u = batch.step(np.array(row), dt=TS)
        bad = ~np.isfinite(row)
        np.testing.assert_array_equal(batch.held, bad)
        for i in range(3):
            if bad[i]:
                assert u[i] == last[i]
            else:
                assert u[i] == pytest.approx(singles[i].step(row[i], dt=TS), abs=ROUNDING)
        last = u
    assert batch.held_count.tolist() == [sum(not math.isfinite(r[i]) for r in rows) for i in range(3)]
    assert np.all(np.isfinite(batch.surface.integral))


def test_the_first_sample_held_then_the_derivative_starts_at_zero() -> None:
    """An instance whose first error is NaN starts at its first finite one: ds = 0 there."""
    batch = _plane(size=2, derivative="filtered", time_constant=0.01, error_filter=0.005)
    batch.step([0.5, math.nan], dt=TS)
    batch.step([0.5, 0.5], dt=TS)
    assert batch.ds[1] == 0.0 and batch.ds[0] != 0.0 and batch.held.tolist() == [False, False]
    assert batch.surface.filtered_error.tolist() == [0.5, 0.5]  # the filter starts at the first error


def test_raise_names_the_sample_and_leaves_the_state() -> None:
    controller, clean = _plane(on_nonfinite="raise"), _plane()
    for e in (0.5, -0.25):
        assert controller.step(e, dt=TS) == clean.step(e, dt=TS)
    with pytest.raises(EvaluationError, match=re.escape("the error at sample 3 is not finite: nan")):
        controller.step(math.nan, dt=TS)
    with pytest.raises(EvaluationError, match=re.escape("the error at sample 3 is not finite: -inf")):
        controller.step(-math.inf, dt=TS)
    assert controller.step(0.75, dt=TS) == clean.step(0.75, dt=TS)  # the refused samples changed nothing

    batch = _plane(size=3, on_nonfinite="raise")
    batch.step([0.1, 0.2, 0.3], dt=TS)
    message = "the error at sample 2 is not finite for instance 1 (inf), instance 2 (nan)"
    with pytest.raises(EvaluationError, match=re.escape(message)):
        batch.step([0.1, math.inf, math.nan], dt=TS)
    assert batch.surface.samples == 1 and batch.surface.integral.tolist() == pytest.approx([1e-4, 2e-4, 3e-4])

    channels = [_plane(on_nonfinite="raise") for _ in range(2)]
    controller = DecentralizedFSMC(channels, decoupled(np.eye(2)))
    with pytest.raises(EvaluationError, match=re.escape("channel 2: the error at sample 1 is not finite: nan")):
        controller.step([0.1, math.nan], dt=TS)
    assert [c.surface.samples for c in channels] == [0, 0]  # no channel took the sample
    batched = DecentralizedFSMC([_plane(size=2) for _ in range(2)], decoupled(np.eye(2)), on_nonfinite="raise")
    message = "channel 1: the error at sample 1 is not finite for instance 1 (nan)"
    with pytest.raises(EvaluationError, match=re.escape(message)):
        batched.step([[0.1, 0.2], [math.nan, 0.2]], dt=TS)


def test_propagate_poisons_the_integral() -> None:
    """Today's behaviour, chosen: NaN in, NaN out, and NaN from then on (the integral keeps it)."""
    controller = _plane(on_nonfinite="propagate")
    assert math.isfinite(controller.step(0.5, dt=TS))
    assert math.isnan(controller.step(math.nan, dt=TS))
    assert all(math.isnan(controller.step(0.5, dt=TS)) for _ in range(3))
    assert math.isnan(controller.surface.integral) and not controller.held and controller.held_count == 0
    controller.reset()
    assert controller.step(0.5, dt=TS) == _plane().step(0.5, dt=TS)
    batch, single = _plane(size=2, on_nonfinite="propagate"), _plane()
    batch.step([math.inf, 0.5], dt=TS)  # inf - inf next: NaN, without a numpy warning (warnings are errors here)
    single.step(0.5, dt=TS)
    u = batch.step([0.5, 0.5], dt=TS)
    assert math.isnan(u[0]) and u[1] == pytest.approx(single.step(0.5, dt=TS), abs=ROUNDING)


def test_decentralized_passes_the_policy_through() -> None:
    channels = [_plane(), _plane(on_nonfinite="raise")]
    assert DecentralizedFSMC(channels, decoupled(np.eye(2))).channels[1].on_nonfinite == "raise"  # None: kept
    controller = DecentralizedFSMC(channels, decoupled(np.eye(2)), on_nonfinite="hold")
    assert [c.on_nonfinite for c in channels] == ["hold", "hold"]
    assert [c.surface.on_nonfinite for c in channels] == ["hold", "hold"]
    first = controller.step([0.5, 0.25], dt=TS)
    second = controller.step([0.5, math.nan], dt=TS)
    assert second[1] == first[1] and controller.signals["held2"] and not controller.signals["held1"]
    assert np.all(np.isfinite(second))


@pytest.mark.parametrize("dt", [0.0, -1e-3, math.nan, math.inf, -math.inf, np.float64(0.0), "0.001", None])
@pytest.mark.parametrize("at_sample", [1, 2])
@pytest.mark.parametrize("size", [None, 3])
def test_dt_must_be_finite_and_positive(dt: Any, at_sample: int, size: int | None) -> None:
    """A ParameterError naming dt and its value, at any sample, scalar or array: no ZeroDivisionError, no warning."""
    shown = repr(float(dt)) if isinstance(dt, float) else repr(dt)
    error = 0.5 if size is None else np.full(size, 0.5)
    controller = _plane(size=size)
    surface = SlidingSurface(2.0, 1.0, size=size)
    decentralized = DecentralizedFSMC([_plane(size=size) for _ in range(2)], decoupled(np.eye(2)))
    errors = [0.5, 0.5] if size is None else np.full((size, 2), 0.5)
    if at_sample == 2:
        controller.step(error, dt=TS)
        surface.update(error, TS)
        decentralized.step(errors, dt=TS)
    message = re.escape(f"expected dt > 0 (finite, the sample time in s), but got dt={shown}")
    with pytest.raises(ParameterError, match=message):
        controller.step(error, dt=dt)
    with pytest.raises(ParameterError, match=message):
        surface.update(error, dt)
    with pytest.raises(ParameterError, match=message):
        decentralized.step(errors, dt=dt)
    assert controller.surface.samples == surface.samples == at_sample - 1  # nothing moved


BAD_PARAMETERS = [
    ({"kp": math.nan}, "expected kp finite, but got kp=nan"),
    ({"ki": math.inf}, "expected ki finite, but got ki=inf"),
    ({"kp": -2.0}, "expected kp and ki of the same sign"),
    ({"kp": 0.0, "ki": 0.0}, "expected kp or ki nonzero"),
    ({"gs": math.nan}, "expected gs > 0 (finite), but got gs=nan"),
    ({"gs": 0.0}, "expected gs > 0 (finite), but got gs=0.0"),
    ({"gds": -1e-4}, "expected gds >= 0 (finite), but got gds=-0.0001"),
    ({"gds": math.inf}, "expected gds >= 0 (finite), but got gds=inf"),
    ({"gu": -5.0}, "expected gu > 0 (finite), but got gu=-5.0"),
    ({"gu": math.nan}, "expected gu > 0 (finite), but got gu=nan"),
    ({"gu": "5"}, "expected gu a real number, but got gu='5' (str)"),
    ({"gs": True}, "expected gs a real number, but got gs=True (bool)"),
    ({"saturation": 0.0}, "expected saturation > 0 (finite) or None (no clip), but got saturation=0.0"),
    ({"saturation": -1.0}, "expected saturation > 0 (finite) or None (no clip), but got saturation=-1.0"),
    ({"saturation": math.inf}, "expected saturation > 0 (finite) or None (no clip), but got saturation=inf"),
    ({"saturation": math.nan}, "but got saturation=nan"),
    (
        {"derivative": "filtered"},
        "expected time_constant > 0 (finite) with derivative='filtered', but got time_constant=0.0",
    ),
    ({"derivative": "filtered", "time_constant": math.nan}, "but got time_constant=nan"),
    ({"derivative": "filtered", "time_constant": -0.01}, "but got time_constant=-0.01"),
    ({"time_constant": 0.01}, "expected time_constant = 0 with derivative='difference'"),
    ({"derivative": "central"}, "expected derivative 'difference' or 'filtered', but got derivative='central'"),
    ({"error_filter": -0.01}, "expected error_filter >= 0 (finite), but got error_filter=-0.01"),
    ({"error_filter": math.inf}, "expected error_filter >= 0 (finite), but got error_filter=inf"),
    ({"error_filter": math.nan}, "but got error_filter=nan"),
    ({"size": 0}, "expected size None (one instance) or an integer >= 1, but got size=0"),
    ({"size": 2.0}, "but got size=2.0"),
    ({"size": True}, "but got size=True"),
    (
        {"on_nonfinite": "ignore"},
        "expected on_nonfinite one of 'hold', 'raise', 'propagate', but got on_nonfinite='ignore'",
    ),
    ({"mode": "table"}, "expected mode 'inference' or 'lookup', but got mode='table'"),
    ({"mode": "inference"}, "mode='inference' needs a rule base"),
    ({"lookup_grid": 11}, "expected lookup_grid None: it is the grid a rule base is compiled on with mode='lookup'"),
]


@pytest.mark.parametrize(("overrides", "message"), BAD_PARAMETERS, ids=[str(o) for o, _ in BAD_PARAMETERS])
def test_parameters_are_checked_when_the_controller_is_built(overrides: dict[str, Any], message: str) -> None:
    with pytest.raises(ParameterError, match=re.escape(message)) as info:
        _plane(**overrides)
    assert str(info.value).startswith("FuzzySlidingModeController: ")


def test_every_problem_at_once_and_the_surface_and_the_policy_setter() -> None:
    with pytest.raises(ParameterError) as info:
        _plane(gs=math.nan, gu=-1.0, ki=math.inf, on_nonfinite="skip")
    assert [p.split(",")[0] for p in str(info.value).removeprefix("FuzzySlidingModeController: ").split("; ")] == [
        "expected gs > 0 (finite)",
        "expected gu > 0 (finite)",
        "expected ki finite",
        "expected on_nonfinite one of 'hold'",
    ]
    for kwargs, message in [
        ({"kp": math.nan}, "SlidingSurface: expected kp finite, but got kp=nan"),
        ({"time_constant": 0.01}, "expected time_constant = 0 with derivative='difference'"),
        ({"derivative": "filtered", "time_constant": math.inf}, "but got time_constant=inf"),
        ({"size": -1}, "but got size=-1"),
        ({"on_nonfinite": None}, "but got on_nonfinite=None"),
    ]:
        with pytest.raises(ParameterError, match=re.escape(message)):
            SlidingSurface(**{"kp": 1.0, "ki": 1.0, **kwargs})
    controller = _plane()
    with pytest.raises(ParameterError, match="on_nonfinite one of"):
        controller.on_nonfinite = "skip"  # type: ignore[assignment]
    assert controller.on_nonfinite == "hold"
    controller.on_nonfinite = "propagate"
    assert controller.surface.on_nonfinite == "propagate"


def test_the_lookup_grid_is_checked() -> None:
    system = paper_system()
    for grid in (1, (11, 1), "11", (11, 11, 11), 11.0):
        with pytest.raises(ParameterError, match=re.escape(f"but got lookup_grid={grid!r}")):
            FuzzySlidingModeController(system, mode="lookup", lookup_grid=grid, **SMALL)  # type: ignore[arg-type]
    with pytest.raises(ParameterError, match=re.escape("with mode='inference' and a rule base")):
        FuzzySlidingModeController(system, mode="inference", lookup_grid=11, **SMALL)
    table = FuzzySlidingModeController(system, mode="lookup", lookup_grid=[5, 7], **SMALL)  # a TOML array
    assert isinstance(table.map, LookupTable) and table.map.values.shape == (5, 7)


def test_decentralized_parameters_are_checked() -> None:
    for kwargs, message in [
        ({"saturation": math.nan}, "expected saturation > 0 (finite) or None (no clip), but got saturation=nan"),
        ({"saturation": 0.0}, "but got saturation=0.0"),
        ({"on_nonfinite": "skip"}, "but got on_nonfinite='skip'"),
        ({"channels": []}, "expected channels a non-empty sequence of controllers"),
        ({"channels": [_plane(), _plane(size=2)]}, "expected channels of one size, but got sizes [None, 2]"),
        ({"channels": [_plane(), "x"]}, "but channels [2] are not"),
        ({"mapping": None}, "expected mapping a callable"),
    ]:
        arguments = {"channels": [_plane(), _plane()], "mapping": decoupled(np.eye(2)), **kwargs}
        with pytest.raises(ParameterError, match=re.escape(message)):
            DecentralizedFSMC(**arguments)
    controller = DecentralizedFSMC([_plane(), _plane()], decoupled(np.eye(2)))
    with pytest.raises(EvaluationError, match=re.escape("expected errors of shape (..., 2) (one per channel)")):
        controller.step([0.1, 0.2, 0.3], dt=TS)


def test_the_map_must_be_what_the_controller_needs() -> None:
    from fuzzyslide import InputVariable, MamdaniSystem, OutputVariable, Triangle

    terms = {"N": Triangle(-2, -1, 1), "P": Triangle(-1, 1, 2)}
    x, y, z = (InputVariable(name, -1, 1, terms) for name in "xyz")
    u, v = (OutputVariable(name, -1, 1, {"N": Triangle(-2, -1, 0), "P": Triangle(0, 1, 2)}) for name in "uv")
    three = MamdaniSystem([x, y, z], [u], ["if x is N then u is N"])
    with pytest.raises(ParameterError, match=re.escape("two inputs (s̄, then ds̄), but it has 3: x, y, z")):
        FuzzySlidingModeController(three, **SMALL)
    two_outputs = MamdaniSystem([x, y], [u, v], ["if x is N then u is N", "if x is P then v is P"])
    with pytest.raises(ParameterError, match=re.escape("one output (ū), but it has 2: u, v")):
        FuzzySlidingModeController(two_outputs, **SMALL)
    message = "expected fuzzy_map a FuzzyMap (input_names, output_names, input_ranges, evaluate, point_function"
    message += ": a MamdaniSystem, a LookupTable or a map of one's own), but got fuzzy_map of type dict"
    with pytest.raises(ParameterError, match=re.escape(message)):
        FuzzySlidingModeController({}, **SMALL)  # type: ignore[arg-type]
    corners = np.array([-1.0, 1.0])
    edited = LookupTable("s", "ds", "u", corners, corners, np.array([[-1.0, np.nan], [0.0, 1.0]]))
    message = "finite values in fuzzy_map, but it has 1 non-finite, the first nan at s=-1.0, ds=1.0"
    with pytest.raises(ParameterError, match=re.escape(message)):
        FuzzySlidingModeController(edited, **SMALL)
    # A hole: no rule fires where x is not N (x = 1).  Compiled to a table, refused when built ...
    hole = MamdaniSystem([x, y], [u], ["if x is N and y is N then u is N", "if x is N and y is P then u is P"])
    with pytest.raises(ParameterError, match=re.escape("finite values in the lookup table compiled from fuzzy_map")):
        FuzzySlidingModeController(hole, mode="lookup", **SMALL)
    # ... evaluated live, met at run time: held (the default), or raised naming the point.
    live = FuzzySlidingModeController(hole, kp=1.0, ki=0.0, gs=1.0, gds=0.0, gu=1.0)
    assert live.step(0.5, dt=TS) == pytest.approx(0.0, abs=ROUNDING) and not live.held
    before = live.u
    assert live.step(2.0, dt=TS) == before and live.held and math.isnan(live.u_bar) and live.s_bar == 1.0
    live.on_nonfinite = "raise"
    message = "the output at sample 3 is not finite: nan (on_nonfinite='raise'); ū(x=1.0, y=0.0) = nan"
    with pytest.raises(EvaluationError, match=re.escape(message + " (no rule fires there?)")):
        live.step(2.0, dt=TS)
    batch = FuzzySlidingModeController(hole, kp=1.0, ki=0.0, gs=1.0, gds=0.0, gu=1.0, size=2)
    assert batch.step([0.5, 2.0], dt=TS).tolist() == pytest.approx([0.0, 0.0], abs=ROUNDING)
    assert batch.held.tolist() == [False, True]
    batch.on_nonfinite = "raise"
    message = "the output at sample 2 is not finite for instance 1 (nan) (on_nonfinite='raise'); ū(x=1.0, y=0.0)"
    with pytest.raises(EvaluationError, match=re.escape(message)):
        batch.step([0.5, 2.0], dt=TS)


def test_errors_of_the_wrong_kind_or_shape() -> None:
    message = "expected a scalar error (size=None: one instance), but got shape (2,)"
    with pytest.raises(EvaluationError, match=re.escape(message)):
        _plane().step([0.1, 0.2], dt=TS)
    message = "expected an error of shape (3,) or a scalar (size=3), but got shape (2,)"
    with pytest.raises(EvaluationError, match=re.escape(message)):
        _plane(size=3).step([0.1, 0.2], dt=TS)
    for wrong in (None, 1 + 2j, "0.1"):
        with pytest.raises(EvaluationError, match="expected a real error"):
            _plane().step(wrong, dt=TS)  # type: ignore[arg-type]
    expected = [_plane().step(0.5, dt=TS)] * 3
    assert _plane(size=3).step(0.5, dt=TS).tolist() == pytest.approx(expected, abs=ROUNDING)  # a scalar for all


def test_held_is_logged_by_simulate() -> None:
    from fuzzyslide.simulate import simulate

    controller = _plane()

    def law(t: float, x: np.ndarray) -> tuple[float, dict[str, Any]]:
        error = math.nan if 0.0095 < t < 0.0125 else 1.0 - float(x[0])  # samples 10, 11 and 12: a sensor drop-out
        return controller.step(error, dt=TS), controller.signals

    result = simulate(lambda t, x, u, p: -x + u, [0.0], law, duration=0.02, sample_time=TS)
    assert result.signals["held"].tolist() == [float(10 <= k <= 12) for k in range(20)]
    assert np.all(np.isfinite(result.u)) and result.u[9] == result.u[10] == result.u[12] != result.u[13]


def test_controller_file_takes_the_policy(tmp_path) -> None:  # type: ignore[no-untyped-def]
    from pathlib import Path

    from fuzzyslide.errors import RuleBaseError

    root = Path(__file__).resolve().parents[1]
    path = tmp_path / "c.toml"
    head = f'rulebase = "{root / "rulebases" / "hdfsmc-table1.toml"}"\nkp = 100.0\nki = 2.1\ngs = 0.001\ngds = 0.02\n'
    path.write_text(head + 'gu = 20.0\non_nonfinite = "raise"\n')
    assert FuzzySlidingModeController.from_file(path).on_nonfinite == "raise"
    path.write_text(head + 'gu = -20.0\non_nonfinite = "skip"\n')
    with pytest.raises(RuleBaseError) as info:
        FuzzySlidingModeController.from_file(path)
    assert "gu=-20.0" in str(info.value) and "on_nonfinite='skip'" in str(info.value)


class SaturatingSum:
    """``u = clip(s + ds, -1, 1)`` on [-1, 1]²: a FuzzyMap of one's own, neither a rule base nor a table.

    Satisfies :class:`fuzzyslide.maps.FuzzyMap` with plain attributes and two methods, nothing more.
    """

    input_names = ("s", "ds")
    output_names = ("u",)
    input_ranges = ((-1.0, 1.0), (-1.0, 1.0))
    name = "saturating-sum"

    def evaluate(self, inputs: Any) -> dict[str, Any]:
        if isinstance(inputs, dict):
            s, ds = np.broadcast_arrays(np.asarray(inputs["s"], float), np.asarray(inputs["ds"], float))
        else:
            points = np.asarray(inputs, dtype=float)
            s, ds = points[..., 0], points[..., 1]
        return {"u": np.clip(s + ds, -1.0, 1.0)}

    def point_function(self, output: str | None = None) -> Any:
        assert output in (None, "u")

        def u(s: float, ds: float) -> float:
            return min(max(s + ds, -1.0), 1.0)

        return u


def _saturating_sum_law(
    errors: list[float], kp: float, ki: float, gs: float, gds: float, gu: float, limit: float
) -> list[float]:
    """The control law of the module's docstring, by hand, for the map ū = clip(s̄ + ds̄, -1, 1)."""
    integral, previous, outputs = 0.0, None, []
    for e in errors:
        integral += TS * e  # I <- I + Ts e
        s = kp * e + ki * integral  # s = kp e + ki I
        ds = 0.0 if previous is None else (s - previous) / TS  # Remark 2: 0 at the first sample
        previous = s
        s_bar, ds_bar = min(max(gs * s, -1.0), 1.0), min(max(gds * ds, -1.0), 1.0)
        u_bar = min(max(s_bar + ds_bar, -1.0), 1.0)
        outputs.append(min(max(gu * u_bar, -limit), limit))
    return outputs


def test_a_map_of_ones_own_drives_the_controller_against_the_closed_form() -> None:
    from fuzzyslide.maps import FuzzyMap

    custom = SaturatingSum()
    assert isinstance(custom, FuzzyMap)
    gains = {"kp": 2.0, "ki": 10.0, "gs": 0.3, "gds": 2e-3, "gu": 5.0}
    errors = [0.8 * math.sin(0.05 * k) + (1.5 if 40 <= k < 60 else 0.0) for k in range(200)]  # saturates
    expected = _saturating_sum_law(errors, **gains, limit=4.0)
    controller = FuzzySlidingModeController(custom, saturation=4.0, **gains)
    assert controller.mode == "inference" and controller.system is None and controller.map is custom
    assert [controller.step(e, dt=TS) for e in errors] == pytest.approx(expected, rel=ROUNDING, abs=ROUNDING)
    assert max(expected) == 4.0 and min(expected) < 0.0  # both the map's and the controller's clips were met
    # N instances through evaluate: the same law, instance by instance.
    batch = FuzzySlidingModeController(custom, saturation=4.0, size=2, **gains)
    outputs = [batch.step([e, -e], dt=TS) for e in errors]
    assert [u[0] for u in outputs] == pytest.approx(expected, rel=ROUNDING, abs=ROUNDING)
    assert [u[1] for u in outputs] == pytest.approx([-u for u in expected], rel=ROUNDING, abs=ROUNDING)
    # The small-signal PID from the map's slopes (both 1 at the origin, by differences), and its words.
    pid = controller.equivalent_pid()
    assert (pid.f_s, pid.f_ds) == pytest.approx((1.0, 1.0), rel=1e-9)
    assert pid.kp_eq == pytest.approx(5.0 * (0.3 * 2.0 + 2e-3 * 10.0), rel=1e-9)
    assert pid.ki_eq == pytest.approx(5.0 * 0.3 * 10.0, rel=1e-9)
    assert pid.kd_eq == pytest.approx(5.0 * 2e-3 * 2.0, rel=1e-9)
    assert pid.nonlinearity == pytest.approx(0.0, abs=1e-9) and pid.map_range == (-1.0, 1.0)
    assert controller.describe().startswith(
        "FuzzySlidingModeController: map 'saturating-sum' (SaturatingSum, live inference), variable steps"
    )
    # Two channels of it, mixed.
    channels = [FuzzySlidingModeController(custom, **gains) for _ in range(2)]
    twin = FuzzySlidingModeController(custom, **gains)
    mixed = DecentralizedFSMC(channels, decoupled([[0.5, 0.5], [0.5, -0.5]]))
    for e in errors[:20]:
        u1 = twin.step(e, dt=TS)
        assert mixed.step([e, 0.0], dt=TS).tolist() == pytest.approx([0.5 * u1, 0.5 * u1], rel=ROUNDING)


def _bilinear_saturating_sum(s: float, ds: float, nodes: int) -> float:
    """clip(s + ds, -1, 1) interpolated bilinearly between the nodes of a uniform grid on [-1, 1]², by hand."""
    step = 2.0 / (nodes - 1)
    i, j = min(int((s + 1.0) / step), nodes - 2), min(int((ds + 1.0) / step), nodes - 2)
    x0, y0 = -1.0 + i * step, -1.0 + j * step
    t, u = (s - x0) / step, (ds - y0) / step
    corner = [[min(max(x0 + a * step + y0 + b * step, -1.0), 1.0) for b in (0, 1)] for a in (0, 1)]
    low = corner[0][0] + (corner[0][1] - corner[0][0]) * u
    high = corner[1][0] + (corner[1][1] - corner[1][0]) * u
    return low + (high - low) * t


def test_a_map_of_ones_own_in_lookup_mode_is_compiled_over_its_input_ranges() -> None:
    custom = SaturatingSum()
    gains = {"kp": 2.0, "ki": 10.0, "gs": 0.3, "gds": 2e-3, "gu": 5.0}
    controller = FuzzySlidingModeController(custom, mode="lookup", lookup_grid=11, **gains)
    assert isinstance(controller.map, LookupTable) and controller.map.input_ranges == custom.input_ranges
    errors = [0.8 * math.sin(0.05 * k) + (1.5 if 40 <= k < 60 else 0.0) for k in range(200)]
    integral, previous, expected = 0.0, None, []
    for e in errors:  # the law by hand, with the map read from the compiled grid (the kinks are between nodes)
        integral += TS * e
        s = gains["kp"] * e + gains["ki"] * integral
        ds = 0.0 if previous is None else (s - previous) / TS
        previous = s
        s_bar, ds_bar = min(max(0.3 * s, -1.0), 1.0), min(max(2e-3 * ds, -1.0), 1.0)
        expected.append(5.0 * _bilinear_saturating_sum(s_bar, ds_bar, 11))
    assert [controller.step(e, dt=TS) for e in errors] == pytest.approx(expected, rel=ROUNDING, abs=ROUNDING)
    # It is the grid, not the map: inside a cell that the kink s + ds = 1 crosses, the corners' mean.
    assert controller.map.point_function()(0.9, 0.1) == pytest.approx(0.95, rel=ROUNDING) != custom.evaluate(
        {"s": 0.9, "ds": 0.1}
    )["u"]


def test_a_map_of_ones_own_is_checked_like_the_others() -> None:
    custom = SaturatingSum()
    with pytest.raises(ParameterError, match=re.escape("with mode='inference' and a SaturatingSum")):
        FuzzySlidingModeController(custom, lookup_grid=5, **SMALL)
    unbounded = SaturatingSum()
    unbounded.input_ranges = ((-math.inf, math.inf), (-1.0, 1.0))  # type: ignore[misc]
    message = "expected fuzzy_map's input_ranges two (low, high) pairs, finite with low < high, but got ((-inf, inf)"
    with pytest.raises(ParameterError, match=re.escape(message)):
        FuzzySlidingModeController(unbounded, **SMALL)
    with pytest.raises(ParameterError, match=re.escape("expected fuzzy_map a FuzzyMap (input_names")):
        FuzzySlidingModeController(object(), **SMALL)  # type: ignore[arg-type]
