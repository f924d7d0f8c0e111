"""The oracle's dynamic programme: the unit's steady table on the virtual bench, the DP and its plan.

See :mod:`hmv_gym.oracle` for the method, what it simplifies and where it is optimistic. The DP's
kernels take four records: :class:`Stages` (the grid and the band over the steps), :class:`Car` (the
reduced car), :class:`Bench` (the steady table and the engine's tables) and :class:`Plan` (the plan
being filled).
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from hmv_gym import cycles as cycles_mod
from hmv_gym.envs.rules import EpisodeParams, band_limits
from hmv_gym.metrics import EFFECTIVE_MASS_FACTOR
from hmv_gym.physics.bench import load_sweep
from hmv_gym.physics.engine import EngineMap, load_engine_map
from hmv_gym.physics.numerics import interp1, interp2, jit
from hmv_gym.physics.params import PowertrainParams, load_params
from hmv_gym.traces import Cycle
from hmv_gym.units import GASOLINE_LHV_J_KG, GRAVITY_M_S2, RPM_TO_RAD_S, fuel_l_per_100km

INF = 1.0e30


class Car(NamedTuple):
    """The reduced car the DP drives (:func:`solve` fills it from the parameters and the engine map).

    Effective masses with the engine decoupled and coupled (kg), the coast-down coefficients, the car's
    speed per output speed ``r_over_i`` (m per rad), the final drive's efficiency, the mass; the idle
    fuel (kg/s), idle and fuel cut-off speeds, the engine's inertia, its best efficiency and its
    spin-down deceleration on overrun, the fuel cut-off's delay (s) and the car's speed above which it
    acts (m/s); its maximum speed, the held ratio K, and the price of the transmission's heat in kg of
    fuel per J (zero for the bound).
    """

    m_dec: float
    m_cpl: float
    coast_a: float
    coast_b: float
    coast_c: float
    r_over_i: float
    eta_fd: float
    mass: float
    idle_fuel: float
    w_idle: float
    w_cut: float
    j1: float
    eta_best: float
    decel: float
    cut_delay: float
    cut_min_speed: float
    w_max: float
    k: float
    heat_weight: float


class Stages(NamedTuple):
    """The DP's stages: the speed grid, each step's bounds on it, the band's lower edge, the grade, the trace.

    ``vg`` the speed grid (m/s); ``lo_idx``, ``hi_idx`` each step's lowest and highest grid index;
    ``band_lo`` the band's lower edge (m/s) and ``grade`` the grade at each step; ``trace`` the trace's
    speed at each step (m/s); ``dt`` the step (s).
    """

    vg: np.ndarray
    lo_idx: np.ndarray
    hi_idx: np.ndarray
    band_lo: np.ndarray
    grade: np.ndarray
    trace: np.ndarray
    dt: float


class Prices(NamedTuple):
    """Lagrange prices on the drive-quality sums of a plan (kg of fuel per unit; all zero: the fuel alone).

    A step from ``v0`` to ``v1`` adds, on J2951's terms at the DP's step (:func:`_quantities`), its
    distance ``d``, positive inertial work ``iw``, cycle energy ``ce`` and squared speed error ``se``.
    ``energy`` prices ``d / d_t - ce / ce_t`` (driving less energy per distance than the trace: EER < 0
    to first order); ``inertia`` prices ``iw`` (IWR; negative, a credit, for IWR's lower limit);
    ``error`` prices ``se`` (RMSSE). ``me`` is J2951's effective mass, ``ce_t`` and ``d_t`` the trace's
    cycle energy (J) and distance (m) on the same terms.
    """

    energy: float
    inertia: float
    error: float
    me: float
    ce_t: float
    d_t: float


NO_PRICES = Prices(0.0, 0.0, 0.0, 1.0, 1.0, 1.0)


class Bench(NamedTuple):
    """The unit's steady table and the engine's tables, as the DP reads them.

    :func:`steady_table`'s ``w1`` rows, ``t8`` columns, ``w8`` and ``t1`` on the grid; the engine's
    ``curves`` and ``fuel`` (:meth:`~hmv_gym.physics.engine.EngineMap.tables`).
    """

    w1: np.ndarray
    t8: np.ndarray
    w8: np.ndarray
    t1: np.ndarray
    curves: np.ndarray
    fuel: np.ndarray


class Plan(NamedTuple):
    """A plan being filled: speeds, coupling, the engine's point over each coupled step, each step's fuel.

    ``speeds`` at each step's start; ``coupled``, whether each step drives with the engine coupled;
    ``w1``, ``t1``: the engine's speed and torque over each coupled step; ``fuel`` each step's fuel (kg,
    the cut-off's credit and the coupling's charge included; no prices).
    """

    speeds: np.ndarray
    coupled: np.ndarray
    w1: np.ndarray
    t1: np.ndarray
    fuel: np.ndarray


@dataclass(frozen=True)
class OracleGrid:
    """The DP's grids: speed step (m/s), time step (s) and the bench table's resolution."""

    dv_m_s: float = 0.05  # halving it moves the bounds by < 0.5 % (docs/oracle.md); 4x the time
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
def _engine_point(w8: float, t8: float, bench: Bench, w_max: float) -> tuple[float, float]:
    """Engine speed and torque that drive output torque ``t8`` at output speed ``w8``; (-1, -1) if impossible."""
    w1g, t8g, w8g, t1g, curves = bench.w1, bench.t8, bench.w8, bench.t1, bench.curves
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
def _quantities(v0: float, v1: float, v_trace: float, dt: float, car: Car,
                me: float) -> tuple[float, float, float, float]:  # fmt: skip
    """A step's distance, positive inertial work, cycle energy (J2951's, no grade) and squared speed error."""
    vm = 0.5 * (v0 + v1)
    d = vm * dt
    inertial = me * (v1 - v0) / dt
    road = car.coast_a + car.coast_b * vm + car.coast_c * vm * vm if vm > 0.0 else 0.0
    return d, max(inertial, 0.0) * d, max(road + inertial, 0.0) * d, (v1 - v_trace) ** 2 * dt


@jit
def _step_quantities(
    k: int, v0: float, v1: float, st: Stages, car: Car, me: float
) -> tuple[float, float, float, float]:
    """:func:`_quantities` of step ``k``, with the trace's speeds where the step ends below the band.

    The DP goes below the band only at full load, behind the trace; there the env's J2951 indices take
    the prescribed speed for the driven one (docs/protocol.md), and so does the DP.
    """
    if v1 < st.band_lo[k + 1] - 1e-9:
        v0, v1 = st.trace[k], st.trace[k + 1]
    return _quantities(v0, v1, st.trace[k + 1], st.dt, car, me)


@jit
def _price(k: int, v0: float, v1: float, st: Stages, car: Car, pr: Prices) -> float:
    """The prices of the step ``k`` from ``v0`` to ``v1`` (kg of fuel; zero with :data:`NO_PRICES`)."""
    if pr.energy == 0.0 and pr.inertia == 0.0 and pr.error == 0.0:
        return 0.0
    d, iw, ce, se = _step_quantities(k, v0, v1, st, car, pr.me)
    return pr.energy * (d / pr.d_t - ce / pr.ce_t) + pr.inertia * iw + pr.error * se


@jit
def _sums(speeds: np.ndarray, st: Stages, car: Car, me: float) -> np.ndarray:
    """The totals of :func:`_step_quantities` over a plan's speeds: distance, inertial work, cycle energy, error."""
    out = np.zeros(4)
    for k in range(speeds.shape[0] - 1):
        q = _step_quantities(k, speeds[k], speeds[k + 1], st, car, me)
        for i in range(4):
            out[i] += q[i]
    return out


