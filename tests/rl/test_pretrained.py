"""The committed PPO agents (one per track and training seed) load and reproduce their leaderboard rows."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from hmv_gym.protocol.leaderboard import PPO_RUNS, Agent, default_agents, evaluate, ppo_agent

ROOT = Path(__file__).resolve().parents[2]
RUNS = [(t, run) for t, runs in PPO_RUNS.items() for run in runs]


@pytest.mark.parametrize(("track", "run"), RUNS)
def test_the_pretrained_agents_are_committed_with_their_config_and_track(track: str, run: str) -> None:
    import yaml

    folder = ROOT / run
    for name in ("model.zip", "vecnormalize.pkl", "run.yaml"):
        assert (folder / name).is_file(), name
    assert (folder / "model.zip").stat().st_size < 2_000_000  # small files
    record = yaml.safe_load((folder / "run.yaml").read_text())
    assert record["status"] == "complete" and record["track"] == track
    assert record["config"]["fair_cost"] and record["config"]["residual"]["crawl_guard_kmh"] == 50.0
    assert record["selection"]["track"] == track
    assert default_agents(track)["ppo"] == PPO_RUNS[track] and ppo_agent(track) in PPO_RUNS[track]
    assert [yaml.safe_load((ROOT / r / "run.yaml").read_text())["seed"] for r in PPO_RUNS[track]] == [0, 1, 2]


@pytest.mark.parametrize(("track", "cycle"), [("regulatory", "hwfet"), ("eco", "nedc")])
def test_the_leaderboard_rows_of_the_pretrained_agent_reproduce(track: str, cycle: str) -> None:
    board = json.loads((ROOT / "leaderboard.json").read_text())["tracks"][track]
    for name, source in (("ppo", ppo_agent(track)), ("passive", "passive")):
        cell = board["results"][name]["cycles"][cycle]
        committed = cell["per_seed"][str(PPO_RUNS[track].index(ppo_agent(track)))] if name == "ppo" else cell
        summary = evaluate(Agent(name, source), [cycle])[0]
        assert summary["fuel_l_per_100km"] == pytest.approx(committed["fuel_l_per_100km"]["mean"], rel=5e-3)
        assert summary["time_outside_band_s"] == pytest.approx(committed["time_outside_band_s"]["mean"], abs=0.5)
