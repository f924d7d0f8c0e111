"""The committed PPO agents (one per training seed) load and reproduce their leaderboard rows (leaderboard.json)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from hmv_gym.protocol.leaderboard import DEFAULT_AGENTS, PPO_AGENT, PPO_RUNS, Agent, evaluate

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("run", PPO_RUNS)
def test_the_pretrained_agents_are_committed_with_their_config(run: str) -> None:
    import yaml

    folder = ROOT / run
    for name in ("model.zip", "vecnormalize.pkl", "run.yaml"):
        assert (folder / name).is_file(), name
    assert (folder / "model.zip").stat().st_size < 2_000_000  # small files
    record = yaml.safe_load((folder / "run.yaml").read_text())
    assert record["status"] == "complete"
    assert DEFAULT_AGENTS["ppo"] == PPO_RUNS and PPO_AGENT in PPO_RUNS
    assert [yaml.safe_load((ROOT / r / "run.yaml").read_text())["seed"] for r in PPO_RUNS] == [0, 1, 2]


@pytest.mark.parametrize("run", PPO_RUNS)
def test_the_pretrained_agents_are_evaluated_with_the_crawl_guard_their_evaluation_yaml_adds(run: str) -> None:
    from hmv_gym.policies.ppo import PPOPolicy

    policy = PPOPolicy(ROOT / run)
    assert policy.record["config"]["residual"].get("crawl_guard_kmh") is None  # not trained with it
    assert policy.residual is not None and policy.residual.crawl_guard_kmh == 50.0
    assert policy.label == "PPO, residual over the passive driver (+ crawl_guard_kmh after training)"


@pytest.mark.parametrize("cycle", ["hwfet", "nedc"])
def test_the_leaderboard_rows_of_the_pretrained_agent_reproduce(cycle: str) -> None:
    board = json.loads((ROOT / "leaderboard.json").read_text())
    for name, source in (("ppo", PPO_AGENT), ("passive", "passive")):
        cell = board["results"][name]["cycles"][cycle]
        committed = cell["per_seed"][str(PPO_RUNS.index(PPO_AGENT))] if name == "ppo" else cell
        summary = evaluate(Agent(name, source), [cycle])[0]
        assert summary["fuel_l_per_100km"] == pytest.approx(committed["fuel_l_per_100km"]["mean"], rel=5e-3)
        assert summary["time_outside_band_s"] == pytest.approx(committed["time_outside_band_s"]["mean"], abs=0.5)
