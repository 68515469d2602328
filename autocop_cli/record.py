"""Record a trace: train the atomic agent in a simulator and log every tick (SPEC §4).

The trace IS the training run: the agent explores with epsilon 0.2 throughout, and every
primitive action it takes becomes a row. The header names the simulator and its parameters, its
actions and goal states, so that later commands need no flags to know the goal. The learned
atomic Q-table can be saved beside it (the atomic baseline). Both files are written atomically:
on an error or Ctrl-C nothing is left behind.
"""

from __future__ import annotations

import json
import os
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TextIO

from autocop_cli.agent import QParams, TrainResult, save_qtable, train_atomic
from autocop_cli.errors import AutocopError
from autocop_cli.fileio import atomic_open, provenance
from autocop_cli.sims import Environment, make
from autocop_cli.traces import TraceHeader, TraceWriter
from autocop_cli.traces.writer import trace_format


@dataclass(frozen=True)
class RecordSummary:
    sim: str
    trace: str  # file name
    qtable: str | None
    ticks: int  # = rows = decisions: every atomic decision is one tick
    episodes: int  # episodes ended (0 for a continuing task)
    metrics: dict[str, float]

    def lines(self) -> list[str]:
        """The summary a user reads at the end of ``autocop record``."""
        what = f"{self.ticks} ticks"
        if self.episodes:
            what += f" in {self.episodes} episodes ({self.ticks / self.episodes:.1f} ticks per episode)"
        out = [f"recorded {self.sim}: {what} -> {self.trace}"]
        if self.qtable:
            out.append(f"atomic Q-table -> {self.qtable}")
        out.extend(f"  {name}: {_number(value)}" for name, value in self.metrics.items())
        if "deliveries" in self.metrics and self.episodes:
            out.append(f"  success rate: {self.metrics['deliveries'] / self.episodes:.3f}")
        return out


def _number(value: float) -> str:
    return f"{value:g}" if isinstance(value, float) else str(value)


def record(
    sim: str | Environment,
    out_path: str | os.PathLike[str],
    *,
    steps: int | None = None,
    episodes: int | None = None,
    seed: int = 0,
    config: str | os.PathLike[str] | Mapping[str, Any] | None = None,
    qtable_out: str | os.PathLike[str] | None = None,
    max_ticks: int | None = None,
    progress: Callable[[int, int], None] | None = None,
    params: QParams = QParams(),
) -> RecordSummary:
    """Train the atomic agent in ``sim`` (a spec for ``sims.make`` with ``config``, or an
    environment) for ``steps`` ticks or ``episodes`` episodes from ``seed``, writing the trace
    to ``out_path`` (JSONL or CSV by suffix) and, with ``qtable_out``, the learned Q-table.

    ``progress(ticks, episodes)`` is called with the totals every few thousand ticks.
    """
    trace_format(out_path)  # an unknown suffix is an error before any work is done
    if not isinstance(sim, str) and config is not None:
        raise AutocopError("a config applies to a simulator named by its spec, not to an environment object")
    env = make(sim, config) if isinstance(sim, str) else sim
    described = env.describe()
    parameters: dict[str, Any] = {"sim": env.spec}
    parameters.update({k: v for k, v in (("steps", steps), ("episodes", episodes), ("max_ticks", max_ticks)) if v is not None})
    parameters.update(alpha=params.alpha, gamma=params.gamma, epsilon=params.epsilon)
    if "schedule" in described:
        parameters["schedule"] = described["schedule"]
    inputs = [config] if isinstance(config, (str, os.PathLike)) else []
    origin = provenance("record", inputs, parameters, seed)
    header = TraceHeader(
        sim=env.spec,
        params=described["params"],
        actions=list(env.actions),
        goal_states=[tuple(s) for s in env.goal_states()],
        provenance=origin,
    )
    def train(on_tick: Callable[..., None]) -> TrainResult:
        result = train_atomic(
            env, steps=steps, episodes=episodes, params=params, seed=seed, max_ticks=max_ticks,
            on_tick=on_tick, progress=progress,
        )
        if qtable_out is not None:  # inside the trace's block: a failure here leaves no trace
            save_qtable(qtable_out, result.agent.table, sim=described, provenance=origin)
        return result

    if trace_format(out_path) == "jsonl":
        with atomic_open(out_path) as handle:
            rows = JsonlRows(handle, header, env.actions)
            result = train(rows.on_tick)
            rows.flush()
    else:
        with TraceWriter(out_path, header) as writer:
            result = train(_csv_rows(writer, env.actions))
    return _summary(env, out_path, qtable_out, result)


