"""Baseline policies: the variator's passive behaviour with a driver model, and a random policy.

``PassiveDriver`` is what the paper's mechanism does with an ordinary driver:

* **throttle**: a driver model that reads only the observation. Feedforward
  from the trace: the wheel force that brings the car to the trace speed 1 s
  ahead in 1 s, plus road load and grade, turned into engine torque through
  the fixed ratio K x i_fd and an assumed torque efficiency, and into
  throttle through the engine's full-load and motoring curves at the current
  engine speed; plus an integral term on the speed error (with anti-windup);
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

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from hmv_gym.envs.spec import GRADE_SCALE, SPEED_SCALE_M_S
from hmv_gym.physics.engine import EngineMap, load_engine_map
from hmv_gym.physics.params import PowertrainParams, load_params
from hmv_gym.units import GRAVITY_M_S2

# Observation indices (hmv_gym.envs.spec.OBSERVATION).
_SPEED, _REF_NOW, _REF_1S, _ENGINE, _GRADE = 0, 1, 2, 7, 15


@dataclass
class PassiveDriver:
    """Driver model on the throttle, valve 17 on a fixed speed ramp; works on one obs or a batch."""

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
        if self.engine_map is None:
            self.engine_map = load_engine_map(self.params.engine.fuel_map_csv, self.params.engine.curves_csv)
        p = self.params
        self._ratio = p.overall_ratio / p.vehicle.wheel_radius_m  # engine rad/s per m/s, carrier held
        self.shut_speed_m_s = self.shut_speed_factor * p.engine.idle_speed_rad_s / self._ratio
        self._integral: np.ndarray | None = None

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

    def valve(self, speed_m_s: np.ndarray, ref_now: np.ndarray, ref_ahead: np.ndarray) -> np.ndarray:
        """Valve 17 opening in [0, 1] for the given speeds."""
        ramp = self.launch_opening * np.clip(1.0 - speed_m_s / self.shut_speed_m_s, 0.0, 1.0)
        standing = (ref_now <= 0.0) & (ref_ahead <= 0.0) & (speed_m_s < 0.3)
        return np.where(standing, 1.0, ramp)

    def throttle(self, obs: np.ndarray) -> np.ndarray:
        """Throttle in [0, 1] from a batch of observations."""
        p = self.params
        v = obs[:, _SPEED] * SPEED_SCALE_M_S
        target = obs[:, _REF_1S] * SPEED_SCALE_M_S
        w1 = obs[:, _ENGINE] * p.engine.max_speed_rad_s
        grade = obs[:, _GRADE] * GRADE_SCALE
        veh = p.vehicle
        accel = (target - v) / self.lookahead_s
        force = (
            self.mass_factor * veh.mass_kg * accel
            + veh.coast_a_n * (v > 0.05)
            + veh.coast_b_n_s_m * v
            + veh.coast_c_n_s2_m2 * v * v
            + veh.mass_kg * GRAVITY_M_S2 * np.sin(np.arctan(grade))
        )
        torque = force * veh.wheel_radius_m / (p.overall_ratio * self.torque_efficiency)
        assert self.engine_map is not None
        t_wot = self.engine_map.wot(w1)
        t_mot = self.engine_map.motoring(w1)
        ff = (torque - t_mot) / (t_wot - t_mot)
        if self._integral is None or self._integral.shape != v.shape:
            self._integral = np.zeros_like(v)
        error = obs[:, _REF_NOW] * SPEED_SCALE_M_S - v
        u = ff + self._integral
        # Anti-windup: integrate only while the throttle is not saturated in the error's direction.
        free = ~(((u >= 1.0) & (error > 0.0)) | ((u <= 0.0) & (error < 0.0)))
        self._integral = np.clip(
            self._integral + np.where(free, self.integral_gain * error * self.dt, 0.0),
            -self.integral_limit,
            self.integral_limit,
        )
        return np.where(force > 0.0, np.clip(u, 0.0, 1.0), 0.0)

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        """Action(s) in the env's space: float32 ``[throttle, valve]`` mapped onto [-1, 1]."""
        o = np.asarray(obs, dtype=np.float64)
        batch = o.reshape(-1, o.shape[-1])
        v = batch[:, _SPEED] * SPEED_SCALE_M_S
        u = self.throttle(batch)
        valve = self.valve(v, batch[:, _REF_NOW] * SPEED_SCALE_M_S, batch[:, _REF_1S] * SPEED_SCALE_M_S)
        action = np.stack([2.0 * u - 1.0, 2.0 * valve - 1.0], axis=-1).astype(np.float32)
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
