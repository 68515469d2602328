"""Loading generated adaptation modules into a running system, and reloading them as they change.

An :class:`AdaptationRuntime` watches one folder of generated Python modules
(``generated/<sim>/py/``). Each module exposes ``context`` (a ``cop.Context``), ``trait``,
``STATE``, ``ACTIONS`` and ``install(agent)``; the runtime installs every module on the agent and
maps its state to it, so that the control loop can find the adaptation of the current state with
one dictionary look-up.

:meth:`AdaptationRuntime.refresh` compares each file's size and modification time with what it
saw last (one ``stat`` per file, no read; ``refresh(names)`` looks at those files only, for a
caller that wrote them); only a file whose signature changed is read, and only a file whose
content hash changed is compiled and executed again. Then:

* a new or changed module replaces the previous version of its file (the old variation is
  unadapted, the new one installed);
* a module that fails to compile, execute or pass the checks below is reported and the previous
  version of that file stays in force;
* a removed file withdraws its adaptation.

Modules are compiled from the bytes that were hashed (never from a bytecode cache that could be
stale when a file is rewritten within the same second with the same size) and executed under a
module name unique to the folder and the content, registered in ``sys.modules`` only while the
module body runs, so no stale version lingers there.
"""

from __future__ import annotations

import hashlib
import importlib.abc
import importlib.util
import os
import sys
import warnings
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType
from typing import Any

from autocop_cli.errors import AutocopError
from autocop_cli.naming import context_name, is_context_name

State = tuple[int | bool | str, ...]


class AdaptationLoadWarning(UserWarning):
    """A generated module could not be loaded; the previous version of the file stays in force."""


@dataclass(frozen=True)
class LoadedAdaptation:
    """One generated module in force: the context to activate in ``state`` and its variation."""

    file: str
    state: State
    context: Any
    trait: Any
    actions: tuple[str, ...]
    digest: str
    module: ModuleType

    @property
    def name(self) -> str:
        return self.context.name


@dataclass(frozen=True)
class ReloadEvent:
    """What a refresh changed: ``kind`` is ``loaded`` (a new module), ``replaced`` (its option
    changed), ``reloaded`` (new text, same option), ``withdrawn`` (file removed, or the variation
    raised) or ``failed`` (not loaded; the previous version stays)."""

    kind: str
    file: str
    context: str | None
    old_actions: tuple[str, ...] | None = None
    new_actions: tuple[str, ...] | None = None
    message: str | None = None


@dataclass
class _FileRecord:
    signature: tuple[int, int, int]  # (inode, size, mtime_ns)
    digest: str


class _SourceLoader(importlib.abc.Loader):
    """Executes a module from source bytes already read (and hashed) by the runtime."""

    def __init__(self, source: bytes, path: str) -> None:
        self._source = source
        self._path = path

    def create_module(self, spec: Any) -> None:
        return None

    def exec_module(self, module: ModuleType) -> None:
        code = compile(self._source, self._path, "exec", dont_inherit=True)
        exec(code, module.__dict__)


def _warn(message: str) -> None:
    warnings.warn(message, AdaptationLoadWarning, stacklevel=3)


