"""Rows per second and peak memory of `autocop mine` on a driving trace in every layout a user's
file may have, beside a same-run reference: msgspec's typed decoding alone for JSONL, the csv
module alone for CSV.

    python benchmarks/mine_throughput.py [--rows 1000000] [--repeats 3] [--layouts compact,default,reordered,explicit,csv,jsonl.gz,csv.gz,jsonlog,statelog]
        [--clock wall|cpu] [--stdin] [--baseline CHECKOUT]

The trace is recorded with the driving simulator (`autocop record`: Q-learning, epsilon 0.2, so
it holds the exploring agent's detours as well as its overtakes) and rewritten, row for row, in
each layout: ``compact`` (autocop's own), ``default`` (Python's ``json.dumps`` defaults, ``", "``
and ``": "``), ``reordered`` (the keys in reverse order), ``explicit`` (the optional fields
written out at their defaults) and ``csv`` (autocop's CSV), then ``jsonl.gz`` and ``csv.gz``
(the compact and CSV files gzip-compressed at gzip's default level, as a log rotation leaves
them; their reference reads them through ``gzip.open``), and ``jsonlog``: a foreign system's
JSON-lines log of the same rows (each a record of its own keys, a timestamp among them, the
state by its variables), read through a mapping (``--mapping``), its reference msgspec decoding
each line into Python values; ``statelog``: a controller's CSV log of the same moves, one state
a line and no next state (a row's next state is the next row's; the state each episode ends in
written as a row of its own), its episodes named by text (``run-17``), its reference the csv
module. Each measurement runs in a fresh
subprocess so that its peak resident memory (``VmHWM``, interpreter included) is its own;
each figure is the best of R runs. The machine may be shared: the ratio to the reference,
measured in the same run, is the figure that survives load (the load average is printed), and
``--clock cpu`` counts the process's CPU time instead of the wall clock.
Targets: mine >= 600,000 rows/s end to end (reading, mining, writing options.yaml) on every JSONL
layout, >= 500,000 on CSV, peak memory < 100 MB.

``--stdin`` times the command line instead, the way a user runs it: ``autocop mine FILE -q``
against ``cat FILE | autocop mine - -q`` (standard input, its format told by its first bytes,
hashed as it is read; docs/traces.md, "Standard input"), each the CLI's ``main()`` in a fresh
process, timed from before its import; the two options files must be the same bytes but for
the input's name.

``--baseline CHECKOUT`` also parses and mines each file with another version of autocop (a
checkout, imported through ``PYTHONPATH``) in the same run. The targets were set beside the
figures of autocop at 2fe3c34 on the machine they were set on (``TARGETS_MACHINE``: rows/s of
parsing alone); with that checkout as the baseline, its parse rate here over its rate there is
this machine's speed on that work, and the table prints each target at that speed
("target here"), beside what the current version mines.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from operator import itemgetter
from pathlib import Path

LAYOUTS = ("compact", "default", "reordered", "explicit", "csv", "jsonl.gz", "csv.gz", "jsonlog", "statelog")
JSON_LOG_MAPPING = ("state: [speed, lane, prox]\naction: cmd\nnext_state: [next_speed, next_lane, next_prox]\n"
                    "reward: gain\ndone: end\nt: tick\nepisode: run\n")
STATE_LOG_MAPPING = "state: [speed, lane, prox]\naction: cmd\nreward: gain\nt: tick\nepisode: run\n"
TARGETS = {"compact": 600_000, "default": 600_000, "reordered": 600_000, "explicit": 600_000, "csv": 500_000}
# Rows/s of parsing 1M rows with autocop at 2fe3c34 on the machine the targets were set on
# (the issue that set them; it did not measure the explicit layout).
TARGETS_MACHINE = {"compact": 1_040_000, "default": 180_000, "reordered": 206_000, "csv": 387_000}


def child(task: str, trace: str, out: str) -> None:
    """One measurement, in this (fresh) process: prints rows, seconds and peak memory as JSON."""
    extra: dict = {}
    mapping = mapping_of(trace)
    start, cpu_start = time.perf_counter(), time.process_time()
    if task == "mine":
        from autocop_cli.mining import mine_trace

        option_set = mine_trace(trace, out, on_warning=lambda message: None, mapping=mapping,
                                sim=None if mapping is None else "driving")  # (a log names no goal)
        rows = None
        extra = {"options": option_set.option_count, "states": len(option_set.states)}
    elif task == "parse":
        from autocop_cli.traces import read_trace

        _, batches = read_trace(trace, on_warning=lambda message: None, mapping=mapping)
        rows = sum(len(batch) for batch in batches)
    elif task in ("cli", "cli-stdin"):  # the command line, as main() runs it
        from autocop_cli.cli import main

        sys.argv = ["autocop", "mine", "-" if task == "cli-stdin" else trace, "-o", out, "-q"]
        try:
            main()
        except SystemExit as stop:
            assert not stop.code, stop.code
        rows = None
    else:
        rows = reference(trace)
    wall, cpu = time.perf_counter() - start, time.process_time() - cpu_start
    print(json.dumps({"rows": rows, "wall": wall, "cpu": cpu, "peak_mb": own_peak_mb(), **extra}))


def mapping_of(trace: str | Path) -> str | None:
    """The mapping a ``jsonlog`` trace is read through (written beside it), else None."""
    mapping = Path(trace).with_suffix(".map.yaml")
    return str(mapping) if mapping.exists() else None


def own_peak_mb() -> float:
    """This process's peak resident memory since it started, in MB: Linux's ``VmHWM``, since its
    ``ru_maxrss`` is at least the parent's peak at the ``exec`` (the parent that recorded the
    trace); elsewhere ``ru_maxrss``."""
    try:
        with open("/proc/self/status") as status:
            return next(int(line.split()[1]) for line in status if line.startswith("VmHWM:")) / 1024
    except (OSError, StopIteration):
        return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def reference(trace: str) -> int:
    """The same file's rows through the parser alone: the csv module, or msgspec decoding each
    JSONL line into a Struct of the row's fields."""
    import gzip

    compressed = trace.endswith(".gz")
    if trace.removesuffix(".gz").endswith(".csv"):
        import csv

        with (gzip.open(trace, "rt", encoding="utf-8", newline="") if compressed
              else open(trace, encoding="utf-8", newline="")) as handle:
            handle.readline()
            if mapping_of(trace) is None:  # autocop's CSV: its header line, then the column names
                handle.readline()
            return sum(1 for _ in csv.reader(handle))
    import msgspec

    if mapping_of(trace) is not None:  # a foreign log: no header, its records decoded as they are
        with open(trace, "rb") as handle:
            return sum(len(list(map(msgspec.json.decode, block.split(b"\n")[:-1])))
                       for block in iter(lambda: handle.read(1 << 20) + handle.readline(), b""))

    class Row(msgspec.Struct):
        t: int
        episode: int
        state: tuple
        action: str
        reward: float
        next_state: tuple
        done: bool
        source: str = "atomic"
        event: str | None = None
        ticks: int = 1

    decode = msgspec.json.Decoder(Row).decode
    rows = 0
    with gzip.open(trace, "rb") if compressed else open(trace, "rb") as handle:
        handle.readline()
        while block := handle.read(1 << 20) + handle.readline():
            lines = block.split(b"\n")
            lines.pop()
            rows += len(list(map(decode, lines)))
    return rows


