"""Behavioral variations: a named set of methods, written as a class body or given as a dict."""

from __future__ import annotations

import inspect
import keyword
from collections.abc import Callable, Mapping
from types import FunctionType, MappingProxyType
from typing import Any

from autocop_cli.cop.errors import CopError

# Names a trait's own machinery uses; a variation cannot be called like this.
_RESERVED = frozenset({"methods", "from_dict"})
_SUSPENDING = inspect.CO_GENERATOR | inspect.CO_COROUTINE | inspect.CO_ASYNC_GENERATOR


class Trait:
    """A behavioral variation: methods that `Context.adapt` associates with an object or a class.

    Write it as a class body::

        class Overtake(Trait):
            def option(self):          # self is the adapted object
                self.steer_left()
                self.steer_right()

    or from functions: ``Trait({"option": func})`` / ``Trait.from_dict({...})``. Methods of a
    subclass's parents (up to `Trait`) are part of it, overridden as usual. Members must be plain
    synchronous functions (not `async def`, not generators) with public or `_private` names;
    dunder names cannot be adapted per object.
    """

    methods: Mapping[str, Callable[..., Any]]

    def __init__(self, methods: Mapping[str, Callable[..., Any]] | None = None) -> None:
        if methods is None:
            collected: dict[str, Any] = {}
            for klass in reversed(type(self).__mro__):
                if issubclass(klass, Trait) and klass is not Trait:
                    collected.update(
                        (name, value)
                        for name, value in vars(klass).items()
                        if not (name.startswith("__") and name.endswith("__"))
                    )
            methods = collected
            where = f"trait class {type(self).__name__}"
        else:
            if not isinstance(methods, Mapping):
                raise CopError(f"Trait() expects a dict of name -> function, got {methods!r}")
            where = "trait dict"
        for name, value in methods.items():
            _check_member(where, name, value)
        self.methods = MappingProxyType(dict(methods))

    @classmethod
    def from_dict(cls, methods: Mapping[str, Callable[..., Any]]) -> Trait:
        """A trait made of the given functions (each receives the adapted object as `self`)."""
        return Trait(methods)

    def __repr__(self) -> str:
        return f"{type(self).__name__}({sorted(self.methods)})"


def as_trait(trait: Trait | type[Trait]) -> Trait:
    """Accept a trait instance or a `Trait` subclass (whose class body is the variation)."""
    if isinstance(trait, Trait):
        return trait
    if isinstance(trait, type) and issubclass(trait, Trait) and trait is not Trait:
        return trait()
    raise CopError(f"expected a Trait or a Trait subclass, got {trait!r}")


def _check_member(where: str, name: object, value: object) -> None:
    if not isinstance(name, str) or not name.isidentifier() or keyword.iskeyword(name):
        raise CopError(f"{where}: method name must be an identifier, got {name!r}")
    if name.startswith("__") and name.endswith("__"):
        raise CopError(f"{where}: {name!r}: special (dunder) methods cannot be adapted")
    if name in _RESERVED:
        raise CopError(f"{where}: {name!r} is reserved by Trait; choose another method name")
    if not isinstance(value, FunctionType):
        raise CopError(
            f"{where}: {name!r} must be a plain function (def or lambda), "
            f"got {type(value).__name__}"
        )
    if value.__code__.co_flags & _SUSPENDING:
        # Its body would run after the dispatcher returned, where proceed() has no chain.
        raise CopError(
            f"{where}: {name!r} must be a synchronous function, not a coroutine or generator"
        )
