"""The environment protocol every simulator implements, and the checking of simulator parameters.

An environment follows Gymnasium's signatures, so that a Gymnasium environment plugs in
unchanged, plus what Auto-COP needs on top: named actions, states as tuples, a goal (states and
goal events) and per-tick metrics.

``step`` is the hot loop of recording and of learning. Its ``info`` is a shared, read-only
mapping (``types.MappingProxyType``): the same empty one whenever no goal event fires, one per
event otherwise. Never mutate it; copy it (``dict(info)``) to keep or extend it.
"""

from __future__ import annotations

import copy
import dataclasses
import os
import types
import typing
import weakref
from collections.abc import Mapping
from typing import Any, Protocol, runtime_checkable

from autocop_cli.errors import AutocopError, InputError, short
from autocop_cli.fileio import FieldLines, read_config
from autocop_cli.sims.pcg64 import Numbers
from autocop_cli.states import state_text


def param(default: Any, doc: str, expected: str | None = None, valid: Any = None) -> Any:
    """A simulator parameter: a dataclass field whose metadata documents it (``doc``), says what a
    valid value looks like (``expected``) and checks it (``valid``) for ``load_params``."""
    metadata: dict[str, Any] = {"doc": doc}
    if expected is not None:
        metadata["expected"] = expected
    if valid is not None:
        metadata["valid"] = valid
    return dataclasses.field(default=default, metadata=metadata)


State = tuple[int | bool | str, ...]

NO_INFO: Mapping[str, Any] = types.MappingProxyType({})
"""The ``info`` of every tick on which nothing fires (shared: do not mutate)."""


def event_info(event: str) -> Mapping[str, Any]:
    """The shared, read-only ``info`` of a tick on which the goal event ``event`` fires."""
    return types.MappingProxyType({"goal_event": event})


@runtime_checkable
class Environment(Protocol):
    spec: str
    actions: list[str]
    episodic: bool

    @property
    def metrics(self) -> dict[str, float]: ...

    def reset(self, seed: int | None = None, state: State | None = None) -> tuple[State, Mapping]: ...

    def step(self, action: int | str) -> tuple[State, float, bool, bool, Mapping]: ...

    def is_goal(self, state: State) -> bool: ...

    def goal_event(self, state: State, action: str, next_state: State) -> str | None: ...

    def goal_states(self) -> list[State]: ...

    def describe(self) -> dict[str, Any]: ...


def metric_reader(env: Any) -> typing.Callable[[str], float]:
    """A function reading one of ``env``'s metrics now: the environment's own ``metric(name)``
    where it has one (optional: a read of one counter, where ``metrics`` works out the whole
    mapping), else ``env.metrics[name]``."""
    own = getattr(env, "metric", None)
    return own if callable(own) else (lambda name: env.metrics[name])


def names_goal(env: Any) -> bool:
    """Whether ``env`` names a goal, reached or not (a run that never reaches it has a success
    rate of 0): goal states, or the optional ``names_goal`` attribute, True where goal events
    can fire (the warehouse's pickup and dropoff, a Gymnasium environment's goal rules, a class
    with its own ``goal_event``). Elsewhere a goal is known only once an event fires."""
    return getattr(env, "names_goal", None) is True or bool(env.goal_states())


SEED_PROBE_TICKS = 50  # ticks of each of the two runs that tell whether a seed fixes what follows


def seed_problem(env: Any, seed: int) -> str | None:
    """Whether two runs from ``reset(seed=seed)``, the same actions in turn, give the same ticks;
    what differs when they do not: an environment that draws from a random stream its seed does
    not restart gives another trace each time, and its outputs cannot be reproduced. Each run
    goes on through the episodes that follow (``reset()``, as a recording does) for all its
    ticks: two short episodes can be the same by chance, a run of them hardly. (The run itself
    starts from a seeded reset after these, as it would without them.)"""
    runs = []
    for _ in range(2):
        state, _ = env.reset(seed=seed)
        ticks: list[Any] = [state]
        for t in range(SEED_PROBE_TICKS):
            state, reward, terminated, truncated, _ = env.step(t % len(env.actions))
            started = env.reset()[0] if terminated or truncated else None  # the next episode's first state
            ticks.append((state, reward if reward == reward else "NaN", terminated, started))  # (NaN != NaN: the writer refuses it)
        runs.append(ticks)
    first, second = runs
    if first == second:
        return None
    tick = next((i for i, (a, b) in enumerate(zip(first, second)) if a != b), min(len(first), len(second)))
    where = "their first states" if tick == 0 else f"tick {tick - 1}"
    return (f"simulator '{env.spec}': two runs from reset(seed={seed}) with the same actions differ at {where}: it "
            "draws from a random stream its seed does not restart (the random module's own?), so the same seed will "
            "not give the same outputs again")


