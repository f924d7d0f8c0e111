"""Figures of episodes: speed trace, throttle and valve 17, operating points on the BSFC map, fuel."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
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


def pareto_front(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Indices of the points no other point beats on both ``x`` and ``y`` (both smaller is better), by ``x``."""
    order = np.lexsort((y, x))
    front, best = [], np.inf
    for i in order:
        if y[i] < best:
            front.append(i)
            best = y[i]
    return np.array(front, dtype=np.int64)


def designs_figure(records: Sequence[Mapping[str, Any]], names: Sequence[str], cycles: Sequence[str], title: str,
                   path: str | Path) -> Path:  # fmt: skip
    """A design study (:func:`hmv_gym.designs.run`'s rows): fuel against each swept parameter, and its Pareto front.

    One panel per parameter: every design's fuel on every cycle (invalid designs as grey crosses), with the
    automatic (dashed) and the CVT (dotted) on the same car as lines (where the study has several cars, on the
    panels of the car's parameters only, at each car's value). The last panel: the fuel averaged over
    the cycles (designs valid on all of them) against 0-100 km/h, with the front no design beats on both.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    colours = dict(zip(cycles, plt.rcParams["axes.prop_cycle"].by_key()["color"], strict=False))
    variator = [r for r in records if r["drivetrain"] == "variator"]
    refs = [r for r in records if r["drivetrain"] != "variator"]
    panels = len(names) + 1
    cols = min(panels, 3)
    rows = -(-panels // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(5.0 * cols, 3.8 * rows), squeeze=False)
    valid_fuel = [r["fuel_l_per_100km"] for r in records if r["valid"]]
    top = 1.15 * max(valid_fuel) if valid_fuel else None  # an invalid drive far above (a stall) is drawn at the top
    for ax, name in zip(axes.flat, names, strict=False):
        for c in cycles:
            ok = [r for r in variator if r["cycle"] == c and r["valid"]]
            bad = [r for r in variator if r["cycle"] == c and not r["valid"]]
            ax.plot([r[name] for r in ok], [r["fuel_l_per_100km"] for r in ok], ".", color=colours[c], ms=4,
                    alpha=0.6, label=c)  # fmt: skip
            if bad:
                at_top = [min(r["fuel_l_per_100km"], top) if top else r["fuel_l_per_100km"] for r in bad]
                ax.plot([r[name] for r in bad], at_top, "x", color="0.6", ms=4)
            for drivetrain, style in (("automatic", "--"), ("cvt", ":")):
                mine = [r for r in refs if r["cycle"] == c and r["drivetrain"] == drivetrain]
                if mine and mine[0].get(name) is not None:  # a car parameter: the reference at each car's value
                    mine = sorted(mine, key=lambda r: r[name])
                    ax.plot([r[name] for r in mine], [r["fuel_l_per_100km"] for r in mine], style, color=colours[c])
                elif len(mine) == 1:  # one car: its reference as a line across (with several, see the car panels)
                    ax.axhline(mine[0]["fuel_l_per_100km"], ls=style, color=colours[c], lw=1)
        ax.set_xlabel(name)
        ax.set_ylabel("fuel (L/100 km)")
        if top:
            ax.set_ylim(0.9 * min(valid_fuel), 1.02 * top)
        ax.grid(alpha=0.3)
    axes.flat[0].plot([], [], "x", color="0.6", label="invalid (far above: at the top)")
    axes.flat[0].plot([], [], "--", color="k", lw=1, label="automatic")
    axes.flat[0].plot([], [], ":", color="k", lw=1, label="CVT")
    axes.flat[0].legend(fontsize=7)
    ax = axes.flat[len(names)]
    by_design: dict[Any, list[Mapping[str, Any]]] = {}
    for r in records:
        by_design.setdefault(r["design"], []).append(r)
    points: dict[Any, tuple[float, float, str]] = {
        d: (rs[0]["t_0_100_s"], float(np.mean([r["fuel_l_per_100km"] for r in rs])), rs[0]["drivetrain"])
        for d, rs in by_design.items() if all(r["valid"] for r in rs) and len(rs) == len(cycles)
        and rs[0]["t_0_100_s"] is not None and np.isfinite(rs[0]["t_0_100_s"])}  # fmt: skip
    designs = [p for p in points.values() if p[2] == "variator"]
    if designs:
        x = np.array([p[0] for p in designs])
        y = np.array([p[1] for p in designs])
        ax.plot(x, y, ".", color="0.5", ms=4, alpha=0.6, label="variator designs")
        front = pareto_front(x, y)
        ax.step(x[front], y[front], "-", where="post", color="C3", label="Pareto front")
    for drivetrain, marker in (("automatic", "s"), ("cvt", "^")):
        at = [p for p in points.values() if p[2] == drivetrain]
        if at:
            ax.plot([p[0] for p in at], [p[1] for p in at], marker, color="k", label=drivetrain)
    ax.set_xlabel("0-100 km/h (s)")
    ax.set_ylabel(f"fuel, mean of {len(cycles)} cycle(s) (L/100 km)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    for extra in list(axes.flat)[panels:]:
        extra.set_visible(False)
    fig.suptitle(title, fontsize=10)
    return _save(fig, path)
