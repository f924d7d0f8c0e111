"""Robustness: long trips with flat memory, moving starts and ends, determinism across processes,
SubprocVecEnv, and work killed at a random moment that resumes without a corrupt file."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import textwrap
import time
import zipfile
from pathlib import Path

import numpy as np
import pytest

from hmv_gym import cycles

ROOT = Path(__file__).resolve().parents[1]


def _trip_csv(path: Path, base: str, repeats: int) -> Path:
    return cycles.write_csv(cycles.repeat(cycles.load(base), repeats), path)


def _peak_rss_mb(*cli: str) -> tuple[float, str]:
    code = textwrap.dedent(
        f"""
        import resource, sys
        from hmv_gym.cli import main
        rc = main({list(cli)!r})
        print("PEAK", resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0)
        sys.exit(rc)
        """
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stderr
    peak = float(r.stdout.rsplit("PEAK", 1)[1])
    return peak, r.stdout


def test_a_500_km_trip_runs_through_hmv_gym_simulate_with_flat_memory(tmp_path: Path) -> None:
    long_trip = _trip_csv(tmp_path / "long.csv", "hwfet", 31)  # 23,746 s, 512 km
    short_trip = _trip_csv(tmp_path / "short.csv", "hwfet", 1)
    assert cycles.load(long_trip).duration_s > 23_700 and cycles.load(long_trip).distance_m > 500e3
    short_mb, _ = _peak_rss_mb("simulate", "--cycle", str(short_trip), "--quiet")
    long_mb, out = _peak_rss_mb("simulate", "--cycle", str(long_trip), "--quiet", "--json", str(tmp_path / "s.json"))
    s = json.loads((tmp_path / "s.json").read_text())
    assert s["completed"] and not s["stalled"] and s["distance_km"] > 500
    assert s["time_outside_band_s"] == 0.0
    assert 7.0 < s["fuel_l_per_100km"] < 10.0  # HWFET alone: 8.37
    assert long_mb - short_mb < 20.0, (short_mb, long_mb)  # flat: the trip's length costs no memory


def test_cycles_that_start_and_end_moving(tmp_path: Path) -> None:
    import gymnasium as gym

    import hmv_gym  # noqa: F401
    from hmv_gym.policies.passive import PassiveDriver
    from hmv_gym.protocol.evaluation import run_episode

    c = cycles.load("wltc_3b")
    part = tmp_path / "mid.csv"  # from 1320 s (moving at 90 km/h) to 1500 s (moving)
    sel = (c.time_s >= 1320) & (c.time_s <= 1500)
    part.write_text("time_s,speed_mps\n" + "\n".join(f"{t},{v}" for t, v in zip(c.time_s[sel], c.speed_mps[sel],
                                                                                    strict=True)))  # fmt: skip
    trip = cycles.load(part)
    assert trip.starts_moving and trip.ends_moving
    env = gym.make("HMVariator-v0", cycle=str(part)).unwrapped
    obs, _ = env.reset()
    assert obs[0] == pytest.approx(trip.speed_mps[0] / 40.0, rel=1e-6)  # the car starts at the trace's speed
    assert env.batch.pt.state["valve"][0] == 0.0  # valve 17 shut, the engine where the held carrier puts it
    s = run_episode(env, PassiveDriver.for_env(env)).summary
    assert s["completed"] and not s["stalled"]
    assert s["time_outside_band_s"] == 0.0


DETERMINISM = textwrap.dedent(
    """
    import hashlib, json, sys
    import numpy as np, gymnasium as gym
    import hmv_gym
    from hmv_gym.policies.passive import PassiveDriver
    from hmv_gym.protocol.evaluation import run_episode
    from hmv_gym.envs import HMVariatorVectorEnv
    from hmv_gym.rl.vecenv import HMVariatorSB3VecEnv
    out = {}
    env = gym.make("HMVariator-v0", cycle="wltc_low_3").unwrapped
    out["single"] = run_episode(env, PassiveDriver.for_env(env)).summary
    rng = np.random.default_rng(5)
    acts = rng.uniform(-1, 1, (600, 3, 2)).astype(np.float32)
    vec = HMVariatorVectorEnv(num_envs=3, cycle=["wltc_low_3", "udds", "hwfet"])
    vec.reset(seed=1)
    sums = []
    for a in acts:
        obs, r, term, trunc, info = vec.step(a)
        sums.append([float(x) for x in r] + [float(x) for x in obs.ravel()])
    out["vector"] = sums
    sb3 = HMVariatorSB3VecEnv(3, ["wltc_low_3", "udds", "hwfet"])
    sb3.reset()
    rows = []
    for a in acts:
        sb3.step_async(a)
        obs, r, d, infos = sb3.step_wait()
        rows.append([float(x) for x in r] + [float(x) for x in obs.ravel()])
    out["sb3"] = rows
    print(json.dumps({k: hashlib.sha256(json.dumps(v, sort_keys=True, default=str).encode()).hexdigest()
                      for k, v in out.items()}))
    """
)


def test_same_seed_gives_bit_identical_results_in_two_processes() -> None:
    runs = []
    for _ in range(2):
        r = subprocess.run([sys.executable, "-c", DETERMINISM], capture_output=True, text=True, timeout=600)
        assert r.returncode == 0, r.stderr
        runs.append(json.loads(r.stdout.strip().splitlines()[-1]))
    assert runs[0] == runs[1]
    assert set(runs[0]) == {"single", "vector", "sb3"}


def test_sb3_subproc_vec_env_works_and_matches_dummy() -> None:
    import gymnasium as gym
    from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv

    import hmv_gym  # noqa: F401

    def factory():
        return gym.make("hmv_gym:HMVariator-v0", cycle="wltc_low_3")  # imports hmv_gym in the child

    sub = SubprocVecEnv([factory, factory], start_method="spawn")
    dummy = DummyVecEnv([factory, factory])
    try:
        assert np.array_equal(sub.reset(), dummy.reset())
        rng = np.random.default_rng(0)
        for _ in range(50):
            a = rng.uniform(-1, 1, (2, 2)).astype(np.float32)
            o1, r1, d1, _ = sub.step(a)
            o2, r2, d2, _ = dummy.step(a)
            assert np.array_equal(o1, o2) and np.array_equal(r1.astype(np.float32), r2.astype(np.float32))
    finally:
        sub.close()


def _kill_when(proc: subprocess.Popen, ready, timeout: float = 300.0) -> None:
    end = time.time() + timeout
    while time.time() < end and proc.poll() is None and not ready():
        time.sleep(0.2)
    assert proc.poll() is None, "the process ended before it could be killed"
    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=30)


def test_a_killed_training_run_resumes_and_leaves_no_corrupt_file(tmp_path: Path) -> None:
    config = tmp_path / "tiny.yaml"
    config.write_text(
        "HMVariator-v0:\n  n_envs: 4\n  n_timesteps: 6000\n  n_steps: 64\n  batch_size: 128\n  n_epochs: 1\n"
        "  eval_freq: 100000\n  checkpoint_freq: 512\n  eval_cycle: wltc_low_3\n"
    )
    run = tmp_path / "run"
    cmd = [sys.executable, str(ROOT / "agents" / "train_ppo.py"), "--config", str(config), "--run", str(run),
           "--no-progress"]  # fmt: skip
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _kill_when(proc, lambda: len(list((run / "checkpoints").glob("step_*.zip"))) >= 2)
    for ckpt in (run / "checkpoints").glob("step_*.zip"):
        assert zipfile.ZipFile(ckpt).testzip() is None  # every complete checkpoint is a whole file
    assert not (run / "model.zip").exists()
    r = subprocess.run([*cmd, "--resume"], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    import yaml

    record = yaml.safe_load((run / "run.yaml").read_text())
    assert record["status"] == "complete" and record["timesteps_done"] >= 6000
    assert zipfile.ZipFile(run / "model.zip").testzip() is None
    assert not list(run.rglob("*.tmp*"))


def test_a_killed_leaderboard_run_resumes_where_it_stopped(tmp_path: Path) -> None:
    # Without the oracle's reference (a cold cell takes minutes; tests/test_oracle.py sets it on a board).
    cmd = [sys.executable, "-m", "hmv_gym.cli", "leaderboard", "--agent", "passive", "--agent", "random",
           "--cycle", "wltc_low_3", "--cycle", "hwfet", "--cycle", "udds", "--cycle", "nedc",
           "--out-dir", str(tmp_path), "--quiet", "--no-oracle"]  # fmt: skip
    work = tmp_path / ".leaderboard_work"
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _kill_when(proc, lambda: len(list(work.glob("*.json"))) >= 1)
    done_before = {p.name for p in work.glob("*.json")}
    for p in work.glob("*.json"):
        json.loads(p.read_text())  # every cached result is a whole JSON file
    assert not (tmp_path / "LEADERBOARD.md").exists()
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    board = json.loads((tmp_path / "leaderboard.json").read_text())
    for t in ("regulatory", "eco"):
        assert set(board["tracks"][t]["results"]) == {"passive", "random"} and "oracle" not in board["tracks"][t]
    assert done_before <= {p.name for p in work.glob("*.json")}
    assert len(list(work.glob("*.json"))) == 4 * (1 + 3)  # passive x 4 cycles + random x 4 cycles x 3 seeds
    assert not list(tmp_path.rglob("*.tmp"))
