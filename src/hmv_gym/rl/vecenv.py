"""A stable-baselines3 ``VecEnv`` over the batched physics core: N envs, one process, one compiled call.

SB3 expects *same-step* autoreset: the step that ends an episode returns the
first observation of the next one and keeps the last in
``infos[i]["terminal_observation"]``. The adapter does exactly that on top of
:class:`~hmv_gym.envs.batch.DriveBatch`, and adds the ``episode`` entry SB3's
loggers read (return and length), as ``Monitor`` would. Observations,
rewards and episode ends are those of ``HMVariator-v0`` for the same actions.

With ``payload_kg = [low, high]``, each episode's car carries a payload drawn from
:data:`PAYLOAD_STEPS` evenly spaced values in that range (a design per value on top of the
configured car, :meth:`~hmv_gym.envs.batch.DriveBatch.set_designs`); the agent is not told it,
and neither is the residual's passive driver, whose gains stay those of the configured car.

With ``oil_cost = (from_c, g_per_k_s)``, the rewards this adapter returns for training are also
charged ``g_per_k_s`` grams of fuel per second per kelvin the oil is above ``from_c`` (°C), so
that heat costs before the env's limit ends the episode (the env's own oil part charges only
above the limit).

With ``shortfall_price_g_per_m`` (one price per cycle of the batch, grams of fuel per metre), the rewards
returned for training are also charged, at each step, that price times the step's change in the distance
by which the car is behind the trace (the trace's distance driven minus the car's, both by the trapezoid
rule). The charges of an episode add up to the price times its final shortfall: what a per-km fuel figure
charges for ending a trip short of the trace inside the band, and nothing for lagging that is made up.
Inside the band a car can end every micro-trip short, and where fuel is paid per second (crawling, valve 17
slipping) that shortfall only raises the fuel per km (docs/agents.md, item 20).

With ``fair_prices`` (four prices per cycle of the batch, :data:`FAIR_FIELDS`), the rewards returned for
training are charged what the energy-fair score (:mod:`hmv_gym.protocol.fair`) charges, step by step: the
fuel the passive car would have saved by the step's change of the J2951 cycle-energy and distance
deficits (prices 0 and 1, grams per joule and per metre), and, for the regulatory track, a drive-quality
cost on the step's change of the inertial-work excess and of the squared speed error (prices 2 and 3,
grams per joule and per (m/s)**2). The changes are those of the env's own streaming J2951 totals (the
filtered 10 Hz speeds of SAE J2951), so an episode's charges add up to the prices times its totals: the
energy part to the fair correction's (ER, DR) line, the quality part to its IWR and its RMSSE squared.

With a :class:`~hmv_gym.policies.residual.Residual`, the agent's action is a
correction added to the passive driver's (see that module); its ``departure_cost_g_per_s``, if
any, is charged to the rewards this adapter returns for training (the batch's own rewards, what the
env gives, are unchanged).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any, NamedTuple

import numpy as np
from stable_baselines3.common.vec_env.base_vec_env import VecEnv

from hmv_gym.envs import contract
from hmv_gym.envs.batch import CycleLike, DriveBatch, require_variator
from hmv_gym.envs.rules import EpisodeParams
from hmv_gym.physics.numerics import jit
from hmv_gym.physics.params import load_params
from hmv_gym.policies.residual import Residual
from hmv_gym.units import ZERO_CELSIUS_K

PAYLOAD_STEPS = 9
"""The number of payloads, evenly spaced over ``payload_kg``, an episode draws from."""
PAYLOAD_LIMIT_KG = 1000.0


def _finite_pair(value: Any) -> bool:
    """Whether ``value`` is a list or tuple of two finite numbers (bools are not numbers here)."""
    return (
        isinstance(value, (list, tuple))
        and len(value) == 2
        and all(isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) for x in value)
    )


def check_oil_cost(value: Any, who: str) -> tuple[float, float]:
    """``value`` = [from_c, g_per_k_s] as ``(from_k, g_per_k_s)``, or a one-line error naming it."""
    if not (_finite_pair(value) and 20.0 <= value[0] <= 200.0 and 0.0 <= value[1] <= 10.0):
        raise ValueError(f"{who} = {value!r}, expected [from_c in [20, 200] °C, g_per_k_s in [0, 10]]")
    return float(value[0]) + ZERO_CELSIUS_K, float(value[1])


def check_payload(value: Any, who: str) -> tuple[float, float]:
    """``value`` as ``(low, high)`` in kg, or a one-line error naming it."""
    if not (_finite_pair(value) and 0.0 <= value[0] <= value[1] <= PAYLOAD_LIMIT_KG):
        raise ValueError(f"{who} = {value!r}, expected [low, high] in kg with 0 <= low <= high <= {PAYLOAD_LIMIT_KG:g}")
    return float(value[0]), float(value[1])


_NONE = np.zeros(0)
"""An empty array: a training cost the adapter does not charge."""
_NONE2 = np.zeros((0, 0))
FAIR_FIELDS = ("j_ced", "j_cet", "j_dd", "j_dt", "j_iwd", "j_iwt", "j_sse")
"""The streaming J2951 totals the fair and quality costs charge the changes of (a row of seven per env)."""


class TrainingCosts(NamedTuple):
    """The training costs the adapter charges on top of the env's reward (:func:`training_rewards`).

    ``price_g_per_m``: the shortfall price per cycle of the batch (empty: none); ``departure_g_per_s``
    (0: none); ``oil_from_k`` and ``oil_g_per_k_s`` (0: none); each converted to reward at
    ``fuel_weight_per_g``, as the env's fuel term is, over the control step ``dt``.
    """

    fuel_weight_per_g: float
    dt: float
    price_g_per_m: np.ndarray
    departure_g_per_s: float
    oil_from_k: float
    oil_g_per_k_s: float
    fair_prices: np.ndarray  # (n_cycles, 4): g/J of ER, g/m of DR, g/J of IW excess, g per (m/s)^2 of SSE; or empty


# Each argument positional: the compiled loop takes the batch's arrays as they are, one per quantity, where a
# record would need a copy per step.
@jit
def training_rewards(
    reward: np.ndarray, costs: TrainingCosts, env_cycle: np.ndarray, ref0: np.ndarray, ref1: np.ndarray,
    car0: np.ndarray, car1: np.ndarray, departure: np.ndarray, oil_k: np.ndarray, j0: np.ndarray, j1: np.ndarray,
    out: np.ndarray,
) -> None:  # fmt: skip
    """The env's ``reward`` less the training costs, per env, into ``out``, in one compiled call.

    The shortfall cost charges the step's growth of the distance behind the trace, the trace's step
    (trapezoidal, from ``ref0`` to ``ref1``) minus the car's (``car1 - car0``), at the cycle's price; the
    departure cost ``departure_g_per_s dt`` per unit of ``departure``; the oil cost each kelvin of
    ``oil_k`` above ``oil_from_k`` (:class:`TrainingCosts`).
    """
    fuel_weight_per_g, dt, price_g_per_m = costs.fuel_weight_per_g, costs.dt, costs.price_g_per_m
    departure_g_per_s, oil_from_k, oil_g_per_k_s = costs.departure_g_per_s, costs.oil_from_k, costs.oil_g_per_k_s
    for i in range(reward.shape[0]):
        r = reward[i]
        if price_g_per_m.size:
            behind_m = 0.5 * (ref0[i] + ref1[i]) * dt - (car1[i] - car0[i])
            r = r - fuel_weight_per_g * (price_g_per_m[env_cycle[i]] * behind_m)
        if departure_g_per_s > 0.0:
            r = r - fuel_weight_per_g * (departure_g_per_s * dt * departure[i])
        if oil_g_per_k_s > 0.0:
            r = r - fuel_weight_per_g * oil_g_per_k_s * dt * max(oil_k[i] - oil_from_k, 0.0)
        if costs.fair_prices.shape[0] > 0:
            pr = costs.fair_prices[env_cycle[i]]
            d = j1[i] - j0[i]  # the step's change of FAIR_FIELDS
            saved_g = pr[0] * (d[0] - d[1]) + pr[1] * (d[2] - d[3])  # <= 0 when the step drove less
            quality_g = pr[2] * (d[4] - d[5]) + pr[3] * d[6]
            r = r + fuel_weight_per_g * (saved_g - quality_g)
        out[i] = r


class HMVariatorSB3VecEnv(VecEnv):
    """``num_envs`` HMVariator-v0 episodes for SB3; env ``i`` drives ``cycles[i % len(cycles)]``.

    With several cycles and ``shuffle=True``, an env that ends an episode
    draws its next cycle at random from the list (seeded by :meth:`seed`).
    """

    # More than ten positional parameters: num_envs and cycles are positional for SB3's callers; the rest are
    # passed by keyword everywhere in the package.
    def __init__(
        self,
        num_envs: int,
        cycles: CycleLike | Sequence[CycleLike] = "wltc_3b",
        dt: float = 0.1,
        config: Any = None,
        episode_params: EpisodeParams | dict[str, Any] | None = None,
        residual: Residual | None = None,
        shuffle: bool = False,
        payload_kg: Sequence[float] | None = None,
        oil_cost: Sequence[float] | None = None,
        shortfall_price_g_per_m: Sequence[float] | None = None,
        fair_prices: np.ndarray | None = None,
    ) -> None:
        """Build the batch (arguments as for :class:`~hmv_gym.envs.vector.HMVariatorVectorEnv`)."""
        self.batch = DriveBatch(num_envs, cycles, dt=dt, config=config, episode=episode_params)
        require_variator(self.batch, "HMVariator-v0 (SB3 vector env)")
        self.oil_cost = None if oil_cost is None else check_oil_cost(list(oil_cost), "oil_cost")
        self.shortfall_price = _NONE  # empty: no shortfall cost
        if shortfall_price_g_per_m is not None:
            price = np.asarray(shortfall_price_g_per_m, dtype=float)
            if price.shape != (len(self.batch.cycles),) or not np.all(np.isfinite(price) & (price >= 0.0)):
                raise ValueError(
                    f"shortfall_price_g_per_m: {price.size} value(s) {price.tolist()[:4]}...; expected one finite "
                    f"price >= 0 (g/m) per cycle of the batch ({len(self.batch.cycles)})"
                )
            self.shortfall_price = price
        self.fair_prices = _NONE2
        if fair_prices is not None:
            fp = np.asarray(fair_prices, dtype=float)
            if fp.shape != (len(self.batch.cycles), 4) or not np.all(np.isfinite(fp)):
                raise ValueError(f"fair_prices: shape {fp.shape}, expected ({len(self.batch.cycles)}, 4) finite prices "
                                 "(one row per cycle of the batch)")  # fmt: skip
            self.fair_prices = np.ascontiguousarray(fp)
        self.payloads_kg = np.zeros(1)  # the payload of each design of the batch
        if payload_kg is not None:
            lo, hi = check_payload(list(payload_kg), "payload_kg")
            self.payloads_kg = np.concatenate([[0.0], np.linspace(lo, hi, PAYLOAD_STEPS)])
            car = self.batch.params.to_dict()
            designs = [self.batch.params]  # design 0, the configured car, stays the batch's params
            for extra in self.payloads_kg[1:]:
                car["vehicle"]["mass_kg"] = self.batch.params.vehicle.mass_kg + float(extra)
                designs.append(load_params(car))
            self.batch.set_designs(designs, np.ones(num_envs, dtype=np.int64))
        self.residual = residual.bind(self.batch) if residual is not None else None
        self.shuffle = shuffle
        self.render_mode = None
        self._rng = np.random.default_rng(0)
        super().__init__(num_envs, contract.observation_space(), contract.action_space())
        self._actions = np.zeros((num_envs, contract.ACTION_DIM), dtype=np.float32)
        self._active = np.ones(num_envs, dtype=np.bool_)
        self._returns = np.zeros(num_envs)
        self._lengths = np.zeros(num_envs, dtype=np.int64)
        self.clipped_actions = np.zeros(num_envs, dtype=np.int64)  # per env, since its episode started

    def seed(self, seed: int | None = None) -> Sequence[None | int]:
        """Seed the cycle draw (the physics is deterministic)."""
        self._rng = np.random.default_rng(seed)
        return [seed] * self.num_envs

    def _draw(self, mask: np.ndarray) -> None:
        """Draw the next cycle (if shuffling) and payload (if any) of the envs in ``mask``."""
        if self.shuffle and len(self.batch.cycles) > 1:
            self.batch.env_cycle[mask] = self._rng.integers(0, len(self.batch.cycles), size=int(mask.sum()))
        if self.payloads_kg.size > 1:
            self.batch.env_design[mask] = self._rng.integers(1, self.payloads_kg.size, size=int(mask.sum()))

    def reset(self) -> np.ndarray:
        """Reset every env; returns the batch of first observations."""
        everyone = np.ones(self.num_envs, dtype=np.bool_)
        self._draw(everyone)
        self.batch.reset()
        if self.residual is not None:
            self.residual.reset(everyone)
        self._returns[:] = 0.0
        self._lengths[:] = 0
        self.clipped_actions[:] = 0
        return self.batch.obs.copy()

    def step_async(self, actions: np.ndarray) -> None:
        """Store the actions of the next step (shape (num_envs, 2), in the action box)."""
        self._actions = np.asarray(actions, dtype=np.float32).reshape(self.num_envs, contract.ACTION_DIM)

    def step_wait(self):
        """Step every env; ended episodes are reset in the same step, as SB3 expects."""
        b = self.batch
        throttle, valve, clipped = contract.actions_to_controls(self._actions, "HMVariatorSB3VecEnv", self.num_envs)
        self.clipped_actions += clipped
        if self.residual is not None:
            throttle, valve = self.residual.combine(
                b.obs, np.clip(self._actions, contract.ACTION_LOW, contract.ACTION_HIGH)
            )
        ep = b.episodes
        priced = self.shortfall_price.size > 0
        car0, ref0 = (ep["distance_m"].copy(), ep["ref_mps"].copy()) if priced else (_NONE, _NONE)
        fair = self.fair_prices.shape[0] > 0
        j0 = np.stack([ep[f] for f in FAIR_FIELDS], axis=1) if fair else _NONE2
        b.step(throttle, valve, self._active)
        j1 = np.stack([ep[f] for f in FAIR_FIELDS], axis=1) if fair else _NONE2
        obs = b.obs.copy()
        reward = np.empty(self.num_envs)
        departure_g_per_s = self.residual.departure_cost_g_per_s if self.residual is not None else 0.0
        from_k, g_per_k_s = self.oil_cost if self.oil_cost is not None else (0.0, 0.0)
        costs = TrainingCosts(float(b.episode_params.fuel_weight_per_g), b.dt, self.shortfall_price,
                              float(departure_g_per_s), float(from_k), float(g_per_k_s), self.fair_prices)  # fmt: skip
        departure = self.residual.departure if self.residual is not None else _NONE
        training_rewards(b.reward, costs, b.env_cycle, ref0, ep["ref_mps"], car0, ep["distance_m"], departure,
                         b.pt.state["oil_temp_k"], j0, j1, reward)  # fmt: skip
        rewards = reward.astype(np.float32)
        dones = b.terminated.copy()
        self._returns += reward
        self._lengths += 1
        infos: list[dict[str, Any]] = [{} for _ in range(self.num_envs)]
        if dones.any():
            for i in np.flatnonzero(dones):
                infos[i] = {
                    "terminal_observation": obs[i].copy(),
                    "episode": {"r": float(self._returns[i]), "l": int(self._lengths[i])},
                    "episode_summary": b.summary(int(i)),
                    "clipped_actions": int(self.clipped_actions[i]),
                    "TimeLimit.truncated": False,
                }
            self._draw(dones)
            b.reset(dones)
            if self.residual is not None:
                self.residual.reset(dones)
            obs[dones] = b.obs[dones]
            self._returns[dones] = 0.0
            self._lengths[dones] = 0
            self.clipped_actions[dones] = 0
        return obs, rewards, dones, infos

    def close(self) -> None:
        """Nothing to close: one process, no files."""

    def get_attr(self, attr_name: str, indices: Any = None) -> list[Any]:
        """The attribute of the adapter (or else of the batch), once per env index."""
        owner = self if attr_name in self.__dict__ else self.batch
        return [getattr(owner, attr_name)] * len(self._indices(indices))

    def set_attr(self, attr_name: str, value: Any, indices: Any = None) -> None:
        """Set an attribute of the batch (shared by every env)."""
        setattr(self.batch, attr_name, value)

    def env_method(self, method_name: str, *args: Any, indices: Any = None, **kwargs: Any) -> list[Any]:
        """Call a method of the batch once per env index."""
        return [getattr(self.batch, method_name)(*args, **kwargs) for _ in self._indices(indices)]

    def env_is_wrapped(self, wrapper_class: type, indices: Any = None) -> list[bool]:
        """No gymnasium wrappers inside; the adapter plays Monitor's part itself."""
        return [False] * len(self._indices(indices))

    def _indices(self, indices: Any) -> list[int]:
        if indices is None:
            return list(range(self.num_envs))
        if isinstance(indices, int):
            return [indices]
        return list(indices)
