"""The running system as generated adaptations see it: an object whose methods are the actions.

A generated module adapts an agent with a variation whose ``option()`` calls action methods in
order (``self.steer_left(); self.steer_right()``). :func:`make_agent` builds that agent around an
environment: each action method performs one tick through ``env.step`` and accumulates the
reward and tick count of the current decision. Once a tick ends the episode (terminated or
truncated, by the environment or by the agent's own cap, ``max_ticks``) the remaining actions of
the decision do nothing: an option that ends an episode stops there.

A decision's option may take at most ``Agent.tick_budget`` ticks (and as many calls once its
episode is over): an action method called past that raises :class:`OptionOverrun`, so a
variation that loops over its actions is stopped, and the runtime withdraws it.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from types import CodeType
from typing import Any

from autocop_cli.codegen.languages import LANGUAGES
from autocop_cli.execution import worth_continuing
from autocop_cli.sims.base import bad_reward, mark_raised_by_step

State = tuple[int | bool | str, ...]
_PYTHON = LANGUAGES["py"]
TICK_BUDGET = 1000  # ticks (or idle calls after its episode ended) one option may take


class OptionOverrun(BaseException):
    """An option ran past its budget. A ``BaseException``: an ``except Exception`` inside the
    variation cannot swallow it."""


class Agent:
    """The controlled system: ``env`` plus one method per action (built by :func:`make_agent`).

    Per decision: ``begin_decision()``, then any number of action calls, then read
    ``decision_ticks``, ``decision_reward``, ``decision_event``, ``state`` and ``episode_over``.
    """

    actions: tuple[str, ...] = ()
    tick_budget = TICK_BUDGET  # an instance may set its own
    idle_calls = 0  # action calls since the episode ended (they do nothing)
    # What every tick reads and writes, in slots; "__dict__" holds the variations the COP runtime
    # installs on the instance (which makes the dictionary concrete: attributes in it are slower).
    __slots__ = (
        "env", "state", "info", "ticks", "decision_ticks", "decision_reward", "decision_event",
        "episode_over", "terminated", "interruptible", "worth_continuing", "max_ticks", "truncate_at", "__dict__",
    )  # fmt: skip

    def __init__(self, env: Any) -> None:
        self.env = env
        self.state: State = ()
        self.info: Mapping[str, Any] = {}
        self.ticks = 0
        self.decision_ticks = 0
        self.decision_reward = 0.0
        self.decision_event: str | None = None  # the last goal event of the decision
        self.episode_over = False
        self.terminated = False
        # what a generated option asks before each step (autocop_cli.execution): whether it
        # watches its path at all (--no-interrupt: False), and the value hook, when one is set
        self.interruptible = True
        self.worth_continuing: Callable[[str], bool] | None = None
        # the episode cap (0: none, the environment's episodes end by themselves), and the value
        # of ``ticks`` at which the current episode is truncated (-1: never)
        self.max_ticks = 0
        self.truncate_at = -1

    def judge_by(self, values: Mapping[State, Sequence[float]], margin: float) -> None:
        """Answer generated options' ``worth_continuing(method)`` from the atomic ``values`` of
        each state (index order of ``actions``, fixed while they judge: a run's Q-table): the
        rule of ``execution.worth_continuing`` with ``margin``, worked out per state and action
        once. A state without values lets the option go on."""
        methods = [_PYTHON.method_name(action) for action in self.actions]
        worthy = {
            state: frozenset(m for m, q in zip(methods, row) if worth_continuing(q, max(row), margin))
            for state, row in values.items() if row
        }
        everything = frozenset(methods)

        def worth(method: str) -> bool:
            return method in worthy.get(self.state, everything)

        self.worth_continuing = worth

    def reset(self, seed: int | None = None, state: State | None = None) -> State:
        """Start an episode (in ``state``, when given); a seeded reset also restarts the tick
        count, like the simulator's metrics. The episode is truncated after ``max_ticks`` ticks
        when that is set."""
        self.state, self.info = self.env.reset(seed=seed, state=state)
        if seed is not None:
            self.ticks = 0
        self.truncate_at = self.ticks + self.max_ticks if self.max_ticks else -1
        self.idle_calls = 0
        self.episode_over = False
        self.terminated = False
        return self.state

    def begin_decision(self) -> None:
        self.decision_ticks = 0
        self.decision_reward = 0.0
        self.decision_event = None

    def act(self, index: int) -> None:
        """One tick of action ``index`` (nothing once the episode is over)."""
        if self.episode_over:
            return
        try:
            state, reward, terminated, truncated, info = self.env.step(index)
        except Exception as exc:  # (free until raised) the simulator's, not an option's: see from_simulator
            mark_raised_by_step(exc)
            raise
        if reward - reward != 0.0:
            raise bad_reward(self.env, f"tick {self.ticks} of the run", self.state, index, reward)
        self.state = state
        self.info = info
        if info:  # the shared empty info on most ticks
            self.decision_event = info.get("goal_event", self.decision_event)
        self.decision_reward += reward
        self.decision_ticks += 1
        self.ticks += 1
        if terminated or truncated or self.ticks == self.truncate_at:
            self.episode_over = True
            self.terminated = terminated

    def has_action(self, name: str) -> bool:
        """Whether generated code can call ``name``: one of the actions, with its method."""
        return name in self.actions and _PYTHON.method_name(name) in type(self).__dict__

    def __repr__(self) -> str:
        return f"<{type(self).__name__} state={list(self.state)}>"


# The code of the functions that run a tick of the environment: `Agent.act`, and the online
# loop's (it adds its own). The option clock (runtime.control.OptionClock) finds one of them on
# the stack when the simulator is stepping: that time is not the option's computing, and an
# option stopped there would leave the simulator and the agent a tick apart.
TICK_CODES: set[CodeType] = {Agent.act.__code__}

_CLASSES: dict[tuple[tuple[str, ...], type[Agent]], type[Agent]] = {}


def make_agent(env: Any, base: type[Agent] = Agent, *args: Any) -> Agent:
    """An :class:`Agent` for ``env`` whose class has one method per action of the environment.

    ``base`` is :class:`Agent` or a subclass (built as ``base(env, *args)``): the online loop's
    agent also learns as it acts."""
    actions = tuple(env.actions)
    cls = _CLASSES.get((actions, base))
    if cls is None:
        namespace: dict[str, Any] = {"actions": actions, "__slots__": ()}
        for index, action in enumerate(actions):
            # The method generated code calls for this action (codegen's own naming rule). An
            # action that cannot be a method cannot be in generated code either; the atomic
            # policy still takes it by index.
            name = _PYTHON.method_name(action)
            if _PYTHON.method_problem(action) is None and name not in namespace and not hasattr(Agent, name):
                namespace[name] = _action_method(index, name)
        cls = _CLASSES[actions, base] = type(base.__name__, (base,), namespace)
    return cls(env, *args)


def _action_method(index: int, name: str) -> Any:
    def perform(self: Agent) -> None:
        if self.decision_ticks >= self.tick_budget or self.episode_over:
            check_budget(self)
        self.act(index)

    perform.__name__ = perform.__qualname__ = name
    perform.__doc__ = f"One tick of the action '{name}'."
    return perform


def check_budget(agent: Agent) -> None:
    """An action called by an option at its budget, or after its episode ended (counted)."""
    if agent.decision_ticks >= agent.tick_budget:
        raise OptionOverrun(f"it ran past its budget of {agent.tick_budget} ticks")
    agent.idle_calls += 1
    if agent.idle_calls > agent.tick_budget:
        raise OptionOverrun(f"it called more than {agent.tick_budget} actions after its episode ended")
