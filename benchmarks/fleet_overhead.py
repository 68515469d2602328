"""Where the time of `autocop mine --workers 1` goes, beside the serial run: one trace file mined
in this process and as a task of a one-worker Dask `LocalCluster`, with Dask's worker settings
one at a time.

    python benchmarks/fleet_overhead.py TRACE [--repeats 3]

TRACE: a trace file (e.g. one of those benchmarks/fleet_mine.py records with --keep DIR). Prints,
best of REPEATS each: the task's wall and CPU seconds in this process and inside the worker (as
the task itself measures them, so neither the cluster nor the transfer is in them), the round
trip of the task (submit to result here), the result's pickled size and the seconds to pickle
and unpickle it, the cluster's start and stop, and what the first task adds (the worker imports
autocop's mining then).
Each setting is a fresh cluster; the in-process figure is measured between them, so a drift of
the machine touches all alike.
"""

from __future__ import annotations

import argparse
import logging
import pickle
import time
from pathlib import Path

from autocop_cli.mining import MineParams, MineTask, mine_file

# Dask worker settings, each tried on its own (dask.config keys)
SETTINGS: dict[str, dict[str, object]] = {
    "Dask's defaults": {},
    "no profiler (worker.profile.enabled: false)": {"distributed.worker.profile.enabled": False},
    "no memory monitor (worker.memory.monitor-interval: 1h)": {"distributed.worker.memory.monitor-interval": "3600s"},
    "no system monitor (admin.system-monitor.interval: 1h)": {"distributed.admin.system-monitor.interval": "3600s"},
    "no profiler, no monitors": {
        "distributed.worker.profile.enabled": False,
        "distributed.worker.memory.monitor-interval": "3600s",
        "distributed.admin.system-monitor.interval": "3600s",
    },
}


def timed_mine(task: MineTask) -> tuple[float, float, object]:
    """The task as a worker runs it, with its own clocks."""
    wall, cpu = time.perf_counter(), time.process_time()
    result = mine_file(task)
    return time.perf_counter() - wall, time.process_time() - cpu, result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("trace", type=Path)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    import dask
    from dask.distributed import Client, LocalCluster

    task = MineTask(str(args.trace), MineParams(), None, (), 500, None)
    here: list[tuple[float, float]] = []
    rows: list[tuple[str, float, float, float, float, float, float]] = []
    result = None
    for name, settings in SETTINGS.items():
        wall, cpu, result = timed_mine(task)
        here.append((wall, cpu))
        with dask.config.set(settings):
            start = time.perf_counter()
            cluster = LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None,
                                   silence_logs=logging.ERROR)
            client = Client(cluster)
            started = time.perf_counter() - start
            best, first = (1e9, 1e9, 1e9), None
            for _ in range(args.repeats):
                sent = time.perf_counter()
                inside_wall, inside_cpu, _ = client.submit(timed_mine, task, pure=False).result()
                trip = time.perf_counter() - sent
                best = min(best, (inside_wall, inside_cpu, trip))
                first = trip - inside_wall if first is None else first  # the worker imports autocop then
            start = time.perf_counter()
            client.close()
            cluster.close()
            stopped = time.perf_counter() - start
        rows.append((name, *best, first, started, stopped))
    wall, cpu = min(here)
    print(f"{args.trace.name}: in this process best wall {wall:.2f} s, CPU {cpu:.2f} s (of {len(here)} runs)")
    print(f"{'worker setting':<58} {'wall':>6} {'CPU':>6} {'vs here':>8} {'trip':>6} {'1st+':>6} {'start':>6} {'stop':>6}")
    for name, inside_wall, inside_cpu, trip, first, started, stopped in rows:
        print(f"{name:<58} {inside_wall:6.2f} {inside_cpu:6.2f} {inside_cpu / cpu - 1:+7.1%} {trip:6.2f} "
              f"{first:6.2f} {started:6.2f} {stopped:6.2f}")
    start = time.perf_counter()
    data = pickle.dumps(result, protocol=pickle.HIGHEST_PROTOCOL)
    dumped = time.perf_counter() - start
    start = time.perf_counter()
    pickle.loads(data)
    loaded = time.perf_counter() - start
    print(f"result: {len(data) / 1e6:.1f} MB pickled, {dumped:.3f} s to pickle, {loaded:.3f} s to unpickle")
    print("vs here: the task's CPU seconds in the worker over those in this process; trip: submit to result, "
          "best of the repeats; 1st+: what the first task's trip adds to its run (the worker imports autocop)")


if __name__ == "__main__":
    main()
