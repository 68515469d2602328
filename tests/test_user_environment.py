"""A user's own environment class through the whole pipeline, as docs/gymnasium.md ("Your own
environment") and docs/library.md tell a user to write one: the user's module sits in the folder
the commands run in, and every command that reads a file naming the class takes --sim."""

from __future__ import annotations

import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy
import pytest

from autocop_cli import sims
from autocop_cli.cli import main

# A thermostat: keep a room at 21 degrees with the window shut; an episode ends there. The class
# the docs show a user (docs/gymnasium.md, "Your own environment").
ROOT = Path(__file__).resolve().parent.parent
EXAMPLE = ROOT / "docs" / "examples" / "thermo.py"
THERMOSTAT = EXAMPLE.read_text()
SPEC = "thermo:Thermostat"


@pytest.fixture()
def user_folder(tmp_path, monkeypatch):
    """The user's folder, holding thermo.py; the commands run there."""
    (tmp_path / "thermo.py").write_text(THERMOSTAT)
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "path", list(sys.path))  # --sim adds the current folder to it
    yield tmp_path
    sims.IMPORTED.pop(SPEC, None)
    sys.modules.pop("thermo", None)


def autocop(capsys, *args: str, stream: str = "err") -> tuple[int, str]:
    """The CLI's main() in this process: exit status and stderr (``stream="out"``: stdout)."""
    argv, sys.argv = sys.argv, ["autocop", *args]
    try:
        main()
        status = 0
    except SystemExit as stop:
        status = stop.code if isinstance(stop.code, int) else 1
    finally:
        sys.argv = argv
    return status, getattr(capsys.readouterr(), stream)


def test_the_docs_commands_run_on_the_docs_example_class(user_folder, capsys):
    """The commands docs/gymnasium.md gives for a class of your own, as they stand there, in a
    folder holding the example it points at: each one succeeds, and the evaluation it ends with
    meets its targets."""
    import shlex

    page = (EXAMPLE.parent.parent / "gymnasium.md").read_text()
    section = page[page.index("## Your own environment"):]
    block = section[section.index("```bash\n") + len("```bash\n"):]
    commands = [shlex.split(line) for line in block[:block.index("```")].splitlines() if line.strip()]
    assert [c[:2] for c in commands] == [["autocop", name] for name in
                                         ("record", "mine", "learn", "generate", "evaluate", "report")]
    for command in commands:
        status, err = autocop(capsys, *command[1:], "--quiet")
        assert (status, err) == (0, ""), command
    evaluation = json.loads((user_folder / "evaluation.json").read_text())
    assert evaluation["targets"] and all(target["met"] for target in evaluation["targets"])
    assert (user_folder / "report" / "report.html").exists()


def test_the_docs_python_program_runs_the_generated_modules_on_its_own_agent(user_folder, capsys, monkeypatch):
    """docs/commands/generate.md's program, as it stands there: its own agent (not autocop's),
    the modules of the docs' example class, run_adaptation at its decision points."""
    record_mine_learn(capsys)
    assert autocop(capsys, "generate", "adaptations.yaml", "--lang", "py", "--sim", SPEC, "--quiet") == (0, "")
    page = (EXAMPLE.parent.parent / "commands" / "generate.md").read_text()
    section = page[page.index("**In your own Python program.**"):]
    program = section[section.index("```python\n") + len("```python\n"):]
    program = program[:program.index("```")]
    monkeypatch.setattr(sys, "path", [str(user_folder), *sys.path])  # (syspath_prepend leaks into later tests)
    namespace: dict = {}
    exec(compile(program, "generate.md", "exec"), namespace)
    assert namespace["executed"] > 0
    assert capsys.readouterr().out == ""  # on_problem=print: no module refused
    room = namespace["room"]
    assert "option" not in vars(room) and not hasattr(room, "option")  # close() withdrew them all


def test_the_docs_node_program_runs_the_generated_modules_on_its_own_agent(user_folder, capsys):
    """docs/commands/generate.md's Node program, as it stands there: its own agent (a room of
    its own), the JavaScript modules of the docs' example class, a context activated around each
    option() call; the runtime installed in the folder as the page says (a link stands for
    npm install --install-links)."""
    node = shutil.which("node")
    assert node is not None, "Node.js is needed for the JavaScript tests (see the README's Quick start)"
    record_mine_learn(capsys)
    assert autocop(capsys, "generate", "adaptations.yaml", "--lang", "js", "--sim", SPEC, "--quiet") == (0, "")
    page = (EXAMPLE.parent.parent / "commands" / "generate.md").read_text()
    section = page[page.index("**In your own Node program.**"):]
    program = section[section.index("```js\n") + len("```js\n"):]
    (user_folder / "main.js").write_text(program[:program.index("```")])
    (user_folder / "node_modules").mkdir()
    (user_folder / "node_modules" / "context-traits").symlink_to(ROOT / "js")
    ran = subprocess.run([node, "main.js"], cwd=user_folder, capture_output=True, text=True,
                         env={**os.environ, "NODE_PATH": ""})
    assert (ran.returncode, ran.stderr) == (0, "")
    printed = re.fullmatch(r"(\d+) adaptations executed, (\d+) interrupted\n", ran.stdout)
    assert printed is not None, ran.stdout
    shown = re.search(r"`(\d+) adaptations executed, (\d+)\s+interrupted`", section)
    assert printed.groups() == shown.groups()  # the figures the page quotes
    assert int(printed[1]) > int(printed[2]) > 0


def test_the_autocop_script_imports_a_class_from_the_current_folder(user_folder, tmp_path_factory):
    """`autocop record --sim thermo:Thermostat` in the folder of thermo.py: the installed script
    has its own folder first on sys.path, not the current one (a script elsewhere stands for it)."""
    script = tmp_path_factory.mktemp("bin") / "autocop"
    script.write_text("import sys\nfrom autocop_cli.__main__ import main\nsys.exit(main())\n")
    env = {k: v for k, v in __import__("os").environ.items() if k != "PYTHONPATH"}
    result = subprocess.run(
        [sys.executable, str(script), "record", "--sim", SPEC, "--episodes", "20", "-o", "t.jsonl", "--quiet"],
        cwd=user_folder, capture_output=True, text=True, env=env,
    )
    assert result.returncode == 0, result.stderr
    assert json.loads((user_folder / "t.jsonl").read_text().splitlines()[0])["sim"] == SPEC


def test_a_missing_module_names_where_it_was_looked_for(user_folder, capsys):
    status, err = autocop(capsys, "record", "--sim", "thermo_missing:Thermostat", "-o", "t.jsonl")
    assert status == 1 and err.count("\n") == 1
    assert err.startswith("error: simulator 'thermo_missing:Thermostat': cannot import module 'thermo_missing' "
                          "from the current folder or the import path")
    assert not (user_folder / "t.jsonl").exists()


def test_a_folder_that_shadows_the_module_is_named_with_the_way_out(tmp_path, monkeypatch, capsys):
    """Run beside a folder named like the module (``lift/`` holding ``lift.py``), Python imports
    the folder as a namespace package, and the error said the module "has no class"."""
    (tmp_path / "lift").mkdir()
    (tmp_path / "lift" / "lift.py").write_text(THERMOSTAT.replace("class Thermostat", "class Lift").replace(SPEC, "lift.lift:Lift"))
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "path", list(sys.path))
    try:
        status, err = autocop(capsys, "record", "--sim", "lift:Lift", "--episodes", "2", "-o", "t.jsonl")
        assert status == 1
        assert err == (f"error: simulator 'lift:Lift': 'lift' is the folder {tmp_path / 'lift'} (imported as a namespace "
                       "package), not a module: run in the folder that holds lift.py, or name the module by its dotted "
                       "path (--sim lift.lift:Lift for lift/lift.py)\n")
        status, err = autocop(capsys, "record", "--sim", "lift.lift:Lift", "--episodes", "2", "-o", "t.jsonl", "--quiet")
        assert (status, err) == (0, "")
    finally:
        sims.IMPORTED.pop("lift.lift:Lift", None)
        for name in ("lift", "lift.lift"):
            sys.modules.pop(name, None)


def record_mine_learn(capsys) -> None:
    for args in (
        ["record", "--sim", SPEC, "--episodes", "300", "--seed", "0", "-o", "t.jsonl", "--qtable-out", "tq.json"],
        ["mine", "t.jsonl", "--sim", SPEC, "-o", "options.yaml"],
        ["learn", "options.yaml", "--sim", SPEC, "--episodes", "200", "--seed", "0", "--start-from", "tq.json",
         "--gate-rollouts", "4", "-o", "adaptations.yaml"],
    ):
        status, err = autocop(capsys, *args, "--quiet")
        assert status == 0, (args, err)


def test_mine_takes_your_class_as_the_trace_recorded_it_configured(user_folder, capsys):
    """`record --config` a parameter of your own class, then `mine --sim` it (named to be
    imported): the goal and the simulator learn rebuilds are the recorded ones, not the class's
    defaults (a room kept at 23 degrees, not 21)."""
    (user_folder / "warm.yaml").write_text("target: 23\n")
    for args in (["record", "--sim", SPEC, "--config", "warm.yaml", "--episodes", "60", "-o", "t.jsonl"],
                 ["mine", "t.jsonl", "--sim", SPEC, "-o", "options.yaml"]):
        status, err = autocop(capsys, *args, "--quiet")
        assert status == 0, (args, err)
    options = json.loads((user_folder / "options.yaml").read_text())
    assert options["sim"] == {"sim": SPEC, "params": {"target": 23}}
    assert options["goal_states"] == [[23, False]]
    assert [23, False] not in [entry["state"] for entry in options["states"]]  # no option starts at the goal


def test_generate_and_report_take_the_class_from_the_command_line(user_folder, capsys):
    """A file naming a class is refused unless --sim names it: generate and report too."""
    record_mine_learn(capsys)
    sims.IMPORTED.pop(SPEC)  # a new command: nothing registered yet
    status, err = autocop(capsys, "generate", "adaptations.yaml", "--lang", "py")
    assert status == 1 and "field 'sim.sim': expected a registered simulator" in err
    assert f"(if {SPEC} is your class, in thermo.py here, give --sim {SPEC};" in err  # the flag to give
    for lang in ("py", "js"):
        status, err = autocop(capsys, "generate", "adaptations.yaml", "--lang", lang, "--sim", SPEC)
        assert status == 0, err
    adaptations = json.loads((user_folder / "adaptations.yaml").read_text())["adaptations"]
    assert adaptations, "the thermostat should get adaptations"
    module = (user_folder / "py" / f"{adaptations[0]['context'].lower()}.py").read_text()
    assert f'# simulator: "{SPEC}"' in module
    assert (user_folder / "js" / "index.js").exists()

    status, err = autocop(capsys, "evaluate", "--sim", SPEC, "--adaptations", ".", "--seeds", "2",
                          "--episodes", "20", "--json", "evaluation.json", "--quiet")
    assert status == 0, err
    sims.IMPORTED.pop(SPEC)
    status, err = autocop(capsys, "report", "evaluation.json", "--quiet")  # adaptations.yaml beside it
    assert status == 1 and "adaptations.yaml" in err and "registered simulator" in err
    status, err = autocop(capsys, "report", "evaluation.json", "--sim", SPEC, "--quiet")
    assert status == 0, err
    figures = json.loads((user_folder / "report" / "report.json").read_text())["figures"]
    assert "adaptations" in figures


