"""The native vector env: N cars on one batched physics core, next-step autoreset."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from hmv_gym.envs import contract
from hmv_gym.envs.batch import CycleLike, DriveBatch, require_variator
from hmv_gym.envs.contract import OBS_DIM, OBS_NAMES, VECTOR_OUTPUTS, VECTOR_REWARD
from hmv_gym.envs.hmvariator import ENV_ID, HMVariatorEnv
from hmv_gym.envs.rules import EpisodeParams


class HMVariatorVectorEnv(VectorEnv):
    """``num_envs`` copies of HMVariator-v0 stepped together by one compiled call.

    Same physics, observation, reward and episode rules as
    :class:`~hmv_gym.envs.hmvariator.HMVariatorEnv` (whose docstring is the
    spec); env ``i`` drives ``cycle[i % len(cycle)]`` when ``cycle`` is a list.
    Autoreset mode is next-step: the step after an env's episode ended
    resets it, ignores its action and returns its first observation with
    reward 0. ``infos`` holds per-env arrays (``fuel_g``, ``speed_mps``,
    ``ref_speed_mps``, ``residual_j``, ``clipped_actions``) and, for the envs
    whose episode ended, ``episode_summary`` (an object array; mask
    ``_episode_summary``).
    """

    metadata = {"render_modes": [], "autoreset_mode": AutoresetMode.NEXT_STEP}

    def __init__(
        self,
        num_envs: int = 1,
        cycle: CycleLike | Sequence[CycleLike] = "wltc_3b",
        dt: float = 0.1,
        config: Any = None,
        render_mode: str | None = None,
        episode_params: EpisodeParams | dict[str, Any] | None = None,
    ) -> None:
        """Build ``num_envs`` envs (see :class:`HMVariatorEnv` for the other arguments)."""
        if render_mode is not None:
            raise ValueError(f"render_mode = {render_mode!r}: the vector env does not render; use HMVariator-v0")
        if isinstance(num_envs, bool) or not isinstance(num_envs, (int, np.integer)) or num_envs < 1:
            raise ValueError(f"num_envs = {num_envs!r}: expected an integer >= 1")
        self.num_envs = int(num_envs)
        self.batch = DriveBatch(self.num_envs, cycle, dt=dt, config=config, episode=episode_params)
        require_variator(self.batch, "HMVariator-v0 (vector)")
        self.single_action_space = contract.action_space()
        self.single_observation_space = contract.observation_space()
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.observation_names = OBS_NAMES  # each env's observation fields, in order (contract.OBSERVATION)
        self.render_mode = None
        self.spec = None
        self._autoreset = np.zeros(self.num_envs, dtype=np.bool_)
        self._clipped = np.zeros(self.num_envs, dtype=np.int64)
        self._started = False

    def reset(self, *, seed: int | list[int] | None = None, options: dict[str, Any] | None = None):
        """Reset every env; ``options={"cycle": ...}`` replaces the cycle table."""
        seeds = seed if isinstance(seed, list) else [seed]
        for s in seeds:
            if s is not None and (isinstance(s, bool) or not isinstance(s, (int, np.integer)) or s < 0):
                raise ValueError(
                    f"{ENV_ID} vector env: reset seed = {seed!r}, expected None, an integer >= 0 or a list"
                )
        if options is not None:
            if not isinstance(options, dict) or set(options) - {"cycle"}:
                raise ValueError(f"{ENV_ID} vector env: reset options = {options!r}, expected None or {{'cycle': ...}}")
            if "cycle" in options:
                self.batch.set_cycles(options["cycle"])
        if isinstance(seed, list):
            super().reset(seed=seed[0] if seed else None)
        else:
            super().reset(seed=seed)
        self.batch.reset()
        self._autoreset[:] = False
        self._clipped[:] = 0
        self._started = True
        return self.batch.obs.copy(), {}

    def step(self, actions: Any):
        """Step every env; envs whose episode ended last step are reset instead."""
        if not self._started:
            raise RuntimeError(f"{ENV_ID} vector env: step() called before reset()")
        who = f"{ENV_ID} vector env"
        arr = contract.check_actions(who, actions, self.num_envs)
        b = self.batch
        n = self.num_envs
        out = np.empty((len(VECTOR_OUTPUTS), n))
        terminated = np.empty(n, dtype=np.bool_)
        clipped = np.empty(n, dtype=np.int64)
        obs = np.empty((n, OBS_DIM), dtype=np.float32)
        bad = b.step_autoreset(arr, self._autoreset, self._clipped, out, terminated, clipped, obs)
        if bad >= 2 * n:
            b.refuse_restart(bad - 2 * n)
        contract.raise_if_not_finite(who, arr, bad)
        rewards = out[VECTOR_REWARD]
        truncated = np.zeros(n, dtype=np.bool_)
        infos: dict[str, Any] = {name: out[k] for k, name in enumerate(VECTOR_OUTPUTS) if k != VECTOR_REWARD}
        infos["clipped_actions"] = clipped
        if terminated.any():
            summaries = np.full(self.num_envs, None, dtype=object)
            for i in np.flatnonzero(terminated):
                summaries[i] = b.summary(int(i))
            infos["episode_summary"] = summaries
            infos["_episode_summary"] = terminated.copy()
        self._autoreset = terminated | truncated
        return obs, rewards, terminated, truncated, infos


__all__ = ["HMVariatorEnv", "HMVariatorVectorEnv"]
