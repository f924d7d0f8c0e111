"""The compiled episode step: brake controller, physics, trace band, reward, metrics, observation.

One call advances every active env by one control step, so the single env
(``n_envs = 1``) and the vector env pay one compiled call per step. The
physics inside is :func:`hmv_gym.physics.powertrain.step_env`, unchanged.
"""

from __future__ import annotations

import numba
import numpy as np

from hmv_gym.envs.spec import GRADE_SCALE, PREVIEW_S, SPEED_SCALE_M_S, EpisodeParams
from hmv_gym.metrics import EFFECTIVE_MASS_FACTOR, J2951_DTYPE, j2951_flush, j2951_push
from hmv_gym.physics import base
from hmv_gym.physics.numerics import jit, jit_parallel
from hmv_gym.physics.params import PowertrainParams
from hmv_gym.physics.powertrain import step_env

EPISODE_DTYPE = np.dtype(
    [
        ("t_s", np.float64),  # time since the start of the episode
        ("ref_mps", np.float64),  # trace speed now
        ("steps", np.int64),
        ("cycle", np.int64),  # index of this env's cycle in the batch's cycle table
        ("last_throttle", np.float64),
        ("fuel_kg", np.float64),
        ("distance_m", np.float64),
        ("outside_s", np.float64),  # time outside the trace band
        ("outside_counted_s", np.float64),  # ... less the time behind the trace at full throttle
        ("max_oil_k", np.float64),
        ("max_engine_rad_s", np.float64),
        ("stalled", np.bool_),
        ("overheated", np.bool_),
        ("done", np.bool_),
        *J2951_DTYPE,
    ]
)

PREVIEW = np.array(PREVIEW_S)

EpisodeKernel = base.kernel_type(
    EpisodeParams,
    ("mass_kg", "me_kg", "r_over_i", "coast_a", "coast_b", "coast_c", "max_brake_n", "w_max", "k", "p_max",
     "t_amb", "t_max"),
)  # fmt: skip


def episode_kernel(ep: EpisodeParams, p: PowertrainParams) -> base.Kernel:
    """The compiled kernel's view of the episode rules and the car they act on."""
    v = p.vehicle
    derived = {
        "mass_kg": v.mass_kg,
        "me_kg": EFFECTIVE_MASS_FACTOR * v.mass_kg,
        "r_over_i": v.speed_per_output_rad_s,
        "coast_a": v.coast_a_n,
        "coast_b": v.coast_b_n_s_m,
        "coast_c": v.coast_c_n_s2_m2,
        "max_brake_n": v.max_brake_force_n,
        "w_max": p.engine.max_speed_rad_s,
        "k": p.variator.k,
        "p_max": p.hydraulics.relief_pressure_pa,
        "t_amb": p.thermal.ambient_temp_k,
        "t_max": p.thermal.max_temp_k,
    }
    return base.to_kernel(ep, EpisodeKernel, derived)


@jit
def trace_at(ct: np.ndarray, cv: np.ndarray, off: int, n: int, t: float) -> float:
    """Value of cycle column ``cv`` (rows ``off .. off + n``) at time ``t``, held at the ends."""
    if t <= ct[off]:
        return cv[off]
    if t >= ct[off + n - 1]:
        return cv[off + n - 1]
    j = off + int(np.searchsorted(ct[off : off + n], t)) - 1
    return cv[j] + (t - ct[j]) / (ct[j + 1] - ct[j]) * (cv[j + 1] - cv[j])


@jit
def trace_range(ct: np.ndarray, cv: np.ndarray, off: int, n: int, t0: float, t1: float) -> tuple[float, float]:
    """Lowest and highest trace speed over the time window [t0, t1]."""
    a = trace_at(ct, cv, off, n, t0)
    b = trace_at(ct, cv, off, n, t1)
    lo = min(a, b)
    hi = max(a, b)
    j = off + int(np.searchsorted(ct[off : off + n], t0))
    while j < off + n and ct[j] <= t1:
        lo = min(lo, cv[j])
        hi = max(hi, cv[j])
        j += 1
    return lo, hi


