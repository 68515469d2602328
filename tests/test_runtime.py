"""The hot-loading runtime and the control loop (docs/commands/run.md), against hand-written modules."""

from __future__ import annotations

import os
import signal
import sys
import textwrap
import time
from pathlib import Path

import pytest

from autocop_cli import cop
from autocop_cli.agent import QTable, save_qtable
from autocop_cli.errors import AutocopError
from autocop_cli.runtime import AdaptationRuntime, control, make_agent
from autocop_cli.runtime.control import _FolderWatch, atomic_policy, find_qtable, module_folder, run, run_adaptation
from autocop_cli.sims import make


def write_module(
    folder: Path, state: tuple, actions: tuple[str, ...], *, extra: str = "", then: str = ""
) -> Path:
    """A module shaped like the generated ones (context, trait, STATE, ACTIONS, install);
    ``then`` is a statement the option runs after its actions."""
    name = "Context_" + "_".join(str(v).lower() for v in state)
    calls = "\n".join(f"        self.{a}()" for a in actions) + (f"\n        {then}" if then else "")
    text = textwrap.dedent(
        f"""\
        from autocop_cli.cop import Context, Trait

        STATE = {state!r}
        ACTIONS = {actions!r}
        context = Context({name!r}, state=STATE)


        class BA{name}(Trait):
            def option(self):
        {{calls}}


        trait = BA{name}


        def install(agent):
            context.adapt(agent, trait)
        """
    ).replace("{calls}", calls) + extra
    path = folder / f"{name.lower()}.py"
    path.write_text(text)
    return path


class Recorder:
    """A stand-in system: records the actions its adapted option calls."""

    actions = ("steer_left", "steer_right", "speed_up", "straight")

    def __init__(self) -> None:
        self.calls: list[str] = []

    def has_action(self, name: str) -> bool:
        return name in self.actions

    def __getattr__(self, name: str):
        if name in Recorder.actions:
            return lambda: self.calls.append(name)
        raise AttributeError(name)


def run_option(runtime: AdaptationRuntime, agent: Recorder, state: tuple) -> list[str]:
    agent.calls.clear()
    adaptation = runtime.adaptations[state]
    with adaptation.context:
        agent.option()
    return list(agent.calls)


def test_loads_each_module_and_maps_its_state(tmp_path):
    write_module(tmp_path, (60, 0, 1), ("steer_left", "steer_right"))
    write_module(tmp_path, (50, 0, 1), ("steer_left", "speed_up", "steer_right"))
    agent = Recorder()
    runtime = AdaptationRuntime(tmp_path, agent)
    assert sorted(runtime.adaptations) == [(50, 0, 1), (60, 0, 1)]
    assert runtime.adaptations[(60, 0, 1)].name == "Context_60_0_1"
    assert run_option(runtime, agent, (50, 0, 1)) == ["steer_left", "speed_up", "steer_right"]
    # Outside its context the variation is not in force.
    with pytest.raises(Exception):
        agent.option()
    runtime.close()


def test_changed_file_replaces_the_adaptation_and_leaves_no_module_behind(tmp_path):
    path = write_module(tmp_path, (60, 0, 1), ("steer_left", "steer_right"))
    agent = Recorder()
    runtime = AdaptationRuntime(tmp_path, agent)
    modules_before = set(sys.modules)
    write_module(tmp_path, (60, 0, 1), ("straight", "steer_left", "steer_right"))
    (event,) = runtime.refresh()
    assert (event.kind, event.context) == ("replaced", "Context_60_0_1")
    assert event.old_actions == ("steer_left", "steer_right")
    assert run_option(runtime, agent, (60, 0, 1)) == ["straight", "steer_left", "steer_right"]
    assert set(sys.modules) == modules_before
    # Same content rewritten: nothing reloads.
    path.write_text(path.read_text())
    assert runtime.refresh() == []
    runtime.close()


@pytest.mark.parametrize(
    "breakage, expected",
    [
        ("def broken(:\n", "line"),
        ("raise RuntimeError('boom')\n", "RuntimeError: boom"),
        ("ACTIONS = ('fly',)\n", "unknown action(s) fly"),
        ("del install\n", "no 'install'"),
        ("raise GeneratorExit('at import')\n", "GeneratorExit: at import"),
        ("class Boom(BaseException):\n    pass\nraise Boom('at import')\n", "Boom: at import"),
        ("def install(agent):\n    context.adapt(agent, trait)\n    raise GeneratorExit('in install')\n",
         "GeneratorExit: in install"),
    ],
)
def test_a_broken_module_is_reported_and_the_previous_version_stays(tmp_path, breakage, expected):
    write_module(tmp_path, (60, 0, 1), ("steer_left", "steer_right"))
    problems: list[str] = []
    agent = Recorder()
    runtime = AdaptationRuntime(tmp_path, agent, on_problem=problems.append)
    write_module(tmp_path, (60, 0, 1), ("speed_up",), extra=breakage)
    (event,) = runtime.refresh()
    assert event.kind == "failed"
    assert len(problems) == 1 and expected in problems[0] and "stays in force" in problems[0]
    assert run_option(runtime, agent, (60, 0, 1)) == ["steer_left", "steer_right"]
    # Reported once per broken version, not at every check.
    assert runtime.refresh() == [] and len(problems) == 1
    # Putting back the version in force changes nothing.
    path = write_module(tmp_path, (60, 0, 1), ("steer_left", "steer_right"))
    assert runtime.refresh() == [] and len(problems) == 1
    path.write_text(path.read_text() + breakage)
    assert [e.kind for e in runtime.refresh()] == ["failed"]
    # Fixing the file loads the fix.
    write_module(tmp_path, (60, 0, 1), ("speed_up", "steer_right"))
    assert [e.kind for e in runtime.refresh()] == ["replaced"]
    assert run_option(runtime, agent, (60, 0, 1)) == ["speed_up", "steer_right"]
    runtime.close()


