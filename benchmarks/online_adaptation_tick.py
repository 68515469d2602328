"""An adaptation's ticks inside `autocop run` and inside the online loop, side by side, and the
steps from one to the other.

The online loop runs N ticks (its folder of modules and Q-table are what both paths execute).
Then, in this process, every adaptation of that folder is executed again and again (each from
its own state: reset there, execute, next), in these ways:

  run                      `autocop run`'s: a plain agent, the value hook judged by the Q-table
  online agent, no learning  the online loop's agent with the plain `Agent.act` and run's hook
  + learning tick          its action methods are its learning ticks (the atomic update)
  + online's value hook    the hook answers from the values it learns (options stop elsewhere)
  + SMDP update            the loop's `_execute`: the execution's discounted return and its
                           option value update (what the online loop runs)

Each step changes one thing of the one before. A figure is the best of R rounds, the rounds
interleaved (a drift of the shared machine's speed touches every way alike); the time of the
resets alone is measured and taken off. It takes the online loop apart, so it uses its private
parts (`_Loop`, `_execute`).

    python benchmarks/online_adaptation_tick.py [--sim warehouse] [--steps N] [--executions N] [--repeats R] [--clock wall|cpu]
"""

from __future__ import annotations

import argparse
import itertools
import os
import shutil
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from autocop_cli import online as online_module
from autocop_cli.agent import QTable, load_qtable, selection_margin
from autocop_cli.runtime import AdaptationRuntime, make_agent
from autocop_cli.runtime.actuator import Agent
from autocop_cli.runtime.control import INTERRUPT_TOLERANCE, OptionClock, make_system

control_module = sys.modules["autocop_cli.runtime.control"]  # the package exports control()
CLOCKS = {"wall": time.perf_counter, "cpu": time.process_time}


def run_way(folder: Path, table: QTable) -> tuple[Any, Any, Callable]:
    """What `autocop run` does with an adaptation (control._execute)."""
    env = make_system(None, table).env
    agent = make_agent(env)
    runtime = AdaptationRuntime(folder / "py", agent, check_generation=False)
    agent.judge_by(table.atomic, selection_margin(table, INTERRUPT_TOLERANCE))
    clock, reloads = OptionClock(interrupts=False), []
    return agent, runtime, lambda loaded, state: control_module._execute(loaded, agent, runtime, reloads, clock)


def online_way(folder: Path, table: QTable, step: str) -> tuple[Any, Any, Callable]:
    """The online loop's agent and values on the same Q-table, as far as ``step``."""
    env = make_system(None, table).env
    params = online_module.OnlineParams(decision_cost=online_module.default_decision_cost(env.spec))
    loop = online_module._Loop(env, folder / "unused", params, 0, {}, env.describe(), None, None)
    for state, row in table.atomic.items():
        loop.table.atomic[state] = list(row)
    loop.values.margin = selection_margin(loop.table, params.tolerance)
    agent = loop.agent
    runtime = loop.runtime = AdaptationRuntime(folder / "py", agent, check_generation=False)
    loop.clock = OptionClock(interrupts=False)
    if step in ("no learning", "learning tick"):
        agent.judge_by(table.atomic, selection_margin(table, INTERRUPT_TOLERANCE))  # run's hook
    if step == "no learning":
        for name in agent.actions:  # the class's action methods, which call act...
            vars(agent).pop(name, None)
        agent.act = Agent.act.__get__(agent)  # ...the plain one
    if step == "SMDP update":
        return agent, runtime, loop._execute
    return agent, runtime, lambda loaded, state: control_module.run_adaptation(loaded, agent, loop.clock)


WAYS = {
    "run": None,
    "online agent, no learning": "no learning",
    "+ learning tick": "learning tick",
    "+ online's value hook": "value hook",
    "+ SMDP update": "SMDP update",
}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sim", default="warehouse")
    parser.add_argument("--steps", type=int, default=300_000, help="ticks of the online run whose folder is executed")
    parser.add_argument("--executions", type=int, default=40_000, help="executions per way and round")
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--clock", choices=tuple(CLOCKS), default="cpu")
    args = parser.parse_args()
    clock = CLOCKS[args.clock]
    folder = Path(tempfile.mkdtemp(prefix="autocop-adaptation-tick-"))
    try:
        online_module.online(args.sim, args.steps, out=folder)
        table = load_qtable(folder / "qtable.json")
        ways = {name: (run_way(folder, table) if step is None else online_way(folder, table, step))
                for name, step in WAYS.items()}
        best: dict[str, tuple[float, float, float]] = {}
        for _ in range(args.repeats):
            for name, (agent, runtime, execute) in ways.items():
                in_force = runtime.adaptations
                order = list(itertools.islice(itertools.cycle(sorted(in_force, key=repr)), args.executions))
                reset, begin = agent.reset, agent.begin_decision
                started = clock()
                for state in order:  # the resets alone, taken off below
                    reset(None, state)
                    begin()
                resets = clock() - started
                ticks = 0
                started = clock()
                for state in order:
                    reset(None, state)
                    begin()
                    execute(in_force[state], state)
                    ticks += agent.decision_ticks
                seconds = clock() - started - resets
                figure = (seconds / ticks * 1e6, seconds / len(order) * 1e6, ticks / len(order))
                best[name] = min(best.get(name, figure), figure)
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    print(f"{args.sim}: the adaptations of a {args.steps}-tick online run, {args.executions} executions a way, "
          f"best of {args.repeats}, {args.clock} time; load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    previous = None
    for name, (per_tick, per_execution, ticks) in best.items():
        step = "" if previous is None else f"  {per_tick - previous:+6.2f} us a tick"
        print(f"  {name:28s} {per_tick:6.2f} us a tick {per_execution:7.2f} us an execution ({ticks:.2f} ticks){step}")
        previous = per_tick
    run_tick, online_tick = best["run"][0], best["+ SMDP update"][0]
    print(f"  online / run, an adaptation's tick: {online_tick / run_tick:.2f}x ({online_tick - run_tick:+.2f} us)")


if __name__ == "__main__":
    main()
