import subprocess
import sys
from pathlib import Path

import pytest

COMMANDS = ["record", "mine", "learn", "generate", "run", "evaluate", "online", "report", "demo"]


def autocop(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "autocop_cli", *args], capture_output=True, text=True)


def test_help_lists_every_command_in_pipeline_order():
    result = autocop("--help")
    assert result.returncode == 0
    listed = [line.split()[0] for line in result.stdout.split("Commands:", 1)[1].splitlines() if line.strip()]
    assert listed == COMMANDS


def test_bad_input_is_one_error_line_and_exit_status_1(tmp_path):
    result = autocop("record", "--sim", "nope", "--steps", "5", "-o", str(tmp_path / "t.jsonl"))
    assert result.returncode == 1
    assert result.stderr.strip().splitlines() == [
        "error: unknown simulator 'nope': expected a known simulator (driving, warehouse, gymnasium:ID or package.module:Class)"
    ]
    assert not list(tmp_path.iterdir())


def test_one_vocabulary_and_the_old_spellings_still_work_hidden(tmp_path):
    new = autocop("record", "--sim", "warehouse", "--ticks", "300", "-o", str(tmp_path / "new.jsonl"))
    old = autocop("record", "--sim", "warehouse", "--steps", "300", "--output", str(tmp_path / "old.jsonl"))
    assert new.returncode == old.returncode == 0, new.stderr + old.stderr
    assert (tmp_path / "new.jsonl").read_bytes() == (tmp_path / "old.jsonl").read_bytes()
    both = autocop("record", "--sim", "warehouse", "--ticks", "5", "--steps", "5", "-o", str(tmp_path / "x.jsonl"))
    assert both.returncode == 1
    assert both.stderr.strip() == "error: --steps is the old name of --ticks: give one of them"
    missing = autocop("online", "--sim", "driving")  # a usage error, as click's own
    assert missing.returncode == 2 and missing.stderr.strip().splitlines()[-1] == (
        "Error: give the simulator (--sim SIM) and the ticks to run (--ticks N), "
        "or --resume -o DIR.")
    for command, flags in {"record": ("--ticks", "-o, --out"), "learn": ("--decisions", "-o, --out"),
                           "run": ("--decisions",), "evaluate": ("--decisions",), "online": ("--ticks", "-o, --out"),
                           "demo": ("-o, --out",), "generate": ("-o, --out",), "mine": ("-o, --out",)}.items():
        shown = autocop(command, "--help").stdout
        assert all(flag in shown for flag in flags), command
        assert "--steps" not in shown and "--output" not in shown and "--workdir" not in shown, command


def test_each_command_says_where_its_learning_rates_come_from():
    """record's and online's help said '[default: the trace's, ...]': neither has a trace to take
    them from. learn takes them from the trace its options were mined from, after the
    --hyperparams file (agent.hyperparams_for)."""
    source = {"record": "the --hyperparams file's, else the catalog's",
              "online": "the --hyperparams file's, else the catalog's",
              "learn": "the --hyperparams file's, else the trace's (its options file says), else the catalog's"}
    for command, first in source.items():
        shown = " ".join(autocop(command, "--help").stdout.split())
        assert f"Learning rate in (0, 1] [default: {first} for the simulator, else 0.1]" in shown, command
        assert f"Discount factor in [0, 1] [default: {first} for the simulator, else 0.6]" in shown, command


def test_generate_writes_beside_its_input_by_default(tmp_path):
    import shutil
    from pathlib import Path

    fixtures = Path(__file__).parent / "js" / "fixtures" / "driving"
    shutil.copy(fixtures / "adaptations.yaml", tmp_path / "adaptations.yaml")
    done = subprocess.run([sys.executable, "-m", "autocop_cli", "generate", str(tmp_path / "adaptations.yaml"), "--lang", "js"],
                          capture_output=True, text=True, cwd=tmp_path.parent)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "js" / "index.js").is_file()


