"""Ctrl-C held back while CPython could lose it: during imports.

CPython can drop a ``KeyboardInterrupt`` raised inside an import (in importlib's weakref
callbacks, in an ABC's ``__subclasscheck__`` called from C): the program then goes on as if
Ctrl-C had not been pressed, or dies of SIGINT at exit. Before the ``autocop`` command's own
handler is in place, a Ctrl-C raised in the middle of an import is a traceback. Held back
(SIGINT blocked), the signal stays pending and arrives when it is released, in autocop's code,
where it ends the command with ``interrupted``. Where the platform has no signal masks
(Windows), nothing is held.
"""

from __future__ import annotations

# The C module, loaded with Python: importing `signal` builds its enums for some milliseconds,
# during which a Ctrl-C of the starting command would not yet be held back.
import _signal
import os
import sys
from collections.abc import Iterator
from contextlib import contextmanager


def hold() -> set[int] | None:
    """Block SIGINT; the signal mask to give back to ``release`` (None: nothing was held)."""
    if not hasattr(_signal, "pthread_sigmask"):
        return None
    return _signal.pthread_sigmask(_signal.SIG_BLOCK, {_signal.SIGINT})


def release(previous: set[int] | None) -> None:
    """Restore the signal mask ``hold`` returned: a Ctrl-C pressed meanwhile arrives now."""
    if previous is not None:
        _signal.pthread_sigmask(_signal.SIG_SETMASK, previous)


@contextmanager
def held() -> Iterator[None]:
    """SIGINT held back for the ``with`` block."""
    previous = hold()
    try:
        yield
    finally:
        release(previous)


def end_at_interrupt() -> None:
    """From now on a Ctrl-C ends the process at once, status 130, without a traceback: for the
    wait at exit for a thread something left running, once the command is done. (Python's own
    handler would print an ignored ``KeyboardInterrupt`` from its shutdown; after a Ctrl-C that
    ended the command, SIGINT is ignored, and the wait could not be stopped at all.)"""

    def end(signum: int, frame: object) -> None:
        for stream in (sys.stdout, sys.stderr):
            try:
                stream.flush()
            except (OSError, ValueError):  # (closed, or a reader gone)
                pass
        os._exit(130)

    _signal.signal(_signal.SIGINT, end)
    if hasattr(_signal, "pthread_sigmask"):  # (the command's end held it back)
        _signal.pthread_sigmask(_signal.SIG_UNBLOCK, {_signal.SIGINT})
