"""Many traces as one input (a fleet), mined serially or on Dask with the same bytes."""

from __future__ import annotations

import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from hypothesis import given, settings, strategies as st

from autocop_cli.errors import AutocopError
from autocop_cli.mining import MineParams, expand_traces, merge_spans, mine_file, mine_traces, MineTask, OptionCounts
from autocop_cli.parallel import LOCAL_WORKER_SETTINGS, engine
from autocop_cli.record import record
from autocop_cli.traces.schema import TraceHeader, TraceRow
from autocop_cli.traces.writer import TraceWriter

ROOT = Path(__file__).resolve().parent.parent
HEADER = {"schema": "autocop/trace@1", "sim": None, "params": {}, "actions": ["a", "b"],
          "goal_states": [[9]], "provenance": {}}


def write_trace(path: Path, rows: list[tuple]) -> Path:
    """A JSONL trace of (t, episode, state, action, reward, next_state) rows, goal state (9,)."""
    lines = [json.dumps(HEADER)]
    for t, episode, state, action, reward, next_state in rows:
        lines.append(json.dumps({"t": t, "episode": episode, "state": [state], "action": action,
                                 "reward": reward, "next_state": [next_state], "done": False}))
    path.write_text("\n".join(lines) + "\n")
    return path


def options(option_set) -> dict:
    return {(s.state, o.actions): (o.count, o.mean_return) for s in option_set.states for o in s.options}


def test_no_option_crosses_from_one_file_into_the_next(tmp_path):
    # the first file stops mid-way (1 -> 2, no goal yet); the second starts where it stopped
    first = write_trace(tmp_path / "a.jsonl", [(0, 0, 1, "a", 1.0, 2)])
    second = write_trace(tmp_path / "b.jsonl", [(0, 0, 2, "b", 2.0, 3), (1, 0, 3, "a", 3.0, 9)])
    mined = options(mine_traces([first, second]))
    assert ((1,), ("a", "b", "a")) not in mined
    assert mined == {((2,), ("b", "a")): (1, 2.0 + 0.6 * 3.0)}


def test_files_mined_together_count_as_one_trace_whose_files_are_separate_episodes(tmp_path):
    paths = []
    for seed in range(3):
        paths.append(tmp_path / f"w{seed}.jsonl")
        record("warehouse", paths[-1], episodes=30, seed=seed)
    together = options(mine_traces(paths))
    # the same rows in one file, each file's episodes numbered after the previous file's
    merged_rows, offset, t = [], 0, 0
    for path in paths:
        lines = path.read_text().splitlines()
        for line in lines[1:]:
            row = json.loads(line)
            row["episode"] += offset
            row["t"] = t
            t += 1
            merged_rows.append(json.dumps(row))
        offset = json.loads(merged_rows[-1])["episode"] + 1
    one = tmp_path / "one.jsonl"
    one.write_text("\n".join([paths[0].read_text().splitlines()[0], *merged_rows]) + "\n")
    alone = options(mine_traces([one]))
    assert together.keys() == alone.keys()
    for key, (count, mean) in together.items():
        assert count == alone[key][0]
        assert mean == pytest.approx(alone[key][1], abs=1e-12)


def test_counts_merge_as_a_monoid_in_the_order_of_the_files(tmp_path):
    paths = []
    for seed in range(3):
        paths.append(tmp_path / f"w{seed}.jsonl")
        record("warehouse", paths[-1], episodes=20, seed=seed)
    parts = [mine_file(MineTask(str(p), MineParams(), None, (), 500, None)).counts for p in paths]
    left = OptionCounts({})
    for part in parts:
        left.merge(part)
    right = OptionCounts({})
    right.merge(parts[0])
    tail = OptionCounts({})
    for part in parts[1:]:
        tail.merge(part)
    right.merge(tail)
    assert {s: {q: e[0] for q, e in d.items()} for s, d in left.stats.items()} == {
        s: {q: e[0] for q, e in d.items()} for s, d in right.stats.items()
    }
    assert left.rows == right.rows == sum(p.rows for p in parts)
    assert parts[0].stats != left.stats  # merging left the parts as they were
    assert mine_traces(paths).option_count == sum(len(d) for d in left.stats.values())


