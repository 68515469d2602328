"""`autocop report`: the page opens in a real browser, and its figures show the files' numbers."""

from __future__ import annotations

import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

from autocop_cli import learning
from autocop_cli.demo import demo
from autocop_cli.errors import AutocopError
from autocop_cli.online import Change, online
from autocop_cli.report import build_report
from autocop_cli.report.figures import draw_adaptations, draw_learning_curves, grid_world
from autocop_cli.report.model import AdaptationView, Adaptations, curve_from_trace, read_evaluation
from autocop_cli.traces import read_trace

CHROMIUM_FLAGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
    "--disable-component-update", "--disable-sync", "--no-first-run",
]


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    """A quick demo (both simulators: each folder has a report already), an online run with a
    change and its timeline, and the driving evaluation with a sweep of decision costs added."""
    workdir = tmp_path_factory.mktemp("report")
    demo(("driving", "warehouse"), workdir, quick=True)
    timeline = workdir / "timeline.jsonl"
    online("driving", 6000, out=workdir / "online", changes=[Change(3000, "speed_limit", 50)], timeline=timeline, seed=0)
    document = json.loads((workdir / "driving" / "evaluation.json").read_text())
    document["eta_sweep"] = [  # under any name: a sweep is found by its shape
        {"decision_cost": cost, "arms": {
            arm: {"decisions_per_1000_ticks": {"mean": 1000 - 100 * cost * (arm == "autocop"), "ci95": [0, 0]},
                  "return_per_tick": {"mean": -1.0 - 0.1 * cost, "ci95": [0, 0]}}
            for arm in ("atomic", "autocop")
        }}
        for cost in (0, 0.5, 1)
    ]
    swept = workdir / "swept" / "evaluation.json"
    swept.parent.mkdir()
    swept.write_text(json.dumps(document))
    full = build_report(
        swept, workdir / "full-report", trace=workdir / "driving" / "trace.jsonl",
        learning=workdir / "driving" / "learning-curve.json", adaptations=workdir / "driving" / "adaptations.yaml",
        timeline=timeline,
    )
    return workdir, full


def embedded_data(page: Path) -> dict:
    match = re.search(r'<script type="application/json" id="report-data">(.*?)</script>', page.read_text(), re.S)
    assert match is not None
    return json.loads(match.group(1))


def test_every_figure_is_drawn_and_its_numbers_are_the_evaluations(results):
    workdir, full = results
    assert full.figures == ("learning-curve", "metrics", "decision-costs", "online-timeline", "adaptations")
    for name in full.figures:
        assert (full.out_dir / f"{name}.png").read_bytes().startswith(b"\x89PNG")
        assert "<svg" in (full.out_dir / f"{name}.svg").read_text()
    data = embedded_data(full.page)
    assert data == json.loads((full.out_dir / "report.json").read_text())
    assert data["schema"] == "autocop/report@1"
    assert {i["file"] for i in data["provenance"]["inputs"]} == {
        "evaluation.json", "trace.jsonl", "learning-curve.json", "adaptations.yaml", "timeline.jsonl"}
    # the figures hold no provenance of their own: the folder's manifest names each with its sha256
    manifest = json.loads((full.out_dir / "manifest.json").read_text())
    assert (manifest["schema"], manifest["provenance"]) == ("autocop/manifest@1", data["provenance"])
    assert {f["file"]: f["sha256"] for f in manifest["files"]} == {
        p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in full.out_dir.iterdir() if p.name != "manifest.json"}

    evaluation = json.loads((workdir / "swept" / "evaluation.json").read_text())
    plotted = data["figures"]["metrics"]["metrics"]
    for arm, metrics in evaluation["arms"].items():
        for name, summary in metrics.items():
            assert plotted[name][arm] == {"mean": summary["mean"], "ci95": summary["ci95"]}, (arm, name)
    sweep = data["figures"]["decision-costs"]
    assert [p["value"] for p in sweep["points"]] == [0, 0.5, 1]
    assert sweep["points"][2]["arms"]["autocop"] == [900, -1.1]

    adaptations = data["figures"]["adaptations"]["adaptations"]
    assert len(adaptations) == evaluation["adaptations_in_force"]


