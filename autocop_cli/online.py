"""The online Auto-COP loop (the paper's Listing 1, whole, and §3.3): a running system that keeps
logging, mining, learning and regenerating its adaptations, without a restart.

## One decision (``pickAnOption(ε)`` / ``pickAction()``)

* The current state has an adaptation in force (a module loaded by the project's
  ``AdaptationRuntime``): with probability 1 − ε its context is activated, ``agent.option()``
  runs through the COP runtime, and the context is deactivated. With probability ε one of the
  alternatives is tried instead, uniformly: an atomic action or another contending option of the
  state (one whose value is within the selection margin of the best atomic action), run one tick
  at a time. Both stop where the world leaves the option's path, or where its next action is
  worth less than the best atomic one by more than the margin (``autocop_cli.execution``; the
  agent answers the modules' value hook from the values it learns); ``interrupt=False``
  (``--no-interrupt``) runs them open-loop.
* Otherwise: ε-greedy atomic Q-learning (ε 0.2, ties broken by the seeded stream).

Learning's objective (``learning``): the return minus the decision cost η per decision
(``OnlineParams.decision_cost``, the simulator's default when None). Every primitive tick,
whatever chose it (the atomic policy, an adaptation, an option being tried), updates the atomic
value of its action as a decision of its own: ``Q(s,a) += α [r − η + γ V(s′) − Q(s,a)]`` with
``V(s′) = max(max_a Q(s′,a), best contending option of s′)``. An executed adaptation or tried
option gets the SMDP update of the k ticks it ran, ending where it stopped, one decision:
``Q(s,o) += α [Σ γⁱ rᵢ − η + γᵏ V(s′) − Q(s,o)]`` (no bootstrap after a termination), and so
does each occurrence the miner counts.

## Logging

Each decision is one trace row: an atomic action, or an executed adaptation as ONE row whose
action is its context name (``source: adaptation:NAME``, ``ticks: k``, reward the plain sum); a
tried option is logged tick by tick, as the atomic actions it is made of. The trace is
``OUT/trace.jsonl``, written in its final place: every batch's rows are appended and flushed
at the batch's end.

## Every batch (``--batch-size`` decisions)

1. The new rows, and only those, are fed to ``mining.IncrementalMiner`` (its pending window
   carries the sequences that straddle batches). Each occurrence the miner counts (a sequence
   from a state to the goal) is an SMDP sample of that option: its value is updated from the
   exact per-tick discounted return of those rows, so options learn from every stretch of ticks
   that spells them (an option's first sample sets its value). Occurrences may contain context
   names (options within options); running such an option expands them.
2. Selection (learning's rule, ``learning.choose_option``) over the contending options of each
   state whose values changed: a state gets an adaptation when its best option has the highest
   value of the state. The contenders (the options selection looks at, and tries where an
   adaptation is in force) are those within a margin (``tolerance`` 0.05 of the largest |atomic
   Q|) of the best atomic value. An adaptation in force stays while it is within twice the
   margin of the best value, atomic or option (a band against churn between near-equal values
   that noise reorders); below that it is replaced by the winner, or
   withdrawn when no option is worth it. An adaptation whose option contains a withdrawn one is
   withdrawn with it; one that contains a replaced one is regenerated (its code inlines it).
3. Changed modules are regenerated in ``OUT/py/`` (``codegen.plan``/``render`` of those modules;
   each file written atomically, the index when the loop ends), and the runtime's
   ``refresh(names)`` hot-loads them (every 5 batches ``refresh()`` checks the whole folder, for
   edits by hand); from the next decision on they are in force. The index follows the set of
   modules. ``OUT/adaptations.yaml`` (with the values at that time), ``options.yaml`` and
   ``qtable.json`` are written at every checkpoint and when the loop ends.

## A changing environment (``--change TICK:PARAM=VALUE``)

The simulator applies the change at that tick (``schedule_change``). The miner always works with
the goal in force: when the goal changes, the rows logged before the change are mined with the old
goal and the miner is replaced by a fresh one for the new goal. Options mined under the old goal
are dropped with it (an option is a sequence that reaches the goal, and theirs reach a state that
no longer is one), and so are their values. The adaptations in force are kept as candidates of
their states: they keep running, their values fall as they now earn less, and they are replaced by
options mined under the new goal, or withdrawn, once selection says so; their values then go too
(unless mined again since), so that a value of the old goal never brings one back. Atomic values
are kept and re-learned by Q-learning.

## Robustness

An exception inside an adaptation (or ``SystemExit``, ``KeyboardInterrupt``, or running past its
tick or time budget) is reported, that adaptation is withdrawn (its module removed and its
option never selected again for that state) and the loop goes on. Ctrl-C (SIGINT) stops the
loop at the end of the current batch, a second one at the next decision; any number of them
end with the trace, the modules, ``adaptations.yaml``, ``qtable.json``, the manifest and the
timeline all written, consistent with each other.

## Durability (docs/outputs-and-crashes.md)

``OUT`` is one generation: ``OUT/manifest.json`` (``_Generation``) names every whole file with
its sha256 and the trace with the length and rows it has reached; it is rewritten with the
modules changed, at most once a second of loop time, at every checkpoint and at the end. A
checkpoint (at the start, then after ``checkpoint_seconds`` of loop time at least, when it takes
at most ``CHECKPOINT_SHARE`` of the loop's time, and at a Ctrl-C that ends a whole batch) writes
the learned files and ``OUT/resume.pickle``: the whole state of the loop (values, counts, the
miner, the simulator and every random stream where they stand, the timeline so far) and the
text of every module. ``resume_online(OUT)`` (``online --resume``) loads it, checks the trace's
header against the digest the checkpoint recorded (an edited one is refused), cuts the trace back
to the checkpoint's length, puts py/ back as it was and runs on: the run ends with the files,
byte for byte, of a run never stopped. The checkpoint it resumed from (and the learned files
written with it) stays the folder's until its next one. A finished run removes
``resume.pickle`` (nothing is left to resume).
"""

from __future__ import annotations

import copyreg
import dataclasses
import hashlib
import io
import json
import math
import os
import pickle
import re
import signal
import threading
import time
import types
from collections.abc import Callable, Collection, Iterable, Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any, NamedTuple

from autocop_cli.agent import QTable, agent_stream, check_seed, hyperparams_for, save_qtable, state_sort_key
from autocop_cli.codegen import GENERATED_MARK, LANGUAGES, Source, plan, render
from autocop_cli.errors import AutocopError, warn
from autocop_cli.execution import stop_reason
from autocop_cli.fileio import (
    MANIFEST, MANIFEST_SCHEMA, atomic_open, atomic_replace_dir, atomic_write_text, output_lock, parse_document,
    provenance, read_text, sha256_file, sha256_text, write_manifest,
)
from autocop_cli.learning import (
    Adaptation,
    AdaptationsFile,
    choose_option,
    default_decision_cost,
    path_finder,
    selection_margin,
    smdp_target,
    write_adaptations,
)
from autocop_cli.mining import Goal, IncrementalMiner, MineParams, goal_at_termination, write_options
from autocop_cli.naming import context_or_none
from autocop_cli.runtime import AdaptationRuntime, Agent, make_agent
from autocop_cli.runtime.actuator import TICK_CODES, check_budget
from autocop_cli.runtime.control import OPTION_FAILURES, OptionClock, run_adaptation
from autocop_cli.runtime.loader import fork_child
from autocop_cli.sims import (
    NO_INFO, Environment, apply_schedule, class_file, environment, goal_params, make, tell_seed_problem, unregistered,
)
from autocop_cli.sims.base import bad_reward, from_simulator, mark_raised_by_step, reduce_info, reduce_random
from autocop_cli.traces import TraceHeader, TraceRow, TraceWriter

State = tuple[int | bool | str, ...]

TIMELINE_SCHEMA = "autocop/timeline@1"
PYTHON = LANGUAGES["py"]
EXTERNAL_CHECK_BATCHES = 5  # batches between checks of the module folder for edits by hand
CHECKPOINT_SECONDS = 10.0  # loop time between two checkpoints of the learned files, at least (default)...
CHECKPOINT_SHARE = 0.02  # ...and long enough that checkpoints take at most this share of it
MANIFEST_SECONDS = 1.0  # loop time between two manifests (and index) that follow changed modules
RESUME_FILE = "resume.pickle"  # the loop's state at the last checkpoint (online --resume)
# The layout of the objects a checkpoint pickles, raised when it changes: a checkpoint of another
# layout is refused (2: the agent's values of a state a _StateEntry, an option's an _OptionRecord).
RESUME_LAYOUT = 2
LEARNED_FILES = ("options.yaml", "adaptations.yaml", "qtable.json")  # written at every checkpoint
RUN_FILES = ("trace.jsonl", *LEARNED_FILES, RESUME_FILE)
_CHANGE = re.compile(r"\s*(\d+)\s*:\s*([A-Za-z_][A-Za-z0-9_]*)\s*=(.+)\Z")


# ---- inputs ---------------------------------------------------------------------------------


@dataclass(frozen=True)
class Change:
    """A parameter change at a tick: ``20000:speed_limit=50``."""

    tick: int
    param: str
    value: Any

    def document(self) -> dict[str, Any]:
        return {"tick": self.tick, "param": self.param, "value": self.value}


def parse_change(text: str) -> Change:
    """``"20000:speed_limit=50"`` -> ``Change(20000, "speed_limit", 50)``; the value is read as
    YAML (``50`` an integer, ``0.2`` a number, ``true`` a boolean)."""
    match = _CHANGE.match(text)
    value: Any = None
    if match is not None:
        try:
            value = parse_document("--change", match.group(3))  # strictly: no alias, finite numbers
        except AutocopError:
            match = None
    if match is None or value is None or isinstance(value, (dict, list)) and not value:
        raise AutocopError(f"--change '{text}': expected TICK:PARAM=VALUE, like 20000:speed_limit=50")
    return Change(int(match.group(1)), match.group(2), value)


