"""The environments' contract: spaces, the action mapping, the observation table, the vector outputs.

Defined once here and read by the single env, the vector env, the SB3 adapter, the compiled
episode kernel and the policies. The episode rules (reward, band, brake, end) are
:mod:`hmv_gym.envs.rules`.

An observation is ``(value - offset) / scale`` per field, clipped to the field's ``[low, high]``;
:func:`observation_scales` gives the numbers for a car and a cycle, :func:`decode` turns an
observation back into SI values by name (clipped fields stay clipped).
"""

from __future__ import annotations

import math
from enum import IntEnum
from typing import Any

import gymnasium as gym
import numpy as np

from hmv_gym.physics.numerics import jit

PREVIEW_S = (1.0, 2.0, 3.0, 5.0, 10.0)
SPEED_SCALE_M_S = 40.0  # 144 km/h

# (name, unit, scale description, low, high); the observation is (value - offset) / scale, clipped to
# [low, high]; the numbers of each scale are OBS_SCALE_KINDS' (observation_scales).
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
"""The observation's field names, in order (also ``env.unwrapped.observation_names``)."""
OBS_UNITS = tuple(o[1] for o in OBSERVATION)
OBS_SCALE_KINDS = (
    "speed", "speed", *("speed" for _ in PREVIEW_S), "engine", "engine", "output", "pressure", "pressure", "oil",
    "unit", "unit", "grade", "duration",
)  # fmt: skip
"""What each field is scaled by: ``speed`` :data:`SPEED_SCALE_M_S`; ``engine`` the engine's maximum speed;
``output`` the output speed at which the held carrier (ratio K) turns the engine at its maximum; ``pressure``
the relief pressure; ``oil`` ambient to the oil's limit; ``unit`` 1; ``grade`` :data:`GRADE_SCALE`;
``duration`` the cycle's."""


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
if len(OBS_SCALE_KINDS) != OBS_DIM:  # pragma: no cover - a definition error, caught on import
    raise RuntimeError(f"contract.OBS_SCALE_KINDS has {len(OBS_SCALE_KINDS)} entries, expected {OBS_DIM}")


def observation_scales(params: Any, cycle_duration_s: float) -> tuple[np.ndarray, np.ndarray]:
    """``(offset, scale)`` per observation field for the car ``params`` on a cycle of ``cycle_duration_s``.

    The observation is ``(value - offset) / scale`` (then clipped), as the compiled episode writes it.
    """
    e, h, t = params.engine, params.hydraulics, params.thermal
    numbers = {
        "speed": (0.0, SPEED_SCALE_M_S),
        "engine": (0.0, e.max_speed_rad_s),
        "output": (0.0, e.max_speed_rad_s / params.variator.k),
        "pressure": (0.0, h.relief_pressure_pa),
        "oil": (t.ambient_temp_k, t.max_temp_k - t.ambient_temp_k),
        "unit": (0.0, 1.0),
        "grade": (0.0, GRADE_SCALE),
        "duration": (0.0, cycle_duration_s if cycle_duration_s > 0.0 else 1.0),
    }
    offset = np.array([numbers[k][0] for k in OBS_SCALE_KINDS])
    scale = np.array([numbers[k][1] for k in OBS_SCALE_KINDS])
    return offset, scale


def decode(obs: Any, params: Any, cycle_duration_s: float) -> dict[str, Any]:
    """An observation (or a batch, shape (..., OBS_DIM)) back in SI units, by field name (:data:`OBS_UNITS`).

    A field clipped to its bounds decodes to the bound's value; ``cycle_fraction`` decodes to the time (s).
    """
    o = np.asarray(obs, dtype=np.float64)
    if o.shape[-1:] != (OBS_DIM,):
        raise ValueError(f"decode: observation with shape {o.shape}; expected (..., {OBS_DIM}) fields {OBS_NAMES}")
    offset, scale = observation_scales(params, cycle_duration_s)
    values = o * scale + offset
    return {name: values[..., m] for m, name in enumerate(OBS_NAMES)}


def field_index(name: str) -> int:
    """The position of the observation field ``name``; a clear error naming the fields for an unknown one."""
    if name not in OBS_NAMES:
        raise ValueError(f"observation field {name!r}: expected one of {list(OBS_NAMES)}")
    return OBS_NAMES.index(name)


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
    """Controls in [0, 1] onto actions in the action box, float32, shape (n, 2): :func:`control_to_action`'s."""
    return np.stack([2.0 * np.asarray(throttle) - 1.0, 2.0 * np.asarray(valve) - 1.0], axis=-1).astype(np.float32)


@jit
def control_to_action(u: float) -> Any:
    """One control in [0, 1] onto its action entry, float32 (the inverse of :func:`action_to_control`)."""
    return np.float32(2.0 * u - 1.0)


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


# --- the vector step's outputs ------------------------------------------------------------------

VECTOR_OUTPUTS = ("reward", "fuel_g", "speed_mps", "ref_speed_mps", "residual_j")
"""The rows of the vector step's float output (:func:`hmv_gym.envs.kernel.vector_step_kernel`), in order."""
VECTOR_REWARD, VECTOR_FUEL_G, VECTOR_SPEED, VECTOR_REF_SPEED, VECTOR_RESIDUAL = range(len(VECTOR_OUTPUTS))