def test_the_learning_curve_of_a_trace_adds_up_to_its_rewards(results):
    workdir, full = results
    for sim in ("driving", "warehouse"):
        trace = workdir / sim / "trace.jsonl"
        rows = [row for batch in read_trace(trace)[1] for row in batch]
        curve = curve_from_trace(trace)
        assert curve.label == "atomic Q-learning (the recorded trace)"
        if sim == "warehouse":  # one point per episode: its return
            episodes: dict[int, float] = {}
            for row in rows:
                episodes[row.episode] = episodes.get(row.episode, 0.0) + row.reward
            assert [round(r, 6) for _, r in curve.points] == [round(r, 6) for r in episodes.values()]
        else:  # per 1000 ticks: the windows' returns add up to the whole
            assert curve.unit == "ticks" and [t for t, _ in curve.points][:3] == [1000, 2000, 3000]
            windows = [rows[i:i + 1000] for i in range(0, len(rows), 1000)]
            expected = [sum(r.reward for r in w) * 1000 / len(w) for w in windows]
            assert [round(r, 6) for _, r in curve.points] == [round(r, 6) for r in expected]
    plotted = embedded_data(full.page)["figures"]["learning-curve"]["series"][0]["points"]
    assert plotted == [list(p) for p in curve_from_trace(workdir / "driving" / "trace.jsonl").points]


def test_the_trace_may_come_from_standard_input(results, tmp_path):
    """`autocop report EVAL --trace -` said '-: no such file (--trace)', where every other command
    that reads a trace reads it from a pipe. The page is the file's, but for the input's name."""
    workdir, _ = results
    trace, evaluation = workdir / "driving" / "trace.jsonl", workdir / "driving" / "evaluation.json"
    pages = []
    for given, piped in ((str(trace), None), ("-", trace.read_bytes())):
        out = tmp_path / f"report-{len(pages)}"
        done = subprocess.run([sys.executable, "-m", "autocop_cli", "report", str(evaluation), "--trace", given,
                               "-o", str(out), "-q"], input=piped, capture_output=True)
        assert done.returncode == 0, done.stderr
        pages.append((out / "report.json").read_text())
    digest = hashlib.sha256(trace.read_bytes()).hexdigest()
    assert f'{{"file":"<stdin>","sha256":"{digest}"}}' in pages[1]
    assert pages[1].replace("<stdin>", "trace.jsonl") == pages[0]
    done = subprocess.run([sys.executable, "-m", "autocop_cli", "report", str(evaluation), "--trace", "-",
                           "-o", str(tmp_path / "empty")], input=b"", capture_output=True, text=False)
    assert done.returncode == 1
    assert done.stderr.decode() == ("error: <stdin>: expected a trace: a header line or row and rows, found nothing "
                                    "(standard input is empty)\n")


def test_a_trace_of_many_episodes_is_drawn_from_a_bounded_curve_that_says_so(results, monkeypatch):
    """A point per episode of a long recorded run made the report hold, plot and embed them all.
    Beyond CURVE_POINTS (here 60) a trace's curve keeps fewer points, each the mean return of
    its episodes (learning.CurveKeeper), and the caption says what a point is."""
    workdir, _ = results
    trace = workdir / "warehouse" / "trace.jsonl"
    every = curve_from_trace(trace)
    monkeypatch.setattr(learning, "CURVE_POINTS", 60)
    kept = curve_from_trace(trace)
    assert len(every.points) == 200 and 30 <= len(kept.points) <= 61
    returns = dict(every.points)
    start = 0
    for end, mean in kept.points:
        assert mean == pytest.approx(sum(returns[e] for e in range(start + 1, end + 1)) / (end - start))
        start = end
    assert kept.points[-1][0] == every.points[-1][0]
    drawn = draw_learning_curves([kept])
    step = kept.points[1][0] - kept.points[0][0]
    assert f"a point is the mean return of the episodes since the one before (up to {step}" in drawn.caption
    assert re.search(r"\(mean of \d+ points\)", drawn.svg)  # the legend: the moving mean is over points, not episodes
    assert "moving means over" in draw_learning_curves([every]).caption and "a point is" not in draw_learning_curves([every]).caption