@dataclass(frozen=True)
class OnlineParams:
    batch_size: int = 500  # decisions between two rounds of mining, learning and generation
    # the hyperparameters; None: the simulator's (online's hyperparams_file, else the catalog's)
    alpha: float | None = None
    gamma: float | None = None
    epsilon: float | None = None  # exploration: atomic ε-greedy, and pickAnOption(ε) where adapted
    epsilon_exploit: float | None = None  # exploration of the policy run and evaluated afterwards
    tolerance: float = 0.05  # contenders' and in-force band's margin, relative to the largest |atomic Q|
    decision_cost: float | None = None  # η per decision; None: the simulator's default (learning)
    max_len: int = 10  # longest option mined
    min_len: int = 2  # shortest option mined
    interrupt: bool = True  # options stop where the world leaves their path (autocop_cli.execution)

    def completed(self, spec: str, hyperparams_file: str | os.PathLike[str] | None = None) -> OnlineParams:
        """These parameters, each hyperparameter left None the one in force for the simulator
        ``spec``: ``hyperparams_file``'s, else the catalog's (``agent.hyperparams_for``), as
        ``autocop record`` and ``autocop online`` take them."""
        given = {name: getattr(self, name) for name in ("alpha", "gamma", "epsilon", "epsilon_exploit")}
        return dataclasses.replace(self, **dataclasses.asdict(hyperparams_for(spec, user_file=hyperparams_file, **given)))

    def check(self) -> None:
        for name in ("batch_size", "max_len", "min_len"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < 1:
                raise AutocopError(f"{name}: expected an integer >= 1, got {value!r}")
        for name, low_open in (("alpha", True), ("gamma", False), ("epsilon", False), ("epsilon_exploit", False)):
            value = getattr(self, name)
            if value is not None and not ((0.0 < value <= 1.0) if low_open else (0.0 <= value <= 1.0)):
                raise AutocopError(f"{name}: expected a number in {'(0, 1]' if low_open else '[0, 1]'}, got {value!r}")
        if not (self.tolerance >= 0.0 and math.isfinite(self.tolerance)):
            raise AutocopError(f"tolerance: expected a number >= 0, got {self.tolerance!r}")
        if self.decision_cost is not None and not (self.decision_cost >= 0.0 and math.isfinite(self.decision_cost)):
            raise AutocopError(f"decision_cost: expected a number >= 0, got {self.decision_cost!r}")
        MineParams(max_len=self.max_len, min_len=self.min_len)  # their bounds (gamma is checked above)


# ---- results --------------------------------------------------------------------------------


@dataclass(frozen=True)
class AdaptationEvent:
    """An adaptation ``created``, ``replaced`` or ``withdrawn``, or a module that ``failed`` to load."""

    kind: str
    context: str | None
    old_actions: tuple[str, ...] | None
    new_actions: tuple[str, ...] | None
    reason: str

    def document(self) -> dict[str, Any]:
        return {
            "kind": self.kind, "context": self.context,
            "old_actions": None if self.old_actions is None else list(self.old_actions),
            "new_actions": None if self.new_actions is None else list(self.new_actions),
            "reason": self.reason,
        }


@dataclass(frozen=True)
class BatchRecord:
    """One line of the timeline."""

    batch: int
    tick: int  # ticks run so far, at the end of the batch
    ticks: int  # ticks in this batch
    decisions: int  # decisions in this batch
    executed: int  # of which executed an adaptation
    rates: dict[str, float]  # the simulator's metrics in this batch, per 1000 ticks
    goal: tuple[State, ...]  # the goal states in force at the end of the batch
    adaptations: int  # in force at the end of the batch
    events: tuple[AdaptationEvent, ...]

    def document(self) -> dict[str, Any]:
        return {
            "batch": self.batch, "tick": self.tick, "ticks": self.ticks, "decisions": self.decisions,
            "adaptations_executed": self.executed, "per_1000_ticks": self.rates,
            "goal_states": [list(s) for s in self.goal], "adaptations": self.adaptations,
            "events": [e.document() for e in self.events],
        }


@dataclass(frozen=True)
class OnlineResult:
    sim: str
    seed: int
    out_dir: Path
    ticks: int
    decisions: int
    episodes: int  # episodes ended (0 for a continuing task)
    batches: int
    executed: int  # decisions that executed an adaptation
    in_force: tuple[Adaptation, ...]  # at the end
    events: tuple[AdaptationEvent, ...]
    metrics: dict[str, float]  # the simulator's, over the run
    interrupted: bool
    timeline: tuple[BatchRecord, ...] = ()
    stopped_early: int = 0  # adaptations and tried options stopped off their path (or not worth it)

    def count(self, kind: str) -> int:
        return sum(1 for e in self.events if e.kind == kind)

    def summary(self) -> dict[str, Any]:
        return {
            "ticks": self.ticks, "decisions": self.decisions, "episodes": self.episodes,
            "batches": self.batches, "adaptations_executed": self.executed,
            "created": self.count("created"), "replaced": self.count("replaced"),
            "withdrawn": self.count("withdrawn"), "failed": self.count("failed"),
            "in_force": [{"context": a.context, "actions": list(a.actions)} for a in self.in_force],
            "metrics": dict(self.metrics),
            "per_1000_ticks": _rates(self.metrics, {}, self.ticks),
            "interrupted": self.interrupted,
            "options_stopped_early": self.stopped_early,
        }

    def lines(self) -> list[str]:
        """What ``autocop online`` prints at the end."""
        head = f"online {self.sim}: {self.ticks} ticks, {self.decisions} decisions in {self.batches} batches"
        if self.episodes:
            head += f", {self.episodes} episodes"
        out = [head + (" (interrupted)" if self.interrupted else "")]
        out.append(
            f"  adaptations: {self.executed} executed; {self.count('created')} created, "
            f"{self.count('replaced')} replaced, {self.count('withdrawn')} withdrawn, "
            f"{len(self.in_force)} in force at the end; {self.stopped_early} options stopped early"
        )
        if self.count("failed"):
            out.append(f"  modules that failed to load: {self.count('failed')}")
        out.extend(f"  {a.context}: {', '.join(a.actions)}" for a in self.in_force)
        out.extend(f"  {name}: {_number(value)}" for name, value in self.metrics.items())
        out.append(f"wrote {self.out_dir}: trace.jsonl, options.yaml, adaptations.yaml, qtable.json, py/")
        return out


def _number(value: float) -> str:
    return f"{value:g}" if isinstance(value, float) else str(value)


def _rates(now: Mapping[str, float], before: Mapping[str, float], ticks: int) -> dict[str, float]:
    if ticks <= 0:
        return {}
    return {
        name: round((value - before.get(name, 0)) * 1000.0 / ticks, 3)
        for name, value in now.items() if name != "ticks"
    }


# A row of the trace as the loop hands it to the writer and the miner: TraceRow's ten fields, by
# the same names in the same order (both read it as one), then the exact discounting of its ticks,
# for the SMDP samples of the occurrences it is part of, and its place in the whole log. The loop
# makes one per decision with tuple.__new__ (_logged), as the trace reader makes its rows: the
# named tuple's own __new__ is a Python function, twice as slow.
LoggedRow = NamedTuple("LoggedRow", [
    *TraceRow.__annotations__.items(),
    ("discounted", float),  # Σ γⁱ rᵢ over its ticks (an atomic row: its reward)
    ("discount", float),  # γᵏ after its k ticks (an atomic row: γ)
    ("position", int),  # its index in the whole trace
])


_logged = tuple.__new__  # _logged(LoggedRow, (t, ..., position)): LoggedRow(t, ..., position), faster


# ---- the system as the loop runs it -------------------------------------------------------------


class _StateEntry:
    """The learning agent's values of one state, read every tick (V(s′)) and every decision (the
    greedy action) with one look-up. ``best_at`` and ``second`` keep ``best`` exact without a
    scan when the best action's value drops (every tick, where rewards are costs), unless it
    drops below the second best, and give the greedy action when it is the only best one
    (``second < best``)."""

    __slots__ = ("values", "best", "best_option", "best_at", "second")

    def __init__(self, values: list[float]) -> None:
        self.values = values  # the atomic values: the Q-table's row of the state
        self.best = 0.0  # max(values)
        self.best_option = -math.inf  # the best contending option's value (_OptionValues writes it)
        self.best_at = 0  # a position of the max
        self.second = 0.0  # the max of the other values (-inf: a single action)
        if values:
            self.rescan()

    @property
    def value(self) -> float:
        """V(s): the best atomic value, or the best contending option's when higher."""
        return self.best_option if self.best_option > self.best else self.best

    def rescan(self) -> None:
        """Recompute ``best``, ``best_at`` and ``second`` from the values."""
        values = self.values
        ordered = sorted(values)
        top = self.best = ordered[-1]
        self.best_at = values.index(top)
        self.second = ordered[-2] if len(ordered) > 1 else -math.inf


class _TickState:
    """What every tick of the learning agent reads and writes, in slots: the agent's own
    attributes live in the dictionary that adapting it (the COP runtime) made concrete, which
    is slower to reach."""

    __slots__ = ("current", "recording", "discounted", "discount")

    def __init__(self) -> None:
        self.current = _StateEntry([])  # the agent's entry of the state the simulator is in
        self.recording = False
        self.discounted = 0.0  # Σ γⁱ rᵢ over the ticks since begin()
        self.discount = 1.0  # γᵏ after its k ticks


class _LearningAgent(Agent):
    """The system as the loop runs it: every tick, whatever chose it (the atomic policy, an
    adaptation, an option being tried), also updates the atomic value of its action. Between
    ``begin()`` and ``end()`` (an adaptation or a tried option) the discounted return of the ticks
    accumulates; an atomic decision's is its reward, so the other ticks skip it.

    A tick is a closure per action, ``action_ticks[index]``, over what it uses: ``Agent.act``
    with the update in the same call, behind the budget check of the action methods generated
    code calls (``actuator.check_budget``). The closures are the instance's action methods too
    (in its ``__dict__``, which takes precedence over the class's): an option's step is then one
    Python call, where the class's method (a bound method made at every call) calls ``act``, a
    second one. ``act(index)`` is the same tick without the budget, like ``Agent.act``.

    The agent is the only writer of atomic values, so it keeps each row's maximum beside it,
    with the best contending option's value: a `_StateEntry` per state."""

    # in slots like Agent's (see there); the budget too, read every tick (Agent's is a class
    # attribute, read through the instance's dictionary)
    __slots__ = ("tick", "action_ticks", "act", "tick_budget")

    def __init__(
        self, env: Any, table: QTable, rows: dict[State, _StateEntry], alpha: float, gamma: float, cost: float
    ) -> None:
        super().__init__(env)
        self.tick_budget = Agent.tick_budget
        self._row = table.row
        self._rows = rows  # state -> its entry (the row is the table's list)
        self.tick = _TickState()
        indices = range(len(env.actions))
        self.action_ticks = [self._learning_tick(index, True, env.step, alpha, gamma, cost) for index in indices]
        methods = vars(self)
        for name, tick in zip(self.actions, self.action_ticks):
            method = PYTHON.method_name(name)
            if method in type(self).__dict__:  # the actions generated code can call (make_agent)
                methods[method] = tick
        unbudgeted = [self._learning_tick(index, False, env.step, alpha, gamma, cost) for index in indices]

        def act(index: int) -> None:
            unbudgeted[index]()

        self.act = act  # type: ignore[method-assign]

    def begin(self) -> None:
        tick = self.tick
        tick.discounted = 0.0
        tick.discount = 1.0
        tick.recording = True

    def end(self) -> tuple[float, float]:
        """The discounted return of the ticks since ``begin()`` and γᵏ after them."""
        tick = self.tick
        tick.recording = False
        return tick.discounted, tick.discount

    def reset(self, seed: int | None = None, state: State | None = None) -> State:
        start = super().reset(seed, state)
        self.tick.current = self.entry(start)
        return start

    def entry(self, state: State) -> _StateEntry:
        """The values of ``state``, made on first use."""
        entry = self._rows.get(state)
        if entry is None:
            entry = self._rows[state] = _StateEntry(self._row(state))
        return entry

    def value(self, state: State) -> float:
        """V(s): the best atomic value, or the best contending option's when higher."""
        entry = self._rows.get(state)
        return 0.0 if entry is None else entry.value

    def _learning_tick(
        self, index: int, budgeted: bool, step: Callable, alpha: float, gamma: float, cost: float
    ) -> Callable[[], None]:
        """One tick of action ``index`` (nothing once the episode is over); ``budgeted``: as an
        action method, which also keeps the budget and counts idle calls."""
        agent, tick, add, entry_of = self, self.tick, self.entry, self._rows.get

        def perform() -> None:
            if agent.decision_ticks >= agent.tick_budget or agent.episode_over:
                if budgeted:
                    check_budget(agent)  # raises past the budget; counts an idle call
                if agent.episode_over:
                    return
            try:
                next_state, reward, terminated, truncated, info = step(index)
            except Exception as exc:  # (free until raised) the simulator's, not an option's: see from_simulator
                mark_raised_by_step(exc)
                raise
            if reward - reward != 0.0:
                raise bad_reward(agent.env, f"tick {agent.ticks}", agent.state, index, reward)
            current = tick.current
            following = entry_of(next_state)
            if following is None:
                following = add(next_state)
            if terminated:  # learning.smdp_target with k = 1: the tick's action pays η
                target = reward - cost
            else:
                best, option = following.best, following.best_option  # V(s′), `value` inlined
                target = reward - cost + gamma * (option if option > best else best)
            values = current.values
            old = values[index]
            new = values[index] = old + alpha * (target - old)
            if index == current.best_at:  # the best action
                if new >= current.second:
                    current.best = new
                else:
                    current.rescan()
            elif new > current.best:  # a new best action
                current.best, current.best_at, current.second = new, index, current.best
            elif new >= current.second:
                current.second = new
            elif old == current.second:  # the second best may have dropped
                current.rescan()
            if tick.recording:
                tick.discounted += tick.discount * reward
                tick.discount *= gamma
            tick.current = following
            # what Agent.act records of a tick
            agent.state = next_state
            agent.info = info
            if info:
                agent.decision_event = info.get("goal_event", agent.decision_event)
            agent.decision_reward += reward
            agent.decision_ticks += 1
            agent.ticks += 1
            if terminated or truncated:
                agent.episode_over = True
                agent.terminated = terminated

        perform.__name__ = perform.__qualname__ = PYTHON.method_name(self.actions[index])
        TICK_CODES.add(perform.__code__)  # (one code for every action's tick)
        return perform


# ---- option values ------------------------------------------------------------------------------


class _OptionRecord:
    """Q(s, o) of one option of a state, and the occurrences of it the miner counted."""

    __slots__ = ("q", "count")

    def __init__(self, q: float, count: int) -> None:
        self.q = q
        self.count = count


class _OptionValues:
    """Q(s, o) for the mined options with their occurrence counts (``records``: per state,
    option -> its `_OptionRecord`, one look-up per sample; ``store`` writes the values into the
    Q-table), and per state the contenders: the options whose value was, when last updated,
    within the selection margin of the state's best atomic action (the only ones selection can
    pick, and the alternatives tried). ``reshaped`` names the states whose set of contenders
    changed since selection last listed them (selection keeps each state's list until then)."""

    def __init__(self, table: QTable, entry: Callable[[State], _StateEntry], alpha: float) -> None:
        self.table = table
        self._entry = entry  # the agent's values of a state
        self.alpha = alpha
        self.records: dict[State, dict[tuple[str, ...], _OptionRecord]] = {}
        self.contenders: dict[State, set[tuple[str, ...]]] = {}
        self.margin = 0.0
        self.dirty: set[State] = set()  # states whose option values changed since the last selection
        self.reshaped: set[State] = set()  # states whose contenders changed since selection listed them
        self.banned: set[tuple[State, tuple[str, ...]]] = set()
        # the adaptations in force at the last change of goal, with their occurrence counts then:
        # options of the old goal, whose values go once they leave force (unless mined since)
        self.carried: dict[tuple[State, tuple[str, ...]], int] = {}
        # per state: its records, contenders and the agent's entry (one look-up per sample)
        self._tables: dict[State, tuple[dict, set, _StateEntry]] = {}

    def update(self, state: State, option: tuple[str, ...], target: float, occurrence: bool) -> None:
        tables = self._tables.get(state)
        if tables is None:
            if state not in self.records:
                self.records[state] = {}
                self.contenders[state] = set()
            tables = self._tables[state] = (
                self.records[state], self.contenders[state],
                self._entry(state),  # the state of a sample was visited: its entry exists
            )
        records, contenders, entry = tables
        self.dirty.add(state)
        record = records.get(option)
        if record is None:
            q = target
            records[option] = _OptionRecord(q, 1 if occurrence else 0)
        else:
            old = record.q
            q = record.q = old + self.alpha * (target - old)
            if occurrence:
                record.count += 1
        if q >= entry.best - self.margin and not (self.banned and (state, option) in self.banned):
            if option not in contenders:
                contenders.add(option)
                self.reshaped.add(state)
            if q > entry.best_option:
                entry.best_option = q
        elif option in contenders:
            contenders.discard(option)
            self.reshaped.add(state)

    def rescan(self, state: State, keep: tuple[str, ...] | None) -> None:
        """Drop the contenders that fell out of the margin (``keep``, the option in force, stays)
        and recompute the state's best contender."""
        records = self.records.get(state, {})
        entry = self._entry(state)  # a state with option values was visited: its entry exists
        floor = entry.best - self.margin
        contenders = self.contenders.get(state, set())
        best, dropped = -math.inf, []
        for option in contenders:
            q = records[option].q
            if q >= floor or option == keep:
                if q > best:
                    best = q
            else:
                dropped.append(option)
        if dropped:
            contenders.difference_update(dropped)
            self.reshaped.add(state)
        entry.best_option = best

    def forget_all_but(self, kept: Mapping[State, tuple[str, ...]]) -> None:
        """A new goal: drop every option value except those of the adaptations in force (until
        they leave it: ``left_force``)."""
        self._tables.clear()
        self.reshaped.update(self.contenders)
        self.carried = {}
        for state in list(self.records):
            option = kept.get(state)
            record = None if option is None else self.records[state].get(option)
            if record is None:
                del self.records[state]
                self.contenders.pop(state, None)
                self._entry(state).best_option = -math.inf
                continue
            self.records[state] = {option: record}
            self.contenders[state] = {option}
            self._entry(state).best_option = record.q
            self.carried[state, option] = record.count

    def left_force(self, state: State, option: tuple[str, ...]) -> None:
        """The adaptation ``option`` of ``state`` was withdrawn or replaced. One kept through a
        change of goal and not mined since is an option of the old goal: its value goes with it
        (kept, a value earned under the old goal could bring it back, on no evidence of the new
        one, once the state's atomic values fall below it)."""
        count = self.carried.pop((state, option), None)
        records = self.records.get(state, {})
        if count is None or option not in records or records[option].count != count:
            return
        del records[option]
        if option in self.contenders[state]:
            self.contenders[state].discard(option)
            self.reshaped.add(state)
        self.rescan(state, None)

    def store(self) -> None:
        """Write the option values into the Q-table."""
        self.table.options.clear()
        for state, records in self.records.items():
            self.table.options[state] = {option: record.q for option, record in records.items()}


def _expand(
    tokens: Sequence[str], index: Mapping[str, int], in_force: Mapping[str, Sequence[str]], path: tuple[str, ...]
) -> tuple[int, ...] | None:
    """Atomic action indices of ``tokens``, adaptation names expanded through ``in_force``; None
    when a token is unknown or an adaptation would (through others) run one on ``path``."""
    result: tuple[int, ...] = ()
    for token in tokens:
        position = index.get(token)
        if position is not None:
            result += (position,)
            continue
        if token in path or token not in in_force:
            return None
        inner = _expand(in_force[token], index, in_force, path + (token,))
        if inner is None:
            return None
        result += inner
    return result


class _Expansions:
    """``_expand`` of the options of one state's context, cached while the adaptations in force
    stay the same (selection expands every contender of every changed state, every batch)."""

    def __init__(self, index: Mapping[str, int]) -> None:
        self.index = index
        self.in_force: Mapping[str, Sequence[str]] = {}
        self._cache: dict[tuple[tuple[str, ...], str], tuple[int, ...] | None] = {}
        self.generation = 0  # counts the changes of ``in_force`` (what was expanded before is stale)

    def use(self, in_force: Mapping[str, Sequence[str]]) -> None:
        """Expand through ``in_force`` (context name -> option) from now on."""
        if in_force != self.in_force:
            self.in_force = in_force
            self._cache.clear()
            self.generation += 1

    def of(self, option: tuple[str, ...], context: str) -> tuple[int, ...] | None:
        """The atomic indices ``option`` runs for ``context`` (None: it cannot run there)."""
        key = (option, context)
        cache = self._cache
        if key in cache:
            return cache[key]
        result = cache[key] = _expand(option, self.index, self.in_force, (context,))
        return result


# ---- generated modules ------------------------------------------------------------------------


class _Generation:
    """``OUT`` as one generation: ``OUT/manifest.json`` names every whole file of the run with
    its sha256 (the modules, the index, and the learned files as last checkpointed) and the
    trace with the length and rows it has reached. It is rewritten, after the files it names, at
    the end of a batch that changed a module when ``MANIFEST_SECONDS`` of loop time have passed
    since the last (a rename over a file makes ext4 flush it: one every batch would be a
    noticeable share of the loop), at every checkpoint and at the end (``final: true``). A crash
    leaves the last one, whose files are all still there unless a module changed since: a reader
    then refuses the folder, naming the module, and ``--resume`` puts it back."""

    def __init__(self, out: Path, origin: dict, sim: str, checkpoint_seconds: float = CHECKPOINT_SECONDS) -> None:
        self.out = out
        self.origin = origin
        self.sim = sim  # the simulator the modules are generated for, as the Q-table names it
        self.checkpoint_seconds = checkpoint_seconds
        self.digests: dict[str, str] = {}  # file (relative to OUT) -> sha256
        self.modules: dict[str, str] = {}  # the text of each file of py/ (a checkpoint saves them)
        self.dirty = False  # a module changed since the last manifest
        self.last_commit = self.last_checkpoint = time.monotonic()
        self.checkpoint_cost = 0.0

    def start(self) -> None:
        """Take over ``OUT``: first a manifest that names no file (from then on a reader refuses
        every module of an earlier run), then the files of an earlier run go."""
        self.commit(None, 0, final=False)
        for name in RUN_FILES:
            (self.out / name).unlink(missing_ok=True)

    def wrote(self, name: str, text: str) -> None:
        self.digests[f"py/{name}"] = sha256_text(text)
        self.modules[name] = text
        self.dirty = True

    def removed(self, name: str) -> None:
        self.digests.pop(f"py/{name}", None)
        self.modules.pop(name, None)
        self.dirty = True

    def commit(self, writer: TraceWriter | None, batch: int, *, final: bool) -> None:
        growing = {} if writer is None else {"trace.jsonl": {"bytes": writer.bytes_written, "rows": writer.rows_written}}
        write_manifest(self.out, self.digests, self.origin, growing=growing, sim=self.sim, modules="py", batches=batch,
                       final=final)
        self.dirty = False
        self.last_commit = time.monotonic()

    def commit_due(self) -> bool:
        return self.dirty and time.monotonic() - self.last_commit >= MANIFEST_SECONDS

    def checkpoint_due(self) -> bool:
        waited = time.monotonic() - self.last_checkpoint
        return waited >= self.checkpoint_seconds and waited * CHECKPOINT_SHARE >= self.checkpoint_cost


class _ModuleWriter:
    """Keeps ``OUT/py/`` equal to a set of adaptations, one module each, rewriting only the
    modules whose code changes: a changed adaptation, and those whose options run it (their code
    inlines it). The index (``__init__.py``, to import the folder as a package) follows the set
    of modules with each manifest (``write_index``); ``finish`` writes it and ``adaptations.yaml``
    (at checkpoints and at the end)."""

    def __init__(
        self, out: Path, actions: Sequence[str], sim: dict, origin: dict, selection: dict[str, Any],
        generation: _Generation,
        path_of: Callable[[State, tuple[int, ...]], tuple[State, ...] | None],
    ) -> None:
        self.out = out
        self.generation = generation
        self.folder = out / "py"
        self.actions = tuple(actions)
        self.index = {name: i for i, name in enumerate(self.actions)}
        self.path_of = path_of  # the path an option expects, from its state and atomic actions
        self.sim = sim
        self.origin = origin
        self.selection = selection  # adaptations.yaml's
        self.wanted: dict[str, tuple[str, ...]] = {}  # context -> actions, as written
        self.files: dict[str, str] = {}  # context -> module file name
        self.index_stale = False  # a module was removed by forget(): the index still lists it

    def prepare(self) -> None:
        """An empty folder of modules; a folder autocop did not generate is never replaced, nor
        are the files of ``OUT`` that an online run did not write (``_check_takeover``)."""
        _check_takeover(self.out)
        folder = self.folder
        if folder.exists():
            if not folder.is_dir():
                raise AutocopError(f"{folder}: exists and is not a folder")
            index = folder / PYTHON.index_file
            if any(folder.iterdir()) and not _generated_index(folder):
                why = (f"{PYTHON.index_file} lacks the '{GENERATED_MARK}' mark" if index.exists()
                       else f"it has no {PYTHON.index_file}")
                raise AutocopError(
                    f"{folder}: exists and was not generated by autocop ({why}); choose a new or "
                    "empty --out folder"
                )
        self.generation.start()
        files = render(self._plan([], ()))
        atomic_replace_dir(folder, files)
        for name, text in files.items():
            self.generation.wrote(name, text)

    def _with_paths(self, adaptations: Sequence[Adaptation]) -> list[Adaptation]:
        """The adaptations with the paths their options expect (none where it is unknown: that
        module runs open-loop)."""
        in_force = {a.context: a.actions for a in adaptations}
        walked = []
        for a in adaptations:
            indices = _expand(a.actions, self.index, in_force, (a.context,))
            path = None if indices is None else self.path_of(a.state, indices)
            walked.append(dataclasses.replace(a, path=path or ()))
        return walked

    def _plan(self, adaptations: Sequence[Adaptation], only: Collection[str]) -> Any:
        document = AdaptationsFile(
            tuple(self._with_paths(adaptations)), self.actions, self.sim, "qtable.json", self.selection, self.origin
        )
        return plan(Source(self.out / "adaptations.yaml", document), PYTHON, self.origin, only=only)

    def _write_adaptations(self, adaptations: Sequence[Adaptation]) -> None:
        write_adaptations(
            self.out / "adaptations.yaml", adaptations, actions=self.actions, sim=self.sim,
            qtable="qtable.json", provenance=self.origin, selection=self.selection,
        )

    def write(self, adaptations: Iterable[Adaptation]) -> set[str]:
        """Bring the modules to ``adaptations``; the names of the files written or removed."""
        adaptations = list(adaptations)
        wanted = {a.context: a.actions for a in adaptations}
        if wanted == self.wanted:
            return set()
        touched = {c for c in wanted if self.wanted.get(c) != wanted[c]} | (set(self.wanted) - set(wanted))
        users: dict[str, list[str]] = {}  # context -> the adaptations whose options run it
        for context, actions in wanted.items():
            for action in actions:
                if action in touched or action in wanted:
                    users.setdefault(action, []).append(context)
        # to regenerate: the touched ones and, transitively, those that run one of them
        regenerate = _closure(touched, users.get) & wanted.keys()
        # to plan with them: every adaptation they run
        needed = _closure(regenerate, lambda context: [a for a in wanted.get(context, ()) if a in wanted])
        changed = set()
        if regenerate:
            subset = self._plan([a for a in adaptations if a.context in needed], regenerate)
            files = render(subset, with_index=False)
            for module in subset.modules:  # new code first, then the removals
                self._write(module.file_name, files[module.file_name])
                self.files[module.context] = module.file_name
                changed.add(module.file_name)
        for context in sorted(set(self.wanted) - set(wanted)):
            name = self.files.pop(context)
            self._remove(name)
            changed.add(name)
        if wanted.keys() != self.wanted.keys():
            self.index_stale = True  # written with the next manifest
        self.wanted = wanted
        return changed

    def _write(self, name: str, text: str) -> None:
        atomic_write_text(self.folder / name, text)
        self.generation.wrote(name, text)

    def _remove(self, name: str) -> None:
        (self.folder / name).unlink(missing_ok=True)
        self.generation.removed(name)

    def write_index(self, adaptations: Sequence[Adaptation]) -> None:
        self.index_stale = False
        full = self._plan(adaptations, ())  # every adaptation, no module: the index
        self._write(full.index.file_name, render(full)[full.index.file_name])

    def finish(self, adaptations: Sequence[Adaptation]) -> None:
        """The index of the modules in force, and ``adaptations.yaml`` with their values now."""
        self.write_index(adaptations)
        self._write_adaptations(self._with_paths(adaptations))

    def forget(self, context: str) -> None:
        """A module the runtime withdrew (it raised): remove its file."""
        self.wanted.pop(context, None)
        name = self.files.pop(context, None)
        if name is not None:
            self._remove(name)
            self.index_stale = True  # the next manifest's index lists what stays


def _generated_index(folder: Path) -> bool:
    """Whether ``folder`` holds a module index autocop generated (its mark in ``__init__.py``)."""
    try:
        return GENERATED_MARK in (folder / PYTHON.index_file).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError):
        return False


