"""Contexts, their activation, adapted methods and `proceed`: the core of the COP runtime.

How a call is dispatched, and why it is cheap:

* Each adapted (target, method) pair has a `_Slot` holding the variations that contexts associate
  with it. The slot installs its dispatcher on the target (class attribute or instance
  `__dict__` entry) only while at least one of those contexts is active somewhere (globally or in
  some thread's or task's `with` block), and puts the original attribute back otherwise; it
  counts those live contexts, so an activation costs the same however many contexts adapt the
  method. With nothing active, a call is the plain call.
* The dispatcher caches the resolved chain (the ordered variation functions, then the base) keyed
  by a global version, bumped on every activation or adaptation change, and by the current
  `with` extent. A hit costs a tuple unpack and two comparisons.
* `proceed` finds where it is from a per-thread stack of frames; each call level pushes one
  tuple and pops it in a `finally`, so an exception never leaves the stack or the chain changed.

Activations made with `with ctx:` live in a `contextvars` chain of `_Extent` nodes, so they are
seen only by the thread or asyncio task that entered the block (and by tasks it starts while the
block is open). When the block ends its node is closed: a task that outlived the block no
longer sees the activation.
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from contextvars import ContextVar
from dataclasses import dataclass
from types import FunctionType, MethodType
from typing import Any

from autocop_cli.cop.errors import CopError
from autocop_cli.cop.policies import ActivationAgePolicy, ActiveContext, Policy
from autocop_cli.cop.traits import Trait, as_trait

_lock = threading.RLock()  # guards every mutation; dispatch on a cache hit takes no lock
_version = 0  # bumped on every change that can alter a resolved chain
_clock = 0  # activation stamps: a larger stamp is a younger activation
_policy: Policy = ActivationAgePolicy()
_globally_active: dict[Context, None] = {}
_slots: dict[tuple[int, str], _Slot] = {}  # (id(target), method name) -> slot

_EXTENT: ContextVar[_Extent | None] = ContextVar("autocop_cop_extent", default=None)
_current_extent = _EXTENT.get

_ABSENT = object()
_IMMUTABLE_TYPE = 1 << 8  # Py_TPFLAGS_IMMUTABLETYPE: built-in and extension classes


class _Calls(threading.local):
    """Per-thread stack of (chain, index, object, args, kwargs) frames read by `proceed`."""

    def __init__(self) -> None:
        self.stack: list[tuple] = []


_calls = _Calls()


@dataclass(frozen=True, slots=True)
class ChainLink:
    """One step of a resolved chain: a variation (`context` set) or the base method (`None`)."""

    context: Context | None
    function: Callable[..., Any]


class _Extent:
    """One open `with ctx:` block in the current thread or task, linked to the enclosing one."""

    __slots__ = ("context", "stamp", "parent", "open")

    def __init__(self, context: Context, stamp: int, parent: _Extent | None) -> None:
        self.context = context
        self.stamp = stamp
        self.parent = parent
        self.open = True


class Context:
    """A first-class context: while active, the variations associated with it are in force.

    ``Context("Context_60_0_1", state=(60, 0, 1))`` keeps the keyword arguments in `metadata`.
    `activate()` / `deactivate()` count: only the first activation and the last deactivation
    have an effect. ``with ctx:`` activates it for the dynamic extent of the block, seen only by
    the current thread or asyncio task. Contexts compare by identity.
    """

    __slots__ = ("name", "metadata", "_count", "_stamp", "_open_extents", "_adapted", "__weakref__")

    def __init__(self, name: str, **metadata: Any) -> None:
        if not isinstance(name, str) or not name:
            raise CopError(f"a context name must be a non-empty string, got {name!r}")
        self.name = name
        self.metadata = metadata
        self._count = 0  # global activations in force
        self._stamp = 0  # when the global activation began
        self._open_extents = 0  # open `with` blocks in all threads and tasks
        self._adapted: dict[_Slot, None] = {}

    def __repr__(self) -> str:
        return f"Context({self.name!r})"

    @property
    def is_active(self) -> bool:
        """Active globally or in an enclosing `with` block of the current thread or task."""
        return _is_active_in(self, _current_extent())

    def activate(self) -> None:
        """Activate globally (all threads); nested calls count and need as many `deactivate()`."""
        global _clock, _version
        with _lock:
            self._count += 1
            if self._count == 1:
                _clock += 1
                self._stamp = _clock
                _globally_active[self] = None
                if not self._open_extents:
                    self._count_live(1)
                _version += 1

    def deactivate(self) -> None:
        """Undo one `activate()`; the last one withdraws the variations. Unpaired: `CopError`."""
        global _version
        with _lock:
            if not self._count:
                hint = (
                    " globally; its activation by a `with` block ends with the block"
                    if self.is_active
                    else "; every deactivate() must pair with an earlier activate()"
                )
                raise CopError(f"cannot deactivate context {self.name!r}: it is not active{hint}")
            self._count -= 1
            if not self._count:
                del _globally_active[self]
                if not self._open_extents:
                    self._count_live(-1)
                _version += 1

    def __enter__(self) -> Context:
        global _clock, _version
        with _lock:
            _clock += 1
            node = _Extent(self, _clock, _current_extent())
            self._open_extents += 1
            if self._open_extents == 1 and not self._count:
                self._count_live(1)
            _version += 1
        _EXTENT.set(node)
        return self

    def __exit__(self, *exc_info: object) -> None:
        global _version
        node = _current_extent()
        if node is None or node.context is not self or not node.open:
            raise CopError(
                f"`with` block of context {self.name!r} ended out of order (blocks must nest)"
            )
        _EXTENT.set(node.parent)
        with _lock:
            node.open = False
            self._open_extents -= 1
            if not self._open_extents and not self._count:
                self._count_live(-1)
            _version += 1

    def adapt(self, target: object, trait: Trait | type[Trait]) -> None:
        """Associate `trait` with `target` (an object, or a class: all its instances).

        The variation is in force only while this context is active. Each trait method may
        replace an existing method (reachable with `proceed()`) or add a new one. Adapting a
        method this context already adapts on `target` raises `CopError`, and nothing changes.
        """
        global _version
        trait = as_trait(trait)
        _check_target(target, trait)
        with _lock:
            for name in trait.methods:
                slot = _slots.get((id(target), name))
                if slot is not None and self in slot.entries:
                    raise CopError(
                        f"context {self.name!r} already adapts {slot.label}: a context can adapt "
                        f"a method once (unadapt the earlier trait first)"
                    )
            for name, function in trait.methods.items():
                slot = _slots.get((id(target), name))
                if slot is None:
                    slot = _slots[(id(target), name)] = _Slot(target, name)
                slot.entries[self] = function
                self._adapted[slot] = None
                if self._count or self._open_extents:
                    slot.live += 1
                slot.update_installation()
            _version += 1

    def unadapt(self, target: object, trait: Trait | type[Trait]) -> None:
        """Withdraw the association made by `adapt(target, trait)` (for instance on hot reload)."""
        global _version
        trait = as_trait(trait)
        with _lock:
            found = []
            for name, function in trait.methods.items():
                slot = _slots.get((id(target), name))
                if slot is not None and slot.entries.get(self) is function:
                    found.append(slot)
            if not found:
                raise CopError(
                    f"context {self.name!r} has no adaptation of {_describe(target)} by {trait!r}"
                )
            for slot in found:
                del slot.entries[self]
                del self._adapted[slot]
                if self._count or self._open_extents:
                    slot.live -= 1
                slot.update_installation()
                if not slot.entries:
                    del _slots[(id(slot.target), slot.name)]
            _version += 1

    def _count_live(self, change: int) -> None:
        """This context became active somewhere (+1) or inactive everywhere (-1): each method it
        adapts counts its live contexts, so activation costs the same however many adapt it."""
        for slot in self._adapted:
            slot.live += change
            slot.update_installation()


class _Missing:
    """The base of a method a trait adds to an object that does not define it."""

    __slots__ = ("label",)

    def __init__(self, label: str) -> None:
        self.label = label

    def __call__(self, obj: object, *args: object, **kwargs: object) -> None:
        if _calls.stack[-1][1]:  # reached through proceed(), not called directly
            raise CopError(
                f"proceed() from the last variation of {self.label}: there is no base method "
                f"(the trait adds it to an object that does not define it)"
            )
        raise AttributeError(f"{self.label} is not defined and no variation of it is active here")


class _BaseEnd:
    """The end of every chain: `proceed()` reaches it only when called from the base method."""

    __slots__ = ("label",)

    def __init__(self, label: str) -> None:
        self.label = label

    def __call__(self, obj: object, *args: object, **kwargs: object) -> None:
        raise CopError(f"proceed() called from the base method of {self.label}")


class _Slot:
    """The variations of one method of one target, and the dispatcher that runs them."""

    __slots__ = (
        "target", "name", "is_class", "label", "entries", "live", "dispatcher", "installed_value",
        "had_own", "original", "cache", "end",
    )  # fmt: skip

    def __init__(self, target: object, name: str) -> None:
        self.target = target
        self.name = name
        self.is_class = isinstance(target, type)
        self.label = f"{_describe(target)}.{name}"
        self.entries: dict[Context, FunctionType] = {}
        self.live = 0  # entries whose context is active somewhere (globally or in a block)
        self.dispatcher = _make_dispatcher(self)
        self.installed_value: object = None  # what sits on the target while installed
        self.had_own = False
        self.original: object = None
        self.cache: tuple = (-1, None, ())
        self.end = _BaseEnd(self.label)

    def update_installation(self) -> None:
        live = self.live > 0
        if live and self.installed_value is None:
            self._install()
        elif not live and self.installed_value is not None:
            self._uninstall()

    def _install(self) -> None:
        target, name = self.target, self.name
        if self.is_class:
            own = target.__dict__
            self.had_own = name in own
            self.original = own.get(name)
            self.installed_value = self.dispatcher
            setattr(target, name, self.dispatcher)
        else:
            # Written into __dict__ directly: a custom or frozen __setattr__ is not involved.
            own = target.__dict__
            self.had_own = name in own
            self.original = own.get(name)
            self.installed_value = MethodType(self.dispatcher, target)
            own[name] = self.installed_value

    def _uninstall(self) -> None:
        target, name = self.target, self.name
        # If the user replaced the attribute meanwhile, their value stays.
        if target.__dict__.get(name) is self.installed_value:
            if self.had_own and self.is_class:
                setattr(target, name, self.original)
            elif self.had_own:
                target.__dict__[name] = self.original
            elif self.is_class:
                delattr(target, name)
            else:
                del target.__dict__[name]
        self.installed_value = None
        self.had_own = False
        self.original = None

    def ordered(self, view: dict[Context, list[int]]) -> list[ActiveContext]:
        """The active contexts adapting this method, in the order the policy runs them."""
        candidates = [
            ActiveContext(ctx, _clock - view[ctx][0], view[ctx][1])
            for ctx in self.entries
            if ctx in view
        ]
        if not candidates:
            return candidates
        ordered = list(_policy.order(self.label, candidates))
        if len(ordered) != len(candidates) or {r.context for r in ordered} != {
            r.context for r in candidates
        }:
            raise CopError(f"policy {_policy!r} did not return a permutation for {self.label}")
        return ordered

    def refresh(self, extent: _Extent | None) -> tuple:
        """Resolve and cache the chain of functions to call for the current extent."""
        with _lock:
            version = _version
            entries = self.entries
            # The common cases need no order and no view: one context adapts the method, or
            # (generated adaptations all adapt `option`) only global activations are in force.
            live: list[Context] | None = None
            if extent is None:
                live = [ctx for ctx in _globally_active if ctx in entries]
            elif len(entries) == 1:
                live = [ctx for ctx in entries if _is_active_in(ctx, extent)]
            if live is not None and len(live) < 2:
                functions = [entries[ctx] for ctx in live]
            else:
                functions = [entries[r.context] for r in self.ordered(_view(extent))]
            functions.append(self._base_call())
            functions.append(self.end)  # so that proceed() needs no bounds check
            chain = tuple(functions)
            self.cache = (version, extent, chain)
        return chain

    def own_base(self) -> object:
        """The target's own attribute under the dispatcher, or `_ABSENT`."""
        if self.installed_value is not None:
            return self.original if self.had_own else _ABSENT
        return self.target.__dict__.get(self.name, _ABSENT)

    def _base_call(self) -> Callable[..., Any]:
        """The base as a function of (obj, *args, **kwargs)."""
        own = self.own_base()
        if own is not _ABSENT:
            if self.is_class:
                return _as_call(own)
            return lambda obj, *args, **kwargs: own(*args, **kwargs)  # an instance attribute
        mro = self.target.__mro__[1:] if self.is_class else type(self.target).__mro__
        inherited = _lookup(mro, self.name)
        if inherited is _ABSENT:
            return _Missing(self.label)
        return _as_call(inherited)


