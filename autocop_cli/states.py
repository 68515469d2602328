"""The kinds of value a state holds, and the rule that keeps two states apart.

A state is a tuple of booleans, integers and strings. In Python ``True == 1`` and
``hash(True) == hash(1)``, so the states ``(True, 2)`` and ``(1, 2)`` are one key of every dict
and set that mining and learning keep; and ``(1, 2)`` and ``("1", 2)`` are two states that name
one context (``Context_1_2``). So every file that carries states (a trace, options.yaml,
adaptations.yaml, a Q-table) holds **one kind of value at each position** of its states — a
boolean, an integer or a string — fixed by the first state it holds; a state that breaks it is
refused, naming where the first kind was seen (docs/traces.md, "One kind of value at each
position").
"""

from __future__ import annotations

import json
from collections.abc import Callable, Collection, Iterable, Sequence
from itertools import repeat
from typing import Any, NamedTuple

from autocop_cli.errors import AutocopError
from autocop_cli.fileio import Document, UnquotedText, field_path, line_of

KIND_NAMES = {bool: "a boolean", int: "an integer", str: "a string"}
_OTHER_NAMES = {float: "a number", list: "a list", dict: "an object"}  # what no state holds
RULE = "each position of a state holds one kind of value: boolean, integer or string"


def width_text(count: int) -> str:
    """``"1 value"``, ``"3 values"``: a state's width in words."""
    return f"{count} value" if count == 1 else f"{count} values"


def kinds_of(state: Sequence[Any]) -> tuple[type, ...]:
    """The kind of each value of ``state`` (``type(True)`` is ``bool``, not ``int``)."""
    return tuple(map(type, state))


def kind_expected(kind: type, position: int, first_seen: str) -> str:
    """What an error line says position ``position`` should hold; ``first_seen`` names the
    state that fixed its kind (``"the state on line 2"``)."""
    return f"{KIND_NAMES[kind]} like position {position} of {first_seen} ({RULE})"


def kind_got(value: Any) -> UnquotedText:
    """A value of the wrong kind as an error line shows it: its kind, then its JSON text
    (``a string: "2"``; cut to a line's length by the error)."""
    if value is None:
        return UnquotedText("null")
    name = KIND_NAMES.get(type(value)) or _OTHER_NAMES.get(type(value), "a value")
    return UnquotedText(f"{name}: {json.dumps(value)[:200]}")


def first_mismatch(kinds: Sequence[type], state: Sequence[Any]) -> int | None:
    """The first position at which ``state`` holds another kind than ``kinds`` (None: none;
    positions beyond the shorter of the two are not compared)."""
    for position, (kind, value) in enumerate(zip(kinds, state)):
        if value.__class__ is not kind:
            return position
    return None


class Mismatch(NamedTuple):
    """A state that breaks the rule: ``index`` of it among the states checked, the ``position``
    in it, and the ``first`` state (its index) that fixed the kind held there."""

    index: int
    position: int
    first: int


def check_kinds(states: Sequence[Sequence[Any]]) -> Mismatch | None:
    """The first state of ``states`` that holds, at some position, another kind of value than
    the first state holding that position (None: they all agree). C-level when they agree
    (one set of kind tuples); Python only to find the state that breaks the rule."""
    kinds = set(map(tuple, map(map, repeat(type), states)))
    if len(kinds) <= 1 or _agree(kinds):
        return None
    fixed: list[tuple[type, int]] = []  # per position: its kind and the state that fixed it
    for index, state in enumerate(states):
        for position, value in enumerate(state):
            if position == len(fixed):
                fixed.append((value.__class__, index))
            elif value.__class__ is not fixed[position][0]:
                return Mismatch(index, position, fixed[position][1])
    return None


def _agree(kinds: Iterable[tuple[type, ...]]) -> bool:
    """Whether kind tuples of several widths agree wherever they overlap."""
    longest: list[type] = []
    for row in kinds:
        if first_mismatch(longest, row) is not None:
            return False
        longest[len(longest):] = row[len(longest):]
    return True


