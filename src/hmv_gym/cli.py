"""The ``hmv-gym`` command: ``simulate`` a policy over a cycle, list the ``cycles``.

Errors are one line on stderr (``hmv-gym: error: ...``) and exit code 2.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from hmv_gym.fileio import json_default, write_atomic
from hmv_gym.physics.energy import SINK_TERMS
from hmv_gym.physics.params import DRIVETRAINS

ENERGY_LABELS = {
    "engine_loss_j": "engine (heat, exhaust, friction)",
    "relief_j": "relief valve 16",
    "valve17_j": "valve 17 (launch slip)",
    "channel_j": "channel 22",
    "leakage_j": "pump and motor leakage",
    "makeup_j": "make-up valves (cavitation)",
    "machine_friction_j": "pump and motor friction",
    "carrier_drag_j": "carrier drag",
    "converter_j": "torque converter slip",
    "lockup_j": "lock-up clutch slip",
    "shift_j": "shift clutches",
    "mesh_j": "gear mesh",
    "spin_j": "spin (open clutches, churning)",
    "belt_j": "belt variator",
    "pump_j": "transmission oil pump",
    "accessory_j": "accessories",
    "final_drive_j": "final drive",
    "rolling_j": "rolling resistance",
    "aero_j": "aerodynamic drag",
    "grade_j": "grade",
    "brake_j": "friction brakes",
    "kinetic_j": "kinetic energy left",
    "hydraulic_j": "hydraulic storage left",
    "numerical_j": "numerical damping",
}


def format_summary(s: dict[str, Any]) -> str:
    """The table ``hmv-gym simulate`` prints."""
    j = s["j2951"]
    lines = [
        f"cycle                     {s['cycle']}{'' if s['completed'] else '  (NOT COMPLETED)'}",
        f"distance                  {s['distance_km']:.3f} km of {s['target_distance_km']:.3f} km",
        f"fuel                      {s['fuel_l_per_100km']:.2f} L/100 km   {s['fuel_g']:.1f} g   "
        f"{s['fuel_g'] / max(s['distance_km'], 1e-9):.1f} g/km",
        f"CO2                       {s['co2_g_per_km']:.1f} g/km",
        f"time outside the band     {s['time_outside_band_s']:.1f} s (not counting full throttle; "
        f"{s['time_outside_band_total_s']:.1f} s in all)",
        f"SAE J2951                 ER {j['ER']:+.2f} %  DR {j['DR']:+.2f} %  EER {j['EER']:+.2f} %  "
        f"ASCR {j['ASCR']:+.2f} %  IWR {j['IWR']:+.2f} %  RMSSE {j['RMSSE_kmh']:.2f} km/h",
        f"max oil temperature       {s['max_oil_temp_c']:.1f} °C   max engine speed {s['max_engine_rpm']:.0f} rpm",
        f"engine stalled            {'yes' if s['stalled'] else 'no'}",
        "",
        "where the fuel's energy went (share of the fuel's chemical energy)",
    ]
    e = s["energy"]
    fuel = e["fuel_j"]
    rows = [("engine_loss_j", fuel - e["engine_work_j"])] + [(k, e[k]) for k in SINK_TERMS]
    for key, value in rows:
        if abs(value) > 1e-4 * fuel:
            lines.append(f"  {ENERGY_LABELS[key]:<34} {value / 1e6:9.3f} MJ  {100 * value / fuel:6.2f} %")
    lines.append(f"  {'fuel (lower heating value)':<34} {fuel / 1e6:9.3f} MJ  100.00 %")
    lines.append(
        f"energy book residual      {e['residual_j']:.2e} J "
        f"({abs(e['residual_j']) / max(abs(e['engine_work_j']), 1e-9):.1e} of the engine work)"
    )
    return "\n".join(lines)


def _simulate(args: argparse.Namespace) -> int:
    import gymnasium as gym

    import hmv_gym  # noqa: F401  (registers the env)
    from hmv_gym.plots import episode_figure
    from hmv_gym.protocol.drivetrains import with_drivetrain
    from hmv_gym.protocol.evaluation import policy_by_name, run_episode

    params = with_drivetrain(args.config, args.drivetrain)
    if params.drivetrain != "variator":
        return _simulate_reference(args, params)
    env: Any = gym.make("HMVariator-v0", cycle=args.cycle, dt=args.dt, config=params).unwrapped
    policy = policy_by_name(args.policy, env, seed=args.seed, what="--policy")
    bar = None
    progress = None
    if not args.quiet:
        from tqdm import tqdm

        bar = tqdm(
            total=100,
            desc=f"{args.policy} on {env.cycle.name}",
            file=sys.stderr,
            leave=False,
            disable=None,  # no bar when stderr is not a terminal
            bar_format="{desc}: {percentage:3.0f}%|{bar}| {elapsed}<{remaining}",
        )

        def progress(frac: float) -> None:
            bar.n = round(100 * frac)
            bar.refresh()

    episode = run_episode(env, policy, seed=args.seed, record=args.plot is not None, progress=progress)
    if bar is not None:
        bar.close()
    s = episode.summary
    print(f"hmv-gym simulate --policy {args.policy} --cycle {args.cycle} (dt {args.dt} s)")
    print(format_summary(s))
    if args.json is not None:
        write_atomic(Path(args.json), json.dumps({"policy": args.policy, "seed": args.seed, **s}, indent=2,
                                                 default=json_default) + "\n")  # fmt: skip
        print(f"summary written to {args.json}")
    if args.plot is not None:
        title = f"{args.policy} on {env.cycle.name}: {s['fuel_l_per_100km']:.2f} L/100 km"
        episode_figure({args.policy: episode.trace}, env.batch.pt.engine_map, title, args.plot)
        print(f"figure written to {args.plot}")
    return 0


def _simulate_reference(args: argparse.Namespace, params: Any) -> int:
    """``simulate`` with a reference drivetrain: the passive driver, one compiled drive (stepped if plotting)."""
    from hmv_gym.protocol.drivetrains import drive, trace

    if args.policy != "passive":
        raise ValueError(
            f"--policy {args.policy!r} with drivetrain {params.drivetrain!r}: the reference drivetrains are "
            "driven by the passive driver only; use --policy passive"
        )
    if args.plot is not None:
        s, tr = trace(params, args.cycle, dt=args.dt)
    else:
        s = drive(params, args.cycle, dt=args.dt)[0]
    print(f"hmv-gym simulate --policy passive --drivetrain {params.drivetrain} --cycle {args.cycle} (dt {args.dt} s)")
    print(format_summary(s))
    if args.json is not None:
        write_atomic(Path(args.json), json.dumps({"policy": "passive", "seed": args.seed, **s}, indent=2,
                                                 default=json_default) + "\n")  # fmt: skip
        print(f"summary written to {args.json}")
    if args.plot is not None:
        from hmv_gym.physics.engine import load_engine_map
        from hmv_gym.plots import drivetrain_figure

        engine_map = load_engine_map(params.engine.fuel_map_csv, params.engine.curves_csv)
        title = f"passive driver, {params.drivetrain}, on {s['cycle']}: {s['fuel_l_per_100km']:.2f} L/100 km"
        drivetrain_figure({params.drivetrain: tr}, engine_map, title, args.plot)
        print(f"figure written to {args.plot}")
    return 0


def _cycles_import(args: argparse.Namespace) -> int:
    from hmv_gym.cycles import write_csv
    from hmv_gym.logs import from_log

    out = Path(args.out)
    found, report = from_log(args.log, time_column=args.time_column, speed_column=args.speed_column,
                             speed_unit=args.speed_unit, max_gap_s=args.max_gap_s,
                             parking_stop_s=args.parking_stop_s, split=args.split, name=out.stem,
                             smooth_s=args.smooth_s)  # fmt: skip
    for line in report.lines():
        print(line)
    for k, cyc in enumerate(found):
        path = out if k == 0 else out.with_name(f"{out.stem}_{k + 1}{out.suffix}")
        write_csv(cyc, path)
        print(f"written {path}: {cyc.duration_s:.0f} s, {cyc.distance_m / 1e3:.3f} km")
    return 0


def _cycles(args: argparse.Namespace) -> int:
    from hmv_gym import cycles

    print(f"{'name':<18} {'duration':>9} {'distance':>10} {'max speed':>11}  source")
    for name in cycles.available():
        c = cycles.load(name)
        print(
            f"{name:<18} {c.duration_s:>7.0f} s {c.distance_m / 1000:>7.3f} km {c.max_speed_kmh:>7.1f} km/h  {c.source}"
        )
    return 0


def _runs(path: str) -> str | tuple[str, ...]:
    """A run folder, or a folder of seed runs (``agents/sweep.py``'s output): the tuple of its runs."""
    p = Path(path)
    if p.is_dir() and not (p / "model.zip").exists():
        runs = tuple(str(r.parent) for r in sorted(p.glob("*/model.zip")))
        if runs:
            return runs
    return path


def _agent(spec: str, whole_row: bool = False, track: str = "regulatory") -> Any:
    """The agent ``spec`` names on ``track``; ``whole_row``: a default row over training seeds as the whole row.

    ``NAME=package.module:factory``: a factory that takes the env and returns a policy; ``NAME=PATH``: a PPO
    run folder, or (``whole_row``) a folder of seed runs.
    """
    from hmv_gym.protocol.leaderboard import Agent, default_agents, load_factory, ppo_agent

    defaults = default_agents(track)
    if "=" in spec:
        name, source = spec.split("=", 1)
        if not name:
            raise ValueError(f"--agent {spec!r}: expected NAME=PATH or NAME=package.module:factory")
        if ":" in source and not Path(source).exists():
            return Agent(name, load_factory(source))
        if not Path(source).exists():
            raise ValueError(f"--agent {spec!r}: {source!r} is neither a run folder nor package.module:factory")
        return Agent(name, _runs(source) if whole_row else source)
    if spec in defaults:
        if spec == "ppo" and not whole_row:  # a row over training seeds: its committed agent
            return Agent(spec, ppo_agent(track))
        return Agent(spec, defaults[spec])
    if Path(spec).is_dir():
        return Agent(Path(spec).name, spec)
    raise ValueError(f"--agent {spec!r}: expected one of {sorted(defaults)}, a PPO run folder, NAME=PATH or "
                     "NAME=package.module:factory")  # fmt: skip


def _evaluate(args: argparse.Namespace) -> int:
    from hmv_gym.protocol import fair
    from hmv_gym.protocol.leaderboard import PROTOCOL_CYCLES, evaluate
    from hmv_gym.protocol.tracks import track

    t = track(args.track)
    agent = _agent(args.agent, track=t.name)
    cycles = args.cycle or list(PROTOCOL_CYCLES)
    summaries = evaluate(agent, cycles, seeds=args.seeds)
    corrections = fair.corrections(sorted(set(cycles)))
    print(f"track {t.name}: {t.description}")
    print(
        f"{'cycle':<10} {'seed':>4} {'L/100 km':>9} {'fair':>7} {'fair chg':>8} {'outside s':>9} {'EER %':>7} "
        f"{'IWR %':>7} {'RMSSE':>6} {'jerk':>5} {'valve/km':>8}  valid"
    )
    for s in summaries:
        ok, why = t.gate(s)
        c = corrections[s["cycle"]]
        f = fair.score(s, c["correction"], c["base"])
        s["fair"] = f
        print(f"{s['cycle']:<10} {s['seed']:>4} {s['fuel_l_per_100km']:>9.2f} {f['fair_fuel_l_per_100km']:>7.2f} "
              f"{f['fair_change_pct']:>+7.2f}% {s['time_outside_band_s']:>9.1f} {s['j2951']['EER']:>+7.2f} "
              f"{s['j2951']['IWR']:>+7.2f} {s['j2951']['RMSSE_kmh']:>6.2f} {s['drivability']['rms_jerk_m_s3']:>5.2f} "
              f"{s['drivability']['valve_strokes_per_km']:>8.2f}  "
              f"{'yes' if ok else 'NO: ' + why}")  # fmt: skip
    if args.json is not None:
        write_atomic(Path(args.json), json.dumps(summaries, indent=2, default=json_default) + "\n")
        print(f"summaries written to {args.json}")
    return 0


def _leaderboard(args: argparse.Namespace) -> int:
    from hmv_gym.protocol.leaderboard import PROTOCOL_CYCLES, Agent, default_agents, run_leaderboard
    from hmv_gym.protocol.tracks import TRACKS, track

    tracks = args.track or list(TRACKS)
    agents = {}
    for t in tracks:
        track(t)
        rows = ([_agent(a, whole_row=True, track=t) for a in args.agent] if args.agent
                else [Agent(n, s) for n, s in default_agents(t).items()])  # fmt: skip
        if not any(a.name == "passive" for a in rows):
            rows.insert(0, Agent("passive", "passive"))
        agents[t] = rows

    def progress(message: str) -> None:
        print(f"  running {message}", file=sys.stderr)

    board = run_leaderboard(agents, args.cycle or PROTOCOL_CYCLES, args.out_dir,
                            progress=None if args.quiet else progress, tracks=tracks)  # fmt: skip
    out = Path(args.out_dir)
    print((out / "LEADERBOARD.md").read_text(encoding="utf-8"))
    print(f"written {out / 'LEADERBOARD.md'} and {out / 'leaderboard.json'} (commit {board['commit']})")
    return 0


def _rules(args: argparse.Namespace) -> int:
    from hmv_gym.policies.rule_based import PULSE_GLIDE, VALVE_SCHEDULE
    from hmv_gym.protocol.tuning import tune_pulse_glide, tune_valve_schedule

    print("regulatory rule: the passive driver's valve-17 ramp, on WLTC 3b and UDDS (best first)")
    for r in tune_valve_schedule()[: args.top]:
        print(f"  launch_opening {r['launch_opening']:<5g} shut_speed_factor {r['shut_speed_factor']:<5g} "
              f"{r['fuel_g']:8.1f} g  {'valid' if r['valid'] else 'INVALID'}")  # fmt: skip
    print(f"  in use: {VALVE_SCHEDULE}")
    print("eco rule: pulse and glide, on WLTC 3b and UDDS (best first)")
    for r in tune_pulse_glide()[: args.top]:
        print(f"  band_kmh {r['band_kmh']:<4g} glide_valve {r['glide_valve']:<3g} {r['fuel_g']:8.1f} g  "
              f"{'valid' if r['valid'] else 'INVALID'}")  # fmt: skip
    print(f"  in use: {PULSE_GLIDE}")
    return 0


def _oracle(args: argparse.Namespace) -> int:
    from hmv_gym.oracle import OracleGrid, oracle

    grid = OracleGrid(dv_m_s=args.dv, dt_s=args.dt_step)
    bar = None
    progress = None
    if not args.quiet:
        from tqdm import tqdm

        bar = tqdm(total=100, desc=f"oracle on {args.cycle} ({args.track})", file=sys.stderr, leave=False, disable=None,
                   bar_format="{desc}: {percentage:3.0f}%|{bar}| {elapsed}")  # fmt: skip

        def progress(frac: float) -> None:
            bar.n = round(100 * frac)
            bar.refresh()

    data = oracle(args.cycle, args.config, grid, track=args.track, use_cache=not args.no_cache, progress=progress)
    if bar is not None:
        bar.close()
    r, ok, why = data["replay"], data["replay_valid"], data["replay_invalid"]
    print(f"hmv-gym oracle --cycle {args.cycle} --track {args.track} (DP grid: {grid.dv_m_s:g} m/s x "
          f"{grid.dt_s:g} s; the replayed plan's {grid.plan_dv_m_s:g} m/s); fair fuel: the protocol's score "
          "(docs/protocol.md)")  # fmt: skip
    print(f"bound (DP, the least fair fuel the reduced model allows under the track)  "
          f"{data['bound_fuel_l_per_100km']:.2f} L/100 km   {data['bound_fuel_g']:.1f} g")  # fmt: skip
    print(f"replay (the plan driven through HMVariator-v0)  "
          f"{data['replay_fair']['fair_fuel_l_per_100km']:.2f} L/100 km fair, {r['fuel_l_per_100km']:.2f} raw   "
          f"{r['fuel_g']:.1f} g   "
          f"{'passes the track' if ok else 'INVALID: ' + why}")  # fmt: skip
    print(f"run time {data['run_time_s']:.1f} s")
    if args.json is not None:
        write_atomic(Path(args.json), json.dumps(data, indent=1, default=json_default) + "\n")
        print(f"written {args.json}")
    if args.plot is not None:
        from hmv_gym.plots import oracle_figure

        oracle_figure(data, args.cycle, args.config, args.plot)
        print(f"figure written to {args.plot}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``hmv-gym``."""
    parser = argparse.ArgumentParser(prog="hmv-gym", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    sim = sub.add_parser("simulate", help="drive one cycle with a policy and print the fuel and drive quality")
    sim.add_argument("--policy", default="passive", help="passive, random, or a saved PPO run folder")
    sim.add_argument("--cycle", default="wltc_3b", help="a name from 'hmv-gym cycles' or a CSV file")
    sim.add_argument("--dt", type=float, default=0.1, help="control step in seconds (default 0.1)")
    sim.add_argument("--config", default=None, help="YAML file overriding physical parameters")
    sim.add_argument("--drivetrain", default=None, choices=DRIVETRAINS,
                     help="transmission, overriding the config's 'drivetrain' (default: the config's)")  # fmt: skip
    sim.add_argument("--seed", type=int, default=0)
    sim.add_argument("--plot", default=None, help="write a PNG figure of the drive here")
    sim.add_argument("--json", default=None, help="write the episode summary as JSON here")
    sim.add_argument("--quiet", action="store_true", help="no progress bar")
    sim.set_defaults(func=_simulate)
    ev = sub.add_parser("evaluate", help="run an agent over the evaluation protocol (or given cycles)")
    ev.add_argument(
        "--agent",
        required=True,
        help="passive, random, drives less, rule, ppo, a PPO run folder, "
        "NAME=PATH or NAME=package.module:factory (the factory takes the env, returns obs -> action)",
    )
    ev.add_argument(
        "--track",
        default="regulatory",
        choices=("regulatory", "eco"),
        help="the track whose gates and rule/ppo agents apply (default regulatory)",
    )
    ev.add_argument("--cycle", action="append", help="a cycle (repeatable); default: the protocol's ten")
    ev.add_argument("--seeds", type=int, nargs="+", default=None, help="seeds (default: 0, or 0 1 2 if random)")
    ev.add_argument("--json", default=None, help="write the episode summaries as JSON here")
    ev.set_defaults(func=_evaluate)
    lb = sub.add_parser(
        "leaderboard", help="run the protocol over the agents, write LEADERBOARD.md and leaderboard.json"
    )
    lb.add_argument(
        "--agent",
        action="append",
        help="agents (repeatable; default: each track's passive, random, drives less, rule, ppo); NAME=DIR "
        "with DIR a folder of seed runs (agents/sweep.py) is one row over training seeds; "
        "NAME=package.module:factory a factory that takes the env and returns obs -> action",
    )
    lb.add_argument("--track", action="append", choices=("regulatory", "eco"), help="tracks (repeatable; default both)")
    lb.add_argument("--cycle", action="append", help="cycles (repeatable; default: the protocol's ten)")
    lb.add_argument("--out-dir", default=".", help="where the two files go (default: here)")
    lb.add_argument("--quiet", action="store_true")
    lb.set_defaults(func=_leaderboard)
    rules = sub.add_parser("rules", help="rerun the searches that tuned the rule-based agents, print the best")
    rules.add_argument("--top", type=int, default=5, help="how many settings to print (default 5)")
    rules.set_defaults(func=_rules)
    orc = sub.add_parser("oracle", help="the least fuel any policy can reach on a cycle (DP), and its replay")
    orc.add_argument("--cycle", required=True, help="a name from 'hmv-gym cycles' or a CSV file")
    orc.add_argument("--config", default=None, help="YAML file overriding physical parameters")
    orc.add_argument("--json", default=None, help="write bound, replay summary, grids and plan as JSON here")
    orc.add_argument("--plot", default=None, help="write a PNG of the plan, the replay and passive here")
    orc.add_argument(
        "--track",
        default="regulatory",
        choices=["regulatory", "eco"],
        help="the rules the bound and the replay keep (default regulatory)",
    )
    orc.add_argument("--dv", type=float, default=0.05, help="DP speed step in m/s (default 0.05, the leaderboard's)")
    orc.add_argument("--dt-step", type=float, default=1.0, help="DP time step in s (default 1.0)")
    orc.add_argument("--no-cache", action="store_true", help="recompute even if a cached result exists")
    orc.add_argument("--quiet", action="store_true", help="no progress bar")
    orc.set_defaults(func=_oracle)
    cyc = sub.add_parser("cycles", help="list the built-in drive cycles; 'cycles import LOG' makes a cycle of a log")
    cyc.set_defaults(func=_cycles)
    cyc_sub = cyc.add_subparsers(dest="cycles_command")
    imp = cyc_sub.add_parser("import", help="a driving log (GPS, OBD) as a cycle CSV: 1 Hz, gaps filled, parking cut")
    imp.add_argument("log", help="the log: a CSV with a time column (seconds or timestamps) and a speed column")
    imp.add_argument("--out", required=True, help="the cycle CSV to write (NAME_2.csv and on with --split)")
    imp.add_argument("--time-column", default=None, help="the time column (default: found by its name)")
    imp.add_argument("--speed-column", default=None, help="the speed column (default: found by its name)")
    imp.add_argument("--speed-unit", default=None, choices=("kmh", "mps", "mph"),
                     help="the speed's unit (default: from the column's name)")  # fmt: skip
    imp.add_argument("--max-gap-s", type=float, default=60.0, help="fill gaps up to this long (default 60 s)")
    imp.add_argument("--parking-stop-s", type=float, default=10.0,
                     help="a longer gap at rest becomes a stop this long (default 10 s)")  # fmt: skip
    imp.add_argument("--split", action="store_true", help="a longer gap while moving starts a new cycle")
    imp.add_argument("--smooth-s", type=int, default=0,
                     help="smooth the speed (GPS noise) by a centred moving average over this many seconds, odd, "
                          "3 to 31; stops kept (default 0: the log's speed)")  # fmt: skip
    imp.set_defaults(func=_cycles_import)
    docs = sub.add_parser(
        "docs",
        help="regenerate the generated docs (all, or the named ones), or --check which are stale (a source checkout)",
    )
    docs.add_argument("names", nargs="*", metavar="NAME", help="docs to make (default: all; --list names them)")
    docs.add_argument("--check", action="store_true", help="only say which docs are stale; exit 1 if any is")
    docs.add_argument("--list", action="store_true", help="name every generated doc, what it is and when it was made")
    docs.set_defaults(func=_docs)
    return parser


def _docs(args: argparse.Namespace) -> int:
    from hmv_gym import docgen

    return docgen.main(args.names, check=args.check, list_only=args.list)


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``hmv-gym`` console script."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args))
    except (ValueError, OSError, RuntimeError) as exc:
        print(f"hmv-gym: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("hmv-gym: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
