"""Run a policy over a cycle and keep what happened: the loop under ``hmv-gym simulate`` and the leaderboard.

A *policy* is any callable ``policy(obs) -> action`` with an optional
``reset()``; :mod:`hmv_gym.policies.passive` has the passive driver and a random policy.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from hmv_gym import cycles as cycles_mod
from hmv_gym.envs.batch import DriveBatch
from hmv_gym.envs.hmvariator import HMVariatorEnv
from hmv_gym.physics.params import load_params
from hmv_gym.policies import passive
from hmv_gym.policies.passive import PassiveDriver, RandomPolicy

TRACE_FIELDS = (
    "time_s", "speed_mps", "ref_speed_mps", "throttle", "valve", "engine_speed_rad_s", "engine_torque_nm",
    "carrier_speed_rad_s", "p1_pa", "p2_pa", "oil_temp_c", "fuel_g", "brake_n",
)  # fmt: skip


@dataclass
class Episode:
    """The summary of one episode and, if recorded, its per-step trace (arrays by field)."""

    summary: dict[str, Any]
    trace: dict[str, np.ndarray] = field(default_factory=dict)
    total_reward: float = 0.0


def run_episode(
    env: HMVariatorEnv | gym.Env,
    policy: Callable[[np.ndarray], Any],
    *,
    seed: int | None = None,
    record: bool = False,
    progress: Callable[[float], None] | None = None,
) -> Episode:
    """Drive one whole episode of ``env`` (unwrapped or not) with ``policy``.

    ``progress``, if given, is called with the fraction of the cycle done
    about every 1 %. With ``record`` the per-step values of
    :data:`TRACE_FIELDS` are kept (memory grows with the trip: about 100 bytes
    per step).

    A :class:`~hmv_gym.policies.passive.PassiveDriver` on an unwrapped env, not
    recording, drives in one compiled call (:func:`hmv_gym.policies.passive.drive`):
    the same episode, bit for bit, as stepping the env with it.
    """
    if hasattr(policy, "reset"):
        policy.reset()
    obs, _ = env.reset(seed=seed)
    if type(policy) is PassiveDriver and not record and env is env.unwrapped and isinstance(env, HMVariatorEnv):
        passive.drive(env, policy)
        if progress is not None:
            progress(1.0)
        b = env.batch
        return Episode(summary=b.summary(0), total_reward=float(b.episodes["episode_return"][0]))
    rows: list[tuple[float, ...]] = []
    total = 0.0
    base: Any = env.unwrapped
    duration = base.cycle.duration_s
    next_tick = 0.0
    while True:
        obs, reward, terminated, truncated, info = env.step(policy(obs))
        total += float(reward)
        if record:
            t = float(base.batch.episodes["t_s"][0])
            rows.append((t, *(float(info[k]) for k in TRACE_FIELDS[1:])))
        if progress is not None:
            frac = float(base.batch.episodes["t_s"][0]) / duration if duration > 0 else 1.0
            if frac >= next_tick:
                progress(min(frac, 1.0))
                next_tick = frac + 0.01
        if terminated or truncated:
            break
    summary = info.get("episode_summary") or base.batch.summary(0)
    trace = {}
    if record:
        arr = np.array(rows)
        trace = {name: arr[:, k] for k, name in enumerate(TRACE_FIELDS)}
    return Episode(summary=summary, trace=trace, total_reward=total)


def passive_drives(pairs: Sequence[tuple[Any, Any]], *, dt: float = 0.1, episode: Any = None) -> list[dict[str, Any]]:
    """The passive baseline's episode summary of every ``(design, cycle)`` pair, all driven in one compiled call.

    ``design``: anything :func:`~hmv_gym.physics.params.load_params` accepts (``None``: the
    default car); ``cycle``: a name, a CSV path or a :class:`~hmv_gym.cycles.Cycle`. All designs
    share one drivetrain and substep. Each summary is, bit for bit, the one
    ``hmv-gym simulate --config DESIGN --cycle CYCLE`` gives; the drives are spread over the cores.
    Equal designs share one parameter record (about 140 kB each, the engine map included).
    """
    items = list(pairs)
    if not items:
        raise ValueError("passive_drives: pairs is empty, expected (design, cycle) pairs")
    designs: list[Any] = []
    design_of: dict[str, int] = {}
    cycles: list[Any] = []
    cycle_of: dict[Any, int] = {}  # by the name or path given, or a Cycle's identity: each loaded once
    env_design, env_cycle = [], []
    seen: dict[int, tuple[Any, str]] = {}
    for n, pair in enumerate(items):
        if not (isinstance(pair, tuple) and len(pair) == 2):
            raise ValueError(f"passive_drives: pairs[{n}] = {pair!r}, expected a (design, cycle) pair")
        if id(pair[0]) not in seen:  # the same object given with several cycles is read once
            params = load_params(pair[0])
            seen[id(pair[0])] = (params, json.dumps(params.to_dict(), sort_keys=True, default=str))
        params, key = seen[id(pair[0])]
        env_design.append(design_of.setdefault(key, len(designs)))
        if env_design[-1] == len(designs):
            designs.append(params)
        ckey = pair[1] if isinstance(pair[1], (str, Path)) else id(pair[1])
        if ckey not in cycle_of:
            cycle_of[ckey] = len(cycles)
            cycles.append(cycles_mod.load(pair[1]))
        env_cycle.append(cycle_of[ckey])
    batch = DriveBatch(len(items), cycles, dt=dt, config=designs[0], episode=episode)
    batch.set_cycles(cycles, np.array(env_cycle))
    if len(designs) > 1:
        batch.set_designs(designs, np.array(env_design))
    passive.drive(batch)
    return [batch.summary(i) for i in range(len(items))]


def policy_by_name(name: str, env: Any, seed: int = 0, what: str = "policy") -> Any:
    """A policy by name: ``passive``, ``random`` (seeded), or the path of a saved PPO run folder."""
    if name == "passive":
        return PassiveDriver.for_env(env)
    if name == "random":
        return RandomPolicy(seed=seed)
    if Path(name).exists():
        from hmv_gym.policies.ppo import load_policy

        return load_policy(name)
    raise ValueError(f"{what} {name!r}: expected passive, random or the path of a saved PPO run folder")
