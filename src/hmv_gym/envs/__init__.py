"""The Gymnasium environments: ``HMVariator-v0`` (single) and its native vector env."""

from hmv_gym.envs.batch import DriveBatch
from hmv_gym.envs.contract import OBS_NAMES
from hmv_gym.envs.hmvariator import ENV_ID, HMVariatorEnv
from hmv_gym.envs.rules import REWARD_PARTS, EpisodeParams
from hmv_gym.envs.vector import HMVariatorVectorEnv

__all__ = ["ENV_ID", "OBS_NAMES", "REWARD_PARTS", "DriveBatch", "EpisodeParams", "HMVariatorEnv", "HMVariatorVectorEnv"]
