"""The oracle: the least fuel any policy can reach on a cycle, by dynamic programming (docs/oracle.md).

Deterministic DP over the whole cycle on a reduced model of the same powertrain: backward, with the
cost-to-go interpolated between grid speeds where a decision lands off the grid (the method of Sundström &
Guzzella, "A generic dynamic programming Matlab function", IEEE CCA 2009), so that a coast follows the road
load exactly instead of the nearest grid speed; the plan is the forward rollout against that cost-to-go.

* **State** at each DP step: the car's speed on a grid (inside the trace band, or below it where the band
  is out of reach at full load, as the gate excuses), and whether the engine drives the car (coupled) or
  not (decoupled: valve 17 open or the unit overrunning; the engine idles).
* **Decision**: the next speed. It fixes the wheel force; a positive force needs the engine coupled, a
  force the road load and the brakes can give needs it decoupled: so the decision is the throttle and
  valve 17, and nothing more (the brakes are automatic).
* **The engine coupled** runs where the variator puts it: the unit's steady characteristic with the
  carrier held, computed by the physics core itself on the virtual bench (``physics/bench.py``): for an
  output torque and speed, the engine torque and the engine speed (``K w8`` plus the machines' leakage
  slip). Below the speed where that puts the engine under ``min_engine_rpm``, or where the engine's
  full-load torque is short of what is needed, the engine runs faster and the excess flow slips through
  valve 17 (the launch), at the same torque: the slip loss is in the fuel.
* **Decoupled**, the engine idles at its idle fuel; leaving the coupled state credits the fuel cut-off
  while the engine spins down from its speed to the cut-off threshold; coupling again charges the fuel
  that brings the engine's inertia from idle to its new speed, at the engine's best efficiency.
* The gate's rules: the band with its full-throttle excuse, no stall (the engine never below
  ``min_engine_rpm`` when coupled), no overspeed (never above the rev limit).

Where it simplifies it is optimistic: no variator drag on overrun, no relief or valve-17 slip while
coupling again, rev-matching at the engine's best efficiency, the viscous losses of a slipping pump
at the held speed's value, fuel-cut credit as if the coast lasted. It cannot be guaranteed optimistic in
two places: the bench's oil is at 60 °C (hotter oil leaks more and drags less), and a DP step averages the
engine's operating point over the step (the convergence study bounds that error).

**Replay**: :func:`replay` drives a plan's speed and coupling through HMVariator-v0 with a tracking
policy that knows the plan (non-causal), giving a realised fuel that passes the leaderboard's gate. The
replayed plan is a grid-only forward DP (every next speed a grid point) on a band narrowed by a margin,
with launches above ``replay_launch_rpm``: measured, its replays come out lower than the interpolated
plan's (UDDS 10.57 against 11.63 L/100 km).
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from hmv_gym import cycles as cycles_mod
from hmv_gym.envs.spec import EpisodeParams
from hmv_gym.physics.bench import load_sweep
from hmv_gym.physics.engine import EngineMap, load_engine_map
from hmv_gym.physics.numerics import CACHE_ROOT, cache_base, interp1, interp2, jit
from hmv_gym.physics.params import PowertrainParams, load_params
from hmv_gym.traces import Cycle
from hmv_gym.units import GASOLINE_LHV_J_KG, GRAVITY_M_S2, RPM_TO_RAD_S, fuel_l_per_100km

INF = 1.0e30


@dataclass(frozen=True)
class OracleGrid:
    """The DP's grids: speed step (m/s), time step (s) and the bench table's resolution."""

    dv_m_s: float = 0.025
    dt_s: float = 1.0
    below_band_m_s: float = 10.0  # how far below the band an excused (full-throttle) state may lie
    bench_speeds: int = 28  # engine speeds of the steady table, idle to rated
    bench_loads: int = 38  # output torques of the steady table, 0 to the relief limit
    min_engine_rpm: float = 600.0  # the lowest engine speed coupled (the map's first speed)
    replay_margin_kmh: float = 0.8  # the replayed plan keeps this far inside the band (the bound does not)
    replay_launch_rpm: float = 1200.0  # ... and launches with the engine at least this fast (a torque reserve)
    plan_dv_m_s: float = 0.05  # the replayed plan's speed step (a grid-only DP: its replays track best)

    def __post_init__(self) -> None:
        """Validate the grid."""
        for name in ("dv_m_s", "dt_s", "below_band_m_s", "min_engine_rpm"):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0.0):
                raise ValueError(f"OracleGrid.{name} = {value!r}: expected a finite number > 0")
        if not (0.005 <= self.dv_m_s <= 0.5):
            raise ValueError(f"OracleGrid.dv_m_s = {self.dv_m_s!r}: expected in [0.005, 0.5] m/s")
        if not (0.1 <= self.dt_s <= 2.0):
            raise ValueError(f"OracleGrid.dt_s = {self.dt_s!r}: expected in [0.1, 2] s")


# --- the steady characteristic, from the physics core ------------------------------------------


def steady_table(params: PowertrainParams, grid: OracleGrid, load_share: float = 0.97) -> dict[str, np.ndarray]:
    """The unit's steady operating points with the carrier held, on the virtual bench.

    For engine speeds ``w1`` (rows) and output torques ``t8`` (columns): the output speed ``w8`` and the
    engine torque ``t1``. Loads stop at ``load_share`` of the torque where relief valve 16 opens.
    """
    e, v, h = params.engine, params.variator, params.hydraulics
    limit = load_share * (1.0 - v.motor_torque_loss) * v.dm_m3_rad * h.relief_pressure_pa
    w1 = np.linspace(grid.min_engine_rpm * RPM_TO_RAD_S, e.max_speed_rad_s, grid.bench_speeds)
    t8 = np.linspace(0.0, limit, grid.bench_loads)
    w8 = np.empty((w1.size, t8.size))
    t1 = np.empty((w1.size, t8.size))
    for i, w in enumerate(w1):
        r = load_sweep(params, float(w), t8, settle_s=30.0)
        w8[i] = r["output_rad_s"]
        t1[i] = r["t1_nm"]
    # With the carrier held w8 rises with w1 at every load (leakage slip only); keep it monotonic for the inversion.
    w8 = np.maximum.accumulate(w8, axis=0)
    return {"w1": w1, "t8": t8, "w8": w8, "t1": t1}


@jit
def _engine_point(w8: float, t8: float, w1g: np.ndarray, t8g: np.ndarray, w8g: np.ndarray, t1g: np.ndarray,
                  curves: np.ndarray, w_max: float) -> tuple[float, float]:  # fmt: skip
    """Engine speed and torque that drive output torque ``t8`` at output speed ``w8``; (-1, -1) if impossible."""
    nt = t8g.shape[0]
    if t8 > t8g[nt - 1]:
        return -1.0, -1.0
    k = 0
    while k < nt - 2 and t8g[k + 1] < t8:
        k += 1
    f = (t8 - t8g[k]) / (t8g[k + 1] - t8g[k])
    w1a = interp1(w8g[:, k], w1g, w8)
    w1b = interp1(w8g[:, k + 1], w1g, w8)
    w1 = max((1.0 - f) * w1a + f * w1b, w1g[0])
    t1a = interp1(w1g, t1g[:, k], w1)
    t1b = interp1(w1g, t1g[:, k + 1], w1)
    t1 = (1.0 - f) * t1a + f * t1b
    # Launch: where full load is short at this speed, run faster and slip the excess flow through valve 17.
    while interp1(curves[0], curves[1], w1) < t1:
        w1 += 5.0
        if w1 > w_max:
            return -1.0, -1.0
    return w1, t1


@jit
def _interp_cost(vg: np.ndarray, cost: np.ndarray, v: float, e: int, lo: int, hi: int) -> float:
    """The cost-to-go at an off-grid speed ``v`` (linear between the two grid points; INF outside)."""
    dv = vg[1] - vg[0]
    x = v / dv
    i = int(math.floor(x))
    if i < lo or i > hi:
        return INF
    if i == hi or x - i < 1e-9:
        return cost[i, e]
    a, b = cost[i, e], cost[i + 1, e]
    if a >= INF or b >= INF:
        return INF
    f = x - i
    return (1.0 - f) * a + f * b


@jit
def _decide(k: int, v0: float, vg: np.ndarray, lo_idx: np.ndarray, hi_idx: np.ndarray,
            band_lo: np.ndarray, grade: np.ndarray, dt: float, car: np.ndarray, w1g: np.ndarray, t8g: np.ndarray,
            w8g: np.ndarray, t1g: np.ndarray, curves: np.ndarray, fuel: np.ndarray, cost_next: np.ndarray,
            out: np.ndarray) -> None:  # fmt: skip
    """The best step from speed ``v0`` at step ``k``, for the engine coupled (row 0 of ``out``) and not (row 1).

    ``out[e]`` = (this step's fuel plus the cost-to-go at the next state, INF if none is feasible; the next
    speed; the next state, 0 coupled or 1 decoupled; the engine's speed and torque if it drives).
    """
    m_dec, m_cpl, ca, cb, cc, ri, eta_fd, mass = car[0], car[1], car[2], car[3], car[4], car[5], car[6], car[7]
    idle_fuel, w_idle, w_cut, j1, eta_best, decel, w_max = car[8], car[9], car[10], car[11], car[12], car[13], car[14]
    k_ratio, heat_weight = car[15], car[16]
    g_force = mass * GRAVITY_M_S2 * math.sin(math.atan(grade[k]))
    lo, hi = lo_idx[k + 1], hi_idx[k + 1]
    band = band_lo[k + 1]
    for e in range(2):
        out[e, 0] = INF
    # Coasting: fuel at idle (less the cut-off credit when the engine leaves the wheels); the car slows by
    # the road load alone (the natural coast, off the grid) or, with the brakes, to any lower grid speed.
    credit = idle_fuel * max(max(k_ratio * v0 / ri, w_idle) - w_cut, 0.0) / decel
    road0 = (ca if v0 > 0.05 else 0.0) + cb * v0 + cc * v0 * v0 + g_force
    v_coast = v0 - road0 / m_dec * dt
    if road0 <= 0.0 and v0 <= 0.05:
        v_coast = v0  # at rest on the flat or downhill the brakes hold the car
    v_coast = max(v_coast, 0.0)
    if v_coast >= band - 1e-9:
        base = idle_fuel * dt + _interp_cost(vg, cost_next, v_coast, 1, lo, hi)
        for e in range(2):
            total = base - (credit if e == 0 else 0.0)
            if total < out[e, 0]:
                out[e, 0], out[e, 1], out[e, 2], out[e, 3], out[e, 4] = total, v_coast, 1.0, 0.0, 0.0
    for j in range(lo, hi + 1):
        v1 = vg[j]
        if v1 >= v_coast or v1 < band - 1e-9:
            continue
        base = idle_fuel * dt + cost_next[j, 1]
        for e in range(2):
            total = base - (credit if e == 0 else 0.0)
            if total < out[e, 0]:
                out[e, 0], out[e, 1], out[e, 2], out[e, 3], out[e, 4] = total, v1, 1.0, 0.0, 0.0
    # Driving: any grid speed above the natural coast; below the band only at full load, as fast as it can.
    jmax = -1
    for j in range(hi, lo - 1, -1):
        v1 = vg[j]
        if v1 <= v_coast:
            break
        if jmax >= 0 and v1 < band - 1e-9 and j < jmax - 1:
            break
        vm = 0.5 * (v0 + v1)
        road = (ca if vm > 0.05 else 0.0) + cb * vm + cc * vm * vm + g_force
        force = m_cpl * (v1 - v0) / dt + road
        if force <= 0.0 or vm <= 0.0 or cost_next[j, 0] >= INF:
            if jmax < 0 and force > 0.0 and vm > 0.0:
                w1, _ = _engine_point(vm / ri, force * ri / eta_fd, w1g, t8g, w8g, t1g, curves, w_max)
                if w1 >= 0.0:
                    jmax = j
            continue
        w1, t1 = _engine_point(vm / ri, force * ri / eta_fd, w1g, t8g, w8g, t1g, curves, w_max)
        if w1 < 0.0:
            continue
        if jmax < 0:
            jmax = j
        if v1 < band - 1e-9 and j < jmax - 1:
            continue
        base = max(interp2(fuel[1:, 0], fuel[0, 1:], fuel[1:, 1:], w1, t1), 0.0) * dt
        base += heat_weight * max(t1 * w1 - force * vm, 0.0) * dt + cost_next[j, 0]
        rev = max(0.5 * j1 * (w1 * w1 - w_idle * w_idle), 0.0) / (eta_best * GASOLINE_LHV_J_KG)
        for e in range(2):
            total = base + (rev if e == 1 else 0.0)
            if total < out[e, 0]:
                out[e, 0], out[e, 1], out[e, 2], out[e, 3], out[e, 4] = total, v1, 0.0, w1, t1


@jit
def _backward(vg: np.ndarray, lo_idx: np.ndarray, hi_idx: np.ndarray, band_lo: np.ndarray, grade: np.ndarray,
              dt: float, car: np.ndarray, w1g: np.ndarray, t8g: np.ndarray, w8g: np.ndarray, t1g: np.ndarray,
              curves: np.ndarray, fuel: np.ndarray, cost: np.ndarray) -> None:  # fmt: skip
    """Backward DP: ``cost[k, i, e]``, the least fuel from grid speed ``i`` in state ``e`` at step ``k`` to the end."""
    n = lo_idx.shape[0]
    cost[:, :, :] = INF
    cost[n - 1, lo_idx[n - 1] : hi_idx[n - 1] + 1, :] = 0.0
    out = np.empty((2, 5))
    for k in range(n - 2, -1, -1):
        for i in range(lo_idx[k], hi_idx[k] + 1):
            _decide(k, vg[i], vg, lo_idx, hi_idx, band_lo, grade, dt, car, w1g, t8g, w8g, t1g, curves, fuel,
                    cost[k + 1], out)  # fmt: skip
            cost[k, i, 0] = out[0, 0]
            cost[k, i, 1] = out[1, 0]


@jit
def _rollout(v_start: float, vg: np.ndarray, lo_idx: np.ndarray, hi_idx: np.ndarray, band_lo: np.ndarray,
             grade: np.ndarray, dt: float, car: np.ndarray, w1g: np.ndarray, t8g: np.ndarray, w8g: np.ndarray,
             t1g: np.ndarray, curves: np.ndarray, fuel: np.ndarray, cost: np.ndarray, speeds: np.ndarray,
             coupled: np.ndarray, w1_out: np.ndarray, t1_out: np.ndarray) -> bool:  # fmt: skip
    """The plan from the start, each step the best decision against the interpolated cost-to-go; False if stuck."""
    n = lo_idx.shape[0]
    v, e = v_start, 1
    speeds[0] = v
    out = np.empty((2, 5))
    for k in range(n - 1):
        _decide(k, v, vg, lo_idx, hi_idx, band_lo, grade, dt, car, w1g, t8g, w8g, t1g, curves, fuel, cost[k + 1],
                out)  # fmt: skip
        if out[e, 0] >= INF:
            return False
        nxt = out[e, 1]
        e1 = int(out[e, 2])
        coupled[k] = e1 == 0
        w1_out[k], t1_out[k] = out[e, 3], out[e, 4]
        v, e = nxt, e1
        speeds[k + 1] = v
    return True


@jit
def _forward_grid_dp(vg: np.ndarray, lo_idx: np.ndarray, hi_idx: np.ndarray, band_lo: np.ndarray, grade: np.ndarray,
        dt: float, car: np.ndarray, w1g: np.ndarray, t8g: np.ndarray, w8g: np.ndarray, t1g: np.ndarray,
        curves: np.ndarray, fuel: np.ndarray, prev: np.ndarray, cost_out: np.ndarray) -> None:  # fmt: skip
    """Forward DP over the steps; ``prev[k, j, e']`` = predecessor ``i * 2 + e``; ``cost_out`` the final costs.

    ``car``: mass_eff_decoupled, mass_eff_coupled, A, B, C, r/i_fd, final-drive efficiency, mass,
    idle fuel (kg/s), idle speed, cut-off speed, engine inertia, best efficiency, spin-down decel, w_max, K,
    the price of the transmission's heat in kg of fuel per J (zero for the bound).
    """
    m_dec, m_cpl, ca, cb, cc, ri, eta_fd, mass = car[0], car[1], car[2], car[3], car[4], car[5], car[6], car[7]
    idle_fuel, w_idle, w_cut, j1, eta_best, decel, w_max = car[8], car[9], car[10], car[11], car[12], car[13], car[14]
    k_ratio, heat_weight = car[15], car[16]
    n_steps = lo_idx.shape[0] - 1
    nv = vg.shape[0]
    cost = np.full((nv, 2), INF)
    cost[lo_idx[0], 1] = 0.0  # start: the first point, engine decoupled (idling, valve 17 open)
    for k in range(n_steps):
        new = np.full((nv, 2), INF)
        g_force = mass * GRAVITY_M_S2 * math.sin(math.atan(grade[k]))
        for i in range(lo_idx[k], hi_idx[k] + 1):
            if cost[i, 0] >= INF and cost[i, 1] >= INF:
                continue
            v0 = vg[i]
            # The fastest next speed at full load: the gate excuses being below the band only there.
            jmax = lo_idx[k + 1] - 1
            for j in range(hi_idx[k + 1], lo_idx[k + 1] - 1, -1):
                vm = 0.5 * (v0 + vg[j])
                if vm <= 0.0:
                    break
                road = (ca if vm > 0.05 else 0.0) + cb * vm + cc * vm * vm + g_force
                force = m_cpl * (vg[j] - v0) / dt + road
                if force <= 0.0 or _engine_point(vm / ri, force * ri / eta_fd, w1g, t8g, w8g, t1g, curves,
                                                 w_max)[0] >= 0.0:  # fmt: skip
                    jmax = j
                    break
            for e in range(2):
                c0 = cost[i, e]
                if c0 >= INF:
                    continue
                for j in range(lo_idx[k + 1], hi_idx[k + 1] + 1):
                    v1 = vg[j]
                    vm = 0.5 * (v0 + v1)
                    acc = (v1 - v0) / dt
                    road = (ca if vm > 0.05 else 0.0) + cb * vm + cc * vm * vm + g_force
                    # decoupled: the road and the brakes must do it
                    if m_dec * acc + road <= 0.0:
                        if v1 < band_lo[k + 1] - 1e-9:
                            continue  # coasting below the band is never excused
                        step = idle_fuel * dt
                        if e == 0:  # the engine leaves the wheels: fuel cut while it spins down to the threshold
                            w_prev = max(k_ratio * v0 / ri, w_idle)
                            step -= idle_fuel * max(w_prev - w_cut, 0.0) / decel
                        if c0 + step < new[j, 1]:
                            new[j, 1] = c0 + step
                            prev[k, j, 1] = i * 2 + e
                        continue
                    # coupled: the engine drives
                    force = m_cpl * acc + road
                    if vm <= 0.0:
                        continue
                    w8 = vm / ri
                    t8 = force * ri / eta_fd
                    w1, t1 = _engine_point(w8, t8, w1g, t8g, w8g, t1g, curves, w_max)
                    if w1 < 0.0:
                        continue
                    if v1 < band_lo[k + 1] - 1e-9 and j < jmax - 1:
                        continue  # below the band only at full load, as fast as the car can (the gate's excuse)
                    step = max(interp2(fuel[1:, 0], fuel[0, 1:], fuel[1:, 1:], w1, t1), 0.0) * dt
                    step += heat_weight * max(t1 * w1 - force * vm, 0.0) * dt  # the plan's oil-heat price
                    if e == 1:  # coupling again: bring the engine's inertia from idle to w1
                        step += max(0.5 * j1 * (w1 * w1 - w_idle * w_idle), 0.0) / (eta_best * GASOLINE_LHV_J_KG)
                    if c0 + step < new[j, 0]:
                        new[j, 0] = c0 + step
                        prev[k, j, 0] = i * 2 + e
        cost = new
    cost_out[:, :] = cost


@jit
def _plan_points(speeds: np.ndarray, coupled: np.ndarray, grade: np.ndarray, dt: float, car: np.ndarray,
                 w1g: np.ndarray, t8g: np.ndarray, w8g: np.ndarray, t1g: np.ndarray, curves: np.ndarray,
                 w1_out: np.ndarray, t1_out: np.ndarray) -> None:  # fmt: skip
    """The engine's speed and torque over each coupled step of a plan (as the DP costed them)."""
    m_cpl, ca, cb, cc, ri, eta_fd, mass, w_max = car[1], car[2], car[3], car[4], car[5], car[6], car[7], car[14]
    for k in range(speeds.shape[0] - 1):
        if not coupled[k]:
            continue
        v0, v1 = speeds[k], speeds[k + 1]
        vm = 0.5 * (v0 + v1)
        road = (ca if vm > 0.05 else 0.0) + cb * vm + cc * vm * vm + mass * GRAVITY_M_S2 * math.sin(math.atan(grade[k]))
        force = m_cpl * (v1 - v0) / dt + road
        w1, t1 = _engine_point(vm / ri, force * ri / eta_fd, w1g, t8g, w8g, t1g, curves, w_max)
        w1_out[k], t1_out[k] = w1, t1


def _grid_plan(args: tuple[Any, ...], n: int, vg: np.ndarray, grade: np.ndarray, dt: float, car: np.ndarray,
               table: dict[str, np.ndarray], curves: np.ndarray, speeds: np.ndarray, coupled: np.ndarray,
               w1: np.ndarray, t1: np.ndarray) -> float:  # fmt: skip
    """The forward DP on the grid alone (every next speed a grid point); fills the plan, returns its fuel."""
    prev = np.zeros((n - 1, vg.size, 2), dtype=np.int64)
    final = np.empty((vg.size, 2))
    forward: Any = _forward_grid_dp  # a compiled kernel: its arguments are the tuple ``args`` plus two outputs
    forward(*args, prev, final)
    j, m = (int(x) for x in np.unravel_index(int(np.argmin(final)), final.shape))
    fuel_kg = float(final[j, m])
    if fuel_kg >= INF:
        return INF
    cpl = np.zeros(n, dtype=bool)
    speeds[-1], cpl[-1] = vg[j], m == 0
    for k in range(n - 2, -1, -1):
        j, m = divmod(int(prev[k, j, m]), 2)
        speeds[k], cpl[k] = vg[j], m == 0
    coupled[:] = np.append(cpl[1:], False)  # cpl[k] says how step k-1 -> k was driven
    _plan_points(speeds, coupled, grade, dt, car, table["w1"], table["t8"], table["w8"], table["t1"], curves, w1, t1)
    return fuel_kg


@dataclass
class OracleResult:
    """The DP's plan and bound, and (after :func:`replay`) the replay's summary."""

    cycle: str
    bound_fuel_g: float
    distance_m: float
    time_s: np.ndarray
    speed_mps: np.ndarray
    coupled: np.ndarray
    grid: OracleGrid
    run_time_s: float
    engine_rad_s: np.ndarray | None = None  # the engine's speed and torque over each step (coupled steps)
    engine_torque_nm: np.ndarray | None = None
    replay: dict[str, Any] | None = None

    @property
    def bound_fuel_l_per_100km(self) -> float:
        """The bound per distance (the plan's distance)."""
        return fuel_l_per_100km(self.bound_fuel_g / 1e3, self.distance_m)

    def to_json(self) -> dict[str, Any]:
        """The JSON ``hmv-gym oracle --json`` writes."""
        return {
            "cycle": self.cycle,
            "bound_fuel_g": self.bound_fuel_g,
            "bound_fuel_l_per_100km": self.bound_fuel_l_per_100km,
            "plan_distance_km": self.distance_m / 1e3,
            "replay": self.replay,
            "grid": dataclasses.asdict(self.grid),
            "run_time_s": self.run_time_s,
            "plan": {
                "time_s": self.time_s.tolist(),
                "speed_mps": self.speed_mps.tolist(),
                "coupled": self.coupled.astype(int).tolist(),
                "engine_rpm": (np.asarray(self.engine_rad_s) * 30.0 / math.pi).tolist(),
                "engine_torque_nm": np.asarray(self.engine_torque_nm).tolist(),
            },  # fmt: skip
        }


def _band(cycle: Cycle, times: np.ndarray, ep: EpisodeParams, margin_kmh: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Lowest and highest speed the band allows at each time (m/s), ``margin_kmh`` inside its edges."""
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


def solve(
    cycle: str | Cycle,
    config: Any = None,
    grid: OracleGrid | None = None,
    episode: EpisodeParams | None = None,
    progress: Callable[[float], None] | None = None,
    margin_kmh: float = 0.0,
    min_engine_rpm: float | None = None,
    heat_weight: float = 0.0,
    load_share: float = 0.97,
    interpolate: bool = True,
) -> OracleResult:
    """The DP's optimal plan and its fuel on ``cycle``: the bound with ``margin_kmh = 0``.

    With a margin the plan keeps that far inside the band, and ``min_engine_rpm`` (default the grid's)
    can hold the coupled engine at its idle speed: the plan :func:`replay` drives.
    """
    start = time.perf_counter()
    grid = grid or OracleGrid()
    params = load_params(config)
    if params.drivetrain != "variator":
        raise ValueError(f"oracle: drivetrain = {params.drivetrain!r}: the oracle is the variator's (HMVariator-v0)")
    ep = episode or EpisodeParams()
    cyc = cycles_mod.load(cycle)
    emap: EngineMap = load_engine_map(params.engine.fuel_map_csv, params.engine.curves_csv)
    curves, fuel = emap.tables()
    if min_engine_rpm is not None:
        grid = dataclasses.replace(grid, min_engine_rpm=min_engine_rpm)
    table = steady_table(params, grid, load_share)
    if progress:
        progress(0.2)
    times = np.arange(0.0, cyc.duration_s + 1e-9, grid.dt_s)
    lo, hi = _band(cyc, times, ep, margin_kmh)
    vg = np.arange(0.0, hi.max() + grid.dv_m_s, grid.dv_m_s)
    lo_idx = np.clip(np.floor((lo - grid.below_band_m_s) / grid.dv_m_s), 0, vg.size - 1).astype(np.int64)
    hi_idx = np.clip(np.floor(hi / grid.dv_m_s + 1e-9), 0, vg.size - 1).astype(np.int64)
    start_i = int(round(cyc.speed_mps[0] / grid.dv_m_s))
    lo_idx[0] = hi_idx[0] = start_i
    grade = np.interp(times[:-1] + 0.5 * grid.dt_s, cyc.time_s, cyc.grade)
    e, v, vh = params.engine, params.variator, params.vehicle
    ri = vh.speed_per_output_rad_s
    wheel = vh.wheel_inertia_kg_m2 / vh.wheel_radius_m**2
    out_inertia = v.output_inertia_kg_m2 / ri**2
    engine_inertia = e.inertia_kg_m2 * (v.k / ri) ** 2
    w_idle = e.idle_speed_rad_s
    speeds, torques = np.meshgrid(emap.map_speed_rad_s, emap.map_torque_nm[emap.map_torque_nm > 0])
    best = 3.6e9 / (float(np.min(emap.bsfc_g_kwh(speeds, torques))) * GASOLINE_LHV_J_KG)  # best efficiency
    motoring = -float(emap.motoring(w_idle))
    car = np.array([
        vh.mass_kg + wheel + out_inertia, vh.mass_kg + wheel + out_inertia + engine_inertia,
        vh.coast_a_n, vh.coast_b_n_s_m, vh.coast_c_n_s2_m2, ri, vh.final_drive_efficiency, vh.mass_kg,
        float(emap.fuel_rate(w_idle, 0.0)), w_idle, w_idle + e.cutoff_margin_rad_s, e.inertia_kg_m2, best,
        motoring / e.inertia_kg_m2, e.max_speed_rad_s, v.k, heat_weight,
    ])  # fmt: skip
    n = times.size
    args = (vg, lo_idx, hi_idx, lo, grade, grid.dt_s, car, table["w1"], table["t8"], table["w8"], table["t1"],
            curves, fuel)  # fmt: skip
    speeds, step_coupled = np.empty(n), np.zeros(n, dtype=bool)
    w1, t1 = np.zeros(n), np.zeros(n)
    if interpolate:
        cost = np.empty((n, vg.size, 2))
        _backward(*args, cost)
        bound_kg = float(cost[0, start_i, 1])
        if bound_kg < INF and not _rollout(float(vg[start_i]), *args, cost, speeds, step_coupled, w1, t1):
            bound_kg = INF  # (the rollout found no feasible step where the cost-to-go said there was one)
    else:
        bound_kg = _grid_plan(args, n, vg, grade, grid.dt_s, car, table, curves, speeds, step_coupled, w1, t1)
    if progress:
        progress(0.9)
    if bound_kg >= INF:
        raise ValueError(f"oracle: no feasible plan on {cyc.name!r} with this grid")
    distance = float(np.sum(0.5 * (speeds[1:] + speeds[:-1]) * grid.dt_s))
    return OracleResult(cyc.name, bound_kg * 1e3, distance, times, speeds, step_coupled, grid,
                        time.perf_counter() - start, engine_rad_s=w1, engine_torque_nm=t1)  # fmt: skip


# --- replay -------------------------------------------------------------------------------------


class PlanTracker:
    """A non-causal policy for HMVariator-v0 that follows an oracle plan (speed, coupling, engine torque).

    Feedforward: the engine torque the plan costed for the current step, as a throttle at the engine's
    speed now; feedback: a PI on the plan's speed. Throttle shut where the plan coasts; valve 17 as the
    passive driver sets it (open at standstill, its launch ramp, shut above 22 km/h).
    """

    def __init__(self, plan: OracleResult, params: PowertrainParams, dt: float = 0.1, gain: float = 0.6,
                 integral_gain: float = 0.3, lead_s: float = 0.6, catch_up_m_s: float = 0.25,
                 cycle: Cycle | None = None, episode: EpisodeParams | None = None,
                 band_guard_kmh: float = 0.3) -> None:  # fmt: skip
        """Bind the plan and the engine's curves.

        With ``cycle``, the tracker also knows the band's lower edge: within ``band_guard_kmh`` of it, or
        below, it drives at full throttle, which the gate does not count as outside (on US06 the plan's
        torque alone left the car behind the band at part throttle in its hardest launches: 36.6 s).
        """
        from hmv_gym.policies.passive import PassiveDriver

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
            self.band_lo = _band(cycle, times, episode or EpisodeParams(), margin_kmh=band_guard_kmh)[0]

    def reset(self) -> None:
        """Back to the plan's start."""
        self.k = 0
        self.integral = 0.0
        self.driver.reset()

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        """The action at the current step."""
        from hmv_gym.envs.spec import SPEED_SCALE_M_S, Obs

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
        action[0] = np.float32(2.0 * throttle - 1.0)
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
            action[1] = np.float32(2.0 * float(np.clip(opening, 0.0, 1.0)) - 1.0)
            if self.launch_ff_only and error <= 2.0 * self.catch_up_m_s:
                # a launch on the plan: its torque, the valve holding the engine's speed (no PI to fight it)
                action[0] = np.float32(2.0 * float(np.clip(ff, 0.0, 1.0)) - 1.0)
        if self.band_lo is not None and v < self.band_lo[min(self.k - 1, self.band_lo.size - 1)]:
            action[0] = np.float32(1.0)  # at the band's lower edge: full throttle (what the gate excuses)
        return action


def replay(result: OracleResult, cycle: str | Cycle, config: Any = None) -> dict[str, Any]:
    """Drive the plan through HMVariator-v0 with :class:`PlanTracker`; the episode summary (as ``simulate``)."""
    import gymnasium as gym

    import hmv_gym  # noqa: F401
    from hmv_gym.protocol.evaluation import run_episode

    params = load_params(config)
    cyc = cycles_mod.load(cycle)
    env: Any = gym.make("HMVariator-v0", cycle=cyc, config=params).unwrapped
    summary = run_episode(env, PlanTracker(result, params, cycle=cyc, episode=env.batch.episode_params)).summary
    result.replay = summary
    return summary


# --- cache and the command --------------------------------------------------------------------


def cache_key(cycle: Cycle, params: PowertrainParams, grid: OracleGrid, ep: EpisodeParams) -> str:
    """A digest of the cycle's points, the parameters, the grid, the episode rules and the code version."""
    digest = hashlib.sha256()
    digest.update(np.ascontiguousarray(np.stack([cycle.time_s, cycle.speed_mps, cycle.grade])).tobytes())
    payload = {"params": params.to_dict(), "grid": dataclasses.asdict(grid), "ep": dataclasses.asdict(ep),
               "code": CACHE_ROOT.name}  # fmt: skip
    digest.update(json.dumps(payload, sort_keys=True, default=str).encode())
    return digest.hexdigest()[:20]


def cache_dir() -> Path:
    """Where oracle results are kept: ``oracle`` in the package's cache folder."""
    return cache_base() / "oracle"


def oracle(
    cycle: str | Cycle,
    config: Any = None,
    grid: OracleGrid | None = None,
    *,
    use_cache: bool = True,
    progress: Callable[[float], None] | None = None,
) -> dict[str, Any]:
    """Bound, plan and replay of ``cycle`` as the JSON of ``hmv-gym oracle``; cached by cycle, config, code."""
    started = time.perf_counter()
    grid = grid or OracleGrid()
    params = load_params(config)
    cyc = cycles_mod.load(cycle)
    ep = EpisodeParams()
    path = cache_dir() / f"{cyc.name}-{cache_key(cyc, params, grid, ep)}.json"
    if use_cache and path.exists():
        if progress:
            progress(1.0)
        return json.loads(path.read_text())
    result = solve(cyc, params, grid, ep, progress=progress)
    # The plan replayed: inside the band by a margin, launching with a torque reserve; if its replay
    # overheats the oil (the DP has no oil state), its heat is priced and its pressure capped, more each time.
    price = 1.0 / (0.3 * GASOLINE_LHV_J_KG)  # a joule of heat at the price of a joule of work at 30 %
    from hmv_gym.protocol.gate import feasible

    plan_grid = dataclasses.replace(grid, dv_m_s=grid.plan_dv_m_s)
    tries = []
    for heat_weight, load_share in ((0.0, 0.97), (price, 0.97), (price, 0.9), (3.0 * price, 0.9), (3.0 * price, 0.8)):
        plan = solve(cyc, params, plan_grid, ep, margin_kmh=grid.replay_margin_kmh,
                     min_engine_rpm=grid.replay_launch_rpm, heat_weight=heat_weight, load_share=load_share,
                     interpolate=False)  # fmt: skip
        valid = feasible(replay(plan, cyc, params))[0]
        tries.append({"heat_weight_kg_j": heat_weight, "load_share": load_share, "valid": valid})
        if valid:
            break
    data = result.to_json()
    data["replay"] = plan.replay
    data["replay_plan_fuel_g"] = plan.bound_fuel_g
    data["plan"] = plan.to_json()["plan"]
    data["run_time_s"] = time.perf_counter() - started
    data["replay_tries"] = tries
    data["replay"] = json.loads(json.dumps(data["replay"], default=_json))
    if progress:
        progress(1.0)
    if use_cache:
        from hmv_gym.fileio import write_atomic

        path.parent.mkdir(parents=True, exist_ok=True)
        write_atomic(path, json.dumps(data) + "\n")
    return data


def _json(value: Any) -> Any:
    if isinstance(value, (np.floating, np.integer)):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    raise TypeError(f"not JSON: {type(value).__name__}")


def plan_from_json(data: dict[str, Any]) -> OracleResult:
    """The replayed plan of an :func:`oracle` result, as an :class:`OracleResult` (to drive it again)."""
    p = data["plan"]
    grid = OracleGrid(**data["grid"])
    return OracleResult(
        data["cycle"], float(data.get("replay_plan_fuel_g", data["bound_fuel_g"])), 0.0, np.asarray(p["time_s"]),
        np.asarray(p["speed_mps"]), np.asarray(p["coupled"], dtype=bool), grid, 0.0,
        engine_rad_s=np.asarray(p["engine_rpm"]) * RPM_TO_RAD_S, engine_torque_nm=np.asarray(p["engine_torque_nm"]),
    )  # fmt: skip


def recorded_drives(data: dict[str, Any], cycle: str | Cycle, config: Any = None) -> dict[str, dict[str, np.ndarray]]:
    """The replay and the passive drive of ``cycle``, recorded step by step (for figures)."""
    import gymnasium as gym

    import hmv_gym  # noqa: F401
    from hmv_gym.policies.passive import PassiveDriver
    from hmv_gym.protocol.evaluation import run_episode

    params = load_params(config)
    cyc = cycles_mod.load(cycle)
    env: Any = gym.make("HMVariator-v0", cycle=cyc, config=params).unwrapped
    tracker = PlanTracker(plan_from_json(data), params, cycle=cyc, episode=env.batch.episode_params)
    replayed = run_episode(env, tracker, record=True).trace
    env = gym.make("HMVariator-v0", cycle=cyc, config=params).unwrapped
    passive = run_episode(env, PassiveDriver.for_env(env), record=True).trace
    return {"oracle replay": replayed, "passive": passive}
