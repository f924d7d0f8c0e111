"""Model selection on validation cycles: which of a run's checkpoints becomes its model.

A PPO run's last model is not always its best: the policy wanders between checkpoints, and
the training seeds differ more than the cycles do (docs/agents.md). :func:`select_checkpoint`
drives every checkpoint of a run (from ``from_step`` on, and the final model) over the
validation cycles (:data:`VALIDATION_CYCLES`: ``markov_500`` to ``markov_504``, ``markov_507`` and
``markov_508`` twice as fast, and ``markov_509`` and ``markov_510`` in slow traffic), which neither training nor the
leaderboard's protocol uses, and keeps the one whose worst change in fuel against the passive
baseline is least, among those the leaderboard's gate passes on every validation cycle. With a
``track`` (the run's), the change is the energy-fair one (:mod:`hmv_gym.protocol.fair`) and the gate the
track's (:mod:`hmv_gym.protocol.tracks`; its drive-quality gates only where the passive baseline itself
passes them). A
validation cycle must be one the passive baseline itself drives validly (the gate passes it):
elsewhere its fuel is of a drive cut short, and no change against it means anything.

The chosen model is copied to the run's ``model.zip`` and ``vecnormalize.pkl`` (the final ones
are kept as ``final_model.zip`` and ``final_vecnormalize.pkl``), and ``run.yaml`` gets a
``selection`` entry with every candidate's numbers, so that the choice can be checked and
redone. No protocol cycle takes part in the choice.
"""

from __future__ import annotations

import shutil
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import gymnasium as gym
import yaml

from hmv_gym.fileio import write_atomic
from hmv_gym.policies.passive import PassiveDriver
from hmv_gym.policies.ppo import PPOPolicy
from hmv_gym.protocol.cycle_sets import VALIDATION_CYCLES
from hmv_gym.protocol.evaluation import run_episode
from hmv_gym.protocol.gate import feasible

FINAL = "final"


def _checkpoints(run: Path, from_step: int) -> list[int]:
    steps = []
    for p in (run / "checkpoints").glob("step_*.zip"):
        try:
            n = int(p.stem.split("_")[1])
        except (IndexError, ValueError):
            continue
        if n >= from_step and (run / "checkpoints" / f"step_{n}_vecnormalize.pkl").is_file():
            steps.append(n)
    return sorted(steps)


def _drive(policy: Any, cycle: str) -> dict[str, Any]:
    env: Any = gym.make("HMVariator-v0", cycle=cycle, **policy.env_kwargs).unwrapped
    if hasattr(policy, "bind"):
        policy.bind(env)
    return run_episode(env, policy).summary


def passive_references(cycles: Sequence[str], env_kwargs: dict[str, Any]) -> dict[str, float]:
    """The passive baseline's fuel (L/100 km) on each validation cycle; a cycle it fails is a one-line error."""
    fuel = {}
    for c in cycles:
        env: Any = gym.make("HMVariator-v0", cycle=c, **env_kwargs).unwrapped
        s = run_episode(env, PassiveDriver.for_env(env)).summary
        ok, why = feasible(s)
        if not ok:
            raise ValueError(
                f"validation cycle {c!r}: the passive baseline itself is invalid there ({why}), so no fuel change "
                "against it can be measured; expected cycles the passive baseline drives validly"
            )
        fuel[c] = s["fuel_l_per_100km"]
    return fuel


def select_checkpoint(
    run_dir: str | Path,
    cycles: Sequence[str] = VALIDATION_CYCLES,
    from_step: int = 0,
    progress: Callable[[str], None] | None = None,
    track: str | None = None,
) -> dict[str, Any]:
    """Choose the run's model among its checkpoints (see the module docstring); returns the ``selection`` entry."""
    run = Path(run_dir)
    if not cycles:
        raise ValueError("select_checkpoint: cycles is empty, expected validation cycles")
    # a complete run folder (or a one-line error naming what is missing) and valid cycles, before any file moves
    passive = passive_references(cycles, PPOPolicy(run).env_kwargs)
    gates: dict[str, Any] = {c: feasible for c in cycles}
    fair_of: dict[str, Any] = {}
    if track is not None:
        from hmv_gym.protocol import fair
        from hmv_gym.protocol.tracks import track as track_named

        t = track_named(track)
        fair_of = fair.corrections(list(cycles))
        for c in cycles:
            if t.gate(fair_of[c]["base"])[0]:
                gates[c] = t.gate
    final_zip, final_stats = run / "final_model.zip", run / "final_vecnormalize.pkl"
    if not final_zip.is_file():
        shutil.copy2(run / "model.zip", final_zip)
        shutil.copy2(run / "vecnormalize.pkl", final_stats)
    candidates: list[dict[str, Any]] = []
    steps: list[int | str] = [*_checkpoints(run, from_step), FINAL]
    for step in steps:
        policy = PPOPolicy(run, checkpoint=step)
        per_cycle = {}
        for c in cycles:
            s = _drive(policy, c)
            ok, why = gates[c](s)
            change = s["fuel_l_per_100km"] / passive[c] - 1.0
            if c in fair_of:
                change = fair.score(s, fair_of[c]["correction"], fair_of[c]["base"])["fair_change_pct"] / 100.0
            per_cycle[c] = {"fuel_l_per_100km": s["fuel_l_per_100km"], "valid": ok, "reason": why,
                            "change": change}  # fmt: skip
        valid = all(v["valid"] for v in per_cycle.values())
        changes = [v["change"] for v in per_cycle.values()]
        candidates.append({"step": step, "valid": valid, "worst_change": max(changes),
                           "mean_change": sum(changes) / len(changes), "cycles": per_cycle})  # fmt: skip
        if progress is not None:
            progress(f"{step}: worst {100 * max(changes):+.2f} %, mean {100 * sum(changes) / len(changes):+.2f} %"
                     f"{'' if valid else ' (invalid)'}")  # fmt: skip
    pool = [c for c in candidates if c["valid"]] or candidates
    best = min(pool, key=lambda c: (c["worst_change"], c["mean_change"]))
    warning = None
    if not best["valid"]:
        warning = (f"no checkpoint of {str(run)!r} is valid on every validation cycle ({len(candidates)} tried); "
                   f"the least bad, {best['step']}, is the run's model, and the run is not a valid agent")  # fmt: skip
        print(f"select_checkpoint: warning: {warning}", file=sys.stderr, flush=True)
    if best["step"] == FINAL:
        src_zip, src_stats = final_zip, final_stats
    else:
        src_zip = run / "checkpoints" / f"step_{best['step']}.zip"
        src_stats = run / "checkpoints" / f"step_{best['step']}_vecnormalize.pkl"
    shutil.copy2(src_stats, run / "vecnormalize.pkl")
    shutil.copy2(src_zip, run / "model.zip")
    selection = {
        "rule": f"least worst-cycle {'fair ' if track else ''}fuel change against passive on the validation cycles, "
        f"among checkpoints valid on all of them{f' under the {track} track' if track else ''}",
        "track": track,
        "cycles": list(cycles),
        "from_step": from_step,
        "passive_l_per_100km": passive,
        "chosen": best["step"],
        "valid": best["valid"],
        "warning": warning,
        "candidates": candidates,
    }
    record = yaml.safe_load((run / "run.yaml").read_text(encoding="utf-8"))
    record["selection"] = selection
    write_atomic(run / "run.yaml", yaml.safe_dump(record, sort_keys=False))
    return selection
