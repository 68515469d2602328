"""The COP runtime's rules, one test per rule, and its isolation per thread and task."""

from __future__ import annotations

import asyncio
import gc
import signal
import subprocess
import sys
import threading
import weakref
from types import FunctionType

import pytest

from autocop_cli.cop import (
    ActivationAgePolicy,
    ActiveContext,
    ChainLink,
    Context,
    CopError,
    PriorityPolicy,
    StrictPolicy,
    Trait,
    active_contexts,
    proceed,
    resolved_chain,
    set_policy,
    without_proceed,
)
from autocop_cli.cop import core as cop_core
from autocop_cli.errors import AutocopError


class Agent:
    def __init__(self) -> None:
        self.log: list[str] = []

    def drive(self, speed, lane=0):
        return ["base", speed, lane]

    def steer_left(self):
        self.log.append("left")

    def steer_right(self):
        self.log.append("right")


def tagging(name: str) -> Trait:
    """A variation of `drive` that records its name and proceeds with the same arguments."""
    return Trait({"drive": lambda self, speed, lane=0: [name] + proceed()})


@pytest.fixture(autouse=True)
def clean_runtime():
    """Each test leaves nothing active that it activated, and the default policy."""
    before = {record.context for record in active_contexts()}
    yield
    leftovers = [r.context for r in active_contexts() if r.context not in before]
    for ctx in leftovers:
        while ctx.is_active:
            ctx.deactivate()
    set_policy(ActivationAgePolicy())
    assert not leftovers, f"test left contexts active: {leftovers}"


@pytest.fixture
def switching_often():
    """Threads switch every microsecond instead of every 5 ms, so that a race between them is
    likely to happen within a test, not once in a while."""
    before = sys.getswitchinterval()
    sys.setswitchinterval(1e-6)
    yield
    sys.setswitchinterval(before)


# --- contexts and activation ---------------------------------------------------------------


def test_context_keeps_name_and_metadata():
    ctx = Context("Context_60_0_1", state=(60, 0, 1), priority=2)
    assert ctx.name == "Context_60_0_1"
    assert ctx.metadata == {"state": (60, 0, 1), "priority": 2}
    assert not ctx.is_active
    with pytest.raises(CopError, match="non-empty string"):
        Context("")


def test_activation_counts_and_only_the_last_deactivation_withdraws():
    agent, ctx = Agent(), Context("A")
    ctx.adapt(agent, tagging("A"))
    ctx.activate()
    ctx.activate()
    ctx.deactivate()
    assert ctx.is_active
    assert agent.drive(1) == ["A", "base", 1, 0]
    ctx.deactivate()
    assert not ctx.is_active
    assert agent.drive(1) == ["base", 1, 0]


def test_reactivating_an_active_context_does_not_make_it_younger():
    agent, older, younger = Agent(), Context("older"), Context("younger")
    older.adapt(agent, tagging("older"))
    younger.adapt(agent, tagging("younger"))
    older.activate()
    younger.activate()
    older.activate()  # 1 -> 2: no effect on the order
    assert agent.drive(1)[:2] == ["younger", "older"]
    with older:  # already active: no effect on the order either
        assert agent.drive(1)[:2] == ["younger", "older"]
    older.deactivate()
    older.deactivate()
    younger.deactivate()


def test_deactivating_an_inactive_context_raises_a_clear_error():
    ctx = Context("Context_2_3_false")
    with pytest.raises(CopError, match="cannot deactivate context 'Context_2_3_false': it is not"):
        ctx.deactivate()
    with ctx:
        with pytest.raises(CopError, match="activation by a `with` block ends with the block"):
            ctx.deactivate()
        assert ctx.is_active
    assert issubclass(CopError, AutocopError)


def test_with_block_is_nestable_and_reentrant():
    agent, ctx = Agent(), Context("A")
    ctx.adapt(agent, tagging("A"))
    with ctx as entered:
        assert entered is ctx
        with ctx:
            assert agent.drive(1) == ["A", "base", 1, 0]
            assert active_contexts()[0].count == 2
        assert ctx.is_active
        assert agent.drive(1) == ["A", "base", 1, 0]
    assert not ctx.is_active
    assert agent.drive(1) == ["base", 1, 0]


def test_with_blocks_that_end_out_of_order_raise_and_the_others_still_end():
    """A block that ends out of order raises, and its activation ends with it: a `with`
    statement ends its block once, so a block left open (as it was) stayed active for good."""
    agent, outer, inner = Agent(), Context("outer"), Context("inner")
    outer.adapt(agent, tagging("outer"))
    inner.adapt(agent, tagging("inner"))
    outer.__enter__()
    inner.__enter__()
    with pytest.raises(CopError, match="ended out of order"):
        outer.__exit__(None, None, None)
    assert agent.drive(1) == ["inner", "base", 1, 0] and not outer.is_active
    inner.__exit__(None, None, None)
    with pytest.raises(CopError, match="ended out of order"):  # ended already: nothing to end
        inner.__exit__(None, None, None)
    assert not outer.is_active and not inner.is_active
    assert agent.drive(1) == ["base", 1, 0] and "drive" not in vars(agent)


def test_a_block_a_generator_opened_does_not_keep_the_enclosing_block_alive():
    """A generator started in a block that opens its own block and yields inside it: the outer
    block's end finds the generator's block current (they share the caller's context), raises,
    and the outer context stayed active for good, with no way to end it."""
    agent, outer, inner = Agent(), Context("outer"), Context("inner")
    outer.adapt(agent, tagging("outer"))
    inner.adapt(agent, tagging("inner"))

    def steps():
        with inner:
            yield agent.drive(1)
            yield agent.drive(2)

    with pytest.raises(CopError, match="`with` block of context 'outer' ended out of order"):
        with outer:
            walk = steps()
            assert next(walk) == ["inner", "outer", "base", 1, 0]
    assert not outer.is_active
    assert list(walk) == [["inner", "base", 2, 0]]
    assert not inner.is_active and active_contexts() == [] and agent.drive(3) == ["base", 3, 0]


def test_an_active_context_activated_again_keeps_its_age():
    """What `active_contexts()` says of ages (docs/library.md): activations anywhere since a
    context's own; activating it again keeps its age, and a block of it (not a second
    `activate()`) is one of those activations."""
    ctx, other = Context("ctx"), Context("other")
    ctx.activate()
    ctx.activate()
    try:
        assert [(r.age, r.count) for r in active_contexts()] == [(0, 2)]
        with ctx:
            assert [(r.age, r.count) for r in active_contexts()] == [(1, 3)]
            with other:
                assert [(r.context, r.age) for r in active_contexts()] == [(other, 0), (ctx, 2)]
    finally:
        ctx.deactivate()
        ctx.deactivate()


