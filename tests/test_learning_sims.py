"""The adaptations learned from the committed traces are maneuvers a domain expert would accept.

Options are mined from ``traces/driving.jsonl`` and ``traces/warehouse.jsonl`` with the mining
library, learned with the defaults (the paper's), and every adaptation is replayed open-loop
from its state in a simulator where no new traffic arrives.
"""

from __future__ import annotations

from collections import deque
from functools import lru_cache
from pathlib import Path

import pytest

from autocop_cli import sims
from autocop_cli.agent import QParams
from autocop_cli.learning import LearnParams, learn, selection_margin
from autocop_cli.mining import mine_trace

TRACES = Path(__file__).resolve().parent.parent / "traces"
GAMMA = QParams().gamma
PAPER_OVERTAKES = {  # the paper's Table 1 and docs/simulators.md
    (60, 0, 1): ("steer_left", "steer_right"),
    (60, 0, 2): ("straight", "steer_left", "steer_right"),
    (50, 0, 1): ("steer_left", "speed_up", "steer_right"),
}
REPLAY_PARAMS = {"driving": {"traffic": False}, "warehouse": {}}


@lru_cache(maxsize=None)
def mined(sim: str):
    return mine_trace(TRACES / f"{sim}.jsonl")


@lru_cache(maxsize=None)
def learned(sim: str, seed: int = 0):
    return learn(mined(sim), sims.make(sim), LearnParams(seed=seed))


def replay(sim: str, state: tuple, actions: tuple[str, ...]):
    """Run ``actions`` open-loop from ``state``: (states visited, rewards, last goal event,
    terminated, metrics)."""
    env = sims.make(sim, **REPLAY_PARAMS[sim])
    env.reset(seed=0, state=state)
    visited, rewards, event, terminated = [], [], None, False
    for action in actions:
        next_state, reward, terminated, truncated, info = env.step(action)
        visited.append(next_state)
        rewards.append(reward)
        event = info.get("goal_event")
        if terminated or truncated:
            break
    return visited, rewards, event, terminated, env.metrics


def smdp_return(result, visited, rewards, terminated) -> float:
    """Σ γ^i r_i + γ^k max_b Q(s', b): what the learner estimates for an option."""
    end = visited[-1]
    tail = 0.0 if terminated else max(
        result.qtable.atomic.get(end, [0.0]) + list(result.qtable.options.get(end, {}).values())
    )
    return sum(GAMMA**i * r for i, r in enumerate(rewards)) + GAMMA ** len(rewards) * tail


# A state the warehouse's episodes seldom reach may see its best option never tried in the
# default 600 episodes (seed 0: (3, 0, false), whose best option keeps its starting guess and so
# takes no part in selection); with twice the budget every seed tried here finds it.
BEST_OPTION_BUDGET = {"driving": {}, "warehouse": {"episodes": 1200}}


@pytest.mark.parametrize("sim, seed", [("driving", 0), ("warehouse", 0), ("warehouse", 1)])
def test_every_adaptation_reaches_the_goal_safely_and_is_among_the_best_options(sim, seed):
    result = learn(mined(sim), sims.make(sim), LearnParams(seed=seed, **BEST_OPTION_BUDGET[sim]))
    assert result.adaptations, "no adaptation learned"
    env = sims.make(sim)
    margin = selection_margin(result.qtable, LearnParams().completed().tolerance)
    by_state = {entry.state: entry.options for entry in mined(sim).states}
    for adaptation in result.adaptations:
        visited, rewards, event, terminated, metrics = replay(sim, adaptation.state, adaptation.actions)
        where = f"{adaptation.context} {adaptation.actions}"
        assert env.is_goal(visited[-1]) or event is not None, f"{where} ends in {visited[-1]}"
        assert metrics.get("crashes", 0) == 0, f"{where} crashes"
        assert metrics.get("wrong_pickups", 0) == metrics.get("wrong_dropoffs", 0) == 0, where
        achieved = smdp_return(result, visited, rewards, terminated)
        best = max(
            smdp_return(result, *_outcome(replay(sim, adaptation.state, option.actions)))
            for option in by_state[adaptation.state]
        )
        assert achieved >= best - margin, f"{where}: return {achieved:.3f}, best option {best:.3f}"


def _outcome(replayed):
    visited, rewards, _, terminated, _ = replayed
    return visited, rewards, terminated


def test_the_overtakes_are_the_papers():
    """(60,0,1), (60,0,2) and (50,0,1), where they get an adaptation, are exactly the paper's
    overtake. In (60,0,2) the trace holds (steer_right, steer_left, steer_right) far more often
    than the paper's (straight, steer_left, steer_right) — in lane 0 steer_right changes nothing,
    and it is the recording agent's greedy choice — but the two are one maneuver, written without
    the idle steer."""
    for seed in range(10):
        for adaptation in learned("driving", seed).adaptations:
            paper = PAPER_OVERTAKES.get(adaptation.state)
            if paper is not None:
                assert adaptation.actions == paper, (seed, adaptation)


def test_options_that_are_one_maneuver_are_merged_and_written_with_the_base_action():
    options = {o.actions: o for o in next(e for e in mined("driving").states if e.state == (60, 0, 2)).options}
    idle = ("steer_right", "steer_left", "steer_right")
    paper = PAPER_OVERTAKES[(60, 0, 2)]
    assert options[idle].count > options[paper].count  # the trace's favourite has the idle steer
    result = learned("driving")
    (chosen,) = [a for a in result.adaptations if a.state == (60, 0, 2)]
    assert chosen.actions == paper
    assert chosen.count >= options[idle].count + options[paper].count


def test_an_overtake_is_learned_for_the_default_seed_and_at_least_8_of_10_seeds():
    def has_overtake(seed):
        return any(a.state in PAPER_OVERTAKES for a in learned("driving", seed).adaptations)

    assert has_overtake(0)
    assert sum(has_overtake(seed) for seed in range(10)) >= 8


def test_the_warehouse_delivery_from_2_3_carrying_takes_the_fewest_ticks():
    (adaptation,) = [a for a in learned("warehouse").adaptations if a.state == (2, 3, False)]
    visited, rewards, event, terminated, _ = replay("warehouse", adaptation.state, adaptation.actions)
    assert event == "dropoff" and terminated
    assert len(rewards) == fewest_ticks_to_dropoff((2, 3, False)) == 5  # 4 moves and the dropoff


def fewest_ticks_to_dropoff(start: tuple) -> int:
    """Breadth-first search over the warehouse's (deterministic) transitions."""
    env = sims.make("warehouse")
    frontier, seen = deque([(start, 0)]), {start}
    while frontier:
        state, depth = frontier.popleft()
        for action in env.actions:
            env.reset(seed=0, state=state)
            next_state, _, _, _, info = env.step(action)
            if info.get("goal_event") == "dropoff":
                return depth + 1
            if next_state not in seen:
                seen.add(next_state)
                frontier.append((next_state, depth + 1))
    raise AssertionError("no dropoff reachable")


def test_the_default_learning_run_is_reproducible():
    first = learn(mined("warehouse"), sims.make("warehouse"), LearnParams(seed=3))
    second = learn(mined("warehouse"), sims.make("warehouse"), LearnParams(seed=3))
    assert first.adaptations == second.adaptations
    assert first.qtable.atomic == second.qtable.atomic and first.qtable.options == second.qtable.options
