"""SMDP Q-learning and adaptation selection on a small chain whose numbers can be checked by hand."""

from __future__ import annotations

import dataclasses
import json
import re

import pytest

from autocop_cli import learning
from autocop_cli.errors import AutocopError, InputError
from autocop_cli.learning import (
    Adaptation,
    CurveKeeper,
    LearnParams,
    expand_options,
    learn,
    read_adaptations,
    select_adaptations,
    write_adaptations,
)
from autocop_cli.agent import QTable
from autocop_cli.mining import MineParams, Option, OptionSet, StateOptions


class Chain:
    """States (0,) .. (4,). ``right`` moves +1, ``left`` −1, ``stay`` stays; each costs −1 except
    entering (3,), which pays +10. ``terminal``: entering (3,) ends the episode; ``time_limit``:
    the episode is truncated after that many ticks."""

    spec = "chain"
    actions = ["right", "left", "stay"]

    def __init__(self, terminal: bool = False, time_limit: int | None = None) -> None:
        self.terminal = terminal
        self.time_limit = time_limit
        self.episodic = terminal or time_limit is not None
        self.position = 0
        self.ticks = 0
        self.resets = 0
        self.log: list[tuple[int, int]] = []  # (position before, action index) per tick

    @property
    def metrics(self) -> dict[str, float]:
        return {"ticks": self.ticks}

    def reset(self, seed=None, state=None):
        self.position = 0 if state is None else state[0]
        self.resets += 1
        return (self.position,), {}

    def step(self, action):
        self.log.append((self.position, action))
        self.ticks += 1
        move = {0: 1, 1: -1, 2: 0}[action]
        self.position = min(4, max(0, self.position + move))
        reward = 10.0 if (self.position == 3 and move) else -1.0
        terminated = self.terminal and self.position == 3
        truncated = self.time_limit is not None and len(self.log) % self.time_limit == 0
        return (self.position,), reward, terminated, truncated, {}

    def is_goal(self, state):
        return state == (3,)

    def goal_event(self, state, action, next_state):
        return None

    def goal_states(self):
        return [(3,)]

    def describe(self):
        return {"sim": self.spec, "params": {}}


def option_set(per_state: dict[tuple, list[tuple[tuple[str, ...], int, float]]]) -> OptionSet:
    return OptionSet(
        states=tuple(
            StateOptions(state, tuple(Option(actions, count, ret) for actions, count, ret in opts))
            for state, opts in sorted(per_state.items())
        ),
        sim=None,
        params=MineParams(),
        provenance={},
    )


# Options: three rights from (0,) (its trace return 3.0 makes it the greedy first choice), and
# from (3,) an option worth 4.0 so that the bootstrap term of the first update is not zero.
OPTIONS = option_set({(0,): [(("right", "right", "right"), 5, 3.0)], (3,): [(("left", "right"), 1, 4.0)]})
ONE_GREEDY_DECISION = dict(decisions=1, alpha=0.5, gamma=0.5, epsilon=0.0, gate_rollouts=0)


THREE_RIGHTS = ("right", "right", "right")


def test_smdp_target_of_a_three_step_option_with_bootstrap():
    env = Chain(terminal=False)
    result = learn(OPTIONS, env, LearnParams(**ONE_GREEDY_DECISION))
    atomic, options = result.qtable.atomic, result.qtable.options
    assert env.log == [(0, 0), (1, 0), (2, 0)]  # the option ran its three actions, one tick each
    assert (result.decisions, result.ticks, result.options_executed) == (1, 3, 1)
    assert result.samples[(0,)] == {THREE_RIGHTS: 1}
    # rewards −1, −1, +10: Σ γ^i r_i = −1 − 0.5 + 0.25·10 = 1.0; bootstrap γ³·max Q((3,)) = 0.125·4.0
    # Q((0,), o) = 3.0 + 0.5·(1.0 + 0.5 − 3.0) = 2.25
    assert options[(0,)][THREE_RIGHTS] == pytest.approx(2.25)
    # intra-option one-step updates of the primitives it ran
    assert atomic[(0,)] == pytest.approx([0.5 * (-1 + 0.5 * 0.0), 0.0, 0.0])
    assert atomic[(1,)] == pytest.approx([0.5 * (-1 + 0.5 * 0.0), 0.0, 0.0])
    assert atomic[(2,)] == pytest.approx([0.5 * (10 + 0.5 * 4.0), 0.0, 0.0])
    assert (atomic[(3,)], options[(3,)]) == ([0.0, 0.0, 0.0], {("left", "right"): 4.0})


