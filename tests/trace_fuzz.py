"""A seeded fuzzer of the trace readers (JSONL, CSV, mapped foreign logs) and of mapping files.

Each case is a small valid trace, rewritten in another valid layout or broken on purpose (a
repeated key, two rows on a line, a stray quote, NaN, a 5000-digit integer, ...) or at random
bytes, then read with ``read_trace``. A case passes when the outcome is one of the three a user
can rely on:

* the input is valid: the rows read are exactly the rows it holds;
* the input is invalid: one ``AutocopError`` whose message is one line starting with the file's
  name (and ``:LINE:`` where the fault is on a line);
* never anything else: no other exception, no rows from an invalid input.

For JSONL, validity and the line at fault come from ``reference_jsonl``: an independent, slow
statement of the rules on top of Python's ``json`` module, so random byte mutations are judged
too. For CSV and mapped logs, the cases are built with a known outcome, and random byte
mutations are only checked for the third rule. Each trace is also read gzip-compressed, from
standard input (plain and gzip-compressed) and in spans (``run_case``).
``tests/test_trace_fuzz.py`` runs a few hundred cases;
``benchmarks/fuzz_traces.py`` runs thousands, with limits on time and memory.
"""

from __future__ import annotations

import json
import math
import random
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from autocop_cli.errors import AutocopError
from autocop_cli.traces import TraceRow, read_trace
from autocop_cli.traces.reader import TraceSpan, episode_number

FIELDS = ("t", "episode", "state", "action", "reward", "next_state", "done", "source", "event", "ticks")
DEFAULTS = {"source": "atomic", "event": None, "ticks": 1}
MAX_INT = 2**63 - 1


@dataclass
class Case:
    name: str  # the kind of mutation, for the report
    path: Path
    expect: str  # "rows": exactly ``rows``; "error": refused (at ``line`` when given); "any"
    rows: list[TraceRow] | None = None
    line: int | None = None
    mapping: Path | None = None


@dataclass
class Outcome:
    case: Case
    ok: bool
    detail: str  # why it failed; else the error line, or how many rows were read
    rows: list[TraceRow] | None = None  # the rows read, when the file was


# ---- valid traces --------------------------------------------------------------------------------


def random_rows(rng: random.Random) -> list[dict[str, Any]]:
    """A short valid trace: states of one width (ints, booleans, strings), a few episodes,
    optional fields on some rows."""
    width = rng.randint(1, 4)
    kinds = [rng.choice((int, int, bool, str)) for _ in range(width)]

    def state() -> list[Any]:
        return [
            rng.randint(-3, 60) if kind is int else rng.random() < 0.5 if kind is bool else rng.choice("abc") + "x"
            for kind in kinds
        ]

    rows, t, episode, current = [], rng.randint(0, 5), 0, state()
    for _ in range(rng.randint(1, 25)):
        nxt = state() if rng.random() < 0.7 else current
        row = {"t": t, "episode": episode, "state": current, "action": rng.choice(("a", "go_left", "Context_1", "é")),
               "reward": rng.choice((0.0, 1.5, -6.0, 1e-7, 3.0)), "next_state": nxt, "done": rng.random() < 0.1}
        if rng.random() < 0.15:
            row["source"] = "adaptation:Context_1"
            row["ticks"] = rng.randint(2, 5)
        if rng.random() < 0.15:
            row["event"] = rng.choice(("pickup", "dropoff"))
        rows.append(row)
        t += rng.randint(1, 3)
        if row["done"] or rng.random() < 0.05:
            episode += 1
        current = nxt if rng.random() < 0.9 else state()
    return rows


def as_trace_rows(rows: list[dict[str, Any]]) -> list[TraceRow]:
    return [
        TraceRow(r["t"], r["episode"], tuple(r["state"]), r["action"], float(r["reward"]), tuple(r["next_state"]),
                 r["done"], r.get("source", "atomic"), r.get("event"), r.get("ticks", 1))
        for r in rows
    ]


