"""Option mining: the extraction rule (docs/commands/mine.md), batch independence, options.yaml, the command."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from collections import defaultdict
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from autocop_cli.errors import AutocopError, InputError
from autocop_cli.mining import (
    Goal, IncrementalMiner, MineParams, Option, OptionSet, StateOptions, mine, mine_trace,
    options_document, read_options, write_options,
)
from autocop_cli.traces import TraceHeader, TraceRow, TraceWriter

GOAL = Goal(frozenset({(60, 0, 4)}))


def rows_of(*steps, episode=0, start_t=0):
    """Rows from (state, action, reward, next_state[, done[, event]]) steps."""
    rows = []
    for t, step in enumerate(steps, start_t):
        state, action, reward, next_state, *rest = step
        done = rest[0] if rest else False
        event = rest[1] if len(rest) > 1 else None
        rows.append(TraceRow(t, episode, state, action, float(reward), next_state, done, event=event))
    return rows


def options_by_state(option_set):
    return {s.state: [(o.actions, o.count) for o in s.options] for s in option_set.states}


OVERTAKE = rows_of(
    ((60, 0, 4), "straight", 8, (60, 0, 2)),
    ((60, 0, 2), "straight", 0, (60, 0, 1)),
    ((60, 0, 1), "steer_left", -5, (60, 1, 4)),
    ((60, 1, 4), "steer_right", 8, (60, 0, 4)),
    ((60, 0, 4), "straight", 8, (60, 0, 4)),
)


def test_on_occurrences_hears_each_counted_occurrence_once_shortest_first_with_its_end_row():
    heard = []
    miner = IncrementalMiner(GOAL, on_occurrences=lambda found, end: heard.append((list(found), end)))
    miner.feed(OVERTAKE[:2])
    assert heard == []  # nothing has reached the goal yet
    miner.feed(OVERTAKE[2:])
    assert heard == [(
        [((60, 0, 1), ("steer_left", "steer_right")), ((60, 0, 2), ("straight", "steer_left", "steer_right"))],
        OVERTAKE[3],
    )]
    counted = {(s.state, o.actions): o.count for s in miner.snapshot().states for o in s.options}
    assert counted == {occurrence: 1 for occurrence in heard[0][0]}


def test_a_window_seen_again_is_counted_and_heard_again_with_its_own_end_row():
    heard = []
    miner = IncrementalMiner(
        GOAL, on_occurrences=lambda found, end: heard.append((list(found), end)), remember_windows=True
    )
    again = rows_of(*[(r.state, r.action, r.reward, r.next_state) for r in OVERTAKE], start_t=5)
    miner.feed(OVERTAKE)
    miner.feed(again)  # the same window, later (what the online loop feeds a repeated maneuver)
    assert [found for found, _ in heard] == [heard[0][0], heard[0][0]]
    assert [end for _, end in heard] == [OVERTAKE[3], again[3]]
    assert {(s.state, o.actions): o.count for s in miner.snapshot().states for o in s.options} == {
        occurrence: 2 for occurrence in heard[0][0]
    }
    other = rows_of(*[(r.state, r.action, 2 * r.reward, r.next_state) for r in OVERTAKE], start_t=10)
    miner.feed(other)  # the same states and actions, other rewards: their own returns
    means = {(s.state, o.actions): o.mean_return for s in miner.snapshot().states for o in s.options}
    overtake = -5 + 0.6 * 8  # the return of steer_left, steer_right (gamma 0.6)
    assert means[(60, 0, 1), ("steer_left", "steer_right")] == pytest.approx((overtake + overtake + 2 * overtake) / 3)


def test_every_non_goal_row_starts_a_candidate_that_ends_at_the_goal():
    result = mine([OVERTAKE], GOAL)
    assert options_by_state(result) == {
        (60, 0, 2): [(("straight", "steer_left", "steer_right"), 1)],
        (60, 0, 1): [(("steer_left", "steer_right"), 1)],
    }
    # (60,1,4) -> [steer_right] has one action: below min_len 2. Goal states start nothing.
    by_state = {s.state: s.options[0] for s in result.states}
    assert by_state[(60, 0, 1)].mean_return == pytest.approx(-5 + 0.6 * 8)
    assert by_state[(60, 0, 2)].mean_return == pytest.approx(0 + 0.6 * -5 + 0.36 * 8)


def test_identical_sequences_are_counted_and_sorted_by_count_then_actions():
    rows = []
    for k in range(3):
        rows += rows_of(
            ((60, 0, 1), "steer_left", -5, (60, 1, 4)),
            ((60, 1, 4), "steer_right", 8, (60, 0, 4)),
            start_t=len(rows),
        )
    rows += rows_of(
        ((60, 0, 1), "steer_left", -5, (60, 1, 4)),
        ((60, 1, 4), "speed_up", -5, (70, 1, 4)),
        ((70, 1, 4), "slow_down", -5, (60, 1, 4)),
        ((60, 1, 4), "steer_right", 8, (60, 0, 4)),
        ((60, 0, 1), "a_first", 0, (60, 0, 2)),
        ((60, 0, 2), "x", 0, (60, 0, 4)),
        start_t=len(rows),
    )
    got = options_by_state(mine([rows], GOAL))
    assert got[(60, 0, 1)] == [
        (("steer_left", "steer_right"), 3),
        (("a_first", "x"), 1),
        (("steer_left", "speed_up", "slow_down", "steer_right"), 1),
    ]
    assert mine([rows], GOAL, MineParams(min_count=2)).states[0].options == (
        Option(("steer_left", "steer_right"), 3, pytest.approx(-5 + 0.6 * 8)),
    )


def test_sequences_longer_than_max_len_are_not_options():
    loop = [((1,), "a", -1, (2,)), ((2,), "b", -1, (1,))] * 3 + [((1,), "c", 1, (9,))]
    rows = rows_of(*loop)
    goal = Goal(frozenset({(9,)}))
    lengths = {len(o.actions) for s in mine([rows], goal, MineParams(max_len=4)).states for o in s.options}
    assert lengths == {2, 3, 4}
    lengths = {len(o.actions) for s in mine([rows], goal, MineParams(max_len=10)).states for o in s.options}
    assert lengths == {2, 3, 4, 5, 6, 7}


def test_no_sequence_crosses_an_episode_boundary_or_a_gap():
    truncated = rows_of(((1,), "a", 0, (2,)), ((2,), "b", 0, (3,)), episode=0)
    following = rows_of(((3,), "c", 0, (2,)), ((2,), "d", 0, (9,)), episode=1, start_t=2)
    goal = Goal(frozenset({(9,)}))
    assert options_by_state(mine([truncated + following], goal)) == {(3,): [(("c", "d"), 1)]}
    gap = rows_of(((1,), "a", 0, (2,)), ((5,), "b", 0, (3,)), ((3,), "c", 0, (9,)))
    assert options_by_state(mine([gap], goal)) == {(5,): [(("b", "c"), 1)]}


def test_done_and_goal_events_end_a_candidate():
    rows = rows_of(
        ((0, 0, True), "east", -1, (0, 1, True)),
        ((0, 1, True), "pickup", 10, (0, 1, False), False, "pickup"),
        ((0, 1, False), "south", -1, (1, 1, False)),
        ((1, 1, False), "dropoff", 20, (1, 1, False), True),
    )
    got = options_by_state(mine([rows], Goal(frozenset())))
    assert got == {(0, 0, True): [(("east", "pickup"), 1)], (0, 1, False): [(("south", "dropoff"), 1)]}
    plain = [TraceRow(r.t, r.episode, r.state, r.action, r.reward, r.next_state, r.done) for r in rows]

    def pickup_event(state, action, next_state):
        return "pickup" if action == "pickup" else None

    assert options_by_state(mine([plain], Goal(frozenset(), pickup_event))) == got


def test_adaptation_tokens_are_kept_and_self_references_dropped():
    rows = rows_of(
        ((60, 0, 2), "straight", 0, (60, 0, 1)),
        ((60, 0, 1), "Context_60_0_1", 3, (60, 0, 4)),
        ((60, 0, 4), "speed_up", -6, (70, 0, 4)),
        ((70, 0, 4), "steer_left", -5, (70, 1, 4)),
        ((70, 1, 4), "Context_70_0_4", 0, (60, 0, 4)),
    )
    got = options_by_state(mine([rows], GOAL))
    assert got[(60, 0, 2)] == [(("straight", "Context_60_0_1"), 1)]
    # From (70,0,4) the sequence would execute its own adaptation Context_70_0_4: a cycle.
    assert (70, 0, 4) not in got


def test_params_are_checked():
    with pytest.raises(AutocopError, match="max_len"):
        MineParams(max_len=0)
    with pytest.raises(AutocopError, match="min_len 5 is above max_len 3"):
        MineParams(max_len=3, min_len=5)
    with pytest.raises(AutocopError, match="gamma"):
        MineParams(gamma=1.5)


# ---- batch independence and the reference rule ------------------------------------------------


def reference_mine(rows, goal_states, params):
    """The extraction rule read literally: for each row, scan forward; no incremental state at all."""
    found = defaultdict(lambda: [0, 0.0])
    for i, start in enumerate(rows):
        if start.state in goal_states:
            continue
        for j in range(i, min(i + params.max_len, len(rows))):
            row = rows[j]
            if j > i:
                before = rows[j - 1]
                if row.episode != before.episode or row.state != before.next_state:
                    break
            if row.next_state in goal_states or row.event is not None or row.done:
                actions = tuple(r.action for r in rows[i : j + 1])
                if len(actions) >= params.min_len:
                    entry = found[(start.state, actions)]
                    entry[0] += 1
                    entry[1] += sum(params.gamma**k * r.reward for k, r in enumerate(rows[i : j + 1]))
                break
    return {key: (count, total / count) for key, (count, total) in found.items() if count >= params.min_count}


@st.composite
def random_traces(draw):
    n = draw(st.integers(0, 120))
    rows, state, episode = [], draw(st.integers(0, 4)), 0
    for t in range(n):
        if draw(st.integers(0, 9)) == 0:
            episode += 1
        if draw(st.integers(0, 14)) == 0:
            state = draw(st.integers(0, 4))  # a gap
        next_state = draw(st.integers(0, 4))
        rows.append(TraceRow(
            t, episode, (state,), draw(st.sampled_from(["a", "b", "Context_1"])),
            float(draw(st.integers(-3, 3))), (next_state,), draw(st.integers(0, 19)) == 0,
            event=draw(st.sampled_from([None] * 15 + ["e"])),
        ))
        state = next_state
    return rows


@settings(max_examples=150, deadline=None)
@given(
    rows=random_traces(),
    batch_size=st.integers(1, 40),
    params=st.builds(MineParams, max_len=st.integers(2, 6), min_len=st.integers(1, 2), min_count=st.integers(1, 2)),
)
def test_result_is_independent_of_batch_size_and_matches_the_rule(rows, batch_size, params):
    goal = Goal(frozenset({(4,)}))
    whole = mine([rows], goal, params)
    batched = mine((rows[k : k + batch_size] for k in range(0, len(rows), batch_size)), goal, params)
    assert batched == whole
    remembering = IncrementalMiner(goal, params, remember_windows=True)  # the online loop's miner
    for k in range(0, len(rows), batch_size):
        remembering.feed(rows[k : k + batch_size])
    assert remembering.snapshot().states == whole.states
    got = {(s.state, o.actions): (o.count, o.mean_return) for s in whole.states for o in s.options}
    expected = {
        key: value for key, value in reference_mine(rows, goal.states, params).items()
        if not (key[0] == (1,) and "Context_1" in key[1])  # self-reference: a cycle
    }
    assert got.keys() == expected.keys()
    for key, (count, mean) in got.items():
        assert count == expected[key][0]
        assert math.isclose(mean, expected[key][1], abs_tol=1e-9)


@settings(max_examples=150, deadline=None)
@given(
    rows=random_traces(),
    batch_size=st.integers(1, 40),
    order=st.randoms(use_true_random=False),
    params=st.builds(MineParams, max_len=st.integers(2, 6), min_len=st.integers(1, 2), min_count=st.integers(1, 2)),
)
def test_interleaved_episodes_mine_as_the_same_episodes_one_after_another(rows, batch_size, order, params):
    """A fleet's agents logging to one file interleave their episodes' rows: read with
    ``interleaved``, each episode is mined as it would be alone, whatever the interleaving."""
    goal = Goal(frozenset({(4,)}))
    queues = defaultdict(list)
    for row in rows:
        queues[row.episode].append(row)
    mixed = []
    while queues:  # each episode's rows in order, the episodes' rows shuffled among each other
        episode = order.choice(sorted(queues))
        mixed.append(queues[episode].pop(0))
        if not queues[episode]:
            del queues[episode]
    mixed = [row._replace(t=t) for t, row in enumerate(mixed)]
    miner = IncrementalMiner(goal, params, interleaved=True)
    for k in range(0, len(mixed), batch_size):
        miner.feed(mixed[k : k + batch_size])
    assert miner.snapshot() == mine([rows], goal, params)


def test_an_interleaved_episode_name_used_again_after_done_is_another_episode():
    """A name a log uses for one agent's episodes, one after another: after a done row, the
    next row of that name starts a new episode (no sequence crosses), as a new name would."""
    goal = Goal(frozenset({(3,)}), at_termination=False)
    first = rows_of(((0,), "a", 0, (1,)), ((1,), "a", 0, (2,), True), episode=7)
    again = rows_of(((2,), "b", 0, (3,)), episode=7, start_t=2)
    miner = IncrementalMiner(goal, interleaved=True)
    miner.feed(first + again)
    assert options_by_state(miner.snapshot()) == {}  # [a, a, b] would cross the done row
    renamed = [row._replace(episode=8) for row in again]
    assert miner.snapshot() == mine([first + renamed], goal)


def test_snapshot_while_feeding_sees_the_rows_so_far():
    miner = IncrementalMiner(GOAL)
    miner.feed(OVERTAKE[:3])
    assert miner.snapshot().states == ()  # the overtake has not reached the goal yet
    miner.feed(OVERTAKE[3:])
    assert options_by_state(miner.snapshot()) == options_by_state(mine([OVERTAKE], GOAL))
    assert miner.rows == len(OVERTAKE)


# ---- options.yaml and the command -------------------------------------------------------------

HEADER = TraceHeader("driving", {"speed_limit": 60}, ["straight", "steer_left", "steer_right"], [(60, 0, 4)], {})


def write_trace(path, rows, header=HEADER):
    with TraceWriter(path, header) as out:
        for row in rows:
            out.write(row)
    return path


def test_options_yaml_round_trip(tmp_path):
    result = mine([OVERTAKE], GOAL, sim={"sim": "driving", "params": {}}, provenance={"command": "mine"})
    result = OptionSet(result.states, result.sim, result.params, result.provenance, ((60, 0, 4),))
    path = tmp_path / "options.yaml"
    write_options(path, result)
    text = path.read_text()
    assert text.startswith('{"schema":"autocop/options@1",\n"provenance":')
    assert '\n{"state":[60,0,1],"options":[{"actions":["steer_left","steer_right"],"count":1,' in text
    back = read_options(path)
    assert back.states[0].state == (60, 0, 1)
    assert [(s.state, s.options[0].actions) for s in back.states] == [(s.state, s.options[0].actions) for s in result.states]
    assert back.goal_states == ((60, 0, 4),) and back.params == MineParams() and back.sim == result.sim
    path.write_text(text.replace('"count":1,', '"count":"many",', 1))
    with pytest.raises(InputError, match=r"options.yaml:7: field 'states\[0\]\.options\[0\]\.count': expected an integer, got 'many'"):
        read_options(path)
    path.write_text(text.replace('"count":1,', '"count":0,', 1))
    with pytest.raises(InputError, match=r"options.yaml:7: field 'states\[0\]\.options\[0\]\.count': expected an integer >= 1, got 0"):
        read_options(path)
    # an option twice in its state (learning keys a value by its actions: one was lost)
    line = next(line for line in text.splitlines() if line.startswith('{"state":[60,0,1],'))
    entry = json.loads(line.rstrip(","))
    entry["options"].append(entry["options"][0])
    path.write_text(text.replace(line, json.dumps(entry, separators=(",", ":")) + ("," if line.endswith(",") else "")))
    with pytest.raises(InputError, match=rf"field 'states\[0\]\.options\[{len(entry['options']) - 1}\]\.actions': "
                                         r"expected each option of a state once"):
        read_options(path)


def test_mine_trace_output_is_byte_identical_whatever_the_batch_size(tmp_path):
    trace = write_trace(tmp_path / "trace.jsonl", OVERTAKE * 1)
    texts = set()
    for batch_size in (1, 2, 500):
        out = tmp_path / f"options-{batch_size}.yaml"
        mine_trace(trace, out, batch_size=batch_size)
        texts.add(out.read_text())
    assert len(texts) == 1
    (text,) = texts
    assert '"file":"trace.jsonl"' in text and str(tmp_path) not in text


def run_cli(*args, cwd, stdin=None):
    """``autocop mine ARGS`` in ``cwd``, fed ``stdin`` (bytes) on its standard input."""
    result = subprocess.run([sys.executable, "-m", "autocop_cli", "mine", *map(str, args)],
                            capture_output=True, input=stdin, cwd=cwd)
    return subprocess.CompletedProcess(result.args, result.returncode, result.stdout.decode(),
                                       result.stderr.decode())


def _recorded(tmp_path, kind):
    """A short driving trace written by ``autocop record`` as trace.jsonl, trace.csv or either
    gzip-compressed."""
    import gzip

    from autocop_cli.record import record

    plain = tmp_path / ("trace.csv" if kind.startswith("csv") else "trace.jsonl")
    record("driving", plain, steps=1500, seed=0)
    if not kind.endswith(".gz"):
        return plain
    packed = plain.with_name(plain.name + ".gz")
    packed.write_bytes(gzip.compress(plain.read_bytes(), mtime=0))
    return packed


@pytest.mark.parametrize("kind", ["jsonl", "csv", "jsonl.gz", "csv.gz"])
def test_cli_mines_standard_input_as_it_mines_the_same_file(tmp_path, kind):
    """`gunzip -c t.jsonl.gz | autocop mine -`, `ssh robot cat t.csv | autocop mine -`: the
    format is told by the first bytes; the options are the file's, byte for byte, but for the
    input's name in the provenance, <stdin>, whose sha256 is that of the bytes piped in."""
    import hashlib

    trace = _recorded(tmp_path, kind)
    data = trace.read_bytes()
    from_file = run_cli(trace.name, "-o", "file.yaml", cwd=tmp_path)
    piped = run_cli("-", "-o", "piped.yaml", "--json", "piped.json", cwd=tmp_path, stdin=data)
    assert from_file.returncode == piped.returncode == 0, from_file.stderr + piped.stderr
    # the summary, all but "wrote ..."
    assert piped.stdout.splitlines()[:-1] == from_file.stdout.splitlines()[:-1]
    digest = hashlib.sha256(data).hexdigest()
    entry = {"file": "<stdin>", "sha256": digest}
    assert read_options(tmp_path / "piped.yaml").provenance["inputs"] == [entry]
    assert json.loads((tmp_path / "piped.json").read_text())["provenance"]["inputs"] == [entry]
    named = f'{{"file":"{trace.name}","sha256":"{digest}"}}'
    assert named in (tmp_path / "file.yaml").read_text()
    assert (tmp_path / "piped.yaml").read_text() == (tmp_path / "file.yaml").read_text().replace(
        named, f'{{"file":"<stdin>","sha256":"{digest}"}}')


