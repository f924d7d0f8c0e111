"""Write docs/oracle.md and its figures: the oracle's method, bound, replay and convergence on the cycles, per track.

Usage:  python scripts/make_oracle_doc.py [--out docs/oracle.md]

Every number comes from ``hmv-gym oracle --cycle C --track T`` (cached results are reused), the passive
drive and the committed leaderboard.json (for the best agent's rows).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
from pathlib import Path

from hmv_gym.fileio import write_atomic
from hmv_gym.oracle import OracleGrid, oracle, problem, solve_track
from hmv_gym.oracle.cache import CAUSAL_TARGETS, CAUSAL_TRAIN_CYCLE, REPLAY_TRIES
from hmv_gym.plots import oracle_figure
from hmv_gym.protocol import fair
from hmv_gym.protocol.cycle_sets import PROTOCOL_CYCLES, TRAIN_CYCLES
from hmv_gym.protocol.tracks import TRACKS, track
from hmv_gym.protocol.versioning import git_commit
from hmv_gym.units import GASOLINE_DENSITY_KG_L

ROOT = Path(__file__).resolve().parents[1]
CYCLES = (*PROTOCOL_CYCLES, *TRAIN_CYCLES)
FIGURES = (("regulatory", "hwfet"), ("regulatory", "ftp75"), ("eco", "hwfet"))
CONVERGENCE = ("wltc_low_3", "nedc")
AGENTS = ("ppo", "rule")  # the rows "best agent" is chosen from (not the probes or random)


def _best_agent(results: dict, cycle: str) -> str:
    """The best valid agent row on the board for ``cycle``: its fair fuel and name ('-' if none)."""
    cells = [(n, results[n]["cycles"][cycle]) for n in AGENTS if n in results and cycle in results[n]["cycles"]]
    valid = [(n, c) for n, c in cells if c["valid"]]
    if not valid:
        return "-" if not cells else "invalid"
    name, c = min(valid, key=lambda x: x[1]["fair_fuel_l_per_100km"]["mean"])
    return f"{c['fair_fuel_l_per_100km']['mean']:.2f} ({name})"


def _pct(a: float, b: float) -> str:
    return f"{100 * (a / b - 1):+.1f} %"


def main(argv: list[str] | None = None) -> int:
    """Run the oracle on every cycle and track, the convergence study, the figures; write the page."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=ROOT / "docs" / "oracle.md")
    args = parser.parse_args(argv)
    commit = git_commit()
    boards = json.loads((ROOT / "leaderboard.json").read_text())["tracks"]
    corrections = fair.corrections(list(CYCLES))
    g = OracleGrid()
    sections, gaps, split = [], {}, {}
    for t_name in TRACKS:
        rows, books = [], []
        for c in CYCLES:
            d = oracle(c, track=t_name)
            passive = corrections[c]["base"]["fuel_l_per_100km"]
            bound, rf = d["bound_fuel_l_per_100km"], d["replay_fair"]["fair_fuel_l_per_100km"]
            causal = d["causal"]
            cf = causal["fair"]["fair_fuel_l_per_100km"]
            gaps.setdefault(t_name, []).append((c, 100 * (rf / bound - 1), d["replay_valid"]))
            replay_g = rf * GASOLINE_DENSITY_KG_L * d["replay"]["distance_km"] * 1e-2 * 1e3  # fair g over its km
            steps_g = (d["bound_fuel_g"], d["bound_plan"]["plan_fair_g"], d["replay_plan"]["plan_fair_g"], replay_g)
            split.setdefault(t_name, []).append(
                f"| {c} | {_pct(steps_g[1], steps_g[0])} | {_pct(steps_g[2], steps_g[1])} | "
                f"{_pct(steps_g[3], steps_g[2])} | {d['replay_tries'][-1]['rules']}"
                + ("" if d["replay_valid"] else " (invalid)")
                + " |"
            )
            rows.append(
                f"| {c} | {passive:.2f} | **{bound:.2f}**{'' if d['bound_plan_passes'] else ' (no plan passed)'} | "
                f"{d['bound_plan_fair_l_per_100km']:.2f} | "
                f"{causal['plan_fair_l_per_100km']:.2f} | "
                f"{rf:.2f}{'' if d['replay_valid'] else ' (invalid: ' + d['replay_invalid'] + ')'} | "
                f"{d['replay']['fuel_l_per_100km']:.2f} | "
                f"{cf:.2f}{'' if causal['valid'] else ' (invalid: ' + causal['invalid'] + ')'} | "
                f"{_best_agent(boards[t_name]['results'], c) if c in PROTOCOL_CYCLES else '- (training)'} | "
                f"{_pct(bound, passive)} | {_pct(rf, bound)} | {_pct(cf, bound)} | "
                f"{d['run_time_s'] + causal['run_time_s']:.0f} s |"
            )
            o, e = d["optimism"], d["replay"]["energy"]
            books.append(
                f"| {c} | {o['fuel_kg']['excess_pct']:+.1f} % | {o['engine_work_j']['excess_pct']:+.1f} % | "
                f"{o['transmission_j']['excess_pct']:+.1f} % | {o['brake_j']['excess_pct']:+.1f} % | "
                f"{o['road_j']['excess_pct']:+.1f} % | {e['relief_j'] / 1e6:.2f} | {e['valve17_j'] / 1e6:.2f} | "
                f"{e['leakage_j'] / 1e6:.2f} | {d['replay']['max_oil_temp_c']:.0f} °C |"
            )
            print(rows[-1], file=sys.stderr)
        sections += [
            f"## {t_name}: bound, replay, causal reference, passive and the best agent (fair L/100 km)",
            "",
            f"{track(t_name).description}. *Plan*: the best plan under the rules on the DP's terms (the bound's "
            "primal side, at 600 rpm launches); *causal plan*: the receding-horizon controller's plan on the same "
            "model (its launch reserve included); *replay*: a plan under the same rules with the launch reserve, "
            "driven through the env (fair, and raw); *causal*: the controller's plan, replayed; *best "
            "agent*: the best valid PPO or rule row of the committed leaderboard.",
            "",
            "| cycle | passive | bound | plan | causal plan | replay | replay raw | causal | best agent | "
            "bound vs passive | replay vs bound | causal vs bound | run time |",
            "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
            *rows,
            "",
            f"### {t_name}: what the env charges beyond the DP, on the replay",
            "",
            "Each term: the env's energy book on the replay less the DP's charge for the same plan, as a share of the "
            "env's engine work (to first order, of its fuel); the fuel as a share of the DP's. Relief valve 16, valve "
            "17 and leakage: the env's terms (MJ), all of them in *transmission*. The DP charges the unit's steady "
            "losses only; what a term shows above 1 % is a simplification the replay pays for.",
            "",
            "| cycle | fuel | engine work | transmission | brakes | road | relief MJ | valve 17 MJ | leakage MJ | "
            "oil max |",
            "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
            *books,
            "",
        ]
    conv, worst = [], 0.0
    for t_name in TRACKS:
        for c in CONVERGENCE:
            slope = fair.corrections([c])[c]["correction"]["coef"][0]

            def bound(grid: OracleGrid, c: str = c, t_name: str = t_name, slope: float = slope) -> float:
                p = problem(c, grid=grid)
                return solve_track(p, track(t_name), slope, p.solve()[1]).bound.dual_g

            base = bound(g)
            dv = bound(dataclasses.replace(g, dv_m_s=g.dv_m_s / 2))
            dt = bound(dataclasses.replace(g, dt_s=g.dt_s / 2))
            worst = max(worst, abs(dv / base - 1), abs(dt / base - 1))
            conv.append(
                f"| {t_name} | {c} | {base:.1f} | {100 * (dv / base - 1):+.2f} % | {100 * (dt / base - 1):+.2f} % |"
            )
            print(conv[-1], file=sys.stderr)
    img = args.out.parent / "img"
    figs = []
    for t_name, c in FIGURES:
        path = oracle_figure(oracle(c, track=t_name), c, None, img / f"oracle_{t_name}_{c}.png")
        figs.append(f"![{t_name}, {c}](img/{path.name})")
    gap_text = []
    for t_name, items in gaps.items():
        within = [c for c, gap, ok in items if ok and gap <= 2.0]
        gap_text.append(
            f"- **{t_name}**: {len(within)} of {len(items)} cycles within 2 % ({', '.join(within) or 'none'}); "
            "the others: "
            + ", ".join(
                f"{c} {gap:+.1f} %{'' if ok else ' (invalid)'}" for c, gap, ok in items if not (ok and gap <= 2.0)
            )
            + "."
        )
    lines = [
        "# The oracle: the least fair fuel a policy can reach, per track",
        "",
        f"Generated by `python scripts/make_oracle_doc.py` at commit `{commit}`; do not edit by hand.",
        "",
        "`hmv-gym oracle --cycle NAME|file.csv --track regulatory|eco [--config F] [--json out.json] [--plot out.png]`",
        "runs a deterministic dynamic program over the whole cycle on a reduced model of the variator powertrain",
        "(`hmv_gym/oracle/`; the method in its package docstring), under the track's rules and on the protocol's fair",
        "score (docs/protocol.md), and drives a plan under the same rules through HMVariator-v0 with a tracker that",
        "knows the plan. The *bound* is a lower bound on the least fair fuel the reduced model allows under the",
        "track's rules; the *replay* is what the env gives; the *causal reference* is what a controller that sees",
        "only what an agent sees reaches on the same model, replayed the same way.",
        "",
        "## Method and assumptions",
        "",
        f"- State: the car's speed on a grid of {g.dv_m_s} m/s (the cost-to-go interpolated between grid speeds), "
        f"at steps of {g.dt_s} s, inside the trace band (or below it where even full load cannot keep up, as the "
        "gate excuses; only the states the car can reach), and whether the engine drives the car (coupled) or idles.",
        "- Decision: the next speed; it fixes the throttle and valve 17 (a positive wheel force needs the engine",
        "  coupled; coasting needs it not to be). The brakes are automatic.",
        "- Coupled, the engine runs where the unit's steady characteristic with the carrier held puts it",
        f"  (the virtual bench of the physics core, {g.bench_speeds} engine speeds x {g.bench_loads} loads); below "
        f"{g.min_engine_rpm:.0f} rpm, or where full load is short, the engine runs faster and the excess flow slips",
        "  through valve 17 at the same torque (a launch).",
        "- Decoupled, the engine idles; leaving the coupled state credits the overrun fuel cut-off while the engine",
        "  spins down, after the cut-off's 2.1 s delay (EPA ALPHA's, as the env) and only above its 5 m/s; coupling",
        "  again charges bringing the engine's inertia from idle to its speed at the engine's best efficiency.",
        "- **The track's rules** (`hmv_gym.oracle.dual`): the fair score's energy term (driving less energy per",
        "  distance than the trace is charged at the cycle's fair slope) and, on regulatory, the positive inertial",
        "  work (IWR) and the squared speed error (RMSSE) are sums over the steps, so they are priced on the stage",
        "  cost (Lagrange prices) and the prices tuned by bisection until the plan just passes. For any prices the",
        "  DP's optimum less the prices of the limits is a lower bound on the least fair fuel of a plan that keeps",
        "  them (weak duality); the *bound* is the best such value found, the *plan* the best passing plan, and the",
        "  two lie within 1 % on every cycle below. The indices are J2951's terms at the DP's step (1 s, unfiltered);",
        "  the env's at 10 Hz with J2951's filter judge the replays.",
        "- Optimistic where it simplifies (measured below, per track): no overrun drag of the unit, no relief or",
        "  valve-17 transients while coupling, rev-matching at best efficiency, the steady table's leakage and",
        "  viscous losses. Not guaranteed optimistic: the bench's oil is at 60 °C and the DP has no oil state (a",
        "  replay that overheats is invalid and the next plan prices its heat); a step averages the engine's point.",
        f"- The replayed plan is a grid-only DP ({g.plan_dv_m_s} m/s) under the same prices, launching at "
        f"{g.replay_launch_rpm:.0f} rpm or more (a torque reserve: lower launches stall the env's engine), 0.5 points",
        "  inside the IWR limits and 0.1 km/h inside RMSSE's; each replay's IWR above its plan's (the tracker adds",
        f"  inertial work) moves the next plan's range down by as much, up to {REPLAY_TRIES} plans. On eco the",
        f"  plan keeps {g.replay_margin_kmh} km/h inside the band (pulse and glide otherwise leaves it in the env).",
        "- **The causal reference** (`hmv_gym.oracle.causal`): every second the same DP over a 10 s horizon on the",
        "  trace an agent sees (now, +1, +2, +3, +5 and +10 s, linear between), the horizon's end valued at the",
        "  car's kinetic energy at the engine's best efficiency; the track's prices tuned on "
        f"{CAUSAL_TRAIN_CYCLE} only; on regulatory, feedback on the drive so far scales the IWR and RMSSE prices",
        f"  towards {CAUSAL_TARGETS[0]:+g} % and {CAUSAL_TARGETS[1]:g} km/h on the DP's terms; on eco, whichever of",
        f"  eco's prices and regulatory's with feedback replays better on {CAUSAL_TRAIN_CYCLE}. Its plan is replayed",
        "  by the same tracker. On eco the replay, too, is the better valid one of a plan under eco's rules and one",
        "  under regulatory's (which keeps eco's).",
        "",
        *sections,
        "## Gaps to the bound",
        "",
        "The replay against the bound, on the fair score:",
        "",
        *gap_text,
        "",
        "Where the gap comes from, in three steps of fair fuel: the bound to the best plan that passes (the duality",
        "gap), that plan to the replayed one (its 1200 rpm launches, the grid alone, 0.5 points inside IWR and 0.1",
        "km/h inside RMSSE, on eco 0.8 km/h inside the band), and the replayed plan on the DP's model to the env (the",
        "model's optimism, the tables above: relief valve 16 and valve 17 in launches and in the pulses' couplings,",
        "which the DP's steady table does not carry). *Rules*: the rules of the replayed plan (on eco the",
        "regulatory-rules plan replays better on every cycle: eco's pulse and glide loses more in the env than it",
        "saves in the DP).",
        "",
        *(
            line
            for t_name, rows in split.items()
            for line in (
                f"**{t_name}**",
                "",
                "| cycle | bound -> plan | plan -> replayed plan | replayed plan -> env | rules |",
                "|---|---:|---:|---:|---|",
                *rows,
                "",
            )
        ),
        *figs,
        "",
        "## Convergence",
        "",
        "Each track's bound, halving each grid step, on a short cycle (WLTC low) and on NEDC (g of fuel, fair):",
        "",
        "| track | cycle | bound at the default grid (g) | dv / 2 | dt / 2 |",
        "|---|---|---:|---:|---:|",
        *conv,
        "",
        f"**{'Converged' if worst < 0.005 else 'Not converged'}** to the 0.5 % criterion (the largest move "
        f"{100 * worst:.2f} %). `tests/test_oracle.py` checks both halvings per track on the first 300 s of WLTC",
        "low, and that a coarser grid cannot beat a finer one that contains it under the same prices.",
        "",
    ]
    write_atomic(args.out, "\n".join(lines))
    print(f"wrote {args.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
