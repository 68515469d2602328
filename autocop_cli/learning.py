"""Learning which mined option to keep (the paper's ADAPTATION GENERATION).

SMDP Q-learning against a simulator, over the atomic actions plus the options mined for each
state, then the selection of one option per state as that state's adaptation, then the
no-regression gate. docs/decision-cost.md has the why and the measured trade-off.

## The algorithm (``learn``)

* The action set of a state is its atomic actions plus the options mined from that state (an
  option is available only in the state it was mined from, its start state).
* The objective is the return minus the decision cost η (``LearnParams.decision_cost``, else
  the simulator's default, ``default_decision_cost``) at every decision.
* ε-greedy choice (ε 0.2), from the seeded random stream: exploring, ``below(n)`` over the
  state's n actions and options in column order (atomic actions, then options in mined order);
  otherwise, of the k columns holding the state's largest value, the ``below(k)``-th in column
  order, with no draw when k = 1. Each state's values are an ``agent.ValueRow``, which keeps
  the largest value and the columns holding it through every update: a decision and the
  bootstrap ``max_b Q(s′,b)`` of a tick cost the same whatever the number of options
  (benchmarks/learn_throughput.py --wide).
* An atomic action is one tick and one decision: ``Q(s,a) += α [r − η + γ max_b Q(s',b) − Q(s,a)]``.
* An option runs its actions one tick at a time through ``env.step``, as the generated
  adaptation does (``autocop_cli.execution``): before each action after the first it stops when
  the state is not the one its path expects (``path_finder``: its replay) or when its next
  action's atomic value is below the state's best by more than the selection margin of the
  values so far; and when the episode ends (terminated or truncated). ``interrupt=False`` runs
  it open-loop, as the paper's adaptation did. After the k ticks it ran, with rewards
  r₀…r_{k−1}, ending in s′, one decision:
  ``Q(s,o) += α [Σᵢ γⁱ rᵢ − η + γᵏ max_b Q(s′,b) − Q(s,o)]``, with no bootstrap term after a
  termination and with one after a truncation (a time limit is not the end of the task).
* Intra-option learning (``LearnParams.intra_option``, on by default): each primitive action run
  inside an option also gets its own one-step update, since otherwise the SMDP updates starve the
  primitives that the options are compared with. It is the value of deciding that action
  there, so it pays η like any atomic decision.
* Option matching (``LearnParams.match_options``, on by default): whenever the ticks just run
  spell an option from the state where they began, whatever chose them (an option, or atomic
  decisions one after another), that option gets the SMDP update above. What a fixed sequence of
  actions yields does not depend on what chose it, so these are true samples of its target;
  without them an option learns only when ε-exploration picks it (ε spread over dozens of
  options: on the driving trace the overtake from (60,0,1) is tried 3 times in 8000 decisions).
  An option cut short by an episode end is updated with what it would have got: the same ticks;
  so is every option whose path the ticks leave (it would have stopped there). The target is
  that of choosing the option: one η, however many decisions chose the ticks. The ticks are
  followed through a trie of each state's options (made as they reach it), and the options of
  a node that get one target move together (``ValueRow.move_all``: the same arithmetic option
  after option, one heap entry for the lot), their update counts kept by the node.
* An option may contain adaptation tokens (context names, ``Context_60_0_1``: an adaptation that
  was executed when the trace was logged). They expand, recursively, into the actions of the
  adaptations in force (``adaptations_in_force``); an unknown token or a cycle is an error before
  learning starts.
* Option values start from what the trace says (``option_init="mean_return"``): the observed
  discounted return of the option, Σ γⁱ rᵢ over its own ticks, minus η. That is the SMDP target
  with a zero bootstrap, the same starting point as the atomic values (which start at 0), so
  learning refines the trace's estimate rather than starting blind. ``option_init="zero"``
  starts every option at 0. A Q-table to start from learned at another η₀ has its atomic values
  moved by −(η − η₀)/(1 − γ) (``_cost_shift``).
* The budget is a number of decisions (``decisions``, the paper's 8000 for the continuing driving
  task) or of episodes (``episodes``, 600 for the warehouse). A decision is one choice: an atomic
  action (one tick) or an option (its ticks).

## Selection (``select_adaptations``, one state: ``choose_option``)

``select="best-value"`` (the default, the paper's rule): a state gets an adaptation when its best
option has the highest value of the state, at least its best atomic action's; equal values go
to the option seen most often in the trace, then the shorter one. With η > 0 an option that
follows the atomic path is worth η(γ + … + γ^(k−1)) more than it, so the rule has something to
choose; with η = 0 nothing below the best atomic value is ever selected. ``select="tolerance"``
(an alternative): ``q(best option) >= best atomic q − margin``, ``margin = tolerance × the
largest absolute atomic Q-value in the table``, then the most seen of the options within the
margin of the best value (option or atomic). Options of a state that do the same thing tick for tick
in a traffic-free replay (``replay_signature``) are first merged into one maneuver, counted
together and written with the simulator's earliest actions, so that an idle action (steering
right in the right lane) never makes a detour into an adaptation. A value never updated while learning (an option never
run, an atomic action never taken) is only its starting guess and takes no part: it is not
evidence. ``select="best-option"`` keeps the best option of every state that has one, as the
authors' prototype did.

## The no-regression gate (``check_adaptation``)

Each selected option is run in the simulator from its state against the atomic policy, on the
same seeds (``env.reset(seed=i, state=s)``), ``gate_rollouts`` pairs (more where it looks worse),
each scored by its plain return minus η per decision; it is rejected when the 95 % interval of
the paired difference lies below 0, and kept unchecked where the simulator cannot start in its
state. ``LearnResult.checks`` has every verdict; adaptations.yaml lists the rejected ones.
"""

from __future__ import annotations

import gc
import math
import os
import time
import types
import typing
from collections.abc import Callable, Hashable, Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any, Literal

import msgspec

from autocop_cli.agent import (
    LONG_EPISODE, QParams, QTable, ValueRow, agent_stream, check_seed, load_qtable, qtable_text, selection_margin, state_sort_key,
)
from autocop_cli.errors import AutocopError, InputError, short, warn
from autocop_cli.execution import NOT_WORTH_IT, stop_reason
from autocop_cli.fileio import (
    STDIN, Document, FileHead, atomic_write_text, atomic_write_texts, check_generation_of, dump_json, line_of, load_document,
    load_plain, machine_layout, provenance, read_config, read_piped_document, recorded_max_ticks, sha256_file,
)
from autocop_cli.mining import HYPERPARAMS, Option, OptionSet, read_options
from autocop_cli.naming import (
    MAX_NAME_LENGTH, METHOD_NAMES, context_name, context_or_none, is_context_name, text_problem, unnamed_warning,
)
from autocop_cli.states import check_file_kinds, check_states_like, state_text, width_text
from autocop_cli.sims import catalog, class_changed_since, class_file, environment, make, tell_seed_problem
from autocop_cli.sims.base import BadReward, bad_reward
from autocop_cli.stats import Summary, summarize
from autocop_cli.tables import text_table

State = tuple[int | bool | str, ...]

ADAPTATIONS_SCHEMA = "autocop/adaptations"
DEFAULT_DECISIONS = 8000  # the paper's driving run
DEFAULT_EPISODES = 600  # the paper's warehouse run
MARGIN_EVERY = 1000  # decisions between two updates of the margin the interruption rule uses
MAX_COUNT = 2**63 - 1  # an adaptation's count, as a trace's integers: 64 bits


# ---- hyperparameters ------------------------------------------------------------------------


@dataclass(frozen=True)
class LearnParams:
    decisions: int | None = None  # budget of decisions; default 8000 for a continuing task
    episodes: int | None = None  # budget of episodes; default 600 for an episodic task
    # None: for ``learn_file``, what the trace was recorded with or the catalog's value for the
    # simulator (sims/catalog.yaml); for ``learn``, the paper's (agent.QParams)
    alpha: float | None = None  # learning rate
    gamma: float | None = None  # discount factor
    epsilon: float | None = None  # exploration while learning
    epsilon_exploit: float | None = None  # exploration of the policy run and evaluated afterwards
    seed: int = 0  # seeds both the simulator (reset) and the learner's random stream
    # None: as above, the catalog's setting for the simulator (learn_file), else SETTINGS
    intra_option: bool | None = None  # primitives run inside an option update their own values
    match_options: bool | None = None  # ticks that spell an option update it, whatever chose them
    option_init: Literal["mean_return", "zero"] | None = None
    tolerance: float | None = None  # the selection margin, relative to the largest |atomic Q|: select="tolerance" and the value check (interruption)
    select: Literal["best-value", "tolerance", "best-option"] = "best-value"
    max_ticks: int | None = None  # truncate the episodes of an episodic task after this many ticks
    decision_cost: float | None = None  # η, in reward units per decision; None: the simulator's default
    gate_rollouts: int = 30  # rollouts per arm of the no-regression gate; 0: no gate
    interrupt: bool = True  # options stop where the world leaves their path (module execution)

    def check(self) -> None:
        """Every value in its range (a value not given counts as its default)."""
        self = self.completed()
        if self.decisions is not None and self.episodes is not None:
            raise AutocopError("give a budget of decisions (decisions=N) or of episodes (episodes=N), not both")
        for name in ("decisions", "episodes", "max_ticks"):
            value = getattr(self, name)
            if value is not None and (isinstance(value, bool) or not isinstance(value, int) or value < 1):
                raise AutocopError(f"{name}: expected an integer >= 1, got {value!r}")
        check_seed(self.seed)
        QParams(**{name: getattr(self, name) for name in HYPERPARAMS})  # each in its range
        if not (self.tolerance >= 0.0 and math.isfinite(self.tolerance)):
            raise AutocopError(f"tolerance: expected a number >= 0, got {self.tolerance!r}")
        if self.option_init not in ("mean_return", "zero"):
            raise AutocopError(f"option_init: expected 'mean_return' or 'zero', got {self.option_init!r}")
        if self.select not in SELECTION_RULES:
            raise AutocopError(f"select: expected one of {', '.join(SELECTION_RULES)}, got {self.select!r}")
        if self.decision_cost is not None and not (
            not isinstance(self.decision_cost, bool) and isinstance(self.decision_cost, (int, float))
            and self.decision_cost >= 0.0 and math.isfinite(self.decision_cost)
        ):
            raise AutocopError(f"decision_cost: expected a number >= 0, got {self.decision_cost!r}")
        if isinstance(self.gate_rollouts, bool) or not isinstance(self.gate_rollouts, int) or not (
            self.gate_rollouts == 0 or self.gate_rollouts >= 2
        ):
            raise AutocopError(f"gate_rollouts: expected 0 (no gate) or an integer >= 2, got {self.gate_rollouts!r}")

    def completed(self) -> LearnParams:
        """These parameters with the paper's hyperparameters (``agent.QParams``) and the
        default ``SETTINGS`` where not given."""
        paper = QParams()
        return self.with_defaults({**{name: getattr(paper, name) for name in HYPERPARAMS}, **SETTINGS})

    @staticmethod
    def parse(name: str, text: str) -> Any:
        """The value of the field ``name`` that ``text`` spells (``--sweep alpha=0.05,0.1``): an
        integer, a number, true/false or one of a field's choices, as its type says; the range
        is ``check``'s."""
        hints = typing.get_type_hints(LearnParams)
        if name not in hints:
            raise AutocopError(f"'{name}' is not a learning parameter; one of {', '.join(hints)}")
        hint = hints[name]
        union = typing.get_origin(hint) in (typing.Union, types.UnionType)
        kinds = [kind for kind in (typing.get_args(hint) if union else (hint,)) if kind is not type(None)]
        text = text.strip()
        for kind in kinds:
            if typing.get_origin(kind) is Literal:
                if text in typing.get_args(kind):
                    return text
                expected = "one of " + ", ".join(typing.get_args(kind))
            elif kind is bool:
                if text.lower() in ("true", "false"):
                    return text.lower() == "true"
                expected = "true or false"
            else:
                try:
                    value = kind(text)
                except ValueError:
                    expected = "an integer" if kind is int else "a number"
                    continue
                if kind is float and not math.isfinite(value):
                    expected = "a finite number"
                    continue
                return value
        raise AutocopError(f"{name}: expected {expected}, got '{text}'")

    def with_defaults(self, values: Mapping[str, Any]) -> LearnParams:
        """These parameters with the hyperparameters and settings not given taken from ``values``."""
        known = (*HYPERPARAMS, *SETTINGS, "decision_cost")
        return replace(self, **{k: v for k, v in values.items() if k in known and getattr(self, k) is None})