@jit
def _cut_credit(v0: float, car: Car) -> float:
    """The fuel the overrun cut-off saves (kg) when the engine leaves the wheels at car speed ``v0``.

    The engine spins down from its coupled speed to the cut-off threshold; the cut acts only after its
    delay, and only above its car speed.
    """
    if v0 <= car.cut_min_speed:
        return 0.0
    spin_s = max(max(car.k * v0 / car.r_over_i, car.w_idle) - car.w_cut, 0.0) / car.decel
    return car.idle_fuel * max(spin_s - car.cut_delay, 0.0)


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
def _decide(k: int, v0: float, st: Stages, car: Car, bench: Bench, pr: Prices, cost_next: np.ndarray,
            out: np.ndarray) -> None:  # fmt: skip
    """The best step from speed ``v0`` at step ``k``, for the engine coupled (row 0 of ``out``) and not (row 1).

    ``out[e]`` = (this step's fuel and prices plus the cost-to-go at the next state, INF if none is
    feasible; the next speed; the next state, 0 coupled or 1 decoupled; the engine's speed and torque if it
    drives; this step's fuel alone).
    """
    m_dec, m_cpl, ca, cb, cc, ri, eta_fd, mass = car.m_dec, car.m_cpl, car.coast_a, car.coast_b, car.coast_c, \
        car.r_over_i, car.eta_fd, car.mass  # fmt: skip
    idle_fuel, w_idle, j1, eta_best, w_max = car.idle_fuel, car.w_idle, car.j1, car.eta_best, car.w_max
    heat_weight = car.heat_weight
    vg, dt, fuel = st.vg, st.dt, bench.fuel
    g_force = mass * GRAVITY_M_S2 * math.sin(math.atan(st.grade[k]))
    lo, hi = st.lo_idx[k + 1], st.hi_idx[k + 1]
    band = st.band_lo[k + 1]
    for e in range(2):
        out[e, 0] = INF
    # Coasting: fuel at idle (less the cut-off credit when the engine leaves the wheels); the car slows by
    # the road load alone (the natural coast, off the grid) or, with the brakes, to any lower grid speed.
    credit = _cut_credit(v0, car)
    road0 = (ca if v0 > 0.05 else 0.0) + cb * v0 + cc * v0 * v0 + g_force
    v_coast = v0 - road0 / m_dec * dt
    if road0 <= 0.0 and v0 <= 0.05:
        v_coast = v0  # at rest on the flat or downhill the brakes hold the car
    v_coast = max(v_coast, 0.0)
    to_go = _interp_cost(vg, cost_next, v_coast, 1, lo, hi) if v_coast >= band - 1e-9 else INF
    if to_go < INF:  # (checked apart: a negative price would take INF below INF)
        base = idle_fuel * dt + _price(k, v0, v_coast, st, car, pr) + to_go
        for e in range(2):
            step = idle_fuel * dt - (credit if e == 0 else 0.0)
            total = base - (credit if e == 0 else 0.0)
            if total < out[e, 0]:
                out[e, 0], out[e, 1], out[e, 2], out[e, 3], out[e, 4], out[e, 5] = total, v_coast, 1.0, 0.0, 0.0, step
    for j in range(lo, hi + 1):
        v1 = vg[j]
        if v1 >= v_coast or v1 < band - 1e-9 or cost_next[j, 1] >= INF:
            continue
        base = idle_fuel * dt + _price(k, v0, v1, st, car, pr) + cost_next[j, 1]
        for e in range(2):
            step = idle_fuel * dt - (credit if e == 0 else 0.0)
            total = base - (credit if e == 0 else 0.0)
            if total < out[e, 0]:
                out[e, 0], out[e, 1], out[e, 2], out[e, 3], out[e, 4], out[e, 5] = total, v1, 1.0, 0.0, 0.0, step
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
                w1, _ = _engine_point(vm / ri, force * ri / eta_fd, bench, w_max)
                if w1 >= 0.0:
                    jmax = j
            continue
        w1, t1 = _engine_point(vm / ri, force * ri / eta_fd, bench, w_max)
        if w1 < 0.0:
            continue
        if jmax < 0:
            jmax = j
        if v1 < band - 1e-9 and j < jmax - 1:
            continue
        burn = max(interp2(fuel[1:, 0], fuel[0, 1:], fuel[1:, 1:], w1, t1), 0.0) * dt
        base = burn + heat_weight * max(t1 * w1 - force * vm, 0.0) * dt + _price(k, v0, v1, st, car, pr)
        base += cost_next[j, 0]
        rev = max(0.5 * j1 * (w1 * w1 - w_idle * w_idle), 0.0) / (eta_best * GASOLINE_LHV_J_KG)
        for e in range(2):
            total = base + (rev if e == 1 else 0.0)
            if total < out[e, 0]:
                step = burn + (rev if e == 1 else 0.0)
                out[e, 0], out[e, 1], out[e, 2], out[e, 3], out[e, 4], out[e, 5] = total, v1, 0.0, w1, t1, step


