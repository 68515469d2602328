"""`autocop mine` over a fleet of traces: serially, and on a local Dask cluster of 1 and 2 workers.

    python benchmarks/fleet_mine.py [--files 8] [--rows 1000000] [--repeats 2] [--keep DIR]

Records FILES driving traces of ROWS rows each (`autocop record`, seeds 0..FILES-1; or reuses
them from --keep DIR), then times the whole command as a user runs it (a fresh process: start-up,
the cluster's start and stop, reading, mining, hashing, writing options.yaml), best of REPEATS,
and checks that every run wrote the serial run's bytes. Prints seconds, rows per second and the
speed-up over serial, and the CPU seconds of the command and all its processes (the workers'
included: a figure that another job on the machine does not stretch). autocop's bytecode is
compiled first, as a user's installation has it (otherwise each worker would compile the
sources it imports again). Targets: --workers 2 at least 1.2x serial on a 2-core machine (two
processes of a pure CPU loop give 1.1-1.4x here); --workers 1 within 15 % of serial. The cluster's
start (about a second) is part of what a user waits for, so it is part of the figures.
"""

from __future__ import annotations

import argparse
import compileall
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path


ROOT = Path(__file__).resolve().parent.parent


def autocop(*args: str, cwd: Path) -> tuple[float, float]:
    """(wall seconds, CPU seconds of the command and the processes it waited for)."""
    used = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run([sys.executable, "-m", "autocop_cli", *args], cwd=cwd, check=True, capture_output=True)
    wall = time.perf_counter() - start
    now = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (now.ru_utime - used.ru_utime) + (now.ru_stime - used.ru_stime)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--files", type=int, default=8)
    parser.add_argument("--rows", type=int, default=1_000_000)
    parser.add_argument("--repeats", type=int, default=2)
    parser.add_argument("--keep", type=Path, help="a folder to keep the recorded traces in (and reuse)")
    args = parser.parse_args()
    compileall.compile_dir(ROOT / "autocop_cli", quiet=1)

    with tempfile.TemporaryDirectory() as scratch:
        folder = args.keep or Path(scratch)
        traces = folder / f"fleet-{args.files}x{args.rows}"
        traces.mkdir(parents=True, exist_ok=True)
        for seed in range(args.files):
            path = traces / f"car{seed}.jsonl"
            if not path.exists():
                autocop("record", "--sim", "driving", "--ticks", str(args.rows), "--seed", str(seed), "-o", str(path), cwd=folder)
        rows = args.files * args.rows
        cases = {"serial": [], "--workers 1": ["--workers", "1"], "--workers 2": ["--workers", "2"]}
        best: dict[str, float] = {}
        cpu: dict[str, float] = {}
        outputs: dict[str, bytes] = {}
        for _ in range(args.repeats):  # interleaved, so that a drift of the machine touches all alike
            for name, flags in cases.items():
                out = Path(scratch) / f"{name.strip('-').replace(' ', '')}.yaml"
                seconds, cpu_seconds = autocop("mine", str(traces), *flags, "-o", str(out), cwd=folder)
                best[name] = min(best.get(name, seconds), seconds)
                cpu[name] = min(cpu.get(name, cpu_seconds), cpu_seconds)
                outputs[name] = out.read_bytes()
        identical = all(text == outputs["serial"] for text in outputs.values())
        print(f"{args.files} traces x {args.rows:,} rows ({rows:,} rows), best of {args.repeats}:")
        print(f"{'run':<12} {'seconds':>8} {'rows/s':>11} {'vs serial':>10} {'CPU s':>7} {'CPU vs serial':>14}")
        for name, seconds in best.items():
            print(f"{name:<12} {seconds:8.2f} {rows / seconds:11,.0f} {best['serial'] / seconds:9.2f}x "
                  f"{cpu[name]:7.2f} {cpu[name] / cpu['serial'] - 1:+13.1%}")
        print(f"options.yaml byte-identical across runs: {identical}")
        if not identical:
            raise SystemExit(1)


if __name__ == "__main__":
    main()
