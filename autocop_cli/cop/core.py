"""Contexts, their activation, adapted methods and `proceed`: the core of the COP runtime.

How a call is dispatched, and why it is cheap:

* Each adapted (target, method) pair has a `_Slot` holding the variations that contexts associate
  with it. The slot installs its dispatcher on the target (class attribute or instance
  `__dict__` entry) only while at least one of those contexts is active somewhere (globally or in
  some thread's or task's `with` block), and puts the original attribute back otherwise; it
  counts those live contexts, so an activation costs the same however many contexts adapt the
  method. With nothing active, a call is the plain call.
* A slot memoises its resolved chains (the ordered variation functions, then the base) by the
  tuple of its contexts active at the call, youngest first: the policy runs once per set of
  active contexts, not once per activation. An activation, a `with` block or an adaptation
  changes only the slots of the context concerned; other methods keep their chains.
* While no `with` block of a slot's contexts is open anywhere, the chain of every call is the
  slot's `in_force`, which an activation or deactivation sets from the memo: the dispatcher
  reads one attribute. Otherwise (or before the chain is memoised) it keeps the last chain with
  the slot's `version` and the `with` extent it was resolved for; a miss resolves the key from
  immutable snapshots, and takes the lock to build a chain the memo lacks or to set `in_force`.
* Whoever changes the runtime's state holds the token (`_Token`), taken by one atomic bytecode.
  A context alone on its method of one object (the control loop's activate, `option()`,
  deactivate, or a `with` block) takes only the token: nothing else adapting the method is
  active anywhere, so the activation counts the context, puts the dispatcher and the memoised
  chain in place, and gives the token back, without the lock, merging keys or bumping versions.
  Every other change takes the lock, then the token. A reader never sees a half-made change:
  what it reads (`in_force`, `cache`, the target's attribute) is replaced by one store each,
  and a missing chain sends it to the locked path.
* `proceed` finds where it is from a per-thread stack of frames: each dispatched call pushes one
  and pops it in a `finally`; `proceed` moves the frame on to the next link while that runs and
  back in a `finally`, so an exception never leaves the stack or the chain changed.
* A chain is ``(direct, first link, ..., base, end)``. ``direct`` is the first link when that is
  a variation marked `without_proceed` (as generated adaptations' `option()` is), else None: the
  dispatcher calls it directly, without the frame (finding the thread's stack, making and
  pushing a frame, popping it), which costs more than the rest of the call.

Activations made with `with ctx:` live in a `contextvars` chain of `_Extent` nodes, so they are
seen only by the thread or asyncio task that entered the block (and by tasks it starts while the
block is open). When the block ends its node is closed: a task that outlived the block no
longer sees the activation. The end does not reset the context variable (its start's
`ContextVar.set` is the dearest step of a block): the closed node stays current until the next
block, which goes under the innermost open node; readers skip closed nodes.

A policy's order is memoised per tuple of active contexts: it must depend on the candidates'
order of age and on the contexts (their metadata), not on the age values or counts alone. The
base under a variation is looked up again whenever the dispatcher is put in place, so a method
replaced on the target or its classes while nothing adapting it is active is seen.
"""

from __future__ import annotations

import functools
import sys
import threading
import time
import weakref
from collections.abc import Callable
from contextvars import ContextVar
from dataclasses import dataclass
from types import CodeType, FunctionType, MethodType
from typing import Any

from autocop_cli.cop.errors import CopError
from autocop_cli.cop.policies import ActivationAgePolicy, ActiveContext, Policy
from autocop_cli.cop.traits import Trait, as_trait


class _Token:
    """The right to change the runtime's state: held by one thread at a time.

    Whoever holds it is the only writer. `free` is set while nobody holds it; taking it is
    ``del _token.free``, one bytecode, which the GIL makes atomic: of two threads, one deletes
    the attribute and the other gets `AttributeError`. It costs a fraction of a lock's acquire
    and release (two C calls), so the short paths of `Context.activate`, `deactivate` and a
    `with` block take it and nothing else; one that finds it taken takes the locked path.
    Every other change takes `_lock` first and then the token (`_take`), waiting while a short
    path holds it. While a short path holds it, no user code runs and no object the garbage
    collector tracks is made (a collection could run a finalizer), and no function is called
    (the interpreter runs signal handlers and switches threads only at calls and loops): nothing
    this thread does then can wait for the token it holds. A short path gives it back in a
    `finally`.

    Without the GIL (a free-threaded CPython, ``python3.13t``, ``sys._is_gil_enabled()`` false
    when this module is imported) other threads run beside a short path, not only at its calls,
    and would see it half done: there the token is never free, every short path finds it taken
    and takes the locked path, whose changes other threads may see half made under the GIL too
    (they call functions), and `_lock` alone orders the changes.
    """

    __slots__ = ("free",)


# Whether the short paths may run: the GIL was on when the runtime was imported. (A build without
# it may turn it on later, when an extension that needs it is imported; never off again.)
_SHORT_PATHS = getattr(sys, "_is_gil_enabled", lambda: True)()
_token = _Token()
if _SHORT_PATHS:
    _token.free = True