SELECTION_RULES = ("best-value", "tolerance", "best-option")


def default_decision_cost(spec: str) -> float:
    """The decision cost η of a simulator when none is given: its catalog entry's
    (``learning: {decision_cost: ...}``; driving and warehouse: docs/decision-cost.md, the
    trade-off measured by benchmarks/decision_cost.py); any other simulator pays 0, the paper's
    rule unchanged: an option only where it is worth at least the best atomic action."""
    return float(catalog.entry(spec).learning.get("decision_cost", 0.0))


def smdp_target(discounted: float, discount: float, next_value: float, terminated: bool, cost: float) -> float:
    """The value of one decision that ran k ticks (an atomic action: k = 1), what ``learn`` and
    the online loop move Q(s, o) towards: ``Σ γⁱ rᵢ − η + γᵏ V(s′)`` (``discounted``, ``cost``,
    ``discount`` = γᵏ, ``next_value``), without the bootstrap after a termination. The per-tick
    updates of both loops inline it (they run every tick)."""
    return discounted - cost + (0.0 if terminated else discount * next_value)


def decision_cost(env: Any, params: LearnParams) -> float:
    """η in force: ``params.decision_cost``, else the simulator's default."""
    if params.decision_cost is not None:
        return float(params.decision_cost)
    return default_decision_cost(env.spec)


# The learner's settings a simulator's catalog entry may tune (``learning:``), and their defaults.
SETTINGS: dict[str, Any] = {"intra_option": True, "match_options": True, "option_init": "mean_return", "tolerance": 0.05}


# ---- results --------------------------------------------------------------------------------


@dataclass(frozen=True)
class Adaptation:
    context: str  # the context's name, from the state (naming.context_name)
    state: State
    actions: tuple[str, ...]  # the option as mined (adaptation tokens kept)
    q: float  # its learned value
    best_atomic_q: float  # the best atomic action's value in that state
    count: int  # how often the trace executed it
    # the state expected before each atomic action it runs (adaptation tokens expanded), the
    # first being ``state``; () when unknown (the simulator cannot replay it)
    path: tuple[State, ...] = ()


@dataclass
class LearnResult:
    qtable: QTable  # atomic values of every state met, option values of every mined option
    samples: dict[State, dict[tuple[str, ...], int]]  # SMDP updates each option received
    atomic_samples: dict[State, list[int]]  # one-step updates per atomic action (states with options)
    adaptations: list[Adaptation]
    decisions: int
    ticks: int
    episodes: int  # episodes ended (terminated or truncated)
    options_executed: int
    seconds: float  # learning and the gate
    metrics: dict[str, float] = field(default_factory=dict)  # the simulator's, over the run
    curve: LearningCurve | None = None  # return while learning, per window of ticks or per episode
    decision_cost: float = 0.0  # η in force
    checks: list[GateCheck] = field(default_factory=list)  # the gate's verdict on each selected option
    params: LearnParams | None = None  # what it learned with (every hyperparameter and setting)
    provenance: dict[str, Any] = field(default_factory=dict)  # the files' (learn_file's), inputs hashed

    @property
    def rejected(self) -> list[GateCheck]:
        return [c for c in self.checks if c.verdict == "rejected"]

    @property
    def gate_ticks(self) -> int:
        return sum(c.ticks for c in self.checks)

    @property
    def ticks_per_second(self) -> float:
        """Simulator ticks (learning and the gate's rollouts) per second of both."""
        ticks = self.ticks + self.gate_ticks
        return ticks / self.seconds if self.seconds > 0 else float("inf")


CURVE_SCHEMA = "autocop/learning-curve@1"
CURVE_TICKS = 1000  # a continuing task's curve has one point per this many ticks (or a few more)
CURVE_POINTS = 10_000  # (even) beyond this many points a curve keeps every other one: see `CurveKeeper`


@dataclass(frozen=True)
class LearningCurve:
    """Return while learning: one point per episode (an episodic task) or per ``CURVE_TICKS``
    ticks (a continuing one; a point ends at the first decision boundary past its window).

    ``points`` are ``(ticks, episodes, reward)``: the totals so far at the end of each point, the
    first one ``(0, 0, 0.0)``; the return of a point is the difference of its reward from the
    previous point's.
    """

    unit: Literal["episodes", "ticks"]
    points: tuple[tuple[int, int, float], ...]
    sim: str | None = None  # the simulator of the run, when the file read names it

    def returns(self) -> list[tuple[int, float]]:
        """``(episode or end tick, return)``: per episode (the mean of the point's episodes), or
        per 1000 ticks scaled to the window's exact length."""
        out = []
        for (t0, e0, r0), (t1, e1, r1) in zip(self.points, self.points[1:]):
            if self.unit == "episodes":
                if e1 > e0:
                    out.append((e1, (r1 - r0) / (e1 - e0)))
            elif t1 > t0:
                out.append((t1, (r1 - r0) * 1000.0 / (t1 - t0)))
        return out

    def document(self, sim: Mapping[str, Any], origin: Mapping[str, Any]) -> dict[str, Any]:
        return {
            "schema": CURVE_SCHEMA, "provenance": dict(origin), "sim": dict(sim), "unit": self.unit,
            "points": [[t, e, round(r, 6)] for t, e, r in self.points],
        }


class CurveKeeper:
    """The points of a learning curve as a run adds them, at most ``CURVE_POINTS`` and the first.

    A point is added at every episode end, or every ``CURVE_TICKS`` ticks. Once the curve would
    hold more than ``CURVE_POINTS``, every other point is dropped and from then on only every
    second point added is kept, and so on: a run of any length keeps between ``CURVE_POINTS / 2``
    and ``CURVE_POINTS`` evenly spaced points (of 1, 2, 4, ... episodes or windows each), so
    neither its memory nor its file grows with the budget. The totals are exact at every point
    kept, and the last point is the run's end.
    """

    __slots__ = ("points", "every", "skipped", "last")

    def __init__(self) -> None:
        self.points: list[tuple[int, int, float]] = [(0, 0, 0.0)]
        self.every = 1  # a point kept per this many added
        self.skipped = 0  # added since the last one kept
        self.last: tuple[int, int, float] | None = None  # the last added, if not kept

    def add(self, ticks: int, episodes: int, reward: float) -> None:
        """The totals so far at the end of a point (an episode, or a window of ticks)."""
        self.skipped += 1
        if self.skipped < self.every:
            self.last = (ticks, episodes, reward)
            return
        self.skipped = 0
        self.last = None
        points = self.points
        points.append((ticks, episodes, reward))
        if len(points) > CURVE_POINTS:  # the first and every second one after it stay
            del points[1::2]
            self.every *= 2

    def curve(self, unit: Literal["episodes", "ticks"], end: tuple[int, int, float] | None = None) -> LearningCurve:
        """The curve, ending with the last point added and then ``end`` (the run's totals, for
        a continuing task's last window, shorter), where they are not its last point already."""
        points = list(self.points)
        for point in (self.last, end):
            if point is not None and point[0] != points[-1][0]:
                points.append(point)
        return LearningCurve(unit, tuple(points))


def read_learning_curve(path: str | os.PathLike[str]) -> LearningCurve:
    """A learning curve written by ``learn --curve``; a malformed one raises ``InputError``."""
    document = load_plain(path, "autocop/learning-curve")
    unit, points = document.get("unit"), document.get("points")
    if unit not in ("episodes", "ticks"):
        raise InputError(str(path), "'episodes' or 'ticks'", field="unit", got=unit)
    if not isinstance(points, list) or not points:
        raise InputError(str(path), "a non-empty list of [ticks, episodes, reward]", field="points", got=points)
    for i, point in enumerate(points):
        if not (isinstance(point, list) and len(point) == 3 and all(_is_int(v) for v in point[:2])
                and isinstance(point[2], (int, float)) and not isinstance(point[2], bool)):
            raise InputError(str(path), "[ticks, episodes, reward]", field=f"points[{i}]", got=point)
    sim = document.get("sim")
    named = sim.get("sim") if isinstance(sim, dict) else None
    sim_name = named if isinstance(named, str) else None
    return LearningCurve(unit, tuple((t, e, float(r)) for t, e, r in points), sim_name)


def _is_int(value: object) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


# ---- options as the learner runs them -------------------------------------------------------


