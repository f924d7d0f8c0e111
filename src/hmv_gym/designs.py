"""Design sweeps of the passive variator: ``hmv-gym designs`` and docs/designs.md.

A *study* is a list of designs (points in a space of parameters: a grid, or a Latin-hypercube
sample over ranges) driven by the passive driver over one or more cycles, with the automatic and
the CVT on the same car as reference rows. Each design is the base config with the point's values
set; a parameter is a config key (``variator.i78``, or ``final_drive_ratio`` when the key is in one
section only) or one of the :data:`DERIVED` parameters (``variator.k``, ``engine.size_scale``, ...).

:func:`run` drives the designs in chunks, each chunk one compiled call
(:func:`hmv_gym.protocol.evaluation.passive_drives`, bit for bit what ``hmv-gym simulate`` gives for
that design) plus a full-throttle launch of every design at once (:func:`acceleration_times`). Each
finished chunk is appended to a journal beside the table, so an interrupted study continues where it
stopped and recomputes nothing; the finished table is written in the order of the designs, so the
same study gives the same file, byte for byte, locally or spread over a Ray cluster (``address``).
"""

from __future__ import annotations

import csv
import dataclasses
import difflib
import io
import itertools
import json
import math
import os
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from hmv_gym import __version__
from hmv_gym import cycles as cycles_mod
from hmv_gym.fileio import atomic_path, write_atomic
from hmv_gym.physics.engine import load_engine_map
from hmv_gym.physics.params import PowertrainParams, load_params
from hmv_gym.units import RAD_S_TO_RPM

DERIVED: dict[str, str] = {
    "variator.k": "the ratio K = i14 (v_gm / v_gh) i78 under drive torque, set through i78",
    "variator.displacement_scale": "both machines' displacements times this (v_gm / v_gh, so K, kept)",
    "variator.machine_loss_scale": "every loss of the pump and the motor times this (Coulomb torque loss, viscous "
    "friction, leakage); 0: ideal machines",
    "engine.size_scale": "the engine's displacement times this: full-load and motoring torque, fuel flow and "
    "inertia scaled at the same speed and mean effective pressure (a first-order resize: the same BSFC against "
    "BMEP, so no extra heat loss charged to a smaller engine)",
}
"""Parameters that are not one config key: name -> what setting it does."""

MACHINE_LOSS_KEYS = (("variator", "pump_torque_loss"), ("variator", "motor_torque_loss"),
                     ("variator", "pump_viscous_nm_s"), ("variator", "motor_viscous_nm_s"),
                     ("hydraulics", "pump_leak_m3_s_pa"), ("hydraulics", "motor_leak_m3_s_pa"))  # fmt: skip
"""The keys :data:`DERIVED` ``variator.machine_loss_scale`` scales."""

SWEPT_SECTIONS = ("engine", "variator", "hydraulics", "thermal", "vehicle")
"""The config sections whose numeric keys a study may set (the others are the reference drivetrains' or the
solver's, which every design of one batch shares)."""

CAR_SECTIONS = ("engine", "vehicle")
"""What makes a *car*: the reference drivetrains are driven on each car of a study (final drive excepted: theirs
is part of their own gearing)."""

SUMMARY_COLUMNS = (
    "fuel_l_per_100km", "fuel_mpg_us", "fuel_g", "co2_g_per_km", "distance_km", "target_distance_km", "duration_s",
    "completed", "stalled", "overheated", "time_outside_band_s", "time_outside_band_total_s", "max_oil_temp_c",
    "max_engine_rpm", "shifts", "steps", "j2951.ER", "j2951.DR", "j2951.EER", "j2951.ASCR", "j2951.IWR",
    "j2951.RMSSE_kmh", "drivability.rms_jerk_m_s3", "drivability.valve_strokes_per_km",
)  # fmt: skip
"""The episode summary's fields in the table, before its energy book (``energy.*``, every term, J)."""

ACCELERATION_LIMIT_S = 60.0
"""A design that has not reached 100 km/h this long after its launch has ``t_0_100_s`` = nan."""


# --- the parameters and the points ---------------------------------------------------------------------------


def base_config(config: Any = None) -> dict[str, Any]:
    """The variator on the car of ``config`` (a YAML path, a mapping or None), as a nested mapping."""
    params = load_params(config)
    return dataclasses.replace(params, drivetrain="variator").to_dict()