def _make_dispatcher(slot: _Slot) -> FunctionType:
    def dispatch(self, *args, **kwargs):
        version, extent, chain = slot.cache
        current = _current_extent()
        if version != _version or extent is not current:
            chain = slot.refresh(current)
        stack = _calls.stack
        stack.append((chain, 0, self, args, kwargs))
        try:
            if kwargs:
                return chain[0](self, *args, **kwargs)
            return chain[0](self, *args)  # a call without a dict to copy is faster
        finally:
            stack.pop()

    dispatch.__name__ = slot.name
    dispatch.__qualname__ = slot.label
    return dispatch


def proceed(*args: Any, **kwargs: Any) -> Any:
    """Inside a variation: call the next variation of the method, finally the base method.

    Without arguments it passes on the arguments the current variation received. Called outside
    a variation, from a base method, or past the last variation of a method that has no base, it
    raises `CopError`.
    """
    stack = _calls.stack
    if not stack:
        raise CopError("proceed() called outside a behavioral variation")
    chain, index, obj, current_args, current_kwargs = stack[-1]
    index += 1
    if not (args or kwargs):
        args, kwargs = current_args, current_kwargs
    stack.append((chain, index, obj, args, kwargs))
    try:
        if kwargs:
            return chain[index](obj, *args, **kwargs)
        return chain[index](obj, *args)
    finally:
        stack.pop()


