"""The evaluation protocol (docs/commands/evaluate.md): intervals, the JSON document, the targets, the CLI."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import pytest

from autocop_cli.agent import save_qtable
from autocop_cli.errors import AutocopError
from autocop_cli.runtime.evaluate import evaluate, write_evaluation
from autocop_cli.stats import summarize, t_quantile
from autocop_cli.sims import make
from tests.test_runtime import driving_policy, write_module

# Two-sided 95% quantiles of Student's t (published tables).
T_TABLE = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 9: 2.262, 10: 2.228, 20: 2.086, 30: 2.042, 120: 1.980}


@pytest.mark.parametrize("dof, expected", sorted(T_TABLE.items()))
def test_t_quantile_matches_the_published_table(dof, expected):
    assert t_quantile(0.95, dof) == pytest.approx(expected, abs=5e-4)


def test_interval_of_the_mean():
    summary = summarize([1.0, 2.0, 3.0, 4.0])
    half = 3.182446 * math.sqrt((5 / 3) / 4)
    assert summary.mean == 2.5
    assert (summary.low, summary.high) == pytest.approx((2.5 - half, 2.5 + half))
    assert summarize([7, 7, 7]).document() == {"mean": 7, "ci95": [7, 7], "values": [7, 7, 7]}
    with pytest.raises(ValueError):
        summarize([1.0])


@pytest.fixture
def driving_folder(tmp_path):
    """generated/driving-like folder: the hand-written policy's Q-table and one overtake."""
    env = make("driving")
    table, _ = driving_policy(env)
    save_qtable(tmp_path / "qtable.json", table, sim=env.describe())
    (tmp_path / "py").mkdir()
    write_module(tmp_path / "py", (60, 0, 2), ("straight", "steer_left", "steer_right"))
    return tmp_path


def test_evaluation_document_has_both_arms_with_intervals(driving_folder, tmp_path):
    evaluation = evaluate("driving", driving_folder, seeds=3, decisions=1500)
    out = tmp_path / "evaluation.json"
    write_evaluation(out, evaluation)
    document = json.loads(out.read_text())
    assert document["schema"] == "autocop/evaluation@1"
    assert document["provenance"]["command"] == "evaluate"
    assert [i["file"] for i in document["provenance"]["inputs"]] == ["qtable.json", "context_60_0_2.py"]
    assert document["sim"]["sim"] == "driving" and document["seeds"] == [1, 2, 3]
    for arm in ("atomic", "autocop"):
        metrics = document["arms"][arm]
        for name in ("decisions", "actions", "adaptations", "interventions", "crashes", "wrong_lane",
                     "over_limit", "too_slow", "vehicles", "crashes_per_1000_ticks"):
            entry = metrics[name]
            assert len(entry["values"]) == 3
            low, high = entry["ci95"]
            assert low <= entry["mean"] <= high
        assert metrics["decisions"]["values"] == [1500, 1500, 1500]
    atomic, autocop = document["arms"]["atomic"], document["arms"]["autocop"]
    assert atomic["adaptations"]["mean"] == 0 and atomic["actions"]["mean"] == 1500
    # The overtake runs as one decision of 3 ticks: 2 more ticks per adaptation executed.
    assert autocop["actions"]["values"] == [1500 + 2 * n for n in autocop["adaptations"]["values"]]
    assert autocop["interventions"]["mean"] < atomic["interventions"]["mean"]
    assert {t["name"].split()[0] for t in document["targets"]} >= {"Auto-COP", "crashes_per_1000_ticks", "return_per_tick"}
    # what learning optimizes, under the names, with the paired difference of each
    for name in ("return_per_tick", "decisions_per_1000_ticks", "cost_adjusted_return_per_tick"):
        for where in (atomic, autocop, document["differences"]):
            assert set(where[name]) == {"mean", "ci95", "values"}
    assert atomic["decisions_per_1000_ticks"]["mean"] == 1000
    assert document["decision_cost"] == 1.0  # the driving default: the Q-table names none
    for arm in (atomic, autocop):  # return minus η per decision, per tick
        for ret, adjusted, decisions, ticks in zip(arm["return"]["values"], arm["cost_adjusted_return_per_tick"]["values"],
                                                    arm["decisions"]["values"], arm["actions"]["values"]):
            assert adjusted == pytest.approx((ret - decisions) / ticks, rel=1e-5)
        assert arm["crashes"]["ci95"][0] >= 0 and arm["crashes_per_1000_ticks"]["ci95"][0] >= 0


