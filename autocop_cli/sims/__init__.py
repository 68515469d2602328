"""Environments: the protocol (``base``), the bundled simulators and ``make(spec)``.

``spec`` names an environment:

* ``driving``, ``warehouse``: the bundled simulators (docs/simulators.md), parameters checked against their
  dataclass (``DrivingParams``, ``WarehouseParams``);
* ``gymnasium:ID``: an environment of Gymnasium's registry with discrete observation and action
  spaces; parameters are checked against the arguments of its constructor (plus ``max_ticks``,
  the episode cap) and passed to ``gymnasium.make``;
* ``package.module:Class``: a user's own environment class, once it has been imported by
  ``import_class`` (which the command line does for its ``--sim`` flag). When it has a ``Params``
  dataclass, parameters are checked against it and it is built as ``Class(params)``; otherwise
  ``Class(**params)``, with the parameters checked against its constructor's signature. It needs
  ``actions``, ``reset`` and ``step``; what else the protocol asks for (``episodic``,
  ``metrics``, ``is_goal``, ``goal_event``, ``goal_states``, ``describe``) gets a neutral
  default when it is missing. A ``gymnasium.Env`` class is not of this protocol but of
  Gymnasium's: it is adapted as ``gymnasium:ID`` is (``gymnasium_env``), made by
  ``gymnasium.make`` from a spec of the class, its parameters checked against its constructor.

Data never names code: ``make`` builds only a *registered* simulator (the bundled ones, an id
already in Gymnasium's registry, a class imported by ``import_class``), so a trace, options,
adaptations or Q-table file that names ``subprocess:Popen`` or ``gymnasium:evil:Env`` is refused
before anything is imported or called. ``unregistered`` is that test for a name read from a
file (``check_name`` and ``check_sim`` raise the error line that names it).
"""

from __future__ import annotations

import importlib
import inspect
import math
import numbers
import os
import re
import sys
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

from autocop_cli.errors import AutocopError, InputError, short
from autocop_cli.fileio import Document, UnquotedText, sha256_file
from autocop_cli.sims.base import (
    NO_INFO,
    Environment,
    RandomStream,
    State,
    _read_source,
    action_index,
    event_info,
    load_params,
    params_document,
    seed_problem,
)
from autocop_cli.sims.driving import DrivingEnv, DrivingParams
from autocop_cli.sims.warehouse import WarehouseEnv, WarehouseParams

BUNDLED = {"driving": DrivingEnv, "warehouse": WarehouseEnv}
IMPORTED: dict[str, type] = {}  # package.module:Class -> the class, filled by import_class only
EXPECTED = "driving, warehouse, gymnasium:ID or package.module:Class"

__all__ = [
    "BUNDLED", "NO_INFO", "DrivingEnv", "DrivingParams", "Environment", "RandomStream", "State",
    "WarehouseEnv", "WarehouseParams", "action_index", "check_name", "check_sim", "environment", "event_info",
    "apply_schedule", "import_class", "load_params", "make", "params_document", "tell_seed_problem", "unregistered",
]

_CLASS_PATH = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*:[A-Za-z_][A-Za-z0-9_]*\Z")
# Gymnasium's own id grammar ([namespace/]name[-vN]); a ':' (Gymnasium's "module:id", which
# imports the module) is never part of it.
_GYMNASIUM_ID = re.compile(r"([\w.-]+/)?[\w.-]+?(-v\d+)?\Z", re.ASCII)


def import_class(spec: str) -> str:
    """Import the environment class ``package.module:Class`` and register it under ``spec``, so
    that ``make(spec)`` builds it (and a file naming it resolves to it). Call it only with a name
    the user gave (the command line's ``--sim``): importing a module runs its code. Any other
    ``spec`` is returned as it is. Returns ``spec``."""
    if spec in BUNDLED or spec.startswith("gymnasium:") or ":" not in spec or spec in IMPORTED:
        return spec
    if not _CLASS_PATH.match(spec):
        raise AutocopError(f"simulator '{spec}': expected {EXPECTED}")
    module_name, _, class_name = spec.partition(":")
    _search_current_folder()
    try:
        module = importlib.import_module(module_name)
    except ImportError as exc:
        raise AutocopError(
            f"simulator '{spec}': cannot import module '{module_name}' from the current folder or the import path "
            f"(PYTHONPATH, installed packages): {exc}"
        ) from None
    cls = getattr(module, class_name, None)
    if not isinstance(cls, type):
        if getattr(module, "__file__", None) is None:  # a folder without __init__.py shadows a module of that name
            where = ", ".join(getattr(module, "__path__", [])) or "a folder"
            leaf = module_name.rpartition(".")[2]
            raise AutocopError(
                f"simulator '{spec}': '{module_name}' is the folder {where} (imported as a namespace package), not a "
                f"module: run in the folder that holds {leaf}.py, or name the module by its dotted path "
                f"(--sim {module_name}.{leaf}:{class_name} for {module_name.replace('.', '/')}/{leaf}.py)")
        raise AutocopError(f"simulator '{spec}': module '{module_name}' has no class '{class_name}'")
    IMPORTED[spec] = cls
    return spec


