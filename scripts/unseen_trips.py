"""Agents on unseen trips as a new user meets them: synthesised GPS logs, imported, driven by passive and PPO.

Usage:  python scripts/unseen_trips.py [--agent ppo] [--out docs/unseen_trips.md] [--trips 7]

Real-world trips are not in this repository. This script makes logs that behave like them, from the
Markov chain of :mod:`hmv_gym.synthetic` (seeds 900 and up, which neither training nor the leaderboard
uses), 3 to 200 km long, and spoils them the way a phone or a GPS logger does:

* speed noise: Gaussian, 0.3 m/s (1.1 km/h) standard deviation while moving, and a static hold that
  reports 0 below 0.5 m/s, as GPS receivers do at rest;
* lost fixes while moving: a few windows of 3 to 40 s with no rows;
* parking: one to three hours without rows at some stops (between trips);
* timestamps (ISO 8601) instead of seconds, speed in km/h, and columns the env does not read
  (latitude, longitude, satellites).

The Markov trips share their statistics with the training data, so four more trips, spoiled the
same way, are driven in styles the chain rarely or never produces (:func:`styled_speeds`; seeds
950-953): a traffic jam (crawling at 5-20 km/h with stops, 30 min), a fast motorway (90-140
km/h, an hour), a gentle driver (to 30-50 km/h at 0.3-0.6 m/s², 30 min) and a brisk one (to
35-60 km/h at 2-3 m/s², 30 min).

Each log is imported with :func:`hmv_gym.cycles.from_log` (the defaults of ``hmv-gym cycles import``)
and driven by the passive baseline and by the agent; the table says whether the agent is dearer than
passive and how long each spent outside the band. A second table drives the same logs imported with
the speed smoothed (``--smooth-s 5``): the imported noise asks for accelerations no car follows, and
how much of a saving is chasing less of it shows only on the smoothed trace.
"""

from __future__ import annotations

import argparse
import sys
from collections import Counter
from datetime import datetime, timedelta, timezone
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
GPS_NOISE_M_S = 0.3
STATIC_HOLD_M_S = 0.5
FIRST_SEED = 900
DURATIONS_S = (300.0, 900.0, 1800.0, 3600.0, 5400.0, 7200.0, 10800.0, 18000.0)  # 4 to 200 km
STYLES = (("jam", 1800.0), ("motorway", 3600.0), ("gentle", 1800.0), ("brisk", 1800.0))
FIRST_STYLE_SEED = 950
SMOOTH_S = 5  # the second table's import: --smooth-s 5


def styled_speeds(style: str, seed: int, duration_s: float) -> np.ndarray:
    """A 1 Hz speed trace (m/s) of one driving style of :data:`STYLES`, from rest to rest.

    Ramps at a constant acceleration between speeds drawn for the style, holds with a slow
    sinusoidal wobble, and stops; after ``duration_s`` it comes to rest at the style's gentlest
    deceleration and stands for 10 s.
    """
    rng = np.random.default_rng(seed)
    v = [0.0]

    def ramp(to: float, accel: float) -> None:
        while abs(v[-1] - to) > 1e-9:
            v.append(v[-1] + float(np.sign(to - v[-1])) * min(accel, abs(to - v[-1])))

    def hold(n: int, wobble: float = 0.0) -> None:
        base, phase = v[-1], float(rng.uniform(0.0, 2.0 * np.pi))
        v.extend(
            max(base + wobble * float(np.sin(phase + k / 20.0) - np.sin(phase)), 0.0) for k in range(1, int(n) + 1)
        )

    if style not in dict(STYLES):
        raise ValueError(f"style {style!r}: expected one of {[s for s, _ in STYLES]}")
    if style == "motorway":
        ramp(float(rng.uniform(31.0, 36.0)), float(rng.uniform(0.8, 1.5)))
    while len(v) < duration_s:
        if style == "jam":
            ramp(float(rng.uniform(1.5, 5.5)), float(rng.uniform(0.4, 1.0)))
            hold(int(rng.integers(3, 25)), 0.3)
            ramp(0.0, float(rng.uniform(0.5, 1.2)))
            hold(int(rng.integers(2, 30)))
        elif style == "motorway":
            hold(int(rng.integers(60, 300)), 0.6)
            ramp(float(np.clip(v[-1] + rng.uniform(-6.0, 4.0), 25.0, 37.0)), float(rng.uniform(0.2, 0.6)))
        elif style == "gentle":
            ramp(float(rng.uniform(8.0, 14.0)), float(rng.uniform(0.3, 0.6)))
            hold(int(rng.integers(20, 90)), 0.3)
            ramp(0.0, float(rng.uniform(0.4, 0.8)))
            hold(int(rng.integers(10, 40)))
        else:  # brisk
            ramp(float(rng.uniform(10.0, 17.0)), float(rng.uniform(2.0, 3.0)))
            hold(int(rng.integers(5, 30)), 0.5)
            ramp(0.0, float(rng.uniform(2.0, 3.0)))
            hold(int(rng.integers(5, 20)))
    ramp(0.0, {"jam": 0.5, "motorway": 0.4, "gentle": 0.4, "brisk": 2.0}[style])
    hold(10)
    return np.array(v)