def test_evaluation_is_reproducible(driving_folder, tmp_path):
    first, second = tmp_path / "a.json", tmp_path / "b.json"
    write_evaluation(first, evaluate("driving", driving_folder, seeds=2, decisions=500))
    write_evaluation(second, evaluate("driving", driving_folder, seeds=2, decisions=500))
    assert first.read_bytes() == second.read_bytes()


def test_both_arms_meet_the_same_traffic(driving_folder):
    """Without adaptations in the way (a state never reached), the arms are identical."""
    for path in (driving_folder / "py").iterdir():
        path.unlink()
    write_module(driving_folder / "py", (80, 1, 1), ("slow_down", "steer_right"))
    evaluation = evaluate("driving", driving_folder, seeds=2, decisions=800)
    for name in ("vehicles", "crashes", "wrong_lane", "interventions", "actions"):
        assert evaluation.arms["atomic"][name].values == evaluation.arms["autocop"][name].values


def test_warehouse_figures_per_episode(tmp_path):
    env = make("warehouse")
    from autocop_cli.agent import QTable

    # Atomic policy: the 11-action path of the paper (east, east, east, south, south, pickup,
    # south, south, west, west, dropoff) written as a Q-table.
    path = {(0, 0, True): "east", (0, 1, True): "east", (0, 2, True): "east", (0, 3, True): "south",
            (1, 3, True): "south", (2, 3, True): "pickup", (2, 3, False): "south", (3, 3, False): "south",
            (4, 3, False): "west", (4, 2, False): "west", (4, 1, False): "dropoff"}
    table = QTable(list(env.actions), {s: [float(a == best) for a in env.actions] for s, best in path.items()})
    save_qtable(tmp_path / "qtable.json", table, sim=env.describe())
    write_module(tmp_path, (0, 0, True), ("east", "east", "east", "south", "south", "pickup"))
    write_module(tmp_path, (2, 3, False), ("south", "south", "west", "west", "dropoff"))
    evaluation = evaluate("warehouse", tmp_path, seeds=2, episodes=50)
    autocop, atomic = evaluation.arms["autocop"], evaluation.arms["atomic"]
    assert autocop["success_rate"].values == (1.0, 1.0)
    assert autocop["decisions_per_episode"].mean == 2
    assert atomic["decisions_per_episode"].mean == pytest.approx(11, abs=0.2)
    assert autocop["ticks_per_episode"].mean == 11
    assert all(t.met for t in evaluation.targets), evaluation.table()
    assert evaluation.table().startswith("warehouse: 2 seeds (1..2), 50 episodes per run, 2 adaptations in force,")
    single = evaluate("warehouse", tmp_path, seeds=2, episodes=1)  # one of a kind is said in the singular
    assert single.table().startswith("warehouse: 2 seeds (1..2), 1 episode per run, 2 adaptations in force,")
    (tmp_path / "context_2_3_false.py").unlink()
    alone = evaluate("warehouse", tmp_path, seeds=2, episodes=1)
    assert alone.table().startswith("warehouse: 2 seeds (1..2), 1 episode per run, 1 adaptation in force,")


def test_a_warehouse_policy_that_never_delivers_is_a_target_not_met_not_a_crash(tmp_path):
    """No episode of either arm delivers (a policy that walks north): a success rate of 0, and
    the warehouse's delivery target not met (it was a KeyError: the success rate was left out)."""
    from autocop_cli.agent import QTable

    env = make("warehouse")
    north = [float(a == "north") for a in env.actions]
    states = [(x, y, carrying) for x in range(5) for y in range(5) for carrying in (False, True)]
    save_qtable(tmp_path / "qtable.json", QTable(list(env.actions), {s: list(north) for s in states}), sim=env.describe())
    write_module(tmp_path, (4, 4, False), ("west", "dropoff"))  # never reached
    evaluation = evaluate("warehouse", tmp_path, seeds=2, episodes=1)
    assert evaluation.arms["autocop"]["success_rate"].values == (0.0, 0.0)
    delivers = next(t for t in evaluation.targets if "delivers" in t.name)
    assert not delivers.met and "lowest success rate over the seeds 0" in evaluation.table()


def test_bad_evaluations_are_one_clear_error(driving_folder, tmp_path):
    with pytest.raises(AutocopError, match="an integer >= 2"):
        evaluate("driving", driving_folder, seeds=1)
    with pytest.raises(AutocopError, match="learned on the simulator 'driving'"):
        evaluate("warehouse", driving_folder, seeds=2)
    (driving_folder / "py" / "context_9.py").write_text("syntax error(\n")
    with pytest.raises(AutocopError, match="cannot evaluate: .*context_9.py"):
        evaluate("driving", driving_folder, seeds=2)