def test_ended_with_blocks_keep_no_context_alive_and_do_not_pile_up():
    # a block's end leaves its closed node as the thread's current extent (cheaper than
    # resetting the context variable): it must hold no context, and the next block must not
    # be chained under it
    agent, ctx = Agent(), Context("A")
    ctx.adapt(agent, tagging("A"))

    def nodes_after(blocks: int) -> int:
        for _ in range(blocks):
            with ctx:
                with ctx:
                    assert agent.drive(1) == ["A", "base", 1, 0]
        gc.collect()
        return sum(isinstance(obj, cop_core._Extent) for obj in gc.get_objects())

    assert nodes_after(1000) == nodes_after(1)
    passing = Context("passing")
    with passing:
        assert passing.is_active
    assert not passing.is_active
    collected = weakref.ref(passing)
    del passing
    gc.collect()
    assert collected() is None
    assert agent.drive(1) == ["base", 1, 0]


def test_with_block_ends_on_an_exception_which_propagates():
    agent, ctx = Agent(), Context("A")
    ctx.adapt(agent, tagging("A"))
    with pytest.raises(KeyError):
        with ctx:
            raise KeyError("boom")
    assert not ctx.is_active
    assert "drive" not in vars(agent)


# --- traits --------------------------------------------------------------------------------


def test_trait_from_a_class_body_with_inherited_methods():
    class Base(Trait):
        def option(self):
            return "base trait"

        def steer(self):
            return "steer"

    class Overtake(Base):
        def option(self):
            self.steer_left()
            self.steer_right()
            return "overtaken"

    assert set(Overtake().methods) == {"option", "steer"}
    agent, ctx = Agent(), Context("Context_60_0_1")
    ctx.adapt(agent, Overtake)  # the class itself, or Overtake()
    with ctx:
        assert agent.option() == "overtaken"
        assert agent.steer() == "steer"
    assert agent.log == ["left", "right"]


def test_trait_from_a_dict_both_spellings():
    def option(self):
        return "dict"

    for trait in (Trait.from_dict({"option": option}), Trait({"option": option})):
        assert dict(trait.methods) == {"option": option}


async def async_variation(self):
    return await proceed()


def generator_variation(self):
    yield proceed()


@pytest.mark.parametrize(
    "methods, message",
    [
        ({"speed": 3}, "must be a plain function"),
        ({"__call__": lambda self: None}, "dunder"),
        ({"methods": lambda self: None}, "reserved"),
        ({"not a name": lambda self: None}, "identifier"),
        ({"opt": staticmethod(lambda: None)}, "must be a plain function"),
        ({"opt": async_variation}, "synchronous"),
        ({"opt": generator_variation}, "synchronous"),
    ],
)
def test_trait_rejects_what_cannot_be_a_variation(methods, message):
    with pytest.raises(CopError, match=message):
        Trait(methods)


def test_trait_class_body_rejects_data_attributes():
    class WithData(Trait):
        speed = 3

    with pytest.raises(CopError, match="'speed' must be a plain function"):
        WithData()


def test_adapt_rejects_something_that_is_not_a_trait():
    with pytest.raises(CopError, match="expected a Trait"):
        Context("A").adapt(Agent(), {"drive": lambda self: None})


# --- adaptation ----------------------------------------------------------------------------


def test_variation_in_force_only_while_active_and_withdrawn_completely():
    agent, ctx = Agent(), Context("A")
    original = Agent.__dict__["drive"]

    def drive(self, speed, lane=0):
        self.last_speed = speed  # a data attribute set by the variation
        return ["A"] + proceed()

    ctx.adapt(agent, Trait({"drive": drive}))
    assert agent.drive(1) == ["base", 1, 0]
    assert "drive" not in vars(agent)
    with ctx:
        assert agent.drive(5) == ["A", "base", 5, 0]
    assert "drive" not in vars(agent)
    assert Agent.__dict__["drive"] is original
    assert agent.last_speed == 5  # data attributes are never reset
    assert agent.drive(1) == ["base", 1, 0]


def test_a_method_kept_while_active_follows_later_activations():
    """A bound method taken while a variation is in force (a callback, say) runs what a call
    would run at the time it is called, not what was in force when it was taken."""
    agent, first, second = Agent(), Context("A"), Context("B")
    original = Agent.__dict__["drive"]
    first.adapt(agent, tagging("A"))
    second.adapt(Agent, tagging("B"))
    first.activate()
    kept = agent.drive
    assert kept(1) == ["A", "base", 1, 0]
    first.deactivate()
    assert kept(2) == ["base", 2, 0]  # nothing active: the base, as a fresh call
    second.activate()
    assert kept(3) == ["B", "base", 3, 0]
    first.activate()
    assert kept(4) == ["A", "B", "base", 4, 0]
    with first:
        assert kept(5) == ["A", "B", "base", 5, 0]
    second.deactivate()
    assert kept(6) == ["A", "base", 6, 0]
    first.deactivate()
    with second:
        assert kept(7) == ["B", "base", 7, 0]
    assert kept(8) == ["base", 8, 0]
    assert "drive" not in vars(agent) and Agent.__dict__["drive"] is original


def test_an_instance_attribute_under_the_variation_is_restored():
    agent, ctx = Agent(), Context("A")
    own = lambda speed, lane=0: ["own", speed]  # noqa: E731
    agent.drive = own
    ctx.adapt(agent, tagging("A"))
    with ctx:
        assert agent.drive(2) == ["A", "own", 2]
    assert vars(agent)["drive"] is own



def test_adapting_and_activating_keep_the_objects_own_dict_and_its_contents():
    # The runtime gives the dict a table of its own (a key that is not a string, stored and
    # removed at once): the object keeps the same dict, the same attributes in the same order.
    agent, ctx = Agent(), Context("A")
    agent.mood = "calm"
    own, before = vars(agent), list(vars(agent).items())
    ctx.adapt(agent, tagging("A"))
    assert vars(agent) is own and list(own.items()) == before
    with ctx:
        assert agent.drive(2) == ["A", "base", 2, 0]
        assert list(own)[:-1] == ["log", "mood"] and "drive" in own
    ctx.activate()
    ctx.deactivate()
    assert vars(agent) is own and list(own.items()) == before
    assert Agent().drive(3) == ["base", 3, 0]  # (another instance: the class is untouched)

