"""The atomic Q-learning agent: random stream, update rule, ties, training, Q-table files."""

import json

import numpy
import pytest

from autocop_cli import sims
from autocop_cli.agent import (
    AtomicAgent,
    QParams,
    QTable,
    RandomStream,
    agent_stream,
    load_qtable,
    save_qtable,
    train_atomic,
)
from autocop_cli.errors import AutocopError, InputError


def test_random_stream_is_numpys_default_rng_across_chunks():
    stream = RandomStream(7, chunk=5)
    assert [stream.random() for _ in range(12)] == numpy.random.default_rng(7).random(12).tolist()
    stream = RandomStream(1)
    values = [stream.integers(6) for _ in range(6000)]
    assert set(values) == set(range(6)) and min(values.count(v) for v in range(6)) > 850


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
    with pytest.raises(AutocopError, match="either"):
        train_atomic(env)
    with pytest.raises(AutocopError, match="continuing task"):
        train_atomic(sims.make("driving"), episodes=3)
    with pytest.raises(AutocopError, match="steps: expected an integer >= 1"):
        train_atomic(env, steps=0)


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
