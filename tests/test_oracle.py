"""The oracle: a DP bound at or below what the env reaches, a replay that passes the gate, the command."""

from __future__ import annotations

import dataclasses
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from hmv_gym import cycles
from hmv_gym.cycles import Cycle
from hmv_gym.oracle import OracleGrid, oracle, problem, solve
from hmv_gym.oracle.causal import CausalPrices, mpc_plan
from hmv_gym.oracle.dual import evaluate, limits, ratings, solve_track
from hmv_gym.protocol.drivetrains import drive, with_drivetrain
from hmv_gym.protocol.tracks import track

CYCLE = "wltc_low_3"  # 589 s, stops and launches: the short cycle of these tests
SLOPE = 0.9  # a fair slope like the protocol cycles' (0.85-0.95), for the DP-only tests


@pytest.fixture(scope="module")
def result() -> dict:
    return oracle("hwfet", use_cache=False)  # the regulatory track


def test_the_replay_passes_its_track_and_lies_above_the_bound(result: dict) -> None:
    replay = result["replay"]
    assert result["track"] == "regulatory"
    assert track("regulatory").gate(replay) == (True, "")
    assert result["replay_valid"]
    fair_replay = result["replay_fair"]["fair_fuel_l_per_100km"]
    assert result["bound_fuel_l_per_100km"] <= fair_replay
    assert result["bound_fuel_g"] <= result["bound_plan"]["plan_fair_g"] + 1e-6  # the dual bound under its plan
    assert result["band_bound_fuel_g"] <= result["bound_fuel_g"]  # the track's rules only add to the band's
    for key in ("fuel_g", "fuel_l_per_100km", "time_outside_band_s", "duration_s", "completed", "energy", "j2951"):
        assert key in replay


def test_the_replay_beats_passive_on_the_fair_score(result: dict) -> None:
    passive = drive(with_drivetrain(None, None), "hwfet")[0]
    assert result["replay_fair"]["fair_fuel_l_per_100km"] < passive["fuel_l_per_100km"]


def test_the_leaderboard_sets_the_oracle_beside_the_agents_and_each_row_s_share_of_its_saving(
    result: dict, tmp_path: Path
) -> None:
    from hmv_gym.protocol.leaderboard import Agent, run_leaderboard

    # The fixture's oracle is in the cache now (computed without it, written to it): the board reads it back.
    board = run_leaderboard([Agent("passive", "passive")], ["hwfet"], tmp_path, commit="test",
                            tracks=("regulatory",))  # fmt: skip
    entry = board["tracks"]["regulatory"]["oracle"]
    assert entry["non_causal"] and "passive" not in entry and set(entry["cycles"]) == {"hwfet"}
    cell = entry["cycles"]["hwfet"]
    assert cell["valid"] and cell["bound_fuel_l_per_100km"] == result["bound_fuel_l_per_100km"]
    assert cell["bound_fuel_l_per_100km"] <= cell["fuel_l_per_100km"]["mean"]
    assert cell["fair_fuel_l_per_100km"]["mean"] == pytest.approx(result["replay_fair"]["fair_fuel_l_per_100km"])
    passive = board["tracks"]["regulatory"]["results"]["passive"]["cycles"]["hwfet"]
    assert passive["oracle_share"] == 0.0  # the reference's own share: none of the saving
    assert 0.0 < cell["oracle_share"] < 1.0  # the replay lies above the bound: part of the saving
    assert set(board["tracks"]["regulatory"]["results"]) == {"passive"}  # a reference, not a ranked row
    md = (tmp_path / "LEADERBOARD.md").read_text()
    assert "oracle share" in md and "**oracle** (non-causal): replay" in md


def test_the_plan_keeps_to_the_band_and_couples_to_drive(result: dict) -> None:
    plan = result["plan"]
    speed, coupled = np.asarray(plan["speed_mps"]), np.asarray(plan["coupled"], dtype=bool)
    assert speed[0] == 0.0 and np.all(speed >= 0.0)
    # Accelerating needs the engine: every step that gains speed on the flat is coupled.
    gains = np.diff(speed) > 0.05
    assert np.all(coupled[:-1][gains])
    assert 0 < coupled.mean() < 1  # it coasts somewhere


@pytest.mark.parametrize("track_name", ["eco", "regulatory"])
def test_a_coarser_speed_grid_cannot_find_less_than_a_finer_grid_containing_it(track_name: str) -> None:
    """The grid-only DP on dv = 0.1 chooses among a subset of dv = 0.05's options: under the same prices (the
    track's, tuned on the coarse grid) its optimum is not lower, and neither is its dual bound."""
    coarse = problem(CYCLE, grid=OracleGrid(dv_m_s=0.1))
    fine = problem(CYCLE, grid=OracleGrid(dv_m_s=0.05))
    band = coarse.solve(interpolate=False)[1]
    tuned = solve_track(coarse, track(track_name), SLOPE, band, interpolate=False, sweeps=1, steps=4)
    prices = tuned.bound.prices
    assert prices != coarse.prices() or track_name == "eco"
    lim_c, lim_f = (limits(p, track(track_name), SLOPE) for p in (coarse, fine))
    assert lim_c == lim_f  # the same trace, the same limits
    c = evaluate(coarse, lim_c, prices, interpolate=False)
    f = evaluate(fine, lim_f, prices, interpolate=False)
    assert f.dual_g <= c.dual_g + 1e-6


