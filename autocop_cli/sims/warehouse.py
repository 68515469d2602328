"""The warehouse delivery robot (``warehouse``): an episodic task inspired by Taxi-v3.

The robot fetches a package on an n × n grid and delivers it to the front desk.

## State ``(x, y, available)``: n × n × 2 states (50 by default)

| variable    | values                                                              |
|-------------|---------------------------------------------------------------------|
| `x`         | row, 0 (north) .. n − 1                                             |
| `y`         | column, 0 (west) .. n − 1                                           |
| `available` | true while the robot carries nothing (free for a pickup)            |

The paper's ``[2,3,false]`` is "at (2, 3) carrying a package".

With several package cells (``packages: [[2, 3], [0, 4]]``) the state has a fourth variable,
``package``: the index in ``packages`` of the package drawn for the episode (waiting, then
carried), ``(x, y, available, package)``. Without it the state would not say where the pickup
is, and the task would not be Markov: the same state would reward a pickup in one episode and
punish it in the next.

## Actions (in index order)

| index | name      | effect                                                     |
|-------|-----------|------------------------------------------------------------|
| 0     | `north`   | x − 1                                                      |
| 1     | `south`   | x + 1                                                      |
| 2     | `east`    | y + 1                                                      |
| 3     | `west`    | y − 1                                                      |
| 4     | `pickup`  | take the package, if free and at the package               |
| 5     | `dropoff` | hand the package over, if carrying and at the desk         |

A move into the boundary or into a wall cell leaves the robot in place.

## Rewards

| event                                     | reward |
|-------------------------------------------|--------|
| correct dropoff (at the desk, carrying)   | +20, the episode terminates |
| correct pickup (at the package, free)     | +10    |
| wrong pickup or wrong dropoff             | −10    |
| any other action                          | −1     |

## Episodes

Defaults are the paper's example: a 5 × 5 grid, start (0, 0), package (2, 3), desk (4, 1), no
walls. Several package positions may be given: one is drawn per episode. ``start: random``
draws a free (non-wall) cell per episode. An episode terminates with the delivery and is
truncated after ``max_ticks`` (200) ticks. The goal events are ``pickup`` and ``dropoff`` (a
correct one each), reported in ``info["goal_event"]``.

## Metrics (per tick, since the last ``reset(seed=...)``)

``episodes`` (ended: delivered or truncated), ``deliveries``, ``truncated``, ``pickups``,
``wrong_pickups``, ``wrong_dropoffs``, ``ticks``. They are the simulator's own counts:
``truncated`` counts the episodes its ``max_ticks`` ended, not those a run's ``--max-ticks``
cuts shorter (the run resets the simulator there; such an episode counts as ended without
success, and ``episodes`` of the run's own figures counts it).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Literal

from autocop_cli.errors import AutocopError
from autocop_cli.sims.base import (
    param as _param,
    NO_INFO,
    RandomStream,
    State,
    action_index,
    event_info,
    params_document,
)

ACTIONS = ["north", "south", "east", "west", "pickup", "dropoff"]
N_ACTIONS = len(ACTIONS)
_MOVES = ((-1, 0), (1, 0), (0, 1), (0, -1))
PICKUP_INFO = event_info("pickup")
DROPOFF_INFO = event_info("dropoff")

Cell = tuple[int, int]


@dataclass(frozen=True)
class WarehouseParams:
    size: int = _param(5, "the grid is size × size", "an integer in [2, 100]", lambda v: 2 <= v <= 100)
    start: Cell | Literal["random"] = _param((0, 0), "start cell [x, y], or random (a free cell per episode)", "a cell [x, y] or 'random'")
    packages: tuple[Cell, ...] = _param(((2, 3),), "package cells [[x, y], ...]: one is drawn per episode", "a non-empty list of cells [x, y]", lambda v: len(v) > 0)
    desk: Cell = _param((4, 1), "the front desk cell [x, y]", "a cell [x, y]")
    walls: tuple[Cell, ...] = _param((), "wall cells [[x, y], ...] the robot cannot enter", "a list of cells [x, y]")
    max_ticks: int = _param(200, "ticks after which an episode is truncated", "an integer >= 1", lambda v: v >= 1)
    reward_delivery: float = _param(20.0, "reward of a correct dropoff")
    reward_pickup: float = _param(10.0, "reward of a correct pickup")
    reward_wrong: float = _param(-10.0, "reward of a wrong pickup or dropoff")
    reward_step: float = _param(-1.0, "reward of any other action")

    def check(self) -> tuple[str, str, Any] | None:
        inside = f"cells inside the {self.size} × {self.size} grid"
        for cell in self.walls:
            if not self._inside(cell):
                return "walls", inside, list(cell)
        free = f"{inside}, not on a wall"
        cells = [("desk", self.desk)] + [("packages", c) for c in self.packages]
        if self.start != "random":
            cells.append(("start", self.start))
        for name, cell in cells:
            if not self._inside(cell) or cell in self.walls:
                return name, free, list(cell)
        return None

    def _inside(self, cell: Cell) -> bool:
        return 0 <= cell[0] < self.size and 0 <= cell[1] < self.size


class WarehouseEnv:
    """The delivery robot; ``WarehouseEnv(params)`` or ``sims.make("warehouse", ...)``."""

    Params = WarehouseParams
    spec = "warehouse"
    actions = ACTIONS
    episodic = True
    names_goal = True  # its goals are the pickup and dropoff events (sims.base.names_goal)

    def __init__(self, params: WarehouseParams | None = None) -> None:
        self.params = p = params or WarehouseParams()
        n = p.size
        walls = {x * n + y for x, y in p.walls}
        self._free_cells = [c for c in range(n * n) if c not in walls]
        # _moves[cell][action]: the cell a move leads to (itself at the boundary or a wall).
        self._moves = []
        for cell in range(n * n):
            x, y = divmod(cell, n)
            row = []
            for dx, dy in _MOVES:
                nx, ny = x + dx, y + dy
                inside = 0 <= nx < n and 0 <= ny < n and nx * n + ny not in walls
                row.append(nx * n + ny if inside else cell)
            self._moves.append(row)
        # _states[(cell * 2 + carrying) * k + package]: the state tuple (x, y, available), with
        # the package's index as a fourth value when there are k > 1 package cells.
        self._package_cells = [x * n + y for x, y in p.packages]
        k = self._k = len(self._package_cells)
        self._states = [
            (c // n, c % n, not carrying) + ((package,) if k > 1 else ())
            for c in range(n * n) for carrying in (False, True) for package in range(k)
        ]
        self._desk = p.desk[0] * n + p.desk[1]
        self._max_ticks = p.max_ticks
        self._reward_delivery = p.reward_delivery
        self._reward_pickup = p.reward_pickup
        self._reward_wrong = p.reward_wrong
        self._reward_step = p.reward_step
        self._stream = RandomStream(None)
        self._zero_metrics()
        self._begin(None)

    # ---- the protocol ------------------------------------------------------------------------

    def reset(self, seed: int | None = None, state: State | None = None) -> tuple[State, Mapping]:
        """Start an episode: a package is drawn (when there are several), then the start cell
        (``start: random``). ``state=(x, y, available)`` (``(x, y, available, package)`` with
        several packages) starts there instead, with that package; with ``available`` false the
        robot already carries it. ``reset(seed=S)`` also
        restarts the random stream and the metrics."""
        if seed is not None:
            self._stream = RandomStream(seed)
            self._zero_metrics()
        self._begin(None if state is None else self._check_state(state))
        return self._states[(self._cell * 2 + self._carrying) * self._k + self._drawn], NO_INFO

    def step(self, action: int | str) -> tuple[State, float, bool, bool, Mapping]:
        if action.__class__ is not int or not 0 <= action < N_ACTIONS:  # a name, or an index out of range: refused
            action = action_index(self.actions, action)
        cell = self._cell
        carrying = self._carrying
        terminated = False
        info = NO_INFO
        if action < 4:
            cell = self._moves[cell][action]
            reward = self._reward_step
        elif action == 4:
            if not carrying and cell == self._package:
                carrying = True
                reward = self._reward_pickup
                info = PICKUP_INFO
                self._pickups += 1
            else:
                reward = self._reward_wrong
                self._wrong_pickups += 1
        else:
            if carrying and cell == self._desk:
                carrying = False
                self._package = -1  # delivered
                reward = self._reward_delivery
                terminated = True
                info = DROPOFF_INFO
                self._deliveries += 1
            else:
                reward = self._reward_wrong
                self._wrong_dropoffs += 1
        self._cell = cell
        self._carrying = carrying
        self._ticks += 1
        ticks = self._episode_ticks = self._episode_ticks + 1
        truncated = not terminated and ticks >= self._max_ticks
        if terminated or truncated:
            self._episodes += 1
            self._truncated += truncated
        return self._states[(cell * 2 + carrying) * self._k + self._drawn], reward, terminated, truncated, info

    # The same actions after ``reset(state=S)`` always give the same ticks: only a reset
    # without a state draws (the package, the start cell).
    deterministic = True

    def is_goal(self, state: State) -> bool:
        """No state is a goal in itself: the goals are the pickup and dropoff events."""
        return False

    def goal_event(self, state: State, action: str, next_state: State) -> str | None:
        """``pickup`` or ``dropoff`` for a correct one: the only transitions that change
        ``available`` (free -> carrying, carrying -> free)."""
        if action == "pickup" and state[2] and not next_state[2]:
            return "pickup"
        if action == "dropoff" and not state[2] and next_state[2]:
            return "dropoff"
        return None

    def goal_states(self) -> list[State]:
        return []

    @property
    def metrics(self) -> dict[str, float]:
        return {
            "episodes": self._episodes, "deliveries": self._deliveries, "truncated": self._truncated,
            "pickups": self._pickups, "wrong_pickups": self._wrong_pickups,
            "wrong_dropoffs": self._wrong_dropoffs, "ticks": self._ticks,
        }

    def describe(self) -> dict[str, Any]:
        return {"sim": self.spec, "params": params_document(self.params)}

    # ---- internals ---------------------------------------------------------------------------

    def _zero_metrics(self) -> None:
        self._episodes = self._deliveries = self._truncated = 0
        self._pickups = self._wrong_pickups = self._wrong_dropoffs = self._ticks = 0

    def _begin(self, placed: tuple[int, bool, int] | None) -> None:
        packages = self._package_cells
        self._drawn = self._stream.integers(len(packages)) if len(packages) > 1 else 0
        if placed is not None:
            self._cell, self._carrying, self._drawn = placed
        elif self.params.start == "random":
            self._cell = self._free_cells[self._stream.integers(len(self._free_cells))]
            self._carrying = False
        else:
            self._cell = self.params.start[0] * self.params.size + self.params.start[1]
            self._carrying = False
        self._package = packages[self._drawn]
        self._episode_ticks = 0

    def _check_state(self, state: State) -> tuple[int, bool, int]:
        n, k = self.params.size, self._k
        shape = "(x, y, available)" if k == 1 else f"(x, y, available, package) with package 0..{k - 1}"
        try:
            x, y, available, *rest = state
        except (TypeError, ValueError):
            raise AutocopError(f"warehouse state {state!r}: expected {shape}") from None
        package = rest[0] if len(rest) == 1 and k > 1 else 0 if not rest and k == 1 else -1
        cell = x * n + y if isinstance(x, int) and isinstance(y, int) and 0 <= x < n and 0 <= y < n else -1
        if (not isinstance(available, bool) or cell not in self._free_cells
                or isinstance(package, bool) or package not in range(k)):
            raise AutocopError(
                f"warehouse state {state!r}: expected {shape}, on a free cell of the {n} × {n} grid "
                "and available true or false"
            )
        return cell, not available, package