def _check_takeover(out: Path) -> None:
    """Refuse an ``OUT`` that holds a file a new run would replace (the trace, the learned files,
    the checkpoint, the manifest) unless it is an earlier online run's folder, as its manifest
    says: ``online -o .`` in a project must not overwrite the options.yaml, adaptations.yaml and
    qtable.json of ``mine`` and ``learn``, nor a ``generate`` folder's manifest. A folder of
    generated modules is refused too (an online run's ``py/``)."""
    if _generated_index(out):  # (an online run's py/, whose manifest is its parent's: a run inside it breaks that one)
        raise AutocopError(f"{out}: a folder of generated modules (its {PYTHON.index_file} is autocop's), which a "
                           "running system loads: give -o/--out a new folder, or an earlier online run's")
    found = [name for name in (*RUN_FILES, MANIFEST) if os.path.lexists(out / name)]
    if not found:
        return
    try:
        document = parse_document(out / MANIFEST, read_text(out / MANIFEST))
    except AutocopError:
        document = None
    provenance_ = document.get("provenance") if isinstance(document, dict) else None
    if isinstance(provenance_, dict) and provenance_.get("command") == "online":
        return
    raise AutocopError(
        f"{out}: holds {found[0]}, which an online run did not write (no {MANIFEST} of one): a run "
        "would replace it; give -o/--out a new folder, or an earlier online run's"
    )


