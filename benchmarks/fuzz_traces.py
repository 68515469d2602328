"""The long run of the trace fuzzer (tests/trace_fuzz.py): thousands of mutated traces and mapping
files, then a few big hostile inputs, each judged by the three rules (valid: read exactly;
invalid: refused with one error line naming the file and line; nothing else), and each within
10 s and the process within 1 GB.

    python benchmarks/fuzz_traces.py [--cases 5000] [--seed 0] [--no-big]

The process runs under an address-space limit of 2 GB (a runaway allocation fails instead of
swapping) and reports its peak resident memory; the test suite runs the same fuzzer on 400
cases (tests/test_trace_fuzz.py).
"""

from __future__ import annotations

import argparse
import collections
import random
import resource
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))

from trace_fuzz import Case, make_case, run_case  # noqa: E402

TIME_LIMIT = 10.0  # seconds a case may take
MEMORY_LIMIT_MB = 1024  # peak resident memory of the whole run


def big_cases(folder: Path) -> list[Case]:
    """Inputs that are hostile by their size: lines past the limit, a bomb of distinct wide
    rows (the memo must stay bounded in bytes), a valid trace of 200k rows broken on its last
    line, a CSV whose stray quote would swallow every line after it."""
    cases = []
    row = '{"t":%d,"episode":0,"state":[%d,0],"action":"%s","reward":1.0,"next_state":[%d,0],"done":false}\n'
    long_line = folder / "long-line.jsonl"
    long_line.write_text(row % (0, 0, "a", 1) + row % (1, 1, "b" * (3 << 20), 2), encoding="utf-8")
    cases.append(Case("a 3 MiB line", long_line, "error", line=2))
    wide = folder / "wide-distinct.csv"
    with open(wide, "w", encoding="utf-8") as out:
        out.write("t,episode,state.0,action,reward,next_state.0,done\n")
        for t in range(5000):  # 5,000 distinct rows of 20 KB: 100 MB that must not be memoised whole
            out.write(f"{t},0,{t},{'x' * 20_000}{t},1.0,{t + 1},false\n")
    cases.append(Case("5,000 distinct 20 KB rows", wide, "any"))
    many = folder / "many-rows.jsonl"
    with open(many, "w", encoding="utf-8") as out:
        for t in range(200_000):
            out.write(row % (t, t % 50, "a", (t + 1) % 50))
        out.write(row.replace('"done":false', '"done":false,"done":true') % (200_000, 0, "a", 1))
    cases.append(Case("200k rows, a repeated key on the last line", many, "error", line=200_001))
    quote = folder / "stray-quote.csv"
    with open(quote, "w", encoding="utf-8") as out:
        out.write("t,episode,state.0,action,reward,next_state.0,done\n0,0,0,\"a,1.0,1,false\n")
        for t in range(1, 100_000):
            out.write(f"{t},0,{t},a,1.0,{t + 1},false\n")
    cases.append(Case("a stray quote before 100k lines", quote, "error", line=2))
    return cases


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", type=int, default=5000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--no-big", action="store_true", help="skip the big hostile inputs")
    args = parser.parse_args()
    resource.setrlimit(resource.RLIMIT_AS, (2 << 30, 2 << 30))
    rng = random.Random(args.seed)
    failures: list[str] = []
    kinds: collections.Counter[tuple[str, str]] = collections.Counter()
    slowest = (0.0, "")
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        cases = (make_case(rng, folder, i) for i in range(args.cases))
        for case in cases if args.no_big else [*cases, *big_cases(folder)]:
            start = time.perf_counter()
            outcome = run_case(case)
            seconds = time.perf_counter() - start
            slowest = max(slowest, (seconds, case.name))
            kinds[(case.name.split(":")[0], "read" if outcome.detail.endswith("rows") else "refused")] += 1
            if not outcome.ok or seconds > TIME_LIMIT:
                failures.append(f"{case.name} ({case.path.name}, {seconds:.1f}s): {outcome.detail}")
    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"{sum(kinds.values())} inputs, seed {args.seed}: {len(failures)} failures; "
          f"slowest {slowest[0]:.2f}s ({slowest[1]}); peak memory {peak_mb:.0f} MB")
    for (kind, outcome), n in sorted(kinds.items()):
        print(f"  {n:6d}  {outcome:8s} {kind}")
    for failure in failures:
        print("FAIL", failure)
    if failures or peak_mb > MEMORY_LIMIT_MB:
        sys.exit(1)


if __name__ == "__main__":
    main()