def test_the_online_timeline_shows_each_batch_and_the_rates_around_the_change(results):
    workdir, full = results
    lines = [json.loads(line) for line in (workdir / "timeline.jsonl").read_text().splitlines()]
    batches = lines[1:-1]
    plotted = embedded_data(full.page)["figures"]["online-timeline"]
    assert plotted["ticks"] == [b["tick"] for b in batches]
    assert plotted["rates"]["wrong_lane"] == [b["per_1000_ticks"]["wrong_lane"] for b in batches]
    assert sum(sum(e.values()) for e in plotted["events"]) == sum(len(b["events"]) for b in batches)
    (change,) = plotted["changes"]
    assert change["tick"] == 3000 and change["change"] == "speed_limit=50"
    before = [b for b in batches if b["tick"] <= 3000]
    expected = sum(b["per_1000_ticks"]["over_limit"] * b["ticks"] for b in before) / sum(b["ticks"] for b in before)
    assert change["before"]["over_limit"] == round(expected, 3)
    assert "Rates per 1000 ticks before and after each change" in full.page.read_text()


def test_the_trade_off_of_evaluate_decision_costs_is_drawn(results, tmp_path):
    from autocop_cli.runtime.evaluate import sweep_decision_costs, write_sweep

    workdir, _ = results
    folder = workdir / "driving"
    write_sweep(tmp_path / "decision-costs.json", sweep_decision_costs(
        "driving", folder, [0.0, 2.0], start_from=folder / "atomic-qtable.json", seeds=2, decisions=300))
    built = build_report(folder / "evaluation.json", tmp_path / "report", sweep=tmp_path / "decision-costs.json")
    assert "decision-costs" in built.figures and built.inputs["sweep"] == tmp_path / "decision-costs.json"
    rows = json.loads((tmp_path / "decision-costs.json").read_text())["rows"]
    plotted = embedded_data(built.page)["figures"]["decision-costs"]
    assert plotted["decisions"] == "decisions_per_1000_ticks" and plotted["returns"] == "return_per_tick"
    assert [p["value"] for p in plotted["points"]] == [row["decision_cost"] for row in rows]
    for point, row in zip(plotted["points"], rows):
        for arm in ("atomic", "autocop"):
            metrics = row["arms"][arm]
            assert point["arms"][arm] == [metrics["decisions_per_1000_ticks"]["mean"], metrics["return_per_tick"]["mean"]]


def test_a_sweep_of_a_learning_parameter_is_drawn_by_its_values_and_an_older_sweep_file_still_reads(results, tmp_path):
    from autocop_cli.report.model import read_sweep
    from autocop_cli.runtime.evaluate import sweep, write_sweep

    workdir, _ = results
    folder = workdir / "driving"
    write_sweep(tmp_path / "alpha.json", sweep(
        "driving", folder, "alpha", [0.2, 0.05], start_from=folder / "atomic-qtable.json", seeds=2, decisions=300))
    built = build_report(folder / "evaluation.json", tmp_path / "report", sweep=tmp_path / "alpha.json")
    plotted = embedded_data(built.page)["figures"]["decision-costs"]
    assert plotted["parameter"] == "alpha"
    assert [p["value"] for p in plotted["points"]] == [0.05, 0.2]  # numbers in their order
    assert "Decisions against return at each alpha" in built.page.read_text()
    # a file of the earlier schema, one row per η under decision_cost, is read as before
    document = json.loads((tmp_path / "alpha.json").read_text())
    older = {"schema": "autocop/decision-costs@1", "provenance": {}, "sim": "driving",
             "rows": [{k: v for k, v in row.items() if k != "value"} for row in document["rows"]]}
    (tmp_path / "older.json").write_text(json.dumps(older))
    read = read_sweep(tmp_path / "older.json")
    assert read.parameter == "decision_cost" and [p.value for p in read.points] == [row["decision_cost"] for row in older["rows"]]


