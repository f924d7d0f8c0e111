"""Can any passive variator design match the automatic? Run the design study and write docs/designs.md.

Usage:  python scripts/make_designs_doc.py [--out docs/designs.md]

Every study here is a :class:`hmv_gym.designs.Study` run by :func:`hmv_gym.designs.run`, the code under
``hmv-gym designs``: the passive driver over WLTC 3b, UDDS, HWFET and US06, the automatic and the CVT
driven on the same car (the same engine, mass and road load; their own gearing). It also writes the
README's one-sentence answer (its section "Can another variator design match the automatic?").
"""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from hmv_gym.designs import DERIVED, Study, run
from hmv_gym.docgen import replace_section, section_text
from hmv_gym.fileio import write_atomic
from hmv_gym.plots import _save, designs_figure
from hmv_gym.protocol.versioning import git_commit

ROOT = Path(__file__).resolve().parents[1]
CYCLES = ("wltc_3b", "udds", "hwfet", "us06")
SPEED = "## Speed, resuming and a Ray cluster"  # the section benchmarks/bench_designs.py writes
NAMES = {"wltc_3b": "WLTC 3b", "udds": "UDDS", "hwfet": "HWFET", "us06": "US06"}
ONE_AT_A_TIME = {
    "variator.k": "1.05,1.1,1.2:3.2:11",
    "vehicle.final_drive_ratio": "1.2:4.8:19",
    "variator.displacement_scale": "0.5,0.75,1.25,1.5,2.0",
    "variator.machine_loss_scale": "0.75,0.5,0.25,0.1,0",
    "hydraulics.relief_pressure_pa": "1.4e7,1.75e7,2.8e7,3.5e7",
    "engine.size_scale": "0.6,0.7,0.8,0.9,1.1,1.2",
    "vehicle.mass_kg": "1000,1250,1750",
}
"""Each parameter alone, from the default design (the default value is design 0 of each study)."""
JOINT = ["variator.k=1.05,1.1,1.2:3.2:6", "vehicle.final_drive_ratio=1.2:5.6:12",
         "variator.displacement_scale=0.75,1.0,1.5", "engine.size_scale=0.7,0.85,1.0"]  # fmt: skip
"""The joint grid with today's machines (864 designs)."""
IDEAL = ["variator.k=1.05,1.1,1.2:3.2:6", "vehicle.final_drive_ratio=1.2:5.6:12", "engine.size_scale=0.7,0.85,1.0",
         "variator.machine_loss_scale=0"]  # fmt: skip
"""The joint grid with ideal machines (no torque loss, viscous friction or leakage in the pump and the motor)."""
DEFAULTS = {"variator.k": 2.0, "vehicle.final_drive_ratio": 2.4, "variator.displacement_scale": 1.0,
            "variator.machine_loss_scale": 1.0, "hydraulics.relief_pressure_pa": 2.1e7, "engine.size_scale": 1.0,
            "vehicle.mass_kg": 1500.0}  # fmt: skip
LABELS = {"variator.k": "ratio K", "vehicle.final_drive_ratio": "final drive",
          "variator.displacement_scale": "machine displacement (x default)",
          "variator.machine_loss_scale": "machine losses (x default; 0 ideal)",
          "hydraulics.relief_pressure_pa": "relief pressure (MPa)", "engine.size_scale": "engine size (x 2.0 L)",
          "vehicle.mass_kg": "test mass (kg)"}  # fmt: skip


