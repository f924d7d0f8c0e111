"""The crawl guard's speed, chosen on the validation cycles (docs/agents.md, item 24).

Drives each committed PPO agent (``hmv_gym.protocol.leaderboard.PPO_RUNS``, the chosen model of each training
seed) over the validation cycles (``hmv_gym.protocol.cycle_sets.VALIDATION_CYCLES``, which neither training
nor the protocol uses) with the residual's ``crawl_guard_kmh`` set to each speed given (``none``:
switched off, whatever the run's ``evaluation.yaml`` adds), and prints a markdown table: each
seed's worst fuel change against passive and the mean change, every drive checked by the
leaderboard's gate. About 1.5 min per speed on two cores.

    python research/crawl_guard_sweep.py [--speeds none 30 50 80 130] [--runs RUN ...]
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

from hmv_gym.policies.ppo import PPOPolicy
from hmv_gym.protocol.leaderboard import PPO_RUNS, feasible
from hmv_gym.rl.select import VALIDATION_CYCLES, _drive, passive_references


def speed(text: str) -> float | None:
    """A guard speed in km/h, or ``none``."""
    if text == "none":
        return None
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: expected a speed in km/h or none") from None


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--speeds", type=speed, nargs="+", default=[None, 30.0, 50.0, 80.0, 130.0])
    parser.add_argument("--runs", nargs="+", default=list(PPO_RUNS["regulatory"]))
    args = parser.parse_args(argv)

    env_kwargs: dict[str, Any] = PPOPolicy(args.runs[0]).env_kwargs
    passive = passive_references(VALIDATION_CYCLES, env_kwargs)
    print("| crawl guard | " + " | ".join(f"worst, {r.rsplit('/', 1)[-1]}" for r in args.runs) + " | mean (runs) |")
    print("|---|" + "---:|" * (len(args.runs) + 1))
    for kmh in args.speeds:
        worst, mean = [], []
        for run in args.runs:
            changes, invalid = {}, []
            for cycle in VALIDATION_CYCLES:
                policy = PPOPolicy(run)
                assert policy.residual is not None, f"{run}: the crawl guard needs a residual agent"
                policy.residual.crawl_guard_kmh = kmh
                summary = _drive(policy, cycle)
                if not feasible(summary)[0]:
                    invalid.append(cycle)
                changes[cycle] = 100.0 * (summary["fuel_l_per_100km"] / passive[cycle] - 1.0)
            w = max(changes, key=lambda c: changes[c])
            worst.append(f"{changes[w]:+.2f} % ({w})" + (f", invalid on {', '.join(invalid)}" if invalid else ""))
            mean.append(f"{sum(changes.values()) / len(changes):+.2f}")
            print(f"  {kmh} {run}: " + " ".join(f"{c} {v:+.2f}" for c, v in changes.items()), file=sys.stderr)
        label = "none" if kmh is None else f"{kmh:g} km/h"
        print(f"| {label} | " + " | ".join(worst) + f" | {' / '.join(mean)} % |", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
