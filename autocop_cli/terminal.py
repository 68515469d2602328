"""What the ``autocop`` command shows on a terminal: progress bars (Rich) and quiet mode.

A long command reports its progress through a callback; ``Terminal.progress`` turns the callback
into a Rich progress bar on stderr, with the rate and the time left, but only when stderr is a
terminal, ``--quiet`` is off, and the work has gone on for a second (a command that finishes
sooner shows none). Piped or redirected, a command prints exactly what it printed before: its
results on stdout, warnings and errors on stderr. Rich is imported only once a bar is shown.
"""

from __future__ import annotations

import re
import sys
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

SHOW_AFTER_SECONDS = 1.0  # a bar appears only once the work has lasted this long
# A library warning or error names the parameter a caller can give (``max_ticks=N``); the command
# says its option instead (``--max-ticks N``).
OPTION_OF = {
    "max_ticks=N": "--max-ticks N", "decisions=N": "--decisions N", "episodes=N": "--episodes N",
    "steps=N": "--ticks N", "sim=SIM": "--sim SIM", "qtable=FILE": "--qtable FILE",
    "goal_states=[STATE, ...]": "--goal-state V1,V2,...", "interrupt=False": "--no-interrupt",
}
_PARAMETER = re.compile(r"(?<![\w-])(" + "|".join(map(re.escape, OPTION_OF)) + r")(?![\w,])")


def in_options(text: str) -> str:
    """``text`` with each parameter it advises (``max_ticks=N``) as the command's option (``--max-ticks N``)."""
    return _PARAMETER.sub(lambda found: OPTION_OF[found[1]], text)


class Terminal:
    def __init__(self, quiet: bool = False, *, results_on_stderr: bool = False) -> None:
        self.quiet = quiet
        self.interactive = not quiet and sys.stderr.isatty()
        self.results_on_stderr = results_on_stderr  # stdout carries a file (an output given as -)

    def say(self, text: str) -> None:
        """A result line on stdout, or stderr when stdout carries a file (nothing with ``--quiet``)."""
        if not self.quiet:
            print(text, file=sys.stderr if self.results_on_stderr else sys.stdout, flush=True)

    def note(self, text: str) -> None:
        """A line about the work on stderr (nothing with ``--quiet``)."""
        if not self.quiet:
            print(text, file=sys.stderr, flush=True)

    def warn(self, text: str) -> None:
        """A warning on stderr, shown even with ``--quiet``."""
        print(f"warning: {in_options(text)}", file=sys.stderr, flush=True)

    @contextmanager
    def progress(self, label: str, total: float | None, unit: str) -> Iterator[Callable[..., None] | None]:
        """``with terminal.progress("learning", 8000, "decisions") as update:`` gives a callback
        ``update(done, total=None)`` (the amount done so far, and the whole when the work knows it
        better), or None when no bar can be shown, so a library call can skip its reports: pass
        it as the call's ``progress``."""
        with self.stages((label, total, unit)) as (update,):
            yield update

    @contextmanager
    def stages(self, *stages: tuple[str, float | None, str]) -> Iterator[tuple[Callable[..., None] | None, ...]]:
        """``progress`` for the stages of one piece of work, one bar after another (learning, then
        the gate): a callback per ``(label, total, unit)``; a stage's first report ends the bar
        of the stage before, full, and its own bar appears once it has gone on for a second."""
        if not self.interactive:
            yield (None,) * len(stages)
            return
        current: list[_LazyBar] = []  # the stage that reported last

        def reporter(bar: _LazyBar) -> Callable[..., None]:
            def update(done: float, total: float | None = None) -> None:
                if not current or current[-1] is not bar:
                    if current:
                        current[-1].finish()
                    current.append(bar)
                    bar.started = time.perf_counter()
                bar.update(done, total)

            return update

        try:
            yield tuple(reporter(_LazyBar(*stage)) for stage in stages)
        finally:
            if current:
                current[-1].finish()


class _LazyBar:
    """A Rich bar that starts on the first update after ``SHOW_AFTER_SECONDS``."""

    def __init__(self, label: str, total: float | None, unit: str) -> None:
        self.label, self.total, self.unit = label, total, unit
        self.started = time.perf_counter()
        self.progress: Any = None
        self.task: Any = None
        self.done = 0.0

    def update(self, done: float, total: float | None = None) -> None:
        self.done = done
        if total is not None:
            self.total = total
        if self.progress is None:
            if time.perf_counter() - self.started < SHOW_AFTER_SECONDS:
                return
            self._start()
        self.progress.update(self.task, completed=done, total=self.total)

    def _start(self) -> None:
        from rich.console import Console
        from rich.progress import (
            BarColumn, MofNCompleteColumn, Progress, ProgressColumn, TextColumn, TimeElapsedColumn, TimeRemainingColumn,
        )
        from rich.text import Text

        unit = self.unit

        class RateColumn(ProgressColumn):
            """The rate in the work's own unit: '12,345 ticks/s'."""

            def render(self, task: Any) -> Text:
                speed = task.finished_speed or task.speed
                per = f" {unit}/s" if unit else "/s"
                return Text("" if speed is None else f"{speed:,.0f}{per}", style="progress.data.speed")

        self.progress = Progress(
            TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), RateColumn(),
            TimeElapsedColumn(), TextColumn("eta"), TimeRemainingColumn(),
            console=Console(file=sys.stderr), transient=False,
        )
        self.progress.start()
        self.task = self.progress.add_task(self.label, total=self.total, completed=self.done)

    def finish(self) -> None:
        if self.progress is None:
            return
        if self.total is not None and sys.exc_info()[0] is None:
            self.progress.update(self.task, completed=self.total)
        self.progress.stop()

