"""The episode rules, defined once: the parameters, the automatic brake, the trace band, the reward, the end.

:class:`EpisodeParams` holds them (reward weights, the band, the brake, the episode-end rules); the
compiled episode step (:mod:`hmv_gym.envs.kernel`) reads them through one :func:`episode_kernel`
record per design and applies :func:`auto_brake`, :func:`band_check`, :func:`reward_parts` and
:func:`episode_end`; planners read the band over a grid of times from :func:`band_limits`.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from hmv_gym.envs.table import cycle_duration, trace_at
from hmv_gym.physics import base
from hmv_gym.physics.base import Kernel
from hmv_gym.physics.numerics import jit
from hmv_gym.traces import Cycle

REWARD_PARTS = ("fuel", "band", "stall", "oil", "overspeed")
"""The reward's parts, in the order the episode records and the info keep them."""
_FUEL, _BAND, _STALL, _OIL, _OVERSPEED = range(len(REWARD_PARTS))


@dataclass(frozen=True)
class EpisodeParams:
    """Reward weights, the automatic brake and the episode-end rules (see the env docstring)."""

    fuel_weight_per_g: float = 1.0  # reward -1 per gram of fuel
    band_weight_per_kmh_s: float = 5.0  # per km/h outside the trace band, per second
    outside_weight_per_s: float = 1.0  # per second outside the band at all
    stall_penalty: float = 200.0  # once, when the engine stalls
    oil_weight_per_k_s: float = 10.0  # per kelvin above the oil limit, per second
    overspeed_weight_per_s: float = 10.0  # per second with the engine above its maximum speed
    band_speed_kmh: float = 2.0  # trace tolerance: +-2 km/h ...
    band_time_s: float = 1.0  # ... and +-1 s (UN GTR 15 / 40 CFR 86.115)
    full_throttle: float = 0.98  # throttle at or above which falling behind is not counted
    excuse_full_throttle: bool = True  # no band penalty while behind at full throttle (as counted)
    brake_time_constant_s: float = 0.5  # automatic brake: closes the overspeed in this time
    hold_brake_n: float = 3000.0  # holds the car while the trace stands still ...
    hold_yields_to_throttle: bool = True  # ... and lets go while the throttle is pressed (one foot: brake or pedal)
    brake_yields_to_throttle: bool = True  # the brake that follows the trace down acts only with the throttle released
    terminate_on_stall: bool = True
    terminate_on_overheat: bool = True

    def __post_init__(self) -> None:
        """Validate ranges."""
        base.non_negative(
            self,
            "fuel_weight_per_g",
            "band_weight_per_kmh_s",
            "outside_weight_per_s",
            "stall_penalty",
            "oil_weight_per_k_s",
            "overspeed_weight_per_s",
            "hold_brake_n",
        )
        base.positive(self, "band_speed_kmh", "band_time_s", "brake_time_constant_s")
        base.in_range(self, "full_throttle", 0.5, 1.0)
        for name in (
            "terminate_on_stall",
            "terminate_on_overheat",
            "excuse_full_throttle",
            "hold_yields_to_throttle",
            "brake_yields_to_throttle",
        ):
            base.require(self, isinstance(getattr(self, name), bool), name, "true or false")


def episode_params(value: EpisodeParams | Mapping[str, Any] | None) -> EpisodeParams:
    """Build :class:`EpisodeParams` from a mapping (unknown keys are an error) or pass it through."""
    if value is None:
        return EpisodeParams()
    if isinstance(value, EpisodeParams):
        return value
    if not isinstance(value, Mapping):
        raise ValueError(f"episode_params = {value!r}: expected a mapping of {sorted(EpisodeParams.__annotations__)}")
    return base.from_mapping(EpisodeParams, value, "episode_params")


EpisodeKernel = base.kernel_type(EpisodeParams, ("dt", "n_sub"))
"""The episode rules' record: every field of :class:`EpisodeParams`, the control step and its substep count."""


def episode_kernel(ep: EpisodeParams, dt: float, n_sub: int) -> Kernel:
    """The compiled kernel's view of the episode rules and the control step (one record).

    The car the rules act on (its mass, coast-down, brakes, engine and oil limits) is read from the
    design's own parameter record, where each value is defined once.
    """
    return base.to_kernel(ep, EpisodeKernel, {"dt": dt, "n_sub": float(n_sub)})


def standing_cost(cycle: Cycle, e: EpisodeParams) -> np.ndarray:
    """Band penalty a car standing still would collect from each point of ``cycle`` to its end.

    What an episode that ends early (a stall, overheating) is charged for the rest of the cycle
    (:func:`episode_end`): ending early must not pay.
    """
    excess_kmh = np.maximum(cycle.speed_mps * 3.6 - e.band_speed_kmh, 0.0)
    rate = e.band_weight_per_kmh_s * excess_kmh + e.outside_weight_per_s * (excess_kmh > 0.0)
    dt = np.diff(cycle.time_s)
    seg = 0.5 * (rate[1:] + rate[:-1]) * dt
    return np.concatenate([np.cumsum(seg[::-1])[::-1], [0.0]])


