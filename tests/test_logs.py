"""Driving logs into cycles (hmv-gym cycles import), and the strict loader's unknown columns."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from hmv_gym import cycles
from hmv_gym.logs import from_log
from tests.conftest import load_module


def _log(path: Path, times: list[str], speeds: list[str], header: str = "timestamp,speed_mph,lat,note") -> Path:
    rows = [header] + [f"{t},{v},48.1,fix" for t, v in zip(times, speeds, strict=True)]
    path.write_text("\n".join(rows) + "\n")
    return path


def test_timestamps_mph_and_other_columns_resampled_to_1_hz(tmp_path: Path) -> None:
    times = [f"2026-05-01T08:00:{s:02d}Z" for s in (0, 2, 4, 6, 8, 10)]
    log = _log(tmp_path / "a.csv", times, ["0", "10", "20", "30", "20", "0"])
    (cyc,), report = from_log(log)
    assert report.speed_unit == "mph" and report.ignored_columns == ["lat", "note"]
    np.testing.assert_allclose(cyc.time_s, np.arange(11.0))
    assert cyc.speed_mps[2] == pytest.approx(10 * 0.44704) and cyc.speed_mps[3] == pytest.approx(15 * 0.44704)
    assert report.gaps_filled == 5  # every 2 s step is a gap filled
    assert report.distance_km == pytest.approx(report.distance_log_km, rel=1e-9)


def test_a_short_gap_is_filled_and_parking_becomes_a_short_stop(tmp_path: Path) -> None:
    t = [0, 1, 2, 40, 41, 42, 3600 + 42, 3600 + 43, 3600 + 44]
    v = [0, 20, 30, 30, 20, 0, 0, 10, 0]
    log = _log(tmp_path / "b.csv", [str(x) for x in t], [str(x) for x in v], "time_s,speed_kmh,lat,note")
    (cyc,), report = from_log(log, max_gap_s=60.0, parking_stop_s=10.0)
    assert report.gaps_filled == 1 and report.gap_time_filled_s == 38.0
    assert report.parkings == 1 and report.parking_time_s == 3600.0
    assert cyc.duration_s == pytest.approx(44.0 + 10.0)  # the hour of parking is 10 s
    assert cyc.speed_mps[20] == pytest.approx(30 / 3.6)  # interpolated across the gap at a steady speed
    cycles.load(cycles.write_csv(cyc, tmp_path / "b_cycle.csv"))  # the strict loader takes it


def test_a_long_gap_while_moving_is_an_error_naming_its_time_or_a_split(tmp_path: Path) -> None:
    t = [0, 1, 2, 3, 200, 201, 202]
    v = [0, 20, 30, 30, 40, 20, 0]
    log = _log(tmp_path / "c.csv", [str(x) for x in t], [str(x) for x in v], "time_s,speed_kmh,lat,note")
    with pytest.raises(ValueError, match=r"no data for 197 s from t = 3 s while moving") as err:
        from_log(log)
    assert "\n" not in str(err.value)
    parts, report = from_log(log, split=True)
    assert len(parts) == 2 and report.splits == 1


def test_the_unit_must_be_known_and_rows_without_speed_are_dropped(tmp_path: Path) -> None:
    log = _log(tmp_path / "d.csv", ["0", "1", "2", "3"], ["0", "", "5", "0"], "time_s,velocity,lat,note")
    with pytest.raises(ValueError, match="speed columns"):
        from_log(log)
    with pytest.raises(ValueError, match="give --speed-unit"):
        from_log(log, speed_column="velocity")
    (cyc,), report = from_log(log, speed_column="velocity", speed_unit="mps")
    assert report.dropped_rows == 1 and cyc.max_speed_kmh == pytest.approx(18.0)


def test_the_strict_loader_names_unknown_columns_and_its_gap_error_names_the_import(tmp_path: Path) -> None:
    grade = tmp_path / "grade_pct.csv"
    grade.write_text("time_s,speed_kmh,grade_pct\n0,0,3\n1,1,3\n")
    with pytest.raises(ValueError, match=r"unknown columns \['grade_pct'\].*hmv-gym cycles import"):
        cycles.load(grade)
    text = tmp_path / "text.csv"
    text.write_text("time_s,speed_kmh,note\n0,0,a\n1,1,b\n")
    with pytest.raises(ValueError, match=r"unknown columns \['note'\]"):
        cycles.load(text)
    log = tmp_path / "log.csv"  # a log as a logger writes it: timestamps, no time_s
    log.write_text("timestamp,speed_kmh,lat\n2026-06-01T07:30:00,0,48.1\n2026-06-01T07:30:01,1,48.1\n")
    with pytest.raises(ValueError, match=r"no time_s column; found columns \['timestamp', 'speed_kmh', 'lat'\]"):
        cycles.load(log)
    gap = tmp_path / "gap.csv"
    gap.write_text("time_s,speed_kmh\n0,0\n1,1\n90,1\n")
    with pytest.raises(ValueError, match="hmv-gym cycles import"):
        cycles.load(gap)


def test_the_import_command_reports_and_writes(tmp_path: Path) -> None:
    t = [0, 1, 2, 40, 41, 42]
    log = _log(tmp_path / "e.csv", [str(x) for x in t], ["0", "20", "30", "30", "20", "0"], "time_s,speed_kmh,lat,note")
    out = tmp_path / "trip.csv"
    r = subprocess.run([sys.executable, "-m", "hmv_gym.cli", "cycles", "import", str(log), "--out", str(out)],
                       capture_output=True, text=True, timeout=120)  # fmt: skip
    assert r.returncode == 0, r.stderr
    assert "gaps filled by interpolation: 1" in r.stdout and "ignored columns: lat, note" in r.stdout
    assert cycles.load(out).duration_s == 42.0
    bad = tmp_path / "bad.csv"
    r = subprocess.run([sys.executable, "-m", "hmv_gym.cli", "cycles", "import", str(log), "--out", str(bad),
                        "--smooth-s", "4"], capture_output=True, text=True, timeout=120)  # fmt: skip
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and "--smooth-s = 4" in r.stderr, r.stderr
    assert not bad.exists()


@pytest.mark.parametrize("style", ["jam", "motorway", "gentle", "brisk"])
def test_the_styled_unseen_trips_are_drivable_traces_of_their_style(style: str, tmp_path: Path) -> None:
    unseen = load_module("scripts/unseen_trips.py")
    v = unseen.styled_speeds(style, 950, 1800.0)
    assert 1800 <= v.size <= 1800 + 400  # the last hold and stop run over
    assert v[0] == 0.0 and np.all(v[-10:] == 0.0) and np.all(v >= 0.0)
    top, accel = {"jam": (6.1, 1.2), "motorway": (38.2, 1.5), "gentle": (14.6, 0.8), "brisk": (18.0, 3.0)}[style]
    assert v.max() <= top and np.abs(np.diff(v)).max() <= accel + 1e-9
    made = unseen.gps_log(950, 1800.0, tmp_path / "log.csv", style)
    (cycle,), _ = cycles.from_log(tmp_path / "log.csv")  # the import path a user takes
    assert abs(cycle.distance_m / 1000.0 - made["km"]) < 0.05 * made["km"] + 0.2  # noise and lost fixes aside


def test_an_unknown_style_is_a_one_line_error() -> None:
    unseen = load_module("scripts/unseen_trips.py")
    with pytest.raises(ValueError, match=r"style 'rush': expected one of \['jam', 'motorway', 'gentle', 'brisk'\]"):
        unseen.styled_speeds("rush", 1, 60.0)


def test_smoothing_is_opt_in_keeps_the_stops_and_takes_out_noise(tmp_path: Path) -> None:
    rng = np.random.default_rng(3)
    t = np.arange(0, 121)
    true = np.where((t > 10) & (t < 110), 10.0, 0.0)  # km/h: a stop, a crawl at 10 km/h, a stop
    noisy = np.round(np.where(true > 0, np.maximum(true + rng.normal(0.0, 1.1, t.size), 0.5), 0.0), 3)
    log = _log(tmp_path / "n.csv", [str(x) for x in t], [f"{x:.3f}" for x in noisy], "time_s,speed_kmh,lat,note")
    (raw,), report = from_log(log)
    assert report.smooth_s == 0 and "speed smoothed: no" in "\n".join(report.lines())
    np.testing.assert_allclose(raw.speed_mps * 3.6, noisy, atol=1e-9)  # the log's speed by default
    (smooth,), report = from_log(log, smooth_s=7)
    assert np.array_equal(smooth.speed_mps == 0.0, noisy == 0.0)  # every stop sample stays a stop, no other
    moving = (t > 20) & (t < 100)
    err_raw = np.std(raw.speed_mps[moving] * 3.6 - 10.0)
    err_smooth = np.std(smooth.speed_mps[moving] * 3.6 - 10.0)
    assert err_smooth < 0.5 * err_raw  # a 7-sample mean cuts white noise by about sqrt(7)
    assert report.smooth_rms_kmh > 0.5 and "moving average over 7 s" in "\n".join(report.lines())
    assert smooth.distance_m == pytest.approx(raw.distance_m, rel=0.02)
    with pytest.raises(ValueError, match=r"smooth_s = 4, expected 0 \(no smoothing\) or an odd number"):
        from_log(log, smooth_s=4)
    with pytest.raises(ValueError, match=r"smooth_s = 33"):
        from_log(log, smooth_s=33)


def test_smoothing_a_cycle_shorter_than_its_window() -> None:
    from hmv_gym.logs import smoothed

    np.testing.assert_allclose(smoothed(np.array([0.0, 3.0, 6.0]), 31), [0.0, 3.0, 3.0])  # every window is all 3
    np.testing.assert_allclose(smoothed(np.array([2.0, 4.0, 6.0, 0.0]), 3), [3.0, 4.0, 10.0 / 3.0, 0.0])
