"""An oracle plan driven through HMVariator-v0 by :class:`~hmv_gym.policies.tracker.PlanTracker`."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

import hmv_gym  # noqa: F401  (registers the env)
from hmv_gym import cycles as cycles_mod
from hmv_gym.oracle.dp import OracleGrid, OracleResult
from hmv_gym.physics.params import load_params
from hmv_gym.policies.passive import PassiveDriver
from hmv_gym.policies.tracker import PlanTracker
from hmv_gym.protocol.evaluation import run_episode
from hmv_gym.traces import Cycle
from hmv_gym.units import RPM_TO_RAD_S


def replay(result: OracleResult, cycle: str | Cycle, config: Any = None) -> dict[str, Any]:
    """Drive the plan through HMVariator-v0 with :class:`PlanTracker`; the episode summary (as ``simulate``)."""
    params = load_params(config)
    cyc = cycles_mod.load(cycle)
    env: Any = gym.make("HMVariator-v0", cycle=cyc, config=params).unwrapped
    summary = run_episode(env, PlanTracker(result, params, cycle=cyc, episode=env.batch.episode_params)).summary
    result.replay = summary
    return summary


def recorded_drives(data: dict[str, Any], cycle: str | Cycle, config: Any = None) -> dict[str, dict[str, np.ndarray]]:
    """The replay and the passive drive of ``cycle``, recorded step by step (for figures)."""
    params = load_params(config)
    cyc = cycles_mod.load(cycle)
    env: Any = gym.make("HMVariator-v0", cycle=cyc, config=params).unwrapped
    tracker = PlanTracker(plan_from_json(data), params, cycle=cyc, episode=env.batch.episode_params)
    replayed = run_episode(env, tracker, record=True).trace
    env = gym.make("HMVariator-v0", cycle=cyc, config=params).unwrapped
    passive = run_episode(env, PassiveDriver.for_env(env), record=True).trace
    return {"oracle replay": replayed, "passive": passive}


def plan_from_json(data: dict[str, Any]) -> OracleResult:
    """The replayed plan of an :func:`oracle` result, as an :class:`OracleResult` (to drive it again)."""
    p = data["plan"]
    grid = OracleGrid(**data["grid"])
    return OracleResult(
        data["cycle"], float(data.get("replay_plan_fuel_g", data["bound_fuel_g"])), 0.0, np.asarray(p["time_s"]),
        np.asarray(p["speed_mps"]), np.asarray(p["coupled"], dtype=bool), grid, 0.0,
        engine_rad_s=np.asarray(p["engine_rpm"]) * RPM_TO_RAD_S, engine_torque_nm=np.asarray(p["engine_torque_nm"]),
    )  # fmt: skip
