"""The feasibility gate: which episodes count at all.

A result whose time outside the trace band (not counting full throttle) exceeds
:data:`FEASIBILITY_LIMIT` of the cycle, or that stalls, overheats or does not finish the cycle, is
**invalid**: the leaderboard does not rank it, checkpoint selection does not choose it, and the
oracle's replay must pass it.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

FEASIBILITY_LIMIT = 0.01
"""The time outside the band a valid episode may have, as a fraction of the cycle's duration."""


def feasible(summary: Mapping[str, Any]) -> tuple[bool, str]:
    """The feasibility gate: (valid, reason if not)."""
    if summary["stalled"]:
        return False, "engine stalled"
    if summary["overheated"]:
        return False, "oil over its limit"
    if not summary["completed"]:
        return False, "cycle not completed"
    limit = FEASIBILITY_LIMIT * summary["duration_s"]
    if summary["time_outside_band_s"] > limit:
        return False, f"{summary['time_outside_band_s']:.1f} s outside the band > {limit:.1f} s"
    return True, ""
