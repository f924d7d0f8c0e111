"""Residual control: the agent's action corrects the passive driver's instead of replacing it.

``throttle = clip(u_passive + throttle_scale * a0, 0, 1)`` and
``valve = clip(v_passive + valve_scale * a1, 0, 1)``, where ``a`` is the
agent's action clipped to the action box and ``u_passive``, ``v_passive``
the passive driver's action mapped onto [0, 1] (``hmv_gym.envs.contract``). With ``a = 0`` the car drives exactly as
the passive baseline; the agent learns only where to depart from it (for
instance opening valve 17 to glide, or pulsing the engine at better load).

Optional guards, part of the agent (the env underneath is unchanged), overrule the sum where
a mistake would end or spoil the episode, from the observation alone:

* ``stall_guard_rpm``: below this engine speed valve 17 opens fully, so
  that the engine is let go before the held carrier pulls it under its stall speed (an agent
  that shuts the valve too early in a steep launch stalls; the passive ramp has no such
  feedback either);
* ``lug_guard_rpm``: below this engine speed valve 17 is at least as open as the passive driver
  opens it: the agent may open it further, never shut it further, so that it cannot lug the engine
  in a launch faster than the stall guard can act (a wide-throttle agent shut the valve at 840 rpm
  and the engine fell to 341 rpm in one 0.1 s step; experiments/wide_throttle.yaml);
* ``lug_guard_held_rpm``: the same, below this *held-carrier* engine speed, ``K w8`` (the
  ``output_speed`` observation: the speed the engine turns at once valve 17 is shut). The engine's
  own speed does not show the danger while the valve slips: a wide-throttle agent shut valve 17
  at 1970 rpm with the car creeping at 0.22 m/s against its brakes and stalled, the engine locked to
  the nearly standing wheels (experiments/wide_lug.yaml, US06's last stop);
* ``held_guard_braking``: the held-carrier guard acts only while the car is faster than the trace
  one control step ahead (interpolated between the trace now and a second ahead in the
  observation), which is when the automatic brake acts. That is the stall the guard is for: with the
  brakes holding or slowing the car, shut valve 17 locks the engine to wheels that cannot gain speed
  (the seed-1 agent of experiments/wide_lug.yaml on US06 at t = 567 s, the trace about to start: car
  at 0.06 m/s, engine at 1966 rpm, valve 17 shut, stalled 0.2 s later; with this guard it finishes the
  cycle). Elsewhere shutting valve 17 early is where the launch saving is: the seed-2 agent of
  experiments/mid_lug.yaml on UDDS (passive 11.07 L/100 km) drives 10.15 without the held guard,
  11.22 with it at 1000 rpm, 10.92 at 400 rpm and 10.83 at 1000 rpm while braking only;
* ``catch_up_kmh``: this far behind the trace's speed now, the throttle goes to its stop, the
  one case the regulations (and the leaderboard's gate) do not count as outside the band;
* ``make_up_kmh`` (with ``make_up_s``): the residual's passive driver aims this much above the trace
  (wherever the trace moves) while the car is behind the trace's distance, in proportion to the distance
  behind over ``make_up_s``, up to ``make_up_kmh``; the residual adds up the distance behind from the
  observations, ``(ref_speed_now - speed) dt`` a step, from each episode's start. The passive driver's
  integral term forgets at every stop (``fresh_integral_at_rest``) and so never makes up distance lost
  before it. Item 21's seed-1 agent (docs/agents.md) drove 0.68 km/h below the smoothed jam's trace on
  average while it moved, inside the band, and ended the 30 min trip 204 m short of its 3.29 km: it burnt
  5 % less fuel than passive and 1.5 % more per km. With ``make_up_kmh`` the agent's zero action drives back
  to the trace's distance, so lagging is a departure the agent has to choose. Tried and rejected (item 22):
  the env's automatic brake closes any lead over the trace, so the raised target drives against the brakes,
  and agents trained with it lagged as before and let the base push back (up to 13.6 % dearer than passive);
* ``crawl_guard_kmh``: while the trace is slower than this and the car is slower than the trace, the
  throttle is at least the passive driver's: the agent may press harder, never lift below it. Item 21's
  agents lifted in slow traffic and lagged inside the band, and so drove fewer km for almost the fuel
  passive burns; on the slow validation cycles they were up to 1.34 % dearer per km than passive, and
  with this guard at 50 km/h (added to them after training, chosen on the validation cycles) every seed
  is below passive on every validation cycle (docs/agents.md, item 24);
* ``ahead_guard_kmh``: this far ahead of the trace's speed now, the throttle is at most the passive driver's
  (0.5.0). The brake that follows the trace down yields to a pressed throttle since 0.5.0, so an agent that
  keeps a throttle residual while the trace slows runs ahead of the band: the 0.3.0 agents fine-tuned for
  6 M steps without this guard were 58-66 s outside (ahead) on ``markov_507/2`` at every checkpoint;
* ``base_launch_opening``, ``base_shut_speed_factor`` (0.5.0): the valve-17 ramp of the driver the agent
  corrects (by default the passive driver's, 0.12 and 1.15). The 0.5.0 agents correct the regulatory rule
  (``hmv_gym.policies.rule_based.VALVE_SCHEDULE``, 0.03 and 1.0): the lug guards keep the valve no more shut
  than the base's below 1000 rpm, which is where that rule's saving is, so over the passive ramp no agent
  could learn it (the first 0.5.0 trainings over the passive ramp were dearer than passive on the fair score);
* ``hold_at_rest``: while the car and the trace stand still, the passive driver's controls pass
  unchanged. Standing, the car is held by the brakes, so throttle with valve 17 open can only race
  the idling engine, and shutting valve 17 can only pull the engine down against the brakes; some
  trainings learnt both (experiments/departure_cost.yaml: the seed-0 agent held 0.17 throttle,
  1220 rpm, at every stop; a seed-2 checkpoint shut the valve in the last second before US06's
  final launch and stalled the engine against the held wheels);
* ``fresh_integral_at_rest`` (on by default, and in the training of the 0.3.0 agents; false gives the
  behaviour the 0.2.0 agents were trained with): while the car and the trace stand still, the
  residual's passive driver forgets its integral term, so the controls ``hold_at_rest`` passes are the
  passive driver's own. Without it that integral keeps what the agent's driving below the trace wound
  into it (up to its limit, +0.3 throttle), and in the second before each launch, when the passive
  driver's feedforward already presses the throttle (under 0.2.0 against the hold brake), the agent's
  car pressed 0.64 where the passive car pressed 0.48 (UDDS; docs/agents.md, item 17).

One optional training cost, ``departure_cost_g_per_s``: the training reward (not the env's, and
not the evaluation) is charged this many grams of fuel per second for a departure from the passive
driver of the residual's full scale, in proportion to its size,
``|throttle - u_passive| / throttle_scale + |valve - v_passive| / valve_scale``, taken after the
clip to [0, 1] and before the guards (a constant price per unit, so small habitual departures pay
as much per unit as large ones). A departure the clip undoes costs nothing (holding valve 17
shut where the passive driver shuts it is free); a departure must pay for itself in fuel.

The env underneath is unchanged: a residual agent is a policy over the same
``HMVariator-v0``, evaluated on the same protocol, and labelled as residual
on the leaderboard.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from hmv_gym.envs import contract
from hmv_gym.envs.contract import SPEED_SCALE_M_S, Obs, action_to_control
from hmv_gym.physics.numerics import jit
from hmv_gym.policies.passive import PassiveDriver, passive_action
from hmv_gym.units import KMH_TO_M_S, RAD_S_TO_RPM

REST_M_S = 0.1
"""Below this speed (m/s), with the trace standing too, the car counts as standing (``hold_at_rest``,
``fresh_integral_at_rest``)."""


GUARDS_DTYPE = np.dtype(
    [("fresh_integral_at_rest", np.bool_), ("throttle_scale", np.float64), ("valve_scale", np.float64),
     ("w_max", np.float64), ("guard_rpm", np.float64), ("lug_rpm", np.float64), ("lug_held_rpm", np.float64),
     ("held_braking", np.bool_), ("dt", np.float64), ("catch_up_m_s", np.float64), ("hold_at_rest", np.bool_),
     ("crawl_m_s", np.float64), ("ahead_m_s", np.float64)]
)  # fmt: skip
"""The compiled combine's view of a :class:`Residual`: its scales and guards in SI units and rpm, the engine's
maximum speed and the control step (``Residual._guards`` fills it)."""


@jit
def _combine(
    obs: np.ndarray, driver_obs: np.ndarray, agent: np.ndarray, integral: np.ndarray, driver: np.ndarray,
    curves: np.ndarray, guards: np.ndarray, throttle: np.ndarray, valve: np.ndarray, departure: np.ndarray,
) -> None:  # fmt: skip
    """:meth:`Residual.combine` for a batch, in one compiled call: writes ``throttle``, ``valve`` and ``departure``.

    ``obs``: the observations (n, OBS_DIM), float64; ``driver_obs``: what the passive driver sees, float32
    (the same observations, or with ``make_up_kmh`` the trace raised); ``agent``: the agent's actions (n, 2),
    clipped to the box; ``integral``: the passive driver's integral term per env, updated; ``driver`` and
    ``curves``: the driver's record and the engine's curves (:class:`~hmv_gym.policies.passive.PassiveDriver`);
    ``guards``: the scales and guards, one :data:`GUARDS_DTYPE` record. Its ``guard_rpm`` = ``lug_rpm`` =
    ``lug_held_rpm`` = -inf and ``catch_up_m_s`` = +inf switch the guards off; ``held_braking``: the
    held-carrier guard only while the car is faster than the trace ``dt`` ahead; ``crawl_m_s`` = -inf
    switches the crawl guard off.
    """
    d = driver[0]
    g = guards[0]
    throttle_scale, valve_scale, w_max, dt = g.throttle_scale, g.valve_scale, g.w_max, g.dt
    guard_rpm, lug_rpm, lug_held_rpm, catch_up_m_s, crawl_m_s = g.guard_rpm, g.lug_rpm, g.lug_held_rpm, \
        g.catch_up_m_s, g.crawl_m_s  # fmt: skip
    fresh_integral_at_rest, held_braking, hold_at_rest = g.fresh_integral_at_rest, g.held_braking, g.hold_at_rest
    for i in range(obs.shape[0]):
        # standing with the trace (REST_M_S)
        rest = obs[i, Obs.speed] * SPEED_SCALE_M_S < REST_M_S and obs[i, Obs.ref_speed_now] <= 0.0
        if fresh_integral_at_rest and rest:
            integral[i] = 0.0
        a0, a1, integral[i] = passive_action(driver_obs[i], integral[i], d, curves, d.overall_ratio, 0.0)
        u = action_to_control(np.float64(a0))[0]
        v = action_to_control(np.float64(a1))[0]
        throttle[i] = min(max(u + throttle_scale * agent[i, 0], 0.0), 1.0)
        valve[i] = min(max(v + valve_scale * agent[i, 1], 0.0), 1.0)
        if hold_at_rest and rest:
            throttle[i] = u
            valve[i] = v
        departure[i] = abs(throttle[i] - u) / throttle_scale + abs(valve[i] - v) / valve_scale
        rpm = obs[i, Obs.engine_speed] * w_max * RAD_S_TO_RPM
        held_rpm = obs[i, Obs.output_speed] * w_max * RAD_S_TO_RPM  # K w8: the engine with valve 17 shut
        held = held_rpm < lug_held_rpm
        if held and held_braking:  # only while faster than the trace a step ahead: the automatic brake acts
            now = obs[i, Obs.ref_speed_now]
            held = obs[i, Obs.speed] > now + dt * (obs[i, Obs.ref_speed_plus_1s] - now)
        if rpm < lug_rpm or held:
            valve[i] = max(valve[i], v)
        if rpm < guard_rpm:
            valve[i] = 1.0
        if obs[i, Obs.ref_speed_now] * SPEED_SCALE_M_S < crawl_m_s and obs[i, Obs.speed] < obs[i, Obs.ref_speed_now]:
            throttle[i] = max(throttle[i], u)
        if obs[i, Obs.ref_speed_now] * SPEED_SCALE_M_S - obs[i, Obs.speed] * SPEED_SCALE_M_S > catch_up_m_s:
            throttle[i] = 1.0
        if obs[i, Obs.speed] * SPEED_SCALE_M_S - obs[i, Obs.ref_speed_now] * SPEED_SCALE_M_S > g.ahead_m_s:
            throttle[i] = min(throttle[i], u)


@dataclass
class Residual:
    """Scales of the agent's correction to the passive driver's throttle and valve-17 command."""

    throttle_scale: float = 0.5
    valve_scale: float = 1.0
    stall_guard_rpm: float | None = None
    lug_guard_rpm: float | None = None
    lug_guard_held_rpm: float | None = None
    held_guard_braking: bool = False
    catch_up_kmh: float | None = None
    departure_cost_g_per_s: float = 0.0
    hold_at_rest: bool = False
    fresh_integral_at_rest: bool = True
    make_up_kmh: float | None = None
    make_up_s: float = 10.0
    crawl_guard_kmh: float | None = None
    ahead_guard_kmh: float | None = None
    base_launch_opening: float = 0.12  # the base driver's valve-17 ramp (PassiveDriver's defaults: the passive driver)
    base_shut_speed_factor: float = 1.15

    def __post_init__(self) -> None:
        """Validate the scales and the guards."""
        for name in ("throttle_scale", "valve_scale"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0.0 < value <= 1.0:
                raise ValueError(f"residual.{name} = {value!r}: expected a number in (0, 1]")
        for name, lo, hi in (("stall_guard_rpm", 100.0, 2000.0), ("lug_guard_rpm", 100.0, 3000.0),
                             ("lug_guard_held_rpm", 100.0, 3000.0), ("catch_up_kmh", 0.5, 20.0),
                             ("make_up_kmh", 0.1, 2.0), ("crawl_guard_kmh", 5.0, 200.0),
                             ("ahead_guard_kmh", 0.2, 5.0)):  # fmt: skip
            value = getattr(self, name)
            if value is not None and (
                isinstance(value, bool) or not isinstance(value, (int, float)) or not lo <= value <= hi
            ):
                raise ValueError(f"residual.{name} = {value!r}: expected null or a number in [{lo:g}, {hi:g}]")
        for name, lo, hi in (("base_launch_opening", 0.0, 1.0), ("base_shut_speed_factor", 0.5, 3.0)):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not lo <= value <= hi:
                raise ValueError(f"residual.{name} = {value!r}: expected a number in [{lo:g}, {hi:g}]")
        for name in ("hold_at_rest", "held_guard_braking", "fresh_integral_at_rest"):
            if not isinstance(getattr(self, name), bool):
                raise ValueError(f"residual.{name} = {getattr(self, name)!r}: expected true or false")
        if self.held_guard_braking and self.lug_guard_held_rpm is None:
            raise ValueError("residual.held_guard_braking = true: expected a lug_guard_held_rpm for it to act on")
        t = self.make_up_s
        if isinstance(t, bool) or not isinstance(t, (int, float)) or not 1.0 <= t <= 600.0:
            raise ValueError(f"residual.make_up_s = {t!r}: expected seconds in [1, 600]")
        c = self.departure_cost_g_per_s
        if isinstance(c, bool) or not isinstance(c, (int, float)) or not 0.0 <= c <= 10.0:
            raise ValueError(f"residual.departure_cost_g_per_s = {c!r}: expected grams per second in [0, 10]")
        self._driver: PassiveDriver | None = None
        self._driver_record = np.zeros(0)  # the passive driver's compiled record and the engine's curves (bind)
        self._curves = np.zeros((0, 0))
        self._integral = np.zeros(0)  # per env, the passive driver's integral term (empty: all zero)
        self.departure = np.zeros(0)  # the last combine()'s departure per env (see the module docstring)
        self._w_max = 0.0
        self._dt = 0.1
        self.behind_m = np.zeros(0)  # per env, the distance behind the trace so far (``make_up_kmh``)
        self._guard_values: tuple[Any, ...] = ()  # what _guard_record was built from
        self._guard_record = np.zeros(1, dtype=GUARDS_DTYPE)

    def bind(self, batch: Any) -> Residual:
        """Attach a passive driver matched to ``batch`` (a DriveBatch); returns self."""
        self._driver = PassiveDriver(params=batch.params, dt=batch.dt, engine_map=batch.pt.engine_map,
                                     launch_opening=self.base_launch_opening,
                                     shut_speed_factor=self.base_shut_speed_factor)  # fmt: skip
        self._driver_record = self._driver.kernel()
        self._curves = batch.pt.engine_map.tables()[0]
        self._w_max = batch.params.engine.max_speed_rad_s
        self._dt = float(batch.dt)
        return self

    def reset(self, mask: np.ndarray | None = None) -> None:
        """Reset the passive driver's integral term, and the distance behind, for the envs in ``mask``."""
        assert self._driver is not None, "Residual.bind() first"
        if mask is None:
            self._integral = np.zeros(0)
            self.behind_m = np.zeros(0)
            return
        chosen = np.asarray(mask, dtype=bool)
        if self._integral.size:
            self._integral[chosen] = 0.0
        if self.behind_m.size:
            self.behind_m[chosen] = 0.0

    def _driver_obs(self, obs: np.ndarray) -> np.ndarray:
        """What the residual's passive driver sees, float32: ``obs``, or with ``make_up_kmh`` the trace raised."""
        if self.make_up_kmh is None:
            return np.ascontiguousarray(obs, dtype=np.float32).reshape(-1, contract.OBS_DIM)
        o = np.asarray(obs, dtype=np.float64).reshape(-1, contract.OBS_DIM)
        if self.behind_m.shape != (o.shape[0],):
            self.behind_m = np.zeros(o.shape[0])
        self.behind_m += (o[:, Obs.ref_speed_now] - o[:, Obs.speed]) * SPEED_SCALE_M_S * self._dt
        raise_m_s = np.clip(self.behind_m / self.make_up_s, 0.0, self.make_up_kmh * KMH_TO_M_S)
        refs = o[:, Obs.ref_speed_now : Obs.ref_speed_plus_10s + 1]
        seen = o.copy()
        seen[:, Obs.ref_speed_now : Obs.ref_speed_plus_10s + 1] = np.where(
            refs > 0.0, refs + (raise_m_s / SPEED_SCALE_M_S)[:, None], refs
        )
        return seen.astype(np.float32)

    def combine(self, obs: np.ndarray, agent_action: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The controls ``(throttle, valve)`` (each shape (n,), in [0, 1]) from the observations and the agent's action.

        ``agent_action`` (n, 2) is the agent's action already clipped to the action box.
        """
        assert self._driver is not None, "Residual.bind() first"
        o = np.ascontiguousarray(obs, dtype=np.float64).reshape(-1, contract.OBS_DIM)
        n = o.shape[0]
        if self._integral.shape != (n,):
            self._integral = np.zeros(n)
        a = np.ascontiguousarray(agent_action, dtype=np.float64).reshape(-1, contract.ACTION_DIM)
        throttle = np.empty(n)
        valve = np.empty(n)
        self.departure = np.empty(n)
        _combine(o, self._driver_obs(obs), a, self._integral, self._driver_record, self._curves, self._guards(),
                 throttle, valve, self.departure)  # fmt: skip
        return throttle, valve

    def _guards(self) -> np.ndarray:
        """The scales and guards as they are now: one :data:`GUARDS_DTYPE` record (rebuilt when one changed)."""
        values = (
            self.fresh_integral_at_rest,
            float(self.throttle_scale),
            float(self.valve_scale),
            self._w_max,
            -math.inf if self.stall_guard_rpm is None else float(self.stall_guard_rpm),
            -math.inf if self.lug_guard_rpm is None else float(self.lug_guard_rpm),
            -math.inf if self.lug_guard_held_rpm is None else float(self.lug_guard_held_rpm),
            self.held_guard_braking,
            self._dt,
            math.inf if self.catch_up_kmh is None else self.catch_up_kmh * KMH_TO_M_S,
            self.hold_at_rest,
            -math.inf if self.crawl_guard_kmh is None else self.crawl_guard_kmh * KMH_TO_M_S,
            math.inf if self.ahead_guard_kmh is None else self.ahead_guard_kmh * KMH_TO_M_S,
        )
        if values != self._guard_values:
            self._guard_record = np.array([values], dtype=GUARDS_DTYPE)
            self._guard_values = values
        return self._guard_record


def check_residual_keys(keys: Any, where: str) -> None:
    """A one-line error (``where``: who is asking) if ``keys`` holds a name that is not a :class:`Residual` field."""
    unknown = set(keys) - {f.name for f in dataclasses.fields(Residual)}
    if unknown:
        raise ValueError(f"{where}: residual has unknown key(s) {sorted(unknown)}")