class BadReward(AutocopError):
    """A step's reward that is not a finite number (``bad_reward``)."""


_RAISED_BY_STEP = "autocop_raised_by_step"  # the attribute that marks an exception `step` raised


def mark_raised_by_step(exc: Exception) -> None:
    """Mark ``exc`` as raised by the environment's ``step`` (where an action's tick calls it)."""
    setattr(exc, _RAISED_BY_STEP, True)


def from_simulator(exc: BaseException) -> bool:
    """Whether ``exc`` is the environment's doing: raised by its ``step`` during a tick
    (``mark_raised_by_step``), or a reward it returned that is not a finite number. An option
    that meets one ends the run, as a tick of an atomic action does; an exception of the
    option's own code withdraws its adaptation, which did something wrong."""
    return isinstance(exc, BadReward) or getattr(exc, _RAISED_BY_STEP, False) is True


def bad_reward(env: Any, where: str, state: State, action: int | str, reward: object) -> BadReward:
    """The error for a step whose reward is not a finite number (NaN or an infinity), said with
    where it happened (``where``: "tick 3000 of learning", say). Only the first step's reward is
    checked when a class is made, and a user's class may return NaN long after: every value
    learned from it and every return summed with it would be NaN, and the learner's maximum
    would no longer be one. The loops that use rewards check each (``reward - reward != 0.0``
    is true of NaN and the infinities alone); a trace's writer refuses such a row in its own
    words."""
    name = action if isinstance(action, str) else env.actions[action]
    return BadReward(f"simulator '{env.spec}', {where} (action {short(name)} in state {state_text(state)}): "
                     f"reward {reward!r}: expected a finite number")


def action_index(actions: list[str], action: int | str) -> int:
    """The index of ``action`` (a name or an index) in ``actions``; an unknown one is an error."""
    if isinstance(action, str):
        try:
            return actions.index(action)
        except ValueError:
            raise AutocopError(
                f"unknown action '{action}': expected one of {', '.join(actions)}"
            ) from None
    if isinstance(action, bool) or not 0 <= int(action) < len(actions):
        raise AutocopError(f"action index {action!r} out of range: expected 0..{len(actions) - 1}")
    return int(action)


# ---- parameters -----------------------------------------------------------------------------
# A simulator's parameters are a frozen dataclass. Each field's metadata may carry ``doc`` (what
# it means), ``expected`` (the error text for a bad value) and ``valid`` (a predicate on the
# converted value); the dataclass may add a ``check()`` for rules that span several fields, which
# returns ``(field, expected, got)`` for the first rule broken, or None.


def load_params(cls: type, source: str | os.PathLike[str] | Mapping[str, Any] | None, base: Any = None) -> Any:
    """The parameters of ``cls`` (a simulator class with a ``Params`` dataclass, or that dataclass)
    from a YAML file or a mapping, on top of ``base`` (default: the defaults).

    An unknown key, a value of the wrong type or out of range raises one ``AutocopError`` (an
    ``InputError`` naming the file, line and field when it comes from a file).
    """
    params_cls = getattr(cls, "Params", cls)
    where, values, lines = _read_source(source)
    fields = {f.name: f for f in dataclasses.fields(params_cls)}
    hints = typing.get_type_hints(params_cls)
    current = base if base is not None else params_cls()
    changes: dict[str, Any] = {}
    for key, value in values.items():
        line = lines.get(key)
        spec = fields.get(key)
        if spec is None:
            raise InputError(where, f"a known parameter ({', '.join(fields)})", line=line, field=str(key))
        expected = spec.metadata.get("expected", _describe_type(hints[key]))
        try:
            converted = _convert(value, hints[key])
        except ValueError:
            raise InputError(where, expected, line=line, field=key, got=value) from None
        valid = spec.metadata.get("valid")
        if valid is not None and not valid(converted):
            raise InputError(where, expected, line=line, field=key, got=value)
        changes[key] = converted
    result = dataclasses.replace(current, **changes)
    check = getattr(result, "check", None)
    problem = check() if check is not None else None
    if problem is not None:
        key, expected, got = problem
        if key not in values and values:  # a default the given values clash with (a wall on the start)
            expected += " (it is the default: the parameters given do not set it)"
        raise InputError(where, expected, line=lines.get(key), field=key, got=got)
    return result


