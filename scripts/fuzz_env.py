"""Fuzz the environment: a million steps and more of random and adversarial actions.

Usage:  python scripts/fuzz_env.py [--steps 1000000] [--out docs/reliability.md]

Runs the native vector env (a batch per cycle, every built-in cycle) with
action patterns that a careless or hostile agent would send:

* ``uniform``: uniform random actions;
* ``bang-bang``: throttle and valve each jumping between -1 and +1 at random;
* ``flapping``: valve 17 opening and shutting at every step, throttle random;
* ``wot-standing``: full throttle with valve 17 shut from a standing start;
* ``out-of-box``: actions far outside the box (clipped by the env);
* ``passive-noisy``: the passive driver with large noise on both actions;
* ``passive-mild``: the passive driver with mild noise, which keeps to the trace: 300 s of every
  cycle (high speeds, a warm oil), 256 envs per vector env (the parallel kernel), on top of --steps.

and checks every step: all observations, rewards and energy-book terms
finite, observations inside the observation space, the energy residual
against the engine work. Writes the figures into ``docs/reliability.md``.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
from numpy.lib.recfunctions import structured_to_unstructured

import hmv_gym  # noqa: F401
from hmv_gym import cycles
from hmv_gym.docgen import replace_section
from hmv_gym.envs import HMVariatorVectorEnv
from hmv_gym.envs.contract import OBS_HIGH, OBS_LOW
from hmv_gym.policies.passive import PassiveDriver

ROOT = Path(__file__).resolve().parents[1]
PATTERNS = ("uniform", "bang-bang", "flapping", "wot-standing", "out-of-box", "passive-noisy", "passive-mild")


def actions(pattern: str, rng: np.random.Generator, n: int, k: int, obs: np.ndarray, driver: PassiveDriver):
    if pattern == "uniform":
        return rng.uniform(-1, 1, (n, 2))
    if pattern == "bang-bang":
        return rng.choice([-1.0, 1.0], size=(n, 2))
    if pattern == "flapping":
        return np.stack([rng.uniform(-1, 1, n), np.full(n, 1.0 if k % 2 else -1.0)], axis=1)
    if pattern == "wot-standing":
        return np.tile([1.0, -1.0], (n, 1))
    if pattern == "out-of-box":
        return rng.uniform(-1e6, 1e6, (n, 2))
    noise = 0.5 if pattern == "passive-noisy" else 0.1
    return driver(obs).astype(np.float64) + rng.normal(0.0, noise, (n, 2))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=1_000_000, help="env steps in all (at least)")
    parser.add_argument("--envs", type=int, default=64, help="envs per vector env")
    parser.add_argument("--out", type=Path, default=ROOT / "docs" / "reliability.md")
    args = parser.parse_args(argv)
    rng = np.random.default_rng(2026)
    names = cycles.available()
    adversarial = len(PATTERNS) - 1  # passive-mild comes on top
    per_run = max(1, -(-args.steps // (len(names) * adversarial * args.envs)))  # ceil: at least --steps
    total = 0
    nonfinite = 0
    outside_space = 0
    worst_rel = 0.0
    worst_abs = 0.0
    episodes = 0
    stalls = 0
    rows = []
    start = time.perf_counter()
    for pattern in PATTERNS:
        p_steps = 0
        p_start = time.perf_counter()
        p_worst = 0.0
        n_envs = 256 if pattern == "passive-mild" else args.envs
        for name in names:
            env = HMVariatorVectorEnv(num_envs=n_envs, cycle=name)
            # passive-mild drives 300 s of every cycle (all of it if shorter) on the parallel kernel
            steps_here = int(min(cycles.load(name).duration_s, 300.0) / 0.1) if pattern == "passive-mild" else per_run
            driver = PassiveDriver.for_env(env)
            obs, _ = env.reset(seed=0)
            work = np.zeros(n_envs)
            res = np.zeros(n_envs)
            for k in range(max(1, steps_here)):
                obs, rew, term, trunc, info = env.step(actions(pattern, rng, n_envs, k, obs, driver))
                book = env.batch.pt.book
                flat = structured_to_unstructured(book)
                finite = np.isfinite(obs).all() and np.isfinite(rew).all() and np.isfinite(flat).all()
                nonfinite += int(not finite)
                outside_space += int(np.any(obs < OBS_LOW) or np.any(obs > OBS_HIGH))
                work += np.abs(book["engine_work_j"])
                res += np.abs(book["residual_j"])
                worst_abs = max(worst_abs, float(np.abs(book["residual_j"]).max()))
                if term.any():
                    for i in np.flatnonzero(term):
                        s = info["episode_summary"][i]
                        episodes += 1
                        stalls += int(s["stalled"])
                        e = s["energy"]
                        if abs(e["engine_work_j"]) > 1e3:
                            rel = abs(e["residual_j"]) / abs(e["engine_work_j"])
                            worst_rel = max(worst_rel, rel)
                            p_worst = max(p_worst, rel)
                    driver.reset(term)
                p_steps += n_envs
            mask = work > 1e3
            if mask.any():
                rel = float((res[mask] / work[mask]).max())
                worst_rel = max(worst_rel, rel)
                p_worst = max(p_worst, rel)
        elapsed = time.perf_counter() - p_start
        total += p_steps
        rows.append((pattern, p_steps, p_steps / elapsed, p_worst))
        print(f"{pattern:14s} {p_steps:>9,d} steps {p_steps / elapsed:>10,.0f} steps/s worst residual {p_worst:.2e}",
              file=sys.stderr)  # fmt: skip
    wall = time.perf_counter() - start
    lines = [
        "## Fuzzing (generated)",
        "",
        f"Generated by `python scripts/fuzz_env.py --steps {args.steps}` ({args.envs} envs per vector env, "
        f"256 for passive-mild; every built-in cycle, {len(PATTERNS)} action patterns); do not edit by hand.",
        "",
        "| pattern | env steps | steps/s | worst residual / engine work |",
        "|---|---:|---:|---:|",
        *[f"| {p} | {s:,d} | {r:,.0f} | {w:.1e} |" for p, s, r, w in rows],
        "",
        f"- env steps in all: {total:,d} in {wall:.0f} s ({total / wall:,.0f} steps/s, checks included)",
        f"- steps with a non-finite observation, reward or energy term: {nonfinite}",
        f"- steps with an observation outside the observation space: {outside_space}",
        f"- worst energy residual: {worst_rel:.1e} of the engine work (episode or env), {worst_abs:.1e} J in one step",
        f"- episodes ended: {episodes}, of them by a stall: {stalls}",
        "",
    ]
    text = "\n".join(lines)
    print(text)
    target = args.out
    replace_section(target, "## Fuzzing (generated)", text, new="# Reliability\n\n")
    return 0 if nonfinite == 0 and outside_space == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
