"""The atomic Q-learning agent: random stream, update rule, ties, training, Q-table files."""

import json
import pickle
import subprocess
import sys
from pathlib import Path

import numpy
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from autocop_cli import sims
from autocop_cli.agent import (
    AtomicAgent,
    QParams,
    QTable,
    TICKS_PER_BATCH,
    RandomStream,
    agent_stream,
    load_qtable,
    save_qtable,
    train_atomic,
)
from autocop_cli.errors import AutocopError, InputError
from autocop_cli.sims import pcg64

ROOT = Path(__file__).resolve().parent.parent


def test_random_stream_is_numpys_default_rng_across_chunks():
    stream = RandomStream(7, chunk=5)
    assert [stream.random() for _ in range(12)] == numpy.random.default_rng(7).random(12).tolist()
    stream = RandomStream(1)
    values = [stream.integers(6) for _ in range(6000)]
    assert set(values) == set(range(6)) and min(values.count(v) for v in range(6)) > 850


SEEDS = [0, 1, 7, 42, 2**31, 2**32 - 1, 2**32, 2**64 - 1, 2**64 + 5, 2**200 + 3, [0], [3, 1], [7, 1],
         [2**40, 0, 9], [1, 2, 3, 4, 5, 6], [2**70, 2**33, 0, 0, 1]]  # fmt: skip


@pytest.mark.parametrize("seed", SEEDS, ids=str)
def test_python_numbers_are_numpys_across_the_switch_to_numpy(seed, monkeypatch):
    """The first numbers computed in Python, the rest by numpy from the handed-over state: the
    same sequence as numpy's default_rng, wherever the switch falls."""
    expected = numpy.random.default_rng(seed).random(300).tolist()
    for budget in (0, 1, 5, 64, 299):
        monkeypatch.setattr(pcg64, "_pure_left", budget)
        numbers = pcg64.Numbers(seed, in_python=True)
        drawn = numbers.draw(min(64, budget) or 1)
        while len(drawn) < 300:
            drawn += numbers.draw(min(37, 300 - len(drawn)))
        assert drawn == expected, (seed, budget)


@settings(max_examples=200, deadline=None)
@given(
    seed=st.one_of(st.integers(0, 2**130), st.lists(st.integers(0, 2**70), min_size=1, max_size=9)),
    first=st.integers(1, 64), then=st.integers(1, 200),
)
def test_python_numbers_are_numpys_for_any_seed(seed, first, then):
    numbers = pcg64.Numbers(seed, in_python=True)
    saved_budget = pcg64._pure_left
    try:
        pcg64._pure_left = first  # the first draw in Python, the next by numpy
        drawn = numbers.draw(first) + numbers.draw(then)
    finally:
        pcg64._pure_left = saved_budget
    assert drawn == numpy.random.default_rng(seed).random(first + then).tolist()


def test_python_numbers_pickle_where_they_stand(monkeypatch):
    monkeypatch.setattr(pcg64, "_pure_left", 100)
    expected = numpy.random.default_rng([5, 1]).random(200).tolist()
    numbers = pcg64.Numbers([5, 1], in_python=True)
    head = numbers.draw(30)
    copy = pickle.loads(pickle.dumps(numbers))  # still in Python: resumed without numpy's state
    assert copy._numpy is None
    assert head + copy.draw(60) + copy.draw(110) == expected  # 60 in Python, then numpy
    assert head + numbers.draw(60) + pickle.loads(pickle.dumps(numbers)).draw(110) == expected


def test_a_random_stream_pickles_where_it_stands_in_its_first_chunk():
    stream = RandomStream((11, 1))
    expected = numpy.random.default_rng([11, 1]).random(5000).tolist()
    head = [stream.random() for _ in range(10)]
    resumed = pickle.loads(pickle.dumps(stream))
    assert head + [resumed.random() for _ in range(4990)] == expected
    assert head + [stream.random() for _ in range(4990)] == expected


