"""The evaluation protocol and the generated fuel-use leaderboard, one board per track.

The question it answers: on standard drive cycles, how much fuel does a controller of throttle and valve 17
save over the variator's passive torque-balance behaviour, by a better use of the powertrain and not by
driving less than the trace?

Protocol (fixed; docs/protocol.md, docs/agents.md):

* cycles: HWFET, FTP-75, NEDC, US06 and WLTC 3a, none of which any agent trained on (training uses WLTC 3b
  and UDDS), and the generated cycles ``markov_1`` to ``markov_5`` (:mod:`hmv_gym.synthetic`; training
  draws other seeds); dt = 0.1 s, default design;
* deterministic actions; agents with randomness run several seeds (:data:`RANDOM_SEEDS`), deterministic
  ones one;
* a row over training seeds (an agent given as several run folders, e.g. ``ppo``) evaluates each run and
  reports its numbers per cycle as mean, std and worst over them, with each run's own cell under
  ``per_seed``; the row is valid only if every run is;
* two tracks (:mod:`.tracks`): ``regulatory`` gates every episode with the band and WLTP's drive-trace
  criteria, ``eco`` with the band only; a row is ranked by its **fair fuel** (:mod:`.fair`: the fuel
  against the passive driver driving as much less), with raw fuel, the six J2951 indices, the correction
  and the drivability beside it; the ``drives less`` row is the probe that must score as passive does.

Episodes are cached per agent, cycle and seed in ``<out>/.leaderboard_work`` (one JSON file each, written
atomically, keyed by a fingerprint of the agent and the code), shared by the tracks, so a killed run resumes
where it stopped.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

import hmv_gym  # noqa: F401  (registers the env)
from hmv_gym import __version__
from hmv_gym.fileio import json_default, read_cache, write_atomic
from hmv_gym.protocol import fair
from hmv_gym.protocol.cycle_sets import (  # noqa: F401
    EVAL_CYCLES,
    PROTOCOL_CYCLES,
    STANDARD_CYCLES,
    TRAIN_CYCLES,
    epa_combined,
    epa_cycles,
)
from hmv_gym.protocol.evaluation import policy_by_name, run_episode
from hmv_gym.protocol.gate import FEASIBILITY_LIMIT, feasible
from hmv_gym.protocol.tracks import TRACKS, Track, track
from hmv_gym.protocol.versioning import git_commit, stamp
from hmv_gym.units import mpg_us

RANDOM_SEEDS = (0, 1, 2)
REFERENCE = "passive"
PROTOCOL = {
    "dt_s": 0.1,
    "random_seeds": list(RANDOM_SEEDS),
    "feasibility_limit_fraction_of_cycle": FEASIBILITY_LIMIT,
}
"""The parts of the evaluation protocol that shape each episode's numbers (hashed into every row)."""
ROOT = Path(__file__).resolve().parents[3]
"""The source checkout (where ``agents/pretrained`` lies)."""
PPO_RUNS = {t: tuple(f"agents/pretrained/ppo_{t}_seed{s}" for s in (0, 1, 2)) for t in TRACKS}
"""Each track's ``ppo`` row: ``configs/ppo/<track>.yaml`` trained with seeds 0, 1, 2 (fine-tuned from the 0.3.0
agents ``agents/pretrained/ppo_hmvariator_seed<N>``, which no board ranks any more; docs/agents.md)."""


def ppo_agent(track_name: str) -> str:
    """The committed ``ppo`` agent of a track (``hmv-gym evaluate --agent ppo --track T``).

    Of the track's seeds, the one whose chosen checkpoint has the least worst fair change against passive on
    the validation cycles, valid ones first (each run.yaml's ``selection``, which no protocol cycle took part
    in); the first seed where the runs are not there.
    """
    import yaml

    best: tuple[bool, float, str] | None = None
    for run in PPO_RUNS[track(track_name).name]:
        path = ROOT / run / "run.yaml"
        if not path.is_file():
            continue
        sel = (yaml.safe_load(path.read_text(encoding="utf-8")) or {}).get("selection") or {}
        chosen = [c for c in sel.get("candidates", []) if c["step"] == sel.get("chosen")]
        if chosen:
            key = (not chosen[0]["valid"], float(chosen[0]["worst_change"]), run)
            best = key if best is None or key < best else best
    return best[2] if best is not None else PPO_RUNS[track_name][0]


DRIVES_LESS_KMH = 1.2
"""The probe row ``drives less``: the passive driver told the trace lowered by this much while it moves."""


def drives_less(env: Any) -> Any:
    """The probe row's policy for ``env``: the passive driver told a trace :data:`DRIVES_LESS_KMH` lower."""
    from hmv_gym.policies.told import ToldTrace

    return ToldTrace.for_env(env, DRIVES_LESS_KMH, 1.0)


