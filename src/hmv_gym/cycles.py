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
from pathlib import Path

import numpy as np

from hmv_gym import logs
from hmv_gym.synthetic import generate
from hmv_gym.traces import (
    KNOWN_COLUMNS,
    MAX_GAP_S,
    MAX_GRADE,
    MAX_SPEED_KMH,
    SHIPPED_FILES,
    Cycle,
    data_dir,
    read_csv,
    shipped,
    write_csv,
)

__all__ = [
    "KNOWN_COLUMNS", "MAX_GAP_S", "MAX_GRADE", "MAX_SPEED_KMH", "Cycle", "available", "data_dir", "from_log", "load",
    "markov_seed", "micro_trips", "read_csv", "repeat", "speed_scaled", "time_scaled", "write_csv",
]  # fmt: skip

MAX_MARKOV_SEED = 1000  # markov_<N>: the generated evaluation cycles (hmv_gym.synthetic)
TIME_SCALE_RANGE = (0.25, 4.0)  # what time_scaled accepts
SPEED_SCALE_RANGE = (0.1, 1.0)  # what speed_scaled accepts: slower traffic only

_FILES = SHIPPED_FILES
_BUILT = ("ftp75",)
FTP75_BAG3_POINTS = 505


def available() -> list[str]:
    """Names of the built-in cycles."""
    return sorted([*_FILES, *_BUILT])


def markov_seed(name: str) -> int | None:
    """The seed of a generated cycle's name ``markov_<N>`` (``hmv_gym.synthetic``), or None."""
    head, _, tail = name.partition("_")
    if head == "markov" and tail.isdigit() and int(tail) < MAX_MARKOV_SEED and str(int(tail)) == tail:
        return int(tail)
    return None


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
        return shipped(cycle)
    if isinstance(cycle, str) and cycle == "ftp75":
        return _ftp75()
    if isinstance(cycle, str) and (seed := markov_seed(cycle)) is not None:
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


def from_log(path: str | os.PathLike[str], **kwargs: object) -> tuple[list[Cycle], object]:
    """A driving log as cycle(s) at 1 Hz and the report of what changed: :func:`hmv_gym.logs.from_log`."""
    return logs.from_log(path, **kwargs)  # type: ignore[arg-type]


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

    Makes long trips for memory and drift checks (``scripts/long_trip.py``).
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


def _ftp75() -> Cycle:
    udds = shipped("udds")
    n = FTP75_BAG3_POINTS
    t = np.concatenate([udds.time_s, udds.time_s[-1] + 1.0 + udds.time_s[:n]])
    v = np.concatenate([udds.speed_mps, udds.speed_mps[:n]])
    g = np.concatenate([udds.grade, udds.grade[:n]])
    return Cycle("ftp75", t, v, g, source="built from udds.csv: UDDS + its first 505 s (bag 3 = bag 1)")
