"""The per-step ``info`` dict, cheap to build: scalars from one copy of the env's records, books on demand.

``info`` keeps the Gymnasium contract (a plain ``dict`` with the keys the env
docstring lists). Its two large entries, the 22-term energy book of the step
(``info["energy"]``) and the reward parts (``info["reward_parts"]``), are
:class:`RecordMapping` objects: read-only mappings over a copy of the
record, turned into a dict only when first read.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from typing import Any

import numpy as np

from hmv_gym.envs.spec import REWARD_PARTS
from hmv_gym.physics.energy import BOOK_NAMES
from hmv_gym.physics.powertrain import STATE_DTYPE
from hmv_gym.units import ZERO_CELSIUS_K

_STATE = {name: k for k, name in enumerate(STATE_DTYPE.names or ())}


class RecordMapping(Mapping[str, float]):
    """A read-only mapping ``name -> float`` over the values of one record (or array), built when first read."""

    __slots__ = ("_names", "_values", "_dict")

    def __init__(self, names: tuple[str, ...], values: Any) -> None:
        """``values``: a copied record or 1-D array with one value per name."""
        self._names = names
        self._values = values
        self._dict: dict[str, float] | None = None

    def _items(self) -> dict[str, float]:
        if self._dict is None:
            values = self._values.tolist()
            self._dict = dict(zip(self._names, values if isinstance(values, (list, tuple)) else [values], strict=True))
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


def step_info(row: np.void, ep: np.void, r_over_i: float) -> dict[str, Any]:
    """The ``info`` of one env's last step from its physics row and episode record (both copies)."""
    s = row["state"].tolist()
    return {
        "fuel_g": float(row["book"]["fuel_kg"]) * 1.0e3,
        "energy": RecordMapping(BOOK_NAMES, row["book"]),
        "speed_mps": s[_STATE["w8"]] * r_over_i,
        "ref_speed_mps": float(ep["ref_mps"]),
        "engine_speed_rad_s": s[_STATE["w1"]],
        "carrier_speed_rad_s": s[_STATE["wc"]],
        "output_speed_rad_s": s[_STATE["w8"]],
        "p1_pa": s[_STATE["p1"]],
        "p2_pa": s[_STATE["p2"]],
        "oil_temp_c": s[_STATE["oil_temp_k"]] - ZERO_CELSIUS_K,
        "throttle": float(ep["last_throttle"]),
        "valve": s[_STATE["valve"]],
        "brake_n": float(ep["brake_n"]),
        "engine_torque_nm": float(row["out"]["engine_torque_nm"]),
        "stalled": s[_STATE["stalled"]],
        "reward_parts": RecordMapping(REWARD_PARTS, ep["parts"]),
    }