def test_cli_standard_input_among_files_is_one_stream_of_them(tmp_path):
    """`-` is one trace of several (a stream of its own), given once: it is read once."""
    trace = _recorded(tmp_path, "jsonl")
    (tmp_path / "copy.csv").write_bytes(_recorded(tmp_path, "csv").read_bytes())
    files = run_cli("trace.jsonl", "copy.csv", "-o", "files.yaml", cwd=tmp_path)
    mixed = run_cli("-", "copy.csv", "-o", "mixed.yaml", cwd=tmp_path, stdin=trace.read_bytes())
    assert files.returncode == mixed.returncode == 0, files.stderr + mixed.stderr
    mixed_options = read_options(tmp_path / "mixed.yaml")
    assert [e["file"] for e in mixed_options.provenance["inputs"]] == ["<stdin>", "copy.csv"]
    assert mixed_options.states == read_options(tmp_path / "files.yaml").states
    data = trace.read_bytes()
    twice = run_cli("-", "-", "-o", "twice.yaml", cwd=tmp_path, stdin=data)
    assert (twice.returncode, twice.stderr) == (
        1, "error: -: standard input is given twice; it holds one trace, read once\n")
    on_workers = run_cli("-", "--workers", "2", "-o", "dask.yaml", cwd=tmp_path, stdin=data)
    assert (on_workers.returncode, on_workers.stderr) == (
        1, "error: -: standard input is read by this process, not by a Dask worker: "
           "mine it without --workers and --scheduler\n")
    assert not any((tmp_path / name).exists() for name in ("twice.yaml", "dask.yaml"))


