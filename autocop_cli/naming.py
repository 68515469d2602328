"""Names derived from states: the context of an adaptation is named after the state it adapts.

``(60, 0, 1)`` becomes ``Context_60_0_1`` and ``(2, 3, False)`` becomes ``Context_2_3_false``
(the paper's ``Context6001`` is ambiguous: 6001 could be (600, 1) or (60, 0, 1)). A negative
integer is written with an ``m`` (``-1`` -> ``m1``). A string value must be made of ASCII letters
and digits only, so that the name is a valid identifier in Python and JavaScript; anything else
is refused here, before it can reach generated code. A name is at most ``MAX_NAME_LENGTH``
characters, so that the module named after it is a valid file name on every system.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from autocop_cli.errors import AutocopError, short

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
            f"state {short(list(state))} cannot name a context: expected a name of at most "
            f"{MAX_NAME_LENGTH} characters, got {len(name)}"
        )
    return name


def text_problem(exc: UnicodeEncodeError) -> str:
    """What is wrong with a name that cannot be written as UTF-8 (a lone surrogate, which a
    ``\\udc80`` escape in a JSON or YAML file can make)."""
    return f"the name {short(exc.object)} is not valid Unicode text (a lone surrogate at {exc.start})"



def variation_name(context: str) -> str:
    return VARIATION_PREFIX + context


def is_context_name(token: str) -> bool:
    """Whether an action token in a trace names an executed adaptation (options within options)."""
    return token.startswith(CONTEXT_PREFIX)
