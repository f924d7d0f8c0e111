"""PPO hyperparameters from YAML, keyed by env id as in rl-baselines3-zoo, validated.

A file in ``configs/ppo/`` holds one mapping per env id::

    HMVariator-v0:
      policy: MlpPolicy
      n_envs: 32
      n_timesteps: 2.0e6
      learning_rate: lin_3.0e-4     # a float, or lin_<float> for a linear decay to 0
      ...

Unknown keys are an error naming the key; every number is read as a float
or an integer as the field needs (``2e6`` is accepted).
"""

from __future__ import annotations

import dataclasses
import math
import os
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from hmv_gym import cycles
from hmv_gym.yamlio import load_yaml, load_yaml_text

ENV_ID = "HMVariator-v0"
TRACK_NAMES = ("regulatory", "eco")
"""The names of the protocol's tracks (``hmv_gym.protocol.tracks.TRACKS``, a layer above; a test holds them equal)."""


@dataclass(frozen=True)
class PPOConfig:
    """Everything a PPO run on HMVariator-v0 is made from (the resolved form is saved in the run folder)."""

    policy: str = "MlpPolicy"
    n_envs: int = 32
    n_timesteps: int = 2_000_000
    learning_rate: float | str = 3.0e-4
    n_steps: int = 256
    batch_size: int = 2048
    n_epochs: int = 10
    gamma: float = 0.99
    gae_lambda: float = 0.95
    clip_range: float = 0.2
    ent_coef: float = 0.0
    vf_coef: float = 0.5
    max_grad_norm: float = 0.5
    policy_kwargs: dict[str, Any] = field(default_factory=dict)
    normalize: dict[str, Any] = field(default_factory=lambda: {"norm_obs": True, "norm_reward": True})
    env_kwargs: dict[str, Any] = field(default_factory=dict)
    train_cycles: list[str] = field(default_factory=lambda: ["wltc_3b", "udds"])
    micro_trips: bool = True
    time_scales: list[float] = field(default_factory=lambda: [1.0])
    speed_scales: list[float] = field(default_factory=lambda: [1.0])  # every training cycle at each (slow traffic)
    synthetic: dict[str, Any] | None = None  # {count, duration_s, max_grade}: hmv_gym.synthetic.training_set
    eval_cycle: str = "nedc"
    eval_freq: int = 200_000
    checkpoint_freq: int = 200_000
    residual: dict[str, Any] | None = None
    payload_kg: list[float] | None = None  # [low, high]: each training episode's payload, drawn (HMVariatorSB3VecEnv)
    selection: dict[str, Any] | None = None  # {from_step, cycles}: choose the model on validation cycles (rl.select)
    oil_cost: list[float] | None = None  # [from_c, g_per_k_s]: training reward charged for oil above from_c
    shortfall_cost: bool = False  # training reward charged for distance behind the trace (HMVariatorSB3VecEnv)
    shortfall_price_factor: float = 1.0  # shortfall_cost's price: this times the passive car's fuel per metre
    torch_threads: int = 1
    track: str | None = None  # regulatory | eco: the protocol track the run is trained for (hmv_gym.protocol.tracks)
    fair_cost: bool = False  # training reward charged what the energy-fair score charges (HMVariatorSB3VecEnv)
    quality_cost: list[float] | None = None  # [% fuel per % IWR, % fuel per (km/h)^2 of RMSSE^2]: regulatory shaping
    init_from: str | None = (
        None  # a run folder the run starts from (its policy, observation statistics); {seed}: the seed
    )

    def __post_init__(self) -> None:
        """Check the values that SB3 would only reject deep inside a run."""
        positive_ints = ("n_envs", "n_timesteps", "n_steps", "batch_size", "n_epochs", "eval_freq", "checkpoint_freq",
                         "torch_threads")  # fmt: skip
        for name in positive_ints:
            if getattr(self, name) < 1:
                raise ValueError(f"ppo config: {name} = {getattr(self, name)!r}, expected an integer >= 1")
        for name in ("gamma", "gae_lambda"):
            if not 0.0 < getattr(self, name) <= 1.0:
                raise ValueError(f"ppo config: {name} = {getattr(self, name)!r}, expected in (0, 1]")
        if (self.n_envs * self.n_steps) % self.batch_size != 0:
            raise ValueError(
                f"ppo config: n_envs * n_steps = {self.n_envs * self.n_steps} is not a multiple of "
                f"batch_size = {self.batch_size}"
            )
        lr_schedule(self.learning_rate)  # validates
        unknown = set(self.normalize) - {"norm_obs", "norm_reward", "clip_obs", "clip_reward"}
        if unknown:
            raise ValueError(f"ppo config: normalize has unknown key(s) {sorted(unknown)}")
        if self.residual is not None:
            from hmv_gym.policies.residual import Residual, check_residual_keys

            check_residual_keys(self.residual, "ppo config")
            Residual(**self.residual)  # validates the scales and guards here, not deep inside a run
        if self.synthetic is not None:
            unknown = set(self.synthetic) - set(SYNTHETIC_KEYS)
            if unknown or "count" not in self.synthetic:
                raise ValueError(
                    f"ppo config: synthetic = {self.synthetic!r}; expected the keys {list(SYNTHETIC_KEYS)} "
                    "(count required)"
                )
        if self.payload_kg is not None:
            from hmv_gym.rl.vecenv import check_payload

            check_payload(self.payload_kg, "ppo config: payload_kg")
        if self.oil_cost is not None:
            from hmv_gym.rl.vecenv import check_oil_cost

            check_oil_cost(self.oil_cost, "ppo config: oil_cost")
        if self.selection is not None:
            keys = set(self.selection)
            step = self.selection.get("from_step", 0)
            cyc = self.selection.get("cycles", [])
            if (not keys <= {"from_step", "cycles"} or isinstance(step, bool) or not isinstance(step, (int, float))
                    or step < 0 or not isinstance(cyc, list) or not all(isinstance(c, str) for c in cyc)):  # fmt: skip
                raise ValueError(
                    f"ppo config: selection = {self.selection!r}; expected {{from_step: steps >= 0, cycles: [names]}} "
                    "(cycles empty or left out: hmv_gym.protocol.cycle_sets.VALIDATION_CYCLES)"
                )
        f = self.shortfall_price_factor
        if isinstance(f, bool) or not isinstance(f, (int, float)) or not 0.0 < f <= 20.0:
            raise ValueError(f"ppo config: shortfall_price_factor = {f!r}, expected a number in (0, 20]")
        if f != 1.0 and not self.shortfall_cost:
            raise ValueError(f"ppo config: shortfall_price_factor = {f!r} without shortfall_cost: true prices nothing")
        if not self.train_cycles:
            raise ValueError("ppo config: train_cycles is empty")
        if self.track is not None and self.track not in TRACK_NAMES:
            raise ValueError(f"ppo config: track = {self.track!r}, expected one of {list(TRACK_NAMES)} or null")
        q = self.quality_cost
        if q is not None and not (len(q) == 2 and all(isinstance(x, (int, float)) and not isinstance(x, bool)
                                                      and 0.0 <= x <= 100.0 for x in q)):  # fmt: skip
            raise ValueError(f"ppo config: quality_cost = {q!r}, expected [% fuel per % IWR, % fuel per (km/h)^2], "
                             "each in [0, 100]")  # fmt: skip
        if (q is not None or self.fair_cost) and self.shortfall_cost:
            raise ValueError("ppo config: fair_cost / quality_cost with shortfall_cost: the fair cost charges the "
                             "distance behind already; expected one of them")  # fmt: skip
        if q is not None and not self.fair_cost:
            raise ValueError(f"ppo config: quality_cost = {q!r} without fair_cost: true; expected both")
        if not self.time_scales or not all(cycles.is_time_scale(f) for f in self.time_scales):
            lo, hi = cycles.TIME_SCALE_RANGE
            raise ValueError(
                f"ppo config: time_scales = {self.time_scales!r}, expected a list of numbers in [{lo:g}, {hi:g}]"
            )

        if not self.speed_scales or not all(cycles.is_speed_scale(f) for f in self.speed_scales):
            lo, hi = cycles.SPEED_SCALE_RANGE
            raise ValueError(
                f"ppo config: speed_scales = {self.speed_scales!r}, expected a list of numbers in [{lo:g}, {hi:g}]"
            )

    def to_dict(self) -> dict[str, Any]:
        """Plain dict, for the run folder."""
        return dataclasses.asdict(self)


