"""The compiled episode step: brake controller, physics, trace band, reward, episode end, observation.

One call advances every active env by one control step, so the single env
(``n_envs = 1``) and the vector env pay one compiled call per step; one call
of :func:`drive_kernel` drives whole cycles with the passive driver. The
physics inside is :func:`hmv_gym.physics.powertrain.step_env`, unchanged.

The data, each defined once here or in the physics core:

* ``rows``: the physics rows (:data:`~hmv_gym.physics.powertrain.ROW_DTYPE`);
* ``episodes``: one :data:`EPISODE_DTYPE` record per env (time, fuel, band,
  J2951, the episode's energy book ``total``, the step's ``reward`` and its
  ``parts``, ``brake_n``, ``terminated``);
* a :class:`~hmv_gym.physics.model.KernelView` (parameters and engine map, one record per design);
* the cycle table: ``table`` (points, 4) with time, speed, grade and the
  standing-still penalty to the end, ``index`` (cycles, 2) with each cycle's
  first row and row count (see :func:`cycle_table`);
* ``k_ep``: the episode rules and the car they act on (:func:`episode_kernel`), one record per design;
  env ``i`` reads the records of its design ``rows[i].design``, and so does the driver's record.
"""

from __future__ import annotations

from typing import NamedTuple

import numba
import numpy as np
from numba import literal_unroll

from hmv_gym.envs.contract import (
    GRADE_SCALE,
    OBS_HIGH,
    OBS_LOW,
    PREVIEW_S,
    SPEED_SCALE_M_S,
    VECTOR_FUEL_G,
    VECTOR_REF_SPEED,
    VECTOR_RESIDUAL,
    VECTOR_REWARD,
    VECTOR_SPEED,
    Obs,
    action_to_control,
    first_non_finite,
)
from hmv_gym.envs.info import gather
from hmv_gym.envs.rules import REWARD_PARTS, auto_brake, band_check, episode_end, reward_parts
from hmv_gym.envs.table import cycle_duration, trace_at, trace_near, trace_range
from hmv_gym.metrics import EFFECTIVE_MASS_FACTOR, J2951_DTYPE, J2951_TOTALS, STOP_M_S, j2951_flush, j2951_push
from hmv_gym.physics.base import Kernel
from hmv_gym.physics.energy import BOOK_DTYPE, BOOK_NAMES, add_book
from hmv_gym.physics.numerics import borrowed, jit, jit_inline, jit_parallel
from hmv_gym.physics.powertrain import reset_row, step_env

EPISODE_DTYPE = np.dtype(
    [
        ("t_s", np.float64),  # time since the start of the episode
        ("ref_mps", np.float64),  # trace speed now (at t_s)
        ("trace_k", np.int64),  # the interval of the cycle's time column t_s lies in: where lookups start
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
        ("total", BOOK_DTYPE),  # the episode's energy book
        ("reward", np.float64),  # reward of the last step ...
        ("episode_return", np.float64),  # ... and the sum of the rewards so far
        ("parts", np.float64, (len(REWARD_PARTS),)),  # ... and its parts, in REWARD_PARTS order
        ("brake_n", np.float64),  # friction brake force of the last step
        ("terminated", np.bool_),  # the last step ended the episode
        ("driver_integral", np.float64),  # the passive driver's integral term (whole-drive kernel)
        ("shifts", np.int64),  # gear changes of the automatic so far
        # drivability: the car's jerk at the control rate, and the travel of the valve-17 command
        ("last_accel", np.float64),  # the car's acceleration over the last step
        ("jerk_sq_s", np.float64),  # sum of jerk**2 dt while moving
        ("moving_s", np.float64),  # the time that sum is over
        ("last_valve", np.float64),  # the valve-17 command of the last step
        ("valve_travel", np.float64),  # sum of |change of the valve-17 command| (1 = one full stroke)
        *J2951_DTYPE,
    ]
)

