"""What many adaptations cost: a class of your own with tens of thousands of states, through
the whole pipeline.

    python benchmarks/generation_scale.py [--sizes 48,88,150] [--decisions N] [--keep DIR]

The system is a grid walk of SIZE x SIZE cells written into a scratch folder as a user's own
class (``--sim gridwalk:GridWalk``): states ``(row, col)``, four moves, a waypoint (the goal
event, reward 10) every 4 cells, -1 a tick elsewhere, a start cell drawn from its own seeded
``random.Random``, episodes capped with ``--max-ticks``. Each size runs the commands a user runs:

    record --episodes 0.9*SIZE^2 --max-ticks 20, mine --max-len 4,
    learn --select best-option --gate-rollouts 0 --episodes 8/3*SIZE^2 --max-ticks 10,
    generate --lang py, generate --lang js, run --decisions 1, run --decisions N
    evaluate --seeds 2 --decisions 2000

each as its own process (``python -m autocop_cli``, bytecode compiled first as a pip install
has it), and prints per stage the wall time, the CPU time and the peak memory of that process
(``os.wait4``), the generated files and their bytes, and per adaptation the CPU of generate and
of loading (``run --decisions 1``): a cost per adaptation that stays flat from size to size is
linear. Then, in this process and in CPU time (a single short process's figures vary by more
than the effects on a shared machine): one check of the unchanged folder
(``AdaptationRuntime.refresh``) and ``run``'s control loop over N decisions (``--decisions``),
per decision and per tick, with the folder checked every 500 decisions (``--check-every 500``),
every 500 paced (the default: a check waits twenty times the last one's cost) and never; and
one ``run_adaptation`` cycling through 1,000 of the adaptations, then through all of them (the
same calls and instructions, on a working set that no longer fits the CPU's caches). The
default sizes give about 1,800, 6,200 and 18,100 adaptations.
"""

from __future__ import annotations

import argparse
import compileall
import math
import os
import random
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

GRIDWALK = '''\
"""A grid walk of size x size cells, states (row, col), a waypoint every `spacing` cells."""
import random
from types import MappingProxyType

NO_INFO = MappingProxyType({})
WAYPOINT = MappingProxyType({"goal_event": "waypoint"})
MOVES = {"up": (-1, 0), "down": (1, 0), "left": (0, -1), "right": (0, 1)}


class GridWalk:
    actions = ["up", "down", "left", "right"]
    episodic = True
    deterministic = True

    def __init__(self, size=150, spacing=4):
        self.size, self.spacing = size, spacing
        self.rng = random.Random(0)
        self.pos = (0, 0)

    @property
    def metrics(self):
        return {}

    def reset(self, seed=None, state=None):
        if seed is not None:
            self.rng = random.Random(seed)
        if state is not None:
            self.pos = (int(state[0]), int(state[1]))
        else:
            self.pos = (self.rng.randrange(self.size), self.rng.randrange(self.size))
        return self.pos, NO_INFO

    def _waypoint(self, state):
        return state[0] % self.spacing == 0 and state[1] % self.spacing == 0

    def step(self, action):
        action = self.actions[action] if isinstance(action, int) else action
        dr, dc = MOVES[action]
        self.pos = (min(self.size - 1, max(0, self.pos[0] + dr)), min(self.size - 1, max(0, self.pos[1] + dc)))
        if self._waypoint(self.pos):
            return self.pos, 10.0, False, False, WAYPOINT
        return self.pos, -1.0, False, False, NO_INFO

    def goal_states(self):
        return []

    def is_goal(self, state):
        return False

    def goal_event(self, state, action_name, next_state):
        return "waypoint" if self._waypoint(next_state) else None

    def describe(self):
        return {"sim": "gridwalk:GridWalk", "params": {"size": self.size, "spacing": self.spacing}}
'''

SIM = ["--sim", "gridwalk:GridWalk"]


