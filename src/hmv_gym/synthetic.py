"""Synthetic drive cycles from a Markov chain of speed and acceleration, with random road grades.

Training on two regulatory cycles teaches an agent those two cycles. To train on driving it has not
memorised without touching a test cycle, new traces are drawn from a Markov chain fitted on the
training cycles, the method of Lee and Filipi (Int. J. Vehicle Design 57, 2011) and of Dabčević et
al. (Energies 15(11) 4108, 2022): the state is the speed and the last second's acceleration, each
on a grid; the chain's transitions are the accelerations observed next from each state. Here the
next acceleration is drawn from the *observed values* of its state (not a bin centre), so the
traces keep the training cycles' acceleration levels; a state the data never visited borrows the
transitions of the nearest one that it did.

A synthetic cycle is a run of micro-trips (rest to rest), each followed by a stop whose length is
drawn from the training cycles' stops, until it lasts at least ``duration_s``. The road grade, when
asked for, is piecewise linear over distance: a new grade every 200 to 800 m, uniform in
+-``max_grade`` (default :data:`TRAIN_MAX_GRADE`, 3 %: the long grades of ordinary roads, below
the 4-6 % AASHTO allows on freeways in rolling terrain).

Two disjoint families of seeds:

* ``markov_<N>`` with ``0 <= N <`` :data:`~hmv_gym.cycles.MAX_MARKOV_SEED` (1000) is a built-in cycle
  name (:func:`hmv_gym.cycles.load`): seed ``N``, 1800 s, grades up to 3 %. The leaderboard
  evaluates on :data:`EVAL_CYCLES`, which no agent trains on.
* training draws seeds from :data:`TRAIN_SEED_BASE` on (:func:`training_set`), so it cannot meet an
  evaluation cycle.

>>> from hmv_gym import cycles
>>> c = cycles.load("markov_1")
>>> c.duration_s >= 1800.0, c.max_speed_kmh < 140.0
(True, True)
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from hmv_gym.traces import Cycle, shipped

SPEED_STEP_M_S = 1.0  # speed grid of the chain's state (3.6 km/h)
ACCEL_STEP_M_S2 = 0.1  # acceleration grid of the chain's state
FIT_CYCLES = ("wltc_3b", "udds")  # the training cycles (hmv_gym.protocol.cycle_sets.TRAIN_CYCLES)
TRAIN_MAX_GRADE = 0.03
GRADE_SEGMENT_M = (200.0, 800.0)
EVAL_DURATION_S = 1800.0
EVAL_CYCLES = tuple(f"markov_{n}" for n in range(1, 6))
"""The generated cycles the leaderboard evaluates on (seeds 1-5); no agent trains on them."""
TRAIN_SEED_BASE = 1_000_000


@dataclass(frozen=True)
class MarkovChain:
    """Transitions ``(speed bin, acceleration bin) -> observed next accelerations`` and the stop lengths."""

    keys: np.ndarray  # (states, 2) int: speed bin, acceleration bin
    starts: np.ndarray  # (states + 1,) offsets into ``nexts``
    nexts: np.ndarray  # the observed next accelerations (m/s^2 over 1 s), grouped by state
    stops_s: np.ndarray  # lengths of the stops between micro-trips (s)
    fitted_on: tuple[str, ...]

    def next_accel(self, v: float, a: float, rng: np.random.Generator) -> float:
        """Draw the next second's acceleration from state ``(v, a)`` (or from the nearest visited state)."""
        vi, ai = _state(v, a)
        d = np.abs(self.keys[:, 0] - vi) * (SPEED_STEP_M_S / ACCEL_STEP_M_S2) ** 0.5 + np.abs(self.keys[:, 1] - ai)
        k = int(np.argmin(d))
        lo, hi = int(self.starts[k]), int(self.starts[k + 1])
        return float(self.nexts[rng.integers(lo, hi)])


def _state(v: float, a: float) -> tuple[int, int]:
    return int(round(v / SPEED_STEP_M_S)), int(round(a / ACCEL_STEP_M_S2))


