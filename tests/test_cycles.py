"""Drive cycles: statistics against the provenance table, FTP-75, user files and bad files."""

from __future__ import annotations

import os
import re
from pathlib import Path

import numpy as np
import pytest

from hmv_gym import cycles


def _provenance() -> dict[str, tuple[int, float, float, float]]:
    """(points, duration s, distance km, max km/h) per file, read from the shipped README table."""
    table = {}
    for line in (cycles.data_dir() / "README.md").read_text().splitlines():
        m = re.match(r"\| (\w+)\.csv \| [^|]+\| (\d+) / (\d+) s \| ([\d.]+) km \| ([\d.]+) km/h \|", line)
        if m:
            table[m[1]] = (int(m[2]), float(m[3]), float(m[4]), float(m[5]))
    return table


def test_the_provenance_table_covers_the_full_cycles() -> None:
    assert set(_provenance()) == {"wltc_3b", "wltc_3a", "udds", "hwfet", "us06", "nedc"}


@pytest.mark.parametrize("name", sorted(_provenance()))
def test_cycle_statistics_match_the_provenance_table(name: str) -> None:
    points, duration, distance_km, vmax = _provenance()[name]
    c = cycles.load(name)
    assert c.time_s.size == points
    assert c.duration_s == duration
    assert c.distance_m / 1000 == pytest.approx(distance_km, rel=1e-3)
    assert c.max_speed_kmh == pytest.approx(vmax, abs=0.05)


def test_wltc_phases_add_up_to_the_distances_of_the_table() -> None:
    for name, km in [("wltc_low_3", 3.095), ("wltc_medium_3b", 4.756), ("wltc_high_3b", 7.162),
                     ("wltc_extrahigh_3", 8.254)]:  # fmt: skip
        assert cycles.load(name).distance_m / 1000 == pytest.approx(km, rel=1e-3)


def test_ftp75_is_udds_plus_its_first_505_seconds() -> None:
    f, u = cycles.load("ftp75"), cycles.load("udds")
    assert f.time_s.size == 1875 and f.duration_s == 1874.0
    assert f.distance_m / 1000 == pytest.approx(17.77, rel=1e-3)
    np.testing.assert_array_equal(f.speed_mps[1370:], u.speed_mps[:505])
    assert np.all(np.diff(f.time_s) == 1.0)


def test_available_lists_every_cycle_and_each_loads() -> None:
    names = cycles.available()
    assert {"wltc_3b", "wltc_3a", "udds", "ftp75", "hwfet", "us06", "nedc"} <= set(names)
    for n in names:
        assert cycles.load(n).name == n


def test_licence_and_notice_ship_with_the_data() -> None:
    d = cycles.data_dir()
    assert "Apache License" in (d / "FASTSIM-LICENSE").read_text()
    assert "Alliance for Sustainable Energy" in (d / "FASTSIM-NOTICE").read_text()


def _csv(tmp_path: Path, text: str, name: str = "trip.csv", encoding: str = "utf-8") -> Path:
    p = tmp_path / name
    p.write_bytes(text.encode(encoding))
    return p


@pytest.mark.parametrize(("column", "factor"), [("speed_kmh", 1 / 3.6), ("speed_mps", 1.0), ("speed_mph", 0.44704)])
def test_user_csv_in_each_unit(tmp_path: Path, column: str, factor: float) -> None:
    c = cycles.load(_csv(tmp_path, f"time_s,{column},grade\n0,0,0\n1,10,0.01\n2,20,0.02\n"))
    np.testing.assert_allclose(c.speed_mps, np.array([0, 10, 20]) * factor)
    np.testing.assert_allclose(c.grade, [0, 0.01, 0.02])
    assert c.name == "trip"


def test_bom_crlf_and_comments_are_accepted(tmp_path: Path) -> None:
    c = cycles.load(_csv(tmp_path, "\ufeff# my trip\r\ntime_s,speed_kmh\r\n0,0\r\n1,3.6\r\n"))
    np.testing.assert_allclose(c.speed_mps, [0, 1])


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("time_s,speed_kmh\n0,0\n1,5\n1,6\n", r"line 4: time_s = 1 after 1; expected strictly increasing"),
        ("time_s,speed_kmh\n0,0\n2,5\n1,6\n", r"line 4: time_s = 1 after 2"),
        ("time_s,speed_kmh\n0,0\n1,-5\n", r"line 3: speed_kmh = -5; expected a speed >= 0"),
        ("time_s,speed_kmh\n0,0\n1,nan\n", r"line 3: speed_kmh = 'nan', expected a finite number"),
        ("time_s,speed_kmh\n0,0\n1,350\n", r"speed_kmh = 350; expected a speed >= 0 and <= 300 km/h"),
        ("time_s,speed_kmh\n0,0\n100,5\n", r"jumps from 0 to 100 s"),
        ("time,speed_kmh\n0,0\n1,5\n", r"no time_s column"),
        ("time_s,speed\n0,0\n1,5\n", r"no speed column"),
        ("time_s,speed_kmh,speed_mps\n0,0,0\n1,5,1\n", r"several speed columns"),
        ("time_s,speed_kmh\n", r"no data rows"),
        ("", r"empty file"),
        ("time_s,speed_kmh\n0,0,1\n", r"3 cells, expected 2"),
        ("time_s,speed_kmh,grade\n0,0,0\n1,5,0.9\n", r"grade = 0.9"),
    ],
)
def test_bad_cycle_files_raise_naming_file_row_and_problem(tmp_path: Path, text: str, message: str) -> None:
    path = _csv(tmp_path, text, "bad_trip.csv")
    with pytest.raises(ValueError, match=message) as err:
        cycles.load(path)
    assert "bad_trip.csv" in str(err.value)