def test_no_untrained_note_on_an_episodic_task_that_ends_at_its_goal(user_folder, capsys):
    """Every decision of an episode that ends at its goal state is taken away from the goal: that
    says nothing about the Q-table, so the note of a continuing task does not apply."""
    record_mine_learn(capsys)
    status, err = autocop(capsys, "generate", "adaptations.yaml", "--lang", "py", "--sim", SPEC, "--quiet")
    assert status == 0, err
    status, err = autocop(capsys, "evaluate", "--sim", SPEC, "--adaptations", ".", "--seeds", "2",
                          "--episodes", "20", "--json", "evaluation.json", "--quiet")
    assert status == 0, err
    evaluation = json.loads((user_folder / "evaluation.json").read_text())
    atomic = evaluation["arms"]["atomic"]
    assert atomic["interventions"]["mean"] > 0.9 * atomic["decisions"]["mean"]  # away from the goal
    assert not any("untrained" in note for note in evaluation["notes"]), evaluation["notes"]


# Slips a user makes in their own class: each is one line naming the class and what was expected.
SLIPS = '''
class Corridor:
    actions = ["left", "right"]

    def __init__(self):
        self.x = 0

    def reset(self, seed=None, state=None):
        self.x = 0
        return (self.x,), {}

    def step(self, action):
        self.x += 1 if action in (1, "right") else -1
        return (self.x,), -1.0, self.x >= 3, False, {}


class ListState(Corridor):
    def reset(self, seed=None, state=None):
        return [super().reset()[0][0]], {}


class StateOnly(Corridor):
    def reset(self, seed=None, state=None):
        return super().reset()[0]


class GymnasiumReset(Corridor):  # Gymnasium's reset(seed=None, options=None): it takes no state to start in
    def reset(self, seed=None, options=None):
        return super().reset(seed)


class Unseeded(Corridor):  # a reset that takes no seed: none makes its ticks the same again
    def reset(self):
        return super().reset()


class OldGym(Corridor):  # gym's step: (obs, reward, done, info)
    def step(self, action):
        state, reward, terminated, _, info = super().step(action)
        return state, reward, terminated, info


class NoReward(Corridor):
    def step(self, action):
        state, _, terminated, truncated, info = super().step(action)
        return state, None, terminated, truncated, info


class NumpyReward(Corridor):  # NumPy environments often return NumPy scalars
    def step(self, action):
        import numpy

        state, reward, terminated, truncated, info = super().step(action)
        return state, numpy.float32(reward), terminated, truncated, info


class NumpyState(Corridor):
    def reset(self, seed=None, state=None):
        import numpy

        return (numpy.int64(super().reset()[0][0]),), {}


class Float64Reward(Corridor):  # NumPy's float64 is a float: accepted, and its repr is np.float64(-1.0)
    def reset(self, seed=None, state=None):
        self.x = 0 if state is None else state[0]
        return (self.x,), {}

    def step(self, action):
        import numpy

        state, reward, terminated, truncated, info = super().step(action)
        return state, numpy.float64(reward if not terminated else 10.0), terminated, truncated, info


class NaNMetric(Corridor):  # a metric not known yet: JSON has no NaN (record --json wrote "ratio":NaN)
    @property
    def metrics(self):
        return {"ratio": float("nan")}


class NumpyMetrics(Corridor):  # NumPy scalars are numbers: record --json failed on them, an internal error
    @property
    def metrics(self):
        import numpy

        return {"energy": numpy.float32(0.5), "moves": numpy.int64(self.x)}


class NumberedActions(Corridor):
    actions = [0, 1]


class SameNameTwice(Corridor):
    actions = ["left", "left"]


class LateNaN(Corridor):  # a bad value long after the first step (which autocop checks)
    def reset(self, seed=None, state=None):
        self.t = 0
        return super().reset(seed, state)

    def step(self, action):
        self.t += 1
        state, reward, terminated, truncated, info = super().step(action)
        return state, float("nan") if self.t == 3 else reward, terminated, truncated, info


class NumberEvent(Corridor):  # info["goal_event"] must be a name: readers refuse anything else
    def step(self, action):
        state, reward, terminated, truncated, info = super().step(action)
        return state, reward, terminated, truncated, {"goal_event": 7} if terminated else info


class DescribedByName(Corridor):
    def describe(self):
        return "corridor"


class DescribesASet(Corridor):  # every file's header holds the params: a set is no JSON
    def describe(self):
        return {"sim": "slips:DescribesASet", "params": {"doors": {1, 2}}}


class DescribesNaN(Corridor):  # ... and NaN is not JSON either (a header of "NaN" mine refused)
    def describe(self):
        return {"sim": "slips:DescribesNaN", "params": {"rate": float("nan")}}


class DescribesWhatItIsNotMadeWith(Corridor):  # mine made the class with them, and refused the trace
    def describe(self):
        return {"sim": "slips:DescribesWhatItIsNotMadeWith", "params": {"length": 3}}


class DescribesAMissingParam(Corridor):  # its one parameter left out
    def __init__(self, length):
        super().__init__()

    def describe(self):
        return {"sim": "slips:DescribesAMissingParam", "params": {}}


class GoalStatesFlat(Corridor):
    def goal_states(self):
        return [3]


class ListedGoal(Corridor):  # goal states, and no is_goal of its own
    def goal_states(self):
        return [(3,)]


class MetricsMethod(Corridor):  # metrics as a method, not a property
    def metrics(self):
        return {"steps": 5}


class MetricsList(Corridor):
    metrics = [("steps", 5)]


class GoalStatesList(Corridor):  # an attribute, not a method
    goal_states = [(3,)]


class IsGoalTrue(Corridor):
    is_goal = True


class GlobalRandom(Corridor):  # the random module's stream: no seed restarts it
    def step(self, action):
        import random

        state, reward, terminated, truncated, info = super().step(random.choice(self.actions))
        return state, reward, terminated, truncated, info


class SensorFails(Corridor):
    def step(self, action):
        raise ValueError("sensor offline")


class LateListValue(Corridor):  # past the first step: a state whose value is a list
    def step(self, action):
        state, reward, terminated, truncated, info = super().step(action)
        return (state if self.x < 2 else ([self.x],)), reward, terminated, truncated, info


BAD_REWARD, BAD_FROM = None, 0  # a test sets them: LateReward's reward from its BAD_FROM-th step on


class LateReward(Corridor):  # past the first step: a reward that is not a finite number
    steps = 0

    def step(self, action):
        state, reward, terminated, truncated, info = super().step(action)
        self.steps += 1
        late = BAD_REWARD is not None and self.steps >= BAD_FROM
        return state, BAD_REWARD if late else reward, terminated, truncated, info


class SharedInfo(Corridor):  # one info mapping, handed back changed at every step
    def __init__(self):
        super().__init__()
        self.info = {"goal_event": None}

    def step(self, action):
        state, reward, terminated, truncated, _ = super().step(action)
        self.info["goal_event"] = "arrived" if terminated else None
        return state, reward, terminated, truncated, self.info


class WideState(Corridor):  # 81 values a state: no context name can be that long
    def reset(self, seed=None, state=None):
        return (super().reset()[0][0], *range(100, 180)), {}

    def step(self, action):
        state, reward, terminated, truncated, info = super().step(action)
        return (state[0], *range(100, 180)), reward, terminated, truncated, info


class GrowingState(Corridor):  # past a step, a state of two values (a sensor added)
    def step(self, action):
        state, reward, terminated, truncated, info = super().step(action)
        return (state if self.x < 2 else (self.x, 0)), reward, terminated, truncated, info


class TurningState(Corridor):  # past a step, a string where an integer was
    def step(self, action):
        state, reward, terminated, truncated, info = super().step(action)
        return (state if self.x < 2 else ("far",)), reward, terminated, truncated, info


class FlaggedTurningState(Corridor):  # TurningState with a flag: a boolean in every state
    def reset(self, seed=None, state=None):
        return (super().reset(seed, state)[0][0], True), {}

    def step(self, action):
        state, reward, terminated, truncated, info = super().step(action)
        return ((state[0] if self.x < 2 else "far"), True), reward, terminated, truncated, info


class LabelledCorridor(Corridor):  # one state's label names no context (a space): (2, "bad label")
    def reset(self, seed=None, state=None):
        self.x = 0 if state is None else state[0]
        return self.labelled(), {}

    def labelled(self):
        return (self.x, "bad label" if self.x == 2 else "ok")

    def step(self, action):
        _, reward, terminated, truncated, info = super().step(action)
        return self.labelled(), reward, terminated, truncated, info


class DashedCorridor(Corridor):  # an action no generated code can call (Corridor steps by index)
    actions = ["left", "go-right"]


class CasedCorridor(Corridor):  # ("mid",) and ("Mid",): contexts whose names differ only in case
    LABELS = ("start", "mid", "Mid", "near", "end")

    def reset(self, seed=None, state=None):
        self.x = 0 if state is None else self.LABELS.index(state[0])
        return (self.LABELS[self.x],), {}

    def step(self, action):
        self.x = max(0, self.x + (1 if action in (1, "right") else -1))
        return (self.LABELS[self.x],), -1.0, self.x >= 4, False, {}


FAIL_AT = None  # a test sets it: FailsLate's step raises at its FAIL_AT-th call
IN_OPTION = []  # the calls of FailsLate's step made by a generated option()


def called_by_an_option():
    import sys

    frame = sys._getframe(2)
    while frame is not None and frame.f_code.co_name != "option":
        frame = frame.f_back
    return frame is not None


class FailsLate(Corridor):
    steps = 0

    def step(self, action):
        self.steps += 1
        if called_by_an_option():
            IN_OPTION.append(self.steps)
        if self.steps == FAIL_AT:
            raise ValueError("sensor offline")
        return super().step(action)


class HoldsALock(Corridor):  # what pickle refuses, and the online loop's checkpoints pickle the environment
    def __init__(self):
        import threading

        super().__init__()
        self.lock = threading.Lock()


class CompleteListState(Corridor):  # every optional method: checked all the same
    spec = "slips:CompleteListState"
    episodic = True
    metrics = {}

    def reset(self, seed=None, state=None):
        return [0], {}

    def step(self, action):
        return [1], -1.0, True, False, {}

    def is_goal(self, state):
        return False

    def goal_event(self, state, action, next_state):
        return None

    def goal_states(self):
        return []

    def describe(self):
        return {"sim": "slips:CompleteListState", "params": {}}
'''


def on_slips(tmp_path, monkeypatch, capsys, cls: str, command: str, *args: str) -> tuple[int, str]:
    """``autocop COMMAND --sim slips:CLS ARGS`` in ``tmp_path``, beside the module of SLIPS; the
    class and module are forgotten afterwards (each test imports its own)."""
    (tmp_path / "slips.py").write_text(textwrap.dedent(SLIPS))
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "path", list(sys.path))
    try:
        return autocop(capsys, command, "--sim", f"slips:{cls}", *args)
    finally:
        sims.IMPORTED.pop(f"slips:{cls}", None)
        sys.modules.pop("slips", None)