@jit
def _backward(st: Stages, car: Car, bench: Bench, pr: Prices, cost: np.ndarray, terminal: np.ndarray) -> None:
    """Backward DP: ``cost[k, i, e]``, the least fuel from grid speed ``i`` in state ``e`` at step ``k`` to the end.

    ``terminal[i]``: the cost at the last step's grid speeds (zero for a whole cycle; a receding horizon's
    value of the car's speed where it ends).
    """
    vg, lo_idx, hi_idx = st.vg, st.lo_idx, st.hi_idx
    n = lo_idx.shape[0]
    cost[:, :, :] = INF
    for i in range(lo_idx[n - 1], hi_idx[n - 1] + 1):
        cost[n - 1, i, 0] = cost[n - 1, i, 1] = terminal[i]
    out = np.empty((2, 6))
    for k in range(n - 2, -1, -1):
        for i in range(lo_idx[k], hi_idx[k] + 1):
            _decide(k, vg[i], st, car, bench, pr, cost[k + 1], out)
            cost[k, i, 0] = out[0, 0]
            cost[k, i, 1] = out[1, 0]


@jit
def _rollout(v_start: float, st: Stages, car: Car, bench: Bench, pr: Prices, cost: np.ndarray, plan: Plan) -> bool:
    """The plan from the start, each step the best decision against the interpolated cost-to-go; False if stuck."""
    speeds, coupled, w1_out, t1_out, fuel_out = plan.speeds, plan.coupled, plan.w1, plan.t1, plan.fuel
    n = st.lo_idx.shape[0]
    v, e = v_start, 1
    speeds[0] = v
    out = np.empty((2, 6))
    for k in range(n - 1):
        _decide(k, v, st, car, bench, pr, cost[k + 1], out)
        if out[e, 0] >= INF:
            return False
        nxt = out[e, 1]
        e1 = int(out[e, 2])
        coupled[k] = e1 == 0
        w1_out[k], t1_out[k], fuel_out[k] = out[e, 3], out[e, 4], out[e, 5]
        v, e = nxt, e1
        speeds[k + 1] = v
    return True


