"""The HMVariator-v0 contract: registration, check_env, determinism, pickling, vector equivalence, inputs."""

from __future__ import annotations

import copy
import pickle
import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import hmv_gym  # noqa: F401
from hmv_gym.envs import HMVariatorEnv, HMVariatorVectorEnv
from hmv_gym.envs.info import INFO_WIDTH, SCALARS, info_from_values
from hmv_gym.envs.rules import REWARD_PARTS
from hmv_gym.physics.energy import BOOK_NAMES
from hmv_gym.policies.passive import PassiveDriver


def _random_actions(seed: int, n: int, shape=(2,)) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return rng.uniform(-1.0, 1.0, size=(n, *shape)).astype(np.float32)


def test_both_make_forms_work_and_give_the_env() -> None:
    for env_id in ("HMVariator-v0", "hmv_gym:HMVariator-v0"):
        env = gym.make(env_id)
        assert isinstance(env.unwrapped, HMVariatorEnv)
        obs, _ = env.reset(seed=0)
        assert env.observation_space.contains(obs)
        env.close()


def test_check_env_passes_without_warnings(tmp_path, monkeypatch) -> None:
    monkeypatch.chdir(tmp_path)  # the render check's "human" frames are saved to the current directory
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(gym.make("HMVariator-v0", cycle="wltc_low_3").unwrapped, skip_render_check=False)


def test_seeded_runs_are_identical() -> None:
    actions = _random_actions(3, 400)
    runs = []
    for _ in range(2):
        env = gym.make("HMVariator-v0", cycle="udds")
        obs, _ = env.reset(seed=123)
        traj = [obs]
        for a in actions:
            obs, r, term, trunc, info = env.step(a)
            traj.append(np.concatenate([obs, [r, info["fuel_g"]]]))
        runs.append(np.array(traj, dtype=object))
    for a, b in zip(runs[0], runs[1], strict=True):
        assert np.array_equal(np.asarray(a, dtype=float), np.asarray(b, dtype=float))


@pytest.mark.parametrize(
    "clone_of", [lambda e: pickle.loads(pickle.dumps(e)), copy.deepcopy], ids=["pickle", "deepcopy"]
)
def test_copy_mid_episode_continues_identically(clone_of) -> None:
    env = gym.make("HMVariator-v0", cycle="udds").unwrapped
    env.reset(seed=0)
    actions = _random_actions(5, 300)
    for a in actions[:100]:
        env.step(a)
    clone = clone_of(env)
    for a in actions[100:]:
        o1, r1, _, _, i1 = env.step(a)
        o2, r2, _, _, i2 = clone.step(a)
        assert np.array_equal(o1, o2) and r1 == r2 and i1["fuel_g"] == i2["fuel_g"]


def test_vector_env_equals_single_env_step_by_step() -> None:
    n = 3
    cycles = ["udds", "wltc_low_3", "hwfet"]
    vec = gym.make_vec("HMVariator-v0", num_envs=n, vectorization_mode="vector_entry_point", cycle=cycles)
    assert isinstance(vec.unwrapped, HMVariatorVectorEnv)
    singles = [gym.make("HMVariator-v0", cycle=c).unwrapped for c in cycles]
    vobs, _ = vec.reset(seed=0)
    sobs = [s.reset(seed=0)[0] for s in singles]
    assert np.array_equal(vobs, np.stack(sobs))
    actions = _random_actions(7, 300, shape=(n, 2))
    for a in actions:
        vobs, vrew, vterm, vtrunc, vinfo = vec.step(a)
        for i, s in enumerate(singles):
            o, r, term, trunc, info = s.step(a[i])
            assert np.array_equal(vobs[i], o)
            assert vrew[i] == r
            assert vterm[i] == term
            assert vinfo["fuel_g"][i] == info["fuel_g"]