def test_smdp_target_of_a_three_step_option_that_terminates():
    env = Chain(terminal=True)
    result = learn(OPTIONS, env, LearnParams(**ONE_GREEDY_DECISION))
    # no bootstrap after a termination: Q((0,), o) = 3.0 + 0.5·(1.0 − 3.0) = 2.0
    assert result.qtable.options[(0,)][THREE_RIGHTS] == pytest.approx(2.0)
    assert result.qtable.atomic[(2,)][0] == pytest.approx(0.5 * 10)
    assert (result.episodes, env.resets) == (1, 2)  # the episode ended and the next one started


def test_truncation_stops_the_option_and_still_bootstraps():
    env = Chain(terminal=False, time_limit=2)
    result = learn(OPTIONS, env, LearnParams(**ONE_GREEDY_DECISION))
    assert env.log == [(0, 0), (1, 0)]  # stopped after 2 of its 3 actions
    assert result.ticks == 2 and result.episodes == 1
    # Σ γ^i r_i = −1 − 0.5 = −1.5; bootstrap γ²·max Q((2,)) where Q((2,), right) is still 0
    assert result.qtable.options[(0,)][THREE_RIGHTS] == pytest.approx(3.0 + 0.5 * (-1.5 + 0.25 * 0.0 - 3.0))


def test_an_option_that_ends_the_episode_stops_there():
    options = option_set({(0,): [(("right", "right", "right", "left", "left"), 1, 5.0)]})
    env = Chain(terminal=True)
    result = learn(options, env, LearnParams(**ONE_GREEDY_DECISION))
    assert result.ticks == 3 and env.log == [(0, 0), (1, 0), (2, 0)]


def test_intra_option_learning_can_be_turned_off():
    env = Chain(terminal=False)
    result = learn(OPTIONS, env, LearnParams(**ONE_GREEDY_DECISION, intra_option=False))
    assert result.qtable.atomic[(0,)] == [0.0, 0.0, 0.0]
    assert result.qtable.atomic[(1,)] == [0.0, 0.0, 0.0]
    assert result.qtable.options[(0,)][THREE_RIGHTS] == pytest.approx(2.25)


def test_option_values_may_start_at_zero():
    result = learn(OPTIONS, Chain(), LearnParams(**ONE_GREEDY_DECISION, option_init="zero"))
    assert result.qtable.options[(3,)] == {("left", "right"): 0.0}


def test_an_option_and_its_primitive_path_converge_to_the_same_value():
    """Without a decision cost, on a deterministic stretch both estimate the same return, here
    −1 − γ + γ²·10 = 1.0 from (0,) to the terminal (3,): only a cost per decision tells them apart
    (test_decision_cost)."""
    env = Chain(terminal=True)
    result = learn(OPTIONS, env, LearnParams(episodes=3000, alpha=0.1, gamma=0.5, epsilon=0.3, seed=1, decision_cost=0.0))
    assert result.qtable.options[(0,)][THREE_RIGHTS] == pytest.approx(1.0, abs=1e-3)
    assert max(result.qtable.atomic[(0,)]) == pytest.approx(1.0, abs=1e-3)


def test_same_seed_same_table_and_another_seed_another_run():
    options = option_set({(0,): [(("right", "right", "right"), 5, 0.0), (("stay", "right"), 1, 0.0)]})

    def run(seed):
        table = learn(options, Chain(terminal=True), LearnParams(episodes=50, seed=seed)).qtable
        return table.atomic, table.options

    assert run(3) == run(3)
    assert run(3) != run(4)


