"""Can another passive variator design close the gap to the automatic? A first sweep, ahead of issue 33.

Usage:  python research/design_gap.py [--cycles wltc_3b udds hwfet us06]

Drives the passive driver (``hmv_gym.evaluation.passive_drives``, one compiled call) over the cycles
for the default car with one parameter changed at a time (the ratio K through i78, the final drive,
the machines' losses scaled down to ideal, their displacement, the relief pressure), then over a joint
grid of K, final drive and machine losses, and sets each cycle's best valid design beside the
automatic and the CVT on the same car (``hmv_gym.protocol.drivetrains.drive``). Valid: the feasibility
gate (no stall, no overheating, at most 1 % of the cycle outside the band). It prints the tables; the
question and its answer are in issue 33's closing note of the session that wrote it.
"""

from __future__ import annotations

import argparse
import itertools
import sys
import time
from typing import Any

from hmv_gym.protocol.drivetrains import drive, with_drivetrain
from hmv_gym.protocol.evaluation import passive_drives
from hmv_gym.protocol.gate import feasible

LOSS_KEYS = {"variator": ("pump_torque_loss", "motor_torque_loss", "pump_viscous_nm_s", "motor_viscous_nm_s"),
             "hydraulics": ("pump_leak_m3_s_pa", "motor_leak_m3_s_pa")}  # fmt: skip
BASE = with_drivetrain(None, None).to_dict()


def design(k_i78: float | None = None, final_drive: float | None = None, losses: float = 1.0,
           displacement: float = 1.0, relief_mpa: float | None = None) -> dict[str, Any]:  # fmt: skip
    """The default car with the named changes, as a nested mapping ``load_params`` reads."""
    v, h = dict(BASE["variator"]), dict(BASE["hydraulics"])
    out: dict[str, Any] = {"variator": {}, "hydraulics": {}, "vehicle": {}}
    if k_i78 is not None:
        out["variator"]["i78"] = k_i78
    if final_drive is not None:
        out["vehicle"]["final_drive_ratio"] = final_drive
    for section, keys in LOSS_KEYS.items():
        for key in keys:
            out[section][key] = (v if section == "variator" else h)[key] * losses
    if displacement != 1.0:
        out["variator"]["v_gh_m3"] = v["v_gh_m3"] * displacement
        out["variator"]["v_gm_m3"] = v["v_gm_m3"] * displacement
    if relief_mpa is not None:
        out["hydraulics"]["relief_pressure_pa"] = relief_mpa * 1e6
    return out


