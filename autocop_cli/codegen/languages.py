"""What each target language allows: method names, reserved words, literals, comments, layout.

Trace contents are untrusted (docs/commands/generate.md). Every piece of trace text that reaches generated code
passes through here: an action becomes a method name only if it is a plain ASCII identifier that
is not reserved in the target language, and every other value is written as a literal by
``literal`` (numbers, booleans, and strings JSON-escaped to ASCII, which is valid in both
languages). Layout decisions (where a sequence is split over lines) are made here too, so that
the output is formatted by construction: black's style for Python, prettier's for JavaScript.
"""

from __future__ import annotations

import json
import keyword
import math
import re
from abc import ABC, abstractmethod
from collections.abc import Sequence

# An action name as it may appear in a trace: letters first (no leading underscore, so no
# dunder or private names), then letters, digits and underscores; ASCII only.
ACTION_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]{0,63}")
# The methods the COP runtimes themselves use on an adapted object.
COP_METHODS = frozenset({"option", "proceed"})
_LINE_BREAKS = frozenset("\r\n\x0b\x0c\x1c\x1d\x1e\x85\u2028\u2029")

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


def snake_case(name: str) -> str:
    """``steerLeft`` -> ``steer_left``; a snake_case name is returned unchanged."""
    return re.sub(r"(?<=[a-z0-9])(?=[A-Z])|(?<=[A-Z])(?=[A-Z][a-z])", "_", name).lower()


def camel_case(name: str) -> str:
    """``steer_left`` -> ``steerLeft``; derived from the snake_case form, so both agree."""
    first, *rest = [part for part in snake_case(name).split("_") if part]
    return first + "".join(part[0].upper() + part[1:] for part in rest)


class Language(ABC):
    """A target language. Subclasses fill in the rules; the planner only calls these methods."""

    name: str
    title: str
    extension: str
    index_file: str
    support_files: tuple[str, ...]  # fixed files the modules need beside them (a template each)
    install_all: str
    comment_prefix: str
    line_length: int
    indent: str
    reserved: frozenset[str]
    agent_attributes: frozenset[str] = frozenset()  # what the language's runtime agent holds itself
    null: str  # the literal of no value

    @abstractmethod
    def method_name(self, action: str) -> str: ...

    @abstractmethod
    def literal(self, value: object) -> str: ...

    @abstractmethod
    def sequence(self, prefix: str, items: Sequence[str], suffix: str = "") -> str: ...

    @abstractmethod
    def constant(self, name: str, items: Sequence[str]) -> str:
        """The statement binding ``name`` to an immutable sequence of ``items`` (literals)."""

    @abstractmethod
    def steps(self, name: str, items: Sequence[str]) -> str:
        """The statement binding ``name`` to an immutable sequence of ``items``, one a line."""

    @abstractmethod
    def docs(self, lines: Sequence[str]) -> str:
        """A module's documentation (a docstring, or a comment block) made of ``lines``."""

    @abstractmethod
    def inline(self, items: Sequence[str]) -> str:
        """The literal of a sequence of ``items`` on one line (what ``sequence`` writes when it fits)."""

    @abstractmethod
    def index_imports(self, modules: Sequence[str]) -> str:
        """The statements of the index that import ``modules``, with their trailing blank line."""

    @abstractmethod
    def index_list(self, modules: Sequence[str]) -> str:
        """The index's list of the modules (each item on its own line)."""

    def listing(self, prefix: str, items: Sequence[str], suffix: str) -> str:
        """A list literal with one item a line and a trailing comma (stable under formatters)."""
        if not items:
            return prefix + suffix
        return prefix + "\n" + "".join(f"{self.indent}{item},\n" for item in items) + suffix

    def comment(self, text: str) -> str:
        # Everything that reaches a comment is fixed text, validated names, numbers or
        # JSON-escaped ASCII, so a line break here is a bug, not bad input.
        assert not _LINE_BREAKS.intersection(text), text
        return f"{self.comment_prefix} {text}".rstrip()

    def method_problem(self, action: str) -> str | None:
        """Why ``action`` cannot become a method in this language, or None if it can."""
        if not ACTION_NAME.fullmatch(action):
            return "an action name made of ASCII letters, digits and '_', starting with a letter"
        method = self.method_name(action)
        if method in self.reserved:
            return f"an action name that is not reserved in {self.title} ('{method}' is)"
        if method in COP_METHODS:
            return f"an action name other than {sorted(COP_METHODS)} (used by the COP runtime)"
        if method in self.agent_attributes:
            return f"an action name that is not an attribute of the runtime's agent ('{method}' is; rename the action)"
        return None

    def _scalar(self, value: object, true: str, false: str) -> str:
        if isinstance(value, bool):
            return true if value else false
        if isinstance(value, int):
            return str(value)
        if isinstance(value, float) and math.isfinite(value):
            return repr(value)
        if isinstance(value, str):
            return json.dumps(value, ensure_ascii=True)
        raise TypeError(f"no {self.title} literal for {value!r}")

    def _fits(self, line: str) -> bool:
        return len(line) <= self.line_length


