"""The online Auto-COP loop (issue 8): log, mine incrementally, learn, regenerate, hot-reload."""

from __future__ import annotations

import json
import signal
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from autocop_cli.cli import app
from autocop_cli.errors import AutocopError
from autocop_cli.learning import read_adaptations
from autocop_cli.naming import is_context_name
from autocop_cli.online import Change, OnlineParams, online, parse_change
from autocop_cli.runtime import AdaptationRuntime, make_agent
from autocop_cli.sims import make
from autocop_cli.traces import read_trace


def rows_of(trace: Path) -> list:
    header, batches = read_trace(trace)
    return [row for batch in batches for row in batch]


def events(result, kind: str | None = None) -> list:
    return [e for e in result.events if kind is None or e.kind == kind]


def window_rates(records, start: int, end: int) -> dict[str, float]:
    """Metrics per 1000 ticks over the batches that lie within ticks [start, end)."""
    counts: dict[str, float] = {}
    ticks = 0
    for record in records:
        if record.tick - record.ticks >= start and record.tick <= end:
            ticks += record.ticks
            for name, rate in record.rates.items():
                counts[name] = counts.get(name, 0.0) + rate * record.ticks / 1000
    assert ticks > 0.5 * (end - start)
    return {name: value * 1000 / ticks for name, value in counts.items()}


def test_driving_online_creates_adaptations_runs_them_and_nests_them(tmp_path: Path) -> None:
    result = online("driving", 20000, out=tmp_path / "out", seed=0)
    assert result.ticks >= 20000 and not result.interrupted
    assert events(result, "created") and result.executed > 100
    rows = rows_of(tmp_path / "out" / "trace.jsonl")
    # a row per decision (an option being tried is logged tick by tick), an executed
    # adaptation one row named after its context
    assert len(rows) >= result.decisions
    adapted = [r for r in rows if r.source.startswith("adaptation:")]
    assert len(adapted) == result.executed
    assert all(r.action == r.source.split(":", 1)[1] and is_context_name(r.action) for r in adapted)
    assert any(r.ticks > 1 for r in adapted)
    assert sum(r.ticks for r in rows) == result.ticks
    assert all(a.next_state == b.state for a, b in zip(rows, rows[1:]))  # no gap in the log
    # options within options: some adaptation's option runs another adaptation
    assert any(any(is_context_name(a) for a in e.new_actions) for e in events(result, "created"))
    # the folder holds exactly the adaptations in force, loadable by the project's runtime
    listed = read_adaptations(tmp_path / "out" / "adaptations.yaml").adaptations
    assert [(a.context, a.actions) for a in listed] == [(a.context, a.actions) for a in result.in_force]
    runtime = AdaptationRuntime(tmp_path / "out" / "py", make_agent(make("driving")))
    assert {a.name: a.actions for a in runtime.adaptations.values()} == {a.context: a.actions for a in listed}
    runtime.close()


def test_warehouse_online_creates_adaptations_and_delivers_with_them(tmp_path: Path) -> None:
    result = online("warehouse", 15000, out=tmp_path / "out", seed=1)
    assert events(result, "created") and result.executed > 100
    assert result.episodes > 100 and result.metrics["deliveries"] > 100
    rows = rows_of(tmp_path / "out" / "trace.jsonl")
    delivered_by_adaptation = [r for r in rows if r.source.startswith("adaptation:") and r.done]
    assert delivered_by_adaptation  # an adaptation ended an episode with its dropoff
    assert all(r.event == "dropoff" for r in delivered_by_adaptation)