def test_vector_env_autoresets_on_the_next_step() -> None:
    vec = HMVariatorVectorEnv(num_envs=2, cycle=["wltc_low_3", "udds"], episode_params={"terminate_on_stall": True})
    vec.reset(seed=0)
    stall = np.array([[1.0, -1.0], [-1.0, 1.0]], dtype=np.float32)  # env 0: valve shut at idle, full throttle
    for _ in range(30):
        obs, rew, term, trunc, info = vec.step(stall)
        if term[0]:
            break
    assert term[0] and not term[1]
    assert info["_episode_summary"][0] and info["episode_summary"][0]["stalled"]
    obs, rew, term, trunc, info = vec.step(stall)  # env 0 is reset now, its action ignored
    assert rew[0] == 0.0 and not term[0]
    assert obs[0][0] == 0.0 and obs[0][16] == 0.0


def test_energy_residual_in_info_is_tiny_over_a_random_episode() -> None:
    env = gym.make("HMVariator-v0", cycle="wltc_low_3")
    env.reset(seed=0)
    work = res = 0.0
    for a in _random_actions(11, 6000):
        _, _, term, _, info = env.step(a)
        work += abs(info["energy"]["engine_work_j"])
        res += abs(info["energy"]["residual_j"])
        if term:
            break
    assert work > 1e4
    assert res < 1e-9 * work


def test_actions_outside_the_box_are_clipped_and_counted() -> None:
    env = gym.make("HMVariator-v0").unwrapped
    env.reset(seed=0)
    _, _, _, _, info = env.step(np.array([3.0, -7.0], dtype=np.float32))
    assert info["clipped_actions"] == 2
    assert info["throttle"] == 1.0 and info["valve_command"] == 0.0
    _, _, _, _, info = env.step([0.5, 0.5])
    assert info["clipped_actions"] == 2


@pytest.mark.parametrize(
    ("action", "message"),
    [
        (np.array([np.nan, 0.0]), "NaN or inf"),
        (np.array([0.0, np.inf]), "NaN or inf"),
        (np.zeros(3), r"shape \(3,\)"),
        (np.zeros((2, 1)), r"shape \(2, 1\)"),
        ("throttle", "is a string"),
        (np.array([True, False]), "dtype bool"),
        (np.array(["a", "b"]), "dtype <U1"),
        ([1.0, None], "dtype object"),
    ],
)
def test_bad_actions_raise_and_leave_the_state_untouched(action, message: str) -> None:
    env = gym.make("HMVariator-v0").unwrapped
    env.reset(seed=0)
    env.step(np.zeros(2, dtype=np.float32))
    before = (env.batch.pt.state.copy(), env.batch.episodes.copy(), env.batch.obs.copy())
    with pytest.raises(ValueError, match=message) as err:
        env.step(action)
    assert "Box(-1.0, 1.0, (2,), float32)" in str(err.value)
    assert env.batch.pt.state.tobytes() == before[0].tobytes()
    assert env.batch.episodes.tobytes() == before[1].tobytes()
    assert np.array_equal(env.batch.obs, before[2])


def test_bad_reset_arguments_raise() -> None:
    env = gym.make("HMVariator-v0").unwrapped
    with pytest.raises(ValueError, match="seed = -1"):
        env.reset(seed=-1)
    with pytest.raises(ValueError, match="seed = 'x'"):
        env.reset(seed="x")
    with pytest.raises(ValueError, match="options"):
        env.reset(options={"difficulty": 3})
    obs, info = env.reset(options={"cycle": "hwfet"})
    assert info["cycle"] == "hwfet"


def test_step_after_the_end_needs_a_reset() -> None:
    env = gym.make("HMVariator-v0", cycle="wltc_low_3").unwrapped
    env.reset()
    with pytest.raises(RuntimeError, match="call reset"):
        for _ in range(10_000):
            env.step(np.array([-1.0, 1.0], dtype=np.float32))


