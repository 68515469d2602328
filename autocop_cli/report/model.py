"""What the report shows, read from the result files into plain data (no drawing here).

Each reader checks the part of its file the report uses and raises ``InputError`` naming the
file and the field; everything else in the files is left alone, so an evaluation with more
metrics (or fewer) is shown as it is. The model is also what the page embeds as JSON, so a
reader of the page (or a test) can compare every plotted number with its source.
"""

from __future__ import annotations

import csv
import dataclasses
import json
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from autocop_cli.errors import AutocopError, InputError
from autocop_cli.fileio import STDIN, STDIN_NAME, line_of, load_plain

ARM_LABELS = {"atomic": "atomic", "autocop": "Auto-COP"}
SWEEP_KEYS = ("decision_costs", "sweep")  # where an evaluation keeps its sweep of decision costs
# (or under any other key: a list of entries that each have a cost and arms)
COST_KEYS = ("decision_cost", "eta", "cost")  # the name of an entry's decision cost
# The largest magnitude a plotted number may have: the plotting library's axis arithmetic
# overflows near a float's limit, and no metric of a run comes near this.
MAX_PLOTTED = 1e15


@dataclass(frozen=True)
class Interval:
    mean: float | None  # None: undefined (no episode ended, say)
    low: float | None
    high: float | None

    def document(self) -> dict[str, Any]:
        return {"mean": self.mean, "ci95": [self.low, self.high]}


@dataclass(frozen=True)
class MetricRow:
    name: str
    arms: dict[str, Interval]  # arm -> mean and 95% interval
    difference: Interval | None  # Auto-COP minus atomic, paired by seed


@dataclass(frozen=True)
class SweepPoint:
    value: Any  # of the parameter swept: η, or a learning parameter's (a number, true/false, a choice)
    arms: dict[str, tuple[float, float]]  # arm -> (decisions, return)


@dataclass(frozen=True)
class Sweep:
    decisions: str  # the metric on the x axis, e.g. decisions_per_1000_ticks
    returns: str  # the metric on the y axis, e.g. return_per_tick
    points: tuple[SweepPoint, ...]
    parameter: str = "decision_cost"  # what was swept (a field of learning.LearnParams)
    sim: str | None = None  # the simulator, as a sweep's own file names it


@dataclass(frozen=True)
class Evaluation:
    sim: str
    params: dict[str, Any]
    seeds: list[int]
    budget: dict[str, Any]
    adaptations_in_force: int | None
    decision_cost: float | None  # η of the cost-adjusted return, when the evaluation names one
    arms: tuple[str, ...]
    metrics: tuple[MetricRow, ...]
    targets: tuple[dict[str, Any], ...]
    notes: tuple[str, ...]
    sweep: Sweep | None
    sweep_problem: str | None  # a sweep was found but not in a shape this report reads
    provenance: dict[str, Any]


@dataclass(frozen=True)
class Curve:
    label: str
    unit: str  # "episodes" or "ticks"
    points: tuple[tuple[int, float], ...]  # (episode or end tick, return per episode or per 1000 ticks)
    sim: str | None = None  # the simulator of the run, as its file names it


@dataclass(frozen=True)
class TimelineBatch:
    tick: int  # ticks run at the end of the batch
    ticks: int  # ticks in the batch
    adaptations: int  # in force at its end
    rates: dict[str, float]
    events: dict[str, int]  # kind -> count in this batch


@dataclass(frozen=True)
class ChangeWindow:
    tick: int
    change: str  # "speed_limit=50"
    before: dict[str, float]  # metric -> rate per 1000 ticks between the previous change and this one
    after: dict[str, float]  # ... between this change and the next one (or the end)


@dataclass(frozen=True)
class Timeline:
    batches: tuple[TimelineBatch, ...]
    changes: tuple[ChangeWindow, ...]
    totals: dict[str, int]  # created, replaced, withdrawn, failed
    sim: str | None = None  # the simulator of the online run, as its provenance names it


