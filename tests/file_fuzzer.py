"""A seeded mutator of the YAML and JSON files autocop reads (options, adaptations, Q-tables,
--config), and the judge of what a reader did with each mutant.

A reader has three allowed outcomes: it reads a valid file correctly (the content equals what an
independent strict parse of the same text says), or it refuses the file with one ``AutocopError``
line that names it. Anything else is a finding: a traceback (any other exception), an error line
that does not name the file, or a silent acceptance (a value read from a file the rules refuse,
or read differently from what the file says). ``tests/test_file_fuzz.py`` runs a few hundred
mutants; ``benchmarks/fuzz_files.py`` runs thousands and reports time and memory per input.
"""

from __future__ import annotations

import json
import math
import random
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from autocop_cli.agent import QTable, load_qtable, save_qtable
from autocop_cli.errors import AutocopError
from autocop_cli.fileio import MAX_DEPTH, MAX_INT_DIGITS, read_config
from autocop_cli.learning import Adaptation, read_adaptations, write_adaptations
from autocop_cli.mining import MineParams, Option, OptionSet, StateOptions, read_options, write_options

# ---- valid seeds --------------------------------------------------------------------------------


def seed_files(folder: Path) -> dict[str, Path]:
    """One valid file of each kind, as autocop writes it (and a hand-written YAML of two)."""
    folder.mkdir(parents=True, exist_ok=True)
    states = (
        StateOptions((60, 0, 1), (Option(("steer_left", "steer_right"), 5, -0.25), Option(("straight", "steer_left"), 2, 1.5))),
        StateOptions((2, 3, False), (Option(("east", "Context_2_4_false"), 3, 0.5),)),
    )
    files = {kind: folder / name for kind, name in (
        ("options", "options.yaml"), ("options-yaml", "hand-options.yaml"), ("adaptations", "adaptations.yaml"),
        ("adaptations-yaml", "hand-adaptations.yaml"), ("qtable", "qtable.json"), ("config", "config.yaml"),
    )}
    option_set = OptionSet(states, {"sim": "driving", "params": {"speed_limit": 60}}, MineParams(),
                           {"command": "mine"}, ((60, 0, 4),))
    write_options(files["options"], option_set)
    files["options-yaml"].write_text(yaml.safe_dump(json.loads(files["options"].read_text()), sort_keys=False))
    adaptations = [Adaptation("Context_60_0_1", (60, 0, 1), ("steer_left", "steer_right"), 7.25, 7.3, 656),
                   Adaptation("Context_2_3_false", (2, 3, False), ("south", "dropoff"), 1.0, 0.5, 4)]
    write_adaptations(files["adaptations"], adaptations, actions=["steer_left", "steer_right", "south", "dropoff"],
                      sim={"sim": "warehouse", "params": {}}, qtable="qtable.json", provenance={"seed": 0})
    files["adaptations-yaml"].write_text(yaml.safe_dump(json.loads(files["adaptations"].read_text()), sort_keys=False))
    table = QTable(["a", "b"], {(1,): [0.5, -1.25], (2, True): [0.0, 3.0]}, {(1,): {("a", "b"): 0.75}})
    save_qtable(files["qtable"], table, sim={"sim": "driving", "params": {}}, provenance={"seed": 0})
    files["config"].write_text("speed_limit: 80\nspawn_probability: 0.25\nreward_crash: -8.0\ntraffic: true\n")
    return files


READERS: dict[str, Callable[[Path], Any]] = {
    "options": read_options, "options-yaml": read_options, "adaptations": read_adaptations,
    "adaptations-yaml": read_adaptations, "qtable": load_qtable, "config": read_config,
}

# ---- mutations ----------------------------------------------------------------------------------

CHARACTERS = list('{}[]:,"\\&*!#-.e\n\t ') + ["\x00", "\x85", "é", "0", "9", "'", "|", ">", "%", "@", "`"]
SNIPPETS = [
    "*a", "&a [1, 2]", "!!python/object/apply:os.system ['touch PWNED']", "!!binary aGk=", "NaN", ".nan",
    "-.inf", "1e999", "9" * 5000, '"\\ud800"', "[" * 300 + "]" * 300, "{" * 100, "~", "null", "true",
    "2001-12-14", "0x1F", "1_000", "? [1]\n: x", "---\nx: 1", '"k": 1, "k": 2', "\ufeff", "<<: {a: 1}",
]