def test_a_module_loaded_while_the_system_runs_is_held_to_the_shape_of_its_states(tmp_path):
    """run checks the folder's states against the simulator's when it starts; a module written
    later with a state of another width (or other kinds) loaded without a word, and never fired.
    It is refused, and the version in force stays."""
    write_module(tmp_path, (60, 0, 1), ("steer_left", "steer_right"))
    problems: list[str] = []
    agent = Recorder()
    runtime = AdaptationRuntime(tmp_path, agent, on_problem=problems.append)
    runtime.states_like = ((0, 0, 4), "the states of driving")
    write_module(tmp_path, (60, 0), ("speed_up",))
    write_module(tmp_path, (60, 0, True), ("speed_up",))
    events = runtime.refresh()
    assert sorted(e.kind for e in events) == ["failed", "failed"]
    assert sorted(problems) == [
        f"{tmp_path / 'context_60_0.py'}: cannot load: STATE [60, 0]: 2 values, but the states of driving have 3, "
        "like [0, 0, 4]",
        f"{tmp_path / 'context_60_0_true.py'}: cannot load: STATE [60, 0, true]: position 2 holds a boolean: true, "
        "but the states of driving hold an integer there, like [0, 0, 4]",
    ]
    assert list(runtime.adaptations) == [(60, 0, 1)]
    write_module(tmp_path, (60, 1, 2), ("speed_up",))
    assert [e.kind for e in runtime.refresh()] == ["loaded"]
    runtime.close()


def test_a_module_of_binary_bytes_is_reported_without_a_line_number(tmp_path):
    write_module(tmp_path, (60, 0, 1), ("steer_left", "steer_right"))
    problems: list[str] = []
    runtime = AdaptationRuntime(tmp_path, Recorder(), on_problem=problems.append)
    (tmp_path / "context_60_0_1.py").write_bytes(b"\xff\xfe\x00garbage")
    (event,) = runtime.refresh()
    assert event.kind == "failed" and event.message == "source code string cannot contain null bytes"
    assert problems == [f"{tmp_path / 'context_60_0_1.py'}: cannot load: source code string cannot "
                        "contain null bytes; Context_60_0_1 stays in force"]
    runtime.close()


def test_a_module_whose_steps_change_is_replaced_one_whose_text_alone_changes_is_reloaded(tmp_path):
    steps = "STEPS = (((60, 0, 1), 'steer_left'), ((60, 1, 4), 'steer_right'))\n"
    path = write_module(tmp_path, (60, 0, 1), ("steer_left", "steer_right"), extra=steps)
    runtime = AdaptationRuntime(tmp_path, Recorder())
    path.write_text("# a new header\n" + path.read_text())
    assert [e.kind for e in runtime.refresh()] == ["reloaded"]
    path.write_text(path.read_text().replace("(60, 1, 4)", "(60, 1, 3)"))  # another path, same actions
    assert [e.kind for e in runtime.refresh()] == ["replaced"]
    runtime.close()


@pytest.mark.parametrize(
    "install",
    [
        "def install(agent):\n    pass\n",  # adapts nothing
        "def install(agent):\n    context.adapt(agent, cop.Trait({'option': lambda self: None}))\n",  # another trait
        "def install(agent):\n    context.adapt(type(agent), trait)\n",  # the class, not the agent
        "def install(agent):\n    context.adapt(agent, trait)\n    raise ValueError('half done')\n",
    ],
    ids=["nothing", "another-trait", "the-class", "raises-after-adapting"],
)
def test_a_module_whose_install_does_not_adapt_the_agent_is_refused(tmp_path, install):
    """The runtime could not withdraw it: refused at load, the previous version kept, nothing
    of it left on the agent, and the runtime still replaces and closes."""
    write_module(tmp_path, (60, 0, 1), ("steer_left", "steer_right"))
    agent = Recorder()
    problems: list[str] = []
    runtime = AdaptationRuntime(tmp_path, agent, on_problem=problems.append)
    write_module(tmp_path, (60, 0, 1), ("straight",), extra="from autocop_cli import cop\n" + install)
    assert [e.kind for e in runtime.refresh()] == ["failed"]
    assert "stays in force" in problems[-1]
    assert run_option(runtime, agent, (60, 0, 1)) == ["steer_left", "steer_right"]
    context = runtime.adaptations[(60, 0, 1)].context
    with context:
        assert [link.context for link in cop.resolved_chain(agent, "option")] == [context]
    write_module(tmp_path, (60, 0, 1), ("speed_up",))
    assert [e.kind for e in runtime.refresh()] == ["replaced"]
    assert run_option(runtime, agent, (60, 0, 1)) == ["speed_up"]
    runtime.close()
    assert cop.resolved_chain(agent, "option") == []
    assert cop.resolved_chain(type(agent), "option") == []


