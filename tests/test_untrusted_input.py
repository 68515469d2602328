"""Hostile and careless files: no file makes autocop import or run code, and every bad file is
one error line naming it (docs/untrusted-input.md)."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from autocop_cli import cli

MARKER_MODULE = "autocop_hostile_marker"
# Each spec, if it were imported and called with its params, would leave the file PWNED behind.
HOSTILE = {
    "subprocess:Popen": {"args": ["sh", "-c", "touch PWNED"]},
    "os:system": {"command": "touch PWNED"},
    "builtins:eval": {"source": "open('PWNED', 'w')"},
    f"gymnasium:{MARKER_MODULE}:Evil-v0": {},
    f"{MARKER_MODULE}:Env": {},
}


@pytest.fixture()
def hostile_dir(tmp_path, monkeypatch):
    """A folder with a module that, once imported, writes PWNED; it is on the import path."""
    (tmp_path / f"{MARKER_MODULE}.py").write_text(
        "import pathlib\npathlib.Path(__file__).with_name('PWNED').write_text('imported')\n"
        "class Env:\n    actions = ['a']\n"
    )
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.chdir(tmp_path)
    spawned = []
    monkeypatch.setattr(subprocess.Popen, "__init__", lambda self, *a, **k: spawned.append(a) or 1 / 0)
    monkeypatch.setattr(os, "system", lambda *a: spawned.append(a))
    yield tmp_path
    assert not spawned, "a process was spawned"
    assert MARKER_MODULE not in sys.modules, "a module named by a file was imported"
    assert not (tmp_path / "PWNED").exists()


def run_autocop(capsys, *args: str) -> tuple[int, list[str]]:
    """The CLI's main() in this process: exit status and stderr lines."""
    argv = sys.argv
    sys.argv = ["autocop", *args]
    try:
        cli.main()
        status = 0
    except SystemExit as stop:
        status = stop.code if isinstance(stop.code, int) else 1
    finally:
        sys.argv = argv
    return status, capsys.readouterr().err.strip().splitlines()


def options_file(path, sim: str, params: dict) -> None:
    path.write_text(json.dumps({
        "schema": "autocop/options@1", "sim": {"sim": sim, "params": params}, "goal_states": [],
        "mining": {"max_len": 10, "min_len": 2, "min_count": 1, "gamma": 0.6},
        "states": [{"state": [0], "options": [{"actions": ["a", "a"], "count": 1, "mean_return": 0.0}]}],
    }, indent=1))


def trace_file(path, sim: str, params: dict) -> None:
    header = {"schema": "autocop/trace@1", "sim": sim, "params": params, "actions": ["a"],
              "goal_states": [[1]], "provenance": {}}
    row = {"t": 0, "episode": 0, "state": [0], "action": "a", "reward": 1.0, "next_state": [1], "done": True}
    path.write_text(json.dumps(header) + "\n" + json.dumps(row) + "\n")


def qtable_file(path, sim: str, params: dict) -> None:
    path.write_text(json.dumps({"schema": "autocop/qtable@1", "provenance": {}, "sim": {"sim": sim, "params": params},
                                "actions": ["a"], "states": [{"state": [0], "atomic": [0.0], "options": []}]}))


def adaptations_file(path, sim: str, params: dict) -> None:
    path.write_text(json.dumps({"schema": "autocop/adaptations@1", "sim": {"sim": sim, "params": params},
                                "actions": ["a"], "adaptations": []}))


