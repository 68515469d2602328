"""sims.make: the bundled simulators, parameter files, Gymnasium environments, user classes."""

import re
import textwrap

import pytest

from autocop_cli import sims
from autocop_cli.errors import AutocopError, InputError


def test_unknown_simulator():
    with pytest.raises(AutocopError, match="unknown simulator 'racing'"):
        sims.make("racing")


def test_a_yaml_file_overrides_parameters_and_keywords_override_the_file(tmp_path):
    config = tmp_path / "road.yaml"
    config.write_text("speed_limit: 80\nspawn_probability: 0.5\n")
    env = sims.make("driving", config, spawn_probability=0.25)
    assert env.describe()["params"]["speed_limit"] == 80
    assert env.describe()["params"]["spawn_probability"] == 0.25
    assert env.goal_states() == [(80, 0, 4)]


@pytest.mark.parametrize(
    "env, text, message",
    [
        *((sims.DrivingEnv, text, "road.yaml" + message) for text, message in [
            ("traffic: true\nspeed_limt: 60\n", ":2: field 'speed_limt': expected a known parameter"),
            ("speed_limit: fast\n", ":1: field 'speed_limit': expected a multiple of 10 in [10, 80], got 'fast'"),
            ("spawn_probability: 1.5\n", ":1: field 'spawn_probability': expected a probability in [0, 1], got 1.5"),
            ("traffic: 1\n", ":1: field 'traffic': expected true or false, got 1"),
            ("- 1\n", ":1: expected a mapping of parameter names to values"),
            ("speed_limit: [\n", ":2: expected valid YAML"),
            ("spawn_gap: 800\nvehicle_range: 700\n", ":2: field 'vehicle_range': expected at least spawn_gap (800), got 700"),
        ]),
        # A wall on a cell the file does not give (the start's default, [0, 0]) named 'start' alone.
        *((sims.WarehouseEnv, text, "road.yaml" + message) for text, message in [
            ("walls: [[0, 0]]\n", ":1: field 'start': expected cells inside the 5 × 5 grid, not on a wall (it is the "
                                   "default: the parameters given do not set it), got [0, 0]"),
            ("packages: [[1, 1]]\nwalls: [[1, 1]]\n",
             ":1: field 'packages': expected cells inside the 5 × 5 grid, not on a wall, got [1, 1]"),
            ("walls: [[9, 9]]\n", ":1: field 'walls': expected cells inside the 5 × 5 grid, got [9, 9]"),
            ("start: [7, 0]\n", ":1: field 'start': expected cells inside the 5 × 5 grid, not on a wall, got [7, 0]"),
        ]),
    ],
)
def test_bad_parameter_files_give_one_line_naming_file_line_and_field(tmp_path, env, text, message):
    config = tmp_path / "road.yaml"
    config.write_text(text)
    with pytest.raises(InputError) as caught:
        sims.load_params(env, config)
    assert str(caught.value).startswith(str(tmp_path / message)) and "\n" not in str(caught.value)


def test_missing_parameter_file():
    with pytest.raises(AutocopError, match="no such file"):
        sims.make("warehouse", "/nonexistent/robot.yaml")


def test_load_params_accepts_a_mapping_and_converts_lists_to_tuples():
    params = sims.load_params(sims.WarehouseParams, {"packages": [[1, 1], [3, 3]], "start": "random"})
    assert params.packages == ((1, 1), (3, 3)) and params.start == "random"


def test_describe_rebuilds_the_same_environment():
    env = sims.make("warehouse", size=6, packages=[[5, 5]], start="random")
    described = env.describe()
    again = sims.make(described["sim"], described["params"])
    assert again.describe() == described
    driving = sims.make("driving", speed_limit=70)
    driving.schedule_change(100, "traffic", False)
    d = driving.describe()
    rebuilt = sims.make(d["sim"], d["params"], d.get("schedule"))
    assert rebuilt.describe() == d


def _ticks(env, count, start):
    """``count`` ticks of a fixed policy (action ``(t * 7) % n`` at tick ``t``), each with the
    reset without a seed that follows it where an episode ends: the environment's random stream
    is drawn on both."""
    ticks = []
    for t in range(start, start + count):
        tick = env.step((t * 7) % len(env.actions))
        ticks.append((tick, env.reset() if tick[2] or tick[3] else None))
    return ticks


