"""SAE J2951 drive-quality metrics, offline (numpy) and streaming (compiled, per env).

SAE J2951 (*Drive Quality Evaluation for Chassis Dynamometer Testing*) rates
how a driven speed trace ``vd`` compares with its target ``vt``, on 10 Hz
samples smoothed by two passes of a centred 5-point moving average (a 9-tap
triangular filter), speeds of 0.03 m/s and less set to zero:

* distance ``D = sum v dt``; acceleration by central difference;
* inertial work ``IW = sum max(Me a, 0) v dt``, ``Me = 1.015 x test mass``;
* cycle energy ``CE = sum max(F_road(v) + Me a, 0) v dt``, ``F_road = A + B v + C v**2``;
* absolute speed change ``ASC = sum |a| dt``;
* ratings in %: ``ER`` (CE), ``DR`` (distance), ``IWR`` (IW), ``ASCR`` (ASC), each
  ``100 (driven - target) / target``, and ``EER = 100 (1 - (1 + DR/100) / (1 + ER/100))``;
* ``RMSSE``: root-mean-square speed error (reported here in km/h).

The procedure follows the standard as implemented in EPA's REVS/ALPHA model.
Samples before the first and after the last are taken as zero (standard
cycles start and end at rest). The envs sample at their control rate, which
is the standard's 10 Hz at the default ``dt = 0.1 s``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from hmv_gym.physics.numerics import jit

FILTER = np.array([1.0, 2.0, 3.0, 4.0, 5.0, 4.0, 3.0, 2.0, 1.0]) / 25.0
RING = 11  # raw samples kept: the filter's 9 plus the central difference's lead
STOP_M_S = 0.03
EFFECTIVE_MASS_FACTOR = 1.015

J2951_DTYPE = [
    ("j_ring_d", np.float64, (RING,)),
    ("j_ring_t", np.float64, (RING,)),
    ("j_filt_d", np.float64, (3,)),
    ("j_filt_t", np.float64, (3,)),
    ("j_k", np.int64),  # raw samples pushed
    ("j_dd", np.float64),
    ("j_dt", np.float64),
    ("j_iwd", np.float64),
    ("j_iwt", np.float64),
    ("j_ced", np.float64),
    ("j_cet", np.float64),
    ("j_ascd", np.float64),
    ("j_asct", np.float64),
    ("j_sse", np.float64),
    ("j_n", np.int64),  # samples accumulated
]


J2951_TOTALS = ("j_dd", "j_dt", "j_iwd", "j_iwt", "j_ced", "j_cet", "j_ascd", "j_asct", "j_sse", "j_n")
"""The streaming state's totals the ratings are made of (the order :func:`j2951_ratings` takes them in)."""


def j2951_ratings(totals: Sequence[float]) -> dict[str, float]:
    """The ratings from the totals of a streaming or offline state, :data:`J2951_TOTALS` in order."""
    dd, dt_, iwd, iwt, ced, cet, ascd, asct, sse, n = totals

    def pct(d: float, t: float) -> float:
        return 100.0 * (d - t) / t if t > 0.0 else math.nan

    er = pct(ced, cet)
    dr = pct(dd, dt_)
    return {
        "ER": er,
        "DR": dr,
        "EER": 100.0 * (1.0 - (1.0 + dr / 100.0) / (1.0 + er / 100.0)) if cet > 0 and ced > 0 else math.nan,
        "ASCR": pct(ascd, asct),
        "IWR": pct(iwd, iwt),
        "RMSSE_kmh": 3.6 * math.sqrt(sse / n) if n > 0 else math.nan,
    }


def j2951(
    driven_mps: np.ndarray,
    target_mps: np.ndarray,
    dt_s: float,
    coast_a_n: float,
    coast_b_n_s_m: float,
    coast_c_n_s2_m2: float,
    mass_kg: float,
) -> dict[str, float]:
    """The J2951 ratings of a driven trace against its target, both sampled every ``dt_s``."""
    return j2951_ratings(j2951_totals(driven_mps, target_mps, dt_s, coast_a_n, coast_b_n_s_m, coast_c_n_s2_m2, mass_kg))


