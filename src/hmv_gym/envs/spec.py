"""The environments' contract: spaces, action mapping, observation layout, reward parts, episode rules.

Defined once here and read by the single env, the vector env, the SB3
adapter, the compiled episode kernel, the passive driver and the residual
policy.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import IntEnum
from typing import Any

import gymnasium as gym
import numpy as np

from hmv_gym.physics import base
from hmv_gym.physics.numerics import jit

PREVIEW_S = (1.0, 2.0, 3.0, 5.0, 10.0)
SPEED_SCALE_M_S = 40.0  # 144 km/h

# (name, unit, scale description, low, high); the observation is value / scale, clipped to [low, high].
OBSERVATION: tuple[tuple[str, str, str, float, float], ...] = (
    ("speed", "m/s", "/ 40", 0.0, 2.0),
    ("ref_speed_now", "m/s", "/ 40", 0.0, 2.0),
    *((f"ref_speed_plus_{p:g}s", "m/s", "/ 40", 0.0, 2.0) for p in PREVIEW_S),
    ("engine_speed", "rad/s", "/ max engine speed", -0.5, 1.5),
    ("carrier_speed", "rad/s", "/ max engine speed", -0.5, 1.5),
    ("output_speed", "rad/s", "/ (max engine speed / K)", -0.5, 1.5),
    ("p1", "Pa", "/ relief pressure", -0.1, 1.5),
    ("p2", "Pa", "/ relief pressure", -0.1, 1.5),
    ("oil_temp", "K", "(T - ambient) / (limit - ambient)", -1.0, 2.0),
    ("valve_position", "-", "opening of valve 17, 1 = open", 0.0, 1.0),
    ("last_throttle", "-", "throttle applied last step", 0.0, 1.0),
    ("grade", "-", "/ 0.35", -1.0, 1.0),
    ("cycle_fraction", "-", "time / cycle duration", 0.0, 1.0),
)
OBS_NAMES = tuple(o[0] for o in OBSERVATION)


class Obs(IntEnum):
    """Named indices into the observation (the rows of :data:`OBSERVATION`, in order)."""

    speed = 0
    ref_speed_now = 1
    ref_speed_plus_1s = 2
    ref_speed_plus_2s = 3
    ref_speed_plus_3s = 4
    ref_speed_plus_5s = 5
    ref_speed_plus_10s = 6
    engine_speed = 7
    carrier_speed = 8
    output_speed = 9
    p1 = 10
    p2 = 11
    oil_temp = 12
    valve_position = 13
    last_throttle = 14
    grade = 15
    cycle_fraction = 16


if tuple(o.name for o in Obs) != OBS_NAMES:  # pragma: no cover - a definition error, caught on import
    raise RuntimeError(f"spec.Obs {[o.name for o in Obs]} does not follow OBSERVATION {OBS_NAMES}")

OBS_LOW = np.array([o[3] for o in OBSERVATION], dtype=np.float32)
OBS_HIGH = np.array([o[4] for o in OBSERVATION], dtype=np.float32)
OBS_DIM = len(OBSERVATION)
GRADE_SCALE = 0.35

REWARD_PARTS = ("fuel", "band", "stall", "oil", "overspeed")

# --- actions ------------------------------------------------------------------------------------
ACTION_NAMES = ("throttle", "valve 17 command")
ACTION_DIM = len(ACTION_NAMES)
ACTION_LOW, ACTION_HIGH = -1.0, 1.0


def action_space() -> gym.spaces.Box:
    """The action space of one env: ``Box(-1, 1, (2,), float32)``, [throttle, valve 17 command]."""
    return gym.spaces.Box(ACTION_LOW, ACTION_HIGH, shape=(ACTION_DIM,), dtype=np.float32)


def observation_space() -> gym.spaces.Box:
    """The observation space of one env (bounds from :data:`OBSERVATION`)."""
    return gym.spaces.Box(OBS_LOW, OBS_HIGH, dtype=np.float32)


@jit
def action_to_control(a: float) -> tuple[float, int]:
    """One finite action entry in [-1, 1] (clipped if outside) onto its control in [0, 1]; and 1 if clipped."""
    clipped = 0
    if not ACTION_LOW <= a <= ACTION_HIGH:
        a = min(max(a, ACTION_LOW), ACTION_HIGH)
        clipped = 1
    return 0.5 * (a + 1.0), clipped


@jit
def first_non_finite(actions: np.ndarray) -> int:
    """-1, or the flat index ``2 * row + column`` of the first entry of ``actions`` (n, 2) that is NaN or infinite."""
    for i in range(actions.shape[0]):
        for j in range(ACTION_DIM):
            if not math.isfinite(actions[i, j]):
                return ACTION_DIM * i + j
    return -1


@jit
def map_actions(actions: np.ndarray, throttle: np.ndarray, valve: np.ndarray, clipped: np.ndarray) -> int:
    """:func:`actions_to_controls` into given arrays (which may be strided views, e.g. columns of one array).

    Returns -1, or, if an entry is NaN or infinite, the flat index ``2 * row + column`` of the first, and then
    writes nothing. ``actions``: float32 or float64, shape (n, 2).
    """
    bad = first_non_finite(actions)
    if bad >= 0:
        return bad
    for i in range(actions.shape[0]):
        throttle[i], c0 = action_to_control(actions[i, 0])
        valve[i], c1 = action_to_control(actions[i, 1])
        clipped[i] = c0 + c1
    return -1


def actions_to_controls(actions: Any, who: str = "actions", n: int = -1) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A batch of actions, shape (n, 2) (``n`` rows if given), onto ``(throttle, valve, n_clipped)``, each shape (n,).

    Entry by entry :func:`action_to_control`: outside [-1, 1] clipped and counted per row; the
    controls are float64 in [0, 1]. A NaN or infinite entry is an error naming ``who``.
    """
    arr = check_actions(who, actions, n)
    rows = arr.shape[0]
    throttle, valve, clipped = np.empty(rows), np.empty(rows), np.empty(rows, dtype=np.int64)
    raise_if_not_finite(who, arr, map_actions(arr, throttle, valve, clipped))
    return throttle, valve, clipped


