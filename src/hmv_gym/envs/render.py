"""The dashboard image of ``render()``: matplotlib is imported here only, when rendering."""

from __future__ import annotations

import os
import sys
from typing import Any

import numpy as np

from hmv_gym.units import RAD_S_TO_RPM, ZERO_CELSIUS_K


def _pyplot() -> Any:
    try:
        import matplotlib
    except ImportError as exc:  # pragma: no cover - matplotlib is a core dependency
        raise ImportError("rendering needs matplotlib: pip install matplotlib") from exc
    if matplotlib.get_backend().lower() not in ("agg", "module://matplotlib_inline.backend_inline"):
        import os

        if not os.environ.get("DISPLAY") and not os.environ.get("WAYLAND_DISPLAY"):
            matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def bsfc_axes(ax: Any, engine_map: Any) -> None:
    """Draw the engine's BSFC map (g/kWh) and its full-load curve on ``ax`` (rpm, N·m)."""
    n = np.linspace(engine_map.curve_speed_rad_s[0], engine_map.curve_speed_rad_s[-1], 80)
    t = np.linspace(5.0, float(engine_map.wot_torque_nm.max()) + 5.0, 60)
    nn, tt = np.meshgrid(n, t, indexing="ij")
    bsfc = engine_map.bsfc_g_kwh(nn, tt)
    bsfc = np.where(tt <= engine_map.wot(nn), bsfc, np.nan)
    cs = ax.contour(nn * RAD_S_TO_RPM, tt, bsfc, levels=[240, 250, 260, 280, 300, 350, 400, 500], colors="grey",
                    linewidths=0.7)  # fmt: skip
    ax.clabel(cs, fontsize=7, fmt="%d")
    ax.plot(engine_map.curve_speed_rad_s * RAD_S_TO_RPM, engine_map.wot_torque_nm, "k-", lw=1.2)
    ax.plot(engine_map.curve_speed_rad_s * RAD_S_TO_RPM, engine_map.motoring_torque_nm, "k:", lw=1.0)
    ax.set_xlabel("engine speed (rpm)")
    ax.set_ylabel("engine torque (N·m)")


def dashboard(history: np.ndarray, engine_map: Any, params: Any, cycle: Any) -> np.ndarray:
    """RGB image (H, W, 3, uint8) of an episode so far; ``history`` rows as in ``HMVariatorEnv._record``."""
    plt = _pyplot()
    fig, axes = plt.subplots(2, 2, figsize=(11, 7), dpi=80)
    h = history.reshape(-1, 11)
    t = h[:, 0]
    ax = axes[0, 0]
    ax.plot(cycle.time_s, cycle.speed_mps * 3.6, color="lightgrey", lw=3, label="trace")
    ax.plot(t, h[:, 1] * 3.6, color="tab:blue", lw=1.2, label="car")
    if t.size:
        ax.set_xlim(max(0.0, t[-1] - 120.0), max(t[-1], 1.0) + 10.0)
    ax.set_ylabel("speed (km/h)")
    ax.legend(loc="upper left", fontsize=8)
    ax2 = ax.twinx()
    ax2.plot(t, h[:, 9], color="tab:green", lw=0.8, label="throttle")
    ax2.plot(t, h[:, 10], color="tab:red", lw=0.8, label="valve 17")
    ax2.set_ylim(-0.05, 1.05)
    ax2.legend(loc="upper right", fontsize=8)
    bsfc_axes(axes[0, 1], engine_map)
    axes[0, 1].scatter(h[:, 3] * RAD_S_TO_RPM, h[:, 4], s=3, c=t, cmap="viridis")
    axes[0, 1].set_title("engine operating points", fontsize=9)
    ax = axes[1, 0]
    ax.plot(t, h[:, 3] * RAD_S_TO_RPM, label="engine")
    ax.plot(t, h[:, 5] * RAD_S_TO_RPM, label="carrier")
    ax.set_ylabel("speed (rpm)")
    ax.legend(fontsize=8)
    ax = axes[1, 1]
    ax.plot(t, h[:, 6] / 1e6, label="p1")
    ax.plot(t, h[:, 7] / 1e6, label="p2", ls="--")
    ax.set_ylabel("pressure (MPa)")
    ax.legend(loc="upper left", fontsize=8)
    ax2 = ax.twinx()
    ax2.plot(t, h[:, 8] - ZERO_CELSIUS_K, color="tab:brown", lw=1)
    ax2.set_ylabel("oil (°C)")
    for ax in (axes[1, 0], axes[1, 1]):
        ax.set_xlabel("time (s)")
    fig.suptitle(f"HMVariator-v0 on {cycle.name}: t = {t[-1] if t.size else 0.0:.1f} s", fontsize=10)
    fig.tight_layout()
    fig.canvas.draw()
    image = np.asarray(fig.canvas.buffer_rgba())[:, :, :3].copy()
    plt.close(fig)
    return image


_SAVED_TO: set[str] = set()


def show(image: np.ndarray, path: str = "hmvariator.png") -> None:
    """Show the image in a window, or save it to ``path`` where there is no display (saying so once)."""
    plt = _pyplot()
    import matplotlib

    if matplotlib.get_backend().lower() == "agg":
        plt.imsave(path, image)
        where = os.path.abspath(path)
        if where not in _SAVED_TO:
            _SAVED_TO.add(where)
            print(f"HMVariator-v0: no display; render_mode='human' saves each frame to {where}", file=sys.stderr)
        return
    plt.figure("HMVariator-v0")
    plt.clf()
    plt.imshow(image)
    plt.axis("off")
    plt.pause(0.001)