def test_a_short_run_imports_only_what_it_needs():
    """`autocop run --decisions 1` computes its few random numbers without numpy, reads no YAML,
    and its CLI layer does not import pydantic (typer < 0.29) nor the learner (docs/startup.md)."""
    code = (
        "import sys; from autocop_cli.cli import main; sys.argv = ['autocop', 'run', '--sim', 'driving',"
        " '--adaptations', 'generated/driving', '--decisions', '1']\n"
        "try:\n    main()\nexcept SystemExit as exit:\n    assert not exit.code, exit.code\n"
        "print(*sorted({name.split('.')[0] for name in sys.modules} | set(sys.modules)))"
    )
    result = subprocess.run([sys.executable, "-c", code], cwd=ROOT, check=True, capture_output=True, text=True)
    loaded = set(result.stdout.splitlines()[-1].split())
    assert "autocop_cli.runtime.control" in loaded
    assert not loaded & {"numpy", "yaml", "pydantic", "jinja2", "autocop_cli.learning", "autocop_cli.mining"}


def test_the_update_rule():
    agent = AtomicAgent(["a", "b"], QParams(alpha=0.5, gamma=0.9), RandomStream(0))
    agent.table.atomic[("s2",)] = [2.0, 4.0]
    agent.update(("s1",), 1, 1.0, ("s2",), terminated=False)
    assert agent.table.atomic[("s1",)] == [0.0, 0.5 * (1.0 + 0.9 * 4.0)]
    agent.update(("s1",), 0, 1.0, ("s2",), terminated=True)  # no bootstrap past the end
    assert agent.table.atomic[("s1",)][0] == 0.5


def test_greedy_breaks_ties_at_random_and_otherwise_takes_the_best():
    agent = AtomicAgent(["a", "b", "c"], QParams(), RandomStream(0))
    assert {agent.greedy(("s",)) for _ in range(100)} == {0, 1, 2}
    agent.table.atomic[("t",)] = [0.0, 1.0, 1.0]
    assert {agent.greedy(("t",)) for _ in range(100)} == {1, 2}
    agent.table.atomic[("u",)] = [0.0, 1.0, 0.5]
    assert {agent.greedy(("u",)) for _ in range(100)} == {1}


def test_epsilon_controls_exploration():
    agent = AtomicAgent(["a", "b"], QParams(epsilon=0.2, epsilon_exploit=0.0), RandomStream(0))
    agent.table.atomic[("s",)] = [1.0, 0.0]
    explored = [agent.act(("s",)) for _ in range(5000)]
    assert explored.count(1) / 5000 == pytest.approx(0.1, abs=0.02)  # half the random picks
    assert {agent.act(("s",), explore=False) for _ in range(1000)} == {0}


def test_train_atomic_follows_the_agents_own_rules():
    """The training loop inlines act/update for speed; it must equal calling them."""
    env = sims.make("warehouse")
    trained = train_atomic(env, episodes=50, seed=4).agent.table.atomic

    env = sims.make("warehouse")
    agent = AtomicAgent(env.actions, QParams(), agent_stream(4))
    state, _ = env.reset(seed=4)
    episodes = 0
    while episodes < 50:
        action = agent.act(state)
        next_state, reward, terminated, truncated, _ = env.step(action)
        agent.update(state, action, reward, next_state, terminated)
        state = next_state
        if terminated or truncated:
            episodes += 1
            state, _ = env.reset()
    assert agent.table.atomic == trained


class _Corridor:
    """Cells 0..3 in a row, ``left``/``right``/``stay``; a move into the wall, and ``stay``,
    keep the agent where it is. Every step costs 1; reaching cell 3 ends the episode."""

    spec = "corridor"
    actions = ["left", "right", "stay"]
    episodic = True
    metrics: dict = {}

    def reset(self, seed=None, state=None):
        self.cell = 0
        return (0,), {}

    def step(self, action):
        self.cell = min(3, max(0, self.cell + (-1, 1, 0)[action]))
        return (self.cell,), -1.0, self.cell == 3, False, {}


