"""autocop as a Python library, the way a user's own program calls it (docs/library.md): objects
where the CLI has names, the result of one function handed straight to the next, paths as
``str`` or ``Path``. Each test is a call a program would make that once failed with an internal
error or gave another result than the command for the same inputs and seed."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

from autocop_cli import sims
from autocop_cli.agent import load_qtable
from autocop_cli.learning import LearnParams, learn, learn_file, path_finder, read_adaptations
from autocop_cli.mining import mine_trace, read_options
from autocop_cli.record import record
from autocop_cli.runtime import atomic_policy, control
from autocop_cli.traces import read_trace

EXAMPLE = Path(__file__).resolve().parent.parent / "docs" / "examples" / "thermo.py"
SPEC = "thermo:Thermostat"


@pytest.fixture()
def thermo(tmp_path, monkeypatch):
    """The docs' example class, imported by the user's program from its own folder (not named
    to autocop by a spec): the class."""
    (tmp_path / "thermo.py").write_text(EXAMPLE.read_text())
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "path", [str(tmp_path), *sys.path])
    import thermo as module

    yield module.Thermostat
    sims.IMPORTED.pop(SPEC, None)
    sys.modules.pop("thermo", None)


def test_an_object_of_a_class_of_your_own_records_the_trace_its_spec_records(thermo, tmp_path):
    """``record(Thermostat(), ...)``: the object goes through as make() completes the class (it
    has no ``spec``: that was an AttributeError), and the trace is the one the spec records."""
    by_object = record(thermo(), tmp_path / "object.jsonl", episodes=20, seed=3)
    sims.IMPORTED.pop(SPEC)
    by_spec = record(sims.import_class(SPEC), tmp_path / "spec.jsonl", episodes=20, seed=3)
    assert by_object.sim == by_spec.sim == SPEC
    assert (tmp_path / "object.jsonl").read_bytes() == (tmp_path / "spec.jsonl").read_bytes()


def test_an_object_of_a_class_of_your_own_goes_through_learn_and_control(thermo, tmp_path):
    """The pipeline a program writes with its own objects in one process: the trace that record
    wrote names the class, and mine and learn_file resolve it (record registered the class); learn
    and control take objects of it, with no ``spec`` of their own."""
    record(thermo(), "t.jsonl", episodes=40, seed=0, qtable_out="q.json")
    mine_trace("t.jsonl", "options.yaml")
    learned = learn(read_options("options.yaml"), thermo(), LearnParams(episodes=40, seed=0, gate_rollouts=0))
    assert learned.adaptations
    by_file = learn_file("options.yaml", "adaptations.yaml", params=LearnParams(episodes=40, seed=0, gate_rollouts=0))
    assert by_file.adaptations == learned.adaptations  # the library's defaults are the paper's, as the file's here
    env = thermo()
    result = control(env, atomic_policy(env, load_qtable("q.json"), seed=1), None, episodes=5, seed=1)
    assert (result.sim, result.episodes) == (SPEC, 5)


def test_an_object_that_is_no_environment_is_one_error_line(thermo):
    """An object without the protocol, or Gymnasium's own environment object (which autocop
    adapts when it is named): one error line each, and nothing registered or written."""
    import gymnasium

    from autocop_cli.errors import AutocopError

    with pytest.raises(AutocopError, match="expected an environment, missing reset, step"):
        record(type("Robot", (), {"actions": ["go"]})(), "t.jsonl", steps=10)
    with pytest.raises(AutocopError, match=r"a Gymnasium environment object .*name it, sims.make\('gymnasium:ID'\)"):
        record(gymnasium.make("Taxi-v4"), "t.jsonl", steps=10)
    assert not any(spec.endswith(":Robot") or spec.startswith("gymnasium.") for spec in sims.IMPORTED)
    assert not Path("t.jsonl").exists()


def test_a_class_that_says_it_is_deterministic_is_replayed_once(tmp_path, monkeypatch):
    """``deterministic = True`` on a class of your own (docs/library.md): make() keeps it, and
    learning replays an option once to find its path (it was dropped by make's completion, and
    every option was replayed three times)."""
    (tmp_path / "one_way.py").write_text(
        "class Line:\n"
        "    actions = ['left', 'right']\n"
        "    deterministic = True\n"
        "    steps = 0\n"
        "    def reset(self, seed=None, state=None):\n"
        "        self.x = state[0] if state else 0\n"
        "        return (self.x,), {}\n"
        "    def step(self, action):\n"
        "        Line.steps += 1\n"
        "        self.x = min(4, self.x + 1)\n"
        "        return (self.x,), 1.0, self.x == 4, False, {}\n"
    )
    monkeypatch.syspath_prepend(str(tmp_path))
    try:
        env = sims.make(sims.import_class("one_way:Line"))
        assert env.deterministic is True
        find = path_finder(env)
        cls = sims.IMPORTED["one_way:Line"]
        cls.steps = 0
        assert find((0,), ("right", "right", "right")) == ((0,), (1,), (2,))
        assert cls.steps == 2  # one replay, to the state before the last action
    finally:
        sims.IMPORTED.pop("one_way:Line", None)
        sys.modules.pop("one_way", None)


def test_learn_takes_the_files_and_the_objects_the_other_functions_give(tmp_path, monkeypatch):
    """``learn(..., adaptations_in_force=read_adaptations(path) | path, start_from=path)``: what
    learn_file reads for its ``in_force``/``start_from`` files, learn now reads too (a TypeError,
    a ValueError and an AttributeError before), to the result learn_file gets from the files."""
    monkeypatch.chdir(tmp_path)
    record("warehouse", "w.jsonl", episodes=30, seed=0, qtable_out="q.json")
    mine_trace("w.jsonl", "options.yaml")
    params = LearnParams(episodes=20, seed=0, gate_rollouts=0)
    learn_file("options.yaml", "in_force.yaml", params=params)
    options = read_options("options.yaml")
    by_file = learn_file(Path("options.yaml"), "a.yaml", params=params, in_force=Path("in_force.yaml"), start_from="q.json")
    for in_force in ("in_force.yaml", Path("in_force.yaml"), read_adaptations("in_force.yaml")):
        for start in ("q.json", Path("q.json"), load_qtable("q.json")):
            result = learn(options, sims.make("warehouse"), by_file.params, adaptations_in_force=in_force, start_from=start)
            assert (result.qtable.atomic, result.adaptations) == (by_file.qtable.atomic, by_file.adaptations)


def test_online_takes_the_simulators_hyperparameters_as_the_command_does(tmp_path, monkeypatch):
    """``online(sim, ticks, hyperparams_file=...)`` learns with the file's hyperparameters and,
    where neither the file nor ``params`` gives one, the catalog's, as ``autocop online`` does:
    the same files for the same inputs and seed (the library's run took the paper's, the file
    being only an input of its provenance)."""
    from typer.testing import CliRunner

    from autocop_cli.cli import app
    from autocop_cli.online import OnlineParams, online

    monkeypatch.chdir(tmp_path)
    Path("h.yaml").write_text("warehouse:\n  hyperparams: {epsilon: 0.4, gamma: 0.9}\n")
    by_library = online("warehouse", 1500, out="library", hyperparams_file="h.yaml", params=OnlineParams(alpha=0.2))
    command = CliRunner().invoke(app, ["online", "--sim", "warehouse", "--ticks", "1500", "-o", "cli",
                                       "--hyperparams", "h.yaml", "--alpha", "0.2", "--quiet"])
    assert command.exit_code == 0, command.output
    header = read_trace("library/trace.jsonl")[0]
    chosen = {name: header.provenance["parameters"][name] for name in ("alpha", "gamma", "epsilon", "epsilon_exploit")}
    assert chosen == {"alpha": 0.2, "gamma": 0.9, "epsilon": 0.4, "epsilon_exploit": 0.001}
    for name in ("trace.jsonl", "options.yaml", "adaptations.yaml", "qtable.json"):
        assert Path("library", name).read_bytes() == Path("cli", name).read_bytes(), name
    assert by_library.ticks >= 1500


def test_codegen_takes_a_language_by_the_name_generate_takes():
    """``plan(source, "py", ...)`` and ``method_name(action, "rust")``: the name generate takes
    works for plan too (an AttributeError, 'str' has no 'literal'), and an unknown one is the
    error line generate gives (a KeyError from method_name)."""
    from autocop_cli.codegen import LANGUAGES, method_name, plan, read_source, render
    from autocop_cli.errors import AutocopError

    source = read_source(Path(__file__).resolve().parent.parent / "generated" / "driving" / "adaptations.yaml")
    assert render(plan(source, "js", {})) == render(plan(source, LANGUAGES["js"], {}))
    for call in (lambda: plan(source, "rust", {}), lambda: method_name("steer_left", "rust")):
        with pytest.raises(AutocopError, match="unknown language 'rust': expected one of py, js"):
            call()


def test_plan_only_takes_context_names_not_their_letters():
    """``plan(..., only="Context_10_0_4")`` took the string for a collection: it planned every
    context whose name is part of it (``"Context_1" in "Context_10_0_4"``), and a name no
    adaptation has was silently dropped."""
    from autocop_cli.codegen import plan, read_source
    from autocop_cli.errors import AutocopError

    source = read_source(Path(__file__).resolve().parent.parent / "generated" / "driving" / "adaptations.yaml")
    contexts = sorted(a.context for a in source.document.adaptations)
    one = plan(source, "py", {}, only=contexts[0])
    assert [module.context for module in one.modules] == [contexts[0]]
    assert plan(source, "py", {}, only=contexts[:2]).modules == plan(source, "py", {}, only=set(contexts[:2])).modules
    with pytest.raises(AutocopError, match="no adaptation has the context .Context_9_9_9. asked for"):
        plan(source, "py", {}, only=[contexts[0], "Context_9_9_9"])


@pytest.mark.parametrize(("action", "lang", "expected"), [
    ("steer-left", "py", "ASCII letters, digits and '_'"),
    ("class", "py", "not reserved in Python"),
    ("new", "js", "not reserved in JavaScript"),
])
def test_method_name_refuses_an_action_that_cannot_be_a_method(action, lang, expected):
    """``method_name("steer-left", "py")`` returned "steer-left", a method no agent can have;
    it now says what ``generate`` says of that action."""
    from autocop_cli.codegen import method_name
    from autocop_cli.errors import AutocopError

    with pytest.raises(AutocopError, match=f"action '{action}' cannot be a .* method: expected .*{expected}"):
        method_name(action, lang)
    assert method_name("steer_left", "js") == "steerLeft"


def test_what_a_function_warns_of_is_a_python_warning_unless_it_is_given_a_callback(tmp_path):
    """``read_trace`` warned of a gap through ``warnings.warn``, but ``mine_trace`` given no
    ``on_warning`` dropped it, and ``record`` said nothing of an action generated code cannot
    call: a program heard only what it asked for. Every callback now defaults to an
    ``AutocopWarning``; ``None`` hears nothing."""
    import warnings

    from autocop_cli.errors import AutocopWarning

    lines = (Path(__file__).resolve().parent.parent / "traces" / "warehouse.jsonl").read_text().splitlines(True)
    rows = [json.loads(line) for line in lines[1:400]]
    moved = next(i for i, row in enumerate(rows) if row["state"] != row["next_state"] and not row["done"])
    gappy = tmp_path / "gappy.jsonl"
    gappy.write_text("".join(lines[:moved + 1] + lines[moved + 2:400]))  # a move left out: a gap
    with pytest.warns(AutocopWarning, match="gap in the trace") as caught:
        mine_trace(gappy)
    # Shown at the program's own line that called autocop, not at a line of autocop's (as Python
    # shows every warning): it said autocop_cli/traces/reader.py before.
    assert [(w.filename, w.lineno) for w in caught] == [(__file__, sys._getframe().f_lineno - 3)]
    heard: list[str] = []
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        mine_trace(gappy, on_warning=heard.append)
        mine_trace(gappy, on_warning=None)
    assert len(heard) == 1 and "gap in the trace" in heard[0]

    class Named:
        actions = ["go-left", "stay"]

        def reset(self, seed=None, state=None):
            return (0,), {}

        def step(self, action):
            return (0,), 0.0, True, False, {}

    with pytest.warns(AutocopWarning, match="go-left"):
        record(Named(), tmp_path / "t.jsonl", steps=5)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        record(Named(), tmp_path / "u.jsonl", steps=5, on_problem=None)


def test_an_engine_not_entered_is_one_error_line(tmp_path):
    """``engine=parallel.engine(workers=2)``, as a reader of ``engine=: a parallel.engine(...)``
    would pass it: the context manager, not the engine it yields. One error line that says to
    enter it (an AttributeError, 'slots', deep in evaluate or mining) before any work."""
    from autocop_cli import parallel
    from autocop_cli.errors import AutocopError
    from autocop_cli.runtime.evaluate import evaluate

    repo = Path(__file__).resolve().parent.parent
    calls = (lambda: evaluate(None, repo / "generated" / "warehouse", seeds=2, episodes=1, engine=parallel.engine()),
             lambda: mine_trace(repo / "traces" / "warehouse.jsonl", tmp_path / "o.yaml", engine=parallel.engine()))
    for call in calls:
        with pytest.raises(AutocopError, match="enter it first: with parallel.engine"):
            call()
    assert not (tmp_path / "o.yaml").exists()


@pytest.mark.parametrize("spec, last, name", [("gymnasium:Taxi-v4", 5, "north"), ("driving", 4, "speed_up"),
                                              ("warehouse", 5, "north")])
def test_a_step_with_an_index_out_of_range_is_one_error_line(spec, last, name):
    """``env.step(9)``: the error a name out of the list gives. It was the Gymnasium
    environment's own KeyError; the driving simulator drove straight on, and the warehouse took
    9 for a dropoff and -1 for a move west."""
    from autocop_cli.errors import AutocopError

    env = sims.make(spec)
    env.reset(seed=0)
    for action in (last + 1, 9, -1):
        with pytest.raises(AutocopError, match=f"action index {action} out of range: expected 0..{last}"):
            env.step(action)
    env.step(1)
    env.step(name)  # a valid index and a name still step


def test_run_and_evaluate_given_an_environment_object_say_what_they_take():
    """run and evaluate rebuild the system from the Q-table, by name: an object says so and points
    at control (it was "learned on the simulator 'warehouse', not '<...WarehouseEnv object at 0x...>'")."""
    from autocop_cli.errors import AutocopError
    from autocop_cli.runtime import run
    from autocop_cli.runtime.evaluate import evaluate

    folder = Path(__file__).resolve().parent.parent / "generated" / "warehouse"
    for call in (lambda: run(sims.make("warehouse"), folder, episodes=1),
                 lambda: evaluate(sims.make("warehouse"), folder, seeds=2, episodes=1)):
        with pytest.raises(AutocopError, match=r"sim: expected the simulator's name .*got WarehouseEnv.*control\(\)"):
            call()


def test_the_library_s_errors_name_its_parameters_as_a_program_passes_them():
    """A program gets the parameter to pass (``decisions=N``), not the command's option
    (``--decisions N``, which the commands print: tests/test_cli.py); ``control`` called a bad
    ``decisions`` "steps"."""
    from autocop_cli.agent import QTable
    from autocop_cli.errors import AutocopError

    env, continuing = sims.make("warehouse"), sims.make("driving")
    policy, continuing_policy = (atomic_policy(e, QTable(e.actions), seed=0) for e in (env, continuing))
    for call, message in (
        (lambda: control(env, policy, None), r"give one budget: a number of decision points \(decisions=N\) or of episodes \(episodes=N\)\Z"),
        (lambda: control(env, policy, None, decisions=0), r"decisions: expected an integer >= 1, got 0\Z"),
        (lambda: control(continuing, continuing_policy, None, episodes=2), r"give a number of decision points \(decisions=N\)\Z"),
        (lambda: LearnParams(decisions=5, episodes=5).check(), r"of decisions \(decisions=N\) or of episodes \(episodes=N\), not both\Z"),
    ):
        with pytest.raises(AutocopError, match=message):
            call()
