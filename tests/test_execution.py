"""Interruptible options: the rule (autocop_cli.execution), the generated Python and JavaScript
that follow it, and the loops that run adaptations with it (control, learn)."""

from __future__ import annotations

import gc
import json
import random
import shutil
import subprocess
import warnings
from pathlib import Path

import pytest

from autocop_cli.agent import QTable
from autocop_cli.codegen import generate
from autocop_cli.errors import InputError
from autocop_cli.execution import NOT_WORTH_IT, STATE_CHANGED, run_steps, stop_reason
from autocop_cli.learning import Adaptation, LearnParams, learn, path_finder, read_adaptations, write_adaptations
from autocop_cli.mining import MineParams, Option, OptionSet, StateOptions
from autocop_cli.runtime import AdaptationRuntime, control, make_agent
from autocop_cli.runtime.control import atomic_policy
from autocop_cli.sims import make

ROOT = Path(__file__).resolve().parent.parent
ACTIONS = ("straight", "slow_down", "speed_up", "steer_left", "steer_right")


class Scripted:
    """A system whose state follows a script: the i-th action call sets ``state`` to
    ``script[i]``; ``worth`` (a list of answers, asked in order) is its value hook, if any."""

    actions = ACTIONS

    def __init__(self, start, script, worth=None, interruptible=True):
        self.state, self.script, self.calls = start, list(script), []
        self.interruptible = interruptible
        if worth is not None:
            answers = iter(worth)
            self.worth_continuing = lambda method: next(answers)

    def has_action(self, name):
        return name in self.actions

    def __getattr__(self, name):
        if name not in ACTIONS:
            raise AttributeError(name)

        def act():
            self.state = self.script[len(self.calls)] if len(self.calls) < len(self.script) else None
            self.calls.append(name)

        return act


def reference(case):
    """The rule read literally from the module docstring: (calls, stop or None)."""
    steps, script = case["steps"], [tuple(s) for s in case["script"]]
    worth = iter(case["worth"]) if case["worth"] is not None else None
    calls, state = [steps[0][1]], script[0]
    for k in range(1, len(steps)):
        expected = tuple(steps[k][0])
        if case["interruptible"]:
            if state != expected:
                return calls, (k, STATE_CHANGED)
            if worth is not None and not next(worth):
                return calls, (k, NOT_WORTH_IT)
        calls.append(steps[k][1])
        state = script[k] if k < len(script) else None
    return calls, None


def random_cases(count: int, seed: int = 14) -> list[dict]:
    rng = random.Random(seed)
    cases = []
    for _ in range(count):
        n = rng.randint(2, 7)
        path = [[rng.randint(0, 2), rng.randint(0, 1), rng.choice([1, 4])] for _ in range(n)]
        script = [list(p) for p in path[1:]]
        if rng.random() < 0.6:  # the world leaves the path at some step
            script[rng.randrange(len(script))][2] = 9
        worth = None if rng.random() < 0.5 else [rng.random() < 0.85 for _ in range(n)]
        cases.append({
            "steps": [[p, rng.choice(ACTIONS)] for p in path], "start": path[0], "script": script,
            "worth": worth, "interruptible": rng.random() < 0.8,
        })
    return cases


CASES = random_cases(200)


def test_the_library_rule_is_the_documented_one_on_random_paths():
    for case in CASES:
        steps = tuple((tuple(p), m) for p, m in case["steps"])
        agent = Scripted(tuple(case["start"]), [tuple(s) for s in case["script"]], case["worth"], case["interruptible"])
        stopped = run_steps(agent, steps)
        calls, expected = reference(case)
        assert agent.calls == calls
        assert (None if stopped is None else (stopped.step, stopped.reason)) == expected
        if stopped is not None:
            assert stopped.expected == steps[stopped.step][0] and stopped.observed == agent.state
        # open-loop: every step, whatever happens
        agent = Scripted(tuple(case["start"]), [tuple(s) for s in case["script"]], case["worth"])
        assert run_steps(agent, steps, interrupt=False) is None and len(agent.calls) == len(steps)


def test_stop_reason_compares_the_state_first_then_the_value():
    assert stop_reason((1, 2), (1, 2), 5.0, 5.5, 1.0) is None
    assert stop_reason((1, 2), (1, 3), 9.0, 5.5, 1.0) == STATE_CHANGED
    assert stop_reason((1, 2), (1, 2), 4.4, 5.5, 1.0) == NOT_WORTH_IT


