"""The report's figures, drawn with matplotlib (Agg: no display) from the report model.

Each ``draw_*`` function takes plain data from ``report.model`` and returns a ``Figure``: its
SVG text and PNG bytes, both deterministic (no date or software version in their metadata, SVG
ids from a fixed salt), and the numbers it plots, which the page embeds for a reader to check.
matplotlib is imported here only, on first use: no other command pays for it.
"""

from __future__ import annotations

import io
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from autocop_cli.learning import CURVE_POINTS, _value_text
from autocop_cli.runtime.evaluate import _value as swept_value
from autocop_cli.report.model import (
    ARM_LABELS,
    Adaptations,
    Curve,
    Evaluation,
    MetricRow,
    Sweep,
    Timeline,
)

# One colour per arm (atomic, Auto-COP) and per timeline event, readable in print and by the
# colour-blind (Okabe & Ito's palette).
COLOURS = {"atomic": "#0072B2", "autocop": "#D55E00", "other": "#009E73"}
EVENT_COLOURS = {"created": "#009E73", "replaced": "#E69F00", "withdrawn": "#CC79A7", "failed": "#000000"}
EVENT_MARKERS = {"created": "^", "replaced": "D", "withdrawn": "v", "failed": "x"}
PATH_COLOURS = ("#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000", "#F0E442")
MOVES = {"north": (-1, 0), "south": (1, 0), "east": (0, 1), "west": (0, -1)}  # the warehouse's
GRID_LIMIT = 60  # rows or columns of a state grid drawn at most (a larger one would be unreadable)
# The names of the state variables of a bundled simulator: (the first one, the others).
STATE_AXES = {"driving": ("the speed (km/h)", "the lane and the proximity of the next vehicle")}
STYLE = {
    "font.family": "DejaVu Sans",  # ships with matplotlib: the same glyphs on every machine
    "font.size": 9,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "text.parse_math": False,  # names come from traces: a "$" in one is a dollar, not TeX
    "svg.hashsalt": "autocop-report",  # SVG element ids from a fixed salt: the same bytes every run
    "svg.fonttype": "none",  # text as text: a fifth faster to write than outlines, and selectable
    "figure.dpi": 100,
}


@dataclass(frozen=True)
class Figure:
    name: str  # file stem: learning-curve, metrics, ...
    title: str
    caption: str
    svg: str
    png: bytes
    data: dict[str, Any]  # the numbers plotted


def _pyplot() -> Any:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _render(name: str, title: str, caption: str, data: dict[str, Any], size: tuple[float, float],
            draw: Callable[[Any], None], margins: dict[str, float] | None = None) -> Figure:
    """Draw a figure and write it as SVG and PNG. ``margins`` (``subplots_adjust``'s) lay out a
    figure of many panels: ``tight_layout`` would measure every label first, a third of the time."""
    plt = _pyplot()
    import matplotlib

    with matplotlib.rc_context(STYLE):
        figure = plt.figure(figsize=size)
        try:
            draw(figure)
            if margins is None:
                figure.tight_layout()
            else:
                figure.subplots_adjust(**margins)
            svg, png = io.StringIO(), io.BytesIO()
            figure.savefig(svg, format="svg", metadata={"Date": None, "Creator": "autocop"})
            figure.savefig(png, format="png", dpi=150, metadata={"Software": "autocop"})
        finally:
            plt.close(figure)
    return Figure(name, title, caption, svg.getvalue(), png.getvalue(), data)


def _arm_label(arm: str) -> str:
    return ARM_LABELS.get(arm, arm)


def _arm_colour(arm: str) -> str:
    return COLOURS.get(arm, COLOURS["other"])


# ---- learning curves --------------------------------------------------------------------------