def lr_schedule(value: float | str) -> float | Callable[[float], float]:
    """A constant learning rate, or ``lin_<float>``: linear from that value to 0 over the run."""
    if isinstance(value, bool):
        raise ValueError(f"ppo config: learning_rate = {value!r}, expected a number or lin_<number>")
    if isinstance(value, (int, float)):
        if not (math.isfinite(value) and value > 0.0):
            raise ValueError(f"ppo config: learning_rate = {value!r}, expected > 0")
        return float(value)
    if isinstance(value, str) and value.startswith("lin_"):
        try:
            start = float(value[4:])
        except ValueError:
            raise ValueError(f"ppo config: learning_rate = {value!r}, expected lin_<number>") from None
        if not start > 0.0:
            raise ValueError(f"ppo config: learning_rate = {value!r}, expected a positive start")
        return lambda progress_remaining: progress_remaining * start
    raise ValueError(f"ppo config: learning_rate = {value!r}, expected a number or lin_<number>")


SYNTHETIC_KEYS = ("count", "duration_s", "max_grade")
"""The keys of ``synthetic`` (the arguments of :func:`hmv_gym.synthetic.training_set` but the seed)."""

_FIELD_TYPES: dict[str, tuple[type, ...]] = {
    "policy": (str,),
    "learning_rate": (int, float, str),
    "policy_kwargs": (dict,),
    "normalize": (dict,),
    "env_kwargs": (dict,),
    "train_cycles": (list,),
    "micro_trips": (bool,),
    "shortfall_cost": (bool,),
    "shortfall_price_factor": (int, float),
    "time_scales": (list,),
    "speed_scales": (list,),
    "eval_cycle": (str,),
    "residual": (dict, type(None)),
    "synthetic": (dict, type(None)),
    "payload_kg": (list, type(None)),
    "selection": (dict, type(None)),
    "oil_cost": (list, type(None)),
    "track": (str, type(None)),
    "fair_cost": (bool,),
    "quality_cost": (list, type(None)),
    "init_from": (str, type(None)),
}
_INT_FIELDS = {"n_envs", "n_timesteps", "n_steps", "batch_size", "n_epochs", "eval_freq", "checkpoint_freq",
               "torch_threads"}  # fmt: skip
