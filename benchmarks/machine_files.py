"""Reading the files autocop writes for itself: options.yaml and the Q-table.

    python benchmarks/machine_files.py [--options 65000] [--repeats 5]

Builds, in a temporary folder, an option set and a Q-table the size of a FrozenLake 8x8 run (64
states, ``--options`` options in all over 4 actions, 2 to 10 actions each, seeded) and prints,
best of R runs in this one process:

* ``read_options`` of the file as ``autocop mine`` writes it, against PyYAML's C loader alone on
  the same document in the block-YAML layout autocop wrote before (what reading cost then, before
  any checking: the ratio is a lower bound of the speed-up); and ``read_options`` of that block
  YAML (a hand-written file takes the strict generic path).
* ``load_qtable`` against ``json.load`` of the same file.

Targets: ``read_options`` >= 20x faster than PyYAML on 60k options; ``load_qtable`` <= 2x
``json.load``.
"""

from __future__ import annotations

import argparse
import json
import random
import tempfile
import time
from pathlib import Path

import yaml

from autocop_cli.agent import QTable, load_qtable, save_qtable
from autocop_cli.fileio import dump_yaml
from autocop_cli.mining import MineParams, Option, OptionSet, StateOptions, options_document, read_options, write_options

ACTIONS = ["a0", "a1", "a2", "a3"]


def option_set(options: int, seed: int = 0) -> OptionSet:
    rng = random.Random(seed)
    per_state: dict[int, dict[tuple[str, ...], Option]] = {s: {} for s in range(64)}
    while sum(map(len, per_state.values())) < options:
        actions = tuple(rng.choice(ACTIONS) for _ in range(rng.randint(2, 10)))
        count = rng.randint(1, 40)
        per_state[rng.randrange(64)][actions] = Option(actions, count, round(rng.uniform(-1, 1), 6))
    states = tuple(
        StateOptions((s,), tuple(sorted(found.values(), key=lambda o: (-o.count, o.actions))))
        for s, found in per_state.items()
    )
    provenance = {"autocop": "0.1.0", "command": "mine", "inputs": [{"file": "fl.jsonl", "sha256": "0" * 64}]}
    return OptionSet(states, {"sim": "gymnasium:FrozenLake-v1", "params": {"map_name": "8x8"}}, MineParams(),
                     provenance, ())


def qtable(options: OptionSet, seed: int = 0) -> QTable:
    rng = random.Random(seed)
    table = QTable(list(ACTIONS))
    for entry in options.states:
        table.atomic[entry.state] = [rng.uniform(-1, 1) * 1e-3 for _ in ACTIONS]
        table.options[entry.state] = {o.actions: rng.uniform(-1, 1) * 1e-2 for o in entry.options}
    return table


def best(task, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        task()
        times.append(time.perf_counter() - start)
    return min(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--options", type=int, default=65000)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    options = option_set(args.options)
    with tempfile.TemporaryDirectory() as folder:
        machine = Path(folder) / "options.yaml"
        block = Path(folder) / "block-options.yaml"
        table_path = Path(folder) / "qtable.json"
        write_options(machine, options)
        block.write_text(dump_yaml(options_document(options)))
        save_qtable(table_path, qtable(options), sim=options.sim, provenance=options.provenance)
        assert read_options(machine) == read_options(block) == options

        loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
        pyyaml = best(lambda: yaml.load(block.read_text(), Loader=loader), max(1, args.repeats // 2))
        fast = best(lambda: read_options(machine), args.repeats)
        strict = best(lambda: read_options(block), 1)
        print(f"options: {options.option_count} in {len(options.states)} states, "
              f"{machine.stat().st_size / 1e6:.1f} MB as written, {block.stat().st_size / 1e6:.1f} MB as block YAML")
        print(f"  read_options (as written)            {fast * 1000:8.1f} ms")
        print(f"  PyYAML C loader alone (block YAML)    {pyyaml * 1000:8.1f} ms  -> read_options is {pyyaml / fast:.1f}x faster")
        print(f"  read_options (block YAML, hand-kept)  {strict * 1000:8.1f} ms")

        def json_load() -> None:
            with open(table_path, encoding="utf-8") as handle:
                json.load(handle)

        plain = best(json_load, args.repeats)
        loaded = best(lambda: load_qtable(table_path), args.repeats)
        print(f"qtable: {table_path.stat().st_size / 1e6:.1f} MB")
        print(f"  load_qtable   {loaded * 1000:8.1f} ms")
        print(f"  json.load     {plain * 1000:8.1f} ms  -> load_qtable is {loaded / plain:.2f}x json.load")


if __name__ == "__main__":
    main()