def _closure(start: Iterable[str], following: Callable[[str], Iterable[str] | None]) -> set[str]:
    """``start`` and everything reachable from it through ``following``."""
    found, todo = set(), list(start)
    while todo:
        name = todo.pop()
        if name not in found:
            found.add(name)
            todo.extend(following(name) or ())
    return found


# ---- the timeline -------------------------------------------------------------------------------


def timeline_format(path: str | os.PathLike[str]) -> str:
    if os.fspath(path) == "-":  # standard output
        return "jsonl"
    suffix = Path(path).suffix.lower()
    if suffix in (".jsonl", ".ndjson"):
        return "jsonl"
    if suffix == ".csv":
        return "csv"
    raise AutocopError(f"{path}: unknown timeline format '{suffix}': expected a .jsonl or .csv file name")


def write_timeline(
    path: str | os.PathLike[str], records: Sequence[BatchRecord], summary: Mapping[str, Any], origin: Mapping[str, Any]
) -> None:
    """The timeline: a header line (schema, provenance), one line per batch, the summary last.

    JSONL: one object a line, the summary as ``{"summary": {...}}``. CSV: ``# {header}``, a
    header row, one row per batch (rates as ``METRIC_per_1000`` columns, events as JSON text),
    and ``# summary {...}`` as the last line.
    """
    fmt = timeline_format(path)
    head = {"schema": TIMELINE_SCHEMA, "provenance": dict(origin)}
    with atomic_open(path) as handle:
        if fmt == "jsonl":
            handle.write(_json(head))
            for record in records:
                handle.write(_json(record.document()))
            handle.write(_json({"summary": dict(summary)}))
            return
        import csv

        metrics = sorted({name for record in records for name in record.rates})
        writer = csv.writer(handle, lineterminator="\n")
        handle.write("# " + _json(head))
        writer.writerow(
            ["batch", "tick", "ticks", "decisions", "adaptations_executed", "adaptations", "goal_states",
             *(f"{name}_per_1000" for name in metrics), "events"]
        )
        for r in records:
            writer.writerow(
                [r.batch, r.tick, r.ticks, r.decisions, r.executed, r.adaptations,
                 json.dumps([list(s) for s in r.goal], separators=(",", ":")),
                 *(r.rates.get(name, "") for name in metrics),
                 json.dumps([e.document() for e in r.events], separators=(",", ":"))]
            )
        handle.write("# summary " + _json(dict(summary)))


def _json(document: Mapping[str, Any]) -> str:
    return json.dumps(document, separators=(",", ":"), ensure_ascii=False) + "\n"


# ---- Ctrl-C ------------------------------------------------------------------------------------


class StopRequest:
    """What Ctrl-C asked of the online loop: the first, to stop at the end of the batch
    (``after_batch``); a second, to end the batch at the next decision (``now``)."""

    __slots__ = ("after_batch", "now")

    def __init__(self) -> None:
        self.after_batch = False
        self.now = False


@contextmanager
def stop_on_interrupt(after: Any = None) -> Iterator[StopRequest]:
    """A `StopRequest` that SIGINT (Ctrl-C) and SIGTERM (a service manager's stop) set: the
    first sets ``after_batch``, a second ``now``. Neither raises, nor do later ones: the loop
    always ends with its files written. On leaving, the previous handlers are put back, or
    SIGINT's is ``after`` (``signal.SIG_IGN``: a command whose files are written ignores more
    Ctrl-C until it has exited). Only the main thread can receive signals; elsewhere nothing is
    installed."""
    stop = StopRequest()
    if threading.current_thread() is not threading.main_thread():
        yield stop
        return

    def handler(signum: int, frame: Any) -> None:
        stop.now = stop.after_batch
        stop.after_batch = True

    previous = signal.signal(signal.SIGINT, handler)
    previous_term = signal.signal(signal.SIGTERM, handler)
    try:
        yield stop
    finally:
        signal.signal(signal.SIGTERM, previous_term)
        signal.signal(signal.SIGINT, previous if after is None else after)


