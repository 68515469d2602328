"""The main job, end to end: record, mine, learn, generate (Python and JavaScript), evaluate.

``autocop demo`` runs every stage of the pipeline on the bundled simulators, in a work folder of
its own (default ``./autocop-demo/``; the committed ``traces/`` and ``generated/`` are never
touched unless that folder is given), with the paper's budgets: a driving trace of 8000
decisions and a warehouse trace of 600 episodes (seed 0), learning over the same budgets, and
the evaluation protocol (docs/commands/evaluate.md) over 10 seeds. Per simulator it writes::

    WORKDIR/<sim>/trace.jsonl            the atomic agent's run (record)
    WORKDIR/<sim>/atomic-qtable.json     its Q-table (the atomic baseline)
    WORKDIR/<sim>/options.yaml           mined options (mine)
    WORKDIR/<sim>/adaptations.yaml       the adaptations learned (learn)
    WORKDIR/<sim>/qtable.json            the Q-table learned with them, which the runtime acts on
    WORKDIR/<sim>/learning-curve.json    the return while learning (learn --curve)
    WORKDIR/<sim>/py/  WORKDIR/<sim>/js/  the generated modules (generate)
    WORKDIR/<sim>/evaluation.json        atomic vs Auto-COP (evaluate)
    WORKDIR/<sim>/report/report.html     all of it in pictures (report), with the figures as files

so ``autocop run --sim driving --adaptations autocop-demo/driving --decisions 8000`` runs the result.

Learning starts from the recorded atomic Q-table (``autocop learn --start-from``): the learner
refines the atomic values the trace's agent already has and adds the options. Starting from zero
instead leaves the rarely visited states (the low speeds after a crash or at the start) with
untrained atomic values, and a greedy policy on them stalls at 0 km/h.

Before any stage writes, every file and folder of that list that exists is checked to be one an
earlier demo could have written: a file whose provenance names the command that writes it
(``WRITERS``), a ``py/`` or ``js/`` folder of generated modules, a report folder. Anything else
(a file written by hand, a folder of one's own) is refused, and nothing is written.
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

from autocop_cli.errors import AutocopError, warn

SIMULATORS = ("driving", "warehouse")
STAGES = 6  # record, mine, learn, generate, evaluate, report: one progress line each
DEFAULT_WORKDIR = Path("autocop-demo")
# Each file a demo writes in WORKDIR/<sim>/ -> the command its provenance names.
WRITERS = {
    "trace.jsonl": "record", "atomic-qtable.json": "record", "options.yaml": "mine",
    "adaptations.yaml": "learn", "qtable.json": "learn", "learning-curve.json": "learn",
    "evaluation.json": "evaluate",
}


@dataclass(frozen=True)
class Budget:
    """How much each stage runs: ``steps`` for the continuing driving task, ``episodes`` for the
    episodic warehouse."""

    record: int
    learn: int
    evaluate: int
    seeds: int


# The paper's budgets, and a small version of the same run for tests.
FULL = {"driving": Budget(8000, 8000, 8000, 10), "warehouse": Budget(600, 600, 600, 10)}
QUICK = {"driving": Budget(3000, 3000, 1000, 2), "warehouse": Budget(200, 200, 50, 2)}


@dataclass
class SimDemo:
    sim: str
    folder: Path
    files: list[Path]
    adaptations: int
    evaluation: object  # runtime.evaluate.Evaluation
    seconds: float
    report: Path  # the report's page


@dataclass
class DemoResult:
    workdir: Path
    sims: list[SimDemo]
    seconds: float

    @property
    def files(self) -> list[Path]:
        return [path for sim in self.sims for path in sim.files]


def demo(
    sims: Sequence[str] = SIMULATORS,
    workdir: str | os.PathLike[str] = DEFAULT_WORKDIR,
    *,
    quick: bool = False,
    seed: int = 0,
    progress: Callable[[str], None] | None = None,
    on_warning: Callable[[str], None] | None = warn,
) -> DemoResult:
    """Run the whole pipeline for each simulator in ``sims`` inside ``workdir``.

    ``quick`` uses small budgets (for tests: the same stages, the same code). ``progress`` is
    told what each stage did as it finishes, ``on_warning`` what its stages warn of.
    """
    unknown = [s for s in sims if s not in SIMULATORS]
    if unknown or not sims:
        raise AutocopError(f"demo simulator {', '.join(unknown) or '(none)'}: expected driving, warehouse or all")
    say = progress or (lambda message: None)
    budgets = QUICK if quick else FULL
    for sim in sims:
        _check_replaceable(Path(workdir) / sim)
    started = time.perf_counter()
    results = [_one(sim, Path(workdir) / sim, budgets[sim], seed, say, on_warning) for sim in sims]
    return DemoResult(Path(workdir), results, time.perf_counter() - started)


def _check_replaceable(folder: Path) -> None:
    """Refuse a ``folder`` holding a file or folder the demo would replace that is not one an
    earlier demo could have written (its provenance names another command, or none)."""
    from autocop_cli.codegen import LANGUAGES, check_replaceable as check_modules
    from autocop_cli.fileio import check_outputs, written_by
    from autocop_cli.report.page import check_replaceable as check_report

    check_outputs([(name, folder / name) for name in WRITERS], into=[("-o/--out", folder)])
    for name, command in WRITERS.items():
        path = folder / name
        if path.exists() and written_by(path) != command:
            raise AutocopError(
                f"{path}: not written by autocop {command} (its provenance does not say so), and "
                "demo would replace it: move it away, or give -o/--out another folder"
            )
    for lang in ("py", "js"):
        check_modules(folder / lang, LANGUAGES[lang])
    check_report(folder / "report")


def _one(
    sim: str, folder: Path, budget: Budget, seed: int, say: Callable[[str], None],
    on_warning: Callable[[str], None] | None,
) -> SimDemo:
    from autocop_cli.codegen import generate
    from autocop_cli.learning import LearnParams, learn_file
    from autocop_cli.mining import mine_trace, summary
    from autocop_cli.record import record
    from autocop_cli.report import build_report
    from autocop_cli.runtime.evaluate import evaluate, write_evaluation
    from autocop_cli.sims import make

    started = time.perf_counter()
    folder.mkdir(parents=True, exist_ok=True)
    env = make(sim)
    episodic = env.episodic
    unit = "episodes" if episodic else "decisions"

    def stage(number: int, name: str, began: float, what: str) -> None:
        say(f"[{sim}] {number}/6 {name:<8} {what} ({time.perf_counter() - began:.2f} s)")

    began = time.perf_counter()
    trace, atomic = folder / "trace.jsonl", folder / "atomic-qtable.json"
    recorded = record(
        env, trace, seed=seed, qtable_out=atomic, on_problem=on_warning,
        **({"episodes": budget.record} if episodic else {"steps": budget.record}),
    )
    stage(1, "record", began, f"{recorded.ticks} ticks" + (f" in {recorded.episodes} episodes" if episodic else "") + f" -> {trace}")

    began = time.perf_counter()
    options_file = folder / "options.yaml"
    options = mine_trace(trace, options_file, on_warning=on_warning, on_problem=on_warning)
    stage(2, "mine", began, f"{summary(options, limit=0)} -> {options_file}")

    began = time.perf_counter()
    adaptations_file, qtable_file = folder / "adaptations.yaml", folder / "qtable.json"
    curve_file = folder / "learning-curve.json"
    params = LearnParams(seed=seed, **({"episodes": budget.learn} if episodic else {"decisions": budget.learn}))
    learned = learn_file(
        options_file, adaptations_file, params=params, qtable_out=qtable_file, start_from=atomic, curve_out=curve_file,
        on_warning=on_warning,
    )
    stage(3, "learn", began, f"{len(learned.adaptations)} adaptations -> {adaptations_file}")

    began = time.perf_counter()
    generated = [generate(adaptations_file, lang, folder / lang) for lang in ("py", "js")]
    stage(4, "generate", began, " and ".join(f"{g.out_dir} ({len(g.files)} files)" for g in generated))

    began = time.perf_counter()
    evaluation_file = folder / "evaluation.json"
    evaluation = evaluate(
        sim, folder, seeds=budget.seeds, on_warning=on_warning,
        **({"episodes": budget.evaluate} if episodic else {"decisions": budget.evaluate}),
    )
    write_evaluation(evaluation_file, evaluation)
    stage(5, "evaluate", began, f"{budget.seeds} seeds x 2 arms x {budget.evaluate} {unit} -> {evaluation_file}")

    began = time.perf_counter()
    page = build_report(evaluation_file, folder / "report", trace=trace, learning=curve_file, adaptations=adaptations_file)
    stage(6, "report", began, f"{len(page.figures)} figures -> {page.page}")

    files = [trace, atomic, options_file, adaptations_file, qtable_file, curve_file]
    files += [g.out_dir for g in generated] + [evaluation_file, page.out_dir]
    return SimDemo(sim, folder, files, len(learned.adaptations), evaluation, time.perf_counter() - started, page.page)


def report(result: DemoResult) -> str:
    """The end of ``autocop demo``: the comparison tables and the paths of everything written."""
    parts = []
    for sim in result.sims:
        parts.append(sim.evaluation.table())
        parts.append("")
    parts.append(f"wrote, in {result.workdir}/ ({result.seconds:.1f} s):")
    for sim in result.sims:
        for path in sim.files:
            parts.append(f"  {path}{'/' if path.is_dir() else ''}")
    for sim in result.sims:
        parts.append(f"report of {sim.sim}: {sim.report} (open it in a browser)")
    first = result.sims[0]
    budget = "--episodes 600" if first.sim == "warehouse" else "--decisions 8000"
    parts.append(f"next: autocop run --sim {first.sim} --adaptations {first.folder} {budget}")
    return "\n".join(parts)
