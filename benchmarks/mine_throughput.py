"""Rows per second and peak memory of `autocop mine` on driving traces of 100k and 1M rows, and
rows per second of parsing the same file alone with the same parser (`read_trace`).

    python benchmarks/mine_throughput.py [--rows 100000,1000000] [--repeats R]

The traces are recorded with the driving simulator (`autocop record`: Q-learning, epsilon 0.2,
so they hold the exploring agent's detours as well as its overtakes) into a temporary folder.
Each measurement runs in a fresh subprocess so that its peak resident memory (`ru_maxrss`,
interpreter included) is its own; each figure is the best of R runs (the machine is shared).
Targets: mining >= 300,000 rows/s end to end (reading, mining, writing options.yaml), mining at
least half as fast as parsing alone, peak memory flat in the trace length and well under 200 MB.
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def child(task: str, trace: str, out: str) -> None:
    """One measurement, in this (fresh) process: prints rows, seconds and peak memory as JSON."""
    from autocop_cli.mining import mine_trace
    from autocop_cli.traces import read_trace

    start = time.perf_counter()
    if task == "mine":
        option_set = mine_trace(trace, out, on_warning=lambda message: None)
        rows = None
        extra = {"options": option_set.option_count, "states": len(option_set.states)}
    else:
        _, batches = read_trace(trace, on_warning=lambda message: None)
        rows = sum(len(batch) for batch in batches)
        extra = {}
    seconds = time.perf_counter() - start
    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(json.dumps({"rows": rows, "seconds": seconds, "peak_mb": peak_mb, **extra}))


def measure(task: str, trace: Path, repeats: int) -> dict:
    best = None
    for _ in range(repeats):
        result = subprocess.run(
            [sys.executable, __file__, "--child", task, str(trace), str(trace.with_suffix(".options.yaml"))],
            capture_output=True, text=True, check=True,
        )
        figures = json.loads(result.stdout)
        if best is None or figures["seconds"] < best["seconds"]:
            best = figures
    return best


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", default="100000,1000000", help="trace lengths, comma-separated")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--child", nargs=3, metavar=("TASK", "TRACE", "OUT"), help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        child(*args.child)
        return
    from autocop_cli.record import record

    print(f"{'rows':>9}  {'parse rows/s':>12}  {'mine rows/s':>11}  {'mine/parse':>10}  "
          f"{'parse peak':>10}  {'mine peak':>9}  options")
    with tempfile.TemporaryDirectory() as tmp:
        for n in (int(x) for x in args.rows.split(",")):
            trace = Path(tmp) / f"driving-{n}.jsonl"
            record("driving", trace, steps=n, seed=0)
            parse = measure("parse", trace, args.repeats)
            assert parse["rows"] == n, parse
            mined = measure("mine", trace, args.repeats)
            parse_rate, mine_rate = n / parse["seconds"], n / mined["seconds"]
            print(
                f"{n:>9,}  {parse_rate:>12,.0f}  {mine_rate:>11,.0f}  {mine_rate / parse_rate:>10.2f}  "
                f"{parse['peak_mb']:>8.1f}MB  {mined['peak_mb']:>7.1f}MB  "
                f"{mined['options']} in {mined['states']} states"
            )


if __name__ == "__main__":
    main()