def test_json_dash_on_every_command_prints_one_json_document_on_stdout(tmp_path):
    import json
    from pathlib import Path

    root = Path(__file__).resolve().parent.parent
    fixture = root / "tests" / "js" / "fixtures" / "driving" / "adaptations.yaml"

    def result(*args: str) -> dict:
        done = subprocess.run([sys.executable, "-m", "autocop_cli", *args, "--json", "-"], capture_output=True,
                              text=True, cwd=tmp_path)
        assert done.returncode == 0, done.stderr
        document = json.loads(done.stdout)  # nothing else on stdout
        assert document["schema"] == "autocop/result@1"
        return document

    recorded = result("record", "--sim", "warehouse", "--episodes", "40", "-o", "w.jsonl", "--qtable-out", "q.json")
    assert recorded["command"] == "record" and recorded["episodes"] == 40
    mined = result("mine", "w.jsonl", "-o", "options.yaml")
    assert mined["options"] > 0 and mined["options_file"] == "options.yaml"
    learned = result("learn", "options.yaml", "--episodes", "40", "--gate-rollouts", "0", "-o", "a.yaml")
    assert learned["adaptations_file"] == "a.yaml" and isinstance(learned["adaptations"], list)
    (tmp_path / "d").mkdir()
    (tmp_path / "d" / "adaptations.yaml").write_bytes(fixture.read_bytes())
    generated = result("generate", "d/adaptations.yaml", "--lang", "js")
    assert generated["out"] == "d/js" and generated["files"][-1] == "index.js"
    ran = result("online", "--sim", "warehouse", "--ticks", "2000", "-o", "on")
    assert ran["ticks"] >= 2000 and "in_force" in ran
    for document in (recorded, mined, learned, generated, ran):
        assert set(document) >= {"schema", "command", "provenance"}
        assert document["provenance"]["command"] == document["command"]
    # the provenance names what was read, with its sha256, and the options given
    import hashlib

    assert mined["provenance"]["inputs"] == [{"file": "w.jsonl", "sha256": hashlib.sha256((tmp_path / "w.jsonl").read_bytes()).hexdigest()}]
    assert recorded["provenance"]["parameters"]["episodes"] == 40 and recorded["provenance"]["seed"] == 0
    assert learned["provenance"]["inputs"][0]["file"] == "options.yaml" and learned["provenance"]["parameters"]["gate_rollouts"] == 0


def test_the_invoked_command_alone_is_built_and_behaves_as_in_the_whole_application(monkeypatch):
    # the start-up shortcut builds only the command the arguments name; its help, usage and
    # errors must be those of the whole application (which completion also gets)
    from typer.testing import CliRunner

    from autocop_cli import cli
    from autocop_cli.cli import _app_for, app

    monkeypatch.setattr(cli, "_debug", [False])  # --debug below must not outlive the test

    runner = CliRunner()
    for args in (["run", "--help"], ["--debug", "mine", "--bogus"], ["generate"], ["learn", "x", "--gamma", "2"]):
        narrowed = _app_for(args)
        assert [c.name for c in narrowed.registered_commands] == [args[0] if args[0] != "--debug" else "mine"]
        alone, whole = runner.invoke(narrowed, args), runner.invoke(app, args)
        assert (alone.exit_code, alone.output) == (whole.exit_code, whole.output)
        assert alone.exit_code != 0 or "Usage: autocop" in alone.output
    for args in ([], ["--help"], ["--version"], ["runn"]):
        assert _app_for(args) is app
    near = autocop("runn")
    assert near.returncode == 2 and "Did you mean 'run'?" in near.stderr


def _sample_folder(tmp_path):
    """A copy of the committed driving adaptations (adaptations.yaml, options.yaml, qtable.json, py/)."""
    import shutil
    from pathlib import Path

    folder = tmp_path / "driving"
    shutil.copytree(Path(__file__).parent.parent / "generated" / "driving", folder)
    return folder


def _contents(folder):
    return {path: path.read_bytes() for path in sorted(folder.rglob("*")) if path.is_file()}


