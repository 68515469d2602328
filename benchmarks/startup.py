"""Start-up of autocop commands: wall time of fresh processes, and what their imports cost.

    python benchmarks/startup.py [--runs N]

Each command runs N times in a fresh interpreter (best time kept, like hyperfine's minimum);
`python -c pass` is the interpreter's own floor. For each command the script also reports
whether numpy was imported, and for `autocop run --steps 1` the import time (``-X importtime``,
each module's own time) by group: the CLI framework (typer with click and pydantic), numpy,
YAML, Jinja, autocop's own modules and the rest. Run from the repository root: the commands use
the committed generated/ and traces/ folders. Everything written goes to a temporary folder.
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
TARGET_RUN = 0.25  # seconds for `autocop run --steps 1` (docs/cop.md)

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
        "autocop --help": [*autocop, "--help"],
        "autocop mine (driving trace)": [
            *autocop, "mine", "traces/driving.jsonl", "-o", str(out / "options.yaml"),
        ],
        "autocop generate --lang py": [
            *autocop, "generate", "generated/driving/adaptations.yaml", "--lang", "py",
            "-o", str(out / "py"),
        ],
        "autocop run --steps 1 (driving)": [
            *autocop, "run", "--sim", "driving", "--adaptations", "generated/driving",
            "--steps", "1",
        ],
        "autocop run --steps 1 (warehouse)": [
            *autocop, "run", "--sim", "warehouse", "--adaptations", "generated/warehouse",
            "--steps", "1",
        ],
    }  # fmt: skip


def best_time(argv: list[str], runs: int) -> float:
    best = float("inf")
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run(argv, cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
        best = min(best, time.perf_counter() - start)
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
    options = parser.parse_args()

    with tempfile.TemporaryDirectory() as scratch:
        table = commands(Path(scratch))
        for argv in table.values():  # once first, so that every .pyc is written
            subprocess.run(argv, cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
        width = max(map(len, table))
        print(f"{'command':<{width}}  {'best':>8}  numpy imported")
        timings = {}
        for label, argv in table.items():
            timings[label] = best_time(argv, options.runs)
            numpy = any(name.split(".")[0] == "numpy" for name, _ in imports(argv))
            print(f"{label:<{width}}  {timings[label] * 1000:6.0f} ms  {'yes' if numpy else 'no'}")

        run = table["autocop run --steps 1 (driving)"]
        groups: dict[str, int] = {}
        for name, microseconds in imports(run):
            group = GROUPS.get(name.split(".")[0], "other (standard library, site)")
            groups[group] = groups.get(group, 0) + microseconds
    print(f"\nimports of `autocop run --steps 1` (driving), -X importtime, one process:")
    for group, microseconds in sorted(groups.items(), key=lambda item: -item[1]):
        print(f"  {group:<32} {microseconds / 1000:6.0f} ms")
    print(f"  {'total':<32} {sum(groups.values()) / 1000:6.0f} ms")
    worst = max(timings[label] for label in table if label.startswith("autocop run"))
    verdict = "met" if worst <= TARGET_RUN else "NOT met"
    print(f"\ntarget: autocop run --steps 1 <= {TARGET_RUN} s: {worst:.3f} s: {verdict}")
    if os.cpu_count() and os.getloadavg()[0] > os.cpu_count():
        load = os.getloadavg()[0]
        print(f"(measured under load: load average {load:.1f} on {os.cpu_count()} cores)")


if __name__ == "__main__":
    main()