def test_speed_limit_change_replaces_adaptations_and_recovers(tmp_path: Path) -> None:
    """60 -> 50 km/h at tick 20000. Rates are measured over the 10000 ticks before the change and
    the last 10000 ticks of the run, with the same exploration (epsilon 0.2) in both windows, so
    the exploration's share of wrong-lane and over-limit ticks is the same on both sides; a loop
    that kept the old adaptations would run over the new limit most of the time."""
    change = 20000
    result = online(
        "driving", 60000, out=tmp_path / "out", timeline=tmp_path / "timeline.jsonl",
        changes=[Change(change, "speed_limit", 50)], seed=0,
    )
    records = result.timeline
    assert {r.goal for r in records if r.tick <= change} == {((60, 0, 4),)}
    assert {r.goal for r in records if r.tick - r.ticks > change} == {((50, 0, 4),)}
    replaced_after = [e for r in records if r.tick - r.ticks >= change for e in r.events if e.kind == "replaced"]
    assert replaced_after
    before = window_rates(records, change - 10000, change)
    right_after = window_rates(records, change, change + 3000)
    recovered = window_rates(records, result.ticks - 10000, result.ticks)
    assert right_after["over_limit"] > 2 * before["over_limit"]  # the change did bite
    for metric in ("wrong_lane", "over_limit"):  # back to the old level or better
        assert recovered[metric] <= 1.2 * before[metric], (metric, before, recovered)
    lines = (tmp_path / "timeline.jsonl").read_text().splitlines()
    assert json.loads(lines[0])["schema"] == "autocop/timeline@1"
    assert json.loads(lines[-1])["summary"]["replaced"] == result.count("replaced")


def test_same_seed_same_files(tmp_path: Path) -> None:
    for name in ("a", "b"):
        online("driving", 4000, out=tmp_path / name, timeline=tmp_path / f"{name}.csv", seed=3,
               params=OnlineParams(batch_size=200))
    files = sorted(p.relative_to(tmp_path / "a") for p in (tmp_path / "a").rglob("*") if p.is_file())
    assert Path("trace.jsonl") in files and any(p.parent == Path("py") for p in files)
    for name in files:
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes(), name
    assert (tmp_path / "a.csv").read_bytes() == (tmp_path / "b.csv").read_bytes()


def test_a_loop_that_keeps_no_timeline_holds_no_record_of_its_batches(tmp_path: Path) -> None:
    """Each batch's record is about half a KB, and every checkpoint pickled them all: `autocop
    online` kept them all (77 MB after 10M ticks of driving, 63 MB without them:
    benchmarks/online_memory.py). With keep_timeline=False, what the command runs, none is kept:
    the run writes the same bytes, and on_batch still sees every batch. A run that kept none cannot be resumed with a timeline."""
    from autocop_cli.online import StopRequest, resume_online

    params = OnlineParams(batch_size=200)
    kept = online("driving", 6000, out=tmp_path / "kept", seed=3, params=params)
    seen: list = []
    stop = StopRequest()

    def ctrl_c_at_the_tenth(record) -> None:
        seen.append(record)
        stop.after_batch = len(seen) == 10

    lean = online("driving", 6000, out=tmp_path / "lean", seed=3, params=params, keep_timeline=False,
                  on_batch=ctrl_c_at_the_tenth, stop=stop)
    assert lean.interrupted and lean.timeline == () and lean.batches == 10
    with pytest.raises(AutocopError, match="started without a timeline, so the records of its batches were not kept"):
        resume_online(tmp_path / "lean", timeline=tmp_path / "t.jsonl")
    resumed = resume_online(tmp_path / "lean", on_batch=seen.append)
    assert resumed.timeline == () and resumed.batches == kept.batches == len(seen)
    assert seen == list(kept.timeline)
    files = sorted(p.relative_to(tmp_path / "kept") for p in (tmp_path / "kept").rglob("*") if p.is_file())
    assert [p for p in files if (tmp_path / "kept" / p).read_bytes() != (tmp_path / "lean" / p).read_bytes()] == []
    assert not (tmp_path / "t.jsonl").exists()


