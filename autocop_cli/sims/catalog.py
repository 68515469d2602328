"""What autocop knows about each simulator: tuned hyperparameters, budgets that converge, and for
Gymnasium's toy-text environments their action names, state variables and goals.

The bundled ``catalog.yaml`` (package data) is keyed by simulator (``driving``, ``warehouse``,
``gymnasium:Taxi-v4``, ...). An entry may have:

* ``hyperparams``: ``alpha`` (learning rate), ``gamma`` (discount), ``epsilon`` (exploration
  while learning: record, learn, online), ``epsilon_exploit`` (exploration while exploiting:
  run, evaluate);
* ``learning``: the learner's settings (``learn``'s ``--decision-cost``, ``--tolerance``,
  ``--match-options``, ``--option-init``, ``--intra-option``) tuned for the simulator;
* ``budget``: per command (``record``, ``learn``, ``evaluate``) ``{steps: N}`` or
  ``{episodes: N}``, used when the command is given neither ``--ticks`` (``--decisions``) nor ``--episodes``;
* Gymnasium only: ``actions`` (names in index order), ``state`` (``names`` of the variables an
  integer observation decodes into and their ``radices``: the observation is the mixed-radix
  number ``((v0 * r1 + v1) * r2 + v2) ...``, Taxi's ``encode``), and ``goals`` (goal events,
  each a rule of ``sims.rules``, in the order they are tried).

A user's file (``--hyperparams FILE.yaml``, the RL Zoo's layout) has the same keys and gives
``hyperparams``, ``budget`` and ``learning`` only; its values replace the bundled ones key by
key.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from functools import cache
from importlib import resources
from typing import Any

import yaml

from autocop_cli.errors import InputError
from autocop_cli.fileio import read_text

HYPERPARAMS = ("alpha", "gamma", "epsilon", "epsilon_exploit")
COMMANDS = ("record", "learn", "evaluate")
_USER_SECTIONS = ("hyperparams", "budget", "learning")
_BUNDLED_SECTIONS = (*_USER_SECTIONS, "actions", "state", "goals")
# the learner's settings an entry may tune (learning.LearnParams), with a check of each value
LEARNING = {
    "intra_option": ("true or false", lambda v: isinstance(v, bool)),
    "match_options": ("true or false", lambda v: isinstance(v, bool)),
    "option_init": ("mean_return or zero", lambda v: v in ("mean_return", "zero")),
    "tolerance": ("a number >= 0", lambda v: isinstance(v, (int, float)) and not isinstance(v, bool) and 0 <= v < math.inf),
    "decision_cost": ("a number >= 0", lambda v: isinstance(v, (int, float)) and not isinstance(v, bool) and 0 <= v < math.inf),
}


@dataclass(frozen=True)
class Entry:
    """One simulator's entry (all parts optional)."""

    hyperparams: dict[str, float] = field(default_factory=dict)
    budget: dict[str, dict[str, int]] = field(default_factory=dict)  # command -> {steps|episodes: N}
    actions: tuple[str, ...] | None = None
    state_names: tuple[str, ...] | None = None
    radices: tuple[int, ...] | None = None
    goals: dict[str, str] = field(default_factory=dict)  # event -> rule
    learning: dict[str, Any] = field(default_factory=dict)  # the learner's settings (LEARNING)


def entry(spec: str, user_file: str | os.PathLike[str] | None = None) -> Entry:
    """The bundled entry of ``spec`` with the user's file (``--hyperparams``) over it."""
    bundled = _bundled().get(spec, Entry())
    if user_file is None:
        return bundled
    mine = read_catalog(user_file, _USER_SECTIONS).get(spec)
    if mine is None:
        return bundled
    budget = {**bundled.budget, **mine.budget}
    return Entry({**bundled.hyperparams, **mine.hyperparams}, budget, bundled.actions,
                 bundled.state_names, bundled.radices, bundled.goals, {**bundled.learning, **mine.learning})


def hyperparams(
    spec: str,
    *,
    user_file: str | os.PathLike[str] | None = None,
    recorded: Mapping[str, Any] | None = None,
    flags: Mapping[str, float | None] | None = None,
) -> dict[str, float]:
    """The hyperparameters in force for ``spec``: each from the first that gives it of the
    command-line ``flags``, the user's file, ``recorded`` (what the trace was recorded with:
    ``learn`` and ``online`` continue with it), the bundled catalog; absent ones keep the
    learner's defaults."""
    chosen: dict[str, float] = {}
    bundled = _bundled().get(spec, Entry()).hyperparams
    mine = read_catalog(user_file, _USER_SECTIONS).get(spec, Entry()).hyperparams if user_file is not None else {}
    for source in (bundled, {k: v for k, v in (recorded or {}).items() if k in HYPERPARAMS}, mine,
                   {k: v for k, v in (flags or {}).items() if v is not None}):
        chosen.update(source)
    return chosen


def budget(spec: str, command: str, user_file: str | os.PathLike[str] | None = None) -> dict[str, int]:
    """``{"steps": N}`` or ``{"episodes": N}`` for ``command`` on ``spec``, or ``{}``."""
    return dict(entry(spec, user_file).budget.get(command, {}))


@cache
def _bundled() -> dict[str, Entry]:
    source = resources.files("autocop_cli.sims").joinpath("catalog.yaml")
    with resources.as_file(source) as path:
        return read_catalog(path, _BUNDLED_SECTIONS)


