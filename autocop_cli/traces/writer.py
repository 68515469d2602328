"""Writing a trace, fast: the recorder logs hundreds of thousands of rows a second.

The format follows the file suffix: ``.jsonl`` (one JSON object a line, the header first) or
``.csv`` (a ``# {header JSON}`` line, a header row, states as ``state.0, state.1, ...`` columns,
or as JSON lists in ``state`` and ``next_state`` when they hold text). What a reader would refuse
is refused at the row that holds it (``_check_state``, the line length, ticks that do not increase).
The file is written atomically: it appears under its name only when the ``with`` block ends
without an error. ``in_place=True`` (the online loop) writes it in its final place instead and
makes every ``write_rows`` reach the file before it returns, so a crash keeps every batch
written (``bytes_written`` says how far the file is whole); with ``resume=(bytes, rows)`` it
continues such a file from that point (what came after is cut: the online loop's ``--resume``).

Speed: the JSON text of each distinct transition is computed once and cached, and rows are
formatted with f-strings and written in large chunks. Since the cache is keyed by the state
tuple, a state variable must keep one type through a trace (``1`` and ``True`` hash alike).
"""

from __future__ import annotations

import csv
import json
import os
from contextlib import ExitStack
from itertools import chain
from operator import attrgetter, lt
from pathlib import Path
from collections.abc import Callable, Sequence
from typing import Any

from autocop_cli.errors import AutocopError, short
from autocop_cli.fileio import atomic_open, refusals_named
from autocop_cli.states import state_mismatch, state_text
from autocop_cli.traces.schema import DEFAULT_SOURCE, LINE_LIMIT, MAX_INT, State, TraceHeader, TraceRow

_CHUNK_ROWS = 4096
_ROW_ITEMS = len(TraceRow._fields)
_TRANSITION = slice(TraceRow._fields.index("state"), _ROW_ITEMS)  # a row's fields from state to ticks
_CACHE_LIMIT = 100_000
_ROW_HEAD = len('{"t":,"episode":') + 2 * len(str(MAX_INT))  # the most a JSONL row holds before its tail
_SHORT_TAIL = (LINE_LIMIT - _ROW_HEAD) // 4  # characters of a tail that fits a line whatever they are (UTF-8: 1-4 bytes)
_T = attrgetter("t")


COMPRESSED = ".gz"  # a trace read gzip-compressed: NAME.jsonl.gz, NAME.csv.gz (written plain)


def trace_format(path: str | os.PathLike[str]) -> str:
    """``"jsonl"`` or ``"csv"``, from the file suffix (``-``, standard output: JSONL): the format
    a trace is written in."""
    if os.fspath(path) == "-":
        return "jsonl"
    suffix = Path(path).suffix.lower()
    if suffix == COMPRESSED:
        raise AutocopError(f"{path}: a trace is written uncompressed: expected a .jsonl or .csv file name "
                           "(compress it afterwards: autocop reads .jsonl.gz and .csv.gz)")
    return _format_of(path, suffix)


def read_format(path: str | os.PathLike[str]) -> tuple[str, bool]:
    """The format of a trace to read, from its name, and whether it is gzip-compressed:
    ``t.jsonl`` is ``("jsonl", False)``, ``t.csv.gz`` ``("csv", True)``. (Standard input,
    ``-``, is told by its first bytes: ``reader.read_trace``.)"""
    name = Path(path)
    if name.suffix.lower() != COMPRESSED:
        return _format_of(path, name.suffix.lower()), False
    return _format_of(path, name.with_suffix("").suffix.lower(), COMPRESSED), True


def _format_of(path: str | os.PathLike[str], suffix: str, compressed: str = "") -> str:
    if suffix in (".jsonl", ".ndjson", ".json"):
        return "jsonl"
    if suffix == ".csv":
        return "csv"
    expected = "a .jsonl or .csv file name" + (", then .gz" if compressed else "")
    raise AutocopError(f"{path}: unknown trace format '{suffix}{compressed}': expected {expected}")


