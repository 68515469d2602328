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
* a module whose ``install(agent)`` does not adapt the agent with its ``trait`` in its ``context``
  (what withdrawing it undoes: ``cop.Context.adapts``, which changes nothing) is refused the same way;
* a module whose context is active when the check runs (globally, or in a ``with`` block of
  the thread or task that calls it) is neither replaced nor withdrawn: its file is looked at
  again at each later check, and the change applies at the first one after the context ends;
* a check during which another folder took the folder's place (``generate`` exchanges the whole
  folder) applies nothing: the next check reads the new folder whole, so the system never runs
  some modules of each generation;
* a removed file withdraws its adaptation, before the changed files are loaded: a module moved to
  another file name stays in force, and a module refused because another file's module held its
  state is loaded once that file is removed.

The runtime survives what it finds in the folder:

* only regular ``.py`` files are read: a folder named ``x.py``, a FIFO, a device, a dangling link
  or a link that leads out of the folder is reported once (until it changes) and skipped, and
  one unreadable entry never stops the others from loading;
* a new or changed module is first imported in a short-lived child process (a ``fork`` of this
  one, with a timeout, ``import_timeout``): a module that hangs, exits (``sys.exit``,
  ``os._exit``) or leaves a thread running at import is refused before it is executed here.
  Files a caller wrote itself (``refresh(names)``: the online loop, from its own templates) and
  modules exactly as the folder's manifest names them (``autocop generate`` wrote them from its
  own templates: a module edited by accident no longer matches) skip that check;
* when the runtime opens a folder, the generation it belongs to is checked
  (``fileio.check_manifest``): a folder whose files do not match its ``manifest.json`` is
  refused, naming the file. The first check reads and hashes each module once, and the manifest
  is compared with those hashes before any module is executed: the bytes that run are the bytes
  checked. Later reloads do not consult the manifest: a module edited by hand in a running
  system is loaded (after the child check) like a regenerated one.

Modules are compiled once, from the bytes that were hashed (never from a bytecode cache that
could be stale when a file is rewritten within the same second with the same size; the child
process runs the same code objects), and executed under a
module name unique to the folder and the content, registered in ``sys.modules`` only while the
module body runs, so no stale version lingers there.
"""

from __future__ import annotations

import hashlib
import importlib.util
import os
import select
import signal
import stat
import sys
import threading
import time
import warnings
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from types import CodeType, ModuleType
from typing import Any

from autocop_cli.cop import Context
from autocop_cli.errors import AutocopError, AutocopWarning, ignore, warn
from autocop_cli.fileio import check_manifest
from autocop_cli.naming import context_name, is_context_name
from autocop_cli.states import state_mismatch, state_text

State = tuple[int | bool | str, ...]

IMPORT_TIMEOUT = 5.0  # seconds a new module may take to import in the child process
MAX_MODULE_BYTES = 1 << 22  # a generated module is a few kilobytes


class AdaptationLoadWarning(AutocopWarning):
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
    changed: its state, actions or ``STEPS``), ``reloaded`` (new text, same option),
    ``withdrawn`` (file removed, or the variation raised) or ``failed`` (not loaded; the previous
    version stays)."""

    kind: str
    file: str
    context: str | None
    old_actions: tuple[str, ...] | None = None
    new_actions: tuple[str, ...] | None = None
    message: str | None = None


@dataclass
class _FileRecord:
    signature: tuple[int, int, int, int]  # (inode, size, mtime_ns, mode) of the entry (a link's own)
    digest: str | None  # None: the entry was refused (reported once, until it changes)


class _CodeLoader:
    """Executes a module's code, compiled from the source bytes the runtime read and hashed (or
    raises why they did not compile). (A loader by its two methods: the ``importlib.abc.Loader``
    base would import importlib.resources and tempfile with it, tens of milliseconds at
    start-up.)"""

    def __init__(self, code: CodeType | Exception) -> None:
        self._code = code

    def create_module(self, spec: Any) -> None:
        return None

    def exec_module(self, module: ModuleType) -> None:
        if isinstance(self._code, Exception):
            raise self._code
        exec(self._code, module.__dict__)


