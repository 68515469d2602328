"""The terminal: progress bars on a TTY only, --quiet everywhere, shell completion, progress hooks."""

from __future__ import annotations

import fcntl
import json
import os
import pty
import re
import select
import struct
import subprocess
import sys
import termios
from pathlib import Path

import pytest

from autocop_cli import sims
from autocop_cli.cli import app
from autocop_cli.learning import LearnParams, learn
from autocop_cli.mining import mine_trace
from autocop_cli.runtime.evaluate import evaluate

ROOT = Path(__file__).resolve().parent.parent
TRACES = ROOT / "traces"
CLI = [sys.executable, "-m", "autocop_cli"]
# About two seconds of evaluation (120 runs of 8000 decisions), writing nothing: long enough for
# a bar (it appears after one second).
LONG = ["evaluate", "--sim", "driving", "--adaptations", str(ROOT / "generated" / "driving"), "--seeds", "60",
        "--steps", "8000"]


def run_on_a_terminal(args: list[str], cwd: Path) -> tuple[int, str]:
    """Run the CLI with stdout and stderr on a pseudo-terminal (100 columns); all it showed."""
    main, child = pty.openpty()
    fcntl.ioctl(child, termios.TIOCSWINSZ, struct.pack("HHHH", 30, 100, 0, 0))
    environment = {k: v for k, v in os.environ.items() if k not in ("COLUMNS", "LINES", "NO_COLOR", "TERM")}
    process = subprocess.Popen(CLI + args, stdin=subprocess.DEVNULL, stdout=child, stderr=child, cwd=cwd,
                               env=environment | {"TERM": "xterm-256color"})
    os.close(child)
    shown = b""
    while True:
        ready, _, _ = select.select([main], [], [], 60)
        if not ready:
            process.kill()
            raise TimeoutError(f"{args} showed nothing for a minute")
        try:
            chunk = os.read(main, 1 << 16)
        except OSError:  # EIO: the child side is closed
            break
        if not chunk:
            break
        shown += chunk
    os.close(main)
    return process.wait(timeout=60), shown.decode("utf-8", "replace")


def test_a_long_command_shows_a_bar_with_rate_and_time_left_on_a_terminal(tmp_path):
    code, shown = run_on_a_terminal(LONG, tmp_path)
    assert code == 0, shown
    plain = re.sub(r"\x1b\[[0-9;?]*[A-Za-z]", "", shown)
    assert "evaluating" in plain and re.search(r"[\d.]+ seeds/s", plain)  # the rate
    assert re.search(r"eta\s+\d+:\d\d:\d\d", plain)  # the time left, once the rate is known
    assert "60/60" in plain  # the bar ends full
    assert "driving: 60 seeds (1..60), 8000 decisions per run" in shown  # and the results follow


def test_piped_the_same_command_prints_its_results_only(tmp_path):
    result = subprocess.run(CLI + LONG, capture_output=True, text=True, cwd=tmp_path)
    assert result.returncode == 0
    assert result.stderr == ""
    assert result.stdout.startswith("driving: 60 seeds (1..60), 8000 decisions per run")
    assert "\x1b" not in result.stdout


def test_quiet_shows_nothing_even_on_a_terminal(tmp_path):
    code, shown = run_on_a_terminal([*LONG, "--quiet", "--json", "evaluation.json"], tmp_path)
    assert code == 0 and shown == ""
    assert (tmp_path / "evaluation.json").is_file()


def test_every_command_has_quiet():
    import typer.main

    group = typer.main.get_command(app)
    for name, command in group.commands.items():
        options = {opt for param in command.params for opt in getattr(param, "opts", [])}
        assert {"-q", "--quiet"} <= options, name


def test_shell_completion_completes_the_commands(tmp_path):
    script = Path(sys.executable).with_name("autocop")
    environment = os.environ | {"_AUTOCOP_COMPLETE": "complete_bash", "COMP_WORDS": "autocop re", "COMP_CWORD": "1"}
    result = subprocess.run([str(script)], capture_output=True, text=True, env=environment, cwd=tmp_path)
    assert result.returncode == 0
    assert set(result.stdout.split()) == {"record", "report"}