@jit
def observe(obs, ep, s, ct, cv, cg, off, n, duration, k_ep, low, high) -> None:
    """Write the normalised observation of one env into the float32 row ``obs``."""
    t = ep.t_s
    obs[0] = s.w8 * k_ep.r_over_i / SPEED_SCALE_M_S
    obs[1] = trace_at(ct, cv, off, n, t) / SPEED_SCALE_M_S
    for m in range(PREVIEW.shape[0]):
        obs[2 + m] = trace_at(ct, cv, off, n, t + PREVIEW[m]) / SPEED_SCALE_M_S
    j = 2 + PREVIEW.shape[0]
    obs[j] = s.w1 / k_ep.w_max
    obs[j + 1] = s.wc / k_ep.w_max
    obs[j + 2] = s.w8 * k_ep.k / k_ep.w_max
    obs[j + 3] = s.p1 / k_ep.p_max
    obs[j + 4] = s.p2 / k_ep.p_max
    obs[j + 5] = (s.oil_temp_k - k_ep.t_amb) / (k_ep.t_max - k_ep.t_amb)
    obs[j + 6] = s.valve
    obs[j + 7] = ep.last_throttle
    obs[j + 8] = trace_at(ct, cg, off, n, t) / GRADE_SCALE
    obs[j + 9] = t / duration if duration > 0.0 else 1.0
    for m in range(obs.shape[0]):
        obs[m] = min(max(obs[m], low[m]), high[m])


@jit
def start_kernel(mask, episodes, state, cyc_t, cyc_v, cyc_g, cyc_off, cyc_len, cyc_dur, dt, k_rec, low, high, obs):
    """Finish the reset of the envs in ``mask``: first J2951 sample and first observation."""
    k_ep = k_rec[0]
    for i in range(episodes.shape[0]):
        if not mask[i]:
            continue
        ep = episodes[i]
        s = state[i]
        c = ep.cycle
        off, n = cyc_off[c], cyc_len[c]
        v = s.w8 * k_ep.r_over_i
        ep.max_oil_k = s.oil_temp_k
        ep.max_engine_rad_s = s.w1
        ep.ref_mps = trace_at(cyc_t, cyc_v, off, n, 0.0)
        j2951_push(ep, v, ep.ref_mps, dt, k_ep.coast_a, k_ep.coast_b, k_ep.coast_c, k_ep.me_kg)
        observe(obs[i], ep, s, cyc_t, cyc_v, cyc_g, off, n, cyc_dur[c], k_ep, low, high)


