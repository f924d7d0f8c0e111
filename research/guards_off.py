"""A residual PPO agent driven with its guards switched off: what the guards cost and what they buy.

Usage:  python research/guards_off.py [--agent agents/pretrained/ppo_hmvariator_seed1] [--cycle NAME ...]

Loads the agent, sets its residual's ``stall_guard_rpm`` and ``catch_up_kmh`` to None (the same
policy, no guards) and drives the protocol's cycles, printing fuel, time outside the band and the
gate's verdict; compare with ``hmv-gym evaluate --agent`` (docs/agents.md, "What was tried").
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import gymnasium as gym

import hmv_gym  # noqa: F401
from hmv_gym.policies.ppo import load_policy
from hmv_gym.protocol.evaluation import run_episode
from hmv_gym.protocol.leaderboard import PROTOCOL_CYCLES, feasible

ROOT = Path(__file__).resolve().parents[1]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--agent", default=str(ROOT / "agents" / "pretrained" / "ppo_hmvariator_seed1"))
    parser.add_argument("--cycle", action="append")
    args = parser.parse_args(argv)
    print(f"{'cycle':<10} {'L/100 km':>9} {'outside s':>9}  valid (guards off)")
    for cycle in args.cycle or PROTOCOL_CYCLES:
        policy = load_policy(args.agent)
        if policy.residual is None:
            parser.error(f"--agent {args.agent}: not a residual agent, it has no guards")
        policy.residual.stall_guard_rpm = None
        policy.residual.catch_up_kmh = None
        env = gym.make("HMVariator-v0", cycle=cycle, **policy.env_kwargs).unwrapped
        s = run_episode(env, policy.bind(env)).summary
        ok, why = feasible(s)
        verdict = "yes" if ok else "NO: " + why
        print(f"{cycle:<10} {s['fuel_l_per_100km']:>9.2f} {s['time_outside_band_s']:>9.1f}  {verdict}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
