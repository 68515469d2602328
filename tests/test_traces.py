"""Trace files: writing, reading back, foreign logs through a mapping, and every bad input."""

from __future__ import annotations

import json
import subprocess
import sys
import warnings

import pytest

from autocop_cli.errors import AutocopError, InputError
from autocop_cli.traces import TraceHeader, TraceRow, TraceWriter, load_mapping, read_trace

HEADER = TraceHeader(
    "driving", {"speed_limit": 60}, ["straight", "slow_down", "speed_up", "steer_left", "steer_right"],
    [(60, 0, 4)], {"autocop": "test"},
)
ROWS = [
    TraceRow(0, 0, (60, 0, 4), "straight", 8.0, (60, 0, 2), False),
    TraceRow(1, 0, (60, 0, 2), "straight", 0.0, (60, 0, 1), False),
    TraceRow(2, 0, (60, 0, 1), "Context_60_0_1", 3.0, (60, 0, 4), False,
             source="adaptation:Context_60_0_1", ticks=2),
    TraceRow(4, 1, (0, 1, 4), "steer_right", -6.0, (0, 0, 4), True, event="dropoff"),
]


def all_rows(path, **kwargs):
    header, batches = read_trace(path, **kwargs)
    return header, [row for batch in batches for row in batch]


def write_text(tmp_path, name, text, mode="w"):
    path = tmp_path / name
    if isinstance(text, bytes):
        path.write_bytes(text)
    else:
        path.write_text(text, encoding="utf-8")
    return path


@pytest.mark.parametrize("suffix", ["jsonl", "csv"])
def test_written_trace_reads_back_identical(tmp_path, suffix):
    path = tmp_path / f"trace.{suffix}"
    with TraceWriter(path, HEADER) as out:
        for row in ROWS:
            out.write(row)
    header, rows = all_rows(path, on_warning=lambda m: None)
    assert header == HEADER
    assert rows == ROWS


def test_jsonl_rows_carry_optional_fields_only_when_not_default(tmp_path):
    path = tmp_path / "trace.jsonl"
    with TraceWriter(path, HEADER) as out:
        for row in ROWS:
            out.write(row)
    lines = path.read_text().splitlines()
    assert lines[1] == ('{"t":0,"episode":0,"state":[60,0,4],"action":"straight","reward":8.0,'
                        '"next_state":[60,0,2],"done":false}')
    assert '"source":"adaptation:Context_60_0_1"' in lines[3] and '"ticks":2' in lines[3]
    assert '"event":"dropoff"' in lines[4] and '"source"' not in lines[4]


@pytest.mark.parametrize("suffix", ["jsonl", "csv"])
def test_tick_logger_writes_what_write_fields_writes(tmp_path, suffix):
    """record's batched tick logger and write_fields give the same bytes, rows repeated across
    batches and episodes included, and the logger tells of each new row once, in order."""
    actions = HEADER.actions
    ticks = [
        (0, 0, (60, 0, 4), 0, 8.0, (60, 0, 2), False, None),
        (1, 0, (60, 0, 2), 0, 0.0, (60, 0, 1), False, None),
        (2, 0, (60, 0, 1), 4, -6.0, (60, 0, 4), True, "dropoff"),
        (3, 1, (60, 0, 4), 0, 8.0, (60, 0, 2), False, None),  # a repeated transition
        (4, 1, (60, 0, 2), 0, 0.5, (60, 0, 1), False, None),  # the same one, another reward
        (5, 2, (60, 0, 1), 4, -6.0, (60, 0, 4), True, None),  # the same one, no event
    ]
    logged, written = tmp_path / f"logged.{suffix}", tmp_path / f"written.{suffix}"
    new_rows = []
    with TraceWriter(logged, HEADER) as out:
        log = out.tick_logger(actions, on_new_row=lambda *row: new_rows.append(row))
        log(ticks[:4])
        log(ticks[4:])
    with TraceWriter(written, HEADER) as out:
        for t, episode, state, action, reward, next_state, terminated, event in ticks:
            out.write_fields(t, episode, state, actions[action], reward, next_state, terminated, event=event)
    assert logged.read_bytes() == written.read_bytes()
    seen = [(s, actions[a], r, n) for _, _, s, a, r, n, _, _ in ticks]
    assert new_rows == (seen if suffix == "csv" else [seen[0], seen[1], seen[2], seen[4], seen[5]])


def test_writer_leaves_nothing_behind_on_error(tmp_path):
    path = tmp_path / "trace.jsonl"
    with pytest.raises(RuntimeError):
        with TraceWriter(path, HEADER) as out:
            out.write(ROWS[0])
            raise RuntimeError("recording failed")
    assert list(tmp_path.iterdir()) == []


def test_writer_refuses_values_a_trace_cannot_hold(tmp_path):
    with pytest.raises(AutocopError, match="finite"):
        with TraceWriter(tmp_path / "t.jsonl", None) as out:
            out.write_fields(0, 0, (1,), "a", float("nan"), (2,), False)
    with pytest.raises(AutocopError, match="tuple"):
        with TraceWriter(tmp_path / "t.jsonl", None) as out:
            out.write_fields(0, 0, [1], "a", 0.0, (2,), False)
    with pytest.raises(AutocopError, match=r"\.jsonl or \.csv"):
        TraceWriter(tmp_path / "t.txt", None)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("suffix", [".jsonl", ".csv"])
@pytest.mark.parametrize("state, next_state, action, expected", [
    ((2**70,), (1,), "a", r"trace state \[1180591620717411303424\]: expected integers within 64 bits"),
    ((), (1,), "a", r"trace state \(\): expected a non-empty tuple"),
    (("x\ud800",), ("y",), "a", r"trace state .*: expected text UTF-8 can hold, got a lone surrogate"),
    (("x",), ("y",), "go\udc00", r"trace action .*: expected text UTF-8 can hold"),
    (("x" * 1_100_000,), ("y",), "a", r"expected (lines of at most 1,048,576 bytes|a state of at most 131,072 characters)"),
])
def test_the_writer_refuses_what_a_reader_would_refuse(tmp_path, suffix, state, next_state, action, expected):
    """record and online wrote these (a state integer beyond 64 bits, an empty state, text with
    a lone surrogate, a line beyond the reader's 1 MiB) and mine refused the file, or the write
    failed with UnicodeEncodeError (an internal error); an empty state shifted a CSV row."""
    with pytest.raises(AutocopError, match=expected):
        with TraceWriter(tmp_path / f"t{suffix}", None) as out:
            out.write_fields(0, 0, state, action, 0.0, next_state, False)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("suffix", [".jsonl", ".csv"])
def test_the_writer_refuses_a_tick_that_does_not_increase(tmp_path, suffix):
    """A reader refuses it (ticks increase through a file); the writer wrote it."""
    with pytest.raises(AutocopError, match=r"trace row t=3: expected a tick index greater than the previous row's \(5\)"):
        with TraceWriter(tmp_path / f"a{suffix}", None) as out:
            out.write_fields(5, 0, (1,), "a", 0.0, (2,), False)
            out.write_fields(3, 0, (2,), "a", 0.0, (3,), False)
    rows = [TraceRow(t, 0, (t,), "a", 0.0, (t + 1,), False) for t in (0, 1, 1)]
    with pytest.raises(AutocopError, match=r"trace row t=1: expected a tick index greater than the previous row's \(1\)"):
        with TraceWriter(tmp_path / f"b{suffix}", None) as out:
            out.write_rows(rows)
    assert list(tmp_path.iterdir()) == []


def test_csv_states_holding_text_read_back_as_written(tmp_path):
    """autocop's CSV wrote a state's text as a bare cell, which a reader types by what it holds:
    "12" came back an integer, "true" a boolean, " e " as "e", and "" or a line break were
    refused. States that hold text are written as JSON lists; those of integers and booleans in
    numbered columns, as before."""
    texts = ["a", "12", "true", " e ", "", "two\nlines", 'say "hi"', "café"]
    rows = [TraceRow(t, 0, (text, t), "go", -1.0, (texts[(t + 1) % len(texts)], t + 1), False)
            for t, text in enumerate(texts)]
    for suffix in (".csv", ".jsonl"):
        with TraceWriter(tmp_path / f"t{suffix}", None) as out:
            out.write_rows(rows)
        _, read = all_rows(tmp_path / f"t{suffix}")
        assert read == rows, suffix
    assert (tmp_path / "t.csv").read_text().splitlines()[0] == "t,episode,state,action,reward,next_state,done,source,event,ticks"
    with TraceWriter(tmp_path / "n.csv", None) as out:
        out.write_fields(0, 0, (1, True), "go", -1.0, (2, False), False)
    assert (tmp_path / "n.csv").read_text().splitlines() == [
        "t,episode,state.0,state.1,action,reward,next_state.0,next_state.1,done,source,event,ticks",
        "0,0,1,true,go,-1.0,2,false,false,atomic,,1",
    ]


def test_batches_respect_batch_size_and_keep_order(tmp_path):
    path = tmp_path / "trace.jsonl"
    with TraceWriter(path, None) as out:
        for t in range(1234):
            out.write_fields(t, 0, (t % 7,), "a", 1.0, ((t + 1) % 7,), False)
    header, batches = read_trace(path, batch_size=100)
    sizes = [len(b) for b in batches]
    assert header is None
    assert sizes == [100] * 12 + [34]
    _, rows = all_rows(path, batch_size=7)
    assert [r.t for r in rows] == list(range(1234))