def expand_options(
    options: OptionSet,
    actions: Sequence[str],
    adaptations_in_force: Mapping[str, Sequence[str]] | None = None,
) -> dict[State, tuple[tuple[int, ...], ...]]:
    """Each state's options as sequences of atomic action indices.

    An adaptation token expands into the actions of the adaptation in force under that name,
    recursively. An action that is neither an atomic action nor an adaptation in force, or an
    adaptation that (through others) contains itself, raises ``AutocopError``.
    """
    index = {name: i for i, name in enumerate(actions)}
    in_force = dict(adaptations_in_force or {})
    flat: dict[str, tuple[int, ...]] = {}

    def expected(token: str, alternative: str = "or") -> str:
        atomic = f"an atomic action of the simulator ({', '.join(actions)})"
        if not is_context_name(token):
            return atomic
        given = "" if in_force else " (none given: --in-force ADAPTATIONS_FILE names them)"
        return f"{atomic} {alternative} an adaptation in force{given}"

    def expand_token(token: str, path: tuple[str, ...]) -> tuple[int, ...]:
        if token in index:
            return (index[token],)
        if token in flat:
            return flat[token]
        if token in path:
            cycle = " -> ".join(path[path.index(token):] + (token,))
            raise AutocopError(f"adaptation cycle: {cycle}: an adaptation cannot contain itself")
        if token not in in_force:
            raise AutocopError(f"option action '{token}' is not {expected(token, 'nor')}")
        result: tuple[int, ...] = ()
        for inner in in_force[token]:
            result += expand_token(inner, path + (token,))
        flat[token] = result
        return result

    for name in in_force:  # reject a cycle among the adaptations even if no option uses it
        expand_token(name, ())
    expanded = {}
    for i, entry in enumerate(options.states):
        sequences = []
        for j, option in enumerate(entry.options):
            try:  # atomic actions only, the common case
                sequence = tuple([index[a] for a in option.actions])
            except KeyError:  # an adaptation token among them, or a slip of the file's
                sequence = ()
                for k, token in enumerate(option.actions):
                    if token not in index and token not in in_force and options.source is not None:
                        at = f"states[{i}].options[{j}].actions[{k}]"
                        bad = Document(options.source, None)  # the file's error, with its line
                        raise bad.error(at, expected(token), token) from None
                    sequence += expand_token(token, ())
            if not sequence:
                raise AutocopError(f"option {list(option.actions)} of state {state_text(entry.state)} runs no action")
            sequences.append(sequence)
        expanded[entry.state] = tuple(sequences)
    return expanded


# ---- the algorithm --------------------------------------------------------------------------


def learn(
    options: OptionSet,
    env: Any,
    params: LearnParams,
    adaptations_in_force: Mapping[str, Sequence[str]] | AdaptationsFile | str | os.PathLike[str] | None = None,
    start_from: QTable | str | os.PathLike[str] | None = None,
    path_of: Callable[[State, Sequence[int | str]], tuple[State, ...] | None] | None = None,
    progress: Callable[[int, int], None] | None = None,
    on_warning: Callable[[str], None] | None = warn,
    gate_progress: Callable[[int, int], None] | None = None,
    keep_curve: bool = True,
) -> LearnResult:
    """SMDP Q-learning over atomic actions and mined options (module docstring), then selection.

    ``adaptations_in_force`` expands the adaptation tokens of options: ``{context: actions}``,
    an ``AdaptationsFile`` (``read_adaptations``) or the path of one. ``start_from`` continues
    from an earlier Q-table (same actions), a ``QTable`` or its file: its atomic and option
    values replace the starting ones where it has them. ``path_of(state, actions)`` is the path an
    option expects (default: ``path_finder(env)``, its replay). ``progress(done, budget)`` is
    told the decisions (or episodes, for a budget of episodes) done so far at each point of the
    learning curve: every episode, or every 1000 ticks. ``on_warning(message)`` hears, as
    learning goes on, of an episode that has run ``LONG_EPISODE`` ticks without ending (no
    ``max_ticks``): an environment whose episodes never end would keep learning going silently.
    ``gate_progress(checked, selected)`` is told as the gate checks the selected adaptations,
    from ``(0, selected)`` on: on a simulator whose step is slow, the gate's rollouts can take
    longer than learning. ``keep_curve=False``: the result has no ``curve``, whose points (one
    an episode, about 150 bytes each) would otherwise grow with the budget.
    """
    env = environment(env)  # an object of a class of your own, completed as make() completes one
    adaptations_in_force = _in_force(adaptations_in_force)
    start_from, start_file = _start(start_from)
    with _collector_spared() as built:
        return _learn(options, env, params, adaptations_in_force, start_from, start_file, path_of,
                      progress, on_warning, gate_progress, built, keep_curve)


def _in_force(given: Mapping[str, Sequence[str]] | AdaptationsFile | str | os.PathLike[str] | None,
              ) -> Mapping[str, Sequence[str]] | None:
    """The adaptations in force as ``{context: actions}``, from any of the forms ``learn`` takes."""
    if isinstance(given, (str, os.PathLike)):
        given = read_adaptations(given)
    if isinstance(given, AdaptationsFile):
        return {a.context: a.actions for a in given.adaptations}
    return given


START_FROM = "the Q-table to start from"  # what an error calls a Q-table given as an object


def _start(given: QTable | str | os.PathLike[str] | None) -> tuple[QTable | None, str | None]:
    """The Q-table learning starts from, read when a file is named (not one of a crashed run),
    and that file (None: the table was given)."""
    if not isinstance(given, (str, os.PathLike)):
        return given, None
    table = load_qtable(given)
    check_generation_of(given, table.provenance)
    return table, os.fspath(given)


