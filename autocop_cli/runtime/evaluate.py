"""The evaluation protocol (SPEC §9): the atomic policy against the Auto-COP policy.

Both arms act on the same Q-table over the same budget (decision points for a continuing task,
episodes for an episodic one), on the same seeds: the simulator is reset with the seed and draws
its traffic from its own stream, the policy's exploration and tie-breaking come from a separate
stream (``agent.agent_stream``), so both arms meet the same traffic tick for tick as long as they
are at the same tick. The only difference between the arms is the adaptations: in a state that
has one, the Auto-COP arm runs it through the COP runtime.

Per metric: the mean over the seeds and its 95% interval (Student's t, n - 1 degrees of freedom),
and for the targets the paired differences (Auto-COP minus atomic, seed by seed).
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from autocop_cli.agent import load_qtable
from autocop_cli.errors import AutocopError
from autocop_cli.fileio import atomic_write_text, check_generation_of, dump_json, input_entry, provenance
from autocop_cli.runtime.actuator import make_agent
from autocop_cli.runtime.control import (
    DEFAULT_DECISIONS,
    DEFAULT_EPISODES,
    atomic_policy,
    control,
    find_qtable,
    make_env,
    module_folder,
)
from autocop_cli.runtime.loader import AdaptationRuntime
from autocop_cli.runtime.stats import Summary, summarize

EVALUATION_SCHEMA = "autocop/evaluation@1"
ARMS = ("atomic", "autocop")

# The paper's figures (atomic, Auto-COP) for its two case studies, shown beside ours. The
# authors' prototype counted violations at decision points only and ran the arms at different
# traffic densities (SPEC §9): they are a reference, not a bar.
PAPER: dict[str, dict[str, tuple[float, float]]] = {
    "driving": {
        "decisions": (8000, 8000),
        "actions": (8000, 15516),
        "adaptations": (0, 1992),
        "actions_per_decision": (1.0, 15516 / 8000),
        "crashes": (2, 3),
        "wrong_lane": (34, 4),
        "over_limit": (1, 8),
        "vehicles": (692, 1497),
    },
    "warehouse": {"decisions_per_episode": (11, 5)},
}


@dataclass(frozen=True)
class Target:
    name: str
    met: bool
    detail: str


@dataclass
class Evaluation:
    sim: dict[str, Any]  # {sim, params}
    seeds: list[int]
    budget: dict[str, int]  # {"decisions": N} or {"episodes": N}
    adaptations: int  # adaptations in force
    arms: dict[str, dict[str, Summary]]
    differences: dict[str, Summary]  # autocop - atomic, paired by seed
    targets: list[Target]
    provenance: dict[str, Any] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)  # what a user should check, in plain words

    def document(self) -> dict[str, Any]:
        return {
            "schema": EVALUATION_SCHEMA,
            "provenance": self.provenance,
            "sim": self.sim,
            "seeds": list(self.seeds),
            "budget": dict(self.budget),
            "adaptations_in_force": self.adaptations,
            "arms": {arm: {m: s.document() for m, s in metrics.items()} for arm, metrics in self.arms.items()},
            "differences": {m: s.document() for m, s in self.differences.items()},
            "targets": [{"name": t.name, "met": t.met, "detail": t.detail} for t in self.targets],
            "notes": list(self.notes),
        }

    def table(self) -> str:
        """The comparison a user reads: mean [95% interval] per arm, beside the paper's figures."""
        sim = self.sim["sim"]
        paper = PAPER.get(sim, {})
        budget = ", ".join(f"{v} {k}" for k, v in self.budget.items())
        head = [f"{sim}: {len(self.seeds)} seeds ({self.seeds[0]}..{self.seeds[-1]}), {budget} per run, "
                f"{self.adaptations} adaptations in force; mean [95% interval]"]
        rows = [("metric", "atomic", "Auto-COP", "paper atomic", "paper Auto-COP")]
        for metric in self.arms["atomic"]:
            figures = paper.get(metric)
            rows.append((
                metric,
                _interval(self.arms["atomic"][metric]),
                _interval(self.arms["autocop"][metric]),
                "" if figures is None else _number(figures[0]),
                "" if figures is None else _number(figures[1]),
            ))
        widths = [max(len(row[i]) for row in rows) for i in range(len(rows[0]))]
        lines = head + ["  ".join(cell.ljust(w) if i == 0 else cell.rjust(w) for i, (cell, w) in enumerate(zip(row, widths))).rstrip() for row in rows]
        lines += [f"target {'met' if t.met else 'NOT MET'}: {t.name}: {t.detail}" for t in self.targets]
        lines += [f"note: {note}" for note in self.notes]
        return "\n".join(lines)

    @property
    def targets_met(self) -> bool:
        return all(t.met for t in self.targets)