def test_an_input_of_another_simulator_than_the_evaluation_is_refused(results, tmp_path):
    """A driving evaluation drawn with the warehouse's trace, learning curve or adaptations made
    a page of two systems without a word; each input that names its simulator must name the
    evaluation's, and nothing is written otherwise."""
    workdir, _ = results
    evaluation = workdir / "driving" / "evaluation.json"
    for flag, name, what in (("trace", "trace.jsonl", "trace"), ("learning", "learning-curve.json", "learning curve"),
                             ("adaptations", "adaptations.yaml", "set of adaptations")):
        other = workdir / "warehouse" / name
        with pytest.raises(AutocopError) as caught:
            build_report(evaluation, tmp_path / "report", **{flag: other})
        assert str(caught.value) == (f"{other}: a {what} of the simulator 'warehouse', but the evaluation {evaluation} "
                                     "is of 'driving': a report draws the runs of one system")
    timeline = workdir / "timeline.jsonl"  # the online run's, on driving
    with pytest.raises(AutocopError, match=f"{timeline}: a timeline of the simulator 'driving', but the evaluation"):
        build_report(workdir / "warehouse" / "evaluation.json", tmp_path / "report", timeline=timeline)
    assert not (tmp_path / "report").exists()


def test_a_folder_that_is_not_a_report_is_never_replaced(results, tmp_path):
    workdir, _ = results
    (tmp_path / "notes.txt").write_text("mine")
    with pytest.raises(AutocopError, match="not an autocop report, not replaced"):
        build_report(workdir / "driving" / "evaluation.json", tmp_path)
    assert [p.name for p in tmp_path.iterdir()] == ["notes.txt"]


def test_the_evaluation_is_read_whatever_metrics_it_has(tmp_path):
    path = tmp_path / "evaluation.json"
    document = {
        "schema": "autocop/evaluation@1", "sim": {"sim": "gymnasium:FrozenLake-v1", "params": {}}, "seeds": [1, 2],
        "arms": {"atomic": {"return_per_episode": {"mean": 0.1, "ci95": [0.05, 0.15], "values": [0.05, 0.15]},
                            "success_rate": {"mean": None, "ci95": [None, None], "values": []},
                            "by_cost": [1, 2]},  # not a metric: left alone
                 "autocop": {"return_per_episode": {"mean": 0.2, "ci95": [0.1, 0.3], "values": [0.1, 0.3]}}},
        "differences": {"return_per_episode": {"mean": 0.1, "ci95": [0.0, 0.2]}},
        "decision_costs": [0.5, 1],  # a sweep this report cannot read
    }
    path.write_text(json.dumps(document))
    evaluation = read_evaluation(path)
    assert [m.name for m in evaluation.metrics] == ["return_per_episode", "success_rate"]
    first = evaluation.metrics[0]
    assert first.arms["autocop"].mean == 0.2 and first.difference.low == 0.0
    assert evaluation.metrics[1].arms["atomic"].mean is None and "autocop" not in evaluation.metrics[1].arms
    assert evaluation.sweep is None and evaluation.sweep_problem.startswith("a list of {decision_cost")