_lock = threading.RLock()  # orders the changes that are not short paths; reentrant (policies)
_acquire, _release = _lock.acquire, _lock.release
_lock_depth = 0  # how deep the thread holding `_lock` is in it (it takes the token once)
_clock = 0  # activation stamps: a larger stamp is a younger activation
_policy: Policy = ActivationAgePolicy()
# Contexts activated globally, a superset of those active now: activate()'s short path puts
# its context in and deactivate()'s leaves it (a store of an existing key, instead of a
# deletion and an insertion that make the dict grow and rebuild every few rounds). An entry
# with no count is inactive; `_view` and `unadapt` drop those, and a context the short path
# leaves is one its slot holds anyway.
_globally_active: dict[Context, None] = {}
_slots: dict[tuple[int, str], _Slot] = {}  # (id(target), method name) -> slot

_EXTENT: ContextVar[_Extent | None] = ContextVar("autocop_cop_extent", default=None)
_current_extent = _EXTENT.get

_ABSENT = object()
_ANY_EXTENT = object()  # a key that holds in every extent (no `with` block of the entries is open)
_IMMUTABLE_TYPE = 1 << 8  # Py_TPFLAGS_IMMUTABLETYPE: built-in and extension classes
_MEMO_LIMIT = 4096  # chains memoised per method (beyond two per context) before it starts again
_VARIADIC = 0x04 | 0x08  # CO_VARARGS | CO_VARKEYWORDS
_MAX_FIXED = 4  # parameters (the object included) up to which a dispatcher has the method's own
_UNSHARING_KEY = object()  # a key that is not a string: see `_unshare`
_MANAGED_DICT = 1 << 4  # Py_TPFLAGS_MANAGED_DICT: instances whose dicts may share a key table
_FIRST = 1  # the index of a chain's first link (chain[0] is the link called without a frame, or None)
_WITHOUT_PROCEED = "__cop_without_proceed__"  # the attribute `without_proceed` sets on a function
_marked_codes: weakref.WeakSet = weakref.WeakSet()  # their code, for the error of a promise broken


# `_calls.stack`: this thread's stack of [chain, index, object, args, kwargs] frames, one per
# dispatched call of a chain whose first link may call `proceed` (kwargs None from a dispatcher of
# the method's own parameters); `proceed` runs the link after `index` and moves the frame there
# while it runs.
# A plain `threading.local`, whose attributes are read from the thread's dict directly (those of
# a subclass are looked up on its type first, at every call and every `proceed`); a thread's
# first dispatched call makes its stack.
_calls = threading.local()


def _new_stack() -> list[list]:
    """This thread's stack of frames, made by its first dispatched call."""
    stack = _calls.stack = []
    return stack


def _take() -> None:
    """Take `_lock`, then the token (once however deep this thread is in `_lock`), waiting
    for a short path that holds it to finish."""
    global _lock_depth
    _acquire()
    try:
        while _SHORT_PATHS and not _lock_depth:
            try:
                del _token.free
                break
            except AttributeError:  # a short path holds it for a few bytecodes: let it run
                time.sleep(0)
    except BaseException:
        _release()
        raise
    _lock_depth += 1


def _give() -> None:
    """Undo one `_take()`."""
    global _lock_depth
    _lock_depth -= 1
    if _SHORT_PATHS and not _lock_depth:
        _token.free = True
    _release()


class _Exclusive:
    """``with _exclusive:``: `_take()` and `_give()` around a block."""

    __slots__ = ()

    def __enter__(self) -> None:
        _take()

    def __exit__(self, exc_type: object, exc: object, traceback: object) -> None:
        _give()


_exclusive = _Exclusive()


@dataclass(frozen=True, slots=True)
class ChainLink:
    """One step of a resolved chain: a variation (`context` set) or the base method (`None`)."""

    context: Context | None
    function: Callable[..., Any]


class _Extent:
    """One `with ctx:` block in the current thread or task, linked to the enclosing one.

    `Context.__enter__` makes it (a class without `__init__`: its call costs less than
    `object.__new__` called by name) and stamps it when the block is counted. The block's end
    closes it, setting `context` to None, and leaves it the current extent (a `ContextVar.set`
    costs more than the rest of the end): readers skip closed nodes, and the next block is made
    the child of the innermost open one.
    """

    __slots__ = ("context", "stamp", "parent")