@pytest.mark.parametrize("cls, expected", [
    ("ListState", "expected reset() to return a state that is a non-empty tuple of Python ints, booleans or strings, got [0]"),
    ("StateOnly", "expected reset() to return (state, info), got (0,)"),
    ("Unseeded", "expected reset(seed=None, state=None) to take a seed (the same seed gives the same ticks), got reset()"),
    ("OldGym", "expected step() to return (state, reward, terminated, truncated, info), got ((-1,), -1.0, False, {})"),
    ("NoReward", "expected step() to return a reward that is a Python int or float, got None"),
    ("NumpyReward", "expected step() to return a reward that is a Python int or float (a NumPy scalar is not one: "
                    f"return float(reward)), got {numpy.float32(-1.0)!r}"),  # (NumPy 1 writes -1.0)
    ("NumpyState", "expected reset() to return a state that is a non-empty tuple of Python ints, booleans or strings "
                   f"(NumPy scalars are not: convert each with int(), bool() or str()), got ({numpy.int64(0)!r},)"),
    ("NumberedActions", "expected actions to be a non-empty list of names (strings), got [0, 1]"),
    ("SameNameTwice", "expected actions to be distinct names, got ['left', 'left']"),
    ("DescribedByName", 'expected describe() to return {"sim": its name, "params": {...}}, got \'corridor\''),
    ("DescribesASet", "expected describe() to return params that are JSON values (finite numbers, strings, "
                      "booleans, None, and lists and mappings with string keys of them), got {'doors': {1, 2}}"),
    ("DescribesNaN", "expected describe() to return params that are JSON values (finite numbers, strings, "
                     "booleans, None, and lists and mappings with string keys of them), got {'rate': nan}"),
    ("DescribesWhatItIsNotMadeWith", "expected describe() to return params its class is made with (got an unexpected "
                                     "keyword argument 'length'): every file made with it names them, and the next "
                                     "command makes the class with them, got {'length': 3}"),
    ("NaNMetric", "expected metrics to be a mapping of names to finite numbers (a property, or a method that "
                  "returns one; a value not known yet is left out, as JSON has no NaN), got {'ratio': nan}"),
    ("GoalStatesFlat", "expected goal_states() to return a state that is a non-empty tuple of Python ints, booleans "
                       "or strings, got 3"),
])
def test_a_class_that_breaks_the_protocol_is_one_error_line(tmp_path, monkeypatch, capsys, cls, expected):
    status, err = on_slips(tmp_path, monkeypatch, capsys, cls, "record", "--episodes", "5", "-o", "t.jsonl")
    assert status == 1 and err == f"error: simulator 'slips:{cls}': {expected}\n"
    assert sorted(p.name for p in tmp_path.iterdir() if p.name != "__pycache__") == ["slips.py"]


def test_a_class_whose_seed_does_not_fix_its_ticks_is_told_before_a_command_runs_it(tmp_path, monkeypatch, capsys):
    """The same seed gave another trace, other Q-values, arms that met other chance events,
    without a word: two short runs from the seed now tell it, in record, learn, evaluate and
    online, and a class seeded as the docs say is not warned."""
    status, err = on_slips(tmp_path, monkeypatch, capsys, "GlobalRandom", "record", "--episodes", "20", "-o", "t.jsonl",
                           "--max-ticks", "30", "--quiet")
    assert status == 0 and err.startswith(
        "warning: simulator 'slips:GlobalRandom': two runs from reset(seed=0) with the same actions differ at tick ")
    assert err.endswith("it draws from a random stream its seed does not restart (the random module's own?), so "
                        "the same seed will not give the same outputs again\n") and err.count("\n") == 1
    assert on_slips(tmp_path, monkeypatch, capsys, "GlobalRandom", "mine", "t.jsonl", "--quiet")[0] == 0
    status, err = on_slips(tmp_path, monkeypatch, capsys, "GlobalRandom", "learn", "options.yaml", "--episodes", "20",
                           "--quiet")
    assert status == 0 and err.startswith("warning: simulator 'slips:GlobalRandom': two runs from reset(seed=0) ")
    assert err.count("two runs from reset") == 1
    assert on_slips(tmp_path, monkeypatch, capsys, "GlobalRandom", "generate", "adaptations.yaml", "--lang", "py",
                    "--no-interrupt")[0] == 0  # (its reset ignores the state: no paths)
    status, err = on_slips(tmp_path, monkeypatch, capsys, "GlobalRandom", "evaluate", "--adaptations", ".",
                           "--seeds", "2", "--episodes", "5", "--quiet")
    assert status == 0 and err.startswith("warning: simulator 'slips:GlobalRandom': two runs from reset(seed=1) ")
    assert on_slips(tmp_path, monkeypatch, capsys, "Corridor", "record", "--episodes", "5", "-o", "t.jsonl",
                    "--quiet") == (0, "")
    status, err = on_slips(tmp_path, monkeypatch, capsys, "GlobalRandom", "online", "--ticks", "200", "-o", "online",
                           "--quiet")  # online too
    assert status == 0 and err.startswith("warning: simulator 'slips:GlobalRandom': two runs from reset(seed=0) ")


@pytest.mark.parametrize("suffix", ["jsonl", "csv"])
@pytest.mark.parametrize("cls, tick, problem", [
    ("LateNaN", 2, "trace reward nan: expected a finite number"),
    ("NumberEvent", None, "trace goal event 7: expected an event name (a non-empty string) or none"),
])
def test_a_bad_value_after_the_first_step_names_the_tick_and_the_class(tmp_path, monkeypatch, capsys, suffix, cls,
                                                                       tick, problem):
    """autocop checks a class's first step; a NaN reward at a later tick was then refused by the
    trace writer as "trace reward nan", without the class or the tick, and a goal event that is
    no name was written, for mine to refuse the trace."""
    status, err = on_slips(tmp_path, monkeypatch, capsys, cls, "record", "--episodes", "5", "-o", f"t.{suffix}")
    assert status == 1
    assert err.startswith(f"error: simulator 'slips:{cls}', tick {'' if tick is None else tick}")
    assert " (action '" in err and err.endswith(f"): {problem}\n") and err.count("\n") == 1
    assert sorted(p.name for p in tmp_path.iterdir() if p.name != "__pycache__") == ["slips.py"]


def test_online_on_your_own_class_checkpoints_and_ends_with_a_folder_run_accepts(user_folder, capsys):
    status, err = autocop(capsys, "online", "--sim", SPEC, "--ticks", "3000", "-o", "online", "--quiet")
    assert status == 0, err
    assert (user_folder / "online" / "manifest.json").exists()
    status, err = autocop(capsys, "run", "--sim", SPEC, "--adaptations", "online", "--episodes", "10", "--quiet")
    assert status == 0, err


def test_online_resume_of_your_own_class_takes_it_from_the_command_line(user_folder, capsys, monkeypatch):
    """A checkpoint holds the class's objects: a new process must import the class before it
    reads one, and only the command line may ask for that. Without --sim the user is told what
    to give; with it the run ends with the files of a run never stopped."""
    from autocop_cli.online import OnlineParams, online

    monkeypatch.setattr("autocop_cli.online.CHECKPOINT_SHARE", 1e9)  # a checkpoint every batch
    sims.import_class(SPEC)
    params = OnlineParams(batch_size=100)
    online(SPEC, 3000, out=user_folder / "whole", params=params)

    def crash(record) -> None:
        if record.batch == 5:
            raise RuntimeError("killed")

    with pytest.raises(RuntimeError):
        online(SPEC, 3000, out=user_folder / "on", params=params, on_batch=crash, checkpoint_seconds=0)
    inputs = json.loads((user_folder / "on" / "trace.jsonl").read_text().splitlines()[0])["provenance"]["inputs"]
    assert inputs == [{"file": "thermo.py", "sha256": hashlib.sha256(THERMOSTAT.encode()).hexdigest()}]
    sims.IMPORTED.pop(SPEC)  # a new process: neither the class nor its module imported
    sys.modules.pop("thermo")
    monkeypatch.setattr(sys, "path", [p for p in sys.path if p not in ("", str(user_folder))])
    status, err = autocop(capsys, "online", "--resume", "-o", "on")
    assert status == 1 and err == (f"error: on: the run is of {SPEC}, a class of your own: give --sim {SPEC} "
                                   "with --resume to import it\n")
    status, err = autocop(capsys, "online", "--resume", "-o", "on", "--sim", "warehouse")
    assert status == 1 and err == f"error: on: the run is of {SPEC}, not warehouse\n"
    # the class's code changed since the run started: resuming would go on with another system
    source = user_folder / "thermo.py"
    source.write_text(THERMOSTAT.replace("1 in 5", "1 in 4").replace("else 0.2", "else 0.25"))
    before = {p: p.read_bytes() for p in (user_folder / "on").rglob("*") if p.is_file()}
    status, err = autocop(capsys, "online", "--resume", "-o", "on", "--sim", SPEC, "--quiet")
    assert status == 1 and err == (
        f"error: {source}: not the code the run started with (its sha256 is not the one the run's provenance "
        "lists): the resumed run would go on with another system; the folder cannot be resumed\n")
    assert {p: p.read_bytes() for p in (user_folder / "on").rglob("*") if p.is_file()} == before
    source.write_text(THERMOSTAT)
    sims.IMPORTED.pop(SPEC)
    sys.modules.pop("thermo")
    status, err = autocop(capsys, "online", "--resume", "-o", "on", "--sim", SPEC, "--quiet")
    assert status == 0, err
    whole = sorted(p.relative_to(user_folder / "whole") for p in (user_folder / "whole").rglob("*") if p.is_file())
    resumed = sorted(p.relative_to(user_folder / "on") for p in (user_folder / "on").rglob("*") if p.is_file())
    assert resumed == whole
    for name in whole:
        assert (user_folder / "on" / name).read_bytes() == (user_folder / "whole" / name).read_bytes(), name


def test_a_class_that_defines_the_whole_protocol_is_checked_too(tmp_path, monkeypatch, capsys):
    """Defining every optional method does not skip the checks: the slip is one line naming the
    class, as it is for a class that leaves methods out."""
    status, err = on_slips(tmp_path, monkeypatch, capsys, "CompleteListState", "record", "--episodes", "5", "-o", "t.jsonl")
    assert status == 1 and err == ("error: simulator 'slips:CompleteListState': expected reset() to return a state that "
                                   "is a non-empty tuple of Python ints, booleans or strings, got [0]\n")
    assert not (tmp_path / "t.jsonl").exists()


def test_an_internal_error_while_a_named_class_runs_points_at_the_protocol(tmp_path, monkeypatch, capsys):
    """What the checks cannot see (a list in a state after the first step) fails inside autocop,
    and the line says which class ran and what to check."""
    status, err = on_slips(tmp_path, monkeypatch, capsys, "LateListValue", "record", "--episodes", "5", "-o", "t.jsonl")
    assert status == 1 and err.startswith("error: internal error (")
    assert err.endswith(") while running slips:LateListValue: check that it follows the environment protocol "
                        "(docs/gymnasium.md, 'Your own environment'); run again with --debug for the traceback\n")
    assert not (tmp_path / "t.jsonl").exists()


@pytest.fixture
def slips_folder(tmp_path, monkeypatch):
    """The current folder, holding SLIPS as slips.py; its classes are forgotten afterwards."""
    (tmp_path / "slips.py").write_text(textwrap.dedent(SLIPS))
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "path", [str(tmp_path), *sys.path])
    yield tmp_path
    for spec in [spec for spec in sims.IMPORTED if spec.startswith("slips:")]:
        sims.IMPORTED.pop(spec)
    sys.modules.pop("slips", None)


def learned(capsys, spec: str) -> str:
    """record, mine and learn (η = 1) in the current folder: the trace and options there, the
    adaptations in a/; what learn said on stderr."""
    for command in (("record", "--episodes", "60", "-o", "t.jsonl", "--qtable-out", "atomic.json"),
                    ("mine", "t.jsonl", "-o", "options.yaml"),
                    ("learn", "options.yaml", "--start-from", "atomic.json", "-o", "a/adaptations.yaml",
                     "--decision-cost", "1")):
        status, err = autocop(capsys, *command, "--sim", spec)
        assert status == 0, err
    return err


def adaptations_of(capsys, spec: str) -> None:
    """``learned``, then generate (open-loop: these classes ignore the state `reset` is given)."""
    learned(capsys, spec)
    status, err = autocop(capsys, "generate", "a/adaptations.yaml", "--lang", "py", "--no-interrupt", "--sim", spec)
    assert status == 0, err