def test_an_output_that_is_an_input_or_another_output_is_refused_before_anything_is_written(tmp_path):
    """An output path equal to an input (or to another output, or inside a folder the command
    replaces) would lose the user's file: one error line naming both, exit 1, every file as it was."""
    import shutil
    from pathlib import Path

    g = _sample_folder(tmp_path)
    shutil.copy(Path(__file__).parent.parent / "traces" / "driving.jsonl", tmp_path / "trace.jsonl")
    shutil.copy(g / "qtable.json", tmp_path / "qtable.json")
    evaluated = autocop("evaluate", "--adaptations", str(g), "--seeds", "2", "--decisions", "50", "--quiet",
                        "--json", str(tmp_path / "evaluation.json"))
    assert evaluated.returncode == 0, evaluated.stderr
    before = _contents(tmp_path)
    t, o, q = str(tmp_path / "trace.jsonl"), str(g / "options.yaml"), str(g / "qtable.json")
    refused = {
        ("mine", t, "-o", t): f"error: {t}: -o/--out would overwrite the trace, which the command reads; give another file",
        ("learn", o, "-o", o): f"error: {o}: -o/--out would overwrite OPTIONS_FILE, which the command reads; give another file",
        ("learn", o, "-o", str(tmp_path / "a.yaml"), "--start-from", str(tmp_path / "qtable.json")):
            f"error: {tmp_path / 'qtable.json'}: --qtable-out (by default qtable.json beside -o/--out) would overwrite --start-from, which the command reads; give another file",
        ("learn", o, "-o", str(tmp_path / "a.yaml"), "--curve", str(tmp_path / "c.json"), "--json", str(tmp_path / "c.json")):
            f"error: {tmp_path / 'c.json'}: given to both --curve and --json; give each output its own file",
        ("record", "--sim", "driving", "--ticks", "5", "-o", t, "--qtable-out", t):
            f"error: {t}: given to both -o/--out and --qtable-out; give each output its own file",
        ("record", "--sim", "driving", "--ticks", "5", "-o", "-", "--json", "-"):
            "error: -o/--out and --json both write to standard output; give one of them a file",
        ("record", "--sim", "driving", "--ticks", "5", "-o", str(tmp_path / "new.jsonl"), "--json", str(g)):
            f"error: {g}: exists and is a folder; give a file name",
        ("run", "--adaptations", str(g), "--decisions", "5", "--json", q):
            f"error: {q}: --json would overwrite the Q-table, which the command reads; give another file",
        ("evaluate", "--adaptations", str(g), "--seeds", "2", "--decisions", "5", "--json", q):
            f"error: {q}: --json would overwrite the Q-table, which the command reads; give another file",
        ("generate", str(g / "adaptations.yaml"), "--lang", "py", "--json", str(g / "py" / "manifest.json")):
            f"error: {g / 'py' / 'manifest.json'}: --json is inside -o/--out ({g / 'py'}), which the command replaces; give a file outside it",
        ("online", "--sim", "driving", "--ticks", "50", "-o", str(tmp_path / "on"), "--timeline", str(tmp_path / "on" / "trace.jsonl")):
            f"error: {tmp_path / 'on' / 'trace.jsonl'}: given to both -o/--out and --timeline; give each output its own file",
        ("report", str(tmp_path / "evaluation.json"), "--json", str(tmp_path / "trace.jsonl")):
            f"error: {t}: --json would overwrite --trace, which the command reads; give another file",
    }
    for args, line in refused.items():
        result = autocop(*args)
        assert (result.returncode, result.stderr.strip(), result.stdout) == (1, line, ""), args
    assert _contents(tmp_path) == before


def test_a_negative_seed_is_refused_as_out_of_range_not_an_internal_error(tmp_path):
    g = _sample_folder(tmp_path)
    for args, flag in {
        ("record", "--sim", "driving", "--ticks", "5", "--seed", "-1", "-o", str(tmp_path / "t.jsonl")): "--seed",
        ("learn", str(g / "options.yaml"), "--seed", "-1", "-o", str(tmp_path / "a.yaml")): "--seed",
        ("run", "--adaptations", str(g), "--decisions", "5", "--seed", "-1"): "--seed",
        ("evaluate", "--adaptations", str(g), "--decisions", "5", "--first-seed", "-1"): "--first-seed",
        ("online", "--sim", "driving", "--ticks", "5", "--seed", "-1", "-o", str(tmp_path / "on")): "--seed",
    }.items():
        result = autocop(*args)
        assert result.returncode == 2, args
        assert result.stderr.strip().splitlines()[-1] == f"Error: Invalid value for '{flag}': -1 is not in the range x>=0.", args
    swept = autocop("evaluate", "--adaptations", str(g), "--seeds", "2", "--decisions", "5", "--sweep", "seed=-1")
    assert (swept.returncode, swept.stderr.strip()) == (1, "error: --sweep seed=-1: seed: expected an integer >= 0, got -1")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["driving"]


