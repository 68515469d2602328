"""Option mining (the paper's Listing 1, OPTION EXTRACTION).

For each trace row whose state is not a goal, the candidate option is the sequence of actions of
that row and the following ones up to the first row that ends it: its next state is a goal, a
goal event fires (the row's ``event``, or the goal's event function), or its episode terminates
(``done``) where termination is the goal (not for a Gymnasium environment with goal rules, whose
events say what reaches the goal: there a termination without one, a failure, ends no option). A candidate that needs more than ``max_len`` actions is not an option, and none
crosses an episode boundary (a truncated episode's unfinished sequences are dropped, and so are
they at a gap in the trace). Identical sequences from the same start state are counted, with the
mean of their discounted returns ``sum(gamma**k * r_k)``. The returns are summed exactly (as
whole multiples of 2**-1074, which every float is), so the mean is the correctly rounded mean of
the occurrences' returns whatever order they were added in: a trace mined in pieces, on any
number of processes, gives the bytes of a trace mined in one go.

Mining is incremental: ``IncrementalMiner.feed`` takes the rows batch after batch, keeping the
unfinished sequences (at most ``max_len`` rows) between batches, so the result does not depend on
the batch size and the online loop never re-reads a trace. An action that names an executed
adaptation (``Context_60_0_1``) is one token of a sequence (options within options); a sequence
from a state that contains the adaptation of that same state would run itself, and is dropped.
"""

from __future__ import annotations

import functools
import glob
import hashlib
import itertools
import os
from collections import deque
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import asdict, dataclass, field, replace
from operator import attrgetter
from pathlib import Path
from typing import Any, NamedTuple

import msgspec

from autocop_cli.errors import AutocopError, InputError, warn
from autocop_cli.fileio import (
    FileHead, atomic_write_text, is_pipe, load_document, machine_layout, provenance, recorded_max_ticks, sha256_file, yaml_flow,
)
from autocop_cli.parallel import Engine, Progress, runner_of
from autocop_cli.naming import action_warning, context_or_none, is_context_name, text_problem, unnamed_warning
from autocop_cli.states import check_file_kinds, state_mismatch, state_text
from autocop_cli.tables import text_table
from autocop_cli.traces.mapping import load_mapping
from autocop_cli.traces.reader import OPEN_EPISODES, STDIN, STDIN_NAME, TraceSpan, read_trace, typed_value
from autocop_cli.traces.schema import State, TraceHeader, TraceRow
from autocop_cli.traces.writer import COMPRESSED, read_format

OPTIONS_SCHEMA = "autocop/options"


