"""Code generation (docs/commands/generate.md): adaptations -> model -> Jinja render of Python and JS modules.

``generate(adaptations_file, lang, out_dir=None)`` is the whole stage: ``read_source`` parses
the input (``learning.read_adaptations``), ``plan`` checks it against the target language and
decides every name, literal and line, and ``render`` fills the templates.

The runtime imports ``codegen.languages`` for the method-naming rule, which runs this file: the
planner and the renderer are imported when one of their names is first asked for, so that
``autocop run`` does not load them (docs/startup.md).
"""

from __future__ import annotations

import importlib
from typing import Any

from autocop_cli.codegen.languages import LANGUAGES, Language, language_named
from autocop_cli.errors import AutocopError
from autocop_cli.naming import camel_case, snake_case

_GENERATOR = {  # name -> the module that defines it
    "GENERATED_MARK": "planning", "Plan": "planning", "plan": "planning",
    "GenerateResult": "rendering", "check_replaceable": "rendering",
    "default_output_dir": "rendering", "generate": "rendering", "render": "rendering",
    "Source": "source", "read_source": "source",
}  # fmt: skip


def __getattr__(name: str) -> Any:
    if name not in _GENERATOR:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(f"{__name__}.{_GENERATOR[name]}"), name)
    globals()[name] = value  # asked once
    return value


def method_name(action: str, lang: str) -> str:
    """The method an agent must have for ``action`` in ``lang``: ``steer_left`` / ``steerLeft``.
    An action that cannot be a method there (``steer-left``, a reserved word) is one error line,
    as ``generate`` says it."""
    language = language_named(lang)
    problem = language.method_problem(action)
    if problem is not None:
        raise AutocopError(f"action {action!r} cannot be a {language.title} method: expected {problem}")
    return language.method_name(action)


__all__ = [
    "GENERATED_MARK",
    "LANGUAGES",
    "GenerateResult",
    "Language",
    "Plan",
    "Source",
    "camel_case",
    "check_replaceable",
    "default_output_dir",
    "generate",
    "method_name",
    "plan",
    "read_source",
    "render",
    "snake_case",
]
