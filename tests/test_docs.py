"""Every command output shown in README.md and docs/ is produced by running it, so none goes stale.

A shown example is a fenced block whose first line starts with ``$ ``: the commands (``$ autocop
...`` or ``$ cat FILE``, a trailing ``# comment`` ignored) each followed by the output they print.
The examples of one page run in order in one scratch folder that holds copies of ``traces/``,
``generated/`` and the JavaScript fixtures, so a page can use what its earlier examples wrote.
``...`` in a shown output stands for any text (several lines, or the rest of a line), as in
doctest's ELLIPSIS; everything else must match exactly (trailing spaces aside). A block with
commands only (no output shown) is a usage example and is not run.

``python tests/test_docs.py`` prints what each example prints now, to update a page.
``docs/simulators.md`` is the bundled simulators' module docstrings, which state their rules;
``python tests/test_docs.py --simulators`` rewrites it from them.
"""

from __future__ import annotations

import os
import re
import shlex
import shutil
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").rglob("*.md"))]
COPIED = ("traces", "generated", "tests/js/fixtures")
SIMULATORS_DOC = ROOT / "docs" / "simulators.md"


@dataclass(frozen=True)
class Example:
    page: Path
    line: int  # of the command, 1-based
    command: str
    shown: str  # the output shown under it


def examples(page: Path) -> list[Example]:
    """The commands with a shown output of one page, in order."""
    found: list[Example] = []
    lines = page.read_text(encoding="utf-8").split("\n")
    i = 0
    while i < len(lines):
        if lines[i].startswith("```") and i + 1 < len(lines) and lines[i + 1].startswith("$ "):
            i += 1
            block: list[tuple[int, str, list[str]]] = []
            while i < len(lines) and not lines[i].startswith("```"):
                if lines[i].startswith("$ "):
                    block.append((i + 1, lines[i][2:], []))
                else:
                    block[-1][2].append(lines[i])
                i += 1
            if any(output for _, _, output in block):
                found += [Example(page, n, command, "\n".join(output)) for n, command, output in block]
        i += 1
    return found


def run(command: str, cwd: Path) -> str:
    """What the command prints (stdout and stderr as they come), run in ``cwd``."""
    words = shlex.split(command, comments=True)
    if words[0] == "cat":
        return "".join((cwd / name).read_text(encoding="utf-8") for name in words[1:])
    assert words[0] == "autocop", f"a shown example runs autocop or cat, not {words[0]}"
    done = subprocess.run(
        [sys.executable, "-m", "autocop_cli", *words[1:]], cwd=cwd, stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT, text=True, env={**os.environ, "PYTHONUNBUFFERED": "1"},
    )
    return done.stdout


def matches(shown: str, printed: str) -> bool:
    """Whether ``printed`` is ``shown`` with each ``...`` standing for any text."""
    def clean(text: str) -> str:
        return "\n".join(line.rstrip() for line in text.strip("\n").split("\n"))

    pattern = ".*?".join(re.escape(piece) for piece in clean(shown).split("..."))
    return re.fullmatch(pattern, clean(printed), re.DOTALL) is not None


def scratch(tmp: Path) -> Path:
    for relative in COPIED:
        shutil.copytree(ROOT / relative, tmp / relative)
    return tmp


PAGES_WITH_EXAMPLES = [page for page in PAGES if examples(page)]


@pytest.mark.parametrize("page", PAGES_WITH_EXAMPLES, ids=lambda p: str(p.relative_to(ROOT)))
def test_shown_outputs_are_what_the_commands_print(page: Path, tmp_path: Path) -> None:
    folder = scratch(tmp_path)
    for example in examples(page):
        printed = run(example.command, folder)
        assert matches(example.shown, printed), (
            f"{page.relative_to(ROOT)}:{example.line}: $ {example.command}\n"
            f"--- shown\n{example.shown}\n--- printed now\n{printed}"
        )


def test_the_ellipsis_stands_for_any_text_and_nothing_else_is_loose() -> None:
    assert matches("a\n...\nd", "a\nb\nc\nd")
    assert matches("rate ... ticks/s", "rate 174,971 ticks/s")
    assert not matches("a\nd", "a\nb\nd")
    assert not matches("656 options", "655 options")


def synopsis(page: Path) -> str:
    """The first fenced block of a command's page: its usage lines."""
    return page.read_text(encoding="utf-8").split("```")[1]


