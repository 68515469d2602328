"""What moving a group of a state's option values towards one target costs a column, done the
ways CPython can do it: the floor under `learn` with thousands of options a state.

    python benchmarks/group_update.py [--columns 235] [--options 5000] [--repeats 7] [--learn]

With 5,000 options a state (`learn_throughput.py --wide`), nearly all of a tick's option updates
(14.1 of 14.16) come from 0.06 `ValueRow.move_all` calls a tick, each over about 235 columns:
the options below a trie node the world left, all moved towards one SMDP target,
`v <- v + rate * (target - v)`. This times that update of `--columns` columns of a row of
`--options` values, per column, each way the fastest of `--repeats` runs of 20 updates (the values are put back
before each run, so every run does the same arithmetic):

* `ValueRow.move_all`: the learner's own (one Python loop, which also keeps the row's maximum);
* the same loop alone, without the maximum's bookkeeping;
* a slice of contiguous columns and a list comprehension (which would need each row's options
  in trie order, so that a node's columns are one run);
* a slice and C-level `map(add, old, map(mul, repeat(rate), map(sub, repeat(target), old)))`
  (the same operations, in the same order, as the loop);
* an `itemgetter` gather of the scattered columns, the comprehension, and a `map(list.__setitem__)`
  scatter;
* and, for scale, `max()` alone over as many floats.

``--learn`` first measures where those figures come from: the 5,000-option set of
`learn_throughput.py --wide` (a 400,000-tick exploring driving trace mined with a maximum length
of 24, each state's 5,000 most seen options), learned for about 200,000 ticks without the gate,
with `ValueRow.move_all`, the growth of trie nodes and the path replays each counted and timed
(the timing adds a fraction of a microsecond a call).
"""

from __future__ import annotations

import argparse
import math
import random
import sys
import tempfile
import time
import timeit
from collections import deque
from itertools import repeat
from operator import add, itemgetter, mul, sub

from pathlib import Path

from autocop_cli import learning, sims
from autocop_cli.agent import ValueRow

RATE, TARGET = 0.1, -3.0
CALLS = 20  # updates a timing: values move towards the target, and stay below the row's maximum


def where_learning_goes() -> None:
    """`learn` at 5,000 options a state, its group updates, trie growth and replays timed."""
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from learn_throughput import first_options, wide_options

    with tempfile.TemporaryDirectory() as folder:
        options = first_options(wide_options(400_000, Path(folder)), 5000)
    spent = {"move_all": [0, 0, 0.0], "grow": [0, 0, 0.0], "replays": [0, 0, 0.0]}  # calls, columns, seconds
    groups = [0, 0]  # move_all calls of more than one column, and their columns

    def timed(name, function, columns):
        def wrapper(*args):
            started = time.perf_counter()
            result = function(*args)
            figures = spent[name]
            figures[0] += 1
            figures[1] += columns(args)
            figures[2] += time.perf_counter() - started
            return result
        return wrapper

    def group_columns(args) -> int:
        if len(args[1]) > 1:
            groups[0] += 1
            groups[1] += len(args[1])
        return len(args[1])

    move_all, grow = ValueRow.move_all, learning._TrieNode.grow
    ValueRow.move_all = timed("move_all", move_all, group_columns)
    learning._TrieNode.grow = timed("grow", grow, lambda args: len(args[0].below))
    try:
        env = sims.make("driving")
        replay = timed("replays", learning.path_finder(env), lambda args: 0)
        result = learning.learn(options, env, learning.LearnParams(decisions=170_000, gate_rollouts=0), path_of=replay)
    finally:
        ValueRow.move_all, learning._TrieNode.grow = move_all, grow
    ticks = result.ticks
    updates = sum(n for counts in result.samples.values() for n in counts.values())
    print(f"learn, 5,000 options a state: {ticks:,} ticks in a loop of {result.seconds:.2f} s, "
          f"{updates / ticks:.2f} option updates a tick")
    calls, columns, seconds = spent["move_all"]
    print(f"  move_all: {calls / ticks:.3f} calls a tick, {columns / ticks:.2f} columns a tick, {seconds:.2f} s; "
          f"of them {groups[0] / ticks:.3f} calls a tick of more than one column, {groups[1] / max(groups[0], 1):.0f} "
          "columns each on average")
    calls, columns, seconds = spent["grow"]
    print(f"  trie nodes grown: {calls:,} over {columns:,} columns, {seconds:.2f} s")
    print(f"  paths replayed: {spent['replays'][0]:,}, {spent['replays'][2]:.2f} s")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--columns", type=int, default=235, help="columns moved by one update")
    parser.add_argument("--options", type=int, default=5000, help="values of the row")
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--learn", action="store_true", help="first, where learning's time goes at 5,000 options a state")
    args = parser.parse_args()
    if args.learn:
        where_learning_goes()
    n = args.columns
    stream = random.Random(0)
    start = [stream.uniform(-10.0, -1.0) for _ in range(args.options)]
    start[0] = 0.0  # the row's maximum, above every moved column: the common case
    scattered = tuple(sorted(stream.sample(range(1, args.options), n)))
    first = 1000  # the contiguous ways move columns first .. first + n - 1
    row = ValueRow(list(start))
    values = row.values
    gather = itemgetter(*scattered)

    def loop() -> None:  # move_all's common case, without the heap entry it pushes
        for column in scattered:
            old = values[column]
            values[column] = old + RATE * (TARGET - old)

    def sliced() -> None:
        values[first:first + n] = [v + RATE * (TARGET - v) for v in values[first:first + n]]

    def mapped() -> None:
        old = values[first:first + n]
        values[first:first + n] = list(map(add, old, map(mul, repeat(RATE), map(sub, repeat(TARGET), old))))

    def gathered() -> None:
        new = [v + RATE * (TARGET - v) for v in gather(values)]
        deque(map(values.__setitem__, scattered, new), maxlen=0)

    ways = {
        "ValueRow.move_all": lambda: row.move_all(scattered, TARGET, RATE),
        "the loop alone": loop,
        "slice + list comprehension (contiguous)": sliced,
        "slice + C-level map (contiguous)": mapped,
        "itemgetter gather + map scatter": gathered,
        "max() alone": lambda: max(gather(values)),
    }
    print(f"{n} columns of a row of {args.options:,} values, best of {args.repeats}, ns a column:")
    for name, way in ways.items():
        best = math.inf
        for _ in range(args.repeats):
            values[:] = start  # (in place: the row and the closures hold this list)
            row._rebuild()
            best = min(best, timeit.timeit(way, number=CALLS) * 1e9 / CALLS / n)
        print(f"  {name:<42} {best:7.1f}")


if __name__ == "__main__":
    main()
