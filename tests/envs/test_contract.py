"""One env contract: contract.py against the env docstring, EpisodeParams and the defaults; the compiled paths."""

from __future__ import annotations

import re

import gymnasium as gym
import numpy as np
import pytest

import hmv_gym  # noqa: F401
from hmv_gym import cycles
from hmv_gym.envs import contract
from hmv_gym.envs.batch import DriveBatch
from hmv_gym.envs.contract import OBSERVATION, Obs
from hmv_gym.envs.hmvariator import HMVariatorEnv
from hmv_gym.envs.rules import EpisodeParams
from hmv_gym.metrics import J2951_TOTALS, j2951, j2951_ratings
from hmv_gym.physics.params import PowertrainParams
from hmv_gym.policies import passive
from hmv_gym.policies.passive import PassiveDriver
from hmv_gym.protocol.evaluation import run_episode
from hmv_gym.rl.vecenv import HMVariatorSB3VecEnv
from hmv_gym.units import RAD_S_TO_RPM, ZERO_CELSIUS_K

DOC = HMVariatorEnv.__doc__ or ""


def _table(heading: str) -> list[list[str]]:
    section = DOC.split(f"## {heading}")[1].split("##")[0]
    rows = [line.strip() for line in section.splitlines() if line.strip().startswith("|")]
    return [[c.strip() for c in row.strip("|").split("|")] for row in rows[2:]]


def _num(text: str) -> float:
    return float(text.replace("−", "-"))


def test_docstring_observation_table_is_the_spec() -> None:
    rows = _table("Observation Space")
    covered: list[int] = []
    for num, _what, unit, _scale, low, high in rows:
        first, _, last = num.partition("-")
        idx = list(range(int(first), int(last or first) + 1))
        covered += idx
        for k in idx:
            name, spec_unit, _desc, spec_low, spec_high = OBSERVATION[k]
            assert (unit, _num(low), _num(high)) == (spec_unit, spec_low, spec_high), (num, name)
    assert covered == list(range(len(OBSERVATION)))
    assert f"({len(OBSERVATION)},)" in DOC
    previews = ", ".join(f"+{p:g}" for p in contract.PREVIEW_S)
    assert f"trace speed in {previews} s" in DOC


def test_docstring_numbers_are_the_defaults() -> None:
    ep = EpisodeParams()
    p = PowertrainParams()
    oil_limit_c = p.thermal.max_temp_k - ZERO_CELSIUS_K
    max_rpm = p.engine.max_speed_rad_s * RAD_S_TO_RPM
    expected = {
        f"max engine speed ({p.engine.max_speed_rad_s:.1f})": True,
        f"`-{ep.fuel_weight_per_g:g}` per gram": True,
        f"`-{ep.band_weight_per_kmh_s:g}` per km/h": True,
        f"`-{ep.outside_weight_per_s:g}` per\n      second outside": True,
        f"`-{ep.stall_penalty:g}` once": True,
        f"`-{ep.oil_weight_per_k_s:g}` per kelvin above the oil limit ({oil_limit_c:g} °C)": True,
        f"`-{ep.overspeed_weight_per_s:g}` per second with the engine above {max_rpm:.0f} rpm": True,
        f"+-{ep.band_time_s:g} s": True,
        f"+-{ep.band_speed_kmh:g} km/h": True,
        f"(>= {ep.full_throttle:g})": True,
        f"closes the gap in {ep.brake_time_constant_s:g} s": True,
        f"a {ep.hold_brake_n:g} N hold brake": True,
        f"idling at {p.engine.idle_speed_rad_s * RAD_S_TO_RPM:.0f} rpm": True,
        f"oil at {p.thermal.initial_temp_k - ZERO_CELSIUS_K:g} °C": True,
        f"{p.hydraulics.valve17_lag_s * 1e3:g} ms\n    actuator lag": True,
        f"{p.engine.torque_lag_s * 1e3:g} ms lag": True,
    }
    flat = re.sub(r"[ \t]+", " ", DOC)
    for text in expected:
        assert re.sub(r"[ \t]+", " ", text) in flat, text


