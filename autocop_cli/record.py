"""Record a trace: train the atomic agent in a simulator and log every tick (SPEC §4).

The trace IS the training run: the agent explores with epsilon 0.2 throughout, and every
primitive action it takes becomes a row. The header names the simulator and its parameters, its
actions and goal states, so that later commands need no flags to know the goal. The learned
atomic Q-table can be saved beside it (the atomic baseline). Both files are written atomically:
on an error or Ctrl-C nothing is left behind. They are one generation: the Q-table is written
after the trace and names it with its sha256 (``provenance.trace``), so a Q-table beside a
trace it was not recorded with (a record killed between the two) is refused by its readers.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from autocop_cli.agent import QParams, TrainResult, save_qtable, train_atomic
from autocop_cli.errors import AutocopError
from autocop_cli.fileio import input_entry, is_stdout, provenance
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
    with TraceWriter(out_path, header) as writer:
        result = train_atomic(
            env, steps=steps, episodes=episodes, params=params, seed=seed, max_ticks=max_ticks,
            on_tick=writer.tick_logger(env.actions), progress=progress,
        )
    if qtable_out is not None:  # last, naming the trace: the two are one generation
        stamp = origin if is_stdout(out_path) else {**origin, "trace": input_entry(out_path)}
        save_qtable(qtable_out, result.agent.table, sim=described, provenance=stamp)
    return _summary(env, out_path, qtable_out, result)


def _summary(env: Environment, out_path: Any, qtable_out: Any, result: TrainResult) -> RecordSummary:
    return RecordSummary(
        sim=env.spec,
        trace=Path(out_path).name,
        qtable=None if qtable_out is None else Path(qtable_out).name,
        ticks=result.ticks,
        episodes=result.episodes,
        metrics=dict(result.metrics),
    )
