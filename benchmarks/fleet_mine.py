"""`autocop mine` over a fleet of traces, and over one large trace, serially and on a local Dask cluster.

    python benchmarks/fleet_mine.py [--files 8] [--rows 1000000] [--large-rows 4000000] [--repeats 2] [--keep DIR]

Records FILES driving traces of ROWS rows each and one of LARGE_ROWS rows (`autocop record`,
seeds 0..FILES-1 and FILES; or reuses them from --keep DIR), then times the whole command as a
user runs it (a fresh process: start-up, the cluster's start and stop, reading, mining, hashing,
writing options.yaml), best of REPEATS, and checks that every run wrote the serial run's bytes.
Prints seconds, rows per second and the speed-up over serial: for the fleet, serially and on 1
and 2 workers (one task per file); for the large file, serially and on 2 workers, which cut it
into spans (a slot's share of the bytes each) mined at once. Targets: --workers 2 at least 1.2x
serial on a 2-core machine (two processes of a pure CPU loop give 1.1-1.4x here); --workers 1
within 15 % of serial. The cluster's start (about a second) is part of what a user waits for, so
it is part of the figures. --files 0 skips the fleet, --large-rows 0 the large file.
"""

from __future__ import annotations

import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def autocop(*args: str, cwd: Path) -> tuple[float, float]:
    """(wall seconds, CPU seconds of the command and every process it started: user + system)."""
    cpu = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run([sys.executable, "-m", "autocop_cli", *args], cwd=cwd, check=True, capture_output=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, after.ru_utime + after.ru_stime - cpu.ru_utime - cpu.ru_stime


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--files", type=int, default=8)
    parser.add_argument("--rows", type=int, default=1_000_000)
    parser.add_argument("--large-rows", type=int, default=4_000_000)
    parser.add_argument("--repeats", type=int, default=2)
    parser.add_argument("--keep", type=Path, help="a folder to keep the recorded traces in (and reuse)")
    args = parser.parse_args()

    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores", flush=True)
    with tempfile.TemporaryDirectory() as scratch:
        folder = args.keep or Path(scratch)
        identical = True
        if args.files:
            traces = folder / f"fleet-{args.files}x{args.rows}"
            traces.mkdir(parents=True, exist_ok=True)
            for seed in range(args.files):
                path = traces / f"car{seed}.jsonl"
                if not path.exists():
                    autocop("record", "--sim", "driving", "--ticks", str(args.rows), "--seed", str(seed), "-o", str(path), cwd=folder)
            cases = {"serial": [], "--workers 1": ["--workers", "1"], "--workers 2": ["--workers", "2"]}
            identical = compare(f"{args.files} traces x {args.rows:,} rows", traces, args.files * args.rows, cases, args.repeats, Path(scratch))
        if args.large_rows:
            large = folder / f"car-{args.large_rows}.jsonl"
            if not large.exists():
                autocop("record", "--sim", "driving", "--ticks", str(args.large_rows), "--seed", str(args.files), "-o", str(large), cwd=folder)
            cases = {"serial": [], "--workers 2": ["--workers", "2"]}
            identical &= compare(f"one trace of {args.large_rows:,} rows ({large.stat().st_size / 1e6:.0f} MB)", large,
                                 args.large_rows, cases, args.repeats, Path(scratch))
            whole, halves = span_cost(large)
            print(f"CPU seconds in this process: one pass {whole:.2f}, two spans one after the other {halves:.2f} "
                  f"({halves / whole:.3f}x: what cutting the file costs, whatever the load)")
        print(f"load average at the end {os.getloadavg()[0]:.1f}")
        if not identical:
            raise SystemExit(1)


def span_cost(trace: Path) -> tuple[float, float]:
    """CPU seconds to mine ``trace`` in one pass and as the two spans --workers 2 cuts it into,
    here, one after the other (the spans' extra work: the header and first rows read again, the
    newlines before the second span counted, the rows read past the first span's end)."""
    from dataclasses import replace

    from autocop_cli.mining import MineParams, MineTask, merge_spans, mine_file, split_tasks

    task = MineTask(str(trace), MineParams(), None, (), 500, None)
    size = trace.stat().st_size
    start = time.process_time()
    one = mine_file(task)
    whole = time.process_time() - start
    start = time.process_time()
    two = merge_spans([mine_file(piece) for piece in split_tasks(task, size, -(-size // 2))])
    halves = time.process_time() - start
    assert two.counts == one.counts and replace(two, counts=None) == replace(one, counts=None)
    return whole, halves


def compare(title: str, traces: Path, rows: int, cases: dict[str, list[str]], repeats: int, scratch: Path) -> bool:
    """Time `autocop mine TRACES` under each case's flags; print the table; whether every case
    wrote the serial bytes."""
    best: dict[str, tuple[float, float]] = {}
    outputs: dict[str, bytes] = {}
    for _ in range(repeats):  # interleaved, so that a drift of the machine touches all alike
        for name, flags in cases.items():
            out = scratch / f"{name.strip('-').replace(' ', '')}.yaml"
            timing = autocop("mine", str(traces), *flags, "-o", str(out), cwd=scratch)
            best[name] = min(best.get(name, timing), timing)
            outputs[name] = out.read_bytes()
    identical = all(text == outputs["serial"] for text in outputs.values())
    serial, serial_cpu = best["serial"]
    print(f"{title}, best of {repeats} (CPU: of all the command's processes, of the same run):")
    print(f"{'run':<12} {'seconds':>8} {'rows/s':>11} {'vs serial':>10} {'CPU s':>7} {'CPU vs serial':>14}")
    for name, (seconds, cpu) in best.items():
        print(f"{name:<12} {seconds:8.2f} {rows / seconds:11,.0f} {serial / seconds:9.2f}x {cpu:7.2f} "
              f"{cpu / serial_cpu - 1:+13.1%}")
    print(f"options.yaml byte-identical across runs: {identical}")
    return identical


if __name__ == "__main__":
    main()