def params_document(params: Any) -> dict[str, Any]:
    """Parameters as plain YAML/JSON values (tuples become lists), in field order."""
    return {f.name: _plain(getattr(params, f.name)) for f in dataclasses.fields(params)}


def _plain(value: Any) -> Any:
    if isinstance(value, (tuple, list)):
        return [_plain(v) for v in value]
    return value


def _read_source(source: Any) -> tuple[str, Mapping[str, Any], Any]:
    """(where, values, lines) of a parameter source: a YAML file, a mapping or None; ``lines``
    answers ``get(key)`` with the key's line in the file (None for a mapping)."""
    if source is None:
        return "parameters", {}, {}
    if isinstance(source, Mapping):
        return "parameters", source, {}
    return str(source), read_config(source), FieldLines(source)


def _convert(value: Any, hint: Any) -> Any:
    """``value`` as the type ``hint`` (int, float, bool, str, tuples, lists, unions, Literal)."""
    origin = typing.get_origin(hint)
    args = typing.get_args(hint)
    if origin in (types.UnionType, typing.Union):
        for option in args:
            try:
                return _convert(value, option)
            except ValueError:
                continue
        raise ValueError
    if origin is typing.Literal:
        if value in args and type(value) in {type(a) for a in args}:
            return value
        raise ValueError
    if origin is tuple:
        if not isinstance(value, (list, tuple)):
            raise ValueError
        if len(args) == 2 and args[1] is Ellipsis:
            return tuple(_convert(v, args[0]) for v in value)
        if len(value) != len(args):
            raise ValueError
        return tuple(_convert(v, a) for v, a in zip(value, args))
    if hint is bool:
        if isinstance(value, bool):
            return value
        raise ValueError
    if hint is int:
        if isinstance(value, int) and not isinstance(value, bool):
            return value
        raise ValueError
    if hint is float:
        if isinstance(value, (int, float)) and not isinstance(value, bool) and value - value == 0:
            return float(value)
        raise ValueError
    if hint is str:
        if isinstance(value, str):
            return value
        raise ValueError
    raise TypeError(f"unsupported parameter type {hint!r}")


def _describe_type(hint: Any) -> str:
    origin = typing.get_origin(hint)
    args = typing.get_args(hint)
    if origin in (types.UnionType, typing.Union):
        return " or ".join(_describe_type(a) for a in args)
    if origin is typing.Literal:
        return " or ".join(repr(a) for a in args)
    if origin is tuple:
        if len(args) == 2 and args[1] is Ellipsis:
            return f"a list of ({_describe_type(args[0])})"
        return f"a list of {len(args)} {_describe_type(args[0])}s" if len(set(args)) == 1 else "a list"
    return {bool: "true or false", int: "an integer", float: "a number", str: "a string"}.get(hint, str(hint))


class ScheduledChanges:
    """Parameter changes at given ticks (the non-stationary scenario of the online loop).

    Ticks count from the last ``reset(seed=...)``; a change at tick N applies before tick N runs
    (the N+1-th ``step`` after the seeded reset). A seeded reset restores the original parameters
    and re-arms every change, so that a run is reproducible from its seed.
    """

    def __init__(self) -> None:
        self.changes: list[tuple[int, str, Any]] = []
        self._pending: list[tuple[int, str, Any]] = []
        self.next_tick: int = -1  # the tick of the next pending change, -1 when none

    def add(self, tick: int, param: str, value: Any) -> None:
        if isinstance(tick, bool) or not isinstance(tick, int) or tick < 0:
            raise AutocopError(f"scheduled change of '{param}': expected a tick >= 0, got {tick!r}")
        self.changes.append((tick, param, value))
        self.changes.sort(key=lambda change: change[0])
        self.rearm()

    def rearm(self) -> None:
        self._pending = list(self.changes)
        self.next_tick = self._pending[0][0] if self._pending else -1

    def due(self, tick: int) -> dict[str, Any]:
        """The changes that apply at ``tick`` (removed from the pending ones)."""
        due: dict[str, Any] = {}
        while self._pending and self._pending[0][0] <= tick:
            _, param, value = self._pending.pop(0)
            due[param] = value
        self.next_tick = self._pending[0][0] if self._pending else -1
        return due

    def document(self) -> list[dict[str, Any]]:
        return [{"tick": t, "param": p, "value": _plain(v)} for t, p, v in self.changes]