def test_evaluate_command_prints_the_table_and_writes_json(driving_folder, tmp_path):
    out = tmp_path / "e.json"
    result = subprocess.run(
        [sys.executable, "-m", "autocop_cli", "evaluate", "--sim", "driving", "--adaptations",
         str(driving_folder / "py"), "--seeds", "2", "--steps", "300", "--json", str(out)],
        capture_output=True, text=True,
    )
    assert result.returncode == 0, result.stderr
    assert "paper Auto-COP" in result.stdout and "interventions" in result.stdout
    assert json.loads(out.read_text())["schema"] == "autocop/evaluation@1"
    bad = subprocess.run(
        [sys.executable, "-m", "autocop_cli", "evaluate", "--sim", "driving", "--adaptations",
         str(tmp_path / "missing"), "--seeds", "2"],
        capture_output=True, text=True,
    )
    assert bad.returncode == 1 and bad.stderr.startswith("error: ") and "Traceback" not in bad.stderr


def test_run_command_summary_and_json(driving_folder, tmp_path):
    out = tmp_path / "run.json"
    result = subprocess.run(
        [sys.executable, "-m", "autocop_cli", "run", "--sim", "driving", "--adaptations",
         str(driving_folder), "--steps", "400", "--seed", "2", "--json", str(out)],
        capture_output=True, text=True,
    )
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith("400 decisions")
    document = json.loads(out.read_text())
    assert document["schema"] == "autocop/run@1" and document["figures"]["decisions"] == 400


def test_an_untrained_atomic_policy_is_pointed_out(tmp_path):
    """A Q-table with no values: the greedy policy wanders and never meets the goal."""
    from autocop_cli.agent import QTable

    env = make("driving")
    save_qtable(tmp_path / "qtable.json", QTable(list(env.actions)), sim=env.describe())
    write_module(tmp_path, (60, 0, 2), ("straight", "steer_left", "steer_right"))
    evaluation = evaluate("driving", tmp_path, seeds=2, decisions=300)
    assert "over 90% of its decisions away from the goal" in evaluation.table()
    assert not evaluation.targets_met


def test_a_goal_never_reached_is_a_success_rate_of_zero_not_a_missing_goal(tmp_path):
    """An untrained warehouse policy picks nothing up and delivers nothing: its success rate is 0 and
    the delivery target is not met (it was an internal error, and a Gymnasium environment whose
    goal rules never fired was said to name no goal)."""
    from autocop_cli.agent import QTable

    env = make("warehouse")
    save_qtable(tmp_path / "qtable.json", QTable(list(env.actions)), sim=env.describe())
    write_module(tmp_path, (4, 4, False), ("west", "dropoff"))  # carrying: never, without a pickup
    evaluation = evaluate("warehouse", tmp_path, seeds=2, first_seed=9, episodes=1)
    for arm in ("atomic", "autocop"):
        assert evaluation.arms[arm]["success_rate"].values == (0.0, 0.0)
        assert evaluation.arms[arm]["deliveries"].values == (0.0, 0.0)
    assert not any("names no goal" in note for note in evaluation.notes)
    delivery = next(t for t in evaluation.targets if "delivers in 100%" in t.name)
    assert not delivery.met and delivery.detail == "lowest success rate over the seeds 0"


def test_an_episodic_budget_too_small_to_end_an_episode_says_so(tmp_path):
    """3 decisions of the warehouse: the atomic arm ends no episode, so its per-episode figures
    are undefined: the table says n/a (never 'nan') and a note says why and what to give."""
    from autocop_cli.runtime.evaluate import evaluate

    env = make("warehouse")
    from autocop_cli.agent import QTable

    save_qtable(tmp_path / "qtable.json", QTable(list(env.actions)), sim=env.describe())
    write_module(tmp_path, (0, 0, True), ("east", "east", "east", "south", "south", "pickup"))
    evaluation = evaluate("warehouse", tmp_path, seeds=2, decisions=3)
    text = evaluation.table()
    assert "nan" not in text.lower().replace("n/a", "")
    assert ("note: a run of the atomic arm ended no episode in its 3 decisions: its per-episode figures are "
            "undefined (n/a); evaluate by --episodes") in text