@jit
def _forward_grid_dp(st: Stages, car: Car, bench: Bench, pr: Prices, prev: np.ndarray, step_fuel: np.ndarray,
                     cost_out: np.ndarray) -> None:  # fmt: skip
    """Forward DP over the steps.

    ``prev[k, j, e']`` = predecessor ``i * 2 + e``, ``step_fuel[k, j, e']`` that step's fuel; ``cost_out`` the
    final costs.
    """
    m_dec, m_cpl, ca, cb, cc, ri, eta_fd, mass = car.m_dec, car.m_cpl, car.coast_a, car.coast_b, car.coast_c, \
        car.r_over_i, car.eta_fd, car.mass  # fmt: skip
    idle_fuel, w_idle, j1, eta_best, w_max = car.idle_fuel, car.w_idle, car.j1, car.eta_best, car.w_max
    heat_weight = car.heat_weight
    vg, lo_idx, hi_idx, band_lo, grade, dt, fuel = st.vg, st.lo_idx, st.hi_idx, st.band_lo, st.grade, st.dt, bench.fuel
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
                if force <= 0.0 or _engine_point(vm / ri, force * ri / eta_fd, bench, w_max)[0] >= 0.0:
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
                            step -= _cut_credit(v0, car)
                        priced = step + _price(k, v0, v1, st, car, pr)
                        if c0 + priced < new[j, 1]:
                            new[j, 1] = c0 + priced
                            prev[k, j, 1] = i * 2 + e
                            step_fuel[k, j, 1] = step
                        continue
                    # coupled: the engine drives
                    force = m_cpl * acc + road
                    if vm <= 0.0:
                        continue
                    w8 = vm / ri
                    t8 = force * ri / eta_fd
                    w1, t1 = _engine_point(w8, t8, bench, w_max)
                    if w1 < 0.0:
                        continue
                    if v1 < band_lo[k + 1] - 1e-9 and j < jmax - 1:
                        continue  # below the band only at full load, as fast as the car can (the gate's excuse)
                    step = max(interp2(fuel[1:, 0], fuel[0, 1:], fuel[1:, 1:], w1, t1), 0.0) * dt
                    if e == 1:  # coupling again: bring the engine's inertia from idle to w1
                        step += max(0.5 * j1 * (w1 * w1 - w_idle * w_idle), 0.0) / (eta_best * GASOLINE_LHV_J_KG)
                    priced = step + heat_weight * max(t1 * w1 - force * vm, 0.0) * dt  # the plan's oil-heat price
                    priced += _price(k, v0, v1, st, car, pr)
                    if c0 + priced < new[j, 0]:
                        new[j, 0] = c0 + priced
                        prev[k, j, 0] = i * 2 + e
                        step_fuel[k, j, 0] = step
        cost = new
    cost_out[:, :] = cost


