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


def atomic_replace_dir(target: str | os.PathLike[str], files: Mapping[str, str]) -> None:
    """Replace the folder ``target`` by one holding exactly ``files`` (relative name -> text).

    The new folder is built beside the old one and swapped in by renames, so a failure while
    writing leaves the previous folder exactly as it was.
    """
    target = Path(target)
    target.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f".{target.name}.", dir=target.parent))
    try:
        os.chmod(staging, _FILE_MODE | 0o111)  # mkdtemp makes 0700
        for name, text in files.items():
            dest = staging / name
            dest.parent.mkdir(parents=True, exist_ok=True)
            with open(dest, "w", encoding="utf-8", newline="") as handle:
                handle.write(text)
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