def command(folder: Path, args: list[str]) -> dict[str, float]:
    """Run ``autocop ARGS`` in ``folder``: wall seconds, CPU seconds and peak memory (MiB) of
    that process."""
    start = time.perf_counter()
    process = subprocess.Popen([sys.executable, "-m", "autocop_cli", *args, "-q"], cwd=folder,
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(process.pid, 0)
    wall = time.perf_counter() - start
    process.returncode = os.waitstatus_to_exitcode(status)
    errors = process.stderr.read().decode()
    process.stderr.close()
    if process.returncode != 0:
        raise SystemExit(f"autocop {' '.join(args)} failed in {folder}:\n{errors}")
    return {"wall": wall, "cpu": usage.ru_utime + usage.ru_stime, "peak": usage.ru_maxrss / 1024}


def folder_size(folder: Path) -> tuple[int, int]:
    files = [p for p in folder.iterdir() if p.is_file()]
    return len(files), sum(p.stat().st_size for p in files)


LOOPS = {"checked": 500, "paced": None, "unchecked": 0}  # label -> run's check_every


def in_process(folder: Path, decisions: int, repeats: int = 3) -> dict[str, float]:
    """In this process, in CPU time (best of ``repeats``, interleaved): one check of the
    unchanged folder (``AdaptationRuntime.refresh``), and ``run``'s control loop per decision
    and per tick with the folder checked every 500 decisions, every 500 paced (the default) and
    never."""
    sys.path.insert(0, str(folder))
    try:
        from autocop_cli.agent import load_qtable
        from autocop_cli.runtime import AdaptationRuntime
        from autocop_cli.runtime.actuator import make_agent
        from autocop_cli.runtime.control import atomic_policy, control, episode_cap, make_system
        from autocop_cli.sims import import_class

        import_class("gridwalk:GridWalk")
        table = load_qtable(folder / "qtable.json")
        system = make_system("gridwalk:GridWalk", table, None, "final")
        env = system.env
        agent = make_agent(env)
        runtime = AdaptationRuntime(folder / "py", agent)
        cap = episode_cap(env, table, None)
        best = {"check": math.inf, **{label: math.inf for label in LOOPS}}
        ticks = 0
        for _ in range(repeats):
            start = time.process_time()
            assert runtime.refresh() == []
            best["check"] = min(best["check"], time.process_time() - start)
            for label, every in LOOPS.items():
                policy = atomic_policy(env, table, 0, system.exploit)
                start = time.process_time()
                result = control(env, policy, runtime, decisions=decisions, seed=0, check_every=every, max_ticks=cap)
                best[label] = min(best[label], time.process_time() - start)
                ticks = result.ticks
        cycled = working_set(runtime, agent, repeats)
        runtime.close()
        return {"ticks": ticks, **best, **cycled}
    finally:
        sys.path.remove(str(folder))
        sys.modules.pop("gridwalk", None)


FEW = 1000  # adaptations cycled through, against all of them


def working_set(runtime, agent, repeats: int) -> dict[str, float]:
    """CPU seconds of one ``run_adaptation`` (the control loop's way to run one), best of
    ``repeats``: cycling through FEW adaptations of the folder (a seeded sample), and through
    all of them, as many calls each. Each call starts from its adaptation's state
    (``agent.reset(state=...)``, whose cost, measured alone on the same states, is taken off)."""
    from autocop_cli.runtime.control import run_adaptation

    everything = list(runtime.adaptations.values())
    random.Random(0).shuffle(everything)
    orders = {"few": everything[:FEW] * max(1, len(everything) // FEW), "all": everything}
    best = {label: math.inf for label in orders}
    for _ in range(repeats):
        for label, order in orders.items():
            start = time.process_time()
            for loaded in order:
                agent.reset(state=loaded.state)
                agent.begin_decision()
                run_adaptation(loaded, agent)
            middle = time.process_time()
            for loaded in order:
                agent.reset(state=loaded.state)
                agent.begin_decision()
            resets = time.process_time() - middle
            best[label] = min(best[label], (middle - start - resets) / len(order))
    return best


def one_size(work: Path, size: int, decisions: int) -> None:
    folder = work / f"grid{size}"
    folder.mkdir()
    (folder / "gridwalk.py").write_text(GRIDWALK)
    (folder / "config.yaml").write_text(f"size: {size}\nspacing: 4\n")
    states = size * size
    stages = {
        "record": ["record", *SIM, "--config", "config.yaml", "--episodes", str(states * 9 // 10),
                   "--max-ticks", "20", "-o", "trace.jsonl", "--qtable-out", "atomic.json"],
        "mine": ["mine", "trace.jsonl", *SIM, "--max-len", "4"],
        "learn": ["learn", "options.yaml", *SIM, "--start-from", "atomic.json", "--select", "best-option",
                  "--episodes", str(states * 8 // 3), "--max-ticks", "10", "--gate-rollouts", "0"],
        "generate py": ["generate", "adaptations.yaml", "--lang", "py", *SIM],
        "generate js": ["generate", "adaptations.yaml", "--lang", "js", *SIM],
        "run 1": ["run", "--adaptations", ".", *SIM, "--decisions", "1"],
        "evaluate": ["evaluate", "--adaptations", ".", *SIM, "--seeds", "2", "--decisions", "2000",
                     "--json", "evaluation.json"],
    }
    figures = {name: command(folder, args) for name, args in stages.items()}
    adaptations = (folder / "adaptations.yaml").read_text().count('"context"')
    print(f"\nsize {size}x{size} ({states} states): {adaptations} adaptations")
    print(f"  {'stage':<24} {'wall s':>8} {'cpu s':>8} {'peak MiB':>9}")
    for name, figure in figures.items():
        print(f"  {name:<24} {figure['wall']:8.2f} {figure['cpu']:8.2f} {figure['peak']:9.0f}")
    for lang in ("py", "js"):
        files, size_bytes = folder_size(folder / lang)
        print(f"  {lang}/: {files} files, {size_bytes / 2**20:.1f} MiB")
    per = 1000 / adaptations
    print(f"  per adaptation (CPU ms): generate py {figures['generate py']['cpu'] * per:.2f}, "
          f"generate js {figures['generate js']['cpu'] * per:.2f}, load (run 1) {figures['run 1']['cpu'] * per:.2f}")
    loop = in_process(folder, decisions)
    for label, what in (("checked", "folder checked every 500 decisions"),
                        ("paced", "every 500 paced (the default)"), ("unchecked", "never checked")):
        print(f"  run's loop, {what}: {loop[label] / decisions * 1e6:.1f} us CPU per decision, "
              f"{loop[label] / loop['ticks'] * 1e6:.1f} us per tick ({decisions} decisions, {loop['ticks']} ticks)")
    print(f"  run_adaptation: {loop['few'] * 1e6:.1f} us CPU cycling through {min(FEW, adaptations)} of the "
          f"adaptations, {loop['all'] * 1e6:.1f} us through all {adaptations} (ratio {loop['all'] / loop['few']:.2f})")
    print(f"  one check of the unchanged folder: {loop['check'] * 1000:.1f} ms CPU "
          f"({loop['check'] / adaptations * 1e6:.1f} us per module; every 500 decisions: "
          f"{loop['check'] / 500 * 1e6:.1f} us per decision)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--sizes", default="48,88,150", help="grid sides, comma-separated")
    parser.add_argument("--decisions", type=int, default=20000, help="decisions of the in-process runs")
    parser.add_argument("--keep", type=Path, help="build in this (new) folder and keep it")
    options = parser.parse_args()
    compileall.compile_dir(ROOT / "autocop_cli", quiet=1)
    print(f"python {sys.version.split()[0]}, load average {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    if options.keep is not None:
        options.keep.mkdir(parents=True)
        work_folder = options.keep
    else:
        scratch = tempfile.TemporaryDirectory(prefix="autocop-scale-")
        work_folder = Path(scratch.name)
    for size in (int(s) for s in options.sizes.split(",")):
        one_size(work_folder, size, options.decisions)
    print(f"\nload average at the end {' '.join(f'{x:.2f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main()