@pytest.mark.parametrize("spec", list(HOSTILE))
def test_no_file_makes_a_command_import_or_call_what_it_names(hostile_dir, capsys, spec):
    params = HOSTILE[spec]
    options_file(hostile_dir / "options.yaml", spec, params)
    trace_file(hostile_dir / "trace.jsonl", spec, params)
    qtable_file(hostile_dir / "qtable.json", spec, params)
    adaptations_file(hostile_dir / "adaptations.yaml", spec, params)
    (hostile_dir / "gen").mkdir()
    commands = {
        "options.yaml:": ["learn", "options.yaml", "--episodes", "1"],
        "trace.jsonl:1:": ["mine", "trace.jsonl"],
        "qtable.json:": ["run", "--sim", "driving", "--adaptations", "gen", "--qtable", "qtable.json", "--steps", "1"],
        "adaptations.yaml:": ["generate", "adaptations.yaml", "--lang", "py", "-o", "out"],
    }
    for where, args in commands.items():
        status, lines = run_autocop(capsys, *args)
        assert status == 1 and len(lines) == 1, (args, lines)
        assert lines[0].startswith(f"error: {where}") and "field 'sim" in lines[0], lines[0]
        assert "registered simulator" in lines[0] or "Gymnasium id" in lines[0], lines[0]
    assert sorted(p.name for p in hostile_dir.iterdir() if p.name != "__pycache__") == sorted(
        [f"{MARKER_MODULE}.py", "options.yaml", "trace.jsonl", "qtable.json", "adaptations.yaml", "gen"]
    )


def test_a_class_named_on_the_command_line_is_imported(hostile_dir, capsys):
    """The command line is the one place that may name code: --sim MODULE:Class imports it."""
    status, lines = run_autocop(capsys, "record", "--sim", f"{MARKER_MODULE}:Env", "--steps", "1", "-o", "t.jsonl")
    assert (hostile_dir / "PWNED").read_text() == "imported"
    (hostile_dir / "PWNED").unlink()
    sys.modules.pop(MARKER_MODULE)
    assert status == 1 and lines == [f"error: simulator '{MARKER_MODULE}:Env': expected an environment, missing reset, step"]


def test_learn_from_a_hostile_options_file_spawns_nothing_end_to_end(tmp_path):
    """The same in a fresh process, as a user would run it."""
    options_file(tmp_path / "options.yaml", "subprocess:Popen", HOSTILE["subprocess:Popen"])
    result = subprocess.run([sys.executable, "-m", "autocop_cli", "learn", "options.yaml"],
                            cwd=tmp_path, capture_output=True, text=True)
    assert result.returncode == 1 and not (tmp_path / "PWNED").exists()
    assert result.stderr == (
        "error: options.yaml:4: field 'sim.sim': expected a registered simulator (a Python class is imported only "
        "when the command line names it, --sim package.module:Class, or a program, sims.import_class, never "
        "because a file does), got 'subprocess:Popen'\n")  # no module of that name here: no flag to give is named
    assert sorted(p.name for p in tmp_path.iterdir()) == ["options.yaml"]


# ---- bad files: one line each ---------------------------------------------------------------

BILLION_LAUGHS = """\
schema: autocop/adaptations@1
a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]
b: &b [*a,*a,*a,*a,*a,*a,*a,*a,*a]
c: &c [*b,*b,*b,*b,*b,*b,*b,*b,*b]
d: &d [*c,*c,*c,*c,*c,*c,*c,*c,*c]
e: &e [*d,*d,*d,*d,*d,*d,*d,*d,*d]
f: &f [*e,*e,*e,*e,*e,*e,*e,*e,*e]
g: &g [*f,*f,*f,*f,*f,*f,*f,*f,*f]
h: &h [*g,*g,*g,*g,*g,*g,*g,*g,*g]
actions: [*h,*h,*h,*h,*h,*h,*h,*h,*h]
"""

QTABLE = {"schema": "autocop/qtable@1", "actions": ["a", "b"], "states": [{"state": [1], "atomic": [1.0, 2.0]}]}