def test_a_learner_that_keeps_no_curve_learns_the_same_and_holds_no_point_an_episode():
    """The curve has a point an episode (about 150 bytes): `autocop learn` kept them all, asked
    for or not (115 MB after a million decisions on the warehouse, 47 MB without:
    benchmarks/learn_memory.py). keep_curve=False, what the command runs without --curve, keeps
    none and learns the same values; the progress callback still hears every episode."""
    options = option_set({(0,): [(("right", "right", "right"), 5, 0.0), (("stay", "right"), 1, 0.0)]})
    heard: dict[bool, list[int]] = {True: [], False: []}

    def run(keep: bool):
        return learn(options, Chain(terminal=True), LearnParams(episodes=50, seed=3), keep_curve=keep,
                     progress=lambda done, budget: heard[keep].append(done))

    kept, lean = run(True), run(False)
    assert lean.curve is None and len(kept.curve.points) == 51
    assert (lean.qtable.atomic, lean.qtable.options) == (kept.qtable.atomic, kept.qtable.options)
    assert heard[False] == heard[True] == list(range(1, 51))


def test_a_long_run_keeps_a_bounded_curve_whose_totals_stay_exact(monkeypatch):
    """A point an episode made `learn --curve` hold 188 MB after a million warehouse decisions,
    and write a file that grows with the budget (about 25 bytes an episode: `report` refuses a
    document over 64 MB). Beyond CURVE_POINTS the curve keeps every other point, then every
    fourth... (here 10, to see it): the points stay evenly spaced, their totals exact, the last
    one the run's end, and a point's return is the mean of its episodes'."""
    monkeypatch.setattr(learning, "CURVE_POINTS", 10)
    options = option_set({(0,): [(("right", "right", "right"), 5, 0.0), (("stay", "right"), 1, 0.0)]})
    every = learn(options, Chain(terminal=True), LearnParams(episodes=50, seed=3), keep_curve=True)
    monkeypatch.setattr(learning, "CURVE_POINTS", 1_000)
    full = learn(options, Chain(terminal=True), LearnParams(episodes=50, seed=3), keep_curve=True).curve
    monkeypatch.setattr(learning, "CURVE_POINTS", 10)
    kept = every.curve
    assert len(full.points) == 51 and full.points[-1] == kept.points[-1]  # the run's end
    assert 6 <= len(kept.points) <= 11 and set(kept.points) <= set(full.points)
    assert [e for _, e, _ in kept.points] == [0, 8, 16, 24, 32, 40, 48, 50]  # 8 a point, then the rest
    by_episode = dict(full.returns())
    for (_, e0, _), (end, mean) in zip(kept.points, kept.returns()):
        assert mean == pytest.approx(sum(by_episode[e] for e in range(e0 + 1, end + 1)) / (end - e0))

    keeper = CurveKeeper()  # a continuing task's windows: the run's end is its last point
    for window in range(1, 24):
        keeper.add(1000 * window, 0, 2.0 * window)
    ticks = keeper.curve("ticks", (23_500, 0, 47.0))
    assert [t for t, _, _ in ticks.points] == [0, 4000, 8000, 12000, 16000, 20000, 23000, 23500]
    assert ticks.returns()[0] == (4000, 2.0) and ticks.returns()[-1] == (23500, 2.0)


def test_adaptation_tokens_expand_recursively_when_they_run():
    options = option_set({(0,): [(("Context_1", "right"), 2, 9.0)]})
    in_force = {"Context_1": ("Context_2", "right"), "Context_2": ("right",)}
    env = Chain(terminal=True)
    result = learn(options, env, LearnParams(**ONE_GREEDY_DECISION), adaptations_in_force=in_force)
    assert env.log == [(0, 0), (1, 0), (2, 0)] and result.ticks == 3
    assert expand_options(options, Chain.actions, in_force) == {(0,): ((0, 0, 0),)}


