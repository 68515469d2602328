"""Ticks per second of `autocop learn` (simulator + SMDP Q-learning over atomic actions and the
options mined from the committed traces) against `autocop record` (simulator + atomic
Q-learning + trace writing) on the same simulator, for the same number of ticks.
Target: learning at least half as fast as recording.

    python benchmarks/learn_throughput.py [--ticks N] [--repeats R] [--wide | --wide-only] [--wide-out DIR]

Learning runs a budget of decisions (an option is one decision of several ticks), so its tick
count is close to, not exactly, N. Each figure is the best of R runs (the machine is shared; the
best run is the least disturbed). `learn` includes the no-regression gate (its rollouts from
each selected adaptation's state): "learn t/s" counts only learning's ticks over the time of
learning and gate together (the gate's own ticks are not counted), "+gate ticks" counts them
too. Also shown: learning without the gate (`--gate-rollouts 0`) and with option matching off
(`--no-match-options`: an option learns only when it is chosen). The last rows are the
committed pipeline's budget (`autocop learn` as the README runs it, from the recording agent's
Q-table: 8000 decisions / 600 episodes) against `record` of as many ticks.

Options a state (`--wide`, or `--wide-only` for these rows alone): the growth of learning's cost
with the options of a state. A long, exploring driving trace (`--wide-ticks`, 400,000 ticks at
ε 0.5, seed 0) is mined with a large maximum length (24): in it seven states have more than
5,000 options, ten more than 2,000. Each state then keeps its first 50, 500 or 5,000 (its most
seen), and `learn` runs about `--ticks` ticks on each, without the gate; as "no match" with
option matching off, as "open-loop" with matching and interruption off (what is left is the
choice and the one-step update of each tick). The option set of 5,000 is written to
`OUT/wide-options.yaml` with `--wide-out OUT`, for `autocop learn` to run on.

With the defaults, "updates" is the SMDP updates of options a tick (chosen or matched), and a
run's one-time costs are shown apart from its ticks: "replays" is the time
the loop spent finding paths (each option run or matched the first time is replayed in a copy
of the simulator, `learning.path_finder`), "2nd half" the ticks/s of the run's later half
(most options met by then have their paths) and "cpu t/s" the whole loop's, both per second
of CPU time (from the first point of the learning curve, 1,000 ticks in, to the last), "no
replays" the loop's ticks/s (wall clock) without the replays' time, and "outside" the seconds of the `learn` call outside the loop (expanding the
options, the rows and tries, the selection and its replays), and "digest" a digest of what the run learned (values, update counts, curve,
adaptations): two versions of the learner that agree on it learned the same, byte for byte.

`--baseline CHECKOUT` also learns each of these option sets with another version of autocop (a
checkout, imported through `PYTHONPATH`, in a fresh process: "baseline t/s", its defaults,
best of R). The target was set beside the figures of autocop at 2fe3c34 on the machine it was
set on (`TARGETS_MACHINE`: 565,000 ticks/s with 49 options a state, 70,000 with 5,449); with
that checkout as the baseline, its rate here over its rate there is this machine's speed on
that work, and the target is printed at that speed ("target here").
"""

from __future__ import annotations

import argparse
import hashlib
import json
import math
import os
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, replace
from pathlib import Path

from autocop_cli import sims
from autocop_cli.agent import QParams, load_qtable, train_atomic
from autocop_cli.learning import LearnParams, learn, path_finder
from autocop_cli.mining import MineParams, OptionSet, mine_trace, write_options
from autocop_cli.record import record

TRACES = Path(__file__).resolve().parent.parent / "traces"
WIDE_TARGET = 300_000  # ticks/s with 5,000 options a state
# Learning's ticks/s with autocop at 2fe3c34 on the machine the target was set on (the issue
# that set it), by options a state.
TARGETS_MACHINE = {49: 565_000, 5_449: 70_000}

# Run by another checkout's interpreter (--baseline): only what every version has (read_options,
# learn, LearnParams(decisions=...), the result's ticks, decisions and seconds), the gate off
# where there is one. argv: options file, ticks, repeats. Prints {"ticks", "ticks_per_second"}.
BASELINE_CHILD = """
import dataclasses, json, sys
from autocop_cli import sims
from autocop_cli.learning import LearnParams, learn
from autocop_cli.mining import read_options
options, ticks, repeats = read_options(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])
no_gate = {"gate_rollouts": 0} if "gate_rollouts" in {f.name for f in dataclasses.fields(LearnParams)} else {}
probe = learn(options, sims.make("driving"), LearnParams(decisions=5000, **no_gate))
params = LearnParams(decisions=max(1, round(ticks * probe.decisions / probe.ticks)), **no_gate)
runs = [learn(options, sims.make("driving"), params) for _ in range(repeats)]
best = max(runs, key=lambda run: run.ticks / run.seconds)
print(json.dumps({"ticks": best.ticks, "ticks_per_second": best.ticks / best.seconds}))
"""


