"""What a new user meets first: the help, the version, the headers, mpg, the files written, the caches, an interrupt."""

from __future__ import annotations

import json
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

import hmv_gym
from hmv_gym import cli
from hmv_gym.fileio import check_writable, read_cache, write_atomic
from hmv_gym.units import epa_combined_l_per_100km, mpg_us

ROOT = Path(__file__).resolve().parents[1]


def _run(*args: str, env: dict[str, str] | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "hmv_gym.cli", *args], capture_output=True, text=True, timeout=600,
                          env=env)  # fmt: skip


def test_version_and_a_help_that_names_every_command_and_every_flags_default(capsys: pytest.CaptureFixture) -> None:
    with pytest.raises(SystemExit) as exit_:
        cli.main(["--version"])
    assert exit_.value.code == 0 and capsys.readouterr().out.strip() == f"hmv-gym {hmv_gym.__version__}"
    parser = cli.build_parser()
    text = parser.format_help()
    sub = next(a for a in parser._actions if a.dest == "command")
    assert set(sub.choices) == {"simulate", "evaluate", "leaderboard", "rules", "oracle", "designs", "cycles", "docs"}
    for name in sub.choices:
        assert f"    {name}" in text, name
    assert "``" not in text
    for name, command in sub.choices.items():
        for action in command._actions:
            if action.dest != "help":
                assert action.help, f"{name} {action.option_strings or action.dest} has no help"
        help_text = command.format_help()
        if name == "simulate":
            assert "(default: 0.1)" in help_text and "(default: 0)" in help_text  # --dt, --seed


def test_a_run_names_its_config_and_gives_mpg(tmp_path: Path) -> None:
    camry = ROOT / "configs" / "vehicles" / "camry_2018_8at.yaml"
    out = tmp_path / "s.json"
    r = _run("simulate", "--config", str(camry), "--cycle", "wltc_low_3", "--quiet", "--json", str(out))
    assert r.returncode == 0, r.stderr
    header = r.stdout.splitlines()[0]
    for part in (f"config {camry}", "drivetrain automatic", "cycle wltc_low_3", "dt 0.1 s"):
        assert part in header, (part, header)
    s = json.loads(out.read_text())
    assert s["fuel_mpg_us"] == pytest.approx(mpg_us(s["fuel_l_per_100km"]))
    assert f"{s['fuel_mpg_us']:.1f} mpg (US)" in r.stdout
    from hmv_gym import cycles

    assert s["duration_s"] == pytest.approx(cycles.load("wltc_low_3").duration_s) and len(repr(s["duration_s"])) <= 10


def test_mpg_and_the_epa_combined_figure_are_the_regulations() -> None:
    # 100 km/L-free check: 1 US gal per 100 mi is 2.352 L/100 km, 100 mpg
    assert mpg_us(100.0 * 3.785411784 / 160.9344) == pytest.approx(100.0)
    city, highway = 9.0, 6.0
    harmonic_mpg = 1.0 / (0.55 / mpg_us(city) + 0.45 / mpg_us(highway))  # 40 CFR 600.002, in mpg
    assert mpg_us(epa_combined_l_per_100km(city, highway)) == pytest.approx(harmonic_mpg)
    assert math.isnan(mpg_us(math.nan)) and math.isnan(mpg_us(0.0))
    from hmv_gym.protocol.cycle_sets import epa_combined

    assert epa_combined({"udds": city, "hwfet": highway}) == ("udds/hwfet 55/45", pytest.approx(7.65))
    assert epa_combined({"ftp75": city, "udds": 1.0, "hwfet": highway})[0].startswith("ftp75")  # type: ignore[index]
    assert epa_combined({"udds": city}) is None


