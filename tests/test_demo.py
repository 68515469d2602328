"""The main job end to end: `autocop demo` in a temporary folder."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from autocop_cli.demo import demo, report
from autocop_cli.errors import AutocopError
from autocop_cli.runtime import AdaptationRuntime, make_agent
from autocop_cli.sims import make

EXPECTED = ("trace.jsonl", "atomic-qtable.json", "options.yaml", "adaptations.yaml", "qtable.json",
            "learning-curve.json", "py", "js", "evaluation.json", "report")


@pytest.fixture(scope="module")
def quick_demo(tmp_path_factory):
    workdir = tmp_path_factory.mktemp("demo")
    lines: list[str] = []
    return demo(("driving", "warehouse"), workdir, quick=True, progress=lines.append), lines


def test_quick_demo_runs_every_stage_and_writes_every_file(quick_demo):
    result, lines = quick_demo
    assert [line.split()[1] for line in lines] == ["1/6", "2/6", "3/6", "4/6", "5/6", "6/6"] * 2
    for sim in result.sims:
        assert sorted(p.name for p in sim.folder.iterdir()) == sorted(EXPECTED)
        assert sim.adaptations > 0
        assert (sim.folder / "py" / "__init__.py").is_file() and (sim.folder / "js" / "index.js").is_file()
        document = json.loads((sim.folder / "evaluation.json").read_text())
        assert document["schema"] == "autocop/evaluation@1" and len(document["seeds"]) == 2
        assert set(document["arms"]) == {"atomic", "autocop"}
        # What was generated is what the runtime loads.
        runtime = AdaptationRuntime(sim.folder / "py", make_agent(make(sim.sim)))
        assert len(runtime) == sim.adaptations
        runtime.close()
    text = report(result)
    assert text.count("paper Auto-COP") == 2
    assert all(str(path) in text for path in result.files)


def test_demo_outputs_are_reproducible(quick_demo, tmp_path):
    result, _ = quick_demo
    again = demo(("warehouse",), tmp_path, quick=True)
    first, second = result.sims[1].folder, again.sims[0].folder
    report = sorted("report/" + p.name for p in (first / "report").iterdir())
    assert report == ["report/" + name for name in sorted(
        ("adaptations.png", "adaptations.svg", "learning-curve.png", "learning-curve.svg", "metrics.png",
         "metrics.svg", "report.html", "report.json"))]
    for name in ("trace.jsonl", "options.yaml", "adaptations.yaml", "qtable.json", "learning-curve.json",
                 "evaluation.json", "py/__init__.py", *report):
        assert (first / name).read_bytes() == (second / name).read_bytes(), name


def test_unknown_simulator_is_refused(tmp_path):
    with pytest.raises(AutocopError, match="expected driving, warehouse or all"):
        demo(("taxi",), tmp_path)
    result = subprocess.run([sys.executable, "-m", "autocop_cli", "demo", "--sim", "taxi"],
                            capture_output=True, text=True, cwd=tmp_path)
    assert result.returncode == 1 and result.stderr.startswith("error: --sim taxi")
    assert list(tmp_path.iterdir()) == []


def test_demo_command_meets_the_targets_in_its_own_folder(tmp_path):
    """The README's first command, as a new user runs it (full budgets, default work folder)."""
    result = subprocess.run([sys.executable, "-m", "autocop_cli", "demo"], capture_output=True,
                            text=True, cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert [p.name for p in tmp_path.iterdir()] == ["autocop-demo"]
    assert "NOT MET" not in result.stdout, result.stdout
    assert result.stdout.count("target met") == 10
    assert "next: autocop run --sim driving --adaptations autocop-demo/driving" in result.stdout
    for sim in ("driving", "warehouse"):  # it ends by saying where its reports are
        assert f"report of {sim}: autocop-demo/{sim}/report/report.html" in result.stdout
        assert (tmp_path / "autocop-demo" / sim / "report" / "report.html").is_file()
    for sim in ("driving", "warehouse"):
        document = json.loads((tmp_path / "autocop-demo" / sim / "evaluation.json").read_text())
        assert document["seeds"] == list(range(1, 11))
