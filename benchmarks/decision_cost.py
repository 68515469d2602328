"""The trade-off behind the default decision cost η (docs/decision-cost.md), and the paper's
overtakes at that default.

    python benchmarks/decision_cost.py [--sim driving,warehouse] [--costs 0,0.25,0.5,1,2,4,8]
                                       [--seeds 10] [--learning-seeds 10]
    python benchmarks/decision_cost.py --gym

1. Per simulator, ``autocop evaluate --decision-costs`` on the committed options (learning
   again at each η from the committed options and the recording agent's Q-table, with the
   committed adaptations' learning parameters and seed, 10 evaluation seeds): the table it
   prints, then per η the interventions per 1000 ticks (driving) of both arms.
2. Driving, at η 0 and at the default η: on how many of 10 learning seeds (``learn --seed 0..9``) the
   paper's overtakes emerge: (60,0,1) → steer_left, steer_right and (60,0,2) → straight,
   steer_left, steer_right (target at the default: 8 of 10 or more); and, each learned seed
   evaluated over 10 seeds, whether interventions are halved and the return is no worse.
3. With ``--gym``: Gymnasium's FrozenLake-v1 (slippery), CliffWalking-v1 and Taxi-v4 through the
   CLI as a user runs them (record 2000 episodes, mine, learn, generate, evaluate 10 seeds ×
   600 episodes; the catalog's hyperparameters: γ 0.99, η 1 for Taxi and CliffWalking, 0 for
   FrozenLake), then Taxi-v4 through the library at γ 0.99 and η 0, with longer runs: record
   5000 episodes, learn 5000 episodes, evaluate by the CLI.
   Success: FrozenLake pays 1 only at its goal (success rate = return per episode); Taxi and
   CliffWalking terminate only at theirs (success rate = terminated episodes / episodes).
   FrozenLake is also learned without the gate (``--gate-rollouts 0``), to show what it refuses.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

from autocop_cli.learning import LearnParams, default_decision_cost, learn_file
from autocop_cli.codegen import generate
from autocop_cli.runtime.evaluate import evaluate, sweep_decision_costs

ROOT = Path(__file__).resolve().parent.parent
OVERTAKES = {(60, 0, 1): ("steer_left", "steer_right"), (60, 0, 2): ("straight", "steer_left", "steer_right")}


def trade_off(sim: str, costs: list[float], seeds: int) -> None:
    sweep = sweep_decision_costs(
        sim, ROOT / "generated" / sim, costs, start_from=ROOT / "traces" / f"{sim}.qtable.json", seeds=seeds,
    )
    print(sweep.table())
    if not sweep.episodic:
        for cost, evaluation in zip(sweep.values, sweep.evaluations):
            a, b = (evaluation.arms[arm]["interventions_per_1000_ticks"] for arm in ("atomic", "autocop"))
            print(f"  η {cost:g}: interventions per 1000 ticks {b.mean:.1f} vs atomic {a.mean:.1f} ({b.mean / a.mean:.2f}x)")
    print()


def overtakes(learning_seeds: int, cost: float) -> None:
    found = {state: 0 for state in OVERTAKES}
    halved = no_worse = 0
    with tempfile.TemporaryDirectory() as work:
        for seed in range(learning_seeds):
            result = learn_file(
                ROOT / "generated" / "driving" / "options.yaml", Path(work) / str(seed) / "adaptations.yaml",
                params=LearnParams(seed=seed, decision_cost=cost), start_from=ROOT / "traces" / "driving.qtable.json",
            )
            learned = {a.state: a.actions for a in result.adaptations}
            for state, actions in OVERTAKES.items():
                found[state] += learned.get(state) == actions
            generate(Path(work) / str(seed) / "adaptations.yaml", "py", Path(work) / str(seed) / "py")
            evaluation = evaluate("driving", Path(work) / str(seed))
            a, b = (evaluation.arms[arm]["interventions_per_1000_ticks"].mean for arm in ("atomic", "autocop"))
            diff = evaluation.differences["return_per_tick"]
            halved += b <= a / 2
            no_worse += diff.high >= 0
            print(f"  learning seed {seed}: " + "; ".join(
                f"{list(state)} -> {', '.join(learned[state]) if state in learned else '(none)'}" for state in OVERTAKES
            ) + f"; interventions {b / a:.2f}x, return per tick {diff.mean:+.4f} [{diff.low:.4f}, {diff.high:.4f}]")
    for state, actions in OVERTAKES.items():
        print(f"driving at η {cost:g}: {list(state)} -> {', '.join(actions)} on {found[state]} of {learning_seeds} learning seeds")
    print(f"driving at η {cost:g}: interventions per 1000 ticks at most half the atomic's on {halved} of "
          f"{learning_seeds} learning seeds, return per tick no worse on {no_worse}")


GYM = ("FrozenLake-v1", "CliffWalking-v1", "Taxi-v4")


def autocop(*args: str, cwd: Path) -> str:
    done = subprocess.run([sys.executable, "-m", "autocop_cli", *args], capture_output=True, text=True, cwd=cwd)
    if done.returncode:
        raise SystemExit(f"autocop {' '.join(args)}: {done.stderr}")
    return done.stdout


def gym_row(name: str, folder: Path) -> None:
    """The learn summary's head and the evaluation's figures of one Gymnasium pipeline."""
    evaluation = json.loads((folder / "evaluation.json").read_text())
    arms, diff = evaluation["arms"], evaluation["differences"]

    def figure(arm: str, metric: str) -> str:
        entry = arms[arm][metric]
        return f"{entry['mean']:.4g} [{entry['ci95'][0]:.4g}, {entry['ci95'][1]:.4g}]"

    success = "return_per_episode" if name.startswith("FrozenLake") else "terminated"
    rates = {arm: arms[arm][success]["mean"] / (1 if success == "return_per_episode" else arms[arm]["episodes"]["mean"])
             for arm in ("atomic", "autocop")}
    d = diff["return_per_episode"]
    print(f"  {evaluation['adaptations_in_force']} adaptations in force; return per episode {figure('autocop', 'return_per_episode')} "
          f"vs atomic {figure('atomic', 'return_per_episode')}, difference {d['mean']:.4g} [{d['ci95'][0]:.4g}, {d['ci95'][1]:.4g}]")
    print(f"  decisions per episode {figure('autocop', 'decisions_per_episode')} vs atomic {figure('atomic', 'decisions_per_episode')}; "
          f"success rate {rates['autocop']:.4g} vs atomic {rates['atomic']:.4g}")


def gymnasium() -> None:
    with tempfile.TemporaryDirectory() as work:
        cwd = Path(work)
        for env in GYM:
            sim, name = f"gymnasium:{env}", env.split("-")[0]
            autocop("record", "--sim", sim, "--episodes", "2000", "--seed", "0", "-o", f"{name}.jsonl",
                    "--qtable-out", f"{name}.q.json", cwd=cwd)
            autocop("mine", f"{name}.jsonl", "-o", f"{name}/options.yaml", cwd=cwd)
            learned = autocop("learn", f"{name}/options.yaml", "--seed", "0", "--start-from", f"{name}.q.json",
                              "-o", f"{name}/adaptations.yaml", cwd=cwd).splitlines()
            autocop("generate", f"{name}/adaptations.yaml", "--lang", "py", "-o", f"{name}/py", cwd=cwd)
            autocop("evaluate", "--sim", sim, "--adaptations", name, "--json", f"{name}/evaluation.json", cwd=cwd)
            print(f"{sim} (CLI, the catalog's hyperparameters):")
            print("\n".join(f"  {line}" for line in learned if not line.startswith(("[", "state ", "wrote"))))
            gym_row(name, cwd / name)
            if name == "FrozenLake":  # what the gate prevents there
                autocop("learn", f"{name}/options.yaml", "--seed", "0", "--start-from", f"{name}.q.json",
                        "--gate-rollouts", "0", "-o", "nogate/adaptations.yaml", cwd=cwd)
                autocop("generate", "nogate/adaptations.yaml", "--lang", "py", "-o", "nogate/py", cwd=cwd)
                autocop("evaluate", "--sim", sim, "--adaptations", "nogate", "--json", "nogate/evaluation.json", cwd=cwd)
                print(f"{sim} without the gate (--gate-rollouts 0):")
                gym_row(name, cwd / "nogate")
        taxi_at_099(cwd)


def taxi_at_099(cwd: Path) -> None:
    from autocop_cli.agent import QParams
    from autocop_cli.codegen import generate
    from autocop_cli.mining import MineParams, mine_trace
    from autocop_cli.record import record

    record("gymnasium:Taxi-v4", cwd / "taxi99.jsonl", episodes=5000, seed=0, qtable_out=cwd / "taxi99.q.json",
           params=QParams(gamma=0.99))
    mine_trace(cwd / "taxi99.jsonl", cwd / "taxi99" / "options.yaml", params=MineParams(gamma=0.99))
    result = learn_file(cwd / "taxi99" / "options.yaml", cwd / "taxi99" / "adaptations.yaml",
                        params=LearnParams(gamma=0.99, episodes=5000), start_from=cwd / "taxi99.q.json")
    generate(cwd / "taxi99" / "adaptations.yaml", "py", cwd / "taxi99" / "py")
    autocop("evaluate", "--sim", "gymnasium:Taxi-v4", "--adaptations", "taxi99", "--json", "taxi99/evaluation.json", cwd=cwd)
    print(f"gymnasium:Taxi-v4 (library, γ 0.99, η 0, 5000 episodes): {len(result.adaptations)} adaptations, "
          f"{len(result.rejected)} rejected")
    gym_row("Taxi-v4", cwd / "taxi99")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sim", default="driving,warehouse")
    parser.add_argument("--costs", default="0,0.25,0.5,1,2,4,8")
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--learning-seeds", type=int, default=10)
    parser.add_argument("--gym", action="store_true", help="only the Gymnasium environments")
    args = parser.parse_args()
    if args.gym:
        gymnasium()
        return
    costs = [float(c) for c in args.costs.split(",")]
    for sim in args.sim.split(","):
        trade_off(sim, costs, args.seeds)
    if "driving" in args.sim.split(","):
        for cost in sorted({0.0, default_decision_cost("driving")}):
            overtakes(args.learning_seeds, cost)
        print(f"target at the default η {default_decision_cost('driving'):g}: 8 of 10 or more")


if __name__ == "__main__":
    main()