def measure(task: str, trace: Path, repeats: int, clock: str, checkout: str | None = None) -> dict:
    """The best of ``repeats`` fresh processes doing ``task`` on ``trace``, with the autocop of
    ``checkout`` when given (else this one)."""
    env = None if checkout is None else {**os.environ, "PYTHONPATH": os.path.abspath(checkout)}
    best = None
    for _ in range(repeats):
        result = subprocess.run(
            [sys.executable, __file__, "--child", task, str(trace), str(trace.with_name(trace.name + ".options.yaml"))],
            capture_output=True, text=True, check=True, env=env,
        )
        figures = json.loads(result.stdout)
        figures["seconds"] = figures[clock]
        if best is None or figures["seconds"] < best["seconds"]:
            best = figures
    return best


def command_line(trace: Path, piped: bool, clock: str) -> dict:
    """One run of ``autocop mine TRACE`` (``piped``: ``cat TRACE | autocop mine -``) in a fresh
    process (``child``): its figures, and the options file it wrote."""
    out = trace.with_name(trace.name + ".options.yaml")
    cat = subprocess.Popen(["cat", str(trace)], stdout=subprocess.PIPE) if piped else None
    task = "cli-stdin" if piped else "cli"
    result = subprocess.run([sys.executable, __file__, "--child", task, str(trace), str(out)],
                            stdin=cat.stdout if cat else subprocess.DEVNULL, capture_output=True,
                            text=True, check=True)
    if cat:
        cat.stdout.close()
        cat.wait()
    figures = json.loads(result.stdout)
    figures["seconds"] = figures[clock]
    figures["options"] = out.read_text()
    out.unlink()
    return figures