@dataclass(frozen=True)
class AdaptationView:
    context: str
    state: tuple
    actions: tuple[str, ...]


@dataclass(frozen=True)
class Adaptations:
    sim: str | None
    params: dict[str, Any]
    items: tuple[AdaptationView, ...]


@dataclass
class ReportModel:
    evaluation: Evaluation
    curves: list[Curve] = field(default_factory=list)
    timeline: Timeline | None = None
    adaptations: Adaptations | None = None


# ---- the evaluation ---------------------------------------------------------------------------


def read_evaluation(path: str | os.PathLike[str]) -> Evaluation:
    where = str(path)
    sweeps = ("autocop/sweep@1", "autocop/decision-costs@1")
    document = load_plain(path, "autocop/evaluation", older=sweeps)
    if document["schema"] in sweeps:  # evaluate --decision-costs/--sweep --json FILE
        raise InputError(where, "'autocop/evaluation@1' (a sweep is drawn from --sweep FILE, "
                         "beside an evaluation)", line=line_of(where, ("schema",)), field="schema",
                         got=document["schema"])
    sim = document.get("sim")
    if not isinstance(sim, dict) or not isinstance(sim.get("sim"), str):
        raise InputError(where, "a mapping {sim: NAME, params: {...}}", field="sim", got=sim)
    params, budget, origin = (_mapping(where, holder.get(key), name) for holder, key, name in
                              ((sim, "params", "sim.params"), (document, "budget", "budget"),
                               (document, "provenance", "provenance")))
    notes = document.get("notes") or []
    if not (isinstance(notes, list) and all(isinstance(note, str) for note in notes)):
        raise InputError(where, "a list of texts", field="notes", got=notes)
    arms_document = document.get("arms")
    if not isinstance(arms_document, dict) or not arms_document:
        raise InputError(where, "a mapping of arms to their metrics", field="arms", got=arms_document)
    arms = tuple(arms_document)
    names: list[str] = []
    for arm, metrics in arms_document.items():
        if not isinstance(metrics, dict):
            raise InputError(where, "a mapping of metric names to {mean, ci95, values}", field=f"arms.{arm}", got=metrics)
        # an entry without a mean is not a metric (a later evaluation may keep more there): skipped
        names += [name for name, entry in metrics.items() if name not in names and isinstance(entry, dict) and "mean" in entry]
    differences = document.get("differences") or {}
    if not isinstance(differences, dict):
        raise InputError(where, "a mapping of metric names to {mean, ci95}", field="differences", got=differences)
    rows = []
    for name in names:
        per_arm = {
            arm: _interval(where, f"arms.{arm}.{name}", arms_document[arm][name])
            for arm in arms if isinstance(arms_document[arm].get(name), dict) and "mean" in arms_document[arm][name]
        }
        difference = differences.get(name)
        paired = _interval(where, f"differences.{name}", difference) if isinstance(difference, dict) and "mean" in difference else None
        rows.append(MetricRow(name, per_arm, paired))
    targets = document.get("targets") or []
    if not (isinstance(targets, list) and all(isinstance(t, dict) for t in targets)):  # (was: the section dropped)
        raise InputError(where, "a list of {name, met, detail}", line=line_of(where, ("targets",)), field="targets",
                         got=targets)
    sweep, problem = _sweep(document)
    seeds = document.get("seeds") or []
    if not (isinstance(seeds, list) and all(isinstance(s, int) and not isinstance(s, bool) for s in seeds)):
        raise InputError(where, "a list of seeds (integers)", line=line_of(where, ("seeds",)), field="seeds", got=seeds)
    return Evaluation(
        sim=sim["sim"], params=params, seeds=seeds,
        budget=budget, adaptations_in_force=document.get("adaptations_in_force"),
        decision_cost=cost if _number_or_null(cost := document.get("decision_cost")) else None, arms=arms, metrics=tuple(rows),
        targets=tuple(targets),
        notes=tuple(notes), sweep=sweep, sweep_problem=problem, provenance=origin,
    )


