"""A fuzzy sliding-mode controller on a plant other than the robot: a DC motor speed loop.

The motor (the classic armature-controlled model: J dω/dt = K i - b ω - T_load,
L di/dt = V - R i - K ω) must hold 1 rad/s; at t = 2 s a load torque steps in.  The
voltage saturates at ±24 V.  The FSMC uses the paper's Table 1 rule base (live
inference or its compiled lookup); a PI controller on the same plant is the baseline.

Run:  python examples/dc_motor.py [--mode inference|lookup] [--duration 5] [-o dc_motor.png]
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import numpy as np

from fuzzyslide import load
from fuzzyslide.fsmc import FuzzySlidingModeController
from fuzzyslide.simulate import metrics, simulate

RULEBASE = Path(__file__).resolve().parents[1] / "rulebases" / "hdfsmc-table1.toml"
MOTOR = {"J": 0.01, "b": 0.1, "K": 0.01, "R": 1.0, "L": 0.5}  # kg m², N m s, N m/A, Ω, H
REFERENCE = 1.0  # rad/s
LOAD_TIME, LOAD = 2.0, 0.01  # s, N m
V_MAX = 24.0  # V
TS = 1e-3  # controller sample time, s


def motor(t: float, x: np.ndarray, u: np.ndarray, p: dict[str, float]) -> np.ndarray:
    """State x = [ω, i] (..., 2); input u = V (...,)."""
    omega, current = x[..., 0], x[..., 1]
    load = LOAD if t >= LOAD_TIME else 0.0
    d_omega = (p["K"] * current - p["b"] * omega - load) / p["J"]
    d_current = (u - p["R"] * current - p["K"] * omega) / p["L"]
    return np.stack([d_omega, d_current], axis=-1)


def fsmc_controller(mode: str) -> FuzzySlidingModeController:
    return FuzzySlidingModeController(
        load(RULEBASE),
        mode=mode,
        kp=10.0,
        ki=15.0,
        gs=0.1,
        gds=0.01,
        gu=V_MAX,
        saturation=V_MAX,
        derivative="filtered",
        time_constant=0.01,
    )


class PI:
    """The baseline: V = kp e + ki ∫e, saturated, with conditional integration (anti-windup)."""

    def __init__(self, kp: float = 60.0, ki: float = 300.0) -> None:
        self.kp, self.ki, self.integral = kp, ki, 0.0

    def step(self, error: float, *, dt: float) -> float:
        trial = self.kp * error + self.ki * (self.integral + dt * error)
        if abs(trial) < V_MAX:
            self.integral += dt * error
        return float(np.clip(self.kp * error + self.ki * self.integral, -V_MAX, V_MAX))


def run(controller: Any, duration: float) -> tuple[Any, dict[str, float]]:
    def law(t: float, x: np.ndarray) -> Any:
        u = controller.step(REFERENCE - x[0], dt=TS)
        return u, {"error": REFERENCE - x[0]}

    result = simulate(motor, [0.0, 0.0], law, duration=duration, sample_time=TS, substeps=4, params=MOTOR)
    return result, dict(metrics(result.t, result.x[:, 0], REFERENCE, result.u))


def main(argv: list[str] | None = None) -> dict[str, dict[str, float]]:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--mode", choices=("inference", "lookup"), default="lookup")
    parser.add_argument("--duration", type=float, default=5.0)
    parser.add_argument("-o", "--output", default="dc_motor.png")
    args = parser.parse_args(argv)
    runs = {f"FSMC ({args.mode})": run(fsmc_controller(args.mode), args.duration), "PI": run(PI(), args.duration)}
    table = {name: m for name, (_, m) in runs.items()}
    print(f"{'controller':<18} {'IAE':>8} {'overshoot':>10} {'settling s':>11} {'TV(u) V':>9}")
    for name, m in table.items():
        print(
            f"{name:<18} {m['iae']:8.4f} {m['overshoot']:10.3%} {m['settling_time']:11.3f} "
            f"{m['control_total_variation']:9.1f}"
        )
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from fuzzyslide.plotting import save_figure

    figure, (top, bottom) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for name, (result, _) in runs.items():
        top.plot(result.t, result.x[:, 0], label=name)
        bottom.plot(result.t[:-1], result.u, label=name)
    top.axhline(REFERENCE, color="k", lw=0.6, ls="--", label="reference")
    top.axvline(LOAD_TIME, color="grey", lw=0.6, ls=":")
    top.set_ylabel("speed ω (rad/s)")
    bottom.set_ylabel("voltage V")
    bottom.set_xlabel("time (s)")
    top.legend()
    figure.suptitle("DC motor: 1 rad/s, load step at 2 s, ±24 V")
    save_figure(figure, args.output)
    print(f"wrote {args.output}")
    return table


if __name__ == "__main__":
    main()
