"""A mutation fuzzer of what `autocop report` reads: evaluation, learning curve, timeline, sweep.

    python benchmarks/fuzz_report.py [--mutants 100] [--seed 0]

Makes the inputs once (a quick demo of the driving simulator, an online run with a change and
its timeline, `evaluate --decision-costs` for a sweep), then for each input kind writes MUTANTS
seeded mutants of it (one to three values replaced or removed: null, text, a negative number,
a number near a float's limit, an empty list or mapping, ...) and builds the report of each,
in this process. A report may be built, or refused with one `AutocopError` line that names the
mutated file; anything else is a finding: another exception (a traceback), or an error that
names another file. Prints the counts per kind and every finding; exits 1 on a finding.
"""

from __future__ import annotations

import argparse
import copy
import json
import random
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

from autocop_cli.demo import demo
from autocop_cli.errors import AutocopError
from autocop_cli.online import Change, online
from autocop_cli.report import build_report

REPLACEMENTS: list[Any] = [None, "x", -1, 0, 1e308, -1e308, 1e16, 10**30, True, [], {}, [1, 2], {"mean": 1}, "remove"]


def mutate(document: Any, rng: random.Random) -> Any:
    """``document`` with one to three values replaced (or removed), at paths picked at random."""
    document = copy.deepcopy(document)
    for _ in range(rng.choice((1, 1, 2, 3))):
        paths: list[list] = []

        def walk(value: Any, path: list) -> None:
            paths.append(path)
            if isinstance(value, dict):
                for key, item in value.items():
                    walk(item, [*path, key])
            elif isinstance(value, list):
                for index, item in enumerate(value[:3]):
                    walk(item, [*path, index])

        walk(document, [])
        if len(paths) < 2:
            return document
        *parents, last = rng.choice(paths[1:])
        holder = document
        for key in parents:
            holder = holder[key]
        replacement = rng.choice(REPLACEMENTS)
        if replacement == "remove":
            del holder[last]
        else:
            holder[last] = copy.deepcopy(replacement)
    return document


def inputs(folder: Path) -> dict[str, Path]:
    """The files a full report reads, made by the commands a user runs."""
    demo(("driving",), folder, quick=True)
    driving = folder / "driving"
    online("driving", 6000, out=folder / "online", changes=[Change(3000, "speed_limit", 50)],
           timeline=driving / "timeline.jsonl", seed=0, on_problem=None)
    subprocess.run([sys.executable, "-m", "autocop_cli", "evaluate", "--adaptations", str(driving), "--seeds", "2",
                    "--decisions", "300", "--decision-costs", "0,1", "--json", str(driving / "decision-costs.json"), "-q"],
                   check=True)
    return {"evaluation": driving / "evaluation.json", "learning": driving / "learning-curve.json",
            "timeline": driving / "timeline.jsonl", "sweep": driving / "decision-costs.json"}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mutants", type=int, default=100, help="mutants per input kind")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    rng = random.Random(args.seed)
    findings: list[str] = []
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        files = inputs(folder)
        for kind, source in files.items():
            lines = source.suffix == ".jsonl"  # a timeline: one document a line
            text = source.read_text()
            documents = [json.loads(line) for line in text.splitlines()] if lines else json.loads(text)
            built = refused = 0
            for number in range(args.mutants):
                if lines:
                    mutant = list(documents)
                    index = rng.randrange(len(mutant))
                    mutant[index] = mutate(mutant[index], rng)
                    body = "".join(json.dumps(d) + "\n" for d in mutant)
                else:
                    body = json.dumps(mutate(documents, rng))
                path = source.with_name(f"mutant{source.suffix}")
                path.write_text(body)
                given = {**files, kind: path}
                try:
                    build_report(given["evaluation"], folder / "report", learning=given["learning"],
                                 timeline=given["timeline"], sweep=given["sweep"],
                                 adaptations=folder / "driving" / "adaptations.yaml", trace=folder / "driving" / "trace.jsonl")
                    built += 1
                except AutocopError as error:
                    refused += 1
                    if not str(error).startswith(str(path)) or "\n" in str(error):
                        findings.append(f"{kind} mutant {number}: the error names another file: {str(error)[:200]}")
                except Exception as error:  # noqa: BLE001 - the point: no other exception may escape
                    findings.append(f"{kind} mutant {number}: {type(error).__name__}: {str(error)[:200]}")
            print(f"{kind}: {args.mutants} mutants, {built} built, {refused} refused")
    print(f"seed {args.seed}: {len(findings)} findings")
    for finding in findings:
        print("FINDING", finding)
    if findings:
        sys.exit(1)


if __name__ == "__main__":
    main()