def baseline_rate(checkout: str, options: OptionSet, folder: Path, ticks: int, repeats: int) -> float:
    """Learning's ticks/s on ``options`` with the autocop of ``checkout`` (``BASELINE_CHILD``)."""
    path = folder / "baseline-options.yaml"
    write_options(path, options)
    done = subprocess.run(
        [sys.executable, "-c", BASELINE_CHILD, str(path), str(ticks), str(repeats)],
        env={**os.environ, "PYTHONPATH": os.path.abspath(checkout)}, capture_output=True, text=True, check=True,
        cwd=os.path.abspath(checkout),  # `python -c` puts the working folder first on the path
    )
    return json.loads(done.stdout.splitlines()[-1])["ticks_per_second"]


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


WIDE_SIZES = (50, 500, 5000)  # options kept a state


def wide_options(ticks: int, folder: Path) -> OptionSet:
    """The options of a long exploring driving trace, mined with a maximum length of 24."""
    trace = folder / "wide.jsonl"
    record("driving", trace, steps=ticks, seed=0, params=QParams(epsilon=0.5))
    return mine_trace(trace, params=MineParams(max_len=24))


def first_options(options: OptionSet, per_state: int) -> OptionSet:
    """``options`` with each state's first ``per_state`` options (the most seen)."""
    return replace(options, states=tuple(replace(entry, options=entry.options[:per_state]) for entry in options.states))


@dataclass
class TimedRun:
    """One learning run with its one-time costs apart (``wide_rows``)."""

    ticks: int
    loop_seconds: float  # learning's loop (LearnResult.seconds: no gate here)
    replay_seconds: float  # of which finding paths
    replays: int  # paths found
    outside_seconds: float  # the learn call outside the loop
    cpu: float  # ticks per second of CPU time over the loop (from its first point of the curve to its last)
    later_half: float  # the same over the run's later half of ticks
    digest: str  # of what it learned: two versions of the learner agree when their digests do
    option_updates: int  # SMDP updates of options (chosen or matched)

    @property
    def ticks_per_second(self) -> float:
        return self.ticks / self.loop_seconds


def timed_learn(options: OptionSet, params: LearnParams) -> TimedRun:
    env = sims.make("driving")
    finder = path_finder(env)
    replay = [0.0, 0]  # seconds, paths

    def path_of(state, actions):
        start = time.perf_counter()
        path = finder(state, actions)
        replay[0] += time.perf_counter() - start
        replay[1] += 1
        return path

    marks: list[float] = []  # the CPU time at each point of the learning curve (progress is told then)
    start = time.perf_counter()
    result = learn(options, env, params, path_of=path_of, progress=lambda done, budget: marks.append(time.process_time()))
    outside = time.perf_counter() - start - result.seconds
    points = [ticks for ticks, _, _ in result.curve.points[1:len(marks) + 1]]
    half = next(k for k, ticks in enumerate(points) if ticks >= result.ticks / 2)

    def rate(first: int) -> float:
        last = len(points) - 1
        return (points[last] - points[first]) / (marks[last] - marks[first]) if last > first else math.nan

    return TimedRun(result.ticks, result.seconds, replay[0], replay[1], outside, rate(0), rate(half), learned_digest(result),
                    sum(n for counts in result.samples.values() for n in counts.values()))


def learned_digest(result) -> str:
    """The first 12 hex digits of a SHA-256 of the values, update counts, learning curve and
    adaptations a run learned (``repr`` of floats is exact)."""
    table = result.qtable
    learned = (
        sorted(table.atomic.items()), sorted((s, sorted(o.items())) for s, o in table.options.items()),
        sorted((s, sorted(n.items())) for s, n in result.samples.items()), sorted(result.atomic_samples.items()),
        result.curve.points, result.adaptations,
    )
    return hashlib.sha256(repr(learned).encode()).hexdigest()[:12]


