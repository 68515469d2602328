"""Build the report: read the inputs, draw the figures, render the page, write the folder."""

from __future__ import annotations

import base64
import dataclasses
import functools
import hashlib
import json
import os
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from autocop_cli.errors import AutocopError
from autocop_cli.fileio import MANIFEST, STDIN, STDIN_NAME, atomic_replace_dir, provenance, sha256_file
from autocop_cli.learning import _value_text
from autocop_cli.report import figures as draw
from autocop_cli.report.model import (
    ARM_LABELS,
    Interval,
    ReportModel,
    curve_from_file,
    curve_from_trace,
    default_inputs,
    read_adaptation_views,
    read_evaluation,
    read_sweep,
    read_timeline,
)
from autocop_cli.runtime.evaluate import _number as number_text

REPORT_SCHEMA = "autocop/report@1"
PAGE = "report.html"
DATA = "report.json"


@dataclass(frozen=True)
class ReportResult:
    out_dir: Path
    page: Path
    figures: tuple[str, ...]  # figure names, in page order
    files: tuple[str, ...]  # every file written, relative to out_dir
    inputs: dict[str, Path]  # what was read: evaluation, trace, learning, adaptations, timeline


def build_report(
    evaluation: str | os.PathLike[str],
    out: str | os.PathLike[str] | None = None,
    *,
    trace: str | os.PathLike[str] | None = None,
    learning: str | os.PathLike[str] | None = None,
    adaptations: str | os.PathLike[str] | None = None,
    timeline: str | os.PathLike[str] | None = None,
    sweep: str | os.PathLike[str] | None = None,
    progress: Callable[[int, int], None] | None = None,
    sim: str | None = None,
) -> ReportResult:
    """Write the report of ``evaluation`` to the folder ``out`` (default: ``report/`` beside the
    evaluation), replaced as a whole. An input not named is taken from beside the evaluation when a
    file of its usual name is there (``trace.jsonl``, ``learning-curve.json``,
    ``adaptations.yaml``, ``timeline.jsonl``, ``decision-costs.json``), else left out with its
    figure. ``sweep`` (``evaluate --decision-costs --json``) draws the trade-off when the evaluation
    has none of its own. ``progress(done,
    figures)`` is told after each figure is drawn. ``sim``, the simulator the command line
    names (``--sim``), must be the evaluation's."""
    evaluation = Path(evaluation)
    named = {"trace": trace, "learning": learning, "adaptations": adaptations, "timeline": timeline, "sweep": sweep}
    for key, path in named.items():
        if path is not None and not (key == "trace" and str(path) == STDIN) and not Path(path).is_file():
            problem = "expected a file, got a folder" if Path(path).is_dir() else "no such file"
            raise AutocopError(f"{path}: {problem} (--{key})")
    found = default_inputs(evaluation) if evaluation.is_file() else {}
    inputs = {"evaluation": evaluation} | {
        key: Path(path) if path is not None else found[key]
        for key, path in named.items() if path is not None or key in found
    }
    out_dir = Path(out) if out is not None else default_report_dir(evaluation)
    check_replaceable(out_dir)
    model = ReportModel(read_evaluation(evaluation))
    if sim is not None and sim != model.evaluation.sim:  # a typo is no class
        raise AutocopError(
            f"--sim {sim}: {evaluation} is an evaluation of '{model.evaluation.sim}'"
        )
    system = _OneSystem(evaluation, model.evaluation.sim)
    if "sweep" in inputs and model.evaluation.sweep is None:
        sweep = system.check(inputs["sweep"], "sweep", read_sweep(inputs["sweep"]))
        model.evaluation = dataclasses.replace(model.evaluation, sweep=sweep, sweep_problem=None)
    digests = {}  # of the inputs, by the name provenance gives them
    if "trace" in inputs:
        piped = str(inputs["trace"]) == STDIN  # hashed as it is read: a pipe is read once
        digest = hashlib.sha256() if piped else None
        curve = curve_from_trace(inputs["trace"], digest=digest)
        model.curves.append(system.check(STDIN_NAME if piped else inputs["trace"], "trace", curve))
        if piped:
            digests[STDIN_NAME] = digest.hexdigest()
    if "learning" in inputs:
        curve = curve_from_file(inputs["learning"], "Q-learning with options (learn)")
        model.curves.append(system.check(inputs["learning"], "learning curve", curve))
    if len({c.unit for c in model.curves}) > 1:
        raise AutocopError(
            f"{inputs['trace']} and {inputs['learning']}: one counts episodes, the other ticks: "
            "they are not runs of the same simulator"
        )
    if "timeline" in inputs:
        model.timeline = system.check(inputs["timeline"], "timeline", read_timeline(inputs["timeline"]))
    if "adaptations" in inputs:
        views = read_adaptation_views(inputs["adaptations"])
        model.adaptations = system.check(inputs["adaptations"], "set of adaptations", views)

    drawn = _figures(model, progress)
    names = {key: STDIN_NAME if str(path) == STDIN else Path(path).name for key, path in inputs.items()}
    digests = {name: digests[name] if name in digests else sha256_file(inputs[key]) for key, name in names.items()}
    origin = provenance("report", digests, names)
    data = {
        "schema": REPORT_SCHEMA, "provenance": origin,
        "figures": {figure.name: figure.data for figure in drawn},
    }
    data_text = json.dumps(data, separators=(",", ":"), ensure_ascii=False, allow_nan=False) + "\n"
    files: dict[str, str | bytes] = {}
    for figure in drawn:
        files[f"{figure.name}.svg"] = figure.svg
        files[f"{figure.name}.png"] = figure.png
    files[DATA] = data_text
    files[PAGE] = _template().render(page=_page_view(model, drawn, origin, data_text))
    atomic_replace_dir(out_dir, files, manifest=origin)  # (names the figures, which hold no provenance, with their sha256)
    return ReportResult(out_dir, out_dir / PAGE, tuple(f.name for f in drawn), (*files, MANIFEST), inputs)


