"""Figures of episodes: speed trace, throttle and valve 17, operating points on the BSFC map, fuel."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from hmv_gym.fileio import atomic_path
from hmv_gym.physics.engine import EngineMap
from hmv_gym.units import RAD_S_TO_RPM


def _save(fig: Any, path: str | Path) -> Path:
    """Lay out and write ``fig`` as a PNG at ``path`` atomically (a temporary file, then a rename); close it."""
    import matplotlib.pyplot as plt

    fig.tight_layout()
    out = Path(path)
    try:
        with atomic_path(out, ".tmp.png") as tmp:
            fig.savefig(tmp, dpi=100)
    finally:
        plt.close(fig)
    return out


def episode_figure(
    traces: Mapping[str, Mapping[str, np.ndarray]],
    engine_map: EngineMap,
    title: str,
    path: str | Path,
) -> Path:
    """Compare recorded episodes (label -> trace of :func:`hmv_gym.protocol.evaluation.run_episode`) in one PNG."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from hmv_gym.envs.render import bsfc_axes

    fig = plt.figure(figsize=(14, 9))
    grid = fig.add_gridspec(3, 2, width_ratios=(1.6, 1.0))
    ax_v = fig.add_subplot(grid[0, 0])
    ax_u = fig.add_subplot(grid[1, 0], sharex=ax_v)
    ax_f = fig.add_subplot(grid[2, 0], sharex=ax_v)
    ax_m = fig.add_subplot(grid[:, 1])
    first = next(iter(traces.values()))
    ax_v.plot(first["time_s"], first["ref_speed_mps"] * 3.6, color="lightgrey", lw=3, label="trace")
    bsfc_axes(ax_m, engine_map)
    colors = ("tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple")
    for (label, tr), color in zip(traces.items(), colors, strict=False):
        t = tr["time_s"]
        ax_v.plot(t, tr["speed_mps"] * 3.6, color=color, lw=1.0, label=label)
        ax_u.plot(t, tr["throttle"], color=color, lw=0.8, label=f"{label} throttle")
        ax_u.plot(t, tr["valve"], color=color, lw=0.8, ls=":", label=f"{label} valve 17")
        ax_f.plot(t, np.cumsum(tr["fuel_g"]), color=color, label=label)
        ax_m.scatter(tr["engine_speed_rad_s"] * RAD_S_TO_RPM, tr["engine_torque_nm"], s=2, color=color, alpha=0.3,
                     label=label)  # fmt: skip
    ax_v.set_ylabel("speed (km/h)")
    ax_u.set_ylabel("throttle, valve 17 (dotted)")
    ax_u.set_ylim(-0.05, 1.05)
    ax_f.set_ylabel("cumulative fuel (g)")
    ax_f.set_xlabel("time (s)")
    for ax in (ax_v, ax_u, ax_f):
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="upper left")
    ax_m.set_title("engine operating points on the BSFC map (g/kWh)", fontsize=9)
    ax_m.legend(fontsize=7, markerscale=4)
    fig.suptitle(title)
    return _save(fig, path)


def drivetrain_figure(
    traces: Mapping[str, Mapping[str, np.ndarray]],
    engine_map: EngineMap,
    title: str,
    path: str | Path,
) -> Path:
    """Drives with different drivetrains (label -> trace of :func:`hmv_gym.protocol.drivetrains.trace`) in one PNG.

    Left: speed, throttle, overall ratio and cumulative fuel against time; right: one BSFC map per
    drivetrain with its engine's operating points (each point one control step).
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from hmv_gym.envs.render import bsfc_axes

    n = len(traces)
    fig = plt.figure(figsize=(15, max(8.0, 3.6 * n)))
    outer = fig.add_gridspec(1, 2, width_ratios=(1.5, 1.0))
    left = outer[0, 0].subgridspec(3, 1)
    right = outer[0, 1].subgridspec(n, 1)
    ax_v = fig.add_subplot(left[0, 0])
    ax_u = fig.add_subplot(left[1, 0], sharex=ax_v)
    ax_f = fig.add_subplot(left[2, 0], sharex=ax_v)
    first = next(iter(traces.values()))
    ax_v.plot(first["time_s"], first["ref_speed_mps"] * 3.6, color="lightgrey", lw=3, label="trace")
    colors = ("tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple")
    for k, ((label, tr), color) in enumerate(zip(traces.items(), colors, strict=False)):
        t = tr["time_s"]
        ax_v.plot(t, tr["speed_mps"] * 3.6, color=color, lw=1.0, label=label)
        ax_u.plot(t, tr["engine_speed_rad_s"] * RAD_S_TO_RPM, color=color, lw=0.8, label=f"{label} engine speed")
        ax_f.plot(t, np.cumsum(tr["fuel_g"]), color=color, label=label)
        ax_m = fig.add_subplot(right[k, 0])
        bsfc_axes(ax_m, engine_map)
        ax_m.scatter(tr["engine_speed_rad_s"] * RAD_S_TO_RPM, tr["engine_torque_nm"], s=2, color=color, alpha=0.3)
        ax_m.text(0.99, 0.03, f"{label}: operating points on the BSFC map (g/kWh)", transform=ax_m.transAxes,
                  ha="right", va="bottom", fontsize=8, color=color, backgroundcolor="white")  # fmt: skip
        if k < n - 1:
            ax_m.set_xlabel("")
    ax_v.set_ylabel("speed (km/h)")
    ax_u.set_ylabel("engine speed (rpm)")
    ax_f.set_ylabel("cumulative fuel (g)")
    ax_f.set_xlabel("time (s)")
    for ax in (ax_v, ax_u, ax_f):
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="upper left")
    fig.suptitle(title)
    return _save(fig, path)


def oracle_figure(data: Mapping, cycle: Any, config: Any, path: str | Path) -> Path:
    """The oracle's plan, its replay and the passive drive of ``cycle`` (speed, throttle, valve, BSFC map)."""
    from hmv_gym.oracle import recorded_drives
    from hmv_gym.physics.engine import load_engine_map
    from hmv_gym.physics.params import load_params

    traces = recorded_drives(dict(data), cycle, config)
    p = load_params(config)
    fair_replay = data["replay_fair"]["fair_fuel_l_per_100km"]
    title = (f"{data['cycle']} ({data.get('track', 'regulatory')}), fair fuel: bound "
             f"{data['bound_fuel_l_per_100km']:.2f}, replay {fair_replay:.2f} L/100 km (raw "
             f"{data['replay']['fuel_l_per_100km']:.2f}); passive against the oracle's replay")  # fmt: skip
    out = episode_figure(traces, load_engine_map(p.engine.fuel_map_csv, p.engine.curves_csv), title, path)
    return out
