"""Bad input through ``hmv-gym``: one line naming the file or field, the value and what was expected;
no traceback and no half-written output file."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

CASES = {
    "cycle_missing_column": ("trip.csv", "time_s,velocity\n0,0\n1,1\n", "cycle", r"no speed column"),
    "cycle_misspelled": ("trip.csv", "time,speed_kmh\n0,0\n1,1\n", "cycle", r"no time_s column"),
    "cycle_duplicated_time": (
        "trip.csv",
        "time_s,speed_kmh\n0,0\n1,2\n1,3\n",
        "cycle",
        r"expected strictly increasing",
    ),
    "cycle_negative": ("trip.csv", "time_s,speed_kmh\n0,0\n1,-2\n", "cycle", r"speed_kmh = -2"),
    "cycle_nan": ("trip.csv", "time_s,speed_kmh\n0,0\n1,nan\n", "cycle", r"expected a finite number"),
    "cycle_absurd": ("trip.csv", "time_s,speed_kmh\n0,0\n1,400\n", "cycle", r"<= 300 km/h"),
    "cycle_gap": ("trip.csv", "time_s,speed_kmh\n0,0\n60,5\n", "cycle", r"a gap in the trace"),
    "cycle_empty": ("trip.csv", "", "cycle", r"empty file"),
    "config_unknown_key": ("c.yaml", "vehicle:\n  mass: 1500\n", "config", r"unknown key 'mass'"),
    "config_wrong_type": ("c.yaml", "vehicle:\n  mass_kg: heavy\n", "config", r"mass_kg = 'heavy': expected a number"),
    "config_impossible": ("c.yaml", "variator:\n  i78: 0.5\n", "config", r"expected K > 1"),
    "config_negative_mass": ("c.yaml", "vehicle:\n  mass_kg: -1\n", "config", r"mass_kg = -1.0: expected > 0"),
    "engine_map_hole": ("c.yaml", "engine:\n  fuel_map_csv: map.csv\n", "config", r"grid point\(s\) missing"),
    "engine_map_negative": (
        "c.yaml",
        "engine:\n  fuel_map_csv: neg.csv\n",
        "config",
        r"fuel_g_s = -0.1, expected >= 0",
    ),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_input_gives_one_clear_line_and_no_output_file(tmp_path: Path, case: str) -> None:
    name, text, kind, message = CASES[case]
    (tmp_path / name).write_text(text)
    (tmp_path / "map.csv").write_text("rpm,torque_nm,fuel_g_s\n1000,0,0.1\n1000,100,0.5\n3000,0,0.3\n")
    (tmp_path / "neg.csv").write_text("rpm,torque_nm,fuel_g_s\n1000,0,0.1\n1000,100,-0.1\n3000,0,0.3\n3000,100,1\n")
    out = tmp_path / "out.json"
    arg = ["--cycle", str(tmp_path / name)] if kind == "cycle" else ["--config", str(tmp_path / name)]
    r = subprocess.run([sys.executable, "-m", "hmv_gym.cli", "simulate", *arg, "--quiet", "--json", str(out)],
                       capture_output=True, text=True, timeout=300)  # fmt: skip
    assert r.returncode == 2
    assert r.stderr.count("\n") == 1 and r.stderr.startswith("hmv-gym: error: "), r.stderr
    assert "Traceback" not in r.stderr
    import re

    assert re.search(message, r.stderr), r.stderr
    assert name in r.stderr or kind == "config"
    assert not out.exists() and not list(tmp_path.glob(".*tmp*"))
