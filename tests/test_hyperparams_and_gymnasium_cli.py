"""Any environment through the CLI: hyperparameters (flags, --hyperparams, the catalog, the
trace's), Gymnasium names and goals from record to evaluate, and run/evaluate reading the
simulator and its regime from what was learned."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap

import pytest
import yaml

from autocop_cli.errors import AutocopError, InputError
from autocop_cli.sims import catalog


def autocop(*args, cwd):
    result = subprocess.run([sys.executable, "-m", "autocop_cli", *map(str, args)], capture_output=True, text=True, cwd=cwd)
    assert result.returncode == 0, result.stderr
    return result


def header(path):
    with open(path, encoding="utf-8") as handle:
        return json.loads(handle.readline())


def test_the_taxi_pipeline_reads_like_the_domain_and_needs_no_repeated_flag(tmp_path):
    autocop("record", "--sim", "gymnasium:Taxi-v4", "--episodes", "200", "-o", "taxi.jsonl",
            "--qtable-out", "taxi.qtable.json", cwd=tmp_path)
    head = header(tmp_path / "taxi.jsonl")
    assert head["actions"] == ["south", "north", "east", "west", "pickup", "dropoff"]
    assert head["provenance"]["parameters"].items() >= {"gamma": 0.99, "epsilon": 0.1}.items()  # the catalog's
    rows = [json.loads(line) for line in (tmp_path / "taxi.jsonl").read_text().splitlines()[1:]]
    assert len(rows[0]["state"]) == 4  # (row, col, passenger, destination)
    assert {row.get("event") for row in rows} == {None, "pickup", "dropoff"}
    assert all(row["done"] for row in rows if row.get("event") == "dropoff")

    autocop("mine", "taxi.jsonl", "-o", "gen/options.yaml", cwd=tmp_path)
    options = yaml.safe_load((tmp_path / "gen/options.yaml").read_text())
    assert options["mining"]["gamma"] == 0.99 and options["provenance"]["parameters"]["hyperparams"]["gamma"] == 0.99
    ends = {tuple(o["actions"])[-1] for s in options["states"] for o in s["options"]}
    assert ends <= {"pickup", "dropoff"}  # options end at the goal events

    autocop("learn", "gen/options.yaml", "--episodes", "50", "--start-from", "taxi.qtable.json",
            "--gate-rollouts", "4",  # (the default's 30 pairs on Taxi's step are most of a minute: the gate has tests of its own)
            "-o", "gen/adaptations.yaml", cwd=tmp_path)
    learned = yaml.safe_load((tmp_path / "gen/adaptations.yaml").read_text())
    assert learned["provenance"]["parameters"].items() >= {"gamma": 0.99, "epsilon": 0.1, "episodes": 50,
                                                            "decision_cost": 1.0}.items()  # the catalog's η
    assert learned["adaptations"] and learned["adaptations"][0]["context"].count("_") == 4  # Context_R_C_P_D

    autocop("generate", "gen/adaptations.yaml", "--lang", "py", "-o", "gen/py", cwd=tmp_path)
    module = next(p for p in (tmp_path / "gen/py").iterdir() if p.name.startswith("context_"))
    assert any(f'"{a}"),' in module.read_text() for a in ("south", "north", "east", "west", "pickup", "dropoff"))  # a step
    evaluation = autocop("evaluate", "--adaptations", "gen", "--seeds", "2", "--episodes", "20",
                         "--json", "e.json", cwd=tmp_path)  # no --sim: the Q-table names it
    document = json.loads((tmp_path / "e.json").read_text())
    assert document["sim"]["sim"] == "gymnasium:Taxi-v4" and "success_rate" in evaluation.stdout
    assert set(document["arms"]["autocop"]) >= {"success_rate", "return_per_episode", "decisions_per_episode"}


def test_blackjack_whose_observation_is_a_tuple_runs_the_pipeline_with_its_variables_named(tmp_path):
    """Gymnasium's fourth toy-text environment: its observation is a Tuple of Discrete spaces
    (it was refused: "expected a Discrete observation space, got Tuple"). A state is the tuple's
    values; the catalog names them. It starts in a given state by a deal of that hand, so the
    options have their paths and the gate its rollouts."""
    autocop("record", "--sim", "gymnasium:Blackjack-v1", "--episodes", "3000", "-o", "bj.jsonl",
            "--qtable-out", "bj.qtable.json", cwd=tmp_path)
    head = header(tmp_path / "bj.jsonl")
    assert head["actions"] == ["stick", "hit"]
    rows = [json.loads(line) for line in (tmp_path / "bj.jsonl").read_text().splitlines()[1:]]
    assert all(len(row["state"]) == 3 and all(type(v) is int for v in row["state"]) for row in rows)
    assert {row.get("event") for row in rows} == {None, "win"}
    assert all(row["done"] and row["reward"] > 0 for row in rows if row.get("event") == "win")
    autocop("mine", "bj.jsonl", "-o", "gen/options.yaml", cwd=tmp_path)
    learned = autocop("learn", "gen/options.yaml", "--episodes", "2000", "--start-from", "bj.qtable.json",
                      "--gate-rollouts", "4", "-o", "gen/adaptations.yaml", cwd=tmp_path)
    assert "unchecked" not in learned.stdout and learned.stderr == ""
    adaptations = yaml.safe_load((tmp_path / "gen/adaptations.yaml").read_text())["adaptations"]
    assert adaptations and all(a["context"].count("_") == 3 for a in adaptations)  # Context_SUM_CARD_ACE
    assert all(a["path"][0] == a["state"] for a in adaptations)
    autocop("generate", "gen/adaptations.yaml", "--lang", "py", cwd=tmp_path)
    autocop("evaluate", "--adaptations", "gen", "--seeds", "2", "--episodes", "200", "--json", "e.json", cwd=tmp_path)
    document = json.loads((tmp_path / "e.json").read_text())
    assert document["sim"]["sim"] == "gymnasium:Blackjack-v1" and "success_rate" in document["arms"]["autocop"]


VECTOR_ENVIRONMENT = """
import gymnasium
import numpy
from gymnasium.spaces import Discrete, MultiDiscrete


