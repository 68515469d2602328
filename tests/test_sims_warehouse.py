"""The warehouse robot's rules (docs/simulators.md): moves, pickups, dropoffs, episodes, configuration."""

import pytest

from autocop_cli import sims
from autocop_cli.errors import AutocopError, InputError

PAPER_PATH = "east south east east south pickup south west west south dropoff".split()


def test_the_papers_reference_path_delivers_in_11_actions():
    env = sims.make("warehouse")
    state, _ = env.reset(seed=0)
    assert state == (0, 0, True)
    rewards, events, states = [], [], []
    for i, action in enumerate(PAPER_PATH):
        state, reward, terminated, truncated, info = env.step(action)
        states.append(state)
        rewards.append(reward)
        events.append(info.get("goal_event"))
        assert terminated == (i == len(PAPER_PATH) - 1) and not truncated
    assert states[5] == (2, 3, False) and states[-1] == (4, 1, True)
    assert rewards == [-1.0] * 5 + [10.0] + [-1.0] * 4 + [20.0]
    assert events == [None] * 5 + ["pickup"] + [None] * 4 + ["dropoff"]
    metrics = env.metrics
    assert (metrics["episodes"], metrics["deliveries"], metrics["pickups"], metrics["ticks"]) == (1, 1, 1, 11)


@pytest.mark.parametrize(
    "start, action",
    [((0, 0), "north"), ((0, 0), "west"), ((4, 4), "south"), ((4, 4), "east")],
)
def test_moves_into_the_boundary_leave_the_robot_in_place(start, action):
    env = sims.make("warehouse")
    env.reset(seed=0, state=(*start, True))
    assert env.step(action)[:3] == ((*start, True), -1.0, False)


@pytest.mark.parametrize(
    "state, action",
    [
        ((0, 0, True), "pickup"),  # not at the package
        ((2, 3, False), "pickup"),  # already carrying
        ((4, 1, True), "dropoff"),  # at the desk, carrying nothing
        ((2, 3, False), "dropoff"),  # carrying, not at the desk
    ],
)
def test_wrong_pickups_and_dropoffs_cost_10_and_change_nothing(state, action):
    env = sims.make("warehouse")
    env.reset(seed=0, state=state)
    next_state, reward, terminated, _, info = env.step(action)
    assert (next_state, reward, terminated, dict(info)) == (state, -10.0, False, {})
    assert env.metrics["wrong_pickups"] + env.metrics["wrong_dropoffs"] == 1


def test_reset_in_a_carrying_state_can_deliver():
    env = sims.make("warehouse")
    env.reset(seed=0, state=(4, 1, False))
    assert env.step("dropoff")[:3] == ((4, 1, True), 20.0, True)


def test_episodes_are_truncated_at_max_ticks():
    env = sims.make("warehouse", max_ticks=5)
    env.reset(seed=0)
    flags = [env.step("north")[2:4] for _ in range(5)]
    assert flags == [(False, False)] * 4 + [(False, True)]
    assert env.metrics["episodes"] == 1 and env.metrics["truncated"] == 1


def test_walls_block_moves():
    env = sims.make("warehouse", walls=[[0, 1]])
    env.reset(seed=0)
    assert env.step("east")[0] == (0, 0, True)
    assert env.step("south")[0] == (1, 0, True)


def test_a_random_start_is_a_free_cell_drawn_per_episode():
    env = sims.make("warehouse", start="random", walls=[[1, 1], [2, 2]])
    env.reset(seed=5)
    starts = [env.reset()[0] for _ in range(300)]
    cells = {(x, y) for x, y, _ in starts}
    assert len(cells) == 23 and (1, 1) not in cells and (2, 2) not in cells
    again = sims.make("warehouse", start="random", walls=[[1, 1], [2, 2]])
    again.reset(seed=5)
    assert [again.reset()[0] for _ in range(300)] == starts


def test_one_of_several_packages_is_drawn_per_episode_and_the_state_says_which():
    env = sims.make("warehouse", packages=[[2, 3], [0, 4]])
    drawn = {env.reset(seed=0)[0][3]} | {env.reset()[0][3] for _ in range(40)}
    assert drawn == {0, 1}  # (x, y, available, package)
    for package, cell in enumerate(((2, 3), (0, 4))):
        env.reset(state=(*cell, True, package))
        assert env.step("pickup")[:2] == ((*cell, False, package), 10.0)  # the state was enough
        env.reset(state=(*cell, True, 1 - package))
        assert env.step("pickup")[1] == -10.0
    with pytest.raises(AutocopError, match=r"expected \(x, y, available, package\) with package 0..1"):
        env.reset(state=(2, 3, True))


def test_goal_event_is_a_pure_function_of_the_transition():
    env = sims.make("warehouse")
    assert env.goal_event((2, 3, True), "pickup", (2, 3, False)) == "pickup"
    assert env.goal_event((4, 1, False), "dropoff", (4, 1, True)) == "dropoff"
    assert env.goal_event((0, 0, True), "pickup", (0, 0, True)) is None
    assert env.goal_event((0, 0, True), "east", (0, 1, True)) is None
    assert env.goal_states() == [] and not env.is_goal((2, 3, True))


def test_grid_size_is_configurable():
    env = sims.make("warehouse", size=8, desk=[7, 7], packages=[[6, 6]])
    env.reset(seed=0, state=(7, 7, True))
    assert env.step("south")[0] == (7, 7, True)


@pytest.mark.parametrize(
    "params, field",
    [
        ({"desk": [5, 1]}, "desk"),
        ({"packages": [[2, 3]], "walls": [[2, 3]]}, "packages"),
        ({"packages": []}, "packages"),
        ({"start": "anywhere"}, "start"),
        ({"size": 1}, "size"),
        ({"walls": [[9, 9]]}, "walls"),
    ],
)
def test_bad_configuration_is_one_error_naming_the_field(params, field):
    with pytest.raises(InputError, match=f"field '{field}'"):
        sims.make("warehouse", **params)


def test_reset_rejects_states_outside_the_grid():
    env = sims.make("warehouse", walls=[[1, 1]])
    for state in [(5, 0, True), (1, 1, True), (0, 0, 1), (0, 0)]:
        with pytest.raises(AutocopError, match="warehouse state"):
            env.reset(state=state)