def test_an_adaptation_that_raises_is_withdrawn_and_the_loop_goes_on(tmp_path: Path) -> None:
    out = tmp_path / "out"
    sabotaged: list[str] = []
    problems: list[str] = []

    def sabotage(record) -> None:
        # once learning has settled a little, break the module of the overtaking adaptation
        path = out / "py" / "context_60_0_1.py"
        if sabotaged or record.batch < 10 or not path.exists():
            return
        text = path.read_text().replace(
            "    def option(self):\n", "    def option(self):\n        self.straight()\n        raise RuntimeError('sensor failure')\n"
        )
        path.write_text(text)  # the runtime reloads it at the end of the next batch
        sabotaged.append("Context_60_0_1")

    result = online("driving", 15000, out=out, seed=0, on_batch=sabotage, on_problem=problems.append)
    assert result.ticks >= 15000
    context = sabotaged[0]
    withdrawn = [e for e in events(result, "withdrawn") if e.context == context and "sensor failure" in e.reason]
    assert withdrawn and any(context in p and "sensor failure" in p for p in problems)
    assert all(a.actions != withdrawn[0].old_actions or a.context != context for a in result.in_force)
    rows = rows_of(out / "trace.jsonl")
    assert all(a.next_state == b.state for a, b in zip(rows, rows[1:]))


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM])
def test_ctrl_c_stops_at_the_end_of_the_batch_with_consistent_files(tmp_path: Path, signum: int) -> None:
    """Ctrl-C, and SIGTERM (what a service manager stops a service with, which killed the loop
    without its last checkpoint)."""
    out = tmp_path / "out"

    def interrupt(record) -> None:
        if record.batch == 5:
            signal.raise_signal(signum)

    result = online("driving", 50000, out=out, timeline=tmp_path / "t.jsonl", seed=0,
                    params=OnlineParams(batch_size=300), on_batch=interrupt)
    assert result.interrupted and result.batches == 6 and result.decisions == 6 * 300
    assert sum(r.ticks for r in rows_of(out / "trace.jsonl")) == result.ticks
    listed = read_adaptations(out / "adaptations.yaml").adaptations
    modules = sorted(p.name for p in (out / "py").glob("context_*.py"))
    assert modules == sorted(f"{a.context.lower()}.py" for a in listed)
    index = (out / "py" / "__init__.py").read_text()
    assert all(a.context.lower() in index for a in listed)
    assert json.loads((tmp_path / "t.jsonl").read_text().splitlines()[-1])["summary"]["interrupted"]


def test_parse_change() -> None:
    assert parse_change("20000:speed_limit=50") == Change(20000, "speed_limit", 50)
    assert parse_change("10:spawn_probability=0.3") == Change(10, "spawn_probability", 0.3)
    assert parse_change("5:traffic=false") == Change(5, "traffic", False)
    for bad in ("speed_limit=50", "x:speed_limit=50", "20000:speed_limit", "20000:=5", "-1:speed_limit=50"):
        with pytest.raises(AutocopError, match="expected TICK:PARAM=VALUE"):
            parse_change(bad)


def test_a_change_that_would_never_apply_or_is_given_twice_is_refused_before_the_run(tmp_path: Path) -> None:
    """A change past the run's last tick would be silently ignored, a second value of a
    parameter at one tick silently preferred: both are refused, and nothing is written."""
    out = tmp_path / "out"
    with pytest.raises(AutocopError, match=r"--change 1000:speed_limit: expected a tick before the run's end \(0\.\.999\), got 1000"):
        online("driving", 1000, out=out, changes=[Change(1000, "speed_limit", 50)])
    with pytest.raises(AutocopError, match="--change 500:speed_limit: given twice"):
        online("driving", 1000, out=out, changes=[Change(500, "speed_limit", 50), Change(500, "speed_limit", 40)])
    assert not out.exists()
    online("driving", 1000, out=out, changes=[Change(999, "speed_limit", 50), Change(999, "spawn_probability", 0.1)])
    assert json.loads((out / "manifest.json").read_text())["sim"] == "driving"  # what run checks its Q-table by


