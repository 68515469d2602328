"""What crash-consistency costs: manifests, checkpoints, the child-process import, the clocks.

    python benchmarks/generation_overhead.py [--steps N] [--repeats R]

Two jobs, each timed as it is and with those safeguards switched off (monkeypatched away in this
process), interleaved, best of R:

* ``autocop run`` (the library call, ``--steps N`` decisions of the driving simulator on the
  committed ``generated/driving``): the manifest check when the folder is opened, every module
  imported first in a child process, the option clock (a timer signal, two counter increments
  per adaptation) and the tick budget of the action methods;
* the online loop (``--steps N`` ticks): the trace flushed every batch, the manifest after every
  batch that changed a module, the checkpoints (the start, every 10 s, the end: the learned
  files, the loop's state for ``--resume``), the locks.

Target: the extra cost below 5 % of each, per tick, in CPU time of the process (on a shared
machine the wall time of a 1-second job varies by more than that from one run to the next; it
is printed beside, and it also holds what the file system spends on the renames).
"""

from __future__ import annotations

import argparse
import importlib
import shutil
import tempfile
import time
from contextlib import ExitStack, contextmanager
from pathlib import Path
from unittest import mock

from autocop_cli import online as online_module
from autocop_cli.runtime.control import run
from autocop_cli.traces import TraceWriter

ROOT = Path(__file__).resolve().parent.parent
# the modules (autocop_cli.runtime exports functions of the same names)
actuator, control, loader = (importlib.import_module(f"autocop_cli.runtime.{name}") for name in ("actuator", "control", "loader"))


class _NoClock(control.OptionClock):
    def __enter__(self) -> control.OptionClock:
        return self


@contextmanager
def bare_run():
    """``run`` without the manifest check, the child-process import, the clock and the budget."""
    def perform(index: int, name: str):
        def act(self) -> None:
            self.act(index)
        act.__name__ = name
        return act

    with ExitStack() as stack:
        stack.enter_context(mock.patch.object(loader, "check_manifest", lambda folder: None))
        stack.enter_context(mock.patch.object(loader, "_import_in_child", lambda modules, timeout: {}))
        stack.enter_context(mock.patch.object(control, "OptionClock", _NoClock))
        stack.enter_context(mock.patch.object(actuator, "_action_method", perform))
        stack.enter_context(mock.patch.dict(actuator._CLASSES, clear=True))  # agents made again
        yield


@contextmanager
def bare_online():
    """The online loop without manifests, checkpoints (but the final files) and per-batch flushes."""
    real_checkpoint = online_module._Loop._checkpoint

    def final_only(self, writer, *, final=False):
        if final:
            return real_checkpoint(self, writer, final=True)
        return None

    class AtTheEnd(TraceWriter):  # the trace written to a temporary file, renamed at the end
        def __init__(self, path, header, **ignored) -> None:
            super().__init__(path, header)

    with ExitStack() as stack:
        stack.enter_context(mock.patch.object(online_module._Generation, "commit", lambda self, *a, **k: None))
        stack.enter_context(mock.patch.object(online_module._Loop, "_checkpoint", final_only))
        stack.enter_context(mock.patch.object(online_module, "TraceWriter", AtTheEnd))
        yield


def best_of(repeats: int, jobs: dict) -> dict:
    """Per job, the best (wall seconds, CPU seconds of this process) of ``repeats`` runs."""
    best = {name: (float("inf"), float("inf")) for name in jobs}
    for _ in range(repeats):
        for name, job in jobs.items():  # interleaved: a drift of the machine touches both alike
            wall, cpu = time.perf_counter(), time.process_time()
            job()
            wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
            best[name] = (min(best[name][0], wall), min(best[name][1], cpu))
    return best


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=100_000)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    folder = Path(tempfile.mkdtemp(prefix="autocop-generation-bench-"))
    try:
        generated = folder / "driving"
        shutil.copytree(ROOT / "generated" / "driving", generated)

        def run_job() -> None:
            run("driving", generated, decisions=args.steps, seed=0)

        def bare_run_job() -> None:
            with bare_run():
                run("driving", generated, decisions=args.steps, seed=0)

        def online_job() -> None:
            shutil.rmtree(folder / "on", ignore_errors=True)
            online_module.online("driving", args.steps, out=folder / "on")

        def bare_online_job() -> None:
            shutil.rmtree(folder / "on", ignore_errors=True)
            with bare_online():
                online_module.online("driving", args.steps, out=folder / "on")

        times = best_of(args.repeats, {"run": run_job, "bare run": bare_run_job,
                                       "online": online_job, "bare online": bare_online_job})
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    print(f"driving, {args.steps} decisions (run) / ticks (online), best of {args.repeats} "
          "(CPU time of the process: what other work on a shared machine disturbs least; wall time beside)")
    for job in ("run", "online"):
        (wall, cpu), (bare_wall, bare_cpu) = times[job], times[f"bare {job}"]
        extra = cpu / bare_cpu - 1
        print(f"  {job:6}: CPU {cpu:.3f} s with the safeguards, {bare_cpu:.3f} s without: {100 * extra:+.1f} % "
              f"(target < 5 %: {'ok' if extra < 0.05 else 'OVER'}); wall {wall:.3f} s and {bare_wall:.3f} s "
              f"({100 * (wall / bare_wall - 1):+.1f} %)")


if __name__ == "__main__":
    main()