def resolve(name: str, base: Mapping[str, Any]) -> str:
    """The full name (``section.key``) of a parameter given as ``section.key`` or a key found in one section."""
    if name in DERIVED:
        return name
    for full in DERIVED:
        if name == full.split(".", 1)[1]:
            return full
    numeric = {f"{s}.{k}": v for s in SWEPT_SECTIONS for k, v in base[s].items()}
    if "." in name:
        section, key = name.split(".", 1)
        if section in base and section not in SWEPT_SECTIONS and isinstance(base[section], Mapping):
            raise ValueError(f"parameter {name!r}: the {section!r} section is not a variator design parameter (the "
                             f"sweepable sections are {list(SWEPT_SECTIONS)})")  # fmt: skip
        full = name
    else:
        found = [f for f in numeric if f.split(".", 1)[1] == name]
        if len(found) > 1:
            raise ValueError(f"parameter {name!r}: in several sections ({', '.join(found)}); name one")
        full = found[0] if found else name
    if full not in numeric:
        close = difflib.get_close_matches(name, [*numeric, *DERIVED], n=3, cutoff=0.6)
        hint = f"; did you mean {' or '.join(close)}?" if close else "; 'hmv-gym designs --list-parameters' lists them"
        raise ValueError(f"parameter {name!r}: not a parameter of the config or one of {list(DERIVED)}{hint}")
    value = numeric[full]
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"parameter {name!r}: {full} = {value!r} is not a number, so it cannot be swept")
    return full


def parse_values(spec: str, what: str, *, ranged: bool = False) -> tuple[float, ...]:
    """The values of ``A,B,C``, each item a number or ``LOW:HIGH:N`` (N evenly spaced); ``ranged``: ``LOW:HIGH``."""
    try:
        if ranged:
            low, high = (float(x) for x in spec.split(":"))
            values: tuple[float, ...] = (low, high)
        else:
            items: list[float] = []
            for item in spec.split(","):
                if ":" in item:
                    a, b, n = item.split(":")
                    if int(n) < 1:
                        raise ValueError
                    items += [float(x) for x in np.linspace(float(a), float(b), int(n))]
                else:
                    items.append(float(item))
            values = tuple(items)
    except ValueError:
        expected = "LOW:HIGH" if ranged else "LOW:HIGH:N (N >= 1 evenly spaced values), A,B,C or one value"
        raise ValueError(f"{what}: {spec!r} is not {expected}") from None
    if not all(math.isfinite(v) for v in values):
        raise ValueError(f"{what}: {spec!r} has a value that is not finite")
    if ranged and not values[0] < values[1]:
        raise ValueError(f"{what}: {spec!r}: expected LOW < HIGH")
    return values


def _split(item: str, what: str) -> tuple[str, str]:
    name, sep, spec = item.partition("=")
    if not sep or not name or not spec:
        raise ValueError(f"{what} {item!r}: expected NAME=VALUES, for example variator.k=1.5:3.0:16")
    return name.strip(), spec.strip()


def latin_hypercube(n: int, dims: int, seed: int) -> np.ndarray:
    """``n`` points in the unit cube, each axis cut into ``n`` strata with one point in each (McKay et al. 1979)."""
    rng = np.random.default_rng(seed)
    u = np.empty((n, dims))
    for d in range(dims):
        u[:, d] = (rng.permutation(n) + rng.random(n)) / n
    return u


