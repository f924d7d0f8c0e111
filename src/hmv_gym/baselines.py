"""Moved to :mod:`hmv_gym.policies.passive` (``PassiveDriver``, ``RandomPolicy``); this name forwards to it."""

from hmv_gym._moved import forward

__getattr__ = forward(__name__, "hmv_gym.policies.passive")