def wide_rows(args: argparse.Namespace, folder: Path) -> None:
    pool = wide_options(args.wide_ticks, folder)
    print(f"\noptions a state: {len(pool.states)} states, {pool.option_count:,} options mined, "
          f"largest state {max(len(e.options) for e in pool.states):,}; learning ticks/s, best of {args.repeats}")
    print(f"{'per state':>9} {'largest':>8} {'options':>8} {'ticks':>8} {'updates':>8} {'learn t/s':>10} {'cpu t/s':>8} {'2nd half':>9} "
          f"{'replays':>15} {'no replays':>11} {'outside':>8} {'no match':>9} {'open-loop':>10}  digest"
          + (f" {'baseline t/s':>12} {'now/baseline':>12}" if args.baseline else ""))
    baselines = {}
    for per_state in WIDE_SIZES:
        options = first_options(pool, per_state)
        if per_state == WIDE_SIZES[-1] and args.wide_out is not None:
            write_options(Path(args.wide_out) / "wide-options.yaml", options)
        figures = []
        for settings in ({}, {"match_options": False}, {"match_options": False, "interrupt": False}):
            probe = learn(options, sims.make("driving"), LearnParams(decisions=5000, gate_rollouts=0, **settings))
            decisions = max(1, round(args.ticks * probe.decisions / probe.ticks))
            params = LearnParams(decisions=decisions, gate_rollouts=0, **settings)
            if not settings:
                best = max((timed_learn(options, params) for _ in range(args.repeats)), key=lambda r: r.ticks_per_second)
                figures.append(best.ticks_per_second)
            else:
                figures.append(max(r.ticks / r.seconds for r in (learn(options, sims.make("driving"), params)
                                                                for _ in range(args.repeats))))
        replays = f"{best.replays:,} in {best.replay_seconds:.2f} s"
        print(f"{per_state:>9,} {max(len(e.options) for e in options.states):>8,} {options.option_count:>8,} {best.ticks:>8} "
              f"{best.option_updates / best.ticks:>8.2f} {figures[0]:>10,.0f} {best.cpu:>8,.0f} {best.later_half:>9,.0f} {replays:>15} "
              f"{best.ticks / (best.loop_seconds - best.replay_seconds):>11,.0f} {best.outside_seconds:>7.2f}s "
              f"{figures[1]:>9,.0f} {figures[2]:>10,.0f}  {best.digest}", end="")
        if args.baseline:
            baselines[per_state] = baseline_rate(args.baseline, options, folder, args.ticks, args.repeats)
            print(f" {baselines[per_state]:>12,.0f} {figures[0] / baselines[per_state]:>12.2f}", end="")
        print()
        if per_state == WIDE_SIZES[-1]:
            widest = figures[0]
    print(f"floors on driving, {args.ticks:,} ticks per CPU second: env.step alone {step_ticks_per_second(args.ticks):,.0f} ticks/s, "
          f"atomic Q-learning (agent.train_atomic) {atomic_ticks_per_second(args.ticks):,.0f}")
    print(f"target: learn >= {WIDE_TARGET:,} ticks/s with 5,000 options a state")
    if args.baseline:
        for (there_options, there), here_options in zip(TARGETS_MACHINE.items(), (WIDE_SIZES[0], WIDE_SIZES[-1])):
            speed = baselines[here_options] / there
            print(f"the baseline here at {here_options:,} options a state / there at {there_options:,}: {speed:.2f}; "
                  f"target here {WIDE_TARGET * speed:,.0f} ticks/s; now at 5,000: {widest / (WIDE_TARGET * speed):.2f} of it")


def step_ticks_per_second(ticks: int) -> float:
    """The simulator alone: the most any learner of its ticks can reach."""
    env = sims.make("driving")
    env.reset(seed=0)
    step = env.step
    start = time.process_time()
    for t in range(ticks):
        step(t % 5)
    return ticks / (time.process_time() - start)


def atomic_ticks_per_second(ticks: int) -> float:
    """The textbook ε-greedy Q-learning loop over the atomic actions (record's, without the trace)."""
    start = time.process_time()
    train_atomic(sims.make("driving"), steps=ticks, seed=0)
    return ticks / (time.process_time() - start)


def committed_rows(args: argparse.Namespace, folder: Path) -> None:
    print(f"{'simulator':<10} {'ticks':>8} {'record t/s':>11} {'learn t/s':>10} {'ratio':>6} {'+gate ticks':>12} "
          f"{'ratio':>6} {'no gate':>9} {'no match':>9}  options")
    for sim in ("driving", "warehouse"):
        for ticks in (args.ticks, None):
            runs = [learn_run(sim, ticks) for _ in range(args.repeats)]
            learned, with_gate, ran, n_options = max(runs)
            recorded = max(record_ticks_per_second(sim, ran, folder) for _ in range(args.repeats))
            no_gate = max(learn_run(sim, ticks, gate_rollouts=0)[0] for _ in range(args.repeats))
            unmatched = (
                f"{max(learn_run(sim, ticks, False)[0] for _ in range(args.repeats)):>9,.0f}" if ticks else f"{'':>9}"
            )
            print(
                f"{sim:<10} {ran:>8} {recorded:>11,.0f} {learned:>10,.0f} {learned / recorded:>6.2f} "
                f"{with_gate:>12,.0f} {with_gate / recorded:>6.2f} {no_gate:>9,.0f} {unmatched}  {n_options}"
            )
    print("target: ratio >= 0.5")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ticks", type=int, default=200_000)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--wide", action="store_true", help="also the rows of 50, 500 and 5,000 options a state")
    parser.add_argument("--wide-only", action="store_true", help="only those rows")
    parser.add_argument("--wide-ticks", type=int, default=400_000, help="ticks of the trace the wide options are mined from")
    parser.add_argument("--wide-out", help="a folder to write the option set of 5,000 a state in")
    parser.add_argument("--baseline", metavar="CHECKOUT",
                        help="also learn the wide option sets with the autocop of this checkout (2fe3c34: the target at this machine's speed)")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        if not args.wide_only:
            committed_rows(args, Path(tmp))
        if args.wide or args.wide_only:
            wide_rows(args, Path(tmp))


if __name__ == "__main__":
    main()