def test_a_bad_evaluation_is_one_error_line(tmp_path):
    bad = tmp_path / "evaluation.json"
    bad.write_text(json.dumps({"schema": "autocop/evaluation@1", "sim": {"sim": "driving"},
                               "arms": {"atomic": {"crashes": {"mean": "many"}}}}))
    result = subprocess.run([sys.executable, "-m", "autocop_cli", "report", str(bad)], capture_output=True, text=True)
    assert result.returncode == 1
    (line,) = result.stderr.strip().splitlines()
    assert line.startswith(f"error: {bad}: ") and "arms.atomic.crashes" in line and "expected {mean: number" in line
    assert not (tmp_path / "report").exists()


def _evaluation(**changes):
    document = {
        "schema": "autocop/evaluation@1", "sim": {"sim": "driving", "params": {}}, "seeds": [1, 2],
        "arms": {"atomic": {"return": {"mean": 1.0, "ci95": [0.5, 1.5]}},
                 "autocop": {"return": {"mean": 2.0, "ci95": [1.5, 2.5]}}},
    }
    return {**document, **changes}


@pytest.mark.parametrize("changes, field", [
    # a mutation fuzzer of `autocop report`'s inputs found each as an internal error (matplotlib's
    # ValueError for a negative error bar, its overflow near a float's limit, a TypeError)
    ({"arms": {"atomic": {"return": {"mean": 1.0, "ci95": [1e30, 1.5]}}}}, "arms.atomic.return"),
    ({"arms": {"atomic": {"return": {"mean": 1e308, "ci95": [1e308, 1e308]}}}}, "arms.atomic.return"),
    ({"notes": 1e308}, "notes"),
    ({"budget": [1, 2]}, "budget"),
    ({"provenance": "by hand"}, "provenance"),
    ({"sim": {"sim": "driving", "params": [80]}}, "sim.params"),
    # taken without a word: the targets section dropped, "0 seeds" shown
    ({"targets": "x"}, "targets"),
    ({"targets": [5]}, "targets"),
    ({"seeds": "abc"}, "seeds"),
])
def test_an_evaluation_a_report_cannot_draw_is_refused_naming_the_field(tmp_path, changes, field):
    path = tmp_path / "evaluation.json"
    path.write_text(json.dumps(_evaluation(**changes)))
    with pytest.raises(AutocopError, match=rf"^{re.escape(str(path))}(:\d+)?: field '{re.escape(field)}': expected "):
        read_evaluation(path)


def test_a_timeline_a_report_cannot_draw_is_refused_at_its_line(results, tmp_path):
    """The same fuzzer on timelines: a tick of 1e308 (matplotlib's axis arithmetic failed), a
    rate beyond what a plot draws, an event that is not a mapping, a provenance that is text
    (an AttributeError), a CSV header that is not an object. Each is one error at its line,
    and the file as `online --timeline` wrote it still reads."""
    from autocop_cli.report.model import read_timeline

    workdir, _ = results
    lines = (workdir / "timeline.jsonl").read_text().splitlines()
    assert read_timeline(workdir / "timeline.jsonl").batches
    head, batch = json.loads(lines[0]), json.loads(lines[1])
    mutants = {
        "tick": (1, {**batch, "tick": 1e308}), "rate": (1, {**batch, "per_1000_ticks": {"crashes": 1e308}}),
        "event": (1, {**batch, "events": ["created"]}), "provenance": (0, {**head, "provenance": "by hand"}),
    }
    for name, (index, document) in mutants.items():
        path = tmp_path / f"{name}.jsonl"
        path.write_text("\n".join(json.dumps(document) if i == index else line for i, line in enumerate(lines)) + "\n")
        where = f"{path}:{index + 1}: " if index else f"{path}: field 'provenance': "
        with pytest.raises(AutocopError) as caught:
            read_timeline(path)
        assert str(caught.value).startswith(where), (name, str(caught.value))
    csv_head = tmp_path / "head.csv"
    csv_head.write_text("# [1, 2]\nbatch,tick\n# summary {}\n")
    with pytest.raises(AutocopError, match=rf"^{re.escape(str(csv_head))}:1: expected a '# {{header}}' first line"):
        read_timeline(csv_head)


