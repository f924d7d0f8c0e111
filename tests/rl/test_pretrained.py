"""The committed PPO agent loads and reproduces its leaderboard rows (LEADERBOARD.md / leaderboard.json)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from hmv_gym.leaderboard import DEFAULT_AGENTS, Agent, evaluate

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("agent", ["ppo", "ppo_seed1"])
def test_the_pretrained_agents_are_committed_with_their_config(agent: str) -> None:
    folder = ROOT / DEFAULT_AGENTS[agent]
    for name in ("model.zip", "vecnormalize.pkl", "run.yaml"):
        assert (folder / name).is_file(), name
    assert (folder / "model.zip").stat().st_size < 2_000_000  # small files


@pytest.mark.parametrize("cycle", ["hwfet", "nedc"])
def test_the_leaderboard_rows_of_the_pretrained_agent_reproduce(cycle: str) -> None:
    board = json.loads((ROOT / "leaderboard.json").read_text())
    for name in ("ppo", "passive"):
        committed = board["results"][name]["cycles"][cycle]
        summary = evaluate(Agent(name, DEFAULT_AGENTS[name]), [cycle])[0]
        assert summary["fuel_l_per_100km"] == pytest.approx(committed["fuel_l_per_100km"]["mean"], rel=5e-3)
        assert summary["time_outside_band_s"] == pytest.approx(committed["time_outside_band_s"]["mean"], abs=0.5)
