"""Several designs in one batch: per-env parameter records, and (design, cycle) pairs in one call."""

from __future__ import annotations

import numpy as np
import pytest

from hmv_gym.envs.batch import DriveBatch
from hmv_gym.policies import passive
from hmv_gym.protocol.evaluation import passive_drives

HEAVY = {"vehicle": {"mass_kg": 1900.0}}
SHORT_K = {"variator": {"i78": 1.1}}  # K 2.0 -> 1.76


def _alone(design, cycle) -> dict:
    batch = DriveBatch(1, cycle, config=design)
    passive.drive(batch)
    return batch.summary(0)


def test_pairs_in_one_call_give_each_drive_bit_for_bit() -> None:
    pairs = [(None, "wltc_low_3"), (HEAVY, "wltc_low_3"), (SHORT_K, "hwfet"), (HEAVY, "hwfet"), (None, "hwfet")]
    together = passive_drives(pairs)
    for (design, cycle), got in zip(pairs, together, strict=True):
        want = _alone(design, cycle)
        assert got == want, (design, cycle)
    # the designs are different cars: the heavier one burns more on the same cycle
    assert together[1]["fuel_l_per_100km"] > together[0]["fuel_l_per_100km"]
    assert together[3]["fuel_l_per_100km"] > together[4]["fuel_l_per_100km"]


def test_stepping_a_batch_of_designs_matches_each_design_alone() -> None:
    batch = DriveBatch(4, "wltc_low_3")
    batch.set_designs([None, HEAVY], np.array([0, 1, 1, 0]))
    alone = [DriveBatch(1, "wltc_low_3", config=d) for d in (None, HEAVY)]
    rng = np.random.default_rng(3)
    for _ in range(300):
        u = rng.uniform(0.0, 1.0, (2, 2))
        batch.step(u[[0, 1, 1, 0], 0], u[[0, 1, 1, 0], 1], np.ones(4, dtype=np.bool_))
        for j, one in enumerate(alone):
            one.step(u[j : j + 1, 0], u[j : j + 1, 1], np.ones(1, dtype=np.bool_))
    for i, j in enumerate([0, 1, 1, 0]):
        np.testing.assert_array_equal(batch.pt.rows[i : i + 1]["state"], alone[j].pt.rows["state"])
        assert batch.episodes[i]["fuel_kg"] == alone[j].episodes[0]["fuel_kg"]
    np.testing.assert_array_equal(batch.pt.speed_m_s[[0, 1]], [alone[0].pt.speed_m_s[0], alone[1].pt.speed_m_s[0]])


def test_env_design_changes_an_env_at_its_next_reset() -> None:
    batch = DriveBatch(2, "wltc_low_3")
    batch.set_designs([None, HEAVY], np.array([0, 0]))
    batch.env_design[1] = 1
    assert list(batch.pt.design) == [0, 0]
    batch.reset(np.array([False, True]))
    assert list(batch.pt.design) == [0, 1]
    batch.step(np.full(2, 0.3), np.ones(2), np.ones(2, dtype=np.bool_))
    rows, episodes = batch.pt.rows.copy(), batch.episodes.copy()
    batch.env_design[0] = 7
    with pytest.raises(ValueError, match=r"env_design\[0\] = 7, expected an index in \[0, 1\]"):
        batch.reset()
    batch.reset(np.array([False, True]))  # env 0 is not reset: its design index does not matter now
    batch.env_design[1] = -1
    with pytest.raises(ValueError, match=r"env_design\[1\] = -1, expected an index in \[0, 1\]"):
        batch.reset(np.array([False, True]))
    batch.env_design = [0, 1]
    with pytest.raises(ValueError, match=r"env_design = \[0, 1\], expected an int64 array of 2 indices in \[0, 1\]"):
        batch.reset()
    assert list(batch.pt.design) == [0, 1]  # the refused resets changed nothing
    assert batch.pt.rows[0].tobytes() == rows[0].tobytes() and batch.episodes[0].tobytes() == episodes[0].tobytes()


def test_bad_designs_and_assignments_are_refused_whole() -> None:
    batch = DriveBatch(2, "wltc_low_3")
    before = batch.pt.kernel.params.copy()
    with pytest.raises(ValueError, match=r"design 1 has drivetrain 'automatic'.*expected those of the batch"):
        batch.set_designs([None, {"drivetrain": "automatic"}])
    with pytest.raises(ValueError, match=r"assignment = \[0, 2\], expected 2 integers in \[0, 1\]"):
        batch.set_designs([None, HEAVY], [0, 2])
    with pytest.raises(ValueError, match=r"assignment = \[0.5, 1\], expected 2 integers"):
        batch.set_cycles(["udds", "hwfet"], [0.5, 1])
    assert batch.pt.kernel.params.tobytes() == before.tobytes() and len(batch.pt.designs) == 1
    with pytest.raises(ValueError, match=r"pairs\[0\] = 'udds', expected a \(design, cycle\) pair"):
        passive_drives(["udds"])
    with pytest.raises(ValueError, match="pairs is empty"):
        passive_drives([])
    with pytest.raises(ValueError, match=r"2 driver\(s\), expected one per design \(1\)"):
        from hmv_gym.policies.passive import PassiveDriver

        passive.drive(batch, [PassiveDriver(), PassiveDriver()])
