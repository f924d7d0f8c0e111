"""Driving logs into drive cycles: ``hmv-gym cycles import LOG`` and :func:`from_log`.

A log (a GPS or OBD recording) is not a cycle: it has timestamps, speed in some unit, columns the env
does not read, lost fixes while moving and hours of parking between trips. :func:`from_log` takes the
time and speed columns and a grade column if there is one (named, or found by their names: the cycle
loader's ``time_s``/``speed_kmh``/``grade`` and FASTSim's ``cycSecs``/``cycMps``/``cycGrade`` among
them), sorts the rows by time (reporting rows that went back in time and repeated times, of which
it keeps the first; ``strict_time`` refuses both), resamples to 1 Hz, fills a gap of at most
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

from hmv_gym.traces import MAX_GRADE, Cycle
from hmv_gym.units import KMH_TO_M_S, MPH_TO_M_S

TIME_NAMES = ("time_s", "cycsecs", "time", "timestamp", "datetime", "date_time", "utc", "t", "seconds", "secs")
GRADE_NAMES = ("grade", "cycgrade")
"""The grade columns found by name (rise over run, as the cycle loader reads them; ``traces.KNOWN_COLUMNS``)."""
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
    grade_column: str = ""  # "" when the log has none (the cycle is level)
    ignored_columns: list[str] = field(default_factory=list)
    dropped_rows: int = 0  # rows without a speed (lost fixes)
    backward_rows: int = 0  # rows earlier than the row before them (the rows are sorted by time)
    repeated_rows: int = 0  # rows at the time of an earlier row (the first is kept)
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
            f"in {self.speed_unit}, grade from {self.grade_column!r}"
            if self.grade_column
            else f"read {self.rows} rows: time from {self.time_column!r}, speed from {self.speed_column!r} "
            f"in {self.speed_unit}, no grade column (level)",
            "ignored columns: " + (", ".join(self.ignored_columns) if self.ignored_columns else "none"),
            f"rows without a speed dropped: {self.dropped_rows}",
            f"rows going back in time: {self.backward_rows}" + (" (sorted by time)" if self.backward_rows else ""),
            f"rows repeating a time: {self.repeated_rows}" + (" (the first row kept)" if self.repeated_rows else ""),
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


def _column(p: Path, header: list[str], name: str, what: str, flag: str) -> int:
    """The index of the column the user named (``flag``), case-insensitively; a one-line error if absent."""
    lower = [c.lower() for c in header]
    if name.lower() not in lower:
        raise ValueError(f"log {str(p)!r}: no {what} column {name!r} ({flag}); columns {header}")
    return lower.index(name.lower())


def read_log(
    path: str | os.PathLike[str],
    time_column: str | None = None,
    speed_column: str | None = None,
    speed_unit: str | None = None,
    grade_column: str | None = None,
    strict_time: bool = False,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, ImportReport]:
    """Time (s, from the first row), speed (m/s) and grade of a log, sorted by time, rows without speed dropped.

    Rows out of time order are sorted and a repeated time keeps its first row; both are counted in the
    report, and with ``strict_time`` either is an error naming the row. The grade is 0 without a grade column.
    """
    p = Path(path)
    if not p.is_file():
        raise ValueError(f"log {str(p)!r}: no such file")
    if p.stat().st_size > MAX_LOG_BYTES:
        raise ValueError(f"log {str(p)!r}: {p.stat().st_size} bytes, larger than the limit of {MAX_LOG_BYTES} bytes")
    try:
        text = p.read_bytes().decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise ValueError(f"log {str(p)!r}: not UTF-8 text ({exc.reason} at byte {exc.start})") from None
    rows = [(n, r) for n, r in enumerate(csv.reader(io.StringIO(text, newline="")), start=1)
            if r and not r[0].lstrip().startswith("#")]  # fmt: skip
    if len(rows) < 3:
        raise ValueError(f"log {str(p)!r}: {max(len(rows) - 1, 0)} data rows, expected a header and at least 2 rows")
    header = [c.strip() for c in rows[0][1]]
    lower = [c.lower() for c in header]
    if time_column is not None:
        ti = _column(p, header, time_column, "time", "--time-column")
    else:
        found = [lower.index(n) for n in TIME_NAMES if n in lower]
        if not found:
            raise ValueError(f"log {str(p)!r}: no time column among {header} (looked for {list(TIME_NAMES)}); "
                             "name it with --time-column")  # fmt: skip
        ti = found[0]
    if speed_column is not None:
        si = _column(p, header, speed_column, "speed", "--speed-column")
    else:
        cands = [k for k, n in enumerate(lower) if k != ti and ("speed" in n or _unit_of(n) is not None)]
        if len(cands) != 1:
            raise ValueError(f"log {str(p)!r}: {'no' if not cands else 'several'} speed columns among {header}; "
                             "name it with --speed-column")  # fmt: skip
        si = cands[0]
    if grade_column is not None:
        gi: int | None = _column(p, header, grade_column, "grade", "--grade-column")
    else:
        gi = next((lower.index(n) for n in GRADE_NAMES if n in lower), None)
    unit = speed_unit or _unit_of(header[si])
    if unit not in UNITS:
        raise ValueError(f"log {str(p)!r}: the unit of speed column {header[si]!r} is not in its name; "
                         f"give --speed-unit, one of {sorted(UNITS)}")  # fmt: skip
    used = (ti, si, gi)
    report = ImportReport(rows=len(rows) - 1, time_column=header[ti], speed_column=header[si], speed_unit=unit,
                          grade_column=header[gi] if gi is not None else "",
                          ignored_columns=[h for k, h in enumerate(header) if k not in used])  # fmt: skip
    t, v, g, lines = [], [], [], []
    for line, row in rows[1:]:
        cell_t = row[ti].strip() if ti < len(row) else ""
        cell_v = row[si].strip() if si < len(row) else ""
        try:
            tt = _time_value(cell_t)
        except ValueError:
            raise ValueError(f"log {str(p)!r} line {line}: {header[ti]} = {cell_t!r}: expected seconds or an "
                             "ISO 8601 timestamp") from None  # fmt: skip
        try:
            vv = float(cell_v)
        except ValueError:
            vv = math.nan
        if not math.isfinite(vv):
            report.dropped_rows += 1
            continue
        if vv < 0.0:
            raise ValueError(f"log {str(p)!r} line {line}: {header[si]} = {cell_v}: expected a speed >= 0")
        gg = 0.0
        if gi is not None:
            cell_g = row[gi].strip() if gi < len(row) else ""
            try:
                gg = float(cell_g)
            except ValueError:
                gg = math.nan
            if not (math.isfinite(gg) and abs(gg) <= MAX_GRADE):
                raise ValueError(f"log {str(p)!r} line {line}: {header[gi]} = {cell_g!r}: expected a grade (rise "
                                 f"over run) within +-{MAX_GRADE:g}")  # fmt: skip
        t.append(tt)
        v.append(vv * UNITS[unit])
        g.append(gg)
        lines.append(line)
    if len(t) < 2:
        raise ValueError(f"log {str(p)!r}: fewer than 2 rows with a speed")
    ta, va, ga = np.asarray(t), np.asarray(v), np.asarray(g)
    back = np.flatnonzero(np.diff(ta) < 0.0) + 1
    report.backward_rows = int(back.size)
    order = np.argsort(ta, kind="stable")
    ta, va, ga, la = ta[order], va[order], ga[order], np.asarray(lines)[order]
    keep = np.concatenate([[True], np.diff(ta) > 0.0])  # a repeated time keeps its first row
    report.repeated_rows = int(keep.size - np.count_nonzero(keep))
    if strict_time and (back.size or not keep.all()):
        k = int(back[0]) if back.size else int(np.flatnonzero(~keep)[0])
        bad = lines[k] if back.size else int(la[k])
        what = "earlier than the row before it" if back.size else "at the same time as the row before it"
        raise ValueError(f"log {str(p)!r} line {bad}: {header[ti]} is {what} ({report.backward_rows} rows going "
                         f"back in time, {report.repeated_rows} repeating a time); expected times that increase "
                         "(without --strict-time they are sorted and the first of each time kept)")  # fmt: skip
    return ta[keep] - ta[keep][0], va[keep], ga[keep], report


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
    grade_column: str | None = None,
    strict_time: bool = False,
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
    t, v, g, report = read_log(path, time_column, speed_column, speed_unit, grade_column, strict_time)
    report.parking_stop_s = parking_stop_s
    report.smooth_s = smooth_s
    stem = name or Path(path).stem
    pieces: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []  # (time, speed, grade) of each cycle, new time
    cur_t: list[float] = [0.0]
    cur_v: list[float] = [float(v[0])]
    cur_g: list[float] = [float(g[0])]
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
                cur_g.append(float(g[k]))
                continue
            if not split:
                raise ValueError(
                    f"log {str(path)!r}: no data for {dt:.0f} s from t = {t[k - 1]:.0f} s while moving "
                    f"({v[k - 1] * 3.6:.1f} and {v[k] * 3.6:.1f} km/h); expected gaps of at most {max_gap_s:g} s "
                    "(--max-gap-s) or parking; --split makes separate cycles"
                )
            report.splits += 1
            pieces.append((np.asarray(cur_t), np.asarray(cur_v), np.asarray(cur_g)))
            clock = 0.0
            cur_t, cur_v, cur_g = [0.0], [float(v[k])], [float(g[k])]
            continue
        report.distance_log_km += 0.5 * (v[k] + v[k - 1]) * dt / 1e3
        if dt > 1.5:
            report.gaps_filled += 1
            report.gap_time_filled_s += dt
        clock += dt
        cur_t.append(clock)
        cur_v.append(float(v[k]))
        cur_g.append(float(g[k]))
    pieces.append((np.asarray(cur_t), np.asarray(cur_v), np.asarray(cur_g)))
    out = []
    squares, samples = 0.0, 0
    for n, (pt, pv, pg) in enumerate(pieces):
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
        cyc = Cycle(label, grid, speed, np.interp(grid, pt, pg), source=f"imported from {Path(path).name}")
        report.distance_km += cyc.distance_m / 1e3
        out.append(cyc)
    if not out:
        raise ValueError(f"log {str(path)!r}: shorter than 2 s once resampled")
    if samples:
        report.smooth_rms_kmh = math.sqrt(squares / samples) / KMH_TO_M_S
    return out, report