def test_learn_on_states_too_wide_to_name_a_context_says_why_in_short_lines(slips_folder, capsys):
    """A state of 81 values names no context (over 200 characters): learn said so, and then
    printed each state whole, twice, in its warning that the class does not start where told,
    and its summary gave the kinds of values as the reason, not the length."""
    for command in (("record", "--episodes", "30", "-o", "t.jsonl"), ("mine", "t.jsonl", "-o", "options.yaml")):
        assert autocop(capsys, *command, "--sim", "slips:WideState")[0] == 0
    argv = ("learn", "options.yaml", "--decision-cost", "1", "-o", "a/adaptations.yaml", "--sim", "slips:WideState")
    out_status, out = autocop(capsys, *argv, stream="out")
    status, err = autocop(capsys, *argv)
    assert out_status == status == 0
    assert err and all(len(line) < 400 for line in err.splitlines()), err
    assert ("no adaptations: no context can be named after a state with options (a state's values must be integers, "
            "booleans or strings of ASCII letters and digits, and the name at most 200 characters)") in out


@pytest.mark.parametrize("cls, before, problem", [
    ("GrowingState", "[1]", "trace state [2, 0]: 2 values, but the states before it have 1, like [0]"),
    ("TurningState", "[1]", 'trace state ["far"]: position 0 holds a string: "far", but the states before it hold an '
                            "integer there, like [0]"),
    # every state in the line as JSON, as a trace holds it (the tick's state was Python's [1, True])
    ("FlaggedTurningState", "[1, true]", 'trace state ["far", true]: position 0 holds a string: "far", but the states '
                                         "before it hold an integer there, like [0, true]"),
])
@pytest.mark.parametrize("trace", ["t.jsonl", "t.csv"])
def test_record_refuses_at_its_tick_a_state_of_another_shape_than_the_states_before(
    slips_folder, capsys, cls, before, problem, trace
):
    """`record` wrote such a trace, which `mine` then refused at its row ("expected 1 state
    values, like the state on line 2"): the recording was for nothing. It stops at the tick."""
    status, err = autocop(capsys, "record", "--sim", f"slips:{cls}", "--episodes", "5", "-o", trace)
    line = rf"error: simulator 'slips:{cls}', tick \d+ \(action 'right' in state {re.escape(before)}\): {re.escape(problem)}\n"
    assert status == 1 and re.fullmatch(line, err), err
    assert not (slips_folder / trace).exists()
    if trace.endswith(".jsonl"):  # the online loop writes a trace too, and says the same
        status, err = autocop(capsys, "online", "--sim", f"slips:{cls}", "--ticks", "2000", "-o", "on")
        assert status == 1 and re.fullmatch(line, err), err


def test_an_adaptation_whose_path_passes_a_state_no_context_names_is_left_out_with_a_warning(slips_folder, capsys):
    """The warning's own text named a function the module had not imported: learn ended in an
    internal error (NameError: name 'state_text' is not defined) instead of saying it."""
    err = learned(capsys, "slips:LabelledCorridor")
    assert ('warning: left out the adaptation of state [0, "ok"]: its path passes through state [2, "bad label"], '
            "which no context can be named after") in err.splitlines()
    adaptations = json.loads((slips_folder / "a" / "adaptations.yaml").read_text())["adaptations"]
    assert all(["bad label"] not in [state[1:] for state in a["path"]] for a in adaptations)


@pytest.mark.parametrize("cls, problem", [
    ("DashedCorridor", "it runs action 'go-right', which no generated code can call (expected an action name made of "
                       "ASCII letters, digits and '_', starting with a letter)"),
    ("CasedCorridor", "its context Context_mid's file name differs from Context_Mid's only in case"),
])
def test_learn_leaves_out_the_adaptations_generate_would_refuse(slips_folder, capsys, cls, problem):
    """learn wrote them, and generate refused the whole file for one of them: the other
    adaptations could not be generated without editing the file by hand."""
    spec = f"slips:{cls}"
    err = learned(capsys, spec)
    left_out = [line for line in err.splitlines() if line.startswith("warning: left out")]
    assert left_out and all(line.endswith(f": {problem}") for line in left_out), err
    contexts = [a["context"] for a in json.loads((slips_folder / "a" / "adaptations.yaml").read_text())["adaptations"]]
    if cls == "CasedCorridor":  # the first in state order is kept, and the others of the run
        assert left_out == [f'warning: left out the adaptation of state ["mid"]: {problem}']
        assert "Context_Mid" in contexts and "Context_mid" not in contexts and len(contexts) > 1
    status, err = autocop(capsys, "generate", "a/adaptations.yaml", "--lang", "py", "-o", "py", "--sim", spec)
    assert status == 0, err


def test_learn_names_three_unchecked_adaptations_and_counts_the_rest(slips_folder, capsys):
    """A class that starts nowhere but at its start has every other adaptation unchecked, and
    learn printed a line for each (45 lines on Blackjack before it could start in a state)."""
    adaptations_of(capsys, "slips:Corridor")
    unchecked = json.loads((slips_folder / "a" / "adaptations.yaml").read_text())["unchecked"]
    assert len(unchecked) == 4
    status, out = autocop(capsys, "learn", "options.yaml", "--start-from", "atomic.json", "-o", "b/adaptations.yaml",
                          "--decision-cost", "1", "--sim", "slips:Corridor", stream="out")
    lines = [line for line in out.splitlines() if "unchecked" in line]
    assert status == 0 and [line.split(":")[0] for line in lines[:3]] == [f"unchecked {c}" for c in unchecked[:3]]
    assert lines[3:] == ["... and 1 more unchecked, kept (adaptations.yaml lists each under 'unchecked')"]


def test_a_class_whose_reset_takes_no_state_runs_from_its_own_starts_and_is_named_where_a_state_is_asked(
    slips_folder, capsys
):
    """A reset of Gymnasium's shape, reset(seed=None, options=None), made every command end at
    its first reset: "internal error (TypeError: GymnasiumReset.reset() got an unexpected
    keyword argument 'state')". It records, mines and learns; the gate names why it cannot
    start in a state; generate asks for --no-interrupt, as for any class that cannot."""
    spec = "slips:GymnasiumReset"
    for command in (("record", "--episodes", "60", "-o", "t.jsonl", "--qtable-out", "atomic.json"),
                    ("mine", "t.jsonl", "-o", "options.yaml")):
        status, err = autocop(capsys, *command, "--sim", spec)
        assert status == 0, err
    status, out = autocop(capsys, "learn", "options.yaml", "--start-from", "atomic.json", "-o", "a/adaptations.yaml",
                          "--decision-cost", "1", "--sim", spec, stream="out")
    unchecked = [line for line in out.splitlines() if line.startswith("unchecked ")]
    assert status == 0 and unchecked, out
    assert all(line.endswith(f"(simulator '{spec}': its reset() takes no state argument); kept") for line in unchecked)
    status, err = autocop(capsys, "generate", "a/adaptations.yaml", "--lang", "py", "--sim", spec)
    assert status == 1 and err.rstrip().endswith("or generate with --no-interrupt"), err
    assert autocop(capsys, "generate", "a/adaptations.yaml", "--lang", "py", "--no-interrupt", "--sim", spec)[0] == 0
    # a sweep generates its modules as the folder's were (it generated them interrupting, and
    # ended in that same "or generate with --no-interrupt", which it cannot be given)
    status, err = autocop(capsys, "evaluate", "--adaptations", "a", "--seeds", "2", "--episodes", "5",
                          "--sweep", "alpha=0.1,0.2", "--sim", spec)
    assert status == 0, err


@pytest.mark.parametrize("reward", ["nan", "inf", "-inf"])
def test_a_reward_that_is_not_a_finite_number_is_one_line_in_every_command_that_runs_the_class(
    slips_folder, monkeypatch, capsys, reward
):
    """Only the first step's reward is checked when a class is made. A NaN later on was an
    internal error in `learn` (the learner's maximum broken: "IndexError: list assignment index
    out of range ... check that it follows the environment protocol"), a "return nan" that `run`
    printed and exited 0 on, and in `online` a generated adaptation withdrawn as broken while the
    loop went on. Each command that runs the class now stops at the tick, one line saying where."""
    spec = "slips:LateReward"
    adaptations_of(capsys, spec)
    assert len(list((slips_folder / "a" / "py").glob("context_*.py"))) >= 2  # an option runs from [0]
    monkeypatch.setattr(sys.modules["slips"], "BAD_REWARD", float(reward))
    for command, late, run, where, *args in (
        ("learn", 0, "", "tick 0 of learning", "options.yaml", "-o", "b/adaptations.yaml"),
        ("run", 0, "", "tick 0 of the run", "--adaptations", "a", "--decisions", "50"),  # in the option of [0]
        ("evaluate", 0, "seed 1, atomic arm: ", "tick 0 of the run", "--adaptations", "a", "--seeds", "2",
         "--json", "e.json"),
        ("online", 3000, "", r"tick \d+", "--ticks", "6000", "-o", "on"),  # adaptations run by then
    ):
        monkeypatch.setattr(sys.modules["slips"], "BAD_FROM", late)
        status, err = autocop(capsys, command, *args, "--sim", spec)
        assert status == 1 and re.fullmatch(
            rf"error: {run}simulator '{spec}', {where} \(action '(left|right)' in state \[-?\d+\]\): "
            rf"reward {float(reward)!r}: expected a finite number\n", err), (command, err)
    assert not (slips_folder / "b").exists() and not (slips_folder / "e.json").exists()


def test_a_class_file_changed_since_the_files_were_made_with_it_is_said_by_learn_run_and_evaluate(
    slips_folder, capsys
):
    """The provenance of each file lists the class's file with its sha256, yet nothing read it:
    adaptations learned on the class as it was ran on a changed one without a word. Each command
    that runs the class says which file was made with another version of it, and goes on."""
    spec = "slips:Corridor"
    steps = (("record", "--episodes", "40", "-o", "t.jsonl", "--qtable-out", "atomic.json"),
             ("mine", "t.jsonl", "-o", "options.yaml"),
             ("learn", "options.yaml", "--start-from", "atomic.json", "-o", "a/adaptations.yaml"),
             ("generate", "a/adaptations.yaml", "--lang", "py"),
             ("run", "--adaptations", "a", "--decisions", "50"),
             ("evaluate", "--adaptations", "a", "--seeds", "2", "--episodes", "5"))

    def said(command: tuple[str, ...]) -> list[str]:
        status, err = autocop(capsys, *command, "--sim", spec)
        assert status == 0, err
        return [line for line in err.splitlines() if "changed since" in line]

    for command in steps:
        assert said(command) == [], command  # the same class throughout: nothing to say
    with open(slips_folder / "slips.py", "a") as module:
        module.write("# edited\n")
    changed = f"warning: {slips_folder / 'slips.py'}: changed since "
    assert said(("learn", "options.yaml", "--start-from", "atomic.json", "-o", "b/adaptations.yaml")) == [
        changed + "the options were mined with it (their provenance records another sha256): they come from the "
        "class as it was; mine again if it behaves otherwise now",
        changed + "atomic.json was written with it (its provenance records another sha256): its values come "
        "from the class as it was",
    ]
    for command in steps[4:]:
        assert said(command) == [
            changed + f"{Path('a') / 'qtable.json'} was written with it (its provenance records another "
            "sha256): the atomic policy, and the adaptations learned with it, come from the class as it was; "
            "learn again if it behaves otherwise now"
        ], command