def test_csv_with_json_list_states_and_typed_values(tmp_path):
    path = write_text(
        tmp_path, "trace.csv",
        't,episode,state,action,reward,next_state,done\n'
        '0,0,"[2, 3, false]",pickup,10,"[2, 3, true]",false\n'
        '1,0,"[2, 3, true]",east,-1.5,"[2, 4, true]",true\n',
    )
    header, rows = all_rows(path)
    assert header is None
    assert rows[0].state == (2, 3, False) and rows[0].next_state == (2, 3, True)
    assert rows[0].reward == 10.0 and isinstance(rows[0].reward, float)
    assert rows[1].done is True and rows[1].reward == -1.5


ISSUE_LOG = (
    "Speed,Lane,Proximity,action,Speed,next_lane,next_proximity,crashes,wrong_lane,over_speed\n"
    "50,0,2,straight,50,0,1,0,0,0\n"
    "50,0,1,L,50,1,4,0,0,0\n"
    "50,1,4,speed_up,60,1,4,0,1,0\n"
)


def test_foreign_log_through_the_issue_mapping(tmp_path):
    log = write_text(tmp_path, "cars.log", ISSUE_LOG)
    mapping = write_text(
        tmp_path, "map.yaml", "{state: [0, 1, 2], action: 3, next_state: [4, 5, 6], reward: 0, actions: {L: steer_left}}\n"
    )
    header, rows = all_rows(log, mapping=mapping)
    assert header is None
    assert [r.state for r in rows] == [(50, 0, 2), (50, 0, 1), (50, 1, 4)]
    assert [r.next_state for r in rows] == [(50, 0, 1), (50, 1, 4), (60, 1, 4)]
    assert [r.action for r in rows] == ["straight", "steer_left", "speed_up"]
    assert all(r.reward == 0.0 and not r.done and r.episode == 0 for r in rows)
    assert [r.t for r in rows] == [0, 1, 2]


def test_mapping_by_name_reward_column_and_no_header(tmp_path):
    log = write_text(tmp_path, "log.tsv", "1\tup\t2\t-1\tno\n2\tup\t3\t5.5\tyes\n")
    mapping = write_text(
        tmp_path, "map.yaml",
        "header: false\ndelimiter: \"\\t\"\nstate: 0\naction: 1\nnext_state: 2\nreward: {column: 3}\n",
    )
    _, rows = all_rows(log, mapping=mapping)
    assert [(r.state, r.action, r.reward, r.next_state) for r in rows] == [
        ((1,), "up", -1.0, (2,)), ((2,), "up", 5.5, (3,))
    ]
    named = write_text(tmp_path, "named.csv", "s,a,r,s2,end\n1,up,2,2,true\n")
    mapping = write_text(tmp_path, "m2.yaml", "state: [s]\naction: a\nnext_state: [s2]\nreward: r\ndone: end\n")
    _, rows = all_rows(named, mapping=mapping)
    assert rows == [TraceRow(0, 0, (1,), "up", 2.0, (2,), True)]


def test_mapping_errors_name_the_mapping_and_the_field(tmp_path):
    log = write_text(tmp_path, "cars.log", ISSUE_LOG)
    ambiguous = write_text(tmp_path, "a.yaml", "{state: [Speed, Lane, Proximity], action: 3, next_state: [4, 5, 6]}\n")
    with pytest.raises(InputError, match=r"a\.yaml: field 'state'.*'Speed' is at indices \[0, 4\]"):
        read_trace(log, mapping=ambiguous)
    unknown = write_text(tmp_path, "u.yaml", "{state: [0], action: 3, next_state: [4], rewrd: 1}\n")
    with pytest.raises(InputError, match=r"u\.yaml: field 'rewrd'"):
        read_trace(log, mapping=unknown)
    missing = write_text(tmp_path, "m.yaml", "{state: [0], action: nope, next_state: [4]}\n")
    with pytest.raises(InputError, match=r"m\.yaml: field 'action': expected a column of"):
        read_trace(log, mapping=missing)
    # loaded once and handed on (as `mine` does), the mapping still names its file in the error
    with pytest.raises(InputError, match=r"m\.yaml: field 'action': expected a column of"):
        read_trace(log, mapping=load_mapping(missing))


# A JSON-lines log of a system's own (structured logging): named keys, JSON's types, keys in any
# order and fields a trace does not have; the state by its variables or as one list.
JSON_LOG = (
    '{"ts": "10:00:00", "speed": 50, "lane": 0, "prox": 2, "cmd": "straight", "r": -1, '
    '"speed2": 50, "lane2": 0, "prox2": 1, "run": 3, "tick": 7, "end": false}\n'
    '\n'
    '{"cmd": 3, "r": 0.5, "speed": 50, "lane": 0, "prox": 1, "speed2": 50, "lane2": 1, "prox2": 4, '
    '"run": 3, "tick": 8, "end": 0, "by": null}\r\n'
    '{"ts": "10:00:02", "speed": 50, "lane": 1, "prox": 4, "cmd": "speed_up", "r": 2, "speed2": 60, '
    '"lane2": 1, "prox2": 4, "run": 3, "tick": 9, "end": 1, "by": "adaptation:Context_50_1_4", "goal": "limit"}\n'
)
JSON_MAPPING = ("state: [speed, lane, prox]\naction: cmd\nnext_state: [speed2, lane2, prox2]\nreward: r\n"
                "done: end\nt: tick\nepisode: run\nsource: by\nevent: goal\nactions: {'3': steer_left}\n")


def test_a_json_lines_log_is_read_through_a_mapping_of_its_keys(tmp_path):
    """A log of JSON objects was read as a delimited one: its first line the header row of one
    column ("expected a column of log.jsonl (one of {"ts": ...})"). Its first line being an
    object, its keys are its columns; each value keeps its JSON type."""
    log = write_text(tmp_path, "log.jsonl", JSON_LOG)
    mapping = write_text(tmp_path, "map.yaml", JSON_MAPPING)
    header, rows = all_rows(log, mapping=mapping)
    assert header is None
    assert rows == [
        TraceRow(7, 3, (50, 0, 2), "straight", -1.0, (50, 0, 1), False),
        TraceRow(8, 3, (50, 0, 1), "steer_left", 0.5, (50, 1, 4), False),
        TraceRow(9, 3, (50, 1, 4), "speed_up", 2.0, (60, 1, 4), True, source="adaptation:Context_50_1_4", event="limit"),
    ]
    # one key holding the state as a list; no t (the row's place), no episode (0), a constant reward
    lists = write_text(tmp_path, "lists.jsonl", '{"s": ["idle", true], "a": "go", "n": ["busy", false]}\n'
                                                '{"s": ["busy", false], "a": "go", "n": ["idle", true]}\n')
    mapping = write_text(tmp_path, "lists.yaml", "{state: s, action: a, next_state: n, reward: 1}\n")
    _, rows = all_rows(lists, mapping=mapping)
    assert rows == [TraceRow(0, 0, ("idle", True), "go", 1.0, ("busy", False), False),
                    TraceRow(1, 0, ("busy", False), "go", 1.0, ("idle", True), False)]


def test_autocop_mine_reads_a_json_lines_log_from_its_file_and_from_standard_input(tmp_path):
    write_text(tmp_path, "log.jsonl", JSON_LOG)
    write_text(tmp_path, "map.yaml", JSON_MAPPING)
    outputs = []
    for source, piped in (("log.jsonl", None), ("-", JSON_LOG)):
        done = subprocess.run([sys.executable, "-m", "autocop_cli", "mine", source, "--mapping", "map.yaml",
                               "--goal-state", "60,1,4", "-o", "-"], capture_output=True, text=True, cwd=tmp_path,
                              input=piped)
        assert done.returncode == 0, done.stderr
        outputs.append(done.stdout.replace('"file":"<stdin>"', '"file":"log.jsonl"'))
    assert outputs[0] == outputs[1]
    assert '{"actions":["steer_left","speed_up"],"count":1' in outputs[0]


def test_a_dotted_key_names_a_nested_value_of_a_json_lines_log(tmp_path):
    """What a logger nests (an object of the observation, a list of readings) is named by a path;
    a key the object has by that name, dots and all, is its own."""
    log = write_text(tmp_path, "log.jsonl",
                     '{"obs": {"speed": 50, "near": [2, 7]}, "act": {"name": "straight"}, "obs.lane": 0, '
                     '"next": {"speed": 50, "near": [1, 7]}, "next.lane": 0}\n'
                     '{"obs": {"speed": 50, "near": [1, 7]}, "act": {"name": "L"}, "obs.lane": 0, '
                     '"next": {"speed": 50, "near": [4, 7]}, "next.lane": 1}\n')
    mapping = write_text(tmp_path, "map.yaml", "state: [obs.speed, obs.lane, obs.near.0]\naction: act.name\n"
                                               "next_state: [next.speed, next.lane, next.near.0]\nactions: {L: steer_left}\n")
    _, rows = all_rows(log, mapping=mapping)
    assert rows == [TraceRow(0, 0, (50, 0, 2), "straight", 0.0, (50, 0, 1), False),
                    TraceRow(1, 0, (50, 0, 1), "steer_left", 0.0, (50, 1, 4), False)]
    write_text(tmp_path, "log.jsonl", log.read_text().replace('"near": [1, 7]}, "act"', '"near": []}, "act"'))
    with pytest.raises(InputError) as caught:  # a path that leads nowhere: the key is missing
        all_rows(log, mapping=mapping)
    assert str(caught.value) == (f"{log}:2: field 'state': expected an object with the key \"obs.near.0\" (the "
                                 "mapping's state), got none")


