"""Tabular Q-learning over atomic actions: the agent whose run is the trace, and the baseline.

Q(s, a) <- Q(s, a) + alpha [r + gamma max_a' Q(s', a') - Q(s, a)] (no bootstrap when the episode
terminated), epsilon-greedy: with probability epsilon a uniformly random action, otherwise the
greedy one, ties broken at random. Every random number comes from one seeded ``RandomStream``,
so a run is reproducible from its seed. Unvisited states have Q = 0 for every action.

The Q-table file (``autocop/qtable@1``, docs/ARCHITECTURE.md) holds atomic values per state and,
once ``learn`` has run, option values too.
"""

from __future__ import annotations

import math
import os
from bisect import bisect_left, insort
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from heapq import heapify, heappop, heappush, heapreplace
from itertools import chain
from typing import Any

import msgspec

from autocop_cli.errors import AutocopError
from autocop_cli.fileio import FileHead, atomic_write_text, load_document
from autocop_cli.naming import text_problem
from autocop_cli.sims.base import RandomStream, State
from autocop_cli.states import check_file_kinds

__all__ = [
    "AtomicAgent", "QParams", "QTable", "RandomStream", "TrainResult", "ValueRow", "agent_stream",
    "hyperparams_for", "load_qtable", "save_qtable", "selection_margin", "state_sort_key",
    "train_atomic",
]

QTABLE_SCHEMA = "autocop/qtable@1"


@dataclass(frozen=True)
class QParams:
    """Learning parameters (the paper's defaults)."""

    alpha: float = 0.1
    gamma: float = 0.6
    epsilon: float = 0.2  # while exploring (training; the recorded run)
    epsilon_exploit: float = 0.001  # while exploiting (evaluation, the deployed policy)

    def __post_init__(self) -> None:
        for name, low_open in (("alpha", True), ("gamma", False), ("epsilon", False), ("epsilon_exploit", False)):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not (
                (0.0 < value <= 1.0) if low_open else (0.0 <= value <= 1.0)
            ):
                interval = "(0, 1]" if low_open else "[0, 1]"
                raise AutocopError(f"learning parameter '{name}': expected a number in {interval}, got {value!r}")


def hyperparams_for(
    spec: str,
    *,
    user_file: str | os.PathLike[str] | None = None,
    recorded: Mapping[str, Any] | None = None,
    **flags: float | None,
) -> QParams:
    """The hyperparameters in force for the simulator ``spec``: each from the command line
    (``flags``: alpha, gamma, epsilon, epsilon_exploit; None when not given), else the user's
    ``--hyperparams`` file, else ``recorded`` (what the trace was recorded with), else the bundled
    catalog (``sims/catalog.yaml``), else ``QParams``' defaults."""
    from autocop_cli.sims import catalog

    return QParams(**catalog.hyperparams(spec, user_file=user_file, recorded=recorded, flags=flags))


def check_seed(seed: object, name: str = "seed") -> None:
    """Refuse a seed numpy's generators would refuse with a bare ValueError (or take a bool as)."""
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise AutocopError(f"{name}: expected an integer >= 0, got {seed!r}")


def agent_stream(seed: int | None) -> RandomStream:
    """The agent's random stream for a run seeded ``seed`` (independent of the simulator's,
    which is seeded with ``seed`` itself)."""
    return RandomStream(None if seed is None else (seed, 1))


def state_sort_key(state: Sequence[Any]) -> tuple:
    """A total order on states whose values mix booleans, integers and strings."""
    return tuple((0, int(v), "") if isinstance(v, bool) else (1, v, "") if isinstance(v, int) else (2, 0, str(v)) for v in state)


@dataclass
class QTable:
    """Q-values: ``atomic[state]`` is a list, one value per action (in ``actions`` order);
    ``options[state]`` maps an option's action sequence to its value (written by ``learn``)."""

    actions: list[str]
    atomic: dict[State, list[float]] = field(default_factory=dict)
    options: dict[State, dict[tuple[str, ...], float]] = field(default_factory=dict)
    sim: dict[str, Any] | None = None
    provenance: dict[str, Any] = field(default_factory=dict)

    def row(self, state: State) -> list[float]:
        """The atomic values of ``state`` (zeros for a state not seen yet, then kept)."""
        values = self.atomic.get(state)
        if values is None:
            values = self.atomic[state] = [0.0] * len(self.actions)
        return values


