"""The oracle: the least fuel any policy can reach on a cycle, by dynamic programming (docs/oracle.md).

Deterministic DP over the whole cycle on a reduced model of the same powertrain: backward, with the
cost-to-go interpolated between grid speeds where a decision lands off the grid (the method of Sundström &
Guzzella, "A generic dynamic programming Matlab function", IEEE CCA 2009), so that a coast follows the road
load exactly instead of the nearest grid speed; the plan is the forward rollout against that cost-to-go.

* **State** at each DP step: the car's speed on a grid (inside the trace band, or below it where the band
  is out of reach at full load, as the gate excuses), and whether the engine drives the car (coupled) or
  not (decoupled: valve 17 open or the unit overrunning; the engine idles).
* **Decision**: the next speed. It fixes the wheel force; a positive force needs the engine coupled, a
  force the road load and the brakes can give needs it decoupled: so the decision is the throttle and
  valve 17, and nothing more (the brakes are automatic).
* **The engine coupled** runs where the variator puts it: the unit's steady characteristic with the
  carrier held, computed by the physics core itself on the virtual bench (``physics/bench.py``): for an
  output torque and speed, the engine torque and the engine speed (``K w8`` plus the machines' leakage
  slip). Below the speed where that puts the engine under ``min_engine_rpm``, or where the engine's
  full-load torque is short of what is needed, the engine runs faster and the excess flow slips through
  valve 17 (the launch), at the same torque: the slip loss is in the fuel.
* **Decoupled**, the engine idles at its idle fuel; leaving the coupled state credits the fuel cut-off
  while the engine spins down from its speed to the cut-off threshold, after the cut-off's delay (2.1 s,
  EPA ALPHA's) and only above its car speed; coupling again charges the fuel
  that brings the engine's inertia from idle to its new speed, at the engine's best efficiency.
* The gate's rules: the band with its full-throttle excuse, no stall (the engine never below
  ``min_engine_rpm`` when coupled), no overspeed (never above the rev limit).
* **A track's rules** (:mod:`.dual`): the fair score's energy term and, on ``regulatory``, IWR and RMSSE
  are sums over the steps, priced on the stage cost (Lagrange prices, tuned by bisection until the plan
  just passes); the bound is the dual bound those prices give, a lower bound on the least fair fuel of
  any plan that keeps the track's rules on the DP's terms.
* Only states the car can reach are kept: below the band it gets only at full load (``_reach``), which
  spares most of the ``below_band_m_s`` states at no change of any cost.

Where it simplifies it is optimistic: no variator drag on overrun, no relief or valve-17 slip while
coupling again, rev-matching at the engine's best efficiency, the viscous losses of a slipping pump
at the held speed's value, the fuel during the cut-off's delay at idle's rate. It cannot be guaranteed optimistic in
two places: the bench's oil is at 60 °C (hotter oil leaks more and drags less), and a DP step averages the
engine's operating point over the step (the convergence study bounds that error).

**Replay**: :func:`replay` drives a plan's speed and coupling through HMVariator-v0 with a tracking
policy that knows the plan (non-causal), giving a realised fuel the track's gates judge. The replayed
plan is a grid-only forward DP (every next speed a grid point) under the same prices, with launches above
``replay_launch_rpm`` (a torque reserve), a little inside the track's limits; on ``eco`` on a band narrowed
by a margin (a pulse-and-glide plan otherwise leaves the band in the env).

The package: :mod:`.dp` (the steady table, the DP and its plan: :func:`solve`), :mod:`.replay` (a plan
driven through the env by :class:`~hmv_gym.policies.tracker.PlanTracker`), :mod:`.cache` (bound, plan and
replay as ``hmv-gym oracle`` gives them, cached: :func:`oracle`), :mod:`.dual` (a track's rules as prices:
:func:`solve_track`).
"""

from hmv_gym.oracle.cache import cache_dir, cache_key, oracle, plan_from_json
from hmv_gym.oracle.dp import OracleGrid, OracleResult, Prices, Problem, problem, solve, steady_table
from hmv_gym.oracle.dual import solve_track
from hmv_gym.oracle.replay import recorded_drives, replay
from hmv_gym.policies.tracker import PlanTracker

__all__ = [
    "OracleGrid", "OracleResult", "PlanTracker", "Prices", "Problem", "cache_dir", "cache_key", "oracle",
    "plan_from_json", "problem", "recorded_drives", "replay", "solve", "solve_track", "steady_table",
]  # fmt: skip