def test_an_adaptation_that_undid_its_own_association_is_still_withdrawn(tmp_path):
    write_module(tmp_path, (60, 0, 1), ("steer_left",), then="context.unadapt(self, trait)")
    agent = Recorder()
    problems: list[str] = []
    runtime = AdaptationRuntime(tmp_path, agent, on_problem=problems.append)
    run_option(runtime, agent, (60, 0, 1))
    event = runtime.withdraw((60, 0, 1), "it raised")
    assert event.kind == "withdrawn" and runtime.adaptations == {}
    assert "withdrawn, but CopError" in problems[0]
    runtime.close()


def test_the_child_process_check_works_in_a_system_that_ignores_sigchld(tmp_path):
    """A daemon that sets SIGCHLD to SIG_IGN has its children reaped for it: the check's
    waitpid finds none, and must not take the system down."""
    write_module(tmp_path, (60, 0, 1), ("steer_left", "steer_right"))
    agent = Recorder()
    problems: list[str] = []
    runtime = AdaptationRuntime(tmp_path, agent, on_problem=problems.append, import_timeout=0.5)
    previous = signal.signal(signal.SIGCHLD, signal.SIG_IGN)
    try:
        write_module(tmp_path, (60, 0, 1), ("straight",))
        assert [e.kind for e in runtime.refresh()] == ["replaced"]
        write_module(tmp_path, (60, 0, 1), ("speed_up",), extra="while True:\n    pass\n")
        assert [e.kind for e in runtime.refresh()] == ["failed"]
        assert "did not finish within 0.5 s" in problems[-1]
    finally:
        signal.signal(signal.SIGCHLD, previous)
    assert run_option(runtime, agent, (60, 0, 1)) == ["straight"]
    runtime.close()


def test_a_module_that_hangs_at_import_does_not_defer_the_next_check(tmp_path):
    """The paced checks wait CHECK_SPACING times a check's cost, and the cost counted the wait
    for a child import that timed out: a module that hangs (5 s by default) deferred the next
    check, and the sight of its fix, by 100 s. The wait is not the check's cost."""
    write_module(tmp_path, (60, 0, 1), ("steer_left",))
    runtime = AdaptationRuntime(tmp_path, Recorder(), on_problem=lambda message: None, import_timeout=0.5)
    watch = _FolderWatch(runtime, paced=True)
    write_module(tmp_path, (60, 0, 1), ("speed_up",), extra="while True:\n    pass\n")
    reloads: list = []
    watch.check(reloads)
    assert [e.kind for e in reloads] == ["failed"] and runtime.child_seconds >= 0.5
    assert watch.not_before - time.perf_counter() < 0.5  # not 20 x 0.5 s
    assert runtime.refresh() == [] and runtime.child_seconds == 0.0  # unchanged: not imported again
    runtime.close()


def test_a_broken_new_module_warns_by_default(tmp_path):
    (tmp_path / "context_1.py").write_text("this is not python\n")
    with pytest.warns(UserWarning, match="context_1.py: cannot load"):
        runtime = AdaptationRuntime(tmp_path, Recorder())
    assert len(runtime) == 0


def test_a_removed_file_withdraws_its_adaptation(tmp_path):
    path = write_module(tmp_path, (60, 0, 1), ("steer_left", "steer_right"))
    agent = Recorder()
    runtime = AdaptationRuntime(tmp_path, agent)
    path.unlink()
    (event,) = runtime.refresh()
    assert (event.kind, event.context) == ("withdrawn", "Context_60_0_1")
    assert runtime.adaptations == {}
    assert cop.resolved_chain(agent, "option") == []


def test_a_refresh_of_named_files_checks_only_those(tmp_path):
    first = write_module(tmp_path, (60, 0, 1), ("steer_left", "steer_right"))
    second = write_module(tmp_path, (50, 0, 1), ("speed_up", "steer_right"))
    agent = Recorder()
    runtime = AdaptationRuntime(tmp_path, agent)
    write_module(tmp_path, (60, 0, 1), ("straight", "steer_right"))
    second.unlink()
    new = write_module(tmp_path, (40, 0, 1), ("speed_up", "speed_up"))
    (event,) = runtime.refresh([first.name])
    assert (event.kind, event.context) == ("replaced", "Context_60_0_1")
    assert sorted(runtime.adaptations) == [(50, 0, 1), (60, 0, 1)]  # the others: not looked at
    assert [(e.kind, e.context) for e in runtime.refresh([second.name, new.name, first.name])] == [
        ("withdrawn", "Context_50_0_1"), ("loaded", "Context_40_0_1"),
    ]
    assert sorted(runtime.adaptations) == [(40, 0, 1), (60, 0, 1)]
    assert runtime.refresh() == []  # the whole folder: nothing else changed
    runtime.close()


def test_two_modules_for_one_state_keep_the_first(tmp_path):
    write_module(tmp_path, (60, 0, 1), ("steer_left", "steer_right"))
    duplicate = tmp_path / "context_60_0_1_copy.py"
    duplicate.write_text((tmp_path / "context_60_0_1.py").read_text())
    problems: list[str] = []
    runtime = AdaptationRuntime(tmp_path, Recorder(), on_problem=problems.append)
    assert len(runtime) == 1 and "already has an adaptation" in problems[0]
    runtime.close()