def test_cli_online_and_its_errors(tmp_path: Path) -> None:
    runner = CliRunner()
    out = tmp_path / "out"
    ok = runner.invoke(app, ["online", "--sim", "warehouse", "--steps", "3000", "--out", str(out),
                             "--timeline", str(tmp_path / "t.csv")])
    assert ok.exit_code == 0, ok.output
    assert "online warehouse: 30" in ok.output and "created" in ok.output
    lines = (tmp_path / "t.csv").read_text().splitlines()
    assert lines[0].startswith("# {") and lines[1].startswith("batch,tick,ticks,decisions")
    assert lines[-1].startswith("# summary {")
    for args, message in (
        (["--change", "soon:speed_limit=50"], "expected TICK:PARAM=VALUE"),
        (["--change", "100:speed_limit=55"], "speed_limit"),
        (["--timeline", str(tmp_path / "t.txt")], "expected a .jsonl or .csv"),
    ):
        bad = runner.invoke(app, ["online", "--sim", "driving", "--steps", "100", "--out", str(tmp_path / "x"), *args])
        assert bad.exit_code != 0
        assert message in str(bad.exception) or message in bad.output
    mine = tmp_path / "mine"
    (mine / "py").mkdir(parents=True)
    (mine / "py" / "keep.py").write_text("print('mine')\n")
    refused = runner.invoke(app, ["online", "--sim", "driving", "--steps", "100", "--out", str(mine)])
    assert refused.exit_code != 0 and (mine / "py" / "keep.py").exists()
    # it said the folder's __init__.py "lacks the mark", of a folder that has none
    assert "not generated by autocop (it has no __init__.py)" in str(refused.exception)


def test_generate_makes_open_loop_modules_of_an_online_run_without_interruption(tmp_path: Path) -> None:
    """online --no-interrupt finds no paths; its adaptations.yaml says the options ran open-loop,
    so `generate` of it needs no flag (it refused the file for its missing paths)."""
    runner = CliRunner()
    out = tmp_path / "out"
    ran = runner.invoke(app, ["online", "--sim", "warehouse", "--ticks", "20000", "--no-interrupt", "-q", "-o", str(out)])
    assert ran.exit_code == 0, ran.output
    document = read_adaptations(out / "adaptations.yaml")
    assert document.selection["interrupt"] is False and document.adaptations
    assert not any(a.path for a in document.adaptations)
    done = runner.invoke(app, ["generate", str(out / "adaptations.yaml"), "--lang", "js", "-o", str(tmp_path / "js"), "-q"])
    assert done.exit_code == 0, done.output
    modules = sorted((tmp_path / "js").glob("context_*.js"))
    assert len(modules) == len(document.adaptations)
    assert all("runSteps(this, STEPS, false)" in path.read_text() for path in modules)


def test_online_leaves_the_files_of_mine_and_learn_in_its_out_folder(tmp_path: Path) -> None:
    """`online -o .` in a folder holding `mine`'s and `learn`'s files (options.yaml,
    adaptations.yaml, qtable.json) replaced them without a word; they are not an online run's,
    so the run is refused, naming one, and the folder is left as it was. An earlier online run's
    folder is still taken over."""
    runner = CliRunner()
    project = tmp_path / "project"
    project.mkdir()
    for name in ("options.yaml", "adaptations.yaml", "qtable.json"):
        (project / name).write_text(f"mine: {name}\n")
    before = {p.name: p.read_bytes() for p in project.iterdir()}
    new_run = ["online", "--sim", "driving", "--ticks", "100", "-q", "-o"]
    refused = runner.invoke(app, [*new_run, str(project)])
    assert refused.exit_code == 1
    message = str(refused.exception) + refused.output
    assert "holds options.yaml, which an online run did not write" in message
    assert {p.name: p.read_bytes() for p in project.iterdir()} == before
    run = tmp_path / "run"
    for _ in range(2):  # a new run over an earlier online run's folder
        ok = runner.invoke(app, [*new_run, str(run)])
        assert ok.exit_code == 0, ok.output
    # ... but not inside its modules' folder (which has no manifest of its own): a run there
    # left the earlier run's py/ with files its manifest does not list, which run then refused
    modules = {p.name: p.read_bytes() for p in (run / "py").iterdir()}
    refused = runner.invoke(app, [*new_run, str(run / "py")])
    assert refused.exit_code == 1
    assert f"{run / 'py'}: a folder of generated modules" in str(refused.exception) + refused.output
    assert {p.name: p.read_bytes() for p in (run / "py").iterdir()} == modules


