"""The passive torque-balance baseline: regression of its WLTC 3b fuel, trace keeping on the cycles."""

from __future__ import annotations

import gymnasium as gym
import pytest

import hmv_gym  # noqa: F401
from hmv_gym.policies.passive import PassiveDriver
from hmv_gym.protocol.evaluation import run_episode

# Measured with `hmv-gym simulate --policy passive --cycle wltc_3b` (docs/baselines.md). The env is
# deterministic and gives bit-identical results run to run on one machine; the tolerance of 0.1 %
# leaves room for other CPUs, numpy and numba builds (different libm round-off), while any change to
# the model or the driver larger than the substep's own convergence error (0.03 % on WLTC 3b) fails.
WLTC_3B_FUEL_G = 1610.34  # 0.5.0: the brake yields to a pressed throttle (0.4.0: 1671.00; 0.3.0: 1834.57)


def _drive(cycle: str):
    env = gym.make("HMVariator-v0", cycle=cycle).unwrapped
    return run_episode(env, PassiveDriver.for_env(env)).summary


def test_passive_wltc_3b_fuel_regression() -> None:
    s = _drive("wltc_3b")
    assert s["fuel_g"] == pytest.approx(WLTC_3B_FUEL_G, rel=1e-3)
    assert s["time_outside_band_s"] == 0.0


@pytest.mark.parametrize("cycle", ["udds", "hwfet", "nedc"])
def test_passive_keeps_to_the_band(cycle: str) -> None:
    s = _drive(cycle)
    assert s["completed"] and not s["stalled"]
    assert s["time_outside_band_s"] == 0.0


def test_passive_on_us06_falls_short_only_at_full_throttle() -> None:
    s = _drive("us06")
    assert s["completed"] and not s["stalled"]
    assert s["time_outside_band_total_s"] > 10.0  # the car cannot follow US06
    assert s["time_outside_band_s"] < 0.01 * 600.0  # ... but only where the engine is at full throttle
