"""Reading a trace as a stream of batches of ``TraceRow``: strictly, fast, in bounded memory.

``read_trace`` reads the JSONL and CSV traces autocop writes and, through a column mapping, the
delimited logs of other systems, plain or gzip-compressed (``NAME.jsonl.gz``), from a file or
from standard input (``-``, its format told by its first bytes). Whatever the file holds, it
either yields exactly the rows the file means or raises one ``InputError``
naming the file, the line and the field; a gap (a row whose state is not the previous row's
next state, within one episode) is only a warning, since real logs have gaps. docs/traces.md states the formats and every rule enforced here.

How it reads, strictly and fast at once:

* The file is read in blocks of whole lines (``BLOCK_BYTES``; a line has at most ``LINE_LIMIT``
  bytes), so the reader's memory is bounded in bytes whatever the file: a block and its rows.
* JSONL: each line is decoded on its own by msgspec's typed decoding (one JSON object per line,
  known fields only, each value of its type and range, no NaN, no lone surrogate, states as wide
  as the first row's), so every layout (separators, key order, optional fields written out)
  costs the same. msgspec keeps the last of two equal keys (its documented behaviour), so
  duplicates are caught by counting: every ``"`` of valid JSON delimits a key or a string, and a
  block's count must be exactly that of the keys and strings its rows decoded to; a repeated key
  (or an escaped quote) adds some and sends the block down the line-by-line path. (Once a block
  writes optional fields at their defaults, ``"event":null``, the rows are decoded with the
  fields they leave out marked UNSET, so that the count stays exact.)
* CSV: the csv module with a strict dialect; a block must give one record per line, each as wide
  as the header. The part of a row after ``t`` and ``episode`` repeats (a system visits few
  distinct transitions), so it is converted once per distinct text and memoised, the memo
  bounded in bytes (``MEMO_BYTES``); ``t`` and ``episode`` are checked as one string of digits.
* A block's rows are made with the cyclic garbage collector paused (``_without_gc``), and the
  checks across rows (ticks increase, gaps) run as C-level ``map``s over a block. The
  line-by-line path runs only for a block that fails a fast check: it applies every rule to each
  line and words the error of the first bad one.
"""

from __future__ import annotations

import contextlib
import csv
import functools
import gc
import hashlib
import io
import json
import os
import re
import sys
from collections.abc import Callable, Iterator, Sequence
from itertools import chain, compress, count, repeat
from operator import add, itemgetter, lt, methodcaller, ne
from typing import Annotated, Any, NamedTuple, Union

import msgspec

from autocop_cli.errors import AutocopError, InputError, ignore, warn
from autocop_cli.fileio import STDIN, STDIN_NAME, UnquotedText, is_pipe, reading
from autocop_cli.states import first_mismatch, kind_expected, kind_got, kinds_of, state_text
from autocop_cli.traces.mapping import TraceMapping, json_keys, load_mapping, native_mapping, resolve
from autocop_cli.traces.schema import (
    DEFAULT_SOURCE, LINE_LIMIT, MAX_INT, OPTIONAL_FIELDS, ROW_FIELDS, State, TraceHeader, TraceRow,
)
from autocop_cli.traces.writer import COMPRESSED, read_format

Batches = Iterator[list[TraceRow]]

BLOCK_BYTES = 32 << 10  # bytes read at once: a block's rows are still in the CPU cache when mined
MEMO_BYTES = 16 << 20  # CSV: the memo of converted row tails is emptied past this many bytes
_EPISODE_CELLS = 1 << 16  # a log's memo of episode cells is emptied past this many
_EPISODE_CELL_CHARS = 256  # and holds none longer (at most 16 MB)
OPEN_EPISODES = 1 << 16  # an interleaved log's unfinished episodes kept apart (the least recently seen dropped)
_RECENT_EPISODES = 1 << 12  # the unfinished episodes a log's reader remembers, to tell a log interleaved
_MEMO_ENTRY_BYTES = 400  # a memo entry's own objects (key tuple, tail tuple, states), roughly
_GOT_LIMIT = 60  # characters of a bad value quoted in an error
_JSON_SPACE = b" \t\r"  # JSON's whitespace, but the newline that ends a line
_GZIP_MAGIC = b"\x1f\x8b"  # the first two bytes of a gzip stream

_FIELDS = ROW_FIELDS + OPTIONAL_FIELDS
_STATE_VALUES = "integers (within 64 bits), booleans or strings"
EXPECTED = {
    "t": "a tick index (an integer from 0 to 2**63-1)",
    "episode": "an episode number (an integer from 0 to 2**63-1)",
    "logged t": ("a tick index (an integer from 0 to 2**63-1; a timestamp is none: leave t out of the mapping, and a "
                 "row's place in the log is its tick)"),
    "named episode": "an episode number (an integer from 0 to 2**63-1) or name (a non-empty string, such as a run id)",
    "state": f"a non-empty list of state values: {_STATE_VALUES}",
    "next_state": f"a non-empty list of state values: {_STATE_VALUES}",
    "action": "an action name (a non-empty string)",
    "reward": "a finite number",
    "done": "true or false",
    "source": "a source name (a non-empty string)",
    "event": "an event name (a non-empty string) or null",
    "ticks": "a tick count (an integer from 1 to 2**63-1)",
}

_new_row = tuple.__new__  # TraceRow(...) without the named tuple's __new__ (a Python function)
_Count = Annotated[int, msgspec.Meta(ge=0, le=MAX_INT)]
_StateInt = Annotated[int, msgspec.Meta(ge=-MAX_INT - 1, le=MAX_INT)]
_StateValue = Union[_StateInt, bool, str]
_Name = Annotated[str, msgspec.Meta(min_length=1)]
_Ticks = Annotated[int, msgspec.Meta(ge=1, le=MAX_INT)]


_KIND_TYPES = {bool: bool, int: _StateInt, str: str}  # a state value of each kind, as msgspec types it


@functools.cache
def _row_decoder(kinds: tuple[type, ...] | None, unset: bool = False) -> Callable[[bytes], Any]:
    """msgspec's decoder of a JSONL row whose states hold a value of each of ``kinds`` (the
    first row's; any state values, when None): the fields of ``TraceRow``, in its order, with
    its defaults, or UNSET for the optional fields a row leaves out when ``unset``
    (``gc=False``: a row holds no container that could form a cycle). A state of fixed kinds
    is a fixed-length tuple type, so msgspec itself refuses a value of another kind."""
    if kinds is None:
        state = Annotated[tuple[_StateValue, ...], msgspec.Meta(min_length=1)]
    else:
        state = tuple[tuple(_KIND_TYPES[kind] for kind in kinds)]
    absent = msgspec.UnsetType if unset else None
    row = msgspec.defstruct(
        "JsonRow",
        [
            ("t", _Count), ("episode", _Count), ("state", state), ("action", _Name), ("reward", float),
            ("next_state", state), ("done", bool),
            ("source", Union[_Name, absent] if unset else _Name, msgspec.UNSET if unset else DEFAULT_SOURCE),
            ("event", Union[_Name, None, absent], msgspec.UNSET if unset else None),
            ("ticks", Union[_Ticks, absent] if unset else _Ticks, msgspec.UNSET if unset else 1),
        ],
        forbid_unknown_fields=True, gc=False,
    )
    return msgspec.json.Decoder(row).decode


_ABSENT = msgspec.Raw(b"")


# The text of each field of a row, to quote what a bad field holds in its error.
_decode_raw_row = msgspec.json.Decoder(msgspec.defstruct("RawRow", [(f, msgspec.Raw, _ABSENT) for f in _FIELDS])).decode
_decode_state = msgspec.json.Decoder(Annotated[tuple[_StateValue, ...], msgspec.Meta(min_length=1)]).decode
_as_tuple = msgspec.structs.astuple
_DECODE_ERRORS = (msgspec.DecodeError, RecursionError)  # msgspec.ValidationError is a DecodeError
# a field of every row, by name (C-level over a block's rows)
_T, _EPISODE, _STATE, _NEXT_STATE, _SOURCE, _EVENT, _TICKS = (
    itemgetter(TraceRow._fields.index(name)) for name in ("t", "episode", "state", "next_state", "source", "event", "ticks"))


