"""The control loop of a running system with adaptations (docs/commands/run.md).

At each decision point: if the current state has an adaptation, activate its context, call
``agent.option()`` (the behavioral variation, through the COP runtime) and deactivate it;
otherwise take one atomic action of the learned atomic policy (greedy on the Q-table, epsilon
0.001, ties and exploration from the agent's own seeded stream, independent of the simulator's).
A decision that runs an adaptation takes as many ticks as its option ran actions: the option
stops early where the world leaves its path (``autocop_cli.execution``), and the next decision is
an ordinary one of the system. The agent answers the options' value hook from the Q-table's
atomic values with the selection margin (``agent.selection_margin``, tolerance 0.05), unless
the run is open-loop (``interrupt=False``). The run counts the interruptions (by the step they
happened at) and, separately, the simulator's violations during adaptations and during atomic
decisions.

The folder of adaptations is checked for changed files every ``check_every`` decisions (a
``stat`` per file; see ``benchmarks/runtime_overhead.py`` for what that costs), so a module
regenerated while the loop runs is in force from the next check on, without a restart. By
default every ``DEFAULT_CHECK_EVERY`` decisions, paced (``_FolderWatch``): a check waits, after
the one before, at least ``CHECK_SPACING`` times what that one cost, so checks take at most
about 1/``CHECK_SPACING`` of the run however large the folder (a stat per file of 18,000
modules is about 150 ms).

An adaptation is code the system did not write: whatever its ``option()`` raises (an exception,
``SystemExit``, a ``KeyboardInterrupt`` that is not the user's Ctrl-C, an ``OptionOverrun`` when
it runs past its tick budget or, pure computation that never calls an action, past
``OPTION_SECONDS``) withdraws it, is reported, and the loop goes on.
"""

from __future__ import annotations

import math
import os
import signal
import textwrap
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from autocop_cli.agent import LONG_EPISODE, AtomicAgent, QParams, QTable, agent_stream, check_seed, load_qtable, selection_margin
from autocop_cli.errors import AutocopError, warn
from autocop_cli.execution import NOT_WORTH_IT, Interruption
from autocop_cli.fileio import (
    atomic_write_text, check_generation_of, dump_json, generated_by, provenance, recorded_max_ticks, sha256_file,
)
from autocop_cli.runtime.actuator import TICK_CODES, Agent, OptionOverrun, make_agent
from autocop_cli.runtime.loader import IMPORT_TIMEOUT, AdaptationRuntime, LoadedAdaptation, ReloadEvent
from autocop_cli.sims import class_changed_since, class_file, environment
from autocop_cli.sims.base import from_simulator, metric_reader, names_goal
from autocop_cli.states import check_states_like

State = tuple[int | bool | str, ...]

DEFAULT_CHECK_EVERY = 500
CHECK_SPACING = 20  # a paced check waits at least this many times the last check's cost
LONG_EPISODE_CHECK = 1000  # decisions between two looks at the length of the current episode
OPTION_SECONDS = 2.0  # wall-clock budget of an option()'s own computing, between two of its actions
DEFAULT_DECISIONS = 8000  # the paper's driving run
DEFAULT_EPISODES = 600  # the paper's warehouse evaluation
RUN_SCHEMA = "autocop/run@1"
# Counters also reported per 1000 ticks for a continuing task (the arms of an evaluation run
# different numbers of ticks in the same number of decisions).
PER_1000_TICKS = ("interventions", "crashes", "wrong_lane", "over_limit", "too_slow")
# The simulator's counters told apart by what was in control when they happened.
BY_CHOOSER = ("crashes",)
INTERRUPT_TOLERANCE = 0.05  # learning's default selection tolerance: the value hook's margin


@dataclass(frozen=True)
class Decision:
    """One decision point, as the online loop logs it (an adaptation is one row)."""

    episode: int
    state: State
    action: str  # the atomic action's name, or the context name of the adaptation
    reward: float  # the plain sum of the rewards of its ticks
    next_state: State
    done: bool  # the episode terminated
    ticks: int
    source: str  # "atomic" or "adaptation:Context_..."
    event: str | None