def test_cli_a_bad_row_on_standard_input_is_named_at_its_line_and_nothing_is_written(tmp_path):
    import gzip
    import re

    good = _recorded(tmp_path, "jsonl").read_bytes()
    lines = good.splitlines(keepends=True)
    lines[4] = re.sub(rb'"reward":[^,]*', b'"reward":"x"', lines[4])
    csv_lines = _recorded(tmp_path, "csv").read_bytes().splitlines(keepends=True)
    csv_lines[6] = csv_lines[6].replace(b",", b",,", 1)
    cases = {
        b"".join(lines): "error: <stdin>:5: field 'reward': expected a finite number, got 'x'",
        b"".join(csv_lines): "error: <stdin>:7: expected 14 fields, got '15 fields'",
        gzip.compress(good)[:-30]: "error: <stdin>: expected a whole gzip-compressed trace (it "
                                   "starts with gzip's magic bytes, 1f 8b), got a stream cut short",
        b"": "error: <stdin>: expected a trace: a header line or row and rows, found nothing "
             "(standard input is empty)",
    }
    for data, error in cases.items():
        result = run_cli("-", "-o", "options.yaml", cwd=tmp_path, stdin=data)
        assert (result.returncode, result.stderr.splitlines()) == (1, [error])
        assert not (tmp_path / "options.yaml").exists()