def test_folders_and_patterns_expand_to_their_trace_files_sorted_each_once(tmp_path, monkeypatch):
    fleet = tmp_path / "fleet"
    fleet.mkdir()
    for name in ("r2.jsonl", "r1.jsonl", "r3.csv", "notes.txt", ".r0.jsonl.tmp"):
        (fleet / name).write_text("")
    assert [p.name for p in expand_traces([fleet])] == ["r1.jsonl", "r2.jsonl", "r3.csv"]
    assert [p.name for p in expand_traces([str(fleet / "r*.jsonl"), fleet / "r1.jsonl"])] == ["r1.jsonl", "r2.jsonl"]
    assert [p.name for p in expand_traces([fleet], mapped=True)] == ["notes.txt", "r1.jsonl", "r2.jsonl", "r3.csv"]
    with pytest.raises(AutocopError, match="no trace file matches"):
        expand_traces([str(fleet / "*.parquet")])
    (tmp_path / "empty").mkdir()
    with pytest.raises(AutocopError, match="no trace file in it"):
        expand_traces([tmp_path / "empty"])
    # `-` is standard input, once, in its place among the files; a file named - is ./-
    assert expand_traces([fleet / "r2.jsonl", "-"]) == [fleet / "r2.jsonl", Path("-")]
    with pytest.raises(AutocopError, match=r"^-: standard input is given twice; it holds one"):
        expand_traces(["-", fleet / "r1.jsonl", "-"])
    (fleet / "-").write_text("")
    monkeypatch.chdir(fleet)
    assert expand_traces(["./-", "-"], mapped=True) == [fleet / "-", Path("-")]


def test_a_missing_folder_is_named_as_missing_not_as_a_trace_format(tmp_path):
    """`mine fleet/` with no folder fleet said `fleet: unknown trace format '': expected a
    .jsonl or .csv file name`; a missing trace file keeps the reader's `no such file`."""
    for missing in (f"{tmp_path}/fleet/", f"{tmp_path}/fleet", f"{tmp_path}/run1"):
        with pytest.raises(AutocopError, match=f"^{missing}: no such file or folder$"):
            expand_traces([missing])
    assert expand_traces([tmp_path / "r1.jsonl"]) == [tmp_path / "r1.jsonl"]  # the reader says it
    assert expand_traces([tmp_path / "cars.log"], mapped=True) == [tmp_path / "cars.log"]


def test_a_log_named_without_its_mapping_says_to_give_one(tmp_path):
    """`mine cars.log` (the --mapping forgotten) named the format only."""
    (tmp_path / "cars.log").write_text("speed,lane\n")
    expected = (r"cars.log: unknown trace format '.log': expected a .jsonl or .csv file name "
                r"\(another log is mined through a mapping: --mapping MAP.yaml\)$")
    with pytest.raises(AutocopError, match=expected):
        expand_traces([tmp_path / "cars.log"])
    assert expand_traces([tmp_path / "cars.log"], mapped=True) == [tmp_path / "cars.log"]


def test_traces_of_different_goals_are_not_mined_together(tmp_path):
    driving = tmp_path / "d.jsonl"
    record("driving", driving, steps=200, seed=0)
    fast = tmp_path / "fast.jsonl"
    config = tmp_path / "limit.yaml"
    config.write_text("speed_limit: 80\n")
    record("driving", fast, steps=200, seed=0, config=config)
    with pytest.raises(AutocopError, match="fast.jsonl: its goal .* is not that of .*d.jsonl"):
        mine_traces([driving, fast])


def autocop(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "autocop_cli", *args], cwd=cwd, capture_output=True, text=True)