def _mapping(where: str, value: Any, name: str) -> dict[str, Any]:
    """The field ``name``'s ``value`` as a mapping (absent or null: an empty one); else the ``InputError``."""
    if value is None:
        return {}
    if not isinstance(value, dict):
        raise InputError(where, "a mapping", field=name, got=value)
    return dict(value)


def _interval(where: str, name: str, entry: Any) -> Interval:
    expected = f"{{mean: number or null, ci95: [low, high]}}, low <= mean <= high, each within ±{MAX_PLOTTED:g}"
    if not isinstance(entry, dict) or "mean" not in entry:
        raise InputError(where, expected, field=name, got=entry)
    mean, ci95 = entry["mean"], entry.get("ci95", [entry["mean"], entry["mean"]])
    if not (_number_or_null(mean) and isinstance(ci95, list) and len(ci95) == 2 and all(map(_number_or_null, ci95))):
        raise InputError(where, expected, field=name, got=entry)
    numbers = [v for v in (ci95[0], mean, ci95[1]) if v is not None]
    if numbers != sorted(numbers):
        raise InputError(where, expected, field=name, got=entry)
    return Interval(*(None if v is None else float(v) for v in (mean, *ci95)))


def _number_or_null(value: Any) -> bool:
    """None, or a number (not a bool) a plot can draw: finite, within ±MAX_PLOTTED."""
    return value is None or (isinstance(value, (int, float)) and not isinstance(value, bool)
                             and abs(value) <= MAX_PLOTTED)


def _sweep(document: dict[str, Any]) -> tuple[Sweep | None, str | None]:
    """The sweep of decision costs, if the evaluation has one: a list of entries, each with its
    cost (``decision_cost``) and ``arms.<arm>.<metric>.mean`` like the evaluation's own; and
    what was expected, when a sweep is there in another shape. A sweep document
    (``autocop/sweep@1``) names its ``parameter``, and each row its ``value``."""
    parameter = document.get("parameter")
    swept = isinstance(parameter, str) and bool(parameter)
    value_keys = ("value",) if swept else COST_KEYS

    def looks_swept(value: Any) -> bool:
        return isinstance(value, list) and bool(value) and all(
            isinstance(e, dict) and "arms" in e and any(k in e for k in COST_KEYS) for e in value)

    key = next((k for k in SWEEP_KEYS if k in document), None)
    key = key or next((k for k, value in document.items() if looks_swept(value)), None)
    if key is None:
        return None, None
    entries = document[key]
    expected = (
        "a list of {decision_cost: η, arms: {ARM: {decisions_per_...: {mean}, return_per_...: {mean}}}}"
    )
    if not isinstance(entries, list) or not entries:
        return None, expected
    points, axes = [], None
    for entry in entries:
        value = next((entry.get(key) for key in value_keys if isinstance(entry, dict) and key in entry), None)
        arms = entry.get("arms") if isinstance(entry, dict) else None
        acceptable = _number_or_null(value) or (swept and isinstance(value, (str, bool)))  # a choice, true/false
        if not acceptable or value is None or not isinstance(arms, dict) or not arms:
            return None, expected
        found = {}
        for arm, metrics in arms.items():
            if not isinstance(metrics, dict):
                return None, expected
            decisions = next((m for m in metrics if m.startswith("decisions_per")), None)
            returns = next((m for m in metrics if m.startswith("return_per")), None)
            if decisions is None or returns is None:
                return None, expected
            axes = axes or (decisions, returns)
            x, y = (metrics[m].get("mean") if isinstance(metrics[m], dict) else None for m in axes)
            if not (_number_or_null(x) and _number_or_null(y)) or x is None or y is None:
                return None, expected
            found[arm] = (float(x), float(y))
        points.append(SweepPoint(value if isinstance(value, (str, bool)) else float(value), found))
    assert axes is not None
    if all(isinstance(p.value, float) for p in points):  # numbers in their order, others as listed
        points.sort(key=lambda p: p.value)
    return Sweep(axes[0], axes[1], tuple(points), parameter if swept else "decision_cost"), None


