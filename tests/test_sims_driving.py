"""The driving simulator's rules (docs/simulators.md): overtakes, crashes, traffic, rewards, metrics."""

import random

import pytest

from autocop_cli import sims
from autocop_cli.agent import train_atomic
from autocop_cli.errors import AutocopError
from autocop_cli.sims.base import metric_reader


def run(env, actions):
    """The states and rewards of taking ``actions`` in order."""
    states, rewards = [], []
    for action in actions:
        state, reward, terminated, truncated, _ = env.step(action)
        assert not terminated and not truncated  # a continuing task
        states.append(state)
        rewards.append(reward)
    return states, rewards


def quiet(**params):
    env = sims.make("driving", traffic=False, **params)
    return env


def test_overtake_at_60_is_steer_left_then_steer_right():
    env = quiet()
    env.reset(seed=0, state=(60, 0, 1))
    states, rewards = run(env, ["steer_left", "steer_right"])
    assert states == [(60, 1, 4), (60, 0, 4)]
    assert rewards == [-5.0, 8.0]
    assert env.metrics["overtaken"] == 1 and env.metrics["crashes"] == 0


def test_overtake_at_50_is_steer_left_speed_up_steer_right():
    env = quiet()
    env.reset(seed=0, state=(50, 0, 1))
    states, _ = run(env, ["steer_left", "speed_up", "steer_right"])
    assert states == [(50, 1, 4), (60, 1, 4), (60, 0, 4)]
    assert env.metrics["overtaken"] == 1 and env.metrics["crashes"] == 0


def test_holding_60_in_lane_0_after_a_vehicle_appears_crashes():
    env = sims.make("driving", spawn_probability=1.0)
    env.reset(seed=0, state=(60, 0, 4))
    states, rewards = run(env, ["straight"] * 3)
    # The vehicle appears 500 m ahead (2 ticks at a closing 300 m a tick), then 200 m, then hit.
    assert states == [(60, 0, 2), (60, 0, 1), (0, 0, 4)]
    assert rewards == [0.0, 0.0, -8.0]
    assert env.metrics["crashes"] == 1 and env.metrics["vehicles"] == 1


def test_a_vehicle_in_lane_0_counts_as_ahead_while_the_car_is_in_lane_1():
    env = sims.make("driving", spawn_probability=1.0)
    env.reset(seed=0, state=(60, 1, 4))
    states, _ = run(env, ["straight"] * 3)
    assert states == [(60, 1, 2), (60, 1, 1), (60, 1, 4)]
    assert env.metrics["overtaken"] == 1 and env.metrics["crashes"] == 0


def test_the_next_vehicle_appears_only_after_three_empty_ticks():
    env = sims.make("driving", spawn_probability=1.0)
    env.reset(seed=0, state=(60, 0, 1))
    states, _ = run(env, ["steer_left", "steer_right", "straight", "straight"])
    # Overtaken on tick 0; ticks 1 and 2 must stay empty; a vehicle appears at the end of tick 3.
    assert states == [(60, 1, 4), (60, 0, 4), (60, 0, 4), (60, 0, 2)]
    assert env.metrics["vehicles"] == 1


def test_cooldown_is_a_parameter():
    env = sims.make("driving", spawn_probability=1.0, spawn_cooldown=0)
    env.reset(seed=0, state=(60, 0, 1))
    states, _ = run(env, ["steer_left"])
    assert states == [(60, 1, 2)]  # removed and replaced within the same tick


def first_spawn_tick(seed, **params):
    env = sims.make("driving", **params)
    env.reset(seed=seed, state=(30, 0, 4))  # at 30 km/h a vehicle is never reached
    for tick in range(1000):
        env.step("straight")
        if env.metrics["vehicles"]:
            return tick
    return None


def test_vehicles_appear_with_probability_0_1_a_tick():
    ticks = [first_spawn_tick(seed) for seed in range(1500)]
    mean_wait = sum(ticks) / len(ticks)  # geometric: mean (1 - p) / p = 9
    assert 8.2 < mean_wait < 9.8
    assert sum(t == 0 for t in ticks) / len(ticks) == pytest.approx(0.1, abs=0.03)


def test_no_traffic_when_traffic_is_off():
    assert first_spawn_tick(0, traffic=False) is None
    assert first_spawn_tick(0, spawn_probability=0.0) is None


def test_a_vehicle_left_far_behind_is_out_of_range():
    env = sims.make("driving", spawn_probability=1.0)
    env.reset(seed=0, state=(0, 0, 4))
    run(env, ["straight"] * 3)  # appears at 500 m, drifts away 300 m a tick: 800, 1100: removed
    assert env.metrics["vehicles"] == 1
    run(env, ["straight"] * 3)  # three empty ticks, then the next one appears
    assert env.metrics["vehicles"] == 2