def test_a_trait_can_add_a_method_and_proceed_past_it_raises():
    agent, ctx = Agent(), Context("Context_60_0_1")

    def option(self):
        self.steer_left()
        return proceed()

    ctx.adapt(agent, Trait({"option": option}))
    assert not hasattr(agent, "option")
    with ctx:
        with pytest.raises(CopError, match="no base method"):
            agent.option()
        assert agent.log == ["left"]
        assert resolved_chain(agent, "option") == [ChainLink(ctx, option)]
    assert not hasattr(agent, "option")


def test_adapting_the_same_method_twice_in_one_context_raises_and_changes_nothing():
    agent, ctx = Agent(), Context("A")
    ctx.adapt(agent, tagging("A"))
    second = Trait({"option": lambda self: "option", "drive": lambda self, speed: "second"})
    with pytest.raises(CopError, match=r"context 'A' already adapts <Agent object>\.drive"):
        ctx.adapt(agent, second)
    with ctx:
        assert not hasattr(agent, "option")  # all or nothing
        assert agent.drive(1) == ["A", "base", 1, 0]
    # Another context may adapt the same method.
    Context("B").adapt(agent, second)


def test_adapt_and_unadapt_while_active_take_effect_at_once():
    agent, ctx = Agent(), Context("A")
    trait = tagging("A")
    with ctx:
        ctx.adapt(agent, trait)
        assert agent.drive(1) == ["A", "base", 1, 0]
        ctx.unadapt(agent, trait)
        assert agent.drive(1) == ["base", 1, 0]
        assert "drive" not in vars(agent)
        ctx.adapt(agent, trait)  # re-adapting after unadapt is allowed (hot reload)
        assert agent.drive(1) == ["A", "base", 1, 0]
    with pytest.raises(CopError, match="no adaptation of <Agent object>"):
        Context("B").unadapt(agent, trait)


def test_adapts_tells_whether_an_adaptation_is_in_force_and_changes_nothing():
    """What the loader checks a module's install() by: the context adapts the object itself
    with every method of the trait, each by the trait's own function."""
    agent, ctx = Agent(), Context("A")
    both = Trait({"drive": lambda self, speed, lane=0: ["both"] + proceed(), "option": lambda self: "option"})
    assert not ctx.adapts(agent, both)
    ctx.adapt(agent, both)
    memo = cop_core._slots[(id(agent), "drive")].memo
    assert ctx.adapts(agent, both)
    assert cop_core._slots[(id(agent), "drive")].memo is memo  # (no chain forgotten: nothing changed)
    assert ctx.adapts(agent, Trait({"drive": both.methods["drive"]}))  # a part of it, by the same function
    assert not ctx.adapts(agent, tagging("A"))  # another function for the same method
    assert not Context("B").adapts(agent, both)  # another context
    assert not ctx.adapts(Agent(), both) and not ctx.adapts(Agent, both)  # another object, the class
    assert not ctx.adapts(agent, Trait({}))  # a trait of no method adapts nothing
    with ctx:
        assert agent.drive(1) == ["both", "base", 1, 0] and agent.option() == "option"
    ctx.unadapt(agent, both)
    assert not ctx.adapts(agent, both)
    on_class = Context("C")
    on_class.adapt(Agent, both)
    assert on_class.adapts(Agent, both) and not on_class.adapts(agent, both)  # the class's, not the object's
    on_class.unadapt(Agent, both)
    with pytest.raises(CopError, match="expected a Trait"):
        ctx.adapts(agent, object())


def test_adapting_a_class_affects_all_its_instances_and_subclasses():
    class Car(Agent):
        pass

    class Truck(Car):
        pass

    before, ctx = Car(), Context("A")
    ctx.adapt(Car, tagging("A"))
    with ctx:
        after = Car()
        assert before.drive(1) == ["A", "base", 1, 0]
        assert after.drive(1) == ["A", "base", 1, 0]
        assert Truck().drive(1) == ["A", "base", 1, 0]
        assert Agent().drive(1) == ["base", 1, 0]
    assert "drive" not in Car.__dict__
    assert before.drive(1) == ["base", 1, 0]


def test_instance_variations_run_before_class_variations():
    class Car(Agent):
        pass

    car, on_class, on_instance = Car(), Context("class"), Context("instance")
    on_instance.adapt(car, tagging("instance"))
    on_class.adapt(Car, tagging("class"))
    on_instance.activate()
    on_class.activate()  # younger, but a class variation
    assert car.drive(1) == ["instance", "class", "base", 1, 0]
    assert Car().drive(1) == ["class", "base", 1, 0]
    chain = resolved_chain(car, "drive")
    assert [link.context for link in chain] == [on_instance, on_class, None]
    assert chain[-1].function is Agent.__dict__["drive"]
    on_class.deactivate()
    on_instance.deactivate()


@pytest.mark.parametrize(
    "target, trait, message",
    [
        (dict, tagging("x"), "built-in class dict"),
        (3, tagging("x"), "has no __dict__"),
    ],
)
def test_adapt_rejects_targets_it_cannot_change(target, trait, message):
    with pytest.raises(CopError, match=message):
        Context("A").adapt(target, trait)


def test_adapt_rejects_static_methods_properties_and_slots():
    class Odd:
        __slots__ = ()

        @staticmethod
        def tool():
            return 1

        @property
        def speed(self):
            return 1

    ctx = Context("A")
    with pytest.raises(CopError, match="Odd.tool: it is a staticmethod"):
        ctx.adapt(Odd, Trait({"tool": lambda self: 2}))
    with pytest.raises(CopError, match="no __dict__"):
        ctx.adapt(Odd(), Trait({"tool": lambda self: 2}))

    class WithProperty:
        @property
        def speed(self):
            return 1

    with pytest.raises(CopError, match="defines it as a property"):
        ctx.adapt(WithProperty(), Trait({"speed": lambda self: 2}))


def test_an_instance_variation_may_shadow_a_static_or_class_method_of_its_class():
    class Tools:
        @staticmethod
        def tool():
            return "static"

        @classmethod
        def kind(cls):
            return cls.__name__

    tools = Tools()
    ctx = Context("A")
    ctx.adapt(tools, Trait({"tool": lambda self: ("adapted", proceed()), "kind": lambda self: ("adapted", proceed())}))
    with ctx:
        assert (tools.tool(), tools.kind()) == (("adapted", "static"), ("adapted", "Tools"))
    assert (tools.tool(), tools.kind(), Tools.tool()) == ("static", "Tools", "static")
    assert "tool" not in vars(tools)


# --- composition and proceed ---------------------------------------------------------------