class Result:
    """A finished study's rows, indexed: variator rows by design and cycle, references by car and cycle."""

    def __init__(self, study: Study, records: list[dict[str, Any]]) -> None:
        self.study = study
        self.records = records
        self.rows = {(int(r["design"]), r["cycle"]): r for r in records if r["drivetrain"] == "variator"}
        self.refs = {(r["drivetrain"], int(r["car"]), r["cycle"]): r for r in records if r["drivetrain"] != "variator"}

    def ref(self, drivetrain: str, design: int, cycle: str) -> dict[str, Any]:
        """The reference drivetrain on the same car as ``design``."""
        return self.refs[drivetrain, int(self.rows[design, cycle]["car"]), cycle]

    def gap(self, design: int, cycle: str) -> float:
        """Fuel against the automatic on the same car (%)."""
        r = self.rows[design, cycle]
        return 100.0 * (r["fuel_l_per_100km"] / self.ref("automatic", design, cycle)["fuel_l_per_100km"] - 1.0)

    def counts(self, n: int, cycle: str, max_t_0_100_s: float = np.inf) -> bool:
        """Valid on ``cycle`` and a car at all: it reaches 100 km/h (within 60 s, and ``max_t_0_100_s``)."""
        r = self.rows[n, cycle]
        return bool(r["valid"]) and bool(np.isfinite(r["t_0_100_s"])) and r["t_0_100_s"] <= max_t_0_100_s

    def best(self, cycle: str, max_t_0_100_s: float = np.inf) -> int | None:
        """The design that counts with the least gap to its car's automatic on ``cycle``."""
        ok = [n for (n, c) in self.rows if c == cycle and self.counts(n, c, max_t_0_100_s)]
        return min(ok, key=lambda n: self.gap(n, cycle)) if ok else None

    def compromise(self) -> int:
        """The design that counts on every cycle with the least mean gap: one design for all of them."""
        ok = [n for n in range(len(self.study.points)) if all(self.counts(n, c) for c in CYCLES)]
        return min(ok, key=lambda n: float(np.mean([self.gap(n, c) for c in CYCLES])))


def drive(study: Study) -> Result:
    """Run ``study`` (no table written) and index its rows."""
    started = time.perf_counter()
    table = run(study)
    print(f"{len(study.points)} designs ({study.how}) in {time.perf_counter() - started:.1f} s", file=sys.stderr)
    return Result(study, table.records())


def shown(name: str, value: float) -> str:
    """A parameter's value as the doc shows it (the relief pressure in MPa)."""
    return f"{value / 1e6:g}" if name == "hydraulics.relief_pressure_pa" else f"{value:g}"


def describe(res: Result, n: int) -> str:
    """``ratio K 1.2, final drive 3.6 (overall 4.32)``."""
    parts = [f"{LABELS.get(name, name).split(' (')[0]} {shown(name, value)}"
             for name, value in zip(res.study.names, res.study.points[n], strict=True)]  # fmt: skip
    return ", ".join(parts) + f" (K x final drive {res.rows[n, res.study.cycles[0]]['overall_ratio']:.2f})"


def best_table(res: Result, default: Result, limit: float = np.inf) -> list[str]:
    """The best design per cycle against the references on its car."""
    lines = ["| cycle | best design | L/100 km | automatic, same car | CVT, same car | vs automatic | "
             "0-100 km/h (s) | default design |", "|---|---|---:|---:|---:|---:|---:|---:|"]  # fmt: skip
    for c in CYCLES:
        n = res.best(c, limit)
        d0 = default.rows[0, c]["fuel_l_per_100km"]
        if n is None:
            lines.append(f"| {NAMES[c]} | no design counts | | | | | | {d0:.2f} |")
            continue
        r = res.rows[n, c]
        lines.append(f"| {NAMES[c]} | {describe(res, n)} | {r['fuel_l_per_100km']:.2f} | "
                     f"{res.ref('automatic', n, c)['fuel_l_per_100km']:.2f} | "
                     f"{res.ref('cvt', n, c)['fuel_l_per_100km']:.2f} | {res.gap(n, c):+.1f} % | "
                     f"{r['t_0_100_s']:.1f} | {d0:.2f} |")  # fmt: skip
    return lines


