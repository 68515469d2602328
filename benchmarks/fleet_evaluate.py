"""`autocop evaluate` serially and on a local Dask cluster of 2 workers, with the same figures.

    python benchmarks/fleet_evaluate.py [--sim driving] [--seeds 20] [--repeats 2] [--sweep NAME=V,V,...]

Times the whole command as a user runs it (a fresh process, the cluster's start included) on the
committed adaptations of the simulator, best of REPEATS, interleaved, and checks that the JSON
documents (every seed's figures) are byte-identical. Prints seconds and the speed-up. With
--sweep (e.g. decision_cost=0,1), the sweep instead: per value a learning from the committed
options (starting from the committed recording Q-table), then its seeds.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sim", default="driving")
    parser.add_argument("--seeds", type=int, default=20)
    parser.add_argument("--repeats", type=int, default=2)
    parser.add_argument("--sweep", metavar="NAME=V,V,...", help="time this sweep of a learning parameter")
    args = parser.parse_args()
    swept = [] if args.sweep is None else [
        "--sweep", args.sweep, "--start-from", str(ROOT / "traces" / f"{args.sim}.qtable.json")]
    cases = {"serial": [], "--workers 2": ["--workers", "2"]}
    best: dict[str, float] = {}
    with tempfile.TemporaryDirectory() as scratch:
        outputs = {}
        for _ in range(args.repeats):
            for name, flags in cases.items():
                out = Path(scratch) / f"{len(outputs)}.json"
                start = time.perf_counter()
                subprocess.run(
                    [sys.executable, "-m", "autocop_cli", "evaluate", "--sim", args.sim, "--adaptations",
                     str(ROOT / "generated" / args.sim), "--seeds", str(args.seeds), "--json", str(out), *swept, *flags],
                    check=True, capture_output=True,
                )
                best[name] = min(best.get(name, 1e9), time.perf_counter() - start)
                outputs[name] = out.read_bytes()
        identical = outputs["serial"] == outputs["--workers 2"]
    what = f"sweep {args.sweep}, " if args.sweep else ""
    print(f"evaluate {args.sim}, {what}{args.seeds} seeds x 2 arms, best of {args.repeats}:")
    for name, seconds in best.items():
        print(f"{name:<12} {seconds:6.2f} s  {best['serial'] / seconds:5.2f}x")
    print(f"evaluation JSON byte-identical: {identical}")
    if not identical:
        raise SystemExit(1)


if __name__ == "__main__":
    main()
