"""Reading a trace as a stream of batches of ``TraceRow`` (SPEC §4), in bounded memory.

``read_trace`` reads the JSONL and CSV traces autocop writes and, through a column mapping, the
delimited logs of other systems. A row that cannot be read raises ``InputError`` naming the file,
the line and the field; a gap (a row whose state is not the previous row's next state, within one
episode) is reported as a warning, since real logs have gaps.

Speed: a JSONL row written by autocop is ``{"t":N,"episode":E,<rest>}`` and the rest repeats
(a system visits few distinct state-action-reward-next-state combinations), so the parsed rest is
memoised by its bytes and only ``t`` and ``episode`` are converted per row; the lines that miss
the memo are parsed together with one ``json.loads`` call. Parsed states are interned, so equal
states are one object (cheap to compare, little memory).
"""

from __future__ import annotations

import csv
import itertools
import json
import math
import os
import re
import warnings
from collections.abc import Callable, Iterator
from operator import itemgetter
from typing import Any

from autocop_cli.errors import AutocopError, InputError
from autocop_cli.traces.mapping import TraceMapping, load_mapping, native_mapping, resolve
from autocop_cli.traces.schema import DEFAULT_SOURCE, State, TraceHeader, TraceRow
from autocop_cli.traces.writer import trace_format

Batches = Iterator[list[TraceRow]]
_new_row = tuple.__new__  # TraceRow(...) without the named tuple's __new__ (a Python function)
_MEMO_LIMIT = 50_000  # memoised row tails / interned states kept before starting afresh
_INT = re.compile(r"-?\d+\Z")
_FLOAT = re.compile(r"-?(\d+\.\d*|\.\d+|\d+)([eE][-+]?\d+)?\Z")


def read_trace(
    path: str | os.PathLike[str],
    batch_size: int = 500,
    mapping: TraceMapping | str | os.PathLike[str] | None = None,
    on_warning: Callable[[str], None] | None = None,
) -> tuple[TraceHeader | None, Batches]:
    """Open a trace: its header (None when it has none) and an iterator over batches of rows.

    The header (and an empty file) is checked at once; the rows are read as the iterator is
    consumed, and a bad row raises ``InputError`` then. ``mapping`` (a ``TraceMapping`` or the
    path of a mapping YAML) reads a delimited foreign log. ``on_warning`` receives each warning
    (default: ``warnings.warn``).
    """
    path = str(path)
    if isinstance(batch_size, bool) or not isinstance(batch_size, int) or batch_size < 1:
        raise AutocopError(f"batch size {batch_size!r}: expected a positive integer")
    mapping_name = None
    if mapping is not None and not isinstance(mapping, TraceMapping):
        mapping_name = str(mapping)
        mapping = load_mapping(mapping)
    fmt = "delimited" if mapping is not None else trace_format(path)
    try:
        handle = open(path, "rb")
    except FileNotFoundError:
        raise AutocopError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise AutocopError(f"{path}: is a folder, expected a trace file") from None
    try:
        reader = _Reader(path, on_warning)
        if fmt == "jsonl":
            header, batches = reader.open_jsonl(handle, batch_size)
        else:
            header, batches = reader.open_delimited(handle, batch_size, mapping, mapping_name)
    except BaseException:
        handle.close()
        raise
    return header, batches


