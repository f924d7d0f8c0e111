"""The hmv-gym command: drive, score and study the hydro-mechanical differential variator.

Errors are one line on stderr (``hmv-gym: error: ...``) and exit code 2; an interrupt (Ctrl-C) stops
within a fraction of a second with exit code 130, leaving no half-written file.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import threading
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from hmv_gym import __version__
from hmv_gym.fileio import IN_FLIGHT, check_writable, check_writable_dir, json_default, write_atomic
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
        f"fuel                      {s['fuel_l_per_100km']:.2f} L/100 km   {s['fuel_mpg_us']:.1f} mpg (US)   "
        f"{s['fuel_g']:.1f} g   {s['fuel_g'] / max(s['distance_km'], 1e-9):.1f} g/km",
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


def _header(command: str, **fields: Any) -> str:
    """The first line of a run: the command and what it runs on (``policy passive, cycle wltc_3b, ...``)."""
    return f"hmv-gym {command}: " + ", ".join(f"{name} {value}" for name, value in fields.items())


def _config_name(config: str | None) -> str:
    return config if config is not None else "default (hmv_gym's built-in car)"


def _check_outputs(
    args: argparse.Namespace, files: Sequence[str] = ("json", "plot"), folders: Sequence[str] = ()
) -> None:
    """Check every output path the command was given before its work starts (a folder, no permission: now)."""
    for name in files:
        if getattr(args, name, None) is not None:
            check_writable(getattr(args, name), f"--{name.replace('_', '-')}")
    for name in folders:
        if getattr(args, name, None) is not None:
            check_writable_dir(getattr(args, name), f"--{name.replace('_', '-')}")


def _simulate(args: argparse.Namespace) -> int:
    import gymnasium as gym

    import hmv_gym  # noqa: F401  (registers the env)
    from hmv_gym.plots import episode_figure
    from hmv_gym.protocol.drivetrains import with_drivetrain
    from hmv_gym.protocol.evaluation import policy_by_name, run_episode

    _check_outputs(args)
    params = with_drivetrain(args.config, args.drivetrain)
    header = _header("simulate", policy=args.policy, cycle=args.cycle, config=_config_name(args.config),
                     drivetrain=params.drivetrain, dt=f"{args.dt:g} s", seed=args.seed)  # fmt: skip
    if params.drivetrain != "variator":
        return _simulate_reference(args, params, header)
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
    print(header)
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


def _simulate_reference(args: argparse.Namespace, params: Any, header: str) -> int:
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
    print(header)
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


_IMPORT_FLAGS = {"from_log: smooth_s": "--smooth-s", "from_log: max_gap_s": "--max-gap-s",
                 "from_log: parking_stop_s": "--parking-stop-s"}  # fmt: skip
"""``from_log``'s names for its arguments, and the flags of ``hmv-gym cycles import`` they came from."""


def _cycles_import(args: argparse.Namespace) -> int:
    from hmv_gym.cycles import write_csv
    from hmv_gym.logs import from_log

    out = check_writable(args.out, "--out")
    try:
        found, report = from_log(args.log, time_column=args.time_column, speed_column=args.speed_column,
                                 speed_unit=args.speed_unit, max_gap_s=args.max_gap_s,
                                 parking_stop_s=args.parking_stop_s, split=args.split, name=out.stem,
                                 smooth_s=args.smooth_s, grade_column=args.grade_column,
                                 strict_time=args.strict_time)  # fmt: skip
    except ValueError as exc:  # the flag the user typed, not the function's argument
        message = str(exc)
        for internal, flag in _IMPORT_FLAGS.items():
            message = message.replace(internal, flag)
        raise ValueError(message) from None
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


def _bar(total: int, desc: str, quiet: bool) -> Any:
    """A tqdm bar on stderr (none with ``quiet``, or when stderr is not a terminal)."""
    from tqdm import tqdm

    return tqdm(total=total, desc=desc, file=sys.stderr, leave=False, disable=True if quiet else None)