@jit
def episode_env_step(
    i, w, throttle, valve, episodes, state, book, book_flat, out, totals_flat,
    cyc_t, cyc_v, cyc_g, cyc_off, cyc_len, cyc_dur, cyc_rest,
    dt, n_sub, params, max_passes, cw, cwot, cmot, mw, mt, mf, k_rec, low, high,
    obs, reward, parts, terminated, brake_out,
):  # fmt: skip
    """Advance env ``i`` by one control step ``dt`` (see the env docstring for the rules); ``w`` is scratch.

    The engine map comes as six arrays (a tuple cannot cross into a parallel loop).
    """
    maps = (cw, cwot, cmot, mw, mt, mf)
    if True:  # one indentation level for the body, kept from the loop it came from
        k_ep = k_rec[0]
        p = params[0]
        band_v = k_ep.band_speed_kmh / 3.6
        ep = episodes[i]
        s = state[i]
        c = ep.cycle
        off, n, duration = cyc_off[c], cyc_len[c], cyc_dur[c]
        t = ep.t_s
        v0 = s.w8 * k_ep.r_over_i
        v_now = trace_at(cyc_t, cyc_v, off, n, t)
        v_next = trace_at(cyc_t, cyc_v, off, n, t + dt)

        # Automatic friction brake: hold the car while the trace stands still; when the car is
        # faster than the trace, close the gap in brake_time_constant_s and follow the trace's
        # deceleration beyond what the road load gives.
        brake = 0.0
        if v_next <= 0.0 and v0 < 0.5:
            brake = k_ep.hold_brake_n
        elif v0 > v_next:
            road = k_ep.coast_a + k_ep.coast_b * v0 + k_ep.coast_c * v0 * v0
            decel = k_ep.mass_kg * (v_now - v_next) / dt - road
            brake = k_ep.mass_kg * (v0 - v_next) / k_ep.brake_time_constant_s + max(decel, 0.0)
        brake = min(brake, k_ep.max_brake_n)
        brake_out[i] = brake

        grade = trace_at(cyc_t, cyc_g, off, n, t + 0.5 * dt)
        step_env(s, book[i], book_flat[i], out[i], throttle[i], valve[i], brake, grade, dt, n_sub, p, max_passes,
                 maps, w[:5], w[5], w[6])  # fmt: skip
        b = book[i]
        t1 = t + dt
        ep.t_s = t1
        ep.steps += 1
        v1 = s.w8 * k_ep.r_over_i
        ref = trace_at(cyc_t, cyc_v, off, n, t1)
        ep.ref_mps = ref
        lo, hi = trace_range(cyc_t, cyc_v, off, n, t1 - k_ep.band_time_s, t1 + k_ep.band_time_s)
        below = lo - band_v - v1
        above = v1 - hi - band_v
        violation = max(below, above, 0.0)
        outside = violation > 0.0
        excused = below > 0.0 and throttle[i] >= k_ep.full_throttle  # behind at full throttle
        if outside:
            ep.outside_s += dt
            if not excused:
                ep.outside_counted_s += dt
        charged = outside and not (excused and k_ep.excuse_full_throttle)

        parts[i, 0] = -k_ep.fuel_weight_per_g * b.fuel_kg * 1.0e3
        parts[i, 1] = (
            -(k_ep.band_weight_per_kmh_s * violation * 3.6 + k_ep.outside_weight_per_s) * dt if charged else 0.0
        )
        parts[i, 2] = -k_ep.stall_penalty if out[i].stall_event else 0.0
        parts[i, 3] = -k_ep.oil_weight_per_k_s * max(s.oil_temp_k - k_ep.t_max, 0.0) * dt
        parts[i, 4] = -k_ep.overspeed_weight_per_s * dt if s.w1 > k_ep.w_max else 0.0
        reward[i] = parts[i, 0] + parts[i, 1] + parts[i, 2] + parts[i, 3] + parts[i, 4]

        ep.fuel_kg += b.fuel_kg
        ep.distance_m += 0.5 * (v0 + v1) * dt
        ep.max_oil_k = max(ep.max_oil_k, s.oil_temp_k)
        ep.max_engine_rad_s = max(ep.max_engine_rad_s, s.w1)
        ep.stalled = ep.stalled or s.stalled
        ep.overheated = ep.overheated or s.oil_temp_k > k_ep.t_max
        ep.last_throttle = throttle[i]
        for m in range(totals_flat.shape[1]):
            totals_flat[i, m] += book_flat[i, m]
        j2951_push(ep, v1, ref, dt, k_ep.coast_a, k_ep.coast_b, k_ep.coast_c, k_ep.me_kg)

        finished = t1 >= duration - 1.0e-9
        failed_stall = k_ep.terminate_on_stall and s.stalled
        failed_oil = k_ep.terminate_on_overheat and s.oil_temp_k > k_ep.t_max
        done = finished or failed_stall or failed_oil
        if done and not finished:
            # Ending early must not pay: charge the band penalty that a car standing still would
            # collect over the rest of the cycle.
            rest = trace_at(cyc_t, cyc_rest, off, n, t1)
            if failed_stall:
                parts[i, 2] -= rest
            else:
                parts[i, 3] -= rest
            reward[i] -= rest
        terminated[i] = done
        if done:
            j2951_flush(ep, dt, k_ep.coast_a, k_ep.coast_b, k_ep.coast_c, k_ep.me_kg)
            ep.done = True
        observe(obs[i], ep, s, cyc_t, cyc_v, cyc_g, off, n, duration, k_ep, low, high)


# Two loops over the envs with distinct names (numba's disk cache is keyed by the function's name,
# so one function compiled twice would load the serial build for both).
@jit
def episode_step_kernel(active, *args):
    """Advance every active env by one control step (serial loop; small batches)."""
    work = np.empty((active.shape[0], 7, 5))  # per env: the 5 x 5 matrix, rhs, solution
    for i in range(active.shape[0]):
        if active[i]:
            episode_env_step(i, work[i], *args)


@jit_parallel
def episode_step_kernel_parallel(active, *args):
    """Advance every active env by one control step (parallel loop over the cores; large batches)."""
    work = np.empty((active.shape[0], 7, 5))
    for i in numba.prange(active.shape[0]):
        if active[i]:
            episode_env_step(i, work[i], *args)
