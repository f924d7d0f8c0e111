"""The passive driver's policy, compiled: one definition for ``PassiveDriver`` and the whole-drive kernel.

See :mod:`hmv_gym.baselines` for what the policy does and why.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from hmv_gym.envs.spec import GRADE_SCALE, SPEED_SCALE_M_S, Obs
from hmv_gym.physics.base import Kernel
from hmv_gym.physics.numerics import jit, locate
from hmv_gym.units import GRAVITY_M_S2

DRIVER_DTYPE = np.dtype(
    [
        (name, np.float64)
        for name in (
            # the driver's tunables (fields of hmv_gym.baselines.PassiveDriver)
            "dt", "torque_efficiency", "mass_factor", "lookahead_s", "integral_gain", "integral_limit",
            "launch_opening",
            # what it knows of the car
            "mass_kg", "coast_a_n", "coast_b_n_s_m", "coast_c_n_s2_m2", "wheel_radius_m", "overall_ratio",
            "max_engine_speed_rad_s", "shut_speed_m_s",
        )
    ]
)  # fmt: skip
"""The compiled passive driver's parameters (:meth:`hmv_gym.baselines.PassiveDriver.kernel` fills it)."""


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
    return np.float32(2.0 * throttle - 1.0), np.float32(2.0 * valve - 1.0), integral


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