def evaluate(
    sim: str,
    adaptations_dir: str | os.PathLike[str],
    *,
    seeds: int = 10,
    first_seed: int = 1,
    decisions: int | None = None,
    episodes: int | None = None,
    qtable: str | os.PathLike[str] | None = None,
    config: str | os.PathLike[str] | None = None,
    progress: Callable[[str], None] | None = None,
) -> Evaluation:
    """Run both arms on seeds ``first_seed .. first_seed + seeds - 1`` and summarize them.

    The budget defaults to the paper's: 8000 decisions for a continuing task, 600 episodes for
    an episodic one. The adaptations are loaded once and not reloaded during the evaluation.
    """
    if isinstance(seeds, bool) or not isinstance(seeds, int) or seeds < 2:
        raise AutocopError(f"seeds: expected an integer >= 2 (an interval needs two runs), got {seeds!r}")
    folder = module_folder(adaptations_dir)  # first: a missing folder is the clearest error
    qtable_path = Path(qtable) if qtable is not None else find_qtable(adaptations_dir)
    table = load_qtable(qtable_path)
    check_generation_of(qtable_path, table.provenance)
    env = make_env(sim, table, config)
    if decisions is None and episodes is None:
        if env.episodic:
            episodes = DEFAULT_EPISODES
        else:
            decisions = DEFAULT_DECISIONS
    budget = {"decisions": decisions} if decisions is not None else {"episodes": episodes}
    agent = make_agent(env)
    runtime = AdaptationRuntime(folder, agent, on_problem=_refuse)
    # hashed now: an input changed or removed while the arms run must not lose the results
    inputs = [input_entry(qtable_path)]
    inputs += [{"file": a.file, "sha256": a.digest} for a in sorted(runtime.adaptations.values(), key=lambda a: a.file)]
    inputs += [input_entry(config)] if config else []
    seed_list = list(range(first_seed, first_seed + seeds))
    values: dict[str, dict[str, list[float]]] = {arm: {} for arm in ARMS}
    try:
        for i, seed in enumerate(seed_list):
            for arm in ARMS:
                result = control(
                    env, atomic_policy(env, table, seed), runtime if arm == "autocop" else None,
                    agent=agent, decisions=decisions, episodes=episodes, seed=seed, check_every=0,
                )
                for name, value in result.figures().items():
                    values[arm].setdefault(name, []).append(value)
            if progress is not None:
                progress(f"seed {seed} ({i + 1}/{seeds}) done")
        in_force = len(runtime)
    finally:
        runtime.close()
    arms = {arm: {name: summarize(v) for name, v in values[arm].items()} for arm in ARMS}
    differences = {
        name: summarize([b - a for a, b in zip(values["atomic"][name], values["autocop"][name])])
        for name in values["atomic"]
        if name in values["autocop"]
    }
    parameters = {"sim": sim, "seeds": seeds, "first_seed": first_seed, **budget}
    origin = provenance("evaluate", inputs, parameters, first_seed)
    evaluation = Evaluation(env.describe(), seed_list, budget, in_force, arms, differences, [], origin)
    evaluation.targets = targets(env.spec, arms, differences)
    atomic = arms["atomic"]
    if env.goal_states() and atomic["interventions"].mean > 0.9 * atomic["decisions"].mean:
        evaluation.notes.append(
            "the atomic policy spent over 90% of its decisions away from the goal: its "
            "Q-table's atomic values look untrained (learning from scratch leaves rarely visited states at their starting "
            "values; learn with --start-from the atomic Q-table of 'autocop record --qtable-out')"
        )
    return evaluation


def targets(sim: str, arms: Mapping[str, Mapping[str, Summary]], differences: Mapping[str, Summary]) -> list[Target]:
    """The issue's targets for the bundled simulators (none for other simulators)."""
    atomic, autocop = arms["atomic"], arms["autocop"]
    found: list[Target] = []
    if sim == "driving":
        a, b = atomic["interventions"].mean, autocop["interventions"].mean
        found.append(Target(
            "Auto-COP needs at most half the interventions of the atomic policy", b <= a / 2,
            f"{_number(b)} vs {_number(a)} ({_ratio(b, a)} of the atomic's)",
        ))
        for name in ("crashes", "wrong_lane", "over_limit"):
            rate = f"{name}_per_1000_ticks"
            diff = differences[rate]
            found.append(Target(
                f"{rate} no worse (95% interval of the paired difference not above 0)", diff.low <= 0,
                f"{_number(autocop[rate].mean)} vs {_number(atomic[rate].mean)}, "
                f"difference {_interval(diff)}",
            ))
        found.append(Target(
            "actions per decision, reported beside the paper's 15516/8000 = 1.94", True,
            f"{_number(autocop['actions_per_decision'].mean)}",
        ))
    elif sim == "warehouse":
        lowest = min(autocop["success_rate"].values)
        found.append(Target("Auto-COP delivers in 100% of the episodes", lowest == 1.0,
                            f"lowest success rate over the seeds {_number(lowest)}"))
        a, b = atomic["decisions_per_episode"].mean, autocop["decisions_per_episode"].mean
        found.append(Target(
            "decisions per episode at most half the atomic policy's", b <= a / 2,
            f"{_number(b)} vs {_number(a)} ({_ratio(b, a)})",
        ))
    return found


def write_evaluation(path: str | os.PathLike[str], evaluation: Evaluation) -> None:
    atomic_write_text(path, dump_json(evaluation.document()))


def _refuse(message: str) -> None:
    raise AutocopError(f"cannot evaluate: {message}")


def _number(value: float) -> str:
    if isinstance(value, float) and math.isnan(value):
        return "n/a"
    if float(value).is_integer() and abs(value) < 1e15:
        return str(int(value))
    return f"{value:.3g}" if abs(value) < 1 else f"{value:.4g}" if abs(value) < 1000 else f"{value:.0f}"


def _interval(summary: Summary) -> str:
    if summary.low == summary.high:
        return _number(summary.mean)
    return f"{_number(summary.mean)} [{_number(summary.low)}, {_number(summary.high)}]"


def _ratio(b: float, a: float) -> str:
    return f"{b / a:.2f}x" if a else "n/a"