def test_mining_bounds_are_checked_on_the_command_line_naming_their_flags(tmp_path):
    """--max-len 0 said "mining parameter max_len = 0" (the library's name) with status 1; a
    value out of a flag's range is a usage error, and bounds that contradict each other name
    both flags."""
    from pathlib import Path

    trace = Path(__file__).parent.parent / "traces" / "driving.jsonl"
    out = str(tmp_path / "o.yaml")
    for flag in ("--max-len", "--min-len", "--min-count", "--batch-size"):
        result = autocop("mine", str(trace), flag, "0", "-o", out)
        assert result.returncode == 2, flag
        assert result.stderr.strip().splitlines()[-1] == f"Error: Invalid value for '{flag}': 0 is not in the range x>=1.", flag
    crossed = autocop("mine", str(trace), "--min-len", "5", "--max-len", "3", "-o", out)
    assert (crossed.returncode, crossed.stderr.strip()) == (
        1, "error: --min-len 5 is above --max-len 3: an option has from --min-len to --max-len actions")
    assert list(tmp_path.iterdir()) == []


def test_a_budget_missing_or_given_twice_is_a_usage_error(tmp_path):
    """It exited 1 as a bad input does; a command line that cannot run is click's usage error."""
    g = _sample_folder(tmp_path)
    for args, line in {
        ("run", "--adaptations", str(g)):
            "Missing option '--decisions' or '--episodes': "
            "give one budget, --decisions N or --episodes N.",
        ("run", "--adaptations", str(g), "--decisions", "5", "--episodes", "2"):
            "give one budget, --decisions N or --episodes N, not both.",
        ("evaluate", "--adaptations", str(g), "--decisions", "5", "--episodes", "2"):
            "give one budget, --decisions N or --episodes N, not both.",
        ("learn", str(g / "options.yaml"), "--decisions", "5", "--episodes", "2",
         "-o", str(tmp_path / "a.yaml")):
            "give one budget, --decisions N or --episodes N, not both.",
        ("record", "--sim", "driving", "--ticks", "5", "--episodes", "2",
         "-o", str(tmp_path / "t.jsonl")):
            "give one budget, --ticks N or --episodes N, not both.",
        ("online", "--ticks", "5", "-o", str(tmp_path / "on")):
            "give the simulator (--sim SIM) and the ticks to run (--ticks N), or --resume -o DIR.",
        # The budget of the other unit says what the command counts (click said "No such option:
        # --ticks (Possible options: --max-ticks)", a flag of another meaning).
        ("run", "--adaptations", str(g), "--ticks", "5"):
            "run counts decisions, not ticks (an option is one decision of several ticks): "
            "give --decisions N or --episodes N.",
        ("evaluate", "--adaptations", str(g), "--ticks", "5"):
            "evaluate counts decisions, not ticks (an option is one decision of several ticks): "
            "give --decisions N or --episodes N.",
        ("learn", str(g / "options.yaml"), "--ticks", "5", "-o", str(tmp_path / "a.yaml")):
            "learn counts decisions, not ticks (an option is one decision of several ticks): "
            "give --decisions N or --episodes N.",
        ("record", "--sim", "driving", "--decisions", "5", "-o", str(tmp_path / "t.jsonl")):
            "record counts ticks, not decisions (each tick is one primitive action): give --ticks N or --episodes N.",
        ("online", "--sim", "driving", "--decisions", "5", "-o", str(tmp_path / "on")):
            "online counts ticks, not decisions (each tick is one primitive action): give --ticks N.",
        ("online", "--sim", "warehouse", "--episodes", "5", "-o", str(tmp_path / "on")):
            "online counts ticks, not episodes (it runs on across them, as the system does): give --ticks N.",
    }.items():
        result = autocop(*args)
        assert result.returncode == 2, (args, result.stderr)
        usage = result.stderr.splitlines()[0]
        assert usage.startswith("Usage: ") and f" {args[0]} [OPTIONS]" in usage, args
        assert result.stderr.strip().splitlines()[-1] == f"Error: {line}", args
    assert sorted(p.name for p in tmp_path.iterdir()) == ["driving"]


def test_a_json_result_holds_only_finite_numbers(tmp_path):
    """A reward parameter of 1e308 is finite, the sum of rewards is not: run --json wrote
    "return":Infinity, which no JSON parser reads."""
    g = _sample_folder(tmp_path)
    (tmp_path / "big.yaml").write_text("reward_clear: 1.0e+308\n")
    result = autocop("run", "--adaptations", str(g), "--config", str(tmp_path / "big.yaml"), "--decisions", "3000",
                     "--json", str(tmp_path / "r.json"), "--quiet")
    assert (result.returncode, result.stderr) == (1, f"error: {tmp_path / 'r.json'}: not written: field 'figures.return' is "
                                                     "inf, and JSON holds only finite numbers (a sum beyond a float's range: "
                                                     "rewards or parameters too large?)\n")
    assert not (tmp_path / "r.json").exists()