def class_file(spec: str) -> Path | None:
    """The source file of the class of your own registered as ``spec`` (None for a bundled or
    Gymnasium simulator, or a class without one): a command that runs it lists the file among
    its inputs, with its sha256, since the class's code makes what the command writes."""
    cls = IMPORTED.get(spec)
    module = sys.modules.get(cls.__module__) if cls is not None else None
    path = getattr(module, "__file__", None)
    return Path(path) if isinstance(path, str) and os.path.isfile(path) else None


def class_changed_since(spec: str, provenance: Any) -> Path | None:
    """The file of the class of your own ``spec`` when a file's ``provenance`` lists it among
    its inputs (by name) with another sha256 than the file has now: what that file holds was
    made by the class as it was then, and on a class that behaves otherwise it may do worse
    without a word. None when it does not (a bundled simulator, a file that does not list it)."""
    path = class_file(spec)
    inputs = provenance.get("inputs") if isinstance(provenance, Mapping) else None
    if path is None or not isinstance(inputs, list):
        return None
    recorded = [entry.get("sha256") for entry in inputs if isinstance(entry, Mapping) and entry.get("file") == path.name]
    return path if recorded and sha256_file(path) not in recorded else None


def _search_current_folder() -> None:
    """Let ``--sim my_env:Env`` find ``my_env.py`` in the current folder, as ``python -m`` would:
    the ``autocop`` script's own folder is first on ``sys.path``, not the user's. The folder goes
    last, so that a file there never shadows an installed package autocop imports later."""
    here = os.getcwd()
    if here not in sys.path and "" not in sys.path:
        sys.path.append(here)


def check_name(spec: object, where: str, field: str = "sim", line: int | None = None) -> str:
    """``spec`` read from the file ``where``, if it names a registered simulator; else the
    ``InputError`` that names the file and field. Nothing named by the file is imported."""
    problem = unregistered(spec)
    if problem is not None:
        raise InputError(where, problem, line=line, field=field, got=spec)
    assert isinstance(spec, str)
    return spec


def check_sim(document: Document) -> None:
    """The ``sim`` field of a file read by ``fileio.load_document`` (null, or ``{sim, params[,
    schedule]}``) names a registered simulator with a mapping of parameters and a list of
    scheduled changes; else the ``InputError`` naming its line. Nothing it names is imported."""
    sim = document.value.sim
    if sim is None:
        return
    unknown = sorted(set(sim) - {"sim", "params", "schedule"})
    if unknown:
        raise document.error(f"sim.{unknown[0]}", "one of the fields sim, params, schedule")
    problem = unregistered(sim.get("sim"))
    if problem is not None:
        raise document.error("sim.sim", problem, sim.get("sim"))
    if not isinstance(sim.get("params", {}), dict):
        raise document.error("sim.params", "a mapping of parameter names to values", sim["params"])
    schedule = sim.get("schedule", [])
    if not (isinstance(schedule, list) and all(isinstance(c, dict) for c in schedule)):
        raise document.error("sim.schedule", "a list of {tick, param, value}", schedule)


def unregistered(spec: object) -> str | None:
    """None when ``spec`` names a registered simulator, else what was expected instead."""
    if not isinstance(spec, str):
        return f"a simulator name ({EXPECTED})"
    if spec in BUNDLED or spec in IMPORTED:
        return None
    if spec.startswith("gymnasium:"):
        return _unregistered_gymnasium(spec.partition(":")[2])
    beside = _module_file_here(spec)
    if beside is not None:  # most likely the user's own class: say which flag imports it
        return (
            f"a registered simulator: a class is imported only when the command line names it, never because "
            f"a file does (if {spec} is your class, in {beside} here, give --sim {spec}; a program calls sims.import_class)"
        )
    if ":" in spec:
        return (
            "a registered simulator (a Python class is imported only when the command line "
            "names it, --sim package.module:Class, or a program, sims.import_class, never because a file does)"
        )
    return f"a known simulator ({EXPECTED})"