def jsonl_line(row: dict[str, Any], rng: random.Random, layout: str) -> str:
    """One row as JSON text in a layout: compact, ``json.dumps`` defaults, keys reordered,
    optional fields written out at their defaults, ASCII escapes, spaces around."""
    row = dict(row)
    if layout == "explicit":
        row = {**DEFAULTS, **row}
    if layout == "reordered":
        keys = list(row)
        rng.shuffle(keys)
        row = {k: row[k] for k in keys}
    if layout == "compact":
        return json.dumps(row, separators=(",", ":"), ensure_ascii=False)
    if layout == "spaced":
        return " \t" + json.dumps(row, separators=(" , ", " : ")) + " "
    return json.dumps(row)  # the defaults: ", " and ": ", ASCII escapes


def write_jsonl(path: Path, rows: list[dict[str, Any]], rng: random.Random, layout: str, newline: str = "\n") -> list[str]:
    lines = [jsonl_line(row, rng, layout) for row in rows]
    path.write_bytes("".join(line + newline for line in lines).encode("utf-8"))
    return lines


# ---- the reference: the JSONL rules, slowly and independently --------------------------------------


class Refused(Exception):
    def __init__(self, line: int | None) -> None:
        self.line = line


def reference_jsonl(data: bytes) -> list[TraceRow]:
    """The rows of a header-less JSONL trace, or ``Refused(line)``: one JSON object per line
    (blank lines skipped), each key once, known fields, each of its type and range, every state
    holding at each position the kind of value (boolean, integer, string) the first row's does."""
    if data.startswith(b"\xef\xbb\xbf"):
        data = data[3:]
    rows: list[TraceRow] = []
    kinds = None
    lines = data.split(b"\n")
    for number, raw in enumerate(lines, 1):
        if len(raw) > (1 << 20):
            raise Refused(number)
        if not raw.strip(b" \t\r"):
            continue
        try:
            text = raw.decode("utf-8")
            value = json.loads(text, object_pairs_hook=_unique, parse_constant=_no_constant)
        except (ValueError, RecursionError):
            raise Refused(number) from None
        if not isinstance(value, dict) or set(value) - set(FIELDS) or set(FIELDS[:7]) - set(value):
            raise Refused(number)
        row = {**DEFAULTS, **value}
        ok = (
            _count(row["t"], 0) and _count(row["episode"], 0) and _count(row["ticks"], 1)
            and _state(row["state"]) and _state(row["next_state"]) and len(row["state"]) == len(row["next_state"])
            and _name(row["action"]) and _name(row["source"]) and (row["event"] is None or _name(row["event"]))
            and _number(row["reward"]) and isinstance(row["done"], bool)
        )
        if ok and kinds is None:
            kinds = [type(v) for v in row["state"]]
        if not ok or [type(v) for v in row["state"]] != kinds or [type(v) for v in row["next_state"]] != kinds \
                or (rows and row["t"] <= rows[-1].t):
            raise Refused(number)
        rows.append(as_trace_rows([row])[0])
    if not rows:
        raise Refused(None)
    return rows


def _unique(items: list[tuple[str, Any]]) -> dict:
    if len({k for k, _ in items}) != len(items):
        raise ValueError("a repeated key")
    return dict(items)


def _no_constant(name: str) -> Any:
    raise ValueError(name)


def _number(value: Any) -> bool:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return False
    try:
        return math.isfinite(float(value))
    except OverflowError:  # an integer beyond any float
        return False


def _count(value: Any, low: int) -> bool:
    return isinstance(value, int) and not isinstance(value, bool) and low <= value <= MAX_INT


def _text(value: str) -> bool:
    try:
        value.encode("utf-8")
    except UnicodeEncodeError:
        return False
    return True


def _name(value: Any) -> bool:
    return isinstance(value, str) and bool(value) and _text(value)


def _state(value: Any) -> bool:
    return isinstance(value, list) and bool(value) and all(
        (isinstance(v, str) and _text(v)) or (isinstance(v, int) and -MAX_INT - 1 <= v <= MAX_INT) for v in value
    )


# ---- mutations -----------------------------------------------------------------------------------


def _replace_once(line: str, old: str, new: str) -> str:
    return line.replace(old, new, 1)