def controls_to_actions(throttle: np.ndarray, valve: np.ndarray) -> np.ndarray:
    """Controls in [0, 1] onto actions in the action box, float32, shape (n, 2)."""
    return np.stack([2.0 * np.asarray(throttle) - 1.0, 2.0 * np.asarray(valve) - 1.0], axis=-1).astype(np.float32)


def action_error(env_id: str, action: Any, problem: str) -> ValueError:
    """The one error every bad action gets: the action, the problem and the expected space."""
    text = repr(action)
    if len(text) > 120:
        text = text[:117] + "..."
    return ValueError(
        f"{env_id}: action {text} {problem}; expected finite numbers in Box(-1.0, 1.0, (2,), float32) "
        "[throttle, valve 17 command]"
    )


def parse_action(action: Any, env_id: str = "HMVariator-v0") -> tuple[float, float, int]:
    """Validate one action; returns ``(throttle, valve)`` in [0, 1] and how many entries were clipped."""
    if type(action) is np.ndarray and action.shape == (ACTION_DIM,) and action.dtype.kind == "f":
        a0, a1 = action.tolist()
    else:
        if isinstance(action, (str, bytes)):
            raise action_error(env_id, action, "is a string")
        arr = np.asarray(action)
        if arr.dtype.kind not in "fiu":
            raise action_error(env_id, action, f"has dtype {arr.dtype}")
        if arr.shape != (ACTION_DIM,):
            raise action_error(env_id, action, f"has shape {arr.shape}")
        a0 = float(arr[0])
        a1 = float(arr[1])
    # the same definition run as plain Python: a compiled call per entry would cost more than the mapping
    throttle, c0 = action_to_control.py_func(a0)
    valve, c1 = action_to_control.py_func(a1)
    # NaN fails the box test, so it is always among the clipped: only then is finiteness checked
    if (c0 or c1) and not (math.isfinite(a0) and math.isfinite(a1)):
        raise action_error(env_id, action, "contains NaN or inf")
    return throttle, valve, c0 + c1