SUMMARY_FIELDS = ("t_s", "fuel_kg", "distance_m", "outside_s", "outside_counted_s", "max_oil_k", "max_engine_rad_s",
                  "stalled", "overheated", "steps", "shifts", "jerk_sq_s", "moving_s", "valve_travel",
                  *J2951_TOTALS)  # fmt: skip
"""The episode record's fields an episode summary reads, in the order :func:`summary_values` copies them (and
:meth:`~hmv_gym.envs.batch.DriveBatch.summary` unpacks them): fourteen scalars, then the J2951 totals."""


class BatchState(NamedTuple):
    """What a batch's episodes are now: the one state record every compiled episode function takes.

    ``rows``: the physics rows (:data:`~hmv_gym.physics.powertrain.ROW_DTYPE`); ``episodes``: one
    :data:`EPISODE_DTYPE` record per env; ``raw``: the same records as bytes, one row per env (a reset
    zeroes them); ``obs``: the observations, float32 (n_envs, OBS_DIM).
    """

    rows: np.ndarray
    episodes: np.ndarray
    raw: np.ndarray
    obs: np.ndarray


class BatchParams(NamedTuple):
    """What the batch's episodes are driven with: the one parameter record every compiled episode function takes.

    ``designs``: the physics parameter records, one per design; ``table``, ``cycle_rows``: the cycle
    table and each cycle's first row and row count (:func:`cycle_table`'s ``table`` and ``index``);
    ``rules``: the episode rules and the control step, one :func:`episode_kernel` record (``rules[0]``).
    Env ``i`` reads its car from ``designs[rows[i].design]``.
    """

    designs: np.ndarray
    table: np.ndarray
    cycle_rows: np.ndarray
    rules: np.ndarray


class VectorIO(NamedTuple):
    """The vector step's inputs and outputs (:func:`vector_step_kernel`), one entry or row per env.

    In: ``actions`` (n, 2) in the action box's units, ``resetting`` (the envs whose episode ended
    last step), ``env_cycle`` and ``env_design`` (what an env to be reset drives next). Updated:
    ``clipped`` (clipped entries per env since its episode started), ``controls`` (n, 2). Out:
    ``out`` (len(VECTOR_OUTPUTS), n), ``done`` and ``counts`` (n,) (the clipped counts), ``obs_out``
    (n, OBS_DIM), a copy of the observations.
    """

    actions: np.ndarray
    resetting: np.ndarray
    env_cycle: np.ndarray
    env_design: np.ndarray
    clipped: np.ndarray
    controls: np.ndarray
    out: np.ndarray
    done: np.ndarray
    counts: np.ndarray
    obs_out: np.ndarray


@jit_inline
def borrow_state(st: BatchState) -> BatchState:
    """``st`` with every array :func:`~hmv_gym.physics.numerics.borrowed` (for the loops over the envs)."""
    return BatchState(borrowed(st.rows), borrowed(st.episodes), borrowed(st.raw), borrowed(st.obs))


@jit_inline
def borrow_params(pr: BatchParams) -> BatchParams:
    """``pr`` with every array :func:`~hmv_gym.physics.numerics.borrowed` (for the loops over the envs)."""
    return BatchParams(borrowed(pr.designs), borrowed(pr.table), borrowed(pr.cycle_rows), borrowed(pr.rules))


@jit_inline
def borrow_io(io: VectorIO) -> VectorIO:
    """``io`` with every array :func:`~hmv_gym.physics.numerics.borrowed` (for the loops over the envs)."""
    return VectorIO(borrowed(io.actions), borrowed(io.resetting), borrowed(io.env_cycle), borrowed(io.env_design),
                    borrowed(io.clipped), borrowed(io.controls), borrowed(io.out), borrowed(io.done),
                    borrowed(io.counts), borrowed(io.obs_out))  # fmt: skip


