"""The one error type a user sees: a message naming the file, line and field at fault."""

from __future__ import annotations


class AutocopError(Exception):
    """An error caused by the user's input or setup, reported as one line without a traceback."""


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
        what = f"field '{field}': " if field is not None else ""
        tail = "" if got is None else f", got {_short(got)}"
        super().__init__(f"{where}: {what}expected {expected}{tail}")


def _short(value: object, limit: int = 60) -> str:
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."