def gps_log(seed: int, duration_s: float, path: Path, style: str | None = None) -> dict[str, float]:
    """Write a spoiled log of a synthetic trip (a Markov trip, or ``style``'s) to ``path``; returns what was done."""
    from hmv_gym import synthetic

    if style is None:
        v = synthetic.generate(seed, duration_s=duration_s, max_grade=0.0, name=f"trip_{seed}").speed_mps.copy()
    else:
        v = styled_speeds(style, seed, duration_s)
    km = float(v.sum()) / 1000.0  # 1 Hz
    rng = np.random.default_rng(seed)
    moving = v > 0.0
    v = np.where(moving, np.maximum(v + rng.normal(0.0, GPS_NOISE_M_S, v.size), 0.0), 0.0)
    v[v < STATIC_HOLD_M_S] = 0.0
    keep = np.ones(v.size, dtype=bool)
    lost = 0
    for _ in range(max(1, int(duration_s // 900))):  # a lost fix every quarter hour or so
        k = int(rng.integers(0, v.size))
        if moving[k]:
            n = int(rng.integers(3, 41))
            keep[k : k + n] = False
            lost += n
    t = np.arange(v.size, dtype=float)
    # the first second k of each stop of 2 s or more: the gap goes between k and k + 1, both at rest
    stops = 1 + np.flatnonzero(moving[:-3] & ~moving[1:-2] & ~moving[2:-1] & keep[1:-2] & keep[2:-1])
    parked = 0.0
    for k in rng.choice(stops, size=min(len(stops), 1 + int(duration_s // 3600)), replace=False) if stops.size else []:
        pause = float(rng.uniform(3600.0, 3 * 3600.0))
        t[k + 1 :] += pause
        parked += pause
    start = datetime(2026, 6, 1, 7, 30, tzinfo=timezone.utc)
    lines = ["timestamp,latitude,longitude,speed_kmh,satellites"]
    for k in np.flatnonzero(keep):
        stamp = (start + timedelta(seconds=float(t[k]))).isoformat()
        lines.append(f"{stamp},{48.1 + 1e-5 * k:.6f},{11.5 + 1e-5 * k:.6f},{3.6 * v[k]:.2f},{int(rng.integers(5, 13))}")
    path.write_text("\n".join(lines) + "\n")
    return {"km": km, "lost_s": float(lost), "parked_h": parked / 3600.0}


def summary(tally: Counter[str], trips: int, lead: str = "The agent") -> str:
    """The sentence under a table: how often the agent was dearer or outside the band longer than passive."""
    valid = trips - tally["baseline_invalid"]
    return (f"{lead} is dearer than passive on {tally['worse']} of the {valid} trips the passive baseline drives "
            f"validly and spends longer outside the band on {tally['outside']} of {trips}; the passive baseline itself "
            f"is invalid on {tally['baseline_invalid']}.")  # fmt: skip


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--agent", default="ppo", help="an agent as hmv-gym evaluate takes it (default: ppo)")
    parser.add_argument("--trips", type=int, default=len(DURATIONS_S))
    parser.add_argument("--out", type=Path, default=ROOT / "docs" / "unseen_trips.md")
    parser.add_argument("--work", type=Path, default=ROOT / ".unseen_trips", help="where the logs are written")
    args = parser.parse_args(argv)
    if not 1 <= args.trips <= len(DURATIONS_S):
        parser.error(f"--trips {args.trips}: expected 1 to {len(DURATIONS_S)}")

    from hmv_gym import cycles
    from hmv_gym.cli import _agent
    from hmv_gym.fileio import write_atomic
    from hmv_gym.protocol.leaderboard import Agent, _episode, feasible
    from hmv_gym.protocol.versioning import git_commit

    agent = _agent(args.agent)
    passive = Agent("passive", "passive")
    args.work.mkdir(parents=True, exist_ok=True)

    def compare(csv: Path) -> tuple[str, dict[str, bool]]:
        """Passive and the agent on one cycle: the table cells from passive's fuel on, and what they count."""
        p = _episode(passive, str(csv), 0)
        a = _episode(agent, str(csv), 0)
        change = 100.0 * (a["fuel_l_per_100km"] - p["fuel_l_per_100km"]) / p["fuel_l_per_100km"]
        (ok_p, why_p), (ok_a, why_a) = feasible(p), feasible(a)
        cells = (
            f"{p['fuel_l_per_100km']:.2f} | {a['fuel_l_per_100km']:.2f} | "
            f"{change:+.2f} % | {p['j2951']['EER']:+.2f} / {a['j2951']['EER']:+.2f} | "
            f"{p['time_outside_band_s']:.1f} / {a['time_outside_band_s']:.1f} | "
            f"{'yes' if ok_p else 'no: ' + why_p} / {'yes' if ok_a else 'no: ' + why_a} |"
        )
        # against an invalid baseline drive no fuel change means anything
        counts = {"worse": ok_p and change > 0.0, "outside": a["time_outside_band_s"] > p["time_outside_band_s"],
                  "baseline_invalid": not ok_p}  # fmt: skip
        return cells, counts

    rows, smooth_rows = [], []
    tally: Counter[str] = Counter()
    smooth_tally: Counter[str] = Counter()
    trips = [(FIRST_SEED + i, DURATIONS_S[i], None) for i in range(args.trips)]
    trips += [(FIRST_STYLE_SEED + i, d, style) for i, (style, d) in enumerate(STYLES)]
    for seed, duration_s, style in trips:
        name = f"trip_{seed}" + (f" ({style})" if style else "")
        log = args.work / f"trip_{seed}.csv"
        made = gps_log(seed, duration_s, log, style)
        (cycle,), report = cycles.from_log(log)
        cells, counts = compare(cycles.write_csv(cycle, args.work / f"trip_{seed}_cycle.csv"))
        tally.update(counts)
        rows.append(
            f"| {name} | {made['km']:.1f} | {report.gaps_filled} ({made['lost_s']:.0f} s lost) | "
            f"{report.parkings} ({made['parked_h']:.1f} h) | {cells}"
        )
        (smooth,), smooth_report = cycles.from_log(log, smooth_s=SMOOTH_S)
        cells, counts = compare(cycles.write_csv(smooth, args.work / f"trip_{seed}_smooth_cycle.csv"))
        smooth_tally.update(counts)
        smooth_rows.append(f"| {name} | {smooth_report.smooth_rms_kmh:.2f} | {smooth.distance_m / 1e3:.1f} | {cells}")
        print(rows[-1], smooth_rows[-1], sep="\n", file=sys.stderr)
    text = "\n".join(
        [
            "# Agents on unseen trips",
            "",
            f"Generated by `python scripts/unseen_trips.py --agent {args.agent}` at commit `{git_commit()}`; "
            "do not edit by hand.",
            "",
            "Synthesised GPS logs (the script's docstring: Markov-chain trips from seeds no training or evaluation "
            "uses, and four trips in driving styles the chain rarely produces: a traffic jam, a fast motorway, a "
            "gentle and a brisk driver; "
            f"speed noise {GPS_NOISE_M_S} m/s, static hold below {STATIC_HOLD_M_S} m/s, lost fixes, hours of parking, "
            "timestamps and extra columns), imported with `hmv_gym.cycles.from_log` as `hmv-gym cycles import` "
            "does, driven by the passive baseline and the agent.",
            "",
            "| trip | km | gaps filled | parkings | passive L/100 km | agent L/100 km | change "
            "| EER % (passive / agent) | outside band s (passive / agent) | valid (passive / agent) |",
            "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
            *rows,
            "",
            summary(tally, len(trips)),
            "",
            f"The same logs imported with the speed smoothed (`hmv-gym cycles import --smooth-s {SMOOTH_S}`: a centred "
            f"moving average over {SMOOTH_S} s, stops kept), so that neither driver chases the GPS noise:",
            "",
            "| trip | speed change by smoothing, RMS km/h | km | passive L/100 km | agent L/100 km | change "
            "| EER % (passive / agent) | outside band s (passive / agent) | valid (passive / agent) |",
            "|---|---:|---:|---:|---:|---:|---:|---:|---:|",
            *smooth_rows,
            "",
            summary(smooth_tally, len(trips), "On the smoothed traces the agent"),
            "",
            "EER is SAE J2951's energy economy rating: the tractive energy per km driven against the trace's; a "
            "negative EER is fuel saved by driving below the trace inside the band (docs/agents.md).",
            "",
        ]
    )
    write_atomic(args.out, text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
