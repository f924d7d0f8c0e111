"""A virtual test bench: the variator between a speed-held engine and a loaded output.

The steady characteristic is computed by the very model the env runs, not by a
separate formula: :class:`~hmv_gym.physics.model.Powertrain` with

* the engine shaft held at a fixed speed (a dyno: inertia 1e9 kg·m²),
* the vehicle stripped to a pure load on sun 8: no road load, a final drive of
  efficiency 1, and either a constant torque (a grade force on a 1000 kg mass)
  or a held speed (a 1e9 kg mass started at that speed),
* valve 17 shut,
* the oil held at its initial temperature (a thermostatted bench; a minute of
  relief slip would otherwise boil it and the leakage would take over),

stepped until it settles. Each operating point is one env of a batched run.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from hmv_gym.physics.model import Powertrain
from hmv_gym.physics.params import PowertrainParams
from hmv_gym.units import GRAVITY_M_S2

DYNO_INERTIA_KG_M2 = 1.0e9
LOAD_MASS_KG = 1000.0
THERMOSTAT_J_K = 1.0e15


def _bench_params(params: PowertrainParams, mass_kg: float) -> PowertrainParams:
    vehicle = dataclasses.replace(
        params.vehicle,
        mass_kg=mass_kg,
        wheel_inertia_kg_m2=0.0,
        coast_a_n=0.0,
        coast_b_n_s_m=0.0,
        coast_c_n_s2_m2=0.0,
        final_drive_efficiency=1.0,
    )
    engine = dataclasses.replace(params.engine, inertia_kg_m2=DYNO_INERTIA_KG_M2)
    thermal = dataclasses.replace(params.thermal, heat_capacity_j_k=THERMOSTAT_J_K)
    return dataclasses.replace(params, vehicle=vehicle, engine=engine, thermal=thermal)


def _settle(pt: Powertrain, grade: np.ndarray, settle_s: float, dt: float) -> None:
    n = pt.n_envs
    zeros = np.zeros(n)
    for _ in range(int(round(settle_s / dt))):
        pt.step(zeros, zeros, zeros, grade, dt, check=False)


def _result(pt: Powertrain) -> dict[str, np.ndarray]:
    s, o = pt.state, pt.out
    v = pt.params.variator
    t1, t8 = o["t1_nm"], o["t8_nm"]
    with np.errstate(divide="ignore", invalid="ignore"):
        torque_ratio = np.where(np.abs(t1) > 1e-9, t8 / t1, np.nan)
        speed_ratio = s["w8"] / s["w1"]
        efficiency = np.where(t1 * s["w1"] > 1e-9, t8 * s["w8"] / (t1 * s["w1"]), np.nan)
    return {
        "engine_rad_s": s["w1"].copy(),
        "output_rad_s": s["w8"].copy(),
        "carrier_rad_s": s["wc"].copy(),
        "t1_nm": t1.copy(),
        "t8_nm": t8.copy(),
        "p1_pa": s["p1"].copy(),
        "p2_pa": s["p2"].copy(),
        "pump_flow_m3_s": v.a_m3_rad * (s["w1"] - s["wc"]),
        "relief_flow_m3_s": o["q16_m3_s"].copy(),
        "torque_ratio": torque_ratio,
        "speed_ratio": speed_ratio,
        "efficiency": efficiency,
    }


def load_sweep(
    params: PowertrainParams,
    engine_speed_rad_s: float,
    load_nm: np.ndarray,
    settle_s: float = 60.0,
    dt: float = 0.1,
) -> dict[str, np.ndarray]:
    """Steady operating points with the engine held at a speed and a constant torque on sun 8.

    ``load_nm`` must stay below the relief-limited output torque ``Dm p_max``;
    beyond it the load would drive the output backwards.
    """
    load_nm = np.asarray(load_nm, dtype=np.float64)
    limit = params.variator.dm_m3_rad * params.hydraulics.relief_pressure_pa
    if np.any(load_nm < 0.0) or np.any(load_nm >= limit):
        raise ValueError(f"load_sweep: load_nm must lie in [0, Dm p_max = {limit:.1f} N·m)")
    bench = _bench_params(params, LOAD_MASS_KG)
    pt = Powertrain(bench, n_envs=load_nm.size)
    w8 = engine_speed_rad_s / params.variator.k
    pt.reset(speed_m_s=w8 * bench.vehicle.speed_per_output_rad_s)
    pt.state["w1"][:] = engine_speed_rad_s
    force = load_nm / bench.vehicle.speed_per_output_rad_s
    grade = np.tan(np.arcsin(force / (LOAD_MASS_KG * GRAVITY_M_S2)))
    _settle(pt, grade, settle_s, dt)
    out = _result(pt)
    out["load_nm"] = load_nm
    return out


def speed_sweep(
    params: PowertrainParams,
    engine_speed_rad_s: float,
    output_speed_rad_s: np.ndarray,
    settle_s: float = 10.0,
    dt: float = 0.1,
) -> dict[str, np.ndarray]:
    """Steady operating points with both the engine and sun 8 held at speed (the paper's Fig. 3)."""
    w8 = np.asarray(output_speed_rad_s, dtype=np.float64)
    if np.any(w8 < 0.0):
        raise ValueError("speed_sweep: output speeds must be >= 0")
    bench = _bench_params(params, DYNO_INERTIA_KG_M2)
    pt = Powertrain(bench, n_envs=w8.size)
    pt.reset(speed_m_s=w8 * bench.vehicle.speed_per_output_rad_s)
    pt.state["w1"][:] = engine_speed_rad_s
    _settle(pt, np.zeros(w8.size), settle_s, dt)
    out = _result(pt)
    with np.errstate(divide="ignore"):
        out["i_var"] = np.where(w8 > 0.0, engine_speed_rad_s / w8, math.inf)
    return out