@pytest.mark.parametrize("activation", ["global", "with"])
def test_a_module_whose_context_is_active_changes_only_once_it_ends(tmp_path, activation):
    """A system that activates a context while its state is sensed and checks the folder
    meanwhile keeps the variation it activated; the new file applies at the check after."""
    path = write_module(tmp_path, (60, 0, 1), ("steer_left", "steer_right"))
    agent = Recorder()
    runtime = AdaptationRuntime(tmp_path, agent)

    def while_active(body):  # the context of the state's adaptation in force, sensed
        sensed = runtime.adaptations[(60, 0, 1)]
        if activation == "global":
            sensed.context.activate()
            try:
                return body()
            finally:
                sensed.context.deactivate()
        with sensed.context:
            return body()

    def change_and_run():
        write_module(tmp_path, (60, 0, 1), ("straight",))
        assert runtime.refresh() == []
        agent.calls.clear()
        agent.option()
        return list(agent.calls)

    assert while_active(change_and_run) == ["steer_left", "steer_right"]
    assert [e.kind for e in runtime.refresh()] == ["replaced"]
    assert run_option(runtime, agent, (60, 0, 1)) == ["straight"]

    def remove_and_run():
        path.unlink()
        assert runtime.refresh() == [] and runtime.refresh() == []
        agent.calls.clear()
        agent.option()
        return list(agent.calls)

    assert while_active(remove_and_run) == ["straight"]
    assert [e.kind for e in runtime.refresh()] == ["withdrawn"]
    assert runtime.adaptations == {}
    runtime.close()


def test_a_module_moved_to_another_file_stays_in_force(tmp_path):
    path = write_module(tmp_path, (60, 0, 1), ("steer_left", "steer_right"))
    agent = Recorder()
    problems: list[str] = []
    runtime = AdaptationRuntime(tmp_path, agent, on_problem=problems.append)
    path.rename(tmp_path / "context_60_0_1_renamed.py")  # sorts after the old name
    assert [(e.kind, e.file) for e in runtime.refresh()] == [
        ("withdrawn", "context_60_0_1.py"), ("loaded", "context_60_0_1_renamed.py"),
    ]
    assert problems == []
    assert run_option(runtime, agent, (60, 0, 1)) == ["steer_left", "steer_right"]
    runtime.close()


def test_a_module_refused_for_a_taken_state_is_loaded_once_that_state_is_free(tmp_path):
    first = write_module(tmp_path, (60, 0, 1), ("steer_left", "steer_right"))
    (tmp_path / "context_60_0_1_copy.py").write_text(first.read_text().replace("'steer_right'", "'straight'")
                                                     .replace("self.steer_right()", "self.straight()"))
    agent = Recorder()
    problems: list[str] = []
    runtime = AdaptationRuntime(tmp_path, agent, on_problem=problems.append)
    assert len(problems) == 1 and "already has an adaptation, in context_60_0_1.py" in problems[0]
    assert runtime.refresh() == [] and len(problems) == 1  # reported once
    first.unlink()
    assert [(e.kind, e.file) for e in runtime.refresh()] == [
        ("withdrawn", "context_60_0_1.py"), ("loaded", "context_60_0_1_copy.py"),
    ]
    assert run_option(runtime, agent, (60, 0, 1)) == ["steer_left", "straight"]
    runtime.close()


def test_a_missing_folder_is_one_clear_error(tmp_path):
    with pytest.raises(AutocopError, match="no such folder"):
        AdaptationRuntime(tmp_path / "nope", Recorder())


def test_an_agent_that_cannot_hold_variations_is_one_error_and_a_missing_action_is_named_once(tmp_path):
    """A slotted agent without a __dict__ was one warning per module, each saying to adapt its
    class (which a generated module never does); an unknown action was named once per step."""
    write_module(tmp_path, (60, 0, 1), ("steer_left", "fly", "fly"))

    class Slotted:
        __slots__ = ("state",)

    with pytest.raises(AutocopError) as caught:
        AdaptationRuntime(tmp_path, Slotted())
    assert str(caught.value) == ("the agent (a Slotted object) has no __dict__: the adaptations are installed on the agent "
                                 "object itself (if its class has __slots__, add '__dict__' to them)")
    heard: list[str] = []
    AdaptationRuntime(tmp_path, Recorder(), on_problem=heard.append)
    assert len(heard) == 1 and heard[0].endswith(": cannot load: unknown action(s) fly for this agent")


# ---- the agent and the control loop ---------------------------------------------------------


def driving_policy(env, seed: int = 0, **overrides: str):
    """A hand-written atomic policy (as a Q-table): reach 60 km/h in lane 0, overtake from
    (60, 0, 1), steer back once past; ``overrides`` maps "60_0_2"-style states to actions."""
    table = QTable(list(env.actions))
    for speed in range(0, 90, 10):
        for lane in (0, 1):
            for proximity in (1, 2, 3, 4):
                if lane == 1:
                    action = "steer_right" if proximity == 4 else "straight"
                elif speed != 60:
                    action = "speed_up" if speed < 60 else "slow_down"
                else:
                    action = "steer_left" if proximity == 1 else "straight"
                action = overrides.get(f"{speed}_{lane}_{proximity}", action)
                table.atomic[(speed, lane, proximity)] = [float(a == action) for a in env.actions]
    return table, atomic_policy(env, table, seed)


