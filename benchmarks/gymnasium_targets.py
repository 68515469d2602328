"""Gymnasium's toy-text environments through the CLI only, with the bundled catalog's
hyperparameters and budgets: record -> mine -> learn (from the recorded atomic Q-table) ->
generate -> evaluate over 10 seeds, each command a fresh process in a fresh folder, as a user
runs them. Prints per environment the wall and CPU time of the whole pipeline and the figures
the targets are about, beside them:

* Taxi-v4: Auto-COP return >= 7.7 per episode, 100 % success, decisions per episode <= 0.4x
  the atomic policy's; the whole pipeline under 60 s;
* CliffWalking-v1: return no worse than the atomic policy's, decisions <= 0.4x;
* FrozenLake-v1 and FrozenLake8x8-v1 (slippery): success rate no worse than the atomic's;
* Blackjack-v1 (its observation a tuple): return no worse than the atomic policy's;
* and the bundled warehouse with two package cells (``packages: [[2, 3], [0, 4]]``, the package
  in the state): Auto-COP delivers in every episode.

    python benchmarks/gymnasium_targets.py [--env Taxi-v4 ...]
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

# name -> (simulator, parameters of its --config file)
ENVIRONMENTS = {
    "Taxi-v4": ("gymnasium:Taxi-v4", None),
    "CliffWalking-v1": ("gymnasium:CliffWalking-v1", None),
    "FrozenLake-v1": ("gymnasium:FrozenLake-v1", None),
    "FrozenLake8x8-v1": ("gymnasium:FrozenLake8x8-v1", None),
    "Blackjack-v1": ("gymnasium:Blackjack-v1", None),
    "warehouse-two-packages": ("warehouse", "packages: [[2, 3], [0, 4]]\n"),
}


def pipeline(name: str, folder: Path) -> dict:
    """Run the five commands; return the evaluation document."""
    spec, config = ENVIRONMENTS[name]
    configured = []
    if config is not None:
        (folder / "config.yaml").write_text(config)
        configured = ["--config", "config.yaml"]
    commands = [
        ["record", "--sim", spec, *configured, "-o", "trace.jsonl", "--qtable-out", "atomic.qtable.json"],
        ["mine", "trace.jsonl", "-o", "gen/options.yaml"],
        ["learn", "gen/options.yaml", "--start-from", "atomic.qtable.json", "-o", "gen/adaptations.yaml"],
        ["generate", "gen/adaptations.yaml", "--lang", "py", "-o", "gen/py"],
        ["evaluate", "--adaptations", "gen", "--seeds", "10", "--json", "evaluation.json"],
    ]
    for command in commands:
        result = subprocess.run([sys.executable, "-m", "autocop_cli", *command], cwd=folder, capture_output=True, text=True)
        if result.returncode != 0:
            sys.exit(f"autocop {' '.join(command)} failed:\n{result.stderr}")
    return json.loads((folder / "evaluation.json").read_text())


def figures(document: dict) -> dict[str, tuple[float, float]]:
    arms = document["arms"]
    return {name: (arms["atomic"][name]["mean"], arms["autocop"][name]["mean"])
            for name in ("return_per_episode", "success_rate", "decisions_per_episode")
            if name in arms["atomic"]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--env", action="append", choices=list(ENVIRONMENTS), help="only these (repeat); default: all")
    args = parser.parse_args()
    for env_id in args.env or ENVIRONMENTS:
        with tempfile.TemporaryDirectory() as workdir:
            cpu_before = resource.getrusage(resource.RUSAGE_CHILDREN)
            began = time.perf_counter()
            document = pipeline(env_id, Path(workdir))
            wall = time.perf_counter() - began
            cpu_after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = (cpu_after.ru_utime - cpu_before.ru_utime) + (cpu_after.ru_stime - cpu_before.ru_stime)
        print(f"{ENVIRONMENTS[env_id][0]} ({env_id}): pipeline {wall:.1f} s wall, {cpu:.1f} s CPU; "
              f"{document['adaptations_in_force']} adaptations; {document['budget']} per run, 10 seeds")
        for name, (atomic, autocop) in figures(document).items():
            ratio = f"  ({autocop / atomic:.2f}x)" if name == "decisions_per_episode" else ""
            print(f"  {name:<22} atomic {atomic:.3f}  Auto-COP {autocop:.3f}{ratio}")


if __name__ == "__main__":
    main()