@dataclass(frozen=True)
class RunResult:
    """What a run did: decisions, ticks, adaptations executed, interventions, the sim's metrics."""

    sim: str
    seed: int | None
    decisions: int
    ticks: int
    adaptations: int  # decisions that executed an adaptation
    interventions: int  # decisions taken in a state whose goal is not met
    episodes: int  # episodes ended (terminated or truncated); 0 for a continuing task
    episodic: bool
    metrics: dict[str, float] = field(default_factory=dict)  # the simulator's, over the run
    reloads: tuple[ReloadEvent, ...] = ()
    total_reward: float = 0.0  # the plain sum of every tick's reward
    successes: int = 0  # episodes that terminated at a goal (a goal event or a goal state)
    goal_reached: bool = False  # a goal event fired or a goal state was reached at a decision's end
    notes: tuple[str, ...] = ()  # what was simulated, when the user should know it
    interruptions: int = 0  # adaptations that stopped before their end (the episode went on)
    value_stops: int = 0  # of which the value check stopped
    interrupted_at: dict[int, int] = field(default_factory=dict)  # step (actions run) -> count
    in_adaptations: dict[str, float] = field(default_factory=dict)  # BY_CHOOSER counters in adaptations

    def figures(self) -> dict[str, float]:
        """The run in numbers: counts, the simulator's metrics, then rates (per episode for an
        episodic task, per 1000 ticks for a continuing one)."""
        ticks = self.ticks
        figures: dict[str, float] = {
            "decisions": self.decisions,
            "actions": ticks,
            "adaptations": self.adaptations,
            "interventions": self.interventions,
            "actions_per_decision": ticks / self.decisions,
            "return": self.total_reward,
        }
        metrics = {k: v for k, v in self.metrics.items() if k not in ("ticks", "episodes")}
        if self.episodic:
            episodes = self.episodes
            figures["episodes"] = episodes
            figures["return_per_episode"] = self.total_reward / episodes if episodes else math.nan
            figures["successes"] = self.successes
            figures["success_rate"] = self.successes / episodes if episodes else math.nan
            figures["decisions_per_episode"] = self.decisions / episodes if episodes else math.nan
            figures["ticks_per_episode"] = ticks / episodes if episodes else math.nan
        else:
            figures["return_per_tick"] = self.total_reward / ticks
            figures["decisions_per_1000_ticks"] = 1000.0 * self.decisions / ticks
        figures.update(metrics)
        if not self.episodic:
            for name in PER_1000_TICKS:
                if name in figures:
                    figures[f"{name}_per_1000_ticks"] = 1000.0 * figures[name] / ticks
        figures.update(self.interruption_figures())
        return figures

    def interruption_figures(self) -> dict[str, float]:
        """Interrupted executions (their count, per 1000 ticks, their share of the adaptations
        executed, how many the value check stopped) and the simulator's violations split by what
        was in control: ``crashes_in_adaptations`` + ``crashes_in_atomic`` = ``crashes``."""
        figures: dict[str, float] = {
            "interruptions": self.interruptions,
            "interruptions_per_1000_ticks": 1000.0 * self.interruptions / self.ticks,
            "interrupted_share": self.interruptions / self.adaptations if self.adaptations else 0.0,
            "value_stops": self.value_stops,
        }
        for name in BY_CHOOSER:
            if name in self.metrics:
                during = self.in_adaptations.get(name, 0)
                figures[f"{name}_in_adaptations"] = during
                figures[f"{name}_in_atomic"] = self.metrics[name] - during
        return figures

    def lines(self) -> list[str]:
        """The summary ``autocop run`` prints."""
        figures = self.figures()
        head = (f"{self.decisions} decisions, {self.ticks} ticks ({figures['actions_per_decision']:.3g} a decision), "
                f"{self.adaptations} adaptations executed, {self.interventions} interventions")
        if self.episodic:
            head += f", {self.episodes} episodes"
        shown = ("decisions", "actions", "adaptations", "interventions", "actions_per_decision", "episodes")
        if not self.goal_reached:  # an environment that names no goal has no success to count
            shown += ("successes", "success_rate")
        shown += tuple(self.interruption_figures())  # on a line of their own, below
        rest = [k for k in figures if k not in shown]
        lines = [head, *textwrap.wrap("  ".join(f"{k} {_short(figures[k])}" for k in rest), 100)]
        if self.adaptations:
            line = (f"{self.interruptions} adaptations interrupted ({self.value_stops} by the value check)"
                    + "".join(f", {count} at step {step}" for step, count in sorted(self.interrupted_at.items())))
            split = [f"{name} {_short(figures[f'{name}_in_adaptations'])}/{_short(figures[f'{name}_in_atomic'])}"
                     for name in BY_CHOOSER if f"{name}_in_adaptations" in figures]
            lines += textwrap.wrap(line + ("; in adaptations/atomic: " + ", ".join(split) if split else ""), 100)
        lines += [f"{e.kind} {e.file}" + (f" ({e.message})" if e.message else "") for e in self.reloads]
        lines += [f"note: {note}" for note in self.notes]
        return lines

    def document(self, origin: dict[str, Any]) -> dict[str, Any]:
        """The ``autocop/run@1`` JSON of ``autocop run --json``."""
        return {
            "schema": RUN_SCHEMA,
            "provenance": origin,
            "sim": self.sim,
            "seed": self.seed,
            "figures": {k: (None if isinstance(v, float) and math.isnan(v) else v) for k, v in self.figures().items()},
            "interrupted_at": {str(step): count for step, count in sorted(self.interrupted_at.items())},
            "reloads": [
                {k: (list(v) if isinstance(v, tuple) else v) for k, v in vars(e).items() if v is not None}
                for e in self.reloads
            ],
            "notes": list(self.notes),
        }