def draw_learning_curves(curves: Sequence[Curve]) -> Figure:
    unit = curves[0].unit
    ylabel = "return per episode" if unit == "episodes" else "return per 1000 ticks"
    xlabel = "episode" if unit == "episodes" else "tick"
    window = _smoothing(max(len(c.points) for c in curves)) if unit == "episodes" else 1
    # Episodes a point: 1, or more where a long run kept every other point (learning.CurveKeeper).
    per_point = max((b[0] - a[0] for c in curves for a, b in zip(c.points, c.points[1:])), default=1) if window > 1 else 1
    means_of = f"{window} points" if per_point > 1 else f"{window}"

    def draw(figure: Any) -> None:
        axes = figure.add_subplot()
        smoothed: list[float] = []
        for i, curve in enumerate(curves):
            colour = PATH_COLOURS[i % len(PATH_COLOURS)]
            xs = [x for x, _ in curve.points]
            ys = [y for _, y in curve.points]
            if window > 1:
                means = _moving_mean(ys, window)
                smoothed += means
                axes.plot(xs, ys, color=colour, alpha=0.2, linewidth=0.8)
                axes.plot(xs[window - 1:], means, color=colour, linewidth=1.8, label=f"{curve.label} (mean of {means_of})")
            else:
                axes.plot(xs, ys, color=colour, linewidth=1.8, marker="o", markersize=3, label=curve.label)
        if smoothed:  # the scale of the means: a few disastrous early episodes would flatten them
            low, high = min(smoothed), max(smoothed)
            pad = 0.15 * (high - low) or 1.0
            axes.set_ylim(low - pad, high + pad)
        axes.set_xlabel(xlabel)
        axes.set_ylabel(ylabel)
        axes.legend(loc="lower right", frameon=False)

    caption = (
        f"The {ylabel} while each learner trains"
        + (f"; the thick lines are moving means over {window} episodes (the axis fits them: the faint "
           "single episodes may leave it)" if window > 1 and per_point == 1 else "")
        + (f"; a point is the mean return of the episodes since the one before (up to {per_point}: a run of "
           f"more than {CURVE_POINTS:,} episodes keeps fewer points), the thick lines moving means over "
           f"{window} points (the axis fits them)" if per_point > 1 else "")
        + "."
    )
    data = {"unit": unit, "series": [{"label": c.label, "points": [list(p) for p in c.points]} for c in curves]}
    return _render("learning-curve", "Learning curves", caption, data, (8, 3.6), draw)