@pytest.mark.parametrize(
    "name, text, expected",
    [
        ("adaptations.yaml", BILLION_LAUGHS, "adaptations.yaml:3: expected no YAML aliases"),
        ("road.yaml", "speed_limit: 60\nspeed_limit: 80\n", "road.yaml:2: expected each key once, got 'speed_limit' a second time"),
        ("road.yaml", "1: 60\n", "road.yaml:1: expected a string key, got 1"),
        ("road.yaml", "speed_limit: .nan\n", "road.yaml:1: expected a finite number, got .nan"),
        ("road.yaml", "speed_limit: !!python/object:os.system {}\n", "road.yaml:1: expected plain YAML (no tags)"),
        ("road.yaml", "speed_limit: 60\n---\nspeed_limit: 70\n", "road.yaml:2: expected one YAML document"),
        ("road.yaml", "speed_limit: " + "[" * 200 + "]" * 200 + "\n", "road.yaml:1: expected at most 64 levels of nesting"),
        ("road.yaml", "speed_limit: " + "9" * 5000 + "\n", "road.yaml:1: expected an integer of at most 4300 digits"),
        # (the field is found by reading the file again, loosely: the strict parse stops at the token)
        ("q.json", json.dumps(QTABLE).replace("2.0", "NaN"), "q.json:1: field 'states[0].atomic[1]': expected a finite number, got NaN"),
        ("q.json", json.dumps(QTABLE).replace("2.0", "1e999"), "q.json:1: field 'states[0].atomic[1]': expected a finite number, got 1e999"),
        ("q.json", json.dumps(QTABLE).replace('"atomic"', '"atomic": [0, 0], "atomic"'),
         "q.json:1: field 'states[0]': expected each key once, got 'atomic' a second time"),
        ("q.json", json.dumps(QTABLE).replace('"b"', '"b\\udc80"'),
         "q.json: field 'actions[1]': expected valid Unicode text (no lone surrogate)"),
    ],
    ids=["billion-laughs", "duplicate-key", "int-key", "nan", "python-tag", "two-documents", "deep", "huge-int",
         "json-nan", "json-overflow", "json-duplicate-key", "lone-surrogate"],
)
def test_a_bad_file_is_one_line_naming_file_line_and_field(tmp_path, capsys, monkeypatch, name, text, expected):
    monkeypatch.chdir(tmp_path)
    (tmp_path / name).write_text(text, encoding="utf-8", errors="surrogatepass")
    args = {
        "adaptations.yaml": ["generate", name, "--lang", "py", "-o", "out"],
        "road.yaml": ["record", "--sim", "driving", "--steps", "1", "--config", name, "-o", "t.jsonl"],
        "q.json": ["run", "--sim", "driving", "--adaptations", ".", "--qtable", name, "--steps", "1"],
    }[name]
    status, lines = run_autocop(capsys, *args)
    assert status == 1 and len(lines) == 1 and lines[0].startswith(f"error: {expected}"), lines
    assert sorted(p.name for p in tmp_path.iterdir()) == [name]


def test_utf16_and_byte_order_marks_are_named(tmp_path):
    from autocop_cli.errors import InputError
    from autocop_cli.fileio import read_config

    path = tmp_path / "road.yaml"
    path.write_text("speed_limit: 60\n", encoding="utf-16")
    with pytest.raises(InputError, match="road.yaml: expected UTF-8 text, got UTF-16 or UTF-32 \\(byte order mark\\)"):
        read_config(path)
    path.write_bytes(b"\xef\xbb\xbfspeed_limit: 60\n")
    assert read_config(path) == {"speed_limit": 60}
    path.write_bytes(b"speed_limit: 60\ntraffic: \xff\n")
    with pytest.raises(InputError, match="road.yaml:2: expected UTF-8 text, got byte 0xff"):
        read_config(path)