def _module_file_here(spec: str) -> str | None:
    """The file of the current folder that ``--sim spec`` would import (``thermo.py`` for
    ``thermo:Thermostat``), or None: a name of identifiers only (``_CLASS_PATH``), looked for,
    never imported."""
    if not _CLASS_PATH.match(spec):
        return None
    module = spec.partition(":")[0].replace(".", "/")
    for candidate in (f"{module}.py", f"{module}/__init__.py"):
        if os.path.isfile(candidate):
            return candidate
    return None


def _unregistered_gymnasium(env_id: str) -> str | None:
    if not _GYMNASIUM_ID.match(env_id):
        return ("a Gymnasium id (namespace/Name-vN) without a module to import (a gymnasium.Env class of your own "
                "is named by its class: --sim package.module:Class)")
    try:
        import gymnasium
    except ImportError:
        return "gymnasium, which is not installed: pip install 'autocop[gym]'"
    if env_id not in gymnasium.registry:
        return "an id in Gymnasium's registry (a gymnasium.Env class of your own is named by its class: --sim package.module:Class)"
    return None


def make(
    spec: str,
    config: str | os.PathLike[str] | Mapping[str, Any] | None = None,
    schedule: list[Mapping[str, Any]] | None = None,
    **params: Any,
) -> Environment:
    """The environment named by ``spec``, with parameters from ``config`` (a YAML file or a
    mapping) overridden by ``params``; ``schedule`` is a list of ``{tick, param, value}``
    changes (what ``describe()`` reports), for simulators that support them.

    ``d = env.describe(); make(d["sim"], d["params"], d.get("schedule"))`` rebuilds ``env``.
    """
    problem = unregistered(spec)
    if problem is not None:
        raise AutocopError(f"unknown simulator {short(spec)}: expected {problem}")
    cls = BUNDLED.get(spec)
    if cls is not None:
        env: Any = cls(load_params(cls, params, base=load_params(cls, config)))
    elif spec.startswith("gymnasium:"):
        from autocop_cli.sims.gymnasium_env import GymnasiumEnv

        env_id = spec.partition(":")[2]
        env = GymnasiumEnv(env_id, _gymnasium_params(spec, config, params))
    else:
        env = _user_env(spec, IMPORTED[spec], config, params)
    apply_schedule(env, schedule)
    return env


def apply_schedule(env: Any, schedule: list[Mapping[str, Any]] | None) -> None:
    """Schedule each ``{tick, param, value}`` change of ``schedule`` on ``env`` (``make``'s, and
    the online loop's on an environment object a program hands it)."""
    for change in _schedule(schedule):
        if not hasattr(env, "schedule_change"):
            raise AutocopError(f"simulator '{env.spec}' does not support scheduled parameter changes")
        env.schedule_change(change["tick"], change["param"], change["value"])


def environment(env: Any) -> Environment:
    """``env``, an environment object a program hands to the library (``record``, ``learn``,
    ``train_atomic``, ``control``, ``make_agent``, ``online``), ready for it: autocop's own (a bundled
    simulator, the Gymnasium adapter, what ``make`` built) as it is; an object of a class of your
    own completed and checked as ``make`` completes the classes it builds, named by its ``spec``
    or else ``module:Class``. That class is registered under that name, as ``import_class`` would
    register it, so that the files those functions write (which name it) resolve to it in this
    process; nothing is imported."""
    cls = type(env)
    if cls.__module__.startswith("autocop_cli.") or isinstance(env, tuple(BUNDLED.values())):
        return env
    if cls.__module__.split(".")[0] == "gymnasium":
        raise AutocopError(f"a Gymnasium environment object ({short(env)}): name it, sims.make('gymnasium:ID'), "
                           "which adapts its spaces, actions and goals")
    if is_gymnasium_class(cls):
        raise AutocopError(f"a Gymnasium environment object ({short(env)}): name its class, "
                           f"sims.make(sims.import_class('{cls.__module__}:{cls.__qualname__}')), which adapts its "
                           "spaces, actions and goals")
    own = getattr(env, "spec", None)
    spec = own if isinstance(own, str) else f"{cls.__module__}:{cls.__qualname__}"
    completed = _Completed(env, spec, {})
    if _CLASS_PATH.match(spec) and spec not in BUNDLED and not spec.startswith("gymnasium:"):
        IMPORTED.setdefault(spec, cls)
    return completed


