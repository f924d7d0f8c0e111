"""Policies for HMVariator-v0: each a callable ``policy(obs) -> action`` with an optional ``reset()``.

* :mod:`.passive`: :class:`PassiveDriver`, the variator's passive behaviour with a driver model (the
  baseline), its compiled law and its whole-drive kernel; :class:`RandomPolicy`, a floor;
* :mod:`.residual`: :class:`Residual`, an agent's correction to the passive driver, with its guards;
* :mod:`.ppo`: :class:`PPOPolicy`, a trained PPO run folder as a policy;
* :mod:`.tracker`: :class:`PlanTracker`, the non-causal policy that drives an oracle plan.

Policies sit above the environments and below the protocol: they read the contract
(:mod:`hmv_gym.envs.contract`) and nothing of the leaderboard or the oracle.
"""

from hmv_gym.policies.passive import PassiveDriver, RandomPolicy
from hmv_gym.policies.residual import Residual

__all__ = ["PassiveDriver", "RandomPolicy", "Residual"]