def _short(value: float) -> str:
    return str(int(value)) if float(value).is_integer() else f"{value:.4g}"


def episode_cap(env: Any, table: QTable, max_ticks: int | None) -> int | None:
    """The ticks after which a run truncates each episode: ``max_ticks`` when given, else, for an
    episodic task, the cap its Q-table was learned (or recorded) with, so that the system runs
    as it learned; None: the episodes end by themselves."""
    if max_ticks is not None or not env.episodic:
        return max_ticks
    return recorded_max_ticks(table.provenance)


def cap_note(cap: int, qtable_path: Path | str) -> str:
    """What a run whose episode cap came from its Q-table says about it."""
    return f"each episode was truncated after {cap:,} ticks, the cap {qtable_path} was learned with (--max-ticks)"


def find_qtable(adaptations_dir: str | os.PathLike[str]) -> Path:
    """The Q-table saved with a folder of generated adaptations: ``DIR/qtable.json`` or
    ``DIR/../qtable.json`` (``generated/driving/py`` -> ``generated/driving/qtable.json``)."""
    folder = Path(adaptations_dir)
    for candidate in (folder / "qtable.json", folder.parent / "qtable.json"):
        if candidate.is_file():
            return candidate
    raise AutocopError(
        f"{folder}: no qtable.json in this folder or the one above it; give the atomic "
        "policy's Q-table with --qtable FILE"
    )


def module_folder(adaptations_dir: str | os.PathLike[str]) -> Path:
    """The folder of Python modules: ``DIR/py`` when DIR is a ``generated/<sim>`` folder, else DIR
    (a folder of modules). A folder of ``learn``'s outputs whose modules were not generated yet
    is an error: taken for a folder of modules, its scripts would be imported as adaptations."""
    folder = Path(adaptations_dir)
    if folder.is_file():  # adaptations.yaml, say
        raise AutocopError(f"{folder}: expected a folder of generated adaptations, got a file")
    if not folder.is_dir():
        raise AutocopError(f"{folder}: no such folder of generated adaptations")
    if (folder / "py").is_dir():
        return folder / "py"
    if (folder / "adaptations.yaml").is_file():
        raise AutocopError(f"{folder}: no generated Python modules ({folder / 'py'}): generate them first "
                           f"(autocop generate {folder / 'adaptations.yaml'} --lang py)")
    if (folder / "index.js").is_file() and not any(folder.glob("*.py")):  # generated/driving/js
        raise AutocopError(f"{folder}: JavaScript modules (index.js), which the Python runtime "
                           "does not load: give the folder of the --lang py modules")
    return folder


def check_generated_for(folder: Path, table: QTable, qtable_path: Path) -> None:
    """Refuse a folder of modules that is not of the Q-table's learning run, as far as their
    manifest says: generated for another simulator than the one the Q-table was learned on (the
    modules of one environment can load and run on another with the same actions and states,
    FrozenLake's on CliffWalking, and a wrong ``--qtable`` would then go unnoticed), or
    generated from another adaptations file than the one of that name beside the folder (``learn``
    wrote it again, with its Q-table, and the modules were not generated again: the run would mix
    the adaptations of one learning run with the atomic policy of another)."""
    found = generated_by(folder)
    if found is None:
        return
    learned_on = (table.sim or {}).get("sim")
    if found.sim is not None and learned_on is not None and found.sim != learned_on:
        raise AutocopError(
            f"{folder}: generated for the simulator '{found.sim}' (its {found.manifest.name}), but the Q-table "
            f"{qtable_path} was learned on '{learned_on}': give the one learned with these adaptations (--qtable)"
        )
    if found.command != "generate":  # an online run's folder is checked whole by its own manifest
        return
    for name, recorded in found.inputs.items():  # generate's one input: the adaptations file
        beside = folder.parent / name
        if beside.is_file() and sha256_file(beside) != recorded:
            raise AutocopError(
                f"{folder}: generated from another {name} than {beside} (its {found.manifest.name} says): "
                f"learned again since? generate the modules again (autocop generate {beside} --lang py)"
            )


