"""What Node spends to ``require`` a folder of generated JavaScript adaptations, by kind of work.

    python benchmarks/node_require.py DIR [--repeats 3]

DIR is a folder that ``autocop generate --lang js`` wrote (``benchmarks/generation_scale.py
--keep KEEP`` leaves ``KEEP/grid150/js``). Node requires its ``index.js`` (the ``context-traits``
package from this checkout's ``node_modules``, as ``npm ci`` links it) with ``--cpu-prof``; the
profile's self time is summed by what the code is: compiling each file's module wrapper (V8's
parse of the file), reading the files, resolving and stat-ing them (``require``'s search), the
module loader's own bookkeeping, the generated modules' bodies and the libraries they call
(``new Context``, ``Trait``, the frozen steps), and the garbage collector. It prints the CPU
seconds of the whole process (best of ``--repeats``, ``os.wait4``), the share of each kind in
the profiled run, and the per-module cost.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import tempfile
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

# Node's own functions (self time) by the kind of work they do while `require` loads a file.
KINDS = {
    "compile (V8 parses each file's wrapper)": {"wrapSafe", "compileFunctionForCJSLoader", "compileFunction"},
    "read the files": {"readFileUtf8", "readFileSync", "tryStatSync", "openSync", "closeSync"},
    "resolve and stat": {"realpathSync", "internalModuleStat", "lstat", "Module._findPath", "resolve",
                         "Module._resolveFilename", "Module._resolveLookupPaths", "Module._nodeModulePaths",
                         "read", "readPackage", "readPackageScope", "getPackageScopeConfig", "normalizeString",
                         "tryFile", "tryExtensions", "toRealPath", "stat", "statSync", "toNamespacedPath",
                         "isAbsolute", "dirname", "getDefaultExtensions"},
    "module loader bookkeeping": {"Module._load", "Module", "Module.load", "Module._compile",
                                  "Module._extensions..js", "Module.require", "require", "updateChildren",
                                  "setOwnProperty", "getOptions", "makeRequireFunction", "wrapModuleLoad",
                                  "reportModuleToWatchMode", "getCjsConditions", "findLongestRegisteredExtension",
                                  "loadESMFromCJS", "get prototype"},
    "garbage collector": {"(garbage collector)"},
}


def profile(folder: Path, out: Path) -> tuple[float, dict[str, float]]:
    """CPU seconds of one `require` of the folder's index.js, and self milliseconds by kind."""
    script = f"require({json.dumps(str(folder / 'index.js'))})"
    env = {**os.environ, "NODE_PATH": str(ROOT / "node_modules")}
    process = subprocess.Popen(["node", "--cpu-prof", f"--cpu-prof-dir={out}", "-e", script], env=env)
    _, status, usage = os.wait4(process.pid, 0)
    if os.waitstatus_to_exitcode(status) != 0:
        raise SystemExit(f"node could not require {folder / 'index.js'}")
    (profile_file,) = out.iterdir()
    data = json.loads(profile_file.read_text())
    profile_file.unlink()
    spent: Counter[int] = Counter()
    for node_id, delta in zip(data["samples"], data["timeDeltas"]):
        spent[node_id] += delta
    kinds: Counter[str] = Counter()
    generated = str(folder)
    for node in data["nodes"]:
        frame = node["callFrame"]
        name, url = frame["functionName"], frame["url"]
        if url.startswith(("file://" + generated, generated)):
            kind = "the generated modules' bodies"
        elif "context-traits" in url or "/traits/" in url or "underscore" in url or url.endswith("/js/context-traits.js"):
            kind = "context-traits, traits, underscore (Context, Trait)"
        else:
            kind = next((k for k, names in KINDS.items() if name in names), "other (start-up, idle, the rest)")
        kinds[kind] += spent[node["id"]] / 1000
    return usage.ru_utime + usage.ru_stime, dict(kinds)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("folder", type=Path, help="a folder of generated JavaScript modules (its index.js)")
    parser.add_argument("--repeats", type=int, default=3)
    options = parser.parse_args()
    folder = options.folder.resolve()
    modules = len(list(folder.glob("context_*.js")))
    print(f"node {subprocess.run(['node', '--version'], capture_output=True, text=True).stdout.strip()}, "
          f"{modules} modules, load average {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    with tempfile.TemporaryDirectory(prefix="autocop-node-") as scratch:
        runs = [profile(folder, Path(scratch)) for _ in range(options.repeats)]
    cpu, kinds = min(runs, key=lambda run: run[0])
    total = sum(kinds.values())
    print(f"require index.js: {cpu:.2f} s CPU (best of {options.repeats}), {cpu / modules * 1000:.2f} ms a module")
    print(f"  that run's profile, {total / 1000:.2f} s sampled (wall clock: on a loaded machine it includes waiting):")
    for kind, ms in sorted(kinds.items(), key=lambda item: -item[1]):
        print(f"  {kind:<52} {ms / 1000:7.2f} s {ms / total:6.1%}  {ms / modules * 1000:6.0f} us a module")
    print(f"load average at the end {' '.join(f'{x:.2f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main()