@jit
def observe(
    obs: np.ndarray, i: int, ep: Kernel, s: Kernel, table: np.ndarray, index: np.ndarray, p: Kernel
) -> None:  # fmt: skip
    """Write the observation of one env into row ``i`` of the float32 ``obs`` (``contract.OBSERVATION``).

    ``p`` is the design's parameter record: the scales are its engine's maximum speed, its relief
    pressure, its oil's limits (``contract.observation_scales`` gives the same numbers).
    ``ep.ref_mps`` is the trace at ``ep.t_s`` and ``ep.trace_k`` its interval (both kept by the
    kernels); the row is written in place, no view of it made (a view costs two atomic
    reference-count updates, which the cores contend for).
    """
    c = ep.cycle
    t = ep.t_s
    kt = ep.trace_k
    duration = cycle_duration(table, index, c)
    w_max, p_max = p.engine.max_speed_rad_s, p.hydraulics.relief_pressure_pa
    t_amb, t_max = p.thermal.ambient_temp_k, p.thermal.max_temp_k
    obs[i, Obs.speed] = s.w8 * p.vehicle.r_over_i / SPEED_SCALE_M_S
    obs[i, Obs.ref_speed_now] = ep.ref_mps / SPEED_SCALE_M_S
    kp = kt
    for m in range(len(PREVIEW_S)):
        v, kp = trace_near(table, index, c, 1, t + PREVIEW_S[m], kp)
        obs[i, Obs.ref_speed_plus_1s + m] = v / SPEED_SCALE_M_S
    obs[i, Obs.engine_speed] = s.w1 / w_max
    obs[i, Obs.carrier_speed] = s.wc / w_max
    obs[i, Obs.output_speed] = s.w8 * p.variator.k / w_max
    obs[i, Obs.p1] = s.p1 / p_max
    obs[i, Obs.p2] = s.p2 / p_max
    obs[i, Obs.oil_temp] = (s.oil_temp_k - t_amb) / (t_max - t_amb)
    obs[i, Obs.valve_position] = s.valve
    obs[i, Obs.last_throttle] = ep.last_throttle
    obs[i, Obs.grade] = trace_near(table, index, c, 2, t, kt)[0] / GRADE_SCALE
    obs[i, Obs.cycle_fraction] = t / duration if duration > 0.0 else 1.0
    for m in range(obs.shape[1]):
        obs[i, m] = min(max(obs[i, m], OBS_LOW[m]), OBS_HIGH[m])


# --- episodes -----------------------------------------------------------------------------------


@jit
def summary_values(episodes: np.ndarray, i: int, out: np.ndarray) -> None:
    """Copy what the summary of env ``i``'s episode reads into ``out``: :data:`SUMMARY_FIELDS`, then its book.

    One compiled call and one ``tolist`` instead of a Python read per field of a numpy record
    (half a microsecond each). The counts and flags come out as floats, exact (counts below 2**53).
    """
    ep = episodes[i]
    k = 0
    for name in literal_unroll(SUMMARY_FIELDS):
        out[k] = ep[name]
        k += 1
    for name in literal_unroll(BOOK_NAMES):
        out[k] = ep.total[name]
        k += 1


@jit
def start_env(
    ep: Kernel, r: Kernel, table: np.ndarray, index: np.ndarray, k: Kernel, p: Kernel, obs: np.ndarray, i: int
) -> None:  # fmt: skip
    """Finish the reset of one env (episode record ``ep``, physics row ``r``): first J2951 sample, observation ``i``."""
    s = r.state
    vk = p.vehicle
    v = s.w8 * vk.r_over_i
    ep.max_oil_k = s.oil_temp_k
    ep.max_engine_rad_s = s.w1
    ep.ref_mps = trace_at(table, index, ep.cycle, 1, ep.t_s)
    ep.trace_k = 0
    ep.last_valve = s.valve
    j2951_push(ep, v, ep.ref_mps, k.dt, vk.coast_a_n, vk.coast_b_n_s_m, vk.coast_c_n_s2_m2,
               EFFECTIVE_MASS_FACTOR * vk.mass_kg)  # fmt: skip
    observe(obs, i, ep, s, table, index, p)