def _compiled(source: bytes, path: str) -> CodeType | Exception:
    """The code of a module's source, or why it does not compile (a syntax error, null bytes,
    nesting too deep), reported when the module is loaded."""
    try:
        return compile(source, path, "exec", dont_inherit=True)
    except Exception as exc:
        return exc


def _warn(message: str) -> None:
    warn(message, AdaptationLoadWarning)


class AdaptationRuntime:
    """The generated adaptations of one folder, installed on one agent and kept up to date.

    ``adaptations`` maps each state to its :class:`LoadedAdaptation`; read it, do not modify
    it. ``on_problem(message)`` is called for every module that cannot be loaded (default: a
    :class:`AdaptationLoadWarning`, an ``AutocopWarning``; None: nothing). ``has_action(name)``
    on the agent, when present, is used to reject a module that calls an action the agent does
    not have.
    """

    def __init__(
        self,
        folder: str | os.PathLike[str],
        agent: Any,
        *,
        on_problem: Callable[[str], None] | None = _warn,
        check_generation: bool = True,
        import_timeout: float = IMPORT_TIMEOUT,
    ) -> None:
        if not import_timeout > 0:  # NaN fails too
            raise AutocopError(f"import_timeout: expected a number of seconds > 0, got {import_timeout!r}")
        self.folder = Path(folder)
        if not self.folder.is_dir():
            raise AutocopError(f"{self.folder}: no such folder of generated adaptations")
        if not isinstance(getattr(agent, "__dict__", None), dict):  # (else every module fails alike)
            raise AutocopError(
                f"the agent (a {type(agent).__name__} object) has no __dict__: the adaptations are installed on "
                "the agent object itself (if its class has __slots__, add '__dict__' to them)"
            )
        # The folder's generation is checked by the first check that reads it, against the
        # bytes it read (each module read and hashed once, docs/benchmarks.md "Many adaptations")
        self._generation_unchecked = check_generation
        # the modules as the generation wrote them (name -> sha256): no child-process check
        self._generated: dict[str, str] = {}
        # what a check finds wrong before the generation is checked, told once it is (a folder
        # that is not one generation is one error, not warnings and an error)
        self._held: list[str] | None = None
        self.agent = agent
        self.import_timeout = import_timeout
        self.child_seconds = 0.0  # how long the last check waited for its child-process import
        self._on_problem = on_problem or ignore
        self._by_state: dict[State, LoadedAdaptation] = {}
        self._by_file: dict[str, LoadedAdaptation] = {}
        self._seen: dict[str, _FileRecord] = {}
        self._waiting: dict[str, State] = {}  # file -> the state another file's module holds
        # A state of the system once it is known (control.check_states): a module loaded later
        # whose STATE has another width or other kinds would never fire, and is refused.
        self.states_like: tuple[State, str] | None = None  # (the state, what it is the state of)
        self._folder_text = os.fspath(self.folder)
        self._prefix = "" if self._folder_text == "." else os.path.join(self._folder_text, "")  # as `Path /` joins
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
        ``names``, check only those files of the folder: the caller wrote them (they skip the
        child-process import)."""
        self.child_seconds = 0.0
        try:
            # One descriptor for the whole check: every file is looked up in the folder it
            # opened (no path joined and walked per file: with 20,000 modules that was most
            # of a check, docs/benchmarks.md "Many adaptations").
            folder_fd = os.open(self._folder_text, os.O_RDONLY | os.O_DIRECTORY | os.O_CLOEXEC)
        except (FileNotFoundError, NotADirectoryError):
            # The folder is being swapped by an atomic regeneration, or was removed: keep what
            # is in force and look again at the next check.
            return []
        try:
            return self._refresh(folder_fd, names)
        finally:
            os.close(folder_fd)

    def _refresh(self, folder_fd: int, names: Iterable[str] | None) -> list[ReloadEvent]:
        vouched = names is not None
        info = os.fstat(folder_fd)
        folder = info.st_dev, info.st_ino
        if names is None:
            listing = sorted(
                entry.name for entry in os.scandir(folder_fd)
                if entry.name.endswith(".py") and not entry.name.startswith(("_", "."))
            )
        else:
            listing = sorted(set(names))
        gone = set() if vouched else set(self._seen)
        if self._generation_unchecked:
            self._held = []
        events: list[ReloadEvent] = []
        changed: list[tuple[str, tuple[int, int, int, int], bytes, str]] = []
        for name in listing:
            if self._check(folder_fd, name, events, changed):
                gone.discard(name)
            else:
                gone.add(name)
        if ((changed or gone & set(self._seen)) and _identity(self._folder_text) != folder
                or vouched and gone and not self.folder.is_dir()):
            # Another folder took its place while it was looked at (`generate` exchanges the whole
            # folder), or it is gone: what was read may mix both. Apply nothing; the next check
            # reads the new one.
            return self._applied_nothing(events)
        if self._generation_unchecked:
            self._check_generation(changed)
        # Removed files are withdrawn first: a module moved to another file name, or one refused
        # because the removed one held its state, then finds the state free.
        freed: set[State] = set()
        for name in sorted(gone & set(self._seen)):
            if self._in_use(name):
                continue
            del self._seen[name]
            self._waiting.pop(name, None)
            loaded = self._by_file.pop(name, None)
            if loaded is not None:
                self._withdraw(loaded)
                freed.add(loaded.state)
                events.append(ReloadEvent("withdrawn", name, loaded.name, old_actions=loaded.actions))
        checked = {name for name, *_ in changed}
        for name in sorted(n for n, state in self._waiting.items() if state in freed and n not in checked):
            del self._seen[name]  # read again, though unchanged
            self._check(folder_fd, name, events, changed)
        # compiled once, here: the child process checks the same code objects (a fork shares them)
        compiled = [(name, path, signature, digest, _compiled(source, path))
                    for name, signature, source, digest in changed for path in [self._path(name)]]
        problems = {}
        if compiled and not vouched:
            waited_from = time.perf_counter()
            problems = _import_in_child(
                [(path, code) for name, path, _, digest, code in compiled
                 if isinstance(code, CodeType) and self._generated.get(name) != digest],
                self.import_timeout,
            )
            self.child_seconds = time.perf_counter() - waited_from
        for name, path, signature, digest, code in compiled:
            self._seen[name] = _FileRecord(signature, digest)
            event = self._consider(name, path, code, digest, problems.get(path))
            if event is not None:
                events.append(event)
        return events

    def _check_generation(self, changed: list[tuple[str, tuple[int, int, int, int], bytes, str]]) -> None:
        """Before the first check applies anything: the folder must be one whole generation
        (``fileio.check_manifest``, one error naming the file), the modules read compared by
        the sha256 of the very bytes that will be executed. Then what the check found wrong
        with the folder's entries is told."""
        generation = check_manifest(self.folder, {name: digest for name, _, _, digest in changed})
        self._generated = generation.digests if generation is not None else {}
        self._generation_unchecked = False
        held, self._held = self._held or [], None
        for message in held:
            self._on_problem(message)

    def _applied_nothing(self, events: list[ReloadEvent]) -> list[ReloadEvent]:
        """A check that applies nothing: before the generation is checked, it also forgets the
        entries it refused (to be read, and told, by the check that applies)."""
        if not self._generation_unchecked:
            return events
        self._held = None
        self._seen.clear()  # (nothing was applied yet: only this check's refused entries)
        return []

    def _path(self, name: str) -> str:
        """The path of a file of the folder (a string: made for every module of a large folder,
        where a ``Path`` costs more than reading the module)."""
        return self._prefix + name

    def _tell(self, message: str) -> None:
        if self._held is not None:
            self._held.append(message)
        else:
            self._on_problem(message)

    def _check(self, folder_fd: int, name: str, events: list[ReloadEvent], changed: list) -> bool:
        """Look at one file of the folder open as ``folder_fd``: a changed module's (name,
        signature, bytes, sha256) go to ``changed``, an entry that cannot be a module to
        ``events``. False: it is gone."""
        try:
            info = os.stat(name, dir_fd=folder_fd, follow_symlinks=False)
        except FileNotFoundError:
            return False
        except OSError as exc:
            info = exc
        signature = _signature(info)
        seen = self._seen.get(name)
        if seen is not None and seen.signature == signature or self._in_use(name):
            return True
        read = self._read(name, info, signature, seen)
        if isinstance(read, ReloadEvent):
            events.append(read)
        elif read is not None:
            changed.append((name, signature, *read))
        return True

    def _in_use(self, name: str) -> bool:
        """Whether the module in force from file ``name`` has its context active here (globally,
        or in a ``with`` block of this thread or task): a change to its file waits until it ends,
        so the activation in force keeps the variation it was made for."""
        loaded = self._by_file.get(name)
        return loaded is not None and getattr(loaded.context, "is_active", False) is True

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
        self._waiting.clear()

    # ---- internals -----------------------------------------------------------------------

    def _read(
        self, name: str, info: os.stat_result | OSError, signature: tuple[int, int, int, int], seen: _FileRecord | None
    ) -> tuple[bytes, str] | ReloadEvent | None:
        """The bytes and sha256 of a changed entry; None when its content did not change; a
        ``failed`` event (reported once) when it is not a regular module file of the folder."""
        path = self._path(name)
        try:
            problem = _entry_problem(self._folder_text, path, info)
            source = None if problem else _read_regular(path)
        except OSError as exc:
            problem, source = f"cannot be read ({exc.strerror or exc})", None
        except _NotRegular as exc:
            problem, source = str(exc), None
        if source is None:
            if problem is None:
                return None  # removed between the listing and the read: the next check withdraws it
            self._seen[name] = _FileRecord(signature, None)
            previous = self._by_file.get(name)
            kept = f"; {previous.name} stays in force" if previous is not None else ""
            self._tell(f"{path}: skipped: {problem}{kept}")
            return ReloadEvent("failed", name, previous.name if previous else None, message=problem)
        digest = hashlib.sha256(source).hexdigest()
        in_force = self._by_file.get(name)
        if seen is not None and seen.digest == digest or in_force is not None and in_force.digest == digest:
            self._seen[name] = _FileRecord(signature, digest)
            return None  # touched, rewritten with the same content, or put back after a failed edit
        return source, digest

    def _consider(self, name: str, path: str, code: CodeType | Exception, digest: str, refused: str | None) -> ReloadEvent | None:
        previous = self._by_file.get(name)
        self._waiting.pop(name, None)
        try:
            if refused is not None:
                raise _Refused(refused)
            candidate = self._load(name, path, code, digest)
            self._install(candidate, previous)
        except KeyboardInterrupt:
            raise  # (the user's Ctrl-C; a module that raises it is refused in the child process)
        except BaseException as exc:  # the generated code is not ours to trust: report, keep the old
            if isinstance(exc, _StateTaken):
                self._waiting[name] = exc.state  # loaded once that state's file is removed
            message = _describe(exc)
            kept = f"; {previous.name} stays in force" if previous is not None else ""
            self._on_problem(f"{path}: cannot load: {message}{kept}")
            return ReloadEvent("failed", name, previous.name if previous else None, message=message)
        if previous is None:
            return ReloadEvent("loaded", name, candidate.name, new_actions=candidate.actions)
        # A regenerated file whose option is the same (its header names the new input file) is
        # "reloaded"; "replaced" means the adaptation's behaviour changed: its state, its actions,
        # or the steps it runs (the path it expects, where it stops).
        kind = "reloaded" if _option_of(previous) == _option_of(candidate) else "replaced"
        return ReloadEvent(kind, name, candidate.name, old_actions=previous.actions, new_actions=candidate.actions)

    def _load(self, name: str, path: str, code: CodeType | Exception, digest: str) -> LoadedAdaptation:
        module_name = f"{self._module_prefix}.{os.path.splitext(name)[0]}_{digest[:12]}"
        spec = importlib.util.spec_from_loader(module_name, _CodeLoader(code), origin=path)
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
        if self.states_like is not None:
            reference, source = self.states_like
            problem = state_mismatch(state, reference)
            if problem is not None:
                raise AutocopError(f"STATE {state_text(state)}: " + problem.format(source=source))
        expected = context_name(state)
        if getattr(module.context, "name", None) != expected:
            raise AutocopError(f"the context of STATE {state_text(state)} must be named {expected}")
        has_action = getattr(self.agent, "has_action", None)
        if has_action is not None:
            unknown = list(dict.fromkeys(a for a in actions if not is_context_name(a) and not has_action(a)))
            if unknown:
                raise AutocopError(f"unknown action(s) {', '.join(unknown)} for this agent")
        owner = self._by_state.get(state)
        if owner is not None and owner.file != name:
            raise _StateTaken(state, owner.file)
        return LoadedAdaptation(name, state, module.context, module.trait, actions, digest, module)

    def _install(self, candidate: LoadedAdaptation, previous: LoadedAdaptation | None) -> None:
        if previous is not None:
            self._withdraw(previous)
        try:
            candidate.module.install(self.agent)
            # What withdrawing it will undo must be there: a module whose install() did not adapt
            # the agent with its trait in its context could never be taken out of force.
            problem = _not_installed(candidate.context, self.agent, candidate.trait)
            if problem is not None:
                detail = f" ({problem})" if problem else ""
                raise AutocopError(f"install(agent) did not adapt the agent with its trait in its context{detail}")
        except BaseException:
            self._unadapt(candidate)  # what it did adapt, if anything
            if previous is not None:
                previous.module.install(self.agent)
                self._by_state[previous.state] = previous
            raise
        self._by_file[candidate.file] = candidate
        self._by_state[candidate.state] = candidate

    def _withdraw(self, loaded: LoadedAdaptation) -> None:
        if self._by_state.get(loaded.state) is loaded:
            del self._by_state[loaded.state]
        problem = self._unadapt(loaded)
        if problem is not None:  # (its own code undid the association since): it is out of force
            self._on_problem(f"{self.folder / loaded.file}: {loaded.name}: withdrawn, but {problem}")

    def _unadapt(self, loaded: LoadedAdaptation) -> str | None:
        """Take the module's trait off the agent; why that failed, or None."""
        try:
            loaded.context.unadapt(self.agent, loaded.trait)
        except Exception as exc:
            return f"{type(exc).__name__}: {exc}"
        return None