# in agent, not learning: the runtime's interruption check needs it without the learner
def selection_margin(qtable: QTable, tolerance: float) -> float:
    """How far below the best atomic value an option may be and still count as as good:
    ``tolerance`` times the largest absolute atomic value in the table."""
    # one pass of max and one of min over every value in a list (C loops): the online loop
    # asks every batch
    values = list(chain.from_iterable(qtable.atomic.values()))
    largest = max(max(values), -min(values)) if values else 0.0
    return tolerance * abs(largest)


class ValueRow:
    """One state's values (``values``: its atomic actions, then its options) with their maximum
    (``best``) and the columns that hold it (``tied``, ascending), kept exact under any sequence
    of updates without scanning the row: a greedy choice and the bootstrap ``max_b Q(s′, b)``
    cost the same with 5 values or 5,000.

    The other columns sit in a max-heap (``heap``) that is lazy both ways: an entry only bounds
    values from above. A column's entry is ``(−value, column)``; a group's, ``(−bound, GROUP,
    columns)``, bounds every column of a ``move_all`` that rose (one entry for the lot: the
    learner moves hundreds of a state's options towards one target at once). A value that falls
    (the common case where rewards are costs) leaves its entry as it is; one that rises pushes a
    new entry, or raises its group's bound. When the last tied column falls, the top entries are
    popped until one matches its column's value (each one that is too high is pushed again with
    the value it has; a group, as one entry per column): that is the new maximum, and every
    column holding it joins ``tied``. Each update pushes at most one entry and the heap is
    rebuilt when it holds twice as many entries as the row has values, so an update costs
    O(log n) comparisons in C (``heapq``; the lower bound of a max under arbitrary decreases)
    and O(1) Python steps, amortised (a group's expansion is paid for by the updates that made
    it, one entry each).

    A tie among the greedy values is broken by ``greedy(draw)``: the ``draw(k)``-th of the ``k``
    tied columns in column order (no draw when one column holds the maximum)."""

    __slots__ = ("values", "best", "tied", "heap")

    GROUP = -1  # the second item of a group's heap entry: below every column, so never confused

    def __init__(self, values: list[float]) -> None:
        self.values = values  # updated in place: a caller may hold the list
        self._rebuild()

    def _rebuild(self) -> None:
        values = self.values
        best = self.best = max(values)
        self.tied = [column for column, value in enumerate(values) if value == best]
        self.heap = [(-value, column) for column, value in enumerate(values) if value != best]
        heapify(self.heap)

    def greedy(self, draw: Callable[[int], int]) -> int:
        """A column holding the maximum; ``draw(k)`` in [0, k) picks one of ``k`` tied columns."""
        tied = self.tied
        return tied[draw(len(tied))] if len(tied) > 1 else tied[0]

    def move_towards(self, column: int, target: float, rate: float) -> None:
        """``values[column] += rate × (target − values[column])``, the maximum kept."""
        values = self.values
        old = values[column]
        new = values[column] = old + rate * (target - old)
        best = self.best
        if new < best and old < best:  # below the maximum before and after: the common case
            if new > old:
                self._push((-new, column))
        else:
            self._moved_at_the_top(column, old, new)

    def move_all(self, columns: Sequence[int], target: float, rate: float) -> None:
        """``move_towards(column, target, rate)`` for each of ``columns`` in turn (the same
        values, the same maximum), the columns that rise below the maximum bounded by one
        group entry rather than one entry each."""
        values = self.values
        best = self.best
        risen = -math.inf  # the highest value a column below the maximum rose to
        for column in columns:
            old = values[column]
            new = old + rate * (target - old)
            if new < best and old < best:
                values[column] = new
                if new > old and new > risen:
                    risen = new
            else:  # the heap must bound the columns risen so far before the maximum moves
                if risen != -math.inf:  # (a rebuild now sees this column as it was)
                    self._push((-risen, self.GROUP, columns))
                    risen = -math.inf
                values[column] = new
                self._moved_at_the_top(column, old, new)
                best = self.best
        if risen != -math.inf:
            self._push((-risen, self.GROUP, columns))

    def _push(self, entry: tuple) -> None:
        heap = self.heap
        heappush(heap, entry)
        if len(heap) > 2 * len(self.values):
            self._rebuild()

    def _moved_at_the_top(self, column: int, old: float, new: float) -> None:
        """The maximum kept after ``column`` moved from ``old`` to ``new``, one of them at
        least the maximum."""
        best = self.best
        if new > best:  # a new maximum: the columns that held the old one go to the heap
            heap = self.heap
            for other in self.tied:
                if other != column:
                    heappush(heap, (-best, other))
            self.best = new
            self.tied = [column]
            if len(heap) > 2 * len(self.values):
                self._rebuild()
        elif new == best:
            if old != best:
                insort(self.tied, column)
        else:  # a column that held the maximum fell below it
            tied = self.tied
            del tied[bisect_left(tied, column)]
            if tied:
                self._push((-new, column))
            else:
                heappush(self.heap, (-new, column))
                self._refill()

    def _refill(self) -> None:
        """The maximum of the heap's columns, and every column holding it, into ``tied``."""
        heap, values = self.heap, self.values
        while True:  # pop the entries above their column's value until the top holds its value
            top = heap[0]
            bound, column = top[0], top[1]
            if column == self.GROUP:  # a group: an entry for each of its columns instead
                heappop(heap)
                for member in top[2]:
                    heappush(heap, (-values[member], member))
                continue
            value = values[column]
            if value == -bound:
                break
            if value < -bound:
                heapreplace(heap, (-value, column))
            else:  # an older entry of a column that rose since: a newer entry bounds it
                heappop(heap)
        best = self.best = -bound
        tied = []
        while heap and heap[0][0] == bound:  # every entry holding the maximum, columns or groups
            top = heappop(heap)
            column = top[1]
            if column == self.GROUP:
                for member in top[2]:
                    heappush(heap, (-values[member], member))
                continue
            value = values[column]
            if value == best:
                tied.append(column)
            elif value < best:
                heappush(heap, (-value, column))
        self.tied = sorted(set(tied))  # a column may have had several entries, groups come unordered
        if len(heap) > 2 * len(values):
            self._rebuild()


