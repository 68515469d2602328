"""The input of code generation: an ``adaptations.yaml`` read by ``learning.read_adaptations``,
with its path, so that a value the generator rejects is reported by file, line and field.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from autocop_cli.errors import InputError
from autocop_cli.fileio import field_name, line_of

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
