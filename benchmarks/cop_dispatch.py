"""Cost of a call through the COP runtime, in nanoseconds per call (best of several repeats).

    python benchmarks/cop_dispatch.py [--calls N] [--repeats R]

Each figure times N calls of `agent.drive(1)` in a loop with `time.perf_counter_ns` and keeps
the fastest of R repeats; the loop's own cost is included in every figure alike. The variations
are adapted on the agent instance, as generated adaptations are.
"""

from __future__ import annotations

import argparse
import threading
import time

from autocop_cli.cop import Context, Trait, proceed


class Agent:
    def drive(self, speed):
        return speed


def _variation(self, speed):
    return proceed()


def per_call_ns(agent: Agent, calls: int, repeats: int) -> float:
    """The attribute lookup is part of each call, as in user code."""
    best = None
    for _ in range(repeats):
        loop = range(calls // 10)
        start = time.perf_counter_ns()
        for _ in loop:
            agent.drive(1); agent.drive(1); agent.drive(1); agent.drive(1); agent.drive(1)  # noqa
            agent.drive(1); agent.drive(1); agent.drive(1); agent.drive(1); agent.drive(1)  # noqa
        elapsed = time.perf_counter_ns() - start
        best = elapsed if best is None or elapsed < best else best
    return best / (calls // 10 * 10)


def _activate_call_deactivate(calls: int, repeats: int, others: int = 0) -> float:
    """The control loop's pattern (SPEC §8): activate, call the option, deactivate; ``others``
    more contexts adapt ``option`` too (one per state, as generated adaptations do) and stay
    inactive."""
    agent = Agent()
    ctx = Context("Context_60_0_1")
    ctx.adapt(agent, Trait({"option": lambda self: self.drive(1)}))
    for i in range(others):
        Context(f"Context_{i}").adapt(agent, Trait({"option": lambda self: self.drive(2)}))
    best = None
    for _ in range(repeats):
        start = time.perf_counter_ns()
        for _ in range(calls):
            ctx.activate()
            agent.option()
            ctx.deactivate()
        elapsed = time.perf_counter_ns() - start
        best = elapsed if best is None or elapsed < best else best
    return best / calls


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--calls", type=int, default=200_000, help="calls per repeat")
    parser.add_argument("--repeats", type=int, default=7, help="repeats; the fastest counts")
    options = parser.parse_args()
    calls, repeats = options.calls, options.repeats

    figures: list[tuple[str, float]] = []
    plain = Agent()
    figures.append(("plain method", per_call_ns(plain, calls, repeats)))

    agent = Agent()
    contexts = [Context(f"Context_{i}") for i in range(3)]
    for ctx in contexts:
        ctx.adapt(agent, Trait({"drive": _variation}))
    figures.append(("adapted, nothing active", per_call_ns(agent, calls, repeats)))

    # A context active in another thread's `with` block puts the dispatcher in place; here it
    # finds no variation and runs the base.
    entered, release = threading.Event(), threading.Event()

    def hold() -> None:
        with contexts[0]:
            entered.set()
            release.wait()

    holder = threading.Thread(target=hold)
    holder.start()
    entered.wait()
    figures.append(("adapted, active elsewhere only", per_call_ns(agent, calls, repeats)))
    release.set()
    holder.join()

    contexts[0].activate()
    figures.append(("1 active variation + proceed", per_call_ns(agent, calls, repeats)))
    contexts[1].activate()
    contexts[2].activate()
    figures.append(("3 stacked variations + proceed", per_call_ns(agent, calls, repeats)))
    for ctx in contexts:
        ctx.deactivate()
    assert agent.drive(7) == 7 and "drive" not in vars(agent)

    figures.append(
        ("activate + option() + deactivate", _activate_call_deactivate(calls // 10, repeats))
    )
    figures.append(
        ("the same, 100 contexts adapt option()", _activate_call_deactivate(calls // 10, repeats, 100))
    )
    width = max(len(label) for label, _ in figures)
    base = figures[0][1]
    for label, ns in figures:
        print(f"{label:<{width}}  {ns:8.1f} ns/call  ({ns / base:4.2f}x plain)")


if __name__ == "__main__":
    main()
