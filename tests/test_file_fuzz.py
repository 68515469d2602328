"""Fuzzing the readers of options, adaptations, Q-tables and --config files (tests/file_fuzzer.py):
every mutant is read correctly or refused with one line naming the file; never a traceback,
never a silent acceptance. ``python benchmarks/fuzz_files.py`` runs the long campaign."""

from file_fuzzer import campaign


def test_mutated_files_are_read_correctly_or_refused_with_one_line(tmp_path):
    verdicts = campaign(tmp_path, mutants_per_kind=60, seed=1)
    assert verdicts.findings == []
    assert verdicts.read > 6 and verdicts.refused > 100  # both outcomes occur: the judge sees both
