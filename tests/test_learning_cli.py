"""`autocop learn` end to end: files written, reproducible, read back by the next stages."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from autocop_cli.agent import QTable, load_qtable, save_qtable
from autocop_cli.learning import read_adaptations
from autocop_cli.mining import mine_trace

ROOT = Path(__file__).resolve().parent.parent
TRACES = ROOT / "traces"
ACTIONS = ("straight", "slow_down", "speed_up", "steer_left", "steer_right")


def run_cli(*args, cwd, stdin=None):
    return subprocess.run([sys.executable, "-m", "autocop_cli", "learn", *map(str, args)],
                          capture_output=True, text=True, cwd=cwd, input=stdin)


@pytest.fixture(scope="module")
def options_dir(tmp_path_factory):
    folder = tmp_path_factory.mktemp("learn")
    mine_trace(TRACES / "driving.jsonl", folder / "options.yaml")
    mine_trace(TRACES / "warehouse.jsonl", folder / "warehouse.yaml")
    return folder


def test_learn_reads_the_options_from_standard_input_as_from_their_file(options_dir, tmp_path):
    """`autocop mine t.jsonl -o - | autocop learn -`: the same adaptations and Q-table, byte for
    byte, but for the input's name in the provenance, <stdin>, with the sha256 of the bytes read
    (also in --json's); a bad field on standard input is named at its line, as in a file."""
    import hashlib

    text = (options_dir / "options.yaml").read_text()
    budget = ("--decisions", "1500", "--gate-rollouts", "4")
    from_file = run_cli(options_dir / "options.yaml", "-o", "file/adaptations.yaml", *budget, cwd=tmp_path)
    piped = run_cli("-", "-o", "piped/adaptations.yaml", "--json", "piped.json", *budget, cwd=tmp_path, stdin=text)
    assert from_file.returncode == piped.returncode == 0, from_file.stderr + piped.stderr
    digest = hashlib.sha256(text.encode()).hexdigest()
    assert json.loads((tmp_path / "piped.json").read_text())["provenance"]["inputs"] == [
        {"file": "<stdin>", "sha256": digest}]
    for name in ("adaptations.yaml", "qtable.json"):
        named = (tmp_path / "file" / name).read_text()
        assert '{"file":"options.yaml","sha256":"%s"}' % digest in named, name
        assert (tmp_path / "piped" / name).read_text() == named.replace(
            '{"file":"options.yaml"', '{"file":"<stdin>"'), name
    document = yaml.safe_load(text)
    document["states"][2]["options"][0]["count"] = -3
    block = yaml.safe_dump(document)
    line = next(i for i, row in enumerate(block.splitlines(), 1) if row.strip() == "count: -3")
    bad = run_cli("-", "-o", "bad.yaml", cwd=tmp_path, stdin=block)
    assert (bad.returncode, bad.stderr.strip()) == (
        1, f"error: <stdin>:{line}: field 'states[2].options[0].count': expected an integer >= 1, got -3")
    empty = run_cli("-", "-o", "bad.yaml", cwd=tmp_path, stdin="")
    assert (empty.returncode, empty.stderr.strip()) == (
        1, "error: <stdin>: expected an autocop/options document (a mapping), got an empty document")
    assert not (tmp_path / "bad.yaml").exists()


def test_a_learning_curve_named_as_another_format_is_refused_before_learning(options_dir, tmp_path):
    """`learn --curve curve.csv` learned for minutes, then wrote JSON into curve.csv."""
    done = run_cli(options_dir / "options.yaml", "-o", "a/adaptations.yaml", "--curve", "curve.csv", cwd=tmp_path)
    assert (done.returncode, done.stderr.strip()) == (1, "error: --curve curve.csv: the learning curve is written as "
                                                         "JSON (autocop/learning-curve@1, what autocop report --learning "
                                                         "reads): name it .json")
    assert list(tmp_path.iterdir()) == []


def test_learn_refuses_a_terminal_for_standard_input(monkeypatch, tmp_path):
    """`autocop learn -` typed with no pipe would wait on the keyboard: refused at once."""
    from types import SimpleNamespace

    from autocop_cli.errors import AutocopError
    from autocop_cli.learning import learn_file

    monkeypatch.setattr(sys, "stdin", SimpleNamespace(isatty=lambda: True))
    with pytest.raises(AutocopError, match=r"^-: standard input is a terminal: pipe the options into it"):
        learn_file("-", tmp_path / "a.yaml")
    monkeypatch.setattr(sys, "stdin", None)
    with pytest.raises(AutocopError, match=r"^-: there is no standard input \(it is closed\)"):
        learn_file("-", tmp_path / "a.yaml")


def test_learn_writes_adaptations_and_qtable_byte_identically_for_a_seed(options_dir):
    result = run_cli("options.yaml", "-o", "out/adaptations.yaml", cwd=options_dir)
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    assert lines[0].startswith("learned driving: 8000 decisions, ")
    assert lines[2].split() == ["state", "actions", "q", "best", "atomic", "q", "count", "paper"]
    assert any(line.startswith("[60, 0, 1]  steer_left, steer_right ") and line.endswith("same") for line in lines)
    first = {name: (options_dir / "out" / name).read_bytes() for name in ("adaptations.yaml", "qtable.json")}

    adaptations = read_adaptations(options_dir / "out" / "adaptations.yaml")
    assert adaptations.sim["sim"] == "driving" and adaptations.qtable == "qtable.json"
    assert adaptations.provenance["parameters"]["decisions"] == 8000
    assert adaptations.provenance["inputs"][0]["file"] == "options.yaml"
    assert [a.state for a in adaptations.adaptations] == sorted(a.state for a in adaptations.adaptations)
    qtable = load_qtable(options_dir / "out" / "qtable.json")
    assert qtable.options[(60, 0, 1)][("steer_left", "steer_right")] == pytest.approx(
        next(a.q for a in adaptations.adaptations if a.state == (60, 0, 1)), abs=1e-6)
    assert str(options_dir) not in first["adaptations.yaml"].decode() + first["qtable.json"].decode()

    assert run_cli("options.yaml", "-o", "out/adaptations.yaml", cwd=options_dir).returncode == 0
    assert first == {name: (options_dir / "out" / name).read_bytes() for name in first}
    other = run_cli("options.yaml", "-o", "seed1.yaml", "--qtable-out", "q/seed1.json", "--seed", "1", cwd=options_dir)
    assert other.returncode == 0, other.stderr
    assert read_adaptations(options_dir / "seed1.yaml").qtable == "q/seed1.json"
    assert (options_dir / "q" / "seed1.json").read_bytes() != first["qtable.json"]


def test_best_option_selection_keeps_more_states(options_dir):
    assert run_cli("warehouse.yaml", "-o", "w.yaml", cwd=options_dir).returncode == 0
    assert run_cli("warehouse.yaml", "-o", "wb.yaml", "--select", "best-option", cwd=options_dir).returncode == 0
    default = read_adaptations(options_dir / "w.yaml").adaptations
    best = read_adaptations(options_dir / "wb.yaml").adaptations
    assert {a.state for a in default} < {a.state for a in best}
    assert read_adaptations(options_dir / "w.yaml").provenance["parameters"]["episodes"] == 600


@pytest.mark.parametrize(
    "args, message",
    [
        (["options.yaml", "--episodes", "3"], "error: driving is a continuing task"),
        (["options.yaml", "--sim", "warehouse"],
         "error: options.yaml:7: field 'states[0].options[0].actions[0]': "
         "expected an atomic action of the simulator (north, south, east, west, pickup, dropoff), "
         "got 'speed_up'"),
        # An options file edited by hand: the slip is named by the file, its line and the field
        # (it was 'error: option action ... is not an atomic action', naming no file; then no line).
        (["typo.yaml"],
         "error: typo.yaml:LINE: field 'states[0].options[0].actions[1]': expected an atomic "
         "action of the simulator (straight, slow_down, speed_up, steer_left, steer_right), "
         "got 'speed_upp'"),
        (["options.yaml", "--select", "best"], "error: --select: expected best-value, tolerance or best-option"),
        (["missing.yaml"], "error: missing.yaml: no such file"),
        (["options.yaml", "--config", "bad.yaml"], "error: bad.yaml:1: field 'speed_limt'"),
        # A Q-table to start from that does not fit is named by its path (it was 'the Q-table
        # to start from has the actions ...', naming no file).
        (["options.yaml", "--start-from", "warehouse-q.json"],
         "error: warehouse-q.json:1: field 'actions': expected the simulator's actions "
         "['straight', 'slow_down', 'speed_up', 'steer_left', 'steer_right'], got ['north', "),
        (["options.yaml", "--start-from", "narrow-q.json"],
         "error: narrow-q.json: state [60, 0]: 2 values, but the states of driving have 3, like "),
    ],
)
def test_bad_input_is_one_error_line_and_nothing_written(options_dir, args, message):
    (options_dir / "bad.yaml").write_text("speed_limt: 50\n")
    document = json.loads((options_dir / "options.yaml").read_text())
    document["states"][0]["options"][0]["actions"][1] = "speed_upp"
    typo = yaml.safe_dump(document, sort_keys=False)  # a YAML file, one value a line
    (options_dir / "typo.yaml").write_text(typo)
    message = message.replace("LINE", str(typo.splitlines().index("    - speed_upp") + 1))
    shutil.copy(ROOT / "generated" / "warehouse" / "qtable.json", options_dir / "warehouse-q.json")
    narrow = QTable(list(ACTIONS), {(60, 0): [0.0] * len(ACTIONS)})
    save_qtable(options_dir / "narrow-q.json", narrow)
    result = run_cli(*args, "-o", "never.yaml", cwd=options_dir)
    assert result.returncode == 1
    assert result.stderr.startswith(message) and result.stderr.count("\n") == 1, result.stderr
    assert not (options_dir / "never.yaml").exists()


def generate_cli(*args, cwd):
    return subprocess.run([sys.executable, "-m", "autocop_cli", "generate", *map(str, args)],
                          capture_output=True, text=True, cwd=cwd)


def test_generate_makes_the_modules_run_as_the_options_were_learned(options_dir, tmp_path):
    """learn --no-interrupt learned (and gated) the options open-loop: generate, told nothing,
    makes open-loop modules; --interrupt makes them watch their paths; the default learn's
    file gives modules that watch them, as before."""
    shutil.copy(options_dir / "warehouse.yaml", tmp_path / "options.yaml")
    learned = run_cli("options.yaml", "--sim", "warehouse", "--episodes", "200", "--no-interrupt", "-o", "open.yaml",
                      "-q", cwd=tmp_path)
    assert learned.returncode == 0, learned.stderr
    assert read_adaptations(tmp_path / "open.yaml").selection["interrupt"] is False
    assert all(a.path for a in read_adaptations(tmp_path / "open.yaml").adaptations)  # (it could watch them)
    for flags, literal, recorded in (((), "interrupt=False", '"interrupt": false'),
                                     (("--interrupt",), "interrupt=True", '"interrupt": true'),
                                     (("--no-interrupt",), "interrupt=False", '"interrupt": false')):
        done = generate_cli("open.yaml", "--lang", "py", "-o", "py", "-q", *flags, cwd=tmp_path)
        assert done.returncode == 0, done.stderr
        modules = [p.read_text() for p in sorted((tmp_path / "py").glob("context_*.py"))]
        assert modules and all(f"run_steps(self, STEPS, {literal})" in text and recorded in text for text in modules)

    assert run_cli("options.yaml", "--sim", "warehouse", "--episodes", "200", "-o", "closed.yaml", "-q",
                   cwd=tmp_path).returncode == 0
    assert "interrupt" not in read_adaptations(tmp_path / "closed.yaml").selection
    assert generate_cli("closed.yaml", "--lang", "py", "-o", "py", "-q", cwd=tmp_path).returncode == 0
    modules = [p.read_text() for p in sorted((tmp_path / "py").glob("context_*.py"))]
    assert modules and all("run_steps(self, STEPS, interrupt=True)" in text and "interrupt\": " not in text
                           for text in modules)


@pytest.mark.parametrize("value, got", [('"no"', 'a string: "no"'), ("null", "null"), ("0", "an integer: 0")])
def test_a_selection_interrupt_that_is_not_a_boolean_is_one_error_line(options_dir, tmp_path, value, got):
    shutil.copy(options_dir / "warehouse.yaml", tmp_path / "options.yaml")
    assert run_cli("options.yaml", "--sim", "warehouse", "--episodes", "100", "--no-interrupt", "-o", "a.yaml", "-q",
                   cwd=tmp_path).returncode == 0
    lines = (tmp_path / "a.yaml").read_text().splitlines(keepends=True)
    line = next(i for i, row in enumerate(lines, 1) if row.startswith('"selection":'))
    assert lines[line - 1].endswith('"interrupt":false},\n')
    lines[line - 1] = lines[line - 1].replace('"interrupt":false}', f'"interrupt":{value}}}')
    (tmp_path / "a.yaml").write_text("".join(lines))
    done = generate_cli("a.yaml", "--lang", "js", "-o", "js", cwd=tmp_path)
    assert done.returncode == 1 and not (tmp_path / "js").exists()
    assert done.stderr == (f"error: a.yaml:{line}: field 'selection.interrupt': expected true or false (whether the "
                           f"options were learned interrupting), got {got}\n")