def one_at_a_time_figure(results: dict[str, Result], path: Path) -> None:
    """Each parameter alone: the gap to the automatic on the same car, per cycle."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 4, figsize=(17, 7.5), squeeze=False)
    for ax, (name, res) in zip(axes.flat, results.items(), strict=False):
        xs = np.array([p[0] for p in res.study.points]) / (1e6 if name == "hydraulics.relief_pressure_pa" else 1.0)
        order = np.argsort(xs)
        for k, c in enumerate(CYCLES):
            gaps = np.array([res.gap(n, c) for n in range(len(xs))])
            ok = np.array([res.counts(n, c) for n in range(len(xs))])
            ax.plot(xs[order], gaps[order], "-", color=f"C{k}", lw=1, alpha=0.5)
            ax.plot(xs[ok], gaps[ok], "o", color=f"C{k}", ms=4, label=NAMES[c])
            ax.plot(xs[~ok], gaps[~ok], "x", color="0.5", ms=6)
        ax.axhline(0.0, color="k", lw=1)
        ax.axvline(DEFAULTS[name] / (1e6 if name == "hydraulics.relief_pressure_pa" else 1.0), color="0.7", lw=1,
                   ls="--")  # fmt: skip
        ax.set_xlabel(LABELS[name])
        ax.set_ylabel("fuel vs the automatic, same car (%)")
        ax.grid(alpha=0.3)
        shown_gaps = [res.gap(n, c) for n in range(len(xs)) for c in CYCLES if res.counts(n, c)]
        ax.set_ylim(min(-5.0, min(shown_gaps) - 5.0), min(max(shown_gaps) + 10.0, 150.0))
    axes.flat[0].plot([], [], "x", color="0.5", label="invalid or not reaching 100 km/h")
    axes.flat[0].legend(fontsize=8)
    for extra in list(axes.flat)[len(results) :]:
        extra.set_visible(False)
    fig.suptitle("One parameter at a time from the default design (dashed): the passive variator against the "
                 "six-speed automatic on the same car", fontsize=11)  # fmt: skip
    _save(fig, path)


def gap_closed(res: Result, c: str) -> tuple[float, int | None]:
    """The share of the default design's gap to the automatic that the parameter's best value closes (%)."""
    n = res.best(c)
    if n is None:
        return float("nan"), None
    return 100.0 * (res.gap(0, c) - res.gap(n, c)) / res.gap(0, c), n


def coupling_note(joint: Result, default: Result) -> list[str]:
    """Why the best designs with today's machines have K near 1: measured in their energy books."""
    v = joint.study.base["variator"]
    k_star = (1.0 + v["pump_torque_loss"]) / (1.0 - v["motor_torque_loss"])
    c = "hwfet"
    n = joint.best(c)
    if n is None:
        return []
    r, r0 = joint.rows[n, c], default.rows[0, c]

    def mj(row: dict[str, Any], key: str) -> str:
        return f"{row['energy.' + key] / 1e6:.2f}"

    return [
        "**Why the best designs with today's machines have K near 1.** With the carrier held the unit's torque "
        f"ratio is K (1 - eps_m) / (1 + eps_p); below K = (1 + eps_p) / (1 - eps_m) = {k_star:.2f} that is less "
        "than 1, the reaction on the freewheel changes sign, the carrier turns forward and the unit runs nearly "
        "as one block: a hydrostatic coupling at about 1:1, the final drive alone setting the ratio, with little "
        "flow through the machines. On HWFET the best design's "
        f"({describe(joint, n)}) pump and motor friction is {mj(r, 'machine_friction_j')} MJ against the default's "
        f"{mj(r0, 'machine_friction_j')} MJ, its carrier drag {mj(r, 'carrier_drag_j')} MJ against "
        f"{mj(r0, 'carrier_drag_j')} MJ, and its engine turns at most {r['max_engine_rpm']:.0f} rpm against "
        f"{r0['max_engine_rpm']:.0f}. Such a unit no longer multiplies torque, so it launches slowly "
        f"({r['t_0_100_s']:.1f} s to 100 km/h): it saves the machines' losses by not using them, which is what a "
        "lock-up would do, and it keeps one ratio.",
    ]


