"""Small compiled numerical helpers shared by the subsystem modules.

All functions here are scalar and ``numba.njit``-compiled; the coupled step in
:mod:`hmv_gym.physics.powertrain` calls them once per env and substep.
"""

from __future__ import annotations

import hashlib
import math
import os
import shutil
from collections.abc import Callable
from pathlib import Path
from typing import Any, cast

import numba
import numpy as np
from numba.core import caching, cgutils
from numba.extending import intrinsic

PACKAGE_DIR = Path(__file__).resolve().parents[1]


def _source_hash() -> str:
    """A hash of every Python file of the package: the compiled code may inline any of them."""
    digest = hashlib.sha256()
    for path in sorted(PACKAGE_DIR.rglob("*.py")):
        digest.update(str(path.relative_to(PACKAGE_DIR)).encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


def cache_base() -> Path:
    """The package's cache folder: ``HMV_GYM_CACHE_DIR``, else ``$XDG_CACHE_HOME/hmv_gym`` or ``~/.cache/hmv_gym``."""
    base = os.environ.get("HMV_GYM_CACHE_DIR") or os.path.join(
        os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache"), "hmv_gym"
    )
    return Path(base)


def _cache_root() -> Path:
    """Where this version of the sources keeps its compiled kernels; older versions' folders are pruned."""
    base = cache_base()
    root = base / f"numba-{_source_hash()}"
    if not root.exists():
        older = sorted(base.glob("numba-*"), key=lambda p: p.stat().st_mtime) if base.exists() else []
        for stale in older[:-3]:
            shutil.rmtree(stale, ignore_errors=True)
    return root


class _SourceHashedLocator(caching.UserProvidedCacheLocator):
    """Numba's disk cache for this package's kernels, in a folder keyed by the hash of all its sources.

    Numba keys a cached kernel on its own file's time stamp only, so after an edit to a function
    it inlines from another file (``geared.py`` into ``envs/kernel.py``) it would load the stale
    build. Keyed by every source, any edit recompiles.
    """

    def __init__(self, py_func: object, py_file: str) -> None:
        self._py_file = py_file
        self._lineno = py_func.__code__.co_firstlineno  # type: ignore[attr-defined]
        self._cache_path = str(CACHE_ROOT / self.get_suitable_cache_subpath(py_file))

    @classmethod
    def from_function(cls, py_func: object, py_file: str) -> _SourceHashedLocator | None:
        """This locator for the package's own files; others keep numba's."""
        if not Path(py_file).resolve().is_relative_to(PACKAGE_DIR):
            return None
        return super(caching.UserProvidedCacheLocator, cls).from_function(py_func, py_file)


CACHE_ROOT = _cache_root()
if _SourceHashedLocator not in caching.CacheImpl._locator_classes:
    caching.CacheImpl._locator_classes.insert(0, _SourceHashedLocator)

jit = numba.njit(cache=True, nogil=True)
jit_parallel = numba.njit(cache=True, nogil=True, parallel=True)
"""The same kernel body compiled to run its ``prange`` loop over the envs on every core."""
jit_inline = numba.njit(cache=True, nogil=True, inline="always")
"""A small helper compiled into each caller: only the table lookups below, where it pays.

Inlined by numba, not left to LLVM, they make the serial episode step 13 % faster (300 against
344 ns per env-substep); inlining the solve, the engine laws and the trace lookups as well gained
another 8 % and doubled the first run's compile time (38 s against 18 s), so they are not.
"""


@intrinsic
def _borrowed(typingctx: Any, arr: Any) -> tuple[Any, Any]:
    """``arr`` without its reference count: the same data, shape and strides, no owner.

    Numba counts references to every array it passes to a compiled function that is not
    inlined: an atomic increment on entry and a decrement on exit, about 40 a control step in
    the episode's pieces, which took a fifth of the serial step's time (20 % of the samples at
    819eb6b, benchmarks/profile_kernels.py --serial). A kernel hands its helpers borrowed views
    of the arrays it was called with: the counts then fall on no owner and cost a test. Only
    for arrays that outlive the call (the kernel's own arguments); a borrowed view must not be
    returned or stored.
    """

    def codegen(context: Any, builder: Any, sig: Any, args: Any) -> Any:
        view = cgutils.create_struct_proxy(sig.return_type)(context, builder, value=args[0])
        view.meminfo = cgutils.get_null_value(view.meminfo.type)
        view.parent = cgutils.get_null_value(view.parent.type)
        return view._getvalue()

    return arr(arr), codegen


borrowed = cast(Callable[[np.ndarray], np.ndarray], _borrowed)
"""See :func:`_borrowed` (typed for the checkers; the same object)."""

PARALLEL_MIN_ENVS = 256
"""Batches this large use the parallel kernels; smaller ones the serial (thread start-up costs ~10 us)."""


@jit
def secant_tanh(x: float, scale: float) -> float:
    """tanh(x / scale) / x, continued to 1 / scale at x = 0 (always > 0).

    A smoothed sign law ``F = F0 * tanh(x / scale)`` is written in the implicit
    step as the lagged coefficient ``F0 * secant_tanh(x_last, scale)`` times
    the new ``x``: the force then always opposes the new motion, so the loss
    ``coefficient * x**2`` it books is never negative.
    """
    z = x / scale
    if abs(z) < 1.0e-4:
        return (1.0 - z * z / 3.0) / scale
    if abs(z) >= 20.0:  # tanh(z) is +-1.0 to the last bit from |z| = 19.06 on: the same result, no libm call
        return 1.0 / abs(x)
    return math.tanh(z) / x


@jit
def locate(axis: np.ndarray, x: float) -> tuple[int, float]:
    """Interval ``j`` with ``axis[j] < x <= axis[j + 1]`` and the fraction of ``x`` in it, clamped at the ends.

    The first guess is where ``x`` would sit on a uniform grid; a short walk corrects it, so a
    uniform axis (the generated engine maps, 1 Hz cycles) costs no search, and any increasing
    axis gives the same interval as ``np.searchsorted(axis, x) - 1``.
    """
    n = axis.shape[0]
    if x <= axis[0]:
        return 0, 0.0
    if x >= axis[n - 1]:
        return n - 2, 1.0
    j = int((x - axis[0]) / (axis[n - 1] - axis[0]) * (n - 1))
    j = min(max(j, 0), n - 2)
    while j > 0 and x <= axis[j]:
        j -= 1
    while x > axis[j + 1]:
        j += 1
    return j, (x - axis[j]) / (axis[j + 1] - axis[j])


@jit_inline
def _at(table: np.ndarray, i: int, j: int, k: int, along_row: bool) -> float:
    """Element ``k`` of the line of ``table`` that starts at ``[i, j]``: along row ``i`` or down column ``j``."""
    return table[i, j + k] if along_row else table[i + k, j]


@jit_inline
def locate_in(table: np.ndarray, i: int, j: int, along_row: bool, n: int, x: float) -> tuple[int, float]:
    """:func:`locate` on the ``n`` axis points of ``table`` from ``[i, j]`` along row ``i`` or down column ``j``.

    The same interval and fraction as ``locate`` on the slice, without making the slice: a view
    made in the substep costs two atomic reference-count updates on the table, which the cores
    contend for (docs/performance.md). The index ``k`` returned counts from ``[i, j]``.
    """
    x0 = _at(table, i, j, 0, along_row)
    xn = _at(table, i, j, n - 1, along_row)
    if x <= x0:
        return 0, 0.0
    if x >= xn:
        return n - 2, 1.0
    k = int((x - x0) / (xn - x0) * (n - 1))
    k = min(max(k, 0), n - 2)
    while k > 0 and x <= _at(table, i, j, k, along_row):
        k -= 1
    while x > _at(table, i, j, k + 1, along_row):
        k += 1
    lo = _at(table, i, j, k, along_row)
    return k, (x - lo) / (_at(table, i, j, k + 1, along_row) - lo)


@jit_inline
def interp_in(table: np.ndarray, i: int, j: int, along_row: bool, n: int, vi: int, vj: int, x: float) -> float:
    """:func:`interp1` on lines of ``table``: the axis as :func:`locate_in` takes it, the values from ``[vi, vj]``."""
    if x <= _at(table, i, j, 0, along_row):
        return _at(table, vi, vj, 0, along_row)
    if x >= _at(table, i, j, n - 1, along_row):
        return _at(table, vi, vj, n - 1, along_row)
    k, t = locate_in(table, i, j, along_row, n, x)
    lo = _at(table, vi, vj, k, along_row)
    return lo + t * (_at(table, vi, vj, k + 1, along_row) - lo)


@jit_inline
def interp_grid(table: np.ndarray, nx: int, ny: int, x: float, y: float) -> float:
    """:func:`interp2` on a bordered table: x axis ``table[1:nx + 1, 0]``, y axis ``table[0, 1:ny + 1]``.

    The grid is the block the two axes border, ``table[1:nx + 1, 1:ny + 1]``.
    """
    i, tx = locate_in(table, 1, 0, False, nx, x)
    j, ty = locate_in(table, 0, 1, True, ny, y)
    g00 = table[i + 1, j + 1]
    g01 = table[i + 1, j + 2]
    g10 = table[i + 2, j + 1]
    g11 = table[i + 2, j + 2]
    return (1.0 - tx) * ((1.0 - ty) * g00 + ty * g01) + tx * ((1.0 - ty) * g10 + ty * g11)


@jit
def interp1(axis: np.ndarray, values: np.ndarray, x: float) -> float:
    """Piecewise-linear interpolation on an increasing axis, clamped at the ends."""
    n = axis.shape[0]
    if x <= axis[0]:
        return values[0]
    if x >= axis[n - 1]:
        return values[n - 1]
    j, t = locate(axis, x)
    return values[j] + t * (values[j + 1] - values[j])


@jit
def interp2(x_axis: np.ndarray, y_axis: np.ndarray, grid: np.ndarray, x: float, y: float) -> float:
    """Bilinear interpolation of ``grid[x, y]``, clamped at the edges of the axes."""
    i, tx = locate(x_axis, x)
    j, ty = locate(y_axis, y)
    g00 = grid[i, j]
    g01 = grid[i, j + 1]
    g10 = grid[i + 1, j]
    g11 = grid[i + 1, j + 1]
    return (1.0 - tx) * ((1.0 - ty) * g00 + ty * g01) + tx * ((1.0 - ty) * g10 + ty * g11)


@jit
def interp2_many(x_axis: np.ndarray, y_axis: np.ndarray, grid: np.ndarray, xs: np.ndarray, ys: np.ndarray,
                 out: np.ndarray) -> None:  # fmt: skip
    """:func:`interp2` at every point ``(xs[k], ys[k])`` of two flat arrays, into ``out[k]``: one compiled call."""
    for k in range(xs.shape[0]):
        out[k] = interp2(x_axis, y_axis, grid, xs[k], ys[k])


@jit
def lag_factor(h: float, tau: float) -> float:
    """Exact discrete gain of a first-order lag over a step ``h``: 1 - exp(-h / tau)."""
    if tau <= 0.0:
        return 1.0
    return 1.0 - math.exp(-h / tau)
