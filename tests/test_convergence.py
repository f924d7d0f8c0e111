"""docs/physics.md §6: the cycle fuel converges in the substep, and the numerical damping stays small."""

from __future__ import annotations

import gymnasium as gym
import pytest

import hmv_gym  # noqa: F401
from hmv_gym.baselines import PassiveDriver
from hmv_gym.evaluation import run_episode


@pytest.mark.parametrize("cycle", ["udds", "wltc_3b"])
def test_a_quarter_of_the_substep_changes_the_cycle_fuel_by_less_than_the_criterion(cycle: str) -> None:
    """The variator's default (BDF2, 50 ms) against 12.5 ms: within 0.2 % (measured 0.108 % UDDS, 0.020 % WLTC 3b)."""
    results = {}
    for h in (None, 0.0125):
        env = gym.make("HMVariator-v0", cycle=cycle, config={"solver": {"substep_s": h}}).unwrapped
        results[h] = run_episode(env, PassiveDriver.for_env(env)).summary
    assert env.batch.n_sub == 8
    fuel = {h: s["fuel_g"] for h, s in results.items()}
    assert abs(fuel[None] / fuel[0.0125] - 1.0) < 0.002
    e = results[None]["energy"]
    assert 0.0 < e["numerical_j"] < 0.001 * e["engine_work_j"]


def test_bdf2_is_more_accurate_than_backward_euler_at_the_same_substep() -> None:
    """Against a fine backward-Euler reference (3.125 ms), UDDS: BDF2 at 50 ms beats backward Euler at 50 ms."""
    import dataclasses

    from hmv_gym.drivetrains import drive, with_drivetrain

    base = with_drivetrain(None, "variator")

    def fuel(h: float, order: int) -> float:
        p = dataclasses.replace(base, solver=dataclasses.replace(base.solver, substep_s=h, order=order))
        return float(drive(p, "udds")[0]["fuel_g"])

    ref = fuel(0.003125, 1)
    # measured: +0.347 % backward Euler, +0.120 % BDF2
    assert abs(fuel(0.05, 2) / ref - 1.0) < 0.5 * abs(fuel(0.05, 1) / ref - 1.0)


@pytest.mark.parametrize("drivetrain", ["automatic", "cvt"])
def test_the_reference_drivetrains_converge_in_the_substep_too(drivetrain: str) -> None:
    """Every standard cycle within 0.2 % of the quarter-substep result (scripts/convergence_study.py)."""
    import dataclasses

    from hmv_gym.drivetrains import drive, with_drivetrain

    cycles = ["wltc_3b", "udds", "hwfet", "us06"]
    base = with_drivetrain(None, drivetrain)
    fuel = {}
    for h in (0.025, 0.00625):
        p = dataclasses.replace(base, solver=dataclasses.replace(base.solver, substep_s=h))
        fuel[h] = [s["fuel_g"] for s in drive(p, cycles)]
    for c, a, b in zip(cycles, fuel[0.025], fuel[0.00625], strict=True):
        assert abs(a / b - 1.0) < 0.002, c
