"""Why a policy leaves the trace band on a cycle: behind or ahead, and at what throttle.

Usage:  python research/band_diagnosis.py --policy agents/pretrained/ppo_hmvariator_seed1 --cycle us06

Drives the cycle once (as ``hmv-gym simulate`` does) and splits the time outside the
regulations' band (the trace's lowest and highest speed within +-1 s, widened by +-2 km/h) into
time behind the trace at full throttle (which the summary and the leaderboard's gate do not
count), time behind at part throttle, and time ahead of the trace. For the time behind it prints
the mean throttle, valve-17 opening and engine speed: a policy behind at part throttle could have
done better; one behind at full throttle is short of power.
"""

from __future__ import annotations

import argparse
import sys

import gymnasium as gym
import numpy as np

import hmv_gym  # noqa: F401
from hmv_gym.envs.table import cycle_table, trace_range
from hmv_gym.protocol.evaluation import policy_by_name, run_episode
from hmv_gym.units import RAD_S_TO_RPM


def band_edges(cycle, t: np.ndarray, band_time_s: float, band_kmh: float) -> tuple[np.ndarray, np.ndarray]:
    """Lower and upper edge (m/s) of the band at times ``t``, by the env's own ``trace_range``."""
    table, index = cycle_table([cycle], [np.zeros(cycle.time_s.size)])
    lo, hi = np.array([trace_range(table, index, 0, tk - band_time_s, tk + band_time_s) for tk in t.tolist()]).T
    return lo - band_kmh / 3.6, hi + band_kmh / 3.6


def diagnose(policy_name: str, cycle: str) -> dict[str, float]:
    """Drive ``cycle`` once with the named policy; the time outside the band, split, and the means while behind."""
    env = gym.make("HMVariator-v0", cycle=cycle)
    base = env.unwrapped
    e = base.batch.episode_params
    policy = policy_by_name(policy_name, base)
    if hasattr(policy, "bind"):
        policy.bind(env)
    ep = run_episode(env, policy, record=True)
    tr = ep.trace
    lo, hi = band_edges(base.cycle, tr["time_s"], e.band_time_s, e.band_speed_kmh)
    behind = tr["speed_mps"] < lo
    wot = tr["throttle"] >= e.full_throttle
    dt = base.batch.dt
    some = behind if behind.any() else np.ones_like(behind)
    return {
        "fuel_l_per_100km": ep.summary["fuel_l_per_100km"],
        "counted_s": ep.summary["time_outside_band_s"],
        "total_s": ep.summary["time_outside_band_total_s"],
        "behind_full_throttle_s": float(np.sum(behind & wot) * dt),
        "behind_part_throttle_s": float(np.sum(behind & ~wot) * dt),
        "ahead_s": float(np.sum(tr["speed_mps"] > hi) * dt),
        "throttle_behind": float(tr["throttle"][some].mean()),
        "valve_behind": float(tr["valve"][some].mean()),
        "engine_rpm_behind": float(tr["engine_speed_rad_s"][some].mean() * RAD_S_TO_RPM),
        "speed_kmh_behind": float(tr["speed_mps"][some].mean() * 3.6),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--policy", default="passive", help="passive, random or a saved PPO run folder")
    parser.add_argument("--cycle", default="us06")
    args = parser.parse_args(argv)
    d = diagnose(args.policy, args.cycle)
    print(f"{args.policy} on {args.cycle}: {d['fuel_l_per_100km']:.2f} L/100 km; outside the band "
          f"{d['counted_s']:.1f} s counted, {d['total_s']:.1f} s in all")  # fmt: skip
    print(f"  behind at full throttle  {d['behind_full_throttle_s']:7.1f} s  (not counted)")
    print(f"  behind at part throttle  {d['behind_part_throttle_s']:7.1f} s")
    print(f"  ahead of the trace       {d['ahead_s']:7.1f} s")
    if d["behind_full_throttle_s"] + d["behind_part_throttle_s"] > 0.0:
        print(f"  while behind: throttle {d['throttle_behind']:.2f} (mean), valve 17 {d['valve_behind']:.2f}, "
              f"engine {d['engine_rpm_behind']:.0f} rpm, {d['speed_kmh_behind']:.0f} km/h")  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
