"""PlanTracker: the non-causal policy that drives an oracle plan through HMVariator-v0 (:mod:`hmv_gym.oracle`)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from hmv_gym.envs.contract import SPEED_SCALE_M_S, Obs, control_to_action
from hmv_gym.envs.rules import EpisodeParams, band_limits
from hmv_gym.physics.engine import load_engine_map
from hmv_gym.physics.params import PowertrainParams
from hmv_gym.policies.passive import PassiveDriver
from hmv_gym.traces import Cycle


class PlanTracker:
    """A non-causal policy for HMVariator-v0 that follows an oracle plan (speed, coupling, engine torque).

    Feedforward: the engine torque the plan costed for the current step, as a throttle at the engine's
    speed now; feedback: a PI on the plan's speed. Throttle shut where the plan coasts; valve 17 as the
    passive driver sets it (open at standstill, its launch ramp, shut above 22 km/h).
    """

    def __init__(self, plan: Any, params: PowertrainParams, dt: float = 0.1, gain: float = 0.6,
                 integral_gain: float = 0.3, lead_s: float = 0.6, catch_up_m_s: float = 0.25,
                 cycle: Cycle | None = None, episode: EpisodeParams | None = None,
                 band_guard_kmh: float = 0.3) -> None:  # fmt: skip
        """Bind the plan (an :class:`~hmv_gym.oracle.OracleResult` with its engine points) and the engine's curves.

        With ``cycle``, the tracker also knows the band's lower edge: within ``band_guard_kmh`` of it, or
        below, it drives at full throttle, which the gate does not count as outside (on US06 the plan's
        torque alone left the car behind the band at part throttle in its hardest launches: 36.6 s).
        """
        if plan.engine_rad_s is None or plan.engine_torque_nm is None:
            raise ValueError("PlanTracker: the plan has no engine points; make it with oracle.solve")
        self.plan = plan
        self.w_plan_rad_s: np.ndarray = plan.engine_rad_s
        self.t_plan_nm: np.ndarray = plan.engine_torque_nm
        self.dt = dt
        self.gain = gain
        self.integral_gain = integral_gain
        self.lead_s = lead_s
        # Launch: the valve's speed correction per unit of relative speed error, the share of the plan's engine
        # speed below which it opens fully (before a stall), and the plan's torque alone on the throttle
        # (measured on the seven cycles: relief slip 1.85 -> 0.25 MJ on FTP-75, every replay lower).
        self.slip_gain = 1.0
        self.stall_guard = 0.7
        self.launch_ff_only = True
        self.catch_up_m_s = catch_up_m_s
        self.driver = PassiveDriver(params=params, dt=dt)
        self.emap = load_engine_map(params.engine.fuel_map_csv, params.engine.curves_csv)
        self.w_max = params.engine.max_speed_rad_s
        self.k_ratio = params.variator.k
        self.r_over_i = params.vehicle.speed_per_output_rad_s
        v, h = params.variator, params.hydraulics
        self.a, self.dm, self.eps_p = v.a_m3_rad, v.dm_m3_rad, v.pump_torque_loss
        self.cda = h.valve17_discharge_coeff * h.valve17_area_m2
        self.rho = h.oil_density_kg_m3
        self.k = 0
        self.integral = 0.0
        self.band_lo: np.ndarray | None = None
        if cycle is not None:
            times = dt * np.arange(1, int(round(cycle.duration_s / dt)) + 2)  # the end of each step
            self.band_lo = band_limits(cycle, times, episode or EpisodeParams(), margin_kmh=band_guard_kmh)[0]

    def reset(self) -> None:
        """Back to the plan's start."""
        self.k = 0
        self.integral = 0.0
        self.driver.reset()

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        """The action at the current step."""
        t = self.k * self.dt
        self.k += 1
        p = self.plan
        step = min(int(t / p.grid.dt_s + 1e-9), p.coupled.size - 1)
        # Couple a little early (the idling engine needs time to reach the unit's speed), and drive
        # whenever a glide has fallen behind the plan.
        ahead = min(int((t + self.lead_s) / p.grid.dt_s + 1e-9), p.coupled.size - 1)
        o = np.array(obs, dtype=np.float32, copy=True)
        o[Obs.ref_speed_now] = np.interp(t, p.time_s, p.speed_mps) / SPEED_SCALE_M_S
        o[Obs.ref_speed_plus_1s] = np.interp(t + 1.0, p.time_s, p.speed_mps) / SPEED_SCALE_M_S
        action = self.driver(o)  # the passive valve law (and its throttle where the plan has no torque)
        v = float(obs[Obs.speed]) * SPEED_SCALE_M_S
        v_plan = float(np.interp(t + self.dt, p.time_s, p.speed_mps))
        behind = v < v_plan - self.catch_up_m_s
        if p.coupled[ahead] and not p.coupled[step]:
            step = ahead
        if not p.coupled[step] and not behind:
            action[0] = -1.0  # coast: throttle shut (fuel cut-off while the engine is above its threshold)
            self.integral = 0.0
            return action
        w1 = float(obs[Obs.engine_speed]) * self.w_max
        t_wot, t_mot = float(self.emap.wot(w1)), float(self.emap.motoring(w1))
        error = v_plan - v
        self.integral = float(np.clip(self.integral + self.integral_gain * error * self.dt, -0.3, 0.3))
        torque = float(self.t_plan_nm[step]) if p.coupled[step] else 0.0
        ff = (torque - t_mot) / (t_wot - t_mot)
        throttle = float(np.clip(ff + self.gain * error + self.integral, 0.0, 1.0))
        if error > 2.0 * self.catch_up_m_s:
            throttle = 1.0  # well behind the plan: catch up at full throttle (the gate's excuse, if it comes to that)
        action[0] = control_to_action(throttle)
        # Launch: where the plan runs the engine faster than the held carrier would (slip through valve 17),
        # valve 17 holds the engine at the plan's speed (open to let it rise, shut to pull it down).
        # The opening that passes the excess flow a w1 - Dm w8 at the plan's pressure, plus a correction.
        w_plan = float(self.w_plan_rad_s[step]) if p.coupled[step] else 0.0
        w8 = v / self.r_over_i
        if p.coupled[step] and w_plan > 1.05 * self.k_ratio * w8:
            pressure = max(torque / (self.a * (1.0 + self.eps_p)), 1.0e5)
            flow = self.a * w_plan - self.dm * w8
            opening = flow / (self.cda * math.sqrt(2.0 * pressure / self.rho))
            opening += self.slip_gain * (w_plan - w1) / w_plan
            if w1 < self.stall_guard * w_plan:
                opening = 1.0  # the engine is being pulled down: let it go before it stalls
            action[1] = control_to_action(float(np.clip(opening, 0.0, 1.0)))
            if self.launch_ff_only and error <= 2.0 * self.catch_up_m_s:
                # a launch on the plan: its torque, the valve holding the engine's speed (no PI to fight it)
                action[0] = control_to_action(float(np.clip(ff, 0.0, 1.0)))
        if self.band_lo is not None and v < self.band_lo[min(self.k - 1, self.band_lo.size - 1)]:
            action[0] = np.float32(1.0)  # at the band's lower edge: full throttle (what the gate excuses)
        return action