def read_sweep(path: str | os.PathLike[str]) -> Sweep:
    """The trade-off written by ``autocop evaluate --sweep/--decision-costs ... --json FILE``
    (``autocop/sweep@1``: one row per value, each an evaluation; or the older
    ``autocop/decision-costs@1``, one row per η)."""
    document = load_plain(path, "autocop/sweep", older=("autocop/decision-costs@1",))
    sweep, problem = _sweep(document)
    if sweep is None:
        raise InputError(str(path), problem or "a list of rows, one per decision cost", field="rows")
    return dataclasses.replace(sweep, sim=_sim_name(document.get("sim")))


# ---- learning curves --------------------------------------------------------------------------


def curve_from_file(path: str | os.PathLike[str], label: str) -> Curve:
    """A learning curve written by ``autocop learn --curve``."""
    from autocop_cli.learning import read_learning_curve

    curve = read_learning_curve(path)
    for i, point in enumerate(curve.points):
        ticks, episodes, reward = point
        if not (_count(ticks) and _count(episodes) and abs(reward) <= MAX_PLOTTED):
            raise InputError(str(path), f"[ticks, episodes, reward]: counts from 0 to {MAX_PLOTTED:g}, a reward within "
                             f"±{MAX_PLOTTED:g} (what a plot can draw)", field=f"points[{i}]", got=list(point))
    return Curve(label, curve.unit, tuple(curve.returns()), curve.sim)


TRACE_LABELS = {"record": "atomic Q-learning (the recorded trace)", "online": "the online loop (its trace)"}


def curve_from_trace(path: str | os.PathLike[str], digest: Any = None) -> Curve:
    """The learning curve of the run a trace logged (``autocop record``'s trace is the atomic
    agent's training run, ``autocop online``'s the online loop's): its return per episode when
    the trace has episode ends, else per 1000 ticks, as ``learn --curve`` counts them. ``path``
    ``-`` reads standard input, fed to ``digest`` as it is read (``read_trace``)."""
    from autocop_cli.learning import CURVE_TICKS, CurveKeeper
    from autocop_cli.traces import read_trace

    header, batches = read_trace(path, batch_size=5000, digest=digest)
    path = STDIN_NAME if str(path) == STDIN else path
    command = header.provenance.get("command") if header is not None else None
    label = TRACE_LABELS.get(command, f"the run of {Path(path).name}")
    ticks = episodes = 0
    total = 0.0
    next_point = CURVE_TICKS
    episode_of_row = None
    ends = CurveKeeper()  # a point per episode end
    windows = CurveKeeper()  # a point per CURVE_TICKS
    for batch in batches:
        for row in batch:
            if episode_of_row is not None and row.episode != episode_of_row:  # truncated: ended
                episodes += 1
                ends.add(ticks, episodes, total)
            ticks += row.ticks
            total += row.reward
            episode_of_row = row.episode
            if row.done:
                episodes += 1
                ends.add(ticks, episodes, total)
                episode_of_row = None
            if ticks >= next_point:
                windows.add(ticks, episodes, total)
                next_point = ticks + CURVE_TICKS
    curve = ends.curve("episodes") if episodes else windows.curve("ticks", (ticks, episodes, total))
    for ticks_so_far, _, rewards_so_far in curve.points:
        if not abs(rewards_so_far) <= MAX_PLOTTED:  # (NaN too)
            raise AutocopError(f"{path}: the rewards add up to {rewards_so_far:.6g} in the first {ticks_so_far} ticks: "
                               f"a learning curve is drawn from sums within ±{MAX_PLOTTED:g}")
    return Curve(label, curve.unit, tuple(curve.returns()), None if header is None else header.sim)


# ---- the online timeline ----------------------------------------------------------------------


