"""``research/prelaunch_throttle.py``: the window before a launch, where the throttle meets the hold brake."""

from __future__ import annotations

import numpy as np
from tests.conftest import load_module


def test_the_window_is_the_pressed_throttle_while_the_car_and_the_trace_stand() -> None:
    m = load_module("research/prelaunch_throttle.py")
    trace = {  # standing idle, pressing before the launch, then rolling with the trace
        "speed_mps": np.array([0.0, 0.0, 0.001, 0.004, 0.3, 1.0]),
        "ref_speed_mps": np.array([0.0, 0.0, 0.0, 0.0, 0.2, 0.9]),
        "throttle": np.array([0.0, 0.0, 0.4, 0.6, 0.7, 0.5]),
        "fuel_g": np.array([0.01, 0.01, 0.05, 0.08, 0.1, 0.1]),
    }
    r = m.prelaunch(trace, 0.1)
    assert r["seconds"] == 0.2 and abs(r["fuel_g"] - 0.13) < 1e-12
    assert abs(r["throttle"] - 0.5) < 1e-12 and abs(r["share_pct"] - 100 * 0.13 / 0.35) < 1e-9