def test_a_cycle_of_adaptations_is_rejected_before_learning():
    options = option_set({(0,): [(("Context_1", "right"), 2, 0.0)]})
    env = Chain()
    with pytest.raises(AutocopError, match="cycle: Context_1 -> Context_2 -> Context_1"):
        learn(options, env, LearnParams(decisions=10),
              adaptations_in_force={"Context_1": ("Context_2",), "Context_2": ("Context_1", "right")})
    assert env.log == []


def test_an_unknown_action_or_adaptation_is_rejected():
    with pytest.raises(AutocopError, match="'jump' is not an atomic action"):
        expand_options(option_set({(0,): [(("jump", "right"), 1, 0.0)]}), Chain.actions)
    with pytest.raises(AutocopError, match="nor an adaptation in force"):
        expand_options(option_set({(0,): [(("Context_9", "right"), 1, 0.0)]}), Chain.actions)
    # options mined from an online trace, learned without --in-force: the flag is named
    none_given = r"in force \(none given: --in-force ADAPTATIONS_FILE names them\)$"
    with pytest.raises(AutocopError, match=none_given):
        expand_options(option_set({(0,): [(("Context_9", "right"), 1, 0.0)]}), Chain.actions)
    with pytest.raises(AutocopError, match="nor an adaptation in force$"):
        expand_options(option_set({(0,): [(("Context_9", "right"), 1, 0.0)]}), Chain.actions,
                       adaptations_in_force={"Context_1": ("right",)})


def test_budgets():
    with pytest.raises(AutocopError, match="continuing task"):
        learn(OPTIONS, Chain(), LearnParams(episodes=3))
    with pytest.raises(AutocopError, match="not both"):
        learn(OPTIONS, Chain(terminal=True), LearnParams(episodes=3, decisions=3))
    result = learn(OPTIONS, Chain(terminal=True), LearnParams(episodes=7))
    assert result.episodes == 7
    result = learn(OPTIONS, Chain(terminal=True), LearnParams(decisions=40))
    assert result.decisions == 40 and result.ticks >= 40


# ---- selection ------------------------------------------------------------------------------


def table(rows: dict[tuple, tuple[list[float], list[tuple[tuple[str, ...], int, float]]]]):
    """rows: state -> (atomic values, [(option actions, trace count, learned value)]).
    Returns (Q-table, options); every option counts as tried once."""
    qtable = QTable(list(Chain.actions))
    per_state = {}
    for state, (atomic, opts) in rows.items():
        qtable.atomic[state] = list(atomic)
        qtable.options[state] = {actions: q for actions, _, q in opts}
        per_state[state] = [(actions, count, 0.0) for actions, count, _ in opts]
    return qtable, option_set(per_state)


def test_a_state_gets_an_adaptation_when_its_best_option_is_within_the_tolerance():
    t = table({
        (0,): ([10.0, 0.0, 0.0], [(("right", "right"), 3, 9.6)]),  # 0.4 below: within 0.05 × 10
        (1,): ([5.0, 0.0, 0.0], [(("right", "left"), 3, 4.0)]),  # 1.0 below: not within
    })
    chosen = select_adaptations(*t, tolerance=0.05, select="tolerance")
    assert chosen == [Adaptation("Context_0", (0,), ("right", "right"), 9.6, 10.0, 3)]
    assert select_adaptations(*t, tolerance=0.0, select="tolerance") == []


def test_ties_within_the_tolerance_go_to_the_most_seen_then_the_shorter_option():
    t = table({
        (0,): ([10.0, 0.0, 0.0], [
            (("right", "right", "stay"), 2, 10.3),  # the best value, seen twice
            (("stay", "right", "right"), 7, 9.7),  # within 0.5 of 10.3 and seen most
            (("right", "right"), 7, 9.9),  # as often, and shorter
            (("left", "right", "right"), 50, 9.0),  # seen most but not within the tolerance
        ]),
    })
    (winner,) = select_adaptations(*t, tolerance=0.05, select="tolerance")
    assert winner.actions == ("right", "right") and winner.count == 7


def test_best_option_selection_keeps_every_state_with_an_option():
    t = table({(1,): ([5.0, 0.0, 0.0], [(("right", "left"), 3, 1.0), (("left", "left"), 1, 2.0)])})
    assert select_adaptations(*t, tolerance=0.05, select="tolerance") == []
    (winner,) = select_adaptations(*t, select="best-option")
    assert winner.actions == ("left", "left") and winner.best_atomic_q == 5.0


