"""Train PPO on HMVariator-v0: a thin command over ``hmv_gym.rl.train``.

Usage:  python agents/train_ppo.py --config configs/ppo/hmvariator.yaml --run runs/ppo [--seed 0]
        python agents/train_ppo.py --config ... --run runs/ppo --resume     # continue a killed run
        python agents/train_ppo.py ... --timesteps 2000                     # override n_timesteps
        python agents/train_ppo.py ... --hyperparams learning_rate:1e-4 n_epochs:5   # any config key (YAML value)
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence


def main(argv: Sequence[str] | None = None) -> int:
    """Parse the arguments, train, print where the run is."""
    args_list = list(sys.argv[1:] if argv is None else argv)
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                     formatter_class=argparse.ArgumentDefaultsHelpFormatter)  # fmt: skip
    parser.add_argument("--config", default="configs/ppo/hmvariator.yaml", help="the PPO config (YAML, by env id)")
    parser.add_argument("--run", required=True, help="run folder (created; must be empty unless --resume)")
    parser.add_argument("--seed", type=int, default=0, help="the training seed")
    parser.add_argument("--resume", action="store_true", help="continue from the run's last checkpoint")
    parser.add_argument("--timesteps", type=int, default=None, help="override n_timesteps of the config")
    parser.add_argument("--n-envs", type=int, default=None, help="override n_envs of the config")
    parser.add_argument("--eval-freq", type=int, default=None,
                        help="override eval_freq of the config: steps between evaluations on eval_cycle")  # fmt: skip
    parser.add_argument("--hyperparams", nargs="+", default=[], metavar="KEY:VALUE",
                        help="override any config key, the value in YAML (rl-baselines3-zoo's habit), "
                             "e.g. learning_rate:lin_1e-4 'policy_kwargs:{net_arch: [64, 64]}'")  # fmt: skip
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    args = parser.parse_args(args_list)
    try:
        from hmv_gym.cli import CompileNotice
        from hmv_gym.rl.config import load_ppo_config, with_overrides
        from hmv_gym.rl.train import train

        cfg = load_ppo_config(args.config)
        cfg = with_overrides(cfg, args.hyperparams)
        for flag, key, value in (("--timesteps", "n_timesteps", args.timesteps), ("--n-envs", "n_envs", args.n_envs),
                                 ("--eval-freq", "eval_freq", args.eval_freq)):  # fmt: skip
            if value is not None:
                cfg = with_overrides(cfg, [f"{key}:{value}"], where=flag)
        with CompileNotice():
            run = train(cfg, args.run, seed=args.seed, argv=["python", "agents/train_ppo.py", *args_list],
                        resume=args.resume, progress=not args.no_progress)  # fmt: skip
    except (ValueError, OSError) as exc:
        print(f"train_ppo: error: {exc}", file=sys.stderr)
        return 2
    print(f"run written to {run}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