@dataclass(frozen=True)
class Study:
    """What a design study drives: the parameters, one point per design, the cycles, the base car and the step."""

    names: tuple[str, ...]
    points: tuple[tuple[float, ...], ...]
    cycles: tuple[str, ...]
    base: Mapping[str, Any]
    dt: float = 0.1
    how: str = ""

    @classmethod
    def grid(cls, specs: Sequence[str], cycles: Sequence[str], config: Any = None, dt: float = 0.1) -> Study:
        """Every combination of ``NAME=VALUES`` items (the first name varies slowest)."""
        base = base_config(config)
        axes = _axes(specs, base, "--grid")
        points = tuple(itertools.product(*axes.values()))
        return cls._make(tuple(axes), points, cycles, base, dt, "grid " + " ".join(specs))

    @classmethod
    def sample(cls, ranges: Sequence[str], n: int, cycles: Sequence[str], config: Any = None, seed: int = 0,
               dt: float = 0.1) -> Study:  # fmt: skip
        """``n`` designs from a Latin hypercube over ``NAME=LOW:HIGH`` ranges, seeded."""
        if isinstance(n, bool) or not isinstance(n, int) or n < 1:
            raise ValueError(f"--sample {n!r}: expected a number of designs >= 1")
        base = base_config(config)
        axes = _axes(ranges, base, "--range", ranged=True)
        u = latin_hypercube(n, len(axes), seed)
        lows = np.array([v[0] for v in axes.values()])
        highs = np.array([v[1] for v in axes.values()])
        points = tuple(tuple(float(x) for x in row) for row in lows + u * (highs - lows))
        return cls._make(tuple(axes), points, cycles, base, dt, f"Latin hypercube of {n}, seed {seed}, " +
                         " ".join(ranges))  # fmt: skip

    @classmethod
    def _make(cls, names: tuple[str, ...], points: tuple[tuple[float, ...], ...], cycles: Sequence[str],
              base: Mapping[str, Any], dt: float, how: str) -> Study:  # fmt: skip
        if not cycles:
            raise ValueError("a study needs at least one cycle")
        for c in cycles:
            cycles_mod.load(c)  # an unknown cycle is an error now, not after the first chunk
        if len(set(cycles)) != len(cycles):
            raise ValueError(f"cycles {list(cycles)}: a cycle is named twice")
        study = cls(names, points, tuple(str(c) for c in cycles), base, float(dt), how)
        for n in range(len(points)):  # every design is a valid parameter set before any drive
            try:
                study.params(n)
            except ValueError as exc:
                raise ValueError(f"design {n} ({study.label(n)}): {exc}") from None
        return study

    def label(self, n: int) -> str:
        """``variator.k=2.0, vehicle.final_drive_ratio=2.4``."""
        return ", ".join(f"{name}={value:g}" for name, value in zip(self.names, self.points[n], strict=True))

    def config(self, n: int) -> dict[str, Any]:
        """Design ``n`` as a nested mapping :func:`~hmv_gym.physics.params.load_params` reads."""
        return design_config(self.base, dict(zip(self.names, self.points[n], strict=True)))

    def params(self, n: int) -> PowertrainParams:
        """Design ``n``'s parameters."""
        return load_params(self.config(n))

    def spec(self) -> dict[str, Any]:
        """What identifies the study's results: kept beside the table, compared when it resumes."""
        from hmv_gym.physics.numerics import _source_hash

        return {"names": list(self.names), "points": [list(p) for p in self.points], "cycles": list(self.cycles),
                "base": self.base, "dt": self.dt, "how": self.how, "package_version": __version__,
                "sources": _source_hash()}  # fmt: skip


def _axes(items: Sequence[str], base: Mapping[str, Any], what: str, ranged: bool = False) -> dict[str, tuple]:
    if not items:
        raise ValueError(f"{what}: expected at least one NAME={'LOW:HIGH' if ranged else 'VALUES'}")
    axes: dict[str, tuple[float, ...]] = {}
    for item in items:
        name, spec = _split(item, what)
        full = resolve(name, base)
        if full in axes:
            raise ValueError(f"{what} {item!r}: {full} is given twice")
        axes[full] = parse_values(spec, f"{what} {item!r}", ranged=ranged)
    if "variator.k" in axes and "variator.i78" in axes:
        raise ValueError(f"{what}: variator.k is set through variator.i78; sweep one of them")
    return axes