def test_cycle_end_terminates_with_a_summary() -> None:
    env = gym.make("HMVariator-v0", cycle="wltc_low_3").unwrapped
    driver = PassiveDriver.for_env(env)
    obs, _ = env.reset()
    steps = 0
    while True:
        obs, r, term, trunc, info = env.step(driver(obs))
        steps += 1
        assert not trunc
        if term:
            break
    assert steps == 5890
    s = info["episode_summary"]
    assert s["completed"] and not s["stalled"]
    assert set(s["j2951"]) == {"ER", "DR", "EER", "ASCR", "IWR", "RMSSE_kmh"}
    for key in ("fuel_g", "distance_km", "fuel_l_per_100km", "co2_g_per_km", "time_outside_band_s", "relief_j",
                "valve17_j", "max_oil_temp_c"):  # fmt: skip
        assert np.isfinite(s[key]), key


def test_info_has_the_promised_keys() -> None:
    env = gym.make("HMVariator-v0").unwrapped
    env.reset()
    _, _, _, _, info = env.step(np.zeros(2, dtype=np.float32))
    for key in ("fuel_g", "energy", "speed_mps", "ref_speed_mps", "engine_speed_rad_s", "carrier_speed_rad_s",
                "output_speed_rad_s", "p1_pa", "p2_pa", "oil_temp_c", "throttle", "valve", "reward_parts"):  # fmt: skip
        assert key in info, key
    assert "residual_j" in info["energy"] and "relief_j" in info["energy"]
    assert set(info["reward_parts"]) == {"fuel", "band", "stall", "oil", "overspeed"}
    assert sum(info["reward_parts"].values()) == pytest.approx(env.batch.reward[0])


def test_inside_the_band_the_fuel_decides() -> None:
    """Two policies that both keep to the band: the one that burns less gets the higher return."""

    def run(extra_throttle: float) -> tuple[float, float, float]:
        env = gym.make("HMVariator-v0", cycle="wltc_low_3").unwrapped
        drv = PassiveDriver.for_env(env)
        obs, _ = env.reset()
        total = 0.0
        while True:
            a = drv(obs)
            a[0] = min(1.0, a[0] + 2.0 * extra_throttle) if a[0] > -1.0 else a[0]
            obs, r, term, _, info = env.step(a)
            total += r
            assert info["reward_parts"]["band"] == 0.0
            if info["reward_parts"]["stall"] == info["reward_parts"]["oil"] == info["reward_parts"]["overspeed"] == 0:
                assert r == pytest.approx(-info["fuel_g"])
            if term:
                return total, info["episode_summary"]["fuel_g"], info["episode_summary"]["time_outside_band_s"]

    lean, wasteful = run(0.0), run(0.04)  # the wasteful one pushes against the automatic brake
    assert lean[2] == wasteful[2] == 0.0
    assert wasteful[1] > lean[1]
    assert lean[0] > wasteful[0]


def test_rgb_array_render_is_an_image() -> None:
    env = gym.make("HMVariator-v0", render_mode="rgb_array")
    env.reset()
    for _ in range(20):
        env.step(np.zeros(2, dtype=np.float32))
    image = env.render()
    assert image.ndim == 3 and image.shape[2] == 3 and image.dtype == np.uint8
    assert image.std() > 10  # not blank


def test_bad_constructor_arguments_raise() -> None:
    with pytest.raises(ValueError, match="dt = 0"):
        gym.make("HMVariator-v0", dt=0)
    with pytest.raises(ValueError, match="render_mode"):
        HMVariatorEnv(render_mode="ascii")
    with pytest.raises(ValueError, match="unknown key 'fuel'"):
        gym.make("HMVariator-v0", episode_params={"fuel": 2.0})
    with pytest.raises(ValueError, match="unknown key 'K'"):
        gym.make("HMVariator-v0", config={"variator": {"K": 3.0}})
    with pytest.raises(ValueError, match="num_envs"):
        HMVariatorVectorEnv(num_envs=0)


def test_vector_env_rejects_bad_actions() -> None:
    vec = HMVariatorVectorEnv(num_envs=2)
    vec.reset()
    with pytest.raises(ValueError, match=r"shape \(2,\)"):
        vec.step(np.zeros(2))
    with pytest.raises(ValueError, match=r"actions\[1, 0\] = nan"):
        vec.step(np.array([[0.0, 0.0], [np.nan, 0.0]]))