@pytest.fixture(scope="module")
def fleet(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("fleet")
    for seed in range(4):
        record("warehouse", folder / "traces" / f"robot{seed}.jsonl", episodes=150, seed=seed)
    return folder


def test_mine_on_a_local_dask_cluster_writes_the_serial_bytes(fleet):
    serial = autocop("mine", "traces/*.jsonl", "-o", "serial.yaml", cwd=fleet)
    assert serial.returncode == 0, serial.stderr
    assert "4 " not in serial.stderr  # no progress line when stderr is not a terminal
    spread = autocop("mine", "traces", "--workers", "2", "-o", "dask.yaml", cwd=fleet)
    assert spread.returncode == 0, spread.stderr
    assert "running on Dask local cluster (2 worker processes)" in spread.stderr
    assert (fleet / "dask.yaml").read_bytes() == (fleet / "serial.yaml").read_bytes()
    assert spread.stdout.replace("dask.yaml", "serial.yaml") == serial.stdout
    quiet = autocop("mine", "traces", "--workers", "2", "-o", "quiet.yaml", "--quiet", cwd=fleet)
    assert (quiet.returncode, quiet.stdout, quiet.stderr) == (0, "", "")  # (it said where it ran, and Dask's own lines)


def test_a_worker_killed_mid_run_has_its_tasks_rerun_and_the_result_is_unchanged(fleet):
    paths = sorted((fleet / "traces").glob("*.jsonl")) * 3  # enough tasks to outlive a worker
    expected = options(mine_traces(paths))
    with engine(workers=2) as runner:
        pids = list(runner.client.run(os.getpid).values())
        killed = []

        def kill_one(finished: int, total: int) -> None:
            if not killed:
                os.kill(pids[0], signal.SIGKILL)
                killed.append(pids[0])

        assert options(mine_traces(paths, engine=runner, on_done=kill_one)) == expected
    assert killed


def test_a_real_cluster_started_with_dask_scheduler_and_dask_worker(fleet, tmp_path):
    dask = shutil.which("dask", path=str(Path(sys.executable).parent)) or shutil.which("dask")
    assert dask is not None, "the dask command comes with the test extras (dask[distributed])"
    address_file = tmp_path / "scheduler.json"
    processes = [subprocess.Popen(
        [dask, "scheduler", "--host", "127.0.0.1", "--port", "0", "--dashboard-address", ":0",
         "--scheduler-file", str(address_file)],
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
    )]
    try:
        deadline = time.monotonic() + 60
        while not address_file.exists() and time.monotonic() < deadline:
            time.sleep(0.1)
        address = json.loads(address_file.read_text())["address"]
        elsewhere = tmp_path / "elsewhere"  # the workers' working folder is not the command's
        elsewhere.mkdir()
        for _ in range(2):
            processes.append(subprocess.Popen(
                [dask, "worker", "--scheduler-file", str(address_file), "--nthreads", "1", "--no-dashboard"],
                cwd=elsewhere, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
            ))
        from dask.distributed import Client

        with Client(address, timeout="30s") as client:
            client.wait_for_workers(2, timeout=60)
        # paths relative to the command's folder: the workers are given them absolute
        done = autocop("mine", "traces", "--scheduler", address, "-o", str(tmp_path / "cluster.yaml"), cwd=fleet)
        assert done.returncode == 0, done.stderr
        assert f"Dask cluster at {address} (2 workers)" in done.stderr
        serial = autocop("mine", "traces", "-o", str(tmp_path / "serial.yaml"), cwd=fleet)
        assert (tmp_path / "cluster.yaml").read_bytes() == (tmp_path / "serial.yaml").read_bytes()
        assert serial.returncode == 0
        # a sweep of a hyperparameter: each learning a task, each (value, seed) a task after it
        sweeps = {}
        for name, flags in {"serial": [], "cluster": ["--scheduler", address]}.items():
            done = autocop("evaluate", "--sim", "warehouse", "--adaptations", "generated/warehouse",
                           "--sweep", "gamma=0.9,0.99", "--start-from", "traces/warehouse.qtable.json",
                           "--seeds", "2", "--episodes", "30", "--json", str(tmp_path / f"{name}-sweep.json"), *flags,
                           cwd=ROOT)
            assert done.returncode == 0, done.stderr
            sweeps[name] = (tmp_path / f"{name}-sweep.json").read_bytes()
        assert sweeps["cluster"] == sweeps["serial"]
        assert json.loads(sweeps["serial"])["values"] == [0.9, 0.99]
    finally:
        for process in reversed(processes):
            process.terminate()
        for process in processes:
            process.wait(timeout=30)


def test_a_bad_file_mined_by_a_worker_is_one_error_line_with_no_log_of_the_worker(tmp_path):
    """... naming the file as the command was given it (a worker opens it by its absolute path,
    which the line named)."""
    (tmp_path / "bad.jsonl").write_text(json.dumps(HEADER) + "\nnot json\n")
    done = autocop("mine", "bad.jsonl", "--workers", "1", "-o", "options.yaml", cwd=tmp_path)
    assert done.returncode == 1
    assert done.stderr.splitlines() == [
        "running on Dask local cluster (1 worker process)",
        "error: bad.jsonl:2: expected a JSON object (one trace row per line, JSON numbers only), got 'invalid character at: json'",
    ]
    assert not (tmp_path / "options.yaml").exists()


def test_a_graph_of_two_stages_runs_each_follow_up_after_its_item_serially_and_on_dask():
    from autocop_cli.parallel import Engine

    calls = []

    def first(item: int) -> int:
        calls.append(("first", item))
        return item * 10

    def then(result: int, follow: int) -> int:
        calls.append(("then", result, follow))
        return result + follow

    expected = [(10, [11, 12]), (20, [21])]
    assert Engine().map_then(first, [1, 2], then, [[1, 2], [1]]) == expected
    # serially: each item, then its follow-ups, in order (as a sweep learns a value, then its seeds)
    assert calls == [("first", 1), ("then", 10, 1), ("then", 10, 2), ("first", 2), ("then", 20, 1)]
    seen = []
    with engine(workers=2) as runner:
        assert runner.map_then(lambda item: item * 10, [1, 2], lambda result, follow: result + follow,
                               [[1, 2], [1]], lambda done, total: seen.append((done, total))) == expected
    assert seen == [(done, 5) for done in range(1, 6)]  # five tasks: two items, three follow-ups


def test_an_unreachable_scheduler_and_two_engines_at_once_are_one_error_line(fleet):
    done = autocop("mine", "traces", "--scheduler", "tcp://127.0.0.1:9", cwd=fleet)
    assert done.returncode == 1
    assert done.stderr.startswith("error: --scheduler tcp://127.0.0.1:9: cannot reach a Dask scheduler")
    assert len(done.stderr.strip().splitlines()) == 1
    both = autocop("mine", "traces", "--scheduler", "tcp://127.0.0.1:9", "--workers", "2", cwd=fleet)
    assert both.returncode == 1 and "not both" in both.stderr


def test_evaluate_on_two_workers_gives_each_seed_the_serial_figures(tmp_path):
    serial = autocop("evaluate", "--sim", "warehouse", "--adaptations", str(ROOT / "generated" / "warehouse"),
                     "--seeds", "4", "--episodes", "50", "--json", "serial.json", cwd=tmp_path)
    assert serial.returncode == 0, serial.stderr
    spread = autocop("evaluate", "--sim", "warehouse", "--adaptations", str(ROOT / "generated" / "warehouse"),
                     "--seeds", "4", "--episodes", "50", "--workers", "2", "--json", "dask.json", cwd=tmp_path)
    assert spread.returncode == 0, spread.stderr
    one, two = (json.loads((tmp_path / name).read_text()) for name in ("serial.json", "dask.json"))
    assert one == two  # per-seed values, summaries, targets and provenance alike
    assert spread.stdout == serial.stdout.replace("serial.json", "dask.json")


def test_a_class_of_your_own_runs_on_workers_with_the_serial_bytes(tmp_path):
    """A worker is another process: it had not imported the class the command line named, and
    mine, evaluate and a sweep on --workers refused the user's files ("expected a registered
    simulator"). The workers now import it first."""
    shutil.copy(ROOT / "docs" / "examples" / "thermo.py", tmp_path / "thermo.py")
    sim = ("--sim", "thermo:Thermostat")
    for args in (("record", *sim, "--episodes", "300", "-o", "trace.jsonl", "--qtable-out", "atomic.json"),
                 ("mine", "trace.jsonl", *sim, "-o", "options.yaml"),
                 ("learn", "options.yaml", *sim, "--start-from", "atomic.json", "--episodes", "200"),
                 ("generate", "adaptations.yaml", "--lang", "py", *sim)):
        done = autocop(*args, "--quiet", cwd=tmp_path)
        assert done.returncode == 0, (args, done.stderr)
    for name, args in (("mined", ("mine", "trace.jsonl", *sim, "-o")),
                       ("evaluated", ("evaluate", "--adaptations", ".", *sim, "--seeds", "2", "--episodes", "30",
                                      "--json")),
                       ("swept", ("evaluate", "--adaptations", ".", *sim, "--seeds", "2", "--episodes", "20",
                                  "--sweep", "alpha=0.1,0.2", "--json"))):
        serial = autocop(*args, f"{name}.serial", "--quiet", cwd=tmp_path)
        spread = autocop(*args, f"{name}.dask", "--workers", "2", "--quiet", cwd=tmp_path)
        assert serial.returncode == 0 and spread.returncode == 0, (name, serial.stderr, spread.stderr)
        assert (tmp_path / f"{name}.serial").read_bytes() == (tmp_path / f"{name}.dask").read_bytes(), name


LONG = '''
class Long:
    """A walk on 0..4 whose episodes end after 150,000 ticks: long enough to be warned of."""

    actions = ["left", "right"]
    episodic = True

    def reset(self, seed=None, state=None):
        self.t, self.x = 0, 0 if state is None else state[0]
        return (self.x,), {}

    def step(self, action):
        self.t += 1
        self.x = max(0, min(4, self.x + (1 if action in (1, "right") else -1)))
        return (self.x,), -1.0, self.t == 150_000, False, {}
'''


def test_a_run_on_a_worker_says_as_it_runs_that_an_episode_may_never_end(tmp_path):
    """In the command's process a long episode is warned of as it runs; a worker could not call
    back, and an evaluation whose episodes never end hung there without a word. The workers'
    runs now tell the command (a Dask event), which warns as they do."""
    (tmp_path / "longw.py").write_text(LONG)
    sim = ("--sim", "longw:Long")
    for args in (("record", *sim, "--ticks", "20000", "-o", "t.jsonl"),
                 ("mine", "t.jsonl", *sim, "--goal-state", "4", "-o", "options.yaml"),
                 ("learn", "options.yaml", *sim, "--decisions", "5000", "--decision-cost", "1"),
                 ("generate", "adaptations.yaml", "--lang", "py", *sim)):
        done = autocop(*args, "--quiet", cwd=tmp_path)
        assert done.returncode == 0, (args, done.stderr)
    said = ("episode 1 has run over 100,000 ticks without ending: if this environment's episodes never end, stop "
            "(Ctrl-C) and run again with --max-ticks N to truncate each after N ticks, or give a budget of --decisions N")
    warnings = [f"warning: seed {seed}, {arm} arm: {said}" for seed in (1, 2) for arm in ("atomic", "Auto-COP")]
    evaluation = ("evaluate", *sim, "--adaptations", "py", "--episodes", "1", "--seeds", "2", "--quiet")
    for flags in (("--workers", "2", "--json", "e.json"),
                  ("--sweep", "alpha=0.1"),  # a sweep's evaluations, here and on workers
                  ("--sweep", "alpha=0.1", "--workers", "2")):
        done = autocop(*evaluation, *flags, cwd=tmp_path)
        assert done.returncode == 0, done.stderr
        labelled = [w.replace("warning: ", "warning: alpha=0.1, ") if "--sweep" in flags else w for w in warnings]
        # the warnings alone (--quiet: not where the tasks ran), as the workers say them
        assert sorted(done.stderr.splitlines()) == sorted(labelled), flags
    assert json.loads((tmp_path / "e.json").read_text())["notes"][0].startswith(
        "4 run(s) had an episode of over 100,000 ticks (the first: seed 1, atomic arm)")


def test_seeds_are_cut_into_contiguous_runs_one_per_worker():
    from autocop_cli.runtime.evaluate import _contiguous

    assert _contiguous(list(range(1, 11)), 3) == [[1, 2, 3, 4], [5, 6, 7], [8, 9, 10]]
    assert _contiguous([1, 2], 8) == [[1], [2]]
    assert _contiguous(list(range(5)), 1) == [list(range(5))]


def test_a_decision_cost_sweep_on_two_workers_writes_the_serial_table(tmp_path):
    def sweep(name: str, *flags: str) -> subprocess.CompletedProcess:
        return autocop(
            "evaluate", "--sim", "warehouse", "--adaptations", str(ROOT / "generated" / "warehouse"),
            "--decision-costs", "0,2", "--start-from", str(ROOT / "traces" / "warehouse.qtable.json"),
            "--seeds", "2", "--episodes", "40", "--json", name, *flags, cwd=tmp_path,
        )

    serial, spread = sweep("serial.json"), sweep("dask.json", "--workers", "2")
    assert serial.returncode == 0 and spread.returncode == 0, spread.stderr
    assert (tmp_path / "serial.json").read_bytes() == (tmp_path / "dask.json").read_bytes()
    assert spread.stdout.replace("dask.json", "serial.json") == serial.stdout


# ---- a large file in spans -----------------------------------------------------------------------

LAYOUTS = ("compact", "json.dumps", "reordered", "csv")


def random_rows(rng, rows: int) -> list[TraceRow]:
    """Rows that exercise what makes mining non-local: episodes (some ended by ``done``), gaps,
    goal rows (state 9) and the rows after them, goal events, rewards of every bit pattern."""
    out, t, episode, state = [], 0, 0, rng.randrange(6)
    for _ in range(rows):
        roll = rng.random()
        if roll < 0.05:
            episode, state = episode + rng.randrange(1, 3), rng.randrange(10)
        elif roll < 0.08:
            state = rng.randrange(10)  # a gap
        next_state = 9 if rng.random() < 0.12 else rng.randrange(6)
        reward = rng.choice([1.0, -2.5, rng.uniform(-10, 10), rng.uniform(-1e6, 1e6)])
        done, event = rng.random() < 0.04, "pickup" if rng.random() < 0.03 else None
        out.append(TraceRow(t, episode, (state,), rng.choice("abc"), reward, (next_state,), done, "atomic", event, 1))
        t += rng.randrange(1, 3)
        state = next_state
        if done:
            episode += 1
    return out


def write_layout(path: Path, rows: list[TraceRow], layout: str, rng) -> Path:
    """The rows in one of the layouts a user's file may have (JSONL with a blank line here and
    there, or autocop's CSV)."""
    header = TraceHeader.from_document(HEADER, str(path))
    if layout == "csv":
        path = path.with_suffix(".csv")
        with TraceWriter(path, header) as out:
            for row in rows:
                out.write(row)
        return path
    lines = [json.dumps(HEADER, separators=(",", ":"))]
    for row in rows:
        fields = {"t": row.t, "episode": row.episode, "state": list(row.state), "action": row.action,
                  "reward": row.reward, "next_state": list(row.next_state), "done": row.done}
        if row.event is not None:
            fields["event"] = row.event
        if layout == "reordered":
            fields = dict(reversed(fields.items()))
        lines.append(json.dumps(fields, separators=(",", ":") if layout == "compact" else None))
        if rng.random() < 0.02:
            lines.append("")
    path.write_text("\n".join(lines) + "\n")
    return path


def cut_at(size: int, rng) -> list[tuple[int, int]]:
    cuts = sorted({0, size, *(rng.randrange(size) for _ in range(rng.randrange(1, 7)))})
    return list(zip(cuts, cuts[1:]))


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), layout=st.sampled_from(LAYOUTS))
def test_a_file_mined_in_spans_cut_anywhere_gives_the_counts_and_bytes_of_one_pass(tmp_path_factory, seed, layout):
    import random

    rng = random.Random(seed)
    folder = tmp_path_factory.mktemp("spans")
    path = write_layout(folder / "trace.jsonl", random_rows(rng, rng.randrange(1, 400)), layout, rng)
    max_len = rng.randrange(1, 7)
    params = MineParams(max_len=max_len, min_len=rng.randrange(1, max_len + 1))
    whole = MineTask(str(path), params, None, (), rng.randrange(1, 60), None)
    one_pass = mine_file(whole)
    spans = cut_at(path.stat().st_size, rng)
    pieces = merge_spans([mine_file(MineTask(str(path), params, None, (), whole.batch_size, None, span=span)) for span in spans])
    assert pieces.counts == one_pass.counts  # every occurrence once, the sums exact
    assert (pieces.warnings, pieces.warned, pieces.sha256) == (one_pass.warnings, one_pass.warned, one_pass.sha256)
    serial = mine_traces([path], folder / "serial.yaml", params=params, on_warning=lambda message: None)
    split = mine_traces([path], folder / "split.yaml", params=params, on_warning=lambda message: None,
                        span_bytes=rng.randrange(1, path.stat().st_size + 1))
    assert (folder / "split.yaml").read_bytes() == (folder / "serial.yaml").read_bytes()
    assert split == serial


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), layout=st.sampled_from(LAYOUTS))
def test_a_bad_row_is_named_at_its_line_however_the_file_is_cut(tmp_path_factory, seed, layout):
    import random

    rng = random.Random(seed)
    folder = tmp_path_factory.mktemp("bad")
    path = write_layout(folder / "trace.jsonl", random_rows(rng, rng.randrange(2, 200)), layout, rng)
    lines = path.read_text().split("\n")
    first_row = 2 if layout != "csv" else 3
    bad = rng.randrange(first_row, len(lines) - 1)
    while not lines[bad]:
        bad -= 1
    if bad > first_row and rng.random() < 0.5:  # a tick back to 0: seen only with the row before
        cells = lines[bad].split(",", 1)
        lines[bad] = f"0,{cells[1]}" if layout == "csv" else re.sub(r'"t": ?[0-9]+', '"t": 0', lines[bad])
    else:  # more after the object, or a field too many
        lines[bad] += "," if layout == "csv" else "}"
    path.write_text("\n".join(lines))
    with pytest.raises(AutocopError) as serial:
        mine_traces([path])
    assert str(serial.value).startswith(f"{path}:{bad + 1}: ")
    with pytest.raises(AutocopError) as split:
        mine_traces([path], span_bytes=rng.randrange(1, path.stat().st_size + 1))
    assert str(split.value) == str(serial.value)


