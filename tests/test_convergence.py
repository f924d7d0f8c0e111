"""docs/physics.md §6: the cycle fuel converges in the substep, and the numerical damping stays small."""

from __future__ import annotations

import gymnasium as gym
import pytest

import hmv_gym  # noqa: F401
from hmv_gym.policies.passive import PassiveDriver
from hmv_gym.protocol.evaluation import run_episode


@pytest.mark.parametrize("cycle", ["udds", "wltc_3b"])
def test_halving_the_substep_changes_the_cycle_fuel_by_less_than_half_a_percent(cycle: str) -> None:
    results = {}
    for h in (0.025, 0.0125):
        env = gym.make("HMVariator-v0", cycle=cycle, config={"solver": {"substep_s": h}}).unwrapped
        results[h] = run_episode(env, PassiveDriver.for_env(env)).summary
    fuel = {h: s["fuel_g"] for h, s in results.items()}
    assert abs(fuel[0.0125] - fuel[0.025]) < 0.005 * fuel[0.025]
    e = results[0.025]["energy"]
    assert e["numerical_j"] < 0.01 * e["engine_work_j"]  # measured: 0.09 % (WLTC 3b), 0.17 % (UDDS)


@pytest.mark.parametrize("drivetrain", ["automatic", "cvt"])
def test_the_reference_drivetrains_converge_in_the_substep_too(drivetrain: str) -> None:
    """Every standard cycle within 0.2 % of the quarter-substep result (research/convergence_study.py).

    Where the two drives of the automatic shift a different number of times, a shift the substep moved across
    the schedule's threshold (0.5.0: US06, 76 against 74 shifts, 0.53 % apart), the same drive at half the
    substep, which shifts as the default one does, must be within 0.2 % instead: a discrete decision is not an
    integration error, and the half-substep drive still bounds that.
    """
    import dataclasses

    from hmv_gym.protocol.drivetrains import drive, with_drivetrain

    cycles = ["wltc_3b", "udds", "hwfet", "us06"]
    base = with_drivetrain(None, drivetrain)
    runs = {}
    for h in (0.025, 0.0125, 0.00625):
        p = dataclasses.replace(base, solver=dataclasses.replace(base.solver, substep_s=h))
        runs[h] = drive(p, cycles)
    for k, c in enumerate(cycles):
        a, half, quarter = runs[0.025][k], runs[0.0125][k], runs[0.00625][k]
        ref = quarter if a["shifts"] == quarter["shifts"] else half
        assert ref["shifts"] == a["shifts"], c
        assert abs(a["fuel_g"] / ref["fuel_g"] - 1.0) < 0.002, c
