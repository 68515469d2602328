"""Record a trace: train the atomic agent in a simulator and log every tick (docs/traces.md).

The trace IS the training run: the agent explores with epsilon (0.2 by default; the catalog's
value for the simulator from the command line) throughout, and every primitive action it takes
becomes a row. The header names the simulator and its parameters, its
actions and goal states, so that later commands need no flags to know the goal. The learned
atomic Q-table can be saved beside it (the atomic baseline). Both files are written atomically:
on an error or Ctrl-C nothing is left behind. They are one generation: the Q-table is written
after the trace and names it with its sha256 (``provenance.trace``), so a Q-table beside a
trace it was not recorded with (a record killed between the two) is refused by its readers.

For an environment autocop does not bundle, the trace is checked as it is written (each distinct
row once, as the writer first formats it): a transition (state, action, next state) seen with
different rewards means the reward depends on something the
state does not show (or is random), and options learned over such states may not repeat what
they earned; the summary warns about it.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from autocop_cli.agent import LONG_EPISODE, QParams, TrainResult, check_seed, hyperparams_for, save_qtable, train_atomic
from autocop_cli.errors import AutocopError, warn
from autocop_cli.fileio import input_entry, is_stdout, provenance
from autocop_cli.naming import action_warning
from autocop_cli.sims import BUNDLED, Environment, catalog, class_file, environment, goal_params, make, tell_seed_problem
from autocop_cli.states import state_text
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
    warnings: tuple[str, ...] = ()  # what the user should know about the trace

    def lines(self) -> list[str]:
        """The summary a user reads at the end of ``autocop record``."""
        what = f"{self.ticks} ticks"
        if self.episodes:
            what += f" in {self.episodes} episodes ({self.ticks / self.episodes:.1f} ticks per episode)"
        out = [f"recorded {self.sim}: {what} -> {self.trace}"]
        if self.qtable:
            out.append(f"atomic Q-table -> {self.qtable}")
        out.extend(f"  {name}: {_number(value)}" for name, value in self.metrics.items())
        successes = self.metrics.get("deliveries", self.metrics.get("successes"))
        if successes is not None and self.episodes:
            out.append(f"  success rate: {successes / self.episodes:.3f}")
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
    params: QParams | None = None,
    hyperparams_file: str | os.PathLike[str] | None = None,
    goals: Mapping[str, str] | None = None,
    on_problem: Callable[[str], None] | None = warn,
) -> RecordSummary:
    """Train the atomic agent in ``sim`` (a spec for ``sims.make`` with ``config``, or an
    environment) for ``steps`` ticks or ``episodes`` episodes from ``seed``, writing the trace
    to ``out_path`` (JSONL or CSV by suffix) and, with ``qtable_out``, the learned Q-table.

    ``progress(ticks, episodes)`` is called with the totals every few thousand ticks.
    ``on_problem(message)`` hears, before the run, of each action that generated code could not
    call (``naming.action_warning``), and while the run goes on, of an episode that has run
    ``LONG_EPISODE`` ticks without ending when the budget is in episodes and ``max_ticks`` unset.
    ``params`` default to the hyperparameters in force for the simulator (``hyperparams_file``,
    then the catalog: ``agent.hyperparams_for``); without ``steps`` and ``episodes`` the budget
    is the file's or the catalog's. ``goals`` (event -> rule) replace a Gymnasium environment's.
    """
    trace_format(out_path)  # an unknown suffix is an error before any work is done
    check_seed(seed)
    if not isinstance(sim, str) and config is not None:
        raise AutocopError("a config applies to a simulator named by its spec, not to an environment object")
    env = make(sim, config, **goal_params(sim, goals)) if isinstance(sim, str) else environment(sim)
    if on_problem is not None:  # now, not once generate refuses them after minutes of learning
        named = [action for action in env.actions if isinstance(action, str)]  # the writer refuses the others
        for warning in filter(None, map(action_warning, named)):
            on_problem(warning)
    tell_seed_problem(env, seed, on_problem)
    if params is None:
        params = hyperparams_for(env.spec, user_file=hyperparams_file)
    if steps is None and episodes is None:
        amount = catalog.budget(env.spec, "record", hyperparams_file)
        if not amount:
            raise AutocopError(f"give a number of ticks (steps=N) or of episodes (episodes=N): the catalog has no budget for {env.spec}")
        steps, episodes = amount.get("steps"), amount.get("episodes")
    described = env.describe()
    parameters: dict[str, Any] = {"sim": env.spec}
    parameters.update({k: v for k, v in (("steps", steps), ("episodes", episodes), ("max_ticks", max_ticks)) if v is not None})
    parameters.update(alpha=params.alpha, gamma=params.gamma, epsilon=params.epsilon,
                      epsilon_exploit=params.epsilon_exploit)
    if "schedule" in described:
        parameters["schedule"] = described["schedule"]
    inputs = [config] if isinstance(config, (str, os.PathLike)) else []
    if hyperparams_file is not None:
        inputs.append(hyperparams_file)
    inputs += filter(None, [class_file(env.spec)])
    origin = provenance("record", inputs, parameters, seed)
    header = TraceHeader(
        sim=env.spec,
        params=described["params"],
        actions=list(env.actions),
        goal_states=[tuple(s) for s in env.goal_states()],
        provenance=origin,
    )
    check = None if env.spec in BUNDLED else RewardCheck()
    with TraceWriter(out_path, header) as writer:
        log = writer.tick_logger(env.actions, on_new_row=None if check is None else check.see)
        if episodes is not None and max_ticks is None and on_problem is not None:
            progress = LongEpisodeWatch(progress, on_problem)
        result = train_atomic(
            env, steps=steps, episodes=episodes, params=params, seed=seed, max_ticks=max_ticks,
            on_ticks=log, progress=progress,
        )
    if qtable_out is not None:  # last, naming the trace: the two are one generation
        stamp = origin if is_stdout(out_path) else {**origin, "trace": input_entry(out_path)}
        save_qtable(qtable_out, result.agent.table, sim=described, provenance=stamp)
    warnings = () if check is None else tuple(filter(None, [check.warning()]))
    return _summary(env, out_path, qtable_out, result, warnings)


class LongEpisodeWatch:
    """A progress callback that also tells ``warn``, once, of an episode that has run
    ``LONG_EPISODE`` ticks: an environment whose episodes never end would otherwise keep
    ``record --episodes`` running without a word. It sees the totals every few thousand ticks,
    so it costs the loop nothing."""

    __slots__ = ("progress", "warn", "episodes", "episode_start", "warned")

    def __init__(self, progress: Callable[[int, int], None] | None, warn: Callable[[str], None]) -> None:
        self.progress = progress
        self.warn = warn
        self.episodes = 0  # the episodes ended at the last report
        self.episode_start = 0  # the tick at which one was last seen to end (a bound on the current one's start)
        self.warned = False

    def __call__(self, ticks: int, episodes: int) -> None:
        if episodes != self.episodes:
            self.episodes, self.episode_start = episodes, ticks
        elif not self.warned and ticks - self.episode_start >= LONG_EPISODE:
            self.warned = True
            self.warn(f"episode {episodes + 1} has run over {LONG_EPISODE:,} ticks without ending: "
                      "if this environment's episodes never end, stop (Ctrl-C: nothing is written) "
                      "and record again with max_ticks=N to truncate each after N ticks, or with "
                      "steps=N")
        if self.progress is not None:
            self.progress(ticks, episodes)


class RewardCheck:
    """Whether the states of a trace determine its rewards: the first reward of each transition
    (state, action, next state), and the transitions met again with another one. It is told
    of each distinct row as the writer first writes it (``tick_logger(on_new_row=...)``), in
    order, which finds the same transitions and the same first example as every tick would."""

    def __init__(self) -> None:
        self.first: dict[tuple, float] = {}
        self.differing: dict[tuple, tuple[float, float]] = {}

    def see(self, state: Any, action: str, reward: float, next_state: Any) -> None:
        key = (state, action, next_state)
        seen = self.first.setdefault(key, reward)
        if seen != reward and key not in self.differing:
            self.differing[key] = (seen, reward)

    def warning(self) -> str | None:
        if not self.differing:
            return None
        (state, action, next_state), (one, other) = next(iter(self.differing.items()))
        return (
            f"{len(self.differing)} of {len(self.first)} transitions gave different rewards, e.g. "
            f"{state_text(state)} --{action}--> {state_text(next_state)} gave {one:g} and {other:g}: the "
            "state does not show everything the reward depends on (or the reward is random), so "
            "an option may not earn again what it earned in the trace"
        )


def _summary(env: Environment, out_path: Any, qtable_out: Any, result: TrainResult,
             warnings: tuple[str, ...] = ()) -> RecordSummary:
    return RecordSummary(
        sim=env.spec,
        trace=Path(out_path).name,
        qtable=None if qtable_out is None else Path(qtable_out).name,
        ticks=result.ticks,
        episodes=result.episodes,
        metrics=dict(result.metrics),
        warnings=warnings,
    )
