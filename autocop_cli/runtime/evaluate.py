"""The evaluation protocol (docs/commands/evaluate.md): the atomic policy against the Auto-COP policy.

Both arms act on the same Q-table over the same budget (decision points for a continuing task,
episodes for an episodic one), on the same seeds: the simulator is reset with the seed and draws
its traffic from its own stream, the policy's exploration and tie-breaking come from a separate
stream (``agent.agent_stream``), so both arms meet the same traffic tick for tick as long as they
are at the same tick. The only difference between the arms is the adaptations: in a state that
has one, the Auto-COP arm runs it through the COP runtime.

What learning optimizes is reported for every environment: ``return_per_tick`` (a continuing
task) or ``return_per_episode`` (an episodic one), ``decisions_per_1000_ticks`` or
``decisions_per_episode``, the cost-adjusted return (``cost_adjusted_return_per_tick`` /
``_per_episode``: the return minus η per decision, η the decision cost the adaptations were
learned with unless given), and ``success_rate`` (episodes that terminate at a goal) where the
environment has a goal.

Per metric: the mean over the seeds and its 95% interval — Student's t (n - 1 degrees of
freedom), or for a count of the simulator's events and its rate per 1000 ticks
(``stats.summarize_counts``) an interval that cannot go below zero — and the paired differences
(Auto-COP minus atomic, seed by seed, Student's t). "No worse" means the paired interval is not
entirely on the wrong side of zero.
"""

from __future__ import annotations

import math
import os
import tempfile
from collections.abc import Callable, Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path
from typing import Any

from autocop_cli.agent import LONG_EPISODE, check_seed, load_qtable
from autocop_cli.errors import AutocopError, warn
from autocop_cli.fileio import atomic_write_text, check_generation_of, dump_json, generated_by, provenance, sha256_file
from autocop_cli.parallel import Engine, runner_of, tell_command
from autocop_cli.runtime.actuator import make_agent
from autocop_cli.runtime.control import (
    DEFAULT_DECISIONS,
    DEFAULT_EPISODES,
    atomic_policy,
    cap_note,
    check_generated_for,
    check_named,
    check_states,
    control,
    episode_cap,
    find_qtable,
    make_system,
    module_folder,
    tell_class_changed,
)
from autocop_cli.runtime.loader import AdaptationRuntime
from autocop_cli.sims import catalog, class_file, tell_seed_problem
from autocop_cli.sims.base import BadReward
from autocop_cli.stats import Summary, summarize, summarize_counts
from autocop_cli.tables import text_table

EVALUATION_SCHEMA = "autocop/evaluation@1"
ARMS = ("atomic", "autocop")
ARM_LABELS = {"atomic": "atomic", "autocop": "Auto-COP"}

# The paper's figures (atomic, Auto-COP) for its two case studies, shown beside ours. The
# authors' prototype counted violations at decision points only and ran the arms at different
# traffic densities: they are a reference, not a bar.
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
    decision_cost: float = 0.0  # η of the cost-adjusted return
    # per arm, the interrupted executions over all seeds by the step they stopped at (actions run)
    interrupted_at: dict[str, dict[int, int]] = field(default_factory=dict)

    def document(self) -> dict[str, Any]:
        return {
            "schema": EVALUATION_SCHEMA,
            "provenance": self.provenance,
            "sim": self.sim,
            "seeds": list(self.seeds),
            "budget": dict(self.budget),
            "decision_cost": self.decision_cost,
            "adaptations_in_force": self.adaptations,
            "arms": {arm: {m: s.document() for m, s in metrics.items()} for arm, metrics in self.arms.items()},
            "differences": {m: s.document() for m, s in self.differences.items()},
            "targets": [{"name": t.name, "met": t.met, "detail": t.detail} for t in self.targets],
            "notes": list(self.notes),
            "interrupted_at": {
                arm: {str(step): count for step, count in sorted(steps.items())}
                for arm, steps in self.interrupted_at.items()
            },
        }

    def table(self) -> str:
        """The comparison a user reads: mean [95% interval] per arm, beside the paper's figures."""
        sim = self.sim["sim"]
        paper = PAPER.get(sim, {})
        budget = ", ".join(f"{v} {k.removesuffix('s') if v == 1 else k}" for k, v in self.budget.items())
        in_force = f"{self.adaptations} adaptation{'' if self.adaptations == 1 else 's'} in force"
        head = [f"{sim}: {len(self.seeds)} seeds ({self.seeds[0]}..{self.seeds[-1]}), {budget} per run, "
                f"{in_force}, decision cost {self.decision_cost:g}; "
                "mean [95% interval]"]
        rows = []
        for metric in self.arms["atomic"]:
            figures = paper.get(metric)
            difference = self.differences.get(metric)
            rows.append((
                metric,
                _interval(self.arms["atomic"][metric]),
                _interval(self.arms["autocop"][metric]),
                "" if difference is None else _interval(difference),
                "" if figures is None else _number(figures[0]),
                "" if figures is None else _number(figures[1]),
            ))
        header = ("metric", "atomic", "Auto-COP", "Auto-COP - atomic", "paper atomic", "paper Auto-COP")
        lines = head + [text_table(header, rows, right=range(1, len(header)))]
        for arm, steps in self.interrupted_at.items():
            if steps:
                lines.append(f"{arm}: interrupted at step (actions run, all seeds): "
                             + ", ".join(f"{step}: {count}" for step, count in sorted(steps.items())))
        lines += [f"target {'met' if t.met else 'NOT MET'}: {t.name}: {t.detail}" for t in self.targets]
        lines += [f"note: {note}" for note in self.notes]
        return "\n".join(lines)

    @property
    def targets_met(self) -> bool:
        return all(t.met for t in self.targets)