def test_a_json_lines_log_may_write_done_and_reward_only_where_they_are(tmp_path):
    """A logger that writes "end": true on the row an episode ends, and nothing on the others, was
    refused at line 1 ('expected an object with the key "end"'), and so was one that writes a
    reward only where there is one. An object without the key (or with null) is not done, or
    has no reward; a log where no object has it is a mapping naming the wrong key."""
    log = write_text(tmp_path, "log.jsonl", '{"s": 1, "a": "up", "n": 2}\n{"s": 2, "a": "up", "n": 3, "end": null}\n'
                                            '{"s": 3, "a": "up", "n": 4, "end": true, "r": 10}\n{"s": 1, "a": "up", "n": 2}\n')
    mapping = write_text(tmp_path, "map.yaml", "{state: [s], action: a, next_state: [n], done: end, reward: r}\n")
    rows = all_rows(log, mapping=mapping)[1]
    assert [(row.done, row.reward) for row in rows] == [(False, 0.0), (False, 0.0), (True, 10.0), (False, 0.0)]
    with pytest.raises(InputError) as caught:
        all_rows(log, mapping=write_text(tmp_path, "gain.yaml", "{state: [s], action: a, next_state: [n], reward: gain}\n"),
                 on_warning=None)  # (row 4 is a gap, read as never done)
    assert str(caught.value) == (
        f"{log}: field 'reward': expected an object with the key \"gain\" at least where a reward is given (the mapping's "
        "reward; give reward: 0 if the log has no rewards), got none in the whole log")
    mistyped = write_text(tmp_path, "mistyped.yaml", "{state: [s], action: a, next_state: [n], done: ended}\n")
    with pytest.raises(InputError) as caught:
        all_rows(log, mapping=mistyped, on_warning=None)  # (row 4 is a gap, read as never done)
    assert str(caught.value) == (
        f"{log}: field 'done': expected an object with the key \"ended\" at least where an episode ends (the mapping's "
        "done; leave done out of the mapping if no episode of the log ends), got none in the whole log")
    # a log that writes false everywhere has the key: no episode ends, and that is read as it is
    never = write_text(tmp_path, "never.jsonl", '{"s": 1, "a": "up", "n": 2, "end": false}\n{"s": 2, "a": "up", "n": 3}\n')
    mapping = write_text(tmp_path, "done.yaml", "{state: [s], action: a, next_state: [n], done: end}\n")
    assert [row.done for row in all_rows(never, mapping=mapping)[1]] == [False, False]


@pytest.mark.parametrize("edit, expected", [
    (('"r": 2,', '"r": "2",'), "log.jsonl:4: field 'reward': expected a finite number, got a string: \"2\""),
    (('"prox": 4,', '"prox": 4.0,'), "log.jsonl:4: field 'state[2]': expected a state value (an integer within "
                                     "64 bits, a boolean or a string; 4.0 is a number: write 4), got a number: 4.0"),
    (('"prox": 4,', '"prox": "4",'), "log.jsonl:4: field 'state[2]': expected an integer like position 2 of the "
                                     "state on line 1"),
    (('"cmd": "speed_up", ', ''), "log.jsonl:4: field 'action': expected an object with the key \"cmd\" (the "
                                  "mapping's action), got none"),
    (('"prox": 4,', '"prox": {"near": 4, "far": 9},'),
     "log.jsonl:4: field 'state[2]': expected a state value (an integer within 64 bits, a boolean or a string; name an "
     "object's values by dotted keys, state: [prox.near, prox.far]), got an object"),
    (('"tick": 9', '"tick": 8'), "log.jsonl:4: field 't': expected a tick index greater than the previous row's (8)"),
    (('"end": 1', '"end": 2'), "log.jsonl:4: field 'done': expected true or false (or 1 or 0), got an integer: 2"),
    (('"r": 2,', '"r": 2, "r": 3,'), "log.jsonl:4: field 'r': expected each key once in an object, got it twice"),
    (('"r": 2,', '"r": NaN,'), "log.jsonl:4: expected a JSON object"),
    # a value the mapping leaves alone, nested deeper than Python's stack (an internal error)
    (('"r": 2,', '"r": 2, "deep": ' + "[" * 5000 + "]" * 5000 + ","),
     "log.jsonl:4: expected JSON nested a few hundred levels deep at most, got deeper nesting"),
])
def test_a_bad_value_of_a_json_lines_log_is_one_line_naming_it(tmp_path, edit, expected):
    log = write_text(tmp_path, "log.jsonl", JSON_LOG.replace(*edit))
    mapping = write_text(tmp_path, "map.yaml", JSON_MAPPING)
    with pytest.raises(InputError) as caught:
        all_rows(log, mapping=mapping)
    assert str(caught.value).startswith(f"{tmp_path}/{expected}"), str(caught.value)


def test_a_mapping_a_json_lines_log_cannot_be_read_by_is_refused_naming_its_field(tmp_path):
    log = write_text(tmp_path, "log.jsonl", JSON_LOG)
    for text, expected in (
        (JSON_MAPPING.replace("action: cmd", "action: 4"), "map.yaml: field 'action': expected a key of the objects of "),
        ("header: false\n" + JSON_MAPPING, "map.yaml: field 'header': expected no 'header: false' "),
        ("delimiter: ';'\n" + JSON_MAPPING, "map.yaml: field 'delimiter': expected no delimiter "),
    ):
        mapping = write_text(tmp_path, "map.yaml", text)
        with pytest.raises(InputError) as caught:
            read_trace(log, mapping=mapping)
        assert str(caught.value).startswith(f"{tmp_path}/{expected}"), str(caught.value)


# A log names its episodes as its system does: run ids, sessions (what a logger writes, what
# pandas quotes when a name holds the delimiter).
NAMED_RUNS_CSV = (
    "tick,run,speed,cmd,gain,speed2,end\n"
    "0,run-a,0,up,0,1,false\n"
    "1, run-a ,1,up,0,2,false\n"
    "2,\"run,b\",0,up,0,1,false\n"
    "3,\"run,b\",1,up,1,2,true\n"
    "4,17,0,up,0,1,false\n"
)
NAMED_RUNS_MAPPING = "{t: tick, episode: run, state: [speed], action: cmd, next_state: [speed2], reward: gain, done: end}\n"


def named_runs(runs: int, name) -> list[list[str]]:
    """The records of ``runs`` episodes of three ticks, episode k named ``name(k)``."""
    return [["", name(k), str(i), "up", str(int(i == 2)), str(i + 1), str(i == 2).lower()]
            for k in range(runs) for i in range(3)]