@pytest.mark.parametrize("trace", ["t.jsonl", "t.csv"])
def test_an_info_mapping_the_class_hands_back_changed_every_step_gives_each_row_its_own_event(
    tmp_path, monkeypatch, capsys, trace
):
    """`record` read each tick's goal event when it wrote the batch of ticks, hundreds of ticks
    later: a class that returns the same info dict every step, changed, had every row of a batch
    carry the event of the batch's last tick (486 rows of 486 "arrived", for 50 arrivals)."""
    status, err = on_slips(tmp_path, monkeypatch, capsys, "SharedInfo", "record", "--episodes", "50", "-o", trace)
    assert status == 0, err
    from autocop_cli.traces import read_trace

    _, batches = read_trace(tmp_path / trace)
    rows = [row for batch in batches for row in batch]
    assert [row.event for row in rows] == ["arrived" if row.done else None for row in rows]
    assert sum(row.done for row in rows) == 50


def test_an_exception_of_the_simulators_step_inside_an_option_ends_the_run_and_does_not_withdraw_the_adaptation(
    slips_folder, monkeypatch, capsys
):
    """Raised on an atomic action's tick, an exception of the user's `step` ends `run` with one
    line saying where; raised on a tick of an option, it withdrew the adaptation as broken
    ("withdrawn context_0.py (ValueError: sensor offline)") and the run went on without it,
    the adaptation of every episode's first state here: `evaluate` then compared an arm that had
    lost it. The option did nothing wrong; the run ends the same way in both cases."""
    spec = "slips:FailsLate"
    adaptations_of(capsys, spec)
    lines = textwrap.dedent(SLIPS).splitlines()
    start = lines.index("class FailsLate(Corridor):")
    line = next(n for n, text in enumerate(lines[start:], start + 1) if "sensor offline" in text)
    expected = (f"error: ValueError: sensor offline (raised at {slips_folder / 'slips.py'}:{line} in step); "
                "run again with --debug for the traceback\n")
    # every episode starts in [0], whose option goes right to the goal: past the start-up
    # checks, every tick of `run` is an option's
    module = sys.modules["slips"]
    monkeypatch.setattr(module, "FAIL_AT", 150)
    for command in (("run", "--adaptations", "a", "--decisions", "200"),
                    ("evaluate", "--adaptations", "a", "--seeds", "2", "--json", "e.json")):
        module.IN_OPTION.clear()
        status, err = autocop(capsys, *command, "--sim", spec)
        assert (status, err) == (1, expected), command
        if command[0] == "run":  # (evaluate's runs are in processes of their own)
            assert module.IN_OPTION[-1] == 150  # the case: raised under an option
    assert not (slips_folder / "e.json").exists()


FAILING_THERMOSTAT = """

FAIL_AT = None
IN_OPTION = []


class FailingThermostat(Thermostat):
    steps = 0

    def step(self, action):
        import sys

        self.steps += 1
        frame = sys._getframe(1)
        while frame is not None and frame.f_code.co_name != "option":
            frame = frame.f_back
        if frame is not None:
            IN_OPTION.append(self.steps)
        if self.steps == FAIL_AT:
            raise ValueError("sensor offline")
        return super().step(action)

    def describe(self):
        return {"sim": "thermo:FailingThermostat", "params": {"target": self.target}}
"""


def test_an_exception_of_the_simulators_step_inside_an_option_of_the_online_loop_ends_it(tmp_path, monkeypatch, capsys):
    """The online loop's adaptations are withdrawn when their option raises, as `run`'s are;
    an exception of the environment's `step` under one withdrew it as broken and the loop went on."""
    example = Path(__file__).resolve().parent.parent / "docs" / "examples" / "thermo.py"
    (tmp_path / "thermo.py").write_text(example.read_text() + FAILING_THERMOSTAT)
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "path", [str(tmp_path), *sys.path])
    spec = "thermo:FailingThermostat"
    try:
        # a first run finds a tick an option ran (the seed makes the second take the same steps)
        status, err = autocop(capsys, "online", "--ticks", "6000", "-o", "first", "--sim", spec)
        assert status == 0, err
        module = sys.modules["thermo"]
        assert module.IN_OPTION, "no option ran"
        fail_at = module.IN_OPTION[len(module.IN_OPTION) // 2]
        module.IN_OPTION.clear()
        monkeypatch.setattr(module, "FAIL_AT", fail_at)
        status, err = autocop(capsys, "online", "--ticks", "6000", "-o", "second", "--sim", spec)
        lines = (tmp_path / "thermo.py").read_text().splitlines()
        line = lines.index('            raise ValueError("sensor offline")') + 1
        assert (status, err) == (1, f"error: ValueError: sensor offline (raised at {tmp_path / 'thermo.py'}:{line} "
                                    "in step); run again with --debug for the traceback\n")
        assert module.IN_OPTION[-1] == fail_at
    finally:
        sims.IMPORTED.pop(spec, None)
        sys.modules.pop("thermo", None)


@pytest.mark.parametrize("command", ["report", "generate"])
def test_an_internal_error_of_a_command_that_only_names_the_class_does_not_blame_it(tmp_path, monkeypatch, capsys, command):
    """`report` and `generate` import a class --sim names for its name and never run it: an
    internal error there said "while running slips:Corridor: check that it follows the
    environment protocol", sending the user to a class that had nothing to do with it."""
    def broken(*args, **kwargs):
        raise TypeError("a slip of autocop's own")

    if command == "report":
        import autocop_cli.report
        monkeypatch.setattr(autocop_cli.report, "build_report", broken)
        (tmp_path / "evaluation.json").write_text("{}")
        args = ("evaluation.json",)
    else:
        import autocop_cli.codegen
        monkeypatch.setattr(autocop_cli.codegen, "generate", broken)
        args = ("adaptations.yaml", "--lang", "py")
    status, err = on_slips(tmp_path, monkeypatch, capsys, "Corridor", command, *args)
    assert status == 1 and err == ("error: internal error (TypeError: a slip of autocop's own); "
                                   "run again with --debug for the traceback\n")


def test_metrics_defined_as_a_method_are_read_and_any_other_shape_is_one_line(tmp_path, monkeypatch, capsys):
    """`metrics` written as a method, not a property, was an internal error ("TypeError:
    'method' object is not iterable ... check that it follows the environment protocol"): it
    is now called; metrics that are not a mapping of names to numbers are one line naming the
    class."""
    status, err = on_slips(tmp_path, monkeypatch, capsys, "MetricsMethod", "record", "--episodes", "5", "-o", "t.jsonl")
    assert status == 0, err
    status, err = on_slips(tmp_path, monkeypatch, capsys, "MetricsList", "record", "--episodes", "5", "-o", "u.jsonl")
    assert status == 1 and err == ("error: simulator 'slips:MetricsList': expected metrics to be a mapping of names to "
                                   "finite numbers (a property, or a method that returns one; a value not known yet "
                                   "is left out, as JSON has no NaN), got [('steps', 5)]\n")
    assert not (tmp_path / "u.jsonl").exists()


def test_goal_states_as_a_list_are_read_and_an_is_goal_that_is_no_method_is_one_line(tmp_path, monkeypatch, capsys):
    """`goal_states = [(3,)]`, a list where the protocol has a method, was an internal error
    ("'list' object is not callable"); it reads as the method would. `is_goal = True` passed
    `record` and failed `run` with an internal error; it is one line as the class is made."""
    status, err = on_slips(tmp_path, monkeypatch, capsys, "GoalStatesList", "record", "--episodes", "5", "-o", "t.jsonl")
    assert status == 0, err
    assert json.loads((tmp_path / "t.jsonl").read_text().splitlines()[0])["goal_states"] == [[3]]
    status, err = on_slips(tmp_path, monkeypatch, capsys, "IsGoalTrue", "record", "--episodes", "5", "-o", "u.jsonl")
    assert status == 1 and err == "error: simulator 'slips:IsGoalTrue': expected is_goal to be a method, got True\n"


def test_a_class_that_lists_its_goal_states_and_defines_no_is_goal_has_those_goals(tmp_path, monkeypatch, capsys):
    """`is_goal` defaulted to "never" when a class defined goal_states() but not is_goal: `run`
    counted no success (every episode ends at its goal state here) and `evaluate` printed
    "target met: success_rate no worse ... 0 vs 0". The states the class lists are its goals."""
    from autocop_cli import sims

    (tmp_path / "slips.py").write_text(textwrap.dedent(SLIPS))
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "path", [str(tmp_path), *sys.path])
    try:
        sims.import_class("slips:ListedGoal")
        sims.import_class("slips:Corridor")
        env = sims.make("slips:ListedGoal")
        assert env.is_goal((3,)) and not env.is_goal((2,))
        assert not sims.make("slips:Corridor").is_goal((3,))  # no goal states, no is_goal: no goal
        status, err = autocop(capsys, "record", "--sim", "slips:ListedGoal", "--episodes", "40", "-o", "t.jsonl")
        assert status == 0, err
        status, err = autocop(capsys, "mine", "t.jsonl", "--sim", "slips:ListedGoal", "-o", "options.yaml")
        assert status == 0, err
        status, err = autocop(capsys, "learn", "options.yaml", "--sim", "slips:ListedGoal", "-o", "a/adaptations.yaml")
        assert status == 0, err
        status, err = autocop(capsys, "generate", "a/adaptations.yaml", "--lang", "py", "--sim", "slips:ListedGoal")
        assert status == 0, err
        status, err = autocop(capsys, "evaluate", "--sim", "slips:ListedGoal", "--adaptations", "a", "--seeds", "2",
                              "--episodes", "20", "--json", "e.json")
        assert status == 0, err
        evaluation = json.loads((tmp_path / "e.json").read_text())
        for arm in ("atomic", "autocop"):
            assert evaluation["arms"][arm]["success_rate"]["mean"] == 1.0, arm
    finally:
        sims.IMPORTED.pop("slips:ListedGoal", None)
        sims.IMPORTED.pop("slips:Corridor", None)
        sys.modules.pop("slips", None)


def test_online_checkpoints_a_class_that_leaves_the_optional_methods_out(tmp_path, monkeypatch, capsys):
    """A class with only actions, reset and step gets autocop's defaults for the rest, and the
    online loop can still save its state for --resume (it pickles the environment)."""
    status, err = on_slips(tmp_path, monkeypatch, capsys, "Corridor", "online", "--ticks", "3000", "-o", "online", "--quiet")
    assert status == 0, err
    assert (tmp_path / "online" / "manifest.json").exists()


def test_online_on_a_class_pickle_refuses_says_why_it_cannot_checkpoint(tmp_path, monkeypatch, capsys):
    """The checkpoint is pickled in a child process, which kept the cause to itself: the line
    said only "internal error: the loop's state could not be saved"."""
    status, err = on_slips(tmp_path, monkeypatch, capsys, "HoldsALock", "online", "--ticks", "3000", "-o", "online",
                           "--quiet")
    assert status == 1 and err == ("error: the loop's state could not be saved for --resume (TypeError: cannot pickle "
                                   "'_thread.lock' object): the environment must pickle (a class of your own: no open "
                                   "file, lock or lambda among its attributes)\n")
    assert not (tmp_path / "online" / "resume.pickle").exists()  # the first checkpoint: nothing to resume
    # what that checkpoint wrote is a generation all the same (its manifest lists py/'s index):
    # run takes the folder, and --resume says there is no checkpoint
    status, err = on_slips(tmp_path, monkeypatch, capsys, "HoldsALock", "run", "--adaptations", "online", "--episodes",
                           "2", "--quiet")
    assert status == 0, err
    status, err = on_slips(tmp_path, monkeypatch, capsys, "HoldsALock", "online", "--resume", "-o", "online", "--quiet")
    assert status == 1 and err.startswith("error: online: the run saved no checkpoint"), err


def test_an_exception_of_the_users_own_code_says_where_it_was_raised(tmp_path, monkeypatch, capsys):
    """Not 'internal error': the error is the user's environment's, and the line says where."""
    status, err = on_slips(tmp_path, monkeypatch, capsys, "SensorFails", "record", "--episodes", "5", "-o", "t.jsonl")
    line = next(n for n, text in enumerate(textwrap.dedent(SLIPS).splitlines(), 1) if "sensor offline" in text)
    assert status == 1 and err == (f"error: ValueError: sensor offline (raised at {tmp_path / 'slips.py'}:{line} in step); "
                                   "run again with --debug for the traceback\n")
    assert not (tmp_path / "t.jsonl").exists()