def test_budget_errors_name_the_flags_and_a_sweep_only_flag_alone_is_an_error(tmp_path):
    """The budget errors spoke of "steps" (the old name); evaluate ignored --options and
    --start-from without a sweep."""
    g = _sample_folder(tmp_path)
    rows = g / "rows.jsonl"  # no header: nothing names the goal
    rows.write_text('{"t": 0, "episode": 0, "state": [1], "action": "go", "reward": 1.0, "next_state": [2], "done": true}\n')
    for args, line in {
        ("run", "--adaptations", str(g), "--episodes", "2"):
            "error: driving is a continuing task (it has no episodes): give a number of decision points (--decisions N)",
        ("record", "--sim", "driving", "--episodes", "2", "-o", str(tmp_path / "t.jsonl")):
            "error: driving is a continuing task (it has no episodes): give a number of ticks (--ticks N), without --max-ticks N",
        ("evaluate", "--adaptations", str(g), "--seeds", "2", "--decisions", "5", "--options", str(g / "options.yaml")):
            "error: --options and --start-from say what a sweep learns from: give them with --sweep or --decision-costs",
        ("mine", str(rows), "-o", str(tmp_path / "o.yaml")):  # the library's "sim=SIM or goal_states=[STATE, ...]"
            f"error: {rows}: no goal: the trace has no autocop header naming one; give --sim SIM or --goal-state V1,V2,...",
    }.items():
        result = autocop(*args)
        assert (result.returncode, result.stderr.strip(), result.stdout) == (1, line, ""), args
    assert sorted(p.name for p in tmp_path.iterdir()) == ["driving"]


def test_evaluate_names_a_missing_or_folder_config_as_run_does(tmp_path):
    g = _sample_folder(tmp_path)
    for config, line in ((tmp_path / "nofile.yaml", f"error: {tmp_path / 'nofile.yaml'}: no such file"),
                         (g, f"error: {g}: expected a file, got a folder")):
        for command in ("run", "evaluate"):
            result = autocop(command, "--adaptations", str(g), "--decisions", "5", "--config", str(config))
            assert (result.returncode, result.stderr.strip()) == (1, line), command


def test_a_folder_given_for_an_input_file_is_named_as_such(tmp_path):
    """--hyperparams printed Python's '[Errno 21] Is a directory', report's --trace 'no such file'."""
    g = _sample_folder(tmp_path)
    evaluated = autocop("evaluate", "--adaptations", str(g), "--seeds", "2", "--decisions", "20", "--quiet",
                        "--json", str(tmp_path / "evaluation.json"))
    assert evaluated.returncode == 0, evaluated.stderr
    for args, line in {
        ("record", "--sim", "driving", "--ticks", "5", "-o", str(tmp_path / "t.jsonl"), "--hyperparams", str(g)):
            f"error: {g}: expected a file, got a folder",
        ("learn", str(g / "options.yaml"), "-o", str(tmp_path / "a.yaml"), "--hyperparams", str(g)):
            f"error: {g}: expected a file, got a folder",
        ("report", str(tmp_path / "evaluation.json"), "--trace", str(g)): f"error: {g}: expected a file, got a folder (--trace)",
    }.items():
        result = autocop(*args)
        assert (result.returncode, result.stderr.strip()) == (1, line), args
    assert sorted(p.name for p in tmp_path.iterdir()) == ["driving", "evaluation.json"]


def test_a_file_given_where_a_folder_is_written_is_one_error_line(tmp_path):
    """online and demo said 'FILE/manifest.json: cannot be written (Not a directory)' and
    'FILE/driving: Not a directory'."""
    g = _sample_folder(tmp_path)
    taken = tmp_path / "taken.txt"
    taken.write_text("mine\n")
    for args in (("online", "--sim", "driving", "--ticks", "10", "-o", str(taken)),
                 ("demo", "--sim", "driving", "-o", str(taken)),
                 ("generate", str(g / "adaptations.yaml"), "--lang", "py", "-o", str(taken))):
        result = autocop(*args)
        assert (result.returncode, result.stderr.strip()) == (1, f"error: {taken}: exists and is not a folder; give -o/--out a folder"), args
    assert taken.read_text() == "mine\n" and sorted(p.name for p in tmp_path.iterdir()) == ["driving", "taken.txt"]