def default_agents(track_name: str) -> dict[str, Any]:
    """The rows of a track's board: passive, random, the drives-less probe, the track's rule, its PPO row."""
    from hmv_gym.policies.rule_based import pulse_glide_driver, valve_schedule_driver

    rule = valve_schedule_driver if track_name == "regulatory" else pulse_glide_driver
    return {"passive": "passive", "random": "random", "drives less": drives_less, "rule": rule,
            "ppo": PPO_RUNS[track_name]}  # fmt: skip


DEFAULT_AGENTS = default_agents("regulatory")
"""The regulatory track's rows (:func:`default_agents` gives either track's)."""


def load_factory(spec: str) -> Callable[[Any], Any]:
    """``package.module:factory`` as the callable it names (a factory takes the env, returns a policy)."""
    import importlib

    module, _, attr = spec.partition(":")
    if not module or not attr:
        raise ValueError(f"agent factory {spec!r}: expected package.module:factory")
    try:
        obj = getattr(importlib.import_module(module), attr)
    except (ImportError, AttributeError) as exc:
        raise ValueError(f"agent factory {spec!r}: {exc}") from None
    if not callable(obj):
        raise ValueError(f"agent factory {spec!r}: {attr!r} is not callable")
    return obj


@dataclass
class Agent:
    """An agent of the leaderboard: ``passive``, ``random``, a PPO run folder, a factory, or run folders.

    A factory is a callable that takes the env and returns the policy (a callable ``obs -> action`` with an
    optional ``reset()``): ``hmv-gym leaderboard --agent NAME=package.module:factory``.

    A tuple of run folders is one row over training seeds; :meth:`members` are its runs.
    """

    name: str
    source: str | Callable[[Any], Any] | tuple[str, ...]

    def members(self) -> list[Agent]:
        """The agents this row is made of: its runs for a row over training seeds, else itself."""
        if isinstance(self.source, tuple):
            if not self.source:
                raise ValueError(f"agent {self.name!r}: no run folders given")
            return [Agent(f"{self.name}[{i}]", s) for i, s in enumerate(self.source)]
        return [self]

    @property
    def stochastic(self) -> bool:
        """Whether the agent's actions depend on a seed."""
        return self.source == "random"

    def describe(self) -> dict[str, Any]:
        """What the leaderboard records about the agent (kind, and for PPO its run's seed, config, commit)."""
        if isinstance(self.source, tuple):
            runs = [m.describe() for m in self.members()]
            return {"kind": f"{runs[0]['kind']}, one row over {len(runs)} training seeds", "runs": runs}
        if self.source == "passive":
            return {"kind": "passive torque-balance baseline (hmv_gym.policies.passive.PassiveDriver)"}
        if self.source == "random":
            return {"kind": "uniform random actions (hmv_gym.policies.passive.RandomPolicy)"}
        if callable(self.source):
            name = (
                f"{getattr(self.source, '__module__', '?')}:{getattr(self.source, '__qualname__', repr(self.source))}"
            )
            return {
                "kind": f"factory {name}" + (f": {self.source.__doc__.splitlines()[0]}" if self.source.__doc__ else "")
            }
        from hmv_gym.policies.ppo import load_policy

        pol = load_policy(self._path())
        rec = pol.record
        return {
            "kind": pol.label,
            "path": str(self.source),
            "trained_seed": rec.get("seed"),
            "trained_commit": rec.get("commit"),
            "timesteps": rec.get("timesteps_done"),
            "train_wall_time_s": rec.get("wall_time_s"),
            "config": rec.get("config"),
            "command": rec.get("command"),
            "track": rec.get("track"),
        }

    def _path(self) -> Path:
        assert isinstance(self.source, str)
        p = Path(self.source)
        return p if p.is_absolute() or p.exists() else ROOT / p

    def fingerprint(self) -> str:
        """A digest of what the agent's results depend on (its files, or its name)."""
        h = hashlib.sha256()
        if isinstance(self.source, tuple):
            for m in self.members():
                h.update(m.fingerprint().encode())
        elif isinstance(self.source, str) and self.source not in ("passive", "random"):
            for name in ("model.zip", "vecnormalize.pkl", "run.yaml"):
                h.update((self._path() / name).read_bytes())
        else:
            # a factory by its module and name (two tracks' "rule" rows are different factories of one name)
            h.update(str(self.source if isinstance(self.source, str) else
                         f"{getattr(self.source, '__module__', '')}:{getattr(self.source, '__qualname__', self.name)}"
                         ).encode())  # fmt: skip
        return h.hexdigest()[:16]

    def policy(self, env: Any, seed: int) -> tuple[Any, dict[str, Any]]:
        """The policy for ``env`` and the env arguments the agent needs."""
        if isinstance(self.source, tuple):
            raise ValueError(f"agent {self.name!r} is a row over training seeds; evaluate its members()")
        if callable(self.source):
            return self.source(env), {}
        pol = policy_by_name(self.source if self.source in ("passive", "random") else str(self._path()), env, seed,
                             what=f"agent {self.name!r}")  # fmt: skip
        return pol, getattr(pol, "env_kwargs", {})