_BOOL_FIELDS = {"micro_trips", "shortfall_cost", "fair_cost"}
_FLOAT_FIELDS = {"gamma", "gae_lambda", "clip_range", "ent_coef", "vf_coef", "max_grad_norm", "shortfall_price_factor"}


def ppo_config(data: Mapping[str, Any], where: str = "ppo config") -> PPOConfig:
    """Build a :class:`PPOConfig` from one env id's mapping; unknown keys and wrong types are errors."""
    known = {f.name for f in dataclasses.fields(PPOConfig)}
    kwargs: dict[str, Any] = {}
    for key, value in data.items():
        if key not in known:
            raise ValueError(f"{where}: unknown key {key!r}; expected one of {sorted(known)}")
        if key in _INT_FIELDS:
            if isinstance(value, bool) or not isinstance(value, (int, float)) or float(value) != int(value):
                raise ValueError(f"{where}.{key} = {value!r}: expected a whole number")
            value = int(value)
        elif key in _FLOAT_FIELDS:
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ValueError(f"{where}.{key} = {value!r}: expected a number")
            value = float(value)
        elif not isinstance(value, _FIELD_TYPES[key]) or (key not in _BOOL_FIELDS and isinstance(value, bool)):
            expected = " or ".join(t.__name__ for t in _FIELD_TYPES[key])
            raise ValueError(f"{where}.{key} = {value!r}: expected {expected}")
        kwargs[key] = value
    try:
        return PPOConfig(**kwargs)
    except ValueError as exc:  # the checks of PPOConfig say "ppo config: ..."; name where the values came from
        if where == "ppo config":
            raise
        raise ValueError(f"{where}: {str(exc).removeprefix('ppo config: ')}") from None


def with_overrides(cfg: PPOConfig, pairs: Sequence[str], where: str = "--hyperparams") -> PPOConfig:
    """``cfg`` with rl-baselines3-zoo-style overrides ``key:value`` (the value in YAML), validated as the file is.

    ``n_timesteps:5e5``, ``learning_rate:lin_1e-4``, ``policy_kwargs:{net_arch: [64, 64]}``; an unknown
    key or a bad value is an error naming it, as in the YAML file.
    """
    data = cfg.to_dict()
    for pair in pairs:
        key, sep, text = pair.partition(":")
        if not sep or not key.strip():
            raise ValueError(f"{where} {pair!r}: expected key:value (the value in YAML), e.g. n_timesteps:5e5")
        data[key.strip()] = load_yaml_text(text.strip(), f"{where} {key.strip()}")
    return ppo_config(data, where=where)


def load_ppo_config(path: str | os.PathLike[str], env_id: str = ENV_ID) -> PPOConfig:
    """Read ``path`` and return the validated config of ``env_id``."""
    data = load_yaml(path)
    if not isinstance(data, Mapping) or env_id not in data:
        keys = sorted(data) if isinstance(data, Mapping) else type(data).__name__
        raise ValueError(f"ppo config file {str(path)!r}: no entry for {env_id!r} (found {keys})")
    extra = set(data) - {env_id}
    if extra:
        raise ValueError(f"ppo config file {str(path)!r}: unknown env id(s) {sorted(extra)}; expected {env_id!r}")
    return ppo_config(data[env_id], where=f"{path}: {env_id}")