def tell_class_changed(env: Any, table: QTable, qtable_path: Path, on_warning: Callable[[str], None] | None) -> None:
    """Tell ``on_warning`` when the file of the class of your own that runs now is not the one
    the Q-table was written with (``sims.class_changed_since``)."""
    changed = class_changed_since(env.spec, table.provenance)
    if changed is not None and on_warning is not None:
        on_warning(f"{changed}: changed since {qtable_path} was written with it (its provenance records another "
                   "sha256): the atomic policy, and the adaptations learned with it, come from the class as it was; "
                   "learn again if it behaves otherwise now")


REGIMES = ("final", "scheduled")


@dataclass(frozen=True)
class System:
    """The simulator a Q-table was learned on, as ``run`` and ``evaluate`` rebuild it."""

    env: Any
    exploit: QParams  # the hyperparameters recorded with the Q-table (epsilon_exploit is used)
    regime: str | None  # which parameters are in force, in words, when the learning run changed them
    change_ticks: tuple[int, ...] = ()  # the ticks of the changes the simulator will apply

    def notes(self, ticks: int) -> tuple[str, ...]:
        """What to tell about the regime of a run that lasted ``ticks`` ticks."""
        if self.regime is None:
            return ()
        notes = [f"simulated: {self.regime}"]
        unreached = [tick for tick in self.change_ticks if tick >= ticks]
        if unreached:
            notes.append(f"the runs ended before tick {unreached[0]}: the change then never applied "
                         "(--regime final simulates the regime after the last change)")
        return tuple(notes)


def check_named(sim: object) -> None:
    """Refuse an environment object where ``run`` and ``evaluate`` take a simulator's name: they
    rebuild the system from the Q-table (said before the Q-table is read: its simulator, a class
    of the program's own, may not be registered, and that error would say nothing of this)."""
    if sim is not None and not isinstance(sim, str):  # an environment object: control() takes one
        raise AutocopError(f"sim: expected the simulator's name (or None: the Q-table's), got {type(sim).__name__}: "
                           "the system is rebuilt from the Q-table; control() runs an environment object")


def make_system(
    sim: str | None,
    table: QTable,
    config: str | os.PathLike[str] | None = None,
    regime: str = "final",
) -> System:
    """The simulator the Q-table was learned on (``table.sim``: its name, parameters and
    schedule of changes) with the hyperparameters of its provenance. ``sim`` may repeat the
    name (another one is an error); ``config`` (a YAML file over the defaults) replaces the
    recorded parameters. When the learning run changed parameters (``online --change``), the
    ``regime`` is ``final``: the parameters after the last change, from the first tick (what
    the adaptations were learned for last), or ``scheduled``: the changes again at their ticks."""
    from autocop_cli.sims import make

    if regime not in REGIMES:
        raise AutocopError(f"regime: expected final or scheduled, got {regime!r}")
    check_named(sim)
    recorded = table.sim or {}
    name = sim or recorded.get("sim")
    if name is None:
        raise AutocopError("the Q-table names no simulator: give sim=SIM")
    if recorded.get("sim") not in (None, name):
        raise AutocopError(f"the Q-table was learned on the simulator '{recorded['sim']}', not '{name}'")
    parameters = table.provenance.get("parameters")
    known = {k: v for k, v in (parameters.items() if isinstance(parameters, dict) else ())
             if k in ("alpha", "gamma", "epsilon", "epsilon_exploit") and v is not None}
    exploit = QParams(**known)
    if config is not None or not recorded:
        return System(make(name, config), exploit, None)
    params = dict(recorded.get("params") or {})
    schedule = list(recorded.get("schedule") or ())
    if not schedule:
        return System(make(name, params), exploit, None)
    changes = ", ".join(f"{c['param']}={c['value']} at tick {c['tick']}" for c in schedule)
    if regime == "scheduled":
        return System(make(name, params, schedule), exploit, f"the learning run's changes at their ticks ({changes})",
                      tuple(sorted(c["tick"] for c in schedule)))
    for change in sorted(schedule, key=lambda c: c["tick"]):
        params[change["param"]] = change["value"]
    return System(make(name, params), exploit, f"the regime after the learning run's last change ({changes}), from the first tick")


