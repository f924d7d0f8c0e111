"""``Powertrain``: the batched physics core that the envs, the baselines and the docs drive.

It owns the parameter set, the engine map and the per-env state arrays, and
steps all envs with one call of the compiled kernel
(:func:`hmv_gym.physics.powertrain.step_kernel`). Inputs are arrays of shape
``(n_envs,)``; every output is a structured array of the same shape.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from hmv_gym.physics.automatic import automatic_kernel
from hmv_gym.physics.base import FieldView
from hmv_gym.physics.converter import converter_kernel
from hmv_gym.physics.cvt import cvt_kernel, optimal_line
from hmv_gym.physics.engine import EngineMap, engine_kernel, load_engine_map
from hmv_gym.physics.hydraulics import hydraulic_kernel
from hmv_gym.physics.numerics import PARALLEL_MIN_ENVS
from hmv_gym.physics.params import PowertrainParams, load_params
from hmv_gym.physics.powertrain import PARAMS_DTYPE, ROW_DTYPE, reset_kernel, step_kernel, step_kernel_parallel
from hmv_gym.physics.thermal import thermal_kernel
from hmv_gym.physics.variator import variator_kernel
from hmv_gym.physics.vehicle import vehicle_kernel


def _inputs(name: str, value: np.ndarray | float, n: int, low: float, high: np.ndarray | float) -> np.ndarray:
    arr = np.asarray(value, dtype=np.float64)
    if arr.ndim == 0:
        arr = np.full(n, float(arr))
    if arr.shape != (n,):
        raise ValueError(f"Powertrain.step: {name} has shape {arr.shape}, expected ({n},) or a scalar")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"Powertrain.step: {name} = {arr!r} contains NaN or inf, expected finite values")
    return np.clip(arr, low, high)


@dataclass(frozen=True)
class KernelView:
    """Everything the compiled kernels read besides the env rows, built in one place.

    ``params``: the parameter records (an array of :data:`PARAMS_DTYPE`, one record per design,
    one unless :meth:`Powertrain.set_designs` gave several), the engine map's tables inside each
    (field ``engine_map``, :meth:`EngineMap.kernel_record`).
    """

    params: np.ndarray


def kernel_view(params: PowertrainParams, engine_map: EngineMap) -> KernelView:
    """The kernels' view of ``params`` and ``engine_map``."""
    return KernelView(kernel_params(params, engine_map))


def kernel_params(
    params: PowertrainParams, engine_map: EngineMap | None = None, lines: dict[Any, Any] | None = None
) -> np.ndarray:
    """The kernels' view of ``params``: a one-element record array of ``PARAMS_DTYPE``.

    The CVT's ratio control needs the engine's optimal operating line, hence ``engine_map``
    (by default the one ``params`` names); ``lines``, if given, keeps the lines computed, by map
    and speeds, for the next call (building many designs on one map).
    """
    if engine_map is None:
        engine_map = load_engine_map(params.engine.fuel_map_csv, params.engine.curves_csv)
    rec = np.zeros(1, dtype=PARAMS_DTYPE)
    rec["engine"] = engine_kernel(params.engine)
    rec["variator"] = variator_kernel(params.variator)
    rec["hydraulics"] = hydraulic_kernel(params.hydraulics)
    rec["thermal"] = thermal_kernel(params.thermal)
    rec["vehicle"] = vehicle_kernel(params.vehicle)
    rec["solver"]["max_passes"] = params.solver.max_active_set_passes
    rec["drivetrain"] = params.drivetrain_code
    rec["converter"] = converter_kernel(params.converter)
    rec["automatic"] = automatic_kernel(params.automatic)
    e = params.engine
    line = None
    if lines is not None:
        key = (id(engine_map), e.idle_speed_rad_s, e.rated_speed_rad_s)
        if key not in lines:
            lines[key] = optimal_line(engine_map, e.idle_speed_rad_s, e.rated_speed_rad_s)
        line = lines[key]
    rec["cvt"] = cvt_kernel(params.cvt, engine_map, e.idle_speed_rad_s, e.rated_speed_rad_s, line)
    rec["engine_map"] = engine_map.kernel_record()
    return rec


