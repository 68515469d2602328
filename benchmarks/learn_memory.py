"""`autocop learn`'s peak memory by its budget: does it grow with the decisions it learns for?

    python benchmarks/learn_memory.py [--options generated/warehouse/options.yaml]
                                      [--decisions 200000,1000000] [--curve] [--baseline CHECKOUT]

Runs `autocop learn OPTIONS --decisions N --gate-rollouts 0` (with `--curve FILE` when --curve is
given) in a fresh process for each N and prints its peak resident memory (the process's
`ru_maxrss`) and its wall time. With --baseline, the same runs follow on a checkout of another
version (its package on PYTHONPATH).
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


def peak_mb(package_root: Path, options: Path, decisions: int, curve: bool) -> tuple[float, float]:
    """(peak resident MB, wall seconds) of one `learn` process."""
    with tempfile.TemporaryDirectory() as folder:
        command = [sys.executable, "-m", "autocop_cli", "learn", str(options), "--decisions", str(decisions),
                   "--gate-rollouts", "0", "-o", str(Path(folder) / "adaptations.yaml"), "-q"]
        if curve:
            command += ["--curve", str(Path(folder) / "curve.json")]
        started = time.monotonic()
        process = subprocess.Popen(command, env={**os.environ, "PYTHONPATH": str(package_root)}, cwd=folder)
        _, status, usage = os.wait4(process.pid, 0)
        process.returncode = os.waitstatus_to_exitcode(status)
        if process.returncode != 0:
            raise SystemExit(f"learn ended with status {process.returncode}")
        return usage.ru_maxrss / 1024, time.monotonic() - started


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--options", type=Path, default=ROOT / "generated" / "warehouse" / "options.yaml")
    parser.add_argument("--decisions", default="200000,1000000", help="the budgets, comma-separated")
    parser.add_argument("--curve", action="store_true", help="also write the learning curve")
    parser.add_argument("--baseline", type=Path, help="a checkout of another version, run after this one")
    args = parser.parse_args()
    budgets = [int(n) for n in args.decisions.split(",")]
    versions = {"this version": ROOT, **({"baseline": args.baseline.resolve()} if args.baseline else {})}
    for name, root in versions.items():
        for decisions in budgets:
            mb, seconds = peak_mb(root, args.options.resolve(), decisions, args.curve)
            print(f"{name}, {decisions:,} decisions{', --curve' if args.curve else ''}: "
                  f"peak {mb:.0f} MB, {seconds:.1f} s")


if __name__ == "__main__":
    main()