def test_unknown_cycle_name_lists_the_available_ones() -> None:
    with pytest.raises(ValueError, match="not a built-in cycle .*wltc_3b"):
        cycles.load("wltc_4")


def test_oversized_files_are_refused_with_the_limit(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from hmv_gym import csvio

    monkeypatch.setattr(csvio, "MAX_CSV_BYTES", 100)
    path = _csv(tmp_path, "time_s,speed_kmh\n" + "".join(f"{i},1\n" for i in range(50)))
    with pytest.raises(ValueError, match=r"larger than the limit of 100 bytes"):
        cycles.load(path)


def test_a_file_is_parsed_once_per_content_and_its_arrays_are_read_only(tmp_path: Path) -> None:
    from hmv_gym import csvio

    path = _csv(tmp_path, "time_s,speed_kmh\n0,0\n1,10\n2,0\n", "trip.csv")
    first = csvio.read_numeric_csv(path)
    again = csvio.read_numeric_csv(path)
    assert again.columns["speed_kmh"] is first.columns["speed_kmh"]  # parsed once, shared
    with pytest.raises(ValueError, match="read-only"):
        first.columns["speed_kmh"][1] = 99.0
    assert cycles.load(path).max_speed_kmh == pytest.approx(10.0)
    stamp = path.stat()
    path.write_text("time_s,speed_kmh\n0,0\n1,20\n2,0\n")  # the same size ...
    os.utime(path, ns=(stamp.st_atime_ns, stamp.st_mtime_ns))  # ... and time stamp: only the content differs
    assert cycles.load(path).max_speed_kmh == pytest.approx(20.0)


def test_repeat_and_write_csv_round_trip(tmp_path: Path) -> None:
    h = cycles.load("hwfet")
    trip = cycles.repeat(h, 3, gap_s=1.0)
    assert trip.duration_s == pytest.approx(3 * h.duration_s + 2.0)
    assert trip.distance_m == pytest.approx(3 * h.distance_m, rel=1e-12)
    back = cycles.load(cycles.write_csv(trip, tmp_path / "trip.csv"))
    np.testing.assert_array_equal(back.time_s, trip.time_s)
    np.testing.assert_array_equal(back.speed_mps, trip.speed_mps)
    np.testing.assert_array_equal(back.grade, trip.grade)
    assert not list(tmp_path.glob(".*.tmp"))
    for bad, message in [(0, "repeats = 0"), (2.0, "repeats = 2.0"), (True, "repeats = True")]:
        with pytest.raises(ValueError, match=re.escape(message)):
            cycles.repeat(h, bad)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match=r"gap_s = 20\.0"):
        cycles.repeat(h, 2, gap_s=20.0)


def test_speed_scaled_is_the_same_trip_in_slower_traffic() -> None:
    u = cycles.load("udds")
    slow = cycles.speed_scaled(u, 0.3)
    np.testing.assert_array_equal(slow.time_s, u.time_s)
    np.testing.assert_allclose(slow.speed_mps, 0.3 * u.speed_mps, rtol=1e-15)
    assert np.array_equal(slow.speed_mps == 0.0, u.speed_mps == 0.0)  # the stops stay where they are
    assert slow.distance_m == pytest.approx(0.3 * u.distance_m) and slow.name == "udds*0.3"
    assert cycles.speed_scaled(u, 1.0) is u
    for bad in (0.0, 1.5, True, "0.5"):
        with pytest.raises(ValueError, match=r"speed_scaled: factor = .*, expected a number in \[0.1, 1\]"):
            cycles.speed_scaled(u, bad)  # type: ignore[arg-type]
    by_name = cycles.load("udds*0.3")  # NAME*F: the same by name, for built-in and generated cycles
    assert by_name.name == "udds*0.3"
    np.testing.assert_array_equal(by_name.speed_mps, slow.speed_mps)
    markov = cycles.load("markov_509")
    np.testing.assert_allclose(cycles.load("markov_509*0.3").speed_mps, 0.3 * markov.speed_mps, rtol=1e-15)
    for bad, factor in (("udds*2", "'2'"), ("udds*x", "'x'"), ("markov_7*0", "'0'")):
        with pytest.raises(
            ValueError, match=rf"cycle '{re.escape(bad)}': speed scale {factor}, expected a number in \[0.1, 1\]"
        ):
            cycles.load(bad)
    with pytest.raises(ValueError, match=r"not a built-in cycle"):
        cycles.load("nosuch*0.5")  # not a cycle's name: read as a file name, and there is none


def test_time_scaled_multiplies_every_acceleration() -> None:
    u = cycles.load("udds")
    fast = cycles.time_scaled(u, 1.5)
    np.testing.assert_allclose(np.diff(fast.speed_mps) / np.diff(fast.time_s), 1.5 * np.diff(u.speed_mps), rtol=1e-12)
    assert fast.distance_m == pytest.approx(u.distance_m / 1.5)
    assert cycles.time_scaled(u, 1.0) is u
    with pytest.raises(ValueError, match=r"factor = 10, expected a number in \[0.25, 4\]"):
        cycles.time_scaled(u, 10)
    by_name = cycles.load("udds/1.5")  # NAME/F: the same by name, for built-in and generated cycles
    assert by_name.name == "udds/1.5"
    np.testing.assert_array_equal(by_name.time_s, fast.time_s)
    np.testing.assert_array_equal(by_name.speed_mps, fast.speed_mps)
    assert cycles.load("markov_7/2").duration_s == pytest.approx(cycles.load("markov_7").duration_s / 2)
    with pytest.raises(ValueError, match=r"cycle 'udds/9': time scale '9', expected a number in \[0.25, 4\]"):
        cycles.load("udds/9")
