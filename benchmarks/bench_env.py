"""Speed of HMVariator-v0 next to gymnasium's CartPole-v1, measured in one run.

Usage:  python benchmarks/bench_env.py [--seconds 3] [--out docs/performance.md]

Measures steps per second with uniform random actions (episodes reset as
they end) of

* ``gym.make("HMVariator-v0")`` and the unwrapped env, against ``gym.make("CartPole-v1")``;
* the native vector env at N = 1, 64, 1024, 4096, against CartPole-v1's
  vector env (``vectorization_mode="vector_entry_point"``) at the same N;
* the passive driver through ``gym.make`` (a load that drives the cycle);
* one whole UDDS and WLTC 3b drive with the passive driver, as ``hmv-gym simulate --policy passive``
  runs it (in-process, warm: ``run_episode`` on the unwrapped env, the compiled whole-drive path),
  against FASTSim 3.1 driving its 2012 Ford Fusion over UDDS (``pip install -e ".[bench]"``);
* the env's share of PPO training wall time (two rollouts and updates of ``configs/ppo/hmvariator.yaml``);
* where the single env's step time goes (action parsing, the compiled step,
  building ``info``, gymnasium's wrappers) and the compiled step's cost per
  env and substep in the vector env;
* the vector env at N = 1024 with 4, 2 and 1 substeps per control step: the cost of a substep and of
  the rest of the step, and the physics alone, against the budget the vector target leaves; the share of
  steps whose active set changes under random actions.

and writes the table into ``docs/performance.md`` with the command, commit and machine.
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import sys
import time
from collections.abc import Callable
from datetime import datetime, timezone
from pathlib import Path

import gymnasium as gym
import numpy as np

import hmv_gym  # noqa: F401
from hmv_gym.envs.batch import DriveBatch
from hmv_gym.envs.hmvariator import parse_action
from hmv_gym.envs.vector import HMVariatorVectorEnv
from hmv_gym.fileio import write_atomic
from hmv_gym.policies.passive import PassiveDriver
from hmv_gym.protocol.evaluation import passive_drives, run_episode
from hmv_gym.protocol.versioning import git_commit

ROOT = Path(__file__).resolve().parents[1]
VECTOR_SIZES = (1, 64, 1024, 4096)


def single_rate(env: gym.Env, seconds: float, policy=None) -> float:
    """Steps per second of ``env`` with random actions (or ``policy``), resetting as episodes end."""
    rng = np.random.default_rng(0)
    space = env.action_space
    discrete = isinstance(space, gym.spaces.Discrete)
    batch = 4096
    obs, _ = env.reset(seed=0)
    if policy is not None and hasattr(policy, "reset"):
        policy.reset()
    steps = 0
    start = time.perf_counter()
    while True:
        if discrete:
            actions = rng.integers(0, space.n, size=batch)
        else:
            actions = rng.uniform(-1.0, 1.0, size=(batch, *space.shape)).astype(np.float32)
        for a in actions:
            obs, _, terminated, truncated, _ = env.step(policy(obs) if policy is not None else a)
            if terminated or truncated:
                obs, _ = env.reset()
                if policy is not None and hasattr(policy, "reset"):
                    policy.reset()
        steps += batch
        elapsed = time.perf_counter() - start
        if elapsed >= seconds:
            return steps / elapsed


def vector_rate(env: gym.vector.VectorEnv, seconds: float) -> float:
    """Env-steps per second of a vector env with random actions (autoreset by the env)."""
    rng = np.random.default_rng(0)
    env.reset(seed=0)
    space = env.single_action_space
    n = env.num_envs
    steps = 0
    start = time.perf_counter()
    while True:
        for _ in range(8):
            if isinstance(space, gym.spaces.Discrete):
                actions = rng.integers(0, space.n, size=n)
            else:
                actions = rng.uniform(-1.0, 1.0, size=(n, *space.shape)).astype(np.float32)
            env.step(actions)
        steps += 8 * n
        elapsed = time.perf_counter() - start
        if elapsed >= seconds:
            return steps / elapsed


def paired(ours: Callable[[float], float], theirs: Callable[[float], float], seconds: float,
           rounds: int = 6) -> tuple[float, float]:  # fmt: skip
    """Two rates measured in turns, ``rounds`` rounds of ``seconds / rounds`` each; each keeps its best round.

    This machine's speed drifts by tens of percent over seconds (a shared VM): measured in turns,
    both sides see the same drift, and the best round is the least disturbed one.
    """
    best_ours = best_theirs = 0.0
    for _ in range(rounds):
        best_ours = max(best_ours, ours(seconds / rounds))
        best_theirs = max(best_theirs, theirs(seconds / rounds))
    return best_ours, best_theirs


def whole_drive(cycle: str, repeats: int = 5) -> tuple[float, int]:
    """Best wall time of ``run_episode`` with the passive driver on the unwrapped env (``hmv-gym simulate``'s path)."""
    env = gym.make("HMVariator-v0", cycle=cycle).unwrapped
    driver = PassiveDriver.for_env(env)
    run_episode(env, driver)  # warm-up (compilation is cached on disk, this only warms caches)
    best = math.inf
    for _ in range(repeats):
        start = time.perf_counter()
        ep = run_episode(env, driver)
        best = min(best, time.perf_counter() - start)
    return best, ep.summary["steps"]


def design_sweep(cycle: str = "udds") -> tuple[int, float, float, int]:
    """A sweep of 1,000 designs (40 masses x 25 gear ratios i78) over ``cycle`` with the passive driver.

    Returns the count, the wall time of the one call of :func:`hmv_gym.protocol.evaluation.passive_drives`
    (building the 1,000 parameter records included), the best wall time of one such drive alone
    (``hmv-gym simulate``'s path), and the count of designs whose drive is valid (no stall, in the band).
    """
    designs = [{"vehicle": {"mass_kg": float(m)}, "variator": {"i78": float(g)}}
               for m in np.linspace(1200.0, 2000.0, 40) for g in np.linspace(1.0, 1.5, 25)]  # fmt: skip
    pairs = [(d, cycle) for d in designs]
    passive_drives(pairs[:2])  # warm-up: loads the compiled kernels
    start = time.perf_counter()
    out = passive_drives(pairs)
    wall = time.perf_counter() - start
    one, _ = whole_drive(cycle)
    valid = sum(not s["stalled"] and s["time_outside_band_s"] <= 0.01 * s["duration_s"] for s in out)
    return len(pairs), wall, one, valid


def fastsim_udds(repeats: int = 5) -> float | None:
    """Best wall time of FASTSim 3.1 driving its 2012 Ford Fusion over UDDS (None without fastsim)."""
    try:
        import fastsim
    except ImportError:
        return None
    veh = fastsim.Vehicle.from_resource("2012_Ford_Fusion.yaml")
    cyc = fastsim.Cycle.from_resource("udds.csv")
    best = math.inf
    for _ in range(repeats + 1):
        start = time.perf_counter()
        fastsim.SimDrive(veh, cyc).walk()
        best = min(best, time.perf_counter() - start)
    return best


def ppo_env_share(rollouts: int = 8) -> tuple[float, float, int]:
    """Env share of the wall time of ``rollouts`` PPO rollouts and updates (default config): (share, wall, steps).

    Eight, not two: the env's part of a two-rollout run (0.1 s) moved by +-1.5 points from run to run.
    """
    import dataclasses
    import tempfile

    import yaml

    from hmv_gym.rl.config import load_ppo_config
    from hmv_gym.rl.train import train

    cfg = load_ppo_config(ROOT / "configs" / "ppo" / "hmvariator.yaml")
    steps = rollouts * cfg.n_envs * cfg.n_steps
    cfg = dataclasses.replace(cfg, n_timesteps=steps)
    with tempfile.TemporaryDirectory() as tmp:
        run = train(cfg, Path(tmp) / "run", seed=0, argv=["bench_env.py"], progress=False)
        record = yaml.safe_load((run / "run.yaml").read_text())
    return float(record["env_share_of_wall_time"]), float(record["wall_time_s"]), steps


def per_call_us(fn, calls: int, repeats: int = 3) -> float:
    """Wall time of ``fn()`` in microseconds: the best of ``repeats`` means over ``calls`` calls each."""
    best = math.inf
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(calls):
            fn()
        best = min(best, (time.perf_counter() - start) / calls * 1.0e6)
    return best


def env_step_us(env: gym.Env, action: np.ndarray, calls: int, repeats: int = 3) -> float:
    """Microseconds per ``env.step(action)``, resetting when the episode ends (best of ``repeats``)."""
    env.reset(seed=0)

    def step() -> None:
        if env.step(action)[2]:
            env.reset()

    return per_call_us(step, calls, repeats)


def kernel_us(n_envs: int, calls: int) -> float:
    """Microseconds per call of the compiled control step of a batch of ``n_envs``, random inputs, resets as needed."""
    b = DriveBatch(n_envs)
    b.reset()
    rng = np.random.default_rng(0)
    thr, valve = rng.uniform(0.0, 1.0, size=(2, calls, n_envs))
    active = np.ones(n_envs, dtype=np.bool_)
    b.step(thr[0], valve[0], active)  # the first call loads the compiled kernel
    b.reset()
    start = time.perf_counter()
    for k in range(calls):
        b.step(thr[k], valve[k], active)
        if b.terminated.any():
            b.reset(b.terminated.copy())
    return (time.perf_counter() - start) / calls * 1.0e6


def physics_us(n_envs: int, calls: int) -> float:
    """Microseconds per call of the physics alone (``Powertrain.step``, unchecked) on the inputs of :func:`kernel_us`.

    The same random throttle and valve commands, no brake, a level road; engines that stall stay stalled
    (the physics has no episodes), which :func:`kernel_us`'s resets avoid, so this is the physics' share of
    a batch of running cars only roughly.
    """
    b = DriveBatch(n_envs)
    b.reset()
    pt = b.pt
    rng = np.random.default_rng(0)
    thr, valve = rng.uniform(0.0, 1.0, size=(2, calls, n_envs))
    zero = np.zeros(n_envs)
    pt.step(thr[0], valve[0], zero, zero, b.dt, check=False)  # the first call loads the compiled kernel
    b.reset()
    start = time.perf_counter()
    for k in range(calls):
        pt.step(thr[k], valve[k], zero, zero, b.dt, check=False)
    return (time.perf_counter() - start) / calls * 1.0e6


SUBSTEPS_S = (0.025, 0.05, 0.1)  # the shipped substep, and two that fail the convergence criterion


def event_share(n_envs: int = 1024, steps: int = 600) -> float:
    """Share of env-steps, under random actions, in which a substep's active set changed.

    The actions are drawn as :func:`vector_rate` draws them; the active set is the freewheel's, the relief
    valve's and the make-up valves' (``passes_max > 1``): the steps an event-aware longer substep would have
    to cut finer (docs/physics.md §6). Deterministic (seed 0).
    """
    env = HMVariatorVectorEnv(n_envs)
    rng = np.random.default_rng(0)
    env.reset(seed=0)
    out = env.batch.pt.rows["out"]
    events = 0
    for _ in range(steps):
        env.step(rng.uniform(-1.0, 1.0, size=(n_envs, 2)).astype(np.float32))
        events += int(np.count_nonzero(out["passes_max"] > 1))
    return events / (steps * n_envs)


def substep_split(seconds: float, n_envs: int = 1024, rounds: int = 8) -> list[str]:
    """The vector env's step at ``n_envs``: the cost of a substep and of the rest (the cost side of a longer step).

    The vector env with ``solver.substep_s`` of :data:`SUBSTEPS_S` (4, 2 and 1 substeps per 0.1 s control step),
    the physics alone at the shipped substep (:func:`physics_us`) and CartPole-v1's vector env, all taking turns
    over ``rounds`` rounds. The rates shown are each one's best round; a line through the three of each round
    gives that round's cost of one substep and of the rest of the step, and the split is the median over the
    rounds (a line through best rounds would mix the VM's speeds); the physics alone is set against the budget
    of its own round.
    """
    envs = [HMVariatorVectorEnv(n_envs, config={"solver": {"substep_s": h}}) for h in SUBSTEPS_S]
    pole = gym.make_vec("CartPole-v1", num_envs=n_envs, vectorization_mode="vector_entry_point")
    subs = np.array([env.batch.n_sub for env in envs], dtype=float)
    rates, carts, fits, physics = [], [], [], []
    for _ in range(rounds):
        rates.append([vector_rate(env, seconds / rounds) for env in envs])
        carts.append(vector_rate(pole, seconds / rounds))
        physics.append(physics_us(n_envs, 400) * 1.0e3 / n_envs)
        fits.append(np.polyfit(subs, 1.0e9 / np.array(rates[-1]), 1))  # within one round: one speed of the VM
    per_substep, rest = np.median(np.array(fits), axis=0)
    budgets = 1.0e9 / (0.3 * np.array(carts))
    budget = float(np.median(budgets))
    physics_share = float(np.median(np.array(physics) / budgets))
    best = np.max(np.array(rates), axis=0)
    cart = max(carts)
    ns = 1.0e9 / best
    cells = ", ".join(f"{int(n)} substep{'s' if n > 1 else ''} {t:,.0f} ns ({r / cart:.3f}x)"
                      for n, t, r in zip(subs, ns, best, strict=True))  # fmt: skip
    met = [int(n) for n, r in zip(subs, best, strict=True) if r / cart >= 0.3]
    verdict = (f"in this run the target was met with {' and '.join(map(str, met))} substep(s) per control step"
               if met else "in this run not even one substep per control step met the target")  # fmt: skip
    share = event_share(n_envs)
    aware = rest + per_substep * (2.0 + 2.0 * share)  # 2 substeps, 4 on the steps with an event
    reach = (
        f"the episode's pieces and the Python would have to fit in the other {100 * (1.0 - physics_share):.0f} %"
        if physics_share < 1.0
        else "even with the episode's pieces and the Python at zero cost the target is out of reach at this substep"
    )
    return [
        f"**What a longer substep would buy** (cost only: 50 and 100 ms fail the convergence criterion of "
        f"docs/physics.md §6). The vector env at N = {n_envs}, random actions, with `solver.substep_s` "
        f"{', '.join(f'{h:g}' for h in SUBSTEPS_S)} s, taking turns with CartPole-v1's vector env "
        f"(best {cart:,.0f} steps/s), each its best of {rounds} rounds: {cells} per env-step. A line through the "
        f"three, the median over the rounds: {per_substep:,.0f} ns per substep and {rest:,.0f} ns for the rest of "
        "the step (the episode's pieces, the control step's own bookkeeping and the Python around the compiled "
        f"call; each round's line moves by tens of ns with the VM's speed). 0.3x leaves {budget:,.0f} ns (the "
        f"median over the rounds); {verdict}.",
        "",
        f"The physics alone at the shipped substep (`Powertrain.step`, {int(subs[0])} substeps, taking the same "
        f"turns; best round {min(physics):,.0f} ns per env-step) takes {100 * physics_share:.0f} % of that budget "
        f"(the median over the rounds, each round's physics against its own budget): {reach}. Under these random "
        f"actions {100 * share:.1f} % of the env-steps change a substep's active set "
        "(`event_share`: the freewheel, relief or a make-up valve), the least an event-aware longer step "
        "(docs/physics.md §6) would have to cut finer. A 50 ms step that cut only those steps into four substeps "
        f"would cost about {aware:,.0f} ns per env-step ({budget / aware * 0.3:.2f}x; an estimate from the split "
        "above at backward Euler's cost per substep, not a measurement).",
    ]


def profile(ours_rate_1024: float, cart_rate_1024: float) -> list[str]:
    """Where one step of the single env goes, and the compiled step's cost per env-substep.

    ``ours_rate_1024``, ``cart_rate_1024``: the vector envs' rates at N = 1024 (env-steps/s) in the
    table above, for where a vector step's time goes and the budget the vector target leaves.

    Each piece is timed alone with one fixed action (throttle 0.6, valve 17 open: the engine revs in
    neutral and nothing ends the episode before the cycle does); the pieces take turns, five rounds,
    and each keeps its best round, so that a slow spell of the machine does not land on one piece.
    """
    calls = 20_000
    action = np.array([0.2, 1.0], dtype=np.float32)
    b = DriveBatch(1, keep_info=True)
    b.reset()
    thr, valve, active = np.full(1, 0.6), np.ones(1), np.ones(1, dtype=np.bool_)
    b.step(thr, valve, active)  # the first call loads the compiled kernel
    made_env, bare_env = gym.make("HMVariator-v0"), gym.make("HMVariator-v0").unwrapped
    parse = step = info = made = unwrapped = math.inf
    for _ in range(5):
        parse = min(parse, per_call_us(lambda: parse_action(action), calls, 1))
        step = min(step, per_call_us(b.step_all, calls, 1))
        info = min(info, per_call_us(lambda: b.step_info(0), calls, 1))
        made = min(made, env_step_us(made_env, action, calls, 1))
        unwrapped = min(unwrapped, env_step_us(bare_env, action, calls, 1))
    lines = [
        f"Where the single env's step goes (µs per step; each piece timed alone, back to back, over {calls:,} "
        "calls, the pieces taking turns over five rounds, each its best round, one fixed action):",
        "",
        "| piece | µs per step |",
        "|---|---:|",
        f"| action validation (`parse_action`) | {parse:.2f} |",
        f"| compiled control step (`DriveBatch.step_all`, {b.n_sub} substeps, n_envs = 1) | {step:.2f} |",
        f"| building `info` (`DriveBatch.step_info`) | {info:.2f} |",
        f"| the rest of `HMVariatorEnv.step` (observation copy, bookkeeping) | {unwrapped - parse - step - info:.2f} |",
        f"| gymnasium's wrappers added by `gym.make` | {made - unwrapped:.2f} |",
        f"| **one step through `gym.make`** | **{made:.2f}** |",
        "",
        "The compiled step alone over a batch (random inputs; the vector env's rate above adds the",
        "Python around it), and the physics alone on the same inputs (`Powertrain.step`: the substeps,",
        "without the episode's brake, band, reward, metrics and observation):",
        "",
        "| batch of N | µs per call | ns per env-step | ns per env-substep | physics alone, ns per env-step |",
        "|---|---:|---:|---:|---:|",
    ]
    for n in (1, 64, 1024):
        calls = max(200, 200_000 // n)
        us = min(kernel_us(n, calls) for _ in range(3))
        phys = min(physics_us(n, calls) for _ in range(3))
        lines.append(
            f"| N = {n} | {us:,.1f} | {us * 1e3 / n:,.0f} | {us * 1e3 / n / b.n_sub:,.0f} | {phys * 1e3 / n:,.0f} |"
        )
    budget = 1.0e9 / (0.3 * cart_rate_1024)
    whole = 1.0e9 / ours_rate_1024
    kernel, physics = us * 1e3 / n, phys * 1e3 / n
    verdict = "within it" if whole <= budget else f"{whole / budget:.2f} times it"
    if kernel <= whole:
        split = (
            f"of which the physics ({b.n_sub} substeps) takes {physics:,.0f}, the episode's pieces (brake, band, "
            f"reward, J2951 metrics, observation) {kernel - physics:,.0f} and the Python around the compiled call "
            f"{whole - kernel:,.0f}"
        )
    else:  # the machine's speed drifted between the runs: a split would show a negative share
        split = (
            f"and the physics ({b.n_sub} substeps) alone {physics:,.0f}; the compiled step alone ({kernel:,.0f}) "
            "was timed slower than the whole step, so this run cannot split the rest between the episode's pieces "
            "and Python (the VM's speed drifted between the two runs; rerun for the split)"
        )
    lines += [
        "",
        f"At N = 1 both columns are mostly the call's own overhead. At N = 1024 (ns per env-step, the two cores "
        f"sharing the envs): the vector env's step takes {whole:,.0f} in the table above, {split}. "
        f"0.3x CartPole-v1's vector env leaves {budget:,.0f}: the step is {verdict}. Each piece is timed in its "
        "own run, so the shares add up only roughly. Function by function: docs/kernel_profile.md "
        "(`python benchmarks/profile_kernels.py --doc docs/kernel_profile.md`, with Linux perf).",
    ]
    return lines


def commit(out: Path) -> str:
    """The short commit measured (``+dirty`` if a tracked file differs; under ``hmv-gym docs``, its start)."""
    return git_commit(short=True)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=3.0, help="measuring time per row")
    parser.add_argument("--out", type=Path, default=ROOT / "docs" / "performance.md")
    args = parser.parse_args(argv)
    sec = args.seconds
    rows: list[tuple[str, float, float | None]] = []

    # Warm-up: the first call of each compiled kernel loads it from numba's cache.
    single_rate(gym.make("HMVariator-v0"), 0.2)
    vector_rate(gym.make_vec("HMVariator-v0", num_envs=2, vectorization_mode="vector_entry_point"), 0.2)

    cart_env = gym.make("CartPole-v1")
    for label, env in (
        ('gym.make("HMVariator-v0"), random actions', gym.make("HMVariator-v0")),
        ("HMVariatorEnv unwrapped, random actions", gym.make("HMVariator-v0").unwrapped),
    ):
        ours, cart = paired(lambda s, e=env: single_rate(e, s), lambda s: single_rate(cart_env, s), sec)
        rows.append((label, ours, cart))
    env = gym.make("HMVariator-v0")
    driver = PassiveDriver.for_env(env)
    ours, cart = paired(lambda s: single_rate(env, s, driver), lambda s: single_rate(cart_env, s), sec)
    rows.append(('gym.make("HMVariator-v0"), passive driver', ours, cart))
    for n in VECTOR_SIZES:
        hmv = gym.make_vec("HMVariator-v0", num_envs=n, vectorization_mode="vector_entry_point")
        pole = gym.make_vec("CartPole-v1", num_envs=n, vectorization_mode="vector_entry_point")
        ours, theirs = paired(lambda s, e=hmv: vector_rate(e, s), lambda s, e=pole: vector_rate(e, s), sec)
        rows.append((f"vector env, N = {n}, random actions", ours, theirs))
        print(f"N = {n}: {ours:,.0f} vs CartPole {theirs:,.0f}", file=sys.stderr)
    drives = {c: whole_drive(c) for c in ("udds", "wltc_3b")}
    sweep_n, sweep_s, one_s, sweep_valid = design_sweep()
    fastsim_s = fastsim_udds()
    ppo_env_share(1)  # warm-up: the first run loads the training path's compiled kernels from numba's cache
    share, ppo_wall, ppo_steps = ppo_env_share()

    threads = os.environ.get("NUMBA_NUM_THREADS", "-")
    lines = [
        "# Performance",
        "",
        "Generated by `python benchmarks/bench_env.py`; do not edit by hand, rerun the script.",
        "",
        f"- commit `{commit(args.out)}`, {datetime.now(timezone.utc).strftime('%Y-%m-%d %H:%M UTC')}",
        f"- machine: {platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}, "
        f"numpy {np.__version__}, gymnasium {gym.__version__}, numba threads {threads}",
        f"- each row measured for {sec:g} s a side in the same run, HMVariator-v0 and CartPole-v1 taking turns in six",
        "  rounds, each side its best round (this VM's speed drifts by tens of percent over seconds);",
        "  random actions are uniform in the action box,",
        "  episodes reset as they end (with random valve-17 commands the engine often stalls, so resets are",
        "  frequent; the passive-driver row is a load that drives the cycle).",
        "",
        "| what | HMVariator-v0 (steps/s) | CartPole-v1 (steps/s) | ratio |",
        "|---|---:|---:|---:|",
    ]
    for label, ours, theirs in rows:
        ratio = f"{ours / theirs:.2f}" if theirs else ""
        lines.append(f"| {label} | {ours:,.0f} | {theirs:,.0f} | {ratio} |")
    udds_s = drives["udds"][0]
    lines += [
        "",
        "| whole drive, passive driver (`hmv-gym simulate --policy passive`, in-process, warm) | steps | wall time "
        "| simulated s per wall s |",
        "|---|---:|---:|---:|",
    ]
    for cycle, (wall, steps) in drives.items():
        lines.append(f"| {cycle} | {steps} | {wall * 1e3:.1f} ms | {steps * 0.1 / wall:,.0f} |")
    fastsim_text = f"{fastsim_s * 1e3:.1f} ms" if fastsim_s is not None else "not installed"
    lines += [
        "",
        f"**Many drives in one call.** `hmv_gym.evaluation.passive_drives` drove {sweep_n:,} designs (40 vehicle "
        f"masses from 1200 to 2000 kg x 25 gear ratios i78 from 1.0 to 1.5) over UDDS in one call: "
        f"{sweep_s:.1f} s wall, building the {sweep_n:,} parameter records included, or "
        f"{sweep_s / sweep_n * 1e3:.1f} ms a drive, against {one_s * 1e3:.1f} ms for one drive alone "
        f"(the drives are spread over the {os.cpu_count()} cores; {sweep_valid:,} of the {sweep_n:,} are valid: "
        "no stall, at most 1 % of the cycle outside the band).",
    ]
    lines += [
        "",
        "The targets of this machine (issue: the core's shape and speed), measured in this run:",
        "",
        "| figure | measured | target |",
        "|---|---:|---:|",
        f"| single env through `gym.make`, random actions, vs CartPole-v1 | {rows[0][1] / rows[0][2]:.2f}x | >= 1.0x |",
        f"| native vector env N = 1024 vs CartPole-v1's vector env | "
        f"{next(o / t for label, o, t in rows if 'N = 1024' in label and t):.2f}x | >= 0.3x |",
        f"| passive UDDS drive vs FASTSim 3.1 2012 Ford Fusion over UDDS | {udds_s * 1e3:.1f} ms vs {fastsim_text}: "
        f"{(fastsim_s / udds_s) if fastsim_s else float('nan'):.2f}x | >= 0.25x |",
        f"| env share of PPO training wall time ({ppo_steps:,} steps of `configs/ppo/hmvariator.yaml`, "
        f"{ppo_wall:.1f} s wall, after a warm-up run) | {100 * share:.1f} % | <= 10 % |",
        "",
        *profile(*next((o, t) for label, o, t in rows if "N = 1024" in label and t)),
        "",
        *substep_split(4 * sec),
        "",
    ]
    text = "\n".join(lines)
    print(text)
    write_atomic(args.out, text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
