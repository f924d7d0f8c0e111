"""Figures of docs/agents.md: PPO against the passive baseline on every evaluation cycle.

Usage:  python scripts/make_agent_figures.py [--agent RUN] [--out-dir docs/img]

``--agent`` defaults to the regulatory track's committed ``ppo`` agent (``hmv_gym.protocol.leaderboard.ppo_agent``).

One PNG per protocol cycle: speed trace, throttle and valve 17, engine operating points on the
BSFC map, cumulative fuel. Also prints where each agent's fuel energy went.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import gymnasium as gym

import hmv_gym  # noqa: F401
from hmv_gym.plots import episode_figure
from hmv_gym.policies.passive import PassiveDriver
from hmv_gym.policies.ppo import load_policy
from hmv_gym.protocol.evaluation import run_episode
from hmv_gym.protocol.leaderboard import PROTOCOL_CYCLES, ppo_agent

ROOT = Path(__file__).resolve().parents[1]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--agent", default=str(ROOT / ppo_agent("regulatory")), help="a PPO run folder (default: the ppo agent)"
    )
    parser.add_argument("--out-dir", type=Path, default=ROOT / "docs" / "img")
    parser.add_argument("--cycle", action="append")
    args = parser.parse_args(argv)
    ppo = load_policy(args.agent)
    for cycle in args.cycle or PROTOCOL_CYCLES:
        env = gym.make("HMVariator-v0", cycle=cycle, **ppo.env_kwargs).unwrapped
        runs = {
            "passive": run_episode(env, PassiveDriver.for_env(env), record=True),
            "PPO": run_episode(env, ppo.bind(env), record=True),
        }
        title = f"{cycle}: " + ", ".join(
            f"{k} {v.summary['fuel_l_per_100km']:.2f} L/100 km ({v.summary['time_outside_band_s']:.1f} s outside)"
            for k, v in runs.items()
        )
        out = episode_figure({k: v.trace for k, v in runs.items()}, env.batch.pt.engine_map, title,
                             args.out_dir / f"agents_{cycle}.png")  # fmt: skip
        print(out)
        for name, ep in runs.items():
            sh = ep.summary["energy_shares"]
            top = ", ".join(f"{k[:-2]} {100 * v:.1f} %" for k, v in sorted(sh.items(), key=lambda kv: -kv[1])[:7])
            print(f"  {name:8s} {ep.summary['fuel_l_per_100km']:.2f} L/100 km; {top}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
