"""The kill and fault harness: what a crash, a double Ctrl-C or a hostile file leaves behind.

    python benchmarks/crash_harness.py [--kills 30] [--interrupts 5] [--hostile 24] [--seed 0]

* SIGKILL at random moments of ``generate``, ``record`` and ``online``, each over the output of
  an earlier run (alternating inputs or seeds, so the two generations differ): after each kill,
  the readers (the runtime's loader, ``run``'s Q-table check, ``learn --start-from``'s check, the
  trace reader ``mine`` uses) either refuse the output with one error or accept it, and what
  they accept is checked on its own to be one whole generation (the files of one input or one
  seed). Then the next run (for ``online``, every other one is ``--resume``) succeeds, and no
  file it did not write is left (temporary files, staging folders, lock files).
* Double (or triple) Ctrl-C of ``online``: it ends with a consistent folder that ``run``
  accepts, whose trace holds every row its manifest names.
* Hostile files dropped into a running ``autocop run``: it neither hangs, crashes nor exits
  early, reports each file once, keeps reloading the good modules (one rewritten after them is
  reloaded) and writes its ``--json`` result.

Prints the figures; exit status 1 if a target is missed. ``tests/test_crash_harness.py`` runs a
short version.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
HIDDEN = re.compile(r"\.")  # temporary files, staging folders and lock files start with a dot


def autocop(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "autocop_cli", *args], cwd=cwd, capture_output=True, text=True)


def start(*args: str, cwd: Path) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "autocop_cli", *args], cwd=cwd, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)


def files(folder: Path) -> dict[str, str]:
    """Relative name -> sha256 of every file under ``folder``."""
    return {str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(folder.rglob("*")) if p.is_file() and "__pycache__" not in p.parts}


def leftovers(folder: Path) -> list[str]:
    """What a finished writer must not leave: hidden entries (temporary files, staging folders,
    lock files) anywhere under ``folder``."""
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*") if HIDDEN.match(p.name))


@dataclass
class Tally:
    name: str
    trials: int = 0
    torn: int = 0  # killed inside the write of a batch's rows: the last line is cut (the reader says so)
    accepted: int = 0  # outputs a reader accepted after a kill (each checked to be whole)
    refused: int = 0  # outputs the readers refused with one error
    restarted: int = 0  # online: nothing to resume (killed before its first checkpoint), run again
    bad: list[str] = field(default_factory=list)  # a mixed or partial output accepted, a failed next run, an orphan

    def line(self) -> str:
        if self.name == "hostile files":
            return f"{self.name}: {self.trials} dropped into a running autocop run, {self.accepted} reported once and handled; problems: {len(self.bad)}"
        torn = f", {self.torn} traces with a cut last line" if self.torn else ""
        restarted = f", {self.restarted} with nothing to resume (run again)" if self.restarted else ""
        return (f"{self.name}: {self.trials} trials, {self.accepted} outputs accepted (each one whole generation), "
                f"{self.refused} refused{torn}{restarted}; problems: {len(self.bad)}")


def kill_at_random(process: subprocess.Popen, low: float, high: float, rng: random.Random) -> float:
    moment = rng.uniform(low, high)
    time.sleep(moment)
    process.send_signal(signal.SIGKILL)
    process.communicate()
    return moment


def timed(*args: str, cwd: Path) -> float:
    began = time.monotonic()
    done = autocop(*args, cwd=cwd)
    assert done.returncode == 0, done.stderr
    return time.monotonic() - began


# ---- generate ----------------------------------------------------------------------------------


def kill_generate(work: Path, kills: int, rng: random.Random) -> Tally:
    from autocop_cli.errors import AutocopError
    from autocop_cli.fileio import check_manifest

    tally = Tally("generate")
    inputs = []
    for sim in ("driving", "warehouse"):
        shutil.copy(ROOT / "generated" / sim / "adaptations.yaml", work / f"{sim}.yaml")
        inputs.append(f"{sim}.yaml")
        autocop("generate", f"{sim}.yaml", "--lang", "py", "-o", f"whole-{sim}", cwd=work)
    wholes = [files(work / f"whole-{sim}") for sim in ("driving", "warehouse")]
    duration = timed("generate", inputs[0], "--lang", "py", "-o", "out/py", cwd=work)
    for trial in range(kills):
        tally.trials += 1
        source = inputs[(trial + 1) % 2]
        # half the kills anywhere, half in the last part of the run, where the files are written
        low, high = (0.0, duration) if trial % 2 else (0.7 * duration, 1.05 * duration)
        kill_at_random(start("generate", source, "--lang", "py", "-o", "out/py", cwd=work), low, high, rng)
        folder = work / "out" / "py"
        try:
            if not folder.is_dir():
                raise AutocopError(f"{folder}: no output folder")
            check_manifest(folder)
        except AutocopError:
            tally.refused += 1
        else:
            tally.accepted += 1
            if files(folder) not in wholes:
                tally.bad.append(f"trial {trial}: a mixed folder accepted")
        done = autocop("generate", source, "--lang", "py", "-o", "out/py", cwd=work)
        if done.returncode != 0:
            tally.bad.append(f"trial {trial}: the next generate failed: {done.stderr.strip()}")
        elif leftovers(work / "out"):
            tally.bad.append(f"trial {trial}: left {leftovers(work / 'out')}")
    return tally


# ---- record ------------------------------------------------------------------------------------


def _trace_seed(path: Path) -> int | None:
    """The seed of a whole trace (None: the trace reader rejects it)."""
    from autocop_cli.errors import AutocopError
    from autocop_cli.traces import read_trace

    try:
        header, batches = read_trace(path)
        for _ in batches:
            pass
    except AutocopError:
        return None
    return header.provenance["seed"]


def kill_record(work: Path, kills: int, rng: random.Random) -> Tally:
    from autocop_cli.agent import load_qtable
    from autocop_cli.errors import AutocopError
    from autocop_cli.fileio import check_generation_of

    tally = Tally("record")
    out = work / "rec"

    def args(seed: int) -> list[str]:
        return ["record", "--sim", "warehouse", "--episodes", "3000", "--seed", str(seed),
                "-o", "rec/trace.jsonl", "--qtable-out", "rec/trace.qtable.json"]

    duration = timed(*args(0), cwd=work)
    for trial in range(kills):
        tally.trials += 1
        seed = (trial + 1) % 2
        low, high = (0.0, duration) if trial % 2 else (0.6 * duration, 1.05 * duration)
        kill_at_random(start(*args(seed), cwd=work), low, high, rng)
        trace_seed = _trace_seed(out / "trace.jsonl")
        try:
            if trace_seed is None:
                raise AutocopError("the trace reader rejects the trace")
            table = load_qtable(out / "trace.qtable.json")
            check_generation_of(out / "trace.qtable.json", table.provenance)
        except AutocopError:
            tally.refused += 1
        else:
            tally.accepted += 1
            if table.provenance["seed"] != trace_seed:
                tally.bad.append(f"trial {trial}: a Q-table of seed {table.provenance['seed']} accepted beside a trace of seed {trace_seed}")
        done = autocop(*args(seed), cwd=work)
        if done.returncode != 0:
            tally.bad.append(f"trial {trial}: the next record failed: {done.stderr.strip()}")
        elif leftovers(out):
            tally.bad.append(f"trial {trial}: left {leftovers(out)}")
    return tally


# ---- online ------------------------------------------------------------------------------------

ONLINE_STEPS = 400_000


def _seeds_of_folder(out: Path) -> set:
    """The seed every file of an online folder says it was made with."""
    import yaml

    seeds = {json.loads((out / "trace.jsonl").open().readline())["provenance"]["seed"]}
    for name in ("qtable.json", "options.yaml", "adaptations.yaml"):  # (YAML reads their JSON too)
        seeds.add(yaml.safe_load((out / name).read_text())["provenance"]["seed"])
    for module in (out / "py").glob("*.py"):
        seeds.add(int(re.search(r"^#   seed: (\d+)$", module.read_text(), re.M).group(1)))
    return seeds


def _run_accepts(out: Path) -> str | None:
    """None when ``run`` accepts the folder (its loader and its Q-table check), else its error."""
    from autocop_cli.errors import AutocopError
    from autocop_cli.runtime.control import run

    try:
        run("driving", out, decisions=50, seed=0, check_every=0, on_problem=lambda message: None)
    except AutocopError as exc:
        return str(exc)
    return None


def _manifest_rows(out: Path) -> int:
    document = json.loads((out / "manifest.json").read_text())
    return next(e["rows"] for e in document["files"] if e["file"] == "trace.jsonl")


def kill_online(work: Path, kills: int, rng: random.Random, steps: int = ONLINE_STEPS) -> Tally:
    tally = Tally("online")
    out = work / "on"

    def args(seed: int) -> list[str]:  # a checkpoint every second: kills after one resume from it
        return ["online", "--sim", "driving", "--steps", str(steps), "--seed", str(seed), "--out", "on",
                "--checkpoint-seconds", "1"]

    duration = timed(*args(0), cwd=work)
    full = {seed: (work / f"full-{seed}.jsonl") for seed in (0, 1)}
    shutil.copy(out / "trace.jsonl", full[0])
    assert autocop(*args(1), cwd=work).returncode == 0
    shutil.copy(out / "trace.jsonl", full[1])
    for trial in range(kills):
        tally.trials += 1
        seed = trial % 2
        kill_at_random(start(*args(seed), cwd=work), 0.0, duration, rng)
        refusal = _run_accepts(out)
        if refusal is None:
            tally.accepted += 1
            if len(_seeds_of_folder(out)) != 1:
                tally.bad.append(f"trial {trial}: a folder mixing two runs accepted")
        else:
            tally.refused += 1
        # the trace: the earlier run's (killed before it began), or a prefix of this run's, whole
        # lines that the trace reader reads (or, killed inside a write, with a cut last line)
        trace = (out / "trace.jsonl").read_bytes() if (out / "trace.jsonl").exists() else b""
        if trace and trace != full[1 - seed].read_bytes():
            if not full[seed].read_bytes().startswith(trace):
                tally.bad.append(f"trial {trial}: the killed trace is not a prefix of the run's trace")
            elif not trace.endswith(b"\n"):
                tally.torn += 1
            elif trace.count(b"\n") == 1:
                pass  # killed between the header and the first batch: the reader says it has no rows
            elif _trace_seed(out / "trace.jsonl") is None:
                tally.bad.append(f"trial {trial}: the trace reader rejects the killed trace")
        # the next run: every other one resumes the killed run, and must end as a run never killed
        # (a run killed before its first checkpoint, or before it began, has nothing to resume)
        resume = trial % 4 < 2
        done = autocop("online", "--resume", "--out", "on", "--checkpoint-seconds", "1", cwd=work) if resume else None
        if done is not None and "nothing to resume" in done.stderr:
            tally.restarted += 1
            done = None
        if done is None:
            done = autocop(*args(seed), cwd=work)
        if done.returncode != 0:
            tally.bad.append(f"trial {trial}: the next {'resume' if resume else 'run'} failed: {done.stderr.strip()[-300:]}")
            continue
        if (out / "trace.jsonl").read_bytes() != full[seed].read_bytes():
            tally.bad.append(f"trial {trial}: the {'resumed' if resume else 'next'} run's trace differs from a run never killed")
        listed = {e["file"] for e in json.loads((out / "manifest.json").read_text())["files"]} | {"manifest.json"}
        orphans = sorted(set(files(out)) - listed) + leftovers(out)
        if orphans:
            tally.bad.append(f"trial {trial}: left {orphans}")
    return tally


def interrupt_online(work: Path, times: int, rng: random.Random) -> Tally:
    tally = Tally("online, double Ctrl-C")
    out = work / "ctrl"
    for trial in range(times):
        tally.trials += 1
        shutil.rmtree(out, ignore_errors=True)  # (the wait below watches the new run's trace)
        process = start("online", "--sim", "driving", "--steps", "5000000", "--out", "ctrl", cwd=work)
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and not ((out / "trace.jsonl").exists() and (out / "trace.jsonl").stat().st_size > 200_000):
            time.sleep(0.05)
        time.sleep(rng.uniform(0, 1.0))
        for _ in range(2 + trial % 2):  # two Ctrl-C, or three
            process.send_signal(signal.SIGINT)
            time.sleep(rng.uniform(0.0, 0.2))
        try:
            process.communicate(timeout=60)
        except subprocess.TimeoutExpired:
            process.kill()
            tally.bad.append(f"trial {trial}: online did not end after Ctrl-C")
            continue
        if process.returncode != 130:
            tally.bad.append(f"trial {trial}: exit status {process.returncode}, expected 130")
        refusal = _run_accepts(out)
        if refusal is not None:
            tally.refused += 1
            tally.bad.append(f"trial {trial}: run refuses the folder: {refusal}")
            continue
        tally.accepted += 1
        rows = sum(1 for _ in (out / "trace.jsonl").open()) - 1
        if rows != _manifest_rows(out) or not json.loads((out / "manifest.json").read_text())["final"]:
            tally.bad.append(f"trial {trial}: {rows} rows in the trace, the final manifest names {_manifest_rows(out)}")
    return tally


# ---- hostile files -------------------------------------------------------------------------------


BUSIEST = "context_60_0_2.py"  # the adaptation a driving run executes most (8% of its decisions)

IMPORT_HOSTILES: dict[str, str | bytes] = {  # a new module whose import misbehaves
    "loops_at_import.py": "while True:\n    pass\n",
    "sleeps_at_import.py": "import time\ntime.sleep(3600)\n",
    "exits_at_import.py": "import sys\nsys.exit(3)\n",
    "os_exit_at_import.py": "import os\nos._exit(3)\n",
    "thread_at_import.py": "import threading, time\nthreading.Thread(target=time.sleep, args=(3600,)).start()\n",
    "raises_at_import.py": "raise RuntimeError('broken at import')\n",
    "interrupt_at_import.py": "raise KeyboardInterrupt\n",
    "syntax_error.py": "def broken(:\n",
    "not_utf8.py": b"\xff\xfe\x00garbage",
    "huge.py": "#" * (5 << 20),
}
OPTION_HOSTILES = {  # a module for the busiest state whose option() misbehaves (one after the other)
    "option_computes_forever.py": "while True:\n    pass",
    "option_acts_forever.py": "while True:\n    self.steer_left()",
    "option_exits.py": "import sys\nsys.exit(4)",
    "option_interrupts.py": "raise KeyboardInterrupt",
    "option_raises.py": "raise RuntimeError('broken option')",
    "option_calls_nothing.py": "self.fly()",
}
ENTRY_HOSTILES = ("fifo", "folder", "dev_zero", "dangling", "link_out", "socket")


def _option_module(original: str, body: str) -> str:
    """A copy of a generated module whose option() runs ``body`` instead."""
    head, rest = original.split("    def option(self):\n", 1)
    tail = rest[rest.index("\n\n\n"):]  # the option's body ends at the next top-level statement
    return head + "    def option(self):\n" + "\n".join(f"        {line}" for line in body.splitlines()) + tail


def _drop(path: Path, content: str | bytes) -> None:
    """Put a file in the folder whole, as a deployment would (written beside it, renamed)."""
    hidden = path.with_name(f".{path.name}.drop")
    hidden.write_bytes(content if isinstance(content, bytes) else content.encode())
    os.replace(hidden, path)


def _drop_entry(folder: Path, kind: str, module: str) -> str:
    name = f"{kind}.py"
    path = folder / name
    if kind == "fifo":
        os.mkfifo(path)
    elif kind == "folder":
        path.mkdir()
    elif kind == "dev_zero":
        os.symlink("/dev/zero", path)
    elif kind == "dangling":
        os.symlink(folder / "nothing-here", path)
    elif kind == "link_out":
        outside = folder.parent / "outside.py"
        outside.write_text((folder / module).read_text())  # a good module, but outside
        os.symlink(outside, path)
    elif kind == "socket":
        import socket

        socket.socket(socket.AF_UNIX).bind(str(path))
    return name


class _Lines:
    """The lines a process writes to stderr, collected as they come."""

    def __init__(self, stream) -> None:
        import threading

        self.lines: list[str] = []
        self._thread = threading.Thread(target=lambda: self.lines.extend(iter(stream.readline, "")), daemon=True)
        self._thread.start()

    def wait_for(self, text: str, seconds: float) -> bool:
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            if any(text in line for line in list(self.lines)):
                return True
            time.sleep(0.05)
        return False

    def count(self, text: str) -> int:
        return sum(1 for line in list(self.lines) if text in line)


def hostile_run(work: Path, count: int, rng: random.Random) -> Tally:
    """Drop hostile files (``count`` of the 24, spread over the classes) into a running ``autocop run``."""
    tally = Tally("hostile files")
    gen = work / "gen"
    shutil.copytree(ROOT / "generated" / "driving", gen)
    py = gen / "py"
    others = sorted(p.name for p in py.glob("context_*.py") if p.name != BUSIEST)
    removed = (BUSIEST, others[0])  # the first frees the busiest state for the option hostiles
    # a folder edited by hand from here on: without its manifest, the run opens it whenever its
    # start-up (slow on a loaded machine) gets there, even after the first drops
    (py / "manifest.json").unlink()
    plan = ([("import", n) for n in IMPORT_HOSTILES] + [("entry", k) for k in ENTRY_HOSTILES]
            + [("remove", removed[0])] + [("option", n) for n in OPTION_HOSTILES] + [("remove", removed[1])])
    plan = [plan[i * len(plan) // count] for i in range(count)] if count < len(plan) else plan
    if any(kind == "option" for kind, _ in plan) and ("remove", removed[0]) not in plan:
        plan.insert(plan.index(next(p for p in plan if p[0] == "option")), ("remove", removed[0]))
    # a budget the run reaches by itself well after the last drop (measured on a short run)
    began = time.monotonic()
    assert autocop("run", "--sim", "driving", "--adaptations", "gen", "--steps", "100000", cwd=work).returncode == 0
    per_decision = (time.monotonic() - began) / 100000  # start-up included: an overestimate
    steps = str(int((6.0 + 1.0 * len(plan)) / per_decision))
    process = start("run", "--sim", "driving", "--adaptations", "gen", "--steps", steps, "--check-every", "300",
                    "--import-timeout", "1", "--json", "result.json", cwd=work)
    stderr = _Lines(process.stderr)
    time.sleep(2.0)
    template = (py / BUSIEST).read_text()
    dropped: list[str] = []
    for kind, what in plan:
        if process.poll() is not None:
            tally.bad.append(f"the run ended before {what} was dropped")
            break
        tally.trials += 1
        if kind == "import":
            _drop(py / what, IMPORT_HOSTILES[what])
        elif kind == "option":
            _drop(py / what, _option_module(template, OPTION_HOSTILES[what]))
        elif kind == "entry":
            what = _drop_entry(py, what, others[1])
        else:
            (py / what).unlink()
        dropped.append(what)
        if kind == "option" and not stderr.wait_for(f"/{what}:", 30):  # loaded, run, withdrawn, reported
            tally.bad.append(f"{what}: not reported within 30 s")
        time.sleep(0.2)
    good = py / others[-1]  # a good module rewritten after them all: it is still reloaded
    _drop(good, good.read_text() + "\n# edited by hand\n")
    try:
        process.wait(timeout=300)
    except subprocess.TimeoutExpired:
        process.kill()
        tally.bad.append("the run hung")
        return tally
    time.sleep(0.2)  # the last lines of stderr
    if process.returncode != 0 or not (work / "result.json").is_file():
        tally.bad.append(f"the run ended with status {process.returncode}: {' / '.join(stderr.lines[-3:])}")
        return tally
    reloads = json.loads((work / "result.json").read_text())["reloads"]
    for name in dropped:
        events = [e["kind"] for e in reloads if e["file"] == name]
        if name in removed:
            handled = events == ["withdrawn"]
        else:
            handled = stderr.count(f"/{name}:") == 1
        if handled:
            tally.accepted += 1  # reported once, the run going on
        else:
            tally.bad.append(f"{name}: reported {stderr.count(f'/{name}:')} times, events {events}")
    if not any(e["file"] == good.name and e["kind"] in ("reloaded", "replaced") for e in reloads):
        tally.bad.append("the good module rewritten after the hostile files was not reloaded")
    return tally


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--kills", type=int, default=30, help="SIGKILLs each of generate, record and online")
    parser.add_argument("--interrupts", type=int, default=5, help="double (or triple) Ctrl-C of online")
    parser.add_argument("--hostile", type=int, default=24, help="hostile files dropped into a running autocop run")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    rng = random.Random(args.seed)
    work = Path(tempfile.mkdtemp(prefix="autocop-crash-"))
    tallies = []
    try:
        for job, count in ((kill_generate, args.kills), (kill_record, args.kills), (kill_online, args.kills),
                           (interrupt_online, args.interrupts), (hostile_run, args.hostile)):
            if count:
                began = time.monotonic()
                tally = job(work, count, rng)
                tallies.append(tally)
                print(f"{tally.line()}  ({time.monotonic() - began:.0f} s)", flush=True)
                for problem in tally.bad:
                    print(f"  problem: {problem}", flush=True)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    raise SystemExit(1 if any(t.bad for t in tallies) else 0)


if __name__ == "__main__":
    main()