def _not_installed(context: Any, agent: Any, trait: Any) -> str | None:
    """Why ``context`` does not adapt ``agent`` with ``trait`` as ``unadapt`` withdraws it (None:
    it does; "": no more to say). A ``cop.Context`` tells without a change (``Context.adapts``);
    a context of another kind is withdrawn and adapted again, once."""
    try:
        if isinstance(context, Context):
            return None if context.adapts(agent, trait) else ""
        context.unadapt(agent, trait)
        context.adapt(agent, trait)
    except Exception as exc:
        return str(exc)
    return None


def _option_of(loaded: LoadedAdaptation) -> tuple[Any, ...]:
    return loaded.state, loaded.actions, getattr(loaded.module, "STEPS", None)


def _describe(exc: BaseException) -> str:
    if isinstance(exc, SyntaxError):  # (null bytes: a SyntaxError of no line)
        return exc.msg if exc.lineno is None else f"line {exc.lineno}: {exc.msg}"
    if isinstance(exc, (_Refused, AutocopError)):  # the runtime's own checks say what they refuse
        return str(exc)
    return f"{type(exc).__name__}: {exc}"


class _StateTaken(AutocopError):
    """Another file's module holds the state of this one."""

    def __init__(self, state: State, owner: str) -> None:
        super().__init__(f"state {state_text(state)} already has an adaptation, in {owner}")
        self.state = state


