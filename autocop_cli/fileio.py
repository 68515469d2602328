"""Writing output files safely and reproducibly.

Every file autocop writes goes through here: it is written to a temporary file beside the target
and renamed into place (never half written), and it carries a ``schema`` and a ``provenance``
block that names the autocop version, the inputs (file name and sha256), the parameters and the
seed. No timestamps and no absolute paths go into a file, so the same inputs and seed give
byte-identical outputs.
"""

from __future__ import annotations

import errno
import fcntl
import functools
import hashlib
import json
import math
import os
import re
import shutil
import stat
import sys
import time
from collections.abc import Callable, Iterable, Mapping, Sequence
from contextlib import ExitStack, contextmanager
from pathlib import Path
from typing import Any, Iterator, NamedTuple, TextIO

import msgspec

from autocop_cli import __version__, interrupts
from autocop_cli.errors import AutocopError, InputError, refused_write


def sha256_file(path: str | os.PathLike[str]) -> str:
    """The sha256 of an input file's bytes; of a pipe's (a FIFO, ``<(...)``), those read from it
    (``read_text``), since it cannot be read again: one not read so is refused, not hashed empty
    or waited on."""
    where = str(path)
    if where in _piped_digests:
        return _piped_digests[where]
    if is_pipe(where):
        raise AutocopError(f"{where}: a pipe is read once, and this one cannot be hashed for the provenance: "
                           "give it as - (standard input), or save it to a file")
    digest = hashlib.sha256()
    with open(path, "rb") as handle:
        for chunk in iter(lambda: handle.read(1 << 20), b""):
            digest.update(chunk)
    return digest.hexdigest()


def is_pipe(path: str | os.PathLike[str]) -> bool:
    """Whether ``path`` names something read once, front to back (a FIFO, a process
    substitution's ``/dev/fd/N``, a device), not a file that can be read again."""
    try:
        mode = os.stat(path).st_mode
    except (OSError, ValueError):
        return False
    return not (stat.S_ISREG(mode) or stat.S_ISDIR(mode))


def input_entry(path: str | os.PathLike[str]) -> dict[str, str]:
    """``{"file": name, "sha256": ...}`` of an input file, as provenance lists it."""
    return {"file": Path(path).name, "sha256": sha256_file(path)}


def provenance(
    command: str,
    inputs: Iterable[str | os.PathLike[str]] | Mapping[str, str] = (),
    parameters: Mapping[str, Any] | None = None,
    seed: int | None = None,
) -> dict[str, Any]:
    """The provenance block of an output file. ``inputs`` are the input files (hashed here), or
    a mapping of each input file to its sha256 when the caller has it already."""
    digests = inputs if isinstance(inputs, Mapping) else {p: sha256_file(p) for p in inputs}
    return {
        "autocop": __version__,
        "command": command,
        "inputs": [{"file": Path(p).name, "sha256": digest} for p, digest in digests.items()],
        "parameters": dict(parameters or {}),
        "seed": seed,
    }


def written_by(path: str | os.PathLike[str]) -> str | None:
    """The command the provenance of an existing file names (``"record"``, ``"learn"``), or
    None when it names none: a file autocop did not write (made by hand, or not in a format of
    autocop's). A JSON Lines file (a trace) is read by its first line."""
    try:
        text = read_text(path)
        lines = _lines_schema(text) is not None  # a trace: its header line
        head = json.loads(text.partition("\n")[0]) if lines else parse_document(path, text)
    except (AutocopError, ValueError, RecursionError):
        return None
    origin = head.get("provenance") if isinstance(head, dict) else None
    command = origin.get("command") if isinstance(origin, dict) else None
    return command if isinstance(command, str) else None


def recorded_max_ticks(origin: Mapping[str, Any] | None) -> int | None:
    """The episode cap (``--max-ticks``) a provenance block's parameters name, or None: the
    cap a trace was recorded with, or a Q-table learned with, passes on to the next command."""
    parameters = origin.get("parameters") if isinstance(origin, Mapping) else None
    value = parameters.get("max_ticks") if isinstance(parameters, Mapping) else None
    return value if isinstance(value, int) and not isinstance(value, bool) and value >= 1 else None


def _file_mode() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return 0o666 & ~mask


_FILE_MODE = _file_mode()

# ---- where an output goes ----------------------------------------------------------------------
#
# ``-`` is standard output. A path that names a character device or a FIFO (``/dev/null``,
# ``/dev/stdout``, a named pipe) is written in place: renaming a temporary file over it would
# replace the device for every other process. Any other existing non-regular file (a folder, a
# socket, a block device) is refused. A symbolic link is followed: the temporary file is made
# beside the file it points to and renamed over that file, so the link stays a link.

STDOUT = "-"
LOCK_WAIT_SECONDS = 60.0  # how long a writer waits for another autocop process writing the same output


def is_stdout(path: str | os.PathLike[str] | None) -> bool:
    return path is not None and os.fspath(path) == STDOUT


def _target(path: str | os.PathLike[str]) -> tuple[str, Path]:
    """``("stdout", -)``, ``("in place", path)`` or ``("replace", the real path)``."""
    if is_stdout(path):
        return "stdout", Path(STDOUT)
    try:
        mode = os.stat(path).st_mode  # follows links: /dev/stdout is a link to a pipe or a tty
    except FileNotFoundError:
        mode = None
    except OSError as exc:
        raise AutocopError(f"{path}: cannot be written ({exc.strerror})") from None
    if mode is not None and not stat.S_ISREG(mode):
        if stat.S_ISCHR(mode) or stat.S_ISFIFO(mode):
            return "in place", Path(path)
        kind = "a folder" if stat.S_ISDIR(mode) else "not a regular file"
        raise AutocopError(f"{path}: exists and is {kind}; give a file name")
    return "replace", Path(os.path.realpath(path))


Named = Iterable[tuple[str, "str | os.PathLike[str] | None"]]  # (what the user called it, path)


def check_outputs(files: Named, *, reads: Named = (), folders: Named = (), into: Named = ()) -> None:
    """Refuse, before a command reads or writes anything, the outputs that would lose data or
    leave a command half done: a file to write that is a file the command reads, that another
    output writes too (two on standard output included), that is an existing folder, or that
    lies inside a folder the command replaces (``folders``); a folder to replace or to write
    files into (``into``) that exists as something else; an output that cannot be created
    where it goes (a read-only or missing place: tried with a file made and removed there, so
    that a long run does not fail at its end). Each pair is ``(name, path)``, the name as the
    user gave it (``-o/--out``, ``--json``); a path of None is not given. Devices and FIFOs
    (``/dev/null``) may take several outputs."""
    for replaced_whole, (name, path) in (*((False, pair) for pair in into), *((True, pair) for pair in folders)):
        if path is None:
            continue
        if os.path.exists(path) and not os.path.isdir(path):
            raise AutocopError(f"{path}: exists and is not a folder; give {name} a folder")
        real = Path(os.path.realpath(path))
        _check_writable(path, real.parent if replaced_whole else real)  # a replaced folder is built beside it
    read = {os.path.realpath(path): name for name, path in reads if path is not None and not is_stdout(path)}
    replaced = [(name, path, Path(os.path.realpath(path))) for name, path in folders if path is not None]
    written: dict[str, str] = {}
    for name, path in files:
        if path is None:
            continue
        kind, target = _target(path)  # an existing folder is refused here
        if kind == "in place":
            continue
        key = str(target)
        if key in written:
            if kind == "stdout":
                raise AutocopError(f"{written[key]} and {name} both write to standard output; give one of them a file")
            raise AutocopError(f"{path}: given to both {written[key]} and {name}; give each output its own file")
        written[key] = name
        if kind == "replace":
            _check_writable(path, target.parent)
        if key in read:
            raise AutocopError(f"{path}: {name} would overwrite {read[key]}, which the command reads; give another file")
        for folder_name, given, folder in replaced:
            if kind != "stdout" and (folder == target or folder in target.parents):
                raise AutocopError(
                    f"{path}: {name} is inside {folder_name} ({given}), which the command replaces; give a file outside it"
                )


