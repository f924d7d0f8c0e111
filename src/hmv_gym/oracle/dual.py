"""The oracle under a track's rules: Lagrange prices on the DP's stage cost, tuned until the plan just passes.

A track's rules are sums over the steps of a plan, so they enter a DP as prices (Bertsekas, *Nonlinear
Programming*, ch. 6, Lagrangian relaxation): the fair score's energy term (a plan that drives less energy
per distance than the trace is charged what the passive driver would have saved driving as little, the
slope of :mod:`hmv_gym.protocol.fair`), and for ``regulatory`` the positive inertial work (IWR) and the
squared speed error (RMSSE), each on J2951's terms at the DP's step (:class:`~hmv_gym.oracle.dp.Prices`).

For any prices the DP's optimum, less the prices of the limits, is a lower bound on the least fair
fuel of any plan that keeps the rules (weak duality), on the DP's model and at its step:

    fair(x) >= F(x) (1 - c min(e(x), 0)) >= F(x) - lam e(x)           for 0 <= lam <= c F_band,
    F(x) + mu (IW(x) - IW_lim) + nu (SE(x) - SE_lim) <= F(x)         for x inside the limits,

with ``e`` the energy rating to first order (``ce / ce_t - d / d_t``), ``c`` the cycle's fair slope and
``F_band`` the band's least fuel (the DP without prices; every plan burns at least that). :func:`tune`
raises that bound by bisection on one price at a time (the dual is concave: each price's own constraint
moves one way as it rises) and keeps the best plan that passes, scored as the protocol scores it: its
*plan* value. The gap between the two says how tight the bound is.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from hmv_gym.oracle.dp import OracleResult, Prices, Problem
from hmv_gym.protocol.tracks import Track
from hmv_gym.units import GASOLINE_LHV_J_KG


@dataclass(frozen=True)
class Limits:
    """A track's rules on the DP's terms: the fair slope, the inertial work's range (J), the squared error's cap.

    ``slope``: the fair score's fuel change per unit change of EER (a fraction), None for no energy term;
    ``iw``: (lowest, highest) positive inertial work, None if not gated; ``se``: the highest total of
    squared speed error ((m/s)^2 s), None if not gated.
    """

    slope: float | None
    iw: tuple[float, float] | None
    se: float | None


def limits(p: Problem, track: Track, slope: float | None, iwr_inside_pct: float = 0.0,
           rmsse_inside_kmh: float = 0.0, iwr_shift_pct: float = 0.0) -> Limits:  # fmt: skip
    """``track``'s rules on ``p``'s terms.

    For a replayed plan ``*_inside`` tighten them and ``iwr_shift_pct`` moves the IWR range down by what the
    env measured above the plan (its tracker adds inertial work).
    """
    iw_t = float(p.trace_sums[1])
    iw = None
    if track.iwr_pct is not None:
        lo, hi = (x - iwr_shift_pct for x in track.iwr_pct)
        iw = (iw_t * (1.0 + (lo + iwr_inside_pct) / 100.0), iw_t * (1.0 + (hi - iwr_inside_pct) / 100.0))
    se = None
    if track.rmsse_kmh is not None:
        se = ((track.rmsse_kmh - rmsse_inside_kmh) / 3.6) ** 2 * float(p.times[-1] - p.times[0])
    return Limits(slope, iw, se)


def ratings(p: Problem, speeds: np.ndarray) -> dict[str, float]:
    """A plan's J2951 ratings on the DP's terms (its step, no filter): ER, DR, EER, IWR (%) and RMSSE (km/h)."""
    s, t = p.sums(speeds), p.trace_sums
    er, dr = s[2] / t[2] - 1.0, s[0] / t[0] - 1.0
    rmsse = 3.6 * math.sqrt(s[3] / (p.times[-1] - p.times[0]))
    return {"ER": 100.0 * er, "DR": 100.0 * dr, "EER": 100.0 * (1.0 - (1.0 + dr) / (1.0 + er)),
            "IWR": 100.0 * (s[1] / t[1] - 1.0), "RMSSE_kmh": rmsse}  # fmt: skip


@dataclass
class Candidate:
    """One solve under one set of prices: its plan, the dual bound it gives, and the plan as the track scores it."""

    prices: Prices
    plan: OracleResult
    dual_g: float  # the lower bound these prices give (g of fuel)
    fair_g: float  # the plan's fuel with the fair correction (g)
    passes: bool  # the plan keeps the limits
    ratings: dict[str, float]

    def summary(self) -> dict[str, Any]:
        """The JSON of the candidate (prices, bound, plan's fuel, ratings)."""
        return {"prices": {"energy_kg": self.prices.energy, "inertia_kg_j": self.prices.inertia,
                           "error_kg_m2_s": self.prices.error},
                "dual_g": self.dual_g, "plan_fuel_g": self.plan.bound_fuel_g, "plan_fair_g": self.fair_g,
                "passes": self.passes, "ratings": self.ratings}  # fmt: skip


@dataclass
class Tuned:
    """The prices :func:`tune` found: the best bound, the best plan that passes, every solve."""

    bound: Candidate
    plan: Candidate | None
    tried: list[Candidate] = field(default_factory=list)

    @property
    def gap_pct(self) -> float | None:
        """How far the best passing plan's fair fuel lies above the bound (%)."""
        if self.plan is None:
            return None
        return 100.0 * (self.plan.fair_g / self.bound.dual_g - 1.0)


def evaluate(p: Problem, lim: Limits, prices: Prices, interpolate: bool = True) -> Candidate:
    """Solve ``p`` under ``prices``; the bound they give and the plan, scored under ``lim``."""
    if prices.energy < 0.0 or prices.error < 0.0:
        raise ValueError(f"dual: prices {prices}: the energy and error prices must be >= 0")
    plan, value = p.solve(prices, interpolate)
    r = ratings(p, plan.speed_mps)
    s = p.sums(plan.speed_mps)
    dual = value
    passes = True
    if lim.iw is not None:
        dual -= prices.inertia * (lim.iw[1] if prices.inertia >= 0.0 else lim.iw[0])
        passes &= lim.iw[0] <= s[1] <= lim.iw[1]
    if lim.se is not None:
        dual -= prices.error * lim.se
        passes &= bool(s[3] <= lim.se)
    return Candidate(prices, plan, 1e3 * dual, fair_fuel(plan.bound_fuel_g, r, lim.slope), bool(passes), r)


def fair_fuel(fuel: float, r: dict[str, float], slope: float | None) -> float:
    """A plan's fuel with the fair score's correction at its EER (on the DP's terms): raw if it drives no less."""
    return fuel if slope is None else fuel / (1.0 + slope * min(r["EER"] / 100.0, 0.0))


def tune(
    p: Problem,
    lim: Limits,
    fuel_floor_kg: float,
    *,
    interpolate: bool = True,
    start: Prices | None = None,
    sweeps: int = 2,
    steps: int = 7,
) -> Tuned:
    """Prices that raise the dual bound of ``p`` under ``lim``, one price at a time by bisection.

    ``fuel_floor_kg``: a fuel no plan that keeps the limits burns less than (the band's least fuel, or the
    bound without the energy term), which caps the energy price (see the module). ``start``: the prices
    to begin from.
    """
    tried: dict[tuple[float, float, float], Candidate] = {}
    work = 1.0 / (0.3 * GASOLINE_LHV_J_KG)  # a joule of work at 30 %: the scale of the inertia price
    energy_cap = 0.0 if lim.slope is None else max(lim.slope, 0.0) * fuel_floor_kg
    current = start or p.prices()
    t = p.trace_sums

    def run(pr: Prices) -> Candidate:
        key = (pr.energy, pr.inertia, pr.error)
        if key not in tried:
            tried[key] = evaluate(p, lim, pr, interpolate)
        return tried[key]

    def sums(pr: Prices) -> np.ndarray:
        return p.sums(run(pr).plan.speed_mps)

    def bisect(name: str, lo: float, hi: float, broken: Callable[[np.ndarray], bool], log: bool) -> float:
        """The price in [lo, hi] at which ``broken`` (its constraint, on the plan's sums) turns false."""
        for _ in range(steps):
            mid = math.sqrt(lo * hi) if log and lo > 0.0 else 0.5 * (lo + hi)
            if broken(sums(current._replace(**{name: mid}))):
                lo = mid
            else:
                hi = mid
        return hi

    def drives_less(s: np.ndarray) -> bool:
        return bool(s[0] / t[0] - s[2] / t[2] > 0.0)

    iw_lo, iw_hi = lim.iw if lim.iw is not None else (-math.inf, math.inf)

    def too_much_iw(s: np.ndarray) -> bool:
        return bool(s[1] > iw_hi)

    def too_wide(s: np.ndarray) -> bool:
        return lim.se is not None and bool(s[3] > lim.se)

    for _ in range(sweeps):
        # Energy: while the plan drives less energy per distance than the trace, raise its price (to the cap).
        if energy_cap > 0.0:
            if drives_less(sums(current)):
                current = current._replace(energy=bisect("energy", current.energy, energy_cap, drives_less, False))
            elif current.energy > 0.0:
                current = current._replace(energy=bisect("energy", 0.0, current.energy, drives_less, False))
        if lim.iw is not None:
            iw = sums(current)[1]
            if iw > iw_hi:
                lo = max(current.inertia, 1e-3 * work)
                current = current._replace(inertia=bisect("inertia", lo, max(64.0 * lo, 10.0 * work), too_much_iw,
                                                          True))  # fmt: skip
            elif iw < iw_lo:
                # too little inertial work: lower the price, through zero to a credit if need be
                hi, lo = current.inertia, current.inertia - 2.0 * max(abs(current.inertia), work)
                for _ in range(steps):
                    mid = 0.5 * (lo + hi)
                    if sums(current._replace(inertia=mid))[1] < iw_lo:
                        hi = mid
                    else:
                        lo = mid
                current = current._replace(inertia=lo)
        if lim.se is not None and sums(current)[3] > lim.se:
            scale = fuel_floor_kg / lim.se
            lo = max(current.error, 1e-3 * scale)
            current = current._replace(error=bisect("error", lo, max(64.0 * lo, 10.0 * scale), too_wide, True))
    run(current)
    every = list(tried.values())
    passing = [c for c in every if c.passes]
    return Tuned(max(every, key=lambda c: c.dual_g), min(passing, key=lambda c: c.fair_g) if passing else None, every)


def solve_track(
    p: Problem,
    track: Track,
    slope: float | None,
    band_fuel_kg: float,
    *,
    interpolate: bool = True,
    iwr_inside_pct: float = 0.0,
    rmsse_inside_kmh: float = 0.0,
    iwr_shift_pct: float = 0.0,
    start: Prices | None = None,
    sweeps: int = 2,
    steps: int = 7,
) -> Tuned:
    """The bound and best passing plan of ``p`` under ``track``'s rules and the fair score of ``slope``.

    First the drive-quality rules alone (none on ``eco``): their bound is a fuel no plan that keeps them
    burns less than, and so a floor that lifts the energy price's cap above ``band_fuel_kg`` (the band's
    least fuel); then the fair score's energy term with them. ``*_inside`` tighten the rules for a
    replayed plan; the bound is meant with none.
    """
    lim = limits(p, track, slope, iwr_inside_pct, rmsse_inside_kmh, iwr_shift_pct)
    floor, tried = band_fuel_kg, []
    if lim.iw is not None or lim.se is not None:
        rules = tune(p, Limits(None, lim.iw, lim.se), band_fuel_kg, interpolate=interpolate, start=start,
                     sweeps=sweeps, steps=steps)  # fmt: skip
        floor, start, tried = max(band_fuel_kg, rules.bound.dual_g / 1e3), rules.bound.prices, rules.tried
    tuned = tune(p, lim, floor, interpolate=interpolate, start=start, sweeps=sweeps, steps=steps)
    # Every solve's bound holds for the fair fuel (which is never below the raw fuel); so does every plan's score.
    every = [*(dataclasses.replace(c, fair_g=fair_fuel(c.plan.bound_fuel_g, c.ratings, slope)) for c in tried),
             *tuned.tried]  # fmt: skip
    passing = [c for c in every if c.passes]
    best = min(passing, key=lambda c: c.fair_g) if passing else None
    return Tuned(max(every, key=lambda c: c.dual_g), best, every)
