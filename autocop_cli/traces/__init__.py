"""Execution traces: the row and header types, the fast writer and the streaming reader."""

from autocop_cli.traces.schema import State, TraceHeader, TraceRow
from autocop_cli.traces.writer import TraceWriter

__all__ = ["State", "TraceHeader", "TraceRow", "TraceWriter"]
