"""The trace: one row per primitive action (docs/traces.md), and the header a trace written by autocop
starts with.

A header names the simulator that produced the trace (enough to rebuild it with ``sims.make``),
its atomic actions and its goal states, so that ``autocop mine TRACE`` needs no other flag.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, NamedTuple

from autocop_cli.errors import InputError

State = tuple[int | bool | str, ...]

TRACE_SCHEMA = "autocop/trace@1"
ROW_FIELDS = ("t", "episode", "state", "action", "reward", "next_state", "done")
OPTIONAL_FIELDS = ("source", "event", "ticks")
DEFAULT_SOURCE = "atomic"
# What a reader accepts, and so what the writer writes no more than:
LINE_LIMIT = 1 << 20  # the longest line, in bytes
MAX_INT = 2**63 - 1  # integers (ticks, episodes, state values) fit in 64 bits


class TraceRow(NamedTuple):
    """One row of a trace, a named tuple: readers make one per row (with ``tuple.__new__``, the
    named tuple's ``__new__`` being a Python function). Whatever reads rows (mining, writing)
    reads these fields by name, so a named tuple whose first ten fields are these, in this
    order, reads as a row too (the online loop's ``LoggedRow`` adds three)."""

    t: int
    episode: int
    state: State
    action: str
    reward: float
    next_state: State
    done: bool
    source: str = DEFAULT_SOURCE
    event: str | None = None
    ticks: int = 1


@dataclass(frozen=True)
class TraceHeader:
    sim: str | None
    params: dict = field(default_factory=dict)
    actions: list[str] = field(default_factory=list)
    goal_states: list[State] = field(default_factory=list)
    provenance: dict = field(default_factory=dict)

    def to_document(self) -> dict[str, Any]:
        """The header as the JSON object of a trace's first line."""
        return {
            "schema": TRACE_SCHEMA,
            "sim": self.sim,
            "params": dict(self.params),
            "actions": list(self.actions),
            "goal_states": [list(s) for s in self.goal_states],
            "provenance": dict(self.provenance),
        }

    @classmethod
    def from_document(cls, document: Any, path: str, line: int = 1) -> TraceHeader:
        """Check and convert a header object read from line ``line`` of ``path``."""
        if not isinstance(document, dict):
            raise InputError(path, "a trace header object", line=line, got=document)
        if document.get("schema") != TRACE_SCHEMA:
            raise InputError(path, f"'{TRACE_SCHEMA}'", line=line, field="schema", got=document.get("schema"))
        sim = document.get("sim")
        if sim is not None and not isinstance(sim, str):
            raise InputError(path, "a simulator name or null", line=line, field="sim", got=sim)
        params = document.get("params") or {}
        if not isinstance(params, dict):
            raise InputError(path, "a mapping", line=line, field="params", got=params)
        actions = document.get("actions") or []
        if not isinstance(actions, list) or not all(isinstance(a, str) and a for a in actions):
            raise InputError(path, "a list of action names", line=line, field="actions", got=actions)
        goals = document.get("goal_states") or []
        if not isinstance(goals, list) or not all(_is_state(g) for g in goals):
            raise InputError(
                path, "a list of states (non-empty lists of integers within 64 bits, booleans or strings)",
                line=line, field="goal_states", got=goals,
            )
        provenance = document.get("provenance") or {}
        if not isinstance(provenance, dict):
            raise InputError(path, "a mapping", line=line, field="provenance", got=provenance)
        return cls(sim, params, actions, [tuple(g) for g in goals], provenance)


def _is_state(value: Any) -> bool:
    return isinstance(value, list) and bool(value) and all(
        isinstance(v, str) or (isinstance(v, int) and -(2**63) <= v < 2**63) for v in value
    )