COMMAND_PAGES = sorted(p for p in (ROOT / "docs/commands").glob("*.md") if p.name != "README.md")


@pytest.mark.parametrize("page", COMMAND_PAGES, ids=lambda p: p.stem)
def test_the_synopsis_of_a_command_page_names_every_option_of_its_help(page: Path) -> None:
    """generate.md's usage line left out --sim, which its own prose uses (`generate
    adaptations.yaml --lang py --sim thermo:Thermostat`)."""
    import typer

    from autocop_cli.cli import app

    command = typer.main.get_command(app).commands[page.stem]
    usage = synopsis(page)
    missing = [
        "/".join(option.opts) for option in command.params
        if option.param_type_name == "option" and not option.hidden
        and not any(re.search(rf"(?<![\w-]){re.escape(o)}(?![\w-])", usage)
                    for o in (*option.opts, *option.secondary_opts))
    ]
    assert not missing, f"{page.relative_to(ROOT)}: the usage lines do not name {missing}"


def test_the_renamed_flags_work_where_the_vocabulary_says(tmp_path: Path) -> None:
    """docs/commands/README.md said `--output` still works as `-o/--out`, which `online` and
    `report` refuse (they never had it): it names the commands that take it."""
    import typer

    from autocop_cli.cli import app

    text = (ROOT / "docs/commands/README.md").read_text(encoding="utf-8")
    renamed = re.search(r"`--output` \(now `-o/--out` on (.*?);", " ".join(text.split()))
    assert renamed is not None
    named = set(re.findall(r"`(\w+)`", renamed.group(1)))
    commands = typer.main.get_command(app).commands
    taking = {name for name, command in commands.items()
              if any("--output" in param.opts for param in command.params)}
    assert named == taking


def test_the_adaptation_learn_md_quotes_is_the_one_its_example_writes(tmp_path: Path) -> None:
    """learn.md quotes an entry of adaptations.yaml in prose (no shown output checks it): it
    said q 3.677 and best_atomic_q 2.462 where its own example writes 3.726 and 3.213."""
    import json

    import yaml

    page = ROOT / "docs" / "commands" / "learn.md"
    text = page.read_text(encoding="utf-8")
    quoted = re.search(r"`(\{context: Context_60_0_1,.*?\})`", text, re.DOTALL)
    assert quoted is not None, "learn.md no longer quotes the adaptation of (60, 0, 1)"
    folder = scratch(tmp_path)
    for example in examples(page):
        run(example.command, folder)
    written = json.loads((folder / "adaptations.yaml").read_text(encoding="utf-8"))["adaptations"]
    entry = next(a for a in written if a["context"] == "Context_60_0_1")
    rounded = {**entry, **{key: round(entry[key], 3) for key in ("q", "best_atomic_q")}}
    assert yaml.safe_load(" ".join(quoted.group(1).split())) == rounded


def simulators_doc() -> str:
    from autocop_cli.sims import driving, warehouse

    parts = [
        "# The bundled simulators\n\n"
        "The rules of `driving` and `warehouse`, as their modules state them "
        "(`autocop_cli/sims/driving.py`, `autocop_cli/sims/warehouse.py`; a test keeps this page "
        "equal to those docstrings).\n"
    ]
    for module in (driving, warehouse):
        text = module.__doc__.strip("\n")
        title, _, body = text.partition("\n")
        parts.append(f"## {title}\n{re.sub(r'(?m)^## ', '### ', body)}\n")
    return "\n".join(parts)


def test_the_simulator_rules_page_is_the_simulators_docstrings() -> None:
    assert SIMULATORS_DOC.read_text(encoding="utf-8") == simulators_doc(), (
        "docs/simulators.md is stale: python tests/test_docs.py --simulators"
    )


if __name__ == "__main__":
    if sys.argv[1:] == ["--simulators"]:
        SIMULATORS_DOC.write_text(simulators_doc(), encoding="utf-8")
        sys.exit(0)
    import tempfile

    for page in PAGES_WITH_EXAMPLES:
        with tempfile.TemporaryDirectory() as tmp:
            folder = scratch(Path(tmp))
            for example in examples(page):
                printed = run(example.command, folder)
                status = "ok" if matches(example.shown, printed) else "DIFFERS"
                print(f"== {page.relative_to(ROOT)}:{example.line} [{status}] $ {example.command}\n{printed}")