def test_most_recently_activated_runs_first_and_proceed_ends_at_the_base():
    agent = Agent()
    contexts = [Context(name) for name in "ABC"]
    for ctx in contexts:
        ctx.adapt(agent, tagging(ctx.name))
    with contexts[0], contexts[2], contexts[1]:
        assert agent.drive(1) == ["B", "C", "A", "base", 1, 0]


def test_proceed_passes_new_arguments_or_reuses_the_current_ones():
    agent, outer, inner = Agent(), Context("outer"), Context("inner")
    inner.adapt(agent, Trait({"drive": lambda self, speed, lane=0: proceed()}))
    outer.adapt(agent, Trait({"drive": lambda self, speed, lane=0: proceed(speed * 10, lane=3)}))
    with inner, outer:
        # outer changes the arguments; inner's proceed() passes on what inner received.
        assert agent.drive(2) == ["base", 20, 3]
        assert agent.drive(speed=2, lane=1) == ["base", 20, 3]
    with inner:
        assert agent.drive(2, lane=5) == ["base", 2, 5]


def test_proceed_outside_a_variation_or_from_the_base_raises():
    with pytest.raises(CopError, match="outside a behavioral variation"):
        proceed()

    class Sneaky:
        def act(self):
            return proceed()

    sneaky, ctx = Sneaky(), Context("A")
    ctx.adapt(sneaky, Trait({"act": lambda self: ["A", proceed()]}))
    with ctx:
        with pytest.raises(CopError, match=r"from the base method of <Sneaky object>\.act"):
            sneaky.act()


def test_exceptions_propagate_and_leave_the_chain_as_before():
    agent, outer, inner = Agent(), Context("outer"), Context("inner")

    def failing(self, speed, lane=0):
        if speed < 0:
            raise ValueError("negative speed")
        return ["inner"] + proceed()

    def recovering(self, speed, lane=0):
        try:
            return ["outer"] + proceed()
        except ValueError:
            return ["outer recovered"] + proceed(abs(speed))

    inner.adapt(agent, Trait({"drive": failing}))
    outer.adapt(agent, Trait({"drive": recovering}))
    with inner:
        with pytest.raises(ValueError, match="negative speed"):
            agent.drive(-1)
        assert agent.drive(1) == ["inner", "base", 1, 0]
        with outer:
            assert agent.drive(-4) == ["outer recovered", "inner", "base", 4, 0]
            assert agent.drive(4) == ["outer", "inner", "base", 4, 0]
    with pytest.raises(CopError, match="outside a behavioral variation"):
        proceed()  # no frame was left behind
    assert agent.drive(1) == ["base", 1, 0]
    assert "drive" not in vars(agent)


def test_a_method_with_plain_parameters_keeps_its_signature_through_the_chain():
    class Car:
        def steer(self, angle):
            return ["base", angle]

    car, first, second = Car(), Context("first"), Context("second")
    first.adapt(car, Trait({"steer": lambda self, angle: ["first"] + proceed()}))
    with first:
        assert car.steer(3) == ["first", "base", 3]
        assert car.steer(angle=4) == ["first", "base", 4]
        with pytest.raises(TypeError, match="unexpected keyword argument 'speed'"):
            car.steer(speed=4)
        # A variation with another signature, adapted while the method is in force.
        doubling = Trait({"steer": lambda self, angle, gain=2: ["second"] + proceed(angle * gain)})
        second.adapt(car, doubling)
        with second:
            assert car.steer(angle=5) == ["second", "first", "base", 10]
        assert car.steer(angle=6) == ["first", "base", 6]
    assert "steer" not in vars(car)


def test_proceed_with_keywords_through_a_method_of_plain_parameters_and_back():
    # The dispatcher of `steer(self, angle)` passes no keyword dict; a variation that proceeds
    # with keywords hands them down the chain, and its next proceed() has its own arguments back.
    class Car:
        def steer(self, angle):
            return ["base", angle]

    car, outer, inner = Car(), Context("outer"), Context("inner")
    inner.adapt(car, Trait({"steer": lambda self, angle: ["inner", angle] + proceed()}))
    outer.adapt(car, Trait({"steer": lambda self, angle: proceed(angle=angle + 1) + proceed()}))
    with inner, outer:
        assert car.steer(1) == ["inner", 2, "base", 2, "inner", 1, "base", 1]
        assert car.steer(angle=5) == ["inner", 6, "base", 6, "inner", 5, "base", 5]


def test_proceed_of_a_method_without_arguments_through_stacked_variations():
    agent, contexts = Agent(), [Context(name) for name in "AB"]
    for ctx in contexts:
        ctx.adapt(agent, Trait({"steer_left": lambda self, tag=ctx.name: [tag] + proceed()}))
    agent.steer_left = lambda: ["own"]  # (the base: the object's own attribute)
    with contexts[0]:
        contexts[1].activate()
        assert agent.steer_left() == ["B", "A", "own"]
        contexts[1].deactivate()
    assert agent.steer_left() == ["own"]


def _proceeding_helper(self):
    """A function a variation calls that proceeds on its behalf."""
    return ["helper"] + proceed()


def test_a_variation_marked_without_proceed_runs_without_a_frame_for_it():
    # Unmarked, a variation may proceed through a function it calls: its call pushed a frame.
    agent, ctx = Agent(), Context("A")
    ctx.adapt(agent, Trait({"drive": lambda self, speed, lane=0: _proceeding_helper(self)}))
    with ctx:
        assert agent.drive(1) == ["helper", "base", 1, 0]
    # Marked, it is called without one: the same helper finds none (its promise broken).
    marked, other = Agent(), Context("B")
    other.adapt(marked, Trait({"drive": without_proceed(lambda self, speed, lane=0: _proceeding_helper(self))}))
    with other, pytest.raises(CopError, match=r"outside a behavioral variation: .*<lambda> is marked without_proceed"):
        marked.drive(1)
    # A marked variation that keeps its promise returns what it returns, through either
    # dispatcher (the method's own parameters, or any), by activate() or `with`, and its
    # exception leaves no frame behind.

    class Car:
        def steer(self, angle):
            return ["base", angle]

        def honk(self, *times, loud=False):
            return ["base honk", times, loud]

    car, quiet = Car(), Context("quiet")

    @without_proceed
    def steer(self, angle):
        if angle < 0:
            raise ValueError("negative angle")
        return ["marked", angle]

    quiet.adapt(car, Trait({"steer": steer, "honk": without_proceed(lambda self, *times, loud=False: ["no honk", times, loud])}))
    quiet.activate()
    assert car.steer(3) == ["marked", 3] and car.steer(angle=4) == ["marked", 4]
    assert car.honk(1, 2, loud=True) == ["no honk", (1, 2), True]
    with pytest.raises(ValueError, match="negative angle"):
        car.steer(-1)
    quiet.deactivate()
    with quiet:
        assert car.steer(5) == ["marked", 5]
    assert car.steer(6) == ["base", 6]
    with pytest.raises(CopError, match="outside a behavioral variation"):
        proceed()  # no frame was left behind


