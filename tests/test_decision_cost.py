"""The decision cost η in learning's targets, the paper's selection rule, the no-regression gate,
and the trade-off table of ``evaluate --decision-costs``."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from autocop_cli.agent import QTable, load_qtable
from autocop_cli.learning import (
    Adaptation,
    LearnParams,
    check_adaptation,
    choose_option,
    learn,
    read_adaptations,
    select_adaptations,
)
from autocop_cli.mining import read_options
from autocop_cli.sims import make
from autocop_cli.sims.base import BadReward
from autocop_cli.stats import poisson_interval, summarize_counts
from tests.test_learning import OPTIONS, THREE_RIGHTS, Chain, option_set, table

ROOT = Path(__file__).resolve().parent.parent
ETA = 0.5
ONE_DECISION = dict(decisions=1, alpha=0.5, gamma=0.5, epsilon=0.0, gate_rollouts=0, decision_cost=ETA)


def run_cli(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "autocop_cli", *args], capture_output=True, text=True, cwd=cwd)


# ---- the targets ----------------------------------------------------------------------------


def test_an_option_pays_the_cost_once_its_primitives_once_each():
    env = Chain(terminal=False)
    result = learn(OPTIONS, env, LearnParams(**ONE_DECISION))
    atomic, options = result.qtable.atomic, result.qtable.options
    # the option's start value is its trace return minus η: 3.0 − 0.5; its SMDP target
    # Σ γ^i r_i − η + γ³·max Q((3,)) = 1.0 − 0.5 + 0.125·(4.0 − 0.5)
    start = 3.0 - ETA
    assert options[(0,)][THREE_RIGHTS] == pytest.approx(start + 0.5 * (1.0 - ETA + 0.125 * (4.0 - ETA) - start))
    # each primitive it ran, as a decision of its own, pays η
    assert atomic[(0,)][0] == pytest.approx(0.5 * (-1 - ETA))
    assert atomic[(2,)][0] == pytest.approx(0.5 * (10 - ETA + 0.5 * (4.0 - ETA)))


def test_ticks_that_spell_an_option_update_it_with_one_decisions_cost():
    """Three atomic decisions that spell the option give it the target of one decision."""
    options = option_set({(0,): [(THREE_RIGHTS, 5, -100.0)]})  # never the greedy choice
    env = Chain(terminal=True)
    result = learn(options, env, LearnParams(decisions=3, alpha=1.0, gamma=0.5, epsilon=0.0, gate_rollouts=0,
                                              decision_cost=ETA), start_from=_chain_table())
    assert env.log == [(0, 0), (1, 0), (2, 0)]  # greedy atomic: right, three times
    assert result.samples[(0,)] == {THREE_RIGHTS: 1}
    assert result.qtable.options[(0,)][THREE_RIGHTS] == pytest.approx(-1 - 0.5 + 0.25 * 10 - ETA)


def test_with_a_cost_an_option_beats_the_primitive_path_it_abbreviates():
    """On a deterministic stretch the option and its path earn the same rewards; the path pays η
    at every tick, the option once: −1 − γ + γ²·10 − η against that minus η(γ + γ²)."""
    env = Chain(terminal=True)
    result = learn(OPTIONS, env, LearnParams(episodes=3000, gamma=0.5, epsilon=0.3, seed=1, decision_cost=1.0))
    option, atomic = result.qtable.options[(0,)][THREE_RIGHTS], max(result.qtable.atomic[(0,)])
    assert option == pytest.approx(1.0 - 1.0, abs=1e-3)
    assert atomic == pytest.approx(1.0 - 1.0 * (1 + 0.5 + 0.25), abs=1e-3)
    assert [(a.state, a.actions) for a in result.adaptations] == [((0,), THREE_RIGHTS)]


# ---- selection ------------------------------------------------------------------------------


def test_the_paper_rule_keeps_an_option_only_where_it_has_the_highest_value():
    t = table({
        (0,): ([10.0, 0.0, 0.0], [(("right", "right"), 3, 9.6)]),  # below the best atomic
        (1,): ([5.0, 0.0, 0.0], [(("right", "left"), 9, 5.1), (("left", "right"), 1, 5.3)]),
    })
    (chosen,) = select_adaptations(*t)
    assert chosen == Adaptation("Context_1", (1,), ("left", "right"), 5.3, 5.0, 1)  # the best, not the most seen
    assert choose_option([(("a",), 1, 1.0), (("b",), 2, 1.0)], 1.0) == (("b",), 2, 1.0)  # a tie: most seen


@settings(max_examples=200, deadline=None)
@given(st.lists(st.tuples(
    st.lists(st.floats(-50, 50), min_size=3, max_size=3),
    st.lists(st.tuples(st.sampled_from(["right", "left", "stay"]), st.integers(1, 9), st.floats(-50, 50)),
             min_size=1, max_size=4, unique_by=lambda o: o[0]),
), min_size=1, max_size=5))
def test_no_option_below_the_best_atomic_value_is_ever_selected(rows):
    t = table({(i,): (atomic, [((a, a), n, q) for a, n, q in opts]) for i, (atomic, opts) in enumerate(rows)})
    for adaptation in select_adaptations(*t):
        assert adaptation.q >= adaptation.best_atomic_q == max(t[0].atomic[adaptation.state])


def test_learning_at_zero_cost_selects_nothing_below_the_best_atomic_value():
    options = read_options(ROOT / "generated" / "driving" / "options.yaml")
    result = learn(options, make("driving"), LearnParams(decision_cost=0.0, gate_rollouts=0),
                   start_from=load_qtable(ROOT / "traces" / "driving.qtable.json"))
    for adaptation in result.adaptations:
        learned = [q for q, n in zip(result.qtable.atomic[adaptation.state], result.atomic_samples[adaptation.state]) if n]
        assert adaptation.q >= max(learned) == adaptation.best_atomic_q


# ---- the gate -------------------------------------------------------------------------------


class NoStartChain(Chain):
    def reset(self, seed=None, state=None):
        if state is not None:
            raise NotImplementedError("this system starts only where it starts")
        return super().reset(seed)


class NaNChain(Chain):
    def step(self, action):
        state, reward, terminated, truncated, info = super().step(action)
        return state, float("nan") if state == (3,) else reward, terminated, truncated, info


def _chain_table() -> QTable:
    qtable = QTable(list(Chain.actions))  # the greedy atomic policy goes right, to (3,)
    for position in range(5):
        qtable.atomic[(position,)] = [1.0, 0.0, 0.0]
    return qtable


def test_the_gate_rejects_an_option_worse_than_the_atomic_policy():
    detour = Adaptation("Context_1", (1,), ("left", "left"), 9.0, 1.0, 1)  # away from the goal and back
    check = check_adaptation(Chain(terminal=True), _chain_table(), detour, (1, 1), 5, 0.0)
    assert check.verdict == "rejected"
    # atomic from (1,): right, right: −1 + 10; the detour: −1 −1, then right ×3: −1 −1 +10
    assert (check.option.mean, check.atomic.mean, check.difference.mean) == (6.0, 9.0, -3.0)
    assert check.line() == "rejected Context_1: return 6 [6, 6] vs atomic 9 [9, 9] (difference -3 [-3, -3])"
    shortcut = Adaptation("Context_1", (1,), ("right", "right"), 9.0, 1.0, 1)
    assert check_adaptation(Chain(terminal=True), _chain_table(), shortcut, (0, 0), 5, 1.0).verdict == "kept"


def test_the_gate_says_when_the_simulator_cannot_start_in_the_state():
    adaptation = Adaptation("Context_1", (1,), ("right", "right"), 9.0, 1.0, 1)
    check = check_adaptation(NoStartChain(terminal=True), _chain_table(), adaptation, (0, 0), 5, 0.0)
    assert check.verdict == "unchecked" and check.line().startswith("unchecked Context_1: the simulator cannot start")


def test_a_reward_that_is_not_a_number_in_a_gate_rollout_is_the_runs_error_not_an_unchecked_verdict():
    """The gate's rollouts sum rewards: a NaN made the verdict a comparison with NaN. It is the
    error the learner's own ticks give, and not "the simulator cannot start in state" either."""
    adaptation = Adaptation("Context_1", (1,), ("right", "right"), 9.0, 1.0, 1)
    with pytest.raises(BadReward) as raised:
        check_adaptation(NaNChain(terminal=True), _chain_table(), adaptation, (0, 0), 5, 0.0)
    assert str(raised.value) == ("simulator 'chain', tick 1 of a gate rollout from state [1] "
                                 "(action 'right' in state [2]): reward nan: expected a finite number")