def test_cli_standard_input_from_a_terminal_or_closed_is_refused_not_waited_for(tmp_path):
    """`autocop mine -` typed without a pipe would wait for a trace typed in: it says how to
    give one; so does `autocop mine - <&-` (no standard input at all)."""
    import os
    import pty

    leader, follower = pty.openpty()
    try:
        result = subprocess.run([sys.executable, "-m", "autocop_cli", "mine", "-"], stdin=follower,
                                capture_output=True, text=True, cwd=tmp_path, timeout=60)
    finally:
        os.close(leader)
        os.close(follower)
    assert result.returncode == 1
    assert result.stderr == ("error: -: standard input is a terminal: pipe a trace into it "
                             "(gunzip -c t.jsonl.gz | ...)\n")
    closed = subprocess.run([sys.executable, "-m", "autocop_cli", "mine", "-"], capture_output=True,
                            text=True, cwd=tmp_path, timeout=60, preexec_fn=lambda: os.close(0))
    assert (closed.returncode, closed.stderr) == (
        1, "error: -: there is no standard input (it is closed): pipe a trace into it\n")


def test_the_warnings_past_the_first_five_are_counted_in_one_line(tmp_path):
    rows = [TraceRow(t, 0, (t % 2,), "a", 0.0, (5,), False) for t in range(8)]  # every row after the first a gap
    path = tmp_path / "t.jsonl"
    with TraceWriter(path, TraceHeader(None, {}, ["a"], [(5,)], {})) as out:
        for row in rows:
            out.write(row)
    heard = []
    mine_trace(path, tmp_path / "options.yaml", on_warning=heard.append)
    assert len(heard) == 6 and all(": gap in the trace: " in message for message in heard[:5])
    assert heard[5] == f"2 more warnings (gaps) in {path}"


