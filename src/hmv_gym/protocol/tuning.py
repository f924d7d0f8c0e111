"""The searches that tuned the rule-based agents (:mod:`hmv_gym.policies.rule_based`), on the training cycles only.

``hmv-gym rules`` reruns both and prints the best settings; the rules' constants (``VALVE_SCHEDULE``,
``PULSE_GLIDE``) hold what they found.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from typing import Any

import gymnasium as gym
import numpy as np

from hmv_gym.policies.passive import PassiveDriver
from hmv_gym.policies.rule_based import PulseGlide
from hmv_gym.protocol.evaluation import run_episode
from hmv_gym.protocol.gate import feasible
from hmv_gym.protocol.tracks import TRACKS

LAUNCH_OPENINGS = (0.0, 0.03, 0.045, 0.06, 0.08, 0.12, 0.2)
SHUT_SPEED_FACTORS = (0.7, 0.8, 0.9, 1.0, 1.15, 1.5, 2.2)


def tune_valve_schedule(cycles: Sequence[str] = ("wltc_3b", "udds"), params: Any = None,
                        dt: float = 0.1) -> list[dict[str, Any]]:  # fmt: skip
    """Every schedule of the grid driven over ``cycles`` (one compiled call), best first.

    Best: the least total fuel over the cycles among the schedules the regulatory track passes on all of them
    (the trace is the same for every schedule, so raw fuel is fair fuel here).
    """
    from hmv_gym import cycles as cycles_mod
    from hmv_gym.envs.batch import DriveBatch
    from hmv_gym.policies import passive

    grid = list(itertools.product(LAUNCH_OPENINGS, SHUT_SPEED_FACTORS))
    loaded = [cycles_mod.load(c) for c in cycles]
    n = len(grid) * len(loaded)
    batch = DriveBatch(n, loaded, dt=dt, config=params)
    batch.set_cycles(loaded, np.tile(np.arange(len(loaded)), len(grid)))
    batch.set_designs([batch.params] * len(grid), np.repeat(np.arange(len(grid)), len(loaded)))
    drivers = [PassiveDriver(params=batch.params, dt=dt, engine_map=batch.pt.engine_map, launch_opening=lo,
                             shut_speed_factor=f) for lo, f in grid]  # fmt: skip
    passive.drive(batch, drivers)
    gate = TRACKS["regulatory"].gate
    out = []
    for g, (lo, f) in enumerate(grid):
        summaries = [batch.summary(g * len(loaded) + k) for k in range(len(loaded))]
        out.append({"launch_opening": lo, "shut_speed_factor": f, "valid": all(gate(s)[0] for s in summaries),
                    "fuel_g": sum(s["fuel_g"] for s in summaries),
                    "fuel_l_per_100km": {s["cycle"]: s["fuel_l_per_100km"] for s in summaries}})  # fmt: skip
    return sorted(out, key=lambda r: (not r["valid"], r["fuel_g"]))


def tune_pulse_glide(cycles: Sequence[str] = ("wltc_3b", "udds"), bands_kmh: Sequence[float] = (0.5, 1.0, 1.5),
                     glide_valves: Sequence[float] = (0.0, 1.0)) -> list[dict[str, Any]]:  # fmt: skip
    """Every (band, glide valve) over ``cycles``, best first: the least fuel among those the band gate passes."""
    out = []
    for band, glide in itertools.product(bands_kmh, glide_valves):
        summaries = []
        for c in cycles:
            env: Any = gym.make("HMVariator-v0", cycle=c).unwrapped
            summaries.append(run_episode(env, PulseGlide.for_env(env, band_kmh=band, glide_valve=glide)).summary)
        out.append({"band_kmh": band, "glide_valve": glide, "valid": all(feasible(s)[0] for s in summaries),
                    "fuel_g": sum(s["fuel_g"] for s in summaries),
                    "fuel_l_per_100km": {s["cycle"]: s["fuel_l_per_100km"] for s in summaries}})  # fmt: skip
    return sorted(out, key=lambda r: (not r["valid"], r["fuel_g"]))
