"""The context-oriented programming (COP) runtime that generated adaptations run on.

    from autocop_cli.cop import Context, Trait, proceed

    class Overtake(Trait):
        def option(self):               # self is the adapted object
            self.steer_left()
            self.steer_right()

    ctx = Context("Context_60_0_1", state=(60, 0, 1))
    ctx.adapt(agent, Overtake)          # an object, or a class (all its instances)
    with ctx:                           # or ctx.activate() ... ctx.deactivate()
        agent.option()

Semantics: activation counting; `with` extents isolated per thread and asyncio task;
a variation is in force only while its context is active; the most recently activated context
runs first (pluggable policy); `proceed()` runs the next variation, finally the base method; a
variation marked `@without_proceed` (one that never proceeds) runs without a frame for it.
How a call is dispatched cheaply: the docstring of `core`, and docs/cop.md.
"""

from autocop_cli.cop.core import (
    ChainLink,
    Context,
    active_contexts,
    get_policy,
    proceed,
    resolved_chain,
    set_policy,
    without_proceed,
)
from autocop_cli.cop.errors import CopError
from autocop_cli.cop.policies import (
    ActivationAgePolicy,
    ActiveContext,
    Policy,
    PriorityPolicy,
    StrictPolicy,
)
from autocop_cli.cop.traits import Trait

__all__ = [
    "ActivationAgePolicy",
    "ActiveContext",
    "ChainLink",
    "Context",
    "CopError",
    "Policy",
    "PriorityPolicy",
    "StrictPolicy",
    "Trait",
    "active_contexts",
    "get_policy",
    "proceed",
    "resolved_chain",
    "set_policy",
    "without_proceed",
]