@jit
def restart_refused(
    mask: np.ndarray, env_cycle: np.ndarray, env_design: np.ndarray, index: np.ndarray, params: np.ndarray
) -> int:  # fmt: skip
    """-1, or the first env in ``mask`` whose cycle or design index is out of range (a restart must refuse it)."""
    for i in range(mask.shape[0]):
        if mask[i] and not (0 <= env_cycle[i] < index.shape[0] and 0 <= env_design[i] < params.shape[0]):
            return i
    return -1


@jit
def restart_env(i: int, c: int, d: int, st: BatchState, pr: BatchParams) -> None:
    """Start a new episode of env ``i`` on cycle ``c`` with design ``d`` (indices checked by the caller).

    The episode record zeroed (``st.raw``: the records as bytes, one row per env), the physics row put at
    the cycle's start speed (:func:`~hmv_gym.physics.powertrain.reset_row`), then :func:`start_env`.
    """
    st.raw[i, :] = 0  # every field zero, as np.zeros makes them
    st.episodes[i].cycle = c
    st.rows[i].design = d
    reset_row(st.rows[i], pr.table[pr.cycle_rows[c, 0], 1], pr.designs[d])
    start_env(st.episodes[i], st.rows[i], pr.table, pr.cycle_rows, pr.rules[0], pr.designs[d], st.obs, i)


@jit
def restart_kernel(
    mask: np.ndarray, env_cycle: np.ndarray, env_design: np.ndarray, st: BatchState, pr: BatchParams
) -> int:  # fmt: skip
    """Start new episodes for the envs in ``mask``: env ``i`` on cycle ``env_cycle[i]`` with design ``env_design[i]``.

    Returns -1, or the first env in ``mask`` whose cycle or design index is out of range, and then
    changes nothing (:func:`restart_refused`); each env by :func:`restart_env`.
    """
    bad = restart_refused(mask, env_cycle, env_design, pr.cycle_rows, pr.designs)
    if bad >= 0:
        return bad
    for i in range(mask.shape[0]):
        if mask[i]:
            restart_env(i, env_cycle[i], env_design[i], borrow_state(st), borrow_params(pr))
    return -1