def _learn(
    options: OptionSet,
    env: Any,
    params: LearnParams,
    adaptations_in_force: Mapping[str, Sequence[str]] | None,
    start_from: QTable | None,
    start_file: str | None,
    path_of: Callable[[State, Sequence[int | str]], tuple[State, ...] | None] | None,
    progress: Callable[[int, int], None] | None,
    on_warning: Callable[[str], None] | None,
    gate_progress: Callable[[int, int], None] | None,
    built: Callable[[], None],
    keep_curve: bool,
) -> LearnResult:
    """``learn``'s work; ``built()`` is called once the learner's tables are made (``_collector_spared``)."""
    params = params.completed()
    params.check()
    decisions_budget, episodes_budget = _budget(env, params)
    actions = tuple(env.actions)
    n_atomic = len(actions)
    sequences = expand_options(options, actions, adaptations_in_force)
    cost = decision_cost(env, params)
    mined = {entry.state: entry.options for entry in options.states}
    unnamed = unnamed_warning(mined)  # said before learning: learning ran to its end, then refused the first
    if unnamed is not None and on_warning is not None:
        on_warning(unnamed)
    if on_warning is not None:  # learning on another simulator is allowed (a model of the system), and said
        mined_on = (options.sim or {}).get("sim")
        if mined_on not in (None, env.spec):
            on_warning(f"the options were mined from a trace of '{mined_on}', and learning runs on '{env.spec}'")
        changed = class_changed_since(env.spec, options.provenance)
        if changed is not None:
            on_warning(f"{changed}: changed since the options were mined with it (their provenance records another "
                       "sha256): they come from the class as it was; mine again if it behaves otherwise now")

    # One row per state: the atomic values, then the state's options in mined order (its
    # "columns"), with their maximum and the columns holding it kept by ``ValueRow``: the
    # bootstrap max_b Q(s', b) of a tick is one lookup and a greedy choice one draw, however many
    # options the state has.
    starts: dict[State, list[float]] = {}
    for state, opts in mined.items():
        start = [o.mean_return - cost if params.option_init == "mean_return" else 0.0 for o in opts]
        starts[state] = [0.0] * n_atomic + start
    if start_from is not None:
        shift = _cost_shift(start_from, cost, params.gamma)
        _warm_start(starts, mined, start_from, start_file, actions, shift)
        started_on = (start_from.sim or {}).get("sim")  # said once it fits: a Q-table that does not is one error
        if on_warning is not None and started_on not in (None, env.spec):
            on_warning(f"the Q-table to start from was learned on '{started_on}', and learning runs on '{env.spec}'")
        elif on_warning is not None and started_on is not None:
            other = _other_params((start_from.sim or {}).get("params"), env.describe().get("params") or {})
            if other is not None:  # another regime of the same simulator: its values are that regime's
                on_warning(f"the Q-table to start from was learned on '{started_on}' with other parameters ({other})")
        changed = class_changed_since(env.spec, start_from.provenance)
        if changed is not None and on_warning is not None:
            on_warning(f"{changed}: changed since {start_file or 'the Q-table to start from'} was written with it (its "
                       "provenance records another sha256): its values come from the class as it was")
    values = {state: ValueRow(start) for state, start in starts.items()}
    zeros = [0.0] * n_atomic
    samples = {state: [0] * (n_atomic + len(opts)) for state, opts in mined.items()}
    finder = path_of or path_finder(env, None if on_warning is None else (
        lambda message: on_warning(f"{message}: generate them with interrupt=False; the gate cannot check them")))
    find_path = finder if params.interrupt else None
    # each option's expected path (None: not known, it runs open-loop), found when first needed:
    # most mined options never run
    found_paths: dict[tuple[State, int], tuple[State, ...] | None] = {}

    def path_of_option(state: State, i: int) -> tuple[State, ...] | None:
        key = (state, i)
        if key not in found_paths:
            found_paths[key] = find_path(state, sequences[state][i])
        return found_paths[key]

    tries = _sequence_tries(sequences, n_atomic, find_path is not None)
    built()  # from here on, collections leave the tables made so far alone

    alpha, gamma, epsilon = params.alpha, params.gamma, params.epsilon
    intra, match = params.intra_option, params.match_options
    stream = agent_stream(params.seed)
    random, below = stream.random, stream.integers
    step = env.step
    get_row = values.get
    get_trie = tries.get
    # the episode cap; without one, the tick count at which a long episode is reported instead
    # (checked where the cap is, so the loop pays nothing more; 0: never reached)
    cap = params.max_ticks or (LONG_EPISODE if on_warning is not None and env.episodic else 0)
    margin = 0.0  # the selection margin of the values so far, for the interruption rule

    decisions = ticks = episodes = options_executed = episode_ticks = 0
    returned = 0.0  # Σ rewards so far, for the learning curve
    curve = CurveKeeper() if keep_curve else None
    curve_every = math.inf if env.episodic else CURVE_TICKS  # episodic: a point per episode
    next_point = curve_every
    by_decisions = decisions_budget < math.inf  # what progress counts: decisions, or episodes
    active: list[_Track] = []  # the sequences being followed, one per tick they started at
    state, _ = env.reset(seed=params.seed)
    _check_states_match(state, env.spec, mined, start_from, start_file)
    row = get_row(state)
    if row is None:
        row = values[state] = ValueRow(zeros.copy())
    started = time.perf_counter()
    while decisions < decisions_budget and episodes < episodes_budget:
        if find_path is not None and decisions % MARGIN_EVERY == 0:
            margin = params.tolerance * max((abs(q) for r in values.values() for q in r.values[:n_atomic]), default=0.0)
        # ε-greedy over the state's atomic actions and options, ties broken by the stream
        choice = below(len(row.values)) if random() < epsilon else row.greedy(below)
        decisions += 1
        path = None
        if choice < n_atomic:
            sequence = (choice,)
            one_step = True
        else:
            sequence = sequences[state][choice - n_atomic]
            if find_path is not None:
                path = path_of_option(state, choice - n_atomic)
            one_step = intra
            options_executed += 1
        start_row = here = row
        start_samples = here_samples = samples.get(state)
        discounted = 0.0
        discount = 1.0
        stopped = None

        # run the choice one tick at a time (an option as generated code runs it: it stops at an
        # episode end, and where the interruption rule says so)
        for i, action in enumerate(sequence):
            if i and path is not None:
                atomic = here.values
                stopped = stop_reason(state, path[i], atomic[action], max(atomic[:n_atomic]), margin)
                if stopped is not None:
                    break
            if match:
                trie = get_trie(state)
                if trie is not None:
                    active.append(_Track(trie, here))
            next_state, reward, terminated, truncated, _ = step(action)
            if reward - reward != 0.0:
                raise bad_reward(env, f"tick {ticks} of learning", state, action, reward)
            state = next_state
            ticks += 1
            episode_ticks += 1
            if episode_ticks == cap:
                if params.max_ticks is not None:
                    truncated = True
                else:
                    on_warning(f"episode {episodes + 1} has run {LONG_EPISODE:,} ticks without "
                               "ending: if this environment's episodes never end, stop (Ctrl-C) "
                               "and learn again with max_ticks=N to truncate each after N ticks")
                    cap = 0
            next_row = get_row(state)
            if next_row is None:
                next_row = values[state] = ValueRow(zeros.copy())
            bootstrap = 0.0 if terminated else next_row.best
            if one_step:  # deciding this action here costs a decision
                here.move_towards(action, reward - cost + gamma * bootstrap, alpha)  # smdp_target, k = 1
                if here_samples is not None:
                    here_samples[action] += 1
            ended = terminated or truncated
            if active:
                # every option spelled by the actions just run, from where it was spelled from,
                # gets an SMDP update (on an episode end: every option cut short there)
                following = []
                for track in active:
                    children = track.node.children
                    if children is None:
                        children = track.node.grow()
                    node = children.get(action)
                    if node is None:
                        continue
                    track.discounted += track.discount * reward
                    track.discount *= gamma
                    # off the path, the options below this node stop here: each gets these ticks
                    expected = node.expected
                    if expected is UNRESOLVED:
                        start, option_index, depth = node.lookup
                        found = path_of_option(start, option_index)
                        expected = node.expected = None if found is None else found[depth]
                    if ended or (expected is not None and state != expected):
                        # the option would have been one decision: smdp_target
                        track.row.move_all(node.below, track.discounted + track.discount * bootstrap - cost, alpha)
                        node.below_updates += 1
                    else:
                        if node.ending:
                            track.row.move_all(node.ending, track.discounted + track.discount * bootstrap - cost, alpha)
                            node.ending_updates += 1
                        if node.continues:
                            track.node = node
                            following.append(track)
                active = following
            returned += reward
            discounted += discount * reward
            discount *= gamma
            here = next_row
            here_samples = samples.get(state)
            if ended:
                break

        # an option learns from the ticks it ran, ending where it stopped (matching has done that
        # unless the value check stopped it, on its path)
        if choice >= n_atomic and (not match or stopped == NOT_WORTH_IT):
            start_row.move_towards(choice, smdp_target(discounted, discount, bootstrap, False, cost), alpha)
            start_samples[choice] += 1
        if ended:
            episodes += 1
            episode_ticks = 0
            state, _ = env.reset()
            next_row = get_row(state)
            if next_row is None:
                next_row = values[state] = ValueRow(zeros.copy())
        if ended or ticks >= next_point:
            if curve is not None:
                curve.add(ticks, episodes, returned)
            next_point = ticks + curve_every
            if progress is not None:
                progress(decisions, decisions_budget) if by_decisions else progress(episodes, episodes_budget)
        row = next_row
    seconds = time.perf_counter() - started

    qtable = QTable(list(actions), sim=env.describe())
    for state, row in values.items():
        qtable.atomic[state] = row.values[:n_atomic]
        opts = mined.get(state)
        if opts:
            qtable.options[state] = {o.actions: q for o, q in zip(opts, row.values[n_atomic:])}
    for state, trie in tries.items():
        trie.count_updates(samples[state])
    option_samples = {
        state: {o.actions: n for o, n in zip(opts, samples[state][n_atomic:])} for state, opts in mined.items()
    }
    atomic_samples = {state: counts[:n_atomic] for state, counts in samples.items()}
    metrics = dict(env.metrics)  # before the gate's rollouts
    selected = select_adaptations(
        qtable, options, option_samples, atomic_samples, params.tolerance, params.select,
        same_maneuver=replay_signature(env),
    )
    checks: list[GateCheck] = []
    if params.gate_rollouts:
        gate_started = time.perf_counter()
        runs = {state: dict(zip((o.actions for o in mined[state]), sequences[state])) for state in mined}
        margin = selection_margin(qtable, params.tolerance)
        for a in selected:
            if gate_progress is not None:
                gate_progress(len(checks), len(selected))
            checks.append(check_adaptation(
                env, qtable, a, runs[a.state][a.actions], params.gate_rollouts, cost,
                None if find_path is None else find_path(a.state, runs[a.state][a.actions]), margin,
            ))
        if gate_progress is not None:
            gate_progress(len(checks), len(selected))
        selected = [c.adaptation for c in checks if c.verdict != "rejected"]
        seconds += time.perf_counter() - gate_started
    if finder is not None:  # the adaptations' paths, even if learned open-loop
        walked = []
        for a in selected:
            sequence = sequences[a.state][[o.actions for o in mined[a.state]].index(a.actions)]
            path = finder(a.state, sequence) or ()
            unnamed = next((state for state in path if context_or_none(state) is None), None)
            if unnamed is None:
                walked.append(replace(a, path=path))
            elif on_warning is not None:  # a path's states are held to the rule of names (docs/commands/generate.md)
                on_warning(f"left out the adaptation of state {state_text(a.state)}: its path passes through state "
                           f"{state_text(unnamed)}, which no context can be named after")
        selected = walked
    selected = _generatable(selected, on_warning)
    in_file = {a.context for a in selected}  # the gate's verdicts on adaptations left out since, dropped
    checks = [c for c in checks if c.verdict == "rejected" or c.adaptation.context in in_file]
    return LearnResult(
        qtable=qtable,
        samples=option_samples,
        atomic_samples=atomic_samples,
        adaptations=selected,
        decisions=decisions,
        ticks=ticks,
        episodes=episodes,
        options_executed=options_executed,
        seconds=seconds,
        metrics=metrics,
        curve=None if curve is None else (
            curve.curve("episodes") if env.episodic else curve.curve("ticks", (ticks, episodes, returned))),
        decision_cost=cost,
        checks=checks,
        params=params,
    )


def _other_params(recorded: Any, now: Mapping[str, Any]) -> str | None:
    """The parameters a file's simulator was run with that differ from those it runs with now
    (``speed_limit 50, now 60``; the first three, and how many more), None when none does."""
    if not isinstance(recorded, Mapping):
        return None
    differ = [f"{name} {short(recorded.get(name))}, now {short(now.get(name))}"
              for name in sorted(set(recorded) | set(now)) if recorded.get(name) != now.get(name)]
    if not differ:
        return None
    return "; ".join(differ[:3]) + (f"; and {len(differ) - 3} more" if len(differ) > 3 else "")


def _generatable(adaptations: Sequence[Adaptation], on_warning: Callable[[str], None] | None) -> list[Adaptation]:
    """The adaptations ``generate`` can write (the others are left out, and said, as those of a
    state no context can be named after are, so that the file ``learn`` writes generates): none
    runs an action that no language names as a method (``go-up``), and no two contexts' file
    names differ only in case (``Context_idle``, ``Context_Idle``: one file on macOS or Windows;
    the first in state order is kept). An action that only some languages refuse (a reserved
    word of one) is left to ``generate --lang`` of those, as ``record`` and ``mine`` warn."""
    kept: list[Adaptation] = []
    files: dict[str, str] = {}  # a context's file name, case folded -> the context kept
    for a in adaptations:
        unnamable = next((action for action in a.actions
                          if all(names.method_problem(action) for names in METHOD_NAMES.values())), None)
        other = files.setdefault(a.context.lower(), a.context) if unnamable is None else None
        if unnamable is not None:
            problem = f"it runs action {short(unnamable)}, which no generated code can call (expected " \
                      f"{METHOD_NAMES['py'].method_problem(unnamable)})"
        elif other != a.context:
            problem = f"its context {a.context}'s file name differs from {other}'s only in case"
        else:
            kept.append(a)
            continue
        if on_warning is not None:
            on_warning(f"left out the adaptation of state {state_text(a.state)}: {problem}")
    return kept


UNRESOLVED = object()  # a trie node's expected state, not looked up yet


@contextmanager
def _collector_spared() -> Iterator[Callable[[], None]]:
    """Keep the cyclic garbage collector off the learner's tables. Where states have thousands
    of options the tables are hundreds of thousands of containers (81,516 options of up to 24
    actions: their sequences, and the trie nodes learning reaches; built whole, the tries were
    600,000 nodes), none of them garbage, and every collection that traverses them costs
    seconds: building whole tries with the collector on took 9x as long (12.9 s of CPU against
    1.4 s), and learning on them spent most of its time in collections. So the collector is
    paused while the tables are built; then (``built()``) ``gc.freeze()`` moves every object
    alive into the permanent generation, which collections never traverse, and the collector
    runs again for what learning makes. When learning ends the objects are unfrozen; the tables
    hold no cycles and go by reference counting. A caller that froze objects itself keeps them
    frozen: nothing is frozen or unfrozen then. The collector is process-wide: learning in
    several threads at once (a sweep's workers) ends with it enabled as found, whatever the
    order; only the sparing may be lost for a thread."""
    enabled, caller_froze = gc.isenabled(), gc.get_freeze_count() > 0
    gc.disable()

    def built() -> None:
        if not caller_froze:
            gc.freeze()
        if enabled:
            gc.enable()

    try:
        yield built
    finally:
        if not caller_froze:
            gc.unfreeze()
        if enabled:
            gc.enable()


