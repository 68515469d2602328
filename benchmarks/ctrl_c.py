"""How many Ctrl-C pressed as `autocop record` starts are heard.

    python benchmarks/ctrl_c.py [--tries N] [--within SECONDS] [--baseline CHECKOUT]

Each try starts `autocop record --sim driving --ticks 100000000 -o T` in a fresh process, waits
until the recording has begun (its temporary trace file is there), waits a random time up to
--within seconds (default 0.3: the window in which numpy is imported, once the first random
numbers, computed in Python, run out), and sends SIGINT. A Ctrl-C is heard when the process
ends within 10 s with `interrupted` and status 130; one that is lost leaves the recording
running (it is then killed), one that ends otherwise is counted apart. With --baseline, the
same tries alternate with a checkout of another version (its package on PYTHONPATH).
"""

from __future__ import annotations

import argparse
import os
import random
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def one_try(package_root: Path, delay: float) -> str:
    """'heard', 'lost' or 'other', for one Ctrl-C sent ``delay`` s after the recording began."""
    with tempfile.TemporaryDirectory() as folder:
        out = Path(folder) / "t.jsonl"
        env = {**os.environ, "PYTHONPATH": str(package_root)}
        process = subprocess.Popen(
            [sys.executable, "-m", "autocop_cli", "record", "--sim", "driving", "--ticks", "100000000", "-o", str(out)],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env, cwd=folder,
            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
        )
        while not any(p.name.startswith(".t.jsonl") for p in Path(folder).iterdir()):
            if process.poll() is not None:
                raise SystemExit(f"record ended before recording: {process.communicate()[1]}")
            time.sleep(0.002)
        time.sleep(delay)
        process.send_signal(signal.SIGINT)
        try:
            _, err = process.communicate(timeout=10)
        except subprocess.TimeoutExpired:
            process.kill()
            process.communicate()
            return "lost"
        return "heard" if (process.returncode, err) == (130, "interrupted\n") else "other"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tries", type=int, default=100)
    parser.add_argument("--within", type=float, default=0.3)
    parser.add_argument("--baseline", type=Path, help="a checkout of another version, tried in turn")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    draw = random.Random(args.seed)
    versions = {"this version": ROOT, **({"baseline": args.baseline.resolve()} if args.baseline else {})}
    counts = {name: {"heard": 0, "lost": 0, "other": 0} for name in versions}
    for _ in range(args.tries):
        delay = draw.uniform(0.0, args.within)
        for name, root in versions.items():
            counts[name][one_try(root, delay)] += 1
    for name, count in counts.items():
        print(f"{name}: {args.tries} Ctrl-C within {args.within} s of the recording's start: "
              f"{count['heard']} heard, {count['lost']} lost, {count['other']} ended otherwise")


if __name__ == "__main__":
    main()