def rewrite(source: Path, target: Path, layout: str) -> None:
    """``source`` (autocop's compact JSONL) row for row in another JSONL layout."""
    defaults = {"source": "atomic", "event": None, "ticks": 1}
    with open(source, encoding="utf-8") as lines, open(target, "w", encoding="utf-8") as out:
        header = next(lines)
        if layout == "jsonlog":
            target.with_suffix(".map.yaml").write_text(JSON_LOG_MAPPING)
        else:
            out.write(header)
        for line in lines:
            row = json.loads(line)
            if layout == "jsonlog":  # as a system's own logger might write it
                (speed, lane, prox), (next_speed, next_lane, next_prox) = row["state"], row["next_state"]
                row = {"ts": f"2026-12-25T08:{row['t'] // 60 % 60:02d}:{row['t'] % 60:02d}.{row['t']:06d}",
                       "run": row["episode"], "tick": row["t"], "speed": speed, "lane": lane, "prox": prox,
                       "cmd": row["action"], "gain": row["reward"], "next_speed": next_speed,
                       "next_lane": next_lane, "next_prox": next_prox, "end": row["done"]}
            elif layout == "reordered":
                row = dict(reversed(row.items()))
            elif layout == "explicit":
                row = {**row, **{k: row.get(k, v) for k, v in defaults.items()}}
            out.write(json.dumps(row) + "\n")


def state_log(source: Path, target: Path) -> None:
    """``source`` (autocop's compact JSONL) as a controller's CSV log: the state acted in, the
    action and its reward, a line each, then the state its episode ended in (action ``stop``)."""
    target.with_suffix(".map.yaml").write_text(STATE_LOG_MAPPING)
    with open(source, encoding="utf-8") as lines, open(target, "w", encoding="utf-8") as out:
        next(lines)
        out.write("ts,run,tick,speed,lane,prox,cmd,gain\n")
        ended = None  # the last row's episode, tick and next state
        for line in lines:
            row = json.loads(line)
            if ended is not None and ended[0] != row["episode"]:
                out.write(f"-,run-{ended[0]},{ended[1]},{','.join(map(str, ended[2]))},stop,0\n")
            out.write(f"08:{row['t'] // 60 % 60:02d}:{row['t'] % 60:02d},run-{row['episode']},{2 * row['t']},"
                      f"{','.join(map(str, row['state']))},{row['action']},{row['reward']}\n")
            ended = (row["episode"], 2 * row["t"] + 1, row["next_state"])
        out.write(f"-,run-{ended[0]},{ended[1]},{','.join(map(str, ended[2]))},stop,0\n")