def _is_active_in(context: Context, extent: _Extent | None) -> bool:
    if context._count:
        return True
    while extent is not None:
        if extent.context is context and extent.open:
            return True
        extent = extent.parent
    return False


def _view(extent: _Extent | None) -> dict[Context, list[int]]:
    """Contexts active here -> [stamp when their activation here began, activation count]."""
    view = {ctx: [ctx._stamp, ctx._count] for ctx in _globally_active}
    node = extent
    while node is not None:
        if node.open:
            record = view.get(node.context)
            if record is None:
                view[node.context] = [node.stamp, 1]
            else:
                record[0] = min(record[0], node.stamp)
                record[1] += 1
        node = node.parent
    return view


def active_contexts() -> list[ActiveContext]:
    """The contexts active in the current thread or task, youngest activation first."""
    with _lock:
        view = _view(_current_extent())
        return [
            ActiveContext(ctx, _clock - stamp, count)
            for ctx, (stamp, count) in sorted(view.items(), key=lambda item: -item[1][0])
        ]


def resolved_chain(target: object, method_name: str) -> list[ChainLink]:
    """What a call of `target.method_name()` would run here, in order, ending with the base.

    Instance variations come first, then those of its class and of the class's parents, each
    level ordered by the policy. The list has no base link when the method has no base.
    """
    with _lock:
        view = _view(_current_extent())
        links: list[ChainLink] = []
        if isinstance(target, type):
            mro = target.__mro__
        else:
            if _level_links(target, method_name, view, links):
                return links
            mro = type(target).__mro__
        for klass in mro:
            if _level_links(klass, method_name, view, links):
                break
        return links


