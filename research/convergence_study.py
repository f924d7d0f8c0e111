"""The substep convergence study of docs/physics.md §6: every cycle's fuel at h, h/2 and h/4, per drivetrain.

Usage:  python research/convergence_study.py [--substep 0.025] [--replays]

Prints a Markdown table: the passive drive's fuel at the chosen substep and its difference from the
results at half and a quarter of it. The criterion: within 0.2 % of the quarter-substep result.

``--replays`` also drives the oracle's plans (``hmv-gym oracle``, cached; computed if not) through the
variator with its ``PlanTracker`` at h, h/2 and h/4: the most aggressive drives in the repository, which
lock the engine to standing wheels. Passive fuel alone missed a substep that stalls the engine where the
physics does not (docs/physics.md §6). The criterion: every replay passes the leaderboard's gate at h
exactly where it passes at h/4.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys

from hmv_gym.physics.params import DRIVETRAINS
from hmv_gym.protocol.drivetrains import drive, with_drivetrain

CYCLES = ["wltc_3b", "udds", "ftp75", "hwfet", "us06", "nedc", "wltc_3a"]


def main(argv: list[str] | None = None) -> int:
    """Run the study and print its table; exit 1 if a result misses the 0.2 % criterion."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--substep", type=float, default=0.025)
    parser.add_argument("--replays", action="store_true", help="also replay the oracle's plans at h, h/2, h/4")
    args = parser.parse_args(argv)
    h = args.substep
    print(f"| drivetrain | cycle | fuel at h = {1e3 * h:g} ms (g) | vs h/2 | vs h/4 |")
    print("|---|---|---:|---:|---:|")
    worst = 0.0
    for name in DRIVETRAINS:
        base = with_drivetrain(None, name)
        fuel = {}
        for k in (1, 2, 4):
            p = dataclasses.replace(base, solver=dataclasses.replace(base.solver, substep_s=h / k))
            fuel[k] = [s["fuel_g"] for s in drive(p, CYCLES)]
        for i, c in enumerate(CYCLES):
            d2 = 100.0 * (fuel[1][i] / fuel[2][i] - 1.0)
            d4 = 100.0 * (fuel[1][i] / fuel[4][i] - 1.0)
            worst = max(worst, abs(d4))
            print(f"| {name} | {c} | {fuel[1][i]:.1f} | {d2:+.3f} % | {d4:+.3f} % |")
    print(f"\nlargest difference from the quarter-substep result: {worst:.3f} % (criterion 0.2 %)", file=sys.stderr)
    agree = replays(h) if args.replays else True
    return 0 if worst < 0.2 and agree else 1


def replays(h: float) -> bool:
    """The oracle's plans replayed at h, h/2 and h/4 (variator); True if the gate agrees at h and h/4."""
    from hmv_gym import oracle
    from hmv_gym.protocol.gate import feasible

    base = with_drivetrain(None, "variator")
    print("\n| cycle | h: L/100 km, peak oil, gate | h/2 | h/4 |")
    print("|---|---|---|---|")
    agree = True
    for c in CYCLES:
        plan = oracle.plan_from_json(oracle.oracle(c))
        cells, gates = [], []
        for k in (1, 2, 4):
            p = dataclasses.replace(base, solver=dataclasses.replace(base.solver, substep_s=h / k))
            s = oracle.replay(plan, c, p)
            ok, why = feasible(s)
            gates.append(ok)
            cells.append(f"{s['fuel_l_per_100km']:.2f}, {s['max_oil_temp_c']:.1f} C, {'valid' if ok else why}")
        agree = agree and gates[0] == gates[2]
        print(f"| {c} | " + " | ".join(cells) + " |")
    print(f"\nthe gate agrees at h and h/4 on every replay: {agree}", file=sys.stderr)
    return agree


if __name__ == "__main__":
    sys.exit(main())