class AdaptationRuntime:
    """The generated adaptations of one folder, installed on one agent and kept up to date.

    ``adaptations`` maps each state to its :class:`LoadedAdaptation`; read it, do not modify
    it. ``on_problem(message)`` is called for every module that cannot be loaded (default: a
    :class:`AdaptationLoadWarning`). ``has_action(name)`` on the agent, when present, is used
    to reject a module that calls an action the agent does not have.
    """

    def __init__(
        self,
        folder: str | os.PathLike[str],
        agent: Any,
        *,
        on_problem: Callable[[str], None] | None = None,
    ) -> None:
        self.folder = Path(folder)
        if not self.folder.is_dir():
            raise AutocopError(f"{self.folder}: no such folder of generated adaptations")
        self.agent = agent
        self._on_problem = on_problem or _warn
        self._by_state: dict[State, LoadedAdaptation] = {}
        self._by_file: dict[str, LoadedAdaptation] = {}
        self._seen: dict[str, _FileRecord] = {}
        # Module names unique to this folder (two runtimes on two folders never collide).
        key = hashlib.sha256(str(self.folder.resolve()).encode()).hexdigest()[:10]
        self._module_prefix = f"_autocop_generated_{key}"
        self.refresh()

    @property
    def adaptations(self) -> Mapping[State, LoadedAdaptation]:
        return self._by_state

    def __len__(self) -> int:
        return len(self._by_state)

    def refresh(self, names: Iterable[str] | None = None) -> list[ReloadEvent]:
        """Check the folder once; load new and changed modules, withdraw removed ones. With
        ``names``, check only those files of the folder (a caller that wrote them knows)."""
        try:
            if names is None:
                entries = sorted(
                    (entry.name, entry.stat())
                    for entry in os.scandir(self.folder)
                    if entry.name.endswith(".py") and not entry.name.startswith(("_", "."))
                )
                gone = set(self._seen)
            else:
                entries, gone = [], set()
                for name in sorted(set(names)):
                    try:
                        entries.append((name, os.stat(self.folder / name)))
                    except FileNotFoundError:
                        gone.add(name)
                if gone and not self.folder.is_dir():
                    raise FileNotFoundError(self.folder)
        except FileNotFoundError:
            # The folder is being swapped by an atomic regeneration, or was removed: keep what
            # is in force and look again at the next check.
            return []
        events: list[ReloadEvent] = []
        for name, stat in entries:
            gone.discard(name)
            signature = (stat.st_ino, stat.st_size, stat.st_mtime_ns)
            seen = self._seen.get(name)
            if seen is not None and seen.signature == signature:
                continue
            event = self._consider(name, signature, seen)
            if event is not None:
                events.append(event)
        for name in sorted(gone & set(self._seen)):
            del self._seen[name]
            loaded = self._by_file.pop(name, None)
            if loaded is not None:
                self._withdraw(loaded)
                events.append(ReloadEvent("withdrawn", name, loaded.name, old_actions=loaded.actions))
        return events

    def withdraw(self, state: State, reason: str) -> ReloadEvent | None:
        """Take the adaptation of ``state`` out of force until its file changes (e.g. it raised)."""
        loaded = self._by_state.get(state)
        if loaded is None:
            return None
        self._by_file.pop(loaded.file, None)
        self._withdraw(loaded)
        self._on_problem(f"{self.folder / loaded.file}: {loaded.name} withdrawn: {reason}")
        return ReloadEvent("withdrawn", loaded.file, loaded.name, old_actions=loaded.actions, message=reason)

    def close(self) -> None:
        """Withdraw every adaptation from the agent."""
        for loaded in list(self._by_file.values()):
            self._withdraw(loaded)
        self._by_file.clear()
        self._seen.clear()

    # ---- internals -----------------------------------------------------------------------

    def _consider(self, name: str, signature: tuple[int, int, int], seen: _FileRecord | None) -> ReloadEvent | None:
        path = self.folder / name
        try:
            source = path.read_bytes()
        except FileNotFoundError:
            return None  # removed between the listing and the read: the next check withdraws it
        digest = hashlib.sha256(source).hexdigest()
        self._seen[name] = _FileRecord(signature, digest)
        if seen is not None and seen.digest == digest:
            return None  # touched or rewritten with the same content
        previous = self._by_file.get(name)
        try:
            candidate = self._load(name, source, digest)
            self._install(candidate, previous)
        except Exception as exc:  # the generated code is not ours to trust: report, keep the old
            message = _describe(exc)
            kept = f"; {previous.name} stays in force" if previous is not None else ""
            self._on_problem(f"{path}: cannot load: {message}{kept}")
            return ReloadEvent("failed", name, previous.name if previous else None, message=message)
        if previous is None:
            return ReloadEvent("loaded", name, candidate.name, new_actions=candidate.actions)
        # A regenerated file whose option is the same (its header names the new input file) is
        # "reloaded"; "replaced" means the adaptation's behaviour changed.
        kind = "reloaded" if (previous.state, previous.actions) == (candidate.state, candidate.actions) else "replaced"
        return ReloadEvent(kind, name, candidate.name, old_actions=previous.actions, new_actions=candidate.actions)

    def _load(self, name: str, source: bytes, digest: str) -> LoadedAdaptation:
        path = str(self.folder / name)
        module_name = f"{self._module_prefix}.{Path(name).stem}_{digest[:12]}"
        spec = importlib.util.spec_from_loader(module_name, _SourceLoader(source, path), origin=path)
        module = importlib.util.module_from_spec(spec)
        module.__file__ = path
        sys.modules[module_name] = module
        try:
            spec.loader.exec_module(module)
        finally:
            del sys.modules[module_name]
        for attribute in ("context", "trait", "STATE", "ACTIONS", "install"):
            if not hasattr(module, attribute):
                raise AutocopError(f"the module defines no '{attribute}'")
        state, actions = module.STATE, module.ACTIONS
        if not isinstance(state, tuple) or not state:
            raise AutocopError(f"STATE must be a non-empty tuple, got {state!r}")
        if not isinstance(actions, tuple) or not all(isinstance(a, str) for a in actions):
            raise AutocopError(f"ACTIONS must be a tuple of action names, got {actions!r}")
        expected = context_name(state)
        if getattr(module.context, "name", None) != expected:
            raise AutocopError(f"the context of STATE {list(state)} must be named {expected}")
        has_action = getattr(self.agent, "has_action", None)
        if has_action is not None:
            unknown = [a for a in actions if not is_context_name(a) and not has_action(a)]
            if unknown:
                raise AutocopError(f"unknown action(s) {', '.join(unknown)} for this agent")
        owner = self._by_state.get(state)
        if owner is not None and owner.file != name:
            raise AutocopError(f"state {list(state)} already has an adaptation, in {owner.file}")
        return LoadedAdaptation(name, state, module.context, module.trait, actions, digest, module)

    def _install(self, candidate: LoadedAdaptation, previous: LoadedAdaptation | None) -> None:
        if previous is not None:
            self._withdraw(previous)
        try:
            candidate.module.install(self.agent)
        except BaseException:
            if previous is not None:
                previous.module.install(self.agent)
                self._by_state[previous.state] = previous
            raise
        self._by_file[candidate.file] = candidate
        self._by_state[candidate.state] = candidate

    def _withdraw(self, loaded: LoadedAdaptation) -> None:
        if self._by_state.get(loaded.state) is loaded:
            del self._by_state[loaded.state]
        loaded.context.unadapt(self.agent, loaded.trait)


def _describe(exc: BaseException) -> str:
    if isinstance(exc, SyntaxError):
        return f"line {exc.lineno}: {exc.msg}"
    return f"{type(exc).__name__}: {exc}"