def design_config(base: Mapping[str, Any], point: Mapping[str, float]) -> dict[str, Any]:
    """``base`` with the parameters of ``point`` set (derived ones as :data:`DERIVED` says)."""
    out = {s: dict(v) if isinstance(v, Mapping) else v for s, v in base.items()}
    v, e = out["variator"], out["engine"]
    for name, value in point.items():
        if name in DERIVED:
            continue
        section, key = name.split(".", 1)
        out[section][key] = int(value) if isinstance(base[section][key], int) else float(value)
    if "variator.displacement_scale" in point:
        s = _non_negative("variator.displacement_scale", point["variator.displacement_scale"], positive=True)
        v["v_gh_m3"] *= s
        v["v_gm_m3"] *= s
    if "variator.machine_loss_scale" in point:
        s = _non_negative("variator.machine_loss_scale", point["variator.machine_loss_scale"])
        for section, key in MACHINE_LOSS_KEYS:
            out[section][key] *= s
    if "variator.k" in point:
        k = _non_negative("variator.k", point["variator.k"], positive=True)
        v["i78"] = k / (v["i14"] * v["v_gm_m3"] / v["v_gh_m3"])
    if "engine.size_scale" in point:
        s = _non_negative("engine.size_scale", point["engine.size_scale"], positive=True)
        if s != 1.0:
            e["fuel_map_csv"], e["curves_csv"] = scaled_engine(e["fuel_map_csv"], e["curves_csv"], s)
            e["inertia_kg_m2"] *= s
    return out


def _non_negative(name: str, value: float, positive: bool = False) -> float:
    if not (value > 0.0 if positive else value >= 0.0):
        raise ValueError(f"{name} = {value!r}: expected a number {'>' if positive else '>='} 0")
    return float(value)


def scaled_engine(fuel_map_csv: str | None, curves_csv: str | None, scale: float) -> tuple[str, str]:
    """The engine map of the two files (None: built-in) with torque and fuel flow times ``scale``: two CSV paths.

    Written once per map and scale into the package's cache folder (``hmv_gym.physics.numerics.cache_base``),
    named by the source map's digest and the scale, so every process (a Ray worker too) finds or writes the same.
    """
    from hmv_gym.physics.numerics import cache_base
    from hmv_gym.protocol.versioning import engine_map_digest

    m = load_engine_map(fuel_map_csv, curves_csv)
    digest = engine_map_digest(load_params({"engine": {"fuel_map_csv": fuel_map_csv, "curves_csv": curves_csv}}))
    folder = cache_base() / "engines"
    stem = f"{digest}_x{scale!r}"
    fuel, curves = folder / f"{stem}_fuel.csv", folder / f"{stem}_curves.csv"
    note = (f"# {m.source} with its displacement times {scale!r}: torque and fuel flow scaled at each speed "
            f"(hmv_gym.designs.scaled_engine)\n")  # fmt: skip
    if not curves.is_file():
        curve = zip(m.curve_speed_rad_s, m.wot_torque_nm, m.motoring_torque_nm, strict=True)
        rows = [f"{_rpm(w)!r},{float(t) * scale!r},{float(mt) * scale!r}" for w, t, mt in curve]
        write_atomic(curves, note + "rpm,wot_torque_nm,motoring_torque_nm\n" + "\n".join(rows) + "\n")
    if not fuel.is_file():
        rows = [f"{_rpm(w)!r},{float(t) * scale!r},{float(m.fuel_kg_s[i, j]) * 1e3 * scale!r}"
                for i, w in enumerate(m.map_speed_rad_s) for j, t in enumerate(m.map_torque_nm)]  # fmt: skip
        write_atomic(fuel, note + "rpm,torque_nm,fuel_g_s\n" + "\n".join(rows) + "\n")
    return str(fuel), str(curves)


def _rpm(w: float) -> float:
    return round(float(w) * RAD_S_TO_RPM, 9)  # the map's own rpm, not 700.0000000000001


def car_names(names: Sequence[str]) -> list[str]:
    """The parameters among ``names`` that change the car (engine, vehicle) rather than the variator."""
    return [n for n in names if n.split(".")[0] in CAR_SECTIONS and n != "vehicle.final_drive_ratio"]


# --- the drives ----------------------------------------------------------------------------------------------