class _Refused(Exception):
    """The child-process import refused a module."""


class _NotRegular(Exception):
    """An entry turned out not to be a regular file once opened."""


def _identity(folder: str) -> tuple[int, int] | None:
    """Which directory the folder's path leads to now (None: none)."""
    try:
        info = os.stat(folder)
    except FileNotFoundError:
        return None
    return info.st_dev, info.st_ino


def _signature(info: os.stat_result | OSError) -> tuple[int, int, int, int]:
    if isinstance(info, OSError):
        return (-1, -1, -1, info.errno or -1)
    return (info.st_ino, info.st_size, info.st_mtime_ns, info.st_mode)


def _entry_problem(folder: str, path: str, info: os.stat_result | OSError) -> str | None:
    """Why an entry of the folder is not a module file to read (None: it is one)."""
    if isinstance(info, OSError):
        return f"cannot be read ({info.strerror or info})"
    mode = info.st_mode
    if stat.S_ISLNK(mode):
        real = Path(os.path.realpath(path))
        if real.parent != Path(os.path.realpath(folder)):
            return f"a link out of the folder (to {os.readlink(path)})"
        try:
            mode = os.stat(real).st_mode
        except OSError:
            return f"a dangling link (to {os.readlink(path)})"
    if stat.S_ISREG(mode):
        return None
    if stat.S_ISDIR(mode):
        return "a folder, not a module file"
    kind = "a FIFO" if stat.S_ISFIFO(mode) else "a device" if stat.S_ISCHR(mode) or stat.S_ISBLK(mode) else "a socket"
    return f"{kind}, not a regular file"


