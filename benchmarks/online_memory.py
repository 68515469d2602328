"""The online loop's memory as it runs: does it grow with the run's length?

    python benchmarks/online_memory.py [--sim driving] [--ticks 20000000] [--timeline]
                                       [--baseline CHECKOUT]

Runs `autocop online --sim SIM --ticks N -o DIR` (with `--timeline DIR/timeline.jsonl` when
--timeline is given) in a fresh process and reads its resident memory (VmRSS) every second,
then prints it at the first reading, at a quarter, half, three quarters and the end of the run,
with the growth per million ticks between the quarter and the end (the ticks by the trace's
size). With --baseline, the same run follows on a checkout of another version (its package on
PYTHONPATH).
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def rss_kb(pid: int) -> int | None:
    try:
        for line in Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    except OSError:
        return None
    return None


def one_run(package_root: Path, sim: str, ticks: int, timeline: bool) -> list[tuple[float, int, int]]:
    """(seconds, resident kB, trace bytes) once a second while the run lasts."""
    with tempfile.TemporaryDirectory() as folder:
        out = Path(folder) / "out"
        command = [sys.executable, "-m", "autocop_cli", "online", "--sim", sim, "--ticks", str(ticks),
                   "-o", str(out), "-q"]
        if timeline:
            command += ["--timeline", str(Path(folder) / "timeline.jsonl")]
        env = {**os.environ, "PYTHONPATH": str(package_root)}
        process = subprocess.Popen(command, env=env, cwd=folder)
        started, readings = time.monotonic(), []
        while process.poll() is None:
            time.sleep(1.0)
            kb = rss_kb(process.pid)
            trace = out / "trace.jsonl"
            if kb is not None and trace.is_file():
                readings.append((time.monotonic() - started, kb, trace.stat().st_size))
        if process.returncode != 0:
            raise SystemExit(f"online ended with status {process.returncode}")
        return readings


def report(name: str, readings: list[tuple[float, int, int]], ticks: int) -> None:
    if len(readings) < 5:
        raise SystemExit(f"{name}: the run lasted {len(readings)} s: give more --ticks")
    bytes_a_tick = readings[-1][2] / ticks  # about: the trace grows by one row a tick or so
    marks = [readings[min(len(readings) - 1, round(f * (len(readings) - 1)))] for f in (0, 0.25, 0.5, 0.75, 1)]
    shown = ", ".join(f"{kb / 1024:.0f} MB at {size / bytes_a_tick / 1e6:.1f}M ticks" for _, kb, size in marks)
    quarter, end = marks[1], marks[-1]
    per_million = (end[1] - quarter[1]) / 1024 / ((end[2] - quarter[2]) / bytes_a_tick / 1e6)
    print(f"{name}: {shown}; {per_million:+.2f} MB a million ticks from the quarter to the end")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sim", default="driving")
    parser.add_argument("--ticks", type=int, default=20_000_000)
    parser.add_argument("--timeline", action="store_true", help="also write a timeline")
    parser.add_argument("--baseline", type=Path, help="a checkout of another version, run after this one")
    args = parser.parse_args()
    versions = {"this version": ROOT, **({"baseline": args.baseline.resolve()} if args.baseline else {})}
    for name, root in versions.items():
        report(f"{name}, {args.sim}, {args.ticks:,} ticks{', --timeline' if args.timeline else ''}",
               one_run(root, args.sim, args.ticks, args.timeline), args.ticks)


if __name__ == "__main__":
    main()
