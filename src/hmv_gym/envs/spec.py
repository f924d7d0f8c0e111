"""What the environments expose: the observation layout, the reward weights, the brake controller.

Kept apart from the env classes so that the single env, the vector env, the
compiled episode kernel and the baselines read the same definitions.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hmv_gym.physics import base

PREVIEW_S = (1.0, 2.0, 3.0, 5.0, 10.0)
SPEED_SCALE_M_S = 40.0  # 144 km/h

# (name, unit, scale description, low, high); the observation is value / scale, clipped to [low, high].
OBSERVATION: tuple[tuple[str, str, str, float, float], ...] = (
    ("speed", "m/s", "/ 40", 0.0, 2.0),
    ("ref_speed_now", "m/s", "/ 40", 0.0, 2.0),
    *((f"ref_speed_plus_{p:g}s", "m/s", "/ 40", 0.0, 2.0) for p in PREVIEW_S),
    ("engine_speed", "rad/s", "/ max engine speed", -0.5, 1.5),
    ("carrier_speed", "rad/s", "/ max engine speed", -0.5, 1.5),
    ("output_speed", "rad/s", "/ (max engine speed / K)", -0.5, 1.5),
    ("p1", "Pa", "/ relief pressure", -0.1, 1.5),
    ("p2", "Pa", "/ relief pressure", -0.1, 1.5),
    ("oil_temp", "K", "(T - ambient) / (limit - ambient)", -1.0, 2.0),
    ("valve_position", "-", "opening of valve 17, 1 = open", 0.0, 1.0),
    ("last_throttle", "-", "throttle applied last step", 0.0, 1.0),
    ("grade", "-", "/ 0.35", -1.0, 1.0),
    ("cycle_fraction", "-", "time / cycle duration", 0.0, 1.0),
)
OBS_NAMES = tuple(o[0] for o in OBSERVATION)
OBS_LOW = np.array([o[3] for o in OBSERVATION], dtype=np.float32)
OBS_HIGH = np.array([o[4] for o in OBSERVATION], dtype=np.float32)
OBS_DIM = len(OBSERVATION)
GRADE_SCALE = 0.35

REWARD_PARTS = ("fuel", "band", "stall", "oil", "overspeed")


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
    hold_brake_n: float = 3000.0  # holds the car while the trace stands still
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
        for name in ("terminate_on_stall", "terminate_on_overheat", "excuse_full_throttle"):
            base.require(self, isinstance(getattr(self, name), bool), name, "true or false")
