"""The trace readers under a seeded fuzzer (tests/trace_fuzz.py): a few hundred mutated traces
and mapping files, each valid one read exactly, each invalid one refused with one error line
naming the file (and the line), nothing else. ``benchmarks/fuzz_traces.py`` runs thousands."""

from __future__ import annotations

import random

from trace_fuzz import make_case, run_case


def test_fuzzed_traces_are_read_exactly_or_refused_with_one_line(tmp_path):
    rng = random.Random(1606)
    outcomes = [run_case(make_case(rng, tmp_path, i)) for i in range(400)]
    failures = [f"{o.case.name} ({o.case.path.name}): {o.detail}" for o in outcomes if not o.ok]
    assert failures == []
    kinds = {o.case.expect for o in outcomes}
    assert kinds >= {"rows", "error"}  # both outcomes were exercised