def atomic_policy(env: Any, table: QTable, seed: int | None, params: QParams = QParams()) -> AtomicAgent:
    """The learned atomic policy on ``env``: exploits ``table`` (epsilon ``params.epsilon_exploit``)."""
    if list(table.actions) != list(env.actions):
        raise AutocopError(
            f"the Q-table's actions {list(table.actions)} are not the simulator's {list(env.actions)}"
        )
    # A copy: exploiting leaves the saved table as it was (row() adds unseen states).
    copy = QTable(list(table.actions), {s: list(v) for s, v in table.atomic.items()})
    return AtomicAgent(env.actions, params, agent_stream(seed), copy)


def check_states(env: Any, seed: int | None, table: QTable, qtable_path: str | os.PathLike[str],
                 runtime: AdaptationRuntime | None = None) -> None:
    """Refuse a Q-table, or loaded adaptations, whose states have another width or other kinds
    than the simulator's (``states.check_states_like``), naming the file: learned on another
    system, or on a class whose state has since changed, its atomic policy would never find its
    states and the adaptations would never fire, without a word. The simulator's first state is
    that of a reset with the run's seed, which the run's own first reset repeats. A module the
    runtime loads later (a reload while the system runs) is held to the same shape: refused,
    the previous version kept."""
    first, _ = env.reset(seed=seed)
    source = f"the states of {env.spec}"
    check_states_like(table.atomic, first, os.fspath(qtable_path), source)
    if runtime is not None:
        for adaptation in sorted(runtime.adaptations.values(), key=lambda a: a.file):
            check_states_like((adaptation.state,), first, os.fspath(runtime.folder / adaptation.file), source)
        runtime.states_like = (first, source)  # and the modules it loads from now on


class OptionClock:
    """Stops an ``option()`` that computes for more than ``seconds`` without returning or
    taking an action: the simulator's steps are not its computing (a real system may take a
    second a step), and it is never stopped inside one.

    The caller counts executions in ``serial`` (odd while an option runs: one increment before
    it, one after). While the clock is entered, a timer signal (SIGALRM, every half budget)
    looks at it in the main thread, so it can only raise inside the option it timed: it raises
    :class:`OptionOverrun` once the same execution has been seen running for the budget with
    no tick of the environment seen between (a look inside one starts the budget again). It
    also notes the user's Ctrl-C (``interrupted``), which must end the loop rather than
    withdraw the adaptation that happened to be running (``interrupts=False``: the caller
    handles SIGINT itself, without raising). Outside the main thread it does nothing (signals
    are the main thread's)."""

    def __init__(self, seconds: float | None = None, *, interrupts: bool = True) -> None:
        self.seconds = OPTION_SECONDS if seconds is None else seconds
        self.interrupts = interrupts
        self.serial = 0
        self.interrupted = False
        self._seen = (-1, 0.0)
        self._previous: tuple[Any, Any] | None = None

    def __enter__(self) -> OptionClock:
        if threading.current_thread() is threading.main_thread():
            interrupt = signal.signal(signal.SIGINT, self._interrupt) if self.interrupts else None
            self._previous = (signal.signal(signal.SIGALRM, self._tick), interrupt)
            signal.setitimer(signal.ITIMER_REAL, self.seconds / 2, self.seconds / 2)
        return self

    def __exit__(self, *exc: Any) -> None:
        if self._previous is not None:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, self._previous[0])
            if self._previous[1] is not None:
                signal.signal(signal.SIGINT, self._previous[1])
            self._previous = None

    def _tick(self, signum: int, frame: Any) -> None:
        serial = self.serial
        if not serial & 1:
            return
        now = time.monotonic()
        if self._seen[0] != serial or _in_a_tick(frame):
            # (a tick is the simulator's time: the option's computing is timed again after it)
            self._seen = (serial, now)
        elif now - self._seen[1] >= self.seconds:
            self._seen = (-1, 0.0)
            raise OptionOverrun(f"it ran for more than {self.seconds:g} s")

    def _interrupt(self, signum: int, frame: Any) -> None:
        self.interrupted = True
        raise KeyboardInterrupt

    def broken(self, exc: BaseException) -> str | None:
        """Why an adaptation whose option raised ``exc`` is withdrawn; None when ``exc`` is not
        its doing (the user's Ctrl-C). Call it from the ``except`` of the option's call."""
        self.serial += self.serial & 1  # the option has ended
        if isinstance(exc, KeyboardInterrupt) and self.interrupted:
            return None
        if isinstance(exc, OptionOverrun):
            return f"stopped: {exc}"
        return f"{type(exc).__name__}: {exc}"


def _in_a_tick(frame: Any) -> bool:
    """Whether the main thread, interrupted in ``frame``, is running a tick of the environment
    (a function of ``actuator.TICK_CODES`` is on its stack)."""
    while frame is not None:
        if frame.f_code in TICK_CODES:
            return True
        frame = frame.f_back
    return False


