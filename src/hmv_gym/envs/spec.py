"""Moved: the contract to :mod:`hmv_gym.envs.contract`, the episode rules to :mod:`hmv_gym.envs.rules`.

Every name this module had forwards to its new home, with one DeprecationWarning.
"""

from hmv_gym._moved import forward

_contract = forward(__name__, "hmv_gym.envs.contract")
_rules = forward(__name__, "hmv_gym.envs.rules")


def __getattr__(name: str) -> object:
    """``name`` from the rules if it is one of theirs, else from the contract."""
    if name in ("EpisodeParams", "REWARD_PARTS"):
        return _rules(name)
    return _contract(name)
