"""Why one adaptation costs more among many: instructions and cache misses of ``run_adaptation``.

    python benchmarks/adaptation_working_set.py DIR [--few 1000] [--calls 18000]

DIR is a grid-walk folder that ``benchmarks/generation_scale.py --keep KEEP`` leaves
(``KEEP/grid150``: its ``py/`` modules, ``qtable.json`` and ``gridwalk.py``). With every module
of the folder installed, the same number of ``run_adaptation`` calls (the control loop's way to
run one: activate, ``option()``, deactivate), each from its adaptation's state, is counted
twice under valgrind's callgrind with its cache simulation (the last level set to this
machine's L3, 8 MiB, 16 ways, ``--ll``): cycling through ``--few`` adaptations (a seeded
sample), and through ``--calls`` distinct ones, after one round of each that warms the
simulated cache. Only the calls are simulated and counted (the loading is not: client
requests start the simulation and zero the counts, from a helper this script compiles with gcc
against valgrind's headers). It prints, per call, the instructions, the first-level data cache
misses and the last-level misses (what goes to memory) of each. Equal instructions with more
misses: the cost that grows is the memory the adaptations' own objects take, not work the
runtime does per installed adaptation. Each run takes minutes (the loading of 18,000 modules
runs under valgrind, not simulated).
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
from pathlib import Path

HELPER = r"""
#include <valgrind/callgrind.h>
void simulate(void) { CALLGRIND_START_INSTRUMENTATION; }
void count_from_here(void) { CALLGRIND_ZERO_STATS; }
void stop(void) { CALLGRIND_STOP_INSTRUMENTATION; }
"""


def counted_calls(folder: Path, distinct: int, calls: int, helper: Path) -> None:
    """Under callgrind: install the folder, warm ``distinct`` adaptations up, count ``calls``
    calls of ``run_adaptation`` cycling through them."""
    import ctypes
    import random

    counter = ctypes.CDLL(str(helper))
    sys.path.insert(0, str(folder))
    from autocop_cli.agent import load_qtable
    from autocop_cli.runtime import AdaptationRuntime
    from autocop_cli.runtime.actuator import make_agent
    from autocop_cli.runtime.control import make_system, run_adaptation
    from autocop_cli.sims import import_class

    import_class("gridwalk:GridWalk")
    env = make_system("gridwalk:GridWalk", load_qtable(folder / "qtable.json"), None, "final").env
    agent = make_agent(env)
    runtime = AdaptationRuntime(folder / "py", agent)
    everything = list(runtime.adaptations.values())
    random.Random(0).shuffle(everything)
    chosen = everything[:distinct]
    order = (chosen * (calls // len(chosen) + 1))[:calls]

    def cycle(adaptations: list) -> None:
        for loaded in adaptations:
            agent.reset(state=loaded.state)
            agent.begin_decision()
            run_adaptation(loaded, agent)

    cycle(chosen)  # every chain resolved, every path taken once
    counter.simulate()  # (from here the cache is simulated: warm it with the adaptations' own lines)
    cycle(chosen)
    counter.count_from_here()
    cycle(order)
    counter.stop()
    runtime.close()


def totals(out_file: Path) -> dict[str, int]:
    """The event totals of a callgrind output file."""
    events, summary = [], []
    for line in out_file.read_text().splitlines():
        if line.startswith("events:"):
            events = line.split()[1:]
        elif line.startswith(("summary:", "totals:")):
            summary = [int(value) for value in line.split()[1:]]
    return dict(zip(events, summary))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("folder", type=Path, help="a grid-walk folder of generation_scale.py --keep")
    parser.add_argument("--few", type=int, default=1000, help="adaptations cycled through, against --calls")
    parser.add_argument("--calls", type=int, default=18000, help="calls counted (and distinct adaptations)")
    parser.add_argument("--ll", default="8388608,16,64", help="valgrind's --LL: size, ways, line bytes")
    parser.add_argument("--counted", nargs=2, metavar=("DISTINCT", "HELPER"), help=argparse.SUPPRESS)
    options = parser.parse_args()
    folder = options.folder.resolve()
    if options.counted:  # (the process valgrind runs)
        counted_calls(folder, int(options.counted[0]), options.calls, Path(options.counted[1]))
        return
    print(f"python {sys.version.split()[0]}, load average {' '.join(f'{x:.2f}' for x in os.getloadavg())} "
          "(callgrind counts do not depend on it)")
    with tempfile.TemporaryDirectory(prefix="autocop-working-set-") as scratch:
        helper = Path(scratch) / "count.so"
        (Path(scratch) / "count.c").write_text(HELPER)
        subprocess.run(["gcc", "-O2", "-shared", "-fPIC", "-o", str(helper), str(Path(scratch) / "count.c")], check=True)
        for distinct in (options.few, options.calls):
            out_file = Path(scratch) / f"callgrind.{distinct}"
            subprocess.run(
                ["valgrind", "--tool=callgrind", "--cache-sim=yes", f"--LL={options.ll}", "--instr-atstart=no",
                 f"--callgrind-out-file={out_file}",
                 sys.executable, __file__, str(folder), "--calls", str(options.calls), "--counted", str(distinct), str(helper)],
                check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
            )
            counts = totals(out_file)
            per_call = {event: counts.get(event, 0) / options.calls for event in ("Ir", "D1mr", "D1mw", "DLmr", "DLmw")}
            print(f"  {options.calls} calls cycling through {distinct:>6} adaptations: "
                  f"{per_call['Ir']:9,.0f} instructions, {per_call['D1mr'] + per_call['D1mw']:6.1f} first-level "
                  f"data misses, {per_call['DLmr'] + per_call['DLmw']:5.1f} last-level misses a call")
    print(f"load average at the end {' '.join(f'{x:.2f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main()