def write_case_adaptations(path: Path, cases: list[dict]) -> None:
    """One adaptation per case, each in its own state, with the case's steps as its path."""
    adaptations = []
    for i, case in enumerate(cases):
        state = (100 + i, 0, 0)
        path_states = (state, *(tuple(p) for p, _ in case["steps"][1:]))
        adaptations.append(Adaptation(
            f"Context_{100 + i}_0_0", state, tuple(m for _, m in case["steps"]), 1.0, 1.0, 1, path_states,
        ))
    write_adaptations(path, adaptations, actions=ACTIONS, sim={"sim": "driving", "params": {}},
                      qtable=None, provenance={})


def test_generated_python_and_javascript_follow_the_library_on_random_paths(tmp_path):
    cases = CASES[:60]
    write_case_adaptations(tmp_path / "adaptations.yaml", cases)
    generate(tmp_path / "adaptations.yaml", "py", tmp_path / "py")
    generate(tmp_path / "adaptations.yaml", "js", tmp_path / "js")
    outcomes = []
    for i, case in enumerate(cases):
        state = (100 + i, 0, 0)
        agent = Scripted(state, [tuple(s) for s in case["script"]], case["worth"], case["interruptible"])
        runtime = AdaptationRuntime(tmp_path / "py", agent)
        adaptation = runtime.adaptations[state]
        with adaptation.context:
            stopped = agent.option()
        runtime.close()
        calls, expected = reference(case)
        assert agent.calls == calls
        assert (None if stopped is None else (stopped.step, stopped.reason)) == expected
        outcomes.append({"calls": [c.replace("_", "") for c in calls], "stop": expected})
    node = shutil.which("node")
    assert node is not None, "Node.js is needed for the JavaScript tests (see the README's Quick start)"
    script = """
const fs = require("fs");
const path = require("path");
const [folder, casesFile] = process.argv.slice(1);
const cases = JSON.parse(fs.readFileSync(casesFile, "utf8"));
const index = require(path.resolve(folder));
const out = cases.map((c, i) => {
  const module = index.modules.find((m) => m.STATE[0] === 100 + i);
  const agent = { calls: [], state: module.STATE, interruptible: c.interruptible };
  const worth = c.worth === null ? null : c.worth.slice();
  if (worth !== null) agent.worthContinuing = () => worth.shift();
  for (const action of ["straight", "slow_down", "speed_up", "steer_left", "steer_right"]) {
    const method = action.replace(/_([a-z])/g, (_, l) => l.toUpperCase());
    agent[method] = function () {
      this.state = agent.calls.length < c.script.length ? c.script[agent.calls.length] : null;
      agent.calls.push(method.toLowerCase());
    };
  }
  module.install(agent);
  module.context.activate();
  const stopped = agent.option();
  module.context.deactivate();
  return { calls: agent.calls, stop: stopped === undefined ? null : [stopped.step, stopped.reason] };
});
process.stdout.write(JSON.stringify(out));
"""
    (tmp_path / "cases.json").write_text(json.dumps(cases))
    ran = subprocess.run([node, "-e", script, str(tmp_path / "js"), str(tmp_path / "cases.json")],
                         capture_output=True, text=True, cwd=ROOT,
                         env={"NODE_PATH": str(ROOT / "node_modules"), "PATH": str(Path(node).parent)})
    assert ran.returncode == 0, ran.stderr
    expected = [{"calls": [c.lower() for c in o["calls"]], "stop": None if o["stop"] is None else list(o["stop"])}
                for o in outcomes]
    assert json.loads(ran.stdout) == expected


# What a host's agent may hold, and what each language does with it: the same outcome in both
# ("error": a TypeError naming the attribute; else the stop reason, or None when every step ran).
# "path" is the state the path expects, as the language holds a state (a tuple, an array).
SLIPS = [
    *[("interruptible", value, "error") for value in (0, 1, None, "", "no", [], {})],
    ("interruptible", True, "state"), ("interruptible", False, None),
    *[("worth", value, "error") for value in (True, 0, "yes")],
    ("worth", None, "state"),
    ("state", "path", None), ("state", None, "state"), ("state", "60,1,4", "error"), ("state", {}, "error"),
]