class RandomStream:
    """Uniform random numbers from ``numpy.random.default_rng(seed)``, drawn in chunks.

    A hot loop needs one number at a time; asking numpy for each costs about a microsecond, so
    the numbers are drawn 4096 at a time (64 the first time) and handed out one by one. The first
    chunk is computed in Python (``sims.pcg64``: the same numbers), so that a short command does
    not import numpy.
    ``random()`` is in [0, 1);
    ``integers(n)`` is in [0, n) (from the same stream: ``int(random() * n)``). The sequence
    depends only on the seed.
    """

    __slots__ = ("random",)

    def __init__(self, seed: int | list[int] | tuple[int, ...] | None, chunk: int = 4096) -> None:
        rng = Numbers(list(seed) if isinstance(seed, tuple) else seed)
        self.random: typing.Callable[[], float] = _start(rng, chunk, None)

    def integers(self, n: int) -> int:
        return int(self.random() * n)

    def __reduce__(self) -> tuple:
        """Pickled where it stands (the online loop's checkpoints, for ``online --resume``)."""
        return (_resumed_stream, _stream_parts(self.random))


def _numbers(rng: Numbers, chunk: int, left: list[float] | None) -> typing.Iterator[float]:
    """The stream's numbers: ``left`` (what a pickled stream had not handed out of its chunk),
    then chunk after chunk. A new stream (``left`` None) starts with a small chunk: one that lives
    a few ticks (the learner's gate resets the simulator with a seed for every short rollout) does
    not pay for 4096 numbers; the sequence does not depend on the chunks."""
    if left is None:
        left = rng.draw(min(64, chunk))
    yield from left
    while True:
        yield from rng.draw(chunk)


# each stream's generator -> its rng and chunk size (read from here, not from the generator's
# frame: a generator whose frame was looked at resumes slower, once a tick)
_STREAMS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _start(rng: Numbers, chunk: int, left: list[float] | None) -> typing.Callable[[], float]:
    numbers = _numbers(rng, chunk, left)
    _STREAMS[numbers] = (rng, chunk)
    return numbers.__next__


def _stream_parts(random: typing.Callable[[], float]) -> tuple[Numbers, int, list[float] | None]:
    """The generator's rng and chunk size, and the numbers of the current chunk not handed out
    yet, read from a copy of the chunk's iterator (nothing is drawn)."""
    numbers = getattr(random, "__self__", None)  # the generator (it never ends)
    parts = _STREAMS.get(numbers) if getattr(numbers, "gi_code", None) is _numbers.__code__ else None
    if parts is None:
        raise TypeError(f"cannot pickle {random!r}")
    pending = numbers.gi_yieldfrom  # the iterator of the chunk being handed out (None: not started)
    left = None if pending is None else list(copy.copy(pending))
    return (*parts, left)


def _resumed_stream(rng: Numbers, chunk: int, left: list[float] | None) -> RandomStream:
    stream = RandomStream.__new__(RandomStream)
    stream.random = _start(rng, chunk, left)
    return stream


def _resumed_random(rng: Numbers, chunk: int, left: list[float] | None) -> typing.Callable[[], float]:
    return _resumed_stream(rng, chunk, left).random


class ReducedValue:
    """A stand-in, in a simulator's pickled state, for a value pickle refuses: it pickles as
    ``reduced`` (a reducer's ``(callable, args)``, e.g. ``reduce_random``'s), so unpickling it,
    or ``copy.deepcopy``, gives back the value itself."""

    __slots__ = ("reduced",)

    def __init__(self, reduced: tuple) -> None:
        self.reduced = reduced

    def __reduce__(self) -> tuple:
        return self.reduced


def reduce_random(random: typing.Callable[[], float]) -> tuple:
    """For a pickler's ``dispatch_table`` (method wrappers): a ``RandomStream``'s ``random``
    held on its own, as a simulator holds it, pickled where it stands."""
    return (_resumed_random, _stream_parts(random))


def reduce_info(info: Mapping[str, Any]) -> tuple:
    """For a pickler's ``dispatch_table``: a tick's ``info`` (a ``types.MappingProxyType``, which
    pickle refuses) as a simulator keeps it (Gymnasium's adapter holds its goal events' and the
    outcomes of its transitions), ``NO_INFO`` unpickled as itself: a simulator tells it by identity."""
    return (_no_info, ()) if info is NO_INFO else (_read_only, (dict(info),))


def _no_info() -> Mapping[str, Any]:
    return NO_INFO


def _read_only(items: dict[str, Any]) -> Mapping[str, Any]:
    return types.MappingProxyType(items)