def test_train_atomic_chooses_greedily_after_a_tick_that_stayed_in_its_state():
    """A tick that stays in its state changes the row the next greedy choice reads: the choice
    must see the updated values, not the maximum taken before the update. Here the best action
    of cell 0 (``stay``, which keeps the agent there) falls below the others after one tick."""
    params = QParams(alpha=0.5, gamma=0.9, epsilon=0.0)
    start = {(0,): [-0.3, -0.8, -0.1], (1,): [-0.5, -0.2, -0.9], (2,): [-0.9, -0.1, -0.5]}

    def agent():
        table = QTable(_Corridor.actions, {state: list(row) for state, row in start.items()})
        return AtomicAgent(_Corridor.actions, params, agent_stream(3), table)

    trained = train_atomic(_Corridor(), episodes=30, params=params, agent=agent()).agent.table.atomic

    env, replayed = _Corridor(), agent()
    taken = []
    for _ in range(30):
        state, _ = env.reset()
        terminated = False
        while not terminated:
            action = replayed.act(state)
            taken.append(action)
            next_state, reward, terminated, _, _ = env.step(action)
            replayed.update(state, action, reward, next_state, terminated)
            state = next_state
    assert taken[:2] == [2, 0]  # stay (-0.1 -> -0.595), then left (-0.3), the best once stay fell
    assert trained.pop((3,)) == [0.0, 0.0, 0.0]  # the end cell: met, never left
    assert trained == replayed.table.atomic


def test_the_agent_learns_the_warehouse_delivery():
    env = sims.make("warehouse")
    agent = train_atomic(env, episodes=600, seed=0).agent
    state, _ = env.reset()
    for ticks in range(1, 30):
        state, _, terminated, _, _ = env.step(agent.greedy(state))
        if terminated:
            break
    assert terminated and ticks == 11  # the shortest delivery


def test_the_agent_learns_to_overtake():
    env = sims.make("driving")
    agent = train_atomic(env, steps=8000, seed=0).agent
    actions = env.actions
    assert actions[agent.greedy((60, 0, 1))] == "steer_left"
    assert actions[agent.greedy((60, 1, 4))] == "steer_right"


def test_train_atomic_counts_and_caps():
    env = sims.make("warehouse")
    result = train_atomic(env, episodes=10, seed=0, max_ticks=3)
    assert result.episodes == 10 and result.ticks == 30
    result = train_atomic(sims.make("driving"), steps=123, seed=0)
    assert (result.ticks, result.episodes, result.metrics["ticks"]) == (123, 0, 123)
    # the library names its parameters (the commands print their options: tests/test_cli.py)
    with pytest.raises(AutocopError, match=r"one budget: a number of ticks \(steps=N\) or of episodes \(episodes=N\)\Z"):
        train_atomic(env)
    with pytest.raises(AutocopError, match="continuing task"):
        train_atomic(sims.make("driving"), episodes=3)
    with pytest.raises(AutocopError, match="steps: expected an integer >= 1"):
        train_atomic(env, steps=0)


def test_on_ticks_sees_every_tick_in_order_in_bounded_batches():
    batches = []
    result = train_atomic(sims.make("warehouse"), episodes=40, seed=0,
                          on_ticks=lambda ticks: batches.append(list(ticks)))
    ticks = [tick for batch in batches for tick in batch]
    assert [tick[0] for tick in ticks] == list(range(result.ticks))
    assert all(0 < len(batch) <= TICKS_PER_BATCH for batch in batches)
    assert [len(batch) for batch in batches[:-1]] == [TICKS_PER_BATCH] * (len(batches) - 1)
    assert ticks[-1][1] == result.episodes - 1 == 39
    for (_, episode, _, _, _, next_state, terminated, _), (_, next_episode, state, *_) in zip(ticks, ticks[1:]):
        if next_episode == episode:  # within an episode a tick starts where the last one ended
            assert state == next_state and not terminated
        else:
            assert next_episode == episode + 1