def test_cli_mines_a_recorded_trace_with_no_other_flag(tmp_path):
    write_trace(tmp_path / "trace.jsonl", OVERTAKE)
    result = run_cli("trace.jsonl", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    assert lines[0] == "2 options in 2 states"
    assert lines[1].split() == ["state", "executions", "top", "option"]
    assert lines[2].split() == ["[60,", "0,", "1]", "1", "steer_left,", "steer_right"]
    assert lines[3].split() == ["[60,", "0,", "2]", "1", "straight,", "steer_left,", "steer_right"]
    assert read_options(tmp_path / "options.yaml").sim == {"sim": "driving", "params": {"speed_limit": 60}}


def test_cli_goal_state_for_a_headerless_trace_and_no_goal_is_an_error(tmp_path):
    write_trace(tmp_path / "plain.jsonl", OVERTAKE, header=None)
    result = run_cli("plain.jsonl", cwd=tmp_path)
    assert result.returncode == 1
    # the file is named (of several traces, which has no goal?)
    assert result.stderr.startswith("error: plain.jsonl: no goal: ")
    assert not (tmp_path / "options.yaml").exists()
    result = run_cli("plain.jsonl", "--goal-state", "60,1,4", "-o", "o.yaml", "--min-len", "1", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    states = {s.state for s in read_options(tmp_path / "o.yaml").states}
    assert states == {(60, 0, 4), (60, 0, 2), (60, 0, 1)}  # each reaches (60,1,4) by steer_left


def test_cli_goal_state_of_another_length_than_the_trace_states_is_an_error(tmp_path):
    """A mistyped --goal-state (two values for three-valued states) can never be met: it used to
    give "0 options in 0 states" and exit 0."""
    write_trace(tmp_path / "plain.jsonl", OVERTAKE, header=None)
    result = run_cli("plain.jsonl", "--goal-state", "60,1", "-o", "o.yaml", cwd=tmp_path)
    assert result.returncode == 1
    assert result.stderr.strip() == "error: goal state [60, 1]: 2 values, but the states of plain.jsonl have 3, like [60, 0, 4]"
    assert not (tmp_path / "o.yaml").exists()
    result = run_cli("plain.jsonl", "--goal-state", "60", "-o", "o.yaml", cwd=tmp_path)  # it said "1 values"
    assert result.stderr.strip() == "error: goal state [60]: 1 value, but the states of plain.jsonl have 3, like [60, 0, 4]"


def test_cli_mines_the_issue_foreign_log_with_a_sim_goal(tmp_path):
    log = tmp_path / "cars.log"
    log.write_text(
        "Speed,Lane,Proximity,action,Speed,next_lane,next_proximity,crashes,wrong_lane,over_speed\n"
        "60,0,2,straight,60,0,1,0,0,0\n60,0,1,steer_left,60,1,4,0,0,0\n60,1,4,steer_right,60,0,4,0,1,0\n"
    )
    (tmp_path / "map.yaml").write_text("{state: [0, 1, 2], action: 3, next_state: [4, 5, 6], reward: 0}\n")
    result = run_cli("cars.log", "--mapping", "map.yaml", "--sim", "driving", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    option_set = read_options(tmp_path / "options.yaml")
    assert option_set.goal_states == ((60, 0, 4),) and option_set.sim["sim"] == "driving"
    assert {s.state: s.options[0].actions for s in option_set.states} == {
        (60, 0, 2): ("straight", "steer_left", "steer_right"), (60, 0, 1): ("steer_left", "steer_right"),
    }
    inputs = [i["file"] for i in option_set.provenance["inputs"]]
    assert inputs == ["cars.log", "map.yaml"]


COMMITTED = Path(__file__).resolve().parent.parent / "traces" / "driving.jsonl"


def test_committed_driving_trace_yields_the_paper_overtakes():
    result = mine_trace(COMMITTED)
    top = {s.state: s.options[0].actions for s in result.states}
    assert top[(60, 0, 1)] == ("steer_left", "steer_right")
    assert top[(50, 0, 1)] == ("steer_left", "speed_up", "steer_right")


def test_options_file_is_the_yaml_of_its_document(tmp_path):
    import yaml

    states = (  # (each position of a state holds one kind of value: states.py)
        StateOptions(("east", 3, False), (Option(("east", "Context_2_4_false"), 3, -1e-7), Option(("on", "60"), 1, 12.5))),
        StateOptions(("x y", -4, True), (Option(("a b", 'q"uote'), 2, 1 / 3),)),
    )
    option_set = OptionSet(states, None, MineParams(), {"command": "mine"}, (("goal", 1, True),))
    path = tmp_path / "options.yaml"
    write_options(path, option_set)
    assert json.loads(path.read_text()) == options_document(option_set)
    assert yaml.safe_load(path.read_text()) == options_document(option_set)
    assert '{"actions":["east","Context_2_4_false"],"count":3,"mean_return":-0.0}' in path.read_text()
    assert read_options(path).states[1].options[0].mean_return == round(1 / 3, 6)
    empty = OptionSet((), None, MineParams(), {}, ())
    write_options(path, empty)
    assert json.loads(path.read_text()) == yaml.safe_load(path.read_text()) == options_document(empty)


WAREHOUSE = COMMITTED.with_name("warehouse.jsonl")


def test_sim_goal_events_on_a_foreign_log_match_the_recorded_events(tmp_path):
    import json

    header, *lines = WAREHOUSE.read_text().splitlines()[:3001]
    plain = tmp_path / "plain.jsonl"  # no header, no events: the goal comes from --sim
    with_events = tmp_path / "events.jsonl"
    with_events.write_text("\n".join([header, *lines]) + "\n")
    rows = [json.loads(line) for line in lines]
    assert any("event" in row for row in rows)
    plain.write_text("".join(json.dumps({k: v for k, v in row.items() if k != "event"}) + "\n" for row in rows))
    heard: list[str] = []
    recorded = mine_trace(with_events, sim="warehouse", on_warning=heard.append)  # its own simulator: nothing said
    from_sim = mine_trace(plain, sim="warehouse", on_warning=heard.append)  # no header: nothing to compare
    assert from_sim.sim["sim"] == "warehouse"
    assert from_sim.states == recorded.states and len(recorded.states) > 10
    assert heard == []
    # another simulator than the header's is allowed (a model's goal for a system's log), and said:
    # the driving goal on the warehouse's log was taken without a word
    mine_trace(with_events, sim="driving", on_warning=heard.append)
    assert heard == [f"{with_events}: recorded on 'warehouse'; its options end at the goal of 'driving' (--sim)"]


def test_the_summary_keeps_every_column_whatever_the_length_of_the_action_names():
    """A top option of 5,000-character action names used to squeeze the state column out of
    the table (Rich fits a table to its console's width)."""
    from autocop_cli.mining import summary

    name = "a" * 5000
    option_set = OptionSet(
        (StateOptions((0, 0), (Option((name, name + "b"), 3, -1.0),)), StateOptions((1, 0), (Option((name,) * 3, 2, -2.0),))),
        None, MineParams(), {}, (),
    )
    lines = summary(option_set).splitlines()
    assert lines[1].split() == ["state", "executions", "top", "option"]
    assert lines[2] == f"[0, 0]           3  {name}, {name}b"
    assert lines[3] == f"[1, 0]           2  {name}, {name}, {name}"


def test_mining_no_option_says_why_and_learn_does_not_blame_the_values(tmp_path):
    """A trace whose one episode never reaches the goal: mine says what no sequence reached,
    and learn that there was nothing to choose (it said no option was worth more than the best
    atomic action)."""
    rows = [TraceRow(t, 0, (t % 4, 0), "east", -1.0, ((t + 1) % 4, 0), False) for t in range(40)]
    write_trace(tmp_path / "t.jsonl", rows, header=None)
    result = run_cli("t.jsonl", "--goal-state", "9,9", "-o", "o.yaml", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert result.stdout.splitlines()[:2] == [
        "0 options in 0 states",
        "no option: no sequence of 2 to 10 actions ends at a goal state ([9, 9]), a goal event or an episode's termination",
    ]
    learned = subprocess.run(
        [sys.executable, "-m", "autocop_cli", "learn", "o.yaml", "--sim", "warehouse", "--episodes", "2", "-o", "a.yaml"],
        cwd=tmp_path, capture_output=True, text=True,
    )
    assert learned.returncode == 0, learned.stderr
    assert "no adaptations: the options file holds no option to choose (autocop mine found none)" in learned.stdout.splitlines()
