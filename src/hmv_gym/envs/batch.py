"""``DriveBatch``: episodes of ``n_envs`` cars on drive cycles, stepped by one compiled call.

Both environments are thin shells around this class: the single env is a
``DriveBatch`` of one, the vector env one of N. It owns the physics core, the
cycle table (all cycles concatenated, an offset and length per cycle), the
per-env episode records and the output buffers the kernel writes.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping, Sequence
from typing import Any

import numba
import numpy as np

from hmv_gym import cycles as cycles_mod
from hmv_gym.envs.contract import OBS_DIM, VECTOR_OUTPUTS
from hmv_gym.envs.info import INFO_WIDTH, info_from_values
from hmv_gym.envs.kernel import (
    EPISODE_DTYPE,
    SUMMARY_FIELDS,
    BatchParams,
    BatchState,
    VectorIO,
    episode_step_kernel,
    episode_step_kernel_parallel,
    restart_kernel,
    summary_values,
    vector_step_kernel,
    vector_step_kernel_parallel,
)
from hmv_gym.envs.rules import EpisodeParams, episode_kernel, episode_params, standing_cost
from hmv_gym.envs.table import cycle_table
from hmv_gym.metrics import j2951_ratings
from hmv_gym.physics.base import FieldView
from hmv_gym.physics.energy import BOOK_NAMES, shares
from hmv_gym.physics.model import Powertrain, check_assignment
from hmv_gym.physics.numerics import PARALLEL_MIN_ENVS
from hmv_gym.physics.params import PowertrainParams, load_params
from hmv_gym.traces import Cycle
from hmv_gym.units import ZERO_CELSIUS_K, co2_g_per_km, fuel_l_per_100km, mpg_us

CycleLike = str | Cycle


def require_variator(batch: DriveBatch, who: str) -> None:
    """Refuse a reference drivetrain in the variator's environments (HMVariator-v0 and its vector forms)."""
    if batch.params.drivetrain != "variator":
        raise ValueError(
            f"{who}: drivetrain = {batch.params.drivetrain!r}: this environment is the variator's; drive the "
            "reference drivetrains with 'hmv-gym simulate --drivetrain NAME' or hmv_gym.envs.batch.DriveBatch"
        )