def test_an_output_that_cannot_be_written_is_refused_before_the_work(tmp_path):
    """An unwritable --json was found after the whole evaluation (or, for mine, after -o was
    written), and the error named the lock file ('/proc/.e.json.lock: ...')."""
    g = _sample_folder(tmp_path)
    assert autocop("record", "--sim", "driving", "--ticks", "50", "-o", str(tmp_path / "t.jsonl")).returncode == 0
    nowhere = "/proc/autocop-no-such-folder"  # no process may create anything in /proc
    for args, flag_path in {
        ("evaluate", "--adaptations", str(g), "--seeds", "2", "--decisions", "5", "--json", f"{nowhere}/e.json"): f"{nowhere}/e.json",
        ("mine", str(tmp_path / "t.jsonl"), "-o", str(tmp_path / "o.yaml"), "--json", f"{nowhere}/m.json"): f"{nowhere}/m.json",
        ("record", "--sim", "driving", "--ticks", "5", "-o", f"{nowhere}/t.jsonl"): f"{nowhere}/t.jsonl",
        ("online", "--sim", "driving", "--ticks", "5", "-o", f"{nowhere}/on"): f"{nowhere}/on",
    }.items():
        result = autocop(*args)
        assert result.returncode == 1 and result.stdout == "", args
        assert result.stderr.startswith(f"error: {flag_path}: cannot be written (") and len(result.stderr.splitlines()) == 1, result.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["driving", "t.jsonl"]


def test_nan_passes_no_range_check(tmp_path):
    """click's range lets NaN through (every comparison is false) and infinity past a lower
    bound: evaluate printed 'decision cost nan' and n/a, run and online ran with a timeout and
    checkpoint interval of NaN; then the library refused them, exit 1, where a value out of a
    flag's range is a usage error, exit 2 (`mine --gamma 1.5`). Now NaN and infinity are too."""
    g = _sample_folder(tmp_path)
    for args in (
        ("evaluate", "--adaptations", str(g), "--seeds", "2", "--decisions", "5", "--decision-cost", "nan"),
        ("run", "--adaptations", str(g), "--decisions", "5", "--import-timeout", "nan"),
        ("online", "--sim", "driving", "--ticks", "5", "-o", str(tmp_path / "on"), "--checkpoint-seconds", "nan"),
        ("online", "--sim", "driving", "--ticks", "5", "-o", str(tmp_path / "on"), "--epsilon", "nan"),
        ("mine", str(Path(__file__).resolve().parent.parent / "traces" / "driving.jsonl"), "-o", str(tmp_path / "o.yaml"),
         "--gamma", "nan"),
        ("learn", str(g / "options.yaml"), "-o", str(tmp_path / "a.yaml"), "--tolerance", "nan"),
        ("learn", str(g / "options.yaml"), "-o", str(tmp_path / "a.yaml"), "--decision-cost", "inf"),
    ):
        result = autocop(*args)
        assert (result.returncode, result.stdout) == (2, ""), args
        assert result.stderr.strip().splitlines()[-1] == (f"Error: Invalid value for '{args[-2]}': {float(args[-1])} is "
                                                          "not a finite number."), args
    assert sorted(p.name for p in tmp_path.iterdir()) == ["driving"]


def test_a_learning_parameter_out_of_its_interval_is_a_usage_error(tmp_path):
    """``--alpha 0`` passed the flag's closed range and the library refused it (exit 1); NaN
    passed every range. Each is a usage error, exit 2, naming the flag and its interval."""
    g = _sample_folder(tmp_path)
    for flag, value, interval in (("--alpha", "0", "0<x<=1"), ("--alpha", "nan", "0<x<=1"), ("--gamma", "nan", "0<=x<=1"),
                                  ("--epsilon", "1.5", "0<=x<=1"), ("--epsilon-exploit", "-0.1", "0<=x<=1")):
        result = autocop("learn", str(g / "options.yaml"), flag, value, "-o", str(tmp_path / "a.yaml"))
        assert result.returncode == 2, flag
        assert result.stderr.strip().splitlines()[-1] == f"Error: Invalid value for '{flag}': {float(value)} is not in the range {interval}.", flag
    assert sorted(p.name for p in tmp_path.iterdir()) == ["driving"]
    learned = autocop("learn", str(g / "options.yaml"), "--alpha", "1", "--gamma", "0", "-o", str(tmp_path / "a.yaml"))
    assert learned.returncode == 0, learned.stderr


