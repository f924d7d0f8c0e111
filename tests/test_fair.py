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
    more = {**base, "j2951": {**base["j2951"], "ER": base["j2951"]["ER"] + 3.0, "DR": base["j2951"]["DR"] + 2.0,
                              "IWR": base["j2951"]["IWR"] + 40.0}}  # fmt: skip
    assert fair.matched_change_pct(more, entry["correction"], base) == 0.0
    less = {**base, "j2951": {**base["j2951"], "ER": base["j2951"]["ER"] - 3.0, "IWR": base["j2951"]["IWR"] + 40.0}}
    a = entry["correction"]["coef"][0]
    assert fair.matched_change_pct(less, entry["correction"], base) == pytest.approx(-3.0 * a)