def test_agent_methods_are_the_simulator_actions_one_tick_each():
    env = make("driving", traffic=False)
    agent = make_agent(env)
    agent.reset(seed=0)
    assert agent.state == (0, 0, 4)
    agent.begin_decision()
    agent.speed_up()
    agent.steer_left()
    assert (agent.state, agent.decision_ticks, agent.ticks) == ((10, 1, 4), 2, 2)
    assert agent.has_action("steer_left") and not agent.has_action("fly")


def test_an_option_that_ends_the_episode_stops_there():
    env = make("warehouse", start=[4, 1], packages=[[4, 1]])
    agent = make_agent(env)
    agent.reset(seed=0)
    agent.begin_decision()
    agent.pickup()
    agent.dropoff()  # delivered: the episode terminates
    agent.north()
    assert agent.episode_over and agent.terminated and agent.decision_ticks == 2
    assert agent.decision_event == "dropoff" and agent.decision_reward == 30


def test_control_loop_runs_adaptations_through_the_cop_runtime(tmp_path):
    env = make("driving")
    write_module(tmp_path, (60, 0, 2), ("straight", "steer_left", "steer_right"))
    agent = make_agent(env)
    runtime = AdaptationRuntime(tmp_path, agent)
    context = runtime.adaptations[(60, 0, 2)].context
    seen_active = []
    original = type(agent).steer_left

    def spy(self):
        seen_active.append([c.context.name for c in cop.active_contexts()])
        original(self)

    type(agent).steer_left = spy
    try:
        _, policy = driving_policy(env)
        decisions = []
        result = control(env, policy, runtime, decisions=400, seed=3, on_decision=decisions.append)
    finally:
        type(agent).steer_left = original
        runtime.close()
    adapted = [d for d in decisions if d.source == "adaptation:Context_60_0_2"]
    assert result.adaptations == len(adapted) > 0
    assert all(d.action == "Context_60_0_2" and d.ticks == 3 for d in adapted)
    assert result.ticks == sum(d.ticks for d in decisions) == 400 + 2 * len(adapted)
    # Every steer_left inside the option ran while the adaptation's context was active.
    assert ["Context_60_0_2"] in seen_active
    assert not context.is_active


def test_running_loop_picks_up_a_regenerated_module(tmp_path):
    env = make("driving")
    agent = make_agent(env)
    runtime = AdaptationRuntime(tmp_path, agent)  # empty at first: atomic only
    _, policy = driving_policy(env)
    sources = []

    def on_decision(decision):
        sources.append(decision.source)
        if len(sources) == 200:  # regenerated while the loop runs
            write_module(tmp_path, (60, 0, 2), ("straight", "steer_left", "steer_right"))

    result = control(env, policy, runtime, decisions=600, seed=1, check_every=10, on_decision=on_decision)
    runtime.close()
    assert "adaptation:Context_60_0_2" not in sources[:210]
    assert "adaptation:Context_60_0_2" in sources[210:]
    assert [e.kind for e in result.reloads] == ["loaded"]


def test_the_default_check_waits_twenty_times_its_cost_and_a_period_given_is_kept(tmp_path, monkeypatch):
    """A check stats every module: with 18,000 of them, 150 ms every 500 decisions made a run ten
    times slower. By default a check now waits, after the one before, twenty times what that
    one cost; ``check_every`` given is kept exactly."""
    import time

    env = make("driving")
    runtime = AdaptationRuntime(tmp_path, make_agent(env))
    _, policy = driving_policy(env)
    checks = []

    def slow_check(names=None):  # what a check of a very large folder costs
        checks.append(names)
        time.sleep(0.05)
        return []

    monkeypatch.setattr(runtime, "refresh", slow_check)
    control(env, policy, runtime, decisions=5000, seed=1, check_every=500)
    assert len(checks) == 10
    checks.clear()
    result = control(env, policy, runtime, decisions=5000, seed=1)  # 5000 decisions take far less than 1 s
    runtime.close()
    assert len(checks) == 1 and result.decisions == 5000


@pytest.mark.parametrize(
    "raised, reported",
    [
        ("RuntimeError('boom')", "RuntimeError: boom"),
        ("GeneratorExit('boom')", "GeneratorExit: boom"),  # a BaseException, not an Exception
        ("type('Boom', (BaseException,), {})('boom')", "Boom: boom"),
    ],
)
def test_an_adaptation_that_raises_is_withdrawn_and_the_loop_goes_on(tmp_path, raised, reported):
    env = make("driving")
    write_module(tmp_path, (60, 0, 2), ("straight",), then=f"raise {raised}")
    problems: list[str] = []
    runtime = AdaptationRuntime(tmp_path, make_agent(env), on_problem=problems.append)
    _, policy = driving_policy(env)
    result = control(env, policy, runtime, decisions=300, seed=1)
    assert result.decisions == 300 and result.adaptations >= 1
    assert runtime.adaptations == {} and f"withdrawn: {reported}" in problems[0]
    assert [e.kind for e in result.reloads] == ["withdrawn"]


