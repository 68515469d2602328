"""Where the time of `autocop mine --workers 1` goes, beside the serial run: one trace file mined
in this process and as a task of a one-worker Dask `LocalCluster`, with Dask's worker settings
one at a time.

    python benchmarks/fleet_overhead.py TRACE [--repeats 3]

TRACE: a trace file (e.g. one of those benchmarks/fleet_mine.py records with --keep DIR). Prints,
best of REPEATS each: the task's wall and CPU seconds in this process and inside the worker (as
the task itself measures them, so neither the cluster nor the transfer is in them), the CPU
seconds the worker's other threads (its event loop, its monitors) spent while the task ran, as a
share of the task's (a figure the load of the machine barely moves, where the task's own CPU
seconds stretch with it), the round trip of the task (submit to result here), the result's
pickled size and the seconds to pickle and unpickle it, the cluster's start and stop, and what
the first task adds (the worker imports autocop's mining then).
Each setting is a fresh cluster; the in-process figure is measured between them, so a drift of
the machine touches all alike.
"""

from __future__ import annotations

import argparse
import logging
import os
import pickle
import threading
import time
from pathlib import Path

from autocop_cli.mining import MineParams, MineTask, mine_file
from autocop_cli.parallel import LOCAL_WORKER_SETTINGS

NO_PROFILER = {"distributed.worker.profile.enabled": False}
# Dask worker settings, each tried on its own (dask.config keys), then autocop's
SETTINGS: dict[str, dict[str, object]] = {
    "Dask's defaults": {},
    "no profiler (worker.profile.enabled: false)": NO_PROFILER,
    "no profiler, tick 1 s (admin.tick.interval)": {**NO_PROFILER, "distributed.admin.tick.interval": "1s"},
    "no profiler, memory check 1 s (memory.monitor-interval)": {
        **NO_PROFILER, "distributed.worker.memory.monitor-interval": "1s",
    },
    "no profiler, system monitor 2 s (system-monitor.interval)": {
        **NO_PROFILER, "distributed.admin.system-monitor.interval": "2s",
    },
    "autocop's local cluster (parallel.LOCAL_WORKER_SETTINGS)": LOCAL_WORKER_SETTINGS,
}


def _threads_cpu() -> dict[int, float]:
    """CPU seconds of each thread of this process (Linux: /proc/self/task)."""
    ticks = os.sysconf("SC_CLK_TCK")
    seconds = {}
    for thread in os.listdir("/proc/self/task"):
        try:
            with open(f"/proc/self/task/{thread}/stat") as handle:
                fields = handle.read().rsplit(")", 1)[1].split()
        except OSError:  # the thread ended
            continue
        seconds[int(thread)] = (int(fields[11]) + int(fields[12])) / ticks  # utime + stime
    return seconds


def timed_mine(task: MineTask) -> tuple[float, float, float, object]:
    """The task as a worker runs it, with its own clocks: (wall s, CPU s, CPU s of the process's
    other threads meanwhile, result)."""
    me = threading.get_native_id()
    before = _threads_cpu()
    wall, cpu = time.perf_counter(), time.process_time()
    result = mine_file(task)
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    after = _threads_cpu()
    others = sum(seconds - before.get(thread, 0.0) for thread, seconds in after.items() if thread != me)
    return wall, cpu, others, result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("trace", type=Path)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    import dask
    from dask.distributed import Client, LocalCluster

    task = MineTask(str(args.trace), MineParams(), None, (), 500, None)
    here: list[tuple[float, float]] = []
    rows: list[tuple[str, float, float, float, float, float, float, float]] = []
    result = None
    for name, settings in SETTINGS.items():
        wall, cpu, _, result = timed_mine(task)
        here.append((wall, cpu))
        with dask.config.set(settings):
            start = time.perf_counter()
            cluster = LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None,
                                   silence_logs=logging.ERROR)
            client = Client(cluster)
            started = time.perf_counter() - start
            best, first, shares = (1e9, 1e9, 1e9), None, []
            for _ in range(args.repeats):
                sent = time.perf_counter()
                inside_wall, inside_cpu, others, _ = client.submit(timed_mine, task, pure=False).result()
                trip = time.perf_counter() - sent
                best = min(best, (inside_wall, inside_cpu, trip))
                shares.append(others / inside_cpu)
                first = trip - inside_wall if first is None else first  # the worker imports autocop then
            start = time.perf_counter()
            client.close()
            cluster.close()
            stopped = time.perf_counter() - start
        rows.append((name, *best, sum(shares) / len(shares), first, started, stopped))
    wall, cpu = min(here)
    print(f"{args.trace.name}: in this process best wall {wall:.2f} s, CPU {cpu:.2f} s (of {len(here)} runs)")
    print(f"{'worker setting':<58} {'wall':>6} {'CPU':>6} {'vs here':>8} {'others':>7} {'trip':>6} {'1st+':>6} "
          f"{'start':>6} {'stop':>6}")
    for name, inside_wall, inside_cpu, trip, share, first, started, stopped in rows:
        print(f"{name:<58} {inside_wall:6.2f} {inside_cpu:6.2f} {inside_cpu / cpu - 1:+7.1%} {share:7.1%} "
              f"{trip:6.2f} {first:6.2f} {started:6.2f} {stopped:6.2f}")
    start = time.perf_counter()
    data = pickle.dumps(result, protocol=pickle.HIGHEST_PROTOCOL)
    dumped = time.perf_counter() - start
    start = time.perf_counter()
    pickle.loads(data)
    loaded = time.perf_counter() - start
    print(f"result: {len(data) / 1e6:.1f} MB pickled, {dumped:.3f} s to pickle, {loaded:.3f} s to unpickle")
    print("vs here: the task's CPU seconds in the worker over those in this process; others: the CPU seconds of the "
          "worker's other threads while the task ran, over the task's (mean of the repeats); trip: submit to result, "
          "best of the repeats; 1st+: what the first task's trip adds to its run (the worker imports autocop)")


if __name__ == "__main__":
    main()
