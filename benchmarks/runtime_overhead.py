"""What the hot-loading runtime costs a running system.

    python benchmarks/runtime_overhead.py [--decisions N] [--repeats R]

1. The cost of one check of the adaptations folder (`AdaptationRuntime.refresh()` when nothing
   changed: a listing and one stat per file), for the 18 driving modules of the demo and for a
   folder of 200 modules, and what it adds per decision at the default period (every 500
   decisions).
2. Microseconds per decision of the control loop on the driving simulator: the atomic policy
   alone, and Auto-COP (atomic + adaptations through the COP runtime), per decision and per tick.
3. The cost of one adaptation's dispatch alone: activate, agent.option() with three actions on
   a stand-in agent, deactivate.

Each figure is the best of R runs (the machine is shared).
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from autocop_cli.agent import load_qtable
from autocop_cli.demo import demo
from autocop_cli.runtime import AdaptationRuntime, atomic_policy, control, make_agent
from autocop_cli.runtime.control import DEFAULT_CHECK_EVERY
from autocop_cli.sims import make


def best(repeats: int, action) -> float:
    times = []
    for _ in range(repeats):
        began = time.perf_counter()
        action()
        times.append(time.perf_counter() - began)
    return min(times)


def inert_agent(actions: list[str]) -> object:
    """A stand-in agent whose actions do nothing (to time the dispatch alone): it has no state
    to check, so an option runs its steps open-loop."""
    methods: dict[str, object] = {name: (lambda self: None) for name in actions}
    methods["has_action"] = lambda self, name: name in actions
    methods["interruptible"] = False
    return type("Inert", (), methods)()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--decisions", type=int, default=50_000)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as workdir:
        folder = demo(("driving",), workdir).sims[0].folder
        env = make("driving")
        table = load_qtable(folder / "qtable.json")

        # 1. the folder check
        runtime = AdaptationRuntime(folder / "py", make_agent(env))
        n = 2000
        check = best(args.repeats, lambda: [runtime.refresh() for _ in range(n)]) / n
        print(f"refresh, nothing changed, {len(runtime)} modules: {check * 1e6:.1f} us a check, "
              f"{check / DEFAULT_CHECK_EVERY * 1e9:.0f} ns a decision when checked every {DEFAULT_CHECK_EVERY}")
        runtime.close()
        many = Path(workdir) / "many"
        many.mkdir()
        source = next((folder / "py").glob("context_*.py")).read_text()
        for i in range(200):
            (many / f"extra_{i}.py").write_text(source.replace("STATE = (", f"STATE = ({i}, "))
        wide = AdaptationRuntime(many, make_agent(env), on_problem=lambda message: None)
        check_many = best(args.repeats, lambda: [wide.refresh() for _ in range(200)]) / 200
        print(f"refresh, nothing changed, 200 files: {check_many * 1e6:.1f} us a check")

        # 2. the control loop
        def loop(with_adaptations: bool):
            agent = make_agent(env)
            runtime = AdaptationRuntime(folder / "py", agent) if with_adaptations else None
            result = control(env, atomic_policy(env, table, 1), runtime, agent=agent,
                             decisions=args.decisions, seed=1)
            if runtime is not None:
                runtime.close()
            return result

        for label, flag in (("atomic policy", False), ("Auto-COP", True)):
            result = loop(flag)
            seconds = best(args.repeats, lambda: loop(flag))
            print(f"control loop, {label}: {seconds / result.decisions * 1e6:.2f} us a decision, "
                  f"{seconds / result.ticks * 1e6:.2f} us a tick ({result.adaptations} adaptations "
                  f"in {result.decisions} decisions)")

        # 3. one adaptation's dispatch
        agent = inert_agent(env.actions)
        runtime = AdaptationRuntime(folder / "py", agent)
        adaptation = runtime.adaptations[(60, 0, 1)]
        context = adaptation.context
        n = 20_000

        def dispatch():
            for _ in range(n):
                context.activate()
                agent.option()
                context.deactivate()

        print(f"activate + option() ({len(adaptation.actions)} actions, no-op agent) + deactivate: "
              f"{best(args.repeats, dispatch) / n * 1e6:.2f} us")
        runtime.close()


if __name__ == "__main__":
    main()
