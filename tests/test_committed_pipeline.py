"""The committed ``generated/<sim>/`` folders are what the README's commands make of the
committed traces: mining and learning are reproducible byte for byte (the generated code itself
is checked by ``test_codegen_golden``)."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PIPELINE_FILES = ("options.yaml", "adaptations.yaml", "qtable.json")


def autocop(*args: str, cwd: Path) -> None:
    subprocess.run([sys.executable, "-m", "autocop_cli", *args], cwd=cwd, check=True, capture_output=True)


def documented_commands(sim: str) -> list[list[str]]:
    """The commands of the README's 'Committed adaptations' section, for one simulator."""
    readme = (ROOT / "README.md").read_text()
    section = readme.split("**Committed adaptations.**", 1)[1].split("```bash", 1)[1].split("```", 1)[0]
    return [line.split()[1:] for line in section.strip().splitlines() if f"/{sim}" in line]


@pytest.mark.parametrize("sim", ["driving", "warehouse"])
def test_the_documented_commands_remake_the_committed_folder(tmp_path, sim):
    commands = documented_commands(sim)
    assert [c[0] for c in commands] == ["mine", "learn", "generate", "generate"]
    (tmp_path / "traces").mkdir()
    for name in (f"{sim}.jsonl", f"{sim}.qtable.json"):
        shutil.copy(ROOT / "traces" / name, tmp_path / "traces" / name)
    for command in commands:
        autocop(*command, cwd=tmp_path)
    for name in PIPELINE_FILES:
        made = (tmp_path / "generated" / sim / name).read_bytes()
        assert made == (ROOT / "generated" / sim / name).read_bytes(), name
    for lang in ("py", "js"):
        made = sorted(p.name for p in (tmp_path / "generated" / sim / lang).iterdir())
        assert made == sorted(p.name for p in (ROOT / "generated" / sim / lang).iterdir() if p.name != "__pycache__")
