"""The passive driver told another trace: the policy that only drives less (or more) than the cycle asks.

:class:`ToldTrace` feeds the passive driver the trace it observes with every speed times ``scale`` and
then lowered by ``offset_kmh`` while the trace moves (never below zero); nothing else changes, and the
env still holds the car to the real trace (its band, its J2951 indices). With ``offset_kmh`` and
``scale`` inside what the band forgives, it is the plainest policy that saves fuel without a better
use of the powertrain, which is why the energy-fair score (:mod:`hmv_gym.protocol.fair`) is built from
a family of these drives and tested against others: a policy that only reshapes the speed it drives
must score as passive does.

A negative ``offset_kmh`` or a ``scale`` above 1 drives more than the trace.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from hmv_gym.envs.contract import PREVIEW_S, SPEED_SCALE_M_S, Obs
from hmv_gym.policies.passive import PassiveDriver

TRACE_FIELDS = (Obs.ref_speed_now, *(Obs.ref_speed_plus_1s + m for m in range(len(PREVIEW_S))))
"""The observation's trace speeds (now and previewed), the fields the told trace changes."""
OFFSET_LIMIT_KMH = 2.0
SCALE_RANGE = (0.9, 1.1)


def check_told(offset_kmh: Any, scale: Any, who: str = "ToldTrace") -> None:
    """A one-line error unless ``offset_kmh`` is within ±2 km/h (the band) and ``scale`` in [0.9, 1.1]."""
    for name, value, lo, hi in (("offset_kmh", offset_kmh, -OFFSET_LIMIT_KMH, OFFSET_LIMIT_KMH),
                                ("scale", scale, *SCALE_RANGE)):  # fmt: skip
        arr = np.asarray(value, dtype=float) if not isinstance(value, bool) else np.array([math.nan])
        if not (np.all(np.isfinite(arr)) and np.all(arr >= lo) and np.all(arr <= hi)):
            raise ValueError(f"{who}: {name} = {value!r}, expected numbers in [{lo:g}, {hi:g}]")


def told_obs(obs: np.ndarray, offset_kmh: Any, scale: Any) -> np.ndarray:
    """A copy of ``obs`` (one row or a batch) with its trace speeds scaled, then lowered while they move."""
    o = np.array(obs, dtype=np.float32, copy=True)
    rows = o.reshape(-1, o.shape[-1])
    off = np.broadcast_to(np.asarray(offset_kmh, dtype=np.float64) / 3.6 / SPEED_SCALE_M_S, (rows.shape[0],))
    sc = np.broadcast_to(np.asarray(scale, dtype=np.float64), (rows.shape[0],))
    for m in TRACE_FIELDS:
        v = rows[:, m].astype(np.float64) * sc
        rows[:, m] = np.where(v > 0.0, np.maximum(v - off, 0.0), 0.0)
    return o


@dataclass
class ToldTrace:
    """The passive driver, told the trace scaled by ``scale`` and lowered by ``offset_kmh`` (arrays: per env)."""

    driver: PassiveDriver
    offset_kmh: Any = 0.0
    scale: Any = 1.0
    label: str = field(default="", init=False)

    def __post_init__(self) -> None:
        """Check the offset and scale."""
        check_told(self.offset_kmh, self.scale)
        self.label = f"passive driver told the trace x {self.scale} - {self.offset_kmh} km/h"

    @classmethod
    def for_env(cls, env: Any, offset_kmh: Any = 0.0, scale: Any = 1.0) -> ToldTrace:
        """A told-trace driver matched to the car of ``env``."""
        return cls(PassiveDriver.for_env(env), offset_kmh, scale)

    def reset(self, mask: np.ndarray | None = None) -> None:
        """Forget the driver's integral term (of every env, or those in ``mask``)."""
        self.driver.reset(mask)

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        """The passive driver's action on the told observation."""
        return self.driver(told_obs(obs, self.offset_kmh, self.scale))


def told_drives(params: Any, cycles: list[Any], offsets_kmh: list[float], scales: list[float],
                dt: float = 0.1, episode: Any = None) -> list[dict[str, Any]]:  # fmt: skip
    """The episode summaries of told-trace passive drives, env ``i`` on ``cycles[i]`` with its own offset and scale.

    All stepped together in one batch from Python (the told observation is made in numpy between steps);
    each summary is the one ``run_episode`` of a :class:`ToldTrace` on that cycle gives.
    """
    from hmv_gym.envs.batch import DriveBatch
    from hmv_gym.envs.contract import actions_to_controls

    n = len(cycles)
    if not (n == len(offsets_kmh) == len(scales)) or n == 0:
        raise ValueError(f"told_drives: {n} cycles, {len(offsets_kmh)} offsets, {len(scales)} scales; expected "
                         "equal, non-zero counts")  # fmt: skip
    check_told(offsets_kmh, scales, "told_drives")
    batch = DriveBatch(n, cycles, dt=dt, config=params, episode=episode)
    policy = ToldTrace(PassiveDriver(params=batch.params, dt=dt, engine_map=batch.pt.engine_map),
                       np.asarray(offsets_kmh, dtype=float), np.asarray(scales, dtype=float))  # fmt: skip
    batch.reset()
    policy.reset()
    ep = batch.episodes
    while not ep["done"].all():
        active = ~ep["done"]
        throttle, valve, _ = actions_to_controls(policy(batch.obs))
        batch.step(throttle, valve, active)
    return [batch.summary(i) for i in range(n)]