@dataclass(frozen=True)
class MineParams:
    max_len: int = 10
    min_len: int = 2
    min_count: int = 1
    gamma: float = 0.6

    def __post_init__(self) -> None:
        for name in ("max_len", "min_len", "min_count"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < 1:
                raise AutocopError(f"mining parameter {name} = {value!r}: expected an integer >= 1")
        if self.min_len > self.max_len:
            raise AutocopError(
                f"mining parameters: min_len {self.min_len} is above max_len {self.max_len}"
            )
        if isinstance(self.gamma, bool) or not isinstance(self.gamma, (int, float)) or not 0 <= self.gamma <= 1:
            raise AutocopError(f"mining parameter gamma = {self.gamma!r}: expected a number in [0, 1]")


@dataclass(frozen=True)
class Goal:
    states: frozenset[State]
    event: Callable[[State, str, State], str | None] | None = None
    # whether an episode's termination reaches the goal; False where goal events say what does
    # (a Gymnasium environment with goal rules: a FrozenLake hole ends the episode, no option)
    at_termination: bool = True


def goal_at_termination(sim_document: Mapping[str, Any] | None) -> bool:
    """Whether a trace's termination is a goal, from the simulator it names: not for a
    Gymnasium environment whose parameters give goal rules."""
    from autocop_cli.sims import takes_goal_rules  # (a class of your own is registered by then)

    sim = sim_document.get("sim") if sim_document else None
    if not (isinstance(sim, str) and takes_goal_rules(sim)):
        return True
    return not (sim_document.get("params") or {}).get("goals")


@dataclass(frozen=True)
class Option:
    actions: tuple[str, ...]
    count: int
    mean_return: float


@dataclass(frozen=True)
class StateOptions:
    state: State
    options: tuple[Option, ...]  # count descending, then actions


@dataclass(frozen=True)
class OptionSet:
    states: tuple[StateOptions, ...]  # sorted by state
    sim: dict | None
    params: MineParams
    provenance: dict
    goal_states: tuple[State, ...] = ()
    source: str | None = field(default=None, compare=False)  # the file read (read_options), for its errors

    @property
    def option_count(self) -> int:
        return sum(len(s.options) for s in self.states)


def state_sort_key(state: Sequence[Any]) -> tuple:
    """Orders states whose values mix types: booleans, then numbers, then strings, per position."""
    return tuple(
        (0, v) if isinstance(v, bool) else (1, v) if isinstance(v, (int, float)) else (2, str(v))
        for v in state
    )


_NESTED_CACHE_LIMIT = 100_000
_WINDOW_CACHE_LIMIT = 4096  # windows remembered (about 2 kB each)
_EXACT_CACHE_LIMIT = 100_000
EXACT_BITS = 1074  # every finite float is a whole multiple of 2**-1074


def exact_sum_term(value: float) -> int:
    """``value * 2**EXACT_BITS``, exactly: sums of these are exact, so they add in any order."""
    numerator, denominator = value.as_integer_ratio()
    return numerator << (EXACT_BITS + 1 - denominator.bit_length())


class _Window(NamedTuple):
    """An interleaved episode's unfinished sequences: its rows since its last end (at most
    max_len), and the state its next row should start in."""

    states: deque
    actions: deque
    rewards: deque
    expected: State | None


# on_occurrences([(start_state, sequence), ...], end_row): the occurrences that end_row completes,
# shortest first (a list the miner hands out again for the same window: read it, do not keep or
# change it)
OccurrencesCallback = Callable[[list[tuple[State, tuple[str, ...]]], TraceRow], None]


class IncrementalMiner:
    """Candidate options from rows fed batch by batch; ``snapshot()`` at any time. A row is a
    ``TraceRow``, or a named tuple whose first ten fields are its (it is read by field name).

    ``goal`` may be replaced between two ``feed`` calls (a changing environment).
    ``on_occurrences``, when given, hears of the occurrences the miner counts, once per row that
    completes some, while ``feed`` reads it (the online loop learns option values from them).
    ``remember_windows``: for rows that repeat the same few windows (a running system's, fed
    batch by batch), what each window added is kept (up to ``_WINDOW_CACHE_LIMIT`` windows) and
    added again when it comes again; a recorded trace holds too many distinct windows for that
    to pay (it would only cost memory). ``interleaved``: the rows of several episodes come
    interleaved (a fleet's agents logging to one file): each episode's rows are mined as a
    stream of their own, its pending window kept while other episodes' rows come
    (``OPEN_EPISODES`` of them at most, the least recently seen dropped first).
    """

    def __init__(
        self, goal: Goal, params: MineParams = MineParams(), *,
        sim: dict | None = None, provenance: dict | None = None,
        on_occurrences: OccurrencesCallback | None = None, remember_windows: bool = False,
        interleaved: bool = False,
    ) -> None:
        self.goal = goal
        self.on_occurrences = on_occurrences
        self.params = params
        self.sim = sim
        self.provenance = dict(provenance or {})
        self.rows = 0
        # start state -> action sequence -> [count, sum of discounted returns (exact_sum_term)]
        self._stats: dict[State, dict[tuple[str, ...], list]] = {}
        # The unfinished sequences: the rows since the last end, at most max_len of them.
        self._states: deque[State] = deque(maxlen=params.max_len)
        self._actions: deque[str] = deque(maxlen=params.max_len)
        self._rewards: deque[float] = deque(maxlen=params.max_len)
        self._episode: int | None = None
        self._expected: State | None = None
        self._context_names: dict[State, str | None] = {}
        # whether a window's actions name an adaptation (a run repeats the same few windows)
        self._nested: dict[tuple[str, ...], bool] = {}
        self._exact: dict[float, int] = {}  # returns as exact_sum_term (a run repeats a few)
        # remember_windows: what a window counts, by its states, actions and rewards: the
        # [count, sum] entries with the term each adds, and the occurrences
        self._windows: dict[tuple, tuple[tuple[tuple[list, int], ...], list]] | None = {} if remember_windows else None
        # rows fed after the end of a span of a trace (feed_after): the occurrences that start
        # in them are the next span's
        self._past_end = 0
        # interleaved: the episodes whose window holds rows, by episode, least recently seen first
        self._pending: dict[int, _Window] | None = {} if interleaved else None

    def feed(self, batch: Sequence[TraceRow]) -> None:
        if self._pending is None:
            self._feed_stream(batch)
        else:
            self._feed_interleaved(batch)
        self.rows += len(batch)

    def _feed_interleaved(self, batch: Sequence[TraceRow]) -> None:
        """Each episode's rows of ``batch``, in order, as a stream of their own; the rows after
        a done row of an episode are another episode of that name (a name a log uses again)."""
        runs: dict[int, list[list[TraceRow]]] = {}
        for row in batch:
            of_episode = runs.get(row.episode)
            if of_episode is None:
                runs[row.episode] = [[row]]
            elif of_episode[-1][-1].done:
                of_episode.append([row])
            else:
                of_episode[-1].append(row)
        pending, max_len = self._pending, self.params.max_len
        for episode, of_episode in runs.items():
            for k, rows in enumerate(of_episode):
                window = pending.pop(episode, None) if k == 0 else None
                if window is None:
                    window = _Window(deque(maxlen=max_len), deque(maxlen=max_len), deque(maxlen=max_len), None)
                self._states, self._actions, self._rewards = window.states, window.actions, window.rewards
                self._episode, self._expected = episode, window.expected
                self._feed_stream(rows)
            if self._states and not rows[-1].done:
                pending[episode] = _Window(self._states, self._actions, self._rewards, self._expected)
                if len(pending) > OPEN_EPISODES:
                    del pending[next(iter(pending))]

    def _feed_stream(self, batch: Sequence[TraceRow]) -> None:
        """The rows of one stream: a window of the rows since the last end, cleared where the
        episode changes or a gap comes."""
        goals = self.goal.states
        goal_event = self.goal.event
        at_termination = self.goal.at_termination
        states, actions, rewards = self._states, self._actions, self._rewards
        episode, expected = self._episode, self._expected
        min_len = self.params.min_len
        for row in batch:
            state = row.state
            if row.episode != episode or (state is not expected and state != expected):
                # A new episode or a gap: no pending sequence continues through it.
                episode = row.episode
                if states:
                    states.clear()
                    actions.clear()
                    rewards.clear()
            next_state = expected = row.next_state
            if goals and state in goals:  # (an empty set of goal states still hashes the state)
                # Nothing is pending here (the row before ended in this goal state, or a gap
                # cleared the window) and a goal state starts no option.
                continue
            states.append(state)
            action = row.action
            actions.append(action)
            rewards.append(row.reward)
            if (
                (goals and next_state in goals) or row.event is not None or (row.done and at_termination)
                or (goal_event is not None and goal_event(state, action, next_state) is not None)
            ):
                if len(states) >= min_len:  # a shorter window holds no option
                    self._record(states, tuple(actions), rewards, row)
                states.clear()
                actions.clear()
                rewards.clear()
        self._episode, self._expected = episode, expected

    def feed_after(self, rows: Sequence[TraceRow]) -> None:
        """Rows that follow the rows fed so far but are not theirs (those past the end of a span
        of a file): finish the sequences that start in the rows fed so far, count none that
        starts in these (the next span counts those). Needs at most ``max_len - 1`` rows."""
        fed = self.rows
        for past_end, row in enumerate(rows, 1):
            if len(self._states) < past_end:  # the window holds no row of ours any more
                break
            self._past_end = past_end
            self.feed((row,))
        self._past_end = 0
        self.rows = fed

    def _record(
        self, states: Sequence[State], actions: tuple[str, ...], rewards: Sequence[float], end: TraceRow
    ) -> None:
        """Count the sequences from each start in the window to its end (the last row). The
        window is read in place (``feed`` clears it afterwards). A window seen before adds what
        it added then."""
        key = None
        if self._windows is not None and not self._past_end:
            key = (tuple(states), actions, tuple(rewards))
            seen = self._windows.get(key)
            if seen is not None:
                added, occurrences = seen
                for entry, term in added:
                    entry[0] += 1
                    entry[1] += term
                if occurrences and self.on_occurrences is not None:
                    self.on_occurrences(occurrences, end)
                return
        gamma, min_len = self.params.gamma, self.params.min_len
        found: list[tuple[State, tuple[str, ...]]] = []
        added: list[tuple[list, int]] = []
        nested = self._nested.get(actions)
        if nested is None:
            if len(self._nested) >= _NESTED_CACHE_LIMIT:
                self._nested.clear()
            nested = self._nested[actions] = any(map(is_context_name, actions))
        stats, exact = self._stats, self._exact
        length = len(actions)
        ours = length - self._past_end  # the window's first rows, where our sequences start
        discounted = 0.0
        for k in range(length - 1, -1, -1):
            discounted = rewards[k] + gamma * discounted
            if length - k < min_len or k >= ours:
                continue
            sequence = actions[k:]
            start = states[k]
            if nested and self._context_of(start) in sequence:
                continue
            per_state = stats.get(start)
            if per_state is None:
                per_state = stats[start] = {}
            term = exact.get(discounted)
            if term is None:
                term = self._exact_term(discounted)
            entry = per_state.get(sequence)
            if entry is None:
                entry = per_state[sequence] = [1, term]
            else:
                entry[0] += 1
                entry[1] += term
            added.append((entry, term))
            found.append((start, sequence))
        if key is not None:
            if len(self._windows) >= _WINDOW_CACHE_LIMIT:
                self._windows.clear()
            self._windows[key] = (tuple(added), found)
        if found and self.on_occurrences is not None:
            self.on_occurrences(found, end)

    def _exact_term(self, discounted: float) -> int:
        if len(self._exact) >= _EXACT_CACHE_LIMIT:
            self._exact.clear()
        try:
            term = self._exact[discounted] = exact_sum_term(discounted)
        except (OverflowError, ValueError):  # rewards near a float's limit: the sum overflows
            raise AutocopError("a discounted return beyond a float's range: rewards up to about 1e307 can be mined") from None
        return term

    def _context_of(self, state: State) -> str | None:
        if state not in self._context_names:
            self._context_names[state] = context_or_none(state)  # None: no adaptation can be named after it
        return self._context_names[state]

    def counts(self) -> OptionCounts:
        """What the rows fed so far hold, as counts that merge with another stream's."""
        return OptionCounts(self._stats, self.rows)

    def snapshot(self) -> OptionSet:
        return self.counts().option_set(
            self.params, sim=self.sim, provenance=self.provenance, goal_states=self.goal.states,
        )


@dataclass
class OptionCounts:
    """The occurrences one stream of rows holds: per start state, per action sequence,
    ``[count, sum of discounted returns]`` (the sum exact, in units of 2**-EXACT_BITS), and the
    rows read. Counts and sums add, exactly, so the counts of several streams (the traces of a
    fleet, the spans of a large file, each mined on its own) merge into one in any grouping:
    the same bytes however the streams were spread over processes."""

    stats: dict[State, dict[tuple[str, ...], list]]
    rows: int = 0

    def merge(self, other: OptionCounts) -> None:
        """Add ``other``'s occurrences to these (in place; ``other`` is left as it is)."""
        for state, sequences in other.stats.items():
            mine = self.stats.get(state)
            if mine is None:
                self.stats[state] = {sequence: list(entry) for sequence, entry in sequences.items()}
                continue
            for sequence, (count, total) in sequences.items():
                entry = mine.get(sequence)
                if entry is None:
                    mine[sequence] = [count, total]
                else:
                    entry[0] += count
                    entry[1] += total
        self.rows += other.rows

    def option_set(
        self, params: MineParams, *, sim: dict | None, provenance: dict, goal_states: Iterable[State],
    ) -> OptionSet:
        """The options: those seen at least ``min_count`` times, count descending, then actions."""
        result = []
        for state in sorted(self.stats, key=state_sort_key):
            options = [
                Option(sequence, count, total / (count << EXACT_BITS))  # correctly rounded
                for sequence, (count, total) in self.stats[state].items()
                if count >= params.min_count
            ]
            if options:
                options.sort(key=lambda o: (-o.count, o.actions))
                result.append(StateOptions(state, tuple(options)))
        return OptionSet(
            tuple(result), sim, params, provenance, tuple(sorted(goal_states, key=state_sort_key)),
        )


def mine(
    batches: Iterable[Sequence[TraceRow]], goal: Goal, params: MineParams = MineParams(), *,
    sim: dict | None = None, provenance: dict | None = None,
) -> OptionSet:
    miner = IncrementalMiner(goal, params, sim=sim, provenance=provenance)
    for batch in batches:
        miner.feed(batch)
    return miner.snapshot()


def parse_state(text: str) -> State:
    """``"60,0,4"`` -> ``(60, 0, 4)``; values typed like the cells of a CSV trace's state
    (integer, true/false, else text; a number such as 1.5 is no state value)."""
    cells = [c.strip() for c in text.split(",")]
    if not text.strip() or not all(cells):
        raise AutocopError(f"goal state '{text}': expected comma-separated values, like 60,0,4")
    try:
        state = tuple(typed_value(c) for c in cells)
    except ValueError as exc:
        raise AutocopError(f"goal state '{text[:60]}': expected {exc}") from None
    for value in state:
        if isinstance(value, float):
            raise AutocopError(f"goal state '{text[:60]}': expected integers, true/false or text, got the number {value!r}")
    return state


def goal_for(
    header: TraceHeader | None, sim: str | None = None, goal_states: Sequence[State] | None = None,
    where: str | None = None,
) -> tuple[Goal, dict | None]:
    """The goal of a trace and the simulator it names: ``goal_states`` if given, else those of
    the simulator ``sim`` (with its goal events), else those in the trace header. A ``sim`` that
    is the header's own simulator is made with the header's parameters (a class of your own is
    named on the command line to be imported: the trace says how it was configured). ``where``,
    the trace's file, heads the error of a trace without a goal."""
    sim_document = None if header is None or header.sim is None else {"sim": header.sim, "params": dict(header.params)}
    event = None
    states: list[State] | None = list(goal_states) if goal_states else None
    if sim is not None:
        from autocop_cli import sims

        recorded = sim_document["params"] if sim_document is not None and sim_document["sim"] == sim else None
        env = sims.make(sim, recorded)
        sim_document = env.describe()
        event = env.goal_event
        if states is None:
            states = [tuple(s) for s in env.goal_states()]
    if states is None and header is not None:
        states = list(header.goal_states)
    if states is None:
        raise AutocopError(
            ("" if where is None else f"{where}: ") + "no goal: the trace has no autocop header "
            "naming one; give sim=SIM or goal_states=[STATE, ...]"
        )
    return Goal(frozenset(states), event, goal_at_termination(sim_document)), sim_document


HYPERPARAMS = ("alpha", "gamma", "epsilon", "epsilon_exploit")


def _record_parameters(header: TraceHeader | None) -> dict:
    """The parameters of the ``autocop record`` (or ``online``) run that wrote a trace, from its
    header's provenance, or ``{}``."""
    if header is None or header.provenance.get("command") not in ("record", "online"):
        return {}
    parameters = header.provenance.get("parameters")
    return parameters if isinstance(parameters, dict) else {}


def recorded_hyperparams(header: TraceHeader | None) -> dict[str, float]:
    """The hyperparameters a trace written by ``autocop record`` was recorded with, or ``{}``."""
    return {
        k: float(v) for k, v in _record_parameters(header).items()
        if k in HYPERPARAMS and isinstance(v, (int, float)) and not isinstance(v, bool) and 0 <= v <= 1
    }


def mine_trace(
    trace: str | os.PathLike[str],
    output: str | os.PathLike[str] | None = None,
    **options: Any,
) -> OptionSet:
    """``mine_traces([trace], output, **options)``: one trace file."""
    return mine_traces([trace], output, **options)


def mine_traces(
    traces: Sequence[str | os.PathLike[str]],
    output: str | os.PathLike[str] | None = None,
    *,
    params: MineParams = MineParams(),
    sim: str | None = None,
    goal_states: Sequence[State] | None = None,
    batch_size: int = 500,
    mapping: str | os.PathLike[str] | None = None,
    on_warning: Callable[[str], None] | None = warn,
    gamma: float | None = None,
    engine: Engine | None = None,
    on_done: Progress | None = None,
    on_rows: Callable[[int], None] | None = None,
    span_bytes: int | None = None,
    on_problem: Callable[[str], None] | None = warn,
) -> OptionSet:
    """Mine the options of one or more traces and write them to ``output`` (when given).

    ``traces`` are files, folders (their ``.jsonl`` and ``.csv`` files; with a mapping, every
    file) and glob patterns (``fleet/*.jsonl``), expanded by ``expand_traces``. Each file is a
    stream of its own (no option crosses from one file into another), mined by tasks of
    ``engine`` (default: serially, here): one per file, or, when the engine runs several tasks
    at once, one per span of ``span_bytes`` of a large file (by default a slot's share of all
    the bytes, at least ``MIN_SPAN_BYTES``; mapped logs are not split). The counts add exactly,
    so the result is the same bytes on any engine, for any split, and for any batch size.
    All the files must name the same simulator and goal. The output is written only when every
    file was read; ``on_warning`` hears of the gaps, file by file; ``on_problem``, once each, of
    the actions (those the headers list, then those of the options) that generated code could
    not call (``naming.action_warning``); ``on_done(files mined,
    files)`` as the tasks finish; ``on_rows(rows)`` the rows read so far, batch by batch, when the
    files are mined in this process (the serial engine: a Dask worker cannot call back).

    The discounted returns use ``gamma``, by default the discount the traces were recorded with
    (else ``params.gamma``); the hyperparameters they were recorded with (when the files agree)
    are passed on in the provenance (``parameters.hyperparams``), and so is the episode cap they
    were recorded with (``parameters.max_ticks``), for ``learn`` to continue with them.
    """
    files = expand_traces(traces, mapping is not None)
    if gamma is not None:
        params = replace(params, gamma=gamma)
    runner = runner_of(engine)
    check_stdin_here(files, runner.in_process)
    sizes = [_size(path) for path in files]
    if span_bytes is None and runner.slots > 1:
        span_bytes = max(MIN_SPAN_BYTES, -(-sum(sizes) // runner.slots))
    tasks = []
    for path, size in zip(files, sizes):
        location = runner.located(path)
        whole = MineTask(str(path), params, sim, tuple(goal_states or ()), batch_size,
                         None if mapping is None else runner.located(mapping), gamma_from_trace=gamma is None,
                         location=None if location == str(path) else location)
        # a compressed file is read from its start, standard input once: never cut into spans
        whole_only = (span_bytes is None or mapping is not None or path.suffix.lower() == COMPRESSED
                      or str(path) == STDIN)
        tasks += [whole] if whole_only else split_tasks(whole, size, span_bytes)
    task = mine_file
    if on_rows is not None and runner.in_process:  # the tasks run here: rows can be counted
        rows = [0]

        def counted(read: int) -> None:
            rows[0] += read
            on_rows(rows[0])

        task = functools.partial(mine_file, on_rows=counted)
    pieces = runner.map(task, tasks, on_done)
    mined = [merge_spans(list(spans)) for _, spans in itertools.groupby(pieces, key=attrgetter("trace"))]
    first = mined[0]
    counts = OptionCounts({})
    for result in mined:
        if (result.sim, result.goal_states) != (first.sim, first.goal_states):
            raise AutocopError(
                f"{result.trace}: its goal {_goal_text(result)} is not that of {first.trace}, "
                f"{_goal_text(first)}: mine together only traces of one simulator and goal"
            )
        if result.params != first.params:
            raise AutocopError(
                f"{result.trace}: recorded with gamma {result.params.gamma}, {first.trace} with "
                f"{first.params.gamma}: mine them together with --gamma G"
            )
        if on_warning is not None:
            if sim is not None and result.recorded_on not in (None, sim):  # allowed, but said: a wrong --sim mines nothing
                on_warning(f"{result.trace}: recorded on '{result.recorded_on}'; its options end at the goal of '{sim}' "
                           "(--sim)")
            for message in result.warnings:
                on_warning(message)
            if result.warned > len(result.warnings):
                on_warning(f"{result.warned - len(result.warnings)} more warnings (gaps) in {result.trace}")
        counts.merge(result.counts)
    parameters: dict[str, Any] = {}
    if sim is not None:
        parameters["sim"] = sim
    if goal_states:
        parameters["goal_states"] = [list(s) for s in goal_states]
    parameters["mining"] = asdict(first.params)
    if first.hyperparams and all(result.hyperparams == first.hyperparams for result in mined):
        parameters["hyperparams"] = first.hyperparams
    if first.max_ticks is not None and all(result.max_ticks == first.max_ticks for result in mined):
        parameters["max_ticks"] = first.max_ticks  # learn truncates its episodes as the trace's were
    digests = {result.trace: result.sha256 for result in mined}
    if mapping is not None:
        digests[str(mapping)] = sha256_file(mapping)
    if sim is not None:  # a class of your own: its goal decides where the options end
        from autocop_cli.sims import class_file  # (here: mine imports no simulator otherwise)

        source = class_file(sim)
        if source is not None:
            digests[str(source)] = sha256_file(source)
    option_set = counts.option_set(
        first.params, sim=first.sim, provenance=provenance("mine", digests, parameters), goal_states=first.goal_states,
    )
    if on_problem is not None:
        for warning in filter(None, map(action_warning, _actions_named(mined, option_set))):
            on_problem(warning)
        unnamed = unnamed_warning(entry.state for entry in option_set.states)
        if unnamed is not None:
            on_problem(unnamed)
    if output is not None:
        write_options(output, option_set)
    return option_set


def _actions_named(mined: Sequence[MinedFile], option_set: OptionSet) -> list[str]:
    """The actions the traces' headers list, then those their options take that no header
    lists (a log without a header), each once."""
    named = dict.fromkeys(action for result in mined for action in result.actions)
    taken = dict.fromkeys(itertools.chain.from_iterable(o.actions for s in option_set.states for o in s.options))
    named.update(dict.fromkeys(token for token in taken if not is_context_name(token)))
    return list(named)


def _size(path: Path) -> int:
    """A file's size, to cut it into spans (0 when it cannot be read: its task says why)."""
    try:
        return path.stat().st_size
    except OSError:
        return 0


def expand_traces(traces: Sequence[str | os.PathLike[str]], mapped: bool = False) -> list[Path]:
    """The trace files named by paths, folders and glob patterns, in the order given (a folder's
    and a pattern's files sorted by name), each once. A folder gives its ``.jsonl`` and ``.csv``
    files, plain or ``.gz`` (``mapped``: every file whose name does not start with a dot). ``-``
    is standard input (``Path("-")``, once at most); a file named ``-`` is given as ``./-``, and
    comes back as its absolute path."""
    found: dict[Path, None] = {}
    for given in traces:
        text = str(given)
        if text == STDIN:
            if Path(STDIN) in found:
                raise AutocopError("-: standard input is given twice; it holds one trace, "
                                   "read once")
            found[Path(STDIN)] = None
            continue
        if any(c in text for c in "*?["):
            matches = sorted(Path(p) for p in glob.glob(text) if Path(p).is_file())
            if not matches:
                raise AutocopError(f"{text}: no trace file matches this pattern")
        elif Path(text).is_dir():
            matches = sorted(
                p for p in Path(text).iterdir()
                if p.is_file() and not p.name.startswith(".") and (mapped or _named_as_trace(p))
            )
            if not matches:
                raise AutocopError(f"{text}: a folder with no trace file in it (.jsonl or .csv, or either .gz)")
        elif not mapped and not os.path.lexists(text) and not _named_as_trace(Path(text)):
            # a mistyped folder (or a file without its suffix), not a format to name
            raise AutocopError(f"{text}: no such file or folder")
        else:
            if not mapped and os.path.isfile(text):
                _check_trace_format(text)
            matches = [Path(text)]
        for path in matches:
            found.setdefault(Path(os.path.abspath(path)) if str(path) == STDIN else path, None)
    if not found:
        raise AutocopError("no trace given")
    return list(found)


def check_stdin_here(files: Sequence[Path], in_process: bool) -> None:
    """Standard input is read by this process: not on an engine whose tasks run elsewhere."""
    if not in_process and Path(STDIN) in files:
        raise AutocopError("-: standard input is read by this process, not by a Dask worker: "
                           "mine it without --workers and --scheduler")


def _check_trace_format(path: str) -> None:
    """A file named on the command line must be a trace by its name; another log (``cars.log``)
    is mined through a mapping, which the error says."""
    try:
        read_format(path)
    except AutocopError as exc:
        hint = "another log is mined through a mapping: --mapping MAP.yaml"
        raise AutocopError(f"{exc} ({hint})") from None


def _named_as_trace(path: Path) -> bool:
    """A file a folder of traces gives: ``.jsonl`` and ``.csv``, plain or gzip-compressed."""
    plain = path.with_suffix("") if path.suffix == COMPRESSED else path
    return plain.suffix in (".jsonl", ".csv")


@dataclass(frozen=True)
class MineTask:
    """One trace file, or a byte range of one, to mine, with everything a worker process needs
    (plain values)."""

    # the file as the command was given it (in the output and the merge's messages; - is stdin)
    trace: str
    params: MineParams
    sim: str | None  # take the goal from this simulator (else the trace's header)
    goal_states: tuple[State, ...]  # these goal states (else the simulator's or the header's)
    batch_size: int
    mapping: str | None
    gamma_from_trace: bool = True  # discount with the gamma the trace was recorded with
    span: tuple[int, int] | None = None  # the bytes [start, end) of the file (else all of it)
    location: str | None = None  # where the task's process opens the file, when not at ``trace``

    @property
    def path(self) -> str:
        """The file as the process that runs the task opens it (``Engine.located``)."""
        return self.location or self.trace

    @property
    def hashes_file(self) -> bool:
        """Whether this task gives the file's sha256: the whole file's, or its first span's."""
        return self.span is None or self.span[0] == 0


@dataclass
class MinedFile:
    """What mining one file gives: its counts, and what the merge checks and records."""

    trace: str
    counts: OptionCounts
    sim: dict | None  # the simulator its goal came from: {sim, params}, or None
    goal_states: tuple[State, ...]
    sha256: str | None  # None from the spans of a file but its first
    warnings: list[str]  # the first gap warnings
    warned: int  # how many warnings in all (gaps, and once an interleaving)
    params: MineParams  # what it was mined with (the trace's gamma)
    hyperparams: dict[str, float]  # what the trace was recorded with (recorded_hyperparams)
    max_ticks: int | None  # the episode cap it was recorded with (record --max-ticks)
    actions: tuple[str, ...] = ()  # the actions its header lists
    recorded_on: str | None = None  # the simulator its header names


_WARNINGS_KEPT = 5


def mine_file(task: MineTask, on_rows: Callable[[int], None] | None = None) -> MinedFile:
    """Mine one trace file from its first row to its last, or the rows of a span of it (a task
    of ``mine_traces``): the occurrences that start in the span, those that end past it read on
    to their end; ``on_rows(rows)`` hears how many rows each batch had. Its errors and warnings
    name the file as the command was given it, wherever the task's process opened it."""
    location = task.location
    if location is None:
        return _mine_file(task, on_rows)
    try:
        mined = _mine_file(task, on_rows)
    except InputError as exc:
        if exc.path != location:
            raise
        raise InputError(task.trace, exc.expected, line=exc.line, field=exc.field, got=exc.got) from None
    except AutocopError as exc:
        if not str(exc).startswith(location):
            raise
        raise AutocopError(task.trace + str(exc)[len(location):]) from None
    return replace(mined, warnings=[w.replace(location, task.trace, 1) for w in mined.warnings])


def _mine_file(task: MineTask, on_rows: Callable[[int], None] | None) -> MinedFile:
    """``mine_file``'s work, naming the file where the process opens it."""
    warnings: list[str] = []
    warned = [0]

    def keep_warning(message: str) -> None:
        warned[0] += 1
        if len(warnings) < _WARNINGS_KEPT:
            warnings.append(message)

    span = None if task.span is None else TraceSpan(*task.span, after=max(1, task.params.max_len - 1))
    piped = task.trace == STDIN
    read_once = piped or is_pipe(task.path)  # (standard input, a FIFO)
    digest = hashlib.sha256() if read_once else None  # of the bytes as read: a pipe is read once
    path, trace = (STDIN_NAME, STDIN_NAME) if piped else (task.path, task.trace)
    mapping = None if task.mapping is None else load_mapping(task.mapping)
    header, batches = read_trace(task.path, batch_size=task.batch_size, mapping=mapping,
                                 on_warning=keep_warning, span=span, digest=digest)
    if header is not None and header.sim is not None:
        from autocop_cli.sims import check_name

        check_name(header.sim, path, "sim", line=1)  # the header: nothing it names is imported
    goal, sim_document = goal_for(header, task.sim, task.goal_states or None, where=trace)
    recorded = recorded_hyperparams(header)
    params = task.params
    if task.gamma_from_trace and "gamma" in recorded:
        params = replace(params, gamma=recorded["gamma"])
    miner = IncrementalMiner(goal, params, interleaved=mapping is not None and mapping.interleaved)
    unchecked = list(task.goal_states)  # the goal states given: checked against the first row's state
    for batch in batches:
        if unchecked and batch:
            _check_goal_lengths(unchecked, batch[0][2], path)
            unchecked = []
        miner.feed(batch)
        if on_rows is not None:
            on_rows(len(batch))
    if span is not None:
        miner.feed_after(batches.after)
    sha256 = digest.hexdigest() if read_once else sha256_file(task.path) if task.hashes_file else None
    return MinedFile(
        trace, miner.counts(), sim_document, tuple(sorted(goal.states, key=state_sort_key)),
        sha256, warnings, warned[0], params, recorded,
        recorded_max_ticks({"parameters": _record_parameters(header)}), tuple(header.actions) if header is not None else (),
        None if header is None else header.sim,
    )


def _check_goal_lengths(goal_states: Sequence[State], state: State, path: str) -> None:
    """A goal state given with another number of values than the trace's states is never met:
    the user mistyped it (the trace's states all have one length, ``traces.md``); one with
    another kind of value at a position would be met by the wrong states (``True == 1``) or
    by none (``"1"``)."""
    for goal in goal_states:
        problem = state_mismatch(goal, state)
        if problem is not None:
            raise AutocopError(f"goal state {state_text(goal)}: " + problem.format(source=f"the states of {path}"))


def merge_spans(parts: Sequence[MinedFile]) -> MinedFile:
    """The spans of one file, mined each on its own, as the file mined in one go: their
    counts added, their warnings in the order of the file, the first span's sha256."""
    first = parts[0]
    if len(parts) == 1:
        return first
    counts = OptionCounts({})
    warnings: list[str] = []
    for part in parts:
        counts.merge(part.counts)
        warnings += part.warnings
    return replace(first, counts=counts, warnings=warnings[:_WARNINGS_KEPT], warned=sum(part.warned for part in parts))


MIN_SPAN_BYTES = 8 << 20  # a smaller piece of a file costs more to start than it saves


def split_tasks(task: MineTask, size: int, span_bytes: int) -> list[MineTask]:
    """``task`` (a whole file of ``size`` bytes) as tasks of spans of at most ``span_bytes``
    bytes, in the order of the file (one task, the file, when it is no larger)."""
    pieces = -(-size // span_bytes)
    if pieces <= 1:
        return [task]
    cuts = [size * k // pieces for k in range(pieces + 1)]
    return [replace(task, span=(start, end)) for start, end in zip(cuts, cuts[1:])]


def _goal_text(mined: MinedFile) -> str:
    sim = "no simulator" if mined.sim is None else f"simulator {mined.sim.get('sim')} {mined.sim.get('params')}"
    return f"({sim}, goal states {[list(s) for s in mined.goal_states]})"


# ---- options.yaml ------------------------------------------------------------------------------


def options_document(option_set: OptionSet) -> dict[str, Any]:
    """options.yaml as a document (mean returns rounded to 6 decimals, as in the file)."""
    return msgspec.json.decode(_options_bytes(_options_file(option_set)))


# The file's types: a file exactly as ``_options_bytes`` writes them is read by typed JSON
# decoding alone (tens of thousands of options in a fraction of a second); a hand-edited one by
# the strict YAML/JSON path, then checked against the same types.

StateValue = int | bool | str  # as in a trace: no numbers (a tabular state is discrete)


class _OptionEntry(msgspec.Struct, forbid_unknown_fields=True):
    actions: tuple[str, ...]
    count: int
    mean_return: float


class _StateEntry(msgspec.Struct, forbid_unknown_fields=True):
    state: tuple[StateValue, ...]
    options: list[_OptionEntry]


class _Mining(msgspec.Struct, forbid_unknown_fields=True):
    max_len: int
    min_len: int
    min_count: int
    gamma: float


class _OptionsFile(FileHead, forbid_unknown_fields=True, kw_only=True):
    goal_states: list[tuple[StateValue, ...]] = []
    mining: _Mining
    states: list[_StateEntry]


_encode = msgspec.json.Encoder().encode


def _options_file(option_set: OptionSet) -> _OptionsFile:
    return _OptionsFile(
        schema=f"{OPTIONS_SCHEMA}@1",
        provenance=option_set.provenance,
        sim=option_set.sim,
        goal_states=[tuple(s) for s in option_set.goal_states],
        mining=_Mining(**asdict(option_set.params)),
        states=[
            _StateEntry(entry.state, [_OptionEntry(o.actions, o.count, round(o.mean_return, 6)) for o in entry.options])
            for entry in option_set.states
        ],
    )


def _options_bytes(document: _OptionsFile) -> bytes:
    """options.yaml in ``machine_layout``, each option on a line of its own."""
    head = [(name, _encode(getattr(document, name))) for name in ("schema", "provenance", "sim", "goal_states", "mining")]
    return machine_layout(head, [("states", (
        b'{"state":' + _encode(entry.state) + b',"options":[' + b",\n".join(map(_encode, entry.options)) + b"]}"
        for entry in document.states
    ))])


def write_options(path: str | os.PathLike[str], option_set: OptionSet) -> None:
    """Write options.yaml (JSON, which is YAML: one option a line)."""
    try:
        data = _options_bytes(_options_file(option_set))
    except UnicodeEncodeError as exc:  # nothing is written
        raise AutocopError(f"{path}: not written: {text_problem(exc)}") from None
    atomic_write_text(path, data.decode("utf-8"))


def read_options(path: str | os.PathLike[str]) -> OptionSet:
    """Read and check options.yaml; a bad field raises ``InputError`` naming its line."""
    from autocop_cli.sims import check_sim

    document = load_document(path, OPTIONS_SCHEMA, _OptionsFile, machine=_options_bytes)
    content: _OptionsFile = document.value
    try:
        params = MineParams(**msgspec.structs.asdict(content.mining))
    except AutocopError as exc:
        raise document.error("mining", "max_len >= min_len >= 1, min_count >= 1, gamma in [0, 1]",
                             msgspec.structs.asdict(content.mining)) from exc
    check_sim(document)  # nothing it names is imported
    for k, goal in enumerate(content.goal_states):
        if not goal:
            raise document.error(f"goal_states[{k}]", "a non-empty list of state values", [])
    goals = len(content.goal_states)
    check_file_kinds(document, [*content.goal_states, *(entry.state for entry in content.states)],
                     lambda i: f"goal_states[{i}]" if i < goals else f"states[{i - goals}].state")
    states = []
    seen: set[State] = set()
    for i, entry in enumerate(content.states):
        if not entry.state:
            raise document.error(f"states[{i}].state", "a non-empty list of state values", [])
        if entry.state in seen:  # (learn keeps one entry a state: the others would be dropped)
            raise document.error(f"states[{i}].state", "each state once", list(entry.state))
        seen.add(entry.state)
        sequences: set[tuple[str, ...]] = set()
        for j, o in enumerate(entry.options):
            if not o.actions or not all(o.actions):
                raise document.error(f"states[{i}].options[{j}].actions", "a non-empty list of action names", list(o.actions))
            if o.actions in sequences:  # (learning keys an option's value by its actions: one would be lost)
                raise document.error(f"states[{i}].options[{j}].actions", "each option of a state once", list(o.actions))
            sequences.add(o.actions)
            if o.count < 1:
                raise document.error(f"states[{i}].options[{j}].count", "an integer >= 1", o.count)
        states.append(StateOptions(entry.state, tuple(Option(o.actions, o.count, o.mean_return) for o in entry.options)))
    return OptionSet(tuple(states), content.sim, params, content.provenance, tuple(content.goal_states), str(path))


def summary(option_set: OptionSet, limit: int = 10) -> str:
    """"N options in M states" and the top option of the busiest states (the paper's Table 1)."""
    lines = [f"{option_set.option_count} options in {len(option_set.states)} states"]
    busiest = sorted(
        option_set.states,
        key=lambda s: (-sum(o.count for o in s.options), state_sort_key(s.state)),
    )[:limit]
    if busiest:
        rows = [(yaml_flow(s.state), str(s.options[0].count), ", ".join(s.options[0].actions)) for s in busiest]
        lines.append(text_table(("state", "executions", "top option"), rows, right=(1,)))
    if not option_set.states:  # (learn has nothing to choose from: say why)
        p = option_set.params
        goals = ", ".join(yaml_flow(s) for s in option_set.goal_states) or "none"
        lines.append(f"no option: no sequence of {p.min_len} to {p.max_len} actions ends at a goal state ({goals}), "
                     "a goal event or an episode's termination" + (f" {p.min_count} times or more" if p.min_count > 1 else ""))
    return "\n".join(lines)
