"""The one error type a user sees: a message naming the file, line and field at fault; and the
one warning category autocop's functions warn with when their caller gave no callback."""

from __future__ import annotations

import errno
import os
import sys
import warnings


class AutocopError(Exception):
    """An error caused by the user's input or setup, reported as one line without a traceback."""


class AutocopWarning(UserWarning):
    """What a library function tells when its caller gave no ``on_warning``/``on_problem``: a gap
    in a trace, an action generated code could not call, an episode that may never end. The
    command-line tool passes its own callback, which prints ``warning: ...``."""


_PACKAGE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "")


def warn(message: str, category: type[AutocopWarning] = AutocopWarning) -> None:
    """The default of every ``on_warning``/``on_problem`` callback: ``warnings.warn`` with
    ``AutocopWarning`` (a caller passes ``None`` to hear nothing), attributed to the line of the
    caller's program that called into autocop, as Python shows a warning, not to autocop's own."""
    frame, level = sys._getframe(1), 2
    while frame is not None and frame.f_code.co_filename.startswith(_PACKAGE):
        frame, level = frame.f_back, level + 1
    warnings.warn(message, category, stacklevel=level)


def ignore(message: str) -> None:
    """What a callback given as ``None`` becomes: nothing is heard."""


class InputError(AutocopError):
    """A value read from a file that is not what was expected.

    The message reads ``FILE:LINE: field 'FIELD': expected EXPECTED, got GOT``; any part that
    is unknown is left out.
    """

    def __init__(
        self,
        path: str,
        expected: str,
        *,
        line: int | None = None,
        field: str | None = None,
        got: object = None,
    ) -> None:
        self.path = str(path)
        self.line = line
        self.field = field
        self.expected = expected
        self.got = got
        where = self.path if line is None else f"{self.path}:{line}"
        what = f"field '{_printable(field)}': " if field is not None else ""
        tail = "" if got is None else f", got {short(got)}"
        super().__init__(f"{where}: {what}expected {expected}{tail}")


def _printable(name: str, limit: int = 80) -> str:
    """A field name from a file, on one line and cut to ``limit`` characters."""
    name = name if len(name) <= limit else name[: limit - 3] + "..."
    return name if name.isprintable() else name.encode("unicode_escape").decode("ascii")


def short(value: object, limit: int = 60) -> str:
    """``repr(value)`` cut to ``limit`` characters, built only as far as it is shown: a value
    read from a hostile file may be huge (or share parts, as YAML aliases do)."""
    parts: list[str] = []
    budget = [limit + 1]

    def put(text: str) -> None:
        parts.append(text[: budget[0]])
        budget[0] -= len(parts[-1])

    def walk(item: object) -> None:
        if budget[0] <= 0:
            return
        if isinstance(item, (list, tuple, dict)):
            opening, closing = {list: "[]", tuple: "()", dict: "{}"}.get(type(item), "[]")
            put(opening)
            pairs = item.items() if isinstance(item, dict) else ((None, v) for v in item)
            for i, (key, member) in enumerate(pairs):
                if budget[0] <= 0:
                    return
                if i:
                    put(", ")
                if isinstance(item, dict):
                    walk(key)
                    put(": ")
                walk(member)
            if type(item) is tuple and len(item) == 1:
                put(",")  # (2,), as repr writes a tuple of one
            put(closing)
        elif isinstance(item, str):
            put(repr(item[: budget[0]]) if len(item) > budget[0] else repr(item))
        elif isinstance(item, int) and not isinstance(item, bool) and item.bit_length() > 4 * limit:
            put(f"<an integer of {item.bit_length()} bits>")
        else:
            put(repr(item)[: budget[0]])

    walk(value)
    text = "".join(parts)
    return text if len(text) <= limit else text[: limit - 3] + "..."


DISK_REFUSED = frozenset({errno.ENOSPC, errno.EDQUOT, errno.EFBIG})  # full, over quota, too large


def refused_write(exc: BaseException, path: str | os.PathLike[str], kept: bool) -> AutocopError | None:
    """The error line for a write to ``path`` the disk refused (``exc`` an ``OSError`` of
    ``DISK_REFUSED``, which names no file), or None for any other error. ``kept``: the file
    before the write is still there, as it was (a write through a temporary file)."""
    if not (isinstance(exc, OSError) and exc.errno in DISK_REFUSED and exc.filename is None):
        return None
    tail = "; what was there before is as it was" if kept else ""
    return AutocopError(f"{path}: {os.strerror(exc.errno)} while writing it{tail}")
