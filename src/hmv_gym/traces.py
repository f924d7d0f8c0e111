"""The speed-trace record, :class:`Cycle`, its CSV files and the shipped regulatory traces.

The bottom of the data layer: :mod:`hmv_gym.cycles` (the named cycles, scaled and built ones),
:mod:`hmv_gym.synthetic` (generated cycles) and :mod:`hmv_gym.logs` (driving logs) all build on it.

A CSV file needs a ``time_s`` column, one speed column (``speed_kmh``, ``speed_mps`` or
``speed_mph``) and optionally ``grade`` (rise over run). FASTSim's ``cycSecs,cycMps,cycGrade``
columns are read as well. Time must increase strictly, start at or after 0 (it is shifted to start
at 0) and have no gap longer than :data:`MAX_GAP_S`; speeds must be finite, >= 0 and at most
:data:`MAX_SPEED_KMH`; grades within +-:data:`MAX_GRADE`.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

import numpy as np

from hmv_gym.csvio import read_header, read_numeric_csv
from hmv_gym.fileio import write_atomic
from hmv_gym.units import KMH_TO_M_S, M_S_TO_KMH, MPH_TO_M_S

MAX_SPEED_KMH = 300.0
MAX_GRADE = 0.35
MAX_GAP_S = 10.0
KNOWN_COLUMNS = ("time_s", "speed_kmh", "speed_mps", "speed_mph", "grade",
                 "cycsecs", "cycmps", "cycgrade", "cycroadtype")  # fmt: skip
"""The columns a cycle file may have: ours, and those of the FASTSim files the built-in cycles come from."""

SHIPPED_FILES = {
    "wltc_3b": "wltc_3b.csv",
    "wltc_3a": "wltc_3a.csv",
    "wltc_low_3": "wltc_low_3.csv",
    "wltc_medium_3a": "wltc_medium_3a.csv",
    "wltc_medium_3b": "wltc_medium_3b.csv",
    "wltc_high_3a": "wltc_high_3a.csv",
    "wltc_high_3b": "wltc_high_3b.csv",
    "wltc_extrahigh_3": "wltc_extrahigh_3.csv",
    "udds": "udds.csv",
    "hwfet": "hwfet.csv",
    "us06": "us06.csv",
    "nedc": "nedc.csv",
}
"""The regulatory traces shipped in ``hmv_gym/data/cycles``, by name (provenance: ``README.md`` there)."""


@dataclass(frozen=True, eq=False)
class Cycle:
    """A speed trace: time (s), speed (m/s) and grade (rise over run) at each point."""

    name: str
    time_s: np.ndarray
    speed_mps: np.ndarray
    grade: np.ndarray
    source: str = ""
    _distance: float = field(init=False, repr=False)

    def __post_init__(self) -> None:
        """Freeze the arrays and integrate the distance."""
        for arr in (self.time_s, self.speed_mps, self.grade):
            arr.setflags(write=False)
        object.__setattr__(self, "_distance", float(np.trapezoid(self.speed_mps, self.time_s)))

    @property
    def duration_s(self) -> float:
        """Time from the first to the last point (s)."""
        return float(self.time_s[-1] - self.time_s[0])

    @property
    def distance_m(self) -> float:
        """Distance of the trace (m), trapezoidal."""
        return self._distance

    @property
    def max_speed_kmh(self) -> float:
        """Highest speed of the trace (km/h)."""
        return float(self.speed_mps.max() * M_S_TO_KMH)

    @property
    def starts_moving(self) -> bool:
        """True if the trace's first speed is not zero."""
        return bool(self.speed_mps[0] > 0.0)

    @property
    def ends_moving(self) -> bool:
        """True if the trace's last speed is not zero."""
        return bool(self.speed_mps[-1] > 0.0)

    def speed_at(self, t: np.ndarray | float) -> np.ndarray:
        """Trace speed (m/s) at times ``t``, linear; the end values outside the trace."""
        return np.interp(t, self.time_s, self.speed_mps)

    def grade_at(self, t: np.ndarray | float) -> np.ndarray:
        """Road grade at times ``t``, linear."""
        return np.interp(t, self.time_s, self.grade)

    def __repr__(self) -> str:
        return (
            f"Cycle({self.name!r}, {self.time_s.size} points, {self.duration_s:.0f} s, "
            f"{self.distance_m / 1000:.3f} km, max {self.max_speed_kmh:.1f} km/h)"
        )


def data_dir() -> Path:
    """Folder of the shipped cycle files, provenance table, licence and notice."""
    return Path(str(resources.files("hmv_gym") / "data" / "cycles"))


def shipped(name: str) -> Cycle:
    """A shipped regulatory trace by name (a key of :data:`SHIPPED_FILES`)."""
    if name not in SHIPPED_FILES:
        raise ValueError(f"cycle {name!r}: not a shipped trace, expected one of {sorted(SHIPPED_FILES)}")
    return read_csv(data_dir() / SHIPPED_FILES[name], name=name, source=f"hmv_gym/data/cycles/{SHIPPED_FILES[name]}")


