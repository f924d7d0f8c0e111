"""Baseline policies: the variator's passive behaviour with a driver model, and a random policy.

``PassiveDriver`` is what the paper's mechanism does with an ordinary driver:

* **throttle**: a driver model that reads only the observation. Feedforward
  from the trace: the wheel force that brings the car to the trace speed 1 s
  ahead in 1 s, plus road load and grade, turned into engine torque through
  the fixed ratio K x i_fd and an assumed torque efficiency, and into
  throttle through the engine's full-load and motoring curves at the current
  engine speed; plus an integral term on the speed error (with anti-windup);
  released while the trace and the car stand still (the hold brake holds the
  car, on a grade too). In the second before a launch the feedforward already
  presses it, and the hold brake lets go (``hold_yields_to_throttle``), so the
  car starts a little ahead of the trace, as a driver who knows the cycle does;
* **valve 17**, as the paper intends it (engine start, launch, disconnecting
  the engine in motion) and no more: fully open while the trace and the car
  stand still; otherwise a fixed ramp in road speed, from ``launch_opening``
  at rest to shut at ``shut_speed_factor`` times the speed at which the held
  carrier would pull the engine to idle (like a centrifugal clutch, with no
  feedback on the engine); shut above it. The ramp reopens the valve when the
  car slows below that speed, which is what keeps the engine from being
  pulled under its stall speed on the way to a stop;
* **everything else** follows from the variator's own torque balance.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from hmv_gym.envs.driver import DRIVER_DTYPE, passive_actions
from hmv_gym.physics.engine import EngineMap, load_engine_map
from hmv_gym.physics.params import PowertrainParams, load_params

_NO_RATIOS = np.zeros(0)


@dataclass
class PassiveDriver:
    """Driver model on the throttle, valve 17 on a fixed speed ramp; works on one obs or a batch.

    The policy itself is the compiled :func:`hmv_gym.envs.driver.passive_action`, which the whole-drive kernel
    (:meth:`hmv_gym.envs.batch.DriveBatch.drive_passive`) runs too.
    """

    params: PowertrainParams = field(default_factory=PowertrainParams)
    dt: float = 0.1
    torque_efficiency: float = 0.87  # assumed T_wheel / (T_engine K i_fd)
    mass_factor: float = 1.05  # rotating inertias as extra mass
    lookahead_s: float = 1.0
    integral_gain: float = 0.04  # throttle per (m/s · s) of speed error
    integral_limit: float = 0.3
    launch_opening: float = 0.12
    shut_speed_factor: float = 1.15
    engine_map: EngineMap | None = None

    def __post_init__(self) -> None:
        """Derive the constants the policy needs from the physical parameters."""
        self.params = load_params(self.params)
        for name in ("dt", "torque_efficiency", "mass_factor", "lookahead_s", "shut_speed_factor"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not (0.0 < value < math.inf):
                raise ValueError(f"PassiveDriver.{name} = {value!r}: expected a finite number > 0")
        for name in ("integral_gain", "integral_limit", "launch_opening"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not (0.0 <= value < math.inf):
                raise ValueError(f"PassiveDriver.{name} = {value!r}: expected a finite number >= 0")
        if self.engine_map is None:
            self.engine_map = load_engine_map(self.params.engine.fuel_map_csv, self.params.engine.curves_csv)
        p = self.params
        self._ratio = p.overall_ratio / p.vehicle.wheel_radius_m  # engine rad/s per m/s, carrier held
        self.shut_speed_m_s = self.shut_speed_factor * p.engine.idle_speed_rad_s / self._ratio
        self._curves = self.engine_map.tables()[0]
        self._kernel = self.kernel()
        self._integral: np.ndarray | None = None

    def kernel(self) -> np.ndarray:
        """The compiled policy's view of this driver (a one-element ``DRIVER_DTYPE`` record array)."""
        p = self.params
        v = p.vehicle
        values = {
            "mass_kg": v.mass_kg,
            "coast_a_n": v.coast_a_n,
            "coast_b_n_s_m": v.coast_b_n_s_m,
            "coast_c_n_s2_m2": v.coast_c_n_s2_m2,
            "wheel_radius_m": v.wheel_radius_m,
            "overall_ratio": p.overall_ratio,
            "max_engine_speed_rad_s": p.engine.max_speed_rad_s,
            "shut_speed_m_s": self.shut_speed_m_s,
        }
        rec = np.zeros(1, dtype=DRIVER_DTYPE)
        for name in DRIVER_DTYPE.names or ():
            rec[name] = values[name] if name in values else getattr(self, name)
        return rec

    @classmethod
    def for_env(cls, env: Any, **kwargs: Any) -> PassiveDriver:
        """A driver matched to the physical parameters of ``env`` (single, vector or wrapped)."""
        batch = env.unwrapped.batch if hasattr(env, "unwrapped") and hasattr(env.unwrapped, "batch") else env.batch
        return cls(params=batch.params, dt=batch.dt, engine_map=batch.pt.engine_map, **kwargs)

    def reset(self, mask: np.ndarray | None = None) -> None:
        """Forget the integral term, of every env or of those in ``mask`` (call at every episode start)."""
        if mask is None or self._integral is None:
            self._integral = None
        else:
            self._integral[np.asarray(mask, dtype=bool)] = 0.0

    def __call__(
        self, obs: np.ndarray, overall_ratio: np.ndarray | None = None, pedal_power_w: float = 0.0
    ) -> np.ndarray:
        """Action(s) in the env's space: float32 ``[throttle, valve]`` in [-1, 1].

        ``overall_ratio``: with a reference drivetrain, each env's engine speed per wheel speed now
        (:meth:`hmv_gym.envs.batch.DriveBatch.overall_ratio`); by default the variator's held ratio.
        ``pedal_power_w``: the power the CVT's accelerator demands at its stop (0: the accelerator
        commands the engine's load, as with the variator and the automatic).
        """
        o = np.asarray(obs, dtype=np.float32)
        batch = o.reshape(-1, o.shape[-1])
        if self._integral is None or self._integral.shape != (batch.shape[0],):
            self._integral = np.zeros(batch.shape[0])
        action = np.empty((batch.shape[0], 2), dtype=np.float32)
        ratios = _NO_RATIOS if overall_ratio is None else np.ascontiguousarray(overall_ratio, dtype=np.float64)
        passive_actions(batch, self._integral, self._kernel, self._curves, ratios.reshape(-1), pedal_power_w, action)
        return action.reshape(o.shape[:-1] + (2,))


@dataclass
class RandomPolicy:
    """Uniform random actions from a seeded generator (a floor for the leaderboard)."""

    seed: int = 0

    def __post_init__(self) -> None:
        """Seed the generator."""
        self._rng = np.random.default_rng(self.seed)

    def reset(self, mask: np.ndarray | None = None) -> None:
        """Nothing to forget; the generator keeps running."""

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        """Random action(s) of the shape the observation implies."""
        o = np.asarray(obs)
        return self._rng.uniform(-1.0, 1.0, size=o.shape[:-1] + (2,)).astype(np.float32)