def tell_seed_problem(env: Any, seed: int, on_problem: Callable[[str], None] | None) -> None:
    """Tell ``on_problem`` when two short runs of ``env`` from ``reset(seed=seed)`` differ
    (``base.seed_problem``): the commands whose outputs the seed fixes (record, learn,
    evaluate, online) warn before they run. Bundled simulators are not probed: their seeds
    fix their ticks."""
    if on_problem is not None and env.spec not in BUNDLED:
        differs = seed_problem(env, seed)
        if differs is not None:
            on_problem(differs)


def _schedule(schedule: Any) -> list[Mapping[str, Any]]:
    """A schedule as ``describe()`` gives it: a list of ``{tick, param, value}``."""
    changes = list(schedule or ())
    for change in changes:
        if not (isinstance(change, Mapping) and set(change) == {"tick", "param", "value"}
                and isinstance(change["param"], str)):
            raise AutocopError(f"scheduled change {short(change)}: expected {{tick, param, value}}")
    return changes


_PLAIN_TYPES = (str, int, float, bool, type(None))


def _is_plain(value: Any, depth: int = 0) -> bool:
    """Plain data (what YAML and JSON give): no object reaches a constructor from a file."""
    if isinstance(value, _PLAIN_TYPES):
        return True
    return depth < 4 and isinstance(value, (list, tuple)) and all(_is_plain(v, depth + 1) for v in value)


def _gymnasium_params(spec: str, config: Any, params: Mapping[str, Any]) -> dict[str, Any]:
    """The parameters of a Gymnasium environment (``gymnasium:ID``, or a class of your own
    registered as ``spec``), checked against the arguments its constructor declares
    (``render_mode`` excepted: autocop does not render) before it is made."""
    where, values, lines = _read_source(config)
    merged = {**values, **params}
    declared = {"max_ticks", "goals"}  # autocop's own: the episode cap, the goal rules (sims.rules)
    if spec.startswith("gymnasium:"):
        import gymnasium
        from gymnasium.envs.registration import load_env_creator

        registered = gymnasium.spec(spec.partition(":")[2])
        entry_point = registered.entry_point
        declared |= set(registered.kwargs)
        if isinstance(entry_point, str):
            try:
                entry_point = load_env_creator(entry_point)  # a module of an installed package
            except Exception as exc:  # an installed package's module, failing its own way (a missing extra)
                raise AutocopError(f"{spec}: cannot load its environment: {exc}") from None
    else:
        entry_point = IMPORTED[spec]
    if callable(entry_point):
        signature = inspect.signature(entry_point)
        declared |= {
            name for name, p in signature.parameters.items()
            if p.kind in (p.POSITIONAL_OR_KEYWORD, p.KEYWORD_ONLY) and name not in ("self", "render_mode")
        }
    for key, value in merged.items():
        line = lines.get(key) if key in values and key not in params else None
        if key not in declared:
            known = ", ".join(sorted(declared))
            raise InputError(where, f"a parameter of {spec} ({known})", line=line, field=str(key))
        if key == "goals":
            if not (isinstance(value, Mapping) and all(isinstance(k, str) and isinstance(v, str) for k, v in value.items())):
                raise InputError(where, "a mapping of goal events to rules, e.g. {goal: terminated}", line=line,
                                 field=key, got=value)
        elif not _is_plain(value):
            raise InputError(where, "a number, string, boolean or list", line=line, field=key, got=value)
    if not spec.startswith("gymnasium:"):  # a class of your own: what its constructor requires, given
        try:
            inspect.signature(entry_point).bind(**{k: v for k, v in merged.items() if k not in ("max_ticks", "goals")})
        except TypeError as exc:
            raise AutocopError(f"simulator '{spec}': bad parameters: {exc}") from None
    return merged


