"""How many Ctrl-C pressed as an autocop command starts are heard.

    python benchmarks/ctrl_c.py [--when recording|starting] [--tries N] [--within SECONDS]
                                [--baseline CHECKOUT]

--when recording (the default): each try starts `autocop record --sim driving --ticks 100000000
-o T` in a fresh process, waits until the recording has begun (its temporary trace file is
there), waits a random time up to --within seconds (default 0.3: the window in which numpy is
imported, once the first random numbers, computed in Python, run out), and sends SIGINT.

--when starting: each try starts `autocop mine traces/driving.jsonl -o O` (about half a second
on a quiet machine, most of it start-up: Python, typer and autocop's CLI imported) and sends
SIGINT a random time up to --within seconds (default 0.5) after the process was started.

A Ctrl-C is heard when the process ends within 10 s with `interrupted` and status 130. One that
is lost leaves the recording running (it is then killed) or lets the command end as if it had
not been pressed; a traceback is counted apart, and so is a try whose command had ended before
the signal could be sent, one sent after the command had begun to print its results (its work
done) that did not end it with `interrupted`, and one that arrived while Python itself started
(importing its `site` module, where an editable install's path finder imports pathlib, or
finding the package to run for `-m`), before any of autocop's code ran. With --baseline, the same tries alternate with a checkout of another
version (its package on PYTHONPATH).
"""

from __future__ import annotations

import argparse
import os
import random
import select
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OUTCOMES = ("heard", "lost", "traceback", "after the work, exit 0", "after the work, killed",
            "in Python's start-up", "other", "ended before")


def one_try(package_root: Path, when: str, delay: float) -> str:
    """One of OUTCOMES, for one Ctrl-C sent ``delay`` s after the recording began (``when`` is
    recording) or after the process was started (``when`` is starting)."""
    with tempfile.TemporaryDirectory() as folder:
        env = {**os.environ, "PYTHONPATH": str(package_root), "PYTHONUNBUFFERED": "1"}
        if when == "recording":
            arguments = ["record", "--sim", "driving", "--ticks", "100000000", "-o", "t.jsonl"]
        else:
            arguments = ["mine", str(ROOT / "traces" / "driving.jsonl"), "-o", "o.yaml"]
        process = subprocess.Popen(
            [sys.executable, "-m", "autocop_cli", *arguments],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env, cwd=folder,
            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
        )
        while when == "recording" and not any(p.name.startswith(".t.jsonl") for p in Path(folder).iterdir()):
            if process.poll() is not None:
                raise SystemExit(f"record ended before recording: {process.communicate()[1]}")
            time.sleep(0.002)
        time.sleep(delay)
        if process.poll() is not None:
            process.communicate()
            return "ended before"
        printing = bool(select.select([process.stdout], [], [], 0)[0])  # its results: the work is done
        process.send_signal(signal.SIGINT)
        try:
            out, err = process.communicate(timeout=10)
        except subprocess.TimeoutExpired:
            process.kill()
            process.communicate()
            return "lost"
        if (process.returncode, err) == (130, "interrupted\n"):
            return "heard"
        if "init_import_site" in err or (process.returncode, out, err) == (-signal.SIGINT, "", ""):
            return "in Python's start-up"  # importing `site`, or before Python's own handler was in place
        if "Traceback" in err and "autocop_cli" not in err:  # runpy finding the package for -m
            return "in Python's start-up"
        if "Traceback" in err:
            return "traceback"
        if printing and process.returncode == 0:
            return "after the work, exit 0"
        if printing and process.returncode == -signal.SIGINT:  # by SIGINT as Python shut down
            return "after the work, killed"
        return "lost" if process.returncode == 0 else "other"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--when", choices=("recording", "starting"), default="recording")
    parser.add_argument("--tries", type=int, default=100)
    parser.add_argument("--within", type=float, help="seconds [default: 0.3 recording, 0.5 starting]")
    parser.add_argument("--baseline", type=Path, help="a checkout of another version, tried in turn")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    within = args.within if args.within is not None else (0.3 if args.when == "recording" else 0.5)
    draw = random.Random(args.seed)
    versions = {"this version": ROOT, **({"baseline": args.baseline.resolve()} if args.baseline else {})}
    counts = {name: dict.fromkeys(OUTCOMES, 0) for name in versions}
    for _ in range(args.tries):
        delay = draw.uniform(0.0, within)
        for name, root in versions.items():
            counts[name][one_try(root, args.when, delay)] += 1
    since = "the recording's start" if args.when == "recording" else "the command's start"
    for name, count in counts.items():
        listed = ", ".join(f"{count[outcome]} {outcome}" for outcome in OUTCOMES)
        print(f"{name}: {args.tries} Ctrl-C within {within} s of {since}: {listed}")


if __name__ == "__main__":
    main()
