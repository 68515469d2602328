"""Environments: the protocol (``base``), the bundled simulators and ``make(spec)``.

``spec`` names an environment:

* ``driving``, ``warehouse``: the bundled simulators (SPEC §3), parameters checked against their
  dataclass (``DrivingParams``, ``WarehouseParams``);
* ``gymnasium:ID``: any Gymnasium environment with discrete observation and action spaces,
  parameters passed to ``gymnasium.make`` (plus ``max_ticks``, the episode cap);
* ``package.module:Class``: a user's own environment class. When it has a ``Params`` dataclass,
  parameters are checked against it and it is built as ``Class(params)``; otherwise
  ``Class(**params)``. It needs ``actions``, ``reset`` and ``step``; what else the protocol
  asks for (``episodic``, ``metrics``, ``is_goal``, ``goal_event``, ``goal_states``,
  ``describe``) gets a neutral default when it is missing.
"""

from __future__ import annotations

import importlib
import os
from collections.abc import Mapping
from typing import Any

from autocop_cli.errors import AutocopError
from autocop_cli.sims.base import (
    NO_INFO,
    Environment,
    RandomStream,
    State,
    action_index,
    event_info,
    load_params,
    params_document,
)
from autocop_cli.sims.driving import DrivingEnv, DrivingParams
from autocop_cli.sims.warehouse import WarehouseEnv, WarehouseParams

BUNDLED = {"driving": DrivingEnv, "warehouse": WarehouseEnv}

__all__ = [
    "BUNDLED", "NO_INFO", "DrivingEnv", "DrivingParams", "Environment", "RandomStream", "State",
    "WarehouseEnv", "WarehouseParams", "action_index", "event_info", "load_params", "make",
    "params_document",
]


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
    cls = BUNDLED.get(spec)
    if cls is not None:
        env: Any = cls(load_params(cls, params, base=load_params(cls, config)))
    elif spec.startswith("gymnasium:"):
        from autocop_cli.sims.gymnasium_env import GymnasiumEnv

        env = GymnasiumEnv(spec.partition(":")[2], _merged(config, params))
    elif ":" in spec:
        env = _user_env(spec, config, params)
    else:
        raise AutocopError(
            f"unknown simulator '{spec}': expected driving, warehouse, gymnasium:ID or package.module:Class"
        )
    for change in schedule or ():
        if not hasattr(env, "schedule_change"):
            raise AutocopError(f"simulator '{spec}' does not support scheduled parameter changes")
        env.schedule_change(change["tick"], change["param"], change["value"])
    return env


def _merged(config: Any, params: Mapping[str, Any]) -> dict[str, Any]:
    from autocop_cli.sims.base import _read_source

    _, values, _ = _read_source(config)
    return {**values, **params}


def _user_env(spec: str, config: Any, params: Mapping[str, Any]) -> Environment:
    module_name, _, class_name = spec.partition(":")
    try:
        module = importlib.import_module(module_name)
    except ImportError as exc:
        raise AutocopError(f"simulator '{spec}': cannot import module '{module_name}': {exc}") from None
    cls = getattr(module, class_name, None)
    if not isinstance(cls, type):
        raise AutocopError(f"simulator '{spec}': module '{module_name}' has no class '{class_name}'")
    if hasattr(cls, "Params"):
        env = cls(load_params(cls, params, base=load_params(cls, config)))
        described = params_document(env.params) if hasattr(env, "params") else dict(params)
    else:
        values = _merged(config, params)
        try:
            env = cls(**values)
        except TypeError as exc:
            raise AutocopError(f"simulator '{spec}': bad parameters: {exc}") from None
        described = values
    missing = [name for name in ("actions", "reset", "step") if not hasattr(env, name)]
    if missing:
        raise AutocopError(f"simulator '{spec}': expected an environment, missing {', '.join(missing)}")
    return env if isinstance(env, Environment) else _Completed(env, spec, described)


class _Completed:
    """A user's environment with neutral defaults for what it does not define.

    ``reset`` and ``step`` are the user's own bound methods (no extra call per tick).
    """

    def __init__(self, env: Any, spec: str, params: dict[str, Any]) -> None:
        self.env = env
        self.spec = getattr(env, "spec", None) if isinstance(getattr(env, "spec", None), str) else spec
        self.actions = list(env.actions)
        self.episodic = bool(getattr(env, "episodic", True))
        self.reset = env.reset
        self.step = env.step
        self.is_goal = getattr(env, "is_goal", lambda state: False)
        self.goal_event = getattr(env, "goal_event", lambda state, action, next_state: None)
        self.goal_states = getattr(env, "goal_states", lambda: [])
        self.describe = getattr(env, "describe", lambda: {"sim": self.spec, "params": params})
        if hasattr(env, "schedule_change"):
            self.schedule_change = env.schedule_change

    @property
    def metrics(self) -> dict[str, float]:
        return dict(getattr(self.env, "metrics", {}))
