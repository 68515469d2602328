"""Column mappings: how the columns of a delimited log (or the keys of a JSON-lines log's
objects) become trace rows.

A foreign log (written by another system) is read through a mapping YAML file::

    header: true                 # the first line names the columns (default true)
    delimiter: ","               # default ","
    state: [0, 1, 2]             # state columns, by header name or 0-based index
    action: 3
    next_state: [4, 5, 6]        # optional: without it, the state of the row after (in its episode)
    reward: 0                    # a number: a constant reward; a name or {column: N}: a column
    done: finished               # optional; also optional: t, episode, source, event, ticks
    actions: {L: steer_left}     # optional renames of action names
    interleaved: true            # optional: episodes' rows interleaved (a fleet in one log), told apart by episode

A column is named by its header name or by its 0-based index (an index is needed when the header
repeats a name). ``reward`` is the exception: a plain number there is a constant reward (the
paper allows a log without rewards), so a reward column is given by name or as ``{column: N}``.
An autocop CSV trace is read through the mapping its header row implies (``native_mapping``).
A log whose first line is a JSON object is JSON lines: the columns are the keys of its objects
(``json_keys``), by name.
"""

from __future__ import annotations

import os
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from autocop_cli.errors import InputError
from autocop_cli.fileio import UnquotedText, parse_document, read_text

Column = int | str

_SINGLE_COLUMNS = ("action", "done", "t", "episode", "source", "event", "ticks")
_KEYS = ("header", "delimiter", "state", "next_state", "reward", "actions", "interleaved", *_SINGLE_COLUMNS)


@dataclass(frozen=True)
class TraceMapping:
    state: tuple[Column, ...]
    action: Column
    next_state: tuple[Column, ...]
    reward_column: Column | None = None
    reward_constant: float = 0.0
    done: Column | None = None
    t: Column | None = None
    episode: Column | None = None
    source: Column | None = None
    event: Column | None = None
    ticks: Column | None = None
    actions: dict[str, str] = field(default_factory=dict)
    header: bool = True
    delimiter: str = ","
    # True when state / next_state are single columns holding JSON lists (autocop CSV traces).
    json_states: bool = False
    # True for a foreign log's mapping, False for the one an autocop CSV trace's header implies: a
    # log's episodes may be named by text (run ids), and its time column is said not to be a tick.
    foreign: bool = True
    # True when the log has no next-state columns (the mapping names none): a row's next state is
    # the state of the row after it in its episode; ``next_state`` then repeats ``state``.
    next_state_follows: bool = False
    # True when the rows of several episodes come interleaved (the agents of a fleet logging to one
    # file): an episode's rows are the rows of its episode column, wherever they are.
    interleaved: bool = False
    # The mapping file it was read from, named in the errors about its columns (None: made in code).
    path: str | None = None


def load_mapping(path: str | os.PathLike[str]) -> TraceMapping:
    """A mapping file, read by fileio's strict YAML reader (no alias, no repeated key, sizes
    bounded), then checked."""
    path = str(path)
    return mapping_from_document(parse_document(path, read_text(path)), path)


