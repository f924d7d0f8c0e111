"""Generate the default engine map: a 2.0 L naturally aspirated gasoline engine.

Usage:  python scripts/make_engine_map.py [--out-dir DIR] [--check]

Writes two CSV files that ``hmv_gym.physics.engine.load_engine_map`` reads:

* ``engine_2l0_na_fuel.csv``:   rpm, torque_nm, fuel_g_s on a full rectangular grid;
* ``engine_2l0_na_curves.csv``: rpm, wot_torque_nm, motoring_torque_nm.

The model is a Willans line written in mean effective pressures (Heywood,
*Internal Combustion Engine Fundamentals*, ch. 13; Guzzella & Onder,
*Introduction to Modeling and Control of IC Engine Systems*, ch. 2):

    bmep = imep_g - fmep(N) - pmep(load)
    imep_g = eta_i(N, load) * fuel_mep

* ``fmep``: mechanical friction and accessories, quadratic in speed;
* ``pmep``: pumping loss, from closed throttle (``PMEP_CLOSED``) to wide open;
* ``eta_i``: gross indicated fuel conversion efficiency, lower at low speed
  (heat transfer), at light load (residual gas, slow burn) and at full load
  above 2000 rpm (power enrichment, lambda about 0.88);
* the wide-open-throttle torque is a table typical of a 2.0 L NA engine
  (200 N·m at 4500 rpm, 110 kW at 6000 rpm).

With the throttle shut and no fuel, imep_g = 0 and the brake torque is the
motoring torque -(fmep + PMEP_CLOSED) V_d / 4 pi, so the fuel map is zero
exactly on the motoring curve and below it (fuel cut-off), and the Willans
intercept (fuel at zero brake torque) is the idle fuel.

``--check`` regenerates into a temporary folder and fails if the shipped files
differ, so the committed map always matches this script.
"""

from __future__ import annotations

import argparse
import filecmp
import math
import sys
import tempfile
from pathlib import Path

import numpy as np

LHV_J_KG = 43.0e6  # gasoline (docs/physics.md §5)
DISPLACEMENT_M3 = 2.0e-3
TORQUE_PER_MEP = DISPLACEMENT_M3 / (4.0 * math.pi)  # N·m per Pa, four-stroke

# Wide-open-throttle brake torque (rpm, N·m).
WOT_TABLE = np.array(
    [
        (600, 118.0),
        (800, 135.0),
        (1000, 148.0),
        (1500, 165.0),
        (2000, 178.0),
        (2500, 186.0),
        (3000, 192.0),
        (3500, 196.0),
        (4000, 199.0),
        (4500, 200.0),
        (5000, 197.0),
        (5500, 188.0),
        (6000, 175.0),
        (6500, 157.0),
        (6600, 152.0),
    ]
)
PMEP_CLOSED_PA = 0.85e5  # pumping mep with the throttle shut
ETA_I_MAX = 0.4135

SPEED_AXIS_RPM = np.arange(600.0, 6601.0, 100.0)
TORQUE_AXIS_NM = np.arange(-40.0, 215.0, 5.0)

FUEL_NAME = "engine_2l0_na_fuel.csv"
CURVES_NAME = "engine_2l0_na_curves.csv"
DEFAULT_OUT = Path(__file__).resolve().parents[1] / "src" / "hmv_gym" / "data" / "engine"


def fmep_pa(n_rpm: np.ndarray) -> np.ndarray:
    """Mechanical friction mean effective pressure (Pa)."""
    k = n_rpm / 1000.0
    return (0.70 + 0.10 * k + 0.040 * k**2) * 1.0e5


def pmep_wot_pa(n_rpm: np.ndarray) -> np.ndarray:
    """Pumping mean effective pressure at wide open throttle (Pa)."""
    k = n_rpm / 1000.0
    return (0.15 + 0.015 * k**2) * 1.0e5


def wot_torque_nm(n_rpm: np.ndarray) -> np.ndarray:
    """Wide-open-throttle brake torque (N·m)."""
    return np.interp(n_rpm, WOT_TABLE[:, 0], WOT_TABLE[:, 1])


def motoring_torque_nm(n_rpm: np.ndarray) -> np.ndarray:
    """Brake torque with the throttle shut and no fuel (N·m, negative)."""
    return -(fmep_pa(n_rpm) + PMEP_CLOSED_PA) * TORQUE_PER_MEP


def eta_indicated(n_rpm: np.ndarray, load: np.ndarray) -> np.ndarray:
    """Gross indicated fuel conversion efficiency."""
    speed = 1.0 - 0.12 * np.exp(-(n_rpm - 600.0) / 1200.0) - 0.03 * (n_rpm / 6000.0) ** 2
    light = 1.0 - 0.10 * (1.0 - np.clip(load, 0.0, 1.0)) ** 2
    enrich = 1.0 - 0.11 * np.clip((load - 0.85) / 0.15, 0.0, 1.0) * np.clip((n_rpm - 2000.0) / 2500.0, 0.0, 1.0)
    return ETA_I_MAX * speed * light * enrich