class _StateOptions(typing.NamedTuple):
    """What every node of one state's trie shares: the state, its options' action sequences
    (column = ``n_atomic`` + index), and whether nodes look their expected state up."""

    state: State
    sequences: tuple[tuple[int, ...], ...]
    n_atomic: int
    interrupt: bool


class _TrieNode:
    """A node of a state's option trie, reached by the ``depth`` actions on its way from the
    root; its children (by next action) are made the first time a track asks for them
    (``grow``): of a trie's nodes, learning reaches few (81,516 options of up to 24 actions have
    600,000; 100,000 ticks reach some thousands).

    ``ending``: the columns (``n_atomic`` + option index) of the options that end here;
    ``below``: those that end here or further down, in column order; ``continues``: whether
    some go further. ``expected``: the state expected after these actions, before the next
    action of the options below (their paths agree on a shared start: they are replays of the
    same actions from the same state): ``UNRESOLVED`` until looked up in the path of ``lookup``
    = (start state, option index, depth), that of the first option through here that goes
    further; None when not checked (no option continues below, or interruption off).
    ``ending_updates`` and ``below_updates`` count the SMDP updates matching gave ``ending``
    and ``below`` (each column's count is the sum over its way, added when learning ends:
    ``count_updates``)."""

    __slots__ = ("options", "depth", "children", "ending", "below", "continues", "expected", "lookup",
                 "ending_updates", "below_updates")

    def __init__(self, options: _StateOptions, depth: int, ending: tuple[int, ...], below: tuple[int, ...]) -> None:
        self.options = options
        self.depth = depth
        self.children: dict[int, _TrieNode] | None = None  # not made yet
        self.ending = ending
        self.below = below
        self.continues = len(below) > len(ending)
        self.expected: Any = None
        self.lookup: tuple[State, int, int] | None = None
        self.ending_updates = self.below_updates = 0

    def grow(self) -> dict[int, _TrieNode]:
        """The children, made now: the columns below grouped by their next action."""
        options, depth = self.options, self.depth
        ending: dict[int, list[int]] = {}
        below: dict[int, list[int]] = {}
        further: dict[int, int] = {}  # by action, the first option that goes past the child
        for column in self.below:
            sequence = options.sequences[column - options.n_atomic]
            if len(sequence) > depth:
                action = sequence[depth]
                below.setdefault(action, []).append(column)
                if len(sequence) == depth + 1:
                    ending.setdefault(action, []).append(column)
                elif action not in further:
                    further[action] = column - options.n_atomic
        children = self.children = {}
        for action, columns in below.items():
            child = children[action] = _TrieNode(options, depth + 1, tuple(ending.get(action, ())), tuple(columns))
            if options.interrupt and action in further:
                child.expected, child.lookup = UNRESOLVED, (options.state, further[action], depth + 1)
        return children

    def count_updates(self, counts: list[int]) -> None:
        """Add to ``counts`` (the row's updates, by column) those matching gave the options of
        the nodes made below this one (only those can have any)."""
        made = [self]
        while made:
            node = made.pop()
            if node.children is not None:
                made.extend(node.children.values())
            if node.ending_updates:
                for column in node.ending:
                    counts[column] += node.ending_updates
            if node.below_updates:
                for column in node.below:
                    counts[column] += node.below_updates


class _Track:
    """A sequence of ticks being followed through a state's trie, from the tick it began at:
    the node its actions reach, the row of the state it began in, and Σ γⁱ rᵢ and γᵏ so far."""

    __slots__ = ("node", "row", "discounted", "discount")

    def __init__(self, node: _TrieNode, row: ValueRow) -> None:
        self.node = node
        self.row = row
        self.discounted = 0.0
        self.discount = 1.0


def _sequence_tries(
    sequences: Mapping[State, tuple[tuple[int, ...], ...]], n_atomic: int, interrupt: bool
) -> dict[State, _TrieNode]:
    """Per state, the root of its options' trie (``_TrieNode``), to follow the ticks as they
    run. With ``interrupt``, each node that options continue below is told where to find the
    state expected there: in the path of the first option through it."""
    tries = {}
    for state, state_sequences in sequences.items():
        options = _StateOptions(state, state_sequences, n_atomic, interrupt)
        tries[state] = _TrieNode(options, 0, (), tuple(range(n_atomic, n_atomic + len(state_sequences))))
    return tries


def _budget(env: Any, params: LearnParams) -> tuple[float, float]:
    """(decisions, episodes) limits; the one not given is unlimited."""
    decisions, episodes = params.decisions, params.episodes
    if decisions is None and episodes is None:
        if env.episodic:
            episodes = DEFAULT_EPISODES
        else:
            decisions = DEFAULT_DECISIONS
    if not env.episodic and (episodes is not None or params.max_ticks is not None):
        raise AutocopError(
            f"{env.spec} is a continuing task (it has no episodes): give a budget of decisions "
            "(decisions=N), without max_ticks=N"
        )
    return (
        math.inf if decisions is None else decisions,
        math.inf if episodes is None else episodes,
    )


def _check_states_match(
    first: State, spec: str, mined: Mapping[State, Any], start_from: QTable | None,
    start_file: str | None,
) -> None:
    """The states of the options and of the Q-table to start from (read from ``start_file``) have
    the simulator's width and kinds (its first state's): options mined from another system's log
    would never run, or run in the wrong states (``True == 1``), and learn would say that none is
    worth it."""
    source = f"the states of {spec}"
    check_states_like(mined, first, "options", source)
    if start_from is not None:
        check_states_like(start_from.atomic, first, start_file or START_FROM, source)


def _warm_start(
    values: dict[State, list[float]],
    mined: Mapping[State, tuple[Option, ...]],
    start_from: QTable,
    start_file: str | None,
    actions: tuple[str, ...],
    shift: float,
) -> None:
    """Start from ``start_from``'s values (read from ``start_file``), its atomic ones moved by
    ``shift`` (``_cost_shift``)."""
    if tuple(start_from.actions) != actions:
        line = None if start_file is None else line_of(start_file, ("actions",))
        raise InputError(start_file or START_FROM, f"the simulator's actions {list(actions)}",
                         line=line, field="actions", got=list(start_from.actions))
    n_atomic = len(actions)
    for state, atomic in start_from.atomic.items():
        row = values.setdefault(state, [0.0] * n_atomic)
        row[:n_atomic] = [q + shift for q in atomic]
    for state, known in start_from.options.items():
        row = values.get(state)
        for i, option in enumerate(mined.get(state, ())):
            if option.actions in known:
                row[n_atomic + i] = known[option.actions]


def _cost_shift(start_from: QTable, cost: float, gamma: float) -> float:
    """What η changes in an atomic value learned at another η₀ (the table's provenance; 0 for
    the table ``record`` writes): a policy that decides every tick pays (η − η₀) / (1 − γ) more
    over a continuing task, at most that over an episodic one. Without the shift an action that
    learning never tries keeps a value free of the cost and looks better than the ones it does
    try; with γ = 1 the sum has no bound and nothing is shifted."""
    recorded = (start_from.provenance.get("parameters") or {}).get("decision_cost", 0.0)
    if isinstance(recorded, bool) or not isinstance(recorded, (int, float)) or gamma >= 1.0:
        return 0.0
    return -(cost - float(recorded)) / (1.0 - gamma)


# ---- selection ------------------------------------------------------------------------------


def select_adaptations(
    qtable: QTable,
    options: OptionSet,
    samples: Mapping[State, Mapping[tuple[str, ...], int]] | None = None,
    atomic_samples: Mapping[State, Sequence[int]] | None = None,
    tolerance: float = 0.05,
    select: Literal["best-value", "tolerance", "best-option"] = "best-value",
    same_maneuver: Callable[[State, tuple[str, ...]], Hashable] | None = None,
    margin: float | None = None,
) -> list[Adaptation]:
    """One adaptation per state whose best option is worth it (module docstring), sorted by state.

    ``samples`` and ``atomic_samples`` (from ``LearnResult``) say how many updates each option
    and each atomic action received while learning: a value never updated is only its starting
    guess and takes no part. Without them every value counts as learned. ``same_maneuver``
    (``replay_signature``) groups the options of a state that are one maneuver. ``margin`` (the
    tolerance rule only) is ``selection_margin(qtable, tolerance)``, for a caller that has it.
    """
    if select != "tolerance":
        margin = 0.0  # the paper's rule: the option must have the highest value of its state
    elif margin is None:
        margin = selection_margin(qtable, tolerance)
    chosen: list[Adaptation] = []
    for entry in sorted(options.states, key=lambda e: state_sort_key(e.state)):
        state = entry.state
        context = context_or_none(state)
        if context is None:
            continue  # no adaptation can be named after it (learn says so before learning)
        known = qtable.options.get(state, {})
        atomic = qtable.atomic.get(state)
        learned = samples.get(state, {}) if samples is not None else None
        candidates = [  # (the updates first: most options of a wide state have none)
            (option, known[option.actions]) for option in entry.options
            if (learned is None or learned.get(option.actions, 0) > 0) and option.actions in known
        ]
        if not candidates or atomic is None:
            continue
        counts = atomic_samples.get(state) if atomic_samples is not None else None
        learned_atomic = [q for i, q in enumerate(atomic) if counts is None or counts[i] > 0]
        if select != "best-option":
            if not learned_atomic:
                continue  # nothing to compare the options with
            best_atomic = max(learned_atomic)
            # A maneuver is worth one of its options' values, so when no option reaches the
            # rule's bar the state gets nothing, whatever the maneuvers: no replay to find them.
            if max(q for _, q in candidates) < best_atomic - margin:
                continue
        if same_maneuver is not None:
            candidates = _one_per_maneuver(state, candidates, same_maneuver, learned, qtable.actions)
        ranked = [(option.actions, option.count, q) for option, q in candidates]
        if select == "best-option":
            best_atomic = max(learned_atomic or atomic)
            picked = _most_seen(ranked, max(q for _, _, q in ranked))
        else:
            picked = choose_option(ranked, best_atomic, margin)
            if picked is None:
                continue
        actions, count, q = picked
        chosen.append(Adaptation(context, state, actions, q, best_atomic, count))
    return chosen




