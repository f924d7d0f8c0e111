"""Bound, plan and replay of a cycle as ``hmv-gym oracle`` gives them, cached by cycle, config and code."""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from hmv_gym import cycles as cycles_mod
from hmv_gym.envs.rules import EpisodeParams
from hmv_gym.fileio import read_cache, write_atomic
from hmv_gym.oracle.causal import CausalPrices, mpc_plan
from hmv_gym.oracle.dp import NO_PRICES, OracleGrid, OracleResult, Prices, Problem, problem
from hmv_gym.oracle.dual import Candidate, Tuned, fair_fuel, ratings, solve_track
from hmv_gym.oracle.replay import plan_from_json, replay
from hmv_gym.physics.numerics import CACHE_ROOT, cache_base
from hmv_gym.physics.params import PowertrainParams, load_params
from hmv_gym.protocol import fair
from hmv_gym.protocol.fair import family_drives
from hmv_gym.protocol.tracks import Track
from hmv_gym.protocol.tracks import track as track_of
from hmv_gym.traces import Cycle
from hmv_gym.units import GASOLINE_LHV_J_KG, fuel_l_per_100km

__all__ = ["cache_dir", "cache_key", "oracle", "plan_from_json"]


def cache_key(cycle: Cycle, params: PowertrainParams, grid: OracleGrid, ep: EpisodeParams,
              track: Track | None = None, correction: Any = None) -> str:  # fmt: skip
    """A digest of the cycle, parameters, grid, episode rules, track, fair score's correction and code version."""
    digest = hashlib.sha256()
    digest.update(np.ascontiguousarray(np.stack([cycle.time_s, cycle.speed_mps, cycle.grade])).tobytes())
    payload = {"params": params.to_dict(), "grid": dataclasses.asdict(grid), "ep": dataclasses.asdict(ep),
               "track": track.spec() if track else None, "correction": correction, "code": CACHE_ROOT.name}  # fmt: skip
    digest.update(json.dumps(payload, sort_keys=True, default=str).encode())
    return digest.hexdigest()[:20]


def cache_dir() -> Path:
    """Where oracle results are kept: ``oracle`` in the package's cache folder."""
    return cache_base() / "oracle"


ORACLE_KEYS = ("cycle", "track", "bound_fuel_g", "bound_fuel_l_per_100km", "grid", "causal", "optimism", "replay",
               "replay_fair", "replay_valid", "replay_invalid", "plan", "replay_tries", "run_time_s")  # fmt: skip
"""The entries an :func:`oracle` result must have; a cached file without one of them is damaged (recomputed)."""

REPLAY_TRIES = 4
"""How many plans :func:`oracle` replays at most before it keeps the best valid one (or says none is)."""


