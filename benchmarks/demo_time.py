"""Wall time of `autocop demo --sim all` (record, mine, learn, generate py+js, evaluate over 10
seeds and report, for both bundled simulators), end to end as a user runs it: a fresh process, a fresh
work folder. Target: under 30 s on this machine.

    python benchmarks/demo_time.py [--repeats R]

Prints each run's time, the best and the time of each stage of the last run.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    times = []
    for i in range(args.repeats):
        with tempfile.TemporaryDirectory() as workdir:
            began = time.perf_counter()
            result = subprocess.run(
                [sys.executable, "-m", "autocop_cli", "demo", "--sim", "all", "-o", workdir],
                capture_output=True, text=True,
            )
            seconds = time.perf_counter() - began
        if result.returncode != 0:
            sys.exit(f"autocop demo failed:\n{result.stderr}")
        times.append(seconds)
        print(f"run {i + 1}: {seconds:.2f} s")
    print(f"autocop demo --sim all: best {min(times):.2f} s of {len(times)} (target < 30 s)")
    print("stages of the last run:")
    for line in result.stderr.splitlines():
        print(f"  {line}")


if __name__ == "__main__":
    main()