@jit
def _plan_points(plan: Plan, grade: np.ndarray, dt: float, car: Car, bench: Bench) -> None:
    """The engine's speed and torque over each coupled step of a plan (as the DP costed them)."""
    speeds, coupled, w1_out, t1_out = plan.speeds, plan.coupled, plan.w1, plan.t1
    m_cpl, ca, cb, cc, ri, eta_fd, mass, w_max = car.m_cpl, car.coast_a, car.coast_b, car.coast_c, car.r_over_i, \
        car.eta_fd, car.mass, car.w_max  # fmt: skip
    for k in range(speeds.shape[0] - 1):
        if not coupled[k]:
            continue
        v0, v1 = speeds[k], speeds[k + 1]
        vm = 0.5 * (v0 + v1)
        road = (ca if vm > 0.05 else 0.0) + cb * vm + cc * vm * vm + mass * GRAVITY_M_S2 * math.sin(math.atan(grade[k]))
        force = m_cpl * (v1 - v0) / dt + road
        w1, t1 = _engine_point(vm / ri, force * ri / eta_fd, bench, w_max)
        w1_out[k], t1_out[k] = w1, t1


def _grid_plan(st: Stages, car: Car, bench: Bench, pr: Prices, plan: Plan) -> float:
    """The forward DP on the grid alone (every next speed a grid point); fills the plan, returns its priced cost."""
    vg = st.vg
    n = st.lo_idx.size
    speeds, coupled = plan.speeds, plan.coupled
    prev = np.zeros((n - 1, vg.size, 2), dtype=np.int64)
    step_fuel = np.zeros((n - 1, vg.size, 2))
    final = np.empty((vg.size, 2))
    _forward_grid_dp(st, car, bench, pr, prev, step_fuel, final)
    j, m = (int(x) for x in np.unravel_index(int(np.argmin(final)), final.shape))
    cost_kg = float(final[j, m])
    if cost_kg >= INF:
        return INF
    cpl = np.zeros(n, dtype=bool)
    speeds[-1], cpl[-1] = vg[j], m == 0
    for k in range(n - 2, -1, -1):
        plan.fuel[k] = step_fuel[k, j, m]
        j, m = divmod(int(prev[k, j, m]), 2)
        speeds[k], cpl[k] = vg[j], m == 0
    coupled[:] = np.append(cpl[1:], False)  # cpl[k] says how step k-1 -> k was driven
    _plan_points(plan, st.grade, st.dt, car, bench)
    return cost_kg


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
    fuel: np.ndarray | None = None  # each step's fuel (kg), as the DP charged it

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