def read_trace(
    path: str | os.PathLike[str],
    batch_size: int = 500,
    mapping: TraceMapping | str | os.PathLike[str] | None = None,
    on_warning: Callable[[str], None] | None = warn,
    span: TraceSpan | None = None,
    digest: Any = None,
) -> tuple[TraceHeader | None, Batches]:
    """Open a trace: its header (None when it has none) and an iterator over batches of rows.

    The header (and an empty file) is checked at once; the rows are read as the iterator is
    consumed, and a bad row raises ``InputError`` then. ``mapping`` (a ``TraceMapping`` or the
    path of a mapping YAML) reads a delimited foreign log. ``on_warning`` receives each warning
    (default ``errors.warn``: ``warnings.warn`` with ``AutocopWarning``; None: none). With
    ``span`` (JSONL and autocop's CSV), only the rows of a byte range of the file are yielded,
    and the iterator is a ``SpanBatches`` (see ``TraceSpan``).

    ``path`` ``-`` (``STDIN``) reads standard input, named ``<stdin>`` in errors: gzip-compressed
    when it starts with gzip's two magic bytes, then (without a mapping) JSONL when its first
    line starts with ``{`` or is blank, else CSV. ``digest`` (a ``hashlib`` object, standard input
    only) is fed every byte read from it, as it is read: a pipe cannot be read a second time to
    hash it, and a whole read reads it to its end.
    """
    path = str(path)
    piped = path == STDIN
    if span is not None and mapping is not None:  # (a log without t numbers its ticks from the start)
        raise AutocopError(f"{path}: a span is read of a JSONL or CSV trace, not of a mapped log")
    if piped and span is not None:
        raise AutocopError("-: a span is read of a file, not of standard input (it is read whole)")
    if digest is not None and not (piped or is_pipe(path)):
        raise AutocopError(f"{path}: a digest is taken of standard input (-), or of a pipe, as it is read; "
                           "hash a file on its own")
    if isinstance(batch_size, bool) or not isinstance(batch_size, int) or batch_size < 1:
        raise AutocopError(f"batch size {batch_size!r}: expected a positive integer")
    if mapping is not None and not isinstance(mapping, TraceMapping):
        mapping = load_mapping(mapping)
    mapping_name = None if mapping is None else mapping.path
    if piped:
        handle = _standard_input(digest)
        fmt = "delimited" if mapping is not None else None  # JSONL or CSV: told by its first line
        path = STDIN_NAME
    else:
        if mapping is not None:
            fmt, compressed = "delimited", path.lower().endswith(COMPRESSED)
        else:
            fmt, compressed = read_format(path)
        if span is not None and compressed:
            raise AutocopError(f"{path}: a span is read of an uncompressed trace "
                               "(a compressed one is read whole)")
        handle = _open_file(path, compressed, digest)
    try:
        reader = _Reader(path, handle, on_warning)
        first = None
        if fmt is None:
            first = reader.first_line("a header line or row",
                                      empty="nothing (standard input is empty)")
            fmt = "jsonl" if first.lstrip(_JSON_SPACE + b"\n")[:1] in (b"{", b"") else "delimited"
        elif mapping is not None:  # a mapped log: JSON lines when its first line is JSON's object (or list)
            first = reader.first_line("a header row or a record", empty="nothing (standard input is empty)"
                                      if piped else "an empty file")
            if first.lstrip(_JSON_SPACE)[:1] in (b"{", b"["):
                fmt = "mapped json"
        if fmt == "jsonl":
            header, convert, pending = reader.open_jsonl(first)
        elif fmt == "mapped json":
            header, convert, pending = reader.open_mapped_json(mapping, mapping_name, first)
        else:
            header, convert, pending = reader.open_delimited(mapping, mapping_name, first)
    except BaseException:
        handle.close()
        raise
    if span is not None:
        return header, SpanBatches(reader, convert, pending, span, batch_size)
    blocks = reader.file_rows(convert, pending)
    if mapping is not None:  # (a log's own mapping; autocop's CSV has none here)
        if mapping.interleaved:
            reader.last_of_episode = {}
        elif mapping.episode is not None:
            reader.recent_episodes = {}
        if mapping.next_state_follows:
            reader.gaps_warned = False
            blocks = _with_following_states(blocks, path, mapping.interleaved)
    return header, _batches(handle, blocks, batch_size)


def _with_following_states(blocks: Iterator[list[TraceRow]], path: str, interleaved: bool) -> Iterator[list[TraceRow]]:
    """The rows of a log of one state a line (its mapping names no ``next_state``; each row's
    was read as its own state): a row's next state is the state of the row after it in its
    episode (``interleaved``: the next row of its episode, wherever it is). A row its episode
    ends with (it is done, the next row is of another episode, or it is the log's last) shows
    no next state and is left out, so no row is done: such a log says where its episodes go by
    their states (the goal a state), not by how they end."""
    held: dict[int, TraceRow] = {}  # by episode, its last row read, whose next state is still to come
    transitions = 0
    for block in blocks:
        if interleaved:
            paired = []
            for row in block:
                before = held.pop(row.episode, None)
                if before is not None:
                    paired.append(_with_next_state(before, row.state))
                if not row.done:
                    held[row.episode] = row
                    if len(held) > OPEN_EPISODES:
                        del held[next(iter(held))]
        else:
            rows = [*held.values(), *block]
            paired = [_with_next_state(row, following.state)
                      for row, following in zip(rows, rows[1:]) if row.episode == following.episode and not row.done]
            held = {rows[-1].episode: rows[-1]} if rows else {}
        transitions += len(paired)
        yield paired
    if not transitions:
        raise InputError(path, "a row followed by another of its episode (the mapping names no next_state: a row's "
                         "next state is the state of the row after it)", got=UnquotedText("every row the last of its episode"))


def _with_next_state(row: TraceRow, next_state: State) -> TraceRow:
    return _new_row(TraceRow, (row.t, row.episode, row.state, row.action, row.reward, next_state, False,
                               row.source, row.event, row.ticks))


def _open_file(path: str, compressed: bool, digest: Any = None) -> Any:
    """The file, read as a trace; with ``digest`` (a pipe's: it is read once), each byte read is
    fed to it."""
    with reading(path, folder="is a folder, expected a trace file"):
        if digest is None:
            return _Decompressed(path) if compressed else open(path, "rb")
        handle = io.BufferedReader(_Piped(open(path, "rb", buffering=0), digest), BLOCK_BYTES)
        return _Decompressed(path, handle) if compressed else handle


def _standard_input(digest: Any) -> Any:
    """Standard input as the reader reads a file, decompressed when it starts as gzip does."""
    if sys.stdin is None:  # (a process started with its standard input closed)
        raise AutocopError("-: there is no standard input (it is closed): pipe a trace into it")
    if sys.stdin.isatty():
        raise AutocopError("-: standard input is a terminal: pipe a trace into it "
                           "(gunzip -c t.jsonl.gz | ...)")
    raw = _Piped(sys.stdin.buffer, digest)
    handle = io.BufferedReader(raw, BLOCK_BYTES)
    if raw.head == _GZIP_MAGIC:
        return _Decompressed(STDIN_NAME, handle, "it starts with gzip's magic bytes, 1f 8b")
    return handle


class _Piped(io.RawIOBase):
    """Standard input (or a pipe given by name) under the reader's buffer: read once, front to back, each byte fed to
    ``digest`` (when given) as it is read; ``tell`` counts the bytes read. Its first two bytes
    (``head``) are read ahead, to tell a gzip stream, and handed out first."""

    def __init__(self, source: Any, digest: Any) -> None:
        self.source, self.digest, self.offset = source, digest, 0
        self.head = source.read(2)  # (2 bytes, or fewer at the end of the input)
        if digest is not None:
            digest.update(self.head)
        self.ahead = self.head

    def readable(self) -> bool:
        return True

    def readinto(self, buffer: Any) -> int:
        if self.ahead:
            size = min(len(buffer), len(self.ahead))
            buffer[:size], self.ahead = self.ahead[:size], self.ahead[size:]
        else:
            size = self.source.readinto(buffer)
            if self.digest is not None:
                self.digest.update(memoryview(buffer)[:size])
        self.offset += size
        return size

    def tell(self) -> int:
        return self.offset


class _Decompressed:
    """A gzip-compressed trace read as the file it compresses (``read``, ``readline``, ``tell``:
    what the reader asks of a file), from its ``path`` or from an open ``stream`` (standard
    input), which ``told`` says how it was known to be gzip. A damaged or cut stream is one
    error line: the reader cannot say which line, only the file."""

    def __init__(self, path: str, stream: Any = None, told: str = "its name ends in .gz") -> None:
        import gzip  # here: a command reading plain traces does not load them
        import zlib

        self.path, self.told = path, told
        self.file = gzip.open(path if stream is None else stream, "rb")
        self.damaged = (gzip.BadGzipFile, EOFError, zlib.error)

    def read(self, size: int = -1) -> bytes:
        try:
            return self.file.read(size)
        except self.damaged as exc:
            raise self._damage(exc) from None

    def readline(self, size: int = -1) -> bytes:
        try:
            return self.file.readline(size)
        except self.damaged as exc:
            raise self._damage(exc) from None

    def _damage(self, exc: Exception) -> InputError:
        got = "a stream cut short" if isinstance(exc, EOFError) else f"damaged data ({exc})"
        expected = f"a whole gzip-compressed trace ({self.told})"
        return InputError(self.path, expected, got=UnquotedText(got))

    def tell(self) -> int:
        return self.file.tell()

    def close(self) -> None:
        self.file.close()

    def __enter__(self) -> _Decompressed:
        return self

    def __exit__(self, *exc: object) -> None:
        self.file.close()


class TraceSpan(NamedTuple):
    """A byte range of a trace file, to read it in pieces that add up to the whole file.

    The span owns the rows whose lines start at a byte offset in ``[start, end)`` (the header
    lines belong to no span), so that spans that tile the file own each row exactly once. Its
    rows are numbered and checked as in a read of the whole file: the lines before it are
    counted (a newline count, at memory speed), the states' width is taken from the file's
    first row, and ``after`` rows past its end are read as well (``SpanBatches.after``), which
    checks the boundary (the next row's tick and gap, warned here since the next span cannot
    see the row before its first) and lets a miner finish the sequences that start in the span.
    """

    start: int
    end: int
    after: int = 1