@pytest.mark.parametrize("n", [2, 300])  # the serial and the parallel vector kernel
def test_refused_vector_steps_change_nothing(n: int) -> None:
    vec = HMVariatorVectorEnv(num_envs=n, cycle=["wltc_low_3", "udds"])
    vec.reset(seed=0)
    stall = np.tile(np.array([[1.0, -1.0]], dtype=np.float32), (n, 1))  # full throttle, valve 17 shut: stalls
    for _ in range(40):
        *_, terminated, _, _ = vec.step(stall)
        if terminated[0]:
            break
    assert terminated[0]  # env 0 resets at the next step

    def snapshot() -> tuple[bytes, ...]:
        b = vec.batch
        return (b.pt.rows.tobytes(), b.episodes.tobytes(), b.obs.tobytes(), vec._clipped.tobytes(),
                vec._autoreset.tobytes())  # fmt: skip

    before = snapshot()
    bad = np.zeros((n, 2), dtype=np.float32)
    bad[n - 1, 1] = np.inf
    with pytest.raises(ValueError, match=rf"actions\[{n - 1}, 1\] = inf; expected finite numbers"):
        vec.step(bad)
    assert snapshot() == before
    vec.batch.env_cycle[0] = 5  # env 0, to be reset, on a cycle the batch does not have
    with pytest.raises(ValueError, match=r"env_cycle\[0\] = 5, expected an index in \[0, 1\] \(env 0 is to be reset\)"):
        vec.step(np.zeros((n, 2), dtype=np.float32))
    assert snapshot() == before
    vec.batch.env_cycle[0] = 1
    resetting, counted = vec._autoreset.copy(), vec._clipped.copy()
    obs, reward, terminated, _, info = vec.step(np.full((n, 2), 3.0, dtype=np.float32))  # env 0 reset onto UDDS
    assert reward[0] == 0.0 and not terminated[0] and vec.batch.cycle_of(0).name == "udds"
    np.testing.assert_array_equal(info["clipped_actions"], np.where(resetting, 0, counted + 2))


def test_parallel_vector_env_equals_single_envs() -> None:
    from hmv_gym.physics.numerics import PARALLEL_MIN_ENVS

    n = PARALLEL_MIN_ENVS + 44
    vec = HMVariatorVectorEnv(num_envs=n, cycle=["udds", "hwfet", "wltc_low_3"])
    vec.reset(seed=0)
    picks = (0, 151, n - 1)
    singles = {i: gym.make("HMVariator-v0", cycle=["udds", "hwfet", "wltc_low_3"][i % 3]).unwrapped for i in picks}
    for s in singles.values():
        s.reset(seed=0)
    actions = _random_actions(13, 150, shape=(n, 2))
    for a in actions:
        vobs, vrew, _, _, vinfo = vec.step(a)
        for i, s in singles.items():
            o, r, _, _, info = s.step(a[i])
            assert np.array_equal(vobs[i], o) and vrew[i] == r
            # the vector env's per-env infos at this size too (ref_speed_mps was None above 64 envs)
            for key in ("fuel_g", "speed_mps", "ref_speed_mps"):
                assert vinfo[key][i] == info[key], key


def test_stalling_never_pays() -> None:
    """Ending an episode by a stall must cost more than driving the cycle to its end."""
    env = gym.make("HMVariator-v0", cycle="nedc").unwrapped
    driver = PassiveDriver.for_env(env)
    obs, _ = env.reset()
    driven = 0.0
    while True:
        obs, r, term, _, info = env.step(driver(obs))
        driven += r
        if term:
            break
    for stall_at in (5, 3000, 9000):
        obs, _ = env.reset()
        driver.reset()
        total = 0.0
        for k in range(20000):
            a = driver(obs) if k < stall_at else np.array([1.0, -1.0], dtype=np.float32)  # dump the clutch
            if k >= stall_at and env.batch.pt.speed_m_s[0] > 0.5:
                a = np.array([-1.0, -1.0], dtype=np.float32)  # throttle shut, valve shut: stalls when slow
            obs, r, term, _, info = env.step(a)
            total += r
            if term:
                break
        assert info["episode_summary"]["stalled"]
        assert total < driven, (stall_at, total, driven)