def test_maneuvers_are_replayed_only_where_an_option_can_win():
    """Grouping options into maneuvers replays each (``same_maneuver``); a state where no option
    reaches the rule's bar gets nothing whatever the grouping, so its options are not replayed,
    and the choice is the one made with every state replayed."""
    t = table({
        (0,): ([10.0, 0.0, 0.0], [(("right", "right"), 3, 10.5), (("stay", "right", "right"), 2, 10.5)]),
        (1,): ([5.0, 0.0, 0.0], [(("right", "left"), 3, 4.0), (("left", "right"), 9, 4.9)]),  # below 5.0
    })
    replayed = []

    def same_maneuver(state, actions):
        replayed.append(state)
        return tuple(a for a in actions if a != "stay")  # staying first changes nothing here

    (winner,) = select_adaptations(*t, same_maneuver=same_maneuver)
    assert winner.state == (0,) and winner.actions == ("right", "right") and winner.count == 5
    assert replayed == [(0,), (0,)]
    replayed.clear()  # the tolerance rule's bar is lower: (1,) is within 0.05 × 10 of its best
    assert [a.state for a in select_adaptations(*t, select="tolerance", same_maneuver=same_maneuver)] == [(0,), (1,)]
    assert replayed == [(0,), (0,), (1,), (1,)]


def test_an_option_never_tried_while_learning_is_not_chosen():
    qtable, options = table({(0,): ([0.0, 0.0, 0.0], [(("right", "right"), 3, 9.0)])})
    samples = {(0,): {("right", "right"): 0}}
    assert select_adaptations(qtable, options, samples, select="best-option") == []
    assert len(select_adaptations(qtable, options, None, select="best-option")) == 1


# ---- adaptations.yaml -----------------------------------------------------------------------


def test_adaptations_file_round_trip_sorted_by_state(tmp_path):
    path = tmp_path / "adaptations.yaml"
    adaptations = [
        Adaptation("Context_60_0_1", (60, 0, 1), ("steer_left", "steer_right"), 7.25, 7.3, 656),
        Adaptation("Context_2_3_1", (2, 3, 1), ("south", "dropoff"), 1.0, 1.0, 4),
    ]
    write_adaptations(path, adaptations, actions=["a", "b"], sim={"sim": "driving", "params": {}},
                      qtable="qtable.json", provenance={"seed": 0}, selection={"select": "tolerance"})
    text = path.read_text()
    assert text.startswith('{"schema":"autocop/adaptations@1",\n')
    loaded = read_adaptations(path)
    assert list(loaded.adaptations) == sorted(adaptations, key=lambda a: a.state[0])
    assert (loaded.actions, loaded.qtable, loaded.sim["sim"]) == (("a", "b"), "qtable.json", "driving")

def _adaptations_document(adaptations, **fields):
    return {
        "schema": "autocop/adaptations@1", **fields,
        "adaptations": [
            {"context": a.context, "state": list(a.state), "actions": list(a.actions), "q": round(a.q, 6),
             "best_atomic_q": round(a.best_atomic_q, 6), "count": a.count}
            for a in adaptations
        ],
        "rejected": [], "unchecked": [],
    }