class SpanBatches:
    """The batches of the rows a span owns; once they are consumed, ``after`` holds the rows
    read past its end (at most ``span.after``, fewer at the end of the file)."""

    def __init__(self, reader: _Reader, convert: Callable[[bytes], list[TraceRow]],
                 first: Sequence[bytes], span: TraceSpan, batch_size: int) -> None:
        self.reader, self.convert, self.first, self.span, self.batch_size = reader, convert, first, span, batch_size
        self.after: list[TraceRow] = []

    def __iter__(self) -> Batches:
        reader = self.reader
        with reader.handle:
            yield from _batches(None, reader.span_rows(self.convert, self.first, self.span), self.batch_size)
            self.after = reader.rows_after(self.convert, self.span.after)
            if reader.span_at_data_start:  # the span that starts the file says when it has no row
                reader.finish()


def _batches(handle: Any, blocks: Iterator[list[TraceRow]], batch_size: int) -> Batches:
    """The rows of each block, regrouped into batches of ``batch_size`` (the last one shorter);
    ``handle`` (when given) is closed at the end."""
    with handle or contextlib.nullcontext():
        pending: list[TraceRow] = []
        for rows in blocks:
            pending += rows
            if len(pending) >= batch_size:
                full = len(pending) - len(pending) % batch_size
                for start in range(0, full, batch_size):
                    yield pending[start:start + batch_size]
                del pending[:full]
        if pending:
            yield pending


