"""Where the CPU time of an online run and of `autocop run` goes, by function (sampled).

The online loop for N ticks, then `autocop run` on the folder it wrote for about as many ticks
(as in online_overhead.py), each sampled by a SIGPROF timer every millisecond of the process's
CPU time (the kernel delivers it at its tick, 4 ms on the development machine): each sample
counts once for every function on the main thread's stack, so a function's share includes what
it calls. Python runs the handler where the interpreter next looks for signals (a call, a
loop's jump back): the time of a function with neither (the warehouse's ``step``) is counted in
its caller.

    python benchmarks/online_profile.py [--sim warehouse] [--steps N] [--top K]
"""

from __future__ import annotations

import argparse
import collections
import os
import shutil
import signal
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from autocop_cli.online import online
from autocop_cli.runtime.control import run


def sampled(job: Callable[[], Any]) -> tuple[Any, collections.Counter, int, float]:
    """Run ``job`` under the sampler: (its result, samples per (file, function), samples, CPU s)."""
    shares: collections.Counter = collections.Counter()
    samples = 0

    def sample(signum: int, frame: Any) -> None:
        nonlocal samples
        samples += 1
        seen = set()
        while frame is not None:
            key = (Path(frame.f_code.co_filename).name, frame.f_code.co_name)
            if key not in seen:
                seen.add(key)
                shares[key] += 1
            frame = frame.f_back

    previous = signal.signal(signal.SIGPROF, sample)
    started = time.process_time()
    signal.setitimer(signal.ITIMER_PROF, 0.001, 0.001)
    try:
        result = job()
    finally:
        signal.setitimer(signal.ITIMER_PROF, 0)
        signal.signal(signal.SIGPROF, previous)
    return result, shares, samples, time.process_time() - started


def show(title: str, shares: collections.Counter, samples: int, seconds: float, ticks: int, top: int) -> None:
    print(f"{title}: {ticks} ticks, {seconds:.2f} s CPU ({seconds / ticks * 1e6:.2f} us a tick), {samples} samples")
    for (file, function), count in shares.most_common(top):
        print(f"  {100 * count / samples:5.1f}%  {function} ({file})")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sim", default="warehouse")
    parser.add_argument("--steps", type=int, default=1_000_000, help="ticks of the online run")
    parser.add_argument("--top", type=int, default=30, help="functions shown per run")
    args = parser.parse_args()
    folder = Path(tempfile.mkdtemp(prefix="autocop-online-profile-"))
    try:
        out = folder / "online"
        result, shares, samples, seconds = sampled(lambda: online(args.sim, args.steps, out=out))
        print(f"{args.sim}; load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
        show("online", shares, samples, seconds, result.ticks, args.top)
        probe = run(args.sim, out, decisions=10_000, seed=0, check_every=0)
        decisions = max(1, round(10_000 * result.ticks / probe.ticks))
        ran, shares, samples, seconds = sampled(lambda: run(args.sim, out, decisions=decisions, seed=0))
        show("run", shares, samples, seconds, ran.ticks, args.top)
    finally:
        shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__":
    main()