def oracle(
    cycle: str | Cycle,
    config: Any = None,
    grid: OracleGrid | None = None,
    *,
    track: str = "regulatory",
    use_cache: bool = True,
    progress: Callable[[float], None] | None = None,
) -> dict[str, Any]:
    """Bound, replay and causal reference of ``cycle`` under ``track``'s rules: ``hmv-gym oracle``'s JSON; cached.

    The bound is the dual bound of :func:`hmv_gym.oracle.dual.solve_track` on the fair score (its
    correction fitted for this cycle and config, :mod:`hmv_gym.protocol.fair`); the replay drives a
    grid-only plan under the same rules with a launch reserve, tightened where each replay failed
    (:func:`_tighten`), up to :data:`REPLAY_TRIES` times; ``optimism`` sets the DP's charges for that plan
    beside the env's book; ``causal`` is :mod:`hmv_gym.oracle.causal`'s controller, replayed.
    """
    started = time.perf_counter()
    grid = grid or OracleGrid()
    params = load_params(config)
    cyc = cycles_mod.load(cycle)
    ep = EpisodeParams()
    tr = track_of(track)
    if isinstance(cycle, str) and config is None:  # the protocol's cycles: the correction the board uses
        entry = fair.corrections([cycle])[cyc.name]
        base, correction = entry["base"], entry["correction"]
    else:
        base, correction = _fitted(cyc, params)
    slope = _slope(correction)
    path = cache_dir() / f"{cyc.name}-{tr.name}-{cache_key(cyc, params, grid, ep, tr, correction)}.json"
    cached = read_cache(path, ORACLE_KEYS) if use_cache else None
    if cached is not None:
        if progress:
            progress(1.0)
        return cached
    p = problem(cyc, params, grid, ep)
    band, band_kg = p.solve(NO_PRICES)
    if progress:
        progress(0.2)
    bound = solve_track(p, tr, slope, band_kg)
    if progress:
        progress(0.6)
    data = _bound_json(cyc.name, tr.name, bound, band, correction, grid)
    # The replayed plan: the same rules on the grid alone, launching with a torque reserve, a little inside
    # the track's limits; each failed replay tightens the next plan where it failed (_tighten). On eco a plan
    # under the regulatory rules (which keeps eco's too) is replayed as well, and the better valid one kept.
    tries: list[dict[str, Any]] = []
    best = None
    for rules in (tr,) if tr.iwr_pct is not None else (tr, track_of("regulatory")):
        knobs = {"margin_kmh": 0.0 if rules.iwr_pct is not None else grid.replay_margin_kmh, "heat_weight": 0.0,
                 "load_share": 0.97, "iwr_shift_pct": 0.0}  # fmt: skip
        for n in range(REPLAY_TRIES):
            rp, chosen, summary = _replay_plan(cyc, params, grid, ep, rules, knobs, slope, bound.bound.prices)
            ok, why = tr.gate(summary)
            scored = fair.score(summary, correction, base)
            fair_fuel_replay = scored["fair_fuel_l_per_100km"]
            tries.append({"rules": rules.name, **knobs, "valid": ok, "invalid": why,
                          "fair_fuel_l_per_100km": fair_fuel_replay, "plan": chosen.summary()})  # fmt: skip
            if best is None or (ok, -fair_fuel_replay) > (best[0], -best[4]["fair_fuel_l_per_100km"]):
                best = (ok, rp, chosen, summary, scored)
            if ok:
                break
            if progress:
                progress(0.6 + 0.3 * (n + 1) / REPLAY_TRIES)
            _tighten(knobs, why, summary["j2951"]["IWR"] - chosen.ratings["IWR"])
    assert best is not None
    causal, causal_plan, causal_problem = _causal(cyc, params, grid, ep, tr, correction, base)
    data["causal"] = causal
    if (causal["valid"], -causal["fair"]["fair_fuel_l_per_100km"]) > (best[0], -best[4]["fair_fuel_l_per_100km"]):
        # The causal reference's plan keeps the rules too: a replay no better than it would not be the oracle's best.
        best = (True, causal_problem, causal_plan, causal["summary"], causal["fair"])
        tries.append({"rules": "causal reference's plan", "valid": True, "invalid": "",
                      "fair_fuel_l_per_100km": causal["fair"]["fair_fuel_l_per_100km"]})  # fmt: skip
    _, rp, chosen, summary, scored = best
    ok, why = tr.gate(summary)  # the best valid replay, or (none valid) the best invalid one, marked invalid
    data["optimism"] = optimism(rp.terms(chosen.plan), summary["energy"])
    data.update(replay=json.loads(json.dumps(summary, default=_json)), replay_fair=scored, replay_valid=ok,
                replay_invalid=why, replay_plan=chosen.summary(), replay_plan_fuel_g=chosen.plan.bound_fuel_g,
                plan=chosen.plan.to_json()["plan"], replay_tries=tries,
                run_time_s=time.perf_counter() - started)  # fmt: skip
    if progress:
        progress(1.0)
    write_atomic(path, json.dumps(data, default=_json) + "\n")  # without use_cache too: it replaces the entry
    return data


def _replay_plan(cyc: Cycle, params: PowertrainParams, grid: OracleGrid, ep: EpisodeParams, rules: Track,
                 knobs: dict[str, float], slope: float | None,
                 start: Prices) -> tuple[Problem, Candidate, dict[str, Any]]:  # fmt: skip
    """A grid-only plan under ``rules`` with the replay's launch reserve and ``knobs``, and its replay's summary."""
    rp = problem(cyc, params, dataclasses.replace(grid, dv_m_s=grid.plan_dv_m_s), ep, margin_kmh=knobs["margin_kmh"],
                 min_engine_rpm=grid.replay_launch_rpm, heat_weight=knobs["heat_weight"],
                 load_share=knobs["load_share"])  # fmt: skip
    _, rp_band = rp.solve(NO_PRICES, interpolate=False)
    tuned = solve_track(rp, rules, slope, rp_band, interpolate=False, iwr_inside_pct=0.5, rmsse_inside_kmh=0.1,
                        iwr_shift_pct=knobs["iwr_shift_pct"], start=start, sweeps=1, steps=6)  # fmt: skip
    chosen = tuned.plan or min(tuned.tried, key=lambda c: c.fair_g)
    return rp, chosen, replay(chosen.plan, cyc, params)


REPLAY_HEAT_PRICE = 1.0 / (0.3 * GASOLINE_LHV_J_KG)
"""The first price of the plan's transmission heat when a replay overheats: a joule at the price of a joule of
work at 30 % (kg of fuel per J), tripled at each further overheating."""


