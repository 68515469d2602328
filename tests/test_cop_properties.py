"""Property tests: random activation programs checked, call by call, against a simple model.

A program is a random tree of steps over a few contexts: global activate / deactivate, `with`
blocks (nested), calls, calls where one variation raises, and hot reloads (a context's trait
unadapted and adapted again while any activations are in force). Each context adapts `drive`
(which has a base) and `extra` (which it adds), either on the instance or on its class, and
`halt` (which has a base), by a variation marked `without_proceed` for the even contexts (a call
ends there) and one that proceeds for the odd ones. The model keeps, per context, its global
count and stamp and the open `with` blocks, and predicts each call's chain: instance variations,
then class ones, each youngest first, then the base.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from autocop_cli.cop import (
    ActivationAgePolicy,
    Context,
    CopError,
    PriorityPolicy,
    Trait,
    active_contexts,
    proceed,
    resolved_chain,
    set_policy,
    without_proceed,
)

N_CONTEXTS = 4

step = st.deferred(
    lambda: st.one_of(
        st.tuples(st.just("activate"), st.integers(0, N_CONTEXTS - 1)),
        st.tuples(st.just("deactivate"), st.integers(0, N_CONTEXTS - 1)),
        st.tuples(st.just("call")),
        st.tuples(st.just("fail"), st.integers(0, N_CONTEXTS - 1)),
        st.tuples(st.just("reload"), st.integers(0, N_CONTEXTS - 1)),
        st.tuples(st.just("with"), st.integers(0, N_CONTEXTS - 1), st.lists(step, max_size=5)),
    )
)
programs = st.lists(step, max_size=25)
levels = st.lists(st.sampled_from(["instance", "class"]), min_size=N_CONTEXTS, max_size=N_CONTEXTS)
priorities = st.one_of(  # None: the default activation-age policy
    st.none(), st.lists(st.integers(0, 2), min_size=N_CONTEXTS, max_size=N_CONTEXTS)
)


@dataclass
class Model:
    clock: int = 0
    counts: list[int] = field(default_factory=lambda: [0] * N_CONTEXTS)
    stamps: list[int] = field(default_factory=lambda: [0] * N_CONTEXTS)
    blocks: list[tuple[int, int]] = field(default_factory=list)  # (context, stamp), outermost first
    priorities: list[int] | None = None  # set: PriorityPolicy is in force

    def started(self, i: int) -> int | None:
        """When context i's activation in force began, or None when it is not active."""
        starts = [stamp for ctx, stamp in self.blocks if ctx == i]
        if self.counts[i]:
            starts.append(self.stamps[i])
        return min(starts) if starts else None

    def count(self, i: int) -> int:
        return self.counts[i] + sum(1 for ctx, _ in self.blocks if ctx == i)

    def youngest_first(self) -> list[int]:
        active = [i for i in range(N_CONTEXTS) if self.started(i) is not None]
        return sorted(active, key=lambda i: -self.started(i))

    def chain(self, level_of: list[str]) -> list[int]:
        order = self.youngest_first()
        if self.priorities is not None:
            order.sort(key=lambda i: -self.priorities[i])  # stable: ties stay youngest first
        return [i for i in order if level_of[i] == "instance"] + [
            i for i in order if level_of[i] == "class"
        ]


traits: list = []  # per context of the current world: (target, trait), for the reload step


def make_world(level_of: list[str], priorities: list[int] | None):
    class Agent:
        def drive(self, speed):
            return ["base", speed]

        def halt(self):
            return ["base"]

    agent = Agent()
    agent.failing = None
    traits.clear()
    contexts = [
        Context(f"C{i}", priority=priorities[i] if priorities else 0) for i in range(N_CONTEXTS)
    ]
    for i, ctx in enumerate(contexts):

        def drive(self, speed, name=ctx.name):
            if self.failing == name:
                raise ValueError(name)
            return [name] + proceed()

        def extra(self, name=ctx.name):
            try:
                rest = proceed()
            except CopError:
                rest = ["end"]  # the last variation: `extra` has no base
            return [name] + rest

        def proceeding_halt(self, name=ctx.name):
            return [name] + proceed()

        # (a marked variation ends the call: what proceed() would reach is not run)
        halt = without_proceed(lambda self, name=ctx.name: [name]) if i % 2 == 0 else proceeding_halt
        target = agent if level_of[i] == "instance" else Agent
        trait = Trait({"drive": drive, "extra": extra, "halt": halt})
        ctx.adapt(target, trait)
        traits.append((target, trait))
    return Agent, agent, contexts