@pytest.mark.parametrize("spec", ["driving", "warehouse", "gymnasium:Taxi-v4", "gymnasium:FrozenLake-v1"])
@pytest.mark.parametrize("how", ["deepcopy", "pickle"])
def test_a_copy_continues_where_the_simulator_stands_and_apart_from_it(spec, how):
    """copy.deepcopy or a pickle round trip mid-run gives a simulator that goes on with the same
    random numbers, ticks and metrics as one never copied, and the original goes on as well:
    the two share no state (a lookahead or a worker process can use its own copy)."""
    import copy
    import pickle

    never_copied = sims.make(spec)
    never_copied.reset(seed=3)
    expected = _ticks(never_copied, 300, 0)
    original = sims.make(spec)
    original.reset(seed=3)
    assert _ticks(original, 150, 0) == expected[:150]
    copied = copy.deepcopy(original) if how == "deepcopy" else pickle.loads(pickle.dumps(original))
    assert _ticks(copied, 150, 150) == expected[150:]  # the copy first: a shared stream would shift the original's
    assert _ticks(original, 150, 150) == expected[150:]
    assert copied.metrics == original.metrics == never_copied.metrics
    # (an episodic one's resets, and the draws they make, are compared too)
    assert any(reset is not None for _, reset in expected[150:]) == original.episodic


def test_gymnasium_environment_with_discrete_spaces():
    env = sims.make("gymnasium:FrozenLake-v1", is_slippery=False)
    assert env.actions == ["left", "down", "right", "up"] and env.episodic
    assert env.reset(seed=0)[0] == (0, 0)  # (row, col)
    assert env.step(2)[:3] == ((0, 1), 0.0, False)  # right
    assert env.step("down")[0] == (1, 1)
    assert env.describe() == {"sim": "gymnasium:FrozenLake-v1", "params": {
        "is_slippery": False, "max_ticks": 100, "goals": {"goal": "terminated and reward > 0"}}}
    assert env.reset(state=(3, 2))[0] == (3, 2)
    assert env.step(2)[1:] == (1.0, True, False, {"goal_event": "goal"})  # the gift


def test_a_gymnasium_environment_unknown_to_the_catalog_keeps_integer_states():
    env = sims.make("gymnasium:CliffWalkingSlippery-v1")
    assert env.actions == ["a0", "a1", "a2", "a3"] and env.reset(seed=0)[0] == (36,)
    assert env.describe()["params"]["goals"] == {}


def test_taxi_decodes_its_states_and_fires_pickup_then_dropoff():
    env = sims.make("gymnasium:Taxi-v4")
    assert env.actions == ["south", "north", "east", "west", "pickup", "dropoff"]
    assert env.reset(seed=0)[0] == (3, 0, 3, 2) and env.state_names == ("row", "col", "passenger", "destination")
    env.reset(state=(0, 0, 0, 2))  # at R, passenger waiting at R, bound for Y
    assert env.step("pickup")[::4] == ((0, 0, 4, 2), {"goal_event": "pickup"})
    assert env.step("pickup")[4] == {}  # a second pickup is no goal
    env.reset(state=(4, 0, 4, 2))  # at Y with the passenger
    state, reward, terminated, truncated, info = env.step("dropoff")
    assert (reward, terminated, info) == (20.0, True, {"goal_event": "dropoff"})
    assert env.metrics["successes"] == 1 and env.goal_event((0, 0, 0, 2), "pickup", (0, 0, 4, 2)) == "pickup"


def test_a_hole_and_a_time_limit_are_no_goal():
    env = sims.make("gymnasium:FrozenLake-v1", is_slippery=False, max_ticks=1)
    env.reset(seed=0, state=(1, 0))
    assert env.step("right")[2:] == (True, False, {})  # (1, 1) is a hole: terminated, no goal
    goal_every_tick = sims.make("gymnasium:FrozenLake-v1", is_slippery=False, max_ticks=1, goals={"g": "true"})
    goal_every_tick.reset(seed=0)
    assert goal_every_tick.step("left")[2:] == (False, True, {})  # truncated: never a goal


def test_a_goal_rule_from_the_parameters_replaces_the_catalogs():
    env = sims.make("gymnasium:CliffWalking-v1", goals={"edge": "next.col == 11 and not terminated"})
    env.reset(seed=0, state=(2, 10))
    assert env.step("right")[4] == {"goal_event": "edge"}
    with pytest.raises(AutocopError, match="unknown name 'colour'"):
        sims.make("gymnasium:CliffWalking-v1", goals={"edge": "colour == 1"})
    with pytest.raises(AutocopError, match="catalog decodes 16 into \\(row, col\\).*FrozenLake8x8-v1"):
        sims.make("gymnasium:FrozenLake-v1", map_name="8x8")