def test_obs_indices_follow_the_table() -> None:
    assert [o.name for o in Obs] == [row[0] for row in OBSERVATION]
    env = gym.make("HMVariator-v0", cycle="udds").unwrapped
    obs, _ = env.reset()
    obs, *_ = env.step(np.array([0.2, -1.0], dtype=np.float32))
    s = env.batch.pt.state[0]
    assert obs[Obs.engine_speed] == pytest.approx(s["w1"] / env.batch.params.engine.max_speed_rad_s, rel=1e-6)
    assert obs[Obs.valve_position] == pytest.approx(s["valve"], rel=1e-6)


def test_action_mapping_counts_clipped_entries() -> None:
    thr, valve, clipped = contract.actions_to_controls(np.array([[2.0, -1.0], [0.0, 0.5], [-3.0, 7.0]]))
    np.testing.assert_array_equal(thr, [1.0, 0.5, 0.0])
    np.testing.assert_array_equal(valve, [0.0, 0.75, 1.0])
    np.testing.assert_array_equal(clipped, [1, 0, 2])
    assert contract.parse_action(np.array([2.0, 0.0], dtype=np.float32)) == (1.0, 0.5, 1)
    for dtype in (np.float32, np.float64, np.int64, np.float16):  # the same controls from every numeric type
        thr, valve, _ = contract.actions_to_controls(np.array([[1, 0], [-1, 0]], dtype=dtype))
        np.testing.assert_array_equal(thr, [1.0, 0.0])
        np.testing.assert_array_equal(valve, [0.5, 0.5])


def test_action_mapping_refuses_non_finite_entries_and_writes_nothing() -> None:
    for bad, where in ((np.nan, "[1, 1]"), (np.inf, "[1, 1]"), (-np.inf, "[1, 1]")):
        actions = np.array([[0.0, 0.5], [2.0, bad], [np.nan, 0.0]], dtype=np.float32)
        out = np.full((3, 3), 7.0)
        clipped = np.full(3, 7, dtype=np.int64)
        assert contract.map_actions(actions, out[:, 0], out[:, 1], clipped) == 3  # flat index: row 1, column 1
        assert np.all(out == 7.0) and np.all(clipped == 7)
        with pytest.raises(ValueError, match=re.escape(f"adapter: actions{where} = {float(bad)}; expected finite")):
            contract.actions_to_controls(actions, "adapter")
    with pytest.raises(ValueError, match=r"shape \(3,\) and dtype float64; expected finite numbers of shape \(n, 2\)"):
        contract.actions_to_controls(np.zeros(3))


def test_sb3_adapter_counts_clipped_actions_like_the_env() -> None:
    venv = HMVariatorSB3VecEnv(2, "wltc_low_3")
    venv.reset()
    venv.step_async(np.array([[1.5, -1.0], [0.0, -2.0]], dtype=np.float32))
    venv.step_wait()
    venv.step_async(np.array([[3.0, 3.0], [0.0, 0.0]], dtype=np.float32))
    venv.step_wait()
    np.testing.assert_array_equal(venv.clipped_actions, [3, 1])
    episodes = venv.batch.episodes.copy()
    with pytest.raises(ValueError, match=r"HMVariatorSB3VecEnv: actions\[0, 0\] = nan; expected finite numbers"):
        venv.step_async(np.array([[np.nan, 0.0], [0.0, 0.0]], dtype=np.float32))
        venv.step_wait()
    np.testing.assert_array_equal(venv.clipped_actions, [3, 1])  # the refused step changed nothing
    assert venv.batch.episodes.tobytes() == episodes.tobytes()