def test_learn_prints_and_records_what_the_gate_rejects(tmp_path):
    """Every state's best option (--select best-option, open-loop: interrupting ones do no worse
    here) goes to the gate: the worse ones are refused."""
    result = run_cli(
        "learn", str(ROOT / "generated" / "driving" / "options.yaml"), "--select", "best-option", "--no-interrupt",
        "--start-from", str(ROOT / "traces" / "driving.qtable.json"), "-o", "a/adaptations.yaml", cwd=tmp_path,
    )
    assert result.returncode == 0, result.stderr
    refused = [line for line in result.stdout.splitlines() if line.startswith("rejected Context_")]
    assert refused and all(" vs atomic " in line for line in refused)
    document = read_adaptations(tmp_path / "a" / "adaptations.yaml")
    assert [f"rejected {a.context}:" for a in document.rejected] == [line.split(" return")[0] for line in refused]
    assert not {a.state for a in document.rejected} & {a.state for a in document.adaptations}
    assert document.selection["decision_cost"] == 1.0 and document.provenance["parameters"]["decision_cost"] == 1.0


# ---- evaluation -----------------------------------------------------------------------------


def test_poisson_intervals_match_the_published_table():
    # Garwood's exact 95 % limits
    assert poisson_interval(0) == pytest.approx((0.0, 3.689), abs=1e-3)
    assert poisson_interval(1) == pytest.approx((0.0253, 5.572), abs=1e-3)
    assert poisson_interval(10) == pytest.approx((4.795, 18.390), abs=1e-3)