def _evaluate(args: argparse.Namespace) -> int:
    from hmv_gym.protocol import fair
    from hmv_gym.protocol.cycle_sets import epa_combined
    from hmv_gym.protocol.leaderboard import PROTOCOL, PROTOCOL_CYCLES, episode_seeds, evaluate
    from hmv_gym.protocol.tracks import track
    from hmv_gym.units import mpg_us

    _check_outputs(args, files=("json",))
    t = track(args.track)
    agent = _agent(args.agent, whole_row=True, track=t.name)  # a row over training seeds: all its runs
    cycles = args.cycle or list(PROTOCOL_CYCLES)
    members = agent.members()
    seeds = episode_seeds(agent, args.seeds)
    print(_header("evaluate", agent=agent.name, track=t.name, cycles=len(cycles), runs=len(members),
                  seeds=" ".join(map(str, seeds)), config=_config_name(None),
                  dt=f"{PROTOCOL['dt_s']:g} s"))  # fmt: skip
    kind = agent.describe()["kind"]
    print(f"agent {agent.name}: {kind}" + (f" ({', '.join(str(m.source) for m in members)})"
                                           if len(members) > 1 else ""))  # fmt: skip
    print(f"track {t.name}: {t.description}")
    corrections = fair.corrections(sorted(set(cycles)))
    bar = _bar(len(cycles) * len(members) * len(seeds), f"{agent.name} on {len(cycles)} cycle(s)", args.quiet)
    summaries = evaluate(agent, cycles, seeds=args.seeds, progress=lambda s: bar.update(1))
    bar.close()
    print(
        f"{'cycle':<10} {'agent':<12} {'seed':>4} {'L/100 km':>9} {'mpg':>5} {'fair':>7} {'fair chg':>8} "
        f"{'outside s':>9} {'EER %':>7} {'IWR %':>7} {'RMSSE':>6} {'jerk':>5} {'valve/km':>8}  valid"
    )
    for s in summaries:
        ok, why = t.gate(s)
        c = corrections[s["cycle"]]
        f = fair.score(s, c["correction"], c["base"])
        s["fair"] = f
        s["valid"] = ok
        print(f"{s['cycle']:<10} {s['agent']:<12} {s['seed']:>4} {s['fuel_l_per_100km']:>9.2f} "
              f"{s['fuel_mpg_us']:>5.1f} {f['fair_fuel_l_per_100km']:>7.2f} "
              f"{f['fair_change_pct']:>+7.2f}% {s['time_outside_band_s']:>9.1f} {s['j2951']['EER']:>+7.2f} "
              f"{s['j2951']['IWR']:>+7.2f} {s['j2951']['RMSSE_kmh']:>6.2f} {s['drivability']['rms_jerk_m_s3']:>5.2f} "
              f"{s['drivability']['valve_strokes_per_km']:>8.2f}  "
              f"{'yes' if ok else 'NO: ' + why}")  # fmt: skip
    raw = {c: [s["fuel_l_per_100km"] for s in summaries if s["cycle"] == c] for c in cycles}
    fair_fuel = {c: [s["fair"]["fair_fuel_l_per_100km"] for s in summaries if s["cycle"] == c] for c in cycles}
    means = {c: {"fuel_l_per_100km": sum(raw[c]) / len(raw[c]), "fair_fuel_l_per_100km": sum(fair_fuel[c]) / len(
        fair_fuel[c])} for c in dict.fromkeys(cycles)}  # fmt: skip
    rows = dict(means)
    rows["mean of the cycles"] = {k: sum(m[k] for m in means.values()) / len(means) for k in next(iter(means.values()))}
    combined = epa_combined({c: m["fuel_l_per_100km"] for c, m in means.items()})
    fair_combined = epa_combined({c: m["fair_fuel_l_per_100km"] for c, m in means.items()})
    if combined is not None and fair_combined is not None:
        rows[f"EPA combined ({combined[0]})"] = {"fuel_l_per_100km": combined[1],
                                                 "fair_fuel_l_per_100km": fair_combined[1]}  # fmt: skip
    for row in rows.values():
        row["fuel_mpg_us"] = mpg_us(row["fuel_l_per_100km"])
    valid = sum(s["valid"] for s in summaries)
    print(f"\nmean over {len(members) * len(seeds)} drive(s) per cycle   {'L/100 km':>9} {'mpg':>5} {'fair':>7}")
    for name, row in rows.items():
        print(f"  {name:<36} {row['fuel_l_per_100km']:>9.2f} {row['fuel_mpg_us']:>5.1f} "
              f"{row['fair_fuel_l_per_100km']:>7.2f}")  # fmt: skip
    print(f"valid drives: {valid} of {len(summaries)} (the {t.name} track's gate)")
    if args.json is not None:
        out = {"agent": agent.name, "kind": kind, "track": t.name, "cycles": cycles, "seeds": seeds,
               "valid_drives": valid, "means": rows, "summaries": summaries}  # fmt: skip
        write_atomic(Path(args.json), json.dumps(out, indent=2, default=json_default) + "\n")
        print(f"summaries and means written to {args.json}")
    return 0