class Context:
    """A first-class context: while active, the variations associated with it are in force.

    ``Context("Context_60_0_1", state=(60, 0, 1))`` keeps the keyword arguments in `metadata`.
    `activate()` / `deactivate()` count: only the first activation and the last deactivation
    have an effect. ``with ctx:`` activates it for the dynamic extent of the block, seen only by
    the current thread or asyncio task. Contexts compare by identity.
    """

    __slots__ = (
        "name", "metadata", "_count", "_stamp", "_open_extents", "_adapted", "_solo", "_alone",
        "__weakref__",
    )  # fmt: skip

    def __init__(self, name: str, **metadata: Any) -> None:
        if not isinstance(name, str) or not name:
            raise CopError(f"a context name must be a non-empty string, got {name!r}")
        self.name = name
        self.metadata = metadata
        self._count = 0  # global activations in force
        self._stamp = 0  # when the global activation began
        self._open_extents = 0  # open `with` blocks in all threads and tasks
        self._adapted: dict[_Slot, None] = {}
        # The one slot this context adapts when it adapts one method of one object (as generated
        # adaptations do): activate(), deactivate() and `with` take a short path for it.
        self._solo: _Slot | None = None
        self._alone = (self,)  # the slots' key while this context alone is active

    def __repr__(self) -> str:
        return f"Context({self.name!r})"

    @property
    def is_active(self) -> bool:
        """Active globally or in an enclosing `with` block of the current thread or task."""
        return _is_active_in(self, _current_extent())

    def activate(self) -> None:
        """Activate globally (all threads); nested calls count and need as many `deactivate()`."""
        global _clock
        slot = self._solo
        if slot is not None:
            # The base the dispatcher goes over, looked up before the token is taken: a class
            # attribute's lookup may run a descriptor, and no user code runs while it is held.
            # (So are the object's `__dict__`, which its first reading makes, and the chain.)
            name, own, memo = slot.name, slot.target.__dict__, slot.memo
            base = slot.base_source
            if base is not _ABSENT:  # (else `_Missing` looks the method up when reached)
                base = getattr(type(slot.target), name, _ABSENT)
            chain = memo.get(self._alone)  # (None: the first call resolves it)
            try:
                del _token.free
            except AttributeError:  # another thread is changing activations: the locked path
                pass
            else:
                try:
                    # The control loop's case: this context alone on its method, first activated,
                    # the base as the memoised chains have it. Nothing else is live on the slot,
                    # so nothing but this context's own state and the slot's say who is active.
                    if (slot is self._solo and not slot.live and base is slot.base_source
                            and memo is slot.memo and name not in own):
                        _clock += 1
                        self._count = 1
                        self._stamp = _clock
                        _globally_active[self] = None
                        slot.live = 1
                        slot.global_key = self._alone
                        slot.in_force = chain
                        own[name] = slot.installed_value = slot.installable
                        return
                finally:
                    _token.free = True
        self._activate_locked()

    def _activate_locked(self) -> None:
        global _clock
        _take()
        try:
            count = self._count
            self._count = count + 1
            if not count:
                _clock += 1
                self._stamp = _clock
                _globally_active[self] = None
                for slot in self._adapted:
                    slot.global_started(self)
        finally:
            _give()

    def deactivate(self) -> None:
        """Undo one `activate()`; the last one withdraws the variations. Unpaired: `CopError`."""
        try:
            del _token.free
        except AttributeError:  # another thread is changing activations: the locked path
            pass
        else:
            try:
                # The reverse of activate()'s short path: the last activation of this context,
                # alone on its method, over no attribute of the target's own.
                slot = self._solo
                if (slot is not None and self._count == 1 and slot.live == 1 and not slot.blocks
                        and slot.original is _ABSENT):
                    self._count = 0  # (it stays in `_globally_active`)
                    slot.live = 0
                    slot.global_key = ()
                    slot.in_force = None
                    own, name = slot.target.__dict__, slot.name
                    if name in own and own[name] is slot.installed_value:  # (else theirs stays)
                        del own[name]
                    slot.installed_value = None
                    return
            finally:
                _token.free = True
        self._deactivate_locked()

    def _deactivate_locked(self) -> None:
        _take()
        try:
            count = self._count
            if not count:
                hint = (
                    " globally; its activation by a `with` block ends with the block"
                    if self.is_active
                    else "; every deactivate() must pair with an earlier activate()"
                )
                raise CopError(f"cannot deactivate context {self.name!r}: it is not active{hint}")
            count = self._count = count - 1
            if not count:
                del _globally_active[self]
                for slot in self._adapted:
                    slot.global_ended(self)
        finally:
            _give()

    def __enter__(self) -> Context:
        global _clock
        parent = _current_extent()
        while parent is not None and parent.context is None:  # (an ended block leaves its node)
            parent = parent.parent
        node = _Extent()  # stamped when the block is counted
        node.context = self
        node.parent = parent
        slot = self._solo
        if slot is not None:
            # activate()'s short path for a block. What it stores is made, and what it reads
            # looked up, before the token is taken (see `_Token`: nothing is made or called
            # while it is held).
            name, own = slot.name, slot.target.__dict__
            base = slot.base_source
            if base is not _ABSENT:  # (else `_Missing` looks the method up when reached)
                base = getattr(type(slot.target), name, _ABSENT)
            version = slot.version + 1
            cache = (version, node, slot.memo.get(self._alone))  # (the chain may not be made yet)
            try:
                del _token.free
            except AttributeError:  # another thread is changing activations: the locked path
                pass
            else:
                try:
                    short = (slot is self._solo and not slot.live and base is slot.base_source
                             and name not in own and slot.version + 1 == version)
                    if short:
                        _clock += 1
                        node.stamp = _clock
                        self._open_extents = 1
                        slot.blocks = 1
                        slot.live = 1
                        # (a call that looked the dispatcher up before the last block closed
                        # may have put the chain of no block there since: blocks matter now)
                        slot.in_force = None
                        slot.version = version
                        if cache[2] is not None:  # the block's chain, for its calls to find
                            slot.cache = cache
                        own[name] = slot.installed_value = slot.installable
                finally:
                    _token.free = True
                if short:
                    _EXTENT.set(node)
                    return self
        _take()
        try:
            _clock += 1
            node.stamp = _clock
            self._open_extents += 1
            became_live = self._open_extents == 1 and not self._count
            for slot in self._adapted:
                slot.block_opened(node, became_live)
        finally:
            _give()
        _EXTENT.set(node)
        return self

    def __exit__(self, exc_type: object, exc: object, traceback: object) -> None:
        node = _current_extent()
        while node is not None and node.context is None:  # blocks ended inside this one
            node = node.parent
        if node is None or node.context is not self:
            while node is not None and node.context is not self:
                node = node.parent
            if node is not None:  # its activation ends with it all the same (nothing else could end it)
                self._close_block(node)
            raise CopError(
                f"`with` block of context {self.name!r} ended out of order (blocks must nest)"
            )
        try:
            del _token.free
        except AttributeError:  # another thread is changing activations: the locked path
            pass
        else:
            try:
                # The reverse of __enter__'s short path: this block was all that was active on
                # the context's one method.
                slot = self._solo
                if (slot is not None and slot.live == 1 and slot.blocks == 1 and not self._count
                        and self._open_extents == 1 and slot.original is _ABSENT):
                    node.context = None  # closed (it may stay current: it keeps nothing alive)
                    self._open_extents = 0
                    slot.blocks = 0
                    slot.version += 1
                    slot.live = 0
                    own, name = slot.target.__dict__, slot.name
                    if name in own and own[name] is slot.installed_value:  # (else theirs stays)
                        del own[name]
                    slot.installed_value = None
                    return
            finally:
                _token.free = True
        self._close_block(node)

    def _close_block(self, node: _Extent) -> None:
        """End the block of ``node`` (the locked path)."""
        _take()
        try:
            node.context = None
            self._open_extents -= 1
            became_idle = not self._open_extents and not self._count
            for slot in self._adapted:
                slot.block_closed(became_idle)
        finally:
            _give()

    def adapt(self, target: object, trait: Trait | type[Trait]) -> None:
        """Associate `trait` with `target` (an object, or a class: all its instances).

        The variation is in force only while this context is active. Each trait method may
        replace an existing method (reachable with `proceed()`) or add a new one. Adapting a
        method this context already adapts on `target` raises `CopError`, and nothing changes.
        """
        trait = as_trait(trait)
        _check_target(target, trait)
        with _exclusive:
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
                    kind = _ClassSlot if isinstance(target, type) else _Slot
                    slot = _slots[(id(target), name)] = kind(target, name)
                slot.entries[self] = function
                self._adapted[slot] = None
                slot.entries_changed(self, function, 1)
            self._solo_changed()

    def unadapt(self, target: object, trait: Trait | type[Trait]) -> None:
        """Withdraw the association made by `adapt(target, trait)` (for instance on hot reload)."""
        trait = as_trait(trait)
        with _exclusive:
            found = []
            for name, function in trait.methods.items():
                slot = _slots.get((id(target), name))
                if slot is not None and slot.entries.get(self) is function:
                    found.append(slot)
            if not found:
                raise CopError(
                    f"context {self.name!r} has no adaptation of {_describe(target)} by {trait!r}"
                )
            if not self._count:  # (an entry deactivate()'s short path left)
                _globally_active.pop(self, None)
            for slot in found:
                function = slot.entries.pop(self)
                del self._adapted[slot]
                slot.entries_changed(self, function, -1)
                if not slot.entries:
                    del _slots[(id(slot.target), slot.name)]
            self._solo_changed()

    def adapts(self, target: object, trait: Trait | type[Trait]) -> bool:
        """Whether `adapt(target, trait)` is in force: this context associates every method of
        `trait` (one at least) with `target` itself (not its class), each by the trait's own
        function. `unadapt(target, trait)` then withdraws it whole. Found without changing
        anything (the loader checks each module's `install` by it)."""
        trait = as_trait(trait)
        with _exclusive:
            return bool(trait.methods) and all(
                (slot := _slots.get((id(target), name))) is not None and slot.entries.get(self) is function
                for name, function in trait.methods.items()
            )

    def _solo_changed(self) -> None:
        """Set `_solo` after the slots this context adapts changed (under the lock)."""
        solo = next(iter(self._adapted)) if len(self._adapted) == 1 else None
        self._solo = None if solo is None or solo.is_class else solo


