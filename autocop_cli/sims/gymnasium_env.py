"""Gymnasium environments with discrete observation and action spaces (``gymnasium:ID``).

The action space is a ``Discrete`` one; the observation space a ``Discrete`` one, a ``Tuple``
of ``Discrete`` spaces (Blackjack's ``(player_sum, dealer_card, usable_ace)``) or a
one-dimensional ``MultiDiscrete`` one: a state is the observation's values as integers.

## Names

Action names and state variables come from the catalog (``sims/catalog.yaml``) where it knows
the environment: Taxi's actions are ``south, north, east, west, pickup, dropoff`` and its
observation decodes into ``(row, col, passenger, destination)``; FrozenLake's are ``left, down,
right, up`` and ``(row, col)``; CliffWalking's ``up, right, down, left`` and ``(row, col)``.
Otherwise action names come from the environment (``get_action_meanings()``) or are
``a0, a1, ...``, an integer observation is the 1-tuple state ``(obs,)`` and a tuple or a vector
of them the state of their values, ``(observation_0, observation_1, ...)``.

## Goals

The catalog gives the goal events of an environment, each a rule over one transition
(``sims.rules``): FrozenLake's ``goal`` is ``terminated and reward > 0`` (the gift, not a hole),
Taxi's ``dropoff`` is ``action == dropoff and terminated`` with the sub-goal ``pickup``,
CliffWalking's ``goal`` is ``terminated``. The parameter ``goals`` (``--goal EVENT=RULE``, or
``goals: {EVENT: RULE}`` in a ``--config`` file) replaces them. When a rule fires, ``step``
reports the event in ``info["goal_event"]`` (the first rule that fires, in the order given), so
the trace's rows carry it and mining ends options there. A tick on which the episode is
truncated (a time limit, not the task) never fires a goal. Without goals, options end only where
episodes terminate.

## Episodes

Episodes end at the environment's own time limit, or after ``max_ticks`` ticks (default: the
registered ``max_episode_steps``, else 1000), so that recording always makes progress. The
toy-text environments can start in a given state (``reset(state=...)``, decoded like the states
they report): those with an integer observation by setting it (their ``s``), Blackjack by
dealing the player a hand of that sum and usable ace (the deck is infinite: the game's future
depends on nothing else) and showing that dealer's card, the hidden one dealt by the reset.
Another environment with an integer observation can where it keeps it in ``s`` as they do
(an ``s`` that is not the observation its reset returned is left alone); one whose observation
is a tuple or a vector cannot (there is no general way to set it).

## Steps

When the wrappers ``gymnasium.make`` put around the environment are only the standard ones
(``TimeLimit``, ``OrderEnforcing``, ``PassiveEnvChecker``), a step calls the unwrapped
environment directly once the first two steps have gone through the wrappers: those two are all
the checker looks at, and a step before the first ``reset`` is refused there as ever. From then
on a reset, too, calls the unwrapped environment's (the checker reads the first one only). The
time limit is counted here, with the same result as the wrapper (``truncated`` once the episode has
``max_episode_steps`` ticks). Any other wrapper (a ``render_mode`` that records frames, an
environment's own) keeps every step going through the whole chain. What a tick reports (the states
decoded, the goal rules worked out) is worked out once per distinct transition and remembered.
"""

from __future__ import annotations

import inspect
import math
import numbers
import re
from collections.abc import Mapping
from typing import Any

from autocop_cli.errors import AutocopError, short
from autocop_cli.sims import catalog
from autocop_cli.sims.base import NO_INFO, State, action_index, event_info
from autocop_cli.sims.rules import parse_rule
from autocop_cli.states import state_text

DEFAULT_MAX_TICKS = 1000
_CHECKED_STEPS = 2  # PassiveEnvChecker looks at the first step and at the data reuse of the second
_OUTCOME_CACHE_LIMIT = 1 << 16  # distinct transitions remembered (rewards that never repeat)