Ranked = tuple[tuple[str, ...], int, float]  # an option of a state: (actions, count, q)


def choose_option(candidates: Sequence[Ranked], best_atomic: float, margin: float = 0.0) -> Ranked | None:
    """The selection rule for one state (module docstring; ``learn`` and the online loop both
    ask it). With ``margin`` 0, the paper's rule: the best of ``candidates`` when its value is at
    least ``best_atomic`` (the highest value of the state), None otherwise; equal values go to
    the most seen, then the shortest. With a margin (the tolerance rule): None when the best is
    below ``best_atomic − margin``; else, of those within the margin of the best value (option
    or atomic), the most seen, then the shortest."""
    best_option = max([q for _, _, q in candidates])
    if best_option < best_atomic - margin:
        return None
    return _most_seen(candidates, max(best_atomic, best_option) - margin)


def _most_seen(candidates: Sequence[Ranked], floor: float) -> Ranked:
    """Of the candidates valued at least ``floor``, the first with the smallest (−count, length,
    −q, actions) (a loop: the online loop asks every batch, for every changed state)."""
    chosen: Ranked | None = None
    chosen_key: tuple = ()
    for candidate in candidates:
        actions, count, q = candidate
        if q >= floor:
            key = (-count, len(actions), -q, actions)
            if chosen is None or key < chosen_key:
                chosen, chosen_key = candidate, key
    assert chosen is not None  # the best candidate is at least the floor
    return chosen


def _replay_env(env: Any) -> Any | None:
    """A copy of ``env`` where no new traffic arrives (None: it cannot be rebuilt)."""
    try:
        described = env.describe()
        params = dict(described["params"])
        if "traffic" in params:
            params["traffic"] = False
        return make(described["sim"], params)
    except Exception:  # an environment that cannot be rebuilt from its description
        return None


def replay_signature(env: Any) -> Callable[[State, tuple[str, ...]], Hashable] | None:
    """What an option does, to tell options that are one maneuver apart: the ticks (next state,
    reward, termination, goal event) of its open-loop run from its state in a copy of ``env``
    where no new traffic arrives, reset with seed 0 (without a seed where the copy is
    ``deterministic``: the seed would change nothing, and a seeded reset costs more than a
    short run). ``None`` when the environment cannot be rebuilt or started in a given state
    (then every option stands on its own)."""
    replay = _replay_env(env)
    if replay is None:
        return None
    seed = None if getattr(replay, "deterministic", False) else 0
    # names stepped as indices, as `step` would look them up (the first of a name): a name costs
    # each step that look-up; one the environment does not have is stepped as it is, and fails there
    first_index: dict[str, int] = {}
    for i, name in enumerate(replay.actions):
        first_index.setdefault(name, i)
    index_of = first_index.get

    def signature(state: State, actions: tuple[str, ...]) -> Hashable:
        ticks = []
        try:
            start_in(replay, seed, state)
            for action in actions:
                next_state, reward, terminated, truncated, info = replay.step(index_of(action, action))
                ticks.append((next_state, reward, terminated, info.get("goal_event")))
                if terminated or truncated:
                    break
        except Exception:  # cannot start there, or an adaptation token: its own maneuver
            return actions
        return tuple(ticks)

    return signature


PATH_REPLAYS = 32  # replays of an option whose outcome is random, for its most likely path


def start_in(env: Any, seed: int | None, state: State) -> State:
    """``env.reset(seed=seed, state=state)``, refused when the episode starts elsewhere: a class
    that ignores ``state`` would give every replay from that state another one's path (which
    ``generate`` then refuses) and every gate rollout another state's returns."""
    start = env.reset(seed=seed, state=state)[0]
    if start != state:
        raise StartedElsewhere(f"reset(state={state_text(state)}) started in {state_text(start)}")
    return start


class StartedElsewhere(AutocopError):
    """``reset(state=S)`` started an episode in another state than S."""


def path_finder(
    env: Any, on_started_elsewhere: Callable[[str], None] | None = None,
) -> Callable[[State, Sequence[int | str]], tuple[State, ...] | None] | None:
    """The path an option expects (``execution``): the state before each of its atomic actions,
    from its open-loop replay in a copy of ``env`` where no new traffic arrives (seeded once,
    then reset in the option's state for each run: a seeded reset costs more than a short
    replay). When three runs agree, that is the path (a deterministic simulator; one run where
    the copy says it is, ``deterministic``: the others could only agree). Otherwise the
    outcome is random (a slippery lake): the copy is reset with seed 0 and the path is built
    step by step from ``PATH_REPLAYS`` runs, each state the most common one among the runs that
    followed the path so far (the first seen on a tie), which depends on the option alone. A
    run whose episode ends before the last action expects its last state from there on. The finder answers None for an option it cannot replay (a state the simulator cannot
    start in, or whose reset starts elsewhere: ``on_started_elsewhere`` hears of that, once);
    ``path_finder`` is None when the environment cannot be rebuilt."""
    replay = _replay_env(env)
    if replay is None:
        return None
    try:
        replay.reset(seed=0)
    except Exception:
        return None
    checked = not getattr(replay, "deterministic", False)  # are runs compared
    tell = on_started_elsewhere

    def run(state: State, actions: Sequence[int | str], seed: int | None = None) -> list[State]:
        path = [start_in(replay, seed, state)]
        for action in actions[:-1]:
            following, _, terminated, truncated, _ = replay.step(action)
            path.append(following)
            if terminated or truncated:
                break
        return path + [path[-1]] * (len(actions) - len(path))

    def find(state: State, actions: Sequence[int | str]) -> tuple[State, ...] | None:
        try:
            first = run(state, actions)
            if not checked or first == run(state, actions) == run(state, actions):
                return tuple(first)
            runs = [run(state, actions, 0)] + [run(state, actions) for _ in range(1, PATH_REPLAYS)]
        except StartedElsewhere as exc:
            nonlocal tell
            if tell is not None:
                tell(f"simulator '{env.spec}': {exc}: an environment must start in the state it is given (or "
                     "raise); the options of such states have no path to follow")
                tell = None
            return None
        except Exception:  # cannot start there
            return None
        path: list[State] = []
        for k in range(len(actions)):
            seen: dict[State, int] = {}
            for taken in runs:
                seen[taken[k]] = seen.get(taken[k], 0) + 1
            path.append(max(seen, key=seen.__getitem__))  # the first seen wins a tie
            runs = [taken for taken in runs if taken[k] == path[-1]]
        return tuple(path)

    return find


def _one_per_maneuver(
    state: State,
    candidates: list[tuple[Option, float]],
    same_maneuver: Callable[[State, tuple[str, ...]], Hashable],
    learned: Mapping[tuple[str, ...], int] | None,
    actions: Sequence[str],
) -> list[tuple[Option, float]]:
    """Options of one state that do the same thing tick for tick (in lane 0, ``steer_right``
    changes nothing, so (steer_right, steer_left, steer_right) is the overtake (straight,
    steer_left, steer_right)) are one maneuver: it counts every time any of them was seen, takes
    the value of its most updated member, and is written with the simulator's earliest actions
    (its first action is its base behaviour: driving straight), so no idle steer is kept."""
    index = {name: i for i, name in enumerate(actions)}
    groups: dict[Hashable, list[tuple[Option, float]]] = {}
    for option, q in candidates:
        groups.setdefault(same_maneuver(state, option.actions), []).append((option, q))
    merged = []
    for members in groups.values():
        if len(members) == 1:  # its own maneuver: it stands as it is (most groups, on a wide state)
            merged.append(members[0])
            continue
        written = min(members, key=lambda oq: [index.get(a, len(index)) for a in oq[0].actions])[0]
        _, q = max(members, key=lambda oq: (learned or {}).get(oq[0].actions, 0))
        count = sum(option.count for option, _ in members)
        merged.append((replace(written, count=count), q))
    return merged


# ---- the no-regression gate ------------------------------------------------------------------

GATE_EPISODE_TICKS = 100  # an episodic rollout runs to the episode's end, at most this many ticks
GATE_TAIL_TICKS = 20  # a continuing one this many ticks after the option's
GATE_MORE_ROLLOUTS = 8  # a candidate that looks worse but is not yet shown to be: up to 8× the rollouts


@dataclass(frozen=True)
class GateCheck:
    """The gate's verdict on one selected adaptation: ``kept``, ``rejected`` (its cost-adjusted
    return is below the atomic policy's beyond the 95 % interval of the paired difference), or
    ``unchecked`` (the simulator cannot start in its state: it is kept, and said so)."""

    adaptation: Adaptation
    verdict: Literal["kept", "rejected", "unchecked"]
    option: Summary | None = None  # cost-adjusted return: the option, then the atomic policy
    atomic: Summary | None = None  # the atomic policy from the same state, same seeds
    difference: Summary | None = None  # option − atomic, seed by seed
    reason: str = ""
    ticks: int = 0  # simulator ticks the rollouts ran

    def line(self) -> str:
        """What ``learn`` prints about a rejected or unchecked adaptation."""
        name = self.adaptation.context
        if self.verdict == "unchecked":
            return f"unchecked {name}: {self.reason}; kept"
        assert self.option is not None and self.atomic is not None and self.difference is not None
        return (
            f"{self.verdict} {name}: return {_interval_text(self.option)} vs atomic "
            f"{_interval_text(self.atomic)} (difference {_interval_text(self.difference)})"
        )

    def document(self) -> dict[str, Any]:
        """Its entry under ``rejected`` in adaptations.yaml."""
        a = self.adaptation
        entry: dict[str, Any] = {
            "context": a.context, "state": list(a.state), "actions": list(a.actions),
            "q": round(float(a.q), 6), "best_atomic_q": round(float(a.best_atomic_q), 6), "count": a.count,
        }
        for name in ("option", "atomic", "difference"):
            summary = getattr(self, name)
            if summary is not None:
                entry[f"{name}_return"] = {"mean": _round6(summary.mean), "ci95": [_round6(summary.low), _round6(summary.high)]}
        return entry


