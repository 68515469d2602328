"""Goal rules: the small expression language of Gymnasium goals, parsed (never evaluated as Python)."""

from __future__ import annotations

import pytest

from autocop_cli.errors import AutocopError
from autocop_cli.sims import goal_params
from autocop_cli.sims.rules import parse_goal, parse_rule

TAXI_STATE = ("row", "col", "passenger", "destination")
TAXI_ACTIONS = ("south", "north", "east", "west", "pickup", "dropoff")


def fires(text, state=(0, 0, 0, 2), action="pickup", reward=-1.0, next_state=(0, 0, 4, 2), terminated=False):
    return parse_rule(text, TAXI_STATE, TAXI_ACTIONS).fires((state, action, reward, next_state, terminated))


@pytest.mark.parametrize(
    "text, expected",
    [
        ("action == pickup and passenger != 4 and next.passenger == 4", True),
        ("action == 'pickup'", True),
        ('action == "dropoff"', False),
        ("terminated", False),
        ("not terminated and reward >= -1", True),
        ("reward < -5 or next.row > 0", False),
        ("(reward == -1 or terminated) and not (col != 0)", True),
        ("reward > -1.5 and reward <= -.5", True),
        ("true", True),
    ],
)
def test_rules_read_the_transition(text, expected):
    assert fires(text) is expected


def test_a_rule_knows_whether_it_needs_the_reward_or_the_termination():
    assert not parse_rule("action == pickup and next.passenger == 4", TAXI_STATE, TAXI_ACTIONS).needs_outcome
    assert parse_rule("terminated and reward > 0", TAXI_STATE, TAXI_ACTIONS).needs_outcome


@pytest.mark.parametrize(
    "text, message",
    [
        ("reward", "expected true or false .* at column 1"),
        ("action > 3", "cannot compare a text with a number by '>' at column 8"),
        ("terminated and 3", "expected true or false .* at column 16"),
        ("speed == 1", "unknown name 'speed': expected reward, terminated, action, row, col"),
        ("__import__('os')", "unknown name '__import__'"),
        ("next.speed == 1", "unknown name 'next.speed'"),
        ("reward >", "expected a value at column 9"),
        ("(terminated", "expected '\\)' at column 12"),
        ("terminated terminated", "expected the end of the rule at column 12"),
        ("reward > 0; import os", "unexpected character at column 11"),
        ("  ", "expected a rule"),
    ],
)
def test_a_bad_rule_is_one_error_naming_the_column(text, message):
    with pytest.raises(AutocopError, match=message):
        parse_rule(text, TAXI_STATE, TAXI_ACTIONS)


def test_goal_flags():
    assert parse_goal("pickup=action == pickup") == ("pickup", "action == pickup")
    for bad in ("pickup", "=terminated", "my goal=terminated", "goal==terminated"):
        with pytest.raises(AutocopError, match="expected EVENT=RULE"):
            parse_goal(bad)
    assert goal_params("gymnasium:Taxi-v4", {"g": "terminated"}) == {"goals": {"g": "terminated"}}
    assert goal_params("driving", None) == {}
    with pytest.raises(AutocopError, match="driving defines its own goals"):
        goal_params("driving", {"g": "terminated"})
