"""What the online loop costs over plain `autocop run` on the same number of ticks.

`autocop online` acts, logs every decision, mines the new rows every batch, learns option values
(SMDP) and atomic values, regenerates and hot-reloads modules. `autocop run` (the runtime's
control loop) only acts: the atomic policy on a Q-table plus the adaptations of a folder, through
the same COP runtime. The run here uses what the online run ended with (its py/ folder and
qtable.json), so both execute adaptations. Target: online time per tick <= 1.6x run's at a
million ticks (issue 18; it was 2x).

    python benchmarks/online_overhead.py [--sim driving] [--steps N] [--repeats R] [--clock wall|cpu]

Each figure is the best of R runs (the machine is shared; the best run is the least disturbed),
the three kinds of run interleaved. ``--clock cpu`` counts the process's CPU time instead of the
wall clock (on a loaded machine).
"""

from __future__ import annotations

import argparse
import os
import shutil
import tempfile
import time
from pathlib import Path

from autocop_cli.online import OnlineParams, online
from autocop_cli.runtime.control import run


TARGET = 1.6
CLOCKS = {"wall": time.perf_counter, "cpu": time.process_time}


def timed(job, clock):  # -> (seconds, result)
    start = clock()
    result = job()
    return clock() - start, result


def best(a, b):
    return b if a is None or b[0] < a[0] else a


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sim", default="driving")
    parser.add_argument("--steps", type=int, default=100_000, help="ticks of the online run")
    parser.add_argument("--batch-size", type=int, default=OnlineParams().batch_size)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--clock", choices=tuple(CLOCKS), default="wall",
                        help="seconds of wall-clock time, or of the process's CPU time (on a loaded machine)")
    args = parser.parse_args()
    clock = CLOCKS[args.clock]

    folder = Path(tempfile.mkdtemp(prefix="autocop-online-bench-"))
    try:
        out = folder / "online"

        def online_job():
            shutil.rmtree(out, ignore_errors=True)
            return online(args.sim, args.steps, out=out, params=OnlineParams(batch_size=args.batch_size))

        # Interleaved (online, run, atomic run, then again): a drift in the machine's speed
        # touches all three alike. The online run's output is the same every time.
        online_best = run_best = atomic_best = None
        decisions = 0
        for _ in range(args.repeats):
            online_best = best(online_best, timed(online_job, clock))
            result = online_best[1]
            if not decisions:  # the decisions that make (about) the same number of ticks
                probe = run(args.sim, out, decisions=10_000, seed=0, check_every=0)
                decisions = max(1, round(10_000 * result.ticks / probe.ticks))
            run_best = best(run_best, timed(lambda: run(args.sim, out, decisions=decisions, seed=0), clock))
            atomic_best = best(atomic_best, timed(
                lambda: run(args.sim, None, decisions=result.ticks, seed=0, qtable=out / "qtable.json"), clock
            ))
        (online_seconds, result), (run_seconds, ran), (atomic_seconds, atomic) = online_best, run_best, atomic_best
        with open(out / "trace.jsonl", "rb") as trace:  # after the timing: what the online run logged
            rows = sum(1 for _ in trace) - 1  # the header
    finally:
        shutil.rmtree(folder, ignore_errors=True)

    def per_tick(seconds: float, ticks: int) -> float:
        return seconds / ticks * 1e6

    online_us = per_tick(online_seconds, result.ticks)
    run_us = per_tick(run_seconds, ran.ticks)
    atomic_us = per_tick(atomic_seconds, atomic.ticks)
    print(f"{args.sim}, batch size {args.batch_size}, best of {args.repeats}, {args.clock} time; "
          f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print(f"  online : {result.ticks:>8} ticks {online_seconds:7.3f} s  {online_us:6.2f} us/tick  "
          f"({result.batches} batches, {result.executed} adaptations executed, "
          f"{len(result.in_force)} in force at the end)")
    print(f"           trace: {rows} rows, {result.decisions} decisions ({rows - result.decisions} more rows "
          f"from options tried tick by tick), {result.ticks / result.decisions:.2f} ticks a decision")
    print(f"  run    : {ran.ticks:>8} ticks {run_seconds:7.3f} s  {run_us:6.2f} us/tick  "
          f"({ran.adaptations} adaptations executed, the online run's final folder and Q-table)")
    print(f"  run, atomic policy only: {atomic.ticks:>8} ticks {atomic_seconds:7.3f} s  {atomic_us:6.2f} us/tick")
    ratio = online_us / run_us
    print(f"  overhead: online / run = {ratio:.2f}x per tick (target <= {TARGET}x): {'met' if ratio <= TARGET else 'not met'}")


if __name__ == "__main__":
    main()
