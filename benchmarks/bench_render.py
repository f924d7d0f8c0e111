"""Frames per second of ``render_mode="rgb_array"`` against the ``render_fps`` HMVariator-v0 declares.

Usage:  python benchmarks/bench_render.py [--frames 50] [--history-s 600]

Drives WLTC 3b with the passive driver for ``--history-s`` seconds (the dashboard draws the whole
history so far, so a late frame costs more than an early one), then times ``--frames`` frames, a
control step between each. Prints the first frame's time (the figure is built once) and the rate of
the rest; exits 1 if the rate is below the declared ``render_fps``.
"""

from __future__ import annotations

import argparse
import sys
import time

import gymnasium as gym

import hmv_gym  # noqa: F401  (registers the env)
from hmv_gym.policies.passive import PassiveDriver


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=50, help="frames to time")
    parser.add_argument("--history-s", type=float, default=600.0, help="seconds driven before the frames")
    args = parser.parse_args(argv)
    env = gym.make("HMVariator-v0", cycle="wltc_3b", render_mode="rgb_array").unwrapped
    driver = PassiveDriver.for_env(env)
    obs, _ = env.reset(seed=0)
    for _ in range(round(args.history_s / env.batch.dt)):
        obs, *_ = env.step(driver(obs))
    start = time.perf_counter()
    env.render()
    first = time.perf_counter() - start
    start = time.perf_counter()
    for _ in range(args.frames):
        obs, *_ = env.step(driver(obs))
        env.render()
    rate = args.frames / (time.perf_counter() - start)
    declared = env.metadata["render_fps"]
    print(f"rgb_array on wltc_3b after {args.history_s:g} s: first frame {first:.2f} s (builds the figure), then "
          f"{rate:.1f} frames/s over {args.frames} frames (declared render_fps {declared})")  # fmt: skip
    return 0 if rate >= declared else 1


if __name__ == "__main__":
    sys.exit(main())