class _CoinEnv:
    """Five states, three actions, small integer rewards (ties are common): for the learning
    agent's bookkeeping."""

    actions = ("a", "b", "c")

    def __init__(self) -> None:
        import random

        self.random = random.Random(7)
        self.state = (0,)

    def reset(self, seed=None, state=None):
        self.state = (0,) if state is None else state
        return self.state, {}

    def step(self, index):
        self.state = (self.random.randrange(5),)
        reward = float(self.random.choice([-2, -1, -1, 0, 1]) + index)
        return self.state, reward, self.random.random() < 0.05, False, {}


def test_the_learning_agent_keeps_each_rows_max_exact() -> None:
    import random

    from autocop_cli.learning import QTable
    from autocop_cli.online import _LearningAgent

    env = _CoinEnv()
    table = QTable(list(env.actions))
    rows: dict = {}
    agent = make_agent(env, _LearningAgent, table, rows, 0.5, 0.9, 0.0)
    agent.reset(0)
    choose = random.Random(3)
    for _ in range(20_000):
        agent.act(choose.randrange(3))
        if agent.episode_over:
            agent.reset()
    assert len(rows) == 5
    for entry in rows.values():
        values = entry.values
        assert entry.best == max(values) == values[entry.best_at]
        assert entry.second == sorted(values)[-2]


def test_the_learning_agents_action_methods_learn_and_keep_the_tick_budget() -> None:
    """What generated code calls (``agent.a()``) is the learning tick, with the budget and the
    idle calls of every agent's action methods."""
    from autocop_cli.learning import QTable
    from autocop_cli.online import _LearningAgent
    from autocop_cli.runtime.actuator import OptionOverrun

    def learner(seed_env: _CoinEnv) -> tuple:
        table = QTable(list(seed_env.actions))
        agent = make_agent(seed_env, _LearningAgent, table, {}, 0.5, 0.9, 0.25)
        agent.reset(0)
        return agent, table

    by_method, methods_table = learner(_CoinEnv())
    by_index, index_table = learner(_CoinEnv())
    for i in range(300):
        for agent in (by_method, by_index):
            agent.begin_decision()
        getattr(by_method, "abc"[i % 3])()
        by_index.act(i % 3)
        for agent in (by_method, by_index):
            if agent.episode_over:
                agent.reset()
    assert by_method.ticks == by_index.ticks == 300
    assert methods_table.atomic == index_table.atomic and any(any(row) for row in methods_table.atomic.values())

    agent, _ = learner(_CoinEnv())
    agent.tick_budget = 3
    agent.begin_decision()
    for _ in range(3):
        agent.b()
    assert agent.decision_ticks == 3
    with pytest.raises(OptionOverrun, match="past its budget of 3 ticks"):
        agent.b()
    assert agent.ticks == 3  # the call past the budget did not tick

    agent.episode_over = True  # calls after the end of an episode do nothing, and are counted
    agent.begin_decision()
    for _ in range(3):
        agent.c()
    assert agent.ticks == 3 and agent.idle_calls == 3
    with pytest.raises(OptionOverrun, match="more than 3 actions after its episode ended"):
        agent.c()