def acceleration_times(designs: Sequence[Any], dt: float = 0.05,
                       limit_s: float = ACCELERATION_LIMIT_S) -> list[float]:  # fmt: skip
    """0-100 km/h (s) at full throttle on the flat of every design, all in one batch; nan if not reached in time.

    As :func:`hmv_gym.protocol.drivetrains.performance` (the same steps, so the same times): the variator
    revved in neutral and valve 17 shut at 1.5 s, the time counted from then; the automatic and the CVT from
    rest. All designs share one drivetrain.
    """
    from hmv_gym.physics.model import Powertrain

    params = [load_params(d) for d in designs]
    pt = Powertrain(params[0], n_envs=len(params))
    if len(params) > 1:
        pt.set_designs(params, np.arange(len(params)))
        pt.reset()
    start = 1.5 if params[0].drivetrain == "variator" else 0.0
    t_100 = np.full(len(params), np.nan)
    full, shut, zero = np.ones(len(params)), np.zeros(len(params)), np.zeros(len(params))
    for step in range(int(round((limit_s + start) / dt))):
        t = (step + 1) * dt
        pt.step(full, full if (start > 0.0 and t <= start) else shut, zero, zero, dt, check=False)
        reached = np.isnan(t_100) & (pt.speed_m_s > 100.0 / 3.6)
        t_100[reached] = t - start
        if not np.isnan(t_100).any():
            break
    return [float(x) for x in t_100]


def _cell(value: Any) -> str:
    """A table cell: floats as Python's shortest exact repr (so a re-read is bit-equal), bools True/False."""
    if isinstance(value, (bool, np.bool_)):
        return str(bool(value))
    if isinstance(value, (float, np.floating)):
        return repr(float(value))
    if value is None:
        return ""
    return str(value)


def _flat(summary: Mapping[str, Any]) -> dict[str, Any]:
    out = {k: summary[k.split(".")[0]][k.split(".")[1]] if "." in k else summary[k] for k in SUMMARY_COLUMNS}
    out.update({f"energy.{k}": v for k, v in summary["energy"].items()})
    return out


def _row_hash(params: PowertrainParams, base: Mapping[str, Any], point: Mapping[str, float], dt: float) -> str:
    """:func:`~hmv_gym.protocol.versioning.results_hash` of the passive drive of a design.

    A resized engine's map lives in a cache file whose path differs between machines; its hash is that of
    the base map's files and the scale, so the same design has the same hash on every machine.
    """
    from hmv_gym.envs.rules import EpisodeParams
    from hmv_gym.protocol.versioning import results_hash

    protocol: dict[str, Any] = {"study": "passive driver", "dt_s": dt}
    scale = point.get("engine.size_scale", 1.0)
    if scale != 1.0:
        e = base["engine"]
        params = dataclasses.replace(params, engine=dataclasses.replace(
            params.engine, fuel_map_csv=e["fuel_map_csv"], curves_csv=e["curves_csv"]))  # fmt: skip
        protocol["engine_size_scale"] = scale
    return results_hash(EpisodeParams(), params, protocol)


def drive_chunk(spec: Mapping[str, Any], ids: Sequence[int | str]) -> list[dict[str, str]]:
    """The table rows of designs ``ids`` of the study ``spec`` (:meth:`Study.spec`), each over every cycle.

    An id is a design's index, or ``automatic:C`` / ``cvt:C`` for a reference drivetrain on car ``C``
    (:func:`cars`). One compiled call drives them all; a Ray task runs exactly this.
    """
    from hmv_gym.protocol.evaluation import passive_drives
    from hmv_gym.protocol.gate import feasible

    study = Study(tuple(spec["names"]), tuple(tuple(p) for p in spec["points"]), tuple(spec["cycles"]), spec["base"],
                  spec["dt"], spec["how"])  # fmt: skip
    rows: list[dict[str, str]] = []
    designs = [i for i in ids if isinstance(i, int)]
    if designs:
        params = [study.params(i) for i in designs]
        points = [dict(zip(study.names, study.points[i], strict=True)) for i in designs]
        summaries = passive_drives([(p, c) for p in params for c in study.cycles], dt=study.dt)
        times = acceleration_times(params)
        all_cars = cars(study)
        names = car_names(study.names)
        for k, (i, p, point) in enumerate(zip(designs, params, points, strict=True)):
            fixed = {"design": i, "drivetrain": "variator",
                     "car": all_cars.index({n: point[n] for n in names}),
                     **point, "K": p.variator.k, "overall_ratio": p.overall_ratio, "t_0_100_s": times[k],
                     "results_hash": _row_hash(p, study.base, point, study.dt)}  # fmt: skip
            for m, c in enumerate(study.cycles):
                rows.append(_row(fixed, c, summaries[k * len(study.cycles) + m], feasible))
    for ref in (i for i in ids if isinstance(i, str)):
        name, car = ref.split(":")
        p = reference_params(study, name, int(car))
        summaries = passive_drives([(p, c) for c in study.cycles], dt=study.dt)
        fixed = {"design": ref, "drivetrain": name, "car": int(car), **cars(study)[int(car)],
                 "t_0_100_s": acceleration_times([p])[0],
                 "results_hash": _row_hash(p, study.base, cars(study)[int(car)], study.dt)}  # fmt: skip
        for c, s in zip(study.cycles, summaries, strict=True):
            rows.append(_row(fixed, c, s, feasible))
    return rows


