"""Cost of a call through the COP runtime, in nanoseconds per call, next to ContextPy3.

    python benchmarks/cop_dispatch.py [--calls N] [--repeats R] [--baseline CHECKOUT [--turns T]]

Each figure times N calls (or N activation rounds) in a loop with `time.perf_counter_ns`. The
figures are measured in turns, one repeat of each after the other, and each keeps the fastest of
its R repeats. The windows are short (a millisecond or so) and many: on a shared machine most
windows are interrupted, the fastest of many is not, so the figures and their ratios hold under
load. The loop's own cost is included in every figure alike. The variations are adapted on the
instance, as generated adaptations are; each figure has its own objects and contexts, and its
timed loop its own code object (CPython specialises call sites per code object). The plain
call is measured on an `Agent` (other instances of the class are adapted) and on a class
nothing adapts.

ContextPy3 (``pip install contextpy3``, or ``pip install -e '.[bench]'``) is the reference: a
layer-based COP library for Python whose `around` advice and `proceed` match ours, measured as
released (1.0) and with its chain cache keyed as its lookup expects (`_key_cache_by_layers`).
When it is not installed its rows are left out.

``--baseline CHECKOUT`` compares with another version of the runtime (a checkout or an
extracted tree holding `autocop_cli/`, first on the path of its processes): T processes of each
version in turns, baseline first. Each figure in nanoseconds is the fastest of its processes;
each ratio (to the plain call, ContextPy3 to autocop) is taken within a process, the median of
the processes: the plain call itself differs by several percent from one process to the next.

The activation rounds call an `option()` marked `without_proceed`, as generated adaptations'
`option()` is (the dispatcher then calls it without a frame for `proceed`); one row gives the
round with an option not marked.

The targets were set on a machine where a plain call took 36 ns; on another machine the ratio
to the plain call measured in the same run says the same (1,000 ns there is about 28x a plain
call), so the script prints both verdicts.
"""

from __future__ import annotations

import argparse
import gc
import json
import os
import statistics
import subprocess
import sys
import threading
import time
from collections.abc import Callable
from contextvars import ContextVar

from autocop_cli.cop import Context, Trait, proceed

try:
    from autocop_cli.cop import without_proceed
except ImportError:  # a runtime from before the mark (--baseline): its calls all push a frame
    def without_proceed(function: Callable[..., object]) -> Callable[..., object]:
        return function

TARGETS = {  # the figures the COP runtime promises (docs/cop.md): (unit, limit)
    "activate + option() + deactivate": ("ns", 1000.0),
    "1 active variation + proceed": ("ns", 450.0),
    "adapted, nothing active, after activations": ("x plain", 1.1),
}
TARGET_PLAIN_NS = 36.0  # a plain call on the machine the targets in ns were set on
REFERENCE_FACTOR = 5.0  # ... and each at least this many times faster than ContextPy3
REFERENCE = "ContextPy3: "  # the prefix of ContextPy3's figures, as released (1.0)
REFERENCE_FIXED = "ContextPy3, cache fixed: "  # ... and with its chain cache keyed as meant


class Agent:
    def drive(self, speed):
        return speed


class Unadapted:
    """A class no context adapts: its plain call is the reference for `Agent`'s, an instance of
    a class whose other instances are adapted."""

    def drive(self, speed):
        return speed


def _variation(self, speed):
    return proceed()


def _direct_variation(self, speed):  # (what `proceed` costs: the figure with it, less this one)
    return speed


def _own_code(run: Callable[[int], int]) -> Callable[[int], int]:
    """`run` with a code object of its own. CPython specialises each call site for what it
    meets there and keeps that in the code object: a loop shared by every figure would run each
    figure with the sites specialised (or given up on) by the figure before it."""
    run.__code__ = run.__code__.replace()
    return run


