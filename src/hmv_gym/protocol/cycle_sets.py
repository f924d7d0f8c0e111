"""The cycle sets of the protocol: what agents train on, what checkpoints are chosen on, what is ranked.

No cycle is in two of these sets: training uses :data:`TRAIN_CYCLES` (and generated cycles of other
seeds), checkpoint selection :data:`VALIDATION_CYCLES`, the leaderboard :data:`PROTOCOL_CYCLES`.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

from hmv_gym.synthetic import EVAL_CYCLES

STANDARD_CYCLES = ("hwfet", "ftp75", "nedc", "us06", "wltc_3a")
"""The regulatory cycles the leaderboard ranks on; no agent trains on them."""
PROTOCOL_CYCLES = (*STANDARD_CYCLES, *EVAL_CYCLES)
"""Every cycle the leaderboard ranks on: the standard ones and the generated ``markov_1`` to ``markov_5``."""
TRAIN_CYCLES = ("wltc_3b", "udds")
"""The regulatory cycles agents train on (the generated training cycles are fitted on them too)."""
__all__ = ["EVAL_CYCLES", "PROTOCOL_CYCLES", "STANDARD_CYCLES", "TRAIN_CYCLES", "VALIDATION_CYCLES"]

VALIDATION_CYCLES = (
    *(f"markov_{n}" for n in range(500, 505)), "markov_507/2", "markov_508/2", "markov_509*0.3", "markov_510*0.3",
)  # fmt: skip
"""Generated cycles (the evaluation's chain, other seeds) that neither training nor the protocol uses; two
driven twice as fast (every acceleration doubled, as training's ``time_scales``), so that a checkpoint that
stalls or falls behind in hard launches, as US06 has them, is not chosen; and, since 0.3.0, two in slow
traffic (every speed times 0.3, up to 39 km/h, as training's ``speed_scales`` in items 15 and 16 of
docs/agents.md), so that the choice weighs what crawling costs too: no validation cycle crawled before,
and the agents retrained under 0.3.0 were dearer than passive in the crawling traffic jam of
``scripts/unseen_trips.py`` (every checkpoint of every seed trained since is dearer than passive on these two,
by 1.4-4.2 %: the least dear is chosen; item 20).

The doubled two are the first after ``markov_504`` on which the passive baseline is valid. The 0.2.0 agents
were chosen on ``markov_505/2`` and ``markov_506/2``, where the passive car's oil passes its limit (120 C)
and the drive ends early: the passive fuel there was of a shorter drive than the agents', and one seed's
checkpoints, all over the limit there too, were all "invalid", so the gate screened none of them."""


EPA_CITY_CYCLES = ("ftp75", "udds")
"""The city test of EPA's combined figure, in the order taken: FTP-75 (the FTP as EPA tests it), else UDDS."""
EPA_HIGHWAY_CYCLE = "hwfet"


def epa_cycles(cycles: Iterable[str]) -> tuple[str, str] | None:
    """The city and highway cycles of EPA's combined figure among ``cycles`` (see :data:`EPA_CITY_CYCLES`), or None."""
    have = set(cycles)
    city = next((c for c in EPA_CITY_CYCLES if c in have), None)
    return (city, EPA_HIGHWAY_CYCLE) if city is not None and EPA_HIGHWAY_CYCLE in have else None


def epa_combined(per_cycle: Mapping[str, float]) -> tuple[str, float] | None:
    """EPA's combined figure (L/100 km) of the city and highway cycles among ``per_cycle``, and its label.

    The 55/45 harmonic mean of the two fuel economies (40 CFR 600.002; :func:`hmv_gym.units.epa_combined_l_per_100km`),
    of :data:`EPA_CITY_CYCLES`' first present and :data:`EPA_HIGHWAY_CYCLE`; None without both.
    """
    from hmv_gym.units import epa_combined_l_per_100km

    pair = epa_cycles(per_cycle)
    if pair is None:
        return None
    city, highway = pair
    return f"{city}/{highway} 55/45", epa_combined_l_per_100km(per_cycle[city], per_cycle[highway])