class _Reader:
    """One read of one file: the line reached, the states' width, the previous row (the checks
    cross blocks) and the CSV memo."""

    def __init__(self, path: str, handle: Any, on_warning: Callable[[str], None] | None) -> None:
        self.path = path
        self.handle = handle
        self.warn = on_warning or ignore
        self.line = 1  # the number of the next line to read
        self.rows = 0  # rows checked so far
        self.warn_rows = MAX_INT  # the rows checked beyond this many are not warned of
        self.data_start = 0  # the byte offset and line number of the first line after the header
        self.data_line = 1
        self.span_at_data_start = False
        self.state_kinds: tuple[type, ...] | None = None  # the kind of each value of a state, fixed by the first row
        self.width_line = 0  # the first row's line
        self.goal_states: Sequence[State] = ()  # the header's, checked against the first row's kinds
        self.written_out = False  # JSONL: the rows write optional fields at their defaults
        self.decode_row = _row_decoder(None)
        self.previous: TraceRow | None = None
        self.memo: dict[str | tuple[str, ...], tuple] = {}  # CSV: row tails by their text
        self.memo_bytes = 0
        self.at_end: list[Callable[[], None]] = []  # checks of the whole file, once it is read
        self.gaps_warned = True  # False for a log without next states (a row's is the next row's state)
        # an interleaved log: the last row of each unfinished episode, least recently seen first
        self.last_of_episode: dict[int, TraceRow] | None = None
        # a log's own, not said interleaved: the last row of each recent unfinished episode and its
        # line, until one comes back (None again once said)
        self.recent_episodes: dict[int, tuple[TraceRow, int]] | None = None
        self.last_line = 0  # the line of the last row checked

    # ---- the file: encoding, lines, blocks -----------------------------------------------------

    def first_line(self, what: str, empty: str = "an empty file") -> bytes:
        """Line 1, after checking that the file is UTF-8 text (a UTF-8 byte order mark is
        skipped: spreadsheets write one)."""
        first = self.handle.readline(LINE_LIMIT + 1)
        if not first:
            raise InputError(self.path, f"a trace: {what} and rows, found {empty}")
        if first.startswith((b"\xff\xfe", b"\xfe\xff")):
            raise InputError(self.path, "UTF-8 text", line=1, got="UTF-16 or UTF-32 text (it starts with a byte order mark)")
        if first.startswith(b"\xef\xbb\xbf"):
            first = first[3:]
            self.data_start = 3
            if not first:  # (what a spreadsheet saves for an empty sheet)
                raise InputError(self.path, f"a trace: {what} and rows, found an empty file (only a byte order mark)")
        elif first[0] == 0 or first[1:2] == b"\0":
            raise InputError(self.path, "UTF-8 text", line=1, got="UTF-16 or UTF-32 text (NUL bytes between the characters)")
        self.check_length(first)
        self.line = 2
        return first

    def check_length(self, line: bytes) -> None:
        if len(line) > LINE_LIMIT:
            raise self.long_line()

    def long_line(self) -> InputError:
        return InputError(self.path, f"lines of at most {LINE_LIMIT} bytes", line=self.line, got="a longer line")

    def blocks(self) -> Iterator[bytes]:
        """The rest of the file in blocks of whole lines (the last may lack its newline). The
        consumer advances ``self.line`` past each block before asking for the next."""
        carry: list[bytes] = []  # the start of a line longer than a block
        carried = 0
        while chunk := self.handle.read(BLOCK_BYTES):
            cut = chunk.rfind(b"\n") + 1
            if not cut:
                carry.append(chunk)
                carried += len(chunk)
                if carried > LINE_LIMIT:
                    raise self.long_line()
                continue
            if carry:
                yield b"".join(carry) + chunk[:cut]
                carry.clear()
            else:
                yield chunk[:cut]
            carry.append(chunk[cut:])
            carried = len(carry[0])
        if carried:
            yield b"".join(carry)

    def text(self, block: bytes) -> str:
        try:
            return block.decode("utf-8")
        except UnicodeDecodeError as exc:
            line = self.line + block.count(b"\n", 0, exc.start)
            raise InputError(self.path, "UTF-8 text", line=line, got=f"byte {block[exc.start]:#x}") from None

    def strict_json(self, raw: bytes, line: int) -> Any:
        """A line's JSON value, strictly: msgspec judges the grammar (NaN, lone surrogates,
        trailing data, number range), then ``json`` rebuilds it to refuse a repeated key."""
        try:
            msgspec.json.decode(raw)
            return json.loads(raw, object_pairs_hook=functools.partial(self._unique_keys, line))
        except msgspec.ValidationError as exc:
            raise InputError(self.path, "numbers within range", line=line, got=str(exc).split(" - at")[0]) from None
        except _DECODE_ERRORS as exc:
            raise self.json_error(raw, line, exc, last=False) from None

    def _unique_keys(self, line: int, items: list[tuple[str, Any]]) -> dict[str, Any]:
        document = dict(items)
        if len(document) != len(items):
            seen: set[str] = set()
            repeated = next(key for key, _ in items if key in seen or seen.add(key))
            raise InputError(self.path, "each key once in an object", line=line, field=_cut(repeated), got=UnquotedText("it twice"))
        return document

    def json_error(self, raw: bytes, line: int, exc: Exception, last: bool) -> InputError:
        """msgspec's complaint about a line as autocop's error line: the field, what was
        expected there, the value found (``last``: the file's last line, lacking its newline)."""
        message = str(exc)
        if isinstance(exc, RecursionError):
            return InputError(self.path, "JSON nested a few hundred levels deep at most", line=line, got=UnquotedText("deeper nesting"))
        if not isinstance(exc, msgspec.ValidationError):  # malformed JSON
            message = message.removeprefix("JSON is malformed: ")
            if "UTF-8" in message:
                return InputError(self.path, "UTF-8 text", line=line, got=_utf8_problem(raw))
            if "truncated" in message:
                expected = "a complete JSON object (the last line is truncated)" if last else "a complete JSON object on this line"
                return InputError(self.path, expected, line=line, got=_cut(raw.decode("utf-8", "replace").strip()))
            if "trailing characters" in message:
                return InputError(self.path, "one JSON object per line", line=line, got="more after the object's end")
            if "surrogate" in message:
                return InputError(self.path, "text without lone surrogates (\\ud800-\\udfff)", line=line, got=message)
            if match := re.search(r"\(byte (\d+)\)", message):  # show where: NaN, a stray comma, ...
                at = int(match.group(1))
                message = f"{message.split(' (byte')[0]} at: {raw[at:at + 20].decode('utf-8', 'replace')}"
            return InputError(self.path, "a JSON object (one trace row per line, JSON numbers only)", line=line, got=message)
        if match := re.match(r"Object missing required field `(\w+)`", message):
            return InputError(self.path, "a value (the field is missing)", line=line, field=match.group(1))
        if match := re.match(r"Object contains unknown field `(.*)`", message):
            return InputError(self.path, f"one of the row fields {', '.join(_FIELDS)}", line=line, field=_cut(match.group(1)), got="an unknown field")
        match = re.search(r" - at `\$\.(\w+)(?:\[(\d+)\])?", message)
        if match is None:  # the line is not an object
            return InputError(self.path, "a JSON object (a trace row)", line=line, got=_value_text(raw.strip()))
        field = match.group(1)
        try:
            value = getattr(_decode_raw_row(raw), field)
        except _DECODE_ERRORS:
            value = _ABSENT
        got = _value_text(bytes(value)) if value else None
        if field in ("state", "next_state") and self.state_kinds is not None:
            if "of length" in message:
                expected = f"{len(self.state_kinds)} state values, like the state on line {self.width_line}"
                return InputError(self.path, expected, line=line, field=field, got=got)
        if field in ("state", "next_state") and match.group(2) is not None and ", got `" in message:
            position = int(match.group(2))
            try:
                held = msgspec.json.decode(bytes(value))[position]
            except _DECODE_ERRORS:  # (nested too deep to decode generically)
                return InputError(self.path, EXPECTED[field], line=line, field=field, got=got)
            if self.state_kinds is not None and re.search(r", got `(bool|int|str)`", message):
                return self.kind_error(field, position, held, line)
            return self.not_a_state_value(f"{field}[{position}]", held, line)  # a number, null, a list, an object
        return InputError(self.path, EXPECTED[field], line=line, field=field, got=got)

    # ---- JSONL ---------------------------------------------------------------------------------

    def open_jsonl(
        self, first: bytes | None = None
    ) -> tuple[TraceHeader | None, Callable[[bytes], list[TraceRow]], Sequence[bytes]]:
        """The header, the function that makes a block's rows, and the lines already read that
        hold rows (the first, when it is not a header). ``first``: line 1, when it was read
        already (to tell the format of standard input)."""
        if first is None:
            first = self.first_line("a header line")
        if first.lstrip()[:1] == b"{" and b'"schema"' in first:
            document = self.strict_json(first, 1)
            if isinstance(document, dict) and "schema" in document:
                self.mark_data_start()
                header = TraceHeader.from_document(document, self.path)
                self.goal_states = header.goal_states
                return header, self._jsonl_block, ()
        self.line = 1
        return None, self._jsonl_block, (first,)

    def _jsonl_block(self, block: bytes) -> list[TraceRow]:
        lines = block.split(b"\n")
        open_end = bool(lines[-1])  # the file's last line, without its newline
        if not open_end:
            lines.pop()
        first = self.line
        self.line += len(lines)
        if self.state_kinds is None and not self._fix_kinds(lines, first):
            return self._jsonl_lines(lines, first, open_end)
        try:
            rows = list(map(_new_row, repeat(TraceRow), map(_as_tuple, map(self.decode_row, lines))))
        except _DECODE_ERRORS:
            return self._jsonl_lines(lines, first, open_end)
        if self.written_out:
            rows, written = _filled(rows)
        quotes = block.count(b'"')
        if quotes != 16 * len(rows) and not _quotes_agree(quotes, rows, written if self.written_out else _not_default(rows)):
            if self.written_out:
                return self._jsonl_lines(lines, first, open_end)
            # Rows that write optional fields at their defaults: read this block and the next
            # ones with the fields they leave out marked as such, so that the count is exact.
            self.written_out = True
            self.decode_row = _row_decoder(self.state_kinds, unset=True)
            self.line = first
            return self._jsonl_block(block)
        self.check(rows, range(first, first + len(rows)))
        return rows

    def _fix_kinds(self, lines: list[bytes], first: int) -> bool:
        """Take the states' width and kinds from the first row (False when that row is not
        readable: the line-by-line path then says why). Every row is then decoded with its
        states typed by these kinds (the first row's next_state too)."""
        for line, raw in enumerate(lines, first):
            if raw.strip(_JSON_SPACE):
                try:
                    row = self.decode_row(raw)
                except _DECODE_ERRORS:
                    return False
                self.fix_kinds(row.state, line)
                self.decode_row = _row_decoder(self.state_kinds, self.written_out)
                return True
        return False

    def _jsonl_lines(self, lines: list[bytes], first: int, open_end: bool) -> list[TraceRow]:
        """The line-by-line path: every rule applied to each line, the first bad line named."""
        rows: list[TraceRow] = []
        numbers: list[int] = []
        last = first + len(lines) - 1
        for line, raw in enumerate(lines, first):
            if not raw.strip(_JSON_SPACE):  # a blank line
                continue
            try:
                if self.state_kinds is None:  # the first row fixes the kinds its next_state must hold
                    self._fix_kinds([raw], line)
                try:
                    decoded = _row_decoder(self.state_kinds)(raw)
                except _DECODE_ERRORS as exc:
                    raise self.json_error(raw, line, exc, last=open_end and line == last) from None
                self.strict_json(raw, line)  # a repeated key
            except InputError:
                if rows:  # a fault in an earlier line (a tick going back) is reported first
                    self.check(rows, numbers)
                raise
            rows.append(_new_row(TraceRow, _as_tuple(decoded)))
            numbers.append(line)
        if rows:
            self.check(rows, numbers)
        return rows

    # ---- CSV and mapped delimited logs ---------------------------------------------------------

    def open_delimited(
        self, mapping: TraceMapping | None, mapping_name: str | None, first: bytes | None = None
    ) -> tuple[TraceHeader | None, Callable[[bytes], list[TraceRow]], Sequence[bytes]]:
        """As ``open_jsonl``, for a CSV trace or a mapped delimited log."""
        native = mapping is None
        if first is None:
            first = self.first_line("a header row")
        header = None
        names_line = first
        if native and first.startswith(b"#"):
            header = TraceHeader.from_document(self.strict_json(first[1:], 1), self.path)
            self.goal_states = header.goal_states
            names_line = self.handle.readline(LINE_LIMIT + 1)
            self.check_length(names_line)
            if not names_line.strip():
                raise InputError(self.path, "a header row naming the columns after the '#' header line", line=2)
            self.line = 3
        dialect = {"delimiter": "," if native else mapping.delimiter, "quotechar": '"', "doublequote": True, "strict": True}
        names = None
        pending: tuple[bytes, ...] = ()
        if native or mapping.header:
            text = self.text(names_line).rstrip("\r\n")
            if not text.strip():
                raise InputError(self.path, "a header row naming the columns", line=self.line - 1,
                                 got=UnquotedText("a blank line"))
            if "\r" in text:
                raise InputError(self.path, "lines ending in \\n or \\r\\n", line=self.line - 1, got="a bare \\r inside the line")
            try:
                names = [name.strip() for name in next(csv.reader([text], **dialect), [])]
            except csv.Error as exc:
                raise InputError(self.path, "a header row of column names", line=self.line - 1, got=str(exc)) from None
            if native:
                mapping = native_mapping(names, self.path, self.line - 1)
            self.mark_data_start()
        else:
            self.line = 1
            pending = (first,)
        columns = resolve(mapping, names, self.path, mapping_name or self.path)
        return header, _Delimited(self, mapping, columns, names, dialect).block, pending

    def open_mapped_json(
        self, mapping: TraceMapping, mapping_name: str | None, first: bytes
    ) -> tuple[None, Callable[[bytes], list[TraceRow]], Sequence[bytes]]:
        """As ``open_jsonl``, for a JSON-lines foreign log read through a mapping of its keys:
        no header, line 1 is a row."""
        keys = json_keys(mapping, self.path, mapping_name or self.path)
        self.line = 1
        return None, _MappedJson(self, mapping, keys).block, (first,)

    # ---- the whole file, or a span of it ---------------------------------------------------------

    def mark_data_start(self) -> None:
        """The header lines are read: the rows start here."""
        self.data_start, self.data_line = self.handle.tell(), self.line

    def file_rows(self, convert: Callable[[bytes], list[TraceRow]], first: Sequence[bytes]) -> Iterator[list[TraceRow]]:
        """The rows of every block of the file."""
        for block in chain(first, self.blocks()):
            yield _without_gc(convert, block)
        self.finish()

    def span_rows(self, convert: Callable[[bytes], list[TraceRow]], first: Sequence[bytes], span: TraceSpan) -> Iterator[list[TraceRow]]:
        """The rows of the lines that start in the span, numbered as in the whole file."""
        start = self.data_start
        if span.start > start:
            # What the file's first row fixes (the states' width, a headerless log's field
            # count) holds for every span: read it (its gaps are the first span's to warn of),
            # then forget the rows read.
            self.warn_rows = 0
            for block in chain(first, self.blocks()):
                if _without_gc(convert, block):
                    break
            self.previous, self.rows, self.warn_rows = None, 0, MAX_INT
            start = max(start, self.line_start(span.start))
            self.line = self.data_line + self.newlines(self.data_start, start)
            self.handle.seek(start)
            first = ()
        else:
            self.span_at_data_start = True
        offset = start  # of the next block
        for block in chain(first, self.blocks()):
            if offset + len(block) > span.end:  # the block holds the first line past the span
                cut = 0
                if span.end > offset:  # after the newline that ends the line holding byte end-1
                    cut = block.find(b"\n", span.end - offset - 1) + 1 or len(block)
                    yield _without_gc(convert, block[:cut])
                self.handle.seek(offset + cut)
                return
            yield _without_gc(convert, block)
            offset += len(block)

    def line_start(self, offset: int) -> int:
        """The offset of the first line that starts at ``offset`` or after (the file's size
        when none does)."""
        self.handle.seek(offset - 1)
        while piece := self.handle.read(BLOCK_BYTES):
            newline = piece.find(b"\n")
            if newline >= 0:
                return self.handle.tell() - len(piece) + newline + 1
        return self.handle.tell()

    def newlines(self, start: int, end: int) -> int:
        self.handle.seek(start)
        lines = 0
        while start < end and (piece := self.handle.read(min(1 << 20, end - start))):
            lines += piece.count(b"\n")
            start += len(piece)
        return lines

    def rows_after(self, convert: Callable[[bytes], list[TraceRow]], wanted: int) -> list[TraceRow]:
        """Up to ``wanted`` rows after a span (blank lines skipped), checked against the span's
        last row; only the first of them is warned of (a gap between it and the span's last row
        is the span's to see; the next span warns of the rest)."""
        rows: list[TraceRow] = []
        self.warn_rows = self.rows + 1
        while len(rows) < wanted:
            lines = []
            while len(lines) < wanted - len(rows) and (line := self.handle.readline(LINE_LIMIT + 1)):
                if len(line) > LINE_LIMIT:
                    self.line += len(lines)
                    raise self.long_line()
                lines.append(line)
            if not lines:
                break
            rows += _without_gc(convert, b"".join(lines))
        return rows

    # ---- shared checks -------------------------------------------------------------------------

    def fix_kinds(self, state: State, line: int) -> None:
        """The first row's state fixes the width and the kind of each value of every state of
        the file (states.py: why); the header's goal states must hold the same kinds."""
        self.state_kinds, self.width_line = kinds_of(state), line
        for k, goal in enumerate(self.goal_states):
            position = first_mismatch(self.state_kinds, goal)
            if position is not None:
                raise self.kind_error(f"goal_states[{k}]", position, goal[position], 1)

    def not_a_state_value(self, field: str, value: Any, line: int, empty: bool = False, written: str = "") -> InputError:
        """A value no state holds (a number, null, a list, or an ``empty`` CSV cell); ``written``
        says how to write it."""
        if isinstance(value, float) and value.is_integer():  # (pandas writes an integer column with a gap as floats)
            written = f"; {value!r} is a number: write {int(value)}"
        expected = f"a state value (an integer within 64 bits, a boolean or a string{written})"
        return InputError(self.path, expected, line=line, field=field, got=UnquotedText("an empty cell") if empty else kind_got(value))

    def checked_state(self, state: State, line: int, field: str) -> State:
        """``state`` of a row, as wide as the first row's and of its kinds at each position
        (the first row's fixes them)."""
        if self.state_kinds is None:
            self.fix_kinds(state, line)
        elif len(state) != len(self.state_kinds):
            expected = f"{len(self.state_kinds)} state values, like the state on line {self.width_line}"
            raise InputError(self.path, expected, line=line, field=field, got=list(state)[:10])
        position = first_mismatch(self.state_kinds, state)
        if position is not None:
            raise self.kind_error(field, position, state[position], line)
        return state

    def kind_error(self, field: str, position: int, value: Any, line: int) -> InputError:
        """A state value of another kind than the first row's at its position."""
        expected = kind_expected(self.state_kinds[position], position, f"the state on line {self.width_line}")
        return InputError(self.path, expected, line=line, field=f"{field}[{position}]", got=kind_got(value))

    def check(self, rows: list[TraceRow], lines: Sequence[int]) -> None:
        """Ticks increase; a gap within an episode (a state that is not the previous row's next
        state) is a warning. C-level over the rows; Python only at a fault."""
        # Before the first row: a row that ended its episode in the first row's state.
        previous = self.previous or TraceRow(-1, -1, (), "", 0.0, rows[0].state, True)
        if not all(map(lt, chain((previous.t,), map(_T, rows)), map(_T, rows))):
            i = next(i for i, row in enumerate(rows) if row.t <= (rows[i - 1] if i else previous).t)
            before = (rows[i - 1] if i else previous).t
            raise InputError(self.path, f"a tick index greater than the previous row's ({before})", line=lines[i], field="t", got=rows[i].t)
        if self.last_of_episode is not None:
            if self.gaps_warned:
                self.gaps_within_episodes(rows, lines)
        else:
            gaps = map(ne, map(_STATE, rows), chain((previous.next_state,), map(_NEXT_STATE, rows))) if self.gaps_warned else ()
            for i in compress(count(), gaps):
                row, before = rows[i], rows[i - 1] if i else previous
                if row.episode == before.episode and not before.done and self.rows + i < self.warn_rows:
                    self.warn_gap(row, before, lines[i])
            if self.recent_episodes is not None:
                self.episodes_back(rows, lines)
        self.previous, self.last_line = rows[-1], lines[-1]
        self.rows += len(rows)

    def warn_gap(self, row: TraceRow, before: TraceRow, line: int) -> None:
        self.warn(f"{self.path}:{line}: gap in the trace: state {state_text(row.state)} is not the "
                  f"previous row's next_state {state_text(before.next_state)}")

    def gaps_within_episodes(self, rows: list[TraceRow], lines: Sequence[int]) -> None:
        """The gaps of an interleaved log: each row against the last row of its own episode."""
        last = self.last_of_episode
        for i, row in enumerate(rows):
            before = last.pop(row.episode, None)
            if before is not None and row.state != before.next_state and self.rows + i < self.warn_rows:
                self.warn_gap(row, before, lines[i])
            if not row.done:
                last[row.episode] = row
                if len(last) > OPEN_EPISODES:
                    del last[next(iter(last))]

    def episodes_back(self, rows: list[TraceRow], lines: Sequence[int]) -> None:
        """Said once: a row whose episode comes back after another episode's rows, where its
        own last row (not done) left off: in the state that row went to (a log of one state a
        line: anywhere). Such a log's episodes are interleaved (the agents of a fleet logging
        to one file), and read as one stream each change of episode ends what was in progress.
        An episode number a log uses again (runs put one after another) starts elsewhere."""
        recent, previous = self.recent_episodes, self.previous
        episodes = list(map(_EPISODE, rows))
        for i in compress(count(), map(ne, episodes, chain((None if previous is None else previous.episode,), episodes))):
            left, left_line = (rows[i - 1], lines[i - 1]) if i else (previous, self.last_line)
            if left is not None and not left.done:
                recent.pop(left.episode, None)
                recent[left.episode] = (left, left_line)
                if len(recent) > _RECENT_EPISODES:
                    del recent[next(iter(recent))]
            before = recent.get(episodes[i])
            if before is not None and (not self.gaps_warned or rows[i].state == before[0].next_state):
                self.warn(f"{self.path}:{lines[i]}: the episode of this row comes back after rows of another (its "
                          f"last row before is line {before[1]}): the log's episodes are interleaved? Give "
                          "'interleaved: true' in the mapping to read each episode's rows apart, wherever they are")
                self.recent_episodes = None
                return

    def finish(self) -> None:
        if self.previous is None:
            holds = "only a header" if self.data_line > 1 else "only blank lines"
            raise InputError(self.path, f"at least one trace row, found none (the file holds {holds})")
        for check in self.at_end:
            check()