@jit
def _reach(st: Stages, car: Car, bench: Bench, start_i: int, lo_idx: np.ndarray) -> None:
    """Raise each step's lowest grid index to the lowest speed the car can reach there (in place).

    Below the band a state is reachable only at full load from the step before, and the full-load speed
    rises with the speed it starts from: from the lowest reachable state it gives the lowest reachable
    next one. States below it can never be entered, so leaving them out changes no cost and no plan; it
    spares most of the ``below_band_m_s`` states on cycles whose band the car always keeps.
    """
    vg, hi_idx, band_lo, dt = st.vg, st.hi_idx, st.band_lo, st.dt
    dv = vg[1] - vg[0]
    low = start_i
    lo_idx[0] = start_i
    for k in range(lo_idx.shape[0] - 1):
        v0 = vg[low]
        g_force = car.mass * GRAVITY_M_S2 * math.sin(math.atan(st.grade[k]))
        j_band = int(math.ceil((band_lo[k + 1] - 1e-9) / dv))
        j_full = lo_idx[k + 1]
        for j in range(hi_idx[k + 1], lo_idx[k + 1] - 1, -1):
            vm = 0.5 * (v0 + vg[j])
            if vm <= 0.0:
                break
            force = car.m_cpl * (vg[j] - v0) / dt + car.coast_a + car.coast_b * vm + car.coast_c * vm * vm + g_force
            if force <= 0.0 or _engine_point(vm / car.r_over_i, force * car.r_over_i / car.eta_fd, bench,
                                             car.w_max)[0] >= 0.0:  # fmt: skip
                j_full = j
                break
        low = min(max(min(j_band, j_full - 1) - 3, lo_idx[k + 1]), hi_idx[k + 1])
        lo_idx[k + 1] = low


