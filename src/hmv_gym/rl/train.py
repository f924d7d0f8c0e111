"""Training PPO on HMVariator-v0: the library under ``agents/train_ppo.py``.

A run folder holds everything a run is and did:

* ``run.yaml``: the resolved PPO config, seed, command line, git commit, the env's
  parameters, timesteps done, wall time and the env's share of it (rewritten atomically);
* ``checkpoints/``: ``step_<N>.zip`` and ``step_<N>_vecnormalize.pkl``, written
  through temporary files so a killed run never leaves a half-written one;
* ``model.zip`` and ``vecnormalize.pkl``: the final policy and its observation statistics;
* ``eval/``: EvalCallback results on the held-out ``eval_cycle`` (and ``best/``);
* ``tb/``: TensorBoard logs.

``train(..., resume=True)`` continues a killed run from its last complete checkpoint.
"""

from __future__ import annotations

import os
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from stable_baselines3.common.callbacks import BaseCallback, CallbackList, EvalCallback
from stable_baselines3.common.vec_env import VecNormalize

from hmv_gym import cycles as cycles_mod
from hmv_gym.fileio import write_atomic
from hmv_gym.policies.residual import Residual
from hmv_gym.protocol.cycle_sets import VALIDATION_CYCLES
from hmv_gym.protocol.versioning import git_commit, stamp
from hmv_gym.rl.config import PPOConfig, lr_schedule
from hmv_gym.rl.vecenv import HMVariatorSB3VecEnv


class TimedVecEnv(HMVariatorSB3VecEnv):
    """The adapter, timing its own ``step_wait`` (the env's share of the training wall time)."""

    env_seconds = 0.0

    def step_wait(self):
        """Step and add the wall time to ``env_seconds``."""
        start = time.perf_counter()
        out = super().step_wait()
        self.env_seconds += time.perf_counter() - start
        return out


def training_cycles(cfg: PPOConfig, seed: int = 0) -> list[Any]:
    """The training cycles of ``cfg`` for training seed ``seed``.

    The config's cycles (cut into micro-trips if it says so) at each of its time scales, then its synthetic
    cycles (``hmv_gym.synthetic.training_set`` for ``seed``, at their own time scale); all of them at each of
    its speed scales (slow traffic, :func:`hmv_gym.cycles.speed_scaled`).
    """
    cycles = [cycles_mod.load(c) for c in cfg.train_cycles]
    if cfg.micro_trips:
        cycles = [piece for c in cycles for piece in cycles_mod.micro_trips(c)]
    out = [cycles_mod.time_scaled(c, float(f)) for f in cfg.time_scales for c in cycles]
    if cfg.synthetic is not None:
        from hmv_gym.synthetic import training_set

        s = cfg.synthetic
        out += training_set(int(s["count"]), seed, **{k: float(v) for k, v in s.items() if k != "count"})
    return [cycles_mod.speed_scaled(c, float(f)) for f in cfg.speed_scales for c in out]


def shortfall_prices(cycles: list[Any], env_kwargs: dict[str, Any], factor: float = 1.0) -> list[float]:
    """Each cycle's price of a metre behind the trace (``shortfall_cost``), in grams of fuel per metre.

    ``factor`` (``shortfall_price_factor``) times the passive car's fuel per metre on the cycle.
    """
    from hmv_gym.protocol.evaluation import passive_drives

    drives = passive_drives([(env_kwargs.get("config"), c) for c in cycles], dt=env_kwargs.get("dt", 0.1),
                            episode=env_kwargs.get("episode_params"))  # fmt: skip
    return [factor * d["fuel_g"] / (1.0e3 * d["distance_km"]) if d["distance_km"] > 0.0 else 0.0 for d in drives]