@jit
def episode_env_step(
    r: Kernel, ep: Kernel, throttle: float, valve: float, p: Kernel, table: np.ndarray, index: np.ndarray,
    k: Kernel, obs: np.ndarray, i: int,
) -> None:  # fmt: skip
    """Advance one env (physics row ``r``, episode record ``ep``, observation row ``obs[i]``) by one control step."""
    s = r.state
    c = ep.cycle
    dt = k.dt
    t = ep.t_s
    t1 = t + dt
    kt = ep.trace_k
    vk = p.vehicle
    v0 = s.w8 * vk.r_over_i
    ref, k1 = trace_near(table, index, c, 1, t1, kt)  # the trace at the step's end
    brake = auto_brake(k, vk, v0, ep.ref_mps, ref, throttle)
    ep.brake_n = brake
    grade = trace_near(table, index, c, 2, t + 0.5 * dt, kt)[0]
    step_env(r, throttle, valve, brake, grade, dt, int(k.n_sub), p)

    ep.t_s = t1
    ep.trace_k = k1
    ep.steps += 1
    v1 = s.w8 * vk.r_over_i
    ep.ref_mps = ref
    lo, hi = trace_range(table, index, c, t1 - k.band_time_s, t1 + k.band_time_s, k1)
    violation, outside, excused = band_check(k, v1, lo, hi, throttle)
    if outside:
        ep.outside_s += dt
        if not excused:
            ep.outside_counted_s += dt
    charged = outside and not (excused and k.excuse_full_throttle)
    b = r.book
    ep.reward = reward_parts(k, p, ep.parts, b.fuel_kg, violation, charged, r.out.stall_event, s.oil_temp_k, s.w1)

    ep.fuel_kg += b.fuel_kg
    ep.distance_m += 0.5 * (v0 + v1) * dt
    ep.max_oil_k = max(ep.max_oil_k, s.oil_temp_k)
    ep.max_engine_rad_s = max(ep.max_engine_rad_s, s.w1)
    ep.stalled = ep.stalled or s.stalled
    ep.overheated = ep.overheated or s.oil_temp_k > p.thermal.max_temp_k
    ep.last_throttle = throttle
    ep.shifts += r.out.shifts
    add_book(ep.total, b)
    accel = (v1 - v0) / dt
    if ep.steps >= 2 and max(v0, v1) > STOP_M_S:  # jerk from the second step on, while the car moves
        ep.jerk_sq_s += ((accel - ep.last_accel) / dt) ** 2 * dt
        ep.moving_s += dt
    ep.last_accel = accel
    ep.valve_travel += abs(valve - ep.last_valve)
    ep.last_valve = valve
    me_kg = EFFECTIVE_MASS_FACTOR * vk.mass_kg
    # SAE J2951 as WLTP applies it: while the car is slower than the trace at full throttle, the prescribed
    # speed stands in for the actual one (UN GTR No. 15, Annex B7 §7.1; docs/protocol.md)
    full_out = throttle >= k.full_throttle and v1 < ref
    v_rated = ref if (full_out and k.excuse_full_throttle) else v1
    j2951_push(ep, v_rated, ref, dt, vk.coast_a_n, vk.coast_b_n_s_m, vk.coast_c_n_s2_m2, me_kg)

    done = episode_end(k, p, ep, s, table, index)
    ep.terminated = done
    ep.episode_return += ep.reward
    if done:
        j2951_flush(ep, dt, vk.coast_a_n, vk.coast_b_n_s_m, vk.coast_c_n_s2_m2, me_kg)
        ep.done = True
    observe(obs, i, ep, s, table, index, p)


@jit
def _step_env_i(i: int, controls: np.ndarray, info: np.ndarray, st: BatchState, pr: BatchParams) -> None:
    """:func:`episode_env_step` of env ``i``, and its info row if ``info`` has rows.

    The records are taken inside: a parallel loop cannot take them. Env ``i``'s design
    (``rows[i].design``) picks its parameter and episode records.
    """
    rows, episodes = st.rows, st.episodes
    d = rows[i].design
    episode_env_step(rows[i], episodes[i], controls[i, 0], controls[i, 1], pr.designs[d], pr.table, pr.cycle_rows,
                     pr.rules[0], st.obs, i)  # fmt: skip
    if info.shape[0] > 0:
        gather(rows[i], episodes[i], pr.designs[d].vehicle.r_over_i, info[i])


# The loops over the envs hand each env's step borrowed views of their arrays (numerics.borrowed): the
# reference counts numba keeps on arrays passed to a compiled function, an atomic update each, took a fifth
# of the serial step's time (benchmarks/profile_kernels.py).
# Two loops over the envs with distinct names (numba's disk cache is keyed by the function's name,
# so one function compiled twice would load the serial build for both).
@jit
def episode_step_kernel(
    active: np.ndarray, controls: np.ndarray, info: np.ndarray, st: BatchState, pr: BatchParams
) -> None:  # fmt: skip
    """Advance every active env by one control step (serial loop; small batches).

    ``controls`` (n_envs, 2): throttle and valve-17 command in [0, 1]; ``info`` (n_envs or 0,
    ``INFO_WIDTH``): the envs' info rows (:func:`hmv_gym.envs.info.gather`), or none.
    """
    for i in range(active.shape[0]):
        if active[i]:
            _step_env_i(i, borrowed(controls), borrowed(info), borrow_state(st), borrow_params(pr))


@jit_parallel
def episode_step_kernel_parallel(
    active: np.ndarray, controls: np.ndarray, info: np.ndarray, st: BatchState, pr: BatchParams
) -> None:  # fmt: skip
    """Advance every active env by one control step (parallel loop over the cores; large batches)."""
    for i in numba.prange(active.shape[0]):
        if active[i]:
            _step_env_i(i, borrowed(controls), borrowed(info), borrow_state(st), borrow_params(pr))