LONG_WALK = '''
class LongWalk:
    """Episodes of LENGTH ticks, whatever the agent does."""

    actions = ["left", "right"]
    episodic = True
    LENGTH = 20_000

    def reset(self, seed=None, state=None):
        self.t = 0
        return (0,), {}

    def step(self, action):
        self.t += 1
        return (self.t % 3,), -1.0, self.t == self.LENGTH, False, {}
'''


ENDLESS = '''
class Endless:
    """A walk on 0..4 that never ends an episode (a goal the user forgot to terminate at)."""

    actions = ["left", "right"]
    episodic = True

    def reset(self, seed=None, state=None):
        self.x = 0 if state is None else state[0]
        return (self.x,), {}

    def step(self, action):
        self.x = max(0, min(4, self.x + (1 if action in (1, "right") else -1)))
        return (self.x,), -1.0, False, False, {}
'''


def test_learn_truncates_episodes_as_the_trace_was_recorded_and_says_when_one_never_ends(tmp_path, monkeypatch, capsys):
    """``record --max-ticks`` made a trace of an environment whose episodes never end; ``learn``
    on its options then ran forever in silence. It now takes the trace's cap (in the options'
    provenance, and its own), and without one names a long episode while it runs."""
    from autocop_cli import learning

    monkeypatch.setattr(learning, "LONG_EPISODE", 5_000)
    (tmp_path / "endless.py").write_text(textwrap.dedent(ENDLESS))
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "path", list(sys.path))
    sim = ("--sim", "endless:Endless")
    try:
        for args in (("record", *sim, "--episodes", "3", "--max-ticks", "50", "-o", "t.jsonl"),
                     ("mine", "t.jsonl", *sim, "--goal-state", "4", "-o", "o.yaml"),
                     ("learn", "o.yaml", *sim, "--episodes", "40", "-o", "a.yaml", "--json", "learned.json")):
            status, err = autocop(capsys, *args, "--quiet")
            assert (status, err) == (0, ""), args
        assert json.loads((tmp_path / "o.yaml").read_text())["provenance"]["parameters"]["max_ticks"] == 50
        learned = json.loads((tmp_path / "learned.json").read_text())
        assert learned["episodes"] == 40 and learned["ticks"] <= 40 * 50
        assert json.loads((tmp_path / "a.yaml").read_text())["provenance"]["parameters"]["max_ticks"] == 50

        for args in (("record", *sim, "--ticks", "300", "-o", "t2.jsonl"),
                     ("mine", "t2.jsonl", *sim, "--goal-state", "4", "-o", "o2.yaml")):
            assert autocop(capsys, *args, "--quiet") == (0, ""), args
        status, err = autocop(capsys, "learn", "o2.yaml", *sim, "--decisions", "4000", "-o", "a2.yaml", "--quiet")
        assert status == 0
        assert err.splitlines() == [
            "warning: episode 1 has run 5,000 ticks without ending: if this environment's episodes never end, stop "
            "(Ctrl-C) and learn again with --max-ticks N to truncate each after N ticks"]
    finally:
        sims.IMPORTED.pop("endless:Endless", None)
        sys.modules.pop("endless", None)


def test_run_and_evaluate_truncate_episodes_as_the_q_table_learned_them(tmp_path, monkeypatch, capsys):
    """``run --episodes`` and ``evaluate`` (600 episodes by default) on an environment whose
    episodes never end ran forever, even after ``learn`` had truncated its episodes at the trace's
    cap. They now truncate each episode where the Q-table was learned to (a note says so), or
    where ``--max-ticks`` says, in the middle of an option if need be."""
    (tmp_path / "endless.py").write_text(textwrap.dedent(ENDLESS))
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "path", list(sys.path))
    sim = ("--sim", "endless:Endless")
    try:
        for args in (("record", *sim, "--episodes", "3", "--max-ticks", "50", "-o", "t.jsonl"),
                     ("mine", "t.jsonl", *sim, "--goal-state", "4", "-o", "o.yaml"),
                     ("learn", "o.yaml", *sim, "--episodes", "40", "-o", "a.yaml"),
                     ("generate", "a.yaml", "--lang", "py", *sim)):
            assert autocop(capsys, *args, "--quiet") == (0, ""), args
        note = "each episode was truncated after 50 ticks, the cap qtable.json was learned with (--max-ticks)"
        for flags, cap in (((), 50), (("--max-ticks", "7"), 7)):
            status, err = autocop(capsys, "run", *sim, "--adaptations", "py", "--episodes", "5", "--json", "run.json",
                                  "--quiet", *flags)
            assert (status, err) == (0, "")
            ran = json.loads((tmp_path / "run.json").read_text())
            figures = ran["figures"]
            assert figures["episodes"] == 5 and figures["actions"] == 5 * cap and figures["adaptations"] > 0
            assert ran["provenance"]["parameters"]["max_ticks"] == cap
            assert (note in ran["notes"]) == (cap == 50)

            status, err = autocop(capsys, "evaluate", *sim, "--adaptations", "py", "--episodes", "3", "--seeds", "2",
                                  "--json", "evaluation.json", "--quiet", *flags)
            assert (status, err) == (0, "")
            evaluation = json.loads((tmp_path / "evaluation.json").read_text())
            for arm in ("atomic", "autocop"):
                assert evaluation["arms"][arm]["ticks_per_episode"]["mean"] == cap
            assert evaluation["provenance"]["parameters"]["max_ticks"] == cap
            assert (note in evaluation["notes"]) == (cap == 50)
    finally:
        sims.IMPORTED.pop("endless:Endless", None)
        sys.modules.pop("endless", None)


def test_run_and_evaluate_say_while_they_run_that_an_episode_may_never_end(tmp_path, monkeypatch, capsys):
    """Without a cap, a long episode is named while the run goes on, as record and learn do; an
    evaluation also notes it, for the runs of workers that cannot say it as it happens."""
    import importlib

    for name in ("autocop_cli.runtime.control", "autocop_cli.runtime.evaluate"):  # (the package's names are functions)
        monkeypatch.setattr(importlib.import_module(name), "LONG_EPISODE", 5_000)
    (tmp_path / "endless.py").write_text(textwrap.dedent(ENDLESS) + textwrap.dedent('''
        class Slow(Endless):
            """Episodes of 20,000 ticks."""

            def reset(self, seed=None, state=None):
                self.t = 0
                return super().reset(seed, state)

            def step(self, action):
                self.t += 1
                state, reward, _, _, info = super().step(action)
                return state, reward, self.t == 20_000, False, info
        '''))
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "path", list(sys.path))
    sim = ("--sim", "endless:Slow")
    try:
        for args in (("record", *sim, "--ticks", "40000", "-o", "t.jsonl"),
                     ("mine", "t.jsonl", *sim, "--goal-state", "4", "-o", "o.yaml"),
                     ("learn", "o.yaml", *sim, "--episodes", "2", "-o", "a.yaml"),
                     ("generate", "a.yaml", "--lang", "py", *sim)):
            assert autocop(capsys, *args, "--quiet") == (0, ""), args
        says = ("episode 1 has run over 5,000 ticks without ending: if this environment's episodes never end, stop "
                "(Ctrl-C) and run again with --max-ticks N to truncate each after N ticks, or give a budget of "
                "--decisions N")
        status, err = autocop(capsys, "run", *sim, "--adaptations", "py", "--episodes", "2", "--quiet")
        assert (status, err.splitlines()) == (0, [f"warning: {says}"])  # once a run
        status, err = autocop(capsys, "evaluate", *sim, "--adaptations", "py", "--episodes", "1", "--seeds", "2",
                              "--json", "evaluation.json", "--quiet")
        assert status == 0
        assert err.splitlines() == [f"warning: seed {seed}, {arm} arm: {says}"
                                    for seed in (1, 2) for arm in ("atomic", "Auto-COP")]
        assert json.loads((tmp_path / "evaluation.json").read_text())["notes"][0] == (
            "4 run(s) had an episode of over 5,000 ticks (the first: seed 1, atomic arm): if the episodes of "
            "endless:Slow never end, evaluate with --max-ticks N or --decisions N")
        for command in (("run", "--adaptations", "py", "--episodes", "1", "--max-ticks", "30000"),
                        ("evaluate", "--adaptations", "py", "--episodes", "1", "--seeds", "2", "--max-ticks", "30000"),
                        ("run", "--adaptations", "py", "--decisions", "6000")):
            assert autocop(capsys, *command[:1], *sim, *command[1:], "--quiet") == (0, ""), command
    finally:
        sims.IMPORTED.pop("endless:Slow", None)
        sys.modules.pop("endless", None)


def test_a_class_whose_reset_ignores_the_state_is_told_and_its_adaptations_still_generate(tmp_path, monkeypatch, capsys):
    """``LongWalk.reset`` ignores ``state``: learning replayed every option from the wrong state,
    wrote paths that begin elsewhere than their adaptation's state, and ``generate`` then
    refused the file it had just written, naming a path but not why. ``learn`` now names the slip
    once; the options of such states have no path, and generate them open-loop."""
    (tmp_path / "walk.py").write_text(textwrap.dedent(LONG_WALK))
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "path", list(sys.path))
    sim = ("--sim", "walk:LongWalk")
    try:
        for args in (("record", *sim, "--ticks", "40000", "-o", "t.jsonl"),
                     ("mine", "t.jsonl", *sim, "--goal-state", "0", "-o", "o.yaml")):
            assert autocop(capsys, *args, "--quiet") == (0, ""), args
        status, err = autocop(capsys, "learn", "o.yaml", *sim, "--episodes", "2", "--decision-cost", "1", "-o",
                              "a.yaml", "--quiet")
        assert status == 0
        assert err.splitlines() == [
            "warning: simulator 'walk:LongWalk': reset(state=[1]) started in [0]: an environment must start in the "
            "state it is given (or raise); the options of such states have no path to follow: generate them with "
            "--no-interrupt; the gate cannot check them"]
        learned = json.loads((tmp_path / "a.yaml").read_text())
        assert learned["adaptations"] and all(a.get("path") is None for a in learned["adaptations"])
        assert learned["unchecked"] == [a["context"] for a in learned["adaptations"]]
        status, err = autocop(capsys, "generate", "a.yaml", "--lang", "py", *sim, "--quiet")
        assert status == 1 and "expected a path" in err and "--no-interrupt" in err
        assert autocop(capsys, "generate", "a.yaml", "--lang", "py", "--no-interrupt", *sim, "--quiet") == (0, "")
        status, err = autocop(capsys, "online", *sim, "--ticks", "30000", "--decision-cost", "1", "-o", "online", "--quiet")
        assert (status, err.splitlines()) == (0, [
            "warning: simulator 'walk:LongWalk': reset(state=[1]) started in [0]: an environment must start in the "
            "state it is given (or raise); the options of such states have no path to follow: their modules run "
            "open-loop"])
    finally:
        sims.IMPORTED.pop("walk:LongWalk", None)
        sys.modules.pop("walk", None)


WORDS = '''
class Words:
    """A walk home -> cafe -> park -> done; staying at the cafe leads aside, to 'a-b', a value
    no context can be named after (a dash), and any action there back to the cafe."""

    actions = ["go", "stay"]
    episodic = True
    ROAD = ["home", "cafe", "park", "done"]

    def reset(self, seed=None, state=None):
        self.place = "home" if state is None else state[0]
        return (self.place,), {}

    def step(self, action):
        go = action in (0, "go")
        if self.place == "a-b":
            self.place = "cafe"
        elif self.place == "cafe" and not go:
            self.place = "a-b"
        elif go:
            self.place = self.ROAD[self.ROAD.index(self.place) + 1]
        return (self.place,), -1.0, self.place == "done", False, {}
'''