def _check_state(state: State) -> None:
    """A state a reader accepts: a non-empty tuple of integers within 64 bits, booleans and
    strings UTF-8 can hold (checked once per distinct state)."""
    if not isinstance(state, tuple) or not state or not all(
        isinstance(v, (int, str)) and type(v).__module__ == "builtins" for v in state
    ):
        raise AutocopError(
            f"trace state {short(state)}: expected a non-empty tuple of Python ints, booleans or strings"
        )
    if not all(-MAX_INT - 1 <= v <= MAX_INT for v in state if type(v) is int):
        raise AutocopError(f"trace state {state_text(state)}: expected integers within 64 bits (-2**63 to 2**63-1)")
    if any(type(v) is str and _unencodable(v) for v in state):
        raise AutocopError(f"trace state {state_text(state)}: {_SURROGATE}")


_SURROGATE = "expected text UTF-8 can hold, got a lone surrogate"


def _unencodable(text: str) -> bool:
    """Whether UTF-8 cannot hold ``text`` (a lone surrogate, as from a bad decoding): the file
    could not be written, and a reader refuses its escape."""
    if text.isascii():
        return False
    try:
        text.encode("utf-8")
    except UnicodeEncodeError:
        return True
    return False


def _state_json(state: State) -> str:
    _check_state(state)
    return json.dumps(list(state), separators=(",", ":"), ensure_ascii=False)


def _encode_reward(reward: float) -> str:
    value = float(reward)
    if value - value != 0.0:  # NaN or infinite: not representable in JSON
        raise AutocopError(f"trace reward {reward!r}: expected a finite number")
    return repr(value)


def _check_event(event: object) -> None:
    """A goal event is a name (what ``info["goal_event"]`` holds), or None; a reader refuses
    anything else, so the writer does not write it."""
    if event is not None and not (isinstance(event, str) and event):
        raise AutocopError(f"trace goal event {short(event)}: expected an event name (a non-empty string) or none")
    if event is not None and _unencodable(event):
        raise AutocopError(f"trace goal event {short(event)}: {_SURROGATE}")


def _check_action(action: object) -> None:
    if not isinstance(action, str) or not action:
        raise AutocopError(f"trace action {action!r}: expected a non-empty action name")
    if _unencodable(action):
        raise AutocopError(f"trace action {short(action)}: {_SURROGATE}")