@pytest.mark.parametrize("cycle", ["udds", "us06", "wltc_low_3"])
def test_whole_drive_kernel_equals_stepping_with_the_python_driver(cycle: str) -> None:
    env = gym.make("HMVariator-v0", cycle=cycle)  # wrapped: run_episode steps it in Python
    stepped = run_episode(env, PassiveDriver.for_env(env))
    fast_env = gym.make("HMVariator-v0", cycle=cycle).unwrapped
    fast = run_episode(fast_env, PassiveDriver.for_env(fast_env))
    assert fast.summary == stepped.summary  # bit-identical: the same compiled policy, the same float32 action
    assert fast.total_reward == stepped.total_reward


def test_one_call_drives_a_batch_of_cycles_like_single_drives() -> None:
    names = ["udds", "hwfet", "us06"]
    batch = DriveBatch(len(names), names)
    passive.drive(batch)
    for i, name in enumerate(names):
        single = DriveBatch(1, name)
        passive.drive(single)
        assert batch.summary(i) == single.summary(0)


def test_summary_reads_every_number_from_the_episode_record() -> None:
    """The compiled gather behind DriveBatch.summary against the record read field by field."""
    batch = DriveBatch(3, ["udds", "us06", "hwfet"])
    rng = np.random.default_rng(5)
    active = np.ones(3, dtype=np.bool_)
    for _ in range(700):  # random commands: some of the envs stall, the others drive on
        batch.step(rng.uniform(0.0, 1.0, 3), rng.uniform(0.0, 1.0, 3), active & ~batch.episodes["done"])
    passive.drive(batch, mask=np.array([False, False, True]))  # and one drives its whole cycle
    assert batch.episodes["done"][2] and batch.episodes["steps"].min() > 0
    for i in range(3):
        ep = batch.episodes[i]
        s = batch.summary(i)
        assert s["duration_s"] == round(float(ep["t_s"]), 6)  # the summed steps, to a microsecond
        for key, field in (("time_outside_band_s", "outside_counted_s"), ("time_outside_band_total_s", "outside_s")):
            assert s[key] == float(ep[field])
        assert s["fuel_g"] == float(ep["fuel_kg"]) * 1.0e3
        assert s["distance_km"] == float(ep["distance_m"]) / 1.0e3
        assert s["max_oil_temp_c"] == float(ep["max_oil_k"]) - ZERO_CELSIUS_K
        assert s["max_engine_rpm"] == float(ep["max_engine_rad_s"]) * 30.0 / np.pi
        assert (s["stalled"], s["overheated"]) == (bool(ep["stalled"]), bool(ep["overheated"]))
        assert (s["steps"], s["shifts"]) == (int(ep["steps"]), int(ep["shifts"]))
        assert s["energy"] == {name: float(ep["total"][name]) for name in ep["total"].dtype.names}
        ratings = j2951_ratings([float(ep[f]) for f in J2951_TOTALS[:-1]] + [int(ep["j_n"])])
        assert s["j2951"] == pytest.approx(ratings, nan_ok=True, rel=0.0, abs=0.0)
        assert s["cycle"] == batch.cycles[int(ep["cycle"])].name
    assert batch.summary(-1) == batch.summary(2)
    for bad in (3, -4, 1.0, True):
        with pytest.raises(ValueError, match=r"DriveBatch.summary: env .*, expected an index in \[0, 2\]"):
            batch.summary(bad)  # type: ignore[arg-type]


def test_streaming_j2951_equals_the_offline_one_on_a_recorded_trace() -> None:
    env = gym.make("HMVariator-v0", cycle="udds")
    ep = run_episode(env, PassiveDriver.for_env(env), record=True)
    v = PowertrainParams().vehicle
    # the offline metric takes the 10 Hz samples from t = 0: the start sample and every step's
    start = cycles.load("udds").speed_mps[0]
    v_car, ref = ep.trace["speed_mps"], ep.trace["ref_speed_mps"]
    # behind the trace at full throttle the prescribed speed stands in for the actual one (as WLTP rates it)
    rated = np.where((ep.trace["throttle"] >= 0.98) & (v_car < ref), ref, v_car)
    driven = np.concatenate([[start], rated])
    target = np.concatenate([[start], ref])
    offline = j2951(driven, target, 0.1, v.coast_a_n, v.coast_b_n_s_m, v.coast_c_n_s2_m2, v.mass_kg)
    for key, value in ep.summary["j2951"].items():
        assert value == pytest.approx(offline[key], rel=1e-9, abs=1e-9), key


