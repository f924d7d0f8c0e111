"""The energy book closes and the freewheel does no work (docs/physics.md §7)."""

from __future__ import annotations

import numpy as np
import pytest

from hmv_gym.physics import Powertrain
from hmv_gym.physics.energy import OIL_LOSS_TERMS, SINK_TERMS, residual, totals
from tests.conftest import drive_random


@pytest.mark.parametrize("cycle_name", ["udds", "wltc_3b"])
def test_book_closes_over_whole_cycles_with_random_inputs(cycle_name: str) -> None:
    pt = Powertrain(n_envs=4)
    books = []
    for _, book, _, _ in drive_random(pt, cycle_name, seed=11):
        books.append(book.copy())
    books = np.stack(books)  # (steps, envs)
    for env in range(pt.n_envs):
        tot = totals(books[:, env])
        engine_work = np.sum(np.abs(books[:, env]["engine_work_j"]))
        assert engine_work > 1.0e5, "the random driver must make the engine work"
        assert abs(tot["residual_j"]) < 1.0e-6 * engine_work
        assert np.max(np.abs(books[:, env]["residual_j"])) < 1.0e-6 * engine_work
        # The stored residual is the balance of the stored terms.
        np.testing.assert_allclose(residual(books[:, env]), books[:, env]["residual_j"], atol=1e-6)
        # The freewheel does no work, exactly: wc = 0 when it holds, tau = 0 when free.
        assert np.all(books[:, env]["freewheel_j"] == 0.0)
        # Backward Euler's numerical damping is first order in h; under these bang-bang inputs
        # it is about 0.9 % of the engine work at h = 25 ms (halving h halves it; normal driving
        # is checked in tests/test_convergence.py).
        assert 0.0 < tot["numerical_j"] < 0.02 * engine_work


def test_every_loss_is_dissipative() -> None:
    pt = Powertrain(n_envs=4)
    dissipative = [t for t in SINK_TERMS if t not in ("grade_j", "kinetic_j", "hydraulic_j")]
    for _, book, _, _ in drive_random(pt, "us06", seed=3, hold_s=0.5):
        for term in dissipative:
            assert np.all(book[term] >= -1e-9), term


def test_series_valve_is_refused_with_the_reason() -> None:
    with pytest.raises(ValueError, match=r"valve17_in_series = True: refused.*relief valve 16.*launch device"):
        Powertrain({"hydraulics": {"valve17_in_series": True}})


def test_oil_heat_balance_closes() -> None:
    pt = Powertrain(n_envs=2)
    for _, book, _, _ in drive_random(pt, "hwfet", seed=2, duration_s=300.0):
        heat_in = sum(book[t] for t in OIL_LOSS_TERMS)
        np.testing.assert_allclose(heat_in, book["oil_heat_j"] + book["heat_to_ambient_j"], rtol=1e-9, atol=1e-6)
