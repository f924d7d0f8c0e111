"""How much fuel driving below the trace saves by itself: the passive driver on slowed traces.

Inside the ±2 km/h band a car can drive slower than the trace and need less tractive energy per km,
which SAE J2951's energy economy rating (EER) measures against the trace. This script drives the
passive baseline over each cycle with every speed scaled by a factor below 1 (the same times and
grades), and prints its fuel against the unscaled cycle beside the scaled trace's EER against the
original. Their ratio, fuel change per EER, is a first-order measure of how much of an agent's
saving its EER explains: an agent at EER -2 % on a cycle with a ratio of 0.5 would save about 1 %
by driving less alone. Slowing the whole trace is one way to drive less; an agent that lags in
pulses is another, so the ratio is an estimate, not a correction. On a slow cycle it can be negative:
the same time at idle over fewer km (wltc_low_3 at 0.97: EER -2.7 %, fuel +0.3 %).

    python research/eer_sensitivity.py [--cycle NAME ...] [--factors 0.99 0.98 0.97]
"""

from __future__ import annotations

import argparse

import numpy as np

from hmv_gym import cycles
from hmv_gym.metrics import EFFECTIVE_MASS_FACTOR, j2951
from hmv_gym.physics.params import PowertrainParams
from hmv_gym.protocol.evaluation import passive_drives

STANDARD = ("hwfet", "ftp75", "nedc", "us06", "wltc_3a")
DT_S = 0.1


def passive_fuel(*drives: cycles.Cycle) -> list[float]:
    """The passive baseline's fuel (L/100 km) over each cycle, all driven in one compiled call."""
    return [float(s["fuel_l_per_100km"]) for s in passive_drives([(None, c) for c in drives], dt=DT_S)]


def scaled_eer(cycle: cycles.Cycle, factor: float) -> float:
    """SAE J2951's EER (%) of ``cycle`` with every speed times ``factor``, against ``cycle`` itself."""
    v = PowertrainParams().vehicle
    t = np.arange(0.0, cycle.time_s[-1] + 1e-9, DT_S)
    target = np.interp(t, cycle.time_s, cycle.speed_mps)
    me = EFFECTIVE_MASS_FACTOR * v.mass_kg
    return j2951(target * factor, target, DT_S, v.coast_a_n, v.coast_b_n_s_m, v.coast_c_n_s2_m2, me)["EER"]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cycle", action="append", help="a cycle (repeatable); default: the five standard ones")
    ap.add_argument("--factors", type=float, nargs="+", default=[0.99, 0.98, 0.97], help="speed factors < 1")
    args = ap.parse_args()
    for f in args.factors:
        if not 0.5 <= f < 1.0:
            ap.error(f"--factors {f}: expected factors in [0.5, 1)")
    print("| cycle | speed factor | passive L/100 km | fuel change | EER of the slowed trace | fuel change per EER |")
    print("|---|---:|---:|---:|---:|---:|")
    for name in args.cycle or STANDARD:
        c = cycles.load(name)
        base, *fuels = passive_fuel(c, *(cycles.speed_scaled(c, f) for f in args.factors))
        print(f"| {name} | 1.00 | {base:.3f} | | | |")
        for f, fuel in zip(args.factors, fuels, strict=True):
            change = 100.0 * (fuel / base - 1.0)
            eer = scaled_eer(c, f)
            print(f"| {name} | {f:.2f} | {fuel:.3f} | {change:+.2f} % | {eer:+.2f} % | {change / eer:.2f} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
