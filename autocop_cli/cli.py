"""The ``autocop`` command: a thin layer over the library.

Each command parses its options and calls one library function; heavy modules (numpy, the
simulators, jinja2) are imported inside the commands so that ``autocop --help`` stays fast.
Errors caused by the input are printed as one line, ``error: ...``, with exit status 1.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Optional

import typer

from autocop_cli.errors import AutocopError

app = typer.Typer(
    name="autocop",
    help=(
        "Learn context-oriented adaptations from execution traces (Auto-COP): record a trace, "
        "mine the action sequences that reach the goal, learn which one is best in each state, "
        "and generate COP adaptations that a running system loads."
    ),
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,
)


def main() -> None:
    try:
        app()
    except AutocopError as exc:
        print(f"error: {exc}", file=sys.stderr)
        raise SystemExit(1) from None
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        raise SystemExit(130) from None


def _print_version(value: bool) -> None:
    if value:
        from autocop_cli import __version__

        typer.echo(f"autocop {__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    version: bool = typer.Option(
        False, "--version", callback=_print_version, is_eager=True, help="Print the version and exit."
    ),
) -> None:
    """Learn context-oriented adaptations from execution traces (Auto-COP)."""


# ---- commands ------------------------------------------------------------------------------
# One function per command, in pipeline order: record, mine, learn, generate, run, evaluate,
# online, demo. Each parses options and calls one library function.