class DriveBatch:
    """``n_envs`` episodes; env ``i`` drives ``cycles[env_cycle[i]]`` with the design ``designs[env_design[i]]``.

    By default there is one design (``config``) and env ``i`` drives ``cycles[i % len(cycles)]``;
    :meth:`set_cycles` and :meth:`set_designs` take any assignment, so one batch can drive a set of
    (design, cycle) pairs in one compiled call (:func:`hmv_gym.protocol.evaluation.passive_drives`).
    """

    def __init__(
        self,
        n_envs: int,
        cycles: CycleLike | Sequence[CycleLike] = "wltc_3b",
        dt: float = 0.1,
        config: Any = None,
        episode: EpisodeParams | Mapping[str, Any] | None = None,
        keep_info: bool = False,
    ) -> None:
        """Build the batch; ``config`` as accepted by :func:`~hmv_gym.physics.params.load_params`.

        ``keep_info``: the compiled step also writes each env's ``info`` values (:meth:`step_info`
        needs them; the single env keeps them, the vector env builds its own arrays).
        """
        if isinstance(dt, bool) or not isinstance(dt, (int, float)) or not (0.01 <= dt <= 1.0) or not math.isfinite(dt):
            raise ValueError(f"dt = {dt!r}: expected a control step in seconds within [0.01, 1.0]")
        self.dt = float(dt)
        self.params: PowertrainParams = load_params(config)
        self.episode_params = episode_params(episode)
        self.pt = Powertrain(self.params, n_envs)
        self.n_envs = self.pt.n_envs
        self.n_sub = self.pt.substeps(self.dt)
        self._k_ep = episode_kernel(self.episode_params, self.dt, self.n_sub)  # the rules' record (one)
        self.episodes = np.zeros(self.n_envs, dtype=EPISODE_DTYPE)
        self.obs = np.zeros((self.n_envs, OBS_DIM), dtype=np.float32)
        self.controls = np.zeros((self.n_envs, 2))  # throttle, valve-17 command of the next step
        self.info = np.zeros((self.n_envs if keep_info else 0, INFO_WIDTH))  # each env's info values, or none
        self.env_design = np.zeros(self.n_envs, dtype=np.int64)  # each env's design from its next reset on
        self._all_active = np.ones(self.n_envs, dtype=np.bool_)  # every env (never changed)
        self.set_cycles(cycles)

    def __getstate__(self) -> dict[str, Any]:
        state = self.__dict__.copy()
        del state["_step_args"]
        del state["_kernel"]
        del state["_vector_kernel"]
        del state["_step_all"]
        del state["_step_all_args"]
        del state["state"]
        del state["setup"]
        del state["_summary_values"]
        return state

    def __setstate__(self, state: dict[str, Any]) -> None:
        self.__dict__.update(state)
        self._bind()

    # Views of the episode records (fields of ``episodes``).
    totals = FieldView("episodes", "total", "The energy book of every env's episode so far.")
    reward = FieldView("episodes", "reward", "Reward of every env's last step.")
    parts = FieldView("episodes", "parts", "Reward parts of every env's last step, shape (n_envs, len(REWARD_PARTS)).")
    terminated = FieldView("episodes", "terminated", "Whether every env's last step ended its episode.")
    brake_n = FieldView("episodes", "brake_n", "Friction brake force of every env's last step (N).")

    # --- cycles ---------------------------------------------------------------------------
    def set_cycles(
        self, cycles: CycleLike | Sequence[CycleLike], assignment: Sequence[int] | np.ndarray | None = None
    ) -> None:
        """Replace the cycle table; env ``i`` drives ``cycles[assignment[i]]`` (default ``i % len(cycles)``).

        Takes effect for each env at its next reset (``env_cycle`` may also be changed in place
        between resets).
        """
        items = [cycles] if isinstance(cycles, (str, Cycle)) or not isinstance(cycles, Sequence) else list(cycles)
        if not items:
            raise ValueError("cycle: expected a cycle or a non-empty list of cycles")
        env_cycle = _assignment("set_cycles", assignment, self.n_envs, len(items))
        self.cycles = [cycles_mod.load(c) for c in items]
        self.env_cycle = env_cycle
        self._table, self._index = cycle_table(
            self.cycles, [standing_cost(c, self.episode_params) for c in self.cycles]
        )
        self._bind()

    def set_designs(self, designs: Sequence[Any], assignment: Sequence[int] | np.ndarray | None = None) -> None:
        """Drive several parameter sets: env ``i`` gets ``designs[assignment[i]]`` (default ``i % len(designs)``).

        Each design is anything :func:`~hmv_gym.physics.params.load_params` accepts; all share the
        batch's drivetrain and substep. ``params`` becomes the first design. Every env is reset
        (an episode must not change its car halfway); ``env_design`` may be changed in place
        between resets. Nothing changes if a design or the assignment is refused.
        """
        env_design = _assignment("set_designs", assignment, self.n_envs, len(designs))
        self.pt.set_designs(designs, env_design)
        self.params = self.pt.params
        self.env_design = env_design
        self._bind()
        self.reset()

    def cycle_of(self, i: int) -> Cycle:
        """The cycle env ``i`` is driving."""
        return self.cycles[int(self.episodes["cycle"][i])]

    # --- episodes -------------------------------------------------------------------------
    def reset(self, mask: np.ndarray | None = None) -> None:
        """Start new episodes for the envs in ``mask`` (all by default): at rest, or moving with the trace."""
        mask = self._all_active if mask is None else np.asarray(mask, dtype=np.bool_)
        if mask.shape != (self.n_envs,):
            raise ValueError(f"DriveBatch.reset: mask has shape {mask.shape}, expected ({self.n_envs},)")
        self._check_assignments()
        bad = restart_kernel(mask, self.env_cycle, self.env_design, self.state, self.setup)
        if bad >= 0:
            self.refuse_restart(bad)

    def _assignments(self) -> list[tuple[str, Any, int]]:
        return [("env_cycle", self.env_cycle, len(self.cycles)), ("env_design", self.env_design, len(self.pt.designs))]

    def _check_assignments(self) -> None:
        """``env_cycle`` and ``env_design`` must be int64 arrays of one index per env (their range: the kernels)."""
        for name, value, count in self._assignments():
            if not (isinstance(value, np.ndarray) and value.dtype == np.int64 and value.shape == (self.n_envs,)):
                raise ValueError(
                    f"DriveBatch.reset: {name} = {value!r}, expected an int64 array of {self.n_envs} indices in "
                    f"[0, {count - 1}]"
                )

    def refuse_restart(self, env: int) -> None:
        """Raise the error for env ``env``, to be reset, whose cycle or design index is out of range."""
        checked = self._assignments()
        name, value, count = checked[0] if not 0 <= self.env_cycle[env] < len(self.cycles) else checked[1]
        raise ValueError(
            f"DriveBatch.reset: {name}[{env}] = {value[env]}, expected an index in [0, {count - 1}] "
            f"(env {env} is to be reset)"
        )

    def _bind(self) -> None:
        """Collect the kernel's persistent arguments once."""
        pt = self.pt
        k = pt.kernel
        parallel = self.n_envs >= PARALLEL_MIN_ENVS
        self._kernel = episode_step_kernel_parallel if parallel else episode_step_kernel
        self._vector_kernel = vector_step_kernel_parallel if parallel else vector_step_kernel
        raw = self.episodes.view(np.uint8).reshape(self.n_envs, -1)  # the records as raw bytes
        self.state = BatchState(pt.rows, self.episodes, raw, self.obs)
        self.setup = BatchParams(k.params, self._table, self._index, self._k_ep)
        self._step_args = (self.controls, self.info, self.state, self.setup)
        self._step_all_args = (self._all_active, *self._step_args)
        self._step_all: Any = None  # the compiled step's entry point, resolved at the first step_all()
        self._summary_out = np.zeros(len(SUMMARY_FIELDS) + len(BOOK_NAMES))  # what summary() reads, gathered
        self._summary_values: Any = None  # the compiled gather's entry point, resolved at the first summary()

    def step(self, throttle: np.ndarray, valve: np.ndarray, active: np.ndarray) -> None:
        """One control step of the active envs; inputs are float64 arrays in [0, 1], shape (n_envs,)."""
        self.controls[:, 0] = throttle
        self.controls[:, 1] = valve
        self.step_controls(active)

    def step_controls(self, active: np.ndarray) -> None:
        """One control step of the ``active`` envs with the controls already written into ``self.controls``."""
        self._kernel(active, *self._step_args)

    def step_autoreset(
        self, actions: np.ndarray, resetting: np.ndarray, clipped: np.ndarray, out: np.ndarray, done: np.ndarray,
        counts: np.ndarray, obs: np.ndarray,
    ) -> int:  # fmt: skip
        """The vector env's step in one compiled call (:func:`~hmv_gym.envs.kernel.vector_step_kernel`).

        ``actions`` (n_envs, 2), float32 or float64, in the action box's units: every env's action is
        mapped onto :attr:`controls` and counted into ``clipped``; the envs in ``resetting`` start a new
        episode (their action ignored, their count restarted), the others take a control step. Writes
        ``out`` (``VECTOR_OUTPUTS`` x n_envs), ``done``, ``counts`` and ``obs`` (a copy of :attr:`obs`).
        Returns -1, or, refusing before any change, ``2 * row + column`` of an action entry that is not
        finite, or ``2 * n_envs + i`` for an env ``i`` to be reset whose index is out of range.
        """
        n = self.n_envs
        shapes = (("actions", actions, (n, 2)), ("resetting", resetting, (n,)), ("clipped", clipped, (n,)),
                  ("out", out, (len(VECTOR_OUTPUTS), n)), ("done", done, (n,)), ("counts", counts, (n,)),
                  ("obs", obs, (n, OBS_DIM)))  # fmt: skip
        for name, array, shape in shapes:
            if array.shape != shape:  # the kernel writes them unchecked
                raise ValueError(f"DriveBatch.step_autoreset: {name} has shape {array.shape}, expected {shape}")
        self._check_assignments()
        io = VectorIO(actions, resetting, self.env_cycle, self.env_design, clipped, self.controls, out, done, counts,
                      obs)  # fmt: skip
        return int(self._vector_kernel(io, self.state, self.setup))

    @property
    def episode_kernel_records(self) -> np.ndarray:
        """The episode rules' record (one; the band, the weights, the brake, the control step)."""
        return self._k_ep

    def step_all(self) -> None:
        """One control step of every env with the controls already written into ``self.controls``.

        Calls the compiled step's entry point for exactly these arguments' types, which skips
        numba's dispatch on the types (about 1 µs of the single env's step); only for arrays the
        batch owns and never replaces.
        """
        if self._step_all is None:
            self._step_all = self._kernel.compile(tuple(numba.typeof(a) for a in self._step_all_args))
        self._step_all(*self._step_all_args)

    def drive_whole(self, kernel: Any, args: tuple[Any, ...] = (), mask: np.ndarray | None = None) -> None:
        """Reset the envs in ``mask`` (all by default) and drive each whole episode in one compiled call.

        ``kernel(mask, state, setup, *args)`` is a policy's whole-drive loop over the batch's records
        (:class:`~hmv_gym.envs.kernel.BatchState`, :class:`~hmv_gym.envs.kernel.BatchParams`), which
        steps each env with :func:`~hmv_gym.envs.kernel.episode_env_step` to the end of its episode;
        :func:`hmv_gym.policies.passive.drive` is the passive driver's.
        """
        mask = np.ones(self.n_envs, dtype=np.bool_) if mask is None else np.asarray(mask, dtype=np.bool_)
        self.reset(mask)
        kernel(mask, self.state, self.setup, *args)

    def overall_ratio(self) -> np.ndarray:
        """Every env's engine speed per wheel speed now: the held ratio K i_fd, or the gear's or belt's."""
        d = self.pt.rows["design"]
        if self.params.drivetrain == "variator":
            return np.array([design.overall_ratio for design in self.pt.designs])[d]
        return self.pt.state["ratio"] * self.pt.kernel.params["vehicle"]["final_drive_ratio"][d]

    def pedal_power_w(self) -> float:
        """The power the accelerator demands at its stop with the CVT (drive-by-wire; design 0's); 0 otherwise."""
        return float(self.pt.kernel.params[0]["cvt"]["max_power_w"]) if self.params.drivetrain == "cvt" else 0.0

    # --- reporting ------------------------------------------------------------------------
    def ref_speed(self, i: int) -> float:
        """Trace speed (m/s) of env ``i`` now."""
        return float(self.episodes["ref_mps"][i])

    def step_info(self, i: int) -> dict[str, Any]:
        """The per-step ``info`` of env ``i`` (SI units; see the env docstring); needs ``keep_info``."""
        if self.info.shape[0] == 0:
            raise RuntimeError("DriveBatch.step_info: built with keep_info=False, so no info values are kept")
        return info_from_values(self.info[i].tolist())

    def summary(self, i: int) -> dict[str, Any]:
        """The episode summary of env ``i`` (complete once its episode has ended)."""
        n_envs = self.n_envs
        if isinstance(i, bool) or not isinstance(i, (int, np.integer)) or not -n_envs <= i < n_envs:
            raise ValueError(f"DriveBatch.summary: env {i!r}, expected an index in [0, {n_envs - 1}]")
        i = int(i) % n_envs  # the compiled gather reads the record unchecked
        if self._summary_values is None:  # the compiled gather's entry point for exactly these argument types
            self._summary_values = summary_values.compile(
                (numba.typeof(self.episodes), numba.int64, numba.typeof(self._summary_out))
            )
        self._summary_values(self.episodes, i, self._summary_out)
        values = self._summary_out.tolist()
        n = len(SUMMARY_FIELDS)
        (t_s, fuel, dist, outside, counted, max_oil_k, max_w1, stalled, overheated, steps, shifts, jerk_sq_s, moving_s,
         valve_travel) = values[: n - 10]  # fmt: skip
        total = dict(zip(BOOK_NAMES, values[n:], strict=True))
        cyc = self.cycles[int(self.episodes["cycle"][i])]
        return {
            "cycle": cyc.name,
            "duration_s": round(t_s, 6),  # the sum of the steps, to a microsecond (not 1368.9999999998504)
            "completed": t_s >= cyc.duration_s - 1.0e-9,
            "fuel_g": fuel * 1.0e3,
            "distance_km": dist / 1.0e3,
            "target_distance_km": cyc.distance_m / 1.0e3,
            "fuel_l_per_100km": fuel_l_per_100km(fuel, dist),
            "fuel_mpg_us": mpg_us(fuel_l_per_100km(fuel, dist)),
            "co2_g_per_km": co2_g_per_km(fuel, dist),
            "time_outside_band_s": counted,
            "time_outside_band_total_s": outside,
            "j2951": j2951_ratings(values[n - 10 : n]),  # J2951_TOTALS
            "relief_j": total["relief_j"],
            "valve17_j": total["valve17_j"],
            "max_oil_temp_c": max_oil_k - ZERO_CELSIUS_K,
            "max_engine_rpm": max_w1 * 30.0 / math.pi,
            "stalled": stalled != 0.0,
            "overheated": overheated != 0.0,
            "energy": total,
            "energy_shares": shares(total),
            "steps": int(steps),
            "drivetrain": self.params.drivetrain,
            "shifts": int(shifts),
            "drivability": {
                "rms_jerk_m_s3": math.sqrt(jerk_sq_s / moving_s) if moving_s > 0.0 else 0.0,
                "valve_strokes_per_km": valve_travel / (dist / 1.0e3) if dist > 0.0 else 0.0,
            },
        }

    def describe(self) -> dict[str, Any]:
        """The configuration of the batch, for run folders and leaderboards (``designs`` if there are several)."""
        out = {
            "dt": self.dt,
            "substeps": self.n_sub,
            "cycles": [c.name for c in self.cycles],
            "params": self.params.to_dict(),
            "episode_params": dataclasses.asdict(self.episode_params),
        }
        if len(self.pt.designs) > 1:
            out["designs"] = [d.to_dict() for d in self.pt.designs]
        return out


def _assignment(who: str, assignment: Sequence[int] | np.ndarray | None, n_envs: int, count: int) -> np.ndarray:
    """Each env's index into a list of ``count`` items (default ``i % count``), checked."""
    if count < 1:
        raise ValueError(f"DriveBatch.{who}: the list is empty, expected at least one item")
    if assignment is None:
        return np.arange(n_envs, dtype=np.int64) % count
    return check_assignment(f"DriveBatch.{who}", assignment, n_envs, count)