class Python(Language):
    name = "py"
    title = "Python"
    extension = ".py"
    index_file = "__init__.py"
    support_files = ()  # the modules import autocop_cli.execution
    install_all = "install_all(agent)"
    comment_prefix = "#"
    line_length = 88
    indent = "    "
    reserved = PY_RESERVED
    agent_attributes = PY_AGENT_ATTRIBUTES
    null = "None"

    def method_name(self, action: str) -> str:
        return snake_case(action)

    def literal(self, value: object) -> str:
        return self._scalar(value, "True", "False")

    def inline(self, items: Sequence[str]) -> str:
        """A tuple of ``items`` on one line."""
        return "(" + ", ".join(items) + ("," if len(items) == 1 else "") + ")"

    def sequence(self, prefix: str, items: Sequence[str], suffix: str = "") -> str:
        """``prefix`` + a tuple of ``items`` + ``suffix``, split one item a line when too long."""
        line = f"{prefix}{self.inline(items)}{suffix}"
        if self._fits(line):
            return line
        body = "".join(f"{self.indent}{item},\n" for item in items)
        return f"{prefix}(\n{body}){suffix}"

    def constant(self, name: str, items: Sequence[str]) -> str:
        return self.sequence(f"{name} = ", items)

    def steps(self, name: str, items: Sequence[str]) -> str:
        return self.listing(f"{name} = (", items, ")")

    def docs(self, lines: Sequence[str]) -> str:
        # Lines are validated names, numbers and fixed text: nothing can close the docstring.
        assert not any('""' in line or "\\" in line for line in lines), lines
        body = "\n".join(lines)
        return f'"""{body}\n"""' if len(lines) > 1 else f'"""{body}"""'

    def index_imports(self, modules: Sequence[str]) -> str:
        return "".join(f"from . import {module}\n" for module in modules) + ("\n" if modules else "")

    def index_list(self, modules: Sequence[str]) -> str:
        return self.listing("MODULES = [", modules, "]")


class JavaScript(Language):
    name = "js"
    title = "JavaScript"
    extension = ".js"
    index_file = "index.js"
    # steps.js: runSteps (Context Traits has no library of autocop's); package.json: "type":
    # "commonjs", or a program whose package.json says "type": "module" reads the modules as ES
    # modules, in which require is not defined
    support_files = ("steps.js", "package.json")
    install_all = "installAll(agent)"
    comment_prefix = "//"
    line_length = 80
    indent = "  "
    reserved = JS_RESERVED
    # What a generated option reads on the agent between its steps (steps.js): a method of one of
    # these names could not be beside it (an action "state" made every option stop at step 1).
    agent_attributes = frozenset({"state", "interruptible", "worthContinuing"})
    null = "null"

    def method_name(self, action: str) -> str:
        return camel_case(action)

    def method_problem(self, action: str) -> str | None:
        problem = super().method_problem(action)
        if problem is None and self.method_name(action) == "then":
            # An object with a then() method is a thenable: a program that awaits its agent, or
            # returns it from an async function, would call the action and never get the agent.
            return "an action name other than 'then' (an agent with a then() method is a thenable: awaiting it calls it)"
        return problem

    def literal(self, value: object) -> str:
        if isinstance(value, int) and not isinstance(value, bool) and abs(value) > 2**53 - 1:
            raise ValueError(f"{value} is not exactly representable as a JavaScript number")
        return self._scalar(value, "true", "false")

    def inline(self, items: Sequence[str]) -> str:
        """An array of ``items`` on one line."""
        return "[" + ", ".join(items) + "]"

    def sequence(self, prefix: str, items: Sequence[str], suffix: str = "") -> str:
        """``prefix`` + an array of ``items`` + ``suffix``, split one item a line when too long."""
        line = f"{prefix}{self.inline(items)}{suffix}"
        if self._fits(line):
            return line
        body = "".join(f"{self.indent}{item},\n" for item in items)
        return f"{prefix}[\n{body}]{suffix}"

    def constant(self, name: str, items: Sequence[str]) -> str:
        return self.sequence(f"const {name} = Object.freeze(", items, ");")

    def steps(self, name: str, items: Sequence[str]) -> str:
        # frozenSteps (steps.js) freezes each step and its expected state too, as Python's tuples are
        return self.listing(f"const {name} = frozenSteps([", items, "]);")

    def docs(self, lines: Sequence[str]) -> str:
        return "\n".join(self.comment(line) for line in lines)

    def index_imports(self, modules: Sequence[str]) -> str:
        return ""  # CommonJS: the list itself requires the modules

    def index_list(self, modules: Sequence[str]) -> str:
        return self.listing("const modules = [", [f'require("./{m}")' for m in modules], "];")


LANGUAGES: dict[str, Language] = {language.name: language for language in (Python(), JavaScript())}