@pytest.mark.parametrize("args, expected", [
    (["learn", "t.jsonl"], "autocop/options@1"),
    (["generate", "t.jsonl", "--lang", "py"], "autocop/adaptations@1"),
    (["run", "--adaptations", ".", "--qtable", "t.jsonl", "--decisions", "1"], "autocop/qtable@1"),
    (["report", "t.jsonl"], "autocop/evaluation@1"),
])
def test_a_trace_given_for_a_document_is_named_by_its_schema(
    tmp_path, capsys, monkeypatch, args, expected
):
    """A trace (JSON Lines) given where a YAML or JSON document is expected was refused by the
    YAML parse of its second line (`t.jsonl:2: expected valid YAML or JSON, got did not find
    expected <document start>`); its first line's schema names what it is."""
    monkeypatch.chdir(tmp_path)
    trace_file(tmp_path / "t.jsonl", "driving", {})
    status, lines = run_autocop(capsys, *args)
    assert status == 1 and lines == [
        f"error: t.jsonl:1: field 'schema': expected '{expected}', got 'autocop/trace@1'"
    ], lines
    assert sorted(p.name for p in tmp_path.iterdir()) == ["t.jsonl"]


@pytest.mark.parametrize("args", [
    ["record", "--sim", "driving", "--ticks", "1", "--config", "t.jsonl", "-o", "r.jsonl"],
    ["mine", "cars.log", "--mapping", "t.jsonl", "--sim", "driving", "-o", "o.yaml"],
])
def test_a_trace_given_for_a_config_or_a_mapping_is_named(tmp_path, capsys, monkeypatch, args):
    """The same for the files without a schema: it said `t.jsonl:2: expected valid YAML or
    JSON, got did not find expected <document start>`."""
    monkeypatch.chdir(tmp_path)
    trace_file(tmp_path / "t.jsonl", "driving", {})
    (tmp_path / "cars.log").write_text("s,a,n\n0,straight,0\n")
    status, lines = run_autocop(capsys, *args)
    expected = "t.jsonl:1: expected one YAML or JSON document, got the JSON Lines of autocop/trace@1"
    assert status == 1 and lines == [f"error: {expected}"], lines
    assert sorted(p.name for p in tmp_path.iterdir()) == ["cars.log", "t.jsonl"]


def adaptation_with_state(state: list) -> dict:
    context = "Context_" + "_".join(map(str, state))
    return {"schema": "autocop/adaptations@1", "actions": ["straight"], "sim": None, "adaptations": [
        {"context": context, "state": state,
         "actions": ["straight", "straight"], "q": 1.0, "best_atomic_q": 1.0, "count": 1, "path": [state, state]}]}


def test_a_thirty_value_state_generates_javascript_that_parses(tmp_path, capsys):
    (tmp_path / "adaptations.yaml").write_text(json.dumps(adaptation_with_state(list(range(30)))))
    status, _ = run_autocop(capsys, "generate", str(tmp_path / "adaptations.yaml"), "--lang", "js", "-o", str(tmp_path / "js"))
    assert status == 0
    for module in (tmp_path / "js").glob("*.js"):  # (beside them: manifest.json)
        subprocess.run(["node", "--check", str(module)], check=True)


def test_a_state_too_long_to_name_a_file_is_one_line(tmp_path, capsys):
    (tmp_path / "adaptations.yaml").write_text(json.dumps(adaptation_with_state([10**99, 10**99, 10**99])))
    status, lines = run_autocop(capsys, "generate", str(tmp_path / "adaptations.yaml"), "--lang", "py", "-o", str(tmp_path / "py"))
    assert status == 1 and len(lines) == 1 and "field 'adaptations[0].state'" in lines[0]
    assert "a name of at most 200 characters" in lines[0] and not (tmp_path / "py").exists()


# ---- the last resort ------------------------------------------------------------------------


def test_an_unforeseen_failure_is_one_line_and_debug_shows_the_traceback(tmp_path, capsys, monkeypatch):
    import autocop_cli.mining

    def broken(*args, **kwargs):
        raise ValueError("something nobody foresaw")

    monkeypatch.setattr(autocop_cli.mining, "mine_traces", broken)
    trace_file(tmp_path / "trace.jsonl", "driving", {})
    status, lines = run_autocop(capsys, "mine", str(tmp_path / "trace.jsonl"))
    assert status == 1 and lines == [
        "error: internal error (ValueError: something nobody foresaw); run again with --debug for the traceback"
    ]
    with pytest.raises(ValueError, match="something nobody foresaw"):
        run_autocop(capsys, "--debug", "mine", str(tmp_path / "trace.jsonl"))
    cli._debug[0] = False


