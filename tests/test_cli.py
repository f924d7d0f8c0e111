"""The hmv-gym command, run as a user runs it: in a subprocess."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path


def _run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "hmv_gym.cli", *args], capture_output=True, text=True, timeout=600)


def test_simulate_prints_the_table_and_writes_json_and_plot(tmp_path: Path) -> None:
    out_json = tmp_path / "s.json"
    out_png = tmp_path / "s.png"
    r = _run(
        "simulate", "--policy", "passive", "--cycle", "wltc_low_3", "--json", str(out_json), "--plot", str(out_png)
    )
    assert r.returncode == 0, r.stderr
    for text in ("L/100 km", "g/km", "time outside the band", "SAE J2951", "IWR", "RMSSE",
                 "where the fuel's energy went", "aerodynamic drag", "energy book residual"):  # fmt: skip
        assert text in r.stdout, text
    data = json.loads(out_json.read_text())
    assert data["cycle"] == "wltc_low_3" and data["fuel_g"] > 0
    assert out_png.stat().st_size > 10_000
    assert not list(tmp_path.glob("*.tmp*"))


def test_cycles_lists_every_cycle() -> None:
    r = _run("cycles")
    assert r.returncode == 0
    for name in ("wltc_3b", "udds", "ftp75", "hwfet", "us06", "nedc"):
        assert name in r.stdout
    assert "23.266 km" in r.stdout


def test_errors_are_one_line(tmp_path: Path) -> None:
    r = _run("simulate", "--cycle", "nope")
    assert r.returncode == 2
    assert r.stderr.startswith("hmv-gym: error: cycle 'nope'") and r.stderr.count("\n") == 1
    bad = tmp_path / "bad.csv"
    bad.write_text("time_s,speed_kmh\n0,0\n1,-3\n")
    r = _run("simulate", "--cycle", str(bad), "--quiet")
    assert r.returncode == 2 and "line 3: speed_kmh = -3" in r.stderr and "Traceback" not in r.stderr
    r = _run("simulate", "--policy", "genius", "--quiet")
    assert r.returncode == 2 and "--policy 'genius'" in r.stderr


def test_simulate_a_reference_drivetrain_and_the_reference_car(tmp_path: Path) -> None:
    root = Path(__file__).resolve().parents[1]
    runs = {
        "automatic": ("--drivetrain", "automatic"),
        "cvt": ("--drivetrain", "cvt"),
        "camry": ("--config", str(root / "configs" / "vehicles" / "camry_2018_8at.yaml")),
    }
    for name, extra in runs.items():
        out_json = tmp_path / f"{name}.json"
        r = _run("simulate", *extra, "--cycle", "wltc_low_3", "--json", str(out_json), "--quiet")
        assert r.returncode == 0, r.stderr
        assert "energy book residual" in r.stdout and "torque converter slip" in r.stdout
        data = json.loads(out_json.read_text())
        e = data["energy"]
        assert data["completed"] and data["fuel_l_per_100km"] > 0
        assert abs(e["residual_j"]) <= 1e-6 * e["engine_work_j"]
        assert data["drivetrain"] == ("automatic" if name == "camry" else name)
    r = _run("simulate", "--drivetrain", "automatic", "--policy", "random", "--quiet")
    assert r.returncode == 2 and "passive driver only" in r.stderr and r.stderr.count("\n") == 1
    r = _run("simulate", "--drivetrain", "manual", "--quiet")
    assert r.returncode == 2 and "manual" in r.stderr


def test_evaluate_a_users_factory_on_a_track(tmp_path: Path) -> None:
    out = tmp_path / "s.json"
    r = _run("evaluate", "--agent", "mine=hmv_gym.policies.rule_based:pulse_glide_driver", "--track", "eco",
             "--cycle", "wltc_low_3", "--json", str(out))  # fmt: skip
    assert r.returncode == 0, r.stderr
    assert "track eco" in r.stdout and "fair chg" in r.stdout and "wltc_low_3" in r.stdout
    (s,) = json.loads(out.read_text())["summaries"]
    assert s["agent"] == "mine" and set(s["fair"]) == {"fair_fuel_l_per_100km", "fair_change_pct", "matched_change_pct"}
    assert set(s["drivability"]) == {"rms_jerk_m_s3", "valve_strokes_per_km"}


def test_a_bad_factory_is_a_one_line_error() -> None:
    rb = "x=hmv_gym.policies.rule_based"
    for spec, says in (("x=no_such_module:f", "No module named 'no_such_module'"),
                       (f"{rb}:nothing", "has no attribute 'nothing'"),
                       (f"{rb}:VALVE_SCHEDULE", "'VALVE_SCHEDULE' is not callable")):  # fmt: skip
        r = _run("evaluate", "--agent", spec, "--cycle", "wltc_low_3")
        assert r.returncode != 0 and says in r.stderr, (spec, r.stderr)
        assert len(r.stderr.strip().splitlines()) == 1, r.stderr
