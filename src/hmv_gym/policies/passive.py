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
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numba
import numpy as np

from hmv_gym.envs.contract import ACTION_DIM, GRADE_SCALE, SPEED_SCALE_M_S, Obs, action_to_control, control_to_action
from hmv_gym.envs.kernel import BatchParams, BatchState, borrow_params, borrow_state, episode_env_step
from hmv_gym.physics.base import Kernel
from hmv_gym.physics.engine import EngineMap, load_engine_map
from hmv_gym.physics.numerics import borrowed, jit, jit_parallel, locate
from hmv_gym.physics.params import PowertrainParams, load_params
from hmv_gym.units import GRAVITY_M_S2

_NO_RATIOS = np.zeros(0)
_CVT = 2  # the drivetrain code of the CVT, whose accelerator demands a power

# --- the policy, compiled: one definition for PassiveDriver, the whole-drive kernel and the residual ----------

DRIVER_DTYPE = np.dtype(
    [
        (name, np.float64)
        for name in (
            # the driver's tunables (fields of PassiveDriver)
            "dt", "torque_efficiency", "mass_factor", "lookahead_s", "integral_gain", "integral_limit",
            "launch_opening",
            # what it knows of the car
            "mass_kg", "coast_a_n", "coast_b_n_s_m", "coast_c_n_s2_m2", "wheel_radius_m", "overall_ratio",
            "max_engine_speed_rad_s", "shut_speed_m_s",
        )
    ]
)  # fmt: skip
"""The compiled passive driver's parameters (:meth:`PassiveDriver.kernel` fills it)."""


@jit
def np_interp(axis: np.ndarray, values: np.ndarray, x: float) -> float:
    """``np.interp(x, axis, values)`` for one ``x``, with numpy's own formula.

    Not :func:`hmv_gym.physics.numerics.interp1` (the physics' interpolation), whose formula
    rounds differently: the driver was numpy code when the published passive numbers and the
    pretrained agents' rows were made, and this keeps them bit for bit.
    """
    n = axis.shape[0]
    if x <= axis[0]:
        return values[0]
    if x >= axis[n - 1]:
        return values[n - 1]
    j = locate(axis, x)[0]  # axis[j] < x <= axis[j + 1]
    if axis[j + 1] == x:
        return values[j + 1]
    slope = (values[j + 1] - values[j]) / (axis[j + 1] - axis[j])
    return slope * (x - axis[j]) + values[j]


@jit
def passive_action(
    obs: np.ndarray, integral: float, d: Kernel, curves: np.ndarray, overall_ratio: float, pedal_power_w: float
) -> tuple[Any, Any, float]:
    """The passive driver's action ``(a_throttle, a_valve)`` (float32, in [-1, 1]) and its new integral term.

    ``obs`` is one observation row; ``d`` a :data:`DRIVER_DTYPE` record; ``curves`` the engine's
    torque curves (:meth:`EngineMap.tables`); ``overall_ratio`` the engine speed per wheel speed the
    feedforward assumes: the variator's held ratio ``d.overall_ratio``, or, with a reference
    drivetrain, its ratio now (the same driver, told the gear it is in); ``pedal_power_w``: 0 when the
    accelerator commands the engine's load, else the power it demands at its stop (the CVT's
    drive-by-wire pedal), and the feedforward is that power's share instead.
    """
    v = float(obs[Obs.speed]) * SPEED_SCALE_M_S
    ref_now = float(obs[Obs.ref_speed_now]) * SPEED_SCALE_M_S
    target = float(obs[Obs.ref_speed_plus_1s]) * SPEED_SCALE_M_S
    w1 = float(obs[Obs.engine_speed]) * d.max_engine_speed_rad_s
    grade = float(obs[Obs.grade]) * GRADE_SCALE
    # Standing with the trace: the hold brake keeps the car where it is (on a grade too), so the
    # accelerator is released and valve 17 open (pressed, the open valve only lets the engine race:
    # on a 2 % grade the feedforward's hold force took it to the rev limiter). In the second before a
    # launch it is pressed (the trace 1 s ahead moves), and the hold brake lets go of the car
    # (EpisodeParams.hold_yields_to_throttle). Waiting instead for the trace itself to move was dearer
    # (UDDS +0.3 %, NEDC +0.4 %): a launch from idle at full throttle, the engine racing to 3300 rpm.
    standing = ref_now <= 0.0 and target <= 0.0 and v < 0.3

    # Throttle: feedforward wheel force to reach the trace 1 s ahead, through the held ratio.
    accel = (target - v) / d.lookahead_s
    force = (
        d.mass_factor * d.mass_kg * accel
        + d.coast_a_n * (1.0 if v > 0.05 else 0.0)
        + d.coast_b_n_s_m * v
        + d.coast_c_n_s2_m2 * v * v
        + d.mass_kg * GRAVITY_M_S2 * math.sin(math.atan(grade))
    )
    torque = force * d.wheel_radius_m / (overall_ratio * d.torque_efficiency)
    if pedal_power_w > 0.0:
        ff = force * max(v, target) / (d.torque_efficiency * pedal_power_w)
    else:
        t_wot = np_interp(curves[0], curves[1], w1)
        t_mot = np_interp(curves[0], curves[2], w1)
        ff = (torque - t_mot) / (t_wot - t_mot)
    error = ref_now - v
    u = ff + integral
    # Anti-windup: integrate only while the throttle is not saturated in the error's direction.
    free = not ((u >= 1.0 and error > 0.0) or (u <= 0.0 and error < 0.0))
    integral = min(max(integral + (d.integral_gain * error * d.dt if free else 0.0), -d.integral_limit),
                   d.integral_limit)  # fmt: skip
    throttle = min(max(u, 0.0), 1.0) if force > 0.0 and not standing else 0.0

    # Valve 17: fully open while standing, else a fixed ramp in road speed.
    if standing:
        valve = 1.0
    else:
        valve = d.launch_opening * min(max(1.0 - v / d.shut_speed_m_s, 0.0), 1.0)
    return control_to_action(throttle), control_to_action(valve), integral


