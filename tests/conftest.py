"""What every test shares: it starts with the Ctrl-C handler the one before it started with."""

import signal

import pytest


@pytest.fixture(autouse=True)
def _ctrl_c_handler_restored():
    """`autocop online` run in-process (the CLI tests) ignores Ctrl-C once its files are written,
    until the process exits, and leaves it so in pytest's process. The child processes of later
    tests inherit an ignored SIGINT and cannot be interrupted: run after `tests/test_online.py`,
    the Ctrl-C tests of `tests/test_cli.py` failed (the children never saw their Ctrl-C)."""
    previous = signal.getsignal(signal.SIGINT)
    yield
    signal.signal(signal.SIGINT, previous)
