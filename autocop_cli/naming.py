"""Names derived from states: the context of an adaptation is named after the state it adapts.

``(60, 0, 1)`` becomes ``Context_60_0_1`` and ``(2, 3, False)`` becomes ``Context_2_3_false``
(the paper's ``Context6001`` is ambiguous: 6001 could be (600, 1) or (60, 0, 1)). A negative
integer is written with an ``m`` (``-1`` -> ``m1``). A string value must be made of ASCII letters
and digits only, so that the name is a valid identifier in Python and JavaScript; anything else
is refused here, before it can reach generated code. A name is at most ``MAX_NAME_LENGTH``
characters, so that the module named after it is a valid file name on every system.

Names derived from actions: generated code calls one method per atomic action, named by the
target language's case (``steer_left`` in Python, ``steerLeft`` in JavaScript). An action becomes
a method only if it is a plain ASCII identifier that is not reserved in the language nor taken
by the COP runtime or the agent (``MethodNames.method_problem``, the rule ``generate`` applies,
on purpose: trace contents are untrusted). ``record`` and ``mine``, which know the actions long
before ``generate`` runs, warn of an action it will refuse (``action_warning``).
"""

from __future__ import annotations

import keyword
import re
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from types import MappingProxyType

from autocop_cli.errors import AutocopError, short
from autocop_cli.states import state_text

CONTEXT_PREFIX = "Context_"
MAX_NAME_LENGTH = 200  # file names are limited to 255 bytes; the module adds a prefix and suffix
VARIATION_PREFIX = "BA"
_WORD = re.compile(r"[A-Za-z0-9]+\Z")
State = tuple[int | bool | str, ...]


def state_token(value: object) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return f"m{-value}" if value < 0 else str(value)
    if isinstance(value, str) and _WORD.match(value):
        return value
    raise AutocopError(
        f"state value {short(value)} cannot name a context: expected an integer, a boolean, "
        "or a string of ASCII letters and digits"
    )


def context_name(state: Sequence[object]) -> str:
    if not state:
        raise AutocopError("an empty state cannot name a context")
    name = CONTEXT_PREFIX + "_".join(state_token(v) for v in state)
    if len(name) > MAX_NAME_LENGTH:
        raise AutocopError(
            f"state {state_text(state)} cannot name a context: expected a name of at most "
            f"{MAX_NAME_LENGTH} characters, got {len(name)}"
        )
    return name


def context_or_none(state: Sequence[object]) -> str | None:
    """``context_name(state)``, or None for a state no context can be named after."""
    try:
        return context_name(state)
    except AutocopError:
        return None


def unnamed_warning(states: Iterable[Sequence[object]]) -> str | None:
    """What to say of the states with options no context can be named after, or None when there
    is none: each runs and learns, but can have no adaptation (``mine`` and ``learn`` say it
    before ``generate`` would refuse it)."""
    unnamed = [state for state in states if context_or_none(state) is None]
    if not unnamed:
        return None
    try:
        context_name(unnamed[0])
    except AutocopError as exc:
        problem = str(exc)
    return (f"{len(unnamed)} state(s) with options can have no adaptation, as no context can be named after them; "
            f"the first: {problem}")


def text_problem(exc: UnicodeEncodeError) -> str:
    """What is wrong with a name that cannot be written as UTF-8 (a lone surrogate, which a
    ``\\udc80`` escape in a JSON or YAML file can make)."""
    return f"the name {short(exc.object)} is not valid Unicode text (a lone surrogate at {exc.start})"


def variation_name(context: str) -> str:
    return VARIATION_PREFIX + context


def is_context_name(token: str) -> bool:
    """Whether an action token in a trace names an executed adaptation (options within options)."""
    return token.startswith(CONTEXT_PREFIX)


# ---- method names derived from actions ----------------------------------------------------------

# An action name as it may appear in generated code: letters first (no leading underscore, so no
# dunder or private names), then letters, digits and underscores; ASCII only.
ACTION_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]{0,63}")
# The methods the COP runtimes themselves use on an adapted object.
COP_METHODS = frozenset({"option", "proceed"})

