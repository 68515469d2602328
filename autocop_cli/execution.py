"""Running an adaptation step by step, and the rule that interrupts it (closed-loop options).

An adaptation's option is a fixed sequence of actions learned from the state where it starts.
It expects the world to go the way it went when the option was learned: its *path* is the state
expected before each of its steps (``STEPS`` of a generated module pairs each one with the
method it calls). The option watches where it is going. Before each step after the first:

1. the observed state (the agent's ``state``, updated by every action) is compared with the
   expected one: when they differ, the option stops (``reason == "state"``);
2. when the agent has a value hook, ``worth_continuing(method)``, and it answers False, the
   option stops (``reason == "value"``). The hosts autocop provides answer it from the Q-table
   the system acts on: continuing is worth it unless the atomic value of the option's next
   action in the observed state is below that state's best atomic value by more than the
   selection margin (:func:`worth_continuing`). The next action's value is what continuing can
   earn at best (it assumes the best actions afterwards), so a stop on it is never premature.

The first step is never checked: the context was sensed in the start state. A stop hands
control back: the next tick is an ordinary decision point of the system (Sutton, Precup & Singh
1999, "Between MDPs and semi-MDPs": interrupt an option as soon as continuing is worth less than
switching). An agent whose state follows the path, and that has no value hook, sees exactly the
calls of the open-loop option; so does an agent whose ``interruptible`` is False
(``--no-interrupt``), whatever its state.

This module is the one definition of the rule: generated Python calls :func:`run_steps`; the
learner (``learning.learn``) and the online loop apply :func:`stop_reason` in their own loops,
which run options tick by tick without the COP runtime; the generated JavaScript implements the
same function (``templates/js/steps.js.j2``, written as ``steps.js`` beside the modules; a test
runs the generated Python and JavaScript on the same random paths as this one).
It imports nothing else of autocop: generated code depends on it.
"""

from __future__ import annotations

import inspect
from collections.abc import Sequence
from typing import Any, NamedTuple

State = tuple[Any, ...]
Step = tuple[State, str]  # (the state expected before the step, the method it calls)

STATE_CHANGED = "state"  # the observed state is not the expected one
NOT_WORTH_IT = "value"  # the next action is worth less than the best atomic action


class Interruption(NamedTuple):
    """Why an option stopped before its end: at ``step`` (the number of actions it ran, which
    is also the 0-based index of the first step it did not run), the agent observed
    ``observed`` where the path expected ``expected``."""

    step: int
    expected: State
    observed: State
    reason: str  # STATE_CHANGED or NOT_WORTH_IT


def worth_continuing(next_value: float, best_atomic: float, margin: float) -> bool:
    """Whether an option's next action (valued ``next_value`` in the observed state) is still
    worth taking: it is, unless it is below the state's best atomic value by more than ``margin``."""
    return next_value >= best_atomic - margin


def stop_reason(observed: State, expected: State, next_value: float, best_atomic: float, margin: float) -> str | None:
    """The rule for one step after the first: ``STATE_CHANGED``, ``NOT_WORTH_IT`` or None (go on)."""
    if observed != expected:
        return STATE_CHANGED
    if not worth_continuing(next_value, best_atomic, margin):
        return NOT_WORTH_IT
    return None


def run_steps(agent: Any, steps: Sequence[Step], interrupt: bool = True) -> Interruption | None:
    """Run an option's ``steps`` on ``agent`` (``getattr(agent, method)()`` each, through the COP
    runtime like any call), stopping by the rule of the module docstring; None when it ran to
    its end. ``interrupt=False``, or ``agent.interruptible`` False, runs every step open-loop.

    What the agent holds is checked as it is read, by the same rule as the generated JavaScript
    (``steps.js``): ``interruptible`` True, False or absent; ``worth_continuing`` a callable, None
    or absent; ``state`` a tuple, or None (no state now: the option stops). Anything else is a
    TypeError, not a guess (0 for False, a list for a tuple that never equals the path)."""
    done = getattr(agent, steps[0][1])()
    if done is not None:
        _check_result(done, steps[0][1])
    interruptible = getattr(agent, "interruptible", True)  # (inline: once per option run, on the hot path)
    if interruptible is not True and interruptible is not False:
        raise TypeError(f"agent.interruptible must be True or False (or absent: True), got {interruptible!r:.60}")
    if not interrupt or not interruptible:
        for _, method in steps[1:]:
            done = getattr(agent, method)()
            if done is not None:
                _check_result(done, method)
        return None
    worth = getattr(agent, "worth_continuing", None)
    if worth is not None and not callable(worth):
        raise TypeError(f"agent.worth_continuing must be a function of the next method (or None), got {worth!r:.60}")
    for k, (expected, method) in enumerate(steps[1:], 1):
        observed = agent.state
        if observed != expected:
            if observed is not None and not isinstance(observed, tuple):
                raise TypeError(
                    f"agent.state must be a tuple (the state, as in STATE) or None, got {observed!r:.60}"
                )
            return Interruption(k, expected, observed, STATE_CHANGED)
        if worth is not None:
            answer = worth(method)
            if not answer:
                return Interruption(k, expected, observed, NOT_WORTH_IT)
            if answer is not True and _awaitable(answer):
                _close(answer)
                raise TypeError(f"agent.worth_continuing({method!r}) returned an awaitable: "
                                "return True or False, synchronously")
        done = getattr(agent, method)()
        if done is not None:
            _check_result(done, method)
    return None


def _awaitable(value: Any) -> bool:
    return hasattr(type(value), "__await__")


def _close(awaitable: Any) -> None:
    """A coroutine that an error abandons is closed: it has not run, and no 'never awaited'
    warning follows the error."""
    if inspect.iscoroutine(awaitable):
        awaitable.close()


def _check_result(result: Any, method: str) -> None:
    """An action's result (not None) means nothing, unless it is an awaitable (an ``async def``
    action's coroutine, which has not run): the steps are synchronous, and the state would be
    read before the action did anything."""
    if not _awaitable(result):
        return
    _close(result)
    raise TypeError(f"agent.{method}() returned an awaitable: an option runs its steps one after the other, "
                    "synchronously, and reads agent.state right after each; give the agent synchronous methods")