def k_of(d: dict[str, Any]) -> float:
    v = {**BASE["variator"], **d["variator"]}
    return float(v["i14"] * v["v_gm_m3"] / v["v_gh_m3"] * v["i78"])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cycles", nargs="+", default=["wltc_3b", "udds", "hwfet", "us06"])
    args = parser.parse_args(argv)
    cycles = args.cycles
    refs = {name: drive(with_drivetrain(None, name), list(cycles)) for name in ("automatic", "cvt")}
    ref = {name: {c: s["fuel_l_per_100km"] for c, s in zip(cycles, drives, strict=True)}
           for name, drives in refs.items()}  # fmt: skip
    one_at_a_time = {
        "default": [design()],
        "K (i78)": [design(k_i78=x) for x in (0.8, 1.0, 1.25, 1.5, 1.75, 2.0, 2.5)],
        "final drive": [design(final_drive=x) for x in (1.6, 2.0, 2.4, 2.8, 3.2, 3.6, 4.0)],
        "machine losses (x default)": [design(losses=x) for x in (1.0, 0.5, 0.25, 0.1, 0.0)],
        "displacement (x default)": [design(displacement=x) for x in (0.5, 0.75, 1.5, 2.0)],
        "relief pressure (MPa)": [design(relief_mpa=x) for x in (14.0, 28.0, 35.0)],
    }
    joint = [design(k_i78=k, final_drive=fd, losses=loss)
             for k, fd, loss in itertools.product((0.8, 1.0, 1.25, 1.5, 2.0), (1.6, 2.0, 2.4, 2.8, 3.2, 3.6, 4.0),
                                                  (1.0, 0.25, 0.0))]  # fmt: skip
    designs = [d for ds in one_at_a_time.values() for d in ds] + joint
    started = time.perf_counter()
    summaries = passive_drives([(d, c) for d in designs for c in cycles])
    wall = time.perf_counter() - started
    rows = {}
    for n in range(len(designs)):
        for m, c in enumerate(cycles):
            s = summaries[n * len(cycles) + m]
            rows[n, c] = (s["fuel_l_per_100km"], feasible(s))
    print(f"{len(designs)} designs x {len(cycles)} cycles = {len(summaries)} passive drives in {wall:.1f} s")
    print("reference, same car:", "  ".join(f"{name} " + " ".join(f"{c} {v:.2f}" for c, v in r.items())
                                           for name, r in ref.items()))  # fmt: skip
    print(f"\n{'one at a time':<28} {'value':>6} {'K':>5} " + " ".join(f"{c:>16}" for c in cycles))
    n = 0
    for label, ds in one_at_a_time.items():
        for d in ds:
            value = {"K (i78)": d["variator"].get("i78"), "final drive": d["vehicle"].get("final_drive_ratio"),
                     "relief pressure (MPa)": d["hydraulics"].get("relief_pressure_pa", 0) / 1e6,
                     }.get(label, "")  # fmt: skip
            cells = []
            for c in cycles:
                fuel, (ok, why) = rows[n, c]
                cells.append(f"{fuel:7.2f} {'ok' if ok else 'INVALID':>8}")
            print(
                f"{label:<28} {value if value != '' else '':>6} {k_of(d):5.2f} " + " ".join(f"{x:>16}" for x in cells)
            )
            n += 1
    real = [
        k for k, d in enumerate(designs) if d["variator"]["pump_torque_loss"] == BASE["variator"]["pump_torque_loss"]
    ]
    for title, pool in (
        ("with today's machine losses", real),
        ("any design, ideal machines included", range(len(designs))),
    ):
        best_of(title, list(pool), designs, cycles, rows, ref)
    return 0


def best_of(title: str, pool: list[int], designs: list[dict[str, Any]], cycles: list[str], rows: dict[Any, Any],
            ref: dict[str, dict[str, float]]) -> None:  # fmt: skip
    """Each cycle's best valid design among ``pool``, against the automatic and the CVT."""
    print(f"\nbest valid design per cycle, {title}, against the automatic and the CVT on the same car")
    for c in cycles:
        valid = [(rows[k, c][0], k) for k in pool if rows[k, c][1][0]]
        default = rows[0, c][0]
        if not valid:
            print(f"  {c}: no valid design")
            continue
        fuel, k = min(valid)
        d = designs[k]
        gap0 = default - ref["automatic"][c]
        v, b = d["variator"], BASE["variator"]
        fd = d["vehicle"].get("final_drive_ratio", BASE["vehicle"]["final_drive_ratio"])
        what = (f"K {k_of(d):.2f}, final drive {fd}"
                f", losses x {v['pump_torque_loss'] / b['pump_torque_loss']:g}, displacement x "
                f"{v.get('v_gh_m3', b['v_gh_m3']) / b['v_gh_m3']:g}")  # fmt: skip
        auto = ref["automatic"][c]
        print(f"  {c:<8} default {default:5.2f}  best {fuel:5.2f} ({what})  automatic {auto:5.2f}  cvt "
              f"{ref['cvt'][c]:5.2f}  gap to the automatic closed {100 * (default - fuel) / gap0:.0f} %  best vs "
              f"automatic {100 * (fuel / auto - 1):+.1f} %")  # fmt: skip


if __name__ == "__main__":
    sys.exit(main())