def test_adaptations_file_is_json_and_yaml_of_its_document(tmp_path):
    import yaml

    path = tmp_path / "adaptations.yaml"
    fields = {"provenance": {"seed": 0}, "sim": None, "actions": ["a", "b"], "qtable": None, "selection": {}}
    plain = [
        Adaptation("Context_2_3_false", (2, 3, False), ("south", "Context_2_4_false"), -1e-7, 1e5 / 3, 4),
        Adaptation("Context_60_0_1", (60, 0, 1), ("steer_left", "steer_right"), 7.25, 1 / 3, 656),
    ]
    write_adaptations(path, plain, actions=["a", "b"], sim=None, qtable=None, provenance={"seed": 0})
    text = path.read_text()
    # one adaptation a line; JSON, which YAML reads as the same document
    assert text.splitlines()[-6] == (
        '{"context":"Context_60_0_1","state":[60,0,1],"actions":["steer_left","steer_right"],'
        '"q":7.25,"best_atomic_q":0.333333,"count":656}'
    )
    assert json.loads(text) == yaml.safe_load(text) == _adaptations_document(plain, **fields)
    odd = [Adaptation("Context_x_y", ("x y", "60", "on"), ('q"uote', "a b", "é"), 1.5, -2.0, 1)]
    write_adaptations(path, odd, actions=["a", "b"], sim=None, qtable=None, provenance={"seed": 0})
    assert json.loads(path.read_text()) == yaml.safe_load(path.read_text()) == _adaptations_document(odd, **fields)



@pytest.mark.parametrize(
    "entry, field",
    [
        ("{context: Context_1, state: [2], actions: [a], q: 1, best_atomic_q: 1, count: 1}", "adaptations[0].context"),
        ("{context: Context_1, state: [1], actions: [], q: 1, best_atomic_q: 1, count: 1}", "adaptations[0].actions"),
        ("{context: Context_1, state: [1], actions: [a], q: x, best_atomic_q: 1, count: 1}", "adaptations[0].q"),
        ("{context: Context_1, state: [1], actions: [a], q: 1, best_atomic_q: 1, count: -1}", "adaptations[0].count"),
        ("{context: Context_1, state: 1, actions: [a], q: 1, best_atomic_q: 1, count: 1}", "adaptations[0].state"),
    ],
)
def test_a_bad_adaptations_file_names_the_field(tmp_path, entry, field):
    path = tmp_path / "adaptations.yaml"
    path.write_text(f"schema: autocop/adaptations@1\nactions: [a]\nadaptations:\n- {entry}\n")
    with pytest.raises(InputError, match=re.escape(f"field '{field}'")):
        read_adaptations(path)


def test_learning_can_continue_from_an_earlier_table():
    earlier = QTable(list(Chain.actions), atomic={(0,): [1.0, 2.0, 3.0]}, options={(0,): {THREE_RIGHTS: 7.0}})
    env = Chain(terminal=True)
    result = learn(OPTIONS, env, LearnParams(**ONE_GREEDY_DECISION), start_from=earlier)
    # the option (7.0) is greedy; its target is 1.0: 7.0 + 0.5·(1.0 − 7.0) = 4.0
    assert result.qtable.options[(0,)][THREE_RIGHTS] == pytest.approx(4.0)
    assert result.qtable.atomic[(0,)][1:] == [2.0, 3.0]
    with pytest.raises(AutocopError, match="actions"):
        learn(OPTIONS, env, LearnParams(decisions=1), start_from=QTable(["up", "down"]))
    # A table of another simulator with the same actions and states (FrozenLake's 8x8 for its 4x4)
    # is taken, and said: it was taken without a word.
    heard: list[str] = []
    elsewhere = QTable(list(Chain.actions), atomic={(0,): [1.0, 2.0, 3.0]}, sim={"sim": "elsewhere", "params": {}})
    learn(OPTIONS, env, LearnParams(**ONE_GREEDY_DECISION), start_from=elsewhere, on_warning=heard.append)
    assert heard == [f"the Q-table to start from was learned on 'elsewhere', and learning runs on '{env.spec}'"]
    heard.clear()
    # The same simulator in another regime (other parameters) was taken without a word too.
    described = env.describe()
    regimes = QTable(list(Chain.actions), atomic={(0,): [1.0, 2.0, 3.0]},
                     sim={"sim": described["sim"], "params": {**described["params"], "length": 99}})
    learn(OPTIONS, env, LearnParams(**ONE_GREEDY_DECISION), start_from=regimes, on_warning=heard.append)
    now = described["params"].get("length")
    assert heard == [f"the Q-table to start from was learned on '{env.spec}' with other parameters (length 99, now {now!r})"]
    heard.clear()
    same = QTable(list(Chain.actions), atomic={(0,): [1.0, 2.0, 3.0]}, sim=described)
    learn(OPTIONS, env, LearnParams(**ONE_GREEDY_DECISION), start_from=same, on_warning=heard.append)
    assert heard == []
    # One that does not fit is the error alone (the warning came first: two lines for one slip).
    other = QTable(["up", "down"], sim={"sim": "elsewhere", "params": {}})
    with pytest.raises(AutocopError, match="actions"):
        learn(OPTIONS, env, LearnParams(decisions=1), start_from=other, on_warning=heard.append)
    assert heard == []
    learn(OPTIONS, env, LearnParams(**ONE_GREEDY_DECISION), start_from=earlier, on_warning=heard.append)
    assert heard == []  # a table that names no simulator, or this one
    # so are options mined from a trace of another simulator (learn --sim: a model of the system)
    mined_elsewhere = dataclasses.replace(OPTIONS, sim={"sim": "elsewhere", "params": {}})
    learn(mined_elsewhere, env, LearnParams(**ONE_GREEDY_DECISION), on_warning=heard.append)
    assert heard == [f"the options were mined from a trace of 'elsewhere', and learning runs on '{env.spec}'"]


