"""Writing output files safely and reproducibly.

Every file autocop writes goes through here: it is written to a temporary file beside the target
and renamed into place (never half written), and it carries a ``schema`` and a ``provenance``
block that names the autocop version, the inputs (file name and sha256), the parameters and the
seed. No timestamps and no absolute paths go into a file, so the same inputs and seed give
byte-identical outputs.
"""

from __future__ import annotations

import ctypes
import errno
import fcntl
import hashlib
import json
import math
import os
import re
import shutil
import stat
import sys
import tempfile
import time
from collections.abc import Iterable, Mapping
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Iterator, TextIO

import yaml

from autocop_cli import __version__
from autocop_cli.errors import AutocopError, InputError


def sha256_file(path: str | os.PathLike[str]) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as handle:
        for chunk in iter(lambda: handle.read(1 << 20), b""):
            digest.update(chunk)
    return digest.hexdigest()


def input_entry(path: str | os.PathLike[str]) -> dict[str, str]:
    """``{"file": name, "sha256": ...}`` of an input file, as provenance lists it."""
    return {"file": Path(path).name, "sha256": sha256_file(path)}


def provenance(
    command: str,
    inputs: Iterable[str | os.PathLike[str] | Mapping[str, str]] = (),
    parameters: Mapping[str, Any] | None = None,
    seed: int | None = None,
) -> dict[str, Any]:
    """The provenance block of an output file (SPEC §1). An input is a path (hashed now) or an
    entry ``{"file": name, "sha256": ...}`` hashed when it was read (by a run whose inputs may
    change or go while it runs)."""
    return {
        "autocop": __version__,
        "command": command,
        "inputs": [dict(p) if isinstance(p, Mapping) else input_entry(p) for p in inputs],
        "parameters": dict(parameters or {}),
        "seed": seed,
    }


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


# ---- one writer at a time ------------------------------------------------------------------------
#
# A writer holds the lock of its output for as long as it writes: an fcntl lock on
# ``.NAME.lock`` beside the output (a file or a folder), removed when the writer is done. A
# second process writing the same output waits for it (``LOCK_WAIT_SECONDS``), or is refused
# at once (``wait=0``, the online loop, which holds its folder for the whole run). Locks are
# re-entrant within a process, and the lock of a folder covers what is inside it. A lock file
# left by a killed writer holds no lock: the next writer takes it and removes it.

_held: dict[str, list] = {}  # lock path -> [fd, depth]
_held_folders: set[Path] = set()  # the outputs whose locks this process holds


@contextmanager
def output_lock(target: str | os.PathLike[str], *, wait: float = LOCK_WAIT_SECONDS) -> Iterator[None]:
    """Hold the lock of the output ``target`` (a file or folder, followed if it is a link)."""
    real = Path(os.path.realpath(target))
    if not _held_folders.isdisjoint(real.parents):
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
    _held_folders.add(real)
    try:
        yield
    finally:
        _held_folders.discard(real)
        del _held[lock]
        try:
            os.unlink(lock)  # while holding it: a waiter re-checks that its file is still the lock
        except FileNotFoundError:
            pass
        os.close(fd)


def _acquire(lock: str, target: Any, wait: float) -> int:
    deadline = time.monotonic() + wait
    while True:
        fd = os.open(lock, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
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
        with open(target, mode, encoding=encoding, newline=newline) as handle:
            yield handle
        return
    with output_lock(target):
        target.parent.mkdir(parents=True, exist_ok=True)
        _clean_stale(target.parent, target.name)
        fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.tmp-", dir=target.parent)
        try:
            os.chmod(tmp, _FILE_MODE)  # mkstemp makes 0600; outputs are ordinary files
            with os.fdopen(fd, mode, encoding=encoding, newline=newline) as handle:
                yield handle
            os.replace(tmp, target)
        except BaseException:
            try:
                os.unlink(tmp)
            except FileNotFoundError:
                pass
            raise


def atomic_write_text(path: str | os.PathLike[str], text: str) -> None:
    with atomic_open(path) as handle:
        handle.write(text)


def atomic_replace_dir(
    target: str | os.PathLike[str], files: Mapping[str, str], *, manifest: Mapping[str, Any] | None = None
) -> None:
    """Replace the folder ``target`` by one holding exactly ``files`` (relative name -> text)
    and, given ``manifest`` (a provenance block), ``manifest.json`` naming each with its sha256.

    The new folder is built beside the old one (``.NAME.stage-*``), its manifest written last,
    and swapped in by one atomic exchange of the two folders, so a reader or a crash sees the
    previous folder or the new one, whole. A link to a folder is followed (it stays a link).
    Staging folders left by an interrupted writer are removed first."""
    requested = Path(target)
    if requested.is_symlink() and not requested.is_dir():
        raise AutocopError(f"{requested}: a link to nothing; give a folder")
    target = Path(os.path.realpath(requested))
    with output_lock(target):
        target.parent.mkdir(parents=True, exist_ok=True)
        _clean_stale(target.parent, target.name)
        staging = Path(tempfile.mkdtemp(prefix=f".{target.name}.stage-", dir=target.parent))
        try:
            os.chmod(staging, _FILE_MODE | 0o111)  # mkdtemp makes 0700
            for name, text in files.items():
                dest = staging / name
                dest.parent.mkdir(parents=True, exist_ok=True)
                with open(dest, "w", encoding="utf-8", newline="") as handle:
                    handle.write(text)
            if manifest is not None:
                digests = {name: sha256_text(text) for name, text in files.items()}
                write_manifest(staging, digests, manifest)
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
    atomic_write_text(Path(folder) / MANIFEST, dump_json(manifest_document(digests, origin, **fields)))


# libyaml's loader is about 5x faster on large options files; PyYAML falls back to pure Python.
_Loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class _Dumper(yaml.SafeDumper):
    """Block style for mappings, flow style for short lists of scalars (states, action lists)."""


def _represent_list(dumper: yaml.SafeDumper, data: list[Any]) -> yaml.Node:
    flow = all(isinstance(item, (int, float, str, bool)) or item is None for item in data)
    return dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=flow)