def test_a_marked_variation_ends_the_chain_where_it_runs_and_is_reached_by_proceed():
    agent, first, second = Agent(), Context("first"), Context("second")
    first.adapt(agent, Trait({"drive": without_proceed(lambda self, speed, lane=0: ["marked", speed])}))
    second.adapt(agent, tagging("second"))
    with first:
        with second:  # the youngest runs first and proceeds to the marked one, which ends it
            assert agent.drive(2) == ["second", "marked", 2]
        assert agent.drive(3) == ["marked", 3]


def test_only_a_function_that_never_names_proceed_can_be_marked():
    go_on = proceed

    def with_default(self, step=proceed):
        return step()

    def nested(self):
        return [proceed() for _ in range(1)]  # (a comprehension: code of its own on 3.11)

    aliased = lambda self: go_on()  # noqa: E731 (a closure holding proceed)
    global_alias = FunctionType((lambda self: go()).__code__, {"go": proceed})  # noqa: F821
    for function in (lambda self: proceed(), nested, with_default, aliased, global_alias,
                     lambda self: cop_core.proceed()):
        with pytest.raises(CopError, match="calls proceed"):
            without_proceed(function)
    with pytest.raises(CopError, match="expected a plain function"):
        without_proceed(len)
    assert without_proceed(_unrelated := lambda self: "ok") is _unrelated