JSONL_BREAKS = {
    "repeated key": lambda line, rng: line[:-1] + ',"t":0}' if line.endswith("}") else line + "x",
    "repeated optional key": lambda line, rng: line[:-1] + ',"event":null,"event":null}',
    "unknown field (evnet)": lambda line, rng: line[:-1] + ',"evnet":"x"}',
    "missing field": lambda line, rng: json.dumps({k: v for k, v in json.loads(line).items() if k != "next_state"}),
    "NaN reward": lambda line, rng: json.dumps({**json.loads(line), "reward": float("nan")}),
    "Infinity reward": lambda line, rng: json.dumps({**json.loads(line), "reward": float("inf")}),
    "1e400 reward": lambda line, rng: json.dumps({**json.loads(line), "reward": 0.5})[:-1].replace("0.5", "1e400") + "}",
    "huge t": lambda line, rng: json.dumps({**json.loads(line), "t": 10**30}),
    "5000-digit t": lambda line, rng: json.dumps({**json.loads(line), "t": 0})[:-1].replace('"t": 0', '"t": ' + "9" * 5000) + "}",
    "huge state value": lambda line, rng: json.dumps({**json.loads(line), "state": [10**25] * len(json.loads(line)["state"])}),
    "deep nesting": lambda line, rng: json.dumps({**json.loads(line), "state": 0}).replace('"state": 0', '"state": ' + "[" * 5000 + "]" * 5000),
    "list inside a state": lambda line, rng: json.dumps({**json.loads(line), "state": [[1]] * len(json.loads(line)["state"])}),
    "lone surrogate": lambda line, rng: json.dumps({**json.loads(line), "action": "x"}).replace('"action": "x"', '"action": "\\ud800"'),
    "float in a state": lambda line, rng: json.dumps({**json.loads(line), "state": [0.5] * len(json.loads(line)["state"])}),
    "another kind of state value": lambda line, rng: json.dumps({**json.loads(line), "state": _other_kind(json.loads(line)["state"])}),
    "wrong type": lambda line, rng: json.dumps({**json.loads(line), rng.choice(("t", "done", "reward", "episode")): "1"}),
    "empty state": lambda line, rng: json.dumps({**json.loads(line), "state": []}),
    "not an object": lambda line, rng: "[1, 2, 3]",
    "invalid UTF-8": lambda line, rng: json.dumps({**json.loads(line), "action": "x"}).replace('"action": "x"', '"action": "\udcff"'),
}


def _other_kind(state: list[Any]) -> list[Any]:
    """``state`` with its first value of another kind, equal in Python where it can be
    (``True`` for 1, which a dict would merge with it), else spelled alike (``"1"`` for 1)."""
    value = state[0]
    other = int(value) if isinstance(value, bool) else (value == 1 if value in (0, 1) else str(value)) if isinstance(value, int) else 1
    return [other, *state[1:]]


def jsonl_cases(rng: random.Random, folder: Path, index: int) -> Case:
    rows = random_rows(rng)
    path = folder / f"case{index}.jsonl"
    roll = rng.random()
    layout = rng.choice(("compact", "default", "reordered", "explicit", "spaced"))
    if roll < 0.3:  # a valid layout: the same rows
        newline = rng.choice(("\n", "\r\n"))
        write_jsonl(path, rows, rng, layout, newline)
        if rng.random() < 0.2:
            path.write_bytes(b"\xef\xbb\xbf" + path.read_bytes() + b"\n \n")
        return Case(f"valid layout: {layout}", path, "rows", as_trace_rows(rows))
    lines = [jsonl_line(row, rng, layout) for row in rows]
    at = rng.randrange(len(lines))
    if roll < 0.75:
        name = rng.choice(sorted(JSONL_BREAKS))
        lines[at] = JSONL_BREAKS[name](lines[at], rng)
    elif roll < 0.82 and len(lines) > 1 and at + 1 < len(lines):
        name = "two objects on one line"
        lines[at:at + 2] = [lines[at] + rng.choice(("", " ", ",")) + lines[at + 1]]
    elif roll < 0.88:
        name = "a row split over two lines"
        line = lines[at]  # cut inside the object, not in the spaces around it
        cut = rng.randrange(len(line) - len(line.lstrip()) + 1, len(line.rstrip()))
        lines[at:at + 1] = [lines[at][:cut], lines[at][cut:]]
    elif roll < 0.92:
        name = "UTF-16"
        path.write_bytes("\n".join(lines).encode(rng.choice(("utf-16", "utf-16-le"))))
        return Case(name, path, "error", line=1)
    else:
        name = "random bytes"
        data = bytearray("\n".join(lines).encode("utf-8", "surrogateescape"))
        for _ in range(rng.randint(1, 4)):
            position = rng.randrange(len(data) + 1)
            choice = rng.random()
            if choice < 0.4 and data:
                data[min(position, len(data) - 1)] = rng.randrange(256)
            elif choice < 0.7:
                data[position:position] = bytes([rng.choice(b'{}[]",:\n\r\\0123456789e-tnfu ')])
            else:
                del data[position:position + rng.randint(1, 8)]
        path.write_bytes(bytes(data))
        return _judged(Case(name, path, "any"))
    path.write_bytes("\n".join(lines).encode("utf-8", "surrogateescape") + b"\n")
    case = _judged(Case(name, path, "any"))
    assert case.expect == "error", f"the fuzzer's own mutation {name!r} left {path} valid"
    return case