class AtomicAgent:
    """An epsilon-greedy tabular Q-learner over the actions of an environment."""

    def __init__(
        self,
        actions: Sequence[str],
        params: QParams = QParams(),
        stream: RandomStream | None = None,
        table: QTable | None = None,
    ) -> None:
        self.actions = list(actions)
        self.params = params
        self.stream = stream or RandomStream(None)
        self.table = table or QTable(self.actions)
        if self.table.actions != self.actions:
            raise AutocopError(
                f"Q-table actions {self.table.actions} do not match the environment's {self.actions}"
            )

    def act(self, state: State, explore: bool = True) -> int:
        """An action index: random with probability epsilon (``epsilon_exploit`` when not
        exploring), else greedy."""
        epsilon = self.params.epsilon if explore else self.params.epsilon_exploit
        if self.stream.random() < epsilon:
            return self.stream.integers(len(self.actions))
        return self.greedy(state)

    def greedy(self, state: State) -> int:
        """The best action in ``state``, a tie broken at random."""
        values = self.table.row(state)
        best = max(values)
        if values.count(best) == 1:
            return values.index(best)
        ties = [i for i, v in enumerate(values) if v == best]
        return ties[self.stream.integers(len(ties))]

    def update(self, state: State, action: int, reward: float, next_state: State, terminated: bool) -> None:
        values = self.table.row(state)
        target = reward if terminated else reward + self.params.gamma * max(self.table.row(next_state))
        values[action] += self.params.alpha * (target - values[action])


@dataclass
class TrainResult:
    agent: AtomicAgent
    ticks: int
    episodes: int  # episodes ended (terminated or truncated); 0 for a continuing task
    metrics: dict[str, float]


# one transition as train_atomic hands it on: (t, episode, state, action index, reward,
# next_state, terminated, goal event or None). The event is read from the tick's info as the
# tick happens: an environment may hand the same info mapping back every step, changed.
Tick = tuple[int, int, State, int, float, State, bool, str | None]
# Ticks handed to on_ticks at a time: fewer than the collector's first threshold (700 new
# container objects), so a batch is freed before it triggers a garbage collection that would
# traverse it (and promote it, for later full collections to traverse again).
TICKS_PER_BATCH = 512
PROGRESS_EVERY = 8 * TICKS_PER_BATCH  # ticks between progress reports
LONG_EPISODE = 100_000  # ticks in one episode before record and learn say it may never end