def _smoothing(n: int) -> int:
    return max(1, min(50, n // 20))


def _moving_mean(values: Sequence[float], window: int) -> list[float]:
    out, total = [], 0.0
    for i, value in enumerate(values):
        total += value
        if i >= window:
            total -= values[i - window]
        if i >= window - 1:
            out.append(total / window)
    return out


# ---- the evaluation's metrics -----------------------------------------------------------------


def draw_metrics(evaluation: Evaluation) -> Figure:
    rows = [row for row in evaluation.metrics if any(i.mean is not None for i in row.arms.values())]
    columns = 4
    lines = max(1, math.ceil(len(rows) / columns))

    def draw(figure: Any) -> None:
        from matplotlib.lines import Line2D

        for index, row in enumerate(rows):
            _metric_panel(figure.add_subplot(lines, columns, index + 1), row, evaluation.arms)
        keys = [Line2D([], [], marker="o", linestyle="", color=_arm_colour(arm)) for arm in evaluation.arms]
        figure.legend(keys, [_arm_label(arm) for arm in evaluation.arms], loc="upper center", ncol=len(keys),
                      frameon=False)

    caption = (
        f"Each metric of the two arms over {len(evaluation.seeds)} seeds: the mean and its 95 % interval "
        "(the whisker). The panels' scales differ: read the numbers in the table below."
    )
    data = {"metrics": {row.name: {arm: i.document() for arm, i in row.arms.items()} for row in rows}}
    height = 1.9 * lines + 0.5
    margins = {"left": 0.07, "right": 0.98, "bottom": 0.15 / height, "top": 1 - 0.55 / height, "wspace": 0.4,
               "hspace": 0.45}
    return _render("metrics", "Atomic policy against Auto-COP", caption, data, (10, height), draw, margins)


def _metric_panel(axes: Any, row: MetricRow, arms: Sequence[str]) -> None:
    """One metric: each arm's mean and interval side by side, in the arms' order and colours (the
    figure's legend names them; no tick labels: 19 panels of them cost a third of the drawing)."""
    from matplotlib.ticker import MaxNLocator

    for position, arm in enumerate(arms):
        interval = row.arms.get(arm)
        if interval is None or interval.mean is None:
            continue
        low = interval.low if interval.low is not None else interval.mean
        high = interval.high if interval.high is not None else interval.mean
        axes.errorbar(
            [position], [interval.mean], yerr=[[interval.mean - low], [high - interval.mean]],
            fmt="o", color=_arm_colour(arm), capsize=4, markersize=5,
        )
    axes.set_xticks([])
    axes.set_xlim(-0.6, len(arms) - 0.4)
    axes.yaxis.set_major_locator(MaxNLocator(4))
    axes.set_title(row.name.replace("_", " "), fontsize=9)
    axes.margins(y=0.25)


# ---- the decision-cost sweep ------------------------------------------------------------------


def draw_sweep(sweep: Sweep, arms: Sequence[str]) -> Figure:
    name = "η" if sweep.parameter == "decision_cost" else sweep.parameter
    label = "decision cost η" if sweep.parameter == "decision_cost" else sweep.parameter

    def draw(figure: Any) -> None:
        axes = figure.add_subplot()
        for arm in arms:
            points = [(p.value, *p.arms[arm]) for p in sweep.points if arm in p.arms]
            if not points:
                continue
            axes.plot([x for _, x, _ in points], [y for _, _, y in points], marker="o", color=_arm_colour(arm),
                      label=_arm_label(arm))
            for value, x, y in points:
                axes.annotate(f"{name}={swept_value(value)}", (x, y), textcoords="offset points", xytext=(4, 4), fontsize=8)
        axes.set_xlabel(sweep.decisions.replace("_", " "))
        axes.set_ylabel(sweep.returns.replace("_", " "))
        axes.legend(frameon=False)

    caption = (
        f"Decisions against return at each {label} (learning with each from the same options): "
        "up and to the left is better."
    )
    data = {
        "parameter": sweep.parameter, "decisions": sweep.decisions, "returns": sweep.returns,
        "points": [{"value": p.value, "arms": {a: list(v) for a, v in p.arms.items()}} for p in sweep.points],
    }
    title = "decision costs" if sweep.parameter == "decision_cost" else f"values of {sweep.parameter}"
    return _render("decision-costs", f"Decisions against return across {title}", caption, data, (6.5, 4), draw)


# ---- the online timeline ----------------------------------------------------------------------


def draw_timeline(timeline: Timeline) -> Figure:
    metrics = sorted({name for batch in timeline.batches for name in batch.rates})
    ticks = [batch.tick for batch in timeline.batches]
    change_ticks = [change.tick for change in timeline.changes]

    def draw(figure: Any) -> None:
        grid = figure.add_gridspec(1 + len(metrics), 1, height_ratios=[2] + [1] * len(metrics))
        top = figure.add_subplot(grid[0])
        top.step(ticks, [b.adaptations for b in timeline.batches], where="post", color="#444444", label="in force")
        for kind, colour in EVENT_COLOURS.items():
            hits = [(b.tick, b.adaptations, b.events[kind]) for b in timeline.batches if b.events.get(kind)]
            if hits:
                top.scatter([t for t, _, _ in hits], [a for _, a, _ in hits], s=[12 + 8 * n for _, _, n in hits],
                            marker=EVENT_MARKERS[kind], color=colour, label=f"{kind} ({timeline.totals.get(kind, 0)})",
                            zorder=3)
        top.set_ylabel("adaptations")
        top.legend(loc="lower left", bbox_to_anchor=(0, 1.0), frameon=False, ncol=5, fontsize=8)
        shared = top
        for i, name in enumerate(metrics):
            axes = figure.add_subplot(grid[i + 1], sharex=shared)
            axes.plot(ticks, [b.rates.get(name, math.nan) for b in timeline.batches], color="#0072B2", linewidth=1)
            axes.set_ylabel(name.replace("_", " "), rotation=0, ha="right", va="center", fontsize=8)
            if i < len(metrics) - 1:
                axes.tick_params(labelbottom=False)
        figure.axes[-1].set_xlabel("tick")
        for axes in figure.axes:
            for tick in change_ticks:
                axes.axvline(tick, color="#CC0000", linestyle="--", linewidth=1)
        if metrics:
            top.tick_params(labelbottom=False)

    caption = (
        "The online loop, batch by batch: the adaptations in force with those created, replaced and "
        "withdrawn (marker size: how many in the batch), then each metric per 1000 ticks"
        + (" ; the dashed lines are the changes of the environment." if change_ticks else ".")
    ).replace(" ;", ";")
    data = {
        "ticks": ticks, "adaptations": [b.adaptations for b in timeline.batches],
        "events": [b.events for b in timeline.batches], "totals": timeline.totals,
        "rates": {name: [b.rates.get(name) for b in timeline.batches] for name in metrics},
        "changes": [{"tick": c.tick, "change": c.change, "before": c.before, "after": c.after} for c in timeline.changes],
    }
    height = 2.2 + 0.9 * len(metrics)
    margins = {"left": 0.14, "right": 0.98, "bottom": 0.5 / height, "top": 1 - 0.35 / height, "hspace": 0.25}
    return _render("online-timeline", "The online loop", caption, data, (9, height), draw, margins)


# ---- the adaptations --------------------------------------------------------------------------


def draw_adaptations(adaptations: Adaptations) -> Figure:
    data = {
        "sim": adaptations.sim,
        "adaptations": [{"context": a.context, "state": list(a.state), "actions": list(a.actions)}
                        for a in adaptations.items],
    }
    world = grid_world(adaptations.sim, adaptations.params)
    if world is not None:
        width = 4.5 * len(world.panels) * max(1.0, world.columns / world.rows / 1.5)
        return _render("adaptations", "The adaptations on the grid", world.caption, data,
                       (min(12.0, width), 4.6), lambda figure: _grid_world(figure, world, adaptations))
    rows, columns, cells = _state_grid(adaptations)
    shown_rows, shown_columns = rows[:GRID_LIMIT], columns[:GRID_LIMIT]
    cells = {key: actions for key, actions in cells.items() if key[0] in shown_rows and key[1] in shown_columns}
    cut = len(rows) > GRID_LIMIT or len(columns) > GRID_LIMIT
    rows, columns = shown_rows, shown_columns
    row_label, column_label = STATE_AXES.get(adaptations.sim or "", ("the first state variable", "the others"))
    caption = (
        f"Each state that got an adaptation, and its option: rows are {row_label}, columns {column_label}"
        + (f" (the first {GRID_LIMIT} of each; every adaptation is in the table below)" if cut else "")
        + ". Actions are abbreviated by their initials (" + ", ".join(
            f"{short} {name}" for name, short in _abbreviations(adaptations).items()) + ")."
    )
    size = (max(6.0, 1.1 * len(columns) + 1.5), max(2.5, 0.45 * len(rows) + 1.3))
    return _render("adaptations", "Which state got which option", caption, data, size,
                   lambda figure: _grid(figure, rows, columns, cells, _abbreviations(adaptations), row_label, column_label))


Cell = tuple[int, int]


@dataclass(frozen=True)
class GridWorld:
    """A simulator whose states are cells of a grid: where each state is, and what each move does."""

    rows: int
    columns: int
    panels: tuple[tuple[str, Callable[[tuple], bool]], ...]  # (title, the states it shows)
    cell: Callable[[tuple], Cell]  # the (row, column) of a state
    moves: dict[str, Cell]  # action -> (drow, dcolumn); other actions stay in place
    walls: frozenset[Cell]  # cells a move cannot enter
    marks: dict[Cell, str]  # a letter in some cells: S start, G goal, ...
    caption: str

    def path(self, state: tuple, actions: Sequence[str]) -> list[Cell]:
        """The cells an option visits from ``state`` if each move goes where it is meant to."""
        row, column = self.cell(state)
        cells = [(row, column)]
        for action in actions:
            drow, dcolumn = self.moves.get(action, (0, 0))
            to = (row + drow, column + dcolumn)
            if 0 <= to[0] < self.rows and 0 <= to[1] < self.columns and to not in self.walls:
                row, column = to
            cells.append((row, column))
        return cells


def grid_world(sim: str | None, params: dict[str, Any]) -> GridWorld | None:
    """The grid of the warehouse or of a Gymnasium grid world (FrozenLake, CliffWalking); None for
    any other simulator."""
    drawn = "Each adaptation is drawn from its start cell (the dot) along the moves of its option"
    if sim == "warehouse":
        size = int(params.get("size", 5))
        marks = {tuple(c): "P" for c in params.get("packages") or []}
        if params.get("desk"):
            marks[tuple(params["desk"])] = "D"
        if isinstance(params.get("start"), (list, tuple)):
            marks[tuple(params["start"])] = "S"
        return GridWorld(
            size, size,
            (("free (looking for the package)", lambda s: len(s) == 3 and bool(s[2])),
             ("carrying the package", lambda s: len(s) == 3 and not s[2])),
            lambda s: (s[0], s[1]), dict(MOVES), frozenset(tuple(c) for c in params.get("walls") or []), marks,
            f"{drawn} (a state [x, y, ...] is row x from the north, column y from the west); left while the robot is free, right while "
            "it carries the package. P: package, D: desk, S: start; grey: walls; a square marks a pickup or dropoff.",
        )
    name = sim.split(":", 1)[1].split("-v")[0] if sim and sim.startswith("gymnasium:") else None
    if name == "FrozenLake":
        desc = params.get("desc")
        if not (isinstance(desc, list) and desc and all(isinstance(line, str) for line in desc)):
            try:
                from gymnasium.envs.toy_text.frozen_lake import MAPS
            except ImportError:
                return None
            desc = MAPS.get(params.get("map_name") or "4x4")
            if desc is None:
                return None
        columns = len(desc[0])
        marks = {(r, c): letter for r, line in enumerate(desc) for c, letter in enumerate(line) if letter in "SHG"}
        return GridWorld(
            len(desc), columns, (("", lambda s: len(s) == 1),), lambda s: divmod(int(s[0]), columns),
            {"a0": (0, -1), "a1": (1, 0), "a2": (0, 1), "a3": (-1, 0)}, frozenset(), marks,
            f"{drawn} as it is meant to go (on slippery ice a move may slip sideways). S: start, H: hole, G: goal; "
            "actions a0 left, a1 down, a2 right, a3 up.",
        )
    if name == "CliffWalking":
        marks = {(3, c): "C" for c in range(1, 11)} | {(3, 0): "S", (3, 11): "G"}
        return GridWorld(
            4, 12, (("", lambda s: len(s) == 1),), lambda s: divmod(int(s[0]), 12),
            {"a0": (-1, 0), "a1": (0, 1), "a2": (1, 0), "a3": (0, -1)}, frozenset(), marks,
            f"{drawn}. S: start, G: goal, C: the cliff (a step into it goes back to the start); actions a0 up, "
            "a1 right, a2 down, a3 left.",
        )
    return None


def _grid_world(figure: Any, world: GridWorld, adaptations: Adaptations) -> None:
    for index, (title, shows) in enumerate(world.panels):
        axes = figure.add_subplot(1, len(world.panels), index + 1)
        axes.set_xlim(-0.5, world.columns - 0.5)
        axes.set_ylim(world.rows - 0.5, -0.5)
        axes.set_aspect("equal")
        axes.set_xticks(range(world.columns))
        axes.set_yticks(range(world.rows))
        axes.set_xlabel("column")
        axes.set_ylabel("row")
        axes.grid(True, alpha=0.4)
        if title:
            axes.set_title(title, fontsize=9)
        for row, column in world.walls:
            axes.add_patch(_rectangle((column - 0.5, row - 0.5), 1, 1, "#999999"))
        for (row, column), letter in world.marks.items():
            axes.text(column + 0.32, row - 0.28, letter, fontsize=9, fontweight="bold", color="#555555",
                      ha="center", va="center")
        shown = [a for a in adaptations.items if shows(a.state)]
        for i, adaptation in enumerate(shown):
            colour = PATH_COLOURS[i % len(PATH_COLOURS)]
            offset = ((i % 5) - 2) * 0.06  # paths that share cells stay apart
            cells = world.path(adaptation.state, adaptation.actions)
            points = [(column + offset, row + offset) for row, column in cells]
            axes.plot([x for x, _ in points], [y for _, y in points], color=colour, linewidth=2, alpha=0.85)
            axes.plot(*points[0], marker="o", color=colour, markersize=7)
            for action, point in zip(adaptation.actions, points[1:]):
                if action not in world.moves:  # pickup, dropoff, ...: done where the robot stands
                    axes.plot(*point, marker="s", color=colour, markersize=6)
            if len(points) > 1 and points[-1] != points[-2]:
                axes.annotate("", xy=points[-1], xytext=points[-2],
                              arrowprops={"arrowstyle": "->", "color": colour, "linewidth": 2})


def _rectangle(corner: tuple[float, float], width: float, height: float, colour: str) -> Any:
    from matplotlib.patches import Rectangle

    return Rectangle(corner, width, height, color=colour)


def _state_grid(adaptations: Adaptations) -> tuple[list, list, dict]:
    """Rows: the distinct first values of the states; columns: the distinct rest; cells: the
    option of each state."""
    from autocop_cli.agent import state_sort_key

    states = [a.state for a in adaptations.items]
    rows = sorted({s[0] for s in states}, key=lambda v: state_sort_key((v,)))
    columns = sorted({s[1:] for s in states}, key=state_sort_key)
    cells = {(a.state[0], a.state[1:]): a.actions for a in adaptations.items}
    return rows, columns, cells


def _abbreviations(adaptations: Adaptations) -> dict[str, str]:
    names = sorted({action for a in adaptations.items for action in a.actions})
    short: dict[str, str] = {}
    for name in names:
        initials = "".join(word[0] for word in name.replace("-", "_").split("_") if word) or name[:1]
        candidate, extra = initials, 1
        while candidate in short.values():  # two actions with the same initials: add letters
            candidate = initials + name[len(initials) - 1 + extra: len(initials) + extra]
            extra += 1
            if extra > len(name):
                candidate = name
                break
        short[name] = candidate
    return short


def _grid(figure: Any, rows: list, columns: list, cells: dict, short: dict[str, str], row_label: str,
          column_label: str) -> None:
    axes = figure.add_subplot()
    axes.set_xlim(-0.5, len(columns) - 0.5)
    axes.set_ylim(len(rows) - 0.5, -0.5)
    axes.set_xticks(range(len(columns)), [", ".join(map(_value_text, c)) for c in columns], rotation=30, ha="right")
    axes.set_yticks(range(len(rows)), [_value_text(r) for r in rows])
    axes.set_xlabel(column_label)
    axes.set_ylabel(row_label)
    axes.grid(False)
    for (row, rest), actions in cells.items():
        i, j = rows.index(row), columns.index(rest)
        axes.add_patch(_rectangle((j - 0.45, i - 0.4), 0.9, 0.8, "#FCE3D2"))
        axes.text(j, i, " ".join(short[a] for a in actions), ha="center", va="center", fontsize=8)