LANDINGS = {"path": (60, 1, 4), "off": (0, 0, 0)}


class Slip:
    """An agent on Context_60_0_1's two steps whose first step lands on ``state`` (``"path"``:
    the expected one; ``"off"`` for the interruptible and worth cases: off the path)."""

    def __init__(self, attribute, value):
        self.attribute, self.value, self.calls = attribute, value, []
        if attribute == "interruptible":
            self.interruptible = value
        if attribute == "worth":
            self.worth_continuing = value
        self.state = (60, 0, 1)

    def steer_left(self):
        self.calls.append("steer_left")
        landing = self.value if self.attribute == "state" else "off"
        self.state = LANDINGS.get(landing, landing) if isinstance(landing, str) else landing

    def steer_right(self):
        self.calls.append("steer_right")


def python_outcome(attribute, value):
    agent = Slip(attribute, value)
    try:
        stopped = run_steps(agent, (((60, 0, 1), "steer_left"), ((60, 1, 4), "steer_right")))
    except TypeError as exc:
        assert str(exc).startswith(f"agent.{'worth_continuing' if attribute == 'worth' else attribute} must be"), exc
        return "error"
    return None if stopped is None else stopped.reason


def test_python_and_javascript_take_an_agent_s_slips_alike():
    """A non-boolean interruptible (0, None, "no"), a value hook that is not a function, a state
    that is neither the language's sequence nor None: a TypeError in both languages, never a
    guess that differs between them (JavaScript used to watch the path on interruptible 0 where
    Python ran open-loop, and to ignore a hook that was not a function)."""
    assert [python_outcome(attribute, value) for attribute, value, _ in SLIPS] == [o for _, _, o in SLIPS]
    agent = Slip("state", "path")
    agent.state = [60, 0, 1]
    agent.steer_left = lambda: setattr(agent, "state", [60, 1, 4])
    with pytest.raises(TypeError, match=r"agent\.state must be a tuple .* got \[60, 1, 4\]"):
        run_steps(agent, (((60, 0, 1), "steer_left"), ((60, 1, 4), "steer_right")))
    node = shutil.which("node")
    assert node is not None, "Node.js is needed for the JavaScript tests (see the README's Quick start)"
    script = """
const { runSteps } = require(process.argv[1]);
const steps = [[[60, 0, 1], "steerLeft"], [[60, 1, 4], "steerRight"]];
const out = JSON.parse(process.argv[2]).map(([attribute, value]) => {
  const agent = { state: [60, 0, 1], steerRight() {} };
  if (attribute === "interruptible") agent.interruptible = value;
  if (attribute === "worth") agent.worthContinuing = value;
  const landing = attribute === "state" ? value : "off";
  agent.steerLeft = function () {
    this.state = landing === "path" ? [60, 1, 4] : landing === "off" ? [0, 0, 0] : landing;
  };
  try {
    const stopped = runSteps(agent, steps, true);
    return stopped === undefined ? null : stopped.reason;
  } catch (error) {
    const name = attribute === "worth" ? "worthContinuing" : attribute;
    return error instanceof TypeError && error.message.startsWith(`agent.${name} must be`) ? "error" : error.message;
  }
});
process.stdout.write(JSON.stringify(out));
"""
    steps_js = ROOT / "tests/js/fixtures/driving/js/steps.js"
    ran = subprocess.run([node, "-e", script, str(steps_js), json.dumps([[a, v] for a, v, _ in SLIPS])],
                         capture_output=True, text=True)
    assert ran.returncode == 0, ran.stderr
    assert json.loads(ran.stdout) == [o for _, _, o in SLIPS]