class GymnasiumEnv:
    """``gymnasium:ID``, made by ``gymnasium.make(ID)``; or, with ``entry_point``, a
    ``gymnasium.Env`` class of your own, named ``env_id`` (``package.module:Class``) and made
    by ``gymnasium.make`` from a spec of that class, with the same wrappers (no time limit but
    ``max_ticks``)."""

    episodic = True
    # Slots: a step reads and writes a dozen of them, each a slot access (an instance dict of
    # thirty names is looked up by hint, about twice the time).
    __slots__ = (
        "spec", "actions", "state_names", "_env", "_params", "_max_ticks", "_offset", "_sizes",
        "_vector", "_observations", "_first_observation", "_radices", "_rules", "_states",
        "_outcomes", "_time_limit", "_direct_step", "_truncate_at", "_step", "_reset",
        "_checker_error", "_wrapped_steps", "_episodes", "_terminated", "_ticks", "_events",
        "_successes", "_reward", "_episode_ticks", "_obs_now",
    )  # fmt: skip

    def __init__(self, env_id: str, params: Mapping[str, Any] | None = None, entry_point: type | None = None) -> None:
        self.spec = f"gymnasium:{env_id}" if entry_point is None else env_id
        try:
            import gymnasium
            from gymnasium.envs.registration import EnvSpec
            from gymnasium.spaces import Discrete, MultiDiscrete
        except ImportError:
            raise AutocopError(
                f"{self.spec} needs gymnasium, which is not installed: pip install 'autocop[gym]'"
            ) from None
        known = catalog.entry(self.spec)
        kwargs = dict(params or {})
        max_ticks = kwargs.pop("max_ticks", None)
        goals = kwargs.pop("goals", None)
        goals = dict(known.goals) if goals is None else goals
        if not isinstance(goals, Mapping) or not all(isinstance(k, str) and k.isidentifier() for k in goals):
            raise AutocopError(f"{self.spec}: parameter 'goals': expected a mapping of event names to rules, got {goals!r}")
        made = env_id if entry_point is None else EnvSpec(env_id, entry_point)
        if kwargs and entry_point is None:
            _check_parameter_kinds(self.spec, env_id, kwargs)
        try:
            env = gymnasium.make(made, **kwargs)
        except gymnasium.error.Error as exc:
            raise AutocopError(f"{self.spec}: {exc}") from None
        except TypeError as exc:
            raise AutocopError(f"{self.spec}: bad parameter: {exc}") from None
        except (KeyError, ValueError, IndexError, AssertionError) as exc:
            if not kwargs or entry_point is not None:  # (a class of your own: its error says where it was raised)
                raise
            given = ", ".join(f"{name}={short(value)}" for name, value in kwargs.items())
            raise AutocopError(f"{self.spec}: the environment refused its parameters ({given}): "
                               f"{type(exc).__name__}: {str(exc)[:200]}") from None
        observation = env.observation_space
        self._sizes = _value_sizes(observation)
        self._vector = isinstance(observation, MultiDiscrete)  # a NumPy array: made a tuple as it arrives
        for name, space, ok in (("observation", observation, isinstance(observation, Discrete) or self._sizes),
                                ("action", env.action_space, isinstance(env.action_space, Discrete))):
            if not ok:
                env.close()
                also = " (or a Tuple of Discrete spaces, or a one-dimensional MultiDiscrete)" if name == "observation" else ""
                raise AutocopError(
                    f"{self.spec}: expected a Discrete {name} space{also}, got {type(space).__name__}: "
                    "autocop learns tabular policies over discrete states and actions"
                )
        if max_ticks is None:
            max_ticks = (env.spec.max_episode_steps if env.spec else None) or DEFAULT_MAX_TICKS
        if isinstance(max_ticks, bool) or not isinstance(max_ticks, int) or max_ticks < 1:
            raise AutocopError(f"{self.spec}: parameter 'max_ticks': expected an integer >= 1, got {max_ticks!r}")
        self._env = env
        self._params = dict(kwargs, max_ticks=max_ticks, goals=dict(goals))
        self._max_ticks = max_ticks
        self._offset = int(env.action_space.start)
        self._observations = int(observation.n) if self._sizes is None else math.prod(self._sizes)
        self._first_observation = int(observation.start) if self._sizes is None else None
        n = int(env.action_space.n)
        meanings = getattr(env.unwrapped, "get_action_meanings", None)
        names = list(known.actions or ()) or ([str(m) for m in meanings()] if callable(meanings) else [])
        self.actions = names if len(names) == n and len(set(names)) == n else [f"a{i}" for i in range(n)]
        self.state_names, self._radices = self._layout(known)
        self._rules = self._goal_rules(goals)
        self._states: dict[int, State] = {}
        # (obs, action, reward, next obs, terminated) as the environment gave them -> the tick's
        # (next state, reward, terminated, info) as reported, the info if the tick is not truncated
        self._outcomes: dict[tuple, tuple[State, float, bool, Mapping[str, Any]]] = {}
        self._time_limit, self._direct_step = _standard_wrappers(env)
        self._truncate_at = min(max_ticks, self._time_limit)
        self._step, self._reset = self._checked_step, env.reset
        self._checker_error = gymnasium.error.Error
        self._wrapped_steps = 0
        self._zero_metrics()
        self._episode_ticks = 0
        self._obs_now = self._first_observation

    def _goal_rules(self, goals: Mapping[str, str]) -> list[tuple[Mapping[str, Any], Any]]:
        """Each goal event's info and its rule (``sims.rules``), in the order given."""
        return [
            (event_info(event), parse_rule(text, self.state_names, self.actions, f"{self.spec}: goal '{event}'"))
            for event, text in goals.items()
        ]

    # Pickled (the online loop's checkpoints, for ``online --resume``; ``copy.deepcopy``) without
    # the rules, which are closures pickle refuses: they are parsed again from the goals. The
    # outcomes of the transitions seen, a cache whose infos are read-only mappings pickle refuses
    # too, go empty: they are worked out again as the transitions recur.

    def __getstate__(self) -> dict[str, Any]:
        state = {name: getattr(self, name) for name in self.__slots__ if name != "_rules"}
        state["_outcomes"] = {}
        return state

    def __setstate__(self, state: dict[str, Any]) -> None:
        for name, value in state.items():
            setattr(self, name, value)
        self._rules = self._goal_rules(self._params["goals"])

    def _layout(self, known: catalog.Entry) -> tuple[tuple[str, ...], tuple[int, ...] | None]:
        """The state variables and the radices an observation decodes with (None: ``(obs,)``, or
        the values of a tuple or a vector)."""
        if self._sizes is not None:
            if known.radices is None:
                return tuple(f"observation_{i}" for i in range(len(self._sizes))), None
            if known.radices != self._sizes:
                raise AutocopError(f"{self.spec}: its observations are values of sizes {list(self._sizes)}, but the "
                                   f"catalog names ({', '.join(known.state_names or ())}) of sizes {list(known.radices)}")
            return tuple(known.state_names or ()), None
        if known.radices is None:
            return ("observation",), None
        if math.prod(known.radices) != self._observations or self._first_observation != 0:
            raise AutocopError(
                f"{self.spec}: with these parameters it has {self._observations} observations, but the "
                f"catalog decodes {math.prod(known.radices)} into ({', '.join(known.state_names or ())}): "
                "use the environment id registered for that size (e.g. gymnasium:FrozenLake8x8-v1)"
            )
        return tuple(known.state_names or ()), known.radices

    def reset(self, seed: int | None = None, state: State | None = None) -> tuple[State, Mapping]:
        if seed is not None:
            self._zero_metrics()
        else:
            self._ticks += self._episode_ticks
        reset = self._reset(seed=seed)
        if type(reset) is not tuple or len(reset) != 2:  # (gym's old reset returned the observation alone)
            raise AutocopError(f"{self.spec}: expected reset() to return (observation, info), got {short(reset)}")
        obs = reset[0]
        if self._vector:
            obs = tuple(obs.tolist())
        if state is not None:
            obs = self._start(state, obs)
            if obs is None:
                raise AutocopError(f"{self.spec}: cannot start in state {state_text(state)}")
        self._episode_ticks = 0
        self._obs_now = obs
        return self._state(obs), NO_INFO

    def step(self, action: int | str) -> tuple[State, float, bool, bool, Mapping]:
        if type(action) is not int:  # (cheaper than action.__class__, an attribute look-up)
            action = action_index(self.actions, action)
        step = self._step  # (read, then called: a call of self._step, a bound method the
        # instance holds, would look it up in the class first, every tick)
        try:  # (a try costs a tick nothing)
            obs, reward, terminated, truncated, _ = step(action + self._offset)
        except Exception:
            action_index(self.actions, action)  # an index out of range is one error line, not the env's KeyError
            raise
        if self._vector:  # (a NumPy array: unhashable)
            obs = tuple(obs.tolist())
        key = (self._obs_now, action, reward, obs, terminated)
        try:  # (a subscript costs less than a call of get: most ticks repeat a transition)
            next_state, reward, terminated, info = self._outcomes[key]
        except KeyError:
            next_state, reward, terminated, info = self._outcome(key)
        self._obs_now = obs
        self._reward += reward
        episode_ticks = self._episode_ticks = self._episode_ticks + 1
        if terminated or truncated or episode_ticks >= self._truncate_at:
            truncated = self._episode_end(episode_ticks, terminated, truncated)
            if truncated and not terminated:
                info = NO_INFO  # a time limit is not the task: no goal fires
        else:
            truncated = False
        if info is not NO_INFO:
            self._events += 1
            self._successes += terminated
        return next_state, reward, terminated, truncated, info

    def _outcome(self, key: tuple) -> tuple[State, float, bool, Mapping[str, Any]]:
        """What a tick reports, worked out once per distinct transition: the states decoded, the
        goal event of the first rule that fires (the info of the tick unless it is truncated)."""
        obs_before, action, reward, obs, terminated = key
        state, next_state = self._state(obs_before), self._state(obs)
        reward, terminated = float(reward), bool(terminated)
        transition = (state, self.actions[action], reward, next_state, terminated)
        info = next((event for event, rule in self._rules if rule.fires(transition)), NO_INFO)
        if len(self._outcomes) >= _OUTCOME_CACHE_LIMIT:
            self._outcomes.clear()
        outcome = self._outcomes[key] = (next_state, reward, terminated, info)
        return outcome

    def _episode_end(self, episode_ticks: int, terminated: bool, truncated: Any) -> bool:
        """Whether a tick that may end the episode truncates it (the environment's own time
        limit, or ``max_ticks`` when it does not terminate); counts the episode if it ends."""
        truncated = (
            bool(truncated)
            or episode_ticks >= self._time_limit
            or (not terminated and episode_ticks >= self._max_ticks)
        )
        if terminated or truncated:
            self._episodes += 1
            self._terminated += terminated
        return truncated

    def _checked_step(self, action: int) -> tuple:
        """A step through the whole wrapper chain; after the ones the checker reads, the
        unwrapped environment's own step and reset when the wrappers are the standard ones."""
        try:
            result = self._env.step(action)
        except ValueError as exc:  # a wrapper unpacking the environment's own step (gym's old four values)
            if not _raised_in(exc, "gymnasium") or "values to unpack (expected 5" not in str(exc):
                raise
            counted = re.search(r"got (\d+)", str(exc))
            raise self._not_a_step(f"{counted[1]} values" if counted else "more than 5 values") from None
        except self._checker_error as exc:  # what Gymnasium's checker says of the step, one line
            if not _raised_in(exc, "passive_env_checker.py"):  # (a step before a reset: the caller's)
                raise
            raise AutocopError(f"{self.spec}: {exc}") from None
        if type(result) is not tuple or len(result) != 5:
            raise self._not_a_step(short(result))
        self._wrapped_steps += 1
        if self._direct_step and self._wrapped_steps == _CHECKED_STEPS:
            self._step, self._reset = self._env.unwrapped.step, self._env.unwrapped.reset
        return result

    def _not_a_step(self, got: str) -> AutocopError:
        return AutocopError(f"{self.spec}: expected step() to return (observation, reward, terminated, truncated, "
                            f"info), got {got}")

    def _state(self, obs: Any) -> State:
        state = self._states.get(obs)
        if state is None:  # (once per distinct observation)
            space = self._env.observation_space
            if not space.contains(obs):  # a state decoded from it would name another one, or none
                raise AutocopError(f"{self.spec}: expected an observation in its observation space {space}, "
                                   f"got {short(obs)}")
            if self._sizes is not None:
                state = self._states[obs] = tuple(int(value) for value in obs)
                return state
            value = int(obs)
            if self._radices is None:
                state = (value,)
            else:
                digits = []
                for radix in reversed(self._radices):
                    value, digit = divmod(value, radix)
                    digits.append(digit)
                state = tuple(reversed(digits))
            state = self._states[obs] = state
        return state

    def _start(self, state: State, observed: Any) -> Any:
        """Put the environment, just reset (to the observation ``observed``), in ``state``: its
        observation there, or None when it cannot be put there. An environment with an integer
        observation is put there through its ``s``, as the toy-text ones keep it, when ``s`` is
        the observation its reset returned: an attribute of that name that holds something else
        is left alone."""
        inner = self._env.unwrapped
        if type(inner).__module__ == "gymnasium.envs.toy_text.blackjack":
            return _deal_blackjack(inner, state)
        encoded = self._encode(state)
        held = getattr(inner, "s", None)
        if encoded is None or not isinstance(held, numbers.Integral) or held != observed:
            return None
        inner.s = encoded
        return encoded

    def _encode(self, state: State) -> int | None:
        """The integer observation of a state this environment reports, or None."""
        if self._sizes is not None:  # (a tuple or a vector: no general way to set it)
            return None
        if self._radices is None:
            ok = len(state) == 1 and self._env.observation_space.contains(state[0])
            return int(state[0]) if ok else None
        if len(state) != len(self._radices) or not all(
            isinstance(v, int) and not isinstance(v, bool) and 0 <= v < r for v, r in zip(state, self._radices)
        ):
            return None
        value = 0
        for digit, radix in zip(state, self._radices):
            value = value * radix + digit
        return value

    def is_goal(self, state: State) -> bool:
        return False

    def goal_event(self, state: State, action: str, next_state: State) -> str | None:
        """The goal event of a transition named by its states, for the rules that read nothing
        else (a rule that reads the reward or the termination is known from the trace's rows,
        whose ``event`` the environment reported as it ran)."""
        for info, rule in self._rules:
            if not rule.needs_outcome and rule.fires((state, action, 0.0, next_state, False)):
                return info["goal_event"]
        return None

    def goal_states(self) -> list[State]:
        return []

    @property
    def names_goal(self) -> bool:
        """Goal rules name the task's goal (sims.base.names_goal)."""
        return bool(self._rules)

    @property
    def metrics(self) -> dict[str, float]:
        metrics = {"episodes": self._episodes, "terminated": self._terminated,
                   "ticks": self._ticks + self._episode_ticks, "reward": self._reward}
        if self._rules:
            metrics.update(goal_events=self._events, successes=self._successes)
        return metrics

    def describe(self) -> dict[str, Any]:
        return {"sim": self.spec, "params": dict(self._params)}

    def _zero_metrics(self) -> None:
        self._episodes = self._terminated = self._ticks = self._events = self._successes = 0
        self._reward = 0.0