def fair_prices(cfg: PPOConfig, cycles: list[Any]) -> tuple[np.ndarray, list[float]]:
    """Each training cycle's four fair-cost prices (``HMVariatorSB3VecEnv``'s ``fair_prices``) and the coefficients.

    The coefficients: % fuel per % of ER and DR, the mean of the (ER, DR) fits of the passive families of the
    config's ``train_cycles`` (:func:`hmv_gym.protocol.fair.training_coefficients`; no protocol cycle); each
    cycle's prices turn them into grams with its passive fuel and its trace's J2951 totals.
    """
    from hmv_gym.metrics import j2951_totals
    from hmv_gym.physics.params import load_params
    from hmv_gym.protocol.evaluation import passive_drives
    from hmv_gym.protocol.fair import training_coefficients

    kw = cfg.env_kwargs
    dt = kw.get("dt", 0.1)
    a, b = training_coefficients(cfg.train_cycles, kw.get("config"), dt, kw.get("episode_params"))
    c_iwr, c_rmsse = cfg.quality_cost if cfg.quality_cost is not None else (0.0, 0.0)
    v = load_params(kw.get("config")).vehicle
    drives = passive_drives([(kw.get("config"), c) for c in cycles], dt=dt, episode=kw.get("episode_params"))
    rows = []
    for c, d in zip(cycles, drives, strict=True):
        t = np.arange(0.0, c.duration_s + 0.5 * dt, dt)
        ref = np.interp(t, c.time_s, c.speed_mps)
        dd, dt_m, iwd, iwt, ced, cet, *_, n = j2951_totals(ref, ref, dt, v.coast_a_n, v.coast_b_n_s_m,
                                                            v.coast_c_n_s2_m2, v.mass_kg)  # fmt: skip
        f0 = d["fuel_g"]
        rows.append([f0 * a / cet if cet > 0 else 0.0, f0 * b / dt_m if dt_m > 0 else 0.0,
                     f0 * c_iwr / iwt if iwt > 0 else 0.0, f0 * c_rmsse * 3.6**2 / (100.0 * n)])  # fmt: skip
    return np.array(rows), [a, b]


def make_envs(cfg: PPOConfig, seed: int) -> tuple[VecNormalize, VecNormalize, TimedVecEnv]:
    """The training env (normalised) and the evaluation env on the held-out cycle."""
    residual = Residual(**cfg.residual) if cfg.residual is not None else None
    cycles = training_cycles(cfg, seed)
    price = shortfall_prices(cycles, cfg.env_kwargs, cfg.shortfall_price_factor) if cfg.shortfall_cost else None
    fair = fair_prices(cfg, cycles)[0] if cfg.fair_cost else None
    raw = TimedVecEnv(cfg.n_envs, cycles, residual=residual, shuffle=True, payload_kg=cfg.payload_kg,
                      oil_cost=cfg.oil_cost, shortfall_price_g_per_m=price, fair_prices=fair,
                      **cfg.env_kwargs)  # fmt: skip
    raw.seed(seed)
    norm = {"gamma": cfg.gamma, **cfg.normalize}
    env = VecNormalize(raw, **norm)
    eval_raw = HMVariatorSB3VecEnv(1, cfg.eval_cycle, residual=Residual(**cfg.residual) if cfg.residual else None,
                                   **cfg.env_kwargs)  # fmt: skip
    eval_env = VecNormalize(eval_raw, training=False, norm_obs=norm.get("norm_obs", True), norm_reward=False)
    return env, eval_env, raw


def start_from(model: Any, env: VecNormalize, folder: Path) -> None:
    """Load the policy weights and the observation statistics of run folder ``folder`` into ``model`` and ``env``.

    The reward statistics start afresh (the reward is the new run's); the optimiser too.
    """
    from stable_baselines3 import PPO

    if not (folder / "model.zip").is_file() or not (folder / "vecnormalize.pkl").is_file():
        raise ValueError(f"init_from = {str(folder)!r}: expected a run folder with model.zip and vecnormalize.pkl")
    old = PPO.load(folder / "model.zip", device="cpu")
    model.policy.load_state_dict(old.policy.state_dict())
    stats = VecNormalize.load(str(folder / "vecnormalize.pkl"), env.venv)
    env.obs_rms = stats.obs_rms