def mapping_from_document(document: Any, path: str) -> TraceMapping:
    """Check a mapping file's value: every key known, every column a name or an index, each
    value of its type."""
    if not isinstance(document, dict):
        raise InputError(path, "a column mapping (a YAML mapping with state, action, next_state, reward)", got=document)
    unknown = sorted(str(key)[:80] for key in document if key not in _KEYS)
    if unknown:
        raise InputError(path, f"one of {', '.join(_KEYS)}", field=str(unknown[0]), got="an unknown key")
    for key in ("state", "action"):
        if document.get(key) is None:
            raise InputError(path, "a column (the key is missing or null)", field=key)

    def columns(key: str) -> tuple[Column, ...]:
        value = document[key]
        value = value if isinstance(value, list) else [value]
        if not value:
            raise InputError(path, "at least one column", field=key, got=value)
        return tuple(column(key, v) for v in value)

    def column(key: str, value: Any) -> Column:
        if isinstance(value, bool) or not isinstance(value, (int, str)) or value == "" or not _is_text(value):
            raise InputError(path, "a column name or a 0-based column index", field=key, got=value)
        if isinstance(value, int) and value < 0:
            raise InputError(path, "a 0-based column index (>= 0)", field=key, got=value)
        return value

    state = columns("state")
    next_state_follows = document.get("next_state") is None  # (a log of one state a line)
    next_state = state if next_state_follows else columns("next_state")
    if len(state) != len(next_state):
        raise InputError(path, f"{len(state)} columns, as many as 'state'", field="next_state", got=list(next_state))

    reward = document.get("reward", 0)
    reward_column: Column | None = None
    reward_constant = 0.0
    if isinstance(reward, dict):
        if set(reward) == {"column"}:
            reward_column = column("reward", reward["column"])
        elif set(reward) == {"constant"} and _is_number(reward["constant"]):
            reward_constant = float(reward["constant"])
        else:
            raise InputError(path, "a finite number, a column name, {column: N} or {constant: X}", field="reward", got=reward)
    elif _is_number(reward):
        reward_constant = float(reward)
    elif isinstance(reward, float):
        raise InputError(path, "a finite number, a column name, {column: N} or {constant: X}", field="reward", got=reward)
    else:
        reward_column = column("reward", reward)

    renames = document.get("actions") or {}
    if not isinstance(renames, dict) or not all(
        isinstance(k, (str, int)) and not isinstance(k, bool) and _is_text(k) and isinstance(v, str) and v and _is_text(v)
        for k, v in renames.items()
    ):
        raise InputError(
            path, "a mapping from logged action names (or numbers) to action names", field="actions", got=renames
        )
    header = document.get("header", True)
    if not isinstance(header, bool):
        raise InputError(path, "true or false", field="header", got=header)
    delimiter = document.get("delimiter", ",")
    if not isinstance(delimiter, str) or len(delimiter) != 1 or delimiter in '"\r\n\0' or not _is_text(delimiter):
        raise InputError(path, "one character, not a quote or a line break", field="delimiter", got=delimiter)
    singles = {k: column(k, document[k]) for k in _SINGLE_COLUMNS if document.get(k) is not None}
    interleaved = document.get("interleaved", False)
    if not isinstance(interleaved, bool):
        raise InputError(path, "true or false", field="interleaved", got=interleaved)
    if interleaved and "episode" not in singles:
        raise InputError(path, "an episode column with 'interleaved: true' (it tells the interleaved episodes' rows apart)",
                         field="episode", got=UnquotedText("none"))
    return TraceMapping(
        state=state,
        next_state=next_state,
        reward_column=reward_column,
        reward_constant=reward_constant,
        actions={str(k): v for k, v in renames.items()},
        header=header,
        delimiter=delimiter,
        next_state_follows=next_state_follows,
        interleaved=interleaved,
        path=path,
        **singles,
    )


_STATE_COLUMN = re.compile(r"(next_state|state)\.([0-9]+)\Z")
NATIVE_COLUMNS = ("t", "episode", "state", "action", "reward", "next_state", "done", "source", "event", "ticks")
_REQUIRED_COLUMNS = ("t", "episode", "action", "reward", "done")


def native_mapping(names: list[str], path: str, line: int) -> TraceMapping:
    """The mapping implied by the header row of an autocop CSV trace: every column known, none
    twice, none missing (``t, episode, state, action, reward, next_state, done``; ``source``,
    ``event``, ``ticks`` optional; a state as one JSON-list column or ``state.0, state.1, ...``)."""
    known = ", ".join((*NATIVE_COLUMNS[:3], "state.0, state.1, ...", *NATIVE_COLUMNS[3:6], "next_state.0, ...", *NATIVE_COLUMNS[6:]))
    numbered: dict[str, dict[int, int]] = {"state": {}, "next_state": {}}
    found: dict[str, int] = {}
    for index, name in enumerate(names):
        match = _STATE_COLUMN.match(name)
        if name in found or (match and int(match.group(2)) in numbered[match.group(1)]):
            raise InputError(path, "each column once", line=line, field=_cut(name), got=f"a second '{_cut(name)}' column")
        if match:
            numbered[match.group(1)][int(match.group(2))] = index
        elif name in NATIVE_COLUMNS:
            found[name] = index
        elif not name:
            # What pandas writes first by default: its index, which a trace has no use for.
            hint = " (pandas writes its index there: to_csv(index=False) leaves it out)" if index == 0 else ""
            raise InputError(path, f"a named trace column{hint}", line=line, field=f"column {index + 1}",
                             got="a column with no name")
        else:
            expected = _misread(names, index) or f"a trace column: {known}"
            raise InputError(path, expected, line=line, field=_cut(name), got="an unknown column")

    def state_columns(key: str) -> tuple[tuple[Column, ...], bool]:
        positions = numbered[key]
        if key in found:
            if positions:
                raise InputError(path, f"either a '{key}' column or {key}.N columns", line=line, field=key, got="both")
            return (found[key],), True
        if not positions:
            raise InputError(path, f"a '{key}' column or '{key}.0', '{key}.1', ... columns (the columns are {known})", line=line, field=key, got="none")
        if sorted(positions) != list(range(len(positions))):
            raise InputError(path, f"columns {key}.0 to {key}.{len(positions) - 1}", line=line, field=key, got=sorted(positions)[:10])
        return tuple(positions[i] for i in range(len(positions))), False

    for key in _REQUIRED_COLUMNS:
        if key not in found:
            raise InputError(path, f"a '{key}' column (the columns are {known})", line=line, field=key, got="none")
    state, json_state = state_columns("state")
    next_state, json_next = state_columns("next_state")
    if json_state != json_next or len(state) != len(next_state):
        raise InputError(path, "next_state columns shaped like the state columns", line=line, field="next_state")
    return TraceMapping(
        state=state,
        action=found["action"],
        next_state=next_state,
        reward_column=found["reward"],
        json_states=json_state,
        foreign=False,
        **{k: found[k] for k in ("done", "t", "episode", "source", "event", "ticks") if k in found},
    )