def test_a_folder_without_adaptations_says_the_atomic_policy_runs_alone_and_whose(tmp_path):
    """A mistyped --adaptations (an empty folder beside some other qtable.json) ran the atomic
    policy of the Q-table above it without a word."""
    import json
    import shutil

    g = _sample_folder(tmp_path)
    empty = tmp_path / "driving" / "empty"
    empty.mkdir()
    ran = autocop("run", "--adaptations", str(empty), "--decisions", "5")
    assert ran.returncode == 0, ran.stderr
    assert ran.stderr.splitlines() == [f"warning: {empty}: no adaptation loaded: the atomic policy of {g / 'qtable.json'} runs alone"]
    assert "0 adaptations executed" in ran.stdout
    evaluated = autocop("evaluate", "--adaptations", str(empty), "--decisions", "5", "--seeds", "2", "--json", "-")
    assert evaluated.returncode == 0, evaluated.stderr
    assert json.loads(evaluated.stdout)["notes"][0] == f"{empty} holds no adaptation: both arms ran the atomic policy of {g / 'qtable.json'}"
    shutil.rmtree(empty)
    with_modules = autocop("run", "--adaptations", str(g), "--decisions", "5")
    assert with_modules.returncode == 0 and "no adaptation loaded" not in with_modules.stderr


def test_a_ctrl_c_during_the_numpy_import_arrives_after_it():
    """numpy is imported inside a command's loop (once the numbers computed in Python run out),
    and CPython can lose a KeyboardInterrupt raised inside an import: about one Ctrl-C in 40
    pressed as `record` started was lost (the recording went on) or killed the process at exit.
    The import holds SIGINT back; the Ctrl-C arrives in autocop's code once numpy is in."""
    child = """
import os, signal, sys
class Interrupting:  # a Ctrl-C in the middle of numpy.random's import
    def find_spec(self, name, path=None, target=None):
        if name == "numpy.random._generator":
            os.kill(os.getpid(), signal.SIGINT)
        return None
sys.meta_path.insert(0, Interrupting())
from autocop_cli.sims import pcg64
try:
    pcg64._numpy_pcg64(1, 1)  # where a stream hands over to numpy
except KeyboardInterrupt:
    print("interrupted after the import:", "numpy.random._generator" in sys.modules)
"""
    done = subprocess.run([sys.executable, "-c", child], capture_output=True, text=True, timeout=120)
    assert (done.returncode, done.stdout) == (0, "interrupted after the import: True\n"), done.stderr


def test_a_ctrl_c_while_the_command_starts_says_interrupted():
    """A Ctrl-C in the first tenth of a second of any command (typer and autocop's CLI being
    imported) was a KeyboardInterrupt traceback. The entry point holds SIGINT back until
    the command's handler is in place: it says interrupted, status 130."""
    child = """
import os, signal, sys
class Interrupting:  # a Ctrl-C in the middle of the CLI's imports
    def find_spec(self, name, path=None, target=None):
        if name == "typer":
            os.kill(os.getpid(), signal.SIGINT)
        return None
sys.meta_path.insert(0, Interrupting())
sys.argv = ["autocop", "mine", "--help"]
from autocop_cli.__main__ import main
main()
"""
    done = subprocess.run([sys.executable, "-c", child], capture_output=True, text=True, timeout=120)
    assert (done.returncode, done.stdout, done.stderr) == (130, "", "interrupted\n")