def test_states_no_context_can_be_named_after_are_said_before_learning_and_get_no_adaptation(
        tmp_path, monkeypatch, capsys):
    """A state value like 'a-b' cannot name a context: learn learned to its end, then refused to
    write anything. mine and learn now say so before learning, and learn leaves out the adaptations of those
    states and those whose path passes through one; the others are written, and generate."""
    (tmp_path / "words.py").write_text(WORDS)
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "path", list(sys.path))
    sim = ("--sim", "words:Words")
    try:
        said = ("warning: 1 state(s) with options can have no adaptation, as no context can be named after them; the "
                "first: state value 'a-b' cannot name a context: expected an integer, a boolean, or a string of ASCII "
                "letters and digits")
        assert autocop(capsys, "record", *sim, "--episodes", "300", "-o", "t.jsonl", "--qtable-out", "atomic.json",
                       "--quiet") == (0, "")
        status, err = autocop(capsys, "mine", "t.jsonl", *sim, "--goal-state", "done", "-o", "o.yaml", "--quiet")
        assert (status, err.splitlines()) == (0, [said])
        status, err = autocop(capsys, "learn", "o.yaml", *sim, "--episodes", "300", "--decision-cost", "1",
                              "--start-from", "atomic.json", "-o", "a.yaml", "--quiet")
        lines = err.splitlines()
        assert status == 0 and lines[0] == said
        assert all(line.startswith("warning: left out the adaptation of state [") and line.endswith(
            ": its path passes through state [\"a-b\"], which no context can be named after") for line in lines[1:])
        adaptations = json.loads((tmp_path / "a.yaml").read_text())["adaptations"]
        assert adaptations and all("a-b" not in [s[0] for s in [a["state"], *a["path"]]] for a in adaptations)
        assert autocop(capsys, "generate", "a.yaml", "--lang", "py", *sim, "--quiet") == (0, "")
    finally:
        sims.IMPORTED.pop("words:Words", None)
        sys.modules.pop("words", None)


def test_record_says_while_it_runs_that_an_episode_may_never_end(tmp_path, monkeypatch, capsys):
    """A class whose episodes never end kept ``record --episodes`` running without a word (user
    classes have no time limit). A long episode is now named while the run goes on; --max-ticks
    or a budget of ticks is what it suggests, and a run given either is not warned."""
    from autocop_cli import record

    monkeypatch.setattr(record, "LONG_EPISODE", 10_000)
    (tmp_path / "walk.py").write_text(textwrap.dedent(LONG_WALK))
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "path", list(sys.path))
    try:
        status, err = autocop(capsys, "record", "--sim", "walk:LongWalk", "--episodes", "2", "-o", "t.jsonl", "--quiet")
        assert status == 0, err
        assert err.splitlines() == [
            "warning: episode 1 has run over 10,000 ticks without ending: if this environment's episodes never end, "
            "stop (Ctrl-C: nothing is written) and record again with --max-ticks N to truncate each after N ticks, "
            "or with --ticks N"]
        for budget in (["--episodes", "2", "--max-ticks", "15000"], ["--ticks", "30000"]):
            status, err = autocop(capsys, "record", "--sim", "walk:LongWalk", *budget, "-o", "u.jsonl", "--quiet")
            assert (status, err) == (0, ""), budget
    finally:
        sims.IMPORTED.pop("walk:LongWalk", None)
        sys.modules.pop("walk", None)


def test_a_python_caller_is_told_of_a_long_episode_in_its_parameters(tmp_path, monkeypatch):
    """record, learn and control, called from Python, said to give --max-ticks N (or --ticks N,
    --decisions N): options of the command line, which a Python caller has not. They name the
    parameters now; the commands still say their options (the tests above)."""
    import importlib

    from autocop_cli.agent import AtomicAgent
    from autocop_cli.learning import LearnParams, learn
    from autocop_cli.mining import mine_trace
    from autocop_cli.record import record
    from autocop_cli.runtime import control

    for name in ("record", "learning", "runtime.control"):  # (the package's names are functions)
        monkeypatch.setattr(importlib.import_module(f"autocop_cli.{name}"), "LONG_EPISODE", 5_000)
    namespace: dict = {}
    exec(textwrap.dedent(LONG_WALK), namespace)
    walk = namespace["LongWalk"]
    heard: list[str] = []
    record(walk(), tmp_path / "t.jsonl", episodes=1, on_problem=heard.append)
    options = mine_trace(tmp_path / "t.jsonl", goal_states=[(0,)], on_warning=None)
    learn(options, walk(), LearnParams(episodes=1), on_warning=heard.append)
    control(walk(), AtomicAgent(walk.actions), episodes=1, on_warning=heard.append)
    said = ": if this environment's episodes never end, "
    advice = [message.partition(said)[2] for message in heard if "without ending" in message]
    assert advice == [
        "stop (Ctrl-C: nothing is written) and record again with max_ticks=N to truncate each "
        "after N ticks, or with steps=N",
        "stop (Ctrl-C) and learn again with max_ticks=N to truncate each after N ticks",
        "stop (Ctrl-C) and run again with max_ticks=N to truncate each after N ticks, or give a "
        "budget of decisions=N",
    ]


# A corridor walked in Catalan: "dréta" (right) is not an ASCII identifier, which generated code
# needs for a method name; the atomic policy takes it by its index all the same.
CATALAN = '''
class Passadis:
    actions = ["esquerra", "dréta"]
    episodic = True

    def reset(self, seed=None, state=None):
        self.x = 0 if state is None else state[0]
        return (self.x,), {}

    def step(self, action):
        self.x = max(0, min(4, self.x + (1 if action in (1, "dréta") else -1)))
        return (self.x,), (10.0 if self.x == 4 else -1.0), self.x == 4, False, {}

    def is_goal(self, state):
        return state[0] == 4
'''
EXPECTED_NAME = "an action name made of ASCII letters, digits and '_', starting with a letter"


def test_an_action_generate_will_refuse_is_said_by_record_and_mine_not_only_by_generate(tmp_path, monkeypatch, capsys):
    """Only ``generate``, the last step, refused an action that cannot be a method, after the
    user had recorded, mined and learned for minutes. ``record`` (which knows a class's actions)
    and ``mine`` (a trace's header, or the options of a log without one) now warn of it once,
    naming it and what generate will expect; the run goes on: the atomic policy still works."""
    (tmp_path / "catala.py").write_text(textwrap.dedent(CATALAN))
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "path", list(sys.path))
    sim = ("--sim", "catala:Passadis")
    warning = (f"warning: action 'dréta' cannot become a method of generated code (the atomic policy still takes it, "
               f"by its index): generate will refuse an adaptation that runs it, expecting {EXPECTED_NAME}")
    try:
        status, err = autocop(capsys, "record", *sim, "--episodes", "30", "-o", "t.jsonl", "--quiet")
        assert (status, err.splitlines()) == (0, [warning])
        status, err = autocop(capsys, "mine", "t.jsonl", "-o", "o.yaml", "--quiet")
        assert (status, err.splitlines()) == (0, [warning])
        # a log without a header: the action is known from the options mined
        (tmp_path / "log.jsonl").write_text("".join((tmp_path / "t.jsonl").read_text().splitlines(True)[1:]))
        status, err = autocop(capsys, "mine", "log.jsonl", "--goal-state", "4", "-o", "o2.yaml", "--quiet")
        assert (status, err.splitlines()) == (0, [warning])
        # learn leaves out each adaptation that runs it (saying so), so that what it writes generates
        status, err = autocop(capsys, "learn", "o.yaml", *sim, "--episodes", "50", "-o", "a.yaml", "--quiet")
        assert status == 0 and err and all(
            re.fullmatch(rf"warning: left out the adaptation of state \[\d+\]: it runs action 'dréta', which no "
                         rf"generated code can call \(expected {re.escape(EXPECTED_NAME)}\)", line)
            for line in err.splitlines()), err
        status, err = autocop(capsys, "generate", "a.yaml", "--lang", "py", *sim, "--quiet")
        assert (status, err) == (0, "")
    finally:
        sims.IMPORTED.pop("catala:Passadis", None)
        sys.modules.pop("catala", None)


def test_a_folder_of_learned_adaptations_not_generated_yet_is_refused_not_imported(tmp_path, monkeypatch, capsys):
    """``run --adaptations .`` in a folder where ``learn`` wrote but ``generate`` has not: the
    folder was taken for one of modules, and every script in it imported (in a child process)
    as an adaptation. It is now one line saying to generate them first."""
    for name in ("adaptations.yaml", "qtable.json"):
        (tmp_path / name).write_bytes((ROOT / "generated" / "warehouse" / name).read_bytes())
    (tmp_path / "probe.py").write_text("open('imported', 'w').close()\n")  # a user's script beside them
    monkeypatch.chdir(tmp_path)
    expected = "error: .: no generated Python modules (py): generate them first (autocop generate adaptations.yaml --lang py)\n"
    assert autocop(capsys, "run", "--adaptations", ".", "--decisions", "10") == (1, expected)
    assert autocop(capsys, "evaluate", "--adaptations", ".", "--seeds", "2", "--episodes", "2") == (1, expected)
    assert not (tmp_path / "imported").exists()


def test_a_file_or_a_javascript_folder_as_adaptations_is_refused(tmp_path, monkeypatch, capsys):
    """``run --adaptations generated/driving/adaptations.yaml`` said "no such folder" of a file
    that is there, and ``--adaptations generated/driving/js`` ran the atomic policy alone with a
    warning (``evaluate``: both arms the same) as if the folder were empty: the modules are
    JavaScript, which the Python runtime does not load."""
    shutil.copytree(ROOT / "generated" / "driving", tmp_path / "driving")
    monkeypatch.chdir(tmp_path)
    for given, expected in (
        ("driving/adaptations.yaml",
         "driving/adaptations.yaml: expected a folder of generated adaptations, got a file"),
        ("driving/js", "driving/js: JavaScript modules (index.js), which the Python runtime "
                       "does not load: give the folder of the --lang py modules"),
    ):
        error = (1, f"error: {expected}\n")
        assert autocop(capsys, "run", "--adaptations", given, "--decisions", "10") == error
        evaluate = ["evaluate", "--adaptations", given, "--seeds", "2", "--decisions", "10"]
        assert autocop(capsys, *evaluate) == error


def test_the_online_loop_writes_plain_numbers_in_the_modules_of_a_class_with_float64_rewards(slips_folder, capsys):
    """Its values were float64s, written as np.float64(5.0) in the modules: none of them loaded
    (NameError: name 'np' is not defined), and every one was tried again each batch."""
    status, err = autocop(capsys, "online", "--sim", "slips:Float64Reward", "--ticks", "3000", "-o", "on", "--quiet")
    assert status == 0 and err == ""
    modules = sorted((slips_folder / "on" / "py").glob("context_*.py"))
    assert modules and not any("np." in path.read_text() for path in modules)
    assert autocop(capsys, "run", "--sim", "slips:Float64Reward", "--adaptations", "on", "--episodes", "5",
                   "--quiet") == (0, "")


