"""The cycle table the compiled episode reads: every cycle of a batch in one array, and its lookups.

``table`` (points, 4) holds each cycle's time, speed, grade and the band penalty a car standing
still collects from each point to the end; ``index`` (cycles, 2) each cycle's first row and row
count (:func:`cycle_table`). The lookups interpolate linearly and hold at the ends.
"""

from __future__ import annotations

import numpy as np

from hmv_gym.physics.numerics import interp_in, jit, jit_inline


def cycle_table(cycles: list, rest: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """The kernels' cycle table: ``table`` (points, 4) [time, speed, grade, rest] and ``index`` (cycles, 2).

    ``rest[c]`` is the band penalty a car standing still collects from each point of cycle ``c``
    to its end.
    """
    table = np.concatenate(
        [np.stack([c.time_s, c.speed_mps, c.grade, r], axis=1) for c, r in zip(cycles, rest, strict=True)]
    )
    lengths = np.array([c.time_s.size for c in cycles], dtype=np.int64)
    offsets = np.concatenate([[0], np.cumsum(lengths)[:-1]]).astype(np.int64)
    return np.ascontiguousarray(table), np.ascontiguousarray(np.stack([offsets, lengths], axis=1))


@jit
def trace_at(table: np.ndarray, index: np.ndarray, c: int, col: int, t: float) -> float:
    """Column ``col`` of cycle ``c`` at time ``t`` (linear, held at the ends)."""
    off, n = index[c, 0], index[c, 1]
    return interp_in(table, off, 0, False, n, off, col, t)


@jit
def cycle_duration(table: np.ndarray, index: np.ndarray, c: int) -> float:
    """Time from the first to the last point of cycle ``c``."""
    off, n = index[c, 0], index[c, 1]
    return table[off + n - 1, 0] - table[off, 0]


@jit_inline
def trace_seek(table: np.ndarray, off: int, n: int, t: float, k: int) -> int:
    """The interval ``k`` of a cycle's time column with ``time[k] < t <= time[k + 1]``, searched from ``k``.

    For ``t`` strictly after the cycle's first point and at most its last: the one interval
    :func:`~hmv_gym.physics.numerics.locate_in` finds, so values interpolated in it are
    bit-identical. A drive moves forward a fraction of a point per step, so a search from the
    last step's interval takes a comparison or two.
    """
    k = min(max(k, 0), n - 2)
    while k > 0 and t <= table[off + k, 0]:
        k -= 1
    while t > table[off + k + 1, 0]:
        k += 1
    return k


@jit_inline
def trace_near(table: np.ndarray, index: np.ndarray, c: int, col: int, t: float, k: int) -> tuple[float, int]:
    """:func:`trace_at` (bit-identical) searched from the interval ``k``; returns the value and ``t``'s interval."""
    off, n = index[c, 0], index[c, 1]
    if t <= table[off, 0]:
        return table[off, col], 0
    if t >= table[off + n - 1, 0]:
        return table[off + n - 1, col], n - 2
    k = trace_seek(table, off, n, t, k)
    lo = table[off + k, 0]
    f = (t - lo) / (table[off + k + 1, 0] - lo)
    v = table[off + k, col]
    return v + f * (table[off + k + 1, col] - v), k


@jit
def trace_range(
    table: np.ndarray, index: np.ndarray, c: int, t0: float, t1: float, k: int = 0
) -> tuple[float, float]:  # fmt: skip
    """Lowest and highest trace speed of cycle ``c`` over the time window [t0, t1] (lookups from interval ``k``)."""
    a, k0 = trace_near(table, index, c, 1, t0, k)
    b, _ = trace_near(table, index, c, 1, t1, k0)
    lo = min(a, b)
    hi = max(a, b)
    off, n = index[c, 0], index[c, 1]
    if t0 <= table[off, 0]:
        j = 0
    elif t0 > table[off + n - 1, 0]:
        j = n
    else:
        j = k0 + 1  # the first point at or after t0: trace_near's interval of t0 ends there
    while j < n and table[off + j, 0] <= t1:
        lo = min(lo, table[off + j, 1])
        hi = max(hi, table[off + j, 1])
        j += 1
    return lo, hi
