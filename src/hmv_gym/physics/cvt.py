"""Ideal CVT: the engine held on its best-efficiency line for the power demanded, within a ratio range.

docs/drivetrains.md, "CVT". "Ideal" is the ratio control. As in CVT cars
(drive-by-wire), the accelerator demands a power, ``P = u * P_max``; the ratio
moves, at most ``ratio_rate_per_s``, toward the one that puts the engine at
the speed where it makes ``P`` at the least fuel (the optimal operating line
of the engine's own map, computed when the kernel is built), clamped to
``[ratio_min, ratio_max]``, and the engine's load is set so that it makes
``P`` at the speed it has. (Read as the engine's load instead, the
accelerator would make the demand proportional to the engine's speed, and on
the operating line's constant-torque stretch the speed would drift.)
Coasting, the ratio holds ``coast_rpm`` so that the overrun fuel cut-off can
act. The hardware is not ideal: the belt variator and its reduction gears
pass torque with an efficiency that depends on the ratio (a loss
``(1 - eta(r)) |T_out|``), the pump that clamps the belt loads the engine,
and the launch device is the same torque converter and lock-up clutch as the
automatic's.

Defaults: the launch ratio is the default automatic's first gear, and the
ratio coverage 7.0 that of JATCO's CVT8 (JF016E; ATSG technical service
information, 2017: "a 7.0 ratio coverage", the design before it 6.0), so
the overdrive end lies below the automatic's sixth gear, as a CVT's does;
the efficiencies lie in the 90-96 % range published for steel pushbelt
variators (van der Sluis et al., "Efficiency optimization of the pushbelt
CVT", SAE 2007-01-1457), lowest at the low ratio.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import pairwise

import numpy as np

from hmv_gym.physics import base
from hmv_gym.physics.automatic import AutomaticParams
from hmv_gym.physics.numerics import interp1, jit
from hmv_gym.units import RPM_TO_RAD_S

MAX_POINTS = 12
OOL_POINTS = 64  # points of the optimal operating line in the kernel record

_GEARS = AutomaticParams().gear_ratios


@dataclass(frozen=True)
class CvtParams:
    """Ratio range and rate, efficiency against ratio, pump, coasting speed (SI)."""

    ratio_min: float = round(_GEARS[0] / 7.0, 4)  # turbine / output speed at the overdrive end
    ratio_max: float = _GEARS[0]  # ... at the launch end (ratio coverage 7.0)
    ratio_rate_per_s: float = 1.5  # fastest change of the ratio
    efficiency_ratio: tuple[float, ...] = (round(_GEARS[0] / 7.0, 4), 2.0, 4.0, _GEARS[0])  # ratio axis
    efficiency: tuple[float, ...] = (0.95, 0.94, 0.92, 0.90)  # torque efficiency of belt and gears
    pump_loss_nm: float = 2.5  # the clamping pump's torque on the engine, load-independent
    pump_loss_nm_s: float = 0.004  # ... and per rad/s of engine speed
    coast_rpm: float = 1200.0  # engine speed held while coasting (above the cut-off threshold)

    def __post_init__(self) -> None:
        """Validate the range, the efficiency table and the pump."""
        base.positive(self, "ratio_min", "ratio_max", "ratio_rate_per_s", "coast_rpm")
        base.require(self, self.ratio_max > self.ratio_min, "ratio_max", f"> ratio_min = {self.ratio_min!r}")
        for name in ("efficiency_ratio", "efficiency"):
            base.number_list(self, name, 2, MAX_POINTS)
        r, e = self.efficiency_ratio, self.efficiency
        base.require(self, all(b > a for a, b in pairwise(r)), "efficiency_ratio", "strictly increasing ratios")
        base.require(self, len(e) == len(r), "efficiency", f"one value per efficiency_ratio point ({len(r)})")
        base.require(self, all(0.5 < x <= 1.0 for x in e), "efficiency", "values in (0.5, 1]")
        base.non_negative(self, "pump_loss_nm", "pump_loss_nm_s")


CvtKernel = np.dtype(
    [
        ("ratio_min", np.float64),
        ("ratio_max", np.float64),
        ("ratio_rate_per_s", np.float64),
        ("n_eff", np.int64),
        ("eff_ratio", np.float64, (MAX_POINTS,)),
        ("eff", np.float64, (MAX_POINTS,)),
        ("pump_loss_nm", np.float64),
        ("pump_loss_nm_s", np.float64),
        ("coast_rad_s", np.float64),
        ("max_power_w", np.float64),  # the engine's full-load power: the accelerator at its stop
        ("ool_power_w", np.float64, (OOL_POINTS,)),  # optimal operating line: power ...
        ("ool_speed_rad_s", np.float64, (OOL_POINTS,)),  # ... and the engine speed that makes it best
    ]
)


def optimal_line(engine_map: object, idle_rad_s: float, rated_rad_s: float) -> tuple[np.ndarray, np.ndarray]:
    """The engine's optimal operating line: for each brake power, the speed of least fuel (rad/s).

    Searched on a 10 rpm grid from idle to rated speed, torque at most the full-load curve; made
    non-decreasing in power so that the ratio control cannot hunt between two islands.
    """
    speeds = np.arange(idle_rad_s, rated_rad_s + 1e-9, 10.0 * RPM_TO_RAD_S)
    wot = engine_map.wot(speeds)  # type: ignore[attr-defined]
    p_max = float(np.max(wot * speeds))
    powers = np.linspace(0.0, p_max, OOL_POINTS)
    torque = np.maximum(powers, 1.0)[:, None] / speeds  # a row per power, a column per speed
    fuel = np.where(torque <= wot, engine_map.fuel_rate(speeds, torque), np.inf)  # type: ignore[attr-defined]
    best = speeds[np.argmin(fuel, axis=1)]
    return powers, np.maximum.accumulate(best)


def cvt_kernel(
    params: CvtParams, engine_map: object, idle_rad_s: float, rated_rad_s: float,
    line: tuple[np.ndarray, np.ndarray] | None = None,
) -> np.ndarray:  # fmt: skip
    """The compiled kernel's view of ``params``, with the optimal operating line of ``engine_map``.

    ``line``: that line if already computed (:func:`optimal_line` of the same map and speeds).
    """
    rec = np.zeros(1, dtype=CvtKernel)
    for name in ("ratio_min", "ratio_max", "ratio_rate_per_s", "pump_loss_nm", "pump_loss_nm_s"):
        rec[name] = getattr(params, name)
    n = len(params.efficiency_ratio)
    rec["n_eff"] = n
    rec["eff_ratio"][0, :n] = params.efficiency_ratio
    rec["eff"][0, :n] = params.efficiency
    rec["coast_rad_s"] = params.coast_rpm * RPM_TO_RAD_S
    powers, speeds = line if line is not None else optimal_line(engine_map, idle_rad_s, rated_rad_s)
    rec["max_power_w"] = powers[-1]
    rec["ool_power_w"][0] = powers
    rec["ool_speed_rad_s"][0] = speeds
    return rec


@jit
def efficiency(c: base.Kernel, ratio: float) -> float:
    """Torque efficiency of belt and gears at ``ratio``."""
    n = c.n_eff
    return interp1(c.eff_ratio[:n], c.eff[:n], ratio)


@jit
def engine_load(c: base.Kernel, ek: base.Kernel, pedal: float, w1: float, t_wot: float, t_mot: float) -> float:
    """The engine load command that makes the power ``pedal * P_max`` at engine speed ``w1``.

    Zero at or below the cut-off pedal position (overrun fuel cut-off may act).
    """
    if pedal <= ek.cutoff_throttle:
        return 0.0
    torque = pedal * c.max_power_w / max(w1, ek.idle_speed_rad_s)
    return min(max((torque - t_mot) / (t_wot - t_mot), 0.0), 1.0)


@jit
def target_ratio(c: base.Kernel, power_w: float, w_out: float) -> float:
    """The ratio that puts the engine on its optimal line for ``power_w`` at output speed ``w_out``."""
    if power_w <= 0.0:
        w = c.coast_rad_s
    else:
        w = interp1(c.ool_power_w, c.ool_speed_rad_s, power_w)
    if w_out <= 1.0e-3:
        return c.ratio_max
    return min(max(w / w_out, c.ratio_min), c.ratio_max)
