"""The results' fingerprint: hashes of what the env, the vector env and the whole-drive calls return.

A change that claims to leave behaviour alone (a reshaping, a speed-up) must leave every hash
printed here unchanged. Run it on the commit before and after and compare:

    python scripts/fingerprint.py > before.json   # at the old commit
    python scripts/fingerprint.py --compare before.json

The parts: ``single`` (a passive drive of WLTC low through ``gym.make``), ``vector`` (600 seeded
random steps of the native vector env over three cycles), ``sb3`` (the same actions through the
SB3 adapter), ``passive``, ``automatic`` and ``cvt`` (passive drives of the seven standard cycles
with each drivetrain of the default car), ``camry`` (the reference car on the seven cycles),
``residual`` (the same actions through the adapter with a residual policy, every guard on, and every
training cost), ``ppo`` (the seed-0 pretrained agent's drive of UDDS),
``oracle`` (the oracle's regulatory bound, replayed plan, replay and causal reference on WLTC low, uncached;
its run times left out).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
from typing import Any

import gymnasium as gym
import numpy as np

CYCLES = ["wltc_3b", "udds", "hwfet", "us06", "nedc", "ftp75", "wltc_3a"]
REFERENCE_CAR = "configs/vehicles/camry_2018_8at.yaml"
PPO_AGENT = "agents/pretrained/ppo_hmvariator_seed0"


def _digest(value: Any) -> str:
    return hashlib.sha256(json.dumps(value, sort_keys=True, default=str).encode()).hexdigest()[:16]


def fingerprint() -> dict[str, str]:
    import hmv_gym  # noqa: F401  (registers HMVariator-v0)
    from hmv_gym.envs import HMVariatorVectorEnv
    from hmv_gym.oracle import oracle
    from hmv_gym.policies.passive import PassiveDriver
    from hmv_gym.policies.ppo import load_policy
    from hmv_gym.policies.residual import Residual
    from hmv_gym.protocol.drivetrains import drive, with_drivetrain
    from hmv_gym.protocol.evaluation import run_episode
    from hmv_gym.rl.vecenv import HMVariatorSB3VecEnv

    out: dict[str, Any] = {}
    env = gym.make("HMVariator-v0", cycle="wltc_low_3").unwrapped
    out["single"] = run_episode(env, PassiveDriver.for_env(env)).summary
    acts = np.random.default_rng(5).uniform(-1, 1, (600, 3, 2)).astype(np.float32)
    names = ["wltc_low_3", "udds", "hwfet"]
    vec = HMVariatorVectorEnv(num_envs=3, cycle=names)
    vec.reset(seed=1)
    rows = []
    for a in acts:
        obs, r, term, trunc, _ = vec.step(a)
        rows.append([*map(float, r), *map(float, obs.ravel()), *map(bool, term), *map(bool, trunc)])
    out["vector"] = rows
    sb3 = HMVariatorSB3VecEnv(3, names)
    sb3.reset()
    rows = []
    for a in acts:
        sb3.step_async(a)
        obs, r, done, _ = sb3.step_wait()
        rows.append([*map(float, r), *map(float, obs.ravel()), *map(bool, done)])
    out["sb3"] = rows
    guards = Residual(stall_guard_rpm=700.0, lug_guard_rpm=900.0, lug_guard_held_rpm=1000.0, held_guard_braking=True,
                      catch_up_kmh=3.0, departure_cost_g_per_s=0.5, hold_at_rest=True, make_up_kmh=1.0,
                      crawl_guard_kmh=50.0)  # fmt: skip
    res = HMVariatorSB3VecEnv(3, names, residual=guards, oil_cost=[60.0, 0.5], shortfall_price_g_per_m=[0.1] * 3)
    res.reset()
    rows = []
    for a in acts:
        res.step_async(0.3 * a)
        obs, r, done, _ = res.step_wait()
        rows.append([*map(float, r), *map(float, obs.ravel()), *map(bool, done)])
    out["residual"] = rows
    env = gym.make("HMVariator-v0", cycle="udds").unwrapped
    out["ppo"] = run_episode(env, load_policy(PPO_AGENT)).summary
    out["passive"] = drive(with_drivetrain(None, None), CYCLES)
    out["automatic"] = drive(with_drivetrain(None, "automatic"), CYCLES)
    out["cvt"] = drive(with_drivetrain(None, "cvt"), CYCLES)
    out["camry"] = drive(with_drivetrain(REFERENCE_CAR, None), CYCLES)
    out["oracle"] = _without_times(oracle("wltc_low_3", use_cache=False))
    return {k: _digest(v) for k, v in out.items()}


def _without_times(value: Any) -> Any:
    """``value`` with every ``run_time_s`` left out, however deep (the oracle's JSON and its causal part)."""
    if isinstance(value, dict):
        return {k: _without_times(v) for k, v in value.items() if k != "run_time_s"}
    return value


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--compare", metavar="JSON", help="a fingerprint printed before; exit 1 if any hash differs")
    args = ap.parse_args(argv)
    now = fingerprint()
    print(json.dumps(now, indent=1))
    if args.compare:
        with open(args.compare) as f:
            before = json.load(f)
        changed = sorted(k for k in before.keys() | now.keys() if before.get(k) != now.get(k))
        if changed:
            print(f"changed: {', '.join(changed)}", file=sys.stderr)
            return 1
        print("all hashes unchanged", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