def band_limits(
    cycle: Cycle, times: np.ndarray, ep: EpisodeParams, margin_kmh: float = 0.0
) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """Lowest and highest speed the band allows at each time (m/s), ``margin_kmh`` inside its edges.

    The band of :func:`band_check` over a grid of times, for planners (the oracle, its plan tracker):
    the trace's lowest and highest speed within ``band_time_s`` of each time, widened by
    ``band_speed_kmh``; the lower edge is never below 0. It is the same rule as the compiled
    :func:`~hmv_gym.envs.table.trace_range` and :func:`band_check`, written over numpy arrays: on the seven
    standard cycles, WLTC low and markov_1 at 1 s and 0.1 s grids the two agree to 4.4e-16 m/s, differing in
    the last bit at 46 of about 120,000 times. It stays apart until the oracle is solved again (issue 31):
    one implementation would move the committed oracle's bounds by round-off.
    """
    t, v = cycle.time_s, cycle.speed_mps
    lo = np.empty(times.size)
    hi = np.empty(times.size)
    for k, tk in enumerate(times):
        a, b = tk - ep.band_time_s, tk + ep.band_time_s
        inside = v[(t >= a) & (t <= b)]
        ends = np.interp([a, b], t, v)
        lo[k] = min(inside.min(initial=np.inf), ends.min())
        hi[k] = max(inside.max(initial=-np.inf), ends.max())
    band = (ep.band_speed_kmh - margin_kmh) / 3.6
    return np.maximum(lo - band, 0.0), hi + band


@jit
def auto_brake(k: Kernel, vk: Kernel, v0: float, v_now: float, v_next: float, throttle: float) -> float:
    """Friction brake force (N) of the automatic brake.

    Holds the car while the trace stands still, unless the throttle is pressed (with
    ``hold_yields_to_throttle``: the driver's foot is on the accelerator, not on the brake);
    when the car is faster than the next trace point, closes the gap in ``brake_time_constant_s``
    and follows the trace's deceleration beyond what the road load gives; with
    ``brake_yields_to_throttle`` only while the throttle is released (one foot: before 0.5.0 it also
    braked under a pressed throttle whenever the car was a hair above the trace, which burned fuel into
    the brakes and let any policy that drove a hair below the trace save 3-6 %: docs/protocol.md).
    """
    brake = 0.0
    if v_next <= 0.0 and v0 < 0.5:
        if throttle <= 0.0 or not k.hold_yields_to_throttle:
            brake = k.hold_brake_n
    elif v0 > v_next and (throttle <= 0.0 or not k.brake_yields_to_throttle):
        road = vk.coast_a_n + vk.coast_b_n_s_m * v0 + vk.coast_c_n_s2_m2 * v0 * v0
        decel = vk.mass_kg * (v_now - v_next) / k.dt - road
        brake = vk.mass_kg * (v0 - v_next) / k.brake_time_constant_s + max(decel, 0.0)
    return min(brake, vk.max_brake_force_n)


@jit
def band_check(k: Kernel, v: float, lo: float, hi: float, throttle: float) -> tuple[float, bool, bool]:
    """``(violation_m_s, outside, excused)`` of speed ``v`` against the band around [lo, hi].

    Excused: behind the trace with the throttle at its stop (the regulations do not count it).
    """
    band_v = k.band_speed_kmh / 3.6
    below = lo - band_v - v
    above = v - hi - band_v
    violation = max(below, above, 0.0)
    return violation, violation > 0.0, below > 0.0 and throttle >= k.full_throttle


@jit
def reward_parts(
    k: Kernel, p: Kernel, parts: np.ndarray, fuel_kg: float, violation: float, charged: bool, stall_event: bool,
    oil_k: float, w1: float,
) -> float:  # fmt: skip
    """Write the step's reward parts (REWARD_PARTS order) into ``parts``; their sum (``p``: the car's record)."""
    dt = k.dt  # "0.0 - x", not "-x": no part reads -0.0 when nothing is charged
    parts[_FUEL] = 0.0 - k.fuel_weight_per_g * fuel_kg * 1.0e3
    parts[_BAND] = -(k.band_weight_per_kmh_s * violation * 3.6 + k.outside_weight_per_s) * dt if charged else 0.0
    parts[_STALL] = -k.stall_penalty if stall_event else 0.0
    parts[_OIL] = 0.0 - k.oil_weight_per_k_s * max(oil_k - p.thermal.max_temp_k, 0.0) * dt
    parts[_OVERSPEED] = -k.overspeed_weight_per_s * dt if w1 > p.engine.max_speed_rad_s else 0.0
    return parts[_FUEL] + parts[_BAND] + parts[_STALL] + parts[_OIL] + parts[_OVERSPEED]


@jit
def episode_end(k: Kernel, p: Kernel, ep: Kernel, s: Kernel, table: np.ndarray, index: np.ndarray) -> bool:
    """Whether the episode ends now; an early end is charged the rest of the cycle's band penalty.

    Ending early must not pay: a stall or overheating adds the penalty a car standing still would
    collect over the rest of the cycle (column 3 of the cycle table) to the stall or oil part.
    """
    finished = ep.t_s >= cycle_duration(table, index, ep.cycle) - 1.0e-9
    failed_stall = k.terminate_on_stall and s.stalled
    failed_oil = k.terminate_on_overheat and s.oil_temp_k > p.thermal.max_temp_k
    done = finished or failed_stall or failed_oil
    if done and not finished:
        rest = trace_at(table, index, ep.cycle, 3, ep.t_s)
        if failed_stall:
            ep.parts[_STALL] -= rest
        else:
            ep.parts[_OIL] -= rest
        ep.reward -= rest
    return done