def test_a_file_the_system_refuses_is_one_line(tmp_path, capsys, monkeypatch):
    import autocop_cli.mining

    def refused(*args, **kwargs):
        raise PermissionError(13, "Permission denied", "out/options.yaml")

    monkeypatch.setattr(autocop_cli.mining, "mine_traces", refused)
    trace_file(tmp_path / "trace.jsonl", "driving", {})
    status, lines = run_autocop(capsys, "mine", str(tmp_path / "trace.jsonl"))
    assert status == 1 and lines == ["error: out/options.yaml: Permission denied"]


# ---- machine files: one meaning whatever the layout ------------------------------------------

COMMITTED = os.path.join(os.path.dirname(__file__), "..", "generated", "driving")


@pytest.mark.parametrize("name", ["options.yaml", "adaptations.yaml", "qtable.json"])
def test_a_machine_file_reads_the_same_in_any_layout_and_a_repeated_key_is_refused(tmp_path, name):
    import yaml

    from autocop_cli.agent import load_qtable
    from autocop_cli.errors import InputError
    from autocop_cli.learning import read_adaptations
    from autocop_cli.mining import read_options

    read = {"options.yaml": read_options, "adaptations.yaml": read_adaptations, "qtable.json": load_qtable}[name]
    text = open(os.path.join(COMMITTED, name), encoding="utf-8").read()
    document = json.loads(text)
    as_written = read(os.path.join(COMMITTED, name))
    for layout, other in (("indented", json.dumps(document, indent=2)), ("yaml", yaml.safe_dump(document))):
        (tmp_path / layout).write_text(other)
        assert read(tmp_path / layout) == as_written, layout
    # the same bytes as written, but one key repeated: not autocop's layout, so read strictly
    first = text.index('"actions":')
    (tmp_path / name).write_text(text[:first] + '"actions":["x"],' + text[first:])
    with pytest.raises(InputError, match="expected each key once, got 'actions' a second time"):
        read(tmp_path / name)


# ---- states: one kind of value at each position, each state once (autocop_cli/states.py) -------

KIND_RULE = "(each position of a state holds one kind of value: boolean, integer or string)"
OPTION = {"actions": ["east", "east"], "count": 2, "mean_return": 1.0}


def options_with_states(path, states, goal_states=()) -> None:
    """An options file that is not in autocop's layout (so read by the strict reader): the
    goal states on line 1, each state on a line of its own from line 4."""
    path.write_text(
        f'{{"schema": "autocop/options@1", "sim": null, "goal_states": {json.dumps(list(goal_states))},\n'
        '"mining": {"max_len": 10, "min_len": 2, "min_count": 1, "gamma": 0.6},\n"states": [\n'
        + ",\n".join(json.dumps({"state": state, "options": [OPTION]}) for state in states) + "\n]}\n"
    )


@pytest.mark.parametrize("name, states, goal_states, expected", [
    # (True, 2) == (1, 2): learn's tables would hold them as one state
    ("a boolean where an integer was", [[1, 2], [True, 2]], [],
     f":5: field 'states[1].state[0]': expected an integer like position 0 of states[0].state on line 4 {KIND_RULE}, "
     "got a boolean: true"),
    ("a goal state of another kind", [[1, 2]], [[True, 2]],
     ":4: field 'states[0].state[0]': expected a boolean like position 0 of goal_states[0] on line 1"),
    ("a state twice", [[1, 2], [1, 2]], [], ":5: field 'states[1].state': expected each state once, got [1, 2]"),
    ("a number in a state", [[1.0, 2]], [], ":4: field 'states[0].state[0]': expected true or false, an integer or a string, got 1.0"),
])
def test_options_states_never_merge(tmp_path, name, states, goal_states, expected):
    from autocop_cli.errors import InputError
    from autocop_cli.mining import read_options

    path = tmp_path / "options.yaml"
    options_with_states(path, states, goal_states)
    with pytest.raises(InputError) as caught:
        read_options(path)
    assert str(caught.value).startswith(f"{path}{expected}")