def read_catalog(path: str | os.PathLike[str], sections: tuple[str, ...] = _USER_SECTIONS) -> dict[str, Entry]:
    """Read a catalog file; a bad key or value raises ``InputError`` with its line."""
    where = str(path)
    text = read_text(path)  # a missing file, a folder, bad bytes: one line each
    try:
        node = yaml.compose(text, Loader=yaml.SafeLoader)
        document = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        raise InputError(where, "valid YAML", line=None if mark is None else mark.line + 1,
                         got=str(exc).splitlines()[0]) from None
    lines = _key_lines(node)
    if document is None:
        return {}
    if not isinstance(document, dict):
        raise InputError(where, "a mapping of simulators to their hyperparameters", line=1, got=type(document).__name__)
    entries = {}
    for spec, body in document.items():
        def bad(path: tuple, expected: str, got: Any) -> InputError:
            return InputError(where, expected, line=lines.get((spec, *path)) or lines.get((spec,)),
                              field=".".join(str(p) for p in (spec, *path)), got=got)

        if not isinstance(spec, str):
            raise InputError(where, "a simulator name as the key", got=spec)
        if not isinstance(body, dict):
            raise bad((), f"a mapping of {', '.join(sections)}", body)
        for key in body:
            if key not in sections:
                raise bad((key,), f"one of {', '.join(sections)}", key)
        entries[spec] = Entry(
            _hyperparams(body.get("hyperparams") or {}, bad),
            _budgets(body.get("budget") or {}, bad),
            *_names(body, bad),
            goals=_goals(body.get("goals") or {}, bad),
            learning=_learning(body.get("learning") or {}, bad),
        )
    return entries


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


# each hyperparameter: what a valid value is, and the check of one
_HYPERPARAM_CHECKS = {
    name: ("a number in (0, 1]", lambda v: _is_number(v) and 0 < v <= 1) if name == "alpha"
    else ("a number in [0, 1]", lambda v: _is_number(v) and 0 <= v <= 1)
    for name in HYPERPARAMS
}


def _hyperparams(values: Any, bad: Any) -> dict[str, float]:
    return {name: float(value) for name, value in _checked("hyperparams", values, _HYPERPARAM_CHECKS, bad).items()}


def _checked(section: str, values: Any, checks: Mapping[str, tuple[str, Callable[[Any], bool]]], bad: Any) -> dict[str, Any]:
    """``values``, a mapping of the names in ``checks``, each value valid by its check."""
    if not isinstance(values, dict):
        raise bad((section,), f"a mapping of {', '.join(checks)}", values)
    for name, value in values.items():
        if name not in checks:
            raise bad((section, name), f"one of {', '.join(checks)}", name)
        expected, valid = checks[name]
        if not valid(value):
            raise bad((section, name), expected, value)
    return dict(values)


def _budgets(values: Any, bad: Any) -> dict[str, dict[str, int]]:
    if not isinstance(values, dict):
        raise bad(("budget",), f"a mapping of {', '.join(COMMANDS)}", values)
    checked = {}
    for command, amount in values.items():
        if command not in COMMANDS:
            raise bad(("budget", command), f"one of {', '.join(COMMANDS)}", command)
        if not (isinstance(amount, dict) and len(amount) == 1 and next(iter(amount)) in ("steps", "episodes")
                and isinstance(next(iter(amount.values())), int) and not isinstance(next(iter(amount.values())), bool)
                and next(iter(amount.values())) >= 1):
            raise bad(("budget", command), "{steps: N} or {episodes: N} with N >= 1", amount)
        checked[command] = dict(amount)
    return checked


def _names(body: Mapping[str, Any], bad: Any) -> tuple[tuple[str, ...] | None, tuple[str, ...] | None, tuple[int, ...] | None]:
    actions = body.get("actions")
    if actions is not None and not (isinstance(actions, list) and actions and all(isinstance(a, str) and a.isidentifier() for a in actions)
                                    and len(set(actions)) == len(actions)):
        raise bad(("actions",), "a list of distinct identifiers", actions)
    state = body.get("state")
    if state is None:
        return (None if actions is None else tuple(actions)), None, None
    names, radices = (state.get("names"), state.get("radices")) if isinstance(state, dict) else (None, None)
    if not (isinstance(names, list) and names and all(isinstance(n, str) and n.isidentifier() for n in names)
            and isinstance(radices, list) and len(radices) == len(names)
            and all(isinstance(r, int) and not isinstance(r, bool) and r >= 1 for r in radices)):
        raise bad(("state",), "{names: [identifiers], radices: [one integer >= 1 per name]}", state)
    return (None if actions is None else tuple(actions)), tuple(names), tuple(radices)


def _learning(values: Any, bad: Any) -> dict[str, Any]:
    return _checked("learning", values, LEARNING, bad)


def _goals(values: Any, bad: Any) -> dict[str, str]:
    if not isinstance(values, dict) or not all(isinstance(k, str) and k.isidentifier() and isinstance(v, str) for k, v in values.items()):
        raise bad(("goals",), "a mapping of event names to rules", values)
    return dict(values)


def _key_lines(node: Any, path: tuple = ()) -> dict[tuple, int]:
    """The line of every mapping key, by its path of keys."""
    lines: dict[tuple, int] = {}
    if isinstance(node, yaml.MappingNode):
        for key, value in node.value:
            here = (*path, key.value)
            lines[here] = key.start_mark.line + 1
            lines.update(_key_lines(value, here))
    return lines