def _check_writable(path: str | os.PathLike[str], folder: Path) -> None:
    """Whether ``path``, to be made in ``folder`` (and the folders above it that do not exist
    yet), can be written: a file is made and removed in the nearest folder that exists."""
    existing = next(p for p in (folder, *folder.parents) if os.path.lexists(p))
    import tempfile

    try:
        fd, probe = tempfile.mkstemp(prefix=".autocop-probe-", dir=existing)
    except OSError as exc:
        raise AutocopError(f"{path}: cannot be written ({exc.strerror})") from None
    os.close(fd)
    os.unlink(probe)


# ---- one writer at a time ------------------------------------------------------------------------
#
# A writer holds the lock of its output for as long as it writes: an fcntl lock on
# ``.NAME.lock`` beside the output (a file or a folder), removed when the writer is done. A
# second process writing the same output waits for it (``LOCK_WAIT_SECONDS``), or is refused
# at once (``wait=0``, the online loop, which holds its folder for the whole run). Locks are
# re-entrant within a process, and the lock of a folder covers what is inside it. A lock file
# left by a killed writer holds no lock: the next writer takes it and removes it.

_held: dict[str, list] = {}  # lock path -> [fd, depth]
_held_folders: set[str] = set()  # the outputs whose locks this process holds (real paths + "/")


@contextmanager
def output_lock(target: str | os.PathLike[str], *, wait: float = LOCK_WAIT_SECONDS) -> Iterator[None]:
    """Hold the lock of the output ``target`` (a file or folder, followed if it is a link)."""
    real = Path(os.path.realpath(target))
    if _held_folders and any(str(real).startswith(folder) for folder in _held_folders):
        yield  # inside an output this process holds
        return
    real.parent.mkdir(parents=True, exist_ok=True)
    lock = str(real.parent / f".{real.name}.lock")
    held = _held.get(lock)
    if held is not None:
        held[1] += 1
        try:
            yield
        finally:
            held[1] -= 1
        return
    fd = _acquire(lock, target, wait)
    _held[lock] = [fd, 1]
    _held_folders.add(str(real) + os.sep)
    try:
        yield
    finally:
        _held_folders.discard(str(real) + os.sep)
        del _held[lock]
        try:
            os.unlink(lock)  # while holding it: a waiter re-checks that its file is still the lock
        except FileNotFoundError:
            pass
        os.close(fd)


