"""Residual control: the agent's action corrects the passive driver's instead of replacing it.

``throttle = clip(u_passive + throttle_scale * a0, 0, 1)`` and
``valve = clip(v_passive + valve_scale * a1, 0, 1)``, both then mapped back
onto the env's [-1, 1] action box. With ``a = 0`` the car drives exactly as
the passive baseline; the agent learns only where to depart from it (for
instance opening valve 17 to glide, or pulsing the engine at better load).

The env underneath is unchanged: a residual agent is a policy over the same
``HMVariator-v0``, evaluated on the same protocol, and labelled as residual
on the leaderboard.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from hmv_gym.baselines import PassiveDriver


@dataclass
class Residual:
    """Scales of the agent's correction to the passive driver's throttle and valve-17 command."""

    throttle_scale: float = 0.5
    valve_scale: float = 1.0

    def __post_init__(self) -> None:
        """Validate the scales."""
        for name in ("throttle_scale", "valve_scale"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0.0 < value <= 1.0:
                raise ValueError(f"residual.{name} = {value!r}: expected a number in (0, 1]")
        self._driver: PassiveDriver | None = None

    def bind(self, batch: Any) -> Residual:
        """Attach a passive driver matched to ``batch`` (a DriveBatch); returns self."""
        self._driver = PassiveDriver(params=batch.params, dt=batch.dt, engine_map=batch.pt.engine_map)
        return self

    def reset(self, mask: np.ndarray | None = None) -> None:
        """Reset the passive driver's integral term for the envs in ``mask``."""
        assert self._driver is not None, "Residual.bind() first"
        self._driver.reset(mask)

    def combine(self, obs: np.ndarray, agent_action: np.ndarray) -> np.ndarray:
        """The env action (batch, shape (n, 2), in [-1, 1]) from the observations and the agent's action."""
        assert self._driver is not None, "Residual.bind() first"
        passive = self._driver(obs).reshape(-1, 2).astype(np.float64)
        a = np.asarray(agent_action, dtype=np.float64).reshape(-1, 2)
        throttle = np.clip(0.5 * (passive[:, 0] + 1.0) + self.throttle_scale * a[:, 0], 0.0, 1.0)
        valve = np.clip(0.5 * (passive[:, 1] + 1.0) + self.valve_scale * a[:, 1], 0.0, 1.0)
        return np.stack([2.0 * throttle - 1.0, 2.0 * valve - 1.0], axis=-1)
