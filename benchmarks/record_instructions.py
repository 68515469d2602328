"""Instructions a tick of `record gymnasium:ID`, of `train_atomic` on the same adapter without a
trace, and of the textbook Q loop on the same environment (record's rates), counted by
Valgrind's cachegrind: a count that a loaded machine does not disturb, where the CPU-time
figures of `record_throughput.py` move by several percent from run to run.

    python benchmarks/record_instructions.py [--env Taxi-v4] [--steps 20000,60000] [--loops textbook,train,record]

Each loop runs in a process of its own under `valgrind --tool=cachegrind` for the two numbers of
steps; the difference of the two counts over the difference of the steps is the cost of a tick
without the start-up (imports, `gym.make`, the header), and with the distinct transitions that
the first steps meet already made (the row texts and outcomes made once per transition). NumPy's
threads are held to one (OPENBLAS_NUM_THREADS=1: a waiting thread's spinning would be counted)
and the string hashes seeded alike (PYTHONHASHSEED=0), so that dictionaries are laid out alike
in every process.
Needs `valgrind` on the PATH (Debian's package `valgrind`).
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

LOOPS = {
    "textbook": "textbook loop (record's rates)",
    "train": "train_atomic, no trace",
    "record": "record",
}


def run_loop(loop: str, env_id: str, steps: int) -> None:
    """The loop itself, in the counted process (the same code as record_throughput.py's)."""
    sys.path.insert(0, str(Path(__file__).parent))
    import record_throughput as bench
    from autocop_cli.agent import hyperparams_for

    clock = time.process_time
    if loop == "textbook":
        bench.textbook_steps_per_second(env_id, steps, clock, hyperparams_for(f"gymnasium:{env_id}"))
    elif loop == "train":
        bench.train_seconds(env_id, steps, None, clock)
    else:
        with tempfile.TemporaryDirectory() as tmp:
            bench.record_ticks_per_second(f"gymnasium:{env_id}", steps, Path(tmp) / "trace.jsonl", clock)


def instructions(loop: str, env_id: str, steps: int) -> int:
    command = ["valgrind", "--tool=cachegrind", "--cache-sim=no", "--branch-sim=no",
               "--cachegrind-out-file=/dev/null", sys.executable, __file__, "--loop", loop,
               "--env", env_id, "--steps", str(steps)]
    done = subprocess.run(command, capture_output=True, text=True,
                          env={**os.environ, "OPENBLAS_NUM_THREADS": "1", "PYTHONHASHSEED": "0"}, check=True)
    found = re.search(r"I\s+refs:\s+([\d,]+)", done.stderr)
    if found is None:
        raise SystemExit(f"no instruction count in valgrind's output:\n{done.stderr[-2000:]}")
    return int(found.group(1).replace(",", ""))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--env", default="Taxi-v4")
    parser.add_argument("--steps", default="20000,60000", help="the two numbers of steps, FEW,MANY")
    parser.add_argument("--loops", default=",".join(LOOPS), help="which loops to count (default: all three)")
    parser.add_argument("--loop", choices=tuple(LOOPS), help=argparse.SUPPRESS)  # the counted process
    args = parser.parse_args()
    if args.loop:
        run_loop(args.loop, args.env, int(args.steps))
        return
    if shutil.which("valgrind") is None:
        raise SystemExit("record_instructions.py needs valgrind (apt-get install valgrind)")
    loops = args.loops.split(",")
    unknown = set(loops) - set(LOOPS)
    if unknown:
        raise SystemExit(f"--loops: unknown {', '.join(sorted(unknown))}: expected some of {', '.join(LOOPS)}")
    few, many = (int(n) for n in args.steps.split(","))
    print(f"{args.env}: instructions a tick, from {few:,} to {many:,} steps (cachegrind)")
    counts = {}
    for loop in loops:
        counts[loop] = (instructions(loop, args.env, many) - instructions(loop, args.env, few)) / (many - few)
        against = f"  {counts[loop] / counts['textbook']:5.3f}x the textbook loop's" if "textbook" in counts else ""
        print(f"{LOOPS[loop]:34s} {counts[loop]:9,.0f}{against}")
    if "record" in counts and "train" in counts:
        print(f"{'the trace (record - train_atomic)':34s} {counts['record'] - counts['train']:9,.0f}")


if __name__ == "__main__":
    main()