def _level_links(target: object, name: str, view: dict, links: list[ChainLink]) -> bool:
    """Append the links one target contributes; True when it ends the chain with its own base."""
    slot = _slots.get((id(target), name))
    if slot is not None:
        links.extend(ChainLink(r.context, slot.entries[r.context]) for r in slot.ordered(view))
        own = slot.own_base()
    else:
        own = getattr(target, "__dict__", {}).get(name, _ABSENT)
    if own is _ABSENT:
        return False
    links.append(ChainLink(None, own))
    return True


def set_policy(policy: Policy) -> Policy:
    """Make `policy` order the variations from now on; returns the previous policy."""
    global _policy, _version
    if not callable(getattr(policy, "order", None)):
        raise CopError(f"a policy needs an order(method, candidates) method, got {policy!r}")
    with _lock:
        previous, _policy = _policy, policy
        _version += 1
    return previous


def get_policy() -> Policy:
    """The policy in force."""
    return _policy


def _lookup(mro: tuple[type, ...], name: str) -> object:
    for klass in mro:
        value = klass.__dict__.get(name, _ABSENT)
        if value is not _ABSENT:
            return value
    return _ABSENT


def _as_call(attribute: object) -> Callable[..., Any]:
    """A class attribute as a function of (obj, *args, **kwargs), bound the usual way."""
    if type(attribute) is FunctionType:
        return attribute
    get = getattr(type(attribute), "__get__", None)
    if get is None:
        return lambda obj, *args, **kwargs: attribute(*args, **kwargs)
    return lambda obj, *args, **kwargs: get(attribute, obj, type(obj))(*args, **kwargs)


def _check_target(target: object, trait: Trait) -> None:
    if isinstance(target, type):
        if target.__flags__ & _IMMUTABLE_TYPE:
            raise CopError(f"cannot adapt built-in class {_describe(target)}: it is immutable")
        for name in trait.methods:
            existing = _lookup(target.__mro__, name)
            if isinstance(existing, (staticmethod, classmethod)) or hasattr(
                type(existing), "__set__"
            ):
                raise CopError(
                    f"cannot adapt {_describe(target)}.{name}: it is a "
                    f"{type(existing).__name__}; only instance methods can be adapted"
                )
        return
    if not isinstance(getattr(target, "__dict__", None), dict):
        raise CopError(
            f"cannot adapt {_describe(target)}: it has no __dict__ (adapt its class instead)"
        )
    for name in trait.methods:
        existing = _lookup(type(target).__mro__, name)
        if hasattr(type(existing), "__set__"):
            raise CopError(
                f"cannot adapt {_describe(target)}.{name}: the class defines it as a "
                f"{type(existing).__name__}, which an instance variation cannot shadow"
            )


def _describe(target: object) -> str:
    """`Agent` for a class, `<Agent object>` for an instance (without `f.<locals>.` prefixes)."""
    if isinstance(target, type):
        return _class_name(target)
    return f"<{_class_name(type(target))} object>"


def _class_name(cls: type) -> str:
    return cls.__qualname__.rsplit("<locals>.", 1)[-1]