def _leaderboard(args: argparse.Namespace) -> int:
    from hmv_gym.protocol.leaderboard import PROTOCOL_CYCLES, Agent, default_agents, run_leaderboard
    from hmv_gym.protocol.tracks import TRACKS, track

    _check_outputs(args, files=(), folders=("out_dir",))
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
                            progress=None if args.quiet else progress, tracks=tracks,
                            with_oracle=not args.no_oracle)  # fmt: skip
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

    _check_outputs(args)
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
    print(_header("oracle", cycle=args.cycle, track=args.track, config=_config_name(args.config),
                  grid=f"{grid.dv_m_s:g} m/s x {grid.dt_s:g} s (the replayed plan's {grid.plan_dv_m_s:g} m/s)")
          + "; fair fuel: the protocol's score (docs/protocol.md)")  # fmt: skip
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


def _designs(args: argparse.Namespace) -> int:
    from hmv_gym import designs
    from hmv_gym.plots import designs_figure

    if args.list_parameters:
        return _list_parameters(designs, args.config)
    out = check_writable(args.out, "--out")
    plot = None if args.plot == "none" else check_writable(args.plot or out.with_suffix(".png"), "--plot")
    cycles = args.cycle or ["wltc_3b"]
    if (args.grid is None) == (args.sample is None):
        raise ValueError("hmv-gym designs: expected --grid NAME=VALUES ... or --sample N --range NAME=LOW:HIGH ...")
    if args.sample is not None:
        if not args.range:
            raise ValueError("--sample: expected --range NAME=LOW:HIGH for each parameter to sample")
        study = designs.Study.sample(args.range, args.sample, cycles, args.config, seed=args.seed)
    else:
        if args.range:
            raise ValueError("--range goes with --sample N; a grid's values are --grid NAME=LOW:HIGH:N")
        study = designs.Study.grid(args.grid, cycles, args.config)
    print(_header("designs", designs=len(study.points), cycles=" ".join(study.cycles), config=_config_name(args.config),
                  where=args.address or "this machine", dt=f"{study.dt:g} s"))  # fmt: skip
    print(f"study: {study.how}; the passive driver; the automatic and the CVT on each of the "
          f"{len(designs.cars(study))} car(s) as references")  # fmt: skip
    bar = _bar(len(study.points), "designs", args.quiet)

    def progress(done: int, total: int) -> None:
        bar.n = done
        bar.refresh()

    started = time.perf_counter()
    table = designs.run(study, out, address=args.address, chunk=args.chunk, restart=args.restart, progress=progress,
                        log=lambda m: print(m, file=sys.stderr))  # fmt: skip
    bar.close()
    took = time.perf_counter() - started
    records = table.records()
    print(f"{'cycle':<10} {'automatic':>9} {'CVT':>7} {'best valid variator design (L/100 km)':>38}  "
          f"{'vs automatic':>12}  invalid  best design")  # fmt: skip
    for c in study.cycles:
        rows = [r for r in records if r["cycle"] == c]
        auto = [r["fuel_l_per_100km"] for r in rows if r["drivetrain"] == "automatic"]
        cvt = [r["fuel_l_per_100km"] for r in rows if r["drivetrain"] == "cvt"]
        ok = [r for r in rows if r["drivetrain"] == "variator" and r["valid"]]
        bad = sum(1 for r in rows if r["drivetrain"] == "variator" and not r["valid"])
        refs = f"{auto[0]:>9.2f} {cvt[0]:>7.2f}" if len(auto) == 1 else f"{'per car':>9} {'per car':>7}"
        if not ok:
            print(f"{c:<10} {refs} {'no valid design':>38}  {'':>12}  {bad:>7}")
            continue
        best = min(ok, key=lambda r: r["fuel_l_per_100km"])
        ref = next(r for r in rows if r["drivetrain"] == "automatic" and r["car"] == best["car"])
        gap = 100.0 * (best["fuel_l_per_100km"] / ref["fuel_l_per_100km"] - 1.0)
        print(f"{c:<10} {refs} {best['fuel_l_per_100km']:>38.2f}  {gap:>+11.1f}%  {bad:>7}  "
              f"{study.label(int(best['design']))}")  # fmt: skip
    reasons: dict[str, int] = {}
    for r in records:
        if r["drivetrain"] == "variator" and not r["valid"]:
            why = str(r["invalid_reason"]).split(" s outside")[0]
            key = "out of the band" if why != r["invalid_reason"] else str(r["invalid_reason"])
            reasons[key] = reasons.get(key, 0) + 1
    if reasons:
        print("invalid drives: " + ", ".join(f"{n} {why}" for why, n in sorted(reasons.items())))
    print(f"{table.computed} of {len(study.points) + 2 * len(designs.cars(study))} designs and references driven "
          f"in this run, in {took:.1f} s")  # fmt: skip
    print(f"table written to {out}")
    if plot is not None:
        title = f"{len(study.points)} variator designs ({study.how}) on {', '.join(study.cycles)}"
        designs_figure(records, study.names, study.cycles, title, plot)
        print(f"figure written to {plot}")
    return 0