def test_an_action_or_value_hook_that_returns_an_awaitable_is_an_error_as_in_javascript():
    """An option runs its steps synchronously and reads the state right after each: an ``async
    def`` action would hand back a coroutine that never runs (the option then stopped, or in
    open loop ran nothing at all, with only a 'never awaited' warning), and an async value hook's
    coroutine is true. A TypeError naming the method, as steps.js throws for a promise
    (tests/js/embedding.test.js); the coroutine is closed, so no warning follows it."""
    steps = (((60, 0, 1), "steer_left"), ((60, 1, 4), "steer_right"))

    class Lanes:
        interruptible = True

        def __init__(self):
            self.state, self.calls = (60, 0, 1), []

        def steer_left(self):
            self.calls.append("steer_left")
            self.state = (60, 1, 4)

        def steer_right(self):
            self.calls.append("steer_right")

    async def later(self):
        self.calls.append("ran")

    for interruptible in (True, False):
        agent = Lanes()
        agent.interruptible = interruptible
        agent.steer_right = later.__get__(agent)
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # a coroutine left unawaited would warn when collected
            with pytest.raises(TypeError) as raised:
                run_steps(agent, steps)
            gc.collect()
        assert str(raised.value) == (
            "agent.steer_right() returned an awaitable: an option runs its steps one after the "
            "other, synchronously, and reads agent.state right after each; give the agent "
            "synchronous methods"
        )
        assert agent.calls == ["steer_left"]

    async def answer(method):
        return False

    agent = Lanes()
    agent.worth_continuing = answer
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(TypeError, match=r"^agent\.worth_continuing\('steer_right'\) returned an awaitable: "
                                            r"return True or False, synchronously$"):
            run_steps(agent, steps)
        gc.collect()
    assert agent.calls == ["steer_left"]


def test_a_hostile_state_in_a_path_is_refused_like_a_hostile_name(tmp_path):
    source = (ROOT / "tests/js/fixtures/driving/adaptations.yaml").read_text()
    hostile = source.replace("  - [50, 1, 4]\n", '  - [50, 1, "x\\"); os.system(1) #"]\n', 1)
    assert hostile != source
    (tmp_path / "adaptations.yaml").write_text(hostile)
    with pytest.raises(InputError, match=r"field 'adaptations\[0\]\.path\[2\]"):  # ([2]: a string where an integer was)
        read_adaptations(tmp_path / "adaptations.yaml")
    short = source.replace("  - [60, 1, 4]\n", "", 1)
    (tmp_path / "adaptations.yaml").write_text(short)
    with pytest.raises(InputError, match=r"path.*one state per step"):
        generate(tmp_path / "adaptations.yaml", "py", tmp_path / "py")
    assert not (tmp_path / "py").exists()


def test_a_file_without_paths_needs_no_interrupt(tmp_path):
    document = read_adaptations(ROOT / "tests/js/fixtures/warehouse/adaptations.yaml")
    write_adaptations(tmp_path / "adaptations.yaml", [a.__class__(**{**vars(a), "path": ()}) for a in document.adaptations],
                      actions=document.actions, sim=document.sim, qtable=None, provenance={})
    with pytest.raises(InputError, match="--no-interrupt"):
        generate(tmp_path / "adaptations.yaml", "py", tmp_path / "py")
    generate(tmp_path / "adaptations.yaml", "py", tmp_path / "py", interrupt=False)
    text = (tmp_path / "py" / "context_2_3_false.py").read_text()
    assert "(None, \"west\")," in text and "interrupt=False" in text


def driving_module(folder: Path, state: tuple, actions: tuple[str, ...], path: tuple) -> None:
    write_adaptations(folder / "adaptations.yaml", [Adaptation("Context_" + "_".join(map(str, state)), state, actions, 0.0, 0.0, 1, path)],
                      actions=ACTIONS, sim={"sim": "driving", "params": {}}, qtable=None, provenance={})
    generate(folder / "adaptations.yaml", "py", folder / "py")


def test_the_control_loop_counts_interruptions_and_where_violations_happen(tmp_path):
    env = make("driving")
    # a path no run follows: from (0, 0, 4) the option expects (99, 0, 4) before its second step
    driving_module(tmp_path, (0, 0, 4), ("speed_up",) * 3, ((0, 0, 4), (99, 0, 4), (20, 0, 4)))
    table = QTable(list(ACTIONS))
    figures = {}
    for interrupt in (True, False):
        runtime = AdaptationRuntime(tmp_path / "py", make_agent(env))
        result = control(env, atomic_policy(env, table, 1), runtime, decisions=300, seed=1, interrupt=interrupt)
        runtime.close()
        figures[interrupt] = result.figures()
        if interrupt:
            assert result.interruptions == result.adaptations > 0 and result.interrupted_at == {1: result.interruptions}
        else:
            assert result.interruptions == 0 and result.interrupted_at == {}
        total = figures[interrupt]
        assert total["crashes_in_adaptations"] + total["crashes_in_atomic"] == total["crashes"]
    assert figures[True]["interrupted_share"] == 1.0 and figures[False]["interrupted_share"] == 0.0