def test_the_long_loops_report_their_progress_up_to_the_whole():
    mined: list[int] = []
    options = mine_trace(TRACES / "driving.jsonl", on_rows=mined.append, batch_size=1000)
    assert mined == sorted(mined) and mined[-1] == sum(1 for _ in open(TRACES / "driving.jsonl")) - 1

    learned: list[tuple[int, int]] = []
    learn(options, sims.make("driving"), LearnParams(decisions=3000), progress=lambda d, t: learned.append((d, t)))
    assert learned and all(t == 3000 for _, t in learned) and [d for d, _ in learned] == sorted(d for d, _ in learned)

    episodes: list[tuple[int, int]] = []
    checked: list[tuple[int, int]] = []
    warehouse = mine_trace(TRACES / "warehouse.jsonl")
    result = learn(warehouse, sims.make("warehouse"), LearnParams(episodes=40), progress=lambda d, t: episodes.append((d, t)),
                   gate_progress=lambda d, t: checked.append((d, t)))
    assert episodes == [(e, 40) for e in range(1, 41)]  # one report per episode
    selected = len(result.checks)  # the gate's rollouts can take longer than learning: they report too
    assert selected and checked == [(n, selected) for n in range(selected + 1)]


def test_the_stages_of_a_command_show_one_bar_after_another(monkeypatch, capsys):
    """learn's bar stood full while the gate's rollouts went on, for longer than learning on a
    slow simulator: each stage now has its bar, the one before ending full when the next starts."""
    from autocop_cli import terminal

    monkeypatch.setattr(terminal, "SHOW_AFTER_SECONDS", 0.0)
    shown = terminal.Terminal()
    shown.interactive = True  # (what a terminal on stderr gives; Rich prints each bar's last state here)
    with shown.stages(("learning", 40, "episodes"), ("checking adaptations", None, "adaptations")) as (learned, checked):
        for episode in range(1, 30):  # a budget the work ends before: the bar still ends full
            learned(episode)
        for n in range(4):
            checked(n, 3)
    words = capsys.readouterr().err.split()  # (Rich wraps a bar at the console's width)
    assert words[0] == "learning" and words.index("40/40") < words.index("checking") < words.index("3/3")
    assert words[words.index("checking") + 1] == "adaptations" and "29/40" not in words


def test_evaluation_reports_each_seed(tmp_path):
    seen: list[tuple[int, int]] = []
    evaluate("driving", ROOT / "generated" / "driving", seeds=3, decisions=200, progress=lambda d, t: seen.append((d, t)))
    assert seen == [(1, 3), (2, 3), (3, 3)]


@pytest.mark.parametrize("quiet", [False, True])
def test_quiet_leaves_warnings_on_stderr(tmp_path, quiet):
    trace = tmp_path / "gappy.jsonl"
    lines = (TRACES / "driving.jsonl").read_text().splitlines()[:200]
    row = json.loads(lines[50])
    lines[50] = json.dumps(row | {"state": [999, 0, 0]})  # not where the previous row led: a gap
    trace.write_text("\n".join(lines) + "\n")
    result = subprocess.run(CLI + ["mine", str(trace), "-o", str(tmp_path / "o.yaml")] + (["--quiet"] if quiet else []),
                            capture_output=True, text=True)
    assert result.returncode == 0
    assert result.stderr.startswith("warning: ")
    assert (result.stdout == "") == quiet


def test_tables_show_cells_as_they_are_not_as_rich_markup():
    """learn's table writes a state of strings as [cafe]: Rich took it for a style tag and showed
    an empty cell (and [bold] would have styled the rest); an action ':smile:' is no emoji."""
    from autocop_cli.tables import text_table

    table = text_table(["state", "actions"], [["[cafe]", "go, go"], ["[bold]", ":smile:"], ["[20, false]", "wait"]])
    assert table.splitlines() == [
        "state        actions",
        "[cafe]       go, go",
        "[bold]       :smile:",
        "[20, false]  wait",
    ]