def test_the_learning_curve_report_md_quotes_is_the_demos(tmp_path):
    """report.md quotes the first points of the demo's driving learning curve, and their
    returns in prose: they were stale (3038 in the first 1000 ticks, where learning from the
    committed options and the recorded Q-table gives 4452)."""
    root = Path(__file__).resolve().parents[1]
    curve = tmp_path / "learning-curve.json"
    learned = subprocess.run(
        [sys.executable, "-m", "autocop_cli", "learn", str(root / "generated/driving/options.yaml"),
         "--seed", "0", "--start-from", str(root / "traces/driving.qtable.json"),
         "--curve", str(curve), "-o", str(tmp_path / "adaptations.yaml"), "-q"],
        capture_output=True, text=True)
    assert learned.returncode == 0, learned.stderr
    points = json.loads(curve.read_text())["points"]
    page = (root / "docs/commands/report.md").read_text()
    quoted = re.search(r'"points":\[(\[.*?\]),\.\.\.\]', page).group(1)
    assert json.loads(f"[{quoted}]") == points[:4]
    first, second = points[1][2] - points[0][2], points[2][2] - points[1][2]
    assert f"{first:.0f} in the\nfirst 1000 ticks, {second:.0f} in the next" in page


def test_a_curve_whose_sums_a_plot_cannot_draw_is_one_error_naming_the_file(results, tmp_path):
    """`benchmarks/fuzz_report.py --seed 1` found a learning curve with a reward of 1e308: its
    return per 1000 ticks overflowed to inf, and the report failed writing the page's data
    (`ValueError: Out of range float values are not JSON compliant`). A trace's rewards of
    1e308 made the same inf. Each is now one error naming the file, and the point."""
    from autocop_cli.report.model import curve_from_file

    workdir, _ = results
    curve = json.loads((workdir / "driving" / "learning-curve.json").read_text())
    curve["points"][1][2] = 1e308
    path = tmp_path / "learning-curve.json"
    path.write_text(json.dumps(curve))
    with pytest.raises(AutocopError, match=rf"^{re.escape(str(path))}: field 'points\[1\]': expected \[ticks, episodes, reward\]"):
        curve_from_file(path, "learn")
    lines = (workdir / "warehouse" / "trace.jsonl").read_text().splitlines()
    huge = [lines[0]] + [re.sub(r'"reward":[-0-9.e]+', '"reward":1e308', line) for line in lines[1:4]] + lines[4:]
    trace = tmp_path / "trace.jsonl"
    trace.write_text("\n".join(huge) + "\n")
    with pytest.raises(AutocopError, match=rf"^{re.escape(str(trace))}: the rewards add up to inf in the first \d+ ticks"):
        curve_from_trace(trace)


def test_a_sim_that_is_not_the_evaluations_is_refused(results, tmp_path):
    """`report --sim drivng` drew the report without a word."""
    workdir, _ = results
    evaluation = workdir / "driving" / "evaluation.json"
    expected = "^--sim drivng: .*evaluation.json is an evaluation of 'driving'$"
    with pytest.raises(AutocopError, match=expected):
        build_report(evaluation, tmp_path / "report", sim="drivng")
    assert not (tmp_path / "report").exists()


def test_a_csv_trace_given_as_the_timeline_is_named_by_its_schema(tmp_path):
    """`report --timeline trace.csv` said `trace.csv:3: expected a batch row with rates and
    events`: the CSV reader looked at the rows before the header's schema (as JSONL did not)."""
    from autocop_cli.record import record
    from autocop_cli.report.model import read_timeline

    trace = tmp_path / "trace.csv"
    record("warehouse", trace, episodes=2, seed=0)
    expected = "trace.csv:1: field 'schema': expected 'autocop/timeline@1', got 'autocop/trace@1'"
    with pytest.raises(AutocopError, match=expected):
        read_timeline(trace)


