"""What each target language allows: method names, reserved words, literals, comments, layout.

Trace contents are untrusted (docs/commands/generate.md). Every piece of trace text that reaches generated code
passes through here: an action becomes a method name only if it is a plain ASCII identifier that
is not reserved in the target language (the rule is ``naming.MethodNames``, which ``record`` and
``mine`` warn by), and every other value is written as a literal by
``literal`` (numbers, booleans, and strings JSON-escaped to ASCII, which is valid in both
languages). Layout decisions (where a sequence is split over lines) are made here too, so that
the output is formatted by construction: black's style for Python, prettier's for JavaScript.
"""

from __future__ import annotations

import json
import math
from abc import ABC, abstractmethod
from collections.abc import Sequence

from autocop_cli.errors import AutocopError
from autocop_cli.naming import METHOD_NAMES, MethodNames

_LINE_BREAKS = frozenset("\r\n\x0b\x0c\x1c\x1d\x1e\x85\u2028\u2029")


class Language(ABC):
    """A target language. Subclasses fill in the rules; the planner only calls these methods."""

    name: str
    title: str
    extension: str
    index_file: str
    support_files: tuple[str, ...]  # fixed files the modules need beside them (a template each)
    install_all: str
    uninstall_all: str
    comment_prefix: str
    line_length: int
    indent: str
    names: MethodNames  # how it names the method of an action, and which it cannot name
    null: str  # the literal of no value

    def method_name(self, action: str) -> str:
        return self.names.method_name(action)

    def method_problem(self, action: str) -> str | None:
        """Why ``action`` cannot become a method in this language, or None if it can."""
        return self.names.method_problem(action)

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

    def _scalar(self, value: object, true: str, false: str) -> str:
        # A subclass's own repr is not the number's: NumPy's float64 (a float) writes
        # np.float64(2.0), an IntEnum its member's name; the base class's repr is.
        if isinstance(value, bool):
            return true if value else false
        if isinstance(value, int):
            return int.__repr__(value)
        if isinstance(value, float) and math.isfinite(value):
            return float.__repr__(value)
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
    uninstall_all = "uninstall_all(agent)"
    comment_prefix = "#"
    line_length = 88
    indent = "    "
    names = METHOD_NAMES["py"]
    null = "None"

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
    uninstall_all = "uninstallAll(agent)"
    comment_prefix = "//"
    line_length = 80
    indent = "  "
    names = METHOD_NAMES["js"]
    null = "null"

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


def language_named(lang: str | Language) -> Language:
    """The target language ``lang`` names ("py", "js"; a ``Language`` as it is), else one error line."""
    if isinstance(lang, Language):
        return lang
    if lang not in LANGUAGES:
        raise AutocopError(f"unknown language {lang!r}: expected one of {', '.join(LANGUAGES)}")
    return LANGUAGES[lang]
