"""The driving assistant (``driving``): a car on a two-lane highway, a continuing task.

The agent keeps the speed limit in the right lane and overtakes the slow vehicles it meets.

## State ``(speed, lane, proximity)``: 9 × 2 × 4 = 72 states

| variable    | values                                                                  |
|-------------|-------------------------------------------------------------------------|
| `speed`     | km/h, 0, 10, ..., 80                                                    |
| `lane`      | 0 = right (the driving lane), 1 = left                                  |
| `proximity` | ticks until the car reaches the vehicle ahead at its current speed:     |
|             | ceil(gap / closing), 1..3; 4 = no vehicle, not closing, or 4+ ticks away |

The vehicle counts whichever lane the car is in, so that "still alongside" and "overtaken" are
different states.

## Actions (in index order)

| index | name          | effect              |
|-------|---------------|---------------------|
| 0     | `straight`    | nothing             |
| 1     | `slow_down`   | speed − 10, floor 0 |
| 2     | `speed_up`    | speed + 10, cap 80  |
| 3     | `steer_left`  | lane := 1           |
| 4     | `steer_right` | lane := 0           |

## One tick

1. The action changes the speed or the lane.
2. A vehicle ahead (at most one, always in lane 0, at ``vehicle_speed`` 30 km/h) comes
   10 × (speed − 30) metres closer. At a gap ≤ 0 the car has reached it: in lane 0 that is a
   crash (speed := 0, the vehicle is removed); in lane 1 the vehicle is overtaken (left behind).
   A vehicle more than ``vehicle_range`` (1000 m) ahead is out of range and removed.
3. When the road is empty and at least ``spawn_cooldown`` (3) ticks have passed since the last
   vehicle was removed (crash, overtake or out of range), a vehicle appears with probability
   ``spawn_probability`` (0.1) at ``spawn_gap`` (500 m) ahead. One random number is drawn every
   tick, used or not, so that two policies run on the same seed meet the same traffic tick for
   tick.

## Reward (the first rule that applies, on the state after the tick; L = ``speed_limit``)

| rule           | reward |
|----------------|--------|
| crash          | −8     |
| speed > L      | −6     |
| speed < L      | −6     |
| lane 1         | −5     |
| proximity 4    | +8     |
| otherwise      | 0      |

Goal state: ``(L, 0, 4)``, the only state with a positive reward. The task never terminates.

## Metrics (per tick, since the last ``reset(seed=...)``)

``crashes``, ``wrong_lane`` (ticks in lane 1), ``over_limit``, ``too_slow`` (ticks above/below
the limit in force), ``vehicles`` (appeared), ``overtaken``, ``distance`` (metres: 10 × speed a
tick), ``ticks``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from autocop_cli.errors import AutocopError
from autocop_cli.sims.base import (
    param as _param,
    NO_INFO,
    RandomStream,
    ReducedValue,
    ScheduledChanges,
    State,
    action_index,
    load_params,
    params_document,
    reduce_random,
)

SPEEDS = tuple(range(0, 90, 10))
ACTIONS = ["straight", "slow_down", "speed_up", "steer_left", "steer_right"]
N_ACTIONS = len(ACTIONS)
NO_VEHICLE = 4


def _speed_value(value: int) -> bool:
    return value in SPEEDS


@dataclass(frozen=True)
class DrivingParams:
    speed_limit: int = _param(60, "the speed limit L (km/h): the goal is (L, 0, 4)", "a multiple of 10 in [10, 80]", lambda v: v in SPEEDS and v > 0)
    traffic: bool = _param(True, "whether new vehicles appear")
    spawn_probability: float = _param(0.1, "chance a tick that a vehicle appears on an empty road", "a probability in [0, 1]", lambda v: 0.0 <= v <= 1.0)
    spawn_gap: int = _param(500, "metres ahead where a vehicle appears", "an integer > 0 (metres)", lambda v: v > 0)
    spawn_cooldown: int = _param(3, "ticks of empty road after a vehicle is removed before the next may appear", "an integer >= 0", lambda v: v >= 0)
    vehicle_speed: int = _param(30, "speed of the vehicles met (km/h)", "an integer in [0, 80]", lambda v: 0 <= v <= 80)
    vehicle_range: int = _param(1000, "a vehicle farther ahead than this (metres) is out of range", "an integer > 0 (metres)", lambda v: v > 0)
    start_speed: int = _param(0, "speed at reset (km/h)", "a multiple of 10 in [0, 80]", _speed_value)
    start_lane: int = _param(0, "lane at reset", "0 or 1", lambda v: v in (0, 1))
    reward_crash: float = _param(-8.0, "reward of a crash")
    reward_over_limit: float = _param(-6.0, "reward of a tick above the limit")
    reward_too_slow: float = _param(-6.0, "reward of a tick below the limit")
    reward_wrong_lane: float = _param(-5.0, "reward of a tick in lane 1")
    reward_clear: float = _param(8.0, "reward of a tick at the limit, in lane 0, with no vehicle close")

    def check(self) -> tuple[str, str, Any] | None:
        if self.vehicle_range < self.spawn_gap:
            return "vehicle_range", f"at least spawn_gap ({self.spawn_gap})", self.vehicle_range
        return None


# Per parameters, the reward of each state in index order.
_REWARDS: dict[DrivingParams, tuple[float, ...]] = {}


def _state_index(speed: int, lane: int, proximity: int) -> int:
    return (speed // 10) * 8 + lane * 4 + proximity - 1


class DrivingEnv:
    """The driving assistant; ``DrivingEnv(params)`` or ``sims.make("driving", ...)``."""

    Params = DrivingParams
    spec = "driving"
    actions = ACTIONS
    episodic = False

    def __init__(self, params: DrivingParams | None = None) -> None:
        self.params = self.initial_params = params or DrivingParams()
        self.schedule = ScheduledChanges()
        self._states = [(s, lane, p) for s in SPEEDS for lane in (0, 1) for p in (1, 2, 3, 4)]
        self._configure(self.initial_params)
        self._random = RandomStream(None).random
        self._zero_metrics()
        self._tick = 0
        self._place(self.params.start_speed, self.params.start_lane, NO_VEHICLE)

    # ---- the protocol ------------------------------------------------------------------------

    def reset(self, seed: int | None = None, state: State | None = None) -> tuple[State, Mapping]:
        """Start again: at ``start_speed`` in ``start_lane`` on an empty road, or in ``state``.

        ``reset(seed=S)`` also restarts the random stream, the metrics, the tick count, the
        original parameters and the scheduled changes. A new vehicle may appear after the first
        tick (the cooldown counts as passed).

        ``state=(speed, lane, proximity)`` with proximity 1..3 puts a vehicle ahead at the gap a
        vehicle that appeared at ``spawn_gap`` has after approaching at this speed for whole
        ticks (the gap the simulator itself produces: at 60 km/h, 500 m for proximity 2 and 200
        m for proximity 1); if no such gap gives that proximity, the largest one that does
        (proximity × closing). Proximity 4 means an empty road. A proximity below 4 needs a speed
        above the vehicles' speed.
        """
        if seed is not None:
            self._random = RandomStream(seed).random
            self.schedule.rearm()
            self._configure(self.initial_params)
            self._zero_metrics()
            self._tick = 0
        if state is None:
            self._place(self.params.start_speed, self.params.start_lane, NO_VEHICLE)
        else:
            self._place(*self._check_state(state))
        return self._states[_state_index(self._speed, self._lane, self._proximity())], NO_INFO

    def step(self, action: int | str) -> tuple[State, float, bool, bool, Mapping]:
        if action.__class__ is not int or not 0 <= action < N_ACTIONS:  # a name, or an index out of range: refused
            action = action_index(self.actions, action)
        tick = self._tick
        if tick == self.schedule.next_tick:
            self._apply(self.schedule.due(tick))
        self._tick = tick + 1
        speed = self._speed
        lane = self._lane
        if action == 2:
            if speed < 80:
                speed += 10
        elif action == 1:
            if speed:
                speed -= 10
        elif action == 3:
            lane = 1
        elif action == 4:
            lane = 0
        gap = self._gap
        chance = self._random()
        crashed = False
        if gap is None:
            self._idle += 1
        else:
            gap -= (speed - self._vehicle_speed) * 10
            if gap <= 0:
                if lane:
                    self._overtaken += 1
                else:
                    crashed = True
                    speed = 0
                    self._crashes += 1
                gap = None
                self._idle = 0
            elif gap > self._range:
                gap = None
                self._idle = 0
        if gap is None and chance < self._spawn_probability and self._idle >= self._cooldown:
            gap = self._spawn_gap
            self._vehicles += 1
        proximity = 4
        if gap is not None:
            closing = (speed - self._vehicle_speed) * 10
            if closing > 0:
                proximity = -(-gap // closing)
                if proximity > 4:
                    proximity = 4
        self._speed = speed
        self._lane = lane
        self._gap = gap
        index = (speed // 10) * 8 + lane * 4 + proximity - 1
        self._visits[index] += 1
        return (
            self._states[index],
            self._reward_crash if crashed else self._rewards[index],
            False,
            False,
            NO_INFO,
        )

    def __getstate__(self) -> dict[str, Any]:
        """Pickled (and copied by ``copy.deepcopy``) where its random stream stands: pickle
        refuses the stream's ``random`` (a generator's method), so it travels as its parts."""
        return {**self.__dict__, "_random": ReducedValue(reduce_random(self._random))}

    @property
    def deterministic(self) -> bool:
        """Whether the same actions after ``reset(state=S)`` always give the same ticks: when no
        vehicle can appear (the tick's random number then changes nothing), and no scheduled
        change may make one appear."""
        return self._spawn_probability <= 0.0 and not self.schedule.changes

    def is_goal(self, state: State) -> bool:
        return state == self._goal

    def goal_event(self, state: State, action: str, next_state: State) -> str | None:
        """The driving goal is a state, ``(L, 0, 4)``; no event."""
        return None

    def goal_states(self) -> list[State]:
        """``[(L, 0, 4)]`` for the speed limit in force now."""
        return [self._goal]

    @property
    def metrics(self) -> dict[str, float]:
        metrics = dict(self._folded)
        for name, value in self._from_visits().items():
            metrics[name] += value
        metrics["crashes"] = self._crashes
        metrics["vehicles"] = self._vehicles
        metrics["overtaken"] = self._overtaken
        return metrics

    def metric(self, name: str) -> float:
        """``metrics[name]``; the counters without working out the metrics of the visits (the
        control loop reads ``crashes`` before and after every adaptation)."""
        if name == "crashes":
            return self._crashes
        if name == "vehicles":
            return self._vehicles
        if name == "overtaken":
            return self._overtaken
        return self.metrics[name]

    def describe(self) -> dict[str, Any]:
        document: dict[str, Any] = {"sim": self.spec, "params": params_document(self.initial_params)}
        if self.schedule.changes:
            document["schedule"] = self.schedule.document()
        return document

    def schedule_change(self, tick: int, param: str, value: Any) -> None:
        """Change parameter ``param`` to ``value`` before tick ``tick`` (counted from the seeded
        reset), e.g. ``schedule_change(4000, "speed_limit", 80)``: from then on the goal is
        ``(80, 0, 4)`` and the rewards follow the new limit."""
        load_params(DrivingParams, {param: value}, base=self.params)  # reject a bad change now
        self.schedule.add(tick, param, value)

    # ---- internals ---------------------------------------------------------------------------

    def _configure(self, params: DrivingParams) -> None:
        self.params = params
        limit = params.speed_limit
        self._goal = (limit, 0, 4)
        self._spawn_probability = params.spawn_probability if params.traffic else -1.0
        self._spawn_gap = params.spawn_gap
        self._cooldown = params.spawn_cooldown
        self._vehicle_speed = params.vehicle_speed
        self._range = params.vehicle_range
        self._reward_crash = params.reward_crash
        rewards = _REWARDS.get(params)
        if rewards is None:  # a seeded reset reconfigures: thousands of them in learning's gate
            rewards = _REWARDS[params] = tuple(self._reward(state) for state in self._states)
        self._rewards = rewards

    def _reward(self, state: State) -> float:
        speed, lane, proximity = state
        p = self.params
        if speed > p.speed_limit:
            return p.reward_over_limit
        if speed < p.speed_limit:
            return p.reward_too_slow
        if lane == 1:
            return p.reward_wrong_lane
        return p.reward_clear if proximity == NO_VEHICLE else 0.0

    def _apply(self, changes: dict[str, Any]) -> None:
        # Ticks already run are counted against the limit that was in force then.
        self._fold_metrics()
        self._configure(load_params(DrivingParams, changes, base=self.params))

    def _zero_metrics(self) -> None:
        self._visits = [0] * len(self._states)
        self._folded = {"crashes": 0, "wrong_lane": 0, "over_limit": 0, "too_slow": 0,
                        "vehicles": 0, "overtaken": 0, "distance": 0, "ticks": 0}
        self._crashes = self._vehicles = self._overtaken = 0

    def _fold_metrics(self) -> None:
        for name, value in self._from_visits().items():
            self._folded[name] += value
        self._visits = [0] * len(self._states)

    def _from_visits(self) -> dict[str, int]:
        """The state-based metrics of the ticks since the last fold, from the visit counts."""
        limit = self.params.speed_limit
        totals = {"wrong_lane": 0, "over_limit": 0, "too_slow": 0, "distance": 0, "ticks": 0}
        for (speed, lane, _), count in zip(self._states, self._visits):
            if count:
                totals["ticks"] += count
                totals["distance"] += 10 * speed * count
                totals["wrong_lane"] += count if lane == 1 else 0
                totals["over_limit"] += count if speed > limit else 0
                totals["too_slow"] += count if speed < limit else 0
        return totals

    def _check_state(self, state: State) -> tuple[int, int, int]:
        try:
            speed, lane, proximity = state
        except (TypeError, ValueError):
            raise AutocopError(f"driving state {state!r}: expected (speed, lane, proximity)") from None
        if not (isinstance(speed, int) and speed in SPEEDS and lane in (0, 1) and proximity in (1, 2, 3, 4)) \
                or isinstance(lane, bool) or isinstance(proximity, bool) or isinstance(speed, bool):
            raise AutocopError(
                f"driving state {state!r}: expected speed in 0, 10, ..., 80, lane 0 or 1, proximity 1..4"
            )
        if proximity < NO_VEHICLE and speed <= self._vehicle_speed:
            raise AutocopError(
                f"driving state {state!r}: a vehicle {proximity} tick(s) ahead needs a speed above "
                f"the vehicles' {self._vehicle_speed} km/h"
            )
        return speed, lane, proximity

    def _place(self, speed: int, lane: int, proximity: int) -> None:
        self._speed = speed
        self._lane = lane
        self._idle = self._cooldown
        if proximity == NO_VEHICLE:
            self._gap = None
            return
        closing = (speed - self._vehicle_speed) * 10
        approach_ticks = max(0, -(-(self._spawn_gap - proximity * closing) // closing))
        gap = self._spawn_gap - approach_ticks * closing
        self._gap = gap if gap > (proximity - 1) * closing else proximity * closing

    def _proximity(self) -> int:
        if self._gap is None:
            return NO_VEHICLE
        closing = (self._speed - self._vehicle_speed) * 10
        if closing <= 0:
            return NO_VEHICLE
        return min(NO_VEHICLE, -(-self._gap // closing))