def _user_env(spec: str, cls: type, config: Any, params: Mapping[str, Any]) -> Environment:
    if is_gymnasium_class(cls):  # its spaces, actions and goals adapted as a gymnasium:ID's
        from autocop_cli.sims.gymnasium_env import GymnasiumEnv

        return GymnasiumEnv(spec, _gymnasium_params(spec, config, params), entry_point=cls)
    if hasattr(cls, "Params"):
        env = cls(load_params(cls, params, base=load_params(cls, config)))
        described = params_document(env.params) if hasattr(env, "params") else dict(params)
    else:
        where, values, lines = _read_source(config)
        values = {**values, **params}
        signature = inspect.signature(cls)
        accepted = [p.name for p in signature.parameters.values() if p.kind in (p.POSITIONAL_OR_KEYWORD, p.KEYWORD_ONLY)]
        if not any(p.kind is p.VAR_KEYWORD for p in signature.parameters.values()):
            for key in values:
                if key not in accepted:  # a file's key is named with its line
                    raise InputError(where, f"a parameter of {spec} ({', '.join(accepted) or 'it takes none'})",
                                     line=lines.get(key), field=key)
        try:
            signature.bind(**values)
        except TypeError as exc:
            raise AutocopError(f"simulator '{spec}': bad parameters: {exc}") from None
        for key, value in values.items():
            if not _is_plain(value):
                raise InputError(where, "a number, string, boolean or list", line=lines.get(key), field=key, got=value)
        env = cls(**values)
        described = values
    return _Completed(env, spec, described)


def is_gymnasium_class(cls: Any) -> bool:
    """Whether ``cls`` is a ``gymnasium.Env`` class (told by its classes' names: gymnasium is not
    imported for a class that is not one)."""
    return isinstance(cls, type) and any(
        base.__name__ == "Env" and base.__module__ == "gymnasium.core" for base in cls.__mro__)


def takes_goal_rules(spec: str) -> bool:
    """Whether the simulator ``spec`` takes goal rules (``--goal``, the ``goals`` parameter): a
    Gymnasium environment, ``gymnasium:ID`` or a ``gymnasium.Env`` class of your own. The bundled
    simulators and a class of the protocol define their own goals."""
    return spec.startswith("gymnasium:") or is_gymnasium_class(IMPORTED.get(spec))


def goal_params(spec: str, goals: Mapping[str, str] | None) -> dict[str, Any]:
    """The simulator parameters that replace the goals of ``spec`` by ``goals`` (``--goal``):
    ``{"goals": {...}}``, or ``{}`` when none are given."""
    if not goals:
        return {}
    if not takes_goal_rules(spec):
        raise AutocopError(f"--goal: {spec} defines its own goals; goal rules are for Gymnasium environments "
                           "(gymnasium:ID, or a gymnasium.Env class of your own)")
    return {"goals": dict(goals)}


def _remade_problem(cls: type, params: Mapping[str, Any]) -> str | None:
    """Why ``cls`` cannot be made with ``params`` (as ``make`` makes it), or None."""
    if hasattr(cls, "Params"):
        try:
            load_params(cls, params)
        except AutocopError as exc:
            return str(exc).removeprefix("parameters: ")
        return None
    try:
        inspect.signature(cls).bind(**params)
    except TypeError as exc:  # "got an unexpected keyword argument 'rooms'"
        return str(exc)
    except ValueError:  # no signature to read (a class made in C): whatever it takes
        return None
    return None


