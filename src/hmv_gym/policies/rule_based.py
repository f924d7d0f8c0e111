"""Rule-based controllers, each tuned or built on what the training cycles and the engine map show.

The leaderboard puts them beside PPO so that the table shows what learning adds over a tuned rule:

* :func:`valve_schedule_driver` (the ``regulatory`` track's rule): the passive driver with the fixed
  valve-17 ramp (``launch_opening``, ``shut_speed_factor``) that :func:`tune_valve_schedule` finds best on the
  training cycles, WLTC 3b and UDDS, among the schedules the regulatory gates pass there;
* :class:`PulseGlide` (the ``eco`` track's rule): the regulatory rule, and pulse and glide around the trace
  while it cruises. Below
  the trace by ``band_kmh`` it pulses with valve 17 shut at the engine's best-efficiency torque for its
  speed (the least BSFC of the map's grid, at least what the passive driver asks), above it by ``band_kmh``
  it glides with the throttle shut, valve 17 open (the engine let go, idling) or shut (the engine dragged,
  its fuel cut after the cut-off delay) as ``glide_valve`` says; elsewhere, and whenever the trace is not
  cruising, it is the passive driver. :func:`tune_pulse_glide` chooses ``band_kmh`` and ``glide_valve`` on the
  training cycles (:data:`PULSE_GLIDE`).
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from hmv_gym.envs.contract import SPEED_SCALE_M_S, Obs
from hmv_gym.policies.passive import PassiveDriver

VALVE_SCHEDULE = {"launch_opening": 0.03, "shut_speed_factor": 1.0}
"""The regulatory rule's valve-17 schedule: the best of :func:`tune_valve_schedule` (at 0.5.0: 2321 g over WLTC 3b
and UDDS, against 2472 g with the passive ramp's launch opening 0.12 and shut speed factor 1.15; opening 0 is
invalid there). ``hmv-gym rules`` reruns the search (and :func:`tune_pulse_glide`'s) and prints both."""
LAUNCH_OPENINGS = (0.0, 0.03, 0.045, 0.06, 0.08, 0.12, 0.2)
SHUT_SPEED_FACTORS = (0.7, 0.8, 0.9, 1.0, 1.15, 1.5, 2.2)


def valve_schedule_driver(env: Any) -> PassiveDriver:
    """The ``regulatory`` track's rule for ``env``: the passive driver with :data:`VALVE_SCHEDULE` (a factory)."""
    return PassiveDriver.for_env(env, **VALVE_SCHEDULE)


def tune_valve_schedule(cycles: Sequence[str] = ("wltc_3b", "udds"), params: Any = None,
                        dt: float = 0.1) -> list[dict[str, Any]]:  # fmt: skip
    """Every schedule of the grid driven over ``cycles`` (one compiled call), best first.

    Best: the least total fuel over the cycles among the schedules the regulatory track passes on all of them
    (the trace is the same for every schedule, so raw fuel is fair fuel here).
    """
    from hmv_gym import cycles as cycles_mod
    from hmv_gym.envs.batch import DriveBatch
    from hmv_gym.policies import passive
    from hmv_gym.protocol.tracks import TRACKS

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


PULSE_GLIDE = {"band_kmh": 0.5, "glide_valve": 0.0}
"""The eco rule's settings: the best of :func:`tune_pulse_glide` on the training cycles."""


def pulse_glide_driver(env: Any) -> PulseGlide:
    """The ``eco`` track's rule for ``env``: :class:`PulseGlide` with :data:`PULSE_GLIDE` (a factory)."""
    return PulseGlide.for_env(env, **PULSE_GLIDE)


def tune_pulse_glide(cycles: Sequence[str] = ("wltc_3b", "udds"), bands_kmh: Sequence[float] = (0.5, 1.0, 1.5),
                     glide_valves: Sequence[float] = (0.0, 1.0)) -> list[dict[str, Any]]:  # fmt: skip
    """Every (band, glide valve) over ``cycles``, best first: the least fuel among those the band gate passes."""
    import gymnasium as gym

    from hmv_gym.protocol.evaluation import run_episode
    from hmv_gym.protocol.gate import feasible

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


def best_efficiency_torque(engine_map: Any) -> tuple[np.ndarray, np.ndarray]:
    """``(speed rad/s, torque N m)``: at each speed of the map's grid, the torque of least BSFC on it."""
    w = engine_map.map_speed_rad_s
    t = engine_map.map_torque_nm[engine_map.map_torque_nm > 0.0]
    bsfc = engine_map.bsfc_g_kwh(w[:, None], t[None, :])
    wot = engine_map.wot(w)[:, None]
    bsfc = np.where(t[None, :] <= wot, bsfc, np.inf)
    return w, t[np.argmin(bsfc, axis=1)]


@dataclass
class PulseGlide:
    """Pulse and glide around a cruising trace (the module docstring); one observation or a batch."""

    driver: PassiveDriver
    band_kmh: float = 1.0
    min_speed_kmh: float = 30.0
    cruise_tolerance_kmh: float = 1.5  # the trace cruises: within this of its speed now over the next 3 s
    glide_valve: float = 1.0  # valve 17 while gliding: 1 open (engine let go), 0 shut (engine dragged, fuel cut)
    _state: np.ndarray | None = field(default=None, init=False, repr=False)

    def __post_init__(self) -> None:
        """Tabulate the best-efficiency throttle over engine speed."""
        for name in ("band_kmh", "min_speed_kmh", "cruise_tolerance_kmh"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0.0 < value < 200.0:
                raise ValueError(f"PulseGlide.{name} = {value!r}: expected a number in (0, 200) km/h")
        em = self.driver.engine_map
        assert em is not None  # PassiveDriver loads its map in __post_init__
        w, t_best = best_efficiency_torque(em)
        self._w = w
        self._throttle = np.clip((t_best - em.motoring(w)) / (em.wot(w) - em.motoring(w)), 0.0, 1.0)
        self._w_max = self.driver.params.engine.max_speed_rad_s
        self.label = f"pulse and glide at best-efficiency torque, ±{self.band_kmh:g} km/h around a cruising trace"

    @classmethod
    def for_env(cls, env: Any, **kwargs: Any) -> PulseGlide:
        """The rule matched to the car of ``env``, on the regulatory rule's valve schedule (:data:`VALVE_SCHEDULE`)."""
        return cls(PassiveDriver.for_env(env, **VALVE_SCHEDULE), **kwargs)

    def reset(self, mask: np.ndarray | None = None) -> None:
        """Forget the driver's integral and the pulse/glide state."""
        self.driver.reset(mask)
        self._state = None

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        """The action(s): the passive driver's, replaced by a pulse or a glide while the trace cruises."""
        o = np.asarray(obs, dtype=np.float32)
        rows = o.reshape(-1, o.shape[-1])
        action = self.driver(rows).copy()
        if self._state is None or self._state.shape != (rows.shape[0],):
            self._state = np.zeros(rows.shape[0], dtype=np.int8)  # 0 passive, 1 pulse, -1 glide
        v = rows[:, Obs.speed] * SPEED_SCALE_M_S
        ref = rows[:, Obs.ref_speed_now] * SPEED_SCALE_M_S
        ahead = rows[:, [Obs.ref_speed_plus_1s, Obs.ref_speed_plus_2s, Obs.ref_speed_plus_3s]] * SPEED_SCALE_M_S
        tol = self.cruise_tolerance_kmh / 3.6
        cruising = (ref > self.min_speed_kmh / 3.6) & (np.abs(ahead - ref[:, None]).max(axis=1) < tol)
        band = self.band_kmh / 3.6
        state = np.where(cruising, self._state, 0)
        state = np.where(cruising & (v < ref - band), 1, state)
        state = np.where(cruising & (v > ref + band), -1, state)
        state = np.where(cruising & (state == 0), 1, state)  # entering a cruise: pulse first
        self._state = state.astype(np.int8)
        w1 = rows[:, Obs.engine_speed] * self._w_max
        best = np.interp(w1, self._w, self._throttle)
        pulse, glide = state == 1, state == -1
        passive_throttle = (action[:, 0] + 1.0) / 2.0
        action[pulse, 0] = 2.0 * np.maximum(best[pulse], passive_throttle[pulse]) - 1.0
        action[pulse, 1] = -1.0  # valve 17 shut
        action[glide, 0] = -1.0  # throttle shut
        action[glide, 1] = 2.0 * self.glide_valve - 1.0
        return action.reshape(o.shape[:-1] + (action.shape[-1],))