def test_qtable_is_found_beside_the_generated_folder(tmp_path):
    (tmp_path / "py").mkdir()
    save_qtable(tmp_path / "qtable.json", QTable(["a"]))
    assert module_folder(tmp_path) == tmp_path / "py"
    assert find_qtable(tmp_path / "py") == tmp_path / "qtable.json"
    assert find_qtable(tmp_path) == tmp_path / "qtable.json"
    elsewhere = tmp_path / "py" / "other"
    elsewhere.mkdir()
    with pytest.raises(AutocopError, match="--qtable"):
        find_qtable(elsewhere)


def test_run_is_reproducible_from_its_seed(tmp_path):
    env = make("driving")
    table, _ = driving_policy(env)
    save_qtable(tmp_path / "qtable.json", table, sim=env.describe())
    (tmp_path / "py").mkdir()
    write_module(tmp_path / "py", (60, 0, 2), ("straight", "steer_left", "steer_right"))
    first = run("driving", tmp_path, decisions=500, seed=7)
    second = run("driving", tmp_path, decisions=500, seed=7)
    assert first == second and first.adaptations > 0
    atomic = run("driving", None, decisions=500, seed=7, qtable=tmp_path / "qtable.json")
    assert atomic.adaptations == 0 and atomic.ticks == 500


def test_regenerating_the_folder_with_autocop_generate_replaces_what_changed(tmp_path):
    """The real producer: `generate` swaps the whole folder atomically while the runtime runs."""
    from autocop_cli.codegen import generate
    from autocop_cli.fileio import provenance
    from autocop_cli.learning import Adaptation, path_finder, write_adaptations

    env = make("driving")
    source = tmp_path / "adaptations.yaml"
    path = path_finder(env)

    def regenerate(overtake_60_0_2: tuple[str, ...]) -> None:
        overtake_60_0_1 = ("steer_left", "steer_right")
        adaptations = [
            Adaptation("Context_60_0_1", (60, 0, 1), overtake_60_0_1, 5.0, 5.0, 10,
                       path((60, 0, 1), overtake_60_0_1)),
            Adaptation("Context_60_0_2", (60, 0, 2), overtake_60_0_2, 3.0, 3.0, 10,
                       path((60, 0, 2), overtake_60_0_2)),
        ]
        write_adaptations(source, adaptations, actions=env.actions, sim=env.describe(),
                          qtable="qtable.json", provenance=provenance("test"))
        generate(source, "py", tmp_path / "py")

    regenerate(("steer_right", "steer_left", "steer_right"))
    agent = make_agent(env)
    runtime = AdaptationRuntime(tmp_path / "py", agent)
    assert runtime.adaptations[(60, 0, 2)].actions == ("steer_right", "steer_left", "steer_right")
    regenerate(("straight", "steer_left", "steer_right"))
    events = runtime.refresh()
    # Every file's header names the new adaptations.yaml; only one option changed.
    assert [(e.kind, e.context) for e in events] == [("reloaded", "Context_60_0_1"), ("replaced", "Context_60_0_2")]
    agent.reset(seed=0, state=(60, 0, 2))
    with runtime.adaptations[(60, 0, 2)].context:
        agent.option()
    assert agent.state == (60, 0, 4)
    runtime.close()


def test_a_folder_swapped_in_the_middle_of_a_check_is_never_half_taken(tmp_path, monkeypatch):
    """`generate` exchanges the whole folder: a check that lists the old folder and reads the
    new one's files must not leave the system with some modules of each generation."""
    folder, staged = tmp_path / "py", tmp_path / "staged"
    folder.mkdir()
    staged.mkdir()
    write_module(folder, (60, 0, 1), ("steer_left", "steer_right"))
    write_module(folder, (50, 0, 1), ("speed_up",))
    write_module(staged, (60, 0, 1), ("straight",))
    write_module(staged, (40, 0, 1), ("steer_left",))
    agent = Recorder()
    runtime = AdaptationRuntime(folder, agent)
    stat = os.stat
    swapped = []

    def swapping_stat(path, *args, **kwargs):  # the exchange lands after the listing
        if not swapped:
            swapped.append(True)
            folder.rename(tmp_path / "old")
            staged.rename(folder)
        return stat(path, *args, **kwargs)

    monkeypatch.setattr(os, "stat", swapping_stat)
    runtime.refresh()
    monkeypatch.setattr(os, "stat", stat)
    generations = ({(60, 0, 1): ["steer_left", "steer_right"], (50, 0, 1): ["speed_up"]},
                   {(60, 0, 1): ["straight"], (40, 0, 1): ["steer_left"]})
    in_force = {state: run_option(runtime, agent, state) for state in runtime.adaptations}
    assert in_force in generations
    runtime.refresh()
    assert {state: run_option(runtime, agent, state) for state in runtime.adaptations} == generations[1]
    runtime.close()


def test_modules_as_their_manifest_names_them_skip_the_child_process_check_an_edited_one_does_not(tmp_path, monkeypatch):
    import shutil

    from autocop_cli.runtime import loader

    checked: list[list[str]] = []
    real = loader._import_in_child

    def recorded(modules, timeout):
        checked.append(sorted(Path(path).name for path, _ in modules))
        return real(modules, timeout)

    monkeypatch.setattr(loader, "_import_in_child", recorded)
    folder = tmp_path / "py"
    shutil.copytree(Path(__file__).resolve().parent.parent / "generated" / "driving" / "py", folder)
    runtime = AdaptationRuntime(folder, make_agent(make("driving")))
    assert len(runtime) == 16 and checked == [[]]  # autocop generate's own modules: none checked
    module = folder / "context_60_0_1.py"
    module.write_text(module.read_text().replace("Learned value", "Edited: learned value"))
    runtime.refresh()
    assert checked[-1] == ["context_60_0_1.py"]  # an edited module is checked in a child first
    assert runtime.adaptations[(60, 0, 1)].module.__doc__.count("Edited") == 1


