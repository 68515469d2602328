"""A thermostat: a class of your own that autocop runs as it runs its bundled simulators.

Keep a room at 21 degrees with the window shut; an episode ends there. Copy this file into a
folder and run the commands of docs/gymnasium.md ("Your own environment") in it: they name the
class as ``--sim thermo:Thermostat``.

| actions (index order) | what a tick does |
| --- | --- |
| 0 ``heat`` | the room warms by 1 degree |
| 1 ``cool`` | the room cools by 1 degree |
| 2 ``wait`` | nothing |
| 3 ``open_window`` | opens the window when shut, shuts it when open |

After the action the room loses a degree by chance (1 in 2 with the window open, 1 in 5
shut), and stays within 10..30 degrees.

* **State** ``(temperature, window_open)``: an integer and a boolean, 21 × 2 = 42 states.
* **Reward** 10 on reaching the goal; else minus the distance to the target temperature, and
  minus 1 more for any action but ``wait``.
* **Termination** at the goal state ``(21, False)``, with the goal event ``comfortable``. No
  time limit: the room always reaches it.
* **Reset** ``reset(seed=S)`` restarts the random stream; ``reset(state=(t, w))`` starts in
  that state (learning replays options from their states), else the room starts at 16..26
  degrees with the window open one time in two.
"""

import random
from types import MappingProxyType

NO_INFO = MappingProxyType({})  # step's info: shared and read-only, as autocop's simulators do
COMFORT = MappingProxyType({"goal_event": "comfortable"})


class Thermostat:
    actions = ["heat", "cool", "wait", "open_window"]
    episodic = True

    def __init__(self, target=21):
        self.target = target
        self.rng = random.Random(0)
        self.temp, self.window = 18, False

    @property
    def metrics(self):
        return {}

    def reset(self, seed=None, state=None):
        if seed is not None:
            self.rng = random.Random(seed)
        if state is not None:
            self.temp, self.window = int(state[0]), bool(state[1])
        else:
            self.temp, self.window = self.rng.randint(16, 26), self.rng.random() < 0.5
        return (self.temp, self.window), NO_INFO

    def step(self, action):
        action = self.actions[action] if isinstance(action, int) else action
        self.temp += {"heat": 1, "cool": -1}.get(action, 0)
        self.window ^= action == "open_window"
        if self.rng.random() < (0.5 if self.window else 0.2):
            self.temp -= 1
        self.temp = max(10, min(30, self.temp))
        state = (self.temp, self.window)
        if self.is_goal(state):
            return state, 10.0, True, False, COMFORT
        return state, -abs(self.temp - self.target) - (action != "wait"), False, False, NO_INFO

    def goal_states(self):
        return [(self.target, False)]

    def is_goal(self, state):
        return tuple(state) == (self.target, False)

    def goal_event(self, state, action_name, next_state):
        return "comfortable" if self.is_goal(next_state) else None

    def describe(self):
        return {"sim": "thermo:Thermostat", "params": {"target": self.target}}