@dataclass
class Problem:
    """One cycle's DP set up once (grid, band, car, steady table), to be solved under any :class:`Prices`.

    :func:`problem` builds it; :meth:`solve` gives the plan and its fuel; :meth:`sums` the plan's
    J2951 totals on the DP's step (and :attr:`trace_sums` the trace's), which the drive-quality prices
    of :mod:`hmv_gym.oracle.dual` are tuned on.
    """

    cycle: Cycle
    grid: OracleGrid
    times: np.ndarray
    stages: Stages
    car: Car
    bench: Bench
    start_i: int
    me: float
    trace_sums: np.ndarray
    setup_s: float

    def prices(self, energy: float = 0.0, inertia: float = 0.0, error: float = 0.0) -> Prices:
        """Prices on this cycle's terms (its trace's cycle energy and distance)."""
        return Prices(energy, inertia, error, self.me, float(self.trace_sums[2]), float(self.trace_sums[0]))

    def sums(self, speeds: np.ndarray) -> np.ndarray:
        """Distance, positive inertial work, cycle energy and squared speed error of a plan's speeds."""
        return _sums(np.asarray(speeds, dtype=np.float64), self.stages, self.car, self.me)

    def terms(self, plan: OracleResult) -> dict[str, float]:
        """What a plan's steps charge, by term (J, fuel in kg), to set beside the env's energy book.

        ``engine_work_j`` the engine's work while coupled; ``transmission_j`` what it loses between the
        engine and the wheels (the unit's steady losses and the final drive: engine work less wheel work);
        ``road_j`` rolling and aerodynamic work; ``brake_j`` what the brakes take; ``fuel_driving_kg`` the
        fuel of the coupled steps (the couplings' rev-matching included), ``fuel_coasting_kg`` that of the
        others (idle, less the cut-off's credit).
        """
        car, dt = self.car, self.stages.dt
        v0, v1 = plan.speed_mps[:-1], plan.speed_mps[1:]
        vm = 0.5 * (v0 + v1)
        g_force = car.mass * GRAVITY_M_S2 * np.sin(np.arctan(self.stages.grade))
        road = np.where(vm > 0.05, car.coast_a, 0.0) + car.coast_b * vm + car.coast_c * vm * vm
        cpl = np.asarray(plan.coupled[:-1], dtype=bool)
        force = np.where(cpl, car.m_cpl, car.m_dec) * (v1 - v0) / dt + road + g_force
        w1, t1 = np.asarray(plan.engine_rad_s)[:-1], np.asarray(plan.engine_torque_nm)[:-1]
        engine = float(np.sum(np.where(cpl, w1 * t1, 0.0)) * dt)
        wheel = float(np.sum(np.where(cpl, force * vm, 0.0)) * dt)
        fuel = np.asarray(plan.fuel)[:-1] if plan.fuel is not None else np.zeros(v0.size)
        return {
            "engine_work_j": engine,
            "transmission_j": engine - wheel,
            "road_j": float(np.sum(road * vm) * dt),
            "brake_j": float(np.sum(np.where(cpl, 0.0, np.maximum(-force, 0.0) * vm)) * dt),
            "fuel_driving_kg": float(np.sum(np.where(cpl, fuel, 0.0))),
            "fuel_coasting_kg": float(np.sum(np.where(cpl, 0.0, fuel))),
        }

    def solve(self, prices: Prices = NO_PRICES, interpolate: bool = True) -> tuple[OracleResult, float]:
        """The optimal plan under ``prices`` and its priced cost (kg): the bound's DP, or the grid-only one."""
        start = time.perf_counter()
        st, car, bench, vg, n = self.stages, self.car, self.bench, self.stages.vg, self.times.size
        plan = Plan(np.empty(n), np.zeros(n, dtype=bool), np.zeros(n), np.zeros(n), np.zeros(n))
        if interpolate:
            cost = np.empty((n, vg.size, 2))
            _backward(st, car, bench, prices, cost, np.zeros(vg.size))
            value = float(cost[0, self.start_i, 1])
            if value < INF and not _rollout(float(vg[self.start_i]), st, car, bench, prices, cost, plan):
                value = INF  # (the rollout found no feasible step where the cost-to-go said there was one)
        else:
            value = _grid_plan(st, car, bench, prices, plan)
        if value >= INF:
            raise ValueError(f"oracle: no feasible plan on {self.cycle.name!r} with this grid")
        speeds = plan.speeds
        distance = float(np.sum(0.5 * (speeds[1:] + speeds[:-1]) * self.grid.dt_s))
        result = OracleResult(self.cycle.name, float(np.sum(plan.fuel)) * 1e3, distance, self.times, speeds,
                              plan.coupled, self.grid, self.setup_s + time.perf_counter() - start,
                              engine_rad_s=plan.w1, engine_torque_nm=plan.t1, fuel=plan.fuel)  # fmt: skip
        return result, value


