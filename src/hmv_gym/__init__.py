"""hmv_gym: a physical model and RL benchmark of a hydro-mechanical differential variator.

``import hmv_gym`` registers ``HMVariator-v0`` with Gymnasium (single and vector
entry points); the physics lives in :mod:`hmv_gym.physics`, the cycles in
:mod:`hmv_gym.cycles`.
"""

import gymnasium as _gym

__version__ = "0.5.0"

if "HMVariator-v0" not in _gym.registry:
    _gym.register(
        id="HMVariator-v0",
        entry_point="hmv_gym.envs.hmvariator:HMVariatorEnv",
        vector_entry_point="hmv_gym.envs.vector:HMVariatorVectorEnv",
    )