def test_a_qtable_state_of_another_kind_is_refused_not_taken_for_a_repeat(tmp_path, capsys):
    path = tmp_path / "qtable.json"
    path.write_text('{"schema": "autocop/qtable@1", "provenance": {}, "sim": null, "actions": ["a"], "states": [\n'
                    '{"state": [1, 2], "atomic": [0.5]},\n{"state": ["1", 2], "atomic": [0.0]},\n'
                    '{"state": [true, 2], "atomic": [0.0]}]}\n')
    status, lines = run_autocop(capsys, "evaluate", "--adaptations", str(tmp_path), "--qtable", str(path), "--sim", "driving")
    assert status == 1
    assert lines == [f"error: {path}:3: field 'states[1].state[0]': expected an integer like position 0 of "
                     f"states[0].state on line 2 {KIND_RULE}, got a string: \"1\""]


def test_adaptations_states_and_paths_hold_one_kind_a_position(tmp_path):
    from autocop_cli.errors import InputError
    from autocop_cli.learning import read_adaptations

    entry = {"context": "Context_60_0_1", "state": [60, 0, 1], "actions": ["a", "a"], "q": 1.0, "best_atomic_q": 0.5,
             "count": 3, "path": [[60, 0, 1], [60, False, 1]]}
    path = tmp_path / "adaptations.yaml"
    path.write_text(json.dumps({"schema": "autocop/adaptations@1", "sim": None, "actions": ["a"], "adaptations": [entry]}))
    with pytest.raises(InputError, match=r"field 'adaptations\[0\]\.path\[1\]\[1\]': expected an integer like position 1 of "
                                         r"adaptations\[0\]\.state on line 1 .*got a boolean: false"):
        read_adaptations(path)


@pytest.mark.parametrize("goal, expected", [
    ("true,2", "error: goal state [true, 2]: position 0 holds a boolean: true, but the states of {trace} hold an integer there, like [1, 2]"),
    ("1.0,2", "error: goal state '1.0,2': expected integers, true/false or text, got the number 1.0"),
])
def test_a_goal_state_of_another_kind_than_the_traces_is_refused(tmp_path, capsys, goal, expected):
    trace = tmp_path / "t.jsonl"
    trace.write_text('{"t":0,"episode":0,"state":[1,2],"action":"a","reward":1,"next_state":[1,2],"done":false}\n')
    out = tmp_path / "options.yaml"
    status, lines = run_autocop(capsys, "mine", str(trace), "--goal-state", goal, "-o", str(out))
    assert (status, lines) == (1, [expected.format(trace=trace)])
    assert not out.exists()


@pytest.mark.parametrize("state, expected", [
    # mined from another system's log: never met, and learn said that no option was worth it
    ([0, 0], "error: options: state [0, 0]: 2 values, but the states of warehouse have 3, like [0, 0, true]"),
    # (0, 0, 1) == (0, 0, True): the option would run in the warehouse's state (0, 0, True)
    ([0, 0, 1], "error: options: state [0, 0, 1]: position 2 holds an integer: 1, but the states of warehouse hold "
                "a boolean there, like [0, 0, true]"),
])
def test_learn_refuses_options_whose_states_are_not_shaped_like_the_simulators(tmp_path, capsys, state, expected):
    path = tmp_path / "options.yaml"
    options_with_states(path, [state])
    out = tmp_path / "out" / "adaptations.yaml"
    status, lines = run_autocop(capsys, "learn", str(path), "--sim", "warehouse", "--episodes", "2", "-o", str(out))
    assert (status, lines) == (1, [expected])
    assert not out.parent.exists() or not any(out.parent.iterdir())