def test_progress_reports_totals():
    seen = []
    train_atomic(sims.make("driving"), steps=10000, seed=0, progress=lambda t, e: seen.append(t))
    assert seen == [4096, 8192, 10000]


def test_learning_parameters_are_checked():
    with pytest.raises(AutocopError, match="'alpha': expected a number in \\(0, 1\\]"):
        QParams(alpha=0)
    with pytest.raises(AutocopError, match="'gamma'"):
        QParams(gamma=1.5)


def test_qtable_file_round_trip(tmp_path):
    table = QTable(["north", "pickup"])
    table.atomic[(2, 3, True)] = [0.5, 10.25]
    table.atomic[(0, 0, False)] = [-1.0, -2.0]
    table.options[(2, 3, True)] = {("north", "pickup"): 3.5}
    path = tmp_path / "q.json"
    save_qtable(path, table, sim={"sim": "warehouse", "params": {}}, provenance={"seed": 0})
    document = json.loads(path.read_text())
    assert document["schema"] == "autocop/qtable@1"
    assert [entry["state"] for entry in document["states"]] == [[0, 0, False], [2, 3, True]]
    assert document["states"][1]["options"] == [{"actions": ["north", "pickup"], "q": 3.5}]
    assert document["states"][0]["options"] == []
    loaded = load_qtable(path)
    assert (loaded.actions, loaded.atomic, loaded.options) == (table.actions, table.atomic, table.options)
    assert loaded.sim == {"sim": "warehouse", "params": {}} and loaded.provenance == {"seed": 0}


@pytest.mark.parametrize(
    "states, field",
    [
        ([{"state": [1], "atomic": [1.0]}], "states[0].atomic"),
        ([{"state": [], "atomic": [1.0, 2.0]}], "states[0].state"),
        ([{"state": [1], "atomic": [1.0, "x"]}], "states[0].atomic"),
        ([{"state": [1], "atomic": [1.0, 2.0], "options": [{"actions": [], "q": 1}]}], "states[0].options[0]"),
    ],
)
def test_malformed_qtable_files_name_the_field(tmp_path, states, field):
    path = tmp_path / "q.json"
    path.write_text(json.dumps({"schema": "autocop/qtable@1", "actions": ["a", "b"], "states": states}))
    with pytest.raises(InputError, match=field.replace("[", "\\[").replace("]", "\\]")):
        load_qtable(path)


def test_a_qtable_for_other_actions_is_refused():
    with pytest.raises(AutocopError, match="do not match"):
        AtomicAgent(["a", "b"], table=QTable(["a", "c"]))


def test_the_library_refuses_a_negative_or_boolean_seed_in_words_before_any_work(tmp_path):
    """record() and run() raised numpy's bare "ValueError: expected non-negative integer"."""
    from autocop_cli.errors import AutocopError
    from autocop_cli.online import online
    from autocop_cli.record import record
    from autocop_cli.runtime.control import run
    from autocop_cli.runtime.evaluate import evaluate

    generated = Path(__file__).parent.parent / "generated" / "driving"
    calls = {
        "seed: expected an integer >= 0, got -1": lambda: record("driving", tmp_path / "t.jsonl", steps=5, seed=-1),
        "seed: expected an integer >= 0, got -2": lambda: run(None, generated, decisions=5, seed=-2),
        "first_seed: expected an integer >= 0, got -3": lambda: evaluate(None, generated, seeds=2, first_seed=-3, decisions=5),
        "seed: expected an integer >= 0, got True": lambda: online("driving", 5, out=tmp_path / "on", seed=True),
    }
    for message, call in calls.items():
        with pytest.raises(AutocopError) as refused:
            call()
        assert str(refused.value) == message
    assert list(tmp_path.iterdir()) == []
