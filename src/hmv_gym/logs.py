"""Driving logs into drive cycles: ``hmv-gym cycles import LOG`` and :func:`from_log`.

A log (a GPS or OBD recording) is not a cycle: it has timestamps, speed in some unit, columns the env
does not read, lost fixes while moving and hours of parking between trips. :func:`from_log` takes the
time and speed columns (named or found by their names), resamples to 1 Hz, fills a gap of at most
``max_gap_s`` by linear interpolation, turns a longer gap with the car at rest on both sides (parking)
into a stop of ``parking_stop_s``, and refuses a longer gap while moving, naming its time (or, with
``split``, starts a new cycle there). On request (``smooth_s``) it smooths the speed with a centred
moving average, keeping the stops; by default the speed is the log's. It reports what it changed.

Why smoothing is offered: a GPS speed at 1 Hz carries noise (a few tenths of a m/s), and a cycle
keeps it, so it asks for second-to-second accelerations no car follows. A driver, the passive one
or an agent, chases that noise inside the trace band, and the trace's own tractive energy per km
(the reference of SAE J2951's EER) is inflated by it. It is off by default because it changes the
trip: the user decides.
"""

from __future__ import annotations

import csv
import io
import math
import os
from dataclasses import dataclass, field
from datetime import datetime
from pathlib import Path

import numpy as np

from hmv_gym.traces import Cycle
from hmv_gym.units import KMH_TO_M_S, MPH_TO_M_S

TIME_NAMES = ("time_s", "time", "timestamp", "datetime", "date_time", "utc", "t", "seconds", "secs")
UNITS = {"kmh": KMH_TO_M_S, "mps": 1.0, "mph": MPH_TO_M_S}
AT_REST_M_S = 0.5  # a car slower than this on both sides of a gap is parked
MAX_LOG_BYTES = 200 * 1024 * 1024
SMOOTH_RANGE_S = (3, 31)  # the moving average's window (odd, in seconds of the 1 Hz cycle)


@dataclass
class ImportReport:
    """What :func:`from_log` did to the log."""

    rows: int = 0
    time_column: str = ""
    speed_column: str = ""
    speed_unit: str = ""
    ignored_columns: list[str] = field(default_factory=list)
    dropped_rows: int = 0  # rows without a speed (lost fixes)
    gaps_filled: int = 0
    gap_time_filled_s: float = 0.0
    parkings: int = 0
    parking_time_s: float = 0.0  # in the log
    parking_stop_s: float = 0.0  # each parking became a stop this long
    splits: int = 0
    smooth_s: int = 0  # the moving average's window (0: not smoothed)
    smooth_rms_kmh: float = 0.0  # the RMS change it made to the speed
    distance_log_km: float = 0.0  # the log's own distance (trapezoids between samples, gaps excluded)
    distance_km: float = 0.0  # the cycles' distance

    def lines(self) -> list[str]:
        """The report as ``hmv-gym cycles import`` prints it."""
        out = [
            f"read {self.rows} rows: time from {self.time_column!r}, speed from {self.speed_column!r} "
            f"in {self.speed_unit}",
            "ignored columns: " + (", ".join(self.ignored_columns) if self.ignored_columns else "none"),
            f"rows without a speed dropped: {self.dropped_rows}",
            f"gaps filled by interpolation: {self.gaps_filled} ({self.gap_time_filled_s:.0f} s in all)",
            f"parking compressed: {self.parkings} ({self.parking_time_s:.0f} s into stops of "
            f"{self.parking_stop_s:g} s)",
            f"split into {self.splits + 1} cycle(s)",
            f"speed smoothed: {self._smoothing()}",
            f"distance: {self.distance_log_km:.3f} km in the log, {self.distance_km:.3f} km in the cycle(s)",
        ]
        return out

    def _smoothing(self) -> str:
        if not self.smooth_s:
            return "no (--smooth-s)"
        return f"centred moving average over {self.smooth_s} s, stops kept (RMS change {self.smooth_rms_kmh:.2f} km/h)"


def _unit_of(name: str) -> str | None:
    n = name.lower().replace(" ", "")
    if "mph" in n:
        return "mph"
    if "kmh" in n or "km/h" in n or "kph" in n or "km_h" in n:
        return "kmh"
    if "mps" in n or "m/s" in n or "m_s" in n:
        return "mps"
    return None


def _time_value(cell: str) -> float:
    """Seconds from a number or an ISO 8601 timestamp (``2026-05-01T08:00:03Z``, ``2026-05-01 08:00:03``)."""
    try:
        return float(cell)
    except ValueError:
        pass
    text = cell.strip().replace("Z", "+00:00")
    return datetime.fromisoformat(text).timestamp()


