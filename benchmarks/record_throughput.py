"""Ticks per second of `autocop record` (simulator + Q-learning + trace writing) for both
bundled simulators, against a textbook tabular Q-learning loop over Gymnasium's Taxi for the
same number of steps (`gym.make`, Python lists for Q, epsilon-greedy with
`env.action_space.sample()`, no trace written). Target: record >= 5x the Gymnasium loop.

    python benchmarks/record_throughput.py [--steps N] [--repeats R]

Each figure is the best of R runs (the machine is shared; the best run is the least disturbed).
"""

from __future__ import annotations

import argparse
import random
import tempfile
import time
from pathlib import Path

from autocop_cli.record import record


def gymnasium_taxi_steps_per_second(steps: int) -> tuple[str, float]:
    import gymnasium as gym

    env_id = "Taxi-v4" if "Taxi-v4" in gym.registry else "Taxi-v3"
    env = gym.make(env_id)
    n_states, n_actions = env.observation_space.n, env.action_space.n
    q = [[0.0] * n_actions for _ in range(n_states)]
    alpha, gamma, epsilon = 0.1, 0.6, 0.2
    random.seed(0)
    env.action_space.seed(0)
    state, _ = env.reset(seed=0)
    start = time.perf_counter()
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
    return env_id, steps / (time.perf_counter() - start)


def record_ticks_per_second(sim: str, steps: int, folder: Path, suffix: str) -> float:
    start = time.perf_counter()
    summary = record(sim, folder / f"{sim}{suffix}", steps=steps, seed=0)
    return summary.ticks / (time.perf_counter() - start)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=200_000)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        figures = {}
        for _ in range(args.repeats):
            env_id, gym_rate = gymnasium_taxi_steps_per_second(args.steps)
            figures[f"gymnasium {env_id} textbook loop"] = max(figures.get(f"gymnasium {env_id} textbook loop", 0), gym_rate)
            for sim in ("driving", "warehouse"):
                for suffix in (".jsonl", ".csv"):
                    key = f"record {sim} ({suffix[1:]})"
                    figures[key] = max(figures.get(key, 0.0), record_ticks_per_second(sim, args.steps, folder, suffix))
    baseline = figures[f"gymnasium {env_id} textbook loop"]
    print(f"{args.steps} steps, best of {args.repeats}")
    for name, rate in figures.items():
        print(f"{name:40s} {rate:>10,.0f} ticks/s  {rate / baseline:5.2f}x")


if __name__ == "__main__":
    main()
