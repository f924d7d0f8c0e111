"""``research/band_diagnosis.py`` splits the time outside the band the way the env counts it."""

from __future__ import annotations

import pytest
from tests.conftest import load_module


def _script():
    return load_module("research/band_diagnosis.py")


def test_the_split_adds_up_to_the_env_counts_on_us06() -> None:
    d = _script().diagnose("passive", "us06")  # the car cannot follow US06: behind at full throttle
    assert d["behind_full_throttle_s"] > 30.0
    assert d["behind_full_throttle_s"] + d["behind_part_throttle_s"] + d["ahead_s"] == pytest.approx(d["total_s"])
    assert d["behind_part_throttle_s"] + d["ahead_s"] == pytest.approx(d["counted_s"])
    assert d["throttle_behind"] > 0.95
