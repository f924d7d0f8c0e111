"""Stepped automatic transmission: gear set, mesh and spin losses, oil pump, shift and lock-up schedules.

docs/drivetrains.md, "Automatic". Between the torque converter's turbine and
the final drive sits an N-speed gear set of ratios ``g_1 > ... > g_N``
(turbine over output speed). Each gear passes torque with its own mesh
efficiency (a loss ``(1 - eta_k) |T_out|`` at the output), open clutches and
churning drag the input shaft (spin loss ``a + b wt``), and the engine drives
the transmission's oil pump (``a + b w1``).

Shift logic: a load-reserve schedule in the manner of EPA ALPHA's (Newman,
Kargul & Barba, "Development and testing of an automatic transmission shift
schedule algorithm for vehicle simulation", SAE 2015-01-1142), whose search
over a fuel cost is reduced here to its two constraints. ``P`` is the power
the accelerator demands (the engine's torque command times its speed). A
shift must be wanted both by ``P`` now and by ``P`` through a first-order
filter (``pedal_filter_s``), so that neither a brief change of the pedal nor
the driver's answer to a shift makes or undoes one (a kick-down, the
accelerator at its stop, acts at once):

* up one gear when the next gear keeps the engine at or above
  ``upshift_min_rpm`` and makes ``P`` with at most ``upshift_max_load`` of
  its full-load torque there (a torque reserve), or when the engine reaches
  ``upshift_max_rpm`` (full-throttle shifts near rated speed);
* down one gear when the engine falls below ``downshift_min_rpm``, or when
  ``P`` needs more than ``downshift_load`` of the full-load torque at the
  engine's speed now (a kick-down), unless the lower gear would put the engine within
  ``hysteresis_rpm`` of ``upshift_max_rpm``;
* at least ``min_gear_time_s`` between two shifts; the thresholds are set so
  that neither rule can undo the other (validated).

A shift is instantaneous: the oncoming clutch brings the turbine to the new
gear's speed within one substep, and the kinetic energy that costs is booked
as ``shift_j`` (the clutch's slip loss).

The default gear set is the Toyota U760E's (3.300, 1.900, 1.420, 1.000,
0.713, 0.608 with a 4.356 differential; Toyota service data), its ratios
multiplied by 4.356 / 2.4 so that on the default car's 2.4 final drive every
gear gives the U760E car's overall ratio.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import pairwise

import numpy as np

from hmv_gym.physics import base, engine
from hmv_gym.physics.numerics import jit
from hmv_gym.units import RPM_TO_RAD_S

MAX_GEARS = 12

_U760E = (3.300, 1.900, 1.420, 1.000, 0.713, 0.608)
_SCALE = 4.356 / 2.4


@dataclass(frozen=True)
class AutomaticParams:
    """Gear set, losses and schedules of the stepped automatic (SI; schedule speeds in rpm)."""

    gear_ratios: tuple[float, ...] = tuple(round(g * _SCALE, 4) for g in _U760E)  # turbine / output speed
    gear_efficiency: tuple[float, ...] = (0.97, 0.97, 0.97, 0.99, 0.97, 0.97)  # torque efficiency per gear
    spin_loss_nm: float = 1.0  # drag torque of open clutches and churning at the input, load-independent
    spin_loss_nm_s: float = 0.002  # ... and per rad/s of turbine speed (at reference viscosity)
    pump_loss_nm: float = 1.5  # the oil pump's torque on the engine, load-independent
    pump_loss_nm_s: float = 0.0025  # ... and per rad/s of engine speed
    upshift_min_rpm: float = 1250.0  # the next gear must keep the engine at least this fast (lugging limit)
    upshift_max_load: float = 0.7  # ... and make the demanded power with at most this share of full-load torque
    upshift_max_rpm: float = 5800.0  # up-shift here whatever the load (full-throttle shifts)
    downshift_min_rpm: float = 900.0  # down-shift below this engine speed
    downshift_load: float = 0.95  # ... or when the demand needs more than this share of full-load torque
    hysteresis_rpm: float = 200.0  # a load down-shift must leave the engine this far below upshift_max_rpm
    min_gear_time_s: float = 1.0  # dwell between two shifts
    pedal_filter_s: float = 1.0  # time constant of the power demand the schedule reads
    lockup_min_gear: int = 2  # lowest gear in which the converter may lock up

    def __post_init__(self) -> None:
        """Validate: decreasing ratios, efficiencies in (0.5, 1], schedules with the up-shift line above."""
        g, e = self.gear_ratios, self.gear_efficiency
        base.number_list(self, "gear_ratios", 1, MAX_GEARS)
        base.number_list(self, "gear_efficiency", 1, MAX_GEARS)
        base.require(self, all(x > 0.0 for x in g), "gear_ratios", "positive ratios")
        base.require(self, all(b < a for a, b in pairwise(g)), "gear_ratios",
                     "strictly decreasing ratios (first gear first)")  # fmt: skip
        base.require(self, len(e) == len(g), "gear_efficiency", f"one efficiency per gear ({len(g)})")
        base.require(self, all(0.5 < x <= 1.0 for x in e), "gear_efficiency", "values in (0.5, 1]")
        base.positive(self, "upshift_min_rpm", "upshift_max_rpm", "downshift_min_rpm")
        base.in_range(self, "upshift_max_load", 0.05, 1.0)
        base.in_range(self, "downshift_load", 0.05, 1.0)
        base.require(self, self.upshift_max_load < self.downshift_load, "upshift_max_load",
                     f"< downshift_load = {self.downshift_load!r} (else a load up-shift is undone)")  # fmt: skip
        base.require(self, self.upshift_min_rpm > self.downshift_min_rpm, "upshift_min_rpm",
                     f"> downshift_min_rpm = {self.downshift_min_rpm!r} (else a speed up-shift is undone)")  # fmt: skip
        base.require(self, self.upshift_max_rpm > self.upshift_min_rpm + self.hysteresis_rpm, "upshift_max_rpm",
                     "> upshift_min_rpm + hysteresis_rpm")  # fmt: skip
        base.non_negative(self, "spin_loss_nm", "spin_loss_nm_s", "pump_loss_nm", "pump_loss_nm_s",
                          "hysteresis_rpm", "min_gear_time_s", "pedal_filter_s")  # fmt: skip
        base.require(self, isinstance(self.lockup_min_gear, int) and 1 <= self.lockup_min_gear <= len(g) + 1,
                     "lockup_min_gear", f"an integer gear in [1, {len(g) + 1}] ({len(g) + 1}: never)")  # fmt: skip


AutomaticKernel = np.dtype(
    [
        ("n_gears", np.int64),
        ("ratio", np.float64, (MAX_GEARS,)),
        ("efficiency", np.float64, (MAX_GEARS,)),
        ("up_min_rad_s", np.float64),
        ("up_max_load", np.float64),
        ("up_max_rad_s", np.float64),
        ("down_min_rad_s", np.float64),
        ("down_load", np.float64),
        ("hysteresis_rad_s", np.float64),
        ("min_gear_time_s", np.float64),
        ("pedal_filter_s", np.float64),
        ("lockup_min_gear", np.int64),
        ("spin_loss_nm", np.float64),
        ("spin_loss_nm_s", np.float64),
        ("pump_loss_nm", np.float64),
        ("pump_loss_nm_s", np.float64),
    ]
)


def automatic_kernel(params: AutomaticParams) -> np.ndarray:
    """The compiled kernel's view of ``params`` (schedule speeds in rad/s)."""
    rec = np.zeros(1, dtype=AutomaticKernel)
    n = len(params.gear_ratios)
    rec["n_gears"] = n
    rec["ratio"][0, :n] = params.gear_ratios
    rec["efficiency"][0, :n] = params.gear_efficiency
    rec["up_min_rad_s"] = params.upshift_min_rpm * RPM_TO_RAD_S
    rec["up_max_load"] = params.upshift_max_load
    rec["up_max_rad_s"] = params.upshift_max_rpm * RPM_TO_RAD_S
    rec["down_min_rad_s"] = params.downshift_min_rpm * RPM_TO_RAD_S
    rec["down_load"] = params.downshift_load
    rec["hysteresis_rad_s"] = params.hysteresis_rpm * RPM_TO_RAD_S
    rec["min_gear_time_s"] = params.min_gear_time_s
    rec["pedal_filter_s"] = params.pedal_filter_s
    rec["lockup_min_gear"] = params.lockup_min_gear
    for name in ("spin_loss_nm", "spin_loss_nm_s", "pump_loss_nm", "pump_loss_nm_s"):
        rec[name] = getattr(params, name)
    return rec


