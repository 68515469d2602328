"""The long fuzz campaign over the YAML and JSON files autocop reads (options, adaptations,
Q-tables, --config): thousands of seeded mutants (tests/file_fuzzer.py), each read once.

Prints the inputs tried, how many were read and refused, the slowest read, the peak memory of
the process, and every finding (a traceback, an error line that does not name its file, a
silent acceptance). Exit status 1 when there is a finding.

    python benchmarks/fuzz_files.py [--mutants 1000] [--seed 0]
"""

from __future__ import annotations

import argparse
import resource
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))

from file_fuzzer import READERS, campaign  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mutants", type=int, default=1000, help="mutants per kind of file")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    limit = 1 << 30  # a read that needs more than 1 GB fails here (MemoryError: a finding)
    resource.setrlimit(resource.RLIMIT_AS, (limit * 2, limit * 2))  # the interpreter's own share too
    with tempfile.TemporaryDirectory() as folder:
        verdicts = campaign(Path(folder), args.mutants, args.seed)
    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    total = (args.mutants + 1) * len(READERS)
    print(f"{total} inputs ({len(READERS)} kinds x {args.mutants} mutants + seeds), seed {args.seed}")
    print(f"read {verdicts.read}, refused {verdicts.refused}, findings {len(verdicts.findings)}")
    print(f"slowest read {verdicts.slowest * 1000:.1f} ms, peak memory of the process {peak_mb:.0f} MB")
    for finding in verdicts.findings:
        print("finding:", finding)
    raise SystemExit(1 if verdicts.findings else 0)


if __name__ == "__main__":
    main()
