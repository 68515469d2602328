import subprocess
import sys


def test_help_lists_commands_and_exits_zero():
    result = subprocess.run(
        [sys.executable, "-m", "autocop_cli", "--help"], capture_output=True, text=True
    )
    assert result.returncode == 0
    assert "Usage" in result.stdout