def _acquire(lock: str, target: Any, wait: float) -> int:
    deadline = time.monotonic() + wait
    while True:
        try:
            fd = os.open(lock, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
        except OSError as exc:  # the output's folder is read-only, or not a folder
            raise AutocopError(f"{target}: cannot be written ({exc.strerror})") from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            os.close(fd)
            if time.monotonic() >= deadline:
                waited = f" (waited {wait:g} s)" if wait else ""
                raise AutocopError(
                    f"{target}: another autocop process is writing it{waited}; try again when it has finished"
                ) from None
            time.sleep(0.05)
            continue
        try:
            same = os.stat(lock).st_ino == os.fstat(fd).st_ino
        except FileNotFoundError:
            same = False
        if same:
            return fd
        os.close(fd)  # the holder removed it as we took it: take the new one


_STALE = r"\.{name}\.(?:tmp-[a-z0-9_]{{8}}|stage-[a-z0-9_]{{8}}|old|[a-z0-9_]{{8}}\.tmp)"


_cleaned: set[tuple[Path, str]] = set()  # outputs this process has cleaned (and writes since)


def _clean_stale(folder: Path, name: str) -> None:
    """Remove the temporary files and staging folders an interrupted writer of ``name`` left
    (the caller holds its lock, so no other writer is using them); once per process and output."""
    if (folder, name) in _cleaned:
        return
    _cleaned.add((folder, name))
    pattern = re.compile(_STALE.format(name=re.escape(name)) + r"\Z")
    try:
        entries = list(os.scandir(folder))
    except FileNotFoundError:
        return
    for entry in entries:
        if pattern.match(entry.name):
            if entry.is_dir(follow_symlinks=False):
                shutil.rmtree(entry.path, ignore_errors=True)
            else:
                try:
                    os.unlink(entry.path)
                except FileNotFoundError:
                    pass


# ---- writing files and folders ---------------------------------------------------------------


@contextmanager
def refusals_named(target: Path, kept: bool) -> Iterator[None]:
    """A write the disk refuses in the block (full, over quota) as one line naming ``target``:
    the ``OSError`` of a write names no file."""
    try:
        yield
    except OSError as exc:
        refused = refused_write(exc, target, kept)
        if refused is not None:
            raise refused from exc
        raise


@contextmanager
def atomic_open(path: str | os.PathLike[str], mode: str = "w") -> Iterator[TextIO]:
    """Open a temporary file beside ``path``; rename it over ``path`` only if the block succeeds.

    ``-`` writes to standard output; a device or FIFO is written in place; a link is followed
    (see "where an output goes" above). The output's lock is held while the block runs."""
    kind, target = _target(path)
    encoding = None if "b" in mode else "utf-8"
    newline = None if "b" in mode else ""
    if kind == "stdout":
        stream = sys.stdout.buffer if "b" in mode else sys.stdout
        yield stream  # type: ignore[misc]
        stream.flush()
        return
    if kind == "in place":
        with refusals_named(target, kept=False), open(target, mode, encoding=encoding, newline=newline) as handle:
            yield handle
        return
    with output_lock(target), refusals_named(target, kept=True):
        target.parent.mkdir(parents=True, exist_ok=True)
        _clean_stale(target.parent, target.name)
        import tempfile  # here, not with the module: a command that writes nothing does not load it

        tmp = None
        try:
            fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.tmp-", dir=target.parent)
            os.chmod(tmp, _FILE_MODE)  # mkstemp makes 0600; outputs are ordinary files
            with os.fdopen(fd, mode, encoding=encoding, newline=newline) as handle:
                yield handle
            os.replace(tmp, target)
        except BaseException:
            if tmp is None:  # a Ctrl-C inside mkstemp, after it made the file: under the lock, every one is ours
                _cleaned.discard((target.parent, target.name))
                _clean_stale(target.parent, target.name)
            else:
                try:
                    os.unlink(tmp)
                except FileNotFoundError:
                    pass
            raise


def atomic_write_text(path: str | os.PathLike[str], text: str) -> None:
    with atomic_open(path) as handle:
        handle.write(text)


def atomic_write_texts(texts: Mapping[str | os.PathLike[str], str]) -> None:
    """Write several files as one output (``learn``'s adaptations and Q-table): each to a
    temporary file beside it, and only once every one is written, each renamed over its name,
    with Ctrl-C held back meanwhile. So a write the disk refuses, or a Ctrl-C, leaves every file
    as it was: a reader never finds the new one of them beside the old other."""
    held = None
    try:
        with ExitStack() as stack:
            for path, text in texts.items():
                stack.enter_context(atomic_open(path)).write(text)
            held = interrupts.hold()  # the renames, as the stack closes
    finally:
        interrupts.release(held)


def atomic_replace_dir(
    target: str | os.PathLike[str], files: Mapping[str, str | bytes], *, manifest: Mapping[str, Any] | None = None,
    manifest_fields: Mapping[str, Any] | None = None,
) -> None:
    """Replace the folder ``target`` by one holding exactly ``files`` (relative name -> text, or
    bytes for a binary file such as a PNG) and, given ``manifest`` (a provenance block),
    ``manifest.json`` naming each with its sha256 (and ``manifest_fields``, e.g. the simulator).

    The new folder is built beside the old one (``.NAME.stage-*``), its manifest written last,
    and swapped in by one atomic exchange of the two folders, so a reader or a crash sees the
    previous folder or the new one, whole. A link to a folder is followed (it stays a link).
    Staging folders left by an interrupted writer are removed first."""
    requested = Path(target)
    if requested.is_symlink() and not requested.is_dir():
        raise AutocopError(f"{requested}: a link to nothing; give a folder")
    target = Path(os.path.realpath(requested))
    with output_lock(target), refusals_named(target, kept=True):
        target.parent.mkdir(parents=True, exist_ok=True)
        _clean_stale(target.parent, target.name)
        import tempfile

        staging = Path(tempfile.mkdtemp(prefix=f".{target.name}.stage-", dir=target.parent))
        try:
            os.chmod(staging, _FILE_MODE | 0o111)  # mkdtemp makes 0700
            for name, content in files.items():
                dest = staging / name
                dest.parent.mkdir(parents=True, exist_ok=True)
                if isinstance(content, bytes):
                    dest.write_bytes(content)
                    continue
                with open(dest, "w", encoding="utf-8", newline="") as handle:
                    handle.write(content)
            if manifest is not None:
                digests = {name: hashlib.sha256(c if isinstance(c, bytes) else c.encode("utf-8")).hexdigest()
                           for name, c in files.items()}
                write_manifest(staging, digests, manifest, **(manifest_fields or {}))
            if target.exists():
                _exchange(staging, target)  # staging now holds the previous folder
            else:
                os.replace(staging, target)
        finally:
            shutil.rmtree(staging, ignore_errors=True)


_RENAME_EXCHANGE = 2
_renameat2: Any = None


def _exchange(a: Path, b: Path) -> None:
    """Swap two folders atomically (Linux ``renameat2(RENAME_EXCHANGE)``). Where the system has
    no such call, two renames: a crash between them leaves ``.NAME.old``, which the next writer
    removes."""
    global _renameat2
    import ctypes  # here, not with the module: a command that writes nothing does not load it

    if _renameat2 is None:
        try:
            libc = ctypes.CDLL(None, use_errno=True)
            _renameat2 = libc.renameat2
            _renameat2.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_uint]
        except (OSError, AttributeError):
            _renameat2 = False
    if _renameat2:
        at_fdcwd = -100
        if _renameat2(at_fdcwd, os.fsencode(a), at_fdcwd, os.fsencode(b), _RENAME_EXCHANGE) == 0:
            return
        code = ctypes.get_errno()
        if code not in (errno.ENOSYS, errno.EINVAL, errno.ENOTSUP):
            raise OSError(code, os.strerror(code), str(b))
    old = b.with_name(f".{b.name}.old")
    os.replace(b, old)
    try:
        os.replace(a, b)
    except BaseException:
        os.replace(old, b)  # put the previous folder back before reporting
        raise
    os.replace(old, a)


# ---- manifests ---------------------------------------------------------------------------------
#
# A generation (a folder of generated modules, an online run's folder) ends with
# ``manifest.json``: every file of the generation with its sha256 (an append-only file, the
# online trace, with the length and rows it had), written last. Readers check it before they
# use the folder (``check_manifest``).

MANIFEST = "manifest.json"
MANIFEST_SCHEMA = "autocop/manifest@1"


def sha256_text(text: str) -> str:
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def manifest_document(
    digests: Mapping[str, str], origin: Mapping[str, Any], *, growing: Mapping[str, Mapping[str, int]] | None = None,
    **fields: Any,
) -> dict[str, Any]:
    """The manifest of ``digests`` (file name relative to the folder -> sha256) and of the
    append-only files of ``growing`` (name -> ``{"bytes": N, "rows": R}``)."""
    files: list[dict[str, Any]] = [{"file": name, "sha256": digests[name]} for name in sorted(digests)]
    files += [{"file": name, "append_only": True, **dict(size)} for name, size in sorted((growing or {}).items())]
    return {"schema": MANIFEST_SCHEMA, "provenance": dict(origin), **fields, "files": files}


def write_manifest(folder: str | os.PathLike[str], digests: Mapping[str, str], origin: Mapping[str, Any], **fields: Any) -> None:
    path = Path(folder) / MANIFEST
    atomic_write_text(path, dump_json(manifest_document(digests, origin, **fields), path))


# PyYAML is imported by the functions that read or write YAML, not with this module: it takes
# about 50 ms, and the files `autocop run` reads are JSON (docs/startup.md).


def _yaml_loader(yaml: Any) -> Any:
    """libyaml's loader: it parses about 5x faster than pure-Python PyYAML (the strict reader
    below uses its events)."""
    return getattr(yaml, "CSafeLoader", yaml.SafeLoader)


@functools.cache
def _yaml_dumper() -> Any:
    import yaml

    class Dumper(yaml.SafeDumper):
        """Block style for mappings, flow style for short lists of scalars (states, action lists)."""

    def represent_list(dumper: yaml.SafeDumper, data: list[Any]) -> yaml.Node:
        flow = all(isinstance(item, (int, float, str, bool)) or item is None for item in data)
        return dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=flow)

    Dumper.add_representer(list, represent_list)
    Dumper.add_representer(tuple, represent_list)
    return Dumper


def dump_yaml(document: Mapping[str, Any]) -> str:
    """Deterministic YAML: keys in insertion order, lists of scalars on one line."""
    import yaml

    return yaml.dump(
        dict(document), Dumper=_yaml_dumper(), sort_keys=False, allow_unicode=True, width=100
    )


