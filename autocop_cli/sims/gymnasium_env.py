"""Gymnasium environments with discrete observation and action spaces (``gymnasium:ID``).

An integer observation becomes a 1-tuple state ``(obs,)``. Action names come from the
environment when it has them (``get_action_meanings()``), else ``a0, a1, ...``. Episodes end at
the environment's own time limit, or after ``max_ticks`` ticks (default: the registered
``max_episode_steps``, else 1000), so that recording always makes progress. Gymnasium has no
goal states or goal events: options end where episodes end. The toy-text environments (Taxi,
FrozenLake, CliffWalking) can start in a given state (``reset(state=(s,))``).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from autocop_cli.errors import AutocopError
from autocop_cli.sims.base import NO_INFO, State, action_index

DEFAULT_MAX_TICKS = 1000


class GymnasiumEnv:
    episodic = True

    def __init__(self, env_id: str, params: Mapping[str, Any] | None = None) -> None:
        try:
            import gymnasium
            from gymnasium.spaces import Discrete
        except ImportError:
            raise AutocopError(
                f"gymnasium:{env_id} needs gymnasium, which is not installed: pip install 'autocop[gym]'"
            ) from None
        kwargs = dict(params or {})
        max_ticks = kwargs.pop("max_ticks", None)
        try:
            env = gymnasium.make(env_id, **kwargs)
        except gymnasium.error.Error as exc:
            raise AutocopError(f"gymnasium:{env_id}: {exc}") from None
        except TypeError as exc:
            raise AutocopError(f"gymnasium:{env_id}: bad parameter: {exc}") from None
        for name, space in (("observation", env.observation_space), ("action", env.action_space)):
            if not isinstance(space, Discrete):
                env.close()
                raise AutocopError(
                    f"gymnasium:{env_id}: expected a Discrete {name} space, got {type(space).__name__}: "
                    "autocop learns tabular policies over discrete states and actions"
                )
        if max_ticks is None:
            max_ticks = (env.spec.max_episode_steps if env.spec else None) or DEFAULT_MAX_TICKS
        if isinstance(max_ticks, bool) or not isinstance(max_ticks, int) or max_ticks < 1:
            raise AutocopError(f"gymnasium:{env_id}: parameter 'max_ticks': expected an integer >= 1, got {max_ticks!r}")
        self.spec = f"gymnasium:{env_id}"
        self._env = env
        self._params = dict(kwargs, max_ticks=max_ticks)
        self._max_ticks = max_ticks
        self._offset = int(env.action_space.start)
        meanings = getattr(env.unwrapped, "get_action_meanings", None)
        names = [str(m) for m in meanings()] if callable(meanings) else []
        n = int(env.action_space.n)
        self.actions = names if len(names) == n and len(set(names)) == n else [f"a{i}" for i in range(n)]
        self._states: dict[int, State] = {}
        self._zero_metrics()
        self._episode_ticks = 0

    def reset(self, seed: int | None = None, state: State | None = None) -> tuple[State, Mapping]:
        if seed is not None:
            self._zero_metrics()
        obs, _ = self._env.reset(seed=seed)
        if state is not None:
            inner = self._env.unwrapped
            if not hasattr(inner, "s") or len(state) != 1 or not self._env.observation_space.contains(state[0]):
                raise AutocopError(f"{self.spec}: cannot start in state {state!r}")
            inner.s = obs = state[0]
        self._episode_ticks = 0
        return self._state(obs), NO_INFO

    def step(self, action: int | str) -> tuple[State, float, bool, bool, Mapping]:
        if action.__class__ is not int:
            action = action_index(self.actions, action)
        obs, reward, terminated, truncated, _ = self._env.step(action + self._offset)
        self._episode_ticks += 1
        truncated = bool(truncated) or (not terminated and self._episode_ticks >= self._max_ticks)
        reward = float(reward)
        self._ticks += 1
        self._reward += reward
        if terminated or truncated:
            self._episodes += 1
            self._terminated += bool(terminated)
        return self._state(obs), reward, bool(terminated), truncated, NO_INFO

    def _state(self, obs: Any) -> State:
        state = self._states.get(obs)
        if state is None:
            state = self._states[obs] = (int(obs),)
        return state

    def is_goal(self, state: State) -> bool:
        return False

    def goal_event(self, state: State, action: str, next_state: State) -> str | None:
        return None

    def goal_states(self) -> list[State]:
        return []

    @property
    def metrics(self) -> dict[str, float]:
        return {"episodes": self._episodes, "terminated": self._terminated, "ticks": self._ticks, "reward": self._reward}

    def describe(self) -> dict[str, Any]:
        return {"sim": self.spec, "params": dict(self._params)}

    def _zero_metrics(self) -> None:
        self._episodes = self._terminated = self._ticks = 0
        self._reward = 0.0