def check_adaptation(
    env: Any, qtable: QTable, adaptation: Adaptation, sequence: Sequence[int], rollouts: int, cost: float,
    path: Sequence[State] | None = None, margin: float = 0.0,
) -> GateCheck:
    """The no-regression gate for one adaptation: ``rollouts`` pairs of runs from its state,
    each pair on one seed of the simulator (``env.reset(seed=i, state=state)``: its own traffic
    or slipping), the option then the greedy atomic policy against the atomic policy alone. A
    run is scored as the evaluation scores a system: its plain return minus η per decision (the
    option is one), over the rest of the episode (at most 100 ticks) for an episodic task, over
    the option's ticks and 20 more for a continuing one (both arms run as many). Rejected when
    the 95 % interval of the paired difference (option − atomic) lies below 0. While the
    interval holds 0 but its mean is below 0, the rollouts are doubled, up to 8 × ``rollouts``:
    a candidate that looks worse gets the evidence to be rejected (more rollouts can only keep
    one whose mean comes back to 0 or above). With ``path``, the option runs as generated code
    runs it: it hands over to the atomic policy where the interruption rule says so (``margin``:
    the value check's, on the table's atomic values)."""
    state = adaptation.state
    horizon = GATE_EPISODE_TICKS if env.episodic else len(sequence) + GATE_TAIL_TICKS
    atomic = qtable.atomic
    with_option: list[float] = []
    without: list[float] = []
    ticks = 0
    target = rollouts
    while True:
        try:
            for seed in range(len(with_option), target):
                for scores, first in ((with_option, sequence), (without, ())):
                    here = start_in(env, seed, state)
                    score, run = _rollout(env, here, first, atomic, horizon, cost, path, margin)
                    scores.append(score)
                    ticks += run
        except BadReward:  # not a state the simulator cannot start in: the run's error
            raise
        except (AutocopError, TypeError, ValueError, NotImplementedError) as exc:
            detail = str(exc) if isinstance(exc, AutocopError) else f"{type(exc).__name__}: {exc}"
            return GateCheck(adaptation, "unchecked", reason=f"the simulator cannot start in state {state_text(state)} ({detail})", ticks=ticks)
        difference = summarize([a - b for a, b in zip(with_option, without)])
        noise = 1e-9 * max(1.0, abs(difference.mean))
        if difference.high < -noise or difference.mean >= -noise or target >= GATE_MORE_ROLLOUTS * rollouts:
            break
        target *= 2
    verdict = "rejected" if difference.high < -noise else "kept"
    return GateCheck(adaptation, verdict, summarize(with_option), summarize(without), difference, ticks=ticks)


def _rollout(
    env: Any, here: State, first: Sequence[int], atomic: Mapping[State, list[float]], horizon: int, cost: float,
    path: Sequence[State] | None = None, margin: float = 0.0,
) -> tuple[float, int]:
    """The return minus η per decision of ``first`` (one decision: open-loop, or stopped by the
    interruption rule along ``path``) then the greedy atomic policy, until the episode ends or
    for ``horizon`` ticks; and the ticks it ran."""
    total = -cost  # the first decision
    option = len(first)  # the ticks the option runs
    start, step = here, env.step
    for t in range(horizon):
        if 0 < t < option and path is not None:
            row = atomic.get(here)
            if stop_reason(here, path[t], row[first[t]] if row else 0.0, max(row) if row else 0.0, margin):
                option = t
        if t < option:
            action = first[t]
        else:
            if t:
                total -= cost
            row = atomic.get(here)
            action = row.index(max(row)) if row else 0
        following, reward, terminated, truncated, _ = step(action)
        if reward - reward != 0.0:
            raise bad_reward(env, f"tick {t} of a gate rollout from state {state_text(start)}", here, action, reward)
        here = following
        total += reward
        if terminated or truncated:
            return total, t + 1
    return total, horizon


def _round6(value: float) -> float:
    return float(f"{value:.6g}")


def _interval_text(summary: Summary) -> str:
    return f"{summary.mean:.3g} [{summary.low:.3g}, {summary.high:.3g}]"


# ---- adaptations.yaml -----------------------------------------------------------------------


@dataclass(frozen=True)
class AdaptationsFile:
    """The content of an adaptations.yaml file."""

    adaptations: tuple[Adaptation, ...]
    actions: tuple[str, ...]  # the simulator's atomic actions
    sim: dict | None  # {sim, params}: enough to rebuild the simulator with sims.make
    qtable: str | None  # file name of the Q-table, beside the adaptations file
    selection: dict  # {select, decision_cost, gate_rollouts[, tolerance, margin][, interrupt]}
    provenance: dict
    rejected: tuple[Adaptation, ...] = ()  # selected, then rejected by the gate


# The file's types: a file exactly as ``_adaptations_bytes`` writes them is read by typed JSON
# decoding; a hand-edited one by the strict YAML/JSON path, then checked against the same types.


class _AdaptationEntry(msgspec.Struct, forbid_unknown_fields=True, omit_defaults=True):
    context: str
    state: tuple[int | bool | str, ...]
    actions: tuple[str, ...]
    q: float
    best_atomic_q: float
    count: int
    path: tuple[tuple[int | bool | str, ...], ...] = ()  # the state expected before each step


class _Return(msgspec.Struct, forbid_unknown_fields=True):
    mean: float
    ci95: tuple[float, float]


class _RejectedEntry(_AdaptationEntry, forbid_unknown_fields=True, omit_defaults=True):
    """An adaptation the gate rejected, with the cost-adjusted returns it measured."""

    option_return: _Return | None = None
    atomic_return: _Return | None = None
    difference_return: _Return | None = None


class _AdaptationsFile(FileHead, forbid_unknown_fields=True, kw_only=True):
    actions: list[str]
    qtable: str | None = None
    selection: dict[str, Any] = {}
    adaptations: list[_AdaptationEntry] = []
    rejected: list[_RejectedEntry] = []
    unchecked: list[str] = []


_encode = msgspec.json.Encoder().encode


def _adaptations_bytes(document: _AdaptationsFile) -> bytes:
    """adaptations.yaml in ``machine_layout``: JSON (so YAML), one adaptation a line."""
    head = [(name, _encode(getattr(document, name))) for name in ("schema", "provenance", "sim", "actions", "qtable", "selection")]
    lists = [(name, map(_encode, getattr(document, name))) for name in ("adaptations", "rejected", "unchecked")]
    return machine_layout(head, lists)


def write_adaptations(path: str | os.PathLike[str], adaptations: Sequence[Adaptation], **fields: Any) -> None:
    """Write adaptations.yaml (schema autocop/adaptations@1), atomically, sorted by state:
    ``adaptations_text(path, adaptations, **fields)``."""
    atomic_write_text(path, adaptations_text(path, adaptations, **fields))


def adaptations_text(
    path: str | os.PathLike[str],
    adaptations: Sequence[Adaptation],
    *,
    actions: Sequence[str],
    sim: Mapping[str, Any] | None,
    qtable: str | None,
    provenance: Mapping[str, Any],
    selection: Mapping[str, Any] | None = None,
    checks: Sequence[GateCheck] = (),
) -> str:
    """adaptations.yaml's text, sorted by state, for ``path`` (named in its error). ``checks``
    (the gate's verdicts) fill ``rejected`` (each with the returns the gate measured) and
    ``unchecked`` (the contexts kept without a check), after the adaptations."""
    by_state = sorted(checks, key=lambda c: state_sort_key(c.adaptation.state))
    document = _AdaptationsFile(
        schema=f"{ADAPTATIONS_SCHEMA}@1",
        provenance=dict(provenance),
        sim=None if sim is None else dict(sim),
        actions=list(actions),
        qtable=qtable,
        selection=dict(selection or {}),
        adaptations=[_entry(a) for a in sorted(adaptations, key=lambda a: state_sort_key(a.state))],
        rejected=[msgspec.convert(c.document(), _RejectedEntry) for c in by_state if c.verdict == "rejected"],
        unchecked=[c.adaptation.context for c in by_state if c.verdict == "unchecked"],
    )
    try:
        data = _adaptations_bytes(document)
    except UnicodeEncodeError as exc:  # nothing is written
        raise AutocopError(f"{path}: not written: {text_problem(exc)}") from None
    return data.decode("utf-8")


def _entry(a: Adaptation) -> _AdaptationEntry:
    return _AdaptationEntry(a.context, tuple(a.state), tuple(a.actions), round(float(a.q), 6),
                            round(float(a.best_atomic_q), 6), int(a.count), tuple(tuple(s) for s in a.path))


def read_adaptations(path: str | os.PathLike[str]) -> AdaptationsFile:
    """Read and check adaptations.yaml; a bad field raises ``InputError`` naming its line."""
    from autocop_cli.sims import check_sim

    document = load_document(path, ADAPTATIONS_SCHEMA, _AdaptationsFile, machine=_adaptations_bytes)
    content: _AdaptationsFile = document.value
    if not content.actions:
        raise document.error("actions", "a non-empty list of action names", content.actions)
    check_sim(document)  # nothing it names is imported
    named = [(f"{key}[{i}].state", entry.state) for key in ("adaptations", "rejected") for i, entry in enumerate(getattr(content, key))]
    named += [(f"{key}[{i}].path[{k}]", state) for key in ("adaptations", "rejected")
              for i, entry in enumerate(getattr(content, key)) for k, state in enumerate(entry.path)]
    check_file_kinds(document, [state for _, state in named], lambda i: named[i][0])
    lists = {
        key: tuple(_read_adaptation(document, entry, f"{key}[{i}]") for i, entry in enumerate(getattr(content, key)))
        for key in ("adaptations", "rejected")
    }
    return AdaptationsFile(
        lists["adaptations"], tuple(content.actions), content.sim, content.qtable, content.selection,
        content.provenance, lists["rejected"],
    )


def _read_adaptation(document: Any, entry: _AdaptationEntry, at: str) -> Adaptation:
    """One entry of adaptations.yaml's ``adaptations`` (or ``rejected``), checked."""
    try:
        expected_context = context_name(entry.state)
    except AutocopError as exc:
        raise document.error(f"{at}.state", "a state that names a context (" + str(exc).partition(": expected ")[2] + ")",
                             list(entry.state)) from None
    if entry.context != expected_context:
        raise document.error(f"{at}.context", f"'{expected_context}' (the name of its state)", entry.context)
    if not entry.actions:
        raise document.error(f"{at}.actions", "a non-empty list of action names", [])
    if not 0 <= entry.count <= MAX_COUNT:  # (a count of hundreds of digits is one word no docstring can wrap)
        raise document.error(f"{at}.count", "an integer from 0 to 2**63-1", entry.count)
    path = entry.path
    for k, expected in enumerate(path):
        where = f"{at}.path[{k}]"
        if len(expected) != len(entry.state):
            raise document.error(where, f"a state of {width_text(len(entry.state))}", list(expected))
        try:
            context_name(expected)  # what naming refuses, a path refuses too
        except AutocopError:
            raise document.error(where, "a list of ints, booleans or strings of ASCII letters and digits",
                                 list(expected)) from None
    if path and path[0] != entry.state:
        raise document.error(f"{at}.path[0]", f"the adaptation's state {list(entry.state)}", list(path[0]))
    return Adaptation(entry.context, entry.state, entry.actions, entry.q, entry.best_atomic_q, entry.count, path)


