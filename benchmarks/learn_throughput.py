"""Ticks per second of `autocop learn` (simulator + SMDP Q-learning over atomic actions and the
options mined from the committed traces) against `autocop record` (simulator + atomic
Q-learning + trace writing) on the same simulator, for the same number of ticks.
Target: learning at least half as fast as recording.

    python benchmarks/learn_throughput.py [--ticks N] [--repeats R]

Learning runs a budget of decisions (an option is one decision of several ticks), so its tick
count is close to, not exactly, N. Each figure is the best of R runs (the machine is shared; the
best run is the least disturbed). Also shown: learning with option matching off
(`--no-match-options`: an option learns only when it is chosen).
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from autocop_cli import sims
from autocop_cli.learning import LearnParams, learn
from autocop_cli.mining import mine_trace
from autocop_cli.record import record

TRACES = Path(__file__).resolve().parent.parent / "traces"


def record_ticks_per_second(sim: str, ticks: int, folder: Path) -> float:
    start = time.perf_counter()
    summary = record(sim, folder / f"{sim}.jsonl", steps=ticks, seed=0)
    return summary.ticks / (time.perf_counter() - start)


def learn_ticks_per_second(sim: str, ticks: int, match_options: bool) -> tuple[float, int, int]:
    options = mine_trace(TRACES / f"{sim}.jsonl")
    # decisions that give about `ticks` ticks: measured on a short run first
    probe = learn(options, sims.make(sim), LearnParams(decisions=5000, match_options=match_options))
    decisions = max(1, round(ticks * probe.decisions / probe.ticks))
    result = learn(options, sims.make(sim), LearnParams(decisions=decisions, match_options=match_options))
    return result.ticks_per_second, result.ticks, sum(len(e.options) for e in options.states)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ticks", type=int, default=200_000)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    print(f"{'simulator':<10} {'record t/s':>12} {'learn t/s':>12} {'ratio':>6} {'no-match t/s':>13}  options")
    with tempfile.TemporaryDirectory() as tmp:
        for sim in ("driving", "warehouse"):
            recorded = max(record_ticks_per_second(sim, args.ticks, Path(tmp)) for _ in range(args.repeats))
            runs = [learn_ticks_per_second(sim, args.ticks, True) for _ in range(args.repeats)]
            learned, _, n_options = max(runs)
            unmatched = max(learn_ticks_per_second(sim, args.ticks, False)[0] for _ in range(args.repeats))
            print(
                f"{sim:<10} {recorded:>12,.0f} {learned:>12,.0f} {learned / recorded:>6.2f} "
                f"{unmatched:>13,.0f}  {n_options}"
            )
    print("target: ratio >= 0.5")


if __name__ == "__main__":
    main()
