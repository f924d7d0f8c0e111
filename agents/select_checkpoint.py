"""Choose a PPO run's model among its checkpoints on validation cycles (hmv_gym.rl.select).

Usage:  python agents/select_checkpoint.py --run runs/ppo_seed0 [--from-step 10000000] [--cycle markov_500 ...]

Drives every checkpoint from ``--from-step`` on, and the final model, over the validation cycles
(markov_500 to markov_504, markov_507/2 and markov_508/2, markov_509*0.3 and markov_510*0.3 by default;
no protocol cycle), keeps the
one with the least worst-cycle fuel change against passive among those valid on all of them,
copies it to the run's model.zip (the final model stays as final_model.zip) and records every
candidate in run.yaml's ``selection``.
"""

from __future__ import annotations

import argparse
import sys

from hmv_gym.protocol.cycle_sets import VALIDATION_CYCLES
from hmv_gym.rl.select import select_checkpoint


def main(argv: list[str] | None = None) -> int:
    """Select the model of each run folder given."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", required=True, nargs="+", help="run folder(s) written by agents/train_ppo.py")
    parser.add_argument("--from-step", type=int, default=0, help="the first checkpoint considered (steps)")
    parser.add_argument(
        "--cycle",
        action="append",
        help="a validation cycle (repeatable); default hmv_gym.protocol.cycle_sets.VALIDATION_CYCLES",
    )
    args = parser.parse_args(argv)
    cycles = args.cycle or list(VALIDATION_CYCLES)
    for run in args.run:
        sel = select_checkpoint(run, cycles, args.from_step, progress=lambda s, r=run: print(f"{r}: {s}", flush=True))
        print(f"{run}: chose {sel['chosen']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