def _read_regular(path: str) -> bytes:
    """The bytes of a regular file, never blocking on a FIFO or device put there in between."""
    fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | os.O_CLOEXEC)
    try:
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode):
            raise _NotRegular("not a regular file")
        if info.st_size > MAX_MODULE_BYTES:
            raise _NotRegular(f"{info.st_size} bytes: larger than a module ({MAX_MODULE_BYTES} at most)")
        chunks = []
        while chunk := os.read(fd, 1 << 16):
            chunks.append(chunk)
        return b"".join(chunks)
    finally:
        os.close(fd)


def fork_child() -> int:
    """`os.fork()`, without the DeprecationWarning that CPython 3.12 and later give when the
    process has other threads (Rich's progress bars refresh in one; a program may run its own).
    autocop's children each do one task of their own (a module's import here, under a timeout;
    the online loop's pickle), start no thread, write only to their pipe and end by `os._exit`."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        return os.fork()


def _import_in_child(modules: list[tuple[str, CodeType]], timeout: float) -> dict[str, str]:
    """Run each module's code in a forked child process, in turn, with ``timeout`` seconds for each;
    returns path -> why it is refused, for those that hang, exit or leave a thread running at
    import. (One that raises is left to the real import, which reports it in full.) A module
    after one that hung is checked in a new child."""
    refused: dict[str, str] = {}
    todo = list(modules)
    while todo:
        read_fd, write_fd = os.pipe()
        pid = fork_child()
        if pid == 0:  # the child: import, report one line per module, never return
            try:
                os.close(read_fd)
                _child_imports(todo, write_fd)
            finally:
                os._exit(0)
        os.close(write_fd)
        done = 0
        buffer = b""
        deadline = time.monotonic() + timeout
        try:
            while done < len(todo):
                wait = deadline - time.monotonic()
                if wait <= 0 or not select.select([read_fd], [], [], wait)[0]:
                    refused[todo[done][0]] = f"its import did not finish within {timeout:g} s"
                    done += 1
                    break
                chunk = os.read(read_fd, 4096)
                if not chunk:  # the child ended without a word: the module ended the process
                    refused[todo[done][0]] = "it ends the process at import"
                    done += 1
                    break
                buffer += chunk
                while b"\n" in buffer and done < len(todo):
                    line, buffer = buffer.split(b"\n", 1)
                    done += 1
                    deadline = time.monotonic() + timeout
                    if line != b"ok":  # the child may be in a bad way: the rest get a new one
                        refused[todo[done - 1][0]] = line.decode("utf-8", "replace")
                        break
                else:
                    continue
                break
        finally:
            os.close(read_fd)
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            try:
                os.waitpid(pid, 0)
            except ChildProcessError:
                pass  # reaped already: the system ignores SIGCHLD, or its handler waits for every child
        todo = todo[done:]
    return refused


def _child_imports(modules: list[tuple[str, CodeType]], out: int) -> None:
    devnull = os.open(os.devnull, os.O_RDWR)
    for fd in (0, 1, 2):
        os.dup2(devnull, fd)
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    for path, code in modules:
        verdict = "ok"
        try:
            exec(code, {"__name__": "_autocop_import_check", "__file__": path})
        except SystemExit as exc:
            verdict = f"it exits at import (SystemExit {exc.code!r})"
        except KeyboardInterrupt:
            verdict = "it raises KeyboardInterrupt at import"
        except BaseException:
            pass  # the real import reports it, with its line
        if verdict == "ok":
            threads = [t.name for t in threading.enumerate() if t is not threading.main_thread() and not t.daemon]
            if threads:
                verdict = f"it starts a thread at import ({', '.join(threads)}), which would keep the system from ending"
        os.write(out, verdict.encode("utf-8", "replace").replace(b"\n", b" ") + b"\n")
        if verdict != "ok":
            return  # the parent checks the next ones in a new child
