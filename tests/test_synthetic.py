"""Synthetic cycles: the Markov chain reproduces its training data's statistics, seeds are reproducible and disjoint."""

from __future__ import annotations

import numpy as np
import pytest

from hmv_gym import cycles, synthetic
from hmv_gym.protocol.leaderboard import PROTOCOL_CYCLES, TRAIN_CYCLES


def _stats(v: np.ndarray) -> dict[str, float]:
    a = np.diff(v)
    moving = v[:-1] > 0.0
    return {
        "mean moving speed": float(v[v > 0.0].mean()),
        "rms acceleration moving": float(np.sqrt((a[moving] ** 2).mean())),
        "share at rest": float((v <= 0.0).mean()),
        "mean positive acceleration": float(a[a > 0.05].mean()),
    }


def test_a_long_generated_trace_has_the_training_cycles_statistics() -> None:
    generated = _stats(synthetic.generate(7, duration_s=20000.0, max_grade=0.0).speed_mps)
    trained = _stats(np.concatenate([cycles.load(n).speed_mps for n in synthetic.FIT_CYCLES]))
    for key, value in trained.items():
        assert generated[key] == pytest.approx(value, rel=0.2), key


def test_the_chain_is_fitted_on_the_training_cycles_only() -> None:
    assert synthetic.FIT_CYCLES == TRAIN_CYCLES
    chain = synthetic.default_chain()
    assert chain.fitted_on == TRAIN_CYCLES
    observed = np.concatenate([np.diff(cycles.load(n).speed_mps) for n in TRAIN_CYCLES])
    assert np.isin(chain.nexts, observed).all()  # every drawn acceleration is one the data holds


def test_a_generated_cycle_is_reproducible_and_drivable() -> None:
    a = cycles.load("markov_3")
    b = synthetic.generate(3)
    assert np.array_equal(a.speed_mps, b.speed_mps) and np.array_equal(a.grade, b.grade)
    assert a.duration_s >= synthetic.EVAL_DURATION_S
    assert a.speed_mps[0] == 0.0 and a.speed_mps[-1] == 0.0
    assert np.abs(a.grade).max() <= synthetic.TRAIN_MAX_GRADE
    assert np.abs(a.grade).max() > 0.5 * synthetic.TRAIN_MAX_GRADE
    assert a.max_speed_kmh <= max(cycles.load(n).max_speed_kmh for n in TRAIN_CYCLES) + 3.6
    assert not np.array_equal(a.speed_mps[:500], cycles.load("markov_4").speed_mps[:500])


def test_training_seeds_never_meet_an_evaluation_cycle() -> None:
    train = synthetic.training_set(3, seed=0, duration_s=60.0)
    assert all(c.name.startswith("markov_train_") for c in train)
    seeds = [int(c.name.rsplit("_", 1)[1]) for c in train]
    assert min(seeds) >= synthetic.TRAIN_SEED_BASE > cycles.MAX_MARKOV_SEED
    assert set(synthetic.EVAL_CYCLES) <= set(PROTOCOL_CYCLES)
    other = synthetic.training_set(3, seed=1, duration_s=60.0)
    assert not {c.name for c in train} & {c.name for c in other}


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: synthetic.generate(-1), "seed = -1"),
        (lambda: synthetic.generate(1, duration_s=float("nan")), "duration_s = nan"),
        (lambda: synthetic.generate(1, max_grade=0.5), "max_grade = 0.5"),
        (lambda: synthetic.training_set(-2, seed=0), "count = -2"),
        (lambda: cycles.load("markov_1000"), "markov_<N>"),
    ],
)
def test_bad_arguments_are_named(call, message: str) -> None:
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace("[", r"\[")):
        call()


def test_the_passive_driver_holds_the_engine_at_idle_at_a_stop_on_a_grade() -> None:
    import gymnasium as gym

    from hmv_gym.policies.passive import PassiveDriver

    t = np.arange(0.0, 41.0)
    v = np.where((t > 5) & (t < 25), 8.0 * np.sin(np.pi * (t - 5) / 20), 0.0)
    hill = cycles.Cycle("hill", t, v, np.full_like(t, 0.03))
    env = gym.make("HMVariator-v0", cycle=hill).unwrapped
    driver = PassiveDriver.for_env(env)
    obs, _ = env.reset(seed=0)
    rpm_at_rest = []
    for k in range(400):
        obs, _, terminated, _, info = env.step(driver(obs))
        if k > 300:  # the second stop, after the car has driven up the hill
            rpm_at_rest.append(info["engine_speed_rad_s"] * 30 / np.pi)
        if terminated:
            break
    assert max(rpm_at_rest) < 1000.0  # idle, not the rev limiter