JS_RESERVED = frozenset(
    """
    arguments await break case catch class const continue debugger default delete do else enum
    eval export extends false finally for function if implements import in instanceof interface
    let new null package private protected public return static super switch this throw true try
    typeof var void while with yield undefined NaN Infinity
    constructor hasOwnProperty isPrototypeOf propertyIsEnumerable toLocaleString toString valueOf
    """.split()
)
PY_RESERVED = frozenset(keyword.kwlist)
# The attributes of the agent autocop's runtime builds (autocop_cli.runtime.Agent) beside its
# action methods: an action with one of these names could not be a method of it, so a module
# calling it would never load (tests/test_codegen.py keeps this set equal to the class's).
PY_AGENT_ATTRIBUTES = frozenset(
    """
    act actions begin_decision decision_event decision_reward decision_ticks env episode_over
    has_action idle_calls info interruptible judge_by max_ticks reset state terminated tick_budget
    ticks truncate_at worth_continuing
    """.split()
)
# What a generated JavaScript option reads on the agent between its steps (steps.js): a method of
# one of these names could not be beside it (an action "state" made every option stop at step 1).
JS_AGENT_ATTRIBUTES = frozenset({"state", "interruptible", "worthContinuing"})


def snake_case(name: str) -> str:
    """``steerLeft`` -> ``steer_left``; a snake_case name is returned unchanged."""
    return re.sub(r"(?<=[a-z0-9])(?=[A-Z])|(?<=[A-Z])(?=[A-Z][a-z])", "_", name).lower()


def camel_case(name: str) -> str:
    """``steer_left`` -> ``steerLeft``; derived from the snake_case form, so both agree."""
    first, *rest = [part for part in snake_case(name).split("_") if part]
    return first + "".join(part[0].upper() + part[1:] for part in rest)


@dataclass(frozen=True)
class MethodNames:
    """How one target language names the method of an action, and the actions it cannot name."""

    title: str
    case: Callable[[str], str]  # action -> method name
    reserved: frozenset[str]
    agent_attributes: frozenset[str]  # what the language's runtime agent holds itself
    refused: Mapping[str, str] = field(default_factory=lambda: MappingProxyType({}))  # method -> what to expect instead

    def method_name(self, action: str) -> str:
        return self.case(action)

    def method_problem(self, action: str) -> str | None:
        """Why ``action`` cannot become a method in this language (what is expected instead), or
        None if it can."""
        if not ACTION_NAME.fullmatch(action):
            return "an action name made of ASCII letters, digits and '_', starting with a letter"
        method = self.method_name(action)
        if method in self.reserved:
            return f"an action name that is not reserved in {self.title} ('{method}' is)"
        if method in COP_METHODS:
            return f"an action name other than {sorted(COP_METHODS)} (used by the COP runtime)"
        if method in self.agent_attributes:
            return f"an action name that is not an attribute of the runtime's agent ('{method}' is; rename the action)"
        return self.refused.get(method)


METHOD_NAMES: dict[str, MethodNames] = {
    "py": MethodNames("Python", snake_case, PY_RESERVED, PY_AGENT_ATTRIBUTES),
    "js": MethodNames("JavaScript", camel_case, JS_RESERVED, JS_AGENT_ATTRIBUTES, MappingProxyType({
        # An object with a then() method is a thenable: a program that awaits its agent, or
        # returns it from an async function, would call the action and never get the agent.
        "then": "an action name other than 'then' (an agent with a then() method is a thenable: awaiting it calls it)",
    })),
}


def action_warning(action: str) -> str | None:
    """What ``record`` and ``mine`` warn of an action that ``generate`` will refuse (in the
    languages that refuse it, and what each will expect instead), or None: every language
    names it. A warning, not an error: the atomic policy takes an action by its index, and
    only an adaptation that runs it cannot be generated."""
    problems = {lang: names.method_problem(action) for lang, names in METHOD_NAMES.items()}
    refused = {lang: problem for lang, problem in problems.items() if problem is not None}
    if not refused:
        return None
    if len(refused) == len(problems) and len(set(refused.values())) == 1:
        refusal = f"generate will refuse an adaptation that runs it, expecting {next(iter(refused.values()))}"
    elif len(refused) == 1:
        (lang, problem), = refused.items()
        refusal = f"generate --lang {lang} will refuse an adaptation that runs it, expecting {problem}"
    else:
        refusal = "generate will refuse an adaptation that runs it, expecting " + "; ".join(
            f"with --lang {lang} {problem}" for lang, problem in refused.items())
    return (f"action {short(action)} cannot become a method of generated code (the atomic policy still "
            f"takes it, by its index): {refusal}")
