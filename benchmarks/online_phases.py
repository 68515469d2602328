"""Where an online run's CPU time goes, by phase: each phase's method timed around its calls.

One online run of N ticks; the loop's methods named below are wrapped, each call timed with
the thread's CPU clock, and garbage collection is timed through ``gc.callbacks``. A phase's
time includes what it calls (``_end_batch`` includes mining and selection, ``feed`` the SMDP
updates of the occurrences it finds); the rest of the run is the loop's own decisions (the
atomic ones with their ticks) and rows. The clock costs about a microsecond a call on the
development machine: it adds that to every execution of an adaptation (the run is slower than
unwrapped by a few per cent).

    python benchmarks/online_phases.py [--sim warehouse] [--steps N]
"""

from __future__ import annotations

import argparse
import gc
import os
import shutil
import tempfile
import time
from pathlib import Path
from typing import Any

from autocop_cli import online as online_module
from autocop_cli.mining import IncrementalMiner
from autocop_cli.traces import TraceWriter

# (owner, method, what it is)
PHASES = (
    (online_module._Loop, "_execute", "running adaptations (COP runtime, their ticks, the SMDP update)"),
    (online_module._Loop, "_try", "options tried tick by tick"),
    (online_module._Loop, "_end_batch", "the end of a batch"),
    (IncrementalMiner, "feed", "  mining the rows, learning from the occurrences"),
    (online_module._Loop, "_select", "  selection and regeneration"),
    (TraceWriter, "write_rows", "writing the rows"),
    (online_module._Loop, "_checkpoint", "checkpoints"),
)


def timed(owner: type, name: str, totals: dict[str, list[int]]) -> None:
    method = getattr(owner, name)
    total = totals[name] = [0, 0]  # nanoseconds, calls
    clock = time.thread_time_ns

    def wrapper(*args: Any, **kwargs: Any) -> Any:
        started = clock()
        try:
            return method(*args, **kwargs)
        finally:
            total[0] += clock() - started
            total[1] += 1

    setattr(owner, name, wrapper)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sim", default="warehouse")
    parser.add_argument("--steps", type=int, default=1_000_000, help="ticks of the online run")
    args = parser.parse_args()
    totals: dict[str, list[int]] = {}
    for owner, name, _ in PHASES:
        timed(owner, name, totals)
    collections = {"ns": 0, "count": 0, "full": 0}
    collecting = [0]

    def on_collection(phase: str, info: dict) -> None:
        if phase == "start":
            collecting[0] = time.thread_time_ns()
            return
        collections["ns"] += time.thread_time_ns() - collecting[0]
        collections["count"] += 1
        collections["full"] += info["generation"] == 2

    folder = Path(tempfile.mkdtemp(prefix="autocop-online-phases-"))
    gc.callbacks.append(on_collection)
    try:
        started = time.thread_time()
        result = online_module.online(args.sim, args.steps, out=folder / "online")
        seconds = time.thread_time() - started
    finally:
        gc.callbacks.remove(on_collection)
        shutil.rmtree(folder, ignore_errors=True)
    ticks = result.ticks
    print(f"{args.sim}: {ticks} ticks, {result.decisions} decisions, {seconds:.2f} s CPU "
          f"({seconds / ticks * 1e6:.2f} us a tick); load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    outside = seconds
    for _, name, title in PHASES:
        nanoseconds, calls = totals[name]
        if not title.startswith("  "):
            outside -= nanoseconds / 1e9
        print(f"  {title:66s} {nanoseconds / 1e3 / ticks:5.2f} us a tick {100 * nanoseconds / 1e9 / seconds:5.1f}%  "
              f"({calls} calls)")
    print(f"  {'the rest: the decisions, their atomic ticks and rows':66s} {outside / ticks * 1e6:5.2f} us a tick "
          f"{100 * outside / seconds:5.1f}%")
    print(f"  garbage collection {collections['ns'] / 1e9:.3f} s ({collections['count']} collections, "
          f"{collections['full']} full)")


if __name__ == "__main__":
    main()
