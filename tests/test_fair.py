"""The energy-fair score: a policy that only drives less than the trace scores as passive does.

The probes are passive drives told traces lowered by offsets and scaled by factors the fit never saw
(hmv_gym.protocol.fair.FAMILY has others); every probe the band gate passes must score within ±0.5 % of
passive on every protocol cycle, while its raw fuel is lower.
"""

from __future__ import annotations

import pytest

from hmv_gym.protocol import fair
from hmv_gym.protocol.cycle_sets import PROTOCOL_CYCLES
from hmv_gym.protocol.evaluation import passive_drives
from hmv_gym.protocol.gate import feasible

PROBES = ((0.3, 1.0), (1.0, 1.0), (1.4, 1.0), (0.0, 0.985), (0.0, 0.975), (0.6, 0.99))


@pytest.fixture(scope="module")
def probes():
    return fair.family_drives(PROTOCOL_CYCLES, family=PROBES)


@pytest.fixture(scope="module")
def corrections():
    return fair.corrections(PROTOCOL_CYCLES)


def test_the_told_trace_unchanged_is_the_passive_drive(probes):
    passive = passive_drives([(None, c) for c in PROTOCOL_CYCLES])
    for cycle, p in zip(PROTOCOL_CYCLES, passive, strict=True):
        assert probes[cycle][0]["fuel_g"] == p["fuel_g"]
        assert probes[cycle][0]["j2951"] == p["j2951"]


def test_driving_less_scores_as_passive(probes, corrections):
    scored = 0
    for cycle in PROTOCOL_CYCLES:
        base, members = probes[cycle]
        entry = corrections[cycle]
        assert entry["correction"]["coef"] is not None, cycle
        for (offset, scale), m in zip(PROBES, members, strict=True):
            if not feasible(m)[0]:
                continue
            assert m["fuel_l_per_100km"] < base["fuel_l_per_100km"], (cycle, offset, scale)
            s = fair.score(m, entry["correction"], entry["base"])
            assert abs(s["fair_change_pct"]) <= 0.5, (cycle, offset, scale, s)
            scored += 1
    assert scored >= 4 * len(PROTOCOL_CYCLES)  # most probes stay inside the band


def test_the_correction_never_credits_driving_more_or_ripple(corrections):
    entry = corrections["hwfet"]
    base = entry["base"]
    j = base["j2951"]
    more = {**base, "j2951": {**j, "EER": j["EER"] + 3.0, "IWR": j["IWR"] + 40.0}}  # drives more, ripples
    assert fair.matched_change_pct(more, entry["correction"], base) == 0.0
    less = {**base, "j2951": {**j, "EER": j["EER"] - 3.0}}
    a = entry["correction"]["coef"][0]
    assert a > 0.0 and fair.matched_change_pct(less, entry["correction"], base) == pytest.approx(-3.0 * a)
    s = fair.score(less, entry["correction"], base)  # the same fuel, driving 3 % less: worse than passive
    assert s["fair_change_pct"] > 0.0


def test_the_tracks_gate_iwr_and_rmsse_only_on_the_regulatory_track():
    from hmv_gym.protocol.tracks import TRACKS, track

    ok = {"stalled": False, "overheated": False, "completed": True, "duration_s": 600.0, "time_outside_band_s": 0.0,
          "j2951": {"IWR": 1.0, "RMSSE_kmh": 0.5}}  # fmt: skip
    ripple = {**ok, "j2951": {"IWR": 17.9, "RMSSE_kmh": 1.4}}
    assert TRACKS["regulatory"].gate(ok) == (True, "")
    valid, why = TRACKS["regulatory"].gate(ripple)
    assert not valid and "IWR +17.90 % outside (-2.0, +4.0) %" in why and "RMSSE 1.40 km/h >= 1.3 km/h" in why
    assert TRACKS["eco"].gate(ripple) == (True, "")
    with pytest.raises(ValueError, match="track 'fast': expected one of \\['eco', 'regulatory'\\]"):
        track("fast")


def test_a_told_trace_outside_the_band_is_refused():
    from hmv_gym.policies.passive import PassiveDriver
    from hmv_gym.policies.told import ToldTrace

    for offset, scale in ((2.5, 1.0), (0.0, 0.5), (float("nan"), 1.0), (True, 1.0)):
        with pytest.raises(ValueError, match="ToldTrace: (offset_kmh|scale) = "):
            ToldTrace(PassiveDriver(), offset, scale)


def test_the_brake_that_follows_the_trace_yields_to_a_pressed_throttle():
    import gymnasium as gym

    import hmv_gym  # noqa: F401
    from hmv_gym.policies.passive import PassiveDriver

    for yields in (True, False):
        env = gym.make("HMVariator-v0", cycle="hwfet", episode_params={"brake_yields_to_throttle": yields}).unwrapped
        obs, _ = env.reset(seed=0)
        driver = PassiveDriver.for_env(env)
        braked = []
        for k in range(400):  # the passive driver for 30 s, then the throttle held at 0.6: the car runs ahead
            action = driver(obs)
            if k >= 300:
                action[0] = 0.2
            obs, _, terminated, _, _ = env.step(action)
            braked.append(k >= 300 and env.batch.brake_n[0] > 0.0)
            if terminated:
                break
        assert any(braked) is not yields


def test_the_ppo_configs_know_the_protocols_tracks():
    from hmv_gym.protocol.tracks import TRACKS
    from hmv_gym.rl.config import TRACK_NAMES, load_ppo_config

    assert set(TRACK_NAMES) == set(TRACKS)
    for name in TRACK_NAMES:
        cfg = load_ppo_config(f"configs/ppo/{name}.yaml")
        assert cfg.track == name and cfg.fair_cost and not cfg.shortfall_cost
        assert (cfg.quality_cost is not None) == (name == "regulatory")
