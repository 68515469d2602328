"""The error the COP runtime raises when it is used against its rules."""

from __future__ import annotations

from autocop_cli.errors import AutocopError


class CopError(AutocopError):
    """A misuse of the COP runtime: unpaired deactivation, misplaced proceed, a conflict."""
