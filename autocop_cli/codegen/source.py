"""The input of code generation: an ``adaptations.yaml`` read by ``learning.read_adaptations``,
with its path, so that a value the generator rejects is reported by file, line and field.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import yaml

from autocop_cli.errors import InputError
if TYPE_CHECKING:
    from autocop_cli.learning import AdaptationsFile

FieldPath = tuple[str | int, ...]  # ("adaptations", 2, "actions", 0)


@dataclass(frozen=True)
class Source:
    path: Path
    document: AdaptationsFile

    @property
    def sim(self) -> str | None:
        return None if self.document.sim is None else self.document.sim["sim"]

    def error(self, expected: str, where: FieldPath, got: object = None) -> InputError:
        """An error about the value at ``where``, naming its line in the file."""
        return InputError(
            str(self.path), expected, line=line_of(self.path, where), field=field_name(where), got=got
        )


def read_source(path: str | os.PathLike[str]) -> Source:
    # Imported here: the runtime imports codegen's naming rules, not the learner's reader.
    from autocop_cli.learning import read_adaptations

    return Source(Path(path), read_adaptations(path))


def field_name(where: FieldPath) -> str:
    """``("adaptations", 2, "actions", 0)`` -> ``adaptations[2].actions[0]``."""
    text = ""
    for key in where:
        text += f"[{key}]" if isinstance(key, int) else (f".{key}" if text else key)
    return text


def line_of(path: str | os.PathLike[str], where: FieldPath) -> int | None:
    """The 1-based line of the value at ``where`` in a YAML file, or None if it is not found.

    Only called to report an error, so the file is parsed again, node by node.
    """
    try:
        with open(path, encoding="utf-8") as handle:
            node = yaml.compose(handle, Loader=yaml.SafeLoader)
    except (OSError, yaml.YAMLError, UnicodeDecodeError):
        return None
    line = None
    for key in where:
        if isinstance(node, yaml.MappingNode) and isinstance(key, str):
            node = next((value for name, value in node.value if name.value == key), None)
        elif isinstance(node, yaml.SequenceNode) and isinstance(key, int) and key < len(node.value):
            node = node.value[key]
        else:
            node = None
        if node is None:
            break
        line = node.start_mark.line + 1
    return line