class _Missing:
    """The base of a method a trait adds to an object that does not define it.

    It looks the method up again when reached, so one defined on the class since the chain was
    made is the base after all."""

    __slots__ = ("slot",)

    def __init__(self, slot: _Slot) -> None:
        self.slot = slot

    def __call__(self, obj: object, *args: object, **kwargs: object) -> Any:
        inherited = self.slot.inherited()
        if inherited is not _ABSENT:
            return _as_call(inherited)(obj, *args, **kwargs)
        label = self.slot.label
        if _calls.stack[-1][1] != _FIRST:  # reached through proceed(), not called directly
            raise CopError(
                f"proceed() from the last variation of {label}: there is no base method "
                f"(the trait adds it to an object that does not define it)"
            )
        raise AttributeError(f"{label} is not defined and no variation of it is active here")


class _BaseEnd:
    """The end of every chain: `proceed()` reaches it only when called from the base method."""

    __slots__ = ("label",)

    def __init__(self, label: str) -> None:
        self.label = label

    def __call__(self, obj: object, *args: object, **kwargs: object) -> None:
        raise CopError(f"proceed() called from the base method of {self.label}")


class _Slot:
    """The variations of one method of one target, and the dispatcher that runs them (this
    class for an object, `_ClassSlot` for a class).

    Mutated under the lock only. `global_key`, `in_force`, `memo` and `cache` are replaced rather
    than changed in place (the memo excepted, which only grows), so a dispatcher reads them
    without the lock; `version` tells a dispatcher that what it resolved meanwhile is stale.
    """

    __slots__ = (
        "target", "name", "is_class", "label", "entries", "live", "global_key", "blocks",
        "in_force", "version", "cache", "memo", "base_source", "signatures", "signature",
        "dispatcher", "installable", "installed_value", "original", "end",
    )  # fmt: skip

    def __init__(self, target: object, name: str) -> None:
        self.target = target
        self.name = name
        self.is_class = isinstance(target, type)
        self.label = f"{_describe(target)}.{name}"
        self.entries: dict[Context, FunctionType] = {}
        self.live = 0  # entries whose context is active somewhere (globally or in a block)
        self.global_key: tuple[Context, ...] = ()  # globally active entries, youngest first
        self.blocks = 0  # open `with` blocks of entries, in all threads and tasks
        # The chain of every call while no `with` block of the entries is open anywhere, when
        # memoised; else None, and a call looks in `cache`, then resolves.
        self.in_force: tuple | None = None
        # Bumped on every change of what a call may resolve to while a `with` block of the
        # entries is open, when one opens or closes, and when the memo is forgotten: `cache`
        # entries are checked against it. (While no block is open none is stored with the
        # version in force, so a global (de)activation then needs no bump.)
        self.version = 0
        self.cache: tuple = (-1, None, ())  # (version, the extent it holds in, chain)
        self.memo: dict[tuple[Context, ...], tuple] = {}  # active entries -> chain
        self.base_source: object = _ABSENT  # what the memoised chains' base was made from
        self.signatures: dict[tuple[str, ...] | None, int] = {}  # of the entries, counted
        self.signature: tuple[str, ...] | None = None  # the dispatcher's parameters, if fixed
        self.dispatcher: FunctionType | None = None
        self.installable: object = None  # what sits on the target while installed
        self.installed_value: object = None
        self.original: object = _ABSENT  # the target's own attribute under the dispatcher
        self.end = _BaseEnd(self.label)
        if not self.is_class:
            _unshare(target)

    # --- changes (under the lock) ------------------------------------------------------------

    def global_started(self, context: Context) -> None:
        if not self.live:  # the control loop's case, kept short: `context` alone, nowhere else
            self.live = 1
            key = self.global_key = (context,)
            self._install()
            self.in_force = self.memo.get(key)  # the next call finds its chain
            return
        key = self.global_key = (context,) + self.global_key
        if not context._open_extents:  # it becomes active somewhere only now
            self.live += 1
        if self.blocks:
            self.version += 1
        else:  # only global activations matter: the next call finds its chain
            self.in_force = self.memo.get(key)

    def global_ended(self, context: Context) -> None:
        if self.live == 1 and not context._open_extents:  # `context` was alone: none is left
            self.live = 0
            self.global_key = ()
            self._uninstall()
            self.in_force = None  # (a dispatcher kept somewhere and called resolves)
            return
        key = self.global_key
        at = key.index(context)
        key = self.global_key = key[:at] + key[at + 1 :]
        if not context._open_extents:  # it is active nowhere now
            self.live -= 1
        if self.blocks:
            self.version += 1
        else:
            self.in_force = self.memo.get(key)

    def block_opened(self, node: _Extent, became_live: bool) -> None:
        blocks = self.blocks = self.blocks + 1
        self.in_force = None  # the chain depends on the extent of the call now
        version = self.version = self.version + 1
        if became_live:
            self.live += 1
            if self.installed_value is None:
                self._install()
        if blocks == 1 and not self.global_key:  # in `node`, its context alone is active
            chain = self.memo.get((node.context,))
            if chain is not None:
                self.cache = (version, node, chain)

    def block_closed(self, became_idle: bool) -> None:
        blocks = self.blocks = self.blocks - 1
        self.version += 1
        if became_idle:
            self.live -= 1
            if not self.live:
                self._uninstall()
                return  # (`in_force` is None since a block opened)
        if not blocks:
            self.in_force = self.memo.get(self.global_key)

    def entries_changed(self, context: Context, function: FunctionType, change: int) -> None:
        """`context` was added to (+1) or removed from (-1) the entries, with `function`."""
        self._forget_chains()
        signature = _signature(function)
        self.signatures[signature] = self.signatures.get(signature, 0) + change
        if not self.signatures[signature]:
            del self.signatures[signature]
        if context._count:  # globally active: in the key, youngest first
            others = [ctx for ctx in self.global_key if ctx is not context]
            if change > 0:
                others.append(context)
            self.global_key = tuple(sorted(others, key=lambda ctx: -ctx._stamp))
        self.blocks += change * context._open_extents
        self._choose_dispatcher()
        if context._count or context._open_extents:
            self._count_live(change)

    def policy_changed(self) -> None:
        self._forget_chains()

    def base_changed(self) -> None:
        """A class under this target now has or lacks a dispatcher of the same method."""
        self._forget_chains()

    def _forget_chains(self) -> None:
        """The memoised chains no longer hold (the variations, the policy or the base changed)."""
        self.memo = {}
        self.in_force = None
        self.version += 1

    def _count_live(self, change: int) -> None:
        self.live += change
        if self.live and self.installed_value is None:
            self._install()
        elif not self.live and self.installed_value is not None:
            self._uninstall()

    def _choose_dispatcher(self) -> None:
        """Make the dispatcher for the current variations and base, and put it in place."""
        # One signature shared by every variation (and the base, if any), or the general one.
        signature = next(iter(self.signatures)) if len(self.signatures) == 1 else None
        if self.base_source is not _ABSENT and _signature(self.base_source) != signature:
            signature = None
        if self.dispatcher is not None and self.signature == signature:
            return
        self.signature = signature
        dispatcher = self.dispatcher = _make_dispatcher(self, signature)
        self.installable = dispatcher if self.is_class else MethodType(dispatcher, self.target)
        # In place already: replace it (unless the user replaced it meanwhile: theirs stays).
        installed = self.installed_value
        if installed is not None and self.target.__dict__.get(self.name) is installed:
            self.installed_value = self.installable
            if self.is_class:
                setattr(self.target, self.name, self.installable)
            else:
                self.target.__dict__[self.name] = self.installable

    def _install(self) -> None:
        """Put the dispatcher in the instance's `__dict__`, over its own attribute if any
        (written directly: a custom or frozen `__setattr__` is not involved)."""
        own = self.target.__dict__
        source = self.original = own.get(self.name, _ABSENT)
        if source is _ABSENT and self.base_source is not _ABSENT:  # (else `_Missing` looks)
            source = getattr(type(self.target), self.name, _ABSENT)  # a lookup the type caches
        if source is not self.base_source:  # the base changed while nothing was active
            self._base_is(source)
        own[self.name] = self.installed_value = self.installable

    def _uninstall(self) -> None:
        own = self.target.__dict__
        if own.get(self.name) is self.installed_value:  # (if the user replaced it, theirs stays)
            if self.original is _ABSENT:
                del own[self.name]
            else:
                own[self.name] = self.original
        self.installed_value = None
        self.original = _ABSENT

    def _base_is(self, source: object) -> None:
        self.base_source = source
        self._forget_chains()
        self._choose_dispatcher()

    # --- resolution --------------------------------------------------------------------------

    def resolve(self) -> tuple:
        """The chain for a call here, memoised by the active entries; put in `in_force` when
        no `with` block matters, else cached with the extent for the next call here."""
        version = self.version  # read first: a change made meanwhile invalidates what we store
        extent, key = self._key_here()
        chain = self.memo.get(key)
        if chain is None or extent is _ANY_EXTENT:  # `in_force` is written under the lock only
            with _exclusive:
                version = self.version
                extent, key = self._key_here()
                chain = self.memo.get(key)
                if chain is None:
                    chain = self._build(key, extent)
                if extent is _ANY_EXTENT:
                    self.in_force = chain
                    return chain
        self.cache = (version, extent, chain)
        return chain

    def _key_here(self) -> tuple[object, tuple[Context, ...]]:
        """(the extent the key holds for, the entries active here youngest first)."""
        if not self.blocks:
            return _ANY_EXTENT, self.global_key
        extent = _current_extent()
        entries = self.entries
        starts = {ctx: ctx._stamp for ctx in self.global_key}
        node = extent
        while node is not None:
            ctx = node.context
            if ctx in entries:  # (None, a closed node's, is in no entries)
                start = starts.get(ctx)
                if start is None or node.stamp < start:
                    starts[ctx] = node.stamp
            node = node.parent
        if len(starts) < 2:
            return extent, tuple(starts)
        return extent, tuple(sorted(starts, key=starts.__getitem__, reverse=True))

    def _build(self, key: tuple[Context, ...], extent: object) -> tuple:
        """Order the active entries by the policy and memoise the chain (under the lock)."""
        view = _view(None if extent is _ANY_EXTENT else extent)
        functions = [self.entries[r.context] for r in self.ordered(view, key)]
        direct = functions[0] if functions and getattr(functions[0], _WITHOUT_PROCEED, False) else None
        functions.append(self._base_call())
        functions.append(self.end)  # so that proceed() needs no bounds check
        chain = (direct, *functions)
        if len(self.memo) >= _MEMO_LIMIT + 2 * len(self.entries):  # each context alone fits
            self.memo = {}
        self.memo[key] = chain
        return chain

    def ordered(self, view: dict[Context, list[int]], active: object = None) -> list[ActiveContext]:
        """The active contexts adapting this method (`active`, or those of `view`), in the
        order the policy runs them."""
        candidates = [
            ActiveContext(ctx, _clock - view[ctx][0], view[ctx][1])
            for ctx in (self.entries if active is None else active)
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

    def own_base(self) -> object:
        """The target's own attribute under the dispatcher, or `_ABSENT`."""
        if self.installed_value is not None:
            return self.original
        return self.target.__dict__.get(self.name, _ABSENT)

    def inherited(self) -> object:
        """The attribute the target's classes define (the dispatcher of a class excluded)."""
        mro = self.target.__mro__[1:] if self.is_class else type(self.target).__mro__
        return _lookup(mro, self.name)

    def _base_call(self) -> Callable[..., Any]:
        """The base as a function of (obj, *args, **kwargs); the memo is forgotten when the base
        is no longer what its chains were made from."""
        own = self.own_base()
        if own is not _ABSENT:
            source = own
            if self.is_class:
                call = _as_call(own)
            else:
                # An instance attribute: called without the object.
                call = lambda obj, *args, **kwargs: own(*args, **kwargs)  # noqa: E731
        else:
            inherited = self.inherited()
            if inherited is _ABSENT:
                source, call = _ABSENT, _Missing(self)
            else:
                call = _as_call(inherited)
                # As `_install` compares it: the class attribute as looked up on the class.
                source = inherited if self.is_class else getattr(type(self.target), self.name)
        if source is not self.base_source:
            self._base_is(source)
        return call


class _ClassSlot(_Slot):
    """The slot of a method adapted on a class: the dispatcher is a class attribute, and putting
    it in or out changes the base of the same method's slots on its instances and subclasses."""

    __slots__ = ()

    def _install(self) -> None:
        target, name = self.target, self.name
        source = self.original = target.__dict__.get(name, _ABSENT)
        if source is _ABSENT:  # the base is inherited, if any
            source = self.inherited()
        if source is not self.base_source:  # the base changed while nothing was active
            self._base_is(source)
        self.installed_value = self.installable
        setattr(target, name, self.installable)
        self._forget_dependents()

    def _uninstall(self) -> None:
        target, name = self.target, self.name
        if target.__dict__.get(name) is self.installed_value:  # (if replaced, theirs stays)
            if self.original is _ABSENT:
                delattr(target, name)
            else:
                setattr(target, name, self.original)
        self.installed_value = None
        self.original = _ABSENT
        self._forget_dependents()

    def _forget_dependents(self) -> None:
        """This class's attribute changed: the chains of the same method on its instances and
        subclasses may end with it as their base."""
        for slot in _slots.values():
            if slot is not self and slot.name == self.name and (
                issubclass(slot.target, self.target)
                if slot.is_class
                else isinstance(slot.target, self.target)
            ):
                slot.base_changed()


def _unshare(target: object) -> None:
    """Give an adapted object's `__dict__` a table of its own, before the dispatcher's name is
    first stored in it.

    CPython keeps the dicts of a class's instances "split": one table of names shared by all of
    them. A name stored in one instance's split dict joins that shared table, and from then on
    the interpreter no longer specialises the lookup of that method on any instance of the class
    (in `benchmarks/cop_dispatch.py`, a plain call on another instance of the adapted class cost
    1.7x a call on a class nothing adapts). Storing a key that is not a string makes the dict an
    ordinary one of its own (the same object, the same contents); the key is removed at once.
    Only instances of classes whose dicts may be split (not a module's, say, whose globals would
    lose their specialised lookups) and plain dicts are touched.
    """
    own = target.__dict__
    if type(target).__flags__ & _MANAGED_DICT and type(own) is dict:
        own[_UNSHARING_KEY] = None
        del own[_UNSHARING_KEY]


def _signature(function: object) -> tuple[str, ...] | None:
    """The parameter names of a plain function whose parameters are all positional-or-keyword,
    without defaults, at most `_MAX_FIXED` (the object included); else None."""
    if type(function) is not FunctionType or function.__defaults__:
        return None
    code = function.__code__
    if code.co_kwonlyargcount or code.co_posonlyargcount or code.co_flags & _VARIADIC:
        return None
    if not 1 <= code.co_argcount <= _MAX_FIXED:
        return None
    return code.co_varnames[: code.co_argcount]


def _make_dispatcher(slot: _Slot, signature: tuple[str, ...] | None) -> FunctionType:
    """The function installed as the method: finds the chain, runs its first link.

    With a `signature` (the parameter names every variation and the base share) the dispatcher
    takes exactly those parameters: a call with ``*args`` costs several times a plain one.
    """
    if signature is None:

        def dispatch(self, *args, **kwargs):
            chain = slot.in_force
            if chain is None:  # a `with` block matters, or the chain is not memoised yet
                version, extent, chain = slot.cache
                if version != slot.version or extent is not _current_extent():
                    chain = slot.resolve()
            direct = chain[0]
            if direct is not None:  # a variation that calls no proceed(): no frame
                return direct(self, *args, **kwargs)
            try:
                stack = _calls.stack
            except AttributeError:  # the thread's first dispatched call
                stack = _new_stack()
            stack.append([chain, _FIRST, self, args, kwargs])
            try:
                if kwargs:
                    return chain[_FIRST](self, *args, **kwargs)
                return chain[_FIRST](self, *args)  # a call without a dict to copy is faster
            finally:
                stack.pop()

    else:
        template = _fixed_dispatcher(len(signature))(slot)
        code = template.__code__
        names = signature + code.co_varnames[len(signature) :]
        if len(set(names)) < len(names):  # a parameter named like a local of the template
            return _make_dispatcher(slot, None)
        code = code.replace(co_varnames=names, co_name=slot.name, co_qualname=slot.label)
        dispatch = FunctionType(code, template.__globals__, slot.name, None, template.__closure__)
    dispatch.__name__ = slot.name
    dispatch.__qualname__ = slot.label
    return dispatch


@functools.cache
def _fixed_dispatcher(arity: int) -> Callable[[_Slot], FunctionType]:
    """A maker of dispatchers taking `arity` parameters (the object included), compiled once
    when first needed; `_make_dispatcher` gives its parameters the method's names."""
    params = ", ".join(f"p{i}" for i in range(arity))
    rest = ", ".join(f"p{i}" for i in range(1, arity))
    source = f"""
def make(slot):
    def dispatch({params}):
        chain = slot.in_force
        if chain is None:  # a `with` block matters, or the chain is not memoised yet
            version, extent, chain = slot.cache
            if version != slot.version or extent is not _current_extent():
                chain = slot.resolve()
        direct = chain[0]
        if direct is not None:  # a variation that calls no proceed(): no frame
            return direct({params})
        try:
            stack = _calls.stack
        except AttributeError:  # the thread's first dispatched call
            stack = _new_stack()
        stack.append([chain, {_FIRST}, p0, ({rest}{"," if rest else ""}), None])
        try:
            return chain[{_FIRST}]({params})
        finally:
            stack.pop()
    return dispatch
"""
    namespace: dict[str, Any] = {}
    exec(compile(source, f"<cop dispatcher of {arity} parameters>", "exec"), globals(), namespace)
    return namespace["make"]



def proceed(*args: Any, **kwargs: Any) -> Any:
    """Inside a variation: call the next variation of the method, finally the base method.

    Without arguments it passes on the arguments the current variation received. Called outside
    a variation, from a base method, or past the last variation of a method that has no base, it
    raises `CopError`.
    """
    try:
        frame = _calls.stack[-1]
    except (AttributeError, IndexError):  # (a `try` costs nothing until it catches)
        raise CopError(_outside_a_variation(sys._getframe(1))) from None
    # The call's frame moves on to the next link while it runs, and back after: no frame to
    # make and push for each level.
    chain, index, obj, current_args, current_kwargs = frame
    after = index + 1
    frame[1] = after
    try:
        if args or kwargs:  # the rest of the chain gets these arguments
            frame[3:] = args, kwargs
            try:
                return chain[after](obj, *args, **kwargs)
            finally:
                frame[3:] = current_args, current_kwargs
        if current_kwargs:
            return chain[after](obj, *current_args, **current_kwargs)
        # Explicit arguments for the usual arities: a call with *args costs several times more.
        if len(current_args) == 1:
            return chain[after](obj, current_args[0])
        if current_args:
            return chain[after](obj, *current_args)
        return chain[after](obj)
    finally:
        frame[1] = index


def without_proceed(function: FunctionType) -> FunctionType:
    """Mark a variation that never calls `proceed()`, neither in its body nor through a function
    it calls (``@without_proceed`` over a trait's method, or around a function given in a dict).
    When it runs first in a call the dispatcher calls it without the frame `proceed` would
    need, in about 0.6 of the time (docs/cop.md). A `proceed()` it reaches anyway is not its
    own: outside any other variation it raises `CopError` (which names the marked function),
    inside one it proceeds in that one.
    A function whose code names `proceed` (or a global, default or closure that is it) is
    refused."""
    if not isinstance(function, FunctionType):
        raise CopError(f"without_proceed: expected a plain function (def or lambda), "
                       f"got {type(function).__name__}")
    held = [*(function.__defaults__ or ()), *(function.__kwdefaults__ or {}).values(),
            *(_cell_value(cell) for cell in function.__closure__ or ())]
    if _names_proceed(function.__code__, function.__globals__) or any(value is proceed for value in held):
        raise CopError(f"without_proceed: {function.__qualname__} calls proceed(); only a variation "
                       f"that never proceeds can be marked")
    setattr(function, _WITHOUT_PROCEED, True)
    _marked_codes.add(function.__code__)
    return function


def _outside_a_variation(caller: Any) -> str:
    """What `proceed()` without a frame says: called from a marked variation (or a function it
    calls) when one of the callers' code is that of a function marked `without_proceed`."""
    while caller is not None:
        if caller.f_code in _marked_codes:
            return (f"proceed() called outside a behavioral variation: {caller.f_code.co_qualname} is marked "
                    f"without_proceed, and runs without a frame for it (it promises never to proceed, "
                    f"through the functions it calls too)")
        caller = caller.f_back
    return "proceed() called outside a behavioral variation"


def _cell_value(cell: Any) -> object:
    try:
        return cell.cell_contents
    except ValueError:  # (a cell not filled yet)
        return None


def _names_proceed(code: CodeType, namespace: dict[str, Any]) -> bool:
    """Whether `code` (or a function or comprehension defined in it) names `proceed`, or a
    global of `namespace` that is it."""
    if "proceed" in code.co_names or any(namespace.get(name) is proceed for name in code.co_names):
        return True
    return any(type(const) is CodeType and _names_proceed(const, namespace) for const in code.co_consts)


def _is_active_in(context: Context, extent: _Extent | None) -> bool:
    if context._count:
        return True
    while extent is not None:
        if extent.context is context:
            return True
        extent = extent.parent
    return False


def _view(extent: _Extent | None) -> dict[Context, list[int]]:
    """Contexts active here -> [stamp when their activation here began, activation count]."""
    for ctx in [ctx for ctx in _globally_active if not ctx._count]:
        del _globally_active[ctx]
    view = {ctx: [ctx._stamp, ctx._count] for ctx in _globally_active}
    node = extent
    while node is not None:
        ctx = node.context
        if ctx is not None:  # (None: a closed node)
            record = view.get(ctx)
            if record is None:
                view[ctx] = [node.stamp, 1]
            else:
                record[0] = min(record[0], node.stamp)
                record[1] += 1
        node = node.parent
    return view


def active_contexts() -> list[ActiveContext]:
    """The contexts active in the current thread or task, youngest activation first."""
    with _exclusive:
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
    with _exclusive:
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
    global _policy
    if not callable(getattr(policy, "order", None)):
        raise CopError(f"a policy needs an order(method, candidates) method, got {policy!r}")
    with _exclusive:
        previous, _policy = _policy, policy
        for slot in _slots.values():
            slot.policy_changed()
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