def test_an_episode_named_by_text_is_one_episode_a_name_in_csv_and_json_lines(tmp_path):
    """Episodes named by text ('run-a', a session id) were refused: 'expected an episode number'.
    A name now stands for one episode, the same number wherever it is met; digits are a number."""
    mapping = write_text(tmp_path, "map.yaml", NAMED_RUNS_MAPPING)
    log = write_text(tmp_path, "log.csv", NAMED_RUNS_CSV)
    episodes = [row.episode for row in all_rows(log, mapping=mapping)[1]]
    assert episodes[0] == episodes[1] != episodes[2] == episodes[3] != episodes[4] == 17
    # many episodes (blocks whose rows repeat, read past t and episode), names quoted or not,
    # the columns in another order, and JSON lines: the same episodes
    names = (lambda k: f"run-{k}", lambda k: f'"run,{k}"', lambda k: f" s{k} ", lambda k: f"{k}:" + "x" * 300)
    records = [[str(tick), *record[1:]] for tick, record in
               enumerate(record for name in names for record in named_runs(400, name))]
    header = NAMED_RUNS_CSV.split("\n", 1)[0]
    log = write_text(tmp_path, "log.csv", "\n".join(map(",".join, [header.split(","), *records])) + "\n")
    rows = all_rows(log, mapping=mapping)[1]
    episodes = [row.episode for row in rows]
    assert len(set(episodes)) == 1600 and all(episodes[i] == episodes[i - i % 3] for i in range(len(rows)))
    moved = write_text(tmp_path, "moved.csv", "".join(",".join([*cells[2:], *cells[:2]]) + "\n"
                                                      for cells in [header.split(","), *records]))
    assert all_rows(moved, mapping=mapping)[1] == rows
    json_log = write_text(tmp_path, "log.jsonl", "".join(
        json.dumps({"tick": int(tick), "run": run.strip('"'), "speed": int(speed), "cmd": cmd, "gain": int(gain),
                    "speed2": int(speed2), "end": end == "true"}) + "\n"
        for tick, run, speed, cmd, gain, speed2, end in records))
    assert all_rows(json_log, mapping=mapping)[1] == rows
    # what is mined from names is what is mined from the same episodes numbered
    write_text(tmp_path, "numbered.csv", "\n".join(map(",".join, [
        header.split(","), *(record[:1] + [str(int(record[0]) // 3)] + record[2:] for record in records)])) + "\n")
    mined = []
    for source in ("log.csv", "numbered.csv"):
        done = subprocess.run([sys.executable, "-m", "autocop_cli", "mine", source, "--mapping", "map.yaml",
                               "--goal-state", "3", "-o", "-"], capture_output=True, text=True, cwd=tmp_path)
        assert done.returncode == 0, done.stderr
        mined.append(done.stdout[done.stdout.index('"states"'):])
    assert mined[0] == mined[1]
    assert '{"actions":["up","up","up"],"count":1600' in mined[0]


@pytest.mark.parametrize("name, text", [
    ("log.csv", "ts,pos,cmd,pos2\n2026-12-25T10:00:00,0,right,1\n"),
    ("log.jsonl", '{"ts": 1735120800.25, "pos": 0, "cmd": "right", "pos2": 1}\n'),
])
def test_a_timestamp_given_as_the_tick_says_to_leave_t_out(tmp_path, name, text):
    """A log's time column mapped as t was 'expected a tick index', leaving the user to guess
    that a timestamp is not one; an integer one (epoch seconds) is, as it increases."""
    log = write_text(tmp_path, name, text)
    mapping = write_text(tmp_path, "map.yaml", "{t: ts, state: [pos], action: cmd, next_state: [pos2]}\n")
    with pytest.raises(InputError) as caught:
        all_rows(log, mapping=mapping)
    assert str(caught.value).startswith(
        f"{log}:{1 + name.endswith('.csv')}: field 't': expected a tick index (an integer from 0 to 2**63-1; a timestamp "
        "is none: leave t out of the mapping, and a row's place in the log is its tick), got ")
    write_text(tmp_path, name, text.replace("2026-12-25T10:00:00", "1735120800").replace("1735120800.25", "1735120800"))
    assert [row.t for row in all_rows(log, mapping=mapping)[1]] == [1735120800]


def test_a_log_of_one_state_a_line_gives_each_row_the_state_of_the_row_after_it(tmp_path):
    """A controller's log writes the state it acted in and the action, not the state it led to:
    its mapping was refused ('next_state: expected a column'). Without next_state, a row's next
    state is the state of the row after it in its episode; the last row of an episode is left out."""
    import random

    rng = random.Random(5)
    transitions, states_a_line = ["tick,run,pos,cmd,gain,pos2"], ["tick,run,pos,cmd,gain"]
    tick = 0
    for run in range(400):  # (over 32 KiB: rows paired across the reader's blocks)
        position = 0
        for _ in range(rng.randint(1, 8)):
            step = rng.choice((-1, 1))
            cells = [str(tick), f"run-{run}", str(position), ("left", "right")[step > 0], str(step)]
            transitions.append(",".join([*cells, str(position + step)]))
            states_a_line.append(",".join(cells))
            position, tick = position + step, tick + 1
        states_a_line.append(f"{tick},run-{run},{position},stop,0")  # the state the episode ends in
        tick += 1
    write_text(tmp_path, "transitions.csv", "\n".join(transitions) + "\n")
    write_text(tmp_path, "states.csv", "\n".join(states_a_line) + "\n")
    write_text(tmp_path, "full.yaml", "{t: tick, episode: run, state: [pos], action: cmd, reward: gain, next_state: [pos2]}\n")
    write_text(tmp_path, "map.yaml", "{t: tick, episode: run, state: [pos], action: cmd, reward: gain}\n")
    full = all_rows(tmp_path / "transitions.csv", mapping=tmp_path / "full.yaml")[1]
    rows = all_rows(tmp_path / "states.csv", mapping=tmp_path / "map.yaml")[1]
    assert rows == full and len(rows) > 1000
    # the same log as JSON lines, and a done row ending its episode (left out: its next state is not in the log)
    records = [dict(zip(("tick", "run", "pos", "cmd", "gain"), line.split(","))) for line in states_a_line[1:]]
    json_log = write_text(tmp_path, "states.jsonl", "".join(
        json.dumps({**r, "tick": int(r["tick"]), "pos": int(r["pos"]), "gain": int(r["gain"])}) + "\n" for r in records))
    assert all_rows(json_log, mapping=tmp_path / "map.yaml")[1] == rows
    ended = write_text(tmp_path, "ended.csv", "pos,cmd,done\n0,right,false\n1,right,true\n0,left,false\n-1,stop,false\n")
    mapping = write_text(tmp_path, "ended.yaml", "{state: [pos], action: cmd, done: done}\n")
    assert all_rows(ended, mapping=mapping)[1] == [TraceRow(0, 0, (0,), "right", 0.0, (1,), False),
                                                  TraceRow(2, 0, (0,), "left", 0.0, (-1,), False)]
    mined = []
    for source, mapping in (("transitions.csv", "full.yaml"), ("states.csv", "map.yaml")):
        done = subprocess.run([sys.executable, "-m", "autocop_cli", "mine", source, "--mapping", mapping,
                               "--goal-state", "2", "-o", "-"], capture_output=True, text=True, cwd=tmp_path)
        assert done.returncode == 0, done.stderr
        mined.append(done.stdout[done.stdout.index('"states"'):])
    assert mined[0] == mined[1] and '"actions":["right","right"]' in mined[0]
    # a log none of whose rows is followed by another of its episode holds no transition
    alone = write_text(tmp_path, "alone.csv", "run,pos,cmd\na,0,right\nb,1,right\n")
    with pytest.raises(InputError) as caught:
        all_rows(alone, mapping=write_text(tmp_path, "alone.yaml", "{episode: run, state: [pos], action: cmd}\n"))
    assert str(caught.value) == (f"{alone}: expected a row followed by another of its episode (the mapping names no "
                                 "next_state: a row's next state is the state of the row after it), got every row "
                                 "the last of its episode")


FLEET_LOG = (  # two robots logging to one file, their rows interleaved
    "robot,pos,cmd,pos2\n"
    "r1,0,right,1\n"
    "r2,5,left,4\n"
    "r1,1,right,2\n"
    "r2,4,left,3\n"
    "r1,2,right,3\n"
)


def test_a_log_of_interleaved_episodes_is_said_and_read_apart_with_interleaved(tmp_path):
    """The agents of a fleet logging to one file: read as one stream, every change of robot
    ended the sequences in progress, and mining found nothing, saying only 'no option'. Now the
    reader says the log seems interleaved, and 'interleaved: true' reads each episode apart:
    what the robots' own files give."""
    log = write_text(tmp_path, "fleet.csv", FLEET_LOG)
    write_text(tmp_path, "one.yaml", "{episode: robot, state: [pos], action: cmd, next_state: [pos2]}\n")
    write_text(tmp_path, "apart.yaml", "{episode: robot, state: [pos], action: cmd, next_state: [pos2], interleaved: true}\n")
    warned = []
    all_rows(log, mapping=tmp_path / "one.yaml", on_warning=warned.append)
    assert warned == [f"{log}:4: the episode of this row comes back after rows of another (its last row before is "
                      "line 2): the log's episodes are interleaved? Give 'interleaved: true' in the mapping to read "
                      "each episode's rows apart, wherever they are"]
    warned.clear()
    all_rows(log, mapping=tmp_path / "apart.yaml", on_warning=warned.append)
    assert warned == []
    for robot in ("r1", "r2"):
        lines = FLEET_LOG.splitlines()
        write_text(tmp_path, f"{robot}.csv", "".join(line + "\n" for line in lines[:1] + lines[1:]
                                                     if line in lines[:1] or line.startswith(robot + ",")))
    mined = []
    for sources, mapping in ((["fleet.csv"], "apart.yaml"), (["r1.csv", "r2.csv"], "one.yaml")):
        done = subprocess.run([sys.executable, "-m", "autocop_cli", "mine", *sources, "--mapping", mapping,
                               "--goal-state", "3", "-o", "-"], capture_output=True, text=True, cwd=tmp_path)
        assert done.returncode == 0, done.stderr
        mined.append(done.stdout[done.stdout.index('"states"'):])
    assert mined[0] == mined[1] and '"actions":["right","right","right"]' in mined[0] and '["left","left"]' in mined[0]
    # a gap within one robot's rows is still a gap; a log of one state a line pairs each row with its robot's next
    gap = write_text(tmp_path, "gap.csv", FLEET_LOG.replace("r1,1,right,2", "r1,7,right,2"))
    all_rows(gap, mapping=tmp_path / "apart.yaml", on_warning=warned.append)
    assert warned == [f"{gap}:4: gap in the trace: state [7] is not the previous row's next_state [1]"]
    states = write_text(tmp_path, "states.csv", "robot,pos,cmd\nr1,0,right\nr2,5,left\nr1,1,right\nr2,4,stop\n")
    mapping = write_text(tmp_path, "states.yaml", "{episode: robot, state: [pos], action: cmd, interleaved: true}\n")
    assert [(row.state, row.action, row.next_state) for row in all_rows(states, mapping=mapping)[1]] == [
        ((0,), "right", (1,)), ((5,), "left", (4,))]
    # runs put one after another, numbering their episodes again, are not interleaving: an
    # episode number used again starts elsewhere than where its first use left off
    warned.clear()
    again = write_text(tmp_path, "again.csv", "robot,pos,cmd,pos2\n0,0,right,1\n1,5,left,4\n0,0,right,1\n1,5,left,4\n")
    all_rows(again, mapping=tmp_path / "one.yaml", on_warning=warned.append)
    assert warned == []
    # a robot's episodes one after another (done between them) are not interleaving
    serial = write_text(tmp_path, "serial.csv", "robot,pos,cmd,pos2,end\nr1,0,right,1,true\nr2,5,left,4,true\n"
                                                "r1,0,right,1,false\n")
    all_rows(serial, mapping=write_text(tmp_path, "serial.yaml", "{episode: robot, state: [pos], action: cmd, "
                                                                 "next_state: [pos2], done: end}\n"), on_warning=warned.append)
    assert warned == []


def test_a_building_log_of_interleaved_rooms_one_state_a_line_mines_as_each_room_alone(tmp_path):
    """docs/commands/mine.md's example: rooms logging to one JSON-lines file, interleaved, one
    state a line, each episode named by its room and a count, done only on the row an episode
    ends in. It mines what the rooms' own files mine, each read as one stream."""
    import random

    rng = random.Random(3)
    rooms = {f"room-{k}": {"temp": 18 + k, "window": bool(k % 2), "episode": 0} for k in range(3)}
    lines, own = [], {name: [] for name in rooms}
    for _ in range(3000):
        name = rng.choice(sorted(rooms))
        room = rooms[name]
        did = rng.choice(("heat", "cool", "open_window", "wait"))
        record = {"ts": len(lines), "room": f"{name}/{room['episode']}", "temp": room["temp"], "window": room["window"],
                  "did": did, "reward": -abs(room["temp"] - 21)}
        room["temp"] = max(10, min(30, room["temp"] + {"heat": 1, "cool": -1}.get(did, 0)))
        room["window"] ^= did == "open_window"
        ended = (room["temp"], room["window"]) == (21, False)
        records = [record]
        if ended:  # the state the episode ends in, a row of its own
            records.append({"ts": len(lines) + 1, "room": record["room"], "temp": 21, "window": False, "did": "stop",
                            "reward": 0, "over": True})
            room.update(temp=rng.randint(15, 27), window=rng.random() < 0.5, episode=room["episode"] + 1)
        for r in records:
            lines.append(json.dumps(r) + "\n")
            own[name].append(lines[-1])
    write_text(tmp_path, "building.jsonl", "".join(lines))
    for name, room_lines in own.items():
        write_text(tmp_path, f"{name}.jsonl", "".join(room_lines))
    mapping = "t: ts\nepisode: room\nstate: [temp, window]\naction: did\nreward: reward\ndone: over\n"
    write_text(tmp_path, "building.yaml", mapping + "interleaved: true\n")
    write_text(tmp_path, "room.yaml", mapping)
    mined = []
    for sources, mapping_file in ((["building.jsonl"], "building.yaml"), ([f"{name}.jsonl" for name in own], "room.yaml")):
        done = subprocess.run([sys.executable, "-m", "autocop_cli", "mine", *sources, "--mapping", mapping_file,
                               "--goal-state", "21,false", "-o", "-", "-q"], capture_output=True, text=True, cwd=tmp_path)
        assert done.returncode == 0 and done.stderr == "", done.stderr
        mined.append(done.stdout[done.stdout.index('"states"'):])
    assert mined[0] == mined[1] and mined[0].count('"state"') >= 10, mined[0].count('"state"')


@pytest.mark.parametrize("name, text, mapping, expected", [
    ("log.csv", NAMED_RUNS_CSV.replace("run-a,0", ",0", 1), NAMED_RUNS_MAPPING,
     "log.csv:2: field 'episode': expected an episode number (an integer from 0 to 2**63-1) or name (a non-empty "
     "string, such as a run id), got ''"),
    ("log.csv", NAMED_RUNS_CSV.replace(",17,", ",99999999999999999999,"), NAMED_RUNS_MAPPING,
     "log.csv:6: field 'episode': expected an episode number (an integer from 0 to 2**63-1) or name"),
    ("log.jsonl", '{"s": 1, "a": "up", "n": 2, "run": "r1"}\n{"s": 2, "a": "up", "n": 3, "run": 1.5}\n',
     "{episode: run, state: [s], action: a, next_state: [n]}\n",
     "log.jsonl:2: field 'episode': expected an episode number (an integer from 0 to 2**63-1) or name (a non-empty "
     "string, such as a run id), got a number: 1.5"),
    ("log.jsonl", '{"s": 1, "a": "up", "n": 2, "run": ""}\n', "{episode: run, state: [s], action: a, next_state: [n]}\n",
     "log.jsonl:1: field 'episode': expected an episode number"),
    # autocop's own CSV trace numbers its episodes, as its JSONL does
    ("trace.csv", "t,episode,state,action,reward,next_state,done\n0,run-a,[0],up,0.0,[1],false\n", None,
     "trace.csv:2: field 'episode': expected an episode number (an integer from 0 to 2**63-1), got 'run-a'"),
])
def test_an_episode_neither_a_number_nor_a_name_is_one_line(tmp_path, name, text, mapping, expected):
    log = write_text(tmp_path, name, text)
    kwargs = {} if mapping is None else {"mapping": write_text(tmp_path, "map.yaml", mapping)}
    with pytest.raises(InputError) as caught:
        all_rows(log, **kwargs)
    assert str(caught.value).startswith(f"{tmp_path}/{expected}"), str(caught.value)


# ---- bad input: one error naming file, line and field ------------------------------------------

GOOD = '{"t":%d,"episode":0,"state":[%d,0],"action":"a","reward":1.0,"next_state":[%d,0],"done":false}\n'


def good_lines(n):
    return "".join(GOOD % (t, t, t + 1) for t in range(n))


@pytest.mark.parametrize(
    "name, content, pattern",
    [
        ("truncated.jsonl", good_lines(3) + '{"t":3,"episode":0,"state":[3,0],"act',
         r"truncated\.jsonl:4: expected a complete JSON object \(the last line is truncated\)"),
        ("fields.csv", "t,episode,state.0,action,reward,next_state.0,done\n0,0,1,a,1.0,2,false\n1,0,2,a,1.0\n",
         r"fields\.csv:3: expected 7 fields, got '5 fields'"),
        ("reward.jsonl", good_lines(2) + GOOD.replace('"reward":1.0', '"reward":"high"') % (2, 2, 3),
         r"reward\.jsonl:3: field 'reward': expected a finite number, got 'high'"),
        ("reward.csv", "t,episode,state.0,action,reward,next_state.0,done\n0,0,1,a,n/a,2,false\n",
         r"reward\.csv:2: field 'reward': expected a finite number, got 'n/a'"),
        ("empty.jsonl", "", r"empty\.jsonl: expected a trace: a header line and rows, found an empty file"),
        ("empty.csv", "", r"empty\.csv: expected a trace: a header row and rows, found an empty file"),
        ("header.jsonl", '{"schema":"autocop/trace@1","sim":null}\n', r"header\.jsonl: expected at least one trace row"),
        ("header.csv", "t,episode,state.0,action,reward,next_state.0,done\n", r"header\.csv: expected at least one trace row"),
        ("bytes.jsonl", good_lines(2).encode() + GOOD.replace('"a"', '"\xff"').encode("latin-1") % (2, 2, 3),
         r"bytes\.jsonl:3: expected UTF-8 text, got 'byte 0xff'"),
        ("bytes.csv", b"t,episode,state.0,action,reward,next_state.0,done\n0,0,1,caf\xe9,1.0,2,false\n",
         r"bytes\.csv:2: expected UTF-8 text, got 'byte 0xe9'"),
        ("width.jsonl", good_lines(2) + '{"t":2,"episode":0,"state":[2,0,9],"action":"a","reward":1.0,"next_state":[3,0],"done":false}\n',
         r"width\.jsonl:3: field 'state': expected 2 state values, like the state on line 1"),
        ("missing.jsonl", good_lines(1) + '{"t":1,"episode":0,"state":[1,0],"action":"a","reward":1.0,"done":false}\n',
         r"missing\.jsonl:2: field 'next_state': expected a value \(the field is missing\)"),
        ("ticks.jsonl", good_lines(2) + GOOD % (1, 2, 3), r"ticks\.jsonl:3: field 't': expected a tick index greater"),
        ("done.jsonl", GOOD.replace("false", '"no"') % (0, 0, 1), r"done\.jsonl:1: field 'done': expected true or false"),
        ("schema.jsonl", '{"schema":"autocop/trace@9"}\n' + good_lines(1), r"schema\.jsonl:1: field 'schema'"),
    ],
)
def test_bad_input_names_file_line_and_field(tmp_path, name, content, pattern):
    path = write_text(tmp_path, name, content)
    with pytest.raises(InputError, match=pattern):
        header, batches = read_trace(path, batch_size=2)
        for _ in batches:
            pass


def test_gap_is_a_warning_not_an_error(tmp_path):
    text = GOOD % (0, 0, 1) + GOOD % (1, 5, 6) + GOOD % (2, 6, 7)
    path = write_text(tmp_path, "gap.jsonl", text)
    seen = []
    _, rows = all_rows(path, on_warning=seen.append)
    assert len(rows) == 3
    assert seen == [f"{path}:2: gap in the trace: state [5, 0] is not the previous row's next_state [1, 0]"]
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        all_rows(path)
    assert [str(w.message) for w in caught] == seen


def test_a_new_episode_or_a_done_row_is_not_a_gap(tmp_path):
    path = tmp_path / "episodes.jsonl"
    with TraceWriter(path, None) as out:
        out.write_fields(0, 0, (1,), "a", 0.0, (2,), True)
        out.write_fields(1, 0, (0,), "a", 0.0, (1,), False)  # reset after done
        out.write_fields(2, 1, (0,), "a", 0.0, (1,), False)  # new episode
    seen = []
    all_rows(path, on_warning=seen.append)
    assert seen == []


def test_cli_rejects_bad_trace_with_one_line_and_writes_nothing(tmp_path):
    path = write_text(tmp_path, "bad.jsonl", good_lines(3) + '{"t":3,')
    out = tmp_path / "options.yaml"
    result = subprocess.run(
        [sys.executable, "-m", "autocop_cli", "mine", str(path), "--goal-state", "3,0", "-o", str(out)],
        capture_output=True, text=True,
    )
    assert result.returncode == 1
    assert result.stderr.strip().splitlines() == [
        f"error: {path}:4: expected a complete JSON object (the last line is truncated), "
        "got '{\"t\":3,'"
    ]
    assert not out.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.jsonl"]


# ---- strict reading: every layout alike, every hostile input one error -------------------------

ROW_DICTS = [
    {"t": r.t, "episode": r.episode, "state": list(r.state), "action": r.action, "reward": r.reward,
     "next_state": list(r.next_state), "done": r.done, "source": r.source, "event": r.event, "ticks": r.ticks}
    for r in ROWS
]


@pytest.mark.parametrize("layout", ["dumps defaults", "reordered keys", "optional fields written out", "CRLF and BOM"])
def test_every_json_layout_reads_the_same_rows(tmp_path, layout):
    import json

    if layout == "dumps defaults":
        lines = [json.dumps({k: v for k, v in d.items() if k not in ("source", "event", "ticks") or v != {"source": "atomic", "event": None, "ticks": 1}[k]}) for d in ROW_DICTS]
    elif layout == "reordered keys":
        lines = [json.dumps(dict(reversed(d.items())), separators=(",", ":")) for d in ROW_DICTS]
    else:
        lines = [json.dumps(d) for d in ROW_DICTS]
    newline = "\r\n" if layout == "CRLF and BOM" else "\n"
    data = "".join(line + newline for line in lines).encode()
    path = write_text(tmp_path, "layout.jsonl", b"\xef\xbb\xbf" + data if layout == "CRLF and BOM" else data)
    _, rows = all_rows(path, on_warning=lambda m: None)
    assert rows == ROWS


ROW = '{"t":%d,"episode":0,"state":[%d,0],"action":"a","reward":1.0,"next_state":[%d,0],"done":false}'


@pytest.mark.parametrize(
    "name, line, pattern",
    [
        ("dup.jsonl", ROW[:-1] % (2, 2, 3) + ',"done":true}', r"dup\.jsonl:3: field 'done': expected each key once"),
        ("two.jsonl", ROW % (2, 2, 3) + ROW % (3, 3, 4), r"two\.jsonl:3: expected one JSON object per line"),
        ("split.jsonl", (ROW % (2, 2, 3))[:30] + "\n" + (ROW % (2, 2, 3))[30:], r"split\.jsonl:3: expected a complete JSON object on this line"),
        ("evnet.jsonl", ROW[:-1] % (2, 2, 3) + ',"evnet":"pickup"}', r"evnet\.jsonl:3: field 'evnet': expected one of the row fields t, episode"),
        ("nan.jsonl", (ROW % (2, 2, 3)).replace("1.0", "NaN"), r"nan\.jsonl:3: expected a JSON object .*got 'invalid character at: NaN,"),
        ("inf.jsonl", (ROW % (2, 2, 3)).replace("1.0", "1e400"), r"inf\.jsonl:3: field 'reward': expected a finite number, got '1e400'"),
        ("big.jsonl", (ROW % (2, 2, 3)).replace('"t":2', '"t":' + "9" * 5000), r"big\.jsonl:3: field 't': expected a tick index \(an integer from 0 to 2\*\*63-1\), got '9999"),
        ("huge.jsonl", ROW % (2, 10**20, 3), r"huge\.jsonl:3: field 'state': expected a non-empty list of state values: integers \(within 64 bits\)"),
        ("deep.jsonl", (ROW % (2, 2, 3)).replace("[2,0]", "[" * 100_000 + "]" * 100_000), r"deep\.jsonl:3: field 'state'"),
        ("list.jsonl", (ROW % (2, 2, 3)).replace("[2,0]", "[[2],0]"), r"list\.jsonl:3: field 'state\[0\]': expected a state value \(an integer .*got a list: \[2\]"),
        ("float.jsonl", (ROW % (2, 2, 3)).replace("[2,0]", "[2.5,0]"), r"float\.jsonl:3: field 'state\[0\]': expected a state value .*got a number: 2\.5"),
        ("surrogate.jsonl", (ROW % (2, 2, 3)).replace('"a"', '"\\ud800"'), r"surrogate\.jsonl:3: expected text without lone surrogates"),
    ],
)
def test_hostile_jsonl_lines_are_refused_at_their_line(tmp_path, name, line, pattern):
    path = write_text(tmp_path, name, ROW % (0, 0, 1) + "\n" + ROW % (1, 1, 2) + "\n" + line + "\n")
    with pytest.raises(InputError, match=pattern):
        all_rows(path)


CSV_HEAD = "t,episode,state.0,action,reward,next_state.0,done\n"


@pytest.mark.parametrize(
    "name, content, pattern",
    [
        ("evnet.csv", "t,episode,state.0,action,reward,next_state.0,done,evnet\n0,0,1,a,1,2,false,x\n",
         r"evnet\.csv:1: field 'evnet': expected a trace column: t, episode, state, state\.0, .*event, ticks, got 'an unknown column'"),
        ("pandas_index.csv", ",t,episode,state.0,action,reward,next_state.0,done\n0,0,0,1,a,1,2,False\n",
         r"pandas_index\.csv:1: field 'column 1': expected a named trace column \(pandas writes its index there: "
         r"to_csv\(index=False\) leaves it out\), got 'a column with no name'"),
        ("unnamed.csv", "t,episode,state.0,,action,reward,next_state.0,done\n",
         r"unnamed\.csv:1: field 'column 4': expected a named trace column, got 'a column with no name'"),
        ("missing.csv", "t,episode,state.0,action,next_state.0,done\n0,0,1,a,2,false\n",
         r"missing\.csv:1: field 'reward': expected a 'reward' column \(the columns are t, episode"),
        ("twice.csv", "t,episode,state.0,action,reward,reward,next_state.0,done\n", r"twice\.csv:1: field 'reward': expected each column once"),
        ("quote.csv", CSV_HEAD + "0,0,1,a,1,2,false\n1,0,2,\"a,1,3,false\n" + "".join(f"{t},0,{t + 1},a,1,{t + 2},false\n" for t in range(2, 300)),
         r"quote\.csv:3: expected each row on one line, got 'a quoted field that does not end on its line"),
        ("cr.csv", CSV_HEAD + "0,0,1,a,1,2,false\r1,0,2,a,1,3,false\n", r"cr\.csv:2: expected lines ending in \\n or \\r\\n"),
        # the first fault is named, whether or not a later line holds a bare \r or a NUL
        ("cr_later.csv", CSV_HEAD + "0,0,1,a,1,2,false\n1,0,2,a,1,3,maybe\n2,0,3,a\r,1,4,false\n",
         r"cr_later\.csv:3: field 'done': expected true or false"),
        ("nul_later.csv", CSV_HEAD + "0,0,1,a,1,2,false\n1,0,2,a,1,3,maybe\n2,0,3,a\0,1,4,false\n",
         r"nul_later\.csv:3: field 'done': expected true or false"),
        ("nul_then_cr.csv", CSV_HEAD + "0,0,1,a\0,1,2,false\n1,0,2,a\r,1,3,false\n",
         r"nul_then_cr\.csv:2: expected text without NUL characters"),
        # ... or a byte that is not UTF-8 (the whole read named it; a span ending before it, line 3)
        ("utf8_later.csv", (CSV_HEAD + "0,0,1,a,1,2,false\n1,0,2,a,1,3,maybe\n").encode() + b"2,0,3,a\xc3,1,4,false\n",
         r"utf8_later\.csv:3: field 'done': expected true or false"),
        ("utf8.csv", (CSV_HEAD + "0,0,1,a,1,2,false\n").encode() + b"1,0,2,a\xc3,1,3,false\n",
         r"utf8\.csv:3: expected UTF-8 text, got 'byte 0xc3'"),
        ("limit.csv", CSV_HEAD + "0,0,1," + "a" * 200_000 + ",1,2,false\n", r"limit\.csv:2: expected fields of at most 131072 characters"),
        ("utf16.csv", (CSV_HEAD + "0,0,1,a,1,2,false\n").encode("utf-16"), r"utf16\.csv:1: expected UTF-8 text, got 'UTF-16 or UTF-32 text"),
        ("sign.csv", CSV_HEAD + "+0,0,1,a,1,2,false\n", r"sign\.csv:2: field 't': expected a tick index"),
        ("huge.csv", CSV_HEAD + "0,0," + "9" * 5000 + ",a,1,2,false\n", r"huge\.csv:2: field 'state': expected an integer within 64 bits"),
    ],
)
def test_hostile_csv_is_refused_at_its_line(tmp_path, name, content, pattern):
    path = write_text(tmp_path, name, content)
    with pytest.raises(InputError, match=pattern):
        all_rows(path)


def test_a_utf8_byte_order_mark_is_skipped(tmp_path):
    path = write_text(tmp_path, "bom.csv", b"\xef\xbb\xbf" + (CSV_HEAD + "0,0,1,a,1,2,false\n").encode())
    assert all_rows(path)[1] == [TraceRow(0, 0, (1,), "a", 1.0, (2,), False)]


@pytest.mark.parametrize(
    "mapping, pattern",
    [
        ("{state: [0], action: null, next_state: [2]}", r"map\.yaml: field 'action': expected a column \(the key is missing or null\)"),
        ("{state: [0], action: 1, next_state: [2], reward: .nan}", r"map\.yaml:1: expected a finite number"),
        ("{state: [0], action: 1, next_state: [2], reward: {constant: 1e400}}", r"map\.yaml(:1)?: .*expected a finite number"),
        ("a: &a [x, x]\nstate: *a\naction: 1\nnext_state: [2]\n", r"map\.yaml:2: expected no YAML aliases"),
        ("{state: [0], state: [1], action: 1, next_state: [2]}", r"map\.yaml:1: .*each key once"),
        ("{state: [0], action: 1, next_state: [2], delimiter: '\"'}", r"map\.yaml: field 'delimiter': expected one character, not a quote"),
        ("{state: [1" + "0" * 5000 + "], action: 1, next_state: [2]}", r"map\.yaml:1: expected an integer of at most 4300 digits"),
        ("{state: [0], action: 1, episode: 3, interleaved: yes please}", r"map\.yaml: field 'interleaved': expected true or false"),
        ("{state: [0], action: 1, interleaved: true}",
         r"map\.yaml: field 'episode': expected an episode column with 'interleaved: true' \(it tells the interleaved "
         r"episodes' rows apart\), got none"),
    ],
)
def test_bad_mapping_files_are_one_error(tmp_path, mapping, pattern):
    log = write_text(tmp_path, "log.csv", "a,b,c\n1,x,2\n")
    with pytest.raises(InputError, match=pattern):
        read_trace(log, mapping=write_text(tmp_path, "map.yaml", mapping))


def test_the_csv_memo_is_bounded_in_bytes(tmp_path, monkeypatch):
    import tracemalloc

    from autocop_cli.traces import reader

    monkeypatch.setattr(reader, "MEMO_BYTES", 1 << 20)
    path = tmp_path / "wide.csv"
    path.write_text(CSV_HEAD + "".join(f"{t},0,{t},{'x' * 20_000}{t},1.0,{t + 1},false\n" for t in range(400)))
    tracemalloc.start()
    _, batches = read_trace(path, batch_size=10)
    count = sum(len(batch) for batch in batches)  # rows are dropped as they are read
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert count == 400
    assert peak < 4 << 20  # 8 MB of distinct rows; the memo keeps about 1 MB of them


# ---- one kind of value at each position of a state (autocop_cli/states.py) ---------------------

KIND_RULE = "(each position of a state holds one kind of value: boolean, integer or string)"


def kind_row(t: int, state: str, next_state: str | None = None) -> str:
    return (f'{{"t":{t},"episode":0,"state":{state},"action":"a","reward":1.0,'
            f'"next_state":{next_state or state},"done":false}}\n')


@pytest.mark.parametrize("name, text, expected", [
    # True == 1 and hash(True) == hash(1): read as is, [true,2] and [1,2] would be one state
    ("a boolean where an integer was", kind_row(0, "[1,2]") + kind_row(1, "[true,2]"),
     "t.jsonl:2: field 'state[0]': expected an integer like position 0 of the state on line 1 "
     f"{KIND_RULE}, got a boolean: true"),
    ("an integer where a boolean was", kind_row(0, "[true,2]") + kind_row(1, "[true,2]", "[1,2]"),
     "t.jsonl:2: field 'next_state[0]': expected a boolean like position 0 of the state on line 1"),
    # [1,"2"] and [1,2] are two states that name one context, Context_1_2
    ("a string where an integer was", kind_row(0, "[1,2]") + kind_row(1, '[1,"2"]'),
     """t.jsonl:2: field 'state[1]': expected an integer like position 1 of the state on line 1 """
     f"""{KIND_RULE}, got a string: "2\""""),
    ("the first row's own next_state", kind_row(0, '["a",2]', '["a",false]'),
     "t.jsonl:1: field 'next_state[1]': expected an integer like position 1 of the state on line 1"),
    ("after a blank line and past the first block", "\n" + kind_row(0, "[1,2]") + "".join(
        kind_row(t, "[1,2]") for t in range(1, 2000)) + kind_row(2000, "[1,false]"),
     "t.jsonl:2002: field 'state[1]': expected an integer like position 1 of the state on line 2"),
    ("a header goal state", '{"schema":"autocop/trace@1","sim":null,"goal_states":[[true,2]]}\n' + kind_row(0, "[1,2]"),
     "t.jsonl:1: field 'goal_states[0][0]': expected an integer like position 0 of the state on line 2"),
])
def test_a_state_value_of_another_kind_than_the_first_rows_is_refused(tmp_path, name, text, expected):
    path = write_text(tmp_path, "t.jsonl", text)
    with pytest.raises(InputError) as caught:
        all_rows(path, on_warning=lambda m: None)
    assert str(caught.value).startswith(f"{tmp_path}/{expected}")


@pytest.mark.parametrize("name, suffix, text, mapping, expected", [
    ("a text cell in a numbered integer column", "csv",
     "t,episode,state.0,state.1,action,reward,next_state.0,next_state.1,done\n"
     "0,0,1,2,a,1,1,2,false\n1,0,1,idle,a,1,1,2,false\n", None,
     """:3: field 'state[1]': expected an integer like position 1 of the state on line 2 """
     f"""{KIND_RULE}, got a string: "idle\""""),
    ("a boolean in a JSON list state", "csv",
     't,episode,state,action,reward,next_state,done\n0,0,"[1,2]",a,1,"[1,2]",false\n1,0,"[1,2]",a,1,"[1,true]",false\n', None,
     ":3: field 'next_state[1]': expected an integer like position 1 of the state on line 2"),
    ("a quoted number is a number in CSV", "csv",  # (CSV has no types: a cell is typed by what it holds)
     't,episode,state.0,action,reward,next_state.0,done\n0,0,x,a,1,x,false\n1,0,"7",a,1,x,false\n', None,
     ":3: field 'state[0]': expected a string like position 0 of the state on line 2"),
    ("a mapped log", "log", "speed,act,next\n60,L,60\nfast,L,60\n", "{state: [speed], action: act, next_state: [next]}",
     ":3: field 'state[0]': expected an integer like position 0 of the state on line 2"),
])
def test_csv_and_mapped_cells_hold_one_kind_a_position(tmp_path, name, suffix, text, mapping, expected):
    path = write_text(tmp_path, f"t.{suffix}", text)
    kwargs = {}
    if mapping is not None:
        kwargs["mapping"] = write_text(tmp_path, "map.yaml", mapping)
    with pytest.raises(InputError) as caught:
        all_rows(path, on_warning=lambda m: None, **kwargs)
    assert str(caught.value).startswith(f"{path}{expected}")


def test_states_of_one_kind_a_position_read_as_before(tmp_path):
    text = kind_row(0, '[1,true,"x"]') + kind_row(1, '[-5,false,"7"]')
    header, rows = all_rows(write_text(tmp_path, "t.jsonl", text), on_warning=lambda m: None)
    assert [row.state for row in rows] == [(1, True, "x"), (-5, False, "7")]
    csv_text = "t,episode,state.0,state.1,action,reward,next_state.0,next_state.1,done\n0,0,1,True,a,1,2,false,false\n"
    header, rows = all_rows(write_text(tmp_path, "t.csv", csv_text))
    assert rows[0].state == (1, True) and rows[0].next_state == (2, False)


def test_a_quote_left_open_is_named_alike_read_whole_or_in_a_span(tmp_path):
    """The fuzzer's case413.csv (seed 11): a quoted field opened on line 2 closes on line 3, the
    last line, which has no newline. Read whole, line 2 was a block of its own ("never
    closed"); the span [0, 56) held both lines ("running to line 3"). One wording now."""
    from autocop_cli.traces.reader import TraceSpan

    text = CSV_HEAD + '0,0,"[1]",a7,1.0,"\n[2]",false,atomic'
    path = write_text(tmp_path, "open.csv", text)
    said = []
    for span in (None, TraceSpan(0, len(text) - 5, after=3)):
        with pytest.raises(InputError) as caught:
            all_rows(path) if span is None else [row for batch in read_trace(path, span=span)[1] for row in batch]
        said.append(str(caught.value))
    assert said[0] == said[1]
    assert said[0].startswith(f"{path}:2: expected each row on one line, got 'a quoted field that does not end on its line")


def test_a_span_judges_kinds_by_the_files_first_row(tmp_path):
    from autocop_cli.traces.reader import TraceSpan

    text = kind_row(0, "[1,2]") + "".join(kind_row(t, "[1,2]") for t in range(1, 3000)) + kind_row(3000, "[true,2]")
    path = write_text(tmp_path, "t.jsonl", text)
    start = len(text) // 2
    header, batches = read_trace(path, on_warning=lambda m: None, span=TraceSpan(start, len(text)))
    with pytest.raises(InputError, match=r"t.jsonl:3001: field 'state\[0\]': expected an integer like position 0 of the state on line 1 "):
        list(batches)


def test_mine_refuses_a_trace_whose_states_change_kind_and_writes_nothing(tmp_path):
    path = write_text(tmp_path, "mixed.jsonl", kind_row(0, "[1,2]") + kind_row(1, "[1,2]", "[true,2]"))
    out = tmp_path / "options.yaml"
    result = subprocess.run(
        [sys.executable, "-m", "autocop_cli", "mine", str(path), "--goal-state", "1,3", "-o", str(out)],
        capture_output=True, text=True,
    )
    assert result.returncode == 1
    assert result.stderr.strip().splitlines() == [
        f"error: {path}:2: field 'next_state[0]': expected an integer like position 0 of the state on line 1 "
        f"{KIND_RULE}, got a boolean: true"
    ]
    assert not out.exists()


# ---- files as users' tools write them --------------------------------------------------------

SPREADSHEET_ROWS = "t;episode;state.0;action;reward;next_state.0;done\r\n0;0;1;a;1;2;false\r\n"


@pytest.mark.parametrize("name, data, expected", [
    # European spreadsheets save CSV with ';' (the error named the whole header row an unknown column)
    ("separated by ';'", "\ufeff" + SPREADSHEET_ROWS,
     "expected columns separated by ',' (these seem separated by ';', as some spreadsheets write CSV: save it "
     "with ',', or read it with --mapping and delimiter: ';')"),
    ("separated by tabs", SPREADSHEET_ROWS.replace(";", "\t"), "expected columns separated by ',' (these seem separated by '\\t', "
     "as some spreadsheets write CSV: save it with ',', or read it with --mapping and delimiter: \"\\t\")"),
    # autocop's CSV opened and saved again by a program that quotes the '# {...}' line and splits it at its commas
    ("the header line saved again", '\ufeff"# {""schema"":""autocop/trace@1""","sim:""driving"""\r\nt,episode\r\n',
     "expected the column names (line 1 is autocop's '# {header JSON}' line, split into cells by a program that "
     "saved the file again: remove it, or put it back as autocop wrote it)"),
])
def test_a_csv_another_program_saved_is_refused_saying_what_happened(tmp_path, name, data, expected):
    path = write_text(tmp_path, "t.csv", data.encode("utf-8"))
    with pytest.raises(InputError) as caught:
        all_rows(path)
    message = str(caught.value)
    assert message.startswith(f"{path}:1: field '") and f"': {expected}" in message


def test_a_delimited_log_s_one_state_column_of_json_lists_is_the_state(tmp_path):
    """A log that writes each state as a JSON list in one column (as autocop's CSV does, and
    pandas quotes it): the state was one string value, '[60, 0, 1]', no context could be named
    after, and no goal state matched. It is now that list; a Python list is told apart."""
    log = write_text(tmp_path, "log.csv", 'obs,cmd,next\n"[60, 0, 1]",steer_left,"[60, 1, 4]"\n'
                                          '"[60, 1, 4]",steer_right,"[60, 0, 4]"\n')
    mapping = write_text(tmp_path, "map.yaml", "{state: obs, action: cmd, next_state: next}\n")
    assert [(row.state, row.next_state) for row in all_rows(log, mapping=mapping)[1]] == [
        ((60, 0, 1), (60, 1, 4)), ((60, 1, 4), (60, 0, 4))]
    write_text(tmp_path, "log.csv", 'obs,cmd,next\n"[60, True]",go,"[61, False]"\n')
    with pytest.raises(InputError) as caught:
        all_rows(log, mapping=mapping)
    assert "(this is a Python list: JSON writes true, false, null and \"text\"; write each state with json.dumps)" in str(caught.value)


def test_a_mapping_for_a_log_cut_by_another_separator_says_which_to_give(tmp_path):
    """A tab-separated log read through a mapping without its delimiter: the header is one
    name, and the error said only which columns there are (one of 'pos\\tcmd\\tpos2')."""
    log = write_text(tmp_path, "log.tsv", "pos\tcmd\tpos2\n0\tright\t1\n")
    mapping = write_text(tmp_path, "map.yaml", "{state: [pos], action: cmd, next_state: [pos2]}\n")
    with pytest.raises(InputError) as caught:
        all_rows(log, mapping=mapping)
    assert str(caught.value) == (f"{mapping}: field 'state': expected a column of {log} (one of pos\tcmd\tpos2); its "
                                 "header seems separated by '\\t': give delimiter: \"\\t\", got 'pos'")
    write_text(tmp_path, "map.yaml", '{state: [pos], action: cmd, next_state: [pos2], delimiter: "\\t"}\n')
    assert all_rows(log, mapping=mapping)[1] == [TraceRow(0, 0, (0,), "right", 0.0, (1,), False)]


TWO_VALUE_HEAD = "t,episode,state.0,state.1,action,reward,next_state.0,next_state.1,done\n"


@pytest.mark.parametrize("name, suffix, data, expected", [
    # pandas' to_csv of a column of lists writes str(list): Python's spelling, not JSON
    ("a column of Python lists", "csv", 't,episode,state,action,reward,next_state,done\n0,0,"[0, 0, True]",west,-1.0,"[0, 1, True]",False\n',
     ":2: field 'state': expected a JSON list of state values: integers (within 64 bits), booleans or strings (this is a "
     "Python list: JSON writes true, false, null and \"text\"; write each state with json.dumps), got '[0, 0, True]'"),
    # pandas writes an integer column that has a missing value as floats, and the gap as an empty cell
    ("an integer column written as floats", "csv", TWO_VALUE_HEAD + "0,0,0.0,1,a,1.0,1.0,1,False\n",
     ":2: field 'state[0]': expected a state value (an integer within 64 bits, a boolean or a string; 0.0 is a number: "
     "write 0), got a number: 0.0"),
    ("an empty state cell", "csv", TWO_VALUE_HEAD + "0,0,,1,a,1.0,1,1,False\n",
     ":2: field 'state[0]': expected a state value (an integer within 64 bits, a boolean or a string), got an empty cell"),
    ("null in a state", "jsonl", kind_row(0, "[1,2]") + kind_row(1, "[null,2]", "[1,2]"),
     ":2: field 'state[0]': expected a state value (an integer within 64 bits, a boolean or a string), got null"),
    ("a whole number with a point", "jsonl", kind_row(0, "[1,2]") + kind_row(1, "[1,2]", "[1,2.0]"),
     ":2: field 'next_state[1]': expected a state value (an integer within 64 bits, a boolean or a string; 2.0 is a "
     "number: write 2), got a number: 2.0"),
    ("a nested list", "jsonl", kind_row(0, "[[1,2],3]"),
     ":1: field 'state[0]': expected a state value (an integer within 64 bits, a boolean or a string), got a list: [1, 2]"),
    # an empty sheet saved as CSV UTF-8 is its byte order mark (the error said a 't' column was missing, "got 'none'")
    ("only a byte order mark", "csv", b"\xef\xbb\xbf", ": expected a trace: a header row and rows, found an empty file (only a byte order mark)"),
    # (the error said the file held only a header)
    ("only blank lines", "jsonl", "\n \n\r\n", ": expected at least one trace row, found none (the file holds only blank lines)"),
    ("only a header row", "csv", TWO_VALUE_HEAD.replace("\n", "\r\n"), ": expected at least one trace row, found none (the file holds only a header)"),
])
def test_users_files_are_refused_naming_the_value_and_what_to_write(tmp_path, name, suffix, data, expected):
    path = write_text(tmp_path, f"t.{suffix}", data)
    with pytest.raises(InputError) as caught:
        all_rows(path, on_warning=lambda m: None)
    assert str(caught.value) == f"{path}{expected}"


# ---- gzip-compressed traces -----------------------------------------------------------------------


@pytest.mark.parametrize("suffix", [".jsonl", ".csv"])
def test_a_gzip_compressed_trace_reads_as_the_file_it_compresses(tmp_path, suffix):
    """Logs are kept compressed (a rotation leaves NAME.jsonl.gz): the reader takes one as it is,
    rows, header and warnings alike, and mine gives the same options from it (its provenance
    names the compressed file and that file's digest), from a folder of them too, split or not."""
    import gzip

    from autocop_cli.mining import mine_traces

    plain = tmp_path / f"t{suffix}"
    with TraceWriter(plain, HEADER) as out:
        for row in ROWS:
            out.write(row)
    packed = tmp_path / "logs" / f"t{suffix}.gz"
    packed.parent.mkdir()
    packed.write_bytes(gzip.compress(plain.read_bytes()))
    assert all_rows(packed) == all_rows(plain)
    options = [mine_traces([path], span_bytes=span).states for path in (plain, packed, packed.parent)
               for span in (None, 64)]
    assert all(states == options[0] for states in options)


def test_a_damaged_or_cut_gzip_trace_is_one_error_line_and_a_trace_is_written_plain(tmp_path):
    import gzip

    from autocop_cli.record import record

    whole = gzip.compress("".join(GOOD % (t, t, t + 1) for t in range(20_000)).encode())
    cut = write_text(tmp_path, "cut.jsonl.gz", whole[: len(whole) // 2])
    with pytest.raises(InputError, match=r"cut.jsonl.gz: expected a whole gzip-compressed trace \(its name ends in "
                                         r"\.gz\), got a stream cut short$"):
        all_rows(cut)
    damaged = write_text(tmp_path, "damaged.csv.gz", b"not gzip at all\n")
    with pytest.raises(InputError, match=r"damaged.csv.gz: expected a whole gzip-compressed trace .*, got damaged data"):
        all_rows(damaged)
    with pytest.raises(AutocopError, match=r"t.jsonl.gz: a trace is written uncompressed: expected a .jsonl or .csv "
                                           r"file name \(compress it afterwards: autocop reads .jsonl.gz and .csv.gz\)"):
        record("warehouse", tmp_path / "t.jsonl.gz", steps=10)
    assert not (tmp_path / "t.jsonl.gz").exists()
    with pytest.raises(AutocopError, match=r"t.txt.gz: unknown trace format '.txt.gz': expected a .jsonl or .csv "
                                           r"file name, then .gz"):
        all_rows(write_text(tmp_path, "t.txt.gz", gzip.compress(b"x")))
