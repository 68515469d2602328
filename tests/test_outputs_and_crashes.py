"""Crash-consistent outputs, output paths, locks, and a runtime that survives what it loads.

The long kill and fault counts are ``benchmarks/crash_harness.py``; a short version of it runs
at the end of this file.
"""

from __future__ import annotations

import contextlib
import errno
import json
import os
import random
import shutil
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

from autocop_cli import fileio
from autocop_cli.agent import load_qtable
from autocop_cli.codegen import generate
from autocop_cli.errors import AutocopError
from autocop_cli.online import OnlineParams, online, resume_online
from autocop_cli.runtime import AdaptationRuntime, make_agent
from autocop_cli.runtime.control import atomic_policy, control, make_system, run

ROOT = Path(__file__).resolve().parent.parent
DRIVING = ROOT / "generated" / "driving"
sys.path.insert(0, str(ROOT / "benchmarks"))
import crash_harness  # noqa: E402

sys.path.insert(0, str(Path(__file__).parent))
from test_runtime import Recorder, write_module  # noqa: E402
from test_user_environment import autocop as _in_process  # noqa: E402  (main() in this process)


def autocop(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "autocop_cli", *args], cwd=cwd, capture_output=True, text=True)


# ---- output paths --------------------------------------------------------------------------------


def test_dash_writes_to_stdout_and_the_report_goes_to_stderr(tmp_path):
    done = autocop("run", "--sim", "driving", "--adaptations", str(DRIVING), "--steps", "300", "--json", "-", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["schema"] == "autocop/run@1"
    assert "300 decisions" in done.stderr
    assert not (tmp_path / "-").exists()


def test_a_device_or_fifo_is_written_in_place_and_a_link_is_followed(tmp_path):
    if not Path(os.devnull).is_char_device():  # (replaced on this machine by an earlier program)
        pytest.skip(f"{os.devnull} is not a device here")
    with fileio.atomic_open(os.devnull) as handle:  # a device: written, never renamed over
        handle.write("x")
    assert Path(os.devnull).is_char_device()
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    got = []
    reader = threading.Thread(target=lambda: got.append(fifo.read_text()))
    reader.start()
    fileio.atomic_write_text(fifo, "through the pipe\n")
    reader.join(5)
    assert got == ["through the pipe\n"] and fifo.is_fifo()
    real = tmp_path / "real.json"
    real.write_text("old")
    link = tmp_path / "link.json"
    link.symlink_to(real)
    fileio.atomic_write_text(link, "new")
    assert link.is_symlink() and real.read_text() == "new"
    with pytest.raises(AutocopError, match="is a folder"):
        fileio.atomic_write_text(tmp_path, "x")


@contextlib.contextmanager
def _through_a_fifo(fifo: Path, data: bytes) -> Iterator[None]:
    """``data`` written into the named pipe ``fifo`` by a thread, once a reader opens it; then
    nothing, to each reader that opens it again (as a second open of a FIFO whose writer has
    gone would wait: a reader that opens it twice reads nothing, rather than hanging)."""
    os.mkfifo(fifo)
    done = threading.Event()

    def write() -> None:
        fifo.write_bytes(data)
        while not done.is_set():
            fifo.write_bytes(b"")

    writer = threading.Thread(target=write, daemon=True)
    writer.start()
    try:
        yield
    finally:
        done.set()
        for _ in range(50):  # a reader's open lets the writer's last open return
            os.close(os.open(fifo, os.O_RDONLY | os.O_NONBLOCK))
            writer.join(0.1)
            if not writer.is_alive():
                break


def test_an_input_given_as_a_pipe_is_read_once_and_hashed_as_read(tmp_path, capsys):
    """A FIFO or a process substitution (``<(...)``) was opened twice, once to read it and once to
    hash it: the second open of a FIFO waited forever, and /dev/fd/N gave the sha256 of nothing
    to the provenance. Now its bytes are hashed as they are read, for documents and traces."""
    with _through_a_fifo(tmp_path / "options.pipe", (DRIVING / "options.yaml").read_bytes()):
        status, err = _in_process(capsys, "learn", str(tmp_path / "options.pipe"), "--decisions", "100",
                                  "--gate-rollouts", "0", "-o", str(tmp_path / "a.yaml"), "--quiet")
    assert status == 0, err
    inputs = json.loads((tmp_path / "a.yaml").read_text())["provenance"]["inputs"]
    assert inputs[0] == {"file": "options.pipe", "sha256": fileio.sha256_file(DRIVING / "options.yaml")}
    trace = ROOT / "traces" / "driving.jsonl"
    with _through_a_fifo(tmp_path / "t.jsonl", trace.read_bytes()):
        status, err = _in_process(capsys, "mine", str(tmp_path / "t.jsonl"), "-o", str(tmp_path / "o.yaml"), "--quiet")
    assert status == 0, err
    inputs = json.loads((tmp_path / "o.yaml").read_text())["provenance"]["inputs"]
    assert inputs == [{"file": "t.jsonl", "sha256": fileio.sha256_file(trace)}]
    os.mkfifo(tmp_path / "unread")  # never read: refused, not waited on
    with pytest.raises(AutocopError, match="unread: a pipe is read once, and this one cannot be hashed"):
        fileio.sha256_file(tmp_path / "unread")


class _FullDisk:
    """A file the disk has no room for: every write fails as a full disk's does (no file named)."""

    def __init__(self, handle):
        self.handle = handle

    def write(self, text):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.handle.close()

    def __getattr__(self, name):
        return getattr(self.handle, name)


def test_a_write_the_disk_refuses_is_one_line_naming_the_file_and_the_old_one_stays(tmp_path, monkeypatch, capsys):
    """A full disk was "internal error (OSError: [Errno 28] No space left on device)": a write's
    error names no file. Through a temporary file (a trace, options, a generated folder) and in
    place (a device; the online loop's trace), the line now names the output."""
    trace, options, folder = tmp_path / "t.jsonl", tmp_path / "options.yaml", tmp_path / "py"
    trace.write_text("the trace before\n")
    options.write_text("the options before\n")
    assert _in_process(capsys, "generate", str(DRIVING / "adaptations.yaml"), "--lang", "py", "-o", str(folder))[0] == 0
    before = {path.name: path.read_bytes() for path in folder.iterdir()}
    real_fdopen, real_open = os.fdopen, open
    monkeypatch.setattr(os, "fdopen", lambda *a, **k: _FullDisk(real_fdopen(*a, **k)))
    monkeypatch.setattr(fileio, "open", lambda *a, **k: _FullDisk(real_open(*a, **k)), raising=False)
    for args, target in [
        (("record", "--sim", "warehouse", "--episodes", "5", "-o", str(trace)), trace),
        (("mine", str(ROOT / "traces" / "driving.jsonl"), "-o", str(options)), options),
        (("generate", str(DRIVING / "adaptations.yaml"), "--lang", "py", "-o", str(folder)), folder),
    ]:
        status, err = _in_process(capsys, *args)
        assert (status, err) == (1, f"error: {target}: No space left on device while writing it; "
                                    "what was there before is as it was\n")
    assert trace.read_text() == "the trace before\n" and options.read_text() == "the options before\n"
    assert {path.name: path.read_bytes() for path in folder.iterdir()} == before
    assert sorted(path.name for path in tmp_path.iterdir()) == ["options.yaml", "py", "t.jsonl"]  # no temporary left
    monkeypatch.undo()
    if Path("/dev/full").is_char_device():  # in place: a device (Linux's /dev/full refuses every write)
        status, err = _in_process(capsys, "mine", str(ROOT / "traces" / "driving.jsonl"), "-o", "/dev/full")
        assert (status, err) == (1, "error: /dev/full: No space left on device while writing it\n")


@pytest.mark.parametrize("failure", ["full disk", "Ctrl-C"])
def test_learn_s_adaptations_and_q_table_are_one_output(tmp_path, monkeypatch, capsys, failure):
    """learn renamed its Q-table into place, then wrote adaptations.yaml: a full disk or a Ctrl-C
    between the two left the Q-table of one run beside the adaptations of another (which run
    and evaluate took without a word). Now neither file is replaced unless both are written."""
    out = tmp_path / "ad"
    args = ["learn", str(DRIVING / "options.yaml"), "--decisions", "300", "--gate-rollouts", "0",
            "-o", str(out / "adaptations.yaml"), "--quiet"]
    assert _in_process(capsys, *args, "--seed", "0")[0] == 0
    before = {path.name: path.read_bytes() for path in out.iterdir()}
    real_open = fileio.atomic_open

    @contextlib.contextmanager
    def failing_second(path, mode="w"):  # the Q-table is written first, then the adaptations
        with real_open(path, mode) as handle:
            if Path(path).name != "adaptations.yaml":
                yield handle
            elif failure == "full disk":
                yield _FullDisk(handle)
            else:
                raise KeyboardInterrupt

    monkeypatch.setattr(fileio, "atomic_open", failing_second)
    status, err = _in_process(capsys, *args, "--seed", "7")
    assert (status, err) == ((1, f"error: {out / 'adaptations.yaml'}: No space left on device while writing it; "
                                 "what was there before is as it was\n") if failure == "full disk" else (130, "interrupted\n"))
    assert {path.name: path.read_bytes() for path in out.iterdir()} == before  # both as they were, no temporary left


def test_a_ctrl_c_as_a_command_ends_is_one_line_never_a_traceback(tmp_path, monkeypatch, capsys):
    """A Ctrl-C pressed as the command's last line was printed could land in the handler that
    reports how it ended: a KeyboardInterrupt traceback, and the process killed by SIGINT. The
    handler now holds Ctrl-C back first (from the entry point); one that lands before it is the
    command's `interrupted`, 130."""
    from autocop_cli import cli

    landed = []

    def ctrl_c_lands_here(exc):  # the handler's first look at how the command ended
        if not landed:
            landed.append(exc)
            raise KeyboardInterrupt
        return False

    monkeypatch.setattr(cli, "_caused_by_interrupt", ctrl_c_lands_here)
    status, err = _in_process(capsys, "generate", str(DRIVING / "adaptations.yaml"), "--lang", "py",
                              "-o", str(tmp_path / "py"), "--quiet")
    assert (status, err, type(landed[0])) == (130, "interrupted\n", SystemExit)


def test_generate_into_a_linked_folder_keeps_the_link(tmp_path):
    (tmp_path / "real").mkdir()
    (tmp_path / "out").symlink_to(tmp_path / "real")
    for _ in range(2):
        generate(DRIVING / "adaptations.yaml", "py", tmp_path / "out")
    assert (tmp_path / "out").is_symlink()
    assert (tmp_path / "real" / "manifest.json").is_file()
    assert crash_harness.leftovers(tmp_path) == []


def test_stale_temporary_files_of_a_killed_writer_are_removed_by_the_next(tmp_path):
    stale = [tmp_path / ".result.json.tmp-abcd1234", tmp_path / ".result.json.lock", tmp_path / ".py.stage-abcd_123"]
    stale[0].write_text("half")
    stale[1].write_text("")
    stale[2].mkdir()
    (tmp_path / ".other.json.tmp-abcd1234").write_text("another output's")
    fileio.atomic_write_text(tmp_path / "result.json", "{}")
    generate(DRIVING / "adaptations.yaml", "py", tmp_path / "py")
    assert sorted(p.name for p in tmp_path.iterdir()) == [".other.json.tmp-abcd1234", "py", "result.json"]


def test_a_ctrl_c_while_the_temporary_file_is_made_leaves_none(tmp_path, monkeypatch):
    """A Ctrl-C that arrives as the temporary file is made (after mkstemp made it, before it said
    its name) left it behind: the test of record's Ctrl-C found one under load."""
    import tempfile

    made = tempfile.mkstemp

    def interrupted(*args, **kwargs):
        fd, _ = made(*args, **kwargs)
        os.close(fd)
        raise KeyboardInterrupt

    monkeypatch.setattr(tempfile, "mkstemp", interrupted)
    with pytest.raises(KeyboardInterrupt):
        fileio.atomic_write_text(tmp_path / "result.json", "{}")
    assert list(tmp_path.iterdir()) == []


def test_a_second_writer_waits_for_the_first_or_is_refused(tmp_path):
    target = tmp_path / "out.json"
    script = (
        "import sys, time; from autocop_cli import fileio\n"
        "with fileio.output_lock(sys.argv[1]):\n    print('held', flush=True); time.sleep(1.0)\n"
    )
    holder = subprocess.Popen([sys.executable, "-c", script, str(target)], stdout=subprocess.PIPE, text=True)
    assert holder.stdout.readline() == "held\n"
    with pytest.raises(AutocopError, match="another autocop process is writing it"):
        with fileio.output_lock(target, wait=0):
            pass
    began = time.monotonic()
    fileio.atomic_write_text(target, "after it")  # waits for the holder
    assert time.monotonic() - began > 0.3 and target.read_text() == "after it"
    holder.wait()


# ---- manifests -------------------------------------------------------------------------------------


def test_a_folder_that_is_not_one_generation_is_refused_naming_the_file(tmp_path):
    folder = tmp_path / "py"
    generate(DRIVING / "adaptations.yaml", "py", folder)
    generation = fileio.check_manifest(folder)
    assert generation.manifest == folder / "manifest.json"
    assert generation.digests == {p.name: fileio.sha256_file(p) for p in folder.glob("*.py")}
    module = folder / "context_60_0_1.py"
    module.write_text(module.read_text() + "# edited\n")
    with pytest.raises(AutocopError, match="context_60_0_1.py: its content is not the one the manifest names"):
        AdaptationRuntime(folder, Recorder())
    generate(DRIVING / "adaptations.yaml", "py", folder)
    shutil.copy(folder / "context_60_0_1.py", folder / "context_99_0_1.py")
    with pytest.raises(AutocopError, match="context_99_0_1.py: not in"):
        AdaptationRuntime(folder, Recorder())
    (folder / "manifest.json").unlink()  # a folder made by hand: no manifest to check
    assert fileio.check_manifest(folder) is None
    # a manifest that is a folder was taken for none (the folder for one made by hand); an
    # empty one said "got 'NoneType'"
    (folder / "manifest.json").mkdir()
    with pytest.raises(AutocopError, match=r"manifest\.json: expected the folder's manifest, a file, got a folder\Z"):
        fileio.check_manifest(folder)
    (folder / "manifest.json").rmdir()
    (folder / "manifest.json").write_text("")
    with pytest.raises(AutocopError, match=r"field 'schema': expected 'autocop/manifest@1', got an empty document\Z"):
        fileio.check_manifest(folder)


def test_a_qtable_beside_a_trace_it_was_not_recorded_with_is_refused(tmp_path):
    for name in ("warehouse.jsonl", "warehouse.qtable.json"):
        shutil.copy(ROOT / "traces" / name, tmp_path / name)
    qtable = tmp_path / "warehouse.qtable.json"
    table = load_qtable(qtable)
    fileio.check_generation_of(qtable, table.provenance)  # one recording
    shutil.copy(ROOT / "traces" / "driving.jsonl", tmp_path / "warehouse.jsonl")  # as a killed record leaves it
    with pytest.raises(AutocopError, match="not one recording"):
        fileio.check_generation_of(qtable, table.provenance)
    options = tmp_path / "options.yaml"
    shutil.copy(ROOT / "generated" / "warehouse" / "options.yaml", options)
    done = autocop("learn", str(options), "--start-from", str(qtable), "-o", str(tmp_path / "a.yaml"), cwd=tmp_path)
    assert done.returncode == 1 and done.stderr.startswith("error: ") and "not one recording" in done.stderr


# ---- the runtime survives what it loads ----------------------------------------------------------


def test_hostile_entries_are_reported_once_and_the_others_keep_loading(tmp_path):
    write_module(tmp_path, (60, 0, 1), ("steer_left", "steer_right"))
    os.mkfifo(tmp_path / "fifo.py")
    (tmp_path / "folder.py").mkdir()
    (tmp_path / "zero.py").symlink_to("/dev/zero")
    (tmp_path / "dangling.py").symlink_to(tmp_path / "nothing")
    write_module(tmp_path, (50, 0, 1), ("steer_left",), extra="while True:\n    pass\n")
    write_module(tmp_path, (50, 0, 2), ("steer_left",), extra="import sys\nsys.exit(3)\n")
    write_module(tmp_path, (50, 0, 3), ("steer_left",), extra="import os\nos._exit(3)\n")
    write_module(tmp_path, (50, 0, 4), ("steer_left",), extra="import threading, time\nthreading.Thread(target=time.sleep, args=(60,)).start()\n")
    problems: list[str] = []
    threads = threading.active_count()
    runtime = AdaptationRuntime(tmp_path, Recorder(), on_problem=problems.append, import_timeout=0.5)
    assert sorted(runtime.adaptations) == [(60, 0, 1)]
    reasons = {Path(p.split(":")[0]).name: p for p in problems}
    assert len(problems) == len(reasons) == 8
    assert "a FIFO" in reasons["fifo.py"] and "a folder" in reasons["folder.py"]
    assert "out of the folder" in reasons["zero.py"] and "dangling" in reasons["dangling.py"]
    assert "did not finish within 0.5 s" in reasons["context_50_0_1.py"]
    assert "exits at import" in reasons["context_50_0_2.py"]
    assert "ends the process at import" in reasons["context_50_0_3.py"]
    assert "starts a thread" in reasons["context_50_0_4.py"]
    assert threading.active_count() == threads  # nothing it imported runs here
    write_module(tmp_path, (40, 0, 1), ("speed_up",))  # a good new module still loads...
    events = runtime.refresh()
    assert [(e.kind, e.file) for e in events] == [("loaded", "context_40_0_1.py")]
    assert len(problems) == 8  # ...and nothing is reported twice


@pytest.mark.parametrize("then, reason", [
    ("raise SystemExit(2)", "SystemExit"),
    ("raise KeyboardInterrupt", "KeyboardInterrupt"),
    ("while True:\n            self.steer_left()", "past its budget"),
    ("while True:\n            pass", "ran for more than"),
])
def test_an_option_that_exits_interrupts_or_runs_forever_is_withdrawn(tmp_path, monkeypatch, then, reason):
    monkeypatch.setattr(sys.modules["autocop_cli.runtime.control"], "OPTION_SECONDS", 0.3)
    table = load_qtable(DRIVING / "qtable.json")
    env = make_system("driving", table).env
    write_module(tmp_path, (60, 0, 2), ("steer_left",), then=then)
    problems: list[str] = []
    runtime = AdaptationRuntime(tmp_path, make_agent(env), on_problem=problems.append)
    result = control(env, atomic_policy(env, table, 0), runtime, decisions=3000, seed=0)
    assert result.decisions == 3000
    assert [e.kind for e in result.reloads] == ["withdrawn"] and reason in result.reloads[0].message
    assert len(problems) == 1


def test_the_time_the_simulator_takes_to_step_is_not_the_options_computing(tmp_path, monkeypatch):
    """The budget in seconds is for an option's own computing: a system that takes longer than
    it to run an option's ticks (a real one, a second a step) had every adaptation of more than a
    tick or two withdrawn ("ran for more than 2 s"), the timer's exception raised inside its step."""
    monkeypatch.setattr(sys.modules["autocop_cli.runtime.control"], "OPTION_SECONDS", 0.2)
    table = load_qtable(DRIVING / "qtable.json")
    env = make_system("driving", table).env
    step = env.step

    def slow_step(action):
        time.sleep(0.12)
        return step(action)

    env.step = slow_step
    first, _ = env.reset(seed=0)
    write_module(tmp_path, first, ("steer_left",) * 5)  # 0.6 s of ticks, 3 budgets
    problems: list[str] = []
    runtime = AdaptationRuntime(tmp_path, make_agent(env), on_problem=problems.append)
    result = control(env, atomic_policy(env, table, 0), runtime, decisions=1, seed=0)
    assert (result.adaptations, result.ticks, result.reloads, problems) == (1, 5, (), [])


def test_results_are_kept_when_a_module_is_removed_during_the_run(tmp_path):
    folder = tmp_path / "driving"
    shutil.copytree(DRIVING, folder)

    def remove(now: int) -> None:
        if now == 1000:
            (folder / "py" / "context_60_0_2.py").unlink()

    result = run("driving", folder, decisions=3000, seed=0, check_every=100, json_out=tmp_path / "r.json", progress=remove)
    document = json.loads((tmp_path / "r.json").read_text())
    assert any(e.kind == "withdrawn" and e.file == "context_60_0_2.py" for e in result.reloads)
    assert "context_60_0_2.py" in {entry["file"] for entry in document["provenance"]["inputs"]}


# ---- the online loop -----------------------------------------------------------------------------


class Crash(Exception):
    pass


def test_a_crashed_online_run_resumes_to_the_files_of_a_run_never_stopped(tmp_path, monkeypatch):
    monkeypatch.setattr("autocop_cli.online.CHECKPOINT_SHARE", 1e9)  # a checkpoint every batch
    params = OnlineParams(batch_size=200)
    online("driving", 12000, out=tmp_path / "whole", seed=2, params=params)

    def crash(record) -> None:
        if record.batch == 30:
            raise Crash  # after batch 30's checkpoint: the process dies here

    with pytest.raises(Crash):
        online("driving", 12000, out=tmp_path / "crashed", seed=2, params=params, on_batch=crash, checkpoint_seconds=0)
    assert crash_harness._run_accepts(tmp_path / "crashed") is None  # a whole generation, mid-run
    resume_online(tmp_path / "crashed")
    assert crash_harness.files(tmp_path / "crashed") == crash_harness.files(tmp_path / "whole")
    with pytest.raises(AutocopError, match="the run finished: nothing to resume"):
        resume_online(tmp_path / "crashed")


def test_a_resumed_run_killed_before_its_next_checkpoint_resumes_again(tmp_path, monkeypatch):
    """The checkpoint a run resumed from stays its checkpoint until the next one: the manifests
    written in between name it (and the learned files it was written with), so a second crash
    there resumes again (it said "killed before its first checkpoint: nothing to resume")."""
    monkeypatch.setattr("autocop_cli.online.CHECKPOINT_SHARE", 1e9)  # a checkpoint every batch...
    monkeypatch.setattr("autocop_cli.online.MANIFEST_SECONDS", 0.0)  # ...and a manifest whenever a module changes
    params = OnlineParams(batch_size=200)
    online("driving", 8000, out=tmp_path / "whole", seed=2, params=params)

    def crash_at(batch: int):
        def crash(record) -> None:
            if record.batch == batch:
                raise Crash
        return crash

    with pytest.raises(Crash):
        online("driving", 8000, out=tmp_path / "crashed", seed=2, params=params, on_batch=crash_at(3), checkpoint_seconds=0)
    with pytest.raises(Crash):  # no checkpoint after the resume: the manifests follow the modules only
        resume_online(tmp_path / "crashed", on_batch=crash_at(20), checkpoint_seconds=1e9)
    manifest = json.loads((tmp_path / "crashed" / "manifest.json").read_text())
    assert manifest["batches"] > 4
    named = {entry["file"] for entry in manifest["files"]}
    assert {"resume.pickle", "options.yaml", "adaptations.yaml", "qtable.json"} <= named
    resume_online(tmp_path / "crashed")
    assert crash_harness.files(tmp_path / "crashed") == crash_harness.files(tmp_path / "whole")


def test_a_run_stopped_mid_batch_resumes_to_the_files_of_a_run_never_stopped(tmp_path, monkeypatch):
    """A second Ctrl-C ends the batch at the next decision: the files are written, but that short
    batch is not where a run never stopped would have mined and selected. Its --resume starts
    from the last checkpoint at a batch's end (it started from the short batch, and ended with
    other files than a run never stopped)."""
    from autocop_cli.online import StopRequest
    from autocop_cli.sims import WarehouseEnv

    params = OnlineParams(batch_size=200)
    online("warehouse", 6000, out=tmp_path / "whole", seed=3, params=params, timeline=tmp_path / "whole.jsonl")
    stop = StopRequest()
    step, calls = WarehouseEnv.step, [0]

    def step_then_ctrl_c_twice(self, action):
        calls[0] += 1
        if calls[0] == 2500:  # inside a batch
            stop.after_batch = stop.now = True
        return step(self, action)

    monkeypatch.setattr(WarehouseEnv, "step", step_then_ctrl_c_twice)
    result = online("warehouse", 6000, out=tmp_path / "stopped", seed=3, params=params, stop=stop,
                    timeline=tmp_path / "stopped.jsonl", checkpoint_seconds=0)
    monkeypatch.setattr(WarehouseEnv, "step", step)
    assert result.interrupted and result.decisions % 200  # the last batch was cut short
    resume_online(tmp_path / "stopped", timeline=tmp_path / "stopped.jsonl")
    assert crash_harness.files(tmp_path / "stopped") == crash_harness.files(tmp_path / "whole")
    assert (tmp_path / "stopped.jsonl").read_bytes() == (tmp_path / "whole.jsonl").read_bytes()


def _checkpointed_warehouse_run(out: Path, monkeypatch) -> None:
    """A warehouse run killed after a checkpoint at the end of its third batch."""
    monkeypatch.setattr("autocop_cli.online.CHECKPOINT_SHARE", 1e9)  # a checkpoint every batch

    def crash(record) -> None:
        if record.batch == 3:
            raise Crash

    with pytest.raises(Crash):
        online("warehouse", 3000, out=out, params=OnlineParams(batch_size=100), on_batch=crash, checkpoint_seconds=0)


@pytest.mark.parametrize("edit", [
    ('"packages":[[2,3]]', '"packages":[[0,4]]'),  # another system, the line as long as before
    ('"max_ticks":200', '"max_ticks":2000'),  # a longer line: the trace is no shorter than at the checkpoint
    ('"max_ticks":200', '"max_ticks":50'),  # a shorter one
])
def test_resume_refuses_a_trace_whose_header_was_edited_after_the_checkpoint(tmp_path, monkeypatch, edit):
    """``--resume`` checked the trace by its length only: a header edited after the crash
    resumed without a word, and the trace then held the rows of two systems under one header.
    The checkpoint now records the header's digest; resuming an edited one is one error line,
    exit status 1, and the folder is left as it was (still resumable once the header is back)."""
    out = tmp_path / "out"
    _checkpointed_warehouse_run(out, monkeypatch)
    trace = out / "trace.jsonl"
    original = trace.read_bytes()
    header, rest = original.split(b"\n", 1)
    assert edit[0].encode() in header
    trace.write_bytes(header.replace(edit[0].encode(), edit[1].encode()) + b"\n" + rest)
    before = crash_harness.files(out)
    done = autocop("online", "--resume", "-o", str(out), cwd=tmp_path)
    assert done.returncode == 1
    assert done.stderr.splitlines() == [
        f"error: {out}/trace.jsonl: line 1, the header, is not the one of the last checkpoint (edited since): the "
        "resumed run would append its rows to the trace of another system; the folder cannot be resumed"]
    assert crash_harness.files(out) == before and crash_harness.leftovers(out) == []
    trace.write_bytes(original)
    resumed = autocop("online", "--resume", "-o", str(out), "--quiet", cwd=tmp_path)
    assert resumed.returncode == 0, resumed.stderr


@pytest.mark.parametrize(("part", "field", "lacking"), [
    ("trace", "header", "did not record the trace's header"),
    ("loop", "batches", "did not count its batches"),
    (None, "layout", "kept the loop's values in another layout"),
])
def test_resume_refuses_a_checkpoint_of_an_earlier_autocop_that_lacks_what_it_needs(tmp_path, monkeypatch, part, field, lacking):
    """A checkpoint written before checkpoints recorded the trace's header cannot tell an edited
    header from the run's own, and one from before the loop counted its batches (it counted its
    records, which a run without a timeline no longer keeps) would number them from 0: it is
    refused, saying so, rather than resumed wrong. So is one that kept the agent's values of a
    state and an option's value in lists (before they were named fields): it would resume and
    then fail at its first tick."""
    import hashlib
    import pickle

    out = tmp_path / "out"
    _checkpointed_warehouse_run(out, monkeypatch)
    saved = pickle.loads((out / "resume.pickle").read_bytes())
    del (saved if part is None else saved[part])[field]
    old = pickle.dumps(saved)
    (out / "resume.pickle").write_bytes(old)
    manifest = json.loads((out / "manifest.json").read_text())
    for entry in manifest["files"]:
        if entry["file"] == "resume.pickle":
            entry["sha256"] = hashlib.sha256(old).hexdigest()
    (out / "manifest.json").write_text(json.dumps(manifest))
    before = crash_harness.files(out)
    done = autocop("online", "--resume", "-o", str(out), cwd=tmp_path)
    assert done.returncode == 1
    assert done.stderr.splitlines() == [
        f"error: {out}/resume.pickle: a checkpoint of an earlier autocop, which {lacking}: "
        "the folder cannot be resumed; run it again"]
    assert crash_harness.files(out) == before


def test_online_over_an_earlier_run_never_leaves_a_mix_that_run_accepts(tmp_path):
    online("driving", 3000, out=tmp_path / "on", seed=0)
    seen: list[str | None] = []

    def look(record) -> None:  # a reader of the folder while the new run writes it
        seen.append(crash_harness._run_accepts(tmp_path / "on"))
        if seen[-1] is None:
            assert crash_harness._seeds_of_folder(tmp_path / "on") == {1}

    online("driving", 6000, out=tmp_path / "on", seed=1, on_batch=look)
    assert seen and crash_harness._seeds_of_folder(tmp_path / "on") == {1}


# ---- the short kill and fault harness ------------------------------------------------------------


def test_kills_double_ctrl_c_and_hostile_files_short(tmp_path):
    rng = random.Random(7)
    tallies = [
        crash_harness.kill_generate(tmp_path, 2, rng),
        crash_harness.kill_record(tmp_path, 1, rng),
        crash_harness.kill_online(tmp_path, 2, rng, steps=30000),
        crash_harness.interrupt_online(tmp_path, 1, rng),
        crash_harness.hostile_run(tmp_path, 8, rng),
    ]
    assert [t.bad for t in tallies] == [[]] * len(tallies)
    assert all(t.trials for t in tallies)
