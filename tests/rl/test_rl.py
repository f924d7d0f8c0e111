"""PPO training smoke run, the SB3 adapter, evaluation determinism, the leaderboard and its gate, configs."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

import hmv_gym  # noqa: F401
from hmv_gym.protocol.leaderboard import Agent, evaluate, feasible, run_leaderboard
from hmv_gym.rl.config import PPOConfig, load_ppo_config, ppo_config
from hmv_gym.rl.vecenv import HMVariatorSB3VecEnv
from tests.conftest import load_module

ROOT = Path(__file__).resolve().parents[2]


def _tiny(**kw) -> PPOConfig:
    cfg = load_ppo_config(ROOT / "configs" / "ppo" / "hmvariator.yaml")
    base = dict(n_envs=4, n_timesteps=512, n_steps=64, batch_size=128, n_epochs=1, eval_freq=256,
                checkpoint_freq=256, eval_cycle="wltc_low_3", selection=None)  # fmt: skip
    return dataclasses.replace(cfg, **(base | kw))


@pytest.fixture(scope="module")
def smoke_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    from hmv_gym.rl.train import train

    return train(_tiny(), tmp_path_factory.mktemp("runs") / "ppo", seed=3, argv=["test"], progress=False)


def test_smoke_training_writes_a_loadable_run(smoke_run: Path) -> None:
    import yaml

    from hmv_gym.policies.ppo import load_policy

    for name in ("model.zip", "vecnormalize.pkl", "run.yaml"):
        assert (smoke_run / name).is_file(), name
    record = yaml.safe_load((smoke_run / "run.yaml").read_text())
    assert record["status"] == "complete" and record["seed"] == 3 and record["timesteps_done"] >= 512
    assert record["config"]["n_envs"] == 4 and record["commit"]
    assert 0.0 < record["env_share_of_wall_time"] < 1.0
    assert list((smoke_run / "checkpoints").glob("step_*.zip"))
    assert list((smoke_run / "tb").rglob("events.out.tfevents.*"))
    policy = load_policy(smoke_run)
    env = gym.make("HMVariator-v0", cycle="wltc_low_3").unwrapped
    obs, _ = env.reset()
    action = policy.bind(env)(obs)
    assert action.shape == (2,) and env.action_space.contains(action)


def test_a_short_run_is_told_its_rounded_steps_and_still_evaluates(
    smoke_run: Path, tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    import yaml

    from hmv_gym.rl.train import rollout_steps, train

    cfg = _tiny(n_timesteps=300, eval_freq=10_000)  # one rollout is 4 x 64 = 256 steps: 300 runs as 512
    assert rollout_steps(cfg, 300) == 512 and rollout_steps(cfg, 256) == 256 and rollout_steps(cfg, 0) == 0
    run = train(cfg, tmp_path / "short", seed=1, argv=["test"], progress=False)
    err = capsys.readouterr().err
    assert "n_timesteps 300 runs as 512 steps, whole rollouts of n_envs 4 x n_steps 64 = 256 steps" in err
    assert "eval_freq 10000 > the run's 512 steps: one evaluation, at the end" in err
    record = yaml.safe_load((run / "run.yaml").read_text())
    assert record["timesteps_planned"] == record["timesteps_done"] == 512
    evaluations = np.load(run / "eval" / "evaluations.npz")
    assert list(evaluations["timesteps"]) == [512]  # the evaluation at the end
    assert (run / "best" / "best_model.zip").is_file()
    assert list(np.load(smoke_run / "eval" / "evaluations.npz")["timesteps"]) == [256, 512]  # no extra one


def test_training_resumes_from_the_last_checkpoint(smoke_run: Path, tmp_path: Path) -> None:
    import shutil

    import yaml

    from hmv_gym.rl.train import last_checkpoint, train

    run = tmp_path / "resumed"
    shutil.copytree(smoke_run, run)
    (run / "model.zip").unlink()  # as if killed before the end
    steps, _ = last_checkpoint(run / "checkpoints")
    train(_tiny(n_timesteps=1024), run, seed=3, argv=["test"], resume=True, progress=False)
    record = yaml.safe_load((run / "run.yaml").read_text())
    assert record["status"] == "complete" and record["timesteps_done"] >= 1024 > steps
    with pytest.raises(ValueError, match="not empty"):
        train(_tiny(), run, seed=3, progress=False)


def test_sb3_adapter_matches_the_single_env() -> None:
    cycles = ["wltc_low_3", "hwfet"]
    adapter = HMVariatorSB3VecEnv(2, cycles)
    singles = [gym.make("HMVariator-v0", cycle=c).unwrapped for c in cycles]
    obs = adapter.reset()
    for i, s in enumerate(singles):
        assert np.array_equal(obs[i], s.reset()[0])
    rng = np.random.default_rng(1)
    for _ in range(300):
        a = rng.uniform(-1, 1, (2, 2)).astype(np.float32)
        adapter.step_async(a)
        obs, rewards, dones, infos = adapter.step_wait()
        for i, s in enumerate(singles):
            o, r, term, _, info = s.step(a[i])
            assert rewards[i] == np.float32(r) and dones[i] == term
            if term:
                assert np.array_equal(infos[i]["terminal_observation"], o)
                assert infos[i]["episode_summary"]["fuel_g"] == info["episode_summary"]["fuel_g"]
                o, _ = s.reset()
            assert np.array_equal(obs[i], o)


def test_evaluation_is_deterministic(smoke_run: Path) -> None:
    for agent in (Agent("passive", "passive"), Agent("ppo", str(smoke_run))):
        a = evaluate(agent, ["wltc_low_3"])
        b = evaluate(agent, ["wltc_low_3"])
        assert json.dumps(a, sort_keys=True, default=str) == json.dumps(b, sort_keys=True, default=str)
    r = evaluate(Agent("random", "random"), ["wltc_low_3"])
    assert [s["seed"] for s in r] == [0, 1, 2]


class _StandStill:
    """An agent that never drives: throttle shut, valve open."""

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        return np.array([-1.0, 1.0], dtype=np.float32)


def _stand_still(env: object) -> _StandStill:
    """The factory of the agent that never drives (a factory takes the env)."""
    return _StandStill()


def test_leaderboard_on_a_tiny_protocol_gates_an_agent_that_does_not_drive(tmp_path: Path) -> None:
    agents = [Agent("passive", "passive"), Agent("standstill", _stand_still)]
    # Without the oracle (two cold DP cells took 250 s of CI): tests/test_oracle.py sets it on a board.
    board = run_leaderboard(agents, ["wltc_low_3"], tmp_path, commit="test", with_oracle=False)
    assert set(board["tracks"]) == {"regulatory", "eco"}
    for t, tb in board["tracks"].items():
        cells = {name: res["cycles"]["wltc_low_3"] for name, res in tb["results"].items()}
        assert cells["passive"]["valid"] and cells["passive"]["change_vs_passive_pct"] == 0.0
        # passive is its own energy-matched passive: no correction, fair fuel = raw fuel
        assert (
            cells["passive"]["fair_change_vs_passive_pct"] == 0.0
            and cells["passive"]["matched_change_pct"]["mean"] == 0.0
        )
        assert "oracle" not in tb and "oracle_share" not in cells["passive"]
        assert not cells["standstill"]["valid"]
        assert "outside the band" in cells["standstill"]["invalid_reasons"][0]
        assert abs(cells["passive"]["eer_pct"]["mean"]) < 1.0
        assert (
            tb["results"]["passive"]["results_hash"]
            != board["tracks"]["eco" if t == "regulatory" else "regulatory"]["results_hash"]
        )
    md = (tmp_path / "LEADERBOARD.md").read_text()
    assert "Generated by `hmv-gym leaderboard` at commit `test`" in md
    assert "| 1 | passive |" in md and "| invalid | standstill |" in md
    assert "**oracle**" not in md and "# Track: regulatory" in md and "# Track: eco" in md
    assert "| EER % |" in md and "| fair L/100 km |" in md
    data = json.loads((tmp_path / "leaderboard.json").read_text())
    assert data["protocol"]["cycles"] == ["wltc_low_3"]
    # A second run reuses the cached episodes and writes the same table.
    again = run_leaderboard(agents, ["wltc_low_3"], tmp_path, commit="test", with_oracle=False)
    assert again["tracks"] == board["tracks"]


def test_feasibility_gate_rules() -> None:
    ok = {"stalled": False, "overheated": False, "completed": True, "duration_s": 1000.0, "time_outside_band_s": 10.0}
    assert feasible(ok) == (True, "")
    assert not feasible(ok | {"time_outside_band_s": 10.1})[0]
    assert feasible(ok | {"stalled": True}) == (False, "engine stalled")
    assert not feasible(ok | {"completed": False})[0]


@pytest.mark.parametrize(
    ("data", "message"),
    [
        ({"n_env": 8}, "unknown key 'n_env'"),
        ({"n_envs": 8.5}, "expected a whole number"),
        ({"gamma": "high"}, "expected a number"),
        ({"learning_rate": "cos_3e-4"}, "expected a number or lin_"),
        ({"learning_rate": -1.0}, "expected > 0"),
        ({"n_envs": 3, "n_steps": 10, "batch_size": 4}, "not a multiple of batch_size"),
        ({"residual": {"throttle": 0.5}}, "residual has unknown key"),
        ({"micro_trips": "yes"}, "expected bool"),
        ({"time_scales": [1.0, 9.0]}, r"time_scales = \[1.0, 9.0\], expected a list of numbers in \[0.25, 4\]"),
        ({"time_scales": []}, "time_scales = \\[\\]"),
        ({"speed_scales": [1.0, 0.05]}, r"speed_scales = \[1.0, 0.05\], expected a list of numbers in \[0.1, 1\]"),
        ({"speed_scales": 0.5}, "expected list"),
        ({"time_scales": 1.5}, "expected list"),
        ({"synthetic": {"cnt": 3}}, "synthetic = .* expected the keys"),
        ({"synthetic": 100}, "expected dict"),
        ({"selection": {"from": 3}}, r"selection = \{'from': 3\}; expected \{from_step: steps >= 0, cycles"),
        ({"selection": {"from_step": -1}}, "selection = .* expected"),
        ({"residual": {"throttle_scale": 0.3, "hold_at_rest": "yes"}}, "residual.hold_at_rest = 'yes': expected true"),
        ({"residual": {"fresh_integral_at_rest": 1}}, "residual.fresh_integral_at_rest = 1: expected true"),
    ],
)
def test_config_validation_errors(data: dict, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        ppo_config(data)


def test_config_file_errors(tmp_path: Path) -> None:
    bad = tmp_path / "c.yaml"
    bad.write_text("CartPole-v1:\n  n_envs: 4\n")
    with pytest.raises(ValueError, match="no entry for 'HMVariator-v0'"):
        load_ppo_config(bad)
    bad.write_text("HMVariator-v0:\n  n_timesteps: 2e6\n")  # 2e6 reads as a number
    assert load_ppo_config(bad).n_timesteps == 2_000_000


def test_speed_scales_add_slow_copies_of_every_training_cycle() -> None:
    from hmv_gym.rl.train import training_cycles

    cfg = {"time_scales": [1.0, 2.0], "synthetic": {"count": 3, "duration_s": 120}}
    base = training_cycles(ppo_config(cfg), seed=4)
    both = training_cycles(ppo_config({**cfg, "speed_scales": [1.0, 0.3]}), seed=4)
    assert len(both) == 2 * len(base)
    for plain, slow in zip(base, both[len(base) :], strict=True):  # time-scaled and synthetic ones too
        np.testing.assert_array_equal(slow.time_s, plain.time_s)
        np.testing.assert_allclose(slow.speed_mps, 0.3 * plain.speed_mps, rtol=1e-15)
        assert slow.name == f"{plain.name}*0.3"


def test_time_scales_add_compressed_copies_of_the_training_pieces() -> None:
    from hmv_gym.rl.train import training_cycles

    base = training_cycles(ppo_config({}))
    both = training_cycles(ppo_config({"time_scales": [1.0, 1.5]}))
    assert len(both) == 2 * len(base)
    for plain, fast in zip(base, both[len(base) :], strict=True):
        assert fast.duration_s == pytest.approx(plain.duration_s / 1.5)
        np.testing.assert_array_equal(fast.speed_mps, plain.speed_mps)
        assert fast.name == f"{plain.name}/1.5"


def test_the_residual_guards_open_valve_17_near_a_stall_and_go_full_throttle_when_behind() -> None:
    from hmv_gym.envs import contract
    from hmv_gym.envs.batch import DriveBatch
    from hmv_gym.policies.residual import Residual

    batch = DriveBatch(3)
    w_max = batch.params.engine.max_speed_rad_s
    obs = np.zeros((3, contract.OBS_DIM), dtype=np.float32)
    obs[:, contract.Obs.speed] = 5.0 / contract.SPEED_SCALE_M_S
    obs[:, contract.Obs.ref_speed_now] = np.array([5.0, 5.0, 6.0]) / contract.SPEED_SCALE_M_S  # env 2: 3.6 km/h behind
    obs[:, contract.Obs.ref_speed_plus_1s] = obs[:, contract.Obs.ref_speed_now]
    obs[:, contract.Obs.engine_speed] = np.array([1500.0, 550.0, 1500.0]) * np.pi / 30.0 / w_max  # env 1: lugged
    shut = np.array([[0.0, -1.0]] * 3)  # the agent shuts valve 17
    plain = Residual(0.3, 0.5).bind(batch)
    guarded = Residual(0.3, 0.5, stall_guard_rpm=600.0, catch_up_kmh=2.0).bind(batch)
    for r in (plain, guarded):
        r.reset()
    (u0, v0), (u1, v1) = plain.combine(obs, shut), guarded.combine(obs, shut)
    assert v1[1] == 1.0 and v0[1] < 1.0 and v1[0] == v0[0] and v1[2] == v0[2]
    assert u1[2] == 1.0 and u0[2] < 1.0 and u1[0] == u0[0]
    # standing (the car and the trace at rest), hold_at_rest passes the passive controls
    rest = np.zeros((2, contract.OBS_DIM), dtype=np.float32)
    rest[:, contract.Obs.engine_speed] = 800.0 * np.pi / 30.0 / w_max
    rest[1, contract.Obs.ref_speed_now] = 0.5 / contract.SPEED_SCALE_M_S  # env 1: the trace has started
    push = np.array([[1.0, -1.0]] * 2)
    held = Residual(0.3, 0.5, hold_at_rest=True).bind(DriveBatch(2))
    free = Residual(0.3, 0.5).bind(DriveBatch(2))
    for r in (held, free):
        r.reset()
    (uh, vh), (uf, vf) = held.combine(rest, push), free.combine(rest, push)
    (up, vp) = free.combine(rest, np.zeros((2, 2)))
    assert uh[0] == up[0] and vh[0] == vp[0] and held.departure[0] == 0.0  # held: the passive controls
    assert uf[0] > up[0] and vf[0] < vp[0]  # without the hold the agent moves them
    assert uh[1] == uf[1] and vh[1] == vf[1]  # launching: the agent acts
    # at rest the residual's passive driver forgets the integral the agent's driving wound up, so the
    # controls hold_at_rest passes are the passive driver's own (fresh_integral_at_rest, the default)
    behind = np.zeros((1, contract.OBS_DIM), dtype=np.float32)
    behind[0, contract.Obs.speed] = 4.0 / contract.SPEED_SCALE_M_S
    behind[0, contract.Obs.ref_speed_now] = behind[0, contract.Obs.ref_speed_plus_1s] = 5.0 / contract.SPEED_SCALE_M_S
    behind[0, contract.Obs.engine_speed] = 1500.0 * np.pi / 30.0 / w_max
    launch = rest[:1].copy()
    launch[0, contract.Obs.ref_speed_plus_1s] = 0.3 / contract.SPEED_SCALE_M_S  # the trace starts within a second
    fresh = Residual(0.3, 0.5, hold_at_rest=True).bind(DriveBatch(1))
    wound = Residual(0.3, 0.5, hold_at_rest=True, fresh_integral_at_rest=False).bind(DriveBatch(1))
    clean = Residual(0.3, 0.5, hold_at_rest=True).bind(DriveBatch(1))
    for r in (fresh, wound, clean):
        r.reset()
    for _ in range(200):  # 20 s a metre per second behind the trace: the integral runs to its limit
        fresh.combine(behind, np.zeros((1, 2)))
        wound.combine(behind, np.zeros((1, 2)))
    (u_fresh, _), (u_wound, _), (u_clean, _) = (r.combine(launch, np.zeros((1, 2))) for r in (fresh, wound, clean))
    assert u_clean[0] > 0.0 and u_fresh[0] == u_clean[0]  # the passive driver's own pre-launch throttle
    assert u_wound[0] > u_clean[0] + 0.15  # wound up: the hold passes a throttle the passive driver would not give
    # the lug guard: below its speed the agent cannot shut valve 17 further than the passive driver, only open it
    lugged = np.zeros((2, contract.OBS_DIM), dtype=np.float32)
    lugged[:, contract.Obs.speed] = lugged[:, contract.Obs.ref_speed_now] = 1.0 / contract.SPEED_SCALE_M_S  # a launch
    lugged[:, contract.Obs.engine_speed] = np.array([900.0, 1200.0]) * np.pi / 30.0 / w_max  # env 0 below 1000 rpm
    lug = Residual(0.3, 0.5, lug_guard_rpm=1000.0).bind(DriveBatch(2))
    free2 = Residual(0.3, 0.5).bind(DriveBatch(2))
    for r in (lug, free2):
        r.reset()
    (_, v_pass) = free2.combine(lugged, np.zeros((2, 2)))
    (_, v_lug), (_, v_free) = (
        lug.combine(lugged, np.array([[0.0, -1.0]] * 2)),
        free2.combine(lugged, np.array([[0.0, -1.0]] * 2)),
    )
    assert v_free[0] < v_pass[0] and v_lug[0] == v_pass[0]  # below: held at the passive opening
    assert v_lug[1] == v_free[1] < v_pass[1]  # above: the agent shuts it
    (_, v_open) = lug.combine(lugged, np.array([[0.0, 1.0]] * 2))
    assert v_open[0] > v_pass[0]  # opening further is allowed
    # the held-carrier lug guard reads K w8 (output_speed), not the engine: a fast engine over slow wheels
    creep = lugged.copy()
    creep[:, contract.Obs.engine_speed] = 1970.0 * np.pi / 30.0 / w_max  # valve 17 slipping, the engine fast
    creep[:, contract.Obs.output_speed] = np.array([300.0, 1500.0]) * np.pi / 30.0 / w_max  # env 0: wheels nearly still
    held_lug = Residual(0.3, 0.5, lug_guard_rpm=1000.0, lug_guard_held_rpm=1000.0).bind(DriveBatch(2))
    held_lug.reset()
    free2.reset()
    (_, v_pass) = free2.combine(creep, np.zeros((2, 2)))
    (_, v_held), (_, v_free), (_, v_eng) = (
        held_lug.combine(creep, np.array([[0.0, -1.0]] * 2)),
        free2.combine(creep, np.array([[0.0, -1.0]] * 2)),
        lug.combine(creep, np.array([[0.0, -1.0]] * 2)),
    )
    assert v_eng[0] == v_free[0] < v_pass[0]  # the engine-speed guard does not see it
    assert v_held[0] == v_pass[0]  # the held-carrier guard keeps the passive opening
    assert v_held[1] == v_free[1] < v_pass[1]  # wheels fast enough: the agent shuts it
    # held_guard_braking: the held-carrier guard only while the car is faster than the trace a step ahead (braking)
    slow = Residual(0.3, 0.5, lug_guard_rpm=1000.0, lug_guard_held_rpm=1000.0, held_guard_braking=True)
    slow.bind(DriveBatch(2)).reset()
    launch = creep.copy()
    launch[:, contract.Obs.output_speed] = 300.0 * np.pi / 30.0 / w_max  # both: wheels nearly still
    launch[:, contract.Obs.ref_speed_plus_1s] = (
        np.array([0.5, 2.0]) / contract.SPEED_SCALE_M_S
    )  # env 0 braking, 1 launching
    free2.reset()
    (_, v_pass) = free2.combine(launch, np.zeros((2, 2)))
    (_, v_slow), (_, v_free) = (
        slow.combine(launch, np.array([[0.0, -1.0]] * 2)),
        free2.combine(launch, np.array([[0.0, -1.0]] * 2)),
    )
    assert v_slow[0] == v_pass[0]  # braking: the guard keeps the passive opening
    assert v_slow[1] == v_free[1] < v_pass[1]  # the trace runs ahead: the agent may shut it
    with pytest.raises(ValueError, match=r"held_guard_braking = true: expected a lug_guard_held_rpm"):
        Residual(0.3, 0.5, held_guard_braking=True)
    with pytest.raises(ValueError, match=r"residual.held_guard_braking = 1: expected true or false"):
        Residual(0.3, 0.5, lug_guard_held_rpm=1000.0, held_guard_braking=1)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match=r"residual.stall_guard_rpm = 5000.0: expected null or a number"):
        Residual(0.3, 0.5, stall_guard_rpm=5000.0)
    with pytest.raises(ValueError, match=r"residual.lug_guard_rpm = 50.0: expected null or a number in \[100, 3000\]"):
        Residual(0.3, 0.5, lug_guard_rpm=50.0)
    with pytest.raises(ValueError, match=r"residual.lug_guard_held_rpm = 'x': expected null or a number"):
        Residual(0.3, 0.5, lug_guard_held_rpm="x")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="residual has unknown key"):
        ppo_config({"residual": {"throttle_scale": 0.3, "guard": 1}})


def test_the_departure_cost_charges_the_training_reward_for_what_the_residual_changes() -> None:
    from hmv_gym.policies.residual import Residual

    kw = dict(throttle_scale=0.3, valve_scale=0.5, stall_guard_rpm=600.0, catch_up_kmh=2.0)
    plain = HMVariatorSB3VecEnv(3, "wltc_low_3", residual=Residual(**kw))
    costly = HMVariatorSB3VecEnv(3, "wltc_low_3", residual=Residual(**kw, departure_cost_g_per_s=2.0))
    plain.reset(), costly.reset()
    # env 0: no departure; env 1: +0.5 on the throttle (0.15 of throttle); env 2: valve 17 shut further
    # than the passive driver shuts it at rest (open), a departure of the full valve scale.
    action = np.array([[0.0, 0.0], [0.5, 0.0], [0.0, -1.0]], dtype=np.float32)
    for _ in range(5):
        plain.step_async(action), costly.step_async(action)
        (o0, r0, _, _), (o1, r1, _, _) = plain.step_wait(), costly.step_wait()
        np.testing.assert_array_equal(o0, o1)  # the cost changes the reward only
        np.testing.assert_array_equal(plain.batch.reward, costly.batch.reward)  # ... and not the env's
        d = costly.residual.departure
        assert d[0] == 0.0 and d[1] == pytest.approx(0.5, abs=1e-12) and d[2] > 0.0
        np.testing.assert_allclose(r0 - r1, 2.0 * 0.1 * d, rtol=1e-6, atol=1e-9)
    with pytest.raises(ValueError, match=r"residual.departure_cost_g_per_s = -1.0: expected grams per second"):
        Residual(0.3, 0.5, departure_cost_g_per_s=-1.0)


def test_payloads_are_drawn_per_episode_and_the_residual_driver_keeps_the_configured_car() -> None:
    from hmv_gym.policies.residual import Residual

    env = HMVariatorSB3VecEnv(16, "wltc_low_3", residual=Residual(0.3, 0.5), payload_kg=[0.0, 400.0])
    env.seed(1)
    env.reset()
    b = env.batch
    masses = b.pt.kernel.params["vehicle"]["mass_kg"]
    np.testing.assert_allclose(masses, 1500.0 + np.concatenate([[0.0], np.linspace(0.0, 400.0, 9)]))
    drawn = b.pt.design.copy()
    assert drawn.min() >= 1 and len(set(drawn.tolist())) > 3  # every env carries a drawn payload
    assert env.residual._driver.params.vehicle.mass_kg == 1500.0 and b.params.vehicle.mass_kg == 1500.0
    for _ in range(300):  # 30 s of the passive driver on one cycle, its first launch included
        env.step_async(np.zeros((16, 2), dtype=np.float32))
        env.step_wait()
    # the same driving in a heavier car burns more
    heavy, light = int(np.argmax(drawn)), int(np.argmin(drawn))
    assert drawn[heavy] > drawn[light]
    assert b.episodes["fuel_kg"][heavy] > b.episodes["fuel_kg"][light] > 0.0
    with pytest.raises(ValueError, match=r"ppo config: payload_kg = \[300, 100\], expected \[low, high\] in kg"):
        ppo_config({"payload_kg": [300, 100]})
    with pytest.raises(ValueError, match="expected list"):
        ppo_config({"payload_kg": 100})


def test_the_oil_cost_charges_the_training_reward_above_its_temperature_only() -> None:
    plain = HMVariatorSB3VecEnv(2, "wltc_low_3")
    costly = HMVariatorSB3VecEnv(2, "wltc_low_3", oil_cost=[50.0, 0.5])  # the oil starts at 60 C
    plain.reset(), costly.reset()
    costly.batch.pt.state["oil_temp_k"][1] = 273.15 + 40.0  # env 1 below the threshold: free
    plain.batch.pt.state["oil_temp_k"][1] = 273.15 + 40.0
    a = np.zeros((2, 2), dtype=np.float32)
    plain.step_async(a), costly.step_async(a)
    (_, r0, _, _), (_, r1, _, _) = plain.step_wait(), costly.step_wait()
    excess = costly.batch.pt.state["oil_temp_k"][0] - (273.15 + 50.0)
    assert excess > 9.0
    np.testing.assert_allclose(r0[0] - r1[0], 0.5 * 0.1 * excess, rtol=1e-5)
    assert r0[1] == r1[1]
    with pytest.raises(ValueError, match=r"ppo config: oil_cost = \[110, -1\], expected \[from_c in \[20, 200\]"):
        ppo_config({"oil_cost": [110, -1]})


def test_the_shortfall_cost_adds_up_to_the_price_of_the_final_shortfall() -> None:
    """Charged as the shortfall changes, an episode pays its price times the distance it ends behind the trace."""
    from hmv_gym import cycles
    from hmv_gym.protocol.evaluation import passive_drives
    from hmv_gym.rl.train import shortfall_prices

    trip = cycles.micro_trips(cycles.load("udds"))[1]
    price = shortfall_prices([trip], {"dt": 0.1})
    passive = passive_drives([(None, trip)])
    assert price[0] == pytest.approx(passive[0]["fuel_g"] / (1e3 * passive[0]["distance_km"]))
    plain = HMVariatorSB3VecEnv(1, trip)
    costly = HMVariatorSB3VecEnv(1, trip, shortfall_price_g_per_m=[0.5])
    from hmv_gym.policies.passive import PassiveDriver

    driver = PassiveDriver.for_env(plain)
    obs = plain.reset()
    costly.reset()
    paid = 0.0
    for _ in range(100000):
        a = driver(obs) - np.array([0.2, 0.0], dtype=np.float32)  # 0.1 less throttle: the car falls behind
        plain.step_async(a), costly.step_async(a)
        (obs, r0, done, info), (_, r1, _, _) = plain.step_wait(), costly.step_wait()
        paid += float(r0[0]) - float(r1[0])
        if done[0]:
            break
    summary = info[0]["episode_summary"]
    behind_m = 1e3 * (summary["target_distance_km"] - summary["distance_km"])
    assert behind_m > 5.0 and not summary["stalled"]
    assert paid == pytest.approx(0.5 * behind_m, rel=1e-3)  # float32 rewards
    with pytest.raises(ValueError, match=r"shortfall_price_g_per_m: 2 value\(s\) .*expected one finite price >= 0"):
        HMVariatorSB3VecEnv(1, trip, shortfall_price_g_per_m=[0.1, 0.2])
    assert ppo_config({"shortfall_cost": True}).shortfall_cost is True
    assert shortfall_prices([trip], {"dt": 0.1}, 3.0) == pytest.approx([3.0 * price[0]], rel=1e-12)
    assert ppo_config({"shortfall_cost": True, "shortfall_price_factor": 3}).shortfall_price_factor == 3.0
    with pytest.raises(ValueError, match=r"shortfall_price_factor = 0.0, expected a number in \(0, 20\]"):
        ppo_config({"shortfall_cost": True, "shortfall_price_factor": 0.0})
    with pytest.raises(ValueError, match=r"shortfall_price_factor = 2.0 without shortfall_cost: true prices nothing"):
        ppo_config({"shortfall_price_factor": 2.0})
    with pytest.raises(ValueError, match=r"ppo config.shortfall_cost = 1: expected bool"):
        ppo_config({"shortfall_cost": 1})


def test_synthetic_training_cycles_come_after_the_pieces_and_depend_on_the_seed() -> None:
    from hmv_gym.rl.train import training_cycles

    cfg = ppo_config({"synthetic": {"count": 3, "duration_s": 120, "max_grade": 0.02}})
    a, b = training_cycles(cfg, seed=0), training_cycles(cfg, seed=1)
    plain = training_cycles(ppo_config({}))
    assert len(a) == len(plain) + 3 and [c.name for c in a[: len(plain)]] == [c.name for c in plain]
    assert all(c.duration_s >= 120 and abs(c.grade).max() <= 0.02 for c in a[-3:])
    assert not np.array_equal(a[-1].speed_mps, b[-1].speed_mps)


@pytest.fixture(scope="module")
def second_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    from hmv_gym.rl.train import train

    return train(_tiny(), tmp_path_factory.mktemp("runs") / "ppo4", seed=4, argv=["test"], progress=False)


def test_a_row_over_training_seeds_reports_mean_std_worst_and_each_seed(
    smoke_run: Path, second_run: Path, tmp_path: Path
) -> None:
    from hmv_gym.cli import _agent

    group = Agent("tiny", (str(smoke_run), str(second_run)))
    board = run_leaderboard([Agent("passive", "passive"), group], ["wltc_low_3"], tmp_path, commit="test",
                            with_oracle=False)  # fmt: skip
    res = board["tracks"]["regulatory"]["results"]["tiny"]
    assert res["training_seeds"] == [3, 4]
    cell = res["cycles"]["wltc_low_3"]
    runs = list(cell["per_seed"].values())
    assert list(cell["per_seed"]) == ["3", "4"] and cell["n_seeds"] == 2
    fuels = [r["fuel_l_per_100km"]["mean"] for r in runs]
    assert cell["fuel_l_per_100km"]["worst"] == max(fuels)
    assert cell["fuel_l_per_100km"]["mean"] == pytest.approx(np.mean(fuels))
    assert cell["valid"] == all(r["valid"] for r in runs)
    assert all("change_vs_passive_pct" in r for r in runs)
    # Every SAE J2951 index is kept per seed, the three the table shows and the other three.
    for key in ("er_pct", "dr_pct", "eer_pct", "ascr_pct", "iwr_pct", "rmsse_kmh"):
        assert all(r[key]["mean"] is not None for r in runs), key
    md = (tmp_path / "LEADERBOARD.md").read_text()
    assert "## regulatory: tiny, each training seed" in md and "2 training" in md
    assert all("fair_change_vs_passive_pct" in r and "rms_jerk_m_s3" in r for r in runs)

    # A folder of seed runs (agents/sweep.py's output) is such a row on the command line.
    sweep = tmp_path / "sweep"
    sweep.mkdir()
    for run in (smoke_run, second_run):
        (sweep / run.name).symlink_to(run)
    assert _agent(f"tiny={sweep}", whole_row=True).source == (str(sweep / "ppo"), str(sweep / "ppo4"))
    from hmv_gym.protocol.leaderboard import ppo_agent

    assert _agent("ppo").source == ppo_agent("regulatory")  # evaluate: the committed agent of the track
    assert _agent("ppo", track="eco").source == ppo_agent("eco") != ppo_agent("regulatory")


def test_two_factories_of_one_name_are_two_agents() -> None:
    from hmv_gym.policies.rule_based import pulse_glide_driver, valve_schedule_driver

    assert Agent("rule", valve_schedule_driver).fingerprint() != Agent("rule", pulse_glide_driver).fingerprint()


def test_a_run_trained_for_one_track_is_refused_on_the_other(smoke_run: Path, tmp_path: Path) -> None:
    import shutil

    import yaml

    run = tmp_path / "eco_run"
    shutil.copytree(smoke_run, run)
    record = yaml.safe_load((run / "run.yaml").read_text())
    record["track"] = "eco"
    (run / "run.yaml").write_text(yaml.safe_dump(record))
    agents = [Agent("passive", "passive"), Agent("ppo", str(run))]
    with pytest.raises(ValueError, match="trained for the \\['eco'\\] track; refusing to rank it on the 'regulatory'"):
        run_leaderboard(agents, ["wltc_low_3"], tmp_path / "board", commit="test", with_oracle=False,
                        tracks=("regulatory",))  # fmt: skip


def test_an_invalid_row_over_seeds_names_each_failing_seed_and_its_gate() -> None:
    from hmv_gym.protocol.leaderboard import _invalid_why

    ok = {"valid": True, "invalid_reasons": []}
    bad = {"valid": False, "invalid_reasons": ["30.2 s outside the band > 5.9 s"]}
    cell = {"valid": False, "invalid_reasons": bad["invalid_reasons"], "per_seed": {"0": ok, "1": bad, "2": ok}}
    assert _invalid_why(cell) == "seed 1: 30.2 s outside the band > 5.9 s"
    assert _invalid_why({"valid": False, "invalid_reasons": ["stalled", "oil over its limit"]}) == (
        "stalled; oil over its limit"
    )


def _sweep_module():
    return load_module("agents/sweep.py")


def test_sweep_grid_points_are_every_combination_and_are_checked_before_ray() -> None:
    sweep = _sweep_module()
    base = {"n_envs": 8, "residual": {"throttle_scale": 0.5, "valve_scale": 1.0}}
    points = sweep.grid_points(
        {"HMVariator-v0": base, "grid": {"learning_rate": [1e-4, 3e-4], "residual.throttle_scale": [0.5, 1.0]}}, "f"
    )
    assert [n for n, _ in points] == [
        "learning_rate=0.0001,throttle_scale=0.5", "learning_rate=0.0001,throttle_scale=1.0",
        "learning_rate=0.0003,throttle_scale=0.5", "learning_rate=0.0003,throttle_scale=1.0",
    ]  # fmt: skip
    assert points[1][1]["residual"] == {"throttle_scale": 1.0, "valve_scale": 1.0}
    assert base["residual"]["throttle_scale"] == 0.5  # the file's mapping is not changed
    assert [n for n, _ in sweep.grid_points({"HMVariator-v0": base}, "f")] == ["base"]
    with pytest.raises(ValueError, match="unknown key 'n_env'"):
        sweep.grid_points({"HMVariator-v0": base, "grid": {"n_env": [1]}}, "f")
    bad = r"grid point throttle_scale=2.0: .*residual.throttle_scale = 2.0: expected a number in \(0, 1\]"
    with pytest.raises(ValueError, match=bad):
        sweep.grid_points({"HMVariator-v0": base, "grid": {"residual.throttle_scale": [2.0]}}, "f")
    with pytest.raises(ValueError, match="unknown top-level key"):
        sweep.grid_points({"HMVariator-v0": base, "grids": {}}, "f")


@pytest.mark.parametrize("path", sorted((ROOT / "configs" / "ppo").rglob("*.yaml")), ids=lambda p: p.name)
def test_every_committed_ppo_config_loads(path: Path) -> None:
    cfg = load_ppo_config(path)
    HMVariatorSB3VecEnv(1, ["wltc_low_3"], **cfg.env_kwargs).close()  # its env_kwargs are ones the env takes


def test_checkpoint_selection_keeps_the_least_worst_change_and_the_final_model(smoke_run: Path, tmp_path: Path) -> None:
    import shutil

    import yaml

    from hmv_gym.policies.ppo import PPOPolicy
    from hmv_gym.rl.select import FINAL, select_checkpoint

    run = tmp_path / "run"
    shutil.copytree(smoke_run, run)
    final_bytes = (run / "model.zip").read_bytes()
    sel = select_checkpoint(run, ["wltc_low_3"])
    steps = [c["step"] for c in sel["candidates"]]
    assert steps[-1] == FINAL and len(steps) >= 3  # every checkpoint, then the final model
    pool = [c for c in sel["candidates"] if c["valid"]] or sel["candidates"]
    best = min(pool, key=lambda c: (c["worst_change"], c["mean_change"]))
    assert sel["chosen"] == best["step"]
    chosen = run / "final_model.zip" if best["step"] == FINAL else run / "checkpoints" / f"step_{best['step']}.zip"
    assert (run / "model.zip").read_bytes() == chosen.read_bytes()
    assert (run / "final_model.zip").read_bytes() == final_bytes
    assert yaml.safe_load((run / "run.yaml").read_text())["selection"]["chosen"] == sel["chosen"]
    # a second selection starts from the same final model and makes the same choice
    assert select_checkpoint(run, ["wltc_low_3"])["chosen"] == sel["chosen"]
    assert (run / "final_model.zip").read_bytes() == final_bytes
    PPOPolicy(run)  # the selected run loads like any run
    with pytest.raises(ValueError, match="missing checkpoints/step_7.zip"):
        PPOPolicy(run, checkpoint=7)


def test_a_selection_with_no_valid_checkpoint_warns_and_says_so(
    smoke_run: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture
) -> None:
    import shutil

    import yaml

    from hmv_gym.rl import select

    run = tmp_path / "run"
    shutil.copytree(smoke_run, run)
    drive = select._drive
    monkeypatch.setattr(select, "_drive", lambda policy, cycle: {**drive(policy, cycle), "stalled": True})
    sel = select.select_checkpoint(run, ["wltc_low_3"])
    assert not any(c["valid"] for c in sel["candidates"]) and sel["valid"] is False
    assert "is not a valid agent" in sel["warning"] and f"{str(run)!r}" in sel["warning"]
    assert f"select_checkpoint: warning: {sel['warning']}" in capsys.readouterr().err
    saved = yaml.safe_load((run / "run.yaml").read_text())["selection"]
    assert saved["valid"] is False and saved["warning"] == sel["warning"]


def test_selection_refuses_a_validation_cycle_the_passive_baseline_fails(smoke_run: Path, tmp_path: Path) -> None:
    import shutil

    from hmv_gym.rl.select import select_checkpoint

    run = tmp_path / "run"
    shutil.copytree(smoke_run, run)
    before = {p.relative_to(run): p.read_bytes() for p in run.rglob("*") if p.is_file()}
    # markov_506/3: the passive car's oil passes its limit and the drive ends early (markov_506/2 did before 0.5.0)
    with pytest.raises(ValueError, match=r"'markov_506/3': the passive baseline itself is invalid there \(oil over"):
        select_checkpoint(run, ["wltc_low_3", "markov_506/3"])
    assert {p.relative_to(run): p.read_bytes() for p in run.rglob("*") if p.is_file()} == before  # nothing moved


def test_the_default_validation_cycles_are_ones_the_passive_baseline_drives_validly() -> None:
    from hmv_gym.rl.select import VALIDATION_CYCLES, passive_references

    fuel = passive_references(VALIDATION_CYCLES, {"dt": 0.1})
    assert set(fuel) == set(VALIDATION_CYCLES) and all(5.0 < f < 30.0 for f in fuel.values())


def test_the_policy_calls_the_modules_predict_calls_and_gets_the_same_actions(smoke_run: Path) -> None:
    from hmv_gym.policies.ppo import PPOPolicy

    policy = PPOPolicy(smoke_run)
    rng = np.random.default_rng(5)
    for n in (1, 7):
        obs = (3.0 * rng.normal(size=(n, policy.model.observation_space.shape[0]))).astype(np.float32)
        want, _ = policy.model.predict(obs, deterministic=True)
        np.testing.assert_array_equal(np.clip(policy.mean_action(obs), -1.0, 1.0), want)


def test_make_up_drives_the_residual_back_to_the_trace_distance_after_the_agent_lags() -> None:
    import gymnasium as gym

    from hmv_gym.envs import contract
    from hmv_gym.envs.batch import DriveBatch
    from hmv_gym.policies.residual import Residual
    from hmv_gym.protocol.evaluation import run_episode

    # the bookkeeping: (ref - speed) dt a step, per env; reset(mask) forgets it; a standing trace is not raised
    obs = np.zeros((2, contract.OBS_DIM), dtype=np.float32)
    obs[:, contract.Obs.speed] = 4.0 / contract.SPEED_SCALE_M_S
    obs[:, contract.Obs.ref_speed_now : contract.Obs.ref_speed_plus_10s + 1] = 5.0 / contract.SPEED_SCALE_M_S
    obs[1, contract.Obs.ref_speed_plus_10s] = 0.0  # env 1: the trace stops within 10 s
    obs[:, contract.Obs.engine_speed] = 1500.0 * np.pi / 30.0 / DriveBatch(1).params.engine.max_speed_rad_s
    r = Residual(0.3, 0.5, make_up_kmh=1.0, make_up_s=10.0).bind(DriveBatch(2))
    plain = Residual(0.3, 0.5).bind(DriveBatch(2))
    r.reset()
    plain.reset()
    for _ in range(30):
        (u, _), (u_plain, _) = r.combine(obs, np.zeros((2, 2))), plain.combine(obs, np.zeros((2, 2)))
    assert np.allclose(r.behind_m, 30 * 1.0 * 0.1, rtol=1e-6)  # 1 m/s behind for 3 s
    assert np.all(u > u_plain)  # the driver aims above the trace
    seen = r._driver_obs(obs)
    assert np.allclose(seen[:, contract.Obs.ref_speed_now] * contract.SPEED_SCALE_M_S, 5.0 + 1.0 / 3.6, rtol=1e-5)
    assert seen[1, contract.Obs.ref_speed_plus_10s] == 0.0  # where the trace stands it stays standing
    r.reset(np.array([True, False]))
    assert r.behind_m[0] == 0.0 and r.behind_m[1] > 3.0
    with pytest.raises(ValueError, match=r"residual.make_up_kmh = 5.0: expected null or a number in \[0.1, 2\]"):
        Residual(0.3, 0.5, make_up_kmh=5.0)
    with pytest.raises(ValueError, match=r"residual.make_up_s = 0.0: expected seconds in \[1, 600\]"):
        Residual(0.3, 0.5, make_up_kmh=1.0, make_up_s=0.0)

    # on a drive: an agent that lifts the throttle for the first 200 s, then leaves the car to the residual
    def shortfall_m(make_up_kmh: float | None) -> float:
        env = gym.make("HMVariator-v0", cycle="wltc_low_3").unwrapped
        res = Residual(0.7, 0.5, hold_at_rest=True, make_up_kmh=make_up_kmh).bind(env.batch)
        res.reset()

        def policy(o: np.ndarray) -> np.ndarray:
            lift = -0.15 if env.batch.episodes["t_s"][0] < 200.0 else 0.0
            controls = res.combine(o.reshape(1, -1), np.array([[lift, 0.0]]))
            return contract.controls_to_actions(*controls)[0].astype(np.float32)

        s = run_episode(env, policy, seed=0).summary
        return 1e3 * (s["target_distance_km"] - s["distance_km"])

    lagging, made_up = shortfall_m(None), shortfall_m(1.0)
    assert lagging > 5.0 and made_up < 0.1 * lagging, (lagging, made_up)


def test_the_crawl_guard_keeps_the_passive_throttle_behind_a_slow_trace() -> None:
    from hmv_gym.envs import contract
    from hmv_gym.envs.batch import DriveBatch
    from hmv_gym.policies.residual import Residual

    w_max = DriveBatch(1).params.engine.max_speed_rad_s
    obs = np.zeros((4, contract.OBS_DIM), dtype=np.float32)
    ref = np.array([5.0, 5.0, 20.0, 5.0])  # m/s; env 2 above the guard's 50 km/h
    car = np.array([4.5, 5.02, 19.5, 4.5])  # env 1 just ahead of the trace
    obs[:, contract.Obs.speed] = car / contract.SPEED_SCALE_M_S
    obs[:, contract.Obs.ref_speed_now : contract.Obs.ref_speed_plus_10s + 1] = (ref / contract.SPEED_SCALE_M_S)[:, None]
    obs[:, contract.Obs.engine_speed] = 1500.0 * np.pi / 30.0 / w_max
    agent = np.array([[-1.0, 0.0], [-1.0, 0.0], [-1.0, 0.0], [1.0, 0.0]])  # lift, lift, lift, press
    guarded = Residual(0.7, 0.5, crawl_guard_kmh=50.0).bind(DriveBatch(4))
    free = Residual(0.7, 0.5).bind(DriveBatch(4))
    for r in (guarded, free):
        r.reset()
    (u_pass, _) = Residual(0.7, 0.5).bind(DriveBatch(4)).combine(obs, np.zeros((4, 2)))
    (u_g, _), (u_f, _) = guarded.combine(obs, agent), free.combine(obs, agent)
    assert u_f[0] < u_pass[0] and u_g[0] == u_pass[0]  # behind a slow trace: no lift below passive
    assert u_g[1] == u_f[1] < u_pass[1]  # ahead of the trace: the agent may lift
    assert u_g[2] == u_f[2] < u_pass[2]  # a fast trace: the agent may lift
    assert u_g[3] == u_f[3] > u_pass[3]  # pressing harder is always allowed
    with pytest.raises(ValueError, match=r"residual.crawl_guard_kmh = 1.0: expected null or a number in \[5, 200\]"):
        Residual(0.7, 0.5, crawl_guard_kmh=1.0)


def test_evaluation_yaml_adds_residual_guards_to_a_trained_run_and_rejects_what_it_cannot(tmp_path: Path) -> None:
    import shutil

    from hmv_gym.policies.ppo import PPOPolicy

    run = tmp_path / "run"
    shutil.copytree(Path(__file__).resolve().parents[2] / "agents/pretrained/ppo_hmvariator_seed0", run)
    (run / "evaluation.yaml").unlink()
    plain = PPOPolicy(run)
    assert plain.residual is not None and plain.residual.crawl_guard_kmh is None
    assert plain.label == "PPO, residual over the passive driver"
    (run / "evaluation.yaml").write_text("residual: {crawl_guard_kmh: 30.0}\nnote: a test\n")
    assert PPOPolicy(run).residual.crawl_guard_kmh == 30.0  # type: ignore[union-attr]
    for text, message in (
        ("residual: {crawl: 30}\n", r"residual has unknown key\(s\) \['crawl'\]"),
        ("guards: {crawl_guard_kmh: 30}\n", r"expected \{residual: \{guard: value, \.\.\.\}, note: text\}"),
        ("residual: {crawl_guard_kmh: 500.0}\n", r"residual.crawl_guard_kmh = 500.0: expected null or a number"),
    ):
        (run / "evaluation.yaml").write_text(text)
        with pytest.raises(ValueError, match=message):
            PPOPolicy(run)