def _character_fault(text: str) -> tuple[int, str, str] | None:
    """The first character a delimited log's lines may not hold: a bare \\r or a NUL, as (its
    offset, what was expected, what was found); None when there is neither."""
    faults = []
    if "\r" in text and text.count("\r") != text.count("\r\n"):
        faults.append((re.search(r"\r(?!\n)", text).start(), "lines ending in \\n or \\r\\n",
                       "a bare \\r inside the line"))
    if "\0" in text:
        faults.append((text.index("\0"), "text without NUL characters", "a NUL"))
    return min(faults, default=None)


# A quote that opens a field which does not close on its line: the same words whether the
# field closes on a later line or never (a read sees only its block of lines: whether the quote
# closes depends on where the block ends, which a span of the file moves).
OPEN_QUOTE = "a quoted field that does not end on its line (a stray '\"'?)"


class _Delimited:
    """The rows of a CSV trace or a mapped delimited log, block by block.

    Fast path: when ``t`` and ``episode`` are the leading columns (autocop's CSV), or the log
    has neither, a line is split once past them and the rest of its text is the memo key, so
    the csv module parses only the lines whose rest is new. A block where most rests are new
    (a log with a column that never repeats, like a timestamp) is read through the csv module,
    memoised by the cells the mapping uses."""

    def __init__(self, reader: _Reader, mapping: TraceMapping, columns: dict[str, Any],
                 names: list[str] | None, dialect: dict[str, Any]) -> None:
        self.reader = reader
        self.path = reader.path
        self.mapping = mapping
        self.columns = columns
        self.dialect = dialect
        self.fields = None if names is None else len(names)  # fields of a record
        self.highest = max(i for v in columns.values() if v is not None for i in (v if isinstance(v, list) else [v]))
        tail = [*columns["state"], columns["action"], *columns["next_state"]]
        tail += [columns[k] for k in ("reward", "done", "source", "event", "ticks") if columns[k] is not None]
        self.tail_key = itemgetter(*tail)  # at least three columns: always a tuple
        leading = [columns[k] for k in ("t", "episode") if columns[k] is not None]
        self.lead = len(leading) if leading == list(range(len(leading))) else None
        self.split = methodcaller("split", dialect["delimiter"], self.lead)
        self.episodes = _EpisodeNumbers()

    def block(self, block: bytes) -> list[TraceRow]:
        reader = self.reader
        try:
            text = block.decode("utf-8")
        except UnicodeDecodeError as exc:
            # The lines before the bad byte's are read first: a fault of theirs comes first (as
            # in a span of the file that ends before it).
            before = block[:block.rfind(b"\n", 0, exc.start) + 1]
            if before:
                self.block(before)
            reader.text(block[len(before):])  # raises, naming the bad byte's line
            raise
        fault = _character_fault(text)
        if fault is None:
            return self.text_block(text)
        at, expected, got = fault
        before = text[:text.rfind("\n", 0, at) + 1]
        if before:  # the lines before the fault's are read first: a fault of theirs comes first
            self.text_block(before)
        raise InputError(self.path, expected, line=reader.line, got=got)

    def text_block(self, text: str) -> list[TraceRow]:
        """The rows of a block's lines, once they hold neither a bare \\r nor a NUL."""
        reader = self.reader
        first = reader.line
        lines = text.split("\n")
        if not lines[-1]:
            lines.pop()
        reader.line += len(lines)
        rows = self.rows_by_line(lines, first) if self.lead is not None else self.rows_by_cells(lines, first)
        if rows is None:
            return self.lines(lines, first)
        reader.check(rows, range(first, first + len(rows)))
        return rows

    def rows_by_line(self, lines: list[str], first: int) -> list[TraceRow] | None:
        """The fast path (None when it does not apply to this block)."""
        lead, memo = self.lead, self.reader.memo
        if lead:
            parts = list(map(self.split, lines))
            try:
                rests = list(map(itemgetter(lead), parts))
            except IndexError:  # a short line: the csv module says what is wrong
                return None
        else:
            rests = lines
        try:
            tails = list(map(memo.__getitem__, rests))
        except KeyError:
            new = [i for i, rest in enumerate(rests) if rest not in memo]
            if 2 * len(new) > len(lines):  # mostly new rests: the csv module reads the block
                rows = self.rows_by_cells(lines, first)
                if rows is not None:
                    for i in new:
                        self.remember(rests[i], rows[i][2:])
                return rows
            for i in new:
                cells = self.record(lines[i], first + i)
                if cells is None:
                    return None
                self.remember(rests[i], self.tail(self.tail_key(cells), first + i))
            tails = list(map(memo.__getitem__, rests))
        t, episode = self.counts(parts if lead else lines, "t"), self.counts(parts if lead else lines, "episode")
        if t is None or episode is None:
            return None
        return list(map(_new_row, repeat(TraceRow), map(add, zip(t, episode), tails)))

    def rows_by_cells(self, lines: list[str], first: int) -> list[TraceRow] | None:
        """Every line through the csv module, one row a line (None at the first doubt: the
        line-by-line path judges the block)."""
        try:
            records = list(csv.reader(lines, **self.dialect))
        except csv.Error:
            return None
        if self.fields is None:
            self.fix_fields(records, first)
        if len(records) != len(lines) or set(map(len, records)) != {self.fields}:
            return None
        t, episode = self.counts(records, "t"), self.counts(records, "episode")
        if t is None or episode is None:
            return None
        keys = list(map(self.tail_key, records))
        try:
            tails = list(map(self.reader.memo.__getitem__, keys))
        except KeyError:
            tails = [self.memo_tail(key, line) for line, key in enumerate(keys, first)]
        return list(map(_new_row, repeat(TraceRow), map(add, zip(t, episode), tails)))

    def record(self, line: str, number: int) -> list[str] | None:
        """One line's cells, when it is one well-formed record (None: let the slow path judge)."""
        try:
            records = list(csv.reader([line], **self.dialect))
        except csv.Error:
            return None
        if self.fields is None:
            self.fix_fields(records, number)
        if len(records) != 1 or len(records[0]) != self.fields:
            return None
        return records[0]

    def fix_fields(self, records: list[list[str]], line: int) -> None:
        """A log without a header row: records have as many fields as the first."""
        self.fields = next((len(record) for record in records if record), None)
        if self.fields is not None and self.fields <= self.highest:
            raise InputError(self.path, f"at least {self.highest + 1} fields (the columns the mapping names)", line=line, got=f"{self.fields} fields")

    def counts(self, records: list[list[str]], field: str) -> Sequence[int] | None:
        """The ``t`` or ``episode`` column as integers when every cell is plain digits within
        range (None otherwise: the line-by-line path judges each); without the column, the
        row's index in the file for ``t`` and 0 for ``episode``."""
        index = self.columns[field]
        if index is None:
            start = self.reader.rows
            return range(start, start + len(records)) if field == "t" else repeat(0)
        cells = list(map(itemgetter(index), records))
        joined = "".join(cells)
        if not (joined.isascii() and joined.isdigit()):  # no sign, space, "_" or other digits
            if field == "episode" and self.mapping.foreign and '"' not in joined:  # (a quote: the csv module's)
                numbers = list(map(self.episodes.__getitem__, cells))
                return None if None in numbers else numbers
            return None
        try:
            values = list(map(int, cells))
        except ValueError:  # an empty cell, or more digits than int() converts
            return None
        return values if max(values) <= MAX_INT else None

    def lines(self, lines: list[str], first: int) -> list[TraceRow]:
        """The line-by-line path: every rule applied to each record, the first bad line named."""
        records = csv.reader(lines, **self.dialect)
        rows: list[TraceRow] = []
        numbers: list[int] = []
        while True:
            start = first + records.line_num
            try:
                cells = next(records, None)
            except csv.Error as exc:
                if rows:  # a fault in an earlier line (a tick going back) is reported first
                    self.reader.check(rows, numbers)
                raise self.csv_error(exc, start) from None
            if cells is None:
                break
            if first + records.line_num - 1 != start:
                raise InputError(self.path, "each row on one line", line=start, got=OPEN_QUOTE)
            if not cells:  # a blank line
                continue
            if self.fields is None:
                self.fix_fields([cells], start)
            if len(cells) != self.fields:
                raise InputError(self.path, f"{self.fields} fields", line=start, got=f"{len(cells)} fields")
            t = self.reader.rows + len(rows) if self.columns["t"] is None else self.count(cells, "t", start)
            episode = 0 if self.columns["episode"] is None else self.count(cells, "episode", start)
            rows.append(_new_row(TraceRow, (t, episode, *self.memo_tail(self.tail_key(cells), start))))
            numbers.append(start)
        if rows:  # blank lines left out: the block's own check would misnumber the rows
            self.reader.check(rows, numbers)
        return rows

    def csv_error(self, exc: csv.Error, line: int) -> InputError:
        message = str(exc)
        if "field larger than field limit" in message:
            return InputError(self.path, f"fields of at most {csv.field_size_limit()} characters", line=line, got="a longer field")
        if "unexpected end of data" in message:
            return InputError(self.path, "each row on one line", line=line, got=OPEN_QUOTE)
        return InputError(self.path, "a delimited row (strict CSV quoting)", line=line, got=message)

    def count(self, cells: list[str], field: str, line: int) -> int:
        cell = cells[self.columns[field]]
        if field == "episode" and self.mapping.foreign:
            number = self.episodes[cell]
            if number is None:
                raise InputError(self.path, EXPECTED["named episode"], line=line, field=field, got=_cut(cell))
            return number
        value = _typed_cell(cell, self.path, line, field)
        if isinstance(value, bool) or not isinstance(value, int) or value < 0:
            logged = field == "t" and self.mapping.foreign and not isinstance(value, int)  # (a timestamp, most likely)
            raise InputError(self.path, EXPECTED["logged t" if logged else field], line=line, field=field, got=_cut(cell))
        return value

    def memo_tail(self, key: tuple[str, ...], line: int) -> tuple:
        tail = self.reader.memo.get(key)
        if tail is None:
            tail = self.tail(key, line)
            self.remember(key, tail)
        return tail

    def remember(self, key: str | tuple[str, ...], tail: tuple) -> None:
        """Memoise a tail by its text (the rest of a line, or the cells the mapping uses)."""
        reader = self.reader
        reader.memo_bytes += (len(key) if isinstance(key, str) else sum(map(len, key))) + _MEMO_ENTRY_BYTES
        if reader.memo_bytes > MEMO_BYTES:
            reader.memo.clear()
            reader.memo_bytes = 0
        reader.memo[key] = tail

    def tail(self, key: tuple[str, ...], line: int) -> tuple:
        """A row after ``t`` and ``episode``, from the cells that make it."""
        mapping, path = self.mapping, self.path
        width = len(self.columns["state"])
        rest = dict(zip((k for k in ("reward", "done", "source", "event", "ticks") if self.columns[k] is not None), key[2 * width + 1:]))
        action = key[width].strip()
        action = mapping.actions.get(action, action)
        if not action:
            raise InputError(path, EXPECTED["action"], line=line, field="action", got="")
        reward = mapping.reward_constant
        if "reward" in rest:
            reward = _typed_cell(rest["reward"], path, line, "reward")
            if isinstance(reward, (bool, str)):
                raise InputError(path, EXPECTED["reward"], line=line, field="reward", got=_cut(rest["reward"]))
            reward = float(reward)
        done = False
        if "done" in rest:
            done = _typed_cell(rest["done"], path, line, "done")
            if done in (0, 1) and not isinstance(done, float):
                done = bool(done)
            if not isinstance(done, bool):
                raise InputError(path, "true or false (or 1 or 0)", line=line, field="done", got=_cut(rest["done"]))
        ticks = 1
        if rest.get("ticks", "").strip():
            ticks = _typed_cell(rest["ticks"], path, line, "ticks")
            if isinstance(ticks, bool) or not isinstance(ticks, int) or ticks < 1:
                raise InputError(path, EXPECTED["ticks"], line=line, field="ticks", got=_cut(rest["ticks"]))
        source = rest.get("source", "").strip() or DEFAULT_SOURCE
        event = rest.get("event", "").strip() or None
        state = self.state(key[:width], line, "state")
        next_state = self.state(key[width + 1:2 * width + 1], line, "next_state")
        return (state, action, reward, next_state, done, source, event, ticks)

    def state(self, cells: tuple[str, ...], line: int, field: str) -> State:
        """The state its cells hold: the JSON list of autocop's CSV (or of a foreign log's one
        state column whose cell is a list: ``"[60, 0, 4]"``), else each cell a value."""
        mapping = self.mapping
        if mapping.json_states or (mapping.foreign and len(cells) == 1 and cells[0].lstrip().startswith("[")):
            try:
                state = _decode_state(cells[0].strip())
            except _DECODE_ERRORS:
                hint = ""
                if _PYTHON_LIST.search(cells[0]):  # pandas' to_csv of a column of lists writes str(list)
                    hint = " (this is a Python list: JSON writes true, false, null and \"text\"; write each state with json.dumps)"
                raise InputError(self.path, f"a JSON list of state values: {_STATE_VALUES}{hint}", line=line, field=field,
                                 got=_cut(cells[0])) from None
        else:
            state = tuple(_typed_cell(cell, self.path, line, field) for cell in cells)
            for position, (cell, value) in enumerate(zip(cells, state)):
                if not cell.strip() or isinstance(value, float):
                    raise self.reader.not_a_state_value(f"{field}[{position}]", value, line, empty=not cell.strip())
        # (a state is converted once per distinct text of its row's tail: this costs nothing per row)
        return self.reader.checked_state(state, line, field)


