"""Why the oracle's replays reach relief valve 16 in launches: the tracker's valve 17, and a rate limit on it.

Usage:  python research/launch_valve.py [--cycle ftp75] [--track regulatory]

Replays the cycle's oracle plan (``hmv-gym oracle``, cached) with :class:`PlanTracker` as it is and with its
valve-17 command limited to change by at most RATE per 0.1 s step, and prints the fair fuel, the relief and
valve-17 losses and the track's gate. Answered (issue 31, FTP-75 regulatory): in the launches the tracker's
valve 17 flips between shut and its stall guard's full opening every 0.2 s (seen in the recorded replay), and
each closing spikes the pressure to the relief setting: 0.93 MJ of relief loss where passive has none. A
rate limit on the whole valve command trades it for valve-17 slip and costs fuel (rate 0.05: relief 0.59 MJ,
valve 17 1.85 MJ against 0.82, fair 9.29 L/100 km against 8.73): the launch needs a better valve law, not a
slower one. Answer in docs/oracle.md (gaps to the bound).
"""

from __future__ import annotations

import argparse
from typing import Any

import gymnasium as gym
import numpy as np

from hmv_gym import cycles
from hmv_gym.envs.contract import action_to_control, control_to_action
from hmv_gym.oracle import oracle, plan_from_json
from hmv_gym.physics.params import load_params
from hmv_gym.policies.tracker import PlanTracker
from hmv_gym.protocol import fair
from hmv_gym.protocol.evaluation import run_episode
from hmv_gym.protocol.tracks import track


class RateLimited(PlanTracker):
    """PlanTracker with its valve-17 command moving at most ``rate`` per step."""

    def __init__(self, *args: Any, rate: float, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.rate, self.last = rate, 1.0

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        """The tracker's action with its valve-17 command rate-limited."""
        action = super().__call__(obs)
        valve = action_to_control(float(action[1]))[0]
        self.last = float(np.clip(valve, self.last - self.rate, self.last + self.rate))
        action[1] = control_to_action(self.last)
        return action


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cycle", default="ftp75")
    parser.add_argument("--track", default="regulatory")
    args = parser.parse_args()
    data = oracle(args.cycle, track=args.track)
    plan, cyc, params = plan_from_json(data), cycles.load(args.cycle), load_params(None)
    corr = fair.corrections([args.cycle])[args.cycle]
    for rate in (1.0, 0.1, 0.05):
        env: Any = gym.make("HMVariator-v0", cycle=cyc, config=params).unwrapped
        policy = RateLimited(plan, params, cycle=cyc, episode=env.batch.episode_params, rate=rate)
        s = run_episode(env, policy).summary
        score = fair.score(s, corr["correction"], corr["base"])["fair_fuel_l_per_100km"]
        print(f"rate {rate:4.2f}: fair {score:.3f} L/100 km, relief {s['relief_j'] / 1e6:.2f} MJ, valve 17 "
              f"{s['valve17_j'] / 1e6:.2f} MJ, {track(args.track).gate(s)}")  # fmt: skip


if __name__ == "__main__":
    main()