def test_opening_a_generated_folder_reads_each_module_once_and_adapts_the_agent_once(tmp_path, monkeypatch):
    """The manifest is checked against the bytes the loader read and executes (no module is
    hashed twice), and the install check adapts nothing again (docs/benchmarks.md "Many
    adaptations": both were a share of loading 18,000 modules)."""
    import shutil

    from autocop_cli import fileio
    from autocop_cli.runtime import loader

    folder = tmp_path / "py"
    shutil.copytree(Path(__file__).resolve().parent.parent / "generated" / "driving" / "py", folder)
    modules = sorted(p.name for p in folder.glob("context_*.py"))
    read, hashed, changes = [], [], []
    real_read, real_hash = loader._read_regular, fileio.sha256_file
    monkeypatch.setattr(loader, "_read_regular", lambda path: read.append(Path(path).name) or real_read(path))
    monkeypatch.setattr(fileio, "sha256_file", lambda path: hashed.append(Path(path).name) or real_hash(path))
    for name in ("adapt", "unadapt"):
        real = getattr(cop.Context, name)
        monkeypatch.setattr(cop.Context, name, lambda self, *args, real=real, name=name: changes.append(name) or real(self, *args))
    runtime = AdaptationRuntime(folder, make_agent(make("driving")))
    assert len(runtime) == 16
    assert read == modules and hashed == ["__init__.py"]  # (the index: in the manifest, not loaded)
    assert changes == ["adapt"] * 16
    runtime.close()


def test_a_folder_is_opened_with_the_bytes_its_manifest_names_even_when_edited_meanwhile(tmp_path, monkeypatch):
    """A module edited while the folder is being opened: what runs is what the manifest names
    (the very bytes checked), and the edit is a hand edit the next check loads."""
    import shutil

    from autocop_cli.runtime import loader

    folder = tmp_path / "py"
    shutil.copytree(Path(__file__).resolve().parent.parent / "generated" / "driving" / "py", folder)
    module = folder / "context_60_0_1.py"
    real = loader.check_manifest

    def checked_then_edited(*args, **kwargs):
        generation = real(*args, **kwargs)
        if "Edited" not in module.read_text():
            module.write_text(module.read_text().replace("Learned value", "Edited: learned value"))
        return generation

    monkeypatch.setattr(loader, "check_manifest", checked_then_edited)
    runtime = AdaptationRuntime(folder, make_agent(make("driving")))
    assert "Edited" not in runtime.adaptations[(60, 0, 1)].module.__doc__
    assert [(e.kind, e.file) for e in runtime.refresh()] == [("reloaded", "context_60_0_1.py")]
    assert "Edited" in runtime.adaptations[(60, 0, 1)].module.__doc__
    runtime.close()


def test_a_folder_that_is_not_one_generation_is_one_error_and_no_warning(tmp_path):
    """What the loader finds wrong with the entries of a folder it refuses whole is not told
    beside the error (the manifest is checked after the modules are read)."""
    import shutil

    folder = tmp_path / "py"
    shutil.copytree(Path(__file__).resolve().parent.parent / "generated" / "driving" / "py", folder)
    module = folder / "context_60_0_1.py"
    module.write_text(module.read_text() + "# edited\n")
    os.mkfifo(folder / "context_99_0_1.py")  # skipped by the loader, and in no manifest
    problems: list[str] = []
    with pytest.raises(AutocopError, match="context_60_0_1.py: its content is not the one the manifest names"):
        AdaptationRuntime(folder, Recorder(), on_problem=problems.append)
    assert problems == []
    module.write_text(module.read_text().replace("# edited\n", ""))
    with pytest.raises(AutocopError, match="context_99_0_1.py: not in"):
        AdaptationRuntime(folder, Recorder(), on_problem=problems.append)
    assert problems == []


def test_a_module_whose_context_is_of_another_kind_is_checked_by_withdrawing_it_once(tmp_path):
    """A context that is not a ``cop.Context`` (one that wraps it) has no ``adapts``: its
    install is checked as withdrawing it will do, and a module that adapts nothing is refused."""
    wrapper = textwrap.dedent(
        """\
        class Wrapped:
            def __init__(self, inner):
                self.inner, self.name = inner, inner.name

            def __getattr__(self, name):
                return getattr(self.inner, name)


        context = Wrapped(context)
        """
    )
    write_module(tmp_path, (60, 0, 1), ("steer_left",), extra=wrapper)
    write_module(tmp_path, (70, 0, 1), ("steer_left",), extra=wrapper + "install = lambda agent: None\n")
    agent = Recorder()
    problems: list[str] = []
    runtime = AdaptationRuntime(tmp_path, agent, on_problem=problems.append)
    assert list(runtime.adaptations) == [(60, 0, 1)]
    assert run_adaptation(runtime.adaptations[(60, 0, 1)], agent) is None and agent.calls == ["steer_left"]
    assert len(problems) == 1 and "install(agent) did not adapt the agent with its trait in its context (" in problems[0]
    runtime.close()
    assert cop.resolved_chain(agent, "option") == []