def test_large_totals_use_a_chi_square_approximation_as_good_as_exact(monkeypatch):
    import autocop_cli.stats as stats

    approximate = poisson_interval(1500)
    monkeypatch.setattr(stats, "EXACT_POISSON_UP_TO", 10**9)
    assert approximate == pytest.approx(poisson_interval(1500), rel=1e-5)


def test_count_intervals_never_go_below_zero():
    rare = summarize_counts([0, 0, 1, 0, 0, 0, 0, 0, 0, 0])
    assert rare.low == 0.0 and rare.mean == 0.1 and rare.high == pytest.approx(5.572 / 10, abs=1e-3)
    none = summarize_counts([0] * 10, [8000] * 10, 1000.0)
    assert (none.low, none.mean) == (0.0, 0.0) and none.high == pytest.approx(1000 * 3.689 / 80000, abs=1e-5)


def test_the_trade_off_table_learns_at_each_cost(tmp_path):
    result = run_cli(
        "evaluate", "--sim", "warehouse", "--adaptations", str(ROOT / "generated" / "warehouse"),
        "--decision-costs", "0,2", "--start-from", str(ROOT / "traces" / "warehouse.qtable.json"),
        "--seeds", "2", "--episodes", "40", "--json", "sweep.json", cwd=tmp_path,
    )
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    assert lines[1].split()[:4] == ["η", "adaptations", "decisions_per_episode", "atomic"]
    assert [line.split()[0] for line in lines[2:4]] == ["0", "2"]
    document = json.loads((tmp_path / "sweep.json").read_text())
    assert document["schema"] == "autocop/sweep@1"
    assert (document["parameter"], document["values"]) == ("decision_cost", [0.0, 2.0])
    rows = document["rows"]
    assert [(row["value"], row["decision_cost"]) for row in rows] == [(0.0, 0.0), (2.0, 2.0)]
    for row in rows:
        for arm in ("atomic", "autocop"):
            for metric in ("return_per_episode", "decisions_per_episode", "success_rate", "cost_adjusted_return_per_episode"):
                assert set(row["arms"][arm][metric]) >= {"mean", "ci95"}
        assert set(row["differences"]["return_per_episode"]) >= {"mean", "ci95"}
    # at η 2 each decision costs 2 more: the cost-adjusted return is the return minus 2 per decision
    atomic = rows[1]["arms"]["atomic"]
    assert atomic["cost_adjusted_return_per_episode"]["mean"] == pytest.approx(
        atomic["return_per_episode"]["mean"] - 2 * atomic["decisions_per_episode"]["mean"], abs=1e-3)


def test_a_sweep_of_a_learning_parameter_names_it_and_a_bad_one_is_one_error_line(tmp_path):
    warehouse = str(ROOT / "generated" / "warehouse")
    result = run_cli(
        "evaluate", "--adaptations", warehouse, "--sweep", "select=best-value,best-option",
        "--start-from", str(ROOT / "traces" / "warehouse.qtable.json"), "--seeds", "2", "--episodes", "30",
        "--json", "sweep.json", cwd=tmp_path,
    )
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    assert lines[0].startswith("warehouse: the trade-off of select, 2 seeds")
    assert [line.split()[0] for line in lines[2:4]] == ["best-value", "best-option"]
    document = json.loads((tmp_path / "sweep.json").read_text())
    assert (document["parameter"], [row["value"] for row in document["rows"]]) == ("select", ["best-value", "best-option"])
    assert document["provenance"]["parameters"]["values"] == ["best-value", "best-option"]
    for bad, message in {
        "learning_rate=0.1": "--sweep 'learning_rate=0.1': 'learning_rate' is not a learning parameter; one of decisions,",
        "alpha=0.1,fast": "--sweep 'alpha=0.1,fast': alpha: expected a number, got 'fast'",
        "alpha=0.1,2": "--sweep alpha=2: learning parameter 'alpha': expected a number in (0, 1]",
        "gate_rollouts=1.5": "--sweep 'gate_rollouts=1.5': gate_rollouts: expected an integer, got '1.5'",
        "alpha": "--sweep 'alpha': expected NAME=VALUE,VALUE,...",
    }.items():
        refused = run_cli("evaluate", "--adaptations", warehouse, "--sweep", bad, "--json", "bad.json", cwd=tmp_path)
        assert refused.returncode == 1 and refused.stderr.startswith(f"error: {message}"), refused.stderr
        assert len(refused.stderr.strip().splitlines()) == 1
        assert not (tmp_path / "bad.json").exists()