def _tighten(knobs: dict[str, float], why: str, iwr_excess_pct: float) -> None:
    """The next replayed plan's settings after a replay failed for ``why`` (the gate's reasons).

    Outside the band: 0.4 km/h further inside it (to 1.2). IWR outside its range: the range moved down by
    what the env measured above the plan. The oil over its limit: the heat priced (tripled each time) and
    the torque capped 0.1 lower (to 0.7 of relief's).
    """
    if "outside the band" in why:
        knobs["margin_kmh"] = min(knobs["margin_kmh"] + 0.4, 1.2)
    if "IWR" in why and math.isfinite(iwr_excess_pct):
        knobs["iwr_shift_pct"] += iwr_excess_pct
    if "oil" in why:
        knobs["heat_weight"] = 3.0 * knobs["heat_weight"] if knobs["heat_weight"] > 0.0 else REPLAY_HEAT_PRICE
        knobs["load_share"] = max(knobs["load_share"] - 0.1, 0.7)


TRANSMISSION_TERMS = ("relief_j", "valve17_j", "channel_j", "leakage_j", "makeup_j", "machine_friction_j",
                      "carrier_drag_j", "final_drive_j", "freewheel_j")  # fmt: skip
"""The env's energy-book terms between the engine and the wheels (the DP's ``transmission_j``)."""


def optimism(dp: dict[str, float], book: dict[str, float]) -> dict[str, Any]:
    """The DP's charge of each term of a plan beside the env's book of its replay.

    Each term's ``excess_pct``: what the env spends beyond the DP, as a share of the env's engine work
    (so, to first order, of its fuel); the fuel's as a share of the env's fuel.
    """
    env = {
        "engine_work_j": book["engine_work_j"],
        "transmission_j": sum(book[k] for k in TRANSMISSION_TERMS),
        "road_j": book["rolling_j"] + book["aero_j"],
        "brake_j": book["brake_j"],
    }
    work = book["engine_work_j"]
    out: dict[str, Any] = {k: {"dp": dp[k], "env": env[k], "excess_pct": 100.0 * (env[k] - dp[k]) / work}
                           for k in env}  # fmt: skip
    fuel_dp = dp["fuel_driving_kg"] + dp["fuel_coasting_kg"]
    out["fuel_kg"] = {"dp": fuel_dp, "env": book["fuel_kg"], "excess_pct": 100.0 * (book["fuel_kg"] / fuel_dp - 1.0)}
    out["fuel_coasting_kg"] = dp["fuel_coasting_kg"]
    out["env_transmission_j"] = {k: book[k] for k in TRANSMISSION_TERMS}
    return out


CAUSAL_TRAIN_CYCLE = "wltc_3b"
"""The cycle the causal reference's prices are tuned on (a training cycle of the protocol)."""
CAUSAL_TARGETS = (-6.0, 1.0)
"""The causal reference's feedback targets on ``regulatory``: IWR (%) and RMSSE (km/h) on the DP's terms,
below the track's limits by what the tracker adds in the env (on HWFET about 10 points of IWR, on FTP-75 3)."""


def _causal(cyc: Cycle, params: PowertrainParams, grid: OracleGrid, ep: EpisodeParams, tr: Track,
            correction: dict[str, Any], base: dict[str, Any]) -> tuple[dict[str, Any], Candidate, Problem]:  # fmt: skip
    """The causal reference on ``cyc``: its JSON (the plan replayed, scored and gated), its plan and the model."""
    started = time.perf_counter()
    setting = causal_setting(params, grid, ep, tr)
    prices = CausalPrices(**setting["prices"])
    targets = None if setting["targets"] is None else tuple(setting["targets"])
    p = _causal_problem(cyc, params, grid, ep)
    plan = mpc_plan(p, prices, ep, margin_kmh=grid.replay_margin_kmh, targets=targets)
    summary = replay(plan, cyc, params)
    ok, why = tr.gate(summary)
    r = ratings(p, plan.speed_mps)
    plan_fair_g = fair_fuel(plan.bound_fuel_g, r, _slope(correction))
    data = {
        "summary": json.loads(json.dumps(summary, default=_json)),
        "fair": fair.score(summary, correction, base),
        "valid": ok,
        "invalid": why,
        "plan_fuel_g": plan.bound_fuel_g,
        "plan_fair_l_per_100km": fuel_l_per_100km(plan_fair_g / 1e3, plan.distance_m),
        "plan_ratings": r,
        "setting": setting,
        "run_time_s": time.perf_counter() - started,
    }
    return data, Candidate(NO_PRICES, plan, math.nan, plan_fair_g, ok, r), p