def smoothed(speed: np.ndarray, window_s: int) -> np.ndarray:
    """A 1 Hz speed (m/s) smoothed by a centred moving average over ``window_s`` samples, the stops kept.

    Near the ends the window shrinks to the samples there are. A sample at rest (0) stays at rest,
    so a stop keeps its length; the samples beside it average the zeros in, so the car rolls in and
    out of the stop more gently than the log, and a trip with many stops loses a little distance (2 %
    on scripts/unseen_trips.py's traffic jam at 5 s; the import's report gives both distances). The
    result is >= 0.
    """
    v = np.asarray(speed, dtype=float)
    sums = np.concatenate([[0.0], np.cumsum(v)])
    k = np.arange(v.size)
    first, end = np.maximum(k - window_s // 2, 0), np.minimum(k + window_s // 2 + 1, v.size)
    out = (sums[end] - sums[first]) / (end - first)
    out[v == 0.0] = 0.0  # a mean of speeds >= 0, so >= 0 itself
    return out


def read_log(
    path: str | os.PathLike[str],
    time_column: str | None = None,
    speed_column: str | None = None,
    speed_unit: str | None = None,
) -> tuple[np.ndarray, np.ndarray, ImportReport]:
    """Time (s, from the first row) and speed (m/s) of a log, sorted by time, rows without speed dropped."""
    p = Path(path)
    if not p.is_file():
        raise ValueError(f"log {str(p)!r}: no such file")
    if p.stat().st_size > MAX_LOG_BYTES:
        raise ValueError(f"log {str(p)!r}: {p.stat().st_size} bytes, larger than the limit of {MAX_LOG_BYTES} bytes")
    try:
        text = p.read_bytes().decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise ValueError(f"log {str(p)!r}: not UTF-8 text ({exc.reason} at byte {exc.start})") from None
    rows = [r for r in csv.reader(io.StringIO(text, newline="")) if r and not r[0].lstrip().startswith("#")]
    if len(rows) < 3:
        raise ValueError(f"log {str(p)!r}: {max(len(rows) - 1, 0)} data rows, expected a header and at least 2 rows")
    header = [c.strip() for c in rows[0]]
    lower = [c.lower() for c in header]
    if time_column is not None:
        if time_column.lower() not in lower:
            raise ValueError(f"log {str(p)!r}: no time column {time_column!r}; columns {header}")
        ti = lower.index(time_column.lower())
    else:
        found = [lower.index(n) for n in TIME_NAMES if n in lower]
        if not found:
            raise ValueError(f"log {str(p)!r}: no time column among {header}; name it with --time-column")
        ti = found[0]
    if speed_column is not None:
        if speed_column.lower() not in lower:
            raise ValueError(f"log {str(p)!r}: no speed column {speed_column!r}; columns {header}")
        si = lower.index(speed_column.lower())
    else:
        cands = [k for k, n in enumerate(lower) if "speed" in n or _unit_of(n) is not None]
        if len(cands) != 1:
            raise ValueError(f"log {str(p)!r}: {'no' if not cands else 'several'} speed columns among {header}; "
                             "name it with --speed-column")  # fmt: skip
        si = cands[0]
    unit = speed_unit or _unit_of(header[si])
    if unit not in UNITS:
        raise ValueError(f"log {str(p)!r}: the unit of speed column {header[si]!r} is not in its name; "
                         f"give --speed-unit, one of {sorted(UNITS)}")  # fmt: skip
    report = ImportReport(rows=len(rows) - 1, time_column=header[ti], speed_column=header[si], speed_unit=unit,
                          ignored_columns=[h for k, h in enumerate(header) if k not in (ti, si)])  # fmt: skip
    t, v = [], []
    for line, row in enumerate(rows[1:], start=2):
        cell_t = row[ti].strip() if ti < len(row) else ""
        cell_v = row[si].strip() if si < len(row) else ""
        try:
            tt = _time_value(cell_t)
        except ValueError:
            raise ValueError(f"log {str(p)!r} row {line}: {header[ti]} = {cell_t!r}: expected seconds or an "
                             "ISO 8601 timestamp") from None  # fmt: skip
        try:
            vv = float(cell_v)
        except ValueError:
            vv = math.nan
        if not math.isfinite(vv):
            report.dropped_rows += 1
            continue
        if vv < 0.0:
            raise ValueError(f"log {str(p)!r} row {line}: {header[si]} = {cell_v}: expected a speed >= 0")
        t.append(tt)
        v.append(vv * UNITS[unit])
    if len(t) < 2:
        raise ValueError(f"log {str(p)!r}: fewer than 2 rows with a speed")
    ta, va = np.asarray(t), np.asarray(v)
    order = np.argsort(ta, kind="stable")
    ta, va = ta[order], va[order]
    keep = np.concatenate([[True], np.diff(ta) > 0.0])  # a repeated time keeps its first row
    return ta[keep] - ta[keep][0], va[keep], report


def from_log(
    path: str | os.PathLike[str],
    *,
    time_column: str | None = None,
    speed_column: str | None = None,
    speed_unit: str | None = None,
    max_gap_s: float = 60.0,
    parking_stop_s: float = 10.0,
    split: bool = False,
    name: str | None = None,
    smooth_s: int = 0,
) -> tuple[list[Cycle], ImportReport]:
    """The cycle(s) of a log at 1 Hz, and the report of what changed (see the module docstring).

    ``smooth_s``: 0 keeps the log's speed; an odd number of seconds in :data:`SMOOTH_RANGE_S` smooths it
    (:func:`smoothed`).
    """
    lo, hi = SMOOTH_RANGE_S
    odd_in_range = isinstance(smooth_s, int) and lo <= smooth_s <= hi and smooth_s % 2 == 1
    if isinstance(smooth_s, bool) or not (smooth_s == 0 or odd_in_range):
        raise ValueError(f"from_log: smooth_s = {smooth_s!r}, expected 0 (no smoothing) or an odd number of "
                         f"seconds from {lo} to {hi}")  # fmt: skip
    if not (math.isfinite(max_gap_s) and max_gap_s > 0.0):
        raise ValueError(f"from_log: max_gap_s = {max_gap_s!r}, expected a time > 0 s")
    if not (math.isfinite(parking_stop_s) and 1.0 <= parking_stop_s <= 10.0):
        raise ValueError(f"from_log: parking_stop_s = {parking_stop_s!r}, expected in [1, 10] s (the cycle "
                         "loader's largest step)")  # fmt: skip
    t, v, report = read_log(path, time_column, speed_column, speed_unit)
    report.parking_stop_s = parking_stop_s
    report.smooth_s = smooth_s
    stem = name or Path(path).stem
    pieces: list[tuple[np.ndarray, np.ndarray]] = []  # (time, speed) of each cycle on the new time axis
    cur_t: list[float] = [0.0]
    cur_v: list[float] = [float(v[0])]
    clock = 0.0
    for k in range(1, t.size):
        dt = t[k] - t[k - 1]
        if dt > max_gap_s:
            rest = v[k - 1] <= AT_REST_M_S and v[k] <= AT_REST_M_S
            if rest:
                report.parkings += 1
                report.parking_time_s += dt
                clock += parking_stop_s
                cur_t.append(clock)
                cur_v.append(float(v[k]))
                continue
            if not split:
                raise ValueError(
                    f"log {str(path)!r}: no data for {dt:.0f} s from t = {t[k - 1]:.0f} s while moving "
                    f"({v[k - 1] * 3.6:.1f} and {v[k] * 3.6:.1f} km/h); expected gaps of at most {max_gap_s:g} s "
                    "(--max-gap-s) or parking; --split makes separate cycles"
                )
            report.splits += 1
            pieces.append((np.asarray(cur_t), np.asarray(cur_v)))
            clock = 0.0
            cur_t, cur_v = [0.0], [float(v[k])]
            continue
        report.distance_log_km += 0.5 * (v[k] + v[k - 1]) * dt / 1e3
        if dt > 1.5:
            report.gaps_filled += 1
            report.gap_time_filled_s += dt
        clock += dt
        cur_t.append(clock)
        cur_v.append(float(v[k]))
    pieces.append((np.asarray(cur_t), np.asarray(cur_v)))
    out = []
    squares, samples = 0.0, 0
    for n, (pt, pv) in enumerate(pieces):
        grid = np.arange(0.0, math.floor(pt[-1]) + 1.0, 1.0)
        if grid.size < 2:
            continue
        speed = np.interp(grid, pt, pv)
        if smooth_s:
            smooth = smoothed(speed, smooth_s)
            squares += float(np.sum((smooth - speed) ** 2))
            samples += speed.size
            speed = smooth
        label = stem if len(pieces) == 1 else f"{stem}_{n + 1}"
        cyc = Cycle(label, grid, speed, np.zeros_like(grid), source=f"imported from {Path(path).name}")
        report.distance_km += cyc.distance_m / 1e3
        out.append(cyc)
    if not out:
        raise ValueError(f"log {str(path)!r}: shorter than 2 s once resampled")
    if samples:
        report.smooth_rms_kmh = math.sqrt(squares / samples) / KMH_TO_M_S
    return out, report
