"""The compiled helpers' shortcuts give what the plain formulas give, to the last bit."""

from __future__ import annotations

import math

import numba
import numpy as np

from hmv_gym.physics.numerics import borrowed, interp1, interp_in, locate, locate_in, secant_tanh


def test_secant_tanh_is_tanh_over_x_bit_for_bit() -> None:
    rng = np.random.default_rng(5)
    for scale in (0.05, 1.0, 2.0):
        for z in np.concatenate([rng.uniform(-40.0, 40.0, 4000), [19.0, 19.5, 20.0, -20.0, 20.000001, 1.0e-3]]):
            x = float(z) * scale
            assert secant_tanh(x, scale) == math.tanh(x / scale) / x


@numba.njit
def _lookups(table: np.ndarray, i: int, j: int, along_row: bool, n: int, x: float) -> tuple[int, float, float]:
    """Interval, fraction and value on the axis from ``[i, j]``; the values run beside it (next row or column)."""
    k, t = locate_in(table, i, j, along_row, n, x)
    vi, vj = (i + 1, j) if along_row else (i, j + 1)
    return k, t, interp_in(table, i, j, along_row, n, vi, vj, x)


def test_table_lookups_equal_the_lookups_on_the_slice() -> None:
    rng = np.random.default_rng(6)
    for uniform in (True, False):
        axis = np.linspace(0.0, 50.0, 40) if uniform else np.cumsum(rng.uniform(0.1, 3.0, 40))
        values = rng.normal(size=40)
        rows = np.zeros((3, 45))  # the axis along row 1 from column 2, the values below it
        rows[1, 2:42], rows[2, 2:42] = axis, values
        cols = np.ascontiguousarray(rows.T)  # the same down column 1 from row 2, the values beside it
        for x in rng.uniform(axis[0] - 5.0, axis[-1] + 5.0, 500):
            want_k, want_t = locate(axis, x)
            want_v = interp1(axis, values, x)
            assert _lookups(rows, 1, 2, True, 40, x) == (want_k, want_t, want_v)
            assert _lookups(cols, 2, 1, False, 40, x) == (want_k, want_t, want_v)


def test_borrowed_views_read_and_write_the_arrays_they_borrow() -> None:
    """``borrowed`` keeps data, shape and strides (a strided 2-D view, a record array); only the owner goes."""

    @numba.njit
    def scale_column(a: np.ndarray, j: int, factor: float) -> float:
        v = borrowed(a)
        total = 0.0
        for i in range(v.shape[0]):
            v[i, j] *= factor
            total += v[i, j]
        return total

    base = np.arange(24.0).reshape(6, 4)
    view = base[::2, 1:]  # not contiguous: strides (64, 8), offset one element
    expected = view.copy()
    expected[:, 1] *= 3.0
    assert scale_column(view, 1, 3.0) == expected[:, 1].sum()
    assert np.array_equal(view, expected) and base[1, 2] == 6.0  # the rows between are untouched

    @numba.njit
    def bump(records: np.ndarray) -> None:
        r = borrowed(records)
        for i in range(r.shape[0]):
            r[i].x += i

    recs = np.zeros(3, dtype=[("x", np.float64), ("n", np.int64)])
    bump(recs)
    assert recs["x"].tolist() == [0.0, 1.0, 2.0] and recs["n"].tolist() == [0, 0, 0]