# ---- the loop ------------------------------------------------------------------------------


def default_out_dir(spec: str) -> Path:
    """``online/<sim>``, the simulator's name made safe as one folder name."""
    return Path("online") / (re.sub(r"[^A-Za-z0-9_.-]+", "_", spec).strip("._") or "sim")


def _check_checkpoint_seconds(seconds: float) -> None:
    if not seconds >= 0:  # NaN fails too (inf: never after the first)
        raise AutocopError(f"checkpoint_seconds: expected a number of seconds >= 0, got {seconds!r}")


def online(
    sim: str | Environment,
    steps: int,
    *,
    out: str | os.PathLike[str] | None = None,
    changes: Sequence[Change] = (),
    timeline: str | os.PathLike[str] | None = None,
    seed: int = 0,
    config: str | os.PathLike[str] | Mapping[str, Any] | None = None,
    params: OnlineParams = OnlineParams(),
    on_problem: Callable[[str], None] | None = warn,
    on_batch: Callable[[BatchRecord], None] | None = None,
    hyperparams_file: str | os.PathLike[str] | None = None,
    goals: Mapping[str, str] | None = None,
    checkpoint_seconds: float = CHECKPOINT_SECONDS,
    stop: StopRequest | None = None,
    keep_timeline: bool = True,
) -> OnlineResult:
    """Run ``sim`` (a simulator's name, or an environment object, as ``record`` takes them) online
    for ``steps`` ticks (the last decision completes) from ``reset(seed=seed)``: log, mine, learn
    and regenerate adaptations as it runs (module docstring). Writes ``out`` (default
    ``online/<sim>``): ``trace.jsonl``, ``py/`` (the modules in force), ``adaptations.yaml``,
    ``options.yaml`` (the options mined under the final goal), ``qtable.json``; and the timeline
    when ``timeline`` is given (.jsonl or .csv).

    ``on_problem(message)`` hears of every module that could not be loaded or that raised, and,
    before the run, of an environment whose seed does not fix its ticks (``sims.base.seed_problem``);
    ``on_batch(record)`` sees each timeline record as the loop runs. The hyperparameters
    ``params`` leaves None are ``hyperparams_file``'s, else the catalog's for the simulator
    (``OnlineParams.completed``); the file is an input of the provenance. ``goals`` (event ->
    rule) replace a Gymnasium environment's. ``checkpoint_seconds`` is the loop time between two
    checkpoints (what ``resume_online`` continues from) at least. ``stop``: the `StopRequest` of a
    ``stop_on_interrupt`` the caller entered (default: one of its own, from here to the end).
    ``keep_timeline=False``: the result's ``timeline`` is empty, and the loop keeps no record of
    its batches (``on_batch`` still sees each), so that its memory and its checkpoints do not
    grow with the run; a ``timeline`` file to write keeps them all the same (it is written at
    the end, from them).
    """
    params.check()  # what was given, before a hyperparameters file is read
    check_seed(seed)
    _check_checkpoint_seconds(checkpoint_seconds)
    given = None  # an environment object, completed
    if not isinstance(sim, str):
        if config is not None or goals:
            raise AutocopError("a config and goals apply to a simulator named by its spec, not to an environment object")
        given = environment(sim)
    params = params.completed(sim if given is None else given.spec, hyperparams_file)
    if isinstance(steps, bool) or not isinstance(steps, int) or steps < 1:
        raise AutocopError(f"steps: expected an integer >= 1, got {steps!r}")
    if timeline is not None:
        timeline_format(timeline)
    _check_changes(changes, steps)
    schedule = [c.document() for c in changes]
    if given is None:
        env = make(sim, config, schedule=schedule, **goal_params(sim, goals))
    else:
        env = given
        apply_schedule(env, schedule)
    tell_seed_problem(env, seed, on_problem)
    problems = [PYTHON.method_problem(a) for a in env.actions]
    if any(problems):
        bad = next(a for a, p in zip(env.actions, problems) if p)
        raise AutocopError(f"{env.spec}: action '{bad}' cannot be called by generated code: expected {problems[env.actions.index(bad)]}")
    out_dir = Path(out) if out is not None else default_out_dir(env.spec)
    described = env.describe()
    if params.decision_cost is None:  # η in force, for the provenance
        params = dataclasses.replace(params, decision_cost=default_decision_cost(env.spec))
    parameters: dict[str, Any] = {"sim": env.spec, "steps": steps, **dataclasses.asdict(params)}
    if changes:
        parameters["changes"] = [c.document() for c in changes]
    inputs = [config] if isinstance(config, (str, os.PathLike)) else []
    if hyperparams_file is not None:
        inputs.append(hyperparams_file)
    inputs += filter(None, [class_file(env.spec)])
    origin = provenance("online", inputs, parameters, seed)
    header = TraceHeader(
        sim=env.spec, params=described["params"], actions=list(env.actions),
        goal_states=[tuple(s) for s in env.goal_states()], provenance=origin,
    )
    # One run writes a folder at a time (another is refused at once: it would run as long).
    # Ctrl-C from here on stops the loop (at once if it comes before the first batch).
    with _interrupts(stop) as stop, output_lock(out_dir, wait=0), output_lock(out_dir / "py", wait=0):
        loop = _Loop(env, out_dir, params, seed, origin, described, on_problem, on_batch,
                     keep_timeline or timeline is not None)
        loop.generation.checkpoint_seconds = checkpoint_seconds
        loop.start()
        return _drive(loop, TraceWriter(out_dir / "trace.jsonl", header, in_place=True), timeline, stop)


def _check_changes(changes: Sequence[Change], steps: int) -> None:
    """A change must fall inside the run, and a parameter change once a tick: either mistake
    would otherwise be silent (the change never applied, or the last value taken)."""
    given: set[tuple[int, str]] = set()
    for change in changes:
        text = f"{change.tick}:{change.param}"
        if change.tick >= steps:
            raise AutocopError(f"--change {text}: expected a tick before the run's end (0..{steps - 1}), got {change.tick}")
        if (change.tick, change.param) in given:
            raise AutocopError(f"--change {text}: given twice; expected one value of a parameter a tick")
        given.add((change.tick, change.param))


def resume_online(
    out: str | os.PathLike[str],
    *,
    sim: str | None = None,
    timeline: str | os.PathLike[str] | None = None,
    on_problem: Callable[[str], None] | None = warn,
    on_batch: Callable[[BatchRecord], None] | None = None,
    checkpoint_seconds: float = CHECKPOINT_SECONDS,
    stop: StopRequest | None = None,
) -> OnlineResult:
    """Continue the online run of the folder ``out`` (killed, or stopped by Ctrl-C) from its
    last checkpoint, with its own parameters, to the ticks it was asked for: it ends with the
    same files, byte for byte, as the run would have written without the interruption (module
    docstring, "Durability"). ``sim``, when given, must be the run's simulator; a run of a
    class of the user's own needs it registered (``sims.import_class``, the CLI's ``--sim``)."""
    _check_checkpoint_seconds(checkpoint_seconds)
    out_dir = Path(out)
    if timeline is not None:
        timeline_format(timeline)
    with _interrupts(stop) as stop, output_lock(out_dir, wait=0), output_lock(out_dir / "py", wait=0):
        saved = _read_checkpoint(out_dir, sim)
        if timeline is not None and saved["loop"]["records"] is None:
            raise AutocopError(
                f"{out_dir}: the run was started without a timeline, so the records of its batches "
                "were not kept: resume it without one (the trace has every tick)")
        loop = _Loop.__new__(_Loop)
        loop.resume(out_dir, saved, on_problem, on_batch)
        loop.generation.checkpoint_seconds = checkpoint_seconds
        trace = saved["trace"]
        writer = TraceWriter(out_dir / "trace.jsonl", None, in_place=True, resume=(trace["bytes"], trace["rows"]))
        return _drive(loop, writer, timeline, stop)


@contextmanager
def _interrupts(stop: StopRequest | None) -> Iterator[StopRequest]:
    """The caller's stop flags, or those of a ``stop_on_interrupt`` of our own."""
    if stop is not None:
        yield stop
        return
    with stop_on_interrupt() as own:
        yield own


def _drive(loop: _Loop, writer: TraceWriter, timeline: str | os.PathLike[str] | None, stop: StopRequest) -> OnlineResult:
    """Run the loop to its end (or Ctrl-C) and write its final generation and the timeline."""
    parameters = loop.origin["parameters"]
    change_ticks = [change["tick"] for change in parameters.get("changes", ())]
    try:
        with OptionClock(interrupts=False) as loop.clock, writer:
            loop.run(parameters["steps"], writer, change_ticks, stop)
            return loop.finish(writer, timeline)
    finally:
        loop.runtime.close()


def _read_checkpoint(out: Path, sim: str | None) -> dict[str, Any]:
    """The state the last checkpoint of ``out`` saved, checked against the manifest (and the
    run's simulator against ``sim``, when given), with the trace it goes on: its header the
    checkpoint's (its digest), and at least as long."""
    manifest = out / MANIFEST
    if not out.is_dir():
        raise AutocopError(f"{out}: no such folder: nothing to resume")
    if not manifest.is_file():
        raise AutocopError(f"{out}: no {MANIFEST}: not the folder of an online run")
    document = parse_document(manifest, read_text(manifest))
    if not isinstance(document, dict) or document.get("schema") != MANIFEST_SCHEMA or not isinstance(
        document.get("provenance"), dict
    ) or document["provenance"].get("command") != "online" or not isinstance(document.get("files"), list):
        raise AutocopError(f"{manifest}: not the manifest of an online run")
    entry = next((e for e in document["files"] if isinstance(e, dict) and e.get("file") == RESUME_FILE), None)
    if entry is None:
        raise AutocopError(
            f"{out}: the run finished: nothing to resume" if document.get("final") else
            f"{out}: the run saved no checkpoint (it was killed before its first, or its state could not be "
            "saved): nothing to resume; run it again"
        )
    _check_run_sim(out, document["provenance"].get("parameters"), sim)
    _check_class_unchanged(document["provenance"])
    path = out / RESUME_FILE
    data = path.read_bytes() if path.is_file() else b""
    if hashlib.sha256(data).hexdigest() != entry.get("sha256"):
        raise AutocopError(f"{path}: missing or not the one {manifest} names: the folder cannot be resumed")
    saved = pickle.loads(data)
    saved["digest"] = entry["sha256"]
    header = saved["trace"].get("header")
    if header is None:
        raise AutocopError(f"{path}: a checkpoint of an earlier autocop, which did not record the trace's header: "
                           "the folder cannot be resumed; run it again")
    if "batches" not in saved["loop"]:
        raise AutocopError(f"{path}: a checkpoint of an earlier autocop, which did not count its batches: "
                           "the folder cannot be resumed; run it again")
    if saved.get("layout") != RESUME_LAYOUT:
        raise AutocopError(f"{path}: a checkpoint of an earlier autocop, which kept the loop's values in another layout: "
                           "the folder cannot be resumed; run it again")
    trace = out / "trace.jsonl"
    if trace.is_file() and _header_digest(trace, header["bytes"]) != header:  # first: an edit may shorten the file
        raise AutocopError(f"{trace}: line 1, the header, is not the one of the last checkpoint (edited since): the "
                           "resumed run would append its rows to the trace of another system; the folder cannot be resumed")
    if not trace.is_file() or trace.stat().st_size < saved["trace"]["bytes"]:
        raise AutocopError(f"{trace}: shorter than at the last checkpoint: the folder cannot be resumed")
    return saved


