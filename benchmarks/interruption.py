"""Interruptible adaptations: what a step check costs, and what interrupting changes.

    python benchmarks/interruption.py [--steps N] [--calls N] [--repeats R] [--evaluate] [--lake]

1. The COP cost of one step check (``autocop_cli.execution.run_steps``): a generated module of
   N steps (default 8) run through the COP runtime (activate, ``agent.option()``, deactivate) on
   a stand-in agent whose state follows the path and whose action costs next to nothing;
   watching the path against running it open-loop (``interrupt=False``), with and without the value hook
   (``Agent.judge_by``); the difference divided by the N - 1 checked steps is the cost of a
   check. A hand-unrolled option (``self.step(); self.step(); ...``, the open-loop option as it
   used to be generated) is timed beside. Best of R interleaved repeats of ``--calls`` runs.
2. With ``--evaluate``: ``autocop evaluate`` over 10 seeds on the committed generated/driving
   and generated/warehouse, interrupting and ``--no-interrupt``.
3. With ``--lake`` (a minute or two): the slippery FrozenLake-v1 pipeline (record 20,000
   episodes, mine, learn 5,000 episodes with the tolerance selection, generate; gamma 0.99
   through the library), evaluated over 10 seeds of 1,000 episodes, interrupting and not, with
   the success rate of both arms.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from autocop_cli.cop import Context, Trait
from autocop_cli.execution import run_steps
from autocop_cli.runtime import Agent

ROOT = Path(__file__).resolve().parent.parent
NEXT = {(k, 0): (k + 1, 0) for k in range(1000)}
TOTALS = ("crashes", "crashes_in_adaptations", "interruptions", "adaptations")  # also summed over the seeds


class Walker:
    """A stand-in system whose one action, ``step``, moves it one cell on (no simulator: the
    action costs next to nothing, so the check is what is timed); its attributes in slots, as
    the runtime's ``Agent``, whose value hook it borrows (``Agent.judge_by``)."""

    actions = ("step",)
    __slots__ = ("state", "interruptible", "worth_continuing", "__dict__")
    judge_by = Agent.judge_by

    def __init__(self) -> None:
        self.state = (0, 0)
        self.interruptible = True
        self.worth_continuing = None

    def step(self) -> None:
        self.state = NEXT[self.state]


def best(repeats: int, action) -> float:
    times = []
    for _ in range(repeats):
        began = time.perf_counter()
        action()
        times.append(time.perf_counter() - began)
    return min(times)


def step_check(steps: int, calls: int, repeats: int) -> None:
    path = tuple(((k, 0), "step") for k in range(steps))
    unrolled = "def option(self):\n" + "".join("    self.step()\n" for _ in range(steps))
    namespace: dict = {}
    exec(unrolled, namespace)  # noqa: S102 - fixed text, the open-loop option as it used to be

    class Closed(Trait):
        def option(self):
            return run_steps(self, path, interrupt=True)

    class Open(Trait):
        def option(self):
            return run_steps(self, path, interrupt=False)

    Unrolled = type("Unrolled", (Trait,), {"option": namespace["option"]})
    values = {(k, 0): [1.0] for k in range(steps)}  # the Q-table the value hook reads

    runs = {}
    for label, trait, hook in (
        ("watching its path", Closed, False),
        ("watching its path, value hook", Closed, True),
        ("open-loop (interrupt=False)", Open, False),
        ("hand-unrolled calls (the old generated option)", Unrolled, False),
    ):
        agent, context = Walker(), Context(label)
        context.adapt(agent, trait)
        if hook:
            agent.judge_by(values, 0.5)

        def execute(agent=agent, context=context) -> None:
            for _ in range(calls):
                agent.state = (0, 0)
                context.activate()
                agent.option()
                context.deactivate()

        runs[label] = execute
    # interleaved: a drift in the shared machine's speed touches every variant alike
    figures = dict.fromkeys(runs, float("inf"))
    for _ in range(repeats):
        for label, execute in runs.items():
            figures[label] = min(figures[label], best(1, execute) / calls * 1e6)
    print(f"one execution of a {steps}-step option through the COP runtime (best of {repeats} x {calls}):")
    for label, micros in figures.items():
        print(f"  {label:48s} {micros:6.2f} us")
    per_check = (figures["watching its path"] - figures["open-loop (interrupt=False)"]) / (steps - 1)
    with_hook = (figures["watching its path, value hook"] - figures["open-loop (interrupt=False)"]) / (steps - 1)
    print(f"step check: {per_check:.3f} us a step (target <= 0.3); with the value hook {with_hook:.3f} us")