def episode_seeds(agent: Agent, seeds: Sequence[int] | None = None) -> list[int]:
    """The seeds :func:`evaluate` drives ``agent`` with: ``seeds``, else 0 (deterministic) or :data:`RANDOM_SEEDS`."""
    return list(seeds) if seeds is not None else (list(RANDOM_SEEDS) if agent.stochastic else [0])


def evaluate(
    agent: Agent,
    cycles: Sequence[str],
    seeds: Sequence[int] | None = None,
    progress: Callable[[dict[str, Any]], None] | None = None,
) -> list[dict[str, Any]]:
    """Episode summaries of ``agent`` on each cycle and seed (deterministic agents: seed 0 only).

    A row over training seeds gives each of its runs' summaries in turn (``agent`` names the run).
    ``progress`` is called with each summary as it is made.
    """
    out = []
    for cycle in cycles:
        for member in agent.members():
            for seed in episode_seeds(agent, seeds):
                out.append(_episode(member, cycle, seed))
                if progress is not None:
                    progress(out[-1])
    return out


def _episode(agent: Agent, cycle: str, seed: int) -> dict[str, Any]:
    probe: Any = gym.make("HMVariator-v0", cycle=cycle).unwrapped
    policy, env_kwargs = agent.policy(probe, seed)
    env: Any = gym.make("HMVariator-v0", cycle=cycle, **env_kwargs).unwrapped if env_kwargs else probe
    if hasattr(policy, "bind"):
        policy.bind(env)
    summary = run_episode(env, policy, seed=seed).summary
    b = env.batch
    return {"agent": agent.name, "seed": seed, **stamp(b.episode_params, b.params, PROTOCOL), **summary}


def _stat(values: Sequence[float]) -> dict[str, float]:
    arr = np.asarray(values, dtype=float)
    return {"mean": float(arr.mean()), "std": float(arr.std(ddof=1)) if arr.size > 1 else 0.0}


def _rating_stat(values: Sequence[float]) -> dict[str, float | None]:
    """Mean and std of a J2951 rating over seeds; None where a drive has none (it drove no distance)."""
    if not all(math.isfinite(v) for v in values):
        return {"mean": None, "std": None}
    stat = _stat(values)
    return {"mean": stat["mean"], "std": stat["std"]}


def _fuel_stat(values: Sequence[float]) -> dict[str, float]:
    """Mean, std and worst (the most fuel) over seeds."""
    return {**_stat(values), "worst": float(np.max(values))}


def aggregate(summaries: Sequence[Mapping[str, Any]], gate: Callable[[Mapping[str, Any]], tuple[bool, str]] = feasible,
              fairs: Sequence[Mapping[str, float]] | None = None) -> dict[str, Any]:  # fmt: skip
    """One leaderboard cell from an agent's summaries on one cycle (over seeds), valid by ``gate``.

    ``fairs``: each summary's fair numbers (:func:`hmv_gym.protocol.fair.score`), kept as their stats.
    """
    gates = [gate(s) for s in summaries]
    cell = {
        "n_seeds": len(summaries),
        "valid": all(ok for ok, _ in gates),
        "invalid_reasons": sorted({why for ok, why in gates if not ok}),
        "fuel_l_per_100km": _fuel_stat([s["fuel_l_per_100km"] for s in summaries]),
        "co2_g_per_km": _stat([s["co2_g_per_km"] for s in summaries]),
        "time_outside_band_s": _stat([s["time_outside_band_s"] for s in summaries]),
        "eer_pct": _rating_stat([s["j2951"]["EER"] for s in summaries]),
        "iwr_pct": _stat([s["j2951"]["IWR"] for s in summaries]),
        "rmsse_kmh": _stat([s["j2951"]["RMSSE_kmh"] for s in summaries]),
        "er_pct": _rating_stat([s["j2951"]["ER"] for s in summaries]),
        "dr_pct": _rating_stat([s["j2951"]["DR"] for s in summaries]),
        "ascr_pct": _rating_stat([s["j2951"]["ASCR"] for s in summaries]),
        "rms_jerk_m_s3": _stat([s["drivability"]["rms_jerk_m_s3"] for s in summaries]),
        "valve_strokes_per_km": _stat([s["drivability"]["valve_strokes_per_km"] for s in summaries]),
        "relief_kj": _stat([s["relief_j"] / 1e3 for s in summaries]),
        "distance_km": _stat([s["distance_km"] for s in summaries]),
    }
    if fairs is not None:
        cell["fair_fuel_l_per_100km"] = _fuel_stat([f["fair_fuel_l_per_100km"] for f in fairs])
        cell["matched_change_pct"] = _stat([f["matched_change_pct"] for f in fairs])
    return cell