def check_file_kinds(document: Document, states: Sequence[Sequence[Any]], field_of: Callable[[int], str]) -> None:
    """Refuse the first of a file's ``states`` that breaks the rule (``field_of(i)``: the field
    holding state ``i``, ``"states[3].state"``), naming the field, the line and the state that
    fixed the kind. Costs one C-level pass when the states agree."""
    mismatch = check_kinds(states)
    if mismatch is None:
        return
    first_field = field_of(mismatch.first)
    line = line_of(document.path, field_path(first_field))
    first_seen = first_field if line is None else f"{first_field} on line {line}"
    kind = type(states[mismatch.first][mismatch.position])
    raise document.error(f"{field_of(mismatch.index)}[{mismatch.position}]",
                         kind_expected(kind, mismatch.position, first_seen), kind_got(states[mismatch.index][mismatch.position]))


def state_mismatch(state: Sequence[Any], reference: Sequence[Any]) -> str | None:
    """How ``state`` differs in shape from ``reference`` (a state of the trace or simulator it
    should match), as ``"2 values, but {source} have 3, like [0, 0, true]"`` or ``"position 2
    holds an integer: 1, but {source} hold a boolean there, ..."`` (``{source}`` for the caller
    to fill in; None: the same width and kinds). A state of another width is never met; one of
    other kinds is met by the wrong states (``True == 1``) or by none (``"1"``)."""
    if len(state) != len(reference):
        return f"{width_text(len(state))}, but {{source}} have {len(reference)}, like {state_text(reference)}"
    position = first_mismatch(kinds_of(reference), state)
    if position is None:
        return None
    return (f"position {position} holds {kind_got(state[position])}, but {{source}} hold "
            f"{KIND_NAMES[type(reference[position])]} there, like {state_text(reference)}")


def check_states_like(states: Collection[Sequence[Any]], reference: Sequence[Any], what: str, source: str) -> None:
    """Refuse the first of ``states`` that has another width or other kinds than ``reference``,
    the first state of the simulator they are to be met in: ``"{what}: state [0, 0]: 2 values,
    but {source} have 3, like [0, 0, true]"`` (``state_mismatch``). What holds such states
    (options, a Q-table, adaptations learned on another system, or on a class whose state has
    since changed) would never fire, or fire in the wrong states, without a word. One C-level
    pass over ``states`` when they all match (a second, in Python, finds the one that does not)."""
    expected = kinds_of(reference)
    if set(map(tuple, map(map, repeat(type), states))) <= {expected}:
        return
    for state in states:
        problem = state_mismatch(state, reference)
        if problem is not None:
            raise AutocopError(f"{what}: state {state_text(state)}: " + problem.format(source=source))


STATE_TEXT_LIMIT = 60  # characters of a state's values a message shows


def state_text(state: Sequence[Any]) -> str:
    """A state as a message shows it, as a trace holds it: JSON (``[0, 0, true]``); of a long
    one, the values that fit in ``STATE_TEXT_LIMIT`` characters, then ``...`` (a value longer
    than that cut too). Built only as far as it is shown: a bad state may be huge. A value JSON
    cannot write (a simulator's bad state) shows as its repr."""
    shown: list[str] = []
    used = 0
    for value in state:
        if isinstance(value, str) and len(value) > STATE_TEXT_LIMIT:
            text = json.dumps(value[:STATE_TEXT_LIMIT])[:-1] + '..."'
        else:
            try:
                text = json.dumps(value, default=repr)
            except (ValueError, RecursionError):  # more digits than Python writes (4,300), or a cycle
                text = (f"<an integer of {value.bit_length():,} bits>" if isinstance(value, int)
                        else f"<a {type(value).__name__}>")
            if len(text) > STATE_TEXT_LIMIT:
                text = text[:STATE_TEXT_LIMIT] + "..."
        if shown and used + len(text) > STATE_TEXT_LIMIT:
            return "[" + ", ".join(shown) + ", ...]"
        shown.append(text)
        used += len(text) + 2
    return "[" + ", ".join(shown) + "]"