def check_assignment(who: str, assignment: Any, n_envs: int, count: int) -> np.ndarray:
    """``assignment`` as ``n_envs`` int64 indices into a list of ``count`` items, or a one-line error naming it."""
    a = np.asarray(assignment)
    if a.shape != (n_envs,) or a.dtype.kind not in "iu" or (a.size > 0 and (a.min() < 0 or a.max() >= count)):
        raise ValueError(f"{who}: assignment = {assignment!r}, expected {n_envs} integers in [0, {count - 1}]")
    return a.astype(np.int64)


class Powertrain:
    """Engine, variator and vehicle for ``n_envs`` independent envs.

    ``rows`` is the structured array the kernels advance (one row per env,
    :data:`~hmv_gym.physics.powertrain.ROW_DTYPE`); ``state``, ``book`` and
    ``out`` are views of its fields (see
    :data:`~hmv_gym.physics.powertrain.STATE_DTYPE`,
    :data:`~hmv_gym.physics.energy.BOOK_DTYPE`,
    :data:`~hmv_gym.physics.powertrain.OUT_DTYPE`). ``book`` and ``out`` are
    overwritten by every :meth:`step`; copy them to keep them.
    """

    def __init__(
        self,
        params: PowertrainParams | dict | str | None = None,
        n_envs: int = 1,
        engine_map: EngineMap | None = None,
    ) -> None:
        """Build the core; ``params`` as accepted by :func:`~hmv_gym.physics.params.load_params`."""
        if isinstance(n_envs, bool) or not isinstance(n_envs, (int, np.integer)) or n_envs < 1:
            raise ValueError(f"Powertrain: n_envs = {n_envs!r}, expected an integer >= 1")
        self.params = load_params(params)
        self.n_envs = int(n_envs)
        p = self.params
        self.engine_map = engine_map or load_engine_map(p.engine.fuel_map_csv, p.engine.curves_csv)
        self.kernel = kernel_view(self.params, self.engine_map)
        self.designs = [self.params]
        self.engine_maps = [self.engine_map]
        self.rows = np.zeros(self.n_envs, dtype=ROW_DTYPE)
        self._inputs = np.zeros((self.n_envs, 4))
        self.reset()

    state = FieldView("rows", "state", "The state of every env (a view of ``rows``).")
    book = FieldView("rows", "book", "The energy book of every env's last step (a view of ``rows``).")
    out = FieldView("rows", "out", "The outputs of every env's last step (a view of ``rows``).")

    def set_designs(self, designs: Sequence[Any], assignment: Sequence[int] | np.ndarray) -> None:
        """Drive several parameter sets in this one batch: env ``i`` gets ``designs[assignment[i]]``.

        Each design is anything :func:`~hmv_gym.physics.params.load_params` accepts. All must have
        this core's drivetrain and substep (one compiled loop steps them all); ``params`` stays the
        first design, ``designs`` and ``engine_maps`` list them all. Takes effect at once; reset the
        envs whose design changed. Nothing changes if a design or the assignment is refused.
        """
        loaded = [load_params(d) for d in designs]
        if not loaded:
            raise ValueError("Powertrain.set_designs: designs is empty, expected at least one parameter set")
        for j, d in enumerate(loaded):
            if d.drivetrain != self.params.drivetrain or d.solver.substep_s != self.params.solver.substep_s:
                raise ValueError(
                    f"Powertrain.set_designs: design {j} has drivetrain {d.drivetrain!r} and substep "
                    f"{d.solver.substep_s!r} s, expected those of the batch ({self.params.drivetrain!r}, "
                    f"{self.params.solver.substep_s!r} s)"
                )
        a = check_assignment("Powertrain.set_designs", assignment, self.n_envs, len(loaded))
        maps: dict[tuple[Any, Any], EngineMap] = {}
        for d in loaded:
            key = (d.engine.fuel_map_csv, d.engine.curves_csv)
            if key not in maps:
                same = key == (self.params.engine.fuel_map_csv, self.params.engine.curves_csv)
                maps[key] = self.engine_map if same else load_engine_map(*key)
        engine_maps = [maps[(d.engine.fuel_map_csv, d.engine.curves_csv)] for d in loaded]
        lines: dict[Any, Any] = {}  # optimal operating lines by map and speeds, computed once each
        records = np.concatenate([kernel_params(d, m, lines) for d, m in zip(loaded, engine_maps, strict=True)])
        self.params, self.engine_map = loaded[0], engine_maps[0]
        self.designs, self.engine_maps = loaded, engine_maps
        self.kernel = KernelView(records)
        self.rows["design"] = a

    @property
    def design(self) -> np.ndarray:
        """Every env's design: the index of its parameter set in ``designs``."""
        return self.rows["design"]

    def reset(
        self, mask: np.ndarray | None = None, speed_m_s: np.ndarray | float = 0.0, *, check: bool = True
    ) -> None:  # fmt: skip
        """Put the envs in ``mask`` (all by default) at their start, the car at ``speed_m_s`` (m/s).

        At rest: engine at idle, valve 17 open. A moving start (a cycle that starts with the car
        moving) sets the output speed and puts the engine where the held carrier puts it (or the
        reference drivetrain's gear or belt), or at idle if that is higher, with valve 17 shut; one
        compiled call (:func:`~hmv_gym.physics.powertrain.reset_kernel`). With ``check=False`` and
        arrays for both, ``mask`` must be bool and ``speed_m_s`` float64, both of shape ``(n_envs,)``,
        the speeds finite and >= 0 (the envs pass their checked cycles' start speeds), and they go
        to the kernel unchecked.
        """
        if not check and isinstance(mask, np.ndarray) and isinstance(speed_m_s, np.ndarray):
            reset_kernel(self.rows, mask, speed_m_s, self.kernel.params)
            return
        n = self.n_envs
        chosen = np.ones(n, dtype=np.bool_) if mask is None else np.asarray(mask, dtype=np.bool_)
        if chosen.shape != (n,):
            raise ValueError(f"Powertrain.reset: mask has shape {chosen.shape}, expected ({n},)")
        v0 = np.ascontiguousarray(np.broadcast_to(np.asarray(speed_m_s, dtype=np.float64), (n,)))
        if np.any(~np.isfinite(v0[chosen])) or np.any(v0[chosen] < 0.0):
            raise ValueError(f"Powertrain.reset: speed_m_s = {speed_m_s!r}, expected finite values >= 0")
        reset_kernel(self.rows, chosen, v0, self.kernel.params)

    def step(
        self,
        throttle: np.ndarray | float,
        valve: np.ndarray | float,
        brake_n: np.ndarray | float = 0.0,
        grade: np.ndarray | float = 0.0,
        dt: float = 0.1,
        *,
        check: bool = True,
    ) -> np.ndarray:
        """Advance every env by ``dt`` seconds; returns the energy book of the step.

        ``throttle`` and ``valve`` (valve 17 command, 1 = open) are clipped to
        [0, 1], ``brake_n`` to [0, max_brake_force_n]. With ``check=False`` the
        inputs must already be float64 arrays of shape ``(n_envs,)`` in range
        (the envs validate once and skip the second check).
        """
        if check:
            n = self.n_envs
            throttle = _inputs("throttle", throttle, n, 0.0, 1.0)
            valve = _inputs("valve", valve, n, 0.0, 1.0)
            brake_n = _inputs("brake_n", brake_n, n, 0.0, self._max_brake_n())
            grade = _inputs("grade", grade, n, -1.0, 1.0)
            if not (isinstance(dt, (int, float)) and 1.0e-4 <= dt <= 10.0):
                raise ValueError(f"Powertrain.step: dt = {dt!r}, expected seconds in [1e-4, 10]")
        u = self._inputs
        u[:, 0] = throttle
        u[:, 1] = valve
        u[:, 2] = brake_n
        u[:, 3] = grade
        kernel = step_kernel_parallel if self.n_envs >= PARALLEL_MIN_ENVS else step_kernel
        k = self.kernel
        kernel(self.rows, u, k.params, float(dt), self.substeps(dt))
        return self.book

    def _max_brake_n(self) -> np.ndarray | float:
        if len(self.designs) == 1:
            return self.params.vehicle.max_brake_force_n
        return self.kernel.params["vehicle"]["max_brake_force_n"][self.rows["design"]]

    def substeps(self, dt: float) -> int:
        """Number of implicit substeps a control step ``dt`` is cut into."""
        return max(1, int(round(dt / self.params.solver.substep_s)))

    @property
    def speed_m_s(self) -> np.ndarray:
        """Vehicle speed (m/s) of every env."""
        return self.state["w8"] * self.kernel.params["vehicle"]["r_over_i"][self.rows["design"]]