@dataclass(frozen=True)
class _OneSystem:
    """A report draws the runs of one system: each input that names its simulator must name the
    evaluation's (a trace or adaptations of another one drew on the page unnoticed)."""

    evaluation: Path
    sim: str

    def check(self, path: Path, what: str, read: Any) -> Any:
        """``read`` (what ``path`` holds), or an error when it names another simulator."""
        if read.sim is not None and read.sim != self.sim:
            raise AutocopError(
                f"{path}: a {what} of the simulator '{read.sim}', but the evaluation {self.evaluation} is of "
                f"'{self.sim}': a report draws the runs of one system"
            )
        return read


def default_report_dir(evaluation: str | os.PathLike[str]) -> Path:
    """Where the report of ``evaluation`` goes unless told: ``report/`` beside it."""
    return Path(evaluation).parent / "report"


def _figures(model: ReportModel, progress: Callable[[int, int], None] | None) -> list[draw.Figure]:
    """The figures the inputs allow, in page order."""
    evaluation, timeline, adaptations = model.evaluation, model.timeline, model.adaptations
    planned: list[Callable[[], draw.Figure]] = []
    if model.curves:
        planned.append(lambda: draw.draw_learning_curves(model.curves))
    planned.append(lambda: draw.draw_metrics(evaluation))
    if evaluation.sweep is not None:
        planned.append(lambda: draw.draw_sweep(evaluation.sweep, evaluation.arms))
    if timeline is not None and timeline.batches:
        planned.append(lambda: draw.draw_timeline(timeline))
    if adaptations is not None and adaptations.items:
        planned.append(lambda: draw.draw_adaptations(adaptations))
    drawn = []
    for figure in planned:
        drawn.append(figure())
        if progress is not None:
            progress(len(drawn), len(planned))
    return drawn