def test_evaluate_names_the_agent_and_gives_means_and_the_combined_figure(tmp_path: Path) -> None:
    r = _run(
        "evaluate", "--agent", "passive", "--cycle", "udds", "--cycle", "hwfet", "--json", str(tmp_path / "e.json")
    )
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith("hmv-gym evaluate: agent passive, track regulatory, cycles 2, runs 1, seeds 0, config ")
    assert "agent passive: passive torque-balance baseline" in r.stdout
    assert "mean of the cycles" in r.stdout and "EPA combined (udds/hwfet 55/45)" in r.stdout
    assert "valid drives: 2 of 2" in r.stdout
    data = json.loads((tmp_path / "e.json").read_text())
    rows = data["summaries"]
    assert (data["agent"], data["track"], data["valid_drives"]) == ("passive", "regulatory", 2)
    combined = 0.55 * rows[0]["fuel_l_per_100km"] + 0.45 * rows[1]["fuel_l_per_100km"]
    assert data["means"]["EPA combined (udds/hwfet 55/45)"]["fuel_l_per_100km"] == pytest.approx(combined)
    assert f"{combined:>9.2f}" in r.stdout.split("EPA combined")[1].splitlines()[0]


def test_output_paths_are_checked_before_the_work_and_no_temporary_file_survives(tmp_path: Path) -> None:
    start = time.perf_counter()
    r = _run("simulate", "--cycle", "us06", "--json", str(tmp_path), "--quiet")
    assert r.returncode == 2 and f"--json '{tmp_path}': is a folder, expected a file path" in r.stderr
    blocker = tmp_path / "file"
    blocker.write_text("x")
    r = _run("oracle", "--cycle", "us06", "--plot", str(blocker / "o.png"), "--quiet")
    assert r.returncode == 2 and f"--plot '{blocker / 'o.png'}': '{blocker}' is a file, not a folder" in r.stderr
    assert r.stderr.count("\n") == 1  # one line: the paths are checked before the compile notice, too
    assert time.perf_counter() - start < 60  # no drive, no oracle ran
    with pytest.raises(ValueError, match="is a folder"):
        check_writable(tmp_path, "--json")
    with pytest.raises(OSError, match=f"{tmp_path}: could not write it"):
        write_atomic(tmp_path, "text")  # a folder in the way: the error names the path, not the temporary file
    assert not list(tmp_path.parent.glob(f".{tmp_path.name}.*.tmp"))