def test_proceed_in_many_threads_passes_each_its_own_arguments(switching_often):
    class Car:
        def steer(self, angle):
            return angle

    car, outer, inner = Car(), Context("outer"), Context("inner")
    inner.adapt(car, Trait({"steer": lambda self, angle: proceed() * 10}))
    outer.adapt(car, Trait({"steer": lambda self, angle: proceed(angle=angle + 1) + proceed()}))
    wrong: list[tuple[int, int]] = []

    def steer_many(first: int) -> None:
        with inner, outer:
            for angle in range(first, first + 300):
                result = car.steer(angle)
                if result != (angle + 1) * 10 + angle * 10:
                    wrong.append((angle, result))

    threads = [threading.Thread(target=steer_many, args=(1000 * i,)) for i in range(4)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(30)
    assert not wrong
    assert "steer" not in vars(car)


def proceed_only(self):
    return proceed()


def test_a_base_replaced_while_nothing_is_active_is_the_base_next_time():
    class Car:
        def drive(self, speed):
            return ["old", speed]

    car, ctx = Car(), Context("A")
    ctx.adapt(car, Trait({"drive": lambda self, speed: ["A"] + proceed(), "option": proceed_only}))
    with ctx:
        assert car.drive(1) == ["A", "old", 1]
        with pytest.raises(CopError, match="no base method"):
            car.option()
    Car.drive = lambda self, speed: ["new", speed]
    Car.option = lambda self: "defined since"
    with ctx:
        assert car.drive(1) == ["A", "new", 1]
        assert car.option() == "defined since"


def test_a_context_alone_on_a_method_sees_its_base_change_between_activations():
    """The short path of activate() (one context on one method of one object) checks the base
    as the locked path does: a class method replaced, or an instance attribute set, while the
    context is inactive is what `proceed()` reaches at its next activation."""

    class Car:
        def drive(self, speed):
            return ["old", speed]

    car, ctx = Car(), Context("A")
    ctx.adapt(car, Trait({"drive": lambda self, speed: ["A"] + proceed()}))
    for expected in (["A", "old", 1], ["A", "old", 1]):
        ctx.activate()
        assert car.drive(1) == expected
        ctx.deactivate()
    Car.drive = lambda self, speed: ["new", speed]
    ctx.activate()
    assert car.drive(1) == ["A", "new", 1]
    ctx.deactivate()
    own = lambda speed: ["own", speed]  # noqa: E731
    car.drive = own
    ctx.activate()
    assert car.drive(1) == ["A", "own", 1]
    ctx.deactivate()
    assert vars(car)["drive"] is own
    del car.drive
    ctx.activate()
    assert car.drive(1) == ["A", "new", 1]
    ctx.deactivate()
    assert "drive" not in vars(car) and car.drive(2) == ["new", 2]


def test_a_context_alone_on_a_method_is_withdrawn_even_if_the_program_replaced_it():
    agent, ctx = Agent(), Context("A")
    ctx.adapt(agent, tagging("A"))
    ctx.activate()
    mine = lambda speed, lane=0: ["mine", speed]  # noqa: E731
    agent.drive = mine  # replaces the dispatcher while the context is active: theirs stays
    assert agent.drive(1) == ["mine", 1]
    ctx.deactivate()
    assert vars(agent)["drive"] is mine
    del agent.drive
    with ctx:
        assert agent.drive(1) == ["A", "base", 1, 0]
    assert "drive" not in vars(agent)


# --- policies ------------------------------------------------------------------------------


def test_priority_policy_orders_by_priority_then_age():
    agent = Agent()
    low, high = Context("low", priority=1), Context("high", priority=5)
    also_high = Context("h2", priority=5)
    for ctx in (low, high, also_high):
        ctx.adapt(agent, tagging(ctx.name))
    previous = set_policy(PriorityPolicy())
    assert isinstance(previous, ActivationAgePolicy)
    with high, also_high, low:
        assert agent.drive(1)[:3] == ["h2", "high", "low"]
    with Context("bad", priority="high") as bad:
        bad.adapt(agent, tagging("bad"))
        with pytest.raises(CopError, match="'priority' must be a number"):
            agent.drive(1)


def test_strict_policy_raises_on_a_conflict_only():
    agent, first, second = Agent(), Context("first"), Context("second")
    first.adapt(agent, tagging("first"))
    second.adapt(agent, Trait({"option": lambda self: "second"}))
    set_policy(StrictPolicy())
    with first, second:  # different methods: no conflict
        assert agent.drive(1) == ["first", "base", 1, 0]
    second.adapt(agent, tagging("second"))
    with first:
        assert agent.drive(1) == ["first", "base", 1, 0]
        with second:
            with pytest.raises(CopError, match="conflict on <Agent object>.drive"):
                agent.drive(1)
            with pytest.raises(CopError, match="conflict"):
                resolved_chain(agent, "drive")
        assert agent.drive(1) == ["first", "base", 1, 0]


def test_a_policy_must_order_exactly_the_candidates():
    class Dropping:
        def order(self, method, candidates):
            return candidates[:1]

    agent, a, b = Agent(), Context("a"), Context("b")
    a.adapt(agent, tagging("a"))
    b.adapt(agent, tagging("b"))
    with pytest.raises(CopError, match="needs an order"):
        set_policy(object())
    set_policy(Dropping())
    with a, b:
        with pytest.raises(CopError, match="did not return a permutation"):
            agent.drive(1)


def test_a_policy_orders_each_set_of_active_contexts_once():
    class Counting(ActivationAgePolicy):
        def __init__(self):
            self.asked: list[list[str]] = []

        def order(self, method, candidates):
            self.asked.append([record.context.name for record in candidates])
            return super().order(method, candidates)

    agent, a, b, unrelated = Agent(), Context("a"), Context("b"), Context("unrelated")
    a.adapt(agent, tagging("a"))
    b.adapt(agent, tagging("b"))
    unrelated.adapt(agent, Trait({"option": lambda self: "other"}))
    policy = Counting()
    set_policy(policy)
    for _ in range(3):
        with a:
            assert agent.drive(1) == ["a", "base", 1, 0]
            with unrelated:  # another method's context: drive's chain stays
                assert agent.drive(1) == ["a", "base", 1, 0]
            with b:
                assert agent.drive(1) == ["b", "a", "base", 1, 0]
    assert sorted(map(sorted, policy.asked)) == [["a"], ["a", "b"]]


# --- introspection -------------------------------------------------------------------------


def test_active_contexts_reports_age_and_count_youngest_first():
    a, b, c = Context("a"), Context("b"), Context("c")
    a.activate()
    a.activate()
    b.activate()
    with c:
        records = active_contexts()
        assert [r.context for r in records] == [c, b, a]
        assert [r.count for r in records] == [1, 1, 2]
        assert [r.age for r in records] == sorted(r.age for r in records)
        assert records[0].age == 0
        assert isinstance(records[0], ActiveContext)
    assert [r.context for r in active_contexts()] == [b, a]
    for ctx in (a, a, b):
        ctx.deactivate()


def test_resolved_chain_lists_what_would_run():
    agent, a, b = Agent(), Context("a"), Context("b")
    first, second = tagging("a"), tagging("b")
    a.adapt(agent, first)
    b.adapt(Agent, second)
    base = Agent.__dict__["drive"]
    assert resolved_chain(agent, "drive") == [ChainLink(None, base)]
    with b, a:
        assert resolved_chain(agent, "drive") == [
            ChainLink(a, first.methods["drive"]),
            ChainLink(b, second.methods["drive"]),
            ChainLink(None, base),
        ]
        assert resolved_chain(Agent, "drive") == [
            ChainLink(b, second.methods["drive"]),
            ChainLink(None, base),
        ]
    assert resolved_chain(agent, "fly") == []


# --- isolation per thread and per asyncio task ---------------------------------------------


def test_with_block_is_seen_only_by_its_thread_global_activation_by_all():
    agent, scoped, shared = Agent(), Context("scoped"), Context("shared")
    scoped.adapt(agent, tagging("scoped"))
    shared.adapt(agent, tagging("shared"))
    inside, checked = threading.Event(), threading.Event()
    seen: dict[str, list] = {}

    def worker():
        with scoped:
            inside.set()
            checked.wait(5)
            seen["worker"] = agent.drive(1)

    thread = threading.Thread(target=worker)
    thread.start()
    inside.wait(5)
    seen["main"] = agent.drive(1)
    shared.activate()
    seen["main shared"] = agent.drive(1)
    checked.set()
    thread.join(5)
    shared.deactivate()
    assert seen["main"] == ["base", 1, 0]
    assert seen["main shared"] == ["shared", "base", 1, 0]
    assert seen["worker"] == ["shared", "scoped", "base", 1, 0]
    assert "drive" not in vars(agent)


def test_threads_in_the_middle_of_a_chain_do_not_disturb_each_other():
    agent, ctx = Agent(), Context("A")
    in_variation, release = threading.Event(), threading.Event()

    def slow(self, speed, lane=0):
        if speed == 1:
            in_variation.set()
            release.wait(5)
        return ["A"] + proceed()

    ctx.adapt(agent, Trait({"drive": slow}))
    ctx.activate()
    results = {}
    thread = threading.Thread(target=lambda: results.setdefault("slow", agent.drive(1)))
    thread.start()
    in_variation.wait(5)
    results["fast"] = [agent.drive(2) for _ in range(3)]
    release.set()
    thread.join(5)
    ctx.deactivate()
    assert results["slow"] == ["A", "base", 1, 0]
    assert results["fast"] == [["A", "base", 2, 0]] * 3


def test_a_call_through_a_dispatcher_looked_up_in_an_earlier_block_does_not_hide_the_next_block():
    # what another thread does between a lookup of `agent.drive` and the call: the block ends
    # (the dispatcher leaves the instance) and the call then finds no block; the next block's
    # calls must still run its variation
    agent, ctx = Agent(), Context("A")
    ctx.adapt(agent, tagging("A"))
    with ctx:
        looked_up = agent.drive
    assert looked_up(1) == ["base", 1, 0]
    with ctx:
        assert agent.drive(1) == ["A", "base", 1, 0]
    assert agent.drive(1) == ["base", 1, 0] and "drive" not in vars(agent)


def test_concurrent_with_blocks_in_many_threads_leave_nothing_behind(switching_often):
    agent, contexts = Agent(), [Context("A"), Context("B")]
    for ctx in contexts:
        ctx.adapt(agent, tagging(ctx.name))
    wrong: list[object] = []

    def worker(index: int) -> None:
        mine = contexts[index % 2]
        for _ in range(300):
            with mine:
                result = agent.drive(index)
                if result != [mine.name, "base", index, 0]:
                    wrong.append(result)
            result = agent.drive(index)
            if result != ["base", index, 0]:
                wrong.append(result)

    threads = [threading.Thread(target=worker, args=(i,)) for i in range(4)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(30)
    assert wrong == []
    assert "drive" not in vars(agent)


def test_concurrent_activations_of_contexts_adapting_one_method_stay_consistent(switching_often):
    """Threads activate their own context on the same method, globally or in `with` blocks, so
    the method goes from no active context to one, several and back, from every thread at once:
    each thread's calls see its context exactly while it is active."""
    agent = Agent()
    contexts = [Context(f"C{i}") for i in range(4)]
    for ctx in contexts:
        ctx.adapt(agent, tagging(ctx.name))
    wrong: list[object] = []

    def check(result: list, index: int, mine: Context, active: bool) -> None:
        if result[-3:] != ["base", index, 0] or (mine.name in result) != active:
            wrong.append((mine.name, active, result))

    def worker(index: int) -> None:
        mine = contexts[index]
        for _ in range(300):
            if index % 2:
                with mine:
                    check(agent.drive(index), index, mine, True)
            else:
                mine.activate()
                check(agent.drive(index), index, mine, True)
                mine.deactivate()
            check(agent.drive(index), index, mine, False)

    threads = [threading.Thread(target=worker, args=(i,)) for i in range(len(contexts))]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(60)
    assert wrong == []
    assert "drive" not in vars(agent)
    assert agent.drive(1) == ["base", 1, 0]


def test_threads_activating_one_context_globally_count_together(switching_often):
    """Global activations of one context from several threads at once add up: a thread's calls
    see the variation while its own activation holds, and the last deactivation anywhere
    withdraws it (the first and last go the short path, the others take the lock)."""
    agent, ctx = Agent(), Context("A")
    ctx.adapt(agent, tagging("A"))
    wrong: list[object] = []

    def worker(index: int) -> None:
        for _ in range(3000):
            ctx.activate()
            result = agent.drive(index)
            if result != ["A", "base", index, 0]:
                wrong.append(result)
            ctx.deactivate()

    threads = [threading.Thread(target=worker, args=(i,)) for i in range(4)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(60)
    assert wrong == []
    assert not ctx.is_active and active_contexts() == []
    assert "drive" not in vars(agent) and agent.drive(1) == ["base", 1, 0]


def test_short_activations_and_locked_changes_in_other_threads_stay_consistent(switching_often):
    """Threads running the control loop's step (a context alone on its method: the short path)
    while another thread opens `with` blocks on the same method, changes the policy and hot
    reloads another method's trait: every call sees exactly what is active for it, nothing
    waits for ever, and nothing is left installed."""
    agents = [Agent() for _ in range(3)]
    steps = [Context(f"step{i}") for i in range(3)]
    for agent, ctx in zip(agents, steps):
        ctx.adapt(agent, tagging(ctx.name))
    scoped, reloaded = Context("scoped"), Context("reloaded")
    scoped.adapt(agents[0], tagging("scoped"))
    wrong: list[object] = []
    done = threading.Event()

    def loop(index: int) -> None:
        agent, ctx = agents[index], steps[index]
        for _ in range(400):
            ctx.activate()
            result = agent.drive(index)
            ctx.deactivate()
            if result != [ctx.name, "base", index, 0]:
                wrong.append(result)
            if agent.drive(index) != ["base", index, 0]:
                wrong.append(("after", index))

    def changer() -> None:
        trait = Trait({"steer_left": lambda self: proceed()})
        while not done.is_set():
            with scoped:  # (step0 may be active too, globally: before or after it)
                result = agents[0].drive(9)
                if "scoped" not in result or result[-3:] != ["base", 9, 0]:
                    wrong.append(("scoped", result))
            set_policy(PriorityPolicy())
            reloaded.adapt(agents[1], trait)
            reloaded.unadapt(agents[1], trait)
            set_policy(ActivationAgePolicy())

    other = threading.Thread(target=changer)
    other.start()
    threads = [threading.Thread(target=loop, args=(i,)) for i in range(3)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(60)
    done.set()
    other.join(60)
    assert not other.is_alive() and not any(thread.is_alive() for thread in threads)
    assert wrong == []
    for agent in agents:
        assert "drive" not in vars(agent) and "steer_left" not in vars(agent)


def test_a_policy_that_activates_a_context_while_ordering_does_not_wait_for_itself():
    """A policy runs while the runtime is held (the chain is being built); if it activates a
    context (alone on its method: the short path), that activation takes the locked path the
    thread already holds, instead of waiting for itself."""
    agent, helper_agent = Agent(), Agent()
    ctx, helper = Context("A"), Context("helper")
    ctx.adapt(agent, tagging("A"))
    helper.adapt(helper_agent, Trait({"steer_left": lambda self: "helper"}))
    seen: list[object] = []

    class Curious(ActivationAgePolicy):
        def order(self, method, candidates):
            if method.endswith(".drive"):
                helper.activate()
                seen.append(helper_agent.steer_left())
                helper.deactivate()
            return super().order(method, candidates)

    set_policy(Curious())
    finished: list[object] = []

    def run() -> None:
        ctx.activate()
        finished.append(agent.drive(1))
        ctx.deactivate()

    thread = threading.Thread(target=run, daemon=True)
    thread.start()
    thread.join(10)
    assert not thread.is_alive(), "the activation inside the policy waited for itself"
    assert finished == [["A", "base", 1, 0]]
    assert seen == ["helper"]
    assert "drive" not in vars(agent) and "steer_left" not in vars(helper_agent)


SIGNAL_PROGRAM = """
import signal, sys
from autocop_cli.cop import Context, Trait

class Agent:
    def drive(self, speed):
        return speed

agent, other = Agent(), Agent()
ctx, handler_ctx = Context("A"), Context("handler")
ctx.adapt(agent, Trait({"option": lambda self: self.drive(1)}))
handler_ctx.adapt(other, Trait({"option": lambda self: self.drive(2)}))
handled = []
alarms = [False]  # True while the run goes on: each handler arms the next alarm

def on_alarm(signum, frame):  # a signal handler that activates a context of its own
    handler_ctx.activate()
    handled.append(other.option())
    handler_ctx.deactivate()
    if alarms[0]:
        # one alarm at a time, the next once this handler is done: a handler that changes contexts
        # must not run inside itself (it would find its own change half made), and on a loaded
        # machine a periodic timer's alarms pile up faster than its handlers end
        signal.setitimer(signal.ITIMER_REAL, 1e-4)

def round_of_both():
    ctx.activate()
    assert agent.option() == 1
    ctx.deactivate()
    with ctx:
        assert agent.option() == 1

# The first activations build the chains and the dispatchers on the slow paths, which a
# handler may not enter (docs/cop.md); from then on every round takes the short paths.
round_of_both()
on_alarm(None, None)
handled.clear()
alarms[0] = True
signal.signal(signal.SIGALRM, on_alarm)
signal.setitimer(signal.ITIMER_REAL, 1e-4)
for _ in range(30_000):
    round_of_both()
alarms[0] = False
signal.setitimer(signal.ITIMER_REAL, 0)
assert handled and set(handled) == {2}, handled
print("ok", len(handled) > 0)
"""


@pytest.mark.skipif(not hasattr(signal, "setitimer"), reason="POSIX only: needs signal.setitimer (absent on Windows)")
def test_a_signal_handler_that_activates_a_context_never_waits_for_the_interrupted_one():
    """The interpreter runs a signal handler between two bytecodes of the main thread, maybe in
    the middle of an activation. The short paths call nothing while they hold the runtime's
    token, so a handler never runs inside one: if it activates a context itself, nothing waits
    for a token its own thread holds. (In a child process: a hang fails the test.)"""
    done = subprocess.run(
        [sys.executable, "-c", SIGNAL_PROGRAM], capture_output=True, text=True, timeout=120
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == ["ok", "True"]


def test_with_block_is_isolated_per_asyncio_task():
    agent, ctx = Agent(), Context("A")
    ctx.adapt(agent, tagging("A"))

    async def scoped(entered: asyncio.Event, done: asyncio.Event):
        with ctx:
            entered.set()
            await done.wait()
            return agent.drive(1)

    async def other(entered: asyncio.Event, done: asyncio.Event):
        await entered.wait()
        result = agent.drive(1)
        done.set()
        return result

    async def main():
        entered, done = asyncio.Event(), asyncio.Event()
        return await asyncio.gather(scoped(entered, done), other(entered, done))

    inside, outside = asyncio.run(main())
    assert inside == ["A", "base", 1, 0]
    assert outside == ["base", 1, 0]


def test_a_task_started_in_a_with_block_sees_neither_later_blocks_nor_ended_ones():
    agent, ctx = Agent(), Context("A")
    ctx.adapt(agent, tagging("A"))

    async def child(first_closed: asyncio.Event, second_open: asyncio.Event, seen: list):
        await first_closed.wait()
        await second_open.wait()
        seen.append(agent.drive(1))  # the parent is in a second block, begun after this task
        with ctx:
            seen.append(agent.drive(2))
            await asyncio.sleep(0)  # the parent calls in the middle of this task's block
        seen.append(agent.drive(3))

    async def main():
        first_closed, second_open, seen = asyncio.Event(), asyncio.Event(), []
        with ctx:
            task = asyncio.create_task(child(first_closed, second_open, seen))
            await asyncio.sleep(0)
        first_closed.set()
        parent = [agent.drive(0)]
        with ctx:
            second_open.set()
            await asyncio.sleep(0)
            await asyncio.sleep(0)
            parent.append(agent.drive(4))
        parent.append(agent.drive(5))
        await task
        return seen, parent

    seen, parent = asyncio.run(main())
    assert seen == [["base", 1, 0], ["A", "base", 2, 0], ["base", 3, 0]]
    assert parent == [["base", 0, 0], ["A", "base", 4, 0], ["base", 5, 0]]
    assert "drive" not in vars(agent)


def test_a_task_started_in_a_with_block_sees_it_only_while_the_block_is_open():
    agent, ctx = Agent(), Context("A")
    ctx.adapt(agent, tagging("A"))

    async def child(block_closed: asyncio.Event):
        during = agent.drive(1)
        await block_closed.wait()
        return during, agent.drive(1), ctx.is_active

    async def main():
        block_closed = asyncio.Event()
        with ctx:
            task = asyncio.create_task(child(block_closed))
            await asyncio.sleep(0)
        block_closed.set()
        return await task

    during, after, still_active = asyncio.run(main())
    assert during == ["A", "base", 1, 0]
    assert after == ["base", 1, 0]
    assert not still_active
    assert "drive" not in vars(agent)


# A free-threaded CPython (python3.13t) says so by `sys._is_gil_enabled()`; this machine's
# builds all have the GIL, so the child process says it for them, before the runtime's import.
WITHOUT_GIL_PROGRAM = r"""
import sys, threading
sys._is_gil_enabled = lambda: False
sys.setswitchinterval(1e-6)
from autocop_cli.cop import Context, Trait, proceed
from autocop_cli.cop import core

acquired = [0]
acquire = core._acquire
def counting_acquire(*args):
    acquired[0] += 1
    return acquire(*args)
core._acquire = counting_acquire

class Agent:
    def option(self):
        return ["base"]

wrong = []
def loop(index):
    agent, ctx = Agent(), Context(f"step{index}")
    ctx.adapt(agent, Trait({"option": lambda self: [ctx.name] + proceed()}))
    for _ in range(500):
        ctx.activate()
        result = agent.option()
        ctx.deactivate()
        with ctx:
            in_block = agent.option()
        if result != in_block or result != [ctx.name, "base"] or agent.option() != ["base"]:
            wrong.append(result)
    if "option" in vars(agent):
        wrong.append("left installed")

before = acquired[0]
threads = [threading.Thread(target=loop, args=(i,)) for i in range(4)]
for thread in threads:
    thread.start()
for thread in threads:
    thread.join(60)
assert not any(thread.is_alive() for thread in threads)
assert wrong == [], wrong[:3]
assert not hasattr(core._token, "free")  # never free: no short path ever ran
print(core._SHORT_PATHS, acquired[0] - before >= 4 * 500 * 4)
"""


def test_without_the_gil_every_change_takes_the_lock():
    """On a CPython without the GIL the short paths are off (docs/cop.md): each activation,
    deactivation and `with` block takes the lock, and threads doing the control loop's step
    side by side each see their own variation, and leave nothing installed."""
    done = subprocess.run(
        [sys.executable, "-c", WITHOUT_GIL_PROGRAM], capture_output=True, text=True, timeout=120
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == ["False", "True"]


def test_with_the_gil_the_control_loops_step_takes_no_lock(monkeypatch):
    """The short paths are on where the GIL is (every build this suite has run on): the
    control loop's step (activate, call, deactivate; a `with` block) never takes the lock."""
    agent, ctx = Agent(), Context("A")
    ctx.adapt(agent, tagging("A"))
    ctx.activate()  # the first activation and calls build the chains (locked)
    agent.drive(1)
    ctx.deactivate()
    with ctx:
        agent.drive(1)
    acquired = []
    acquire = cop_core._acquire
    monkeypatch.setattr(cop_core, "_acquire", lambda *args: acquired.append(1) or acquire(*args))
    for _ in range(10):
        ctx.activate()
        assert agent.drive(1) == ["A", "base", 1, 0]
        ctx.deactivate()
        with ctx:
            assert agent.drive(2) == ["A", "base", 2, 0]
    assert cop_core._SHORT_PATHS is True and acquired == []