# A user's own continuing task whose goal moves (docs/gymnasium.md, "Your own environment"; it
# implements schedule_change, so --change applies to it): a corridor of 8 cells, +5 a tick on
# the target cell, -1 elsewhere; a move fails one time in ten.
CORRIDOR = '''
import random


class MovingTarget:
    actions = ["left", "right", "stay"]
    episodic = False

    def __init__(self, target=6):
        self.original, self.target, self.changes = target, target, []
        self.rng, self.pos, self.t = random.Random(0), 0, 0
        self.metrics = {"on_target": 0}

    def describe(self):
        return {"sim": "corridor_goal:MovingTarget", "params": {"target": self.original},
                "schedule": [{"tick": t, "param": p, "value": v} for t, p, v in self.changes]}

    def schedule_change(self, tick, param, value):
        assert param == "target" and value in range(8)
        self.changes.append((tick, param, value))

    def reset(self, seed=None, state=None):
        if seed is not None:
            self.rng, self.t, self.target = random.Random(seed), 0, self.original
            self.metrics = {"on_target": 0}
        self.pos = 0 if state is None else state[0]
        return (self.pos,), {}

    def step(self, action):
        self.target = next((v for t, _, v in self.changes if t == self.t), self.target)
        move = 0 if self.rng.random() < 0.1 else (-1, 1, 0)[action]
        self.pos = min(7, max(0, self.pos + move))
        self.t += 1
        self.metrics["on_target"] += self.pos == self.target
        return (self.pos,), 5.0 if self.pos == self.target else -1.0, False, False, {}

    def is_goal(self, state):
        return state[0] == self.target

    def goal_states(self):
        return [(self.target,)]
'''


@pytest.fixture()
def moving_target(tmp_path, monkeypatch) -> str:
    from autocop_cli.sims import import_class

    (tmp_path / "corridor_goal.py").write_text(CORRIDOR)
    monkeypatch.setattr(sys, "path", [str(tmp_path), *sys.path])
    return import_class("corridor_goal:MovingTarget")


def _expanded(actions, in_force) -> list[str]:
    return [a for token in actions for a in (_expanded(in_force[token], in_force) if token in in_force else [token])]


def test_an_option_of_the_old_goal_leaves_with_its_value_once_out_of_force(tmp_path: Path, moving_target: str) -> None:
    """The target moves from cell 6 to cell 1. Options mined under the old goal are dropped with
    their values; the adaptations in force stay candidates until selection withdraws or replaces
    them, and then their old values go too: a value earned under the old goal, kept, would bring
    back (once the state's atomic values fall) an adaptation that walks away from the new target,
    on no evidence of the new environment."""
    out = tmp_path / "out"
    result = online(moving_target, 4000, out=out, seed=0, changes=[Change(2000, "target", 1)],
                    params=OnlineParams(batch_size=100))
    left = [e for r in result.timeline if r.tick - r.ticks >= 2000 for e in r.events if e.kind in ("withdrawn", "replaced")]
    assert left  # some adaptation of the old goal left force after the change
    in_force = {a.context: a.actions for a in read_adaptations(out / "adaptations.yaml").adaptations}
    table = json.loads((out / "qtable.json").read_text())
    for entry in table["states"]:
        cell = entry["state"][0]
        for option in entry["options"]:
            if in_force.get(f"Context_{cell}") == tuple(option["actions"]):
                continue
            # any option that reaches cell 1 from this cell has at least that many moves left
            assert _expanded(option["actions"], in_force).count("left") >= cell - 1, (cell, option)