def mutate(text: str, rng: random.Random) -> str | bytes:
    """One mutant of ``text``: 1-3 random edits of its characters, lines or parsed value."""
    for _ in range(rng.randint(1, 3)):
        choice = rng.randrange(10)
        lines = text.split("\n")
        if choice == 0 and text:  # replace a character
            i = rng.randrange(len(text))
            text = text[:i] + rng.choice(CHARACTERS) + text[i + 1:]
        elif choice == 1 and text:  # delete a span
            i = rng.randrange(len(text))
            text = text[:i] + text[i + rng.randint(1, 20):]
        elif choice == 2:  # duplicate a line (a repeated key, a repeated item)
            i = rng.randrange(len(lines))
            lines.insert(i, lines[i])
            text = "\n".join(lines)
        elif choice == 3:  # swap two lines
            i, j = rng.randrange(len(lines)), rng.randrange(len(lines))
            lines[i], lines[j] = lines[j], lines[i]
            text = "\n".join(lines)
        elif choice in (4, 5):  # a hostile snippet at a random place
            i = rng.randrange(len(text) + 1)
            text = text[:i] + rng.choice(SNIPPETS) + text[i:]
        elif choice in (6, 7, 8):  # change one value of the parsed document
            text = _mutate_value(text, rng)
        else:  # the bytes themselves
            data = text.encode("utf-8", "surrogatepass")
            return rng.choice([b"\xff\xfe" + text.encode("utf-16-le", "surrogatepass"), b"\xef\xbb\xbf" + data,
                               data[: rng.randrange(len(data) + 1)], data.replace(b"e", b"\xc3", 1)])
    return text


def _mutate_value(text: str, rng: random.Random) -> str:
    try:
        document = json.loads(text)
        as_json = True
    except (ValueError, RecursionError):
        try:
            document = yaml.safe_load(text)
        except (yaml.YAMLError, ValueError, RecursionError):
            return text
        as_json = False
    nodes: list[tuple[Any, Any]] = []  # (container, key or index)

    def walk(value: Any) -> None:
        if isinstance(value, dict):
            for key in list(value):
                nodes.append((value, key))
                walk(value[key])
        elif isinstance(value, list):
            for i, item in enumerate(value):
                nodes.append((value, i))
                walk(item)

    walk(document)
    if not nodes:
        return text
    container, key = rng.choice(nodes)
    replacement = rng.choice([
        None, True, 0, -1, 1.5, 10**30, "", "x", "Context_1", [], [1], {}, {"x": 1}, float("nan"),
        float("inf"), "a\udc80", [1] * 40, container[key], [container[key]],
    ])
    action = rng.randrange(3)
    if action == 0 or not isinstance(container, dict):
        container[key] = replacement
    elif action == 1:
        del container[key]
    else:
        container[f"extra_{rng.randrange(9)}"] = replacement
    if as_json:
        return json.dumps(document, ensure_ascii=rng.random() < 0.5, indent=rng.choice([None, 1]))
    return yaml.safe_dump(document, sort_keys=False, allow_unicode=True)


# ---- the oracle ---------------------------------------------------------------------------------


LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml: PyYAML's pure loader refuses tabs in words


class Refused(Exception):
    """The rules of docs/untrusted-input.md refuse this text."""


def oracle(data: bytes) -> Any:
    """What the file says, parsed independently of autocop (json or PyYAML, then the rules)."""
    if data.startswith((b"\xff\xfe", b"\xfe\xff")):
        raise Refused("UTF-16")
    data = data.removeprefix(b"\xef\xbb\xbf")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        raise Refused("not UTF-8") from None
    try:
        if text.lstrip()[:1] not in ("{", "["):
            raise ValueError
        value = json.loads(text, object_pairs_hook=_no_duplicates)
    except _Duplicate:
        raise Refused("duplicate key") from None
    except RecursionError:
        raise Refused("deep") from None
    except ValueError as exc:
        if "Exceeds the limit" in str(exc):
            raise Refused("huge integer") from None
        value = _yaml_oracle(text)
    _check_rules(value, 0)
    return value


class _Duplicate(Exception):
    pass