class _Reader:
    """The state of one read: memo, interned states, the previous row (for checks across batches)."""

    def __init__(self, path: str, on_warning: Callable[[str], None] | None) -> None:
        self.path = path
        self.warn = on_warning or (lambda message: warnings.warn(message, stacklevel=2))
        self.memo: dict[Any, tuple] = {}
        self.states: dict[tuple, State] = {}
        self.width: int | None = None
        self.width_line = 0
        self.previous: TraceRow | None = None
        self.rows = 0

    # ---- JSONL -------------------------------------------------------------------------------

    def open_jsonl(self, handle: Any, batch_size: int) -> tuple[TraceHeader | None, Batches]:
        first = handle.readline()
        if not first:
            raise InputError(self.path, "a trace: a header line and rows, found an empty file")
        header = None
        if first.lstrip().startswith(b"{") and b'"schema"' in first:
            header = TraceHeader.from_document(self._json_line(first, 1, last=False), self.path)
            return header, self._jsonl_batches(handle, batch_size, 2, [])
        return None, self._jsonl_batches(handle, batch_size, 1, [first])

    def _jsonl_batches(self, handle: Any, batch_size: int, line: int, pending: list[bytes]) -> Batches:
        with handle:
            while True:
                chunk = pending + list(itertools.islice(handle, batch_size - len(pending)))
                pending = []
                if not chunk:
                    break
                rows, lines = self._jsonl_rows(chunk, line)
                line += len(chunk)
                if rows:
                    self._check(rows, lines)
                    yield rows
        self._finish()

    def _jsonl_rows(self, chunk: list[bytes], first_line: int) -> tuple[list[TraceRow], list[int]]:
        memo = self.memo
        rows: list[Any] = []
        lines: list[int] = []
        misses: list[tuple[int, int, bytes]] = []
        for line, raw in enumerate(chunk, first_line):
            parts = raw.split(b",", 2)
            if len(parts) == 3:
                tail = memo.get(parts[2])
                if tail is not None:
                    t, episode = parts[0][5:], parts[1][10:]
                    if t.isdigit() and episode.isdigit() and parts[0][:5] == b'{"t":' and parts[1][:10] == b'"episode":':
                        rows.append(_new_row(TraceRow, (int(t), int(episode), *tail)))
                        lines.append(line)
                        continue
            if raw.isspace():
                continue
            misses.append((len(rows), line, raw))
            rows.append(None)
            lines.append(line)
        if misses:
            try:
                objects = json.loads(b"[" + b",".join(raw for _, _, raw in misses) + b"]")
            except (ValueError, UnicodeDecodeError):
                objects = None  # locate the bad line below
            for k, (index, line, raw) in enumerate(misses):
                last = not raw.endswith(b"\n")
                document = objects[k] if objects is not None else self._json_line(raw, line, last)
                rows[index] = self._row_from_document(document, line, raw)
        return rows, lines

    def _json_line(self, raw: bytes, line: int, last: bool) -> Any:
        try:
            return json.loads(raw)
        except UnicodeDecodeError as exc:
            raise InputError(self.path, "UTF-8 text", line=line, got=f"byte {exc.object[exc.start]:#x}") from None
        except ValueError as exc:
            expected = "a complete JSON object (the last line is truncated)" if last else "a JSON object"
            raise InputError(self.path, expected, line=line, got=getattr(exc, "msg", str(exc))) from None

    def _row_from_document(self, document: Any, line: int, raw: bytes) -> TraceRow:
        if not isinstance(document, dict):
            raise InputError(self.path, "a JSON object (a trace row)", line=line, got=document)
        for name in ("t", "episode", "state", "action", "reward", "next_state", "done"):
            if name not in document:
                raise InputError(self.path, "a value (the field is missing)", line=line, field=name)
        t = self._count(document["t"], line, "t")
        episode = self._count(document["episode"], line, "episode")
        state = self._state(document["state"], line, "state")
        next_state = self._state(document["next_state"], line, "next_state")
        action = self._action(document["action"], line)
        reward = self._reward(document["reward"], line)
        done = document["done"]
        if not isinstance(done, bool):
            raise InputError(self.path, "true or false", line=line, field="done", got=done)
        source = document.get("source", DEFAULT_SOURCE)
        if not isinstance(source, str) or not source:
            raise InputError(self.path, "a source name", line=line, field="source", got=source)
        event = document.get("event")
        if event is not None and (not isinstance(event, str) or not event):
            raise InputError(self.path, "an event name or null", line=line, field="event", got=event)
        ticks = self._count(document.get("ticks", 1), line, "ticks", minimum=1)
        tail = (state, action, reward, next_state, done, source, event, ticks)
        parts = raw.split(b",", 2)
        if (
            len(parts) == 3 and parts[0][:5] == b'{"t":' and parts[1][:10] == b'"episode":'
            and b'"t"' not in parts[2] and b'"episode"' not in parts[2]
        ):
            self._remember(parts[2], tail)
        return TraceRow(t, episode, *tail)

    # ---- CSV and mapped delimited logs -------------------------------------------------------

    def open_delimited(
        self, handle: Any, batch_size: int, mapping: TraceMapping | None, mapping_name: str | None
    ) -> tuple[TraceHeader | None, Batches]:
        lines = _decoded_lines(handle, self.path)
        header = None
        offset = 0
        first = next(lines, None)
        if first is None:
            raise InputError(self.path, "a trace: a header row and rows, found an empty file")
        if mapping is None and first.startswith("#"):
            document = self._json_line(first[1:].encode(), 1, last=False)
            header = TraceHeader.from_document(document, self.path)
            offset = 1
            first = None
        delimiter = "," if mapping is None else mapping.delimiter
        rows = csv.reader(itertools.chain([first] if first is not None else [], lines), delimiter=delimiter)
        names = None
        if mapping is None or mapping.header:
            names = next(rows, None)
            if names is None:
                raise InputError(self.path, "a header row after the '#' header line", line=offset + 1)
            names = [name.strip() for name in names]
            if mapping is None:
                mapping = native_mapping(names, self.path, offset + 1)
        columns = resolve(mapping, names, self.path, mapping_name or self.path)
        return header, self._delimited_batches(handle, rows, offset, batch_size, mapping, columns, names)

    def _delimited_batches(
        self, handle: Any, rows: Any, offset: int, batch_size: int,
        mapping: TraceMapping, columns: dict[str, Any], names: list[str] | None,
    ) -> Batches:
        width = None if names is None else len(names)
        tail_indices = [*columns["state"], *columns["next_state"], columns["action"]]
        tail_indices += [columns[k] for k in ("reward", "done", "source", "event", "ticks") if columns[k] is not None]
        tail_key = itemgetter(*tail_indices) if len(tail_indices) > 1 else (lambda cells: (cells[tail_indices[0]],))
        t_index, episode_index = columns["t"], columns["episode"]
        memo = self.memo
        with handle:
            while True:
                batch: list[TraceRow] = []
                lines: list[int] = []
                for cells in itertools.islice(rows, batch_size):
                    line = offset + rows.line_num
                    if not cells:
                        continue
                    if width is None:
                        width = len(cells)
                    if len(cells) != width:
                        raise InputError(self.path, f"{width} fields", line=line, got=f"{len(cells)} fields")
                    key = tail_key(cells)
                    tail = memo.get(key)
                    if tail is None:
                        tail = self._tail_from_cells(cells, line, mapping, columns)
                        self._remember(key, tail)
                    t = self.rows if t_index is None else self._count(typed_value(cells[t_index]), line, "t")
                    episode = 0 if episode_index is None else self._count(typed_value(cells[episode_index]), line, "episode")
                    batch.append(_new_row(TraceRow, (t, episode, *tail)))
                    lines.append(line)
                    self.rows += 1
                if not batch:
                    break
                self._check(batch, lines)
                yield batch
        self._finish()

    def _tail_from_cells(self, cells: list[str], line: int, mapping: TraceMapping, columns: dict[str, Any]) -> tuple:
        def states(key: str) -> State:
            if mapping.json_states:
                cell = cells[columns[key][0]]
                try:
                    value = json.loads(cell)
                except ValueError:
                    raise InputError(self.path, "a JSON list of state values", line=line, field=key, got=cell) from None
                return self._state(value, line, key)
            values = []
            for i in columns[key]:
                if not cells[i].strip():
                    raise InputError(self.path, "a state value", line=line, field=f"{key} (column {i})", got=cells[i])
                values.append(typed_value(cells[i]))
            return self._state(values, line, key)

        action = cells[columns["action"]].strip()
        action = mapping.actions.get(action, action)
        reward = mapping.reward_constant
        if columns["reward"] is not None:
            reward = self._reward(typed_value(cells[columns["reward"]]), line)
        done = False
        if columns["done"] is not None:
            done = typed_value(cells[columns["done"]])
            if done in (0, 1) and not isinstance(done, float):
                done = bool(done)
            if not isinstance(done, bool):
                raise InputError(self.path, "true or false (or 1 or 0)", line=line, field="done", got=cells[columns["done"]])
        source, event, ticks = DEFAULT_SOURCE, None, 1
        if columns["source"] is not None:
            source = cells[columns["source"]].strip() or DEFAULT_SOURCE
        if columns["event"] is not None:
            event = cells[columns["event"]].strip() or None
        if columns["ticks"] is not None:
            ticks = self._count(typed_value(cells[columns["ticks"]]), line, "ticks", minimum=1)
        return (states("state"), self._action(action, line), reward, states("next_state"), done, source, event, ticks)

    # ---- shared checks -------------------------------------------------------------------------

    def _remember(self, key: Any, tail: tuple) -> None:
        if len(self.memo) >= _MEMO_LIMIT:
            self.memo.clear()
        self.memo[key] = tail

    def _count(self, value: Any, line: int, field: str, minimum: int = 0) -> int:
        if isinstance(value, bool) or not isinstance(value, int) or value < minimum:
            raise InputError(self.path, f"an integer >= {minimum}", line=line, field=field, got=value)
        return value

    def _action(self, value: Any, line: int) -> str:
        if not isinstance(value, str) or not value:
            raise InputError(self.path, "an action name", line=line, field="action", got=value)
        return value

    def _reward(self, value: Any, line: int) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise InputError(self.path, "a number", line=line, field="reward", got=value)
        return float(value)

    def _state(self, value: Any, line: int, field: str) -> State:
        if not isinstance(value, list) or not value:
            raise InputError(self.path, "a non-empty list of state values", line=line, field=field, got=value)
        state = tuple(value)
        # Keyed by the value types too: (1, 0) and (True, False) are equal tuples.
        key = (state, tuple(map(type, state)))
        interned = self.states.get(key)
        if interned is not None:
            return interned
        for v in state:
            if not isinstance(v, (int, float, str)) or (isinstance(v, float) and not math.isfinite(v)):
                raise InputError(self.path, "state values that are integers, numbers, booleans or strings", line=line, field=field, got=value)
        if self.width is None:
            self.width, self.width_line = len(state), line
        elif len(state) != self.width:
            raise InputError(
                self.path, f"{self.width} state values, like the state on line {self.width_line}",
                line=line, field=field, got=value,
            )
        if len(self.states) >= _MEMO_LIMIT:
            self.states.clear()
        self.states[key] = state
        return state

    def _check(self, rows: list[TraceRow], lines: list[int]) -> None:
        """Ticks increase; a gap within an episode (state != previous next_state) is a warning."""
        previous = self.previous
        for row, line in zip(rows, lines):
            if previous is not None:
                if row.t <= previous.t:
                    raise InputError(
                        self.path, f"a tick index greater than the previous row's ({previous.t})",
                        line=line, field="t", got=row.t,
                    )
                expected = previous.next_state
                if (
                    row.state is not expected and row.episode == previous.episode
                    and not previous.done and row.state != expected
                ):
                    self.warn(
                        f"{self.path}:{line}: gap in the trace: state {list(row.state)} is not the "
                        f"previous row's next_state {list(expected)}"
                    )
            previous = row
        self.previous = previous

    def _finish(self) -> None:
        if self.previous is None:
            raise InputError(self.path, "at least one trace row, found none (the file holds only a header)")


def _decoded_lines(handle: Any, path: str) -> Iterator[str]:
    for line, raw in enumerate(handle, 1):
        try:
            yield raw.decode("utf-8")
        except UnicodeDecodeError as exc:
            raise InputError(path, "UTF-8 text", line=line, got=f"byte {exc.object[exc.start]:#x}") from None


def typed_value(cell: str) -> Any:
    """A cell as a value: an integer, a number, true/false, else the (stripped) string."""
    text = cell.strip()
    if _INT.match(text):
        return int(text)
    if _FLOAT.match(text):
        return float(text)
    lowered = text.lower()
    if lowered in ("true", "false"):
        return lowered == "true"
    return text