def test_a_damaged_cache_entry_is_reported_with_its_path_discarded_and_replaced(
    tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    path = tmp_path / "entry.json"
    for damage, why in (("", "empty"), ('{"replay": {"fuel', "not whole JSON"), ('{"bound": 1}', "missing replay"),
                        ("[1, 2]", "not a JSON object")):  # fmt: skip
        path.write_text(damage)
        assert read_cache(path, ("replay",)) is None
        err = capsys.readouterr().err
        assert f"cache entry {path} is damaged ({why}" in err and "discarded and recomputed" in err
        assert not path.exists()
    path.write_text('{"replay": 1}')
    assert read_cache(path, ("replay",)) == {"replay": 1} and capsys.readouterr().err == ""
    assert read_cache(tmp_path / "none.json", ("replay",)) is None


def test_cycles_import_reads_a_fastsim_file_keeps_its_grade_and_reports_the_time_order(tmp_path: Path) -> None:
    log = tmp_path / "fs.csv"
    log.write_text("cycSecs,cycMps,cycGrade,cycRoadType\n0,0,0\n1,1,0.01\n1,5,0.01\n3,2,0.02\n2,1.5,0.015\n4,0,0\n")
    out = tmp_path / "cyc.csv"
    r = _run("cycles", "import", str(log), "--out", str(out))
    assert r.returncode == 0, r.stderr
    assert "time from 'cycSecs', speed from 'cycMps' in mps, grade from 'cycGrade'" in r.stdout
    assert "ignored columns: cycRoadType" in r.stdout
    assert "rows going back in time: 1 (sorted by time)" in r.stdout
    assert "rows repeating a time: 1 (the first row kept)" in r.stdout
    from hmv_gym import cycles

    c = cycles.load(out)
    assert np.allclose(c.speed_mps, [0.0, 1.0, 1.5, 2.0, 0.0]) and np.allclose(c.grade, [0, 0.01, 0.015, 0.02, 0])
    r = _run("cycles", "import", str(log), "--out", str(tmp_path / "strict.csv"), "--strict-time")
    assert r.returncode == 2 and "line 4: cycSecs is at the same time as the row before it" not in r.stderr
    assert "fs.csv' line 6: cycSecs is earlier than the row before it" in r.stderr, r.stderr
    assert not (tmp_path / "strict.csv").exists()
    r = _run("cycles", "import", str(log), "--out", str(tmp_path / "s.csv"), "--smooth-s", "4")
    assert r.returncode == 2 and "--smooth-s = 4" in r.stderr and "from_log" not in r.stderr


def test_messages_name_what_the_user_wrote(tmp_path: Path) -> None:
    from hmv_gym.physics import load_params
    from hmv_gym.rl.config import load_ppo_config, with_overrides

    car = tmp_path / "car.yaml"
    car.write_text("vehicle:\n  mass_kg: -5\n")
    with pytest.raises(ValueError, match=rf"^{car}: vehicle\.mass_kg = -5\.0: expected > 0$"):
        load_params(car)
    with pytest.raises(ValueError, match=r"^vehicle\.mass_kg = -5\.0: expected > 0$"):
        load_params({"vehicle": {"mass_kg": -5}})
    ppo = tmp_path / "ppo.yaml"
    ppo.write_text("HMVariator-v0:\n  n_envs: 0\n")
    with pytest.raises(ValueError, match=rf"^{ppo}: HMVariator-v0: n_envs = 0, expected an integer >= 1$"):
        load_ppo_config(ppo)
    cfg = load_ppo_config(ROOT / "configs" / "ppo" / "hmvariator.yaml")
    tuned = with_overrides(cfg, ["learning_rate:1e-4", "n_epochs:5", "policy_kwargs:{net_arch: [64, 64]}"])
    assert (tuned.learning_rate, tuned.n_epochs, tuned.policy_kwargs) == (1e-4, 5, {"net_arch": [64, 64]})
    with pytest.raises(ValueError, match=r"^--hyperparams: unknown key 'n_epoch'"):
        with_overrides(cfg, ["n_epoch:5"])
    with pytest.raises(ValueError, match=r"^--hyperparams 'n_epochs=5': expected key:value"):
        with_overrides(cfg, ["n_epochs=5"])
    with pytest.raises(ValueError, match=r"^--timesteps: n_timesteps = 0, expected an integer >= 1$"):
        with_overrides(cfg, ["n_timesteps:0"], where="--timesteps")


def test_human_rendering_without_a_display_says_so_and_writes_nothing(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture
) -> None:
    import gymnasium as gym

    from hmv_gym.envs import render

    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    monkeypatch.setattr(render, "_WARNED", False)
    env = gym.make("HMVariator-v0", cycle="wltc_low_3", render_mode="human").unwrapped
    env.reset(seed=0)
    for _ in range(3):
        env.step(np.array([0.3, 0.0], dtype=np.float32))
    assert env.render() is None
    err = capsys.readouterr().err
    assert err.count("render_mode='human' needs a display") == 1
    assert list(tmp_path.iterdir()) == []
    rgb = gym.make("HMVariator-v0", cycle="wltc_low_3", render_mode="rgb_array").unwrapped
    rgb.reset(seed=0)
    first = rgb.render()
    rgb.step(np.array([0.3, 0.0], dtype=np.float32))
    second = rgb.render()
    assert first.shape == second.shape == (560, 880, 3) and first.dtype == np.uint8
    assert not np.array_equal(first, second)  # the same figure, moved on (its title's time, the car's line)


def test_no_reward_part_reads_minus_zero() -> None:
    import gymnasium as gym

    env = gym.make("HMVariator-v0", cycle="wltc_low_3").unwrapped
    env.reset(seed=0)
    _, _, _, _, info = env.step(np.array([0.0, 0.0], dtype=np.float32))  # at rest, nothing charged but idle fuel
    parts = dict(info["reward_parts"])
    for name, value in parts.items():
        assert not (value == 0.0 and math.copysign(1.0, value) < 0.0), f"{name}: {value}"


def test_the_passive_eer_of_a_one_cycle_board_is_one_number() -> None:
    from hmv_gym.protocol.leaderboard import _reference_eer

    one = {"passive": {"cycles": {"udds": {"eer_pct": {"mean": -0.51}}}}}
    assert _reference_eer(one) == " (the passive baseline's: -0.51 %)"
    two = {"passive": {"cycles": {"udds": {"eer_pct": {"mean": -0.51}}, "hwfet": {"eer_pct": {"mean": 0.2}}}}}
    assert _reference_eer(two) == " (the passive baseline's: -0.51 to +0.20 %)"


def test_an_interrupt_stops_within_two_seconds_and_leaves_no_temporary_file(tmp_path: Path) -> None:
    out = tmp_path / "o.json"
    env = {**os.environ, "HMV_GYM_CACHE_DIR": str(tmp_path / "cache")}  # a cold cache: it compiles, then solves
    command = [sys.executable, "-m", "hmv_gym.cli", "oracle", "--cycle", "hwfet", "--no-cache", "--quiet", "--json",
               str(out)]  # fmt: skip
    p = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    time.sleep(8.0)
    assert p.poll() is None, p.communicate()
    sent = time.perf_counter()
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=30)
    assert p.returncode == 130 and "hmv-gym: interrupted" in err
    assert time.perf_counter() - sent < 2.0
    assert err.startswith("hmv-gym: compiling the physics kernels, once")
    assert not out.exists() and not list(tmp_path.rglob("*.tmp*"))


