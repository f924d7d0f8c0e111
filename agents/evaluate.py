"""Evaluate an agent over the protocol: a thin command over ``hmv_gym.protocol.leaderboard``.

Usage:  python agents/evaluate.py --agent passive|random|ppo|RUN_DIR [--cycle NAME ...] [--seeds 0 1 2] [--json out]
Same as ``hmv-gym evaluate``.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence

from hmv_gym.cli import main as cli_main


def main(argv: Sequence[str] | None = None) -> int:
    """Run ``hmv-gym evaluate`` with these arguments."""
    return cli_main(["evaluate", *(sys.argv[1:] if argv is None else argv)])


if __name__ == "__main__":
    sys.exit(main())
