"""The engine map: the shipped file, its generator, and malformed user files."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from hmv_gym.physics import load_engine_map
from hmv_gym.physics.engine import MAX_MAP_SPEEDS, curve_torques, fuel_rate
from hmv_gym.units import rpm

ROOT = Path(__file__).resolve().parents[2]


def test_shipped_map_matches_its_generator() -> None:
    result = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "make_engine_map.py"), "--check"], capture_output=True, text=True
    )
    assert result.returncode == 0, result.stdout + result.stderr


def test_default_engine_figures() -> None:
    m = load_engine_map()
    n = np.linspace(rpm(1000), rpm(6000), 101)[:, None]
    t = np.linspace(20.0, 200.0, 91)[None, :]
    wot = m.wot(n)
    bsfc = np.where(t <= wot, m.bsfc_g_kwh(n, t), np.inf)
    assert 240.0 < bsfc.min() < 252.0  # about 246 g/kWh
    # Knock-limited spark retard at low speed and enrichment at high speed move the best island off
    # the full-load line: at 70-90 % load, between 2000 and 4000 rpm.
    i, j = np.unravel_index(np.argmin(bsfc), bsfc.shape)
    assert 0.7 < t[0, j] / wot[i, 0] < 0.9
    assert rpm(2000) < n[i, 0] < rpm(4000)
    # At 1200 rpm the full-load point is dearer than 80 % load (retarded spark).
    low = rpm(1200)
    full = float(m.wot(low))
    assert float(m.bsfc_g_kwh(low, full)) > float(m.bsfc_g_kwh(low, 0.8 * full))
    assert m.wot_torque_nm.max() == pytest.approx(200.0)
    power = m.curve_speed_rad_s * m.wot_torque_nm
    assert 105e3 < power.max() < 115e3  # about 110 kW
    # Willans: zero fuel on the motoring curve (up to the grid's 5 N·m interpolation), idle fuel at zero torque.
    assert m.fuel_rate(rpm(2000), float(m.motoring(rpm(2000)))) < 1.0e-5
    assert m.fuel_rate(rpm(2000), float(m.motoring(rpm(2000))) - 5.0) == 0.0
    assert 0.1e-3 < m.fuel_rate(rpm(800), 0.0) < 0.2e-3


def _write(path: Path, text: str) -> Path:
    path.write_text(text)
    return path


@pytest.fixture
def curves(tmp_path: Path) -> Path:
    return _write(tmp_path / "curves.csv", "rpm,wot_torque_nm,motoring_torque_nm\n1000,150,-20\n3000,200,-30\n")


GRID = "rpm,torque_nm,fuel_g_s\n1000,0,0.1\n1000,100,0.5\n3000,0,0.3\n3000,100,1.5\n"


def test_a_user_map_loads(tmp_path: Path, curves: Path) -> None:
    m = load_engine_map(_write(tmp_path / "f.csv", "# comment\r\n" + GRID.replace("\n", "\r\n")), curves)
    assert m.fuel_kg_s.shape == (2, 2)
    assert m.fuel_rate(rpm(2000), 50.0) == pytest.approx((0.1 + 0.5 + 0.3 + 1.5) / 4 * 1e-3)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        (GRID.replace("3000,100,1.5\n", ""), r"1 grid point\(s\) missing, first rpm = 3000, torque_nm = 100"),
        (GRID.replace("0.5", "-0.5"), r"line 3: fuel_g_s = -0.5, expected >= 0"),
        (GRID + "1000,0,0.2\n", r"rpm = 1000, torque_nm = 0 appears twice"),
        (GRID.replace("0.3", "nan"), r"line 4: fuel_g_s = 'nan', expected a finite number"),
        (GRID.replace("0.3", "x"), r"line 4: fuel_g_s = 'x' is not a number"),
        ("rpm,torque,fuel_g_s\n1000,0,0.1\n", r"missing column\(s\) torque_nm"),
        ("", "empty file"),
    ],
)
def test_malformed_fuel_maps_raise_naming_the_file_and_problem(tmp_path: Path, curves: Path, text, message) -> None:
    path = _write(tmp_path / "bad_map.csv", text)
    with pytest.raises(ValueError, match=message) as err:
        load_engine_map(path, curves)
    assert "bad_map.csv" in str(err.value)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("rpm,wot_torque_nm,motoring_torque_nm\n3000,150,-20\n1000,200,-30\n", "expected strictly increasing rpm"),
        ("rpm,wot_torque_nm,motoring_torque_nm\n1000,150,20\n3000,200,-30\n", "expected motoring <= 0 < wot"),
    ],
)
def test_malformed_curves_raise(tmp_path: Path, text: str, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        load_engine_map(None, _write(tmp_path / "curves.csv", text))


@pytest.mark.parametrize("user", [False, True])
def test_the_kernels_map_record_gives_the_maps_values(tmp_path: Path, curves: Path, user: bool) -> None:
    m = load_engine_map(_write(tmp_path / "f.csv", GRID), curves) if user else load_engine_map()
    rec = m.kernel_record()[0]
    rng = np.random.default_rng(3)
    lo, hi = m.curve_speed_rad_s[0] - 20.0, m.curve_speed_rad_s[-1] + 20.0  # beyond the ends: held
    for w, t in zip(rng.uniform(lo, hi, 300), rng.uniform(-60.0, 260.0, 300), strict=True):
        assert fuel_rate(rec, w, t, False) == pytest.approx(float(m.fuel_rate(w, t)), rel=1e-12, abs=1e-15)
        wot, mot = curve_torques(rec, w)
        assert (wot, mot) == pytest.approx((float(m.wot(w)), float(m.motoring(w))), rel=1e-12)


def test_a_map_beyond_the_kernels_capacity_is_refused(tmp_path: Path, curves: Path) -> None:
    speeds = np.arange(MAX_MAP_SPEEDS + 1) * 10.0 + 1000.0
    lines = [f"{n:g},{t:g},0.1" for n in speeds for t in (0.0, 100.0)]
    path = _write(tmp_path / "fine.csv", "rpm,torque_nm,fuel_g_s\n" + "\n".join(lines) + "\n")
    with pytest.raises(
        ValueError, match=rf"fine.csv'?: {MAX_MAP_SPEEDS + 1} speeds, expected at most {MAX_MAP_SPEEDS}"
    ):
        load_engine_map(path, curves)
