"""Ticks per second of `autocop record` (simulator + Q-learning + trace writing), against a
textbook tabular Q-learning loop over Gymnasium (`gym.make`, Python lists for Q, epsilon-greedy
with `env.action_space.sample()`, no trace written) for the same number of steps.

Two comparisons, in one run:

- `record` on the bundled simulators (JSONL and CSV) against the textbook loop on Taxi
  (alpha 0.1, gamma 0.6, epsilon 0.2). Target: record >= 5x the Gymnasium loop.
- `record gymnasium:ID` against the textbook loop on the same environment's `env.step`, for
  Taxi, FrozenLake and CliffWalking, the loop learning with the alpha, gamma and epsilon
  `record` uses for that environment (the catalog's): two learners with other rates explore
  differently and end different numbers of episodes, and a reset costs several steps (Taxi:
  8,691 episodes in 200,000 ticks at gamma 0.99 and epsilon 0.1, 4,699 at 0.6 and 0.2), which
  would be compared instead of what `record` adds to a tick (the loop with the textbook's own
  rates is printed beside it). Target: record >= 1.0x the textbook loop on each.

    python benchmarks/record_throughput.py [--steps N] [--repeats R] [--clock wall|cpu] [--parts ID]

``--parts ID`` (e.g. ``Taxi-v4``) takes ``record gymnasium:ID`` apart instead, in microseconds a
tick: the textbook loop, ``train_atomic`` on the adapter without a trace, the same with the
trace writer's tick logger, and ``record`` itself.

Each figure is the best of R runs (the machine is shared; the best run is the least disturbed),
the textbook loop and `record` interleaved so that a drift in the machine's speed touches both.
``--clock cpu`` counts the process's CPU time instead of the wall clock (on a loaded machine).
"""

from __future__ import annotations

import argparse
import math
import os
import random
import tempfile
import time
from pathlib import Path

from autocop_cli.agent import QParams, hyperparams_for, train_atomic
from autocop_cli.record import record
from autocop_cli.sims import make
from autocop_cli.traces import TraceHeader, TraceWriter

GYMNASIUM_ENVS = ("Taxi", "FrozenLake", "CliffWalking")
CLOCKS = {"wall": time.perf_counter, "cpu": time.process_time}


def newest(gym, family: str) -> str:
    """The newest registered version of an environment family (``Taxi`` -> ``Taxi-v4``)."""
    versions = [name for name in gym.registry if name.rsplit("-v", 1)[0] == family]
    return max(versions, key=lambda name: int(name.rsplit("-v", 1)[1]))


TEXTBOOK = QParams(alpha=0.1, gamma=0.6, epsilon=0.2)


def textbook_steps_per_second(env_id: str, steps: int, clock, params: QParams = TEXTBOOK) -> float:
    import gymnasium as gym

    env = gym.make(env_id)
    n_states, n_actions = env.observation_space.n, env.action_space.n
    q = [[0.0] * n_actions for _ in range(n_states)]
    alpha, gamma, epsilon = params.alpha, params.gamma, params.epsilon
    random.seed(0)
    env.action_space.seed(0)
    state, _ = env.reset(seed=0)
    start = clock()
    for _ in range(steps):
        if random.random() < epsilon:
            action = env.action_space.sample()
        else:
            row = q[state]
            action = row.index(max(row))
        next_state, reward, terminated, truncated, _ = env.step(action)
        best_next = 0.0 if terminated else max(q[next_state])
        q[state][action] += alpha * (reward + gamma * best_next - q[state][action])
        state = next_state
        if terminated or truncated:
            state, _ = env.reset()
    return steps / (clock() - start)


def record_ticks_per_second(sim: str, steps: int, out: Path, clock) -> float:
    start = clock()
    summary = record(sim, out, steps=steps, seed=0)
    return summary.ticks / (clock() - start)


def train_seconds(env_id: str, steps: int, out: Path | None, clock) -> float:
    """``train_atomic`` on the Gymnasium adapter with record's rates, writing the trace to
    ``out`` with the writer's tick logger (None: no trace)."""
    env = make(f"gymnasium:{env_id}")
    params = hyperparams_for(env.spec)
    if out is None:
        start = clock()
        train_atomic(env, steps=steps, params=params, seed=0)
        return clock() - start
    header = TraceHeader(env.spec, {}, list(env.actions), [], {})
    start = clock()
    with TraceWriter(out, header) as writer:
        train_atomic(env, steps=steps, params=params, seed=0, on_ticks=writer.tick_logger(env.actions))
    return clock() - start