def test_a_sweep_of_the_episode_cap_writes_the_same_bytes_twice(tmp_path):
    """Each value's note named the scratch folder its Q-table was learned in (a random name),
    so no two runs of a sweep with an episode cap wrote the same file."""
    warehouse = str(ROOT / "generated" / "warehouse")
    for name in ("a.json", "b.json"):
        result = run_cli(
            "evaluate", "--adaptations", warehouse, "--sweep", "max_ticks=5,40", "--seeds", "2", "--episodes", "10",
            "--start-from", str(ROOT / "traces" / "warehouse.qtable.json"), "--json", name, "--quiet", cwd=tmp_path,
        )
        assert result.returncode == 0, result.stderr
    assert (tmp_path / "a.json").read_bytes() == (tmp_path / "b.json").read_bytes()
    rows = json.loads((tmp_path / "a.json").read_text())["rows"]
    assert rows[0]["notes"][0] == ("each episode was truncated after 5 ticks, the cap the Q-table of "
                                                 "max_ticks=5 was learned with (--max-ticks)")


def test_a_sweep_with_no_interrupt_generates_open_loop_modules_and_says_so(tmp_path, monkeypatch):
    """evaluate --no-interrupt was left out of a sweep without a word: its modules interrupted."""
    from autocop_cli import codegen
    from autocop_cli.codegen import rendering
    from autocop_cli.runtime.evaluate import sweep

    made = []
    # (on the package, where the sweep imports it from: its lazy attribute would keep a patched module's)
    monkeypatch.setattr(codegen, "generate", lambda *args, **kwargs: made.append(kwargs["interrupt"])
                        or rendering.generate(*args, **kwargs), raising=False)
    for interrupt in (None, False):
        swept = sweep(None, ROOT / "generated" / "warehouse", "alpha", [0.1], seeds=2, episodes=30, interrupt=interrupt)
        assert swept.provenance["parameters"].get("interrupt") is interrupt
    assert made == [None, False]  # (None: as the folder's modules were generated, which was as learned)
    result = run_cli("evaluate", "--adaptations", str(ROOT / "generated" / "warehouse"), "--sweep", "alpha=0.1",
                     "--seeds", "2", "--episodes", "30", "--json", "sweep.json", "--no-interrupt", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert json.loads((tmp_path / "sweep.json").read_text())["provenance"]["parameters"]["interrupt"] is False


def test_learn_says_so_when_no_option_is_worth_its_cost():
    from autocop_cli.learning import summary

    detours = option_set({(0,): [(("left", "left"), 4, 0.0)], (1,): [(("left", "stay"), 2, 0.0)]})
    result = learn(detours, Chain(terminal=True), LearnParams(episodes=200, gamma=0.5, decision_cost=0.0))
    assert result.adaptations == []
    assert summary(result, "chain").splitlines()[-1] == (
        "no adaptations: no option is worth more than the best atomic action at decision cost 0"
    )


# ---- online ---------------------------------------------------------------------------------


def test_the_online_agent_pays_the_cost_at_every_tick():
    from autocop_cli.online import _LearningAgent
    from autocop_cli.runtime import make_agent

    env = Chain(terminal=True)
    table = QTable(list(env.actions))
    agent = make_agent(env, _LearningAgent, table, {}, 0.5, 0.5, ETA)
    agent.reset(0)
    agent.act(0)  # right, from (0,) to (1,): −1, V((1,)) = 0
    assert table.atomic[(0,)] == [0.5 * (-1 - ETA), 0.0, 0.0]


def test_online_records_the_cost_it_learned_with(tmp_path):
    from autocop_cli.online import OnlineParams, online

    online("warehouse", 3000, out=tmp_path / "out", params=OnlineParams(decision_cost=2.0))
    document = read_adaptations(tmp_path / "out" / "adaptations.yaml")
    assert document.selection["select"] == "best-value" and document.selection["decision_cost"] == 2.0
    assert document.provenance["parameters"]["decision_cost"] == 2.0
    online("driving", 500, out=tmp_path / "default")
    assert read_adaptations(tmp_path / "default" / "adaptations.yaml").provenance["parameters"]["decision_cost"] == 1.0