# What an option may raise that makes it a broken adaptation (rather than the end of the system):
# anything (GeneratorExit, a BaseException of its own, OptionOverrun...); the user's Ctrl-C is
# told apart by OptionClock.broken.
OPTION_FAILURES = (BaseException,)


def control(
    env: Any,
    policy: AtomicAgent,
    runtime: AdaptationRuntime | None = None,
    *,
    agent: Agent | None = None,
    decisions: int | None = None,
    episodes: int | None = None,
    seed: int | None = 0,
    check_every: int | None = None,
    on_decision: Callable[[Decision], None] | None = None,
    progress: Callable[[int], None] | None = None,
    interrupt: bool = True,
    max_ticks: int | None = None,
    on_warning: Callable[[str], None] | None = warn,
) -> RunResult:
    """Run the system from ``env.reset(seed=seed)`` for ``decisions`` decision points or
    ``episodes`` episodes, with the adaptations of ``runtime`` (None: the atomic policy alone).
    ``max_ticks`` truncates each episode after that many ticks, in the middle of an option if
    need be (``Agent.max_ticks``); without it, ``on_warning`` is told once when an episode of a
    run by episodes has gone ``LONG_EPISODE`` ticks without ending (it may never end).

    ``agent`` is the object the runtime's adaptations are installed on (default: a new one).
    The runtime's folder is checked for changes every ``check_every`` decisions (0: never, for a
    run whose inputs must not change, such as an evaluation; None: every ``DEFAULT_CHECK_EVERY``,
    paced so that checks take at most about 1/``CHECK_SPACING`` of the run).
    ``on_decision`` sees every decision; ``progress(decisions)`` is told every 1000.
    ``interrupt=False`` runs every option open-loop (``--no-interrupt``); else the agent judges
    its options' steps by ``policy``'s Q-table (module docstring).
    """
    env = environment(env)  # an object of a class of your own, completed as make() completes one
    with OptionClock() as clock:
        return _control(env, policy, runtime, agent, decisions, episodes, seed, check_every, on_decision, progress, clock,
                        interrupt, max_ticks, on_warning)


