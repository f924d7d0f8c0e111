"""Drive cycles: the shipped regulatory speed traces and user CSV files.

The traces (WLTC class 3, EPA UDDS/HWFET/US06, NEDC) ship in
``hmv_gym/data/cycles`` with their provenance table (``README.md`` there), the
FASTSim licence and notice. FTP-75 is built here from UDDS: UDDS followed by
its first 505 s again (bag 3 repeats bag 1; the soak is left out).

A user CSV needs a ``time_s`` column, one speed column (``speed_kmh``,
``speed_mps`` or ``speed_mph``) and optionally ``grade`` (rise over run).
FASTSim's ``cycSecs,cycMps,cycGrade`` columns are read as well. Time must
increase strictly, start at or after 0 (it is shifted to start at 0) and have
no gap longer than :data:`MAX_GAP_S`; speeds must be finite, >= 0 and at most
:data:`MAX_SPEED_KMH`; grades within +-:data:`MAX_GRADE`.

>>> from hmv_gym import cycles
>>> c = cycles.load("wltc_3b")
>>> round(c.distance_m / 1000, 3), c.duration_s
(23.266, 1800.0)
"""

from __future__ import annotations

import math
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
MAX_MARKOV_SEED = 1000  # markov_<N>: the generated evaluation cycles (hmv_gym.synthetic)
TIME_SCALE_RANGE = (0.25, 4.0)  # what time_scaled accepts
SPEED_SCALE_RANGE = (0.1, 1.0)  # what speed_scaled accepts: slower traffic only

