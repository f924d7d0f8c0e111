"""The two tracks of the protocol: what a valid drive is, besides the band.

* ``regulatory``: the band gate (:mod:`.gate`) and WLTP's drive-trace criteria, -2.0 % < IWR < +4.0 % and
  RMSSE < 1.3 km/h (UN GTR No. 15 / UN Regulation No. 154, Annex B6 §2.6.8.3.1.3; the indices per SAE
  J2951 at 10 Hz with its filter, the prescribed speed standing in for the actual one while the car is
  behind the trace at full throttle, Annex B7 §7.1; docs/protocol.md). The savings left must come from the
  powertrain: valve 17, the throttle's timing, launches;
* ``eco``: the band gate only; pulse and glide allowed; IWR and RMSSE reported, not gated.

Both rank the energy-fair score (:mod:`.fair`). A track is named and versioned, and its rules are hashed
into every result scored under it (:func:`hmv_gym.protocol.versioning.results_hash`): a PPO run trained for
one track is refused on the other's board.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from hmv_gym.protocol.gate import feasible


@dataclass(frozen=True)
class Track:
    """A track's name, version and drive-quality gates (None: not gated)."""

    name: str
    version: int
    iwr_pct: tuple[float, float] | None
    rmsse_kmh: float | None
    description: str

    def spec(self) -> dict[str, Any]:
        """What is hashed into every result scored under the track."""
        return {k: v for k, v in dataclasses.asdict(self).items() if k != "description"}

    def gate(self, summary: Mapping[str, Any]) -> tuple[bool, str]:
        """(valid, reasons if not): the band gate, then the track's drive-quality gates."""
        ok, why = feasible(summary)
        reasons = [] if ok else [why]
        j = summary["j2951"]
        if self.iwr_pct is not None:
            lo, hi = self.iwr_pct
            iwr = j["IWR"]
            if not (math.isfinite(iwr) and lo < iwr < hi):
                reasons.append(f"IWR {iwr:+.2f} % outside ({lo:+.1f}, {hi:+.1f}) %")
        if self.rmsse_kmh is not None:
            rmsse = j["RMSSE_kmh"]
            if not (math.isfinite(rmsse) and rmsse < self.rmsse_kmh):
                reasons.append(f"RMSSE {rmsse:.2f} km/h >= {self.rmsse_kmh:g} km/h")
        return not reasons, "; ".join(reasons)


TRACKS = {
    "regulatory": Track("regulatory", 1, (-2.0, 4.0), 1.3,
                        "band gate and WLTP's drive-trace criteria (IWR, RMSSE); the fair score ranks"),
    "eco": Track("eco", 1, None, None, "band gate only (pulse and glide allowed); the fair score ranks"),
}  # fmt: skip


def track(name: str) -> Track:
    """The track named ``name``, or a one-line error naming the known ones."""
    if name not in TRACKS:
        raise ValueError(f"track {name!r}: expected one of {sorted(TRACKS)}")
    return TRACKS[name]