def test_trace_lookups_from_a_hint_equal_the_searched_ones() -> None:
    """trace_near from any interval hint gives trace_at's value bit for bit, and its interval; the band window too."""
    from hmv_gym.envs.table import cycle_table, trace_at, trace_near, trace_range

    rng = np.random.default_rng(3)
    uneven = np.concatenate([[0.0], np.cumsum(rng.uniform(0.05, 3.0, 200))])  # an irregular time column
    speed, grade = rng.uniform(0.0, 30.0, uneven.size), rng.uniform(-0.05, 0.05, uneven.size)
    odd = cycles.Cycle(name="uneven", time_s=uneven, speed_mps=speed, grade=grade)
    batch = [cycles.load("udds"), odd]
    table, index = cycle_table(batch, [np.zeros(c.time_s.size) for c in batch])
    for c, cyc in enumerate(batch):
        n = cyc.time_s.size
        times = np.concatenate([rng.uniform(-5.0, cyc.time_s[-1] + 5.0, 3000), cyc.time_s, [cyc.time_s[-1] + 1.0]])
        for t in times.tolist():
            hint = int(rng.integers(-3, n + 3))
            for col in (1, 2):
                value, k = trace_near(table, index, c, col, t, hint)
                assert value == trace_at(table, index, c, col, t)
                assert 0 <= k <= n - 2
                if cyc.time_s[0] < t < cyc.time_s[-1]:
                    assert cyc.time_s[k] < t <= cyc.time_s[k + 1]
            t0, t1 = t - 1.0, t + 1.0
            inside = cyc.speed_mps[(cyc.time_s >= t0) & (cyc.time_s <= t1)]
            ends = [trace_at(table, index, c, 1, t0), trace_at(table, index, c, 1, t1)]
            lo, hi = trace_range(table, index, c, t0, t1, hint)
            assert (lo, hi) == (min(ends + inside.tolist()), max(ends + inside.tolist()))


def test_decode_gives_the_state_back_in_si_units_by_name() -> None:
    from hmv_gym.envs.contract import OBS_NAMES, decode, field_index

    env = gym.make("HMVariator-v0", cycle="udds").unwrapped
    assert env.observation_names == OBS_NAMES
    from hmv_gym.policies.passive import PassiveDriver

    driver = PassiveDriver.for_env(env)
    obs, _ = env.reset(seed=0)
    for _ in range(300):  # UDDS's first launch: the engine, the carrier and the pressures all move
        obs, *_ = env.step(driver(obs))
    b = env.batch
    s = b.pt.state[0]
    got = decode(obs, b.params, env.cycle.duration_s)
    rel = 1e-6  # the observation is float32
    assert got["speed"] == pytest.approx(s["w8"] * b.params.vehicle.speed_per_output_rad_s, rel=rel)
    assert got["engine_speed"] == pytest.approx(s["w1"], rel=rel)
    assert got["output_speed"] == pytest.approx(s["w8"], rel=rel)
    assert got["p1"] == pytest.approx(s["p1"], rel=rel, abs=1.0)
    assert got["oil_temp"] == pytest.approx(s["oil_temp_k"], rel=rel)
    assert got["cycle_fraction"] == pytest.approx(b.episodes["t_s"][0], rel=rel)
    assert got["ref_speed_now"] == pytest.approx(b.ref_speed(0), rel=rel)
    assert obs[field_index("valve_position")] == np.float32(s["valve"])
    with pytest.raises(ValueError, match="observation field 'speed_kmh': expected one of"):
        field_index("speed_kmh")
    with pytest.raises(ValueError, match=r"decode: observation with shape \(3,\)"):
        decode(np.zeros(3), b.params, 1.0)