class _MappedJson:
    """The rows of a JSON-lines foreign log, block by block, through the keys the mapping names
    (``mapping.json_keys``). Each line is one object, read as strictly as a line of a JSONL
    trace (``_Reader.strict_json``: no repeated key, no NaN); each field must hold what a trace
    row's field holds (JSON's types, not a CSV cell's guess), but for an action logged as an
    integer (renamed by ``actions``, or named by its digits) and ``done`` logged as 1 or 0. A
    state is the values of its keys, or the list one key holds. ``reward``, ``done``, ``source``,
    ``event`` and ``ticks`` missing from an object, or null, take their defaults (0, false, ...;
    but some object must hold the reward and done keys: ``check_keys_met``). An episode may be a
    name (``episode_number``). A key with dots names a
    nested value (``obs.speed``: ``speed`` in the object under ``obs``; ``obs.0``: the first
    item of a list) where the object has no key of that name."""

    def __init__(self, reader: _Reader, mapping: TraceMapping, keys: dict[str, Any]) -> None:
        self.reader = reader
        self.path = reader.path
        self.mapping = mapping
        self.keys = keys
        # the keys of what ``transition`` converts, whose values key its memo
        self.memo_keys = [*keys["state"], keys["action"], *keys["next_state"],
                          *(keys[field] for field in ("done", "source", "event", "ticks") if keys[field] is not None)]
        self.memo: dict[tuple, tuple[State, str, tuple]] = {}
        self.episodes = _EpisodeNumbers()
        # whether an object held the mapping's reward, done key (a log may write them only where they are)
        self.reward_met = self.done_met = False
        if keys["reward"] is not None or keys["done"] is not None:
            reader.at_end.append(self.check_keys_met)
        named = [*keys["state"], *keys["next_state"], *(keys[f] for f in keys if f not in ("state", "next_state"))]
        self.paths = {key: key.split(".") for key in dict.fromkeys(named) if key is not None and "." in key}

    def block(self, block: bytes) -> list[TraceRow]:
        reader = self.reader
        lines = block.split(b"\n")
        if not lines[-1]:
            lines.pop()
        first = reader.line
        reader.line += len(lines)
        rows: list[TraceRow] = []
        numbers: list[int] = []
        for line, raw in enumerate(lines, first):
            if not raw.strip(_JSON_SPACE):  # a blank line
                continue
            try:
                rows.append(self.row(self.document(raw, line), line, reader.rows + len(rows)))
            except InputError:
                if rows:  # a fault in an earlier line (a tick going back) is reported first
                    reader.check(rows, numbers)
                raise
            numbers.append(line)
        if rows:
            reader.check(rows, numbers)
        return rows

    def document(self, raw: bytes, line: int) -> Any:
        """A line's JSON value, as strictly as ``_Reader.strict_json`` reads it, which rebuilds it
        in Python: that is done only for a line msgspec refuses, or whose quotes are not exactly
        those of its keys and strings (a repeated key adds two; an escape may hide one)."""
        try:
            document = _decode_json(raw)
        except _DECODE_ERRORS:
            return self.reader.strict_json(raw, line)  # (which says what is wrong)
        try:
            if b"\\" in raw or type(document) not in (dict, list) or raw.count(b'"') != 2 * _keys_and_strings(document):
                return self.reader.strict_json(raw, line)
        except RecursionError:  # (a value nested deeper than Python's stack: strict_json names it)
            return self.reader.strict_json(raw, line)
        return document

    def row(self, document: Any, line: int, index: int) -> TraceRow:
        """One object's row (``index``: the row's place in the log, its tick without ``t``). What
        follows the tick and the episode but the reward is converted once per distinct set of
        values, each of its type (``True``, ``1`` and ``1.0`` are equal keys, not the same value),
        and memoised: a log repeats its transitions."""
        if not isinstance(document, dict):
            raise InputError(self.path, "a JSON object on each line (one record of the log)", line=line,
                             got=kind_got(document))
        if self.paths:
            document = self.nested(document)
        keys = self.keys
        t = index if keys["t"] is None else self.count(document, "t", 0, line)
        episode = 0 if keys["episode"] is None else self.episode(document, line)
        reward = self.mapping.reward_constant
        if keys["reward"] is not None:
            reward = document.get(keys["reward"])
            if reward is None:  # (missing or null: none on this row)
                reward = 0.0
            else:
                self.reward_met = True
                if type(reward) not in (int, float) or (type(reward) is int and abs(reward) > MAX_INT):
                    raise InputError(self.path, EXPECTED["reward"], line=line, field="reward", got=kind_got(reward))
                reward = float(reward)
        values = tuple(map(document.get, self.memo_keys))
        key = (values, tuple(map(type, values)))
        try:
            state, action, after = self.memo[key]
        except KeyError:
            state, action, after = converted = self.transition(document, line)
            if len(self.memo) >= _JSON_MEMO_ENTRIES:
                self.memo.clear()
            self.memo[key] = converted
        except TypeError:  # a list among the values (a state as one list), which no key holds
            state, action, after = self.transition(document, line)
        return _new_row(TraceRow, (t, episode, state, action, reward, *after))

    def transition(self, document: dict[str, Any], line: int) -> tuple[State, str, tuple]:
        """The state, the action, and the fields after the reward, of one object."""
        keys = self.keys
        state = self.state(document, "state", line)
        action = self.value(document, "action", keys["action"], line)
        if type(action) is int:  # an action logged by its number
            action = str(action)
        if not isinstance(action, str) or not action:
            raise InputError(self.path, EXPECTED["action"], line=line, field="action", got=kind_got(action))
        action = self.mapping.actions.get(action, action)
        next_state = self.state(document, "next_state", line)
        done = self.optional(document, "done", None)
        if done is None:  # (missing or null: not done)
            done = False
        else:
            self.done_met = True
            if type(done) is int and done in (0, 1):
                done = bool(done)
            if type(done) is not bool:
                raise InputError(self.path, "true or false (or 1 or 0)", line=line, field="done", got=kind_got(done))
        source = self.optional(document, "source", DEFAULT_SOURCE)
        if type(source) is not str or not source:
            raise InputError(self.path, EXPECTED["source"], line=line, field="source", got=kind_got(source))
        event = self.optional(document, "event", None)
        if event is not None and (type(event) is not str or not event):
            raise InputError(self.path, EXPECTED["event"], line=line, field="event", got=kind_got(event))
        ticks = 1 if self.optional(document, "ticks", None) is None else self.count(document, "ticks", 1, line)
        return state, action, (next_state, done, source, event, ticks)

    def check_keys_met(self) -> None:
        """At the end of the log: an object without the reward key has no reward, one without
        the done key is not done, but a log none of whose objects has one is a mapping naming
        the wrong key."""
        for field, met, where, otherwise in (
            ("reward", self.reward_met, "a reward is given", "give reward: 0 if the log has no rewards"),
            ("done", self.done_met, "an episode ends", "leave done out of the mapping if no episode of the log ends"),
        ):
            if self.keys[field] is not None and not met:
                raise InputError(self.path, f"an object with the key {json.dumps(_cut(self.keys[field]))} at least where "
                                 f"{where} (the mapping's {field}; {otherwise})", field=field,
                                 got=UnquotedText("none in the whole log"))

    def nested(self, document: dict[str, Any]) -> dict[str, Any]:
        """``document`` with the nested values the mapping's dotted keys name, under those keys
        (a key of that name the object has itself is its own; a path that leads nowhere, none)."""
        found = {}
        for key, path in self.paths.items():
            if key in document:
                continue
            value = document
            for step in path:
                if type(value) is dict and step in value:
                    value = value[step]
                elif type(value) is list and step.isdigit() and int(step) < len(value):
                    value = value[int(step)]
                else:
                    break
            else:
                found[key] = value
        return {**document, **found} if found else document

    def value(self, document: dict[str, Any], field: str, key: str, line: int) -> Any:
        try:
            return document[key]
        except KeyError:
            raise InputError(self.path, f"an object with the key {json.dumps(_cut(key))} (the mapping's {field})",
                             line=line, field=field, got=UnquotedText("none")) from None

    def optional(self, document: dict[str, Any], field: str, default: Any) -> Any:
        """An optional field's value: its default when the mapping names no key for it, or the
        object lacks the key, or holds null there."""
        key = self.keys[field]
        value = None if key is None else document.get(key)
        return default if value is None else value

    def count(self, document: dict[str, Any], field: str, low: int, line: int) -> int:
        value = self.value(document, field, self.keys[field], line)
        if type(value) is not int or not low <= value <= MAX_INT:
            logged = field == "t" and type(value) in (float, str)  # (a timestamp, most likely)
            raise InputError(self.path, EXPECTED["logged t" if logged else field], line=line, field=field,
                             got=kind_got(value))
        return value

    def episode(self, document: dict[str, Any], line: int) -> int:
        """The row's episode: a number, or a name (a string) standing for one."""
        value = self.value(document, "episode", self.keys["episode"], line)
        if type(value) is int and 0 <= value <= MAX_INT:
            return value
        number = self.episodes[value] if type(value) is str else None
        if number is None:
            raise InputError(self.path, EXPECTED["named episode"], line=line, field="episode", got=kind_got(value))
        return number

    def state(self, document: dict[str, Any], field: str, line: int) -> State:
        try:
            state = tuple(map(document.__getitem__, self.keys[field]))
        except KeyError:  # (the first key missing, named)
            state = tuple(self.value(document, field, key, line) for key in self.keys[field])
        if len(state) == 1 and type(state[0]) is list:  # one key holding the whole state
            state = tuple(state[0])
        reader = self.reader
        if tuple(map(type, state)) == reader.state_kinds and not any(map(_beyond_64_bits, state)):
            return state  # (the usual row: as wide as the first and of its kinds)
        if not state:
            raise InputError(self.path, EXPECTED[field], line=line, field=field, got=UnquotedText("an empty list"))
        for position, value in enumerate(state):
            if not (type(value) in (bool, str) or (type(value) is int and not _beyond_64_bits(value))):
                written = ""
                if type(value) is dict and len(self.keys[field]) == len(state):  # (a logger's object: name its values)
                    named = ", ".join(f"{self.keys[field][position]}.{key}" for key in list(value)[:3])
                    written = f"; name an object's values by dotted keys, {field}: [{_cut(named, 120)}]"
                raise reader.not_a_state_value(f"{field}[{position}]", value, line, written=written)
        return reader.checked_state(state, line, field)


