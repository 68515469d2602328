"""Code generation (docs/commands/generate.md): adaptations -> model -> Jinja render of Python and JS modules.

``generate(adaptations_file, lang, out_dir=None)`` is the whole stage: ``read_source`` parses
the input (``learning.read_adaptations``), ``plan`` checks it against the target language and
decides every name, literal and line, and ``render`` fills the templates.
"""

from autocop_cli.codegen.languages import LANGUAGES, Language, camel_case, snake_case
from autocop_cli.codegen.plan import GENERATED_MARK, Plan, plan
from autocop_cli.codegen.render import GenerateResult, default_output_dir, generate, render
from autocop_cli.codegen.source import Source, read_source


def method_name(action: str, lang: str) -> str:
    """The method an agent must have for ``action`` in ``lang``: ``steer_left`` / ``steerLeft``."""
    return LANGUAGES[lang].method_name(action)


__all__ = [
    "GENERATED_MARK",
    "LANGUAGES",
    "GenerateResult",
    "Language",
    "Plan",
    "Source",
    "camel_case",
    "default_output_dir",
    "generate",
    "method_name",
    "plan",
    "read_source",
    "render",
    "snake_case",
]
