"""What loading a folder of many adaptations costs, this checkout against another one.

    python benchmarks/loading.py DIR [--baseline CHECKOUT] [--turns 3] [--callgrind]

DIR is a grid-walk folder that ``benchmarks/generation_scale.py --keep KEEP`` leaves
(``KEEP/grid150``: 18,000 modules in ``py/``). Each turn runs ``autocop run --adaptations .
--decisions 1`` in DIR (the loading: the manifest check, reading, compiling, executing and
installing every module, and one decision) as its own process, with this checkout's autocop
and, with ``--baseline``, with the one in CHECKOUT (a tree of another commit: ``git archive
COMMIT | tar -x -C CHECKOUT``), alternated; both have their bytecode compiled first. It prints
the CPU seconds of each process (``os.wait4``), the best of each, and their ratio. With
``--callgrind`` each is run once under valgrind's callgrind instead, which counts instructions
(the same for the same inputs, whatever the machine's load): the process's total, the saving a
module, and the share of CPython's ``compile`` (inclusive, from ``callgrind_annotate
--inclusive=yes``).
"""

from __future__ import annotations

import argparse
import compileall
import os
import re
import subprocess
import sys
import sysconfig
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
COMMAND = ["run", "--adaptations", ".", "--sim", "gridwalk:GridWalk", "--decisions", "1", "-q"]


def load_once(folder: Path, checkout: Path | None, wrapper: tuple[str, ...] = ()) -> float:
    """CPU seconds of one ``run --decisions 1`` in ``folder``, with the autocop of ``checkout``
    (None: this one), run under ``wrapper`` (valgrind's command line, or nothing). Another
    checkout is put first on the path without the site hooks (this one's editable install would
    win), this environment's packages after it."""
    if checkout is None:
        argv, env = [sys.executable, "-m", "autocop_cli", *COMMAND], dict(os.environ)
    else:
        argv = [sys.executable, "-S", "-m", "autocop_cli", *COMMAND]
        env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(checkout), sysconfig.get_paths()["purelib"]])}
    process = subprocess.Popen([*wrapper, *argv], cwd=folder, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(process.pid, 0)
    errors = process.stderr.read().decode()
    process.stderr.close()
    if os.waitstatus_to_exitcode(status) != 0:
        raise SystemExit(f"autocop run failed in {folder}:\n{errors}")
    return usage.ru_utime + usage.ru_stime


def instructions(folder: Path, checkout: Path | None, scratch: Path) -> tuple[int, int]:
    """Instructions of one ``run --decisions 1`` under callgrind, and those spent inside
    CPython's ``compile`` builtin (inclusive)."""
    out_file = scratch / f"callgrind.{os.getpid()}.{'baseline' if checkout else 'this'}"
    load_once(folder, checkout, ("valgrind", "--tool=callgrind", f"--callgrind-out-file={out_file}"))
    annotated = subprocess.run(["callgrind_annotate", "--inclusive=yes", str(out_file)],
                               capture_output=True, text=True, check=True).stdout
    total = int(re.search(r"^\s*([\d,]+) \(100\.0+%\)\s+PROGRAM TOTALS", annotated, re.M).group(1).replace(",", ""))
    found = re.search(r"^\s*([\d,]+) \([\d.]+%\)\s+\S*bltinmodule\.c:builtin_compile\b", annotated, re.M)
    return total, int(found.group(1).replace(",", "")) if found else 0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("folder", type=Path, help="a grid-walk folder of generation_scale.py --keep")
    parser.add_argument("--baseline", type=Path, help="a tree of another commit, timed in turn with this one")
    parser.add_argument("--turns", type=int, default=3)
    parser.add_argument("--callgrind", action="store_true", help="count instructions once each, under valgrind")
    options = parser.parse_args()
    folder = options.folder.resolve()
    modules = len(list((folder / "py").glob("context_*.py")))
    trees = {"this checkout": None}
    if options.baseline is not None:
        trees["baseline"] = options.baseline.resolve()
    for tree in trees.values():
        compileall.compile_dir((tree or ROOT) / "autocop_cli", quiet=1)
    print(f"python {sys.version.split()[0]}, {modules} modules, load average "
          f"{' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    if options.callgrind:
        with tempfile.TemporaryDirectory(prefix="autocop-loading-") as scratch:
            counted = {label: instructions(folder, tree, Path(scratch)) for label, tree in trees.items()}
        for label, (total, compiling) in counted.items():
            print(f"  {label:<14} run --decisions 1: {total / 1e6:,.0f} million instructions, "
                  f"{compiling / total:.0%} of them in compile")
        if "baseline" in counted:
            saved = counted["baseline"][0] - counted["this checkout"][0]
            print(f"  saved: {saved / 1e6:,.0f} million instructions, {saved / modules:,.0f} a module")
        return
    seconds: dict[str, list[float]] = {label: [] for label in trees}
    for turn in range(options.turns):
        for label, tree in (reversed(trees.items()) if turn % 2 else trees.items()):
            seconds[label].append(load_once(folder, tree))
    for label, values in seconds.items():
        print(f"  {label:<14} run --decisions 1: best {min(values):.2f} s CPU ({min(values) / modules * 1000:.3f} ms "
              f"a module), all {', '.join(f'{v:.2f}' for v in values)}")
    if "baseline" in seconds:
        print(f"  this checkout / baseline: {min(seconds['this checkout']) / min(seconds['baseline']):.2f}")
    print(f"load average at the end {' '.join(f'{x:.2f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main()
