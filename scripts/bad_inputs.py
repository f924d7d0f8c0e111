"""Try every kind of bad input on the library and list the message each gets (docs/reliability.md).

Usage:  python scripts/bad_inputs.py [--out docs/reliability.md]

Each case must raise ``ValueError`` (or, for stepping a finished episode,
``RuntimeError``); the script fails if one does not.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import os
import sys
import tempfile
from collections.abc import Callable
from pathlib import Path

import gymnasium as gym
import numpy as np

import hmv_gym  # noqa: F401
from hmv_gym import cycles
from hmv_gym.cli import build_parser
from hmv_gym.docgen import replace_section
from hmv_gym.fileio import read_cache
from hmv_gym.logs import from_log
from hmv_gym.oracle import oracle, problem
from hmv_gym.oracle.causal import CausalPrices, mpc_plan
from hmv_gym.oracle.dual import evaluate, limits
from hmv_gym.physics import load_engine_map, load_params
from hmv_gym.protocol.tracks import track
from hmv_gym.rl.config import load_ppo_config, with_overrides

ROOT = Path(__file__).resolve().parents[1]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=ROOT / "docs" / "reliability.md")
    args = parser.parse_args(argv)
    tmp = Path(tempfile.mkdtemp())

    def csv(name: str, text: str | bytes) -> Path:
        p = tmp / name
        p.write_bytes(text if isinstance(text, bytes) else text.encode())
        return p

    def cli(*argv: str) -> object:
        """An ``hmv-gym`` command as ``main`` runs it, but raising its error (main prints it as one line)."""
        args = build_parser().parse_args(list(argv))
        args.compiled = None
        return args.func(args)

    def stderr_of(call: Callable[[], object]) -> str:
        err = io.StringIO()
        with contextlib.redirect_stderr(err):
            call()
        return err.getvalue().strip()

    blocker = csv("a_file", "x")
    folder = tmp / "a_folder"
    folder.mkdir()
    ppo = load_ppo_config(ROOT / "configs" / "ppo" / "hmvariator.yaml")
    log = "time_s,speed_kmh\n0,0\n1,3\n2,4\n"
    env = gym.make("HMVariator-v0").unwrapped
    env.reset()
    short = problem("wltc_low_3")
    curves = csv("curves.csv", "rpm,wot_torque_nm,motoring_torque_nm\n1000,150,-20\n3000,200,-30\n")
    grid = "rpm,torque_nm,fuel_g_s\n1000,0,0.1\n1000,100,0.5\n3000,0,0.3\n3000,100,1.5\n"
    big = csv("big.csv", b"")
    with open(big, "wb") as fh:  # sparse: 70 MB of nothing on disk
        fh.seek(70 * 1024 * 1024)
        fh.write(b"\n")
    bad_converter = {
        "speed_ratio": [0.0, 0.5, 0.9, 1.0],
        "torque_ratio": [2.0, 1.2, 1.4, 1.0],
        "k_factor_rpm_sqrt_nm": [140.0, 160.0, 200.0, 300.0],
    }
    cases: list[tuple[str, Callable[[], object]]] = [
        ("action with NaN", lambda: env.step(np.array([np.nan, 0.0]))),
        ("action with inf", lambda: env.step(np.array([0.0, np.inf]))),
        ("action of wrong shape", lambda: env.step(np.zeros(3))),
        ("action of wrong dtype (bool)", lambda: env.step(np.array([True, False]))),
        ("action as a string", lambda: env.step("full throttle")),
        ("reset with a negative seed", lambda: env.reset(seed=-1)),
        ("reset with a non-integer seed", lambda: env.reset(seed=1.5)),
        ("reset with unknown options", lambda: env.reset(options={"weather": "rain"})),
        ("cycle CSV: empty", lambda: cycles.load(csv("empty.csv", ""))),
        ("cycle CSV: header only", lambda: cycles.load(csv("header.csv", "time_s,speed_kmh\n"))),
        ("cycle CSV: missing speed column", lambda: cycles.load(csv("nospeed.csv", "time_s,grade\n0,0\n1,0\n"))),
        ("cycle CSV: misspelled column", lambda: cycles.load(csv("typo.csv", "time_s,sped_kmh\n0,0\n1,1\n"))),
        ("cycle CSV: duplicated time", lambda: cycles.load(csv("dup.csv", "time_s,speed_kmh\n0,0\n1,1\n1,2\n"))),
        ("cycle CSV: time going back", lambda: cycles.load(csv("back.csv", "time_s,speed_kmh\n0,0\n2,1\n1,2\n"))),
        ("cycle CSV: negative speed", lambda: cycles.load(csv("neg.csv", "time_s,speed_kmh\n0,0\n1,-3\n"))),
        ("cycle CSV: NaN speed", lambda: cycles.load(csv("nan.csv", "time_s,speed_kmh\n0,0\n1,nan\n"))),
        (
            "cycle CSV: absurd speed (> 300 km/h)",
            lambda: cycles.load(csv("fast.csv", "time_s,speed_kmh\n0,0\n1,420\n")),
        ),
        ("cycle CSV: a gap in time", lambda: cycles.load(csv("gap.csv", "time_s,speed_kmh\n0,0\n1,1\n90,1\n"))),
        (
            "cycle CSV: a cell that is not a number",
            lambda: cycles.load(csv("txt.csv", "time_s,speed_kmh\n0,0\n1,fast\n")),
        ),
        ("cycle CSV: a short row", lambda: cycles.load(csv("short.csv", "time_s,speed_kmh\n0,0\n1\n"))),
        (
            "cycle CSV: not UTF-8",
            lambda: cycles.load(csv("latin.csv", "time_s,speed_kmh\n0,0\n1,\xe9\n".encode("latin-1"))),
        ),
        ("cycle CSV: 70 MB", lambda: cycles.load(big)),
        (
            "engine map: a hole in the grid",
            lambda: load_engine_map(csv("hole.csv", grid.rsplit("\n", 2)[0] + "\n"), curves),
        ),
        ("engine map: negative fuel", lambda: load_engine_map(csv("negf.csv", grid.replace("0.5", "-0.5")), curves)),
        ("engine map: a point twice", lambda: load_engine_map(csv("twice.csv", grid + "1000,0,0.2\n"), curves)),
        (
            "engine curves: rpm not increasing",
            lambda: load_engine_map(
                None, csv("c2.csv", "rpm,wot_torque_nm,motoring_torque_nm\n3000,1,-1\n1000,1,-1\n")
            ),
        ),
        ("config: unknown key", lambda: load_params({"vehicle": {"mass": 1500}})),
        ("config: unknown section", lambda: load_params({"gearbox": {"ratio": 3}})),
        ("config: wrong type", lambda: load_params({"vehicle": {"mass_kg": "heavy"}})),
        ("config: impossible value (K <= 1)", lambda: load_params({"variator": {"i78": 0.5}})),
        ("config: negative mass", lambda: load_params({"vehicle": {"mass_kg": -1500}})),
        ("config: p_max <= 0", lambda: load_params({"hydraulics": {"relief_pressure_pa": 0}})),
        ("config: not YAML", lambda: load_params(csv("bad.yaml", "engine: [1, 2\n"))),
        ("PPO config: unknown key", lambda: load_ppo_config(csv("p.yaml", "HMVariator-v0:\n  n_env: 8\n"))),
        ("PPO config: wrong env id", lambda: load_ppo_config(csv("q.yaml", "CartPole-v1:\n  n_envs: 8\n"))),
        ("cycle CSV: an unknown column", lambda: cycles.load(csv("gp.csv", "time_s,speed_kmh,grade_pct\n0,0,3\n"))),
        ("log: a long gap while moving", lambda: from_log(csv("log1.csv", "time_s,speed_kmh\n0,0\n1,30\n300,30\n"))),
        ("log: speed unit not in the name", lambda: from_log(csv("log2.csv", "time_s,speed\n0,0\n1,3\n2,0\n"))),
        ("log: a timestamp that is not one", lambda: from_log(csv("log3.csv", "time_s,speed_kmh\n0,0\nnoon,3\n2,0\n"))),
        ("log: an even smoothing span", lambda: from_log(csv("log4.csv", "time_s,speed_kmh\n0,0\n1,3\n"), smooth_s=2)),
        ("config: unknown drivetrain", lambda: load_params({"drivetrain": "manual"})),
        ("config: gear ratios not decreasing", lambda: load_params({"automatic": {"gear_ratios": [3.0, 2.0, 2.5]}})),
        ("config: converter torque ratio not monotonic", lambda: load_params({"converter": bad_converter})),
        ("config: CVT ratio range inverted", lambda: load_params({"cvt": {"ratio_min": 3.0, "ratio_max": 2.0}})),
        ("config: valve 17 in series", lambda: load_params({"hydraulics": {"valve17_in_series": True}})),
        ("env: a reference drivetrain", lambda: gym.make("HMVariator-v0", config={"drivetrain": "cvt"})),
        ("env: dt out of range", lambda: gym.make("HMVariator-v0", dt=5.0)),
        ("env: unknown episode parameter", lambda: gym.make("HMVariator-v0", episode_params={"fuel": 1.0})),
        ("oracle: unknown track", lambda: oracle("hwfet", track="city")),
        ("oracle: a negative price", lambda: evaluate(short, limits(short, track("eco"), 0.9), short.prices(-1.0))),
        ("causal reference: horizon past the preview", lambda: mpc_plan(short, CausalPrices(), horizon_s=30.0)),
        ("config file: negative mass", lambda: load_params(csv("m.yaml", "vehicle:\n  mass_kg: -5\n"))),
        ("PPO config file: n_envs = 0", lambda: load_ppo_config(csv("z.yaml", "HMVariator-v0:\n  n_envs: 0\n"))),
        ("PPO --hyperparams: unknown key", lambda: with_overrides(ppo, ["n_epoch:5"])),
        ("PPO --hyperparams: no colon", lambda: with_overrides(ppo, ["n_epochs=5"])),
        ("PPO --hyperparams: not YAML", lambda: with_overrides(ppo, ["policy_kwargs:{net_arch: [64"])),
        ("CLI: --json is a folder", lambda: cli("simulate", "--json", str(folder))),
        ("CLI: --plot inside a file", lambda: cli("oracle", "--cycle", "hwfet", "--plot", str(blocker / "o.png"))),
        ("CLI: --out-dir is a file", lambda: cli("leaderboard", "--out-dir", str(blocker))),
        (
            "CLI: cycles import --smooth-s 4",
            lambda: cli(
                "cycles", "import", str(csv("l5.csv", log)), "--out", str(tmp / "l5_out.csv"), "--smooth-s", "4"
            ),
        ),  # fmt: skip
        (
            "log: a time going back, --strict-time",
            lambda: from_log(csv("l6.csv", "time_s,speed_kmh\n0,0\n2,3\n1,4\n3,0\n"), strict_time=True),
        ),  # fmt: skip
        (
            "log: a repeated time, --strict-time",
            lambda: from_log(csv("l7.csv", "time_s,speed_kmh\n0,0\n1,3\n1,4\n3,0\n"), strict_time=True),
        ),  # fmt: skip
        ("log: a grade beyond 0.35", lambda: from_log(csv("l8.csv", "time_s,speed_kmh,grade\n0,0,0\n1,3,0.5\n"))),
        ("log: no time column", lambda: from_log(csv("l9.csv", "clock,speed_kmh\n0,0\n1,3\n2,4\n"))),
        ("designs: an unknown parameter", lambda: cli("designs", "--grid", "final_drive_ration=2:4:9", "--out",
                                                      str(tmp / "d1.csv"))),
        ("designs: a value that is not a number", lambda: cli("designs", "--grid", "k=1.5:x:4", "--out",
                                                              str(tmp / "d1.csv"))),
        ("designs: an impossible design", lambda: cli("designs", "--grid", "vehicle.mass_kg=1500,-5", "--out",
                                                      str(tmp / "d1.csv"))),
        ("designs: another study at --out", lambda: cli("designs", "--grid", "k=2", "--out", str(tmp / "d2.csv"))),
        ("designs: an address that is not Ray's", lambda: cli("designs", "--grid", "k=2", "--address", "head:6379",
                                                              "--out", str(tmp / "d3.csv"))),
    ]  # fmt: skip
    csv("d2.csv.study.json", '{"complete": false, "names": ["variator.k"], "points": [[2.4]]}')
    damaged = csv("oracle-entry.json", '{"bound_fuel_g": 1')
    for name in ("DISPLAY", "WAYLAND_DISPLAY"):  # this script's own process: no display, wherever it runs
        os.environ.pop(name, None)
    no_display = gym.make("HMVariator-v0", cycle="wltc_low_3", render_mode="human").unwrapped
    no_display.reset()
    recovered: list[tuple[str, Callable[[], object]]] = [
        ("a damaged cache entry (oracle, leaderboard)", lambda: read_cache(damaged, ("replay",))),
        ("render_mode='human' without a display", no_display.render),
    ]
    rows = []
    failures = 0
    for label, call in cases:
        try:
            call()
        except (ValueError, RuntimeError) as exc:
            msg = str(exc).replace(str(tmp) + "/", "").replace("|", "\\|")
            rows.append(f"| {label} | `{type(exc).__name__}: {msg}` |")
        else:
            failures += 1
            rows.append(f"| {label} | **no error raised** |")
    notes = []
    for label, call in recovered:
        msg = stderr_of(call).replace(str(tmp) + "/", "").replace("|", "\\|")
        if not msg:
            failures += 1
        notes.append(f"| {label} | `{msg}` |" if msg else f"| {label} | **nothing said** |")
    text = "\n".join(
        [
            "## Bad input (generated)",
            "",
            "Generated by `python scripts/bad_inputs.py`; do not edit by hand. Every message names the file or",
            "field, the value and what was expected; `hmv-gym` prints the same message as one line",
            "(`hmv-gym: error: ...`, exit code 2) and writes no output file (`tests/test_bad_inputs_cli.py`).",
            "",
            "| bad input | what the library raises |",
            "|---|---|",
            *rows,
            "",
            "Input the library recovers from, and what it says on stderr as it does (the run goes on):",
            "",
            "| input | what the library says |",
            "|---|---|",
            *notes,
            "",
        ]
    )
    print(text)
    replace_section(args.out, "## Bad input (generated)", text, new="# Reliability\n\n")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