@jit
def next_gear(
    a: base.Kernel, gear: int, w_out: float, w_engine: float, up_w: float, down_w: float, m: base.Kernel
) -> int:
    """The gear (1-based) the schedule selects from ``gear`` at output speed ``w_out`` (rad/s).

    ``w_engine``: the engine's speed now (above the turbine's while the converter slips);
    ``up_w`` and ``down_w``: the power demand the up-shift and the down-shift rules read (W);
    ``m``: the engine map record (:data:`~hmv_gym.physics.engine.ENGINE_MAP_DTYPE`).
    """
    p = max(up_w, 0.0)
    w = w_out * a.ratio[gear - 1]
    if gear < a.n_gears:
        w_next = w_out * a.ratio[gear]
        reserve = p <= a.up_max_load * engine.curve_torques(m, w_next)[0] * w_next
        if w >= a.up_max_rad_s or (w_next >= a.up_min_rad_s and reserve):
            return gear + 1
    if gear > 1:
        w_low = w_out * a.ratio[gear - 2]
        w_e = max(w, w_engine)
        lugging = max(down_w, 0.0) > a.down_load * engine.curve_torques(m, w_e)[0] * w_e
        if w < a.down_min_rad_s or (lugging and w_low < a.up_max_rad_s - a.hysteresis_rad_s):
            return gear - 1
    return gear


@jit
def start_gear(a: base.Kernel, w_out: float) -> int:
    """The gear a car moving at output speed ``w_out`` starts in: the highest above the up-shift speed limit."""
    gear = 1
    for k in range(2, a.n_gears + 1):
        if w_out * a.ratio[k - 1] >= a.up_min_rad_s:
            gear = k
    return gear
