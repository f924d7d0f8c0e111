"""The throttle pressed against the hold brake in the second before each launch, passive and an agent.

Usage:  python research/prelaunch_throttle.py [--agent ppo] [CYCLE ...]   (default: udds ftp75 nedc wltc_3a)

While the trace still stands (the car below 0.05 m/s, the trace at 0), the passive driver's
feedforward already aims at the trace one second ahead and presses the throttle. Under the rules
before 0.3.0 (``episode_params: {hold_yields_to_throttle: false}`` in a run's env_kwargs) the hold
brake held the car all that second and took what the engine gave; now it lets go, and the window is
only the car's first creep. This prints, for passive and the agent, how long that is, the fuel burnt
in it, its share of the drive's fuel and the mean throttle (docs/agents.md, item 17).
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

import numpy as np

CYCLES = ("udds", "ftp75", "nedc", "wltc_3a")


def prelaunch(trace: dict[str, np.ndarray], dt: float) -> dict[str, float]:
    """The pre-launch window of a recorded drive (``run_episode(..., record=True).trace``)."""
    window = (trace["speed_mps"] < 0.05) & (trace["ref_speed_mps"] <= 0.0) & (trace["throttle"] > 0.01)
    fuel = trace["fuel_g"]
    return {
        "seconds": dt * float(window.sum()),
        "fuel_g": float(fuel[window].sum()),
        "share_pct": 100.0 * float(fuel[window].sum()) / float(fuel.sum()),
        "throttle": float(trace["throttle"][window].mean()) if window.any() else 0.0,
    }


def drives(cycle: str, agent: Any) -> dict[str, dict[str, float]]:
    """Passive and ``agent`` (a :class:`hmv_gym.policies.ppo.PPOPolicy`) recorded on ``cycle``."""
    import gymnasium as gym

    from hmv_gym.policies.passive import PassiveDriver
    from hmv_gym.protocol.evaluation import run_episode

    out = {}
    for name in ("passive", "agent"):
        env: Any = gym.make("HMVariator-v0", cycle=cycle, **agent.env_kwargs).unwrapped
        policy = PassiveDriver.for_env(env) if name == "passive" else agent.bind(env)
        out[name] = prelaunch(run_episode(env, policy, record=True).trace, env.batch.dt)
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--agent", default="ppo", help="ppo (the committed agent) or a PPO run folder")
    parser.add_argument("cycles", nargs="*", default=list(CYCLES))
    args = parser.parse_args(argv)
    from hmv_gym.policies.ppo import PPOPolicy
    from hmv_gym.protocol.leaderboard import ROOT, ppo_agent

    agent = PPOPolicy(ROOT / ppo_agent("regulatory") if args.agent == "ppo" else args.agent)
    print("| cycle | driver | seconds | fuel g | share of the drive's fuel | mean throttle |")
    print("|---|---|---:|---:|---:|---:|")
    for cycle in args.cycles:
        for name, r in drives(cycle, agent).items():
            print(f"| {cycle} | {name} | {r['seconds']:.0f} | {r['fuel_g']:.1f} | {r['share_pct']:.1f} % "
                  f"| {r['throttle']:.2f} |")  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