class _Completed:
    """A user's environment, checked, with neutral defaults for what it does not define.

    Every class is wrapped, one that defines the whole protocol too: a slip there (a list for a
    state, a NumPy reward) is then one line naming the class, not an error deep in the learner.
    ``reset`` and ``step`` check the first reset and the first step (below), then are the user's
    own bound methods. Every default is a module function or a method, not a lambda: the online
    loop pickles the environment for ``--resume``.
    """

    def __init__(self, env: Any, spec: str, params: dict[str, Any]) -> None:
        self.env = env
        self.spec = getattr(env, "spec", None) if isinstance(getattr(env, "spec", None), str) else spec
        missing = [name for name in ("actions", "reset", "step") if not hasattr(env, name)]
        if missing:
            raise AutocopError(f"simulator '{self.spec}': expected an environment, missing {', '.join(missing)}")
        self.actions = list(env.actions) if isinstance(env.actions, (list, tuple)) else env.actions
        if not (isinstance(self.actions, list) and self.actions
                and all(isinstance(name, str) and name for name in self.actions)):
            raise self._broken("actions to be a non-empty list of names (strings)", env.actions)
        if len(set(self.actions)) < len(self.actions):
            raise self._broken("actions to be distinct names", env.actions)
        self.episodic = bool(getattr(env, "episodic", True))
        self.deterministic = bool(getattr(env, "deterministic", False))  # learning.path_finder replays once
        if not _takes_keyword(env.reset, "seed"):
            raise self._broken("reset(seed=None, state=None) to take a seed (the same seed gives the same ticks)",
                               UnquotedText(f"reset{inspect.signature(env.reset)}"))
        # A reset of Gymnasium's shape, reset(seed=None, options=None), cannot start an episode
        # in a given state: it says so when asked (as a class that raises does), rather than as
        # a TypeError, and every run from its own start works.
        self._reset_in_state = env.reset if _takes_keyword(env.reset, "state") else self._reset_without_state
        self.reset = self._first_reset
        self.step = self._first_step
        self._step_checked = False
        self._params = params
        self._params_checked: dict[str, Any] | None = None  # describe()'s params last found to make the class
        for name in ("is_goal", "goal_event"):
            if hasattr(env, name) and not callable(getattr(env, name)):
                raise self._broken(f"{name} to be a method", getattr(env, name))
        own_is_goal = getattr(env, "is_goal", None)
        self.goal_event = getattr(env, "goal_event", _no_goal_event)
        self.goal_states = self._checked_goal_states if hasattr(env, "goal_states") else _no_goal_states
        # a class that lists its goal states and defines no is_goal: the states it lists are its goals
        self.is_goal = (own_is_goal if own_is_goal is not None
                        else self._listed_as_goal if hasattr(env, "goal_states") else _no_goal)
        self._goals_checked: tuple[list | None, frozenset] = (None, frozenset())  # (goal_states() last checked, as a set)
        self.names_goal = (getattr(env, "names_goal", None) is True  # sims.base.names_goal
                           or self.goal_event is not _no_goal_event or own_is_goal is not None)
        self.describe = self._checked_describe if hasattr(env, "describe") else self._described
        if hasattr(env, "schedule_change"):
            self.schedule_change = env.schedule_change
        if callable(getattr(env, "metric", None)):
            self.metric = env.metric

    @property
    def metrics(self) -> dict[str, float]:
        metrics = getattr(self.env, "metrics", {})
        if callable(metrics):  # a method rather than a property: what it returns
            metrics = metrics()
        if not (isinstance(metrics, Mapping) and all(isinstance(name, str) and isinstance(value, numbers.Real)
                                                     and math.isfinite(value) for name, value in metrics.items())):
            raise self._broken("metrics to be a mapping of names to finite numbers (a property, or a method that "
                               "returns one; a value not known yet is left out, as JSON has no NaN)", metrics)
        # as Python numbers: a NumPy scalar (or a Fraction) is a number, and no JSON writer's
        # (metrics go into record's, run's, evaluate's and online's files)
        return {name: int(value) if isinstance(value, numbers.Integral) else float(value)
                for name, value in metrics.items()}

    def _described(self) -> dict[str, Any]:
        return {"sim": self.spec, "params": self._params}

    # What a command asks once (not per tick), checked each time: a slip there surfaced as an
    # internal error far from the class.

    def _checked_describe(self) -> Mapping[str, Any]:
        described = self.env.describe()
        if not (isinstance(described, Mapping) and isinstance(described.get("sim"), str)
                and isinstance(described.get("params"), Mapping)):
            raise self._broken('describe() to return {"sim": its name, "params": {...}}', described)
        params = described["params"]
        if not _is_json(params):  # (they go into every file's header as they are)
            raise self._broken("describe() to return params that are JSON values (finite numbers, strings, booleans, "
                               "None, and lists and mappings with string keys of them)", params)
        if params != self._params_checked:  # (asked again by long runs, with the same params)
            problem = _remade_problem(type(self.env), params)
            if problem is not None:  # the next command would refuse the file: said before it is written
                raise self._broken(f"describe() to return params its class is made with ({problem}): every "
                                   "file made with it names them, and the next command makes the class with them",
                                   params)
            self._params_checked = dict(params)
        return described

    def _listed_as_goal(self, state: State) -> bool:
        """``is_goal`` of a class without one: ``state`` is one of its ``goal_states()`` now.
        (``run`` asks every decision: a list equal to the last one checked is not checked again.)"""
        listed = self.env.goal_states
        listed = listed() if callable(listed) else listed
        checked, goals = self._goals_checked
        if listed != checked:
            goals = frozenset(self._checked_goal_states())
            self._goals_checked = (list(listed), goals)
        return state in goals

    def _checked_goal_states(self) -> list[State]:
        states = self.env.goal_states
        if callable(states):  # (a method, as documented; a list attribute reads the same)
            states = states()
        if not isinstance(states, (list, tuple)):
            raise self._broken("goal_states() to return a list of states", states)
        for state in states:
            self._check_state("goal_states()", state)
        return list(states)

    # The protocol is checked on the first reset and the first step, so that a user's slip (a
    # list for a state, Gymnasium's old four-value step) is one line naming it, not an error
    # deep in the learner; then the user's own bound methods take over. A caller that took
    # ``env.step`` before the first step keeps this one: one call more a tick, on a user's
    # own environment only.

    def _first_reset(self, seed: int | None = None, state: State | None = None) -> tuple[State, Mapping]:
        result = self._reset_in_state(seed=seed, state=state)
        if not (isinstance(result, tuple) and len(result) == 2):
            raise self._broken("reset() to return (state, info)", result)
        self._check_state("reset()", result[0])
        self.reset = self._reset_in_state
        return result

    def _reset_without_state(self, seed: int | None = None, state: State | None = None) -> tuple[State, Mapping]:
        """``reset`` of a class whose own takes no ``state``."""
        if state is not None:
            raise AutocopError(f"simulator '{self.spec}': its reset() takes no state argument")
        return self.env.reset(seed=seed)

    def _first_step(self, action: int | str) -> tuple[State, float, bool, bool, Mapping]:
        result = self.env.step(action)
        if not self._step_checked:
            self._check_step(result)
            self.metrics  # checked (they are read at a command's end: a slip there is said before the run)
            self._step_checked = True
            self.step = self.env.step
        return result

    def _check_step(self, result: Any) -> None:
        if not (isinstance(result, tuple) and len(result) == 5):
            raise self._broken("step() to return (state, reward, terminated, truncated, info)", result)
        state, reward, _, _, info = result
        self._check_state("step()", state)
        if isinstance(reward, bool) or not isinstance(reward, (int, float)):
            hint = " (a NumPy scalar is not one: return float(reward))" if _from_numpy(reward) else ""
            raise self._broken("step() to return a reward that is a Python int or float" + hint, reward)
        if not isinstance(info, Mapping):
            raise self._broken("step() to return an info that is a mapping", info)

    def _check_state(self, method: str, state: Any) -> None:
        if not (isinstance(state, tuple) and state and all(type(v) in (int, bool, str) for v in state)):
            numpy = isinstance(state, tuple) and any(map(_from_numpy, state))
            hint = " (NumPy scalars are not: convert each with int(), bool() or str())" if numpy else ""
            raise self._broken(f"{method} to return a state that is a non-empty tuple of Python ints, booleans or "
                               f"strings{hint}", state)

    def _broken(self, expected: str, got: Any) -> AutocopError:
        return AutocopError(f"simulator '{self.spec}': expected {expected}, got {short(got)}")