def _judged(case: Case) -> Case:
    """The case's expected outcome, from the reference."""
    try:
        case.rows = reference_jsonl(case.path.read_bytes())
        case.expect = "rows"
    except Refused as refused:
        case.expect, case.line = "error", refused.line
    return case


CSV_HEADER_NUMBERED = "t,episode,{s},action,reward,{n},done,source,event,ticks"


def csv_text(rows: list[dict[str, Any]], rng: random.Random, json_states: bool) -> list[str]:
    width = len(rows[0]["state"])

    def cell(value: Any) -> str:
        return "true" if value is True else "false" if value is False else str(value)

    def state_cells(state: list[Any]) -> list[str]:
        if json_states:
            return ['"' + json.dumps(state).replace('"', '""') + '"']
        return [cell(v) for v in state]

    s = "state" if json_states else ",".join(f"state.{i}" for i in range(width))
    n = "next_state" if json_states else ",".join(f"next_state.{i}" for i in range(width))
    lines = [CSV_HEADER_NUMBERED.format(s=s, n=n)]
    for r in rows:
        lines.append(",".join([
            str(r["t"]), str(r["episode"]), *state_cells(r["state"]), r["action"], repr(float(r["reward"])),
            *state_cells(r["next_state"]), cell(r["done"]), r.get("source", "atomic"), r.get("event") or "",
            str(r.get("ticks", 1)),
        ]))
    return lines


