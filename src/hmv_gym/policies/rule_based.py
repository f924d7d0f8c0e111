"""Rule-based controllers, each tuned or built on what the training cycles and the engine map show.

The leaderboard puts them beside PPO so that the table shows what learning adds over a tuned rule. Their
settings were found on the training cycles, WLTC 3b and UDDS, by :mod:`hmv_gym.protocol.tuning`
(``hmv-gym rules`` reruns the searches):

* :func:`valve_schedule_driver` (the ``regulatory`` track's rule): the passive driver with the fixed
  valve-17 ramp (``launch_opening``, ``shut_speed_factor``) that uses the least fuel on the training
  cycles among the schedules the regulatory gates pass there (:data:`VALVE_SCHEDULE`);
* :class:`PulseGlide` (the ``eco`` track's rule): the regulatory rule, and pulse and glide around the
  trace while it cruises. Below the trace by ``band_kmh`` it pulses with valve 17 shut at the engine's
  best-efficiency torque for its speed (the least BSFC of the map's grid, at least what the passive
  driver asks), above it by ``band_kmh`` it glides with the throttle shut, valve 17 open (the engine let
  go, idling) or shut (the engine dragged, its fuel cut after the cut-off delay) as ``glide_valve`` says;
  elsewhere, and whenever the trace is not cruising, it is the passive driver (:data:`PULSE_GLIDE`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from hmv_gym.envs.contract import SPEED_SCALE_M_S, Obs
from hmv_gym.policies.passive import PassiveDriver

VALVE_SCHEDULE = {"launch_opening": 0.03, "shut_speed_factor": 1.0}
"""The regulatory rule's valve-17 schedule, the best of the search (at 0.5.0: 2321 g over WLTC 3b and UDDS,
against 2472 g with the passive ramp's launch opening 0.12 and shut speed factor 1.15; opening 0 is invalid)."""


def valve_schedule_driver(env: Any) -> PassiveDriver:
    """The ``regulatory`` track's rule for ``env``: the passive driver with :data:`VALVE_SCHEDULE` (a factory)."""
    return PassiveDriver.for_env(env, **VALVE_SCHEDULE)


PULSE_GLIDE = {"band_kmh": 0.5, "glide_valve": 0.0}
"""The eco rule's settings, the best of :func:`~hmv_gym.protocol.tuning.tune_pulse_glide` on the training cycles (at
0.5.0: 2382 g over WLTC 3b and UDDS, against 2321 g for the regulatory rule alone: pulse and glide costs fuel here,
the held ratio K turning the engine at ~3000 rpm at 77 km/h, where the best-efficiency torque is a hard pulse)."""


def pulse_glide_driver(env: Any) -> PulseGlide:
    """The ``eco`` track's rule for ``env``: :class:`PulseGlide` with :data:`PULSE_GLIDE` (a factory)."""
    return PulseGlide.for_env(env, **PULSE_GLIDE)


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