def _header_digest(trace: Path, length: int | None = None) -> dict[str, Any]:
    """The trace's first line, its header, as a checkpoint records it (its length in bytes and
    sha256), or, given its ``length``, as many bytes from the start: any edit of the line
    changes them (``online --resume`` would otherwise mix two systems' rows in one trace)."""
    with open(trace, "rb") as handle:
        head = handle.readline() if length is None else handle.read(length)
    return {"bytes": len(head), "sha256": hashlib.sha256(head).hexdigest()}


def _check_class_unchanged(origin: dict[str, Any]) -> None:
    """A run of a class of your own goes on only with the code it started with (the file its
    provenance lists): the checkpoint holds the class's objects, and what the class does makes
    the trace and the adaptations."""
    source = class_file(origin["parameters"]["sim"])
    if source is None:
        return
    recorded = {e.get("file"): e.get("sha256") for e in origin.get("inputs") or () if isinstance(e, dict)}
    if recorded.get(source.name) != sha256_file(source):
        raise AutocopError(f"{source}: not the code the run started with (its sha256 is not the one the run's "
                           "provenance lists): the resumed run would go on with another system; the folder cannot be "
                           "resumed")


def _check_run_sim(out: Path, parameters: Any, sim: str | None) -> None:
    """The checkpoint holds the simulator's objects: its class must be imported before it is
    read, and a class of the user's own only where the command line names it."""
    run_sim = parameters.get("sim") if isinstance(parameters, dict) else None
    if not isinstance(run_sim, str):
        raise AutocopError(f"{out / MANIFEST}: not the manifest of an online run (no parameters.sim)")
    if sim is not None and sim != run_sim:
        raise AutocopError(f"{out}: the run is of {run_sim}, not {sim}")
    problem = unregistered(run_sim)
    if problem is None:
        return
    if ":" in run_sim and not run_sim.startswith("gymnasium:"):
        raise AutocopError(f"{out}: the run is of {run_sim}, a class of your own: give --sim {run_sim} with --resume to import it")
    raise AutocopError(f"{out}: the run is of {run_sim}: expected {problem}")