def _misread(names: list[str], index: int) -> str | None:
    """What the header row should be, when its first name shows what another program did to
    the file (None: nothing to say but the known columns)."""
    if index != 0:
        return None
    if names[0].startswith("#"):
        return ("the column names (line 1 is autocop's '# {header JSON}' line, split into cells by a program that "
                "saved the file again: remove it, or put it back as autocop wrote it)")
    separator = _other_separator(names, ",")
    if separator is None:
        return None
    shown, written = separator
    return (f"columns separated by ',' (these seem separated by '{shown}', as some spreadsheets write CSV: "
            f"save it with ',', or read it with --mapping and delimiter: {written})")


def _other_separator(names: list[str], delimiter: str) -> tuple[str, str] | None:
    """The separator a header row read as one name seems to be cut by, when it is not
    ``delimiter``: as shown (``\\t`` for a tab) and as a mapping's YAML writes it (``"\\t"``,
    in double quotes, or ``';'``); else None."""
    separator = next((c for c in ",;\t|" if c != delimiter and c in names[0]), None) if len(names) == 1 else None
    if separator is None:
        return None
    return ("\\t", '"\\t"') if separator == "\t" else (separator, f"'{separator}'")


def resolve(mapping: TraceMapping, names: list[str] | None, path: str, mapping_name: str) -> dict[str, Any]:
    """Column indices for each field of ``mapping``, checked against the header ``names``."""

    def index(key: str, ref: Column) -> int:
        if isinstance(ref, int):
            if names is not None and ref >= len(names):
                raise InputError(mapping_name, f"a column index below {len(names)} (the columns of {path})", field=key, got=ref)
            return ref
        if names is None:
            raise InputError(mapping_name, f"a 0-based column index ({path} has no header row)", field=key, got=ref)
        hits = [i for i, name in enumerate(names) if name == ref]
        if not hits:
            separator = _other_separator(names, mapping.delimiter)
            hint = "" if separator is None else f"; its header seems separated by '{separator[0]}': give delimiter: {separator[1]}"
            raise InputError(mapping_name, f"a column of {path} (one of {_cut(', '.join(names), 200)}){hint}",
                             field=key, got=ref)
        if len(hits) > 1:
            raise InputError(
                mapping_name, f"an unambiguous column: '{_cut(ref)}' is at indices {hits[:10]}, name one by index",
                field=key, got=ref,
            )
        return hits[0]

    return _each_column(mapping, index)


def json_keys(mapping: TraceMapping, path: str, mapping_name: str) -> dict[str, Any]:
    """``resolve`` for a JSON-lines log: the key of each field of ``mapping`` in the log's
    objects. An object names its fields, so every column must be a name; ``header: false`` and
    a ``delimiter``, which say how a delimited log is cut, are refused."""
    if not mapping.header:
        raise InputError(mapping_name, f"no 'header: false' ({path} holds JSON lines, whose objects name their fields)",
                         field="header")
    if mapping.delimiter != ",":
        raise InputError(mapping_name, f"no delimiter ({path} holds JSON lines, not delimited records)", field="delimiter")

    def key(field: str, ref: Column) -> str:
        if isinstance(ref, int):
            raise InputError(mapping_name, f"a key of the objects of {path} (the objects of a JSON-lines log name "
                             "their fields; a column index is for a delimited log)", field=field, got=ref)
        return ref

    return _each_column(mapping, key)


def _each_column(mapping: TraceMapping, look_up: Callable[[str, Column], Any]) -> dict[str, Any]:
    """``look_up(field, column)`` of every column the mapping names, by field (a list for the
    states; None for a field it names no column for)."""
    found: dict[str, Any] = {
        "state": [look_up("state", c) for c in mapping.state],
        "next_state": [look_up("next_state", c) for c in mapping.next_state],
        "action": look_up("action", mapping.action),
        "reward": None if mapping.reward_column is None else look_up("reward", mapping.reward_column),
    }
    for name in ("done", "t", "episode", "source", "event", "ticks"):
        ref = getattr(mapping, name)
        found[name] = None if ref is None else look_up(name, ref)
    return found


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and value - value == 0


def _is_text(value: Any) -> bool:
    """A string that can be written out as UTF-8 (no lone surrogate); any integer."""
    if isinstance(value, str):
        try:
            value.encode("utf-8")
        except UnicodeEncodeError:
            return False
    return True


def _cut(text: str, limit: int = 40) -> str:
    return text if len(text) <= limit else text[: limit - 3] + "..."