class Grid(gymnasium.Env):
    \"\"\"A 3 x 4 grid, the position observed as a vector (MultiDiscrete([3, 4])); the goal is (2, 3).\"\"\"

    observation_space = MultiDiscrete([3, 4])
    action_space = Discrete(2)  # 0: down, 1: right

    def reset(self, seed=None, options=None):
        super().reset(seed=seed)
        self.position = numpy.array([0, 0], dtype=numpy.int64)
        return self.position.copy(), {}

    def step(self, action):
        axis = 0 if action == 0 else 1
        self.position[axis] = min(self.position[axis] + 1, (2, 3)[axis])
        done = bool((self.position == (2, 3)).all())
        return self.position.copy(), (1.0 if done else -0.1), done, False, {}


gymnasium.register("AutocopGrid-v0", entry_point=Grid, max_episode_steps=50)
"""


def test_blackjack_starts_in_every_state_a_deal_shows_with_a_hand_of_that_sum_and_ace():
    from gymnasium.envs.toy_text.blackjack import sum_hand, usable_ace

    from autocop_cli import sims

    env = sims.make("gymnasium:Blackjack-v1")
    started = 0
    for state in [(total, shown, ace) for total in range(0, 24) for shown in range(0, 12) for ace in (0, 1)]:
        try:
            assert env.reset(seed=started, state=state)[0] == state
        except AutocopError as error:
            assert str(error) == f"gymnasium:Blackjack-v1: cannot start in state {list(state)}"
            continue
        inner = env._env.unwrapped
        assert (sum_hand(inner.player), inner.dealer[0], usable_ace(inner.player)) == state
        started += 1
    assert started == 18 * 10 + 10 * 10  # sums 4..21 without a usable ace, 12..21 with one; cards 1..10


def test_an_environment_observed_as_a_vector_has_states_of_its_values(tmp_path):
    """A one-dimensional MultiDiscrete observation (a NumPy array) is a state of its values, its
    variables named observation_0, observation_1 (a goal rule can read them); it was refused."""
    from autocop_cli import sims

    (tmp_path / "grid_env.py").write_text(VECTOR_ENVIRONMENT)
    sys.path.insert(0, str(tmp_path))
    try:
        import grid_env  # noqa: F401  (registers AutocopGrid-v0)

        env = sims.make("gymnasium:AutocopGrid-v0", goals={"arrived": "next.observation_0 == 2 and next.observation_1 == 3"})
        assert env.state_names == ("observation_0", "observation_1") and env.reset(seed=0)[0] == (0, 0)
        ticks = [env.step(action) for action in (1, 1, 0, 1, 0)]
        assert [state for state, *_ in ticks] == [(0, 1), (0, 2), (1, 2), (1, 3), (2, 3)]
        assert all(type(v) is int for state, *_ in ticks for v in state)
        assert ticks[-1][2] and ticks[-1][4] == {"goal_event": "arrived"} and not any(t[4] for t in ticks[:-1])
    finally:
        sys.path.remove(str(tmp_path))
        sys.modules.pop("grid_env", None)


def test_flags_override_the_file_which_overrides_the_catalog_and_learn_keeps_the_traces(tmp_path):
    (tmp_path / "hp.yaml").write_text(textwrap.dedent("""\
        warehouse:
          hyperparams: {gamma: 0.8, epsilon: 0.3}
          budget: {record: {episodes: 7}, learn: {episodes: 9}}
          learning: {decision_cost: 0.5}
    """))
    autocop("record", "--sim", "warehouse", "--hyperparams", "hp.yaml", "--epsilon", "0.25",
            "-o", "w.jsonl", cwd=tmp_path)
    recorded = header(tmp_path / "w.jsonl")["provenance"]
    assert recorded["parameters"].items() >= {"episodes": 7, "alpha": 0.1, "gamma": 0.8, "epsilon": 0.25, "epsilon_exploit": 0.001}.items()
    assert [i["file"] for i in recorded["inputs"]] == ["hp.yaml"]
    autocop("mine", "w.jsonl", "-o", "options.yaml", cwd=tmp_path)
    autocop("learn", "options.yaml", "--alpha", "0.2", "-o", "a.yaml", cwd=tmp_path)
    learned = yaml.safe_load((tmp_path / "a.yaml").read_text())["provenance"]["parameters"]
    assert learned.items() >= {"episodes": 600, "alpha": 0.2, "gamma": 0.8, "epsilon": 0.25}.items()  # the trace's
    autocop("learn", "options.yaml", "--hyperparams", "hp.yaml", "-o", "b.yaml", cwd=tmp_path)
    learned = yaml.safe_load((tmp_path / "b.yaml").read_text())["provenance"]["parameters"]
    assert learned.items() >= {"episodes": 9, "gamma": 0.8, "epsilon": 0.3, "decision_cost": 0.5}.items()  # the file's


@pytest.mark.parametrize(
    "text, message",
    [
        ("driving:\n  hyperparams: {gama: 0.9}\n", "hp.yaml:2: .*driving.hyperparams.gama.*one of alpha, gamma"),
        ("driving:\n  hyperparams:\n    alpha: 0\n", "hp.yaml:3: .*driving.hyperparams.alpha.*a number in \\(0, 1\\]"),
        ("driving:\n  budget: {learn: {steps: -1}}\n", "hp.yaml:2: .*driving.budget.learn"),
        ("driving:\n  goals: {g: terminated}\n", "hp.yaml:2: .*driving.goals.*one of hyperparams, budget, learning"),
        ("driving:\n  learning: {tolerance: -1}\n", "hp.yaml:2: .*driving.learning.tolerance.*a number >= 0"),
        ("- driving\n", "a mapping of simulators"),
    ],
)
def test_a_bad_hyperparams_file_is_one_error_with_its_line(tmp_path, text, message):
    (tmp_path / "hp.yaml").write_text(text)
    with pytest.raises(InputError, match=message):
        catalog.entry("driving", tmp_path / "hp.yaml")


def test_the_bundled_catalog_is_package_data_with_every_environment_of_the_issue():
    for spec in ("driving", "warehouse", "gymnasium:Taxi-v4", "gymnasium:FrozenLake-v1",
                 "gymnasium:FrozenLake8x8-v1", "gymnasium:CliffWalking-v1", "gymnasium:Blackjack-v1"):
        entry = catalog.entry(spec)
        assert set(entry.hyperparams) == set(catalog.HYPERPARAMS) and set(entry.budget) == set(catalog.COMMANDS), spec
    assert catalog.entry("driving").hyperparams == {"alpha": 0.1, "gamma": 0.6, "epsilon": 0.2, "epsilon_exploit": 0.001}
    assert catalog.entry("gymnasium:Taxi-v4").goals["dropoff"] == "action == dropoff and terminated"


def test_a_goal_from_the_command_line_travels_with_the_trace(tmp_path):
    autocop("record", "--sim", "gymnasium:CliffWalking-v1", "--episodes", "3", "--goal", "edge=next.col == 11",
            "-o", "c.jsonl", cwd=tmp_path)
    assert header(tmp_path / "c.jsonl")["params"]["goals"] == {"edge": "next.col == 11"}
    bad = subprocess.run([sys.executable, "-m", "autocop_cli", "record", "--sim", "gymnasium:CliffWalking-v1",
                          "--episodes", "3", "--goal", "edge=next.colour == 11", "-o", "d.jsonl"],
                         capture_output=True, text=True, cwd=tmp_path)
    assert bad.returncode == 1 and "unknown name 'next.colour'" in bad.stderr and "Traceback" not in bad.stderr
    assert not (tmp_path / "d.jsonl").exists()


def test_a_frozenlake_hole_ends_no_option(tmp_path):
    autocop("record", "--sim", "gymnasium:FrozenLake-v1", "--episodes", "300", "--config", "c.yaml",
            "-o", "f.jsonl", cwd=(tmp_path / "c.yaml").write_text("is_slippery: false\n") and tmp_path)
    autocop("mine", "f.jsonl", "-o", "options.yaml", cwd=tmp_path)
    options = yaml.safe_load((tmp_path / "options.yaml").read_text())
    gift = (3, 3)
    moves = {"left": (0, -1), "down": (1, 0), "right": (0, 1), "up": (-1, 0)}
    for entry in options["states"]:
        for option in entry["options"]:
            row, col = entry["state"]
            for action in option["actions"]:
                row = min(3, max(0, row + moves[action][0]))
                col = min(3, max(0, col + moves[action][1]))
            assert (row, col) == gift, (entry["state"], option["actions"])


def test_evaluating_an_online_output_applies_the_changed_regime_and_says_so(tmp_path):
    autocop("online", "--sim", "driving", "--steps", "3000", "--change", "1000:speed_limit=50", "--out", "out", cwd=tmp_path)
    final = autocop("evaluate", "--adaptations", "out", "--seeds", "2", "--steps", "300", "--json", "e.json", cwd=tmp_path)
    assert json.loads((tmp_path / "e.json").read_text())["sim"]["params"]["speed_limit"] == 50
    assert "note: simulated: the regime after the learning run's last change (speed_limit=50 at tick 1000)" in final.stdout
    scheduled = autocop("run", "--adaptations", "out", "--steps", "300", "--regime", "scheduled", cwd=tmp_path)
    assert "note: simulated: the learning run's changes at their ticks (speed_limit=50 at tick 1000)" in scheduled.stdout
    assert "note: the runs ended before tick 1000: the change then never applied" in scheduled.stdout
    mismatch = subprocess.run([sys.executable, "-m", "autocop_cli", "run", "--sim", "warehouse", "--adaptations", "out",
                               "--steps", "10"], capture_output=True, text=True, cwd=tmp_path)
    assert mismatch.returncode == 1 and "learned on the simulator 'driving', not 'warehouse'" in mismatch.stderr


def test_a_qtable_without_a_simulator_needs_sim(tmp_path):
    from autocop_cli.agent import QTable
    from autocop_cli.runtime.control import make_system

    with pytest.raises(AutocopError, match="names no simulator: give sim=SIM"):
        make_system(None, QTable(["a"]))


def test_goals_in_a_config_file_are_a_mapping_of_rules(tmp_path):
    from autocop_cli import sims

    (tmp_path / "good.yaml").write_text("goals: {edge: next.col == 11}\n")
    assert sims.make("gymnasium:CliffWalking-v1", tmp_path / "good.yaml").describe()["params"]["goals"] == {"edge": "next.col == 11"}
    (tmp_path / "bad.yaml").write_text("max_ticks: 50\ngoals: [terminated]\n")
    with pytest.raises(InputError, match="bad.yaml:2: field 'goals': expected a mapping of goal events to rules"):
        sims.make("gymnasium:CliffWalking-v1", tmp_path / "bad.yaml")


@pytest.mark.parametrize("params, expected", [
    ({"map_name": "5x5"}, r"gymnasium:FrozenLake-v1: the environment refused its parameters \(map_name='5x5'\): "
                          r"KeyError: '5x5'\Z"),
    ({"desc": ["SF", "FFG"]}, r"gymnasium:FrozenLake-v1: the environment refused its parameters \(desc=\['SF', 'FFG'\]\): "
                              "ValueError: "),
    ({"is_slippery": "no"}, r"gymnasium:FrozenLake-v1: parameter 'is_slippery': expected true or false \(its default is "
                            r"True\), got 'no'"),
    ({"success_rate": "high"}, r"parameter 'success_rate': expected a number \(its default is 0\.3333333333333333\)"),
])
def test_a_gymnasium_parameter_the_environment_refuses_is_one_clear_line(params, expected):
    """An internal error ("KeyError: '5x5'"), and "no" taken for true (Gymnasium checks none)."""
    from autocop_cli import sims

    with pytest.raises(AutocopError, match=expected):
        sims.make("gymnasium:FrozenLake-v1", params)
    assert sims.make("gymnasium:FrozenLake-v1", {"is_slippery": False, "success_rate": 1}).describe()["params"]["is_slippery"] is False