def compressed(trace: Path, keep: bool = False) -> Path:
    """``trace`` gzip-compressed beside it, at the default level of the gzip command (6)."""
    import gzip
    import shutil

    target = trace.with_name(trace.name + ".gz")
    with open(trace, "rb") as plain, gzip.open(target, "wb", compresslevel=6) as packed:
        shutil.copyfileobj(plain, packed)
    if not keep:
        trace.unlink()
    return target


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", type=int, default=1_000_000, help="trace length")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--layouts", default=",".join(LAYOUTS), help=f"comma-separated, of {', '.join(LAYOUTS)}")
    parser.add_argument("--clock", choices=("wall", "cpu"), default="wall",
                        help="seconds of wall-clock time, or of the process's CPU time (on a loaded machine)")
    parser.add_argument("--baseline", metavar="CHECKOUT",
                        help="also parse and mine with the autocop of this checkout (2fe3c34: the targets at this machine's speed)")
    parser.add_argument("--stdin", action="store_true",
                        help="time `autocop mine FILE` against `cat FILE | autocop mine -` instead")
    parser.add_argument("--child", nargs=3, metavar=("TASK", "TRACE", "OUT"), help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        child(*args.child)
        return
    from autocop_cli.fileio import sha256_file
    from autocop_cli.record import record

    n = args.rows
    print(f"{n:,} rows, best of {args.repeats}, {args.clock} time; load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    if args.stdin:
        print(f"{'layout':>9}  {'mine FILE rows/s':>16}  {'cat FILE | mine - rows/s':>24}  "
              f"{'stdin/file':>10}  {'peak (file)':>11}  {'peak (stdin)':>12}")
    else:
        print(f"{'layout':>9}  {'reference':>9}  {'parse rows/s':>12}  {'mine rows/s':>11}  "
              f"{'mine/ref':>8}  {'parse peak':>10}  {'mine peak':>9}  options")
    calibrated = []
    with tempfile.TemporaryDirectory() as tmp:
        compact = Path(tmp) / "compact.jsonl"
        record("driving", compact, steps=n, seed=0)
        for layout in args.layouts.split(","):
            if layout == "compact":
                trace = compact
            elif layout in ("csv", "csv.gz"):
                trace = Path(tmp) / "trace.csv"
                record("driving", trace, steps=n, seed=0)
                if layout == "csv.gz":
                    trace = compressed(trace)
            elif layout == "jsonl.gz":
                trace = compressed(compact, keep=True)
            elif layout == "statelog":
                trace = Path(tmp) / "statelog.csv"
                state_log(compact, trace)
            else:
                trace = Path(tmp) / f"{layout}.jsonl"
                rewrite(compact, trace, layout)
            if args.stdin:  # the two in turn, so that a change of the machine's load hits both
                runs = [[command_line(trace, piped, args.clock) for piped in (False, True)]
                        for _ in range(args.repeats)]
                named, piped = (min(column, key=itemgetter("seconds")) for column in zip(*runs))
                digest = f'"sha256":"{sha256_file(trace)}"'
                as_named = named["options"].replace(f'"file":"{trace.name}",{digest}',
                                                    f'"file":"<stdin>",{digest}')
                assert {run[0]["options"] for run in runs} == {named["options"]}, layout
                assert {run[1]["options"] for run in runs} == {as_named}, layout
                file_rate, stdin_rate = n / named["seconds"], n / piped["seconds"]
                print(f"{layout:>9}  {file_rate:>16,.0f}  {stdin_rate:>24,.0f}  "
                      f"{stdin_rate / file_rate:>10.2f}  {named['peak_mb']:>9.1f}MB  "
                      f"{piped['peak_mb']:>10.1f}MB")
                if trace != compact:
                    trace.unlink()
                continue
            ref = measure("reference", trace, args.repeats, args.clock)
            parse = measure("parse", trace, args.repeats, args.clock)
            # (a log of states has a line more than its moves an episode, and a header row alone)
            assert parse["rows"] == n and ref["rows"] == (n if layout != "statelog" else ref["rows"]), (ref, parse)
            mined = measure("mine", trace, args.repeats, args.clock)
            ref_rate, parse_rate, mine_rate = n / ref["seconds"], n / parse["seconds"], n / mined["seconds"]
            print(
                f"{layout:>9}  {ref_rate:>9,.0f}  {parse_rate:>12,.0f}  {mine_rate:>11,.0f}  {mine_rate / ref_rate:>8.2f}  "
                f"{parse['peak_mb']:>8.1f}MB  {mined['peak_mb']:>7.1f}MB  {mined['options']} in {mined['states']} states"
            )
            if args.baseline:
                old_parse = measure("parse", trace, args.repeats, args.clock, args.baseline)
                old_mine = measure("mine", trace, args.repeats, args.clock, args.baseline)
                calibrated.append((layout, n / old_parse["seconds"], n / old_mine["seconds"], mine_rate))
            if trace != compact:
                trace.unlink()
    if calibrated:
        print(f"\nbaseline {args.baseline} in the same run; 'target here' = target x baseline parse here / "
              "baseline parse on the targets' machine")
        print(f"{'layout':>9}  {'baseline parse':>14}  {'baseline mine':>13}  {'mine now':>9}  {'now/baseline':>12}  "
              f"{'machine speed':>13}  {'target here':>11}  {'now/target here':>15}")
        for layout, old_parse_rate, old_mine_rate, mine_rate in calibrated:
            there = TARGETS_MACHINE.get(layout)
            speed = f"{old_parse_rate / there:>13.2f}" if there else f"{'-':>13}"
            target = f"{TARGETS[layout] * old_parse_rate / there:>11,.0f}" if there else f"{'-':>11}"
            versus = f"{mine_rate / (TARGETS[layout] * old_parse_rate / there):>15.2f}" if there else f"{'-':>15}"
            print(f"{layout:>9}  {old_parse_rate:>14,.0f}  {old_mine_rate:>13,.0f}  {mine_rate:>9,.0f}  "
                  f"{mine_rate / old_mine_rate:>12.2f}  {speed}  {target}  {versus}")
    print(f"load average at the end {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    main()