def read_timeline(path: str | os.PathLike[str]) -> Timeline:
    """A timeline written by ``autocop online --timeline`` (.jsonl or .csv)."""
    from autocop_cli.online import TIMELINE_SCHEMA, timeline_format

    where = str(path)
    try:
        with open(path, encoding="utf-8") as handle:
            lines = handle.read().splitlines()
    except FileNotFoundError:
        raise InputError(where, "a timeline file", got="no such file") from None
    except UnicodeDecodeError as exc:
        raise InputError(where, "UTF-8 text", got=f"byte {exc.object[exc.start]:#x}") from None
    if timeline_format(path) == "jsonl":
        head, records, summary = _timeline_jsonl(where, lines)
    else:
        head, records, summary = _timeline_csv(where, lines, TIMELINE_SCHEMA)
    if head.get("schema") != TIMELINE_SCHEMA:
        raise InputError(where, f"'{TIMELINE_SCHEMA}'", line=1, field="schema", got=head.get("schema"))
    batches = [_batch(where, line, record) for line, record in records]
    origin = _mapping(where, head.get("provenance"), "provenance")
    parameters = _mapping(where, origin.get("parameters"), "provenance.parameters")
    given = parameters.get("changes") or []
    changes = [c for c in given if isinstance(c, dict) and _count(c.get("tick"))] if isinstance(given, list) else []
    windows = _change_windows(batches, changes)
    totals = {}
    for kind in ("created", "replaced", "withdrawn", "failed"):
        total = summary.get(kind) or 0
        if not _count(total):
            raise InputError(where, "a count (an integer >= 0)", field=f"summary.{kind}", got=total)
        totals[kind] = total
    return Timeline(tuple(batches), tuple(windows), totals, _sim_name(parameters.get("sim")))


def _count(value: Any) -> bool:
    """An integer (not a bool) from 0 to MAX_PLOTTED."""
    return isinstance(value, int) and not isinstance(value, bool) and 0 <= value <= MAX_PLOTTED


def _batch(where: str, line: int, record: dict[str, Any]) -> TimelineBatch:
    """One batch's record of a timeline, each field checked: a count, a rate a plot can draw."""
    expected = ("a batch record {tick, ticks, adaptations: integers >= 0, per_1000_ticks: {metric: "
                f"number within ±{MAX_PLOTTED:g}}}, events: [{{kind}}, ...]}}")
    counts = [record.get(key) for key in ("tick", "ticks", "adaptations")]
    rates = record.get("per_1000_ticks")
    events = record.get("events")
    if not (all(map(_count, counts)) and isinstance(rates, dict) and isinstance(events, list)
            and all(_number_or_null(v) and v is not None for v in rates.values())
            and all(isinstance(e, dict) and isinstance(e.get("kind"), str) for e in events)):
        raise InputError(where, expected, line=line)
    kinds: dict[str, int] = {}
    for event in events:
        kinds[event["kind"]] = kinds.get(event["kind"], 0) + 1
    return TimelineBatch(*counts, {str(k): float(v) for k, v in rates.items()}, kinds)


def _timeline_jsonl(where: str, lines: list[str]) -> tuple[dict, list[tuple[int, dict]], dict]:
    documents = []
    for number, text in enumerate(lines, 1):
        if not text.strip():
            continue
        try:
            document = json.loads(text)
        except json.JSONDecodeError as exc:
            raise InputError(where, "one JSON object a line", line=number, got=str(exc)) from None
        if not isinstance(document, dict):
            raise InputError(where, "one JSON object a line", line=number, got=type(document).__name__)
        documents.append((number, document))
    if not documents:
        raise InputError(where, "a timeline header line", line=1, got="an empty file")
    head = documents[0][1]
    summary = documents[-1][1].get("summary") if len(documents) > 1 else None
    records = documents[1:-1] if isinstance(summary, dict) else documents[1:]
    return head, records, summary if isinstance(summary, dict) else {}