_Dumper.add_representer(list, _represent_list)
_Dumper.add_representer(tuple, _represent_list)


def dump_yaml(document: Mapping[str, Any]) -> str:
    """Deterministic YAML: keys in insertion order, lists of scalars on one line."""
    return yaml.dump(
        dict(document), Dumper=_Dumper, sort_keys=False, allow_unicode=True, width=100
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


def dump_json(document: Mapping[str, Any]) -> str:
    return json.dumps(document, separators=(",", ":"), ensure_ascii=False) + "\n"


def load_document(path: str | os.PathLike[str], schema: str) -> dict[str, Any]:
    """Read a YAML or JSON file written by autocop and check its ``schema`` field.

    ``schema`` is the expected name without the version (``autocop/options``); version 1 is the
    only one so far.
    """
    try:
        with open(path, encoding="utf-8") as handle:
            document = yaml.load(handle, Loader=_Loader)
    except FileNotFoundError:
        raise AutocopError(f"{path}: no such file") from None
    except UnicodeDecodeError as exc:
        raise InputError(str(path), "UTF-8 text", got=f"byte {exc.object[exc.start]:#x}") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line = None if mark is None else mark.line + 1
        raise InputError(str(path), "valid YAML or JSON", line=line, got=str(exc).splitlines()[0]) from None
    if not isinstance(document, dict):
        raise InputError(str(path), f"a {schema} document (a mapping)", got=type(document).__name__)
    found = document.get("schema")
    if found != f"{schema}@1":
        raise InputError(str(path), f"'{schema}@1'", field="schema", got=found)
    return document


def check_manifest(module_folder: str | os.PathLike[str]) -> Path | None:
    """Check the generation a folder of modules belongs to; return its manifest (None: the
    folder has none, it was made by hand).

    The manifest is ``DIR/manifest.json`` (a ``generate`` folder) or ``DIR/../manifest.json``
    when its ``modules`` field names ``DIR`` (an online run's ``py/``). Every file it names must
    have its sha256 (an append-only file at least its length), and every module in the folder
    must be named: otherwise one error naming the file."""
    folder = Path(module_folder)
    for base, prefix in ((folder, ""), (folder.parent, folder.name + "/")):
        path = base / MANIFEST
        if not path.is_file():
            continue
        document = _read_manifest(path)
        if prefix and document.get("modules") != folder.name:
            continue
        names = {entry["file"] for entry in document["files"]}
        for entry in document["files"]:
            _check_entry(path, base, entry)
        for module in sorted(os.listdir(folder)):
            if module.endswith(".py") and not module.startswith(".") and prefix + module not in names:
                raise AutocopError(
                    f"{folder / module}: not in {path}: the folder mixes files of two generations "
                    "(a run that did not finish, or a module added by hand: delete the manifest to "
                    "take the folder as made by hand)"
                )
        return path
    return None


def _read_manifest(path: Path) -> dict[str, Any]:
    try:
        document = json.loads(path.read_bytes())
    except (OSError, ValueError) as exc:
        raise InputError(str(path), "a manifest (JSON)", got=str(exc).splitlines()[0]) from None
    if not isinstance(document, dict) or document.get("schema") != f"{MANIFEST_SCHEMA}":
        raise InputError(str(path), f"'{MANIFEST_SCHEMA}'", field="schema",
                         got=document.get("schema") if isinstance(document, dict) else type(document).__name__)
    files = document.get("files")
    if not isinstance(files, list) or not all(
        isinstance(e, dict) and isinstance(e.get("file"), str) and e["file"]
        and not e["file"].startswith("/") and ".." not in e["file"].split("/")
        and (isinstance(e.get("sha256"), str) or isinstance(e.get("bytes"), int))
        for e in files
    ):
        raise InputError(str(path), "a list of {file, sha256} (or {file, bytes}) inside the folder", field="files")
    return document


def _check_entry(manifest: Path, base: Path, entry: Mapping[str, Any]) -> None:
    path = base / entry["file"]
    problem = None
    try:
        info = os.stat(path)
    except OSError:
        info = None
    if info is None or not stat.S_ISREG(info.st_mode):
        problem = "missing" if info is None else "not a regular file"
    elif "sha256" in entry and sha256_file(path) != entry["sha256"]:
        problem = "its content is not the one the manifest names"
    elif "sha256" not in entry and info.st_size < entry["bytes"]:
        problem = f"shorter ({info.st_size} bytes) than the manifest's {entry['bytes']}"
    if problem is not None:
        raise AutocopError(
            f"{path}: {problem} ({manifest}): the folder is not one whole generation (a run that "
            "did not finish, or a file changed by hand); regenerate it, or 'autocop online --resume' a killed run"
        )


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