def _row(fixed: Mapping[str, Any], cycle: str, summary: Mapping[str, Any], gate: Callable) -> dict[str, str]:
    ok, why = gate(summary)
    row = {**fixed, "cycle": cycle, "valid": ok, "invalid_reason": why, **_flat(summary)}
    return {k: _cell(v) for k, v in row.items()}


def cars(study: Study) -> list[dict[str, float]]:
    """The study's cars: each distinct set of values of its car parameters (:func:`car_names`), in order of use.

    One car, with no values, when no car parameter is swept.
    """
    names = car_names(study.names)
    found: dict[tuple[float, ...], None] = {}
    for point in study.points:
        found.setdefault(tuple(v for n, v in zip(study.names, point, strict=True) if n in names), None)
    return [dict(zip(names, values, strict=True)) for values in found]


def reference_params(study: Study, drivetrain: str, car: int) -> PowertrainParams:
    """The reference drivetrain ``drivetrain`` (automatic, cvt) on car ``car`` of the study (its own gearing)."""
    return dataclasses.replace(load_params(design_config(study.base, cars(study)[car])), drivetrain=drivetrain)


# --- the table, the journal, the run -------------------------------------------------------------------------


def columns(study: Study, first_row: Mapping[str, str]) -> list[str]:
    """The table's columns: the ids, the study's parameters, the design's ratios, its results, its hash."""
    lead = ["design", "drivetrain", "car", "cycle", *study.names, "K", "overall_ratio", "valid", "invalid_reason",
            "t_0_100_s"]  # fmt: skip
    rest = [k for k in first_row if k not in lead and k != "results_hash"]
    return [*lead, *rest, "results_hash"]


def _lines(rows: Iterable[Mapping[str, str]], header: Sequence[str]) -> str:
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=list(header), lineterminator="\n", extrasaction="raise")
    for row in rows:
        writer.writerow({k: row.get(k, "") for k in header})
    return buf.getvalue()


@dataclass
class Table:
    """A finished study: its columns, its rows (cells as written) and where it was written."""

    header: list[str]
    rows: list[dict[str, str]]
    path: Path | None = None
    computed: int = 0  # designs (and reference drivetrains) driven in this run; the rest were in the journal

    def records(self) -> list[dict[str, Any]]:
        """The rows with numbers as floats, True/False as bools, empty cells as None."""
        return [{k: _typed(v) for k, v in row.items()} for row in self.rows]


def _typed(cell: str) -> Any:
    if cell in ("True", "False"):
        return cell == "True"
    if cell == "":
        return None
    try:
        return float(cell)
    except ValueError:
        return cell


def journal_paths(out: Path) -> tuple[Path, Path]:
    """The study's description (``OUT.study.json``) and the journal of finished chunks (``OUT.partial``)."""
    return out.with_name(out.name + ".study.json"), out.with_name(out.name + ".partial")


def _first_difference(a: Mapping[str, Any], b: Mapping[str, Any]) -> str:
    for key in sorted(set(a) | set(b)):
        if a.get(key) != b.get(key):
            return key
    return ""


def _read_journal(path: Path, n_cycles: int) -> tuple[list[str] | None, dict[str, list[dict[str, str]]]]:
    """The journal's header and its whole designs (every cycle's row; a cut-off last line is dropped)."""
    if not path.is_file():
        return None, {}
    text = path.read_text(encoding="utf-8")
    if not text.endswith("\n"):
        text = text[: text.rfind("\n") + 1]
    reader = csv.DictReader(io.StringIO(text))
    header = list(reader.fieldnames or [])
    by_design: dict[str, list[dict[str, str]]] = {}
    for row in reader:
        if None in row or any(v is None for v in row.values()):  # a row of the wrong width: not whole
            continue
        by_design.setdefault(row["design"], []).append(row)
    return (header or None), {d: rows for d, rows in by_design.items() if len(rows) == n_cycles}


