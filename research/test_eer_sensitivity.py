"""``research/eer_sensitivity.py``: a slowed trace rates below the cycle's energy, and passive burns less on it."""

from __future__ import annotations

from tests.conftest import load_module

from hmv_gym import cycles


def _script():
    return load_module("research/eer_sensitivity.py")


def test_a_slowed_trace_needs_less_energy_per_km_and_less_fuel() -> None:
    m = _script()
    c = cycles.load("wltc_low_3")
    assert abs(m.scaled_eer(c, 1.0)) < 1e-9
    eer = m.scaled_eer(c, 0.97)
    assert -5.0 < eer < -1.0  # speeds 3 % lower: road load and inertia work per km both lower
    highway = cycles.load("hwfet")
    slowed = cycles.Cycle("slowed", highway.time_s.copy(), highway.speed_mps * 0.97, highway.grade.copy())
    fuel, fuel_slowed = m.passive_fuel(highway, slowed)
    change = fuel_slowed / fuel - 1.0
    # on the highway less fuel per km, but less than in proportion: the engine's own losses do not scale
    assert 0.0 < change / (m.scaled_eer(highway, 0.97) / 100.0) < 1.0