def _takes_keyword(method: Callable[..., Any], name: str) -> bool:
    """Whether ``method`` takes the keyword argument ``name`` (True for ``**kwargs``, and for a
    signature Python cannot tell)."""
    try:
        parameters = inspect.signature(method).parameters.values()
    except (TypeError, ValueError):
        return True
    return any(p.kind is p.VAR_KEYWORD or (p.name == name and p.kind in (p.POSITIONAL_OR_KEYWORD, p.KEYWORD_ONLY))
               for p in parameters)


def _is_json(value: Any, depth: int = 0) -> bool:
    """Whether ``value`` is written as JSON as it stands (no set, no NaN, no NumPy scalar)."""
    if value is None or isinstance(value, (str, bool, int)):
        return True
    if isinstance(value, float):
        return math.isfinite(value)
    if depth < 100 and isinstance(value, Mapping):
        return all(isinstance(key, str) and _is_json(item, depth + 1) for key, item in value.items())
    if depth < 100 and isinstance(value, (list, tuple)):
        return all(_is_json(item, depth + 1) for item in value)
    return False


def _from_numpy(value: Any) -> bool:
    """Whether ``value`` is a NumPy scalar (``np.int64(3)``), which environments often return."""
    return type(value).__module__ == "numpy"


def _no_goal(state: State) -> bool:
    return False


def _no_goal_event(state: State, action: str, next_state: State) -> None:
    return None


def _no_goal_states() -> list[State]:
    return []
