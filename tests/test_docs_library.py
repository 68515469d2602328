"""The Python shown in docs/library.md names the library as it is.

Its ```python blocks are sketches of the API (some lean on names the page explains, some would
run for minutes), so they are not run. Each is checked instead: it parses, every name it imports
exists, and every call of an imported function or class (``sims.make(...)``, ``LearnParams(...)``)
binds to that callable's signature with the arguments and keywords shown. A renamed function,
a keyword dropped or a positional argument too many fails here, naming the page's line.
"""

from __future__ import annotations

import ast
import importlib
import inspect
import re
from pathlib import Path

import pytest

PAGE = Path(__file__).resolve().parents[1] / "docs" / "library.md"
BLOCK = re.compile(r"^```python\n(.*?)^```", re.S | re.M)


def blocks() -> list[tuple[int, str]]:
    """(line of the block's first line of code, code) for each block of the page."""
    text = PAGE.read_text(encoding="utf-8")
    return [(text.count("\n", 0, found.start(1)) + 1, found.group(1)) for found in BLOCK.finditer(text)]


def resolve(node: ast.expr, names: dict[str, object]) -> object | None:
    """The object a call's function names: an imported name, or attributes of one (None: another
    value, such as a result the sketch made)."""
    if isinstance(node, ast.Name):
        return names.get(node.id)
    if isinstance(node, ast.Attribute):
        owner = resolve(node.value, names)
        return None if owner is None else getattr(owner, node.attr, AttributeError(node.attr))
    return None


def problems(first_line: int, code: str) -> list[str]:
    tree = ast.parse(code)
    names: dict[str, object] = {}
    found: list[str] = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            module = importlib.import_module(node.module)
            for alias in node.names:
                try:  # a name, or a submodule (``from autocop_cli import sims``)
                    names[alias.asname or alias.name] = getattr(module, alias.name, None) or importlib.import_module(
                        f"{node.module}.{alias.name}")
                except ImportError:
                    found.append(f"line {first_line + node.lineno - 1}: {node.module} has no {alias.name}")
        elif isinstance(node, ast.Import):
            for alias in node.names:
                names[alias.asname or alias.name.split(".")[0]] = importlib.import_module(alias.name.split(".")[0])
    for node in ast.walk(tree):
        if not isinstance(node, ast.Call):
            continue
        line = first_line + node.lineno - 1
        target = resolve(node.func, names)
        if isinstance(target, AttributeError):
            found.append(f"line {line}: {ast.unparse(node.func)}: no attribute {target}")
            continue
        if target is None or not callable(target) or inspect.ismodule(target):
            continue
        if any(isinstance(arg, ast.Starred) for arg in node.args) or any(kw.arg is None for kw in node.keywords):
            continue
        try:
            signature = inspect.signature(target)
        except (TypeError, ValueError):  # a builtin without one
            continue
        try:
            signature.bind(*node.args, **{kw.arg: kw.value for kw in node.keywords})
        except TypeError as refused:
            found.append(f"line {line}: {ast.unparse(node)[:80]}: {refused}")
    return found


@pytest.mark.parametrize("first_line, code", blocks(), ids=lambda value: str(value) if isinstance(value, int) else "")
def test_a_library_sketch_names_what_the_library_has(first_line, code):
    assert problems(first_line, code) == []


def test_the_check_finds_a_renamed_function_a_dropped_keyword_and_an_argument_too_many():
    code = ("from autocop_cli.record import record, recorder\n"
            "from autocop_cli import sims\n"
            "record('driving', 'w.jsonl', episodes=600, speed=3)\n"
            "sims.make('driving', None, traffic=False)\n"
            "sims.maker('driving')\n"
            "sims.make()\n")
    found = problems(10, code)
    assert [entry.split(":")[0] for entry in found] == ["line 10", "line 12", "line 14", "line 15"], found
    assert "has no recorder" in found[0] and "'speed'" in found[1]