def _beyond_64_bits(value: Any) -> bool:
    """An integer (a boolean is one) that a trace's 64 bits cannot hold; any other value: False."""
    return type(value) is int and not -MAX_INT - 1 <= value <= MAX_INT


_decode_json = msgspec.json.decode
_JSON_MEMO_ENTRIES = MEMO_BYTES // _MEMO_ENTRY_BYTES  # a JSON-lines log's converted transitions, at most


def _keys_and_strings(value: Any) -> int:
    """The keys and strings a JSON value holds at every depth (each is written between two
    quotes); ``value`` is a dict or a list."""
    items = value.values() if type(value) is dict else value
    kinds = list(map(type, items))
    found = kinds.count(str) + (len(value) if type(value) is dict else 0)
    if dict in kinds or list in kinds:
        found += sum(_keys_and_strings(item) for item in items if type(item) in (dict, list))
    return found


_PYTHON_LIST = re.compile(r"\b(True|False|None)\b|'")
_INT = re.compile(r"-?[0-9]+\Z")
_FLOAT = re.compile(r"-?([0-9]+\.[0-9]*|\.[0-9]+|[0-9]+)([eE][-+]?[0-9]+)?\Z")


def typed_value(cell: str) -> Any:
    """A cell as a value: an integer, a number, true/false, else the (stripped) string.
    ``ValueError`` (saying what was expected) for an integer beyond 64 bits or a number beyond
    a float's range."""
    text = cell.strip()
    if _INT.match(text):
        if len(text) > 20 or not -MAX_INT - 1 <= (value := int(text)) <= MAX_INT:
            raise ValueError("an integer within 64 bits (-2**63 to 2**63-1)")
        return value
    if _FLOAT.match(text):
        value = float(text)
        if value - value != 0:
            raise ValueError("a number within the range of a float")
        return value
    lowered = text.lower()
    if lowered in ("true", "false"):
        return lowered == "true"
    return text