def test_a_check_of_a_large_folder_reads_only_the_files_that_changed(tmp_path, monkeypatch):
    """A check looks at every file of the folder (one stat each, through the folder it opened),
    reads none that is unchanged, and finds an edit in place and a removal among many modules."""
    from autocop_cli.runtime import loader

    states = [(speed, lane, 1) for speed in range(0, 100, 10) for lane in range(20)]
    for state in states:
        write_module(tmp_path, state, ("steer_left",))
    agent = Recorder()
    runtime = AdaptationRuntime(tmp_path, agent)
    assert len(runtime) == len(states)
    read = []
    real_read = loader._read_regular
    monkeypatch.setattr(loader, "_read_regular", lambda path: read.append(Path(path).name) or real_read(path))
    assert runtime.refresh() == [] and read == []
    edited = write_module(tmp_path, (50, 3, 1), ("speed_up", "steer_right"))  # in place: same name
    (tmp_path / "context_90_19_1.py").unlink()
    events = runtime.refresh()
    assert [(e.kind, e.context) for e in events] == [("withdrawn", "Context_90_19_1"), ("replaced", "Context_50_3_1")]
    assert read == [edited.name]
    assert run_option(runtime, agent, (50, 3, 1)) == ["speed_up", "steer_right"]
    assert (90, 19, 1) not in runtime.adaptations and len(runtime) == len(states) - 1
    runtime.close()


def test_a_folder_generated_for_another_simulator_than_the_qtable_is_refused(tmp_path, capsys):
    """A wrong --qtable ran the atomic policy of the other simulator with every module refused
    as warnings (exit 0), and where the two simulators share their actions and the shape of
    their states (FrozenLake and CliffWalking) the modules ran on the wrong one unnoticed. The
    manifest now names the simulator, and run and evaluate compare it with the Q-table's."""
    import json
    import shutil

    from test_user_environment import autocop

    root = Path(__file__).resolve().parent.parent
    folder = tmp_path / "driving"
    shutil.copytree(root / "generated" / "driving", folder)
    manifest = json.loads((folder / "py" / "manifest.json").read_text())
    assert manifest["sim"] == "driving"
    wrong = root / "generated" / "warehouse" / "qtable.json"
    expected = (f"error: {folder / 'py'}: generated for the simulator 'driving' (its manifest.json), but the Q-table "
                f"{wrong} was learned on 'warehouse': give the one learned with these adaptations (--qtable)\n")
    for command in (("run", "--decisions", "10"), ("evaluate", "--seeds", "2", "--decisions", "10")):
        status, err = autocop(capsys, *command, "--adaptations", str(folder), "--qtable", str(wrong))
        assert (status, err) == (1, expected), command
    assert run(None, folder, decisions=10).decisions == 10  # its own Q-table: it runs

    # A manifest written before it named the simulator is not checked; one that names it wrongly
    # is an error naming the field.
    del manifest["sim"]
    (folder / "py" / "manifest.json").write_text(json.dumps(manifest))
    assert run(None, folder, decisions=10, qtable=wrong, on_problem=None).adaptations == 0
    manifest["sim"] = 7
    (folder / "py" / "manifest.json").write_text(json.dumps(manifest))
    with pytest.raises(AutocopError, match="field 'sim': expected the name of the simulator the modules were generated for, got 7"):
        run(None, folder, decisions=10)


def test_modules_not_generated_again_after_learning_again_are_refused(tmp_path, capsys):
    """learn writes adaptations.yaml and qtable.json again; modules generated from the previous
    adaptations.yaml ran with the new Q-table's atomic policy without a word. Their manifest
    names the adaptations file they were generated from (its sha256), and run and evaluate
    refuse them while another file of that name lies beside them."""
    import shutil

    from test_user_environment import autocop

    root = Path(__file__).resolve().parent.parent
    folder = tmp_path / "driving"
    shutil.copytree(root / "generated" / "driving", folder)
    adaptations = folder / "adaptations.yaml"
    assert autocop(capsys, "learn", str(folder / "options.yaml"), "--sim", "driving", "-o", str(adaptations),
                   "--seed", "1", "--decisions", "2000", "-q")[0] == 0
    expected = (f"error: {folder / 'py'}: generated from another adaptations.yaml than {adaptations} (its "
                f"manifest.json says): learned again since? generate the modules again (autocop generate "
                f"{adaptations} --lang py)\n")
    for command in (("run", "--decisions", "10"), ("evaluate", "--seeds", "2", "--decisions", "10")):
        status, err = autocop(capsys, *command, "--adaptations", str(folder))
        assert (status, err) == (1, expected), command
    assert autocop(capsys, "generate", str(adaptations), "--lang", "py", "-q")[0] == 0
    assert run(None, folder, decisions=10).decisions == 10

    # Copied without the adaptations file, the folder of modules is not compared with anything.
    alone = tmp_path / "alone"
    (alone / "py").parent.mkdir()
    shutil.copytree(folder / "py", alone / "py")
    assert run(None, alone / "py", decisions=10, qtable=folder / "qtable.json").decisions == 10