def _calls_of_drive(agent: object) -> Callable[[int], int]:
    """A timed loop of `agent.drive(1)`, the attribute lookup included as in user code."""

    def run(calls: int) -> int:
        loop = range(calls // 10)
        start = time.perf_counter_ns()
        for _ in loop:
            agent.drive(1); agent.drive(1); agent.drive(1); agent.drive(1); agent.drive(1)  # noqa
            agent.drive(1); agent.drive(1); agent.drive(1); agent.drive(1); agent.drive(1)  # noqa
        return time.perf_counter_ns() - start

    return _own_code(run)


def _reads_of_speed(agent: object) -> Callable[[int], int]:
    """A timed loop of reads of the attribute `agent.speed` (user code reading the object)."""

    def run(calls: int) -> int:
        loop = range(calls // 10)
        start = time.perf_counter_ns()
        for _ in loop:
            agent.speed; agent.speed; agent.speed; agent.speed; agent.speed  # noqa
            agent.speed; agent.speed; agent.speed; agent.speed; agent.speed  # noqa
        return time.perf_counter_ns() - start

    return _own_code(run)


def having_speed(agent: Agent) -> Agent:
    """`agent` with an attribute of its own, `speed`, for the reads."""
    agent.speed = 1
    return agent


def _rounds(step: Callable[[], None]) -> Callable[[int], int]:
    """A timed loop of `step()`, one call per round (the N of the figures divided by 10)."""

    def run(calls: int) -> int:
        loop = range(calls // 10)
        start = time.perf_counter_ns()
        for _ in loop:
            step()
        return (time.perf_counter_ns() - start) * 10

    return _own_code(run)


def adapted(contexts: int, active: int, variation: Callable[..., object] = _variation) -> Agent:
    """An agent whose `drive` `contexts` contexts adapt, the first `active` of them active."""
    agent = Agent()
    made = [Context(f"Context_{i}") for i in range(contexts)]
    for ctx in made:
        ctx.adapt(agent, Trait({"drive": variation}))
    for ctx in made[:active]:
        ctx.activate()
    return agent


def after_activations() -> Agent:
    """Three contexts adapt `drive`, were active (globally and in `with` blocks), are not now."""
    agent = having_speed(Agent())
    made = [Context(f"Context_{i}") for i in range(3)]
    for ctx in made:
        ctx.adapt(agent, Trait({"drive": _variation}))
    for _ in range(100):
        for ctx in made:
            ctx.activate()
            agent.drive(1)
            ctx.deactivate()
            with ctx:
                agent.drive(1)
    assert "drive" not in vars(agent)
    return agent


def active_elsewhere() -> tuple[Agent, Callable[[], None]]:
    """A context active in another thread's `with` block puts the dispatcher in place; here it
    finds no variation and runs the base. Returns the agent and how to end the other thread."""
    agent, ctx = Agent(), Context("Context_elsewhere")
    ctx.adapt(agent, Trait({"drive": _variation}))
    entered, release = threading.Event(), threading.Event()

    def hold() -> None:
        with ctx:
            entered.set()
            release.wait()

    holder = threading.Thread(target=hold)
    holder.start()
    entered.wait()

    def end() -> None:
        release.set()
        holder.join()

    return agent, end


def activate_call_deactivate(others: int = 0, marked: bool = True) -> Callable[[], None]:
    """The control loop's step: activate, call the option, deactivate; ``others`` more contexts
    adapt ``option`` too (one per state, as generated adaptations do) and stay inactive. The
    option is marked `without_proceed`, as a generated adaptation's is (``marked`` False: not)."""
    agent, ctx = Agent(), Context("Context_60_0_1")
    option = lambda self: self.drive(1)  # noqa: E731 (a function of its own: the mark is set on it)
    if marked:
        without_proceed(option)
    ctx.adapt(agent, Trait({"option": option}))
    for i in range(others):
        Context(f"Context_{i}").adapt(agent, Trait({"option": without_proceed(lambda self: self.drive(2))}))
    activate, deactivate = ctx.activate, ctx.deactivate

    def step() -> None:
        activate()
        agent.option()
        deactivate()

    return step


def round_parts() -> dict[str, Callable[[int], int]]:
    """The control loop's step in parts: the activation and deactivation without the call, and
    the call of `option()` while its context stays active (each a round, as the step is)."""
    agent, ctx = Agent(), Context("Context_parts")
    ctx.adapt(agent, Trait({"option": without_proceed(lambda self: self.drive(1))}))
    activate, deactivate, active = ctx.activate, ctx.deactivate, Context("Context_active")
    active.adapt(held := Agent(), Trait({"option": without_proceed(lambda self: self.drive(1))}))
    active.activate()

    def switch() -> None:
        activate()
        deactivate()

    def call() -> None:
        held.option()

    return {"part: activate() + deactivate()": _rounds(switch),
            "part: option() while active": _rounds(call)}


def with_block_call() -> Callable[[], None]:
    agent, ctx = Agent(), Context("Context_with")
    ctx.adapt(agent, Trait({"option": without_proceed(lambda self: self.drive(1))}))

    def step() -> None:
        with ctx:
            agent.option()

    return step


class _EmptyBlock:
    __slots__ = ()

    def __enter__(self) -> None:
        pass

    def __exit__(self, exc_type: object, exc: object, traceback: object) -> None:
        pass


class _SettingBlock(_EmptyBlock):
    """A block whose start only sets a context variable to a new object, as a `with ctx:`
    block's start does at least (the end of ours sets nothing)."""

    __slots__ = ()
    variable: ContextVar = ContextVar("cop_dispatch_block", default=None)

    def __enter__(self) -> None:
        self.variable.set([self])


def empty_with_block(block: _EmptyBlock) -> Callable[[], None]:
    """What the `with` statement costs around the round's call of `option()` (a plain method
    here) with `__enter__` and `__exit__` of Python that do nothing, or only the set."""
    agent = Agent()
    agent.option = Unadapted().drive

    def step() -> None:
        with block:
            agent.option(1)

    return step


def lock_pair() -> Callable[[], None]:
    """What a locked activation pays for its lock: `threading.RLock` taken and given back."""
    lock = threading.RLock()
    acquire, release = lock.acquire, lock.release

    def step() -> None:
        acquire()
        try:
            pass
        finally:
            release()

    return step


class _Token:
    __slots__ = ("free",)


def token_pair() -> Callable[[], None]:
    """What a short path pays instead: the runtime's token (a slot attribute) deleted and set."""
    token = _Token()
    token.free = True

    def step() -> None:
        try:
            del token.free
        except AttributeError:
            return
        try:
            pass
        finally:
            token.free = True

    return step


def context_variable_sets() -> Callable[[], None]:
    """What a `with` block pays for being seen by its thread or task alone: a `ContextVar` set
    (a new mapping and a token each time), twice a round as the block's start and its end paid
    before the end stopped resetting it."""
    variable = ContextVar("cop_dispatch_building_block", default=None)
    set_value, first, second = variable.set, object(), object()

    def step() -> None:
        set_value(first)
        set_value(second)

    return step


def thread_local_read() -> Callable[[], None]:
    """What the dispatcher and `proceed` each pay to find the thread's stack of frames."""
    calls = threading.local()
    calls.stack = []

    def step() -> None:
        calls.stack

    return step


def _takes_anything(*args, **kwargs):  # (as `proceed` does)
    return args


def _takes_nothing():
    return None


def variadic_call() -> Callable[[], None]:
    """What `proceed()` pays for its signature: a call of a function of (*args, **kwargs),
    which makes a new keyword dict every time (the next row calls a function of no parameters)."""

    def step() -> None:
        _takes_anything()

    return step


def plain_function_call() -> Callable[[], None]:
    def step() -> None:
        _takes_nothing()

    return step


def _key_cache_by_layers(descriptor: object) -> None:
    """Make one ContextPy3 layered method keep its chains by the active layers.

    ContextPy3 1.0 looks a chain up by the tuple of active layers but stores it under the
    function `active_layers` (``self._cache[active_layers] = ...`` in `cache_methods`), so every
    call of a layered method builds its chain again. This stores each chain under the layers it
    was built for as well, as the lookup expects: the reference without that bug."""
    build = type(descriptor).cache_methods

    def cache_methods(layers: tuple) -> object:
        chain = descriptor._cache[layers] = build(descriptor, layers)
        return chain

    descriptor.cache_methods = cache_methods  # (found on the instance before the class)


def contextpy3_figures(cp: object, cache_fixed: bool = False) -> dict[str, Callable[[int], int]]:
    """The same situations written with ContextPy3 layers and `around` advice (with
    `cache_fixed`, each layered method keeps its chains, see `_key_cache_by_layers`)."""
    layers = [cp.Layer(f"L{i}") for i in range(3)]
    first, second, third = layers

    class Cp3Agent:
        @cp.base
        def drive(self, speed):
            return speed

        @cp.around(first)
        def drive(self, speed):  # noqa: F811 (ContextPy3 layers a method by redefining it)
            return cp.proceed(speed)  # ContextPy3 passes on only the arguments given

        @cp.around(second)
        def drive(self, speed):  # noqa: F811
            return cp.proceed(speed)  # ContextPy3 passes on only the arguments given

        @cp.around(third)
        def drive(self, speed):  # noqa: F811
            return cp.proceed(speed)  # ContextPy3 passes on only the arguments given

        def plain_drive(self, speed):
            return speed

        @cp.around(first)
        def option(self):
            return self.plain_drive(1)

    if cache_fixed:
        _key_cache_by_layers(Cp3Agent.__dict__["drive"])
        _key_cache_by_layers(Cp3Agent.__dict__["option"])
    agent = Cp3Agent()

    def stacked(count: int) -> Callable[[int], int]:
        run = _calls_of_drive(agent)

        def measured(calls: int) -> int:
            for layer in layers[:count]:
                cp.global_activate_layer(layer)
            try:
                return run(calls)
            finally:
                for layer in layers[:count]:
                    cp.global_deactivate_layer(layer)

        return measured

    def activate_call_deactivate_cp3() -> None:
        cp.global_activate_layer(first)
        agent.option()
        cp.global_deactivate_layer(first)

    def with_block_cp3() -> None:
        with cp.active_layer(first):
            agent.option()

    return {
        "adapted, nothing active": stacked(0),
        "1 active variation + proceed": stacked(1),
        "3 stacked variations + proceed": stacked(3),
        "activate + option() + deactivate": _rounds(activate_call_deactivate_cp3),
        "with ctx: option()": _rounds(with_block_cp3),
    }


def measure(figures: dict[str, Callable[[int], int]], calls: int, repeats: int) -> dict[str, float]:
    """The fastest window of each figure. As `timeit` does, the garbage collector is off while
    timing (it is run between rounds), so that no figure pays for another's garbage."""
    best: dict[str, float] = {}
    gc.disable()
    try:
        for _ in range(repeats):
            for label, run in figures.items():
                ns = run(calls) / (calls // 10 * 10)
                best[label] = min(best.get(label, ns), ns)
            gc.collect()
    finally:
        gc.enable()
    return best


def measured_here(calls: int, repeats: int) -> dict[str, float]:
    """Every figure (ContextPy3's prefixed, when installed), from the runtime imported here."""
    elsewhere, end_elsewhere = active_elsewhere()
    figures = {
        "plain method": _calls_of_drive(Agent()),
        "plain method, a class nothing adapts": _calls_of_drive(Unadapted()),
        "adapted, nothing active": _calls_of_drive(adapted(3, 0)),
        "adapted, nothing active, after activations": _calls_of_drive(after_activations()),
        "attribute read, an object nothing adapts": _reads_of_speed(having_speed(Agent())),
        "attribute read, the object after activations": _reads_of_speed(after_activations()),
        "adapted, active elsewhere only": _calls_of_drive(elsewhere),
        "1 active variation + proceed": _calls_of_drive(adapted(3, 1)),
        "3 stacked variations + proceed": _calls_of_drive(adapted(3, 3)),
        "activate + option() + deactivate": _rounds(activate_call_deactivate()),
        "the same, 100 contexts adapt option()": _rounds(activate_call_deactivate(100)),
        "the same, option() not marked without_proceed": _rounds(activate_call_deactivate(marked=False)),
        **round_parts(),
        "with ctx: option()": _rounds(with_block_call()),
        "1 active variation, no proceed": _calls_of_drive(adapted(1, 1, _direct_variation)),
        "building block: with, enter and exit empty": _rounds(empty_with_block(_EmptyBlock())),
        "building block: with, enter sets a ContextVar": _rounds(empty_with_block(_SettingBlock())),
        "building block: RLock acquire + release": _rounds(lock_pair()),
        "building block: the token taken + given back": _rounds(token_pair()),
        "building block: two ContextVar.set": _rounds(context_variable_sets()),
        "building block: a threading.local read": _rounds(thread_local_read()),
        "building block: call of f(*args, **kwargs)": _rounds(variadic_call()),
        "building block: call of f()": _rounds(plain_function_call()),
    }
    try:
        import contextpy3
    except ImportError:
        reference = {}
    else:
        reference = {f"{REFERENCE}{k}": run for k, run in contextpy3_figures(contextpy3).items()}
        reference.update({f"{REFERENCE_FIXED}{k}": run
                          for k, run in contextpy3_figures(contextpy3, cache_fixed=True).items()})
    try:
        return measure({**figures, **reference}, calls, repeats)
    finally:
        end_elsewhere()


def in_processes(checkout: str, options: argparse.Namespace) -> dict[str, float]:
    """The figures of one process whose `autocop_cli` is the one in `checkout`."""
    env = {**os.environ, "PYTHONPATH": os.path.abspath(checkout)}
    command = [sys.executable, __file__, "--calls", str(options.calls),
               "--repeats", str(options.repeats), "--json"]
    done = subprocess.run(command, env=env, check=True, capture_output=True, text=True)
    report = json.loads(done.stdout)
    expected = os.path.join(os.path.abspath(checkout), "autocop_cli")
    if not report["runtime"].startswith(expected):
        sys.exit(f"the process under {checkout} imported autocop_cli from {report['runtime']}")
    return report["best"]


def fastest(runs: list[dict[str, float]]) -> dict[str, float]:
    """Each figure's fastest over processes (nanoseconds)."""
    return {label: min(run[label] for run in runs) for label in runs[0]}


def within(runs: list[dict[str, float]], numerator: str, denominator: str) -> float:
    """The ratio of two figures measured in the same process, the median over processes (the
    plain call itself differs by several percent from one process to the next)."""
    return statistics.median(run[numerator] / run[denominator] for run in runs)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--calls", type=int, default=1_000, help="calls per repeat")
    parser.add_argument("--repeats", type=int, default=300, help="repeats; the fastest counts")
    parser.add_argument("--baseline", metavar="CHECKOUT",
                        help="also measure the runtime of this checkout, in turns with this one")
    parser.add_argument("--turns", type=int, default=2,
                        help="with --baseline: processes of each version, alternated")
    parser.add_argument("--json", action="store_true", help="print the figures as JSON")
    options = parser.parse_args()

    import autocop_cli.cop.core as runtime

    if options.json:
        best = measured_here(options.calls, options.repeats)
        print(json.dumps({"runtime": runtime.__file__, "best": best}))
        return
    before = None
    if options.baseline:
        here = os.path.dirname(os.path.dirname(os.path.dirname(runtime.__file__)))
        before, now = [], []
        for _ in range(options.turns):
            before.append(in_processes(options.baseline, options))
            now.append(in_processes(here, options))
        print(f"before: {options.baseline}; now: {here} ({options.turns} processes each; "
              f"ns: the fastest of them, ratios: their median)\n")
    else:
        now = [measured_here(options.calls, options.repeats)]
    if not any(label.startswith(REFERENCE) for label in now[0]):
        print("ContextPy3 is not installed (pip install contextpy3): its column is left out\n")
    report(now, before)


def report(now: list[dict[str, float]], before: list[dict[str, float]] | None) -> None:
    best = fastest(now)
    figures = [label for label in best
               if not label.startswith((REFERENCE, REFERENCE_FIXED))]
    plain = "plain method"
    width = max(len(label) for label in figures)
    head = f"{'':<{width}}  "
    if before is not None:
        head += f"{'before':>10}  "
    head += f"{'autocop':>10}  "
    if before is not None:
        head += f"{'/ before':>8}  "
    print(head + f"{'x plain':>7}  {'ContextPy3':>10}  {'faster':>6}  "
                 f"{'cache fixed':>11}  {'faster':>6}")
    for label in figures:
        ns = best[label]
        line = f"{label:<{width}}  "
        if before is not None:
            line += f"{fastest(before)[label]:7.1f} ns  "
        line += f"{ns:7.1f} ns  "
        if before is not None:
            line += f"{ns / fastest(before)[label]:7.2f}x  "
        line += f"{within(now, label, plain):6.2f}x"
        for prefix in (REFERENCE, REFERENCE_FIXED):
            reference = prefix + label
            if reference in best:
                line += f"  {best[reference]:8.1f} ns  {within(now, reference, label):5.1f}x"
        print(line)

    print("\ntargets:")
    for label, (unit, limit) in TARGETS.items():
        value = best[label] if unit == "ns" else within(now, label, plain)
        verdict = "met" if value <= limit else "NOT met"
        line = f"  {label}: {value:.2f} {unit} (target <= {limit:g} {unit}): {verdict}"
        if unit == "ns":  # the same target as a ratio to the plain call
            ratio, ratio_limit = within(now, label, plain), limit / TARGET_PLAIN_NS
            verdict = "met" if ratio <= ratio_limit else "NOT met"
            line += f"; {ratio:.1f}x plain (<= {ratio_limit:.1f}x): {verdict}"
        print(line)
    for label in figures:
        reference = REFERENCE + label
        if reference in best:
            factor = within(now, reference, label)
            verdict = "met" if factor >= REFERENCE_FACTOR else "NOT met"
            line = (f"  {label} vs ContextPy3: {factor:.1f}x faster "
                    f"(target >= {REFERENCE_FACTOR:g}x): {verdict}")
            fixed = within(now, REFERENCE_FIXED + label, label)
            verdict = "met" if fixed >= REFERENCE_FACTOR else "NOT met"
            print(f"{line}; {fixed:.1f}x its cache fixed: {verdict}")


if __name__ == "__main__":
    main()