def test_max_ticks_truncates_an_episode_inside_an_option():
    env = Chain(terminal=True)
    result = learn(OPTIONS, env, LearnParams(**ONE_GREEDY_DECISION, max_ticks=2))
    assert env.log == [(0, 0), (1, 0)] and result.episodes == 1


def test_a_deterministic_replay_tells_maneuvers_apart_as_a_seeded_one_does(monkeypatch):
    """Selection replays every candidate option; where the copy of the simulator says it is
    deterministic the replays skip the seeded reset, and each option's signature (hence the
    maneuvers, hence the selection) is the one the seeded replay gives."""
    from autocop_cli import learning
    from autocop_cli.sims import make

    class Seeded:
        """A copy that does not say it is deterministic: its replays are seeded."""

        def __init__(self, env):
            self.env, self.seeds, self.actions = env, [], env.actions

        def reset(self, seed=None, state=None):
            self.seeds.append(seed)
            return self.env.reset(seed=seed, state=state)

        def step(self, action):
            return self.env.step(action)

    options = [("straight", "steer_left", "steer_right"), ("steer_right", "steer_left", "steer_right"),
               ("speed_up", "speed_up"), ("steer_left",) * 3, ("slow_down", "steer_left")]
    for spec, state in (("driving", (60, 0, 1)), ("driving", (60, 0, 4)), ("warehouse", (0, 0, True))):
        said = learning.replay_signature(make(spec))
        seeded = Seeded(learning._replay_env(make(spec)))
        monkeypatch.setattr(learning, "_replay_env", lambda env: seeded)
        unsaid = learning.replay_signature(make(spec))
        monkeypatch.undo()
        actions = options if spec == "driving" else [("east", "south"), ("south", "east"), ("pickup", "east")]
        assert [said(state, a) for a in actions] == [unsaid(state, a) for a in actions]
        assert seeded.seeds == [0] * len(actions)
    same = learning.replay_signature(make("driving"))
    assert same((60, 0, 1), options[0]) == same((60, 0, 1), options[1])  # steering right in lane 0 is idle


def test_a_replay_signature_steps_names_and_leaves_an_unknown_one_its_own_maneuver():
    """The replay steps an option's actions by index, as the simulator would look the names up;
    an action the simulator lacks (an adaptation's name in a composed option) makes the option
    a maneuver of its own, whatever came before it."""
    from autocop_cli import learning
    from autocop_cli.sims import make

    signature = learning.replay_signature(make("driving"))
    replay = learning._replay_env(make("driving"))
    replay.reset(state=(60, 0, 4))
    by_name = tuple(replay.step(name)[:3] + (None,) for name in ("speed_up", "slow_down", "steer_left"))
    assert signature((60, 0, 4), ("speed_up", "slow_down", "steer_left")) == by_name
    composed = ("straight", "Context_60_0_1")
    assert signature((60, 0, 4), composed) is composed