def run(
    study: Study,
    out: str | os.PathLike[str] | None = None,
    *,
    address: str | None = None,
    chunk: int = 100,
    restart: bool = False,
    progress: Callable[[int, int], None] | None = None,
    log: Callable[[str], None] | None = None,
) -> Table:
    """Drive every design of ``study`` and its reference drivetrains; the table, written to ``out`` if given.

    ``chunk``: designs per compiled call (and per Ray task). ``address``: a Ray cluster (``auto``,
    ``ray://HEAD:10001``), or None for this machine's cores without Ray. With ``out``, finished chunks go to a
    journal (``OUT.partial``) as they come, and a study that was interrupted resumes from it: what is in it is not
    driven again. ``restart`` discards an earlier run of a different study at ``out``. ``progress(done, total)``
    counts designs.
    """
    if isinstance(chunk, bool) or not isinstance(chunk, int) or chunk < 1:
        raise ValueError(f"chunk = {chunk!r}: expected a number of designs per batch >= 1")
    if address is not None and not (address == "auto" or address.startswith("ray://")):
        raise ValueError(f"--address {address!r}: expected auto (a cluster started on this machine with 'ray start') "
                         "or ray://HEAD:10001")  # fmt: skip
    say = log or (lambda message: None)
    spec = study.spec()
    ids: list[int | str] = [f"{name}:{c}" for c in range(len(cars(study))) for name in ("automatic", "cvt")]
    ids += list(range(len(study.points)))
    done: dict[str, list[dict[str, str]]] = {}
    header: list[str] | None = None
    path = Path(out) if out is not None else None
    if path is not None:
        done, header = _resume(study, spec, path, restart, say)
    todo = [i for i in ids if str(i) not in done]
    total = len(study.points)
    finished = sum(1 for i in ids if isinstance(i, int) and str(i) in done)
    if progress is not None:
        progress(finished, total)
    chunks = _chunks(todo, chunk)
    journal = journal_paths(path)[1] if path is not None else None
    for part, rows in _execute(spec, chunks, address):
        if header is None:
            header = columns(study, rows[0])
        for row in rows:
            done.setdefault(row["design"], []).append(row)
        if journal is not None:
            _append(journal, rows, header)
        finished += sum(1 for i in part if isinstance(i, int))
        if progress is not None:
            progress(finished, total)
    assert header is not None
    ordered = [{k: row.get(k, "") for k in header} for i in ids
               for row in sorted(done[str(i)], key=lambda r: study.cycles.index(r["cycle"]))]  # fmt: skip
    table = Table(header, ordered, path, computed=len(todo))
    if path is not None:
        write_atomic(path, _lines([dict(zip(header, header, strict=True))], header) + _lines(ordered, header))
        spec_path, journal_path = journal_paths(path)
        write_atomic(spec_path, json.dumps({"complete": True, **spec}, indent=1) + "\n")
        journal_path.unlink(missing_ok=True)
        parquet = write_parquet(path)
        if parquet is not None:
            say(f"written {parquet}")
    return table


def _resume(study: Study, spec: dict[str, Any], path: Path, restart: bool,
            say: Callable[[str], None]) -> tuple[dict[str, list[dict[str, str]]], list[str] | None]:  # fmt: skip
    """What an earlier run of the same study at ``path`` finished; a different study there is an error."""
    spec_path, journal = journal_paths(path)
    if restart:
        spec_path.unlink(missing_ok=True)
    if spec_path.is_file():
        try:
            old = json.loads(spec_path.read_text(encoding="utf-8"))
        except (OSError, json.JSONDecodeError) as exc:
            raise ValueError(f"{spec_path}: not the JSON a study writes ({exc}); pass --restart to start "
                             "again") from None  # fmt: skip
        complete = bool(old.pop("complete", False))
        if old != spec:
            key = _first_difference(old, spec)
            why = " (hmv_gym's sources changed since it was started)" if key in ("sources", "package_version") else ""
            raise ValueError(f"{path}: holds another study (its {key!r} differs{why}); pass --restart to replace it "
                             "or give another --out")  # fmt: skip
        if complete and path.is_file():
            header, rows = _read_journal(path, len(study.cycles))
            say(f"{path}: this study is complete already; nothing driven again")
            return rows, header
    else:
        journal.unlink(missing_ok=True)  # a journal without its study's description cannot be trusted
    write_atomic(spec_path, json.dumps({"complete": False, **spec}, indent=1) + "\n")
    header, rows = _read_journal(journal, len(study.cycles))
    if rows:
        n = sum(1 for d in rows if d.isdigit())
        say(f"{journal}: resuming; {n} of {len(study.points)} designs are done and are not driven again")
        _rewrite_journal(journal, rows, header or [])
    return rows, header