def test_a_sweep_given_as_the_evaluation_says_where_it_goes(tmp_path):
    """`report sweep.json` (what `evaluate --decision-costs ... --json` wrote) said only that
    it expected an evaluation; it now says a sweep is drawn from --sweep."""
    sweep = tmp_path / "sweep.json"
    sweep.write_text(json.dumps({"schema": "autocop/sweep@1", "sim": {"sim": "driving"}}))
    result = subprocess.run([sys.executable, "-m", "autocop_cli", "report", str(sweep)],
                            capture_output=True, text=True)
    assert result.returncode == 1
    assert result.stderr == (
        f"error: {sweep}:1: field 'schema': expected 'autocop/evaluation@1' (a sweep is drawn from "
        "--sweep FILE, beside an evaluation), got 'autocop/sweep@1'\n"
    )
    assert not (tmp_path / "report").exists()


def test_grid_worlds_draw_each_option_as_the_path_it_is_meant_to_take():
    warehouse = grid_world("warehouse", {"size": 5, "walls": [[1, 1]], "desk": [4, 1], "packages": [[2, 3]]})
    # east into the wall stays put, then south twice; pickup does not move
    assert warehouse.path((1, 0, True), ("east", "south", "south", "pickup")) == [(1, 0), (1, 0), (2, 0), (3, 0), (3, 0)]
    assert warehouse.marks == {(2, 3): "P", (4, 1): "D"}
    lake = grid_world("gymnasium:FrozenLake-v1", {"map_name": "4x4"})
    assert (lake.rows, lake.columns, lake.marks[(1, 1)], lake.marks[(3, 3)]) == (4, 4, "H", "G")
    assert lake.path((14,), ("a2", "a2", "a3")) == [(3, 2), (3, 3), (3, 3), (2, 3)]  # the grid's edge holds
    cliff = grid_world("gymnasium:CliffWalking-v1", {})
    assert cliff.path((36,), ("a0", "a1")) == [(3, 0), (2, 0), (2, 1)]
    assert grid_world("driving", {}) is None and grid_world("gymnasium:Taxi-v4", {}) is None
    many = tuple(AdaptationView(f"Context_{i}", (i,), ("a$1", "a_2$")) for i in range(500))  # Taxi-like, TeX-like
    figure = draw_adaptations(Adaptations("gymnasium:Taxi-v4", {}, many))
    assert "the first 60 of each" in figure.caption and len(figure.data["adaptations"]) == 500
    figure = draw_adaptations(Adaptations("gymnasium:FrozenLake-v1", {}, (AdaptationView("Context_14", (14,), ("a2", "a2")),)))
    assert figure.title == "The adaptations on the grid" and figure.png.startswith(b"\x89PNG")
    assert figure.data["adaptations"] == [{"context": "Context_14", "state": [14], "actions": ["a2", "a2"]}]


# ---- the page in a browser ----------------------------------------------------------------------


def chromium() -> str:
    found = shutil.which("chromium") or shutil.which("chromium-browser")
    if found is None:
        if os.environ.get("CI"):
            pytest.fail("CI needs Debian's chromium (.ci/run installs it)")
        pytest.skip("chromium is not installed (apt-get install chromium)")
    return found


