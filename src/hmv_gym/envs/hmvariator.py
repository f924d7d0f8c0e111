"""``HMVariator-v0``: a car with the hydro-mechanical differential variator on a drive cycle."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from hmv_gym.envs import contract
from hmv_gym.envs.batch import CycleLike, DriveBatch, require_variator
from hmv_gym.envs.info import REWARD_AT, TERMINATED_AT, info_from_values
from hmv_gym.envs.rules import EpisodeParams

ENV_ID = "HMVariator-v0"


def parse_action(action: Any) -> tuple[float, float, int]:
    """Validate one action of HMVariator-v0 (see :func:`hmv_gym.envs.contract.parse_action`)."""
    return contract.parse_action(action, ENV_ID)


class HMVariatorEnv(gym.Env[np.ndarray, np.ndarray]):
    """Drive a car with a hydro-mechanical differential variator along a drive cycle, on little fuel.

    ## Description

    A 1500 kg car with a 2.0 L gasoline engine and the self-actuated variator
    of Salakhov et al. (planetary stage, gear pump and gear motor on one
    carrier on a freewheel, relief valve 16, shutoff valve 17) follows a
    regulatory speed trace. The agent sets the throttle and valve 17; the
    variator's ratio follows from its own torque balance (under drive torque
    it holds the fixed ratio K, see docs/physics.md), the friction brakes are
    automatic. The physics is `hmv_gym.physics`, SI units throughout.

    ## Action Space

    `Box(-1, 1, (2,), float32)`, each entry mapped linearly onto [0, 1]:

    | Num | Action | -1 | +1 |
    |-----|--------|----|----|
    | 0 | throttle | closed | wide open |
    | 1 | valve 17 command | shut (drive) | fully open (loop interrupted, neutral) |

    Finite values outside the box are clipped and counted in
    `info["clipped_actions"]`. NaN, inf, a wrong shape, a non-numeric dtype
    or a string raise `ValueError` naming the action and the space, and leave
    the env's state untouched. The valve follows its command through a 30 ms
    actuator lag, the engine's load through an 80 ms lag.

    ## Observation Space

    `Box(low, high, (17,), float32)`, each value divided by its scale and clipped:

    | Num | Observation | Unit | Scale | Min | Max |
    |-----|-------------|------|-------|-----|-----|
    | 0 | vehicle speed | m/s | / 40 | 0 | 2 |
    | 1 | trace speed now | m/s | / 40 | 0 | 2 |
    | 2-6 | trace speed in +1, +2, +3, +5, +10 s | m/s | / 40 | 0 | 2 |
    | 7 | engine speed | rad/s | / max engine speed (680.7) | -0.5 | 1.5 |
    | 8 | carrier speed | rad/s | / max engine speed | -0.5 | 1.5 |
    | 9 | output (sun 8) speed | rad/s | x K / max engine speed | -0.5 | 1.5 |
    | 10 | p1, pump delivery pressure | Pa | / relief pressure | -0.1 | 1.5 |
    | 11 | p2, motor inlet pressure | Pa | / relief pressure | -0.1 | 1.5 |
    | 12 | oil temperature | K | (T - ambient) / (limit - ambient) | -1 | 2 |
    | 13 | valve 17 opening | - | 1 = open | 0 | 1 |
    | 14 | last throttle | - | | 0 | 1 |
    | 15 | road grade | - | / 0.35 | -1 | 1 |
    | 16 | fraction of the cycle done | - | time / duration | 0 | 1 |

    ## Rewards

    `reward = fuel + band + stall + oil + overspeed`, each part in
    `info["reward_parts"]`, weights in `EpisodeParams` (`episode_params=`):

    * fuel: `-1` per gram of fuel burnt in the step;
    * band: `-5` per km/h outside the trace band per second, and `-1` per
      second outside at all. The band is the regulations' (UN GTR 15,
      40 CFR 86.115): the trace's lowest and highest speed within +-1 s,
      widened by +-2 km/h. Time behind the trace with the throttle at its
      stop (>= 0.98) is not charged (`excuse_full_throttle`, default true),
      just as the summary and the leaderboard's gate do not count it: the
      reward charges what the benchmark counts;
    * stall: `-200` once, when the engine stalls, and, since a stall ends the
      episode, the band penalty a car standing still would collect over the
      rest of the cycle (so that ending early never pays);
    * oil: `-10` per kelvin above the oil limit (120 °C) per second, and the
      same rest-of-cycle charge when overheating ends the episode;
    * overspeed: `-10` per second with the engine above 6500 rpm.

    Inside the band and within the limits only the fuel term acts, so of two
    policies that both keep to the band the one that burns less fuel earns
    the higher return.

    ## Starting State

    Engine idling at 800 rpm, car at rest, valve 17 open, oil at 60 °C.
    A cycle that starts moving starts with the car at the trace's speed,
    the engine where the held carrier puts it and valve 17 shut. The env is
    deterministic: the seed only seeds `self.np_random` for wrappers.

    ## Episode End

    1. Termination: the cycle's last point is reached. The task is the finite
       cycle, and time is in the observation (entry 16), so the end is a true
       terminal state and a value function must not bootstrap past it.
    2. Termination: the engine stalls (`terminate_on_stall`, default true).
       A stalled engine cannot restart by itself; the state is absorbing.
    3. Termination: the oil exceeds its limit (`terminate_on_overheat`,
       default true).
    4. Truncation: only when a `TimeLimit` wrapper is added by the user
       (`max_episode_steps`); the env itself never truncates.

    On the last step `info["episode_summary"]` holds the fuel (g, L/100 km,
    CO2 g/km), distance, time outside the band (not counting time behind the
    trace at full throttle, as the regulations allow), the SAE J2951 metrics
    (the prescribed speed standing in for the actual one while the car is
    slower than the trace at full throttle, as WLTP computes them), the
    drivability (`rms_jerk_m_s3`, the car's RMS jerk while moving at the
    control rate; `valve_strokes_per_km`, the valve-17 command's travel in
    full strokes per km), relief and valve-17 energy, maximum oil temperature
    and the whole energy book.

    Friction brakes: when the car is faster than the next trace point and the
    throttle is released (`brake_yields_to_throttle`, default true), the
    brake closes the gap in 0.5 s and adds the trace's deceleration beyond
    coasting; while the trace stands still a 3000 N hold brake keeps the car,
    and lets go while the throttle is pressed (`hold_yields_to_throttle`,
    default true: the driver's one foot is on the accelerator, not the brake).

    ## Arguments

    * `cycle`: a name from `hmv_gym.cycles.available()`, a CSV path or a
      `Cycle` (default `"wltc_3b"`);
    * `dt`: control step in seconds (default 0.1);
    * `config`: a YAML path or a nested dict overriding the physical
      parameters (`configs/default.yaml` lists them);
    * `episode_params`: reward weights, brake and episode-end rules
      (`hmv_gym.envs.EpisodeParams` or a dict);
    * `render_mode`: `"rgb_array"` (a dashboard image) or `"human"` (shows
      it with matplotlib, or saves `hmvariator.png` on a headless machine).

    ## Version History

    The id stays `HMVariator-v0` (the id users call); a change of the rules
    is listed here and changes the results hash (`hmv_gym.protocol.versioning`) that
    every PPO run folder and leaderboard row carries, so results under other
    rules are never ranked together.

    * v0 (0.1.0): initial version.
    * v0, `excuse_full_throttle` (0.1.0, after the first leaderboard): time
      behind the trace at full throttle is no longer charged by the band
      penalty (default true), as the summary and the gate already did not
      count it. Rewards of earlier runs are not comparable.
    * v0, the compiled whole-drive path and the record kernels: no change of
      any result (bit-identical).
    * v0 (0.2.0), physics: the engine map has a knock limit and full-load
      enrichment, the gear pump and motor lose their cited 10 % of torque (was
      3 %), oil cooler 23 is sized for it (105 W/K, was 60). Fuel, rewards and
      the results hash all change (passive WLTC 3b 9.66 -> 10.59 L/100 km);
      results under 0.1.0 are not comparable.
    * v0 (0.3.0), `hold_yields_to_throttle`: the hold brake lets go while the
      throttle is pressed (default true; false is the rule before). Under the
      old rule the passive driver, whose feedforward aims at the trace a second
      ahead, pressed the throttle for the second before every launch against the
      held car, and the brakes took the engine's work. Fuel, rewards and the
      results hash change (passive UDDS 11.07 -> 10.98 L/100 km, FTP-75
      11.00 -> 10.88); results under 0.2.0 are not comparable.
    * v0 (0.4.0), physics data: the fuel is EPA's Tier 3 certification gasoline
      (0.74326 kg/L, 41.954 MJ/kg; was 0.745 and 43.0); the default engine map
      comes from the mended generator (friction mep from the A25A-FKS's measured
      motoring torque, full-load enrichment at every speed); overrun fuel cut-off
      follows EPA ALPHA's rule (vehicle above 5 m/s for 2.1 s; was: engine above
      idle + 250 rpm); the results hash covers the engine map's numbers and the
      fuel. The reference car gets EPA's measured A25A-FKS map, its UB80E gearbox,
      590 rpm idle with an integral governor. Passive WLTC 3b 10.58 -> 9.67
      L/100 km; results under 0.3.0 are not comparable.
    * v0 (0.5.0), `brake_yields_to_throttle`: the brake that follows the trace
      down acts only with the throttle released (default true; false is the
      rule before). Under the old rule it also braked under a pressed throttle
      whenever the car was a hair above the trace: the passive driver, riding
      the trace, braked in 4159 of HWFET's 7650 steps with the throttle open
      (908 kJ into the brakes), and any policy told a trace 0.01 km/h lower
      saved 0.5 %, 0.3 km/h lower 3-5 %. The J2951 indices take the prescribed
      speed while the car is slower than the trace at full throttle, and the
      summary carries the drivability. Passive HWFET 7.85 -> 7.67 L/100 km,
      FTP-75 10.14 -> 9.59, US06 12.92 -> 12.01; results under 0.4.0 are not
      comparable.
    """

    metadata = {"render_modes": ["rgb_array", "human"], "render_fps": 10}

    def __init__(
        self,
        cycle: CycleLike = "wltc_3b",
        dt: float = 0.1,
        config: Any = None,
        render_mode: str | None = None,
        episode_params: EpisodeParams | dict[str, Any] | None = None,
    ) -> None:
        """Build the env (see the class docstring for the arguments)."""
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode = {render_mode!r}: expected one of {self.metadata['render_modes']} or None")
        self.render_mode = render_mode
        self._dashboard: Any = None  # render()'s figure, made at the first frame
        self.batch = DriveBatch(1, cycle, dt=dt, config=config, episode=episode_params, keep_info=True)
        require_variator(self.batch, "HMVariator-v0")
        self.action_space = contract.action_space()
        self.observation_space = contract.observation_space()
        self.observation_names = contract.OBS_NAMES  # the observation's fields, in order (contract.OBSERVATION)
        self._bind_rows()
        self._clipped = 0
        self._needs_reset = True
        self._history: list[tuple[float, ...]] = []

    def _bind_rows(self) -> None:
        """This env's rows of the batch's arrays (which the batch never replaces), bound once."""
        self._controls = self.batch.controls
        self._obs_row = self.batch.obs[0]
        self._info_row = self.batch.info[0]

    def __setstate__(self, state: dict[str, Any]) -> None:
        # a copy or an unpickled env: its row views must be views of its own batch's arrays again
        self.__dict__.update(state)
        self._bind_rows()

    @property
    def cycle(self):
        """The cycle of the current episode."""
        return self.batch.cycle_of(0)

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        """Start an episode at the beginning of the cycle; ``options={"cycle": ...}`` switches cycle."""
        if seed is not None and (isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0):
            raise ValueError(f"{ENV_ID}: reset seed = {seed!r}, expected None or an integer >= 0")
        if options is not None:
            if not isinstance(options, dict) or set(options) - {"cycle"}:
                raise ValueError(f"{ENV_ID}: reset options = {options!r}, expected None or {{'cycle': name or path}}")
            if "cycle" in options:
                self.batch.set_cycles(options["cycle"])
        super().reset(seed=seed)
        self.batch.reset()
        self._clipped = 0
        self._needs_reset = False
        self._history.clear()
        if self.render_mode is not None:
            self._record()
        return self.batch.obs[0].copy(), {"cycle": self.cycle.name}

    def step(self, action: Any):
        """Advance 0.1 s (``dt``); see the class docstring."""
        throttle, valve, clipped = contract.parse_action(action, ENV_ID)
        if self._needs_reset:
            raise RuntimeError(f"{ENV_ID}: step() called before reset() or after the episode ended; call reset()")
        self._clipped += clipped
        self._controls[0, 0] = throttle
        self._controls[0, 1] = valve
        b = self.batch
        b.step_all()
        values = self._info_row.tolist()
        terminated = values[TERMINATED_AT] > 0.0
        info = info_from_values(values)
        info["valve_command"] = valve
        info["clipped_actions"] = self._clipped
        if terminated:
            info["episode_summary"] = b.summary(0)
            self._needs_reset = True
        if self.render_mode is not None:
            self._record()
            if self.render_mode == "human":
                self.render()
        return self._obs_row.copy(), values[REWARD_AT], terminated, False, info

    def drive_whole(self, kernel: Any, args: tuple[Any, ...] = ()) -> dict[str, Any]:
        """Reset and drive the whole episode in one compiled call (:meth:`DriveBatch.drive_whole`); its summary.

        Afterwards the env needs a ``reset()`` like after any last step; :func:`hmv_gym.policies.passive.drive`
        drives it with the passive driver.
        """
        self.batch.drive_whole(kernel, args)
        self._needs_reset = True
        self._clipped = 0
        self._history.clear()
        return self.batch.summary(0)

    def _record(self) -> None:
        b = self.batch
        s = b.pt.state[0]
        self._history.append(
            (
                float(b.episodes["t_s"][0]), float(s["w8"]) * b.params.vehicle.speed_per_output_rad_s, b.ref_speed(0),
                float(s["w1"]), float(b.pt.out["engine_torque_nm"][0]), float(s["wc"]), float(s["p1"]),
                float(s["p2"]), float(s["oil_temp_k"]), float(b.episodes["last_throttle"][0]), float(s["valve"]),
            )
        )  # fmt: skip

    def render(self):
        """The dashboard: speed and trace, engine operating points on the BSFC map, carrier, pressures, oil."""
        if self.render_mode is None:
            gym.logger.warn("render() called without a render_mode; pass render_mode='rgb_array' to gym.make")
            return None
        from hmv_gym.envs.render import Dashboard, has_display, no_display_notice, show

        if self.render_mode == "human" and not has_display():
            no_display_notice()  # once; nothing is drawn or written
            return None
        if self._dashboard is None:
            self._dashboard = Dashboard(self.batch.pt.engine_map, self.batch.params, self.cycle)
        image = self._dashboard.frame(np.array(self._history))
        if self.render_mode == "human":
            show(image)
            return None
        return image
