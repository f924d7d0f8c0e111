"""Bound, plan and replay of a cycle as ``hmv-gym oracle`` gives them, cached by cycle, config and code."""

from __future__ import annotations

import dataclasses
import hashlib
import json
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from hmv_gym import cycles as cycles_mod
from hmv_gym.envs.rules import EpisodeParams
from hmv_gym.fileio import write_atomic
from hmv_gym.oracle.dp import OracleGrid, solve
from hmv_gym.oracle.replay import plan_from_json, replay
from hmv_gym.physics.numerics import CACHE_ROOT, cache_base
from hmv_gym.physics.params import PowertrainParams, load_params
from hmv_gym.protocol.gate import feasible
from hmv_gym.traces import Cycle
from hmv_gym.units import GASOLINE_LHV_J_KG

__all__ = ["cache_dir", "cache_key", "oracle", "plan_from_json"]


def cache_key(cycle: Cycle, params: PowertrainParams, grid: OracleGrid, ep: EpisodeParams) -> str:
    """A digest of the cycle's points, the parameters, the grid, the episode rules and the code version."""
    digest = hashlib.sha256()
    digest.update(np.ascontiguousarray(np.stack([cycle.time_s, cycle.speed_mps, cycle.grade])).tobytes())
    payload = {"params": params.to_dict(), "grid": dataclasses.asdict(grid), "ep": dataclasses.asdict(ep),
               "code": CACHE_ROOT.name}  # fmt: skip
    digest.update(json.dumps(payload, sort_keys=True, default=str).encode())
    return digest.hexdigest()[:20]


def cache_dir() -> Path:
    """Where oracle results are kept: ``oracle`` in the package's cache folder."""
    return cache_base() / "oracle"


def oracle(
    cycle: str | Cycle,
    config: Any = None,
    grid: OracleGrid | None = None,
    *,
    use_cache: bool = True,
    progress: Callable[[float], None] | None = None,
) -> dict[str, Any]:
    """Bound, plan and replay of ``cycle`` as the JSON of ``hmv-gym oracle``; cached by cycle, config, code."""
    started = time.perf_counter()
    grid = grid or OracleGrid()
    params = load_params(config)
    cyc = cycles_mod.load(cycle)
    ep = EpisodeParams()
    path = cache_dir() / f"{cyc.name}-{cache_key(cyc, params, grid, ep)}.json"
    if use_cache and path.exists():
        if progress:
            progress(1.0)
        return json.loads(path.read_text())
    result = solve(cyc, params, grid, ep, progress=progress)
    # The plan replayed: inside the band by a margin, launching with a torque reserve; if its replay
    # overheats the oil (the DP has no oil state), its heat is priced and its pressure capped, more each time.
    price = 1.0 / (0.3 * GASOLINE_LHV_J_KG)  # a joule of heat at the price of a joule of work at 30 %
    plan_grid = dataclasses.replace(grid, dv_m_s=grid.plan_dv_m_s)
    tries = []
    for heat_weight, load_share in ((0.0, 0.97), (price, 0.97), (price, 0.9), (3.0 * price, 0.9), (3.0 * price, 0.8)):
        plan = solve(cyc, params, plan_grid, ep, margin_kmh=grid.replay_margin_kmh,
                     min_engine_rpm=grid.replay_launch_rpm, heat_weight=heat_weight, load_share=load_share,
                     interpolate=False)  # fmt: skip
        valid = feasible(replay(plan, cyc, params))[0]
        tries.append({"heat_weight_kg_j": heat_weight, "load_share": load_share, "valid": valid})
        if valid:
            break
    data = result.to_json()
    data["replay"] = plan.replay
    data["replay_plan_fuel_g"] = plan.bound_fuel_g
    data["plan"] = plan.to_json()["plan"]
    data["run_time_s"] = time.perf_counter() - started
    data["replay_tries"] = tries
    data["replay"] = json.loads(json.dumps(data["replay"], default=_json))
    if progress:
        progress(1.0)
    if use_cache:
        path.parent.mkdir(parents=True, exist_ok=True)
        write_atomic(path, json.dumps(data) + "\n")
    return data


def _json(value: Any) -> Any:
    if isinstance(value, (np.floating, np.integer)):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    raise TypeError(f"not JSON: {type(value).__name__}")
