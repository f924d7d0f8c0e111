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


class Dashboard:
    """The dashboard of one env: one figure, its still parts drawn once, the moving ones blitted per frame.

    The axes keep fixed ranges (the whole cycle in time, the trace's top speed, the engine's speed
    range, 0 to the relief pressure, ambient to above the oil's limit), so the frame, the ticks, the
    BSFC map and the trace are drawn once into a background; each :meth:`frame` restores it and draws
    the lines, the operating points and the title over it. That is what lets ``rgb_array`` keep up
    with the declared ``render_fps`` (``benchmarks/bench_render.py``); a figure rebuilt per frame,
    its contours recomputed, took 0.6 s.
    """

    def __init__(self, engine_map: Any, params: Any, cycle: Any) -> None:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        self.fig = Figure(figsize=(11, 7), dpi=80)  # not pyplot's: drawn off screen, never left open
        self.canvas = FigureCanvasAgg(self.fig)
        axes = self.fig.subplots(2, 2)
        span = (0.0, max(float(cycle.duration_s), 1.0))
        ax = axes[0, 0]
        ax.plot(cycle.time_s, cycle.speed_mps * 3.6, color="lightgrey", lw=3, label="trace")
        (self.car,) = ax.plot([], [], color="tab:blue", lw=1.2, label="car")
        ax.set_xlim(*span)
        ax.set_ylim(0.0, max(float(cycle.speed_mps.max()) * 3.6 * 1.1, 10.0))
        ax.set_ylabel("speed (km/h)")
        ax.legend(loc="upper left", fontsize=8)
        ax2 = ax.twinx()
        (self.throttle,) = ax2.plot([], [], color="tab:green", lw=0.8, label="throttle")
        (self.valve,) = ax2.plot([], [], color="tab:red", lw=0.8, label="valve 17")
        ax2.set_ylim(-0.05, 1.05)
        ax2.legend(loc="upper right", fontsize=8)
        ax = axes[0, 1]
        bsfc_axes(ax, engine_map)
        (self.points,) = ax.plot([], [], ls="", marker=".", ms=2, color="tab:blue", alpha=0.4)
        (self.point,) = ax.plot([], [], ls="", marker="o", ms=6, color="tab:red", label="now")
        ax.legend(loc="upper right", fontsize=8)
        ax.set_title("engine operating points", fontsize=9)
        ax = axes[1, 0]
        (self.engine,) = ax.plot([], [], label="engine")
        (self.carrier,) = ax.plot([], [], label="carrier")
        ax.set_xlim(*span)
        ax.set_ylim(-100.0, float(engine_map.curve_speed_rad_s[-1]) * RAD_S_TO_RPM * 1.05)
        ax.set_ylabel("speed (rpm)")
        ax.legend(fontsize=8, loc="upper left")
        ax = axes[1, 1]
        (self.p1,) = ax.plot([], [], label="p1")
        (self.p2,) = ax.plot([], [], label="p2", ls="--")
        ax.set_xlim(*span)
        ax.set_ylim(-0.5, params.hydraulics.relief_pressure_pa / 1e6 * 1.1)
        ax.set_ylabel("pressure (MPa)")
        oil_ax = ax.twinx()
        (self.oil,) = oil_ax.plot([], [], color="tab:brown", lw=1, label="oil")
        oil_ax.set_ylim(
            params.thermal.ambient_temp_k - ZERO_CELSIUS_K - 5.0, params.thermal.max_temp_k - ZERO_CELSIUS_K + 15.0
        )
        oil_ax.set_ylabel("oil (°C)")
        lines = [self.p1, self.p2, self.oil]
        ax.legend(lines, [line.get_label() for line in lines], loc="upper left", fontsize=8)
        for ax in (axes[1, 0], axes[1, 1]):
            ax.set_xlabel("time (s)")
        self.title = self.fig.suptitle(f"HMVariator-v0 on {cycle.name}: t = 0000.0 s", fontsize=10)
        self.fig.tight_layout()
        self.moving = [self.throttle, self.valve, self.car, self.points, self.point, self.engine, self.carrier,
                       self.p1, self.p2, self.oil, self.title]  # fmt: skip
        for artist in self.moving:
            artist.set_animated(True)
        self.name = cycle.name
        self.canvas.draw()  # everything but the moving artists
        self.background = self.canvas.copy_from_bbox(self.fig.bbox)

    def frame(self, history: np.ndarray) -> np.ndarray:
        """RGB image (H, W, 3, uint8) of an episode so far; ``history`` rows as in ``HMVariatorEnv._record``."""
        h = history.reshape(-1, 11)
        t = h[:, 0]
        self.car.set_data(t, h[:, 1] * 3.6)
        self.throttle.set_data(t, h[:, 9])
        self.valve.set_data(t, h[:, 10])
        self.points.set_data(h[:, 3] * RAD_S_TO_RPM, h[:, 4])
        self.point.set_data(h[-1:, 3] * RAD_S_TO_RPM, h[-1:, 4])
        self.engine.set_data(t, h[:, 3] * RAD_S_TO_RPM)
        self.carrier.set_data(t, h[:, 5] * RAD_S_TO_RPM)
        self.p1.set_data(t, h[:, 6] / 1e6)
        self.p2.set_data(t, h[:, 7] / 1e6)
        self.oil.set_data(t, h[:, 8] - ZERO_CELSIUS_K)
        self.title.set_text(f"HMVariator-v0 on {self.name}: t = {float(t[-1]) if t.size else 0.0:.1f} s")
        self.canvas.restore_region(self.background)
        for artist in self.moving:
            self.fig.draw_artist(artist)
        return np.asarray(self.canvas.buffer_rgba())[:, :, :3].copy()


def has_display() -> bool:
    """Whether matplotlib can open a window here (an interactive backend, or a display it can choose one for)."""
    import matplotlib

    backend = matplotlib.get_backend().lower()
    if backend == "agg" or backend.startswith("module://"):
        return False
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")) or sys.platform in ("darwin", "win32")


_WARNED = False


def no_display_notice() -> None:
    """Say once on stderr that ``render_mode='human'`` has no display here, so it shows (and writes) nothing."""
    global _WARNED
    if not _WARNED:
        _WARNED = True
        print("HMVariator-v0: render_mode='human' needs a display and there is none (DISPLAY and WAYLAND_DISPLAY "
              "are unset, or matplotlib's backend is not interactive), so no frame is shown; "
              "render_mode='rgb_array' returns the frames as images", file=sys.stderr)  # fmt: skip


def show(image: np.ndarray) -> None:
    """Show the image in the dashboard's window (:func:`has_display` must hold)."""
    plt = _pyplot()
    plt.figure("HMVariator-v0")
    plt.clf()
    plt.imshow(image)
    plt.axis("off")
    plt.pause(0.001)