def test_the_readmes_first_command_on_an_empty_cache_says_it_compiles_and_prints_the_readmes_sample(
    tmp_path: Path,
) -> None:
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    sample = readme.split("## What the first command prints", 1)[1].split("```text\n", 1)[1].split("```", 1)[0]
    notice, *expected = sample.rstrip("\n").splitlines()
    command = readme.split("```bash\n", 1)[1].splitlines()[0].rsplit("&& ", 1)[1].split()
    assert command[:2] == ["hmv-gym", "simulate"]
    env = {**os.environ, "HMV_GYM_CACHE_DIR": str(tmp_path)}
    first = _run(*command[1:], env=env)
    assert first.returncode == 0, first.stderr
    from hmv_gym.cli import compile_notice_text

    cache_root = next(tmp_path.glob("numba-*"))
    assert first.stderr.splitlines()[0] == compile_notice_text(str(cache_root))
    assert notice == compile_notice_text("~/.cache/hmv_gym/numba-<hash of the sources>")
    got = first.stdout.rstrip("\n").splitlines()
    residual = [k for k, line in enumerate(expected) if line.startswith("energy book residual")]
    assert len(got) == len(expected) and residual
    for k, (line, want) in enumerate(zip(got, expected, strict=True)):
        if k not in residual:  # round-off: its digits vary with the CPU
            assert line == want
    second = _run(*command[1:], env=env)
    assert second.returncode == 0 and "compiling" not in second.stderr  # cached: no notice


def test_the_leaderboard_gives_epa_s_combined_figure_where_it_ranks_the_city_and_highway_cycles(
    tmp_path: Path,
) -> None:
    from hmv_gym.protocol.leaderboard import Agent, drives_less, run_leaderboard

    agents = [Agent("passive", "passive"), Agent("drives less", drives_less)]
    board = run_leaderboard(agents, ["udds", "hwfet"], tmp_path, commit="test", with_oracle=False,
                            tracks=("eco",))  # fmt: skip
    results = board["tracks"]["eco"]["results"]
    passive, probe = results["passive"]["epa_combined"], results["drives less"]["epa_combined"]
    city, highway = (results["passive"]["cycles"][c]["fuel_l_per_100km"]["mean"] for c in ("udds", "hwfet"))
    assert passive["cycles"] == "udds/hwfet 55/45"
    assert passive["fuel_l_per_100km"] == pytest.approx(0.55 * city + 0.45 * highway)
    assert passive["fuel_mpg_us"] == pytest.approx(mpg_us(passive["fuel_l_per_100km"]))
    assert passive["change_vs_passive_pct"] == 0.0 and probe["valid"]
    assert abs(probe["fair_change_vs_passive_pct"]) < abs(probe["change_vs_passive_pct"])  # the probe wins nothing
    text = (tmp_path / "LEADERBOARD.md").read_text()
    assert (
        f"| EPA combined (udds/hwfet 55/45) | {passive['fuel_l_per_100km']:.2f} ({passive['fuel_mpg_us']:.1f} mpg)"
        in text
    )
    assert "(the passive baseline's: " in text
