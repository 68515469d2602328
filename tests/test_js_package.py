"""The repository's package.json, as npm runs it on every Node.js the README supports (20+)."""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_npm_test_names_each_test_file_for_node_22_and_later(tmp_path: Path) -> None:
    # Node 20 runs the test files of a folder given to --test; Node 22 and later take each
    # argument as a file or a glob, and a folder fails as one test ("tests/js ... test failed").
    # So the script must hand node files only: run it as npm does (sh -c) with a stand-in node
    # that prints its arguments.
    script = json.loads((ROOT / "package.json").read_text(encoding="utf-8"))["scripts"]["test"]
    stand_in = tmp_path / "node"
    stand_in.write_text('#!/bin/sh\nfor word in "$@"; do echo "$word"; done\n', encoding="utf-8")
    stand_in.chmod(0o755)
    ran = subprocess.run(["sh", "-c", script], cwd=ROOT, capture_output=True, text=True, check=True,
                         env={**os.environ, "PATH": f"{tmp_path}{os.pathsep}{os.environ['PATH']}"})
    words = ran.stdout.split()
    assert words[0] == "--test"
    test_files = sorted(str(path.relative_to(ROOT)) for path in (ROOT / "tests" / "js").glob("*.test.js"))
    assert sorted(words[1:]) == test_files