def test_a_large_file_on_two_workers_is_mined_in_spans_with_the_serial_bytes(tmp_path):
    path = tmp_path / "car.jsonl"
    record("driving", path, steps=30_000, seed=3)
    serial = mine_traces([path], tmp_path / "serial.yaml")
    tasks = []
    with engine(workers=2) as runner:
        assert runner.slots == 2
        spread = mine_traces([path], tmp_path / "dask.yaml", engine=runner, span_bytes=-(-path.stat().st_size // 5),
                             on_done=lambda finished, total: tasks.append(total))
    assert tasks and set(tasks) == {5}  # five spans, one task each
    assert spread == serial
    assert (tmp_path / "dask.yaml").read_bytes() == (tmp_path / "serial.yaml").read_bytes()


def test_a_missing_file_is_named_by_the_reader_when_files_are_cut_into_spans(tmp_path):
    with pytest.raises(AutocopError, match=r"missing.jsonl: no such file$"):
        mine_traces([tmp_path / "missing.jsonl"], span_bytes=100)


def test_a_local_clusters_workers_run_without_the_timers_that_take_the_gil_from_a_task():
    import dask

    with engine(workers=1) as runner:
        seen = list(runner.client.run(lambda: {key: dask.config.get(key) for key in LOCAL_WORKER_SETTINGS}).values())
    assert seen == [LOCAL_WORKER_SETTINGS]