def _raised_in(exc: Exception, part: str) -> bool:
    """Whether ``exc`` was raised in code whose file path has ``part`` (a folder or file name)."""
    frame = exc.__traceback__
    while frame is not None and frame.tb_next is not None:
        frame = frame.tb_next
    return frame is not None and part in frame.tb_frame.f_code.co_filename.replace("\\", "/").split("/")


def _check_parameter_kinds(spec: str, env_id: str, kwargs: Mapping[str, Any]) -> None:
    """Refuse a parameter whose value is not of the kind of its default in the environment's
    constructor (a boolean, an integer, a number): Gymnasium does not check them, and
    ``is_slippery: "no"`` would make a slippery lake."""
    import gymnasium
    from gymnasium.envs.registration import load_env_creator

    try:
        parameters = inspect.signature(load_env_creator(gymnasium.spec(env_id).entry_point)).parameters
    except (gymnasium.error.Error, TypeError, ValueError, ImportError, AttributeError):
        return  # (a callable without a signature, or an id make() reports itself)
    for name, value in kwargs.items():
        default = parameters[name].default if name in parameters else inspect.Parameter.empty
        if isinstance(default, bool):
            ok, kind = isinstance(value, bool), "true or false"
        elif isinstance(default, int):
            ok, kind = isinstance(value, int) and not isinstance(value, bool), "an integer"
        elif isinstance(default, float):
            ok, kind = isinstance(value, (int, float)) and not isinstance(value, bool), "a number"
        else:
            continue
        if not ok:
            raise AutocopError(f"{spec}: parameter '{name}': expected {kind} (its default is {default!r}), got {short(value)}")