def _rewrite_journal(journal: Path, rows: Mapping[str, list[dict[str, str]]], header: list[str]) -> None:
    """The journal with only its whole designs, so that appending goes on from a clean line."""
    body = _lines([dict(zip(header, header, strict=True))], header)
    body += _lines([r for design in rows.values() for r in design], header)
    write_atomic(journal, body)


def _append(journal: Path, rows: Sequence[Mapping[str, str]], header: list[str]) -> None:
    """Add a finished chunk to the journal in one write, flushed to the disk before the next chunk starts."""
    new = not journal.is_file()
    text = (_lines([dict(zip(header, header, strict=True))], header) if new else "") + _lines(rows, header)
    with open(journal, "a", encoding="utf-8") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())


def _chunks(ids: Sequence[int | str], size: int) -> list[list[int | str]]:
    refs: list[int | str] = [i for i in ids if isinstance(i, str)]
    designs = [i for i in ids if isinstance(i, int)]
    out: list[list[int | str]] = [refs] if refs else []
    out += [list(designs[k : k + size]) for k in range(0, len(designs), size)]
    return out


def _execute(spec: dict[str, Any], chunks: list[list[int | str]],
             address: str | None) -> Iterator[tuple[list[int | str], list[dict[str, str]]]]:  # fmt: skip
    """Each chunk and its rows, as they finish: in this process, or as Ray tasks on ``address``."""
    if address is None:
        for part in chunks:
            yield part, drive_chunk(spec, part)
        return
    if not chunks:
        return
    ray = _ray(address)
    task = ray.remote(num_cpus=1)(drive_chunk)
    spec_ref = ray.put(spec)
    pending = {task.remote(spec_ref, part): part for part in chunks}
    while pending:
        ready, _ = ray.wait(list(pending), num_returns=1)
        part = pending.pop(ready[0])
        yield part, ray.get(ready[0])


def _ray(address: str) -> Any:
    """Ray, connected to ``address`` (``auto`` or ``ray://HOST:PORT``) unless this process is connected already."""
    try:
        import ray
    except ImportError:
        raise RuntimeError("--address needs Ray: pip install -e '.[sweep]' (Ray is an optional extra)") from None
    if not ray.is_initialized():
        ray.init(address=address, log_to_driver=False)
    return ray


def write_parquet(path: Path) -> Path | None:
    """The table at ``path`` also as Parquet (``OUT.parquet``) where pyarrow is installed; else None."""
    try:
        import pyarrow.csv as pv
        import pyarrow.parquet as pq
    except ImportError:
        return None
    out = path.with_suffix(".parquet")
    table = pv.read_csv(path, convert_options=pv.ConvertOptions(strings_can_be_null=False,
                                                               column_types={"design": "string"}))  # fmt: skip
    with atomic_path(out) as tmp:
        pq.write_table(table, tmp)
    return out


def read_table(path: str | os.PathLike[str]) -> Table:
    """A study's table as written by :func:`run`."""
    p = Path(path)
    with open(p, encoding="utf-8", newline="") as f:
        reader = csv.DictReader(f)
        rows = [dict(r) for r in reader]
        header = list(reader.fieldnames or [])
    for k, row in enumerate(rows, start=2):
        if None in row or any(v is None for v in row.values()):
            raise ValueError(f"{p}: line {k} has {len(row)} cells, expected {len(header)}")
    return Table(header, rows, p)