class TraceWriter:
    """``with TraceWriter(path, header) as out: out.write_fields(...)``."""

    def __init__(
        self, path: str | os.PathLike[str], header: TraceHeader | None, *, in_place: bool = False,
        resume: tuple[int, int] | None = None,
    ) -> None:
        self.path = Path(path)
        self.header = header
        self.in_place = in_place or resume is not None
        self.resume = resume
        self.format = trace_format(path)
        self._rows_flushed = 0 if resume is None else resume[1]
        self._stack: ExitStack | None = None
        self._handle: Any = None
        self._buffer: list[str] = []
        self._tails: dict[tuple, str] = {}  # JSONL: transition -> row text after t, episode
        self._state_texts: dict[State, str] = {}  # JSONL: state tuple -> its JSON (a tail's parts)
        self._cells: dict[State, tuple[str, ...]] = {}  # CSV: state tuple -> cells
        self._csv: Any = None
        self._json_states: bool | None = None  # CSV: a state is one JSON-list cell (None: no header row yet)
        self._first_state: State | None = None  # the shape every state must have (``_check_shape``)
        self._last_t = -1  # the tick of the last row written (-1: none yet, or rows before a resume)

    def __enter__(self) -> TraceWriter:
        with ExitStack() as stack:  # (a failed header write closes what was opened: no temporary left)
            if self.in_place:  # (atomic_open names the file of a write the disk refuses itself)
                stack.enter_context(refusals_named(self.path, kept=False))
            if self.resume is not None:
                os.truncate(self.path, self.resume[0])
                self._handle = stack.enter_context(open(self.path, "a", encoding="utf-8", newline=""))
            elif self.in_place:
                self._handle = stack.enter_context(open(self.path, "w", encoding="utf-8", newline=""))
            else:
                self._handle = stack.enter_context(atomic_open(self.path))
            if self.header is not None and self.resume is None:
                prefix = "" if self.format == "jsonl" else "# "
                self._handle.write(prefix + json.dumps(self.header.to_document(), separators=(",", ":")) + "\n")
            if self.format == "csv":
                self._csv = csv.writer(self._handle, lineterminator="\n")
            self._stack = stack.pop_all()
        return self

    def __exit__(self, exc_type: Any, exc: Any, tb: Any) -> bool:
        assert self._stack is not None
        try:
            if exc_type is None:
                if self.format == "csv" and self._json_states is None:
                    self._write_csv_header(self.header.goal_states[0] if self.header and self.header.goal_states else None)
                self._flush()
        except BaseException as error:
            self._stack.__exit__(type(error), error, error.__traceback__)
            raise
        return bool(self._stack.__exit__(exc_type, exc, tb))

    def write(self, row: TraceRow) -> None:
        self.write_fields(
            row.t, row.episode, row.state, row.action, row.reward, row.next_state, row.done,
            source=row.source, event=row.event, ticks=row.ticks,
        )

    def write_fields(
        self,
        t: int,
        episode: int,
        state: State,
        action: str,
        reward: float,
        next_state: State,
        done: bool,
        source: str = DEFAULT_SOURCE,
        event: str | None = None,
        ticks: int = 1,
    ) -> None:
        if not t > self._last_t:  # (a reader refuses a tick that does not increase)
            raise AutocopError(f"trace row t={short(t)}: expected a tick index greater than the previous row's ({self._last_t})")
        self._last_t = t
        if self._csv is not None:
            self._write_csv(t, episode, state, action, reward, next_state, done, source, event, ticks)
            return
        key = (state, action, reward, next_state, done, source, event, ticks)
        try:
            tail = self._tails.get(key) or self._tail(key)
        except TypeError:  # an unhashable state (a list)
            _check_state(state)
            _check_state(next_state)
            raise
        buffer = self._buffer
        buffer.append(f'{{"t":{t},"episode":{episode}{tail}')
        if len(buffer) >= _CHUNK_ROWS:
            self._flush()

    def write_rows(self, rows: Sequence[TraceRow]) -> None:
        """Write rows: ``TraceRow``s, or named tuples whose first ten fields are its (the online
        loop's). The fields after ``t`` and ``episode`` (``state`` to ``ticks``) are the
        transition, the key of the text cache, taken in one slice; the rows' text goes to the
        file in one piece. Their ticks must increase, from the last row written (checked in C)."""
        if not rows:
            return
        if not all(map(lt, chain((self._last_t,), map(_T, rows)), map(_T, rows))):
            i = next(i for i, row in enumerate(rows) if not row.t > (rows[i - 1].t if i else self._last_t))
            raise AutocopError(f"trace row t={short(rows[i].t)}: expected a tick index greater than the previous "
                               f"row's ({rows[i - 1].t if i else self._last_t})")
        self._last_t = rows[-1].t
        if self._csv is not None:
            for row in rows:
                try:
                    self._write_csv(*row[:_ROW_ITEMS])
                except AutocopError as exc:
                    raise self._bad_tick(row.t, row.state, row.action, exc) from None
            return
        tails, tail_of = self._tails, self._tail
        parts: list[str] = []
        extend = parts.extend  # the pieces of each line, joined once (cheaper than a string a row)
        episode, episode_text = None, ""  # the text of the episode number, made once per episode
        for row in rows:
            key = row[_TRANSITION]
            try:
                tail = tails.get(key) or tail_of(key)
            except TypeError:  # an unhashable state (a list)
                _check_state(row.state)
                _check_state(row.next_state)
                raise
            except AutocopError as exc:
                raise self._bad_tick(row.t, row.state, row.action, exc) from None
            if row.episode != episode:
                episode = row.episode
                episode_text = f',"episode":{episode}'
            extend(('{"t":', str(row.t), episode_text, tail))
        self._flush()  # the rows written before these
        self._handle.write("".join(parts))
        self._rows_flushed += len(rows)
        if self.in_place:
            self._handle.flush()

    @property
    def bytes_written(self) -> int:
        """The length of the file so far (everything written has reached it)."""
        self._flush()
        self._handle.flush()
        return self._handle.tell()

    def tick_logger(self, actions: Sequence[str],
                    on_new_row: Callable[[State, str, float, State], None] | None = None
                    ) -> Callable[[Sequence[tuple]], None]:
        """A ``train_atomic`` ``on_ticks`` callback that writes each of a batch of ticks
        ``(t, episode, state, action index, reward, next_state, terminated, event)`` as a row,
        at the recorder's speed (the same text and cache as ``write_fields``).

        ``on_new_row(state, action, reward, next_state)`` is told of every row whose text is
        not already cached, in order: each distinct row at least once, so a check over
        distinct transitions (``record``'s reward check) costs nothing on the ticks that
        repeat one. CSV rows are not cached: it is told of every row."""
        if self._csv is not None:
            write = self.write_fields

            def on_csv_ticks(ticks: Sequence[tuple]) -> None:
                try:
                    for t, episode, state, action, reward, next_state, terminated, event in ticks:
                        if on_new_row is not None:
                            on_new_row(state, actions[action], reward, next_state)
                        write(t, episode, state, actions[action], reward, next_state, terminated, event=event)
                except AutocopError as exc:
                    raise self._bad_tick(t, state, actions[action], exc) from None

            return on_csv_ticks
        tail_of, flush = self._tail, self._flush
        # (state, action index, reward, next_state, terminated, event) -> the row's text after t
        # and episode (``_tail``'s): a shorter key than write_fields', hashed every tick
        tails: dict[tuple, str] = {}
        episode_now, episode_text = -1, ""  # the episode's field, formatted once an episode

        def on_ticks(ticks: Sequence[tuple]) -> None:
            nonlocal episode_now, episode_text
            append = self._buffer.append
            for t, episode, state, action, reward, next_state, terminated, event in ticks:
                key = (state, action, reward, next_state, terminated, event)
                try:  # (a subscript costs less than a call of get: most rows repeat a transition)
                    tail = tails[key]
                except KeyError:
                    try:
                        tail = tail_of((state, actions[action], reward, next_state, terminated, DEFAULT_SOURCE, event, 1))
                    except AutocopError as exc:
                        raise self._bad_tick(t, state, actions[action], exc) from None
                    if len(tails) >= _CACHE_LIMIT:
                        tails.clear()
                    tails[key] = tail
                    if on_new_row is not None:
                        on_new_row(state, actions[action], reward, next_state)
                if episode != episode_now:
                    episode_now, episode_text = episode, f',"episode":{episode}'
                append(f'{{"t":{t}{episode_text}{tail}')
            if ticks:
                self._last_t = ticks[-1][0]
            flush()

        return on_ticks

    @property
    def rows_written(self) -> int:
        return self._rows_flushed + len(self._buffer)

    # ---- helpers ---------------------------------------------------------------------------

    def _flush(self) -> None:
        if self._buffer:
            self._handle.write("".join(self._buffer))
            self._rows_flushed += len(self._buffer)
            self._buffer.clear()

    def _bad_tick(self, t: int, state: Any, action: Any, problem: AutocopError) -> AutocopError:
        """A tick the environment returned that cannot be a row, said with the tick, where it
        happened and the environment: a user's class may return a bad value long after its
        first step (which autocop checks)."""
        sim = f"simulator '{self.header.sim}', " if self.header is not None else ""
        return AutocopError(f"{sim}tick {t} (action {short(action)} in state {state_text(state)}): {problem}")

    def _tail(self, key: tuple) -> str:
        """The JSONL text of a row after ``t`` and ``episode``: a function of the transition
        alone, and a run repeats the same few hundred transitions, so it is made once per
        distinct transition (the cache is cleared past ``_CACHE_LIMIT``, for rewards that never
        repeat)."""
        state, action, reward, next_state, done, source, event, ticks = key
        _check_action(action)
        _check_event(event)
        if source != DEFAULT_SOURCE and _unencodable(source):
            raise AutocopError(f"trace source {short(source)}: {_SURROGATE}")
        tail = (
            f',"state":{self._state_text(state)},"action":{json.dumps(action, ensure_ascii=False)},'
            f'"reward":{_encode_reward(reward)},"next_state":{self._state_text(next_state)},'
            f'"done":{"true" if done else "false"}'
        )
        if source != DEFAULT_SOURCE:
            tail += f',"source":{json.dumps(source, ensure_ascii=False)}'
        if event is not None:
            tail += f',"event":{json.dumps(event, ensure_ascii=False)}'
        if ticks != 1:
            tail += f',"ticks":{int(ticks)}'
        if len(tail) > _SHORT_TAIL and len(tail.encode()) > LINE_LIMIT - _ROW_HEAD - 2:  # (2: its "}\n")
            raise AutocopError(f"trace row of {len(tail.encode()):,} bytes after its t and episode: expected lines of at "
                               f"most {LINE_LIMIT:,} bytes, the longest a reader accepts (a state, action or source that long)")
        if len(self._tails) >= _CACHE_LIMIT:
            self._tails.clear()
            self._state_texts.clear()
        tail = self._tails[key] = tail + "}\n"
        return tail

    def _state_text(self, state: State) -> str:
        """A state's JSON, made once per state: the transitions a run meets share few states."""
        text = self._state_texts.get(state)
        if text is None:
            text = _state_json(state)
            self._check_shape(state)
            self._state_texts[state] = text
        return text

    def _check_shape(self, state: State) -> None:
        """Refuse a state of another width or other kinds of values than the first one written
        (checked once per distinct state): a reader refuses such a trace at its row, so it is
        refused here, at the tick, rather than written for nothing."""
        if self._first_state is None:
            self._first_state = state
            return
        problem = state_mismatch(state, self._first_state)
        if problem is not None:
            raise AutocopError(f"trace state {state_text(state)}: {problem.format(source='the states before it')}")

    def _state_cells(self, state: State) -> tuple[str, ...]:
        try:
            cells = self._cells.get(state)
        except TypeError:  # an unhashable state (a list)
            _check_state(state)
            raise
        if cells is None:
            _check_state(state)
            if self._json_states is None:
                self._write_csv_header(state)
            self._check_shape(state)
            if self._json_states:
                cells = (_state_json(state),)
                if len(cells[0]) > csv.field_size_limit():
                    raise AutocopError(f"trace state {state_text(state)}: expected a state of at most "
                                       f"{csv.field_size_limit():,} characters as JSON, the longest CSV field a reader accepts")
            else:
                cells = tuple(("true" if v else "false") if isinstance(v, bool) else str(v) for v in state)
            self._cells[state] = cells
        return cells

    def _write_csv_header(self, first: State | None) -> None:
        """The header row, with state columns for states like ``first``: numbered (``state.0``,
        ...) for integers and booleans; one JSON-list column when it holds a string (a CSV cell
        is typed by what it holds: ``12`` would read back as an integer, `` e `` as ``e``), and
        when there is no state to size the columns. The states after it keep its kinds."""
        self._json_states = first is None or any(isinstance(v, str) for v in first)
        if self._json_states:
            state, next_state = ["state"], ["next_state"]
        else:
            state = [f"state.{i}" for i in range(len(first))]
            next_state = [f"next_state.{i}" for i in range(len(first))]
        self._csv.writerow(
            ["t", "episode", *state, "action", "reward", *next_state, "done", "source", "event", "ticks"]
        )

    def _write_csv(
        self, t: int, episode: int, state: State, action: str, reward: float,
        next_state: State, done: bool, source: str, event: str | None, ticks: int,
    ) -> None:
        _check_action(action)
        if event is not None:  # (a row's event is most often none: no call)
            _check_event(event)
        self._csv.writerow(
            (
                int(t), int(episode), *self._state_cells(state), action, _encode_reward(reward),
                *self._state_cells(next_state), "true" if done else "false", source,
                "" if event is None else event, int(ticks),
            )
        )
        self._rows_flushed += 1