# ---- run and evaluate: the Q-table's and the adaptations' states are the simulator's -----------

WAREHOUSE = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", "generated", "warehouse"))
TWO_PACKAGES = {"packages": [[2, 3], [0, 4]]}  # the warehouse's states gain a fourth value, the package


def warehouse_qtable(path, states, params=None) -> None:
    """A Q-table of the warehouse (with ``params``) holding ``states``, as a hand or another tool writes it."""
    path.write_text(json.dumps({
        "schema": "autocop/qtable@1", "provenance": {}, "sim": {"sim": "warehouse", "params": params or {}},
        "actions": ["north", "south", "east", "west", "pickup", "dropoff"],
        "states": [{"state": state, "atomic": [0.0] * 6, "options": []} for state in states],
    }))


@pytest.mark.parametrize("command", [["run", "--episodes", "3"], ["evaluate", "--episodes", "3", "--seeds", "2"]])
@pytest.mark.parametrize("inputs, expected", [
    # learned on the warehouse of one package cell, run on one of two: its states were never met,
    # the atomic policy never found them and no adaptation fired
    (["--qtable", "{warehouse}/qtable.json", "--config", "{tmp_path}/two.yaml"],
     "error: {warehouse}/qtable.json: state [0, 0, false]: 3 values, but the states of warehouse have 4, "
     "like [0, 0, true, 1]"),
    # a Q-table edited by hand (or written by another tool) that holds 1 where the warehouse holds true
    (["--qtable", "{tmp_path}/edited.json"],
     "error: {tmp_path}/edited.json: state [0, 0, 1]: position 2 holds an integer: 1, but the states of warehouse "
     "hold a boolean there, like [0, 0, true]"),
    # the adaptations of the one-package warehouse with a Q-table of the two-package one
    (["--qtable", "{tmp_path}/four.json"],
     "error: {warehouse}/py/context_0_0_true.py: state [0, 0, true]: 3 values, but the states of warehouse have 4, "
     "like [0, 0, true, 1]"),
])
def test_run_and_evaluate_refuse_a_qtable_or_adaptations_not_shaped_like_the_simulators_states(
    tmp_path, capsys, command, inputs, expected
):
    (tmp_path / "two.yaml").write_text(json.dumps(TWO_PACKAGES))
    warehouse_qtable(tmp_path / "edited.json", [[0, 0, 1], [0, 1, 1]])
    warehouse_qtable(tmp_path / "four.json", [[0, 0, True, 0], [0, 0, True, 1]], TWO_PACKAGES)
    out = tmp_path / "result.json"
    where = {"warehouse": WAREHOUSE, "tmp_path": tmp_path}
    flags = [flag.format(**where) for flag in inputs]
    status, lines = run_autocop(capsys, *command, "--adaptations", WAREHOUSE, *flags, "--json", str(out))
    assert (status, lines) == (1, [expected.format(**where)])
    assert not out.exists()


def test_a_state_in_a_message_is_json_and_short_whatever_it_holds():
    """Messages showed a simulator's state as Python ([19, True]) beside a trace's as JSON, and
    a wide or hostile state whole (a warning of 81 values printed each state twice)."""
    from autocop_cli.states import state_text

    assert state_text((19, True, "far")) == '[19, true, "far"]'
    assert state_text(tuple(range(100, 180))) == "[100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, ...]"
    assert state_text(("x" * 10**6, 1)) == '["' + "x" * 60 + '...", ...]'
    assert state_text((10**5000,)) == "[<an integer of 16,610 bits>]"  # (Python writes at most 4,300 digits)
    assert state_text((object,)) == "[\"<class 'object'>\"]"  # a bad state's value: its repr
    looped: list = []
    looped.append(looped)
    assert state_text((looped, 1)) == "[<a list>, 1]"