def test_the_command_writes_the_json(tmp_path: Path) -> None:
    out = tmp_path / "o.json"
    r = subprocess.run([sys.executable, "-m", "hmv_gym.cli", "oracle", "--cycle", CYCLE, "--json", str(out),
                        "--quiet"], capture_output=True, text=True, timeout=900)  # fmt: skip
    assert r.returncode == 0, r.stderr
    data = json.loads(out.read_text())
    for key in ("bound_fuel_g", "bound_fuel_l_per_100km", "replay", "grid", "run_time_s"):
        assert key in data
    assert "passes the track" in r.stdout


def test_the_oracle_refuses_a_reference_drivetrain() -> None:
    with pytest.raises(ValueError, match="the oracle is the variator's"):
        solve(CYCLE, {"drivetrain": "automatic"})


@pytest.mark.parametrize("track_name", ["eco", "regulatory"])
def test_halving_each_grid_step_changes_each_tracks_bound_by_less_than_half_a_percent(track_name: str) -> None:
    """Each track's bound converges in the speed step and the time step (docs/oracle.md: whole cycles).

    The fair slope is fixed here (0.9, about the protocol cycles' 0.85-0.95): convergence is the grid's
    property, not the slope's.
    """
    full = cycles.load(CYCLE)
    keep = full.time_s <= 300.0
    short = Cycle("wltc_low_3_300s", full.time_s[keep], full.speed_mps[keep], full.grade[keep])
    g = OracleGrid()

    def bound(grid: OracleGrid) -> float:
        p = problem(short, grid=grid)
        return solve_track(p, track(track_name), SLOPE, p.solve()[1]).bound.dual_g

    base = bound(g)
    finer_v = bound(dataclasses.replace(g, dv_m_s=g.dv_m_s / 2))
    finer_t = bound(dataclasses.replace(g, dt_s=g.dt_s / 2))
    assert abs(finer_v / base - 1.0) < 0.005, (base, finer_v)
    assert abs(finer_t / base - 1.0) < 0.005, (base, finer_t)


def test_a_tracks_rules_are_priced_until_its_plan_passes() -> None:
    """Regulatory: the unpriced plan breaks the limits (WLTC low: IWR -11.7 %), the tuned one keeps them."""
    p = problem(CYCLE)
    free, band = p.solve()
    r0 = ratings(p, free.speed_mps)
    assert not (-2.0 <= r0["IWR"] <= 4.0 and r0["RMSSE_kmh"] <= 1.3), r0
    tuned = solve_track(p, track("regulatory"), SLOPE, band)
    assert tuned.plan is not None and tuned.plan.passes
    r = tuned.plan.ratings
    assert -2.0 <= r["IWR"] <= 4.0 and r["RMSSE_kmh"] <= 1.3
    assert tuned.bound.dual_g <= tuned.plan.fair_g + 1e-6
    assert tuned.bound.dual_g > 1e3 * band  # the rules cost fuel


def test_bad_prices_are_refused() -> None:
    p = problem(CYCLE)
    with pytest.raises(ValueError, match="must be >= 0"):
        evaluate(p, limits(p, track("eco"), SLOPE), p.prices(energy=-1.0))


def test_the_causal_reference_does_not_look_past_the_preview() -> None:
    """Change the trace from 200 s on: the controller's plan up to 189 s (its last decision that sees < 200 s,
    with the band's 1 s) is the same."""
    full = cycles.load(CYCLE)
    keep = full.time_s <= 300.0
    short = Cycle("short", full.time_s[keep], full.speed_mps[keep], full.grade[keep])
    changed_v = np.where(short.time_s >= 200.0, short.speed_mps * 0.7, short.speed_mps)
    changed = Cycle("short", short.time_s, changed_v, short.grade)
    prices = CausalPrices(1e-8, 3e-8, 2e-4)
    a = mpc_plan(problem(short, min_engine_rpm=1200.0), prices, targets=(-6.0, 1.0))
    b = mpc_plan(problem(changed, min_engine_rpm=1200.0), prices, targets=(-6.0, 1.0))
    upto = a.time_s <= 189.0
    assert np.array_equal(a.speed_mps[upto], b.speed_mps[upto])
    assert np.array_equal(a.coupled[upto], b.coupled[upto])
    assert not np.array_equal(a.speed_mps, b.speed_mps)  # (the change is seen once it is in the preview)


def test_the_causal_reference_refuses_a_horizon_beyond_the_preview() -> None:
    with pytest.raises(ValueError, match="horizon_s = 20"):
        mpc_plan(problem(CYCLE), CausalPrices(), horizon_s=20.0)
