"""A saved PPO run as a policy: ``policy(obs) -> action`` with deterministic actions.

The run folder's ``model.zip``, ``vecnormalize.pkl`` (observation statistics)
and ``run.yaml`` (the config: env arguments, residual scales) are all it
needs; :func:`load_policy` returns a callable that the evaluation protocol
drives like any other policy.

An optional ``evaluation.yaml`` beside them adds residual guards the agent was not trained with,
``{residual: {NAME: VALUE, ...}, note: why}``: the training record in ``run.yaml`` stays as training
wrote it, and what the agent is evaluated with is written next to it (the committed agents' crawl guard,
docs/agents.md item 24).
"""

from __future__ import annotations

import pickle
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from hmv_gym.envs import contract
from hmv_gym.policies.residual import Residual, check_residual_keys


class PPOPolicy:
    """Deterministic actions of a trained PPO run on single observations or batches."""

    def __init__(self, run_dir: str | Path, checkpoint: int | str | None = None) -> None:
        """Load ``model.zip``, ``vecnormalize.pkl`` and ``run.yaml`` from ``run_dir``.

        ``checkpoint``: load the run's checkpoint after that many steps instead
        (``checkpoints/step_<N>.zip`` and its statistics), or ``"final"``: the last model of a run
        whose ``model.zip`` a selection replaced (``final_model.zip``, :mod:`hmv_gym.rl.select`).
        """
        import torch
        from stable_baselines3 import PPO

        run = Path(run_dir)
        model, stats = "model.zip", "vecnormalize.pkl"
        if checkpoint == "final":
            model, stats = "final_model.zip", "final_vecnormalize.pkl"
        elif checkpoint is not None:
            model, stats = f"checkpoints/step_{checkpoint}.zip", f"checkpoints/step_{checkpoint}_vecnormalize.pkl"
        for name in (model, stats, "run.yaml"):
            if not (run / name).is_file():
                raise ValueError(
                    f"PPO run {str(run)!r}: missing {name}; expected a folder written by agents/train_ppo.py"
                )
        self.checkpoint = checkpoint
        self.run_dir = run
        self.record: dict[str, Any] = yaml.safe_load((run / "run.yaml").read_text(encoding="utf-8"))
        cfg = self.record["config"]
        self.env_kwargs: dict[str, Any] = dict(cfg.get("env_kwargs") or {})
        torch.set_num_threads(int(cfg.get("torch_threads", 1)))
        self.model = PPO.load(run / model, device="cpu")
        self.model.policy.set_training_mode(False)
        with open(run / stats, "rb") as fh:
            norm = pickle.load(fh)  # noqa: S301 - a file this project wrote (SB3's VecNormalize.save)
        self.obs_rms = norm.obs_rms if norm.norm_obs else None
        self.clip_obs = float(norm.clip_obs)
        self.epsilon = float(norm.epsilon)
        self.evaluation = _evaluation_record(run, cfg)
        added = self.evaluation.get("residual") or {}
        self.residual = Residual(**{**cfg["residual"], **added}) if cfg.get("residual") else None
        self._bound = False

    @property
    def label(self) -> str:
        """How the leaderboard names this agent's kind."""
        if self.residual is None:
            return "PPO, direct control"
        added = sorted(self.evaluation.get("residual") or {})
        return "PPO, residual over the passive driver" + (f" (+ {', '.join(added)} after training)" if added else "")

    def bind(self, env: Any) -> PPOPolicy:
        """Match the residual's passive driver to ``env``'s parameters (done on first use otherwise)."""
        if self.residual is not None:
            batch = env.unwrapped.batch if hasattr(env, "unwrapped") else env.batch
            self.residual.bind(batch)
        self._bound = True
        return self

    def reset(self, mask: np.ndarray | None = None) -> None:
        """Start of an episode: reset the residual's driver state."""
        if self.residual is not None and self._bound:
            self.residual.reset(mask)

    def _normalize(self, obs: np.ndarray) -> np.ndarray:
        if self.obs_rms is None:
            return obs
        z = (obs - self.obs_rms.mean) / np.sqrt(self.obs_rms.var + self.epsilon)
        return np.clip(z, -self.clip_obs, self.clip_obs).astype(np.float32)

    def mean_action(self, normalized: np.ndarray) -> np.ndarray:
        """The policy's deterministic action (its Gaussian's mean) for a batch of normalised observations.

        The modules ``model.predict(obs, deterministic=True)`` runs, called directly: the same
        actions to the bit (tested), without SB3's per-call checks and conversions (a third of the
        time).
        """
        import torch

        pol = self.model.policy
        with torch.no_grad():
            features: Any = pol.extract_features(torch.as_tensor(normalized), pol.pi_features_extractor)
            return pol.action_net(pol.mlp_extractor.forward_actor(features)).numpy().reshape(-1, 2)

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        """Action(s) in the env's box for one observation or a batch."""
        if self.residual is not None and not self._bound:
            from hmv_gym.envs.batch import DriveBatch

            self.residual.bind(DriveBatch(1, config=self.env_kwargs.get("config")))
            self._bound = True
        o = np.asarray(obs, dtype=np.float32)
        batch = o.reshape(-1, o.shape[-1])
        action = np.clip(
            self.mean_action(self._normalize(batch)).astype(np.float64), contract.ACTION_LOW, contract.ACTION_HIGH
        )
        if self.residual is not None:
            action = contract.controls_to_actions(*self.residual.combine(batch, action))
        return action.astype(np.float32).reshape(o.shape[:-1] + (2,))


def _evaluation_record(run: Path, cfg: dict[str, Any]) -> dict[str, Any]:
    """The run's ``evaluation.yaml`` (see the module docstring), checked; ``{}`` without one."""
    path = run / "evaluation.yaml"
    if not path.is_file():
        return {}
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    where = str(path)
    if not (isinstance(data, dict) and set(data) <= {"residual", "note"} and isinstance(data.get("residual"), dict)):
        raise ValueError(f"{where}: {data!r}; expected {{residual: {{guard: value, ...}}, note: text}}")
    check_residual_keys(data["residual"], where)
    if not cfg.get("residual"):
        raise ValueError(f"{where}: adds residual guards to a run trained with direct control (no residual)")
    return data


def load_policy(run_dir: str | Path) -> PPOPolicy:
    """Load a PPO run folder as a policy."""
    return PPOPolicy(run_dir)