def fit(cycles: Sequence[Cycle | str]) -> MarkovChain:
    """Fit the chain on 1 Hz cycles: the transitions while moving, and the stops between micro-trips.

    Each cycle is a :class:`~hmv_gym.traces.Cycle` or the name of a shipped trace.
    """
    table: dict[tuple[int, int], list[float]] = {}
    stops: list[float] = []
    names = []
    for c in cycles:
        c = c if isinstance(c, Cycle) else shipped(c)
        names.append(c.name)
        if not np.allclose(np.diff(c.time_s), 1.0):
            raise ValueError(f"synthetic.fit: cycle {c.name!r} is not sampled at 1 Hz")
        v = c.speed_mps
        a = np.diff(v)  # a[k]: from second k to k + 1
        for k in range(1, v.size - 1):
            if v[k] > 0.0 or v[k + 1] > 0.0:  # standing still is a stop, drawn separately
                prev = a[k - 1] if v[k] > 0.0 else 0.0
                table.setdefault(_state(v[k], prev), []).append(float(a[k]))
        change = np.flatnonzero(np.diff((v <= 0.0).astype(np.int8)))  # k: the state differs from k to k + 1
        for s, e in zip(change[:-1], change[1:], strict=True):
            if v[s] > 0.0 and v[s + 1] <= 0.0:  # a stop from s + 1 to e, between two moving stretches
                stops.append(float(e - s))
    keys = sorted(table)
    counts = [len(table[k]) for k in keys]
    return MarkovChain(
        keys=np.array(keys, dtype=np.int64),
        starts=np.concatenate([[0], np.cumsum(counts)]).astype(np.int64),
        nexts=np.array([x for k in keys for x in table[k]]),
        stops_s=np.array(stops),
        fitted_on=tuple(names),
    )


@lru_cache(maxsize=1)
def default_chain() -> MarkovChain:
    """The chain fitted on the training cycles (:data:`FIT_CYCLES`)."""
    return fit(FIT_CYCLES)


def _micro_trip(chain: MarkovChain, rng: np.random.Generator, v_max: float) -> list[float]:
    """Speeds (1 Hz) of one micro-trip, from rest (exclusive) to rest (inclusive)."""
    v, a, out = 0.0, 0.0, []
    for _ in range(3600):
        a = chain.next_accel(v, a, rng)
        v_new = min(v + a, v_max)
        if v_new <= 0.0 or (v_new < 0.3 and a < 0.0):
            out.append(0.0)
            return out
        a, v = v_new - v, v_new
        out.append(v)
    while v > 0.0:  # an hour without a stop: brake to rest at 1 m/s^2
        v = max(v - 1.0, 0.0)
        out.append(v)
    return out


def generate(
    seed: int,
    duration_s: float = EVAL_DURATION_S,
    max_grade: float = TRAIN_MAX_GRADE,
    chain: MarkovChain | None = None,
    name: str | None = None,
) -> Cycle:
    """A synthetic cycle of at least ``duration_s`` (rest at both ends), reproducible from ``seed``."""
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"synthetic.generate: seed = {seed!r}, expected an integer >= 0")
    if not (np.isfinite(duration_s) and 10.0 <= duration_s <= 86400.0):
        raise ValueError(f"synthetic.generate: duration_s = {duration_s!r}, expected 10 to 86400 s")
    if not (np.isfinite(max_grade) and 0.0 <= max_grade <= 0.15):
        raise ValueError(f"synthetic.generate: max_grade = {max_grade!r}, expected 0 to 0.15 (rise over run)")
    chain = chain or default_chain()
    rng = np.random.default_rng(int(seed))
    v_max = float(chain.keys[:, 0].max() * SPEED_STEP_M_S)
    speeds = [0.0] * int(rng.integers(5, 15))
    while len(speeds) < duration_s:
        speeds += _micro_trip(chain, rng, v_max)
        speeds += [0.0] * int(chain.stops_s[rng.integers(0, chain.stops_s.size)])
    v = np.array(speeds)
    t = np.arange(v.size, dtype=float)
    grade = np.zeros_like(v)
    if max_grade > 0.0:
        x = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]))])  # distance (m), trapezoidal
        knots = [0.0]
        while knots[-1] < x[-1]:
            knots.append(knots[-1] + rng.uniform(*GRADE_SEGMENT_M))
        grade = np.interp(x, knots, rng.uniform(-max_grade, max_grade, size=len(knots)))
    return Cycle(
        name or f"markov_{seed}",
        t,
        v,
        grade,
        source=f"hmv_gym.synthetic: Markov chain fitted on {', '.join(chain.fitted_on)}, seed {seed}, "
        f"grades up to {max_grade:g}",
    )


def training_set(count: int, seed: int, duration_s: float = 600.0, max_grade: float = TRAIN_MAX_GRADE) -> list[Cycle]:
    """``count`` synthetic training cycles for training seed ``seed``, none of them an evaluation cycle."""
    if isinstance(count, bool) or not isinstance(count, int) or not 0 <= count <= 10_000:
        raise ValueError(f"synthetic.training_set: count = {count!r}, expected an integer in [0, 10000]")
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise ValueError(f"synthetic.training_set: seed = {seed!r}, expected an integer >= 0")
    base = TRAIN_SEED_BASE + 10_000 * int(seed)
    return [generate(base + i, duration_s, max_grade, name=f"markov_train_{base + i}") for i in range(count)]


__all__ = ["MarkovChain", "fit", "default_chain", "generate", "training_set", "EVAL_CYCLES"]
