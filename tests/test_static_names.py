"""Every global name a function of autocop refers to is defined in its module (or a builtin).

Python finds an undefined name only when the line runs, and the lines that run least are the
ones that say what went wrong: a warning of ``learn`` referred to ``state_text`` without
importing it, and a user met "internal error (NameError ...)" instead of the warning. This test
reads each module's symbol table, as a linter would, without running it."""

from __future__ import annotations

import ast
import builtins
import symtable
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "autocop_cli"
MODULE_ATTRIBUTES = {"__file__", "__name__", "__doc__", "__spec__", "__path__", "__loader__", "__package__"}


def defined_in(tree: ast.Module, table: symtable.SymbolTable) -> set[str]:
    """The names a module binds anywhere at its top (imports, definitions, assignments) or
    declares ``global`` in a function."""
    names = {symbol.get_name() for symbol in table.get_symbols() if symbol.is_assigned() or symbol.is_imported()}
    for node in ast.walk(tree):
        if isinstance(node, ast.Global):
            names.update(node.names)
    return names


def undefined_globals(path: Path) -> list[str]:
    """``scope: name`` for each global name a scope of the module refers to and nothing defines."""
    source = path.read_text(encoding="utf-8")
    table = symtable.symtable(source, str(path), "exec")
    known = defined_in(ast.parse(source), table) | set(dir(builtins)) | MODULE_ATTRIBUTES
    found = []
    scopes = [table]
    while scopes:
        scope = scopes.pop()
        scopes.extend(scope.get_children())
        for symbol in scope.get_symbols():
            is_global = symbol.is_global() if scope.get_type() != "module" else not symbol.is_assigned()
            if is_global and symbol.is_referenced() and symbol.get_name() not in known:
                found.append(f"{scope.get_name()}: {symbol.get_name()}")
    return sorted(found)


@pytest.mark.parametrize("path", sorted(PACKAGE.rglob("*.py")), ids=lambda p: str(p.relative_to(PACKAGE)))
def test_every_global_name_a_module_refers_to_is_defined(path):
    assert undefined_globals(path) == []


def test_the_check_finds_a_name_used_and_never_imported(tmp_path):
    module = tmp_path / "module.py"
    module.write_text("from json import dumps\n\n\ndef warn(state):\n    return dumps(state) + state_text(state)\n")
    assert undefined_globals(module) == ["warn: state_text"]