def print_parts(env_id: str, steps: int, repeats: int, clock, folder: Path) -> None:
    rates = hyperparams_for(f"gymnasium:{env_id}")
    parts = {
        "textbook loop (record's rates)": lambda: steps / textbook_steps_per_second(env_id, steps, clock, rates),
        "train_atomic, no trace": lambda: train_seconds(env_id, steps, None, clock),
        "train_atomic + tick logger": lambda: train_seconds(env_id, steps, folder / "parts.jsonl", clock),
        "record": lambda: steps / record_ticks_per_second(f"gymnasium:{env_id}", steps, folder / "gym.jsonl", clock),
    }
    best: dict[str, float] = {}
    for _ in range(repeats):  # interleaved, best of the repeats
        for name, seconds in parts.items():
            best[name] = min(best.get(name, math.inf), seconds())
    print(f"{env_id}: {steps:,} steps, best of {repeats}, {clock_name(clock)} time; "
          f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    for name, seconds in best.items():
        print(f"{name:34s} {seconds / steps * 1e6:6.2f} us a tick")


def clock_name(clock) -> str:
    return next(name for name, function in CLOCKS.items() if function is clock)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=200_000)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--clock", choices=tuple(CLOCKS), default="wall",
                        help="seconds of wall-clock time, or of the process's CPU time (on a loaded machine)")
    parser.add_argument("--parts", metavar="ID",
                        help="take record gymnasium:ID apart (us a tick) instead of the comparisons")
    args = parser.parse_args()
    import gymnasium as gym

    clock = CLOCKS[args.clock]
    if args.parts:
        with tempfile.TemporaryDirectory() as tmp:
            print_parts(args.parts, args.steps, args.repeats, clock, Path(tmp))
        return
    env_ids = [newest(gym, family) for family in GYMNASIUM_ENVS]
    best: dict[str, float] = {}

    def keep(key: str, rate: float) -> None:
        best[key] = max(best.get(key, 0.0), rate)

    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        for _ in range(args.repeats):
            for env_id in env_ids:
                keep(f"textbook {env_id}", textbook_steps_per_second(env_id, args.steps, clock))
                keep(f"textbook {env_id}, record's rates", textbook_steps_per_second(
                    env_id, args.steps, clock, hyperparams_for(f"gymnasium:{env_id}")))
                keep(f"record gymnasium:{env_id}",
                     record_ticks_per_second(f"gymnasium:{env_id}", args.steps, folder / "gym.jsonl", clock))
            for sim in ("driving", "warehouse"):
                for suffix in ("jsonl", "csv"):
                    keep(f"record {sim} ({suffix})",
                         record_ticks_per_second(sim, args.steps, folder / f"{sim}.{suffix}", clock))
    print(f"{args.steps:,} steps, best of {args.repeats}, {args.clock} time; "
          f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    taxi = best[f"textbook {env_ids[0]}"]
    print(f"\nbundled simulators against the textbook loop on {env_ids[0]} (target >= 5x)")
    print(f"{'textbook ' + env_ids[0]:40s} {taxi:>10,.0f} ticks/s  1.00x")
    for sim in ("driving", "warehouse"):
        for suffix in ("jsonl", "csv"):
            rate = best[f"record {sim} ({suffix})"]
            print(f"{f'record {sim} ({suffix})':40s} {rate:>10,.0f} ticks/s  {rate / taxi:5.2f}x")
    print("\nrecord gymnasium:ID against the textbook loop on the same env.step, learning with record's "
          "rates (target >= 1.0x);\nin brackets the loop with the textbook's rates (alpha 0.1, gamma 0.6, epsilon 0.2)")
    ratios = []
    for env_id in env_ids:
        textbook, recorded = best[f"textbook {env_id}, record's rates"], best[f"record gymnasium:{env_id}"]
        own = best[f"textbook {env_id}"]
        ratios.append(recorded / textbook)
        print(f"{env_id:18s} textbook {textbook:>9,.0f} ticks/s  record {recorded:>9,.0f} ticks/s  "
              f"{recorded / textbook:5.2f}x  (textbook's rates: {own:,.0f} ticks/s, {recorded / own:.2f}x)")
    verdict = "met" if min(ratios) >= 1.0 else "not met"
    print(f"target record >= 1.0x the textbook loop: {verdict} (lowest {min(ratios):.2f}x)")


if __name__ == "__main__":
    main()
