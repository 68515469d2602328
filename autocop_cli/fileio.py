"""Writing output files safely and reproducibly.

Every file autocop writes goes through here: it is written to a temporary file beside the target
and renamed into place (never half written), and it carries a ``schema`` and a ``provenance``
block that names the autocop version, the inputs (file name and sha256), the parameters and the
seed. No timestamps and no absolute paths go into a file, so the same inputs and seed give
byte-identical outputs.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import re
import shutil
import tempfile
from collections.abc import Callable, Iterable, Mapping, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Iterator, TextIO

import msgspec
import yaml

from autocop_cli import __version__
from autocop_cli.errors import AutocopError, InputError


def sha256_file(path: str | os.PathLike[str]) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as handle:
        for chunk in iter(lambda: handle.read(1 << 20), b""):
            digest.update(chunk)
    return digest.hexdigest()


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


def _file_mode() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return 0o666 & ~mask


_FILE_MODE = _file_mode()


@contextmanager
def atomic_open(path: str | os.PathLike[str], mode: str = "w") -> Iterator[TextIO]:
    """Open a temporary file beside ``path``; rename it over ``path`` only if the block succeeds."""
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    try:
        os.chmod(tmp, _FILE_MODE)  # mkstemp makes 0600; outputs are ordinary files
        encoding = None if "b" in mode else "utf-8"
        newline = None if "b" in mode else ""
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


def atomic_replace_dir(target: str | os.PathLike[str], files: Mapping[str, str | bytes]) -> None:
    """Replace the folder ``target`` by one holding exactly ``files`` (relative name -> text, or
    bytes for a binary file such as a PNG).

    The new folder is built beside the old one and swapped in by renames, so a failure while
    writing leaves the previous folder exactly as it was.
    """
    target = Path(target)
    target.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f".{target.name}.", dir=target.parent))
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
        if target.exists():
            old = target.with_name(f".{target.name}.old")
            if old.exists():
                shutil.rmtree(old)
            os.replace(target, old)
            try:
                os.replace(staging, target)
            except BaseException:
                os.replace(old, target)  # put the previous folder back before reporting
                raise
            shutil.rmtree(old)
        else:
            os.replace(staging, target)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise


# libyaml parses about 5x faster than pure-Python PyYAML (the strict reader below uses its events).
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


def read_text(path: str | os.PathLike[str]) -> str:
    """The text of a UTF-8 file autocop reads (a UTF-8 byte order mark is skipped); a missing,
    oversized, UTF-16 or non-UTF-8 file is one ``InputError`` naming it."""
    where = str(path)
    try:
        with open(path, "rb") as handle:
            data = handle.read(MAX_DOCUMENT_BYTES + 1)
    except FileNotFoundError:
        raise AutocopError(f"{where}: no such file") from None
    except IsADirectoryError:
        raise AutocopError(f"{where}: expected a file, got a folder") from None
    except OSError as exc:
        raise AutocopError(f"{where}: cannot read the file: {exc.strerror}") from None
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
        raise InputError(where, "a finite number", got=UnquotedText(str(exc)[:40])) from None
    except _TooLong:
        raise InputError(where, f"an integer of at most {MAX_INT_DIGITS} digits") from None
    except RecursionError:
        raise InputError(where, f"at most {MAX_DEPTH} levels of nesting") from None
    _check_tree(where, value)
    return value


class _NotFinite(Exception):
    pass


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
        for event in yaml.parse(text, Loader=_Loader):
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
    stack: list[list[Any]] = []  # open containers: [is a mapping, expects a key, items so far]
    path: list[Any] = []
    best, best_depth = None, -1
    try:
        for event in yaml.parse(text, Loader=_Loader):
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
        if os.path.getsize(path) > MAX_GENERIC_BYTES:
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


def load_plain(path: str | os.PathLike[str], schema: str) -> dict[str, Any]:
    """A small YAML or JSON file of ``schema`` as plain data, parsed strictly
    (``parse_document``), for a reader that checks the fields it uses and leaves the others
    alone (``autocop report`` reads evaluations whatever metrics they have)."""
    return _schema_document(str(path), read_text(path), schema)


def _schema_document(where: str, text: str, schema: str) -> dict[str, Any]:
    """``text`` parsed strictly, checked to be a mapping whose ``schema`` is ``schema@1``."""
    generic = parse_document(where, text)
    if not isinstance(generic, dict):
        raise InputError(where, f"an {schema} document (a mapping)", got=_kind_of(generic))
    found = generic.get("schema")
    if found != f"{schema}@1":
        raise InputError(where, f"'{schema}@1'", line=line_of(where, ("schema",)), field="schema", got=found)
    return generic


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