def main(argv: Sequence[str] | None = None) -> int:
    """Run the studies, write docs/designs.md, its figures and the README's sentence."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=ROOT / "docs" / "designs.md")
    parser.add_argument("--readme", type=Path, default=ROOT / "README.md", help="where the one-sentence answer goes")
    args = parser.parse_args(argv)
    commit = git_commit(short=True)
    img = args.out.parent / "img"
    started = time.perf_counter()
    alone = {name: drive(Study.grid([f"{name}={DEFAULTS[name]!r},{values}"], CYCLES))
             for name, values in ONE_AT_A_TIME.items()}  # fmt: skip
    default = alone["variator.k"]
    joint = drive(Study.grid(JOINT, CYCLES))
    ideal = drive(Study.grid(IDEAL, CYCLES))
    took = time.perf_counter() - started
    n_designs = sum(len(r.study.points) for r in (*alone.values(), joint, ideal))

    one_at_a_time_figure(alone, img / "designs_one_at_a_time.png")
    designs_figure(joint.records, joint.study.names, CYCLES, f"{len(joint.study.points)} passive variator designs "
                   "with today's machines, four cycles", img / "designs_joint.png")  # fmt: skip
    designs_figure(ideal.records, [n for n in ideal.study.names if n != "variator.machine_loss_scale"], CYCLES,
                   f"{len(ideal.study.points)} designs with ideal machines", img / "designs_ideal.png")  # fmt: skip

    closed_lines = ["| parameter (alone) | " + " | ".join(NAMES[c] for c in CYCLES) + " |",
                    "|---|" + "---:|" * len(CYCLES)]  # fmt: skip
    for name, res in alone.items():
        cells = []
        for c in CYCLES:
            share, n = gap_closed(res, c)
            at = "" if n is None else shown(name, res.study.points[n][0])
            cells.append("no value counts" if n is None else f"{share:.0f} % (at {at})")
        closed_lines.append(f"| {LABELS[name]} | " + " | ".join(cells) + " |")
    default_lines = ["| cycle | default design | automatic | CVT | gap | 0-100 km/h (s) |",
                     "|---|---:|---:|---:|---:|---:|"]  # fmt: skip
    for c in CYCLES:
        r = default.rows[0, c]
        default_lines.append(f"| {NAMES[c]} | {r['fuel_l_per_100km']:.2f} | "
                             f"{default.ref('automatic', 0, c)['fuel_l_per_100km']:.2f} | "
                             f"{default.ref('cvt', 0, c)['fuel_l_per_100km']:.2f} | {default.gap(0, c):+.1f} % | "
                             f"{r['t_0_100_s']:.1f} |")  # fmt: skip
    t_auto = default.refs["automatic", 0, CYCLES[0]]["t_0_100_s"]
    t_default = default.rows[0, CYCLES[0]]["t_0_100_s"]

    best_today = {c: joint.best(c) for c in CYCLES}
    best_ideal = {c: ideal.best(c) for c in CYCLES}
    gaps_today = {c: joint.gap(n, c) for c, n in best_today.items() if n is not None}
    gaps_ideal = {c: ideal.gap(n, c) for c, n in best_ideal.items() if n is not None}
    ideal_overall = {c: ideal.rows[n, c]["overall_ratio"] for c, n in best_ideal.items() if n is not None}
    one, one_ideal = joint.compromise(), ideal.compromise()

    spread_lines = ["| cycle | one design for all four (today's machines) | each cycle's own best | "
                    "one design, ideal machines | each cycle's own, ideal | CVT |",
                    "|---|---:|---:|---:|---:|---:|"]  # fmt: skip

    def own(res: Result, n: int | None, c: str) -> str:
        return "none counts" if n is None else f"{res.gap(n, c):+.1f} % (overall {res.rows[n, c]['overall_ratio']:.2f})"

    for c in CYCLES:
        cvt = 100.0 * (joint.ref("cvt", one, c)["fuel_l_per_100km"] / joint.ref("automatic", one, c)["fuel_l_per_100km"]
                       - 1.0)  # fmt: skip
        spread_lines.append(f"| {NAMES[c]} | {joint.gap(one, c):+.1f} % | {own(joint, best_today[c], c)} | "
                            f"{ideal.gap(one_ideal, c):+.1f} % | {own(ideal, best_ideal[c], c)} | "
                            f"{cvt:+.1f} % |")  # fmt: skip

    coupling = coupling_note(joint, default)
    if gaps_today and min(gaps_today.values()) > 0.0:
        closest = min(gaps_today, key=lambda c: gaps_today[c])
        answer = (
            f"**No.** Across {n_designs} passive designs (ratio K, final drive, machine displacement, machine "
            "losses down to none, relief pressure, engine size, one at a time and jointly), no design with today's "
            "gear machines matches a six-speed automatic on the same car on any of WLTC 3b, UDDS, HWFET and US06: "
            f"the closest is {NAMES[closest]}, {gaps_today[closest]:+.0f} %, and the default design is "
            f"{default.gap(0, 'wltc_3b'):+.0f} % on WLTC 3b. It is the mechanism, not this design: under drive "
            "torque it holds one ratio, so the best a design can do is pick one: the held carrier's K times the final "
            "drive, with all the power through the pump and the motor, or, with K below about 1.2, a slipping 1:1 "
            "coupling that spares the machines and no longer multiplies torque (below). "
        )
    else:
        answer = ("**Partly.** A design with today's machines matches the automatic on "
                  f"{', '.join(NAMES[c] for c, g in gaps_today.items() if g <= 0)}. ")  # fmt: skip
    matches_ideal = [c for c, g in gaps_ideal.items() if g <= 0.0]
    if matches_ideal:
        answer += (
            f"Only ideal, lossless machines reach the automatic, on {', '.join(NAMES[c] for c in matches_ideal)} "
            f"({', '.join(f'{gaps_ideal[c]:+.1f} %' for c in matches_ideal)}, at overall ratios "
            f"{', '.join(f'{ideal_overall[c]:.2f}' for c in matches_ideal)}); elsewhere they stay "
            f"{', '.join(f'{NAMES[c]} {g:+.0f} %' for c, g in gaps_ideal.items() if g > 0)} above it, "
        )
    else:
        answer += ("Even ideal, lossless machines stay above the automatic on every cycle ("
                   + ", ".join(f"{NAMES[c]} {g:+.0f} %" for c, g in gaps_ideal.items()) + "), ")  # fmt: skip
    answer += (
        "because one ratio cannot keep the engine near its best efficiency from a launch to a cruise: the part of "
        "the gap the machines do not explain is the ratio spread a stepped automatic or a CVT has and this "
        "mechanism does not."
    )
    quick = {c: joint.gap(n, c) for c in CYCLES if (n := joint.best(c, t_default)) is not None}
    if gaps_today and min(gaps_today.values()) > 0.0:
        sentence = (
            f"No passive variator design matches the automatic: across {n_designs} designs on WLTC 3b, UDDS, HWFET "
            f"and US06 the best with today's gear machines still burns {min(gaps_today.values()):.0f}-"
            f"{max(gaps_today.values()):.0f} % more than a six-speed automatic on the same car "
            f"({min(quick.values()):.0f}-{max(quick.values()):.0f} % among designs that reach 100 km/h no slower than "
            f"the default's {t_default:.0f} s), and even lossless "
            f"machines {min(gaps_ideal.values()):+.0f} to {max(gaps_ideal.values()):+.0f} %, because the mechanism "
            "holds one ratio under drive torque ([docs/designs.md](docs/designs.md))."
        )
    else:
        sentence = answer

    text = "\n".join([
        "# Can any variator design match the automatic? The design study",
        "",
        f"Generated by `python scripts/make_designs_doc.py` at commit `{commit}`; do not edit by hand. "
        f"{n_designs} passive designs over four cycles ({4 * n_designs} drives) in {took:.0f} s on this machine, "
        "with `hmv_gym.designs` (the code under `hmv-gym designs`): the passive driver, the feasibility gate "
        "(no stall, oil below its limit, at most 1 % of the cycle outside the band) and, on every car of a study, "
        "the six-speed automatic and the ideal CVT driven by the same driver (same engine, mass and road load; "
        "their own gearing). A design's *gap* is its fuel against the automatic on the same car. A design *counts* "
        "on a cycle if it passes the gate there and reaches 100 km/h from rest at full throttle within 60 s.",
        "",
        "## The answer",
        "",
        answer,
        "",
        "## The default design against the references",
        "",
        *default_lines,
        "",
        f"0-100 km/h: the default variator {t_default:.1f} s after valve 17 shuts, the automatic {t_auto:.1f} s.",
        "",
        "## One parameter at a time",
        "",
        "From the default design (K 2.0, final drive 2.4, 100 cm³ machines with 10 % torque loss, relief 21 MPa, "
        "the 2.0 L engine, 1500 kg), each parameter alone over its range; the share of the default's gap to the "
        "automatic that its best value closes, and that value (0 %: the default value is the best):",
        "",
        *closed_lines,
        "",
        "What the derived parameters set: " + "; ".join(f"`{k}`: {v}" for k, v in DERIVED.items()) + ". So the "
        "engine-size rows flatter downsizing.",
        "",
        "![one at a time](img/designs_one_at_a_time.png)",
        "",
        "## The joint grids",
        "",
        f"With today's machines: `{' '.join(JOINT)}` ({len(joint.study.points)} designs). The best design per "
        "cycle:",
        "",
        *best_table(joint, default),
        "",
        f"The same, among designs no slower to 100 km/h than the default ({t_default:.1f} s):",
        "",
        *best_table(joint, default, limit=t_default),
        "",
        f"With ideal machines: `{' '.join(IDEAL)}` ({len(ideal.study.points)} designs):",
        "",
        *best_table(ideal, default),
        "",
        *coupling,
        "",
        "![joint grid](img/designs_joint.png)",
        "",
        "*Fuel of every design against each swept parameter (invalid: grey crosses), the automatic (dashed) and "
        "the CVT (dotted) on the same car, and the fuel averaged over the four cycles against 0-100 km/h with its "
        "Pareto front.*",
        "",
        "![ideal machines](img/designs_ideal.png)",
        "",
        "## A second ratio or a lock-up",
        "",
        "The series placement of valve 17 inside channel 22 would give the unit two ratios in motion (open: K; "
        "shut: locked 1:1, the hydraulic path idle). The model refuses it (`hydraulics.valve17_in_series: true` "
        "is an error): from rest its only path from node 1 to the case is relief valve 16, which opens above the "
        "engine's peak torque, so every launch stalls (docs/physics.md, §3). What the sweep can compute "
        "without it:",
        "",
        "- **A lock-up that keeps the ratio** (a clutch that carries the torque past the machines at K, as a "
        "converter's lock-up does) cannot do better than machines with no losses at that ratio, so the "
        "ideal-machine grid bounds it: it is the table above, still above the automatic where it says so.",
        "- **A second ratio** (the series variant's 1:1 is one): the gap of one design for all four cycles "
        "against each cycle's own best design, with today's machines and ideal ones, beside the CVT, which has "
        "the whole ratio spread:",
        "",
        *spread_lines,
        "",
        f"(one design for all four: {describe(joint, one)}; with ideal machines: {describe(ideal, one_ideal)}.) "
        "Each cycle's own best is not a bound on a two-ratio unit, which would change ratio within a cycle; it "
        "shows how far apart the best single ratios of city and highway driving lie, and what choosing between "
        "them per trip would give. A two-ratio variant worth modelling needs a launch device that does not stall "
        "the engine; the patents describe none.",
        "",
        "## How to rerun it, or run another study",
        "",
        "`python scripts/make_designs_doc.py` (this page), or any study from the command line, e.g. "
        "`hmv-gym designs --grid variator.k=1.5:3.0:16 final_drive_ratio=2:4:9 --cycle udds --cycle hwfet`: a "
        "table per design and cycle with the episode summary and `results_hash`, a figure, resumable after an "
        "interrupt; `hmv-gym designs --list-parameters` lists what can be swept, and `--address` spreads the "
        "chunks over a Ray cluster (below).",
        "",
    ])  # fmt: skip
    speed = section_text(args.out, SPEED)  # benchmarks/bench_designs.py's section, kept until it is rerun
    write_atomic(args.out, text + ("\n" + speed if speed else ""))
    replace_section(
        args.readme,
        "## Can another variator design match the automatic?",
        "## Can another variator design match the automatic?\n\n"
        f"{sentence} Generated by `python scripts/make_designs_doc.py`; run your own study with "
        "`hmv-gym designs --grid NAME=LOW:HIGH:N ... --cycle CYCLE`.\n\n",
        before="## Use",
    )
    print(f"written {args.out} ({n_designs} designs in {took:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
