"""docs/physics.md §6: the cycle fuel converges in the substep, and the numerical damping stays small."""

from __future__ import annotations

import gymnasium as gym
import pytest

import hmv_gym  # noqa: F401
from hmv_gym.baselines import PassiveDriver
from hmv_gym.evaluation import run_episode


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