def train_atomic(
    env: Any,
    *,
    steps: int | None = None,
    episodes: int | None = None,
    params: QParams = QParams(),
    seed: int | None = 0,
    max_ticks: int | None = None,
    agent: AtomicAgent | None = None,
    on_ticks: Callable[[list[Tick]], None] | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> TrainResult:
    """Train an ``AtomicAgent`` (epsilon = ``params.epsilon`` throughout) for ``steps`` ticks or
    ``episodes`` episodes, from ``env.reset(seed=seed)``.

    ``on_ticks(ticks)`` sees every transition (a ``Tick``), in order, ``TICKS_PER_BATCH`` at a
    time and the rest at the end: a call per tick would cost more than the bookkeeping of a
    batch, and between the environment's steps (a Gymnasium step is tens of microseconds of
    NumPy) a callback's code runs cold, several times slower than in a loop over a batch.
    ``progress(ticks, episodes)`` is told the totals done so far every ``PROGRESS_EVERY``
    ticks and at the end. ``max_ticks`` truncates the episodes of an episodic environment after that many ticks.
    For a continuing task (``env.episodic`` false) only ``steps`` makes sense.
    """
    if (steps is None) == (episodes is None):
        raise AutocopError("give one budget: a number of ticks (steps=N) or of episodes (episodes=N)")
    for name, value in (("steps", steps), ("episodes", episodes), ("max_ticks", max_ticks)):
        if value is not None and (isinstance(value, bool) or not isinstance(value, int) or value < 1):
            raise AutocopError(f"{name}: expected an integer >= 1, got {value!r}")
    if not env.episodic and (episodes is not None or max_ticks is not None):
        raise AutocopError(
            f"{env.spec} is a continuing task (it has no episodes): give a number of ticks (steps=N), without max_ticks=N"
        )
    agent = agent or AtomicAgent(env.actions, params, agent_stream(seed))
    # The agent's rules (act, greedy, update) inlined: this loop runs hundreds of thousands of
    # ticks a second, and a method call per rule would cost a third of that.
    row = agent.table.row
    table = agent.table.atomic
    random = agent.stream.random
    n_actions = len(agent.actions)
    alpha = agent.params.alpha
    gamma = agent.params.gamma
    epsilon = agent.params.epsilon
    step = env.step
    cap = max_ticks or 0
    limit = steps if steps is not None else -1
    target_episodes = episodes if episodes is not None else -1
    ticks: list[Tick] = []  # the batch on_ticks has not seen yet
    keep = ticks.append if on_ticks is not None else None

    def hand_on(t: int, episode: int, report: bool) -> None:  # (arguments: the loop's own stay fast locals)
        if on_ticks is not None and ticks:
            on_ticks(ticks)
            ticks.clear()
        if report and progress is not None:
            progress(t, episode)

    state, _ = env.reset(seed=seed)
    values = row(state)
    # max(values), for the greedy choice: the bootstrap's max of the next state's row carries
    # over to the next tick (max() costs more than the rest of the choice)
    best = max(values)
    t = episode = episode_ticks = 0
    batch_end = TICKS_PER_BATCH
    while t != limit:
        if random() < epsilon:
            action = int(random() * n_actions)
        else:
            if values.count(best) == 1:
                action = values.index(best)
            else:
                ties = [i for i, v in enumerate(values) if v == best]
                action = ties[int(random() * len(ties))]
        next_state, reward, terminated, truncated, info = step(action)
        try:  # (a subscript costs less than a call of get: the state is almost always there)
            next_values = table[next_state]
        except KeyError:
            next_values = row(next_state)
        if terminated:
            values[action] += alpha * (reward - values[action])
        else:
            next_best = max(next_values)
            values[action] += alpha * (reward + gamma * next_best - values[action])
        if keep is not None:
            keep((t, episode, state, action, reward, next_state, terminated, info.get("goal_event") if info else None))
        t += 1
        if t == batch_end:
            hand_on(t, episode, t % PROGRESS_EVERY == 0)
            batch_end += TICKS_PER_BATCH
        episode_ticks += 1
        if terminated or truncated or episode_ticks == cap:
            episode += 1
            episode_ticks = 0
            if episode == target_episodes:
                break
            state, _ = env.reset()
            values = row(state)
            best = max(values)
        else:
            state = next_state
            # a tick that stayed in its state changed the row after next_best was taken
            best = next_best if next_values is not values else max(next_values)
            values = next_values
    hand_on(t, episode, True)
    return TrainResult(agent, t, episode if env.episodic else 0, env.metrics)


# ---- the Q-table file ---------------------------------------------------------------------------
# One state a line, written by msgspec: a file exactly as written (``_qtable_bytes``) is read back
# by typed JSON decoding alone; any other (hand-edited) one by the strict generic path.

StateValue = int | bool | str


class _QOption(msgspec.Struct, forbid_unknown_fields=True):
    actions: tuple[str, ...]
    q: float


class _QState(msgspec.Struct, forbid_unknown_fields=True):
    state: tuple[StateValue, ...]
    atomic: list[float]
    options: list[_QOption] = []


class _QTableFile(FileHead, forbid_unknown_fields=True, kw_only=True):
    actions: list[str]
    states: list[_QState]


_encode = msgspec.json.Encoder().encode


def _qtable_bytes(document: _QTableFile) -> bytes:
    head = _encode(msgspec.structs.replace(document, states=[]))[: -len(b',"states":[]}')]
    states = b",\n".join(map(_encode, document.states))
    return head + b',"states":[\n' + states + (b"\n" if document.states else b"") + b"]}\n"


def save_qtable(path: str | os.PathLike[str], table: QTable, **fields: Any) -> None:
    """Write ``table`` atomically: ``qtable_text(path, table, **fields)``."""
    atomic_write_text(path, qtable_text(path, table, **fields))


def qtable_text(
    path: str | os.PathLike[str],
    table: QTable,
    *,
    sim: Mapping[str, Any] | None = None,
    provenance: Mapping[str, Any] | None = None,
) -> str:
    """``table`` as ``autocop/qtable@1`` JSON, one state a line, states sorted, for ``path``
    (named in its error); ``sim`` and ``provenance`` default to the table's own."""
    states = sorted(set(table.atomic) | set(table.options), key=state_sort_key)
    document = _QTableFile(
        schema=QTABLE_SCHEMA,
        provenance=dict(provenance if provenance is not None else table.provenance),
        sim=dict(sim) if sim is not None else table.sim,
        actions=list(table.actions),
        states=[
            _QState(
                tuple(state),
                [float(v) for v in table.atomic.get(state) or [0.0] * len(table.actions)],
                [_QOption(tuple(a), float(q)) for a, q in sorted(table.options.get(state, {}).items())],
            )
            for state in states
        ],
    )
    try:
        data = _qtable_bytes(document)
    except UnicodeEncodeError as exc:  # nothing is written
        raise AutocopError(f"{path}: not written: {text_problem(exc)}") from None
    return data.decode("utf-8")


def load_qtable(path: str | os.PathLike[str]) -> QTable:
    """Read a Q-table file; a malformed one raises ``InputError`` naming the line and field."""
    from autocop_cli.sims import check_sim

    document = load_document(path, "autocop/qtable", _QTableFile, machine=_qtable_bytes)
    content: _QTableFile = document.value
    actions = content.actions
    if not actions or not all(actions):
        raise document.error("actions", "a non-empty list of action names", actions)
    check_sim(document)  # nothing it names is imported
    table = QTable(list(actions), sim=content.sim, provenance=content.provenance)
    width = len(actions)
    check_file_kinds(document, [entry.state for entry in content.states], lambda i: f"states[{i}].state")
    for i, entry in enumerate(content.states):
        if not entry.state:
            raise document.error(f"states[{i}].state", "a non-empty list of ints, booleans or strings", [])
        if len(entry.atomic) != width:
            raise document.error(f"states[{i}].atomic", f"a list of {width} numbers", entry.atomic)
        if entry.state in table.atomic:
            raise document.error(f"states[{i}].state", "each state once", list(entry.state))
        table.atomic[entry.state] = entry.atomic
        if entry.options:
            options = table.options[entry.state] = {o.actions: o.q for o in entry.options}
            if len(options) != len(entry.options) or () in options or not all(map(all, options)):
                j, actions = _first_bad_option(entry.options)
                raise document.error(f"states[{i}].options[{j}].actions",
                                     "a non-empty list of action names, each option once", actions)
    return table


def _first_bad_option(options: Sequence[_QOption]) -> tuple[int, list[str]]:
    seen: set[tuple[str, ...]] = set()
    for j, option in enumerate(options):
        if not option.actions or not all(option.actions) or option.actions in seen:
            return j, list(option.actions)
        seen.add(option.actions)
    raise AssertionError("no bad option")  # only called when there is one
