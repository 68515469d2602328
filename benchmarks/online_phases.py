"""Where an online run's CPU time goes, by phase: each phase's method timed around its calls.

One online run of N ticks; the loop's methods named below are wrapped, each call timed with
the thread's CPU clock, and garbage collection is timed through ``gc.callbacks``. A phase's
time includes what it calls (``_end_batch`` includes mining and selection, ``feed`` the SMDP
updates of the occurrences it finds); the rest of the run is the loop's own decisions (the
atomic ones with their ticks) and rows. The clock costs about a microsecond a call on the
development machine: it adds that to every execution of an adaptation (the run is slower than
unwrapped by a few per cent).

Then ``autocop run`` on the folder the online run wrote, for about as many ticks (as in
online_overhead.py), on the same clock: the ratio online / run, and what it would be if the
loop's work at the end of a batch (mining, learning from the occurrences, selection,
regeneration) and the writing of the rows cost nothing. That is the floor of the ratio for
any speed-up of those parts: what is left is the ticks' learning, the executions' SMDP
updates, the tried options and the decisions.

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
from autocop_cli.runtime.control import run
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


class _Probe:
    def call(self) -> None:
        pass


def clock_cost(calls: int = 200_000) -> float:
    """Seconds the wrapper adds to one call (a wrapped method against the same unwrapped)."""
    probe = _Probe()
    started = time.thread_time()
    for _ in range(calls):
        probe.call()
    plain = time.thread_time() - started
    timed(_Probe, "call", {})
    started = time.thread_time()
    for _ in range(calls):
        probe.call()
    return max(0.0, (time.thread_time() - started - plain) / calls)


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
    try:
        gc.callbacks.append(on_collection)
        try:
            started = time.thread_time()
            result = online_module.online(args.sim, args.steps, out=folder / "online")
            seconds = time.thread_time() - started
        finally:
            gc.callbacks.remove(on_collection)
        # `autocop run` on what the online run ended with, for about as many ticks (the decisions
        # that make them, from a probe); none of the wrapped methods is on its path
        probe = run(args.sim, folder / "online", decisions=10_000, seed=0, check_every=0)
        decisions = max(1, round(10_000 * result.ticks / probe.ticks))
        started = time.thread_time()
        ran = run(args.sim, folder / "online", decisions=decisions, seed=0)
        run_seconds = time.thread_time() - started
    finally:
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
    online_us, run_us = seconds / ticks * 1e6, run_seconds / ran.ticks * 1e6
    batch_end, writing = totals["_end_batch"][0], totals["write_rows"][0]
    # the clock's cost, from the calls of the outer phases (those inside _end_batch are in its time)
    clock = clock_cost() * sum(totals[name][1] for _, name, title in PHASES if not title.startswith("  "))
    unwrapped_us = (seconds - clock) / ticks * 1e6
    floor_us = (seconds - clock - (batch_end + writing) / 1e9) / ticks * 1e6
    print(f"autocop run on the folder: {ran.ticks} ticks, {run_us:.2f} us a tick; online / run = "
          f"{online_us / run_us:.2f}x, {unwrapped_us / run_us:.2f}x without the clock's cost "
          f"({clock / ticks * 1e6:.2f} us a tick)")
    print(f"  with the end of a batch and the writing at no cost as well: {floor_us:.2f} us a tick, "
          f"{floor_us / run_us:.2f}x run")


if __name__ == "__main__":
    main()