def protocol_of(t: Track) -> dict[str, Any]:
    """What a track's results depend on beyond each episode's own rules: the track and the fair score's family."""
    return {**PROTOCOL, "track": t.spec(),
            "fair": {"version": fair.FAIR_VERSION, "family": [list(f) for f in fair.FAMILY],
                     "indices": list(fair.INDICES)}}  # fmt: skip


def track_hash(episode_hash: str, t: Track) -> str:
    """A row's results hash on a track: its episodes' hash with the track's protocol (:func:`protocol_of`)."""
    text = json.dumps({"episodes": episode_hash, "protocol": protocol_of(t)}, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def run_leaderboard(
    agents: Sequence[Agent] | Mapping[str, Sequence[Agent]],
    cycles: Sequence[str] = PROTOCOL_CYCLES,
    out_dir: str | Path = ".",
    commit: str | None = None,
    progress: Callable[[str], None] | None = None,
    with_oracle: bool = True,
    tracks: Sequence[str] = tuple(TRACKS),
) -> dict[str, Any]:
    """Run the protocol over ``agents`` on each track and write ``LEADERBOARD.md`` and ``leaderboard.json``.

    ``agents``: one list for every track, or a list per track name. ``with_oracle``: add the oracle's
    non-causal reference and every row's share of its saving.
    """
    per_track = (
        {t: list(agents[t]) for t in tracks} if isinstance(agents, Mapping) else {t: list(agents) for t in tracks}
    )
    for t in tracks:
        track(t)  # validates the name
        names = [a.name for a in per_track[t]]
        if REFERENCE not in names:
            raise ValueError(f"leaderboard: the agents must include {REFERENCE!r}, the reference; got {names}")
        if len(set(names)) != len(names):
            raise ValueError(f"leaderboard: agent names must be unique, got {names}")
    out = Path(out_dir)
    work = out / ".leaderboard_work"
    commit = commit or git_commit()
    code = commit.split("+")[0]
    episodes: dict[tuple[str, str, str, int], dict[str, Any]] = {}  # (fingerprint, name, cycle, seed): summary

    def drive(member: Agent, cycle: str, seed: int) -> dict[str, Any]:
        fp = member.fingerprint()
        if (fp, member.name, cycle, seed) in episodes:
            return episodes[fp, member.name, cycle, seed]
        cache = work / f"{member.name}__{fp}__{cycle}__{seed}.json"
        key = f"{fp}:{code}:{__version__}"
        summary = None
        cached = read_cache(cache, ("key", "summary"))
        if cached is not None and cached["key"] == key:
            summary = cached["summary"]
        if summary is None:
            if progress is not None:
                progress(f"{member.name} on {cycle}, seed {seed}")
            s = _episode(member, cycle, seed)
            write_atomic(cache, json.dumps({"key": key, "summary": s}, default=json_default))
            summary = json.loads(json.dumps(s, default=json_default))
        episodes[fp, member.name, cycle, seed] = summary
        return summary

    if progress is not None:
        progress("the passive families of the fair score")
    corrections = fair.corrections(list(cycles))
    boards = {}
    for t_name in tracks:
        oracle_entry = _oracle_entry(cycles, track(t_name), corrections, progress) if with_oracle else None
        boards[t_name] = _track_board(track(t_name), per_track[t_name], cycles, drive, corrections, oracle_entry)
    board = {
        "generated_by": "hmv-gym leaderboard",
        "commit": commit,
        "package_version": __version__,
        "date": datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
        "protocol": {
            "cycles": list(cycles),
            "train_cycles": list(TRAIN_CYCLES),
            "dt_s": 0.1,
            "random_seeds": list(RANDOM_SEEDS),
            "feasibility_limit_fraction_of_cycle": FEASIBILITY_LIMIT,
            "reference": REFERENCE,
            "fair": {
                "family": [list(f) for f in fair.FAMILY],
                "indices": list(fair.INDICES),
                "corrections": {c: corrections[c]["correction"] for c in cycles},
            },  # fmt: skip
        },
        "tracks": boards,
    }
    write_atomic(out / "leaderboard.json", json.dumps(board, indent=2, default=json_default) + "\n")
    write_atomic(out / "LEADERBOARD.md", render_markdown(board))
    return board


def _track_board(t: Track, agents: Sequence[Agent], cycles: Sequence[str], drive: Callable[..., dict[str, Any]],
                 corrections: Mapping[str, Any], oracle_entry: Mapping[str, Any] | None) -> dict[str, Any]:  # fmt: skip
    """One track's rows: every cell gated by the track and scored fair (see :func:`run_leaderboard`)."""
    results: dict[str, dict[str, Any]] = {}
    hashes: dict[str, set[str]] = {}
    for agent in agents:
        seeds = list(RANDOM_SEEDS) if agent.stochastic else [0]
        results[agent.name] = {"agent": agent.describe(), "cycles": {}}
        trained_for = {r.get("track") for r in results[agent.name]["agent"].get("runs", [results[agent.name]["agent"]])}
        wrong = trained_for - {None, t.name}
        if wrong:
            raise ValueError(f"leaderboard: agent {agent.name!r} was trained for the {sorted(wrong)} track; "
                             f"refusing to rank it on the {t.name!r} track (configs/ppo/{t.name}.yaml trains "
                             "for it)")  # fmt: skip
        members = agent.members()
        if isinstance(agent.source, tuple):
            results[agent.name]["training_seeds"] = [m["trained_seed"] for m in results[agent.name]["agent"]["runs"]]
        for cycle in cycles:
            corr = corrections[cycle]
            summaries, per_run = [], []
            for member in members:
                mine = [drive(member, cycle, seed) for seed in seeds]
                fairs = [fair.score(s, corr["correction"], corr["base"]) for s in mine]
                summaries += mine
                per_run.append(aggregate(mine, t.gate, fairs))
            fairs = [fair.score(s, corr["correction"], corr["base"]) for s in summaries]
            cell = aggregate(summaries, t.gate, fairs)
            if isinstance(agent.source, tuple):
                cell["per_seed"] = dict(zip(map(str, results[agent.name]["training_seeds"]), per_run, strict=True))
            results[agent.name]["cycles"][cycle] = cell
            hashes.setdefault(agent.name, set()).update(str(s.get("results_hash")) for s in summaries)
    for name, res in results.items():
        if len(hashes[name]) != 1:
            raise ValueError(
                f"leaderboard: agent {name!r} was evaluated under different rules or physics {hashes[name]}"
            )
        res["results_hash"] = track_hash(next(iter(hashes[name])), t)
        res["package_version"] = __version__
    ref_hash = results[REFERENCE]["results_hash"]
    differ = {n: r["results_hash"] for n, r in results.items() if r["results_hash"] != ref_hash}
    if differ:
        raise ValueError(
            f"leaderboard: refusing to rank rows with results hashes {differ} against the reference's {ref_hash}: "
            "they were evaluated under other episode rules, physics or protocol (hmv_gym.protocol.versioning)"
        )

    def cells(res: Mapping[str, Any]) -> list[tuple[str, dict[str, Any]]]:  # every cell, and each run's own
        return [(c, x) for c, cell in res["cycles"].items() for x in (cell, *cell.get("per_seed", {}).values())]

    for res in results.values():
        for cycle, cell in cells(res):
            ref = results[REFERENCE]["cycles"][cycle]["fuel_l_per_100km"]["mean"]
            cell["change_vs_passive_pct"] = 100.0 * (cell["fuel_l_per_100km"]["mean"] - ref) / ref
            cell["fair_change_vs_passive_pct"] = 100.0 * (cell["fair_fuel_l_per_100km"]["mean"] - ref) / ref
            cell["fair_change_worst_pct"] = 100.0 * (cell["fair_fuel_l_per_100km"]["worst"] - ref) / ref
    for res in results.values():  # EPA's combined figure, where the city and highway cycles are both ranked
        raw = epa_combined({c: cell["fuel_l_per_100km"]["mean"] for c, cell in res["cycles"].items()})
        fair_ = epa_combined({c: cell["fair_fuel_l_per_100km"]["mean"] for c, cell in res["cycles"].items()})
        if raw is not None and fair_ is not None:
            res["epa_combined"] = {"cycles": raw[0], "fuel_l_per_100km": raw[1], "fuel_mpg_us": mpg_us(raw[1]),
                                   "fair_fuel_l_per_100km": fair_[1]}  # fmt: skip
    ref_combined = results[REFERENCE].get("epa_combined")
    for res in results.values():
        if ref_combined is not None and "epa_combined" in res:
            e, ref = res["epa_combined"], ref_combined["fuel_l_per_100km"]
            e["change_vs_passive_pct"] = 100.0 * (e["fuel_l_per_100km"] / ref - 1.0)
            e["fair_change_vs_passive_pct"] = 100.0 * (e["fair_fuel_l_per_100km"] / ref - 1.0)
            e["valid"] = all(res["cycles"][c]["valid"] for c in epa_cycles(res["cycles"]) or ())
    board: dict[str, Any] = {"track": {**t.spec(), "description": t.description}, "results_hash": ref_hash,
                             "results": results}  # fmt: skip
    if oracle_entry is not None:
        board["oracle"] = oracle_entry
        for cycle, o in oracle_entry["cycles"].items():
            passive = results[REFERENCE]["cycles"][cycle]
            for x in (o, o["causal"]):
                for key, stat in (("change_vs_passive_pct", "fuel_l_per_100km"),
                                  ("fair_change_vs_passive_pct", "fair_fuel_l_per_100km")):  # fmt: skip
                    x[key] = 100.0 * (x[stat]["mean"] / passive[stat]["mean"] - 1.0)
        causal_cells = {"cycles": {c: o["causal"] for c, o in oracle_entry["cycles"].items()}}
        for res in [*results.values(), {"cycles": oracle_entry["cycles"]}, causal_cells]:
            for cycle, cell in cells(res):
                ref = results[REFERENCE]["cycles"][cycle]["fair_fuel_l_per_100km"]["mean"]
                o = oracle_entry["cycles"][cycle]
                saving = ref - o["bound_fuel_l_per_100km"]
                usable = o["valid"] and saving > 0.0 and cell["valid"]
                cell["oracle_share"] = (ref - cell["fair_fuel_l_per_100km"]["mean"]) / saving if usable else None
    return board


def _oracle_entry(cycles: Sequence[str], t: Track, corrections: Mapping[str, Any],
                  progress: Callable[[str], None] | None) -> dict[str, Any]:  # fmt: skip
    """The oracle's bound and replay per cycle on track ``t`` (hmv_gym.oracle, cached): a reference, not ranked."""
    from hmv_gym.oracle import OracleGrid, oracle

    entry: dict[str, Any] = {
        "agent": {
            "kind": f"oracle: the DP's bound under the {t.name} track's rules on the fair score, and a plan under "
            "them replayed by a non-causal tracker (knows the cycle); not ranked",
            "grid": dataclasses.asdict(OracleGrid()),
        },  # fmt: skip
        "non_causal": True,
        "cycles": {},
    }
    for cycle in cycles:
        if progress is not None:
            progress(f"oracle on {cycle} ({t.name})")
        data = oracle(cycle, track=t.name)
        corr = corrections[cycle]
        cell = aggregate([data["replay"]], t.gate, [fair.score(data["replay"], corr["correction"], corr["base"])])
        cell["bound_fuel_l_per_100km"] = data["bound_fuel_l_per_100km"]
        cell["bound_fuel_g"] = data["bound_fuel_g"]
        cell["bound_gap_pct"] = data["bound_gap_pct"]
        causal = data["causal"]
        cell["causal"] = aggregate([causal["summary"]], t.gate, [causal["fair"]])
        entry["cycles"][cycle] = cell
    return entry


def _share(c: Mapping[str, Any]) -> str:
    share = c.get("oracle_share")
    return "n/a" if share is None else f"{100 * share:.0f} %"


def _pm(stat: Mapping[str, float | None], fmt: str) -> str:
    mean, std = stat["mean"], stat["std"]
    if mean is None or std is None:
        return "n/a"
    return f"{mean:{fmt}}" + (f" ± {std:{fmt}}" if std > 0 else "")


def _fuel(c: Mapping[str, Any]) -> str:
    """The fuel cell: mean ± std, and the worst seed for a row over training seeds."""
    text = _pm(c["fuel_l_per_100km"], ".2f")
    return text + (f" (worst {c['fuel_l_per_100km']['worst']:.2f})" if "per_seed" in c else "")


def _seeds(c: Mapping[str, Any]) -> str:
    return f"{c['n_seeds']} training" if "per_seed" in c else str(c["n_seeds"])


def _invalid_why(c: Mapping[str, Any]) -> str:
    """Why an invalid cell is invalid: for a row over training seeds, each failing seed and its gate."""
    if "per_seed" not in c:
        return "; ".join(c["invalid_reasons"])
    return "; ".join(f"seed {seed}: {', '.join(r['invalid_reasons'])}" for seed, r in c["per_seed"].items()
                     if not r["valid"])  # fmt: skip


def _reference_eer(results: Mapping[str, Any]) -> str:
    """The passive baseline's range of EER over the cycles, as a parenthesis for the table's preamble."""
    ref = results.get(REFERENCE)
    if ref is None:
        return ""
    eers = [c["eer_pct"]["mean"] for c in ref["cycles"].values() if c["eer_pct"]["mean"] is not None]
    if not eers:
        return ""
    if len(eers) == 1 or min(eers) == max(eers):
        return f" (the {REFERENCE} baseline's: {eers[0]:+.2f} %)"
    return f" (the {REFERENCE} baseline's: {min(eers):+.2f} to {max(eers):+.2f} %)"


def _row(rank: str, name: str, c: Mapping[str, Any], note: str = "") -> str:
    fair_cell = _pm(c["fair_fuel_l_per_100km"], ".2f") + (
        f" (worst {c['fair_fuel_l_per_100km']['worst']:.2f})" if "per_seed" in c else ""
    )
    return (
        f"| {rank} | {name} | {fair_cell} | {c['fair_change_vs_passive_pct']:+.2f} % | {_fuel(c)} | "
        f"{c['change_vs_passive_pct']:+.2f} % | {_pm(c['matched_change_pct'], '+.2f')} | "
        f"{_pm(c['eer_pct'], '+.2f')} | {_pm(c['er_pct'], '+.2f')} | {_pm(c['dr_pct'], '+.2f')} | "
        f"{_pm(c['ascr_pct'], '+.2f')} | {_pm(c['iwr_pct'], '+.2f')} | {_pm(c['rmsse_kmh'], '.2f')} | "
        f"{_pm(c['time_outside_band_s'], '.1f')} | {_pm(c['rms_jerk_m_s3'], '.2f')} | "
        f"{_pm(c['valve_strokes_per_km'], '.2f')} | {_share(c)} | {_seeds(c)}{note} |"
    )


def render_markdown(board: Mapping[str, Any]) -> str:
    """LEADERBOARD.md from the leaderboard data: one part per track."""
    proto = board["protocol"]
    lines = [
        "# HMVariator-v0 fuel-use leaderboard",
        "",
        f"Generated by `hmv-gym leaderboard` at commit `{board['commit']}` on {board['date']}; "
        "do not edit by hand, rerun the command.",
        "",
        f"Protocol: cycles {', '.join(proto['cycles'])} (held out: agents train on "
        f"{', '.join(proto['train_cycles'])}); dt {proto['dt_s']} s; deterministic actions; agents with "
        f"randomness over seeds {proto['random_seeds']}. Two tracks (docs/protocol.md): **regulatory**, valid when "
        "the time outside the trace band (±2 km/h, ±1 s; not counting full throttle) is at most "
        f"{100 * proto['feasibility_limit_fraction_of_cycle']:g} % of the cycle, nothing stalls, overheats or stops "
        "short, and WLTP's drive-trace criteria hold (-2.0 % < IWR < +4.0 %, RMSSE < 1.3 km/h; UN GTR No. 15, "
        "Annex B6 §2.6.8.3.1.3); **eco**, the band gate only (pulse and glide allowed).",
        "",
        "Both rank the **fair fuel**: the fuel divided by that of the *energy-matched passive*, the passive driver "
        "driving as much less as the row did (hmv_gym.protocol.fair: passive drives told traces lowered and scaled "
        "inside the band, their fuel change fitted on SAE J2951's EER through the origin, one slope per cycle; "
        "*correction* is that slope times the row's EER, never below zero for driving more). A policy that only "
        "drives less than the trace scores as passive does: the **drives less** row (the passive driver told the "
        "trace 1.2 km/h lower) is the probe that holds the score to it. Change is against the passive baseline; "
        "*jerk* is the car's RMS jerk (m/s3) and *valve/km* the valve-17 command's travel in full strokes per km "
        "(drivability).",
        "",
    ]
    for t_name, tb in board["tracks"].items():
        results = tb["results"]
        oracle_entry = tb.get("oracle")
        lines += [f"# Track: {t_name}", "", f"{tb['track']['description']}; results hash `{tb['results_hash']}`. "
                  f"*EER*: the tractive energy per km against the trace's{_reference_eer(results)}.", ""]  # fmt: skip
        if oracle_entry is not None:
            lines += [
                "The **oracle** rows are a non-causal reference, not ranked: the least fair fuel a dynamic program",
                "allows under this track's rules (the *bound*, reduced model) and a plan under them driven through the",
                "env (the *replay*; docs/oracle.md); the **causal reference** is a model-predictive controller on the",
                "same model that sees only what an agent sees (the trace's preview), replayed the same way: a row that",
                "does not beat it has not learnt what a 10 s preview allows. *Oracle share*: (passive - row) /",
                "(passive - bound), on the fair fuel, shown where the row and the replay are valid.",
                "",
            ]
        names = list(results)
        lines += [
            f"## {t_name}: summary",
            "",
            "Fair change against passive (raw change in brackets), per cycle; a row over training seeds gives its "
            "mean and its worst seed's fair change; *invalid*: a gate of this track fails (the cycle's table says "
            "which).",
            "",
            "| cycle | passive L/100 km | " + " | ".join(n for n in names if n != REFERENCE) + " |",
            "|---|---:|" + "---:|" * (len(names) - 1),
        ]
        for cycle in proto["cycles"]:
            row = [f"{results[REFERENCE]['cycles'][cycle]['fuel_l_per_100km']['mean']:.2f}"]
            for n in names:
                if n == REFERENCE:
                    continue
                c = results[n]["cycles"][cycle]
                text = f"{c['fair_change_vs_passive_pct']:+.2f} % ({c['change_vs_passive_pct']:+.2f} %)"
                if "per_seed" in c:
                    text += f", worst {c['fair_change_worst_pct']:+.2f} %"
                row.append(text + ("" if c["valid"] else ", invalid"))
            lines.append(f"| {cycle} | " + " | ".join(row) + " |")
        combined = results[REFERENCE].get("epa_combined")
        if combined is not None:
            row = [f"{combined['fuel_l_per_100km']:.2f} ({combined['fuel_mpg_us']:.1f} mpg)"]
            for n in names:
                if n != REFERENCE:
                    e = results[n]["epa_combined"]
                    row.append(f"{e['fair_change_vs_passive_pct']:+.2f} % ({e['change_vs_passive_pct']:+.2f} %)"
                               + ("" if e["valid"] else ", invalid"))  # fmt: skip
            lines.append(f"| EPA combined ({combined['cycles']}) | " + " | ".join(row) + " |")
            lines += ["", "*EPA combined*: the city and highway cycles' fuel averaged as EPA combines them "
                      "(40 CFR 600.002: the harmonic 55/45 mean of the two fuel economies), raw and fair; the "
                      "regulations' FTP-75 is the city test, HWFET the highway one."]  # fmt: skip
        lines.append("")
        for cycle in proto["cycles"]:
            cells = [(name, res["cycles"][cycle]) for name, res in results.items()]
            valid = sorted((c for c in cells if c[1]["valid"]), key=lambda c: c[1]["fair_fuel_l_per_100km"]["mean"])
            invalid = [c for c in cells if not c[1]["valid"]]
            lines += [
                f"## {t_name}: {cycle}",
                "",
                "| rank | agent | fair L/100 km | fair change | L/100 km | change | correction % | EER % | ER % | "
                "DR % | ASCR % | IWR % | RMSSE km/h | outside band s | jerk | valve/km | oracle share | seeds |",
                "|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
            ]
            lines += [_row(str(rank), name, c) for rank, (name, c) in enumerate(valid, 1)]
            lines += [_row("invalid", name, c, f" ({_invalid_why(c)})") for name, c in invalid]
            if oracle_entry is not None:
                o = oracle_entry["cycles"][cycle]
                state = "" if o["valid"] else f" (replay invalid: {_invalid_why(o)})"
                lines.append(_row("reference", "**oracle** (non-causal): replay", o, state))
                cs = o["causal"]
                cstate = "" if cs["valid"] else f" (invalid: {_invalid_why(cs)})"
                lines.append(_row("reference", "**causal reference** (MPC, 10 s preview)", cs, cstate))
                ref = results[REFERENCE]["cycles"][cycle]["fair_fuel_l_per_100km"]["mean"]
                bound = o["bound_fuel_l_per_100km"]
                lines.append(f"| bound | **oracle** (non-causal): DP bound | {bound:.2f} | "
                             f"{100 * (bound / ref - 1):+.2f} % |" + " |" * 12 + " 100 % | |")  # fmt: skip
            lines.append("")
        per_seed = {n: r for n, r in results.items() if "training_seeds" in r}
        for name, res in per_seed.items():
            lines += ["", f"## {t_name}: {name}, each training seed", "",
                      "fair change (raw change; IWR, RMSSE); a seed a gate fails says which.", "",
                      "| cycle | " + " | ".join(f"seed {s}" for s in res["training_seeds"]) + " |",
                      "|---|" + "---:|" * len(res["training_seeds"])]  # fmt: skip
            for cycle in proto["cycles"]:
                runs = res["cycles"][cycle]["per_seed"].values()
                lines.append(
                    f"| {cycle} | "
                    + " | ".join(
                        f"{r['fair_change_vs_passive_pct']:+.2f} % ({r['change_vs_passive_pct']:+.2f} %; "
                        f"{r['iwr_pct']['mean']:+.1f} %, {r['rmsse_kmh']['mean']:.2f})"
                        + ("" if r["valid"] else f", invalid: {'; '.join(r['invalid_reasons'])}")
                        for r in runs
                    )
                    + " |"
                )
        lines += ["", f"## {t_name}: agents", ""]

        def run_text(a: Mapping[str, Any]) -> str:
            return (
                f"`{a['path']}`, trained with seed {a['trained_seed']} for {a['timesteps']} steps "
                f"({a['train_wall_time_s'] / 60:.1f} min) at commit `{a['trained_commit']}` by `{a['command']}`"
            )

        for name, res in results.items():
            a = res["agent"]
            extra = f": {run_text(a)}" if "path" in a else ""
            lines.append(f"- **{name}**: {a['kind']}{extra}")
            for run in a.get("runs", []):
                lines.append(f"  - {run_text(run)}")
        lines.append("")
    return "\n".join(lines)