CSV_BREAKS = {
    "stray quote": lambda line: line.replace(",", ',"', 1),
    "bare CR": lambda line: line.replace(",", ",\r", 1),
    "too few fields": lambda line: line.rsplit(",", 1)[0],
    "too many fields": lambda line: line + ",x",
    "reward not a number": lambda line: _cell(line, -4 - line.count('"') // 2, "n/a"),
    "reward infinite": lambda line: _cell(line, -4 - line.count('"') // 2, "1e999"),
    "huge integer": lambda line: _cell(line, 0, "9" * 5000),
    "negative tick": lambda line: _cell(line, 0, "-1"),
    "tick with a sign": lambda line: _cell(line, 0, "+1"),
    "field over the size limit": lambda line: line + "x" * 200_000,
    "NUL": lambda line: line.replace(",", ",\0", 1),
}


def _cell(line: str, index: int, value: str) -> str:
    """``line`` with the cell at ``index`` replaced (counted from the end when negative; the
    cells after a JSON-list state hold no quotes, so commas count them)."""
    cells = line.split(",")
    cells[index] = value
    return ",".join(cells)


def csv_cases(rng: random.Random, folder: Path, index: int) -> Case:
    rows = [r for r in random_rows(rng) if all(isinstance(v, (int, bool)) for v in r["state"])] or [
        {"t": 0, "episode": 0, "state": [1], "action": "a", "reward": 1.0, "next_state": [2], "done": False}
    ]
    rows = [{**r, "state": [int(v) if not isinstance(v, bool) else v for v in r["state"]]} for r in rows]
    path = folder / f"case{index}.csv"
    lines = csv_text(rows, rng, json_states=rng.random() < 0.3)
    roll = rng.random()
    if roll < 0.3:
        newline = rng.choice(("\n", "\r\n"))
        data = "".join(line + newline for line in lines).encode("utf-8")
        if rng.random() < 0.2:
            data = b"\xef\xbb\xbf" + data
        path.write_bytes(data)
        return Case("valid CSV", path, "rows", as_trace_rows(rows))
    at = rng.randrange(1, len(lines))
    if roll < 0.45:
        name = "unknown or missing column"
        lines[0] = lines[0].replace("event", "evnet") if rng.random() < 0.5 else lines[0].replace("reward,", "")
        at = 0
    elif roll < 0.5 and len(lines) > 2:
        name = "t going back"
        lines[2] = _cell(lines[2], 0, lines[1].split(",")[0])
        at = 2
    elif roll < 0.92:
        name = rng.choice(sorted(CSV_BREAKS))
        lines[at] = CSV_BREAKS[name](lines[at])
    else:
        name = "random bytes"
        data = bytearray("\n".join(lines).encode("utf-8"))  # (a short CSV may land here too)
        for _ in range(rng.randint(1, 4)):
            position = rng.randrange(len(data) + 1)
            data[position:position] = bytes([rng.choice(b'",\n\r0123456789atf[] ')])
        path.write_bytes(bytes(data))
        return Case(name, path, "any")
    path.write_bytes(("\n".join(lines) + "\n").encode("utf-8"))
    return Case(f"CSV: {name}", path, "error", line=at + 1)


MAPPING_BREAKS = {
    "action: null": "{state: [a], action: null, next_state: [c]}",
    "reward NaN": "{state: [a], action: b, next_state: [c], reward: .nan}",
    "unknown key": "{state: [a], action: b, next_state: [c], rewrd: 1}",
    "quote delimiter": "{state: [a], action: b, next_state: [c], delimiter: '\"'}",
    "missing column": "{state: [a], action: nope, next_state: [c]}",
    "index out of range": "{state: [100000000000000000000000], action: b, next_state: [c]}",
    "5000-digit index": "{state: [" + "9" * 5000 + "], action: b, next_state: [c]}",
    "not a mapping": "[state, action]",
    "alias bomb": "a: &a [x,x,x,x,x,x,x,x,x]\nb: &b [*a,*a,*a,*a,*a,*a,*a,*a,*a]\nc: &c [*b,*b,*b,*b,*b,*b,*b,*b,*b]\n"
                  "d: &d [*c,*c,*c,*c,*c,*c,*c,*c,*c]\ne: &e [*d,*d,*d,*d,*d,*d,*d,*d,*d]\nstate: *e\naction: b\nnext_state: [c]\n",
    "lone surrogate": '{state: [a], action: b, next_state: [c], actions: {x: "\\ud800"}}',
    "bad YAML": "{state: [a, action: b",
}


def mapping_cases(rng: random.Random, folder: Path, index: int) -> Case:
    log = folder / f"case{index}.log"
    mapping = folder / f"case{index}.yaml"
    n = rng.randint(1, 20)
    log.write_text("a,b,c,d\n" + "".join(f"{i},{rng.choice('LR')},{i + 1},{i % 3}\n" for i in range(n)), encoding="utf-8")
    roll = rng.random()
    if roll < 0.35:
        one_state_a_line = rng.random() < 0.3  # no next_state: each row's is the state of the row after it
        next_state = "" if one_state_a_line else "next_state: [c], "
        mapping.write_text(f"{{state: [a], action: b, {next_state}reward: {{column: d}}, actions: {{L: steer_left}}}}\n")
        rows = [TraceRow(i, 0, (i,), "steer_left" if a == "L" else "R", float(d), (i + 1,), False)
                for i, (a, d) in enumerate((line.split(",")[1], int(line.split(",")[3]))
                                           for line in log.read_text().splitlines()[1:])]
        if not one_state_a_line:
            return Case("mapped log", log, "rows", rows, mapping=mapping)
        if n == 1:  # (the one row is the last of its episode)
            return Case("mapped log of states: one row", log, "error", mapping=mapping)
        return Case("mapped log of states", log, "rows", rows[:-1], mapping=mapping)
    if roll < 0.85:
        name = rng.choice(sorted(MAPPING_BREAKS))
        mapping.write_text(MAPPING_BREAKS[name], encoding="utf-8")
        return Case(f"mapping: {name}", mapping, "error", mapping=mapping)
    text = bytearray(b"{state: [a], action: b, next_state: [c], reward: {column: d}}\n")
    for _ in range(rng.randint(1, 4)):
        position = rng.randrange(len(text) + 1)
        text[position:position] = bytes([rng.choice(b"{}[]:,&*!'\"\n -.0123456789abcdnull")])
    mapping.write_bytes(bytes(text))
    return Case("mapping: random bytes", mapping, "any", mapping=mapping)


# A JSON-lines log of another system: the rows' fields under its own keys (the state by
# position, or as one list), keys in any order, a key of its own, optional fields left out or null.
JSON_LOG_KEYS = {"t": "tick", "episode": "run", "action": "cmd", "reward": "gain", "done": "end",
                 "source": "by", "event": "what", "ticks": "took"}
JSON_LOG_BREAKS = {  # name -> how one line is broken (each makes it an invalid record)
    "missing action": lambda text: text.replace('"cmd"', '"command"', 1),
    "reward a string": lambda text: (re.sub(r'"gain": ?[^,}]+', '"gain": "much"', text, count=1) if '"gain"' in text
                                     else text.replace("{", '{"gain": "much", ', 1)),  # (a line may leave the reward out)
    "done a string": lambda text: (re.sub(r'"end": ?(true|false)', '"end": "yes"', text, count=1) if '"end"' in text
                                   else text.replace("{", '{"end": "yes", ', 1)),  # (a line may leave done out)
    "a key twice": lambda text: text.replace("{", '{"cmd": "a", ', 1),  # (the action: every line has it)
    "not an object": lambda text: "[" + text + "]",
    "cut short": lambda text: text[: len(text) // 2],
    "deep nesting": lambda text: text.replace("{", '{"deep": ' + "[" * 5000 + "]" * 5000 + ", ", 1),
}


def json_log_cases(rng: random.Random, folder: Path, index: int) -> Case:
    rows = random_rows(rng)
    width = len(rows[0]["state"])
    by_position = rng.random() < 0.5
    nested = by_position and rng.random() < 0.5  # the states' values in objects, named by dotted keys
    named = rng.random() < 0.3  # episodes named by text, as run ids are
    if named:
        rows = [{**row, "episode": f"run-{row['episode']}"} for row in rows]

    def record(row: dict[str, Any]) -> dict[str, Any]:
        fields = {"at": rng.random()}  # a key of the system's own, which the mapping leaves alone
        for field, key in JSON_LOG_KEYS.items():
            if row is not rows[0] and rng.random() < 0.3 and (
                    (field == "done" and not row["done"]) or (field == "reward" and row["reward"] == 0)):
                continue  # (written only where an episode ends, or there is a reward, as some loggers do; the first row has it)
            if field in row:
                fields[key] = row[field]
            elif field in ("source", "event", "ticks") and rng.random() < 0.3:
                fields[key] = None
        if nested:
            fields.update(obs={f"s{i}": v for i, v in enumerate(row["state"])},
                          after={"n": list(row["next_state"])})
        elif by_position:
            fields.update({f"s{i}": v for i, v in enumerate(row["state"])})
            fields.update({f"n{i}": v for i, v in enumerate(row["next_state"])})
        else:
            fields.update(s=row["state"], n=row["next_state"])
        keys = list(fields)
        rng.shuffle(keys)
        return {key: fields[key] for key in keys}

    separators = rng.choice(((",", ":"), (", ", ": ")))
    lines = [json.dumps(record(row), separators=separators, ensure_ascii=rng.random() < 0.5) for row in rows]
    states = (([f"obs.s{i}" for i in range(width)], [f"after.n.{i}" for i in range(width)]) if nested
              else ([f"s{i}" for i in range(width)], [f"n{i}" for i in range(width)]) if by_position else ("s", "n"))
    mapping = folder / f"case{index}.yaml"
    interleaved = {"interleaved": True} if rng.random() < 0.2 else {}  # (the rows are the same: one episode at a time)
    mapping.write_text(json.dumps({"state": states[0], "next_state": states[1], **JSON_LOG_KEYS, **interleaved}),
                       encoding="utf-8")
    log = folder / f"case{index}.jsonl"
    roll = rng.random()
    if roll < 0.45:
        log.write_text("".join(line + "\n" for line in lines), encoding="utf-8")
        if named:
            rows = [{**row, "episode": episode_number(row["episode"])} for row in rows]
        return Case("JSON-lines log", log, "rows", as_trace_rows(rows), mapping=mapping)
    if roll < 0.6:  # bytes anywhere: read or refused, one line either way
        data = bytearray("".join(line + "\n" for line in lines).encode("utf-8"))
        for _ in range(rng.randint(1, 6)):
            at = rng.randrange(len(data) + 1)
            data[at:at] = bytes([rng.choice(b'{}[]:,"\\\n\r\t 0123456789-.eEtruefalsn\x00\xff\xc3')])
        log.write_bytes(bytes(data))
        return Case("JSON-lines log: random bytes", log, "any", mapping=mapping)
    name = rng.choice(sorted(JSON_LOG_BREAKS))
    at = rng.randrange(len(lines))
    lines[at] = JSON_LOG_BREAKS[name](lines[at])
    log.write_text("".join(line + "\n" for line in lines), encoding="utf-8")
    return Case(f"JSON-lines log: {name}", log, "error", line=at + 1, mapping=mapping)


KINDS = (jsonl_cases, jsonl_cases, csv_cases, mapping_cases, json_log_cases)


def make_case(rng: random.Random, folder: Path, index: int) -> Case:
    return rng.choice(KINDS)(rng, folder, index)


# ---- judging ---------------------------------------------------------------------------------


def run_case(case: Case) -> Outcome:
    """Read the case whole and judge the outcome against the three rules; then, for a trace
    (not a mapped log, which is never cut), read it again in spans cut at seeded byte offsets
    (``_in_spans``)."""
    whole = _run_whole(case)
    if not whole.ok or case.mapping is not None:
        return whole
    for other in (_compressed, _piped):
        outcome = other(case, whole) if case.path.stat().st_size <= COMPRESSED_CASE_BYTES else whole
        if not outcome.ok:
            return outcome
    return _in_spans(case, whole)


COMPRESSED_CASE_BYTES = 1 << 20  # the big cases test the reader's bounds, not the format again


def _compressed(case: Case, whole: Outcome) -> Outcome:
    """The trace read gzip-compressed (``NAME.jsonl.gz``): the same rows, or the same error line
    with the compressed file's name."""
    import gzip

    packed = case.path.with_name(case.path.name + ".gz")
    packed.write_bytes(gzip.compress(case.path.read_bytes(), mtime=0))
    try:
        _, batches = read_trace(packed, batch_size=7, on_warning=lambda message: None)
        rows = [row for batch in batches for row in batch]
    except AutocopError as error:
        said = str(error).replace(str(packed), str(case.path), 1)
        if whole.rows is not None or said != whole.detail:
            return Outcome(case, False, f"compressed, refused with {str(error)[:200]!r}, plain with {whole.detail[:200]!r}")
        return whole
    except Exception as error:  # noqa: BLE001 - the point: no other exception may escape
        return Outcome(case, False, f"{type(error).__name__} escaped from the compressed file: {str(error)[:200]}")
    finally:
        packed.unlink()
    if rows != whole.rows:
        return Outcome(case, False, f"compressed, {len(rows)} rows read against {len(whole.rows or ())} plain")
    return whole


def _piped(case: Case, whole: Outcome) -> Outcome:
    """The trace read from standard input (``-``), as it is and gzip-compressed: the rows of the
    file, with the sha256 of the bytes piped in; or an error line naming ``<stdin>``, the file's
    own when the first bytes tell the file's format (a broken JSONL line 1 may read as CSV)."""
    import gzip
    import hashlib
    import io
    import sys
    from types import SimpleNamespace

    data = case.path.read_bytes()
    first = data.removeprefix(b"\xef\xbb\xbf").split(b"\n", 1)[0]
    as_file = (first.lstrip(b" \t\r")[:1] in (b"{", b"")) == (case.path.suffix == ".jsonl")
    for piped in (data, gzip.compress(data, mtime=0)):
        digest = hashlib.sha256()
        given = sys.stdin
        sys.stdin = SimpleNamespace(buffer=io.BytesIO(piped), isatty=lambda: False)
        try:
            _, batches = read_trace("-", batch_size=7, on_warning=lambda m: None, digest=digest)
            rows = [row for batch in batches for row in batch]
        except AutocopError as error:
            said = str(error).replace("<stdin>", str(case.path), 1)
            if whole.rows is not None or "\n" in said or not str(error).startswith("<stdin>"):
                return Outcome(case, False, f"from stdin, refused with {str(error)[:200]!r}, "
                                            f"the file with {whole.detail[:200]!r}")
            if as_file and said != whole.detail:
                return Outcome(case, False, f"from stdin, refused with {str(error)[:200]!r}, "
                                            f"the file with {whole.detail[:200]!r}")
            continue
        except Exception as error:  # noqa: BLE001 - the point: no other exception may escape
            escaped = f"{type(error).__name__} escaped from stdin: {str(error)[:200]}"
            return Outcome(case, False, escaped)
        finally:
            sys.stdin = given
        if rows != whole.rows or digest.digest() != hashlib.sha256(piped).digest():
            return Outcome(case, False, f"from stdin, {len(rows)} rows read against "
                                        f"{len(whole.rows or ())} from the file, or another sha256")
    return whole


def _in_spans(case: Case, whole: Outcome) -> Outcome:
    """The trace read as ``mine --workers`` reads a large file: in two or three spans cut at
    random byte offsets (seeded by the file's bytes), each read on its own. The spans must give
    what the whole read gives: its rows, in order, each owned by one span; or, for a refused
    file, the same error line from the first span that fails (a span reads the header, and the
    rows just past its end, again)."""
    data = case.path.read_bytes()
    rng = random.Random(data)
    cuts = sorted({0, len(data), *(rng.randrange(len(data) + 1) for _ in range(rng.choice((1, 2))))})
    rows: list[TraceRow] = []
    for start, end in zip(cuts, cuts[1:]):
        try:
            _, batches = read_trace(case.path, batch_size=7, on_warning=lambda message: None,
                                    span=TraceSpan(start, end, after=3))
            rows += [row for batch in batches for row in batch]
        except AutocopError as error:
            if whole.rows is not None:
                return Outcome(case, False, f"the span [{start}, {end}) of a valid file refused: {str(error)[:200]}")
            if str(error) != whole.detail:
                return Outcome(case, False, f"the span [{start}, {end}) refused with {str(error)[:200]!r}, "
                                            f"the whole file with {whole.detail[:200]!r}")
            return whole
        except Exception as error:  # noqa: BLE001 - the point: no other exception may escape
            return Outcome(case, False, f"{type(error).__name__} escaped from the span [{start}, {end}): {str(error)[:200]}")
    if whole.rows is None:
        return Outcome(case, False, f"refused whole ({whole.detail[:200]}), read in spans {cuts}")
    if rows != whole.rows:
        first = next((i for i, (a, b) in enumerate(zip(rows, whole.rows)) if a != b), min(len(rows), len(whole.rows)))
        return Outcome(case, False, f"the spans {cuts} misread from row {first}: {rows[first:first + 1]} "
                                    f"!= {whole.rows[first:first + 1]} ({len(rows)} rows, {len(whole.rows)} whole)")
    return whole


def _run_whole(case: Case) -> Outcome:
    """Read the case in one go and judge the outcome against the three rules."""
    target = case.mapping if case.mapping is not None and case.path == case.mapping else case.path
    log = case.path if case.mapping is None or case.path != case.mapping else case.path.with_suffix(".log")
    try:
        _, batches = read_trace(log, batch_size=7, mapping=case.mapping, on_warning=lambda message: None)
        rows = [row for batch in batches for row in batch]
    except AutocopError as error:
        message = str(error)
        if "\n" in message:
            return Outcome(case, False, f"an error over several lines: {message[:200]!r}")
        named = [target, log] if case.mapping is None else [target, log, case.mapping]  # (a log's header row
        # that lacks a mapped column is the mapping's error, whatever garbled that row)
        if not any(message.startswith(f"{name}:") for name in named):
            return Outcome(case, False, f"an error that does not start with the file name: {message[:200]!r}")
        if case.expect == "rows":
            return Outcome(case, False, f"valid input refused: {message[:200]}")
        if case.line is not None and not message.startswith(f"{target}:{case.line}:"):
            return Outcome(case, False, f"refused at the wrong line (expected {case.line}): {message[:200]}")
        return Outcome(case, True, message)
    except Exception as error:  # noqa: BLE001 - the point: no other exception may escape
        return Outcome(case, False, f"{type(error).__name__} escaped: {str(error)[:200]}")
    if case.expect == "error":
        return Outcome(case, False, f"invalid input accepted ({len(rows)} rows)")
    if case.expect == "rows" and rows != case.rows:
        first = next((i for i, (a, b) in enumerate(zip(rows, case.rows)) if a != b), min(len(rows), len(case.rows)))
        return Outcome(case, False, f"rows misread from row {first}: {rows[first:first + 1]} != {case.rows[first:first + 1]}")
    return Outcome(case, True, f"{len(rows)} rows", rows)