def _control(
    env: Any, policy: AtomicAgent, runtime: AdaptationRuntime | None, agent: Agent | None, decisions: int | None,
    episodes: int | None, seed: int | None, check_every: int | None, on_decision: Callable[[Decision], None] | None,
    progress: Callable[[int], None] | None, clock: OptionClock, interrupt: bool, max_ticks: int | None,
    on_warning: Callable[[str], None] | None,
) -> RunResult:
    if (decisions is None) == (episodes is None):
        raise AutocopError("give one budget: a number of decision points (decisions=N) or of episodes (episodes=N)")
    for name, value, least in (("decisions", decisions, 1), ("episodes", episodes, 1), ("check_every", check_every, 0),
                               ("max_ticks", max_ticks, 1)):
        if value is not None and (isinstance(value, bool) or not isinstance(value, int) or value < least):
            raise AutocopError(f"{name}: expected an integer >= {least}, got {value!r}")
    if episodes is not None and not env.episodic:
        raise AutocopError(f"{env.spec} is a continuing task (it has no episodes): give a number of decision points (decisions=N)")
    if max_ticks is not None and not env.episodic:
        raise AutocopError(f"{env.spec} is a continuing task (it has no episodes to truncate): leave out max_ticks=N")
    if agent is None:
        if runtime is not None:
            agent = runtime.agent
        else:
            agent = make_agent(env)
    elif runtime is not None and runtime.agent is not agent:
        raise AutocopError("the runtime's adaptations are installed on another agent")

    agent.max_ticks = max_ticks or 0
    agent.interruptible = interrupt
    if interrupt:
        agent.judge_by(policy.table.atomic, selection_margin(policy.table, INTERRUPT_TOLERANCE))
    else:
        agent.worth_continuing = None
    limit = decisions if decisions is not None else -1
    episode_limit = episodes if episodes is not None else -1
    in_force = runtime.adaptations if runtime is not None else {}
    watch = _FolderWatch(runtime, check_every is None) if runtime is not None and check_every != 0 else None
    period = check_every or DEFAULT_CHECK_EVERY
    choose = policy.act
    is_goal = env.is_goal
    begin, act = agent.begin_decision, agent.act
    reloads: list[ReloadEvent] = []
    done = adapted = interventions = ended = successes = interruptions = value_stops = 0
    total_reward = 0.0
    goal_reached = False
    interrupted_at: dict[int, int] = {}
    split = [name for name in BY_CHOOSER if name in env.metrics] if in_force else []
    metric = metric_reader(env)
    in_adaptations = dict.fromkeys(split, 0)
    # an episode that may never end is said once, from the ticks at the start of the episode
    long_watch = on_warning is not None and episodes is not None and max_ticks is None
    state = agent.reset(seed)
    episode_start = agent.ticks
    while done != limit:
        begin()
        adaptation = in_force.get(state)
        if adaptation is None:
            action = choose(state, False)
            act(action)
        else:
            before = [metric(name) for name in split]
            stopped = _execute(adaptation, agent, runtime, reloads, clock)
            adapted += 1
            if stopped is not None and not agent.episode_over:
                interruptions += 1
                value_stops += stopped.reason == NOT_WORTH_IT
                interrupted_at[stopped.step] = interrupted_at.get(stopped.step, 0) + 1
            for name, value in zip(split, before):
                in_adaptations[name] += metric(name) - value
        if not is_goal(state):
            interventions += 1
        done += 1
        total_reward += agent.decision_reward
        if on_decision is not None:
            name = policy.actions[action] if adaptation is None else adaptation.name
            source = "atomic" if adaptation is None else f"adaptation:{adaptation.name}"
            on_decision(Decision(ended, state, name, agent.decision_reward, agent.state, agent.terminated,
                                 agent.decision_ticks, source, agent.decision_event))
        if agent.decision_event is not None:
            goal_reached = True
        if agent.episode_over:
            ended += 1
            if agent.terminated and (agent.decision_event is not None or is_goal(agent.state)):
                successes += 1
                goal_reached = True
            if ended == episode_limit:
                break
            agent.reset()
            episode_start = agent.ticks
        elif long_watch and done % LONG_EPISODE_CHECK == 0 and agent.ticks - episode_start >= LONG_EPISODE:
            on_warning(f"episode {ended + 1} has run over {LONG_EPISODE:,} ticks without ending: "
                       "if this environment's episodes never end, stop (Ctrl-C) and run again with "
                       "max_ticks=N to truncate each after N ticks, or give a budget of "
                       "decisions=N")
            long_watch = False
        state = agent.state
        if watch is not None and done % period == 0:
            watch.check(reloads)
        if progress is not None and done % 1000 == 0:
            progress(done)
    if progress is not None:
        progress(done)
    return RunResult(env.spec, seed, done, agent.ticks, adapted, interventions,
                     ended if env.episodic else 0, env.episodic, env.metrics, tuple(reloads),
                     total_reward, successes, goal_reached or names_goal(env),
                     interruptions=interruptions, value_stops=value_stops, interrupted_at=interrupted_at,
                     in_adaptations=in_adaptations)


class _FolderWatch:
    """The checks of a running system's folder of adaptations. Paced (the default period), a
    check is skipped until ``CHECK_SPACING`` times the cost of the one before has passed since
    it ended: with a large folder, a stat per file every few hundred decisions would cost many
    times the decisions themselves. A period given is kept exactly."""

    __slots__ = ("runtime", "paced", "not_before")

    def __init__(self, runtime: AdaptationRuntime, paced: bool) -> None:
        self.runtime = runtime
        self.paced = paced
        self.not_before = 0.0  # (time.perf_counter): the first check is never deferred

    def check(self, reloads: list[ReloadEvent]) -> None:
        if not self.paced:
            reloads.extend(self.runtime.refresh())
            return
        started = time.perf_counter()
        if started < self.not_before:
            return
        reloads.extend(self.runtime.refresh())
        ended = time.perf_counter()
        # the check's own cost, without its wait for a child-process import: a module that hangs
        # there (refused after import_timeout) would defer the next check, and its fix, twenty
        # times that
        cost = max(0.0, ended - started - self.runtime.child_seconds)
        self.not_before = ended + CHECK_SPACING * cost


def run_adaptation(adaptation: LoadedAdaptation, agent: Any, clock: OptionClock | None = None) -> Interruption | None:
    """Run one adaptation: activate its context, run ``agent.option()`` (the generated steps,
    through the COP runtime; ``clock``, when given, may stop one that overruns) and deactivate
    it. Returns why the option stopped early, or None when it ran to its end (or the module
    says nothing). The one way the control loop and the online loop execute an adaptation; an
    exception from the variation propagates."""
    context = adaptation.context
    context.activate()
    try:
        if clock is not None:
            clock.serial += 1  # odd while the option runs (the clock may stop it)
        stopped = agent.option()
        if clock is not None:
            clock.serial += 1
    finally:
        context.deactivate()
    return stopped if isinstance(stopped, Interruption) else None