class JsonlRows:
    """Trace rows as JSONL, the text ``TraceWriter`` writes, at the recorder's speed.

    Everything in a row but ``t`` and ``episode`` is a function of the transition (state,
    action, reward, next state, done), and a run repeats the same few hundred transitions, so
    that text is formatted once per distinct transition and cached (cleared when it grows past
    ``CACHE_LIMIT`` entries, for rewards that never repeat); a row with a goal event is keyed by
    its event too. ``on_tick`` is a ``train_atomic`` callback; call ``flush()`` at the end. As
    with ``TraceWriter``, a state variable keeps one type through a trace (``1 == True``).
    """

    CACHE_LIMIT = 100_000

    def __init__(self, handle: TextIO, header: TraceHeader, actions: list[str]) -> None:
        self._handle = handle
        self._actions = [json.dumps(a, ensure_ascii=False) for a in actions]
        self._tails: dict[tuple, str] = {}
        self._lines: list[str] = []
        handle.write(json.dumps(header.to_document(), separators=(",", ":")) + "\n")
        self.on_tick = self._make_on_tick()

    def _make_on_tick(self) -> Callable[..., None]:
        tails = self._tails
        append = self._lines.append
        flush = self.flush
        tail_of = self._tail

        def on_tick(t: int, episode: int, state: Any, action: int, reward: float,
                    next_state: Any, terminated: bool, info: Mapping[str, Any]) -> None:
            if info:
                key = (state, action, reward, next_state, terminated, info.get("goal_event"))
            else:
                key = (state, action, reward, next_state, terminated, None)
            tail = tails.get(key)
            if tail is None:
                tail = tail_of(key)
            append(f'{{"t":{t},"episode":{episode}{tail}')
            if not t & 8191:
                flush()

        return on_tick

    def _tail(self, key: tuple) -> str:
        state, action, reward, next_state, terminated, event = key
        value = float(reward)
        if value - value != 0.0:
            raise AutocopError(f"trace reward {reward!r}: expected a finite number")
        tail = (
            f',"state":{_state_json(state)},"action":{self._actions[action]},"reward":{value!r},'
            f'"next_state":{_state_json(next_state)},"done":{"true" if terminated else "false"}'
        )
        if event is not None:
            tail += f',"event":{json.dumps(event, ensure_ascii=False)}'
        if len(self._tails) >= self.CACHE_LIMIT:
            self._tails.clear()
        tail = self._tails[key] = tail + "}\n"
        return tail

    def flush(self) -> None:
        self._handle.write("".join(self._lines))
        self._lines.clear()


def _state_json(state: Any) -> str:
    if not isinstance(state, tuple) or not all(
        isinstance(v, (int, str)) and type(v).__module__ == "builtins" for v in state
    ):
        raise AutocopError(f"trace state {state!r}: expected a tuple of Python ints, booleans or strings")
    return json.dumps(list(state), separators=(",", ":"), ensure_ascii=False)


def _csv_rows(writer: TraceWriter, actions: list[str]) -> Callable[..., None]:
    write = writer.write_fields

    def on_tick(t: int, episode: int, state: Any, action: int, reward: float,
                next_state: Any, terminated: bool, info: Mapping[str, Any]) -> None:
        write(t, episode, state, actions[action], reward, next_state, terminated, event=info.get("goal_event"))

    return on_tick


def _summary(env: Environment, out_path: Any, qtable_out: Any, result: TrainResult) -> RecordSummary:
    return RecordSummary(
        sim=env.spec,
        trace=Path(out_path).name,
        qtable=None if qtable_out is None else Path(qtable_out).name,
        ticks=result.ticks,
        episodes=result.episodes,
        metrics=dict(result.metrics),
    )