def j2951_totals(
    driven_mps: np.ndarray,
    target_mps: np.ndarray,
    dt_s: float,
    coast_a_n: float,
    coast_b_n_s_m: float,
    coast_c_n_s2_m2: float,
    mass_kg: float,
) -> tuple[float, ...]:
    """The totals :func:`j2951_ratings` takes (:data:`J2951_TOTALS`, in order) of a driven trace and its target."""
    vd = np.asarray(driven_mps, dtype=np.float64)
    vt = np.asarray(target_mps, dtype=np.float64)
    if vd.shape != vt.shape or vd.ndim != 1:
        raise ValueError(f"j2951: traces of shapes {vd.shape} and {vt.shape}, expected two equal 1-D arrays")
    me = EFFECTIVE_MASS_FACTOR * mass_kg
    out = []
    for v in (vd, vt):
        f = np.convolve(np.concatenate([np.zeros(4), v, np.zeros(4)]), FILTER, mode="valid")
        f = np.where(f <= STOP_M_S, 0.0, f)
        fp = np.concatenate([[0.0], f, [0.0]])
        a = (fp[2:] - fp[:-2]) / (2.0 * dt_s)
        d = f * dt_s
        road = coast_a_n + coast_b_n_s_m * f + coast_c_n_s2_m2 * f**2
        out.append(
            (
                d.sum(),
                np.sum(np.maximum(me * a, 0.0) * d),
                np.sum(np.maximum(road + me * a, 0.0) * d),
                np.sum(np.abs(a)) * dt_s,
                f,
            )
        )
    (dd, iwd, ced, ascd, fd), (dt_, iwt, cet, asct, ft) = out
    return (float(dd), float(dt_), float(iwd), float(iwt), float(ced), float(cet), float(ascd), float(asct),
            float(np.sum((fd - ft) ** 2)), vd.size)  # fmt: skip


@jit
def _filtered(ring: np.ndarray, k: int) -> float:
    """Filtered value at raw index k - 4 from the raw samples k - 8 .. k (ring buffer)."""
    s = 0.0
    for m in range(9):
        j = k - 8 + m
        if j >= 0:
            s += FILTER[m] * ring[j % RING]
    return s if s > STOP_M_S else 0.0


@jit
def _accumulate(ep, dt: float, a_n: float, b_n: float, c_n: float, me: float) -> None:
    """Accumulate the sample at the centre of the three filtered values."""
    fd, ft = ep.j_filt_d[1], ep.j_filt_t[1]
    ad = (ep.j_filt_d[2] - ep.j_filt_d[0]) / (2.0 * dt)
    at = (ep.j_filt_t[2] - ep.j_filt_t[0]) / (2.0 * dt)
    ep.j_dd += fd * dt
    ep.j_dt += ft * dt
    ep.j_iwd += max(me * ad, 0.0) * fd * dt
    ep.j_iwt += max(me * at, 0.0) * ft * dt
    ep.j_ced += max(a_n + b_n * fd + c_n * fd * fd + me * ad, 0.0) * fd * dt
    ep.j_cet += max(a_n + b_n * ft + c_n * ft * ft + me * at, 0.0) * ft * dt
    ep.j_ascd += abs(ad) * dt
    ep.j_asct += abs(at) * dt
    ep.j_sse += (fd - ft) ** 2
    ep.j_n += 1


@jit
def j2951_push(ep, vd: float, vt: float, dt: float, a_n: float, b_n: float, c_n: float, me: float) -> None:
    """Add one raw sample pair to the streaming J2951 state of an episode record ``ep``."""
    k = ep.j_k
    ep.j_ring_d[k % RING] = vd
    ep.j_ring_t[k % RING] = vt
    ep.j_k = k + 1
    ep.j_filt_d[0] = ep.j_filt_d[1]
    ep.j_filt_d[1] = ep.j_filt_d[2]
    ep.j_filt_d[2] = _filtered(ep.j_ring_d, k)  # filtered sample k - 4
    ep.j_filt_t[0] = ep.j_filt_t[1]
    ep.j_filt_t[1] = ep.j_filt_t[2]
    ep.j_filt_t[2] = _filtered(ep.j_ring_t, k)
    if k >= 5:  # the centre, sample k - 5, is a real one
        _accumulate(ep, dt, a_n, b_n, c_n, me)


@jit
def j2951_flush(ep, dt: float, a_n: float, b_n: float, c_n: float, me: float) -> None:
    """Push the trailing zeros that bring every real sample through the filter."""
    real = ep.j_k
    for _ in range(5):
        j2951_push(ep, 0.0, 0.0, dt, a_n, b_n, c_n, me)
    ep.j_k = real  # keep the count of real samples
