"""Moved to :mod:`hmv_gym.protocol.evaluation` (``run_episode``, ``passive_drives``); this name forwards to it."""

from hmv_gym._moved import forward

__getattr__ = forward(__name__, "hmv_gym.protocol.evaluation")