def test_resume_refuses_the_flags_of_a_new_run_rather_than_ignoring_them(tmp_path: Path, monkeypatch) -> None:
    """A resumed run goes on with its own parameters: a flag that would change them (a seed, an
    exploration, a batch size...) is refused, naming it, and the folder stays resumable."""
    monkeypatch.setattr("autocop_cli.online.CHECKPOINT_SHARE", 1e9)  # a checkpoint every batch
    out = tmp_path / "out"

    def crash(record) -> None:
        if record.batch == 3:
            raise RuntimeError("killed")

    with pytest.raises(RuntimeError):
        online("warehouse", 3000, out=out, params=OnlineParams(batch_size=100), on_batch=crash, checkpoint_seconds=0)
    runner = CliRunner()
    before = (out / "resume.pickle").read_bytes()
    for flags, named in ((["--seed", "5"], "--seed"), (["--epsilon", "0.5"], "--epsilon"),
                         (["--batch-size", "7"], "--batch-size"), (["--no-interrupt"], "--no-interrupt"),
                         (["--decision-cost", "1"], "--decision-cost"), (["--goal", "x=terminated"], "--goal"),
                         (["--ticks", "10"], "--ticks")):
        refused = runner.invoke(app, ["online", "--resume", "-o", str(out), *flags])
        assert refused.exit_code != 0
        message = str(refused.exception) + refused.output
        assert f"not {named}" in message and "with its own parameters" in message, message
        assert (out / "resume.pickle").read_bytes() == before
    other = runner.invoke(app, ["online", "--resume", "-o", str(out), "--sim", "driving"])
    assert other.exit_code != 0 and "the run is of warehouse, not driving" in str(other.exception) + other.output
    done = runner.invoke(app, ["online", "--resume", "-o", str(out), "--sim", "warehouse", "--checkpoint-seconds", "5",
                               "--quiet"])
    assert done.exit_code == 0, done.output
    assert not (out / "resume.pickle").exists()


def test_a_gymnasium_run_checkpoints_and_resumes_to_the_files_of_a_run_never_stopped(tmp_path: Path, monkeypatch) -> None:
    """``online`` on a Gymnasium environment: its checkpoint pickles the adapter (its goal rules
    are closures and its infos read-only mappings, which pickle refused: every Gymnasium run was
    an internal error at its first checkpoint), and a run killed at a batch and resumed ends with
    the files of a run never killed."""
    from autocop_cli.online import resume_online

    monkeypatch.setattr("autocop_cli.online.CHECKPOINT_SHARE", 1e9)  # a checkpoint every batch
    whole = online("gymnasium:FrozenLake-v1", 800, out=tmp_path / "whole", params=OnlineParams(batch_size=50))

    def crash(record) -> None:
        if record.batch == 4:
            raise RuntimeError("killed")

    out = tmp_path / "resumed"
    with pytest.raises(RuntimeError):
        online("gymnasium:FrozenLake-v1", 800, out=out, params=OnlineParams(batch_size=50), on_batch=crash,
               checkpoint_seconds=0)
    resumed = resume_online(out)
    assert resumed.ticks == whole.ticks and resumed.metrics == whole.metrics
    for name in ("trace.jsonl", "options.yaml", "adaptations.yaml", "qtable.json", "manifest.json"):
        assert (out / name).read_bytes() == (tmp_path / "whole" / name).read_bytes(), name


def test_a_checkpoint_taken_while_other_threads_run_warns_nothing(tmp_path: Path, monkeypatch) -> None:
    """A checkpoint pickles the loop's state in a forked child. CPython 3.12 and later warn
    (DeprecationWarning) at a fork while the process has other threads, as it does when Rich's
    progress bar refreshes or a program runs the loop beside its own threads: the child starts
    none and ends by `os._exit`, so the warning says nothing of use and is not given."""
    import threading
    import warnings

    monkeypatch.setattr("autocop_cli.online.CHECKPOINT_SHARE", 1e9)  # a checkpoint every batch
    stop = threading.Event()
    other = threading.Thread(target=stop.wait)
    other.start()
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            online("warehouse", 300, out=tmp_path / "out", params=OnlineParams(batch_size=100), checkpoint_seconds=0)
    finally:
        stop.set()
        other.join()
    assert [str(w.message) for w in caught if issubclass(w.category, DeprecationWarning)] == []


def test_the_loops_rows_are_trace_rows_to_the_writer_and_the_miner() -> None:
    """Both read a row's fields by name: the loop's rows must have TraceRow's, in its order."""
    from autocop_cli.online import LoggedRow
    from autocop_cli.traces import TraceRow

    assert LoggedRow._fields[:len(TraceRow._fields)] == TraceRow._fields