def _execute(
    adaptation: LoadedAdaptation, agent: Agent, runtime: AdaptationRuntime | None, reloads: list, clock: OptionClock
) -> Interruption | None:
    try:
        return run_adaptation(adaptation, agent, clock)
    except OPTION_FAILURES as exc:  # a broken variation: report it, withdraw it, keep the system going
        if from_simulator(exc):  # the simulator's doing, not the option's: the run ends
            raise
        reason = clock.broken(exc)
        if runtime is None or reason is None:
            raise
        event = runtime.withdraw(adaptation.state, reason)
        if event is not None:
            reloads.append(event)
        return None


def run(
    sim: str | None,
    adaptations_dir: str | os.PathLike[str] | None,
    *,
    decisions: int | None = None,
    episodes: int | None = None,
    seed: int = 0,
    qtable: str | os.PathLike[str] | None = None,
    config: str | os.PathLike[str] | None = None,
    json_out: str | os.PathLike[str] | None = None,
    check_every: int | None = None,
    on_problem: Callable[[str], None] | None = warn,
    progress: Callable[[int], None] | None = None,
    regime: str = "final",
    import_timeout: float = IMPORT_TIMEOUT,
    interrupt: bool = True,
    max_ticks: int | None = None,
) -> RunResult:
    """``autocop run``: the system ``sim`` (default: the one the Q-table names, see
    ``make_system``) with the adaptations of ``adaptations_dir`` (None: the atomic policy
    alone), acting on ``qtable`` (default: the one saved with them), for ``decisions`` decision
    points or ``episodes`` episodes, each truncated after ``max_ticks`` ticks (default: the cap
    the Q-table was learned with, ``episode_cap``); with ``json_out``, the result is also
    written there (``autocop/run@1``; ``-``: standard output). ``check_every`` is ``control``'s
    (None: paced, the default). ``on_problem`` is told of
    adaptations that do not load or are withdrawn, and of an episode that may never end."""
    if adaptations_dir is None and qtable is None:
        raise AutocopError("give a folder of adaptations, a Q-table (qtable=FILE), or both")
    check_named(sim)
    check_seed(seed)
    folder = None if adaptations_dir is None else module_folder(adaptations_dir)
    qtable_path = Path(qtable) if qtable is not None else find_qtable(adaptations_dir)
    table = load_qtable(qtable_path)
    check_generation_of(qtable_path, table.provenance)
    if folder is not None:
        check_generated_for(folder, table, qtable_path)
    system = make_system(sim, table, config, regime)
    env = system.env
    tell_class_changed(env, table, qtable_path, on_problem)
    policy = atomic_policy(env, table, seed, system.exploit)
    cap = episode_cap(env, table, max_ticks)
    # hashed now: an input changed or removed while the system runs must not lose its results
    inputs = {path: sha256_file(path) for path in (qtable_path, config, class_file(env.spec)) if path is not None}
    if folder is None:
        check_states(env, seed, table, qtable_path)
        result = control(env, policy, decisions=decisions, episodes=episodes, seed=seed, progress=progress,
                         interrupt=interrupt, max_ticks=cap, on_warning=on_problem)
    else:
        runtime = AdaptationRuntime(folder, make_agent(env), on_problem=on_problem, import_timeout=import_timeout)
        if not runtime.adaptations and on_problem is not None:  # a mistyped folder would otherwise go unnoticed
            on_problem(f"{folder}: no adaptation loaded: the atomic policy of {qtable_path} runs alone")
        inputs.update({folder / a.file: a.digest for a in sorted(runtime.adaptations.values(), key=lambda a: a.file)})
        try:
            check_states(env, seed, table, qtable_path, runtime)
            result = control(env, policy, runtime, decisions=decisions, episodes=episodes, seed=seed,
                             check_every=check_every, progress=progress, interrupt=interrupt, max_ticks=cap,
                             on_warning=on_problem)
        finally:
            runtime.close()
    notes = system.notes(result.ticks)
    if cap is not None and max_ticks is None:
        notes += (cap_note(cap, qtable_path),)
    result = replace(result, notes=notes)
    if json_out is not None:
        budget = {"decisions": decisions} if decisions is not None else {"episodes": episodes}
        origin = provenance("run", inputs, {"sim": env.spec, **budget, **({"max_ticks": cap} if cap else {}),
                                            "check_every": DEFAULT_CHECK_EVERY if check_every is None else check_every,
                                            **({"check_paced": True} if check_every is None else {}),
                                            **({"regime": regime} if system.regime else {}),
                                            "interrupt": interrupt}, seed)
        atomic_write_text(json_out, dump_json(result.document(origin), json_out))
    return result