def read_csv(path: str | os.PathLike[str], *, name: str | None = None, source: str | None = None) -> Cycle:
    """Read and validate a speed-trace CSV file."""
    what = "cycle file"
    header = read_header(path)
    unknown = [c for c in header if c not in KNOWN_COLUMNS]
    required = ("time_s" in header or "cycsecs" in header) and any(
        c in header for c in ("speed_kmh", "speed_mps", "speed_mph", "cycmps")
    )
    if unknown and required:  # (without the required columns the message below says which are missing)
        raise ValueError(
            f"{what} {str(path)!r}: unknown columns {unknown}; expected time_s, one of speed_kmh, speed_mps, "
            "speed_mph, and optionally grade (rise over run); a log with other columns goes in through "
            "'hmv-gym cycles import'"
        )
    if unknown and not required:  # a log (timestamps, other columns): say so before parsing its text as numbers
        problem = "no speed column" if ("time_s" in header or "cycsecs" in header) else "no time_s column"
        raise ValueError(
            f"{what} {str(path)!r}: {problem}; found columns {header}, expected time_s, exactly one of speed_kmh, "
            "speed_mps, speed_mph, and optionally grade; a driving log goes in through 'hmv-gym cycles import'"
        )
    table = read_numeric_csv(path, what=what)
    cols = table.columns
    fname = table.path
    time_col = "time_s" if "time_s" in cols else ("cycsecs" if "cycsecs" in cols else None)
    speed_cols = [c for c in ("speed_kmh", "speed_mps", "speed_mph", "cycmps") if c in cols]
    if time_col is None or len(speed_cols) != 1:
        problem = (
            "no time_s column"
            if time_col is None
            else ("no speed column" if not speed_cols else f"several speed columns {speed_cols}")
        )
        raise ValueError(
            f"{what} {fname!r}: {problem}; found columns {list(cols)}, expected time_s, exactly one of "
            "speed_kmh, speed_mps, speed_mph, and optionally grade"
        )
    scale = {"speed_kmh": KMH_TO_M_S, "speed_mps": 1.0, "speed_mph": MPH_TO_M_S, "cycmps": 1.0}[speed_cols[0]]
    t = cols[time_col]
    v = cols[speed_cols[0]] * scale
    grade_col = "grade" if "grade" in cols else ("cycgrade" if "cycgrade" in cols else None)
    g = cols[grade_col] if grade_col else np.zeros_like(t)
    lines = table.line_numbers
    if t.size < 2:
        raise ValueError(f"{what} {fname!r}: {t.size} data row, expected at least 2")
    if t[0] < 0.0:
        raise ValueError(f"{what} {fname!r} line {lines[0]}: {time_col} = {t[0]:g}, expected >= 0")
    dt = np.diff(t)
    bad = np.flatnonzero(dt <= 0.0)
    if bad.size:
        k = bad[0] + 1
        raise ValueError(
            f"{what} {fname!r} line {lines[k]}: {time_col} = {t[k]:g} after {t[k - 1]:g}; "
            "expected strictly increasing time (no repeated or backward time)"
        )
    gap = np.flatnonzero(dt > MAX_GAP_S)
    if gap.size:
        k = gap[0] + 1
        raise ValueError(
            f"{what} {fname!r} line {lines[k]}: {time_col} jumps from {t[k - 1]:g} to {t[k]:g} s; "
            f"expected steps of at most {MAX_GAP_S:g} s (a gap in the trace; 'hmv-gym cycles import' fills "
            "gaps and compresses parking in logs)"
        )
    for k in np.flatnonzero((v < 0.0) | (v * M_S_TO_KMH > MAX_SPEED_KMH))[:1]:
        raise ValueError(
            f"{what} {fname!r} line {lines[k]}: {speed_cols[0]} = {cols[speed_cols[0]][k]:g}; "
            f"expected a speed >= 0 and <= {MAX_SPEED_KMH:g} km/h"
        )
    for k in np.flatnonzero(np.abs(g) > MAX_GRADE)[:1]:
        raise ValueError(
            f"{what} {fname!r} line {lines[k]}: {grade_col} = {g[k]:g}; "
            f"expected a grade (rise over run) within +-{MAX_GRADE:g}"
        )
    return Cycle(
        name=name if name is not None else Path(fname).stem,
        time_s=t - t[0],
        speed_mps=v,
        grade=g,
        source=source if source is not None else fname,
    )


def write_csv(cycle: Cycle, path: str | os.PathLike[str]) -> Path:
    """Write a cycle as a CSV file that :func:`read_csv` reads back to the same arrays.

    Written with :func:`hmv_gym.fileio.write_atomic`, so it is never left half-written.
    """
    path = Path(path)
    rows = ["time_s,speed_mps,grade"]
    rows += [
        f"{t!r},{v!r},{g!r}"
        for t, v, g in zip(cycle.time_s.tolist(), cycle.speed_mps.tolist(), cycle.grade.tolist(), strict=True)
    ]
    write_atomic(path, "\n".join(rows) + "\n")
    return path