class _Loop:
    """The state of one online run (see ``online``)."""

    def __init__(
        self, env: Any, out: Path, params: OnlineParams, seed: int, origin: dict, described: dict,
        on_problem: Callable[[str], None] | None, on_batch: Callable[[BatchRecord], None] | None,
        keep_timeline: bool = True,
    ) -> None:
        self.env = env
        self.out = out
        self.params = params = params.completed(env.spec)  # online() completed them; a loop built on its own too
        self.seed = seed
        self.origin = origin
        self.described = described
        self.on_batch = on_batch
        self._on_problem = on_problem
        self.actions = list(env.actions)
        self.index = {name: i for i, name in enumerate(self.actions)}
        self.table = QTable(self.actions)
        self.entries: dict[State, _StateEntry] = {}  # the agent's values of each state it has been in
        self.cost = params.decision_cost or 0.0  # resolved by online()
        self.agent = make_agent(env, _LearningAgent, self.table, self.entries, params.alpha, params.gamma, self.cost)
        self.values = _OptionValues(self.table, self.agent.entry, params.alpha)
        # the path each option expects (learning.path_finder), by start state and atomic actions
        self.find_path = path_finder(env, self._open_loop) if params.interrupt else None
        self.paths: dict[tuple[State, tuple[int, ...]], tuple[State, ...] | None] = {}
        self._judge()
        self.stopped_early = 0  # adaptations and tried options the interruption rule stopped
        self.generation = _Generation(out, origin, described["sim"])
        self.modules = _ModuleWriter(out, self.actions, described, origin, self._selection(), self.generation,
                                     self._path)
        self.clock = OptionClock(interrupts=False)  # replaced by the one the run enters
        self.stream = agent_stream(seed)  # the loop's own random numbers
        self.pending_events: list[AdaptationEvent] = []
        self.mine_params = MineParams(max_len=params.max_len, min_len=params.min_len, gamma=params.gamma)
        self.miner = self._new_miner()
        self.alternatives: dict[State, list[tuple[tuple[str, ...], tuple[int, ...]]]] = {}
        self.expansions = _Expansions(self.index)
        # selection's lists of each state's runnable contenders (_runnable), and what each
        # state's alternatives were made from
        self._runs: dict[State, tuple[str, list[tuple[tuple[str, ...], tuple[int, ...]]]]] = {}
        self._runs_generation = 0
        self._alternatives_of: dict[State, tuple[list, tuple[str, ...]]] = {}
        self.adaptations: dict[State, Adaptation] = {}  # what was generated, by state
        self._names: dict[State, str | None] = {}
        self._sort_keys: dict[State, tuple] = {}
        self._checked_in_force: dict[str, tuple[str, ...]] = {}  # options in force that run no withdrawn one
        # the rows being mined: the max_len rows before the batch (an occurrence may start
        # there), then the batch's
        self.window: list[LoggedRow] = []
        self.first_row = 0  # global index of window[0]
        self.unchecked_batches = 0  # batches since the runtime last checked the module folder
        self.tried: dict[int, tuple[str, ...]] = {}  # first row of a tried option -> the option
        self.rows_logged = 0
        # every batch's record (the timeline), or None when nothing asks for them: they are
        # about half a KB a batch, and a checkpoint pickles them all
        self.records: list[BatchRecord] | None = [] if keep_timeline else None
        self.batches = 0
        self.events: list[AdaptationEvent] = []
        self.decisions = self.executed = self.episodes = 0
        self.interrupted = False
        self.cut_short = False  # the last batch ended before its decisions (a second Ctrl-C)

    def start(self) -> None:
        """A new run: take over the folder (an empty py/), load nothing yet, and checkpoint the
        start (a run killed before its next checkpoint resumes from there)."""
        self.modules.prepare()
        self._open_runtime()
        self.resumed = False

    def _open_runtime(self) -> None:
        # The loop writes this folder: no manifest to check, and the modules it writes need no
        # child-process import (refresh(names)); hand edits found by refresh() do.
        self.runtime = AdaptationRuntime(self.modules.folder, self.agent, on_problem=self._problem, check_generation=False)

    # ---- checkpoints --------------------------------------------------------------------------
    # What a checkpoint saves (RESUME_FILE) is the whole state of the loop: every attribute but
    # those below (made again on resume), the agent's per-tick attributes, the module writer's
    # bookkeeping and the text of every file of py/, and how far the trace was written.

    _REMADE = frozenset({"agent", "runtime", "modules", "generation", "clock", "on_batch", "_on_problem", "find_path"})
    _AGENT = ("state", "ticks", "decision_ticks", "decision_reward", "decision_event", "episode_over",
              "terminated", "idle_calls")

    def _state(self, writer: TraceWriter) -> bytes:
        """The pickle of the loop's state, made in a forked child: pickling reads the objects'
        ``__dict__``, which in CPython makes every later attribute read of those objects slower
        (the simulator's, once a tick, by about a tenth of the loop); the child's copies take it."""
        trace = {"bytes": writer.bytes_written, "rows": writer.rows_written, "header": _header_digest(writer.path)}
        if not hasattr(os, "fork"):
            return self._pickle(trace)
        read_fd, write_fd = os.pipe()
        pid = fork_child()
        if pid == 0:  # the child: pickle, send (or say why not), end without running anything of the parent's
            status = 1
            try:
                os.close(read_fd)
                try:
                    data = memoryview(self._pickle(trace))
                    status = 0
                except Exception as exc:  # (an environment of your own may hold what pickle refuses)
                    data = memoryview(f"{type(exc).__name__}: {exc}".encode("utf-8", "replace"))
                while data:
                    data = data[os.write(write_fd, data):]
            finally:
                os._exit(status)
        os.close(write_fd)
        chunks = []
        with os.fdopen(read_fd, "rb") as pipe:
            while chunk := pipe.read(1 << 20):
                chunks.append(chunk)
        _, status = os.waitpid(pid, 0)
        data = b"".join(chunks)
        if os.waitstatus_to_exitcode(status) != 0 or not data:
            cause = data.decode("utf-8", "replace") if data else "the process saving it ended without a word"
            raise AutocopError(f"the loop's state could not be saved for --resume ({cause}): the environment must "
                               "pickle (a class of your own: no open file, lock or lambda among its attributes)")
        return data

    def _pickle(self, trace: dict[str, int]) -> bytes:
        values, miner, agent = self.values, self.miner, self.agent
        entry, occurrences = values._entry, miner.on_occurrences  # bound to this loop and agent
        values._entry = miner.on_occurrences = None  # type: ignore[assignment]
        try:
            state = {
                "loop": {k: v for k, v in vars(self).items() if k not in self._REMADE},
                "agent": {name: getattr(agent, name) for name in self._AGENT},
                "tick": {name: getattr(agent.tick, name) for name in _TickState.__slots__},
                "modules": {name: getattr(self.modules, name) for name in ("wanted", "files", "index_stale")},
                "py": dict(self.generation.modules),
                "learned": {name: self.generation.digests[name] for name in LEARNED_FILES},
                "trace": trace,
                "layout": RESUME_LAYOUT,
            }
            buffer = io.BytesIO()
            pickler = pickle.Pickler(buffer, protocol=pickle.HIGHEST_PROTOCOL)
            # a user's simulator may keep a RandomStream's random() alone (pickled where it
            # stands) or ticks' read-only infos, as the bundled ones do (they pickle theirs)
            pickler.dispatch_table = {**copyreg.dispatch_table, type(self.stream.random): reduce_random,
                                      types.MappingProxyType: reduce_info}
            pickler.dump(state)
            return buffer.getvalue()
        finally:
            values._entry, miner.on_occurrences = entry, occurrences

    def resume(
        self, out: Path, saved: dict[str, Any], on_problem: Callable[[str], None] | None,
        on_batch: Callable[[BatchRecord], None] | None,
    ) -> None:
        """This loop as the checkpoint ``saved`` left it: its state, a new agent on the saved
        simulator and values, py/ as it was, the modules loaded again."""
        vars(self).update(saved["loop"])
        self.on_batch, self._on_problem = on_batch, on_problem
        params = self.params
        agent = self.agent = make_agent(
            self.env, _LearningAgent, self.table, self.entries, params.alpha, params.gamma, self.cost
        )
        for name, value in saved["agent"].items():
            setattr(agent, name, value)
        for name, value in saved["tick"].items():
            setattr(agent.tick, name, value)  # the agent's act() holds this object
        agent.info = NO_INFO
        self.values._entry = agent.entry
        self.miner.on_occurrences = self._occurrences
        self.clock = OptionClock(interrupts=False)
        self.find_path = path_finder(self.env, self._open_loop) if params.interrupt else None  # a closure: made again
        self._judge()
        self.generation = _Generation(out, self.origin, self.described["sim"])
        self.modules = _ModuleWriter(
            out, self.actions, self.described, self.origin, self._selection(), self.generation, self._path
        )
        vars(self.modules).update(saved["modules"])
        atomic_replace_dir(self.modules.folder, saved["py"])
        for name, text in saved["py"].items():
            self.generation.wrote(name, text)
        # The checkpoint resumed from stays the folder's until the next one (a crash before it
        # resumes from it again), with the learned files it was written with, where they are
        # still those (a crash may have come in the middle of writing the next ones).
        self.generation.digests[RESUME_FILE] = saved["digest"]
        for name, digest in saved["learned"].items():
            if (out / name).is_file() and sha256_file(out / name) == digest:
                self.generation.digests[name] = digest
        self._open_runtime()
        self.resumed = True

    # ---- helpers --------------------------------------------------------------------------

    def _judge(self) -> None:
        """The agent's answer to its options' value hook: the atomic values it learns, with the
        selection margin of the last batch (open-loop without interruption)."""
        agent, values = self.agent, self.values
        agent.interruptible = self.find_path is not None
        if not agent.interruptible:
            return
        tick = agent.tick
        methods = {PYTHON.method_name(action): i for action, i in self.index.items()}

        def worth(method: str) -> bool:
            entry = tick.current  # the agent's entry of the state it is in
            # execution.worth_continuing(next value, best atomic value, margin), inlined: it is
            # asked before every step of every option
            return entry.values[methods[method]] >= entry.best - values.margin

        agent.worth_continuing = worth

    def _path(self, state: State, indices: tuple[int, ...]) -> tuple[State, ...] | None:
        """The path an option expects (None: unknown, or interruption off), cached."""
        key = (state, indices)
        if key not in self.paths:
            self.paths[key] = None if self.find_path is None else self.find_path(state, indices)
        return self.paths[key]

    def _problem(self, message: str) -> None:
        if self._on_problem is not None:
            self._on_problem(message)

    def _selection(self) -> dict[str, Any]:
        """adaptations.yaml's ``selection`` (``learning.selection_document``'s fields): the loop
        selects by value, and generate makes open-loop modules of a run without interruption."""
        selection = {"select": "best-value", "decision_cost": self.cost, "tolerance": self.params.tolerance}
        if not self.params.interrupt:
            selection["interrupt"] = False
        return selection

    def _open_loop(self, message: str) -> None:  # (the path finder's: a state it cannot start in)
        self._problem(f"{message}: their modules run open-loop")

    def _goal(self) -> Goal:
        return Goal(frozenset(tuple(s) for s in self.env.goal_states()), self.env.goal_event,
                    goal_at_termination(self.described))

    def _new_miner(self) -> IncrementalMiner:
        return IncrementalMiner(
            self._goal(), self.mine_params, sim=self.described, provenance=self.origin,
            on_occurrences=self._occurrences, remember_windows=True,
        )

    def _occurrences(self, found: list[tuple[State, tuple[str, ...]]], end_row: LoggedRow) -> None:
        """The occurrences the miner counted, ending at the row it is reading (shortest first):
        SMDP samples. The return of each is the previous one's, one row further back."""
        last = end_row.position - self.first_row
        end, terminated = end_row.next_state, end_row.done
        window, tried, offset = self.window, self.tried, self.first_row
        update, cost = self.values.update, self.cost
        # V(end) from the agent's entry of the end state (it has been there), read for each
        # sample: a sample's update may raise it
        here = self.entries[end]
        length, total, discount = 0, 0.0, 1.0  # the previous occurrence's
        for start, option in found:
            first = last - len(option) + 1
            if length and len(option) == length + 1:
                row = window[first]
                total = row.discounted + row.discount * total
                discount = row.discount * discount
            else:
                total, discount = 0.0, 1.0
                for row in window[first:last + 1]:
                    total += discount * row.discounted
                    discount *= row.discount
            length = len(option)
            if tried and tried.get(first + offset) == option:
                continue  # a tried option: its run was learned from when it ran
            target = smdp_target(total, discount, here.value, terminated, cost)
            update(start, option, target, True)

    # ---- deciding ----------------------------------------------------------------------------

    def run(self, steps: int, writer: TraceWriter, change_ticks: list[int], stop: StopRequest) -> None:
        agent = self.agent
        tick = agent.tick
        actions, n_actions = self.actions, len(self.actions)
        in_force = self.runtime.adaptations
        random = self.stream.random
        epsilon = self.params.epsilon
        batch_size = self.params.batch_size
        begin, tick_of = agent.begin_decision, agent.action_ticks
        gamma = self.params.gamma
        state = agent.state if self.resumed else agent.reset(self.seed)
        episode = self.episodes
        if not self.resumed:
            self._checkpoint(writer)  # the start: a run killed before the next resumes from here
        metrics = self.env.metrics
        while agent.ticks < steps and not stop.after_batch:
            rows: list[LoggedRow] = []
            add = rows.append
            metrics_before = metrics  # nothing ticks between two batches
            ticks_before = agent.ticks
            decisions = executed = 0
            logged = self.rows_logged
            while decisions < batch_size and agent.ticks < steps and not stop.now:
                decisions += 1
                t = agent.ticks
                loaded = in_force.get(state)
                begin()
                if loaded is None or random() < epsilon:
                    alternatives = self.alternatives.get(state) if loaded is not None else None
                    if loaded is None:
                        if random() < epsilon:
                            action = int(random() * n_actions)
                        else:
                            current = tick.current  # the agent's entry of `state`
                            best = current.best
                            if current.second < best:  # a single best action
                                action = current.best_at
                            else:
                                ties = [i for i, v in enumerate(current.values) if v == best]
                                action = ties[int(random() * len(ties))]
                    else:
                        action = int(random() * (n_actions + (len(alternatives) if alternatives else 0)))
                    if action < n_actions:
                        tick_of[action]()
                        reward = agent.decision_reward
                        add(_logged(LoggedRow, (t, episode, state, actions[action], reward, agent.state, agent.terminated,
                                                "atomic", agent.decision_event, 1, reward, gamma, logged + len(rows))))
                    else:
                        self._try(state, alternatives[action - n_actions], t, episode, rows)
                else:
                    discounted, discount = self._execute(loaded, state)
                    executed += 1
                    if agent.decision_ticks:
                        name = loaded.context.name
                        add(_logged(LoggedRow, (t, episode, state, name, agent.decision_reward, agent.state,
                                                agent.terminated, "adaptation:" + name, agent.decision_event,
                                                agent.decision_ticks, discounted, discount, logged + len(rows))))
                if agent.episode_over:
                    episode += 1
                    agent.reset()
                state = agent.state
            self.cut_short = decisions < batch_size and agent.ticks < steps
            self.decisions += decisions
            self.executed += executed
            self.episodes = episode
            writer.write_rows(rows)
            events = self._end_batch(rows, change_ticks, ticks_before)
            metrics = self.env.metrics
            record = BatchRecord(
                self.batches, agent.ticks, agent.ticks - ticks_before, decisions, executed,
                _rates(metrics, metrics_before, agent.ticks - ticks_before),
                tuple(sorted(self.miner.goal.states, key=repr)), len(in_force), tuple(events),
            )
            if self.records is not None:
                self.records.append(record)
            self.events.extend(events)
            self.batches += 1
            if self.generation.checkpoint_due():
                self._checkpoint(writer)
            elif self.generation.commit_due():
                if self.modules.index_stale:
                    self.modules.write_index(sorted(self.adaptations.values(), key=lambda a: self._sort_key(a.state)))
                self.generation.commit(writer, self.batches, final=False)
            if self.on_batch is not None:
                self.on_batch(record)
        self.interrupted = stop.after_batch

    def _execute(self, loaded: Any, state: State) -> tuple[float, float]:
        """Run an adaptation through the COP runtime and learn its value (SMDP); returns the
        discounted return of its ticks and γᵏ after them."""
        agent = self.agent
        tick = agent.tick
        tick.discounted, tick.discount, tick.recording = 0.0, 1.0, True  # agent.begin(), inline
        try:
            stopped = run_adaptation(loaded, agent, self.clock)
        except OPTION_FAILURES as exc:  # a broken variation: report it, withdraw it, keep the system going
            if from_simulator(exc):  # the simulator's doing, not the option's: the run ends
                raise
            self._withdraw_broken(loaded, self.clock.broken(exc) or "interrupted")
            return agent.end()
        if stopped is not None and not agent.episode_over:
            self.stopped_early += 1  # its value is that of the ticks it ran, ending where it stopped
        tick.recording = False  # agent.end(), inline
        discounted, discount = tick.discounted, tick.discount
        here = tick.current  # V of where the option ended: the agent's entry of its state
        # learning.smdp_target, inlined (once a decision): Σ γⁱ rᵢ − η + γᵏ V(s′), no bootstrap after a termination
        target = discounted - self.cost + (0.0 if agent.terminated else discount * here.value)
        self.values.update(state, loaded.actions, target, False)
        return discounted, discount

    def _try(self, state: State, option: tuple[tuple[str, ...], tuple[int, ...]], t: int, episode: int, rows: list) -> None:
        """Run a contending option one tick at a time (logged as atomic rows), by the rule the
        generated code follows (it stops where the world leaves its path), and learn from the
        ticks it ran."""
        agent = self.agent
        names, gamma, add = self.actions, self.params.gamma, rows.append
        tokens, indices = option
        index = self.rows_logged + len(rows)
        self.tried[index] = tokens
        path = self._path(state, indices)
        margin, tick = self.values.margin, agent.tick
        here = state
        agent.begin()
        for k, action in enumerate(indices):
            if k and path is not None:
                entry = tick.current  # the agent's entry of `here`
                if stop_reason(here, path[k], entry.values[action], entry.best, margin) is not None:
                    self.stopped_early += 1
                    break
            agent.begin_decision()
            agent.action_ticks[action]()
            reward = agent.decision_reward
            add(_logged(LoggedRow, (agent.ticks - 1, episode, here, names[action], reward, agent.state,
                                    agent.terminated, "atomic", agent.decision_event, 1, reward, gamma, index)))
            index += 1
            here = agent.state
            if agent.episode_over:
                break
        discounted, discount = agent.end()
        target = smdp_target(discounted, discount, agent.value(agent.state), agent.terminated, self.cost)
        self.values.update(state, tokens, target, False)

    def _withdraw_broken(self, loaded: Any, reason: str) -> None:
        event = self.runtime.withdraw(loaded.state, reason)
        self.values.banned.add((loaded.state, loaded.actions))
        self.values.contenders.get(loaded.state, set()).discard(loaded.actions)
        self.values.reshaped.add(loaded.state)
        self.adaptations.pop(loaded.state, None)
        self.modules.forget(loaded.name)
        if event is not None:
            self.pending_events.append(
                AdaptationEvent("withdrawn", loaded.name, loaded.actions, None, f"raised {reason}")
            )

    # ---- every batch -------------------------------------------------------------------------

    def _end_batch(self, rows: list[LoggedRow], change_ticks: list[int], ticks_before: int) -> list[AdaptationEvent]:
        events, self.pending_events = self.pending_events, []
        self.window.extend(rows)
        goal = self._goal()
        if goal.states == self.miner.goal.states:
            self._mine(rows)
        else:
            # Rows logged before the change are mined with the goal they were logged under.
            crossed = [t for t in change_ticks if ticks_before <= t <= self.agent.ticks]
            split = next((i for i, row in enumerate(rows) if row.t >= crossed[-1]), len(rows)) if crossed else 0
            self._mine(rows[:split])
            self.miner = self._new_miner()
            self.values.forget_all_but({s: a.actions for s, a in self.runtime.adaptations.items()})
            self._mine(rows[split:])
        self.rows_logged += len(rows)
        drop = len(self.window) - self.params.max_len
        if drop > 0:
            del self.window[:drop]
            self.first_row += drop
        self.tried = {i: o for i, o in self.tried.items() if i >= self.first_row}
        events.extend(self._select())
        return events

    def _mine(self, rows: Sequence[LoggedRow]) -> None:
        if rows:
            self.miner.feed(rows)

    def _select(self) -> list[AdaptationEvent]:
        """Selection for the states whose option values changed in this batch (the others keep
        what they have), then regeneration and hot reload of what changed."""
        values, table, index = self.values, self.table, self.index
        tolerance = self.params.tolerance
        margin = values.margin = selection_margin(table, tolerance)
        loaded = self.runtime.adaptations
        current = {state: adaptation.actions for state, adaptation in loaded.items()}
        expansions = self.expansions
        expansions.use({adaptation.name: adaptation.actions for adaptation in loaded.values()})
        evaluated = sorted(values.dirty, key=self._sort_key)
        values.dirty = set()
        # per state, the contenders it can run (in order) with their atomic actions
        runnable: dict[State, list[tuple[tuple[str, ...], tuple[int, ...]]]] = {}
        named: dict[str, State] = {}  # the evaluated states by context name
        for state in evaluated:
            values.rescan(state, current.get(state))
            own = self._name(state)
            if own is None:
                continue
            named[own] = state
            runnable[state] = self._runnable(state, own)
        winners: dict[State, Adaptation | None] = {}

        def winner_of(state: State) -> Adaptation | None:
            """Learning's selection rule for an evaluated state (asked only where it decides
            something: an adaptation in force that stays needs none)."""
            if state not in winners:
                runs, atomic, winner = runnable.get(state), table.atomic.get(state), None
                if runs and atomic is not None:
                    records = values.records[state]
                    candidates = [(option, records[option].count, records[option].q) for option, _ in runs]
                    best_atomic = max(atomic)
                    picked = choose_option(candidates, best_atomic)
                    if picked is not None:
                        actions, count, q = picked
                        winner = Adaptation(self._name(state), state, actions, q, best_atomic, count)
                winners[state] = winner
            return winners[state]

        why: dict[str, str] = {}
        chosen = {state: self.adaptations[state] for state in current if state in self.adaptations}
        for state in evaluated:
            actions = current.get(state)
            record = None if actions is None else values.records.get(state, {}).get(actions)
            if record is None:
                winner = winner_of(state)
                if winner is not None:
                    chosen[state] = winner
                continue
            q, count = record.q, record.count
            records = values.records[state]
            best = max([records[option].q for option, _ in runnable.get(state, ())], default=-math.inf)
            best = max(best, *table.atomic[state])
            if q >= best - 2 * margin:  # an adaptation in force stays within twice the margin
                chosen[state] = Adaptation(self._name(state), state, actions, q, max(table.atomic[state]), count)
                continue
            winner = winner_of(state)
            if winner is None:
                del chosen[state]
                why[self._name(state)] = f"no option is as good as the best atomic action (q {q:.4g} vs {best:.4g})"
            else:
                chosen[state] = winner
                why[winner.context] = f"a better option (q {winner.q:.4g} vs {q:.4g})"

        def winning(context: str | None) -> Adaptation | None:  # the reason of the others' events
            state = named.get(context or "")
            return None if state is None else winner_of(state)

        # An adaptation whose option runs a withdrawn one (or one in a cycle) goes with it. Whether
        # one does depends on the options in force alone: a set already checked needs no check.
        while True:
            in_force = {a.context: a.actions for a in chosen.values()}
            if in_force == self._checked_in_force:
                break
            broken = [s for s, a in chosen.items() if _expand(a.actions, index, in_force, (a.context,)) is None]
            if not broken:
                self._checked_in_force = in_force
                break
            for state in broken:
                why[chosen.pop(state).context] = "it runs an adaptation that was withdrawn"
        if values.carried:
            for state, actions in current.items():
                if state not in chosen or chosen[state].actions != actions:
                    values.left_force(state, actions)
        changed = self.modules.write(chosen.values())
        self.adaptations = chosen
        # The runtime checks the files the loop changed (its own: no child-process import), and
        # every few batches the whole folder, for edits made by hand (that stats every module:
        # it is not free).
        self.unchecked_batches += 1
        events = []
        if changed:
            events = [self._event(e, why, winning) for e in self.runtime.refresh(changed)]
        if self.unchecked_batches >= EXTERNAL_CHECK_BATCHES:
            self.unchecked_batches = 0
            events += [self._event(e, why, winning) for e in self.runtime.refresh()]
        # the alternatives tried where an adaptation is in force (all of them after a change,
        # since an option's expansion depends on the adaptations it runs)
        if events:
            expansions.use({adaptation.name: adaptation.actions for adaptation in loaded.values()})
            self.alternatives = {}
        for state in (loaded if events else evaluated):
            adaptation = loaded.get(state)
            if adaptation is None:
                self.alternatives.pop(state, None)
                continue
            runs = self._runnable(state, adaptation.name)
            # made again only from a new list of contenders, or for another option in force
            made = self._alternatives_of.get(state)  # (the contenders, the option in force) they were made for
            if made != (runs, adaptation.actions) or state not in self.alternatives:
                self.alternatives[state] = [(option, indices) for option, indices in runs if option != adaptation.actions]
                self._alternatives_of[state] = (runs, adaptation.actions)
        return events

    def _runnable(self, state: State, context: str) -> list[tuple[tuple[str, ...], tuple[int, ...]]]:
        """The contenders of ``state`` that its context can run (not banned), in order, with the
        atomic actions each runs; the same list as long as neither the state's contenders nor
        the adaptations in force (what options expand through) change."""
        values, expansions = self.values, self.expansions
        if self._runs_generation != expansions.generation:
            self._runs.clear()
            self._runs_generation = expansions.generation
        made_for, made = self._runs.get(state, (None, None))  # (the context, its list)
        if made_for == context and state not in values.reshaped:
            return made
        banned = values.banned
        runs = []
        for option in sorted(values.contenders.get(state, ())):
            if not (banned and (state, option) in banned):
                indices = expansions.of(option, context)
                if indices is not None:
                    runs.append((option, indices))
        self._runs[state] = (context, runs)
        values.reshaped.discard(state)
        return runs

    def _sort_key(self, state: State) -> tuple:
        """``state_sort_key`` of ``state``, cached (selection sorts the same few states every batch)."""
        key = self._sort_keys.get(state)
        if key is None:
            key = self._sort_keys[state] = state_sort_key(state)
        return key

    def _name(self, state: State) -> str | None:
        """The context name of ``state`` (cached), None for a state no context can be named after."""
        name = self._names.get(state, "")
        if name == "":
            name = self._names[state] = context_or_none(state)
        return name

    @staticmethod
    def _event(
        event: Any, why: Mapping[str, str], winning: Callable[[str | None], Adaptation | None]
    ) -> AdaptationEvent:
        # a module rewritten with the same option tokens runs other actions now (an adaptation
        # it runs changed) or was edited on disk: to the system, a replacement
        kind = {"loaded": "created", "reloaded": "replaced"}.get(event.kind, event.kind)
        reason = event.message if event.kind == "failed" else why.get(event.context or "")
        if reason is None:  # the reason of a winner is written only when its module changes
            winner = winning(event.context)
            reason = (
                "its module changed on disk" if winner is None
                else f"q {winner.q:.4g}, best atomic {winner.best_atomic_q:.4g}"
            )
        return AdaptationEvent(kind, event.context, event.old_actions, event.new_actions, reason)

    # ---- the end ------------------------------------------------------------------------------

    def _checkpoint(self, writer: TraceWriter, *, final: bool = False) -> list[Adaptation]:
        """Write the option set, the adaptations in force (with their values now), the Q-table
        and the index, then the manifest: a generation ``run``, ``evaluate`` and ``learn`` accept.
        Returns the adaptations in force."""
        started = time.monotonic()
        table, values = self.table, self.values
        in_force = []
        for state, adaptation in sorted(self.runtime.adaptations.items(), key=lambda item: state_sort_key(item[0])):
            record = values.records.get(state, {}).get(adaptation.actions)
            q, count = (0.0, 0) if record is None else (record.q, record.count)
            best_atomic = max(table.atomic.get(state) or [0.0])
            in_force.append(Adaptation(adaptation.name, state, adaptation.actions, q, best_atomic, count))
        write_options(self.out / "options.yaml", self.miner.snapshot())
        self.modules.finish(in_force)
        values.store()
        save_qtable(self.out / "qtable.json", table, sim=self.described, provenance=self.origin)
        generation = self.generation
        for name in LEARNED_FILES:
            generation.digests[name] = sha256_file(self.out / name)
        if final and not self.interrupted:  # a finished run has nothing to resume (and a pickle
            (self.out / RESUME_FILE).unlink(missing_ok=True)  # is not the same bytes twice)
            generation.digests.pop(RESUME_FILE, None)
        elif not (final and self.cut_short):  # a batch cut short resumes from the last checkpoint
            try:
                state = self._state(writer)
            except AutocopError:  # (an environment that does not pickle) the files written so far
                (self.out / RESUME_FILE).unlink(missing_ok=True)  # are a generation all the same,
                generation.digests.pop(RESUME_FILE, None)  # one there is no resuming from
                generation.commit(writer, self.batches, final=False)
                raise
            with atomic_open(self.out / RESUME_FILE, "wb") as handle:
                handle.write(state)
            generation.digests[RESUME_FILE] = hashlib.sha256(state).hexdigest()
        generation.commit(writer, self.batches, final=final)
        generation.last_checkpoint = time.monotonic()
        generation.checkpoint_cost = generation.last_checkpoint - started
        return in_force

    def finish(self, writer: TraceWriter, timeline: str | os.PathLike[str] | None) -> OnlineResult:
        """Write the final generation (options, adaptations with their final values, Q-table,
        index, manifest) and the timeline."""
        final = self._checkpoint(writer, final=True)
        result = OnlineResult(
            sim=self.env.spec, seed=self.seed, out_dir=self.out, ticks=self.agent.ticks,
            decisions=self.decisions, episodes=self.episodes if self.env.episodic else 0,
            batches=self.batches, executed=self.executed, in_force=tuple(final),
            events=tuple(self.events), metrics=dict(self.env.metrics), interrupted=self.interrupted,
            timeline=tuple(self.records or ()), stopped_early=self.stopped_early,
        )
        if timeline is not None:
            write_timeline(timeline, self.records, result.summary(), self.origin)
        return result