class Corridor:
    """A continuing task on a line: ``right`` moves one cell on (reward -1), ``stay`` stays
    (reward -2); the cell after 2 is 0 again."""

    spec, actions, episodic = "corridor", ["right", "stay"], False

    def __init__(self):
        self.cell = 0

    def reset(self, seed=None, state=None):
        self.cell = 0 if state is None else state[0]
        return (self.cell,), {}

    def step(self, action):
        if action in (0, "right"):
            self.cell = (self.cell + 1) % 3
            return (self.cell,), -1.0, False, False, {}
        return (self.cell,), -2.0, False, False, {}

    def is_goal(self, state):
        return False

    def goal_states(self):
        return []

    def describe(self):
        return {"sim": self.spec, "params": {}}

    @property
    def metrics(self):
        return {}


def test_an_interrupted_option_learns_from_the_ticks_it_ran():
    option = Option(("right", "right", "right"), 1, 100.0)  # valued high: chosen first
    options = OptionSet((StateOptions((0,), (option,)),), None, MineParams(), {})
    # the path expects (1,) then (9,): the second check fails, after two ticks
    params = LearnParams(decisions=1, epsilon=0.0, intra_option=False, match_options=False)
    result = learn(options, Corridor(), params, path_of=lambda state, actions: ((0,), (1,), (9,)))
    assert result.ticks == 2
    target = -1.0 + 0.6 * -1.0 + 0.6**2 * 0.0  # two rewards, then V((2,)) = 0
    assert result.qtable.options[(0,)][option.actions] == pytest.approx(100.0 + 0.1 * (target - 100.0))
    open_loop = learn(options, Corridor(), LearnParams(decisions=1, epsilon=0.0, intra_option=False,
                                                       match_options=False, interrupt=False),
                      path_of=lambda state, actions: ((0,), (1,), (9,)))
    assert open_loop.ticks == 3


def test_paths_come_from_the_replay_and_are_most_likely_where_the_outcome_is_random():
    find = path_finder(make("driving"))
    assert find((0, 0, 4), ("speed_up",) * 3) == ((0, 0, 4), (10, 0, 4), (20, 0, 4))
    pytest.importorskip("gymnasium")
    env = make("gymnasium:FrozenLake-v1")  # slippery: a move goes astray 2 times in 3
    start, _ = env.reset(seed=0)
    path = path_finder(env)(start, ("right", "right", "down"))
    assert len(path) == 3 and path[0] == start
    assert path == path_finder(make("gymnasium:FrozenLake-v1"))(start, ("right", "right", "down"))  # reproducible


def test_a_replay_that_says_it_is_deterministic_is_run_once_a_path(monkeypatch):
    """Three runs of a deterministic replay can only agree: a simulator that says so
    (``deterministic``: driving without traffic, the warehouse) is replayed once, and the path
    is the one three runs give."""
    from autocop_cli import learning

    assert make("driving", traffic=False).deterministic and make("warehouse").deterministic
    assert not make("driving").deterministic and make("driving", spawn_probability=0.0).deterministic
    scheduled = make("driving", traffic=False)
    scheduled.schedule_change(100, "traffic", True)
    assert not scheduled.deterministic  # a change may bring vehicles

    class Unsaid:
        """The driving replay, its runs counted, with or without saying it is deterministic."""

        def __init__(self, env, says):
            self.env, self.says, self.runs = env, says, 0

        def __getattr__(self, name):
            if name == "deterministic" and not self.says:
                raise AttributeError(name)
            return getattr(self.env, name)

        def reset(self, seed=None, state=None):
            self.runs += state is not None
            return self.env.reset(seed=seed, state=state)

    paths = {}
    for says in (True, False):
        replay = Unsaid(make("driving", traffic=False), says)
        monkeypatch.setattr(learning, "_replay_env", lambda env: replay)
        paths[says] = path_finder(make("driving"))((60, 0, 2), (0, 3, 2, 4))
        assert replay.runs == (1 if says else 3)
    assert paths[True] == paths[False] == ((60, 0, 2), (60, 0, 1), (60, 1, 4), (70, 1, 4))
