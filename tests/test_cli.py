import subprocess
import sys

COMMANDS = ["record", "mine", "learn", "generate", "run", "evaluate", "online", "report", "demo"]


def autocop(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "autocop_cli", *args], capture_output=True, text=True)


def test_help_lists_every_command_in_pipeline_order():
    result = autocop("--help")
    assert result.returncode == 0
    listed = [line.split()[0] for line in result.stdout.split("Commands:", 1)[1].splitlines() if line.strip()]
    assert listed == COMMANDS


def test_bad_input_is_one_error_line_and_exit_status_1(tmp_path):
    result = autocop("record", "--sim", "nope", "--steps", "5", "-o", str(tmp_path / "t.jsonl"))
    assert result.returncode == 1
    assert result.stderr.strip().splitlines() == [
        "error: unknown simulator 'nope': expected a known simulator (driving, warehouse, gymnasium:ID or package.module:Class)"
    ]
    assert not list(tmp_path.iterdir())
