"""The per-step ``info`` dict, cheap to build: its values written by the compiled step, books on demand.

``info`` keeps the Gymnasium contract (a plain ``dict`` with the keys the env
docstring lists). The compiled episode step writes every value of it into a
row of floats (:func:`gather`, layout ``INFO_WIDTH``), so building the dict
costs no second compiled call; its two large entries, the 22-term energy book
of the step (``info["energy"]``) and the reward parts
(``info["reward_parts"]``), are :class:`RecordMapping` objects: read-only
mappings over the row's values, turned into a dict only when first read.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from typing import Any

import numpy as np
from numba import literal_unroll

from hmv_gym.envs.rules import REWARD_PARTS
from hmv_gym.physics.base import Kernel
from hmv_gym.physics.energy import BOOK_NAMES
from hmv_gym.physics.numerics import jit
from hmv_gym.units import ZERO_CELSIUS_K

SCALARS = (
    "fuel_g", "speed_mps", "ref_speed_mps", "engine_speed_rad_s", "carrier_speed_rad_s", "output_speed_rad_s",
    "p1_pa", "p2_pa", "oil_temp_c", "throttle", "valve", "brake_n", "engine_torque_nm",
)  # fmt: skip
_N_SCALARS = len(SCALARS)
_N_BOOK = len(BOOK_NAMES)
_N_PARTS = len(REWARD_PARTS)
STALLED_AT, REWARD_AT, TERMINATED_AT = (_N_SCALARS + _N_BOOK + _N_PARTS + k for k in range(3))
INFO_WIDTH = TERMINATED_AT + 1
"""Floats per env in the info rows: the scalars, the step's book, the reward parts, the stall flag, and
the step's reward and episode end (which the single env returns beside ``info``)."""


class RecordMapping(Mapping[str, float]):
    """A read-only mapping ``name -> float`` over ``values[start:start + len(names)]``, built when first read."""

    __slots__ = ("_names", "_values", "_start", "_dict")

    def __init__(self, names: tuple[str, ...], values: list[float], start: int = 0) -> None:
        """``values``: a list the mapping keeps (do not change it afterwards); its slice from ``start`` is read."""
        self._names = names
        self._values = values
        self._start = start
        self._dict: dict[str, float] | None = None

    def _items(self) -> dict[str, float]:
        if self._dict is None:
            self._dict = dict(zip(self._names, self._values[self._start : self._start + len(self._names)], strict=True))
        return self._dict

    def __getitem__(self, key: str) -> float:
        return self._items()[key]

    def __iter__(self) -> Iterator[str]:
        return iter(self._names)

    def __len__(self) -> int:
        return len(self._names)

    def __repr__(self) -> str:
        return repr(self._items())

    def __reduce__(self) -> tuple[Any, ...]:  # pickles as the plain dict it stands for
        return (dict, (self._items(),))


@jit
def gather(r: Kernel, ep: Kernel, r_over_i: float, out: np.ndarray) -> None:
    """Write the ``info`` values of a physics row ``r`` and its episode record ``ep`` into the row ``out``.

    Layout: SCALARS, the step's book (BOOK_NAMES), the reward parts (REWARD_PARTS), then at
    ``STALLED_AT``, ``REWARD_AT`` and ``TERMINATED_AT`` the stall flag, the reward and the episode end.
    """
    s = r.state
    out[0] = r.book.fuel_kg * 1.0e3
    out[1] = s.w8 * r_over_i
    out[2] = ep.ref_mps
    out[3] = s.w1
    out[4] = s.wc
    out[5] = s.w8
    out[6] = s.p1
    out[7] = s.p2
    out[8] = s.oil_temp_k - ZERO_CELSIUS_K
    out[9] = ep.last_throttle
    out[10] = s.valve
    out[11] = ep.brake_n
    out[12] = r.out.engine_torque_nm
    k = _N_SCALARS
    for name in literal_unroll(BOOK_NAMES):
        out[k] = r.book[name]
        k += 1
    for m in range(_N_PARTS):
        out[k + m] = ep.parts[m]
    out[STALLED_AT] = 1.0 if s.stalled else 0.0
    out[REWARD_AT] = ep.reward
    out[TERMINATED_AT] = 1.0 if ep.terminated else 0.0


def info_from_values(v: list[float]) -> dict[str, Any]:
    """The ``info`` dict of one env's step from its info row as a list (see :func:`gather`).

    Written out as one dict display, in SCALARS order (``test_info_keys_follow_the_layout``): it
    builds in half the time of ``dict(zip(SCALARS, v))``, and the single env builds one every step.
    """
    return {
        "fuel_g": v[0],
        "speed_mps": v[1],
        "ref_speed_mps": v[2],
        "engine_speed_rad_s": v[3],
        "carrier_speed_rad_s": v[4],
        "output_speed_rad_s": v[5],
        "p1_pa": v[6],
        "p2_pa": v[7],
        "oil_temp_c": v[8],
        "throttle": v[9],
        "valve": v[10],
        "brake_n": v[11],
        "engine_torque_nm": v[12],
        "energy": RecordMapping(BOOK_NAMES, v, _N_SCALARS),
        "stalled": v[STALLED_AT] > 0.0,
        "reward_parts": RecordMapping(REWARD_PARTS, v, _N_SCALARS + _N_BOOK),
    }