def _timeline_csv(
    where: str, lines: list[str], schema: str
) -> tuple[dict, list[tuple[int, dict]], dict]:
    if not lines or not lines[0].startswith("# "):
        raise InputError(where, "a '# {header}' first line", line=1)
    try:
        head = json.loads(lines[0][2:])
        summary = json.loads(lines[-1][len("# summary "):]) if lines[-1].startswith("# summary ") else {}
    except json.JSONDecodeError as exc:
        raise InputError(where, "a JSON header and summary", got=str(exc)) from None
    if not isinstance(head, dict):
        raise InputError(where, "a '# {header}' first line (a JSON object)", line=1, got=head)
    if not isinstance(summary, dict):
        raise InputError(where, "a '# summary {...}' last line (a JSON object)", line=len(lines), got=summary)
    if head.get("schema") != schema:  # before the rows: a CSV trace's
        raise InputError(where, f"'{schema}'", line=1, field="schema", got=head.get("schema"))
    body = [line for line in lines[1:] if not line.startswith("#")]
    records = []
    for number, row in enumerate(csv.DictReader(body), 3):
        try:
            rates = {k[: -len("_per_1000")]: float(v) for k, v in row.items() if k.endswith("_per_1000") and v != ""}
            events = json.loads(row["events"])
        except (KeyError, ValueError, TypeError):
            raise InputError(where, "a batch row with rates and events", line=number) from None
        counts = {key: int(cell) if isinstance(cell := row.get(key), str) and cell.isascii() and cell.isdigit() else cell
                  for key in ("tick", "ticks", "adaptations")}
        records.append((number, {**counts, "per_1000_ticks": rates, "events": events}))
    return head, records, summary


def _change_windows(batches: list[TimelineBatch], changes: list[dict]) -> list[ChangeWindow]:
    """Per change of the environment, the rates (per 1000 ticks, weighted by the batches' ticks)
    from the previous change (or the start) up to it, and from it up to the next (or the end).
    A batch counts where it ends: the one the change falls in is after it."""
    ordered = sorted(changes, key=lambda c: c["tick"])
    bounds = [0] + [c["tick"] for c in ordered] + [math.inf]

    def rates(start: float, end: float) -> dict[str, float]:
        totals: dict[str, float] = {}
        length = 0
        for batch in batches:
            if start < batch.tick <= end:
                length += batch.ticks
                for name, rate in batch.rates.items():
                    totals[name] = totals.get(name, 0.0) + rate * batch.ticks
        return {name: round(value / length, 3) for name, value in totals.items()} if length else {}

    return [
        ChangeWindow(c["tick"], f"{c.get('param')}={c.get('value')}", rates(bounds[i], bounds[i + 1]), rates(bounds[i + 1], bounds[i + 2]))
        for i, c in enumerate(ordered)
    ]


def _sim_name(sim: Any) -> str | None:
    """The simulator's name from a file's ``sim`` (a name, or ``{sim: NAME, params}``)."""
    name = sim.get("sim") if isinstance(sim, dict) else sim
    return name if isinstance(name, str) else None


# ---- the adaptations --------------------------------------------------------------------------


def read_adaptation_views(path: str | os.PathLike[str]) -> Adaptations:
    from autocop_cli.learning import read_adaptations

    source = read_adaptations(path)
    sim = source.sim or {}
    items = tuple(AdaptationView(a.context, tuple(a.state), tuple(a.actions)) for a in source.adaptations)
    return Adaptations(sim.get("sim"), dict(sim.get("params") or {}), items)


def default_inputs(evaluation: Path) -> dict[str, Path]:
    """The files a report reads besides the evaluation when none is named, as ``autocop demo``
    leaves them beside it: the recorded trace, the learning curve, the adaptations, a timeline, a
    sweep of decision costs."""
    folder = evaluation.parent
    names = {"trace": "trace.jsonl", "learning": "learning-curve.json", "adaptations": "adaptations.yaml",
             "timeline": "timeline.jsonl", "sweep": "decision-costs.json"}
    return {key: folder / name for key, name in names.items() if (folder / name).is_file()}