_PLAIN = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")
_YAML_WORDS = {"true", "false", "yes", "no", "on", "off", "null", "y", "n"}


def yaml_flow(values: Iterable[Any]) -> str:
    """A flow list of scalars, as ``dump_yaml`` writes a short one: ``[steer_left, steer_right]``,
    ``[2, 3, false]``. For the long lists of a file emitted directly (PyYAML's emitter is slow);
    never wrapped."""
    return "[" + ", ".join(map(yaml_scalar, values)) + "]"


def yaml_scalar(value: Any) -> str:
    """A YAML scalar that reads back as ``value`` (a bool, int, float or string)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if value != value:
            return ".nan"
        if value in (math.inf, -math.inf):
            return ".inf" if value > 0 else "-.inf"
        text = repr(value)  # YAML 1.1 wants a dot in a float: 1e-07 -> 1.0e-07
        return text.replace("e", ".0e") if "." not in text else text
    text = str(value)
    if _PLAIN.match(text) and text.lower() not in _YAML_WORDS:
        return text
    return json.dumps(text, ensure_ascii=False)  # a double-quoted YAML scalar


def dump_json(document: Mapping[str, Any], path: str | os.PathLike[str]) -> str:
    """``document`` as compact JSON, to be written at ``path``; a number that is not finite
    (JSON has no NaN nor Infinity, which ``json`` would write) is an error naming the file and
    the field."""
    try:
        return json.dumps(document, separators=(",", ":"), ensure_ascii=False, allow_nan=False) + "\n"
    except ValueError:
        field = _not_finite_at(document, ())
        if field is None:
            raise
        raise AutocopError(f"{path}: not written: field '{field_name(field[0])}' is {field[1]!r}, and JSON holds only finite "
                           "numbers (a sum beyond a float's range: rewards or parameters too large?)") from None


def _not_finite_at(value: Any, at: tuple[str | int, ...]) -> tuple[tuple[str | int, ...], float] | None:
    """The field of the first number in ``value`` that is not finite, and that number."""
    if isinstance(value, float):
        return None if math.isfinite(value) else (at, value)
    items = value.items() if isinstance(value, Mapping) else enumerate(value) if isinstance(value, (list, tuple)) else ()
    for key, item in items:
        found = _not_finite_at(item, (*at, key))
        if found is not None:
            return found
    return None


# ---- reading -------------------------------------------------------------------------------
# Every YAML or JSON file autocop reads (options, adaptations, Q-tables, --config, mappings) is
# read here, by one strict path: at most MAX_DOCUMENT_BYTES of UTF-8 (a UTF-16 file or a byte
# order mark is named), one document, no duplicate key, no YAML alias, string keys only, finite
# numbers, integers of at most MAX_INT_DIGITS digits, at most MAX_DEPTH levels of nesting. A file
# autocop wrote in its machine layout (``machine_layout``) is read by typed JSON decoding at JSON
# speed; anything else (hand-edited YAML or JSON) goes through the strict generic parse and is
# then checked against the same types. The generic parse builds the whole value before it is
# checked (tens of bytes of memory per byte of a file of tiny items), so it takes only files of
# at most MAX_GENERIC_BYTES; a larger file is read only in autocop's layout.
# docs/untrusted-input.md states these rules.

STDIN = "-"  # the path that names standard input
STDIN_NAME = "<stdin>"  # standard input, as errors, warnings and provenance name it
MAX_DOCUMENT_BYTES = 64 << 20
MAX_GENERIC_BYTES = 8 << 20
MAX_DEPTH = 64
MAX_INT_DIGITS = 4300  # Python's own limit for reading an integer, and msgspec's

_SCALAR_TAGS = {
    "tag:yaml.org,2002:str", "tag:yaml.org,2002:int", "tag:yaml.org,2002:float",
    "tag:yaml.org,2002:bool", "tag:yaml.org,2002:null",
}
_JSON_NAMES = {"int": "an integer", "float": "a number", "str": "a string", "bool": "true or false",
               "array": "a list", "object": "a mapping", "null": "null"}


# The document read from standard input (``read_piped_document``), by the name it is reported
# as: read again by name, as a file is, when an error looks up its line.
_piped: dict[str, str] = {}
_piped_digests: dict[str, str] = {}  # ... and of a pipe given by name (``<(...)``), the sha256 of its bytes


def read_piped_document(what: str) -> tuple[str, str]:
    """Read standard input whole, as the document ``what`` (``"options"``): its name for every
    reader that takes a path (``STDIN_NAME``: ``read_text``, errors naming lines) and the
    sha256 of the bytes read. A terminal or a closed standard input is refused."""
    if sys.stdin is None:
        raise AutocopError(f"-: there is no standard input (it is closed): pipe the {what} into it")
    if sys.stdin.isatty():
        raise AutocopError(f"-: standard input is a terminal: pipe the {what} into it (autocop mine t.jsonl -o - | ...)")
    data = sys.stdin.buffer.read(MAX_DOCUMENT_BYTES + 1)
    _piped[STDIN_NAME] = _document_text(STDIN_NAME, data)
    return STDIN_NAME, hashlib.sha256(data).hexdigest()


def read_text(path: str | os.PathLike[str]) -> str:
    """The text of a UTF-8 file autocop reads (a UTF-8 byte order mark is skipped); a missing,
    oversized, UTF-16 or non-UTF-8 file is one ``InputError`` naming it."""
    where = str(path)
    if where in _piped:
        return _piped[where]
    with reading(where), open(path, "rb") as handle:
        data = handle.read(MAX_DOCUMENT_BYTES + 1)
    text = _document_text(where, data)
    if is_pipe(where):  # read once: kept, as standard input is, with the sha256 of its bytes
        _piped[where], _piped_digests[where] = text, hashlib.sha256(data).hexdigest()
    return text


@contextmanager
def reading(where: str, folder: str = "expected a file, got a folder") -> Iterator[None]:
    """Around opening or reading the file ``where``: an ``OSError`` becomes one ``AutocopError``
    naming it (``folder``: what is said when ``where`` is a folder)."""
    try:
        yield
    except FileNotFoundError:
        raise AutocopError(f"{where}: no such file") from None
    except IsADirectoryError:
        raise AutocopError(f"{where}: {folder}") from None
    except OSError as exc:
        raise AutocopError(f"{where}: cannot read the file: {exc.strerror}") from None


def _document_text(where: str, data: bytes) -> str:
    if len(data) > MAX_DOCUMENT_BYTES:
        raise InputError(where, f"a file of at most {MAX_DOCUMENT_BYTES >> 20} MiB")
    if data.startswith((b"\xff\xfe", b"\xfe\xff")):
        raise InputError(where, "UTF-8 text", got=UnquotedText("UTF-16 or UTF-32 (byte order mark)"))
    if data.startswith(b"\xef\xbb\xbf"):
        data = data[3:]
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        raise InputError(where, "UTF-8 text", line=line, got=UnquotedText(f"byte {data[exc.start]:#x}")) from None


def _kind_of(value: Any) -> UnquotedText:
    """What a parsed value is, in words (``a list``), for an error line."""
    if value is None:
        return UnquotedText("an empty document")
    names = {dict: "a mapping", list: "a list", str: "a string", bool: "true or false", int: "an integer", float: "a number"}
    return UnquotedText(names.get(type(value), type(value).__name__))


class UnquotedText(str):
    """A ``got`` shown as it is, not as a quoted value (``got UTF-16``)."""

    def __repr__(self) -> str:
        return " ".join(str(self).splitlines())


def parse_document(path: str | os.PathLike[str], text: str) -> Any:
    """The value of a YAML or JSON text of at most MAX_GENERIC_BYTES, strictly (the rules
    above); ``InputError`` otherwise."""
    where = str(path)
    if len(text) > MAX_GENERIC_BYTES:
        raise InputError(where, f"a file of at most {MAX_GENERIC_BYTES >> 20} MiB (larger ones only in the layout autocop writes)")
    if text.lstrip()[:1] in ("{", "["):
        try:
            return _parse_json(where, text)
        except _NotJson:
            pass  # a YAML flow document (comments, unquoted words): the YAML path judges it
        lined = _lines_schema(text)
        if lined is not None:  # a trace given for a --config file or a mapping
            raise InputError(where, "one YAML or JSON document", line=1,
                             got=UnquotedText(f"the JSON Lines of {lined}"))
    return _parse_yaml(where, text)


class _NotJson(Exception):
    pass


class _DuplicateKey(Exception):
    pass


def _parse_json(where: str, text: str) -> Any:
    def pairs(items: list[tuple[str, Any]]) -> dict[str, Any]:
        value = dict(items)
        if len(value) != len(items):
            raise _DuplicateKey
        return value

    def refuse_constant(name: str) -> float:
        raise _NotFinite(name)

    def finite(token: str) -> float:
        value = float(token)
        if value - value != 0:
            raise _NotFinite(token)
        return value

    def bounded_int(token: str) -> int:
        if len(token.lstrip("-")) > MAX_INT_DIGITS:
            raise _TooLong(token)
        return int(token)

    try:
        value = json.loads(
            text, object_pairs_hook=pairs, parse_constant=refuse_constant, parse_float=finite,
            parse_int=bounded_int,
        )
    except json.JSONDecodeError:
        raise _NotJson from None
    except _DuplicateKey:
        _parse_yaml(where, text)  # names the key and its line
        raise InputError(where, "each key once") from None  # in case YAML reads the keys apart
    except _NotFinite as exc:
        field = _not_finite_field(text)
        raise InputError(where, "a finite number", line=None if field is None else line_of(where, field),
                         field=None if field is None else field_name(field), got=UnquotedText(str(exc)[:40])) from None
    except _TooLong:
        raise InputError(where, f"an integer of at most {MAX_INT_DIGITS} digits") from None
    except RecursionError:
        raise InputError(where, f"at most {MAX_DEPTH} levels of nesting") from None
    _check_tree(where, value)
    return value


class _NotFinite(Exception):
    pass


def _not_finite_field(text: str) -> tuple[str | int, ...] | None:
    """Where the first number that is not finite is in a JSON text ``_parse_json`` refused for
    it (read again, loosely: only to name the field), or None."""
    try:
        found = _not_finite_at(json.loads(text), ())
    except (ValueError, RecursionError):
        return None
    return None if found is None else found[0]


class _TooLong(Exception):
    pass


def _check_tree(where: str, value: Any) -> None:
    """At most MAX_DEPTH levels, and every string valid Unicode (a JSON ``\\udc80`` escape
    makes a lone surrogate, which no file can hold)."""
    pending: list[tuple[Any, tuple[str | int, ...]]] = [(value, ())]
    while pending:
        item, path = pending.pop()
        if len(path) > MAX_DEPTH:
            raise InputError(where, f"at most {MAX_DEPTH} levels of nesting", line=line_of(where, path[:MAX_DEPTH]))
        if isinstance(item, dict):
            for key, member in item.items():
                _check_unicode(where, key, path)
                pending.append((member, (*path, key)))
        elif isinstance(item, list):
            pending.extend((member, (*path, i)) for i, member in enumerate(item))
        elif isinstance(item, str):
            _check_unicode(where, item, path)


def _check_unicode(where: str, text: str, path: tuple[str | int, ...]) -> None:
    if not text.isascii():
        try:
            text.encode("utf-8")
        except UnicodeEncodeError:
            raise InputError(where, "valid Unicode text (no lone surrogate)", line=line_of(where, path),
                             field=field_name(path) or None, got=text) from None


def _parse_yaml(where: str, text: str) -> Any:
    """A YAML text built from the parser's events, so that nothing is expanded: an alias, a
    duplicate key, a non-string key, an unknown tag, a non-finite number or a second document is
    refused with its line."""
    import yaml

    constructor = yaml.constructor.SafeConstructor()
    resolver = yaml.resolver.Resolver()
    stack: list[list[Any]] = []  # open containers: [dict, pending key] or [list]
    keys: list[str | int | None] = []  # the field path of the open containers' current members
    documents = 0
    root: Any = None

    def fail(event: Any, expected: str, got: object = None, field: str | None = None) -> InputError:
        return InputError(where, expected, line=event.start_mark.line + 1, field=field, got=got)

    def add(value: Any, event: Any) -> None:
        nonlocal root
        if not stack:
            root = value
            return
        top = stack[-1]
        if isinstance(top[0], list):
            keys[-1] = len(top[0])
            top[0].append(value)
        elif top[1] is _NO_KEY:
            if not isinstance(value, str):
                raise fail(event, "a string key", got=UnquotedText("null") if value is None else value)
            if value in top[0]:
                raise fail(event, "each key once", UnquotedText(f"'{_cut(value)}' a second time"),
                           field_name(keys[:-1]) or None)  # type: ignore[arg-type]
            top[1] = keys[-1] = value
        else:
            top[0][top[1]] = value
            top[1] = _NO_KEY

    try:
        for event in yaml.parse(text, Loader=_yaml_loader(yaml)):
            kind = type(event)
            if kind is yaml.AliasEvent:
                raise fail(event, "no YAML aliases (*name): autocop's files do not expand them", got=UnquotedText(f"*{_cut(event.anchor)}"))
            if kind is yaml.ScalarEvent:
                add(_scalar(constructor, resolver, event, fail), event)
            elif kind in (yaml.MappingStartEvent, yaml.SequenceStartEvent):
                if event.tag not in (None, "!", "tag:yaml.org,2002:map", "tag:yaml.org,2002:seq"):
                    raise fail(event, "plain YAML (no tags)", got=event.tag)
                if len(stack) >= MAX_DEPTH:
                    raise fail(event, f"at most {MAX_DEPTH} levels of nesting")
                container: Any = {} if kind is yaml.MappingStartEvent else []
                add(container, event)
                stack.append([container, _NO_KEY] if isinstance(container, dict) else [container])
                keys.append(None)
            elif kind in (yaml.MappingEndEvent, yaml.SequenceEndEvent):
                stack.pop()
                keys.pop()
            elif kind is yaml.DocumentStartEvent:
                documents += 1
                if documents > 1:
                    raise fail(event, "one YAML document")
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line = None if mark is None else mark.line + 1
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise InputError(where, "valid YAML or JSON", line=line, got=UnquotedText(_cut(str(problem)))) from None
    return root


def _locate(text: str, want: tuple[str | int, ...]) -> int | None:
    """The line of the field ``want`` in a YAML or JSON text, or of the deepest field on its path
    that is there; None when none is. Only the parser's events are looked at (nothing is built),
    and it stops as soon as it has left the deepest match."""
    import yaml

    stack: list[list[Any]] = []  # open containers: [is a mapping, expects a key, items so far]
    path: list[Any] = []
    best, best_depth = None, -1
    try:
        for event in yaml.parse(text, Loader=_yaml_loader(yaml)):
            kind = type(event)
            if kind in (yaml.MappingEndEvent, yaml.SequenceEndEvent):
                stack.pop()
                path.pop()
                if best is not None and len(path) < best_depth:
                    return best
                continue
            if kind not in (yaml.ScalarEvent, yaml.AliasEvent, yaml.MappingStartEvent, yaml.SequenceStartEvent):
                continue
            segment: Any = _NO_KEY  # what this node is in its container: a key matches nothing
            if stack:
                top = stack[-1]
                if top[0]:
                    if top[1]:
                        path[-1] = event.value if kind is yaml.ScalarEvent else _NO_KEY
                    else:
                        segment = path[-1]
                    top[1] = not top[1]
                else:
                    segment = path[-1] = top[2]
                    top[2] += 1
            else:
                segment = None
            if segment is not _NO_KEY and tuple(path) == want[: len(path)] and len(path) > best_depth:
                best, best_depth = event.start_mark.line + 1, len(path)
                if len(path) == len(want):
                    return best
            if kind in (yaml.MappingStartEvent, yaml.SequenceStartEvent):
                stack.append([kind is yaml.MappingStartEvent, True, 0])
                path.append(_NO_KEY)
    except yaml.YAMLError:
        pass
    return best


_NO_KEY = object()


def _scalar(constructor: Any, resolver: Any, event: Any, fail: Callable[..., InputError]) -> Any:
    import yaml

    tag = event.tag
    if tag is None or tag == "!":
        tag = resolver.resolve(yaml.ScalarNode, event.value, event.implicit)
    if tag not in _SCALAR_TAGS:
        raise fail(event, "a string, number, boolean or null", got=UnquotedText(f"a {tag} value"))
    if tag == "tag:yaml.org,2002:int" and len(event.value.lstrip("+-").replace("_", "")) > MAX_INT_DIGITS:
        raise fail(event, f"an integer of at most {MAX_INT_DIGITS} digits")
    node = yaml.ScalarNode(tag, event.value, event.start_mark, event.end_mark, event.style)
    value = constructor.construct_object(node)
    if isinstance(value, str) and not value.isascii():
        try:
            value.encode("utf-8")
        except UnicodeEncodeError:
            raise fail(event, "valid Unicode text (no lone surrogate)", got=value) from None
    if isinstance(value, float) and value - value != 0:
        raise fail(event, "a finite number", got=UnquotedText(event.value[:40]))
    return value


def _cut(text: str, limit: int = 40) -> str:
    return text if len(text) <= limit else text[: limit - 3] + "..."


def line_of(path: str | os.PathLike[str], field: tuple[str | int, ...]) -> int | None:
    """The 1-based line of the value at ``field`` (``("states", 3, "count")``) in a YAML or
    JSON file, or of the deepest field on its path that is there (a missing field: the line of
    what holds it), or None (also for a file over MAX_GENERIC_BYTES: too long to scan for an
    error line). Only called to report an error, so the file is parsed again."""
    try:
        piped = _piped.get(str(path))
        if (os.path.getsize(path) if piped is None else len(piped)) > MAX_GENERIC_BYTES:
            return None
        return _locate(read_text(path), tuple(field))
    except (AutocopError, OSError):
        return None


def field_name(field: Sequence[str | int]) -> str:
    """``("states", 2, "actions", 0)`` -> ``states[2].actions[0]``."""
    text = ""
    for key in field:
        text += f"[{key}]" if isinstance(key, int) else (f".{key}" if text else str(key))
    return text


def field_path(name: str) -> tuple[str | int, ...]:
    """``states[2].actions[0]`` -> ``("states", 2, "actions", 0)`` (``field_name`` reversed)."""
    return tuple(int(k) if k.isdigit() else k for k in re.findall(r"[^.\[\]]+", name))


class FileHead(msgspec.Struct, forbid_unknown_fields=True, kw_only=True):
    """The fields every file autocop writes begins with (the types of a file derive from it)."""

    schema: str
    provenance: dict[str, Any] = {}
    sim: dict[str, Any] | None = None  # {sim, params[, schedule]}: the simulator, or null


class Document:
    """A file read by ``load_document``: its checked value and a way to report a bad field."""

    def __init__(self, path: str, value: Any) -> None:
        self.path = path
        self.value = value

    def error(self, field: str | Sequence[str | int], expected: str, got: object = None) -> InputError:
        """An ``InputError`` about ``field`` (a name or a path), with its line in the file."""
        path = field_path(field) if isinstance(field, str) else tuple(field)
        return InputError(self.path, expected, line=line_of(self.path, path), field=field_name(path) or None, got=got)


def read_config(path: str | os.PathLike[str]) -> dict[str, Any]:
    """A ``--config`` file: a YAML mapping of parameter names to values, read strictly
    (``{}`` for an empty file)."""
    if ":" in str(path) and not os.path.lexists(path):  # --config 'speed_limit: 80'
        raise AutocopError(f"{path}: no such file (--config names a YAML file of parameters, not "
                           "the parameters themselves: write them into a file)")
    values = parse_document(path, read_text(path))
    if values is None:
        return {}
    if not isinstance(values, dict):
        raise InputError(str(path), "a mapping of parameter names to values", line=1, got=_kind_of(values))
    return values


class FieldLines:
    """The line of each top-level key of a file, looked up only when an error names one."""

    def __init__(self, path: str | os.PathLike[str]) -> None:
        self.path = path

    def get(self, key: object) -> int | None:
        return line_of(self.path, (key,)) if isinstance(key, str) else None


def machine_layout(head: Sequence[tuple[str, bytes]], lists: Sequence[tuple[str, Iterable[bytes]]]) -> bytes:
    """The layout autocop writes its options and adaptations in: JSON (so also YAML), one head
    field a line, then each list one item a line. ``head`` holds (name, JSON value), ``lists``
    (name, JSON items)::

        {"schema":"autocop/options@1",
        "provenance":{...},
        "states":[
        {...},
        {...}
        ]}
    """
    parts = [b"{"]
    for name, value in head:
        parts += (b'"', name.encode(), b'":', value, b",\n")
    for i, (name, items) in enumerate(lists):
        body = b",\n".join(items)
        parts += (b'"', name.encode(), b'":[\n', body, b"\n]" if body else b"]", b",\n" if i < len(lists) - 1 else b"}\n")
    return b"".join(parts)


def load_plain(path: str | os.PathLike[str], schema: str, older: tuple[str, ...] = ()) -> dict[str, Any]:
    """A small YAML or JSON file of ``schema`` as plain data, parsed strictly
    (``parse_document``), for a reader that checks the fields it uses and leaves the others
    alone (``autocop report`` reads evaluations whatever metrics they have). ``older``: the
    schemas (with their version) of earlier files it also reads."""
    return _schema_document(str(path), read_text(path), schema, older)


def _schema_document(where: str, text: str, schema: str, older: tuple[str, ...] = ()) -> dict[str, Any]:
    """``text`` parsed strictly, checked to be a mapping whose ``schema`` is ``schema@1`` (or one of ``older``)."""
    _check_lines_schema(where, text, schema, older)
    generic = parse_document(where, text)
    if not isinstance(generic, dict):
        raise InputError(where, f"an {schema} document (a mapping)", got=_kind_of(generic))
    found = generic.get("schema")
    if found != f"{schema}@1" and found not in older:
        raise InputError(where, f"'{schema}@1'", line=line_of(where, ("schema",)), field="schema", got=found)
    return generic


def _lines_schema(text: str) -> str | None:
    """The ``schema`` a JSON Lines file (a trace, a timeline) names on its first line, when the
    line is a whole JSON object and more lines follow it; else None."""
    first, newline, rest = text.partition("\n")
    if not newline or not rest.strip() or not first.lstrip().startswith("{"):
        return None
    try:
        head = json.loads(first)
    except ValueError:
        return None  # not one JSON object a line (autocop's own layout is one field a line)
    found = head.get("schema") if isinstance(head, dict) else None
    return found if isinstance(found, str) else None


def _check_lines_schema(where: str, text: str, schema: str, older: tuple[str, ...] = ()) -> None:
    """A JSON Lines file of another schema (a trace, where options or a Q-table are expected)
    is refused by the ``schema`` of its first line, not by the YAML parse of its second."""
    found = _lines_schema(text)
    if found is not None and found != f"{schema}@1" and found not in older:
        raise InputError(where, f"'{schema}@1'", line=1, field="schema", got=found)


def load_document(
    path: str | os.PathLike[str],
    schema: str,
    kind: type,
    machine: Callable[[Any], bytes] | None = None,
) -> Document:
    """Read a YAML or JSON file of ``schema`` (``autocop/options``; version 1 is the only one)
    as the ``msgspec.Struct`` ``kind``.

    ``machine(value)`` gives the exact bytes autocop writes for a value: a file that is exactly
    that is decoded by typed JSON decoding alone (no key can be repeated in it); any other file
    is parsed strictly (``parse_document``) and converted to ``kind``, and a field of the wrong
    type is an ``InputError`` naming its line.
    """
    where = str(path)
    text = read_text(path)
    typed, problem = None, None
    if text.startswith("{"):
        try:
            typed = msgspec.json.decode(text, type=kind)
        except msgspec.MsgspecError as exc:
            problem = exc
        else:
            if machine is not None and typed.schema == f"{schema}@1" and machine(typed) == text.encode("utf-8"):
                return Document(where, typed)
    if len(text) > MAX_GENERIC_BYTES:  # too large for the generic parse
        _check_lines_schema(where, text, schema)
        if problem is not None:
            raise _decoding_error(where, text, problem)
        raise InputError(where, f"the layout autocop writes (a file over {MAX_GENERIC_BYTES >> 20} MiB is read in no other)")
    generic = _schema_document(where, text, schema)
    document = Document(where, None)
    try:
        document.value = msgspec.convert(generic, type=kind)
    except msgspec.ValidationError as exc:
        raise _validation_error(document, generic, str(exc)) from None
    return document


class Generation(NamedTuple):
    """A folder of modules found to be one whole generation (``check_manifest``)."""

    manifest: Path
    digests: dict[str, str]  # each module of the folder (its file name) -> its sha256, as checked


def check_manifest(module_folder: str | os.PathLike[str], hashed: Mapping[str, str] | None = None) -> Generation | None:
    """Check the generation a folder of modules belongs to; return its manifest and the sha256
    of each of its modules (None: the folder has none, it was made by hand).

    The manifest is ``DIR/manifest.json`` (a ``generate`` folder) or ``DIR/../manifest.json``
    when its ``modules`` field names ``DIR`` (an online run's ``py/``). Every file it names must
    have its sha256 (an append-only file at least its length), and every module in the folder
    must be named: otherwise one error naming the file. ``hashed`` holds the sha256 of the files
    of the folder the caller has read itself (file name -> sha256 of the bytes it read: the
    loader, which executes those bytes): they are compared with the manifest, not read again."""
    folder = Path(module_folder)
    hashed = hashed or {}
    found = _manifest_of(folder)
    if found is None:
        return None
    path, document, prefix = found
    base = path.parent
    names = {entry["file"] for entry in document["files"]}
    for entry in document["files"]:
        name = entry["file"][len(prefix):] if entry["file"].startswith(prefix) else None
        _check_entry(path, base, entry, hashed.get(name))
    for module in sorted(os.listdir(folder)):
        if module.endswith(".py") and not module.startswith(".") and prefix + module not in names:
            raise AutocopError(
                f"{folder / module}: not in {path}: the folder mixes files of two generations "
                "(a run that did not finish, or a module added by hand: delete the manifest to "
                "take the folder as made by hand)"
            )
    digests = {entry["file"][len(prefix):]: entry["sha256"] for entry in document["files"]
               if "sha256" in entry and entry["file"].startswith(prefix) and "/" not in entry["file"][len(prefix):]}
    return Generation(path, digests)


def _kind_name(path: Path) -> str:
    """What ``path`` is, when it is not a regular file: a folder, a link to nothing, ..."""
    if path.is_dir():
        return "a folder"
    if path.is_symlink() and not path.exists():
        return "a link to nothing"
    return "something that is not a regular file"


def _manifest_of(folder: Path) -> tuple[Path, dict[str, Any], str] | None:
    """The manifest of a folder of modules, read strictly, and the prefix of the modules' names
    in it: ``DIR/manifest.json`` (``""``), or ``DIR/../manifest.json`` when its ``modules``
    field names ``DIR`` (an online run's ``py/``: ``"py/"``); None when there is none."""
    for base, prefix in ((folder, ""), (folder.parent, folder.name + "/")):
        path = base / MANIFEST
        if not prefix and os.path.lexists(path) and not path.is_file():  # (taken for none, the folder for made by hand)
            raise AutocopError(f"{path}: expected the folder's manifest, a file, got {_kind_name(path)}")
        if path.is_file():
            document = _read_manifest(path)
            if not prefix or document.get("modules") == folder.name:
                return path, document, prefix
    return None


class GeneratedBy(NamedTuple):
    """What a folder of modules' manifest says of the command that wrote it."""

    manifest: Path
    sim: str | None  # the simulator the modules were generated for; None before the field
    command: str | None  # the command of its provenance ("generate", "online")
    inputs: dict[str, str]  # each input file's name -> its sha256, as the provenance lists them
    interrupt: bool | None  # generate --interrupt / --no-interrupt; None: as the options were learned


def generated_by(module_folder: str | os.PathLike[str]) -> GeneratedBy | None:
    """The manifest of a folder of modules, as ``GeneratedBy``; None for a folder without one."""
    found = _manifest_of(Path(module_folder))
    if found is None:
        return None
    path, document = found[0], found[1]
    origin = document.get("provenance")
    origin = origin if isinstance(origin, dict) else {}
    command = origin.get("command")
    inputs = {entry["file"]: entry["sha256"] for entry in origin.get("inputs") or ()
              if isinstance(entry, dict) and isinstance(entry.get("file"), str)
              and isinstance(entry.get("sha256"), str)}
    parameters = origin.get("parameters")
    interrupt = parameters.get("interrupt") if isinstance(parameters, dict) else None
    return GeneratedBy(path, document.get("sim"), command if isinstance(command, str) else None, inputs,
                       interrupt if isinstance(interrupt, bool) else None)


def _read_manifest(path: Path) -> dict[str, Any]:
    document = parse_document(path, read_text(path))  # the strict reader
    if not isinstance(document, dict) or document.get("schema") != f"{MANIFEST_SCHEMA}":
        raise InputError(str(path), f"'{MANIFEST_SCHEMA}'", field="schema",
                         got=document.get("schema") if isinstance(document, dict) else _kind_of(document))
    files = document.get("files")
    if not isinstance(files, list) or not all(
        isinstance(e, dict) and isinstance(e.get("file"), str) and e["file"]
        and not e["file"].startswith("/") and ".." not in e["file"].split("/")
        and (isinstance(e.get("sha256"), str) or isinstance(e.get("bytes"), int))
        for e in files
    ):
        raise InputError(str(path), "a list of {file, sha256} (or {file, bytes}) inside the folder", field="files")
    if "sim" in document and not (isinstance(document["sim"], str) and document["sim"]):
        raise InputError(str(path), "the name of the simulator the modules were generated for", field="sim",
                         got=document["sim"])
    return document


def _check_entry(manifest: Path, base: Path, entry: Mapping[str, Any], read: str | None = None) -> None:
    """Check one file the manifest names; ``read``: the sha256 of the bytes the caller read from
    it (a regular file), compared without reading it again."""
    if read is not None and "sha256" in entry:
        problem = None if read == entry["sha256"] else "its content is not the one the manifest names"
    else:
        problem = _entry_problem(base / entry["file"], entry)
    if problem is not None:
        raise AutocopError(
            f"{base / entry['file']}: {problem} ({manifest}): the folder is not one whole generation (a run that "
            "did not finish, or a file changed by hand); regenerate it, or 'autocop online --resume' a killed run"
        )


def _entry_problem(path: Path, entry: Mapping[str, Any]) -> str | None:
    """What is wrong with a file the manifest names, read here (None: nothing)."""
    try:
        info = os.stat(path)
    except OSError:
        return "missing"
    if not stat.S_ISREG(info.st_mode):
        return "not a regular file"
    if "sha256" in entry:
        return None if sha256_file(path) == entry["sha256"] else "its content is not the one the manifest names"
    if info.st_size < entry["bytes"]:
        return f"shorter ({info.st_size} bytes) than the manifest's {entry['bytes']}"
    return None


def check_generation_of(path: str | os.PathLike[str], origin: Mapping[str, Any] | None = None) -> None:
    """Check a file read on its own (a Q-table) against the generation it was written in: the
    manifest beside it when that names it (an online run's folder), and the trace its
    provenance says it was recorded with (``record --qtable-out``), when that trace is beside
    it. A file that is not what its generation says is one error naming it."""
    path = Path(path)
    manifest = path.parent / MANIFEST
    if manifest.is_file():
        document = _read_manifest(manifest)
        if any(entry["file"] == path.name for entry in document["files"]):
            for entry in document["files"]:
                _check_entry(manifest, path.parent, entry)
    trace = (origin or {}).get("trace")
    if isinstance(trace, Mapping) and isinstance(trace.get("file"), str) and "/" not in trace["file"]:
        beside = path.parent / trace["file"]
        if beside.is_file() and sha256_file(beside) != trace.get("sha256"):
            raise AutocopError(
                f"{path}: recorded with another {trace['file']} than the one beside it ({beside}): the two "
                "files are not one recording (a record that did not finish?); record them again"
            )


def _decoding_error(where: str, text: str, exc: Exception) -> InputError:
    """msgspec's error about a large file, as autocop's error line (without the value or its
    line: the file is not parsed again)."""
    message = str(exc)
    if isinstance(exc, msgspec.ValidationError):
        path, expected, got = _problem(message)
        return InputError(where, expected, field=field_name(path) or None, got=got)
    offset = re.search(r"\(byte (\d+)\)", message)
    line = None if offset is None else text.encode("utf-8")[: int(offset.group(1))].count(b"\n") + 1
    return InputError(where, "valid JSON", line=line, got=UnquotedText(_cut(message[:1].lower() + message[1:], 60)))


def _validation_error(document: Document, generic: Any, message: str) -> InputError:
    """msgspec's ``Expected `int`, got `str` - at `$.states[0].count``` as autocop's error line,
    with the value from the generic parse ``generic``."""
    path, expected, got = _problem(message)
    if got is not None and path:
        value: Any = generic
        for key in path:
            try:
                value = value[key]
            except (KeyError, IndexError, TypeError):
                break
        else:
            got = UnquotedText("null") if value is None else value
    return document.error(path, expected, got)


def _problem(message: str) -> tuple[list[str | int], str, object]:
    """(field path, what was expected, what was found: a JSON type name) of a msgspec error."""
    problem, _, at = message.partition(" - at `$")
    path = list(field_path(at.rstrip("`")))
    if match := re.match(r"Object missing required field `(.+)`", problem, re.DOTALL):
        return [*path, match.group(1)], "a value (the field is missing)", None
    if match := re.match(r"Object contains unknown field `(.+)`", problem, re.DOTALL):
        return [*path, match.group(1)], "a known field", None
    found = re.search(r", got `(.+?)`", problem)
    return path, _expected(problem), None if found is None else UnquotedText(_JSON_NAMES.get(found.group(1), found.group(1)))


def _expected(problem: str) -> str:
    """``Expected `int | null`, got `str``` -> ``an integer or null``."""
    match = re.match(r"Expected `(.+?)`(.*?)(, got `.+`)?\Z", problem)
    if match is None:
        return problem[:1].lower() + problem[1:]  # "Number out of range"
    names = [_JSON_NAMES.get(name, name) for name in match.group(1).split(" | ")]
    listed = names[0] if len(names) == 1 else ", ".join(names[:-1]) + " or " + names[-1]
    return listed + match.group(2)
