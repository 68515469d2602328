"""Ticks per second of `autocop learn` (simulator + SMDP Q-learning over atomic actions and the
options mined from the committed traces) against `autocop record` (simulator + atomic
Q-learning + trace writing) on the same simulator, for the same number of ticks.
Target: learning at least half as fast as recording.

    python benchmarks/learn_throughput.py [--ticks N] [--repeats R]

Learning runs a budget of decisions (an option is one decision of several ticks), so its tick
count is close to, not exactly, N. Each figure is the best of R runs (the machine is shared; the
best run is the least disturbed). `learn` includes the no-regression gate (its rollouts from
each selected adaptation's state): "learn t/s" counts only learning's ticks over the time of
learning and gate together (the gate's own ticks are not counted), "+gate ticks" counts them
too. Also shown: learning without the gate (`--gate-rollouts 0`) and with option matching off
(`--no-match-options`: an option learns only when it is chosen). The last rows are the
committed pipeline's budget (`autocop learn` as the README runs it, from the recording agent's
Q-table: 8000 decisions / 600 episodes) against `record` of as many ticks.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from autocop_cli import sims
from autocop_cli.agent import load_qtable
from autocop_cli.learning import LearnParams, learn
from autocop_cli.mining import mine_trace
from autocop_cli.record import record

TRACES = Path(__file__).resolve().parent.parent / "traces"


def record_ticks_per_second(sim: str, ticks: int, folder: Path) -> float:
    start = time.perf_counter()
    summary = record(sim, folder / f"{sim}.jsonl", steps=ticks, seed=0)
    return summary.ticks / (time.perf_counter() - start)


def learn_run(sim: str, ticks: int | None, match_options: bool = True, gate_rollouts: int = 30):
    """One learning run of about ``ticks`` ticks (None: the default budget, from the recorded
    Q-table, as the README's command): (learning ticks/s, ticks incl. the gate's/s, ticks, options)."""
    options = mine_trace(TRACES / f"{sim}.jsonl")
    if ticks is None:
        params = LearnParams(gate_rollouts=gate_rollouts)
        result = learn(options, sims.make(sim), params, start_from=load_qtable(TRACES / f"{sim}.qtable.json"))
    else:
        # decisions that give about `ticks` ticks: measured on a short run first
        probe = learn(options, sims.make(sim), LearnParams(decisions=5000, match_options=match_options, gate_rollouts=0))
        decisions = max(1, round(ticks * probe.decisions / probe.ticks))
        params = LearnParams(decisions=decisions, match_options=match_options, gate_rollouts=gate_rollouts)
        result = learn(options, sims.make(sim), params)
    return result.ticks / result.seconds, result.ticks_per_second, result.ticks, sum(len(e.options) for e in options.states)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ticks", type=int, default=200_000)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    print(f"{'simulator':<10} {'ticks':>8} {'record t/s':>11} {'learn t/s':>10} {'ratio':>6} {'+gate ticks':>12} "
          f"{'ratio':>6} {'no gate':>9} {'no match':>9}  options")
    with tempfile.TemporaryDirectory() as tmp:
        for sim in ("driving", "warehouse"):
            for ticks in (args.ticks, None):
                runs = [learn_run(sim, ticks) for _ in range(args.repeats)]
                learned, with_gate, ran, n_options = max(runs)
                recorded = max(record_ticks_per_second(sim, ran, Path(tmp)) for _ in range(args.repeats))
                no_gate = max(learn_run(sim, ticks, gate_rollouts=0)[0] for _ in range(args.repeats))
                unmatched = (
                    f"{max(learn_run(sim, ticks, False)[0] for _ in range(args.repeats)):>9,.0f}" if ticks else f"{'':>9}"
                )
                print(
                    f"{sim:<10} {ran:>8} {recorded:>11,.0f} {learned:>10,.0f} {learned / recorded:>6.2f} "
                    f"{with_gate:>12,.0f} {with_gate / recorded:>6.2f} {no_gate:>9,.0f} {unmatched}  {n_options}"
                )
    print("target: ratio >= 0.5")


if __name__ == "__main__":
    main()