def check_actions(env_id: str, actions: Any, n: int) -> np.ndarray:
    """A batch of actions of shape (n, 2) (any n if ``n`` is -1) as a float32 or float64 array (no copy if it is one).

    Shape and type only; :func:`map_actions` finds entries that are not finite (:func:`raise_if_not_finite`).
    """
    if isinstance(actions, (str, bytes)):
        raise ValueError(f"{env_id}: actions {actions!r} is a string; expected shape ({n}, 2)")
    arr = np.asarray(actions)
    if arr.dtype.kind not in "fiu" or arr.ndim != 2 or arr.shape[1] != ACTION_DIM or (n >= 0 and arr.shape[0] != n):
        expected = "(n, 2)" if n < 0 else f"({n}, 2)"
        raise ValueError(
            f"{env_id}: actions with shape {arr.shape} and dtype {arr.dtype}; expected finite numbers "
            f"of shape {expected} in [-1, 1] [throttle, valve 17 command]"
        )
    if arr.dtype != np.float32 and arr.dtype != np.float64:
        arr = arr.astype(np.float64)
    return arr


def raise_if_not_finite(env_id: str, actions: np.ndarray, bad: int) -> None:
    """The error for the entry :func:`map_actions` found not finite (``bad`` >= 0); nothing if ``bad`` is -1."""
    if bad >= 0:
        row, col = divmod(bad, ACTION_DIM)
        raise ValueError(f"{env_id}: actions[{row}, {col}] = {float(actions[row, col])}; expected finite numbers")


@dataclass(frozen=True)
class EpisodeParams:
    """Reward weights, the automatic brake and the episode-end rules (see the env docstring)."""

    fuel_weight_per_g: float = 1.0  # reward -1 per gram of fuel
    band_weight_per_kmh_s: float = 5.0  # per km/h outside the trace band, per second
    outside_weight_per_s: float = 1.0  # per second outside the band at all
    stall_penalty: float = 200.0  # once, when the engine stalls
    oil_weight_per_k_s: float = 10.0  # per kelvin above the oil limit, per second
    overspeed_weight_per_s: float = 10.0  # per second with the engine above its maximum speed
    band_speed_kmh: float = 2.0  # trace tolerance: +-2 km/h ...
    band_time_s: float = 1.0  # ... and +-1 s (UN GTR 15 / 40 CFR 86.115)
    full_throttle: float = 0.98  # throttle at or above which falling behind is not counted
    excuse_full_throttle: bool = True  # no band penalty while behind at full throttle (as counted)
    brake_time_constant_s: float = 0.5  # automatic brake: closes the overspeed in this time
    hold_brake_n: float = 3000.0  # holds the car while the trace stands still ...
    hold_yields_to_throttle: bool = True  # ... and lets go while the throttle is pressed (one foot: brake or pedal)
    terminate_on_stall: bool = True
    terminate_on_overheat: bool = True

    def __post_init__(self) -> None:
        """Validate ranges."""
        base.non_negative(
            self,
            "fuel_weight_per_g",
            "band_weight_per_kmh_s",
            "outside_weight_per_s",
            "stall_penalty",
            "oil_weight_per_k_s",
            "overspeed_weight_per_s",
            "hold_brake_n",
        )
        base.positive(self, "band_speed_kmh", "band_time_s", "brake_time_constant_s")
        base.in_range(self, "full_throttle", 0.5, 1.0)
        for name in ("terminate_on_stall", "terminate_on_overheat", "excuse_full_throttle", "hold_yields_to_throttle"):
            base.require(self, isinstance(getattr(self, name), bool), name, "true or false")