def evaluate(
    sim: str | None,
    adaptations_dir: str | os.PathLike[str],
    *,
    seeds: int = 10,
    first_seed: int = 1,
    decisions: int | None = None,
    episodes: int | None = None,
    qtable: str | os.PathLike[str] | None = None,
    config: str | os.PathLike[str] | None = None,
    decision_cost: float | None = None,
    progress: Callable[[int, int], None] | None = None,
    regime: str = "final",
    engine: Engine | None = None,
    interrupt: bool = True,
    max_ticks: int | None = None,
    on_warning: Callable[[str], None] | None = warn,
) -> Evaluation:
    """Run both arms on seeds ``first_seed .. first_seed + seeds - 1`` and summarize them.

    The simulator, its parameters and the policy's exploration are the Q-table's
    (``control.make_system``; ``sim`` may repeat the name); after a learning run that changed
    parameters, ``regime`` says which are in force, and a note says which were. The budget
    defaults to the catalog's for the simulator, else the paper's: 8000 decisions for a
    continuing task, 600 episodes for an episodic one. The adaptations are loaded once per
    process and not reloaded during the evaluation. ``decision_cost`` (η of the cost-adjusted
    return) defaults to the one the Q-table was learned with (its provenance), else the
    simulator's default. ``engine`` spreads the seeds over its workers in contiguous runs
    (``parallel``; default: all of them here, in turn); each seed's figures are the same
    whichever process ran it. ``progress(done, seeds)`` is told as the seeds are done. ``interrupt=False`` runs the
    adaptations open-loop (``--no-interrupt``). ``max_ticks`` truncates every episode after that
    many ticks (default: the cap the Q-table was learned with, ``control.episode_cap``); without
    a cap, an episode that runs ``LONG_EPISODE`` ticks is told to ``on_warning`` as it happens
    (from a worker through ``Engine.hear``) and noted in the evaluation.
    """
    if decision_cost is not None and not 0.0 <= decision_cost < math.inf:  # NaN fails too
        raise AutocopError(f"decision_cost: expected a number >= 0, got {decision_cost!r}")
    plan = _plan(sim, adaptations_dir, seeds, first_seed, decisions, episodes, qtable, config, regime, max_ticks)
    tell_class_changed(plan.system.env, plan.table, plan.qtable, on_warning)
    tell_seed_problem(plan.system.env, first_seed, on_warning)  # the arms meet the same chance events only if it fixes them
    runner = runner_of(engine)
    runs = [
        SeedRun(sim, runner.located(plan.folder), runner.located(plan.qtable),
                None if config is None else runner.located(config), tuple(chunk),
                plan.decisions, plan.episodes, regime, interrupt, plan.max_ticks)
        for chunk in _contiguous(plan.seeds, runner.slots)
    ]

    def on_seed(seed: int) -> None:
        if progress is not None:
            progress(seed - first_seed + 1, seeds)

    if on_warning is not None and not runner.in_process:
        runner.hear(on_warning)  # what the seeds' runs on workers say, as they say it
    task = partial(run_seeds, on_seed=on_seed, on_warning=on_warning) if runner.in_process else run_seeds
    finished = runner.map(task, runs, None if runner.in_process or progress is None else (
        lambda done, total: progress(done * seeds // total, seeds)  # runs of seeds finish whole
    ))
    return _summarize(plan, finished, decision_cost, regime, interrupt)


@dataclass
class _Plan:
    """What an evaluation runs on, settled before any seed runs."""

    folder: Path  # the modules
    qtable: Path
    table: Any  # agent.QTable
    system: Any  # control.System
    # hashed when the plan is made: an input changed or removed while the arms run must not lose the results
    qtable_digest: str
    others_read: dict[Any, str]  # the config file and the class of your own, if any, with their sha256
    seeds: list[int]
    decisions: int | None
    episodes: int | None
    max_ticks: int | None  # the episode cap given (None: the Q-table's, if any)

    @property
    def budget(self) -> dict[str, int]:
        return {"decisions": self.decisions} if self.decisions is not None else {"episodes": self.episodes}

    @property
    def cap(self) -> int | None:
        """The episode cap in force."""
        return episode_cap(self.system.env, self.table, self.max_ticks)


def _plan(
    sim: str | None, adaptations_dir: str | os.PathLike[str], seeds: int, first_seed: int, decisions: int | None,
    episodes: int | None, qtable: str | os.PathLike[str] | None, config: str | os.PathLike[str] | None, regime: str,
    max_ticks: int | None = None,
) -> _Plan:
    if isinstance(seeds, bool) or not isinstance(seeds, int) or seeds < 2:
        raise AutocopError(f"seeds: expected an integer >= 2 (an interval needs two runs), got {seeds!r}")
    check_named(sim)
    check_seed(first_seed, "first_seed")
    folder = module_folder(adaptations_dir)  # first: a missing folder is the clearest error
    qtable_path = Path(qtable) if qtable is not None else find_qtable(adaptations_dir)
    table = load_qtable(qtable_path)
    check_generation_of(qtable_path, table.provenance)
    check_generated_for(folder, table, qtable_path)
    system = make_system(sim, table, config, regime)  # before the config is hashed: it says what is wrong with it
    digest = sha256_file(qtable_path)
    others_read = {path: sha256_file(path) for path in (config, class_file(system.env.spec)) if path}
    decisions, episodes = _budget(system.env, decisions, episodes)
    return _Plan(folder, qtable_path, table, system, digest, others_read, list(range(first_seed, first_seed + seeds)),
                 decisions, episodes, max_ticks)


def _budget(env: Any, decisions: int | None, episodes: int | None) -> tuple[int | None, int | None]:
    """(decisions, episodes) per run: those given, else the catalog's for the simulator, else
    the paper's: 8000 decisions for a continuing task, 600 episodes for an episodic one."""
    if decisions is None and episodes is None:
        amount = catalog.budget(env.spec, "evaluate")
        decisions, episodes = amount.get("steps"), amount.get("episodes")
    if decisions is None and episodes is None:
        if env.episodic:
            episodes = DEFAULT_EPISODES
        else:
            decisions = DEFAULT_DECISIONS
    return decisions, episodes


def _summarize(
    plan: _Plan, finished: list[SeedFigures], decision_cost: float | None, regime: str, interrupt: bool,
    learned_here: str | None = None,
) -> Evaluation:
    """The evaluation of ``plan`` from the figures of its seeds (``finished``, in seed order).
    ``learned_here``: how its notes name a folder learned in a scratch folder (a sweep's value),
    whose path would make the bytes differ from run to run."""
    system, env, table = plan.system, plan.system.env, plan.table
    folder_name, qtable_name = ((plan.folder, plan.qtable) if learned_here is None else
                                (f"the folder {learned_here}", f"the Q-table {learned_here}"))
    values: dict[str, dict[str, list[float]]] = {arm: {} for arm in ARMS}
    interrupted_at: dict[str, dict[int, int]] = {arm: {} for arm in ARMS}
    goal_seen: list[bool] = []
    for result in finished:  # in seed order
        for arm in ARMS:
            for name, series in result.figures[arm].items():
                values[arm].setdefault(name, []).extend(series)
        goal_seen += result.goal_reached
        for arm in ARMS:
            for step, count in result.interrupted_at[arm].items():
                interrupted_at[arm][step] = interrupted_at[arm].get(step, 0) + count
    in_force = finished[0].in_force
    modules = {plan.folder / name: digest for name, digest in finished[0].files.items()}
    inputs = {plan.qtable: plan.qtable_digest, **modules, **plan.others_read}
    if decision_cost is None:
        decision_cost = learned_decision_cost(table, env.spec)
    notes = [] if modules else [f"{folder_name} holds no adaptation: both arms ran the atomic policy of {qtable_name}"]
    per = "episode" if env.episodic else "tick"
    for arm in ARMS:
        figures = values[arm]
        exposure = figures["episodes"] if env.episodic else figures["actions"]
        figures[f"cost_adjusted_return_per_{per}"] = [
            (r - decision_cost * d) / e if e else math.nan
            for r, d, e in zip(figures["return"], figures["decisions"], exposure)
        ]
    if plan.cap is not None and plan.max_ticks is None:
        notes.append(cap_note(plan.cap, qtable_name))
    long_episodes = [where for result in finished for where in result.long_episodes]
    if long_episodes:
        seed, arm = long_episodes[0]
        notes.append(f"{len(long_episodes)} run(s) had an episode of over {LONG_EPISODE:,} ticks (the first: seed {seed}, "
                     f"{ARM_LABELS[arm]} arm): if the episodes of {env.spec} never end, evaluate with --max-ticks N "
                     "or --decisions N")
    if env.episodic and plan.decisions is not None:
        for arm, label in ARM_LABELS.items():
            if 0 in values[arm]["episodes"]:
                notes.append(f"a run of the {label} arm ended no episode in its {plan.decisions} decisions: its "
                             "per-episode figures are undefined (n/a); evaluate by --episodes")
    if env.episodic and not any(goal_seen):
        for arm in ARMS:
            del values[arm]["successes"], values[arm]["success_rate"]
        notes.append(f"{env.spec} names no goal (no goal state, no goal event): no success rate; its return is reported")
    arms = {arm: {name: _summary(name, v, values[arm]) for name, v in values[arm].items()} for arm in ARMS}
    differences = {
        name: summarize([b - a for a, b in zip(values["atomic"][name], values["autocop"][name])])
        for name in values["atomic"]
        if name in values["autocop"]
    }
    seeds, budget = plan.seeds, plan.budget
    parameters = {"sim": env.spec, "seeds": len(seeds), "first_seed": seeds[0], **budget,
                  **({"max_ticks": plan.cap} if plan.cap is not None else {}), "decision_cost": decision_cost,
                  **({"regime": regime} if system.regime else {}), "interrupt": interrupt}
    origin = provenance("evaluate", inputs, parameters, seeds[0])
    notes.extend(system.notes(int(max(values["atomic"]["actions"] + values["autocop"]["actions"]))))
    evaluation = Evaluation(env.describe(), seeds, budget, in_force, arms, differences, [], origin, notes,
                            decision_cost, interrupted_at)
    evaluation.targets = targets(env.spec, arms, differences, env.episodic)
    atomic = arms["atomic"]
    # Only a continuing task can sit at its goal: an episode that ends at its goal state takes
    # every decision away from it, however well trained the policy.
    if not env.episodic and env.goal_states() and atomic["interventions"].mean > 0.9 * atomic["decisions"].mean:
        evaluation.notes.append(
            "the atomic policy spent over 90% of its decisions away from the goal: its "
            "Q-table's atomic values look untrained (learning from scratch leaves rarely visited states at their starting "
            "values; learn with --start-from the atomic Q-table of 'autocop record --qtable-out')"
        )
    return evaluation


@dataclass(frozen=True)
class SeedRun:
    """Some seeds of an evaluation, both arms each: what one task (one process) runs."""

    sim: str | None  # None: the one the Q-table names
    folder: str  # the modules
    qtable: str
    config: str | None
    seeds: tuple[int, ...]
    decisions: int | None
    episodes: int | None
    regime: str = "final"  # see control.make_system
    interrupt: bool = True  # False: the adaptations run open-loop
    max_ticks: int | None = None  # the episode cap; None: the Q-table's (control.episode_cap)
    label: str = ""  # what its warnings start with (a sweep's value)


@dataclass
class SeedFigures:
    """What a ``SeedRun`` measured: per arm, per metric, one value per seed (in seed order)."""

    figures: dict[str, dict[str, list[float]]]
    goal_reached: list[bool]  # per seed and arm: whether a goal was ever reached
    in_force: int  # adaptations loaded
    files: dict[str, str]  # their module files, sorted, with the sha256 each was loaded with
    interrupted_at: dict[str, dict[int, int]]  # per arm: interrupted executions by step, over its seeds
    long_episodes: list[tuple[int, str]] = field(default_factory=list)  # (seed, arm) of a run with an endless-looking episode


def run_seeds(
    run: SeedRun, on_seed: Callable[[int], None] | None = None, on_warning: Callable[[str], None] | None = None,
) -> SeedFigures:
    """Both arms on each seed of ``run``: the atomic policy alone, then with the adaptations
    loaded from ``run.folder`` (a task of ``evaluate``; a worker builds its own simulator, agent
    and runtime). An episode that may never end is told to ``on_warning`` (in the caller's
    process; on a worker, to the command: ``parallel.tell_command``) and kept in the figures."""
    table = load_qtable(run.qtable)
    system = make_system(run.sim, table, run.config, run.regime)
    env = system.env
    decisions, episodes = _budget(env, run.decisions, run.episodes)
    cap = episode_cap(env, table, run.max_ticks)
    long_episodes: list[tuple[int, str]] = []
    agent = make_agent(env)
    runtime = AdaptationRuntime(Path(run.folder), agent, on_problem=_refuse)
    figures: dict[str, dict[str, list[float]]] = {arm: {} for arm in ARMS}
    interrupted_at: dict[str, dict[int, int]] = {arm: {} for arm in ARMS}
    goal_reached: list[bool] = []
    try:
        check_states(env, run.seeds[0], table, run.qtable, runtime)
        for seed in run.seeds:
            for arm in ARMS:
                def tell(text: str, seed: int = seed, arm: str = arm) -> None:
                    long_episodes.append((seed, arm))
                    said = f"{run.label}seed {seed}, {ARM_LABELS[arm]} arm: {text}"
                    if on_warning is not None:
                        on_warning(said)
                    else:
                        tell_command(said)  # on a worker: to the command, as it runs

                try:
                    result = control(
                        env, atomic_policy(env, table, seed, system.exploit), runtime if arm == "autocop" else None,
                        agent=agent, decisions=decisions, episodes=episodes, seed=seed, check_every=0,
                        interrupt=run.interrupt, max_ticks=cap, on_warning=tell,
                    )
                except BadReward as exc:  # which of the runs met it
                    raise BadReward(f"{run.label}seed {seed}, {ARM_LABELS[arm]} arm: {exc}") from None
                for name, value in result.figures().items():
                    figures[arm].setdefault(name, []).append(value)
                for step, count in result.interrupted_at.items():
                    interrupted_at[arm][step] = interrupted_at[arm].get(step, 0) + count
                goal_reached.append(result.goal_reached)
            if on_seed is not None:
                on_seed(seed)
        files = {a.file: a.digest for a in sorted(runtime.adaptations.values(), key=lambda a: a.file)}
        return SeedFigures(figures, goal_reached, len(runtime), files, interrupted_at, long_episodes)
    finally:
        runtime.close()


def _contiguous(items: list[int], parts: int) -> list[list[int]]:
    """``items`` cut into at most ``parts`` contiguous runs of nearly equal length."""
    parts = max(1, min(parts, len(items)))
    size, extra = divmod(len(items), parts)
    runs, start = [], 0
    for k in range(parts):
        end = start + size + (1 if k < extra else 0)
        runs.append(items[start:end])
        start = end
    return runs


# The simulator's event counters (and their rates per 1000 ticks) get count intervals.
# (Counts bounded by the episodes, such as deliveries, are not Poisson: they keep Student's t.)
COUNT_METRICS = frozenset({
    "crashes", "wrong_lane", "over_limit", "too_slow", "vehicles", "overtaken", "wrong_pickups", "wrong_dropoffs",
    "interruptions", "value_stops", "crashes_in_adaptations", "crashes_in_atomic",
})


def _summary(name: str, values: list[float], figures: Mapping[str, list[float]]) -> Summary:
    if name in COUNT_METRICS:
        return summarize_counts(values)
    if name.endswith("_per_1000_ticks") and name[: -len("_per_1000_ticks")] in COUNT_METRICS:
        return summarize_counts(figures[name[: -len("_per_1000_ticks")]], figures["actions"], 1000.0)
    return summarize(values)


def learned_decision_cost(table: Any, spec: str) -> float:
    """η the Q-table was learned with (``learn``'s provenance), else the simulator's default."""
    from autocop_cli.learning import default_decision_cost

    recorded = (table.provenance.get("parameters") or {}).get("decision_cost")
    if isinstance(recorded, (int, float)) and not isinstance(recorded, bool) and recorded >= 0:
        return float(recorded)
    return default_decision_cost(spec)


def targets(
    sim: str, arms: Mapping[str, Mapping[str, Summary]], differences: Mapping[str, Summary], episodic: bool = False
) -> list[Target]:
    """The targets: return (and success, where there is a goal) no worse for every environment,
    and the bundled simulators' own."""
    atomic, autocop = arms["atomic"], arms["autocop"]
    found: list[Target] = []
    for name in ("return_per_episode" if episodic else "return_per_tick", "success_rate"):
        if name in differences:
            diff = differences[name]
            found.append(Target(
                f"{name} no worse (95% interval of the paired difference not below 0)", diff.high >= 0,
                f"{_number(autocop[name].mean)} vs {_number(atomic[name].mean)}, difference {_interval(diff)}",
            ))
    if sim == "driving":
        a, b = atomic["interventions_per_1000_ticks"].mean, autocop["interventions_per_1000_ticks"].mean
        found.append(Target(
            "Auto-COP needs at most half the interventions per 1000 ticks of the atomic policy", b <= a / 2,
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
    atomic_write_text(path, dump_json(evaluation.document(), path))


def _refuse(message: str) -> None:
    raise AutocopError(f"cannot evaluate: {message}")


def _number(value: float) -> str:
    if isinstance(value, float) and math.isnan(value):
        return "n/a"
    if float(value).is_integer() and abs(value) < 1e15:
        return str(int(value))
    return f"{value:.3g}" if abs(value) < 1 else f"{value:.4g}" if abs(value) < 1000 else f"{value:.0f}"


def _interval(summary: Summary) -> str:
    if summary.low == summary.high or math.isnan(summary.mean):
        return _number(summary.mean)
    return f"{_number(summary.mean)} [{_number(summary.low)}, {_number(summary.high)}]"


def _ratio(b: float, a: float) -> str:
    return f"{b / a:.2f}x" if a and math.isfinite(b / a) else "n/a"


# ---- sweeps: one learning and one evaluation per value of a learning parameter ----------------

SWEEP_SCHEMA = "autocop/sweep@1"  # autocop/decision-costs@1 before: a sweep of η only


@dataclass
class Sweep:
    """``evaluate --sweep NAME=V,V,...`` (``--decision-costs`` sweeps η): per value of the
    learning parameter ``parameter``, what learning from the same options made of it and its
    evaluation (both arms act on the Q-table learned with that value)."""

    sim: str
    parameter: str  # a field of learning.LearnParams
    episodic: bool
    values: list[Any]
    learned: list[tuple[int, int]]  # per value: (adaptations written, rejected by the gate)
    evaluations: list[Evaluation]
    provenance: dict[str, Any] = field(default_factory=dict)

    @property
    def names(self) -> tuple[str, str, str]:
        per = "episode" if self.episodic else "tick"
        decisions = "decisions_per_episode" if self.episodic else "decisions_per_1000_ticks"
        return decisions, f"return_per_{per}", f"cost_adjusted_return_per_{per}"

    def pareto(self) -> list[bool]:
        """Per value: whether no other value gives Auto-COP both fewer decisions and a higher return."""
        decisions, ret, _ = self.names
        points = [(e.arms["autocop"][decisions].mean, e.arms["autocop"][ret].mean) for e in self.evaluations]
        return [
            not any(d2 <= d and r2 >= r and (d2, r2) != (d, r) for d2, r2 in points)
            for d, r in points
        ]

    def table(self) -> str:
        decisions, ret, adjusted = self.names
        seeds = self.evaluations[0].seeds if self.evaluations else []
        what = "the decision cost η" if self.parameter == "decision_cost" else self.parameter
        head = f"{self.sim}: the trade-off of {what}, {len(seeds)} seeds; mean [95% interval]"
        rows = [("η" if self.parameter == "decision_cost" else self.parameter, "adaptations",
                 f"{decisions} atomic", "Auto-COP", f"{ret} atomic", "Auto-COP",
                 "Auto-COP - atomic", f"{adjusted} Auto-COP - atomic", "Pareto")]
        for value, (kept, rejected), evaluation, front in zip(self.values, self.learned, self.evaluations, self.pareto()):
            atomic, autocop, diff = evaluation.arms["atomic"], evaluation.arms["autocop"], evaluation.differences
            rows.append((
                _value(value), f"{kept} ({rejected} rejected)",
                _interval(atomic[decisions]), _interval(autocop[decisions]),
                _interval(atomic[ret]), _interval(autocop[ret]), _interval(diff[ret]), _interval(diff[adjusted]),
                "yes" if front else "",
            ))
        return "\n".join([head, text_table(rows[0], rows[1:], right=range(1, len(rows[0])))])

    def document(self) -> dict[str, Any]:
        return {
            "schema": SWEEP_SCHEMA,
            "provenance": self.provenance,
            "sim": self.sim,
            "parameter": self.parameter,
            "values": list(self.values),
            "rows": [
                {"value": value, "adaptations": kept, "rejected": rejected, "pareto": front,
                 **{k: v for k, v in evaluation.document().items() if k not in ("schema", "provenance")}}
                for value, (kept, rejected), evaluation, front in zip(self.values, self.learned, self.evaluations, self.pareto())
            ],
        }


def parse_sweep(text: str) -> tuple[str, list[Any]]:
    """``--sweep NAME=V,V,...``: the learning parameter and its values, each of the field's type."""
    from autocop_cli.learning import LearnParams

    name, equals, values = text.partition("=")
    if not equals or not name.strip() or not values.strip():
        raise AutocopError(f"--sweep '{text}': expected NAME=VALUE,VALUE,..., like alpha=0.05,0.1,0.2")
    try:
        return name.strip(), [LearnParams.parse(name.strip(), value) for value in values.split(",")]
    except AutocopError as exc:
        raise AutocopError(f"--sweep '{text}': {exc}") from None


def sweep(
    sim: str | None,
    adaptations_dir: str | os.PathLike[str],
    parameter: str,
    values: list[Any],
    *,
    options: str | os.PathLike[str] | None = None,
    start_from: str | os.PathLike[str] | None = None,
    seeds: int = 10,
    first_seed: int = 1,
    decisions: int | None = None,
    episodes: int | None = None,
    progress: Callable[[int, int], None] | None = None,
    engine: Engine | None = None,
    on_warning: Callable[[str], None] | None = warn,
    interrupt: bool | None = None,
) -> Sweep:
    """Learn again with each value of the learning parameter ``parameter`` (a field of
    ``learning.LearnParams``) from the options the adaptations of ``adaptations_dir`` were
    learned from (``options``, default the options.yaml beside their adaptations.yaml), with
    their other learning parameters and seed (their provenance) and ``start_from``, generate
    the Python modules as the folder's were generated (``generate --no-interrupt`` or
    ``--interrupt``, as its manifest says; ``interrupt=False``, ``evaluate --no-interrupt``:
    open-loop) and evaluate them on seeds ``first_seed ..`` (as ``evaluate``).

    The cells are tasks of ``engine`` (default: here, in turn): per value one learning
    (``learn_value``), then per seed one evaluation of both arms (``evaluate_seed``) that
    depends on it alone. Every cell is a pure function of its value and seed, so the sweep is
    the same whatever ran it. ``progress(done, tasks)`` is told as the tasks finish, and
    ``on_warning`` of an episode that may never end, as in ``evaluate``."""
    from dataclasses import fields, replace

    from autocop_cli.learning import LearnParams, read_adaptations

    if not values:
        raise AutocopError(f"--sweep {parameter}: expected at least one value")
    if isinstance(seeds, bool) or not isinstance(seeds, int) or seeds < 2:
        raise AutocopError(f"seeds: expected an integer >= 2 (an interval needs two runs), got {seeds!r}")
    found = _beside(adaptations_dir, "adaptations.yaml")
    options_path = Path(options) if options is not None else _beside(adaptations_dir, "options.yaml")
    adaptations_file = read_adaptations(found)
    learned = adaptations_file.provenance
    sim = sim or (adaptations_file.sim or {}).get("sim")  # --sim may be left out, as for evaluate
    recorded = learned.get("parameters") or {}
    base = LearnParams(seed=learned.get("seed") or 0, **{
        f.name: recorded[f.name] for f in fields(LearnParams) if f.name in recorded and f.name != "seed"
    })
    known = [f.name for f in fields(LearnParams)]
    if parameter not in known:
        raise AutocopError(f"--sweep {parameter}: not a learning parameter; one of {', '.join(known)}")
    runner = runner_of(engine)
    if parameter == "interrupt":  # each value's modules as it learned them
        if interrupt is not None:
            raise AutocopError("--sweep interrupt=...: the modules of each value run as it learned them; leave out --no-interrupt")
    elif interrupt is None:  # as the folder's modules were generated
        generated = generated_by(module_folder(adaptations_dir))
        interrupt = None if generated is None else generated.interrupt
    cells = []
    for value in values:
        params = replace(base, **{parameter: value})
        try:
            params.check()  # every value before any learning
        except AutocopError as exc:
            raise AutocopError(f"--sweep {parameter}={_value(value)}: {exc}") from None
        cells.append(LearnCell(sim, runner.located(options_path),
                               None if start_from is None else runner.located(start_from), params, interrupt))
    seed_list = list(range(first_seed, first_seed + seeds))
    runs = [SeedRun(sim, "", "", None, (seed,), decisions, episodes) for seed in seed_list]  # the folder: the task's
    evaluate_one = evaluate_seed
    if on_warning is not None:
        if runner.in_process:
            evaluate_one = partial(evaluate_seed, on_warning=on_warning)
        else:
            runner.hear(on_warning)
    follows = [[replace(run, label=f"{parameter}={_value(value)}, ") for run in runs] for value in values]
    done = runner.map_then(learn_value, cells, evaluate_one, follows, progress)

    result = Sweep(sim, parameter, False, list(values), [], [])
    for cell_value, cell, (learned_value, figures) in zip(values, cells, done):
        with learned_value.unpacked() as folder:
            plan = _plan(sim, folder, seeds, first_seed, decisions, episodes, None, None, "final")
            evaluation = _summarize(plan, figures, cell.params.decision_cost, "final", interrupt is not False,
                                    learned_here=f"of {parameter}={_value(cell_value)}")
        result.learned.append((learned_value.adaptations, learned_value.rejected))
        result.evaluations.append(evaluation)
        result.episodic = plan.system.env.episodic
    inputs = [options_path, found] + ([Path(start_from)] if start_from is not None else [])
    parameters = {"sim": sim, "parameter": parameter, "values": list(values), "seeds": seeds, "first_seed": first_seed,
                  **({"decisions": decisions} if decisions else {}), **({"episodes": episodes} if episodes else {}),
                  **({"interrupt": interrupt} if interrupt is not None else {})}  # (how the modules were generated)
    result.provenance = provenance("evaluate", inputs, parameters, first_seed)
    return result


def sweep_decision_costs(
    sim: str | None, adaptations_dir: str | os.PathLike[str], costs: list[float], **kwargs: Any,
) -> Sweep:
    """``evaluate --decision-costs``: the sweep of η (``sweep`` of ``decision_cost``)."""
    if not costs or any(isinstance(c, bool) or not (math.isfinite(c) and c >= 0) for c in costs):
        raise AutocopError(f"--decision-costs: expected a list of numbers >= 0, like 0,0.5,1,2,4; got {costs!r}")
    return sweep(sim, adaptations_dir, "decision_cost", [float(c) for c in costs], **kwargs)


@dataclass(frozen=True)
class LearnCell:
    """One value of a sweep: what its learning task runs."""

    sim: str
    options: str
    start_from: str | None
    params: Any  # learning.LearnParams, with the cell's value
    interrupt: bool | None = None  # how its modules are generated (codegen.generate's)


@dataclass(frozen=True)
class Learned:
    """What a learning task made: its counts, and the files of its folder (adaptations.yaml,
    qtable.json, the Python modules) as bytes, so that a task on another machine can evaluate
    them."""

    adaptations: int
    rejected: int
    files: dict[str, bytes]  # path relative to the folder -> contents

    @contextmanager
    def unpacked(self) -> Iterator[Path]:
        """The files in a scratch folder of this process, removed afterwards."""
        with tempfile.TemporaryDirectory(prefix="autocop-sweep-") as work:
            folder = Path(work)
            for name, contents in self.files.items():
                (folder / name).parent.mkdir(parents=True, exist_ok=True)
                (folder / name).write_bytes(contents)
            yield folder


def learn_value(cell: LearnCell) -> Learned:
    """Learn with ``cell``'s parameters and generate the Python modules, in a scratch folder
    of the process that runs it (a task of ``sweep``)."""
    from autocop_cli.codegen import generate
    from autocop_cli.learning import learn_file

    with tempfile.TemporaryDirectory(prefix="autocop-sweep-") as work:
        folder = Path(work)
        result = learn_file(cell.options, folder / "adaptations.yaml", sim=cell.sim, params=cell.params,
                            start_from=cell.start_from, on_warning=None)  # (as many cells, as many times: silent)
        generate(folder / "adaptations.yaml", "py", folder / "py", interrupt=cell.interrupt)
        files = {path.relative_to(folder).as_posix(): path.read_bytes()
                 for path in sorted(folder.rglob("*")) if path.is_file()}
    return Learned(len(result.adaptations), len(result.rejected), files)


def evaluate_seed(learned: Learned, run: SeedRun, on_warning: Callable[[str], None] | None = None) -> SeedFigures:
    """Both arms on ``run``'s seed with what ``learned`` holds (a task of ``sweep``)."""
    from dataclasses import replace

    with learned.unpacked() as folder:
        return run_seeds(replace(run, folder=str(module_folder(folder)), qtable=str(find_qtable(folder))),
                         on_warning=on_warning)


def _value(value: Any) -> str:
    if isinstance(value, bool):
        return str(value).lower()
    return f"{value:g}" if isinstance(value, float) else str(value)


def _beside(adaptations_dir: str | os.PathLike[str], name: str) -> Path:
    """``name`` in the folder of adaptations or the one above it (``generated/driving/py``)."""
    folder = Path(adaptations_dir)
    for candidate in (folder / name, folder.parent / name):
        if candidate.is_file():
            return candidate
    raise AutocopError(f"{folder}: no {name} in this folder or the one above it")


def write_sweep(path: str | os.PathLike[str], swept: Sweep) -> None:
    atomic_write_text(path, dump_json(swept.document(), path))
