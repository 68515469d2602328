"""The trade-off behind the default decision cost η (docs/decision-cost.md), and the paper's
overtakes at that default.

    python benchmarks/decision_cost.py [--sim driving,warehouse] [--costs 0,0.25,0.5,1,2,4,8]
                                       [--seeds 10] [--learning-seeds 10]

1. Per simulator, ``autocop evaluate --decision-costs`` on the committed options (learning
   again at each η from the committed options and the recording agent's Q-table, with the
   committed adaptations' learning parameters and seed, 10 evaluation seeds): the table it
   prints, then per η the interventions per 1000 ticks (driving) of both arms.
2. Driving, at η 0 and at the default η: on how many of 10 learning seeds (``learn --seed 0..9``) the
   paper's overtakes emerge: (60,0,1) → steer_left, steer_right and (60,0,2) → straight,
   steer_left, steer_right (target at the default: 8 of 10 or more).
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

from autocop_cli.learning import DEFAULT_DECISION_COSTS, LearnParams, learn_file
from autocop_cli.runtime.evaluate import sweep_decision_costs

ROOT = Path(__file__).resolve().parent.parent
OVERTAKES = {(60, 0, 1): ("steer_left", "steer_right"), (60, 0, 2): ("straight", "steer_left", "steer_right")}


def trade_off(sim: str, costs: list[float], seeds: int) -> None:
    sweep = sweep_decision_costs(
        sim, ROOT / "generated" / sim, costs, start_from=ROOT / "traces" / f"{sim}.qtable.json", seeds=seeds,
    )
    print(sweep.table())
    if not sweep.episodic:
        for cost, evaluation in zip(sweep.costs, sweep.evaluations):
            a, b = (evaluation.arms[arm]["interventions_per_1000_ticks"] for arm in ("atomic", "autocop"))
            print(f"  η {cost:g}: interventions per 1000 ticks {b.mean:.1f} vs atomic {a.mean:.1f} ({b.mean / a.mean:.2f}x)")
    print()


def overtakes(learning_seeds: int, cost: float) -> None:
    found = {state: 0 for state in OVERTAKES}
    with tempfile.TemporaryDirectory() as work:
        for seed in range(learning_seeds):
            result = learn_file(
                ROOT / "generated" / "driving" / "options.yaml", Path(work) / f"{seed}.yaml",
                params=LearnParams(seed=seed, decision_cost=cost), start_from=ROOT / "traces" / "driving.qtable.json",
            )
            learned = {a.state: a.actions for a in result.adaptations}
            for state, actions in OVERTAKES.items():
                found[state] += learned.get(state) == actions
            print(f"  learning seed {seed}: " + "; ".join(
                f"{list(state)} -> {', '.join(learned[state]) if state in learned else '(none)'}" for state in OVERTAKES
            ))
    for state, actions in OVERTAKES.items():
        print(f"driving at η {cost:g}: {list(state)} -> {', '.join(actions)} on {found[state]} of {learning_seeds} learning seeds")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sim", default="driving,warehouse")
    parser.add_argument("--costs", default="0,0.25,0.5,1,2,4,8")
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--learning-seeds", type=int, default=10)
    args = parser.parse_args()
    costs = [float(c) for c in args.costs.split(",")]
    for sim in args.sim.split(","):
        trade_off(sim, costs, args.seeds)
    if "driving" in args.sim.split(","):
        for cost in sorted({0.0, DEFAULT_DECISION_COSTS["driving"]}):
            overtakes(args.learning_seeds, cost)
        print(f"target at the default η {DEFAULT_DECISION_COSTS['driving']:g}: 8 of 10 or more")


if __name__ == "__main__":
    main()