def problem(
    cycle: str | Cycle,
    config: Any = None,
    grid: OracleGrid | None = None,
    episode: EpisodeParams | None = None,
    margin_kmh: float = 0.0,
    min_engine_rpm: float | None = None,
    heat_weight: float = 0.0,
    load_share: float = 0.97,
) -> Problem:
    """The DP of ``cycle`` set up: the bound's with ``margin_kmh = 0``.

    With a margin the plan keeps that far inside the band, and ``min_engine_rpm`` (default the grid's)
    can hold the coupled engine faster when it launches: the plan :func:`replay` drives. ``heat_weight``
    prices the transmission's heat (kg of fuel per J) and ``load_share`` caps the output torque at that
    share of relief valve 16's.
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
    times = np.arange(0.0, cyc.duration_s + 1e-9, grid.dt_s)
    lo, hi = band_limits(cyc, times, ep, margin_kmh)
    vg = np.arange(0.0, hi.max() + grid.dv_m_s, grid.dv_m_s)
    lo_idx = np.clip(np.floor((lo - grid.below_band_m_s) / grid.dv_m_s), 0, vg.size - 1).astype(np.int64)
    hi_idx = np.clip(np.floor(hi / grid.dv_m_s + 1e-9), 0, vg.size - 1).astype(np.int64)
    start_i = int(round(cyc.speed_mps[0] / grid.dv_m_s))
    lo_idx[0] = hi_idx[0] = start_i
    grade = np.interp(times[:-1] + 0.5 * grid.dt_s, cyc.time_s, cyc.grade)
    trace = np.interp(times, cyc.time_s, cyc.speed_mps)
    e, v, vh = params.engine, params.variator, params.vehicle
    ri = vh.speed_per_output_rad_s
    wheel = vh.wheel_inertia_kg_m2 / vh.wheel_radius_m**2
    out_inertia = v.output_inertia_kg_m2 / ri**2
    engine_inertia = e.inertia_kg_m2 * (v.k / ri) ** 2
    w_idle = e.idle_speed_rad_s
    speeds, torques = np.meshgrid(emap.map_speed_rad_s, emap.map_torque_nm[emap.map_torque_nm > 0])
    best = 3.6e9 / (float(np.min(emap.bsfc_g_kwh(speeds, torques))) * GASOLINE_LHV_J_KG)  # best efficiency
    motoring = -float(emap.motoring(w_idle))
    car = Car(*(float(x) for x in (
        vh.mass_kg + wheel + out_inertia, vh.mass_kg + wheel + out_inertia + engine_inertia,
        vh.coast_a_n, vh.coast_b_n_s_m, vh.coast_c_n_s2_m2, ri, vh.final_drive_efficiency, vh.mass_kg,
        emap.fuel_rate(w_idle, 0.0), w_idle, w_idle + e.cutoff_margin_rad_s, e.inertia_kg_m2, best,
        motoring / e.inertia_kg_m2, e.cutoff_delay_s, e.cutoff_min_speed_m_s, e.max_speed_rad_s, v.k, heat_weight,
    )))  # fmt: skip
    st = Stages(vg, lo_idx, hi_idx, lo, grade, trace, float(grid.dt_s))
    bench = Bench(table["w1"], table["t8"], table["w8"], table["t1"], curves, fuel)
    _reach(st, car, bench, start_i, lo_idx)
    me = EFFECTIVE_MASS_FACTOR * vh.mass_kg
    trace_sums = _sums(trace, st, car, me)
    return Problem(cyc, grid, times, st, car, bench, start_i, me, trace_sums, time.perf_counter() - start)


def solve(
    cycle: str | Cycle,
    config: Any = None,
    grid: OracleGrid | None = None,
    episode: EpisodeParams | None = None,
    progress: Callable[[float], None] | None = None,
    *,
    margin_kmh: float = 0.0,
    min_engine_rpm: float | None = None,
    heat_weight: float = 0.0,
    load_share: float = 0.97,
    interpolate: bool = True,
    prices: Prices | None = None,
) -> OracleResult:
    """The DP's optimal plan and its fuel on ``cycle`` (:func:`problem` for the arguments).

    With no ``prices`` and ``margin_kmh = 0``: the least fuel inside the band, the bound of the band's rules.
    """
    p = problem(cycle, config, grid, episode, margin_kmh, min_engine_rpm, heat_weight, load_share)
    if progress:
        progress(0.2)
    result = p.solve(prices or NO_PRICES, interpolate)[0]
    if progress:
        progress(0.9)
    return result