@jit
def vector_refused(io: VectorIO, pr: BatchParams) -> int:
    """-1, or why the vector step must refuse (:func:`vector_step_kernel`).

    ``2 * row + column`` of the first action entry that is not finite, or ``2 * n_envs + i`` for the
    first env ``i`` to be reset whose cycle or design index is out of range.
    """
    n = io.actions.shape[0]
    bad = first_non_finite(io.actions)
    if bad >= 0:
        return bad
    bad = restart_refused(io.resetting, io.env_cycle, io.env_design, pr.cycle_rows, pr.designs)
    return -1 if bad < 0 else 2 * n + bad


@jit
def _vector_env_i(i: int, io: VectorIO, st: BatchState, pr: BatchParams) -> None:
    """Env ``i``'s part of :func:`vector_step_kernel`, on the core that steps it.

    Its action mapped and counted, then the env reset (its episode ended last step; the action
    ignored, the count restarted) or stepped, and its outputs and observation written.
    """
    thr, c0 = action_to_control(io.actions[i, 0])
    valve, c1 = action_to_control(io.actions[i, 1])
    io.controls[i, 0] = thr
    io.controls[i, 1] = valve
    rows, out = st.rows, io.out
    ep = st.episodes[i]
    if io.resetting[i]:
        restart_env(i, io.env_cycle[i], io.env_design[i], st, pr)
        io.clipped[i] = 0
        out[VECTOR_REWARD, i] = 0.0
        out[VECTOR_FUEL_G, i] = 0.0
        out[VECTOR_RESIDUAL, i] = 0.0
        io.done[i] = False
    else:
        io.clipped[i] += c0 + c1
        d = rows[i].design
        episode_env_step(rows[i], ep, thr, valve, pr.designs[d], pr.table, pr.cycle_rows, pr.rules[0], st.obs, i)
        out[VECTOR_REWARD, i] = ep.reward
        out[VECTOR_FUEL_G, i] = rows[i].book.fuel_kg * 1.0e3
        out[VECTOR_RESIDUAL, i] = rows[i].book.residual_j
        io.done[i] = ep.terminated
    out[VECTOR_SPEED, i] = rows[i].state.w8 * pr.designs[rows[i].design].vehicle.r_over_i
    out[VECTOR_REF_SPEED, i] = ep.ref_mps
    io.counts[i] = io.clipped[i]
    for m in range(st.obs.shape[1]):
        io.obs_out[i, m] = st.obs[i, m]


# The vector env's whole step in one call, the serial and the parallel loop: each env's action, reset,
# step and outputs on the core that owns the env (the outputs read and copied afterwards in Python
# cost a cache line from the other core per env: docs/performance.md).
@jit
def vector_step_kernel(io: VectorIO, st: BatchState, pr: BatchParams) -> int:
    """One step of the vector env with next-step autoreset; -1, or a refusal before any change (:func:`vector_refused`).

    ``io`` (:class:`VectorIO`) holds the actions, the envs to reset and the outputs; every env's action
    is mapped onto ``io.controls`` and counted into ``io.clipped``.
    """
    bad = vector_refused(io, pr)
    if bad >= 0:
        return bad
    for i in range(io.actions.shape[0]):
        _vector_env_i(i, borrow_io(io), borrow_state(st), borrow_params(pr))
    return -1


@jit_parallel
def vector_step_kernel_parallel(io: VectorIO, st: BatchState, pr: BatchParams) -> int:
    """The same as :func:`vector_step_kernel`, its loop over the envs spread over the cores."""
    bad = vector_refused(io, pr)
    if bad >= 0:
        return bad
    for i in numba.prange(io.actions.shape[0]):
        _vector_env_i(i, borrow_io(io), borrow_state(st), borrow_params(pr))
    return -1