def fuel_rate_g_s(n_rpm: np.ndarray, torque_nm: np.ndarray) -> np.ndarray:
    """Fuel mass flow (g/s) at brake torque ``torque_nm``; zero at and below motoring."""
    bmep = torque_nm / TORQUE_PER_MEP
    fmep = fmep_pa(n_rpm)
    pwot = pmep_wot_pa(n_rpm)
    imep_wot = wot_torque_nm(n_rpm) / TORQUE_PER_MEP + fmep + pwot
    # bmep = imep_g (1 + (PMEP_CLOSED - pwot) / imep_wot) - fmep - PMEP_CLOSED
    imep_g = (bmep + fmep + PMEP_CLOSED_PA) / (1.0 + (PMEP_CLOSED_PA - pwot) / imep_wot)
    imep_g = np.maximum(imep_g, 0.0)
    load = imep_g / imep_wot
    fuel_j_per_cycle = imep_g * DISPLACEMENT_M3 / eta_indicated(n_rpm, load)
    cycles_per_s = n_rpm / 120.0
    return fuel_j_per_cycle * cycles_per_s / LHV_J_KG * 1.0e3


def bsfc_g_kwh(n_rpm: np.ndarray, torque_nm: np.ndarray) -> np.ndarray:
    """Brake specific fuel consumption (g/kWh); inf where the brake power is not positive."""
    power_kw = torque_nm * n_rpm * math.pi / 30.0 / 1.0e3
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(power_kw > 0.0, fuel_rate_g_s(n_rpm, torque_nm) * 3600.0 / power_kw, np.inf)


def summary() -> dict[str, float]:
    """Key figures of the generated map, for the header and the docs."""
    n = np.linspace(1000.0, 6500.0, 551)[:, None]
    t = np.linspace(20.0, 200.0, 181)[None, :]
    t_ok = np.where(t <= wot_torque_nm(n), t, np.nan)
    b = np.where(np.isfinite(t_ok), bsfc_g_kwh(n, np.nan_to_num(t_ok)), np.inf)
    i, j = np.unravel_index(np.argmin(b), b.shape)
    nn = np.arange(600.0, 6601.0, 10.0)
    power = wot_torque_nm(nn) * nn * math.pi / 30.0
    return {
        "min_bsfc_g_kwh": float(b[i, j]),
        "min_bsfc_rpm": float(n[i, 0]),
        "min_bsfc_nm": float(t[0, j]),
        "max_torque_nm": float(WOT_TABLE[:, 1].max()),
        "max_power_kw": float(power.max() / 1.0e3),
        "max_power_rpm": float(nn[np.argmax(power)]),
        "idle_fuel_g_s": float(fuel_rate_g_s(np.array(800.0), np.array(0.0))),
    }


def write(out_dir: Path) -> None:
    """Write the fuel map and the torque curves into ``out_dir``."""
    out_dir.mkdir(parents=True, exist_ok=True)
    s = summary()
    header = (
        "# Generated by scripts/make_engine_map.py; do not edit, rerun the script.\n"
        "# Willans-line model of a 2.0 L naturally aspirated gasoline engine "
        "(indicated efficiency, friction and pumping mep vs speed and load).\n"
        f"# Fuel: gasoline, LHV {LHV_J_KG / 1e6:.1f} MJ/kg. Peak BSFC {s['min_bsfc_g_kwh']:.1f} g/kWh "
        f"at {s['min_bsfc_rpm']:.0f} rpm, {s['min_bsfc_nm']:.0f} N·m; max torque "
        f"{s['max_torque_nm']:.0f} N·m; max power {s['max_power_kw']:.1f} kW at "
        f"{s['max_power_rpm']:.0f} rpm; idle fuel {s['idle_fuel_g_s']:.3f} g/s at 800 rpm.\n"
    )
    n, t = np.meshgrid(SPEED_AXIS_RPM, TORQUE_AXIS_NM, indexing="ij")
    fuel = fuel_rate_g_s(n, t)
    lines = [header, "# Full rectangular grid: every (rpm, torque_nm) pair once, fuel >= 0.\n"]
    lines.append("rpm,torque_nm,fuel_g_s\n")
    lines += [f"{a:.0f},{b:.1f},{c:.6f}\n" for a, b, c in zip(n.ravel(), t.ravel(), fuel.ravel(), strict=True)]
    (out_dir / FUEL_NAME).write_text("".join(lines), encoding="utf-8")

    curves = [header, "rpm,wot_torque_nm,motoring_torque_nm\n"]
    curves += [
        f"{a:.0f},{b:.3f},{c:.3f}\n"
        for a, b, c in zip(
            SPEED_AXIS_RPM, wot_torque_nm(SPEED_AXIS_RPM), motoring_torque_nm(SPEED_AXIS_RPM), strict=True
        )
    ]
    (out_dir / CURVES_NAME).write_text("".join(curves), encoding="utf-8")


def main(argv: list[str] | None = None) -> int:
    """Command-line entry point."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out-dir", type=Path, default=DEFAULT_OUT)
    parser.add_argument("--check", action="store_true", help="fail if the shipped map differs")
    args = parser.parse_args(argv)
    if args.check:
        with tempfile.TemporaryDirectory() as tmp:
            write(Path(tmp))
            same = all(filecmp.cmp(Path(tmp) / f, DEFAULT_OUT / f, shallow=False) for f in (FUEL_NAME, CURVES_NAME))
        print("engine map up to date" if same else "engine map differs from scripts/make_engine_map.py")
        return 0 if same else 1
    write(args.out_dir)
    for key, value in summary().items():
        print(f"{key:>16}: {value:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