@pytest.mark.parametrize("interrupted", [False, True])
def test_a_ctrl_c_still_ends_the_wait_for_a_thread_left_running(interrupted):
    """Ctrl-C is held back once the command is done, but not while Python waits at exit for a
    thread something left running (a user's simulator may): that wait must stay stoppable, and
    end with status 130 and no traceback. After a Ctrl-C that ended the command itself (which
    ignores a second one while the command ends) the wait could not be stopped at all: this test
    failed whenever its first Ctrl-C came while `--version` was still ending."""
    import signal

    child = f"""
import sys, threading
threading.Thread(target=threading.Event().wait, args=(120,)).start()
sys.argv = ["autocop", "--version"]
from autocop_cli import cli
if {interrupted}:  # the command ends by a Ctrl-C: 'interrupted'
    def stopped():
        print("started", flush=True)
        raise KeyboardInterrupt
    cli._app_for = lambda args: stopped
from autocop_cli.__main__ import main
main()
"""
    process = subprocess.Popen([sys.executable, "-c", child], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                               preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    assert process.stdout.readline() == ("started\n" if interrupted else "autocop 0.1.0\n")  # Python waits
    for _ in range(60):  # Ctrl-C pressed again and again (one may come while the command still ends)
        process.send_signal(signal.SIGINT)
        try:
            _, err = process.communicate(timeout=1)
            break
        except subprocess.TimeoutExpired:
            continue
    else:
        process.kill()
        raise AssertionError("Ctrl-C did not end the wait for the thread")
    assert process.returncode == 130 and "Traceback" not in err and "KeyboardInterrupt" not in err, err
    assert err in ("", "interrupted\n"), err


def test_a_ctrl_c_inside_a_class_definition_says_interrupted(tmp_path):
    """A Ctrl-C while the driving simulator's module was imported, in a descriptor's
    __set_name__, reached autocop as CPython's RuntimeError("Error calling __set_name__ ...")
    and was reported as an internal error, status 1."""
    child = """
import os, signal, sys
import dataclasses
set_name = dataclasses.Field.__set_name__
def interrupted(field, owner, name):
    if name == "speed_limit":
        os.kill(os.getpid(), signal.SIGINT)
    return set_name(field, owner, name)
dataclasses.Field.__set_name__ = interrupted
sys.argv = ["autocop", "record", "--sim", "driving", "--ticks", "10", "-o", "t.jsonl"]
from autocop_cli.__main__ import main
main()
"""
    done = subprocess.run([sys.executable, "-c", child], capture_output=True, text=True, timeout=120, cwd=tmp_path)
    assert (done.returncode, done.stdout, done.stderr) == (130, "", "interrupted\n")
    assert list(tmp_path.iterdir()) == []


def test_a_ctrl_c_once_the_command_is_done_leaves_its_status():
    """Pressed as Python shut down, after the command had written its files and said so, a
    Ctrl-C killed the process with SIGINT (status 130, as if interrupted) or was reported as an
    ignored KeyboardInterrupt, by chance. Once the command is done, it is held back."""
    child = """
import atexit, os, signal, sys, time
def ctrl_c_at_exit():
    os.kill(os.getpid(), signal.SIGINT)
    time.sleep(0.05)
atexit.register(ctrl_c_at_exit)
sys.argv = ["autocop", "--version"]
from autocop_cli.__main__ import main
main()
"""
    done = subprocess.run([sys.executable, "-c", child], capture_output=True, text=True, timeout=120)
    assert (done.returncode, done.stdout, done.stderr) == (0, "autocop 0.1.0\n", "")


def test_an_error_naming_long_paths_keeps_its_end(tmp_path, capsys):
    """An error line was cut at 300 characters: with a deep folder, what to do (the end of the
    line) was lost. autocop's own errors are cut in the middle only past 1000 characters."""
    from test_user_environment import autocop

    deep = tmp_path.joinpath(*["d" * 120] * 4, "missing")
    status, err = autocop(capsys, "run", "--adaptations", str(deep), "--decisions", "1")
    assert (status, err) == (1, f"error: {deep}: no such folder of generated adaptations\n")
    deeper = tmp_path.joinpath(*["d" * 200] * 6, "missing")
    status, err = autocop(capsys, "run", "--adaptations", str(deeper), "--decisions", "1")
    assert status == 1 and len(err) == len("error: ") + 1000 + 1
    assert err.startswith(f"error: {tmp_path}") and " ... " in err
    assert err.endswith("/missing: no such folder of generated adaptations\n")


def test_ctrl_c_says_interrupted_exits_130_and_writes_nothing(tmp_path):
    """typer turned Ctrl-C into a silent exit 130, so a command stopped by the user said nothing
    (the handler that prints "interrupted" never ran)."""
    import signal
    import time

    out = tmp_path / "t.jsonl"
    command = [sys.executable, "-m", "autocop_cli", "record", "--sim", "driving", "--ticks", "100000000", "-o", str(out)]
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                               preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    while not any(p.name.startswith(".t.jsonl") for p in tmp_path.iterdir()):  # recording: its temporary file is there
        assert process.poll() is None, process.communicate()
        time.sleep(0.01)
    process.send_signal(signal.SIGINT)
    _, err = process.communicate(timeout=60)
    assert (process.returncode, err) == (130, "interrupted\n")
    assert list(tmp_path.iterdir()) == []  # neither the trace nor its temporary file
