"""Start-up of autocop commands: wall time of fresh processes, and what their imports cost.

    python benchmarks/startup.py [--runs N] [--baseline DIR] [--baseline-python PYTHON]

Each command runs N times in a fresh interpreter (best time kept, like hyperfine's minimum), and
as often on a baseline when one is given, the runs interleaved: another checkout (--baseline
DIR), under another environment's interpreter (--baseline-python: a venv with another typer), or
both. Every run keeps its wall time and its CPU time (user + system, of the process: less
inflated than the wall time when other processes share the cores). `python -c pass` is the
interpreter's own floor, and importing numpy, or typer, alone shows what those cost. For each
command the script also reports whether numpy was imported, and for `autocop run --decisions 1`
the import time (``-X importtime``, each module's own time) by group: the CLI framework (typer
with click, and pydantic where typer imports it), numpy, YAML, Jinja, msgspec, autocop's own
modules and the rest. The commands run in each checkout's root (so that ``python -m
autocop_cli`` imports that checkout's package), on its committed generated/ and traces/ folders;
everything they write goes to a temporary folder.

autocop's modules are compiled first (``compileall``), as a pip install compiles them: with
PYTHONDONTWRITEBYTECODE set, a fresh process would otherwise compile every source it imports
(about 0.3 s).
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
TARGET_RUN = 0.25  # seconds for `autocop run --decisions 1` (docs/startup.md)

GROUPS = {  # top-level package -> group in the import breakdown
    "typer": "typer, click, pydantic", "click": "typer, click, pydantic",
    "pydantic": "typer, click, pydantic", "pydantic_core": "typer, click, pydantic",
    "annotated_types": "typer, click, pydantic", "typing_inspection": "typer, click, pydantic",
    "rich": "typer, click, pydantic", "shellingham": "typer, click, pydantic",
    "annotated_doc": "typer, click, pydantic",
    "numpy": "numpy", "yaml": "yaml", "jinja2": "jinja2", "markupsafe": "jinja2",
    "msgspec": "msgspec", "typing_extensions": "msgspec", "autocop_cli": "autocop_cli",
}  # fmt: skip


def commands(out: Path) -> dict[str, list[str]]:
    """The interpreter's arguments of each command."""
    autocop = ["-m", "autocop_cli"]
    return {
        "python -c pass": ["-c", "pass"],
        "python -c 'import numpy'": ["-c", "import numpy"],
        "python -c 'import typer'": ["-c", "import typer"],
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


def timed(argv: list[str], tree: Path) -> tuple[float, float]:
    """(wall seconds, CPU seconds: user + system) of one run of ``argv`` in ``tree``."""
    start = time.perf_counter()
    process = subprocess.Popen(argv, cwd=tree, stdout=subprocess.DEVNULL)
    _, status, usage = os.wait4(process.pid, 0)
    wall = time.perf_counter() - start
    process.returncode = os.waitstatus_to_exitcode(status)
    if process.returncode:
        raise subprocess.CalledProcessError(process.returncode, argv)
    return wall, usage.ru_utime + usage.ru_stime


def best_times(table: dict[str, list[str]], runs: int, setups: dict[str, tuple[str, Path]]) -> dict:
    """{(command, setup): (best wall seconds, best CPU seconds)}, the runs of every command and
    setup (interpreter, checkout) interleaved, so that a drift in the machine's speed touches
    them alike."""
    best: dict[tuple[str, str], tuple[float, float]] = {}
    for _ in range(runs):
        for label, arguments in table.items():
            for setup, (python, tree) in setups.items():
                wall, cpu = timed([python, *arguments], tree)
                best_wall, best_cpu = best.get((label, setup), (wall, cpu))
                best[label, setup] = (min(best_wall, wall), min(best_cpu, cpu))
    return best


def imports(python: str, arguments: list[str]) -> list[tuple[str, int]]:
    """(module, microseconds spent in its own body) of every import the command makes."""
    result = subprocess.run(
        [python, "-X", "importtime", *arguments], cwd=ROOT, check=True,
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
        help="also time the commands on another checkout (run in DIR: `python -m autocop_cli` imports its autocop_cli)",
    )  # fmt: skip
    parser.add_argument(
        "--baseline-python", metavar="PYTHON",
        help="run the baseline under this interpreter (another venv: its packages)",
    )  # fmt: skip
    options = parser.parse_args()
    setups = {"now": (sys.executable, ROOT)}
    if options.baseline is not None or options.baseline_python is not None:
        baseline = (options.baseline_python or sys.executable, (options.baseline or ROOT).resolve())
        setups = {"baseline": baseline, **setups}
    for _, tree in setups.values():  # the bytecode a pip install has
        subprocess.run([sys.executable, "-m", "compileall", "-q", str(tree / "autocop_cli")], check=True)

    with tempfile.TemporaryDirectory() as scratch:
        table = commands(Path(scratch))
        for arguments in table.values():  # once first, so that the files are in the page cache
            for python, tree in setups.values():
                subprocess.run([python, *arguments], cwd=tree, check=True, stdout=subprocess.DEVNULL)
        best = best_times(table, options.runs, setups)
        width = max(map(len, table))
        columns = [f"{setup} {clock}" for setup in setups for clock in ("wall", "cpu")]
        print(f"{'command':<{width}}  " + "  ".join(f"{column:>13}" for column in columns) + "  numpy")
        python = sys.executable
        for label, arguments in table.items():
            numpy = any(name.split(".")[0] == "numpy" for name, _ in imports(python, arguments))
            figures = "  ".join(f"{seconds * 1000:10.0f} ms" for setup in setups for seconds in best[label, setup])
            print(f"{label:<{width}}  {figures}  {'yes' if numpy else 'no'}")

        run = table["autocop run --decisions 1 (driving)"]
        groups: dict[str, int] = {}
        for name, microseconds in imports(python, run):
            group = GROUPS.get(name.split(".")[0], "other (standard library, site)")
            groups[group] = groups.get(group, 0) + microseconds
    print("\nimports of `autocop run --decisions 1` (driving), -X importtime, one process:")
    for group, microseconds in sorted(groups.items(), key=lambda item: -item[1]):
        print(f"  {group:<32} {microseconds / 1000:6.0f} ms")
    print(f"  {'total':<32} {sum(groups.values()) / 1000:6.0f} ms")
    runs = [best[label, "now"] for label in table if label.startswith("autocop run")]
    worst_wall, worst_cpu = max(wall for wall, _ in runs), max(cpu for _, cpu in runs)
    verdict = "met" if worst_wall <= TARGET_RUN else "NOT met"
    print(f"\ntarget: autocop run --decisions 1 <= {TARGET_RUN} s: {worst_wall:.3f} s wall"
          f" ({worst_cpu:.3f} s CPU): {verdict}")
    if os.cpu_count() and os.getloadavg()[0] > os.cpu_count():
        load = os.getloadavg()[0]
        print(f"(measured under load: load average {load:.1f} on {os.cpu_count()} cores)")


if __name__ == "__main__":
    main()