_FILES = {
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
_BUILT = ("ftp75",)
FTP75_BAG3_POINTS = 505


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


def available() -> list[str]:
    """Names of the built-in cycles."""
    return sorted([*_FILES, *_BUILT])


def markov_seed(name: str) -> int | None:
    """The seed of a generated cycle's name ``markov_<N>`` (``hmv_gym.synthetic``), or None."""
    head, _, tail = name.partition("_")
    if head == "markov" and tail.isdigit() and int(tail) < MAX_MARKOV_SEED and str(int(tail)) == tail:
        return int(tail)
    return None


def data_dir() -> Path:
    """Folder of the shipped cycle files, provenance table, licence and notice."""
    return Path(str(resources.files("hmv_gym") / "data" / "cycles"))


def load(cycle: str | os.PathLike[str] | Cycle) -> Cycle:
    """Load a cycle by built-in name, CSV path, or pass a :class:`Cycle` through.

    ``NAME/F`` (a built-in or generated cycle's name, a factor F in the time-scale range) is that
    cycle driven F times faster, every acceleration times F (:func:`time_scaled`), e.g. ``markov_505/2``;
    ``NAME*F`` (F in the speed-scale range) is that trip in slower traffic, every speed times F on the
    same clock (:func:`speed_scaled`), e.g. ``markov_509*0.3``.
    """
    if isinstance(cycle, Cycle):
        return cycle
    for sep, scaled, fits, (lo, hi), what in (
        ("/", time_scaled, is_time_scale, TIME_SCALE_RANGE, "time scale"),
        ("*", speed_scaled, is_speed_scale, SPEED_SCALE_RANGE, "speed scale"),
    ):
        if isinstance(cycle, str) and cycle.count(sep) == 1 and not Path(cycle).exists():
            base, _, factor = cycle.partition(sep)
            if base in _FILES or base in _BUILT or markov_seed(base) is not None:
                try:
                    f = float(factor)
                except ValueError:
                    f = math.nan
                if not fits(f):
                    raise ValueError(f"cycle {cycle!r}: {what} {factor!r}, expected a number in [{lo:g}, {hi:g}]")
                return scaled(load(base), f)
    if isinstance(cycle, str) and cycle in _FILES:
        return read_csv(data_dir() / _FILES[cycle], name=cycle, source=f"hmv_gym/data/cycles/{_FILES[cycle]}")
    if isinstance(cycle, str) and cycle == "ftp75":
        return _ftp75()
    if isinstance(cycle, str) and (seed := markov_seed(cycle)) is not None:
        from hmv_gym.synthetic import generate

        return generate(seed)
    if isinstance(cycle, (str, os.PathLike)):
        path = Path(cycle)
        if path.suffix.lower() == ".csv" or path.exists():
            return read_csv(path)
        raise ValueError(
            f"cycle {str(cycle)!r}: not a built-in cycle {available()}, not markov_<N> (a generated cycle, "
            f"0 <= N < {MAX_MARKOV_SEED}) and no such file"
        )
    raise ValueError(f"cycle {cycle!r}: expected a name from {available()}, a CSV path or a Cycle")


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


def from_log(path: str | os.PathLike[str], **kwargs: object) -> tuple[list[Cycle], object]:
    """A driving log as cycle(s) at 1 Hz and the report of what changed: :func:`hmv_gym.logs.from_log`."""
    from hmv_gym.logs import from_log as _from_log

    return _from_log(path, **kwargs)  # type: ignore[arg-type]


def micro_trips(cycle: Cycle, min_duration_s: float = 20.0, lead_s: float = 2.0) -> list[Cycle]:
    """Cut a cycle into its micro-trips: from standstill to standstill, each with ``lead_s`` of rest before.

    Micro-trips shorter than ``min_duration_s`` are merged into the next one. Used for training on
    random pieces of a cycle (``configs/ppo``); every piece starts and ends at rest.
    """
    v = cycle.speed_mps
    t = cycle.time_s
    moving = v > 0.0
    starts = np.flatnonzero(moving & ~np.concatenate([[False], moving[:-1]]))
    ends = np.flatnonzero(moving & ~np.concatenate([moving[1:], [False]]))
    pieces: list[Cycle] = []
    begin: int | None = None
    for k, (a, b) in enumerate(zip(starts.tolist(), ends.tolist(), strict=True)):
        if begin is None:
            begin = int(a)
        stop = min(int(b) + 1, v.size - 1)
        if t[stop] - t[begin] < min_duration_s and k < starts.size - 1:
            continue
        first = int(np.searchsorted(t, t[begin] - lead_s))
        seg = slice(first, stop + 1)
        pieces.append(
            Cycle(
                f"{cycle.name}#{len(pieces)}",
                t[seg] - t[first],
                v[seg].copy(),
                cycle.grade[seg].copy(),
                source=f"{cycle.name} from {t[first]:g} s to {t[stop]:g} s",
            )
        )
        begin = None
    return pieces


def repeat(cycle: Cycle, repeats: int, gap_s: float = 1.0) -> Cycle:
    """The cycle driven ``repeats`` times in a row, each pass starting ``gap_s`` after the last one ends.

    Makes long trips for memory and drift checks (``benchmarks/long_trip.py``).
    """
    if isinstance(repeats, bool) or not isinstance(repeats, int) or repeats < 1:
        raise ValueError(f"repeat: repeats = {repeats!r}, expected an integer >= 1")
    if not (np.isfinite(gap_s) and 0.0 < gap_s <= MAX_GAP_S):
        raise ValueError(f"repeat: gap_s = {gap_s!r}, expected a time in (0, {MAX_GAP_S:g}] s")
    period = cycle.duration_s + gap_s
    t = np.concatenate([cycle.time_s + k * period for k in range(repeats)])
    return Cycle(
        f"{cycle.name}x{repeats}",
        t,
        np.tile(cycle.speed_mps, repeats),
        np.tile(cycle.grade, repeats),
        source=f"{cycle.name} driven {repeats} times, {gap_s:g} s apart",
    )


def is_time_scale(factor: object) -> bool:
    """Whether ``factor`` is a time scale :func:`time_scaled` accepts (a number in :data:`TIME_SCALE_RANGE`)."""
    lo, hi = TIME_SCALE_RANGE
    return isinstance(factor, (int, float)) and not isinstance(factor, bool) and lo <= factor <= hi


def time_scaled(cycle: Cycle, factor: float) -> Cycle:
    """The same speeds reached ``factor`` times sooner: every acceleration times ``factor``.

    Used to train on harder driving than the training cycles hold (``time_scales`` in
    ``configs/ppo``) without touching a test cycle. ``factor`` = 1 returns the cycle itself.
    """
    if not is_time_scale(factor):
        raise ValueError(f"time_scaled: factor = {factor!r}, expected a number in [{TIME_SCALE_RANGE[0]:g}, "
                         f"{TIME_SCALE_RANGE[1]:g}]")  # fmt: skip
    if factor == 1.0:
        return cycle
    return Cycle(  # the speed and grade arrays are read-only, so the new cycle shares them
        f"{cycle.name}/{factor:g}",
        cycle.time_s / factor,
        cycle.speed_mps,
        cycle.grade,
        source=f"{cycle.name} with time compressed {factor:g} times",
    )


def is_speed_scale(factor: object) -> bool:
    """Whether ``factor`` is a speed scale :func:`speed_scaled` accepts (a number in :data:`SPEED_SCALE_RANGE`)."""
    lo, hi = SPEED_SCALE_RANGE
    return isinstance(factor, (int, float)) and not isinstance(factor, bool) and lo <= factor <= hi


def speed_scaled(cycle: Cycle, factor: float) -> Cycle:
    """The same trip in slower traffic: every speed, and so every acceleration, times ``factor``, on the same clock.

    Used to train on crawling, stop-and-go driving that the training cycles hold little of
    (``speed_scales`` in ``configs/ppo``); the stops stay where they are. ``factor`` = 1 returns
    the cycle itself.
    """
    if not is_speed_scale(factor):
        raise ValueError(f"speed_scaled: factor = {factor!r}, expected a number in [{SPEED_SCALE_RANGE[0]:g}, "
                         f"{SPEED_SCALE_RANGE[1]:g}]")  # fmt: skip
    if factor == 1.0:
        return cycle
    return Cycle(
        f"{cycle.name}*{factor:g}",
        cycle.time_s,
        cycle.speed_mps * factor,
        cycle.grade,
        source=f"{cycle.name} with every speed times {factor:g}",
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


def _ftp75() -> Cycle:
    udds = load("udds")
    n = FTP75_BAG3_POINTS
    t = np.concatenate([udds.time_s, udds.time_s[-1] + 1.0 + udds.time_s[:n]])
    v = np.concatenate([udds.speed_mps, udds.speed_mps[:n]])
    g = np.concatenate([udds.grade, udds.grade[:n]])
    return Cycle("ftp75", t, v, g, source="built from udds.csv: UDDS + its first 505 s (bag 3 = bag 1)")