def test_an_object_whose_describe_leaves_out_what_its_class_is_made_with_is_refused_before_a_file_is_written(
    slips_folder
):
    """A program hands record an object of its own: the trace's header names describe()'s
    params, and every later command makes the class with them (here, without its length)."""
    import slips

    from autocop_cli.errors import AutocopError
    from autocop_cli.record import record

    with pytest.raises(AutocopError) as caught:
        record(slips.DescribesAMissingParam(3), slips_folder / "t.jsonl", episodes=5)
    assert str(caught.value) == (
        "simulator 'slips:DescribesAMissingParam': expected describe() to return params its class is made with "
        "(missing a required argument: 'length'): every file made with it names them, and the next command makes "
        "the class with them, got {}")
    assert not (slips_folder / "t.jsonl").exists()


def test_numpy_metrics_are_written_as_plain_numbers(slips_folder, capsys):
    """A NumPy scalar is a number (numbers.Real) and no JSON writer's: record --json, run --json
    and online ended in an internal error (TypeError: Object of type float32 is not JSON
    serializable)."""
    spec = "slips:NumpyMetrics"
    assert autocop(capsys, "record", "--sim", spec, "--episodes", "20", "-o", "t.jsonl", "--json", "r.json",
                   "--quiet") == (0, "")
    assert json.loads((slips_folder / "r.json").read_text())["metrics"]["energy"] == 0.5
    status, err = autocop(capsys, "online", "--sim", spec, "--ticks", "1500", "-o", "on", "--json", "on.json",
                          "--timeline", "tl.jsonl", "--quiet")
    assert status == 0, err
    assert json.loads((slips_folder / "on.json").read_text())["metrics"]["energy"] == 0.5


def test_a_program_hands_the_online_loop_an_object_of_its_own_class(slips_folder):
    """record, learn and control took an environment object; online took only a name ("unknown
    simulator <slips.Float64Reward object at 0x...>: expected a simulator name")."""
    import slips

    from autocop_cli.errors import AutocopError
    from autocop_cli.online import Change, online

    result = online(slips.Float64Reward(), 3000, out=slips_folder / "on", seed=0, on_problem=None)
    assert result.ticks >= 3000 and result.count("created") > 0  # (the last decision completes)
    first = (slips_folder / "on" / "trace.jsonl").read_text().splitlines()[0]
    assert json.loads(first)["sim"] == "slips:Float64Reward"
    with pytest.raises(AutocopError, match="a config and goals apply to a simulator named by its spec"):
        online(slips.Float64Reward(), 100, out=slips_folder / "x", config={"length": 3})
    with pytest.raises(AutocopError, match="simulator 'slips:Float64Reward' does not support scheduled parameter changes"):
        online(slips.Float64Reward(), 100, out=slips_folder / "x", changes=[Change(50, "length", 3)])
    assert not (slips_folder / "x").exists()


def test_run_and_evaluate_say_they_take_a_name_when_a_program_hands_them_an_object(slips_folder, capsys):
    """They rebuild the system from the Q-table: handed an object of a class the process had not
    registered, they said the Q-table's simulator was not registered, and nothing of the object."""
    import slips

    from autocop_cli.errors import AutocopError
    from autocop_cli.runtime import run
    from autocop_cli.runtime.evaluate import evaluate

    adaptations_of(capsys, "slips:Corridor")
    sims.IMPORTED.pop("slips:Corridor")  # (a program that never named the class)
    expected = ("sim: expected the simulator's name (or None: the Q-table's), got Corridor: the system is rebuilt "
                "from the Q-table; control() runs an environment object")
    for call in (lambda: run(slips.Corridor(), "a", episodes=3), lambda: evaluate(slips.Corridor(), "a", episodes=3)):
        with pytest.raises(AutocopError) as caught:
            call()
        assert str(caught.value) == expected


# A gymnasium.Env class of one's own, as Gymnasium's docs teach writing one: its spaces, not
# autocop's protocol. It is named as any class is (--sim line:Line), and adapted as gymnasium:ID.
GYMNASIUM_CLASS = '''
import gymnasium
from gymnasium import spaces


class Line(gymnasium.Env):
    """Walk right to the end of a line of `length` cells."""

    def __init__(self, length=5):
        self.length = length
        self.observation_space = spaces.Discrete(length + 1)
        self.action_space = spaces.Discrete(2)
        self.position = 0

    def get_action_meanings(self):
        return ["back", "forth"]

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        self.position = int(self.np_random.integers(0, 3))
        return self.position, {}

    def step(self, action):
        self.position = max(0, min(self.length, self.position + (1 if action == 1 else -1)))
        done = self.position == self.length
        return self.position, 10.0 if done else -1.0, done, False, {}


class Plane(Line):  # a Box observation: no table holds it
    def __init__(self):
        super().__init__()
        self.observation_space = spaces.Box(0.0, 1.0, (2,))


class Beyond(Line):  # an observation past its own space (Discrete(6) for a line of 5 cells)
    def step(self, action):
        observation, *rest = super().step(action)
        return observation + 6, *rest


class OldReset(Line):  # gym's reset: the observation alone
    def reset(self, *, seed=None, options=None):
        return super().reset(seed=seed, options=options)[0]


class OldStep(Line):  # gym's step: (observation, reward, done, info)
    def step(self, action):
        observation, reward, terminated, truncated, info = super().step(action)
        return observation, reward, terminated or truncated, info


class Sized(Line):  # a parameter it cannot be made without
    def __init__(self, size):
        super().__init__(length=size)


class Stepping(Line):  # an s of its own, which is not its observation
    def reset(self, *, seed=None, options=None):
        self.s = 0
        return super().reset(seed=seed, options=options)

    def step(self, action):
        self.s += 1
        return super().step(action)


class Toy(Line):  # its observation in s, as Gymnasium's toy-text environments keep it
    def reset(self, *, seed=None, options=None):
        observation, info = super().reset(seed=seed, options=options)
        self.s = self.position
        return observation, info

    def step(self, action):
        self.position = self.s
        observation, *rest = super().step(action)
        self.s = observation
        return observation, *rest
'''


@pytest.fixture()
def gymnasium_folder(tmp_path, monkeypatch):
    """The current folder, holding GYMNASIUM_CLASS as line.py; its classes are forgotten afterwards."""
    (tmp_path / "line.py").write_text(GYMNASIUM_CLASS)
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "path", list(sys.path))
    yield tmp_path
    for spec in [spec for spec in sims.IMPORTED if spec.startswith("line:")]:
        sims.IMPORTED.pop(spec)
    sys.modules.pop("line", None)


def test_a_gymnasium_env_class_of_your_own_runs_through_the_pipeline_as_a_registered_one(gymnasium_folder, capsys):
    """--sim line:Line, a gymnasium.Env subclass, was "expected an environment, missing actions":
    a class had to follow autocop's protocol, not Gymnasium's. Now its spaces, action meanings,
    parameters (checked against its constructor) and goal rules are those of gymnasium:ID, and
    its file is an input of what it makes."""
    spec = ("--sim", "line:Line")
    status, err = autocop(capsys, "record", *spec, "--episodes", "200", "--config", "c.yaml", "-o", "t.jsonl",
                          "--qtable-out", "atomic.json", "--goal", "end=terminated and reward > 0")
    assert status == 1 and err == "error: c.yaml: no such file\n"
    (gymnasium_folder / "c.yaml").write_text("lenght: 4\n")
    status, err = autocop(capsys, "record", *spec, "--episodes", "200", "--config", "c.yaml", "-o", "t.jsonl")
    assert (status, err) == (1, "error: c.yaml:1: field 'lenght': expected a parameter of line:Line (goals, length, "
                                "max_ticks)\n")
    (gymnasium_folder / "c.yaml").write_text("length: 4\n")
    status, err = autocop(capsys, "record", *spec, "--episodes", "200", "--config", "c.yaml", "-o", "t.jsonl",
                          "--qtable-out", "atomic.json", "--goal", "end=terminated and reward > 0")
    assert status == 0, err
    head, *rows = map(json.loads, (gymnasium_folder / "t.jsonl").read_text().splitlines())
    assert (head["sim"], head["params"], head["actions"]) == (
        "line:Line", {"length": 4, "max_ticks": 1000, "goals": {"end": "terminated and reward > 0"}}, ["back", "forth"])
    assert head["provenance"]["inputs"][-1] == {
        "file": "line.py", "sha256": hashlib.sha256(GYMNASIUM_CLASS.encode()).hexdigest()}
    assert {row.get("event") for row in rows if row["done"]} == {"end"}
    for command in (("mine", "t.jsonl", "-o", "options.yaml"),
                    ("learn", "options.yaml", "--start-from", "atomic.json", "-o", "a/adaptations.yaml"),
                    ("generate", "a/adaptations.yaml", "--lang", "py", "--no-interrupt"),
                    ("run", "--adaptations", "a", "--episodes", "20")):
        status, err = autocop(capsys, *command, *spec)
        assert status == 0, (command, err)
    assert {a["actions"][0] for a in json.loads((gymnasium_folder / "a" / "adaptations.yaml").read_text())[
        "adaptations"]} == {"forth"}
    status, err = autocop(capsys, "record", "--sim", "line:Plane", "--episodes", "5", "-o", "p.jsonl")
    assert status == 1 and err.startswith("error: line:Plane: expected a Discrete observation space"), err
    # a state decoded from an observation its space does not hold was recorded as any other
    status, err = autocop(capsys, "record", "--sim", "line:Beyond", "--episodes", "5", "-o", "p.jsonl")
    assert status == 1 and re.search(r"^error: line:Beyond: expected an observation in its observation space Discrete\(6\), "
                                     r"got (6|7|8)$", err, re.M), err
    # Gymnasium's own checker said so first, in its way (a source line, colour codes); now as a warning of autocop's
    assert "warning: The obs returned by the `step()` method is not within the observation space.\n" in err, err
    assert "passive_env_checker" not in err and "\x1b" not in err, err
    status, err = autocop(capsys, "record", "--sim", "line:OldReset", "--episodes", "5", "-o", "p.jsonl")
    assert status == 1 and re.search(r"^error: line:OldReset: expected reset\(\) to return \(observation, info\), got [0-2]$",
                                     err, re.M), err  # (an internal error: cannot unpack non-iterable int object)
    status, err = autocop(capsys, "record", "--sim", "line:OldStep", "--episodes", "5", "-o", "p.jsonl")
    assert status == 1 and err.endswith("error: line:OldStep: expected step() to return (observation, reward, "
                                        "terminated, truncated, info), got 4 values\n"), err  # (Gymnasium's ValueError)
    status, err = autocop(capsys, "record", "--sim", "line:Sized", "--episodes", "5", "-o", "p.jsonl")
    assert (status, err) == (1, "error: simulator 'line:Sized': bad parameters: missing a required argument: 'size'\n")


def test_a_gymnasium_class_starts_in_a_state_through_its_s_only_where_s_is_its_observation(gymnasium_folder):
    """The adapter set a toy-text environment's s to start it in a state; on a class whose s
    counts its steps, it would have set that counter and said the episode started there."""
    from autocop_cli.errors import AutocopError

    stepping, toy = (sims.make(sims.import_class(f"line:{name}")) for name in ("Stepping", "Toy"))
    with pytest.raises(AutocopError, match=re.escape("line:Stepping: cannot start in state [4]")):
        stepping.reset(seed=0, state=(4,))
    assert stepping._env.unwrapped.s == 0
    assert toy.reset(seed=0, state=(4,))[0] == (4,)
    assert toy.step(1)[0] == (5,)


def test_a_program_hands_a_gymnasium_env_object_of_its_own_and_is_told_to_name_its_class(gymnasium_folder):
    from autocop_cli.errors import AutocopError
    from autocop_cli.record import record

    sys.path.insert(0, str(gymnasium_folder))
    from line import Line

    with pytest.raises(AutocopError, match=re.escape("name its class, sims.make(sims.import_class('line:Line'))")):
        record(Line(), gymnasium_folder / "t.jsonl", episodes=5)
    assert not (gymnasium_folder / "t.jsonl").exists()
