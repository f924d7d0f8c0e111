"""The variator against the reference drivetrains on the same engine and car (docs/drivetrains.md).

Every drive here uses the same passive driver (same gains, same lookahead;
told the ratio it is in) and the same episode rules, so a difference in fuel
is a difference of transmissions. ``hmv-gym simulate --drivetrain NAME`` and
``scripts/make_drivetrain_doc.py`` are built on these functions.
"""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np

from hmv_gym.envs.batch import CycleLike, DriveBatch
from hmv_gym.envs.contract import actions_to_controls
from hmv_gym.physics.model import Powertrain
from hmv_gym.physics.params import DRIVETRAINS, PowertrainParams, load_params
from hmv_gym.policies import passive
from hmv_gym.policies.passive import PassiveDriver
from hmv_gym.units import fuel_l_per_100km

TRACE_FIELDS = ("time_s", "speed_mps", "ref_speed_mps", "throttle", "engine_speed_rad_s", "engine_torque_nm",
                "ratio", "gear", "fuel_g")  # fmt: skip


def with_drivetrain(config: Any, drivetrain: str | None) -> PowertrainParams:
    """The parameters of ``config`` with the drivetrain ``drivetrain`` (None: as the config says)."""
    params = load_params(config)
    if drivetrain is None:
        return params
    if drivetrain not in DRIVETRAINS:
        raise ValueError(f"drivetrain = {drivetrain!r}: expected one of {list(DRIVETRAINS)}")
    return dataclasses.replace(params, drivetrain=drivetrain)


def drive(params: PowertrainParams, cycles: CycleLike | list[CycleLike], dt: float = 0.1) -> list[dict[str, Any]]:
    """Passive drives of every cycle in one compiled call; the episode summaries, in order."""
    items = cycles if isinstance(cycles, list) else [cycles]
    batch = DriveBatch(len(items), items, dt=dt, config=params)
    passive.drive(batch)
    return [batch.summary(i) for i in range(batch.n_envs)]


def trace(params: PowertrainParams, cycle: CycleLike, dt: float = 0.1) -> tuple[dict[str, Any], dict[str, np.ndarray]]:
    """One passive drive stepped from Python, keeping :data:`TRACE_FIELDS` per step; ``(summary, trace)``.

    The same episode as :func:`drive` (a test keeps the two equal).
    """
    batch = DriveBatch(1, cycle, dt=dt, config=params)
    driver = PassiveDriver(params=params, dt=dt, engine_map=batch.pt.engine_map)
    batch.reset()
    driver.reset()
    rows: list[tuple[float, ...]] = []
    active = np.ones(1, dtype=np.bool_)
    ep = batch.episodes
    while not ep["done"][0]:
        action = driver(batch.obs, batch.overall_ratio(), batch.pedal_power_w())
        throttle, valve, _ = actions_to_controls(action)
        batch.step(throttle, valve, active)
        s, o = batch.pt.state[0], batch.pt.out[0]
        rows.append((float(ep["t_s"][0]), float(batch.pt.speed_m_s[0]), float(ep["ref_mps"][0]), float(throttle[0]),
                     float(s["w1"]), float(o["engine_torque_nm"]), float(s["ratio"]), float(s["gear"]),
                     float(batch.pt.book["fuel_kg"][0] * 1e3)))  # fmt: skip
    data = np.array(rows)
    return batch.summary(0), {name: data[:, k] for k, name in enumerate(TRACE_FIELDS)}


def performance(params: PowertrainParams, dt: float = 0.05, duration_s: float = 150.0) -> dict[str, float]:
    """Full-throttle acceleration on the flat: 0-100 km/h (s) and the top speed reached (km/h).

    The variator launches as docs/physics.md describes (revved in neutral, valve 17 shut at 1.5 s;
    the time counts from then); the automatic and the CVT from rest with the brake released.
    """
    pt = Powertrain(params, n_envs=1)
    variator = params.drivetrain == "variator"
    start = 1.5 if variator else 0.0
    t_100 = float("nan")
    v = 0.0
    for step in range(int(duration_s / dt)):
        t = (step + 1) * dt
        pt.step(1.0, 1.0 if (variator and t <= start) else 0.0, 0.0, 0.0, dt)
        v = float(pt.speed_m_s[0])
        if np.isnan(t_100) and v > 100.0 / 3.6:
            t_100 = t - start
    return {"t_0_100_s": t_100, "top_speed_kmh": v * 3.6}


def shift_count_bound(cycle_stops: int, n_gears: int) -> int:
    """Shifts a schedule without hunting needs at most: up and down through every gear per stop, twice over."""
    return 2 * 2 * (n_gears - 1) * (cycle_stops + 1)


def steady(params: PowertrainParams, speed_kmh: float, duration_s: float = 120.0, dt: float = 0.1) -> dict[str, float]:
    """A steady speed on the flat held by a PI on the throttle (valve 17 shut): the engine's point and the fuel.

    Averages over the second half of ``duration_s``; the automatic picks its gear by its schedule,
    the CVT its ratio by its operating line.
    """
    pt = Powertrain(params, n_envs=1)
    pt.reset(speed_m_s=speed_kmh / 3.6)
    integral = 0.0
    n = int(duration_s / dt)
    fuel = dist = rpm = torque = 0.0
    for k in range(n):
        err = speed_kmh / 3.6 - float(pt.speed_m_s[0])
        integral += err * dt
        throttle = float(np.clip(0.25 + 0.2 * err + 0.05 * integral, 0.0, 1.0))
        book = pt.step(throttle, 0.0, 0.0, 0.0, dt)[0]
        if k >= n // 2:
            fuel += float(book["fuel_kg"])
            dist += float(pt.speed_m_s[0]) * dt
            rpm += float(pt.state["w1"][0]) * 30.0 / np.pi
            torque += float(pt.out["engine_torque_nm"][0])
    m = n - n // 2
    w = rpm / m * np.pi / 30.0
    t = torque / m
    power_kw = w * t / 1e3
    return {
        "engine_rpm": rpm / m,
        "engine_torque_nm": t,
        "bsfc_g_kwh": fuel * 1e3 / (m * dt) * 3600.0 / power_kw if power_kw > 0 else float("inf"),
        "fuel_l_per_100km": fuel_l_per_100km(fuel, dist),
        "gear": float(pt.state["gear"][0]),
    }