def _no_duplicates(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    if len({k for k, _ in pairs}) != len(pairs):
        raise _Duplicate
    return dict(pairs)


def _yaml_oracle(text: str) -> Any:
    try:
        documents = list(yaml.compose_all(text, Loader=LOADER))
    except (yaml.YAMLError, RecursionError, ValueError):
        raise Refused("not YAML") from None
    if len(documents) > 1:
        raise Refused("two documents")
    seen: set[int] = set()

    def check(node: Any, depth: int) -> None:
        if node is None:
            return
        if id(node) in seen:
            raise Refused("alias")
        seen.add(id(node))
        if depth > MAX_DEPTH:
            raise Refused("deep")
        if node.tag not in ("tag:yaml.org,2002:str", "tag:yaml.org,2002:int", "tag:yaml.org,2002:float",
                            "tag:yaml.org,2002:bool", "tag:yaml.org,2002:null", "tag:yaml.org,2002:seq",
                            "tag:yaml.org,2002:map"):
            raise Refused(f"tag {node.tag}")
        if isinstance(node, yaml.MappingNode):
            keys = [k.value for k, _ in node.value]
            if len(set(keys)) != len(keys):
                raise Refused("duplicate key")
            for k, v in node.value:
                if k.tag != "tag:yaml.org,2002:str" or "<<" == k.value:
                    raise Refused("non-string key")
                check(k, depth + 1)
                check(v, depth + 1)
        elif isinstance(node, yaml.SequenceNode):
            for item in node.value:
                check(item, depth + 1)
        elif node.tag == "tag:yaml.org,2002:int" and len(node.value.lstrip("+-").replace("_", "")) > MAX_INT_DIGITS:
            raise Refused("huge integer")

    check(documents[0] if documents else None, 0)
    try:
        return yaml.load(text, Loader=LOADER)
    except (yaml.YAMLError, ValueError):
        raise Refused("not YAML") from None


def _check_rules(value: Any, depth: int) -> None:
    if depth > MAX_DEPTH:
        raise Refused("deep")
    if isinstance(value, dict):
        for key, member in value.items():
            if not isinstance(key, str):
                raise Refused("non-string key")
            _check_rules(key, depth + 1)
            _check_rules(member, depth + 1)
    elif isinstance(value, list):
        for member in value:
            _check_rules(member, depth + 1)
    elif isinstance(value, float) and not math.isfinite(value):
        raise Refused("non-finite")
    elif isinstance(value, int) and not isinstance(value, bool) and len(str(abs(value))) > MAX_INT_DIGITS:
        raise Refused("huge integer")
    elif isinstance(value, str):
        try:
            value.encode("utf-8")
        except UnicodeEncodeError:
            raise Refused("lone surrogate") from None


def content(kind: str, result: Any) -> Any:
    """What a reader's result says, in the terms of the file (to compare with the oracle)."""
    if kind.startswith("options"):
        return [[list(s.state), [[list(o.actions), o.count, round(o.mean_return, 6)] for o in s.options]] for s in result.states]
    if kind.startswith("adaptations"):
        return [list(result.actions), [[a.context, list(a.state), list(a.actions), a.q, a.best_atomic_q, a.count]
                                       for a in result.adaptations]]
    if kind == "qtable":
        atomic = [[list(k), v] for k, v in result.atomic.items()]
        options = [[list(k), sorted(([list(a), q] for a, q in v.items()), key=repr)] for k, v in result.options.items()]
        return [result.actions, sorted(atomic, key=repr), sorted(options, key=repr)]
    return result


def said(kind: str, document: Any) -> Any:
    """The same from the oracle's document (which the reader accepted, so it has the fields)."""
    if kind.startswith("options"):
        return [[s["state"], [[o["actions"], o["count"], round(float(o["mean_return"]), 6)] for o in s["options"]]]
                for s in document["states"]]
    if kind.startswith("adaptations"):
        return [document["actions"], [[a["context"], a["state"], a["actions"], float(a["q"]), float(a["best_atomic_q"]), a["count"]]
                                      for a in document.get("adaptations") or []]]
    if kind == "qtable":
        atomic = [[s["state"], [float(v) for v in s["atomic"]]] for s in document["states"]]
        options = [[s["state"], sorted(([o["actions"], float(o["q"])] for o in s["options"]), key=repr)]
                   for s in document["states"] if s.get("options")]
        return [document["actions"], sorted(atomic, key=repr), sorted(options, key=repr)]
    return {} if document is None else document  # an empty --config file sets nothing


# ---- the judge ----------------------------------------------------------------------------------


@dataclass
class Verdicts:
    read: int = 0
    refused: int = 0
    findings: list[str] = field(default_factory=list)
    slowest: float = 0.0


def judge(kind: str, path: Path, verdicts: Verdicts) -> None:
    """Run the reader of ``kind`` on ``path`` and record what it did."""
    data = path.read_bytes()
    started = time.perf_counter()
    try:
        result = READERS[kind](path)
    except AutocopError as exc:
        message = str(exc)
        if "\n" in message or not message.startswith(str(path)):
            verdicts.findings.append(f"{kind}: an error line that does not name the file: {message[:200]}")
        verdicts.refused += 1
        result = None
    except Exception as exc:  # a traceback for the user
        verdicts.findings.append(f"{kind}: {type(exc).__name__}: {str(exc)[:200]} on {data[:200]!r}")
        return
    finally:
        verdicts.slowest = max(verdicts.slowest, time.perf_counter() - started)
    if result is None:
        return
    verdicts.read += 1
    try:
        document = oracle(data)
    except Refused as why:
        verdicts.findings.append(f"{kind}: accepted a file the rules refuse ({why}): {data[:200]!r}")
        return
    try:
        expected = said(kind, document)
    except (KeyError, TypeError, AttributeError):
        expected = "a document without the fields the reader found"
    if content(kind, result) != expected:
        verdicts.findings.append(f"{kind}: read differently from what the file says: {data[:200]!r}")


def campaign(folder: Path, mutants_per_kind: int, seed: int = 0) -> Verdicts:
    """Mutate each seed file ``mutants_per_kind`` times and judge every mutant (the seeds too)."""
    rng = random.Random(seed)
    verdicts = Verdicts()
    seeds = seed_files(folder / "seeds")
    for kind, source in seeds.items():
        judge(kind, source, verdicts)
        text = source.read_text(encoding="utf-8")
        for i in range(mutants_per_kind):
            mutant = mutate(text, rng)
            path = folder / f"{kind}-{i}{source.suffix}"
            if isinstance(mutant, bytes):
                path.write_bytes(mutant)
            else:
                path.write_bytes(mutant.encode("utf-8", "surrogatepass"))
            judge(kind, path, verdicts)
            path.unlink()
    return verdicts