def show(sim: str, folder: Path, **budget) -> None:
    """Both arms, interrupting and open-loop, in the figures interruption changes."""
    from autocop_cli.runtime.evaluate import evaluate

    for interrupt in (True, False):
        e = evaluate(sim, folder, seeds=10, interrupt=interrupt, **budget)
        atomic, autocop = e.arms["atomic"], e.arms["autocop"]
        row = [f"{sim} {'interrupting' if interrupt else '--no-interrupt'}:"]
        for name in ("interventions_per_1000_ticks", "crashes", "crashes_per_1000_ticks", "crashes_in_adaptations",
                     "success_rate", "adaptations", "interruptions", "interrupted_share", "value_stops"):
            if name in autocop:
                a, b = atomic[name], autocop[name]
                total = f" (over the seeds {sum(a.values):.4g} vs {sum(b.values):.4g})" if name in TOTALS else ""
                row.append(f"{name} atomic {a.mean:.4g} vs Auto-COP {b.mean:.4g}{total}")
        if "reward" in autocop:  # a Gymnasium task: the reward is 1 per success
            success = [[r / n for r, n in zip(arm["reward"].values, arm["episodes"].values)] for arm in (atomic, autocop)]
            row.append("success " + " vs ".join(f"{sum(s) / len(s):.4f}" for s in success))
        print("\n  ".join(row))
        steps = e.interrupted_at.get("autocop")
        if steps:
            print("  interrupted at step: " + ", ".join(f"{k}: {n}" for k, n in sorted(steps.items())))


def frozen_lake() -> None:
    from autocop_cli.agent import QParams
    from autocop_cli.codegen import generate
    from autocop_cli.learning import LearnParams, learn_file
    from autocop_cli.mining import MineParams, mine_trace
    from autocop_cli.record import record

    lake, gamma = "gymnasium:FrozenLake-v1", 0.99
    with tempfile.TemporaryDirectory() as workdir:
        folder = Path(workdir)
        record(lake, folder / "trace.jsonl", episodes=20000, seed=0, qtable_out=folder / "atomic.json",
               params=QParams(gamma=gamma))
        mine_trace(folder / "trace.jsonl", folder / "options.yaml", params=MineParams(gamma=gamma))
        learned = learn_file(folder / "options.yaml", folder / "adaptations.yaml", start_from=folder / "atomic.json",
                             params=LearnParams(gamma=gamma, episodes=5000, seed=0, select="tolerance"))
        print(f"{lake}: {len(learned.adaptations)} adaptations")
        generate(folder / "adaptations.yaml", "py", folder / "py")
        show(lake, folder, episodes=1000)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=8)
    parser.add_argument("--calls", type=int, default=20_000)
    parser.add_argument("--repeats", type=int, default=15)
    parser.add_argument("--evaluate", action="store_true")
    parser.add_argument("--lake", action="store_true")
    args = parser.parse_args()
    step_check(args.steps, args.calls, args.repeats)
    if args.evaluate:
        show("driving", ROOT / "generated" / "driving")
        show("warehouse", ROOT / "generated" / "warehouse")
    if args.lake:
        frozen_lake()


if __name__ == "__main__":
    main()
