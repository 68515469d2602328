"""The running system: generated adaptations hot-loaded, the control loop, and the evaluation.

    loader     AdaptationRuntime: a folder of generated modules installed on an agent, reloaded
               as files change (a broken module is reported, the previous version stays)
    actuator   make_agent(env): the object whose methods are the simulator's actions
    control    control(...) / run(...): the decision loop of docs/commands/run.md
    evaluate   evaluate(...): atomic vs Auto-COP over the same seeds (docs/commands/evaluate.md)
"""

from autocop_cli.runtime.actuator import Agent, make_agent
from autocop_cli.runtime.control import Decision, RunResult, atomic_policy, control, run, run_adaptation
from autocop_cli.runtime.loader import AdaptationLoadWarning, AdaptationRuntime, LoadedAdaptation, ReloadEvent

__all__ = [
    "AdaptationLoadWarning", "AdaptationRuntime", "Agent", "Decision", "LoadedAdaptation",
    "ReloadEvent", "RunResult", "atomic_policy", "control", "make_agent", "run", "run_adaptation",
]