def _causal_problem(cyc: Cycle, params: PowertrainParams, grid: OracleGrid, ep: EpisodeParams) -> Problem:
    """The reduced model the causal reference plans on: the replayed plans' grid and launch reserve."""
    return problem(cyc, params, dataclasses.replace(grid, dv_m_s=grid.plan_dv_m_s), ep,
                   min_engine_rpm=grid.replay_launch_rpm)  # fmt: skip


def causal_setting(params: PowertrainParams, grid: OracleGrid, ep: EpisodeParams, tr: Track) -> dict[str, Any]:
    """The causal reference's prices and feedback targets for ``tr``, chosen on :data:`CAUSAL_TRAIN_CYCLE`; cached.

    Each track's bound prices there (:func:`~hmv_gym.oracle.dual.solve_track`); on ``regulatory`` with the
    feedback :data:`CAUSAL_TARGETS`. On ``eco`` both settings are driven there (the regulatory one keeps
    eco's rules too) and the one whose replay scores better is kept, as one would pick an agent on its
    training cycle; the cycle driven is never looked at.
    """
    cyc = cycles_mod.load(CAUSAL_TRAIN_CYCLE)
    path = cache_dir() / f"causal-{tr.name}-{cache_key(cyc, params, grid, ep, tr)}.json"
    cached = read_cache(path, ("rules", "prices", "targets", "tuned_on", "candidates"))
    if cached is not None:
        return cached
    base, correction = _fitted(cyc, params)
    slope = _slope(correction)
    p = problem(cyc, params, grid, ep)
    band = p.solve(NO_PRICES)[1]
    settings: list[dict[str, Any]] = []
    for rules in (tr,) if tr.iwr_pct is not None else (tr, track_of("regulatory")):
        pr = solve_track(p, rules, slope, band).bound.prices
        settings.append({"rules": rules.name, "prices": {"energy_kg_j": pr.energy / float(p.trace_sums[2]),
                         "inertia_kg_j": pr.inertia, "error_kg_m2_s": pr.error},
                         "targets": list(CAUSAL_TARGETS) if rules.iwr_pct is not None else None})  # fmt: skip
    if len(settings) > 1:
        rp = _causal_problem(cyc, params, grid, ep)
        for setting in settings:
            targets = None if setting["targets"] is None else tuple(setting["targets"])
            plan = mpc_plan(rp, CausalPrices(**setting["prices"]), ep, margin_kmh=grid.replay_margin_kmh,
                            targets=targets)  # fmt: skip
            summary = replay(plan, cyc, params)
            setting["train_valid"] = tr.gate(summary)[0]
            setting["train_fair_l_per_100km"] = fair.score(summary, correction, base)["fair_fuel_l_per_100km"]
        settings.sort(key=lambda x: (not x["train_valid"], x["train_fair_l_per_100km"]))
    chosen = {**settings[0], "tuned_on": cyc.name, "candidates": settings}
    write_atomic(path, json.dumps(chosen) + "\n")
    return chosen


def _fitted(cyc: Cycle, params: PowertrainParams) -> tuple[dict[str, Any], dict[str, Any]]:
    """The passive drive of ``cyc`` and the fair correction fitted on its family (:mod:`hmv_gym.protocol.fair`)."""
    base, members = family_drives([cyc], params)[cyc.name]
    return base, fair.fit(base, members)


def _slope(correction: dict[str, Any]) -> float | None:
    """The fair slope of a correction (None where the family left it without one)."""
    return None if correction.get("coef") is None else float(correction["coef"][0])


def _bound_json(name: str, track: str, bound: Tuned, band: OracleResult, correction: dict[str, Any],
                grid: OracleGrid) -> dict[str, Any]:  # fmt: skip
    """The bound's part of :func:`oracle`'s JSON."""
    best = bound.plan or bound.bound
    distance = best.plan.distance_m
    return {
        "cycle": name,
        "track": track,
        "bound_fuel_g": bound.bound.dual_g,
        "bound_fuel_l_per_100km": fuel_l_per_100km(bound.bound.dual_g / 1e3, distance),
        "bound_distance_km": distance / 1e3,
        "bound_plan": best.summary(),
        "bound_plan_fair_l_per_100km": fuel_l_per_100km(best.fair_g / 1e3, distance),
        "bound_gap_pct": bound.gap_pct,
        "bound_plan_passes": bound.plan is not None,  # False: no plan tried kept the rules (the bound is not certified)
        "bound_solves": len(bound.tried),
        "band_bound_fuel_g": band.bound_fuel_g,
        "band_bound_l_per_100km": band.bound_fuel_l_per_100km,
        "correction": correction,
        "grid": dataclasses.asdict(grid),
    }


def _json(value: Any) -> Any:
    if isinstance(value, (np.floating, np.integer)):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    raise TypeError(f"not JSON: {type(value).__name__}")