def _value_sizes(space: Any) -> tuple[int, ...] | None:
    """The sizes of the values of an observation that is a tuple (a ``Tuple`` of ``Discrete``
    spaces) or a vector (a one-dimensional ``MultiDiscrete``) of integers; None otherwise."""
    from gymnasium.spaces import Discrete, MultiDiscrete, Tuple

    if isinstance(space, Tuple) and space.spaces and all(isinstance(s, Discrete) for s in space.spaces):
        return tuple(int(s.n) for s in space.spaces)
    if isinstance(space, MultiDiscrete) and len(space.shape) == 1:
        return tuple(int(n) for n in space.nvec)
    return None


def _deal_blackjack(inner: Any, state: State) -> tuple[int, int, int] | None:
    """Gymnasium's Blackjack, just reset, in ``state`` = (player_sum, dealer_card, usable_ace):
    the player holds a hand of that sum and usable ace, the dealer shows that card and keeps the
    hidden one the reset dealt; None for a state no deal shows (a sum past 21, say)."""
    if len(state) != 3 or not all(type(value) is int for value in state):
        return None
    total, shown, ace = state
    if not 1 <= shown <= 10 or ace not in (0, 1) or not (12 if ace else 4) <= total <= 21:
        return None
    if ace:  # an ace counted as 11, and the rest
        hand = [1, total - 11] if total > 12 else [1, 1]
    elif total == 21:  # no usable ace: an ace counted as 1
        hand = [10, 10, 1]
    else:
        hand = [min(10, total - 2), total - min(10, total - 2)]
    inner.player, inner.dealer = hand, [shown, inner.dealer[1]]
    return (total, shown, ace)


def _standard_wrappers(env: Any) -> tuple[float, bool]:
    """The time limit of ``env``'s wrappers (``inf``: none) and whether they are only the
    standard ones ``gymnasium.make`` adds, so that a step can skip them."""
    from gymnasium.wrappers import OrderEnforcing, PassiveEnvChecker, TimeLimit

    time_limit = math.inf
    standard = True
    layer = env
    while layer is not env.unwrapped:
        if isinstance(layer, TimeLimit):
            time_limit = min(time_limit, layer._max_episode_steps)
        elif not isinstance(layer, (OrderEnforcing, PassiveEnvChecker)):
            standard = False
        layer = layer.env
    return time_limit, standard