def check_replaceable(out_dir: Path) -> None:
    """Replace only a report: a folder autocop did not write is never swept away."""
    if not out_dir.exists():
        return
    if not out_dir.is_dir():
        raise AutocopError(f"{out_dir}: exists and is not a folder: give another -o/--out")
    page = out_dir / PAGE
    try:
        ours = page.is_file() and REPORT_SCHEMA in page.read_text(encoding="utf-8", errors="replace")
    except OSError:
        ours = False
    if not ours and any(out_dir.iterdir()):
        raise AutocopError(f"{out_dir}: a folder that is not an autocop report, not replaced: give another -o/--out")


# ---- the page ---------------------------------------------------------------------------------


@functools.cache
def _template() -> Any:
    import jinja2

    environment = jinja2.Environment(
        loader=jinja2.PackageLoader("autocop_cli.templates", "."),
        undefined=jinja2.StrictUndefined,
        autoescape=True,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
    )
    return environment.get_template("report/report.html.j2")


def _page_view(model: ReportModel, drawn: list[draw.Figure], origin: dict, data_text: str) -> dict[str, Any]:
    """Everything the template shows, decided here: the template only lays it out."""
    evaluation = model.evaluation
    arms = list(evaluation.arms)
    budget = ", ".join(f"{v} {k}" for k, v in evaluation.budget.items())
    seeds = evaluation.seeds
    subtitle = (
        f"{len(seeds)} seeds" + (f" ({seeds[0]}..{seeds[-1]})" if seeds else "")
        + (f", {budget} per run" if budget else "")
        + (f", {evaluation.adaptations_in_force} adaptations in force" if evaluation.adaptations_in_force is not None else "")
        + (f", decision cost {evaluation.decision_cost:g}" if evaluation.decision_cost is not None else "")
    )
    has_difference = any(row.difference is not None for row in evaluation.metrics)
    metric_rows = [
        {
            "name": row.name,
            "cells": [_interval_text(row.arms.get(arm)) for arm in arms]
            + ([_interval_text(row.difference)] if has_difference else []),
        }
        for row in evaluation.metrics
    ]
    headers = [ARM_LABELS.get(arm, arm) for arm in arms] + (["difference (paired)"] if has_difference else [])
    changes = []
    if model.timeline is not None:
        for change in model.timeline.changes:
            names = sorted(set(change.before) | set(change.after))
            changes.append({
                "title": f"tick {change.tick}: {change.change}",
                "rows": [(n, _number(change.before.get(n)), _number(change.after.get(n))) for n in names],
            })
    adaptation_rows = []
    if model.adaptations is not None:
        adaptation_rows = [
            (a.context, "[" + ", ".join(_value_text(v) for v in a.state) + "]", ", ".join(a.actions))
            for a in model.adaptations.items
        ]
    return {
        "schema": REPORT_SCHEMA,
        "title": f"autocop report: {evaluation.sim}",
        "subtitle": subtitle,
        "figures": [
            {"name": f.name, "title": f.title, "caption": f.caption,
             "src": "data:image/svg+xml;base64," + base64.b64encode(f.svg.encode("utf-8")).decode("ascii")}
            for f in drawn
        ],
        "metric_headers": headers,
        "metric_rows": metric_rows,
        "targets": [
            {"met": bool(t.get("met")), "name": str(t.get("name", "")), "detail": str(t.get("detail", ""))}
            for t in evaluation.targets
        ],
        "notes": list(evaluation.notes),
        "sweep_problem": evaluation.sweep_problem,
        "changes": changes,
        "adaptations": adaptation_rows,
        "provenance": json.dumps(origin, indent=2, ensure_ascii=False),
        "evaluation_provenance": json.dumps(evaluation.provenance, indent=2, ensure_ascii=False),
        # The plotted numbers, safe inside <script>: "<" only occurs in JSON strings, where
        # \u003c means the same, so nothing can close the element early.
        "data": data_text.strip().replace("<", "\\u003c"),
    }


def _interval_text(interval: Interval | None) -> str:
    if interval is None or interval.mean is None:
        return "n/a"
    if interval.low is None or interval.high is None or interval.low == interval.high:
        return _number(interval.mean)
    return f"{_number(interval.mean)} [{_number(interval.low)}, {_number(interval.high)}]"


def _number(value: float | None) -> str:
    return "n/a" if value is None else number_text(value)
