"""Residual control: the agent's action corrects the passive driver's instead of replacing it.

``throttle = clip(u_passive + throttle_scale * a0, 0, 1)`` and
``valve = clip(v_passive + valve_scale * a1, 0, 1)``, where ``a`` is the
agent's action clipped to the action box and ``u_passive``, ``v_passive``
the passive driver's action mapped onto [0, 1] (``hmv_gym.envs.spec``). With ``a = 0`` the car drives exactly as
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
from hmv_gym.envs import spec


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

    def combine(self, obs: np.ndarray, agent_action: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The controls ``(throttle, valve)`` (each shape (n,), in [0, 1]) from the observations and the agent's action.

        ``agent_action`` (n, 2) is the agent's action already clipped to the action box.
        """
        assert self._driver is not None, "Residual.bind() first"
        u, v, _ = spec.actions_to_controls(self._driver(obs).reshape(-1, 2))
        a = np.asarray(agent_action, dtype=np.float64).reshape(-1, 2)
        return (
            np.clip(u + self.throttle_scale * a[:, 0], 0.0, 1.0),
            np.clip(v + self.valve_scale * a[:, 1], 0.0, 1.0),
        )
