"""Where an agent drives behind the trace, against the passive baseline on the same cycle.

Drives the passive baseline and each agent over one cycle, recording every step, and prints per
driver: fuel (L/100 km and g), the km driven against the trace's, how far it ends short, its mean
lag behind the trace while the trace moves and the share of that time more than 1 km/h behind, that
distance lost while the trace speeds up and while it holds, the mean throttle, the friction brakes'
energy, and the share of steps at full throttle with how often the throttle jumps (docs/agents.md,
items 21-24). ``--from-s`` / ``--to-s`` limit the lag and throttle figures to a time window;
``--residual KEY=VALUE`` overrides a residual setting of every PPO agent (``null`` switches a guard off).

    python research/lag_diagnosis.py --cycle CYCLE --agent RUN [--agent RUN ...] [--from-s S] [--to-s S]
                                    [--residual crawl_guard_kmh=null]
"""

from __future__ import annotations

import argparse
from typing import Any

import gymnasium as gym
import numpy as np
import yaml

from hmv_gym.policies.passive import PassiveDriver
from hmv_gym.policies.ppo import PPOPolicy
from hmv_gym.protocol.evaluation import run_episode

KMH = 3.6
MOVING_M_S = 0.1  # the trace counts as moving above this
ACCEL_M_S2 = 0.1  # the trace speeds up above this, holds within it


def setting(text: str) -> tuple[str, Any]:
    """``KEY=VALUE`` with a YAML value."""
    key, sep, value = text.partition("=")
    if not sep or not key:
        raise argparse.ArgumentTypeError(f"{text!r}: expected KEY=VALUE, e.g. crawl_guard_kmh=null")
    return key, yaml.safe_load(value)


def report(name: str, episode: Any, window: tuple[float, float], dt: float) -> str:
    """One driver's line."""
    s, tr = episode.summary, episode.trace
    t, v, ref, throttle = tr["time_s"], tr["speed_mps"], tr["ref_speed_mps"], tr["throttle"]
    short_m = 1e3 * (s["target_distance_km"] - s["distance_km"])
    lag = ref - v
    inside = (t >= window[0]) & (t <= window[1])
    moving = inside & (ref > MOVING_M_S)
    accel = np.gradient(ref, dt)
    lost_up = float(np.sum(lag[moving & (accel > ACCEL_M_S2)]) * dt)
    lost_hold = float(np.sum(lag[moving & (np.abs(accel) <= ACCEL_M_S2)]) * dt)
    jumps = np.sum(np.abs(np.diff(throttle[inside])) > 0.3) / max(np.sum(inside) * dt, dt)
    return (
        f"{name}: {s['fuel_l_per_100km']:.2f} L/100 km, {s['fuel_g']:.1f} g; {s['distance_km']:.3f} of "
        f"{s['target_distance_km']:.3f} km, {short_m:.0f} m short; "
        f"lag while moving {lag[moving].mean() * KMH:.2f} km/h "
        f"(max {lag[moving].max() * KMH:.2f}), {100 * np.mean(lag[moving] > 1.0 / KMH):.0f} % of it over 1 km/h; "
        f"lost speeding up {lost_up:.0f} m, holding {lost_hold:.0f} m; throttle {throttle[inside].mean():.3f}, "
        f"full {100 * np.mean(throttle[inside] >= 0.999):.0f} % of steps, {jumps:.2f} jumps/s; "
        f"brakes {s['energy']['brake_j'] / 1e3:.0f} kJ"
    )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cycle", required=True)
    parser.add_argument("--agent", action="append", required=True, help="a PPO run folder (repeatable)")
    parser.add_argument("--from-s", type=float, default=0.0)
    parser.add_argument("--to-s", type=float, default=float("inf"))
    parser.add_argument("--residual", type=setting, action="append", default=[], help="KEY=VALUE")
    args = parser.parse_args(argv)

    env: Any = gym.make("HMVariator-v0", cycle=args.cycle).unwrapped
    window = (args.from_s, args.to_s)
    print(report("passive", run_episode(env, PassiveDriver.for_env(env), seed=0, record=True), window, env.batch.dt))
    for run in args.agent:
        policy = PPOPolicy(run)
        if policy.residual is None and args.residual:
            parser.error(f"--residual: {run} is a direct-control agent, it has no residual")
        for key, value in args.residual:
            if not hasattr(policy.residual, key):
                parser.error(f"--residual {key}: not a residual setting")
            setattr(policy.residual, key, value)
        agent_env: Any = gym.make("HMVariator-v0", cycle=args.cycle, **policy.env_kwargs).unwrapped
        policy.bind(agent_env)
        print(report(run, run_episode(agent_env, policy, seed=0, record=True), window, agent_env.batch.dt))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
