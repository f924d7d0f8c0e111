"""A causal reference beside the oracle: model-predictive control on the same reduced model, seeing what an agent sees.

Every DP step (1 s) the controller solves the oracle's DP (:mod:`hmv_gym.oracle.dp`) over a receding
horizon of ``horizon_s`` on what the observation gives it: the trace now and at the env's preview
points (+1, +2, +3, +5, +10 s; linear between them, held after the last), the grade now (held), and the
car's speed. It takes the first step of that plan and solves again from where the step lands; the steps
make a plan that :func:`hmv_gym.oracle.replay.replay` drives through the env with the same tracker as the
oracle's. Nothing it decides at time t depends on the trace beyond t + 10 s.

* **The band** of each horizon step is the rule's (the preview trace's extremes within ±``band_time_s``,
  widened by ``band_speed_kmh``), computed on the preview trace.
* **The end of the horizon** is valued at the kinetic energy the car carries (``kinetic_kg_per_j``: fuel
  per J at the engine's best efficiency, an upper price: more would pay the controller to speed up).
* **A track's rules** enter as the oracle's prices (:class:`~hmv_gym.oracle.dp.Prices`), tuned on a training
  cycle (never on the cycle driven): the inertia and error prices as they are; the energy price per J of
  cycle energy, against the preview's own tractive force per metre. On ``regulatory`` the inertia and error
  prices are also scaled by feedback on the drive so far (``targets``), which transfers better between
  cycles than any fixed price: on HWFET the training cycle's prices alone gave IWR +27 %.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hmv_gym.envs.contract import PREVIEW_S
from hmv_gym.envs.rules import EpisodeParams
from hmv_gym.oracle.dp import INF, OracleResult, Prices, Problem, Stages, _backward, _decide, _quantities, _sums
from hmv_gym.units import GASOLINE_LHV_J_KG


@dataclass(frozen=True)
class CausalPrices:
    """A track's prices in a form that carries from the cycle they were tuned on to any other.

    ``energy_kg_j``: kg of fuel per J of cycle energy short of the preview's tractive force per metre;
    ``inertia_kg_j`` per J of positive inertial work; ``error_kg_m2_s`` per (m/s)^2 s of squared error.
    """

    energy_kg_j: float = 0.0
    inertia_kg_j: float = 0.0
    error_kg_m2_s: float = 0.0


def _preview(cycle_t: np.ndarray, cycle_v: np.ndarray, t: float, times: np.ndarray) -> np.ndarray:
    """The trace at ``times`` as an agent at time ``t`` can know it: linear between now and the preview points."""
    points = t + np.array([0.0, *PREVIEW_S])
    known = np.interp(points, cycle_t, cycle_v, right=0.0)
    return np.interp(times, points, known)


def mpc_plan(p: Problem, prices: CausalPrices, episode: EpisodeParams | None = None, horizon_s: float = 10.0,
             margin_kmh: float = 0.0, below_band_m_s: float = 2.0,
             targets: tuple[float, float] | None = None, gain: float = 30.0) -> OracleResult:  # fmt: skip
    """The receding-horizon controller's plan over ``p``'s cycle (``p`` gives the car, the grid and the table).

    ``margin_kmh``: the plan keeps this far inside the band (as the oracle's replayed plans do).
    ``targets``: (IWR %, RMSSE km/h) to hold, on the DP's terms, by feedback: the inertia and error prices
    are scaled by ``exp(gain x error)`` of the drive so far (its IWR against the target, in fractions;
    its RMSSE against the target, relative), which an agent can compute from what it has seen.
    """
    ep = episode or EpisodeParams()
    if not (1.0 <= horizon_s <= max(PREVIEW_S)):
        raise ValueError(f"mpc_plan: horizon_s = {horizon_s!r}: expected within the preview, 1 to {max(PREVIEW_S):g} s")
    st0, car, bench = p.stages, p.car, p.bench
    vg, dt = st0.vg, st0.dt
    dv = float(vg[1] - vg[0])
    h = int(round(horizon_s / dt))
    n = p.times.size
    cyc_t, cyc_v = p.cycle.time_s, p.cycle.speed_mps
    kinetic = 1.0 / (car.eta_best * GASOLINE_LHV_J_KG)
    terminal = -kinetic * 0.5 * car.m_dec * vg * vg
    speeds, coupled = np.zeros(n), np.zeros(n, dtype=bool)
    w1s, t1s, fuels = np.zeros(n), np.zeros(n), np.zeros(n)
    speeds[0] = float(vg[p.start_i])
    cost = np.empty((h + 1, vg.size, 2))
    out = np.empty((2, 6))
    band = (ep.band_speed_kmh - margin_kmh) / 3.6
    offsets = np.linspace(-ep.band_time_s, ep.band_time_s, 9)
    v, e = speeds[0], 1
    done = np.zeros(2)  # the drive so far: positive inertial work, squared error
    trace_iw = 0.0
    for k in range(n - 1):
        scale_iw = scale_se = 1.0
        if targets is not None and trace_iw > 0.02 * car.mass * 10.0**2:  # after a first launch's worth
            iwr = done[0] / trace_iw - 1.0
            rmsse = 3.6 * math.sqrt(done[1] / max(p.times[k] - p.times[0], dt))
            scale_iw = math.exp(min(max(gain * (iwr - targets[0] / 100.0), -3.0), 3.0))
            scale_se = math.exp(min(max(gain * (rmsse / targets[1] - 1.0) / 10.0, -3.0), 3.0))
        m = min(h, n - 1 - k)
        times = p.times[k : k + m + 1]
        trace = _preview(cyc_t, cyc_v, float(p.times[k]), times)
        near = _preview(cyc_t, cyc_v, float(p.times[k]), (times[:, None] + offsets[None, :]).ravel()).reshape(-1, 9)
        lo_v, hi_v = np.maximum(near.min(axis=1) - band, 0.0), near.max(axis=1) + band
        lo_idx = np.clip(np.floor((lo_v - below_band_m_s) / dv), 0, vg.size - 1).astype(np.int64)
        hi_idx = np.clip(np.floor(hi_v / dv + 1e-9), 0, vg.size - 1).astype(np.int64)
        here = min(int(round(v / dv)), vg.size - 1)
        lo_idx[0] = hi_idx[0] = here
        # Behind the band at full load the car may fall further below it than ``below_band_m_s``: keep the
        # speeds down to where it is now in reach (full load gains speed; the gate excuses the rest).
        lo_idx[1:] = np.minimum(lo_idx[1:], max(here - 3, 0))
        st = Stages(vg, lo_idx, hi_idx, lo_v, np.full(m, st0.grade[k]), trace, dt)
        window = _sums(trace, st, car, p.me)  # the preview's distance and cycle energy
        inertia, error = scale_iw * prices.inertia_kg_j, scale_se * prices.error_kg_m2_s
        pr = Prices(prices.energy_kg_j * window[2], inertia, error, p.me, max(window[2], 1.0),
                    max(window[0], 1e-3)) if window[0] > 1.0 and window[2] > 1.0 else \
            Prices(0.0, inertia, error, p.me, 1.0, 1.0)  # fmt: skip
        _backward(st, car, bench, pr, cost[: m + 1], terminal)
        _decide(0, v, st, car, bench, pr, cost[1], out)
        if out[e, 0] >= INF:  # nothing in the horizon is feasible from here: the step alone, as cheap as can be
            _decide(0, v, st, car, bench, pr, np.zeros((vg.size, 2)), out)
        if out[e, 0] >= INF:
            raise ValueError(f"mpc_plan: no feasible step at {p.times[k]:.0f} s of {p.cycle.name!r}")
        v, e1 = float(out[e, 1]), int(out[e, 2])
        coupled[k], w1s[k], t1s[k], fuels[k] = e1 == 0, out[e, 3], out[e, 4], out[e, 5]
        e = e1
        speeds[k + 1] = v
        q = _quantities(speeds[k], v, st0.trace[k + 1], dt, car, p.me)  # (the trace up to now: known)
        done += (q[1], q[3])
        trace_iw += _quantities(st0.trace[k], st0.trace[k + 1], 0.0, dt, car, p.me)[1]
    distance = float(np.sum(0.5 * (speeds[1:] + speeds[:-1]) * dt))
    return OracleResult(p.cycle.name, float(np.sum(fuels)) * 1e3, distance, p.times, speeds, coupled, p.grid, 0.0,
                        engine_rad_s=w1s, engine_torque_nm=t1s, fuel=fuels)  # fmt: skip