@jit
def passive_actions(obs: np.ndarray, integral: np.ndarray, d_rec: np.ndarray, curves: np.ndarray,
                    ratios: np.ndarray, pedal_power_w: float, out: np.ndarray) -> None:  # fmt: skip
    """:func:`passive_action` over a batch of observations; updates ``integral`` and writes ``out`` (n, 2).

    ``ratios``: each env's overall ratio now, or an empty array for the variator's held ratio.
    """
    d = d_rec[0]
    for i in range(obs.shape[0]):
        ratio = d.overall_ratio if ratios.shape[0] == 0 else ratios[i]
        out[i, 0], out[i, 1], integral[i] = passive_action(obs[i], integral[i], d, curves, ratio, pedal_power_w)


@dataclass
class PassiveDriver:
    """Driver model on the throttle, valve 17 on a fixed speed ramp; works on one obs or a batch.

    The policy itself is the compiled :func:`passive_action`, which the whole-drive kernel
    (:func:`drive`) and the residual policy run too.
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
        action = np.empty((batch.shape[0], ACTION_DIM), dtype=np.float32)
        ratios = _NO_RATIOS if overall_ratio is None else np.ascontiguousarray(overall_ratio, dtype=np.float64)
        passive_actions(batch, self._integral, self._kernel, self._curves, ratios.reshape(-1), pedal_power_w, action)
        return action.reshape(o.shape[:-1] + (ACTION_DIM,))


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
        return self._rng.uniform(-1.0, 1.0, size=o.shape[:-1] + (ACTION_DIM,)).astype(np.float32)


# --- whole drives in one compiled call ------------------------------------------------------------


@jit
def _drive_env_i(i: int, st: BatchState, pr: BatchParams, driver: np.ndarray) -> None:
    """Drive env ``i`` to the end of its episode with the passive driver."""
    rows, obs = st.rows, st.obs
    ep = st.episodes[i]
    d = rows[i].design
    drv = driver[d]
    p = pr.designs[d]
    k = pr.rules[0]
    ep.driver_integral = 0.0
    s = rows[i].state
    curves = p.engine_map.curves[:, : p.engine_map.n_curve]
    while not ep.done:
        ratio = drv.overall_ratio if p.drivetrain == 0 else s.ratio * p.vehicle.final_drive_ratio
        pedal_w = p.cvt.max_power_w if p.drivetrain == _CVT else 0.0
        a0, a1, ep.driver_integral = passive_action(obs[i], ep.driver_integral, drv, curves, ratio, pedal_w)
        throttle, _ = action_to_control(a0)
        valve, _ = action_to_control(a1)
        episode_env_step(rows[i], ep, throttle, valve, p, pr.table, pr.cycle_rows, k, obs, i)


@jit_parallel
def drive_kernel(mask: np.ndarray, st: BatchState, pr: BatchParams, driver: np.ndarray) -> None:
    """Drive the envs in ``mask`` to the end of their episodes with the passive driver, all in one call.

    ``driver`` is the driver's record per design (:meth:`PassiveDriver.kernel`): exactly
    the actions :class:`PassiveDriver` gives, through the same float32 action
    and the same mapping onto [0, 1], so the episode is the one stepping the env would give.
    The envs are spread over the cores.
    """
    for i in numba.prange(mask.shape[0]):
        if mask[i]:
            _drive_env_i(i, borrow_state(st), borrow_params(pr), borrowed(driver))


def drive(target: Any, driver: PassiveDriver | Sequence[PassiveDriver] | None = None,
          mask: np.ndarray | None = None) -> None:  # fmt: skip
    """Reset and drive whole episodes of ``target`` with the passive driver, in one compiled call.

    ``target``: a :class:`~hmv_gym.envs.batch.DriveBatch` (the envs in ``mask``, all by default) or an
    unwrapped single env (which then needs a ``reset()``, as after any last step). The episodes are
    those that stepping with :class:`PassiveDriver` ``driver`` gives. ``driver``: one driver, or one
    per design; by default each design's driver matched to it.
    """
    batch = getattr(target, "batch", target)
    designs, maps = batch.pt.designs, batch.pt.engine_maps
    if driver is None:
        drivers = [PassiveDriver(params=d, dt=batch.dt, engine_map=m) for d, m in zip(designs, maps, strict=True)]
    else:
        drivers = list(driver) if isinstance(driver, Sequence) else [driver]
    if len(drivers) != len(designs):
        raise ValueError(f"passive.drive: {len(drivers)} driver(s), expected one per design ({len(designs)})")
    for d in drivers:
        if d.dt != batch.dt:
            raise ValueError(f"passive.drive: driver.dt = {d.dt!r}, expected the batch's dt = {batch.dt!r}")
    records = np.concatenate([d.kernel() for d in drivers])
    if target is batch:
        batch.drive_whole(drive_kernel, (records,), mask)
    else:
        target.drive_whole(drive_kernel, (records,))
