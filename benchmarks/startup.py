"""Start-up of autocop commands: wall time of fresh processes, and what their imports cost.

    python benchmarks/startup.py [--runs N] [--baseline DIR]

Each command runs N times in a fresh interpreter (best time kept, like hyperfine's minimum; with
--baseline, also on another checkout's autocop_cli, the runs interleaved); `python -c pass` is
the interpreter's own floor, and importing numpy, or typer with pydantic, alone shows what those
cost. For each command the script also reports whether numpy was imported, and for `autocop run
--decisions 1` the import time (``-X importtime``, each module's own time) by group: the CLI
framework (typer with click and pydantic), numpy, YAML, Jinja, autocop's own modules and the
rest. The commands run in the repository's root, on its committed generated/ and traces/
folders; everything they write goes to a temporary folder.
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
TARGET_RUN = 0.25  # seconds for `autocop run --decisions 1` (docs/cop.md)

GROUPS = {  # top-level package -> group in the import breakdown
    "typer": "typer, click, pydantic", "click": "typer, click, pydantic",
    "pydantic": "typer, click, pydantic", "pydantic_core": "typer, click, pydantic",
    "annotated_types": "typer, click, pydantic", "typing_inspection": "typer, click, pydantic",
    "rich": "typer, click, pydantic", "shellingham": "typer, click, pydantic",
    "numpy": "numpy", "yaml": "yaml", "jinja2": "jinja2", "markupsafe": "jinja2",
    "autocop_cli": "autocop_cli",
}  # fmt: skip


def commands(out: Path) -> dict[str, list[str]]:
    autocop = [sys.executable, "-m", "autocop_cli"]
    return {
        "python -c pass": [sys.executable, "-c", "pass"],
        "python -c 'import numpy'": [sys.executable, "-c", "import numpy"],
        "python -c 'import typer, pydantic'": [sys.executable, "-c", "import typer, pydantic"],
        "autocop --help": [*autocop, "--help"],
        "autocop mine (driving trace)": [
            *autocop, "mine", "traces/driving.jsonl", "-o", str(out / "options.yaml"),
        ],
        "autocop generate --lang py": [
            *autocop, "generate", "generated/driving/adaptations.yaml", "--lang", "py",
            "-o", str(out / "py"),
        ],
        "autocop run --decisions 1 (driving)": [
            *autocop, "run", "--sim", "driving", "--adaptations", "generated/driving",
            "--decisions", "1",
        ],
        "autocop run --decisions 1 (warehouse)": [
            *autocop, "run", "--sim", "warehouse", "--adaptations", "generated/warehouse",
            "--decisions", "1",
        ],
    }  # fmt: skip


def best_times(table: dict[str, list[str]], runs: int, envs: dict[str, dict]) -> dict:
    """{(command, tree): best seconds}, the runs of every command and tree interleaved, so that
    a drift in the machine's speed touches them alike."""
    best: dict[tuple[str, str], float] = {}
    for _ in range(runs):
        for label, argv in table.items():
            for tree, env in envs.items():
                start = time.perf_counter()
                subprocess.run(argv, cwd=ROOT, env=env, check=True, stdout=subprocess.DEVNULL)
                elapsed = time.perf_counter() - start
                best[label, tree] = min(best.get((label, tree), elapsed), elapsed)
    return best


def imports(argv: list[str]) -> list[tuple[str, int]]:
    """(module, microseconds spent in its own body) of every import the command makes."""
    result = subprocess.run(
        [argv[0], "-X", "importtime", *argv[1:]], cwd=ROOT, check=True,
        stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip
    rows = []
    for line in result.stderr.splitlines():
        if line.startswith("import time:") and "self [us]" not in line:
            own, _, name = line.split(":", 1)[1].split("|")
            rows.append((name.strip(), int(own)))
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=10, help="fresh processes per command")
    parser.add_argument(
        "--baseline", metavar="DIR", type=Path,
        help="also time the commands on the autocop_cli of another checkout (PYTHONPATH=DIR)",
    )  # fmt: skip
    options = parser.parse_args()
    envs = {"now": dict(os.environ)}
    if options.baseline is not None:
        envs = {"baseline": dict(os.environ, PYTHONPATH=str(options.baseline.resolve())), **envs}

    with tempfile.TemporaryDirectory() as scratch:
        table = commands(Path(scratch))
        for argv in table.values():  # once first, so that every .pyc is written
            for env in envs.values():
                subprocess.run(argv, cwd=ROOT, env=env, check=True, stdout=subprocess.DEVNULL)
        best = best_times(table, options.runs, envs)
        width = max(map(len, table))
        print(f"{'command':<{width}}  " + "  ".join(f"{tree:>8}" for tree in envs) + "  numpy")
        for label, argv in table.items():
            numpy = any(name.split(".")[0] == "numpy" for name, _ in imports(argv))
            figures = "  ".join(f"{best[label, tree] * 1000:5.0f} ms" for tree in envs)
            print(f"{label:<{width}}  {figures}  {'yes' if numpy else 'no'}")

        run = table["autocop run --decisions 1 (driving)"]
        groups: dict[str, int] = {}
        for name, microseconds in imports(run):
            group = GROUPS.get(name.split(".")[0], "other (standard library, site)")
            groups[group] = groups.get(group, 0) + microseconds
    print("\nimports of `autocop run --decisions 1` (driving), -X importtime, one process:")
    for group, microseconds in sorted(groups.items(), key=lambda item: -item[1]):
        print(f"  {group:<32} {microseconds / 1000:6.0f} ms")
    print(f"  {'total':<32} {sum(groups.values()) / 1000:6.0f} ms")
    worst = max(best[label, "now"] for label in table if label.startswith("autocop run"))
    verdict = "met" if worst <= TARGET_RUN else "NOT met"
    print(f"\ntarget: autocop run --decisions 1 <= {TARGET_RUN} s: {worst:.3f} s: {verdict}")
    if os.cpu_count() and os.getloadavg()[0] > os.cpu_count():
        load = os.getloadavg()[0]
        print(f"(measured under load: load average {load:.1f} on {os.cpu_count()} cores)")


if __name__ == "__main__":
    main()
