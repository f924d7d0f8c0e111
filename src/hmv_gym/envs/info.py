"""The per-step ``info`` dict, cheap to build: scalars from one compiled gather, books on demand.

``info`` keeps the Gymnasium contract (a plain ``dict`` with the keys the env
docstring lists). Its scalars come from one compiled call that gathers them
into a float array; its two large entries, the 22-term energy book of the
step (``info["energy"]``) and the reward parts (``info["reward_parts"]``), are
:class:`RecordMapping` objects: read-only mappings over a copy of the values,
turned into a dict only when first read.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from typing import Any

import numpy as np
from numba import literal_unroll

from hmv_gym.envs.spec import REWARD_PARTS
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


class RecordMapping(Mapping[str, float]):
    """A read-only mapping ``name -> float`` over a 1-D array of values, built when first read."""

    __slots__ = ("_names", "_values", "_dict")

    def __init__(self, names: tuple[str, ...], values: np.ndarray) -> None:
        """``values``: one float per name (the mapping keeps this array; pass a copy)."""
        self._names = names
        self._values = values
        self._dict: dict[str, float] | None = None

    def _items(self) -> dict[str, float]:
        if self._dict is None:
            self._dict = dict(zip(self._names, self._values.tolist(), strict=True))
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
def _gather(rows: np.ndarray, episodes: np.ndarray, i: int, r_over_i: float, out: np.ndarray) -> bool:
    """Write env ``i``'s scalars (SCALARS order), its step book and its reward parts into ``out``; returns stalled."""
    r = rows[i]
    ep = episodes[i]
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
    return s.stalled


def step_info(rows: np.ndarray, episodes: np.ndarray, i: int, r_over_i: float) -> dict[str, Any]:
    """The ``info`` of env ``i``'s last step from the physics rows and the episode records."""
    values = np.empty(_N_SCALARS + _N_BOOK + _N_PARTS)
    stalled = _gather(rows, episodes, i, r_over_i, values)
    info = dict(zip(SCALARS, values[:_N_SCALARS].tolist(), strict=True))
    info["energy"] = RecordMapping(BOOK_NAMES, values[_N_SCALARS : _N_SCALARS + _N_BOOK])
    info["stalled"] = bool(stalled)
    info["reward_parts"] = RecordMapping(REWARD_PARTS, values[_N_SCALARS + _N_BOOK :])
    return info