def check_calls(model: Model, agent, contexts, level_of) -> None:
    expected = [contexts[i].name for i in model.chain(level_of)]
    assert agent.drive(7) == expected + ["base", 7]
    ends = [k for k, i in enumerate(model.chain(level_of)) if i % 2 == 0]  # at a marked variation
    assert agent.halt() == (expected[: ends[0] + 1] if ends else expected + ["base"])
    if expected:
        assert agent.extra() == expected + ["end"]
    else:
        with pytest.raises(AttributeError):
            agent.extra()
    assert [link.context for link in resolved_chain(agent, "drive")] == [
        contexts[i] for i in model.chain(level_of)
    ] + [None]
    records = active_contexts()
    assert [r.context for r in records] == [contexts[i] for i in model.youngest_first()]
    assert [r.count for r in records] == [model.count(i) for i in model.youngest_first()]
    for i, ctx in enumerate(contexts):
        assert ctx.is_active == (model.started(i) is not None)


def run(program, model: Model, agent, contexts, level_of) -> None:
    for kind, *args in program:
        if kind == "activate":
            (i,) = args
            contexts[i].activate()
            model.counts[i] += 1
            if model.counts[i] == 1:
                model.clock += 1
                model.stamps[i] = model.clock
        elif kind == "deactivate":
            (i,) = args
            if model.counts[i] == 0:
                with pytest.raises(CopError, match="not active"):
                    contexts[i].deactivate()
            else:
                contexts[i].deactivate()
                model.counts[i] -= 1
        elif kind == "fail":
            (i,) = args
            agent.failing = contexts[i].name
            if i in model.chain(level_of):
                with pytest.raises(ValueError, match=contexts[i].name):
                    agent.drive(1)
            else:
                assert agent.drive(1)[-2:] == ["base", 1]
            agent.failing = None
        elif kind == "reload":
            (i,) = args
            target, trait = traits[i]
            contexts[i].unadapt(target, trait)
            assert agent.drive(7) == [contexts[j].name for j in model.chain(level_of) if j != i] + ["base", 7]
            contexts[i].adapt(target, trait)
        elif kind == "with":
            i, body = args
            model.clock += 1
            model.blocks.append((i, model.clock))
            with contexts[i]:
                run(body, model, agent, contexts, level_of)
            model.blocks.pop()
        check_calls(model, agent, contexts, level_of)


@settings(max_examples=400, deadline=None)
@given(program=programs, level_of=levels, priorities=priorities)
def test_every_call_follows_the_model_and_the_base_is_back_at_the_end(
    program, level_of, priorities
):
    Agent, agent, contexts = make_world(level_of, priorities)
    base_drive = Agent.__dict__["drive"]
    model = Model(priorities=priorities)
    previous = set_policy(PriorityPolicy() if priorities is not None else ActivationAgePolicy())
    try:
        run(program, model, agent, contexts, level_of)
        for i, ctx in enumerate(contexts):
            for _ in range(model.counts[i]):
                ctx.deactivate()
    finally:
        set_policy(previous)
        for ctx in contexts:  # after a failure, leave nothing active for the next example
            while ctx.is_active:
                ctx.deactivate()
    assert active_contexts() == []
    assert agent.drive(3) == ["base", 3]
    assert Agent.__dict__["drive"] is base_drive
    assert set(vars(agent)) == {"failing"}
    assert "extra" not in Agent.__dict__ and not hasattr(agent, "extra")
