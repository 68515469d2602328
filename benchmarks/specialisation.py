"""Which instruction CPython specialises a method call and an attribute read into, by the state
of the object's `__dict__`, and what each costs: the cause behind the idle-call figures of
`benchmarks/cop_dispatch.py` on each Python version (docs/cop.md, "On each Python version").

    python benchmarks/specialisation.py [--calls N] [--repeats R]

Three objects of one class, each read by a loop of its own (CPython keeps what it specialised a
call site for in the site's code object): one nothing touched, one whose `__dict__` was read
(`vars(obj)`, as pickling, `copy` or a debugger do), and one that a context adapted and that was
activated and deactivated (the COP runtime gave its dict a table of its own: docs/cop.md, "The
object's own dict"), as the control loop leaves its agent. After a warm-up the script prints the
instruction each loop's `obj.drive(1)` and `obj.speed` became (`dis`, adaptive) and the
nanoseconds of an iteration (one call and one read), the fastest of R windows of N iterations,
measured in turns; the ratio is to the object nothing touched, in the same run.
"""

from __future__ import annotations

import argparse
import dis
import sys
import time
from collections.abc import Callable

from autocop_cli.cop import Context, Trait, proceed


class Agent:
    def __init__(self) -> None:
        self.speed = 1

    def drive(self, speed):
        return speed


def _loop() -> Callable[[Agent, int], int]:
    """A timed loop of one call and one read, with a code object of its own."""

    def run(obj: Agent, iterations: int) -> int:
        start = time.perf_counter_ns()
        for _ in range(iterations):
            obj.drive(1)
            obj.speed  # noqa: B018
        return time.perf_counter_ns() - start

    run.__code__ = run.__code__.replace()
    return run


def _untouched() -> Agent:
    return Agent()


def _dict_read() -> Agent:
    obj = Agent()
    vars(obj)
    return obj


def _adapted_after_activations() -> Agent:
    obj, ctx = Agent(), Context("Context_1")
    ctx.adapt(obj, Trait({"drive": lambda self, speed: proceed()}))
    for _ in range(3):
        ctx.activate()
        obj.drive(1)
        ctx.deactivate()
    return obj


CASES = {
    "nothing touched the object": _untouched,
    "its __dict__ was read": _dict_read,
    "adapted, after activations (nothing active)": _adapted_after_activations,
}


def specialised(run: Callable[..., int]) -> tuple[str, str]:
    """The instructions the loop's method load and attribute read are now."""
    loads = [i for i in dis.get_instructions(run, adaptive=True) if i.opname.startswith(("LOAD_ATTR", "LOAD_METHOD"))]
    method = next(i.opname for i in loads if i.argval == "drive")
    attribute = next(i.opname for i in loads if i.argval == "speed")
    return method, attribute


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--calls", type=int, default=1_000, help="iterations per window")
    parser.add_argument("--repeats", type=int, default=300, help="windows; the fastest counts")
    args = parser.parse_args()
    cases = {name: (make(), _loop()) for name, make in CASES.items()}
    for obj, run in cases.values():
        for _ in range(20):  # past the adaptive counters' warm-up
            run(obj, 100)
    best = dict.fromkeys(cases, float("inf"))
    for _ in range(args.repeats):
        for name, (obj, run) in cases.items():
            best[name] = min(best[name], run(obj, args.calls) / args.calls)
    reference = best["nothing touched the object"]
    print(f"Python {sys.version.split()[0]}: one call of obj.drive(1) and one read of obj.speed, "
          f"ns an iteration (the fastest of {args.repeats} windows of {args.calls})")
    for name, (obj, run) in cases.items():
        method, attribute = specialised(run)
        print(f"  {name:45s} {best[name]:6.1f} ns  {best[name] / reference:4.2f}x  drive: {method}, speed: {attribute}")


if __name__ == "__main__":
    main()
