"""The energy-fair score: an agent's fuel against the passive driver driving the same amount less.

Inside the band a car can drive below the trace and need less energy, so raw fuel rewards driving less as
much as a better powertrain controller. The correction here is measured, not assumed: for each cycle the
passive driver is told traces lowered and scaled inside the band (:mod:`hmv_gym.policies.told`, the
*family* :data:`FAMILY`), and its fuel change against the plain passive drive is fitted, through the
origin, as a linear function of how far each drive's SAE J2951 energy economy rating moved from the
passive drive's::

    m = a dEER      (percent of fuel per percent of EER)

The *energy-matched passive* of a result is the passive fuel times ``1 + m`` at the result's own EER
change, clamped at zero: a result that drives more (or ripples, which raises its cycle energy) gets no
credit for it; one that drives less than the family's extreme is extrapolated along the same line
(clamping there would under-credit it, which a policy that drives less could win by), down to
:data:`EXTRAPOLATION` times the family's deepest cut, far outside the band. The fair change is
``fuel / (passive fuel (1 + m)) - 1`` and the fair fuel ``fuel / (1 + m)``.

Why EER alone (docs/protocol.md has the numbers): fitted on EER, the drives-less probes the fit never saw
score within 0.4 % of passive on every protocol cycle; fitted on ER, DR and IWR they come closer, but the
three indices move together along the family, the fit is ill-conditioned (coefficients of +7 and -7 on one
cycle), and a result off the family's line, a small energy deficit with ripple, would be credited many
times what the passive car saves. One slope per cycle cannot be steered that way. The test
(tests/test_fair.py) holds the fit to passive drives it was not fitted on: each must score within ±0.5 %.
"""

from __future__ import annotations

import functools
import json
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from hmv_gym.protocol.gate import feasible

FAMILY: tuple[tuple[float, float], ...] = (
    (0.4, 1.0), (0.8, 1.0), (1.2, 1.0), (1.6, 1.0), (0.0, 0.995), (0.0, 0.99), (0.0, 0.98), (0.8, 0.99),
)  # fmt: skip
"""The family's told traces: (offset km/h, scale); those the band gate fails on a cycle are left out there."""
INDICES = ("EER",)
"""The J2951 index the fuel of the family is fitted on."""
EXTRAPOLATION = 2.0
"""How far below the family's deepest cut (as a multiple of it) the correction still extrapolates."""
FAIR_VERSION = 2
"""Raised with any change of the family, the indices or the clamp (hashed into every row)."""


def _deltas(summary: Mapping[str, Any], base: Mapping[str, Any], indices: Sequence[str] = INDICES) -> np.ndarray:
    return np.array([summary["j2951"][k] - base["j2951"][k] for k in indices], dtype=float)


def fit(base: Mapping[str, Any], members: Sequence[Mapping[str, Any]],
        indices: Sequence[str] = INDICES) -> dict[str, Any]:  # fmt: skip
    """The correction of one cycle from the passive drive ``base`` and the family's drives ``members``.

    Members the band gate fails are left out; a cycle with fewer valid members than indices has no
    correction (``coef`` None: the fair score is then the raw one, and says so).
    """
    valid = [m for m in members if feasible(m)[0]]
    entry: dict[str, Any] = {"version": FAIR_VERSION, "indices": list(indices), "members": len(valid),
                             "base_fuel_l_per_100km": base["fuel_l_per_100km"]}  # fmt: skip
    if len(valid) < len(indices):
        entry.update(coef=None, lower=None)
        return entry
    x = np.array([_deltas(m, base, indices) for m in valid])
    y = np.array([100.0 * (m["fuel_l_per_100km"] / base["fuel_l_per_100km"] - 1.0) for m in valid])
    coef, *_ = np.linalg.lstsq(x, y, rcond=None)
    entry.update(
        coef=coef.tolist(),
        lower=np.minimum(x.min(axis=0), 0.0).tolist(),
        residual_pct=float(np.max(np.abs(x @ coef - y))),
    )  # fmt: skip  (lower: the family's span)
    return entry


