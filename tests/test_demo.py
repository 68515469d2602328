"""The main job end to end: `autocop demo` in a temporary folder."""

from __future__ import annotations

import json
import os
import shutil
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
        ("adaptations.png", "adaptations.svg", "learning-curve.png", "learning-curve.svg", "manifest.json", "metrics.png",
         "metrics.svg", "report.html", "report.json"))]
    for name in ("trace.jsonl", "options.yaml", "adaptations.yaml", "qtable.json", "learning-curve.json",
                 "evaluation.json", "py/__init__.py", *report):
        assert (first / name).read_bytes() == (second / name).read_bytes(), name


def test_no_output_depends_on_the_string_hash_seed(tmp_path):
    """Python iterates a set (and orders a dict built from one) of strings by their hashes, which
    PYTHONHASHSEED decides, at random for each process: an output built that way would differ
    from run to run with the same inputs and seed. The quick demo (every stage, both simulators,
    Python and JavaScript) and the online loop, under two hash seeds, write the same bytes."""
    script = (
        "import sys\n"
        "from autocop_cli.demo import demo\n"
        "demo(('driving', 'warehouse'), 'demo', quick=True)\n"
        "from autocop_cli.__main__ import main\n"
        "sys.argv = ['autocop', 'online', '--sim', 'warehouse', '--ticks', '4000', '--seed', '1', '-o', 'online', '-q']\n"
        "main()\n"
    )
    runs = {}
    for hash_seed in ("1", "2"):
        folder = tmp_path / hash_seed
        folder.mkdir()
        env = {**os.environ, "PYTHONHASHSEED": hash_seed}
        done = subprocess.run([sys.executable, "-c", script], cwd=folder, env=env, capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
        runs[hash_seed] = {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}
    assert len(runs["1"]) > 60 and any(name.startswith("online/") for name in runs["1"])
    assert runs["1"].keys() == runs["2"].keys()
    assert [name for name in runs["1"] if runs["1"][name] != runs["2"][name]] == []


def test_demo_runs_again_over_its_own_output(quick_demo, tmp_path):
    result, _ = quick_demo
    first = result.sims[1].folder
    shutil.copytree(first, tmp_path / "warehouse")
    names = ("trace.jsonl", "options.yaml", "adaptations.yaml", "evaluation.json",
             "report/report.html")
    before = {name: (tmp_path / "warehouse" / name).stat().st_ino for name in names}
    again = demo(("warehouse",), tmp_path, quick=True)
    for name in names:  # written again (a new file renamed into place), the same bytes
        assert (again.sims[0].folder / name).stat().st_ino != before[name], name
        assert (again.sims[0].folder / name).read_bytes() == (first / name).read_bytes(), name


@pytest.mark.parametrize("name, text, said", [
    ("driving/trace.jsonl", '{"schema":"autocop/trace@1","sim":"driving"}\n{"t":0}\n',
     "not written by autocop record (its provenance does not say so), and demo would replace it: "
     "move it away, or give -o/--out another folder"),
    ("driving/options.yaml", "my notes\n", "not written by autocop mine"),
    ("warehouse/evaluation.json", '{"provenance": {"command": "mine"}}',
     "not written by autocop evaluate"),
    ("warehouse/py/notes.py", "# mine\n", "exists and was not generated by autocop"),
    ("warehouse/report/notes.txt", "mine\n",
     "a folder that is not an autocop report, not replaced"),
])
def test_demo_does_not_replace_a_file_it_did_not_write(tmp_path, name, text, said):
    """A file of one's own where demo would write is refused, before any stage writes."""
    mine = tmp_path / "out" / name
    mine.parent.mkdir(parents=True)
    mine.write_text(text)
    result = subprocess.run([sys.executable, "-m", "autocop_cli", "demo", "-o", "out"],
                            capture_output=True, text=True, cwd=tmp_path)
    assert result.returncode == 1 and "Traceback" not in result.stderr, result.stderr
    path = "out/" + name.rsplit("/", 1)[0] if name.count("/") == 2 else "out/" + name
    assert result.stderr.startswith(f"error: {path}: ") and said in result.stderr, result.stderr
    assert [p for p in (tmp_path / "out").rglob("*") if p.is_file()] == [mine]  # nothing written
    assert mine.read_text() == text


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