def test_gymnasium_episodes_are_capped_by_max_ticks():
    env = sims.make("gymnasium:FrozenLake-v1", is_slippery=False, max_ticks=3)
    env.reset(seed=0)
    assert [env.step(0)[3] for _ in range(3)] == [False, False, True]


@pytest.mark.parametrize(
    "spec, message",
    [
        ("gymnasium:CartPole-v1", r"expected a Discrete observation space \(or a Tuple of Discrete spaces, or a "
                                  r"one-dimensional MultiDiscrete\), got Box"),
        ("gymnasium:NoSuchEnv-v0", re.escape("'gymnasium:NoSuchEnv-v0': expected an id in Gymnasium's registry (a "
                                             "gymnasium.Env class of your own is named by its class: --sim "
                                             "package.module:Class)")),
        ("gymnasium:line:Line-v0", re.escape("'gymnasium:line:Line-v0': expected a Gymnasium id (namespace/Name-vN) "
                                             "without a module to import (a gymnasium.Env class")),
    ],
)
def test_gymnasium_errors(spec, message):
    with pytest.raises(AutocopError, match=message):
        sims.make(spec)


USER_MODULE = '''
from dataclasses import dataclass


class Corridor:
    """A bare environment: walk right to the end of a corridor."""

    actions = ["left", "right"]

    def __init__(self, length=3):
        self.length = length

    def reset(self, seed=None, state=None):
        self.x = 0 if state is None else state[0]
        return (self.x,), {}

    def step(self, action):
        self.x = max(0, self.x + (1 if action in (1, "right") else -1))
        done = self.x >= self.length
        return (self.x,), (1.0 if done else 0.0), done, False, {}


@dataclass(frozen=True)
class LineParams:
    length: int = 3


class Line(Corridor):
    Params = LineParams

    def __init__(self, params):
        self.params = params
        super().__init__(params.length)
'''


@pytest.fixture()
def user_module(tmp_path, monkeypatch):
    (tmp_path / "my_envs.py").write_text(textwrap.dedent(USER_MODULE))
    monkeypatch.syspath_prepend(str(tmp_path))
    yield "my_envs"


def test_a_users_class_by_import_path_gets_neutral_defaults(user_module):
    env = sims.make(sims.import_class(f"{user_module}:Corridor"), length=2)
    assert env.actions == ["left", "right"] and env.episodic
    assert env.reset(seed=0)[0] == (0,)
    assert env.step("right")[0] == (1,)
    assert env.step(1)[:3] == ((2,), 1.0, True)
    assert not env.is_goal((2,)) and env.goal_event((1,), "right", (2,)) is None
    assert env.describe() == {"sim": "my_envs:Corridor", "params": {"length": 2}}
    assert env.metrics == {}


def test_a_users_class_with_a_params_dataclass_is_validated(user_module):
    spec = sims.import_class(f"{user_module}:Line")
    assert sims.make(spec, length=5).env.length == 5
    with pytest.raises(InputError, match="field 'length': expected an integer"):
        sims.make(spec, length="long")


@pytest.mark.parametrize(
    "spec, message",
    [
        ("no_such_module_xyz:Env", "cannot import module 'no_such_module_xyz'"),
        ("my_envs:Missing", "has no class 'Missing'"),
        ("my_envs:LineParams", "missing actions, reset, step"),
    ],
)
def test_bad_user_classes(user_module, spec, message):
    with pytest.raises(AutocopError, match=message):
        sims.make(sims.import_class(spec))


def test_an_unknown_parameter_of_a_users_class_is_named_with_its_line(user_module, tmp_path):
    config = tmp_path / "corridor.yaml"
    config.write_text("length: 4\nlenght: 5\n")
    with pytest.raises(InputError) as caught:
        sims.make(sims.import_class(f"{user_module}:Corridor"), config)
    assert str(caught.value) == f"{config}:2: field 'lenght': expected a parameter of my_envs:Corridor (length)"
    config.write_text("length: 4\n")
    assert sims.make(f"{user_module}:Corridor", config, length=2).describe()["params"] == {"length": 2}