# ---- the command ----------------------------------------------------------------------------

# The adaptations the paper reports (Table 1, Listings 4-5; the robot's path in §4.2) and the
# (60,0,2) overtake of docs/simulators.md, shown beside the learned ones.
PAPER_ADAPTATIONS: dict[str, dict[State, tuple[str, ...]]] = {
    "driving": {
        (50, 0, 1): ("steer_left", "speed_up", "steer_right"),
        (60, 0, 1): ("steer_left", "steer_right"),
        (60, 0, 2): ("straight", "steer_left", "steer_right"),
    },
    "warehouse": {
        (0, 0, True): ("east", "south", "east"),
        (2, 3, False): ("south", "west", "west", "south", "dropoff"),
    },
}


_NOT_JSON = (".csv", ".tsv", ".jsonl", ".yaml", ".yml", ".txt")  # names that promise another format


def learn_file(
    options_path: str | os.PathLike[str],
    output: str | os.PathLike[str] = "adaptations.yaml",
    *,
    sim: str | None = None,
    config: str | os.PathLike[str] | None = None,
    params: LearnParams = LearnParams(),
    qtable_out: str | os.PathLike[str] | None = None,
    in_force: str | os.PathLike[str] | None = None,
    start_from: str | os.PathLike[str] | None = None,
    hyperparams_file: str | os.PathLike[str] | None = None,
    curve_out: str | os.PathLike[str] | None = None,
    progress: Callable[[int, int], None] | None = None,
    on_warning: Callable[[str], None] | None = warn,
    gate_progress: Callable[[int, int], None] | None = None,
) -> LearnResult:
    """``autocop learn``: read options.yaml (``"-"``: standard input, named ``<stdin>`` in errors
    and in the provenance, with the sha256 of the bytes read), learn against the simulator, write
    adaptations.yaml and the Q-table (default ``qtable.json`` beside it), and with ``curve_out``
    the learning curve (``autocop/learning-curve@1``, for ``autocop report``). The result's
    ``provenance`` is the files'.

    A hyperparameter ``params`` does not give comes from ``hyperparams_file`` (``--hyperparams``),
    else from what the options' trace was recorded with, else from the catalog
    (``sims/catalog.yaml``); a budget not given, from the file or the catalog, else 8000
    decisions (continuing task) or 600 episodes (episodic); an episode cap (``max_ticks``) not
    given, the one the trace was recorded with (``record --max-ticks``). All of them go into the
    provenance.

    ``sim`` defaults to the simulator the options' trace was recorded with, and its parameters
    to the recorded ones (``config``, a YAML file, overrides them). ``in_force`` is an
    adaptations.yaml whose adaptations expand the adaptation tokens found in options.
    ``start_from`` is a Q-table file (e.g. the atomic one ``autocop record --qtable-out`` wrote)
    whose values learning starts from. ``progress`` and ``gate_progress`` are ``learn``'s.
    """
    if curve_out is not None and Path(curve_out).suffix.lower() in _NOT_JSON:  # (said before learning)
        raise AutocopError(f"--curve {curve_out}: the learning curve is written as JSON (autocop/learning-curve@1, "
                           "what autocop report --learning reads): name it .json")
    piped = None  # the sha256 of the options read from standard input (options_path "-")
    if str(options_path) == STDIN:
        options_path, piped = read_piped_document("options")
    options = read_options(options_path)
    recorded = options.sim or {}
    name = sim or recorded.get("sim")
    if name is None:
        raise AutocopError(f"{options_path}: the options name no simulator (mined from a foreign log): give sim=SIM")
    base = dict(recorded.get("params") or {}) if recorded.get("sim") == name else {}
    if config is not None:
        overridden = read_config(config)  # a bad file is reported here, before anything is built
        base = {k: v for k, v in base.items() if k not in overridden}
    env = make(name, config, **base)

    mined = options.provenance.get("parameters")
    recorded_hyperparams = mined.get("hyperparams") if isinstance(mined, dict) else None
    params = params.with_defaults({
        **catalog.hyperparams(name, user_file=hyperparams_file,
                              recorded=recorded_hyperparams if isinstance(recorded_hyperparams, dict) else None),
        **catalog.entry(name, hyperparams_file).learning,
    }).completed()
    if params.max_ticks is None:
        params = replace(params, max_ticks=recorded_max_ticks(options.provenance))
    if params.decisions is None and params.episodes is None:
        amount = catalog.budget(name, "learn", hyperparams_file)
        params = replace(params, decisions=amount.get("steps"), episodes=amount.get("episodes"))
    decisions, episodes = _budget(env, params)
    params = replace(  # the budget and η in force, for the provenance
        params,
        decisions=None if decisions == math.inf else int(decisions),
        episodes=None if episodes == math.inf else int(episodes),
        decision_cost=decision_cost(env, params),
    )
    tell_seed_problem(env, params.seed, on_warning)  # as record does: the same seed, the same files?
    result = learn(options, env, params, in_force, start_from, progress=progress, on_warning=on_warning,
                   gate_progress=gate_progress, keep_curve=curve_out is not None)

    output = Path(output)
    qtable_path = Path(qtable_out) if qtable_out is not None else output.with_name("qtable.json")
    inputs = {options_path: piped if piped is not None else sha256_file(options_path)}
    inputs.update((p, sha256_file(p)) for p in (config, in_force, start_from, hyperparams_file, class_file(env.spec))
                  if p is not None)
    parameters = {"sim": name, **{k: v for k, v in asdict(params).items() if k != "seed" and v is not None}}
    stamp = provenance("learn", inputs, parameters, params.seed)
    described = env.describe()
    outputs = {  # one output: a Ctrl-C or a full disk leaves all of them as they were, never a mix
        qtable_path: qtable_text(qtable_path, result.qtable, sim=described, provenance=stamp),
        output: adaptations_text(
            output,
            result.adaptations,
            actions=env.actions,
            sim=described,
            qtable=Path(os.path.relpath(qtable_path, output.parent)).as_posix(),
            provenance=stamp,
            selection=selection_document(result, params),
            checks=result.checks,
        ),
    }
    if curve_out is not None and result.curve is not None:
        outputs[Path(curve_out)] = dump_json(result.curve.document(described, stamp), curve_out)
    atomic_write_texts(outputs)
    result.provenance = stamp
    return result


def selection_document(result: LearnResult, params: LearnParams) -> dict[str, Any]:
    """adaptations.yaml's ``selection``: the rule, η, the gate's rollouts (and the margin of the
    tolerance rule; ``interrupt: false`` when the options were learned open-loop)."""
    document: dict[str, Any] = {"select": params.select, "decision_cost": result.decision_cost}
    if params.select == "tolerance":
        document["tolerance"] = params.tolerance
        document["margin"] = round(selection_margin(result.qtable, params.tolerance), 6)
    document["gate_rollouts"] = params.gate_rollouts
    if not params.interrupt:  # what generate makes when not told (codegen.planning.learned_interrupt)
        document["interrupt"] = False
    return document


UNCHECKED_SHOWN = 3  # unchecked adaptations learn's summary names one by one


def summary(result: LearnResult, sim: str) -> str:
    """What ``autocop learn`` prints: the run's figures and the table of winners, in the
    paper's view (state, action sequence, executions) with the values and the paper's choice."""
    params = result.params or LearnParams().completed()
    with_options = len(result.qtable.options)
    lines = [
        f"learned {sim}: {result.decisions} decisions, {result.ticks} ticks "
        f"({result.options_executed} options executed"
        + (f", {result.episodes} episodes" if result.episodes else "")
        + f"), gate {result.gate_ticks} ticks, {result.ticks_per_second:,.0f} ticks/s",
        f"{len(result.adaptations)} adaptations in {with_options} states with options "
        f"(select {params.select}, decision cost {result.decision_cost:g}"
        + (f", tolerance {params.tolerance}: margin {selection_margin(result.qtable, params.tolerance):.3f}"
           if params.select == "tolerance" else "")
        + (f"; gate: {params.gate_rollouts} rollouts, {len(result.rejected)} rejected" if params.gate_rollouts else "; no gate")
        + ")",
    ]
    lines += [c.line() for c in result.rejected]
    unchecked = [c for c in result.checks if c.verdict == "unchecked"]
    lines += [c.line() for c in unchecked[:UNCHECKED_SHOWN]]
    if len(unchecked) > UNCHECKED_SHOWN:  # (a simulator that cannot start in a state: one line each would bury the rest)
        lines.append(f"... and {len(unchecked) - UNCHECKED_SHOWN} more unchecked, kept (adaptations.yaml lists each "
                     "under 'unchecked')")
    if not with_options:
        lines.append("no adaptations: the options file holds no option to choose (autocop mine found none)")
    elif not result.adaptations:
        unnamed = sum(context_or_none(state) is None for state in result.qtable.options)
        if unnamed == with_options:
            lines.append("no adaptations: no context can be named after a state with options (a state's values must "
                         "be integers, booleans or strings of ASCII letters and digits, and the name at most "
                         f"{MAX_NAME_LENGTH} characters)")
        else:
            named = with_options - unnamed
            lines.append(f"no adaptations: no option is worth more than the best atomic action at decision cost "
                         f"{result.decision_cost:g}" + (" once the gate has checked it" if result.rejected else "")
                         + (f" in the {named} state{'' if named == 1 else 's'} a context can be named after"
                            if unnamed else ""))
    paper = PAPER_ADAPTATIONS.get(sim, {})
    rows = []
    for a in result.adaptations:
        known = paper.get(a.state)
        rows.append((
            "[" + ", ".join(_value_text(v) for v in a.state) + "]",
            ", ".join(a.actions),
            f"{a.q:.3f}",
            f"{a.best_atomic_q:.3f}",
            str(a.count),
            "" if known is None else ("same" if known == a.actions else ", ".join(known)),
        ))
    if rows:
        lines.append(text_table(("state", "actions", "q", "best atomic q", "count", "paper"), rows, right=(2, 3, 4)))
    return "\n".join(lines)


def _value_text(value: object) -> str:
    return ("true" if value else "false") if isinstance(value, bool) else str(value)