def _list_parameters(designs: Any, config: str | None) -> int:
    base = designs.base_config(config)
    print("derived parameters:")
    for name, what in designs.DERIVED.items():
        print(f"  {name:<32} {what}")
    print("config keys (section.key, or the key alone where it is in one section), with the base car's value:")
    for section in designs.SWEPT_SECTIONS:
        for key, value in base[section].items():
            if isinstance(value, (int, float)) and not isinstance(value, bool):
                print(f"  {section + '.' + key:<32} {value:g}")
    return 0


class _Help(argparse.ArgumentDefaultsHelpFormatter, argparse.RawDescriptionHelpFormatter):
    """Every flag's default in its help; descriptions and epilogs as written."""

    def _get_help_string(self, action: argparse.Action) -> str | None:
        if action.default is None or action.default is False:  # "(default: None)" says nothing
            return action.help
        return super()._get_help_string(action)


EPILOG = """'hmv-gym COMMAND --help' gives each command's flags and their defaults.
first run:  hmv-gym simulate --policy passive --cycle wltc_3b"""


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``hmv-gym``."""
    parser = argparse.ArgumentParser(prog="hmv-gym", description=__doc__.splitlines()[0], epilog=EPILOG,
                                     formatter_class=_Help)  # fmt: skip
    parser.add_argument("--version", action="version", version=f"hmv-gym {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND", title="commands")
    sub_parser = sub.add_parser

    def add(name: str, help: str) -> argparse.ArgumentParser:  # noqa: A002  (argparse's own word)
        return sub_parser(name, help=help, description=help[0].upper() + help[1:] + ".", formatter_class=_Help)

    sim = add("simulate", "drive one cycle with a policy and print the fuel and drive quality")
    sim.add_argument("--policy", default="passive", help="passive, random, or a saved PPO run folder")
    sim.add_argument("--cycle", default="wltc_3b", help="a name from 'hmv-gym cycles' or a CSV file")
    sim.add_argument("--dt", type=float, default=0.1, help="control step in seconds")
    sim.add_argument("--config", default=None, help="YAML file overriding physical parameters")
    sim.add_argument("--drivetrain", default=None, choices=DRIVETRAINS,
                     help="transmission, overriding the config's 'drivetrain' (default: the config's)")  # fmt: skip
    sim.add_argument("--seed", type=int, default=0, help="the episode's seed (the random policy's actions)")
    sim.add_argument("--plot", default=None, help="write a PNG figure of the drive here")
    sim.add_argument("--json", default=None, help="write the episode summary as JSON here")
    sim.add_argument("--quiet", action="store_true", help="no progress bar")
    sim.set_defaults(func=_simulate)
    ev = add("evaluate", "run an agent over the evaluation protocol (or given cycles)")
    ev.add_argument(
        "--agent",
        required=True,
        help="passive, random, 'drives less', rule, ppo (the row over its training seeds), a PPO run folder, a "
        "folder of seed runs, NAME=PATH or NAME=package.module:factory (the factory takes the env, returns "
        "obs -> action)",
    )
    ev.add_argument(
        "--track",
        default="regulatory",
        choices=("regulatory", "eco"),
        help="the track whose gates and rule/ppo agents apply",
    )
    ev.add_argument("--cycle", action="append", help="a cycle (repeatable); default: the protocol's ten")
    ev.add_argument("--seeds", type=int, nargs="+", default=None, help="seeds (default: 0, or 0 1 2 if random)")
    ev.add_argument("--json", default=None, help="write the agent, the per-cycle means and every summary as JSON here")
    ev.add_argument("--quiet", action="store_true", help="no progress bar")
    ev.set_defaults(func=_evaluate)
    lb = add("leaderboard", "run the protocol over the agents, write LEADERBOARD.md and leaderboard.json")
    lb.add_argument(
        "--agent",
        action="append",
        help="agents (repeatable; default: each track's passive, random, drives less, rule, ppo); NAME=DIR "
        "with DIR a folder of seed runs (agents/sweep.py) is one row over training seeds; "
        "NAME=package.module:factory a factory that takes the env and returns obs -> action",
    )
    lb.add_argument("--track", action="append", choices=("regulatory", "eco"), help="tracks (repeatable; default both)")
    lb.add_argument("--cycle", action="append", help="cycles (repeatable; default: the protocol's ten)")
    lb.add_argument("--out-dir", default=".", help="where the two files go")
    lb.add_argument("--quiet", action="store_true", help="no line per drive on stderr")
    lb.add_argument("--no-oracle", action="store_true",
                    help="leave out the oracle's reference and the shares of its saving (a cold oracle cell "
                    "takes minutes; the ranked rows do not change)")  # fmt: skip
    lb.set_defaults(func=_leaderboard)
    rules = add("rules", "rerun the searches that tuned the rule-based agents, print the best")
    rules.add_argument("--top", type=int, default=5, help="how many settings to print")
    rules.set_defaults(func=_rules)
    orc = add("oracle", "the least fair fuel any policy can reach on a cycle (DP), and its replay")
    orc.add_argument("--cycle", required=True, help="a name from 'hmv-gym cycles' or a CSV file")
    orc.add_argument("--config", default=None, help="YAML file overriding physical parameters")
    orc.add_argument("--json", default=None, help="write bound, replay summary, grids and plan as JSON here")
    orc.add_argument("--plot", default=None, help="write a PNG of the plan, the replay and passive here")
    orc.add_argument(
        "--track",
        default="regulatory",
        choices=["regulatory", "eco"],
        help="the rules the bound and the replay keep",
    )
    orc.add_argument("--dv", type=float, default=0.05, help="DP speed step in m/s (the leaderboard's)")
    orc.add_argument("--dt-step", type=float, default=1.0, help="DP time step in s (the leaderboard's)")
    orc.add_argument("--no-cache", action="store_true", help="recompute (and replace) a cached result")
    orc.add_argument("--quiet", action="store_true", help="no progress bar")
    orc.set_defaults(func=_oracle)
    des = add("designs", "sweep passive variator designs (grid or sample) over cycles against the automatic and CVT")
    des.add_argument("--grid", nargs="+", metavar="NAME=VALUES",
                     help="a grid: every combination of NAME=LOW:HIGH:N (N values), NAME=A,B,C or NAME=A; "
                          "NAME a config key (section.key, or the key alone) or a derived one "
                          "(--list-parameters)")  # fmt: skip
    des.add_argument("--sample", type=int, default=None, metavar="N",
                     help="instead of a grid, N designs of a Latin hypercube over the --range values")  # fmt: skip
    des.add_argument("--range", nargs="+", metavar="NAME=LOW:HIGH", help="the ranges --sample draws from")
    des.add_argument("--seed", type=int, default=0, help="the --sample's seed")
    des.add_argument("--cycle", action="append", help="a cycle (repeatable; default: wltc_3b)")
    des.add_argument("--config", default=None, help="YAML file of the base car (default: the built-in one)")
    des.add_argument("--out", default="designs.csv",
                     help="the table (CSV; also .parquet where pyarrow is installed); a study interrupted here "
                          "resumes from OUT.partial")  # fmt: skip
    des.add_argument("--plot", default=None, help="the figure (default: OUT with .png; 'none': no figure)")
    des.add_argument("--address", default=None,
                     help="a Ray cluster to spread the chunks over: auto or ray://HEAD:10001 (default: this machine "
                          "without Ray)")  # fmt: skip
    des.add_argument("--chunk", type=int, default=100, help="designs per compiled call (and per Ray task)")
    des.add_argument("--restart", action="store_true", help="replace a different or unfinished study at --out")
    des.add_argument("--list-parameters", action="store_true", help="list what can be swept, and stop")
    des.add_argument("--quiet", action="store_true", help="no progress bar")
    des.set_defaults(func=_designs)
    cyc = add("cycles", "list the built-in drive cycles; 'cycles import LOG' makes a cycle of a log")
    cyc.set_defaults(func=_cycles)
    cyc_sub = cyc.add_subparsers(dest="cycles_command", metavar="import", help="make a cycle of a driving log")
    imp = cyc_sub.add_parser("import", help="a driving log (GPS, OBD) as a cycle CSV: 1 Hz, gaps filled, parking cut",
                             formatter_class=_Help)  # fmt: skip
    imp.add_argument("log", help="the log: a CSV with a time column (seconds or timestamps) and a speed column")
    imp.add_argument("--out", required=True, help="the cycle CSV to write (NAME_2.csv and on with --split)")
    imp.add_argument("--time-column", default=None, help="the time column (default: found by its name)")
    imp.add_argument("--speed-column", default=None, help="the speed column (default: found by its name)")
    imp.add_argument("--speed-unit", default=None, choices=("kmh", "mps", "mph"),
                     help="the speed's unit (default: from the column's name)")  # fmt: skip
    imp.add_argument("--max-gap-s", type=float, default=60.0, help="fill gaps up to this long, in seconds")
    imp.add_argument("--parking-stop-s", type=float, default=10.0,
                     help="a longer gap at rest becomes a stop this long, in seconds")  # fmt: skip
    imp.add_argument("--grade-column", default=None,
                     help="the grade column, rise over run (default: 'grade' or 'cycGrade' if there is one, "
                          "else level)")  # fmt: skip
    imp.add_argument("--strict-time", action="store_true",
                     help="refuse rows out of time order and repeated times (default: sort them, keep the "
                          "first)")  # fmt: skip
    imp.add_argument("--split", action="store_true", help="a longer gap while moving starts a new cycle")
    imp.add_argument("--smooth-s", type=int, default=0,
                     help="smooth the speed (GPS noise) by a centred moving average over this many seconds, odd, "
                          "3 to 31; stops kept (0: the log's speed)")  # fmt: skip
    imp.set_defaults(func=_cycles_import)
    docs = add("docs", "regenerate the generated docs (all, or the named ones), or --check which are stale (a source "
               "checkout)")  # fmt: skip
    docs.add_argument("names", nargs="*", metavar="NAME", help="docs to make (default: all; --list names them)")
    docs.add_argument("--check", action="store_true", help="only say which docs are stale; exit 1 if any is")
    docs.add_argument("--list", action="store_true", help="name every generated doc, what it is and when it was made")
    docs.set_defaults(func=_docs)
    return parser


def _docs(args: argparse.Namespace) -> int:
    from hmv_gym import docgen

    return docgen.main(args.names, check=args.check, list_only=args.list)


class CompileNotice:
    """Say once on stderr, when numba starts compiling a kernel, that the physics kernels are compiling.

    Numba compiles a kernel only when its disk cache has none for this version of the sources
    (``hmv_gym.physics.numerics``); its ``numba:compile`` event fires then and only then, so the notice
    comes exactly on a first run (after the command's input is checked), and never on a cached one.
    Use as a context manager around the command.
    """

    def __init__(self) -> None:
        from numba.core import event

        notice = self

        class Listener(event.Listener):
            def on_start(self, event: Any) -> None:
                notice.started()

            def on_end(self, event: Any) -> None:
                pass

        self._listener = Listener()
        self.shown = False

    def started(self) -> None:
        """The first compile of the run: print the notice (once)."""
        if not self.shown:
            self.shown = True
            from hmv_gym.physics.numerics import CACHE_ROOT

            print(compile_notice_text(str(CACHE_ROOT)), file=sys.stderr, flush=True)

    def __enter__(self) -> CompileNotice:
        from numba.core import event

        event.register("numba:compile", self._listener)
        return self

    def __exit__(self, *exc: object) -> None:
        from numba.core import event

        event.unregister("numba:compile", self._listener)


def compile_notice_text(cache_root: str) -> str:
    """The line :class:`CompileNotice` prints (the README's sample shows it)."""
    return ("hmv-gym: compiling the physics kernels, once for this version of the sources (25-51 s for the "
            f"README's first command on a 2-core machine); later runs load them from {cache_root}")  # fmt: skip


def _interruptible(func: Callable[[], int]) -> int:
    """Run ``func`` in a worker thread so that Ctrl-C acts at once, even inside a long compiled call.

    A compiled kernel (numba) cannot be interrupted, and Python acts on a signal only between its own
    steps, so the main thread waits here and the work runs beside it. On Ctrl-C this removes the
    temporary files being written (:data:`hmv_gym.fileio.IN_FLIGHT`; every file is written through one,
    so no half-written file is left) and ends the process with exit code 130.
    """
    outcome: dict[str, Any] = {}

    def work() -> None:
        try:
            outcome["code"] = func()
        except BaseException as exc:  # handed to the main thread as it is
            outcome["error"] = exc

    worker = threading.Thread(target=work, name="hmv-gym", daemon=True)
    worker.start()
    try:
        while worker.is_alive():
            worker.join(0.1)
    except KeyboardInterrupt:
        for tmp in list(IN_FLIGHT):
            tmp.unlink(missing_ok=True)
        print("\nhmv-gym: interrupted", file=sys.stderr, flush=True)
        sys.stdout.flush()
        os._exit(130)  # the worker may be inside a compiled call; nothing it holds is half-written
    if "error" in outcome:
        raise outcome["error"]
    return int(outcome["code"])


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``hmv-gym`` console script."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        with CompileNotice():
            return _interruptible(lambda: int(args.func(args)))
    except (ValueError, OSError, RuntimeError) as exc:
        print(f"hmv-gym: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("hmv-gym: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