def matched_change_pct(summary: Mapping[str, Any], correction: Mapping[str, Any],
                       base: Mapping[str, Any]) -> float:  # fmt: skip
    """``m``: the energy-matched passive's fuel change (%) at the indices of ``summary`` (each clamped at 0)."""
    if correction.get("coef") is None:
        return 0.0
    d = _deltas(summary, base, correction["indices"])
    if not np.all(np.isfinite(d)):
        return 0.0
    d = np.minimum(d, 0.0)
    if correction.get("lower") is not None:
        # Linear below the family, but not without end: past twice its deepest cut (far outside the band, so
        # only an invalid row gets there) the correction stops, so that 1 + m / 100 stays well above zero.
        d = np.maximum(d, EXTRAPOLATION * np.asarray(correction["lower"]))
    return float(np.dot(np.asarray(correction["coef"]), d))


def score(summary: Mapping[str, Any], correction: Mapping[str, Any], base: Mapping[str, Any]) -> dict[str, float]:
    """The fair numbers of one result: fair fuel (L/100 km), fair change against passive (%), and ``m`` (%)."""
    m = matched_change_pct(summary, correction, base)
    fuel = summary["fuel_l_per_100km"]
    fair = fuel / (1.0 + m / 100.0)
    return {"fair_fuel_l_per_100km": fair, "fair_change_pct": 100.0 * (fair / base["fuel_l_per_100km"] - 1.0),
            "matched_change_pct": m}  # fmt: skip


def family_drives(cycles: Sequence[Any], params: Any = None, dt: float = 0.1, episode: Any = None,
                  family: Sequence[tuple[float, float]] = FAMILY) -> dict[str, tuple[Any, list[Any]]]:  # fmt: skip
    """For each cycle (by name), the passive drive and the family's drives: ``{name: (base, members)}``.

    All driven in one batch (:func:`hmv_gym.policies.told.told_drives`); the base is the told trace with
    no offset and scale 1, which is the passive drive itself.
    """
    from hmv_gym import cycles as cycles_mod
    from hmv_gym.policies.told import told_drives

    loaded = [cycles_mod.load(c) for c in cycles]
    variants = [(0.0, 1.0), *family]
    items = [(c, o, s) for c in loaded for o, s in variants]
    out = told_drives(params, [c for c, _, _ in items], [o for _, o, _ in items], [s for _, _, s in items], dt=dt,
                      episode=episode)  # fmt: skip
    k = len(variants)
    return {c.name: (out[n * k], out[n * k + 1 : (n + 1) * k]) for n, c in enumerate(loaded)}


@functools.lru_cache(maxsize=8)
def _corrections(cycles: tuple[str, ...], key: str) -> str:
    params = json.loads(key) if key != "null" else None
    drives = family_drives(list(cycles), params)
    return json.dumps({name: {"base": base, "correction": fit(base, members)}
                       for name, (base, members) in drives.items()}, default=float)  # fmt: skip


def corrections(cycles: Sequence[str], params: Mapping[str, Any] | None = None) -> dict[str, dict[str, Any]]:
    """Each cycle's passive drive and correction (``{name: {"base", "correction"}}``), computed once per process."""
    key = json.dumps(params, sort_keys=True, default=str) if params is not None else "null"
    return json.loads(_corrections(tuple(cycles), key))


TRAINING_INDICES = ("ER", "DR")
"""What training charges (:func:`training_coefficients`): the agents of 0.5.0 were trained on this (ER, DR) line
before the score settled on EER alone; EER is ER - DR to first order, and a step's change of the cycle
energy and of the distance is what the env's streaming totals give (docs/protocol.md)."""


def training_coefficients(cycles: Sequence[Any], params: Any = None, dt: float = 0.1,
                          episode: Any = None) -> list[float]:  # fmt: skip
    """The mean over ``cycles`` (the training cycles) of the (ER, DR) fit of their families (% fuel per %)."""
    drives = family_drives(cycles, params, dt, episode)
    coefs = [f["coef"] for f in (fit(b, m, TRAINING_INDICES) for b, m in drives.values()) if f["coef"] is not None]
    if not coefs:
        raise ValueError("training_coefficients: no cycle has a correction (every family drive failed the band gate)")
    return np.mean(np.array(coefs), axis=0).tolist()