@pytest.mark.parametrize(
    "start, action, next_state, reward",
    [
        ((60, 0, 4), "straight", (60, 0, 4), 8.0),  # the goal
        ((60, 0, 4), "speed_up", (70, 0, 4), -6.0),  # over the limit
        ((60, 0, 4), "slow_down", (50, 0, 4), -6.0),  # too slow
        ((60, 0, 4), "steer_left", (60, 1, 4), -5.0),  # wrong lane
        ((60, 1, 4), "speed_up", (70, 1, 4), -6.0),  # speed before lane
        ((60, 0, 2), "straight", (60, 0, 1), 0.0),  # at the limit, a vehicle close
        ((80, 0, 4), "speed_up", (80, 0, 4), -6.0),  # speed capped at 80
        ((0, 0, 4), "slow_down", (0, 0, 4), -6.0),  # speed floored at 0
        ((60, 1, 4), "steer_left", (60, 1, 4), -5.0),
    ],
)
def test_reward_rules(start, action, next_state, reward):
    env = quiet()
    env.reset(seed=0, state=start)
    assert env.step(action)[:2] == (next_state, reward)


def test_the_speed_limit_is_configurable():
    env = quiet(speed_limit=80)
    assert env.goal_states() == [(80, 0, 4)]
    env.reset(seed=0, state=(70, 0, 4))
    assert env.step("speed_up")[:2] == ((80, 0, 4), 8.0)
    assert env.is_goal((80, 0, 4)) and not env.is_goal((60, 0, 4))


def test_a_scheduled_speed_limit_change_moves_the_goal_and_the_rewards():
    env = quiet()
    env.schedule_change(2, "speed_limit", 80)
    env.reset(seed=0, state=(60, 0, 4))
    _, rewards = run(env, ["straight"] * 4)
    assert rewards == [8.0, 8.0, -6.0, -6.0]  # ticks 2 and 3 run under the new limit
    assert env.goal_states() == [(80, 0, 4)]
    assert env.metrics["too_slow"] == 2
    assert env.describe()["schedule"] == [{"tick": 2, "param": "speed_limit", "value": 80}]
    env.reset(seed=0, state=(60, 0, 4))  # a seeded reset restores the limit and re-arms
    assert env.goal_states() == [(60, 0, 4)]
    assert run(env, ["straight"] * 3)[1] == [8.0, 8.0, -6.0]


def test_a_bad_scheduled_change_is_rejected_at_once():
    with pytest.raises(AutocopError, match="speed_limit"):
        quiet().schedule_change(10, "speed_limit", 65)


def test_metrics_are_counted_every_tick():
    env = quiet()
    env.reset(seed=0, state=(60, 0, 4))
    run(env, ["steer_left", "straight", "speed_up", "steer_right", "slow_down", "slow_down"])
    metrics = env.metrics
    assert metrics["ticks"] == 6
    assert metrics["wrong_lane"] == 3
    assert metrics["over_limit"] == 2  # (70, 1) and (70, 0)
    assert metrics["too_slow"] == 1
    assert metrics["distance"] == 10 * (60 + 60 + 70 + 70 + 60 + 50)


def test_one_metric_read_alone_is_the_metrics_value():
    # The control loop reads crashes around every adaptation through metric_reader; it must
    # agree with the whole mapping, counters and visit-based counts alike, across a change.
    env = sims.make("driving")
    env.schedule_change(300, "speed_limit", 80)
    env.reset(seed=3)
    read = metric_reader(env)
    choices = random.Random(2)
    for t in range(600):
        env.step(choices.randrange(5))
        if t % 97 == 0 or t == 599:
            metrics = env.metrics
            assert {name: read(name) for name in metrics} == metrics
    assert env.metrics["crashes"] > 0 and env.metrics["over_limit"] > 0


def test_an_environment_without_metric_is_read_through_its_metrics():
    class Counting:
        metrics = {"crashes": 4}

    assert metric_reader(Counting())("crashes") == 4


def test_reset_can_start_in_every_state_that_can_arise():
    env = sims.make("driving")
    for speed in range(40, 90, 10):
        for lane in (0, 1):
            for proximity in (1, 2, 3, 4):
                assert env.reset(state=(speed, lane, proximity))[0] == (speed, lane, proximity)
    with pytest.raises(AutocopError, match="above the vehicles"):
        env.reset(state=(30, 0, 2))
    with pytest.raises(AutocopError, match="expected speed"):
        env.reset(state=(65, 0, 4))


def test_reset_places_a_vehicle_where_the_simulator_itself_would_have_it():
    # At 60 km/h a vehicle appears at 500 m (proximity 2) and is then at 200 m (proximity 1):
    # from (60, 0, 1) slowing to 50 km/h closes the last 200 m, a crash.
    env = quiet()
    env.reset(seed=0, state=(60, 0, 1))
    assert env.step("slow_down")[:2] == ((0, 0, 4), -8.0)


def test_actions_by_name_or_index_and_unknown_actions():
    env = quiet()
    env.reset(seed=0)
    assert env.step(2)[0] == (10, 0, 4)
    assert env.step("speed_up")[0] == (20, 0, 4)
    with pytest.raises(AutocopError, match="unknown action 'fly'"):
        env.step("fly")


def test_the_same_seed_gives_the_same_run():
    def trajectory(seed):
        rows = []
        train_atomic(sims.make("driving"), steps=3000, seed=seed, on_ticks=lambda ticks: rows.extend(tick[:7] for tick in ticks))
        return rows

    assert trajectory(3) == trajectory(3)
    assert trajectory(3) != trajectory(4)


def test_step_returns_the_shared_read_only_info():
    env = sims.make("driving")
    env.reset(seed=0)
    info = env.step("straight")[4]
    assert dict(info) == {}
    with pytest.raises(TypeError):
        info["x"] = 1  # type: ignore[index]