class AtomicCheckpoint(BaseCallback):
    """Save the model and the VecNormalize statistics every ``every`` steps, atomically."""

    def __init__(self, every: int, folder: Path, on_save: Any = None) -> None:
        super().__init__()
        self.every = every
        self.folder = folder
        self.on_save = on_save
        self._next = every

    def _on_step(self) -> bool:
        if self.num_timesteps >= self._next:
            self._next = (self.num_timesteps // self.every + 1) * self.every
            save_checkpoint(self.model, self.folder, self.num_timesteps)
            if self.on_save is not None:
                self.on_save(self.num_timesteps)
        return True


class ProgressBar(BaseCallback):
    """A tqdm bar over the run's timesteps (no bar when stderr is not a terminal).

    Not SB3's ``learn(progress_bar=True)``: that one needs ``rich`` (not a dependency), draws into a log
    file when stderr is one, and starts a resumed run from zero; this one resumes at the steps done.
    """

    def __init__(self, total: int, done: int = 0) -> None:
        super().__init__()
        self.total = total
        self.done = done

    def _on_training_start(self) -> None:
        from tqdm import tqdm

        self.bar = tqdm(total=self.total, initial=self.done, unit="step", file=sys.stderr, disable=None, smoothing=0.05)

    def _on_step(self) -> bool:
        self.bar.n = min(self.num_timesteps, self.total)
        if self.n_calls % 64 == 0:
            self.bar.refresh()
        return True

    def _on_training_end(self) -> None:
        self.bar.close()


def save_model(model: Any, zip_path: Path, norm_path: Path) -> Path:
    """Write the model to ``zip_path`` and its VecNormalize statistics to ``norm_path``, through temporary files.

    The zip is put in place last: a saved model counts only once both files are there.
    """
    zip_path.parent.mkdir(parents=True, exist_ok=True)
    tmp = zip_path.with_name(f".{zip_path.stem}.{os.getpid()}.tmp.zip")
    model.save(tmp)
    norm = model.get_vec_normalize_env()
    if norm is not None:
        ntmp = norm_path.with_name(f".{norm_path.name}.{os.getpid()}.tmp")
        norm.save(str(ntmp))
        ntmp.replace(norm_path)
    tmp.replace(zip_path)
    return zip_path


def save_checkpoint(model: Any, folder: Path, steps: int) -> Path:
    """Write ``step_<steps>.zip`` and ``step_<steps>_vecnormalize.pkl`` (see :func:`save_model`)."""
    return save_model(model, folder / f"step_{steps}.zip", folder / f"step_{steps}_vecnormalize.pkl")


def last_checkpoint(folder: Path) -> tuple[int, Path] | None:
    """The newest complete checkpoint in ``folder`` (zip and statistics both present)."""
    best: tuple[int, Path] | None = None
    for p in folder.glob("step_*.zip"):
        try:
            steps = int(p.stem.split("_")[1])
        except (IndexError, ValueError):
            continue
        if (folder / f"step_{steps}_vecnormalize.pkl").exists() and (best is None or steps > best[0]):
            best = (steps, p)
    return best


class EvalAtEnd(EvalCallback):
    """SB3's EvalCallback, which also evaluates once at the end of a run if it has not at its last step.

    A run shorter than ``eval_freq`` would otherwise end with ``eval/`` and ``best/`` empty.
    """

    def _on_training_end(self) -> None:
        if not self.evaluations_timesteps or self.evaluations_timesteps[-1] != self.num_timesteps:
            self.n_calls = self.eval_freq  # the next _on_step is an evaluation step
            self._on_step()


def rollout_steps(cfg: PPOConfig, remaining: int) -> int:
    """The steps PPO takes for ``remaining`` asked: whole rollouts of ``n_envs * n_steps`` (SB3's ``learn``)."""
    rollout = cfg.n_envs * cfg.n_steps
    return -(-remaining // rollout) * rollout


def _write_run(run_dir: Path, record: dict[str, Any]) -> None:
    write_atomic(run_dir / "run.yaml", yaml.safe_dump(record, sort_keys=False))


def train(
    cfg: PPOConfig,
    run_dir: str | os.PathLike[str],
    seed: int = 0,
    argv: Sequence[str] | None = None,
    resume: bool = False,
    progress: bool = True,
) -> Path:
    """Train PPO by ``cfg`` into ``run_dir``; returns the run folder."""
    import torch
    from stable_baselines3 import PPO

    run = Path(run_dir)
    ckpt_dir = run / "checkpoints"
    if run.exists() and any(run.iterdir()) and not resume:
        raise ValueError(f"run folder {str(run)!r} exists and is not empty; pass --resume to continue it")
    run.mkdir(parents=True, exist_ok=True)
    torch.set_num_threads(cfg.torch_threads)
    env, eval_env, raw = make_envs(cfg, seed)
    done = 0
    previous: dict[str, Any] = {}
    if resume:
        # A killed run may leave temporary files behind; they were never renamed, so they are not results.
        for stale in [*ckpt_dir.glob(".step_*.tmp*"), *run.glob(".model.*.tmp*"), *run.glob(".vecnormalize.*.tmp")]:
            stale.unlink()
    if resume and (found := last_checkpoint(ckpt_dir)) is not None:
        done, path = found
        env = VecNormalize.load(str(ckpt_dir / f"step_{done}_vecnormalize.pkl"), raw)
        model = PPO.load(path, env=env, device="cpu", tensorboard_log=str(run / "tb"))
        if (run / "run.yaml").exists():
            previous = yaml.safe_load((run / "run.yaml").read_text()) or {}
    else:
        hyper = {k: getattr(cfg, k) for k in ("n_steps", "batch_size", "n_epochs", "gamma", "gae_lambda", "clip_range",
                                              "ent_coef", "vf_coef", "max_grad_norm")}  # fmt: skip
        model = PPO(cfg.policy, env, learning_rate=lr_schedule(cfg.learning_rate), policy_kwargs=cfg.policy_kwargs,
                    seed=seed, device="cpu", tensorboard_log=str(run / "tb"), verbose=0, **hyper)  # fmt: skip
        if cfg.init_from is not None:
            start_from(model, env, Path(cfg.init_from.format(seed=seed)))
    started = time.time()
    wall_before = float(previous.get("wall_time_s", 0.0))
    env_before = float(previous.get("env_time_s", 0.0))
    record: dict[str, Any] = {
        "env_id": "HMVariator-v0",
        **stamp(raw.batch.episode_params, raw.batch.params),
        "algorithm": "PPO (stable-baselines3)",
        "seed": seed,
        "command": " ".join(argv) if argv is not None else " ".join(sys.argv),
        "commit": git_commit(),
        "status": "running",
        "timesteps_done": done,
        "config": cfg.to_dict(),
        "track": cfg.track,
        "environment": raw.batch.describe() | {"cycles": [c.name for c in raw.batch.cycles]},
        "wall_time_s": wall_before,
        "env_time_s": env_before,
    }
    if previous.get("commit") and previous.get("commit") != record["commit"]:
        record["resumed_from_commit"] = previous["commit"]

    def on_save(steps: int) -> None:
        record["timesteps_done"] = steps
        record["wall_time_s"] = wall_before + time.time() - started
        record["env_time_s"] = env_before + raw.env_seconds
        _write_run(run, record)

    remaining = max(0, cfg.n_timesteps - done)
    planned = done + rollout_steps(cfg, remaining)
    record["timesteps_planned"] = planned
    if planned != cfg.n_timesteps:
        print(f"train: n_timesteps {cfg.n_timesteps} runs as {planned} steps, whole rollouts of n_envs {cfg.n_envs} "
              f"x n_steps {cfg.n_steps} = {cfg.n_envs * cfg.n_steps} steps", file=sys.stderr, flush=True)  # fmt: skip
    if cfg.eval_freq > planned:
        print(f"train: eval_freq {cfg.eval_freq} > the run's {planned} steps: one evaluation, at the end "
              "(--eval-freq sets it)", file=sys.stderr, flush=True)  # fmt: skip
    _write_run(run, record)
    callbacks = [
        AtomicCheckpoint(cfg.checkpoint_freq, ckpt_dir, on_save),
        EvalAtEnd(
            eval_env,
            eval_freq=max(1, cfg.eval_freq // cfg.n_envs),
            n_eval_episodes=1,
            warn=False,  # the adapter reports episodes itself, as Monitor would
            deterministic=True,
            best_model_save_path=str(run / "best"),
            log_path=str(run / "eval"),
            verbose=0,
        ),  # fmt: skip
    ]
    if progress:
        callbacks.append(ProgressBar(planned, done))
    if remaining:
        model.learn(total_timesteps=remaining, callback=CallbackList(callbacks), reset_num_timesteps=not resume,
                    tb_log_name="PPO")  # fmt: skip
    save_model(model, run / "model.zip", run / "vecnormalize.pkl")
    record.update(
        status="complete",
        timesteps_done=int(model.num_timesteps),
        wall_time_s=wall_before + time.time() - started,
        env_time_s=env_before + raw.env_seconds,
    )
    record["env_share_of_wall_time"] = record["env_time_s"] / max(record["wall_time_s"], 1e-9)
    _write_run(run, record)
    if cfg.selection is not None:
        from hmv_gym.rl.select import select_checkpoint

        cycles = cfg.selection.get("cycles") or list(VALIDATION_CYCLES)
        select_checkpoint(run, cycles, int(cfg.selection.get("from_step", 0)), track=cfg.track)
    return run


__all__ = ["train", "save_checkpoint", "save_model", "last_checkpoint", "np"]
