"""Composition policies: the order in which the active variations of one method run.

A policy receives the active contexts that adapt one method (as `ActiveContext` records, in no
particular order) and returns them in the order their variations run: the first one is called,
each `proceed()` moves to the next, the base method comes last.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Protocol

from autocop_cli.cop.errors import CopError

if TYPE_CHECKING:
    from autocop_cli.cop.core import Context


@dataclass(frozen=True, slots=True)
class ActiveContext:
    """A context active in the current thread or task.

    `age` counts the context activations (anywhere) since this one was activated: the
    youngest has the smallest, 0 when none came since. Activating an active context again keeps
    its age; a `with` block of it counts as one of those activations (a second `activate()`
    does not), so a context alone, active globally and in a block, has age 1. `count` is how
    many activations are in force here (global `activate()` calls plus enclosing `with` blocks).
    """

    context: Context
    age: int
    count: int


class Policy(Protocol):
    def order(self, method: str, candidates: list[ActiveContext]) -> list[ActiveContext]:
        """Return `candidates` in the order their variations of `method` run (first runs first)."""
        ...


class ActivationAgePolicy:
    """The most recently activated context runs first (the default, as in Context Traits)."""

    def order(self, method: str, candidates: list[ActiveContext]) -> list[ActiveContext]:
        return sorted(candidates, key=lambda record: record.age)

    def __repr__(self) -> str:
        return "ActivationAgePolicy()"


class PriorityPolicy:
    """The context with the highest `priority` metadata value runs first; ties go by activation age.

    A context without the metadata key counts as `default`; a value that is not a number raises.
    """

    def __init__(self, key: str = "priority", default: float = 0) -> None:
        self.key = key
        self.default = default

    def order(self, method: str, candidates: list[ActiveContext]) -> list[ActiveContext]:
        return sorted(candidates, key=lambda record: (-self._priority(record), record.age))

    def _priority(self, record: ActiveContext) -> float:
        value: Any = record.context.metadata.get(self.key, self.default)
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise CopError(
                f"context {record.context.name!r}: metadata {self.key!r} must be a number, "
                f"got {value!r}"
            )
        return value

    def __repr__(self) -> str:
        return f"PriorityPolicy(key={self.key!r}, default={self.default!r})"


class StrictPolicy:
    """At most one active variation per method: two active contexts adapting it is an error."""

    def order(self, method: str, candidates: list[ActiveContext]) -> list[ActiveContext]:
        if len(candidates) > 1:
            names = ", ".join(repr(record.context.name) for record in candidates)
            raise CopError(f"conflict on {method}: contexts {names} are active and all adapt it")
        return list(candidates)

    def __repr__(self) -> str:
        return "StrictPolicy()"