def test_excuse_full_throttle_waives_the_band_penalty_only_behind_at_full_throttle() -> None:
    """US06 outruns the car: behind at full throttle the excused env charges nothing, the other does."""
    envs = [
        gym.make("HMVariator-v0", cycle="us06", episode_params={"excuse_full_throttle": flag}).unwrapped
        for flag in (False, True)
    ]
    drivers = [PassiveDriver.for_env(e) for e in envs]
    obs = [e.reset()[0] for e in envs]
    waived = 0
    while True:
        steps = [e.step(d(o)) for e, d, o in zip(envs, drivers, obs, strict=True)]
        obs = [s[0] for s in steps]
        (_, _, term, _, plain), (_, _, _, _, excused) = steps
        assert plain["speed_mps"] == excused["speed_mps"]  # the reward does not touch the physics
        behind_wot = plain["speed_mps"] < plain["ref_speed_mps"] - 2.0 / 3.6 and plain["throttle"] >= 0.98
        if plain["reward_parts"]["band"] < 0.0 and excused["reward_parts"]["band"] == 0.0:
            waived += 1
        elif not behind_wot:
            assert excused["reward_parts"] == plain["reward_parts"]
        if term:
            break
    summary = plain["episode_summary"]
    assert waived > 0
    assert waived * 0.1 <= summary["time_outside_band_total_s"] - summary["time_outside_band_s"] + 1e-9
    assert excused["episode_summary"]["time_outside_band_s"] == summary["time_outside_band_s"]


@pytest.mark.parametrize("yields", [True, False])
def test_the_hold_brake_holds_the_idle_car_and_yields_to_the_pressed_throttle(yields: bool) -> None:
    """UDDS stands for 20 s: released, the brake holds; pressed, it lets go (unless told to hold)."""
    env = gym.make("HMVariator-v0", cycle="udds", episode_params={"hold_yields_to_throttle": yields}).unwrapped
    env.reset()
    for _ in range(20):  # 2 s idling, valve 17 open
        _, _, _, _, info = env.step(np.array([-1.0, 1.0], dtype=np.float32))
        assert info["brake_n"] == 3000.0 and info["ref_speed_mps"] == 0.0
    for _ in range(10):  # 1 s at half throttle with valve 17 at its launch opening; the trace still stands
        _, _, _, _, info = env.step(np.array([0.0, -0.76], dtype=np.float32))
        assert info["ref_speed_mps"] == 0.0
        assert info["brake_n"] == (0.0 if yields else 3000.0)
    if yields:
        assert info["speed_mps"] > 0.25  # the car has started
    else:
        assert abs(info["speed_mps"]) < 0.025  # held (it creeps at 1.6 cm/s: the brake force is smoothed near rest)


def test_info_keys_follow_the_layout() -> None:
    """``info`` is written out key by key for speed: its keys and values follow the info row's layout."""
    values = [float(k) for k in range(INFO_WIDTH)]
    info = info_from_values(values)
    assert list(info)[: len(SCALARS)] == list(SCALARS)
    assert [info[k] for k in SCALARS] == values[: len(SCALARS)]
    assert list(info["energy"].values()) == values[len(SCALARS) : len(SCALARS) + len(BOOK_NAMES)]
    assert list(info["reward_parts"]) == list(REWARD_PARTS)
    assert info["reward_parts"]["fuel"] == values[len(SCALARS) + len(BOOK_NAMES)]
    assert info["stalled"] is True  # its slot holds a non-zero value here
    assert set(info) == {*SCALARS, "energy", "stalled", "reward_parts"}