class DevTools:
    """Chromium's DevTools protocol over a pipe (--remote-debugging-pipe: commands on the
    browser's fd 3, replies and events on its fd 4, each message JSON ended by a NUL byte)."""

    def __init__(self, binary: str, profile: Path) -> None:
        to_browser_r, self.to_browser = os.pipe()
        self.from_browser, from_browser_w = os.pipe()

        def wire() -> None:
            os.dup2(to_browser_r, 3)
            os.dup2(from_browser_w, 4)

        self.process = subprocess.Popen(
            [binary, *CHROMIUM_FLAGS, f"--user-data-dir={profile}", "--remote-debugging-pipe", "about:blank"],
            pass_fds=(3, 4, to_browser_r, from_browser_w), preexec_fn=wire,  # 3, 4: kept after wire()
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
        )
        os.close(to_browser_r)
        os.close(from_browser_w)
        self.buffer = b""
        self.events: list[dict] = []
        self.next_id = 0

    def send(self, method: str, params: dict | None = None, session: str | None = None, timeout: float = 30) -> dict:
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session is not None:
            message["sessionId"] = session
        os.write(self.to_browser, json.dumps(message).encode() + b"\0")
        while True:
            reply = self.receive(timeout)
            if reply.get("id") == self.next_id:
                assert "error" not in reply, reply
                return reply["result"]
            self.events.append(reply)

    def receive(self, timeout: float) -> dict:
        deadline = time.monotonic() + timeout
        while b"\0" not in self.buffer:
            import select

            ready, _, _ = select.select([self.from_browser], [], [], max(0.0, deadline - time.monotonic()))
            if not ready:
                raise TimeoutError("chromium did not answer")
            chunk = os.read(self.from_browser, 1 << 16)
            if not chunk:
                raise EOFError("chromium closed the pipe")
            self.buffer += chunk
        message, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(message)

    def wait_for(self, method: str, timeout: float = 30) -> dict:
        for event in self.events:
            if event.get("method") == method:
                return event
        while True:
            event = self.receive(timeout)
            self.events.append(event)
            if event.get("method") == method:
                return event

    def close(self) -> None:
        try:
            self.send("Browser.close", timeout=10)
        except (TimeoutError, EOFError, OSError):
            pass
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
        os.close(self.to_browser)
        os.close(self.from_browser)


def open_page(page: Path, profile: Path) -> tuple[list[dict], list[str]]:
    """The images of ``page`` as the browser sees them, and every error it reported."""
    browser = DevTools(chromium(), profile)
    try:
        target = browser.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = browser.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        for domain in ("Page", "Runtime", "Log"):
            browser.send(f"{domain}.enable", session=session)
        browser.send("Page.navigate", {"url": page.resolve().as_uri()}, session=session)
        browser.wait_for("Page.loadEventFired")
        images = browser.send("Runtime.evaluate", {
            "expression": "Array.from(document.images).map(i => ({figure: i.dataset.figure, "
                          "complete: i.complete, width: i.naturalWidth, height: i.naturalHeight}))",
            "returnByValue": True,
        }, session=session)["result"]["value"]
        errors = []
        for event in browser.events:
            method, params = event.get("method"), event.get("params", {})
            if method == "Runtime.exceptionThrown":
                errors.append(str(params.get("exceptionDetails")))
            elif method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "warning", "assert"):
                errors.append(str(params.get("args")))
            elif method == "Log.entryAdded" and params.get("entry", {}).get("level") in ("error", "warning"):
                errors.append(params["entry"].get("text", ""))
        return images, errors
    finally:
        browser.close()


def test_the_page_opens_in_chromium_with_every_image_and_no_error(results, tmp_path):
    workdir, full = results
    for page, figures in ((full.page, full.figures), (workdir / "warehouse" / "report" / "report.html", None)):
        images, errors = open_page(page, tmp_path / f"profile-{page.parent.parent.name}")
        assert errors == []
        assert images and all(i["complete"] and i["width"] > 100 and i["height"] > 100 for i in images), images
        if figures is not None:
            assert tuple(i["figure"] for i in images) == figures


def test_a_page_that_reached_for_the_network_would_be_caught(results, tmp_path):
    """The check above can fail: a page whose image is not inline reports an error."""
    _, full = results
    broken = tmp_path / "broken.html"
    broken.write_text(full.page.read_text().replace('src="data:image/svg+xml;base64,', 'src="https://example.invalid/x.svg#', 1))
    images, errors = open_page(broken, tmp_path / "profile")
    assert errors and not all(i["complete"] and i["width"] > 0 for i in images)