def episode_number(cell: str) -> int | None:
    """What a log's episode cell (or JSON string) stands for: the number its digits write, or,
    for a name (a run id, a session), the first 63 bits of the name's BLAKE2b digest; None for
    an empty cell or digits beyond 64 bits. Spaces around it are ignored. Only whether rows share
    an episode matters (mining, the checks across rows), so a name needs no counter kept across
    the log, and the same name is the same number in every part of it and every run; two names
    share a number with odds of 2**-63."""
    text = cell.strip()
    if text.isascii() and text.isdigit():
        return int(text) if len(text) <= 19 and int(text) <= MAX_INT else None
    if not text:
        return None
    return int.from_bytes(hashlib.blake2b(text.encode(), digest_size=8).digest(), "big") >> 1


class _EpisodeNumbers(dict):
    """The episode cells (or JSON strings) a log's reader has met, each with ``episode_number``
    of it; emptied past ``_EPISODE_CELLS`` (a log may name a new episode every few rows), and
    holding none longer than ``_EPISODE_CELL_CHARS`` (its memory stays small whatever the log)."""

    def __missing__(self, cell: str) -> int | None:
        number = episode_number(cell)
        if len(cell) <= _EPISODE_CELL_CHARS:
            if len(self) >= _EPISODE_CELLS:
                self.clear()
            self[cell] = number
        return number


def _typed_cell(cell: str, path: str, line: int, field: str) -> Any:
    try:
        return typed_value(cell)
    except ValueError as exc:
        raise InputError(path, str(exc), line=line, field=field, got=_cut(cell)) from None


def _without_gc(convert: Callable[[bytes], list[TraceRow]], block: bytes) -> list[TraceRow]:
    """``convert(block)`` with the cyclic garbage collector paused: a block makes tens of
    thousands of tuples, none of which can be part of a cycle, and collections triggered while
    they are made cost a third of the reading time. Paused only inside this call (nothing else
    runs meanwhile); the collector resumes even if the block is refused."""
    if not gc.isenabled():
        return convert(block)
    gc.disable()
    try:
        return convert(block)
    finally:
        gc.enable()


def _quotes_agree(quotes: int, rows: list[TraceRow], written: list[int]) -> bool:
    """Whether ``quotes`` is exactly the count of the rows' keys and strings: per row 7 keys and
    an action name, then each optional field ``written`` out (a key; a source also its name, an
    event its name unless null), then the strings in the states."""
    n = len(rows)
    events = n - list(map(_EVENT, rows)).count(None)
    expected = 2 * (8 * n + 2 * written[0] + written[1] + written[2] + events)
    if quotes == expected:  # (strings in the states would only add quotes)
        return True
    return quotes == expected + 2 * (_strings_in(map(_STATE, rows)) + _strings_in(map(_NEXT_STATE, rows)))


def _not_default(rows: list[TraceRow]) -> list[int]:
    """How many rows hold each optional field at another value than its default (a field at
    its default is taken as left out, unless the quote count disagrees)."""
    n = len(rows)
    return [n - list(map(_SOURCE, rows)).count(DEFAULT_SOURCE), n - list(map(_EVENT, rows)).count(None),
            n - list(map(_TICKS, rows)).count(1)]


def _filled(rows: list[TraceRow]) -> tuple[list[TraceRow], list[int]]:
    """Rows decoded with UNSET for the optional fields they leave out: the rows with the
    defaults in place, and how many rows write each optional field."""
    n = len(rows)
    absent = [list(map(getter, rows)).count(msgspec.UNSET) for getter in (_SOURCE, _EVENT, _TICKS)]
    if any(absent):
        defaults = (DEFAULT_SOURCE, None, 1)
        rows = [
            _new_row(TraceRow, (*row[:7], *(d if v is msgspec.UNSET else v for v, d in zip(row[7:], defaults))))
            if msgspec.UNSET in row[7:] else row
            for row in rows
        ]
    return rows, [n - a for a in absent]


def _strings_in(states: Iterator[State]) -> int:
    return sum(1 for state in states for value in state if value.__class__ is str)


def _cut(text: str, limit: int = _GOT_LIMIT) -> str:
    return text if len(text) <= limit else text[: limit - 3] + "..."


def _value_text(raw: bytes) -> Any:
    """A bad value as an error shows it: the value when its text is short, else the text cut
    (never the whole of a huge value)."""
    if len(raw) <= _GOT_LIMIT:
        try:
            return msgspec.json.decode(raw)
        except _DECODE_ERRORS:
            pass
    return _cut(raw[: _GOT_LIMIT * 4].decode("utf-8", "replace"))


def _utf8_problem(raw: bytes) -> str:
    try:
        raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        return f"byte {raw[exc.start]:#x}"
    return "invalid UTF-8"
